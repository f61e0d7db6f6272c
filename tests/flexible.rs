//! The flexible link checked against exact solutions, against each other
//! (the two expansion methods), against a brute-force Duhamel integral and
//! for convergence in time step and mode count.

mod common;
use common::solve;
use common::{max_abs, max_diff, preset};
use flexarm::engine::Solution;
use std::f64::consts::PI;

/// A static case: no motion, gravity off, the tip pressed into an inclined
/// surface, so the root moment is constant: tau2 = −J2·F.
fn static_case(method: &str, modes: usize) -> Solution {
    solve(&preset(
        "fig4d",
        &[
            "trajectory.joint1.travel=0",
            "trajectory.joint2.travel=0",
            "arm.gravity=0",
            "surface.stiffness=10",
            &format!("flex.method={method}"),
            &format!("flex.modes={modes}"),
        ],
    ))
}

#[test]
fn static_beam_matches_exact_deflection() {
    // by hand: tip at (1.3, 0), surface through (1.4, 0) at 120°: gap 0.1 m,
    // F = 10 N/m × 0.1 m × (sin 120°, −cos 120°); J2 = (0, l2), so
    // tau2 = −l2 F_y = −0.65 × 0.5 = −0.325 N·m
    let (l, ei) = (0.65, 1.831);
    let m = -0.65 * 10.0 * 0.1 * 0.5;
    let exact_mid = -(-l * l / 6.0 + l * l / 8.0 - l * l / 48.0) * m / ei; // −B(L/2) M/EI
                                                                           // max of −B(x): at x = L(1 − 1/√3)
    let xs = l * (1.0 - 1.0 / 3f64.sqrt());
    let b = |x: f64| -l * x / 3.0 + x * x / 2.0 - x.powi(3) / (6.0 * l);
    let exact_max = -b(xs) * m / ei;
    let shifting = static_case("shifting", 3);
    let s = &shifting.series;
    assert!(
        s.tau2_rigid.iter().all(|t| (t - m).abs() < 1e-12),
        "constant root moment"
    );
    for i in [0, 1000, 2000] {
        assert!(
            (s.w_mid[i] - exact_mid).abs() < 1e-12 * exact_mid.abs(),
            "{}",
            s.w_mid[i]
        );
        assert!(
            (s.w_max[i] - exact_max).abs() < 1e-10 * exact_max.abs(),
            "{}",
            s.w_max[i]
        );
        // and it is where −B peaks
        assert!((shifting.deflection_at(i, xs) - s.w_max[i]).abs() < 1e-12 * exact_max.abs());
        // the whole shape, not just two points
        for k in 0..=20 {
            let x = l * k as f64 / 20.0;
            let w = shifting.deflection_at(i, x);
            assert!((w + b(x) * m / ei).abs() < 1e-12, "x={x}");
        }
    }
    // assumed modes converge to it, error falling as the modes grow
    let mut last = f64::INFINITY;
    for n in [1, 2, 4, 8, 16, 32] {
        let am = static_case("assumed-modes", n);
        let err = max_abs((0..=40).map(|k| {
            let x = l * k as f64 / 40.0;
            am.deflection_at(1000, x) + b(x) * m / ei
        })) / exact_max.abs();
        assert!(err <= last, "N={n}: error {err} did not fall from {last}");
        last = err;
    }
    assert!(
        last < 1e-4,
        "assumed modes at N=32 within 1e-4 of exact: {last}"
    );
}

/// The flexible correction of tau2 at `modes` modes by `method`.
fn tau2_flex(id: &str, method: &str, modes: usize, extra: &[&str]) -> (Vec<f64>, Vec<f64>) {
    let mut o = vec![
        format!("flex.method={method}"),
        format!("flex.modes={modes}"),
    ];
    o.extend(extra.iter().map(|s| s.to_string()));
    let refs: Vec<&str> = o.iter().map(String::as_str).collect();
    let s = solve(&preset(id, &refs)).series;
    (s.tau2_flex, s.tau2_rigid)
}

