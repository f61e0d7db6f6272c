//! The unit tests of `update.rs` (src/tui/app/update.rs), kept apart so that the module reads as what it does.

use super::*;
use crate::engine::Solution;
use crate::params::Panel;
use crate::tui::app::inline::{quits, update};
use crate::tui::app::{WriteError, Written};
use std::time::Duration;

fn app() -> App {
    App::with_preset("fig3a").unwrap()
}

/// The solve `effects` ask for, if one.
fn solve_asked(effects: &[Effect]) -> Option<&super::super::SolveJob> {
    effects.iter().find_map(|e| match e {
        Effect::Solve(job) => Some(job.as_ref()),
        _ => None,
    })
}

/// The worker's answer to `job`.
fn worker_solves(job: &super::super::SolveJob) -> Msg {
    let solution = crate::engine::solve(&job.params);
    Msg::Solved(Box::new(Solved {
        generation: job.generation,
        params: job.params.clone(),
        solution,
        arm_omega1: None,
        elapsed: Duration::from_millis(1),
    }))
}

#[test]
fn update_solves_nothing_itself_and_an_export_waits_for_the_run() {
    let mut a = app();
    let before = a.results.solution.series.tau1_flex.clone();
    let asked = super::update(&mut a, Msg::Step(1));
    let job = solve_asked(&asked).expect("a solve asked for").clone();
    assert_eq!(job.params, a.doc.params);
    assert!(a.solving(), "left to the executor, however quick");
    assert_eq!(a.results.solution.series.tau1_flex, before);
    // asked once: the next message does not ask again
    assert!(solve_asked(&super::update(&mut a, Msg::Tick(Duration::ZERO))).is_none());
    super::update(&mut a, Msg::Export);
    let asked = super::update(&mut a, Msg::Enter);
    assert!(
        asked.is_empty(),
        "not written before the run is in: {asked:?}"
    );
    let Mode::Prompt(pr) = &a.ui.mode else {
        panic!("the prompt stays open")
    };
    assert_eq!(pr.error.as_deref(), Some(WAITING));
    let answered = super::update(&mut a, worker_solves(&job));
    assert!(!a.solving());
    assert!(
        matches!(answered.as_slice(), [Effect::WriteFile(w)] if matches!(w.content, super::super::Content::Csv(_))),
        "{answered:?}"
    );
}

#[test]
fn a_newer_edit_asks_a_newer_solve_and_the_older_answer_is_dropped() {
    let mut a = app();
    let first = solve_asked(&super::update(&mut a, Msg::Step(1)))
        .expect("asked")
        .clone();
    let second = solve_asked(&super::update(&mut a, Msg::Step(1)))
        .expect("asked again")
        .clone();
    assert!(second.generation > first.generation);
    // the older answer is shown (it is newer than what is shown) but the
    // parameters are still being solved
    super::update(&mut a, worker_solves(&first));
    assert!(a.solving());
    assert_eq!(a.results.solved_params, first.params);
    super::update(&mut a, worker_solves(&second));
    assert!(!a.solving());
    assert_eq!(a.results.solved_params, second.params);
    // an answer older than the one shown never replaces it
    super::update(&mut a, worker_solves(&first));
    assert_eq!(a.results.solved_params, second.params);
    // a stopped solve says nothing
    let third = solve_asked(&super::update(&mut a, Msg::Step(1)))
        .expect("asked")
        .clone();
    let stopped = Msg::Solved(Box::new(Solved {
        generation: third.generation,
        params: third.params.clone(),
        solution: Err(crate::engine::SolveError::Stopped),
        arm_omega1: None,
        elapsed: Duration::ZERO,
    }));
    let asked = super::update(&mut a, stopped);
    assert!(a.solving() && a.ui.notice.is_none(), "{:?}", a.ui.notice);
    // and asks nothing again: the solve asked for is still the one running
    assert!(solve_asked(&asked).is_none(), "{asked:?}");
}

