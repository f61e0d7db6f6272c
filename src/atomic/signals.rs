//! Signals during a write: caught only while the write runs, so that it
//! can stop and say what is true; outside a write every terminating signal
//! has its default action (the process ends with 128 + the signal).

use signal_hook::consts::signal::*;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, OnceLock};

/// Every terminating signal a process can handle that comes from outside
/// it. SIGKILL and SIGSTOP cannot be handled; SIGILL, SIGFPE, SIGSEGV,
/// SIGBUS, SIGABRT, SIGTRAP and SIGSYS report faults of the program itself
/// and keep their default action; SIGPIPE stays ignored, as Rust sets it,
/// so that a closed pipe is an error of the write (`| head` ends quietly).
pub const TERMINATING: [i32; 11] = [
    SIGHUP, SIGINT, SIGQUIT, SIGTERM, SIGUSR1, SIGUSR2, SIGALRM, SIGVTALRM, SIGPROF, SIGXCPU,
    SIGXFSZ,
];

/// A signal's name ("SIGTERM").
pub fn name(signal: i32) -> String {
    signal_hook::low_level::signal_name(signal)
        .map_or_else(|| format!("signal {signal}"), str::to_string)
}

/// The handlers, installed once for the process: while `outside` holds,
/// each signal takes its default action; inside a write it is noted in
/// `caught` instead.
struct Handlers {
    caught: Arc<AtomicUsize>,
    outside: Arc<AtomicBool>,
    /// One write at a time holds the handlers.
    held: Mutex<()>,
}

/// A signal whose handler could not be installed.
#[derive(Debug, Clone, thiserror::Error)]
#[error("cannot handle {}: {source}", name(*.signal))]
struct CannotHandle {
    signal: i32,
    source: Arc<std::io::Error>,
}

static HANDLERS: OnceLock<Result<Handlers, CannotHandle>> = OnceLock::new();

fn handlers() -> Result<&'static Handlers, std::io::Error> {
    HANDLERS
        .get_or_init(|| {
            let h = Handlers {
                caught: Arc::new(AtomicUsize::new(0)),
                outside: Arc::new(AtomicBool::new(true)),
                held: Mutex::new(()),
            };
            // a signal the process was started with ignored stays ignored,
            // in a write too
            for s in to_handle() {
                // the default action first: outside a write nothing is noted
                signal_hook::flag::register_conditional_default(s, Arc::clone(&h.outside))
                    .and_then(|_| {
                        signal_hook::flag::register_usize(s, Arc::clone(&h.caught), s as usize)
                    })
                    .map_err(|e| CannotHandle {
                        signal: s,
                        source: Arc::new(e),
                    })?;
            }
            Ok(h)
        })
        .as_ref()
        .map_err(|e| std::io::Error::other(e.clone()))
}

/// The [`TERMINATING`] signals to handle: those the process was not started
/// with ignored (`nohup`'s SIGHUP, a background job's SIGINT), which stay
/// ignored.
pub fn to_handle() -> Vec<i32> {
    let ignored = inherited_ignored();
    TERMINATING
        .into_iter()
        .filter(|s| !ignored.contains(s))
        .collect()
}

/// The signals this process was started with ignored: the `SigIgn` mask
/// of /proc/self/status (none where it cannot be read).
fn inherited_ignored() -> Vec<i32> {
    let mask = std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find_map(|l| l.strip_prefix("SigIgn:"))
                .and_then(|v| u64::from_str_radix(v.trim(), 16).ok())
        })
        .unwrap_or(0);
    (1..64).filter(|s| mask & (1 << (s - 1)) != 0).collect()
}

/// The span of one write: terminating signals are noted, not acted on,
/// until it is dropped. Ask [`Scope::caught`] whether one came.
pub struct Scope {
    handlers: &'static Handlers,
    _held: std::sync::MutexGuard<'static, ()>,
}

impl Scope {
    /// Start catching terminating signals.
    pub fn start() -> Result<Self, std::io::Error> {
        let handlers = handlers()?;
        let held = handlers.held.lock().unwrap_or_else(|e| e.into_inner());
        handlers.caught.store(0, Ordering::SeqCst);
        handlers.outside.store(false, Ordering::SeqCst);
        Ok(Scope {
            handlers,
            _held: held,
        })
    }

    /// The signal caught since the scope started, if any.
    pub fn caught(&self) -> Option<i32> {
        match self.handlers.caught.load(Ordering::SeqCst) {
            0 => None,
            s => Some(s as i32),
        }
    }

    /// End the scope: from here on signals act as by default. Returns the
    /// signal caught during the scope, if any (one that comes after is the
    /// default action's).
    pub fn end(self) -> Option<i32> {
        self.handlers.outside.store(true, Ordering::SeqCst);
        self.caught()
    }
}

impl Drop for Scope {
    fn drop(&mut self) {
        self.handlers.outside.store(true, Ordering::SeqCst);
    }
}