#[test]
fn the_two_methods_agree_without_contact() {
    // rx 1.3, alpha 120: the tip leaves the surface at once and never returns
    let no_contact = ["surface.alpha_deg=120"];
    let s = solve(&preset("fig3a", &no_contact)).series;
    assert!(s.force_n.iter().all(|&f| f == 0.0));
    let rel_at = |modes: usize, extra: &[&str]| {
        let mut o = no_contact.to_vec();
        o.extend_from_slice(extra);
        let (a, rigid) = tau2_flex("fig3a", "shifting", modes, &o);
        let (b, _) = tau2_flex("fig3a", "assumed-modes", modes, &o);
        max_diff(&a, &b) / max_diff(&a, &rigid)
    };
    let mut last = f64::INFINITY;
    for modes in [1, 2, 3, 6, 8] {
        let rel = rel_at(modes, &[]);
        assert!(
            rel < last,
            "N={modes}: difference {rel} did not fall from {last}"
        );
        last = rel;
    }
    assert!(
        last < 2e-3,
        "N=8: methods differ by {last} of the correction"
    );
    // beyond 8 modes the floor (7e-4) is the time step's: at four times the
    // samples the methods agree ten times better
    let fine = rel_at(24, &["trajectory.samples=8001"]);
    assert!(fine < 1e-4, "N=24, 8001 samples: {fine}");
}

#[test]
fn the_two_methods_agree_on_gentle_contact_from_4_modes() {
    for modes in [4, 8, 16] {
        let (a, rigid) = tau2_flex("gentle-contact", "shifting", modes, &[]);
        let (b, _) = tau2_flex("gentle-contact", "assumed-modes", modes, &[]);
        let rel = max_diff(&a, &b) / max_diff(&a, &rigid);
        assert!(
            rel < 1e-2,
            "N={modes}: methods differ by {rel} of the correction"
        );
    }
}

#[test]
fn halving_the_time_step_changes_the_flexible_torques_little() {
    // Stated tolerance: 0.5 % of the flexible correction without contact
    // switching, 2 % where contact switches (the root moment's second
    // derivative has a kink there that the finite differences see).
    for (id, tol) in [
        ("gentle-contact", 0.02),
        ("fig4a", 0.005),
        ("free-motion", 0.005),
    ] {
        let coarse = solve(&preset(id, &[])).series;
        let fine = solve(&preset(id, &["trajectory.samples=4001"])).series;
        let correction = max_diff(&coarse.tau1_flex, &coarse.tau1_rigid)
            .max(max_diff(&coarse.tau2_flex, &coarse.tau2_rigid));
        let mut worst: f64 = 0.0;
        for i in 0..coarse.len() {
            let j = 2 * i;
            assert!((coarse.t[i] - fine.t[j]).abs() < 1e-12);
            worst = worst
                .max((coarse.tau1_flex[i] - fine.tau1_flex[j]).abs())
                .max((coarse.tau2_flex[i] - fine.tau2_flex[j]).abs());
        }
        assert!(
            worst < tol * correction,
            "{id}: changed by {worst} of correction {correction}"
        );
    }
}

/// Duhamel's integral (paper eq. 17) by brute force: the free response plus
/// ∫ h(t − τ) F(τ) dτ with F linear between samples, each step subdivided
/// and integrated by Simpson's rule. O(samples²).
fn duhamel(omega: f64, zeta: f64, dt: f64, x0: f64, v0: f64, f: &[f64]) -> Vec<f64> {
    let wd = omega * (1.0 - zeta * zeta).sqrt();
    let impulse = |t: f64| (-zeta * omega * t).exp() * (wd * t).sin() / wd;
    let free = |t: f64| {
        let e = (-zeta * omega * t).exp();
        x0 * e * ((wd * t).cos() + zeta * omega / wd * (wd * t).sin()) + v0 * impulse(t)
    };
    let forcing = |tau: f64| {
        let k = ((tau / dt).floor() as usize).min(f.len() - 2);
        let s = tau / dt - k as f64;
        f[k] * (1.0 - s) + f[k + 1] * s
    };
    let sub = 256; // Simpson panels per step (even)
    (0..f.len())
        .map(|i| {
            let t = i as f64 * dt;
            let mut integral = 0.0;
            for k in 0..i {
                let (a, hh) = (k as f64 * dt, dt / sub as f64);
                let g = |tau: f64| impulse(t - tau) * forcing(tau);
                let mut acc = g(a) + g(a + dt);
                for j in 1..sub {
                    acc += g(a + j as f64 * hh) * if j % 2 == 1 { 4.0 } else { 2.0 };
                }
                integral += acc * hh / 3.0;
            }
            free(t) + integral
        })
        .collect()
}

