//! A set of files written as a whole: into a new directory beside the
//! target, which then takes the target's place in one step.

use super::stale;
use super::target::{self, TargetError};
use super::{fill_file, sync_directory, Scope, WriteError};
use rustix::process::Gid;
use std::fs::Metadata;
use std::io::{self, Write};
use std::os::unix::fs::{MetadataExt, OpenOptionsExt, PermissionsExt};
use std::path::{Path, PathBuf};

/// Check that directory `dir` can take a set whose files are the names
/// `is_member` accepts: absent, or a directory holding only such files
/// (a former set), in a writable directory (which may be missing, to be
/// made). Anything else in it is the user's, and would be lost with the
/// old set: refused.
pub fn check_set(dir: &Path, is_member: &dyn Fn(&str) -> bool) -> Result<(), WriteError> {
    examine_set(&target::directory_path(dir), is_member).map(|_| ())
}

/// [`check_set`], and the directory there (its own metadata), if any.
fn examine_set(
    dir: &Path,
    is_member: &dyn Fn(&str) -> bool,
) -> Result<Option<Metadata>, WriteError> {
    let found = target::examine_directory(dir)?;
    if found.is_some() {
        if let Some(foreign) = first_foreign(dir, is_member)? {
            return Err(foreign);
        }
    }
    Ok(found)
}

/// The first entry of `dir` that is not a regular file `is_member` accepts.
fn first_foreign(
    dir: &Path,
    is_member: &dyn Fn(&str) -> bool,
) -> Result<Option<WriteError>, TargetError> {
    for entry in std::fs::read_dir(dir)? {
        let entry = entry?;
        let name = entry.file_name().to_string_lossy().into_owned();
        let kind = entry.file_type()?;
        let what = if kind.is_symlink() {
            "a symbolic link"
        } else if kind.is_dir() {
            "a directory"
        } else if !kind.is_file() {
            "not a regular file"
        } else if !is_member(&name) {
            "which is not a file of this set"
        } else {
            continue;
        };
        return Ok(Some(WriteError::Foreign { name, what }));
    }
    Ok(None)
}

/// Write `files` (name and bytes) as the whole content of directory `dir`
/// (made, with the directories above it, if missing): all into a new
/// directory beside it, synced, which then replaces `dir` in one step
/// (exchanged with it where the file system can, else by two renames).
/// Afterwards `dir` holds the new set alone, with the old directory's mode
/// and group and each old file's mode; on any failure, or a signal caught
/// by `scope` before the exchange, it holds the old set as it was (and
/// nothing is left beside it). Returns where the old content was kept, if
/// something not of the set appeared in it while the set was written.
pub fn write_set(
    dir: &Path,
    files: &[(&str, &[u8])],
    is_member: &dyn Fn(&str) -> bool,
    scope: Option<&Scope>,
) -> Result<Option<PathBuf>, WriteError> {
    write_set_with(dir, files, is_member, scope, &write_new)
}

/// How one file of a set is written: its path, the mode of the file it
/// replaces (if any), the scope, its bytes.
type WriteOne<'a> = dyn Fn(&Path, Option<u32>, Option<&Scope>, &[u8]) -> io::Result<()> + 'a;

