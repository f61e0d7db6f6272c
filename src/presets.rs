//! The embedded presets (the paper's twelve cases and teaching cases),
//! loading a preset from a file or by name, and finding the presets of a
//! directory ([`discover()`]).

mod discover;
mod read;
pub mod recovery;

pub use discover::{discover, Entry};
pub use read::{read_text, ReadProblem};

use crate::params::{ParamError, Params};
use std::path::{Path, PathBuf};

/// The paper's surface positions, m (docs/model.md §11): the rows of its grid,
/// its figures 3, 4 and 5.
pub const PAPER_RX: [f64; 3] = [1.3, 1.4, 1.5];

/// The paper's surface inclinations, deg: the columns of its grid, the
/// panels a–d of each figure.
pub const PAPER_ALPHAS: [f64; 4] = [90.0, 100.0, 110.0, 120.0];

/// The embedded preset of the paper case at `rx` (index in [`PAPER_RX`]) and
/// `alpha` (index in [`PAPER_ALPHAS`]), e.g. `fig4d`.
pub fn paper_case_id(rx: usize, alpha: usize) -> String {
    format!("fig{}{}", rx + 3, ['a', 'b', 'c', 'd'][alpha])
}

/// An embedded preset: its id (what `flexarm run ID` takes) and TOML text.
#[derive(Debug, Clone, Copy)]
pub struct Embedded {
    /// Identifier, e.g. `fig4d`.
    pub id: &'static str,
    /// The TOML text of `presets/ID.toml`.
    pub toml: &'static str,
}

macro_rules! embed {
    ($($id:literal),* $(,)?) => {
        &[$(Embedded { id: $id, toml: include_str!(concat!("../presets/", $id, ".toml")) }),*]
    };
}

/// Every embedded preset, paper cases first.
pub static EMBEDDED: &[Embedded] = embed!(
    "fig3a",
    "fig3b",
    "fig3c",
    "fig3d",
    "fig4a",
    "fig4b",
    "fig4c",
    "fig4d",
    "fig5a",
    "fig5b",
    "fig5c",
    "fig5d",
    "free-motion",
    "gentle-contact",
    "quintic-profile",
);

/// The preset the workbench and `cargo run` open on.
pub const DEFAULT_PRESET: &str = "fig3a";

/// Why a preset could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum PresetError {
    /// Neither a readable file nor an embedded name.
    #[error("no preset named `{0}` and no such file{hint} (embedded presets: {list})", hint = preset_hint(.0), list = names().join(", "))]
    NotFound(String),
    /// A symbolic link that leads to no file: a loop, or a missing target.
    #[error("{}: {problem}", path.display())]
    Link {
        /// The link.
        path: PathBuf,
        /// Where it fails.
        problem: LinkProblem,
    },
    /// The file exists but cannot be read ([`read_text`]).
    #[error("{}: {problem}", path.display())]
    Unreadable {
        /// The file.
        path: PathBuf,
        /// Why.
        problem: ReadProblem,
    },
    /// The TOML is malformed or a value is refused.
    #[error("{origin}: {source}")]
    Invalid {
        /// File path or embedded name.
        origin: String,
        /// What is wrong.
        source: ParamError,
    },
}

/// Why a symbolic link leads to no file.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum LinkProblem {
    /// The links lead back to themselves (the OS's ELOOP).
    #[error("a symbolic link loop (too many levels of links)")]
    Loop,
    /// The last link names a file that does not exist.
    #[error("a symbolic link to a missing file ({})", crate::params::shown(&.0.display().to_string()))]
    Dangling(PathBuf),
}

/// The most links [`link_problem`] follows before it calls the chain a loop
/// (Linux's own limit is 40).
const MAX_LINKS: usize = 64;

/// Why `path`, a symbolic link, leads to no file, if it is one that does not:
/// a loop, or a link to a missing file. `None` for anything else (a file, a
/// link to a file, a missing path, a directory that cannot be read).
pub fn link_problem(path: &Path) -> Option<LinkProblem> {
    let is_link = std::fs::symlink_metadata(path).is_ok_and(|m| m.file_type().is_symlink());
    if !is_link {
        return None;
    }
    match std::fs::metadata(path) {
        Ok(_) => return None,
        Err(e) if e.raw_os_error() == Some(rustix::io::Errno::LOOP.raw_os_error()) => {
            return Some(LinkProblem::Loop)
        }
        Err(_) => {}
    }
    let mut at = path.to_path_buf();
    for _ in 0..MAX_LINKS {
        match std::fs::read_link(&at) {
            Ok(target) => {
                at = match at.parent() {
                    Some(dir) if target.is_relative() => dir.join(&target),
                    _ => target,
                };
            }
            // `at` is no link: the chain ends at it; a missing file there is
            // a dangling link, any other failure (a part that is not a
            // directory, no permission) the OS's own to name
            Err(_) => {
                return match std::fs::symlink_metadata(&at) {
                    Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                        Some(LinkProblem::Dangling(at))
                    }
                    _ => None,
                };
            }
        }
    }
    Some(LinkProblem::Loop)
}

