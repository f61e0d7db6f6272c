//! Snapshot tests of the workbench's screens, drawn into ratatui's
//! `TestBackend`. Each snapshot is the text a user would see; read them in
//! `tests/snapshots/`.

mod common;
use flexarm::tui::app::{update, App, ColorMode, Msg};
use flexarm::tui::dispatch;
use ratatui::backend::TestBackend;
use ratatui::style::Color;
use ratatui::Terminal;
use std::time::Duration;

/// An app on an embedded preset with the figures that vary from run to run
/// (the compute time) fixed.
fn app(id: &str) -> App {
    let mut a = App::with_preset(id).expect("embedded preset");
    a.results.solve_time = Duration::from_micros(420);
    a
}

fn draw(a: &mut App, w: u16, h: u16) -> Terminal<TestBackend> {
    dispatch(a, Msg::Resize(w, h));
    a.results.solve_time = Duration::from_micros(420);
    let mut t = Terminal::new(TestBackend::new(w, h)).expect("test terminal");
    t.draw(|f| f.render_widget(&*a, f.area())).expect("draw");
    t
}

fn snap(name: &str, a: &mut App, w: u16, h: u16) {
    let t = draw(a, w, h);
    insta::assert_snapshot!(name, t.backend());
}

#[test]
fn main_fig3a_120x40() {
    let mut a = app("fig3a");
    a.ui.cursor_t = 0.5;
    snap("main_fig3a_120x40", &mut a, 120, 40);
}

#[test]
fn main_fig3a_80x24() {
    let mut a = app("fig3a");
    a.ui.cursor_t = 0.5;
    snap("main_fig3a_80x24", &mut a, 80, 24);
}

#[test]
fn main_fig4d_120x40() {
    let mut a = app("fig4d");
    a.ui.cursor_t = 1.0;
    snap("main_fig4d_120x40", &mut a, 120, 40);
}

#[test]
fn main_fig4d_80x24() {
    let mut a = app("fig4d");
    a.ui.cursor_t = 1.0;
    // the Surface panel focused, on alpha
    dispatch(&mut a, Msg::NextPanel);
    dispatch(&mut a, Msg::NextPanel);
    dispatch(&mut a, Msg::Down);
    snap("main_fig4d_80x24", &mut a, 80, 24);
}

/// Gentle contact at t = 0, where the cursor line lies on the plots' first
/// column and the τ1 curve runs through the top of its chart: the keys sit
/// in the charts' borders, so neither is covered, and the readout has a
/// place at every size (folded where rows are short).
fn gentle_contact(w: u16, h: u16) {
    let mut a = app("gentle-contact");
    a.ui.cursor_t = 0.0;
    snap(&format!("gentle_contact_{w}x{h}"), &mut a, w, h);
}

#[test]
fn gentle_contact_80x24() {
    gentle_contact(80, 24);
}

#[test]
fn gentle_contact_100x30() {
    gentle_contact(100, 30);
}

#[test]
fn gentle_contact_120x40() {
    gentle_contact(120, 40);
}

#[test]
fn gentle_contact_surface_100x30() {
    // the Surface panel open: the readout whole, and the arm drawing under it
    let mut a = app("gentle-contact");
    a.ui.cursor_t = 1.2;
    dispatch(&mut a, Msg::NextPanel);
    dispatch(&mut a, Msg::NextPanel);
    snap("gentle_contact_surface_100x30", &mut a, 100, 30);
}

#[test]
fn help_overlay() {
    let mut a = app("fig3a");
    dispatch(&mut a, Msg::Help);
    snap("help_overlay_120x40", &mut a, 120, 40);
    snap("help_overlay_80x24", &mut a, 80, 24);
}

