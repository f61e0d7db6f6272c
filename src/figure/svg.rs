//! Drawing a [`Figure`] as SVG with plotters' SVG backend (text as `<text>`
//! elements: no font files, no system libraries).
//!
//! The page is [`WIDTH`] px wide: the two title lines on top, then the
//! panels stacked, each a plot on the left and its legend in a column of its
//! own on the right ([`LEGEND_WIDTH`] px), so that no legend covers a curve.
//! In the SVG, each curve is one `<polyline>` of more than two points; grid
//! lines, axes, ticks and legend samples are two-point polylines; markers
//! are `<circle>`, `<rect>` and `<polygon>` elements; separation bands are
//! filled `<rect>`s of [`BAND_COLOUR`], the stretches before and after the
//! motion (the exact inverse's) filled `<rect>`s of [`WINDOW_COLOUR`], with
//! a thin line of it where the motion starts and ends.

use super::{
    Axis, Curve, Figure, Marker, Panel, Rgb, BAND_COLOUR, BAND_OPACITY, BEYOND_MOTION_HINT,
    WINDOW_COLOUR,
};
use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, Ranged};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::FontStyle;
use std::ops::Range;

/// The label of the shared time axis.
pub const TIME_LABEL: &str = "Time t [s]";

/// Width of the page, px.
pub const WIDTH: u32 = 1000;
/// Width of the legend column right of each plot, px.
pub const LEGEND_WIDTH: u32 = 250;
/// Lines of a title (and of the parameters under it) at most; a longer
/// one is cut.
const TITLE_LINES: usize = 2;
/// Height of a title line and of a parameter line, px.
const TITLE_LINE: i32 = 27;
const SUBTITLE_LINE: i32 = 19;
/// Space above the title and under the parameters, px.
const TITLE_PAD: i32 = 14;
/// Smallest height of a panel, px (more where its legend needs it).
pub const PANEL_HEIGHT: u32 = 240;
/// Room left of a plot for its tick labels and axis label, px.
const Y_LABEL_AREA: u32 = 90;
/// Room under a plot for its tick labels and axis label, px.
const X_LABEL_AREA: u32 = 46;
/// Space above a plot, px.
const MARGIN_TOP: u32 = 14;
/// Space left of the tick labels, px.
const MARGIN_LEFT: u32 = 6;
/// Space between a plot and its legend column, px.
const MARGIN_RIGHT: u32 = 18;
/// Space under the last panel, px.
const MARGIN_BOTTOM: u32 = 8;

/// Width of each plot's data area, px: the figure model's time buckets.
pub const PLOT_WIDTH: u32 = WIDTH - LEGEND_WIDTH - Y_LABEL_AREA - MARGIN_LEFT - MARGIN_RIGHT;

/// Font sizes, px.
const TITLE_PX: f64 = 20.0;
const SUBTITLE_PX: f64 = 14.0;
const AXIS_PX: f64 = 16.0;
const TICK_PX: f64 = 14.0;
const LEGEND_PX: f64 = 14.5;
const NOTE_PX: f64 = 12.5;
/// A character's mean width in a sans-serif font, em.
const CHAR_EM: f64 = 0.6;

/// Curve line width, px.
const LINE_WIDTH: u32 = 2;
/// Half size of a marker, px.
const MARKER_R: i32 = 5;

pub(super) const GRID: RGBColor = RGBColor(0xE3, 0xE3, 0xE3);
pub(super) const TEXT: RGBColor = RGBColor(0x11, 0x11, 0x11);
pub(super) const MUTED: RGBColor = RGBColor(0x55, 0x55, 0x55);
const WARN: RGBColor = RGBColor(0xA0, 0x1C, 0x00);

fn colour(c: Rgb) -> RGBColor {
    RGBColor(c.0, c.1, c.2)
}

