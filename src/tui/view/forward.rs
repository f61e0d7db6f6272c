//! The forward check (`v`): the torques flexarm computed fed to the arm
//! with both joints free, open loop ([`crate::simulate`]), drawn beside the
//! panels, whose edits it follows:
//!
//! - a line naming what it is;
//! - a line of figures per torque set: the tip error's RMS, largest value
//!   and value at T (mm), and the largest chord-angle error (rad), all over
//!   the motion `[0, T]` (the header starts `[0, T]`);
//! - the arm at the time cursor (the single case's drawing, dimmed) under
//!   the commanded tip path and the simulated ones, each simulated path in
//!   its colour with its glyph along it, keyed in the bottom border;
//! - the tip error of each set against time (mm), with the time cursor,
//!   over the window of the single case's charts ([`App::time_span`]: with
//!   the exact torques the motion and a quarter of T either side, or the
//!   whole simulation); where that goes beyond `[0, T]` the title says
//!   that the table is of `[0, T]`.
//!
//! The simulation runs on the view worker: until its answer comes the view
//! says `simulating…` where the figures and the chart go; a simulation that
//! fails says why there, in one line.

use super::compare::{overlay, Curve, GLYPHS};
use super::fit;
use super::schematic::{self, TipPath, TipPaths};
use crate::figure::svg::wrap;
use crate::format::sig3;
use crate::simulate::{Run, Simulation, TorqueSet};
use crate::tui::app::{current, Answer, App, ForwardRun};
use crate::tui::theme::Theme;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Paragraph, Widget, Wrap};

/// What the view is, longest first: the first that fits its rows is shown.
const ABOUT: [&str; 4] = [
    "Forward check: open loop, the computed torques fed to the arm with both joints free, \
     hub on the root slope (docs/model.md §13)",
    "Open loop, the computed torques fed to the arm with both joints free, hub on the root \
     slope (docs/model.md §13)",
    "Open loop: the torques fed to the arm, both joints free, hub on the root slope (§13)",
    "Open loop, both joints free, hub on root (§13)",
];

/// The forward check held for the current parameters, if it has come.
pub(crate) fn held(app: &App) -> Option<&ForwardRun> {
    match &current(app)?.answer {
        Answer::Forward(run) => Some(run),
        _ => None,
    }
}

/// How a torque set is drawn: its glyph and style (the colours of the
/// rigid and flexible torques in the single case's charts).
pub(crate) fn set_style(set: TorqueSet, theme: &Theme) -> (&'static str, Style) {
    let style = match set {
        TorqueSet::Rigid => theme.rigid(),
        TorqueSet::Flexible => theme.flex(),
        TorqueSet::Exact => theme.exact(),
    };
    let glyph = match set {
        TorqueSet::Rigid => GLYPHS[0],
        TorqueSet::Flexible => GLYPHS[1],
        TorqueSet::Exact => GLYPHS[2],
    };
    (glyph, super::charts::curve_style(style, theme))
}

/// The lines saying what the view is, in `w` columns and at most `rows`.
fn about(w: usize, rows: usize) -> Vec<String> {
    let room = w.saturating_sub(1).max(1);
    let lines = ABOUT
        .iter()
        .map(|a| wrap(a, room))
        .find(|l| l.len() <= rows)
        .unwrap_or_else(|| vec![fit(ABOUT[ABOUT.len() - 1], room)]);
    lines.into_iter().map(|l| format!(" {l}")).collect()
}

/// The figures' columns in `w` columns: the name's width, each number's,
/// and the header's words.
struct Columns {
    name: usize,
    number: usize,
    lead: &'static str,
    chord: &'static str,
}

fn columns(w: usize) -> Columns {
    // the figures are over the motion [0, T] (after it the open-loop arm
    // is held by constant torques, which is not what is checked): the
    // header says so, as the chart's time axis says its own window
    if w >= 70 {
        Columns {
            name: 16,
            number: 9,
            lead: "[0, T] tip [mm]",
            chord: "chord error max [rad]",
        }
    } else {
        Columns {
            name: 12,
            number: 6,
            lead: "[0,T] tip mm",
            chord: "chord max [rad]",
        }
    }
}

/// The header of the figures.
fn header(c: &Columns) -> String {
    format!(
        " {:<name$}{:>num$}{:>num$}{:>num$}  {}",
        c.lead,
        "RMS",
        "max",
        "at T",
        c.chord,
        name = c.name,
        num = c.number
    )
}

/// A torque set's row of figures: its glyph and name, then the figures
/// (mm and rad), or `what` in their place.
fn row(c: &Columns, set: TorqueSet, run: Option<&Run>, what: &str, theme: &Theme) -> Line<'static> {
    let (glyph, style) = set_style(set, theme);
    let name = format!(
        " {:<width$}",
        format!("{glyph} {}", set.word()),
        width = c.name
    );
    let rest = match run {
        Some(r) => {
            // a space before each number, however long it is
            let mm = |x: f64| format!(" {}", sig3(x * 1e3));
            format!(
                "{:>num$}{:>num$}{:>num$}  {}",
                mm(r.tip.rms),
                mm(r.tip.max),
                mm(r.tip.end),
                sig3(r.chord.max),
                num = c.number
            )
        }
        None => format!("  {what}"),
    };
    Line::from(vec![Span::styled(name, style), Span::raw(rest)])
}

