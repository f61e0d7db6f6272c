//! Recovery presets: the unsaved edits the workbench writes when it is
//! interrupted (SIGTERM, SIGHUP, SIGINT: a dropped connection), in the user's
//! state directory, to be offered on the next start.
//!
//! A recovery preset is an ordinary preset TOML whose first line records
//! where the edits came from, as a comment the preset loader passes over:
//! `# flexarm-recovered-from: embedded fig4a` or
//! `# flexarm-recovered-from: file "/home/me/fig4a-edited.toml"` (the path
//! as a JSON string). `R` puts the edits back on top of that preset, so that
//! `s` and `r` refer to it, not to the recovery file. At most one is kept
//! per origin (a newer one replaces the older, loaded or not) and at most
//! [`MAX_KEPT`] in all; each is named after its preset and the time,
//! `recovered-fig4a-edited-20261225-0130.toml` (UTC).

use crate::atomic::{write_atomic, WriteError};
use crate::params::Params;
use crate::presets::Origin;
use std::io;
use std::path::{Path, PathBuf};
use std::time::{SystemTime, UNIX_EPOCH};

/// The comment that opens a recovery preset, before its origin.
pub const ORIGIN_LINE: &str = "# flexarm-recovered-from: ";

/// The most recovery presets (waiting or loaded) kept in the directory: the
/// oldest beyond it are removed when a new one is written.
pub const MAX_KEPT: usize = 5;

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

/// The line that records `origin` (None for a path that is not UTF-8).
fn origin_line(origin: &Origin) -> Option<String> {
    match origin {
        Origin::Embedded(id) => Some(format!("{ORIGIN_LINE}embedded {id}")),
        Origin::File(p) => {
            let p = p.to_str()?;
            Some(format!(
                "{ORIGIN_LINE}file {}",
                serde_json::Value::String(p.to_string())
            ))
        }
    }
}

/// The origin a recovery preset's text records, if it records one.
pub fn origin_of(text: &str) -> Option<Origin> {
    let line = text.lines().next()?.strip_prefix(ORIGIN_LINE)?;
    if let Some(id) = line.strip_prefix("embedded ") {
        return Some(Origin::Embedded(id.trim().to_string()));
    }
    let quoted = line.strip_prefix("file ")?;
    let path: String = serde_json::from_str(quoted.trim()).ok()?;
    Some(Origin::File(PathBuf::from(path)))
}

/// The origin the recovery preset at `path` records, if it can be read and
/// records one.
pub fn read_origin(path: &Path) -> Option<Origin> {
    let text = crate::presets::read_text(path).ok()?;
    origin_of(&text)
}

/// The short name of `origin`: the embedded id or the file name.
pub fn origin_label(origin: &Origin) -> String {
    match origin {
        Origin::Embedded(id) => id.clone(),
        Origin::File(p) => p
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| p.display().to_string()),
    }
}

/// `20261225-0130`: the time `t` in UTC, to the minute.
pub fn stamp(t: SystemTime) -> String {
    let secs = t.duration_since(UNIX_EPOCH).map_or(0, |d| d.as_secs());
    let (days, rest) = (secs / 86_400, secs % 86_400);
    // days since 1970-01-01 to a civil date (Howard Hinnant's algorithm)
    let z = days as i64 + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    format!(
        "{y:04}{m:02}{d:02}-{:02}{:02}",
        rest / 3600,
        rest % 3600 / 60
    )
}

/// The stem a recovery preset of `origin` is named after: the preset's name
/// as a file name (letters, digits, '-', '_' only), never with a second
/// `recovered-` (an old recovery file loaded as such).
fn stem_of(origin: &Origin) -> String {
    let label = match origin {
        Origin::Embedded(id) => id.clone(),
        Origin::File(p) => p
            .file_stem()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default(),
    };
    let mut label = label.as_str();
    while let Some(rest) = label.strip_prefix("recovered-") {
        label = rest;
    }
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
    if stem.is_empty() {
        "preset".to_string()
    } else {
        stem
    }
}

/// Whether `name` is a recovery preset's file name, waiting (`….toml`) or
/// loaded (`….toml.loaded`).
fn is_recovery_name(name: &str, loaded: bool) -> bool {
    name.starts_with("recovered-")
        && (name.ends_with(".toml") || (loaded && name.ends_with(".toml.loaded")))
}

/// The recovery presets of `dir` (regular files only, never a link, a pipe
/// or a device), with their times, oldest first; `loaded` takes the loaded
/// ones too.
fn kept(dir: &Path, loaded: bool) -> Vec<(SystemTime, PathBuf)> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    let mut found: Vec<(SystemTime, PathBuf)> = entries
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| {
            p.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| is_recovery_name(n, loaded))
        })
        .filter_map(|p| {
            let m = std::fs::symlink_metadata(&p).ok()?;
            m.is_file().then_some(())?;
            Some((m.modified().ok()?, p))
        })
        .collect();
    found.sort();
    found
}

