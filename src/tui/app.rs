//! The workbench's state and its update function: everything the screen shows
//! and every change a key, a mouse click or a timer tick makes, without any
//! terminal I/O.
//!
//! [`update`] is the only way state changes. It is deterministic except for
//! three things it must touch: the clock (to measure a solve), the files of a
//! save, an export or the preset picker (through the small functions at the end
//! of this file, relative to [`App::cwd`]), and the choice between solving
//! inline and leaving the solve to the event loop's worker thread
//! ([`App::pending`]), made from the last solve's measured time.

use crate::engine::{self, Solution, Workspace};
use crate::export;
use crate::params::{Field, Panel, Params, FIELDS};
use crate::presets::{self, Origin};
use crate::report;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// The editable panels, in Tab order.
pub const PANELS: [Panel; 4] = [
    Panel::Link,
    Panel::Trajectory,
    Panel::Surface,
    Panel::Flexible,
];

/// A solve expected to take less than this is done inline, inside
/// [`update`]; a longer one is left to the event loop's worker so that input
/// is never blocked.
pub const INLINE_BUDGET: Duration = Duration::from_millis(8);

/// How many edits [`Msg::Undo`] can take back.
pub const HISTORY_LIMIT: usize = 500;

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

/// What the right-hand side of the screen shows: all charts, or one of them
/// (or the schematic) enlarged.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Zoom {
    /// Every chart (and the schematic when there is room).
    Grid,
    /// The contact force chart alone.
    Force,
    /// The τ1 chart alone.
    Tau1,
    /// The τ2 chart alone.
    Tau2,
    /// The deflection chart alone.
    Deflection,
    /// The arm schematic alone.
    Schematic,
}

impl Zoom {
    fn next(self) -> Zoom {
        match self {
            Zoom::Grid => Zoom::Force,
            Zoom::Force => Zoom::Tau1,
            Zoom::Tau1 => Zoom::Tau2,
            Zoom::Tau2 => Zoom::Deflection,
            Zoom::Deflection => Zoom::Schematic,
            Zoom::Schematic => Zoom::Grid,
        }
    }
}

/// The charts of the workbench.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ChartId {
    /// Contact force F_n, N.
    Force,
    /// Hub torque 1, rigid and flexible, N·m.
    Tau1,
    /// Hub torque 2, rigid and flexible, N·m.
    Tau2,
    /// Deflection w_max and w_mid, m.
    Deflection,
}

/// A message: one thing that happened. Keys become messages in
/// [`super::keys`]; the event loop adds ticks, resizes, mouse events and
/// finished background solves.
#[derive(Debug, Clone)]
pub enum Msg {
    /// `q` / Ctrl-C: quit (asks first if there are unsaved edits).
    Quit,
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
    /// `s`: save the parameters as a preset TOML.
    Save,
    /// `e`: export the run as CSV.
    Export,
    /// `r`: reset to the loaded preset.
    Reset,
    /// `u`: undo the last edit.
    Undo,
    /// `m`: toggle mouse capture (off lets the terminal select text).
    ToggleMouse,
    /// `z`: cycle the enlarged chart.
    Zoom,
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
    /// A background solve finished.
    Solved(Box<Solved>),
}

/// A mouse event, in terminal cells.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Mouse {
    /// What happened.
    pub kind: MouseKind,
    /// Column, 0-based.
    pub column: u16,
    /// Row, 0-based.
    pub row: u16,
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
    /// The [`App::generation`] the job was made for.
    pub generation: u64,
    /// The parameters solved.
    pub params: Params,
    /// The result.
    pub solution: Solution,
    /// How long the solve took.
    pub elapsed: Duration,
}

/// A value being typed into a field.
#[derive(Debug, Clone, PartialEq)]
pub struct Editor {
    /// Index into [`FIELDS`].
    pub field: usize,
    /// The text typed so far.
    pub text: String,
    /// Why the last Enter was refused (the field keeps its old value).
    pub error: Option<String>,
}

/// What a path prompt is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PromptKind {
    /// Save the parameters as a preset TOML.
    Save,
    /// Export the run as CSV.
    Export,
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
    Discard(PickerEntry),
}

/// Where a preset in the picker comes from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Source {
    /// Embedded in the binary, by id.
    Embedded(&'static str),
    /// A TOML file.
    File(PathBuf),
}

/// One preset in the picker.
#[derive(Debug, Clone, PartialEq)]
pub struct PickerEntry {
    /// The id or the path, as listed.
    pub label: String,
    /// The preset's name.
    pub name: String,
    /// Its one-line description.
    pub description: String,
    /// Where it is.
    pub source: Source,
    /// Why it cannot be loaded, if it cannot.
    pub problem: Option<String>,
}

