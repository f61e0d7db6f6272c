//! The jobs: what the workbench has asked to be computed and not had
//! answered yet. After every message, [`reconcile`] compares what the state
//! needs (its parameters solved, the view shown computed, the mouse
//! reported or not) with what has been asked, and returns the effects that
//! ask for the difference: a solve, a view's work, a cancel, the mouse
//! turned on or off. A newer request of a kind replaces the older one
//! (newest wins); an answer to an older one is dropped when it comes.

use super::views::{self, Pending, Work};
use super::{App, Effect, PromptKind};
use crate::params::Checked;
use std::path::PathBuf;

/// A solve asked for: answered by [`super::Msg::Solved`].
#[derive(Debug, Clone, PartialEq)]
pub struct SolveJob {
    /// The parameters' generation ([`Jobs::generation`] when asked).
    pub generation: u64,
    /// What to solve.
    pub params: Checked,
}

/// A view's work asked for: answered by [`super::Msg::ViewsDone`], its
/// progress by [`super::Msg::ViewsProgress`].
#[derive(Debug, Clone, PartialEq)]
pub struct ViewJob {
    /// The request's id ([`Pending::id`]).
    pub id: u64,
    /// What to compute.
    pub work: Work,
}

/// Which kind of job a worker was doing.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JobKind {
    /// A solve of the parameters.
    Solve,
    /// A compare view's cases, the heat map or the forward check.
    View,
}

/// What has been asked and not answered.
#[derive(Debug, Clone, Default)]
pub struct Jobs {
    /// Incremented on every change of the parameters: the generation of
    /// the newest ones.
    pub generation: u64,
    /// The generation of the solve asked for and not answered, if any.
    solve_asked: Option<u64>,
    /// The view's work being computed, if any.
    pub view: Option<Pending>,
    /// The id of the newest view request.
    last_view_id: u64,
    /// View work whose worker stopped unexpectedly on it: not asked again.
    lost_view: Option<Work>,
    /// An export or figure asked for while the current run was still being
    /// computed: written once it is (kind, path, overwrite).
    pub(super) queued_write: Option<(PromptKind, PathBuf, bool)>,
    /// Whether the terminal has been asked to report the mouse.
    mouse_on: bool,
    /// The last work [`views::wanted`] worked out, with what it depends on.
    pub(super) wanted_memo: std::cell::RefCell<Option<(views::WantKey, Option<Work>)>>,
}

impl Jobs {
    /// Jobs of a workbench whose parameters are solved, the mouse reported
    /// as the terminal is set up to.
    pub(super) fn new(mouse_on: bool) -> Jobs {
        Jobs {
            mouse_on,
            ..Jobs::default()
        }
    }
}

/// A solve of `generation` has been answered.
pub(super) fn solve_answered(app: &mut App, generation: u64) {
    if app.jobs.solve_asked == Some(generation) {
        app.jobs.solve_asked = None;
    }
}

/// The effects that ask for what `app` needs and has not asked for: a solve
/// of its parameters, the work of the view shown (or a cancel of work no
/// longer shown), the mouse turned on or off.
pub(super) fn reconcile(app: &mut App) -> Vec<Effect> {
    let mut effects = Vec::new();
    let generation = app.jobs.generation;
    if app.solving() {
        if app.jobs.solve_asked != Some(generation) {
            app.jobs.solve_asked = Some(generation);
            effects.push(Effect::Solve(Box::new(SolveJob {
                generation,
                params: app.doc.params.clone(),
            })));
        }
    } else if app.jobs.solve_asked.take().is_some() {
        // asked for parameters that were given up (a refused run): stop it
        effects.push(Effect::CancelSolve);
    }
    views_wanted(app, &mut effects);
    if app.ui.mouse_capture != app.jobs.mouse_on {
        app.jobs.mouse_on = app.ui.mouse_capture;
        effects.push(Effect::MouseCapture(app.ui.mouse_capture));
    }
    effects
}

/// The view's part of [`reconcile`]: what the view shown needs is held,
/// being computed, or asked for now; work for a view no longer shown, or
/// for older parameters, is cancelled.
fn views_wanted(app: &mut App, effects: &mut Vec<Effect>) {
    let want = views::wanted(app).filter(|_| views::current(app).is_none());
    let Some(want) = want else {
        if app.jobs.view.take().is_some() {
            effects.push(Effect::CancelView);
        }
        return;
    };
    if app.jobs.view.as_ref().is_some_and(|p| p.work == want)
        || app.jobs.lost_view.as_ref() == Some(&want)
    {
        return;
    }
    app.jobs.last_view_id += 1;
    let id = app.jobs.last_view_id;
    app.jobs.view = Some(Pending {
        id,
        work: want.clone(),
        done: 0,
    });
    effects.push(Effect::ComputeView(ViewJob { id, work: want }));
}

/// A worker stopped unexpectedly (it panicked) on job `id` of `kind`. If
/// that is the job asked for, it is given up, said on the status line, and
/// not asked again for the same parameters; if a newer one was asked (it
/// went down with the worker, unanswered), it is asked again, of a new
/// worker.
pub(super) fn lost(app: &mut App, kind: JobKind, id: u64) {
    match kind {
        JobKind::Solve => match app.jobs.solve_asked {
            Some(asked) if asked == id => {
                app.jobs.solve_asked = None;
                if app.solving() {
                    app.refuse_because(
                        "the solver stopped unexpectedly on these parameters (a fault in flexarm)",
                    );
                }
            }
            // asked again at the end of this update
            Some(_) => app.jobs.solve_asked = None,
            None => {}
        },
        JobKind::View => match app.jobs.view.take() {
            Some(p) if p.id == id => {
                app.jobs.lost_view = Some(p.work);
                app.error("the view's computation stopped unexpectedly (a fault in flexarm)");
            }
            // a newer request went down with the worker: asked again
            other => {
                if other.is_some() {
                    app.jobs.view = None;
                }
            }
        },
    }
}

/// True when the view shown cannot be computed: its worker stopped
/// unexpectedly on this very work.
pub fn view_lost(app: &App) -> bool {
    app.jobs.lost_view.is_some() && app.jobs.lost_view == views::wanted(app)
}

/// Do a solve job: the run of its parameters in `ws` with the arm's
/// frequency (kept in `frequency` while what it depends on is unchanged),
/// timed. What the solver thread and the inline executor both do.
pub fn run_solve(
    job: SolveJob,
    ws: &mut crate::engine::Workspace,
    frequency: &mut super::ArmFrequency,
) -> super::Solved {
    let start = std::time::Instant::now();
    let mut solution = crate::engine::Solution::default();
    let solution = crate::engine::solve_with(&job.params, ws, &mut solution).map(|()| solution);
    let arm_omega1 = match &solution {
        Ok(_) => frequency.of(&job.params),
        Err(_) => None,
    };
    super::Solved {
        generation: job.generation,
        params: job.params,
        solution,
        arm_omega1,
        elapsed: start.elapsed(),
    }
}