/// [`write_set`] with the writer of one file given (a test injects
/// failures through it).
fn write_set_with(
    dir: &Path,
    files: &[(&str, &[u8])],
    is_member: &dyn Fn(&str) -> bool,
    scope: Option<&Scope>,
    write_one: &WriteOne<'_>,
) -> Result<Option<PathBuf>, WriteError> {
    let dir = &target::directory_path(dir);
    let old = examine_set(dir, is_member)?;
    if let Some((name, _)) = files.iter().find(|(n, _)| !is_member(n)) {
        return Err(WriteError::Foreign {
            name: (*name).to_string(),
            what: "which is not a file of this set",
        });
    }
    let parent = target::directory_of(dir);
    std::fs::create_dir_all(parent)?;
    stale::remove_stale(parent);
    let name = dir.file_name().ok_or(TargetError::NotAName)?;
    let name = name.to_string_lossy();
    let (prefix, suffix) = stale::affixes(&name, "tmp");
    // private while it is filled; the set's mode is given at the end
    let staging = tempfile::Builder::new()
        .prefix(&prefix)
        .suffix(&suffix)
        .rand_bytes(stale::RANDOM)
        .permissions(std::fs::Permissions::from_mode(0o700))
        .tempdir_in(parent)?;
    let _held = stale::hold(staging.path())?;
    let interrupted = || {
        scope
            .and_then(Scope::caught)
            .map(|signal| WriteError::Interrupted {
                signal,
                existed: old.is_some(),
            })
    };
    for (name, bytes) in files {
        // an old file of the set keeps its mode
        let mode = old.as_ref().and_then(|_| {
            std::fs::symlink_metadata(dir.join(name))
                .ok()
                .filter(Metadata::is_file)
                .map(|m| m.mode() & 0o7777)
        });
        let filled = write_one(&staging.path().join(name), mode, scope, bytes);
        if let Some(e) = interrupted() {
            return Err(e);
        }
        filled?;
    }
    let mode = old
        .as_ref()
        .map_or_else(|| 0o777 & !umask(), |m| m.mode() & 0o7777);
    if let Some(m) = &old {
        let _ = rustix::fs::chown(staging.path(), None, Some(Gid::from_raw(m.gid())));
    }
    std::fs::set_permissions(staging.path(), std::fs::Permissions::from_mode(mode))?;
    sync_directory(staging.path());
    if let Some(e) = interrupted() {
        return Err(e);
    }
    // from here the staging directory is removed by hand
    let staged = staging.keep();
    // the old directory held too while it is replaced and disposed of
    let _old_held = old.as_ref().and_then(|_| stale::hold(dir).ok());
    let old_at = match swap(&staged, dir, old.is_some(), parent, &name) {
        Ok(at) => at,
        Err(e) => {
            let _ = std::fs::remove_dir_all(&staged);
            return Err(e.into());
        }
    };
    sync_directory(parent);
    Ok(old_at.and_then(|at| dispose(&at, is_member, parent, &name)))
}

/// Put `staged` in `dir`'s place; where the old directory is afterwards,
/// if there was one.
fn swap(
    staged: &Path,
    dir: &Path,
    existed: bool,
    parent: &Path,
    name: &str,
) -> io::Result<Option<PathBuf>> {
    use rustix::fs::{renameat_with, RenameFlags, CWD};
    use rustix::io::Errno;
    if !existed {
        match std::fs::rename(staged, dir) {
            Ok(()) => return Ok(None),
            // made by someone else meanwhile: replaced as an old one
            Err(e)
                if matches!(
                    Errno::from_io_error(&e),
                    Some(Errno::NOTEMPTY | Errno::EXIST)
                ) => {}
            Err(e) => return Err(e),
        }
    }
    match renameat_with(CWD, staged, CWD, dir, RenameFlags::EXCHANGE) {
        Ok(()) => return Ok(Some(staged.to_path_buf())),
        Err(Errno::INVAL | Errno::NOSYS | Errno::OPNOTSUPP) => {}
        Err(e) => return Err(e.into()),
    }
    by_two_renames(staged, dir, parent, name).map(Some)
}

/// Where a file system has no exchange: the old directory `dir` aside
/// (under a name no cleaning removes, should the program stop before the
/// next rename), then `staged` in its place. Where the old one is.
fn by_two_renames(staged: &Path, dir: &Path, parent: &Path, name: &str) -> io::Result<PathBuf> {
    let (prefix, suffix) = stale::affixes(name, "old");
    let aside: PathBuf = tempfile::Builder::new()
        .prefix(&prefix)
        .suffix(&suffix)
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
    Ok(aside)
}

