//! The time-series charts: contact force, τ1 and τ2 (rigid and flexible),
//! and the deflection (w_max, w_mid). Bounds come from the data (a ratatui
//! Chart never scales itself), three labels per axis, a key in the border
//! rows whose entries carry the value at the time cursor ([`super::chart_key`]:
//! nothing is drawn inside the plot but the curves, the cursor as a vertical
//! line, and the separation intervals, where the tip is off the surface, as a
//! band along the time axis).

use super::chart_key::{self, KeyEntry};
use super::layout::{plot_area, Y_LABEL_WIDTH};
use crate::engine::{separations, Series};
use crate::figure::{decimate, y_bounds};
use crate::report::sig3;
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

fn time_label(x: f64) -> String {
    let s = format!("{x:.2}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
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
        title_spans.push(Span::styled(
            if compact { "⚠ " } else { "outside validity " },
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
    let plot = plot_area(rect);
    let buckets = (plot.width as usize * 2).max(2);
    let duration = s.t.last().copied().unwrap_or(1.0).max(1e-12);
    let bounds = y_bounds(curves.iter().map(|c| c.data), id == ChartId::Force);
    let i = app.cursor_index();
    let tc = s.t.get(i).copied().unwrap_or(0.0);

    let points: Vec<Vec<(f64, f64)>> = curves
        .iter()
        .map(|c| decimate(&s.t, c.data, buckets))
        .collect();
    // the separation intervals (between the summary's contact intervals),
    // one point per half column along the bottom of the plot
    let gaps = separations(&app.solution.summary.contact_intervals, duration);
    let band: Vec<(f64, f64)> = {
        let cols = plot.width.max(1) as usize * 2;
        (0..cols)
            .map(|c| (c as f64 + 0.5) / cols as f64 * duration)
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
    let placed = chart_key::place(
        &entries,
        (!band.is_empty()).then(|| (theme.band(), theme.dim())),
        rect.width,
        title_w,
    );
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
    let chart = Chart::new(datasets)
        .block(block)
        .x_axis(time_axis(duration, theme))
        .y_axis(value_axis(bounds, theme))
        .legend_position(None);
    chart.render(rect, buf);
    // the separation intervals again on the time axis itself, where no curve
    // can cover them (in the force chart the zero force lies on the band)
    let axis_y = plot.y + plot.height;
    if axis_y < rect.bottom() {
        mark_separations(buf, plot.x, axis_y, plot.width, &gaps, duration, theme);
    }
}

/// The time axis of a chart `duration` s long: three labels, the unit on
/// the last (an axis title would be drawn inside the plot, over the data;
/// the value unit is in the chart's title).
pub(crate) fn time_axis(duration: f64, theme: &Theme) -> Axis<'static> {
    Axis::default()
        .bounds([0.0, duration])
        .labels(vec![
            Line::from("0"),
            Line::from(time_label(duration / 2.0)),
            Line::from(format!("{} s", time_label(duration))),
        ])
        .style(theme.dim())
}

/// The value axis over `bounds`: three labels padded to [`Y_LABEL_WIDTH`],
/// so that the plot's place is known ([`plot_area`]).
pub(crate) fn value_axis(bounds: [f64; 2], theme: &Theme) -> Axis<'static> {
    let w = Y_LABEL_WIDTH as usize;
    let mid = 0.5 * (bounds[0] + bounds[1]);
    let labels: Vec<Line> = [bounds[0], mid, bounds[1]]
        .iter()
        .map(|v| Line::from(format!("{:>w$}", sig3(*v))))
        .collect();
    Axis::default()
        .bounds(bounds)
        .labels(labels)
        .style(theme.dim())
}

/// Mark the separation intervals `gaps` (s, of a run `duration` s long) on
/// the line drawn along row `y` from column `x`, `width` cells wide (a time
/// axis or a border, plain or double): a heavy `━` where the tip is off
/// the surface.
pub(crate) fn mark_separations(
    buf: &mut Buffer,
    x: u16,
    y: u16,
    width: u16,
    gaps: &[(f64, f64)],
    duration: f64,
    theme: &Theme,
) {
    if gaps.is_empty() || width == 0 {
        return;
    }
    for col in 0..width {
        let t = (f64::from(col) + 0.5) / f64::from(width) * duration;
        if gaps.iter().any(|(a, b)| t >= *a && t <= *b) {
            if let Some(cell) = buf.cell_mut((x + col, y)) {
                if matches!(cell.symbol(), "─" | "═") {
                    cell.set_symbol("━").set_style(theme.band());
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
        for preset in ["gentle-contact", "fig3a", "fig4d", "fig5d", "free-motion"] {
            for color in [ColorMode::Ansi16, ColorMode::None] {
                let mut app = App::with_preset(preset).unwrap();
                app.color = color;
                let theme = Theme::new(color);
                let duration = app.duration();
                for frac in [0.0, 0.37, 1.0] {
                    app.cursor_t = frac * duration;
                    for id in ids {
                        for (w, h) in sizes {
                            let rect = Rect::new(0, 0, w, h);
                            let mut buf = Buffer::empty(rect);
                            render(&app, id, rect, &theme, &mut buf);
                            let plot = plot_area(rect);
                            let at = format!("{preset} {id:?} {w}x{h} t = {frac} T");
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
                                + ((tc / duration * f64::from(2 * plot.width - 1)) as u16 / 2)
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
        let app = App::with_preset("gentle-contact").unwrap();
        let theme = Theme::new(app.color);
        for id in [ChartId::Tau1, ChartId::Force] {
            for (w, h) in [(24, 11), (40, 13)] {
                let rect = Rect::new(0, 0, w, h);
                let mut buf = Buffer::empty(rect);
                render(&app, id, rect, &theme, &mut buf);
                let plot = plot_area(rect);
                let s = &app.solution.series;
                let (_, _, cs) = curves(id, s, &theme);
                let bounds = y_bounds(cs.iter().map(|c| c.data), id == ChartId::Force);
                let duration = app.duration();
                for c in &cs {
                    for (t, y) in decimate(&s.t, c.data, plot.width as usize * 2) {
                        let fx = t / duration * f64::from(2 * plot.width - 1);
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