/// A font of `px` pixels as the SVG writes it (plotters writes a size
/// divided by 1.24).
pub(super) fn font(px: f64, style: FontStyle) -> TextStyle<'static> {
    // the size whose quotient by 1.24 is `px` itself, where one is near
    // (so that the SVG reads font-size="15", not "15.000000000000002")
    let mut size = px * 1.24;
    for _ in 0..4 {
        let written = size / 1.24;
        if written == px {
            break;
        }
        size = if written < px {
            size.next_up()
        } else {
            size.next_down()
        };
    }
    TextStyle::from(FontDesc::new(FontFamily::SansSerif, size, style))
}

/// How many characters of a `px` font fit in `width` px.
fn fits(width: u32, px: f64) -> usize {
    ((f64::from(width) / (px * CHAR_EM)).floor() as usize).max(1)
}

/// `text` cut to `max` characters, with `…` where it was cut.
fn cut(text: &str, max: usize) -> String {
    if text.chars().count() <= max {
        text.to_string()
    } else {
        let mut s: String = text.chars().take(max.saturating_sub(1)).collect();
        s.push('…');
        s
    }
}

/// `text` broken at spaces into lines of at most `max` characters (a
/// longer word on a line of its own, cut).
pub fn wrap(text: &str, max: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        let needed = line.chars().count() + usize::from(!line.is_empty()) + word.chars().count();
        if !line.is_empty() && needed > max {
            lines.push(std::mem::take(&mut line));
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(word);
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines.into_iter().map(|l| cut(&l, max)).collect()
}

/// One row of a legend column.
enum Row<'a> {
    /// A curve: its sample and name.
    Curve(&'a Curve),
    /// A band's swatch (its colour and opacity) and name.
    Band(&'a str, Rgb, f64),
    /// A line of small text, its colour and its indent, px.
    Text(String, RGBColor, i32),
    /// Empty space, px.
    Gap(i32),
}

impl Row<'_> {
    fn height(&self) -> i32 {
        match self {
            Row::Curve(_) | Row::Band(..) => 22,
            Row::Text(..) => 15,
            Row::Gap(h) => *h,
        }
    }
}

/// Characters per line of small text in a legend column.
fn note_chars() -> usize {
    fits(LEGEND_WIDTH - 16, NOTE_PX)
}

fn legend_rows(panel: &Panel) -> Vec<Row<'_>> {
    let mut rows = Vec::new();
    if let Some(note) = &panel.series_note {
        for l in wrap(note, note_chars()) {
            rows.push(Row::Text(l, MUTED, 6));
        }
        rows.push(Row::Gap(4));
    }
    let describe = panel.series_note.is_none();
    for c in &panel.curves {
        rows.push(Row::Curve(c));
        if describe {
            // a one-case figure: each curve's description under its name
            for l in wrap(c.output.description, fits(LEGEND_WIDTH - 54, NOTE_PX)) {
                rows.push(Row::Text(l, MUTED, 54));
            }
            rows.push(Row::Gap(4));
        }
    }
    if let Some(label) = &panel.band_label {
        let opacity = panel.bands.first().map_or(BAND_OPACITY, |b| b.opacity);
        rows.push(Row::Band(label, BAND_COLOUR, opacity));
        if let Some(hint) = panel.band_hint {
            for l in wrap(hint, note_chars()) {
                rows.push(Row::Text(l, MUTED, 6));
            }
        }
    }
    if let Some(label) = panel.window_label {
        let opacity = panel.windows.first().map_or(BAND_OPACITY, |b| b.opacity);
        rows.push(Row::Band(label, WINDOW_COLOUR, opacity));
        for l in wrap(BEYOND_MOTION_HINT, note_chars()) {
            rows.push(Row::Text(l, MUTED, 6));
        }
    }
    for n in &panel.notes {
        rows.push(Row::Gap(6));
        for l in wrap(n, note_chars()) {
            rows.push(Row::Text(l, WARN, 6));
        }
    }
    rows
}

/// The height of `panel`, px.
fn panel_height(panel: &Panel) -> u32 {
    let legend: i32 = legend_rows(panel).iter().map(Row::height).sum();
    PANEL_HEIGHT.max(legend.max(0) as u32 + MARGIN_TOP + 12)
}

