//! `w_max` against a dense search of the engine's own deflection.
//!
//! docs/model.md §10: `w_max[i]` is the signed W of largest |W| over
//! 0 ≤ x ≤ l2 at sample i, the true maximum (not a grid value). The reference
//! here knows nothing of how the engine finds it: it evaluates
//! `deflection_at(i, x)` (the engine's W from its modal coordinates) on
//! 20 001 equally spaced points, then scans 4 cells either side of every
//! grid maximum of |W| that comes within a relative 1e-4 of the best grid
//! value at 40 points per cell (two summits may share a cell), and refines
//! the best of those by golden-section search on its two fine cells. Why
//! that margin: on a cell of
//! Δx = l2/20 000 a grid point misses the summit it sits next to by at most
//! ½ |W''| Δx², and with at most 36 half-waves on the beam (mode N + 4 = 36 at
//! N = 32, the narrowest hump the shifting method's boundary shapes leave)
//! |W''| ≲ (36π/l2)² |W| there, so ½ (36π/20 000)² = 1.6e-5 relative: every
//! summit that could be the true maximum is refined, with a margin of 6.
//!
//! The runs are random but fixed (SplitMix64, one seed per run, so the quick
//! test's runs are the first of the long one's): any preset, 1–32 modes,
//! both methods, damping ratio 0–3 (one run in ten 3–100), any profile on
//! each joint, travels up to ±2 rad from starts up to ±1 rad, EI log-uniform
//! in 0.1–1e6 N·m², duration 0.5–4 s, 51–401 samples, static or rest start,
//! surface inclination 30°–150° and rx 0.8–1.6 m.

mod support;
use flexarm::engine::Solution;
use support::solve;
use support::{golden_max, preset, SplitMix64};

const PRESETS: [&str; 15] = [
    "fig3a",
    "fig3b",
    "fig3c",
    "fig3d",
    "fig4a",
    "fig4b",
    "fig4c",
    "fig4d",
    "fig5a",
    "fig5b",
    "fig5c",
    "fig5d",
    "free-motion",
    "gentle-contact",
    "quintic-profile",
];

const SEED: u64 = 0x5EED_F1E7_A12B_2024;

/// Below this |W| (m) a deflection is rounding, not bending (a beam of these
/// loads and EI ≤ 1e6 N·m² bends by ≳ 1e-8 m); the tolerance does not shrink
/// further and the sign is not checked.
const TINY: f64 = 1e-14;

/// Relative tolerance of w_max against the refined reference.
const REL_TOL: f64 = 1e-9;

/// The parameters of run `r`, as key=value assignments.
fn random_run(r: u64) -> (String, Vec<String>) {
    let mut g = SplitMix64(SEED ^ r.wrapping_mul(0x9E37_79B9_7F4A_7C15));
    let id = g.pick(&PRESETS).to_string();
    let profiles = ["cycloidal", "cubic", "quintic"];
    let zeta = if g.unit() < 0.1 {
        g.range(3.0, 100.0)
    } else {
        g.range(0.0, 3.0)
    };
    let a = vec![
        format!("flex.modes={}", g.int(1, 32)),
        format!("flex.method={}", g.pick(&["shifting", "assumed-modes"])),
        format!("flex.damping_ratio={zeta}"),
        format!("trajectory.joint1.profile={}", g.pick(&profiles)),
        format!("trajectory.joint2.profile={}", g.pick(&profiles)),
        format!("trajectory.joint1.start={}", g.range(-1.0, 1.0)),
        format!("trajectory.joint2.start={}", g.range(-1.0, 1.0)),
        format!("trajectory.joint1.travel={}", g.range(-2.0, 2.0)),
        format!("trajectory.joint2.travel={}", g.range(-2.0, 2.0)),
        format!("arm.ei2={}", g.log_range(0.1, 1e6)),
        format!("trajectory.duration={}", g.range(0.5, 4.0)),
        format!("trajectory.samples={}", g.int(51, 401)),
        format!("flex.initial={}", g.pick(&["static", "rest"])),
        format!("surface.alpha_deg={}", g.range(30.0, 150.0)),
        format!("surface.rx={}", g.range(0.8, 1.6)),
    ];
    (id, a)
}

