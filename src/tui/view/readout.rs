//! The value of every series at the time cursor, with the run's contact
//! intervals and peaks.

use super::panels::wrap;
use crate::engine::outputs::{output, Output};
use crate::report::{intervals_text, sig3};
use crate::tui::app::App;
use crate::tui::theme::Theme;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Paragraph, Widget};

/// The output series shown at the cursor, two a line (keys of the output
/// table; the second's label is short where it repeats the first's).
const READOUT_PAIRS: [(&str, &str); 7] = [
    ("theta1", "theta2"),
    ("tip_x", "tip_y"),
    ("gap", "force_n"),
    ("force_x", "force_y"),
    ("tau1_rigid", "tau1_flex"),
    ("tau2_rigid", "tau2_flex"),
    ("w_max", "w_mid"),
];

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
    let key = theme.dim();
    // two output series a line, their labels, values and units from the
    // output table
    let pair = |a: &str, b: &str| {
        let (Some(a), Some(b)) = (output(a), output(b)) else {
            return Line::default();
        };
        let value = |o: &Output| sig3(o.at(&app.solution, i));
        // "tip y" after "tip x" reads as "y"
        let first_word = a.label.split(' ').next().unwrap_or("");
        let b_label = b
            .label
            .strip_prefix(first_word)
            .and_then(|rest| rest.strip_prefix(' '))
            .unwrap_or(b.label);
        Line::from(vec![
            Span::styled(format!("{:<6}", a.label), key),
            Span::raw(format!("{:>7} ", value(a))),
            Span::styled(format!("{:<4}", a.unit), key),
            Span::styled(format!("{b_label:<5}"), key),
            Span::raw(format!("{:>7} ", value(b))),
            Span::styled(b.unit.to_string(), key),
        ])
    };
    let contact = s.contact.get(i).copied().unwrap_or(false);
    // a gap of exactly 0 (rx = 1.3 m at t = 0) is neither: it touches
    let touching = !contact && s.gap.get(i).is_some_and(|&g| g == 0.0);
    let mut lines = vec![Line::from(vec![
        Span::styled(format!("{:<6}", "t"), key),
        Span::raw(format!("{:>8.4} s  ", s.t.get(i).copied().unwrap_or(0.0))),
        if contact {
            Span::styled("in contact", theme.ok())
        } else if touching {
            Span::styled("touching (F = 0)", theme.ok())
        } else {
            Span::styled("separated", theme.band())
        },
    ])];
    lines.extend(READOUT_PAIRS.iter().map(|(a, b)| pair(a, b)));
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
