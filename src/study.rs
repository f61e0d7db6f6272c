//! The paper's study in one step (docs/model.md §11): its twelve cases, its
//! four conclusions checked against the computed numbers, and its question
//! (which surface position and inclination perform best) answered by a
//! sweep over rx × alpha: the analysis only. Its Markdown, figures and answer
//! in words are on the output floor ([`crate::report::study`]); `flexarm
//! report` writes them out.

use crate::engine::summary::separations;
use crate::engine::{self, Solution, SolveError};
use crate::format::sig3;
use crate::params::{ParamError, Params};
use crate::presets::{self, paper_case_id, PAPER_ALPHAS, PAPER_RX};
use crate::sweep::{self, Axis, Best, Case, Objective, Region, Sweep, SweepError};

/// The sweep that answers the paper's question: rx 1.2–1.6 m in 0.01 m
/// steps, alpha 90–120° in 1° steps.
pub const SWEEP_AXES: [&str; 2] = ["surface.rx=1.2:1.6:41", "surface.alpha_deg=90:120:31"];

/// One of the twelve cases, solved.
#[derive(Debug, Clone)]
pub struct PaperCase {
    /// Preset name, e.g. `fig4d`.
    pub id: String,
    /// Surface position, m.
    pub rx: f64,
    /// Surface inclination, deg.
    pub alpha_deg: f64,
    /// Its parameters (the preset with the user's overrides).
    pub params: Params,
    /// Where the overrides make it differ from its preset (empty for the
    /// paper's case as it is).
    pub edits: Vec<crate::params::Difference>,
    /// Its solution.
    pub solution: Solution,
}

impl PaperCase {
    /// Contact force at t = 0, N.
    pub fn initial_force_n(&self) -> f64 {
        self.solution.series.force_n.first().copied().unwrap_or(0.0)
    }

    /// The stretches off the surface, s.
    pub fn separations(&self) -> Vec<(f64, f64)> {
        separations(
            &self.solution.summary.contact_intervals,
            self.params.trajectory.duration,
        )
    }

    /// True when the tip is on the surface at the end of the motion.
    pub fn in_contact_at_end(&self) -> bool {
        let end = self.params.trajectory.duration;
        self.solution
            .summary
            .contact_intervals
            .last()
            .is_some_and(|&(_, b)| b >= end)
    }
}

/// One of the paper's conclusions, checked.
#[derive(Debug, Clone, PartialEq)]
pub struct Conclusion {
    /// The paper's claim, in words.
    pub claim: &'static str,
    /// Whether the computed numbers bear it out.
    pub holds: bool,
    /// The numbers that decide it.
    pub evidence: String,
}

/// The whole study.
#[derive(Debug, Clone)]
pub struct Study {
    /// The twelve cases, rx-major (fig3a … fig5d).
    pub cases: Vec<PaperCase>,
    /// The four conclusions.
    pub conclusions: Vec<Conclusion>,
    /// The sweep over rx × alpha and its cases.
    pub sweep: Sweep,
    /// Its solved cases, in grid order.
    pub swept: Vec<Case>,
    /// The best case for each objective: τ1, τ2 and the contact force.
    pub best: Vec<(Objective, Option<Best>)>,
    /// The feasible region of the sweep.
    pub region: Region,
}