/// Write `params` (the edits of the preset loaded from `origin`) as a
/// recovery preset in `dir`, named after the preset and the time, and
/// return its path. A recovery preset loaded as such (`origin` is one)
/// records the preset it came from in turn. The older recovery presets of
/// the same origin are removed, and the oldest beyond [`MAX_KEPT`].
pub fn save(dir: &Path, params: &Params, origin: &Origin) -> Result<PathBuf, WriteError> {
    std::fs::create_dir_all(dir)?;
    let origin = match origin {
        Origin::File(p) => read_origin(p).unwrap_or_else(|| origin.clone()),
        o => o.clone(),
    };
    let now = SystemTime::now();
    let when = stamp(now);
    let stem = stem_of(&origin);
    // a file of another origin with the same name and minute keeps its name
    let mut path = dir.join(format!("recovered-{stem}-{when}.toml"));
    let mut n = 2;
    while path.exists() && read_origin(&path).as_ref() != Some(&origin) {
        path = dir.join(format!("recovered-{stem}-{when}-{n}.toml"));
        n += 1;
    }
    let mut p = params.clone();
    p.description = format!(
        "unsaved edits of {}, kept when flexarm was interrupted ({when} UTC)",
        origin_label(&origin)
    );
    let mut text = String::new();
    if let Some(line) = origin_line(&origin) {
        text.push_str(&line);
        text.push('\n');
    }
    text.push_str(&p.to_toml_string());
    write_atomic(&path, |w| w.write_all(text.as_bytes()))?;
    // one per origin: the older ones of this origin go, loaded or not
    let all = kept(dir, true);
    for (_, old) in &all {
        if old != &path && read_origin(old).as_ref() == Some(&origin) {
            let _ = std::fs::remove_file(old);
        }
    }
    // and a few in all
    let all = kept(dir, true);
    for (_, old) in all.iter().take(all.len().saturating_sub(MAX_KEPT)) {
        if old != &path {
            let _ = std::fs::remove_file(old);
        }
    }
    Ok(path)
}

/// The newest recovery preset in `dir` not yet loaded, if any: a regular
/// file (anything else of the name is passed over).
pub fn latest(dir: &Path) -> Option<PathBuf> {
    kept(dir, false).pop().map(|(_, p)| p)
}

/// How many recovery presets in `dir` wait to be loaded.
pub fn waiting(dir: &Path) -> usize {
    kept(dir, false).len()
}

/// Mark a recovery preset as taken (renamed to `….toml.loaded`, kept for
/// the record until a newer one of its origin replaces it), so that it is
/// not offered again.
pub fn mark_loaded(path: &Path) -> io::Result<()> {
    let mut name = path.as_os_str().to_os_string();
    name.push(".loaded");
    std::fs::rename(path, PathBuf::from(name))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("flexarm-recovery-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        dir
    }

    #[test]
    fn saved_edits_come_back_as_the_newest_and_are_offered_once() {
        let dir = scratch("once");
        assert!(latest(&dir).is_none(), "no directory: nothing to offer");
        let mut p = Params::default();
        p.surface.alpha_deg = 117.0;
        let origin = Origin::File("/some/where/fig 3/a.toml".into());
        let path = save(&dir, &p, &origin).expect("saved");
        let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
        assert!(
            name.starts_with("recovered-a-") && name.ends_with(".toml"),
            "{name}"
        );
        // a readable date, not epoch seconds: recovered-a-20261225-0130.toml
        let date = &name["recovered-a-".len()..name.len() - ".toml".len()];
        assert_eq!(date.len(), 13, "{date}");
        assert_eq!(&date[8..9], "-", "{date}");
        assert_eq!(latest(&dir), Some(path.clone()));
        let text = std::fs::read_to_string(&path).expect("readable");
        let back = Params::from_toml_str(&text).expect("a valid preset");
        assert_eq!(back.surface.alpha_deg, 117.0);
        assert!(back.description.contains("a.toml"));
        assert_eq!(read_origin(&path), Some(origin));
        mark_loaded(&path).expect("renamed");
        assert!(latest(&dir).is_none(), "offered once");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn one_is_kept_per_origin_and_a_recovery_file_records_its_own_origin() {
        let dir = scratch("per-origin");
        let p = Params::default();
        let fig4a = Origin::Embedded("fig4a".into());
        let first = save(&dir, &p, &fig4a).unwrap();
        mark_loaded(&first).unwrap();
        let other = save(&dir, &p, &Origin::Embedded("fig3b".into())).unwrap();
        // interrupted again with the recovery file loaded as such: named
        // and recorded after fig4a, and the older fig4a one replaced
        let again = save(&dir, &p, &Origin::File(other.clone())).unwrap();
        let name = again.file_name().unwrap().to_str().unwrap().to_string();
        assert!(name.starts_with("recovered-fig3b-"), "{name}");
        let third = save(&dir, &p, &fig4a).unwrap();
        assert_eq!(read_origin(&third), Some(fig4a));
        let names: Vec<String> = kept(&dir, true)
            .into_iter()
            .map(|(_, p)| p.file_name().unwrap().to_string_lossy().into_owned())
            .collect();
        assert_eq!(names.len(), 2, "{names:?}");
        assert!(names.iter().all(|n| !n.contains("recovered-recovered")));
        assert_eq!(waiting(&dir), 2);
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn the_stamp_is_the_utc_date_and_minute() {
        let t = UNIX_EPOCH + std::time::Duration::from_secs(1_797_762_120);
        assert_eq!(stamp(t), "20261220-1022");
        assert_eq!(stamp(UNIX_EPOCH), "19700101-0000");
    }

    #[test]
    fn a_file_path_is_recorded_whole() {
        let o = Origin::File("/tmp/a \"b\"/c.toml".into());
        let line = origin_line(&o).unwrap();
        assert_eq!(origin_of(&format!("{line}\nname = \"x\"\n")), Some(o));
        assert_eq!(origin_of("name = \"x\"\n"), None);
    }
}
