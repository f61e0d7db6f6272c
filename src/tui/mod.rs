//! The terminal workbench: set the terminal up, run the event loop, restore
//! the terminal on quit, on error and on panic.
//!
//! State and its changes live in [`app`] (no terminal or file I/O), drawing
//! in [`view`] (a pure function of the state), the key mapping in [`keys`].
//! This file is the thin loop around them: wait for a key, a signal or a
//! worker's answer (with a timeout, so that playback animates), turn it into
//! a [`app::Msg`], [`dispatch`] it ([`app::update`], then the file I/O it
//! asks for, answered by messages), draw. Every solve goes to the solver
//! thread, and every compare view, heat map and forward check to the view
//! worker ([`view_worker`]): nothing is computed on the thread that reads
//! keys and signals, so `q`, Ctrl-C and every signal are answered at once
//! whatever runs. Ctrl-Z and SIGTSTP suspend with the terminal restored;
//! SIGCONT sets it up again.
//!
//! Terminal events are read on a thread of their own. crossterm's reader
//! spins without returning once the terminal is gone (crossterm issue #793:
//! a hung-up tty stays readable and reads nothing), so the loop itself must
//! never wait inside it: it waits on the input thread's channel, and at every
//! turn it looks for a signal and for a hung-up terminal (a dropped SSH
//! connection or a closed tmux pane, where no SIGHUP need arrive).

pub mod app;
pub mod keys;
mod perform;
pub mod theme;
pub mod view;
mod view_worker;
mod worker;

pub use perform::dispatch;

use crate::engine::{self, Solution, Workspace};
use crate::params::Checked;
use app::{App, Msg};
use ratatui::crossterm::event::{self, Event, MouseButton, MouseEventKind};
use ratatui::crossterm::execute;
use ratatui::crossterm::terminal::{
    disable_raw_mode, enable_raw_mode, EnterAlternateScreen, LeaveAlternateScreen,
};
use ratatui::prelude::CrosstermBackend;
use ratatui::Terminal;
use std::io::{self, Stdout};
use std::os::fd::AsFd;
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{mpsc, Arc};
use std::time::{Duration, Instant};
use worker::Worker;

/// Frame period while playing.
const FRAME: Duration = Duration::from_millis(33);
/// Poll timeout while idle.
const IDLE: Duration = Duration::from_millis(250);

/// What wakes the event loop: it waits on one channel for all of them, so
/// that a key, a signal or a finished job is answered at once.
enum Wake {
    /// A terminal event, or the error that ends them.
    Input(io::Result<Event>),
    /// A signal: a terminating one (noted in the loop's flag too), SIGTSTP
    /// or SIGCONT.
    Signal(i32),
    /// A worker has answered.
    Answer,
}

/// The workbench was ended by a signal.
#[derive(Debug)]
pub struct Interrupted {
    /// The signal's number.
    pub signal: i32,
    /// Where the unsaved edits were written, if there were any.
    pub recovered: Option<PathBuf>,
    /// Why they could not be written, if they could not.
    pub error: Option<String>,
}

impl std::fmt::Display for Interrupted {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "interrupted by {}",
            crate::atomic::signal_name(self.signal)
        )?;
        match (&self.recovered, &self.error) {
            (Some(p), _) => write!(
                f,
                "; the unsaved edits are kept in {} (the next start offers them: R)",
                p.display()
            ),
            (None, Some(e)) => write!(f, "; the unsaved edits could not be kept: {e}"),
            (None, None) => Ok(()),
        }
    }
}

impl std::error::Error for Interrupted {}

