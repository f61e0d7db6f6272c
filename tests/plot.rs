//! `flexarm plot` as a user runs it: the SVG parses, holds one polyline per
//! curve in the right panel, the separation bands where the tip is off the
//! surface, axis labels with units and a legend; bad input is one line,
//! exit 2 and no file, not even a temporary one.

mod common;
use common::{flexarm, names, stderr};

use flexarm::figure::{
    self, BAND_COLOUR, BEYOND_MOTION, COMPARE_STYLES, SEPARATED, SINGLE_STYLES, WINDOW_COLOUR,
};
use std::path::Path;

/// What the tests read from a figure's SVG.
struct Svg {
    /// Polylines of more than two points (the curves): stroke, points.
    curves: Vec<(String, Vec<(f64, f64)>)>,
    /// Plot frames (unfilled rects of the text colour): x, y, width, height.
    frames: Vec<[f64; 4]>,
    /// Filled rects of the band colour: x, y, width, height.
    bands: Vec<[f64; 4]>,
    /// Filled rects of the colour before and after the motion: x, y,
    /// width, height.
    windows: Vec<[f64; 4]>,
    /// Every text element's text, trimmed.
    texts: Vec<String>,
    /// Centred text elements (the time axis' tick labels among them):
    /// text, x, y.
    centred: Vec<(String, f64, f64)>,
}

fn num(n: roxmltree::Node<'_, '_>, a: &str) -> f64 {
    n.attribute(a)
        .and_then(|v| v.parse().ok())
        .unwrap_or(f64::NAN)
}

fn rect(n: roxmltree::Node<'_, '_>) -> [f64; 4] {
    [num(n, "x"), num(n, "y"), num(n, "width"), num(n, "height")]
}

fn parse(text: &str) -> Svg {
    let doc = roxmltree::Document::parse(text).expect("the SVG is well-formed XML");
    let root = doc.root_element();
    assert_eq!(root.tag_name().name(), "svg");
    let mut svg = Svg {
        curves: Vec::new(),
        frames: Vec::new(),
        bands: Vec::new(),
        windows: Vec::new(),
        texts: Vec::new(),
        centred: Vec::new(),
    };
    for n in root.descendants().filter(|n| n.is_element()) {
        match n.tag_name().name() {
            "polyline" | "path" => {
                let points: Vec<(f64, f64)> = n
                    .attribute("points")
                    .unwrap_or("")
                    .split_whitespace()
                    .filter_map(|p| {
                        let (x, y) = p.split_once(',')?;
                        Some((x.parse().ok()?, y.parse().ok()?))
                    })
                    .collect();
                if points.len() > 2 {
                    let stroke = n.attribute("stroke").unwrap_or("").to_string();
                    svg.curves.push((stroke, points));
                }
            }
            "rect" if n.attribute("fill") == Some(&BAND_COLOUR.hex()) => svg.bands.push(rect(n)),
            "rect" if n.attribute("fill") == Some(&WINDOW_COLOUR.hex()) => {
                svg.windows.push(rect(n))
            }
            "rect"
                if n.attribute("fill") == Some("none")
                    && n.attribute("stroke") == Some("#111111") =>
            {
                svg.frames.push(rect(n))
            }
            "text" => {
                let text = n.text().unwrap_or("").trim().to_string();
                if n.attribute("text-anchor") == Some("middle") {
                    svg.centred.push((text.clone(), num(n, "x"), num(n, "y")));
                }
                svg.texts.push(text)
            }
            _ => {}
        }
    }
    svg
}

impl Svg {
    /// How many curves lie inside each frame, top to bottom.
    fn curves_per_panel(&self) -> Vec<usize> {
        let mut frames = self.frames.clone();
        frames.sort_by(|a, b| a[1].total_cmp(&b[1]));
        frames
            .iter()
            .map(|[_, y, _, h]| {
                self.curves
                    .iter()
                    .filter(|(_, pts)| pts.iter().all(|(_, py)| *py >= *y && *py <= y + h))
                    .count()
            })
            .collect()
    }