/// The preset picker.
#[derive(Debug, Clone, PartialEq)]
pub struct Picker {
    /// Embedded presets first, then files.
    pub entries: Vec<PickerEntry>,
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

/// How keys are read in the current mode (see [`super::keys`]).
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

/// A message shown in the status bar.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Notice {
    /// Something done (saved, exported, loaded).
    Info(String),
    /// Something refused: the last error.
    Error(String),
}

/// Whether colours are used (the 16 ANSI colours) or only modifiers
/// (`NO_COLOR`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ColorMode {
    /// The 16 ANSI colours.
    Ansi16,
    /// No colours at all: bold, reversed, underlined and dim only.
    None,
}

impl ColorMode {
    /// `None` when the `NO_COLOR` environment variable is set and not empty
    /// (<https://no-color.org>), else `Ansi16`.
    pub fn from_env() -> ColorMode {
        match std::env::var_os("NO_COLOR") {
            Some(v) if !v.is_empty() => ColorMode::None,
            _ => ColorMode::Ansi16,
        }
    }
}

/// The whole state of the workbench.
#[derive(Debug)]
pub struct App {
    /// The parameters being edited (always valid).
    pub params: Params,
    /// The parameters as loaded or last saved: what `r` returns to and what
    /// "modified" compares against.
    pub baseline: Params,
    /// Where the baseline came from.
    pub origin: Origin,
    /// Parameters before each accepted edit, newest last.
    pub history: Vec<Params>,
    /// Index into [`PANELS`] of the focused panel.
    pub panel: usize,
    /// The focused field of each panel (index within the panel).
    pub field: [usize; 4],
    /// The latest solution.
    pub solution: Solution,
    /// The parameters `solution` was computed from (differs from `params`
    /// while a solve is pending).
    pub solved_params: Params,
    /// How long the last solve took.
    pub solve_time: Duration,
    /// Incremented on every parameter change.
    pub generation: u64,
    /// The generation `solution` belongs to.
    pub solved_generation: u64,
    /// True while `params` has not been solved yet (the event loop's worker
    /// will solve it).
    pub pending: bool,
    /// Time cursor, s.
    pub cursor_t: f64,
    /// Playing the motion in real time.
    pub playing: bool,
    /// What keys do now.
    pub mode: Mode,
    /// The status bar's message.
    pub notice: Option<Notice>,
    /// The right-hand side's view.
    pub zoom: Zoom,
    /// Whether the terminal should capture the mouse.
    pub mouse_capture: bool,
    /// The terminal's size (columns, rows).
    pub size: (u16, u16),
    /// Colours or none.
    pub color: ColorMode,
    /// Directory that relative paths (save, export, picker) are taken from.
    pub cwd: PathBuf,
    /// Set when the workbench should close.
    pub quit: bool,
    /// When false, every solve is done inline (tests); when true, a solve
    /// expected to exceed [`INLINE_BUDGET`] is left pending for a worker.
    pub background: bool,
    workspace: Workspace,
    /// A second solution buffer: a new run is solved here and swapped in
    /// only if it is finite.
    spare: Solution,
}

fn solve_cost(p: &Params) -> f64 {
    let n = p.trajectory.samples as f64;
    if p.flex.enabled {
        n * (1.0 + 0.5 * (p.flex.modes * p.flex.iterations) as f64)
    } else {
        n
    }
}

impl App {
    /// A workbench on `params` loaded from `origin`, solved once.
    pub fn new(params: Params, origin: Origin) -> App {
        let mut app = App {
            baseline: params.clone(),
            solved_params: params.clone(),
            params,
            origin,
            history: Vec::new(),
            panel: 0,
            field: [0; 4],
            solution: Solution::default(),
            solve_time: Duration::ZERO,
            generation: 0,
            solved_generation: 0,
            pending: false,
            cursor_t: 0.0,
            playing: false,
            mode: Mode::Normal,
            notice: None,
            zoom: Zoom::Grid,
            mouse_capture: true,
            size: (120, 40),
            color: ColorMode::Ansi16,
            cwd: PathBuf::from("."),
            quit: false,
            background: false,
            workspace: Workspace::default(),
            spare: Solution::default(),
        };
        app.solve_now();
        app
    }