/// The signed W of largest |W| at sample i, where, and how far W's own
/// rounding blurs it: dense scan, then a fine scan and golden-section
/// refinement around every candidate summit (see the module doc).
fn dense_reference(sol: &Solution, i: usize, l2: f64) -> (f64, f64, f64) {
    const CELLS: usize = 20_000;
    // half-width of the window refined around a candidate, in cells, and
    // fine-scan points per cell
    const REACH: usize = 4;
    const FINE: usize = 40;
    let xs: Vec<f64> = (0..=CELLS).map(|k| l2 * k as f64 / CELLS as f64).collect();
    let ws: Vec<f64> = xs.iter().map(|&x| sol.deflection_at(i, x)).collect();
    let best = ws.iter().fold(0.0f64, |m, w| m.max(w.abs()));
    // Candidates: grid maxima of |W| within 1e-4 of the best grid value
    // (the grid's own error is below 1.6e-5, module doc), highest first. On
    // a top flat to rounding, rounding makes every other grid point a
    // "maximum"; a candidate within the window of one already refined is
    // covered by that window's fine scan and skipped.
    let mut cands: Vec<usize> = (0..=CELLS)
        .filter(|&k| {
            let a = ws[k].abs();
            let left = if k > 0 { ws[k - 1].abs() } else { 0.0 };
            let right = if k < CELLS { ws[k + 1].abs() } else { 0.0 };
            a >= left && a >= right && a >= best * (1.0 - 1e-4)
        })
        .collect();
    cands.sort_by(|&a, &b| ws[b].abs().total_cmp(&ws[a].abs()));
    let mut windows: Vec<(usize, usize)> = Vec::new();
    let (mut bx, mut bw) = (0.0f64, 0.0f64);
    for k in cands {
        if windows.iter().any(|&(lo, hi)| lo <= k && k <= hi) {
            continue;
        }
        let (lo, hi) = (k.saturating_sub(REACH), (k + REACH).min(CELLS));
        windows.push((lo, hi));
        // fine scan of the window (two summits closer than a cell show as
        // one grid maximum: the scan picks the higher), then golden section
        // on the two fine cells around its best point, where |W| is unimodal
        let m = (hi - lo) * FINE;
        let sub = |j: usize| xs[lo] + (xs[hi] - xs[lo]) * j as f64 / m as f64;
        let (mut jb, mut wb) = (0, 0.0f64);
        for j in 0..=m {
            let w = sol.deflection_at(i, sub(j)).abs();
            if w > wb {
                (jb, wb) = (j, w);
            }
        }
        let (x, _) = golden_max(
            |x| sol.deflection_at(i, x).abs(),
            sub(jb.saturating_sub(1)),
            sub((jb + 1).min(m)),
            1e-13 * l2,
        );
        for (xx, w) in [
            (x, sol.deflection_at(i, x)),
            (sub(jb), sol.deflection_at(i, sub(jb))),
        ] {
            if w.abs() > bw.abs() {
                (bx, bw) = (xx, w);
            }
        }
    }
    // The rounding noise of W near the summit: the spread of W over 17
    // points within ±8e-10 l2 of it, where W itself changes by less than
    // ½ (36π/l2)² |W| (8e-10 l2)² ≈ 4e-15 |W|. The shifting method builds W
    // from terms of size ~ a(x) theta2 (0.1 m and more) that cancel to W, so
    // for a stiff link (W ~ 1e-8 m) its rounding is ~1e-16 m, 1e-8 of W: the
    // maximum is not defined more finely than that.
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for j in -8..=8 {
        let w = sol.deflection_at(i, (bx + j as f64 * 1e-10 * l2).clamp(0.0, l2));
        lo = lo.min(w);
        hi = hi.max(w);
    }
    (bx, bw, hi - lo)
}

/// The worst cases found: by relative error, and by error over tolerance.
#[derive(Default)]
struct Worst {
    rel: f64,
    rel_what: String,
    over_tol: f64,
    tol_what: String,
}

/// Checks `runs` random runs, `per_run` random samples each; returns the
/// number of samples checked, the misses (descriptions) and the worst case.
fn check_runs(runs: std::ops::Range<u64>, per_run: usize) -> (usize, Vec<String>, Worst) {
    let mut misses = Vec::new();
    let mut worst = Worst::default();
    let mut checked = 0;
    for r in runs {
        let (id, assigns) = random_run(r);
        let refs: Vec<&str> = assigns.iter().map(String::as_str).collect();
        let p = preset(&id, &refs);
        let sol = solve(&p);
        let s = &sol.series;
        let n = s.t.len();
        assert_eq!(s.w_max.len(), n, "run {r}: w_max has one value per sample");
        let mut g = SplitMix64(SEED.rotate_left(17) ^ r);
        for _ in 0..per_run {
            let i = g.int(0, n - 1);
            let (x_ref, w_ref, noise) = dense_reference(&sol, i, p.arm.l2);
            let w = s.w_max[i];
            checked += 1;
            let err = (w - w_ref).abs();
            let scale = w_ref.abs().max(TINY);
            let rel = err / scale;
            // 1e-9 relative, but not finer than W's own rounding (the engine
            // evaluates W by its own path, with a rounding of the same size)
            let tol = REL_TOL * scale + 4.0 * noise;
            let wrong_sign = w_ref.abs() > TINY && w.signum() != w_ref.signum();
            let what = format!(
                "run {r} ({id} {}), sample {i} (t = {:.6} s): w_max {w:.12e} m, dense reference {w_ref:.12e} m \
                 at x = {x_ref:.9} m (rounding of W there {noise:.1e} m), relative error {rel:.3e}, \
                 {:.3} of the tolerance{}",
                assigns.join(" "),
                s.t[i],
                err / tol,
                if wrong_sign { ", WRONG SIGN" } else { "" }
            );
            // a wrong sign has rel ≈ 2, so it is the worst case by itself
            if rel > worst.rel {
                worst.rel = rel;
                worst.rel_what = what.clone();
            }
            if err / tol > worst.over_tol {
                worst.over_tol = err / tol;
                worst.tol_what = what.clone();
            }
            if err > tol || wrong_sign || !w.is_finite() {
                misses.push(what);
            }
        }
    }
    (checked, misses, worst)
}

