//! Keys to messages. Only key presses count (not repeats' releases): on
//! terminals that report releases, a key would otherwise act twice.
//!
//! The same key means different things in different modes (`q` quits in the
//! main screen and is a letter in a file name), so the mapping takes the
//! [`InputMode`].

use super::app::{InputMode, Msg};
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyEventKind, KeyModifiers};

/// One line of the help overlay: the keys and what they do.
pub struct KeyHelp {
    /// The keys, as shown.
    pub keys: &'static str,
    /// What they do.
    pub action: &'static str,
}

/// Every key of the main screen, in the order the help overlay lists them.
pub const HELP: &[KeyHelp] = &[
    KeyHelp {
        keys: "Tab / Shift-Tab",
        action: "next / previous panel (or click a panel)",
    },
    KeyHelp {
        keys: "↑ ↓  or  k j",
        action: "previous / next field",
    },
    KeyHelp {
        keys: "← →  or  h l",
        action: "change the value by one step; cycle a choice",
    },
    KeyHelp {
        keys: "Shift-← →  or  H L",
        action: "ten steps",
    },
    KeyHelp {
        keys: "Enter",
        action: "type an exact value (Enter accepts, Esc cancels)",
    },
    KeyHelp {
        keys: "u",
        action: "undo the last edit (repeatable)",
    },
    KeyHelp {
        keys: "r",
        action: "reset to the loaded preset",
    },
    KeyHelp {
        keys: "[ ]",
        action: "time cursor back / forward 1 % (or click a chart)",
    },
    KeyHelp {
        keys: "{ }",
        action: "time cursor back / forward 10 %",
    },
    KeyHelp {
        keys: "Home / End",
        action: "time cursor to start / end",
    },
    KeyHelp {
        keys: "Space",
        action: "play / pause the motion in real time",
    },
    KeyHelp {
        keys: "z",
        action: "enlarge one chart / the schematic (cycles)",
    },
    KeyHelp {
        keys: "c",
        action: "compare views: 4 alphas → paper grid → vs loaded",
    },
    KeyHelp {
        keys: "g",
        action: "heat map over rx × alpha (g again or Esc: back)",
    },
    KeyHelp {
        keys: "v",
        action: "forward check: torques fed to the arm (v or Esc: back)",
    },
    KeyHelp {
        keys: "p",
        action: "preset picker: embedded and *.toml files",
    },
    KeyHelp {
        keys: "s",
        action: "save the parameters as a preset TOML",
    },
    KeyHelp {
        keys: "e",
        action: "export the run as CSV (docs/model.md §10)",
    },
    KeyHelp {
        keys: "x",
        action: "write the view on screen as an SVG figure",
    },
    KeyHelp {
        keys: "m",
        action: "mouse capture on / off (off: select text)",
    },
    KeyHelp {
        keys: "t",
        action: "dark / light theme (for the screen or projector)",
    },
    KeyHelp {
        keys: "Esc",
        action: "cancel; clear message; back: single case, all charts",
    },
    KeyHelp {
        keys: "?",
        action: "this help",
    },
    KeyHelp {
        keys: "R",
        action: "load the edits kept when flexarm was interrupted",
    },
    KeyHelp {
        keys: "Ctrl-L",
        action: "redraw the whole screen",
    },
    KeyHelp {
        keys: "Ctrl-Z",
        action: "suspend to the shell (fg comes back)",
    },
    KeyHelp {
        keys: "q  or  Ctrl-C",
        action: "quit (asks first if there are unsaved edits)",
    },
];

