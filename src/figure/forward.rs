//! The forward check as an SVG figure (`x` in the workbench's forward
//! view): on top the tip paths in the plane of the arm (m, equal scales) —
//! the commanded path, the simulated path of each torque set, the arm at
//! the time cursor and the surface line; under it the tip error of each set
//! against time (mm) with the time cursor. Each plot has its legend in a
//! column of its own on the right, with each set's figures.
//!
//! [`ForwardFigure::of`] builds what is drawn (testable without drawing);
//! [`render`] draws it with plotters' SVG backend.

use super::svg::{draw_mesh, font, marker, plot_on, Failed, MUTED, PLOT_WIDTH, TEXT, WIDTH};
use super::{decimate, y_bounds, Axis, Rgb, Style, COMPARE_STYLES};
use crate::engine::{time_span, Solution};
use crate::format::sig3;
use crate::params::Params;
use crate::simulate::{Simulation, TorqueSet};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::FontStyle;

/// Height of the tip paths' panel, px.
const PATHS_HEIGHT: u32 = 470;
/// Height of the tip error's panel, px.
const ERROR_HEIGHT: u32 = 270;
/// Room above the panels for the title and the line under it, px.
const TITLE_HEIGHT: u32 = 78;
/// Width of the legend column, px.
const LEGEND_WIDTH: u32 = 250;
/// Room left of a plot for its tick labels and axis label, px.
const Y_LABEL_AREA: u32 = 90;
/// Room under a plot for its tick labels and axis label, px.
const X_LABEL_AREA: u32 = 46;
/// Margins of a plot, px.
const MARGIN_TOP: u32 = 14;
const MARGIN_SIDE: u32 = 12;
/// Size of the legend's small text, px.
const NOTE_PX: f64 = 12.5;
/// Markers along each simulated curve.
const MARKS: usize = 9;
/// The most points of a drawn path.
const PATH_POINTS: usize = 800;

/// The arm's colour (drawn under the paths), and the surface's.
const ARM: Rgb = Rgb(0x9A, 0x9A, 0x9A);
const SURFACE: Rgb = Rgb(0xCC, 0x79, 0xA7);

/// The line under the title: what the figure is.
pub const WHAT: &str = "open loop: the computed torques fed to the arm with both joints free, \
                        hub on the root slope (docs/model.md §13)";

/// One curve of the figure.
#[derive(Debug, Clone, PartialEq)]
pub struct FigureCurve {
    /// Its name in the legend (`commanded`, `rigid`, `flex`).
    pub name: String,
    /// Colour and marker.
    pub style: Style,
    /// Its points: (x m, y m) of a path, (t s, error mm) of a tip error.
    pub points: Vec<(f64, f64)>,
    /// Where its markers go, in the same units; empty without a marker.
    pub markers: Vec<(f64, f64)>,
    /// The set's figures under its name in the legend (empty for the
    /// commanded path).
    pub figures: Vec<String>,
}

/// What the forward check's figure draws.
#[derive(Debug, Clone, PartialEq)]
pub struct ForwardFigure {
    /// First title line: the case.
    pub title: String,
    /// The tip paths: the commanded one first, then one per torque set.
    pub paths: Vec<FigureCurve>,
    /// The arm at the time cursor: the base, the elbow, then points along
    /// link 2 to the tip (its deflection to scale), m.
    pub arm: Vec<(f64, f64)>,
    /// The surface line across the paths' plot, m (None where it misses
    /// the plot).
    pub surface: Option<[(f64, f64); 2]>,
    /// The paths' axes, m, at equal scales.
    pub x: Axis,
    /// The paths' vertical axis, m.
    pub y: Axis,
    /// The tip error of each torque set, mm against s.
    pub errors: Vec<FigureCurve>,
    /// The time axis, s.
    pub time: Axis,
    /// The tip error's axis, mm.
    pub error_axis: Axis,
    /// The time cursor, s.
    pub cursor_t: f64,
    /// What the tip error's plot and its figures cover, in the legend.
    pub window_note: String,
}

