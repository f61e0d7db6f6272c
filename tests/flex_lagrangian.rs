//! The flexible hub torques checked against Lagrange's equations written
//! here from first principles (docs/model.md §1, §6, §7–§8), with the
//! engine's own deflection W(x,t) taken as given.
//!
//! The engine computes tau_flex from closed-form flexible terms (§8). This
//! test does not use them: it writes the Lagrangian L(theta, theta', t) of the
//! chord ("virtual link") model as kinetic minus potential energy of every
//! body, and forms E_j = d/dt ∂L/∂theta_j' − ∂L/∂theta_j by numerical
//! differentiation:
//!
//! * ∂/∂theta_j' by a central difference: L is a quadratic polynomial in the
//!   angular rates (W and W_t being given functions of time), for which the
//!   central difference is exact whatever the step;
//! * ∂/∂theta_j by central differences with Richardson extrapolation (error
//!   O(δ⁴), δ = 1e-3 rad: below 1e-12 N·m here);
//! * d/dt along the actual motion by central differences over the samples,
//!   W_t likewise, both with step h and 2h, Richardson-extrapolated; the
//!   difference of the two estimates bounds the time-discretisation error,
//!   and that bound is added to the tolerance (never a fixed fudge);
//! * the spatial integrals by composite Gauss–Legendre quadrature (4 panels
//!   × 16 points: W is a sum of at most three sines plus quartic
//!   polynomials, so the rule is exact to rounding).
//!
//! Derivation, by hand, of what the full Lagrangian gives (so that a
//! disagreement can be traced to a term): with
//! r_t = l1 theta1' n1 + (x theta2' + W_t) n2 − W theta2' e2,
//! n1·n2 = cos D and n1·e2 = sin D,
//!
//! ```text
//! E1 − E1_rigid = l1 ∫ rho2 [(W_tt − W theta2'²) cos D − (W theta2'' + 2 W_t theta2') sin D]
//! E2 − E2_rigid = ∫ rho2 [W² theta2'' + 2 W W_t theta2' + x W_tt
//!                         + l1 W (theta1'² cos D − theta1'' sin D) − g W s2]
//! ```
//!
//! which are exactly the terms docs/model.md §8 lists (the W theta2'² terms
//! the beam equation of §7 drops are kept in the torques: in E1 as
//! −W theta2'² cos D, in E2 as W² theta2'' and 2 W W_t theta2'). The test's
//! Lagrangian is the full one, so any term the engine leaves out shows.

mod support;
use flexarm::engine::Solution;
use flexarm::params::Params;
use support::solve;
use support::{composite_gl, preset};

/// Quadrature nodes and weights along link 2 and link 1, and which
/// Lagrangian: `truncated` leaves out ½ ∫ rho2 W² theta2'² (the kinetic
/// energy of the deflection turning with the chord, the source of the terms
/// W² theta2'' and 2 W W_t theta2' of E2). Only the check that the test can
/// tell the two apart uses it.
struct Quad {
    x2: Vec<f64>,
    w2: Vec<f64>,
    x1: Vec<f64>,
    w1: Vec<f64>,
    truncated: bool,
}

/// The state the Lagrangian needs at one instant besides the joint angles
/// and rates: W and W_t at the quadrature nodes of link 2.
struct Beam {
    w: Vec<f64>,
    wt: Vec<f64>,
}

