//! The time-series charts: contact force, τ1 and τ2 (rigid and flexible),
//! and the deflection (w_max, w_mid). Bounds come from the data (a ratatui
//! Chart never scales itself), three labels per axis, a legend whose entries
//! carry the value at the time cursor, the cursor as a vertical line, and the
//! separation intervals (where the tip is off the surface) as a band along
//! the time axis.

use super::layout::{plot_area, Y_LABEL_WIDTH};
use crate::engine::Series;
use crate::report::sig3;
use crate::tui::app::{App, ChartId};
use crate::tui::theme::Theme;
use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Rect};
use ratatui::style::{Modifier, Style};
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::{
    Axis, Block, Borders, Chart, Dataset, GraphType, LegendPosition, Paragraph, Widget,
};

struct Curve<'a> {
    name: &'static str,
    data: &'a [f64],
    style: Style,
    marker: Marker,
}

/// The legend's key to the band along the time axis.
const BAND_KEY: &str = "▄ separated";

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

/// Min and max of each bucket of samples, in time order: enough points to
/// draw every peak at `buckets` columns of resolution.
fn decimate(t: &[f64], y: &[f64], buckets: usize) -> Vec<(f64, f64)> {
    let n = t.len().min(y.len());
    if n <= buckets * 2 || buckets == 0 {
        return t.iter().zip(y).map(|(a, b)| (*a, *b)).collect();
    }
    let mut out = Vec::with_capacity(buckets * 2);
    for b in 0..buckets {
        let lo = b * n / buckets;
        let hi = ((b + 1) * n / buckets).max(lo + 1).min(n);
        let (mut imin, mut imax) = (lo, lo);
        for i in lo..hi {
            if y[i] < y[imin] {
                imin = i;
            }
            if y[i] > y[imax] {
                imax = i;
            }
        }
        let (a, b2) = if imin <= imax {
            (imin, imax)
        } else {
            (imax, imin)
        };
        out.push((t[a], y[a]));
        if b2 != a {
            out.push((t[b2], y[b2]));
        }
    }
    out
}

/// Lower and upper y bound over `curves`, padded, never empty.
fn y_bounds(curves: &[Curve<'_>], from_zero: bool) -> [f64; 2] {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for c in curves {
        for v in c.data.iter().filter(|v| v.is_finite()) {
            lo = lo.min(*v);
            hi = hi.max(*v);
        }
    }
    if !lo.is_finite() || !hi.is_finite() {
        return [-1.0, 1.0];
    }
    if from_zero {
        lo = lo.min(0.0);
        if hi <= 0.0 && lo == 0.0 {
            return [0.0, 1.0];
        }
    }
    let span = hi - lo;
    if span <= 1e-12 * hi.abs().max(lo.abs()).max(1e-300) {
        let d = if hi.abs() > 0.0 { hi.abs() * 0.1 } else { 1.0 };
        return [lo - d, hi + d];
    }
    let pad = span * 0.06;
    [
        if from_zero && lo == 0.0 {
            0.0
        } else {
            lo - pad
        },
        hi + pad,
    ]
}

