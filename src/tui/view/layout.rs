//! Where each part of the screen goes, as a pure function of the terminal's
//! size and the state; the drawing code and the mouse hit-test both use it,
//! so a click lands on what is drawn.

use super::readout;
use crate::params::Panel;
use crate::tui::app::{panel_len, App, ChartId, Mode, View, Zoom, PANELS};
use ratatui::layout::Rect;

/// Smallest usable terminal width.
pub const MIN_WIDTH: u16 = 80;
/// Smallest usable terminal height.
pub const MIN_HEIGHT: u16 = 24;
/// Width of the y-axis labels of every chart (they are padded to it, so the
/// plot's position is known).
pub const Y_LABEL_WIDTH: u16 = 6;
/// Rows of the status bar.
pub const STATUS_HEIGHT: u16 = 2;
/// Fewest rows the schematic is drawn in.
const SCHEMATIC_MIN_HEIGHT: u16 = 6;
/// Rows the schematic under the panels is given where the readout can
/// fold to leave them.
const SCHEMATIC_WANT: u16 = 10;

/// One panel's place.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PanelArea {
    /// Index into [`PANELS`].
    pub index: usize,
    /// Its rectangle (one row when collapsed).
    pub rect: Rect,
    /// Shown as one summary line because there is no room for its fields.
    pub collapsed: bool,
    /// One of a column of panels shown whole, each one's bottom border the
    /// next one's top (the last one's the column's foot).
    pub joined: bool,
}

/// The rows a panel needs inside its border: its fields (the Flexible
/// panel's line of the arm's lowest frequency is in its title, so that its
/// fields, `flex.preactuation_s` the last, fit in 120×40).
pub fn panel_rows(p: Panel) -> u16 {
    panel_len(p) as u16
}

/// The places of every part of the screen.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Screen {
    /// The terminal is smaller than [`MIN_WIDTH`] × [`MIN_HEIGHT`].
    pub too_small: bool,
    /// The editable panels.
    pub panels: Vec<PanelArea>,
    /// The charts shown.
    pub charts: Vec<(ChartId, Rect)>,
    /// The arm schematic, if shown.
    pub schematic: Option<Rect>,
    /// The values at the cursor, if shown apart from the charts.
    pub readout: Option<Rect>,
    /// A compare view or the forward check (right of the panels) or the
    /// heat map (the whole screen above the status bar), in place of the
    /// charts, the arm and the readout.
    pub view: Option<Rect>,
    /// The full-width room under the panels that a compare view (the four
    /// alphas, edited against loaded) also takes where the panels are
    /// folded (below 120×40): its charts go on beside the panels and on
    /// under them.
    pub view_below: Option<Rect>,
    /// The status bar.
    pub status: Rect,
}

/// Most rows the panels take beside a compare view that also goes under
/// them (the focused panel scrolls).
const PANELS_OVER_VIEW: u16 = 12;
/// Fewest rows under the panels worth a compare view's charts.
const VIEW_BELOW_MIN: u16 = 8;