/// Open the workbench `app` (see [`App::new`]; its colours as `app.color`
/// says, see [`app::ColorMode::choose`]); returns when the user quits, or with
/// [`Interrupted`] when a signal ends it.
pub fn run(mut app: App) -> anyhow::Result<()> {
    app.background = true;
    // what this terminal can show: the screens are brought down to it
    let caps = theme::Capabilities::from_env(|k| std::env::var(k).ok());
    caps.install();
    if caps.colors == 0 {
        app.color = app::ColorMode::None;
    }
    if let Ok(cwd) = std::env::current_dir() {
        app.cwd = cwd;
    }
    // a terminating signal is noted here and acted on by the event loop,
    // which then returns through the same restore as a quit, the edits
    // kept; a second one while the first waits to be acted on ends the
    // program at once, as by default (a stuck loop never makes it deaf)
    let signal = Arc::new(AtomicUsize::new(0));
    let armed = Arc::new(std::sync::atomic::AtomicBool::new(false));
    for s in crate::atomic::signals_to_handle() {
        signal_hook::flag::register_conditional_default(s, Arc::clone(&armed))?;
        signal_hook::flag::register(s, Arc::clone(&armed))?;
        signal_hook::flag::register_usize(s, Arc::clone(&signal), s as usize)?;
    }
    install_panic_hook();
    let mut terminal = setup().inspect_err(|_| restore())?;
    let result = event_loop(&mut terminal, &mut app, &signal);
    // a hang-up can first show as a failed write to the terminal, with or
    // without a SIGHUP
    let hung_up = result.is_err() && terminal_hung_up();
    // ratatui's Terminal shows the cursor when dropped and reports a failure
    // with eprintln!, which panics once stderr is a terminal that has gone:
    // restore() shows the cursor itself, ignoring what cannot be written
    std::mem::forget(terminal);
    restore();
    let s = match signal.load(Ordering::Relaxed) {
        0 if hung_up => signal_hook::consts::SIGHUP as usize,
        s => s,
    };
    match result {
        Err(e) if s != 0 && e.downcast_ref::<Interrupted>().is_none() => {
            Err(keep_edits(&app, s as i32).into())
        }
        r => r,
    }
}

/// Keep `app`'s unsaved edits in the state directory (when it has any).
fn keep_edits(app: &App, signal: i32) -> Interrupted {
    let mut out = Interrupted {
        signal,
        recovered: None,
        error: None,
    };
    if app.modified() {
        match crate::presets::recovery::state_dir() {
            Some(dir) => match crate::presets::recovery::save(&dir, &app.params, &app.origin) {
                Ok(path) => out.recovered = Some(path),
                Err(e) => out.error = Some(format!("{}: {e}", dir.display())),
            },
            None => out.error = Some("neither XDG_STATE_HOME nor HOME is set".to_string()),
        }
    }
    out
}

/// The mouse reports the workbench uses: clicks (1000), drags with a button
/// held (1002), in the SGR encoding (1006). Not crossterm's
/// `EnableMouseCapture`, which also asks for every motion without a button
/// (1003: a report up the line at each hover) and the urxvt encoding (1015).
const MOUSE_ON: &str = "\x1b[?1000h\x1b[?1002h\x1b[?1006h";
/// The same turned off, in the reverse order; 1003 and 1015 too, in case
/// an earlier program left them on.
const MOUSE_OFF: &str = "\x1b[?1006l\x1b[?1015l\x1b[?1003l\x1b[?1002l\x1b[?1000l";

/// Write `seq` to the terminal now.
fn send(seq: &str) -> io::Result<()> {
    use std::io::Write;
    let mut out = io::stdout();
    out.write_all(seq.as_bytes())?;
    out.flush()
}

fn setup() -> io::Result<Terminal<CrosstermBackend<Stdout>>> {
    use ratatui::crossterm::terminal::{Clear, ClearType};
    enable_raw_mode()?;
    // the alternate screen cleared: a session that dropped may have left
    // it full of its last frame, which would show through the new frame's
    // blank cells (cleared with `\e[2J`, not Terminal::clear, which asks
    // the terminal where its cursor is and the input thread would take
    // the answer)
    execute!(io::stdout(), EnterAlternateScreen, Clear(ClearType::All))?;
    send(MOUSE_ON)?;
    Terminal::new(CrosstermBackend::new(io::stdout()))
}

/// Put the terminal back as it was: mouse capture off, main screen, cooked
/// mode, cursor shown. Safe to call more than once.
pub fn restore() {
    let _ = send(MOUSE_OFF);
    let _ = execute!(
        io::stdout(),
        LeaveAlternateScreen,
        ratatui::crossterm::cursor::Show
    );
    let _ = disable_raw_mode();
}

fn install_panic_hook() {
    let previous = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        // only the main thread owns the terminal: a panic in the solver
        // thread is reported on the status line by the event loop
        if std::thread::current().name() == Some("main") {
            restore();
            previous(info);
        }
    }));
}

