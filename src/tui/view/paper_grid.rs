//! The paper's grid: all twelve cases (rows rx = 1.3, 1.4, 1.5 m, columns
//! alpha = 90…120°) as small multiples, each with its contact force (upper
//! half) and τ2 flexible (lower half) on axes shared across the whole grid,
//! the separation intervals as a heavy `━` on its bottom border (its time
//! axis), and the validity verdict in its title. The case being edited, if
//! it is one of the twelve, has a double border. With the exact inverse
//! the time axes cover the series' span, from −T_pre, and the stretches
//! before and after the motion are a dashed `┄` on a plain bottom border.

use super::charts::{mark_beyond_motion, mark_separations, BEYOND_GLYPH};
use super::compare::{computing, shown};
use super::{fit, scale_value};
use crate::engine::outputs::{output, Output};
use crate::engine::summary::{beyond_motion, separations_over, time_span};
use crate::engine::{Solution, Verdict};
use crate::figure::{decimate, y_bounds};
use crate::format::short;
use crate::presets::{PAPER_ALPHAS, PAPER_RX};
use crate::tui::app::{Answer, App, Work};
use crate::tui::theme::Theme;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::{
    Axis, Block, BorderType, Borders, Chart, Dataset, GraphType, Paragraph, Widget,
};

/// Columns of the row labels (`1.3 m`).
const LABEL_W: u16 = 6;
/// Most rows of the key above the grid.
const KEY_ROWS: usize = 3;

/// Draw the paper's grid of `app` in `rect`.
pub fn render(app: &App, rect: Rect, theme: &Theme, buf: &mut Buffer) {
    let w = usize::from(rect.width);
    let (held, note) = shown(app, w);
    let held = held.and_then(|h| match (&h.work, &h.answer) {
        (Work::Cases(params), Answer::Cases(runs)) => Some((params, runs)),
        _ => None,
    });
    let Some((params, runs)) = held else {
        let title = fit(" The paper's grid: rx × alpha, the rest as edited", w);
        Line::styled(title, theme.text()).render(Rect::new(rect.x, rect.y, rect.width, 1), buf);
        let body = Rect::new(
            rect.x,
            rect.y + 1,
            rect.width,
            rect.height.saturating_sub(1),
        );
        computing(app, body, theme, buf);
        return;
    };
    let (Some(force), Some(tau2)) = (output("force_n"), output("tau2_flex")) else {
        return;
    };
    let solved: Vec<&Solution> = runs.iter().filter_map(|r| r.as_ref().ok()).collect();
    let f_bounds = y_bounds(solved.iter().map(|s| force.slice(&s.series)), true);
    let t_bounds = y_bounds(solved.iter().map(|s| tau2.slice(&s.series)), false);
    let spans = solved.iter().filter_map(|s| time_span(&s.series.t));
    let span = [
        spans.clone().map(|s| s[0]).fold(0.0, f64::min),
        spans.map(|s| s[1]).fold(1e-12, f64::max),
    ];
    let beyond = runs.iter().zip(params.iter()).any(|(r, p)| {
        r.as_ref().is_ok_and(|s| {
            time_span(&s.series.t)
                .is_some_and(|sp| !beyond_motion(sp, p.trajectory.duration).is_empty())
        })
    });
    // the key: what each half shows, on the scales every case shares
    let range = |half: &str, o: &Output, [lo, hi]: [f64; 2]| {
        format!(
            "{half} {} {}–{} {}",
            o.label,
            scale_value(lo),
            scale_value(hi),
            o.unit
        )
    };
    let time = if span[0] < 0.0 {
        format!("time {}–{} s", short(span[0]), short(span[1]))
    } else {
        format!("time 0–{} s", short(span[1]))
    };
    let mut items = vec![
        range(" upper", force, f_bounds),
        range("lower", tau2, t_bounds),
        time,
        "━ separated".to_string(),
    ];
    if beyond {
        items.push(format!("{BEYOND_GLYPH} before/after the motion"));
    }
    // the double border's key where a cell has it
    let edited_is_a_cell = params.iter().any(|p| {
        p.surface.rx == app.doc.params.surface.rx
            && p.surface.alpha_deg == app.doc.params.surface.alpha_deg
    });
    items.push(if edited_is_a_cell {
        "═ the edited case".to_string()
    } else {
        "the edited rx, alpha is none of the twelve".to_string()
    });
    let mut key = super::readout::wrap_items(&items, " · ", w.saturating_sub(1), KEY_ROWS);
    let computing = note.is_some();
    key.splice(0..0, note);
    let key_rows = key.len() as u16;
    for (k, l) in key.iter().enumerate() {
        let style = if computing && k == 0 {
            theme.warn()
        } else {
            theme.text()
        };
        Line::styled(l.clone(), style)
            .render(Rect::new(rect.x, rect.y + k as u16, rect.width, 1), buf);
    }
    // the column labels, then 3 rows of 4 cells
    let top = rect.y + key_rows + 1;
    let cells_h = rect.bottom().saturating_sub(top);
    let cells_w = rect.width.saturating_sub(LABEL_W);
    let (cw, ch) = (cells_w / 4, cells_h / 3);
    if cw < 6 || ch < 4 {
        return;
    }
    let x0 = rect.x + LABEL_W;
    Line::styled(
        format!("{:>w$}", "rx ↓", w = usize::from(LABEL_W - 1)),
        theme.dim(),
    )
    .render(Rect::new(rect.x, top - 1, LABEL_W, 1), buf);
    for (c, alpha) in PAPER_ALPHAS.iter().enumerate() {
        let label = if c == 0 {
            format!("alpha {alpha}°")
        } else {
            format!("{alpha}°")
        };
        Line::styled(label, theme.title(false))
            .centered()
            .render(Rect::new(x0 + c as u16 * cw, top - 1, cw, 1), buf);
    }
    for (r, rx) in PAPER_RX.iter().enumerate() {
        let y = top + r as u16 * ch;
        Line::styled(
            format!("{:>5}", format!("{} m", short(*rx))),
            theme.title(false),
        )
        .render(Rect::new(rect.x, y + ch / 2, LABEL_W, 1), buf);
        for c in 0..PAPER_ALPHAS.len() {
            let k = r * PAPER_ALPHAS.len() + c;
            let cell = Rect::new(x0 + c as u16 * cw, y, cw, ch);
            let edited = params.get(k).is_some_and(|p| {
                p.surface.rx == app.doc.params.surface.rx
                    && p.surface.alpha_deg == app.doc.params.surface.alpha_deg
            });
            let run = runs.get(k).map(|r| r.as_ref());
            let case = Case {
                run,
                flex: params.get(k).is_some_and(|p| p.flex.enabled),
                edited,
                motion_s: params.get(k).map_or(0.0, |p| p.trajectory.duration),
            };
            draw_cell(&case, [f_bounds, t_bounds], span, cell, theme, buf);
        }
    }
}