    /// Open an embedded preset by id (tests and benchmarks).
    /// Why the workbench cannot open on its parameters (their run is not
    /// finite), if so.
    pub fn start_error(&self) -> Option<String> {
        if !self.solution.series.is_empty() {
            return None;
        }
        // the refused run is still in the spare buffer
        self.spare
            .first_non_finite()
            .map(|(column, t)| report::non_finite_message(&self.params, column, t))
    }

    /// A workbench on an embedded preset.
    pub fn with_preset(id: &str) -> Result<App, presets::PresetError> {
        let p = presets::load_embedded(id)?;
        Ok(App::new(p, Origin::Embedded(id.to_string())))
    }

    /// The focused panel.
    pub fn focused_panel(&self) -> Panel {
        PANELS[self.panel % PANELS.len()]
    }

    /// The focused field.
    pub fn focused_field(&self) -> &'static Field {
        let p = self.focused_panel();
        let i = self.field[self.panel % PANELS.len()];
        panel_fields(p)
            .nth(i)
            .or_else(|| panel_fields(p).next())
            .unwrap_or(&FIELDS[0])
    }

    /// Index in [`FIELDS`] of the focused field.
    pub fn focused_index(&self) -> usize {
        let f = self.focused_field();
        FIELDS.iter().position(|g| g.key == f.key).unwrap_or(0)
    }

    /// True when the parameters differ from the loaded (or saved) preset.
    pub fn modified(&self) -> bool {
        self.params != self.baseline
    }

    /// The short name of what is loaded: the embedded id or the file name.
    pub fn preset_label(&self) -> String {
        match &self.origin {
            Origin::Embedded(id) => id.clone(),
            Origin::File(p) => p
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_else(|| p.display().to_string()),
        }
    }

    /// How keys are read now.
    pub fn input_mode(&self) -> InputMode {
        match self.mode {
            Mode::Normal => InputMode::Normal,
            Mode::Editing(_) | Mode::Prompt(_) => InputMode::Text,
            Mode::Confirm(_) => InputMode::Confirm,
            Mode::Picker(_) => InputMode::List,
            Mode::Help(_) => InputMode::Help,
        }
    }

    /// Duration of the solved run, s.
    pub fn duration(&self) -> f64 {
        self.solved_params.trajectory.duration
    }

    /// The sample nearest the time cursor in the solved series.
    pub fn cursor_index(&self) -> usize {
        let n = self.solution.series.len();
        if n < 2 {
            return 0;
        }
        let frac = (self.cursor_t / self.duration()).clamp(0.0, 1.0);
        ((frac * (n - 1) as f64).round() as usize).min(n - 1)
    }

    /// Solve `params` now, inline. A run that is not finite is refused: the
    /// edit is undone and the error shown (the charts keep the last run).
    pub fn solve_now(&mut self) {
        let start = Instant::now();
        engine::solve_with(&self.params, &mut self.workspace, &mut self.spare);
        if let Some((column, t)) = self.spare.first_non_finite() {
            self.refuse_non_finite(column, t);
            return;
        }
        std::mem::swap(&mut self.solution, &mut self.spare);
        self.solve_time = start.elapsed();
        self.solved_params = self.params.clone();
        self.solved_generation = self.generation;
        self.pending = false;
    }

    /// Back to the last parameters that solved to finite numbers, with the
    /// reason on the status line.
    fn refuse_non_finite(&mut self, column: &str, t: f64) {
        let msg = report::non_finite_message(&self.params, column, t);
        if self.history.last() == Some(&self.solved_params) {
            self.history.pop();
        }
        self.params = self.solved_params.clone();
        self.generation += 1;
        self.solved_generation = self.generation;
        self.pending = false;
        self.error(format!("{msg}; the edit was undone"));
    }

    /// If a solve is pending, do it now (tests, exports).
    pub fn settle(&mut self) {
        if self.pending {
            self.solve_now();
        }
    }

    fn request_solve(&mut self) {
        self.generation += 1;
        let estimate = self.solve_time.as_secs_f64() * solve_cost(&self.params)
            / solve_cost(&self.solved_params).max(1.0);
        if !self.background || estimate < INLINE_BUDGET.as_secs_f64() {
            self.solve_now();
        } else {
            self.pending = true;
        }
    }

    /// Replace the parameters with `p` (already valid), remembering the old
    /// ones for undo, and recompute.
    fn accept(&mut self, p: Params) {
        if p == self.params {
            return;
        }
        let old = std::mem::replace(&mut self.params, p);
        self.history.push(old);
        if self.history.len() > HISTORY_LIMIT {
            self.history.remove(0);
        }
        if matches!(self.notice, Some(Notice::Error(_))) {
            self.notice = None;
        }
        self.request_solve();
    }

    fn error(&mut self, e: impl std::fmt::Display) {
        self.notice = Some(Notice::Error(e.to_string()));
    }

    fn info(&mut self, m: impl std::fmt::Display) {
        self.notice = Some(Notice::Info(m.to_string()));
    }

    fn step(&mut self, steps: i32) {
        let f = self.focused_field();
        let v = f.stepped(&self.params, steps);
        let mut p = self.params.clone();
        match p.set(f.key, v) {
            Ok(()) => self.accept(p),
            Err(e) => self.error(e),
        }
    }

    fn move_field(&mut self, delta: i32) {
        let i = self.panel % PANELS.len();
        let n = panel_len(PANELS[i]) as i32;
        if n > 0 {
            self.field[i] = (self.field[i] as i32 + delta).rem_euclid(n) as usize;
        }
    }

    fn move_cursor(&mut self, hundredths: i32) {
        let t = self.duration();
        self.cursor_t = (self.cursor_t + f64::from(hundredths) * t / 100.0).clamp(0.0, t);
    }

    fn load(&mut self, entry: &PickerEntry) -> Result<(), String> {
        let (p, origin) = match &entry.source {
            Source::Embedded(id) => (
                presets::load_embedded(id).map_err(|e| e.to_string())?,
                Origin::Embedded((*id).to_string()),
            ),
            Source::File(path) => (
                presets::load_file(path).map_err(|e| e.to_string())?,
                Origin::File(path.clone()),
            ),
        };
        // a preset that cannot be computed is not loaded at all
        engine::solve_with(&p, &mut self.workspace, &mut self.spare);
        if let Some((column, t)) = self.spare.first_non_finite() {
            return Err(format!(
                "{}: {}",
                entry.label,
                report::non_finite_message(&p, column, t)
            ));
        }
        self.params = p.clone();
        self.baseline = p;
        self.origin = origin;
        self.history.clear();
        self.request_solve();
        self.cursor_t = self.cursor_t.clamp(0.0, self.params.trajectory.duration);
        self.info(format!("loaded {}", entry.label));
        Ok(())
    }

    fn default_path(&self, kind: PromptKind) -> String {
        let stem = match &self.origin {
            Origin::Embedded(id) => id.clone(),
            Origin::File(p) => p
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "flexarm".to_string()),
        };
        match (kind, &self.origin) {
            (PromptKind::Save, Origin::File(p)) => p.display().to_string(),
            (PromptKind::Save, Origin::Embedded(_)) => format!("{stem}-edited.toml"),
            // beside the preset file it came from
            (PromptKind::Export, Origin::File(p)) => p.with_extension("csv").display().to_string(),
            (PromptKind::Export, Origin::Embedded(_)) => format!("{stem}.csv"),
        }
    }

    /// The path typed in a prompt, taken relative to [`App::cwd`].
    fn resolve(&self, text: &str) -> PathBuf {
        let p = Path::new(text.trim());
        if p.is_absolute() {
            p.to_path_buf()
        } else {
            self.cwd.join(p)
        }
    }

    fn write_file(&mut self, kind: PromptKind, path: &Path) -> Result<(), String> {
        let shown = path.display().to_string();
        match kind {
            PromptKind::Save => {
                let saved = self.to_save(path);
                let text = saved.to_toml_string();
                export::write_atomic(path, |w| w.write_all(text.as_bytes()))
                    .map_err(|e| format!("{shown}: cannot write: {e}"))?;
                // only once the file is written does the state take its name
                self.params = saved;
                self.baseline = self.params.clone();
                self.origin = Origin::File(path.to_path_buf());
                self.info(format!("saved {shown}"));
            }
            PromptKind::Export => {
                self.settle();
                let solution = &self.solution;
                export::write_atomic(path, |w| export::csv::write(w, solution))
                    .map_err(|e| format!("{shown}: cannot write: {e}"))?;
                self.info(format!(
                    "exported {} samples to {shown}",
                    self.solution.series.len()
                ));
            }
        }
        Ok(())
    }

    /// The parameters as they are written to `path`. An edited case saved
    /// under a new name (from an embedded preset, or to another file) must
    /// not pass for the case it came from ("alpha = 90 deg" when alpha is now
    /// 102): its name gets "(edited)" and its description lists the changes.
    /// Saving back to the file it came from keeps the user's name and
    /// description as they are.
    fn to_save(&self, path: &Path) -> Params {
        let mut out = self.params.clone();
        let same_file = matches!(&self.origin, Origin::File(p) if p == path);
        let changes = self.params.changes_from(&self.baseline);
        if same_file || changes.is_empty() {
            return out;
        }
        const EDITED: &str = " (edited)";
        if !out.name.ends_with(EDITED) {
            out.name.push_str(EDITED);
        }
        let shown: Vec<String> = changes
            .iter()
            .take(4)
            .map(|(f, v)| format!("{} = {v}", f.key))
            .collect();
        let more = match changes.len() {
            n if n > 4 => format!(" and {} more", n - 4),
            _ => String::new(),
        };
        // a description edited before: replace the old list of changes
        let base = match out.description.find("; edited: ") {
            Some(i) => out.description[..i].to_string(),
            None => out.description.clone(),
        };
        out.description = format!("{base}; edited: {}{more}", shown.join(", "));
        out
    }

    fn quit_requested(&mut self) {
        if self.modified() {
            self.mode = Mode::Confirm(Confirm::Quit);
        } else {
            self.quit = true;
        }
    }
}

