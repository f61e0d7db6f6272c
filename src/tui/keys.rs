//! Keys to messages. Only key presses count (not repeats' releases): on
//! terminals that report releases, a key would otherwise act twice.
//!
//! The same key means different things in different modes (`q` quits in the
//! main screen and is a letter in a file name), so the mapping takes the
//! [`InputMode`].
//!
//! The main screen's keys are one table, [`KEYS`]: each row has the keys
//! it binds and the message each sends, the text of the help overlay and
//! of `--help` ([`help_text`]), and the short labels the hint row offers
//! where they apply ([`Hint`]). The key handling of the main screen, the
//! help overlay, the hint row and `--help` are all made from it.

use super::app::{InputMode, Msg};
use ratatui::crossterm::event::{Event, KeyCode, KeyEvent, KeyEventKind, KeyModifiers};

/// Where the hint row offers a key (the key itself acts in the whole main
/// screen, as its bindings say).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum When {
    /// The single case, the compare views and the forward check, on any
    /// field.
    Fields,
    /// As [`When::Fields`], on a field that takes a number (typed).
    Number,
    /// As [`When::Fields`], on a choice (or on / off) field.
    Choice,
    /// The single case only.
    Single,
    /// A compare view.
    Compare,
    /// The forward check.
    Forward,
    /// The heat map.
    HeatMap,
    /// Everywhere in the main screen.
    Always,
    /// Edits kept from an interrupted session wait to be loaded.
    Recovered,
    /// There is something to redo.
    Redo,
}

/// What the hint row shows for a key where it applies: the key as shown,
/// a word or two, and its priority (0 is kept first where room is short).
#[derive(Debug, Clone, Copy)]
pub struct Hint {
    /// Where.
    pub when: When,
    /// The key, as the row shows it.
    pub key: &'static str,
    /// What it does there, in a word or two.
    pub label: &'static str,
    /// 0 is the most needed.
    pub priority: u8,
}

/// A key press and the message it sends in the main screen.
#[derive(Debug, Clone)]
pub struct Bind {
    /// The key.
    pub code: KeyCode,
    /// Control or Shift, as it must be held (Shift is not looked at for a
    /// letter, whose case says it, nor for Shift-Tab).
    pub mods: KeyModifiers,
    /// What it sends.
    pub msg: Msg,
}

/// One row of the key table.
#[derive(Debug, Clone)]
pub struct KeyDef {
    /// The keys, as the help overlay and `--help` show them.
    pub keys: &'static str,
    /// What they do (help overlay, `--help`).
    pub help: &'static str,
    /// The presses and their messages.
    pub binds: &'static [Bind],
    /// The hint row's labels, by where they apply.
    pub hints: &'static [Hint],
}

const NONE: KeyModifiers = KeyModifiers::NONE;
const SHIFT: KeyModifiers = KeyModifiers::SHIFT;
const CTRL: KeyModifiers = KeyModifiers::CONTROL;

const fn b(code: KeyCode, msg: Msg) -> Bind {
    Bind {
        code,
        mods: NONE,
        msg,
    }
}

const fn c(ch: char, msg: Msg) -> Bind {
    b(KeyCode::Char(ch), msg)
}

const fn ctrl(ch: char, msg: Msg) -> Bind {
    Bind {
        code: KeyCode::Char(ch),
        mods: CTRL,
        msg,
    }
}

const fn shift(code: KeyCode, msg: Msg) -> Bind {
    Bind {
        code,
        mods: SHIFT,
        msg,
    }
}

const fn h(when: When, key: &'static str, label: &'static str, priority: u8) -> Hint {
    Hint {
        when,
        key,
        label,
        priority,
    }
}