/// The legend's line on the windows: the figures' (the motion `[0, T]`)
/// and, where it differs, the plot's (`span`, s).
fn window_note(span: [f64; 2], duration: f64) -> String {
    let motion = (span[0] - 0.0).abs() < 1e-9 && (span[1] - duration).abs() < 1e-9;
    if motion {
        format!(
            "plot and figures over the motion [0, T], T = {} s",
            sig3(duration)
        )
    } else {
        format!(
            "figures over the motion [0, T], T = {} s; plotted over {} … {} s",
            sig3(duration),
            sig3(span[0]),
            sig3(span[1])
        )
    }
}

/// The figure style of a torque set: orange triangles for the rigid
/// torques, blue squares for the flexible ones (the commanded path is a
/// plain black line).
pub fn set_style(set: TorqueSet) -> Style {
    match set {
        TorqueSet::Rigid => COMPARE_STYLES[1],
        TorqueSet::Flexible => COMPARE_STYLES[2],
        TorqueSet::Exact => COMPARE_STYLES[3],
    }
}

/// The commanded path's style.
const COMMANDED: Style = Style {
    colour: Rgb(0x00, 0x00, 0x00),
    marker: None,
};

/// `n` indices evenly spread over `len` samples, shifted by `shift` (0..1)
/// of a spacing (none of no samples).
fn spread(len: usize, n: usize, shift: f64) -> impl Iterator<Item = usize> {
    (0..n)
        .map(move |m| {
            (((m as f64 + shift) / n as f64 * len as f64) as usize).min(len.saturating_sub(1))
        })
        .filter(move |&i| i < len)
}

/// Every `k`-th point of a path, the last included: at most about
/// [`PATH_POINTS`].
fn thin(x: &[f64], y: &[f64]) -> Vec<(f64, f64)> {
    let n = x.len().min(y.len());
    let step = (n / PATH_POINTS).max(1);
    let mut out: Vec<(f64, f64)> = (0..n).step_by(step).map(|i| (x[i], y[i])).collect();
    if n > 0 && !(n - 1).is_multiple_of(step) {
        out.push((x[n - 1], y[n - 1]));
    }
    out.retain(|(a, b)| a.is_finite() && b.is_finite());
    out
}

/// The part of the line through `p` along `u` inside `[x0, x1] × [y0, y1]`.
fn clip_line(p: (f64, f64), u: (f64, f64), x: [f64; 2], y: [f64; 2]) -> Option<[(f64, f64); 2]> {
    let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
    for (p0, d, [a, b]) in [(p.0, u.0, x), (p.1, u.1, y)] {
        if d.abs() < 1e-12 {
            if p0 < a || p0 > b {
                return None;
            }
        } else {
            let (s, t) = ((a - p0) / d, (b - p0) / d);
            lo = lo.max(s.min(t));
            hi = hi.min(s.max(t));
        }
    }
    (lo < hi).then_some([
        (p.0 + lo * u.0, p.1 + lo * u.1),
        (p.0 + hi * u.0, p.1 + hi * u.1),
    ])
}

/// Pixel size of a plot's data area in a panel `height` px high.
fn plot_pixels(height: u32) -> (f64, f64) {
    let w = WIDTH - LEGEND_WIDTH - Y_LABEL_AREA - 2 * MARGIN_SIDE;
    let h = height - MARGIN_TOP - X_LABEL_AREA;
    (f64::from(w), f64::from(h))
}

impl ForwardFigure {
    /// The figure of `sim`, the forward check of `solution` (of `params`,
    /// loaded from `origin`), with the arm drawn and the time cursor at
    /// `cursor_t` s.
    ///
    /// The tip error is plotted over the workbench's default window (the
    /// motion with a quarter of T either side, within the simulation:
    /// [`super::shown_window`]); [`ForwardFigure::of_window`] takes another.
    pub fn of(
        origin: &str,
        params: &Params,
        solution: &Solution,
        sim: &Simulation,
        cursor_t: f64,
    ) -> ForwardFigure {
        let span = time_span(&sim.t).unwrap_or([0.0, 1.0]);
        let window = super::shown_window(span, params.trajectory.duration, false);
        Self::of_window(origin, params, solution, sim, cursor_t, window)
    }

