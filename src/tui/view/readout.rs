//! The value of every series at the time cursor, with the run's contact
//! intervals and peaks.
//!
//! The readout fits any box the layout gives it (at least
//! [`MIN_HEIGHT`] rows and [`MIN_INNER_WIDTH`] columns inside): the time and
//! the contact state are in its title, and where rows are short the parts
//! that matter least fold first. The contact intervals and the peaks are
//! kept longest (the intervals cut to what fits, with how many more there
//! are); then the gap and the contact force, the joint angles, the torques,
//! the deflections, the tip position and the force components. The charts'
//! borders also give the force, torques and deflections at the cursor.

use super::fit;
use crate::engine::outputs::{output, Output};
use crate::format::sig3;
use crate::tui::app::App;
use crate::tui::theme::Theme;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Paragraph, Widget};

/// Fewest rows the layout gives the readout (borders included): the
/// contact intervals and the peaks, at the narrowest width, and one pair.
pub const MIN_HEIGHT: u16 = 6;
/// Fewest columns inside the readout's border the layout gives it.
pub const MIN_INNER_WIDTH: u16 = 30;
/// From this inner width on, each value has its unit after it and the
/// columns line up as a table.
const WIDE: usize = 34;

/// The output series shown at the cursor, two a line (keys of the output
/// table; the second's label is short where it repeats the first's), in
/// the order they are drawn, each with its rank: the higher folds first.
const READOUT_PAIRS: [(&str, &str, u8); 7] = [
    ("theta1", "theta2", 3),
    ("tip_x", "tip_y", 7),
    ("gap", "force_n", 2),
    ("force_x", "force_y", 8),
    ("tau1_rigid", "tau1_flex", 4),
    ("tau2_rigid", "tau2_flex", 5),
    ("w_max", "w_mid", 6),
];
/// The contact intervals' rank: kept first.
const CONTACT_RANK: u8 = 0;
/// The peaks' rank.
const PEAK_RANK: u8 = 1;

/// One part of the readout: its lines, and its rank (the higher folds
/// first).
struct Part {
    rank: u8,
    lines: Vec<Line<'static>>,
}

/// The words of `items`, `sep` between them, as lines of at most `w`
/// characters (continuation lines indented by two spaces), never breaking
/// an item where it fits a line. At most `max_lines` lines: where items are
/// left over, the last line says how many (`+2 more`).
pub(crate) fn wrap_items(items: &[String], sep: &str, w: usize, max_lines: usize) -> Vec<String> {
    let mut lines: Vec<Vec<&str>> = Vec::new();
    for item in items {
        let fits = lines.last().is_some_and(|l| {
            let used: usize = l.iter().map(|s| s.chars().count()).sum::<usize>()
                + sep.chars().count() * l.len()
                + if lines.len() > 1 { 2 } else { 0 };
            used + item.chars().count() <= w
        });
        match lines.last_mut() {
            Some(l) if fits => l.push(item),
            _ => lines.push(vec![item]),
        }
    }
    let join = |k: usize, l: &[&str]| {
        let indent = if k > 0 { "  " } else { "" };
        format!("{indent}{}", l.join(sep))
    };
    let max_lines = max_lines.max(1);
    if lines.len() <= max_lines {
        return lines
            .iter()
            .enumerate()
            .map(|(k, l)| fit(&join(k, l), w))
            .collect();
    }
    // fold: the first max_lines lines, the last one ending with how many
    // items are not shown
    let mut shown: Vec<Vec<&str>> = lines[..max_lines].to_vec();
    let total = items.len();
    loop {
        let count: usize = shown.iter().map(Vec::len).sum();
        let more = format!("+{} more", total - count);
        let k = shown.len() - 1;
        let last = &mut shown[k];
        let text = if last.is_empty() {
            join(k, &[&more])
        } else {
            format!("{}{sep}{more}", join(k, last))
        };
        if text.chars().count() <= w || last.is_empty() {
            let mut out: Vec<String> = shown[..k]
                .iter()
                .enumerate()
                .map(|(j, l)| fit(&join(j, l), w))
                .collect();
            out.push(fit(&text, w));
            return out;
        }
        last.pop();
    }
}

