//! The real binary in a pseudo-terminal: it opens the workbench on the
//! alternate screen, takes keys, quits with status 0 and leaves the terminal
//! as it found it (main screen, mouse capture off, echo back on); a panic
//! does the same.

#![cfg(unix)]

mod common;
use expectrl::process::unix::WaitStatus;
use expectrl::session::OsSession as Session;
use expectrl::Expect;
use std::num::NonZeroU16;
use std::process::Command;
use std::time::{Duration, Instant};

const ENTER_ALT: &[u8] = b"\x1b[?1049h";
const LEAVE_ALT: &[u8] = b"\x1b[?1049l";
const MOUSE_OFF: &[u8] = b"\x1b[?1000l";

fn find(hay: &[u8], needle: &[u8]) -> Option<usize> {
    hay.windows(needle.len()).rposition(|w| w == needle)
}

/// The program in its pty, with a terminal emulator reading its output so
/// that tests look at the screen, not at escape sequences.
struct Term {
    session: Session,
    screen: vt100::Parser,
    /// Every byte the program wrote.
    raw: Vec<u8>,
    done: bool,
}

impl Term {
    /// Start the binary at 120×40 in `dir` with `args` and extra environment,
    /// the pty in cooked mode with echo on (as a shell leaves it), so that
    /// the test can see that the program puts it back so.
    fn spawn(dir: &std::path::Path, args: &str, env: &[(&str, &str)]) -> Term {
        let bin = env!("CARGO_BIN_EXE_flexarm");
        let mut cmd = Command::new("sh");
        cmd.arg("-c")
            .arg(format!(
                "stty cols 120 rows 40 echo icanon && exec '{bin}' {args}"
            ))
            .current_dir(dir)
            // recovery presets of this test only
            .env("XDG_STATE_HOME", dir.join("state"))
            .env("TERM", "xterm-256color")
            .env_remove("NO_COLOR");
        for (k, v) in env {
            cmd.env(k, v);
        }
        let mut session = Session::spawn(cmd).expect("spawn in a pty");
        // the size on the pty itself too (stty in the child sets it, but a
        // default size could still win a race under load): 120×40, as the
        // screen parser below
        let _ = session.get_process_mut().set_window_size(120, 40);
        Term {
            session,
            screen: vt100::Parser::new(
                NonZeroU16::new(40).expect("rows"),
                NonZeroU16::new(120).expect("cols"),
                0,
            ),
            raw: Vec::new(),
            done: false,
        }
    }

    /// Read what is there; false once the program has closed the pty.
    fn pump(&mut self) -> bool {
        let mut buf = [0u8; 8192];
        loop {
            match self.session.try_read(&mut buf) {
                Ok(0) => {
                    self.done = true;
                    return false;
                }
                Ok(n) => {
                    self.raw.extend_from_slice(&buf[..n]);
                    self.screen.process(&buf[..n]);
                }
                Err(e) if e.kind() == std::io::ErrorKind::WouldBlock => return true,
                // Linux reports the closed pty as EIO
                Err(_) => {
                    self.done = true;
                    return false;
                }
            }
        }
    }

    fn text(&self) -> String {
        self.screen.screen().contents()
    }

