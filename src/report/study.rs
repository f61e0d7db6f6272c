//! The paper's study ([`crate::study`]) written out: its Markdown report,
//! its figures (SVG, through [`crate::figure`]) and the answer to the
//! paper's question in words. `flexarm report` writes them.

use crate::engine;
use crate::format::{short, shortest, sig3};
use crate::presets::PAPER_RX;
use crate::study::{peak, row, PaperCase, Study};
use crate::sweep::output;
use std::fmt::Write as _;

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
    let edits = edits_of(&study.cases);
    if !edits.is_empty() {
        let _ = writeln!(
            md,
            "**Edited** (`--set`): these are not the paper's cases as they are. Every case has \
             {edits}; a case that differs from its preset by it is marked `*` (`fig4d*`), and \
             its figure lists how.\n"
        );
    }
    if let Some(params) = study.cases.first().map(|c| &c.params) {
        let _ = writeln!(
            md,
            "Flexible model: {} modes, {} method, EI = {} N·m², tip mass {} kg.\n",
            params.flex.modes,
            crate::params::Words::word(params.flex.method),
            shortest(params.arm.ei2),
            shortest(params.arm.tip_mass)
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
            super::intervals_text(s).replace(" s", "")
        };
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} | {} / {} | {} / {} | {} | {} |",
            crate::params::case_label(&c.id, !c.edits.is_empty()),
            // as solved: a `--set` may have moved the surface
            shortest(c.params.surface.rx),
            shortest(c.params.surface.alpha_deg),
            sig3(c.initial_force_n()),
            contact,
            sig3(peak(c, "force_n")),
            sig3(peak(c, "tau1_rigid")),
            sig3(peak(c, "tau1_flex")),
            sig3(peak(c, "tau2_rigid")),
            sig3(peak(c, "tau2_flex")),
            sig3(s.max_w_over_l2),
            match s.verdict {
                crate::engine::Verdict::OutsideValidity => "outside validity",
                v => super::verdict_word(v),
            }
        );
    }
    if !figures.per_rx.is_empty() {
        let _ = writeln!(md);
        for (rx, file) in PAPER_RX.iter().zip(&figures.per_rx) {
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
                    short(v[0]),
                    short(v[1]),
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
                short(rx_min),
                short(v[0]),
                short(v[1])
            )
        }
        _ => "No case of the sweep keeps contact throughout.".to_string(),
    }
}

/// Every value the overrides set in any of `cases`, once each, in the field
/// table's order: `arm.ei2 = 100 N·m², surface.alpha_deg = 100 deg`; empty
/// when every case is its preset.
fn edits_of<'a>(cases: impl IntoIterator<Item = &'a PaperCase>) -> String {
    let mut all: Vec<&crate::params::Difference> = Vec::new();
    for d in cases.into_iter().flat_map(|c| &c.edits) {
        if !all.iter().any(|e| e.key == d.key && e.value == d.value) {
            all.push(d);
        }
    }
    let order = |key: &str| crate::params::FIELDS.iter().position(|f| f.key == key);
    all.sort_by_key(|d| order(d.key));
    all.iter()
        .map(|d| d.to_string())
        .collect::<Vec<_>>()
        .join(", ")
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
    for (i, &rx) in PAPER_RX.iter().enumerate() {
        let cases: Vec<figure::Case> = row(&study.cases, rx).into_iter().map(case).collect();
        let mut fig = figure::build(&cases, &Plot::ALL, alpha, width);
        fig.title = format!(
            "Fig. {}: the surface at rx = {rx} m, inclined at alpha = 90, 100, 110, 120°",
            i + 3
        );
        let edits = edits_of(row(&study.cases, rx));
        if !edits.is_empty() {
            fig.edits = format!("edited: {edits}");
        }
        let name = format!("fig{}.svg", i + 3);
        files.push((name.clone(), svg::render(&fig)?));
        names.per_rx.push(name);
    }
    for c in &study.cases {
        let fig = figure::build_edited(&[case(c)], &Plot::ALL, None, width, &c.edits);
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

/// The report's Markdown file, beside its figures.
pub const REPORT_FILE: &str = "report.md";

/// Whether `name` is one of the files a report directory holds:
/// [`REPORT_FILE`] and the figures [`figures`] names. Anything else in the
/// directory is someone else's, which a new report must not replace.
pub fn is_member(name: &str) -> bool {
    use crate::presets::{paper_case_id, PAPER_ALPHAS};
    let per_rx = (0..PAPER_RX.len()).any(|i| name == format!("fig{}.svg", i + 3));
    let per_case = (0..PAPER_RX.len())
        .any(|i| (0..PAPER_ALPHAS.len()).any(|j| name == format!("{}.svg", paper_case_id(i, j))));
    name == REPORT_FILE || name == "heatmap.svg" || per_rx || per_case
}
