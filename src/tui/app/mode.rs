//! What keys currently do: the [`Mode`] and the state of each mode (an
//! entry being typed, a path prompt, a question, the preset picker).

use crate::presets::Entry;
use std::path::PathBuf;

/// A value being typed into a field.
#[derive(Debug, Clone, PartialEq)]
pub struct Editor {
    /// Index into [`crate::params::FIELDS`].
    pub field: usize,
    /// The text typed so far.
    pub text: String,
    /// Why the last Enter was refused (the field keeps its old value).
    pub error: Option<String>,
    /// The text is the field's current value, selected: the first
    /// printable key replaces it, as in a spreadsheet cell; an arrow key or
    /// Backspace edits it in place instead.
    pub replace: bool,
}

/// What a path prompt is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PromptKind {
    /// Save the parameters as a preset TOML.
    Save,
    /// Export the run as CSV.
    Export,
    /// Write the view on screen as an SVG figure.
    Figure,
}

/// A path being typed.
#[derive(Debug, Clone, PartialEq)]
pub struct Prompt {
    /// What the path is for.
    pub kind: PromptKind,
    /// The text typed so far.
    pub text: String,
    /// Why the last Enter was refused.
    pub error: Option<String>,
}

/// A yes/no question.
#[derive(Debug, Clone, PartialEq)]
pub enum Confirm {
    /// Quit with unsaved edits?
    Quit,
    /// Overwrite an existing file?
    Overwrite {
        /// Save or export.
        kind: PromptKind,
        /// The file.
        path: PathBuf,
    },
    /// Discard unsaved edits and load this preset?
    Discard(Entry),
}

/// The preset picker.
#[derive(Debug, Clone, PartialEq)]
pub struct Picker {
    /// Embedded presets first, then files.
    pub entries: Vec<Entry>,
    /// Index of the highlighted entry.
    pub selected: usize,
    /// Why the last load failed.
    pub error: Option<String>,
}

/// What keys currently do.
#[derive(Debug, Clone, PartialEq)]
pub enum Mode {
    /// Navigate and edit with single keys.
    Normal,
    /// Typing a field's value.
    Editing(Editor),
    /// Typing a path.
    Prompt(Prompt),
    /// A yes/no question.
    Confirm(Confirm),
    /// The preset picker.
    Picker(Picker),
    /// The help overlay (with its scroll offset in lines).
    Help(u16),
}

/// How keys are read in the current mode (see [`crate::tui::keys`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InputMode {
    /// Single-key commands.
    Normal,
    /// Text entry: printable keys are typed.
    Text,
    /// The picker's list.
    List,
    /// A yes/no dialog.
    Confirm,
    /// The help overlay.
    Help,
}