    /// Bands inside a plot frame (the others are legend swatches).
    fn plot_bands(&self) -> Vec<[f64; 4]> {
        self.bands
            .iter()
            .filter(|b| {
                self.frames.iter().any(|f| {
                    b[0] >= f[0] - 1.0
                        && b[0] + b[2] <= f[0] + f[2] + 1.0
                        && b[1] >= f[1] - 1.0
                        && b[1] + b[3] <= f[1] + f[3] + 1.0
                })
            })
            .copied()
            .collect()
    }

    /// The time axis' tick labels under `frame`, left to right: text and x.
    fn time_ticks(&self, frame: [f64; 4]) -> Vec<(String, f64)> {
        let bottom = frame[1] + frame[3];
        let mut ticks: Vec<(String, f64)> = self
            .centred
            .iter()
            .filter(|(t, _, y)| *y > bottom && *y < bottom + 30.0 && t.parse::<f64>().is_ok())
            .map(|(t, x, _)| (t.clone(), *x))
            .collect();
        ticks.sort_by(|a, b| a.1.total_cmp(&b.1));
        ticks
    }

    fn count_text(&self, s: &str) -> usize {
        self.texts.iter().filter(|t| *t == s).count()
    }
}

/// Plot into `dir/out.svg` and read it back; the file is the only one there.
fn plot(args: &[&str], dir: &Path) -> Svg {
    let mut full = vec!["plot"];
    full.extend(args);
    full.extend(["--svg", "out.svg"]);
    let o = flexarm(&full, dir);
    assert!(o.status.success(), "{full:?}: {}", stderr(&o));
    assert!(
        String::from_utf8_lossy(&o.stdout).contains("figure written to out.svg"),
        "{}",
        String::from_utf8_lossy(&o.stdout)
    );
    assert_eq!(names(dir), ["out.svg"], "no temporary file left");
    let text = std::fs::read_to_string(dir.join("out.svg")).expect("written");
    std::fs::remove_file(dir.join("out.svg")).expect("removed");
    parse(&text)
}

#[test]
fn the_default_figure_has_four_panels_seven_curves_units_legends_and_the_separation() {
    let dir = tempfile::tempdir().unwrap();
    // fig5d separates once, briefly (about 0.98-1.07 s)
    let svg = plot(&["fig5d"], dir.path());
    assert_eq!(svg.frames.len(), 4);
    assert_eq!(svg.curves_per_panel(), [1, 2, 2, 2]);
    assert_eq!(svg.curves.len(), 7);
    let single: Vec<String> = SINGLE_STYLES.iter().map(|s| s.colour.hex()).collect();
    assert!(svg.curves.iter().all(|(stroke, _)| single.contains(stroke)));
    // one band per panel, narrow (0.09 s of 2 s), and one swatch per legend
    let bands = svg.plot_bands();
    assert_eq!(bands.len(), 4, "{bands:?}");
    assert_eq!(svg.bands.len(), 8);
    for b in &bands {
        let frame = svg.frames[0];
        let share = b[2] / frame[2];
        assert!(share > 0.03 && share < 0.06, "{share}");
    }
    assert_eq!(svg.count_text(SEPARATED), 4);
    // axis labels with units, from the output table
    for label in [
        "Contact force F_n [N]",
        "Hub torque τ1 [N·m]",
        "Hub torque τ2 [N·m]",
        "Deflection W [m]",
    ] {
        assert_eq!(svg.count_text(label), 1, "{label}: {:?}", svg.texts);
    }
    assert_eq!(svg.count_text("Time t [s]"), 4);
    // legends name every curve
    for name in ["F_n", "rigid", "flex", "w_max", "w_mid"] {
        assert!(svg.count_text(name) >= 1, "{name}");
    }
    assert_eq!(svg.count_text("rigid"), 2);
    // tick labels: the time axis in every panel
    assert_eq!(svg.count_text("1.00"), 4);
    // the title names the case and its key parameters
    assert!(
        svg.texts[0].starts_with("Fig. 5d (fig5d)"),
        "{}",
        svg.texts[0]
    );
    let sub = &svg.texts[1];
    for part in [
        "rx = 1.5 m",
        "alpha_deg = 120 deg",
        "tip_mass = 0.1 kg",
        "ei2 = 1.831 N·m²",
        "modes = 3",
        "method = shifting",
    ] {
        assert!(sub.contains(part), "{part} not in {sub}");
    }
    // outside the small-deflection validity: said in the deflection
    // legend (on lines of their own)
    let all = svg.texts.join(" ");
    assert!(
        all.contains("flexible model outside validity: max|W|/l2 = 1.44 (limit 0.05)"),
        "{all}"
    );
}

