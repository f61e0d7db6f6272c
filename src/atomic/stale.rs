//! The temporary files' names, the lock a writer holds on its temporary,
//! and the removal of those a killed process left behind.
//!
//! A temporary file or directory is named `.flexarm-tmp-PID-RANDOM-NAME`:
//! hidden, recognisable, and unpredictable (RANDOM comes from the
//! `tempfile` crate, which creates it exclusively). Its writer holds an
//! exclusive `flock` on it for as long as it writes; the kernel drops the
//! lock when the process ends, however it ends (SIGKILL included). A
//! temporary of this user that nobody holds, and that is more than
//! [`GRACE`] old, is stale: the next write into that directory removes it.
//! Neither the PID (another PID namespace, another host on a shared file
//! system) nor the age alone could tell a live writer from a dead one.

use std::os::unix::fs::{MetadataExt, OpenOptionsExt};
use std::path::Path;
use std::time::{Duration, SystemTime};

/// The start of every temporary name.
const MARK: &str = ".flexarm-tmp-";

/// Longest file name most file systems take, bytes.
const NAME_MAX: usize = 255;

/// Random characters in a temporary name.
pub(crate) const RANDOM: usize = 10;

/// How old an unheld temporary must be to be stale: more than the moment
/// between a temporary's creation and its writer's lock.
pub(crate) const GRACE: Duration = Duration::from_secs(1);

/// The prefix and suffix of a temporary name for `name` (the random part
/// goes between): NAME is cut at a character boundary so that the whole
/// fits in [`NAME_MAX`] bytes. `kind` is `tmp` for what is being written,
/// `old` for a report's old content set aside (never removed as stale).
pub(crate) fn affixes(name: &str, kind: &str) -> (String, String) {
    let prefix = format!(".flexarm-{kind}-{}-", std::process::id());
    let room = NAME_MAX - prefix.len() - RANDOM - 1;
    let mut end = name.len().min(room);
    while !name.is_char_boundary(end) {
        end -= 1;
    }
    (prefix, format!("-{}", &name[..end]))
}

/// Hold the writer's lock on the temporary file or directory at `path`:
/// until the returned file is dropped (or the process ends), it is not
/// stale.
pub(crate) fn hold(path: &Path) -> std::io::Result<std::fs::File> {
    let file = open_unfollowed(path)?;
    rustix::fs::flock(&file, rustix::fs::FlockOperation::NonBlockingLockExclusive)?;
    Ok(file)
}

/// Open `path` to lock it: read-only, not through a link, not waiting.
fn open_unfollowed(path: &Path) -> std::io::Result<std::fs::File> {
    let flags = rustix::fs::OFlags::NOFOLLOW | rustix::fs::OFlags::NONBLOCK;
    std::fs::OpenOptions::new()
        .read(true)
        .custom_flags(flags.bits() as i32)
        .open(path)
}

/// Remove the stale temporary files and directories in `dir`: ours by
/// name, owned by this user, older than [`GRACE`] and held by no writer.
/// Returns how many were removed. Anything else (another user's, one being
/// written, a link) is left alone; a failure to remove is ignored (the next
/// write tries again).
pub(crate) fn remove_stale(dir: &Path) -> usize {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return 0;
    };
    let me = rustix::process::geteuid().as_raw();
    let now = SystemTime::now();
    let mut removed = 0;
    for entry in entries.flatten() {
        if !entry.file_name().to_string_lossy().starts_with(MARK) {
            continue;
        }
        let path = entry.path();
        let Ok(m) = std::fs::symlink_metadata(&path) else {
            continue;
        };
        let young = m
            .modified()
            .ok()
            .and_then(|t| now.duration_since(t).ok())
            .is_none_or(|age| age < GRACE);
        if m.uid() != me || young || !(m.is_file() || m.is_dir()) {
            continue;
        }
        // a writer holds it: not stale (the lock is dropped with `held`)
        let Ok(_held) = hold(&path) else {
            continue;
        };
        let gone = if m.is_file() {
            std::fs::remove_file(&path).is_ok()
        } else {
            // remove_dir_all does not follow links inside
            std::fs::remove_dir_all(&path).is_ok()
        };
        removed += usize::from(gone);
    }
    removed
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_long_name_fits() {
        let name = "é".repeat(62) + &"a".repeat(131); // 255 bytes
        let (prefix, suffix) = affixes(&name, "tmp");
        assert!(prefix.starts_with(MARK));
        assert!(prefix.len() + RANDOM + suffix.len() <= NAME_MAX);
        let (prefix, _) = affixes(&name, "old");
        assert!(!prefix.starts_with(MARK), "an old set is never stale");
    }

    #[test]
    fn a_held_temporary_is_left_and_an_unheld_old_one_removed() {
        let dir = tempfile::tempdir().expect("dir");
        let held = dir.path().join(format!("{MARK}1-aaaaaaaaaa-held.csv"));
        let dead = dir.path().join(format!("{MARK}1-bbbbbbbbbb-dead.csv"));
        let young = dir.path().join(format!("{MARK}1-cccccccccc-young.csv"));
        let other = dir.path().join("notes.csv");
        for p in [&held, &dead, &other] {
            std::fs::write(p, "x").expect("write");
        }
        let past = SystemTime::now() - Duration::from_secs(60);
        for p in [&held, &dead, &other] {
            std::fs::File::options()
                .write(true)
                .open(p)
                .and_then(|f| f.set_modified(past))
                .expect("age");
        }
        std::fs::write(&young, "x").expect("write");
        let _lock = hold(&held).expect("lock");
        assert_eq!(remove_stale(dir.path()), 1);
        assert!(held.exists() && young.exists() && other.exists());
        assert!(!dead.exists());
    }
}
