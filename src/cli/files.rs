//! The files the commands write: each target checked before the work, then
//! written atomically ([`atomic`]) within a signal scope, and the outcome
//! said as it is: written, or not written and the old file kept.

use super::{bad, Failure};
use crate::atomic::{self, Scope, WriteError};
use crate::presets::Origin;
use std::io::Write;
use std::path::{Path, PathBuf};

/// The path an option (`--csv`, `--svg`) names, checked before any work
/// ([`atomic::check_file`]: no link, directory or device; a writable
/// directory), and not the input preset file.
pub(super) fn output_path(option: &str, path: &str, input: &Origin) -> Result<PathBuf, Failure> {
    let path = PathBuf::from(path);
    let refused = |e: atomic::TargetError| bad(format!("{option} {}: {e}", path.display()));
    atomic::check_file(&path).map_err(refused)?;
    if let Origin::File(input) = input {
        atomic::check_not_input(&path, input).map_err(refused)?;
    }
    Ok(path)
}

/// Refuse `--json` with `--csv -`: both would write to stdout.
pub(super) fn one_stdout(json: bool, csv: Option<&str>) -> Result<(), Failure> {
    if json && csv == Some("-") {
        return Err(bad(
            "--json and --csv - would both write to stdout: give --csv a file name",
        ));
    }
    Ok(())
}

/// The file `--csv` names (None for none or `-`), checked as
/// [`output_path`] does.
pub(super) fn csv_file(csv: Option<&str>, input: &Origin) -> Result<Option<PathBuf>, Failure> {
    match csv {
        Some("-") | None => Ok(None),
        Some(path) => output_path("--csv", path, input).map(Some),
    }
}

/// A signal scope for the write `what` names.
pub(super) fn scope(what: &str) -> Result<Scope, Failure> {
    Scope::start().map_err(|e| Failure {
        code: 1,
        message: format!("{what}: {e}"),
    })
}

/// Write the file an option names, atomically, within a signal scope: a
/// terminating signal stops the write, whose temporary file is removed,
/// and the old file is kept.
pub(super) fn write_file(
    option: &str,
    path: &Path,
    fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<(), Failure> {
    let shown = format!("{option} {}", path.display());
    let scope = scope(&shown)?;
    let written = atomic::write_atomic_in(path, Some(&scope), fill);
    finish(&shown, written, scope.end())
}

/// The outcome of a write as the user reads it: `written`, and `late`, a
/// signal caught after the file (or set) took the old one's place. Exit
/// 128 + the signal's number after a signal, 2 for a target that cannot be
/// written, 1 for a failure of the write itself.
pub(super) fn finish(
    shown: &str,
    written: Result<(), WriteError>,
    late: Option<i32>,
) -> Result<(), Failure> {
    match (written, late) {
        (Err(e), _) => Err(Failure {
            code: match &e {
                WriteError::Interrupted { signal, .. } => 128 + signal,
                WriteError::Target(_) | WriteError::Foreign { .. } => super::EXIT_BAD_INPUT,
                WriteError::Io(_) => 1,
            },
            message: format!("{shown}: {e}"),
        }),
        (Ok(()), Some(signal)) => Err(Failure {
            code: 128 + signal,
            message: format!(
                "{shown}: written, then interrupted by {}",
                atomic::signal_name(signal)
            ),
        }),
        (Ok(()), None) => Ok(()),
    }
}
