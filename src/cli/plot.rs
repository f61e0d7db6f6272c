//! `flexarm plot`: one case or a comparison drawn as an SVG figure.

use super::files::{output_path, write_file};
use super::stdout::{emit, write_with};
use super::{bad, load_case, Failure};
use crate::engine;
use crate::figure;
use crate::params::{self, Checked, Params};

/// The cases of `--compare KEY=V1,V2,...`: `base` with KEY set to each value
/// in turn, and KEY's field.
fn compare_cases(
    base: &Params,
    spec: &str,
) -> Result<(&'static params::Field, Vec<Checked>), Failure> {
    let whole = params::shown(spec);
    let fail = |why: String| bad(format!("--compare {whole}: {why}"));
    let (key, values) = spec.split_once('=').ok_or_else(|| {
        fail("expected KEY=V1,V2,..., e.g. surface.alpha_deg=90,100,110,120".to_string())
    })?;
    let field = params::lookup(key.trim()).map_err(|e| fail(e.to_string()))?;
    if !figure::is_numeric(field) {
        return Err(fail(format!(
            "{} is not a number (allowed {}); --compare varies a numeric parameter",
            field.key,
            field.allowed()
        )));
    }
    let mut cases: Vec<Checked> = Vec::new();
    for value in values.split(',') {
        if value.trim().is_empty() {
            return Err(fail(format!(
                "an empty value; give {} values separated by commas (allowed {})",
                field.key,
                field.allowed()
            )));
        }
        let mut p = base.clone();
        p.set_text(field.key, value)
            .map_err(|e| fail(e.to_string()))?;
        let p = p.check().map_err(|e| fail(e.to_string()))?;
        if cases.iter().any(|c| field.get(c) == field.get(&p)) {
            return Err(fail(format!(
                "{} = {} is given twice",
                field.key,
                params::shown(value.trim())
            )));
        }
        cases.push(p);
    }
    if !(2..=figure::MAX_CASES).contains(&cases.len()) {
        return Err(fail(format!(
            "{} value{}; give from 2 to {} values",
            cases.len(),
            if cases.len() == 1 { "" } else { "s" },
            figure::MAX_CASES
        )));
    }
    Ok((field, cases))
}

pub(super) fn plot(
    spec: &str,
    set: &[String],
    svg: Option<&str>,
    series: &str,
    compare: Option<&str>,
) -> Result<(), Failure> {
    let svg = svg.ok_or_else(|| {
        bad("--svg FILE is required: the file to write the figure to, or - for stdout")
    })?;
    let plots = figure::parse_series(series)
        .map_err(|e| bad(format!("--series {}: {e}", params::shown(series))))?;
    let case = load_case(spec, set)?;
    let edits = case.differences();
    let (p, origin) = (case.checked, case.origin);
    let path = match svg {
        "-" => None,
        path => Some(output_path("--svg", path, &origin)?),
    };
    let (compared, cases) = match compare {
        None => (None, vec![p]),
        Some(c) => {
            let (field, cases) = compare_cases(&p, c)?;
            (Some(field), cases)
        }
    };
    let mut solutions = Vec::with_capacity(cases.len());
    for case in &cases {
        let sol = engine::solve(case).map_err(|e| {
            bad(match compared {
                Some(f) => format!("--compare {}: {e}", figure::field_text(f, case)),
                None => e.to_string(),
            })
        })?;
        solutions.push(sol);
    }
    let origin = origin.to_string();
    let figure_cases: Vec<figure::Case> = cases
        .iter()
        .zip(&solutions)
        .map(|(params, solution)| figure::Case {
            origin: &origin,
            params,
            solution,
        })
        .collect();
    let fig = figure::build_edited(
        &figure_cases,
        &plots,
        compared,
        figure::svg::PLOT_WIDTH as usize,
        &edits,
    );
    let text = figure::svg::render(&fig).map_err(|e| Failure {
        code: 1,
        message: e.to_string(),
    })?;
    match &path {
        None => write_with(|w| w.write_all(text.as_bytes())),
        Some(path) => {
            write_file("--svg", path, |w| w.write_all(text.as_bytes()))?;
            let (w, h) = figure::svg::size(&fig);
            emit(&format!(
                "figure written to {} ({} panel{}, {w}×{h} px)\n",
                path.display(),
                fig.panels.len(),
                if fig.panels.len() == 1 { "" } else { "s" }
            ))
        }
    }
}
