//! The summary path (`engine::summarise_only`) against the full solve's
//! summary: every field the same, on the paper presets, the shipped ones,
//! the hub on the root slope, the exact inverse and random parameters.
//!
//! The one figure that may differ is the largest |w_max|: the full solve
//! finds w_max at every sample, the summary path only where its bound
//! (docs/model.md (10.9)) could beat the best so far, and each summit is
//! refined to 1e-13 of its value (10.5) from a start that depends on the
//! samples searched before it. So `max_w_over_l2` agrees to 1e-12
//! relative, and `max_w_t` names the same sample or one whose |w_max| in
//! the full series is within 1e-12 of the largest.

mod support;
use flexarm::engine::{self, Solution, Summary, Workspace};
use flexarm::params::Params;
use flexarm::presets;
use support::{preset, SplitMix64};

/// Relative agreement of the largest |w_max| (see the module doc).
const W_TOL: f64 = 1e-12;

/// Compare the summary path with the full solve on `p`; `what` names it.
fn agree(what: &str, p: &Params, ws: &mut Workspace) {
    let checked = p.check().unwrap_or_else(|e| panic!("{what}: refused: {e}"));
    let full = engine::solve(&checked);
    let only = engine::summarise_only(&checked, ws);
    let (sol, mut only): (Solution, Summary) = match (full, only) {
        (Ok(sol), Ok(only)) => (sol, only),
        (Err(a), Err(b)) => {
            assert_eq!(a.to_string(), b.to_string(), "{what}: the same failure");
            return;
        }
        (a, b) => panic!("{what}: full {:?} but summary {:?}", a.err(), b.err()),
    };
    let want = &sol.summary;
    let (a, b) = (want.max_w_over_l2, only.max_w_over_l2);
    assert!(
        (a - b).abs() <= W_TOL * a.abs(),
        "{what}: max |w|/l2 {b:e} against the full solve's {a:e}"
    );
    if only.max_w_t != want.max_w_t {
        let s = &sol.series;
        let i = s.t.iter().position(|&t| t == only.max_w_t);
        let at = i.map(|i| s.w_max[i].abs() / p.arm.l2);
        assert!(
            at.is_some_and(|w| (w - a).abs() <= W_TOL * a),
            "{what}: max_w_t {} against {} (|w|/l2 there {at:?}, largest {a:e})",
            only.max_w_t,
            want.max_w_t
        );
    }
    (only.max_w_over_l2, only.max_w_t) = (a, want.max_w_t);
    assert_eq!(&only, want, "{what}");
}

#[test]
fn the_summary_alone_is_the_full_solves_on_every_preset() {
    let mut ws = Workspace::default();
    for id in presets::names() {
        for set in [
            vec![],
            vec!["flex.hub=root"],
            vec!["flex.enabled=false"],
            vec!["flex.iterations=3"],
            vec!["flex.method=assumed-modes", "flex.modes=8"],
        ] {
            agree(&format!("{id} {set:?}"), &preset(id, &set), &mut ws);
        }
    }
}

#[test]
fn the_summary_alone_is_the_full_solves_with_the_exact_inverse() {
    let mut ws = Workspace::default();
    for zeta in ["0", "0.02"] {
        let set = [
            "flex.hub=root",
            "flex.inverse=exact",
            "trajectory.joint1.profile=quintic",
            "trajectory.joint2.profile=quintic",
        ];
        let mut p = preset("gentle-contact", &set);
        p.apply_assignment(&format!("flex.damping_ratio={zeta}"))
            .unwrap_or_else(|e| panic!("{e}"));
        agree(&format!("exact inverse, zeta {zeta}"), &p, &mut ws);
    }
}

#[test]
fn the_summary_alone_is_the_full_solves_on_random_parameters() {
    let names = presets::names();
    let mut ws = Workspace::default();
    for r in 0..120u64 {
        let mut g = SplitMix64(0x5077_A1CE ^ r.wrapping_mul(0x9E37_79B9_7F4A_7C15));
        let id = *g.pick(&names);
        let profiles = ["cycloidal", "cubic", "quintic"];
        let set = [
            format!("flex.modes={}", g.int(1, 16)),
            format!("flex.method={}", g.pick(&["shifting", "assumed-modes"])),
            format!("flex.hub={}", g.pick(&["chord", "root"])),
            format!("flex.damping_ratio={}", g.range(0.0, 1.0)),
            format!("flex.initial={}", g.pick(&["static", "rest"])),
            format!("trajectory.joint1.profile={}", g.pick(&profiles)),
            format!("trajectory.joint2.profile={}", g.pick(&profiles)),
            format!("trajectory.joint1.travel={}", g.range(-2.0, 2.0)),
            format!("trajectory.joint2.travel={}", g.range(-2.0, 2.0)),
            format!("arm.ei2={}", g.log_range(0.5, 1e4)),
            format!("trajectory.duration={}", g.range(0.5, 4.0)),
            format!("trajectory.samples={}", g.int(51, 3001)),
            format!("surface.alpha_deg={}", g.range(30.0, 150.0)),
            format!("surface.rx={}", g.range(0.8, 1.6)),
        ];
        let mut p = presets::load_embedded(id).unwrap_or_else(|e| panic!("{id}: {e}"));
        for a in &set {
            p.apply_assignment(a).unwrap_or_else(|e| panic!("{a}: {e}"));
        }
        if p.check().is_err() {
            continue; // a random combination beyond the ranges
        }
        agree(&format!("run {r} ({id} {})", set.join(" ")), &p, &mut ws);
    }
}