    /// Wait until the screen shows `text`.
    fn wait_for(&mut self, text: &str) {
        let start = Instant::now();
        while start.elapsed() < Duration::from_secs(30) {
            let open = self.pump();
            if self.text().contains(text) {
                return;
            }
            if !open {
                break;
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        panic!("waiting for {text:?}; the screen shows:\n{}", self.text());
    }

    fn send(&mut self, keys: &str) {
        self.session.send(keys).expect("send keys");
        // let the program take them one batch at a time
        std::thread::sleep(Duration::from_millis(50));
    }

    /// Read to the end and wait for the exit status; a program still
    /// running after 30 s is killed and the test fails (never hangs).
    fn finish(&mut self) -> WaitStatus {
        let start = Instant::now();
        while !self.done && start.elapsed() < Duration::from_secs(30) {
            if self.pump() {
                std::thread::sleep(Duration::from_millis(20));
            }
        }
        if !self.done {
            let _ = self.session.get_process_mut().exit(true);
            panic!(
                "the program did not exit within 30 s; the screen shows:\n{}",
                self.text()
            );
        }
        self.session.get_process().wait().expect("wait")
    }
}

fn temp_dir(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("flexarm-pty-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

#[test]
fn keys_edit_save_and_quit_leave_the_terminal_clean() {
    let dir = temp_dir("keys");
    let mut t = Term::spawn(&dir, "tui fig4a", &[]);
    t.wait_for("Link properties");
    t.wait_for("solve");
    // the frame may still be arriving: wait for its last panel too
    t.wait_for("Inclination alpha");
    // Surface panel, alpha, +10 +10 +10 degrees
    t.send("\t\tj");
    t.send("LLL");
    t.wait_for("120.0 deg");
    t.wait_for("fig4a*");
    // help overlay and back
    t.send("?");
    t.wait_for("Keys (Esc, ? or q closes)");
    t.send("\x1b");
    // play a little, pause
    t.send(" ");
    std::thread::sleep(Duration::from_millis(300));
    t.send(" ");
    // save under the default name
    t.send("s");
    t.wait_for("Save preset");
    t.send("\r");
    t.wait_for("saved");
    // quit: saved, so no question
    t.send("q");
    let status = t.finish();
    assert!(
        matches!(status, WaitStatus::Exited(_, 0)),
        "exit status {status:?}"
    );
    let saved = dir.join("fig4a-edited.toml");
    let text = std::fs::read_to_string(&saved).expect("saved preset");
    assert!(text.contains("alpha_deg = 120.0"), "{text}");
    let enter = find(&t.raw, ENTER_ALT).expect("entered the alternate screen");
    let leave = find(&t.raw, LEAVE_ALT).expect("left the alternate screen");
    assert!(leave > enter);
    assert!(
        find(&t.raw, MOUSE_OFF).is_some_and(|k| k > enter),
        "mouse capture turned off"
    );
    assert!(
        !t.screen.screen().alternate_screen(),
        "back on the main screen"
    );
    assert!(
        t.session.get_process().get_echo().unwrap_or(false),
        "raw mode left: echo is back on"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_heat_map_is_computed_in_the_background_and_enter_loads_a_cell() {
    let dir = temp_dir("heatmap");
    let mut t = Term::spawn(&dir, "tui fig4d", &[]);
    t.wait_for("Inclination alpha");
    // the paper's grid, solved for the edited parameters
    t.send("cc");
    t.wait_for("paper grid");
    t.wait_for("the edited case");
    // the heat map: computed by the view worker while keys still work
    t.send("g");
    t.wait_for("Heat map: peak F_n");
    t.wait_for("★ lowest keeping contact:");
    t.send("\t");
    t.wait_for("peak τ1 rig [N·m]");
    // one cell up (rx 1.38 m), Enter loads it
    t.send("k");
    t.wait_for("1.38 m");
    t.send("\r");
    t.wait_for("loaded the cell rx = 1.38 m, alpha = 120 deg");
    t.wait_for("1.38 m");
    // u takes it back; nothing is edited, so q quits at once
    t.send("u");
    t.wait_for("undone: surface.rx");
    t.send("q");
    let status = t.finish();
    assert!(
        matches!(status, WaitStatus::Exited(_, 0)),
        "exit status {status:?}"
    );
    assert!(!t.screen.screen().alternate_screen());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn esc_and_an_arrow_in_one_read_are_esc_and_the_arrow() {
    // as a laggy link delivers them (tmux send-keys Escape Down): ESC ESC [ B
    let dir = temp_dir("esc-arrow");
    let mut t = Term::spawn(&dir, "tui fig3a", &[]);
    t.wait_for("Link properties");
    t.wait_for("<= l1 <=");
    t.send("\x1b\x1b[B");
    t.wait_for("<= l2 <=");
    // Esc then End: the time cursor at the end, not `[` and `F`
    t.send("\x1b\x1b[F");
    t.wait_for("t 2.000 s");
    assert!(
        !t.text().contains("fig3a*"),
        "nothing edited:\n{}",
        t.text()
    );
    t.send("q");
    let status = t.finish();
    assert!(matches!(status, WaitStatus::Exited(_, 0)), "{status:?}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn quitting_with_unsaved_edits_asks_first() {
    let dir = temp_dir("ask");
    let mut t = Term::spawn(&dir, "tui fig3a", &[]);
    t.wait_for("Link properties");
    t.send("l");
    t.wait_for("fig3a*");
    t.send("q");
    t.wait_for("unsaved edits");
    t.send("d");
    let status = t.finish();
    assert!(matches!(status, WaitStatus::Exited(_, 0)), "{status:?}");
    assert!(!t.screen.screen().alternate_screen());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn ctrl_keys_do_not_act_as_their_letters_and_ctrl_l_redraws() {
    let dir = temp_dir("ctrl");
    let mut t = Term::spawn(&dir, "tui fig3a", &[]);
    t.wait_for("Link properties");
    t.wait_for("Initial state");
    t.send("l");
    t.wait_for("fig3a*");
    // Ctrl-R (reset), Ctrl-Q (quit), Ctrl-P (picker): nothing
    t.send("\x12\x11\x10");
    std::thread::sleep(Duration::from_millis(300));
    t.pump();
    let text = t.text();
    assert!(text.contains("fig3a*"), "the edit stays:\n{text}");
    assert!(text.contains("Link properties"), "not zoomed:\n{text}");
    assert!(!text.contains("Load a preset"), "no picker:\n{text}");
    // Ctrl-L: the whole screen is drawn again (it is cleared first)
    let before = t.raw.len();
    t.send("\x0c");
    let start = Instant::now();
    while find(&t.raw[before..], b"\x1b[2J").is_none() && start.elapsed() < Duration::from_secs(10)
    {
        t.pump();
        std::thread::sleep(Duration::from_millis(20));
    }
    assert!(
        find(&t.raw[before..], b"\x1b[2J").is_some(),
        "Ctrl-L clears and repaints the screen: {:?}",
        String::from_utf8_lossy(&t.raw[before..(before + 200).min(t.raw.len())])
    );
    t.wait_for("Initial state");
    // Ctrl-C asks; the dialog says that a second Ctrl-C quits with the
    // edits kept, as an interrupt from outside keeps them, and it does
    t.send("\x03");
    t.wait_for("Ctrl-C quit, the edits kept");
    t.send("\x03");
    let status = t.finish();
    assert!(matches!(status, WaitStatus::Signaled(..)), "{status:?}");
    assert!(!t.screen.screen().alternate_screen());
    let kept = std::fs::read_dir(dir.join("state").join("flexarm"))
        .expect("the edits kept")
        .count();
    assert_eq!(kept, 1);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_dialog_open_when_the_terminal_shrinks_says_it_is_waiting() {
    let dir = temp_dir("shrink");
    let mut t = Term::spawn(&dir, "fig3a", &[]);
    t.wait_for("Link properties");
    t.send("l");
    t.wait_for("fig3a*");
    t.send("q");
    t.wait_for("unsaved edits");
    // the terminal shrinks below the minimum with the question open
    let _ = t.session.get_process_mut().set_window_size(70, 20);
    t.screen.screen_mut().set_size(
        NonZeroU16::new(20).expect("rows"),
        NonZeroU16::new(70).expect("cols"),
    );
    t.wait_for("A question is waiting");
    t.wait_for("discards");
    t.send("d");
    let status = t.finish();
    assert!(matches!(status, WaitStatus::Exited(_, 0)), "{status:?}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_typed_value_replaces_the_old_one() {
    let dir = temp_dir("replace");
    let mut t = Term::spawn(&dir, "fig3a", &[]);
    t.wait_for("Link properties");
    t.wait_for("Duration T");
    // Trajectory panel, duration 2.0 s: Enter, 3, Enter is 3.0, not 2.03
    t.send("\t\r3\r");
    t.wait_for("3.0 s");
    assert!(!t.text().contains("2.03"), "{}", t.text());
    t.send("q");
    t.wait_for("unsaved edits");
    t.send("d");
    let status = t.finish();
    assert!(matches!(status, WaitStatus::Exited(_, 0)), "{status:?}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_preset_name_alone_opens_the_workbench_on_it() {
    let dir = temp_dir("positional");
    let mut t = Term::spawn(&dir, "fig4d", &[]);
    t.wait_for("Link properties");
    t.wait_for("fig4d");
    t.send("q");
    let status = t.finish();
    assert!(matches!(status, WaitStatus::Exited(_, 0)), "{status:?}");
    assert!(!t.screen.screen().alternate_screen());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn term_dumb_is_refused_with_one_line_and_the_terminal_untouched() {
    let dir = temp_dir("dumb");
    let mut t = Term::spawn(&dir, "fig4d", &[("TERM", "dumb")]);
    let status = t.finish();
    assert!(matches!(status, WaitStatus::Exited(_, 2)), "{status:?}");
    let out = String::from_utf8_lossy(&t.raw).to_string();
    assert!(
        out.contains("TERM=dumb") && out.contains("flexarm run"),
        "{out}"
    );
    assert_eq!(out.trim_end().lines().count(), 1, "one line: {out}");
    assert!(
        find(&t.raw, ENTER_ALT).is_none(),
        "never entered the alternate screen"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// Send `signal` (e.g. "TERM") to the program in `t`'s pty.
fn kill(t: &Term, signal: &str) {
    let pid = t.session.get_process().pid().to_string();
    let status = Command::new("kill")
        .arg(format!("-{signal}"))
        .arg(&pid)
        .status()
        .expect("kill");
    assert!(status.success(), "kill -{signal} {pid}");
}

#[test]
fn a_signal_restores_the_terminal_and_keeps_the_edits_for_the_next_start() {
    for (signal, code) in [
        ("TERM", 143),
        ("HUP", 129),
        ("INT", 130),
        ("QUIT", 131),
        ("USR1", 138),
        ("ALRM", 142),
    ] {
        let dir = temp_dir(&format!("signal-{signal}"));
        let state = dir.join("state");
        let env = [("XDG_STATE_HOME", state.to_str().expect("utf-8 path"))];
        let mut t = Term::spawn(&dir, "fig4a", &env);
        t.wait_for("Link properties");
        t.wait_for("Inclination alpha");
        // Surface panel, alpha +10 degrees: an unsaved edit
        t.send("\t\tjL");
        t.wait_for("100.0 deg");
        t.wait_for("fig4a*");
        kill(&t, signal);
        let status = t.finish();
        // ended by the signal itself (the shell shows 128 + its number),
        // after the terminal was restored and the edits kept
        assert!(
            matches!(status, WaitStatus::Signaled(_, s, _) if s as i32 + 128 == code),
            "SIG{signal}: exit status {status:?}"
        );
        let enter = find(&t.raw, ENTER_ALT).expect("entered the alternate screen");
        let leave = find(&t.raw, LEAVE_ALT).expect("left the alternate screen");
        assert!(leave > enter, "SIG{signal}: left the alternate screen");
        assert!(
            find(&t.raw, MOUSE_OFF).is_some_and(|k| k > enter),
            "SIG{signal}: mouse capture off"
        );
        assert!(!t.screen.screen().alternate_screen());
        assert!(
            t.session.get_process().get_echo().unwrap_or(false),
            "SIG{signal}: raw mode left"
        );
        let text = String::from_utf8_lossy(&t.raw).to_string();
        assert!(text.contains("unsaved edits are kept in"), "{text}");
        let kept: Vec<_> = std::fs::read_dir(state.join("flexarm"))
            .expect("the state directory")
            .filter_map(Result::ok)
            .map(|e| e.path())
            .collect();
        assert_eq!(kept.len(), 1, "one recovery preset: {kept:?}");
        let preset = std::fs::read_to_string(&kept[0]).expect("readable");
        assert!(preset.contains("alpha_deg = 100.0"), "{preset}");

        // the next start offers them, and R loads them
        let mut t = Term::spawn(&dir, "fig4a", &env);
        t.wait_for("R loads");
        t.wait_for("Inclination alpha");
        t.send("R");
        t.wait_for("100.0 deg");
        // back on top of fig4a, not named after the recovery file
        t.wait_for("fig4a*");
        assert!(!t.text().contains("recovered-"), "{}", t.text());
        // the edits are fig4a's: q asks before they are lost
        t.send("q");
        t.wait_for("Quit?");
        t.send("d");
        let status = t.finish();
        assert!(matches!(status, WaitStatus::Exited(_, 0)), "{status:?}");
        // offered once
        let mut t = Term::spawn(&dir, "fig4a", &env);
        t.wait_for("Inclination alpha");
        assert!(!t.text().contains("R loads"), "{}", t.text());
        t.send("q");
        let _ = t.finish();
        let _ = std::fs::remove_dir_all(&dir);
    }
}

#[test]
fn a_panic_restores_the_terminal() {
    // the test panic is compiled into debug builds only (`cargo test`)
    if !cfg!(debug_assertions) {
        eprintln!("skipped: the panic hook is exercised in debug builds only");
        return;
    }
    let dir = temp_dir("panic");
    let mut t = Term::spawn(&dir, "tui fig3a", &[("FLEXARM_TEST_PANIC", "1")]);
    let status = t.finish();
    assert!(!matches!(status, WaitStatus::Exited(_, 0)), "{status:?}");
    let enter = find(&t.raw, ENTER_ALT).expect("entered the alternate screen");
    let leave = find(&t.raw, LEAVE_ALT).expect("left the alternate screen");
    assert!(leave > enter);
    // the panic message comes after the terminal is restored, on the main screen
    let msg = find(&t.raw, b"testing the panic hook").expect("panic message");
    assert!(msg > leave);
    assert!(!t.screen.screen().alternate_screen());
    t.wait_for("testing the panic hook");
    assert!(
        t.session.get_process().get_echo().unwrap_or(false),
        "echo back on"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_bad_preset_is_a_one_line_error_without_touching_the_terminal() {
    let dir = temp_dir("bad");
    let mut t = Term::spawn(&dir, "tui no-such-preset", &[]);
    let status = t.finish();
    assert!(matches!(status, WaitStatus::Exited(_, 2)), "{status:?}");
    assert!(find(&t.raw, ENTER_ALT).is_none());
    assert!(
        t.text().contains("no preset named `no-such-preset`"),
        "{}",
        t.text()
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// The terminal goes away with no signal at all (a closed tmux pane or a
/// dropped connection where nothing sends SIGHUP: here the pty is not even
/// the program's controlling terminal): the workbench notices the hang-up,
/// keeps the edits and ends with 129, instead of spinning in its input
/// reader for ever.
#[test]
fn a_terminal_that_goes_away_without_a_signal_ends_the_workbench() {
    use rustix::fs::{fcntl_getfl, fcntl_setfl, OFlags};
    use rustix::pty::{grantpt, openpt, ptsname, unlockpt, OpenptFlags};
    use rustix::termios::{tcsetwinsize, Winsize};
    use std::io::{Read, Write};

    let dir = temp_dir("hang-up");
    let state = dir.join("state");
    // close-on-exec: the master must not stay open in the workbench itself
    let flags = OpenptFlags::RDWR | OpenptFlags::NOCTTY | OpenptFlags::CLOEXEC;
    let master = openpt(flags).expect("a pty");
    grantpt(&master).expect("grantpt");
    unlockpt(&master).expect("unlockpt");
    let size = Winsize {
        ws_row: 40,
        ws_col: 120,
        ws_xpixel: 0,
        ws_ypixel: 0,
    };
    tcsetwinsize(&master, size).expect("pty size");
    let flags = fcntl_getfl(&master).expect("flags");
    fcntl_setfl(&master, flags | OFlags::NONBLOCK).expect("non-blocking");
    let name = ptsname(&master, Vec::new()).expect("pty name");
    let name = name.to_str().expect("utf-8 pty name").to_string();
    let tty = || {
        std::fs::OpenOptions::new()
            .read(true)
            .write(true)
            .open(&name)
            .expect("the pty's terminal side")
    };
    let mut child = Command::new(env!("CARGO_BIN_EXE_flexarm"))
        .arg("fig4a")
        .current_dir(&dir)
        .env("XDG_STATE_HOME", &state)
        .env("TERM", "xterm-256color")
        .stdin(tty())
        .stdout(tty())
        .stderr(tty())
        .spawn()
        .expect("start the workbench");
    let mut master = std::fs::File::from(master);
    let mut screen = vt100::Parser::new(
        NonZeroU16::new(40).expect("rows"),
        NonZeroU16::new(120).expect("cols"),
        0,
    );
    let mut wait_for = |master: &mut std::fs::File, text: &str| {
        let start = Instant::now();
        let mut buf = [0u8; 8192];
        while start.elapsed() < Duration::from_secs(30) {
            match master.read(&mut buf) {
                Ok(n) if n > 0 => screen.process(&buf[..n]),
                _ => std::thread::sleep(Duration::from_millis(20)),
            }
            if screen.screen().contents().contains(text) {
                return;
            }
        }
        panic!("waiting for {text:?}:\n{}", screen.screen().contents());
    };
    wait_for(&mut master, "Inclination alpha");
    // Surface panel, alpha +10 degrees: an unsaved edit
    master.write_all(b"\t\tjL").expect("keys");
    wait_for(&mut master, "fig4a*");
    drop(master);
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().expect("wait") {
            break status;
        }
        if start.elapsed() > Duration::from_secs(15) {
            let _ = child.kill();
            panic!("the workbench still runs 15 s after its terminal went away");
        }
        std::thread::sleep(Duration::from_millis(50));
    };
    // ended by the hang-up itself, after keeping the edits
    assert!(common::ended_by(&status, 1), "{status:?}");
    let kept: Vec<_> = std::fs::read_dir(state.join("flexarm"))
        .expect("the state directory")
        .filter_map(Result::ok)
        .map(|e| e.path())
        .collect();
    assert_eq!(kept.len(), 1, "one recovery preset: {kept:?}");
    let preset = std::fs::read_to_string(&kept[0]).expect("readable");
    assert!(preset.contains("alpha_deg = 100.0"), "{preset}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The state letter of process `pid` in /proc (R, S, T for stopped…).
fn process_state(pid: &str) -> Option<char> {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    // after the command's name, which is in parentheses
    stat.rsplit(')').next()?.trim().chars().next()
}

#[test]
fn ctrl_z_and_sigtstp_suspend_with_the_terminal_restored_and_sigcont_redraws() {
    let dir = temp_dir("suspend");
    let mut t = Term::spawn(&dir, "tui fig3a", &[]);
    t.wait_for("Link properties");
    t.wait_for("Initial state");
    let pid = t.session.get_process().pid().to_string();
    for how in ["Ctrl-Z", "SIGTSTP"] {
        let before = t.raw.len();
        if how == "Ctrl-Z" {
            t.send("\x1a");
        } else {
            kill(&t, "TSTP");
        }
        let start = Instant::now();
        while process_state(&pid) != Some('T') {
            assert!(
                start.elapsed() < Duration::from_secs(10),
                "{how}: not stopped"
            );
            std::thread::sleep(Duration::from_millis(20));
        }
        t.pump();
        let left = find(&t.raw[before..], LEAVE_ALT).expect("left the alternate screen");
        assert!(
            find(&t.raw[before..], b"\x1b[?1000l").is_some(),
            "{how}: mouse capture off"
        );
        assert!(!t.screen.screen().alternate_screen(), "{how}");
        // fg
        kill(&t, "CONT");
        let start = Instant::now();
        while find(&t.raw[before + left..], ENTER_ALT).is_none() {
            assert!(start.elapsed() < Duration::from_secs(10), "{how}: not back");
            t.pump();
            std::thread::sleep(Duration::from_millis(20));
        }
        t.wait_for("Link properties");
        // raw again: a key is taken at once, not at the end of a line
        t.send("?");
        t.wait_for("Keys (Esc, ? or q closes)");
        t.send("\x1b");
    }
    t.send("q");
    let status = t.finish();
    assert!(matches!(status, WaitStatus::Exited(_, 0)), "{status:?}");
    assert!(!t.screen.screen().alternate_screen());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_named_pipe_in_the_picker_or_the_state_directory_never_blocks() {
    let dir = temp_dir("fifo");
    let fifo = |path: &std::path::Path| {
        rustix::fs::mknodat(
            rustix::fs::CWD,
            path,
            rustix::fs::FileType::Fifo,
            rustix::fs::Mode::from_raw_mode(0o644),
            0,
        )
        .expect("mkfifo");
    };
    fifo(&dir.join("x.toml"));
    let state = dir.join("state").join("flexarm");
    std::fs::create_dir_all(&state).expect("state dir");
    fifo(&state.join("recovered-fig3a-20261225-0100.toml"));
    let mut t = Term::spawn(&dir, "tui fig3a", &[]);
    t.wait_for("Link properties");
    t.wait_for("Initial state");
    assert!(
        !t.text().contains("R loads"),
        "a pipe is no recovery preset"
    );
    t.send("p");
    t.wait_for("is a named pipe, not a regular file");
    t.send("\x1b");
    let start = Instant::now();
    t.send("q");
    let status = t.finish();
    assert!(matches!(status, WaitStatus::Exited(_, 0)), "{status:?}");
    assert!(start.elapsed() < Duration::from_secs(1));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn q_and_sigterm_are_answered_at_once_while_a_job_runs() {
    for ending in ["q", "TERM"] {
        let dir = temp_dir(&format!("busy-{ending}"));
        let mut t = Term::spawn(&dir, "tui fig4a", &[]);
        t.wait_for("Link properties");
        t.wait_for("Inclination alpha");
        // an edit, then the heat map: 21 × 16 cases for the view worker
        t.send("l");
        t.wait_for("fig4a*");
        t.send("g");
        let start = Instant::now();
        if ending == "q" {
            t.send("q");
            t.wait_for("unsaved edits");
            t.send("d");
        } else {
            kill(&t, "TERM");
        }
        let status = t.finish();
        let took = start.elapsed();
        assert!(took < Duration::from_secs(1), "{ending}: {took:?}");
        match ending {
            "q" => assert!(matches!(status, WaitStatus::Exited(_, 0)), "{status:?}"),
            _ => {
                assert!(matches!(status, WaitStatus::Signaled(..)), "{status:?}");
                let kept = std::fs::read_dir(dir.join("state").join("flexarm"))
                    .expect("the edits kept")
                    .count();
                assert_eq!(kept, 1);
            }
        }
        assert!(!t.screen.screen().alternate_screen());
        let _ = std::fs::remove_dir_all(&dir);
    }
}

#[test]
fn an_idle_workbench_sends_nothing() {
    let dir = temp_dir("idle");
    let mut t = Term::spawn(&dir, "tui fig3a", &[]);
    t.wait_for("Link properties");
    t.wait_for("Initial state");
    // let the first frames settle
    std::thread::sleep(Duration::from_millis(500));
    t.pump();
    let before = t.raw.len();
    std::thread::sleep(Duration::from_millis(1500));
    t.pump();
    assert_eq!(
        t.raw.len(),
        before,
        "sent while idle: {:?}",
        String::from_utf8_lossy(&t.raw[before..])
    );
    // a key is still answered at once
    t.send("?");
    t.wait_for("Keys (Esc, ? or q closes)");
    t.send("\x1b");
    t.send("q");
    let status = t.finish();
    assert!(matches!(status, WaitStatus::Exited(_, 0)), "{status:?}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_start_clears_the_screen_and_asks_only_for_clicks_and_drags() {
    let dir = temp_dir("start");
    let mut t = Term::spawn(&dir, "tui fig4d", &[]);
    t.wait_for("Link properties");
    t.wait_for("Inclination alpha");
    let start = t.raw.clone();
    t.send("q");
    let status = t.finish();
    assert!(matches!(status, WaitStatus::Exited(_, 0)), "{status:?}");
    let enter = find(&start, ENTER_ALT).expect("entered the alternate screen");
    let after = &start[enter..];
    assert!(find(after, b"\x1b[2J").is_some(), "the screen cleared");
    for on in [&b"\x1b[?1000h"[..], b"\x1b[?1002h", b"\x1b[?1006h"] {
        assert!(
            find(&start, on).is_some(),
            "{:?} asked for",
            String::from_utf8_lossy(on)
        );
    }
    for never in [&b"\x1b[?1003h"[..], b"\x1b[?1015h"] {
        assert!(
            find(&t.raw, never).is_none(),
            "{:?} asked for",
            String::from_utf8_lossy(never)
        );
    }
    // each turned off again at the end
    let tail = &t.raw[find(&t.raw, LEAVE_ALT).map_or(0, |k| k.saturating_sub(200))..];
    for off in [&b"\x1b[?1000l"[..], b"\x1b[?1002l", b"\x1b[?1006l"] {
        assert!(
            find(tail, off).is_some(),
            "{:?} turned off",
            String::from_utf8_lossy(off)
        );
    }
    // a terminal left on the alternate screen full of an old frame (a
    // dropped session), where entering it again clears nothing: the old
    // frame is put back right after the program's `?1049h`, and nothing of
    // it shows through the new first frame
    let mut stale = vt100::Parser::new(
        NonZeroU16::new(40).expect("rows"),
        NonZeroU16::new(120).expect("cols"),
        0,
    );
    let entered = enter + ENTER_ALT.len();
    stale.process(&start[..entered]);
    stale.process(b"\x1b[H");
    stale.process("#".repeat(120 * 38).as_bytes());
    stale.process(&start[entered..]);
    let screen = stale.screen().contents();
    assert!(screen.contains("Link properties"), "{screen}");
    assert!(
        !screen.contains("###"),
        "the old frame shows through:\n{screen}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
