//! The workbench's update logic, driven by key events as a user types them,
//! without a terminal.

mod common;
use flexarm::params::Params;
use flexarm::presets;
use flexarm::tui::app::{App, Confirm, Mode, Mouse, MouseKind, Msg, Quit, Solved};
use flexarm::tui::dispatch;
use flexarm::tui::keys;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyEventKind, KeyEventState, KeyModifiers};
use std::path::PathBuf;
use std::time::Duration;

fn key(code: KeyCode, modifiers: KeyModifiers) -> KeyEvent {
    KeyEvent {
        code,
        modifiers,
        kind: KeyEventKind::Press,
        state: KeyEventState::NONE,
    }
}

/// Press keys given as a small script: single characters, or names in
/// angle brackets (`<Tab>`, `<S-Right>`, `<Enter>`, `<Esc>`, `<Down>`, `<C-u>`).
/// How the workbench asked to quit, if a key asked it.
fn press(app: &mut App, script: &str) -> Option<Quit> {
    let mut quit = None;
    for ev in script_keys(script) {
        if let Some(msg) = keys::to_msg(&ev, app.input_mode()) {
            // with the effects (saves, exports, the picker's files) performed
            // as the event loop does
            quit = dispatch(app, msg).or(quit);
        }
    }
    quit
}

/// As [`press`], with the solves and the views' work held in `held` (as
/// a busy worker holds them) for the test to answer.
fn press_held(app: &mut App, script: &str, held: &mut flexarm::tui::Holding) {
    for ev in script_keys(script) {
        if let Some(msg) = keys::to_msg(&ev, app.input_mode()) {
            flexarm::tui::dispatch_with(app, msg, held).expect("inline");
        }
    }
}

/// The keys of a script (see [`press`]).
fn script_keys(script: &str) -> Vec<KeyEvent> {
    let mut keys = Vec::new();
    let mut rest = script;
    while !rest.is_empty() {
        let (ev, len) = if rest.starts_with('<') {
            let end = rest.find('>').expect("closing >") + 1;
            let name = &rest[1..end - 1];
            let ev = match name {
                "Tab" => key(KeyCode::Tab, KeyModifiers::NONE),
                "S-Tab" => key(KeyCode::BackTab, KeyModifiers::SHIFT),
                "Enter" => key(KeyCode::Enter, KeyModifiers::NONE),
                "Esc" => key(KeyCode::Esc, KeyModifiers::NONE),
                "Up" => key(KeyCode::Up, KeyModifiers::NONE),
                "Down" => key(KeyCode::Down, KeyModifiers::NONE),
                "Left" => key(KeyCode::Left, KeyModifiers::NONE),
                "Right" => key(KeyCode::Right, KeyModifiers::NONE),
                "S-Right" => key(KeyCode::Right, KeyModifiers::SHIFT),
                "S-Left" => key(KeyCode::Left, KeyModifiers::SHIFT),
                "End" => key(KeyCode::End, KeyModifiers::NONE),
                "BS" => key(KeyCode::Backspace, KeyModifiers::NONE),
                "C-u" => key(KeyCode::Char('u'), KeyModifiers::CONTROL),
                "C-c" => key(KeyCode::Char('c'), KeyModifiers::CONTROL),
                other => panic!("unknown key <{other}>"),
            };
            (ev, end)
        } else {
            let c = rest.chars().next().expect("a char");
            let m = if c.is_ascii_uppercase() {
                KeyModifiers::SHIFT
            } else {
                KeyModifiers::NONE
            };
            (key(KeyCode::Char(c), m), c.len_utf8())
        };
        keys.push(ev);
        rest = &rest[len..];
    }
    keys
}

/// A mouse event at (`column`, `row`), pointing at what the frame of
/// `app` drawn now has there, as the event loop looks it up.
fn mouse(app: &mut App, kind: MouseKind, column: u16, row: u16) {
    let area = ratatui::layout::Rect::new(0, 0, app.ui.size.0, app.ui.size.1);
    let mut buf = ratatui::buffer::Buffer::empty(area);
    let hits = flexarm::tui::view::render_recorded(
        app,
        area,
        &mut buf,
        flexarm::tui::theme::Capabilities::FULL,
    );
    let target = hits.at(column, row);
    dispatch(app, Msg::Mouse(Mouse { kind, target }));
}

