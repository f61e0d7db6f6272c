//! The views beside the single case: the compare views that `c` cycles (the
//! four alpha cases of the current rx, the paper's grid of twelve cases, the
//! edited parameters against the loaded ones), the heat map of a summary
//! figure over rx × alpha that `g` shows, and the forward check that `v`
//! shows (the computed torques fed to the arm, [`crate::simulate`]).
//!
//! What a view shows is computed from the current parameters: the cases it
//! needs ([`Work`]) are worked out after every message and compared with
//! what is held; what is missing is asked for
//! ([`super::Effect::ComputeView`], `jobs.rs`) and comes back as
//! [`Msg::ViewsDone`](super::Msg::ViewsDone). A newer request replaces the
//! pending one (its id changes), so an answer for parameters that are no
//! longer current is dropped, never shown.

use super::{App, Msg};
use crate::engine::{self, Solution, SolveError, Workspace};
use crate::params::{Checked, ParamError, Params, Value};
use crate::presets::{PAPER_ALPHAS, PAPER_RX};
use crate::simulate::{self, Simulation, TorqueSet};
use crate::sweep::{self, Axis, Case, Sweep};
use crate::tui::view::heatmap;

/// The heat map's range of rx, m: START:STOP of a sweep axis.
pub const MAP_RX: (f64, f64) = (1.2, 1.6);

/// The heat map's range of alpha, deg.
pub const MAP_ALPHA: (f64, f64) = (90.0, 120.0);

/// What the screen shows beside the panels (or, for the heat map, in
/// place of everything but the status bar).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum View {
    /// The single case: the charts, the arm and the readout.
    #[default]
    Single,
    /// The paper's figure layout: the four alpha cases of the current rx
    /// overlaid, force, τ1 and τ2 flexible.
    Alphas,
    /// The paper's grid: all twelve cases (rx × alpha) as small multiples.
    Grid,
    /// The edited parameters against the ones loaded (or last saved).
    Loaded,
    /// A summary figure over rx × alpha, shaded.
    HeatMap,
    /// The forward check: the computed torques fed to the arm with both
    /// joints free, the simulated tip paths against the commanded one.
    Forward,
}

impl View {
    /// The view `c` goes to: single → alphas → grid → loaded → single (from
    /// the heat map, the first compare view).
    pub(super) fn next_compare(self) -> View {
        match self {
            View::Single | View::HeatMap | View::Forward => View::Alphas,
            View::Alphas => View::Grid,
            View::Grid => View::Loaded,
            View::Loaded => View::Single,
        }
    }

    /// True for the three views that compare cases (`c` cycles them).
    pub fn is_compare(self) -> bool {
        matches!(self, View::Alphas | View::Grid | View::Loaded)
    }

    /// True for the views drawn beside the panels, whose edits they follow
    /// (the compare views and the forward check).
    pub fn beside_panels(self) -> bool {
        self.is_compare() || self == View::Forward
    }
}

/// What a view needs computed.
#[derive(Debug, Clone, PartialEq)]
pub enum Work {
    /// Solve each of these cases, keeping their series (the compare views).
    Cases(Vec<Checked>),
    /// Solve a sweep's grid, keeping each case's summary (the heat map).
    Map(Box<Sweep>),
    /// Solve these parameters and feed the rigid, then the flexible
    /// torques to the arm with both joints free (the forward check).
    Forward(Box<Checked>),
}

impl Work {
    /// How many cases it solves (for the forward check: how many torque
    /// sets it simulates).
    pub fn len(&self) -> usize {
        match self {
            Work::Cases(c) => c.len(),
            Work::Map(s) => s.len(),
            Work::Forward(p) => forward_sets(p).len(),
        }
    }

