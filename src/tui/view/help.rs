//! The help overlay: every key, from the key table the main screen's keys
//! are read with ([`crate::tui::keys::KEYS`]).

use super::centered;
use crate::tui::keys::KEYS;
use crate::tui::theme::Theme;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Clear, Paragraph, Widget};

/// The notes under the keys, one line each (at most 78 columns: the help
/// is as wide as an 80-column terminal).
const NOTES: [&str; 7] = [
    "In an entry: type, Backspace, Ctrl-U clears, Enter accepts, Esc cancels.",
    "Charts: a ▄ band and a heavy ━ axis mark where the tip is off the surface;",
    "the vertical line is the time cursor; the borders give each value at it.",
    "Compare views (c): the panels still edit, and every case shown is recomputed.",
    "Heat map (g): ← → ↑ ↓ or h l k j move the cell cursor, Tab / Shift-Tab change",
    "the figure, Enter loads the cell's rx and alpha (u undoes), g or Esc go back.",
    "* marks values the paper does not give (assumed). Esc, ? or q closes this help.",
];

/// The lines of the help text.
pub fn lines(theme: &Theme) -> Vec<Line<'static>> {
    let mut out = vec![Line::styled(
        "flexarm workbench: edit the parameters on the left; every change recomputes.",
        theme.text(),
    )];
    out.push(Line::raw(""));
    for k in KEYS {
        out.push(Line::from(vec![
            Span::styled(format!("  {:<20}", k.keys), theme.key()),
            Span::raw(k.help),
        ]));
    }
    out.push(Line::raw(""));
    out.extend(NOTES.iter().map(|n| Line::styled(*n, theme.dim())));
    out
}

/// Draw the overlay over `area`, scrolled by `scroll` lines.
/// How far the help can scroll in a terminal `rows` high.
pub fn max_scroll(rows: u16) -> u16 {
    let len = lines(&Theme::new(crate::tui::app::ColorMode::None)).len() as u16 + 2;
    len.saturating_sub(rows)
}

/// Draw the help overlay scrolled by `scroll` lines.
pub fn render(scroll: u16, area: Rect, theme: &Theme, buf: &mut Buffer) {
    let text = lines(theme);
    let w = text.iter().map(Line::width).max().unwrap_or(40) as u16 + 4;
    let r = centered(area, w, text.len() as u16 + 2);
    let max_scroll = (text.len() as u16 + 2).saturating_sub(r.height);
    Clear.render(r, buf);
    let mut block = Block::default()
        .borders(Borders::ALL)
        .border_style(theme.border(true))
        .title(Span::styled(
            " Keys (Esc, ? or q closes) ",
            theme.title(true),
        ));
    if max_scroll > 0 {
        let more = if scroll < max_scroll {
            " ↓ more: j / PageDown "
        } else {
            " ↑ k / PageUp "
        };
        block = block.title_bottom(Line::styled(more, theme.key()).right_aligned());
    }
    Paragraph::new(text)
        .scroll((scroll.min(max_scroll), 0))
        .block(block)
        .render(r, buf);
}