/// Apply one message to the state.
pub fn update(app: &mut App, msg: Msg) {
    match msg {
        Msg::Tick(dt) => return tick(app, dt),
        Msg::Resize(w, h) => {
            app.size = (w, h);
            return;
        }
        Msg::Solved(s) => return solved(app, *s),
        Msg::Mouse(m) => return mouse(app, m),
        _ => {}
    }
    // Ctrl-C quits from anywhere, q wherever it is not typed text or closes
    // a list or the help (asking first if there are unsaved edits); in the
    // quit question itself they confirm it
    if matches!(msg, Msg::Quit) && app.mode != Mode::Confirm(Confirm::Quit) {
        app.mode = Mode::Normal;
        app.quit_requested();
        return;
    }
    let mode = std::mem::replace(&mut app.mode, Mode::Normal);
    app.mode = match mode {
        Mode::Normal => {
            normal(app, msg);
            // `normal` may have opened a mode; keep it
            std::mem::replace(&mut app.mode, Mode::Normal)
        }
        Mode::Editing(ed) => editing(app, ed, msg),
        Mode::Prompt(pr) => prompt(app, pr, msg),
        Mode::Confirm(c) => confirm(app, c, msg),
        Mode::Picker(pk) => picker(app, pk, msg),
        Mode::Help(scroll) => {
            let max = crate::tui::view::help::max_scroll(app.size.1);
            match msg {
                Msg::Help | Msg::Cancel | Msg::Enter => Mode::Normal,
                Msg::Up => Mode::Help(scroll.min(max).saturating_sub(1)),
                Msg::Down => Mode::Help(scroll.saturating_add(1).min(max)),
                Msg::PageUp => Mode::Help(scroll.min(max).saturating_sub(10)),
                Msg::PageDown => Mode::Help(scroll.saturating_add(10).min(max)),
                _ => Mode::Help(scroll),
            }
        }
    };
}

