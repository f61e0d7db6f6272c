//! Presets load and round-trip; any in-range parameters solve to finite
//! numbers; any out-of-range value gives the intended error.

mod common;
use common::solve;
use flexarm::engine::OUTPUTS;
use flexarm::params::{self, Bound, Kind, ParamError, Params, Value, FIELDS};
use flexarm::presets;
use proptest::prelude::*;

#[test]
fn every_preset_loads_validates_and_round_trips() {
    assert!(presets::names().len() >= 15);
    for id in presets::names() {
        let p = presets::load_embedded(id).unwrap();
        p.check().unwrap();
        assert!(!p.name.is_empty() && !p.description.is_empty(), "{id}");
        let text = p.to_toml_string();
        let back = Params::from_toml_str(&text).unwrap();
        assert_eq!(p, back, "{id} round trip");
        // and the written text is itself stable
        assert_eq!(text, back.to_toml_string());
    }
}

#[test]
fn paper_presets_are_the_papers_cases() {
    let d = Params::default();
    for (f, rx) in [(3, 1.3), (4, 1.4), (5, 1.5)] {
        for (l, alpha) in [('a', 90.0), ('b', 100.0), ('c', 110.0), ('d', 120.0)] {
            let p = presets::load_embedded(&format!("fig{f}{l}")).unwrap();
            assert_eq!((p.surface.rx, p.surface.alpha_deg), (rx, alpha));
            // everything else as docs/model.md §2
            let mut q = p.clone();
            q.surface.rx = d.surface.rx;
            q.surface.alpha_deg = d.surface.alpha_deg;
            q.name = d.name.clone();
            q.description = d.description.clone();
            assert_eq!(q, d, "fig{f}{l}");
        }
    }
    assert_eq!(d.trajectory.joint1.travel, 0.32 * std::f64::consts::PI);
}

#[test]
fn missing_keys_take_defaults_and_presets_load_from_files() {
    let p = Params::from_toml_str("[surface]\nalpha_deg = 100\n").unwrap();
    assert_eq!(p.surface.alpha_deg, 100.0);
    assert_eq!(p.arm, Params::default().arm);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("mine.toml");
    std::fs::write(&path, Params::default().to_toml_string()).unwrap();
    let (q, origin) = presets::load(path.to_str().unwrap()).unwrap();
    assert_eq!(q, Params::default());
    assert_eq!(origin, presets::Origin::File(path));
}

#[test]
fn errors_name_key_value_and_range() {
    let cases = [
        (
            "[surface]\nalpha_deg = 180.0\n",
            "surface.alpha_deg = 180.0 is out of range: allowed 0 < alpha_deg < 180 deg",
        ),
        (
            "[flex]\nmodes = 40\n",
            "flex.modes = 40 is out of range: allowed an integer from 1 to 32",
        ),
        (
            "[trajectory]\nsamples = 2\n",
            "trajectory.samples = 2 is out of range: allowed an integer from 5 to 1000000",
        ),
        (
            "[arm]\nl1 = -0.5\n",
            "arm.l1 = -0.5 is out of range: allowed 0.001 <= l1 <= 100 m",
        ),
        (
            "[arm]\ntip_mass = -1\n",
            "arm.tip_mass = -1 is out of range: allowed 0 <= tip_mass <= 1e6 kg",
        ),
        (
            "[arm]\nl1 = nan\n",
            "arm.l1 = nan is out of range: allowed 0.001 <= l1 <= 100 m",
        ),
        (
            "[flex]\nmethod = \"fem\"\n",
            "flex.method = \"fem\": expected one of shifting, assumed-modes",
        ),
        (
            "[flex]\nmodes = 3.5\n",
            "flex.modes = 3.5: expected a TOML integer (an integer from 1 to 32), e.g. 4 not 3.5",
        ),
        (
            "[surface]\nstiffnes = 10\n",
            "unknown key `surface.stiffnes`, did you mean `surface.stiffness`?",
        ),
        (
            "[surfaces]\nrx = 1\n",
            "unknown key `surfaces`, did you mean `surface`?",
        ),
        ("colour = 3\n", "unknown key `colour`"),
        (
            "arm = 3\n",
            "arm = 3: expected a table: write [arm] and its keys below it",
        ),
        (
            "name = \"a\\u001b]0;x\\u0007\"\n",
            "name = \"a\\u001B]0;x\\u0007\": expected text without control characters",
        ),
    ];
    for (text, msg) in cases {
        let e = Params::from_toml_str(text).unwrap_err();
        assert_eq!(e.to_string(), msg, "for {text:?}");
    }
    let e = Params::from_toml_str("[arm]\nl1 = 0.5\nl2 = \n").unwrap_err();
    assert!(matches!(e, ParamError::Syntax { line: 3, .. }), "{e}");
    assert!(
        e.to_string()
            .starts_with("TOML syntax error at line 3, column"),
        "{e}"
    );
}

