//! The update function: every change a message makes to the state, by mode.
//! Deterministic but for the clock that times a solve; no I/O (that is
//! asked for as [`Effect`]s).

use super::files::{preset_read, presets_found, written};
use super::views::{self, View};
use super::{
    App, Confirm, Editor, Effect, Mode, Mouse, MouseKind, Msg, Notice, Picker, Prompt, PromptKind,
    Solved, Zoom, PANELS,
};
use crate::params::{Kind, FIELDS};
use crate::presets::{Entry, Origin};
use crate::tui::view::layout;
use std::time::Duration;

/// Apply one message to the state, and return the effects (file I/O) it
/// asks for. `update` does no I/O itself: the caller performs each effect and
/// applies its answer as another message, as [`crate::tui::dispatch`] does.
pub fn update(app: &mut App, msg: Msg) -> Vec<Effect> {
    let mut effects = Vec::new();
    match msg {
        Msg::Tick(dt) => tick(app, dt),
        Msg::Resize(w, h) => app.size = (w, h),
        Msg::Solved(s) => solved(app, *s, &mut effects),
        Msg::Mouse(m) => mouse(app, m),
        Msg::PresetsFound(entries) => presets_found(app, entries),
        Msg::PresetRead(read) => preset_read(app, *read),
        Msg::Written(w) => {
            let saved = w.request.content.kind() == PromptKind::Save && w.result.is_ok();
            written(app, *w);
            // `s` in the quit question: saved, so quit
            if saved && app.quit_after_save {
                app.quit = true;
            }
        }
        Msg::ViewsDone(d) => views::done(app, *d),
        Msg::ViewsProgress(id, done) => views::progress(app, id, done),
        msg => keyed(app, msg, &mut effects),
    }
    // whatever changed, the view shown is brought up to date
    views::sync(app);
    effects
}

/// Whether the too-small screen names `msg` as a key of `mode` (see
/// `waiting` in the view): q quits the main screen; a question takes its
/// answers, the help any key; an entry Enter or Esc; the picker Esc.
fn named_when_too_small(mode: &Mode, msg: &Msg) -> bool {
    match mode {
        Mode::Normal => matches!(msg, Msg::Quit),
        Mode::Confirm(_) | Mode::Help(_) => true,
        Mode::Prompt(_) | Mode::Editing(_) => matches!(msg, Msg::Enter | Msg::Cancel | Msg::Quit),
        Mode::Picker(_) => matches!(msg, Msg::Cancel | Msg::Quit),
    }
}

/// A message from a key: what it does depends on the mode.
fn keyed(app: &mut App, msg: Msg, effects: &mut Vec<Effect>) {
    // a screen too small to draw shows only what is waiting and its keys:
    // any other key would change what nobody can see
    let (w, h) = app.size;
    if (w < layout::MIN_WIDTH || h < layout::MIN_HEIGHT) && !named_when_too_small(&app.mode, &msg) {
        return;
    }
    // Ctrl-C quits from anywhere, q wherever it is not typed text or closes
    // a list or the help (asking first if there are unsaved edits); in the
    // quit question a second Ctrl-C quits with the edits kept, as a signal
    // does
    if matches!(msg, Msg::Quit) && app.mode != Mode::Confirm(Confirm::Quit) {
        app.quit_requested();
        return;
    }
    let mode = std::mem::replace(&mut app.mode, Mode::Normal);
    app.mode = match mode {
        Mode::Normal => {
            normal(app, msg, effects);
            // `normal` may have opened a mode; keep it
            std::mem::replace(&mut app.mode, Mode::Normal)
        }
        Mode::Editing(ed) => editing(app, ed, msg),
        Mode::Prompt(pr) => prompt(app, pr, msg, effects),
        Mode::Confirm(c) => confirm(app, c, msg, effects),
        Mode::Picker(pk) => picker(app, pk, msg, effects),
        Mode::Help(scroll) => {
            // Esc, ? or q (and Enter) close it, as it says; j k ↑ ↓ PgUp
            // PgDn scroll; any other key does nothing
            let max = crate::tui::view::help::max_scroll(app.size.1);
            match msg {
                Msg::Help | Msg::Cancel | Msg::Enter => Mode::Normal,
                Msg::Up => Mode::Help(scroll.min(max).saturating_sub(1)),
                Msg::Down => Mode::Help(scroll.saturating_add(1).min(max)),
                Msg::PageUp => Mode::Help(scroll.min(max).saturating_sub(10)),
                Msg::PageDown => Mode::Help(scroll.saturating_add(10).min(max)),
                _ => Mode::Help(scroll),
            }
        }
    };
    // the save asked for by the quit question was left
    if app.mode == Mode::Normal {
        app.quit_after_save = false;
    }
}

fn tick(app: &mut App, dt: Duration) {
    if !app.playing {
        return;
    }
    // to the end of the solved series (after T with the exact inverse,
    // whose torques settle after the motion)
    let [_, t] = app.time_span();
    app.cursor_t += dt.as_secs_f64();
    if app.cursor_t >= t {
        app.cursor_t = t;
        app.playing = false;
    }
}

/// What the prompt says while its export waits for the run.
const WAITING: &str = "the run is being computed: it is written as soon as it is in";

fn solved(app: &mut App, s: Solved, effects: &mut Vec<Effect>) {
    if s.generation < app.solved_generation {
        return;
    }
    let solution = match s.solution {
        Ok(solution) => solution,
        Err(e) => {
            // only the newest request speaks for the current parameters
            if s.generation == app.generation {
                app.refuse(&e);
            }
            return;
        }
    };
    app.solution = solution;
    app.arm_omega1 = s.arm_omega1;
    app.solved_params = s.params;
    app.solve_time = s.elapsed;
    app.solved_generation = s.generation;
    app.pending = s.generation != app.generation;
    // an export that waited for this run
    if !app.pending {
        if let Some((kind, path, overwrite)) = app.queued_write.take() {
            match app.write_request(kind, path, overwrite) {
                Ok(Some(effect)) => effects.push(effect),
                Ok(None) => {}
                Err(e) => {
                    if let Mode::Prompt(pr) = &mut app.mode {
                        pr.error = Some(e.to_string());
                    }
                }
            }
        }
    }
}

