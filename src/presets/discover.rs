//! Finding presets to offer: the embedded ones, then the `*.toml` files of a
//! directory and of its `presets/` subdirectory, each with its name and
//! description, or the reason it cannot be loaded (not a regular file, too
//! large, unreadable, a dangling link, invalid TOML): nothing blocks the
//! listing ([`super::read_text`]).

use super::{Origin, EMBEDDED};
use crate::params::Params;
use std::path::{Path, PathBuf};

/// One preset found by [`discover`].
#[derive(Debug, Clone, PartialEq)]
pub struct Entry {
    /// The embedded id, or the path relative to the directory searched.
    pub label: String,
    /// The preset's name (empty when it cannot be loaded).
    pub name: String,
    /// Its one-line description (empty when it cannot be loaded).
    pub description: String,
    /// Where it is.
    pub origin: Origin,
    /// Why it cannot be loaded, if it cannot.
    pub problem: Option<String>,
}

impl Entry {
    /// An entry for a preset text, or for why there is none.
    fn new(label: String, origin: Origin, text: Result<&str, &super::ReadProblem>) -> Entry {
        let parsed = text
            .map_err(|e| e.to_string())
            .and_then(|t| Params::from_toml_str(t).map_err(|e| e.to_string()));
        let (name, description, problem) = match parsed {
            Ok(p) => (p.name, p.description, None),
            Err(problem) => (String::new(), String::new(), Some(problem)),
        };
        Entry {
            label,
            name,
            description,
            origin,
            problem,
        }
    }
}

/// The embedded presets, then the `*.toml` files (but `Cargo.toml`) in
/// `dir/presets` and in `dir`, each directory's sorted by name. A file whose
/// text is exactly an embedded preset's is left out: it is that preset.
pub fn discover(dir: &Path) -> Vec<Entry> {
    let mut out: Vec<Entry> = EMBEDDED
        .iter()
        .map(|e| {
            Entry::new(
                e.id.to_string(),
                Origin::Embedded(e.id.to_string()),
                Ok(e.toml),
            )
        })
        .collect();
    for searched in [dir.join("presets"), dir.to_path_buf()] {
        for path in toml_files(&searched) {
            let label = path
                .strip_prefix(dir)
                .unwrap_or(&path)
                .display()
                .to_string();
            let text = super::read_text(&path);
            if let Ok(t) = &text {
                if EMBEDDED.iter().any(|e| e.toml == t) {
                    continue;
                }
            }
            let text = text.as_deref();
            out.push(Entry::new(label, Origin::File(path), text));
        }
    }
    out
}

/// The `*.toml` files of `dir` but `Cargo.toml`, sorted; none if `dir`
/// cannot be read.
fn toml_files(dir: &Path) -> Vec<PathBuf> {
    let Ok(read) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    let mut files: Vec<PathBuf> = read
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .filter(|p| p.file_name().is_some_and(|n| n != "Cargo.toml"))
        .filter(|p| !p.is_dir())
        .collect();
    files.sort();
    files
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_empty_directory_lists_the_embedded_presets_only() {
        let dir = std::env::temp_dir().join(format!("flexarm-discover-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let found = discover(&dir);
        assert_eq!(found.len(), EMBEDDED.len());
        assert!(found.iter().all(|e| e.problem.is_none()));
        let _ = std::fs::remove_dir_all(&dir);
    }

    /// A link loop and a dangling link are listed with what they are, not
    /// as "no such file".
    #[cfg(unix)]
    #[test]
    fn broken_links_say_what_they_are() {
        let dir = std::env::temp_dir().join(format!("flexarm-links-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::os::unix::fs::symlink("loop.toml", dir.join("loop.toml")).unwrap();
        std::os::unix::fs::symlink("gone.toml", dir.join("dangling.toml")).unwrap();
        let found = discover(&dir);
        let problem = |label: &str| {
            found
                .iter()
                .find(|e| e.label == label)
                .and_then(|e| e.problem.clone())
                .unwrap_or_default()
        };
        assert_eq!(
            problem("loop.toml"),
            "a symbolic link loop (too many levels of links)"
        );
        assert!(
            problem("dangling.toml").starts_with("a symbolic link to a missing file ("),
            "{}",
            problem("dangling.toml")
        );
        let _ = std::fs::remove_dir_all(&dir);
    }
}
