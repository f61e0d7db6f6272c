//! The terminal workbench: set the terminal up, run the event loop, restore
//! the terminal on quit, on error and on panic.
//!
//! State and its changes live in [`app`] (no terminal or file I/O, no
//! computation), drawing in [`view`] (a pure function of the state), the
//! key table in [`keys`]. [`app::update`] turns each message into the
//! effects it asks for, and an [`Executor`] performs them ([`dispatch_with`]):
//! the inline one ([`Inline`], [`dispatch`]) for tests; the event loop's
//! (`program.rs`) does the file I/O at once, every solve and every compare
//! view, heat map and forward check on a worker thread (`worker.rs`: newest
//! wins, a replaced job stopped part-way), and the terminal's effects on the
//! terminal. This file is the thin loop around them: wait for a key, a
//! signal or a worker's message (with a timeout, so that playback animates),
//! turn it into a [`app::Msg`], dispatch it, draw when the frame changed.
//! Nothing is computed on the thread that reads keys and signals, so `q`,
//! Ctrl-C and every signal are answered at once whatever runs. Ctrl-Z and
//! SIGTSTP suspend with the terminal restored; SIGCONT sets it up again.
//!
//! Terminal events are read on a thread of their own. crossterm's reader
//! spins without returning once the terminal is gone (crossterm issue #793:
//! a hung-up tty stays readable and reads nothing), so the loop itself must
//! never wait inside it: it waits on the input thread's channel, and at every
//! turn it looks for a signal and for a hung-up terminal (a dropped SSH
//! connection or a closed tmux pane, where no SIGHUP need arrive).

pub mod app;
mod executor;
pub mod keys;
mod perform;
mod program;
pub mod theme;
pub mod view;
mod worker;

pub use executor::{dispatch, dispatch_with, Executor, Holding, Inline};

use app::{App, Msg};
use program::Program;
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
    /// A worker's message: an answer, or progress.
    Answer(Msg),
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
    // what this terminal can show: the screens are brought down to it
    let caps = theme::Capabilities::from_env(|k| std::env::var(k).ok());
    caps.install();
    if caps.colors == 0 {
        app.ui.color = app::ColorMode::None;
    }
    if let Ok(cwd) = std::env::current_dir() {
        app.ui.cwd = cwd;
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
    let terminal = setup().inspect_err(|_| restore())?;
    let (wake, woken) = mpsc::channel();
    let answer: worker::Answer = {
        let wake = wake.clone();
        Arc::new(move |msg| {
            let _ = wake.send(Wake::Answer(msg));
        })
    };
    let result = Program::new(terminal, caps, answer)
        .map_err(anyhow::Error::from)
        .and_then(|mut program| {
            let result = event_loop(&mut program, &mut app, &signal, wake, &woken);
            // ratatui's Terminal shows the cursor when dropped and reports a
            // failure with eprintln!, which panics once stderr is a terminal
            // that has gone: restore() shows the cursor itself, ignoring what
            // cannot be written
            std::mem::forget(program);
            result
        });
    // a hang-up can first show as a failed write to the terminal, with or
    // without a SIGHUP
    let hung_up = result.is_err() && terminal_hung_up();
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
            Some(dir) => {
                match crate::presets::recovery::save(&dir, &app.doc.params, &app.doc.origin) {
                    Ok(path) => out.recovered = Some(path),
                    Err(e) => out.error = Some(format!("{}: {e}", dir.display())),
                }
            }
            None => out.error = Some("neither XDG_STATE_HOME nor HOME is set".to_string()),
        }
    }
    out
}

/// The mouse reports the workbench uses: clicks (1000), drags with a button
/// held (1002), in the SGR encoding (1006). Not crossterm's
/// `EnableMouseCapture`, which also asks for every motion without a button
/// (1003: a report up the line at each hover) and the urxvt encoding (1015).
pub(crate) const MOUSE_ON: &str = "\x1b[?1000h\x1b[?1002h\x1b[?1006h";
/// The same turned off, in the reverse order; 1003 and 1015 too, in case
/// an earlier program left them on.
pub(crate) const MOUSE_OFF: &str = "\x1b[?1006l\x1b[?1015l\x1b[?1003l\x1b[?1002l\x1b[?1000l";

/// Write `seq` to the terminal now.
pub(crate) fn send(seq: &str) -> io::Result<()> {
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
        // only the main thread owns the terminal: a panic in a worker
        // thread is reported on the status line (Msg::JobLost), its
        // message not printed over the screen
        if std::thread::current().name() == Some("main") {
            restore();
            previous(info);
        }
    }));
}

fn event_loop(
    program: &mut Program,
    app: &mut App,
    signal: &AtomicUsize,
    wake: mpsc::Sender<Wake>,
    woken: &mpsc::Receiver<Wake>,
) -> anyhow::Result<()> {
    spawn_signals(wake.clone())?;
    spawn_input(wake)?;
    let (w, h) = program.size()?;
    dispatch_with(app, Msg::Resize(w, h), program)?;
    let mut last = Instant::now();
    loop {
        // drawn at the size the state was laid out for: a resize not yet
        // reported is taken first
        let size = program.size()?;
        if size != app.ui.size {
            dispatch_with(app, Msg::Resize(size.0, size.1), program)?;
        }
        program.draw(app)?;
        // test builds only: lets the pty test check that a panic restores
        // the terminal
        #[cfg(debug_assertions)]
        if std::env::var_os("FLEXARM_TEST_PANIC").is_some() {
            panic!("FLEXARM_TEST_PANIC is set: testing the panic hook");
        }
        match program.quit {
            Some(app::Quit::AsAsked) => return Ok(()),
            // Ctrl-C in the quit question: the edits kept, as a SIGINT keeps them
            Some(app::Quit::KeepingEdits) => {
                return Err(keep_edits(app, signal_hook::consts::SIGINT).into())
            }
            None => {}
        }
        let s = signal.load(Ordering::Relaxed);
        if s != 0 {
            return Err(keep_edits(app, s as i32).into());
        }
        if terminal_hung_up() {
            return Err(keep_edits(app, signal_hook::consts::SIGHUP).into());
        }
        // keys, signals and the workers' messages wake the loop themselves;
        // the frame period while playing
        let timeout = if app.ui.playing { FRAME } else { IDLE };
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
                Wake::Input(event) => to_msg(event?, app, &program.hits),
                Wake::Signal(s) if s == signal_hook::consts::SIGTSTP => Some(Msg::Suspend),
                // continued after a stop (Ctrl-Z, SIGTSTP or a SIGSTOP from
                // outside): the shell has had the terminal
                Wake::Signal(s) if s == signal_hook::consts::SIGCONT => Some(Msg::Continued),
                // terminating: noted in `signal`, acted on at the loop's top
                Wake::Signal(_) => break,
                Wake::Answer(msg) => Some(msg),
            };
            if let Some(msg) = msg {
                // a mouse event behind a resize is looked up in no frame:
                // the one it was aimed at is gone
                if matches!(msg, Msg::Resize(..)) {
                    program.hits = view::layout::Hits::default();
                }
                dispatch_with(app, msg, program)?;
            }
            if program.quit.is_none() {
                next = woken.try_recv().ok();
            }
        }
        let now = Instant::now();
        dispatch_with(app, Msg::Tick(now - last), program)?;
        last = now;
    }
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

/// The message of a terminal event; a mouse event is looked up in the
/// frame on the screen (`hits`).
fn to_msg(ev: Event, app: &App, hits: &view::layout::Hits) -> Option<Msg> {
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
                target: hits.at(m.column, m.row),
            }))
        }
        _ => None,
    }
}
