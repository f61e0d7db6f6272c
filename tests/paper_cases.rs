//! The paper's twelve cases (docs/model.md §11): its four conclusions asserted
//! from computed results, with the contact intervals checked against the
//! gap's zeros found here by bisection on the closed-form trajectory.

mod common;
use common::preset;
use common::solve;
use flexarm::engine::Solution;
use std::f64::consts::PI;

const ALPHAS: [f64; 4] = [90.0, 100.0, 110.0, 120.0];

fn case(rx_fig: u8, k: usize) -> (String, Solution) {
    let id = format!("fig{rx_fig}{}", ['a', 'b', 'c', 'd'][k]);
    let sol = solve(&preset(&id, &[]));
    (id, sol)
}

/// The horizontal gap of the paper's trajectory at time t, by hand.
fn gap(rx: f64, alpha_deg: f64, t: f64) -> f64 {
    let th1 = 0.16 * (PI * t - (PI * t).sin());
    let th2 = 0.75 * t * t - 0.25 * t * t * t;
    let py = 0.65 * th1.sin() + 0.65 * th2.sin();
    let cot = if alpha_deg == 90.0 {
        0.0
    } else {
        1.0 / alpha_deg.to_radians().tan()
    };
    // rx − p_x with 1 − cos θ = 2 sin²(θ/2), accurate for small angles
    let reach = 1.3 * ((th1 / 2.0).sin().powi(2) + (th2 / 2.0).sin().powi(2));
    (rx - 1.3) + reach + py * cot
}

/// Contact intervals of the exact gap: zeros by a fine scan and bisection.
fn exact_intervals(rx: f64, alpha_deg: f64) -> Vec<(f64, f64)> {
    let n = 20_000;
    let root = |mut a: f64, mut b: f64| {
        for _ in 0..80 {
            let m = 0.5 * (a + b);
            if (gap(rx, alpha_deg, m) > 0.0) == (gap(rx, alpha_deg, a) > 0.0) {
                a = m;
            } else {
                b = m;
            }
        }
        0.5 * (a + b)
    };
    let mut out = Vec::new();
    let mut start = None;
    for i in 1..=n {
        let (t0, t1) = (2.0 * (i - 1) as f64 / n as f64, 2.0 * i as f64 / n as f64);
        let (g0, g1) = (gap(rx, alpha_deg, t0), gap(rx, alpha_deg, t1));
        if g1 > 0.0 && start.is_none() {
            start = Some(if g0 > 0.0 { 0.0 } else { root(t0, t1) });
        }
        if g1 <= 0.0 {
            if let Some(s) = start.take() {
                out.push((s, root(t0, t1)));
            }
        }
    }
    if let Some(s) = start {
        out.push((s, 2.0));
    }
    out
}

#[test]
fn contact_intervals_match_the_exact_gap_zeros() {
    for (f, rx) in [(3u8, 1.3), (4, 1.4), (5, 1.5)] {
        for (k, &alpha) in ALPHAS.iter().enumerate() {
            let (id, sol) = case(f, k);
            let exact = exact_intervals(rx, alpha);
            let got = &sol.summary.contact_intervals;
            assert_eq!(got.len(), exact.len(), "{id}: {got:?} vs {exact:?}");
            for (g, e) in got.iter().zip(&exact) {
                // linear interpolation of the sampled gap: error ~ h² |d''| / 8
                assert!(
                    (g.0 - e.0).abs() < 1e-5 && (g.1 - e.1).abs() < 1e-5,
                    "{id}: {g:?} vs {e:?}"
                );
            }
        }
    }
}

#[test]
fn conclusion_1_rx_1_3_starts_on_the_surface() {
    for k in 0..4 {
        let (id, sol) = case(3, k);
        let s = &sol.series;
        assert_eq!(s.gap[0], 0.0, "{id}: 0.65 + 0.65 is 1.3 exactly");
        assert!(
            !s.contact[0] && s.force_n[0] == 0.0,
            "{id}: zero initial force"
        );
        let iv = &sol.summary.contact_intervals;
        match k {
            // alpha 90: pressed from the first instant to the end
            0 => assert!(
                iv.len() == 1 && iv[0].0 < 1e-3 && iv[0].1 == 2.0,
                "{id}: {iv:?}"
            ),
            // alpha 100, 110: leaves the surface, comes back before the end
            1 | 2 => {
                assert!(!s.contact[1], "{id}: leaves at once");
                assert!(
                    iv.len() == 1 && iv[0].0 > 0.5 && iv[0].1 == 2.0,
                    "{id}: {iv:?}"
                );
            }
            // alpha 120: leaves and never comes back
            _ => assert!(iv.is_empty(), "{id}: {iv:?}"),
        }
    }
}

