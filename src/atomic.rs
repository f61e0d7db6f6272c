//! Writing a file atomically, on a low floor of its own (it imports nothing
//! of the crate): the CSV, JSON, SVG and Markdown outputs, the presets'
//! recovery file and the workbench's files all go through [`write_atomic`],
//! so a failed write never leaves a half-written or truncated file.

use std::io::{self, Write};
use std::path::Path;

/// Write `path` atomically: `fill` writes into a temporary file beside it,
/// which replaces `path` only once everything is written and flushed. On any
/// error the temporary file is removed and `path` is untouched.
pub fn write_atomic(
    path: &Path,
    fill: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> io::Result<()> {
    // never replace a directory, device, pipe or symlink by a regular file
    let existing = match std::fs::symlink_metadata(path) {
        Ok(m) if !m.file_type().is_file() => {
            return Err(io::Error::new(
                io::ErrorKind::InvalidInput,
                "exists and is not a regular file",
            ))
        }
        Ok(m) => Some(m.permissions()),
        Err(_) => None,
    };
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let name = path
        .file_name()
        .ok_or_else(|| io::Error::new(io::ErrorKind::InvalidInput, "not a file name"))?;
    let tmp = dir.join(temporary_name(&name.to_string_lossy(), std::process::id()));
    let result = (|| {
        let file = std::fs::File::create(&tmp)?;
        let mut w = io::BufWriter::new(file);
        fill(&mut w)?;
        let file = w.into_inner().map_err(|e| e.into_error())?;
        if let Some(perms) = existing {
            // an overwritten file keeps its permissions
            file.set_permissions(perms)?;
        }
        file.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// Longest file name most file systems take, bytes.
const NAME_MAX: usize = 255;

/// The temporary file's name beside `name`: `.NAME.tmp-PID`, with NAME cut
/// (at a character boundary) so that the whole stays within [`NAME_MAX`]
/// bytes: a target of a valid long name must not fail for its temporary.
fn temporary_name(name: &str, pid: u32) -> String {
    let tail = format!(".tmp-{pid}");
    let room = NAME_MAX - 1 - tail.len();
    let mut end = name.len().min(room);
    while !name.is_char_boundary(end) {
        end -= 1;
    }
    format!(".{}{tail}", &name[..end])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_long_valid_name_is_written_and_leaves_nothing_behind() {
        let dir = std::env::temp_dir().join(format!("flexarm-long-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("dir");
        let name = format!("{}.csv", "é".repeat(62) + &"a".repeat(121)); // 249 bytes
        assert_eq!(name.len(), 249);
        let path = dir.join(&name);
        write_atomic(&path, |w| w.write_all(b"t\n0\n")).expect("written");
        assert_eq!(std::fs::read_to_string(&path).expect("read"), "t\n0\n");
        let left: Vec<_> = std::fs::read_dir(&dir).expect("list").collect();
        assert_eq!(left.len(), 1, "only the file: {left:?}");
        assert!(temporary_name(&name, u32::MAX).len() <= NAME_MAX);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