/// Every key of the main screen, in the order the help overlay lists them.
pub const KEYS: &[KeyDef] = &[
    KeyDef {
        keys: "Tab / Shift-Tab",
        help: "next / previous panel (or click a panel)",
        binds: &[
            b(KeyCode::Tab, Msg::NextPanel),
            b(KeyCode::BackTab, Msg::PrevPanel),
        ],
        hints: &[
            h(When::Fields, "Tab", "panel", 6),
            h(When::HeatMap, "Tab", "figure", 5),
        ],
    },
    KeyDef {
        keys: "↑ ↓  or  k j",
        help: "previous / next field",
        binds: &[
            b(KeyCode::Up, Msg::Up),
            c('k', Msg::Up),
            b(KeyCode::Down, Msg::Down),
            c('j', Msg::Down),
        ],
        hints: &[
            h(When::Fields, "j/k", "field", 7),
            h(When::HeatMap, "hjkl", "move", 2),
        ],
    },
    KeyDef {
        keys: "← →  or  h l",
        help: "one step; a choice: the next one the check takes",
        binds: &[
            b(KeyCode::Left, Msg::Step(-1)),
            c('h', Msg::Step(-1)),
            b(KeyCode::Right, Msg::Step(1)),
            c('l', Msg::Step(1)),
        ],
        hints: &[
            h(When::Number, "h/l", "step", 2),
            h(When::Choice, "h/l", "choose", 2),
        ],
    },
    KeyDef {
        keys: "Shift-← →  or  H L",
        help: "ten steps",
        binds: &[
            shift(KeyCode::Left, Msg::Step(-10)),
            c('H', Msg::Step(-10)),
            shift(KeyCode::Right, Msg::Step(10)),
            c('L', Msg::Step(10)),
        ],
        hints: &[],
    },
    KeyDef {
        keys: "Enter",
        help: "type an exact value (Enter accepts, Esc cancels)",
        binds: &[b(KeyCode::Enter, Msg::Enter)],
        hints: &[
            h(When::Number, "Enter", "type", 3),
            h(When::HeatMap, "Enter", "load cell", 3),
        ],
    },
    KeyDef {
        keys: "u",
        help: "undo the last edit or load, saying what (repeatable)",
        binds: &[c('u', Msg::Undo)],
        hints: &[
            h(When::Fields, "u", "undo", 4),
            h(When::HeatMap, "u", "undo", 7),
        ],
    },
    KeyDef {
        keys: "U  or  Ctrl-R",
        help: "redo what u undid (a new edit ends the redo)",
        binds: &[c('U', Msg::Redo), ctrl('r', Msg::Redo)],
        hints: &[h(When::Redo, "U", "redo", 8)],
    },
    KeyDef {
        keys: "r",
        help: "reset to the loaded preset (u undoes)",
        binds: &[c('r', Msg::Reset)],
        hints: &[],
    },
    KeyDef {
        keys: "[ ]",
        help: "time cursor back / forward 1 % (or click a chart)",
        binds: &[c('[', Msg::Cursor(-1)), c(']', Msg::Cursor(1))],
        hints: &[],
    },
    KeyDef {
        keys: "{ }",
        help: "time cursor back / forward 10 %",
        binds: &[c('{', Msg::Cursor(-10)), c('}', Msg::Cursor(10))],
        hints: &[],
    },
    KeyDef {
        keys: "Home / End",
        help: "time cursor to start / end",
        binds: &[
            b(KeyCode::Home, Msg::CursorStart),
            b(KeyCode::End, Msg::CursorEnd),
        ],
        hints: &[],
    },
    KeyDef {
        keys: "Space",
        help: "play / pause the motion in real time",
        binds: &[c(' ', Msg::TogglePlay)],
        hints: &[],
    },
    KeyDef {
        keys: "z",
        help: "enlarge one chart / the schematic (cycles)",
        binds: &[c('z', Msg::Zoom)],
        hints: &[],
    },
    KeyDef {
        keys: "c",
        help: "compare views: 4 alphas → paper grid → vs loaded",
        binds: &[c('c', Msg::Compare)],
        hints: &[
            h(When::Single, "c", "compare", 11),
            h(When::Compare, "c", "view", 2),
            h(When::HeatMap, "c", "compare", 6),
        ],
    },
    KeyDef {
        keys: "g",
        help: "heat map over rx × alpha (g again or Esc: back)",
        binds: &[c('g', Msg::HeatMap)],
        hints: &[
            h(When::Single, "g", "heat map", 12),
            h(When::HeatMap, "g/Esc", "back", 4),
        ],
    },
    KeyDef {
        keys: "v",
        help: "forward check: torques fed to the arm (v or Esc: back)",
        binds: &[c('v', Msg::Forward)],
        hints: &[h(When::Forward, "v/Esc", "back", 2)],
    },
    KeyDef {
        keys: "p",
        help: "preset picker: embedded and *.toml files",
        binds: &[c('p', Msg::OpenPicker)],
        hints: &[h(When::Fields, "p", "presets", 9)],
    },
    KeyDef {
        keys: "s",
        help: "save the parameters as a preset TOML",
        binds: &[c('s', Msg::Save)],
        hints: &[h(When::Fields, "s", "save", 10)],
    },
    KeyDef {
        keys: "e",
        help: "export the run as CSV (docs/model.md §10)",
        binds: &[c('e', Msg::Export)],
        hints: &[],
    },
    KeyDef {
        keys: "x",
        help: "write the view on screen as an SVG figure",
        binds: &[c('x', Msg::Figure)],
        hints: &[h(When::Forward, "x", "SVG", 3)],
    },
    KeyDef {
        keys: "m",
        help: "mouse capture on / off (off: select text)",
        binds: &[c('m', Msg::ToggleMouse)],
        hints: &[],
    },
    KeyDef {
        keys: "t",
        help: "dark / light theme (for the screen or projector)",
        binds: &[c('t', Msg::ToggleTheme)],
        hints: &[],
    },
    KeyDef {
        keys: "w",
        help: "exact inverse: its whole window / the motion ± T/4",
        binds: &[c('w', Msg::WholeWindow)],
        hints: &[],
    },
    KeyDef {
        keys: "Esc",
        help: "clear the message; back: single case, all charts",
        binds: &[b(KeyCode::Esc, Msg::Cancel)],
        hints: &[h(When::Compare, "Esc", "back", 3)],
    },
    KeyDef {
        keys: "?",
        help: "this help (Esc, ? or q closes it; j k scroll)",
        binds: &[c('?', Msg::Help)],
        hints: &[h(When::Always, "?", "help", 0)],
    },
    KeyDef {
        keys: "R",
        help: "load the edits kept when flexarm was interrupted",
        binds: &[c('R', Msg::LoadRecovered)],
        hints: &[h(When::Recovered, "R", "load kept edits", 1)],
    },
    KeyDef {
        keys: "Ctrl-L",
        help: "redraw the whole screen",
        binds: &[ctrl('l', Msg::Redraw)],
        hints: &[],
    },
    KeyDef {
        keys: "Ctrl-Z",
        help: "suspend to the shell (fg comes back)",
        binds: &[ctrl('z', Msg::Suspend)],
        hints: &[],
    },
    KeyDef {
        keys: "q  or  Ctrl-C",
        help: "quit; with unsaved edits it asks: save, discard or stay",
        binds: &[c('q', Msg::Quit), ctrl('c', Msg::Quit)],
        hints: &[h(When::Always, "q", "quit", 1)],
    },
];

