//! The time-series charts: contact force, τ1 and τ2 (rigid and flexible),
//! and the deflection (w_max, w_mid). Bounds come from the data (a ratatui
//! Chart never scales itself), three labels per axis, a key in the border
//! rows whose entries carry the value at the time cursor ([`super::chart_key`]:
//! nothing is drawn inside the plot but the curves, the cursor as a vertical
//! line, and the separation intervals, where the tip is off the surface, as a
//! band along the time axis).
//!
//! The time axis covers the window shown ([`App::time_span`]): `[0, T]` for
//! one pass; with the exact inverse, whose torques start before the motion
//! and settle after it (`[−T_pre, T + T_post]`, often many times T), the
//! motion with a quarter of T before and after it, or the whole series
//! ([`App::whole_window`]). The value axis is scaled to what is in the
//! window. The stretches
//! beyond the motion are marked `┄` on the time axis row (keyed `┄
//! before/after the motion` in the border), and the axis is labelled at its
//! start, at 0 where the motion starts, and at its end.

use super::chart_key::{self, KeyEntry};
use super::layout::{plot_area_with, Y_LABEL_WIDTH};
use crate::engine::{separations_over, Series};
use crate::figure::{decimate, y_bounds};
use crate::format::{is_plain, sig3};
use crate::tui::app::{App, ChartId};
use crate::tui::theme::Theme;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Modifier, Style};
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Axis, Block, Borders, Chart, Dataset, GraphType, Paragraph, Widget};

struct Curve<'a> {
    name: &'static str,
    data: &'a [f64],
    style: Style,
    marker: Marker,
}

/// What a chart shows: its title, unit and curves, from the output table.
fn curves<'a>(
    id: ChartId,
    s: &'a Series,
    theme: &Theme,
) -> (&'static str, &'static str, Vec<Curve<'a>>) {
    // Without colours the second curve of a chart is drawn with another
    // marker so that the two stay apart.
    let second = if theme.has_color() {
        Marker::Braille
    } else {
        Marker::Dot
    };
    let curves = id
        .series()
        .enumerate()
        .map(|(k, o)| Curve {
            name: o.legend,
            data: o.slice(s),
            style: theme.series(o.key),
            marker: if k == 0 { Marker::Braille } else { second },
        })
        .collect();
    (id.title(), id.unit(), curves)
}

