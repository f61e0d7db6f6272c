//! A case edited from its preset (`--set`) is named as edited everywhere
//! outside the workbench, `Fig. 4d, edited (fig4d*)`, with every value that
//! differs from the preset; a preset as it is, or `--set` of its own value,
//! is named as before.

mod common;
use common::{flexarm, stderr, stdout};

const EDIT: [&str; 2] = ["--set", "surface.alpha_deg=100"];

/// Run `args` in a scratch directory; it must succeed; its stdout.
fn ok(args: &[&str]) -> String {
    let dir = tempfile::tempdir().unwrap();
    let o = flexarm(args, dir.path());
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    stdout(&o)
}

fn with_edit<'a>(args: &[&'a str]) -> Vec<&'a str> {
    let mut v = args.to_vec();
    v.extend(EDIT);
    v
}

#[test]
fn the_text_summary_names_an_edited_case_and_its_edit() {
    let out = ok(&with_edit(&["run", "fig4d"]));
    let first = out.lines().next().unwrap();
    assert_eq!(
        first,
        "Fig. 4d, edited (fig4d*): surface.alpha_deg = 100 deg"
    );
    assert!(
        out.contains("  preset fig4d: Paper case: rx = 1.4 m, alpha = 120 deg\n"),
        "{out}"
    );
    // every edit, in the field table's order
    let out = ok(&[
        "run",
        "fig4d",
        "--set",
        "surface.alpha_deg=100",
        "--set",
        "arm.l2=1",
    ]);
    assert_eq!(
        out.lines().next().unwrap(),
        "Fig. 4d, edited (fig4d*): arm.l2 = 1 m, surface.alpha_deg = 100 deg"
    );
}

#[test]
fn the_json_names_an_edited_case_and_lists_its_edits() {
    let out = ok(&with_edit(&["run", "fig4d", "--json"]));
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["name"], "Fig. 4d, edited");
    assert_eq!(v["edited"], serde_json::json!({"surface.alpha_deg": 100.0}));
}

#[test]
fn a_preset_as_it_is_and_a_set_of_its_own_value_are_not_edits() {
    for args in [
        vec!["run", "fig4d"],
        vec!["run", "fig4d", "--set", "surface.alpha_deg=120.0"],
    ] {
        let out = ok(&args);
        assert_eq!(
            out.lines().next().unwrap(),
            "Fig. 4d (fig4d): Paper case: rx = 1.4 m, alpha = 120 deg",
            "{args:?}"
        );
        let mut json = args.clone();
        json.push("--json");
        let v: serde_json::Value = serde_json::from_str(&ok(&json)).unwrap();
        assert_eq!(v["name"], "Fig. 4d", "{args:?}");
        assert!(v.get("edited").is_none(), "{args:?}: {v}");
        let mut svg = args.clone();
        svg[0] = "plot";
        svg.extend(["--svg", "-"]);
        let svg = ok(&svg);
        assert!(svg.contains("Fig. 4d (fig4d): Paper case"), "{args:?}");
        assert!(!svg.contains("edited"), "{args:?}");
    }
}

/// The SVG's text lines, in order.
fn svg_lines(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| t.split_once('>'))
        .filter_map(|(_, rest)| rest.split_once("</text>"))
        .map(|(text, _)| text.trim().to_string())
        .collect()
}

#[test]
fn the_svg_title_names_an_edited_case_and_every_edit() {
    let svg = ok(&with_edit(&["plot", "fig4d", "--svg", "-"]));
    let lines = svg_lines(&svg);
    assert_eq!(lines[0], "Fig. 4d, edited (fig4d*)", "{lines:?}");
    assert!(
        lines
            .iter()
            .any(|l| l == "edited: surface.alpha_deg = 100 deg"),
        "{lines:?}"
    );
    // an edit the key parameters do not show is listed too, and a long
    // list wraps over lines rather than being cut
    let edits = [
        "arm.l2=0.7",
        "arm.rho1=2",
        "arm.rho2=0.4",
        "arm.ih1=0.01",
        "arm.ih2=0.002",
        "surface.stiffness=2000",
        "surface.rx=1.35",
        "trajectory.duration=2.5",
        "flex.damping_ratio=0.05",
    ];
    let mut args = vec!["plot", "fig4d", "--svg", "-"];
    args.extend(common::set_args(&edits));
    let lines = svg_lines(&ok(&args));
    let edited: String = lines
        .iter()
        .skip_while(|l| !l.starts_with("edited: "))
        .take_while(|l| !l.contains('['))
        .cloned()
        .collect::<Vec<_>>()
        .join(" ");
    assert!(edited.contains("arm.l2 = 0.7 m"), "{lines:?}");
    assert!(edited.contains("flex.damping_ratio = 0.05"), "{edited}");
    assert!(!edited.contains('…'), "{edited}");
    assert_eq!(edited.matches(" = ").count(), edits.len(), "{edited}");
}