struct Job {
    generation: u64,
    params: Checked,
}

/// A thread that solves the jobs it is sent, reusing its buffers, and
/// wakes the loop through `wake` with each answer.
fn spawn_solver(wake: mpsc::Sender<Wake>) -> io::Result<Worker<Job, app::Solved>> {
    let mut ws = Workspace::default();
    let mut frequency = app::ArmFrequency::default();
    Worker::spawn(
        "solver",
        move |job: Job| {
            let start = Instant::now();
            let mut solution = Solution::default();
            let solution =
                engine::solve_with(&job.params, &mut ws, &mut solution).map(|()| solution);
            let arm_omega1 = frequency.of(&job.params);
            Some(app::Solved {
                generation: job.generation,
                params: job.params,
                solution,
                arm_omega1,
                elapsed: start.elapsed(),
            })
        },
        move || {
            let _ = wake.send(Wake::Answer);
        },
    )
}

fn event_loop(
    terminal: &mut Terminal<CrosstermBackend<Stdout>>,
    app: &mut App,
    signal: &AtomicUsize,
) -> anyhow::Result<()> {
    let (wake, woken) = mpsc::channel();
    let solver = spawn_solver(wake.clone())?;
    let views = {
        let wake = wake.clone();
        view_worker::ViewWorker::spawn(move || {
            let _ = wake.send(Wake::Answer);
        })?
    };
    spawn_signals(wake.clone())?;
    spawn_input(wake)?;
    let mut in_flight: Option<u64> = None;
    // the view request sent to the view worker, and its progress shown
    let mut views_sent: Option<(u64, usize)> = None;
    let mut mouse_on = true;
    // the frame on the screen (None: to be drawn whole)
    let mut shown: Option<ratatui::buffer::Buffer> = None;
    let size = terminal.size()?;
    dispatch(app, Msg::Resize(size.width, size.height));
    let mut last = Instant::now();
    loop {
        if app.mouse_capture != mouse_on {
            if app.mouse_capture {
                send(MOUSE_ON)?;
            } else {
                send(MOUSE_OFF)?;
            }
            mouse_on = app.mouse_capture;
        }
        // drawn only when the frame differs from the one shown: an idle
        // workbench sends nothing (over SSH, not a packet)
        let size = terminal.size()?;
        let area = ratatui::layout::Rect::new(0, 0, size.width, size.height);
        let mut frame = ratatui::buffer::Buffer::empty(area);
        ratatui::widgets::Widget::render(&*app, area, &mut frame);
        if shown.as_ref() != Some(&frame) {
            terminal.draw(|f| {
                // the frame just drawn, unless the terminal was resized since
                if f.area() == area {
                    f.buffer_mut().clone_from(&frame);
                } else {
                    f.render_widget(&*app, f.area());
                }
            })?;
            shown = Some(frame);
        }
        // test builds only: lets the pty test check that a panic restores
        // the terminal
        #[cfg(debug_assertions)]
        if std::env::var_os("FLEXARM_TEST_PANIC").is_some() {
            panic!("FLEXARM_TEST_PANIC is set: testing the panic hook");
        }
        if app.quit {
            // Ctrl-C in the quit question: the edits kept, as a SIGINT keeps them
            return match app.keep_edits {
                true => Err(keep_edits(app, signal_hook::consts::SIGINT).into()),
                false => Ok(()),
            };
        }
        let s = signal.load(Ordering::Relaxed);
        if s != 0 {
            return Err(keep_edits(app, s as i32).into());
        }
        if terminal_hung_up() {
            return Err(keep_edits(app, signal_hook::consts::SIGHUP).into());
        }
        if app.pending && in_flight.is_none() {
            let job = Job {
                generation: app.generation,
                params: app.params.clone(),
            };
            if solver.send(job) {
                in_flight = Some(app.generation);
            } else {
                solver_lost(app);
            }
        }
        views_sent = send_views(app, &views, views_sent);
        // answers and signals wake the loop themselves; the frame period
        // while playing, or while a view job's progress is shown
        let timeout = if app.playing || views_sent.is_some() {
            FRAME
        } else {
            IDLE
        };
        let mut next = match woken.recv_timeout(timeout) {
            Ok(wake) => Some(wake),
            Err(mpsc::RecvTimeoutError::Timeout) => None,
            Err(mpsc::RecvTimeoutError::Disconnected) => {
                anyhow::bail!("the terminal's input ended")
            }
        };
        // take what is queued before drawing again
        while let Some(wake) = next.take() {
            let msg = match wake {
                Wake::Input(event) => to_msg(event?, app),
                Wake::Signal(s) if s == signal_hook::consts::SIGTSTP => Some(Msg::Suspend),
                Wake::Signal(s) if s == signal_hook::consts::SIGCONT => {
                    // continued after a stop this loop did not make (SIGSTOP
                    // from outside): the shell has had the terminal
                    resume(terminal, app)?;
                    shown = None;
                    None
                }
                // terminating: noted in `signal`, acted on at the loop's top
                Wake::Signal(_) => break,
                Wake::Answer => None,
            };
            match msg {
                // Ctrl-L: clear, and repaint every cell on the next draw
                // (resize does that without asking the terminal for its
                // cursor, an answer a slow link may not give in time)
                Some(Msg::Redraw) => {
                    let size = terminal.size()?;
                    terminal.resize(ratatui::layout::Rect::new(0, 0, size.width, size.height))?;
                    shown = None;
                }
                Some(Msg::Suspend) => {
                    suspend(terminal, app)?;
                    shown = None;
                }
                Some(msg) => dispatch(app, msg),
                None => {}
            }
            if !app.quit {
                next = woken.try_recv().ok();
            }
        }
        let (solved, gone) = solver.answers();
        for s in solved {
            in_flight = None;
            dispatch(app, Msg::Solved(Box::new(s)));
        }
        if gone && in_flight.take().is_some() {
            solver_lost(app);
        }
        views_sent = views_answered(app, &views, views_sent);
        let now = Instant::now();
        dispatch(app, Msg::Tick(now - last));
        last = now;
    }
}

