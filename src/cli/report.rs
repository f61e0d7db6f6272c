//! `flexarm report`: the paper's study written as a directory.

use super::files::write_file;
use super::stdout::emit;
use super::{bad, Failure};
use crate::atomic;
use crate::report;

/// `flexarm report`: see [`super::Command::Report`].
pub(super) fn write(out: &std::path::Path, set: &[String]) -> Result<(), Failure> {
    use crate::study;
    if out.exists() && !out.is_dir() {
        return Err(bad(format!(
            "--out {}: exists and is not a directory",
            out.display()
        )));
    }
    // the study first: a bad --set leaves no directory behind
    let started = std::time::Instant::now();
    let done = study::run(set).map_err(bad)?;
    std::fs::create_dir_all(out).map_err(|e| bad(format!("--out {}: {e}", out.display())))?;
    let (figures, files) = report::study::figures(&done).map_err(|e| Failure {
        code: 1,
        message: e.to_string(),
    })?;
    for (name, text) in &files {
        write_file("--out", &out.join(name), |w| w.write_all(text.as_bytes()))?;
    }
    let report = out.join("report.md");
    atomic::write_atomic(&report, |w| {
        w.write_all(report::study::markdown(&done, &figures).as_bytes())
    })
    .map_err(|e| bad(format!("{}: {e}", report.display())))?;
    emit(&format!(
        "report written to {} in {:.1} s\n{}\n",
        report.display(),
        started.elapsed().as_secs_f64(),
        report::study::answer(&done)
    ))
}
