//! The value of every series at the time cursor, with the run's contact
//! intervals and peaks.

use super::panels::wrap;
use crate::report::{intervals_text, sig3};
use crate::tui::app::App;
use crate::tui::theme::Theme;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Paragraph, Widget};

/// Draw the readout in `rect`.
pub fn render(app: &App, rect: Rect, theme: &Theme, buf: &mut Buffer) {
    let s = &app.solution.series;
    let i = app.cursor_index();
    let block = Block::default()
        .borders(Borders::ALL)
        .border_style(theme.dim())
        .title(Span::styled(" At the cursor ", theme.title(false)));
    if s.is_empty() {
        block.render(rect, buf);
        return;
    }
    let v = |c: &[f64]| sig3(c.get(i).copied().unwrap_or(0.0));
    let key = theme.dim();
    let pair = |a: &str, av: String, au: &str, b: &str, bv: String, bu: &str| {
        Line::from(vec![
            Span::styled(format!("{a:<6}"), key),
            Span::raw(format!("{av:>7} ")),
            Span::styled(format!("{au:<4}"), key),
            Span::styled(format!("{b:<5}"), key),
            Span::raw(format!("{bv:>7} ")),
            Span::styled(bu.to_string(), key),
        ])
    };
    let contact = s.contact.get(i).copied().unwrap_or(false);
    let mut lines = vec![
        Line::from(vec![
            Span::styled(format!("{:<6}", "t"), key),
            Span::raw(format!("{:>8.4} s  ", s.t.get(i).copied().unwrap_or(0.0))),
            if contact {
                Span::styled("in contact", theme.ok())
            } else {
                Span::styled("separated", theme.band())
            },
        ]),
        pair("θ1", v(&s.theta1), "rad", "θ2", v(&s.theta2), "rad"),
        pair("tip x", v(&s.tip_x), "m", "y", v(&s.tip_y), "m"),
        pair("gap", v(&s.gap), "m", "F_n", v(&s.force_n), "N"),
        pair("F x", v(&s.force_x), "N", "y", v(&s.force_y), "N"),
        pair(
            "τ1 rig",
            v(&s.tau1_rigid),
            "N·m",
            "flex",
            v(&s.tau1_flex),
            "N·m",
        ),
        pair(
            "τ2 rig",
            v(&s.tau2_rigid),
            "N·m",
            "flex",
            v(&s.tau2_flex),
            "N·m",
        ),
        pair("w_max", v(&s.w_max), "m", "w_mid", v(&s.w_mid), "m"),
    ];
    let sm = &app.solution.summary;
    let inner_w = rect.width.saturating_sub(2) as usize;
    for (k, l) in wrap(&format!("contact: {}", intervals_text(sm)), inner_w)
        .into_iter()
        .enumerate()
    {
        lines.push(Line::styled(if k == 0 { l } else { format!("  {l}") }, key));
    }
    lines.push(Line::styled(
        format!(
            "peak F {} N τ1 {} τ2 {} N·m",
            sig3(sm.peak_force.value),
            sig3(sm.peak_tau1_flex.value),
            sig3(sm.peak_tau2_flex.value)
        ),
        key,
    ));
    Paragraph::new(lines).block(block).render(rect, buf);
}
