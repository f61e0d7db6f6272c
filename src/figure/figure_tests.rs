//! The unit tests of `mod.rs` (src/figure/mod.rs), kept apart so that the module reads as what it does.

use super::*;
use crate::engine::solved as solve;
use crate::presets::load_embedded;

fn case_of(id: &str) -> (Params, Solution) {
    let p = load_embedded(id).expect("preset");
    let s = solve(&p);
    (p, s)
}

#[test]
fn decimation_keeps_extremes() {
    let t: Vec<f64> = (0..1000).map(f64::from).collect();
    let mut y = vec![0.0; 1000];
    y[517] = 5.0;
    y[3] = -2.0;
    let d = decimate(&t, &y, 10);
    assert!(d.len() <= 20);
    assert!(d.contains(&(517.0, 5.0)));
    assert!(d.contains(&(3.0, -2.0)));
    assert!(d.windows(2).all(|w| w[0].0 <= w[1].0));
}

#[test]
fn flat_series_get_a_range() {
    assert_eq!(y_bounds([&[0.0; 5][..]], false), [-1.0, 1.0]);
    assert_eq!(y_bounds([&[0.0; 5][..]], true), [0.0, 1.0]);
    let b = y_bounds([&[1.0, 3.0][..], &[2.0][..]], true);
    assert_eq!(b[0], 0.0);
    assert!(b[1] > 3.0);
}

#[test]
fn ticks_are_round_evenly_spaced_and_inside() {
    let a = Axis::new([0.0, 2.0], 8);
    assert_eq!(
        a.ticks,
        vec![0.0, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0]
    );
    assert_eq!(a.decimals, 2);
    assert_eq!(a.label(1.5), "1.50");
    let a = Axis::new([-13.2, 61.7], 5);
    assert_eq!(a.ticks, vec![0.0, 20.0, 40.0, 60.0]);
    assert_eq!(a.label(-10.0), "\u{2212}10");
    assert_eq!(a.label(0.0), "0");
    let a = Axis::new([-0.004, 0.0023], 5);
    assert!(a.ticks.iter().all(|t| (-0.004..=0.0023).contains(t)));
    assert_eq!(a.label(-0.0), "0.000");
    assert!(Axis::new([1.0, 1.0], 5).ticks.len() == 1);
}

#[test]
fn series_names_parse_and_bad_ones_are_named() {
    assert_eq!(
        parse_series("force, w"),
        Ok(vec![Plot::Force, Plot::Deflection])
    );
    let e = parse_series("force,forse").unwrap_err();
    assert_eq!(
        e,
        "unknown series `forse`; choose from force, tau1, tau2, w"
    );
    assert!(parse_series("").is_err());
    assert!(parse_series("tau1,tau1").unwrap_err().contains("twice"));
    assert!(parse_series("a\u{1b}b").unwrap_err().contains("a\\u{1b}b"));
}

#[test]
fn a_one_case_figure_has_every_series_and_the_separation() {
    let (p, s) = case_of("fig5d");
    let case = Case {
        origin: "fig5d",
        params: &p,
        solution: &s,
    };
    let fig = build(&[case], &Plot::ALL, None, 500);
    assert_eq!(
        fig.title,
        "Fig. 5d (fig5d): Paper case: rx = 1.5 m, alpha = 120 deg"
    );
    assert_eq!(
        fig.subtitle,
        "rx = 1.5 m, alpha_deg = 120 deg, tip_mass = 0.1 kg, ei2 = 1.831 N·m², modes = 3, method = shifting"
    );
    assert_eq!(fig.time.range, [0.0, 2.0]);
    let counts: Vec<usize> = fig.panels.iter().map(|p| p.curves.len()).collect();
    assert_eq!(counts, [1, 2, 2, 2]);
    for panel in &fig.panels {
        // the brief separation near 1 s, in every panel
        assert_eq!(panel.bands.len(), 1, "{:?}", panel.plot);
        let b = panel.bands[0];
        assert!(
            b.start > 0.97 && b.start < 1.0 && b.end > 1.05 && b.end < 1.08,
            "{b:?}"
        );
        assert_eq!(panel.band_label.as_deref(), Some(SEPARATED));
        assert!(panel.axis_label.ends_with(&format!("[{}]", panel.unit)));
        for c in &panel.curves {
            assert_eq!(c.output.unit, panel.plot.unit());
            assert!(c.points.len() <= 1000 && c.points.len() > 100);
            assert_eq!(
                c.markers.len(),
                if c.style.marker.is_some() {
                    MARKERS_PER_CURVE
                } else {
                    0
                }
            );
            let [lo, hi] = panel.y.range;
            assert!(c.points.iter().all(|(_, v)| *v >= lo && *v <= hi));
        }
    }
    let names: Vec<&str> = fig.panels[1]
        .curves
        .iter()
        .map(|c| c.name.as_str())
        .collect();
    assert_eq!(names, ["rigid", "flex"]);
    assert_eq!(fig.panels[0].axis_label, "Contact force F_n [N]");
}

#[test]
fn small_deflections_are_drawn_in_mm() {
    let (p, s) = case_of("gentle-contact");
    let case = Case {
        origin: "gentle-contact",
        params: &p,
        solution: &s,
    };
    let fig = build(&[case], &[Plot::Deflection], None, 500);
    let panel = &fig.panels[0];
    let peak = s.series.w_max.iter().fold(0.0, |m: f64, v| m.max(v.abs()));
    if peak < 0.1 {
        assert_eq!(panel.unit, "mm");
        assert_eq!(panel.axis_label, "Deflection W [mm]");
        let drawn = panel.curves[0]
            .points
            .iter()
            .fold(0.0, |m: f64, v| m.max(v.1.abs()));
        assert!((drawn - peak * 1e3).abs() < 1e-9 * drawn.max(1.0));
    } else {
        assert_eq!(panel.unit, "m");
    }
}

