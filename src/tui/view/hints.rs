//! The hint row (the status bar's second row), as htop and lazygit keep
//! one: the keys of what has the keyboard now. In the main screen, the
//! focused field (its key, help and the values it takes, the range never
//! cut) with the focused panel's keys; while typing, the field's range and
//! the entry's keys; in a dialog, the dialog's keys. Keys are listed whole,
//! as many as fit, the most needed first.

use super::fit;
use crate::params::Kind;
use crate::tui::app::{App, Confirm, Mode, View};
use crate::tui::theme::Theme;
use ratatui::text::{Line, Span};

/// A key and what it does, with its priority (0 is shown first where room
/// is short; the row lists them in the order given).
type KeyHint = (u8, &'static str, String);

fn hint(priority: u8, key: &'static str, action: impl Into<String>) -> KeyHint {
    (priority, key, action.into())
}

/// The keys of the current mode, in the order they are listed.
fn mode_keys(app: &App) -> Vec<KeyHint> {
    match &app.mode {
        Mode::Normal if app.views.view == View::HeatMap => vec![
            hint(2, "←→↑↓ hjkl", "move"),
            hint(3, "Enter", "load cell"),
            hint(4, "g/Esc", "back"),
            hint(5, "Tab", "figure"),
            hint(6, "c", "compare"),
            hint(7, "u", "undo"),
            hint(0, "?", "help"),
            hint(1, "q", "quit"),
        ],
        Mode::Normal => {
            let f = app.focused_field();
            let choice = matches!(f.kind, Kind::Choice(_) | Kind::Bool);
            let mut keys = vec![
                hint(6, "Tab", "panel"),
                hint(7, "j/k", "field"),
                hint(3, "h/l", if choice { "choose" } else { "step" }),
            ];
            if !choice {
                keys.push(hint(4, "Enter", "type"));
            }
            keys.extend([
                hint(5, "u", "undo"),
                hint(8, "p", "presets"),
                hint(9, "s", "save"),
            ]);
            if app.recovered.is_some() {
                keys.push(hint(2, "R", "load kept edits"));
            }
            if app.views.view == View::Single {
                keys.extend([hint(10, "c", "compare"), hint(11, "g", "heat map")]);
            } else if app.views.view == View::Forward {
                // the forward check: its own keys before the panel's
                keys.splice(0..0, [hint(2, "v/Esc", "back"), hint(3, "x", "SVG")]);
            } else {
                // a compare view: its own keys before the panel's
                keys.splice(0..0, [hint(2, "c", "view"), hint(3, "Esc", "back")]);
            }
            keys.extend([hint(0, "?", "help"), hint(1, "q", "quit")]);
            keys
        }
        Mode::Editing(ed) if ed.replace => vec![
            hint(2, "typing", "replaces it"),
            hint(3, "← →", "edit it"),
            hint(0, "Enter", "accepts"),
            hint(1, "Esc", "cancels"),
            hint(4, "Ctrl-U", "clears"),
        ],
        Mode::Editing(_) => vec![
            hint(0, "Enter", "accepts"),
            hint(1, "Esc", "cancels"),
            hint(2, "Backspace", "deletes"),
            hint(3, "Ctrl-U", "clears"),
        ],
        Mode::Prompt(_) => vec![
            hint(0, "Enter", "writes"),
            hint(1, "Esc", "cancels"),
            hint(2, "Ctrl-U", "clears"),
            hint(3, "Backspace", "deletes"),
        ],
        Mode::Confirm(Confirm::Quit) => vec![
            hint(0, "y", "quit, losing the edits"),
            hint(1, "n or Esc", "stay"),
            hint(2, "Ctrl-C", "quit without saving"),
        ],
        Mode::Confirm(Confirm::Overwrite { .. }) => vec![
            hint(0, "y", "overwrite the file"),
            hint(1, "n or Esc", "write nothing"),
        ],
        Mode::Confirm(Confirm::Discard(e)) => vec![
            hint(0, "y", format!("load {}", e.label)),
            hint(1, "n or Esc", "keep the edits"),
        ],
        Mode::Picker(_) => vec![
            hint(0, "↑↓", "choose"),
            hint(1, "Enter", "load"),
            hint(2, "Esc", "close"),
            hint(3, "PgUp PgDn", "page"),
            hint(4, "Home End", "first, last"),
        ],
        Mode::Help(_) => {
            let mut keys = Vec::new();
            if super::help::max_scroll(app.size.1) > 0 {
                keys.push(hint(0, "↑↓ j k", "scroll"));
                keys.push(hint(2, "PgUp PgDn", "page"));
            }
            keys.push(hint(1, "any other key", "closes the help"));
            keys
        }
    }
}

/// What the row says before the keys, if anything: the focused field in
/// the main screen, the field being typed, the path prompt's purpose. In
/// three parts: the text that may be cut, how much of it must stay, and
/// the text that is never cut (a field's range).
struct Context {
    cut: String,
    min_cut: usize,
    kept: String,
}

fn context(app: &App) -> Option<Context> {
    match &app.mode {
        // the heat map has the keys, not the panels
        Mode::Normal if app.views.view == View::HeatMap => None,
        Mode::Normal => {
            let f = app.focused_field();
            let assumed = if f.assumed { " · assumed" } else { "" };
            // a field another setting makes unused says so in place of its help
            let help = f.unused(&app.params).map_or(f.help, |u| u.reason);
            let cut = format!(" {}: {help}{assumed}", f.key);
            // the key and a few words of the help (in a compare view, whose
            // own keys come first, the key alone)
            let words = if app.views.view == View::Single {
                10
            } else {
                1
            };
            Some(Context {
                min_cut: cut.chars().count().min(f.key.chars().count() + words),
                cut,
                kept: format!(" · {}", f.allowed()),
            })
        }
        Mode::Editing(ed) => crate::params::FIELDS.get(ed.field).map(|f| Context {
            cut: format!(" {}", f.key),
            min_cut: f.key.chars().count() + 1,
            kept: format!(" · {}", f.allowed()),
        }),
        Mode::Prompt(_) => Some(Context {
            cut: " typing a file name:".to_string(),
            min_cut: 20,
            kept: String::new(),
        }),
        _ => None,
    }
}

/// The keys that fit in `room` columns (two spaces before them, ` · `
/// between them), in their order: the most needed first, up to the first
/// that does not fit (a less needed key never takes the place of a more
/// needed one).
fn fitting(keys: &[KeyHint], room: usize) -> Vec<&KeyHint> {
    let width = |k: &KeyHint| k.1.chars().count() + 1 + k.2.chars().count();
    let mut order: Vec<&KeyHint> = keys.iter().collect();
    order.sort_by_key(|k| k.0);
    let mut chosen: Vec<&KeyHint> = Vec::new();
    let mut used = 2;
    for k in order {
        let w = width(k) + if chosen.is_empty() { 0 } else { 3 };
        if used + w > room {
            break;
        }
        used += w;
        chosen.push(k);
    }
    keys.iter()
        .filter(|k| chosen.iter().any(|c| std::ptr::eq(*c, *k)))
        .collect()
}

fn keys_spans(keys: &[&KeyHint], theme: &Theme) -> Vec<Span<'static>> {
    let mut out = vec![Span::raw("  ")];
    for (n, (_, key, action)) in keys.iter().enumerate() {
        if n > 0 {
            out.push(Span::styled(" · ", theme.dim()));
        }
        out.push(Span::styled(*key, theme.key()));
        out.push(Span::styled(format!(" {action}"), theme.dim()));
    }
    out
}

