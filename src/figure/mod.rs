//! Figures of solved runs (`flexarm plot`): which panels, curves, shaded
//! bands, axes and notes a figure has, built from [`Solution`]s, the output
//! table ([`OUTPUTS`](crate::engine::OUTPUTS), through [`Plot`]) and the field
//! table ([`FIELDS`](crate::params::FIELDS)). Nothing here draws: [`svg`]
//! draws a [`Figure`] with plotters, so the model can be tested without it.
//!
//! One panel per [`Plot`], stacked, sharing the time axis over the cases'
//! series: `[0, t_end]`, or from −T_pre with the exact inverse, whose
//! torques start before the motion and settle after it.
//! A figure of one case overlays every series of a panel (τ1 rigid and
//! flexible, …); a figure comparing cases that differ in one parameter draws
//! only [`Plot::compared`] of each panel, once per case, all cases on the
//! same axes. Where the tip is off the surface ([`separations_over`]) the
//! panel is shaded grey; before and after the motion ([`beyond_motion`]) in
//! [`WINDOW_COLOUR`], with a legend entry of its own.

pub mod forward;
pub mod heatmap;
pub mod svg;

pub use crate::engine::outputs::Plot;
use crate::engine::{beyond_motion, separations_over, time_span, Output, Solution};
use crate::params::{self, Field, Kind, Params, Value};
use crate::report;

/// The most cases one figure compares: beyond this, colours and markers
/// could no longer be told apart.
pub const MAX_CASES: usize = 8;

/// Markers per curve (where a curve has markers).
pub const MARKERS_PER_CURVE: usize = 9;

/// Parameters named in a figure's title, by key (with their units from the
/// field table).
pub const TITLE_KEYS: [&str; 6] = [
    "surface.rx",
    "surface.alpha_deg",
    "arm.tip_mass",
    "arm.ei2",
    "flex.modes",
    "flex.method",
];

/// An sRGB colour.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rgb(pub u8, pub u8, pub u8);

impl Rgb {
    /// `#rrggbb`, as SVG writes it.
    pub fn hex(self) -> String {
        format!("#{:02X}{:02X}{:02X}", self.0, self.1, self.2)
    }
}

/// The shape drawn at intervals along a curve, so that curves are told
/// apart without colour (in greyscale print).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Marker {
    /// Filled disc.
    Circle,
    /// Filled triangle, point up.
    Triangle,
    /// Filled square.
    Square,
    /// Filled diamond.
    Diamond,
    /// Ring.
    OpenCircle,
    /// Triangle outline.
    OpenTriangle,
    /// Square outline.
    OpenSquare,
    /// Diamond outline.
    OpenDiamond,
}

/// How a curve is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Style {
    /// Line (and marker) colour.
    pub colour: Rgb,
    /// The marker set along the line, if any.
    pub marker: Option<Marker>,
}

/// The curves of a one-case figure, in a panel's series order: a plain
/// line, then one with markers.
pub const SINGLE_STYLES: [Style; 2] = [
    Style {
        colour: Rgb(0x00, 0x72, 0xB2),
        marker: None,
    },
    Style {
        colour: Rgb(0xD5, 0x5E, 0x00),
        marker: Some(Marker::Triangle),
    },
];

/// The cases of a comparison, in order: colours of the Okabe–Ito palette
/// (yellow left out: too pale on white) and grey, each with its own marker,
/// so that every case reads in greyscale too.
pub const COMPARE_STYLES: [Style; MAX_CASES] = [
    Style {
        colour: Rgb(0x00, 0x00, 0x00),
        marker: Some(Marker::Circle),
    },
    Style {
        colour: Rgb(0xD5, 0x5E, 0x00),
        marker: Some(Marker::Triangle),
    },
    Style {
        colour: Rgb(0x00, 0x72, 0xB2),
        marker: Some(Marker::Square),
    },
    Style {
        colour: Rgb(0x00, 0x9E, 0x73),
        marker: Some(Marker::Diamond),
    },
    Style {
        colour: Rgb(0xCC, 0x79, 0xA7),
        marker: Some(Marker::OpenCircle),
    },
    Style {
        colour: Rgb(0xE6, 0x9F, 0x00),
        marker: Some(Marker::OpenTriangle),
    },
    Style {
        colour: Rgb(0x56, 0xB4, 0xE9),
        marker: Some(Marker::OpenSquare),
    },
    Style {
        colour: Rgb(0x7F, 0x7F, 0x7F),
        marker: Some(Marker::OpenDiamond),
    },
];