/// Draw chart `id` in `rect`; the plot area its time axis spans, if it
/// drew one.
pub fn render(app: &App, id: ChartId, rect: Rect, theme: &Theme, buf: &mut Buffer) -> Option<Rect> {
    let s = &app.results.solution.series;
    let (title, unit, curves) = curves(id, s, theme);
    let flex_on = app.results.solved_params.flex.enabled;
    let compact = rect.width < 34;
    let title = if compact {
        title.rsplit(' ').next().unwrap_or(title)
    } else {
        title
    };
    let mut title_spans = vec![Span::styled(
        format!(" {title} [{unit}] "),
        theme.title(false),
    )];
    if id == ChartId::Deflection && flex_on && !app.results.solution.summary.flex_valid {
        let word = crate::report::verdict_word(app.results.solution.summary.verdict);
        title_spans.push(Span::styled(
            if compact {
                "⚠ ".to_string()
            } else if word == "outside" {
                "outside validity ".to_string()
            } else {
                format!("{word} ")
            },
            theme.warn(),
        ));
    }
    if app.solving() {
        title_spans.push(Span::styled("computing… ", theme.dim()));
    }
    let title = Line::from(title_spans);
    let title_w = title.width();
    let mut block = Block::default()
        .borders(Borders::ALL)
        .border_style(theme.dim())
        .title(title);
    if s.is_empty() {
        Paragraph::new("no data").block(block).render(rect, buf);
        return None;
    }
    if id == ChartId::Deflection && !flex_on {
        Paragraph::new("\n flexible link off: W = 0\n (set Flexible link to true)")
            .style(theme.dim())
            .block(block)
            .render(rect, buf);
        return None;
    }
    let span = app.time_span();
    let [t0, t1] = span;
    // the samples in the window shown: the bounds are of what is drawn
    let shown = within(&s.t, span);
    let bounds = y_bounds(
        curves.iter().map(|c| &c.data[shown.clone()]),
        id == ChartId::Force,
    );
    let plot = plot_for(rect, bounds);
    let buckets = (plot.width as usize * 2).max(2);
    let i = app.cursor_index();
    let tc = s.t.get(i).copied().unwrap_or(0.0);

    let points: Vec<Vec<(f64, f64)>> = curves
        .iter()
        .map(|c| decimate(&s.t[shown.clone()], &c.data[shown.clone()], buckets))
        .collect();
    // the separation intervals (between the summary's contact intervals),
    // one point per half column along the bottom of the plot
    let gaps = separations_over(&app.results.solution.summary.contact_intervals, span);
    let beyond = app.beyond_motion();
    let band: Vec<(f64, f64)> = {
        let cols = plot.width.max(1) as usize * 2;
        (0..cols)
            .map(|c| t0 + (c as f64 + 0.5) / cols as f64 * (t1 - t0))
            .filter(|t| gaps.iter().any(|(a, b)| t >= a && t <= b))
            .map(|t| (t, bounds[0]))
            .collect()
    };
    let cursor = [(tc, bounds[0]), (tc, bounds[1])];

    // the key, with each value at the cursor, goes in the border rows: it
    // never covers a curve or the cursor line
    let entries: Vec<KeyEntry> = curves
        .iter()
        .map(|c| KeyEntry {
            name: c.name,
            value: sig3(c.data.get(i).copied().unwrap_or(0.0)),
            style: key_style(c, theme),
            // without colours, a glyph of the marker tells the curves apart
            glyph: (!theme.has_color() && curves.len() > 1).then_some(if c.marker == Marker::Dot {
                "•"
            } else {
                "⠒"
            }),
        })
        .collect();
    let mut marks = Vec::new();
    if !band.is_empty() {
        marks.push(chart_key::Mark::separated(theme));
    }
    if !beyond.is_empty() {
        marks.push(chart_key::Mark::beyond_motion(theme));
    }
    let placed = chart_key::place_marks(&entries, &marks, rect.width, title_w);
    if let Some(l) = placed.top_right {
        block = block.title(l.right_aligned());
    }
    if let Some(l) = placed.bottom_left {
        block = block.title_bottom(l);
    }
    if let Some(l) = placed.bottom_right {
        block = block.title_bottom(l.right_aligned());
    }

    let mut datasets = Vec::new();
    datasets.push(
        Dataset::default()
            .data(&cursor)
            .graph_type(GraphType::Line)
            .marker(Marker::Braille)
            .style(theme.cursor()),
    );
    if !band.is_empty() {
        datasets.push(
            Dataset::default()
                .data(&band)
                .graph_type(GraphType::Scatter)
                .marker(Marker::HalfBlock)
                .style(theme.band()),
        );
    }
    for (c, pts) in curves.iter().zip(&points) {
        datasets.push(
            Dataset::default()
                .data(pts)
                .graph_type(if c.marker == Marker::Dot {
                    GraphType::Scatter
                } else {
                    GraphType::Line
                })
                .marker(c.marker)
                .style(key_style(c, theme)),
        );
    }
    draw_chart(buf, rect, block, datasets, span, bounds, theme);
    // the separation intervals again on the time axis itself, where no curve
    // can cover them (in the force chart the zero force lies on the band),
    // and the stretches before and after the motion
    let axis_y = plot.y + plot.height;
    if axis_y < rect.bottom() {
        mark_separations(buf, plot.x, axis_y, plot.width, &gaps, span, theme);
        mark_beyond_motion(buf, plot.x, axis_y, plot.width, &beyond, span, theme);
    }
    Some(plot)
}

/// Labels of an axis at `values` (ascending): each as [`sig3`] writes it
/// where that keeps them apart and each within 1 % of the axis' span of
/// its value; else all with the fewest common decimals (of the number, or of
/// the mantissa where one is written in scientific notation) that do. A
/// label is never cut: the chart makes room for the longest.
pub(crate) fn axis_labels(values: &[f64]) -> Vec<String> {
    let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let tol = 0.01 * (hi - lo);
    let good = |ls: &[String]| {
        ls.windows(2).all(|w| w[0] != w[1])
            && ls
                .iter()
                .zip(values)
                .all(|(l, v)| l.parse::<f64>().is_ok_and(|x| (x - v).abs() <= tol))
    };
    let first: Vec<String> = values.iter().map(|v| sig3(*v)).collect();
    if !(tol > 0.0 && tol.is_finite()) || good(&first) {
        return first;
    }
    let sci = values.iter().any(|v| !is_plain(*v));
    for d in 0..=15usize {
        let ls: Vec<String> = values
            .iter()
            .map(|&v| {
                let t = if v == 0.0 {
                    "0".to_string()
                } else if sci {
                    format!("{v:.d$e}")
                } else {
                    format!("{v:.d$}")
                };
                // -0.00 reads as 0.00
                match t.strip_prefix('-') {
                    Some(rest) if rest.parse::<f64>() == Ok(0.0) => rest.to_string(),
                    _ => t,
                }
            })
            .collect();
        if good(&ls) {
            return ls;
        }
    }
    values.iter().map(|v| crate::format::shortest(*v)).collect()
}