    /// True when there is nothing to solve.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// One solved case of a compare view, or why its run could not be computed
/// (one line).
pub type CaseRun = Result<Solution, SolveError>;

/// The torque sets the forward check feeds to the arm, in order: the rigid
/// and the one-pass flexible torques, and with `flex.inverse = "exact"` the
/// exact ones (docs/model.md §14).
pub fn forward_sets(p: &Params) -> Vec<TorqueSet> {
    let mut sets = vec![TorqueSet::Rigid, TorqueSet::Flexible];
    if p.flex.inverse == crate::params::Inverse::Exact {
        sets.push(TorqueSet::Exact);
    }
    sets
}

/// The forward check of the parameters asked for, or why it could not be
/// finished (one line: a [`simulate::SimulateError`], or a run that is not
/// finite).
pub type ForwardRun = Result<Simulation, ForwardError>;

/// Why the forward check of the workbench could not be finished.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ForwardError {
    /// The parameters' run could not be computed.
    #[error(transparent)]
    Solve(#[from] SolveError),
    /// The simulation of one torque set could not be finished.
    #[error("{set} torques: {error}")]
    Simulate {
        /// The torque set's word (`rigid`, `flex`, `exact`).
        set: &'static str,
        /// Why.
        error: simulate::SimulateError,
    },
}

/// What a [`Work`] came to.
#[derive(Debug, Clone)]
pub enum Answer {
    /// The compare cases, in the order asked.
    Cases(Vec<CaseRun>),
    /// The sweep's cases, in grid order.
    Map(Vec<Case>),
    /// The forward check (boxed: a simulation is larger than a list).
    Forward(Box<ForwardRun>),
}

/// Results held, with the work they answer.
#[derive(Debug, Clone)]
pub struct Computed {
    /// What was computed (the parameters of every case).
    pub work: Work,
    /// The results.
    pub answer: Answer,
}

/// Work asked for and not answered yet: the event loop's view worker
/// does it.
#[derive(Debug, Clone, PartialEq)]
pub struct Pending {
    /// This request's id: an answer with another id is stale.
    pub id: u64,
    /// What to compute.
    pub work: Work,
    /// How many of its cases are done (from the worker's progress).
    pub done: usize,
}

/// A view worker's answer.
#[derive(Debug, Clone)]
pub struct ViewsDone {
    /// The [`Pending::id`] it answers.
    pub id: u64,
    /// The results.
    pub answer: Answer,
}

/// The summary figures the heat map can shade: every numeric column of a
/// sweep ([`sweep::column_names`]; the verdict is shown per cell instead),
/// with its unit.
pub fn figures() -> Vec<(String, &'static str)> {
    sweep::column_names()
        .into_iter()
        .filter(|(n, _)| n != "flex_valid")
        .collect()
}

/// `p` with the surface at `rx` m inclined at `alpha` deg, checked.
pub fn at(p: &Params, rx: f64, alpha: f64) -> Result<Checked, ParamError> {
    let mut q = p.clone();
    q.set("surface.rx", Value::Real(rx))?;
    q.set("surface.alpha_deg", Value::Real(alpha))?;
    q.check()
}

/// The cases of a compare view, in the order they are drawn: the alphas of
/// the current rx; the grid row by row (rx slowest); edited then loaded.
pub fn compare_cases(app: &App, view: View) -> Vec<Checked> {
    let p = &app.doc.params;
    match view {
        View::Alphas => PAPER_ALPHAS
            .iter()
            .filter_map(|a| at(p, p.surface.rx, *a).ok())
            .collect(),
        View::Grid => PAPER_RX
            .iter()
            .flat_map(|rx| PAPER_ALPHAS.iter().map(move |a| (*rx, *a)))
            .filter_map(|(rx, a)| at(p, rx, a).ok())
            .collect(),
        View::Loaded => vec![p.clone(), app.doc.baseline.clone()],
        View::Single | View::HeatMap | View::Forward => Vec::new(),
    }
}

/// The heat map's sweep of the current parameters, over a grid of
/// `rows` values of rx by `cols` values of alpha.
pub fn map_sweep(p: &Params, rows: usize, cols: usize) -> Option<Sweep> {
    let axis =
        |key: &str, (a, b): (f64, f64), n: usize| Axis::parse(&format!("{key}={a}:{b}:{n}")).ok();
    let axes = vec![
        axis("surface.rx", MAP_RX, rows)?,
        axis("surface.alpha_deg", MAP_ALPHA, cols)?,
    ];
    Sweep::new(p.clone(), axes).ok()
}

/// What the view shown needs computed, if anything (asked for by
/// [`super::jobs::reconcile`]). Worked out again only when what it depends
/// on changes (the view, the screen's size, the parameters and the ones
/// loaded): the heat map's sweep checks every one of its cases, and this is
/// asked after every message and at every draw.
pub fn wanted(app: &App) -> Option<Work> {
    let key = WantKey {
        view: app.ui.view,
        size: app.ui.size,
        params: app.doc.params.clone(),
        baseline: app.doc.baseline.clone(),
    };
    let mut memo = app.jobs.wanted_memo.borrow_mut();
    match memo.as_ref() {
        Some((k, work)) if *k == key => work.clone(),
        _ => {
            let work = work_of(app);
            *memo = Some((key, work.clone()));
            work
        }
    }
}

/// What [`wanted`] depends on.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct WantKey {
    view: View,
    size: (u16, u16),
    params: Checked,
    baseline: Checked,
}

