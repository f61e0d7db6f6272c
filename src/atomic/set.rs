//! A set of files written as a whole: into a new directory beside the
//! target, which then takes the target's place in one step.

use super::stale;
use super::target::{self, check_directory, TargetError};
use super::{fill_file, sync_directory, Scope, WriteError};
use std::io::{self, Write};
use std::os::unix::fs::PermissionsExt;
use std::path::{Path, PathBuf};

/// Check that directory `dir` can take a set whose files are the names
/// `is_member` accepts: absent, or a directory holding only such files
/// (a former set), in a writable directory. Anything else in it is the
/// user's, and would be lost with the old set: refused.
pub fn check_set(dir: &Path, is_member: &dyn Fn(&str) -> bool) -> Result<(), WriteError> {
    check_directory(dir)?;
    let entries = match std::fs::read_dir(dir) {
        Ok(e) => e,
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(()),
        Err(e) => return Err(TargetError::Io(e).into()),
    };
    for entry in entries {
        let entry = entry.map_err(TargetError::Io)?;
        let name = entry.file_name().to_string_lossy().into_owned();
        let regular = entry.file_type().is_ok_and(|t| t.is_file());
        if !regular || !is_member(&name) {
            return Err(WriteError::Foreign(name));
        }
    }
    Ok(())
}

/// Write `files` (name and bytes) as the whole content of directory `dir`:
/// all into a new directory beside it, synced, which then replaces `dir`
/// in one step (exchanged with it where the file system can, else by two
/// renames). Afterwards `dir` holds the new set alone; on any failure, or
/// a signal caught by `scope` before the exchange, it holds the old set as
/// it was (and nothing is left beside it).
pub fn write_set(
    dir: &Path,
    files: &[(&str, &[u8])],
    is_member: &dyn Fn(&str) -> bool,
    scope: Option<&Scope>,
) -> Result<(), WriteError> {
    write_set_with(dir, files, is_member, scope, &write_new)
}

/// How one file of a set is written: its path, the scope, its bytes.
type WriteOne<'a> = dyn Fn(&Path, Option<&Scope>, &[u8]) -> io::Result<()> + 'a;

/// [`write_set`] with the writer of one file given (a test injects
/// failures through it).
fn write_set_with(
    dir: &Path,
    files: &[(&str, &[u8])],
    is_member: &dyn Fn(&str) -> bool,
    scope: Option<&Scope>,
    write_one: &WriteOne<'_>,
) -> Result<(), WriteError> {
    check_set(dir, is_member)?;
    if let Some((name, _)) = files.iter().find(|(n, _)| !is_member(n)) {
        return Err(WriteError::Foreign((*name).to_string()));
    }
    let old = std::fs::metadata(dir).ok().map(|m| m.permissions());
    let parent = target::directory_of(dir);
    stale::remove_stale(parent);
    let name = dir.file_name().ok_or(TargetError::NotAName)?;
    let (prefix, suffix) = stale::affixes(&name.to_string_lossy());
    let staging = tempfile::Builder::new()
        .prefix(&prefix)
        .suffix(&suffix)
        .rand_bytes(stale::RANDOM)
        .permissions(
            old.clone()
                .unwrap_or_else(|| std::fs::Permissions::from_mode(0o777)),
        )
        .tempdir_in(parent)?;
    let interrupted = || {
        scope
            .and_then(Scope::caught)
            .map(|signal| WriteError::Interrupted {
                signal,
                existed: old.is_some(),
            })
    };
    for (name, bytes) in files {
        let filled = write_one(&staging.path().join(name), scope, bytes);
        if let Some(e) = interrupted() {
            return Err(e);
        }
        filled?;
    }
    sync_directory(staging.path());
    if let Some(e) = interrupted() {
        return Err(e);
    }
    // from here the staging directory is removed by hand
    let staged = staging.keep();
    let swapped = if old.is_some() {
        exchange(&staged, dir, parent, &prefix, &suffix)
    } else {
        std::fs::rename(&staged, dir)
    };
    if let Err(e) = swapped {
        let _ = std::fs::remove_dir_all(&staged);
        return Err(e.into());
    }
    sync_directory(parent);
    // `staged` now holds the old set (or nothing)
    let _ = std::fs::remove_dir_all(&staged);
    Ok(())
}

/// Write one new file of the set, exclusively (never through a link).
fn write_new(path: &Path, scope: Option<&Scope>, bytes: &[u8]) -> io::Result<()> {
    let mut file = std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(path)?;
    fill_file(&mut file, scope, |w: &mut dyn Write| w.write_all(bytes))?;
    file.sync_all()
}

