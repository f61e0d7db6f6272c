//! Recovery presets: the unsaved edits the workbench writes when it is
//! interrupted (SIGTERM, SIGHUP, SIGINT: a dropped connection), in the user's
//! state directory, to be offered on the next start.

use crate::atomic::{write_atomic, WriteError};
use crate::params::Params;
use std::io;
use std::path::{Path, PathBuf};
use std::time::{SystemTime, UNIX_EPOCH};

/// Where recovery presets go: `$XDG_STATE_HOME/flexarm`, else
/// `~/.local/state/flexarm` (None without either variable).
pub fn state_dir() -> Option<PathBuf> {
    let from = |var: &str| {
        std::env::var_os(var)
            .filter(|v| !v.is_empty())
            .map(PathBuf::from)
    };
    from("XDG_STATE_HOME")
        .or_else(|| from("HOME").map(|h| h.join(".local").join("state")))
        .map(|d| d.join("flexarm"))
}

/// Write `params` (the edits of the preset shown as `label`) as a recovery
/// preset in `dir`, named after the preset and the time, and return its path.
pub fn save(dir: &Path, params: &Params, label: &str) -> Result<PathBuf, WriteError> {
    std::fs::create_dir_all(dir)?;
    let secs = SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    // the preset's label as a file name: letters, digits, '-', '_' only
    let stem: String = label
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .take(60)
        .collect();
    let path = dir.join(format!("recovered-{stem}-{secs}.toml"));
    let mut p = params.clone();
    p.description = format!("unsaved edits of {label}, kept when flexarm was interrupted");
    let text = p.to_toml_string();
    write_atomic(&path, |w| w.write_all(text.as_bytes()))?;
    Ok(path)
}

/// The newest recovery preset in `dir` not yet loaded, if any: a regular
/// file (anything else of the name is passed over).
pub fn latest(dir: &Path) -> Option<PathBuf> {
    let mut found: Vec<(SystemTime, PathBuf)> = std::fs::read_dir(dir)
        .ok()?
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| {
            p.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| n.starts_with("recovered-") && n.ends_with(".toml"))
        })
        // regular files only (never a link, a pipe or a device)
        .filter_map(|p| {
            let m = std::fs::symlink_metadata(&p).ok()?;
            m.is_file().then_some(())?;
            Some((m.modified().ok()?, p))
        })
        .collect();
    found.sort();
    found.pop().map(|(_, p)| p)
}

/// Mark a recovery preset as taken (renamed to `….toml.loaded`, kept for
/// the record), so that it is not offered again.
pub fn mark_loaded(path: &Path) -> io::Result<()> {
    let mut name = path.as_os_str().to_os_string();
    name.push(".loaded");
    std::fs::rename(path, PathBuf::from(name))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn saved_edits_come_back_as_the_newest_and_are_offered_once() {
        let dir = std::env::temp_dir().join(format!("flexarm-recovery-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        assert!(latest(&dir).is_none(), "no directory: nothing to offer");
        let mut p = Params::default();
        p.surface.alpha_deg = 117.0;
        let path = save(&dir, &p, "fig 3/a").expect("saved");
        let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
        assert!(
            name.starts_with("recovered-fig_3_a-") && name.ends_with(".toml"),
            "{name}"
        );
        assert_eq!(latest(&dir), Some(path.clone()));
        let text = std::fs::read_to_string(&path).expect("readable");
        let back = Params::from_toml_str(&text).expect("a valid preset");
        assert_eq!(back.surface.alpha_deg, 117.0);
        assert!(back.description.contains("fig 3/a"));
        mark_loaded(&path).expect("renamed");
        assert!(latest(&dir).is_none(), "offered once");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