#[test]
fn a_compared_figure_of_an_edited_case_names_it_as_edited() {
    let svg = ok(&[
        "plot",
        "fig4d",
        "--set",
        "arm.l2=1",
        "--compare",
        "surface.alpha_deg=100,110",
        "--svg",
        "-",
    ]);
    let lines = svg_lines(&svg);
    assert_eq!(
        lines[0], "Fig. 4d, edited (fig4d*): surface.alpha_deg = 100, 110 deg",
        "{lines:?}"
    );
    assert!(
        lines.iter().any(|l| l == "edited: arm.l2 = 1 m"),
        "{lines:?}"
    );
}

#[test]
fn the_forward_check_names_an_edited_case_and_its_edit() {
    let out = ok(&with_edit(&["simulate", "fig4d", "--torques", "rigid"]));
    assert!(
        out.starts_with("Forward check (fig4d*, edited: surface.alpha_deg = 100 deg): "),
        "{out}"
    );
    let out = ok(&with_edit(&[
        "simulate",
        "fig4d",
        "--torques",
        "rigid",
        "--json",
    ]));
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["case"], "fig4d*");
    assert_eq!(v["edited"], serde_json::json!({"surface.alpha_deg": 100.0}));
    let out = ok(&["simulate", "fig4d", "--torques", "rigid"]);
    assert!(out.starts_with("Forward check (fig4d): "), "{out}");
}

#[test]
fn the_sweep_check_and_modes_name_an_edited_case() {
    let out = ok(&with_edit(&[
        "sweep",
        "fig4d",
        "--vary",
        "surface.rx=1.3:1.4:2",
    ]));
    assert!(
        out.starts_with("sweep of fig4d* (edited: surface.alpha_deg = 100 deg): "),
        "{out}"
    );
    let out = ok(&["sweep", "fig4d", "--vary", "surface.rx=1.3:1.4:2"]);
    assert!(out.starts_with("sweep of fig4d: "), "{out}");
    let out = ok(&with_edit(&[
        "sweep",
        "fig4d",
        "--vary",
        "surface.rx=1.3:1.4:2",
        "--json",
    ]));
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["edited"], serde_json::json!({"surface.alpha_deg": 100.0}));
    let out = ok(&["sweep", "fig4d", "--vary", "surface.rx=1.3:1.4:2", "--json"]);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(v.get("edited").is_none(), "{v}");
    assert_eq!(
        ok(&with_edit(&["check", "fig4d"])),
        "fig4d*: ok (Fig. 4d, edited: surface.alpha_deg = 100 deg)\n"
    );
    assert_eq!(
        ok(&["check", "fig4d"]),
        "fig4d: ok (Fig. 4d: Paper case: rx = 1.4 m, alpha = 120 deg)\n"
    );
    let out = ok(&with_edit(&["modes", "fig4d"]));
    assert!(
        out.starts_with("fig4d* (edited: surface.alpha_deg = 100 deg): natural frequencies"),
        "{out}"
    );
}

#[test]
fn the_report_of_edited_cases_says_so_and_marks_them() {
    let dir = tempfile::tempdir().unwrap();
    let o = flexarm(
        &[
            "report",
            "--out",
            "r",
            "--set",
            "trajectory.samples=51",
            "--set",
            "surface.alpha_deg=100",
        ],
        dir.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let md = std::fs::read_to_string(dir.path().join("r/report.md")).unwrap();
    assert!(
        md.contains("Every case has trajectory.samples = 51, surface.alpha_deg = 100 deg;"),
        "{md}"
    );
    // fig4b's inclination is 100° already: edited by the samples alone
    assert!(md.contains("| fig4d* | 1.4 | 100 |"), "{md}");
    assert!(md.contains("| fig4b* | 1.4 | 100 |"), "{md}");
    let svg = std::fs::read_to_string(dir.path().join("r/fig4d.svg")).unwrap();
    let lines = svg_lines(&svg);
    assert_eq!(lines[0], "Fig. 4d, edited (fig4d*)");
    assert!(
        lines
            .iter()
            .any(|l| l == "edited: trajectory.samples = 51, surface.alpha_deg = 100 deg"),
        "{lines:?}"
    );
    let svg = std::fs::read_to_string(dir.path().join("r/fig4b.svg")).unwrap();
    assert!(
        svg_lines(&svg)
            .iter()
            .any(|l| l == "edited: trajectory.samples = 51"),
        "fig4b"
    );
}
