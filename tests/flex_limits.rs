//! Limits of the flexible model that follow from the physics, not from the
//! engine's formulas (docs/model.md §7–§8):
//!
//! 1. the rigid limit: as EI grows the beam stops bending, so the flexible
//!    correction max|tau_flex − tau_rigid| and max|W|/l2 fall towards 0 —
//!    except for the shifting method's known floor, which the test computes
//!    for itself and holds to its size;
//! 2. the two expansion methods solve the same beam problem, so with enough
//!    modes their torques agree to a small fraction of the correction, at any
//!    stiffness and any modal damping.
//!
//! Today's engine (as of this file) fails both for the shifting method: it
//! integrates q_n itself, and the cancellation of terms of size
//! ei2 L Gs_n theta2 that docs/model.md §7 warns about gives corrections that
//! grow with EI and with zeta. The expected values and what was measured are
//! stated with each test.

mod support;
use flexarm::engine::Solution;
use flexarm::params::Params;
use support::solve;
use support::{a_residual, floor_torques, max_abs_on, preset};

/// The stiffnesses of both tests, N·m²: the paper's 1.831 up to 1e8
/// (docs/model.md §7 calls 1e3 a realistic aluminium link; 1e8 is far beyond
/// any real link of 0.32 kg/m, and probes the limit itself).
const EIS: [f64; 8] = [1.831, 10.0, 1e2, 1e3, 1e4, 1e5, 1e6, 1e8];

fn run(id: &str, method: &str, extra: &[String]) -> (Params, Solution) {
    let mut over = vec![format!("flex.method={method}")];
    over.extend_from_slice(extra);
    let refs: Vec<&str> = over.iter().map(String::as_str).collect();
    let p = preset(id, &refs);
    let s = solve(&p);
    (p, s)
}

/// max over t of |a − b|.
fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).fold(0.0, |m, (x, y)| m.max((x - y).abs()))
}

