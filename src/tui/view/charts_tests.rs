//! The unit tests of `charts.rs` (src/tui/view/charts.rs), kept apart so that the module reads as what it does.

use super::*;

/// A cell the plot draws: blank, a Braille pattern, a dot or a half
/// block; never a letter, digit or box-drawing character.
fn plotted(symbol: &str) -> bool {
    symbol
        .chars()
        .all(|c| c == ' ' || ('\u{2800}'..='\u{28FF}').contains(&c) || "•▄▀█".contains(c))
}

#[test]
fn the_key_never_covers_a_data_point_or_the_cursor_line() {
    use crate::tui::app::ColorMode;
    let ids = [
        ChartId::Force,
        ChartId::Tau1,
        ChartId::Tau2,
        ChartId::Deflection,
    ];
    // the chart sizes of 80x24, 100x30, 120x40 and a zoomed chart
    let sizes = [(24, 11), (32, 14), (40, 13), (80, 38)];
    // the paper's and teaching cases, and two with the exact inverse,
    // whose time axes start before 0
    let cases = ["gentle-contact", "fig3a", "fig4d", "fig5d", "free-motion"]
        .map(|id| (id, false))
        .into_iter()
        .chain([("free-motion", true), ("gentle-contact", true)]);
    for (preset, exact) in cases {
        for color in [ColorMode::Ansi16, ColorMode::None] {
            let mut app = if exact {
                App::with_exact_inverse(preset)
            } else {
                App::with_preset(preset).unwrap()
            };
            app.ui.color = color;
            let theme = Theme::new(color);
            let [t0, t1] = app.time_span();
            for frac in [0.0, 0.37, 1.0] {
                app.ui.cursor_t = t0 + frac * (t1 - t0);
                for id in ids {
                    for (w, h) in sizes {
                        let rect = Rect::new(0, 0, w, h);
                        let mut buf = Buffer::empty(rect);
                        render(&app, id, rect, &theme, &mut buf);
                        let plot = plot_of(&app, id, rect);
                        let at = format!("{preset} (exact {exact}) {id:?} {w}x{h} at {frac}");
                        // nothing but plotted marks inside the plot
                        for y in plot.top()..plot.bottom() {
                            for x in plot.left()..plot.right() {
                                let sym = buf[(x, y)].symbol();
                                assert!(plotted(sym), "{at}: {sym:?} at ({x}, {y})");
                            }
                        }
                        // the cursor line, whole: one column marked top
                        // to bottom at the cursor's place
                        let tc = app.results.solution.series.t[app.cursor_index()];
                        let col = plot.x
                            + (((tc - t0) / (t1 - t0) * f64::from(2 * plot.width - 1)) as u16 / 2)
                                .min(plot.width - 1);
                        let whole = |x: u16| {
                            (plot.top()..plot.bottom()).all(|y| buf[(x, y)].symbol() != " ")
                        };
                        let near =
                            col.saturating_sub(1).max(plot.x)..=(col + 1).min(plot.right() - 1);
                        assert!(near.clone().any(whole), "{at}: cursor column {col}");
                        // every curve's value at the cursor in a border row
                        let border = |y: u16| -> String {
                            (rect.left()..rect.right())
                                .map(|x| buf[(x, y)].symbol().to_string())
                                .collect()
                        };
                        let rows = border(rect.top()) + &border(rect.bottom() - 1);
                        let (_, _, curves) = curves(id, &app.results.solution.series, &theme);
                        for c in &curves {
                            let v = sig3(c.data[app.cursor_index()]);
                            assert!(rows.contains(&v), "{at}: {v} not in {rows}");
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn every_data_point_is_drawn() {
    // each decimated point lands on a marked cell (within the rounding
    // of the Braille grid): no key or label hides one
    for app in [
        App::with_preset("gentle-contact").unwrap(),
        App::with_exact_inverse("gentle-contact"),
    ] {
        drawn_where_they_are(&app);
    }
}

fn drawn_where_they_are(app: &App) {
    let theme = Theme::new(app.ui.color);
    for id in [ChartId::Tau1, ChartId::Force] {
        for (w, h) in [(24, 11), (40, 13)] {
            let rect = Rect::new(0, 0, w, h);
            let mut buf = Buffer::empty(rect);
            render(app, id, rect, &theme, &mut buf);
            let plot = plot_of(app, id, rect);
            let s = &app.results.solution.series;
            let (_, _, cs) = curves(id, s, &theme);
            let [t0, t1] = app.time_span();
            let shown = within(&s.t, [t0, t1]);
            let bounds = y_bounds(
                cs.iter().map(|c| &c.data[shown.clone()]),
                id == ChartId::Force,
            );
            for c in &cs {
                let (t, d) = (&s.t[shown.clone()], &c.data[shown.clone()]);
                for (t, y) in decimate(t, d, plot.width as usize * 2) {
                    let fx = (t - t0) / (t1 - t0) * f64::from(2 * plot.width - 1);
                    let fy =
                        (bounds[1] - y) / (bounds[1] - bounds[0]) * f64::from(4 * plot.height - 1);
                    let (cx, cy) = (fx as u16 / 2, fy as u16 / 4);
                    let marked = (cx.saturating_sub(1)..=cx + 1).any(|dx| {
                        (cy.saturating_sub(1)..=cy + 1).any(|dy| {
                            dx < plot.width
                                && dy < plot.height
                                && buf[(plot.x + dx, plot.y + dy)].symbol() != " "
                        })
                    });
                    assert!(marked, "{id:?} {w}x{h}: ({t}, {y}) not drawn");
                }
            }
        }
    }
}

#[test]
fn an_exact_runs_time_axis_starts_before_zero_and_marks_the_window() {
    let app = App::with_exact_inverse("free-motion");
    let theme = Theme::new(app.ui.color);
    let [t0, t1] = app.time_span();
    let t_motion = app.duration();
    let rect = Rect::new(0, 0, 40, 13);
    let mut buf = Buffer::empty(rect);
    render(&app, ChartId::Tau1, rect, &theme, &mut buf);
    let plot = plot_of(&app, ChartId::Tau1, rect);
    let row = |y: u16| -> String {
        (rect.left()..rect.right())
            .map(|x| buf[(x, y)].symbol().to_string())
            .collect()
    };
    let axis = plot.bottom();
    // the labels: the span's start, 0 at its own column, the end
    let labels = row(axis + 1);
    let texts = time_labels(&time_ticks([t0, t1]));
    assert!(labels.contains(&texts[0]), "{labels}");
    assert!(labels.contains(&format!("{} s", texts[2])), "{labels}");
    let zero = plot.x + time_column(0.0, [t0, t1], plot.width);
    assert_eq!(buf[(zero, axis + 1)].symbol(), "0", "{labels}");
    // the axis: ┄ exactly where the column's middle time is before 0
    // or after T
    for col in 0..plot.width {
        let t = t0 + (f64::from(col) + 0.5) / f64::from(plot.width) * (t1 - t0);
        let beyond = t < 0.0 || t > t_motion;
        let sym = buf[(plot.x + col, axis)].symbol();
        assert_eq!(sym == BEYOND_GLYPH, beyond, "column {col} (t = {t}): {sym}");
    }
    // and its key in the bottom border
    assert!(row(rect.bottom() - 1).contains("┄ before/after"));
    // a one-pass run has neither
    let one = App::with_preset("free-motion").unwrap();
    let mut buf = Buffer::empty(rect);
    render(&one, ChartId::Tau1, rect, &theme, &mut buf);
    let all: String = buf.content().iter().map(|c| c.symbol()).collect();
    assert!(!all.contains(BEYOND_GLYPH), "{all}");
}

#[test]
fn an_exact_run_shows_the_motion_with_a_quarter_of_t_either_side_by_default() {
    let mut app = App::with_exact_inverse("free-motion");
    // a pre-actuation as long as the motion
    app.modify_params(|p| {
        p.set_text("flex.preactuation_s", "2").expect("in range");
    })
    .expect("checked");
    crate::tui::app::inline::update(
        &mut app,
        crate::tui::app::Msg::Tick(std::time::Duration::ZERO),
    );
    let t = app.duration();
    let [s0, s1] = app.series_span();
    assert!(s0 < -0.25 * t && s1 > 1.25 * t, "{s0} {s1}");
    let [t0, t1] = app.time_span();
    assert_eq!([t0, t1], [-0.25 * t, 1.25 * t]);
    // the motion is two thirds of the axis, labelled -0.25T, 0, 1.25T
    let theme = Theme::new(app.ui.color);
    let rect = Rect::new(0, 0, 40, 13);
    let axis_text = |app: &App| {
        let mut buf = Buffer::empty(rect);
        render(app, ChartId::Tau1, rect, &theme, &mut buf);
        let plot = plot_of(app, ChartId::Tau1, rect);
        (plot.bottom()..=plot.bottom() + 1)
            .map(|y| {
                (rect.left()..rect.right())
                    .map(|x| buf[(x, y)].symbol().to_string())
                    .collect::<String>()
            })
            .collect::<Vec<_>>()
    };
    let rows = axis_text(&app);
    let width = usize::from(plot_of(&app, ChartId::Tau1, rect).width);
    let beyond = rows[0].matches(BEYOND_GLYPH).count();
    // a third of the axis (±1 column of rounding at each end)
    assert!(beyond > 0 && beyond <= width / 3 + 2, "{}", rows[0]);
    assert!(rows[1].contains(&time_labels(&[t0])[0]), "{}", rows[1]);
    // the cursor stays in the window
    crate::tui::app::update(&mut app, crate::tui::app::Msg::CursorEnd);
    assert_eq!(app.ui.cursor_t, t1);
    // the whole series on request, the cursor free to go there
    crate::tui::app::update(&mut app, crate::tui::app::Msg::WholeWindow);
    assert_eq!(app.time_span(), [s0, s1]);
    let rows = axis_text(&app);
    assert!(rows[1].contains(&time_labels(&[s0])[0]), "{}", rows[1]);
    assert!(
        rows[0].matches(BEYOND_GLYPH).count() > beyond + 2,
        "{}",
        rows[0]
    );
    crate::tui::app::update(&mut app, crate::tui::app::Msg::CursorEnd);
    assert_eq!(app.ui.cursor_t, s1);
    // a one-pass run's window is [0, T] either way
    let one = App::with_preset("free-motion").unwrap();
    assert_eq!(one.time_span(), [0.0, one.duration()]);
}

#[test]
fn short_durations_get_distinct_time_labels_in_place() {
    // 0.003 s: three distinct labels, none rounded to 0
    assert_eq!(
        time_labels(&time_ticks([0.0, 0.003])),
        ["0", "0.0015", "0.003"]
    );
    // 0.05 s: the middle label is 0.025, not 0.03
    assert_eq!(
        time_labels(&time_ticks([0.0, 0.05])),
        ["0", "0.025", "0.05"]
    );
    assert_eq!(time_labels(&time_ticks([0.0, 2.0])), ["0", "1", "2"]);
    assert_eq!(
        time_labels(&time_ticks([0.0, 1000.0])),
        ["0", "500", "1000"]
    );
    for t in [0.0011, 0.003, 0.01, 0.05, 0.37, 7.0, 123.4] {
        let l = time_labels(&time_ticks([0.0, t]));
        assert!(l[0] != l[1] && l[1] != l[2], "{t}: {l:?}");
        for (text, v) in l.iter().zip(time_ticks([0.0, t])) {
            let x: f64 = text.parse().unwrap();
            assert!((x - v).abs() <= 0.01 * t, "{t}: {text} for {v}");
        }
    }
}

#[test]
fn value_labels_are_never_cut() {
    // a chart of 24 columns at 80x24: the longest label has its room
    let labels = value_labels([-2.92e10, 1.5e9]);
    assert_eq!(labels[0], "-2.92e10");
    let rect = Rect::new(0, 0, 24, 11);
    let w = label_width(&labels, rect);
    assert!(w >= 8, "{w}");
    let mut buf = Buffer::empty(rect);
    let theme = Theme::new(crate::tui::app::ColorMode::Ansi16);
    let block = Block::default().borders(Borders::ALL);
    draw_chart(
        &mut buf,
        rect,
        block,
        Vec::new(),
        [0.0, 2.0],
        [-2.92e10, 1.5e9],
        &theme,
    );
    let all: String = (0..rect.height)
        .map(|y| {
            (0..rect.width)
                .map(|x| buf[(x, y)].symbol())
                .collect::<String>()
                + "\n"
        })
        .collect();
    for l in &labels {
        assert!(all.contains(l.as_str()), "{l}:\n{all}");
    }
    // close values get the digits that tell them apart
    let l = value_labels([100.0, 100.4]);
    assert!(l[0] != l[1] && l[1] != l[2], "{l:?}");
    assert_eq!(value_labels([0.0, 106.0]), ["0.000", "53.0", "106"]);
}

#[test]
fn flat_series_get_a_range() {
    let z = [0.0; 5];
    let c = [Curve {
        name: "x",
        data: &z,
        style: Style::new(),
        marker: Marker::Braille,
    }];
    assert_eq!(y_bounds(c.iter().map(|c| c.data), false), [-1.0, 1.0]);
}
