//! Executors: what performs the effects [`app::update`] asks for, and
//! [`dispatch_with`], which applies a message, has its effects performed
//! and applies the answers that come at once, until none is left.
//!
//! [`Inline`] does everything at once on the calling thread (the tests, and
//! `dispatch`); [`Holding`] holds the jobs for a test to answer late or
//! never; the event loop's (`program.rs`) does the file I/O at once, the
//! solves and the views on worker threads, whose answers come later as
//! messages, and the terminal's effects on the terminal.

use super::app::{self, App, ArmFrequency, Effect, Msg, Quit, ViewsDone};
use super::perform;
use crate::engine::Workspace;
use std::cell::RefCell;
use std::collections::VecDeque;
use std::io;

/// Performs effects.
pub trait Executor {
    /// Perform `effect`; the message that answers it, if the answer is in
    /// at once (a worker's comes later, through the event loop).
    fn execute(&mut self, effect: Effect) -> io::Result<Option<Msg>>;
}

/// Apply `msg`, have `executor` perform the effects it asks for and apply
/// the answers that are in at once, until no effect is left.
pub fn dispatch_with(app: &mut App, msg: Msg, executor: &mut impl Executor) -> io::Result<()> {
    let mut queue = VecDeque::from(app::update(app, msg));
    while let Some(effect) = queue.pop_front() {
        if let Some(answer) = executor.execute(effect)? {
            queue.extend(app::update(app, answer));
        }
    }
    Ok(())
}

/// Apply `msg` with the [`Inline`] executor of this thread: every solve,
/// view and file effect done before it returns. Returns how the workbench
/// asked to quit, if it did.
pub fn dispatch(app: &mut App, msg: Msg) -> Option<Quit> {
    thread_local! {
        static INLINE: RefCell<Inline> = RefCell::new(Inline::default());
    }
    INLINE.with_borrow_mut(|inline| {
        inline.quit = None;
        // the inline executor does not fail
        let _ = dispatch_with(app, msg, inline);
        inline.quit.take()
    })
}

/// The executor that does everything at once, on the calling thread: the
/// solves and the views' work (never stopped), the file I/O; the terminal's
/// effects are noted, not done.
#[derive(Debug, Default)]
pub struct Inline {
    /// The solver's buffers.
    workspace: Workspace,
    /// The arm's frequency, kept while what it depends on is unchanged.
    frequency: ArmFrequency,
    /// How the workbench asked to quit, if it did.
    pub quit: Option<Quit>,
    /// The last mouse capture asked for, if any.
    pub mouse: Option<bool>,
}

impl Executor for Inline {
    fn execute(&mut self, effect: Effect) -> io::Result<Option<Msg>> {
        let effect = match perform::file(effect) {
            Ok(answer) => return Ok(Some(answer)),
            Err(other) => *other,
        };
        Ok(match effect {
            Effect::Solve(job) => {
                let solved = app::run_solve(*job, &mut self.workspace, &mut self.frequency);
                Some(Msg::Solved(Box::new(solved)))
            }
            Effect::ComputeView(job) => app::compute(&job.work, &mut self.workspace, &|_| true)
                .map(|answer| Msg::ViewsDone(Box::new(ViewsDone { id: job.id, answer }))),
            Effect::MouseCapture(on) => {
                self.mouse = Some(on);
                None
            }
            Effect::Quit(q) => {
                self.quit = Some(q);
                None
            }
            Effect::CancelSolve
            | Effect::CancelView
            | Effect::Redraw
            | Effect::Suspend
            | Effect::Resume { .. }
            | Effect::FindPresets(_)
            | Effect::ReadPreset(_)
            | Effect::TakeRecovered(_)
            | Effect::WriteFile(_) => None,
        })
    }
}

/// An executor that holds the jobs (the solves and the views' work) for its
/// caller to answer, in any order or never, and does the rest as
/// [`Inline`] does: for tests of what the workbench shows while a job runs
/// and when answers come late.
#[derive(Debug, Default)]
pub struct Holding {
    /// What does the rest.
    pub inline: Inline,
    /// The solves asked for and not cancelled, oldest first.
    pub solves: Vec<app::SolveJob>,
    /// The views' work asked for and not cancelled, oldest first.
    pub views: Vec<app::ViewJob>,
}

impl Executor for Holding {
    fn execute(&mut self, effect: Effect) -> io::Result<Option<Msg>> {
        match effect {
            Effect::Solve(job) => self.solves.push(*job),
            Effect::ComputeView(job) => self.views.push(job),
            Effect::CancelSolve => self.solves.clear(),
            Effect::CancelView => self.views.clear(),
            other => return self.inline.execute(other),
        }
        Ok(None)
    }
}