    /// [`ForwardFigure::of`] with the tip error plotted over `window`, s
    /// (within the simulation's span; the workbench passes its
    /// [`crate::tui::app::App::time_span`]).
    pub fn of_window(
        origin: &str,
        params: &Params,
        solution: &Solution,
        sim: &Simulation,
        cursor_t: f64,
        window: [f64; 2],
    ) -> ForwardFigure {
        let s = &solution.series;
        let n = s.len();
        // the simulation's span (from −T_pre where the exact torques are
        // simulated), and the part of it plotted
        let whole = time_span(&sim.t).unwrap_or([0.0, 1.0]);
        let span = [window[0].max(whole[0]), window[1].min(whole[1])];
        let span = if span[1] > span[0] { span } else { whole };
        let shown = {
            let a = sim.t.partition_point(|&t| t < span[0] - 1e-9);
            let b = sim.t.partition_point(|&t| t <= span[1] + 1e-9);
            if a < b {
                a..b
            } else {
                0..sim.t.len()
            }
        };
        let duration = params.trajectory.duration;
        let i = match time_span(&s.t) {
            Some([t0, t1]) if n > 1 => {
                (((cursor_t - t0) / (t1 - t0)).clamp(0.0, 1.0) * (n - 1) as f64).round() as usize
            }
            _ => 0,
        };
        // the arm at the cursor, its deflection to scale
        let (l1, l2) = (params.arm.l1, params.arm.l2);
        let mut arm = vec![(0.0, 0.0)];
        if let (Some(&th1), Some(&th2)) = (s.theta1.get(i), s.theta2.get(i)) {
            let elbow = (l1 * th1.cos(), l1 * th1.sin());
            arm.push(elbow);
            let (c2, s2) = (th2.cos(), th2.sin());
            for k in 0..=24 {
                let x = l2 * f64::from(k) / 24.0;
                let w = solution.deflection_at(i, x);
                arm.push((elbow.0 + x * c2 - w * s2, elbow.1 + x * s2 + w * c2));
            }
        }
        let figures = |r: &crate::simulate::Run| {
            vec![
                "over the motion [0, T]:".to_string(),
                format!("tip error: RMS {} mm", sig3(r.tip.rms * 1e3)),
                format!(
                    "max {} mm, at T {} mm",
                    sig3(r.tip.max * 1e3),
                    sig3(r.tip.end * 1e3)
                ),
                format!("chord error max {} rad", sig3(r.chord.max)),
            ]
        };
        let count = sim.runs.len() as f64;
        let mut paths = vec![FigureCurve {
            name: "commanded".to_string(),
            style: COMMANDED,
            points: thin(&sim.tip_x, &sim.tip_y),
            markers: Vec::new(),
            figures: Vec::new(),
        }];
        let mut errors = Vec::new();
        for (k, r) in sim.runs.iter().enumerate() {
            let style = set_style(r.set);
            let shift = (k as f64 + 1.0) / (count + 1.0);
            let len = r.tip_x.len().min(r.tip_y.len());
            paths.push(FigureCurve {
                name: r.set.word().to_string(),
                style,
                points: thin(&r.tip_x, &r.tip_y),
                markers: spread(len, MARKS, shift)
                    .map(|j| (r.tip_x[j], r.tip_y[j]))
                    .filter(|(a, b)| a.is_finite() && b.is_finite())
                    .collect(),
                figures: figures(r),
            });
            let mm: Vec<f64> = r.tip_error.iter().map(|e| e * 1e3).collect();
            let m = mm.len().min(sim.t.len());
            let part = shown.start.min(m)..shown.end.min(m);
            let (t, mm) = (&sim.t[part.clone()], &mm[part]);
            errors.push(FigureCurve {
                name: r.set.word().to_string(),
                style,
                points: decimate(t, mm, PLOT_WIDTH as usize),
                markers: spread(t.len(), MARKS, shift)
                    .map(|j| (t[j], mm[j]))
                    .filter(|(a, b)| a.is_finite() && b.is_finite())
                    .collect(),
                figures: Vec::new(),
            });
        }
        // the paths' extents with the arm and the base, at equal scales
        let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for &(x, y) in paths.iter().flat_map(|c| c.points.iter()).chain(&arm) {
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
        let pad = 0.06 * (x1 - x0).max(y1 - y0).max(1e-3);
        let (mut x0, mut x1, mut y0, mut y1) = (x0 - pad, x1 + pad, y0 - pad, y1 + pad);
        let (pw, ph) = plot_pixels(PATHS_HEIGHT);
        let scale = (pw / (x1 - x0)).min(ph / (y1 - y0));
        let (grow_x, grow_y) = (pw / scale - (x1 - x0), ph / scale - (y1 - y0));
        x0 -= grow_x / 2.0;
        x1 += grow_x / 2.0;
        y0 -= grow_y / 2.0;
        y1 += grow_y / 2.0;
        let alpha = params.surface.alpha_deg.to_radians();
        let u = if params.surface.alpha_deg == 90.0 {
            (0.0, 1.0)
        } else {
            (alpha.cos(), alpha.sin())
        };
        let surface = clip_line((params.surface.rx, 0.0), u, [x0, x1], [y0, y1]);
        let values: Vec<Vec<f64>> = errors
            .iter()
            .map(|c| c.points.iter().map(|p| p.1).collect())
            .collect();
        let error_range = y_bounds(values.iter().map(Vec::as_slice), true);
        let name = match (params.name.is_empty(), origin == params.name) {
            (true, _) | (false, true) => origin.to_string(),
            (false, false) => format!("{} ({origin})", params.name),
        };
        ForwardFigure {
            title: format!("{name}: forward check of the computed torques"),
            paths,
            arm,
            surface,
            x: Axis::new([x0, x1], 8),
            y: Axis::new([y0, y1], 6),
            errors,
            time: Axis::new(span, 8),
            error_axis: Axis::new(error_range, 5),
            cursor_t: cursor_t.clamp(span[0], span[1]),
            window_note: window_note(span, duration),
        }
    }
}

/// The SVG text of `fig`, or why plotters could not draw it.
pub fn render(fig: &ForwardFigure) -> Result<String, super::svg::DrawError> {
    let mut out = String::new();
    draw(fig, &mut out).map_err(|e| super::svg::DrawError::of("the forward check", e))?;
    Ok(out)
}

fn draw(fig: &ForwardFigure, out: &mut String) -> Result<(), Failed> {
    let height = TITLE_HEIGHT + PATHS_HEIGHT + ERROR_HEIGHT + 8;
    let root = SVGBackend::with_string(out, (WIDTH, height)).into_drawing_area();
    root.fill(&WHITE)?;
    root.draw(&Text::new(
        fig.title.as_str(),
        (16, 14),
        font(20.0, FontStyle::Bold).color(&TEXT),
    ))?;
    root.draw(&Text::new(
        WHAT,
        (16, 44),
        font(14.0, FontStyle::Normal).color(&MUTED),
    ))?;
    let top = TITLE_HEIGHT as i32;
    draw_paths(&root, fig, top)?;
    draw_errors(&root, fig, top + PATHS_HEIGHT as i32)?;
    root.present()?;
    Ok(())
}

fn rgb(c: Rgb) -> RGBColor {
    RGBColor(c.0, c.1, c.2)
}

/// The plot area of a panel at `top` px, `height` px high.
fn panel_area<'a>(
    root: &DrawingArea<SVGBackend<'a>, Shift>,
    top: i32,
    height: u32,
) -> DrawingArea<SVGBackend<'a>, Shift> {
    root.clone()
        .shrink((0, top), (WIDTH - LEGEND_WIDTH, height))
}