/// The message a key press sends in `mode`, if any.
pub fn to_msg(key: &KeyEvent, mode: InputMode) -> Option<Msg> {
    if key.kind != KeyEventKind::Press {
        return None;
    }
    let ctrl = key.modifiers.contains(KeyModifiers::CONTROL);
    let shift = key.modifiers.contains(KeyModifiers::SHIFT);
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
    // entry clears it)
    if ctrl && mode != InputMode::Text {
        return None;
    }
    match mode {
        InputMode::Text => text(key, ctrl),
        InputMode::Confirm => match key.code {
            KeyCode::Char('y') | KeyCode::Char('Y') => Some(Msg::Yes),
            KeyCode::Char('n') | KeyCode::Char('N') => Some(Msg::No),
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
        InputMode::Help => match key.code {
            KeyCode::Up | KeyCode::Char('k') => Some(Msg::Up),
            KeyCode::Down | KeyCode::Char('j') => Some(Msg::Down),
            KeyCode::PageUp => Some(Msg::PageUp),
            KeyCode::PageDown => Some(Msg::PageDown),
            _ => Some(Msg::Cancel),
        },
        InputMode::Normal => normal(key, shift),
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

fn normal(key: &KeyEvent, shift: bool) -> Option<Msg> {
    let steps = if shift { 10 } else { 1 };
    Some(match key.code {
        KeyCode::Char('q') => Msg::Quit,
        KeyCode::Char('?') => Msg::Help,
        KeyCode::Esc => Msg::Cancel,
        KeyCode::Tab => Msg::NextPanel,
        KeyCode::BackTab => Msg::PrevPanel,
        KeyCode::Up | KeyCode::Char('k') => Msg::Up,
        KeyCode::Down | KeyCode::Char('j') => Msg::Down,
        KeyCode::Left | KeyCode::Char('h') => Msg::Step(-steps),
        KeyCode::Right | KeyCode::Char('l') => Msg::Step(steps),
        KeyCode::Char('H') => Msg::Step(-10),
        KeyCode::Char('L') => Msg::Step(10),
        KeyCode::Enter => Msg::Enter,
        KeyCode::Char('[') => Msg::Cursor(-1),
        KeyCode::Char(']') => Msg::Cursor(1),
        KeyCode::Char('{') => Msg::Cursor(-10),
        KeyCode::Char('}') => Msg::Cursor(10),
        KeyCode::Home => Msg::CursorStart,
        KeyCode::End => Msg::CursorEnd,
        KeyCode::Char(' ') => Msg::TogglePlay,
        KeyCode::Char('p') => Msg::OpenPicker,
        KeyCode::Char('s') => Msg::Save,
        KeyCode::Char('e') => Msg::Export,
        KeyCode::Char('x') => Msg::Figure,
        KeyCode::Char('r') => Msg::Reset,
        KeyCode::Char('R') => Msg::LoadRecovered,
        KeyCode::Char('u') => Msg::Undo,
        KeyCode::Char('m') => Msg::ToggleMouse,
        KeyCode::Char('t') => Msg::ToggleTheme,
        KeyCode::Char('z') => Msg::Zoom,
        KeyCode::Char('c') => Msg::Compare,
        KeyCode::Char('g') => Msg::HeatMap,
        KeyCode::Char('v') => Msg::Forward,
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use ratatui::crossterm::event::KeyEventState;

    fn press(code: KeyCode, m: KeyModifiers) -> KeyEvent {
        KeyEvent {
            code,
            modifiers: m,
            kind: KeyEventKind::Press,
            state: KeyEventState::NONE,
        }
    }

    #[test]
    fn releases_are_ignored() {
        let mut k = press(KeyCode::Char('q'), KeyModifiers::NONE);
        k.kind = KeyEventKind::Release;
        assert!(to_msg(&k, InputMode::Normal).is_none());
    }

    #[test]
    fn shift_arrows_take_ten_steps_and_q_is_a_letter_in_text() {
        let k = press(KeyCode::Right, KeyModifiers::SHIFT);
        assert!(matches!(to_msg(&k, InputMode::Normal), Some(Msg::Step(10))));
        let q = press(KeyCode::Char('q'), KeyModifiers::NONE);
        assert!(matches!(to_msg(&q, InputMode::Text), Some(Msg::Input('q'))));
        let c = press(KeyCode::Char('c'), KeyModifiers::CONTROL);
        assert!(matches!(to_msg(&c, InputMode::Text), Some(Msg::Quit)));
    }

    #[test]
    fn ctrl_l_redraws_everywhere_and_no_other_ctrl_key_acts_as_its_letter() {
        let modes = [
            InputMode::Normal,
            InputMode::Text,
            InputMode::Confirm,
            InputMode::List,
            InputMode::Help,
        ];
        for mode in modes {
            let l = press(KeyCode::Char('l'), KeyModifiers::CONTROL);
            assert!(matches!(to_msg(&l, mode), Some(Msg::Redraw)), "{mode:?}");
        }
        // Ctrl-Z suspends everywhere
        for mode in modes {
            let z = press(KeyCode::Char('z'), KeyModifiers::CONTROL);
            assert!(matches!(to_msg(&z, mode), Some(Msg::Suspend)), "{mode:?}");
        }
        // in the main screen: Ctrl-R, -P, -Q, -H, -U, -S, -E do nothing
        for c in "rpqhuseymnj?".chars() {
            let k = press(KeyCode::Char(c), KeyModifiers::CONTROL);
            for mode in [InputMode::Normal, InputMode::Confirm, InputMode::List] {
                assert!(to_msg(&k, mode).is_none(), "Ctrl-{c} in {mode:?}");
            }
        }
        // in an entry Ctrl-U clears and other Ctrl letters type nothing
        let u = press(KeyCode::Char('u'), KeyModifiers::CONTROL);
        assert!(matches!(to_msg(&u, InputMode::Text), Some(Msg::ClearInput)));
        let a = press(KeyCode::Char('a'), KeyModifiers::CONTROL);
        assert!(to_msg(&a, InputMode::Text).is_none());
    }
}
