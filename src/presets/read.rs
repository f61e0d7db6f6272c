//! Reading a preset file's text without ever blocking or exhausting
//! memory: only a regular file is read (a named pipe, a device or a socket
//! is refused without waiting for it), and only up to [`LIMIT_BYTES`].

use super::{link_problem, LinkProblem};
use std::io::{self, Read};
use std::os::unix::fs::OpenOptionsExt;
use std::path::Path;

/// The largest preset file read, bytes (a preset is about 2 kB).
pub const LIMIT_BYTES: u64 = 1 << 20;

/// Why a preset file's text cannot be had.
#[derive(Debug, thiserror::Error)]
pub enum ReadProblem {
    /// A symbolic link that leads to no file.
    #[error("{0}")]
    Link(LinkProblem),
    /// Not a regular file (a named pipe, a device, a socket, a directory),
    /// which could block the reader or never end.
    #[error("is a {0}, not a regular file")]
    NotRegular(&'static str),
    /// Larger than a preset can be, bytes.
    #[error("too large ({0} bytes) for a preset")]
    TooLarge(u64),
    /// The OS refused it.
    #[error("cannot read: {0}")]
    Io(io::Error),
}

/// The text of the preset file at `path`. It is opened without blocking
/// (`O_NONBLOCK`: opening a named pipe does not wait for a writer), then
/// refused unless it is a regular file of at most [`LIMIT_BYTES`].
pub fn read_text(path: &Path) -> Result<String, ReadProblem> {
    let nonblock = rustix::fs::OFlags::NONBLOCK | rustix::fs::OFlags::NOCTTY;
    let mut file = std::fs::OpenOptions::new()
        .read(true)
        .custom_flags(nonblock.bits() as i32)
        .open(path)
        .map_err(|e| match link_problem(path) {
            Some(problem) => ReadProblem::Link(problem),
            None => ReadProblem::Io(e),
        })?;
    let meta = file.metadata().map_err(ReadProblem::Io)?;
    if !meta.is_file() {
        return Err(ReadProblem::NotRegular(crate::atomic::file_kind(
            meta.file_type(),
        )));
    }
    if meta.len() > LIMIT_BYTES {
        return Err(ReadProblem::TooLarge(meta.len()));
    }
    // a file that grows while it is read is still cut at the limit
    let mut bytes = Vec::new();
    file.by_ref()
        .take(LIMIT_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(ReadProblem::Io)?;
    if bytes.len() as u64 > LIMIT_BYTES {
        return Err(ReadProblem::TooLarge(bytes.len() as u64));
    }
    String::from_utf8(bytes)
        .map_err(|_| ReadProblem::Io(io::Error::new(io::ErrorKind::InvalidData, "not UTF-8 text")))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::{Duration, Instant};

    #[test]
    fn a_named_pipe_or_a_device_is_refused_at_once() {
        let dir = tempfile::tempdir().expect("dir");
        let fifo = dir.path().join("x.toml");
        rustix::fs::mknodat(
            rustix::fs::CWD,
            &fifo,
            rustix::fs::FileType::Fifo,
            rustix::fs::Mode::from_raw_mode(0o644),
            0,
        )
        .expect("mkfifo");
        let started = Instant::now();
        let e = read_text(&fifo).expect_err("refused");
        assert_eq!(e.to_string(), "is a named pipe, not a regular file");
        let e = read_text(Path::new("/dev/zero")).expect_err("refused");
        assert_eq!(e.to_string(), "is a character device, not a regular file");
        let e = read_text(dir.path()).expect_err("refused");
        assert_eq!(e.to_string(), "is a directory, not a regular file");
        assert!(started.elapsed() < Duration::from_secs(1));
    }

    #[test]
    fn a_file_over_the_limit_is_refused() {
        let dir = tempfile::tempdir().expect("dir");
        let big = dir.path().join("big.toml");
        std::fs::write(&big, vec![b'#'; LIMIT_BYTES as usize + 1]).expect("write");
        let e = read_text(&big).expect_err("refused");
        assert_eq!(e.to_string(), "too large (1048577 bytes) for a preset");
        std::fs::write(&big, "name = \"x\"\n").expect("write");
        assert_eq!(read_text(&big).expect("read"), "name = \"x\"\n");
    }
}