fn tick(app: &mut App, dt: Duration) {
    if !app.playing {
        return;
    }
    let t = app.duration();
    app.cursor_t += dt.as_secs_f64();
    if app.cursor_t >= t {
        app.cursor_t = t;
        app.playing = false;
    }
}

fn solved(app: &mut App, s: Solved) {
    if s.generation < app.solved_generation {
        return;
    }
    if let Some((column, t)) = s.solution.first_non_finite() {
        // only the newest request speaks for the current parameters
        if s.generation == app.generation {
            app.refuse_non_finite(column, t);
        }
        return;
    }
    app.solution = s.solution;
    app.solved_params = s.params;
    app.solve_time = s.elapsed;
    app.solved_generation = s.generation;
    app.pending = s.generation != app.generation;
}

fn normal(app: &mut App, msg: Msg) {
    if matches!(app.notice, Some(Notice::Info(_)))
        && matches!(
            msg,
            Msg::Up | Msg::Down | Msg::NextPanel | Msg::PrevPanel | Msg::Step(_) | Msg::Enter
        )
    {
        app.notice = None;
    }
    match msg {
        Msg::Quit => app.quit_requested(),
        Msg::Help => app.mode = Mode::Help(0),
        Msg::Cancel => {
            app.notice = None;
            app.zoom = Zoom::Grid;
        }
        Msg::NextPanel => app.panel = (app.panel + 1) % PANELS.len(),
        Msg::PrevPanel => app.panel = (app.panel + PANELS.len() - 1) % PANELS.len(),
        Msg::Up => app.move_field(-1),
        Msg::Down => app.move_field(1),
        Msg::Step(n) => app.step(n),
        Msg::Enter => {
            let f = app.focused_field();
            app.mode = Mode::Editing(Editor {
                field: app.focused_index(),
                text: f.get(&app.params).to_string(),
                error: None,
            });
        }
        Msg::Cursor(n) => app.move_cursor(n),
        Msg::CursorStart => app.cursor_t = 0.0,
        Msg::CursorEnd => app.cursor_t = app.duration(),
        Msg::TogglePlay => {
            if !app.playing && app.cursor_t >= app.duration() - 1e-9 {
                app.cursor_t = 0.0;
            }
            app.playing = !app.playing;
        }
        Msg::OpenPicker => {
            app.playing = false;
            let entries = gather_presets(&app.cwd);
            let selected = entries
                .iter()
                .position(|e| match (&e.source, &app.origin) {
                    (Source::Embedded(a), Origin::Embedded(b)) => a == b,
                    (Source::File(a), Origin::File(b)) => a == b,
                    _ => false,
                })
                .unwrap_or(0);
            app.mode = Mode::Picker(Picker {
                entries,
                selected,
                error: None,
            });
        }
        Msg::Save | Msg::Export => {
            let kind = if matches!(msg, Msg::Save) {
                PromptKind::Save
            } else {
                PromptKind::Export
            };
            app.mode = Mode::Prompt(Prompt {
                kind,
                text: app.default_path(kind),
                error: None,
            });
        }
        Msg::Reset => {
            if app.modified() {
                let p = app.baseline.clone();
                app.accept(p);
                app.info(format!("reset to {} (u undoes)", app.preset_label()));
            } else {
                app.info("no edits to reset");
            }
        }
        Msg::Undo => match app.history.pop() {
            Some(p) => {
                app.params = p;
                app.request_solve();
                app.info(format!("undone ({} more)", app.history.len()));
            }
            None => app.info("nothing to undo"),
        },
        Msg::ToggleMouse => {
            app.mouse_capture = !app.mouse_capture;
            app.info(if app.mouse_capture {
                "mouse on: click panels and charts (m: off, to select text)"
            } else {
                "mouse off: the terminal selects text (m: on)"
            });
        }
        Msg::Zoom => app.zoom = app.zoom.next(),
        _ => {}
    }
}