/// The table's rows as `--help` lists them, after "Workbench keys:".
pub fn help_text() -> String {
    let mut out = String::from("Workbench keys (? in the workbench lists them too):\n");
    for k in KEYS {
        out.push_str(&format!("  {:<20} {}\n", k.keys, k.help));
    }
    out.pop();
    out
}

/// Whether `bind` is the press `key` (`ctrl`, `shift` held or not).
fn is(bind: &Bind, key: &KeyEvent) -> bool {
    let ctrl = key.modifiers.contains(CTRL);
    let shift = key.modifiers.contains(SHIFT);
    let code = match key.code {
        // Ctrl with a letter: either case
        KeyCode::Char(ch) if ctrl => KeyCode::Char(ch.to_ascii_lowercase()),
        other => other,
    };
    code == bind.code
        && ctrl == bind.mods.contains(CTRL)
        && (matches!(code, KeyCode::Char(_) | KeyCode::BackTab)
            || shift == bind.mods.contains(SHIFT))
}

/// The main screen's message for `key`, from [`KEYS`].
fn normal(key: &KeyEvent) -> Option<Msg> {
    KEYS.iter()
        .flat_map(|k| k.binds)
        .find(|bind| is(bind, key))
        .map(|bind| bind.msg.clone())
}

/// The message a key press sends in `mode`, if any.
pub fn to_msg(key: &KeyEvent, mode: InputMode) -> Option<Msg> {
    if key.kind != KeyEventKind::Press {
        return None;
    }
    let ctrl = key.modifiers.contains(KeyModifiers::CONTROL);
    if ctrl && matches!(key.code, KeyCode::Char('c') | KeyCode::Char('C')) {
        return Some(Msg::Quit);
    }
    if ctrl && matches!(key.code, KeyCode::Char('l') | KeyCode::Char('L')) {
        return Some(Msg::Redraw);
    }
    if ctrl && matches!(key.code, KeyCode::Char('z') | KeyCode::Char('Z')) {
        return Some(Msg::Suspend);
    }
    // no other Ctrl combination does what its plain key does (Ctrl-U in an
    // entry clears it; the main screen's table has Ctrl-R)
    if ctrl && !matches!(mode, InputMode::Text | InputMode::Normal) {
        return None;
    }
    match mode {
        InputMode::Text => text(key, ctrl),
        InputMode::Confirm => match key.code {
            KeyCode::Char('y') | KeyCode::Char('Y') => Some(Msg::Yes),
            KeyCode::Char('n') | KeyCode::Char('N') => Some(Msg::No),
            // the quit question's answers (other questions take neither)
            KeyCode::Char('s') | KeyCode::Char('S') => Some(Msg::Save),
            KeyCode::Char('d') | KeyCode::Char('D') => Some(Msg::Discard),
            KeyCode::Esc => Some(Msg::Cancel),
            _ => None,
        },
        InputMode::List => match key.code {
            KeyCode::Up | KeyCode::Char('k') => Some(Msg::Up),
            KeyCode::Down | KeyCode::Char('j') => Some(Msg::Down),
            KeyCode::PageUp => Some(Msg::PageUp),
            KeyCode::PageDown => Some(Msg::PageDown),
            KeyCode::Home => Some(Msg::CursorStart),
            KeyCode::End => Some(Msg::CursorEnd),
            KeyCode::Enter => Some(Msg::Enter),
            KeyCode::Esc | KeyCode::Char('q') | KeyCode::Char('p') => Some(Msg::Cancel),
            _ => None,
        },
        // as the help says: Esc, ? or q closes it (Enter too), the rest
        // scrolls or does nothing
        InputMode::Help => match key.code {
            KeyCode::Up | KeyCode::Char('k') => Some(Msg::Up),
            KeyCode::Down | KeyCode::Char('j') => Some(Msg::Down),
            KeyCode::PageUp => Some(Msg::PageUp),
            KeyCode::PageDown | KeyCode::Char(' ') => Some(Msg::PageDown),
            KeyCode::Esc | KeyCode::Enter | KeyCode::Char('?') | KeyCode::Char('q') => {
                Some(Msg::Cancel)
            }
            _ => None,
        },
        InputMode::Normal => normal(key),
    }
}