/// L = T − V of the chord model (strain energy omitted: it does not depend
/// on the joint angles, so it adds nothing to E_j).
///
/// * link 1: points s e(theta1), 0 ≤ s ≤ l1, density rho1, plus the hub ih1
///   turning with theta1;
/// * link 2: points r(x) = l1 e(theta1) + x e(theta2) + W(x) n(theta2),
///   density rho2, plus the hub ih2 turning with the chord theta2;
/// * tip body at p = l1 e(theta1) + l2 e(theta2): mass tip_mass, rotary
///   inertia tip_inertia turning with theta2;
/// * gravity g along −y on every mass.
fn lagrangian(p: &Params, q: &Quad, b: &Beam, th: [f64; 2], v: [f64; 2]) -> f64 {
    let a = &p.arm;
    let g = a.gravity;
    let (s1, c1) = th[0].sin_cos();
    let (s2, c2) = th[1].sin_cos();
    let (e1, n1) = ([c1, s1], [-s1, c1]);
    let (e2, n2) = ([c2, s2], [-s2, c2]);
    let mut t = 0.0;
    let mut u = 0.0;
    // link 1, by quadrature of its own mass (not through ib1)
    for (&s, &w) in q.x1.iter().zip(&q.w1) {
        t += 0.5 * w * a.rho1 * (s * v[0]).powi(2);
        u += w * a.rho1 * g * s * s1;
    }
    t += 0.5 * a.ih1_used() * v[0] * v[0];
    // link 2
    for (k, (&x, &w)) in q.x2.iter().zip(&q.w2).enumerate() {
        let (ww, wt) = (b.w[k], b.wt[k]);
        let mut rt = [0.0; 2];
        let mut ry = a.l1 * s1 + x * s2 + ww * c2;
        for j in 0..2 {
            rt[j] = a.l1 * v[0] * n1[j] + (x * v[1] + wt) * n2[j] - ww * v[1] * e2[j];
        }
        t += 0.5 * w * a.rho2 * (rt[0] * rt[0] + rt[1] * rt[1]);
        if q.truncated {
            t -= 0.5 * w * a.rho2 * (ww * v[1]).powi(2);
        }
        ry *= g;
        u += w * a.rho2 * ry;
    }
    t += 0.5 * a.ih2_used() * v[1] * v[1];
    // tip body
    let pt = [
        a.l1 * v[0] * n1[0] + a.l2 * v[1] * n2[0],
        a.l1 * v[0] * n1[1] + a.l2 * v[1] * n2[1],
    ];
    t += 0.5 * a.tip_mass * (pt[0] * pt[0] + pt[1] * pt[1]) + 0.5 * a.tip_inertia * v[1] * v[1];
    u += a.tip_mass * g * (a.l1 * e1[1] + a.l2 * e2[1]);
    t - u
}

/// ∂L/∂theta_j' (exact: L is quadratic in the rates).
fn dl_dv(p: &Params, q: &Quad, b: &Beam, th: [f64; 2], v: [f64; 2], j: usize) -> f64 {
    let dv = 0.5;
    let (mut vp, mut vm) = (v, v);
    vp[j] += dv;
    vm[j] -= dv;
    (lagrangian(p, q, b, th, vp) - lagrangian(p, q, b, th, vm)) / (2.0 * dv)
}

/// ∂L/∂theta_j, central differences at δ and δ/2, Richardson-extrapolated.
fn dl_dth(p: &Params, q: &Quad, b: &Beam, th: [f64; 2], v: [f64; 2], j: usize) -> f64 {
    let cd = |d: f64| {
        let (mut tp, mut tm) = (th, th);
        tp[j] += d;
        tm[j] -= d;
        (lagrangian(p, q, b, tp, v) - lagrangian(p, q, b, tm, v)) / (2.0 * d)
    };
    let d = 1e-3;
    (4.0 * cd(d / 2.0) - cd(d)) / 3.0
}

/// Where W(x) at sample i comes from: the engine, zero (the rigid check) or
/// a given function (the check of the floor's closed-form torques).
#[derive(Clone, Copy)]
enum WSource<'a> {
    Engine,
    Zero,
    Given(&'a dyn Fn(usize, f64) -> f64),
}

/// W at the quadrature nodes of link 2, sample i.
fn w_nodes(sol: &Solution, q: &Quad, i: usize, src: WSource) -> Vec<f64> {
    q.x2.iter()
        .map(|&x| match src {
            WSource::Engine => sol.deflection_at(i, x),
            WSource::Zero => 0.0,
            WSource::Given(f) => f(i, x),
        })
        .collect()
}