/// The colour of the separation bands (drawn at [`Band::opacity`] on white).
pub const BAND_COLOUR: Rgb = Rgb(0x80, 0x80, 0x80);

/// Opacity of a one-case figure's separation bands: light grey on white.
pub const BAND_OPACITY: f64 = 0.3;

/// Opacity of each case's bands in a comparison: where more cases are
/// separated at once, the shade is darker.
pub const COMPARE_BAND_OPACITY: f64 = 0.2;

/// The legend entry of the separation bands.
pub const SEPARATED: &str = "separated";

/// What the shades of a comparison's bands mean.
pub const COMPARE_BAND_HINT: &str = "one shade per case: darker where more cases separate";

/// The colour of the stretches before and after the motion (the exact
/// inverse's pre-actuation and settling), drawn at [`Band::opacity`]: a
/// light blue, apart from the separation's grey.
pub const WINDOW_COLOUR: Rgb = Rgb(0x56, 0xB4, 0xE9);

/// Opacity of a one-case figure's bands before and after the motion.
pub const WINDOW_OPACITY: f64 = 0.25;

/// The legend entry of the stretches before and after the motion.
pub const BEYOND_MOTION: &str = "before/after motion";

/// What they are, under their legend entry.
pub const BEYOND_MOTION_HINT: &str =
    "exact inverse: the torques act before the motion starts (t = 0) and settle after it ends (T)";

/// One solved case of a figure.
#[derive(Debug, Clone, Copy)]
pub struct Case<'a> {
    /// Where its preset came from: an embedded name or a file path.
    pub origin: &'a str,
    /// Its parameters.
    pub params: &'a Params,
    /// Its solution (finite: see [`Solution::first_non_finite`]).
    pub solution: &'a Solution,
}

/// An axis: its range, where its ticks are and how they are labelled.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// Lower and upper end, in the axis' unit.
    pub range: [f64; 2],
    /// Tick positions inside the range, ascending, evenly spaced.
    pub ticks: Vec<f64>,
    /// Decimals of the tick labels (the same for every tick).
    pub decimals: usize,
}

impl Axis {
    /// An axis over `range` with about `count` ticks at round values
    /// (1, 2, 2.5 or 5 times a power of ten apart).
    pub fn new(range: [f64; 2], count: usize) -> Axis {
        let [lo, hi] = range;
        let span = hi - lo;
        if !(span.is_finite() && span > 0.0) {
            return Axis {
                range,
                ticks: vec![lo],
                decimals: 0,
            };
        }
        let raw = span / count.max(1) as f64;
        let power = 10f64.powf(raw.log10().floor());
        let (mult, extra) = [(1.0, 0), (2.0, 0), (2.5, 1), (5.0, 0), (10.0, 0)]
            .into_iter()
            .find(|(m, _)| m * power >= raw * (1.0 - 1e-9))
            .unwrap_or((10.0, 0));
        let step = mult * power;
        let decimals = (-(step.log10().floor()) as i64 + extra).max(0) as usize;
        let first = (lo / step - 1e-9).ceil() as i64;
        let last = (hi / step + 1e-9).floor() as i64;
        let ticks = (first..=last)
            .map(|k| k as f64 * step)
            // -0 reads as 0
            .map(|v| if v.abs() < step * 1e-9 { 0.0 } else { v })
            .collect();
        Axis {
            range,
            ticks,
            decimals,
        }
    }

