//! The exact inverse (docs/model.md §14, issue 11): each check independent
//! of the code under test — the forward model integrated with the torques,
//! the decay of the window error, the rigid limit, the refusals.

mod common;
use common::solve;
use common::{max_abs, preset};
use flexarm::params::Params;
use flexarm::simulate::{simulate, TorqueSet};

/// A case with the hub on the root slope, quintic profiles, the exact
/// inverse, and `extra` overrides.
fn exact(id: &str, extra: &[&str]) -> Params {
    let mut set = common::EXACT.to_vec();
    set.extend_from_slice(extra);
    preset(id, &set)
}

#[test]
fn the_forward_model_driven_by_the_exact_torques_follows_the_chord() {
    // docs/model.md §14: the chord to about 1e-5 rad with the exact torques;
    // the one-pass torques miss by about 3e-2 rad
    for id in ["free-motion", "gentle-contact"] {
        let p = exact(id, &["flex.damping_ratio=0"]);
        let sol = solve(&p);
        let sim = simulate(
            &p.check().unwrap(),
            &sol,
            &[TorqueSet::Exact, TorqueSet::Flexible],
            None,
        )
        .expect("a forward run");
        let (exact, one_pass) = (&sim.runs[0], &sim.runs[1]);
        assert!(
            exact.chord.max < 1e-5,
            "{id}: exact {} rad",
            exact.chord.max
        );
        assert!(exact.tip.max < 1e-5, "{id}: exact {} m", exact.tip.max);
        assert!(
            one_pass.chord.max > 1e-2,
            "{id}: one pass {} rad",
            one_pass.chord.max
        );
        // the run starts before the motion (ln(1e6)/70.8 = 0.195 s): the
        // torques already move there
        assert!(sim.t[0] < -0.19, "{id}: starts at {}", sim.t[0]);
    }
}

#[test]
fn the_torques_start_before_the_motion() {
    // free-motion, ζ = 0 (docs/model.md §14): the window ln(1e6)/70.8 s,
    // peak torques 5.76 / 2.32 N·m against the rigid 5.41 / 1.97
    let p = exact("free-motion", &["flex.damping_ratio=0"]);
    let sol = solve(&p);
    let w = sol.summary.exact.expect("the exact window");
    assert!((w.slowest_unstable - 70.8).abs() < 0.1, "{w:?}");
    assert!(
        (w.preactuation_s - (1e6f64).ln() / 70.83).abs() < 2e-3,
        "{w:?}"
    );
    let departs = w.departs_s.expect("the torques leave rest");
    assert!((-0.2..-0.05).contains(&departs), "{w:?}");
    let s = &sol.series;
    // the joints hold still before t = 0 while the torques already move
    let before: Vec<usize> = (0..s.len()).filter(|&i| s.t[i] < 0.0).collect();
    assert!(before
        .iter()
        .all(|&i| s.dtheta1[i] == 0.0 && s.dtheta2[i] == 0.0));
    let moved = before
        .iter()
        .map(|&i| (s.tau2_flex[i] - s.tau2_flex[0]).abs())
        .fold(0.0, f64::max);
    assert!(moved > 1e-3, "τ2 moves by {moved} N·m before the motion");
    let peak = |v: &[f64]| max_abs(v.iter().copied());
    assert!(
        (peak(&s.tau1_flex) - 5.76).abs() < 0.02,
        "{}",
        peak(&s.tau1_flex)
    );
    assert!(
        (peak(&s.tau2_flex) - 2.32).abs() < 0.02,
        "{}",
        peak(&s.tau2_flex)
    );
    assert!((peak(&s.tau1_rigid) - 5.41).abs() < 0.01);
    assert!((peak(&s.tau2_rigid) - 1.97).abs() < 0.01);
}

