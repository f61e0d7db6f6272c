//! The whole state of the workbench ([`App`]), what it is made of, and the
//! questions the view and the update function ask of it.

use super::{panel_fields, ArmFrequency, Computed, InputMode, Jobs, Mode, View, PANELS};
use crate::engine::{self, Solution, SolveError, Workspace};
use crate::params::{Checked, Field, Panel, ParamError, Params, FIELDS};
use crate::presets::{self, Origin};
use std::path::PathBuf;
use std::time::Duration;

/// How many edits [`Msg::Undo`](super::Msg::Undo) can take back.
pub const HISTORY_LIMIT: usize = 500;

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
    /// The next view `z` cycles to.
    pub(super) fn next(self) -> Zoom {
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

/// What `u` goes back to: the parameters before an edit, and for a loaded
/// preset also the preset that was loaded before it.
#[derive(Debug, Clone, PartialEq)]
pub struct Undo {
    /// The parameters.
    pub params: Checked,
    /// Before a load: the origin and baseline to return to.
    pub before_load: Option<Box<(Origin, Checked)>>,
}

/// The time charts (the output table's plot groups).
pub use crate::engine::outputs::Plot as ChartId;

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
    /// The 16 ANSI colours, chosen for a dark background.
    Ansi16,
    /// The 16 ANSI colours, chosen for a light background.
    Light,
    /// No colours at all: bold, reversed, underlined and dim only.
    None,
}

impl ColorMode {
    /// `None` when the `NO_COLOR` environment variable is set and not empty
    /// (<https://no-color.org>); else the theme asked for (`light` or
    /// `dark`), else light where the terminal says its background is light
    /// (`COLORFGBG` ending in 7 or 15, as rxvt and Konsole set it), else dark.
    pub fn choose(theme: Option<&str>) -> ColorMode {
        if std::env::var_os("NO_COLOR").is_some_and(|v| !v.is_empty()) {
            return ColorMode::None;
        }
        let light_background = || {
            std::env::var("COLORFGBG")
                .ok()
                .and_then(|v| v.rsplit(';').next().map(str::to_string))
                .is_some_and(|bg| bg == "7" || bg == "15")
        };
        match theme {
            Some("light") => ColorMode::Light,
            Some(_) => ColorMode::Ansi16,
            None if light_background() => ColorMode::Light,
            None => ColorMode::Ansi16,
        }
    }
}

/// The whole state of the workbench, in four parts: the document being
/// edited, the results computed from it, what the screen shows and how,
/// and the jobs asked for.
#[derive(Debug)]
pub struct App {
    /// The parameters being edited, where they came from, and their undo.
    pub doc: Document,
    /// What has been computed: the run shown and the views' cases.
    pub results: Results,
    /// What the screen shows and how: focus, cursor, mode, view, notice.
    pub ui: Ui,
    /// What has been asked to be computed and not answered yet.
    pub jobs: Jobs,
}

/// The document: the parameters being edited and where they came from.
#[derive(Debug, Clone)]
pub struct Document {
    /// The parameters being edited: every edit passes the one check.
    pub params: Checked,
    /// The parameters as loaded or last saved: what `r` returns to and what
    /// "modified" compares against.
    pub baseline: Checked,
    /// Where the baseline came from.
    pub origin: Origin,
    /// The state before each accepted edit or loaded preset, newest last.
    pub history: Vec<Undo>,
    /// What `u` took back, for `U` to redo, newest last; a new edit or
    /// load empties it.
    pub redo: Vec<Undo>,
    /// A recovery preset (unsaved edits kept when an earlier session was
    /// interrupted) that `R` loads.
    pub recovered: Option<PathBuf>,
    /// The preset the edits of [`Document::recovered`] were made to, read
    /// at start: `R` puts them back on top of it ([`super::RecoveredFrom`]).
    pub recovered_from: Option<super::RecoveredFrom>,
}

/// The results: what has been computed from the document.
#[derive(Debug, Clone)]
pub struct Results {
    /// The latest solution.
    pub solution: Solution,
    /// The parameters `solution` was computed from (differs from the
    /// document's while a solve is asked for).
    pub solved_params: Checked,
    /// The lowest flexible natural frequency of `solved_params`' whole arm
    /// (both joints free, linearised at the start pose, for its hub model),
    /// rad/s: worked out with the solution, shown in the Flexible panel.
    pub arm_omega1: Option<f64>,
    /// How long the last solve took (with the arm's frequency, when that
    /// had to be worked out again).
    pub solve_time: Duration,
    /// The generation ([`super::Jobs::generation`]) `solution` belongs to.
    pub solved_generation: u64,
    /// Why the last solve failed, while no run has been solved (the
    /// workbench does not open on parameters that cannot be computed).
    pub(super) start_failure: Option<SolveError>,
    /// The compare view's results, for the work they answer.
    pub compare: Option<Computed>,
    /// The heat map's results, for the work they answer.
    pub map: Option<Computed>,
    /// The forward check's results, for the work they answer.
    pub forward: Option<Computed>,
}