fn time_label(x: f64) -> String {
    let s = format!("{x:.2}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// The stretches of `[0, duration]` outside every contact interval, of
/// non-zero length: where the tip is off the surface.
pub fn separations(contact: &[(f64, f64)], duration: f64) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut t = 0.0;
    for (a, b) in contact {
        if *a > t {
            out.push((t, *a));
        }
        t = t.max(*b);
    }
    if duration > t {
        out.push((t, duration));
    }
    out
}

/// The corner of the plot where a legend of `w` × `h` cells hides the
/// fewest points.
fn quiet_corner(
    plot: Rect,
    w: u16,
    h: u16,
    bounds: [f64; 2],
    duration: f64,
    pts: &[Vec<(f64, f64)>],
) -> LegendPosition {
    let fw = f64::from(w) / f64::from(plot.width.max(1));
    let fh = f64::from(h) / f64::from(plot.height.max(1));
    let span = (bounds[1] - bounds[0]).max(1e-300);
    let corners = [
        (LegendPosition::TopRight, 1.0 - fw, 1.0, 1.0 - fh, 1.0),
        (LegendPosition::TopLeft, 0.0, fw, 1.0 - fh, 1.0),
        (LegendPosition::BottomRight, 1.0 - fw, 1.0, 0.0, fh),
        (LegendPosition::BottomLeft, 0.0, fw, 0.0, fh),
    ];
    let mut best = (LegendPosition::TopRight, usize::MAX);
    for (pos, x0, x1, y0, y1) in corners {
        let n = pts
            .iter()
            .flatten()
            .filter(|(t, y)| {
                let fx = t / duration;
                let fy = (y - bounds[0]) / span;
                fx >= x0 && fx <= x1 && fy >= y0 && fy <= y1
            })
            .count();
        if n < best.1 {
            best = (pos, n);
        }
    }
    best.0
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
    let mut block = Block::default()
        .borders(Borders::ALL)
        .border_style(theme.dim())
        .title(Line::from(title_spans));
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
    let bounds = y_bounds(&curves, id == ChartId::Force);
    let i = app.cursor_index();
    let tc = s.t.get(i).copied().unwrap_or(0.0);

    let points: Vec<Vec<(f64, f64)>> = curves
        .iter()
        .map(|c| decimate(&s.t, c.data, buckets))
        .collect();
    let values: Vec<String> = curves
        .iter()
        .map(|c| sig3(c.data.get(i).copied().unwrap_or(0.0)))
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

    // legend entries of one width: ratatui leaves the rest of a shorter
    // entry's row unpainted
    let mut entries: Vec<(String, String)> = curves
        .iter()
        .zip(&values)
        .map(|(c, v)| (c.name.to_string(), v.clone()))
        .collect();
    if !band.is_empty() {
        // a key to the band, not a state: the band marks where the tip is off
        entries.insert(0, (BAND_KEY.to_string(), String::new()));
    }
    let entry_w = entries
        .iter()
        .map(|(n, v)| n.chars().count() + 1 + v.chars().count())
        .max()
        .unwrap_or(0);
    let label = |n: &str, v: &str| {
        let pad = entry_w - n.chars().count() - v.chars().count();
        format!("{n}{}{v}", " ".repeat(pad))
    };
    // small charts carry their key in the bottom border instead
    let legend_fits = !compact
        && (entry_w as u16 + 2) * 10 <= plot.width * 6
        && (entries.len() as u16 + 2) * 10 <= plot.height * 8;
    if !legend_fits {
        // the last curve's key in the bottom border, a second one's at the
        // end of the title: each has the width of the chart to itself
        let key = |c: &Curve<'_>, v: &str| {
            let name = c.name.strip_prefix("w_").unwrap_or(c.name);
            vec![
                Span::styled(format!("{name} "), c.style),
                Span::raw(format!("{v} ")),
            ]
        };
        let n = curves.len();
        if n >= 2 {
            block = block.title(Line::from(key(&curves[0], &values[0])).right_aligned());
        }
        if let (Some(c), Some(v)) = (curves.last(), values.last()) {
            let mut spans = vec![Span::raw(" ")];
            spans.extend(key(c, v));
            block = block.title_bottom(Line::from(spans));
        }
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
        let mut d = Dataset::default()
            .data(&band)
            .graph_type(GraphType::Scatter)
            .marker(Marker::HalfBlock)
            .style(theme.band());
        if legend_fits {
            d = d.name(label(BAND_KEY, ""));
        }
        datasets.push(d);
    }
    for ((c, pts), v) in curves.iter().zip(&points).zip(&values) {
        let style = if theme.has_color() {
            c.style
        } else {
            c.style.add_modifier(Modifier::BOLD)
        };
        let mut d = Dataset::default()
            .data(pts)
            .graph_type(if c.marker == Marker::Dot {
                GraphType::Scatter
            } else {
                GraphType::Line
            })
            .marker(c.marker)
            .style(style);
        if legend_fits {
            d = d.name(label(c.name, v));
        }
        datasets.push(d);
    }
    let w = Y_LABEL_WIDTH as usize;
    let mid = 0.5 * (bounds[0] + bounds[1]);
    let y_labels: Vec<Line> = [bounds[0], mid, bounds[1]]
        .iter()
        .map(|v| Line::from(format!("{:>w$}", sig3(*v))))
        .collect();
    let x_labels = vec![
        Line::from("0"),
        Line::from(time_label(duration / 2.0)),
        Line::from(if compact {
            format!("{} s", time_label(duration))
        } else {
            time_label(duration)
        }),
    ];
    let corner = quiet_corner(
        plot,
        entry_w as u16 + 2,
        entries.len() as u16 + 2,
        bounds,
        duration,
        &points,
    );
    // axis titles with units; a small chart, where they would hide data,
    // has its units in its title and on the last time label
    let mut x_axis = Axis::default()
        .bounds([0.0, duration])
        .labels(x_labels)
        .style(theme.dim());
    let mut y_axis = Axis::default()
        .bounds(bounds)
        .labels(y_labels)
        .style(theme.dim());
    if !compact {
        x_axis = x_axis.title(Span::styled("t [s]", theme.dim()));
        y_axis = y_axis.title(Span::styled(format!("[{unit}]"), theme.dim()));
    }
    let chart = Chart::new(datasets)
        .block(block)
        .x_axis(x_axis)
        .y_axis(y_axis)
        .legend_position(legend_fits.then_some(corner))
        .hidden_legend_constraints((Constraint::Percentage(100), Constraint::Percentage(100)));
    chart.render(rect, buf);
    // the separation intervals again on the time axis itself, where no curve
    // can cover them (in the force chart the zero force lies on the band)
    let axis_y = plot.y + plot.height;
    if axis_y < rect.bottom() && !gaps.is_empty() {
        for col in 0..plot.width {
            let t = (f64::from(col) + 0.5) / f64::from(plot.width) * duration;
            if gaps.iter().any(|(a, b)| t >= *a && t <= *b) {
                if let Some(cell) = buf.cell_mut((plot.x + col, axis_y)) {
                    if cell.symbol() == "─" {
                        cell.set_symbol("━").set_style(theme.band());
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimation_keeps_extremes() {
        let t: Vec<f64> = (0..1000).map(f64::from).collect();
        let mut y = vec![0.0; 1000];
        y[517] = 5.0;
        y[3] = -2.0;
        let d = decimate(&t, &y, 10);
        assert!(d.len() <= 20);
        assert!(d.contains(&(517.0, 5.0)));
        assert!(d.contains(&(3.0, -2.0)));
        assert!(d.windows(2).all(|w| w[0].0 <= w[1].0));
    }

    #[test]
    fn separations_fill_between_contacts() {
        assert_eq!(separations(&[(0.0, 2.0)], 2.0), vec![]);
        assert_eq!(
            separations(&[(0.0, 0.5), (1.5, 2.0)], 2.0),
            vec![(0.5, 1.5)]
        );
        assert_eq!(separations(&[], 2.0), vec![(0.0, 2.0)]);
        assert_eq!(
            separations(&[(0.2, 1.0)], 2.0),
            vec![(0.0, 0.2), (1.0, 2.0)]
        );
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
        assert_eq!(y_bounds(&c, false), [-1.0, 1.0]);
    }
}