/// A pair of output series at sample `i`, for an inner width `w`.
fn pair(app: &App, a: &Output, b: &Output, i: usize, w: usize, key: Style) -> Line<'static> {
    let value = |o: &Output| {
        o.at(&app.results.solution, i)
            .map_or_else(|| "–".to_string(), sig3)
    };
    // "tip y" after "tip x" reads as "y"
    let first_word = a.label.split(' ').next().unwrap_or("");
    let b_label = b
        .label
        .strip_prefix(first_word)
        .and_then(|rest| rest.strip_prefix(' '))
        .unwrap_or(b.label);
    let spans = if w >= WIDE {
        vec![
            Span::styled(format!("{:<6}", a.label), key),
            Span::raw(format!("{:>7} ", value(a))),
            Span::styled(format!("{:<4}", a.unit), key),
            Span::styled(format!("{b_label:<5}"), key),
            Span::raw(format!("{:>7} ", value(b))),
            Span::styled(b.unit.to_string(), key),
        ]
    } else {
        // narrow: one unit at the end where both have it
        let a_unit = if a.unit == b.unit {
            String::new()
        } else {
            format!(" {}", a.unit)
        };
        let spans = vec![
            Span::styled(format!("{:<6}", a.label), key),
            Span::raw(format!(" {:>6}", value(a))),
            Span::styled(format!("{a_unit} "), key),
            Span::styled(format!("{b_label:<5}"), key),
            Span::raw(format!(" {:>6}", value(b))),
            Span::styled(format!(" {}", b.unit), key),
        ];
        if Line::from(spans.clone()).width() <= w {
            spans
        } else {
            // long values: single spaces
            vec![
                Span::styled(a.label.to_string(), key),
                Span::raw(format!(" {}", value(a))),
                Span::styled(format!("{a_unit} "), key),
                Span::styled(b_label.to_string(), key),
                Span::raw(format!(" {}", value(b))),
                Span::styled(format!(" {}", b.unit), key),
            ]
        }
    };
    let line = Line::from(spans);
    if line.width() <= w {
        line
    } else {
        Line::styled(fit(&line.to_string(), w), key)
    }
}

/// The contact intervals as items (`0.0000–0.5569 s,`), the first with
/// `contact:` before it, each but the last with its comma.
fn contact_items(app: &App, w: usize) -> Vec<String> {
    let intervals = &app.results.solution.summary.contact_intervals;
    if intervals.is_empty() {
        let long = "contact: none (never in contact)";
        let short = if long.chars().count() <= w {
            long
        } else {
            "never in contact"
        };
        return vec![short.to_string()];
    }
    intervals
        .iter()
        .enumerate()
        .map(|(k, (a, b))| {
            let comma = if k + 1 < intervals.len() { "," } else { "" };
            let iv = format!("{a:.4}–{b:.4} s{comma}");
            if k == 0 {
                format!("contact: {iv}")
            } else {
                iv
            }
        })
        .collect()
}

/// The peaks as items that are not broken apart (the torques, flexible or
/// rigid, in two where one line of `w` columns cannot hold them).
fn peak_items(app: &App, w: usize) -> Vec<String> {
    let sm = &app.results.solution.summary;
    // the flexible torques where the flexible model is on, else the rigid
    let (which, t1, t2) = if app.results.solved_params.flex.enabled {
        ("flex", &sm.peak_tau1_flex, &sm.peak_tau2_flex)
    } else {
        ("rigid", &sm.peak_tau1_rigid, &sm.peak_tau2_rigid)
    };
    let mut items = vec![format!("peak F {} N", sig3(sm.peak_force.value))];
    let torques = format!("{which} τ1 {} τ2 {} N·m", sig3(t1.value), sig3(t2.value));
    if torques.chars().count() + 2 <= w {
        items.push(torques);
    } else {
        items.push(format!("{which} τ1 {}", sig3(t1.value)));
        items.push(format!("τ2 {} N·m", sig3(t2.value)));
    }
    items
}

/// Every part of the readout at inner width `w`, in drawing order, with
/// the contact intervals folded to at most `contact_lines` lines.
fn parts(app: &App, w: usize, contact_lines: usize, theme: &Theme) -> Vec<Part> {
    let i = app.cursor_index();
    let key = theme.dim();
    let mut out: Vec<Part> = READOUT_PAIRS
        .iter()
        .filter_map(|(a, b, rank)| {
            let (a, b) = (output(a)?, output(b)?);
            Some(Part {
                rank: *rank,
                lines: vec![pair(app, a, b, i, w, key)],
            })
        })
        .collect();
    let styled = |v: Vec<String>| v.into_iter().map(|l| Line::styled(l, key)).collect();
    out.push(Part {
        rank: CONTACT_RANK,
        lines: styled(wrap_items(&contact_items(app, w), " ", w, contact_lines)),
    });
    out.push(Part {
        rank: PEAK_RANK,
        lines: styled(wrap_items(&peak_items(app, w), " ", w, usize::MAX)),
    });
    out
}