#[test]
fn free_motion_is_shaded_throughout_and_a_case_in_contact_not_at_all() {
    let dir = tempfile::tempdir().unwrap();
    let svg = plot(&["free-motion", "--series", "force,w"], dir.path());
    assert_eq!(svg.curves_per_panel(), [1, 2]);
    let bands = svg.plot_bands();
    assert_eq!(bands.len(), 2);
    for b in &bands {
        let f = svg
            .frames
            .iter()
            .find(|f| (f[1] - b[1]).abs() <= 1.0)
            .expect("the band's frame");
        assert!(
            (b[0] - f[0]).abs() <= 1.0 && (b[2] - f[2]).abs() <= 1.0,
            "{b:?} {f:?}"
        );
    }
    // small deflections are drawn in mm
    assert_eq!(svg.count_text("Deflection W [mm]"), 1, "{:?}", svg.texts);
    // fig3a stays in contact the whole run: no band, no "separated"
    let svg = plot(&["fig3a"], dir.path());
    assert!(svg.bands.is_empty());
    assert_eq!(svg.count_text(SEPARATED), 0);
    // fig4d: one separation (0.56-1.52 s) in each of its four panels
    let svg = plot(&["fig4d"], dir.path());
    assert_eq!(svg.plot_bands().len(), 4);
}