/// E_1, E_2 at sample i with time step m·h (m = 1 or 2): d/dt ∂L/∂theta'
/// and W_t by central differences over samples i ± m, i ± 2m.
fn lagrange_e(p: &Params, sol: &Solution, q: &Quad, i: usize, m: usize, src: WSource) -> [f64; 2] {
    let s = &sol.series;
    let h = s.t[i + m] - s.t[i];
    let beam_at = |k: usize| {
        let w = w_nodes(sol, q, k, src);
        let (wp, wm) = (w_nodes(sol, q, k + m, src), w_nodes(sol, q, k - m, src));
        let wt = wp
            .iter()
            .zip(&wm)
            .map(|(a, b)| (a - b) / (2.0 * h))
            .collect();
        Beam { w, wt }
    };
    let state = |k: usize| ([s.theta1[k], s.theta2[k]], [s.dtheta1[k], s.dtheta2[k]]);
    let mut e = [0.0; 2];
    let (bp, bm, b0) = (beam_at(i + m), beam_at(i - m), beam_at(i));
    let ((thp, vp), (thm, vm), (th0, v0)) = (state(i + m), state(i - m), state(i));
    for (j, ej) in e.iter_mut().enumerate() {
        let pp = dl_dv(p, q, &bp, thp, vp, j);
        let pm = dl_dv(p, q, &bm, thm, vm, j);
        *ej = (pp - pm) / (2.0 * h) - dl_dth(p, q, &b0, th0, v0, j);
    }
    e
}

/// Hub torques from E (docs/model.md §6, virtual work of the motors and of
/// the contact force F on the tip): tau2 = E2 − J2·F,
/// tau1 = E1 + E2 − (J1 + J2)·F with J1 = (−l1 s1, l1 c1),
/// J2 = (−l2 s2, l2 c2).
fn torques(p: &Params, sol: &Solution, i: usize, e: [f64; 2]) -> [f64; 2] {
    let s = &sol.series;
    let (l1, l2) = (p.arm.l1, p.arm.l2);
    let (s1, c1) = s.theta1[i].sin_cos();
    let (s2, c2) = s.theta2[i].sin_cos();
    let (fx, fy) = (s.force_x[i], s.force_y[i]);
    let j1f = -l1 * s1 * fx + l1 * c1 * fy;
    let j2f = -l2 * s2 * fx + l2 * c2 * fy;
    [e[0] + e[1] - j1f - j2f, e[1] - j2f]
}

/// The torques from the Lagrangian at sample i, Richardson-extrapolated in
/// the time step, and a bound on their time-discretisation error (the
/// difference of the h and 2h estimates: three times the estimated error of
/// the h estimate, which is itself larger than that of the extrapolation).
fn lagrange_torques(
    p: &Params,
    sol: &Solution,
    q: &Quad,
    i: usize,
    src: WSource,
) -> ([f64; 2], [f64; 2]) {
    let th = torques(p, sol, i, lagrange_e(p, sol, q, i, 1, src));
    let t2h = torques(p, sol, i, lagrange_e(p, sol, q, i, 2, src));
    let ext = [(4.0 * th[0] - t2h[0]) / 3.0, (4.0 * th[1] - t2h[1]) / 3.0];
    let err = [(th[0] - t2h[0]).abs(), (th[1] - t2h[1]).abs()];
    (ext, err)
}