/// What the view shown needs computed, worked out.
fn work_of(app: &App) -> Option<Work> {
    match app.ui.view {
        View::Single => None,
        View::HeatMap => {
            let (rows, cols) = heatmap::grid_size(app.ui.size.0, app.ui.size.1)?;
            map_sweep(&app.doc.params, rows, cols).map(|s| Work::Map(Box::new(s)))
        }
        View::Forward => Some(Work::Forward(Box::new(app.doc.params.clone()))),
        v => Some(Work::Cases(compare_cases(app, v))),
    }
}

/// The results held for the view shown, if they answer its work for the
/// current parameters (never results of older ones).
pub fn current(app: &App) -> Option<&Computed> {
    let want = wanted(app)?;
    let held = match want {
        Work::Cases(_) => app.results.compare.as_ref(),
        Work::Map(_) => app.results.map.as_ref(),
        Work::Forward(_) => app.results.forward.as_ref(),
    }?;
    (held.work == want).then_some(held)
}

/// While a compare view's cases for the current parameters are being
/// computed by the worker: the results held for the same view (as many
/// cases) of the parameters before, which the view shows marked as such
/// until the new ones come, as the charts show the last run. None for the
/// heat map, which never shows a map of other parameters.
pub fn previous(app: &App) -> Option<&Computed> {
    let Some(Work::Cases(want)) = wanted(app) else {
        return None;
    };
    app.jobs.view.as_ref()?;
    let held = app.results.compare.as_ref()?;
    match &held.work {
        Work::Cases(had) if had.len() == want.len() && *had != want => Some(held),
        _ => None,
    }
}

/// Solve `cases` one after the other in `ws`, calling `go_on` with how many
/// are done after each; None as soon as it returns false.
pub fn solve_cases(
    cases: &[Checked],
    ws: &mut Workspace,
    go_on: &dyn Fn(usize) -> bool,
) -> Option<Vec<CaseRun>> {
    let mut out = Vec::with_capacity(cases.len());
    for (k, p) in cases.iter().enumerate() {
        let mut sol = Solution::default();
        out.push(engine::solve_with(p, ws, &mut sol).map(|()| sol));
        if !go_on(k + 1) {
            return None;
        }
    }
    Some(out)
}

/// The forward check of `p`: solve it in `ws`, then feed each torque set
/// of [`forward_sets`] to the arm, calling `go_on` with how many sets are
/// done after each; None as soon as it returns false (a simulation of one
/// set cannot be stopped inside: it takes some 30 ms in a release build).
pub fn forward_check(
    p: &Checked,
    ws: &mut Workspace,
    go_on: &dyn Fn(usize) -> bool,
) -> Option<ForwardRun> {
    let mut sol = Solution::default();
    if let Err(e) = engine::solve_with(p, ws, &mut sol) {
        return Some(Err(e.into()));
    }
    let mut whole: Option<Simulation> = None;
    for (k, set) in forward_sets(p).iter().enumerate() {
        match simulate::simulate(p, &sol, &[*set], None) {
            Ok(sim) => match whole.as_mut() {
                Some(w) => w.runs.extend(sim.runs),
                None => whole = Some(sim),
            },
            Err(error) => {
                return Some(Err(ForwardError::Simulate {
                    set: set.word(),
                    error,
                }))
            }
        }
        if !go_on(k + 1) {
            return None;
        }
    }
    whole.map(Ok)
}

/// Do `work`: the compare cases in `ws`, a sweep on every core, the
/// forward check in `ws`. `go_on` is called with how many cases are done
/// after each one (from any thread); None once it has returned false.
pub fn compute(
    work: &Work,
    ws: &mut Workspace,
    go_on: &(dyn Fn(usize) -> bool + Sync),
) -> Option<Answer> {
    match work {
        Work::Cases(cases) => solve_cases(cases, ws, go_on).map(Answer::Cases),
        Work::Forward(p) => forward_check(p, ws, go_on).map(|r| Answer::Forward(Box::new(r))),
        Work::Map(sweep) => {
            let done = std::sync::atomic::AtomicUsize::new(0);
            sweep
                .run_while(&|| go_on(done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1))
                .map(Answer::Map)
        }
    }
}

