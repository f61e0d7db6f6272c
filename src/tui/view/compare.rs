//! The compare views that overlay cases on shared axes: the paper's figure
//! layout (the four alpha cases of the current rx: force, τ1 and τ2
//! flexible) and the edited parameters against the loaded ones (force, τ1,
//! τ2, w_max, with the list of what differs).
//!
//! Each curve has its colour and, drawn on it every few columns, its marker
//! (`•`, `o`, `+`, `x`), so that the curves are told apart without colours
//! too. The key, naming each case with its value at the time cursor, is in
//! the chart's border rows ([`super::chart_key`]), never over the data.

use super::chart_key::{self, KeyEntry, Placed};
use super::charts::{curve_style, draw_chart, mark_beyond_motion, mark_separations, plot_for};
use super::{fit, show_value};
use crate::engine::outputs::{output, Plot};
use crate::engine::{beyond_motion, separations_over, time_span};
use crate::figure::{decimate, y_bounds};
use crate::format::sig3;
use crate::presets::PAPER_ALPHAS;
use crate::tui::app::{current, previous, Answer, App, Computed, View, Work};
use crate::tui::theme::Theme;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Dataset, GraphType, Paragraph, Widget, Wrap};

/// The markers drawn on the overlaid curves, in case order.
pub(crate) const GLYPHS: [&str; 4] = ["•", "o", "+", "x"];

/// The charts of the alpha view: each chart's plot and the series drawn.
const ALPHA_CHARTS: [(Plot, &str); 3] = [
    (Plot::Force, "force_n"),
    (Plot::Tau1, "tau1_flex"),
    (Plot::Tau2, "tau2_flex"),
];

/// The charts of the edited-against-loaded view.
const LOADED_CHARTS: [(Plot, &str); 4] = [
    (Plot::Force, "force_n"),
    (Plot::Tau1, "tau1_flex"),
    (Plot::Tau2, "tau2_flex"),
    (Plot::Deflection, "w_max"),
];

/// One overlaid curve (of a compare view, or of the forward check's tip
/// error).
pub(crate) struct Curve<'a> {
    /// Its name in the key.
    pub name: &'static str,
    /// The glyph drawn on it every few columns and before its name.
    pub glyph: &'static str,
    /// Its style.
    pub style: Style,
    /// Sample times, s (evenly spaced): from −T_pre with the exact inverse.
    pub t: &'a [f64],
    /// Its values at the samples, in the chart's unit.
    pub data: &'a [f64],
    /// The duration T of its motion, s: its samples before 0 and after T
    /// are the exact inverse's pre-actuation and settling.
    pub motion_s: f64,
    /// Its run's contact intervals, s, where its separations are marked on
    /// the time axis (none for the forward check's tip errors).
    pub contact: Option<&'a [(f64, f64)]>,
}

/// The key of the separations on a compare chart's time axis (those of any
/// case drawn), long to short.
const SEPARATED_KEYS: [&str; 3] = ["a case separated", "separated", "sep."];

/// The paper's inclinations as a chart's key names them (`90°` …), made once.
fn alpha_names() -> &'static [String] {
    static NAMES: std::sync::OnceLock<Vec<String>> = std::sync::OnceLock::new();
    NAMES.get_or_init(|| PAPER_ALPHAS.iter().map(|a| format!("{a}°")).collect())
}

