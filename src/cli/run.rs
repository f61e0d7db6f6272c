//! `flexarm run` and `flexarm simulate`: one case solved, its summary and series.

use super::files::{csv_file, one_stdout, write_file};
use super::stdout::write_with;
use super::{bad, load_case, Failure};
use crate::engine;
use crate::export;
use crate::params::{self, Checked};
use crate::report;
use std::io::Write;

pub(super) fn run(
    spec: &str,
    set: &[String],
    csv: Option<&str>,
    json: bool,
) -> Result<(), Failure> {
    one_stdout(json, csv)?;
    let case = load_case(spec, set)?;
    let edits = case.differences();
    let (p, origin) = (case.checked, case.origin);
    let csv_path = csv_file(csv, &origin)?;
    if json && csv.is_none() {
        // the summary alone: the series nobody reads are not kept
        let summary = engine::summarise_only(&p, &mut engine::Workspace::default()).map_err(bad)?;
        let text = format!("{}\n", report::summary_json(&p, &edits, &summary));
        return write_with(|w| w.write_all(text.as_bytes()));
    }
    let sol = solved(&p)?;
    let summary = || {
        if json {
            format!("{}\n", report::json(&p, &edits, &sol))
        } else {
            let note = csv_path
                .as_ref()
                .map(|path| format!("\nCSV written to {}\n", path.display()))
                .unwrap_or_default();
            format!(
                "{}{note}",
                report::text(&p, &origin.to_string(), &edits, &sol)
            )
        }
    };
    print_results(
        csv,
        csv_path.as_deref(),
        |w| export::csv::write(w, &sol),
        summary,
    )
}

/// The solution of `p`, or its failure in one line.
fn solved(p: &Checked) -> Result<engine::Solution, Failure> {
    engine::solve(p).map_err(bad)
}

/// What `run` and `simulate` print: with `--csv -` the CSV alone on
/// stdout; else the CSV into its file (if any), then the `summary` (text or
/// JSON). A closed pipe (`| head`) is not an error; any other failed write
/// to stdout is ([`write_with`]).
fn print_results(
    csv: Option<&str>,
    csv_path: Option<&std::path::Path>,
    write_csv: impl Fn(&mut dyn Write) -> std::io::Result<()>,
    summary: impl FnOnce() -> String,
) -> Result<(), Failure> {
    if csv == Some("-") {
        write_with(|w| write_csv(w))
    } else {
        if let Some(path) = csv_path {
            write_file("--csv", path, |w| write_csv(w))?;
        }
        write_with(|w| w.write_all(summary().as_bytes()))
    }
}

/// The allowed natural frequencies of `--pd`, rad/s.
const PD_OMEGA_RANGE: std::ops::RangeInclusive<f64> = 0.1..=1000.0;

/// `flexarm simulate`: see [`super::Command::Simulate`].
pub(super) fn simulate(
    spec: &str,
    set: &[String],
    torques: &str,
    pd: Option<&str>,
    csv: Option<&str>,
    json: bool,
) -> Result<(), Failure> {
    use crate::simulate::{self as sim, TorqueSet};
    let sets = match torques {
        "rigid" => vec![TorqueSet::Rigid],
        "flex" => vec![TorqueSet::Flexible],
        "exact" => vec![TorqueSet::Exact],
        "both" => vec![TorqueSet::Rigid, TorqueSet::Flexible, TorqueSet::Exact],
        other => {
            return Err(bad(format!(
                "--torques {}: allowed rigid, flex, exact or both",
                params::shown(other)
            )))
        }
    };
    let pd_omega = match pd {
        None => None,
        Some(text) => {
            let range = format!(
                "allowed a number from {} to {} rad/s",
                PD_OMEGA_RANGE.start(),
                PD_OMEGA_RANGE.end()
            );
            match text.trim().parse::<f64>() {
                Ok(w) if PD_OMEGA_RANGE.contains(&w) => Some(w),
                _ => return Err(bad(format!("--pd {}: {range}", params::shown(text)))),
            }
        }
    };
    one_stdout(json, csv)?;
    let case = load_case(spec, set)?;
    let edits = case.differences();
    let (p, origin) = (case.checked, case.origin);
    let csv_path = csv_file(csv, &origin)?;
    // `both`: the exact torques too wherever they apply
    let sets: Vec<TorqueSet> = if torques == "both" && !sim::exact_applies(&p) {
        sets.into_iter()
            .filter(|s| *s != TorqueSet::Exact)
            .collect()
    } else {
        sets
    };
    let sol = solved(&p)?;
    let done = sim::simulate(&p, &sol, &sets, pd_omega).map_err(bad)?;
    let origin = origin.to_string();
    let summary = || {
        if json {
            format!("{}\n", sim::output::json(&origin, &edits, &done))
        } else {
            let note = csv_path
                .as_ref()
                .map(|path| format!("CSV written to {}\n", path.display()))
                .unwrap_or_default();
            format!(
                "{}{note}",
                sim::output::text(&sim::output::case_text(&origin, &edits), &done)
            )
        }
    };
    print_results(
        csv,
        csv_path.as_deref(),
        |w| sim::output::write_csv(w, &done),
        summary,
    )
}
