//! Sweeps: the grid of cases one or two varied parameters span, solved on
//! every core, and what they answer (the paper's question, §11): the best
//! case that keeps contact, and the region of the grid that keeps it.

mod choose;
mod columns;
pub mod output;

pub use choose::{
    best_case, feasible_region, Best, Objective, Region, Sense, Stretch, UnknownObjective,
};
pub use columns::{column_names, CaseSummary};

use crate::engine::{self, SolveError, Workspace};
use crate::format::short;
use crate::params::{self, Checked, Kind, ParamError, Params, Value};
use rayon::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};

/// Most values one `--vary` may take.
pub const MAX_COUNT: usize = 10_000;

/// Most cases one sweep may hold.
pub const MAX_CASES: usize = 1_000_000;

/// A sweep that cannot be set up, in one line.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum SweepError {
    /// Not of the form KEY=START:STOP:COUNT.
    #[error("--vary {0}: expected KEY=START:STOP:COUNT, e.g. surface.rx=1.2:1.6:41")]
    Form(String),
    /// The key names no parameter, or one that is not a number.
    #[error("--vary {key}: {reason}")]
    Key {
        /// The key as given (escaped).
        key: String,
        /// Why it cannot vary.
        reason: String,
    },
    /// START or STOP is not a number, or COUNT not a whole number in range.
    #[error("--vary {spec}: {what} = {value} is not {expected}")]
    Number {
        /// The whole `--vary` argument (escaped).
        spec: String,
        /// START, STOP or COUNT.
        what: &'static str,
        /// What was given (escaped).
        value: String,
        /// What is allowed.
        expected: String,
    },
    /// A value of the grid is outside the parameter's range (or not an
    /// integer for an integer parameter).
    #[error("--vary {spec}: {error}")]
    Value {
        /// The whole `--vary` argument (escaped).
        spec: String,
        /// The parameter's own message (key, value, allowed range).
        error: ParamError,
    },
    /// A case of the grid that the check refuses (combination or cost):
    /// the first one in grid order, named by its axis values.
    #[error("--vary {case}: {error}")]
    Refused {
        /// The case's axis values, e.g. `trajectory.joint2.travel = 1 rad`.
        case: String,
        /// The check's own line.
        error: ParamError,
    },
    /// More than two axes, one key twice, or too many cases.
    #[error("{0}")]
    Shape(String),
}

/// One varied parameter: a numeric key of the field table and its values.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// The field's key, e.g. `surface.rx`.
    pub key: &'static str,
    /// The field's unit ("" for none).
    pub unit: &'static str,
    /// The values, from START to STOP in COUNT equal steps.
    pub values: Vec<f64>,
    /// True for an integer parameter (values are whole numbers).
    pub integer: bool,
}

