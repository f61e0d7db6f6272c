//! Engine benchmarks: one paper case at 3 and 8 modes, the summary path,
//! all twelve cases, scaling over samples and modes, the forward check
//! (`flexarm simulate`) and the exact inverse.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use flexarm::engine::{solve_with, summarise_only, Solution, Workspace};
use flexarm::params::{Checked, Params};
use flexarm::presets;
use std::hint::black_box;

fn preset(id: &str, overrides: &[String]) -> Checked {
    let mut p: Params = presets::load_embedded(id).expect("embedded preset");
    for o in overrides {
        p.apply_assignment(o).expect("valid override");
    }
    p.check().expect("the check passes")
}

fn one_case(c: &mut Criterion) {
    let mut g = c.benchmark_group("fig4d");
    let rigid = preset("fig4d", &["flex.enabled=false".to_string()]);
    let (mut ws, mut sol) = (Workspace::default(), Solution::default());
    g.bench_function("rigid only", |b| {
        b.iter(|| solve_with(black_box(&rigid), &mut ws, &mut sol))
    });
    let root = preset("fig4d", &["flex.hub=root".to_string()]);
    let (mut ws_root, mut sol_root) = (Workspace::default(), Solution::default());
    g.bench_function("hub on the root slope, 3 sines", |b| {
        b.iter(|| solve_with(black_box(&root), &mut ws_root, &mut sol_root))
    });
    for modes in [3, 8] {
        let p = preset("fig4d", &[format!("flex.modes={modes}")]);
        let (mut ws, mut sol) = (Workspace::default(), Solution::default());
        g.bench_function(BenchmarkId::new("modes", modes), |b| {
            b.iter(|| solve_with(black_box(&p), &mut ws, &mut sol))
        });
    }
    g.finish();
}

/// The summary alone (`engine::summarise_only`: the one-pass models fused
/// into one pass over the samples, no series kept; w_max only where its
/// bound (10.9) can beat the best so far) beside the full solve, fig4d at
/// 2001 samples (and rigid-only, for goal 1's ratio in the same run) and
/// fig3a at 200 001 (what `run --json` does).
fn summary_path(c: &mut Criterion) {
    let mut g = c.benchmark_group("summary path");
    g.sample_size(20);
    let rigid = preset("fig4d", &["flex.enabled=false".to_string()]);
    let mut ws = Workspace::default();
    g.bench_function(
        BenchmarkId::new("fig4d 2001", "rigid only, summary only"),
        |b| b.iter(|| summarise_only(black_box(&rigid), &mut ws)),
    );
    for (id, samples) in [("fig4d", 2001), ("fig3a", 200_001)] {
        let p = preset(id, &[format!("trajectory.samples={samples}")]);
        let (mut ws, mut sol) = (Workspace::default(), Solution::default());
        g.bench_function(
            BenchmarkId::new(format!("{id} {samples}"), "full solve"),
            |b| b.iter(|| solve_with(black_box(&p), &mut ws, &mut sol)),
        );
        let mut ws = Workspace::default();
        g.bench_function(
            BenchmarkId::new(format!("{id} {samples}"), "summary only"),
            |b| b.iter(|| summarise_only(black_box(&p), &mut ws)),
        );
    }
    g.finish();
}

fn all_twelve(c: &mut Criterion) {
    let cases: Vec<Checked> = presets::names()
        .into_iter()
        .filter(|id| id.starts_with("fig"))
        .map(|id| preset(id, &[]))
        .collect();
    assert_eq!(cases.len(), 12);
    let (mut ws, mut sol) = (Workspace::default(), Solution::default());
    c.bench_function("all twelve paper cases", |b| {
        b.iter(|| {
            for p in &cases {
                let _ = black_box(solve_with(black_box(p), &mut ws, &mut sol));
            }
        })
    });
}

fn scaling(c: &mut Criterion) {
    let mut g = c.benchmark_group("samples (3 modes)");
    g.sample_size(20);
    for samples in [1_000usize, 4_000, 16_000, 64_000] {
        let p = preset("fig4d", &[format!("trajectory.samples={samples}")]);
        let (mut ws, mut sol) = (Workspace::default(), Solution::default());
        g.throughput(Throughput::Elements(samples as u64));
        g.bench_with_input(BenchmarkId::from_parameter(samples), &p, |b, p| {
            b.iter(|| solve_with(p, &mut ws, &mut sol))
        });
    }
    g.finish();
    let mut g = c.benchmark_group("modes (2001 samples)");
    g.sample_size(20);
    for modes in [1usize, 2, 4, 8, 16, 32] {
        let p = preset("fig4d", &[format!("flex.modes={modes}")]);
        let (mut ws, mut sol) = (Workspace::default(), Solution::default());
        g.bench_with_input(BenchmarkId::from_parameter(modes), &p, |b, p| {
            b.iter(|| solve_with(p, &mut ws, &mut sol))
        });
    }
    g.finish();
}

/// The forward check of a paper case, both torque sets, open loop: the
/// solve it checks is not timed.
fn forward_check(c: &mut Criterion) {
    use flexarm::simulate::{simulate, TorqueSet};
    let mut g = c.benchmark_group("simulate");
    g.sample_size(20);
    for id in ["fig4d", "gentle-contact"] {
        let p = preset(id, &[]);
        let sol = flexarm::engine::solve(&p).expect("a solution");
        g.bench_function(BenchmarkId::new("rigid and flex torques", id), |b| {
            b.iter(|| {
                simulate(
                    black_box(&p),
                    &sol,
                    &[TorqueSet::Rigid, TorqueSet::Flexible],
                    None,
                )
            })
        });
    }
    g.finish();
}

/// The exact inverse (docs/model.md §14) beside the one-pass solve of the
/// same case: gentle-contact with the hub on the root slope and quintic
/// profiles, at ζ = 0 (window 0.28 s) and the default ζ = 0.02 (4.67 s).
fn exact_inverse(c: &mut Criterion) {
    let mut g = c.benchmark_group("exact inverse");
    g.sample_size(20);
    let base = [
        "flex.hub=root".to_string(),
        "trajectory.joint1.profile=quintic".to_string(),
        "trajectory.joint2.profile=quintic".to_string(),
    ];
    for zeta in ["0", "0.02"] {
        for inverse in ["one-pass", "exact"] {
            let mut set = base.to_vec();
            set.push(format!("flex.damping_ratio={zeta}"));
            set.push(format!("flex.inverse={inverse}"));
            let p = preset("gentle-contact", &set);
            let (mut ws, mut sol) = (Workspace::default(), Solution::default());
            g.bench_function(BenchmarkId::new(format!("zeta {zeta}"), inverse), |b| {
                b.iter(|| solve_with(black_box(&p), &mut ws, &mut sol))
            });
        }
    }
    g.finish();
}

criterion_group!(
    benches,
    one_case,
    summary_path,
    all_twelve,
    scaling,
    forward_check,
    exact_inverse
);
criterion_main!(benches);
