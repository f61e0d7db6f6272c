//! The editable panels, drawn from the field table (`params::FIELDS`,
//! filtered by panel): label, value, unit, and a `*` on values the paper does
//! not give. A field being typed shows the entry, and a refused entry its
//! error beneath it.

use super::layout::{scroll_offset, PanelArea};
use super::{fit, show_value};
use crate::params::Field;
use crate::tui::app::{panel_fields, panel_title, App, Mode, PANELS};
use crate::tui::theme::Theme;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, BorderType, Borders, Widget};

/// Draw one panel.
pub fn render(app: &App, pa: &PanelArea, theme: &Theme, buf: &mut Buffer) {
    let panel = PANELS[pa.index];
    let focused = pa.index == app.panel % PANELS.len();
    let fields: Vec<&'static Field> = panel_fields(panel).collect();
    if pa.collapsed {
        collapsed(app, pa.rect, panel_title(panel), &fields, theme, buf);
        return;
    }
    let any_assumed = fields.iter().any(|f| f.assumed);
    let mut block = Block::default()
        .borders(Borders::ALL)
        .border_type(if focused {
            BorderType::Thick
        } else {
            BorderType::Plain
        })
        .border_style(theme.border(focused))
        .title(Span::styled(
            format!(" {} ", panel_title(panel)),
            theme.title(focused),
        ));
    if any_assumed {
        block = block.title_bottom(Line::styled(
            " * assumed, not in the paper ",
            theme.assumed(),
        ));
    }
    let inner = block.inner(pa.rect);
    block.render(pa.rect, buf);
    if inner.width < 4 || inner.height == 0 {
        return;
    }

    let selected = app.field[pa.index].min(fields.len().saturating_sub(1));
    let editor = match &app.mode {
        Mode::Editing(ed) if focused => Some(ed),
        _ => None,
    };
    let w = inner.width as usize;
    let error_lines: Vec<String> = editor
        .and_then(|e| e.error.as_ref())
        .map(|e| wrap(&format!("✗ {e}"), w))
        .unwrap_or_default();
    let visible = (inner.height as usize)
        .saturating_sub(error_lines.len())
        .max(1);
    let off = scroll_offset(selected, fields.len(), visible);

    // columns sized to this panel's values and units, so that labels keep
    // as much room as they can
    let values: Vec<String> = fields
        .iter()
        .map(|f| show_value(&f.get(&app.params)))
        .collect();
    let unit_w = fields
        .iter()
        .map(|f| f.unit.chars().count())
        .max()
        .unwrap_or(0);
    let value_w = fields
        .iter()
        .zip(&values)
        .filter(|(f, _)| !f.unit.is_empty())
        .map(|(_, v)| v.chars().count())
        .max()
        .unwrap_or(4)
        .clamp(4, 10);
    let mut y = inner.y;
    for (i, f) in fields.iter().enumerate().skip(off) {
        if y >= inner.bottom() {
            break;
        }
        let is_sel = i == selected;
        let row = Rect::new(inner.x, y, inner.width, 1);
        // the right part: the value right-aligned in its column and the unit,
        // or, without a unit, the value right-aligned in both columns
        let right = match editor.filter(|_| is_sel) {
            Some(ed) => {
                let room = (w / 2).max(value_w + 1 + unit_w);
                let n = ed.text.chars().count();
                let shown: String = ed.text.chars().skip((n + 1).saturating_sub(room)).collect();
                // a selected value shows no caret: the next key replaces it
                if ed.replace {
                    format!("{shown} ")
                } else {
                    format!("{shown}▏")
                }
            }
            None => {
                let raw = &values[i];
                let len = raw.chars().count();
                if f.unit.is_empty() && len <= value_w {
                    // aligned with the numbers above and below
                    let tail = if unit_w > 0 { unit_w + 1 } else { 0 };
                    format!("{raw:>value_w$}{}", " ".repeat(tail))
                } else if f.unit.is_empty() {
                    let vw = (value_w + 1 + unit_w).max(len.min(w / 2));
                    format!("{:>vw$}", fit(raw, vw))
                } else {
                    format!(
                        "{:>value_w$} {:<unit_w$}",
                        fit(raw, value_w),
                        fit(f.unit, unit_w)
                    )
                }
            }
        };
        let mark = if f.assumed { " *" } else { "" };
        let room = w.saturating_sub(right.chars().count() + 1 + mark.len());
        let label = fit(f.label, room);
        let pad = " ".repeat(room.saturating_sub(label.chars().count()) + 1);
        let label_style = if f.assumed {
            theme.assumed()
        } else {
            theme.text()
        };
        let line = if editor.is_some() && is_sel {
            Line::from(vec![
                Span::styled(label, label_style),
                Span::styled(mark, theme.assumed()),
                Span::raw(pad),
                Span::styled(
                    right,
                    if editor.is_some_and(|e| e.replace) {
                        theme.input().add_modifier(Modifier::REVERSED)
                    } else {
                        theme.input()
                    },
                ),
            ])
        } else {
            let (value, unit) = match right.rfind(' ').filter(|_| !f.unit.is_empty()) {
                Some(k) => (right[..k].to_string(), right[k..].to_string()),
                None => (right, String::new()),
            };
            Line::from(vec![
                Span::styled(label, label_style),
                Span::styled(mark, theme.assumed()),
                Span::raw(pad),
                Span::raw(value),
                Span::styled(unit, theme.dim()),
            ])
            .style(if is_sel {
                theme.selected(focused)
            } else {
                Style::new()
            })
        };
        line.render(row, buf);
        y += 1;
        if is_sel && editor.is_some() {
            for e in &error_lines {
                if y >= inner.bottom() {
                    break;
                }
                Line::styled(e.clone(), theme.error())
                    .render(Rect::new(inner.x, y, inner.width, 1), buf);
                y += 1;
            }
        }
    }
}

/// A panel with no room for its fields: one line with its title and values.
fn collapsed(
    app: &App,
    rect: Rect,
    title: &str,
    fields: &[&Field],
    theme: &Theme,
    buf: &mut Buffer,
) {
    let values = fields
        .iter()
        .map(|f| format!("{} {}", f.short(), show_value(&f.get(&app.params))))
        .collect::<Vec<_>>()
        .join(" · ");
    let w = rect.width as usize;
    let head = format!("▸ {title} ");
    let rest = fit(&values, w.saturating_sub(head.chars().count()));
    Line::from(vec![
        Span::styled(head, theme.title(false)),
        Span::styled(rest, theme.dim()),
    ])
    .render(rect, buf);
}

/// Break `s` into lines of at most `w` characters, at spaces where possible.
pub fn wrap(s: &str, w: usize) -> Vec<String> {
    let w = w.max(1);
    let mut lines = Vec::new();
    let mut cur = String::new();
    for word in s.split(' ') {
        let wl = word.chars().count();
        let cl = cur.chars().count();
        if cl > 0 && cl + 1 + wl > w {
            lines.push(std::mem::take(&mut cur));
        }
        if !cur.is_empty() {
            cur.push(' ');
        }
        cur.push_str(word);
        while cur.chars().count() > w {
            let head: String = cur.chars().take(w).collect();
            cur = cur.chars().skip(w).collect();
            lines.push(head);
        }
    }
    if !cur.is_empty() {
        lines.push(cur);
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::wrap;

    #[test]
    fn wraps_at_spaces() {
        assert_eq!(wrap("ab cd ef", 5), vec!["ab cd", "ef"]);
        assert_eq!(wrap("abcdefgh", 3), vec!["abc", "def", "gh"]);
    }
}