/// The readout's lines for a box with `rows` lines of `w` columns inside:
/// every part where they fit, else the parts of lowest rank, in drawing
/// order.
pub(crate) fn lines(app: &App, w: usize, rows: usize, theme: &Theme) -> Vec<Line<'static>> {
    let all = parts(app, w, usize::MAX, theme);
    let peak_lines = all
        .iter()
        .find(|p| p.rank == PEAK_RANK)
        .map_or(0, |p| p.lines.len());
    let contact_lines = all
        .iter()
        .find(|p| p.rank == CONTACT_RANK)
        .map_or(0, |p| p.lines.len());
    // the intervals leave room for the peaks, folded if they must
    let contact_room = rows.saturating_sub(peak_lines).max(1);
    let parts = if contact_lines > contact_room {
        parts(app, w, contact_room, theme)
    } else {
        all
    };
    let mut order: Vec<usize> = (0..parts.len()).collect();
    order.sort_by_key(|&k| parts[k].rank);
    let mut keep = vec![false; parts.len()];
    let mut budget = rows;
    for k in order {
        let n = parts[k].lines.len();
        if n <= budget {
            keep[k] = true;
            budget -= n;
        }
    }
    parts
        .into_iter()
        .zip(keep)
        .filter(|(_, k)| *k)
        .flat_map(|(p, _)| p.lines)
        .collect()
}

/// Rows (borders included) the whole readout takes `width` columns wide.
pub(crate) fn full_height(app: &App, width: u16) -> u16 {
    if app.results.solution.series.is_empty() {
        return MIN_HEIGHT;
    }
    let w = usize::from(width.saturating_sub(2));
    let theme = Theme::new(app.ui.color);
    let n: usize = parts(app, w, usize::MAX, &theme)
        .iter()
        .map(|p| p.lines.len())
        .sum();
    u16::try_from(n + 2).unwrap_or(u16::MAX)
}

/// The title: the time at the cursor and the contact state there, as
/// long as fits in `w` columns.
fn title(app: &App, w: usize, theme: &Theme) -> Line<'static> {
    let s = &app.results.solution.series;
    let i = app.cursor_index();
    let t = s.t.get(i).copied().unwrap_or(0.0);
    let contact = s.contact.get(i).copied().unwrap_or(false);
    // a gap of exactly 0 (rx = 1.3 m at t = 0) is neither: it touches
    let touching = !contact && s.gap.get(i).is_some_and(|&g| g == 0.0);
    let (state, style) = if contact {
        ("in contact", theme.ok())
    } else if touching {
        ("touching (F = 0)", theme.ok())
    } else {
        ("separated", theme.band())
    };
    let heads = [
        format!(" At t = {t:.4} s: "),
        format!(" t = {t:.4} s: "),
        format!(" t {t:.3} s: "),
    ];
    match heads
        .iter()
        .find(|h| h.chars().count() + state.chars().count() < w)
    {
        Some(head) => Line::from(vec![
            Span::styled(head.clone(), theme.title(false)),
            Span::styled(state, style),
            Span::raw(" "),
        ]),
        None => Line::styled(fit(&format!("{}{state} ", heads[2]), w), theme.title(false)),
    }
}