/// Put `staged` in `dir`'s place and `dir`'s old content at `staged`: in one
/// step (renameat2's exchange), or where the file system cannot, by moving
/// the old directory aside and the new one in.
fn exchange(
    staged: &Path,
    dir: &Path,
    parent: &Path,
    prefix: &str,
    suffix: &str,
) -> io::Result<()> {
    use rustix::fs::{renameat_with, RenameFlags, CWD};
    use rustix::io::Errno;
    match renameat_with(CWD, staged, CWD, dir, RenameFlags::EXCHANGE) {
        Ok(()) => return Ok(()),
        Err(Errno::INVAL | Errno::NOSYS | Errno::OPNOTSUPP) => {}
        Err(e) => return Err(e.into()),
    }
    // an empty directory of an unpredictable name, which the old one replaces
    let aside: PathBuf = tempfile::Builder::new()
        .prefix(prefix)
        .suffix(suffix)
        .rand_bytes(stale::RANDOM)
        .tempdir_in(parent)?
        .keep();
    if let Err(e) = std::fs::rename(dir, &aside) {
        let _ = std::fs::remove_dir(&aside);
        return Err(e);
    }
    if let Err(e) = std::fs::rename(staged, dir) {
        // put the old set back
        let _ = std::fs::rename(&aside, dir);
        return Err(e);
    }
    // the old set where the caller removes it
    std::fs::rename(&aside, staged)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn member(name: &str) -> bool {
        name.ends_with(".txt")
    }

    fn listing(dir: &Path) -> Vec<(String, String)> {
        let mut out: Vec<(String, String)> = std::fs::read_dir(dir)
            .expect("list")
            .map(|e| {
                let e = e.expect("entry");
                let text = std::fs::read_to_string(e.path()).unwrap_or_default();
                (e.file_name().to_string_lossy().into_owned(), text)
            })
            .collect();
        out.sort();
        out
    }

    #[test]
    fn a_failure_at_any_file_leaves_the_old_set_and_nothing_beside_it() {
        let root = tempfile::tempdir().expect("dir");
        let dir = root.path().join("rep");
        let old: Vec<(&str, &[u8])> = vec![("a.txt", b"old a"), ("b.txt", b"old b")];
        write_set(&dir, &old, &member, None).expect("old set");
        let before = listing(&dir);
        let new: Vec<(&str, &[u8])> = vec![
            ("a.txt", b"new a"),
            ("b.txt", b"new b"),
            ("c.txt", b"new c"),
        ];
        for k in 0..new.len() {
            let count = std::cell::Cell::new(0);
            let failing = |path: &Path, scope: Option<&Scope>, bytes: &[u8]| {
                count.set(count.get() + 1);
                if count.get() > k {
                    Err(io::Error::from_raw_os_error(28)) // ENOSPC
                } else {
                    write_new(path, scope, bytes)
                }
            };
            let e = write_set_with(&dir, &new, &member, None, &failing).expect_err("fails");
            assert!(e.to_string().contains("No space left"), "{e}");
            assert_eq!(listing(&dir), before, "failure at file {k}");
            let beside: Vec<_> = std::fs::read_dir(root.path()).expect("list").collect();
            assert_eq!(beside.len(), 1, "only rep/ beside: {beside:?}");
        }
        // a new directory that fails is not left behind, even empty
        let fresh = root.path().join("fresh");
        let none = |_: &Path, _: Option<&Scope>, _: &[u8]| Err(io::Error::from_raw_os_error(28));
        assert!(write_set_with(&fresh, &new, &member, None, &none).is_err());
        assert!(!fresh.exists());
        // and the whole new set replaces the old one
        write_set(&dir, &new, &member, None).expect("new set");
        assert_eq!(
            listing(&dir),
            [
                ("a.txt".to_string(), "new a".to_string()),
                ("b.txt".to_string(), "new b".to_string()),
                ("c.txt".to_string(), "new c".to_string()),
            ]
        );
        let beside: Vec<_> = std::fs::read_dir(root.path()).expect("list").collect();
        assert_eq!(beside.len(), 1, "rep/ alone: {beside:?}");
    }

    #[test]
    fn a_directory_holding_other_files_is_refused_untouched() {
        let root = tempfile::tempdir().expect("dir");
        let dir = root.path().join("rep");
        std::fs::create_dir(&dir).expect("dir");
        std::fs::write(dir.join("notes.md"), "mine").expect("write");
        let new: Vec<(&str, &[u8])> = vec![("a.txt", b"new a")];
        let e = write_set(&dir, &new, &member, None).expect_err("refused");
        assert_eq!(
            e.to_string(),
            "holds notes.md, which is not a file of this set: give a new or empty directory"
        );
        assert_eq!(
            listing(&dir),
            [("notes.md".to_string(), "mine".to_string())]
        );
    }
}