    /// The label of a tick at `v`: fixed decimals, a true minus sign; on an
    /// axis of numbers the crate's rule writes in scientific notation
    /// ([`crate::format::is_plain`]: its largest value or its step), every
    /// tick in scientific notation to six significant digits (`2.5e-20`).
    pub fn label(&self, v: f64) -> String {
        let step = self.ticks.windows(2).map(|w| (w[1] - w[0]).abs()).next();
        let big = self.range[0].abs().max(self.range[1].abs());
        let plain = crate::format::is_plain(big) && step.is_none_or(crate::format::is_plain);
        let text = if plain {
            format!("{:.*}", self.decimals, v)
        } else {
            // every tick of the axis in the same notation: 0, 1e-4, 2e-4
            let r: f64 = format!("{v:.5e}").parse().unwrap_or(v);
            if r == 0.0 {
                "0".to_string()
            } else {
                format!("{r:e}")
            }
        };
        match text.strip_prefix('-') {
            Some(rest) if rest.chars().any(|c| c.is_ascii_digit() && c != '0') => {
                format!("\u{2212}{rest}")
            }
            Some(rest) => rest.to_string(),
            None => text,
        }
    }
}

/// A shaded stretch of time where a case's tip is off the surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Band {
    /// Start, s.
    pub start: f64,
    /// End, s.
    pub end: f64,
    /// Opacity of [`BAND_COLOUR`] (0..1).
    pub opacity: f64,
}

/// One curve of a panel.
#[derive(Debug, Clone)]
pub struct Curve {
    /// The output series it draws (key, unit, description).
    pub output: &'static Output,
    /// Its name in the legend: the series' legend name, or in a comparison
    /// the case's value of the compared parameter with its unit.
    pub name: String,
    /// Colour and marker.
    pub style: Style,
    /// (t s, value in the panel's unit), time-ordered, at most two points
    /// per time bucket (each bucket's extremes).
    pub points: Vec<(f64, f64)>,
    /// Where its markers go (t s, value in the panel's unit); empty without
    /// a marker.
    pub markers: Vec<(f64, f64)>,
}

/// One panel: a time chart of one [`Plot`].
#[derive(Debug, Clone)]
pub struct Panel {
    /// Which chart.
    pub plot: Plot,
    /// The vertical axis' label with its unit, e.g. `Hub torque τ1 [N·m]`.
    pub axis_label: String,
    /// The unit values are drawn in (the series' SI unit, or mm for small
    /// deflections).
    pub unit: &'static str,
    /// Drawn value = SI value × `scale`.
    pub scale: f64,
    /// The vertical axis, in `unit`.
    pub y: Axis,
    /// The curves, in drawing (and legend) order.
    pub curves: Vec<Curve>,
    /// The separation bands of every case.
    pub bands: Vec<Band>,
    /// The bands' legend entry (None where no case ever separates).
    pub band_label: Option<String>,
    /// A line under it in a comparison, where the bands of the cases
    /// overlap ([`COMPARE_BAND_HINT`]).
    pub band_hint: Option<&'static str>,
    /// The stretches of every case before and after its motion, shaded in
    /// [`WINDOW_COLOUR`] (none for one-pass runs, whose series are the
    /// motion).
    pub windows: Vec<Band>,
    /// Where each case's motion starts and ends, s (drawn as thin lines
    /// where a window meets it).
    pub motion_edges: Vec<f64>,
    /// The windows' legend entry (None where there are none).
    pub window_label: Option<&'static str>,
    /// The series' key and description, for a legend that names one series
    /// for all its curves (a comparison), e.g. `tau1_flex: hub torque 1 …`.
    pub series_note: Option<String>,
    /// Remarks below the legend (validity of the flexible model).
    pub notes: Vec<String>,
}

/// A whole figure.
#[derive(Debug, Clone)]
pub struct Figure {
    /// First title line: the case, and what is compared.
    pub title: String,
    /// Second title line: the key parameters with their units.
    pub subtitle: String,
    /// For an edited case, every value that differs from its preset,
    /// `edited: surface.alpha_deg = 100 deg, …`, drawn under the subtitle
    /// over as many lines as it needs; empty for a preset as it is.
    pub edits: String,
    /// The shared time axis, s.
    pub time: Axis,
    /// The panels, top to bottom.
    pub panels: Vec<Panel>,
}

