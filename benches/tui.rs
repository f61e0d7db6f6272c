//! Key press → update → solve (the inline executor) → render into a 120×40 `TestBackend`: the
//! workbench's reaction time, at 2001 samples with 8 modes and with the
//! paper's 3 modes; and the same in the compare views, where an edit
//! recomputes every case shown (the four alphas; the paper's twelve cases).

use criterion::{criterion_group, criterion_main, Criterion};
use flexarm::tui::app::{App, Msg};
use flexarm::tui::dispatch;
use flexarm::tui::keys;
use ratatui::backend::TestBackend;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyEventKind, KeyEventState, KeyModifiers};
use ratatui::Terminal;
use std::hint::black_box;

fn key(code: KeyCode) -> KeyEvent {
    KeyEvent {
        code,
        modifiers: KeyModifiers::NONE,
        kind: KeyEventKind::Press,
        state: KeyEventState::NONE,
    }
}

fn bench_modes(c: &mut Criterion, modes: usize) {
    let mut app = App::with_preset("fig4d").expect("preset");
    app.modify_params(|p| p.flex.modes = modes)
        .expect("checked");
    app.doc.baseline = app.doc.params.clone();
    // focus alpha; every iteration steps it up or down by one degree
    dispatch(&mut app, Msg::NextPanel);
    dispatch(&mut app, Msg::NextPanel);
    dispatch(&mut app, Msg::Down);
    assert_eq!(app.focused_field().key, "surface.alpha_deg");
    dispatch(&mut app, Msg::Resize(120, 40));
    steps(
        c,
        &format!("key→solve→render 120x40, 2001 samples, {modes} modes"),
        &mut app,
    );
    assert_eq!(app.results.solution.series.len(), 2001);
}

/// Bench `name`: → and ← in turn on `app`'s focused field (one step up or
/// down), each followed by a redraw of the whole 120×40 screen.
fn steps(c: &mut Criterion, name: &str, app: &mut App) {
    let mut term = Terminal::new(TestBackend::new(120, 40)).expect("terminal");
    let (right, left) = (key(KeyCode::Right), key(KeyCode::Left));
    let mut up = true;
    c.bench_function(name, |b| {
        b.iter(|| {
            let k = if up { &right } else { &left };
            up = !up;
            if let Some(msg) = keys::to_msg(k, app.input_mode()) {
                dispatch(app, msg);
            }
            term.draw(|f| f.render_widget(&*app, f.area()))
                .expect("draw");
            black_box(term.backend().buffer().area);
        })
    });
}

fn render_only(c: &mut Criterion) {
    let app = App::with_preset("fig4d").expect("preset");
    let mut term = Terminal::new(TestBackend::new(120, 40)).expect("terminal");
    c.bench_function("render only 120x40, fig4d", |b| {
        b.iter(|| {
            term.draw(|f| f.render_widget(&app, f.area()))
                .expect("draw");
        })
    });
}

/// An edit of a parameter every case shares (the tip mass, up or down one
/// step) in compare view `presses` (1: the alphas, 2: the grid): the main
/// solve, every case of the view, the redraw.
fn bench_compare(c: &mut Criterion, presses: usize, name: &str) {
    let mut app = App::with_preset("fig4d").expect("preset");
    dispatch(&mut app, Msg::Resize(120, 40));
    for _ in 0..8 {
        dispatch(&mut app, Msg::Down);
    }
    assert_eq!(app.focused_field().key, "arm.tip_mass");
    for _ in 0..presses {
        dispatch(&mut app, Msg::Compare);
    }
    steps(
        c,
        &format!("edit→recompute→render 120x40, {name}"),
        &mut app,
    );
    // every case shown is of the edited parameters
    let held = flexarm::tui::app::current(&app).expect("the view's cases, solved inline");
    assert!(matches!(&held.work, flexarm::tui::app::Work::Cases(cs)
        if cs.iter().all(|p| p.arm.tip_mass == app.doc.params.arm.tip_mass)));
}

fn benches(c: &mut Criterion) {
    bench_modes(c, 8);
    bench_modes(c, 3);
    render_only(c);
    bench_compare(c, 1, "compare view (a): 4 alpha cases");
    bench_compare(c, 2, "paper grid (b): 12 cases");
}

criterion_group!(tui, benches);
criterion_main!(tui);