/// `text` wrapped to lines of `px` text across the page, at most
/// [`TITLE_LINES`] (the last one cut where there is more).
fn page_lines(text: &str, px: f64) -> Vec<String> {
    let chars = fits(WIDTH - 32, px);
    let mut lines = wrap(text, chars);
    if lines.len() > TITLE_LINES {
        let rest = lines[TITLE_LINES - 1..].join(" ");
        lines.truncate(TITLE_LINES - 1);
        lines.push(cut(&rest, chars));
    }
    lines
}

/// The title's lines and the parameters' lines: the subtitle's, then
/// every line of the edits (never cut: each edit is named).
fn title_block(fig: &Figure) -> (Vec<String>, Vec<String>) {
    let mut sub = page_lines(&fig.subtitle, SUBTITLE_PX);
    sub.extend(wrap(&fig.edits, fits(WIDTH - 32, SUBTITLE_PX)));
    (page_lines(&fig.title, TITLE_PX), sub)
}

/// Height of the title block, px.
fn title_height(fig: &Figure) -> u32 {
    let (title, sub) = title_block(fig);
    let h = TITLE_PAD + TITLE_LINE * title.len() as i32 + SUBTITLE_LINE * sub.len() as i32;
    h.max(0) as u32 + 2
}

/// The page size of `fig`, px.
pub fn size(fig: &Figure) -> (u32, u32) {
    let panels: u32 = fig.panels.iter().map(panel_height).sum();
    (WIDTH, title_height(fig) + panels + MARGIN_BOTTOM)
}

pub(super) type Failed = DrawingAreaErrorKind<std::io::Error>;

/// A linear axis whose ticks are exactly those of an [`Axis`] (plotters'
/// own choice of ticks is not used).
pub(super) struct Ticked {
    linear: RangedCoordf64,
    ticks: Vec<f64>,
}

impl Ticked {
    pub(super) fn new(a: &Axis) -> Ticked {
        Ticked {
            linear: (a.range[0]..a.range[1]).into(),
            ticks: a.ticks.clone(),
        }
    }
}

impl Ranged for Ticked {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.linear.map(value, limit)
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            Vec::new()
        } else {
            self.ticks.clone()
        }
    }

    fn range(&self) -> Range<f64> {
        self.linear.range()
    }
}

/// Why plotters could not draw a figure, in one line.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("drawing {what}: {why}")]
pub struct DrawError {
    /// What was being drawn.
    pub what: &'static str,
    /// plotters' own message.
    pub why: String,
}

impl DrawError {
    /// The failure `e` of drawing `what`.
    pub(crate) fn of(what: &'static str, e: Failed) -> Self {
        DrawError {
            what,
            why: e.to_string(),
        }
    }
}

/// The SVG text of `fig`, or why plotters could not draw it.
pub fn render(fig: &Figure) -> Result<String, DrawError> {
    let mut out = String::new();
    draw(fig, &mut out).map_err(|e| DrawError::of("the figure", e))?;
    Ok(out)
}

fn draw(fig: &Figure, out: &mut String) -> Result<(), Failed> {
    let (w, h) = size(fig);
    let root = SVGBackend::with_string(out, (w, h)).into_drawing_area();
    root.fill(&WHITE)?;
    let (title, sub) = title_block(fig);
    let mut y = TITLE_PAD;
    for line in title {
        root.draw(&Text::new(
            line,
            (16, y),
            font(TITLE_PX, FontStyle::Bold).color(&TEXT),
        ))?;
        y += TITLE_LINE;
    }
    for line in sub {
        root.draw(&Text::new(
            line,
            (16, y + 2),
            font(SUBTITLE_PX, FontStyle::Normal).color(&MUTED),
        ))?;
        y += SUBTITLE_LINE;
    }
    let mut top = title_height(fig) as i32;
    for panel in &fig.panels {
        let height = panel_height(panel);
        draw_panel(&root, fig, panel, top, height)?;
        top += height as i32;
    }
    root.present()?;
    Ok(())
}

/// A plot of the figures: both axes ticked as [`Ticked`].
pub(super) type Plot<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<Ticked, Ticked>>;