/// Hand the view worker the request the state waits for, if it is new, or
/// stop it when nothing is waited for; the request in flight after.
fn send_views(
    app: &mut App,
    views: &view_worker::ViewWorker,
    sent: Option<(u64, usize)>,
) -> Option<(u64, usize)> {
    match (&app.views.pending, sent) {
        (Some(p), Some((id, _))) if p.id == id => sent,
        (Some(p), _) => {
            if views.send(p.id, p.work.clone()) {
                Some((p.id, 0))
            } else {
                views_lost(app);
                None
            }
        }
        (None, Some(_)) => {
            views.cancel();
            None
        }
        (None, None) => None,
    }
}

/// Pass on the view worker's answers and its progress on the request in
/// flight; the request still in flight after.
fn views_answered(
    app: &mut App,
    views: &view_worker::ViewWorker,
    mut sent: Option<(u64, usize)>,
) -> Option<(u64, usize)> {
    let (answers, gone) = views.answers();
    for d in answers {
        if sent.is_some_and(|(id, _)| id == d.id) {
            sent = None;
        }
        dispatch(app, Msg::ViewsDone(Box::new(d)));
    }
    if gone && sent.take().is_some() {
        views_lost(app);
    }
    if let Some((id, shown)) = sent {
        if let Some(n) = views.progress(id).filter(|n| *n != shown) {
            dispatch(app, Msg::ViewsProgress(id, n));
            sent = Some((id, n));
        }
    }
    sent
}

/// The view worker is gone (it panicked): say so, and compute inline from
/// now on, as for the solver.
fn views_lost(app: &mut App) {
    worker_lost(app, "view worker", "computing");
}

/// Read the terminal's events on a thread of their own, and hand each on,
/// or the error that ends them (see the module's notes).
fn spawn_input(wake: mpsc::Sender<Wake>) -> io::Result<()> {
    std::thread::Builder::new()
        .name("input".to_string())
        .spawn(move || loop {
            // with what is already in behind it: Esc and an arrow in one
            // read (a laggy link) are Esc and the arrow (keys::read_batch)
            let (events, failed) =
                match keys::read_batch(event::read, || event::poll(Duration::ZERO)) {
                    Ok(events) => (events.into_iter().map(Ok).collect(), false),
                    Err(e) => (vec![Err(e)], true),
                };
            for event in events {
                if wake.send(Wake::Input(event)).is_err() {
                    return;
                }
            }
            if failed {
                break;
            }
        })?;
    Ok(())
}

