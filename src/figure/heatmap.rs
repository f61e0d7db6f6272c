//! A sweep of two parameters as a heat map (SVG): one cell per case, shaded
//! by a summary figure from light (low) to dark (high) so that it reads in
//! grey too, the cases where the tip leaves the surface crossed out, and the
//! best case among those that keep contact (the lowest figure, or the
//! highest where higher is better: [`crate::sweep::Sense`]) ringed; the
//! line under the title says which, and the grid's resolution.

use super::svg::{font, GRID, MUTED, TEXT};
use crate::format::short;
use crate::format::sig3;
use crate::params;
use crate::sweep::{best_case, Case, Objective, Sweep};
use plotters::prelude::*;
use plotters::style::FontStyle;

/// One cell of the map.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cell {
    /// Its value of the first axis (x) and of the second (y).
    pub at: (f64, f64),
    /// The summary figure shown (None: the case could not be computed).
    pub value: Option<f64>,
    /// True when the tip leaves the surface in this case.
    pub separates: bool,
}

/// A heat map of one summary figure over a two-parameter sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct HeatMap {
    /// The title.
    pub title: String,
    /// Axis labels with units: x (the sweep's first key), y (its second).
    pub x_label: String,
    /// The y axis' label.
    pub y_label: String,
    /// The grid values of x and of y.
    pub xs: Vec<f64>,
    /// The grid values of y.
    pub ys: Vec<f64>,
    /// The figure shown, with its unit, e.g. `peak_tau1_flex [N·m]`.
    pub quantity: String,
    /// Every cell, in the sweep's grid order (x slowest).
    pub cells: Vec<Cell>,
    /// The index of the best case, if any keeps contact.
    pub best: Option<usize>,
    /// The best case in words, e.g. `best: rx 1.49 m, alpha_deg 119 deg: 115 N·m`.
    pub best_text: String,
    /// The line under the title: what shades the map, which way it is
    /// better and the grid's resolution, e.g. `shaded by peak F_n [N]
    /// (lower is lighter); lower is better; 41 × 31 grid (rx × alpha): a
    /// finer grid may move the best case`.
    pub subtitle: String,
}

/// A summary figure (a sweep's objective column) as people name it:
/// `peak F_n`, `peak τ1 (flex)`, `min gap`, …; the key itself where it has
/// no name.
pub fn figure_name(column: &str) -> String {
    if let Some(o) = column
        .strip_prefix("peak_")
        .and_then(crate::engine::outputs::output)
    {
        return format!("peak {}", o.label);
    }
    match column {
        "first_separation_t" => "first separation",
        "separated_time" => "time separated",
        "min_gap" => "min gap",
        "max_w_over_l2" => "max|W|/l2",
        other => other,
    }
    .to_string()
}

/// An axis label from a sweep key: the field's label and unit.
fn axis_label(key: &str, unit: &str) -> String {
    let name = params::field(key).map_or(key, |f| f.label);
    if unit.is_empty() {
        format!("{name} ({key})")
    } else {
        format!("{name} ({key}) [{unit}]")
    }
}

impl HeatMap {
    /// The map of `objective` over `sweep` (two axes) and its `cases`; None
    /// for a sweep of one axis.
    pub fn of(sweep: &Sweep, cases: &[Case], objective: &Objective, title: &str) -> Option<Self> {
        let [x, y] = &sweep.axes[..] else {
            return None;
        };
        let cells = cases
            .iter()
            .map(|c| {
                let s = c.result.as_ref().ok();
                Cell {
                    at: (c.values[0], c.values[1]),
                    value: s.and_then(|s| s.value(&objective.column)),
                    separates: s.is_some_and(|s| !s.keeps_contact()),
                }
            })
            .collect();
        let sense = objective.sense();
        let short_key = |k: &str| k.rsplit('.').next().unwrap_or(k).to_string();
        let quantity = format!("{} [{}]", figure_name(&objective.column), objective.unit);
        let subtitle = format!(
            "shaded by {quantity} (lower is lighter); {}; {} × {} grid ({} × {}){}",
            sense.words(),
            x.values.len(),
            y.values.len(),
            short_key(x.key),
            short_key(y.key),
            if sense == crate::sweep::Sense::None {
                ""
            } else {
                ": a finer grid may move the best case"
            }
        );
        Some(HeatMap {
            title: title.to_string(),
            subtitle,
            x_label: axis_label(x.key, x.unit),
            y_label: axis_label(y.key, y.unit),
            xs: x.values.clone(),
            ys: y.values.clone(),
            quantity,
            best_text: match best_case(cases, objective) {
                Some(b) => {
                    let at: Vec<String> = [x, y]
                        .iter()
                        .zip(&cases[b.index].values)
                        .map(|(a, &v)| {
                            let name = a.key.rsplit('.').next().unwrap_or(a.key);
                            format!("{name} {} {}", short(v), a.unit)
                        })
                        .collect();
                    format!(
                        "best: {}: {} {}",
                        at.join(", "),
                        sig3(b.value),
                        objective.unit
                    )
                }
                None if sense == crate::sweep::Sense::None => format!(
                    "no best: {} is the same in every case that keeps contact",
                    figure_name(&objective.column)
                ),
                None => "best: none keeps contact".to_string(),
            },
            cells,
            best: best_case(cases, objective).map(|b| b.index),
        })
    }

