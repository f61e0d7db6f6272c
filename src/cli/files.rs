//! The files and streams the commands write: targets checked before the
//! work, atomic writes scoped against signals, stdout.

use super::{bad, Failure};
use crate::atomic;
use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
use std::io::Write;
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

/// The path an option (`--csv`, `--svg`) names, checked before any work:
/// not a directory, in a directory that exists.
pub(super) fn output_path(option: &str, path: &str) -> Result<PathBuf, Failure> {
    let path = PathBuf::from(path);
    if path.is_dir() {
        return Err(bad(format!("{option} {}: is a directory", path.display())));
    }
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        if !dir.is_dir() {
            let what = if dir.exists() {
                "is not a directory"
            } else {
                "does not exist"
            };
            return Err(bad(format!(
                "{option} {}: {} {what}",
                path.display(),
                dir.display()
            )));
        }
    }
    Ok(path)
}

/// Write the file an option names, atomically ([`atomic::write_atomic`]).
/// A signal while the file is written stops the write, whose temporary file
/// is then removed, instead of killing the process with the temporary file
/// left behind.
pub(super) fn write_file(
    option: &str,
    path: &std::path::Path,
    fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<(), Failure> {
    let signal = Arc::new(AtomicUsize::new(0));
    for s in [SIGTERM, SIGHUP, SIGINT] {
        signal_hook::flag::register_usize(s, Arc::clone(&signal), s as usize).map_err(|e| {
            Failure {
                code: 1,
                message: format!("{option} {}: {e}", path.display()),
            }
        })?;
    }
    let written = atomic::write_atomic(path, |w| {
        fill(&mut Interruptible {
            inner: w,
            signal: &signal,
        })
    });
    let s = signal.load(Ordering::Relaxed);
    if s != 0 {
        return Err(Failure {
            code: 128 + s as i32,
            message: format!(
                "{option} {}: interrupted by a signal; nothing written",
                path.display()
            ),
        });
    }
    written.map_err(|e| bad(format!("{option} {}: {e}", path.display())))
}

/// The file `--csv` names (None for none or `-`), checked before any work
/// as [`output_path`] does.
pub(super) fn csv_file(csv: Option<&str>) -> Result<Option<PathBuf>, Failure> {
    match csv {
        Some("-") | None => Ok(None),
        Some(path) => output_path("--csv", path).map(Some),
    }
}

/// A writer that fails once a signal has been noted in `signal`.
struct Interruptible<'a> {
    inner: &'a mut dyn Write,
    signal: &'a AtomicUsize,
}

impl Write for Interruptible<'_> {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        if self.signal.load(Ordering::Relaxed) != 0 {
            // not ErrorKind::Interrupted: write_all would retry that
            return Err(std::io::Error::other("interrupted by a signal"));
        }
        self.inner.write(buf)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.inner.flush()
    }
}