/// A parameter's value as a figure shows it: shortest decimal text of a
/// real (`90`, `1.831`), else as the field table writes it.
pub fn value_text(v: &Value) -> String {
    params::value_text(v)
}

/// `short = value unit` of field `f` in `p`, e.g. `alpha_deg = 120 deg`.
pub fn field_text(f: &Field, p: &Params) -> String {
    let unit = if f.unit.is_empty() {
        String::new()
    } else {
        format!(" {}", f.unit)
    };
    format!("{} = {}{unit}", f.short(), value_text(&f.get(p)))
}

/// True for a field `--compare` can vary: a real or an integer.
pub fn is_numeric(f: &Field) -> bool {
    matches!(
        f.kind,
        Kind::Real { .. } | Kind::OptionalReal { .. } | Kind::Int { .. }
    )
}

/// The charts named in `text`, comma-separated (`force,tau1,tau2,w`), or a
/// one-line reason naming the bad name and the choices.
pub fn parse_series(text: &str) -> Result<Vec<Plot>, String> {
    let choices = || {
        Plot::ALL
            .iter()
            .map(|p| p.name())
            .collect::<Vec<_>>()
            .join(", ")
    };
    let mut out = Vec::new();
    for name in text.split(',').map(str::trim) {
        if name.is_empty() {
            return Err(format!("an empty series name; choose from {}", choices()));
        }
        let plot = Plot::from_name(name).ok_or_else(|| {
            format!(
                "unknown series `{}`; choose from {}",
                params::shown(name),
                choices()
            )
        })?;
        if out.contains(&plot) {
            return Err(format!("series `{}` is named twice", params::shown(name)));
        }
        out.push(plot);
    }
    Ok(out)
}

/// Min and max of each of `buckets` runs of samples, in time order: enough
/// points to draw every peak at `buckets` columns of resolution (all points
/// where there are no more than twice as many).
pub fn decimate(t: &[f64], y: &[f64], buckets: usize) -> Vec<(f64, f64)> {
    let n = t.len().min(y.len());
    if n <= buckets * 2 || buckets == 0 {
        return t.iter().zip(y).map(|(a, b)| (*a, *b)).collect();
    }
    let mut out = Vec::with_capacity(buckets * 2);
    for b in 0..buckets {
        let lo = b * n / buckets;
        let hi = ((b + 1) * n / buckets).max(lo + 1).min(n);
        let (mut imin, mut imax) = (lo, lo);
        for i in lo..hi {
            if y[i] < y[imin] {
                imin = i;
            }
            if y[i] > y[imax] {
                imax = i;
            }
        }
        let (a, b2) = if imin <= imax {
            (imin, imax)
        } else {
            (imax, imin)
        };
        out.push((t[a], y[a]));
        if b2 != a {
            out.push((t[b2], y[b2]));
        }
    }
    out
}

/// Lower and upper bound over the finite values of `data`, padded by 6 %,
/// never empty; from zero (and not padded below it) when `from_zero` and the
/// values are all positive.
pub fn y_bounds<'a>(data: impl IntoIterator<Item = &'a [f64]>, from_zero: bool) -> [f64; 2] {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for v in data.into_iter().flatten().filter(|v| v.is_finite()) {
        lo = lo.min(*v);
        hi = hi.max(*v);
    }
    if !lo.is_finite() || !hi.is_finite() {
        return [-1.0, 1.0];
    }
    if from_zero {
        lo = lo.min(0.0);
        if hi <= 0.0 && lo == 0.0 {
            return [0.0, 1.0];
        }
    }
    let span = hi - lo;
    if span <= 1e-12 * hi.abs().max(lo.abs()).max(1e-300) {
        let d = if hi.abs() > 0.0 { hi.abs() * 0.1 } else { 1.0 };
        return [lo - d, hi + d];
    }
    let pad = span * 0.06;
    [
        if from_zero && lo == 0.0 {
            0.0
        } else {
            lo - pad
        },
        hi + pad,
    ]
}