#[test]
fn a_lost_solver_refuses_the_parameters_it_lost_and_asks_nothing_again() {
    let mut a = app();
    let before = a.doc.params.clone();
    let job = solve_asked(&super::update(&mut a, Msg::Step(1)))
        .expect("asked")
        .clone();
    let asked = super::update(
        &mut a,
        Msg::JobLost(super::super::JobKind::Solve, job.generation),
    );
    assert!(solve_asked(&asked).is_none(), "{asked:?}");
    assert!(!a.solving());
    assert_eq!(a.doc.params, before, "the edit is undone");
    assert!(
        matches!(&a.ui.notice, Some(Notice::Error(e)) if e.contains("stopped unexpectedly")),
        "{:?}",
        a.ui.notice
    );
}

#[test]
fn a_loaded_preset_whose_run_cannot_be_computed_is_unloaded() {
    let mut a = app();
    let (origin, baseline) = (a.doc.origin.clone(), a.doc.baseline.clone());
    let mut p = a.doc.params.params().clone();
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
    let asked = super::update(
        &mut a,
        Msg::PresetRead(Box::new(super::super::PresetRead {
            entry,
            result: Ok(p),
        })),
    );
    assert_eq!(a.preset_label(), "soft.toml");
    assert!(a.solving());
    let answer = worker_solves(solve_asked(&asked).expect("asked"));
    let Msg::Solved(s) = &answer else {
        unreachable!()
    };
    assert!(s.solution.is_err(), "the exact inverse of so soft a link");
    super::update(&mut a, answer);
    assert_eq!(
        (a.doc.origin.clone(), a.doc.baseline.clone()),
        (origin, baseline)
    );
    assert!(
        matches!(&a.ui.notice, Some(Notice::Error(e)) if e.ends_with("soft.toml was not loaded")),
        "{:?}",
        a.ui.notice
    );
}

#[test]
fn t_switches_the_theme_and_no_colour_stays_so() {
    let mut a = app();
    a.ui.color = super::super::ColorMode::Ansi16;
    update(&mut a, Msg::ToggleTheme);
    assert_eq!(a.ui.color, super::super::ColorMode::Light);
    update(&mut a, Msg::ToggleTheme);
    assert_eq!(a.ui.color, super::super::ColorMode::Ansi16);
    a.ui.color = super::super::ColorMode::None;
    update(&mut a, Msg::ToggleTheme);
    assert_eq!(a.ui.color, super::super::ColorMode::None);
    assert!(matches!(&a.ui.notice, Some(Notice::Info(m)) if m.contains("nothing to switch")));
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
    let before = a.doc.params.clone();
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
    assert_eq!(a.doc.params, before);
    assert_eq!(a.ui.mode, Mode::Normal);
    // an entry opened before the shrink takes Esc, not typing
    update(&mut a, Msg::Resize(120, 40));
    update(&mut a, Msg::Enter);
    assert!(matches!(a.ui.mode, Mode::Editing(_)));
    update(&mut a, Msg::Resize(70, 20));
    update(&mut a, Msg::Input('9'));
    update(&mut a, Msg::Cancel);
    assert_eq!(a.ui.mode, Mode::Normal);
    assert_eq!(a.doc.params, before);
    // q still quits (nothing is edited, so without asking)
    assert!(quits(&update(&mut a, Msg::Quit)));
}

#[test]
fn cursor_clamps_and_play_stops_at_end() {
    let mut a = app();
    update(&mut a, Msg::Cursor(-5));
    assert_eq!(a.ui.cursor_t, 0.0);
    update(&mut a, Msg::TogglePlay);
    assert!(a.ui.playing);
    update(&mut a, Msg::Tick(Duration::from_millis(500)));
    assert!((a.ui.cursor_t - 0.5).abs() < 1e-12);
    update(&mut a, Msg::Tick(Duration::from_secs(5)));
    assert!(!a.ui.playing);
    assert_eq!(a.ui.cursor_t, 2.0);
    assert_eq!(a.cursor_index(), 2000);
    // space at the end replays from the start
    update(&mut a, Msg::TogglePlay);
    assert_eq!(a.ui.cursor_t, 0.0);
}

