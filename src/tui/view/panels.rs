//! The editable panels, drawn from the field table (`params::FIELDS`,
//! filtered by panel): label, value, unit, and a `*` on values the paper does
//! not give. A field being typed shows the entry, and a refused entry its
//! error beneath it. A field another setting makes unused shows, dimmed,
//! what is used instead. The Flexible panel's title is followed by the
//! arm's lowest flexible frequency.

use super::layout::{scroll_offset, PanelArea};
use super::{fit, show_value};
use crate::format::sig3;
use crate::params::{Field, Panel, Value};
use crate::tui::app::{panel_fields, panel_title, App, Mode, PANELS};
use crate::tui::theme::Theme;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Modifier, Style};
use ratatui::symbols::merge::MergeStrategy;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, BorderType, Borders, Widget};

/// The note under the panels for values marked `*`.
const ASSUMED_NOTE: &str = " * assumed, not in the paper ";

/// Draw one panel's border (none for a collapsed one), merged with what is
/// there: panels shown whole share their border lines, and the focused one,
/// drawn last, draws the shared lines of its box.
pub fn frame(app: &App, pa: &PanelArea, theme: &Theme, buf: &mut Buffer) {
    if pa.collapsed {
        return;
    }
    let focused = pa.index == app.ui.panel % PANELS.len();
    Block::default()
        .borders(Borders::ALL)
        .border_type(if focused {
            BorderType::Thick
        } else {
            BorderType::Plain
        })
        .border_style(theme.border(focused))
        .merge_borders(MergeStrategy::Exact)
        .render(pa.rect, buf);
}