/// The flexible terms of §8 evaluated from the same W (W_t, W_tt by central
/// differences over samples i ± 1), one by one, to name the term that
/// accounts for a disagreement.
fn term_breakdown(p: &Params, sol: &Solution, q: &Quad, i: usize) -> Vec<(&'static str, f64, f64)> {
    let s = &sol.series;
    let h = s.t[i + 1] - s.t[i];
    let (w0, wp, wm) = (
        w_nodes(sol, q, i, WSource::Engine),
        w_nodes(sol, q, i + 1, WSource::Engine),
        w_nodes(sol, q, i - 1, WSource::Engine),
    );
    let (l1, rho2, g) = (p.arm.l1, p.arm.rho2, p.arm.gravity);
    let (v1, v2, a1, a2) = (s.dtheta1[i], s.dtheta2[i], s.ddtheta1[i], s.ddtheta2[i]);
    let d = s.theta2[i] - s.theta1[i];
    let (sd, cd) = d.sin_cos();
    let s2 = s.theta2[i].sin();
    let mut acc = [0.0f64; 9];
    for k in 0..q.x2.len() {
        let (x, wq) = (q.x2[k], q.w2[k] * rho2);
        let w = w0[k];
        let wt = (wp[k] - wm[k]) / (2.0 * h);
        let wtt = (wp[k] - 2.0 * w + wm[k]) / (h * h);
        acc[0] += wq * l1 * wtt * cd;
        acc[1] += -wq * l1 * w * v2 * v2 * cd;
        acc[2] += -wq * l1 * w * a2 * sd;
        acc[3] += -wq * l1 * 2.0 * wt * v2 * sd;
        acc[4] += wq * w * w * a2;
        acc[5] += wq * 2.0 * w * wt * v2;
        acc[6] += wq * x * wtt;
        acc[7] += wq * l1 * w * (v1 * v1 * cd - a1 * sd);
        acc[8] += -wq * g * w * s2;
    }
    // (name, contribution to tau1, contribution to tau2): E1 terms enter
    // tau1 only, E2 terms both
    let names = [
        "E1: l1 W_tt cos D",
        "E1: −l1 W θ2'² cos D",
        "E1: −l1 W θ2'' sin D",
        "E1: −2 l1 W_t θ2' sin D",
        "E2: W² θ2''",
        "E2: 2 W W_t θ2'",
        "E2: x W_tt",
        "E2: l1 W (θ1'² cos D − θ1'' sin D)",
        "E2: −g W s2",
    ];
    names
        .iter()
        .zip(acc)
        .enumerate()
        .map(|(k, (n, v))| (*n, v, if k < 4 { 0.0 } else { v }))
        .collect()
}

fn quad(p: &Params) -> Quad {
    let (x2, w2) = composite_gl(4, 16, 0.0, p.arm.l2);
    let (x1, w1) = composite_gl(1, 8, 0.0, p.arm.l1);
    Quad {
        x2,
        w2,
        x1,
        w1,
        truncated: false,
    }
}

/// Interior samples near the given fractions of the run, kept at least 8
/// samples away from any change of contact (where the sampled contact force
/// has a kink and a central difference across it is not accurate) and from
/// the ends.
fn probe_samples(sol: &Solution) -> Vec<usize> {
    let s = &sol.series;
    let n = s.t.len();
    let far_from_switch =
        |i: usize| (i.saturating_sub(8)..=(i + 8).min(n - 1)).all(|k| s.contact[k] == s.contact[i]);
    [0.13, 0.3, 0.5, 0.7, 0.87]
        .iter()
        .filter_map(|f| {
            let i0 = (f * (n - 1) as f64).round() as usize;
            (0..200)
                .flat_map(|d| [Some(i0 + d), i0.checked_sub(d)])
                .flatten()
                .find(|&i| i >= 8 && i + 8 < n && far_from_switch(i))
        })
        .collect()
}

