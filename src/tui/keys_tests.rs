//! The unit tests of `keys.rs` (src/tui/keys.rs), kept apart so that the module reads as what it does.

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
    let k = press(KeyCode::Right, KeyModifiers::NONE);
    assert!(matches!(to_msg(&k, InputMode::Normal), Some(Msg::Step(1))));
    let k = press(KeyCode::Char('L'), KeyModifiers::SHIFT);
    assert!(matches!(to_msg(&k, InputMode::Normal), Some(Msg::Step(10))));
    let k = press(KeyCode::BackTab, KeyModifiers::SHIFT);
    assert!(matches!(
        to_msg(&k, InputMode::Normal),
        Some(Msg::PrevPanel)
    ));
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
    // in the main screen: Ctrl-P, -Q, -H, -U, -S, -E ... do nothing
    for c in "pqhuseymnj?dg".chars() {
        let k = press(KeyCode::Char(c), KeyModifiers::CONTROL);
        for mode in [InputMode::Normal, InputMode::Confirm, InputMode::List] {
            assert!(to_msg(&k, mode).is_none(), "Ctrl-{c} in {mode:?}");
        }
    }
    // Ctrl-R redoes in the main screen only
    let r = press(KeyCode::Char('r'), KeyModifiers::CONTROL);
    assert!(matches!(to_msg(&r, InputMode::Normal), Some(Msg::Redo)));
    assert!(to_msg(&r, InputMode::Confirm).is_none());
    // in an entry Ctrl-U clears and other Ctrl letters type nothing
    let u = press(KeyCode::Char('u'), KeyModifiers::CONTROL);
    assert!(matches!(to_msg(&u, InputMode::Text), Some(Msg::ClearInput)));
    let a = press(KeyCode::Char('a'), KeyModifiers::CONTROL);
    assert!(to_msg(&a, InputMode::Text).is_none());
}

#[test]
fn the_table_binds_each_press_once() {
    let binds: Vec<&Bind> = KEYS.iter().flat_map(|k| k.binds).collect();
    for (n, a) in binds.iter().enumerate() {
        for b in &binds[n + 1..] {
            assert!(
                !(a.code == b.code && a.mods == b.mods),
                "{:?} {:?} bound twice",
                a.code,
                a.mods
            );
        }
        // each binding sends its own message
        let key = press(a.code, a.mods);
        let sent = to_msg(&key, InputMode::Normal);
        assert_eq!(format!("{sent:?}"), format!("{:?}", Some(&a.msg)));
    }
    // every row is in --help
    let text = help_text();
    for k in KEYS {
        assert!(text.contains(k.keys) && text.contains(k.help), "{}", k.keys);
    }
}

#[test]
fn the_help_overlay_closes_on_what_it_says_and_scrolls_on_the_rest() {
    let close = [
        KeyCode::Esc,
        KeyCode::Char('?'),
        KeyCode::Char('q'),
        KeyCode::Enter,
    ];
    for code in close {
        let k = press(code, KeyModifiers::NONE);
        assert!(matches!(to_msg(&k, InputMode::Help), Some(Msg::Cancel)));
    }
    for (code, want) in [
        (KeyCode::Char('j'), "Down"),
        (KeyCode::Down, "Down"),
        (KeyCode::Char('k'), "Up"),
        (KeyCode::PageDown, "PageDown"),
        (KeyCode::PageUp, "PageUp"),
    ] {
        let k = press(code, KeyModifiers::NONE);
        assert_eq!(format!("{:?}", to_msg(&k, InputMode::Help).unwrap()), want);
    }
    let x = press(KeyCode::Char('x'), KeyModifiers::NONE);
    assert!(to_msg(&x, InputMode::Help).is_none());
}

fn ch(c: char) -> KeyEvent {
    let m = if c.is_ascii_uppercase() {
        KeyModifiers::SHIFT
    } else {
        KeyModifiers::NONE
    };
    press(KeyCode::Char(c), m)
}