fn normal(app: &mut App, msg: Msg, effects: &mut Vec<Effect>) {
    // a message answers the action before this key: the key's own action
    // says what it did, if anything (a redraw is no action)
    if !matches!(msg, Msg::Redraw | Msg::Suspend) {
        app.notice = None;
    }
    // the heat map takes the arrows, Tab and Enter for its cells
    let msg = match app.views.view {
        View::HeatMap => match views::heat_map_key(app, msg) {
            Some(msg) => msg,
            None => return,
        },
        _ => msg,
    };
    match msg {
        Msg::Quit => app.quit_requested(),
        Msg::Help => app.mode = Mode::Help(0),
        Msg::Cancel => {
            app.notice = None;
            // back to the single case, then to all its charts
            if app.views.view == View::Single {
                app.zoom = Zoom::Grid;
            } else {
                views::show(app, View::Single);
            }
        }
        Msg::Compare => views::show(app, app.views.view.next_compare()),
        Msg::HeatMap => views::show(
            app,
            if app.views.view == View::HeatMap {
                View::Single
            } else {
                View::HeatMap
            },
        ),
        Msg::Forward => views::show(
            app,
            if app.views.view == View::Forward {
                View::Single
            } else {
                View::Forward
            },
        ),
        Msg::NextPanel => app.panel = (app.panel + 1) % PANELS.len(),
        Msg::PrevPanel => app.panel = (app.panel + PANELS.len() - 1) % PANELS.len(),
        Msg::Up => app.move_field(-1),
        Msg::Down => app.move_field(1),
        Msg::Step(n) => app.step(n),
        Msg::Enter => {
            let f = app.focused_field();
            if matches!(f.kind, Kind::Choice(_) | Kind::Bool) {
                // a choice is chosen, not typed
                app.info(format!("{}: ← → or h l choose: {}", f.key, f.allowed()));
            } else {
                app.mode = Mode::Editing(Editor {
                    field: app.focused_index(),
                    text: f.get(&app.params).to_string(),
                    error: None,
                    replace: true,
                });
            }
        }
        Msg::Cursor(n) => app.move_cursor(n),
        // the ends of the solved series: with the exact inverse −T_pre,
        // where the torques start before the motion, and T + T_post
        Msg::CursorStart => app.cursor_t = app.time_span()[0],
        Msg::CursorEnd => app.cursor_t = app.time_span()[1],
        Msg::TogglePlay => {
            let [t0, t1] = app.time_span();
            if !app.playing && app.cursor_t >= t1 - 1e-9 {
                app.cursor_t = t0;
            }
            app.playing = !app.playing;
        }
        Msg::LoadRecovered => match app.recovered.take() {
            Some(path) => {
                // named after the preset its edits were made to, if known
                let label = match &app.recovered_from {
                    Some(r) if r.path == path => format!(
                        "the kept edits of {}",
                        crate::presets::recovery::origin_label(&r.origin)
                    ),
                    _ => path.display().to_string(),
                };
                let entry = Entry {
                    label,
                    name: String::new(),
                    description: String::new(),
                    origin: Origin::File(path),
                    problem: None,
                };
                if app.modified() {
                    // loading would drop the edits made since: ask first
                    app.mode = Mode::Confirm(Confirm::Discard(entry));
                } else {
                    effects.push(Effect::TakeRecovered(entry));
                }
            }
            None => app.info("no recovered edits to load"),
        },
        Msg::OpenPicker => {
            app.playing = false;
            // filled in by the answer, Msg::PresetsFound
            app.mode = Mode::Picker(Picker {
                entries: Vec::new(),
                selected: 0,
                error: None,
            });
            effects.push(Effect::FindPresets(app.cwd.clone()));
        }
        Msg::Save | Msg::Export | Msg::Figure => {
            let kind = match msg {
                Msg::Save => PromptKind::Save,
                Msg::Export => PromptKind::Export,
                _ => PromptKind::Figure,
            };
            app.open_prompt(kind);
        }
        Msg::Reset => {
            if app.modified() {
                let p = app.baseline.clone();
                app.accept(p);
                app.info(format!("reset to {} (u undoes)", app.preset_label()));
            } else {
                app.info("no edits to reset");
            }
        }
        Msg::Undo => app.undo(),
        Msg::Redo => app.redo(),
        Msg::WholeWindow => {
            app.whole_window = !app.whole_window;
            let [t0, t1] = app.time_span();
            app.cursor_t = app.cursor_t.clamp(t0, t1);
            let [s0, s1] = app.series_span();
            app.info(if app.whole_window {
                format!(
                    "the whole run shown, {} … {} s",
                    crate::format::sig3(s0),
                    crate::format::sig3(s1)
                )
            } else if [t0, t1] == [s0, s1] {
                "the motion shown: nothing is computed before or after it".to_string()
            } else {
                format!(
                    "the motion shown with a quarter of T either side, {} … {} s",
                    crate::format::sig3(t0),
                    crate::format::sig3(t1)
                )
            });
        }
        Msg::ToggleMouse => {
            app.mouse_capture = !app.mouse_capture;
            app.info(if app.mouse_capture {
                "mouse on: click panels and charts (m: off, to select text)"
            } else {
                "mouse off: the terminal selects text (m: on)"
            });
        }
        Msg::ToggleTheme => {
            let before = app.color;
            app.color = crate::tui::theme::toggled(app.color);
            app.info(match app.color {
                _ if app.color == before => {
                    "no colours (NO_COLOR or this terminal): nothing to switch"
                }
                super::ColorMode::Light => "light theme (t: dark)",
                _ => "dark theme (t: light)",
            });
        }
        Msg::Zoom => app.zoom = app.zoom.next(),
        _ => {}
    }
}