impl App {
    /// Hold `answer` for `work`, where it belongs.
    fn hold(&mut self, work: Work, answer: Answer) {
        let slot = match answer {
            Answer::Map(_) => &mut self.results.map,
            Answer::Cases(_) => &mut self.results.compare,
            Answer::Forward(_) => &mut self.results.forward,
        };
        *slot = Some(Computed { work, answer });
    }
}

/// The view worker's answer: held if it answers the pending request, else
/// dropped (its parameters are no longer current).
pub(super) fn done(app: &mut App, d: ViewsDone) {
    match app.jobs.view.take() {
        Some(p) if p.id == d.id => app.hold(p.work, d.answer),
        other => app.jobs.view = other,
    }
}

/// The view worker's progress on request `id`.
pub(super) fn progress(app: &mut App, id: u64, done: usize) {
    if let Some(p) = app.jobs.view.as_mut().filter(|p| p.id == id) {
        p.done = done;
    }
}

/// Show `view` (from `c`, `g`, `v` or Esc); the heat map's cursor starts on
/// the current case.
pub(super) fn show(app: &mut App, view: View) {
    if view == View::HeatMap && app.ui.view != View::HeatMap {
        app.ui.cell = (app.doc.params.surface.rx, app.doc.params.surface.alpha_deg);
    }
    app.ui.view = view;
}

/// A key in the heat map: the arrows and hjkl move the cursor, Enter loads
/// its case, Tab and Shift-Tab change the figure. Other keys are given back.
pub(super) fn heat_map_key(app: &mut App, msg: Msg) -> Option<Msg> {
    let Some((rows, cols)) = heatmap::grid_size(app.ui.size.0, app.ui.size.1) else {
        return Some(msg);
    };
    let Some(sweep) = map_sweep(&app.doc.params, rows, cols) else {
        return Some(msg);
    };
    let (r, c) = cell_index(&sweep, app.ui.cell);
    let n_fig = figures().len().max(1);
    let moved = |i: usize, by: i32, n: usize| {
        (i as i64 + i64::from(by)).clamp(0, (n as i64 - 1).max(0)) as usize
    };
    let (r, c) = match msg {
        Msg::Up => (moved(r, -1, rows), c),
        Msg::Down => (moved(r, 1, rows), c),
        Msg::Step(n) => (r, moved(c, n, cols)),
        Msg::NextPanel => {
            app.ui.figure = (app.ui.figure + 1) % n_fig;
            return None;
        }
        Msg::PrevPanel => {
            app.ui.figure = (app.ui.figure + n_fig - 1) % n_fig;
            return None;
        }
        Msg::Enter => {
            load_cell(app, &sweep, r, c);
            return None;
        }
        other => return Some(other),
    };
    app.ui.cell = (sweep.axes[0].values[r], sweep.axes[1].values[c]);
    None
}

/// The (row, column) of the cell of `sweep` nearest `(rx, alpha)`.
pub fn cell_index(sweep: &Sweep, (rx, alpha): (f64, f64)) -> (usize, usize) {
    let nearest = |values: &[f64], v: f64| {
        values
            .iter()
            .enumerate()
            .min_by(|a, b| (a.1 - v).abs().total_cmp(&(b.1 - v).abs()))
            .map_or(0, |(i, _)| i)
    };
    let axis = |k: usize| sweep.axes.get(k).map_or(&[][..], |a| a.values.as_slice());
    (nearest(axis(0), rx), nearest(axis(1), alpha))
}

/// Load the case of cell (`r`, `c`) into the panels, as one edit `u` takes
/// back, and go back to the single case.
fn load_cell(app: &mut App, sweep: &Sweep, r: usize, c: usize) {
    let (rx, alpha) = (sweep.axes[0].values[r], sweep.axes[1].values[c]);
    match at(&app.doc.params, rx, alpha) {
        Ok(p) => {
            let same = p == app.doc.params;
            app.accept(p);
            app.ui.view = View::Single;
            app.info(if same {
                format!(
                    "rx = {} m, alpha = {} deg is the case loaded already",
                    crate::format::short(rx),
                    crate::format::short(alpha)
                )
            } else {
                format!(
                    "loaded the cell rx = {} m, alpha = {} deg (u undoes)",
                    crate::format::short(rx),
                    crate::format::short(alpha)
                )
            });
        }
        Err(e) => app.error(e),
    }
}

#[cfg(test)]
#[path = "views_tests.rs"]
mod tests;
