//! What the commands print on stdout: written whole and flushed, a failed
//! write an error (exit 1), a closed pipe (`| head`) the quiet end.

use super::Failure;
use std::io::Write;
use std::sync::atomic::{AtomicBool, Ordering};

/// Set when the process started with its stdout closed (`>&-`): Rust's
/// runtime then opens /dev/null in its place, which takes every write.
static CLOSED_AT_START: AtomicBool = AtomicBool::new(false);

/// Note that stdout was closed when the process started: every write to it
/// is then an error. The binary looks before Rust's runtime starts.
pub fn closed_at_start() {
    CLOSED_AT_START.store(true, Ordering::Relaxed);
}

/// Stdout closed: noted at the start, or no open descriptor now.
fn closed() -> bool {
    CLOSED_AT_START.load(Ordering::Relaxed) || rustix::io::fcntl_getfd(std::io::stdout()).is_err()
}

/// Refuse to start work whose output has nowhere to go.
pub(super) fn open() -> Result<(), Failure> {
    if closed() {
        return Err(closed_failure());
    }
    Ok(())
}

fn closed_failure() -> Failure {
    Failure {
        code: 1,
        message: "writing to stdout: stdout is closed".to_string(),
    }
}

/// Write to stdout with `fill`, then flush. A closed pipe (`| head`) ends
/// the writing quietly; any other failure is one line, exit 1.
pub(super) fn write_with(
    fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<(), Failure> {
    open()?;
    let stdout = std::io::stdout();
    let mut out = stdout.lock();
    match fill(&mut out).and_then(|()| out.flush()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(Failure {
            code: 1,
            message: format!("writing to stdout: {e}"),
        }),
        _ => Ok(()),
    }
}

/// Print `text` to stdout, as [`write_with`].
pub(super) fn emit(text: &str) -> Result<(), Failure> {
    write_with(|w| w.write_all(text.as_bytes()))
}
