//! The workbench's state and its update function: everything the screen shows
//! and every change a key, a mouse click, a timer tick or the answer to an
//! effect makes, without any terminal or file I/O.
//!
//! Input becomes a [`Msg`] (`message.rs`); [`update()`] (`update.rs`, with
//! `edits.rs` and `files.rs`) applies it to the [`App`] (`state.rs`,
//! `mode.rs`, `panels.rs`) and returns the [`Effect`]s (`effect.rs`) it asks
//! for: every side effect (scanning for presets, reading one, writing a
//! file, a solve, a view's work, a cancel, the mouse, quitting). An executor
//! performs them and feeds each answer back as a message
//! ([`crate::tui::dispatch`]: inline, for tests; the event loop's: file I/O
//! at once, the solves and views on worker threads). [`update()`] is the
//! only way state changes, and it is deterministic. What the state needs
//! computed (its parameters solved, the view shown) is asked for at the end
//! of every [`update()`] (`jobs.rs`).

mod edits;
mod effect;
mod figure_export;
mod files;
mod frequency;
#[cfg(test)]
pub(crate) mod inline;
mod jobs;
mod message;
mod mode;
mod panels;
mod state;
mod update;
mod views;

pub use effect::{Content, Effect, Quit, WriteError, WriteFile};
pub use files::RecoveredFrom;
pub use frequency::ArmFrequency;
pub use jobs::{run_solve, view_lost, JobKind, Jobs, SolveJob, ViewJob};
pub use message::{Mouse, MouseKind, Msg, PresetRead, Solved, Written};
pub use mode::{Confirm, Editor, InputMode, Mode, Picker, Prompt, PromptKind};
pub use panels::{panel_fields, panel_len, panel_title, PANELS};
pub use state::{
    App, ChartId, ColorMode, Document, Notice, Results, Ui, Undo, Zoom, HISTORY_LIMIT,
};
pub use update::update;
pub use views::{
    cell_index, compare_cases, compute, current, figures, forward_check, forward_sets, map_sweep,
    previous, solve_cases, wanted, Answer, CaseRun, Computed, ForwardError, ForwardRun, Pending,
    View, ViewsDone, Work, MAP_ALPHA, MAP_RX,
};