#[test]
fn the_cursor_covers_the_exact_inverses_whole_span() {
    // the series run over [−T_pre, T + T_post]: Home, End, the steps,
    // play and a click reach both ends, and cursor_index follows
    let mut a = App::with_exact_inverse("free-motion");
    let s = &a.results.solution.series;
    let (n, t_first, t_last) = (s.len(), s.t[0], s.t[s.len() - 1]);
    assert!(t_first < -0.19 && t_last > 2.19, "{t_first} {t_last}");
    assert_eq!(a.series_span(), [t_first, t_last]);
    // the default window is the motion with a quarter of T either side,
    // within the series (which here is shorter than that): all of it
    let t = a.duration();
    let window = [t_first.max(-0.25 * t), t_last.min(1.25 * t)];
    assert_eq!(a.time_span(), window);
    assert_eq!(window, [t_first, t_last]);
    update(&mut a, Msg::CursorStart);
    assert_eq!(a.ui.cursor_t, t_first);
    assert_eq!(a.cursor_index(), 0);
    update(&mut a, Msg::CursorEnd);
    assert_eq!(a.ui.cursor_t, t_last);
    assert_eq!(a.cursor_index(), n - 1);
    // each sample's own time finds that sample
    for i in [0, 1, n / 7, n / 2, n - 2, n - 1] {
        a.ui.cursor_t = a.results.solution.series.t[i];
        assert_eq!(a.cursor_index(), i, "t = {}", a.ui.cursor_t);
    }
    // t = 0, where the motion starts, is a sample inside the span
    a.ui.cursor_t = 0.0;
    assert_eq!(a.results.solution.series.t[a.cursor_index()], 0.0);
    // the steps stop at the ends of the span, not at 0 and T
    update(&mut a, Msg::Cursor(-5));
    assert!(a.ui.cursor_t < 0.0);
    for _ in 0..30 {
        update(&mut a, Msg::Cursor(-5));
    }
    assert_eq!(a.ui.cursor_t, t_first);
    for _ in 0..30 {
        update(&mut a, Msg::Cursor(5));
    }
    assert_eq!(a.ui.cursor_t, t_last);
    // play from the start runs past T to the end of the settling
    update(&mut a, Msg::CursorStart);
    update(&mut a, Msg::TogglePlay);
    update(&mut a, Msg::Tick(Duration::from_millis(100)));
    assert!((a.ui.cursor_t - (t_first + 0.1)).abs() < 1e-12);
    update(&mut a, Msg::Tick(Duration::from_secs(5)));
    assert!(!a.ui.playing);
    assert_eq!(a.ui.cursor_t, t_last);
    // space at the end replays from the start of the pre-actuation
    update(&mut a, Msg::TogglePlay);
    assert_eq!(a.ui.cursor_t, t_first);
    // a click at the plot's left edge is the span's start
    a.ui.playing = false;
    let area = ratatui::layout::Rect::new(0, 0, a.ui.size.0, a.ui.size.1);
    let screen = layout::screen(area, &a);
    let (_, chart) = screen.charts[0];
    let plot = crate::tui::view::layout::plot_area(chart);
    let mut buf = ratatui::buffer::Buffer::empty(area);
    let hits = crate::tui::view::render_recorded(
        &a,
        area,
        &mut buf,
        crate::tui::theme::Capabilities::FULL,
    );
    mouse(
        &mut a,
        Mouse {
            kind: MouseKind::Down,
            target: hits.at(plot.x, plot.y),
        },
    );
    let cols = f64::from(plot.width);
    let want = t_first + 0.5 / cols * (t_last - t_first);
    assert!(
        (a.ui.cursor_t - want).abs() < 1e-12,
        "{} {want}",
        a.ui.cursor_t
    );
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
    assert_eq!(a.doc.params.arm.rho1, 0.001, "the step stops at the limit");
    let said = format!("{:?}", a.ui.notice);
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
    assert!(quits(&update(&mut a, Msg::Quit)));
    let mut a = app();
    update(&mut a, Msg::Step(1));
    assert!(!quits(&update(&mut a, Msg::Quit)));
    assert_eq!(a.ui.mode, Mode::Confirm(Confirm::Quit));
    assert!(!quits(&update(&mut a, Msg::No)));
    // y is no answer to it (what would it do with the edits?)
    update(&mut a, Msg::Quit);
    assert!(!quits(&update(&mut a, Msg::Yes)) && a.ui.mode == Mode::Confirm(Confirm::Quit));
    // d discards and quits
    assert_eq!(
        update(&mut a, Msg::Discard),
        vec![Effect::Quit(Quit::AsAsked)]
    );
}