    /// The smallest and largest value shaded (of the cases that keep
    /// contact; of all where none does).
    pub fn range(&self) -> [f64; 2] {
        let kept = self.cells.iter().any(|c| !c.separates && c.value.is_some());
        let values = self
            .cells
            .iter()
            .filter(|c| !kept || !c.separates)
            .filter_map(|c| c.value);
        let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
        if lo.is_finite() && hi > lo {
            [lo, hi]
        } else if lo.is_finite() {
            [lo - 0.5, lo + 0.5]
        } else {
            [0.0, 1.0]
        }
    }
}

/// Light to dark: yellow, green, teal, blue, navy (lightness falls
/// steadily, so the order survives printing in grey).
const STOPS: [(u8, u8, u8); 5] = [
    (0xFF, 0xFF, 0xCC),
    (0xA1, 0xDA, 0xB4),
    (0x41, 0xB6, 0xC4),
    (0x2C, 0x7F, 0xB8),
    (0x25, 0x34, 0x94),
];

/// The colour of `u` in [0, 1] on the scale.
pub fn shade(u: f64) -> RGBColor {
    let u = u.clamp(0.0, 1.0) * (STOPS.len() - 1) as f64;
    let i = (u.floor() as usize).min(STOPS.len() - 2);
    let f = u - i as f64;
    let mix = |a: u8, b: u8| (f64::from(a) + f * (f64::from(b) - f64::from(a))).round() as u8;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// Page size, px.
const WIDTH: u32 = 1000;
const HEIGHT: u32 = 720;
/// Room right of the map for the colour bar and the key, px.
const KEY_WIDTH: u32 = 230;

/// Half a grid step of `values` (the cell's half width), or 0.5.
fn half_step(values: &[f64]) -> f64 {
    match values {
        [a, b, ..] => 0.5 * (b - a).abs(),
        _ => 0.5,
    }
}

/// The map as SVG text.
pub fn render(map: &HeatMap) -> Result<String, super::svg::DrawError> {
    let mut out = String::new();
    draw(map, &mut out).map_err(|e| super::svg::DrawError::of("the heat map", e))?;
    Ok(out)
}

fn draw(map: &HeatMap, out: &mut String) -> Result<(), DrawingAreaErrorKind<std::io::Error>> {
    let root = SVGBackend::with_string(out, (WIDTH, HEIGHT)).into_drawing_area();
    root.fill(&WHITE)?;
    root.draw(&Text::new(
        map.title.as_str(),
        (16, 14),
        font(20.0, FontStyle::Bold).color(&TEXT),
    ))?;
    root.draw(&Text::new(
        map.subtitle.as_str(),
        (16, 44),
        font(14.0, FontStyle::Normal).color(&MUTED),
    ))?;
    let (left, key) = root.split_horizontally(WIDTH - KEY_WIDTH);
    let area = left.margin(70, 10, 10, 20);
    let (hx, hy) = (half_step(&map.xs), half_step(&map.ys));
    let span = |v: &[f64], h: f64| {
        let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        (lo - h)..(hi + h)
    };
    let mut chart = ChartBuilder::on(&area)
        .x_label_area_size(50)
        .y_label_area_size(80)
        .build_cartesian_2d(span(&map.xs, hx), span(&map.ys, hy))?;
    chart
        .configure_mesh()
        .disable_mesh()
        .axis_style(TEXT.stroke_width(1))
        .x_desc(map.x_label.as_str())
        .y_desc(map.y_label.as_str())
        .x_label_formatter(&|v| short(*v))
        .y_label_formatter(&|v| short(*v))
        .label_style(font(14.0, FontStyle::Normal).color(&TEXT))
        .axis_desc_style(font(16.0, FontStyle::Normal).color(&TEXT))
        .draw()?;
    let [lo, hi] = map.range();
    for c in &map.cells {
        let (x, y) = c.at;
        let corners = [(x - hx, y - hy), (x + hx, y + hy)];
        let fill = match (c.value, c.separates) {
            (Some(v), false) => shade((v - lo) / (hi - lo)),
            _ => WHITE,
        };
        chart.draw_series(std::iter::once(Rectangle::new(corners, fill.filled())))?;
        chart.draw_series(std::iter::once(Rectangle::new(
            corners,
            GRID.stroke_width(1),
        )))?;
        if c.separates {
            let (a, b) = (0.7 * hx, 0.7 * hy);
            for line in [
                [(x - a, y - b), (x + a, y + b)],
                [(x - a, y + b), (x + a, y - b)],
            ] {
                chart.draw_series(std::iter::once(PathElement::new(
                    line.to_vec(),
                    MUTED.stroke_width(1),
                )))?;
            }
        }
    }
    if let Some(c) = map.best.and_then(|i| map.cells.get(i)) {
        let at = chart.backend_coord(&c.at);
        root.draw(&Circle::new(at, 9, BLACK.stroke_width(3)))?;
        root.draw(&Circle::new(at, 9, WHITE.stroke_width(1)))?;
    }
    // the key: the colour bar with its values, then the marks
    let key = key.margin(80, 20, 10, 10);
    let bar_h = 300;
    let steps = 60;
    for k in 0..steps {
        let u = 1.0 - k as f64 / steps as f64;
        let y0 = k * bar_h / steps;
        key.draw(&Rectangle::new(
            [(0, y0), (28, y0 + bar_h / steps + 1)],
            shade(u).filled(),
        ))?;
    }
    key.draw(&Rectangle::new([(0, 0), (28, bar_h)], TEXT.stroke_width(1)))?;
    for k in 0..=4 {
        let u = f64::from(k) / 4.0;
        let y = bar_h - (u * f64::from(bar_h)).round() as i32;
        key.draw(&Text::new(
            sig3(lo + u * (hi - lo)),
            (36, y - 8),
            font(14.0, FontStyle::Normal).color(&TEXT),
        ))?;
    }
    key.draw(&Text::new(
        map.quantity.as_str(),
        (0, bar_h + 14),
        font(14.0, FontStyle::Normal).color(&TEXT),
    ))?;
    let marks_y = bar_h + 54;
    key.draw(&Rectangle::new(
        [(0, marks_y), (28, marks_y + 20)],
        GRID.stroke_width(1),
    ))?;
    for line in [
        [(4, marks_y + 3), (24, marks_y + 17)],
        [(4, marks_y + 17), (24, marks_y + 3)],
    ] {
        key.draw(&PathElement::new(line.to_vec(), MUTED.stroke_width(1)))?;
    }
    key.draw(&Text::new(
        "tip leaves the surface",
        (36, marks_y + 2),
        font(14.0, FontStyle::Normal).color(&TEXT),
    ))?;
    if map.best.is_some() {
        key.draw(&Circle::new((14, marks_y + 44), 9, BLACK.stroke_width(3)))?;
    }
    let lines = super::svg::wrap(&map.best_text, 24);
    for (k, line) in lines.iter().enumerate() {
        key.draw(&Text::new(
            line.as_str(),
            (36, marks_y + 36 + 18 * k as i32),
            font(14.0, FontStyle::Normal).color(&TEXT),
        ))?;
    }
    root.present()?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_scale_runs_light_to_dark() {
        let lightness =
            |c: RGBColor| 0.3 * f64::from(c.0) + 0.59 * f64::from(c.1) + 0.11 * f64::from(c.2);
        let l: Vec<f64> = (0..=20)
            .map(|k| lightness(shade(f64::from(k) / 20.0)))
            .collect();
        assert!(l.windows(2).all(|w| w[1] < w[0]), "{l:?}");
        assert_eq!(shade(-1.0), shade(0.0));
        assert_eq!(shade(2.0), shade(1.0));
    }
}
