//! Key press → update → solve → render into a 120×40 `TestBackend`: the
//! workbench's reaction time, at 2001 samples with 8 modes and with the
//! paper's 3 modes.

use criterion::{criterion_group, criterion_main, Criterion};
use flexarm::tui::app::{update, App, Msg};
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
    app.params.flex.modes = modes;
    app.baseline = app.params.clone();
    app.solve_now();
    // focus alpha; every iteration steps it up or down by one degree
    update(&mut app, Msg::NextPanel);
    update(&mut app, Msg::NextPanel);
    update(&mut app, Msg::Down);
    assert_eq!(app.focused_field().key, "surface.alpha_deg");
    update(&mut app, Msg::Resize(120, 40));
    let mut term = Terminal::new(TestBackend::new(120, 40)).expect("terminal");
    let (right, left) = (key(KeyCode::Right), key(KeyCode::Left));
    let mut up = true;
    c.bench_function(
        &format!("key→solve→render 120x40, 2001 samples, {modes} modes"),
        |b| {
            b.iter(|| {
                let k = if up { &right } else { &left };
                up = !up;
                if let Some(msg) = keys::to_msg(k, app.input_mode()) {
                    update(&mut app, msg);
                }
                term.draw(|f| f.render_widget(&app, f.area()))
                    .expect("draw");
                black_box(term.backend().buffer().area);
            })
        },
    );
    assert_eq!(app.solution.series.len(), 2001);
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

fn benches(c: &mut Criterion) {
    bench_modes(c, 8);
    bench_modes(c, 3);
    render_only(c);
}

criterion_group!(tui, benches);
criterion_main!(tui);
