//! The event loop's executor: the file I/O at once, every solve on the
//! solver thread and every view's work on the view thread (nothing is
//! computed on the thread that reads keys and signals), the terminal's
//! effects on the terminal, which it owns, with the frame last drawn and
//! where the mouse can point in it.

use super::app::{self, App, Effect, JobKind, Msg, Quit, ViewsDone, Work};
use super::executor::Executor;
use super::theme::Capabilities;
use super::view::layout::Hits;
use super::worker::{Answer, Worker};
use super::{perform, restore, send, MOUSE_OFF, MOUSE_ON};
use crate::engine::{SolveError, Workspace};
use crate::params::Checked;
use ratatui::buffer::Buffer;
use ratatui::crossterm::execute;
use ratatui::crossterm::terminal::{enable_raw_mode, Clear, ClearType, EnterAlternateScreen};
use ratatui::layout::Rect;
use ratatui::prelude::CrosstermBackend;
use ratatui::Terminal;
use std::io::{self, Stdout};
use std::sync::Arc;

/// The terminal, the workers, and how the workbench asked to quit.
pub(crate) struct Program {
    terminal: Terminal<CrosstermBackend<Stdout>>,
    caps: Capabilities,
    /// The frame on the screen (None: to be drawn whole).
    shown: Option<Buffer>,
    /// Where the mouse can point in it.
    pub(crate) hits: Hits,
    solver: Worker<Checked>,
    views: Worker<Work>,
    /// Where the workers' messages go.
    answer: Answer,
    /// How the workbench asked to quit, once it has.
    pub(crate) quit: Option<Quit>,
}

impl Program {
    /// Take over `terminal` (set up), with workers that send their
    /// messages through `answer`.
    pub(crate) fn new(
        terminal: Terminal<CrosstermBackend<Stdout>>,
        caps: Capabilities,
        answer: Answer,
    ) -> io::Result<Program> {
        Ok(Program {
            terminal,
            caps,
            shown: None,
            hits: Hits::default(),
            solver: spawn_solver(Arc::clone(&answer))?,
            views: spawn_views(Arc::clone(&answer))?,
            answer,
            quit: None,
        })
    }

    /// The terminal's size (columns, rows).
    pub(crate) fn size(&self) -> io::Result<(u16, u16)> {
        let s = self.terminal.size()?;
        Ok((s.width, s.height))
    }

    /// Draw `app`, only if its frame differs from the one on the screen:
    /// an idle workbench sends nothing (over SSH, not a packet).
    pub(crate) fn draw(&mut self, app: &App) -> io::Result<()> {
        let (w, h) = self.size()?;
        let area = Rect::new(0, 0, w, h);
        let mut frame = Buffer::empty(area);
        let hits = super::view::render_recorded(app, area, &mut frame, self.caps);
        if self.shown.as_ref() == Some(&frame) {
            return Ok(());
        }
        let mut drawn = true;
        self.terminal.draw(|f| {
            // the frame just drawn, unless the terminal was resized since
            // (then the next turn draws it for the new size)
            if f.area() == area {
                f.buffer_mut().clone_from(&frame);
            } else {
                drawn = false;
            }
        })?;
        if drawn {
            self.hits = hits;
            self.shown = Some(frame);
        } else {
            // the screen was cleared for the new size: nothing to point at
            self.hits = Hits::default();
            self.shown = None;
        }
        Ok(())
    }

    /// Repaint every cell on the next draw, without asking the terminal
    /// where its cursor is (Terminal::clear does, and the input thread
    /// would take the answer; a slow link may not give it in time).
    fn repaint(&mut self) -> io::Result<()> {
        let (w, h) = self.size()?;
        self.terminal.resize(Rect::new(0, 0, w, h))?;
        self.shown = None;
        Ok(())
    }

    /// Set the terminal up again after the shell had it: raw mode, the
    /// alternate screen cleared, the mouse as asked, every cell repainted.
    fn resume(&mut self, mouse: bool) -> io::Result<()> {
        enable_raw_mode()?;
        execute!(io::stdout(), EnterAlternateScreen, Clear(ClearType::All))?;
        send(if mouse { MOUSE_ON } else { MOUSE_OFF })?;
        self.repaint()
    }

