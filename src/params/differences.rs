//! How an edited case is told from its preset: the fields where it differs
//! ([`Params::differences`]) and the names it goes by ([`case_name`],
//! [`case_label`], [`edited_stem`]), one convention for every output (the
//! text summary, JSON, SVG titles, the forward check, the sweep, the
//! workbench): a case whose parameters differ from its preset's in any
//! field other than its name and description is *edited*, named
//! `Fig. 4d, edited (fig4d*)`, and lists every difference as
//! `surface.alpha_deg = 100 deg`.

use super::{Field, Params, Value};
use std::fmt;

/// One field where a case differs from its preset.
#[derive(Debug, Clone)]
pub struct Difference {
    /// The field.
    pub field: &'static Field,
    /// Its dotted key, e.g. `surface.alpha_deg`.
    pub key: &'static str,
    /// Its value in the case, as text (`100`, `auto`, `root`).
    pub value: String,
    /// Its value in the preset, as text.
    pub preset: String,
    /// Its unit ("" for none).
    pub unit: &'static str,
    /// Its value in the case.
    pub raw: Value,
}

impl fmt::Display for Difference {
    /// `key = value unit`, e.g. `surface.alpha_deg = 100 deg`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} = {}", self.key, self.value)?;
        if !self.unit.is_empty() {
            write!(f, " {}", self.unit)?;
        }
        Ok(())
    }
}

/// A value as an output shows it: a real in its shortest exact form
/// ([`crate::format::shortest`]: `120`, `0.65`), else as the field holds it.
pub fn value_text(v: &Value) -> String {
    match v {
        Value::Real(x) => crate::format::shortest(*x),
        other => other.to_string(),
    }
}

/// A value as JSON: a number, a boolean, or text (`"auto"`, a word).
pub fn value_json(v: &Value) -> serde_json::Value {
    match v {
        Value::Real(x) => serde_json::Number::from_f64(*x)
            .map(serde_json::Value::Number)
            .unwrap_or_else(|| crate::format::shortest(*x).into()),
        Value::Int(i) => (*i).into(),
        Value::Bool(b) => (*b).into(),
        Value::Text(s) => s.clone().into(),
        Value::Auto => "auto".into(),
    }
}

impl Params {
    /// The fields (other than name and description) where these parameters
    /// differ from their preset's `base`, in the field table's order. Empty
    /// when the case is its preset (a `--set` of the preset's own value
    /// changes nothing).
    pub fn differences(&self, base: &Params) -> Vec<Difference> {
        self.changes_from(base)
            .into_iter()
            .map(|(field, raw)| Difference {
                field,
                key: field.key,
                value: value_text(&raw),
                preset: value_text(&field.get(base)),
                unit: field.unit,
                raw,
            })
            .collect()
    }
}

/// Every difference as `key = value unit`, joined by `, `.
pub fn differences_text(differences: &[Difference]) -> String {
    differences
        .iter()
        .map(Difference::to_string)
        .collect::<Vec<_>>()
        .join(", ")
}

/// The differences as one JSON object, `{key: value}` (its keys sorted, as
/// serde_json keeps an object's).
pub fn differences_json(differences: &[Difference]) -> serde_json::Value {
    let map: serde_json::Map<String, serde_json::Value> = differences
        .iter()
        .map(|d| (d.key.to_string(), value_json(&d.raw)))
        .collect();
    serde_json::Value::Object(map)
}

/// The short mark of a case, its origin (an embedded name or a file path)
/// with `*` when edited: `fig4d`, `fig4d*`.
pub fn case_label(origin: &str, edited: bool) -> String {
    if edited {
        format!("{origin}*")
    } else {
        origin.to_string()
    }
}

/// A case's preset name as an edited case goes by it: `Fig. 4d, edited`
/// (the name alone when not edited; empty stays empty).
pub fn edited_name(name: &str, edited: bool) -> String {
    match (name.is_empty(), edited) {
        (false, true) => format!("{name}, edited"),
        _ => name.to_string(),
    }
}

/// The name of a case with its origin: `Fig. 4d (fig4d)`, edited
/// `Fig. 4d, edited (fig4d*)`; without a name of its own (none, or the
/// origin's) `fig4d`, edited `fig4d*, edited`.
pub fn case_name(name: &str, origin: &str, edited: bool) -> String {
    let label = case_label(origin, edited);
    match (name.is_empty() || name == origin, edited) {
        (true, false) => label,
        (true, true) => format!("{label}, edited"),
        (false, _) => format!("{} ({label})", edited_name(name, edited)),
    }
}

/// The origin with every edit, where a line names the case by its origin
/// (a sweep's title, `flexarm modes`): `fig4d`, edited
/// `fig4d* (edited: surface.alpha_deg = 100 deg)`.
pub fn case_with_edits(origin: &str, differences: &[Difference]) -> String {
    if differences.is_empty() {
        origin.to_string()
    } else {
        format!(
            "{} (edited: {})",
            case_label(origin, true),
            differences_text(differences)
        )
    }
}

/// The stem of a file written from a case: the preset's stem, with
/// `-edited` when edited (`fig4d`, `fig4d-edited`, giving `fig4d-edited.csv`).
pub fn edited_stem(stem: &str, edited: bool) -> String {
    if edited {
        format!("{stem}-edited")
    } else {
        stem.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fig4d() -> Params {
        crate::presets::load_embedded("fig4d").unwrap()
    }

    #[test]
    fn an_edit_is_listed_with_its_unit_and_the_presets_value() {
        let base = fig4d();
        let mut p = base.clone();
        p.set_text("surface.alpha_deg", "100").unwrap();
        p.set_text("flex.hub", "root").unwrap();
        let d = p.differences(&base);
        assert_eq!(d.len(), 2);
        assert_eq!(d[0].to_string(), "surface.alpha_deg = 100 deg");
        assert_eq!(d[0].preset, "120");
        assert_eq!(d[1].to_string(), "flex.hub = root");
        assert_eq!(
            differences_text(&d),
            "surface.alpha_deg = 100 deg, flex.hub = root"
        );
        assert_eq!(
            differences_json(&d),
            serde_json::json!({"surface.alpha_deg": 100.0, "flex.hub": "root"})
        );
    }

    #[test]
    fn the_presets_own_value_and_the_name_are_not_edits() {
        let base = fig4d();
        let mut p = base.clone();
        p.set_text("surface.alpha_deg", "120.0").unwrap();
        p.set_text("name", "other").unwrap();
        assert!(p.differences(&base).is_empty());
    }

    #[test]
    fn names_of_a_case() {
        assert_eq!(case_name("Fig. 4d", "fig4d", false), "Fig. 4d (fig4d)");
        assert_eq!(
            case_name("Fig. 4d", "fig4d", true),
            "Fig. 4d, edited (fig4d*)"
        );
        assert_eq!(case_name("", "a.toml", false), "a.toml");
        assert_eq!(case_name("fig4d", "fig4d", true), "fig4d*, edited");
        assert_eq!(edited_stem("fig4d", true), "fig4d-edited");
        assert_eq!(edited_name("Fig. 4d", true), "Fig. 4d, edited");
    }
}
