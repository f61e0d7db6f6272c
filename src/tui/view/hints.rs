//! The hint row (the status bar's second row), as htop and lazygit keep
//! one: the keys of what has the keyboard now. In the main screen, the
//! focused field (its key, help and the values it takes, the range never
//! cut) with the focused panel's keys; while typing, the field's range and
//! the entry's keys; in a dialog, the dialog's keys. Keys are listed whole,
//! as many as fit, the most needed first.

use super::fit;
use crate::params::Kind;
use crate::tui::app::{App, Confirm, Mode, View};
use crate::tui::keys::{When, KEYS};
use crate::tui::theme::Theme;
use ratatui::text::{Line, Span};

/// A key and what it does, with its priority (0 is shown first where room
/// is short; the row lists them in the order given).
type KeyHint = (u8, &'static str, String);

fn hint(priority: u8, key: &'static str, action: impl Into<String>) -> KeyHint {
    (priority, key, action.into())
}

/// Where the hint row is now, for the key table's [`When`].
fn applies(app: &App, when: When) -> bool {
    let view = app.ui.view;
    let f = app.focused_field();
    let choice = matches!(f.kind, Kind::Choice(_) | Kind::Bool);
    match when {
        When::Always => true,
        When::HeatMap => view == View::HeatMap,
        // the heat map has its own keys, not the panels'
        _ if view == View::HeatMap => false,
        When::Fields => true,
        When::Number => !choice,
        When::Choice => choice,
        When::Single => view == View::Single,
        When::Forward => view == View::Forward,
        When::Compare => view != View::Single && view != View::Forward,
        When::Recovered => app.doc.recovered.is_some(),
        When::Redo => !app.doc.redo.is_empty(),
    }
}

/// The main screen's keys from the key table ([`crate::tui::keys::KEYS`]):
/// those that apply now, the view's own first (the most needed first),
/// `?` and `q` last, the rest in the table's order.
pub(crate) fn table_keys(app: &App) -> Vec<KeyHint> {
    let mut keys: Vec<(u8, usize, KeyHint)> = KEYS
        .iter()
        .flat_map(|k| k.hints)
        .enumerate()
        .filter(|(_, h)| applies(app, h.when))
        .map(|(n, h)| {
            let group = match h.when {
                When::Compare | When::Forward | When::HeatMap => 0,
                When::Always => 2,
                _ => 1,
            };
            // the view's own keys by how much they are needed
            let order = if group == 0 {
                usize::from(h.priority)
            } else {
                n
            };
            (group, order, hint(h.priority, h.key, h.label))
        })
        .collect();
    keys.sort_by_key(|k| (k.0, k.1));
    keys.into_iter().map(|k| k.2).collect()
}

/// The keys of the current mode, in the order they are listed.
fn mode_keys(app: &App) -> Vec<KeyHint> {
    match &app.ui.mode {
        Mode::Normal => table_keys(app),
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
            hint(0, "s", "save, then quit"),
            hint(1, "d", "discard and quit"),
            hint(2, "Esc", "stay"),
            hint(3, "Ctrl-C", "quit, edits kept for R"),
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
            if super::help::max_scroll(app.ui.size.1) > 0 {
                keys.push(hint(0, "↑↓ j k", "scroll"));
                keys.push(hint(2, "PgUp PgDn", "page"));
            }
            keys.push(hint(1, "Esc ? q", "close"));
            keys
        }
    }
}

/// What the row says before the keys, if anything: the focused field in
/// the main screen, the field being typed, the path prompt's purpose. In
/// three parts: the text that may be cut, how much of it must stay, and
/// the text that is never cut (a field's range).
struct Context {
    /// The field's key (the main screen).
    key: &'static str,
    cut: String,
    min_cut: usize,
    kept: String,
}

fn context(app: &App) -> Option<Context> {
    match &app.ui.mode {
        // the heat map has the keys, not the panels
        Mode::Normal if app.ui.view == View::HeatMap => None,
        Mode::Normal => {
            let f = app.focused_field();
            let assumed = if f.assumed { " · assumed" } else { "" };
            // a field another setting makes unused says so in place of its help
            let help = f.unused(&app.doc.params).map_or(f.help, |u| u.reason);
            let cut = format!(" {}: {help}{assumed}", f.key);
            // the key and a few words of the help, or none of it (the
            // range alone then)
            let words = 8;
            Some(Context {
                key: f.key,
                min_cut: cut.chars().count().min(f.key.chars().count() + 2 + words),
                cut,
                kept: format!(" · {}", f.allowed()),
            })
        }
        Mode::Editing(ed) => crate::params::FIELDS.get(ed.field).map(|f| Context {
            key: f.key,
            cut: format!(" {}", f.key),
            min_cut: f.key.chars().count() + 1,
            kept: format!(" · {}", f.allowed()),
        }),
        Mode::Prompt(_) => Some(Context {
            key: "",
            cut: " typing a file name:".to_string(),
            min_cut: 20,
            kept: String::new(),
        }),
        _ => None,
    }
}