/// Lay out a screen of `area` for `app`.
pub fn screen(area: Rect, app: &App) -> Screen {
    if area.width < MIN_WIDTH || area.height < MIN_HEIGHT {
        return Screen {
            too_small: true,
            ..Screen::default()
        };
    }
    let main_h = area.height - STATUS_HEIGHT;
    let status = Rect::new(area.x, area.y + main_h, area.width, STATUS_HEIGHT);
    let left_w = if area.width >= 110 {
        40
    } else if area.width >= 96 {
        36
    } else {
        32
    };
    let left = Rect::new(area.x, area.y, left_w, main_h);
    let right = Rect::new(area.x + left_w, area.y, area.width - left_w, main_h);
    // the heat map takes the keys the panels would, so it takes their room
    // too; a compare view and the forward check are beside the panels,
    // whose edits they follow
    match app.ui.view {
        View::HeatMap => {
            return Screen {
                view: Some(Rect::new(area.x, area.y, area.width, main_h)),
                status,
                ..Screen::default()
            }
        }
        v if v.beside_panels() => {
            let (panels, spare) = panel_areas(left, app, 0);
            // where the panels are folded, a compare view's charts also
            // take the full width under them, the panels at most
            // PANELS_OVER_VIEW rows high (a stable place as the focus moves)
            let folded = panels.iter().any(|p| p.collapsed);
            if matches!(v, View::Alphas | View::Loaded)
                && folded
                && main_h >= PANELS_OVER_VIEW + VIEW_BELOW_MIN
            {
                let reserve = main_h - PANELS_OVER_VIEW;
                let (panels, _) = panel_areas(left, app, reserve);
                let top = PANELS_OVER_VIEW;
                if panels.iter().all(|p| p.rect.bottom() <= area.y + top) {
                    return Screen {
                        panels,
                        view: Some(Rect::new(right.x, right.y, right.width, top)),
                        view_below: Some(Rect::new(area.x, area.y + top, area.width, main_h - top)),
                        status,
                        ..Screen::default()
                    };
                }
            }
            let _ = spare;
            return Screen {
                panels,
                view: Some(right),
                status,
                ..Screen::default()
            };
        }
        _ => {}
    }

    // the readout goes at the bottom of the right side where that is tall
    // enough, else under the panels, which leave it room for that
    let strip = right.height >= 30;
    let readout_left = match app.ui.zoom {
        Zoom::Grid | Zoom::Schematic => !strip,
        _ => true,
    };
    let reserve = if readout_left { readout::MIN_HEIGHT } else { 0 };
    let (panels, spare) = panel_areas(left, app, reserve);
    let (mut charts, mut schematic, mut readout) = (Vec::new(), None, None);
    let chart_of = |z: Zoom| match z {
        Zoom::Force => Some(ChartId::Force),
        Zoom::Tau1 => Some(ChartId::Tau1),
        Zoom::Tau2 => Some(ChartId::Tau2),
        Zoom::Deflection => Some(ChartId::Deflection),
        _ => None,
    };
    match app.ui.zoom {
        Zoom::Grid => {
            let chart_h = if strip {
                // the schematic beside the readout where both have room,
                // else the readout alone (the schematic under the panels)
                let both = right.width >= 2 * 32;
                let sch_h = if both {
                    (right.height * 36 / 100).clamp(10, 16)
                } else {
                    readout::full_height(app, right.width)
                        .min(right.height * 36 / 100)
                        .max(readout::MIN_HEIGHT)
                };
                let y = right.y + right.height - sch_h;
                if both {
                    let rw = 36.min(right.width / 2);
                    let sw = right.width - rw;
                    schematic = Some(Rect::new(right.x, y, sw, sch_h));
                    readout = Some(Rect::new(right.x + sw, y, rw, sch_h));
                } else {
                    readout = Some(Rect::new(right.x, y, right.width, sch_h));
                }
                right.height - sch_h
            } else {
                right.height
            };
            let (hw, hh) = (right.width / 2, chart_h / 2);
            let ids = [
                ChartId::Force,
                ChartId::Tau1,
                ChartId::Tau2,
                ChartId::Deflection,
            ];
            for (k, id) in ids.into_iter().enumerate() {
                let (cx, cy) = ((k % 2) as u16, (k / 2) as u16);
                let x = right.x + cx * hw;
                let y = right.y + cy * hh;
                let w = if cx == 0 { hw } else { right.width - hw };
                let h = if cy == 0 { hh } else { chart_h - hh };
                charts.push((id, Rect::new(x, y, w, h)));
            }
        }
        Zoom::Schematic => {
            if strip {
                let rh = readout::full_height(app, right.width)
                    .min(right.height / 2)
                    .max(readout::MIN_HEIGHT);
                schematic = Some(Rect::new(right.x, right.y, right.width, right.height - rh));
                readout = Some(Rect::new(
                    right.x,
                    right.y + right.height - rh,
                    right.width,
                    rh,
                ));
            } else {
                schematic = Some(right);
            }
        }
        z => {
            if let Some(id) = chart_of(z) {
                charts.push((id, right));
            }
        }
    }
    // under the panels: the readout if it has no place yet, then the
    // schematic if it has none and there is room left
    if let Some(r) = spare {
        let mut rest = Some(r);
        if readout.is_none() && r.height >= readout::MIN_HEIGHT {
            let full = readout::full_height(app, r.width);
            // the arm wants SCHEMATIC_WANT rows: the readout folds its
            // least parts to leave them, where it keeps its own least
            let fold_to = r.height.saturating_sub(SCHEMATIC_WANT);
            let h = if r.height >= full + SCHEMATIC_WANT {
                Some(full)
            } else if fold_to >= readout::MIN_HEIGHT + 2 {
                Some(fold_to)
            } else if r.height >= full + SCHEMATIC_MIN_HEIGHT {
                Some(full)
            } else {
                None
            };
            if let (true, Some(h)) = (schematic.is_none(), h) {
                readout = Some(Rect::new(r.x, r.y, r.width, h));
                rest = Some(Rect::new(r.x, r.y + h, r.width, r.height - h));
            } else {
                readout = Some(r);
                rest = None;
            }
        }
        if schematic.is_none() {
            schematic = rest.filter(|r| r.height >= SCHEMATIC_MIN_HEIGHT);
        }
    }
    Screen {
        too_small: false,
        panels,
        charts,
        schematic,
        readout,
        view: None,
        view_below: None,
        status,
    }
}