fn esc_then(s: &str) -> Vec<KeyEvent> {
    let mut v = vec![press(KeyCode::Esc, KeyModifiers::NONE)];
    v.extend(s.chars().map(ch));
    v
}

fn codes(v: &[KeyEvent]) -> Vec<(KeyCode, KeyModifiers)> {
    v.iter().map(|e| (e.code, e.modifiers)).collect()
}

#[test]
fn esc_and_an_arrow_in_one_read_are_esc_and_the_arrow() {
    let esc = (KeyCode::Esc, KeyModifiers::NONE);
    let none = KeyModifiers::NONE;
    for (seq, code, mods) in [
        ("[A", KeyCode::Up, none),
        ("[B", KeyCode::Down, none),
        ("[C", KeyCode::Right, none),
        ("[D", KeyCode::Left, none),
        ("[H", KeyCode::Home, none),
        ("[F", KeyCode::End, none),
        ("OB", KeyCode::Down, none),
        ("OH", KeyCode::Home, none),
        ("[1~", KeyCode::Home, none),
        ("[4~", KeyCode::End, none),
        ("[5~", KeyCode::PageUp, none),
        ("[6~", KeyCode::PageDown, none),
        ("[Z", KeyCode::BackTab, KeyModifiers::SHIFT),
        ("[1;2C", KeyCode::Right, KeyModifiers::SHIFT),
        ("[1;5D", KeyCode::Left, KeyModifiers::CONTROL),
    ] {
        let got = repair_escapes(&esc_then(seq));
        assert_eq!(codes(&got), [esc, (code, mods)], "{seq}");
    }
    // what follows is kept
    let mut v = esc_then("[Bq");
    v.push(press(KeyCode::Esc, KeyModifiers::NONE));
    let got = codes(&repair_escapes(&v));
    assert_eq!(
        got,
        [esc, (KeyCode::Down, none), (KeyCode::Char('q'), none), esc]
    );
    // the repaired Down is what the main screen takes as Down
    let got = repair_escapes(&esc_then("[B"));
    assert!(matches!(
        to_msg(&got[1], InputMode::Normal),
        Some(Msg::Down)
    ));
}

#[test]
fn a_batch_is_read_whole_and_repaired() {
    let mut queue: std::collections::VecDeque<Event> =
        esc_then("[B").into_iter().map(Event::Key).collect();
    queue.push_back(Event::Resize(80, 24));
    queue.extend(esc_then("OA").into_iter().map(Event::Key));
    let cell = std::cell::RefCell::new(queue);
    let got = read_batch(
        || Ok(cell.borrow_mut().pop_front().unwrap()),
        || Ok(!cell.borrow().is_empty()),
    )
    .unwrap();
    let shown: Vec<String> = got
        .iter()
        .map(|e| match e {
            Event::Key(k) => format!("{:?}", k.code),
            other => format!("{other:?}"),
        })
        .collect();
    assert_eq!(shown, ["Esc", "Down", "Resize(80, 24)", "Esc", "Up"]);
}

#[test]
fn anything_else_after_esc_is_left_as_it_came() {
    for seq in [
        "[", "[x", "[1", "[9~", "O", "Ox", "[1;2;3A", "ab", "", "[1;A",
    ] {
        let v = esc_then(seq);
        assert_eq!(codes(&repair_escapes(&v)), codes(&v), "{seq:?}");
    }
    // a [ without an Esc before it is the cursor key
    let v: Vec<KeyEvent> = "[B".chars().map(ch).collect();
    assert_eq!(codes(&repair_escapes(&v)), codes(&v));
    // an Alt-Esc (Esc with a modifier) is not the start of one
    let mut v = esc_then("[B");
    v[0].modifiers = KeyModifiers::ALT;
    assert_eq!(codes(&repair_escapes(&v)), codes(&v));
}