#[test]
fn an_exact_inverse_figure_starts_before_zero_with_the_torques_already_moving() {
    let dir = tempfile::tempdir().unwrap();
    // the exact inverse's free motion, zeta 0: its series cover
    // [−T_pre, T + T_post]
    let mut args = vec!["free-motion", "--series", "tau1"];
    args.extend(common::set_args(&common::EXACT));
    args.extend(["--set", "flex.damping_ratio=0"]);
    let svg = plot(&args, dir.path());
    let [frame] = svg.frames[..] else {
        panic!("one panel: {:?}", svg.frames)
    };
    let (left, right) = (frame[0], frame[0] + frame[2]);
    // the time axis starts below 0: its 0 tick lies inside the plot, a
    // tenth of the way along (T_pre = 0.283 s of 2.57 s)
    let ticks = svg.time_ticks(frame);
    let zero = ticks
        .iter()
        .find(|(t, _)| t.parse::<f64>() == Ok(0.0))
        .map(|(_, x)| *x)
        .unwrap_or_else(|| panic!("a tick at 0: {ticks:?}"));
    let share = (zero - left) / frame[2];
    assert!(share > 0.08 && share < 0.14, "0 at {share} of the axis");
    assert_eq!(
        ticks.first().map(|(t, _)| t.as_str()),
        Some("0.0"),
        "{ticks:?}"
    );
    // the pre-actuation band, from the axis' start to 0, and the settling
    // band, from T to the end, in their own colour, under their own name
    let inside: Vec<[f64; 4]> = svg
        .windows
        .iter()
        .filter(|w| w[0] >= left - 1.0 && w[0] + w[2] <= right + 1.0 && w[1] >= frame[1] - 1.0)
        .copied()
        .collect();
    assert_eq!(inside.len(), 2, "{:?}", svg.windows);
    let pre = inside
        .iter()
        .find(|w| (w[0] - left).abs() <= 1.0)
        .expect("pre");
    assert!(
        (pre[0] + pre[2] - zero).abs() <= 1.5,
        "{pre:?} ends at 0 ({zero})"
    );
    let post = inside.iter().find(|w| (w[0] + w[2] - right).abs() <= 1.0);
    assert!(post.is_some(), "{inside:?}");
    assert_eq!(svg.count_text(BEYOND_MOTION), 1, "{:?}", svg.texts);
    assert_ne!(WINDOW_COLOUR, BAND_COLOUR);
    // free motion is separated throughout: the separation band is there too
    assert_eq!(svg.count_text(SEPARATED), 1);
    // before t = 0 the joints rest, so the rigid torque is flat, while the
    // exact torque already moves
    let before = |colour: &str| -> Vec<f64> {
        svg.curves
            .iter()
            .filter(|(stroke, _)| stroke == colour)
            .flat_map(|(_, pts)| pts.iter().filter(|(x, _)| *x < zero - 2.0).map(|p| p.1))
            .collect()
    };
    let spread = |ys: &[f64]| {
        ys.iter().copied().fold(f64::MIN, f64::max) - ys.iter().copied().fold(f64::MAX, f64::min)
    };
    let rigid = before(&SINGLE_STYLES[0].colour.hex());
    let exact = before(&SINGLE_STYLES[1].colour.hex());
    assert!(rigid.len() > 10 && exact.len() > 10);
    assert!(spread(&rigid) < 0.5, "rigid {}", spread(&rigid));
    assert!(spread(&exact) > 3.0, "exact {}", spread(&exact));
    // a one-pass run's axis starts at 0, without those bands
    let svg = plot(&["free-motion", "--series", "tau1"], dir.path());
    let ticks = svg.time_ticks(svg.frames[0]);
    assert!((ticks[0].1 - svg.frames[0][0]).abs() <= 1.0, "{ticks:?}");
    assert!(svg.windows.is_empty());
    assert_eq!(svg.count_text(BEYOND_MOTION), 0);
}

#[test]
fn one_series_gives_one_panel() {
    let dir = tempfile::tempdir().unwrap();
    let svg = plot(&["fig4d", "--series", "force"], dir.path());
    assert_eq!(svg.frames.len(), 1);
    assert_eq!(svg.curves_per_panel(), [1]);
    assert_eq!(svg.count_text("Time t [s]"), 1);
    assert_eq!(svg.count_text("Contact force F_n [N]"), 1);
    assert_eq!(svg.count_text("rigid"), 0);
    // a --set reaches the figure and its title
    let svg = plot(
        &["fig4d", "--series", "tau2,w", "--set", "surface.rx=1.5"],
        dir.path(),
    );
    assert_eq!(svg.curves_per_panel(), [2, 2]);
    assert!(svg.texts[1].contains("rx = 1.5 m"), "{}", svg.texts[1]);
}

#[test]
fn a_comparison_draws_one_curve_per_case_in_every_panel() {
    let dir = tempfile::tempdir().unwrap();
    let svg = plot(
        &["fig4d", "--compare", "surface.alpha_deg=90,100"],
        dir.path(),
    );
    assert_eq!(svg.curves_per_panel(), [2, 2, 2, 2]);
    let colours: Vec<String> = COMPARE_STYLES[..2].iter().map(|s| s.colour.hex()).collect();
    for (k, (stroke, _)) in svg.curves.iter().enumerate() {
        assert_eq!(*stroke, colours[k % 2], "curve {k}");
    }
    assert_eq!(svg.count_text("alpha_deg = 90 deg"), 4);
    assert_eq!(svg.count_text("alpha_deg = 100 deg"), 4);
    // the flexible torques only
    assert_eq!(svg.count_text("rigid"), 0);
    assert!(svg
        .texts
        .iter()
        .any(|t| t.starts_with("tau1_flex: hub torque 1")));
    assert!(svg.texts[0].contains("surface.alpha_deg = 90, 100 deg"));
    let svg = plot(
        &[
            "fig4d",
            "--compare",
            "flex.modes=1,2,3",
            "--series",
            "force",
        ],
        dir.path(),
    );
    assert_eq!(svg.curves_per_panel(), [3]);
    assert_eq!(svg.count_text("modes = 2"), 1);
}

