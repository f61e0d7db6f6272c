//! The verdict on the flexible model (docs/model.md §9): rules (9.1)–(9.3),
//! the convergence figures against runs with fewer modes, and the verdicts
//! of the embedded presets.

mod common;
use common::{flexarm, preset, solve};
use flexarm::engine::{FewerModes, Solution, Verdict};
use flexarm::report;

fn run(id: &str, overrides: &[&str]) -> Solution {
    solve(&preset(id, overrides))
}

#[test]
fn gentle_contact_from_gravity_is_not_valid_at_any_number_of_modes() {
    // the start from rest under gravity meets the cycloid's first
    // acceleration as a step: the correction at t = 0 grows with N
    for n in [1, 3, 8, 16, 32] {
        let modes = format!("flex.modes={n}");
        let sol = run("gentle-contact", &["flex.initial=gravity", &modes]);
        let s = &sol.summary;
        assert!(s.max_w_over_l2 <= 0.05, "N = {n}: the deflection is small");
        assert!(!s.flex_valid, "N = {n}: {:?}", s.verdict);
        assert!(
            matches!(s.verdict, Verdict::NotConverged | Verdict::ExceedsRigid),
            "N = {n}: {:?}",
            s.verdict
        );
        let p = preset("gentle-contact", &["flex.initial=gravity", &modes]);
        let line = report::validity_line(&p, s);
        assert!(!line.starts_with("flexible model valid"), "N = {n}: {line}");
    }
    // at N = 8 the verdict gives the figures
    let p = preset("gentle-contact", &["flex.initial=gravity", "flex.modes=8"]);
    let line = report::validity_line(&p, &solve(&p).summary);
    assert!(
        line.starts_with(
            "flexible model not converged in N: correction 8.77 N·m at N = 8, 7.07 at N = 6"
        ),
        "{line}"
    );
}

#[test]
fn free_motion_from_gravity_is_not_valid_and_the_caveat_names_the_root_model() {
    let p = preset("free-motion", &["flex.initial=gravity"]);
    let s = solve(&p).summary;
    assert!(!s.flex_valid, "{:?}", s.verdict);
    assert!(s.max_flex_correction > s.peak_tau1_rigid.value);
    let caveat = report::hub_caveat(&p).unwrap_or_default();
    assert!(caveat.contains("flex.hub = \"root\""), "{caveat}");
    // the remedy: the root model holds here, its correction settled in N
    let root = run("free-motion", &["flex.initial=gravity", "flex.hub=root"]).summary;
    assert_eq!(root.verdict, Verdict::Valid);
    assert!(
        (root.max_flex_correction - 0.235).abs() < 5e-3,
        "{}",
        root.max_flex_correction
    );
    assert!(report::hub_caveat(&preset("free-motion", &["flex.hub=root"])).is_none());
}

#[test]
fn a_huge_damping_ratio_is_refused_before_it_can_be_called_valid() {
    // ζ = 1e40 once gave τ1 = 3.0e22 N·m called valid; it is no damping
    // ratio, and the range (0 to 100) refuses it
    let mut p = flexarm::presets::load_embedded("gentle-contact").expect("preset");
    let e = p
        .apply_assignment("flex.damping_ratio=1e40")
        .expect_err("out of range");
    assert!(e.to_string().contains("out of range"), "{e}");
    // at the range's end the correction is small and settled in N
    for n in [16, 32] {
        let modes = format!("flex.modes={n}");
        let s = run("gentle-contact", &["flex.damping_ratio=100", &modes]).summary;
        assert!(
            s.max_flex_correction < 0.05 * s.peak_tau1_rigid.value,
            "N = {n}: {s:?}"
        );
    }
}

#[test]
fn the_presets_keep_their_verdicts() {
    for id in flexarm::presets::names() {
        let s = run(id, &[]).summary;
        let valid = matches!(id, "fig3d" | "gentle-contact" | "free-motion");
        let want = if valid {
            Verdict::Valid
        } else {
            Verdict::OutsideValidity
        };
        if id.starts_with("fig") || valid || id == "quintic-profile" {
            assert_eq!(s.verdict, want, "{id}");
            assert_eq!(s.flex_valid, valid, "{id}");
        }
    }
}

#[test]
fn the_correction_two_modes_fewer_is_that_of_a_run_with_two_modes_fewer() {
    let cases: &[(&str, &[&str])] = &[
        ("gentle-contact", &[]),
        ("gentle-contact", &["flex.initial=gravity"]),
        ("gentle-contact", &["flex.method=assumed-modes"]),
        ("fig4d", &[]),
        ("free-motion", &["flex.initial=rest"]),
        // later Asada passes: the passes are run again on fewer modes
        ("fig3d", &["flex.iterations=3"]),
        ("gentle-contact", &["flex.iterations=2"]),
    ];
    for (id, overrides) in cases {
        for n in [3usize, 4, 8] {
            let modes = format!("flex.modes={n}");
            let fewer = format!("flex.modes={}", n - 2);
            let all: Vec<&str> = overrides.iter().copied().chain([modes.as_str()]).collect();
            let s = run(id, &all).summary;
            let check = s.mode_check.unwrap_or_default();
            assert_eq!(check.kind, FewerModes::Sines);
            assert_eq!((check.modes, check.fewer), (n, n - 2), "{id}");
            let all: Vec<&str> = overrides.iter().copied().chain([fewer.as_str()]).collect();
            let other = run(id, &all).summary.max_flex_correction;
            let scale = other.max(1e-9);
            assert!(
                (check.correction - other).abs() <= 1e-9 * scale,
                "{id} {overrides:?} N = {n}: {} against a run's {other}",
                check.correction
            );
        }
    }
}

#[test]
fn the_root_model_compares_its_lowest_coupled_modes() {
    let s = run("gentle-contact", &["flex.hub=root"]).summary;
    let check = s.mode_check.unwrap_or_default();
    assert_eq!(check.kind, FewerModes::Coupled);
    // three sines and two static shapes: five coupled modes, three kept
    assert_eq!((check.modes, check.fewer), (5, 3));
    assert!((check.correction - s.max_flex_correction).abs() <= 0.1 * s.max_flex_correction);
    // the exact inverse has no such check
    let exact = run("free-motion", &common::EXACT).summary;
    assert!(exact.mode_check.is_none());
}

#[test]
fn the_json_summary_carries_the_verdict() {
    let dir = std::env::temp_dir();
    let o = flexarm(
        &[
            "run",
            "gentle-contact",
            "--json",
            "--set",
            "flex.initial=gravity",
        ],
        &dir,
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value =
        serde_json::from_str(String::from_utf8_lossy(&o.stdout).trim()).unwrap_or_default();
    assert_eq!(v["flex_valid"], false);
    assert_eq!(v["verdict"], "not_converged");
    assert_eq!(v["mode_check"]["kind"], "sines");
    assert_eq!(v["mode_check"]["modes"], 3);
    assert_eq!(v["mode_check"]["fewer"], 1);
    let fewer = v["mode_check"]["correction"].as_f64().unwrap_or(f64::NAN);
    assert!((fewer - 3.247).abs() < 1e-3, "{fewer}");
    let o = flexarm(&["run", "free-motion", "--json"], &dir);
    let v: serde_json::Value =
        serde_json::from_str(String::from_utf8_lossy(&o.stdout).trim()).unwrap_or_default();
    assert_eq!(v["verdict"], "valid");
}