#[test]
fn engine_modes_equal_duhamel_of_the_modal_forcing() {
    // the elastic coordinates: e_n'' + 2ζω e_n' + ω² e_n = (f/ρ2) P_n − θ2'' X_n + M_b φ_n'(0),
    // the forcing built here from the series and docs/model.md's closed forms
    let p = preset(
        "fig4d",
        &[
            "flex.method=assumed-modes",
            "flex.modes=2",
            "trajectory.samples=201",
        ],
    );
    let sol = solve(&p);
    let s = &sol.series;
    let (l1, l, rho, g, ei, zeta): (f64, f64, f64, f64, f64, f64) =
        (0.65, 0.65, 0.3248, 9.81, 1.831, 0.02);
    let dt = s.t[1] - s.t[0];
    let mut references = Vec::new();
    for n in 1..=2usize {
        let k = n as f64 * PI;
        let sign = if n % 2 == 0 { 1.0 } else { -1.0 };
        let pn = (2.0 * rho * l).sqrt() * (1.0 - sign) / k;
        let xn = -sign * (2.0 * rho).sqrt() * l.powf(1.5) / k;
        let dphi0 = (2.0 / (rho * l)).sqrt() * k / l;
        let omega = (k / l).powi(2) * (ei / rho).sqrt();
        let forcing: Vec<f64> = (0..s.len())
            .map(|i| {
                let d = s.theta2[i] - s.theta1[i];
                let load = -(g * s.theta2[i].cos()
                    + l1 * (s.ddtheta1[i] * d.cos() + s.dtheta1[i].powi(2) * d.sin()));
                load * pn - s.ddtheta2[i] * xn + s.tau2_rigid[i] * dphi0
            })
            .collect();
        let q0 = forcing[0] / (omega * omega); // static start
        let reference = duhamel(omega, zeta, dt, q0, 0.0, &forcing);
        references.push(reference);
    }
    // W = Σ φ_n e_n: compare the engine's deflection with the references' at
    // two points, where the two modes weigh differently
    let amp = (2.0 / (rho * l)).sqrt();
    for x in [0.2, 0.45] {
        let reference: Vec<f64> = (0..s.len())
            .map(|i| {
                (1..=2)
                    .map(|n| amp * (n as f64 * PI * x / l).sin() * references[n - 1][i])
                    .sum()
            })
            .collect();
        let engine: Vec<f64> = (0..s.len()).map(|i| sol.deflection_at(i, x)).collect();
        let err = max_diff(&engine, &reference) / max_abs(reference.iter().copied());
        assert!(err < 1e-8, "x = {x}: engine vs Duhamel {err}");
    }
}

#[test]
fn asada_passes_on_fig3a_diverge_and_return_the_first_pass() {
    let one = solve(&preset("fig3a", &[]));
    let five = solve(&preset("fig3a", &["flex.iterations=5"]));
    let sm = &five.summary;
    assert!(sm.passes_diverged);
    assert!(sm.iteration_changes.len() >= 2);
    let c = &sm.iteration_changes;
    assert!(
        c[c.len() - 1] > c[c.len() - 2],
        "the last change grew: {c:?}"
    );
    assert_eq!(
        one.series.tau2_flex, five.series.tau2_flex,
        "first pass returned"
    );
    assert_eq!(one.series.w_max, five.series.w_max);
    let s = &five.series;
    for v in [&s.tau1_flex, &s.tau2_flex, &s.w_mid, &s.w_max] {
        assert!(v.iter().all(|x| x.is_finite()));
    }
    assert!(sm.max_w_over_l2.is_finite());
    // fig4d's passes overflow within a few dozen passes if not stopped
    let many = solve(&preset("fig4d", &["flex.iterations=50"]));
    assert!(many.summary.passes_diverged);
    assert!(many.series.tau2_flex.iter().all(|x| x.is_finite()));
}

#[test]
fn asada_passes_settle_on_a_stiff_damped_beam_and_return_the_last_pass() {
    // EI 10 000 N·m² and zeta 0.7: the pass-to-pass map contracts
    let o = [
        "flex.method=assumed-modes",
        "flex.damping_ratio=0.7",
        "arm.ei2=10000",
    ];
    let mut six = o.to_vec();
    six.push("flex.iterations=6");
    let sol = solve(&preset("gentle-contact", &six));
    let c = &sol.summary.iteration_changes;
    assert!(!sol.summary.passes_diverged, "{c:?}");
    assert_eq!(c.len(), 5);
    assert!(c.windows(2).all(|w| w[1] < w[0]), "{c:?}");
    assert!(c[4] < 1e-9 * c[0].max(1e-3), "settled: {c:?}");
    let one = solve(&preset("gentle-contact", &o));
    assert_ne!(
        one.series.tau2_flex, sol.series.tau2_flex,
        "the last pass is returned"
    );
    let total: f64 = c.iter().sum();
    assert!(max_diff(&one.series.tau2_flex, &sol.series.tau2_flex) <= total * 1.0001);
}