/// A bound on the part of the engine's torques that its time discretisation
/// legitimately adds, so that it is not mistaken for a wrong term.
///
/// docs/model.md §7 solves each modal oscillator exactly for a forcing
/// interpolated linearly between samples. Where the beam follows its load
/// quasi-statically, e_n tracks the cell average of the interpolated forcing,
/// which lies h²/12 F_n'' below the forcing itself, while the engine's e_n''
/// (from the oscillator equation at the sample) uses the forcing at the
/// sample: so e_n'' comes out high by about h²/12 F_n''. The dominant part of
/// F_n'' is phi_n'(0) M_b'' (the root moment M_b = tau2_rigid); through the
/// W_tt terms of E1 (l1 cos D ∫ rho2 W_tt) and E2 (∫ rho2 x W_tt) that is
///
/// ```text
/// dtau2 ≈ (h²/12) M_b'' sum_n X_n phi_n'(0),
/// dtau1 ≈ dtau2 + (h²/12) M_b'' l1 cos D sum_n P_n phi_n'(0),
/// ```
///
/// with P_n = ∫ rho2 phi_n, X_n = ∫ rho2 x phi_n (here by quadrature, not
/// from the engine). Measured on fig4a (assumed modes, 8001 samples, N = 3):
/// this predicts the whole Lagrangian-minus-engine difference to 0.1 % at
/// EI = 1.831 (3.66e-5 N·m at t = 1 s) and to 10–20 % at EI = 1e3, where the
/// distributed load's F_n'' and omega_n h ~ 3 add to it; the factor 2 below
/// covers that. It falls like h² (a quarter at 16001 samples). It is an error
/// of the spec's time stepping, not of the torque formulas, and it does not
/// grow with EI, unlike what the shifting method's q_n integration gives.
fn interpolation_bound(p: &Params, sol: &Solution, i: usize) -> [f64; 2] {
    let s = &sol.series;
    let h = s.t[i + 1] - s.t[i];
    let mbdd = (i - 2..=i + 2)
        .map(|k| (s.tau2_rigid[k + 1] - 2.0 * s.tau2_rigid[k] + s.tau2_rigid[k - 1]) / (h * h))
        .fold(0.0f64, |m, v| m.max(v.abs()));
    let (l, rho) = (p.arm.l2, p.arm.rho2);
    let (xs, ws) = composite_gl(4, 16, 0.0, l);
    let norm = (2.0 / (rho * l)).sqrt();
    let (mut sx, mut sp) = (0.0, 0.0);
    for n in 1..=p.flex.modes {
        let k = n as f64 * std::f64::consts::PI / l;
        let dphi0 = norm * k;
        let (mut pn, mut xn) = (0.0, 0.0);
        for (&x, &w) in xs.iter().zip(&ws) {
            let phi = norm * (k * x).sin();
            pn += w * rho * phi;
            xn += w * rho * x * phi;
        }
        sx += xn * dphi0;
        sp += pn * dphi0;
    }
    let cd = (s.theta2[i] - s.theta1[i]).cos();
    let base = 2.0 * h * h / 12.0 * mbdd;
    [
        base * (sx.abs() + (p.arm.l1 * cd * sp).abs()),
        base * sx.abs(),
    ]
}

/// What a comparison found: the largest |Lagrangian − engine| relative to
/// its tolerance and to the correction, and the description of the worst.
struct Found {
    worst_over_tol: f64,
    worst_over_corr: f64,
    worst: String,
}