fn draw_paths(
    root: &DrawingArea<SVGBackend<'_>, Shift>,
    fig: &ForwardFigure,
    top: i32,
) -> Result<(), Failed> {
    let area = panel_area(root, top, PATHS_HEIGHT);
    let mut chart = plot_on(&area, &fig.x, &fig.y, (MARGIN_SIDE, MARGIN_SIDE))?;
    draw_mesh(&mut chart, (&fig.x, "Tip x [m]"), (&fig.y, "Tip y [m]"))?;
    if let Some(line) = fig.surface {
        chart.draw_series(std::iter::once(PathElement::new(
            line.to_vec(),
            rgb(SURFACE).stroke_width(2),
        )))?;
    }
    if fig.arm.len() > 1 {
        chart.draw_series(std::iter::once(PathElement::new(
            fig.arm.clone(),
            rgb(ARM).stroke_width(4),
        )))?;
    }
    // the simulated paths wide, the commanded one thin over them: where
    // they coincide it is still seen
    for c in fig.paths.iter().skip(1).chain(fig.paths.first()) {
        let width = if c.style.marker.is_some() { 3 } else { 1 };
        chart.draw_series(LineSeries::new(
            c.points.iter().copied(),
            rgb(c.style.colour).stroke_width(width),
        ))?;
    }
    for c in &fig.paths {
        if let Some(m) = c.style.marker {
            for p in &c.markers {
                marker(root, chart.backend_coord(p), m, rgb(c.style.colour))?;
            }
        }
    }
    let [x0, x1] = fig.x.range;
    let [y0, y1] = fig.y.range;
    chart.draw_series(std::iter::once(Rectangle::new(
        [(x0, y0), (x1, y1)],
        TEXT.stroke_width(1),
    )))?;
    let mut legend = Legend::at(root, top + MARGIN_TOP as i32);
    for c in &fig.paths {
        legend.curve(&c.name, c.style)?;
        for f in &c.figures {
            legend.note(f, 30)?;
        }
    }
    legend.swatch("surface", SURFACE, 2)?;
    legend.swatch(&format!("the arm at t = {} s", sig3(fig.cursor_t)), ARM, 4)?;
    Ok(())
}

