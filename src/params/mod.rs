//! Parameters of a run (docs/model.md §2, §12): defaults, validation, TOML and the
//! one table of editable fields that the CLI's `--set`, the TOML loader and
//! the TUI panels all use.
//!
//! Every value enters [`Params`] through [`Params::set`], which checks the
//! field's range first: a rejected value leaves `Params` unchanged and the error
//! names the key, the value and the allowed range.
//!
//! One job a file: `types` (`Params` and its tables, the enums, defaults,
//! derived values), `words` (the words the enums are written as), `field`
//! and `table` (one field, and [`FIELDS`]), `lookup` and `edit` (finding a
//! field by key, changing `Params`), `differences` (where a case differs
//! from its preset, and what an edited case is called), `toml` (reading and writing presets),
//! `error` (why a value or a text was refused).

mod checked;
pub mod cost;
mod differences;
mod edit;
mod error;
mod field;
mod lookup;
mod table;
mod toml;
mod types;
mod words;

pub use checked::Checked;
pub use differences::{
    case_label, case_name, case_with_edits, differences_json, differences_text, edited_name,
    edited_stem, value_json, value_text, Difference,
};
pub use error::{shown, ParamError};
pub use field::{Bound, Field, Kind, Panel, Unused, Value};
pub use lookup::{closest, field, lookup};
pub use table::FIELDS;
pub(crate) use table::SECTIONS;
pub use types::{
    Arm, Flex, GapKind, HubModel, Initial, Inverse, Joint, Method, Params, Profile, Surface,
    Trajectory, MAX_BASIS, MAX_MODES, PAPER_TRAVEL1_RAD,
};
pub use words::Words;

/// The TOML word for a method: [`Words::word`] of `m`.
pub(crate) fn method_word(m: Method) -> &'static str {
    m.word()
}
