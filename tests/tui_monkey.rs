//! A monkey test: thousands of random key presses (Ctrl combinations
//! among them), mouse events, resizes (to the sizes where the layout changes
//! and to any size) and ticks from fixed seeds never panic, never leave
//! invalid parameters, and every screen they lead to can be drawn; and the
//! same in the compare views, the heat map and the forward check, whose
//! background answers (some of them stale) come in at random.

use flexarm::engine::Workspace;
use flexarm::tui::app::{
    compute, current, run_solve, App, ArmFrequency, Effect, Mouse, MouseKind, Msg, View, ViewsDone,
};
use flexarm::tui::theme::Capabilities;
use flexarm::tui::view::render_recorded;
use flexarm::tui::{dispatch, dispatch_with, keys, Executor, Holding};
use ratatui::backend::TestBackend;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyEventKind, KeyEventState, KeyModifiers};
use ratatui::Terminal;
use std::time::Duration;

/// xorshift64*: small, deterministic, good enough to pick keys.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

/// Characters the monkey types: every command key, digits and signs for
/// entries; no path separators, so that a save or an export it confirms can
/// only write inside its temporary directory.
const CHARS: &str = "qQ?hjklHJKLpserumzcg[]{} yYnN0123456789.-+eEaAtx_";

/// Letters the monkey presses with Ctrl: the command keys and the entry's
/// Ctrl-U, Ctrl-C (quit) and Ctrl-L (redraw).
const CTRL_CHARS: &str = "cClLuUrpqzhjklsenymRS";

/// A key press (mapped with the app's input mode, as the event loop does)
/// or any other message.
enum Event {
    Key(KeyEvent),
    /// A mouse event at (column, row): what it points at is looked up in
    /// the frame of the state it comes to ([`pointed`]).
    Mouse(MouseKind, u16, u16),
    Other(Msg),
}

/// The mouse message of an event at (`column`, `row`) on `app`'s screen,
/// as the event loop makes it: looked up in the frame drawn.
fn pointed(app: &App, kind: MouseKind, column: u16, row: u16) -> Msg {
    let area = ratatui::layout::Rect::new(0, 0, app.ui.size.0, app.ui.size.1);
    let mut buf = ratatui::buffer::Buffer::empty(area);
    let hits = render_recorded(app, area, &mut buf, Capabilities::FULL);
    Msg::Mouse(Mouse {
        kind,
        target: hits.at(column, row),
    })
}

fn key(code: KeyCode, modifiers: KeyModifiers) -> Event {
    Event::Key(KeyEvent {
        code,
        modifiers,
        kind: KeyEventKind::Press,
        state: KeyEventState::NONE,
    })
}

fn random_event(rng: &mut Rng) -> Event {
    let codes = [
        KeyCode::Tab,
        KeyCode::BackTab,
        KeyCode::Enter,
        KeyCode::Esc,
        KeyCode::Up,
        KeyCode::Down,
        KeyCode::Left,
        KeyCode::Right,
        KeyCode::Home,
        KeyCode::End,
        KeyCode::PageUp,
        KeyCode::PageDown,
        KeyCode::Backspace,
    ];
    match rng.below(100) {
        0..=51 => {
            let chars: Vec<char> = CHARS.chars().collect();
            key(
                KeyCode::Char(chars[rng.below(chars.len())]),
                KeyModifiers::NONE,
            )
        }
        52..=59 => {
            // Ctrl with a letter (Ctrl-C quits, Ctrl-L redraws, Ctrl-U
            // clears an entry; the others must do nothing), sometimes with
            // Shift or Alt too
            let chars: Vec<char> = CTRL_CHARS.chars().collect();
            let m = [
                KeyModifiers::CONTROL,
                KeyModifiers::CONTROL,
                KeyModifiers::CONTROL | KeyModifiers::SHIFT,
                KeyModifiers::CONTROL | KeyModifiers::ALT,
            ][rng.below(4)];
            key(KeyCode::Char(chars[rng.below(chars.len())]), m)
        }
        60..=89 => {
            let code = codes[rng.below(codes.len())];
            let m = [
                KeyModifiers::NONE,
                KeyModifiers::SHIFT,
                KeyModifiers::CONTROL,
            ][rng.below(3)];
            key(code, m)
        }
        90..=94 => Event::Mouse(
            [
                MouseKind::Down,
                MouseKind::Drag,
                MouseKind::ScrollUp,
                MouseKind::ScrollDown,
            ][rng.below(4)],
            rng.below(140) as u16,
            rng.below(50) as u16,
        ),
        95..=97 => Event::Other(Msg::Tick(Duration::from_millis(rng.below(400) as u64))),
        _ => {
            // the sizes where the layout changes, and any size at all
            let sizes = [
                (120, 40),
                (80, 24),
                (79, 24),
                (80, 23),
                (81, 25),
                (60, 20),
                (95, 28),
                (96, 29),
                (99, 31),
                (100, 30),
                (100, 32),
                (109, 33),
                (110, 32),
                (200, 60),
                (80, 40),
                (1, 1),
            ];
            let (w, h) = if rng.below(2) == 0 {
                sizes[rng.below(sizes.len())]
            } else {
                (1 + rng.below(260) as u16, 1 + rng.below(90) as u16)
            };
            Event::Other(Msg::Resize(w, h))
        }
    }
}