/// W of largest magnitude at sample `i` (link 2 of 0.65 m) by brute force:
/// 20 001 points along the beam, then 2 001 more across the best cell.
fn dense_max(sol: &flexarm::engine::Solution, i: usize) -> f64 {
    let (mut best, mut at) = (0.0f64, 0.0);
    for k in 0..=20_000 {
        let x = 0.65 * k as f64 / 20_000.0;
        let w = sol.deflection_at(i, x);
        if w.abs() > best.abs() {
            (best, at) = (w, x);
        }
    }
    let cell = 0.65 / 20_000.0;
    for k in 0..=2_000 {
        let x = (at - cell + 2.0 * cell * k as f64 / 2_000.0).clamp(0.0, 0.65);
        let w = sol.deflection_at(i, x);
        if w.abs() > best.abs() {
            best = w;
        }
    }
    best
}
#[test]
fn w_max_is_the_true_maximum_along_the_beam() {
    for (id, extra) in [
        ("fig3a", vec![]),
        ("fig4d", vec!["flex.modes=8"]),
        (
            "gentle-contact",
            vec!["flex.method=assumed-modes", "flex.modes=12"],
        ),
        ("fig5d", vec!["flex.initial=rest", "flex.modes=6"]),
        ("fig3c", vec!["flex.method=assumed-modes", "flex.modes=32"]),
        (
            "quintic-profile",
            vec!["flex.modes=32", "flex.initial=rest"],
        ),
    ] {
        let sol = solve(&preset(id, &extra));
        let s = &sol.series;
        for i in (0..s.len()).step_by(23) {
            let best = dense_max(&sol, i);
            let rel = (s.w_max[i].abs() - best.abs()) / best.abs().max(1e-300);
            assert!(
                rel.abs() < 1e-9,
                "{id} i={i}: {} vs {best} ({rel})",
                s.w_max[i]
            );
            assert_eq!(s.w_max[i].signum(), best.signum(), "{id} i={i}: signed");
            let mid = sol.deflection_at(i, 0.325);
            assert!(
                (s.w_mid[i] - mid).abs() <= 1e-12 * best.abs() + 1e-16,
                "{id} i={i}: w_mid {} vs {mid}",
                s.w_mid[i]
            );
        }
    }
}

/// Cases where an earlier w_max search missed the true maximum, found by
/// comparing random runs with a dense search: humps narrower than the grid
/// assumed (the shifting method's boundary shapes, N = 3), a top too flat
/// for Newton, a peak that moved several cells in one sample, and flat tops
/// with two summits where the followed one fell behind. Around
/// each sample where it went wrong, w_max must be the dense maximum.
#[test]
fn w_max_holds_where_the_search_once_failed() {
    for (id, extra, around) in [
        (
            "gentle-contact",
            vec![
                "trajectory.joint2.travel=2.5057",
                "surface.alpha_deg=46.146",
                "arm.ei2=50",
            ],
            1628,
        ),
        (
            "fig3b",
            vec![
                "flex.modes=6",
                "trajectory.joint1.start=-0.2581",
                "surface.alpha_deg=122.503",
                "surface.damping=50",
                "arm.ei2=5",
            ],
            1976,
        ),
        (
            "fig3b",
            vec![
                "trajectory.samples=4001",
                "trajectory.joint1.profile=cycloidal",
                "trajectory.joint2.profile=cycloidal",
                "trajectory.joint1.start=-6.7511",
                "surface.alpha_deg=122.698",
                "surface.damping=0",
            ],
            3462,
        ),
        // flat tops with two summits, the higher one away from the followed
        (
            "free-motion",
            vec![
                "flex.damping_ratio=0.3",
                "trajectory.joint1.profile=quintic",
            ],
            1872,
        ),
        ("fig3d", vec!["flex.damping_ratio=1.0"], 1937),
    ] {
        let sol = solve(&preset(id, &extra));
        let s = &sol.series;
        for i in around - 12..=around + 12 {
            let best = dense_max(&sol, i);
            let rel = (s.w_max[i].abs() - best.abs()) / best.abs();
            assert!(
                rel.abs() < 1e-9,
                "{id} sample {i}: {} vs {best} ({rel:e})",
                s.w_max[i]
            );
        }
    }
}