/// Why the study could not be run, in one line.
#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    /// An embedded preset of the grid could not be read.
    #[error(transparent)]
    Preset(#[from] crate::presets::PresetError),
    /// A `--set` argument was refused.
    #[error("--set {arg}: {error}")]
    Set {
        /// The argument as given (escaped).
        arg: String,
        /// The parameter's own message.
        error: ParamError,
    },
    /// A case of the grid did not pass the check: the same line as `run`'s.
    #[error(transparent)]
    Refused(ParamError),
    /// The engine could not compute a case.
    #[error(transparent)]
    Solve(#[from] SolveError),
    /// The sweep of the study could not be set up.
    #[error(transparent)]
    Sweep(#[from] SweepError),
}

/// Run the study with `set` applied to every case (`key=value`, as `--set`).
/// Every case passes the one check before any is solved.
pub fn run(set: &[String]) -> Result<Study, StudyError> {
    let mut grid = Vec::new();
    for (i, &rx) in PAPER_RX.iter().enumerate() {
        for (j, &alpha_deg) in PAPER_ALPHAS.iter().enumerate() {
            let id = paper_case_id(i, j);
            let base = presets::load_embedded(&id)?;
            let mut params = base.clone();
            for a in set {
                params
                    .apply_assignment(a)
                    .map_err(|error| StudyError::Set {
                        arg: crate::params::shown(a),
                        error,
                    })?;
            }
            let checked = params.check().map_err(StudyError::Refused)?;
            let edits = checked.differences(&base);
            grid.push((id, rx, alpha_deg, checked, edits));
        }
    }
    let mut cases = Vec::new();
    for (id, rx, alpha_deg, checked, edits) in grid {
        let solution = engine::solve(&checked)?;
        cases.push(PaperCase {
            id,
            rx,
            alpha_deg,
            params: checked.into_params(),
            edits,
            solution,
        });
    }
    let conclusions = conclusions(&cases);
    let base = cases.first().map(|c| c.params.clone()).unwrap_or_default();
    let axes = SWEEP_AXES
        .iter()
        .map(|a| Axis::parse(a))
        .collect::<Result<Vec<_>, SweepError>>()?;
    let sweep = Sweep::new(base, axes)?;
    let swept = sweep.run(&|| ());
    let best = ["tau1", "tau2", "force"]
        .iter()
        .filter_map(|o| Objective::parse(o).ok())
        .map(|o| {
            let b = sweep::best_case(&swept, &o);
            (o, b)
        })
        .collect();
    let region = sweep::feasible_region(&sweep, &swept);
    Ok(Study {
        cases,
        conclusions,
        sweep,
        swept,
        best,
        region,
    })
}

/// The cases of one rx, in alpha order.
pub(crate) fn row(cases: &[PaperCase], rx: f64) -> Vec<&PaperCase> {
    cases.iter().filter(|c| c.rx == rx).collect()
}

/// Strictly falling.
fn falls(values: &[f64]) -> bool {
    values.windows(2).all(|w| w[1] < w[0])
}

/// `a, b, c, d` of numbers to three significant digits.
fn list(values: &[f64]) -> String {
    values
        .iter()
        .map(|&v| sig3(v))
        .collect::<Vec<_>>()
        .join(", ")
}

/// What happens to contact in a case, in words.
fn contact_story(c: &PaperCase) -> String {
    let off = c.separations();
    match (off.first(), c.in_contact_at_end()) {
        (None, _) => format!("{}: contact throughout", c.id),
        (Some(_), _) if c.solution.summary.contact_intervals.is_empty() => {
            format!("{}: never in contact", c.id)
        }
        (Some(&(a, b)), true) => format!("{}: off {:.4}–{:.4} s, back by the end", c.id, a, b),
        (Some(&(a, _)), false) => format!("{}: off from {a:.4} s to the end", c.id),
    }
}

/// Peak |value| of an output series of a case.
pub(crate) fn peak(c: &PaperCase, key: &str) -> f64 {
    engine::OUTPUTS
        .iter()
        .find(|o| o.key == key)
        .and_then(|o| o.peak)
        .map_or(f64::NAN, |p| p(&c.solution.summary).value)
}

/// The paper's four conclusions (docs/model.md §11) against the cases.
fn conclusions(cases: &[PaperCase]) -> Vec<Conclusion> {
    let (r13, r14, r15) = (row(cases, 1.3), row(cases, 1.4), row(cases, 1.5));
    let f0 = |r: &[&PaperCase]| r.iter().map(|c| c.initial_force_n()).collect::<Vec<_>>();
    let stories = |r: &[&PaperCase]| {
        r.iter()
            .map(|c| contact_story(c))
            .collect::<Vec<_>>()
            .join("; ")
    };
    let separates = |c: &&PaperCase| !c.separations().is_empty();
    // 1. rx = 1.3: zero initial force; off for alpha > 90, back except at 120
    let one = {
        let zero = f0(&r13).iter().all(|f| f.abs() < 1e-6);
        let pattern = r13.iter().all(|c| {
            let above = c.alpha_deg > 90.0;
            separates(c) == above && (!above || c.in_contact_at_end() == (c.alpha_deg < 120.0))
        });
        Conclusion {
            claim: "rx = 1.3 m: the tip starts on the surface with zero force; for alpha > 90° it \
                    loses contact and, except at 120°, regains it before the end",
            holds: zero && pattern,
            evidence: format!("initial force {} N; {}", list(&f0(&r13)), stories(&r13)),
        }
    };
    // 2. rx = 1.4: 100 N at the start; force and torques fall with alpha;
    // separation only at 120, back by the end
    let two = {
        let start = f0(&r14).iter().all(|f| (f - 100.0).abs() < 0.5);
        let pattern = r14.iter().all(|c| {
            let at120 = c.alpha_deg == 120.0;
            separates(c) == at120 && (!at120 || c.in_contact_at_end())
        });
        let series = ["force_n", "tau1_flex", "tau2_flex"]
            .map(|k| r14.iter().map(|c| peak(c, k)).collect::<Vec<_>>());
        let fall = series.iter().all(|s| falls(s));
        Conclusion {
            claim: "rx = 1.4 m: an initial force of 100 N; force and both torques fall as alpha \
                    grows; separation only at 120°, for a while, with contact back by the end",
            holds: start && pattern && fall,
            evidence: format!(
                "initial force {} N; peak F_n {} N, peak |τ1_flex| {} N·m, peak |τ2_flex| {} N·m \
                 for alpha 90–120°; {}",
                list(&f0(&r14)),
                list(&series[0]),
                list(&series[1]),
                list(&series[2]),
                stories(&r14)
            ),
        }
    };
    // 3. rx = 1.5: 200 N at the start, no separation at any alpha
    let three = {
        let start = f0(&r15).iter().all(|f| (f - 200.0).abs() < 0.5);
        let none = r15.iter().all(|c| !separates(c));
        let gaps: Vec<f64> = r15.iter().map(|c| c.solution.summary.min_gap).collect();
        Conclusion {
            claim: "rx = 1.5 m: an initial force of 200 N and no separation at any alpha",
            holds: start && none,
            evidence: format!(
                "initial force {} N; {}; smallest d (the surface's compression; negative: \
                 off the surface) {} mm",
                list(&f0(&r15)),
                stories(&r15),
                list(&gaps.iter().map(|g| g * 1e3).collect::<Vec<_>>())
            ),
        }
    };
    // 4. every rx: peak force and both peak torques fall as alpha grows
    let four = {
        let mut lines = Vec::new();
        let mut all = true;
        for rx in PAPER_RX {
            let r = row(cases, rx);
            for (key, label, unit) in [
                ("force_n", "F_n", "N"),
                ("tau1_rigid", "|τ1_rigid|", "N·m"),
                ("tau2_rigid", "|τ2_rigid|", "N·m"),
                ("tau1_flex", "|τ1_flex|", "N·m"),
                ("tau2_flex", "|τ2_flex|", "N·m"),
            ] {
                let s: Vec<f64> = r.iter().map(|c| peak(c, key)).collect();
                // a case that never touches has zero force at every alpha past it
                let ok = if key == "force_n" {
                    s.windows(2)
                        .all(|w| w[1] < w[0] || (w[0] == 0.0 && w[1] == 0.0))
                } else {
                    falls(&s)
                };
                all &= ok;
                if key == "force_n" || key == "tau1_flex" || !ok {
                    lines.push(format!("rx {rx} m peak {label} {} {unit}", list(&s)));
                }
            }
        }
        Conclusion {
            claim: "in every case the contact force and both hub torques fall as alpha grows \
                    (peak magnitudes)",
            holds: all,
            evidence: lines.join("; "),
        }
    };
    vec![one, two, three, four]
}