fn draw_errors(
    root: &DrawingArea<SVGBackend<'_>, Shift>,
    fig: &ForwardFigure,
    top: i32,
) -> Result<(), Failed> {
    let area = panel_area(root, top, ERROR_HEIGHT);
    let mut chart = plot_on(
        &area,
        &fig.time,
        &fig.error_axis,
        (MARGIN_SIDE, MARGIN_SIDE),
    )?;
    draw_mesh(
        &mut chart,
        (&fig.time, super::svg::TIME_LABEL),
        (&fig.error_axis, "Tip error [mm]"),
    )?;
    let [t0, t1] = fig.time.range;
    let [e0, e1] = fig.error_axis.range;
    // the time cursor, dashed, under the curves
    let dash = (e1 - e0) / 40.0;
    let mut e = e0;
    while e < e1 {
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(fig.cursor_t, e), (fig.cursor_t, (e + dash).min(e1))],
            MUTED.stroke_width(1),
        )))?;
        e += 2.0 * dash;
    }
    for c in &fig.errors {
        chart.draw_series(LineSeries::new(
            c.points.iter().copied(),
            rgb(c.style.colour).stroke_width(2),
        ))?;
    }
    for c in &fig.errors {
        if let Some(m) = c.style.marker {
            for p in &c.markers {
                marker(root, chart.backend_coord(p), m, rgb(c.style.colour))?;
            }
        }
    }
    chart.draw_series(std::iter::once(Rectangle::new(
        [(t0, e0), (t1, e1)],
        TEXT.stroke_width(1),
    )))?;
    let mut legend = Legend::at(root, top + MARGIN_TOP as i32);
    for c in &fig.errors {
        legend.curve(&c.name, c.style)?;
    }
    legend.note("distance of the simulated tip from the commanded one", 6)?;
    legend.note(&fig.window_note, 6)?;
    legend.note(
        &format!("dashed: the time cursor, t = {} s", sig3(fig.cursor_t)),
        6,
    )?;
    Ok(())
}