/// A plot on `area` over the axes `x` and `y`, with side margins
/// `(left, right)` px and the figures' top margin and label areas.
pub(super) fn plot_on<'a, 'b>(
    area: &'a DrawingArea<SVGBackend<'b>, Shift>,
    x: &Axis,
    y: &Axis,
    (left, right): (u32, u32),
) -> Result<Plot<'a, 'b>, Failed> {
    ChartBuilder::on(area)
        .margin_top(MARGIN_TOP)
        .margin_left(left)
        .margin_right(right)
        .x_label_area_size(X_LABEL_AREA)
        .y_label_area_size(Y_LABEL_AREA)
        .build_cartesian_2d(Ticked::new(x), Ticked::new(y))
}

/// The grid, the ticks of `x` and `y` and the axis titles of a plot, in the
/// figures' style.
pub(super) fn draw_mesh(
    chart: &mut Plot<'_, '_>,
    (x, x_desc): (&Axis, &str),
    (y, y_desc): (&Axis, &str),
) -> Result<(), Failed> {
    let x_label = |v: &f64| x.label(*v);
    let y_label = |v: &f64| y.label(*v);
    chart
        .configure_mesh()
        .bold_line_style(GRID.stroke_width(1))
        .light_line_style(TRANSPARENT)
        .axis_style(TEXT.stroke_width(1))
        .x_label_formatter(&x_label)
        .y_label_formatter(&y_label)
        .x_desc(x_desc)
        .y_desc(y_desc)
        .label_style(font(TICK_PX, FontStyle::Normal).color(&TEXT))
        .axis_desc_style(font(AXIS_PX, FontStyle::Normal).color(&TEXT))
        .draw()
}

fn draw_panel(
    root: &DrawingArea<SVGBackend<'_>, Shift>,
    fig: &Figure,
    panel: &Panel,
    top: i32,
    height: u32,
) -> Result<(), Failed> {
    let area = root
        .clone()
        .shrink((0, top), (WIDTH - LEGEND_WIDTH, height));
    let [t0, t1] = fig.time.range;
    let [y0, y1] = panel.y.range;
    let mut chart = plot_on(&area, &fig.time, &panel.y, (MARGIN_LEFT, MARGIN_RIGHT))?;
    // the bands first: under the grid and the curves; the stretches before
    // and after the motion, then the separations
    for b in &panel.windows {
        chart.draw_series(std::iter::once(Rectangle::new(
            [(b.start, y0), (b.end, y1)],
            colour(WINDOW_COLOUR).mix(b.opacity).filled(),
        )))?;
    }
    for &t in &panel.motion_edges {
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(t, y0), (t, y1)],
            colour(WINDOW_COLOUR).stroke_width(1),
        )))?;
    }
    for b in &panel.bands {
        chart.draw_series(std::iter::once(Rectangle::new(
            [(b.start, y0), (b.end, y1)],
            colour(BAND_COLOUR).mix(b.opacity).filled(),
        )))?;
    }
    draw_mesh(
        &mut chart,
        (&fig.time, TIME_LABEL),
        (&panel.y, panel.axis_label.as_str()),
    )?;
    // a zero line where the axis crosses zero inside the plot
    if y0 < 0.0 && y1 > 0.0 {
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(t0, 0.0), (t1, 0.0)],
            RGBColor(0xB0, 0xB0, 0xB0).stroke_width(1),
        )))?;
    }
    for c in &panel.curves {
        let style = colour(c.style.colour).stroke_width(LINE_WIDTH);
        chart.draw_series(LineSeries::new(c.points.iter().copied(), style))?;
    }
    for c in &panel.curves {
        if let Some(m) = c.style.marker {
            for p in &c.markers {
                marker(root, chart.backend_coord(p), m, colour(c.style.colour))?;
            }
        }
    }
    // the frame, over everything
    chart.draw_series(std::iter::once(Rectangle::new(
        [(t0, y0), (t1, y1)],
        TEXT.stroke_width(1),
    )))?;
    draw_legend(
        root,
        panel,
        WIDTH as i32 - LEGEND_WIDTH as i32,
        top + MARGIN_TOP as i32,
    )
}