/// Compare the engine's tau1_flex, tau2_flex with the Lagrangian's at the
/// probe samples of a case; also (full Lagrangian only) the rigid torques
/// with W = 0, a check of the test's own Lagrangian and differentiation
/// independent of the beam.
fn compare(id: &str, overrides: &[&str], truncated: bool) -> Found {
    let p = preset(id, overrides);
    let sol = solve(&p);
    let mut q = quad(&p);
    q.truncated = truncated;
    let s = &sol.series;
    let corr = sol.summary.max_flex_correction;
    assert!(corr > 0.0, "{id}: the case has a flexible correction");
    let probes = probe_samples(&sol);
    assert!(
        probes.len() >= 4,
        "{id}: found only {} probe samples",
        probes.len()
    );
    let mut found = Found {
        worst_over_tol: 0.0,
        worst_over_corr: 0.0,
        worst: String::new(),
    };
    for &i in &probes {
        if !truncated {
            let (rig, rig_err) = lagrange_torques(&p, &sol, &q, i, WSource::Zero);
            for j in 0..2 {
                let engine = [s.tau1_rigid[i], s.tau2_rigid[i]][j];
                let tol = 1e-9 * (1.0 + engine.abs()) + rig_err[j];
                assert!(
                    (rig[j] - engine).abs() <= tol,
                    "{id} {overrides:?}: rigid tau{} at t = {}: Lagrangian {} vs engine {} (diff {:.3e}, tol {:.3e})",
                    j + 1,
                    s.t[i],
                    rig[j],
                    engine,
                    rig[j] - engine,
                    tol
                );
            }
        }
        let (lag, err) = lagrange_torques(&p, &sol, &q, i, WSource::Engine);
        let interp = interpolation_bound(&p, &sol, i);
        for j in 0..2 {
            let engine = [s.tau1_flex[i], s.tau2_flex[i]][j];
            let rigid = [s.tau1_rigid[i], s.tau2_rigid[i]][j];
            let diff = lag[j] - engine;
            let tol = 1e-3 * corr + err[j] + interp[j] + 1e-10 * (1.0 + engine.abs());
            found.worst_over_corr = found.worst_over_corr.max(diff.abs() / corr);
            if diff.abs() / tol > found.worst_over_tol {
                found.worst_over_tol = diff.abs() / tol;
                let terms = term_breakdown(&p, &sol, &q, i);
                let listing: String = terms
                    .iter()
                    .map(|(n, t1, t2)| format!("\n    {n}: {:.4e}", if j == 0 { *t1 } else { *t2 }))
                    .collect();
                found.worst = format!(
                    "{id} {overrides:?}: tau{}_flex at t = {} (sample {i}): Lagrangian {:.9} vs engine {:.9}: \
                     diff {:.4e} N·m, tol {:.3e} (1e-3 × correction {:.3e} + time-step bound {:.2e} \
                     + forcing-interpolation bound {:.2e}); \
                     engine correction here {:.4e}, Lagrangian's {:.4e}; §8 terms from the same W \
                     (contribution to tau{}):{listing}",
                    j + 1,
                    s.t[i],
                    lag[j],
                    engine,
                    diff,
                    tol,
                    corr,
                    err[j],
                    interp[j],
                    engine - rigid,
                    lag[j] - rigid,
                    j + 1
                );
            }
        }
    }
    found
}

fn check_case(id: &str, overrides: &[&str]) {
    let f = compare(id, overrides, false);
    eprintln!(
        "{id} {overrides:?}: worst |Lagrangian − engine| = {:.3e} of the correction, {:.3} of the tolerance",
        f.worst_over_corr, f.worst_over_tol
    );
    assert!(f.worst_over_tol <= 1.0, "{}", f.worst);
}

// Time step: 8001 samples over 2 s (h = 0.25 ms). The fastest motion in W
// at N = 3, EI = 1.831 N·m² is mode 3, omega_3 = (3π/l2)² sqrt(EI/rho2)
// ≈ 500 rad/s, so omega_3 h ≈ 0.125: the central differences' relative
// error (omega h)²/12 ≈ 1.3e-3 on that mode's share, about 1e-6 after
// Richardson extrapolation; the h-versus-2h difference in the tolerance
// measures it rather than assumes it. At EI = 1e3 N·m² (an aluminium link of
// this size) the modes are ~23× faster, but with zeta = 0.02 their start
// transient has died within 0.05 s (1/(zeta omega_1) ≈ 0.04 s) and W follows
// its load quasi-statically, smooth on the time step, at the probe times.
const FINE: &str = "trajectory.samples=8001";

fn check(id: &str, method: &str, ei: &str) {
    check_case(
        id,
        &[
            FINE,
            &format!("flex.method={method}"),
            &format!("arm.ei2={ei}"),
        ],
    );
}

// The paper's arm (EI = 1.831 N·m²). Measured on today's engine: all pass,
// worst |Lagrangian − engine| / correction 2.4e-5 (free motion, shifting);
// fig4a 3.4e-6 (assumed modes, all of it the forcing-interpolation term).

