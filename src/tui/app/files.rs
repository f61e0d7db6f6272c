//! Saving, exporting and loading presets as the update function sees them:
//! the effects it asks for ([`Effect::WriteFile`], [`Effect::ReadPreset`],
//! [`Effect::FindPresets`]) and what their answers do to the state.

use super::{
    App, Confirm, Content, Effect, Mode, PresetRead, PromptKind, Undo, WriteError, WriteFile,
    Written,
};
use crate::params::{Checked, ParamError, Params};
use crate::presets::{Entry, Origin};
use std::path::{Path, PathBuf};

/// Why a save, an export or a figure cannot be asked for, in one line.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum WriteRequestError {
    /// The parameters to save did not pass the check.
    #[error(transparent)]
    Save(#[from] ParamError),
    /// The view cannot be drawn (yet).
    #[error(transparent)]
    Figure(#[from] super::figure_export::FigureExportError),
}

/// Why a picker entry was not loaded, in one line.
#[derive(Debug, Clone, thiserror::Error)]
pub enum LoadError {
    /// The preset could not be read or parsed.
    #[error(transparent)]
    Read(std::sync::Arc<crate::presets::PresetError>),
    /// The check refused it.
    #[error("{label}: {error}")]
    Refused {
        /// The entry's label.
        label: String,
        /// The check's line.
        error: ParamError,
    },
}

/// Why a prompt's text names no file to write.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum PromptPathError {
    /// Nothing typed.
    #[error("type a file name")]
    Empty,
    /// A preset saved under another extension than `.toml`.
    #[error("a preset file ends in .toml (the picker lists only *.toml), not .{}", crate::params::shown(.0))]
    NotToml(String),
}

impl App {
    /// Make `params` the document, loaded from `origin` with `baseline` as
    /// what `r` returns to: one step `u` takes back (to the preset and the
    /// edits before), its solve asked for, the time cursor kept within the
    /// new motion.
    fn load_document(&mut self, params: Checked, origin: Origin, baseline: Checked) {
        let before = Undo {
            params: std::mem::replace(&mut self.doc.params, params),
            before_load: Some(Box::new((
                std::mem::replace(&mut self.doc.origin, origin),
                std::mem::replace(&mut self.doc.baseline, baseline),
            ))),
        };
        self.remember(before);
        self.request_solve();
        self.ui.cursor_t = self
            .ui
            .cursor_t
            .clamp(0.0, self.doc.params.trajectory.duration);
    }

    /// Load parameters read from a picker entry: refused, with the reason,
    /// when the check refuses them; solved as any edit is, and unloaded
    /// again if their run cannot be computed ([`App::refuse`]).
    fn load(&mut self, p: Params, entry: &Entry) -> Result<(), LoadError> {
        let p = p.check().map_err(|error| LoadError::Refused {
            label: entry.label.clone(),
            error,
        })?;
        self.load_document(p.clone(), entry.origin.clone(), p);
        self.info(format!("loaded {}", entry.label));
        Ok(())
    }

    /// The effect that writes `path` for a save, an export or a figure, or
    /// why the figure cannot be drawn yet. An export or figure of a run
    /// still being computed waits for it (None: queued, asked again when
    /// the run is in), so that it has the current run.
    pub(super) fn write_request(
        &mut self,
        kind: PromptKind,
        path: PathBuf,
        overwrite: bool,
    ) -> Result<Option<Effect>, WriteRequestError> {
        if kind != PromptKind::Save && self.solving() {
            self.jobs.queued_write = Some((kind, path, overwrite));
            return Ok(None);
        }
        let content = match kind {
            PromptKind::Save => Content::Preset(Box::new(self.to_save(&path)?)),
            PromptKind::Export => {
                let mut bytes = Vec::new();
                // into memory: cannot fail
                let _ = crate::export::csv::write(&mut bytes, &self.results.solution);
                Content::Csv(bytes)
            }
            PromptKind::Figure => Content::Svg(self.view_svg()?),
        };
        Ok(Some(Effect::WriteFile(WriteFile {
            path,
            content,
            overwrite,
        })))
    }

    /// A workbench on a case as the command line gives it: the preset with
    /// its `--set` values ([`crate::presets::Case`]), solved once. The
    /// `--set` values are edits of the preset: the case shows `*`, `r`
    /// returns to the preset as loaded and `s` saves the case as edited (a
    /// preset whose own values the check refuses is taken as set).
    pub fn from_case(case: crate::presets::Case) -> App {
        let mut app = App::new(case.checked, case.origin);
        if let Ok(base) = case.base.check() {
            app.doc.baseline = base;
        }
        app
    }