/// Draw the compare view of `app` (the alphas, or edited against loaded)
/// in `rect` (beside the panels) and, if given, `below` (the full width
/// under them): the header and the first charts in `rect`, the others
/// side by side in `below`.
pub fn render(app: &App, rect: Rect, below: Option<Rect>, theme: &Theme, buf: &mut Buffer) {
    let w = usize::from(rect.width);
    let names: Vec<&'static str> = match app.ui.view {
        View::Loaded => vec!["edited", "loaded"],
        _ => alpha_names().iter().map(String::as_str).collect(),
    };
    let (held, note) = shown(app, w);
    let runs = held.and_then(|h| match &h.answer {
        Answer::Cases(runs) => Some(runs),
        Answer::Map(_) | Answer::Forward(_) => None,
    });
    let cases = held.and_then(|h| match &h.work {
        Work::Cases(params) => Some(params),
        _ => None,
    });
    let mut header: Vec<String> = match app.ui.view {
        View::Loaded => changes(app, w),
        _ => {
            let rx = crate::format::short(app.doc.params.surface.rx);
            let forms = [
                format!(" The paper's figure at rx = {rx} m: alpha = 90°, 100°, 110°, 120°; the rest as edited"),
                format!(" rx = {rx} m, alpha = 90°, 100°, 110°, 120°; every other parameter as edited"),
                format!(" rx = {rx} m; alpha 90–120°; the rest as edited"),
            ];
            let chosen = forms.iter().find(|f| f.chars().count() <= w);
            vec![fit(chosen.unwrap_or(&forms[2]), w)]
        }
    };
    let note_row = note.as_ref().map(|_| header.len());
    header.extend(note);
    // a case whose run is not finite is named, with why, instead of drawn
    let base = header.len();
    for (name, run) in names.iter().zip(runs.into_iter().flatten()) {
        if let Err(e) = run {
            header.push(fit(&format!(" {name} not drawn: {e}"), w));
        }
    }
    let rows = (header.len() as u16).min(rect.height);
    for (k, l) in header.iter().enumerate().take(usize::from(rows)) {
        let style = if k >= base {
            theme.error()
        } else if Some(k) == note_row {
            theme.warn()
        } else {
            theme.text()
        };
        Line::styled(l.clone(), style)
            .render(Rect::new(rect.x, rect.y + k as u16, rect.width, 1), buf);
    }
    let body = Rect::new(rect.x, rect.y + rows, rect.width, rect.height - rows);
    let Some(runs) = runs else {
        computing(app, body, theme, buf);
        return;
    };
    let charts: &[(Plot, &str)] = match app.ui.view {
        View::Loaded => &LOADED_CHARTS,
        _ => &ALPHA_CHARTS,
    };
    let rects = match below {
        Some(b) => {
            // the alphas: one chart beside the panels, two under them;
            // edited against loaded: two and two
            let up = if charts.len() == 4 { 2 } else { 1 };
            let mut rs = side_by_side(body, up);
            rs.extend(side_by_side(b, charts.len() - up));
            rs
        }
        None => chart_rects(body, charts.len()),
    };
    for ((plot, key), r) in charts.iter().zip(rects) {
        let Some(o) = output(key) else { continue };
        let curves: Vec<Curve> = runs
            .iter()
            .zip(&names)
            .enumerate()
            .filter_map(|(k, (run, name))| {
                let sol = run.as_ref().ok()?;
                let motion_s = cases
                    .and_then(|c| c.get(k))
                    .unwrap_or(&app.doc.params)
                    .trajectory
                    .duration;
                Some(Curve {
                    name,
                    glyph: GLYPHS[k % GLYPHS.len()],
                    style: theme.case(k),
                    t: &sol.series.t,
                    data: o.slice(&sol.series),
                    motion_s,
                    contact: Some(&sol.summary.contact_intervals),
                })
            })
            .collect();
        let long = match plot {
            Plot::Force => plot.title().to_string(),
            _ => format!("{} ({})", plot.title(), o.legend),
        };
        let title = if r.width < 34 {
            o.label.to_string()
        } else {
            long
        };
        overlay(
            app,
            &title,
            o.unit,
            *plot == Plot::Force,
            &curves,
            r,
            theme,
            buf,
        );
    }
}

