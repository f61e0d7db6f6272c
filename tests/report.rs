//! `flexarm report` as a user runs it: the report names all twelve cases and
//! the paper's four conclusions, and each verdict follows from the numbers
//! printed in its own table (re-judged here from that table alone).

mod common;
use common::flexarm;

/// One row of the report's case table.
struct Row {
    id: String,
    rx: f64,
    alpha: f64,
    f0: f64,
    contact: String,
    peaks: [f64; 5], // F_n, τ1 rigid, τ1 flex, τ2 rigid, τ2 flex
}

fn number(s: &str) -> f64 {
    s.trim()
        .parse()
        .unwrap_or_else(|_| panic!("a number: {s:?}"))
}

fn rows(md: &str) -> Vec<Row> {
    md.lines()
        .filter(|l| l.starts_with("| fig"))
        .map(|l| {
            let c: Vec<&str> = l.trim_matches('|').split('|').map(str::trim).collect();
            let pair = |s: &str| {
                let (a, b) = s.split_once(" / ").expect("rigid / flex");
                (number(a), number(b))
            };
            let (t1r, t1f) = pair(c[6]);
            let (t2r, t2f) = pair(c[7]);
            Row {
                id: c[0].to_string(),
                rx: number(c[1]),
                alpha: number(c[2]),
                f0: number(c[3]),
                contact: c[4].to_string(),
                peaks: [number(c[5]), t1r, t1f, t2r, t2f],
            }
        })
        .collect()
}

/// The contact intervals of a row: None for "never".
fn intervals(r: &Row) -> Vec<(f64, f64)> {
    if r.contact == "never" {
        return Vec::new();
    }
    r.contact
        .split(", ")
        .map(|i| {
            let (a, b) = i.split_once('–').expect("a–b");
            (number(a), number(b))
        })
        .collect()
}

fn throughout(r: &Row) -> bool {
    intervals(r) == [(0.0, 2.0)]
}

fn back_by_the_end(r: &Row) -> bool {
    intervals(r).last().is_some_and(|&(_, b)| b == 2.0)
}

fn falling(v: &[f64]) -> bool {
    v.windows(2)
        .all(|w| w[1] < w[0] || (w[0] == 0.0 && w[1] == 0.0))
}

#[test]
fn the_report_names_every_case_and_conclusion_and_its_verdicts_follow_from_its_numbers() {
    let dir = tempfile::tempdir().unwrap();
    let o = flexarm(&["report", "--out", "paper-report"], dir.path());
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let md = std::fs::read_to_string(dir.path().join("paper-report/report.md")).unwrap();
    let rows = rows(&md);
    let ids: Vec<&str> = rows.iter().map(|r| r.id.as_str()).collect();
    assert_eq!(
        ids,
        [
            "fig3a", "fig3b", "fig3c", "fig3d", "fig4a", "fig4b", "fig4c", "fig4d", "fig5a",
            "fig5b", "fig5c", "fig5d"
        ]
    );
    let by_rx = |rx: f64| rows.iter().filter(move |r| r.rx == rx).collect::<Vec<_>>();
    // 1. rx = 1.3: zero start; off for alpha > 90, back except at 120
    let r = by_rx(1.3);
    let one = r.iter().all(|r| r.f0 == 0.0)
        && throughout(r[0])
        && r[1..].iter().all(|r| !throughout(r))
        && back_by_the_end(r[1])
        && back_by_the_end(r[2])
        && !back_by_the_end(r[3]);
    // 2. rx = 1.4: 100 N; falling peaks; off only at 120, back by the end
    let r = by_rx(1.4);
    let two = r.iter().all(|r| r.f0 == 100.0)
        && r[..3].iter().all(|r| throughout(r))
        && !throughout(r[3])
        && back_by_the_end(r[3])
        && [0, 2, 4]
            .iter()
            .all(|&k| falling(&r.iter().map(|r| r.peaks[k]).collect::<Vec<_>>()));
    // 3. rx = 1.5: 200 N and no separation
    let r = by_rx(1.5);
    let three = r.iter().all(|r| r.f0 == 200.0) && r.iter().all(|r| throughout(r));
    // 4. every rx: every peak falls with alpha
    let four = [1.3, 1.4, 1.5].iter().all(|&rx| {
        let r = by_rx(rx);
        assert_eq!(
            r.iter().map(|r| r.alpha).collect::<Vec<_>>(),
            [90.0, 100.0, 110.0, 120.0]
        );
        (0..5).all(|k| falling(&r.iter().map(|r| r.peaks[k]).collect::<Vec<_>>()))
    });
    let verdicts: Vec<bool> = md
        .lines()
        .filter_map(|l| {
            let l = l.trim_start();
            let (n, rest) = l.split_once(". **")?;
            n.parse::<u8>().ok()?;
            Some(rest.starts_with("Holds**"))
        })
        .collect();
    assert_eq!(verdicts, [one, two, three, four], "{md}");
    // the engine's own finding, as docs/model.md §11 states it
    assert_eq!(verdicts, [true, true, false, true]);
    // the sweep's answer
    assert!(md.contains("## Which surface position and inclination perform best"));
    assert!(md.contains("1271 cases"), "{md}");
    assert!(md.contains("| peak_tau1_flex | rx = "), "{md}");
    assert!(md.contains("surface.rx = 1.6 m: 90–120 deg"), "{md}");
    // the figures: one per rx, one per case, the heat map; each parses as
    // SVG and is linked from the report
    let out = dir.path().join("paper-report");
    let mut names: Vec<String> = ["fig3", "fig4", "fig5"].map(String::from).to_vec();
    names.extend(ids.iter().map(|s| s.to_string()));
    names.push("heatmap".to_string());
    for name in &names {
        let file = format!("{name}.svg");
        let text = std::fs::read_to_string(out.join(&file)).unwrap();
        let doc = roxmltree::Document::parse(&text).unwrap_or_else(|e| panic!("{file}: {e}"));
        assert_eq!(doc.root_element().tag_name().name(), "svg", "{file}");
        assert!(md.contains(&format!("({file})")), "{file} not linked");
    }
    let heat = std::fs::read_to_string(out.join("heatmap.svg")).unwrap();
    let doc = roxmltree::Document::parse(&heat).unwrap();
    // every case is a filled cell and a cell border
    let rects = doc.descendants().filter(|n| n.has_tag_name("rect")).count();
    assert!(rects >= 2 * 1271, "{rects} rects");
    assert!(heat.contains("tip leaves the surface"));
    assert!(
        heat.contains("best: rx 1.49 m"),
        "the sweep's best case is named"
    );
    let entries = std::fs::read_dir(&out).unwrap().count();
    assert_eq!(
        entries,
        names.len() + 1,
        "the figures and report.md, nothing else"
    );
}

#[test]
fn a_bad_report_is_one_line_exit_2_and_no_directory() {
    let dir = tempfile::tempdir().unwrap();
    let o = flexarm(&["report", "--out", "r", "--set", "arm.ei2=-1"], dir.path());
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("--set arm.ei2=-1"), "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(!dir.path().join("r").exists());
    std::fs::write(dir.path().join("file"), "x").unwrap();
    let o = flexarm(&["report", "--out", "file"], dir.path());
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("exists and is not a directory"));
}
