//! `flexarm presets` and `flexarm keys`: what there is to choose from.

use super::stdout::emit;
use super::Failure;
use crate::params::{self, Params};
use crate::presets;

pub(super) fn presets() -> Result<(), Failure> {
    let mut text = String::new();
    for e in presets::EMBEDDED {
        let desc = Params::from_toml_str(e.toml)
            .map(|p| p.description)
            .unwrap_or_else(|err| format!("(invalid: {err})"));
        text.push_str(&format!("{:<16} {desc}\n", e.id));
    }
    emit(&text)
}

pub(super) fn keys() -> Result<(), Failure> {
    let defaults = Params::default();
    let mut text = format!("{:<28} {:<8} {:<40} default\n", "key", "unit", "allowed");
    for f in params::FIELDS {
        let unit = if f.unit.is_empty() { "-" } else { f.unit };
        let mark = if f.assumed {
            "  (assumed, not in the paper)"
        } else {
            ""
        };
        let unused = f
            .unused_rule()
            .map_or(String::new(), |u| format!("  ({})", u.reason));
        text.push_str(&format!(
            "{:<28} {:<8} {:<40} {}{mark}{unused}\n",
            f.key,
            unit,
            f.allowed(),
            f.get(&defaults)
        ));
    }
    text.push_str(&format!(
        "\nOutput series (CSV columns marked *, docs/model.md §10)\n{:<28} {:<8} description\n",
        "key", "unit"
    ));
    for o in crate::engine::OUTPUTS {
        let key = format!("{}{}", o.key, if o.csv { " *" } else { "" });
        text.push_str(&format!("{key:<28} {:<8} {}\n", o.unit, o.description));
    }
    emit(&text)
}
