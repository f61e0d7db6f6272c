//! Messages: everything that happens to the workbench (a key, a mouse event,
//! a tick, a finished solve, the answer to an effect) as one value that
//! [`super::update()`] applies.

use super::effect::{WriteError, WriteFile};
use super::jobs::JobKind;
use super::views::ViewsDone;
use crate::engine::{Solution, SolveError};
use crate::params::{Checked, Params};
use crate::presets::Entry;
use std::time::Duration;

/// A message: one thing that happened. Keys become messages in
/// [`crate::tui::keys`]; the event loop adds ticks, resizes, mouse events,
/// the workers' answers and the answers to [`Effect`](super::Effect)s.
#[derive(Debug, Clone)]
pub enum Msg {
    /// `q` / Ctrl-C: quit (asks first if there are unsaved edits; Ctrl-C
    /// in that question quits with the edits kept, as a signal does).
    Quit,
    /// An arrow key, Home or End in an entry: keep the current value and
    /// edit it in place (the next key no longer replaces it).
    InPlace,
    /// `R`: load the recovery preset of an interrupted session.
    LoadRecovered,
    /// Ctrl-L: draw the whole screen again (the event loop does it; the
    /// state does not change).
    Redraw,
    /// Ctrl-Z or SIGTSTP: suspend to the shell with the terminal restored
    /// (the state does not change).
    Suspend,
    /// SIGCONT after a stop from outside: the shell has had the terminal,
    /// which is set up again.
    Continued,
    /// `?`: open or close the help overlay.
    Help,
    /// Esc: cancel the entry, dialog or overlay; clear the last error.
    Cancel,
    /// Tab: next panel.
    NextPanel,
    /// Shift-Tab: previous panel.
    PrevPanel,
    /// ↑ / k: previous field (or entry in the picker).
    Up,
    /// ↓ / j: next field (or entry in the picker).
    Down,
    /// ←/→ (h/l): change the focused field by this many steps.
    Step(i32),
    /// Enter: type a value (or confirm the entry, or load the picked preset).
    Enter,
    /// A character typed into an entry.
    Input(char),
    /// Backspace in an entry.
    Backspace,
    /// Ctrl-U in an entry: clear it.
    ClearInput,
    /// `[` / `]` (`{` / `}`): move the time cursor by this many hundredths of
    /// the duration.
    Cursor(i32),
    /// Home: time cursor to t = 0.
    CursorStart,
    /// End: time cursor to t = T.
    CursorEnd,
    /// Space: play or pause the motion.
    TogglePlay,
    /// `p`: open the preset picker.
    OpenPicker,
    /// `s`: save the parameters as a preset TOML (in the quit question:
    /// save, then quit).
    Save,
    /// `e`: export the run as CSV.
    Export,
    /// `x`: write the view on screen as an SVG figure.
    Figure,
    /// `r`: reset to the loaded preset.
    Reset,
    /// `u`: undo the last edit.
    Undo,
    /// `U` / Ctrl-R: redo what `u` undid.
    Redo,
    /// `d` in the quit question: quit, the edits discarded.
    Discard,
    /// `m`: toggle mouse capture (off lets the terminal select text).
    ToggleMouse,
    /// `t`: switch between the dark and the light theme.
    ToggleTheme,
    /// `z`: cycle the enlarged chart.
    Zoom,
    /// Show the charts over the whole solved series (the exact inverse's
    /// pre-actuation and settling), or over the motion with a margin of a
    /// quarter of T on each side (the default). No key yet: see
    /// [`App::whole_window`](super::App::whole_window).
    WholeWindow,
    /// `c`: the next compare view (single → the alphas of this rx → the
    /// paper's grid → edited against loaded → single).
    Compare,
    /// `g`: show the heat map over rx × alpha, or leave it.
    HeatMap,
    /// `v`: show the forward check (the computed torques fed to the arm),
    /// or leave it.
    Forward,
    /// `y` in a dialog.
    Yes,
    /// `n` in a dialog.
    No,
    /// PageUp in the picker or help.
    PageUp,
    /// PageDown in the picker or help.
    PageDown,
    /// Time passed (drives playback).
    Tick(Duration),
    /// The terminal's new size (columns, rows).
    Resize(u16, u16),
    /// A mouse event.
    Mouse(Mouse),
    /// A solve finished (or was stopped).
    Solved(Box<Solved>),
    /// A worker stopped unexpectedly (it panicked) on the job of this kind
    /// and number (the solve's generation, the view request's id).
    JobLost(JobKind, u64),
    /// The view worker finished a request.
    ViewsDone(Box<ViewsDone>),
    /// The view worker's progress: request id, cases done.
    ViewsProgress(u64, usize),
    /// The answer to [`Effect::FindPresets`](super::Effect::FindPresets): the presets found.
    PresetsFound(Vec<Entry>),
    /// The answer to [`Effect::ReadPreset`](super::Effect::ReadPreset).
    PresetRead(Box<PresetRead>),
    /// The answer to [`Effect::WriteFile`](super::Effect::WriteFile).
    Written(Box<Written>),
}

/// A mouse event, with what it points at in the frame on the screen
/// ([`crate::tui::view::layout::Hits::at`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mouse {
    /// What happened.
    pub kind: MouseKind,
    /// What it is on.
    pub target: crate::tui::view::layout::Target,
}

/// The mouse events the workbench uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MouseKind {
    /// Left button pressed.
    Down,
    /// Moved with the left button held.
    Drag,
    /// Wheel up.
    ScrollUp,
    /// Wheel down.
    ScrollDown,
}

/// The result of a solve done off the input path.
#[derive(Debug, Clone)]
pub struct Solved {
    /// The generation ([`super::Jobs::generation`]) the job was made for.
    pub generation: u64,
    /// The parameters solved.
    pub params: Checked,
    /// The result, or why it could not be computed.
    pub solution: Result<Solution, SolveError>,
    /// The lowest flexible natural frequency of the whole arm, rad/s
    /// ([`App::arm_omega1`](super::App::arm_omega1)).
    pub arm_omega1: Option<f64>,
    /// How long the solve took.
    pub elapsed: Duration,
}

/// A preset read for the picker: the answer to [`Effect::ReadPreset`](super::Effect::ReadPreset).
#[derive(Debug, Clone)]
pub struct PresetRead {
    /// The entry that was read.
    pub entry: Entry,
    /// Its parameters, or why they could not be read (shared: the error
    /// holds an OS error, which cannot be copied).
    pub result: Result<Params, std::sync::Arc<crate::presets::PresetError>>,
}

/// A file written, or not: the answer to [`Effect::WriteFile`](super::Effect::WriteFile).
#[derive(Debug, Clone)]
pub struct Written {
    /// What was asked.
    pub request: WriteFile,
    /// Done, or why not.
    pub result: Result<(), WriteError>,
}