/// Hand on every signal the workbench handles, on a thread of its own: the
/// terminating ones (which the loop's flag notes too), SIGTSTP (suspend,
/// with the terminal restored, instead of stopping with it raw) and
/// SIGCONT (continued: the terminal set up again).
fn spawn_signals(wake: mpsc::Sender<Wake>) -> io::Result<()> {
    use signal_hook::consts::{SIGCONT, SIGTSTP};
    let mut handled = crate::atomic::signals_to_handle();
    handled.extend([SIGTSTP, SIGCONT]);
    let mut signals = signal_hook::iterator::Signals::new(handled)?;
    std::thread::Builder::new()
        .name("signals".to_string())
        .spawn(move || {
            for s in signals.forever() {
                if wake.send(Wake::Signal(s)).is_err() {
                    break;
                }
            }
        })?;
    Ok(())
}

/// Suspend to the shell, as Ctrl-Z does in a shell's own programs: the
/// terminal restored, the process stopped; on `fg`, set up and drawn again.
fn suspend(terminal: &mut Terminal<CrosstermBackend<Stdout>>, app: &App) -> io::Result<()> {
    restore();
    // what SIGTSTP would do by default (SIGSTOP cannot be caught)
    let _ = signal_hook::low_level::raise(signal_hook::consts::SIGSTOP);
    resume(terminal, app)
}

/// Set the terminal up again after the shell had it: raw mode, the
/// alternate screen, the mouse as the state wants it, every cell redrawn.
fn resume(terminal: &mut Terminal<CrosstermBackend<Stdout>>, app: &App) -> io::Result<()> {
    enable_raw_mode()?;
    execute!(
        io::stdout(),
        EnterAlternateScreen,
        ratatui::crossterm::terminal::Clear(ratatui::crossterm::terminal::ClearType::All)
    )?;
    if app.mouse_capture {
        send(MOUSE_ON)?;
    }
    // as Ctrl-L: every cell repainted, without asking the terminal where
    // its cursor is (Terminal::clear does, and the input thread would take
    // the answer)
    let size = terminal.size()?;
    terminal.resize(ratatui::layout::Rect::new(0, 0, size.width, size.height))
}

/// True once the terminal has hung up: its input reports a hang-up or an
/// error (read without waiting).
fn terminal_hung_up() -> bool {
    use rustix::event::{poll, PollFd, PollFlags, Timespec};
    let stdin = io::stdin();
    let fd = stdin.as_fd();
    let mut fds = [PollFd::new(&fd, PollFlags::IN)];
    let zero = Timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    match poll(&mut fds, Some(&zero)) {
        Ok(_) => fds[0]
            .revents()
            .intersects(PollFlags::HUP | PollFlags::ERR | PollFlags::NVAL),
        Err(_) => false,
    }
}

/// The solver thread is gone (it panicked): say so, and solve inline from
/// now on.
fn solver_lost(app: &mut App) {
    worker_lost(app, "solver", "solving");
    app.solve_now();
}

/// A worker thread is gone: every solve is done inline from now on, and
/// the status line says so.
fn worker_lost(app: &mut App, worker: &str, doing: &str) {
    app.background = false;
    app.notice = Some(app::Notice::Error(format!(
        "the background {worker} stopped unexpectedly; {doing} inline from now on"
    )));
}

fn to_msg(ev: Event, app: &App) -> Option<Msg> {
    match ev {
        Event::Key(k) => keys::to_msg(&k, app.input_mode()),
        Event::Resize(w, h) => Some(Msg::Resize(w, h)),
        Event::Mouse(m) => {
            let kind = match m.kind {
                MouseEventKind::Down(MouseButton::Left) => app::MouseKind::Down,
                MouseEventKind::Drag(MouseButton::Left) => app::MouseKind::Drag,
                MouseEventKind::ScrollUp => app::MouseKind::ScrollUp,
                MouseEventKind::ScrollDown => app::MouseKind::ScrollDown,
                _ => return None,
            };
            Some(Msg::Mouse(app::Mouse {
                kind,
                column: m.column,
                row: m.row,
            }))
        }
        _ => None,
    }
}