/// Labels of a time axis at `times` (s, ascending): [`axis_labels`]
/// without the trailing zeros of a plain decimal (`0`, `1`, `2`; `0`,
/// `0.0015`, `0.003`).
pub(crate) fn time_labels(times: &[f64]) -> Vec<String> {
    axis_labels(times)
        .into_iter()
        .map(|l| {
            if l.contains('.') && !l.contains('e') {
                l.trim_end_matches('0').trim_end_matches('.').to_string()
            } else {
                l
            }
        })
        .collect()
}

/// The times a time axis over `span` (s) is labelled at: its start, the
/// middle and its end; or, for a span from before 0 (the exact inverse's),
/// its start, 0 and its end.
pub(crate) fn time_ticks(span: [f64; 2]) -> [f64; 3] {
    let [t0, t1] = span;
    if t0 < 0.0 && t1 > 0.0 {
        [t0, 0.0, t1]
    } else {
        [t0, 0.5 * (t0 + t1), t1]
    }
}

/// The value axis' labels over `bounds`: the bottom, the middle, the top.
pub(crate) fn value_labels(bounds: [f64; 2]) -> Vec<String> {
    axis_labels(&[bounds[0], 0.5 * (bounds[0] + bounds[1]), bounds[1]])
}

/// The columns left of a chart's y axis, for `labels` in a chart `rect`:
/// [`Y_LABEL_WIDTH`] (a third of the inside where narrower), more where a
/// label is longer, up to half the inside.
pub(crate) fn label_width(labels: &[String], rect: Rect) -> u16 {
    let inner_w = rect.width.saturating_sub(2);
    let longest = labels.iter().map(|l| l.chars().count()).max().unwrap_or(0) as u16;
    longest.max(Y_LABEL_WIDTH.min(inner_w / 3)).min(inner_w / 2)
}

/// The plot area of a chart in `rect` whose value axis spans `bounds`.
pub(crate) fn plot_for(rect: Rect, bounds: [f64; 2]) -> Rect {
    plot_area_with(rect, label_width(&value_labels(bounds), rect))
}

/// The plot area of chart `id` of `app` drawn in `rect` (for a click).
pub fn plot_of(app: &App, id: ChartId, rect: Rect) -> Rect {
    let theme = Theme::new(app.ui.color);
    let s = &app.results.solution.series;
    let (_, _, curves) = curves(id, s, &theme);
    let shown = within(&s.t, app.time_span());
    let bounds = y_bounds(
        curves.iter().map(|c| &c.data[shown.clone()]),
        id == ChartId::Force,
    );
    plot_for(rect, bounds)
}

/// The samples of the times `t` (s, ascending) within `span`, a little
/// rounding allowed at its ends (all of them where none is).
pub(crate) fn within(t: &[f64], span: [f64; 2]) -> std::ops::Range<usize> {
    let slack = 1e-9 * (span[1] - span[0]).abs().max(1e-12);
    let a = t.partition_point(|&x| x < span[0] - slack);
    let b = t.partition_point(|&x| x <= span[1] + slack);
    if a < b {
        a..b
    } else {
        0..t.len()
    }
}

/// Draw a chart in `rect`: `block`, the axes over `span` (s) × `bounds`
/// with their labels (drawn here, whole: ratatui's Chart places three
/// labels at most, and cuts a long one), and `datasets`. Returns the plot.
///
/// The time labels: the first ends under the axes' corner, the last (with
/// the unit) ends at the plot's right edge, the middle one (or 0 on an
/// exact inverse's span) is centred on its own column where it leaves a
/// cell free either side. The value labels: bottom, middle, top, right
/// aligned left of the axis.
pub(crate) fn draw_chart(
    buf: &mut Buffer,
    rect: Rect,
    block: Block<'_>,
    datasets: Vec<Dataset<'_>>,
    span: [f64; 2],
    bounds: [f64; 2],
    theme: &Theme,
) -> Rect {
    let inner = block.inner(rect);
    block.render(rect, buf);
    let ylabels = value_labels(bounds);
    let lw = label_width(&ylabels, rect);
    let plot = plot_area_with(rect, lw);
    if inner.width < 3 || inner.height < 3 || plot.width == 0 || plot.height == 0 {
        return plot;
    }
    let axis_x = plot.x - 1;
    let blank = || vec![Line::from(""), Line::from("")];
    Chart::new(datasets)
        .x_axis(
            Axis::default()
                .bounds(span)
                .labels(blank())
                .style(theme.dim()),
        )
        .y_axis(
            Axis::default()
                .bounds(bounds)
                .labels(blank())
                .style(theme.dim()),
        )
        .legend_position(None)
        .render(
            Rect::new(axis_x, inner.y, inner.right() - axis_x, inner.height),
            buf,
        );
    // the value labels, bottom to top, as ratatui spaces them
    let h = plot.height;
    let mut rows_used = Vec::new();
    for (k, l) in ylabels.iter().enumerate() {
        let dy = k as u16 * (h - 1) / 2;
        let row = plot.bottom() - 1 - dy;
        let w = l.chars().count() as u16;
        if w > lw || rows_used.contains(&row) {
            continue;
        }
        rows_used.push(row);
        buf.set_string(axis_x - w, row, l, theme.dim());
    }
    // the time labels
    let y = plot.bottom() + 1;
    if y < inner.bottom() {
        let ticks = time_ticks(span);
        let mut texts = time_labels(&ticks);
        texts[2].push_str(" s");
        let width = |t: &str| t.chars().count() as u16;
        let (w0, w2) = (width(&texts[0]), width(&texts[2]));
        let x0 = plot.x.saturating_sub(w0).max(inner.x);
        let end0 = x0 + w0; // one past the first label
        let x2 = plot.right().saturating_sub(w2).max(inner.x);
        if x2 > end0 {
            buf.set_string(x0, y, &texts[0], theme.dim());
        }
        if x2 + w2 <= inner.right() {
            buf.set_string(x2, y, &texts[2], theme.dim());
        }
        let w1 = width(&texts[1]);
        let col = plot.x + time_column(ticks[1], span, plot.width);
        let x1 = col.saturating_sub(w1 / 2);
        if x1 > end0 && x1 + w1 < x2 {
            buf.set_string(x1, y, &texts[1], theme.dim());
        }
    }
    plot
}