/// A value inside the field's range, for the property test.
fn in_range(kind: Kind, unit: f64) -> Option<Value> {
    match kind {
        Kind::Real { lo, hi } | Kind::OptionalReal { lo, hi } => {
            let v = match (lo, hi) {
                (Bound::Open(a), Bound::Open(b)) | (Bound::Closed(a), Bound::Closed(b)) => {
                    a + (b - a) * (0.005 + 0.99 * unit)
                }
                (Bound::Open(_) | Bound::Closed(_), Bound::None) => 10f64.powf(-2.0 + 3.0 * unit),
                _ => -2.0 + 4.0 * unit,
            };
            Some(Value::Real(v))
        }
        _ => None,
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(120))]

    /// Any in-range parameters give finite outputs (positive quantities drawn
    /// over three decades around their defaults' scale).
    #[test]
    fn in_range_parameters_give_finite_outputs(
        reals in proptest::collection::vec(0.0f64..1.0, FIELDS.len()),
        samples in 5usize..400,
        modes in 1usize..=10,
        iterations in 1usize..=4,
        choices in proptest::collection::vec(0usize..3, 6),
        enabled in any::<bool>(),
    ) {
        let mut p = Params::default();
        for (f, u) in FIELDS.iter().zip(&reals) {
            if let Some(v) = in_range(f.kind, *u) {
                // keep the physics at a human scale: lengths/masses as drawn
                p.set(f.key, v).unwrap();
            }
        }
        p.trajectory.samples = samples;
        p.flex.modes = modes;
        p.flex.iterations = iterations;
        p.flex.enabled = enabled;
        p.trajectory.joint1.profile = [params::Profile::Cycloidal, params::Profile::Cubic, params::Profile::Quintic][choices[0]];
        p.trajectory.joint2.profile = [params::Profile::Cycloidal, params::Profile::Cubic, params::Profile::Quintic][choices[1]];
        p.flex.method = [params::Method::Shifting, params::Method::AssumedModes][choices[2] % 2];
        p.flex.initial = [params::Initial::Static, params::Initial::Rest][choices[3] % 2];
        p.surface.gap = [params::GapKind::Horizontal, params::GapKind::Normal][choices[4] % 2];
        p.check().unwrap();
        let sol = solve(&p);
        for o in OUTPUTS {
            for i in 0..sol.series.len() {
                prop_assert!(o.at(&sol, i).is_some_and(f64::is_finite), "{} at {i}", o.key);
            }
        }
        let s = &sol.summary;
        prop_assert!(s.max_w_over_l2.is_finite() && s.min_gap.is_finite());
        prop_assert!(s.peak_force.value.is_finite() && s.peak_tau1_flex.value.is_finite());
        for (a, b) in &s.contact_intervals {
            prop_assert!(a < b);
        }
    }

    /// Any out-of-range value is refused with the key, the value and the
    /// range, and leaves the parameters unchanged.
    #[test]
    fn out_of_range_values_give_the_intended_error(which in 0usize..FIELDS.len(), far in 1.0f64..1e6) {
        let f = &FIELDS[which];
        let bad = match f.kind {
            Kind::Real { lo: Bound::Open(a), .. } | Kind::OptionalReal { lo: Bound::Open(a), .. } => Some(format!("{}", a - far)),
            Kind::Real { lo: Bound::Closed(a), .. } | Kind::OptionalReal { lo: Bound::Closed(a), .. } => Some(format!("{}", a - far)),
            Kind::Int { min, .. } => Some(format!("{}", min - 1 - far as i64)),
            _ => None,
        };
        if let Some(text) = bad {
            let mut p = Params::default();
            let e = p.set_text(f.key, &text).unwrap_err();
            let msg = e.to_string();
            prop_assert!(matches!(e, ParamError::OutOfRange { .. }), "{msg}");
            prop_assert_eq!(msg, format!("{} = {} is out of range: allowed {}", f.key, text, f.allowed()));
            prop_assert_eq!(p, Params::default());
        }
        // alpha at or beyond 180 too
        let mut p = Params::default();
        let e = p.set_text("surface.alpha_deg", &format!("{}", 180.0 + far)).unwrap_err();
        prop_assert!(e.to_string().contains("0 < alpha_deg < 180"));
    }
}

#[test]
fn non_numbers_and_non_finite_text_are_refused() {
    let mut p = Params::default();
    for (key, text, msg) in [
        (
            "arm.l1",
            "abc",
            "arm.l1 = abc: expected 0.001 <= l1 <= 100 m",
        ),
        (
            "arm.l1",
            "inf",
            "arm.l1 = inf: expected 0.001 <= l1 <= 100 m",
        ),
        (
            "flex.modes",
            "3.0",
            "flex.modes = 3.0: expected an integer from 1 to 32",
        ),
        (
            "flex.enabled",
            "maybe",
            "flex.enabled = maybe: expected true or false",
        ),
    ] {
        assert_eq!(p.set_text(key, text).unwrap_err().to_string(), msg);
    }
    assert_eq!(p, Params::default());
    p.set_text("arm.ih1", "0.05").unwrap();
    assert_eq!(p.arm.ih1, Some(0.05));
    p.set_text("arm.ih1", "auto").unwrap();
    assert_eq!(p.arm.ih1, None);
}
