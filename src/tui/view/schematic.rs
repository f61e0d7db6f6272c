//! The arm at the time cursor: link 1, link 2 drawn from its deflection W(x)
//! (scaled when it is too large or too small to see, and the scale printed),
//! the tip mass, the surface line with hatching on its compliant side, the
//! contact-force arrow and, faintly, the path of the tip over the run.
//!
//! The forward check ([`render_with_paths`]) draws the same arm, dimmed,
//! under the commanded tip path and the simulated ones ([`TipPaths`]), each
//! in its colour with its glyph along it, keyed in the bottom border.

use crate::engine::contact::SurfaceModel;
use crate::format::sig3;
use crate::tui::app::App;
use crate::tui::theme::Theme;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::symbols::Marker;
use ratatui::text::{Line as TextLine, Span};
use ratatui::widgets::canvas::{Canvas, Circle, Line};
use ratatui::widgets::{Block, Borders, Widget};

/// Points along link 2 drawn.
const BEAM_POINTS: usize = 24;

/// Points of the drawing, (x m, y m).
type Points = Vec<(f64, f64)>;

/// Glyphs drawn along each simulated path ([`TipPaths`]).
const PATH_MARKS: usize = 5;

/// One simulated tip path drawn over the arm.
pub(crate) struct TipPath<'a> {
    /// Its name in the key (`rigid`, `flex`).
    pub name: &'static str,
    /// The glyph drawn along it and before its name in the key, so that
    /// the paths are told apart without colours.
    pub glyph: &'static str,
    /// Its style (the colour of its line and glyphs).
    pub style: Style,
    /// Tip x, m, at the samples.
    pub x: &'a [f64],
    /// Tip y, m, at the samples.
    pub y: &'a [f64],
}

/// What the forward check draws over the arm: the commanded tip path (in
/// the terminal's own foreground) and the simulated ones.
pub(crate) struct TipPaths<'a> {
    /// The commanded tip path: x and y, m, at the samples.
    pub commanded: (&'a [f64], &'a [f64]),
    /// The simulated paths (none while they are being computed).
    pub simulated: Vec<TipPath<'a>>,
    /// Said after the key where there is room (e.g. `simulating…`).
    pub note: Option<(String, Style)>,
}

