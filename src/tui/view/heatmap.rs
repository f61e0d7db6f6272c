//! The heat map: one summary figure of a sweep over rx × alpha
//! ([`crate::sweep`]) for the current parameters, shaded so that it reads
//! without colours (` ░▒▓█` from the lowest value to the highest, with the
//! scale in values and unit under the map), the cells where the tip leaves
//! the surface marked `×`, the best case among those keeping contact
//! ([`crate::sweep::best_case`]: the lowest figure, the highest `min gap`,
//! none for `first separation` and `time separated`, as the key says)
//! marked `★`, the cursor's cell in brackets with all its figures beside
//! the map.
//!
//! The grid is sized to the screen: the most rx values (rows) and alpha
//! values (columns) of a few even steps that fit (21 × 16 at 120×40, 11 × 11
//! at 80×24). The best case is the best of that grid (the title names it;
//! the key says a finer grid may move it: `flexarm study`'s 41 × 31 puts the
//! lowest peak F_n at rx 1.49 m, alpha 119°).

use super::layout::{MIN_HEIGHT, MIN_WIDTH, STATUS_HEIGHT};
use super::readout::wrap_items;
use super::{compare::computing, fit, scale_value};
use crate::format::short;
use crate::format::sig3;
use crate::sweep::{best_case, Best, Case, Objective, Sense};
use crate::tui::app::{cell_index, current, figures, map_sweep, Answer, App, Work};
use crate::tui::theme::Theme;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Paragraph, Widget};

/// The shades, lowest value first.
const SHADES: [char; 5] = [' ', '░', '▒', '▓', '█'];
/// A cell without a value (`first_separation_t` where contact is kept).
const NO_VALUE: char = '·';
/// A cell whose case could not be computed.
const NO_RUN: char = '?';
/// A cell where the tip leaves the surface.
const SEPARATES: char = '×';
/// The best case.
const BEST: char = '★';
/// Numbers of rx values tried, most first (even steps over 1.2–1.6 m).
const RX_COUNTS: [usize; 6] = [21, 17, 11, 9, 5, 3];
/// Numbers of alpha values tried, most first (even steps over 90–120°).
const ALPHA_COUNTS: [usize; 4] = [16, 11, 7, 4];
/// Columns of the row labels (`1.225 `).
const LABEL_W: u16 = 6;
/// Rows above the cells: the axes' names, the alpha values.
const HEAD_ROWS: u16 = 2;
/// Rows under the cells: the scale and the marks.
const KEY_ROWS: u16 = 4;
/// Widest cell, in columns.
const MAX_CELL_W: u16 = 5;
/// Fewest columns of the cell panel beside the map.
const DETAIL_W: u16 = 32;
/// Rows the cell panel needs: its border, rx and alpha, the figures, the
/// verdict, the best case and the keys.
const DETAIL_H: u16 = 22;

/// Where the parts of the heat map go.
struct Geometry {
    /// The map's block.
    map: Rect,
    /// The cursor's cell, beside it.
    detail: Rect,
    /// Values of rx (rows) and alpha (columns).
    rows: usize,
    cols: usize,
    /// Columns per cell.
    cw: u16,
}

fn geometry(area: Rect) -> Option<Geometry> {
    if area.width < MIN_WIDTH || area.height + STATUS_HEIGHT < MIN_HEIGHT {
        return None;
    }
    let inner_w = area.width.saturating_sub(DETAIL_W + 2 + LABEL_W);
    let (cols, cw) = ALPHA_COUNTS.iter().find_map(|&n| {
        let cw = (inner_w / n as u16).min(MAX_CELL_W);
        (cw >= 3).then_some((n, cw))
    })?;
    let inner_h = area.height.saturating_sub(2 + HEAD_ROWS + KEY_ROWS);
    let rows = *RX_COUNTS.iter().find(|&&n| n <= usize::from(inner_h))?;
    let map_w = LABEL_W + cols as u16 * cw + 2;
    // as tall as the map and its key, or the cell's figures, need
    let h = (2 + HEAD_ROWS + rows as u16 + 1 + KEY_ROWS)
        .max(DETAIL_H)
        .min(area.height);
    Some(Geometry {
        map: Rect::new(area.x, area.y, map_w, h),
        detail: Rect::new(area.x + map_w, area.y, area.width - map_w, h),
        rows,
        cols,
        cw,
    })
}

