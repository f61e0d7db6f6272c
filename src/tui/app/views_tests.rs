//! The unit tests of `views.rs` (src/tui/app/views.rs), kept apart so that the module reads as what it does.

use super::*;
use crate::tui::app::inline::update;
use crate::tui::app::update as raw;
use std::time::Duration;

fn app() -> App {
    App::with_preset("fig4d").unwrap()
}

/// The answer the view worker would give to what is pending.
fn answer(a: &App) -> ViewsDone {
    let p = a.jobs.view.clone().expect("a request is pending");
    let answer = compute(&p.work, &mut Workspace::default(), &|_| true).unwrap();
    ViewsDone { id: p.id, answer }
}

#[test]
fn c_cycles_the_compare_views_and_esc_goes_back_to_the_single_case() {
    // the keys alone: what the views would compute is not computed
    let mut a = app();
    let mut seen = Vec::new();
    for _ in 0..4 {
        raw(&mut a, Msg::Compare);
        seen.push(a.ui.view);
    }
    assert_eq!(seen, [View::Alphas, View::Grid, View::Loaded, View::Single]);
    for presses in 1..=3 {
        for _ in 0..presses {
            raw(&mut a, Msg::Compare);
        }
        assert!(a.ui.view.is_compare());
        raw(&mut a, Msg::Cancel);
        assert_eq!(a.ui.view, View::Single, "after {presses} c");
    }
    // g shows the heat map and leaves it; c from it goes to the first
    // compare view, Esc back to the single case
    raw(&mut a, Msg::HeatMap);
    assert_eq!(a.ui.view, View::HeatMap);
    raw(&mut a, Msg::HeatMap);
    assert_eq!(a.ui.view, View::Single);
    raw(&mut a, Msg::HeatMap);
    raw(&mut a, Msg::Compare);
    assert_eq!(a.ui.view, View::Alphas);
    raw(&mut a, Msg::HeatMap);
    raw(&mut a, Msg::Cancel);
    assert_eq!(a.ui.view, View::Single);
    // Esc in the single case still goes back to all charts
    raw(&mut a, Msg::Zoom);
    raw(&mut a, Msg::Cancel);
    assert_eq!(a.ui.zoom, crate::tui::app::Zoom::Grid);
}

#[test]
fn a_compare_view_shows_its_cases_for_the_edited_parameters() {
    let mut a = app();
    update(&mut a, Msg::Compare);
    update(&mut a, Msg::Compare);
    let held = current(&a).expect("solved inline");
    let Work::Cases(cases) = &held.work else {
        panic!("cases")
    };
    assert_eq!(cases.len(), 12);
    assert_eq!(
        (cases[0].surface.rx, cases[0].surface.alpha_deg),
        (1.3, 90.0)
    );
    assert_eq!(
        (cases[11].surface.rx, cases[11].surface.alpha_deg),
        (1.5, 120.0)
    );
    // an edit of a shared parameter (the tip mass) recomputes them all
    for _ in 0..8 {
        update(&mut a, Msg::Down);
    }
    assert_eq!(a.focused_field().key, "arm.tip_mass");
    update(&mut a, Msg::Step(1));
    let held = current(&a).expect("solved inline again");
    let Work::Cases(cases) = &held.work else {
        panic!("cases")
    };
    assert!(cases
        .iter()
        .all(|p| p.arm.tip_mass == a.doc.params.arm.tip_mass));
    // the alphas keep the edited rx; edited against loaded is the pair
    assert_eq!(compare_cases(&a, View::Alphas).len(), 4);
    let pair = compare_cases(&a, View::Loaded);
    assert_eq!((&pair[0], &pair[1]), (&a.doc.params, &a.doc.baseline));
}