#[test]
fn a_preset_that_cannot_be_loaded_says_why_on_enter() {
    let dir = temp_dir("broken");
    std::fs::write(dir.join("broken.toml"), "[arm]\nl1 = \"long\"\n").unwrap();
    let mut app = App::with_preset("fig3a").unwrap();
    app.ui.cwd = dir.clone();
    press(&mut app, "p<End><Enter>");
    let Mode::Picker(pk) = &app.ui.mode else {
        panic!("the picker stays open: {:?}", app.ui.mode)
    };
    let e = pk.error.as_deref().expect("a reason");
    assert!(e.starts_with("broken.toml cannot be loaded: "), "{e}");
    assert!(e.contains("arm.l1"), "{e}");
    assert_eq!(app.preset_label(), "fig3a", "nothing loaded");
    // the reason is about that entry: moving away leaves it
    press(&mut app, "k");
    let Mode::Picker(pk) = &app.ui.mode else {
        panic!("{:?}", app.ui.mode)
    };
    assert_eq!(pk.error, None);
    let _ = std::fs::remove_dir_all(&dir);
}

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("flexarm-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

#[test]
fn raising_alpha_from_90_to_120_on_fig4a_changes_the_summary_as_the_engine_says() {
    let mut app = App::with_preset("fig4a").unwrap();
    let before = app.results.solution.summary.clone();
    assert_eq!(app.doc.params.surface.alpha_deg, 90.0);
    // to the Surface panel, down to alpha, three times ten steps of 1 degree
    press(&mut app, "<Tab><Tab>j");
    assert_eq!(app.focused_field().key, "surface.alpha_deg");
    press(&mut app, "<S-Right>L<S-Right>");
    dispatch(&mut app, Msg::Tick(Duration::ZERO));
    assert_eq!(app.doc.params.surface.alpha_deg, 120.0);

    let mut expected = presets::load_embedded("fig4a").unwrap();
    expected.surface.alpha_deg = 120.0;
    assert_eq!(app.doc.params, expected);
    let sol = common::solve(&expected);
    assert_eq!(app.results.solution.summary, sol.summary);
    assert_eq!(app.results.solution.series, sol.series);
    assert_ne!(app.results.solution.summary, before);
    // fig4d is the same case (rx = 1.4, alpha = 120)
    let fig4d = common::solve(&presets::load_embedded("fig4d").unwrap());
    assert_eq!(app.results.solution.summary, fig4d.summary);
    // the paper's conclusion 2: separation only at 120 degrees
    assert_eq!(before.contact_intervals.len(), 1);
    assert!(app.results.solution.summary.contact_intervals.len() >= 2);
    assert!(app.modified());

    // undo takes the three edits back one by one
    press(&mut app, "u");
    assert_eq!(app.doc.params.surface.alpha_deg, 110.0);
    press(&mut app, "uu");
    dispatch(&mut app, Msg::Tick(Duration::ZERO));
    assert_eq!(app.doc.params, presets::load_embedded("fig4a").unwrap());
    assert_eq!(app.results.solution.summary, before);
    assert!(!app.modified());
    press(&mut app, "u");
    assert_eq!(app.doc.params.surface.alpha_deg, 90.0);
}

#[test]
fn an_in_range_value_whose_run_is_not_finite_is_undone() {
    let mut app = App::with_preset("fig4a").unwrap();
    let before = app.doc.params.clone();
    let series = app.results.solution.series.clone();
    // Link panel, fifth field: EI2; 1e-200 N·m², which overflows the run,
    // is outside its range and refused as it is typed
    press(&mut app, "jjjj<Enter><C-u>1e-200<Enter>");
    assert_eq!(app.doc.params, before, "the edit is not made");
    assert!(
        app.doc.history.is_empty(),
        "and not left in the undo history"
    );
    assert_eq!(
        app.results.solution.series, series,
        "the charts keep the last run"
    );
    let shown = format!("{:?}", app.ui.notice);
    assert!(shown.contains("out of range"), "{shown}");
    press(&mut app, "<Esc>");
    assert_eq!(app.ui.mode, Mode::Normal);
    // a workbench that would open on parameters that pass the check but
    // cannot be computed (the exact inverse of so soft a link) refuses to
    // start, saying why
    let mut set = common::EXACT.to_vec();
    set.push("arm.ei2=0.05");
    let bad = common::preset("fig4a", &set);
    let refused = App::new(
        bad.check().expect("passes the check"),
        flexarm::presets::Origin::Embedded("fig4a".into()),
    );
    let why = refused.start_error().expect("refused").to_string();
    assert!(
        why.contains("the exact inverse") && why.contains("cannot be computed"),
        "{why}"
    );
    assert!(app.start_error().is_none());
    // the workbench goes on working
    press(&mut app, "l");
    assert!((app.doc.params.arm.ei2 - (1.831 + 0.1)).abs() < 1e-12);
}

#[test]
fn an_invalid_typed_value_leaves_params_unchanged() {
    let mut app = App::with_preset("fig4a").unwrap();
    let before = app.doc.params.clone();
    press(&mut app, "<Tab><Tab>j<Enter><C-u>abc<Enter>");
    assert_eq!(app.doc.params, before);
    match &app.ui.mode {
        Mode::Editing(ed) => {
            let e = ed.error.as_deref().unwrap();
            assert!(e.contains("surface.alpha_deg: abc is not a number"), "{e}");
        }
        other => panic!("still editing expected, got {other:?}"),
    }
    // out of range, then fixed
    press(&mut app, "<C-u>180<Enter>");
    assert_eq!(app.doc.params, before);
    press(&mut app, "<C-u>100<Enter>");
    assert_eq!(app.ui.mode, Mode::Normal);
    assert_eq!(app.doc.params.surface.alpha_deg, 100.0);
    // Esc cancels an entry
    press(&mut app, "<Enter><C-u>95<Esc>");
    assert_eq!(app.doc.params.surface.alpha_deg, 100.0);
    assert_eq!(app.ui.mode, Mode::Normal);
    assert!(app.doc.params.check().is_ok());
}

#[test]
fn stepping_past_a_limit_stops_inside_and_says_so() {
    let mut app = App::with_preset("fig4a").unwrap();
    press(&mut app, "<Tab><Tab>j");
    for _ in 0..10 {
        press(&mut app, "L");
    }
    assert_eq!(app.doc.params.surface.alpha_deg, 170.0);
    // alpha < 180 (open): ten more degrees would leave the range, so the
    // value stays at the last one inside, with a word why
    press(&mut app, "L");
    assert_eq!(app.doc.params.surface.alpha_deg, 170.0);
    assert!(
        matches!(app.ui.notice, Some(flexarm::tui::app::Notice::Info(ref e)) if e.contains("at its limit") && e.contains("alpha_deg < 180")),
        "{:?}",
        app.ui.notice
    );
}

#[test]
fn saving_again_to_the_same_file_lists_what_it_now_holds() {
    let dir = std::env::temp_dir().join(format!("flexarm-resave-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let mut app = App::with_preset("fig4a").unwrap();
    app.ui.cwd = dir.clone();
    // Surface panel, alpha: 90 → 91, saved; 91 → 92, saved to the same file
    press(&mut app, "<Tab><Tab>jl");
    press(&mut app, "s<C-u>case<Enter>");
    let path = dir.join("case.toml");
    let first = std::fs::read_to_string(&path).unwrap();
    assert!(
        first.contains("edited: surface.alpha_deg = 91.0"),
        "{first}"
    );
    press(&mut app, "l");
    press(&mut app, "s<Enter>");
    if matches!(app.ui.mode, Mode::Confirm(_)) {
        press(&mut app, "y");
    }
    let second = std::fs::read_to_string(&path).unwrap();
    assert!(second.contains("alpha_deg = 92.0"), "{second}");
    assert!(
        second.contains("edited: surface.alpha_deg = 92.0"),
        "{second}"
    );
    assert!(!second.contains("91.0"), "no stale value: {second}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn esc_on_a_refused_entry_takes_its_error_away() {
    let mut app = App::with_preset("fig4a").unwrap();
    press(&mut app, "<Tab><Tab>j<Enter>200<Enter>");
    assert!(matches!(
        app.ui.notice,
        Some(flexarm::tui::app::Notice::Error(_))
    ));
    press(&mut app, "<Esc>");
    assert_eq!(app.ui.mode, Mode::Normal);
    assert_eq!(app.ui.notice, None, "no stale error");
}

#[test]
fn a_preset_is_saved_as_toml() {
    let dir = std::env::temp_dir().join(format!("flexarm-toml-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let mut app = App::with_preset("fig3a").unwrap();
    app.ui.cwd = dir.clone();
    press(&mut app, "l");
    // no extension: .toml is added
    press(&mut app, "s<C-u>mine<Enter>");
    assert!(dir.join("mine.toml").is_file(), "{:?}", app.ui.notice);
    // another extension: refused, with the reason, nothing written
    press(&mut app, "l");
    press(&mut app, "s<C-u>other.txt<Enter>");
    assert!(
        matches!(&app.ui.mode, Mode::Prompt(p) if p.error.as_deref().is_some_and(|e| e.contains(".toml")))
    );
    assert!(!dir.join("other.txt").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_typed_value_replaces_the_old_one_and_arrows_edit_it_in_place() {
    let mut app = App::with_preset("fig3a").unwrap();
    // Trajectory panel: duration 2.0 s
    press(&mut app, "<Tab>");
    assert_eq!(app.focused_field().key, "trajectory.duration");
    press(&mut app, "<Enter>3<Enter>");
    assert_eq!(
        app.doc.params.trajectory.duration, 3.0,
        "3, not 2.03 or 3.03"
    );
    // an arrow keeps the value and edits it in place
    press(&mut app, "<Enter><Right>5<Enter>");
    assert_eq!(app.doc.params.trajectory.duration, 3.05);
    // Backspace edits in place too
    press(&mut app, "<Enter><BS>1<Enter>");
    assert_eq!(app.doc.params.trajectory.duration, 3.01);
    // a choice field is chosen with h/l, not typed
    press(&mut app, "jj");
    assert_eq!(app.focused_field().key, "trajectory.joint1.profile");
    press(&mut app, "<Enter>");
    assert_eq!(app.ui.mode, Mode::Normal, "no text entry for a choice");
    assert!(
        matches!(app.ui.notice, Some(flexarm::tui::app::Notice::Info(ref e)) if e.contains("cycloidal, cubic, quintic, septic")),
        "{:?}",
        app.ui.notice
    );
}

#[test]
fn enums_cycle_and_reset_returns_to_the_preset() {
    let mut app = App::with_preset("fig3a").unwrap();
    // Trajectory panel, joint 1 profile
    press(&mut app, "<Tab>jj");
    assert_eq!(app.focused_field().key, "trajectory.joint1.profile");
    press(&mut app, "l");
    assert_eq!(
        app.doc.params.trajectory.joint1.profile,
        flexarm::params::Profile::Cubic
    );
    press(&mut app, "r");
    assert_eq!(app.doc.params, app.doc.baseline);
    // reset is an edit too: undo brings the change back
    press(&mut app, "u");
    assert_eq!(
        app.doc.params.trajectory.joint1.profile,
        flexarm::params::Profile::Cubic
    );
}

#[test]
fn save_then_reload_through_the_picker_and_export_csv() {
    let dir = temp_dir("save");
    let mut app = App::with_preset("fig4a").unwrap();
    app.ui.cwd = dir.clone();
    press(&mut app, "<Tab><Tab>jLL");
    let edited = app.doc.params.clone();
    press(&mut app, "s");
    match &app.ui.mode {
        Mode::Prompt(p) => assert_eq!(p.text, "fig4a-edited.toml"),
        other => panic!("{other:?}"),
    }
    press(&mut app, "<Enter>");
    let path = dir.join("fig4a-edited.toml");
    assert!(path.is_file());
    assert!(!app.modified(), "saved: no unsaved edits");
    let back = Params::from_toml_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    // marked as edited and described by its change, not passed off as fig4a
    assert_eq!(back.name, "Fig. 4a, edited");
    assert_eq!(
        back.description,
        "Paper case: rx = 1.4 m, alpha = 90 deg; edited: surface.alpha_deg = 110.0"
    );
    let edited = Params {
        name: back.name.clone(),
        description: back.description.clone(),
        ..edited.params().clone()
    };
    assert_eq!(back, edited);

    // saving again asks before overwriting; n closes the prompt, so the
    // next key is not typed into the file name
    press(&mut app, "s<Enter>");
    assert!(matches!(
        app.ui.mode,
        Mode::Confirm(Confirm::Overwrite { .. })
    ));
    press(&mut app, "n");
    assert_eq!(app.ui.mode, Mode::Normal);
    assert!(format!("{:?}", app.ui.notice).contains("not overwritten"));

    // load another preset, then the saved file from the picker
    let mut other = App::with_preset("fig3a").unwrap();
    other.ui.cwd = dir.clone();
    press(&mut other, "p");
    let Mode::Picker(pk) = &other.ui.mode else {
        panic!("picker expected")
    };
    let k = pk
        .entries
        .iter()
        .position(|e| e.label == "fig4a-edited.toml")
        .expect("the saved file is listed");
    assert_eq!(pk.entries.len(), presets::EMBEDDED.len() + 1);
    for _ in 0..k {
        press(&mut other, "j");
    }
    press(&mut other, "<Enter>");
    assert_eq!(other.ui.mode, Mode::Normal);
    assert_eq!(other.doc.params, edited);
    assert_eq!(other.preset_label(), "fig4a-edited.toml");

    // export
    press(&mut other, "e");
    match &other.ui.mode {
        // beside the preset file that is loaded
        Mode::Prompt(p) => assert_eq!(p.text, dir.join("fig4a-edited.csv").display().to_string()),
        m => panic!("{m:?}"),
    }
    press(&mut other, "<Enter>");
    let csv = std::fs::read_to_string(dir.join("fig4a-edited.csv")).unwrap();
    let mut lines = csv.lines();
    // the header is the spec's list of §10, written out here
    assert_eq!(
        lines.next().unwrap(),
        "t,theta1,theta2,dtheta1,dtheta2,ddtheta1,ddtheta2,tip_x,tip_y,gap,contact,\
         force_n,force_x,force_y,tau1_rigid,tau2_rigid,tau1_flex,tau2_flex,w_mid,w_max"
    );
    assert_eq!(lines.count(), 2001);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn saving_keeps_the_users_own_text_and_a_failed_save_changes_nothing() {
    let dir = temp_dir("owntext");
    let path = dir.join("mine.toml");
    let mut mine = presets::load_embedded("fig4a").unwrap();
    mine.name = "My experiment".into();
    mine.description = "stiff wall, hand-tuned".into();
    std::fs::write(&path, mine.to_toml_string()).unwrap();
    let (p, origin) = presets::load(path.to_str().unwrap()).unwrap();
    let mut app = App::new(p.check().unwrap(), origin);
    app.ui.cwd = dir.clone();
    // a failed save first: nothing about the parameters changes
    press(&mut app, "l");
    let edited = app.doc.params.clone();
    press(&mut app, "s<C-u>");
    for c in "no-such-dir/x.toml".chars() {
        press(&mut app, &c.to_string());
    }
    press(&mut app, "<Enter>");
    assert_eq!(
        app.doc.params, edited,
        "a failed save leaves the parameters alone"
    );
    press(&mut app, "<Esc>");
    // saving back to its own file keeps name and description
    press(&mut app, "s<Enter>y");
    let back = Params::from_toml_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    assert_eq!(back.name, "My experiment");
    assert_eq!(back.description, "stiff wall, hand-tuned");
    assert_eq!(back, edited);
    // saved again elsewhere after another edit: marked, the old text kept
    press(&mut app, "l");
    press(&mut app, "s<C-u>");
    for c in "copy.toml".chars() {
        press(&mut app, &c.to_string());
    }
    press(&mut app, "<Enter>");
    let copy =
        Params::from_toml_str(&std::fs::read_to_string(dir.join("copy.toml")).unwrap()).unwrap();
    assert_eq!(copy.name, "My experiment, edited");
    assert!(
        copy.description
            .starts_with("stiff wall, hand-tuned; edited: arm.l1 = 0.67"),
        "{}",
        copy.description
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_bad_save_path_is_reported_and_nothing_written() {
    let dir = temp_dir("badsave");
    let mut app = App::with_preset("fig4a").unwrap();
    app.ui.cwd = dir.clone();
    press(&mut app, "s<C-u>no-such-dir");
    // type a separator through the script as a plain char
    dispatch(&mut app, Msg::Input('/'));
    press(&mut app, "x.toml<Enter>");
    match &app.ui.mode {
        Mode::Prompt(p) => assert!(p.error.as_deref().unwrap().contains("does not exist")),
        m => panic!("{m:?}"),
    }
    press(&mut app, "<Esc>");
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 0);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn loading_over_edits_asks_first() {
    let dir = temp_dir("discard");
    let mut app = App::with_preset("fig3a").unwrap();
    app.ui.cwd = dir.clone();
    press(&mut app, "l");
    press(&mut app, "pj<Enter>");
    assert!(matches!(app.ui.mode, Mode::Confirm(Confirm::Discard(_))));
    press(&mut app, "n");
    assert_eq!(app.preset_label(), "fig3a");
    press(&mut app, "pj<Enter>y");
    assert_eq!(app.preset_label(), "fig3b");
    assert!(!app.modified());
    // loading is undoable: u goes back to fig3a with its edit
    let fig3b = app.doc.params.clone();
    press(&mut app, "u");
    assert_eq!(app.preset_label(), "fig3a");
    assert!(app.modified(), "fig3a with the edit made before loading");
    assert_ne!(app.doc.params, fig3b);
    press(&mut app, "u");
    assert!(!app.modified(), "and one more u undoes that edit");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn quit_with_edits_asks_and_ctrl_c_twice_quits() {
    let mut app = App::with_preset("fig3a").unwrap();
    assert_eq!(press(&mut app, "l<C-c>"), None);
    assert_eq!(app.ui.mode, Mode::Confirm(Confirm::Quit));
    assert_eq!(press(&mut app, "<C-c>"), Some(Quit::KeepingEdits));
}

#[test]
fn cursor_keys_and_mouse() {
    let mut app = App::with_preset("fig3a").unwrap();
    dispatch(&mut app, Msg::Resize(120, 40));
    press(&mut app, "]]}");
    assert!((app.ui.cursor_t - 0.24).abs() < 1e-12);
    press(&mut app, "[");
    assert!((app.ui.cursor_t - 0.22).abs() < 1e-12);
    press(&mut app, "<End>");
    assert_eq!(app.cursor_index(), 2000);
    // a click in the middle of the force chart's plot
    let screen =
        flexarm::tui::view::layout::screen(ratatui::layout::Rect::new(0, 0, 120, 40), &app);
    let (_, r) = screen.charts[0];
    let plot = flexarm::tui::view::layout::plot_area(r);
    mouse(
        &mut app,
        MouseKind::Down,
        plot.x + plot.width / 2,
        plot.y + 1,
    );
    assert!((app.ui.cursor_t - 1.0).abs() < 0.1, "{}", app.ui.cursor_t);
    // a click on the Surface panel's third field
    let sp = screen.panels[2].rect;
    mouse(&mut app, MouseKind::Down, sp.x + 3, sp.y + 3);
    assert_eq!(app.focused_field().key, "surface.stiffness");
    // mouse capture off: clicks do nothing
    press(&mut app, "m");
    assert!(!app.ui.mouse_capture);
    mouse(&mut app, MouseKind::Down, sp.x + 3, sp.y + 1);
    assert_eq!(app.focused_field().key, "surface.stiffness");
}

#[test]
fn playback_runs_in_real_time_and_stops_at_the_end() {
    let mut app = App::with_preset("fig3a").unwrap();
    press(&mut app, " ");
    assert!(app.ui.playing);
    dispatch(&mut app, Msg::Tick(Duration::from_millis(250)));
    assert!((app.ui.cursor_t - 0.25).abs() < 1e-12);
    press(&mut app, " ");
    assert!(!app.ui.playing);
    dispatch(&mut app, Msg::Tick(Duration::from_millis(250)));
    assert!((app.ui.cursor_t - 0.25).abs() < 1e-12);
}

#[test]
fn solves_are_left_to_the_worker_and_results_applied() {
    let mut app = App::with_preset("fig4a").unwrap();
    // the solves held, as a busy worker holds them
    let mut held = flexarm::tui::Holding::default();
    for msg in [Msg::NextPanel, Msg::NextPanel, Msg::Down, Msg::Step(10)] {
        flexarm::tui::dispatch_with(&mut app, msg, &mut held).expect("inline");
    }
    assert!(app.solving());
    assert_eq!(app.results.solved_params.surface.alpha_deg, 90.0);
    let job = held.solves.pop().expect("a solve asked for");
    assert_eq!(job.params, app.doc.params);
    let p = app.doc.params.clone();
    let s = Solved {
        generation: job.generation,
        solution: Ok(common::solve(&p)),
        arm_omega1: None,
        params: p,
        elapsed: Duration::from_millis(2),
    };
    dispatch(&mut app, Msg::Solved(Box::new(s)));
    assert!(!app.solving());
    assert_eq!(app.results.solved_params.surface.alpha_deg, 100.0);
}

#[test]
fn ctrl_c_quits_from_every_mode() {
    for script in ["?", "p", "s", "e", "<Enter>"] {
        let mut app = App::with_preset("fig3a").unwrap();
        press(&mut app, script);
        assert_ne!(app.ui.mode, Mode::Normal, "{script}");
        assert!(press(&mut app, "<C-c>").is_some(), "Ctrl-C after {script}");
    }
    // with edits it asks, from a dialog too
    let mut app = App::with_preset("fig3a").unwrap();
    press(&mut app, "ls<C-c>");
    assert_eq!(app.ui.mode, Mode::Confirm(Confirm::Quit));
    assert_eq!(press(&mut app, "n"), None);
}

#[test]
fn x_writes_the_view_on_screen_as_svg_next_to_the_csv_and_names_it() {
    let dir = temp_dir("figure");
    let mut app = App::with_preset("fig4d").unwrap();
    app.ui.cwd = dir.clone();
    // each view has its own default name, beside where e writes the CSV
    for (keys, name, panels) in [
        ("", "fig4d.svg", 4),
        ("c", "fig4d-alphas.svg", 3),
        ("c", "fig4d-grid.svg", 6),
    ] {
        press(&mut app, keys);
        press(&mut app, "x");
        match &app.ui.mode {
            Mode::Prompt(p) => assert_eq!(p.text, name),
            other => panic!("{other:?}"),
        }
        press(&mut app, "<Enter>");
        assert_eq!(app.ui.mode, Mode::Normal, "{name}: the prompt closes");
        let notice = format!("{:?}", app.ui.notice);
        assert!(
            notice.contains(&format!("figure written to {}", dir.join(name).display())),
            "{notice}"
        );
        let text = std::fs::read_to_string(dir.join(name)).unwrap();
        assert!(text.starts_with("<svg"), "{name}");
        // a panel's axis frame per chart: its vertical axis label
        let labels = [
            "Contact force",
            "Hub torque τ1",
            "Hub torque τ2",
            "Deflection",
        ];
        let found: usize = labels.iter().map(|l| text.matches(l).count()).sum();
        assert_eq!(found, panels, "{name}: panels");
    }
    // edited against loaded: nothing edited yet is said at once, on the
    // status line, with no prompt opened
    press(&mut app, "c");
    press(&mut app, "x");
    assert_eq!(app.ui.mode, Mode::Normal);
    let notice = format!("{:?}", app.ui.notice);
    assert!(notice.contains("nothing is edited"), "{notice}");
    // the heat map, once computed: its cells and the best case
    press(&mut app, "<Esc>g");
    dispatch(&mut app, Msg::Tick(Duration::ZERO));
    press(&mut app, "x");
    match &app.ui.mode {
        Mode::Prompt(p) => assert_eq!(p.text, "fig4d-heatmap.svg"),
        other => panic!("{other:?}"),
    }
    press(&mut app, "<Enter>");
    let text = std::fs::read_to_string(dir.join("fig4d-heatmap.svg")).unwrap();
    assert!(text.contains("tip leaves the surface"), "a heat map");
    assert!(text.contains("best: rx"), "its best case named");
    assert!(
        text.contains("lower is better; 21 × 16 grid (rx × alpha_deg)"),
        "its sense and grid named"
    );
    // a map still on the worker is not drawn: the prompt says to wait
    let mut waiting = App::with_preset("fig4d").unwrap();
    waiting.ui.cwd = dir.clone();
    press_held(
        &mut waiting,
        "gx<Enter>",
        &mut flexarm::tui::Holding::default(),
    );
    let Mode::Prompt(p) = &waiting.ui.mode else {
        panic!("{:?}", waiting.ui.mode)
    };
    let e = p.error.as_deref().unwrap_or("");
    assert!(e.contains("still being computed"), "{e}");
    assert!(!dir.join("fig4d-heatmap.svg.tmp").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn v_opens_the_forward_check_esc_closes_it_and_an_edit_asks_for_a_new_simulation() {
    use flexarm::engine::Workspace;
    use flexarm::tui::app::{compute, current, Answer, View, ViewsDone, Work};
    let mut app = App::with_preset("gentle-contact").unwrap();
    // as in the workbench: the simulation goes to the view worker (the
    // solves are done at once, as they do not matter here)
    let mut held = flexarm::tui::Holding::default();
    press_held(&mut app, "v", &mut held);
    assert_eq!(app.ui.view, View::Forward);
    let first = held.views.pop().expect("a simulation asked of the worker");
    assert_eq!(first.work, Work::Forward(Box::new(app.doc.params.clone())));
    assert!(
        current(&app).is_none(),
        "nothing simulated on the input path"
    );
    // an edit while it runs (Tab to the Surface panel, l: rx one step up)
    // asks for the simulation of the new parameters
    press_held(&mut app, "<Tab><Tab>l", &mut held);
    assert_eq!(app.focused_field().key, "surface.rx");
    let second = held.views.pop().expect("a newer request");
    assert_ne!(second.id, first.id);
    assert_eq!(second.work, Work::Forward(Box::new(app.doc.params.clone())));
    assert_ne!(second.work, first.work);
    // the first answer, coming late, is dropped: never shown for the
    // edited parameters
    let mut ws = Workspace::default();
    let late = compute(&first.work, &mut ws, &|_| true).expect("not stopped");
    dispatch(
        &mut app,
        Msg::ViewsDone(Box::new(ViewsDone {
            id: first.id,
            answer: late,
        })),
    );
    assert!(current(&app).is_none());
    assert_eq!(app.jobs.view.as_ref().map(|p| p.id), Some(second.id));
    // the newest one's is held: both torque sets, errors in metres
    let answer = compute(&second.work, &mut ws, &|_| true).expect("not stopped");
    dispatch(
        &mut app,
        Msg::ViewsDone(Box::new(ViewsDone {
            id: second.id,
            answer,
        })),
    );
    assert!(app.jobs.view.is_none());
    let shown = current(&app).expect("the simulation of the edited parameters");
    let Answer::Forward(run) = &shown.answer else {
        panic!("a forward check")
    };
    let sim = run.as_ref().as_ref().expect("simulated");
    let words: Vec<&str> = sim.runs.iter().map(|r| r.set.word()).collect();
    assert_eq!(words, ["rigid", "flex"]);
    assert!(sim.runs.iter().all(|r| r.tip.max > 0.0 && r.tip.max < 1.0));
    // Esc goes back to the single case and asks for nothing
    press_held(&mut app, "<Esc>", &mut held);
    assert_eq!(app.ui.view, View::Single);
    assert!(app.jobs.view.is_none());
    // v again, nothing edited since: the held simulation at once; v leaves
    press_held(&mut app, "v", &mut held);
    assert!(current(&app).is_some() && app.jobs.view.is_none());
    press_held(&mut app, "v", &mut held);
    assert_eq!(app.ui.view, View::Single);
    // an edit in the single case asks for nothing; v then asks again
    press_held(&mut app, "l", &mut held);
    assert!(app.jobs.view.is_none());
    press_held(&mut app, "v", &mut held);
    let third = held.views.pop().expect("the edited parameters' simulation");
    assert!(third.id > second.id);
}

#[test]
fn x_in_the_forward_check_writes_its_paths_and_tip_error_as_svg() {
    let dir = temp_dir("forward-figure");
    let mut app = App::with_preset("gentle-contact").unwrap();
    app.ui.cwd = dir.clone();
    // simulated at once (the inline executor), as the worker would
    press(&mut app, "v}x");
    match &app.ui.mode {
        Mode::Prompt(p) => assert_eq!(p.text, "gentle-contact-forward.svg"),
        other => panic!("{other:?}"),
    }
    press(&mut app, "<Enter>");
    assert_eq!(app.ui.mode, Mode::Normal);
    let path = dir.join("gentle-contact-forward.svg");
    let notice = format!("{:?}", app.ui.notice);
    assert!(
        notice.contains(&format!("figure written to {}", path.display())),
        "{notice}"
    );
    let text = std::fs::read_to_string(&path).unwrap();
    let doc = roxmltree::Document::parse(&text).expect("well-formed SVG");
    let texts: Vec<String> = doc
        .descendants()
        .filter(|n| n.has_tag_name("text"))
        .filter_map(|n| n.text().map(|t| t.trim().to_string()))
        .collect();
    for want in [
        "Tip x [m]",
        "Tip y [m]",
        "Tip error [mm]",
        "Time t [s]",
        "commanded",
        "rigid",
        "flex",
        "surface",
        "the arm at t = 0.200 s",
    ] {
        assert!(texts.iter().any(|t| t == want), "{want}: {texts:?}");
    }
    // each set's figures in its legend, as the view shows them
    assert!(
        texts.iter().any(|t| t == "tip error: RMS 14.4 mm"),
        "{texts:?}"
    );
    // over which window: the figures' and the plot's, one pass: [0, T]
    assert!(
        texts.iter().any(|t| t == "over the motion [0, T]:"),
        "{texts:?}"
    );
    let all = texts.join(" ");
    assert!(all.contains("plot and figures over the motion"), "{all}");
    // the paths and errors: a polyline of many points per curve
    let long = doc
        .descendants()
        .filter(|n| n.has_tag_name("polyline"))
        .filter(|n| {
            n.attribute("points")
                .is_some_and(|p| p.split(' ').count() > 100)
        })
        .count();
    assert!(long >= 5, "{long} long polylines");
    // while a simulation is on the worker, the prompt says to wait
    let mut waiting = App::with_preset("gentle-contact").unwrap();
    waiting.ui.cwd = dir.clone();
    press_held(
        &mut waiting,
        "vx<Enter>",
        &mut flexarm::tui::Holding::default(),
    );
    let Mode::Prompt(p) = &waiting.ui.mode else {
        panic!("{:?}", waiting.ui.mode)
    };
    let e = p.error.as_deref().unwrap_or("");
    assert!(e.contains("still being simulated"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_hub_model_is_chosen_in_the_flexible_panel_like_any_other_choice() {
    use flexarm::params::{HubModel, Method};
    use flexarm::tui::app::Notice;
    let mut app = App::with_preset("fig4d").unwrap();
    dispatch(&mut app, Msg::Resize(120, 40));
    let chord = app.results.arm_omega1.expect("the arm's frequency");
    // the Flexible panel, its "Hub turns with" row, the next choice
    press(&mut app, "<Tab><Tab><Tab>jj");
    assert_eq!(app.focused_field().key, "flex.hub");
    press(&mut app, "l");
    assert_eq!(app.doc.params.flex.hub, HubModel::Root);
    // solved with it, and the arm's lowest frequency is the root model's
    // (docs/model.md §13: 61.2 rad/s with the chord, 13.9 on the root slope)
    assert_eq!(app.results.solved_params.flex.hub, HubModel::Root);
    let root = app.results.arm_omega1.expect("the arm's frequency");
    assert!((chord - 61.2).abs() < 0.05, "{chord}");
    assert!((root - 13.9).abs() < 0.05, "{root}");
    // the method is kept but not used with the root model: a step says so
    press(&mut app, "k");
    assert_eq!(app.focused_field().key, "flex.method");
    press(&mut app, "l");
    assert_eq!(app.doc.params.flex.method, Method::AssumedModes);
    assert!(
        matches!(&app.ui.notice, Some(Notice::Info(m)) if m.contains("not used with flex.hub = root")),
        "{:?}",
        app.ui.notice
    );
    // back to the chord with h, and u undoes it
    press(&mut app, "jh");
    assert_eq!(app.doc.params.flex.hub, HubModel::Chord);
    assert_eq!(app.results.arm_omega1, Some(chord));
    press(&mut app, "u");
    assert_eq!(app.doc.params.flex.hub, HubModel::Root);
}

#[test]
fn the_exact_inverse_is_offered_with_the_root_model_and_refused_in_place_otherwise() {
    use flexarm::params::{Inverse, Profile};
    use flexarm::tui::app::Notice;
    // fig4d's joint 2 is cubic: the exact inverse is refused, the old value stays
    let mut app = App::with_preset("fig4d").unwrap();
    dispatch(&mut app, Msg::Resize(120, 40));
    press(&mut app, "<Tab><Tab><Tab>jj");
    assert_eq!(app.focused_field().key, "flex.hub");
    press(&mut app, "l");
    press(&mut app, "j");
    assert_eq!(app.focused_field().key, "flex.inverse");
    press(&mut app, "l");
    assert_eq!(app.doc.params.flex.inverse, Inverse::OnePass);
    assert!(
        matches!(&app.ui.notice, Some(Notice::Error(m)) if m.contains("cubic") && m.contains("quintic, septic or cycloidal")),
        "{:?}",
        app.ui.notice
    );
    // with quintic profiles it is taken, and the run starts before t = 0
    let mut p = app.doc.params.params().clone();
    p.trajectory.joint1.profile = Profile::Quintic;
    p.trajectory.joint2.profile = Profile::Quintic;
    let mut app = App::new(
        p.check().unwrap(),
        flexarm::presets::Origin::Embedded("fig4d".into()),
    );
    dispatch(&mut app, Msg::Resize(120, 40));
    press(&mut app, "<Tab><Tab><Tab>jjj");
    assert_eq!(app.focused_field().key, "flex.inverse");
    press(&mut app, "l");
    assert_eq!(app.doc.params.flex.inverse, Inverse::Exact);
    assert_eq!(app.results.solved_params.flex.inverse, Inverse::Exact);
    let window = app
        .results
        .solution
        .summary
        .exact
        .expect("the exact window");
    assert!(app.results.solution.series.t[0] < 0.0 && window.preactuation_s > 0.0);
    // the hub cannot go back to the chord while the inverse is exact
    press(&mut app, "kh");
    assert_eq!(app.doc.params.flex.hub, flexarm::params::HubModel::Root);
    assert!(matches!(&app.ui.notice, Some(Notice::Error(m)) if m.contains("flex.hub = root")));
}

/// The forward check of an exact-inverse run (fig4a, alpha 113°, the hub on
/// the root slope, joint 2 cycloidal): its figures are over the motion
/// [0, T] and say so; the chart and the SVG's tip error cover the
/// workbench's window (the motion with a quarter of T either side), whose
/// largest error is drawn, and say that it differs from the figures'.
#[test]
fn the_forward_checks_figures_and_chart_say_their_windows() {
    use flexarm::figure::forward::ForwardFigure;
    use flexarm::tui::app::{current, Answer};
    let p = common::preset(
        "fig4a",
        &[
            "surface.alpha_deg=113",
            "flex.hub=root",
            "flex.inverse=exact",
            "trajectory.joint2.profile=cycloidal",
            // few samples and a short pre-actuation: the same windows, the
            // simulation of the three torque sets a fraction of the teacher's
            "trajectory.samples=401",
            "trajectory.duration=0.8",
            "flex.preactuation_s=1",
        ],
    );
    let p = p.check().expect("the exact inverse applies");
    let mut app = App::new(p, flexarm::presets::Origin::Embedded("fig4a".into()));
    let t = app.duration();
    let [s0, s1] = app.series_span();
    assert!(s0 < -t && s1 > 2.0 * t, "{s0} {s1}");
    // simulated at once (the inline executor)
    press(&mut app, "v");
    let held = current(&app).expect("simulated");
    let Answer::Forward(run) = &held.answer else {
        panic!("a forward check")
    };
    let sim = run.as_ref().as_ref().expect("simulated").clone();
    let window = app.time_span();
    assert_eq!(window, [-0.25 * t, 1.25 * t]);
    let fig = ForwardFigure::of_window(
        "fig4a",
        &app.doc.params,
        &app.results.solution,
        &sim,
        0.0,
        window,
    );
    assert_eq!(fig.time.range, window);
    assert!(
        fig.window_note.contains("figures over the motion [0, T]"),
        "{}",
        fig.window_note
    );
    assert!(
        fig.window_note.contains("plotted over"),
        "{}",
        fig.window_note
    );
    // every plotted point in the window, the axis over the largest
    for c in &fig.errors {
        assert!(c
            .points
            .iter()
            .all(|p| p.0 >= window[0] - 1e-9 && p.0 <= window[1] + 1e-9));
        let top = c.points.iter().map(|p| p.1).fold(0.0, f64::max);
        assert!(top <= fig.error_axis.range[1] + 1e-9);
    }
    // the default figure is of the same window
    let default = ForwardFigure::of("fig4a", &app.doc.params, &app.results.solution, &sim, 0.0);
    assert_eq!(default.time.range, window);
    // the whole simulation on request
    dispatch(&mut app, Msg::WholeWindow);
    let whole = app.time_span();
    assert_eq!(whole, [s0, s1]);
    let fig = ForwardFigure::of_window(
        "fig4a",
        &app.doc.params,
        &app.results.solution,
        &sim,
        0.0,
        whole,
    );
    assert_eq!(fig.time.range, whole);
    // the view: the table's header and the chart's title say [0, T]
    let area = ratatui::layout::Rect::new(0, 0, 120, 40);
    let mut buf = ratatui::buffer::Buffer::empty(area);
    ratatui::widgets::Widget::render(&app, area, &mut buf);
    let text: String = buf.content().iter().map(|c| c.symbol()).collect();
    assert!(text.contains("[0, T] tip [mm]"), "{text}");
    assert!(text.contains("Tip error (table: [0, T])"), "{text}");
}

/// The heat map's ★ follows each figure's sense among the cases that keep
/// contact (the lowest peak, the largest min gap, none for time separated),
/// and the screen names the grid it is the best of.
#[test]
fn the_heat_maps_best_follows_each_figures_sense_and_names_its_grid() {
    use flexarm::sweep::{best_case, Objective};
    use flexarm::tui::app::{current, figures, Answer};
    let mut app = App::with_preset("fig4d").unwrap();
    dispatch(&mut app, Msg::Resize(80, 24));
    press(&mut app, "g");
    dispatch(&mut app, Msg::Tick(Duration::ZERO));
    let screen = |app: &App| -> String {
        let area = ratatui::layout::Rect::new(0, 0, 80, 24);
        let mut buf = ratatui::buffer::Buffer::empty(area);
        ratatui::widgets::Widget::render(app, area, &mut buf);
        (0..24)
            .map(|y| (0..80).map(|x| buf[(x, y)].symbol()).collect::<String>() + "\n")
            .collect()
    };
    let held = current(&app).expect("the map computed");
    let Answer::Map(cases) = &held.answer else {
        panic!("a map")
    };
    let cases = cases.clone();
    assert_eq!(cases.len(), 11 * 11);
    let text = screen(&app);
    assert!(text.contains("11×11"), "{text}");
    assert!(text.contains("lower is better"), "{text}");
    assert!(text.contains("lowest keeping contact"), "{text}");
    // by hand: the largest min gap among the cases keeping contact
    let keeping = || {
        cases
            .iter()
            .enumerate()
            .filter_map(|(i, c)| Some((i, c.result.as_ref().ok().filter(|s| s.keeps_contact())?)))
    };
    let widest = keeping()
        .max_by(|a, b| a.1.min_gap.total_cmp(&b.1.min_gap).then(b.0.cmp(&a.0)))
        .map(|(i, _)| i);
    let narrowest = keeping()
        .min_by(|a, b| a.1.min_gap.total_cmp(&b.1.min_gap))
        .map(|(i, _)| i);
    assert_ne!(widest, narrowest);
    let gap = Objective::parse("min_gap").unwrap();
    assert_eq!(best_case(&cases, &gap).map(|b| b.index), widest);
    let names: Vec<String> = figures().into_iter().map(|(n, _)| n).collect();
    let at = |n: &str| names.iter().position(|m| m == n).unwrap();
    for _ in 0..at("min_gap") {
        press(&mut app, "<Tab>");
    }
    let text = screen(&app);
    assert!(text.contains("highest keeping contact"), "{text}");
    assert!(text.contains("higher is better"), "{text}");
    let b = best_case(&cases, &gap).unwrap();
    let s = cases[b.index].result.as_ref().unwrap();
    assert!(
        text.contains(&format!("min gap {}", flexarm::format::sig3(s.min_gap))),
        "{text}"
    );
    // time separated: 0 s in every case keeping contact, so no best
    press(&mut app, "<S-Tab>");
    assert_eq!(names[at("min_gap") - 1], "separated_time");
    let sep = Objective::parse("separated_time").unwrap();
    assert!(best_case(&cases, &sep).is_none());
    let text = screen(&app);
    assert!(text.contains("no ★"), "{text}");
    assert!(text.contains("★ best: none"), "{text}");
}

/// `flex.preactuation_s` has a row in the Flexible panel: auto or its
/// value with the exact inverse, `— (one pass)` otherwise; stepping it from
/// auto starts at the window the engine chose.
#[test]
fn the_pre_actuation_has_a_row_in_the_flexible_panel() {
    let screen = |app: &App| -> String {
        let area = ratatui::layout::Rect::new(0, 0, 120, 40);
        let mut buf = ratatui::buffer::Buffer::empty(area);
        ratatui::widgets::Widget::render(app, area, &mut buf);
        (0..40)
            .map(|y| (0..120).map(|x| buf[(x, y)].symbol()).collect::<String>() + "\n")
            .collect()
    };
    let one = App::with_preset("fig4d").unwrap();
    let text = screen(&one);
    assert!(text.contains("Pre-actuation"), "{text}");
    assert!(text.contains("— (one pass)"), "{text}");
    let p = common::preset("fig4d", &common::EXACT);
    let mut app = App::new(
        p.check().expect("the exact inverse applies"),
        flexarm::presets::Origin::Embedded("fig4d".into()),
    );
    let text = screen(&app);
    let row = text
        .lines()
        .find(|l| l.contains("Pre-actuation"))
        .expect("a row");
    assert!(row.contains("auto"), "{row}");
    let window = app
        .results
        .solution
        .summary
        .exact
        .expect("the exact window");
    // to the row: the last of the Flexible panel
    press(&mut app, "<Tab><Tab><Tab>");
    while app.focused_field().key != "flex.preactuation_s" {
        press(&mut app, "j");
    }
    press(&mut app, "l");
    let set = app.doc.params.flex.preactuation_s.expect("a value now");
    assert!((set - (window.preactuation_s + 0.01)).abs() < 1e-9, "{set}");
}