fn report(runs: std::ops::Range<u64>, per_run: usize) {
    let (checked, misses, worst) = check_runs(runs.clone(), per_run);
    let none = || "none (all exact)".to_string();
    let or_none = |s: &String| if s.is_empty() { none() } else { s.clone() };
    eprintln!(
        "w_max dense check: runs {runs:?}, {checked} samples, {} misses (beyond 1e-9 relative \
         and W's own rounding);\n  largest relative error: {}\n  largest over the tolerance: {}",
        misses.len(),
        or_none(&worst.rel_what),
        or_none(&worst.tol_what)
    );
    assert!(
        misses.is_empty(),
        "{} of {checked} samples miss the true max|W| by more than {REL_TOL:e} relative plus W's \
         rounding (or have the wrong sign); worst: {}\nfirst misses:\n{}",
        misses.len(),
        worst.tol_what,
        misses
            .iter()
            .take(5)
            .map(String::as_str)
            .collect::<Vec<_>>()
            .join("\n")
    );
}

// The quick check: runs 0..150, 4 samples each, in two halves so that the
// two halves run in parallel (each about 2.3 s of one core in a debug build:
// a reference costs 20 001 evaluations of W plus its refinements).
//
// No misses; the worst relative error is 2.1e-10
// (run 73: fig5c, shifting, 21 modes, EI = 3.4e4 N·m², sample 198).

#[test]
fn w_max_is_the_dense_maximum_on_random_runs_0_to_75() {
    report(0..75, 4);
}

#[test]
fn w_max_is_the_dense_maximum_on_random_runs_75_to_150() {
    report(75..150, 4);
}

// The long check, by hand: cargo test --release --test w_max_dense -- --ignored
// (runs 0..2000, 20 samples each; its first runs are the quick check's, with
// more samples; about 2 min in a release build on 2 shared cores, too long
// for CI in a debug build, so the quick check above is what CI runs).
//
// With the certified tracker (docs/model.md (10.6)–(10.8)) it finds no miss
// in its 40 000 samples.
#[test]
#[ignore = "long: 2 000 runs × 20 samples; run with cargo test --release -- --ignored"]
fn w_max_is_the_dense_maximum_on_2000_random_runs() {
    report(0..2000, 20);
}

#[test]
fn the_reference_finds_a_known_maximum() {
    // The reference itself, on a case with a closed form: no motion, gravity
    // off, tip pressed on the surface, so the root moment is constant and
    // the shifting method's W is exactly the static −B(x) M/EI
    // (B = −L x/3 + x²/2 − x³/(6L)), whose extreme is at x = L(1 − 1/√3).
    let p = preset(
        "fig4d",
        &[
            "trajectory.joint1.travel=0",
            "trajectory.joint2.travel=0",
            "arm.gravity=0",
            "surface.stiffness=10",
            "trajectory.samples=11",
        ],
    );
    let sol = solve(&p);
    let (l, ei) = (p.arm.l2, p.arm.ei2);
    let m = sol.series.tau2_rigid[5];
    let xs = l * (1.0 - 1.0 / 3f64.sqrt());
    let b = -l * xs / 3.0 + xs * xs / 2.0 - xs.powi(3) / (6.0 * l);
    let exact = -b * m / ei;
    let (x, w, _) = dense_reference(&sol, 5, l);
    assert!(
        (w - exact).abs() <= 1e-12 * exact.abs() && (x - xs).abs() < 1e-6,
        "reference {w:.15e} at {x:.9} vs exact {exact:.15e} at {xs:.9}"
    );
}