/// The hint row for `app`, `w` columns wide.
pub(crate) fn line(app: &App, w: usize, theme: &Theme) -> Line<'static> {
    let keys = mode_keys(app);
    let Some(cx) = context(app) else {
        // a dialog: its keys alone, from the left
        let mut spans = keys_spans(&fitting(&keys, w + 1), theme);
        spans[0] = Span::raw(" ");
        return Line::from(spans);
    };
    let kept_w = cx.kept.chars().count();
    let needed = cx.min_cut + kept_w;
    // in the main screen the keys take at most half the row, so that they
    // stay in place from field to field; in an entry, what the field leaves
    let room = match app.mode {
        Mode::Normal => (w / 2).min(w.saturating_sub(needed)),
        _ => w.saturating_sub(needed),
    }
    .max(17.min(w));
    let tail = keys_spans(&fitting(&keys, room), theme);
    let tail_w: usize = tail.iter().map(Span::width).sum();
    let body_room = w.saturating_sub(tail_w);
    let body = if cx.cut.chars().count() + kept_w <= body_room {
        format!("{}{}", cx.cut, cx.kept)
    } else {
        let cut = fit(&cx.cut, body_room.saturating_sub(kept_w).max(1));
        fit(&format!("{cut}{}", cx.kept), body_room)
    };
    let pad = body_room.saturating_sub(body.chars().count());
    let mut spans = vec![Span::styled(body, theme.dim()), Span::raw(" ".repeat(pad))];
    spans.extend(tail);
    Line::from(spans)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tui::app::{update, ColorMode, Msg, PANELS};

    fn text(app: &App, w: usize) -> String {
        line(app, w, &Theme::new(ColorMode::None)).to_string()
    }

    #[test]
    fn the_range_is_never_cut_and_the_row_fits() {
        let mut app = App::with_preset("fig4d").unwrap();
        for panel in 0..PANELS.len() {
            app.panel = panel;
            for field in 0..12 {
                app.field[panel] = field;
                let f = app.focused_field();
                for w in [80, 100, 120, 200] {
                    let t = text(&app, w);
                    assert!(t.chars().count() <= w, "{w}: {t}");
                    assert!(t.contains(&f.allowed()), "{w}: {t}");
                    assert!(t.contains(f.key), "{w}: {t}");
                    assert!(t.contains("? help") && t.contains("q quit"), "{w}: {t}");
                }
            }
        }
    }

    #[test]
    fn a_choice_is_chosen_and_a_value_stepped_or_typed() {
        let mut app = App::with_preset("fig3a").unwrap();
        assert!(text(&app, 120).contains("h/l step · Enter type"));
        // recovered edits: R is listed
        app.recovered = Some("x.toml".into());
        assert!(text(&app, 80).contains("R load kept edits"));
        app.recovered = None;
        // Trajectory panel, joint 1 profile
        update(&mut app, Msg::NextPanel);
        update(&mut app, Msg::Down);
        update(&mut app, Msg::Down);
        let t = text(&app, 120);
        assert!(t.contains("h/l choose") && !t.contains("Enter type"), "{t}");
    }

    #[test]
    fn every_mode_lists_its_keys() {
        let mut app = App::with_preset("fig3a").unwrap();
        update(&mut app, Msg::Enter);
        let t = text(&app, 80);
        assert!(t.contains("arm.l1 · 0.001 <= l1 <= 100 m"), "{t}");
        assert!(t.contains("Enter accepts · Esc cancels"), "{t}");
        assert!(t.contains("typing replaces it"), "{t}");
        update(&mut app, Msg::InPlace);
        assert!(!text(&app, 80).contains("replaces"), "{}", text(&app, 80));
        update(&mut app, Msg::Cancel);
        update(&mut app, Msg::Step(1));
        update(&mut app, Msg::Quit);
        let t = text(&app, 80);
        assert!(t.contains("y quit") && t.contains("n or Esc stay"), "{t}");
        update(&mut app, Msg::No);
        update(&mut app, Msg::Save);
        let t = text(&app, 80);
        assert!(t.contains("Enter writes · Esc cancels"), "{t}");
        update(&mut app, Msg::Cancel);
        update(&mut app, Msg::Help);
        assert!(text(&app, 80).contains("any other key closes the help"));
        for w in [80, 100, 120] {
            assert!(text(&app, w).chars().count() <= w);
        }
    }
}