/// What the screen shows and how.
#[derive(Debug, Clone)]
pub struct Ui {
    /// Index into [`PANELS`] of the focused panel.
    pub panel: usize,
    /// The focused field of each panel (index within the panel).
    pub field: [usize; 4],
    /// Time cursor, s.
    pub cursor_t: f64,
    /// Playing the motion in real time.
    pub playing: bool,
    /// What keys do now.
    pub mode: Mode,
    /// The entry or prompt open when the quit question was asked: `Esc`
    /// goes back to it, its text kept.
    pub before_quit: Option<Box<Mode>>,
    /// `s` in the quit question: quit once the save prompt has written.
    pub quit_after_save: bool,
    /// The status bar's message.
    pub notice: Option<Notice>,
    /// The view shown beside the panels (or in place of them).
    pub view: View,
    /// The single case's right-hand side: all charts, or one enlarged.
    pub zoom: Zoom,
    /// The heat map's cursor: the cell nearest (rx m, alpha deg).
    pub cell: (f64, f64),
    /// Index into [`super::figures`] of the figure the heat map shades.
    pub figure: usize,
    /// Whether the terminal should capture the mouse.
    pub mouse_capture: bool,
    /// The charts' time axes over the whole solved series (the exact
    /// inverse's `[−T_pre, T + T_post]`) instead of the motion `[0, T]`
    /// with [`crate::figure::MARGIN_OF_T`] of it on each side ([`App::time_span`]).
    pub whole_window: bool,
    /// The terminal's size (columns, rows).
    pub size: (u16, u16),
    /// Colours or none.
    pub color: ColorMode,
    /// Directory that relative paths (save, export, picker) are taken from.
    pub cwd: PathBuf,
}

impl App {
    /// A workbench on `params` loaded from `origin`, solved once.
    pub fn new(params: Checked, origin: Origin) -> App {
        let mut app = App {
            doc: Document {
                baseline: params.clone(),
                params: params.clone(),
                origin,
                history: Vec::new(),
                redo: Vec::new(),
                recovered: None,
                recovered_from: None,
            },
            results: Results {
                solution: Solution::default(),
                solved_params: params,
                arm_omega1: None,
                solve_time: Duration::ZERO,
                solved_generation: 0,
                start_failure: None,
                compare: None,
                map: None,
                forward: None,
            },
            ui: Ui {
                panel: 0,
                field: [0; 4],
                cursor_t: 0.0,
                playing: false,
                mode: Mode::Normal,
                before_quit: None,
                quit_after_save: false,
                notice: None,
                view: View::Single,
                zoom: Zoom::Grid,
                cell: (0.0, 0.0),
                figure: 0,
                mouse_capture: true,
                whole_window: false,
                size: (120, 40),
                color: ColorMode::Ansi16,
                cwd: PathBuf::from("."),
            },
            jobs: Jobs::new(true),
        };
        // solved here, before the workbench opens: a case that cannot be
        // computed is refused with the error (App::start_error)
        let job = super::SolveJob {
            generation: 0,
            params: app.doc.params.clone(),
        };
        let solved =
            super::jobs::run_solve(job, &mut Workspace::default(), &mut ArmFrequency::default());
        super::update::solved(&mut app, solved, &mut Vec::new());
        app
    }

    /// Why the workbench cannot open on its parameters (their run cannot be
    /// computed), if so.
    pub fn start_error(&self) -> Option<&SolveError> {
        self.results.start_failure.as_ref()
    }

    /// A workbench on an embedded preset.
    pub fn with_preset(id: &str) -> Result<App, presets::PresetError> {
        let p = presets::load_embedded(id)?;
        let checked = p.check().map_err(|source| presets::PresetError::Invalid {
            origin: id.to_string(),
            source,
        })?;
        Ok(App::new(checked, Origin::Embedded(id.to_string())))
    }

    /// A workbench on an embedded preset with the exact inverse (hub on
    /// the root slope, quintic profiles, zeta 0): its series cover
    /// [−T_pre, T + T_post]. For tests.
    #[cfg(test)]
    pub(crate) fn with_exact_inverse(id: &str) -> App {
        let mut p = presets::load_embedded(id).expect("embedded preset");
        for (key, value) in [
            ("flex.hub", "root"),
            ("flex.inverse", "exact"),
            ("trajectory.joint1.profile", "quintic"),
            ("trajectory.joint2.profile", "quintic"),
            ("flex.damping_ratio", "0"),
        ] {
            p.set_text(key, value).expect(key);
        }
        let p = p.check().expect("the exact inverse applies");
        App::new(p, Origin::Embedded(id.to_string()))
    }

    /// The focused panel.
    pub fn focused_panel(&self) -> Panel {
        PANELS[self.ui.panel % PANELS.len()]
    }