#[test]
fn the_window_error_falls_as_the_exponential_of_the_unstable_eigenvalue() {
    // a window of ΔT before the motion leaves out the torque's pre-actuation
    // tail before −ΔT; fed to the forward model, the chord then misses by an
    // error that falls as e^(−λ ΔT), λ = 70.8 1/s (docs/model.md §14)
    let chord_error = |window: f64| {
        let set = format!("flex.preactuation_s={window}");
        let p = exact("free-motion", &["flex.damping_ratio=0", &set]);
        let sol = solve(&p);
        let w = sol.summary.exact.expect("the exact window");
        assert!((w.preactuation_s - window).abs() < 1e-3 + 1e-9, "{w:?}");
        simulate(&p.check().unwrap(), &sol, &[TorqueSet::Exact], None)
            .expect("a run")
            .runs[0]
            .chord
            .max
    };
    let errors: Vec<f64> = [0.04, 0.06, 0.08].iter().map(|&w| chord_error(w)).collect();
    for e in errors.windows(2) {
        let rate = (e[0] / e[1]).ln() / 0.02;
        assert!(
            (rate - 70.8).abs() < 7.0,
            "decay rate {rate} 1/s: {errors:?}"
        );
    }
}

#[test]
fn as_the_link_stiffens_the_exact_torques_tend_to_the_rigid_ones() {
    let gap = |ei: f64| {
        let set = format!("arm.ei2={ei}");
        let sol = solve(&exact("gentle-contact", &[&set]));
        let s = &sol.series;
        let d1 = max_abs(s.tau1_flex.iter().zip(&s.tau1_rigid).map(|(a, b)| a - b));
        let d2 = max_abs(s.tau2_flex.iter().zip(&s.tau2_rigid).map(|(a, b)| a - b));
        d1.max(d2)
    };
    let gaps: Vec<f64> = [1.831, 1e2, 1e4, 1e6].iter().map(|&ei| gap(ei)).collect();
    for w in gaps.windows(2) {
        assert!(w[1] < 0.5 * w[0], "{gaps:?}");
    }
    assert!(gaps[3] < 1e-3 * gaps[0], "{gaps:?}");
}

#[test]
fn a_cubic_profile_or_the_chord_model_is_refused() {
    let mut p = preset(
        "gentle-contact",
        &["flex.hub=root", "trajectory.joint1.profile=quintic"],
    );
    p.flex.inverse = flexarm::params::Inverse::Exact;
    let e = p.check().unwrap_err().to_string();
    assert!(
        e.contains("trajectory.joint2.profile = cubic")
            && e.contains("quintic, septic or cycloidal"),
        "{e}"
    );
    // a cubic that does not move is no jump
    p.trajectory.joint2.travel = 0.0;
    assert!(p.check().is_ok());
    p.flex.hub = flexarm::params::HubModel::Chord;
    let e = p.check().unwrap_err().to_string();
    assert!(e.contains("flex.hub = root"), "{e}");
}

#[test]
fn many_modes_a_long_window_and_a_failure_are_each_handled() {
    // the fixed point stops at rounding with many modes (it once did not)
    let sol = solve(&exact(
        "gentle-contact",
        &["flex.damping_ratio=0", "flex.modes=28"],
    ));
    assert!(sol.summary.exact.is_some());
    // so little damping that 13.8/λ is hours: the window is cut to 10 s, and
    // the summary says so
    let sol = solve(&exact("gentle-contact", &["flex.damping_ratio=0.0001"]));
    let w = sol.summary.exact.expect("the window");
    assert_eq!(w.chosen, flexarm::engine::WindowChoice::Capped);
    assert!((w.preactuation_s - 10.0).abs() < 1e-9, "{w:?}");
    // a link too soft for the small bracket: refused with its reason
    let dir = tempfile::tempdir().unwrap();
    let mut args = vec!["run", "gentle-contact"];
    args.extend(common::set_args(&common::EXACT));
    args.extend(["--set", "arm.ei2=1e-3"]);
    let o = common::flexarm(&args, dir.path());
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(
        err.contains("the exact inverse (docs/model.md §14) cannot be computed"),
        "{err}"
    );
}

/// The ringing of the exact torques after the motion: half the peak-to-peak
/// of τ1_flex from T + 0.15 s on (where the stable real mode, e^(−70.8 t),
/// has decayed), N·m, and its angular frequency from the zero crossings,
/// rad/s.
fn ringing(p: &Params) -> (f64, f64) {
    let sol = solve(p);
    let s = &sol.series;
    let from = p.trajectory.duration + 0.15;
    let late: Vec<(f64, f64)> =
        s.t.iter()
            .zip(&s.tau1_flex)
            .filter(|(t, _)| **t > from)
            .map(|(t, y)| (*t, *y))
            .collect();
    assert!(late.len() > 50, "the window reaches past T + 0.15 s");
    let (lo, hi) = late
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), (_, y)| {
            (lo.min(*y), hi.max(*y))
        });
    let mean = late.iter().map(|(_, y)| y).sum::<f64>() / late.len() as f64;
    let crossings: Vec<f64> = late
        .windows(2)
        .filter(|w| (w[0].1 - mean) * (w[1].1 - mean) < 0.0)
        .map(|w| w[1].0)
        .collect();
    let omega = match crossings.as_slice() {
        [first, .., last] => std::f64::consts::PI * (crossings.len() - 1) as f64 / (last - first),
        _ => 0.0,
    };
    ((hi - lo) / 2.0, omega)
}

