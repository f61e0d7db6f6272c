//! Effects: every side effect [`super::update()`] asks for instead of doing
//! it: file I/O, a solve, a view's work, a cancel, the terminal's mouse
//! reports, a redraw, a suspend, quitting. An executor
//! ([`crate::tui::Executor`]) performs each one; the answer, when there is
//! one, comes back as a message ([`super::Msg::PresetsFound`],
//! [`super::Msg::PresetRead`], [`super::Msg::Written`],
//! [`super::Msg::Solved`], [`super::Msg::ViewsDone`]), at once or later.

use super::jobs::{SolveJob, ViewJob};
use super::PromptKind;
use crate::params::Checked;
use crate::presets::Entry;
use std::path::PathBuf;

/// Something the workbench needs done outside itself.
#[derive(Debug, Clone, PartialEq)]
pub enum Effect {
    /// List the presets the picker offers: the embedded ones and the
    /// `*.toml` files of this directory and of its `presets/`.
    FindPresets(PathBuf),
    /// Read the preset of a picker entry.
    ReadPreset(Entry),
    /// Read a recovery preset and mark it loaded (so that it is offered
    /// once).
    TakeRecovered(Entry),
    /// Write a preset TOML or a CSV file.
    WriteFile(WriteFile),
    /// Solve these parameters; a newer solve replaces it (one still running
    /// for older parameters is stopped).
    Solve(Box<SolveJob>),
    /// Stop the solve asked for: its parameters were given up.
    CancelSolve,
    /// Compute a view's work; newer work replaces it.
    ComputeView(ViewJob),
    /// Stop the view's work: nothing is wanted.
    CancelView,
    /// Turn the terminal's mouse reports on (true) or off.
    MouseCapture(bool),
    /// Repaint every cell of the terminal (Ctrl-L).
    Redraw,
    /// Suspend to the shell with the terminal restored (Ctrl-Z, SIGTSTP);
    /// `fg` continues the process, and its SIGCONT asks for [`Effect::Resume`].
    Suspend,
    /// Set the terminal up again after a stop (SIGCONT).
    Resume {
        /// Whether the mouse is reported.
        mouse: bool,
    },
    /// Close the workbench.
    Quit(Quit),
}

/// How the workbench closes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quit {
    /// As asked: the edits saved, dropped, or there were none.
    AsAsked,
    /// Ctrl-C twice: the edits kept in the state directory for `R`, as a
    /// terminating signal keeps them.
    KeepingEdits,
}

/// A file to write.
#[derive(Debug, Clone, PartialEq)]
pub struct WriteFile {
    /// Where.
    pub path: PathBuf,
    /// What.
    pub content: Content,
    /// False: a path that cannot be a file, or a file that exists, is
    /// refused unwritten ([`WriteError::BadTarget`], [`WriteError::Exists`]);
    /// true once the user has agreed to replace it.
    pub overwrite: bool,
}

/// What a [`WriteFile`] writes.
#[derive(Debug, Clone, PartialEq)]
pub enum Content {
    /// These parameters as a preset TOML.
    Preset(Box<Checked>),
    /// The current run ([`super::Results::solution`]) as CSV: its bytes, made
    /// when it was asked for (the effect carries all it writes).
    Csv(Vec<u8>),
    /// The view on screen as an SVG figure (drawn when it was asked for).
    Svg(String),
}

impl Content {
    /// The prompt that asks for such a file.
    pub fn kind(&self) -> PromptKind {
        match self {
            Content::Preset(_) => PromptKind::Save,
            Content::Csv(_) => PromptKind::Export,
            Content::Svg(_) => PromptKind::Figure,
        }
    }
}

/// Why a file was not written.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum WriteError {
    /// The path cannot be a file (a directory, no file name, no such
    /// directory); nothing was tried.
    BadTarget(String),
    /// The file exists (and `overwrite` was false).
    Exists,
    /// Writing failed.
    Failed(String),
}