    /// The focused field.
    pub fn focused_field(&self) -> &'static Field {
        let p = self.focused_panel();
        let i = self.ui.field[self.ui.panel % PANELS.len()];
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
        self.doc.params != self.doc.baseline
    }

    /// The short name of what is loaded: the embedded id or the file name.
    pub fn preset_label(&self) -> String {
        match &self.doc.origin {
            Origin::Embedded(id) => id.clone(),
            Origin::File(p) => p
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_else(|| p.display().to_string()),
        }
    }

    /// How keys are read now.
    pub fn input_mode(&self) -> InputMode {
        match self.ui.mode {
            Mode::Normal => InputMode::Normal,
            Mode::Editing(_) | Mode::Prompt(_) => InputMode::Text,
            Mode::Confirm(_) => InputMode::Confirm,
            Mode::Picker(_) => InputMode::List,
            Mode::Help(_) => InputMode::Help,
        }
    }

    /// Duration of the solved run, s.
    pub fn duration(&self) -> f64 {
        self.results.solved_params.trajectory.duration
    }

    /// The time span of the solved series, s: `[0, T]` for a one-pass run,
    /// `[−T_pre, T + T_post]` with the exact inverse (docs/model.md §14),
    /// whose torques act before the motion and settle after it.
    pub fn series_span(&self) -> [f64; 2] {
        engine::time_span(&self.results.solution.series.t)
            .unwrap_or([0.0, self.duration().max(1e-12)])
    }

    /// The time window shown, s: what the time cursor, its keys and the
    /// charts' time axes cover. The motion `[0, T]` with [`crate::figure::MARGIN_OF_T`] of
    /// T before and after it, within the solved series ([`App::series_span`]:
    /// the exact inverse's pre-actuation and settling can be many times
    /// T), or the whole series with [`App::whole_window`].
    pub fn time_span(&self) -> [f64; 2] {
        crate::figure::shown_window(self.series_span(), self.duration(), self.ui.whole_window)
    }

    /// The stretches of [`App::time_span`] outside the motion `[0, T]`, s:
    /// the exact inverse's pre-actuation and settling (none for one pass).
    pub fn beyond_motion(&self) -> Vec<(f64, f64)> {
        engine::beyond_motion(self.time_span(), self.duration())
    }

    /// The sample nearest the time cursor in the solved series.
    pub fn cursor_index(&self) -> usize {
        let n = self.results.solution.series.len();
        if n < 2 {
            return 0;
        }
        let [t0, t1] = self.series_span();
        let frac = ((self.ui.cursor_t - t0) / (t1 - t0)).clamp(0.0, 1.0);
        ((frac * (n - 1) as f64).round() as usize).min(n - 1)
    }

    /// True while the parameters have not been solved (their solve is
    /// asked for: [`super::Effect::Solve`]).
    pub fn solving(&self) -> bool {
        self.results.solved_generation != self.jobs.generation
    }

    /// Back to the last parameters that could be computed, because their
    /// run failed with `e`: see [`App::refuse_because`].
    pub(super) fn refuse(&mut self, e: &SolveError) {
        if self.results.solution.series.is_empty() {
            self.results.start_failure = Some(e.clone());
        }
        self.refuse_because(e);
    }

    /// Back to the last parameters that could be computed, with `why` on
    /// the status line: an edit is undone, a preset loaded is unloaded (its
    /// origin and baseline as before too).
    pub(super) fn refuse_because(&mut self, why: impl std::fmt::Display) {
        let mut what = "the edit was undone".to_string();
        if self.doc.history.last().map(|u| &u.params) == Some(&self.results.solved_params) {
            if let Some(Undo {
                before_load: Some(before),
                ..
            }) = self.doc.history.pop()
            {
                what = format!("{} was not loaded", self.preset_label());
                (self.doc.origin, self.doc.baseline) = *before;
            }
        }
        self.doc.params = self.results.solved_params.clone();
        self.jobs.generation += 1;
        self.results.solved_generation = self.jobs.generation;
        // an export waiting for this run has none to write: its prompt says so
        if self.jobs.queued_write.take().is_some() {
            if let Mode::Prompt(pr) = &mut self.ui.mode {
                pr.error = Some(format!(
                    "nothing written: the run could not be computed ({why})"
                ));
            }
        }
        self.error(format!("{why}; {what}"));
    }

    /// Count a parameter change: its solve is asked for at the end of the
    /// update ([`super::jobs::reconcile`]).
    pub(super) fn request_solve(&mut self) {
        self.jobs.generation += 1;
    }

    /// Change the parameters in place by `change`, through the one check
    /// (no undo step: for setting a workbench up, as the tests do; the next
    /// message asks for their solve). A refusal leaves them as they were.
    pub fn modify_params(&mut self, change: impl FnOnce(&mut Params)) -> Result<(), ParamError> {
        let mut p = self.doc.params.params().clone();
        change(&mut p);
        self.doc.params = p.check()?;
        self.request_solve();
        Ok(())
    }

    /// `p` with `f` set to `v`, through the one check: what every edit of
    /// the workbench takes.
    pub(super) fn edited(&self, f: &Field, v: crate::params::Value) -> Result<Checked, ParamError> {
        let mut p: Params = self.doc.params.params().clone();
        p.set(f.key, v)?;
        p.check()
    }
}
