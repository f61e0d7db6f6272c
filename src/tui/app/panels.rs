//! The editable panels of the workbench and their fields, driven by the
//! field table.

use crate::params::{Field, Panel, FIELDS};

/// The editable panels, in Tab order.
pub const PANELS: [Panel; 4] = [
    Panel::Link,
    Panel::Trajectory,
    Panel::Surface,
    Panel::Flexible,
];

/// The title of a panel.
pub fn panel_title(p: Panel) -> &'static str {
    match p {
        Panel::Link => "Link properties",
        Panel::Trajectory => "Trajectory",
        Panel::Surface => "Surface",
        Panel::Flexible => "Flexible model",
        Panel::Meta => "Preset",
    }
}

/// The fields of a panel, in table order (driven by [`FIELDS`]).
pub fn panel_fields(p: Panel) -> impl Iterator<Item = &'static Field> {
    FIELDS.iter().filter(move |f| f.panel == p)
}

/// The number of fields in a panel.
pub fn panel_len(p: Panel) -> usize {
    panel_fields(p).count()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn panels_cover_every_editable_field() {
        let n: usize = PANELS.iter().map(|p| panel_len(*p)).sum();
        let meta = FIELDS.iter().filter(|f| f.panel == Panel::Meta).count();
        assert_eq!(n + meta, FIELDS.len());
    }
}