#[test]
fn the_septic_leaves_the_quintics_ringing_times_14_over_omega_t() {
    // docs/model.md §14: a jump in the k-th derivative of the profile
    // excites the centre pair in proportion to the jump over ω_c^(k−1); the
    // quintic's jerk jumps by 60 travel/T³, the septic's fourth derivative
    // by 840 travel/T⁴, so the ratio is 14/(ω_c T)
    let profiles = |name: &str| {
        [
            format!("trajectory.joint1.profile={name}"),
            format!("trajectory.joint2.profile={name}"),
        ]
    };
    // a window long enough to watch the ringing after T settle into its
    // steady amplitude
    let case = |name: &str| {
        let [a, b] = profiles(name);
        exact(
            "free-motion",
            &["flex.damping_ratio=0", "flex.preactuation_s=0.5", &a, &b],
        )
    };
    let (quintic, omega) = ringing(&case("quintic"));
    let (septic, omega_septic) = ringing(&case("septic"));
    // the centre pair of the paper's arm, about 178 rad/s
    assert!((170.0..190.0).contains(&omega), "{omega} rad/s");
    assert!(
        (170.0..190.0).contains(&omega_septic),
        "{omega_septic} rad/s"
    );
    assert!((0.4..0.9).contains(&quintic), "quintic rings {quintic} N·m");
    let t = case("quintic").trajectory.duration;
    let predicted = 14.0 / (omega * t);
    let ratio = septic / quintic;
    assert!(
        (ratio / predicted - 1.0).abs() < 0.3,
        "septic {septic} / quintic {quintic} = {ratio}, 14/(ω T) = {predicted}"
    );
}

#[test]
fn the_automatic_window_leaves_the_torques_as_a_long_window_gives_them() {
    // docs/model.md §14: T_pre = ln(1/tolerance)/λ with tolerance 1e-6;
    // against a window of 30/λ, the torques over [−T_pre, T] differ by less
    // than the tolerance of their peak (undamped, λ = 70.8 1/s; damped,
    // λ = 4.28 1/s)
    for zeta in ["0", "0.02"] {
        let z = format!("flex.damping_ratio={zeta}");
        let auto = solve(&exact("free-motion", &[&z]));
        let w = auto.summary.exact.expect("exact");
        let lambda = w.slowest_unstable;
        let want = flexarm::engine::exact_inverse::WINDOW_DECAYS / lambda;
        assert!(
            w.preactuation_s >= want && w.preactuation_s < want + 0.0011,
            "ζ {zeta}: {} s for ln(1e6)/λ = {want} s",
            w.preactuation_s
        );
        let long = format!("flex.preactuation_s={}", 30.0 / lambda);
        let long = solve(&exact("free-motion", &[&z, &long]));
        let (a, b) = (&auto.series, &long.series);
        // the same sample step: the long series has more samples before
        let offset =
            b.t.iter()
                .position(|t| (t - a.t[0]).abs() < 1e-9)
                .expect("aligned");
        let peak = max_abs(b.tau1_flex.iter().copied()).max(max_abs(b.tau2_flex.iter().copied()));
        let mut worst = 0.0f64;
        for i in 0..a.len() {
            if a.t[i] > 2.0 + 1e-9 {
                break;
            }
            let j = i + offset;
            worst = worst
                .max((a.tau1_flex[i] - b.tau1_flex[j]).abs())
                .max((a.tau2_flex[i] - b.tau2_flex[j]).abs());
        }
        assert!(
            worst < flexarm::engine::exact_inverse::WINDOW_TOLERANCE * peak,
            "ζ {zeta}: {worst} N·m of a peak of {peak}"
        );
    }
}