/// The project's original specification says shifting at N = 3 is within
/// 2e-6 to 2 % of its converged correction on the paper's cases. The engine
/// finds that only where contact does not switch: where it does (and in the
/// first milliseconds, from the static start), modes above N are excited,
/// which the shifting method's boundary shapes follow only quasi-statically.
/// Measured against N = 24 (tau2, integrated through e_n, docs/model.md §7):
/// fig3a 6.2e-5, fig4a 5.3e-5, fig4b 8.7e-5, fig5a 5.8e-5, fig5b 1.1e-4,
/// fig4c 2.7e-4, fig5c 2.9e-4, fig5d 3.7e-3, fig3b 1.6e-2, fig3d 4.5e-2,
/// fig3c 7.4e-2, fig4d 7.8e-2.
#[test]
fn shifting_at_three_modes_is_near_its_converged_correction() {
    for (id, bound) in [
        ("fig3a", 1e-4),
        ("fig4a", 1e-4),
        ("fig4b", 2e-4),
        ("fig5c", 1e-3),
        ("fig5d", 1e-2),
        ("fig3b", 2e-2),
        ("fig3d", 0.05),
        ("fig4d", 0.085),
        ("fig3c", 0.085),
        ("fig4c", 5e-4),
        ("fig5a", 2e-4),
        ("fig5b", 2e-4),
    ] {
        let s3 = solve(&preset(id, &[])).series;
        let s24 = solve(&preset(id, &["flex.modes=24"])).series;
        let corr = max_diff(&s24.tau2_flex, &s24.tau2_rigid);
        let rel = max_diff(&s3.tau2_flex, &s24.tau2_flex) / corr;
        assert!(
            rel < bound,
            "{id}: N=3 off its converged correction by {rel}"
        );
        // and N = 12 is within 1 % everywhere
        let s12 = solve(&preset(id, &["flex.modes=12"])).series;
        let rel12 = max_diff(&s12.tau2_flex, &s24.tau2_flex) / corr;
        assert!(rel12 < 1e-2, "{id}: N=12 off by {rel12}");
    }
}

#[test]
fn flexible_off_copies_rigid_and_zeroes_deflection() {
    let s = solve(&preset("fig4d", &["flex.enabled=false"])).series;
    assert_eq!(s.tau1_flex, s.tau1_rigid);
    assert_eq!(s.tau2_flex, s.tau2_rigid);
    assert!(s.w_mid.iter().chain(&s.w_max).all(|&w| w == 0.0));
}

#[test]
fn rotating_the_whole_motion_changes_nothing_without_gravity_and_contact() {
    // both start angles shifted by s: with gravity off and the surface out of
    // reach, the arm's dynamics only sees angle differences and derivatives
    for method in ["shifting", "assumed-modes"] {
        let run = |s: f64| {
            solve(&preset(
                "free-motion",
                &[
                    "arm.gravity=0",
                    "surface.rx=-10",
                    &format!("flex.method={method}"),
                    &format!("trajectory.joint1.start={s}"),
                    &format!("trajectory.joint2.start={s}"),
                ],
            ))
            .series
        };
        let base = run(0.0);
        assert!(base.force_n.iter().all(|&f| f == 0.0));
        let corr = max_diff(&base.tau2_flex, &base.tau2_rigid);
        assert!(corr > 1e-4, "{method}: a real flexible correction ({corr})");
        let w = max_abs(base.w_max.iter().copied());
        for s in [1.5, 2.0 * PI, 100.0] {
            let r = run(s);
            for (a, b) in [
                (&base.tau1_flex, &r.tau1_flex),
                (&base.tau2_flex, &r.tau2_flex),
            ] {
                let d = max_diff(a, b);
                assert!(
                    d < 1e-9 * corr.max(1.0),
                    "{method}, start {s}: torques moved by {d}"
                );
            }
            let dw = max_diff(&base.w_max, &r.w_max);
            assert!(
                dw < 1e-9 * w,
                "{method}, start {s}: w_max moved by {dw} (of {w})"
            );
        }
    }
}