/// The key of `paths` in a border `room` cells wide: each path's glyph and
/// name, the note where it fits.
fn paths_key(paths: &TipPaths<'_>, room: usize, theme: &Theme) -> TextLine<'static> {
    let mut spans = vec![
        Span::raw(" "),
        Span::styled("⠒ commanded", theme.text().add_modifier(Modifier::BOLD)),
    ];
    for p in &paths.simulated {
        spans.push(Span::raw("  "));
        spans.push(Span::styled(format!("{} {}", p.glyph, p.name), p.style));
    }
    spans.push(Span::raw(" "));
    if let Some((note, style)) = &paths.note {
        let used: usize = spans.iter().map(|s| s.content.chars().count()).sum();
        if used + note.chars().count() + 2 <= room {
            spans.push(Span::styled(format!("{note} "), *style));
        }
    }
    TextLine::from(spans)
}

/// The factor the drawn deflection is multiplied by: 1 when the largest
/// deflection of the run is between 2 % and 20 % of l2, else the factor that
/// brings it to 5 % (small) or 20 % (large) of l2.
pub fn deflection_scale(max_w: f64, l2: f64) -> f64 {
    if max_w.is_nan() || max_w <= 0.0 || !max_w.is_finite() {
        1.0
    } else if max_w > 0.2 * l2 {
        0.2 * l2 / max_w
    } else if max_w < 0.02 * l2 {
        0.05 * l2 / max_w
    } else {
        1.0
    }
}

/// The canvas's cells: from metres to (column, row) inside the border and
/// back (to the middle of a cell).
struct Cells {
    x: [f64; 2],
    y: [f64; 2],
    width: u16,
    height: u16,
}

impl Cells {
    /// The cell a label at `(x, y)` is printed in, as the canvas places
    /// labels (over `width − 1` and `height − 1` steps).
    fn of(&self, (x, y): (f64, f64)) -> Option<(u16, u16)> {
        let fx = (x - self.x[0]) / (self.x[1] - self.x[0]);
        let fy = (self.y[1] - y) / (self.y[1] - self.y[0]);
        ((0.0..=1.0).contains(&fx) && (0.0..=1.0).contains(&fy)).then(|| {
            (
                (fx * f64::from(self.width.saturating_sub(1))) as u16,
                (fy * f64::from(self.height.saturating_sub(1))) as u16,
            )
        })
    }
}

/// The surface line and the hatching on its compliant side.
struct Surface {
    rx: f64,
    reach: f64,
    /// The unit vector along the line.
    u: (f64, f64),
    /// The normal.
    nu: [f64; 2],
    span: f64,
    /// x0, x1, y0, y1 of the drawing, m.
    bounds: [f64; 4],
    colour: Color,
}

impl Surface {
    fn paint(&self, ctx: &mut ratatui::widgets::canvas::Context<'_>) {
        let Surface {
            rx,
            reach,
            u: (ux, uy),
            nu,
            span,
            bounds: [x0, x1, y0, y1],
            colour,
        } = *self;
        ctx.draw(&Line::new(
            rx - reach * ux,
            -reach * uy,
            rx + reach * ux,
            reach * uy,
            colour,
        ));
        let hatch = span * 0.06;
        let n_hatch = 40;
        for k in -n_hatch..=n_hatch {
            let d = f64::from(k) * span / 12.0;
            let (px, py) = (rx + d * ux, d * uy);
            if px < x0 || px > x1 || py < y0 || py > y1 {
                continue;
            }
            // into the material, slanted along the line
            let (qx, qy) = (
                px - hatch * nu[0] - hatch * 0.6 * ux,
                py - hatch * nu[1] - hatch * 0.6 * uy,
            );
            ctx.draw(&Line::new(px, py, qx, qy, colour));
        }
    }
}

/// Columns inside the drawing's border.
fn inner_width(rect: Rect) -> u16 {
    rect.width.saturating_sub(2)
}

/// Draw the schematic in `rect`.
pub fn render(app: &App, rect: Rect, theme: &Theme, buf: &mut Buffer) {
    draw(app, rect, theme, buf, None);
}

/// Draw the schematic in `rect` with `paths` over the arm, which is dimmed
/// (the forward check).
pub(crate) fn render_with_paths(
    app: &App,
    rect: Rect,
    theme: &Theme,
    buf: &mut Buffer,
    paths: &TipPaths<'_>,
) {
    draw(app, rect, theme, buf, Some(paths));
}

fn draw(app: &App, rect: Rect, theme: &Theme, buf: &mut Buffer, paths: Option<&TipPaths<'_>>) {
    let p = &app.results.solved_params;
    let s = &app.results.solution.series;
    let i = app.cursor_index();
    let (l1, l2) = (p.arm.l1, p.arm.l2);
    let max_w = app.results.solution.summary.max_w_over_l2 * l2;
    let scale = deflection_scale(max_w, l2);
    let mut title = vec![Span::styled(
        format!(" Arm at t = {:.3} s ", s.t.get(i).copied().unwrap_or(0.0)),
        theme.title(false),
    )];
    if p.flex.enabled && (scale - 1.0).abs() > 1e-12 {
        // in words where they fit: the beam's bending is drawn enlarged or
        // reduced by this factor
        let k = sig3(scale);
        let used = title[0].content.chars().count();
        let words = [
            format!("deflection drawn ×{k} "),
            format!("W drawn ×{k} "),
            format!("W ×{k} "),
        ]
        .into_iter()
        .find(|w| used + w.chars().count() <= usize::from(inner_width(rect)))
        .unwrap_or_else(|| format!("W ×{k} "));
        title.push(Span::styled(words, theme.warn()));
    }
    let mut block = Block::default()
        .borders(Borders::ALL)
        .border_style(theme.dim())
        .title(TextLine::from(title));
    if let Some(paths) = paths {
        block = block.title_bottom(paths_key(
            paths,
            usize::from(rect.width.saturating_sub(2)),
            theme,
        ));
    }
    let inner = block.inner(rect);
    if s.is_empty() || inner.width < 4 || inner.height < 3 {
        block.render(rect, buf);
        return;
    }

    // extents of the whole run, so the view stays still while playing
    let mut xmin = -0.15f64;
    let mut xmax = p.surface.rx.max(0.15) + 0.15;
    let mut ymin = -0.15f64;
    let mut ymax = 0.15f64;
    let step = (s.len() / 200).max(1);
    for k in (0..s.len()).step_by(step) {
        let (ex, ey) = (l1 * s.theta1[k].cos(), l1 * s.theta1[k].sin());
        for (x, y) in [(ex, ey), (s.tip_x[k], s.tip_y[k])] {
            xmin = xmin.min(x);
            xmax = xmax.max(x);
            ymin = ymin.min(y);
            ymax = ymax.max(y);
        }
    }
    // the paths drawn over the arm: the simulated tip may stray far from
    // the commanded one, and is drawn wherever it goes
    let over = paths.into_iter().flat_map(|ps| {
        std::iter::once(ps.commanded).chain(ps.simulated.iter().map(|q| (q.x, q.y)))
    });
    for (xs, ys) in over {
        let n = xs.len().min(ys.len());
        for k in (0..n).step_by((n / 200).max(1)) {
            if xs[k].is_finite() && ys[k].is_finite() {
                xmin = xmin.min(xs[k]);
                xmax = xmax.max(xs[k]);
                ymin = ymin.min(ys[k]);
                ymax = ymax.max(ys[k]);
            }
        }
    }
    let pad = 0.12 * (xmax - xmin).max(ymax - ymin);
    let (mut x0, mut x1, mut y0, mut y1) = (xmin - pad, xmax + pad, ymin - pad, ymax + pad);
    // a cell is about twice as tall as wide: keep metres square on screen
    let want = f64::from(inner.width) / (2.0 * f64::from(inner.height));
    let (xs, ys) = (x1 - x0, y1 - y0);
    if xs / ys < want {
        let grow = (ys * want - xs) / 2.0;
        x0 -= grow;
        x1 += grow;
    } else {
        let grow = (xs / want - ys) / 2.0;
        y0 -= grow;
        y1 += grow;
    }

    let th1 = s.theta1[i];
    let th2 = s.theta2[i];
    let elbow = (l1 * th1.cos(), l1 * th1.sin());
    let (c2, s2) = (th2.cos(), th2.sin());
    let beam: Vec<(f64, f64)> = (0..=BEAM_POINTS)
        .map(|k| {
            let x = l2 * k as f64 / BEAM_POINTS as f64;
            let w = scale * app.results.solution.deflection_at(i, x);
            (elbow.0 + x * c2 - w * s2, elbow.1 + x * s2 + w * c2)
        })
        .collect();
    let tip = (s.tip_x[i], s.tip_y[i]);
    let alpha = p.surface.alpha_deg.to_radians();
    let (ux, uy) = if p.surface.alpha_deg == 90.0 {
        (0.0, 1.0)
    } else {
        (alpha.cos(), alpha.sin())
    };
    let nu = SurfaceModel::new(&p.surface).normal();
    let reach = (x1 - x0).max(y1 - y0) * 2.0;
    let rx = p.surface.rx;
    let peak = app.results.solution.summary.peak_force.value;
    let (fx, fy, fn_) = (s.force_x[i], s.force_y[i], s.force_n[i]);
    let in_contact = s.contact[i];
    // a gap of exactly 0 touches the surface without force
    let touching = !in_contact && s.gap[i] == 0.0;
    let span = (x1 - x0).min(y1 - y0);

    let c_surface = theme.color(Color::Magenta);
    let c_force = theme.shade(Color::LightRed, Color::Red);
    // under the forward check's paths the arm is dimmed and the commanded
    // path is in the terminal's own foreground (visible on a dark or a light
    // background); the simulated paths take the colours
    let (c_path, c_link1, c_link2, c_tip) = if paths.is_some() {
        let dim = theme.dim_color();
        (Color::Reset, dim, dim, dim)
    } else {
        (
            theme.path_color(),
            Color::Reset,
            theme.shade(Color::Cyan, Color::Blue),
            theme.shade(Color::Yellow, Color::Magenta),
        )
    };
    let (path_x, path_y) = paths.map_or((&s.tip_x[..], &s.tip_y[..]), |ps| ps.commanded);
    let along = |xs: &[f64], ys: &[f64]| -> Vec<(f64, f64)> {
        let n = xs.len().min(ys.len());
        (0..n)
            .step_by((n / 120).max(1))
            .map(|k| (xs[k], ys[k]))
            .filter(|(x, y)| x.is_finite() && y.is_finite())
            .collect()
    };
    let path = along(path_x, path_y);
    let forward = paths.is_some();
    // each simulated path: its colour, its line, and its glyphs at a few
    // places along it (staggered from one path to the next)
    let simulated: Vec<(Color, Points, Points)> = paths
        .map(|ps| ps.simulated.as_slice())
        .unwrap_or_default()
        .iter()
        .enumerate()
        .map(|(k, q)| {
            let n = q.x.len().min(q.y.len());
            let count = paths.map_or(1, |ps| ps.simulated.len()) as f64;
            let marks = (0..PATH_MARKS)
                .map(|m| {
                    let f = (m as f64 + (k as f64 + 1.0) / (count + 1.0)) / PATH_MARKS as f64;
                    ((f * n as f64) as usize).min(n.saturating_sub(1))
                })
                .filter(|&i| i < n)
                .map(|i| (q.x[i], q.y[i]))
                .filter(|(x, y)| x.is_finite() && y.is_finite())
                .collect();
            (q.style.fg.unwrap_or(Color::Reset), along(q.x, q.y), marks)
        })
        .collect();
    let glyphs: Vec<(&'static str, Style)> = paths
        .map(|ps| ps.simulated.as_slice())
        .unwrap_or_default()
        .iter()
        .map(|q| (q.glyph, q.style))
        .collect();

    // names on the parts (told apart without colour, without a key), each
    // placed where it overlaps no other, or left out
    let cells = Cells {
        x: [x0, x1],
        y: [y0, y1],
        width: inner.width,
        height: inner.height,
    };
    // each name long where it has room, else short
    let name = |long: &'static str, short: &'static str| format!("{long}\t{short}");
    let surface_point = (1..8)
        .map(|k| {
            let d = (y1 - y0) * (0.5 - 0.12 * f64::from(k));
            (rx + d * ux, d * uy)
        })
        .find(|&(x, y)| x > x0 && x < x1 && y > y0 && y < y1);
    // the contact force's arrow, from the tip along the force
    let arrow_end = (in_contact && fn_ > 0.0 && peak > 0.0).then(|| {
        let len = span * 0.3 * (fn_ / peak).sqrt().max(0.15);
        (tip.0 + len * fx / fn_, tip.1 + len * fy / fn_)
    });
    let mut wanted: Vec<(String, (f64, f64), Style)> = Vec::new();
    if let Some(end) = arrow_end {
        wanted.push((format!("F {} N", sig3(fn_)), end, theme.force()));
    }
    wanted.extend([
        (
            name("link 1", "1").to_string(),
            (elbow.0 / 2.0, elbow.1 / 2.0),
            theme.text(),
        ),
        (
            name("link 2", "2").to_string(),
            beam[BEAM_POINTS / 2],
            Style::new().fg(c_link2),
        ),
        ("tip".to_string(), tip, Style::new().fg(c_tip)),
    ]);
    if let Some(p) = surface_point {
        wanted.push((
            name("surface", "surf").to_string(),
            p,
            Style::new().fg(c_surface),
        ));
    }
    // under the forward check's paths the key names the tip path
    let quarter = (s.tip_x.get(s.len() / 4), s.tip_y.get(s.len() / 4));
    if let (Some(&x), Some(&y), None) = (quarter.0, quarter.1, paths) {
        wanted.push((
            name("tip path", "path").to_string(),
            (x, y),
            Style::new().fg(c_path),
        ));
    }
    // without colours the tip's path is a trail of dots (`·`) in the
    // free cells under the drawing, apart from the surface's hatching
    let dotted = !theme.has_color() && !forward;
    let dots: Vec<(u16, u16)> = if dotted {
        path.iter().filter_map(|&p| cells.of(p)).collect()
    } else {
        Vec::new()
    };
    let surface = Surface {
        rx,
        reach,
        u: (ux, uy),
        nu,
        span,
        bounds: [x0, x1, y0, y1],
        colour: c_surface,
    };
    // the surface alone, to tell its cells from the arm's (the dotted path
    // goes over the hatching, under the arm)
    let surface_only = dotted.then(|| {
        let mut scratch = Buffer::empty(rect);
        Canvas::default()
            .block(Block::default().borders(Borders::ALL))
            .marker(Marker::Braille)
            .x_bounds([x0, x1])
            .y_bounds([y0, y1])
            .paint(|ctx| surface.paint(ctx))
            .render(rect, &mut scratch);
        scratch
    });
    let canvas = Canvas::default()
        .block(block)
        .marker(Marker::Braille)
        .x_bounds([x0, x1])
        .y_bounds([y0, y1])
        .paint(move |ctx| {
            // the tip's path faintly under the arm; the forward check's
            // paths over it (below)
            if !forward && !dotted {
                for w in path.windows(2) {
                    ctx.draw(&Line::new(w[0].0, w[0].1, w[1].0, w[1].1, c_path));
                }
                ctx.layer();
            }
            // the surface line and its compliant side (towards the base)
            surface.paint(ctx);
            ctx.layer();
            // base
            let b = span * 0.05;
            ctx.draw(&Line::new(-b, -b, b, -b, c_link1));
            ctx.draw(&Line::new(-b, -b, 0.0, 0.0, c_link1));
            ctx.draw(&Line::new(b, -b, 0.0, 0.0, c_link1));
            ctx.draw(&Line::new(0.0, 0.0, elbow.0, elbow.1, c_link1));
            ctx.draw(&Circle::new(elbow.0, elbow.1, span * 0.02, c_link1));
            ctx.layer();
            for w in beam.windows(2) {
                ctx.draw(&Line::new(w[0].0, w[0].1, w[1].0, w[1].1, c_link2));
            }
            ctx.layer();
            ctx.draw(&Circle::new(tip.0, tip.1, span * 0.03, c_tip));
            if let Some((ex, ey)) = arrow_end {
                let (dx, dy) = (fx / fn_, fy / fn_);
                ctx.layer();
                ctx.draw(&Line::new(tip.0, tip.1, ex, ey, c_force));
                let h = span * 0.05;
                for sgn in [1.0, -1.0] {
                    let (cs, sn) = (0.9f64, 0.43f64 * sgn);
                    let (bx, by) = (-dx * cs + dy * sn, -dy * cs - dx * sn);
                    ctx.draw(&Line::new(ex, ey, ex + h * bx, ey + h * by, c_force));
                }
            }
            if forward {
                ctx.layer();
                for w in path.windows(2) {
                    ctx.draw(&Line::new(w[0].0, w[0].1, w[1].0, w[1].1, c_path));
                }
                for (colour, line, _) in &simulated {
                    ctx.layer();
                    for w in line.windows(2) {
                        ctx.draw(&Line::new(w[0].0, w[0].1, w[1].0, w[1].1, *colour));
                    }
                }
            }
            for ((_, _, marks), (glyph, style)) in simulated.iter().zip(&glyphs) {
                for (x, y) in marks {
                    ctx.print(*x, *y, TextLine::styled(*glyph, *style));
                }
            }
            let label = if in_contact {
                "contact"
            } else if touching {
                "touching"
            } else {
                "separated"
            };
            ctx.print(
                x0 + (x1 - x0) * 0.02,
                y1 - (y1 - y0) * 0.02,
                TextLine::styled(
                    label,
                    if in_contact || touching {
                        theme.ok()
                    } else {
                        theme.band()
                    },
                ),
            );
        });
    canvas.render(rect, buf);
    for (c, r) in dots {
        let at = (inner.x + c, inner.y + r);
        let hatching = surface_only
            .as_ref()
            .and_then(|b| b.cell(at))
            .map(|c| c.symbol().to_string());
        if let Some(cell) = buf.cell_mut(at) {
            if cell.symbol() == " " || hatching.as_deref() == Some(cell.symbol()) {
                cell.set_symbol("·");
            }
        }
    }
    // the names, each beside what it names: in free cells (a free cell
    // either side) near its point, never over a line, or left out
    let state_len = 10;
    for (text, at, style) in wanted {
        let Some((col, row)) = cells.of(at) else {
            continue;
        };
        for form in text.split('\t') {
            let len = form.chars().count() as u16;
            if let Some((c, r)) = free_place(buf, inner, (col, row), len, state_len) {
                buf.set_string(inner.x + c, inner.y + r, form, style);
                break;
            }
        }
    }
}

/// A place for a label `len` cells long near cell `(col, row)` of `inner`
/// (right of it, left of it, a row or two above or below), where the label
/// and a cell either side of it are blank and the label is not on the
/// point itself; the first `corner` cells of the top row are the state
/// word's.
fn free_place(
    buf: &Buffer,
    inner: Rect,
    (col, row): (u16, u16),
    len: u16,
    corner: u16,
) -> Option<(u16, u16)> {
    let blank = |c: i32, r: i32| -> bool {
        if c < 0 || c >= i32::from(inner.width) {
            // the border: as good as blank for the margin
            return true;
        }
        if r == 0 && c < i32::from(corner) {
            return false;
        }
        buf.cell((inner.x + c as u16, inner.y + r as u16))
            .is_some_and(|cell| cell.symbol() == " ")
    };
    let (col, row) = (i32::from(col), i32::from(row));
    let len_i = i32::from(len);
    let mut places = Vec::new();
    for dr in [0, -1, 1, -2, 2] {
        for k in 0..4 {
            places.push((col + 2 + k, row + dr));
            places.push((col - len_i - 1 - k, row + dr));
        }
    }
    places.into_iter().find_map(|(c, r)| {
        let fits = c >= 0
            && c + len_i <= i32::from(inner.width)
            && r >= 0
            && r < i32::from(inner.height)
            && !(r == row && c <= col && col < c + len_i)
            && (c - 1..=c + len_i).all(|x| (x >= c && x < c + len_i) || blank(x, r))
            && (c..c + len_i).all(|x| blank(x, r));
        fits.then_some((c as u16, r as u16))
    })
}

#[cfg(test)]
mod tests {
    use super::deflection_scale;

    #[test]
    fn scale_is_one_in_the_visible_range() {
        assert_eq!(deflection_scale(0.05, 0.65), 1.0);
        assert!((deflection_scale(6.5, 0.65) - 0.02).abs() < 1e-12);
        assert_eq!(deflection_scale(0.0, 0.65), 1.0);
        assert!((deflection_scale(0.001, 0.65) - 32.5).abs() < 1e-9);
    }
}