/// The value of `y` at time `at` by linear interpolation of the samples
/// `(t, y)` (t ascending); the end values outside.
fn interpolate(t: &[f64], y: &[f64], at: f64) -> f64 {
    let n = t.len().min(y.len());
    if n == 0 {
        return 0.0;
    }
    let i = t[..n].partition_point(|x| *x <= at);
    if i == 0 {
        return y[0];
    }
    if i >= n {
        return y[n - 1];
    }
    let (t0, t1) = (t[i - 1], t[i]);
    let f = if t1 > t0 { (at - t0) / (t1 - t0) } else { 0.0 };
    y[i - 1] + f * (y[i] - y[i - 1])
}

/// The run's end time, s (its last sample).
fn end_time(sol: &Solution) -> f64 {
    sol.series.t.last().copied().unwrap_or(0.0)
}

/// The run's time span, s: `[0, T]`, or from −T_pre with the exact inverse.
fn span_of(sol: &Solution) -> [f64; 2] {
    time_span(&sol.series.t).unwrap_or([0.0, end_time(sol)])
}

/// The display unit and scale of a panel: deflections below 10 cm in mm.
fn display_unit(unit: &'static str, largest: f64) -> (&'static str, f64) {
    if unit == "m" && largest < 0.1 {
        ("mm", 1e3)
    } else {
        (unit, 1.0)
    }
}