/// One cell: a case's run (or why it has none), whether its flexible link
/// is on, and whether it is the case being edited.
struct Case<'a> {
    run: Option<Result<&'a Solution, &'a crate::engine::SolveError>>,
    flex: bool,
    edited: bool,
    /// The duration T of its motion, s.
    motion_s: f64,
}

/// The verdict in a cell's title, the longest form that fits `room` cells.
fn verdict(case: &Case<'_>, room: usize, theme: &Theme) -> Span<'static> {
    let (forms, style): (&[&str], Style) = match case.run {
        Some(Ok(_)) if !case.flex => (&[" rigid ", " rig ", "r"], theme.dim()),
        Some(Ok(s)) if s.summary.flex_valid => (&[" valid ", " ✓ ", "✓"], theme.ok()),
        Some(Ok(s)) if s.summary.verdict == Verdict::NotConverged => {
            (&[" not converged ", " ⚠ N ", " ⚠ ", "⚠"], theme.warn())
        }
        Some(Ok(s)) if s.summary.verdict == Verdict::ExceedsRigid => {
            (&[" exceeds rigid ", " ⚠ > ", " ⚠ ", "⚠"], theme.warn())
        }
        Some(Ok(_)) => (&[" outside ", " ⚠ out ", " ⚠ ", "⚠"], theme.warn()),
        _ => (&[" no run ", " ✗ ", "✗"], theme.error()),
    };
    let text = forms
        .iter()
        .find(|f| f.chars().count() <= room)
        .copied()
        .unwrap_or("");
    Span::styled(text, style)
}

fn draw_cell(
    case: &Case<'_>,
    [f_bounds, t_bounds]: [[f64; 2]; 2],
    span: [f64; 2],
    cell: Rect,
    theme: &Theme,
    buf: &mut Buffer,
) {
    let room = usize::from(cell.width.saturating_sub(2));
    let block = Block::default()
        .borders(Borders::ALL)
        .border_type(if case.edited {
            BorderType::Double
        } else {
            BorderType::Plain
        })
        .border_style(if case.edited {
            theme.border(true)
        } else {
            theme.dim()
        })
        .title(verdict(case, room, theme));
    let inner = block.inner(cell);
    block.render(cell, buf);
    let sol = match case.run {
        Some(Ok(s)) => s,
        Some(Err(e)) => {
            Paragraph::new(fit(&e.to_string(), usize::from(inner.width)))
                .style(theme.error())
                .render(inner, buf);
            return;
        }
        None => return,
    };
    let (Some(force), Some(tau2)) = (output("force_n"), output("tau2_flex")) else {
        return;
    };
    let upper = inner.height.div_ceil(2);
    let halves = [
        (
            Rect::new(inner.x, inner.y, inner.width, upper),
            force,
            f_bounds,
            theme.force(),
        ),
        (
            Rect::new(inner.x, inner.y + upper, inner.width, inner.height - upper),
            tau2,
            t_bounds,
            theme.flex(),
        ),
    ];
    let s = &sol.series;
    for (r, o, bounds, style) in halves {
        let points = decimate(&s.t, o.slice(s), usize::from(r.width) * 2);
        Chart::new(vec![Dataset::default()
            .data(&points)
            .graph_type(GraphType::Line)
            .marker(Marker::Braille)
            .style(style)])
        .x_axis(Axis::default().bounds(span))
        .y_axis(Axis::default().bounds(bounds))
        .legend_position(None)
        .render(r, buf);
    }
    // the separation intervals on the bottom border, the cell's time axis
    let own = time_span(&s.t).unwrap_or(span);
    let gaps = separations_over(&sol.summary.contact_intervals, own);
    let axis = cell.bottom() - 1;
    mark_separations(buf, inner.x, axis, inner.width, &gaps, span, theme);
    let beyond = beyond_motion(own, case.motion_s);
    mark_beyond_motion(buf, inner.x, axis, inner.width, &beyond, span, theme);
}
