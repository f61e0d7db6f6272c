//! The workbench's state and its update function: everything the screen shows
//! and every change a key, a mouse click, a timer tick or the answer to an
//! effect makes, without any terminal or file I/O.
//!
//! Input becomes a [`Msg`] (`message.rs`); [`update()`] (`update.rs`, with
//! `edits.rs` and `files.rs`) applies it to the [`App`] (`state.rs`,
//! `mode.rs`, `panels.rs`) and returns the [`Effect`]s (`effect.rs`) it asks
//! for: scanning for presets, reading one, writing a file. The event loop
//! performs them and feeds each answer back as a message
//! ([`crate::tui::dispatch`]). [`update()`] is the only way state changes;
//! it is deterministic except for the clock (to measure a solve) and the
//! choice between solving inline and leaving the solve to the event loop's
//! worker thread ([`App::pending`]), made from the last solve's measured
//! time. The compare views and the heat map (`views.rs`) are kept up to
//! date at the end of every [`update()`] the same way, with their own worker
//! for what is too long to do inline (the heat map and the forward check
//! always).

mod edits;
mod effect;
mod figure_export;
mod files;
mod frequency;
mod message;
mod mode;
mod panels;
mod state;
mod update;
mod views;

pub use effect::{Content, Effect, WriteError, WriteFile};
pub use files::RecoveredFrom;
pub use frequency::ArmFrequency;
pub use message::{Mouse, MouseKind, Msg, PresetRead, Solved, Written};
pub use mode::{Confirm, Editor, InputMode, Mode, Picker, Prompt, PromptKind};
pub use panels::{panel_fields, panel_len, panel_title, PANELS};
pub use state::{App, ChartId, ColorMode, Notice, Undo, Zoom, HISTORY_LIMIT};
pub use update::update;
pub use views::{
    cell_index, compare_cases, compute, current, figures, forward_check, forward_sets, map_sweep,
    previous, solve_cases, wanted, Answer, CaseRun, Computed, ForwardError, ForwardRun, Pending,
    View, Views, ViewsDone, Work, MAP_ALPHA, MAP_RX,
};
