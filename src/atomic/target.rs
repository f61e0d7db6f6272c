//! What may be written: a target checked before any work, and again at the
//! write itself.

use std::fs::Metadata;
use std::io;
use std::os::unix::ffi::OsStrExt;
use std::os::unix::fs::{FileTypeExt, MetadataExt};
use std::path::{Path, PathBuf};

/// Why a path cannot take a new file (or a report's directory).
#[derive(Debug, thiserror::Error)]
pub enum TargetError {
    /// The path does not end in a name (it ends in `/`, `.` or `..`).
    #[error("does not end in a name (/, . and .. are not names)")]
    NotAName,
    /// The path is a symbolic link. Links are never written through: in a
    /// shared directory a planted link would redirect the write.
    #[error("is a symbolic link (to {}); flexarm does not write through links: give the file's own path", .0.display())]
    Link(PathBuf),
    /// The path is a directory where a file is wanted.
    #[error("is a directory")]
    Directory,
    /// The path is a file where a directory is wanted.
    #[error("exists and is not a directory")]
    NotADirectory,
    /// The path exists and is not a regular file (a device, pipe, socket).
    #[error("is a {0}, not a regular file")]
    Special(&'static str),
    /// The file exists and may not be written (no write permission).
    #[error("is read-only")]
    ReadOnly,
    /// Another user's file in a sticky directory (such as /tmp), where
    /// only its owner may replace it.
    #[error("is another user's file in a sticky directory (such as /tmp), where only its owner may replace it")]
    NotYours,
    /// The directory the file would go into does not exist.
    #[error("directory {} does not exist", .0.display())]
    NoDirectory(PathBuf),
    /// The parent is not a directory.
    #[error("{} is not a directory", .0.display())]
    ParentNotADirectory(PathBuf),
    /// The directory does not let this user create files.
    #[error("directory {} is not writable", .0.display())]
    DirectoryNotWritable(PathBuf),
    /// The output is the input file (the same file, perhaps through a link).
    #[error("is the input preset {}; choose another file", .0.display())]
    IsTheInput(PathBuf),
    /// The path could not be examined.
    #[error("{0}")]
    Io(#[from] io::Error),
}

/// The directory a file at `path` goes into (`.` for a bare name).
pub(crate) fn directory_of(path: &Path) -> &Path {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    }
}

/// Check that `path` can take a new regular file: it is absent or a
/// writable regular file (never a link), in a writable directory.
pub fn check_file(path: &Path) -> Result<(), TargetError> {
    examine_file(path).map(|_| ())
}

/// [`check_file`], and what the new file replaces: the regular file there
/// (its own metadata, never a link's target), if any.
pub(crate) fn examine_file(path: &Path) -> Result<Option<Metadata>, TargetError> {
    if !ends_in_a_name(path) {
        return Err(TargetError::NotAName);
    }
    let found = match std::fs::symlink_metadata(path) {
        Ok(m) if m.file_type().is_symlink() => {
            return Err(TargetError::Link(std::fs::read_link(path)?))
        }
        Ok(m) if m.is_dir() => return Err(TargetError::Directory),
        Ok(m) if !m.is_file() => return Err(TargetError::Special(kind(&m))),
        Ok(_) if !may(path, rustix::fs::Access::WRITE_OK) => return Err(TargetError::ReadOnly),
        Ok(m) => Some(m),
        // the directory's own faults are named below
        Err(e) if absent(&e) => None,
        Err(e) => return Err(e.into()),
    };
    let dir = directory_of(path);
    check_directory_writable(dir)?;
    if let Some(m) = &found {
        check_replaceable(dir, m)?;
    }
    Ok(found)
}

/// `path` as a directory's name: without the trailing slashes a directory
/// is often written with (`rep/` is `rep`; `/` stays `/`).
pub fn directory_path(path: &Path) -> PathBuf {
    let bytes = path.as_os_str().as_bytes();
    let end = bytes
        .iter()
        .rposition(|b| *b != b'/')
        .map_or(bytes.len().min(1), |i| i + 1);
    PathBuf::from(std::ffi::OsStr::from_bytes(&bytes[..end]))
}

/// Check that `path` can take a directory of files: absent or a directory
/// (never a link), in a writable directory; the directory it goes in may
/// be missing, to be made, if the nearest one that exists is writable.
pub fn check_directory(path: &Path) -> Result<(), TargetError> {
    examine_directory(path).map(|_| ())
}

/// [`check_directory`], and the directory there (its own metadata), if any.
pub(crate) fn examine_directory(path: &Path) -> Result<Option<Metadata>, TargetError> {
    if !ends_in_a_name(path) {
        return Err(TargetError::NotAName);
    }
    let found = match std::fs::symlink_metadata(path) {
        Ok(m) if m.file_type().is_symlink() => {
            return Err(TargetError::Link(std::fs::read_link(path)?))
        }
        Ok(m) if !m.is_dir() => return Err(TargetError::NotADirectory),
        Ok(_)
            if !may(
                path,
                rustix::fs::Access::WRITE_OK | rustix::fs::Access::EXEC_OK,
            ) =>
        {
            return Err(TargetError::DirectoryNotWritable(path.to_path_buf()))
        }
        Ok(m) => Some(m),
        Err(e) if absent(&e) => None,
        Err(e) => return Err(e.into()),
    };
    // the nearest directory that exists: where the missing ones are made
    let mut dir = directory_of(path);
    while !dir.exists() {
        match dir.parent() {
            Some(up) if !up.as_os_str().is_empty() => dir = up,
            _ => {
                dir = Path::new(".");
                break;
            }
        }
    }
    check_directory_writable(dir)?;
    if let Some(m) = &found {
        check_replaceable(directory_of(path), m)?;
    }
    Ok(found)
}

/// Whether `path` ends in a name: not in `/`, `.` or `..` (which name a
/// directory by where it is, not a file or directory of its own).
fn ends_in_a_name(path: &Path) -> bool {
    let bytes = path.as_os_str().as_bytes();
    let last = bytes.rsplit(|b| *b == b'/').next().unwrap_or_default();
    !last.is_empty() && last != b"." && last != b".."
}

/// Refuse to replace `found` in `dir` where the directory is sticky (as
/// /tmp is) and neither the file nor the directory is this user's: the
/// rename would be refused after the work.
fn check_replaceable(dir: &Path, found: &Metadata) -> Result<(), TargetError> {
    let me = rustix::process::geteuid().as_raw();
    let sticky = std::fs::metadata(dir).is_ok_and(|d| d.mode() & 0o1000 != 0 && d.uid() != me);
    if sticky && me != 0 && found.uid() != me {
        return Err(TargetError::NotYours);
    }
    Ok(())
}

/// Refuse an output `path` that is the `input` file (the same inode, also
/// through links or a second name).
pub fn check_not_input(path: &Path, input: &Path) -> Result<(), TargetError> {
    match (std::fs::metadata(path), std::fs::metadata(input)) {
        (Ok(a), Ok(b)) if a.dev() == b.dev() && a.ino() == b.ino() => {
            Err(TargetError::IsTheInput(input.to_path_buf()))
        }
        _ => Ok(()),
    }
}

fn check_directory_writable(dir: &Path) -> Result<(), TargetError> {
    match std::fs::metadata(dir) {
        Ok(m) if !m.is_dir() => Err(TargetError::ParentNotADirectory(dir.to_path_buf())),
        Ok(_)
            if !may(
                dir,
                rustix::fs::Access::WRITE_OK | rustix::fs::Access::EXEC_OK,
            ) =>
        {
            Err(TargetError::DirectoryNotWritable(dir.to_path_buf()))
        }
        Ok(_) => Ok(()),
        Err(e) if e.kind() == io::ErrorKind::NotFound => {
            Err(TargetError::NoDirectory(dir.to_path_buf()))
        }
        Err(e) => Err(e.into()),
    }
}

/// Whether `e` says a path is not there: no such entry, or a part of the
/// path that is not a directory.
fn absent(e: &io::Error) -> bool {
    e.kind() == io::ErrorKind::NotFound
        || e.raw_os_error() == Some(rustix::io::Errno::NOTDIR.raw_os_error())
}

/// Whether this user may access `path` as `how` (by the real ids, as
/// access(2) answers; a read-only file system answers no to writing).
fn may(path: &Path, how: rustix::fs::Access) -> bool {
    rustix::fs::access(path, how).is_ok()
}

/// What a file that is not a regular one is, in words.
fn kind(m: &std::fs::Metadata) -> &'static str {
    file_kind(m.file_type())
}

/// What a file of type `t` is, in words ("named pipe", "directory"): the
/// one wording of every message that says a path is not a regular file.
pub fn file_kind(t: std::fs::FileType) -> &'static str {
    if t.is_file() {
        "regular file"
    } else if t.is_dir() {
        "directory"
    } else if t.is_symlink() {
        "symbolic link"
    } else if t.is_char_device() {
        "character device"
    } else if t.is_block_device() {
        "block device"
    } else if t.is_fifo() {
        "named pipe"
    } else if t.is_socket() {
        "socket"
    } else {
        "special file"
    }
}