#[test]
fn ctrl_c_twice_keeps_the_edits_and_s_saves_then_quits() {
    let mut a = app();
    update(&mut a, Msg::Step(1));
    update(&mut a, Msg::Quit);
    assert_eq!(
        update(&mut a, Msg::Quit),
        vec![Effect::Quit(Quit::KeepingEdits)],
        "kept for R, as a SIGINT keeps them"
    );
    // s: the save prompt; quit once written
    let mut a = app();
    a.ui.cwd = std::path::PathBuf::from("/nonexistent-flexarm-dir");
    update(&mut a, Msg::Step(1));
    update(&mut a, Msg::Quit);
    update(&mut a, Msg::Save);
    assert!(matches!(&a.ui.mode, Mode::Prompt(p) if p.kind == PromptKind::Save));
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
    let refused = update(&mut a, answer(Err(WriteError::Failed("denied".into()))));
    assert!(!quits(&refused) && matches!(a.ui.mode, Mode::Prompt(_)));
    let saved = update(&mut a, answer(Ok(())));
    assert_eq!(saved, vec![Effect::Quit(Quit::AsAsked)]);
    assert!(!a.modified());
    // Esc in that prompt: no quit after a later save
    let mut a = app();
    update(&mut a, Msg::Step(1));
    update(&mut a, Msg::Quit);
    update(&mut a, Msg::Save);
    update(&mut a, Msg::Cancel);
    assert!(!a.ui.quit_after_save && a.ui.mode == Mode::Normal);
}