/// The heat map's grid on a terminal `w` × `h`: values of rx, values of
/// alpha (None where the screen is too small to draw it).
pub fn grid_size(w: u16, h: u16) -> Option<(usize, usize)> {
    let area = Rect::new(0, 0, w, h.saturating_sub(STATUS_HEIGHT));
    geometry(area).map(|g| (g.rows, g.cols))
}

/// A summary figure as the heat map names it: `peak F_n`, `min gap`, ….
pub fn figure_label(name: &str) -> String {
    crate::figure::heatmap::figure_name(name)
}

/// `label [unit]`, without a unit of 1.
fn with_unit(label: &str, unit: &str) -> String {
    if unit == "1" || unit.is_empty() {
        label.to_string()
    } else {
        format!("{label} [{unit}]")
    }
}

/// `value unit`, without a unit of 1 (`never` for a time that has none:
/// the first separation of a case that keeps contact).
fn value_unit(v: Option<f64>, unit: &str) -> String {
    match v {
        None if unit == "s" => "never".to_string(),
        None => "-".to_string(),
        Some(v) if unit == "1" || unit.is_empty() => sig3(v),
        Some(v) => format!("{} {unit}", sig3(v)),
    }
}

/// The shade of `v` on a scale from `lo` to `hi` (five equal bins).
fn level(v: f64, [lo, hi]: [f64; 2]) -> usize {
    if hi <= lo {
        return 2;
    }
    (((v - lo) / (hi - lo) * 5.0).floor().max(0.0) as usize).min(4)
}