fn max_abs(a: &[f64]) -> f64 {
    a.iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// The shifting method's floor for a run (docs/model.md §7): the part of
/// a(x) = L A(x) − x beyond the N modes, a_res(x), is carried rigidly by
/// theta2, W_floor = a_res(x) theta2(t), because in the rigid limit e_n → 0
/// and B M_b/ei2 → 0 while W = sum phi_n e_n + a_res theta2 − B_res M_b/ei2.
/// Holds max|W_floor|/l2 and the floor's torques per joint and sample. The
/// presets used start joint 2 at 0, so max|theta2| is its travel from the
/// start.
struct Floor {
    w_over_l2: f64,
    tau1: Vec<f64>,
    tau2: Vec<f64>,
}

fn floor(p: &Params, s: &Solution) -> Floor {
    assert_eq!(
        p.trajectory.joint2.start, 0.0,
        "the floor a_res·theta2 is measured from theta2 = 0"
    );
    let n = p.flex.modes;
    let ares = a_residual(p.arm.l2, n);
    let w_over_l2 = max_abs_on(&ares, p.arm.l2) / p.arm.l2 * max_abs(&s.series.theta2);
    let (tau1, tau2) = floor_torques(p, &s.series, n);
    Floor {
        w_over_l2,
        tau1,
        tau2,
    }
}

// ---------------------------------------------------------------------------
// 1. The rigid limit
// ---------------------------------------------------------------------------

/// The rigid limit for one case and method at the default N = 3.
///
/// Expected, by independent reasoning:
/// * W is the beam's response to loads that do not depend on EI (gravity,
///   d'Alembert loads of the prescribed motion, the root moment tau2_rigid):
///   its quasi-static part is ∝ 1/EI and its vibration (started where the
///   load rate jumps: the start, contact changes) has W_tt ∝ 1/omega ∝
///   EI^(-1/2) and dies in 1/(zeta omega) s. So max|W|/l2 and the correction
///   do not grow with EI; max|W|/l2 falls exactly like 1/EI once the
///   quasi-static part dominates (EI ≥ 1e3 here), the correction at least
///   like EI^(-1/2).
/// * Shifting adds the floor W_floor = a_res(x) theta2(t), EI-independent:
///   max|a_res| = 1.1851e-4 l2 at N = 3 (computed below by quadrature;
///   docs/model.md §7 quotes "about 1.2e-4 l2 per rad"), and its torques
///   from the §8 terms, 2.0e-5 N·m on these cases. At EI = 1e8 the shifting
///   run must be that floor and nothing else: max|W|/l2 within a factor 2 of
///   it, and tau_flex − tau_rigid equal to the floor's torques to 10 % of
///   their size (plus the assumed-modes correction, which is what is left of
///   the beam's own response there).
/// * Monotone with a slack: 5 % relative, plus (shifting) twice the floor's
///   torque F: if the beam's own part A does not grow, max|A' + F| ≤
///   max|A'| + max|F| ≤ max|A| + max|F| ≤ max|A + F| + 2 max|F|.
fn rigid_limit(id: &str) -> Vec<String> {
    let mut fails = Vec::new();
    let mut table = String::new();
    // the assumed-modes runs first: their 1e8 correction is the reference
    // size of "what is left of the beam" for the shifting run
    let mut am_at_top = 0.0;
    for method in ["assumed-modes", "shifting"] {
        let mut prev: Option<(f64, f64, f64)> = None; // (EI, correction, w/l2)
        let mut base_corr = 0.0; // correction at EI = 1e2
        let mut base_w = 0.0; // EI·w/l2 at EI = 1e3
        let mut c_paper = 0.0; // correction at the paper's EI
        for &ei in &EIS {
            let (p, s) = run(id, method, &[format!("arm.ei2={ei}")]);
            let corr = s.summary.max_flex_correction;
            let w = s.summary.max_w_over_l2;
            let fl = floor(&p, &s);
            let floor_tau = if method == "shifting" {
                max_abs(&fl.tau1).max(max_abs(&fl.tau2))
            } else {
                0.0
            };
            table += &format!(
                "\n  {method:13} EI = {ei:8.3e}: correction {corr:.4e} N·m, max|W|/l2 {w:.4e}"
            );
            if let Some((ei0, c0, w0)) = prev {
                if corr > 1.05 * c0 + 2.0 * floor_tau {
                    fails.push(format!(
                        "{id} {method}: correction grew from {c0:.4e} (EI {ei0:e}) to {corr:.4e} N·m (EI {ei:e}); allowed {:.4e}",
                        1.05 * c0 + 2.0 * floor_tau
                    ));
                }
                if w > 1.05 * w0 + 1e-12 {
                    fails.push(format!(
                        "{id} {method}: max|W|/l2 grew from {w0:.4e} (EI {ei0:e}) to {w:.4e} (EI {ei:e})"
                    ));
                }
            }
            prev = Some((ei, corr, w));
            if method == "assumed-modes" {
                if ei == EIS[0] {
                    c_paper = corr;
                }
                if ei == 1e2 {
                    base_corr = corr;
                }
                if ei >= 1e2 && corr > 1.5 * base_corr * (1e2 / ei).sqrt() {
                    fails.push(format!(
                        "{id} assumed-modes: correction {corr:.4e} N·m at EI {ei:e} falls slower than EI^-1/2 \
                         from {base_corr:.4e} at EI 1e2 (bound {:.4e})",
                        1.5 * base_corr * (1e2 / ei).sqrt()
                    ));
                }
                if ei == 1e3 {
                    base_w = ei * w;
                }
                if ei >= 1e3 && (ei * w - base_w).abs() > 0.05 * base_w {
                    fails.push(format!(
                        "{id} assumed-modes: EI·max|W|/l2 = {:.4e} at EI {ei:e}, not the 1/EI law's {base_w:.4e} (from EI 1e3)",
                        ei * w
                    ));
                }
            }
            if ei == 1e8 {
                if method == "assumed-modes" {
                    am_at_top = corr;
                    // tiny: the quasi-static part alone scales by
                    // 1.831/1e8 = 1.8e-8 from the paper's EI
                    if corr > 1e-6 * c_paper {
                        fails.push(format!(
                            "{id} assumed-modes: correction at EI 1e8 is {corr:.4e} N·m, not tiny \
                             (> 1e-6 × {c_paper:.4e} at EI 1.831)"
                        ));
                    }
                    if w > 1e-2 * fl.w_over_l2 {
                        fails.push(format!(
                            "{id} assumed-modes: max|W|/l2 at EI 1e8 is {w:.4e}, not far below the shifting floor {:.4e}",
                            fl.w_over_l2
                        ));
                    }
                } else {
                    if !(w >= 0.5 * fl.w_over_l2 && w <= 2.0 * fl.w_over_l2) {
                        fails.push(format!(
                            "{id} shifting: max|W|/l2 at EI 1e8 is {w:.4e}, not within a factor 2 of the floor \
                             max|a_res|/l2 × max|theta2| = {:.4e}",
                            fl.w_over_l2
                        ));
                    }
                    let se = &s.series;
                    let off1: Vec<f64> = (0..se.t.len())
                        .map(|i| se.tau1_flex[i] - se.tau1_rigid[i] - fl.tau1[i])
                        .collect();
                    let off2: Vec<f64> = (0..se.t.len())
                        .map(|i| se.tau2_flex[i] - se.tau2_rigid[i] - fl.tau2[i])
                        .collect();
                    let off = max_abs(&off1).max(max_abs(&off2));
                    let allowed = 0.1 * floor_tau + 10.0 * am_at_top;
                    if off > allowed {
                        fails.push(format!(
                            "{id} shifting: at EI 1e8 the correction {corr:.4e} N·m is not the floor's torques \
                             (max {floor_tau:.4e} N·m): max|tau_flex − tau_rigid − floor| = {off:.4e} > {allowed:.4e}"
                        ));
                    }
                }
            }
        }
    }
    eprintln!("{id}, N = 3:{table}");
    fails
}

// Measured on today's engine (N = 3, 2001 samples). Assumed modes pass:
// gentle contact 5.11e-2, 9.83e-3, 3.21e-3, 9.03e-4, 2.21e-4, 4.50e-5,
// 1.83e-6, 7.94e-10 N·m over the EIs; max|W|/l2 · EI = 8.308e-2 N·m² from
// EI = 1e3 on. Shifting fails: 5.12e-2, 9.77e-3, 3.28e-3, 1.11e-2,
// 1.28e-1, 9.68e-1, 1.08e-1, 3.79e-2 N·m (0.968 at EI = 1e5 against
// 4.5e-5; expected ≈ assumed modes plus the floor's 2.0e-5), the same on
// fig4a from EI = 1e4 on (1.28e-1, 9.68e-1, 1.08e-1, 3.79e-2). Its max|W|/l2
// does reach the floor: 1.1851e-4 at EI = 1e8 against the computed
// 1.1851e-4, so the fault is in the torques (W_tt), not in W.

#[test]
fn rigid_limit_gentle_contact() {
    let fails = rigid_limit("gentle-contact");
    assert!(fails.is_empty(), "{}", fails.join("\n"));
}

#[test]
fn rigid_limit_fig4a() {
    let fails = rigid_limit("fig4a");
    assert!(fails.is_empty(), "{}", fails.join("\n"));
}

#[test]
fn the_floor_is_the_size_docs_model_md_states() {
    // docs/model.md §7: "about 1.2e-4 l2 per rad at N = 3". By hand:
    // a(x) = x − 2x³/L² + x⁴/L³ has a = a'' = 0 at both ends (all four
    // pinned–pinned conditions), so its sine coefficients fall like n^-5; and
    // a(L − x) = a(x), so only odd n appear (N = 3 and 4 leave the same
    // residual). The quadrature gives 1.1851e-4.
    let l = 0.65;
    let r3 = max_abs_on(a_residual(l, 3), l) / l;
    assert!(
        (r3 - 1.2e-4).abs() < 0.05e-4,
        "max|a_res|/l2 at N = 3: {r3:.4e}"
    );
    // and it vanishes as N grows, so the floor is a truncation effect
    let r16 = max_abs_on(a_residual(l, 16), l) / l;
    assert!(r16 < 1e-2 * r3, "N = 16: {r16:.4e}");
}

// ---------------------------------------------------------------------------
// 2. The two methods agree
// ---------------------------------------------------------------------------

/// Modes for the agreement test. How the assumed-modes torques converge
/// (max|tau(N) − tau(32)| / correction, measured over the EIs and zetas of
/// this test on fig4d and gentle contact): N = 3 up to 13 %, N = 8 up to
/// 5 %, N = 16 up to 1.5 % (the undamped zeta = 0 runs, whose high modes
/// ring through the whole run; 4e-3 or less at zeta ≥ 0.02). The shifting
/// method converges faster (its modal part meets all four boundary
/// conditions). So at N = 16 truncation uses at most a sixth of the 10 %
/// tolerance, and a debug run of the whole grid takes about 2 s.
const AGREE_MODES: usize = 16;

const ZETAS: [f64; 6] = [0.0, 0.02, 0.5, 3.0, 10.0, 100.0];

/// The two methods against each other on one case, over all EIs and zetas.
///
/// Both integrate the same oscillators for the elastic coordinates e_n
/// (docs/model.md §7) and differ only in how W is rebuilt: shifting adds
/// −B_res M_b/ei2 (the quasi-static response of the modes above N to the
/// root moment, physical) and a_res theta2 (the floor, an artefact of the
/// paper's A(x), computed here independently and taken off). What remains
/// must agree to 10 % of the correction, whatever EI and zeta.
fn methods_agree(id: &str) -> Vec<String> {
    let mut fails = Vec::new();
    let mut table = String::new();
    let modes = format!("flex.modes={AGREE_MODES}");
    for &zeta in &ZETAS {
        for &ei in &EIS {
            let extra = [
                modes.clone(),
                format!("arm.ei2={ei}"),
                format!("flex.damping_ratio={zeta}"),
            ];
            let (ps, s) = run(id, "shifting", &extra);
            let (_, a) = run(id, "assumed-modes", &extra);
            let fl = floor(&ps, &s);
            let (ss, sa) = (&s.series, &a.series);
            let n = ss.t.len();
            let s1: Vec<f64> = (0..n).map(|i| ss.tau1_flex[i] - fl.tau1[i]).collect();
            let s2: Vec<f64> = (0..n).map(|i| ss.tau2_flex[i] - fl.tau2[i]).collect();
            let corr_s = max_diff(&s1, &ss.tau1_rigid).max(max_diff(&s2, &ss.tau2_rigid));
            let corr_a = a.summary.max_flex_correction;
            let size = corr_s.max(corr_a);
            let d1 = max_diff(&s1, &sa.tau1_flex);
            let d2 = max_diff(&s2, &sa.tau2_flex);
            table += &format!(
                "\n  zeta {zeta:5} EI {ei:8.3e}: correction shifting {:.3e} (floor {:.1e}) assumed {corr_a:.3e}; \
                 diff/size tau1 {:.2e} tau2 {:.2e}",
                s.summary.max_flex_correction,
                max_abs(&fl.tau1).max(max_abs(&fl.tau2)),
                d1 / size,
                d2 / size
            );
            for (j, d) in [(1, d1), (2, d2)] {
                if d > 0.1 * size {
                    fails.push(format!(
                        "{id} zeta = {zeta}, EI = {ei:e}: max|tau{j}_flex(shifting − floor) − tau{j}_flex(assumed)| \
                         = {d:.4e} N·m > 10 % of the correction {size:.4e} (shifting {corr_s:.4e}, assumed {corr_a:.4e})"
                    ));
                }
            }
        }
    }
    eprintln!("{id}, N = {AGREE_MODES}:{table}");
    fails
}

// Measured on today's engine at N = 16 (diff/size, the larger joint):
// within 10 % only at low EI and light damping. fig4d: 19 of 96 comparisons
// pass; zeta = 0.02 gives 1.9e-2, 3.6e-2, 8.5e-2 at EI = 1.831, 10, 1e2,
// then 0.17 at 1e3 and 1.00 from 1e4 on (0.968 N·m shifting against 1.35e-2
// assumed at 1e5: the shifting correction is all error); zeta = 3 fails
// from EI = 1.831 (0.85), zeta = 100 everywhere (46.5 N·m shifting against
// 0.355 assumed at EI = 1.831, diff/size 0.998). Gentle contact: 16 of 96
// pass, 1.1e-2 and 4.1e-2 at EI = 1.831, 10 for zeta = 0.02, 0.36 at 1e2,
// 1.00 from 1e3 on. Tau1 is always the worse joint (its error is three
// times tau2's: the fault enters both E1 and E2). Expected after the fix:
// every entry below 0.1, mostly below 0.02 (the truncation of assumed modes
// at N = 16, see AGREE_MODES).

/// One assertion for a case's whole grid: how many comparisons fail, the
/// worst, and the first few (the full table is printed above it).
fn assert_agree(id: &str) {
    let fails = methods_agree(id);
    let shown: Vec<&String> = fails.iter().take(8).collect();
    assert!(
        fails.is_empty(),
        "{id}: {} of {} comparisons (EI × zeta × joint) fail; the first {}:\n{}",
        fails.len(),
        2 * EIS.len() * ZETAS.len(),
        shown.len(),
        shown
            .iter()
            .map(|s| s.as_str())
            .collect::<Vec<_>>()
            .join("\n")
    );
}

#[test]
fn methods_agree_fig4d() {
    assert_agree("fig4d");
}

#[test]
fn methods_agree_gentle_contact() {
    assert_agree("gentle-contact");
}

#[test]
fn heavy_damping_matches_the_independent_reference() {
    // An independent reference gave, at N = 3 and the preset's 2001
    // samples, a flexible correction of about 0.38 N·m for shifting and 0.35
    // for assumed modes (docs/model.md §7: 46 N·m when the shifting method
    // integrated q_n). The engine's shifting peak matched it, 0.379 N·m,
    // but at the transition sample t = 1.524 s, from an M_b'' taken across
    // the contact transition, and it grew as the sampling was refined
    // (2.86 N·m at 64 001 samples); taken
    // within the runs of one contact state (7.11), the shifting method gives
    // 0.3543 N·m at 2001, 64 001 and 256 001 samples, and assumed modes
    // 0.3544. Quoted to two digits, so held to ±0.015 N·m.
    let (_, s) = run("fig4d", "shifting", &["flex.damping_ratio=100".to_string()]);
    let (_, a) = run(
        "fig4d",
        "assumed-modes",
        &["flex.damping_ratio=100".to_string()],
    );
    let (cs, ca) = (s.summary.max_flex_correction, a.summary.max_flex_correction);
    assert!(
        (ca - 0.35).abs() <= 0.015 && (cs - 0.35).abs() <= 0.015,
        "fig4d, zeta = 100, N = 3: correction shifting {cs:.4} N·m (expected ≈ 0.35), \
         assumed modes {ca:.4} N·m (expected ≈ 0.35)"
    );
}