fn edit_text(text: &mut String, msg: &Msg) -> bool {
    match msg {
        Msg::Input(c) => {
            if text.chars().count() < 4096 {
                text.push(*c);
            }
            true
        }
        Msg::Backspace => {
            text.pop();
            true
        }
        Msg::ClearInput => {
            text.clear();
            true
        }
        _ => false,
    }
}

fn editing(app: &mut App, mut ed: Editor, msg: Msg) -> Mode {
    if edit_text(&mut ed.text, &msg) {
        return Mode::Editing(ed);
    }
    match msg {
        Msg::Cancel => Mode::Normal,
        Msg::Enter => {
            let Some(f) = FIELDS.get(ed.field) else {
                return Mode::Normal;
            };
            let mut p = app.params.clone();
            match p.set_text(f.key, &ed.text) {
                Ok(()) => {
                    app.accept(p);
                    Mode::Normal
                }
                Err(e) => {
                    ed.error = Some(e.to_string());
                    app.error(e);
                    Mode::Editing(ed)
                }
            }
        }
        _ => Mode::Editing(ed),
    }
}

fn prompt(app: &mut App, mut pr: Prompt, msg: Msg) -> Mode {
    if edit_text(&mut pr.text, &msg) {
        return Mode::Prompt(pr);
    }
    match msg {
        Msg::Cancel => Mode::Normal,
        Msg::Enter => {
            if pr.text.trim().is_empty() {
                pr.error = Some("type a file name".to_string());
                return Mode::Prompt(pr);
            }
            let path = app.resolve(&pr.text);
            if let Err(e) = check_target(&path) {
                pr.error = Some(e);
                return Mode::Prompt(pr);
            }
            if path.exists() {
                return Mode::Confirm(Confirm::Overwrite {
                    kind: pr.kind,
                    path,
                });
            }
            match app.write_file(pr.kind, &path) {
                Ok(()) => Mode::Normal,
                Err(e) => {
                    pr.error = Some(e.clone());
                    app.error(e);
                    Mode::Prompt(pr)
                }
            }
        }
        _ => Mode::Prompt(pr),
    }
}