#[test]
fn svg_to_stdout_is_the_svg_alone() {
    let dir = tempfile::tempdir().unwrap();
    let o = flexarm(
        &["plot", "fig5d", "--series", "w", "--svg", "-"],
        dir.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let svg = parse(&String::from_utf8_lossy(&o.stdout));
    assert_eq!(svg.curves_per_panel(), [2]);
    assert!(names(dir.path()).is_empty());
}

/// Each bad input: exit 2, one line on stderr naming the option, the value
/// and what is allowed, nothing on stdout, no file (nor a temporary one),
/// and an existing file left as it was.
#[test]
fn bad_input_exits_2_with_one_clear_line_and_no_file() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("keep.svg"), "precious\n").unwrap();
    let cases: &[(&[&str], &str)] = &[
        (
            &["nosuchpreset"],
            "no preset named `nosuchpreset` and no such file",
        ),
        (
            &["fig4d", "--set", "surface.colour=3"],
            "--set surface.colour=3: unknown key `surface.colour`",
        ),
        (
            &["fig4d", "--set", "surface.rx=far"],
            "--set surface.rx=far: surface.rx = far: expected -1000 <= rx <= 1000 m",
        ),
        (
            &["fig4d", "--set", "surface.alpha_deg=200"],
            "surface.alpha_deg = 200 is out of range: allowed 0 < alpha_deg < 180 deg",
        ),
        (
            &["fig4d", "--series", "force,forse"],
            "--series force,forse: unknown series `forse`; choose from force, tau1, tau2, w",
        ),
        (
            &["fig4d", "--series", "tau1\u{1b}[2J"],
            "--series tau1\\u{1b}[2J: unknown series `tau1\\u{1b}[2J`",
        ),
        (
            &["fig4d", "--compare", "surface.alpha_deg=90,200"],
            "--compare surface.alpha_deg=90,200: surface.alpha_deg = 200 is out of range: allowed 0 < alpha_deg < 180 deg",
        ),
        (
            &["fig4d", "--compare", "surface.alpha_deg=90,ninety"],
            "surface.alpha_deg = ninety: expected 0 < alpha_deg < 180 deg",
        ),
        (
            &["fig4d", "--compare", "surface.alpha=90,100"],
            "--compare surface.alpha=90,100: unknown key `surface.alpha`, did you mean `surface.alpha_deg`?",
        ),
        (
            &["fig4d", "--compare", "flex.method=shifting,assumed-modes"],
            "flex.method is not a number (allowed one of shifting, assumed-modes)",
        ),
        (
            &["fig4d", "--compare", "flex.modes=3"],
            "--compare flex.modes=3: 1 value; give from 2 to 8 values",
        ),
        (
            &["fig4d", "--compare", "flex.modes=0,3"],
            "flex.modes = 0 is out of range: allowed an integer from 1 to 32",
        ),
        (
            &["fig4d", "--compare", "surface.alpha_deg"],
            "--compare surface.alpha_deg: expected KEY=V1,V2,...",
        ),
        (
            &["fig4d", "--set", "arm.ei2=1e-200"],
            "arm.ei2 = 1e-200 is out of range",
        ),
    ];
    for (args, msg) in cases {
        for target in ["new.svg", "keep.svg"] {
            let mut full = vec!["plot"];
            full.extend(args.iter());
            full.extend(["--svg", target]);
            let o = flexarm(&full, d);
            assert_eq!(o.status.code(), Some(2), "{full:?}: {}", stderr(&o));
            let err = stderr(&o);
            assert_eq!(err.lines().count(), 1, "{full:?}: {err}");
            assert!(err.starts_with("flexarm: error: "), "{err}");
            assert!(err.contains(msg), "{full:?}: {err}");
            assert!(o.stdout.is_empty());
            assert_eq!(names(d), ["keep.svg"], "{full:?}");
            assert_eq!(
                std::fs::read_to_string(d.join("keep.svg")).unwrap(),
                "precious\n"
            );
        }
    }
    // the options of --svg itself
    let o = flexarm(&["plot", "fig4d"], d);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(stderr(&o).lines().count(), 1);
    assert!(
        stderr(&o).contains("--svg FILE is required"),
        "{}",
        stderr(&o)
    );
    let o = flexarm(&["plot", "fig4d", "--svg", "no/such/dir/out.svg"], d);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("--svg no/such/dir/out.svg: directory no/such/dir does not exist"),
        "{}",
        stderr(&o)
    );
    std::fs::create_dir(d.join("adir")).unwrap();
    let o = flexarm(&["plot", "fig4d", "--svg", "adir"], d);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("--svg adir: is a directory"),
        "{}",
        stderr(&o)
    );
    // a link is never written through, nor replaced
    std::os::unix::fs::symlink(d.join("keep.svg"), d.join("link.svg")).unwrap();
    let o = flexarm(&["plot", "fig4d", "--svg", "link.svg"], d);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("is a symbolic link"), "{}", stderr(&o));
    assert_eq!(
        std::fs::read_to_string(d.join("keep.svg")).unwrap(),
        "precious\n"
    );
    assert_eq!(names(d), ["adir", "keep.svg", "link.svg"]);
}

