//! `flexarm report`: the paper's study written as a directory.

use super::files::{finish, scope};
use super::stdout::emit;
use super::{bad, Failure};
use crate::atomic;
use crate::report::{self, study::REPORT_FILE};

/// `flexarm report`: see [`super::Command::Report`]. The directory is
/// checked before the study is run, and written as a whole
/// ([`atomic::write_set`]): afterwards it holds the new report alone, or,
/// after any failure, the old one as it was.
pub(super) fn write(out: &std::path::Path, set: &[String]) -> Result<(), Failure> {
    use crate::study;
    let out = &atomic::directory_path(out);
    let shown = format!("--out {}", out.display());
    atomic::check_set(out, &report::study::is_member).map_err(|e| bad(format!("{shown}: {e}")))?;
    let started = std::time::Instant::now();
    let done = study::run(set).map_err(bad)?;
    let (figures, mut files) = report::study::figures(&done).map_err(|e| Failure {
        code: 1,
        message: e.to_string(),
    })?;
    files.push((
        REPORT_FILE.to_string(),
        report::study::markdown(&done, &figures),
    ));
    let files: Vec<(&str, &[u8])> = files
        .iter()
        .map(|(name, text)| (name.as_str(), text.as_bytes()))
        .collect();
    let scope = scope(&shown)?;
    let written = atomic::write_set(out, &files, &report::study::is_member, Some(&scope));
    let late = scope.end();
    let kept = written.as_ref().ok().cloned().flatten();
    finish(&shown, written.map(|_| ()), late)?;
    let kept = kept.map_or(String::new(), |k| {
        format!(
            "files added to {} while the report was written are kept, with the old report, in {}\n",
            out.display(),
            k.display()
        )
    });
    emit(&format!(
        "report written to {} in {:.1} s ({} files)\n{kept}{}\n",
        out.join(REPORT_FILE).display(),
        started.elapsed().as_secs_f64(),
        files.len(),
        report::study::answer(&done)
    ))
}