#[test]
fn preset_picker() {
    let mut a = app("fig3a");
    // an empty directory: the picker lists the embedded presets only
    let dir = std::env::temp_dir().join(format!("flexarm-snap-picker-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    a.ui.cwd = dir.clone();
    // the picker's list is found by an effect: perform it as the event loop does
    dispatch(&mut a, Msg::OpenPicker);
    dispatch(&mut a, Msg::Down);
    snap("preset_picker_120x40", &mut a, 120, 40);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn preset_picker_80x24() {
    // gentle contact highlighted: its whole description under the list,
    // alpha = 100 deg included, which its row has no room for
    let mut a = app("gentle-contact");
    let dir = std::env::temp_dir().join(format!("flexarm-snap-picker80-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    a.ui.cwd = dir.clone();
    dispatch(&mut a, Msg::OpenPicker);
    snap("preset_picker_80x24", &mut a, 80, 24);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn quit_dialog_80x24() {
    let mut a = app("fig3a");
    dispatch(&mut a, Msg::Step(1));
    dispatch(&mut a, Msg::Quit);
    snap("quit_dialog_80x24", &mut a, 80, 24);
}

#[test]
fn quit_dialog_120x40() {
    let mut a = app("fig3a");
    dispatch(&mut a, Msg::Step(1));
    dispatch(&mut a, Msg::Quit);
    snap("quit_dialog_120x40", &mut a, 120, 40);
}

/// `u` says what it undid, and `U` is offered in the hint row.
#[test]
fn undo_says_what() {
    for (w, h) in [(120, 40), (80, 24)] {
        let mut a = app("fig3a");
        dispatch(&mut a, Msg::Step(1));
        dispatch(&mut a, Msg::Undo);
        snap(&format!("undo_says_what_{w}x{h}"), &mut a, w, h);
    }
}

/// A value typed on a choice-less field keeps its unit beside it, and
/// text that is not a number is said to be so.
#[test]
fn not_a_number_80x24() {
    let mut a = app("fig3a");
    dispatch(&mut a, Msg::Enter);
    for c in "0,8".chars() {
        dispatch(&mut a, Msg::Input(c));
    }
    dispatch(&mut a, Msg::Enter);
    snap("not_a_number_80x24", &mut a, 80, 24);
}

#[test]
fn save_prompt_with_an_error_80x24() {
    use flexarm::tui::app::{Effect, WriteError, Written};
    let mut a = app("fig3a");
    a.ui.cwd = std::path::PathBuf::from("/nonexistent-flexarm-dir");
    dispatch(&mut a, Msg::Step(1));
    dispatch(&mut a, Msg::Save);
    let asked = update(&mut a, Msg::Enter);
    let Some(Effect::WriteFile(request)) = asked.into_iter().next() else {
        panic!("a write is asked for");
    };
    // the answer the event loop would give for a directory it cannot write
    let result = Err(WriteError::Failed(format!(
        "{}: cannot write: Permission denied (os error 13)",
        request.path.display()
    )));
    dispatch(&mut a, Msg::Written(Box::new(Written { request, result })));
    snap("save_prompt_error_80x24", &mut a, 80, 24);
}

#[test]
fn typing_a_value_80x24() {
    // Surface panel, alpha: the row gives its range and the entry's keys
    let mut a = app("fig4d");
    dispatch(&mut a, Msg::NextPanel);
    dispatch(&mut a, Msg::NextPanel);
    dispatch(&mut a, Msg::Down);
    dispatch(&mut a, Msg::Enter);
    snap("typing_a_value_80x24", &mut a, 80, 24);
}

#[test]
fn invalid_entry_shows_its_error() {
    let mut a = app("fig3a");
    dispatch(&mut a, Msg::NextPanel);
    dispatch(&mut a, Msg::NextPanel);
    dispatch(&mut a, Msg::Down);
    dispatch(&mut a, Msg::Enter);
    dispatch(&mut a, Msg::ClearInput);
    for c in "200".chars() {
        dispatch(&mut a, Msg::Input(c));
    }
    dispatch(&mut a, Msg::Enter);
    snap("invalid_entry_120x40", &mut a, 120, 40);
}

#[test]
fn validity_warning() {
    // fig3d is the one paper case inside validity; fig5d is far outside
    let mut ok = app("fig3d");
    let t = draw(&mut ok, 120, 40);
    let text = format!("{}", t.backend());
    // valid, with the caveat that with the paper's heavy elbow hub the
    // correction is below the model's own error
    assert!(text.contains("valid: max|W|/l2 = 0.0362"), "{text}");
    assert!(!text.contains("outside validity"), "{text}");
    assert!(
        text.contains("heavy hub: correction below the model's own error"),
        "{text}"
    );
    let mut a = app("fig5d");
    a.ui.cursor_t = 1.2;
    snap("validity_warning_fig5d_120x40", &mut a, 120, 40);
}

#[test]
fn the_arm_drawing_names_its_parts_without_colour() {
    let mut a = app("fig4d");
    a.ui.color = ColorMode::None;
    a.ui.cursor_t = 1.0;
    let t = draw(&mut a, 120, 40);
    let text = format!("{}", t.backend());
    for part in ["link 1", "link 2", "tip", "surface", "drawn ×0.284"] {
        assert!(text.contains(part), "{part}:\n{text}");
    }
}

#[test]
fn a_long_message_is_shown_whole() {
    // EI2 = 1e-200 N·m² is out of its range: the refusal names the key,
    // the value and the range, which the status row alone would cut off
    let mut a = app("fig4a");
    for _ in 0..4 {
        dispatch(&mut a, Msg::Down);
    }
    dispatch(&mut a, Msg::Enter);
    for c in "1e-200".chars() {
        dispatch(&mut a, Msg::Input(c));
    }
    dispatch(&mut a, Msg::Enter);
    let t = draw(&mut a, 80, 24);
    let text = format!("{}", t.backend());
    assert!(
        text.contains("✗ arm.ei2 = 1e-200 is out of")
            && text.contains("range: allowed 1e-4 <= ei2 <=")
            && text.contains("1e10 N·m²"),
        "{text}"
    );
    snap("long_message_80x24", &mut a, 80, 24);
}

#[test]
fn too_small_terminal() {
    let mut a = app("fig3a");
    snap("too_small_60x20", &mut a, 60, 20);
    // a dialog open when the terminal shrank says it is waiting, and how
    // to answer it (the edit and the question come at full size: the
    // too-small screen itself takes only the keys it names)
    dispatch(&mut a, Msg::Resize(120, 40));
    dispatch(&mut a, Msg::Step(1));
    dispatch(&mut a, Msg::Quit);
    snap("too_small_quit_waiting_70x20", &mut a, 70, 20);
}

#[test]
fn zoomed_schematic_80x24() {
    let mut a = app("fig4d");
    a.ui.cursor_t = 1.0;
    for _ in 0..5 {
        dispatch(&mut a, Msg::Zoom);
    }
    snap("zoom_schematic_80x24", &mut a, 80, 24);
}

#[test]
fn no_color_draws_no_colour() {
    let mut a = app("fig4d");
    a.ui.color = ColorMode::None;
    let t = draw(&mut a, 120, 40);
    let buf = t.backend().buffer();
    for cell in buf.content() {
        assert_eq!(cell.fg, Color::Reset, "fg colour at {:?}", cell.symbol());
        assert_eq!(cell.bg, Color::Reset, "bg colour at {:?}", cell.symbol());
    }
}

#[test]
fn colours_are_the_16_ansi_ones() {
    let mut a = app("fig4d");
    let t = draw(&mut a, 120, 40);
    for cell in t.backend().buffer().content() {
        for c in [cell.fg, cell.bg] {
            assert!(
                !matches!(c, Color::Rgb(..) | Color::Indexed(_)),
                "non-ANSI colour {c:?}"
            );
        }
    }
}

#[test]
fn no_bright_white_anywhere_and_the_light_theme_avoids_washed_out_colours() {
    // bright white is invisible on a white terminal: the cursor line and
    // link 1 use the terminal's own foreground in both themes
    let washed_out = [
        Color::White,
        Color::Yellow,
        Color::LightYellow,
        Color::LightCyan,
        Color::LightGreen,
        Color::LightBlue,
        Color::LightRed,
        Color::LightMagenta,
        Color::Cyan,
    ];
    for (mode, banned) in [
        (ColorMode::Ansi16, &[Color::White][..]),
        (ColorMode::Light, &washed_out[..]),
    ] {
        let mut a = app("fig4d");
        a.ui.color = mode;
        a.ui.cursor_t = 1.0;
        for (w, h) in [(120, 40), (80, 24)] {
            let t = draw(&mut a, w, h);
            for cell in t.backend().buffer().content() {
                assert!(
                    !banned.contains(&cell.fg) && !banned.contains(&cell.bg),
                    "{mode:?} {w}x{h}: {:?} on {:?} at {:?}",
                    cell.fg,
                    cell.bg,
                    cell.symbol()
                );
            }
        }
    }
    // and the light theme still has colours, told apart: rigid and flexible
    let mut a = app("fig4d");
    a.ui.color = ColorMode::Light;
    let t = draw(&mut a, 120, 40);
    let colours: std::collections::HashSet<Color> = t
        .backend()
        .buffer()
        .content()
        .iter()
        .map(|c| c.fg)
        .collect();
    for c in [Color::Blue, Color::Magenta, Color::Red, Color::Green] {
        assert!(colours.contains(&c), "light theme uses {c:?}");
    }
}

#[test]
fn the_selected_field_is_reversed_and_an_error_is_red() {
    use ratatui::style::Modifier;
    let mut a = app("fig3a");
    let t = draw(&mut a, 120, 40);
    let buf = t.backend().buffer();
    // "Length l1" is the first row of the focused Link panel
    let cell = &buf[(3, 1)];
    assert_eq!(cell.symbol(), "n");
    assert!(cell.modifier.contains(Modifier::REVERSED));
    assert!(!buf[(3, 2)].modifier.contains(Modifier::REVERSED));
    // the assumed tip mass is yellow
    let tip = (0..38)
        .find(|&x| buf[(x, 10)].symbol() == "T")
        .expect("Tip mass row");
    assert_eq!(buf[(tip, 10)].fg, Color::Yellow);

    dispatch(&mut a, Msg::Enter);
    dispatch(&mut a, Msg::ClearInput);
    dispatch(&mut a, Msg::Input('-'));
    dispatch(&mut a, Msg::Enter);
    let t = draw(&mut a, 120, 40);
    let buf = t.backend().buffer();
    assert_eq!(buf[(1, 2)].symbol(), "✗");
    assert_eq!(buf[(1, 2)].fg, Color::LightRed);
}

/// `app` after `c` pressed `presses` times (1: the four alphas of this
/// rx, 2: the paper's grid, 3: edited against loaded), the time cursor at
/// `t` s.
fn compare_view(id: &str, presses: usize, t: f64) -> App {
    let mut a = app(id);
    a.ui.cursor_t = t;
    for _ in 0..presses {
        dispatch(&mut a, Msg::Compare);
    }
    a
}

#[test]
fn compare_alphas() {
    // fig4d: rx = 1.4 m, the paper's Fig. 4 in one figure
    let mut a = compare_view("fig4d", 1, 1.0);
    snap("compare_alphas_fig4d_120x40", &mut a, 120, 40);
    snap("compare_alphas_fig4d_80x24", &mut a, 80, 24);
}

#[test]
fn compare_paper_grid() {
    let mut a = compare_view("fig4d", 2, 1.0);
    snap("compare_grid_fig4d_120x40", &mut a, 120, 40);
    snap("compare_grid_fig4d_80x24", &mut a, 80, 24);
}

/// fig4d with a heavier tip and a stiffer surface, against fig4d as loaded.
fn edited_fig4d() -> App {
    let mut a = app("fig4d");
    a.ui.cursor_t = 1.0;
    // Link panel: the tip mass is its ninth field
    for _ in 0..8 {
        dispatch(&mut a, Msg::Down);
    }
    assert_eq!(a.focused_field().key, "arm.tip_mass");
    dispatch(&mut a, Msg::Step(10));
    // Surface panel: stiffness is its third field
    dispatch(&mut a, Msg::NextPanel);
    dispatch(&mut a, Msg::NextPanel);
    dispatch(&mut a, Msg::Down);
    dispatch(&mut a, Msg::Down);
    assert_eq!(a.focused_field().key, "surface.stiffness");
    dispatch(&mut a, Msg::Step(2));
    a
}

#[test]
fn compare_edited_against_loaded() {
    let mut a = edited_fig4d();
    for _ in 0..3 {
        dispatch(&mut a, Msg::Compare);
    }
    snap("compare_loaded_fig4d_120x40", &mut a, 120, 40);
    snap("compare_loaded_fig4d_80x24", &mut a, 80, 24);
}

#[test]
fn heat_map() {
    let mut a = app("fig4d");
    dispatch(&mut a, Msg::HeatMap);
    // the cursor starts on the case loaded (1.4 m, 120 deg); two cells up
    // and one left
    dispatch(&mut a, Msg::Up);
    dispatch(&mut a, Msg::Up);
    dispatch(&mut a, Msg::Step(-1));
    snap("heat_map_fig4d_120x40", &mut a, 120, 40);
    snap("heat_map_fig4d_80x24", &mut a, 80, 24);
    // min gap: higher is better (further from the tip lifting off), the ★
    // on the largest gap among the cases keeping contact
    let names: Vec<String> = flexarm::tui::app::figures()
        .into_iter()
        .map(|(n, _)| n)
        .collect();
    let k = names.iter().position(|n| n == "min_gap").unwrap();
    for _ in 0..k {
        dispatch(&mut a, Msg::NextPanel);
    }
    snap("heat_map_min_gap_fig4d_80x24", &mut a, 80, 24);
    snap("heat_map_min_gap_fig4d_120x40", &mut a, 120, 40);
    // time separated: no best
    dispatch(&mut a, Msg::PrevPanel);
    snap("heat_map_time_separated_fig4d_80x24", &mut a, 80, 24);
}

/// The teacher's case: fig4a at alpha 113°, the hub on the root slope, the
/// exact inverse, joint 2 cycloidal; its pre-actuation and settling are
/// several times T.
fn exact_fig4a() -> App {
    exact_fig4a_with(&[])
}

/// [`exact_fig4a`] with `extra` overrides.
fn exact_fig4a_with(extra: &[&str]) -> App {
    let mut set = vec![
        "surface.alpha_deg=113",
        "flex.hub=root",
        "flex.inverse=exact",
        "trajectory.joint2.profile=cycloidal",
    ];
    set.extend_from_slice(extra);
    let p = common::preset("fig4a", &set);
    let p = p.check().expect("the exact inverse applies");
    let mut a = App::new(p, flexarm::presets::Origin::Embedded("fig4a".into()));
    a.results.solve_time = Duration::from_micros(420);
    a
}

/// The charts show the motion with a quarter of T either side (not the
/// whole −T_pre … T + T_post), the Flexible panel has the pre-actuation's
/// row; the forward check's table says it is over [0, T], its chart the
/// same window as the charts.
#[test]
fn exact_inverse_window_and_forward_check() {
    let mut a = exact_fig4a();
    let t = a.duration();
    assert_eq!(a.time_span(), [-0.25 * t, 1.25 * t]);
    snap("main_exact_fig4a_120x40", &mut a, 120, 40);
    snap("main_exact_fig4a_80x24", &mut a, 80, 24);
    // the forward check of the case with a pre-actuation of 1 s and 401
    // samples: the same windows, simulated in a fraction of the time
    let mut a = exact_fig4a_with(&["flex.preactuation_s=1", "trajectory.samples=401"]);
    a.ui.cursor_t = 1.0;
    dispatch(&mut a, Msg::Forward);
    snap("forward_exact_fig4a_120x40", &mut a, 120, 40);
    snap("forward_exact_fig4a_80x24", &mut a, 80, 24);
}

#[test]
fn the_views_draw_no_colour_without_colours_and_only_the_16_ansi_ones_with() {
    let mut apps: Vec<App> = (1..=3)
        .map(|presses| {
            let mut a = edited_fig4d();
            for _ in 0..presses {
                dispatch(&mut a, Msg::Compare);
            }
            a
        })
        .collect();
    let mut map = app("fig4d");
    dispatch(&mut map, Msg::HeatMap);
    apps.push(map);
    apps.push(forward_view("gentle-contact", 1.0));
    for a in &mut apps {
        for (w, h) in [(120, 40), (80, 24)] {
            a.ui.color = ColorMode::None;
            let t = draw(a, w, h);
            let at = format!("{:?} {w}x{h}", a.ui.view);
            for cell in t.backend().buffer().content() {
                assert_eq!(cell.fg, Color::Reset, "{at}: fg at {:?}", cell.symbol());
                assert_eq!(cell.bg, Color::Reset, "{at}: bg at {:?}", cell.symbol());
            }
            a.ui.color = ColorMode::Ansi16;
            let t = draw(a, w, h);
            for cell in t.backend().buffer().content() {
                for c in [cell.fg, cell.bg] {
                    assert!(
                        !matches!(c, Color::Rgb(..) | Color::Indexed(_)),
                        "{at}: {c:?}"
                    );
                }
            }
        }
    }
}

/// gentle-contact's forward check with the time cursor at `t` s: the view
/// asks the view worker for the simulation, and the test answers as the
/// worker would (the same `compute`), so the snapshot is the view with the
/// simulation's result, whatever the machine's speed.
fn forward_view(id: &str, t: f64) -> App {
    use flexarm::engine::Workspace;
    use flexarm::tui::app::{compute, ViewsDone};
    let mut a = app(id);
    a.ui.cursor_t = t;
    let mut held = flexarm::tui::Holding::default();
    flexarm::tui::dispatch_with(&mut a, Msg::Forward, &mut held).expect("inline");
    let p = held
        .views
        .pop()
        .expect("the simulation is asked of the worker");
    // until the answer comes the view says so, in place
    let t80 = draw(&mut a, 80, 24);
    let text = format!("{}", t80.backend());
    assert!(text.contains("simulating…"), "{text}");
    let answer = compute(&p.work, &mut Workspace::default(), &|_| true).expect("not stopped");
    dispatch(
        &mut a,
        Msg::ViewsDone(Box::new(ViewsDone { id: p.id, answer })),
    );
    assert!(a.jobs.view.is_none());
    a
}

#[test]
fn forward_check() {
    let mut a = forward_view("gentle-contact", 1.0);
    snap("forward_gentle_contact_120x40", &mut a, 120, 40);
    snap("forward_gentle_contact_80x24", &mut a, 80, 24);
}

#[test]
fn a_forward_check_that_fails_says_why_in_place() {
    // a surface a thousand times stiffer than fig4d's: the simulated tip
    // hits it and Newton's iteration gives up part way
    let mut a = app("fig4d");
    a.modify_params(|p| p.set_text("surface.stiffness", "1e7").expect("in range"))
        .expect("checked");
    dispatch(&mut a, Msg::Tick(Duration::ZERO));
    dispatch(&mut a, Msg::Forward);
    for (w, h) in [(120, 40), (80, 24)] {
        let t = draw(&mut a, w, h);
        let text = format!("{}", t.backend());
        assert!(
            text.contains("forward check failed: rigid torques:"),
            "{w}x{h}:\n{text}"
        );
        assert!(text.contains("not simulated"), "{w}x{h}:\n{text}");
        assert!(!text.contains("simulating…"), "{w}x{h}:\n{text}");
    }
    let t = draw(&mut a, 120, 40);
    let text = format!("{}", t.backend());
    assert!(
        text.contains("the forward simulation failed at t = 0.6475 s"),
        "{text}"
    );
}

/// fig4d with the hub turned to the root slope from the keyboard (Tab to
/// the Flexible panel, j to its "Hub turns with" row, l): the method row
/// says the §13 method is used in its place, the last row gives the
/// whole arm's lowest frequency for this model (13.9 rad/s, against the
/// chord model's 61.2), and the status bar names the model.
fn hub_on_the_root_slope(w: u16, h: u16) {
    let mut a = app("fig4d");
    a.ui.cursor_t = 1.0;
    for _ in 0..3 {
        dispatch(&mut a, Msg::NextPanel);
    }
    dispatch(&mut a, Msg::Down);
    dispatch(&mut a, Msg::Down);
    dispatch(&mut a, Msg::Step(1));
    assert_eq!(a.doc.params.flex.hub, flexarm::params::HubModel::Root);
    snap(&format!("hub_root_fig4d_{w}x{h}"), &mut a, w, h);
}

#[test]
fn hub_on_the_root_slope_120x40() {
    hub_on_the_root_slope(120, 40);
}

#[test]
fn hub_on_the_root_slope_80x24() {
    hub_on_the_root_slope(80, 24);
}

/// free-motion with the exact inverse (`flexarm free-motion --set
/// flex.hub=root --set flex.inverse=exact --set
/// trajectory.joint1.profile=quintic --set trajectory.joint2.profile=quintic
/// --set flex.damping_ratio=0`): its series cover [−T_pre, T + T_post].
fn exact_free_motion() -> App {
    let mut set = common::EXACT.to_vec();
    set.push("flex.damping_ratio=0");
    let p = common::preset("free-motion", &set);
    let p = p.check().expect("the exact inverse applies");
    let mut a = App::new(p, flexarm::presets::Origin::Embedded("free-motion".into()));
    a.results.solve_time = Duration::from_micros(420);
    a
}

/// The exact inverse's charts: the time axes run from −T_pre (labelled at
/// the start, at 0 and at the end), the stretches before and after the
/// motion are a dashed `┄` on each time axis, keyed in the bottom border;
/// the cursor before t = 0, where the joints rest and the torques already
/// move.
#[test]
fn main_exact_inverse() {
    let mut a = exact_free_motion();
    let [t0, t1] = a.time_span();
    assert!(t0 < -0.19 && t1 > 2.19, "{t0} {t1}");
    a.ui.cursor_t = -0.1;
    snap("main_exact_free_motion_120x40", &mut a, 120, 40);
    let text = format!("{}", draw(&mut a, 120, 40).backend());
    assert!(text.contains("-0.196"), "{text}");
    assert!(text.contains("┄ before/after"), "{text}");
    assert!(text.contains("t -0.100 s"), "{text}");
    snap("main_exact_free_motion_80x24", &mut a, 80, 24);
}

#[test]
fn a_run_not_converged_in_n_is_called_so_on_the_screen() {
    // gentle-contact started from gravity: the correction moves with N
    // (docs/model.md (9.2)); the deflection chart and the status bar say
    // which rule fails, not "outside validity"
    let mut a = app("gentle-contact");
    a.modify_params(|p| {
        p.set_text("flex.initial", "gravity").expect("a word");
        p.set_text("flex.modes", "8").expect("in range");
    })
    .expect("checked");
    dispatch(&mut a, Msg::Tick(Duration::ZERO));
    let text = format!("{}", draw(&mut a, 120, 40).backend());
    assert!(text.contains("not converged in N"), "{text}");
    assert!(!text.contains("outside validity"), "{text}");
}

/// fig4d with `set` (`key=value`) applied, solved.
fn fig4d_with(set: &[&str]) -> App {
    let p = common::preset("fig4d", set);
    let p = p.check().expect("valid parameters");
    let mut a = App::new(p, flexarm::presets::Origin::Embedded("fig4d".into()));
    a.results.solve_time = Duration::from_micros(420);
    a
}

/// A short motion: the time labels have the digits the span needs (0,
/// 0.005, 0.01 s; never `0  0  0 s`), where they fit whole.
#[test]
fn short_duration_time_labels() {
    for (d, mid) in [("0.01", "0.005"), ("0.05", "0.025")] {
        let mut a = fig4d_with(&[&format!("trajectory.duration={d}")]);
        let text = format!("{}", draw(&mut a, 120, 40).backend());
        assert!(text.contains(&format!("{d} s")), "{text}");
        assert!(text.contains(mid), "{mid}: {text}");
        assert!(!text.contains("0.03 "), "{text}");
    }
    let mut a = fig4d_with(&["trajectory.duration=0.05"]);
    snap("short_duration_fig4d_120x40", &mut a, 120, 40);
    snap("short_duration_fig4d_80x24", &mut a, 80, 24);
}

/// Huge torques (hubs of 1e10 kg·m², a motion of 0.01 s): the value
/// labels are whole (`5.69e29`, `-4.66e29`), the charts make room for them.
#[test]
fn huge_values_on_the_value_axis() {
    let mut a = fig4d_with(&["arm.ih1=1e10", "arm.ih2=1e10", "trajectory.duration=0.01"]);
    for (w, h) in [(120, 40), (80, 24)] {
        let text = format!("{}", draw(&mut a, w, h).backend());
        for l in ["5.69e29│", "-4.66e29│"] {
            assert!(text.contains(l), "{w}x{h} {l}: {text}");
        }
    }
    snap("huge_values_fig4d_80x24", &mut a, 80, 24);
}

/// Without colours the arm drawing's names sit beside their parts and the
/// tip's path is a trail of dots, apart from the surface's hatching.
#[test]
fn arm_drawing_without_colour() {
    let mut a = app("fig4d");
    a.ui.color = ColorMode::None;
    a.ui.cursor_t = 1.0;
    let text = format!("{}", draw(&mut a, 120, 40).backend());
    assert!(text.contains('·'), "{text}");
    snap("arm_no_color_fig4d_120x40", &mut a, 120, 40);
    for _ in 0..5 {
        dispatch(&mut a, Msg::Zoom);
    }
    snap("arm_no_color_zoom_fig4d_80x24", &mut a, 80, 24);
}

/// No text, border or mark in palette colour 8 (dark grey: the background
/// on Solarized dark, faint when projected) on either theme, on every
/// screen.
#[test]
fn no_colour_8_on_any_screen_in_either_theme() {
    let mut screens: Vec<App> = vec![app("fig4d"), app("gentle-contact"), exact_free_motion()];
    for presses in 1..=3 {
        screens.push(compare_view("fig4d", presses, 1.0));
    }
    let mut map = app("fig4d");
    dispatch(&mut map, Msg::HeatMap);
    screens.push(map);
    screens.push(forward_view("gentle-contact", 1.0));
    let mut help = app("fig3a");
    dispatch(&mut help, Msg::Help);
    screens.push(help);
    let mut quit = app("fig3a");
    dispatch(&mut quit, Msg::Step(1));
    dispatch(&mut quit, Msg::Quit);
    screens.push(quit);
    for a in &mut screens {
        for mode in [ColorMode::Ansi16, ColorMode::Light] {
            a.ui.color = mode;
            for (w, h) in [(120, 40), (80, 24)] {
                let t = draw(a, w, h);
                for cell in t.backend().buffer().content() {
                    for c in [cell.fg, cell.bg] {
                        assert!(
                            !matches!(c, Color::DarkGray | Color::Indexed(8)),
                            "{mode:?} {w}x{h} {:?}: {c:?} at {:?}",
                            a.ui.view,
                            cell.symbol()
                        );
                    }
                }
            }
        }
    }
}

/// At 80×24 a panel's value is whole (`one-pass (chord)`), and a label
/// that has no room is its last words (`alpha`), never cut; so is the
/// readout's `never in contact`, and the peaks say which torques they are.
#[test]
fn nothing_is_cut_at_80x24() {
    let mut a = app("fig4d");
    // the Flexible panel, on its Inverse field
    for _ in 0..3 {
        dispatch(&mut a, Msg::NextPanel);
    }
    let text = format!("{}", draw(&mut a, 80, 24).backend());
    assert!(
        text.contains("Inverse one-pass (chord)") || text.contains("one-pass (chord)┃"),
        "{text}"
    );
    assert!(!text.contains("(chor…"), "{text}");
    snap("flexible_panel_fig4d_80x24", &mut a, 80, 24);
    // typing alpha: the label shortens to its symbol
    let mut a = app("fig4d");
    dispatch(&mut a, Msg::NextPanel);
    dispatch(&mut a, Msg::NextPanel);
    dispatch(&mut a, Msg::Down);
    dispatch(&mut a, Msg::Enter);
    let text = format!("{}", draw(&mut a, 80, 24).backend());
    assert!(!text.contains("alp…"), "{text}");
    assert!(text.contains("alpha"), "{text}");
    // never in contact, and flex peaks
    let mut a = exact_free_motion();
    let text = format!("{}", draw(&mut a, 80, 24).backend());
    assert!(
        text.contains("never in contact") && !text.contains("conta…"),
        "{text}"
    );
    assert!(text.contains("flex τ1"), "{text}");
}

/// A vt100 (or no TERM): the screen in ASCII and without colour, as
/// `flexarm::tui::theme::Capabilities::from_env` decides for it.
#[test]
fn vt100_draws_ascii_without_colour() {
    use flexarm::tui::theme::Capabilities;
    let caps = Capabilities::from_env(|k| (k == "TERM").then(|| "vt100".to_string()));
    assert_eq!((caps.unicode, caps.colors), (false, 0));
    let mut a = app("fig4d");
    a.ui.cursor_t = 1.0;
    dispatch(&mut a, Msg::Resize(80, 24));
    let mut t = Terminal::new(TestBackend::new(80, 24)).expect("test terminal");
    t.draw(|f| flexarm::tui::view::render_for(&a, f.area(), f.buffer_mut(), caps))
        .expect("draw");
    for cell in t.backend().buffer().content() {
        assert!(cell.symbol().is_ascii(), "{:?}", cell.symbol());
        assert_eq!(cell.fg, Color::Reset);
        assert_eq!(cell.bg, Color::Reset);
    }
    insta::assert_snapshot!("vt100_fig4d_80x24", t.backend());
}

/// A long preset file name at 80 columns (a kept-edits file as `R` loaded
/// it before it was put back on its preset): the name is cut with …, and
/// the solve time and the time cursor keep their places.
#[test]
fn long_preset_name_80x24() {
    let p = flexarm::presets::load_embedded("fig4a").unwrap();
    let origin = flexarm::presets::Origin::File(
        "/home/me/.local/state/flexarm/recovered-fig4a-edited_toml-1797762120.toml".into(),
    );
    let mut a = App::new(p.check().unwrap(), origin);
    a.modify_params(|p| p.surface.alpha_deg = 100.0).unwrap();
    dispatch(&mut a, Msg::Tick(Duration::ZERO));
    a.ui.cursor_t = 1.0;
    snap("long_preset_name_80x24", &mut a, 80, 24);
}