    /// The case's mark on the status bar and in figures: the preset's name
    /// with `*` when edited (`fig4d*`, [`crate::params::case_label`]).
    pub fn edited_label(&self) -> String {
        crate::params::case_label(&self.preset_label(), self.modified())
    }

    /// Every value that differs from the preset loaded (or last saved), in
    /// the field table's order.
    pub fn edits(&self) -> Vec<crate::params::Difference> {
        self.doc.params.differences(&self.doc.baseline)
    }

    /// The embedded preset the loaded file is a shipped copy of, if it is
    /// one: a file in a `presets/` directory named after an embedded preset
    /// and holding just what it holds (the repository's own presets). No
    /// file is read: the preset as loaded is compared.
    pub fn shipped(&self) -> Option<String> {
        let Origin::File(p) = &self.doc.origin else {
            return None;
        };
        let dir = p.parent()?.file_name()?;
        let stem = p.file_stem()?.to_str()?;
        if dir != "presets" {
            return None;
        }
        let embedded = crate::presets::load_embedded(stem).ok()?;
        (&embedded == self.doc.baseline.params()).then(|| stem.to_string())
    }

    /// The path a save or export prompt starts with. A save: the preset
    /// file loaded (asked before it is overwritten), or `ID-edited.toml`
    /// for an embedded preset and a shipped one (never proposed). An export
    /// or a figure: beside the file loaded (in the current directory for an
    /// embedded or shipped preset), named after the preset, `-edited` when
    /// the case is (`fig4d-edited.csv`, `fig4d-edited-alphas.svg`).
    pub(super) fn default_path(&self, kind: PromptKind) -> String {
        let shipped = self.shipped();
        // a kept-edits file loaded as it is (its preset unknown or gone)
        // lives in the state directory: nothing is proposed there either
        let kept = matches!(&self.doc.origin, Origin::File(p)
            if p.file_name().and_then(|n| n.to_str()).is_some_and(|n| n.starts_with("recovered-")));
        let file = match (&self.doc.origin, &shipped) {
            (Origin::File(p), None) if !kept => Some(p),
            _ => None,
        };
        let stem = match (&self.doc.origin, shipped) {
            (_, Some(id)) => id,
            (Origin::Embedded(id), None) => id.clone(),
            (Origin::File(p), None) => p
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .map(|s| s.trim_start_matches("recovered-").to_string())
                .unwrap_or_else(|| "flexarm".to_string()),
        };
        let edited = self.modified();
        let beside = |name: String| match file {
            Some(p) => p.with_file_name(name).display().to_string(),
            None => name,
        };
        use crate::params::edited_stem;
        match kind {
            PromptKind::Save => match file {
                Some(p) => p.display().to_string(),
                None => format!("{}.toml", edited_stem(&stem, true)),
            },
            PromptKind::Export => beside(format!("{}.csv", edited_stem(&stem, edited))),
            PromptKind::Figure => {
                let view = self.ui.view;
                // "edited vs loaded" says it already
                let stem = match view {
                    super::View::Loaded => stem,
                    _ => edited_stem(&stem, edited),
                };
                beside(format!(
                    "{stem}{}.svg",
                    super::figure_export::file_suffix(view)
                ))
            }
        }
    }

    /// Open the path prompt of `kind` (`s`, `e`, `x`) with its default path,
    /// or say at once why there is nothing to write: a figure of edited
    /// against loaded with nothing edited.
    pub(super) fn open_prompt(&mut self, kind: PromptKind) {
        if kind == PromptKind::Figure
            && self.ui.view == super::View::Loaded
            && self.edits().is_empty()
        {
            self.error(format!(
                "no figure: {}",
                super::figure_export::FigureExportError::NothingEdited
            ));
            return;
        }
        self.ui.mode = Mode::Prompt(super::Prompt {
            kind,
            text: self.default_path(kind),
            error: None,
        });
    }

    /// The file a prompt's text names ([`App::resolve`]), with the
    /// extension of its kind added when it has none (`.toml`, `.csv`,
    /// `.svg`), or why it cannot be one.
    pub(super) fn prompt_path(
        &self,
        kind: PromptKind,
        text: &str,
    ) -> Result<PathBuf, PromptPathError> {
        if text.trim().is_empty() {
            return Err(PromptPathError::Empty);
        }
        let mut path = self.resolve(text);
        let wanted = match kind {
            PromptKind::Save => "toml",
            PromptKind::Export => "csv",
            PromptKind::Figure => "svg",
        };
        match path.extension().and_then(|e| e.to_str()) {
            None | Some("") => {
                path.set_extension(wanted);
            }
            // the picker lists *.toml files: a preset is saved as one
            Some(other) if kind == PromptKind::Save && other != "toml" => {
                return Err(PromptPathError::NotToml(other.to_string()));
            }
            Some(_) => {}
        }
        Ok(path)
    }