#[test]
fn conclusion_2_rx_1_4_separates_only_at_120() {
    for k in 0..4 {
        let (id, sol) = case(4, k);
        let f0 = sol.series.force_n[0];
        assert!(
            (f0 - 100.0).abs() < 1e-9,
            "{id}: 0.1 m × 1000 N/m, got {f0}"
        );
        let iv = &sol.summary.contact_intervals;
        if k < 3 {
            assert_eq!(iv, &vec![(0.0, 2.0)], "{id}: never separates");
        } else {
            assert_eq!(iv.len(), 2, "{id}: separates once: {iv:?}");
            assert_eq!(iv[0].0, 0.0);
            assert_eq!(iv[1].1, 2.0, "{id}: contact back by the end");
            assert!(iv[1].0 - iv[0].1 > 0.5, "{id}: for a while");
        }
    }
}

/// The paper says rx = 1.5 never separates. The engine finds that true for
/// 90, 100 and 110 degrees; at 120 degrees the tip leaves the surface for
/// 0.086 s (0.9816 to 1.0679 s), which the exact gap confirms.
#[test]
fn conclusion_3_rx_1_5_separates_briefly_at_120_contrary_to_the_paper() {
    for k in 0..4 {
        let (id, sol) = case(5, k);
        let f0 = sol.series.force_n[0];
        assert!(
            (f0 - 200.0).abs() < 1e-9,
            "{id}: initial force 200 N, got {f0}"
        );
        let iv = &sol.summary.contact_intervals;
        if k < 3 {
            assert_eq!(iv, &vec![(0.0, 2.0)], "{id}");
        } else {
            assert_eq!(iv.len(), 2, "{id}: {iv:?}");
            let (off, on) = (iv[0].1, iv[1].0);
            assert!(
                (off - 0.9816).abs() < 1e-4 && (on - 1.0679).abs() < 1e-4,
                "{id}: {iv:?}"
            );
            // to the sample: the last contact sample and the first one back
            let s = &sol.series;
            assert!(s.contact[981] && !s.contact[982], "{id}");
            assert!(!s.contact[1067] && s.contact[1068], "{id}");
        }
    }
}

#[test]
fn conclusion_4_force_and_torques_fall_as_alpha_grows() {
    for f in [3u8, 4, 5] {
        let sols: Vec<(String, Solution)> = (0..4).map(|k| case(f, k)).collect();
        for w in sols.windows(2) {
            let ((ia, a), (ib, b)) = (&w[0], &w[1]);
            let (sa, sb) = (&a.summary, &b.summary);
            let pairs = [
                ("force", sa.peak_force.value, sb.peak_force.value),
                (
                    "tau1 rigid",
                    sa.peak_tau1_rigid.value,
                    sb.peak_tau1_rigid.value,
                ),
                (
                    "tau2 rigid",
                    sa.peak_tau2_rigid.value,
                    sb.peak_tau2_rigid.value,
                ),
                (
                    "tau1 flex",
                    sa.peak_tau1_flex.value,
                    sb.peak_tau1_flex.value,
                ),
                (
                    "tau2 flex",
                    sa.peak_tau2_flex.value,
                    sb.peak_tau2_flex.value,
                ),
            ];
            for (what, x, y) in pairs {
                assert!(y < x, "{what}: {ib} ({y}) is not below {ia} ({x})");
            }
            // pointwise in time for the force
            for i in 0..a.series.len() {
                assert!(
                    b.series.force_n[i] <= a.series.force_n[i] + 1e-9,
                    "{ib} force at sample {i}"
                );
            }
        }
    }
}

#[test]
fn validity_verdicts_of_the_paper_cases() {
    // docs/model.md §9: outside the 5 % limit in all but fig3d
    for f in [3u8, 4, 5] {
        for k in 0..4 {
            let (id, sol) = case(f, k);
            let r = sol.summary.max_w_over_l2;
            assert_eq!(sol.summary.flex_valid, id == "fig3d", "{id}: {r}");
            assert!(r < 12.0, "{id}: {r}");
        }
    }
    let g = solve(&preset("gentle-contact", &[]));
    assert!(g.summary.max_w_over_l2 < 0.05 && g.summary.flex_valid);
    assert!(
        !g.summary.contact_intervals.is_empty(),
        "gentle-contact has contact"
    );
}