fn text(key: &KeyEvent, ctrl: bool) -> Option<Msg> {
    match key.code {
        KeyCode::Enter => Some(Msg::Enter),
        KeyCode::Esc => Some(Msg::Cancel),
        KeyCode::Backspace => Some(Msg::Backspace),
        KeyCode::Left | KeyCode::Right | KeyCode::Home | KeyCode::End => Some(Msg::InPlace),
        KeyCode::Char('u') if ctrl => Some(Msg::ClearInput),
        KeyCode::Char(_) if ctrl => None,
        KeyCode::Char(c) if !c.is_control() => Some(Msg::Input(c)),
        _ => None,
    }
}

/// Esc pressed just before an arrow, Home, End, PgUp, PgDn or Shift-Tab,
/// as a laggy link delivers it (`ESC ESC [ B` in one read), put right.
///
/// crossterm reads `ESC ESC` as one Esc and the rest of the second
/// sequence as the characters it is made of: Esc, `[`, `B` (`O` in place
/// of `[` in the terminal's application mode; digits, `;` and `~` for
/// PgUp, Home as `1~`, a modifier as `1;2B`). In `events`, the key presses
/// that came in one batch, such an Esc followed by the characters of a
/// whole sequence becomes Esc and the key the sequence stands for;
/// anything else is passed on unchanged (a `[` typed alone, or a sequence
/// cut short, stays as it came).
pub fn repair_escapes(events: &[KeyEvent]) -> Vec<KeyEvent> {
    let mut out = Vec::with_capacity(events.len());
    let mut i = 0;
    while i < events.len() {
        let e = events[i];
        out.push(e);
        i += 1;
        if e.code == KeyCode::Esc && e.modifiers.is_empty() && e.kind == KeyEventKind::Press {
            if let Some((key, used)) = sequence(&events[i..]) {
                out.push(key);
                i += used;
            }
        }
    }
    out
}