#[test]
fn every_view_is_left_to_the_worker_however_quick() {
    let mut a = app();
    raw(&mut a, Msg::Compare);
    assert!(current(&a).is_none());
    assert_eq!(a.jobs.view.as_ref().map(|p| p.work.len()), Some(4));
    raw(&mut a, Msg::Compare);
    assert!(current(&a).is_none());
    assert_eq!(a.jobs.view.as_ref().map(|p| p.work.len()), Some(12));
    // the heat map always goes to the worker
    raw(&mut a, Msg::HeatMap);
    let p = a.jobs.view.clone().expect("pending");
    assert!(matches!(p.work, Work::Map(_)));
    assert_eq!(p.work.len(), 21 * 16);
    // progress is taken for the pending request only
    raw(&mut a, Msg::ViewsProgress(p.id + 7, 5));
    assert_eq!(a.jobs.view.as_ref().map(|p| p.done), Some(0));
    raw(&mut a, Msg::ViewsProgress(p.id, 120));
    assert_eq!(a.jobs.view.as_ref().map(|p| p.done), Some(120));
    // and leaving the view drops the request
    raw(&mut a, Msg::Cancel);
    assert!(a.jobs.view.is_none());
}

#[test]
fn the_forward_check_always_goes_to_the_worker_and_follows_every_edit() {
    let mut a = App::with_preset("gentle-contact").unwrap();
    raw(&mut a, Msg::Forward);
    assert_eq!(a.ui.view, View::Forward);
    let p = a.jobs.view.clone().expect("pending");
    assert_eq!(p.work, Work::Forward(Box::new(a.doc.params.clone())));
    assert_eq!(p.work.len(), forward_sets(&a.doc.params).len());
    assert!(current(&a).is_none() && previous(&a).is_none());
    raw(&mut a, Msg::ViewsProgress(p.id, 1));
    assert_eq!(a.jobs.view.as_ref().map(|p| p.done), Some(1));
    // the answer is held for these parameters only
    let done = answer(&a);
    raw(&mut a, Msg::ViewsDone(Box::new(done)));
    assert!(matches!(
        current(&a).map(|c| &c.answer),
        Some(Answer::Forward(r)) if r.is_ok()
    ));
    a.modify_params(|p| p.arm.tip_mass = 0.2).unwrap();
    raw(&mut a, Msg::Tick(Duration::ZERO));
    assert!(current(&a).is_none());
    let newer = a.jobs.view.clone().expect("a newer request");
    assert!(newer.id > p.id);
    // c from it goes to the first compare view, Esc back
    raw(&mut a, Msg::Compare);
    assert_eq!(a.ui.view, View::Alphas);
    raw(&mut a, Msg::Forward);
    raw(&mut a, Msg::Cancel);
    assert_eq!(a.ui.view, View::Single);
    assert!(a.jobs.view.is_none());
}

#[test]
fn a_compare_view_shows_its_previous_cases_marked_until_the_new_come() {
    let mut a = app();
    raw(&mut a, Msg::Compare);
    raw(&mut a, Msg::Compare);
    let done = answer(&a);
    raw(&mut a, Msg::ViewsDone(Box::new(done)));
    assert!(current(&a).is_some());
    // an edit whose twelve cases are too slow to solve inline: ten
    // times the samples
    let mut p = a.doc.params.params().clone();
    p.trajectory.samples = 20_001;
    a.accept(p.check().expect("checked"));
    raw(&mut a, Msg::Tick(Duration::ZERO));
    assert!(current(&a).is_none());
    let before = previous(&a).expect("the cases before the edit");
    let Work::Cases(cases) = &before.work else {
        panic!("cases")
    };
    assert_eq!(cases[0].trajectory.samples, 2001);
    let done = answer(&a);
    raw(&mut a, Msg::ViewsDone(Box::new(done)));
    assert!(current(&a).is_some() && previous(&a).is_none());
    // another view's cases are never shown as this one's (its cases
    // left to the worker whatever this machine's speed: the last solve
    // taken as slow)
    a.results.solve_time = Duration::from_millis(100);
    raw(&mut a, Msg::Compare);
    assert!(current(&a).is_none() && previous(&a).is_none());
}

