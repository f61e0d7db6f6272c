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

impl App {
    /// Load parameters read from a picker entry: refused, with the reason,
    /// when the check refuses them; solved as any edit is, and unloaded
    /// again if their run cannot be computed ([`App::refuse`]).
    fn load(&mut self, p: Params, entry: &Entry) -> Result<(), LoadError> {
        let p = p.check().map_err(|error| LoadError::Refused {
            label: entry.label.clone(),
            error,
        })?;
        // loading is a step `u` takes back, to the preset and edits before
        let before = Undo {
            params: std::mem::replace(&mut self.params, p.clone()),
            before_load: Some(Box::new((
                std::mem::replace(&mut self.origin, entry.origin.clone()),
                std::mem::replace(&mut self.baseline, p),
            ))),
        };
        self.remember(before);
        self.request_solve();
        self.cursor_t = self.cursor_t.clamp(0.0, self.params.trajectory.duration);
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
        if kind != PromptKind::Save && self.pending && self.background {
            self.queued_write = Some((kind, path, overwrite));
            return Ok(None);
        }
        let content = match kind {
            PromptKind::Save => Content::Preset(Box::new(self.to_save(&path)?)),
            PromptKind::Export => {
                self.settle();
                Content::Csv
            }
            PromptKind::Figure => {
                self.settle();
                Content::Svg(self.view_svg()?)
            }
        };
        Ok(Some(Effect::WriteFile(WriteFile {
            path,
            content,
            overwrite,
        })))
    }

    /// The path a save or export prompt starts with: the preset file loaded
    /// (a CSV beside it), or a name after the embedded preset.
    pub(super) fn default_path(&self, kind: PromptKind) -> String {
        let stem = match &self.origin {
            Origin::Embedded(id) => id.clone(),
            Origin::File(p) => p
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "flexarm".to_string()),
        };
        match (kind, &self.origin) {
            (PromptKind::Save, Origin::File(p)) => p.display().to_string(),
            (PromptKind::Save, Origin::Embedded(_)) => format!("{stem}-edited.toml"),
            // beside the preset file it came from
            (PromptKind::Export, Origin::File(p)) => p.with_extension("csv").display().to_string(),
            (PromptKind::Export, Origin::Embedded(_)) => format!("{stem}.csv"),
            // where the CSV goes, named after the view
            (PromptKind::Figure, origin) => {
                let name = format!(
                    "{stem}{}.svg",
                    super::figure_export::file_suffix(self.views.view)
                );
                match origin {
                    Origin::File(p) => p.with_file_name(name).display().to_string(),
                    Origin::Embedded(_) => name,
                }
            }
        }
    }

    /// The path typed in a prompt, taken relative to [`App::cwd`].
    pub(super) fn resolve(&self, text: &str) -> PathBuf {
        let p = Path::new(text.trim());
        if p.is_absolute() {
            p.to_path_buf()
        } else {
            self.cwd.join(p)
        }
    }

    /// The parameters as they are written to `path`. An edited case saved
    /// under a new name (from an embedded preset, or to another file) must
    /// not pass for the case it came from ("alpha = 90 deg" when alpha is now
    /// 102): its name gets "(edited)" and its description lists the changes.
    /// Saving back to the file it came from keeps the user's name and
    /// description as they are.
    fn to_save(&self, path: &Path) -> Result<Checked, ParamError> {
        let mut out: Params = self.params.params().clone();
        let same_file = matches!(&self.origin, Origin::File(p) if p == path);
        let changes = self.params.changes_from(&self.baseline);
        if changes.is_empty() {
            return out.check();
        }
        const EDITED: &str = " (edited)";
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
        if !out.name.ends_with(EDITED) {
            out.name.push_str(EDITED);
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
            .map(|f| format!("{} = {}", f.key, f.get(&self.params)))
            .collect();
        let more = match keys.len() {
            n if n > 4 => format!(" and {} more", n - 4),
            _ => String::new(),
        };
        out.description = format!("{base}{LIST}{}{more}", shown.join(", "));
        out.check()
    }
}

/// The picker's list has been found: show it, the loaded preset selected.
pub(super) fn presets_found(app: &mut App, entries: Vec<Entry>) {
    if let Mode::Picker(pk) = &mut app.mode {
        pk.selected = entries
            .iter()
            .position(|e| e.origin == app.origin)
            .unwrap_or(0);
        pk.entries = entries;
    }
}

/// A picker entry has been read: load it, or say why not (in the picker
/// when it is still open).
pub(super) fn preset_read(app: &mut App, read: PresetRead) {
    let PresetRead { entry, result } = read;
    match result
        .map_err(LoadError::Read)
        .and_then(|p| app.load(p, &entry))
    {
        Ok(()) => {
            if matches!(app.mode, Mode::Picker(_)) {
                app.mode = Mode::Normal;
            }
        }
        // said once: in the picker where it is open, else on the status line
        Err(e) => match &mut app.mode {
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
                    app.params = *saved;
                    app.baseline = app.params.clone();
                    app.origin = Origin::File(request.path);
                    app.info(format!("saved {shown}"));
                }
                Content::Csv => app.info(format!(
                    "exported {} samples to {shown}",
                    app.solution.series.len()
                )),
                Content::Svg(_) => app.info(format!("figure written to {shown}")),
            }
            if matches!(app.mode, Mode::Prompt(_)) {
                app.mode = Mode::Normal;
            }
        }
        Err(WriteError::Exists) => {
            if matches!(app.mode, Mode::Prompt(_)) {
                app.mode = Mode::Confirm(Confirm::Overwrite {
                    kind: request.content.kind(),
                    path: request.path,
                });
            }
        }
        Err(WriteError::BadTarget(e)) => {
            if let Mode::Prompt(pr) = &mut app.mode {
                pr.error = Some(e);
            }
        }
        // said once: in the prompt where it is open (it replaces an older
        // error there), else on the status line
        Err(WriteError::Failed(e)) => match &mut app.mode {
            Mode::Prompt(pr) => pr.error = Some(e),
            _ => app.error(&e),
        },
    }
}