fn edit_text(text: &mut String, msg: &Msg) -> bool {
    match msg {
        Msg::Input(c) => {
            if text.chars().count() < 4096 {
                text.push(*c);
            }
            true
        }
        Msg::Backspace => {
            text.pop();
            true
        }
        Msg::ClearInput => {
            text.clear();
            true
        }
        _ => false,
    }
}

fn editing(app: &mut App, mut ed: Editor, msg: Msg) -> Mode {
    if ed.replace {
        // the selected value: typing replaces it, anything else keeps it
        match msg {
            Msg::Input(_) => ed.text.clear(),
            Msg::InPlace => {
                ed.replace = false;
                return Mode::Editing(ed);
            }
            _ => {}
        }
        ed.replace = false;
    }
    if matches!(msg, Msg::InPlace) {
        return Mode::Editing(ed);
    }
    if edit_text(&mut ed.text, &msg) {
        // the error was about the text before this change
        if ed.error.take().is_some() && matches!(app.notice, Some(Notice::Error(_))) {
            app.notice = None;
        }
        return Mode::Editing(ed);
    }
    match msg {
        Msg::Cancel => {
            // the entry's error goes with it
            if matches!(app.notice, Some(Notice::Error(_))) {
                app.notice = None;
            }
            Mode::Normal
        }
        Msg::Enter => {
            let Some(f) = FIELDS.get(ed.field) else {
                return Mode::Normal;
            };
            if let Some(why) = not_a_number(f, &ed.text) {
                ed.error = Some(why.clone());
                app.error(why);
                return Mode::Editing(ed);
            }
            match f.parse(&ed.text).and_then(|v| app.edited(f, v)) {
                Ok(p) => {
                    app.accept(p);
                    app.say_if_unused(f);
                    Mode::Normal
                }
                Err(e) => {
                    ed.error = Some(e.to_string());
                    app.error(e);
                    Mode::Editing(ed)
                }
            }
        }
        _ => Mode::Editing(ed),
    }
}

/// Why `text` is not a number `f` can take, when it is not one at all (a
/// comma for the decimal point, letters): said as such, not as a range.
fn not_a_number(f: &crate::params::Field, text: &str) -> Option<String> {
    let t = text.trim();
    let numeric = matches!(
        f.kind,
        Kind::Real { .. } | Kind::OptionalReal { .. } | Kind::Int { .. }
    );
    if !numeric || t.is_empty() || f.parse(t).is_ok() {
        return None;
    }
    if matches!(f.kind, Kind::OptionalReal { .. }) && t.eq_ignore_ascii_case("auto") {
        return None;
    }
    let is_number = match f.kind {
        Kind::Int { .. } => t.parse::<i64>().is_ok(),
        _ => t.parse::<f64>().is_ok_and(f64::is_finite),
    };
    if is_number {
        return None;
    }
    let shown = crate::params::shown(t);
    let hint = if t.contains(',') && t.replace(',', ".").parse::<f64>().is_ok() {
        format!(" (the decimal point is a point: {})", t.replace(',', "."))
    } else if matches!(f.kind, Kind::Int { .. }) && t.parse::<f64>().is_ok() {
        " (a whole number)".to_string()
    } else {
        String::new()
    };
    Some(format!(
        "{}: {shown} is not a number{hint}; {}",
        f.key,
        f.allowed()
    ))
}

fn prompt(app: &mut App, mut pr: Prompt, msg: Msg, effects: &mut Vec<Effect>) -> Mode {
    if edit_text(&mut pr.text, &msg) {
        // the error was about the path before this change
        pr.error = None;
        return Mode::Prompt(pr);
    }
    match msg {
        Msg::Cancel => Mode::Normal,
        Msg::Enter => {
            let path = match app.prompt_path(pr.kind, &pr.text) {
                Ok(path) => path,
                Err(e) => {
                    pr.error = Some(e);
                    return Mode::Prompt(pr);
                }
            };
            // the answer, Msg::Written, closes the prompt, shows why not, or
            // asks before replacing a file
            match app.write_request(pr.kind, path, false) {
                Ok(Some(effect)) => effects.push(effect),
                Ok(None) => pr.error = Some(WAITING.to_string()),
                Err(e) => pr.error = Some(e.to_string()),
            }
            Mode::Prompt(pr)
        }
        _ => Mode::Prompt(pr),
    }
}