/// Solves at once, and holds the views' work for the test to answer as
/// the view worker would, late or never.
#[derive(Default)]
struct SolvesAtOnce(Holding);

impl Executor for SolvesAtOnce {
    fn execute(&mut self, effect: Effect) -> std::io::Result<Option<Msg>> {
        match effect {
            Effect::Solve(_) => self.0.inline.execute(effect),
            other => self.0.execute(other),
        }
    }
}

/// What an event was, for deciding when to draw.
enum Kind {
    Resize,
    Other,
}

fn drive(seed: u64, events: usize) {
    let dir = std::env::temp_dir().join(format!("flexarm-monkey-{seed}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let fresh = || {
        let mut a = App::with_preset("fig4d").expect("preset");
        a.ui.cwd = dir.clone();
        a
    };
    let mut app = fresh();
    let mut rng = Rng(seed);
    let mut quits = 0;
    // the solves are held, as a worker busy with them would, and the
    // newest answered now and then (an older one sometimes, which is
    // dropped or shown as not yet current)
    let mut exec = Holding::default();
    let (mut ws, mut frequency) = (Workspace::default(), ArmFrequency::default());
    for n in 0..events {
        if !exec.solves.is_empty() && rng.below(3) == 0 {
            // the newest, or now and then the one before it (answered late)
            let late = exec.solves.len() >= 2 && rng.below(5) == 0;
            let job = match late {
                true => exec.solves.remove(exec.solves.len() - 2),
                false => exec.solves.pop().expect("not empty"),
            };
            if !late {
                exec.solves.clear();
            }
            let solved = run_solve(job, &mut ws, &mut frequency);
            dispatch_with(&mut app, Msg::Solved(Box::new(solved)), &mut exec).expect("inline");
        }
        let msg = match random_event(&mut rng) {
            Event::Key(ev) => {
                let m = keys::to_msg(&ev, app.input_mode());
                // no Ctrl combination acts as its letter: only Ctrl-C,
                // Ctrl-L, Ctrl-Z (suspend, the event loop's), (in an
                // entry) Ctrl-U and (in the main screen) Ctrl-R, redo, do
                // anything
                if let (true, KeyCode::Char(c)) =
                    (ev.modifiers.contains(KeyModifiers::CONTROL), ev.code)
                {
                    let redo = "rR".contains(c) && matches!(m, Some(Msg::Redo));
                    if !"cClLuUzZ".contains(c) && !redo {
                        assert!(m.is_none(), "seed {seed}, event {n}: Ctrl-{c} gave {m:?}");
                    }
                }
                match m {
                    Some(m) => m,
                    None => continue,
                }
            }
            Event::Mouse(kind, column, row) => pointed(&app, kind, column, row),
            Event::Other(m) => m,
        };
        let msg_kind = if matches!(msg, Msg::Resize(..)) {
            Kind::Resize
        } else {
            Kind::Other
        };
        // with the effects (saves, exports, the picker's files) performed as
        // the event loop does
        dispatch_with(&mut app, msg, &mut exec).expect("inline");
        assert!(
            app.doc.params.check().is_ok(),
            "seed {seed}, event {n}: invalid params {:?}",
            app.doc.params.check()
        );
        // every screen a resize leads to is drawn, and one in 97 others
        if n % 97 == 0 || matches!(msg_kind, Kind::Resize) {
            let (w, h) = app.ui.size;
            let mut t = Terminal::new(TestBackend::new(w, h)).expect("terminal");
            t.draw(|f| f.render_widget(&app, f.area())).expect("draw");
        }
        if exec.inline.quit.take().is_some() {
            quits += 1;
            app = fresh();
            exec = Holding::default();
        }
    }
    // cheap solves were done inline throughout; the last state solves too
    dispatch(&mut app, Msg::Tick(Duration::ZERO));
    assert!(app.doc.params.check().is_ok());
    let _ = std::fs::remove_dir_all(&dir);
    eprintln!("seed {seed}: {events} events, {quits} quits");
}

#[test]
fn random_keys_never_panic_and_params_stay_valid() {
    for seed in [1, 0x5eed, 0xdead_beef] {
        drive(seed, 4000);
    }
}

/// A key press of the views: `c`, `g`, Enter, Esc, Tab, the arrows and
/// hjkl, undo, reset, help, quit and the answers of a dialog; or a resize.
fn views_event(rng: &mut Rng) -> Event {
    let chars: Vec<char> = "cgcgcghjklHLurq?yn".chars().collect();
    let codes = [
        KeyCode::Enter,
        KeyCode::Enter,
        KeyCode::Esc,
        KeyCode::Tab,
        KeyCode::BackTab,
        KeyCode::Up,
        KeyCode::Down,
        KeyCode::Left,
        KeyCode::Right,
    ];
    match rng.below(100) {
        0..=54 => key(
            KeyCode::Char(chars[rng.below(chars.len())]),
            KeyModifiers::NONE,
        ),
        55..=94 => key(codes[rng.below(codes.len())], KeyModifiers::NONE),
        _ => {
            let sizes = [
                (120, 40),
                (80, 24),
                (100, 30),
                (79, 24),
                (160, 50),
                (90, 26),
            ];
            let (w, h) = sizes[rng.below(sizes.len())];
            Event::Other(Msg::Resize(w, h))
        }
    }
}

#[test]
fn random_keys_in_the_compare_views_and_the_heat_map() {
    let dir = std::env::temp_dir().join(format!("flexarm-monkey-views-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let fresh = || {
        let mut a = App::with_preset("fig4d").expect("preset");
        // a tenth of the samples, so that the monkey's sweeps stay quick
        let mut p = a.doc.params.params().clone();
        p.trajectory.samples = 201;
        a.doc.params = p.check().expect("checked");
        a.doc.baseline = a.doc.params.clone();
        a.modify_params(|_| {}).expect("checked");
        dispatch(&mut a, Msg::Tick(Duration::ZERO));
        a.ui.cwd = dir.clone();
        a
    };
    let mut ws = Workspace::default();
    let mut seen = std::collections::HashSet::new();
    for seed in [7, 0xc0ffee] {
        let mut app = fresh();
        let mut exec = SolvesAtOnce::default();
        let mut rng = Rng(seed);
        let mut answered = 0;
        let mut forward_drawn = 0;
        let mut stale: Option<ViewsDone> = None;
        // every view once, then at random (the forward check last: the
        // monkey's keys edit in it until one leaves it, and never press v,
        // each of its answers being a simulation)
        let tour = [
            Msg::Compare,
            Msg::Compare,
            Msg::Compare,
            Msg::HeatMap,
            Msg::Forward,
        ];
        let script = tour
            .into_iter()
            .map(Some)
            .chain(std::iter::repeat_with(|| None));
        for (n, scripted) in script.take(1500).enumerate() {
            // the worker answers what is pending now and then; an answer
            // kept from an older request comes in late
            if let Some(p) = exec.0.views.pop() {
                if rng.below(4) == 0 {
                    let answer = compute(&p.work, &mut ws, &|_| true).expect("not stopped");
                    let done = ViewsDone { id: p.id, answer };
                    if rng.below(3) == 0 {
                        stale = Some(done.clone());
                    }
                    exec.0.views.clear();
                    dispatch_with(&mut app, Msg::ViewsDone(Box::new(done)), &mut exec)
                        .expect("inline");
                    answered += 1;
                } else {
                    exec.0.views.push(p);
                }
            }
            if let (Some(old), true) = (&stale, rng.below(20) == 0) {
                let old_id = old.id;
                let held = current(&app).is_some();
                dispatch_with(&mut app, Msg::ViewsDone(Box::new(old.clone())), &mut exec)
                    .expect("inline");
                // an old answer never replaces or becomes the current one
                if app.jobs.view.as_ref().is_some_and(|p| p.id != old_id) {
                    assert_eq!(current(&app).is_some(), held, "seed {seed}, event {n}");
                }
                stale = None;
            }
            let msg = match scripted {
                Some(m) => m,
                None => match views_event(&mut rng) {
                    Event::Key(ev) => match keys::to_msg(&ev, app.input_mode()) {
                        Some(m) => m,
                        None => continue,
                    },
                    Event::Mouse(kind, column, row) => pointed(&app, kind, column, row),
                    Event::Other(m) => m,
                },
            };
            dispatch_with(&mut app, msg, &mut exec).expect("inline");
            if app.ui.view == View::Forward && current(&app).is_some() {
                forward_drawn += 1;
            }
            seen.insert(app.ui.view);
            assert!(app.doc.params.check().is_ok(), "seed {seed}, event {n}");
            if n % 7 == 0 || app.ui.view != View::Single {
                let (w, h) = app.ui.size;
                let mut t = Terminal::new(TestBackend::new(w, h)).expect("terminal");
                t.draw(|f| f.render_widget(&app, f.area())).expect("draw");
            }
            if exec.0.inline.quit.take().is_some() {
                app = fresh();
                exec = SolvesAtOnce::default();
            }
        }
        assert!(answered > 0, "seed {seed}: no answer given");
        eprintln!(
            "seed {seed}: {answered} answers, views seen {seen:?}, \
             {forward_drawn} forward checks drawn"
        );
    }
    assert_eq!(seen.len(), 6, "views seen {seen:?}");
    let _ = std::fs::remove_dir_all(&dir);
}
