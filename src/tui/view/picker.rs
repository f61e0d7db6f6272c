//! The preset picker: the embedded presets and the `*.toml` files found, with
//! their descriptions. A row shows as much of its description as fits (not
//! repeating a name its label already says); the highlighted entry's whole
//! description, or why it cannot be loaded, is shown wrapped under the list,
//! so that nothing that tells two cases apart is ever cut off.

use super::panels::wrap;
use super::{centered, fit};
use crate::presets::{Entry, Origin};
use crate::tui::app::Picker;
use crate::tui::theme::Theme;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Clear, Widget};

/// True when `name` says no more than `label` (`Fig. 3a` for `fig3a`,
/// `Gentle contact` for `gentle-contact`): letters and digits alike.
fn same_words(name: &str, label: &str) -> bool {
    let key = |s: &str| -> String {
        s.chars()
            .filter(char::is_ascii_alphanumeric)
            .map(|c| c.to_ascii_lowercase())
            .collect()
    };
    key(name) == key(label)
}

/// An entry's text: why it cannot be loaded, or its name (where the label
/// does not already say it) and description.
fn describe(e: &Entry) -> String {
    if let Some(pr) = &e.problem {
        return format!("cannot load: {pr}");
    }
    let kind = match e.origin {
        Origin::Embedded(_) => "",
        Origin::File(_) => "file · ",
    };
    if same_words(&e.name, &e.label) || e.name.is_empty() {
        format!("{kind}{}", e.description)
    } else {
        format!("{kind}{}: {}", e.name, e.description)
    }
}

/// The lines under the list: the last error (after Enter), else the
/// highlighted entry in full, then what is listed.
fn details(p: &Picker, w: usize, theme: &Theme) -> Vec<Line<'static>> {
    let mut out: Vec<Line<'static>> = match (&p.error, p.entries.get(p.selected)) {
        (Some(e), _) => wrap(&format!("✗ {e}"), w)
            .into_iter()
            .map(|l| Line::styled(l, theme.error()))
            .collect(),
        (None, Some(e)) => {
            let style = if e.problem.is_some() {
                theme.error()
            } else {
                theme.text()
            };
            wrap(&format!("{}: {}", e.label, describe(e)), w)
                .into_iter()
                .map(|l| Line::styled(l, style))
                .collect()
        }
        (None, None) => Vec::new(),
    };
    out.push(Line::styled(
        fit(
            &format!(
                "{} presets: embedded, then presets/*.toml and ./*.toml",
                p.entries.len()
            ),
            w,
        ),
        theme.dim(),
    ));
    out
}

/// Draw the picker over `area`.
pub fn render(p: &Picker, area: Rect, theme: &Theme, buf: &mut Buffer) {
    let w = area.width.saturating_sub(8).clamp(40, 100);
    let iw = usize::from(w.saturating_sub(2));
    let mut detail = details(p, iw, theme);
    let max_h = area.height.saturating_sub(2);
    // the list keeps at least three rows where the entries need them; the
    // details what is left (cut, the last line marked, only where even
    // that is short)
    let list_min = p.entries.len().min(3);
    let detail_room = usize::from(max_h.saturating_sub(2)).saturating_sub(list_min);
    if detail.len() > detail_room && detail_room > 0 {
        detail.truncate(detail_room);
        if let Some(last) = detail.last_mut() {
            let text = format!("{last}…");
            *last = Line::styled(fit(&text, iw), last.style);
        }
    }
    let h = (p.entries.len() + detail.len() + 2).min(usize::from(max_h)) as u16;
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
    let detail_h = detail.len().min(usize::from(inner.height) - 1);
    let list_h = usize::from(inner.height) - detail_h;
    let off = super::layout::scroll_offset(p.selected, p.entries.len(), list_h);
    let label_w = p
        .entries
        .iter()
        .map(|e| e.label.chars().count())
        .max()
        .unwrap_or(8)
        .clamp(8, 28);
    for (row, (k, e)) in p
        .entries
        .iter()
        .enumerate()
        .skip(off)
        .take(list_h)
        .enumerate()
    {
        let sel = k == p.selected;
        let line = Line::from(vec![
            Span::raw(if sel { "▶ " } else { "  " }),
            Span::styled(
                format!("{:<label_w$} ", fit(&e.label, label_w)),
                if sel { theme.title(true) } else { theme.text() },
            ),
            Span::styled(
                fit(&describe(e), iw.saturating_sub(label_w + 3)),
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
    let top = inner.y + list_h as u16;
    for (k, l) in detail.into_iter().take(detail_h).enumerate() {
        l.render(Rect::new(inner.x, top + k as u16, inner.width, 1), buf);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tui::app::ColorMode;
    use std::path::PathBuf;

    fn entry(label: &str, name: &str, description: &str) -> Entry {
        Entry {
            label: label.to_string(),
            name: name.to_string(),
            description: description.to_string(),
            origin: Origin::File(PathBuf::from(label)),
            problem: None,
        }
    }

    fn screen(p: &Picker, w: u16, h: u16) -> String {
        let area = Rect::new(0, 0, w, h);
        let mut buf = Buffer::empty(area);
        render(p, area, &Theme::new(ColorMode::None), &mut buf);
        (0..h)
            .map(|y| {
                (0..w)
                    .map(|x| buf[(x, y)].symbol().to_string())
                    .collect::<String>()
            })
            .collect::<Vec<_>>()
            .join("\n")
    }

    #[test]
    fn a_name_the_label_says_is_not_repeated() {
        assert!(same_words("Fig. 3a", "fig3a"));
        assert!(same_words("Gentle contact", "gentle-contact"));
        assert!(!same_words("Fig. 4a (edited)", "mine.toml"));
    }

    #[test]
    fn the_highlighted_description_is_shown_whole_at_80x24() {
        let long = "Paper case: rx = 1.4 m, alpha = 90 deg; edited: surface.alpha_deg = 102.0, surface.rx = 1.45";
        let p = Picker {
            entries: vec![
                entry("a-case-with-a-long-name.toml", "Fig. 4a (edited)", long),
                entry("b.toml", "B", "short"),
            ],
            selected: 0,
            error: None,
        };
        let s = screen(&p, 80, 24);
        // the row is cut, the details under the list are not
        let flat = flat(&s);
        assert!(
            flat.contains("surface.alpha_deg = 102.0, surface.rx = 1.45"),
            "{s}"
        );
    }

    /// The screen's rows joined into one line, without the box's sides.
    fn flat(screen: &str) -> String {
        screen
            .split('\n')
            .map(|l| l.trim_matches(|c| c == '│' || c == ' '))
            .collect::<Vec<_>>()
            .join(" ")
    }

    #[test]
    fn an_entry_that_cannot_be_loaded_says_why_whole() {
        let mut bad = entry("broken.toml", "", "");
        bad.problem = Some("TOML parse error at line 3, column 7: expected `=` after the key `arm.l1`, found a newline".to_string());
        let p = Picker {
            entries: vec![entry("b.toml", "B", "short"), bad],
            selected: 1,
            error: Some("broken.toml cannot be loaded: TOML parse error at line 3, column 7: expected `=` after the key `arm.l1`, found a newline".to_string()),
        };
        let s = screen(&p, 80, 24);
        let flat = flat(&s);
        assert!(flat.contains("found a newline"), "{s}");
        assert!(flat.contains("✗ broken.toml cannot be loaded"), "{s}");
    }
}