/// The panels' places, and the room left under them (at least `reserve`
/// rows: the focused panel scrolls where it would take them).
///
/// Where every panel fits whole they are one column, each panel's bottom
/// border the next one's top, so that the four panels' fields and the
/// Flexible panel's frequency line fit in 120×40; else every panel but the
/// focused one is one summary line.
fn panel_areas(left: Rect, app: &App, reserve: u16) -> (Vec<PanelArea>, Option<Rect>) {
    let natural: Vec<u16> = PANELS.iter().map(|p| panel_rows(*p) + 2).collect();
    let joined: u16 = natural.iter().map(|h| h - 1).sum::<u16>() + 1;
    let mut y = left.y;
    let mut out = Vec::new();
    let spare =
        |y: u16| (y < left.bottom()).then(|| Rect::new(left.x, y, left.width, left.bottom() - y));
    if joined + reserve <= left.height {
        // rows too few for anything below go to the last panel, so that the
        // column ends where the screen's right side does
        let left_over = left.height - joined;
        let stretch = if reserve == 0 && left_over < SCHEMATIC_MIN_HEIGHT {
            left_over
        } else {
            0
        };
        for (i, h) in natural.iter().enumerate() {
            let h = if i + 1 == natural.len() {
                h + stretch
            } else {
                *h
            };
            out.push(PanelArea {
                index: i,
                rect: Rect::new(left.x, y, left.width, h),
                collapsed: false,
                joined: true,
            });
            y += h - 1;
        }
        return (out, spare(y + 1));
    }
    let others = (PANELS.len() as u16 - 1).min(left.height.saturating_sub(3));
    let focused_nat = natural[app.ui.panel % PANELS.len()];
    // the focused panel at its natural height (plus room for an entry's
    // error), or all the room there is
    let extra = match &app.ui.mode {
        Mode::Editing(ed) if ed.error.is_some() => 3,
        _ => 0,
    };
    let focused_h = left
        .height
        .saturating_sub(others + reserve)
        .max(3)
        .min(focused_nat + extra);
    for i in 0..PANELS.len() {
        let focused = i == app.ui.panel % PANELS.len();
        let h = if focused { focused_h } else { 1 };
        if y + h > left.y + left.height {
            break;
        }
        out.push(PanelArea {
            index: i,
            rect: Rect::new(left.x, y, left.width, h),
            collapsed: !focused,
            joined: false,
        });
        y += h;
    }
    (out, spare(y))
}

/// The first field shown in a panel of `visible` rows holding `len` fields
/// with `selected` highlighted: the selection is always in view.
pub fn scroll_offset(selected: usize, len: usize, visible: usize) -> usize {
    if visible == 0 || len <= visible {
        0
    } else {
        selected.saturating_sub(visible - 1).min(len - visible)
    }
}

/// The plot area of a chart drawn in `rect` (inside its border, right of the
/// y labels and axis, above the x labels and axis) whose value labels fit
/// in [`Y_LABEL_WIDTH`] (the labels of a chart's data:
/// [`super::charts::render`] returns the plot area it drew).
pub fn plot_area(rect: Rect) -> Rect {
    plot_area_with(rect, Y_LABEL_WIDTH.min(rect.width.saturating_sub(2) / 3))
}

/// The plot area of a chart drawn in `rect` with `lab` columns of value
/// labels left of its y axis.
pub fn plot_area_with(rect: Rect, lab: u16) -> Rect {
    let inner = Rect::new(
        rect.x.saturating_add(1),
        rect.y.saturating_add(1),
        rect.width.saturating_sub(2),
        rect.height.saturating_sub(2),
    );
    let x = inner.x + lab + 1;
    Rect::new(
        x,
        inner.y,
        inner.right().saturating_sub(x),
        inner.height.saturating_sub(2),
    )
}