/// `n` charts side by side in `r`.
fn side_by_side(r: Rect, n: usize) -> Vec<Rect> {
    let n16 = n.max(1) as u16;
    let w = r.width / n16;
    (0..n16)
        .map(|k| {
            let rw = if k + 1 == n16 { r.width - w * k } else { w };
            Rect::new(r.x + w * k, r.y, rw, r.height)
        })
        .collect()
}

/// Where the charts go: three stacked (the alphas, whose keys need the
/// width), four as a 2 × 2 grid.
fn chart_rects(body: Rect, n: usize) -> Vec<Rect> {
    if n == 4 {
        let (hw, hh) = (body.width / 2, body.height / 2);
        (0..4u16)
            .map(|k| {
                let (cx, cy) = (k % 2, k / 2);
                let w = if cx == 0 { hw } else { body.width - hw };
                let h = if cy == 0 { hh } else { body.height - hh };
                Rect::new(body.x + cx * hw, body.y + cy * hh, w, h)
            })
            .collect()
    } else {
        let n16 = n.max(1) as u16;
        let h = body.height / n16;
        (0..n16)
            .map(|k| {
                let rh = if k + 1 == n16 { body.height - h * k } else { h };
                Rect::new(body.x, body.y + h * k, body.width, rh)
            })
            .collect()
    }
}

/// The header of the edited-against-loaded view: what differs from the
/// loaded preset, old → new, wrapped to at most two rows of `w` columns.
fn changes(app: &App, w: usize) -> Vec<String> {
    let label = app.preset_label();
    let diff = app.doc.params.changes_from(&app.doc.baseline);
    if diff.is_empty() {
        let forms = [
            format!(" edited = loaded {label}: no edits, the curves coincide"),
            format!(" no edits since {label}: the curves coincide"),
            format!(" no edits since {label}"),
        ];
        let chosen = forms.iter().find(|f| f.chars().count() <= w);
        return vec![fit(chosen.unwrap_or(&forms[2]), w)];
    }
    let mut items: Vec<String> = diff
        .iter()
        .map(|(f, v)| {
            let unit = if f.unit.is_empty() {
                String::new()
            } else {
                format!(" {}", f.unit)
            };
            format!(
                "{} {} → {}{unit}",
                f.key,
                show_value(&f.get(&app.doc.baseline)),
                show_value(v)
            )
        })
        .collect();
    let lead = if w >= 60 {
        format!(" edited vs loaded {label}:")
    } else {
        format!(" vs {label}:")
    };
    items[0] = format!("{lead} {}", items[0]);
    super::readout::wrap_items(&items, " · ", w.saturating_sub(1), 2)
}

/// The results a compare view draws: those of the current parameters, or
/// while the worker computes them those of the parameters before, with a
/// line saying so (`w` columns).
pub(crate) fn shown(app: &App, w: usize) -> (Option<&Computed>, Option<String>) {
    if let Some(h) = current(app) {
        return (Some(h), None);
    }
    let Some(h) = previous(app) else {
        return (None, None);
    };
    let (done, of) = app
        .jobs
        .view
        .as_ref()
        .map_or((0, 0), |p| (p.done, p.work.len()));
    let forms = [
        format!(" computing {done}/{of} cases…: the curves are of the parameters before the edit"),
        format!(" computing {done}/{of}…: curves of the parameters before"),
        format!(" computing {done}/{of}…"),
    ];
    let chosen = forms.iter().find(|f| f.chars().count() <= w);
    (Some(h), Some(fit(chosen.unwrap_or(&forms[2]), w)))
}

/// Where the view's cases are being computed: how far along.
pub(crate) fn computing(app: &App, rect: Rect, theme: &Theme, buf: &mut Buffer) {
    let text = match &app.jobs.view {
        _ if crate::tui::app::view_lost(app) => {
            "these cases could not be computed: the computation stopped unexpectedly (a fault in flexarm); an edit tries again".to_string()
        }
        Some(p) => format!("computing {}/{} cases…", p.done, p.work.len()),
        None => "computing…".to_string(),
    };
    Paragraph::new(vec![Line::raw(""), Line::styled(text, theme.dim())])
        .wrap(Wrap { trim: true })
        .block(
            Block::default()
                .borders(Borders::ALL)
                .border_style(theme.dim()),
        )
        .render(rect, buf);
}

