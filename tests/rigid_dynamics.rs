//! Rigid inverse dynamics and contact checked against independent reasoning:
//! a Newton–Euler derivation worked out in the test (not the engine's
//! Lagrange form) and the energy balance at every sample.

mod common;
use common::preset;
use common::solve;
use std::f64::consts::PI;

/// cross product of plane vectors (z component)
fn cross(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

#[test]
fn fig4a_torques_and_force_by_newton_euler_at_two_times() {
    let p = preset("fig4a", &[]);
    let sol = solve(&p);
    let s = &sol.series;
    // the paper's arm, by hand
    let (l1, l2, rho, g) = (0.65, 0.65, 0.3248, 9.81);
    let (mt, it) = (0.1, 5.0e-4);
    let m = rho * l1; // 0.21112 kg per link
    let ib = rho * l1 * l1 * l1 / 3.0; // beam inertia about its joint
    let ih = 10.0 * ib; // hub = 10 × beam
    let first = m * l1 / 2.0; // first mass moment of a link about its joint
    for &t in &[0.5, 1.2] {
        let i = (t * 1000.0_f64).round() as usize; // h = 2/2000 s
        assert!((s.t[i] - t).abs() < 1e-12);
        // paper eqs. 18–19
        let th1 = 0.16 * (PI * t - (PI * t).sin());
        let w1 = 0.16 * PI * (1.0 - (PI * t).cos());
        let a1 = 0.16 * PI * PI * (PI * t).sin();
        let th2 = 0.75 * t * t - 0.25 * t * t * t;
        let w2 = 1.5 * t - 0.75 * t * t;
        let a2 = 1.5 - 1.5 * t;
        let e1 = [th1.cos(), th1.sin()];
        let n1 = [-th1.sin(), th1.cos()];
        let e2 = [th2.cos(), th2.sin()];
        let n2 = [-th2.sin(), th2.cos()];
        let tip = [l1 * e1[0] + l2 * e2[0], l1 * e1[1] + l2 * e2[1]];
        // surface at rx = 1.4, vertical: horizontal gap, force along +x
        let gap = 1.4 - tip[0];
        assert!(gap > 0.0, "fig4a stays in contact");
        let f = [1000.0 * gap, 0.0];
        assert!((s.gap[i] - gap).abs() < 1e-12);
        assert!((s.force_x[i] - f[0]).abs() < 1e-9 && s.force_y[i].abs() < 1e-12);

        // link 2 + hub 2 + tip about the moving elbow O:
        // tau2 + M_gravity + M_contact = I_O θ2'' + (m r_c) × a_O
        let a_elbow = [
            l1 * (a1 * n1[0] - w1 * w1 * e1[0]),
            l1 * (a1 * n1[1] - w1 * w1 * e1[1]),
        ];
        let i_o = ib + ih + it + mt * l2 * l2;
        let mr = first + mt * l2; // first moment of link 2 + tip about the elbow
        let m_grav2 = cross([mr * e2[0], mr * e2[1]], [0.0, -g]);
        let m_contact2 = cross([l2 * e2[0], l2 * e2[1]], f);
        let tau2 = i_o * a2 + cross([mr * e2[0], mr * e2[1]], a_elbow) - m_grav2 - m_contact2;

        // force of link 1 on link 2 at the elbow: R = m a_C − gravity − F
        let m2t = m + mt;
        let r = [
            m2t * a_elbow[0] + mr * (a2 * n2[0] - w2 * w2 * e2[0]) - f[0],
            m2t * a_elbow[1] + mr * (a2 * n2[1] - w2 * w2 * e2[1]) + m2t * g - f[1],
        ];
        // link 1 + hub 1 about the base: tau1 − tau2 − l1 e1 × R + M_gravity1 = (ib + ih) θ1''
        let m_grav1 = cross([first * e1[0], first * e1[1]], [0.0, -g]);
        let tau1 = (ib + ih) * a1 + tau2 + cross([l1 * e1[0], l1 * e1[1]], r) - m_grav1;

        let tol = 1e-9 * (1.0 + tau1.abs());
        assert!(
            (s.tau2_rigid[i] - tau2).abs() < tol,
            "t={t}: tau2 {} vs {tau2}",
            s.tau2_rigid[i]
        );
        assert!(
            (s.tau1_rigid[i] - tau1).abs() < tol,
            "t={t}: tau1 {} vs {tau1}",
            s.tau1_rigid[i]
        );
    }
}

/// Kinetic and potential energy of the rigid arm from its bodies, integrated
/// along the links by Simpson's rule (exact: the integrands are quadratic in x).
fn energy(p: &flexarm::params::Params, th1: f64, w1: f64, th2: f64, w2: f64) -> f64 {
    let a = &p.arm;
    let (e1, n1) = ([th1.cos(), th1.sin()], [-th1.sin(), th1.cos()]);
    let (e2, n2) = ([th2.cos(), th2.sin()], [-th2.sin(), th2.cos()]);
    let simpson =
        |len: f64, f: &dyn Fn(f64) -> f64| len / 6.0 * (f(0.0) + 4.0 * f(len / 2.0) + f(len));
    let ke1 = simpson(a.l1, &|x| 0.5 * a.rho1 * (x * w1).powi(2));
    let v2 = |x: f64| {
        let v = [
            a.l1 * w1 * n1[0] + x * w2 * n2[0],
            a.l1 * w1 * n1[1] + x * w2 * n2[1],
        ];
        v[0] * v[0] + v[1] * v[1]
    };
    let ke2 = simpson(a.l2, &|x| 0.5 * a.rho2 * v2(x));
    let ih1 = a.hub_inertia_ratio * a.rho1 * a.l1.powi(3) / 3.0;
    let ih2 = a.hub_inertia_ratio * a.rho2 * a.l2.powi(3) / 3.0;
    let ke_hubs = 0.5 * ih1 * w1 * w1 + 0.5 * ih2 * w2 * w2;
    let ke_tip = 0.5 * a.tip_mass * v2(a.l2) + 0.5 * a.tip_inertia * w2 * w2;
    let g = a.gravity;
    let pe1 = simpson(a.l1, &|x| a.rho1 * g * x * e1[1]);
    let pe2 = simpson(a.l2, &|x| a.rho2 * g * (a.l1 * e1[1] + x * e2[1]));
    let pe_tip = a.tip_mass * g * (a.l1 * e1[1] + a.l2 * e2[1]);
    ke1 + ke2 + ke_hubs + ke_tip + pe1 + pe2 + pe_tip
}

/// Motor (+ contact) work by the trapezoidal rule equals the change of
/// energy at every sample.
fn check_energy_identity(id: &str, overrides: &[&str], with_contact: bool) {
    let p = preset(id, overrides);
    let sol = solve(&p);
    let s = &sol.series;
    let e0 = energy(&p, s.theta1[0], s.dtheta1[0], s.theta2[0], s.dtheta2[0]);
    let power = |i: usize| {
        let motors =
            s.tau1_rigid[i] * s.dtheta1[i] + s.tau2_rigid[i] * (s.dtheta2[i] - s.dtheta1[i]);
        // tip velocity: J1 θ1' + J2 θ2'
        let vx = -p.arm.l1 * s.theta1[i].sin() * s.dtheta1[i]
            - p.arm.l2 * s.theta2[i].sin() * s.dtheta2[i];
        let vy = p.arm.l1 * s.theta1[i].cos() * s.dtheta1[i]
            + p.arm.l2 * s.theta2[i].cos() * s.dtheta2[i];
        motors + s.force_x[i] * vx + s.force_y[i] * vy
    };
    let mut work = 0.0;
    let mut scale: f64 = 0.0;
    let mut worst: f64 = 0.0;
    let mut contact_impulse = 0.0f64;
    for i in 1..s.len() {
        let h = s.t[i] - s.t[i - 1];
        work += 0.5 * h * (power(i - 1) + power(i));
        contact_impulse += h * s.force_n[i];
        let de = energy(&p, s.theta1[i], s.dtheta1[i], s.theta2[i], s.dtheta2[i]) - e0;
        scale = scale.max(de.abs());
        worst = worst.max((work - de).abs());
    }
    assert!(
        scale > 0.1,
        "{id}: the motion changes the energy ({scale} J)"
    );
    assert_eq!(
        contact_impulse > 0.0,
        with_contact,
        "{id}: contact as expected"
    );
    // trapezoid error ~ h² T max|P''| / 12: below 1e-5 of the energy swing here
    assert!(
        worst < 1e-5 * scale,
        "{id}: energy balance off by {worst} J (swing {scale} J)"
    );
}

#[test]
fn energy_identity_at_every_sample_without_contact() {
    check_energy_identity("free-motion", &[], false);
}

#[test]
fn energy_identity_at_every_sample_with_contact_power_on_fig4d() {
    check_energy_identity("fig4d", &[], true);
    // contact damping dissipates: the identity still holds with F·ṗ
    check_energy_identity("fig4d", &["surface.damping=20"], true);
}

#[test]
fn alpha_90_is_exact_and_alpha_near_90_is_continuous() {
    let at = |alpha: &str| {
        let p = preset(
            "fig4a",
            &[&format!("surface.alpha_deg={alpha}"), "flex.enabled=false"],
        );
        solve(&p)
    };
    let a = at("90");
    // exactly vertical: the force is horizontal to the last bit
    assert!(a.series.force_y.iter().all(|&y| y == 0.0));
    let b = at("90.000001");
    let d = common::max_diff(&a.series.tau1_rigid, &b.series.tau1_rigid);
    assert!(d < 1e-3, "tau1 continuous through 90 deg: {d}");
}

#[test]
fn normal_gap_is_horizontal_gap_times_sin_alpha() {
    let h = solve(&preset("fig4d", &["flex.enabled=false"]));
    let n = solve(&preset(
        "fig4d",
        &["flex.enabled=false", "surface.gap=normal"],
    ));
    let sin = (120.0f64).to_radians().sin();
    for i in (0..h.series.len()).step_by(97) {
        assert!((n.series.gap[i] - sin * h.series.gap[i]).abs() < 1e-12);
        assert!((n.series.force_n[i] - (1000.0 * n.series.gap[i]).max(0.0)).abs() < 1e-9);
    }
}

#[test]
fn wrist_force_is_tip_mass_times_acceleration_plus_gravity_minus_contact() {
    let p = preset("fig4a", &[]);
    let s = solve(&p).series;
    // finite-difference tip acceleration, independent of the engine's p̈
    let i = 700;
    let h = s.t[1] - s.t[0];
    let ax = (s.tip_x[i + 1] - 2.0 * s.tip_x[i] + s.tip_x[i - 1]) / (h * h);
    let ay = (s.tip_y[i + 1] - 2.0 * s.tip_y[i] + s.tip_y[i - 1]) / (h * h);
    assert!((s.wrist_x[i] - (0.1 * ax - s.force_x[i])).abs() < 1e-5);
    assert!((s.wrist_y[i] - (0.1 * (ay + 9.81) - s.force_y[i])).abs() < 1e-5);
}