impl Axis {
    /// Parse `KEY=START:STOP:COUNT`; each value is checked against the
    /// field's range.
    pub fn parse(spec: &str) -> Result<Axis, SweepError> {
        let shown = params::shown(spec);
        let (key, range) = spec
            .split_once('=')
            .ok_or_else(|| SweepError::Form(shown.clone()))?;
        let parts: Vec<&str> = range.split(':').collect();
        let [start, stop, count] = parts[..] else {
            return Err(SweepError::Form(shown));
        };
        let key = key.trim();
        let field = params::field(key).ok_or_else(|| SweepError::Key {
            key: params::shown(key),
            reason: "no such parameter (see `flexarm keys`)".to_string(),
        })?;
        let integer = match field.kind {
            Kind::Real { .. } | Kind::OptionalReal { .. } => false,
            Kind::Int { .. } => true,
            _ => {
                return Err(SweepError::Key {
                    key: field.key.to_string(),
                    reason: format!(
                        "only numeric parameters can vary; this one is {}",
                        field.allowed()
                    ),
                })
            }
        };
        let number = |what: &'static str, text: &str| {
            let t = text.trim();
            t.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| SweepError::Number {
                    spec: shown.clone(),
                    what,
                    value: params::shown(t),
                    expected: "a finite number".to_string(),
                })
        };
        let (start, stop) = (number("START", start)?, number("STOP", stop)?);
        let count = count
            .trim()
            .parse::<usize>()
            .ok()
            .filter(|n| (1..=MAX_COUNT).contains(n))
            .ok_or_else(|| SweepError::Number {
                spec: shown.clone(),
                what: "COUNT",
                value: params::shown(count.trim()),
                expected: format!("a whole number from 1 to {MAX_COUNT}"),
            })?;
        let values: Vec<f64> = (0..count)
            .map(|i| match i {
                0 => start,
                i if i + 1 == count => stop,
                i => round12(start + (stop - start) * i as f64 / (count - 1) as f64),
            })
            .collect();
        let axis = Axis {
            key: field.key,
            unit: field.unit,
            values,
            integer,
        };
        // every value in range, and whole for an integer parameter
        let mut p = Params::default();
        for &v in &axis.values {
            p.set(axis.key, axis.value(v))
                .map_err(|error| SweepError::Value {
                    spec: shown.clone(),
                    error,
                })?;
            if integer && v.fract() != 0.0 {
                return Err(SweepError::Value {
                    spec: shown.clone(),
                    error: ParamError::WrongType {
                        key: axis.key.to_string(),
                        value: v.to_string(),
                        expected: field.allowed(),
                    },
                });
            }
        }
        Ok(axis)
    }

    /// `v` as a value of this axis' field.
    fn value(&self, v: f64) -> Value {
        if self.integer {
            Value::Int(v as i64)
        } else {
            Value::Real(v)
        }
    }

    /// `key = value unit`, e.g. `surface.rx = 1.3 m`.
    pub fn describe(&self, v: f64) -> String {
        let unit = if self.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", self.unit)
        };
        format!("{} = {}{unit}", self.key, short(v))
    }
}

/// `x` to 12 significant digits: grid values such as 1.2 + 0.01·i print as
/// the decimals a user typed, not as 1.2100000000000002.
pub(crate) fn round12(x: f64) -> f64 {
    format!("{x:.11e}").parse().unwrap_or(x)
}

/// A grid of cases: a base case and one or two axes (the first varies
/// slowest).
#[derive(Debug, Clone, PartialEq)]
pub struct Sweep {
    /// The case every grid point starts from.
    pub base: Params,
    /// The varied parameters.
    pub axes: Vec<Axis>,
}

/// One solved case of a sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    /// The value of each axis, in axis order.
    pub values: Vec<f64>,
    /// Its summary, or why it could not be computed.
    pub result: Result<CaseSummary, CaseError>,
}

