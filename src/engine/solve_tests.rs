//! Checks of the solve's flexible models against each other and against
//! closed forms (docs/model.md §13).

use super::series::Solution;
use super::solve::{solve_inner, solved, Workspace};
use crate::params::{HubModel, Initial, Method};

/// The largest |a − b| over two series.
fn gap(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).fold(0.0, |m, (x, y)| m.max((x - y).abs()))
}

#[test]
fn without_hub_and_tip_inertia_the_root_model_on_sines_is_the_assumed_modes_method() {
    // docs/model.md §13: ih2 = 0, tip inertia 0, the sine basis alone
    for id in ["gentle-contact", "fig4d", "free-motion"] {
        let mut p = crate::presets::load_embedded(id).unwrap();
        p.arm.ih2 = Some(0.0);
        p.arm.tip_inertia = 0.0;
        p.flex.method = Method::AssumedModes;
        let chord = solved(&p);
        p.flex.hub = HubModel::Root;
        let (mut ws, mut root) = (Workspace::default(), Solution::default());
        solve_inner(&p, &mut ws, &mut root, false, 0).expect("the sines alone");
        let (c, r) = (&chord.series, &root.series);
        let scale = c.tau1_flex.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(gap(&c.tau1_flex, &r.tau1_flex) <= 1e-10 * scale, "{id} τ1");
        assert!(gap(&c.tau2_flex, &r.tau2_flex) <= 1e-10 * scale, "{id} τ2");
        let w = c.w_max.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(gap(&c.w_max, &r.w_max) <= 1e-9 * w, "{id} w_max");
        assert!(gap(&c.w_mid, &r.w_mid) <= 1e-9 * w, "{id} w_mid");
    }
}

#[test]
fn the_root_models_correction_falls_towards_zero_as_the_link_stiffens() {
    // the rigid limit, without the shifting method's floor
    let mut last = f64::INFINITY;
    for ei in [1.831, 1e2, 1e4, 1e6, 1e8] {
        let mut p = crate::presets::load_embedded("gentle-contact").unwrap();
        p.arm.ei2 = ei;
        p.flex.hub = HubModel::Root;
        let s = solved(&p);
        let c = s.summary.max_flex_correction;
        assert!(c < last, "EI {ei}: correction {c} after {last}");
        last = c;
    }
    assert!(last < 1e-5, "EI 1e8: {last}");
}

#[test]
fn at_rest_under_gravity_the_beam_sags_as_the_cantilever_measured_from_the_chord() {
    // docs/model.md §13: link 2 horizontal, joints held, the uniform
    // load ρ2 g and the tip load tip_mass g; the cantilever's deflection
    // v(x) = q x²(6L² − 4Lx + x²)/(24 EI) + P x²(3L − x)/(6 EI), taken
    // from the chord through its ends: v(L/2) − v(L)/2 (14.86 mm)
    let mut p = crate::presets::load_embedded("free-motion").unwrap();
    p.trajectory.joint1.travel = 0.0;
    p.trajectory.joint2.travel = 0.0;
    p.flex.initial = Initial::Gravity;
    let a = &p.arm;
    let (l, ei) = (a.l2, a.ei2);
    let (q, f) = (a.rho2 * a.gravity, a.tip_mass * a.gravity);
    let v = |x: f64| {
        q * x * x * (6.0 * l * l - 4.0 * l * x + x * x) / (24.0 * ei)
            + f * x * x * (3.0 * l - x) / (6.0 * ei)
    };
    let sag = (v(l / 2.0) - v(l) / 2.0).abs();
    assert!((sag - 0.01486).abs() < 1e-5, "{sag}");
    for (hub, method) in [
        (HubModel::Root, Method::Shifting),
        (HubModel::Chord, Method::Shifting),
    ] {
        p.flex.hub = hub;
        p.flex.method = method;
        let s = solved(&p);
        let w = s.series.w_mid[0].abs();
        assert!((w - sag).abs() < 2e-3 * sag, "{hub:?}: {w} vs {sag}");
        // at rest it stays so
        let last = s.series.w_mid.last().copied().unwrap_or(0.0).abs();
        assert!(
            (last - sag).abs() < 2e-3 * sag,
            "{hub:?} at the end: {last}"
        );
    }
}

#[test]
fn without_an_acceleration_jump_the_gravity_start_is_the_static_one() {
    // the quintic profile starts with zero acceleration: the loads at
    // t = 0 are those at rest
    for hub in [HubModel::Chord, HubModel::Root] {
        let mut p = crate::presets::load_embedded("quintic-profile").unwrap();
        p.flex.hub = hub;
        let stat = solved(&p);
        p.flex.initial = Initial::Gravity;
        let grav = solved(&p);
        let scale = stat.series.w_max.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(
            gap(&stat.series.w_max, &grav.series.w_max) <= 1e-9 * scale,
            "{hub:?}"
        );
    }
}