fn confirm(app: &mut App, c: Confirm, msg: Msg, effects: &mut Vec<Effect>) -> Mode {
    match (msg, c) {
        // d: the edits are dropped
        (Msg::Discard, Confirm::Quit) => {
            app.quit = true;
            Mode::Normal
        }
        // Ctrl-C again: quit as an interrupt does, the edits kept in the
        // state directory for R (the event loop writes them)
        (Msg::Quit, Confirm::Quit) => {
            app.quit = true;
            app.keep_edits = true;
            Mode::Normal
        }
        // s: the save prompt, and quit once it has written
        (Msg::Save, Confirm::Quit) => {
            app.before_quit = None;
            app.quit_after_save = true;
            let kind = PromptKind::Save;
            Mode::Prompt(Prompt {
                kind,
                text: app.default_path(kind),
                error: None,
            })
        }
        // Esc or n: stay, back in the entry or prompt the question came from
        (Msg::No | Msg::Cancel, Confirm::Quit) => match app.before_quit.take() {
            Some(mode) => *mode,
            None => Mode::Normal,
        },
        (Msg::Yes, Confirm::Overwrite { kind, path }) => {
            let text = path.display().to_string();
            // back in the prompt until the answer, Msg::Written
            let error = match app.write_request(kind, path, true) {
                Ok(Some(effect)) => {
                    effects.push(effect);
                    None
                }
                Ok(None) => Some(WAITING.to_string()),
                Err(e) => Some(e.to_string()),
            };
            Mode::Prompt(Prompt { kind, text, error })
        }
        // not overwriting closes the prompt: the next key is a key again,
        // not a letter of the file name
        (Msg::No | Msg::Cancel, Confirm::Overwrite { path, .. }) => {
            app.info(format!(
                "{} not overwritten; nothing written",
                path.display()
            ));
            Mode::Normal
        }
        (Msg::Yes, Confirm::Discard(entry)) => {
            // kept edits are marked loaded as `R` without edits marks them
            let kept = matches!(&app.recovered_from,
                Some(r) if Origin::File(r.path.clone()) == entry.origin);
            effects.push(if kept {
                Effect::TakeRecovered(entry)
            } else {
                Effect::ReadPreset(entry)
            });
            Mode::Normal
        }
        (Msg::No | Msg::Cancel, _) => Mode::Normal,
        (_, c) => Mode::Confirm(c),
    }
}

fn picker(app: &mut App, mut pk: Picker, msg: Msg, effects: &mut Vec<Effect>) -> Mode {
    let n = pk.entries.len();
    // an error is about the entry Enter was pressed on: a move leaves it
    if matches!(
        msg,
        Msg::Up | Msg::Down | Msg::PageUp | Msg::PageDown | Msg::CursorStart | Msg::CursorEnd
    ) {
        pk.error = None;
    }
    match msg {
        Msg::Cancel | Msg::OpenPicker => return Mode::Normal,
        Msg::Up => pk.selected = pk.selected.saturating_sub(1),
        Msg::Down => pk.selected = (pk.selected + 1).min(n.saturating_sub(1)),
        Msg::PageUp => pk.selected = pk.selected.saturating_sub(10),
        Msg::PageDown => pk.selected = (pk.selected + 10).min(n.saturating_sub(1)),
        Msg::CursorStart => pk.selected = 0,
        Msg::CursorEnd => pk.selected = n.saturating_sub(1),
        Msg::Enter => {
            let Some(entry) = pk.entries.get(pk.selected).cloned() else {
                return Mode::Normal;
            };
            if let Some(problem) = &entry.problem {
                pk.error = Some(format!("{} cannot be loaded: {problem}", entry.label));
                return Mode::Picker(pk);
            }
            if app.modified() {
                return Mode::Confirm(Confirm::Discard(entry));
            }
            // the answer, Msg::PresetRead, closes the picker or shows why not
            effects.push(Effect::ReadPreset(entry));
        }
        _ => {}
    }
    Mode::Picker(pk)
}