#[test]
fn free_motion_matches_the_lagrangian_shifting() {
    check("free-motion", "shifting", "1.831");
}

#[test]
fn free_motion_matches_the_lagrangian_assumed_modes() {
    check("free-motion", "assumed-modes", "1.831");
}

#[test]
fn gentle_contact_matches_the_lagrangian_shifting() {
    check("gentle-contact", "shifting", "1.831");
}

#[test]
fn gentle_contact_matches_the_lagrangian_assumed_modes() {
    check("gentle-contact", "assumed-modes", "1.831");
}

#[test]
fn fig4a_matches_the_lagrangian_shifting() {
    check("fig4a", "shifting", "1.831");
}

#[test]
fn fig4a_matches_the_lagrangian_assumed_modes() {
    check("fig4a", "assumed-modes", "1.831");
}

// A stiff link, EI = 1e3 N·m². Here today's shifting method fails: its W_tt
// is not the second time derivative of its own W. Measured at 8001 samples:
// at t = 0.26 s the Lagrangian of the engine's own W gives tau1 lower by
// 2.94e-4 N·m and tau2 by 9.8e-5 N·m than the engine (the same numbers on
// free motion, gentle contact and fig4a: it comes from the theta2-driven
// term ei2 L Gs_n theta2 of docs/model.md §7, not from the contact), i.e.
// 0.23 of gentle contact's whole correction (1.28e-3 N·m) and 2e-2 of
// fig4a's (1.51e-2), against a tolerance of ~1.3e-6 and ~1.5e-5. The
// difference falls like h² (1.57e-3 at 4001 samples, 7.2e-5 at 16001) with
// a constant that grows with EI: the cancellation of two terms of size
// ei2 L Gs_n theta2 that docs/model.md §7 warns about. Expected after the
// fix: the same agreement as assumed modes (below 1e-3 of the correction
// plus the forcing-interpolation term). The §8 terms evaluated from the
// engine's own W at that instant are all below 2.6e-6 N·m (the largest is
// −g W s2): the 2.94e-4 is not a term left out but an engine W_tt that is
// not the second time derivative of its W, with the shape of the odd modes
// (tau1's error is three times tau2's: l1 ∫ rho2 δW_tt = 2 ∫ rho2 x δW_tt,
// a shape symmetric about l2/2, as the odd-mode forcing ei2 L Gs_n theta2
// has). Assumed modes pass at EI = 1e3: worst 3.4e-3 of the correction on
// fig4a (0.47 of the tolerance, nearly all of it the forcing-interpolation
// term, 4.0e-5 N·m), 2.8e-4 on gentle contact, 1.1e-4 on free motion.

#[test]
fn stiff_free_motion_matches_the_lagrangian_shifting() {
    check("free-motion", "shifting", "1e3");
}

#[test]
fn stiff_free_motion_matches_the_lagrangian_assumed_modes() {
    check("free-motion", "assumed-modes", "1e3");
}

#[test]
fn stiff_gentle_contact_matches_the_lagrangian_shifting() {
    check("gentle-contact", "shifting", "1e3");
}

#[test]
fn stiff_gentle_contact_matches_the_lagrangian_assumed_modes() {
    check("gentle-contact", "assumed-modes", "1e3");
}

#[test]
fn stiff_fig4a_matches_the_lagrangian_shifting() {
    check("fig4a", "shifting", "1e3");
}

#[test]
fn stiff_fig4a_matches_the_lagrangian_assumed_modes() {
    check("fig4a", "assumed-modes", "1e3");
}