/// What a mouse position is on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Target {
    /// A panel (index into [`PANELS`]) and, if on one, a field of it.
    Field {
        /// The panel.
        panel: usize,
        /// The field's index within the panel.
        field: Option<usize>,
    },
    /// A chart, at this time of its axis as drawn, s.
    Chart(f64),
    /// Anything else.
    Nothing,
}

/// Where the mouse can point, as the frame was drawn: each panel with the
/// rows its fields were drawn on, and each chart with the plot area its
/// time axis spans. Recorded by [`super::render_recorded`]; a click is
/// looked up in the frame the user saw ([`Hits::at`]).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Hits {
    /// Each panel as drawn.
    panels: Vec<PanelHits>,
    /// Each chart's rectangle, its plot area and the time span its axis
    /// shows, s.
    charts: Vec<(Rect, Rect, [f64; 2])>,
}

/// A panel as drawn.
#[derive(Debug, Clone, PartialEq)]
struct PanelHits {
    /// Its rectangle.
    rect: Rect,
    /// Its index into [`PANELS`].
    index: usize,
    /// The rows its fields were drawn on (row, index within the panel;
    /// none while a field is being edited).
    rows: Vec<(u16, usize)>,
}

impl Hits {
    /// Note panel `index` drawn in `rect` with its fields on `rows`.
    pub(super) fn panel(&mut self, rect: Rect, index: usize, rows: Vec<(u16, usize)>) {
        self.panels.push(PanelHits { rect, index, rows });
    }

    /// Note a chart drawn in `rect` with its time axis over `plot`,
    /// showing `span` (s).
    pub(super) fn chart(&mut self, rect: Rect, plot: Rect, span: [f64; 2]) {
        self.charts.push((rect, plot, span));
    }

    /// What is at `(col, row)`.
    pub fn at(&self, col: u16, row: u16) -> Target {
        if let Some(p) = self.panels.iter().find(|p| inside(p.rect, col, row)) {
            let field = p.rows.iter().find(|(y, _)| *y == row).map(|(_, f)| *f);
            return Target::Field {
                panel: p.index,
                field,
            };
        }
        match self.charts.iter().find(|c| inside(c.0, col, row)) {
            Some((_, plot, [t0, t1])) if plot.width > 0 => {
                let frac = (f64::from(col) - f64::from(plot.x) + 0.5) / f64::from(plot.width);
                Target::Chart(t0 + frac.clamp(0.0, 1.0) * (t1 - t0))
            }
            _ => Target::Nothing,
        }
    }
}