/// Why a case of a sweep has no summary.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CaseError {
    /// The sweep was stopped before this case was solved.
    #[error("not solved: the sweep was stopped")]
    Stopped,
    /// The check refused it (the parameters changed since the sweep was
    /// made: never for a sweep made by [`Sweep::new`]).
    #[error(transparent)]
    Refused(#[from] ParamError),
    /// The engine could not compute it.
    #[error(transparent)]
    Solve(#[from] SolveError),
}

impl Sweep {
    /// A sweep of `base` over `axes` (one or two, different keys), every
    /// case of which passes the check ([`Params::check`]): a grid holding a
    /// refused case is refused before anything is solved, naming the first
    /// such case.
    pub fn new(base: Params, axes: Vec<Axis>) -> Result<Sweep, SweepError> {
        if axes.is_empty() || axes.len() > 2 {
            return Err(SweepError::Shape(format!(
                "a sweep varies one or two parameters (--vary given {} times)",
                axes.len()
            )));
        }
        if axes.len() == 2 && axes[0].key == axes[1].key {
            return Err(SweepError::Shape(format!(
                "--vary {} is given twice",
                axes[0].key
            )));
        }
        let sweep = Sweep { base, axes };
        if sweep.len() > MAX_CASES {
            return Err(SweepError::Shape(format!(
                "{} cases is more than a sweep may hold ({MAX_CASES})",
                sweep.len()
            )));
        }
        for i in 0..sweep.len() {
            sweep.params_of(i).map_err(|error| SweepError::Refused {
                case: sweep.describe(i),
                error,
            })?;
        }
        Ok(sweep)
    }

    /// Case `i` in words: each axis' key and value, e.g.
    /// `surface.rx = 1.3 m, surface.alpha_deg = 90 deg`.
    pub fn describe(&self, i: usize) -> String {
        self.axes
            .iter()
            .zip(self.values_of(i))
            .map(|(axis, v)| axis.describe(v))
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// The number of cases.
    pub fn len(&self) -> usize {
        self.axes.iter().map(|a| a.values.len()).product()
    }

    /// True when there is no case (never, for a sweep made by [`Sweep::new`]).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The axis values of case `i` (the last axis varies fastest).
    pub fn values_of(&self, i: usize) -> Vec<f64> {
        let mut rest = i;
        let mut values = vec![0.0; self.axes.len()];
        for (slot, axis) in values.iter_mut().zip(&self.axes).rev() {
            let n = axis.values.len();
            *slot = axis.values[rest % n];
            rest /= n;
        }
        values
    }

    /// The parameters of case `i`, checked.
    pub fn params_of(&self, i: usize) -> Result<Checked, ParamError> {
        let mut p = self.base.clone();
        for (axis, v) in self.axes.iter().zip(self.values_of(i)) {
            p.set(axis.key, axis.value(v))?;
        }
        p.check()
    }

    /// Solve every case on every core, calling `done` after each one, and
    /// return them in grid order.
    pub fn run(&self, done: &(dyn Fn() + Sync)) -> Vec<Case> {
        // never told to stop, so every case is there
        self.run_while(&|| {
            done();
            true
        })
        .unwrap_or_default()
    }

    /// Solve the cases as [`Sweep::run`] does while `go_on` (called after
    /// each case, from any thread) returns true: the cases in grid order, or
    /// None once it has returned false (the cases not started by then are
    /// not solved). The workbench stops a sweep whose parameters are no
    /// longer current this way.
    pub fn run_while(&self, go_on: &(dyn Fn() -> bool + Sync)) -> Option<Vec<Case>> {
        let stop = AtomicBool::new(false);
        let cases: Vec<Case> = (0..self.len())
            .into_par_iter()
            .map_init(Workspace::default, |ws, i| {
                if stop.load(Ordering::Relaxed) {
                    return Case {
                        values: self.values_of(i),
                        result: Err(CaseError::Stopped),
                    };
                }
                let case = self.solve_case(i, ws);
                if !go_on() {
                    stop.store(true, Ordering::Relaxed);
                }
                case
            })
            .collect();
        (!stop.load(Ordering::Relaxed)).then_some(cases)
    }

    fn solve_case(&self, i: usize, ws: &mut Workspace) -> Case {
        let values = self.values_of(i);
        let result = self.params_of(i).map_err(CaseError::from).and_then(|p| {
            let summary = engine::summarise_only(&p, ws)?;
            Ok(CaseSummary::of_summary(&summary, p.trajectory.duration))
        });
        Case { values, result }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_axis_spans_start_to_stop_in_equal_steps() {
        let a = Axis::parse("surface.rx=1.2:1.6:41").unwrap();
        assert_eq!(a.values.len(), 41);
        assert_eq!((a.values[0], a.values[40]), (1.2, 1.6));
        assert_eq!(a.values[1], 1.21);
        assert!(a.values.windows(2).all(|w| w[1] > w[0]));
        assert_eq!(Axis::parse("surface.rx=1.3:1.3:1").unwrap().values, [1.3]);
        let down = Axis::parse("surface.alpha_deg=120:90:4").unwrap();
        assert_eq!(down.values, [120.0, 110.0, 100.0, 90.0]);
        assert_eq!(
            Axis::parse("flex.modes=1:7:4").unwrap().values,
            [1.0, 3.0, 5.0, 7.0]
        );
    }

    #[test]
    fn bad_axes_are_one_line_naming_what_is_wrong() {
        let e = |s: &str| Axis::parse(s).unwrap_err().to_string();
        assert_eq!(
            e("surface.rx"),
            "--vary surface.rx: expected KEY=START:STOP:COUNT, e.g. surface.rx=1.2:1.6:41"
        );
        assert!(e("nope=1:2:3").starts_with("--vary nope: no such parameter"));
        assert!(e("flex.method=1:2:3").contains("only numeric parameters can vary"));
        assert!(e("surface.rx=a:2:3").contains("START = a is not a finite number"));
        assert!(e("surface.rx=1:2:0").contains("COUNT = 0 is not a whole number from 1 to"));
        assert!(e("surface.alpha_deg=90:200:2").contains(
            "surface.alpha_deg = 200.0 is out of range: allowed 0 < alpha_deg < 180 deg"
        ));
        assert!(e("flex.modes=1:8:3").contains("4.5"));
        assert!(e("surface.rx=1:2:\u{1b}[2J").contains("\\u{1b}"));
    }

    #[test]
    fn cases_run_in_grid_order_with_the_last_axis_fastest() {
        let base = Params::default();
        let axes = vec![
            Axis::parse("surface.rx=1.3:1.5:3").unwrap(),
            Axis::parse("surface.alpha_deg=90:120:2").unwrap(),
        ];
        let sweep = Sweep::new(base, axes).unwrap();
        assert_eq!(sweep.len(), 6);
        assert_eq!(sweep.values_of(0), [1.3, 90.0]);
        assert_eq!(sweep.values_of(1), [1.3, 120.0]);
        assert_eq!(sweep.values_of(5), [1.5, 120.0]);
        let p = sweep.params_of(3).unwrap();
        assert_eq!((p.surface.rx, p.surface.alpha_deg), (1.4, 120.0));
    }

    #[test]
    fn a_sweep_told_to_stop_returns_nothing_and_solves_few_cases() {
        use std::sync::atomic::AtomicUsize;
        let axes = vec![
            Axis::parse("surface.rx=1.3:1.5:5").unwrap(),
            Axis::parse("surface.alpha_deg=90:120:4").unwrap(),
        ];
        let sweep = Sweep::new(Params::default(), axes).unwrap();
        let solved = AtomicUsize::new(0);
        let out = sweep.run_while(&|| solved.fetch_add(1, Ordering::Relaxed) < 2);
        assert!(out.is_none());
        // each thread finishes the case it is on, no more
        let n = solved.load(Ordering::Relaxed);
        assert!(n < sweep.len(), "{n} of {}", sweep.len());
        // and one never told to stop is the same as run
        let all = sweep.run_while(&|| true).unwrap();
        assert_eq!(all, sweep.run(&|| {}));
    }

    #[test]
    fn a_sweep_holds_one_or_two_different_keys() {
        let a = || Axis::parse("surface.rx=1.3:1.5:3").unwrap();
        let p = Params::default;
        assert!(Sweep::new(p(), vec![]).is_err());
        assert!(Sweep::new(p(), vec![a(), a()])
            .unwrap_err()
            .to_string()
            .contains("given twice"));
        assert!(Sweep::new(p(), vec![a(), a(), a()]).is_err());
        let big = vec![
            Axis::parse("surface.rx=1.2:1.6:2000").unwrap(),
            Axis::parse("surface.alpha_deg=90:120:1000").unwrap(),
        ];
        assert!(Sweep::new(p(), big)
            .unwrap_err()
            .to_string()
            .contains("more than"));
    }
}