fn confirm(app: &mut App, c: Confirm, msg: Msg) -> Mode {
    match (msg, c) {
        (Msg::Yes, Confirm::Quit) | (Msg::Quit, Confirm::Quit) => {
            app.quit = true;
            Mode::Normal
        }
        (Msg::Yes, Confirm::Overwrite { kind, path }) => match app.write_file(kind, &path) {
            Ok(()) => Mode::Normal,
            Err(e) => {
                app.error(&e);
                Mode::Prompt(Prompt {
                    kind,
                    text: path.display().to_string(),
                    error: Some(e),
                })
            }
        },
        (Msg::No | Msg::Cancel, Confirm::Overwrite { kind, path }) => Mode::Prompt(Prompt {
            kind,
            text: path.display().to_string(),
            error: None,
        }),
        (Msg::Yes, Confirm::Discard(entry)) => match app.load(&entry) {
            Ok(()) => Mode::Normal,
            Err(e) => {
                app.error(&e);
                Mode::Normal
            }
        },
        (Msg::No | Msg::Cancel, _) => Mode::Normal,
        (_, c) => Mode::Confirm(c),
    }
}

fn picker(app: &mut App, mut pk: Picker, msg: Msg) -> Mode {
    let n = pk.entries.len();
    match msg {
        Msg::Cancel | Msg::OpenPicker => return Mode::Normal,
        Msg::Up => pk.selected = pk.selected.saturating_sub(1),
        Msg::Down => pk.selected = (pk.selected + 1).min(n.saturating_sub(1)),
        Msg::PageUp => pk.selected = pk.selected.saturating_sub(10),
        Msg::PageDown => pk.selected = (pk.selected + 10).min(n.saturating_sub(1)),
        Msg::CursorStart => pk.selected = 0,
        Msg::CursorEnd => pk.selected = n.saturating_sub(1),
        Msg::Enter => {
            let Some(entry) = pk.entries.get(pk.selected).cloned() else {
                return Mode::Normal;
            };
            if let Some(problem) = &entry.problem {
                pk.error = Some(problem.clone());
                return Mode::Picker(pk);
            }
            if app.modified() {
                return Mode::Confirm(Confirm::Discard(entry));
            }
            return match app.load(&entry) {
                Ok(()) => Mode::Normal,
                Err(e) => {
                    app.error(&e);
                    pk.error = Some(e);
                    Mode::Picker(pk)
                }
            };
        }
        _ => {}
    }
    Mode::Picker(pk)
}

fn mouse(app: &mut App, m: Mouse) {
    if !app.mouse_capture || app.mode != Mode::Normal {
        return;
    }
    let area = ratatui::layout::Rect::new(0, 0, app.size.0, app.size.1);
    let screen = super::view::layout::screen(area, app);
    match super::view::layout::hit(&screen, app, m.column, m.row) {
        super::view::layout::Hit::Field { panel, field } => match m.kind {
            MouseKind::Down => {
                app.panel = panel;
                if let Some(f) = field {
                    app.field[panel] = f;
                }
            }
            MouseKind::ScrollUp => {
                app.panel = panel;
                app.move_field(-1);
            }
            MouseKind::ScrollDown => {
                app.panel = panel;
                app.move_field(1);
            }
            MouseKind::Drag => {}
        },
        super::view::layout::Hit::Chart(frac) => match m.kind {
            MouseKind::Down | MouseKind::Drag => {
                app.cursor_t = frac.clamp(0.0, 1.0) * app.duration();
            }
            MouseKind::ScrollUp => app.move_cursor(1),
            MouseKind::ScrollDown => app.move_cursor(-1),
        },
        super::view::layout::Hit::Nothing => {}
    }
}

// ---------------------------------------------------------------------------
// The few file operations update needs.

/// Why a save or export target cannot be written, checked before asking to
/// overwrite.
fn check_target(path: &Path) -> Result<(), String> {
    let shown = path.display();
    if path.is_dir() {
        return Err(format!("{shown} is a directory: type a file name"));
    }
    if path.file_name().is_none() {
        return Err(format!("{shown}: not a file name"));
    }
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() && !d.is_dir() => {
            Err(format!("{shown}: directory {} does not exist", d.display()))
        }
        _ => Ok(()),
    }
}

/// A picker entry for a preset text, or for why there is none.
fn picker_entry(label: String, source: Source, text: Result<&str, String>) -> PickerEntry {
    let parsed = text.and_then(|t| Params::from_toml_str(t).map_err(|e| e.to_string()));
    let (name, description, problem) = match parsed {
        Ok(p) => (p.name, p.description, None),
        Err(problem) => (String::new(), String::new(), Some(problem)),
    };
    PickerEntry {
        label,
        name,
        description,
        source,
        problem,
    }
}