/// A legend column right of a plot, filled row by row.
struct Legend<'a, 'b> {
    root: &'a DrawingArea<SVGBackend<'b>, Shift>,
    x: i32,
    y: i32,
}

impl<'a, 'b> Legend<'a, 'b> {
    fn at(root: &'a DrawingArea<SVGBackend<'b>, Shift>, y: i32) -> Self {
        Legend {
            root,
            x: (WIDTH - LEGEND_WIDTH) as i32,
            y,
        }
    }

    /// A curve's sample (its line and marker) and name.
    fn curve(&mut self, name: &str, style: Style) -> Result<(), Failed> {
        let mid = self.y + 9;
        let col = rgb(style.colour);
        self.root.draw(&PathElement::new(
            vec![(self.x + 6, mid), (self.x + 44, mid)],
            col.stroke_width(2),
        ))?;
        if let Some(m) = style.marker {
            marker(self.root, (self.x + 25, mid), m, col)?;
        }
        self.text(name, 54, 14.5, TEXT)?;
        self.y += 22;
        Ok(())
    }

    /// A line of `colour` `width` px wide and its name.
    fn swatch(&mut self, name: &str, colour: Rgb, width: u32) -> Result<(), Failed> {
        let mid = self.y + 9;
        self.root.draw(&PathElement::new(
            vec![(self.x + 6, mid), (self.x + 44, mid)],
            rgb(colour).stroke_width(width),
        ))?;
        self.text(name, 54, 14.5, TEXT)?;
        self.y += 22;
        Ok(())
    }

    /// Small text under the rows, `indent` px in, wrapped to the column.
    fn note(&mut self, text: &str, indent: i32) -> Result<(), Failed> {
        let room = (LEGEND_WIDTH as i32 - indent).max(40);
        let chars = (f64::from(room) / (NOTE_PX * 0.6)) as usize;
        for line in super::svg::wrap(text, chars) {
            self.text(&line, indent, NOTE_PX, MUTED)?;
            self.y += 15;
        }
        self.y += 3;
        Ok(())
    }

    fn text(&self, text: &str, indent: i32, px: f64, colour: RGBColor) -> Result<(), Failed> {
        self.root.draw(&Text::new(
            text.to_string(),
            (self.x + indent, self.y + 1),
            font(px, FontStyle::Normal).color(&colour),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sets_differ_in_colour_and_marker_and_neither_is_the_commanded_line() {
        let (r, f) = (set_style(TorqueSet::Rigid), set_style(TorqueSet::Flexible));
        assert_ne!(r.colour, f.colour);
        assert_ne!(r.marker, f.marker);
        assert!(r.marker.is_some() && f.marker.is_some());
        assert_eq!(COMMANDED.marker, None);
        assert_ne!(r.colour, COMMANDED.colour);
        assert!(matches!(r.marker, Some(crate::figure::Marker::Triangle)));
    }

    #[test]
    fn a_line_is_clipped_to_the_box() {
        let seg = clip_line((1.0, 0.0), (0.0, 1.0), [0.0, 2.0], [-1.0, 3.0]).unwrap();
        assert_eq!(seg, [(1.0, -1.0), (1.0, 3.0)]);
        assert!(clip_line((5.0, 0.0), (0.0, 1.0), [0.0, 2.0], [-1.0, 3.0]).is_none());
        let [a, b] = clip_line((1.0, 0.0), (0.6, 0.8), [0.0, 2.0], [0.0, 1.0]).unwrap();
        assert!((a.0 - 1.0).abs() < 1e-12 && a.1.abs() < 1e-12);
        assert!(
            (b.1 - 1.0).abs() < 1e-12 && (b.0 - 1.75).abs() < 1e-12,
            "{b:?}"
        );
    }
}