/// What the validity of the flexible model says about the cases, if
/// anything worth a note (a case outside validity, the link switched off).
fn validity_notes(cases: &[Case<'_>], compared: Option<&Field>) -> Vec<String> {
    match compared {
        None => cases
            .iter()
            .filter(|c| !c.params.flex.enabled || !c.solution.summary.flex_valid)
            .map(|c| report::validity_line(c.params, &c.solution.summary))
            .collect(),
        Some(f) => {
            let off: Vec<String> = cases
                .iter()
                .filter(|c| !c.params.flex.enabled)
                .map(|c| value_text(&f.get(c.params)))
                .collect();
            let invalid: Vec<String> = cases
                .iter()
                .filter(|c| c.params.flex.enabled && !c.solution.summary.flex_valid)
                .map(|c| value_text(&f.get(c.params)))
                .collect();
            let unit = if f.unit.is_empty() {
                String::new()
            } else {
                format!(" {}", f.unit)
            };
            let mut notes = Vec::new();
            if !invalid.is_empty() {
                notes.push(format!(
                    "flexible model outside validity (max|W|/l2 > {}) at {} = {}{unit}",
                    crate::engine::VALIDITY_LIMIT,
                    f.short(),
                    invalid.join(", ")
                ));
            }
            if !off.is_empty() {
                notes.push(format!(
                    "flexible link off (W = 0) at {} = {}{unit}",
                    f.short(),
                    off.join(", ")
                ));
            }
            notes
        }
    }
}

/// The figure of `cases` (one, or several that differ in field `compared`)
/// with one panel per chart of `plots`, each curve decimated to `buckets`
/// time buckets (about the plot's width in pixels). `cases` holds at most
/// [`MAX_CASES`] (more are left out).
pub fn build(
    cases: &[Case<'_>],
    plots: &[Plot],
    compared: Option<&'static Field>,
    buckets: usize,
) -> Figure {
    let cases = &cases[..cases.len().min(MAX_CASES)];
    let t_end = cases
        .iter()
        .map(|c| end_time(c.solution))
        .fold(0.0, f64::max);
    let t_end = if t_end > 0.0 { t_end } else { 1.0 };
    // from the earliest start: before 0 with the exact inverse
    let t_start = cases
        .iter()
        .map(|c| span_of(c.solution)[0])
        .fold(0.0, f64::min);
    let span = [t_start, t_end];
    let panels = plots
        .iter()
        .map(|&plot| panel(cases, plot, compared, buckets, span))
        .collect();
    let (title, subtitle) = titles(cases, compared);
    Figure {
        title,
        subtitle,
        edits: String::new(),
        time: Axis::new(span, 8),
        panels,
    }
}

/// [`build`] for a case edited from its preset: `edits` are the fields
/// where it differs ([`Params::differences`] of the case before any
/// `compared` value). The title names it as edited (`Fig. 4d, edited
/// (fig4d*)`, without the preset's description, which describes the preset)
/// and [`Figure::edits`] lists every difference but the compared field's.
/// With no edits left this is [`build`].
pub fn build_edited(
    cases: &[Case<'_>],
    plots: &[Plot],
    compared: Option<&'static Field>,
    buckets: usize,
    edits: &[params::Difference],
) -> Figure {
    let mut fig = build(cases, plots, compared, buckets);
    let edits: Vec<params::Difference> = edits
        .iter()
        .filter(|d| compared.is_none_or(|c| c.key != d.key))
        .cloned()
        .collect();
    if let (Some(first), false) = (cases.first(), edits.is_empty()) {
        let name = params::case_name(&first.params.name, first.origin, true);
        fig.title = match compared {
            None => name,
            Some(f) => format!("{name}: {}", compared_text(cases, f)),
        };
        fig.edits = format!("edited: {}", params::differences_text(&edits));
    }
    fig
}

/// `key = v1, v2, … unit` of the compared field over `cases`.
fn compared_text(cases: &[Case<'_>], f: &Field) -> String {
    let values: Vec<String> = cases.iter().map(|c| value_text(&f.get(c.params))).collect();
    let unit = if f.unit.is_empty() {
        String::new()
    } else {
        format!(" {}", f.unit)
    };
    format!("{} = {}{unit}", f.key, values.join(", "))
}

fn titles(cases: &[Case<'_>], compared: Option<&Field>) -> (String, String) {
    let Some(first) = cases.first() else {
        return (String::new(), String::new());
    };
    let p = first.params;
    let name = match (p.name.is_empty(), first.origin == p.name) {
        (true, _) | (false, true) => first.origin.to_string(),
        (false, false) => format!("{} ({})", p.name, first.origin),
    };
    let title = match compared {
        None if p.description.is_empty() => name,
        None => format!("{name}: {}", p.description),
        Some(f) => format!("{name}: {}", compared_text(cases, f)),
    };
    let mut parts: Vec<String> = TITLE_KEYS
        .iter()
        .filter_map(|k| params::field(k))
        .filter(|f| compared.is_none_or(|c| c.key != f.key))
        .filter(|f| p.flex.enabled || !f.key.starts_with("flex."))
        // a field these parameters do not use (the method under the root model)
        .filter(|f| f.unused(p).is_none())
        .map(|f| field_text(f, p))
        .collect();
    if !p.flex.enabled {
        parts.push("flexible link off".to_string());
    } else if p.flex.hub == crate::params::HubModel::Root {
        parts.push("hub on the root slope".to_string());
        if p.flex.inverse == crate::params::Inverse::Exact {
            parts.push("exact inverse".to_string());
        }
    }
    (title, parts.join(", "))
}

fn panel(
    cases: &[Case<'_>],
    plot: Plot,
    compared: Option<&'static Field>,
    buckets: usize,
    [t_start, t_end]: [f64; 2],
) -> Panel {
    // (case, series, style, legend name)
    let mut drawn: Vec<(&Case<'_>, &'static Output, Style, String)> = Vec::new();
    match compared {
        None => {
            if let Some(case) = cases.first() {
                for (k, o) in plot.series().enumerate() {
                    let name = if o.legend.is_empty() {
                        o.label
                    } else {
                        o.legend
                    };
                    drawn.push((case, o, SINGLE_STYLES[k % 2], name.to_string()));
                }
            }
        }
        Some(f) => {
            if let Some(o) = plot.compared() {
                for (k, case) in cases.iter().enumerate() {
                    drawn.push((case, o, COMPARE_STYLES[k], field_text(f, case.params)));
                }
            }
        }
    }
    let largest = drawn
        .iter()
        .flat_map(|(c, o, _, _)| o.slice(&c.solution.series).iter())
        .filter(|v| v.is_finite())
        .fold(0.0, |m: f64, v| m.max(v.abs()));
    let (unit, scale) = display_unit(plot.unit(), largest);
    let values: Vec<Vec<f64>> = drawn
        .iter()
        .map(|(c, o, _, _)| {
            o.slice(&c.solution.series)
                .iter()
                .map(|v| v * scale)
                .collect()
        })
        .collect();
    let range = y_bounds(values.iter().map(Vec::as_slice), plot == Plot::Force);
    let curves: Vec<Curve> = drawn
        .iter()
        .zip(&values)
        .enumerate()
        .map(|(k, ((case, o, style, name), y))| {
            let s = &case.solution.series;
            let markers = match style.marker {
                None => Vec::new(),
                Some(_) => {
                    // spread along the run, each curve's set shifted so
                    // that the markers of two curves do not coincide
                    let shift = (k as f64 + 1.0) / (drawn.len() as f64 + 1.0);
                    let [start, end] = span_of(case.solution);
                    (0..MARKERS_PER_CURVE)
                        .map(|m| {
                            let t = start
                                + (m as f64 + shift) / MARKERS_PER_CURVE as f64 * (end - start);
                            (t, interpolate(&s.t, y, t))
                        })
                        .collect()
                }
            };
            Curve {
                output: o,
                name: name.clone(),
                style: *style,
                points: decimate(&s.t, y, buckets),
                markers,
            }
        })
        .collect();
    let opacity = if compared.is_some() {
        COMPARE_BAND_OPACITY
    } else {
        BAND_OPACITY
    };
    let banded: &[Case<'_>] = if compared.is_some() {
        cases
    } else {
        &cases[..cases.len().min(1)]
    };
    let bands: Vec<Band> = banded
        .iter()
        .flat_map(|c| separations_over(&c.solution.summary.contact_intervals, span_of(c.solution)))
        .map(|(start, end)| Band {
            start: start.max(t_start),
            end: end.min(t_end),
            opacity,
        })
        .collect();
    let band_label = (!bands.is_empty()).then(|| SEPARATED.to_string());
    let band_hint = (compared.is_some() && !bands.is_empty()).then_some(COMPARE_BAND_HINT);
    // before and after each case's motion [0, T]: the exact inverse's
    // pre-actuation and settling
    let window_opacity = if compared.is_some() {
        COMPARE_BAND_OPACITY
    } else {
        WINDOW_OPACITY
    };
    let mut windows = Vec::new();
    let mut motion_edges = Vec::new();
    for c in banded {
        let duration = c.params.trajectory.duration;
        let beyond = beyond_motion(span_of(c.solution), duration);
        if beyond.is_empty() {
            continue;
        }
        windows.extend(beyond.into_iter().map(|(start, end)| Band {
            start: start.max(t_start),
            end: end.min(t_end),
            opacity: window_opacity,
        }));
        for edge in [0.0, duration] {
            if !motion_edges.contains(&edge) {
                motion_edges.push(edge);
            }
        }
    }
    let window_label = (!windows.is_empty()).then_some(BEYOND_MOTION);
    let series_note = compared
        .and(plot.compared())
        .map(|o| format!("{}: {}", o.key, o.description));
    let notes = if plot == Plot::Deflection {
        validity_notes(cases, compared)
    } else {
        Vec::new()
    };
    Panel {
        plot,
        axis_label: format!("{} [{unit}]", plot.title()),
        unit,
        scale,
        y: Axis::new(range, 6),
        curves,
        bands,
        band_label,
        band_hint,
        windows,
        motion_edges,
        window_label,
        series_note,
        notes,
    }
}

/// The share of the motion's duration T shown before 0 and after T where
/// the solved series goes on beyond the motion (the exact inverse).
pub const MARGIN_OF_T: f64 = 0.25;

/// The window of `span` (s) shown for a motion lasting `duration` s: all of
/// it when `whole`, else `[−m, T + m]` with m = [`MARGIN_OF_T`]·T, within
/// `span`.
pub fn shown_window(span: [f64; 2], duration: f64, whole: bool) -> [f64; 2] {
    let [t0, t1] = span;
    if whole || duration.is_nan() || duration <= 0.0 {
        return span;
    }
    let m = MARGIN_OF_T * duration;
    let (a, b) = (t0.max(-m), t1.min(duration + m));
    if b > a {
        [a, b]
    } else {
        span
    }
}

#[cfg(test)]
#[path = "figure_tests.rs"]
mod tests;