/// Where a loaded preset came from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Origin {
    /// An embedded preset, by id.
    Embedded(String),
    /// A file.
    File(PathBuf),
}

impl std::fmt::Display for Origin {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Origin::Embedded(id) => write!(f, "{id}"),
            Origin::File(p) => write!(f, "{}", p.display()),
        }
    }
}

/// ", did you mean `fig4d`?" naming the embedded preset closest to `spec`
/// (`Fig4d`, `fig4`, `fig4dd`), or empty when none is close.
fn preset_hint(spec: &str) -> String {
    closest_preset(spec)
        .map(|id| format!(", did you mean `{id}`?"))
        .unwrap_or_default()
}

/// The embedded preset a mistyped name most likely meant
/// ([`crate::params::closest`]: case aside, one edit, two for a long name).
pub fn closest_preset(spec: &str) -> Option<&'static str> {
    let max = if spec.chars().count() > 6 { 2 } else { 1 };
    crate::params::closest(spec, names(), max)
}

/// The ids of the embedded presets.
pub fn names() -> Vec<&'static str> {
    EMBEDDED.iter().map(|e| e.id).collect()
}

/// The embedded preset with this id.
pub fn embedded(id: &str) -> Option<&'static Embedded> {
    EMBEDDED.iter().find(|e| e.id == id)
}

/// Parse an embedded preset.
pub fn load_embedded(id: &str) -> Result<Params, PresetError> {
    let e = embedded(id).ok_or_else(|| PresetError::NotFound(id.to_string()))?;
    Params::from_toml_str(e.toml).map_err(|source| PresetError::Invalid {
        origin: id.to_string(),
        source,
    })
}

/// Load a preset file.
pub fn load_file(path: &Path) -> Result<Params, PresetError> {
    let text = read_text(path).map_err(|problem| match problem {
        ReadProblem::Link(problem) => PresetError::Link {
            path: path.to_path_buf(),
            problem,
        },
        problem => PresetError::Unreadable {
            path: path.to_path_buf(),
            problem,
        },
    })?;
    Params::from_toml_str(&text).map_err(|source| PresetError::Invalid {
        origin: path.display().to_string(),
        source,
    })
}

/// Load the preset at `origin` again.
pub fn load_origin(origin: &Origin) -> Result<Params, PresetError> {
    match origin {
        Origin::Embedded(id) => load_embedded(id),
        Origin::File(path) => load_file(path),
    }
}

/// Load `spec`: an existing file path, else an embedded preset id. A spec that
/// looks like a path (contains a separator or ends in `.toml`) is only a path.
pub fn load(spec: &str) -> Result<(Params, Origin), PresetError> {
    let path = Path::new(spec);
    if path.is_file() {
        return Ok((load_file(path)?, Origin::File(path.to_path_buf())));
    }
    if let Some(problem) = link_problem(path) {
        return Err(PresetError::Link {
            path: path.to_path_buf(),
            problem,
        });
    }
    let looks_like_path = spec.contains('/') || spec.contains('\\') || spec.ends_with(".toml");
    if !looks_like_path {
        if let Some(e) = embedded(spec) {
            return Ok((load_embedded(e.id)?, Origin::Embedded(e.id.to_string())));
        }
    }
    if looks_like_path && path.exists() {
        // a directory, a named pipe, a device: said what it is, unread
        return load_file(path).map(|p| (p, Origin::File(path.to_path_buf())));
    }
    Err(PresetError::NotFound(spec.to_string()))
}

/// A case as a command solves it: the preset it was loaded from (`base`),
/// the parameters after the `--set`s (`checked`), and where the preset came
/// from. It is *edited* when the two differ (docs/model.md names the
/// convention, [`crate::params::case_name`]).
#[derive(Debug, Clone)]
pub struct Case {
    /// The preset as loaded, before any `--set`.
    pub base: Params,
    /// The parameters solved, through the one check.
    pub checked: crate::params::Checked,
    /// Where the preset came from.
    pub origin: Origin,
}

impl Case {
    /// The fields where the case differs from its preset, in table order.
    pub fn differences(&self) -> Vec<crate::params::Difference> {
        self.checked.differences(&self.base)
    }

    /// True when the case differs from its preset.
    pub fn is_edited(&self) -> bool {
        !self.differences().is_empty()
    }

    /// The origin, with `*` when edited: `fig4d`, `fig4d*`.
    pub fn label(&self) -> String {
        crate::params::case_label(&self.origin.to_string(), self.is_edited())
    }

    /// The name with the origin: `Fig. 4d (fig4d)`, `Fig. 4d, edited (fig4d*)`.
    pub fn name(&self) -> String {
        crate::params::case_name(
            &self.checked.name,
            &self.origin.to_string(),
            self.is_edited(),
        )
    }
}
