//! The paper's question as a sweep: 41 × 31 = 1 271 cases of fig4a over rx
//! 1.2–1.6 m and alpha 90–120° (2001 samples, 3 modes), on every core.

use criterion::{criterion_group, criterion_main, Criterion};
use flexarm::presets;
use flexarm::sweep::{Axis, Sweep};

fn sweep_1271(c: &mut Criterion) {
    let base = presets::load_embedded("fig4a").expect("embedded preset");
    let axes = vec![
        Axis::parse("surface.rx=1.2:1.6:41").expect("axis"),
        Axis::parse("surface.alpha_deg=90:120:31").expect("axis"),
    ];
    let sweep = Sweep::new(base, axes).expect("sweep");
    let mut g = c.benchmark_group("sweep");
    g.sample_size(10);
    g.bench_function("41 x 31 cases (fig4a, 3 modes)", |b| {
        b.iter(|| sweep.run(&|| ()))
    });
    g.finish();
}

criterion_group!(benches, sweep_1271);
criterion_main!(benches);