/// One terminal event and the ones already in behind it (at most 64),
/// with [`repair_escapes`] applied to the key presses among them: what the
/// input thread hands on, in order. `read` waits for an event; `ready`
/// says, without waiting, whether another one is in (crossterm's
/// `event::read` and `event::poll(Duration::ZERO)`: the events of one read
/// of the terminal are parsed together, so `ESC ESC [ B` is all there).
pub fn read_batch(
    mut read: impl FnMut() -> std::io::Result<Event>,
    mut ready: impl FnMut() -> std::io::Result<bool>,
) -> std::io::Result<Vec<Event>> {
    let mut events = vec![read()?];
    while events.len() < 64 && ready()? {
        events.push(read()?);
    }
    // the runs of key events, repaired; the rest as they came
    let mut out = Vec::with_capacity(events.len());
    let mut run: Vec<KeyEvent> = Vec::new();
    for e in events {
        match e {
            Event::Key(k) => run.push(k),
            other => {
                out.extend(repair_escapes(&run).into_iter().map(Event::Key));
                run.clear();
                out.push(other);
            }
        }
    }
    out.extend(repair_escapes(&run).into_iter().map(Event::Key));
    Ok(out)
}

/// The key the characters at the start of `rest` stand for, after an Esc
/// (`[B`, `OB`, `5~`, `1;5C`, ...), and how many events they take.
fn sequence(rest: &[KeyEvent]) -> Option<(KeyEvent, usize)> {
    let chars: Vec<char> = rest
        .iter()
        .take(8)
        .map_while(|e| match (e.code, e.kind) {
            (KeyCode::Char(ch), KeyEventKind::Press)
                if !e
                    .modifiers
                    .intersects(KeyModifiers::CONTROL | KeyModifiers::ALT) =>
            {
                Some(ch)
            }
            _ => None,
        })
        .collect();
    let (&intro, body) = chars.split_first()?;
    if intro != '[' && intro != 'O' {
        return None;
    }
    // the parameters (digits and `;`) up to the final character
    let end = body
        .iter()
        .position(|c| !(c.is_ascii_digit() || *c == ';'))?;
    let params: String = body[..end].iter().collect();
    let last = body[end];
    if intro == 'O' && !params.is_empty() {
        return None;
    }
    let mut fields = params.split(';');
    let first = fields.next().filter(|s| !s.is_empty());
    let modifier: u8 = match fields.next() {
        Some(m) => m.parse().ok()?,
        None => 1,
    };
    if fields.next().is_some() {
        return None;
    }
    let code = match (last, first) {
        ('A', None | Some("1")) => KeyCode::Up,
        ('B', None | Some("1")) => KeyCode::Down,
        ('C', None | Some("1")) => KeyCode::Right,
        ('D', None | Some("1")) => KeyCode::Left,
        ('H', None | Some("1")) => KeyCode::Home,
        ('F', None | Some("1")) => KeyCode::End,
        ('Z', None) if intro == '[' => KeyCode::BackTab,
        ('~', Some(n)) if intro == '[' => match n {
            "1" | "7" => KeyCode::Home,
            "4" | "8" => KeyCode::End,
            "5" => KeyCode::PageUp,
            "6" => KeyCode::PageDown,
            "2" => KeyCode::Insert,
            "3" => KeyCode::Delete,
            _ => return None,
        },
        _ => return None,
    };
    let bits = modifier.checked_sub(1)?;
    let mut mods = KeyModifiers::NONE;
    if bits & 1 != 0 || code == KeyCode::BackTab {
        mods |= KeyModifiers::SHIFT;
    }
    if bits & 2 != 0 {
        mods |= KeyModifiers::ALT;
    }
    if bits & 4 != 0 {
        mods |= KeyModifiers::CONTROL;
    }
    Some((KeyEvent::new(code, mods), 2 + end))
}

#[cfg(test)]
#[path = "keys_tests.rs"]
mod tests;
