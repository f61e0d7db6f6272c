//! Writing files safely, on a low floor of its own (it imports nothing of
//! the crate). Every file flexarm writes goes through here: the CSV, JSON,
//! SVG and Markdown outputs, the report's directory, the workbench's saves
//! and exports, and the recovery presets.
//!
//! - A file is written into a temporary file beside it, created
//!   exclusively under an unpredictable name (never through a link), and
//!   renamed over the target only once it is whole and on disk
//!   ([`write_atomic`]): the target holds the old file or the new one,
//!   never a part.
//! - A set of files (the report) is written into a new directory beside the
//!   target, which then takes the old directory's place in one step
//!   ([`write_set`]): the old set or the new one, never a mixture.
//! - A target is checked before any work ([`check_file`],
//!   [`check_directory`], [`check_not_input`]) and again when written.
//!   Links are never written through; a path that is a link is refused.
//! - While a write runs under a [`Scope`], terminating signals stop it and
//!   the caller is told whether anything was replaced; outside a scope they
//!   act as by default.
//! - Temporary files a killed process left behind are recognised by name
//!   and removed by the next write into their directory.

mod set;
mod signals;
mod stale;
mod target;

pub use set::{check_set, write_set};
pub use signals::{name as signal_name, to_handle as signals_to_handle, Scope, TERMINATING};
pub use target::{
    check_directory, check_file, check_not_input, directory_path, file_kind, TargetError,
};

use std::io::{self, Write};
use std::os::unix::fs::{MetadataExt, PermissionsExt};
use std::path::Path;

/// Why a write did not happen (or did not finish).
#[derive(Debug, thiserror::Error)]
pub enum WriteError {
    /// The target cannot be written; nothing was tried.
    #[error("{0}")]
    Target(#[from] TargetError),
    /// A signal came before the new file or set took the old one's place:
    /// nothing was replaced.
    #[error("interrupted by {}; {}", signal_name(*.signal), if *.existed { "the old one is kept, unchanged" } else { "nothing written" })]
    Interrupted {
        /// The signal's number.
        signal: i32,
        /// Whether there was an old file (or set), which is kept.
        existed: bool,
    },
    /// The directory holds something that is not one of the set's files
    /// (the user's own, perhaps), which replacing the set would lose;
    /// nothing was written.
    #[error("holds {name}, {what}: give a new or empty directory")]
    Foreign {
        /// Its name.
        name: String,
        /// What it is: "which is not a file of this set", "a symbolic link".
        what: &'static str,
    },
    /// Writing failed (no space, an I/O error); nothing was replaced.
    #[error("{0}")]
    Io(#[from] io::Error),
}

impl WriteError {
    /// The signal that stopped the write, if one did.
    pub fn signal(&self) -> Option<i32> {
        match self {
            WriteError::Interrupted { signal, .. } => Some(*signal),
            _ => None,
        }
    }
}

/// Write `path` atomically: `fill` writes into a temporary file beside it,
/// which replaces `path` only once everything is written and on disk. On
/// any error the temporary file is removed and `path` is untouched.
pub fn write_atomic(
    path: &Path,
    fill: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> Result<(), WriteError> {
    write_atomic_in(path, None, fill)
}

/// [`write_atomic`] within a signal `scope`: a signal caught before the
/// rename stops the write ([`WriteError::Interrupted`]; the old file is
/// kept). One caught after the rename is the caller's to report
/// ([`Scope::end`]): the file was written.
pub fn write_atomic_in(
    path: &Path,
    scope: Option<&Scope>,
    fill: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> Result<(), WriteError> {
    let old = target::examine_file(path)?;
    let dir = target::directory_of(path);
    stale::remove_stale(dir);
    let name = path.file_name().ok_or(TargetError::NotAName)?;
    let (prefix, suffix) = stale::affixes(&name.to_string_lossy(), "tmp");
    let mut tmp = tempfile::Builder::new()
        .prefix(&prefix)
        .suffix(&suffix)
        .rand_bytes(stale::RANDOM)
        // a new file gets what the umask allows; an old one's are kept
        .permissions(std::fs::Permissions::from_mode(
            old.as_ref().map_or(0o666, |m| m.mode() & 0o7777),
        ))
        .tempfile_in(dir)?;
    // held while it is written: not stale to another writer's cleaning
    let _held = stale::hold(tmp.path())?;
    if let Some(m) = &old {
        // before any of the content: exactly the old file's mode, owner
        // and group (as far as this user may give them)
        keep_owner(tmp.as_file(), m);
        tmp.as_file()
            .set_permissions(std::fs::Permissions::from_mode(m.mode() & 0o7777))?;
    }
    let interrupted = |scope: Option<&Scope>| {
        scope
            .and_then(Scope::caught)
            .map(|signal| WriteError::Interrupted {
                signal,
                existed: old.is_some(),
            })
    };
    let filled = fill_file(tmp.as_file_mut(), scope, fill);
    if let Some(e) = interrupted(scope) {
        return Err(e);
    }
    filled?;
    tmp.as_file().sync_all()?;
    if let Some(e) = interrupted(scope) {
        return Err(e);
    }
    tmp.persist(path).map_err(|e| e.error)?;
    sync_directory(dir);
    Ok(())
}

/// Give `file` the owner (when this user may: root) and group of `old`,
/// which it replaces; what cannot be given stays this user's.
fn keep_owner(file: &std::fs::File, old: &std::fs::Metadata) {
    use std::os::unix::fs::MetadataExt;
    let me = rustix::process::geteuid();
    let uid = (me.is_root() && old.uid() != me.as_raw())
        .then(|| rustix::process::Uid::from_raw(old.uid()));
    let gid = Some(rustix::process::Gid::from_raw(old.gid()));
    let _ = rustix::fs::fchown(file, uid, gid);
}

/// Fill `file` through a buffer; stop at the first write after a signal.
fn fill_file(
    file: &mut std::fs::File,
    scope: Option<&Scope>,
    fill: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> io::Result<()> {
    let mut w = io::BufWriter::with_capacity(1 << 16, Stoppable { inner: file, scope });
    fill(&mut w)?;
    w.flush()
}

/// Make a rename in `dir` durable (best effort: some file systems refuse
/// to sync a directory, and the rename has happened either way).
fn sync_directory(dir: &Path) {
    if let Ok(d) = std::fs::File::open(dir) {
        let _ = d.sync_all();
    }
}

/// A writer that fails once its scope has caught a signal.
struct Stoppable<'a, W: Write> {
    inner: W,
    scope: Option<&'a Scope>,
}

impl<W: Write> Write for Stoppable<'_, W> {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        if let Some(s) = self.scope.and_then(Scope::caught) {
            // not ErrorKind::Interrupted: write_all would retry that
            return Err(io::Error::other(format!(
                "interrupted by {}",
                signal_name(s)
            )));
        }
        self.inner.write(buf)
    }

    fn flush(&mut self) -> io::Result<()> {
        self.inner.flush()
    }
}