/// Draw the heat map of `app` in `area` (the screen above the status bar).
pub fn render(app: &App, area: Rect, theme: &Theme, buf: &mut Buffer) {
    let Some(g) = geometry(area) else {
        return;
    };
    let figs = figures();
    let Some((name, unit)) = figs.get(app.ui.figure % figs.len().max(1)) else {
        return;
    };
    let label = figure_label(name);
    let (k, n) = (app.ui.figure % figs.len() + 1, figs.len());
    let figure = with_unit(&label, unit);
    let room = usize::from(g.map.width.saturating_sub(4));
    // the grid's resolution (rx values × alpha values) in every form: the
    // best case is the best of this grid, and a finer one may move it
    let grid = format!("{}×{}", g.rows, g.cols);
    let title = [
        format!(" Heat map: {figure} over rx × alpha, {grid} grid ({k}/{n}, Tab: next figure) "),
        format!(" Heat map: {figure}, {grid} grid ({k}/{n}, Tab: next) "),
        format!(" Heat map: {figure}, {grid} grid ({k}/{n}) "),
        format!(" {figure}, {grid} grid ({k}/{n}) "),
        format!(" {figure}, {grid} ({k}/{n}) "),
        format!(" {figure}, {grid} "),
    ]
    .into_iter()
    .find(|t| t.chars().count() <= room)
    .unwrap_or_else(|| format!(" {figure} "));
    // the sweep the state asked for, if it is of this grid
    let asked = match crate::tui::app::wanted(app) {
        Some(Work::Map(s)) if s.axes.len() == 2 && s.len() == g.rows * g.cols => Some(*s),
        _ => None,
    };
    let Some(sweep) = asked.or_else(|| map_sweep(&app.doc.params, g.rows, g.cols)) else {
        return;
    };
    let (r, c) = cell_index(&sweep, app.ui.cell);
    // the map held, if it is of this grid (a map of another size, held
    // while the screen is being resized, is not drawn on this one)
    let cases: Option<&Vec<Case>> = current(app)
        .and_then(|h| match (&h.work, &h.answer) {
            (Work::Map(_), Answer::Map(cases)) => Some(cases),
            _ => None,
        })
        .filter(|cases| cases.len() == g.rows * g.cols);
    let objective = Objective::parse(name).ok();
    let best = cases
        .zip(objective.as_ref())
        .and_then(|(cs, o)| best_case(cs, o));
    let cursor_case = cases.and_then(|cs| cs.get(r * g.cols + c));
    detail(
        app,
        (sweep.axes[0].values[r], sweep.axes[1].values[c]),
        cursor_case,
        best.as_ref().and_then(|b| Some((b, cases?.get(b.index)?))),
        g.detail,
        theme,
        buf,
    );
    let block = Block::default()
        .borders(Borders::ALL)
        .border_style(theme.border(true))
        .title(Span::styled(
            fit(&title, usize::from(g.map.width.saturating_sub(2))),
            theme.title(true),
        ));
    let Some(cases) = cases else {
        computing(app, g.map, theme, buf);
        block.render(g.map, buf);
        return;
    };
    let inner = block.inner(g.map);
    block.render(g.map, buf);
    let values: Vec<Option<f64>> = cases
        .iter()
        .map(|k| {
            k.result
                .as_ref()
                .ok()
                .and_then(|s| s.value(name))
                .filter(|v| v.is_finite())
        })
        .collect();
    let finite = values.iter().flatten();
    let lo = finite.clone().copied().fold(f64::INFINITY, f64::min);
    let hi = finite.copied().fold(f64::NEG_INFINITY, f64::max);
    let bounds = [lo, hi];
    // the axes' names, then the alpha values (every other one where cells
    // are too narrow for a value each)
    Line::styled(" rx [m] ↓   alpha [deg] →", theme.dim())
        .render(Rect::new(inner.x, inner.y, inner.width, 1), buf);
    let x0 = inner.x + LABEL_W;
    let every = if g.cw >= 4 { 1 } else { 2 };
    for (k, a) in sweep.axes[1].values.iter().enumerate().step_by(every) {
        Line::styled(short(*a), theme.dim())
            .centered()
            .render(Rect::new(x0 + k as u16 * g.cw, inner.y + 1, g.cw, 1), buf);
    }
    let y0 = inner.y + HEAD_ROWS;
    let cw = usize::from(g.cw);
    for (i, case) in cases.iter().enumerate() {
        let (row, col) = (i / g.cols, i % g.cols);
        if col == 0 {
            Line::styled(
                format!("{:>5}", short(sweep.axes[0].values[row])),
                theme.dim(),
            )
            .render(Rect::new(inner.x, y0 + row as u16, LABEL_W, 1), buf);
        }
        let shade = match (&case.result, values[i]) {
            (Err(_), _) => NO_RUN,
            (Ok(_), None) => NO_VALUE,
            (Ok(_), Some(v)) => SHADES[level(v, bounds)],
        };
        let mut chars = vec![shade; cw];
        let mut mark_style = theme.text();
        if best.as_ref().is_some_and(|b| b.index == i) {
            chars[cw / 2] = BEST;
            mark_style = theme.ok();
        } else if case.result.as_ref().is_ok_and(|s| !s.keeps_contact()) {
            chars[cw / 2] = SEPARATES;
            mark_style = theme.warn();
        }
        let at_cursor = row == r && col == c;
        if at_cursor {
            chars[0] = '[';
            chars[cw - 1] = ']';
        }
        let x = x0 + (col * cw) as u16;
        let y = y0 + row as u16;
        for (k, ch) in chars.iter().enumerate() {
            let style: Style = if at_cursor {
                theme.selected(true)
            } else if k == cw / 2 && *ch != shade {
                mark_style
            } else {
                theme.text()
            };
            if let Some(cell) = buf.cell_mut((x + k as u16, y)) {
                cell.set_char(*ch).set_style(style);
            }
        }
    }
    // the scale and the marks, under the cells
    let mut items = Vec::new();
    let name_unit = format!(" {}:", with_unit(&label, unit));
    if lo.is_finite() && hi.is_finite() {
        if hi > lo {
            for (k, s) in SHADES.iter().enumerate() {
                let a = lo + (hi - lo) * k as f64 / 5.0;
                let b = lo + (hi - lo) * (k + 1) as f64 / 5.0;
                let swatch = if *s == ' ' {
                    "blank".to_string()
                } else {
                    s.to_string()
                };
                items.push(format!("{swatch} {}–{}", scale_value(a), scale_value(b)));
            }
        } else {
            items.push(format!("{} all {}", SHADES[2], scale_value(lo)));
        }
    }
    if values.iter().any(Option::is_none) {
        items.push(format!("{NO_VALUE} never"));
    }
    match items.first_mut() {
        Some(first) => *first = format!("{name_unit} {first}"),
        None => items.push(name_unit),
    }
    // the best case's mark, the figure's sense, then the other marks (in
    // this order they pack into the fewest rows at 80×24)
    let sense = Sense::of(name);
    match sense.superlative() {
        Some(most) => {
            items.push(format!("{BEST} {most} keeping contact"));
            items.push(sense.words().to_string());
            items.push(format!("{SEPARATES} tip separates"));
            items.push(format!("a finer grid may move {BEST}"));
        }
        None => {
            items.push(format!("no {BEST}: same for all keeping contact"));
            items.push(format!("{SEPARATES} tip separates"));
        }
    }
    items.push("[ ] cursor".to_string());
    let ky = y0 + g.rows as u16 + 1;
    let room = usize::from(inner.bottom().saturating_sub(ky));
    let key = wrap_items(&items, " · ", usize::from(inner.width), room);
    for (k, l) in key.iter().enumerate() {
        Line::styled(l.clone(), theme.text())
            .render(Rect::new(inner.x, ky + k as u16, inner.width, 1), buf);
    }
}