    /// Hand `job` (request `id`) to a worker, starting a new one in place
    /// of one that is gone; the message that says it is lost if none can
    /// be started.
    fn hand<J: Send + 'static>(
        worker: &mut Worker<J>,
        id: u64,
        job: J,
        kind: JobKind,
        spawn: impl Fn() -> io::Result<Worker<J>>,
    ) -> Option<Msg> {
        let job = match worker.send_or_return(id, job) {
            Ok(()) => return None,
            Err(job) => job,
        };
        match spawn() {
            Ok(fresh) => {
                *worker = fresh;
                worker
                    .send_or_return(id, job)
                    .err()
                    .map(|_| Msg::JobLost(kind, id))
            }
            Err(_) => Some(Msg::JobLost(kind, id)),
        }
    }
}

impl Executor for Program {
    fn execute(&mut self, effect: Effect) -> io::Result<Option<Msg>> {
        let effect = match perform::file(effect) {
            Ok(answer) => return Ok(Some(answer)),
            Err(other) => *other,
        };
        let answer = Arc::clone(&self.answer);
        Ok(match effect {
            Effect::Solve(job) => Self::hand(
                &mut self.solver,
                job.generation,
                job.params,
                JobKind::Solve,
                || spawn_solver(Arc::clone(&answer)),
            ),
            Effect::ComputeView(job) => {
                Self::hand(&mut self.views, job.id, job.work, JobKind::View, || {
                    spawn_views(Arc::clone(&answer))
                })
            }
            Effect::CancelSolve => {
                self.solver.cancel();
                None
            }
            Effect::CancelView => {
                self.views.cancel();
                None
            }
            Effect::MouseCapture(on) => {
                send(if on { MOUSE_ON } else { MOUSE_OFF })?;
                None
            }
            Effect::Redraw => {
                self.repaint()?;
                None
            }
            Effect::Suspend => {
                restore();
                // what SIGTSTP would do by default (SIGSTOP cannot be
                // caught); `fg` sends SIGCONT, which comes back as
                // Msg::Continued and sets the terminal up again
                let _ = signal_hook::low_level::raise(signal_hook::consts::SIGSTOP);
                None
            }
            Effect::Resume { mouse } => {
                self.resume(mouse)?;
                None
            }
            Effect::Quit(q) => {
                self.quit = Some(q);
                None
            }
            Effect::FindPresets(_)
            | Effect::ReadPreset(_)
            | Effect::TakeRecovered(_)
            | Effect::WriteFile(_) => None,
        })
    }
}

/// The solver thread: each job is a solve of the parameters for its
/// generation, stopped part-way when a newer one is asked for.
fn spawn_solver(answer: Answer) -> io::Result<Worker<Checked>> {
    let mut ws = Workspace::default();
    let mut frequency = app::ArmFrequency::default();
    Worker::spawn(
        "solver",
        JobKind::Solve,
        move |generation, params, stop, _| {
            ws.stop = stop.clone();
            let job = app::SolveJob { generation, params };
            let solved = app::run_solve(job, &mut ws, &mut frequency);
            match solved.solution {
                Err(SolveError::Stopped) => None,
                _ => Some(Msg::Solved(Box::new(solved))),
            }
        },
        answer,
    )
}

/// The view thread: each job is a view's work, its progress sent after
/// each case, stopped between cases (and inside a case's solve) when newer
/// work is asked for.
fn spawn_views(answer: Answer) -> io::Result<Worker<Work>> {
    let mut ws = Workspace::default();
    Worker::spawn(
        "views",
        JobKind::View,
        move |id, work, stop, answer| {
            ws.stop = stop.clone();
            let go_on = |done: usize| {
                answer(Msg::ViewsProgress(id, done));
                !stop.requested()
            };
            app::compute(&work, &mut ws, &go_on)
                .map(|answer| Msg::ViewsDone(Box::new(ViewsDone { id, answer })))
        },
        answer,
    )
}