/// Draw the readout in `rect`.
pub fn render(app: &App, rect: Rect, theme: &Theme, buf: &mut Buffer) {
    let mut block = Block::default()
        .borders(Borders::ALL)
        .border_style(theme.dim());
    if app.results.solution.series.is_empty() {
        block
            .title(Span::styled(" At the cursor ", theme.title(false)))
            .render(rect, buf);
        return;
    }
    let w = usize::from(rect.width.saturating_sub(2));
    let rows = usize::from(rect.height.saturating_sub(2));
    block = block.title(title(app, w, theme));
    Paragraph::new(lines(app, w, rows, theme))
        .block(block)
        .render(rect, buf);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tui::app::ColorMode;

    fn text(lines: &[Line<'_>]) -> Vec<String> {
        lines.iter().map(Line::to_string).collect()
    }

    fn app(id: &str, t: f64) -> App {
        let mut a = App::with_preset(id).unwrap();
        a.ui.cursor_t = t;
        a.ui.color = ColorMode::None;
        a
    }

    #[test]
    fn everything_is_shown_where_there_is_room() {
        let a = app("fig4d", 1.0);
        let theme = Theme::new(a.ui.color);
        let l = text(&lines(&a, 34, 20, &theme));
        assert_eq!(l.len(), 7 + 2 + 2, "{l:#?}");
        assert_eq!(l[0], "θ1      0.503 rad θ2     0.500 rad");
        assert_eq!(l[7], "contact: 0.0000–0.5569 s,");
        assert_eq!(l[8], "  1.5238–2.0000 s");
        assert_eq!(l[9], "peak F 100.0 N");
        assert_eq!(l[10], "  flex τ1 60.3 τ2 30.6 N·m");
        assert_eq!(full_height(&a, 36), 13);
    }

    #[test]
    fn folding_keeps_the_intervals_and_peaks_and_drops_the_least_first() {
        let a = app("gentle-contact", 0.0);
        let theme = Theme::new(a.ui.color);
        // 80x24 with the Link panel open: four rows of 30 columns
        let l = text(&lines(&a, 30, 4, &theme));
        assert_eq!(
            l,
            [
                "gap     0.000 m F_n    0.000 N",
                "contact: 0.8218–2.0000 s",
                "peak F 4.07 N",
                "  flex τ1 5.31 τ2 2.07 N·m",
            ]
        );
        // one row more: the joint angles come back, in their place
        let l = text(&lines(&a, 30, 5, &theme));
        assert!(l[0].starts_with("θ1"), "{l:#?}");
        assert!(l[1].starts_with("gap"), "{l:#?}");
        // the force components go first, then the tip position
        let l = text(&lines(&a, 30, 9, &theme));
        assert!(!l.iter().any(|s| s.starts_with("F x")), "{l:#?}");
        assert!(l.iter().any(|s| s.starts_with("tip")), "{l:#?}");
        let l = text(&lines(&a, 30, 8, &theme));
        assert!(!l.iter().any(|s| s.starts_with("tip")), "{l:#?}");
        assert!(l.iter().any(|s| s.starts_with("w_max")), "{l:#?}");
    }

    #[test]
    fn no_line_is_wider_than_the_box_and_the_title_fits() {
        for id in ["fig3a", "fig4d", "fig5d", "gentle-contact", "free-motion"] {
            for t in [0.0, 0.7, 2.0] {
                let a = app(id, t);
                let theme = Theme::new(a.ui.color);
                for w in 30..50 {
                    for rows in 4..14 {
                        let l = lines(&a, w, rows, &theme);
                        assert!(l.len() <= rows, "{id} {w}x{rows}");
                        for line in &l {
                            assert!(line.width() <= w, "{id} {w}: {line}");
                        }
                        let s = text(&l).join("\n");
                        assert!(s.contains("contact"), "{id} {w}x{rows}: {s}");
                        assert!(s.contains("peak"), "{id} {w}x{rows}: {s}");
                    }
                    assert!(title(&a, w, &theme).width() <= w, "{id} {w}");
                }
            }
        }
    }

    #[test]
    fn a_value_never_runs_into_its_label() {
        // fig4d at t = 0: negative torques and deflections of six characters
        let a = app("fig4d", 0.0);
        let theme = Theme::new(a.ui.color);
        for w in [30, 34, 38, 46] {
            for l in text(&lines(&a, w, 20, &theme)) {
                for label in [
                    "θ1", "θ2", "rig", "flex", "w_max", "w_mid", "gap", "F_n", "y",
                ] {
                    if let Some(k) = l.find(label) {
                        let next = l[k + label.len()..].chars().next();
                        assert!(next.is_none_or(|c| c == ' ' || c == ':'), "{w}: {l:?}");
                    }
                }
            }
        }
    }

    #[test]
    fn the_title_gives_the_time_and_the_contact_state() {
        let a = app("fig3a", 0.0);
        let theme = Theme::new(a.ui.color);
        assert_eq!(
            title(&a, 36, &theme).to_string(),
            " At t = 0.0000 s: touching (F = 0) "
        );
        assert_eq!(
            title(&a, 34, &theme).to_string(),
            " t = 0.0000 s: touching (F = 0) "
        );
        assert_eq!(
            title(&a, 30, &theme).to_string(),
            " t 0.000 s: touching (F = 0) "
        );
        let a = app("fig4d", 1.0);
        assert_eq!(
            title(&a, 30, &theme).to_string(),
            " At t = 1.0000 s: separated "
        );
    }

    #[test]
    fn many_intervals_fold_to_a_count() {
        let items: Vec<String> = (0..6).map(|k| format!("{k}.0000–{k}.5000 s,")).collect();
        let l = wrap_items(&items, " ", 40, 2);
        assert_eq!(l.len(), 2);
        assert!(l[1].ends_with("more"), "{l:?}");
        assert!(l.iter().all(|s| s.chars().count() <= 40), "{l:?}");
        let shown = l.join(" ").matches("–").count();
        assert!(l[1].contains(&format!("+{} more", 6 - shown)), "{l:?}");
        // all of them where the lines suffice
        assert_eq!(wrap_items(&items, " ", 40, 10).len(), 3);
    }
}