/// The panel beside the map: the cursor's cell, all its figures, and the
/// best case.
fn detail(
    app: &App,
    (rx, alpha): (f64, f64),
    case: Option<&Case>,
    best: Option<(&Best, &Case)>,
    rect: Rect,
    theme: &Theme,
    buf: &mut Buffer,
) {
    let figs = figures();
    let shown = app.ui.figure % figs.len().max(1);
    let w = usize::from(rect.width.saturating_sub(2));
    let row = |label: &str, value: String| format!("{:<17}{value}", fit(label, 16));
    let mut lines = vec![
        Line::raw(row("rx", format!("{} m", short(rx)))),
        Line::raw(row("alpha", format!("{} deg", short(alpha)))),
    ];
    match case.map(|c| &c.result) {
        Some(Ok(s)) => {
            for (k, (name, unit)) in figs.iter().enumerate() {
                let text = fit(
                    &row(&figure_label(name), value_unit(s.value(name), unit)),
                    w,
                );
                lines.push(if k == shown {
                    Line::styled(text, theme.selected(true))
                } else {
                    Line::raw(text)
                });
            }
            lines.push(Line::styled(
                row(
                    "validity",
                    crate::report::verdict_word(s.verdict).to_string(),
                ),
                if s.flex_valid {
                    theme.ok()
                } else {
                    theme.warn()
                },
            ));
        }
        Some(Err(e)) => lines.push(Line::styled(fit(&e.to_string(), w), theme.error())),
        None => lines.push(Line::styled("computing…", theme.dim())),
    }
    lines.push(Line::raw(""));
    if let (Some((b, bc)), Some((name, unit))) = (best, figs.get(shown)) {
        let at = format!(
            "rx {} m, alpha {} deg",
            short(bc.values[0]),
            short(bc.values[1])
        );
        let of = app.results.map.as_ref().map_or(0, |m| m.work.len());
        let most = Sense::of(name).superlative().unwrap_or("best");
        for (text, style) in [
            (format!("{BEST} {most} keeping contact:"), theme.ok()),
            (format!("  {at}"), theme.text()),
            (
                format!(
                    "  {} {}",
                    figure_label(name),
                    value_unit(Some(b.value), unit)
                ),
                theme.text(),
            ),
            (
                format!("  {}/{of} cases keep contact", b.qualifying),
                theme.dim(),
            ),
        ] {
            lines.push(Line::styled(fit(&text, w), style));
        }
    } else if let (Some(_), Some((name, _))) = (case, figs.get(shown)) {
        let why = if Sense::of(name) == Sense::None {
            format!(
                "  ({} is the same wherever contact is kept)",
                figure_label(name)
            )
        } else {
            "  (no case keeping contact has it)".to_string()
        };
        lines.push(Line::styled(
            fit(&format!("{BEST} best: none"), w),
            theme.dim(),
        ));
        for l in super::panels::wrap(&why, w).into_iter().take(2) {
            lines.push(Line::styled(l, theme.dim()));
        }
    }
    lines.push(Line::raw(""));
    lines.push(Line::styled(fit("Enter loads this cell", w), theme.key()));
    lines.push(Line::styled(fit("(u takes it back)", w), theme.dim()));
    Paragraph::new(lines)
        .block(
            Block::default()
                .borders(Borders::ALL)
                .border_style(theme.dim())
                .title(Span::styled(" At the cursor ", theme.title(false))),
        )
        .render(rect, buf);
}
