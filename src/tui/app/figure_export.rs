//! `x`: the view on screen as an SVG figure ([`crate::figure`]): the single
//! case's four charts, a compare view's cases overlaid, the heat map, or
//! the forward check's tip paths and tip error.

use super::views::{current, figures, Answer, View, Work};
use super::App;
use crate::engine::outputs::Plot;
use crate::engine::Solution;
use crate::figure::{self, forward, heatmap, svg};
use crate::params::{self, Params};
use crate::sweep::Objective;

/// What the prompt's default file name adds to the preset's stem for `view`.
pub(super) fn file_suffix(view: View) -> &'static str {
    match view {
        View::Single => "",
        View::Alphas => "-alphas",
        View::Grid => "-grid",
        View::Loaded => "-edited-vs-loaded",
        View::HeatMap => "-heatmap",
        View::Forward => "-forward",
    }
}

/// Why the view on screen cannot be written as a figure (yet), in one line.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FigureExportError {
    /// The view's results are still being computed.
    #[error("the {0} is still being computed: press x again when it is drawn")]
    Computing(&'static str),
    /// The forward check is still being simulated.
    #[error("the forward check is still being simulated: press x again when it is drawn")]
    Simulating,
    /// The view holds no cases (or no simulation).
    #[error("the {0} has no cases to draw")]
    NoCases(&'static str),
    /// The forward check holds no simulation.
    #[error("the forward check has no simulation to draw")]
    NoSimulation,
    /// Edited against loaded, with nothing edited.
    #[error("nothing is edited: the edited case is the loaded one")]
    NothingEdited,
    /// The heat map's sweep has fewer than two axes.
    #[error("the heat map needs two axes")]
    NotTwoAxes,
    /// The heat map's figure names no summary column.
    #[error(transparent)]
    Objective(#[from] crate::sweep::UnknownObjective),
    /// The forward check failed.
    #[error("nothing to draw: the forward check failed: {0}")]
    ForwardFailed(super::ForwardError),
    /// plotters could not draw it.
    #[error(transparent)]
    Draw(#[from] crate::figure::svg::DrawError),
}

/// The compare view's solved cases with their parameters, or why there are
/// none yet.
fn solved_cases(app: &App) -> Result<Vec<(&Params, &Solution)>, FigureExportError> {
    let computed = current(app).ok_or(FigureExportError::Computing("view"))?;
    match (&computed.work, &computed.answer) {
        (Work::Cases(params), Answer::Cases(runs)) => Ok(params
            .iter()
            .zip(runs)
            .filter_map(|(p, r)| r.as_ref().ok().map(|s| (p.params(), s)))
            .collect()),
        _ => Err(FigureExportError::NoCases("view")),
    }
}

/// The figure cases of `solved`, all from `origin`.
fn as_cases<'a>(
    solved: impl IntoIterator<Item = &'a (&'a Params, &'a Solution)>,
    origin: &'a str,
) -> Vec<figure::Case<'a>> {
    solved
        .into_iter()
        .map(|&(params, solution)| figure::Case {
            origin,
            params,
            solution,
        })
        .collect()
}

/// The most edits a one-line title lists (the rest are counted).
const TITLE_EDITS: usize = 3;

/// ` (edited: arm.l2 = 0.7 m, … and 2 more)` for a figure whose title is
/// its only line, or nothing without edits.
fn edits_note(edits: &[&params::Difference]) -> String {
    if edits.is_empty() {
        return String::new();
    }
    let shown: Vec<String> = edits
        .iter()
        .take(TITLE_EDITS)
        .map(|d| d.to_string())
        .collect();
    let more = match edits.len() {
        n if n > TITLE_EDITS => format!(" and {} more", n - TITLE_EDITS),
        _ => String::new(),
    };
    format!(" (edited: {}{more})", shown.join(", "))
}

impl App {
    /// The view on screen as SVG text, or why it cannot be drawn yet (one
    /// line).
    pub(super) fn view_svg(&self) -> Result<String, FigureExportError> {
        let width = svg::PLOT_WIDTH as usize;
        let origin = self.preset_label();
        // every value that differs from the preset: an edited case is named
        // as edited (`Fig. 4d, edited (fig4d*)`) with each of them listed
        let edits = self.edits();
        let label = self.edited_label();
        let alpha = params::field("surface.alpha_deg");
        match self.ui.view {
            View::Single => {
                let c = figure::Case {
                    origin: &origin,
                    params: &self.doc.params,
                    solution: &self.results.solution,
                };
                svg::render(&figure::build_edited(&[c], &Plot::ALL, None, width, &edits))
                    .map_err(FigureExportError::from)
            }
            View::Alphas => {
                let solved = solved_cases(self)?;
                let cases = as_cases(&solved, &origin);
                svg::render(&figure::build_edited(
                    &cases,
                    &[Plot::Force, Plot::Tau1, Plot::Tau2],
                    alpha,
                    width,
                    &edits,
                ))
                .map_err(FigureExportError::from)
            }
            View::Grid => {
                // one pair of panels (force, τ2) per rx, its alphas overlaid
                let solved = solved_cases(self)?;
                let mut rows = Vec::new();
                let mut rxs: Vec<f64> = solved.iter().map(|(p, _)| p.surface.rx).collect();
                rxs.dedup();
                for rx in rxs {
                    let row = solved.iter().filter(|(p, _)| p.surface.rx == rx);
                    let cases = as_cases(row, &origin);
                    // rx is each row's: not an edit of the grid
                    let row_edits: Vec<params::Difference> = edits
                        .iter()
                        .filter(|d| d.key != "surface.rx")
                        .cloned()
                        .collect();
                    let mut fig = figure::build_edited(
                        &cases,
                        &[Plot::Force, Plot::Tau2],
                        alpha,
                        width,
                        &row_edits,
                    );
                    // which row of the grid: at the head of each legend
                    for panel in &mut fig.panels {
                        let note = panel.series_note.take().unwrap_or_default();
                        panel.series_note =
                            Some(format!("rx = {} m · {note}", crate::format::shortest(rx)));
                    }
                    rows.push(fig);
                }
                let mut first = rows
                    .first()
                    .cloned()
                    .ok_or(FigureExportError::NoCases("grid"))?;
                let grid_edited = edits
                    .iter()
                    .any(|d| d.key != "surface.rx" && d.key != "surface.alpha_deg");
                let grid_label = params::case_label(&origin, grid_edited);
                first.title = format!(
                    "{grid_label}: the paper's grid, rx = 1.3, 1.4, 1.5 m × alpha = 90–120°"
                );
                // the parameters shared by every row (rx is each legend's)
                if let (Some(f), Some((p, _))) = (params::field("surface.rx"), solved.first()) {
                    let rx = format!("{}, ", figure::field_text(f, p));
                    first.subtitle = first.subtitle.replace(&rx, "");
                }
                first.panels = rows.into_iter().flat_map(|f| f.panels).collect();
                svg::render(&first).map_err(FigureExportError::from)
            }
            View::Loaded => {
                let solved = solved_cases(self)?;
                let changed = self.doc.params.changes_from(&self.doc.baseline);
                // the first field edited names the two curves; the subtitle
                // lists every edit
                let Some(&(first_edit, _)) = changed.first() else {
                    return Err(FigureExportError::NothingEdited);
                };
                let cases = as_cases(&solved, &origin);
                let mut fig = figure::build(&cases, &Plot::ALL, Some(first_edit), width);
                let what: Vec<String> = changed
                    .iter()
                    .map(|(f, v)| {
                        let was = figure::value_text(&f.get(&self.doc.baseline));
                        let unit = if f.unit.is_empty() { "" } else { f.unit };
                        format!("{} {was} → {} {unit}", f.key, figure::value_text(v))
                            .trim_end()
                            .to_string()
                    })
                    .collect();
                fig.title = format!("{label}: edited (first) against loaded");
                fig.subtitle = format!("edited: {}", what.join(", "));
                svg::render(&fig).map_err(FigureExportError::from)
            }
            View::HeatMap => {
                let computed = current(self).ok_or(FigureExportError::Computing("heat map"))?;
                let (Work::Map(sweep), Answer::Map(cases)) = (&computed.work, &computed.answer)
                else {
                    return Err(FigureExportError::NoCases("heat map"));
                };
                let name = figures()
                    .get(self.ui.figure)
                    .map(|(n, _)| n.clone())
                    .unwrap_or_default();
                let objective = Objective::parse(&name).map_err(FigureExportError::from)?;
                // rx and alpha are the map's axes: not edits of it
                let map_edits: Vec<&params::Difference> = edits
                    .iter()
                    .filter(|d| d.key != "surface.rx" && d.key != "surface.alpha_deg")
                    .collect();
                let map_label = params::case_label(&origin, !map_edits.is_empty());
                let mut title = format!(
                    "{map_label}: {} over rx × alpha",
                    heatmap::figure_name(&name)
                );
                title.push_str(&edits_note(&map_edits));
                let map = heatmap::HeatMap::of(sweep, cases, &objective, &title)
                    .ok_or(FigureExportError::NotTwoAxes)?;
                heatmap::render(&map).map_err(FigureExportError::from)
            }
            View::Forward => {
                let computed = current(self).ok_or(FigureExportError::Simulating)?;
                let Answer::Forward(run) = &computed.answer else {
                    return Err(FigureExportError::NoSimulation);
                };
                let sim = run
                    .as_ref()
                    .as_ref()
                    .map_err(|e| FigureExportError::ForwardFailed(e.clone()))?;
                // named as an edited case is: `Fig. 4d, edited (fig4d*)`
                let mut named = self.doc.params.params().clone();
                named.name = params::edited_name(&named.name, !edits.is_empty());
                let mut fig = forward::ForwardFigure::of_window(
                    &label,
                    &named,
                    &self.results.solution,
                    sim,
                    self.ui.cursor_t,
                    self.time_span(),
                );
                let all: Vec<&params::Difference> = edits.iter().collect();
                fig.title.push_str(&edits_note(&all));
                forward::render(&fig).map_err(FigureExportError::from)
            }
        }
    }
}