/// Draw the forward check of `app` in `rect`.
pub fn render(app: &App, rect: Rect, theme: &Theme, buf: &mut Buffer) {
    let w = usize::from(rect.width);
    let about_rows = if rect.height >= 30 { 2 } else { 1 };
    let mut y = rect.y;
    let bottom = rect.bottom();
    let mut put = |line: Line<'static>, y: &mut u16| {
        if *y < bottom {
            line.render(Rect::new(rect.x, *y, rect.width, 1), buf);
            *y += 1;
        }
    };
    for l in about(w, about_rows) {
        put(Line::styled(l, theme.text()), &mut y);
    }
    let run = held(app);
    let sim: Option<&Simulation> = run.and_then(|r| r.as_ref().ok());
    let pending = app.jobs.view.as_ref();
    let simulating = match pending {
        _ if crate::tui::app::view_lost(app) => {
            "the simulation stopped unexpectedly (a fault in flexarm); an edit tries again"
                .to_string()
        }
        Some(p) => format!("simulating… {}/{} torque sets done", p.done, p.work.len()),
        None => "simulating…".to_string(),
    };
    // the figures, or what is in their place: a header and one row per set
    let sets = crate::tui::app::forward_sets(&app.results.solved_params);
    let table_rows = 1 + sets.len() as u16;
    let c = columns(w);
    let table_top = y;
    match run {
        Some(Err(e)) => {
            let lines = wrap(
                &format!("forward check failed: {e}"),
                w.saturating_sub(2).max(1),
            );
            for l in lines.into_iter().take(usize::from(table_rows)) {
                put(Line::styled(format!(" {l}"), theme.error()), &mut y);
            }
        }
        _ => {
            put(Line::styled(fit(&header(&c), w), theme.dim()), &mut y);
            for set in sets {
                let r = sim.and_then(|s| s.runs.iter().find(|r| r.set == set));
                put(row(&c, set, r, "simulating…", theme), &mut y);
            }
        }
    }
    let y = (table_top + table_rows).min(bottom);
    let body_h = bottom - y;
    let drawing_h = body_h.div_ceil(2);
    let drawing = Rect::new(rect.x, y, rect.width, drawing_h);
    let chart = Rect::new(rect.x, y + drawing_h, rect.width, body_h - drawing_h);

    // the paths over the arm
    let sol = &app.results.solution.series;
    let commanded = match sim {
        Some(s) => (&s.tip_x[..], &s.tip_y[..]),
        None => (&sol.tip_x[..], &sol.tip_y[..]),
    };
    let simulated: Vec<TipPath> = sim
        .map(|s| s.runs.as_slice())
        .unwrap_or_default()
        .iter()
        .map(|r| {
            let (glyph, style) = set_style(r.set, theme);
            TipPath {
                name: r.set.word(),
                glyph,
                style,
                x: &r.tip_x,
                y: &r.tip_y,
            }
        })
        .collect();
    let note = match run {
        None => Some(("simulating…".to_string(), theme.dim())),
        Some(Err(_)) => Some(("not simulated".to_string(), theme.error())),
        Some(Ok(_)) => None,
    };
    schematic::render_with_paths(
        app,
        drawing,
        theme,
        buf,
        &TipPaths {
            commanded,
            simulated,
            note,
        },
    );

    // the tip error against time
    let [w0, w1] = app.time_span();
    let title = if w0 < 0.0 || w1 > app.doc.params.trajectory.duration + 1e-9 {
        "Tip error (table: [0, T])"
    } else {
        "Tip error"
    };
    match (run, sim) {
        (_, Some(s)) => {
            let mm: Vec<Vec<f64>> = s
                .runs
                .iter()
                .map(|r| r.tip_error.iter().map(|e| e * 1e3).collect())
                .collect();
            let curves: Vec<Curve> = s
                .runs
                .iter()
                .zip(&mm)
                .map(|(r, data)| {
                    let (glyph, style) = set_style(r.set, theme);
                    Curve {
                        name: r.set.word(),
                        glyph,
                        style,
                        t: &s.t,
                        data,
                        // the check held is of the current parameters
                        motion_s: app.doc.params.trajectory.duration,
                        contact: None,
                    }
                })
                .collect();
            overlay(app, title, "mm", true, &curves, chart, theme, buf);
        }
        (Some(Err(e)), None) => message(
            chart,
            &format!("not simulated: {e}"),
            theme.error(),
            theme,
            buf,
        ),
        (_, None) => message(chart, &simulating, theme.dim(), theme, buf),
    }
}

/// The tip-error chart's place with `text` in it instead of the curves.
fn message(rect: Rect, text: &str, style: Style, theme: &Theme, buf: &mut Buffer) {
    Paragraph::new(vec![Line::raw(""), Line::styled(text.to_string(), style)])
        .wrap(Wrap { trim: true })
        .block(
            Block::default()
                .borders(Borders::ALL)
                .border_style(theme.dim())
                .title(Span::styled(" Tip error [mm] ", theme.title(false))),
        )
        .render(rect, buf);
}