/// Draw one panel's title, note and fields (its border is [`frame`]'s);
/// the rows its fields were drawn on (row, index within the panel).
pub fn render(app: &App, pa: &PanelArea, theme: &Theme, buf: &mut Buffer) -> Vec<(u16, usize)> {
    let panel = PANELS[pa.index];
    let focused = pa.index == app.ui.panel % PANELS.len();
    let fields: Vec<&'static Field> = panel_fields(panel).collect();
    if pa.collapsed {
        collapsed(app, pa.rect, panel, &fields, theme, buf);
        return Vec::new();
    }
    let r = pa.rect;
    if r.width < 2 || r.height < 2 {
        return Vec::new();
    }
    // the titles go on the border lines, over whatever border another panel
    // drew there, in this panel's own border style
    let on_border = |text: &str, y: u16, style: Style, buf: &mut Buffer| {
        let text = fit(text, usize::from(r.width - 2));
        let at = Rect::new(r.x + 1, y, text.chars().count() as u16, 1);
        buf.set_style(at, Style::reset().patch(theme.border(focused)));
        Line::styled(text, style).render(at, buf);
    };
    // the Flexible panel's title is followed by the arm's lowest frequency
    // (not a field), its title shortened to `Flexible` where that makes
    // room for it
    let room = usize::from(r.width.saturating_sub(2));
    let (title, frequency) = if panel == Panel::Flexible {
        flexible_title(app, room)
    } else {
        (panel_title(panel).to_string(), None)
    };
    on_border(&format!(" {title} "), r.y, theme.title(focused), buf);
    if let Some((label, value)) = frequency {
        let x = r.x + 1 + title.chars().count() as u16 + 2;
        frequency_title(
            &label,
            &value,
            Rect::new(x, r.y, r.right().saturating_sub(x + 1), 1),
            theme,
            buf,
        );
    }
    // one note for a column of panels, at its foot
    let noted = if pa.joined {
        pa.index + 1 == PANELS.len() && PANELS.iter().any(|p| panel_fields(*p).any(|f| f.assumed))
    } else {
        fields.iter().any(|f| f.assumed)
    };
    if noted {
        on_border(ASSUMED_NOTE, r.bottom() - 1, theme.assumed(), buf);
    }
    let inner = Rect::new(r.x + 1, r.y + 1, r.width - 2, r.height - 2);
    if inner.width < 4 || inner.height == 0 {
        return Vec::new();
    }
    let fields_bottom = inner.bottom();

    let selected = app.ui.field[pa.index].min(fields.len().saturating_sub(1));
    let editor = match &app.ui.mode {
        Mode::Editing(ed) if focused => Some(ed),
        _ => None,
    };
    let w = inner.width as usize;
    let error_lines: Vec<String> = editor
        .and_then(|e| e.error.as_ref())
        .map(|e| wrap(&format!("✗ {e}"), w))
        .unwrap_or_default();
    let visible = usize::from(inner.height)
        .saturating_sub(error_lines.len())
        .max(1);
    let off = scroll_offset(selected, fields.len(), visible);

    // columns sized to this panel's values and units, so that labels keep
    // as much room as they can
    let values: Vec<String> = fields.iter().map(|f| shown(app, f)).collect();
    let unit_w = fields
        .iter()
        .filter(|f| f.unused(&app.doc.params).is_none())
        .map(|f| f.unit.chars().count())
        .max()
        .unwrap_or(0);
    let value_w = fields
        .iter()
        .zip(&values)
        .filter(|(f, _)| !f.unit.is_empty() && f.unused(&app.doc.params).is_none())
        .map(|(_, v)| v.chars().count())
        .max()
        .unwrap_or(4)
        .clamp(4, 10);
    let mut y = inner.y;
    let mut drawn = Vec::new();
    for (i, f) in fields.iter().enumerate().skip(off) {
        if y >= fields_bottom {
            break;
        }
        let unused = f.unused(&app.doc.params).is_some();
        let is_sel = i == selected;
        let row = Rect::new(inner.x, y, inner.width, 1);
        drawn.push((y, i));
        // the right part: the value right-aligned in its column and the unit,
        // or, without a unit, the value right-aligned in both columns
        let right = match editor.filter(|_| is_sel) {
            Some(ed) => {
                // the unit stays beside what is typed
                let unit = if f.unit.is_empty() {
                    String::new()
                } else {
                    format!(" {}", f.unit)
                };
                let room = (w / 2).max(value_w + 1 + unit_w) - unit.chars().count().min(w / 4);
                let n = ed.text.chars().count();
                let shown: String = ed.text.chars().skip((n + 1).saturating_sub(room)).collect();
                // a selected value shows no caret: the next key replaces it
                if ed.replace {
                    format!("{shown}{unit} ")
                } else {
                    format!("{shown}▏{unit}")
                }
            }
            None => {
                let raw = &values[i];
                let len = raw.chars().count();
                // what an unused field shows in its place has no unit
                let unit_less = f.unit.is_empty() || unused;
                if unit_less && len <= value_w {
                    // aligned with the numbers above and below
                    let tail = if unit_w > 0 { unit_w + 1 } else { 0 };
                    format!("{raw:>value_w$}{}", " ".repeat(tail))
                } else if unit_less {
                    // the value whole where the label's last word leaves
                    // it room
                    let least = last_words(f.label, 1).chars().count() + 1 + mark_len(f);
                    let vw = (value_w + 1 + unit_w).max(len.min(w.saturating_sub(least)));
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
        let label = fit_label(f.label, room);
        let pad = " ".repeat(room.saturating_sub(label.chars().count()) + 1);
        let label_style = if unused {
            theme.dim()
        } else if f.assumed {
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
            let (value, unit) = match right.rfind(' ').filter(|_| !f.unit.is_empty() && !unused) {
                Some(k) => (right[..k].to_string(), right[k..].to_string()),
                None => (right, String::new()),
            };
            Line::from(vec![
                Span::styled(label, label_style),
                Span::styled(mark, theme.assumed()),
                Span::raw(pad),
                Span::styled(value, if unused { theme.dim() } else { theme.text() }),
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
                if y >= fields_bottom {
                    break;
                }
                Line::styled(e.clone(), theme.error())
                    .render(Rect::new(inner.x, y, inner.width, 1), buf);
                y += 1;
            }
        }
    }
    drawn
}

/// The room the assumed mark takes after a label.
fn mark_len(f: &Field) -> usize {
    if f.assumed {
        2
    } else {
        0
    }
}

/// The last `n` words of `label`.
fn last_words(label: &str, n: usize) -> String {
    let words: Vec<&str> = label.split(' ').collect();
    words[words.len().saturating_sub(n)..].join(" ")
}

/// A field's label in `room` columns: whole where it fits, else its last
/// words (`Inclination alpha` → `alpha`: the symbol, named in the help
/// and by the key on the status row), cut only where one word is too long.
fn fit_label(label: &str, room: usize) -> String {
    if label.chars().count() <= room {
        return label.to_string();
    }
    let n = label.split(' ').count();
    (1..n)
        .rev()
        .map(|k| last_words(label, k))
        .find(|l| l.chars().count() <= room)
        .unwrap_or_else(|| fit(label, room))
}

/// A field's value as a panel shows it: what is used instead where another
/// setting makes the field unused.
fn shown(app: &App, f: &Field) -> String {
    match f.unused(&app.doc.params) {
        Some(u) => u.shown.to_string(),
        // the exact inverse's automatic window, as the engine chose it
        None if f.key == "flex.preactuation_s" && f.get(&app.doc.params) == Value::Auto => {
            match app.results.solution.summary.exact {
                Some(w) => format!("auto {}", sig3(w.preactuation_s)),
                None => show_value(&f.get(&app.doc.params)),
            }
        }
        None => show_value(&f.get(&app.doc.params)),
    }
}

/// The arm's lowest flexible frequency, in rad/s and, where there is room,
/// Hz: with both joints free, linearised at the start pose, for the hub
/// model in use (docs/model.md §13). A readout, not a field.
fn frequency_text(app: &App, w: usize) -> (String, String) {
    let Some(omega) = app.results.arm_omega1 else {
        return ("ω1 arm".to_string(), "–".to_string());
    };
    let rad = format!("{} rad/s", sig3(omega));
    let both = format!("{rad}  {} Hz", sig3(omega / std::f64::consts::TAU));
    let fits = |label: &str, value: &str| label.chars().count() + 1 + value.chars().count() <= w;
    let (label, value) = [("ω1 whole arm", &both), ("ω1 arm", &both), ("ω1 arm", &rad)]
        .into_iter()
        .find(|(label, value)| fits(label, value))
        .unwrap_or(("ω1", &rad));
    (label.to_string(), value.clone())
}

/// The Flexible panel's title in `room` columns of its top border, and the
/// frequency's label and value after it where they fit whole: `Flexible
/// model · ω1 arm 61.2 rad/s`, or `Flexible · ω1 61.2 rad/s` where that is
/// too long, or the title alone.
fn flexible_title(app: &App, room: usize) -> (String, Option<(String, String)>) {
    let full = panel_title(Panel::Flexible);
    for title in [full, "Flexible"] {
        // ` title ` then `· label value `
        let left = room.saturating_sub(title.chars().count() + 2 + 3);
        let (label, value) = frequency_text(app, left);
        if label.chars().count() + 1 + value.chars().count() <= left {
            return (title.to_string(), Some((label, value)));
        }
    }
    (full.to_string(), None)
}

/// After the Flexible panel's title, on its top border in `row`: `· `,
/// the frequency's label dimmed (it is not a field), its value, a space.
fn frequency_title(label: &str, value: &str, row: Rect, theme: &Theme, buf: &mut Buffer) {
    let (number, units) = value.split_at(value.find(' ').unwrap_or(value.len()));
    let line = Line::from(vec![
        Span::styled(format!("· {label} "), theme.dim()),
        Span::styled(number.to_string(), theme.text()),
        Span::styled(format!("{units} "), theme.dim()),
    ]);
    let at = Rect::new(row.x, row.y, (line.width() as u16).min(row.width), 1);
    buf.set_style(at, Style::reset());
    line.render(at, buf);
}

/// A panel with no room for its fields: one line with its title and values
/// (the Flexible panel's first the arm's lowest frequency).
fn collapsed(
    app: &App,
    rect: Rect,
    panel: Panel,
    fields: &[&Field],
    theme: &Theme,
    buf: &mut Buffer,
) {
    let mut items: Vec<String> = Vec::new();
    if panel == Panel::Flexible {
        if let Some(omega) = app.results.arm_omega1 {
            items.push(format!("ω1 {} rad/s", sig3(omega)));
        }
    }
    items.extend(
        fields
            .iter()
            .map(|f| format!("{} {}", f.short(), shown(app, f))),
    );
    let values = items.join(" · ");
    let w = rect.width as usize;
    let head = format!("▸ {} ", panel_title(panel));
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