/// Preset files larger than this are listed as too large, not read.
const PRESET_FILE_LIMIT: u64 = 1 << 20;

/// The picker's list: the embedded presets, then the `*.toml` files in
/// `cwd/presets` and `cwd` (files whose text is exactly an embedded preset's
/// are left out: they are that preset).
pub fn gather_presets(cwd: &Path) -> Vec<PickerEntry> {
    let mut out: Vec<PickerEntry> = presets::EMBEDDED
        .iter()
        .map(|e| picker_entry(e.id.to_string(), Source::Embedded(e.id), Ok(e.toml)))
        .collect();
    for dir in [cwd.join("presets"), cwd.to_path_buf()] {
        let Ok(read) = std::fs::read_dir(&dir) else {
            continue;
        };
        let mut files: Vec<PathBuf> = read
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "toml"))
            .filter(|p| p.file_name().is_some_and(|n| n != "Cargo.toml"))
            .filter(|p| !p.is_dir())
            .collect();
        files.sort();
        for path in files {
            let label = path
                .strip_prefix(cwd)
                .unwrap_or(&path)
                .display()
                .to_string();
            let text = match std::fs::metadata(&path) {
                Ok(m) if m.len() > PRESET_FILE_LIMIT => {
                    Err(format!("too large ({} bytes) for a preset", m.len()))
                }
                Ok(_) => std::fs::read_to_string(&path).map_err(|e| format!("cannot read: {e}")),
                Err(e) => Err(format!("cannot read: {e}")),
            };
            if let Ok(t) = &text {
                if presets::EMBEDDED.iter().any(|e| e.toml == t) {
                    continue;
                }
            }
            out.push(picker_entry(
                label,
                Source::File(path),
                text.as_deref().map_err(Clone::clone),
            ));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn app() -> App {
        App::with_preset("fig3a").unwrap()
    }

    #[test]
    fn panels_cover_every_editable_field() {
        let n: usize = PANELS.iter().map(|p| panel_len(*p)).sum();
        let meta = FIELDS.iter().filter(|f| f.panel == Panel::Meta).count();
        assert_eq!(n + meta, FIELDS.len());
    }

    #[test]
    fn tab_cycles_panels_and_fields_wrap() {
        let mut a = app();
        update(&mut a, Msg::PrevPanel);
        assert_eq!(a.focused_panel(), Panel::Flexible);
        update(&mut a, Msg::NextPanel);
        assert_eq!(a.focused_panel(), Panel::Link);
        update(&mut a, Msg::Up);
        assert_eq!(a.focused_field().key, "arm.gravity");
    }

    #[test]
    fn cursor_clamps_and_play_stops_at_end() {
        let mut a = app();
        update(&mut a, Msg::Cursor(-5));
        assert_eq!(a.cursor_t, 0.0);
        update(&mut a, Msg::TogglePlay);
        assert!(a.playing);
        update(&mut a, Msg::Tick(Duration::from_millis(500)));
        assert!((a.cursor_t - 0.5).abs() < 1e-12);
        update(&mut a, Msg::Tick(Duration::from_secs(5)));
        assert!(!a.playing);
        assert_eq!(a.cursor_t, 2.0);
        assert_eq!(a.cursor_index(), 2000);
        // space at the end replays from the start
        update(&mut a, Msg::TogglePlay);
        assert_eq!(a.cursor_t, 0.0);
    }

    #[test]
    fn quit_asks_only_when_modified() {
        let mut a = app();
        update(&mut a, Msg::Quit);
        assert!(a.quit);
        let mut a = app();
        update(&mut a, Msg::Step(1));
        update(&mut a, Msg::Quit);
        assert!(!a.quit);
        assert_eq!(a.mode, Mode::Confirm(Confirm::Quit));
        update(&mut a, Msg::No);
        assert!(!a.quit);
        update(&mut a, Msg::Quit);
        update(&mut a, Msg::Yes);
        assert!(a.quit);
    }

    #[test]
    fn stale_background_results_are_ignored() {
        let mut a = app();
        a.background = true;
        a.generation = 5;
        a.solved_generation = 5;
        let old = Solved {
            generation: 3,
            params: a.params.clone(),
            solution: Solution::default(),
            elapsed: Duration::ZERO,
        };
        update(&mut a, Msg::Solved(Box::new(old)));
        assert_eq!(a.solution.series.len(), 2001);
    }
}