/// Remove the old set at `at`, unless something not of the set appeared
/// in it while the new one was written: then it is kept, under a name of
/// its own beside the new set, which is returned.
fn dispose(
    at: &Path,
    is_member: &dyn Fn(&str) -> bool,
    parent: &Path,
    name: &str,
) -> Option<PathBuf> {
    match first_foreign(at, is_member) {
        Ok(None) => {
            let _ = std::fs::remove_dir_all(at);
            None
        }
        _ => {
            let (prefix, suffix) = stale::affixes(name, "old");
            let kept = parent.join(format!("{prefix}kept{suffix}"));
            match std::fs::rename(at, &kept) {
                Ok(()) => Some(kept),
                Err(_) => Some(at.to_path_buf()),
            }
        }
    }
}

/// Write one new file of the set, exclusively (never through a link), in
/// the mode of the file it replaces, if any.
fn write_new(
    path: &Path,
    mode: Option<u32>,
    scope: Option<&Scope>,
    bytes: &[u8],
) -> io::Result<()> {
    let mut file = std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .mode(mode.unwrap_or(0o666))
        .open(path)?;
    if let Some(mode) = mode {
        // exactly, whatever the umask
        file.set_permissions(std::fs::Permissions::from_mode(mode))?;
    }
    fill_file(&mut file, scope, |w: &mut dyn Write| w.write_all(bytes))?;
    file.sync_all()
}

/// The process's umask (Linux's /proc/self/status says it; 022 where it
/// cannot be read).
fn umask() -> u32 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find_map(|l| l.strip_prefix("Umask:"))
                .and_then(|v| u32::from_str_radix(v.trim(), 8).ok())
        })
        .unwrap_or(0o022)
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
            let failing = |path: &Path, mode: Option<u32>, scope: Option<&Scope>, bytes: &[u8]| {
                count.set(count.get() + 1);
                if count.get() > k {
                    Err(io::Error::from_raw_os_error(28)) // ENOSPC
                } else {
                    write_new(path, mode, scope, bytes)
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
        let none = |_: &Path, _: Option<u32>, _: Option<&Scope>, _: &[u8]| {
            Err(io::Error::from_raw_os_error(28))
        };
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
    fn without_an_exchange_the_old_set_is_set_aside_where_no_cleaning_removes_it() {
        let root = tempfile::tempdir().expect("dir");
        let (dir, staged) = (root.path().join("rep"), root.path().join("staged"));
        for (d, text) in [(&dir, "old"), (&staged, "new")] {
            std::fs::create_dir(d).expect("dir");
            std::fs::write(d.join("a.txt"), text).expect("write");
        }
        let aside = by_two_renames(&staged, &dir, root.path(), "rep").expect("swapped");
        assert_eq!(listing(&dir), [("a.txt".to_string(), "new".to_string())]);
        assert_eq!(listing(&aside), [("a.txt".to_string(), "old".to_string())]);
        let name = aside
            .file_name()
            .expect("name")
            .to_string_lossy()
            .into_owned();
        assert!(
            name.starts_with(".flexarm-old-") && name.ends_with("-rep"),
            "{name}"
        );
        // were the program to stop here, the next write would leave it be
        let past = std::time::SystemTime::now() - std::time::Duration::from_secs(60);
        std::fs::File::open(&aside)
            .and_then(|f| f.set_modified(past))
            .expect("age");
        assert_eq!(stale::remove_stale(root.path()), 0);
        // disposed of, as the set writer does next
        assert_eq!(dispose(&aside, &member, root.path(), "rep"), None);
        assert!(!aside.exists());
    }

    #[test]
    fn what_appeared_in_the_old_set_while_the_new_was_written_is_kept() {
        let root = tempfile::tempdir().expect("dir");
        let old = root.path().join("old");
        std::fs::create_dir(&old).expect("dir");
        std::fs::write(old.join("a.txt"), "old a").expect("write");
        std::fs::write(old.join("notes.md"), "mine").expect("write");
        let kept = dispose(&old, &member, root.path(), "rep").expect("kept");
        assert!(kept.to_string_lossy().contains(".flexarm-old-"));
        assert_eq!(
            std::fs::read_to_string(kept.join("notes.md")).expect("read"),
            "mine"
        );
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