#[test]
fn free_motion_is_separated_throughout() {
    let (p, s) = case_of("free-motion");
    let case = Case {
        origin: "free-motion",
        params: &p,
        solution: &s,
    };
    let fig = build(&[case], &[Plot::Force], None, 500);
    assert_eq!(
        fig.panels[0].bands,
        vec![Band {
            start: 0.0,
            end: 2.0,
            opacity: BAND_OPACITY
        }]
    );
}

#[test]
fn an_exact_runs_figure_covers_its_window_and_shades_it() {
    let (mut p, _) = case_of("gentle-contact");
    for (k, v) in [
        ("flex.hub", "root"),
        ("flex.inverse", "exact"),
        ("trajectory.joint1.profile", "quintic"),
        ("trajectory.joint2.profile", "quintic"),
        ("flex.damping_ratio", "0"),
    ] {
        p.set_text(k, v).expect(k);
    }
    let s = solve(&p);
    let (t0, t1) = (s.series.t[0], *s.series.t.last().unwrap());
    let pre = s.summary.exact.expect("the exact window").preactuation_s;
    assert!((t0 + pre).abs() < 1e-12 && pre > 0.19, "{t0} {pre}");
    let case = Case {
        origin: "gentle-contact",
        params: &p,
        solution: &s,
    };
    let fig = build(&[case], &Plot::ALL, None, 500);
    assert_eq!(fig.time.range, [t0, t1]);
    assert!(fig.time.ticks.contains(&0.0));
    for panel in &fig.panels {
        let spans: Vec<(f64, f64)> = panel.windows.iter().map(|b| (b.start, b.end)).collect();
        assert_eq!(spans, [(t0, 0.0), (2.0, t1)], "{:?}", panel.plot);
        assert!(panel.windows.iter().all(|b| b.opacity == WINDOW_OPACITY));
        assert_eq!(panel.motion_edges, [0.0, 2.0]);
        assert_eq!(panel.window_label, Some(BEYOND_MOTION));
        // the curves start at the window's start
        for c in &panel.curves {
            assert_eq!(c.points.first().map(|p| p.0), Some(t0));
            assert!(c.style.marker.is_none() || c.markers.iter().any(|m| m.0 < 0.0));
        }
        // the separations lie inside the axis
        assert!(panel.bands.iter().all(|b| b.start >= t0 && b.end <= t1));
    }
    // one pass: the motion alone, nothing beyond it
    let (q, r) = case_of("gentle-contact");
    let one = Case {
        origin: "gentle-contact",
        params: &q,
        solution: &r,
    };
    let fig = build(&[one], &Plot::ALL, None, 500);
    assert_eq!(fig.time.range, [0.0, 2.0]);
    assert!(fig
        .panels
        .iter()
        .all(|p| p.windows.is_empty() && p.motion_edges.is_empty() && p.window_label.is_none()));
}

#[test]
fn a_comparison_draws_one_series_per_case_on_shared_axes() {
    let f = params::field("surface.alpha_deg").expect("field");
    let (mut a, _) = case_of("fig4d");
    let mut b = a.clone();
    a.set_text(f.key, "90").expect("90");
    b.set_text(f.key, "100").expect("100");
    let (sa, sb) = (solve(&a), solve(&b));
    let cases = [
        Case {
            origin: "fig4d",
            params: &a,
            solution: &sa,
        },
        Case {
            origin: "fig4d",
            params: &b,
            solution: &sb,
        },
    ];
    let fig = build(&cases, &Plot::ALL, Some(f), 500);
    assert_eq!(
        fig.title,
        "Fig. 4d (fig4d): surface.alpha_deg = 90, 100 deg"
    );
    assert!(!fig.subtitle.contains("alpha_deg"), "{}", fig.subtitle);
    for panel in &fig.panels {
        let keys: Vec<&str> = panel.curves.iter().map(|c| c.output.key).collect();
        let want = panel.plot.compared().map(|o| o.key);
        assert_eq!(keys.len(), 2);
        assert!(keys.iter().all(|k| Some(*k) == want), "{keys:?}");
        let names: Vec<&str> = panel.curves.iter().map(|c| c.name.as_str()).collect();
        assert_eq!(names, ["alpha_deg = 90 deg", "alpha_deg = 100 deg"]);
        assert_ne!(panel.curves[0].style, panel.curves[1].style);
        assert!(panel.series_note.is_some());
        assert!(panel
            .bands
            .iter()
            .all(|b| b.opacity == COMPARE_BAND_OPACITY));
    }
    assert_eq!(
        fig.panels[1].series_note.as_deref(),
        Some("tau1_flex: hub torque 1 with the flexible correction")
    );
}

#[test]
fn styles_differ_in_colour_and_marker() {
    for (i, a) in COMPARE_STYLES.iter().enumerate() {
        for b in &COMPARE_STYLES[..i] {
            assert_ne!(a.colour, b.colour);
            assert_ne!(a.marker, b.marker);
        }
    }
    assert_eq!(Rgb(0xD5, 0x5E, 0x00).hex(), "#D55E00");
}