fn draw_legend(
    root: &DrawingArea<SVGBackend<'_>, Shift>,
    panel: &Panel,
    x: i32,
    mut y: i32,
) -> Result<(), Failed> {
    let name_chars = fits(LEGEND_WIDTH - 60, LEGEND_PX);
    for row in legend_rows(panel) {
        match &row {
            Row::Curve(c) => {
                let mid = y + 9;
                let col = colour(c.style.colour);
                root.draw(&PathElement::new(
                    vec![(x + 6, mid), (x + 44, mid)],
                    col.stroke_width(LINE_WIDTH),
                ))?;
                if let Some(m) = c.style.marker {
                    marker(root, (x + 25, mid), m, col)?;
                }
                root.draw(&Text::new(
                    cut(&c.name, name_chars),
                    (x + 54, y + 1),
                    font(LEGEND_PX, FontStyle::Normal).color(&TEXT),
                ))?;
            }
            Row::Band(label, fill, opacity) => {
                let corners = [(x + 6, y + 2), (x + 44, y + 17)];
                root.draw(&Rectangle::new(
                    corners,
                    colour(*fill).mix(*opacity).filled(),
                ))?;
                root.draw(&Rectangle::new(corners, MUTED.stroke_width(1)))?;
                root.draw(&Text::new(
                    cut(label, name_chars),
                    (x + 54, y + 1),
                    font(LEGEND_PX, FontStyle::Normal).color(&TEXT),
                ))?;
            }
            Row::Text(line, c, indent) => {
                root.draw(&Text::new(
                    line.clone(),
                    (x + indent, y),
                    font(NOTE_PX, FontStyle::Normal).color(c),
                ))?;
            }
            Row::Gap(_) => {}
        }
        y += row.height();
    }
    Ok(())
}

/// Draw marker `m` centred on pixel `at`: a filled shape, or for an open
/// one the shape with a white inside.
pub(super) fn marker(
    root: &DrawingArea<SVGBackend<'_>, Shift>,
    at: (i32, i32),
    m: Marker,
    c: RGBColor,
) -> Result<(), Failed> {
    let (x, y) = at;
    let r = MARKER_R;
    let shape = |k: i32, style: ShapeStyle| -> Result<(), Failed> {
        match m {
            Marker::Circle | Marker::OpenCircle => {
                root.draw(&Circle::new((x, y), (r - k) as u32, style))
            }
            Marker::Square | Marker::OpenSquare => root.draw(&Rectangle::new(
                [
                    (x - r + 1 + k, y - r + 1 + k),
                    (x + r - 1 - k, y + r - 1 - k),
                ],
                style,
            )),
            Marker::Triangle | Marker::OpenTriangle => {
                // the inner triangle's sides lie k·2 px inside the outer's
                let (top, side, base) = (r + 1 - 2 * k, r - k - k / 2, r - k);
                root.draw(&Polygon::new(
                    vec![
                        (x, y - top),
                        (x + side + 1, y + base),
                        (x - side - 1, y + base),
                    ],
                    style,
                ))
            }
            Marker::Diamond | Marker::OpenDiamond => root.draw(&Polygon::new(
                vec![
                    (x, y - r - 1 + k),
                    (x + r - k, y),
                    (x, y + r + 1 - k),
                    (x - r + k, y),
                ],
                style,
            )),
        }
    };
    shape(0, c.filled())?;
    if matches!(
        m,
        Marker::OpenCircle | Marker::OpenSquare | Marker::OpenTriangle | Marker::OpenDiamond
    ) {
        shape(2, WHITE.filled())?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_wraps_at_spaces_and_long_words_are_cut() {
        assert_eq!(
            wrap("signed deflection of largest magnitude along the beam", 20),
            [
                "signed deflection of",
                "largest magnitude",
                "along the beam"
            ]
        );
        assert_eq!(wrap("", 10), Vec::<String>::new());
        assert_eq!(wrap("abcdefghijkl", 5), ["abcd…"]);
        assert_eq!(cut("short", 10), "short");
    }
}