/// A write that fails after its temporary file was made (the rename to a
/// name too long for the file system) leaves nothing behind.
#[test]
fn a_failed_write_leaves_no_temporary_file() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let long = format!("{}.svg", "x".repeat(300));
    let o = flexarm(&["plot", "fig4d", "--series", "force", "--svg", &long], d);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert_eq!(stderr(&o).lines().count(), 1);
    assert!(stderr(&o).contains("--svg xxx"), "{}", stderr(&o));
    assert!(names(d).is_empty(), "{:?}", names(d));
}

/// The README's figure is what the command draws now.
#[test]
fn docs_fig4d_svg_is_the_figure_of_fig4d() {
    let dir = tempfile::tempdir().unwrap();
    let o = flexarm(&["plot", "fig4d", "--svg", "-"], dir.path());
    assert!(o.status.success(), "{}", stderr(&o));
    let now = String::from_utf8_lossy(&o.stdout).into_owned();
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/fig4d.svg"))
        .expect("docs/fig4d.svg");
    let svg = parse(&doc);
    assert_eq!(svg.curves_per_panel(), [1, 2, 2, 2]);
    assert!(
        doc == now,
        "docs/fig4d.svg is not what `flexarm plot fig4d` draws now: run \
         `cargo run --release -- plot fig4d --svg docs/fig4d.svg` and look at it"
    );
}

#[test]
fn help_names_the_command_and_its_options() {
    let dir = tempfile::tempdir().unwrap();
    let o = flexarm(&["--help"], dir.path());
    let help = String::from_utf8_lossy(&o.stdout);
    assert!(help.contains("flexarm plot fig4d --svg"), "{help}");
    let o = flexarm(&["plot", "--help"], dir.path());
    let help = String::from_utf8_lossy(&o.stdout);
    for word in ["--svg", "--series", "--compare", "--set", "PRESET"] {
        assert!(help.contains(word), "plot --help lacks {word}");
    }
    // the choices of --series are the figure module's
    for p in figure::Plot::ALL {
        assert!(help.contains(p.name()), "{}", p.name());
    }
}