#[test]
fn a_half_typed_value_survives_the_quit_question() {
    let mut a = app();
    update(&mut a, Msg::Step(1));
    update(&mut a, Msg::Enter);
    update(&mut a, Msg::Input('0'));
    update(&mut a, Msg::Input('.'));
    update(&mut a, Msg::Quit);
    assert_eq!(a.ui.mode, Mode::Confirm(Confirm::Quit));
    update(&mut a, Msg::No);
    let Mode::Editing(ed) = &a.ui.mode else {
        panic!("{:?}", a.ui.mode)
    };
    assert_eq!(ed.text, "0.");
    update(&mut a, Msg::Input('8'));
    update(&mut a, Msg::Enter);
    assert_eq!(a.doc.params.arm.l1, 0.8);
    // Esc too
    update(&mut a, Msg::Enter);
    update(&mut a, Msg::Input('1'));
    update(&mut a, Msg::Quit);
    update(&mut a, Msg::Cancel);
    assert!(matches!(&a.ui.mode, Mode::Editing(ed) if ed.text == "1"));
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
        let Mode::Editing(ed) = &a.ui.mode else {
            panic!("{:?}", a.ui.mode)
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
    let Mode::Editing(ed) = &a.ui.mode else {
        panic!("{:?}", a.ui.mode)
    };
    assert!(!ed.error.clone().unwrap().contains("not a number"));
}

#[test]
fn undo_says_what_and_redo_takes_it_forward() {
    let mut a = app();
    let l1 = a.doc.params.arm.l1;
    update(&mut a, Msg::Step(1));
    let stepped = a.doc.params.arm.l1;
    update(&mut a, Msg::Undo);
    assert_eq!(a.doc.params.arm.l1, l1);
    let said = format!("{:?}", a.ui.notice);
    assert!(
        said.contains(&format!("undone: arm.l1 {stepped} → {l1}")),
        "{said}"
    );
    assert!(said.contains("nothing more to undo; U redoes"), "{said}");
    // an extra u is taken back by U
    update(&mut a, Msg::Undo);
    assert!(format!("{:?}", a.ui.notice).contains("nothing more to undo (U redoes)"));
    update(&mut a, Msg::Redo);
    assert_eq!(a.doc.params.arm.l1, stepped);
    let said = format!("{:?}", a.ui.notice);
    assert!(
        said.contains(&format!("redone: arm.l1 {l1} → {stepped}")),
        "{said}"
    );
    update(&mut a, Msg::Redo);
    assert_eq!(a.ui.notice, Some(Notice::Info("nothing to redo".into())));
    // a new edit ends the redo
    update(&mut a, Msg::Undo);
    assert_eq!(a.doc.redo.len(), 1);
    update(&mut a, Msg::Down);
    update(&mut a, Msg::Step(1));
    assert!(a.doc.redo.is_empty());
}

#[test]
fn an_edit_already_taken_back_is_not_undone_again() {
    let mut a = app();
    update(&mut a, Msg::Step(1));
    let stepped = a.doc.params.clone();
    update(&mut a, Msg::Step(1));
    // as App::refuse leaves it: the parameters back, the step kept
    a.doc.params = stepped.clone();
    update(&mut a, Msg::Undo);
    let said = format!("{:?}", a.ui.notice);
    assert!(said.contains("undone: arm.l1 0.66 → 0.65"), "{said}");
    assert_ne!(a.doc.params, stepped);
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
    let said = format!("{:?}", a.ui.notice);
    assert!(
        said.contains("undone: the load of fig4d, back to fig3a"),
        "{said}"
    );
    assert!(!a.modified());
    update(&mut a, Msg::Redo);
    assert_eq!(a.preset_label(), "fig4d");
    assert!(!a.modified());
    assert!(format!("{:?}", a.ui.notice).contains("redone: loaded fig4d again"));
    update(&mut a, Msg::Undo);
    assert_eq!(a.preset_label(), "fig3a");
}

#[test]
fn h_and_l_on_a_choice_skip_what_the_check_refuses() {
    // the exact inverse takes quintic, septic or cycloidal profiles only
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
    a.ui.panel = panel;
    a.ui.field[panel] = index;
    assert_eq!(a.focused_field().key, f.key);
    let Kind::Choice(options) = f.kind else {
        panic!()
    };
    let start = f.get(&a.doc.params).to_string();
    let mut seen = vec![start.clone()];
    for _ in 0..options.len() {
        update(&mut a, Msg::Step(1));
        let now = f.get(&a.doc.params).to_string();
        assert!(
            !matches!(a.ui.notice, Some(Notice::Error(_))),
            "{:?}",
            a.ui.notice
        );
        seen.push(now);
    }
    // l goes round the allowed ones and never to cubic
    assert!(!seen.iter().any(|v| v == "cubic"), "{seen:?}");
    assert!(seen.iter().any(|v| v == "quintic"), "{seen:?}");
    assert!(seen.iter().any(|v| v == "cycloidal"), "{seen:?}");
    for _ in 0..options.len() {
        update(&mut a, Msg::Step(-1));
        assert_ne!(f.get(&a.doc.params).to_string(), "cubic");
    }
}

#[test]
fn an_answer_older_than_the_run_shown_is_ignored() {
    let mut a = app();
    a.jobs.generation = 5;
    a.results.solved_generation = 5;
    let old = Solved {
        generation: 3,
        params: a.doc.params.clone(),
        solution: Ok(Solution::default()),
        arm_omega1: None,
        elapsed: Duration::ZERO,
    };
    update(&mut a, Msg::Solved(Box::new(old)));
    assert_eq!(a.results.solution.series.len(), 2001);
}

#[test]
fn the_save_prompt_shows_only_the_latest_error_and_the_status_line_none() {
    let mut a = app();
    a.ui.cwd = std::path::PathBuf::from("/nonexistent-flexarm-dir");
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
    let Mode::Prompt(p) = &a.ui.mode else {
        panic!("{:?}", a.ui.mode)
    };
    assert_eq!(p.error.as_deref(), Some(denied));
    assert_eq!(a.ui.notice, None, "said once, in the prompt");
    // a newer error replaces it
    update(
        &mut a,
        answer(Err(WriteError::BadTarget(
            "x/y.toml: directory x does not exist".into(),
        ))),
    );
    let Mode::Prompt(p) = &a.ui.mode else {
        panic!("{:?}", a.ui.mode)
    };
    assert!(p
        .error
        .as_deref()
        .is_some_and(|e| e.contains("does not exist")));
    // typing a new path takes the old error away
    update(&mut a, Msg::Input('z'));
    let Mode::Prompt(p) = &a.ui.mode else {
        panic!("{:?}", a.ui.mode)
    };
    assert_eq!(p.error, None);
    // and leaving the prompt leaves nothing behind on the status line
    update(&mut a, answer(Err(WriteError::Failed(denied.to_string()))));
    update(&mut a, Msg::Cancel);
    assert_eq!(a.ui.mode, Mode::Normal);
    assert_eq!(a.ui.notice, None);
}

#[test]
fn a_message_lasts_until_the_next_key() {
    let mut a = app();
    update(&mut a, Msg::Undo);
    assert_eq!(a.ui.notice, Some(Notice::Info("nothing to undo".into())));
    // a redraw is no action: the message stays
    update(&mut a, Msg::Redraw);
    assert!(a.ui.notice.is_some());
    // any other key is: z says nothing, so nothing is said
    update(&mut a, Msg::Zoom);
    assert_eq!(a.ui.notice, None);
    // an error too, and a dialog opened after it does not bring it back
    a.error("old");
    update(&mut a, Msg::Help);
    update(&mut a, Msg::Cancel);
    assert_eq!(a.ui.notice, None);
    a.error("old");
    update(&mut a, Msg::Step(1));
    update(&mut a, Msg::Quit);
    update(&mut a, Msg::No);
    assert_eq!(a.ui.notice, None);
}

#[test]
fn a_refused_entry_forgets_its_error_once_the_text_changes() {
    let mut a = app();
    update(&mut a, Msg::Enter);
    update(&mut a, Msg::Input('-'));
    update(&mut a, Msg::Enter);
    let Mode::Editing(ed) = &a.ui.mode else {
        panic!("{:?}", a.ui.mode)
    };
    assert!(ed.error.is_some());
    update(&mut a, Msg::Backspace);
    let Mode::Editing(ed) = &a.ui.mode else {
        panic!("{:?}", a.ui.mode)
    };
    assert_eq!(ed.error, None);
    assert_eq!(a.ui.notice, None);
}

#[test]
fn files_are_asked_for_not_touched() {
    let mut a = app();
    a.ui.cwd = std::path::PathBuf::from("/nonexistent-flexarm-dir");
    assert_eq!(
        update(&mut a, Msg::OpenPicker),
        [Effect::FindPresets(a.ui.cwd.clone())]
    );
    update(&mut a, Msg::Cancel);
    update(&mut a, Msg::Step(1));
    update(&mut a, Msg::Save);
    let asked = update(&mut a, Msg::Enter);
    let [Effect::WriteFile(request)] = asked.as_slice() else {
        panic!("one write expected, got {asked:?}");
    };
    assert_eq!(request.path, a.ui.cwd.join("fig3a-edited.toml"));
    assert!(!request.overwrite);
    // nothing changes until the answer
    assert!(matches!(a.ui.mode, Mode::Prompt(_)));
    assert!(a.modified());
    // the file exists: ask first
    let answer = |result| {
        Msg::Written(Box::new(Written {
            request: request.clone(),
            result,
        }))
    };
    assert!(update(&mut a, answer(Err(WriteError::Exists))).is_empty());
    assert!(matches!(
        a.ui.mode,
        Mode::Confirm(Confirm::Overwrite { .. })
    ));
    let again = update(&mut a, Msg::Yes);
    assert!(matches!(again.as_slice(), [Effect::WriteFile(w)] if w.overwrite));
    // written: the state takes the file's name
    update(&mut a, answer(Ok(())));
    assert_eq!(a.ui.mode, Mode::Normal);
    assert!(!a.modified());
    assert_eq!(a.preset_label(), "fig3a-edited.toml");
}

#[cfg(test)]
mod effects {
    use super::*;

    #[test]
    fn an_export_waiting_for_its_run_goes_with_its_prompt() {
        let mut a = app();
        let job = solve_asked(&super::super::update(&mut a, Msg::Step(1)))
            .expect("asked")
            .clone();
        super::super::update(&mut a, Msg::Export);
        assert!(super::super::update(&mut a, Msg::Enter).is_empty());
        // Esc: the export is not wanted any more
        super::super::update(&mut a, Msg::Cancel);
        let answered = super::super::update(&mut a, worker_solves(&job));
        assert!(
            !answered.iter().any(|e| matches!(e, Effect::WriteFile(_))),
            "{answered:?}"
        );
    }

    #[test]
    fn a_refused_run_tells_the_waiting_prompt_nothing_was_written() {
        let mut a = app();
        super::super::update(&mut a, Msg::Step(1));
        super::super::update(&mut a, Msg::Export);
        super::super::update(&mut a, Msg::Enter);
        let generation = a.jobs.generation;
        super::super::update(
            &mut a,
            Msg::JobLost(crate::tui::app::JobKind::Solve, generation),
        );
        let Mode::Prompt(pr) = &a.ui.mode else {
            panic!("{:?}", a.ui.mode)
        };
        assert!(
            pr.error
                .as_deref()
                .is_some_and(|e| e.starts_with("nothing written")),
            "{:?}",
            pr.error
        );
    }

    #[test]
    fn a_job_lost_behind_a_newer_one_asks_the_newer_one_again() {
        let mut a = app();
        let first = solve_asked(&super::super::update(&mut a, Msg::Step(1)))
            .expect("asked")
            .clone();
        let second = solve_asked(&super::super::update(&mut a, Msg::Step(1)))
            .expect("asked")
            .clone();
        // the worker died on the first, the second went down with it
        let asked = super::super::update(
            &mut a,
            Msg::JobLost(crate::tui::app::JobKind::Solve, first.generation),
        );
        assert_eq!(
            solve_asked(&asked).map(|j| j.generation),
            Some(second.generation)
        );
        assert!(
            a.ui.notice.is_none(),
            "not the newest's fault: {:?}",
            a.ui.notice
        );
    }

    #[test]
    fn leaving_a_view_cancels_its_work_and_m_asks_for_the_mouse() {
        let mut a = app();
        let asked = super::super::update(&mut a, Msg::HeatMap);
        assert!(
            asked.iter().any(|e| matches!(e, Effect::ComputeView(_))),
            "{asked:?}"
        );
        let asked = super::super::update(&mut a, Msg::Cancel);
        assert!(asked.contains(&Effect::CancelView), "{asked:?}");
        assert_eq!(
            super::super::update(&mut a, Msg::ToggleMouse),
            vec![Effect::MouseCapture(false)]
        );
        assert_eq!(
            super::super::update(&mut a, Msg::ToggleMouse),
            vec![Effect::MouseCapture(true)]
        );
    }

    #[test]
    fn a_heat_map_held_for_another_size_is_not_drawn_on_this_one() {
        let mut a = App::with_preset("fig4d").unwrap();
        update(&mut a, Msg::Resize(220, 70));
        update(&mut a, Msg::HeatMap);
        assert!(views::current(&a).is_some(), "computed at 220×70");
        // drawn at 80×24 before the resize is taken: no panic, no map of
        // the other grid
        for (w, h) in [(80, 24), (100, 30), (300, 90)] {
            let area = ratatui::layout::Rect::new(0, 0, w, h);
            let mut buf = ratatui::buffer::Buffer::empty(area);
            crate::tui::view::render(&a, area, &mut buf);
        }
    }
}