    /// The path typed in a prompt: a leading `~/` is the home directory
    /// (`$HOME`), anything else relative is taken from [`App::cwd`].
    pub(super) fn resolve(&self, text: &str) -> PathBuf {
        let text = text.trim();
        let home = std::env::var_os("HOME").filter(|h| !h.is_empty());
        if let (Some(rest), Some(home)) = (text.strip_prefix("~/"), &home) {
            return PathBuf::from(home).join(rest);
        }
        if let (true, Some(home)) = (text == "~", &home) {
            return PathBuf::from(home);
        }
        let p = Path::new(text);
        if p.is_absolute() {
            p.to_path_buf()
        } else {
            self.ui.cwd.join(p)
        }
    }

    /// Offer the newest edits kept in `dir` when an earlier session was
    /// interrupted (`R` loads them), with the preset they were made to read now,
    /// so that `R` puts them back on top of it; the message says how many wait.
    /// Reads files: for setting the workbench up, as `flexarm tui` does.
    pub fn offer_kept_edits(&mut self, dir: &Path) {
        use crate::presets::recovery;
        let Some(path) = recovery::latest(dir) else {
            return;
        };
        let origin = recovery::read_origin(&path);
        let of = match &origin {
            Some(o) => recovery::origin_label(o),
            None => path
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default(),
        };
        let when = std::fs::metadata(&path)
            .and_then(|m| m.modified())
            .map(|t| format!(" at {} UTC", recovery::stamp(t)))
            .unwrap_or_default();
        let n = recovery::waiting(dir);
        let others = match n {
            0 | 1 => format!(" (kept in {})", dir.display()),
            n => format!(" (the newest of {n} kept in {})", dir.display()),
        };
        self.ui.notice = Some(super::Notice::Info(format!(
            "unsaved edits of {of} were kept when flexarm was interrupted{when}: R loads them{others}"
        )));
        self.doc.recovered_from = origin.and_then(|origin| {
            let preset = crate::presets::load_origin(&origin).ok()?.check().ok()?;
            Some(RecoveredFrom {
                path: path.clone(),
                origin,
                preset,
            })
        });
        self.doc.recovered = Some(path);
    }

    /// Put the edits of a recovery preset back on top of the preset they
    /// were made to: `s` and `r` then refer to it, not to the recovery
    /// file, and `u` goes back to what was loaded before.
    fn load_recovered(&mut self, p: Params, from: RecoveredFrom) -> Result<(), LoadError> {
        let label = crate::presets::recovery::origin_label(&from.origin);
        let mut p = p;
        // the recovery file's own name and description are no edit
        p.name = from.preset.name.clone();
        p.description = from.preset.description.clone();
        let p = p.check().map_err(|error| LoadError::Refused {
            label: label.clone(),
            error,
        })?;
        self.load_document(p, from.origin, from.preset);
        let edits = crate::params::differences_text(&self.edits());
        self.info(if edits.is_empty() {
            format!("the kept edits of {label} are its own values: nothing edited")
        } else {
            format!("kept edits of {label} loaded: {edits} (r resets, s saves)")
        });
        Ok(())
    }

    /// The parameters as they are written to `path`. An edited case saved
    /// under a new name (from an embedded preset, or to another file) must
    /// not pass for the case it came from ("alpha = 90 deg" when alpha is now
    /// 102): its name gets ", edited" (`Fig. 4a, edited`, as the CLI names an
    /// edited case) and its description lists the changes.
    /// Saving back to the file it came from keeps the user's name and
    /// description as they are.
    fn to_save(&self, path: &Path) -> Result<Checked, ParamError> {
        let mut out: Params = self.doc.params.params().clone();
        let same_file = matches!(&self.doc.origin, Origin::File(p) if p == path);
        let changes = self.doc.params.changes_from(&self.doc.baseline);
        if changes.is_empty() {
            return out.check();
        }
        // an older save's mark, then the CLI's (`Fig. 4d, edited`)
        const OLD_EDITED: &str = " (edited)";
        const EDITED: &str = ", edited";
        const LIST: &str = "; edited: ";
        // the keys an earlier save listed, then the ones changed since
        let (base, listed) = match out.description.find(LIST) {
            Some(i) => {
                let list = &out.description[i + LIST.len()..];
                let list = list.split(" and ").next().unwrap_or("");
                let keys: Vec<String> = list
                    .split(", ")
                    .filter_map(|kv| kv.split(" = ").next())
                    .map(str::to_string)
                    .collect();
                (out.description[..i].to_string(), keys)
            }
            None => (out.description.clone(), Vec::new()),
        };
        if same_file && listed.is_empty() {
            // a case of its own, saved again: nothing to list
            return out.check();
        }
        if let Some(name) = out.name.strip_suffix(OLD_EDITED) {
            out.name = name.to_string();
        }
        if !out.name.ends_with(EDITED) {
            out.name = crate::params::edited_name(&out.name, true);
        }
        let mut keys: Vec<&str> = listed
            .iter()
            .map(String::as_str)
            .filter(|k| crate::params::field(k).is_some())
            .collect();
        for (f, _) in &changes {
            if !keys.contains(&f.key) {
                keys.push(f.key);
            }
        }
        // every listed value as the file now holds it
        let shown: Vec<String> = keys
            .iter()
            .take(4)
            .filter_map(|k| crate::params::field(k))
            .map(|f| format!("{} = {}", f.key, f.get(&self.doc.params)))
            .collect();
        let more = match keys.len() {
            n if n > 4 => format!(" and {} more", n - 4),
            _ => String::new(),
        };
        out.description = format!("{base}{LIST}{}{more}", shown.join(", "));
        out.check()
    }
}