/// The keys that fit in `room` columns (a space before them, two
/// between them), in their order: the most needed first, up to the first
/// that does not fit (a less needed key never takes the place of a more
/// needed one).
fn fitting(keys: &[KeyHint], room: usize) -> Vec<&KeyHint> {
    let width = |k: &KeyHint| k.1.chars().count() + 1 + k.2.chars().count();
    let mut order: Vec<&KeyHint> = keys.iter().collect();
    order.sort_by_key(|k| k.0);
    let mut chosen: Vec<&KeyHint> = Vec::new();
    let mut used = 1;
    for k in order {
        let w = width(k) + if chosen.is_empty() { 0 } else { SEP.len() };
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

/// Between two keys.
const SEP: &str = "  ";

/// Fewest columns left to the keys for the field's key to be shown beside
/// its range in a wide main screen: room for the most needed keys.
const KEYS_WITH_FIELD_KEY: usize = 44;

fn keys_spans(keys: &[&KeyHint], theme: &Theme) -> Vec<Span<'static>> {
    let mut out = vec![Span::raw(" ")];
    for (n, (_, key, action)) in keys.iter().enumerate() {
        if n > 0 {
            out.push(Span::raw(SEP));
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
    let normal = app.ui.mode == Mode::Normal;
    // in the main screen the keys come before the field's help: they take
    // what the range leaves (the range alone names the field), up to a
    // limit that leaves the help room in a wide row; in an entry, what the
    // field leaves
    let room = if normal {
        let range_w = kept_w.saturating_sub(2);
        // in a wide row, the field's key beside its range, where the keys
        // still get the room of the most needed ones (at 80 columns the
        // keys come first)
        let with_key = w.saturating_sub(cx.key.chars().count() + 1 + kept_w);
        let limit = match w >= 100 && with_key >= KEYS_WITH_FIELD_KEY {
            true => with_key,
            false => w,
        };
        w.saturating_sub(range_w + 1)
            .min((w / 2).max(58))
            .min(limit)
    } else {
        w.saturating_sub(cx.min_cut + kept_w).max(17.min(w))
    };
    let tail = keys_spans(&fitting(&keys, room), theme);
    let tail_w: usize = tail.iter().map(Span::width).sum();
    let body_room = w.saturating_sub(tail_w);
    let body = if cx.cut.chars().count() + kept_w <= body_room {
        format!("{}{}", cx.cut, cx.kept)
    } else if !normal || body_room >= cx.min_cut + kept_w {
        let cut = fit(&cx.cut, body_room.saturating_sub(kept_w).max(1));
        fit(&format!("{cut}{}", cx.kept), body_room)
    } else if body_room >= cx.key.chars().count() + 1 + kept_w {
        // the key and the range, without the help
        format!(" {}{}", cx.key, cx.kept)
    } else {
        // the range alone (" · " dropped)
        fit(&format!(" {}", &cx.kept[" · ".len()..]), body_room)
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
            app.ui.panel = panel;
            for field in 0..12 {
                app.ui.field[panel] = field;
                let f = app.focused_field();
                for w in [80, 100, 120, 200] {
                    let t = text(&app, w);
                    assert!(t.chars().count() <= w, "{w}: {t}");
                    assert!(t.contains(&f.allowed()), "{w}: {t}");
                    // the field's key where there is room (the range, which
                    // names a number field, always)
                    if w >= 120 {
                        assert!(t.contains(f.key), "{w}: {t}");
                    }
                    assert!(t.contains("? help") && t.contains("q quit"), "{w}: {t}");
                    // the basics of the field, whatever its kind
                    let basics: &[&str] = match f.kind {
                        Kind::Choice(_) | Kind::Bool => &["h/l choose", "u undo"],
                        _ => &["h/l step", "Enter type", "u undo"],
                    };
                    for b in basics {
                        // a long range (more than 30 characters) takes a key's room at 80
                        assert!(
                            t.contains(b) || (w < 100 && f.allowed().len() > 30),
                            "{w}: {t}"
                        );
                    }
                    if std::env::var_os("FLEXARM_SHOW_HINTS").is_some() {
                        eprintln!("{w:>3}|{t}|");
                    }
                }
            }
        }
    }

    #[test]
    fn a_choice_is_chosen_and_a_value_stepped_or_typed() {
        let mut app = App::with_preset("fig3a").unwrap();
        assert!(text(&app, 120).contains("h/l step  Enter type  u undo"));
        // at 80 columns too, with Tab (item 10)
        let t = text(&app, 80);
        for k in [
            "Tab panel",
            "h/l step",
            "Enter type",
            "u undo",
            "? help",
            "q quit",
        ] {
            assert!(t.contains(k), "{t}");
        }
        // recovered edits: R is listed
        app.doc.recovered = Some("x.toml".into());
        assert!(text(&app, 80).contains("R load kept edits"));
        app.doc.recovered = None;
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
        assert!(t.contains("Enter accepts  Esc cancels"), "{t}");
        assert!(t.contains("typing replaces it"), "{t}");
        update(&mut app, Msg::InPlace);
        assert!(!text(&app, 80).contains("replaces"), "{}", text(&app, 80));
        update(&mut app, Msg::Cancel);
        update(&mut app, Msg::Step(1));
        update(&mut app, Msg::Quit);
        let t = text(&app, 80);
        assert!(
            t.contains("s save, then quit") && t.contains("d discard and quit"),
            "{t}"
        );
        assert!(t.contains("Esc stay"), "{t}");
        update(&mut app, Msg::No);
        update(&mut app, Msg::Save);
        let t = text(&app, 80);
        assert!(t.contains("Enter writes  Esc cancels"), "{t}");
        update(&mut app, Msg::Cancel);
        update(&mut app, Msg::Help);
        assert!(text(&app, 80).contains("Esc ? q close"));
        for w in [80, 100, 120] {
            assert!(text(&app, w).chars().count() <= w);
        }
    }

    #[test]
    fn the_help_overlay_the_hint_row_and_help_list_the_key_table() {
        // the help overlay: one line per row of the table, in its order
        let lines: Vec<String> = super::super::help::lines(&Theme::new(ColorMode::None))
            .iter()
            .map(|l| l.to_string())
            .collect();
        let rows: Vec<&String> = lines.iter().filter(|l| l.starts_with("  ")).collect();
        assert_eq!(rows.len(), KEYS.len(), "{rows:#?}");
        for (l, k) in rows.iter().zip(KEYS) {
            assert_eq!(**l, format!("  {:<20}{}", k.keys, k.help));
        }
        // --help: the same rows after "Workbench keys", and nothing more
        let help = crate::cli::Cli::command_with_keys()
            .render_help()
            .to_string();
        let (_, after) = help
            .split_once("Workbench keys")
            .expect("--help lists the keys");
        let rows: Vec<&str> = after.lines().skip(1).collect();
        assert_eq!(rows.len(), KEYS.len(), "{after}");
        for (l, k) in rows.iter().zip(KEYS) {
            assert_eq!(l.trim_end(), format!("  {:<20} {}", k.keys, k.help));
        }
        // the hint row: in each place, exactly the table's keys for it (at
        // a width that takes them all), the most needed kept when narrow
        let mut app = App::with_preset("fig3a").unwrap();
        let mut places = Vec::new();
        let mut shown = std::collections::BTreeSet::new();
        for view in [View::Single, View::Alphas, View::Forward, View::HeatMap] {
            for (panel, field) in [(0, 0), (1, 2)] {
                for extras in [false, true] {
                    app.ui.view = view;
                    app.ui.panel = panel;
                    app.ui.field[panel] = field;
                    app.doc.recovered = extras.then(|| "x.toml".into());
                    app.doc.redo = if extras {
                        vec![app.doc.history.first().cloned().unwrap_or(
                            super::super::super::app::Undo {
                                params: app.doc.params.clone(),
                                before_load: None,
                            },
                        )]
                    } else {
                        Vec::new()
                    };
                    places.push(format!("{view:?} {panel}/{field} {extras}"));
                    let want = table_keys(&app);
                    let joined: Vec<String> =
                        want.iter().map(|(_, k, l)| format!("{k} {l}")).collect();
                    let t = text(&app, 400);
                    assert!(t.ends_with(&joined.join(SEP)), "{view:?}: {t}");
                    for (_, k, l) in &want {
                        shown.insert((*k, l.clone()));
                    }
                    for w in [80, 120] {
                        let t = text(&app, w);
                        assert!(t.contains("? help") && t.contains("q quit"), "{w}: {t}");
                    }
                }
            }
        }
        // and every hint of the table is shown somewhere
        for h in KEYS.iter().flat_map(|k| k.hints) {
            assert!(
                shown.contains(&(h.key, h.label.to_string())),
                "{} {} never shown in {places:?}",
                h.key,
                h.label
            );
        }
    }
}