fn mouse(app: &mut App, m: Mouse) {
    if !app.mouse_capture || app.mode != Mode::Normal {
        return;
    }
    let area = ratatui::layout::Rect::new(0, 0, app.size.0, app.size.1);
    let screen = layout::screen(area, app);
    match layout::hit(&screen, app, m.column, m.row) {
        layout::Hit::Field { panel, field } => match m.kind {
            MouseKind::Down => {
                app.panel = panel;
                if let Some(f) = field {
                    app.field[panel] = f;
                }
            }
            MouseKind::ScrollUp => {
                app.panel = panel;
                app.move_field(-1);
            }
            MouseKind::ScrollDown => {
                app.panel = panel;
                app.move_field(1);
            }
            MouseKind::Drag => {}
        },
        layout::Hit::Chart(frac) => match m.kind {
            MouseKind::Down | MouseKind::Drag => {
                let [t0, t1] = app.time_span();
                app.cursor_t = t0 + frac.clamp(0.0, 1.0) * (t1 - t0);
            }
            MouseKind::ScrollUp => app.move_cursor(1),
            MouseKind::ScrollDown => app.move_cursor(-1),
        },
        layout::Hit::Nothing => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::Solution;
    use crate::params::Panel;
    use crate::tui::app::{WriteError, Written};
    use std::time::Duration;

    fn app() -> App {
        App::with_preset("fig3a").unwrap()
    }

    /// The worker's answer for the current parameters of `a`.
    fn worker_solves(a: &App) -> Msg {
        let solution = crate::engine::solve(&a.params);
        Msg::Solved(Box::new(Solved {
            generation: a.generation,
            params: a.params.clone(),
            solution,
            arm_omega1: None,
            elapsed: Duration::from_millis(1),
        }))
    }

    #[test]
    fn with_a_worker_nothing_is_solved_in_update_and_an_export_waits_for_the_run() {
        let mut a = app();
        a.background = true;
        let before = a.solution.series.tau1_flex.clone();
        update(&mut a, Msg::Step(1));
        assert!(a.pending, "left to the worker, however quick");
        assert_eq!(a.solution.series.tau1_flex, before);
        update(&mut a, Msg::Export);
        let asked = update(&mut a, Msg::Enter);
        assert!(asked.is_empty(), "not written before the run is in");
        let Mode::Prompt(pr) = &a.mode else {
            panic!("the prompt stays open")
        };
        assert_eq!(pr.error.as_deref(), Some(WAITING));
        let answer = worker_solves(&a);
        let answered = update(&mut a, answer);
        assert!(!a.pending);
        assert!(
            matches!(answered.as_slice(), [Effect::WriteFile(w)] if matches!(w.content, super::super::Content::Csv(_))),
            "{answered:?}"
        );
    }

    #[test]
    fn a_loaded_preset_whose_run_cannot_be_computed_is_unloaded() {
        let mut a = app();
        a.background = true;
        let (origin, baseline) = (a.origin.clone(), a.baseline.clone());
        let mut p = a.params.params().clone();
        p.arm.ei2 = 0.05;
        p.flex.hub = crate::params::HubModel::Root;
        p.flex.inverse = crate::params::Inverse::Exact;
        p.trajectory.joint1.profile = crate::params::Profile::Quintic;
        p.trajectory.joint2.profile = crate::params::Profile::Quintic;
        let entry = Entry {
            label: "soft.toml".to_string(),
            name: String::new(),
            description: String::new(),
            origin: Origin::File("soft.toml".into()),
            problem: None,
        };
        assert!(p.check().is_ok(), "the check takes it");
        update(
            &mut a,
            Msg::PresetRead(Box::new(super::super::PresetRead {
                entry,
                result: Ok(p),
            })),
        );
        assert_eq!(a.preset_label(), "soft.toml");
        assert!(a.pending);
        let answer = worker_solves(&a);
        let Msg::Solved(s) = &answer else {
            unreachable!()
        };
        assert!(s.solution.is_err(), "the exact inverse of so soft a link");
        update(&mut a, answer);
        assert_eq!((a.origin.clone(), a.baseline.clone()), (origin, baseline));
        assert!(
            matches!(&a.notice, Some(Notice::Error(e)) if e.ends_with("soft.toml was not loaded")),
            "{:?}",
            a.notice
        );
    }

    #[test]
    fn t_switches_the_theme_and_no_colour_stays_so() {
        let mut a = app();
        a.color = super::super::ColorMode::Ansi16;
        update(&mut a, Msg::ToggleTheme);
        assert_eq!(a.color, super::super::ColorMode::Light);
        update(&mut a, Msg::ToggleTheme);
        assert_eq!(a.color, super::super::ColorMode::Ansi16);
        a.color = super::super::ColorMode::None;
        update(&mut a, Msg::ToggleTheme);
        assert_eq!(a.color, super::super::ColorMode::None);
        assert!(matches!(&a.notice, Some(Notice::Info(m)) if m.contains("nothing to switch")));
    }

    #[test]
    fn tab_cycles_panels_and_fields_wrap() {
        let mut a = app();
        update(&mut a, Msg::PrevPanel);
        assert_eq!(a.focused_panel(), Panel::Flexible);
        update(&mut a, Msg::NextPanel);
        assert_eq!(a.focused_panel(), Panel::Link);
        update(&mut a, Msg::Up);
        assert_eq!(a.focused_field().key, "arm.gravity");
    }

    #[test]
    fn a_screen_too_small_to_draw_takes_only_the_keys_it_names() {
        let mut a = app();
        update(&mut a, Msg::Resize(70, 20));
        let before = a.params.clone();
        // the main screen: stepping, typing, panels, undo do nothing unseen
        for msg in [
            Msg::Step(1),
            Msg::Down,
            Msg::NextPanel,
            Msg::Enter,
            Msg::Input('3'),
        ] {
            update(&mut a, msg);
        }
        assert_eq!(a.params, before);
        assert_eq!(a.mode, Mode::Normal);
        // an entry opened before the shrink takes Esc, not typing
        update(&mut a, Msg::Resize(120, 40));
        update(&mut a, Msg::Enter);
        assert!(matches!(a.mode, Mode::Editing(_)));
        update(&mut a, Msg::Resize(70, 20));
        update(&mut a, Msg::Input('9'));
        update(&mut a, Msg::Cancel);
        assert_eq!(a.mode, Mode::Normal);
        assert_eq!(a.params, before);
        // q still quits (nothing is edited, so without asking)
        update(&mut a, Msg::Quit);
        assert!(a.quit);
    }

    #[test]
    fn cursor_clamps_and_play_stops_at_end() {
        let mut a = app();
        update(&mut a, Msg::Cursor(-5));
        assert_eq!(a.cursor_t, 0.0);
        update(&mut a, Msg::TogglePlay);
        assert!(a.playing);
        update(&mut a, Msg::Tick(Duration::from_millis(500)));
        assert!((a.cursor_t - 0.5).abs() < 1e-12);
        update(&mut a, Msg::Tick(Duration::from_secs(5)));
        assert!(!a.playing);
        assert_eq!(a.cursor_t, 2.0);
        assert_eq!(a.cursor_index(), 2000);
        // space at the end replays from the start
        update(&mut a, Msg::TogglePlay);
        assert_eq!(a.cursor_t, 0.0);
    }

    #[test]
    fn the_cursor_covers_the_exact_inverses_whole_span() {
        // the series run over [−T_pre, T + T_post]: Home, End, the steps,
        // play and a click reach both ends, and cursor_index follows
        let mut a = App::with_exact_inverse("free-motion");
        let s = &a.solution.series;
        let (n, t_first, t_last) = (s.len(), s.t[0], s.t[s.len() - 1]);
        assert!(t_first < -0.2 && t_last > 2.2, "{t_first} {t_last}");
        assert_eq!(a.series_span(), [t_first, t_last]);
        // the default window is the motion with a quarter of T either side,
        // within the series (which here is shorter than that): all of it
        let t = a.duration();
        let window = [t_first.max(-0.25 * t), t_last.min(1.25 * t)];
        assert_eq!(a.time_span(), window);
        assert_eq!(window, [t_first, t_last]);
        update(&mut a, Msg::CursorStart);
        assert_eq!(a.cursor_t, t_first);
        assert_eq!(a.cursor_index(), 0);
        update(&mut a, Msg::CursorEnd);
        assert_eq!(a.cursor_t, t_last);
        assert_eq!(a.cursor_index(), n - 1);
        // each sample's own time finds that sample
        for i in [0, 1, n / 7, n / 2, n - 2, n - 1] {
            a.cursor_t = a.solution.series.t[i];
            assert_eq!(a.cursor_index(), i, "t = {}", a.cursor_t);
        }
        // t = 0, where the motion starts, is a sample inside the span
        a.cursor_t = 0.0;
        assert_eq!(a.solution.series.t[a.cursor_index()], 0.0);
        // the steps stop at the ends of the span, not at 0 and T
        update(&mut a, Msg::Cursor(-5));
        assert!(a.cursor_t < 0.0);
        for _ in 0..30 {
            update(&mut a, Msg::Cursor(-5));
        }
        assert_eq!(a.cursor_t, t_first);
        for _ in 0..30 {
            update(&mut a, Msg::Cursor(5));
        }
        assert_eq!(a.cursor_t, t_last);
        // play from the start runs past T to the end of the settling
        update(&mut a, Msg::CursorStart);
        update(&mut a, Msg::TogglePlay);
        update(&mut a, Msg::Tick(Duration::from_millis(100)));
        assert!((a.cursor_t - (t_first + 0.1)).abs() < 1e-12);
        update(&mut a, Msg::Tick(Duration::from_secs(5)));
        assert!(!a.playing);
        assert_eq!(a.cursor_t, t_last);
        // space at the end replays from the start of the pre-actuation
        update(&mut a, Msg::TogglePlay);
        assert_eq!(a.cursor_t, t_first);
        // a click at the plot's left edge is the span's start
        a.playing = false;
        let area = ratatui::layout::Rect::new(0, 0, a.size.0, a.size.1);
        let screen = layout::screen(area, &a);
        let (_, chart) = screen.charts[0];
        let plot = crate::tui::view::layout::plot_area(chart);
        mouse(
            &mut a,
            Mouse {
                kind: MouseKind::Down,
                column: plot.x,
                row: plot.y,
            },
        );
        let cols = f64::from(plot.width);
        let want = t_first + 0.5 / cols * (t_last - t_first);
        assert!((a.cursor_t - want).abs() < 1e-12, "{} {want}", a.cursor_t);
    }

    #[test]
    fn stepping_stops_at_a_limit_and_says_so() {
        let mut a = app();
        // Link panel: l1, l2, rho1 (>= 0.001, step 0.01)
        update(&mut a, Msg::Down);
        update(&mut a, Msg::Down);
        assert_eq!(a.focused_field().key, "arm.rho1");
        a.modify_params(|p| p.arm.rho1 = 0.0048).unwrap();
        update(&mut a, Msg::Step(-1));
        assert_eq!(a.params.arm.rho1, 0.001, "the step stops at the limit");
        let said = format!("{:?}", a.notice);
        assert!(
            said.contains("at its limit") && said.contains("0.001 <= rho1"),
            "{said}"
        );
        assert!(
            !said.contains("-0.0052"),
            "never a value the user did not type: {said}"
        );
    }

    #[test]
    fn quit_asks_only_when_modified() {
        let mut a = app();
        update(&mut a, Msg::Quit);
        assert!(a.quit);
        let mut a = app();
        update(&mut a, Msg::Step(1));
        update(&mut a, Msg::Quit);
        assert!(!a.quit);
        assert_eq!(a.mode, Mode::Confirm(Confirm::Quit));
        update(&mut a, Msg::No);
        assert!(!a.quit);
        // y is no answer to it (what would it do with the edits?)
        update(&mut a, Msg::Quit);
        update(&mut a, Msg::Yes);
        assert!(!a.quit && a.mode == Mode::Confirm(Confirm::Quit));
        // d discards and quits
        update(&mut a, Msg::Discard);
        assert!(a.quit && !a.keep_edits);
    }

    #[test]
    fn ctrl_c_twice_keeps_the_edits_and_s_saves_then_quits() {
        let mut a = app();
        update(&mut a, Msg::Step(1));
        update(&mut a, Msg::Quit);
        update(&mut a, Msg::Quit);
        assert!(a.quit && a.keep_edits, "kept for R, as a SIGINT keeps them");
        // s: the save prompt; quit once written
        let mut a = app();
        a.cwd = std::path::PathBuf::from("/nonexistent-flexarm-dir");
        update(&mut a, Msg::Step(1));
        update(&mut a, Msg::Quit);
        update(&mut a, Msg::Save);
        assert!(matches!(&a.mode, Mode::Prompt(p) if p.kind == PromptKind::Save));
        let asked = update(&mut a, Msg::Enter);
        let [Effect::WriteFile(request)] = asked.as_slice() else {
            panic!("{asked:?}")
        };
        let answer = |result| {
            Msg::Written(Box::new(Written {
                request: request.clone(),
                result,
            }))
        };
        // a refused write keeps the prompt and does not quit
        update(&mut a, answer(Err(WriteError::Failed("denied".into()))));
        assert!(!a.quit && matches!(a.mode, Mode::Prompt(_)));
        update(&mut a, answer(Ok(())));
        assert!(a.quit && !a.keep_edits && !a.modified());
        // Esc in that prompt: no quit after a later save
        let mut a = app();
        update(&mut a, Msg::Step(1));
        update(&mut a, Msg::Quit);
        update(&mut a, Msg::Save);
        update(&mut a, Msg::Cancel);
        assert!(!a.quit_after_save && a.mode == Mode::Normal);
    }

    #[test]
    fn a_half_typed_value_survives_the_quit_question() {
        let mut a = app();
        update(&mut a, Msg::Step(1));
        update(&mut a, Msg::Enter);
        update(&mut a, Msg::Input('0'));
        update(&mut a, Msg::Input('.'));
        update(&mut a, Msg::Quit);
        assert_eq!(a.mode, Mode::Confirm(Confirm::Quit));
        update(&mut a, Msg::No);
        let Mode::Editing(ed) = &a.mode else {
            panic!("{:?}", a.mode)
        };
        assert_eq!(ed.text, "0.");
        update(&mut a, Msg::Input('8'));
        update(&mut a, Msg::Enter);
        assert_eq!(a.params.arm.l1, 0.8);
        // Esc too
        update(&mut a, Msg::Enter);
        update(&mut a, Msg::Input('1'));
        update(&mut a, Msg::Quit);
        update(&mut a, Msg::Cancel);
        assert!(matches!(&a.mode, Mode::Editing(ed) if ed.text == "1"));
    }

    #[test]
    fn an_entry_that_is_not_a_number_says_so() {
        let mut a = app();
        for (typed, said) in [
            (
                "0,8",
                "0,8 is not a number (the decimal point is a point: 0.8)",
            ),
            ("abc", "abc is not a number;"),
        ] {
            update(&mut a, Msg::Enter);
            for c in typed.chars() {
                update(&mut a, Msg::Input(c));
            }
            update(&mut a, Msg::Enter);
            let Mode::Editing(ed) = &a.mode else {
                panic!("{:?}", a.mode)
            };
            let e = ed.error.clone().unwrap();
            assert!(e.contains(said), "{e}");
            assert!(e.starts_with("arm.l1: "), "{e}");
            update(&mut a, Msg::Cancel);
        }
        // a number out of range is said as a range
        update(&mut a, Msg::Enter);
        for c in "-3".chars() {
            update(&mut a, Msg::Input(c));
        }
        update(&mut a, Msg::Enter);
        let Mode::Editing(ed) = &a.mode else {
            panic!("{:?}", a.mode)
        };
        assert!(!ed.error.clone().unwrap().contains("not a number"));
    }

    #[test]
    fn undo_says_what_and_redo_takes_it_forward() {
        let mut a = app();
        let l1 = a.params.arm.l1;
        update(&mut a, Msg::Step(1));
        let stepped = a.params.arm.l1;
        update(&mut a, Msg::Undo);
        assert_eq!(a.params.arm.l1, l1);
        let said = format!("{:?}", a.notice);
        assert!(
            said.contains(&format!("undone: arm.l1 {stepped} → {l1}")),
            "{said}"
        );
        assert!(said.contains("nothing more to undo; U redoes"), "{said}");
        // an extra u is taken back by U
        update(&mut a, Msg::Undo);
        assert!(format!("{:?}", a.notice).contains("nothing more to undo (U redoes)"));
        update(&mut a, Msg::Redo);
        assert_eq!(a.params.arm.l1, stepped);
        let said = format!("{:?}", a.notice);
        assert!(
            said.contains(&format!("redone: arm.l1 {l1} → {stepped}")),
            "{said}"
        );
        update(&mut a, Msg::Redo);
        assert_eq!(a.notice, Some(Notice::Info("nothing to redo".into())));
        // a new edit ends the redo
        update(&mut a, Msg::Undo);
        assert_eq!(a.redo.len(), 1);
        update(&mut a, Msg::Down);
        update(&mut a, Msg::Step(1));
        assert!(a.redo.is_empty());
    }

    #[test]
    fn an_edit_already_taken_back_is_not_undone_again() {
        let mut a = app();
        update(&mut a, Msg::Step(1));
        let stepped = a.params.clone();
        update(&mut a, Msg::Step(1));
        // as App::refuse leaves it: the parameters back, the step kept
        a.params = stepped.clone();
        update(&mut a, Msg::Undo);
        let said = format!("{:?}", a.notice);
        assert!(said.contains("undone: arm.l1 0.66 → 0.65"), "{said}");
        assert_ne!(a.params, stepped);
    }

    #[test]
    fn undoing_a_load_names_the_presets_and_redo_loads_it_again() {
        let mut a = app();
        let entry = Entry {
            label: "fig4d".to_string(),
            name: String::new(),
            description: String::new(),
            origin: Origin::Embedded("fig4d".into()),
            problem: None,
        };
        let p = crate::presets::load_embedded("fig4d").unwrap();
        update(
            &mut a,
            Msg::PresetRead(Box::new(super::super::PresetRead {
                entry,
                result: Ok(p),
            })),
        );
        assert_eq!(a.preset_label(), "fig4d");
        update(&mut a, Msg::Undo);
        assert_eq!(a.preset_label(), "fig3a");
        let said = format!("{:?}", a.notice);
        assert!(
            said.contains("undone: the load of fig4d, back to fig3a"),
            "{said}"
        );
        assert!(!a.modified());
        update(&mut a, Msg::Redo);
        assert_eq!(a.preset_label(), "fig4d");
        assert!(!a.modified());
        assert!(format!("{:?}", a.notice).contains("redone: loaded fig4d again"));
        update(&mut a, Msg::Undo);
        assert_eq!(a.preset_label(), "fig3a");
    }

    #[test]
    fn h_and_l_on_a_choice_skip_what_the_check_refuses() {
        // the exact inverse takes quintic or cycloidal profiles only
        let mut a = App::with_exact_inverse("free-motion");
        let f = crate::params::field("trajectory.joint2.profile").unwrap();
        let i = FIELDS.iter().position(|g| g.key == f.key).unwrap();
        let (panel, index) = (0..PANELS.len())
            .find_map(|p| {
                crate::tui::app::panel_fields(PANELS[p])
                    .position(|g| g.key == FIELDS[i].key)
                    .map(|n| (p, n))
            })
            .unwrap();
        a.panel = panel;
        a.field[panel] = index;
        assert_eq!(a.focused_field().key, f.key);
        let Kind::Choice(options) = f.kind else {
            panic!()
        };
        let start = f.get(&a.params).to_string();
        let mut seen = vec![start.clone()];
        for _ in 0..options.len() {
            update(&mut a, Msg::Step(1));
            let now = f.get(&a.params).to_string();
            assert!(
                !matches!(a.notice, Some(Notice::Error(_))),
                "{:?}",
                a.notice
            );
            seen.push(now);
        }
        // l goes round the allowed ones and never to cubic
        assert!(!seen.iter().any(|v| v == "cubic"), "{seen:?}");
        assert!(seen.iter().any(|v| v == "quintic"), "{seen:?}");
        assert!(seen.iter().any(|v| v == "cycloidal"), "{seen:?}");
        for _ in 0..options.len() {
            update(&mut a, Msg::Step(-1));
            assert_ne!(f.get(&a.params).to_string(), "cubic");
        }
    }

    #[test]
    fn stale_background_results_are_ignored() {
        let mut a = app();
        a.background = true;
        a.generation = 5;
        a.solved_generation = 5;
        let old = Solved {
            generation: 3,
            params: a.params.clone(),
            solution: Ok(Solution::default()),
            arm_omega1: None,
            elapsed: Duration::ZERO,
        };
        update(&mut a, Msg::Solved(Box::new(old)));
        assert_eq!(a.solution.series.len(), 2001);
    }

    #[test]
    fn the_save_prompt_shows_only_the_latest_error_and_the_status_line_none() {
        let mut a = app();
        a.cwd = std::path::PathBuf::from("/nonexistent-flexarm-dir");
        update(&mut a, Msg::Step(1));
        update(&mut a, Msg::Save);
        let asked = update(&mut a, Msg::Enter);
        let [Effect::WriteFile(request)] = asked.as_slice() else {
            panic!("one write expected, got {asked:?}");
        };
        let answer = |result| {
            Msg::Written(Box::new(Written {
                request: request.clone(),
                result,
            }))
        };
        let denied = "/sys/x.toml: cannot write: Permission denied (os error 13)";
        update(&mut a, answer(Err(WriteError::Failed(denied.to_string()))));
        let Mode::Prompt(p) = &a.mode else {
            panic!("{:?}", a.mode)
        };
        assert_eq!(p.error.as_deref(), Some(denied));
        assert_eq!(a.notice, None, "said once, in the prompt");
        // a newer error replaces it
        update(
            &mut a,
            answer(Err(WriteError::BadTarget(
                "x/y.toml: directory x does not exist".into(),
            ))),
        );
        let Mode::Prompt(p) = &a.mode else {
            panic!("{:?}", a.mode)
        };
        assert!(p
            .error
            .as_deref()
            .is_some_and(|e| e.contains("does not exist")));
        // typing a new path takes the old error away
        update(&mut a, Msg::Input('z'));
        let Mode::Prompt(p) = &a.mode else {
            panic!("{:?}", a.mode)
        };
        assert_eq!(p.error, None);
        // and leaving the prompt leaves nothing behind on the status line
        update(&mut a, answer(Err(WriteError::Failed(denied.to_string()))));
        update(&mut a, Msg::Cancel);
        assert_eq!(a.mode, Mode::Normal);
        assert_eq!(a.notice, None);
    }

    #[test]
    fn a_message_lasts_until_the_next_key() {
        let mut a = app();
        update(&mut a, Msg::Undo);
        assert_eq!(a.notice, Some(Notice::Info("nothing to undo".into())));
        // a redraw is no action: the message stays
        update(&mut a, Msg::Redraw);
        assert!(a.notice.is_some());
        // any other key is: z says nothing, so nothing is said
        update(&mut a, Msg::Zoom);
        assert_eq!(a.notice, None);
        // an error too, and a dialog opened after it does not bring it back
        a.error("old");
        update(&mut a, Msg::Help);
        update(&mut a, Msg::Cancel);
        assert_eq!(a.notice, None);
        a.error("old");
        update(&mut a, Msg::Step(1));
        update(&mut a, Msg::Quit);
        update(&mut a, Msg::No);
        assert_eq!(a.notice, None);
    }

    #[test]
    fn a_refused_entry_forgets_its_error_once_the_text_changes() {
        let mut a = app();
        update(&mut a, Msg::Enter);
        update(&mut a, Msg::Input('-'));
        update(&mut a, Msg::Enter);
        let Mode::Editing(ed) = &a.mode else {
            panic!("{:?}", a.mode)
        };
        assert!(ed.error.is_some());
        update(&mut a, Msg::Backspace);
        let Mode::Editing(ed) = &a.mode else {
            panic!("{:?}", a.mode)
        };
        assert_eq!(ed.error, None);
        assert_eq!(a.notice, None);
    }

    #[test]
    fn files_are_asked_for_not_touched() {
        let mut a = app();
        a.cwd = std::path::PathBuf::from("/nonexistent-flexarm-dir");
        assert_eq!(
            update(&mut a, Msg::OpenPicker),
            [Effect::FindPresets(a.cwd.clone())]
        );
        update(&mut a, Msg::Cancel);
        update(&mut a, Msg::Step(1));
        update(&mut a, Msg::Save);
        let asked = update(&mut a, Msg::Enter);
        let [Effect::WriteFile(request)] = asked.as_slice() else {
            panic!("one write expected, got {asked:?}");
        };
        assert_eq!(request.path, a.cwd.join("fig3a-edited.toml"));
        assert!(!request.overwrite);
        // nothing changes until the answer
        assert!(matches!(a.mode, Mode::Prompt(_)));
        assert!(a.modified());
        // the file exists: ask first
        let answer = |result| {
            Msg::Written(Box::new(Written {
                request: request.clone(),
                result,
            }))
        };
        assert!(update(&mut a, answer(Err(WriteError::Exists))).is_empty());
        assert!(matches!(a.mode, Mode::Confirm(Confirm::Overwrite { .. })));
        let again = update(&mut a, Msg::Yes);
        assert!(matches!(again.as_slice(), [Effect::WriteFile(w)] if w.overwrite));
        // written: the state takes the file's name
        update(&mut a, answer(Ok(())));
        assert_eq!(a.mode, Mode::Normal);
        assert!(!a.modified());
        assert_eq!(a.preset_label(), "fig3a-edited.toml");
    }
}