/// A recovery preset and the preset its edits were made to (read when the
/// workbench starts, [`crate::presets::recovery`]).
#[derive(Debug, Clone, PartialEq)]
pub struct RecoveredFrom {
    /// The recovery preset.
    pub path: PathBuf,
    /// Where the edited preset came from.
    pub origin: Origin,
    /// That preset as it reads now.
    pub preset: Checked,
}

/// The picker's list has been found: show it, the loaded preset selected.
pub(super) fn presets_found(app: &mut App, entries: Vec<Entry>) {
    if let Mode::Picker(pk) = &mut app.ui.mode {
        pk.selected = entries
            .iter()
            .position(|e| e.origin == app.doc.origin)
            .unwrap_or(0);
        pk.entries = entries;
    }
}

/// A picker entry has been read: load it, or say why not (in the picker
/// when it is still open).
pub(super) fn preset_read(app: &mut App, read: PresetRead) {
    let PresetRead { entry, result } = read;
    // a recovery preset whose preset was read at start: back on top of it
    let from = app
        .doc
        .recovered_from
        .take_if(|r| Origin::File(r.path.clone()) == entry.origin);
    match result.map_err(LoadError::Read).and_then(|p| match from {
        Some(from) => app.load_recovered(p, from),
        None => app.load(p, &entry),
    }) {
        Ok(()) => {
            if matches!(app.ui.mode, Mode::Picker(_)) {
                app.ui.mode = Mode::Normal;
            }
        }
        // said once: in the picker where it is open, else on the status line
        Err(e) => match &mut app.ui.mode {
            Mode::Picker(pk) => pk.error = Some(e.to_string()),
            _ => app.error(&e),
        },
    }
}

/// A save or an export has been tried: take the saved file's name, ask
/// before replacing an existing file, or show why it failed in the prompt.
pub(super) fn written(app: &mut App, written: Written) {
    let Written { request, result } = written;
    let shown = request.path.display().to_string();
    match result {
        Ok(()) => {
            match request.content {
                Content::Preset(saved) => {
                    // only once the file is written does the state take its name
                    app.doc.params = *saved;
                    app.doc.baseline = app.doc.params.clone();
                    app.doc.origin = Origin::File(request.path);
                    app.info(format!("saved {shown}"));
                }
                Content::Csv(_) => app.info(format!(
                    "exported {} samples to {shown}",
                    app.results.solution.series.len()
                )),
                Content::Svg(_) => app.info(format!("figure written to {shown}")),
            }
            if matches!(app.ui.mode, Mode::Prompt(_)) {
                app.ui.mode = Mode::Normal;
            }
        }
        Err(WriteError::Exists) => {
            if matches!(app.ui.mode, Mode::Prompt(_)) {
                app.ui.mode = Mode::Confirm(Confirm::Overwrite {
                    kind: request.content.kind(),
                    path: request.path,
                });
            }
        }
        Err(WriteError::BadTarget(e)) => {
            if let Mode::Prompt(pr) = &mut app.ui.mode {
                pr.error = Some(e);
            }
        }
        // said once: in the prompt where it is open (it replaces an older
        // error there), else on the status line
        Err(WriteError::Failed(e)) => match &mut app.ui.mode {
            Mode::Prompt(pr) => pr.error = Some(e),
            _ => app.error(&e),
        },
    }
}

#[cfg(test)]
#[path = "files_tests.rs"]
mod tests;
