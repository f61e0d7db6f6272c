//! What the commands print on stdout: written whole and flushed, a failed
//! write an error (exit 1), a closed pipe (`| head`) the quiet end.

use super::Failure;
use std::io::Write;

/// Whether stdout is closed (`>&-`). Rust's runtime opens /dev/null,
/// read-write, in place of a descriptor closed at the start, which then
/// takes every write: that is what is looked for. A shell's `> /dev/null`
/// opens it write-only, and is a stdout like any other. A caller that
/// gives /dev/null read-write (Python's `subprocess.DEVNULL`, `daemon(3)`)
/// looks the same: so only a command whose product is printed asks
/// ([`open`]); one that writes a file prints its note wherever stdout is.
fn closed() -> bool {
    use rustix::fs::{fcntl_getfl, fstat, stat, FileType, OFlags};
    let out = std::io::stdout();
    let Ok(now) = fstat(&out) else {
        return true;
    };
    let null = stat("/dev/null").map(|n| n.st_rdev);
    let read_write = fcntl_getfl(&out).is_ok_and(|f| f & OFlags::RWMODE == OFlags::RDWR);
    FileType::from_raw_mode(now.st_mode) == FileType::CharacterDevice
        && null == Ok(now.st_rdev)
        && read_write
}

/// Refuse to start work whose product is printed and has nowhere to go.
pub(super) fn open() -> Result<(), Failure> {
    if closed() {
        return Err(closed_failure());
    }
    Ok(())
}

fn closed_failure() -> Failure {
    Failure {
        code: 1,
        message: "writing to stdout: stdout is closed (or is /dev/null opened read-write, which is how a closed one looks)".to_string(),
    }
}

/// Write to stdout with `fill`, then flush. A closed pipe (`| head`) ends
/// the writing quietly; any other failure is one line, exit 1.
pub(super) fn write_with(
    fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<(), Failure> {
    write_whole(fill).map(|_| ())
}

/// [`write_with`], saying whether everything went out (false: the pipe
/// was closed on the way, as `| head` closes it).
pub(super) fn write_whole(
    fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<bool, Failure> {
    let stdout = std::io::stdout();
    let mut out = stdout.lock();
    match fill(&mut out).and_then(|()| out.flush()) {
        Ok(()) => Ok(true),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(false),
        Err(e) => Err(Failure {
            code: 1,
            message: format!("writing to stdout: {e}"),
        }),
    }
}

/// Print `text` to stdout, as [`write_with`].
pub(super) fn emit(text: &str) -> Result<(), Failure> {
    write_with(|w| w.write_all(text.as_bytes()))
}
