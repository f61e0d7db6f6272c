//! The update function: every change a message makes to the state, by mode.
//! Deterministic; no I/O and no computation (those are asked for as
//! [`Effect`]s).

use super::files::{preset_read, presets_found, written};
use super::jobs;
use super::views::{self, View};
use super::{
    App, Confirm, Editor, Effect, Mode, Mouse, MouseKind, Msg, Notice, Picker, Prompt, PromptKind,
    Quit, Solved, Zoom, PANELS,
};
use crate::params::{Kind, FIELDS};
use crate::presets::{Entry, Origin};
use crate::tui::view::layout::{self, Target};
use std::time::Duration;

/// Apply one message to the state, and return the effects it asks for:
/// every side effect (file I/O, a solve, a view's work, a cancel, the
/// mouse, a redraw, a suspend, quitting). `update` does none of them itself:
/// an executor performs each one and applies its answer as another message,
/// as [`crate::tui::dispatch`] does.
pub fn update(app: &mut App, msg: Msg) -> Vec<Effect> {
    let mut effects = Vec::new();
    match msg {
        Msg::Tick(dt) => tick(app, dt),
        Msg::Resize(w, h) => app.ui.size = (w, h),
        // the terminal's own keys: in any mode, no notice touched
        Msg::Redraw => effects.push(Effect::Redraw),
        Msg::Suspend => effects.push(Effect::Suspend),
        Msg::Continued => effects.push(Effect::Resume {
            mouse: app.ui.mouse_capture,
        }),
        Msg::Solved(s) => solved(app, *s, &mut effects),
        Msg::JobLost(kind, id) => jobs::lost(app, kind, id),
        Msg::Mouse(m) => mouse(app, m),
        Msg::PresetsFound(entries) => presets_found(app, entries),
        Msg::PresetRead(read) => preset_read(app, *read),
        Msg::Written(w) => {
            let saved = w.request.content.kind() == PromptKind::Save && w.result.is_ok();
            written(app, *w);
            // `s` in the quit question: saved, so quit
            if saved && app.ui.quit_after_save {
                effects.push(Effect::Quit(Quit::AsAsked));
            }
        }
        Msg::ViewsDone(d) => views::done(app, *d),
        Msg::ViewsProgress(id, done) => views::progress(app, id, done),
        msg => keyed(app, msg, &mut effects),
    }
    // whatever changed, what it needs computed is asked for
    effects.extend(jobs::reconcile(app));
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
    let (w, h) = app.ui.size;
    if (w < layout::MIN_WIDTH || h < layout::MIN_HEIGHT)
        && !named_when_too_small(&app.ui.mode, &msg)
    {
        return;
    }
    // Ctrl-C quits from anywhere, q wherever it is not typed text or closes
    // a list or the help (asking first if there are unsaved edits); in the
    // quit question a second Ctrl-C quits with the edits kept, as a signal
    // does
    if matches!(msg, Msg::Quit) && app.ui.mode != Mode::Confirm(Confirm::Quit) {
        effects.extend(app.quit_requested());
        return;
    }
    let mode = std::mem::replace(&mut app.ui.mode, Mode::Normal);
    app.ui.mode = match mode {
        Mode::Normal => {
            normal(app, msg, effects);
            // `normal` may have opened a mode; keep it
            std::mem::replace(&mut app.ui.mode, Mode::Normal)
        }
        Mode::Editing(ed) => editing(app, ed, msg),
        Mode::Prompt(pr) => prompt(app, pr, msg, effects),
        Mode::Confirm(c) => confirm(app, c, msg, effects),
        Mode::Picker(pk) => picker(app, pk, msg, effects),
        Mode::Help(scroll) => {
            // Esc, ? or q (and Enter) close it, as it says; j k ↑ ↓ PgUp
            // PgDn scroll; any other key does nothing
            let max = crate::tui::view::help::max_scroll(app.ui.size.1);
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
    if app.ui.mode == Mode::Normal {
        app.ui.quit_after_save = false;
    }
    // an export waiting for its run goes with the prompt that asked it
    if !matches!(app.ui.mode, Mode::Prompt(_)) {
        app.jobs.queued_write = None;
    }
}

fn tick(app: &mut App, dt: Duration) {
    if !app.ui.playing {
        return;
    }
    // to the end of the solved series (after T with the exact inverse,
    // whose torques settle after the motion)
    let [_, t] = app.time_span();
    app.ui.cursor_t += dt.as_secs_f64();
    if app.ui.cursor_t >= t {
        app.ui.cursor_t = t;
        app.ui.playing = false;
    }
}

/// What the prompt says while its export waits for the run.
const WAITING: &str = "the run is being computed: it is written as soon as it is in";

/// A solve's answer: its run shown, if it is not older than the one shown;
/// a failure of the newest parameters refuses them.
pub(super) fn solved(app: &mut App, s: Solved, effects: &mut Vec<Effect>) {
    // a stopped solve was replaced by a newer one: it answers nothing
    if matches!(s.solution, Err(crate::engine::SolveError::Stopped)) {
        return;
    }
    jobs::solve_answered(app, s.generation);
    if s.generation < app.results.solved_generation {
        return;
    }
    let solution = match s.solution {
        Ok(solution) => solution,
        Err(e) => {
            // only the newest request speaks for the current parameters
            if s.generation == app.jobs.generation {
                app.refuse(&e);
            }
            return;
        }
    };
    app.results.start_failure = None;
    app.results.solution = solution;
    app.results.arm_omega1 = s.arm_omega1;
    app.results.solved_params = s.params;
    app.results.solve_time = s.elapsed;
    app.results.solved_generation = s.generation;
    // an export that waited for this run
    if !app.solving() {
        if let Some((kind, path, overwrite)) = app.jobs.queued_write.take() {
            match app.write_request(kind, path, overwrite) {
                Ok(Some(effect)) => effects.push(effect),
                Ok(None) => {}
                Err(e) => {
                    if let Mode::Prompt(pr) = &mut app.ui.mode {
                        pr.error = Some(e.to_string());
                    }
                }
            }
        }
    }
}

fn normal(app: &mut App, msg: Msg, effects: &mut Vec<Effect>) {
    // a message answers the action before this key: the key's own action
    // says what it did, if anything
    app.ui.notice = None;
    // the heat map takes the arrows, Tab and Enter for its cells
    let msg = match app.ui.view {
        View::HeatMap => match views::heat_map_key(app, msg) {
            Some(msg) => msg,
            None => return,
        },
        _ => msg,
    };
    match msg {
        Msg::Quit => effects.extend(app.quit_requested()),
        Msg::Help => app.ui.mode = Mode::Help(0),
        Msg::Cancel => {
            app.ui.notice = None;
            // back to the single case, then to all its charts
            if app.ui.view == View::Single {
                app.ui.zoom = Zoom::Grid;
            } else {
                views::show(app, View::Single);
            }
        }
        Msg::Compare => views::show(app, app.ui.view.next_compare()),
        Msg::HeatMap => views::show(
            app,
            if app.ui.view == View::HeatMap {
                View::Single
            } else {
                View::HeatMap
            },
        ),
        Msg::Forward => views::show(
            app,
            if app.ui.view == View::Forward {
                View::Single
            } else {
                View::Forward
            },
        ),
        Msg::NextPanel => app.ui.panel = (app.ui.panel + 1) % PANELS.len(),
        Msg::PrevPanel => app.ui.panel = (app.ui.panel + PANELS.len() - 1) % PANELS.len(),
        Msg::Up => app.move_field(-1),
        Msg::Down => app.move_field(1),
        Msg::Step(n) => app.step(n),
        Msg::Enter => {
            let f = app.focused_field();
            if matches!(f.kind, Kind::Choice(_) | Kind::Bool) {
                // a choice is chosen, not typed
                app.info(format!("{}: ← → or h l choose: {}", f.key, f.allowed()));
            } else {
                app.ui.mode = Mode::Editing(Editor {
                    field: app.focused_index(),
                    text: f.get(&app.doc.params).to_string(),
                    error: None,
                    replace: true,
                });
            }
        }
        Msg::Cursor(n) => app.move_cursor(n),
        // the ends of the solved series: with the exact inverse −T_pre,
        // where the torques start before the motion, and T + T_post
        Msg::CursorStart => app.ui.cursor_t = app.time_span()[0],
        Msg::CursorEnd => app.ui.cursor_t = app.time_span()[1],
        Msg::TogglePlay => {
            let [t0, t1] = app.time_span();
            if !app.ui.playing && app.ui.cursor_t >= t1 - 1e-9 {
                app.ui.cursor_t = t0;
            }
            app.ui.playing = !app.ui.playing;
        }
        Msg::LoadRecovered => match app.doc.recovered.take() {
            Some(path) => {
                // named after the preset its edits were made to, if known
                let label = match &app.doc.recovered_from {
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
                    app.ui.mode = Mode::Confirm(Confirm::Discard(entry));
                } else {
                    effects.push(Effect::TakeRecovered(entry));
                }
            }
            None => app.info("no recovered edits to load"),
        },
        Msg::OpenPicker => {
            app.ui.playing = false;
            // filled in by the answer, Msg::PresetsFound
            app.ui.mode = Mode::Picker(Picker {
                entries: Vec::new(),
                selected: 0,
                error: None,
            });
            effects.push(Effect::FindPresets(app.ui.cwd.clone()));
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
                let p = app.doc.baseline.clone();
                app.accept(p);
                app.info(format!("reset to {} (u undoes)", app.preset_label()));
            } else {
                app.info("no edits to reset");
            }
        }
        Msg::Undo => app.undo(),
        Msg::Redo => app.redo(),
        Msg::WholeWindow => {
            app.ui.whole_window = !app.ui.whole_window;
            let [t0, t1] = app.time_span();
            app.ui.cursor_t = app.ui.cursor_t.clamp(t0, t1);
            let [s0, s1] = app.series_span();
            app.info(if app.ui.whole_window {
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
            app.ui.mouse_capture = !app.ui.mouse_capture;
            app.info(if app.ui.mouse_capture {
                "mouse on: click panels and charts (m: off, to select text)"
            } else {
                "mouse off: the terminal selects text (m: on)"
            });
        }
        Msg::ToggleTheme => {
            let before = app.ui.color;
            app.ui.color = crate::tui::theme::toggled(app.ui.color);
            app.info(match app.ui.color {
                _ if app.ui.color == before => {
                    "no colours (NO_COLOR or this terminal): nothing to switch"
                }
                super::ColorMode::Light => "light theme (t: dark)",
                _ => "dark theme (t: light)",
            });
        }
        Msg::Zoom => app.ui.zoom = app.ui.zoom.next(),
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
        if ed.error.take().is_some() && matches!(app.ui.notice, Some(Notice::Error(_))) {
            app.ui.notice = None;
        }
        return Mode::Editing(ed);
    }
    match msg {
        Msg::Cancel => {
            // the entry's error goes with it
            if matches!(app.ui.notice, Some(Notice::Error(_))) {
                app.ui.notice = None;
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
                    pr.error = Some(e.to_string());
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
            effects.push(Effect::Quit(Quit::AsAsked));
            Mode::Normal
        }
        // Ctrl-C again: quit as an interrupt does, the edits kept in the
        // state directory for R (the event loop writes them)
        (Msg::Quit, Confirm::Quit) => {
            effects.push(Effect::Quit(Quit::KeepingEdits));
            Mode::Normal
        }
        // s: the save prompt, and quit once it has written
        (Msg::Save, Confirm::Quit) => {
            app.ui.before_quit = None;
            app.ui.quit_after_save = true;
            let kind = PromptKind::Save;
            Mode::Prompt(Prompt {
                kind,
                text: app.default_path(kind),
                error: None,
            })
        }
        // Esc or n: stay, back in the entry or prompt the question came from
        (Msg::No | Msg::Cancel, Confirm::Quit) => match app.ui.before_quit.take() {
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
            let kept = matches!(&app.doc.recovered_from,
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
    if !app.ui.mouse_capture || app.ui.mode != Mode::Normal {
        return;
    }
    match m.target {
        Target::Field { panel, field } => match m.kind {
            MouseKind::Down => {
                app.ui.panel = panel;
                if let Some(f) = field {
                    app.ui.field[panel] = f;
                }
            }
            MouseKind::ScrollUp => {
                app.ui.panel = panel;
                app.move_field(-1);
            }
            MouseKind::ScrollDown => {
                app.ui.panel = panel;
                app.move_field(1);
            }
            MouseKind::Drag => {}
        },
        Target::Chart(t) => match m.kind {
            MouseKind::Down | MouseKind::Drag => {
                let [t0, t1] = app.time_span();
                app.ui.cursor_t = t.clamp(t0, t1);
            }
            MouseKind::ScrollUp => app.move_cursor(1),
            MouseKind::ScrollDown => app.move_cursor(-1),
        },
        Target::Nothing => {}
    }
}

#[cfg(test)]
#[path = "update_tests.rs"]
mod tests;