/// The column, from a plot's left, `width` cells wide over `span` (s), that
/// time `t` falls in (as a Braille chart places a point there).
pub(crate) fn time_column(t: f64, span: [f64; 2], width: u16) -> u16 {
    let [t0, t1] = span;
    let frac = ((t - t0) / (t1 - t0)).clamp(0.0, 1.0);
    ((frac * f64::from(2 * width.max(1) - 1)) as u16 / 2).min(width.saturating_sub(1))
}

/// Mark the separation intervals `gaps` (s, of a run over `span`, s) on the
/// line drawn along row `y` from column `x`, `width` cells wide (a time axis
/// or a border, plain or double): a heavy `━` where the tip is off the
/// surface.
pub(crate) fn mark_separations(
    buf: &mut Buffer,
    x: u16,
    y: u16,
    width: u16,
    gaps: &[(f64, f64)],
    span: [f64; 2],
    theme: &Theme,
) {
    mark_line(
        buf,
        (x, y, width),
        gaps,
        span,
        &["─", "═"],
        "━",
        theme.band(),
    );
}

/// Mark the stretches `beyond` the motion (s, of a run over `span`, s: the
/// exact inverse's pre-actuation and settling) on the line drawn along row
/// `y` from column `x`, `width` cells wide (a time axis or a plain border):
/// a dashed `┄` in the dim style, over a separation's `━` too (the band in
/// the plot still shows the separation).
pub(crate) fn mark_beyond_motion(
    buf: &mut Buffer,
    x: u16,
    y: u16,
    width: u16,
    beyond: &[(f64, f64)],
    span: [f64; 2],
    theme: &Theme,
) {
    mark_line(
        buf,
        (x, y, width),
        beyond,
        span,
        &["─", "━"],
        BEYOND_GLYPH,
        theme.beyond_motion(),
    );
}

/// The glyph of the stretches before and after the motion on a time axis.
pub(crate) const BEYOND_GLYPH: &str = "┄";

/// Replace each cell of the line `(x, y, width)` whose column's middle time
/// (over `span`, s) lies in one of `intervals` (s), and whose symbol is one
/// of `over`, with `glyph` in `style`.
fn mark_line(
    buf: &mut Buffer,
    (x, y, width): (u16, u16, u16),
    intervals: &[(f64, f64)],
    span: [f64; 2],
    over: &[&str],
    glyph: &str,
    style: Style,
) {
    if intervals.is_empty() || width == 0 {
        return;
    }
    let [t0, t1] = span;
    for col in 0..width {
        let t = t0 + (f64::from(col) + 0.5) / f64::from(width) * (t1 - t0);
        if intervals.iter().any(|(a, b)| t >= *a && t <= *b) {
            if let Some(cell) = buf.cell_mut((x + col, y)) {
                if over.contains(&cell.symbol()) {
                    cell.set_symbol(glyph).set_style(style);
                }
            }
        }
    }
}

/// A curve's style; bold without colours, where only the markers and the
/// weight tell the curves apart.
fn key_style(c: &Curve<'_>, theme: &Theme) -> Style {
    curve_style(c.style, theme)
}

/// A curve's `style` as drawn: bold without colours.
pub(crate) fn curve_style(style: Style, theme: &Theme) -> Style {
    if theme.has_color() {
        style
    } else {
        style.add_modifier(Modifier::BOLD)
    }
}

#[cfg(test)]
#[path = "charts_tests.rs"]
mod tests;
