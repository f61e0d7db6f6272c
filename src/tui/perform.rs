//! The workbench's file I/O, as every executor performs it: finding presets,
//! reading one, writing a preset, a CSV file or a figure, each answered by a
//! message.

use super::app::{Content, Effect, Msg, PresetRead, WriteError, WriteFile, Written};
use crate::atomic;
use crate::presets;
use std::path::Path;

/// Perform a file effect (finding presets, reading one, taking a recovery
/// file, writing a file): the message that answers it. Any other effect is
/// given back, for the executor to do.
pub(crate) fn file(effect: Effect) -> Result<Msg, Box<Effect>> {
    Ok(match effect {
        Effect::FindPresets(dir) => Msg::PresetsFound(presets::discover(&dir)),
        Effect::ReadPreset(entry) => {
            let result = presets::load_origin(&entry.origin).map_err(std::sync::Arc::new);
            Msg::PresetRead(Box::new(PresetRead { entry, result }))
        }
        Effect::TakeRecovered(entry) => {
            let result = presets::load_origin(&entry.origin).map_err(std::sync::Arc::new);
            if let (Ok(_), presets::Origin::File(path)) = (&result, &entry.origin) {
                // offered once: a failure to rename only means it is offered again
                let _ = presets::recovery::mark_loaded(path);
            }
            Msg::PresetRead(Box::new(PresetRead { entry, result }))
        }
        Effect::WriteFile(request) => {
            let result = write_file(&request);
            Msg::Written(Box::new(Written { request, result }))
        }
        other => return Err(Box::new(other)),
    })
}

/// Write a preset, a CSV or a figure, atomically, from what the request
/// carries (the state is not read). Unless asked to
/// overwrite, a path that cannot be a file or a file that exists is left
/// alone.
fn write_file(request: &WriteFile) -> Result<(), WriteError> {
    let path = &request.path;
    if !request.overwrite {
        check_target(path)?;
        if path.exists() {
            return Err(WriteError::Exists);
        }
    }
    match &request.content {
        Content::Preset(params) => {
            let text = params.to_toml_string();
            atomic::write_atomic(path, |w| w.write_all(text.as_bytes()))
        }
        Content::Csv(bytes) => atomic::write_atomic(path, |w| w.write_all(bytes)),
        Content::Svg(text) => atomic::write_atomic(path, |w| w.write_all(text.as_bytes())),
    }
    .map_err(|e| WriteError::Failed(format!("{}: cannot write: {e}", path.display())))
}

/// Why a save or export target cannot be written ([`atomic::check_file`]),
/// checked before asking to overwrite.
fn check_target(path: &Path) -> Result<(), WriteError> {
    atomic::check_file(path).map_err(|e| {
        WriteError::BadTarget(match e {
            atomic::TargetError::Directory => {
                format!("{} is a directory: type a file name", path.display())
            }
            e => format!("{}: {e}", path.display()),
        })
    })
}
