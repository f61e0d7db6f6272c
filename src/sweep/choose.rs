//! What a sweep answers: the best case that keeps contact (the lowest
//! objective, or the highest where more is better: [`Sense`]), and the
//! region of the grid that keeps contact throughout.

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

/// Which way a summary figure is better, among the cases that keep contact.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sense {
    /// Lower is better: the peaks of the force and the torques (less load
    /// and effort), `max_w_over_l2` (less deflection, nearer the model's
    /// validity).
    Lower,
    /// Higher is better: `min_gap`, the smallest compression of the surface
    /// over the run (positive while in contact): the larger it is, the
    /// further the case is from the tip lifting off, the safer.
    Higher,
    /// No best: `first_separation_t` and `separated_time`, which are
    /// `never` and 0 s in every case that keeps contact (the cases that do
    /// not are out of the choice anyway).
    None,
}

impl Sense {
    /// The sense of summary column `column`.
    pub fn of(column: &str) -> Sense {
        match column {
            "min_gap" => Sense::Higher,
            "first_separation_t" | "separated_time" | "flex_valid" => Sense::None,
            _ => Sense::Lower,
        }
    }

    /// In words: `lower is better`, `higher is better`, `no best`.
    pub fn words(self) -> &'static str {
        match self {
            Sense::Lower => "lower is better",
            Sense::Higher => "higher is better",
            Sense::None => "no best",
        }
    }

    /// The best case's adjective: `lowest`, `highest` (None without a best).
    pub fn superlative(self) -> Option<&'static str> {
        match self {
            Sense::Lower => Some("lowest"),
            Sense::Higher => Some("highest"),
            Sense::None => None,
        }
    }
}

impl Objective {
    /// Which way the objective is better ([`Sense::of`] its column).
    pub fn sense(&self) -> Sense {
        Sense::of(&self.column)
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

/// The case with the best objective (the lowest, or the highest where
/// higher is better: [`Objective::sense`]) among those that keep contact
/// throughout (the first such in grid order on a tie; cases that could not
/// be computed, or whose objective is missing, are left out). None when no
/// case qualifies, or the objective has no best ([`Sense::None`]).
pub fn best_case(cases: &[Case], objective: &Objective) -> Option<Best> {
    let sense = objective.sense();
    if sense == Sense::None {
        return None;
    }
    let qualifying: Vec<(usize, f64)> = cases
        .iter()
        .enumerate()
        .filter_map(|(i, c)| {
            let s = c.result.as_ref().ok().filter(|s| s.keeps_contact())?;
            Some((i, s.value(&objective.column).filter(|v| v.is_finite())?))
        })
        .collect();
    let &(index, value) = qualifying.iter().min_by(|a, b| {
        let by_value = match sense {
            Sense::Higher => b.1.total_cmp(&a.1),
            _ => a.1.total_cmp(&b.1),
        };
        by_value.then(a.0.cmp(&b.0))
    })?;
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
    fn each_figure_has_a_sense_and_the_best_follows_it() {
        use crate::sweep::columns::CaseSummary;
        let case = |i: usize, gap: f64, peak: f64, keeps: bool| Case {
            values: vec![i as f64],
            result: Ok(CaseSummary {
                peaks: vec![peak; 5],
                first_separation_t: (!keeps).then_some(0.5),
                separated_time: if keeps { 0.0 } else { 0.1 },
                min_gap: gap,
                max_w_over_l2: peak / 100.0,
                flex_valid: true,
                verdict: crate::engine::Verdict::Valid,
            }),
        };
        let cases = [
            case(0, 0.002, 30.0, true),
            case(1, 0.009, 40.0, true),
            case(2, 0.020, 10.0, false),
            case(3, 0.001, 20.0, true),
        ];
        let best = |o: &str| best_case(&cases, &Objective::parse(o).unwrap()).map(|b| b.index);
        // the lowest peak, the largest gap, among the cases keeping contact
        assert_eq!(best("force"), Some(3));
        assert_eq!(best("max_w_over_l2"), Some(3));
        assert_eq!(best("min_gap"), Some(1));
        // no best where every case keeping contact has the same value
        assert_eq!(best("separated_time"), None);
        assert_eq!(best("first_separation_t"), None);
        assert_eq!(Sense::of("min_gap").words(), "higher is better");
        assert_eq!(Sense::of("peak_tau1_flex").words(), "lower is better");
        assert_eq!(Sense::of("separated_time").words(), "no best");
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
