//! `flexarm sweep`: a grid of cases on every core.

use super::files::{csv_file, one_stdout, write_file};
use super::stdout::{write_whole, write_with};
use super::{bad, load_case, Failure};
use std::io::Write;
use std::sync::atomic::Ordering;

/// `flexarm sweep`: see [`super::Command::Sweep`].
pub(super) fn sweep(
    spec: &str,
    vary: &[String],
    set: &[String],
    objective: &str,
    csv: Option<&str>,
    json: bool,
) -> Result<(), Failure> {
    use crate::sweep::{output, Axis, Objective, Sweep};
    one_stdout(json, csv)?;
    if vary.is_empty() {
        return Err(bad(
            "a sweep needs --vary KEY=START:STOP:COUNT (once or twice), e.g. --vary surface.rx=1.2:1.6:41",
        ));
    }
    let objective = Objective::parse(objective).map_err(bad)?;
    let case = load_case(spec, set)?;
    // the case swept: its origin, or `fig4d* (edited: …)`
    let edits = case.differences();
    let swept = crate::params::case_with_edits(&case.origin.to_string(), &edits);
    let (p, origin) = (case.checked, case.origin);
    let csv_path = csv_file(csv, &origin)?;
    let axes = vary
        .iter()
        .map(|v| Axis::parse(v))
        .collect::<Result<Vec<_>, _>>()
        .map_err(bad)?;
    let grid = Sweep::new(p.into_params(), axes).map_err(bad)?;
    let started = std::time::Instant::now();
    let cases = {
        let progress = Progress::new(grid.len());
        let cases = grid.run(&|| progress.step());
        progress.finish();
        cases
    };
    let elapsed = started.elapsed().as_secs_f64();
    let axes: Vec<String> = grid
        .axes
        .iter()
        .map(|a| {
            let (lo, hi) = (a.values[0], a.values[a.values.len() - 1]);
            format!(
                "{} {}…{}{} ({} values)",
                a.key,
                crate::format::short(lo),
                crate::format::short(hi),
                if a.unit.is_empty() {
                    String::new()
                } else {
                    format!(" {}", a.unit)
                },
                a.values.len()
            )
        })
        .collect();
    let title = format!(
        "sweep of {swept}: {}: {} cases in {elapsed:.2} s on {} threads\n",
        axes.join(" × "),
        cases.len(),
        rayon::current_num_threads()
    );
    let conclusion = output::conclusion(&grid, &cases, &objective);
    if csv == Some("-") {
        // the rows first: the title and conclusion only once they are all
        // out (not after a reader that has stopped reading, as `| head`)
        if write_whole(|w| output::write_csv(w, &grid, &cases))? {
            let _ = write!(std::io::stderr(), "{title}{conclusion}");
        }
        Ok(())
    } else {
        if let Some(path) = &csv_path {
            write_file("--csv", path, |w| output::write_csv(w, &grid, &cases))?;
        }
        write_with(|out| {
            if json {
                let mut v = output::json(&grid, &cases, &objective);
                // the differences from the preset that every case shares
                if let (false, Some(map)) = (edits.is_empty(), v.as_object_mut()) {
                    map.insert(
                        "edited".to_string(),
                        crate::params::differences_json(&edits),
                    );
                }
                writeln!(out, "{v}")
            } else {
                let rows = match &csv_path {
                    Some(path) => format!("CSV written to {}\n", path.display()),
                    None => output::table(&grid, &cases),
                };
                write!(out, "{title}{rows}{conclusion}")
            }
        })
    }
}

/// A progress bar on stderr for a long sweep: shown only when stderr is a
/// terminal, and only once the sweep has run for half a second.
struct Progress {
    bar: indicatif::ProgressBar,
    started: std::time::Instant,
    terminal: bool,
    shown: std::sync::atomic::AtomicBool,
}

impl Progress {
    fn new(cases: usize) -> Self {
        use std::io::IsTerminal;
        let bar = indicatif::ProgressBar::with_draw_target(
            Some(cases as u64),
            indicatif::ProgressDrawTarget::hidden(),
        );
        if let Ok(style) = indicatif::ProgressStyle::with_template(
            "{bar:40} {pos}/{len} cases, {elapsed} elapsed, about {eta} left",
        ) {
            bar.set_style(style);
        }
        Progress {
            bar,
            started: std::time::Instant::now(),
            terminal: std::io::stderr().is_terminal(),
            shown: std::sync::atomic::AtomicBool::new(false),
        }
    }

    /// One more case done.
    fn step(&self) {
        self.bar.inc(1);
        if self.terminal
            && self.started.elapsed().as_secs_f64() > 0.5
            && !self.shown.swap(true, Ordering::Relaxed)
        {
            self.bar
                .set_draw_target(indicatif::ProgressDrawTarget::stderr());
        }
    }

    fn finish(&self) {
        self.bar.finish_and_clear();
    }
}
