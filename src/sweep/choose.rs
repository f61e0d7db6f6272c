//! What a sweep answers: the best case that keeps contact (lowest
//! objective), and the region of the grid that keeps contact throughout.

use super::columns::column_names;
use super::{Case, Sweep};

/// The summary column a sweep minimises.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Objective {
    /// A summary column's name, e.g. `peak_tau1_flex`.
    pub column: String,
    /// Its unit.
    pub unit: &'static str,
}

/// An `--objective` that names no summary figure (the text as given,
/// escaped).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("--objective {0}: not a summary figure; allowed: {choices}", choices = Objective::choices())]
pub struct UnknownObjective(pub String);

impl Objective {
    /// The short names (`force`, `tau1`, `tau2`) and every numeric summary
    /// column, in words, for help and errors.
    pub fn choices() -> String {
        let columns: Vec<String> = column_names()
            .into_iter()
            .map(|(n, _)| n)
            .filter(|n| n != "flex_valid")
            .collect();
        format!(
            "force (peak_force_n), tau1 (peak_tau1_flex), tau2 (peak_tau2_flex) or one of {}",
            columns.join(", ")
        )
    }

    /// Parse `force`, `tau1`, `tau2` or a summary column's name.
    pub fn parse(text: &str) -> Result<Objective, UnknownObjective> {
        let name = match text.trim() {
            "force" => "peak_force_n",
            "tau1" => "peak_tau1_flex",
            "tau2" => "peak_tau2_flex",
            other => other,
        };
        column_names()
            .into_iter()
            .find(|(n, _)| n == name && n != "flex_valid")
            .map(|(column, unit)| Objective { column, unit })
            .ok_or_else(|| UnknownObjective(crate::params::shown(text)))
    }
}

/// The best case of a sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct Best {
    /// Its index in the grid.
    pub index: usize,
    /// Its objective value.
    pub value: f64,
    /// How many cases keep contact (and were computed).
    pub qualifying: usize,
}

/// The case with the lowest objective among those that keep contact
/// throughout (the first such in grid order on a tie; cases that could not
/// be computed, or whose objective is missing, are left out). None when no
/// case qualifies.
pub fn best_case(cases: &[Case], objective: &Objective) -> Option<Best> {
    let qualifying: Vec<(usize, f64)> = cases
        .iter()
        .enumerate()
        .filter_map(|(i, c)| {
            let s = c.result.as_ref().ok().filter(|s| s.keeps_contact())?;
            Some((i, s.value(&objective.column).filter(|v| v.is_finite())?))
        })
        .collect();
    let &(index, value) = qualifying
        .iter()
        .min_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)))?;
    Some(Best {
        index,
        value,
        qualifying: qualifying.len(),
    })
}

/// A run of neighbouring grid values, from `lo` to `hi` (in grid order).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stretch {
    /// First value of the run.
    pub lo: f64,
    /// Last value of the run.
    pub hi: f64,
}

/// The feasible region: for each value of the first axis, the stretches of
/// the second that keep contact throughout. With one axis, a single row
/// (`at` None) of stretches of the first.
#[derive(Debug, Clone, PartialEq)]
pub struct Region {
    /// One row per value of the first axis (one row in all for one axis).
    pub rows: Vec<(Option<f64>, Vec<Stretch>)>,
}

/// The grid values along one line of the grid that keep contact, as runs of
/// neighbours.
fn stretches(line: &[(f64, bool)]) -> Vec<Stretch> {
    let mut out: Vec<Stretch> = Vec::new();
    let mut open = false;
    for &(v, keeps) in line {
        match (keeps, open, out.last_mut()) {
            (true, true, Some(last)) => last.hi = v,
            (true, _, _) => out.push(Stretch { lo: v, hi: v }),
            _ => {}
        }
        open = keeps;
    }
    out
}

/// The region of `sweep`'s grid where `cases` keep contact throughout.
pub fn feasible_region(sweep: &Sweep, cases: &[Case]) -> Region {
    let keeps = |c: &Case| c.result.as_ref().is_ok_and(|s| s.keeps_contact());
    // every case has a value per axis (one or two), so a last one
    let last = |c: &Case| c.values.last().copied().unwrap_or_default();
    match sweep.axes.len() {
        1 => Region {
            rows: vec![(
                None,
                stretches(
                    &cases
                        .iter()
                        .map(|c| (last(c), keeps(c)))
                        .collect::<Vec<_>>(),
                ),
            )],
        },
        _ => {
            let inner = sweep.axes.get(1).map_or(1, |a| a.values.len()).max(1);
            Region {
                rows: cases
                    .chunks(inner)
                    .map(|row| {
                        let line: Vec<(f64, bool)> =
                            row.iter().map(|c| (last(c), keeps(c))).collect();
                        (row.first().map(|c| c.values[0]), stretches(&line))
                    })
                    .collect(),
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn runs_of_neighbours_are_joined() {
        let line = [
            (1.0, false),
            (2.0, true),
            (3.0, true),
            (4.0, false),
            (5.0, true),
        ];
        assert_eq!(
            stretches(&line),
            [Stretch { lo: 2.0, hi: 3.0 }, Stretch { lo: 5.0, hi: 5.0 }]
        );
        assert!(stretches(&[(1.0, false)]).is_empty());
    }

    #[test]
    fn objectives_have_short_names_and_refuse_others_in_one_line() {
        assert_eq!(Objective::parse("tau2").unwrap().column, "peak_tau2_flex");
        assert_eq!(Objective::parse("min_gap").unwrap().unit, "m");
        let e = Objective::parse("speed").unwrap_err().to_string();
        assert!(e.starts_with("--objective speed: not a summary figure; allowed: force"));
        assert!(!e.contains('\n'));
        assert!(Objective::parse("flex_valid").is_err());
    }
}