#[test]
fn the_comparison_sees_the_w_squared_terms() {
    // The test must be able to fail on the terms the beam equation drops
    // (docs/model.md §7 drops W theta2'², §8 keeps W² theta2'' and
    // 2 W W_t theta2' in E2). On fig4a the paper's arm bends by up to 8.7 l2,
    // so those terms are large (W² theta2'' alone reaches 3.3 N·m at
    // t = 1.74 s). A Lagrangian without ½ ∫ rho2 W² theta2'² must then
    // disagree with the engine by far more than the tolerance (the tolerance
    // is 1e-3 of the whole correction, 1.3e-2 N·m here); measured today: 169
    // times the tolerance, both methods.
    for method in ["shifting", "assumed-modes"] {
        let f = compare(
            "fig4a",
            &[FINE, &format!("flex.method={method}"), "arm.ei2=1.831"],
            true,
        );
        eprintln!(
            "{method}, truncated Lagrangian: worst {:.3e} of the tolerance",
            f.worst_over_tol
        );
        assert!(
            f.worst_over_tol > 20.0,
            "{method}: the truncated Lagrangian agrees with the engine to {:.3} of the tolerance: \
             the comparison cannot tell the full Lagrangian from it",
            f.worst_over_tol
        );
    }
}

#[test]
fn the_floor_torques_of_flex_limits_match_the_lagrangian() {
    // tests/flex_limits.rs holds the shifting method's floor to torques
    // computed from the closed-form §8 terms (support::floor_torques). Check
    // that closed form here against this file's numerical Lagrangian, with
    // W = a_res(x) theta2(t) given, so the expected values there rest on two
    // independent derivations. N = 1 leaves the largest residual (1.3e-3 l2);
    // gentle contact at 8001 samples.
    for modes in [1, 3] {
        let p = preset(
            "gentle-contact",
            &[
                FINE,
                &format!("flex.modes={modes}"),
                "flex.method=assumed-modes",
            ],
        );
        let sol = solve(&p);
        let q = quad(&p);
        let s = &sol.series;
        let ares = support::a_residual(p.arm.l2, modes);
        let th2 = s.theta2.clone();
        let given = move |i: usize, x: f64| ares(x) * th2[i];
        let (f1, f2) = support::floor_torques(&p, s, modes);
        for &i in &probe_samples(&sol) {
            let (with, e1) = lagrange_torques(&p, &sol, &q, i, WSource::Given(&given));
            let (without, e0) = lagrange_torques(&p, &sol, &q, i, WSource::Zero);
            for (j, closed) in [(0, f1[i]), (1, f2[i])] {
                let lag = with[j] - without[j];
                // W_floor turns with the slow rigid motion: its time
                // differences are accurate to (h/T)² ~ 1e-8, and the rigid
                // parts cancel in the difference, so the two derivations must
                // agree to far better than their sum of error bounds e1 + e0
                // (which the rigid torques dominate); measured: 1e-7 relative
                let _ = (e1, e0);
                let tol = 1e-5 * closed.abs() + 1e-11;
                assert!(
                    (lag - closed).abs() <= tol,
                    "N = {modes}, t = {}: floor torque tau{} from the Lagrangian {lag:.6e} vs closed form {closed:.6e} \
                     (tol {tol:.2e})",
                    s.t[i],
                    j + 1
                );
            }
        }
    }
}

#[test]
fn gauss_legendre_is_exact_for_polynomials_and_accurate_for_sines() {
    // the quadrature the Lagrangian rests on: ∫_0^2 x^9 = 102.4 with 5
    // points (degree 2·5 − 1 = 9), ∫_0^π sin = 2
    let (x, w) = support::gauss_legendre(5, 0.0, 2.0);
    let s: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(9)).sum();
    assert!((s - 102.4).abs() < 1e-12, "∫x^9 = {s}");
    let (x, w) = composite_gl(4, 16, 0.0, std::f64::consts::PI);
    let s: f64 = x
        .iter()
        .zip(&w)
        .map(|(x, w)| w * (6.0 * x).sin().powi(2))
        .sum();
    assert!(
        (s - std::f64::consts::FRAC_PI_2).abs() < 1e-14,
        "∫sin²6x = {s}"
    );
}
