//! The temporary files' names, and the removal of those a killed process
//! left behind.
//!
//! A temporary file or directory is named `.flexarm-tmp-PID-RANDOM-NAME`:
//! hidden, recognisable, and unpredictable (RANDOM comes from the
//! `tempfile` crate, which creates it exclusively). PID says whose it is:
//! one whose process is gone (killed by SIGKILL, or the machine stopped)
//! is stale, and the next write into that directory removes it.

use std::os::unix::fs::MetadataExt;
use std::path::Path;

/// The start of every temporary name.
const MARK: &str = ".flexarm-tmp-";

/// Longest file name most file systems take, bytes.
const NAME_MAX: usize = 255;

/// Random characters in a temporary name.
pub(crate) const RANDOM: usize = 10;

/// The prefix and suffix of a temporary name for `name` (the random part
/// goes between): NAME is cut at a character boundary so that the whole
/// fits in [`NAME_MAX`] bytes.
pub(crate) fn affixes(name: &str) -> (String, String) {
    let prefix = format!("{MARK}{}-", std::process::id());
    let room = NAME_MAX - prefix.len() - RANDOM - 1;
    let mut end = name.len().min(room);
    while !name.is_char_boundary(end) {
        end -= 1;
    }
    (prefix, format!("-{}", &name[..end]))
}

/// The process a temporary name belongs to, if it is one of ours.
fn owner_pid(name: &str) -> Option<i32> {
    let rest = name.strip_prefix(MARK)?;
    let (pid, _) = rest.split_once('-')?;
    pid.parse().ok()
}

/// Whether process `pid` is alive (or exists under another user).
fn alive(pid: i32) -> bool {
    match rustix::process::Pid::from_raw(pid) {
        None => false,
        Some(p) => match rustix::process::test_kill_process(p) {
            Ok(()) => true,
            Err(e) => e != rustix::io::Errno::SRCH,
        },
    }
}

/// Remove the stale temporary files and directories in `dir`: ours by
/// name, owned by this user, of a process that is gone. Returns how many
/// were removed. Anything else (another user's, a live process's, a link)
/// is left alone; failures to remove are ignored (they are retried by the
/// next write).
pub(crate) fn remove_stale(dir: &Path) -> usize {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return 0;
    };
    let me = rustix::process::geteuid().as_raw();
    let mut removed = 0;
    for entry in entries.flatten() {
        let name = entry.file_name();
        let Some(pid) = name.to_str().and_then(owner_pid) else {
            continue;
        };
        if pid == std::process::id() as i32 || alive(pid) {
            continue;
        }
        let path = entry.path();
        let Ok(m) = std::fs::symlink_metadata(&path) else {
            continue;
        };
        if m.uid() != me {
            continue;
        }
        let gone = if m.is_file() {
            std::fs::remove_file(&path).is_ok()
        } else if m.is_dir() {
            // remove_dir_all does not follow links inside
            std::fs::remove_dir_all(&path).is_ok()
        } else {
            false
        };
        removed += usize::from(gone);
    }
    removed
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_long_name_fits_and_its_owner_is_read_back() {
        let name = "é".repeat(62) + &"a".repeat(131); // 255 bytes
        let (prefix, suffix) = affixes(&name);
        assert!(prefix.len() + RANDOM + suffix.len() <= NAME_MAX);
        let whole = format!("{prefix}{}{suffix}", "x".repeat(RANDOM));
        assert_eq!(owner_pid(&whole), Some(std::process::id() as i32));
        assert_eq!(owner_pid(".out.csv.tmp-123"), None);
        assert_eq!(owner_pid(".flexarm-tmp-x-1"), None);
    }

    #[test]
    fn this_process_is_alive_and_a_pid_past_the_limit_is_not() {
        assert!(alive(std::process::id() as i32));
        // Linux's pid_max is at most 2^22
        assert!(!alive(1 << 30));
    }
}
