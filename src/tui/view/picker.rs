//! The preset picker: the embedded presets and the `*.toml` files found, with
//! their descriptions.

use super::{centered, fit};
use crate::presets::Origin;
use crate::tui::app::Picker;
use crate::tui::theme::Theme;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Clear, Widget};

/// Draw the picker over `area`.
pub fn render(p: &Picker, area: Rect, theme: &Theme, buf: &mut Buffer) {
    let w = area.width.saturating_sub(8).clamp(40, 100);
    let h = (p.entries.len() as u16 + 5).min(area.height.saturating_sub(2));
    let r = centered(area, w, h);
    Clear.render(r, buf);
    let block = Block::default()
        .borders(Borders::ALL)
        .border_style(theme.border(true))
        .title(Span::styled(" Load a preset ", theme.title(true)))
        .title_bottom(Line::styled(
            " ↑↓ choose · Enter load · Esc close ",
            theme.dim(),
        ));
    let inner = block.inner(r);
    block.render(r, buf);
    if inner.height < 2 {
        return;
    }
    let list_h = inner.height.saturating_sub(1) as usize;
    let off = super::layout::scroll_offset(p.selected, p.entries.len(), list_h);
    let label_w = p
        .entries
        .iter()
        .map(|e| e.label.chars().count())
        .max()
        .unwrap_or(8)
        .clamp(8, 28);
    let iw = inner.width as usize;
    for (row, (k, e)) in p
        .entries
        .iter()
        .enumerate()
        .skip(off)
        .take(list_h)
        .enumerate()
    {
        let sel = k == p.selected;
        let kind = match e.origin {
            Origin::Embedded(_) => "",
            Origin::File(_) => "file ",
        };
        let desc = match &e.problem {
            Some(pr) => format!("(cannot load: {pr})"),
            None => format!("{kind}{}: {}", e.name, e.description),
        };
        let line = Line::from(vec![
            Span::raw(if sel { "▶ " } else { "  " }),
            Span::styled(
                format!("{:<label_w$} ", fit(&e.label, label_w)),
                if sel { theme.title(true) } else { theme.text() },
            ),
            Span::styled(
                fit(&desc, iw.saturating_sub(label_w + 3)),
                if e.problem.is_some() {
                    theme.error()
                } else {
                    theme.dim()
                },
            ),
        ])
        .style(if sel {
            theme.selected(true)
        } else {
            Style::new()
        });
        line.render(
            Rect::new(inner.x, inner.y + row as u16, inner.width, 1),
            buf,
        );
    }
    let foot = Rect::new(inner.x, inner.bottom() - 1, inner.width, 1);
    match &p.error {
        Some(e) => Line::styled(fit(&format!("✗ {e}"), iw), theme.error()).render(foot, buf),
        None => Line::styled(
            fit(
                &format!(
                    "{} presets: embedded, then presets/*.toml and ./*.toml",
                    p.entries.len()
                ),
                iw,
            ),
            theme.dim(),
        )
        .render(foot, buf),
    }
}
