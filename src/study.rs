//! The paper's study in one step (docs/model.md §11): its twelve cases, its
//! four conclusions checked against the computed numbers, and its question
//! (which surface position and inclination perform best) answered by a
//! sweep over rx × alpha. `flexarm report` writes it out.

use crate::engine::summary::separations;
use crate::engine::{self, Solution, SolveError};
use crate::params::{ParamError, Params};
use crate::presets;
use crate::report::sig3;
use crate::sweep::{self, output, Axis, Best, Case, Objective, Region, Sweep, SweepError};
use std::fmt::Write as _;

/// The paper's surface positions, m, and inclinations, deg (§11).
pub const RXS: [f64; 3] = [1.3, 1.4, 1.5];
/// The paper's inclinations, deg.
pub const ALPHAS: [f64; 4] = [90.0, 100.0, 110.0, 120.0];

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

/// The preset name of the paper case at `rx` (index in [`RXS`]) and `alpha`
/// (index in [`ALPHAS`]).
pub fn case_id(rx: usize, alpha: usize) -> String {
    format!("fig{}{}", rx + 3, ['a', 'b', 'c', 'd'][alpha])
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
    for (i, &rx) in RXS.iter().enumerate() {
        for (j, &alpha_deg) in ALPHAS.iter().enumerate() {
            let id = case_id(i, j);
            let mut params = presets::load_embedded(&id)?;
            for a in set {
                params
                    .apply_assignment(a)
                    .map_err(|error| StudyError::Set {
                        arg: crate::params::shown(a),
                        error,
                    })?;
            }
            let checked = params.check().map_err(StudyError::Refused)?;
            grid.push((id, rx, alpha_deg, checked));
        }
    }
    let mut cases = Vec::new();
    for (id, rx, alpha_deg, checked) in grid {
        let solution = engine::solve(&checked)?;
        cases.push(PaperCase {
            id,
            rx,
            alpha_deg,
            params: checked.into_params(),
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
fn row(cases: &[PaperCase], rx: f64) -> Vec<&PaperCase> {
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
fn peak(c: &PaperCase, key: &str) -> f64 {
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
        for rx in RXS {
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

/// The study as Markdown: the cases, the conclusions, the sweep's answer.
/// `figures` names the figure files written beside it (per rx, per case,
/// the heat map) to link them; empty for none.
pub fn markdown(study: &Study, figures: &Figures) -> String {
    let mut md = String::new();
    let _ = writeln!(md, "# The paper's study, recomputed by flexarm\n");
    let _ = writeln!(
        md,
        "Twelve cases: the surface at rx = 1.3, 1.4, 1.5 m and inclined at alpha = 90, 100, \
         110, 120° (the paper's figures 3–5), every other parameter as in the presets \
         (docs/model.md §2, §11). Peaks are of the magnitude over the motion. The flexible \
         model is valid where max|W|/l2 is within {} (docs/model.md §9).\n",
        engine::VALIDITY_LIMIT
    );
    if let Some(params) = study.cases.first().map(|c| &c.params) {
        let _ = writeln!(
            md,
            "Flexible model: {} modes, {} method, EI = {} N·m², tip mass {} kg.\n",
            params.flex.modes,
            crate::params::Words::word(params.flex.method),
            params.arm.ei2,
            params.arm.tip_mass
        );
    }
    let _ = writeln!(md, "## The twelve cases\n");
    let _ = writeln!(
        md,
        "| case | rx (m) | alpha (°) | F_n(0) (N) | contact (s) | peak F_n (N) | peak τ1 rigid / flex (N·m) | peak τ2 rigid / flex (N·m) | max\\|W\\|/l2 | flexible model |"
    );
    let _ = writeln!(md, "|---|---|---|---|---|---|---|---|---|---|");
    for c in &study.cases {
        let s = &c.solution.summary;
        let contact = if s.contact_intervals.is_empty() {
            "never".to_string()
        } else {
            crate::report::intervals_text(s).replace(" s", "")
        };
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} | {} / {} | {} / {} | {} | {} |",
            c.id,
            c.rx,
            c.alpha_deg,
            sig3(c.initial_force_n()),
            contact,
            sig3(peak(c, "force_n")),
            sig3(peak(c, "tau1_rigid")),
            sig3(peak(c, "tau1_flex")),
            sig3(peak(c, "tau2_rigid")),
            sig3(peak(c, "tau2_flex")),
            sig3(s.max_w_over_l2),
            if s.flex_valid {
                "valid"
            } else {
                "outside validity"
            }
        );
    }
    if !figures.per_rx.is_empty() {
        let _ = writeln!(md);
        for (rx, file) in RXS.iter().zip(&figures.per_rx) {
            let _ = writeln!(md, "![rx = {rx} m: the four inclinations]({file})\n");
        }
    }
    let _ = writeln!(md, "\n## The paper's four conclusions\n");
    for (i, c) in study.conclusions.iter().enumerate() {
        let _ = writeln!(
            md,
            "{}. **{}** — {}.\n   Numbers: {}.\n",
            i + 1,
            if c.holds { "Holds" } else { "Does not hold" },
            c.claim,
            c.evidence
        );
    }
    let _ = writeln!(
        md,
        "## Which surface position and inclination perform best\n"
    );
    let n = study.swept.len();
    let (rx_axis, alpha_axis) = (&study.sweep.axes[0], &study.sweep.axes[1]);
    let _ = writeln!(
        md,
        "A sweep of {n} cases over rx {}–{} m × alpha {}–{}° (steps of 0.01 m and 1°), with \
         the parameters of the twelve cases. \"Keeps contact\" means the tip never leaves the \
         surface during the motion.\n",
        rx_axis.values[0],
        rx_axis.values[rx_axis.values.len() - 1],
        alpha_axis.values[0],
        alpha_axis.values[alpha_axis.values.len() - 1]
    );
    let _ = writeln!(md, "| objective (lowest peak) | best case | value |");
    let _ = writeln!(md, "|---|---|---|");
    for (o, b) in &study.best {
        match b {
            Some(b) => {
                let v = &study.swept[b.index].values;
                let _ = writeln!(
                    md,
                    "| {} | rx = {} m, alpha = {}° | {} {} |",
                    o.column,
                    sweep::short(v[0]),
                    sweep::short(v[1]),
                    sig3(b.value),
                    o.unit
                );
            }
            None => {
                let _ = writeln!(md, "| {} | none keeps contact | |", o.column);
            }
        }
    }
    let kept = study
        .swept
        .iter()
        .filter(|c| c.result.as_ref().is_ok_and(|s| s.keeps_contact()))
        .count();
    let _ = writeln!(
        md,
        "\n{kept} of the {n} cases keep contact throughout. The feasible region (the \
         inclinations that keep contact at each position):\n"
    );
    let _ = writeln!(md, "```");
    let region_text = output::conclusion(&study.sweep, &study.swept, &study.best[0].0);
    for line in region_text.lines().filter(|l| l.starts_with("  ")) {
        let _ = writeln!(md, "{}", line.trim_start());
    }
    let _ = writeln!(md, "```\n");
    let _ = writeln!(md, "{}\n", answer(study));
    if let Some(file) = &figures.heat_map {
        let _ = writeln!(md, "![peak τ1 over rx × alpha]({file})\n");
    }
    if !figures.per_case.is_empty() {
        let links: Vec<String> = study
            .cases
            .iter()
            .zip(&figures.per_case)
            .map(|(c, f)| format!("[{}]({f})", c.id))
            .collect();
        let _ = writeln!(md, "Figures of each case: {}.", links.join(", "));
    }
    md
}

/// The answer to the paper's question in two sentences.
pub fn answer(study: &Study) -> String {
    let tau1 = study.best.first().and_then(|(_, b)| b.as_ref());
    let edge = study
        .region
        .rows
        .iter()
        .find(|(_, s)| !s.is_empty())
        .and_then(|(at, _)| *at);
    match (tau1, edge) {
        (Some(b), Some(rx_min)) => {
            let v = &study.swept[b.index].values;
            format!(
                "Contact is kept throughout only from rx = {} m on, and at each rx only up to an \
                 inclination that grows with rx (the region above). The lowest peak τ1 that \
                 keeps contact is at rx = {} m, alpha = {}°: at the edge of the region, where the \
                 tip all but leaves the surface during the motion, so a design should keep a \
                 margin below that inclination.",
                sweep::short(rx_min),
                sweep::short(v[0]),
                sweep::short(v[1])
            )
        }
        _ => "No case of the sweep keeps contact throughout.".to_string(),
    }
}

/// The figure files written beside the report (relative names), to link.
#[derive(Debug, Clone, Default)]
pub struct Figures {
    /// One per rx: `fig3.svg`, `fig4.svg`, `fig5.svg`.
    pub per_rx: Vec<String>,
    /// One per case: `fig3a.svg` …
    pub per_case: Vec<String>,
    /// The heat map of peak τ1 over the sweep.
    pub heat_map: Option<String>,
}

/// The report's figures as (file name, SVG text): one per rx with its four
/// inclinations overlaid (`fig3.svg` …), one per case (`fig3a.svg` …), and
/// the heat map of peak τ1 over the sweep (`heatmap.svg`).
pub fn figures(
    study: &Study,
) -> Result<(Figures, Vec<(String, String)>), crate::figure::svg::DrawError> {
    use crate::engine::outputs::Plot;
    use crate::figure::{self, heatmap, svg};
    let width = svg::PLOT_WIDTH as usize;
    fn case(c: &PaperCase) -> figure::Case<'_> {
        figure::Case {
            origin: &c.id,
            params: &c.params,
            solution: &c.solution,
        }
    }
    let mut files = Vec::new();
    let mut names = Figures::default();
    let alpha = crate::params::field("surface.alpha_deg");
    for (i, &rx) in RXS.iter().enumerate() {
        let cases: Vec<figure::Case> = row(&study.cases, rx).into_iter().map(case).collect();
        let mut fig = figure::build(&cases, &Plot::ALL, alpha, width);
        fig.title = format!(
            "Fig. {}: the surface at rx = {rx} m, inclined at alpha = 90, 100, 110, 120°",
            i + 3
        );
        let name = format!("fig{}.svg", i + 3);
        files.push((name.clone(), svg::render(&fig)?));
        names.per_rx.push(name);
    }
    for c in &study.cases {
        let fig = figure::build(&[case(c)], &Plot::ALL, None, width);
        let name = format!("{}.svg", c.id);
        files.push((name.clone(), svg::render(&fig)?));
        names.per_case.push(name);
    }
    if let Some((objective, _)) = study.best.first() {
        let title = "Which surface performs best: peak τ1 over rx × alpha";
        if let Some(map) = heatmap::HeatMap::of(&study.sweep, &study.swept, objective, title) {
            let name = "heatmap.svg".to_string();
            files.push((name.clone(), heatmap::render(&map)?));
            names.heat_map = Some(name);
        }
    }
    Ok((names, files))
}
