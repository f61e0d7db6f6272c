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

/// Draw chart `id` in `rect`.
pub fn render(app: &App, id: ChartId, rect: Rect, theme: &Theme, buf: &mut Buffer) {
    let s = &app.solution.series;
    let (title, unit, curves) = curves(id, s, theme);
    let flex_on = app.solved_params.flex.enabled;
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
    if id == ChartId::Deflection && flex_on && !app.solution.summary.flex_valid {
        let word = crate::report::verdict_word(app.solution.summary.verdict);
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
    if app.pending {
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
        return;
    }
    if id == ChartId::Deflection && !flex_on {
        Paragraph::new("\n flexible link off: W = 0\n (set Flexible link to true)")
            .style(theme.dim())
            .block(block)
            .render(rect, buf);
        return;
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
    let gaps = separations_over(&app.solution.summary.contact_intervals, span);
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
    let theme = Theme::new(app.color);
    let s = &app.solution.series;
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
mod tests {
    use super::*;

    /// A cell the plot draws: blank, a Braille pattern, a dot or a half
    /// block; never a letter, digit or box-drawing character.
    fn plotted(symbol: &str) -> bool {
        symbol
            .chars()
            .all(|c| c == ' ' || ('\u{2800}'..='\u{28FF}').contains(&c) || "•▄▀█".contains(c))
    }

    #[test]
    fn the_key_never_covers_a_data_point_or_the_cursor_line() {
        use crate::tui::app::ColorMode;
        let ids = [
            ChartId::Force,
            ChartId::Tau1,
            ChartId::Tau2,
            ChartId::Deflection,
        ];
        // the chart sizes of 80x24, 100x30, 120x40 and a zoomed chart
        let sizes = [(24, 11), (32, 14), (40, 13), (80, 38)];
        // the paper's and teaching cases, and two with the exact inverse,
        // whose time axes start before 0
        let cases = ["gentle-contact", "fig3a", "fig4d", "fig5d", "free-motion"]
            .map(|id| (id, false))
            .into_iter()
            .chain([("free-motion", true), ("gentle-contact", true)]);
        for (preset, exact) in cases {
            for color in [ColorMode::Ansi16, ColorMode::None] {
                let mut app = if exact {
                    App::with_exact_inverse(preset)
                } else {
                    App::with_preset(preset).unwrap()
                };
                app.color = color;
                let theme = Theme::new(color);
                let [t0, t1] = app.time_span();
                for frac in [0.0, 0.37, 1.0] {
                    app.cursor_t = t0 + frac * (t1 - t0);
                    for id in ids {
                        for (w, h) in sizes {
                            let rect = Rect::new(0, 0, w, h);
                            let mut buf = Buffer::empty(rect);
                            render(&app, id, rect, &theme, &mut buf);
                            let plot = plot_of(&app, id, rect);
                            let at = format!("{preset} (exact {exact}) {id:?} {w}x{h} at {frac}");
                            // nothing but plotted marks inside the plot
                            for y in plot.top()..plot.bottom() {
                                for x in plot.left()..plot.right() {
                                    let sym = buf[(x, y)].symbol();
                                    assert!(plotted(sym), "{at}: {sym:?} at ({x}, {y})");
                                }
                            }
                            // the cursor line, whole: one column marked top
                            // to bottom at the cursor's place
                            let tc = app.solution.series.t[app.cursor_index()];
                            let col = plot.x
                                + (((tc - t0) / (t1 - t0) * f64::from(2 * plot.width - 1)) as u16
                                    / 2)
                                .min(plot.width - 1);
                            let whole = |x: u16| {
                                (plot.top()..plot.bottom()).all(|y| buf[(x, y)].symbol() != " ")
                            };
                            let near =
                                col.saturating_sub(1).max(plot.x)..=(col + 1).min(plot.right() - 1);
                            assert!(near.clone().any(whole), "{at}: cursor column {col}");
                            // every curve's value at the cursor in a border row
                            let border = |y: u16| -> String {
                                (rect.left()..rect.right())
                                    .map(|x| buf[(x, y)].symbol().to_string())
                                    .collect()
                            };
                            let rows = border(rect.top()) + &border(rect.bottom() - 1);
                            let (_, _, curves) = curves(id, &app.solution.series, &theme);
                            for c in &curves {
                                let v = sig3(c.data[app.cursor_index()]);
                                assert!(rows.contains(&v), "{at}: {v} not in {rows}");
                            }
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn every_data_point_is_drawn() {
        // each decimated point lands on a marked cell (within the rounding
        // of the Braille grid): no key or label hides one
        for app in [
            App::with_preset("gentle-contact").unwrap(),
            App::with_exact_inverse("gentle-contact"),
        ] {
            drawn_where_they_are(&app);
        }
    }

    fn drawn_where_they_are(app: &App) {
        let theme = Theme::new(app.color);
        for id in [ChartId::Tau1, ChartId::Force] {
            for (w, h) in [(24, 11), (40, 13)] {
                let rect = Rect::new(0, 0, w, h);
                let mut buf = Buffer::empty(rect);
                render(app, id, rect, &theme, &mut buf);
                let plot = plot_of(app, id, rect);
                let s = &app.solution.series;
                let (_, _, cs) = curves(id, s, &theme);
                let [t0, t1] = app.time_span();
                let shown = within(&s.t, [t0, t1]);
                let bounds = y_bounds(
                    cs.iter().map(|c| &c.data[shown.clone()]),
                    id == ChartId::Force,
                );
                for c in &cs {
                    let (t, d) = (&s.t[shown.clone()], &c.data[shown.clone()]);
                    for (t, y) in decimate(t, d, plot.width as usize * 2) {
                        let fx = (t - t0) / (t1 - t0) * f64::from(2 * plot.width - 1);
                        let fy = (bounds[1] - y) / (bounds[1] - bounds[0])
                            * f64::from(4 * plot.height - 1);
                        let (cx, cy) = (fx as u16 / 2, fy as u16 / 4);
                        let marked = (cx.saturating_sub(1)..=cx + 1).any(|dx| {
                            (cy.saturating_sub(1)..=cy + 1).any(|dy| {
                                dx < plot.width
                                    && dy < plot.height
                                    && buf[(plot.x + dx, plot.y + dy)].symbol() != " "
                            })
                        });
                        assert!(marked, "{id:?} {w}x{h}: ({t}, {y}) not drawn");
                    }
                }
            }
        }
    }

    #[test]
    fn an_exact_runs_time_axis_starts_before_zero_and_marks_the_window() {
        let app = App::with_exact_inverse("free-motion");
        let theme = Theme::new(app.color);
        let [t0, t1] = app.time_span();
        let t_motion = app.duration();
        let rect = Rect::new(0, 0, 40, 13);
        let mut buf = Buffer::empty(rect);
        render(&app, ChartId::Tau1, rect, &theme, &mut buf);
        let plot = plot_of(&app, ChartId::Tau1, rect);
        let row = |y: u16| -> String {
            (rect.left()..rect.right())
                .map(|x| buf[(x, y)].symbol().to_string())
                .collect()
        };
        let axis = plot.bottom();
        // the labels: the span's start, 0 at its own column, the end
        let labels = row(axis + 1);
        let texts = time_labels(&time_ticks([t0, t1]));
        assert!(labels.contains(&texts[0]), "{labels}");
        assert!(labels.contains(&format!("{} s", texts[2])), "{labels}");
        let zero = plot.x + time_column(0.0, [t0, t1], plot.width);
        assert_eq!(buf[(zero, axis + 1)].symbol(), "0", "{labels}");
        // the axis: ┄ exactly where the column's middle time is before 0
        // or after T
        for col in 0..plot.width {
            let t = t0 + (f64::from(col) + 0.5) / f64::from(plot.width) * (t1 - t0);
            let beyond = t < 0.0 || t > t_motion;
            let sym = buf[(plot.x + col, axis)].symbol();
            assert_eq!(sym == BEYOND_GLYPH, beyond, "column {col} (t = {t}): {sym}");
        }
        // and its key in the bottom border
        assert!(row(rect.bottom() - 1).contains("┄ before/after"));
        // a one-pass run has neither
        let one = App::with_preset("free-motion").unwrap();
        let mut buf = Buffer::empty(rect);
        render(&one, ChartId::Tau1, rect, &theme, &mut buf);
        let all: String = buf.content().iter().map(|c| c.symbol()).collect();
        assert!(!all.contains(BEYOND_GLYPH), "{all}");
    }

    #[test]
    fn an_exact_run_shows_the_motion_with_a_quarter_of_t_either_side_by_default() {
        let mut app = App::with_exact_inverse("free-motion");
        // a pre-actuation as long as the motion
        app.modify_params(|p| {
            p.set_text("flex.preactuation_s", "2").expect("in range");
        })
        .expect("checked");
        app.solve_now();
        let t = app.duration();
        let [s0, s1] = app.series_span();
        assert!(s0 < -0.25 * t && s1 > 1.25 * t, "{s0} {s1}");
        let [t0, t1] = app.time_span();
        assert_eq!([t0, t1], [-0.25 * t, 1.25 * t]);
        // the motion is two thirds of the axis, labelled -0.25T, 0, 1.25T
        let theme = Theme::new(app.color);
        let rect = Rect::new(0, 0, 40, 13);
        let axis_text = |app: &App| {
            let mut buf = Buffer::empty(rect);
            render(app, ChartId::Tau1, rect, &theme, &mut buf);
            let plot = plot_of(app, ChartId::Tau1, rect);
            (plot.bottom()..=plot.bottom() + 1)
                .map(|y| {
                    (rect.left()..rect.right())
                        .map(|x| buf[(x, y)].symbol().to_string())
                        .collect::<String>()
                })
                .collect::<Vec<_>>()
        };
        let rows = axis_text(&app);
        let width = usize::from(plot_of(&app, ChartId::Tau1, rect).width);
        let beyond = rows[0].matches(BEYOND_GLYPH).count();
        // a third of the axis (±1 column of rounding at each end)
        assert!(beyond > 0 && beyond <= width / 3 + 2, "{}", rows[0]);
        assert!(rows[1].contains(&time_labels(&[t0])[0]), "{}", rows[1]);
        // the cursor stays in the window
        crate::tui::app::update(&mut app, crate::tui::app::Msg::CursorEnd);
        assert_eq!(app.cursor_t, t1);
        // the whole series on request, the cursor free to go there
        crate::tui::app::update(&mut app, crate::tui::app::Msg::WholeWindow);
        assert_eq!(app.time_span(), [s0, s1]);
        let rows = axis_text(&app);
        assert!(rows[1].contains(&time_labels(&[s0])[0]), "{}", rows[1]);
        assert!(
            rows[0].matches(BEYOND_GLYPH).count() > beyond + 2,
            "{}",
            rows[0]
        );
        crate::tui::app::update(&mut app, crate::tui::app::Msg::CursorEnd);
        assert_eq!(app.cursor_t, s1);
        // a one-pass run's window is [0, T] either way
        let one = App::with_preset("free-motion").unwrap();
        assert_eq!(one.time_span(), [0.0, one.duration()]);
    }

    #[test]
    fn short_durations_get_distinct_time_labels_in_place() {
        // 0.003 s: three distinct labels, none rounded to 0
        assert_eq!(
            time_labels(&time_ticks([0.0, 0.003])),
            ["0", "0.0015", "0.003"]
        );
        // 0.05 s: the middle label is 0.025, not 0.03
        assert_eq!(
            time_labels(&time_ticks([0.0, 0.05])),
            ["0", "0.025", "0.05"]
        );
        assert_eq!(time_labels(&time_ticks([0.0, 2.0])), ["0", "1", "2"]);
        assert_eq!(
            time_labels(&time_ticks([0.0, 1000.0])),
            ["0", "500", "1000"]
        );
        for t in [0.0011, 0.003, 0.01, 0.05, 0.37, 7.0, 123.4] {
            let l = time_labels(&time_ticks([0.0, t]));
            assert!(l[0] != l[1] && l[1] != l[2], "{t}: {l:?}");
            for (text, v) in l.iter().zip(time_ticks([0.0, t])) {
                let x: f64 = text.parse().unwrap();
                assert!((x - v).abs() <= 0.01 * t, "{t}: {text} for {v}");
            }
        }
    }

    #[test]
    fn value_labels_are_never_cut() {
        // a chart of 24 columns at 80x24: the longest label has its room
        let labels = value_labels([-2.92e10, 1.5e9]);
        assert_eq!(labels[0], "-2.92e10");
        let rect = Rect::new(0, 0, 24, 11);
        let w = label_width(&labels, rect);
        assert!(w >= 8, "{w}");
        let mut buf = Buffer::empty(rect);
        let theme = Theme::new(crate::tui::app::ColorMode::Ansi16);
        let block = Block::default().borders(Borders::ALL);
        draw_chart(
            &mut buf,
            rect,
            block,
            Vec::new(),
            [0.0, 2.0],
            [-2.92e10, 1.5e9],
            &theme,
        );
        let all: String = (0..rect.height)
            .map(|y| {
                (0..rect.width)
                    .map(|x| buf[(x, y)].symbol())
                    .collect::<String>()
                    + "\n"
            })
            .collect();
        for l in &labels {
            assert!(all.contains(l.as_str()), "{l}:\n{all}");
        }
        // close values get the digits that tell them apart
        let l = value_labels([100.0, 100.4]);
        assert!(l[0] != l[1] && l[1] != l[2], "{l:?}");
        assert_eq!(value_labels([0.0, 106.0]), ["0.000", "53.0", "106"]);
    }

    #[test]
    fn flat_series_get_a_range() {
        let z = [0.0; 5];
        let c = [Curve {
            name: "x",
            data: &z,
            style: Style::new(),
            marker: Marker::Braille,
        }];
        assert_eq!(y_bounds(c.iter().map(|c| c.data), false), [-1.0, 1.0]);
    }
}