fn inside(r: Rect, col: u16, row: u16) -> bool {
    col >= r.x && col < r.right() && row >= r.y && row < r.bottom()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_panel_fits_at_120x40_and_collapses_at_80x24() {
        let app = App::with_preset("fig3a").unwrap();
        let s = screen(Rect::new(0, 0, 120, 40), &app);
        assert!(s.panels.iter().all(|p| !p.collapsed));
        assert_eq!(s.panels.len(), 4);
        assert!(s.schematic.is_some());
        let s = screen(Rect::new(0, 0, 80, 24), &app);
        assert_eq!(s.panels.iter().filter(|p| p.collapsed).count(), 3);
        assert_eq!(s.charts.len(), 4);
        assert!(screen(Rect::new(0, 0, 79, 24), &app).too_small);
    }

    #[test]
    fn at_120x40_the_panels_share_their_borders_and_fill_the_column() {
        let app = App::with_preset("fig4d").unwrap();
        let s = screen(Rect::new(0, 0, 120, 40), &app);
        for pair in s.panels.windows(2) {
            assert_eq!(pair[1].rect.y, pair[0].rect.bottom() - 1, "{pair:?}");
        }
        // every field and the frequency line have their rows
        for pa in &s.panels {
            assert!(pa.joined && !pa.collapsed);
            assert!(pa.rect.height >= panel_rows(PANELS[pa.index]) + 2, "{pa:?}");
        }
        assert_eq!(s.panels[3].rect.bottom(), 40 - STATUS_HEIGHT);
        // a click on the third row is on the third field, one on the last
        // row on the last field (the pre-actuation)
        let flex = s.panels[3].rect;
        let area = Rect::new(0, 0, 120, 40);
        let mut buf = ratatui::buffer::Buffer::empty(area);
        let hits = super::super::render_recorded(
            &app,
            area,
            &mut buf,
            crate::tui::theme::Capabilities::FULL,
        );
        assert_eq!(
            hits.at(flex.x + 2, flex.bottom() - 2),
            Target::Field {
                panel: 3,
                field: Some(panel_len(Panel::Flexible) - 1)
            }
        );
        assert_eq!(
            hits.at(flex.x + 2, flex.y + 3),
            Target::Field {
                panel: 3,
                field: Some(2)
            }
        );
    }

    #[test]
    fn the_readout_has_a_place_at_every_size_and_nothing_overlaps() {
        use crate::tui::app::Editor;
        let zooms = [
            Zoom::Grid,
            Zoom::Force,
            Zoom::Tau1,
            Zoom::Tau2,
            Zoom::Deflection,
            Zoom::Schematic,
        ];
        let mut app = App::with_preset("fig4d").unwrap();
        for w in [80, 81, 90, 95, 96, 99, 100, 109, 110, 120, 160, 250] {
            for h in [24, 25, 28, 30, 31, 32, 40, 42, 50, 70] {
                for zoom in zooms {
                    for panel in 0..PANELS.len() {
                        for error in [false, true] {
                            app.ui.zoom = zoom;
                            app.ui.panel = panel;
                            app.ui.mode = if error {
                                Mode::Editing(Editor {
                                    field: 0,
                                    text: "x".into(),
                                    error: Some("refused".into()),
                                    replace: false,
                                })
                            } else {
                                Mode::Normal
                            };
                            let area = Rect::new(0, 0, w, h);
                            let s = screen(area, &app);
                            let at = format!("{w}x{h} {zoom:?} panel {panel} error {error}");
                            let r = s.readout.unwrap_or_else(|| panic!("{at}: no readout"));
                            assert!(r.height >= readout::MIN_HEIGHT, "{at}: {r:?}");
                            assert!(r.width >= readout::MIN_INNER_WIDTH + 2, "{at}: {r:?}");
                            // a joined panel's bottom border is the next
                            // one's top: that row alone is shared
                            let mut rects: Vec<Rect> = s
                                .panels
                                .iter()
                                .enumerate()
                                .map(|(k, p)| {
                                    let shared = p.joined && k + 1 < s.panels.len();
                                    Rect {
                                        height: p.rect.height - u16::from(shared),
                                        ..p.rect
                                    }
                                })
                                .collect();
                            rects.extend(s.charts.iter().map(|c| c.1));
                            rects.extend(s.schematic);
                            rects.push(r);
                            rects.push(s.status);
                            for (k, a) in rects.iter().enumerate() {
                                assert!(area.contains(a.as_position()), "{at}: {a:?}");
                                assert!(a.right() <= area.right() && a.bottom() <= area.bottom());
                                for b in &rects[k + 1..] {
                                    assert!(!a.intersects(*b), "{at}: {a:?} and {b:?}");
                                }
                            }
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn the_readout_is_beside_the_charts_where_they_leave_room_and_under_the_panels_else() {
        let app = App::with_preset("gentle-contact").unwrap();
        // 120x40: below the charts, beside the drawing
        let s = screen(Rect::new(0, 0, 120, 40), &app);
        let (r, sch) = (s.readout.unwrap(), s.schematic.unwrap());
        assert!(r.x >= 40 && r.y == sch.y, "{r:?} {sch:?}");
        // 100x30 and 80x24: under the panels (the drawing where room is left)
        for (w, h) in [(100, 30), (80, 24)] {
            let s = screen(Rect::new(0, 0, w, h), &app);
            let r = s.readout.unwrap();
            assert_eq!(r.x, 0, "{w}x{h}");
            let last = s.panels.last().unwrap().rect;
            assert_eq!(r.y, last.bottom(), "{w}x{h}");
        }
    }

    #[test]
    fn scroll_keeps_selection_visible() {
        assert_eq!(scroll_offset(0, 11, 5), 0);
        assert_eq!(scroll_offset(10, 11, 5), 6);
        assert_eq!(scroll_offset(4, 11, 5), 0);
        assert_eq!(scroll_offset(5, 11, 5), 1);
    }
}