/// The sample of the times `ts` (s, evenly spaced, from 0 or from −T_pre)
/// nearest time `t`, s.
fn sample_at(ts: &[f64], t: f64) -> usize {
    let n = ts.len();
    let Some([t0, t1]) = time_span(ts) else {
        return 0;
    };
    ((((t - t0) / (t1 - t0)).clamp(0.0, 1.0) * (n - 1) as f64).round() as usize).min(n - 1)
}

/// The time span shared by `curves`, s: from the earliest start to the
/// latest end (`[0, T]` where none is an exact-inverse run); unless
/// `whole`, only the longest motion with a quarter of its T either side
/// ([`crate::figure::shown_window`], as the single case's charts).
fn shared_span(curves: &[Curve<'_>], whole: bool) -> [f64; 2] {
    let spans = curves.iter().filter_map(|c| time_span(c.t));
    let t0 = spans.clone().map(|s| s[0]).fold(0.0, f64::min);
    let t1 = spans.map(|s| s[1]).fold(1e-12, f64::max);
    let motion = curves.iter().map(|c| c.motion_s).fold(0.0, f64::max);
    crate::figure::shown_window([t0, t1], motion, whole)
}

/// Place every curve's key (and the keys of `marks`): with its value at
/// the cursor where that fits, else the names alone (a case is never left
/// unnamed where names fit).
fn place_every(
    entries: &mut [KeyEntry],
    marks: &[chart_key::Mark],
    width: u16,
    title_w: usize,
) -> Placed {
    let named = |p: &Placed, es: &[KeyEntry]| {
        let text: String = [&p.top_right, &p.bottom_left]
            .iter()
            .filter_map(|l| l.as_ref().map(Line::to_string))
            .collect();
        es.iter()
            .all(|e| text.contains(&format!("{} {}", e.glyph.unwrap_or(""), e.name)))
    };
    let placed = chart_key::place_marks(entries, marks, width, title_w);
    if named(&placed, entries) {
        return placed;
    }
    for e in entries.iter_mut() {
        e.value.clear();
    }
    chart_key::place_marks(entries, marks, width, title_w)
}

/// One chart of `curves` overlaid on shared axes, with the time cursor.
#[allow(clippy::too_many_arguments)]
pub(crate) fn overlay(
    app: &App,
    title: &str,
    unit: &str,
    from_zero: bool,
    curves: &[Curve<'_>],
    rect: Rect,
    theme: &Theme,
    buf: &mut Buffer,
) {
    let title = Line::from(Span::styled(
        format!(" {title} [{unit}] "),
        theme.title(false),
    ));
    let title_w = title.width();
    let mut block = Block::default()
        .borders(Borders::ALL)
        .border_style(theme.dim())
        .title(title);
    if curves.is_empty() {
        Paragraph::new("no data").block(block).render(rect, buf);
        return;
    }
    let span = shared_span(curves, app.ui.whole_window);
    let [t0, t1] = span;
    // each curve's samples in the window: the bounds are of what is drawn
    let shown: Vec<std::ops::Range<usize>> = curves
        .iter()
        .map(|c| super::charts::within(&c.t[..c.t.len().min(c.data.len())], span))
        .collect();
    // each curve's stretches before and after its motion (with the exact
    // inverse), marked on the time axis
    let beyond: Vec<(f64, f64)> = curves
        .iter()
        .filter_map(|c| Some(beyond_motion(time_span(c.t)?, c.motion_s)))
        .flatten()
        .collect();
    let bounds = y_bounds(
        curves.iter().zip(&shown).map(|(c, r)| &c.data[r.clone()]),
        from_zero,
    );
    let plot = plot_for(rect, bounds);
    let tc = app.ui.cursor_t.clamp(t0, t1);
    let style = |c: &Curve<'_>| curve_style(c.style, theme);
    let mut entries: Vec<KeyEntry> = curves
        .iter()
        .map(|c| KeyEntry {
            name: c.name,
            value: c
                .data
                .get(sample_at(c.t, tc))
                .map_or_else(|| "–".to_string(), |&v| sig3(v)),
            style: style(c),
            glyph: Some(c.glyph),
        })
        .collect();
    // the separations of every case drawn (where its tip is off the
    // surface), a heavy `━` on the time axis as in the single case's charts
    let gaps: Vec<(f64, f64)> = curves
        .iter()
        .filter_map(|c| Some(separations_over(c.contact?, time_span(c.t)?)))
        .flatten()
        .collect();
    let mut marks: Vec<chart_key::Mark> = Vec::new();
    if !gaps.is_empty() {
        marks.push(chart_key::Mark {
            glyph: "━",
            words: &SEPARATED_KEYS,
            ..chart_key::Mark::separated(theme)
        });
    }
    if !beyond.is_empty() {
        marks.push(chart_key::Mark::beyond_motion(theme));
    }
    let placed = place_every(&mut entries, &marks, rect.width, title_w);
    if let Some(l) = placed.bottom_right {
        block = block.title_bottom(l.right_aligned());
    }
    if let Some(l) = placed.top_right {
        block = block.title(l.right_aligned());
    }
    if let Some(l) = placed.bottom_left {
        block = block.title_bottom(l);
    }
    let buckets = (plot.width as usize * 2).max(2);
    let points: Vec<Vec<(f64, f64)>> = curves
        .iter()
        .zip(&shown)
        .map(|(c, r)| decimate(&c.t[r.clone()], &c.data[r.clone()], buckets))
        .collect();
    let cursor = [(tc, bounds[0]), (tc, bounds[1])];
    let mut datasets = vec![Dataset::default()
        .data(&cursor)
        .graph_type(GraphType::Line)
        .marker(Marker::Braille)
        .style(theme.cursor())];
    for (c, pts) in curves.iter().zip(&points) {
        datasets.push(
            Dataset::default()
                .data(pts)
                .graph_type(GraphType::Line)
                .marker(Marker::Braille)
                .style(style(c)),
        );
    }
    draw_chart(buf, rect, block, datasets, span, bounds, theme);
    let axis_y = plot.y + plot.height;
    if axis_y < rect.bottom() {
        mark_separations(buf, plot.x, axis_y, plot.width, &gaps, span, theme);
        mark_beyond_motion(buf, plot.x, axis_y, plot.width, &beyond, span, theme);
    }
    // each curve's marker on it, every few columns, the curves' columns
    // staggered so that no marker hides another
    let n = curves.len();
    let spacing = usize::from(plot.width / 6).clamp(2 * n.max(2), 12);
    for (k, c) in curves.iter().enumerate() {
        let first = spacing / 2 + k * spacing / n.max(1);
        for col in (first..usize::from(plot.width)).step_by(spacing) {
            let t = t0 + (col as f64 + 0.5) / f64::from(plot.width) * (t1 - t0);
            if t > c.t.last().copied().unwrap_or(0.0) {
                break;
            }
            let Some(y) = c.data.get(sample_at(c.t, t)).copied() else {
                continue;
            };
            if !y.is_finite() || plot.height == 0 {
                continue;
            }
            let fy = (bounds[1] - y) / (bounds[1] - bounds[0]) * f64::from(4 * plot.height - 1);
            let row = ((fy.max(0.0) as u16) / 4).min(plot.height - 1);
            if let Some(cell) = buf.cell_mut((plot.x + col as u16, plot.y + row)) {
                cell.set_symbol(c.glyph).set_style(style(c));
            }
        }
    }
}