#[test]
fn results_for_parameters_no_longer_current_are_dropped() {
    let mut a = app();
    raw(&mut a, Msg::HeatMap);
    let old = answer(&a);
    // the parameters change while the map is computed (as an undo or a
    // preset loaded would change them)
    a.modify_params(|p| p.arm.tip_mass = 0.3).unwrap();
    raw(&mut a, Msg::Tick(Duration::ZERO));
    let newer = a.jobs.view.clone().expect("a newer request");
    assert_ne!(newer.id, old.id);
    raw(&mut a, Msg::ViewsDone(Box::new(old)));
    assert!(a.results.map.is_none(), "the stale map is not held");
    assert!(current(&a).is_none());
    assert_eq!(a.jobs.view.as_ref().map(|p| p.id), Some(newer.id));
    // the answer to the newer request is held and shown
    let fresh = answer(&a);
    raw(&mut a, Msg::ViewsDone(Box::new(fresh)));
    assert!(a.jobs.view.is_none());
    let held = current(&a).expect("the map of the current parameters");
    let Work::Map(sweep) = &held.work else {
        panic!("a map")
    };
    assert_eq!(sweep.base.arm.tip_mass, 0.3);
    // a map held for older parameters is not current either
    a.modify_params(|p| p.arm.tip_mass = 0.2).unwrap();
    assert!(current(&a).is_none());
}

#[test]
fn the_heat_map_cursor_moves_over_the_cells_and_enter_loads_one_undoably() {
    let mut a = app();
    let before = a.doc.params.clone();
    update(&mut a, Msg::HeatMap);
    let sweep = map_sweep(&a.doc.params, 21, 16).unwrap();
    // it starts on the case loaded: rx 1.4 m, alpha 120 deg
    assert_eq!(cell_index(&sweep, a.ui.cell), (10, 15));
    update(&mut a, Msg::Up);
    update(&mut a, Msg::Step(-1));
    update(&mut a, Msg::Step(-1));
    assert_eq!(a.ui.cell, (1.38, 116.0));
    // the edges hold
    update(&mut a, Msg::Step(50));
    assert_eq!(a.ui.cell.1, 120.0);
    for _ in 0..30 {
        update(&mut a, Msg::Down);
    }
    assert_eq!(a.ui.cell.0, 1.6);
    update(&mut a, Msg::Step(-10));
    assert_eq!(a.ui.cell, (1.6, 100.0));
    // the panels did not move, nothing was edited
    assert_eq!(a.doc.params, before);
    assert_eq!(a.focused_field().key, "arm.l1");
    // Tab and Shift-Tab cycle the figure shaded
    update(&mut a, Msg::PrevPanel);
    assert_eq!(a.ui.figure, figures().len() - 1);
    update(&mut a, Msg::NextPanel);
    update(&mut a, Msg::NextPanel);
    assert_eq!(a.ui.figure, 1);
    assert_eq!(a.ui.panel, 0);
    // Enter loads the cell as one edit and goes back to the single case
    update(&mut a, Msg::Enter);
    assert_eq!(a.ui.view, View::Single);
    assert_eq!(
        (a.doc.params.surface.rx, a.doc.params.surface.alpha_deg),
        (1.6, 100.0)
    );
    assert_eq!(a.results.solved_params, a.doc.params, "solved at once");
    assert!(a.modified());
    update(&mut a, Msg::Undo);
    assert_eq!(a.doc.params, before);
    assert!(a.doc.history.is_empty());
}

#[test]
fn a_screen_too_small_takes_no_view_key() {
    // the keys alone: what the views would compute is not computed
    let mut a = app();
    raw(&mut a, Msg::Resize(70, 20));
    raw(&mut a, Msg::Compare);
    raw(&mut a, Msg::HeatMap);
    assert_eq!(a.ui.view, View::Single);
    // a view open when the screen shrinks: its keys do nothing unseen
    raw(&mut a, Msg::Resize(120, 40));
    raw(&mut a, Msg::HeatMap);
    raw(&mut a, Msg::Resize(70, 20));
    let before = a.doc.params.clone();
    for msg in [Msg::Up, Msg::Enter, Msg::Cancel, Msg::HeatMap] {
        raw(&mut a, msg);
    }
    assert_eq!(a.ui.view, View::HeatMap);
    assert_eq!(a.doc.params, before);
    // nothing is computed for a map that cannot be drawn
    assert!(wanted(&a).is_none() && a.jobs.view.is_none());
}
