//! A chart's key: each curve's name with its value at the time cursor, and
//! the key to the separation band, placed in the chart's top and bottom
//! border rows. The border is outside the plot, so the key can never cover
//! a curve or the cursor line, wherever they are, at any size.
//!
//! Where it goes: the first curve at the right of the top border (after the
//! title), the other curves at the left of the bottom border, the keys of
//! the marks on the time axis (the separation band, the stretches before and
//! after the motion) at the right of the bottom border. What does not fit
//! where it belongs moves to the bottom row; names shorten (`w_max` → `max`,
//! `rigid` → `rig`), then the
//! markers drawn before names without colours go, before anything is left
//! out; the marks' keys (explained in the help too) shorten, then the band's
//! goes first.

use crate::tui::theme::Theme;
use ratatui::style::Style;
use ratatui::text::{Line, Span};

/// The band's key, long and short.
const BAND_KEYS: [&str; 2] = ["separated", "sep."];

/// The key of the stretches before and after the motion, long to short.
const BEYOND_KEYS: [&str; 3] = ["before/after the motion", "before/after", "pre/post"];

/// A mark on a chart's time axis and its key in the bottom border: the
/// glyph as drawn, then its words, longest first.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Mark {
    /// The glyph drawn on the axis (`▄`, `┄`).
    pub glyph: &'static str,
    /// The glyph's style.
    pub style: Style,
    /// What it means, longest first.
    pub words: &'static [&'static str],
    /// The words' style.
    pub word_style: Style,
    /// True for the mark left out first where the keys do not fit.
    pub first_to_go: bool,
}

impl Mark {
    /// The separation band's key: `▄ separated`.
    pub fn separated(theme: &Theme) -> Mark {
        Mark {
            glyph: "▄",
            style: theme.band(),
            words: &BAND_KEYS,
            word_style: theme.dim(),
            first_to_go: true,
        }
    }

    /// The key of the stretches before and after the motion (the exact
    /// inverse's window): `┄ before/after the motion`.
    pub fn beyond_motion(theme: &Theme) -> Mark {
        Mark {
            glyph: super::charts::BEYOND_GLYPH,
            style: theme.beyond_motion(),
            words: &BEYOND_KEYS,
            word_style: theme.dim(),
            first_to_go: false,
        }
    }
}

/// One entry of the key: a curve's name, its value at the cursor, and how
/// it is drawn.
#[derive(Debug, Clone)]
pub(crate) struct KeyEntry {
    /// The curve's name (e.g. `rigid`, `w_max`).
    pub name: &'static str,
    /// Its value at the cursor, as shown (empty: the name alone).
    pub value: String,
    /// The curve's style.
    pub style: Style,
    /// A glyph drawn before the name to show the curve's marker where
    /// colours do not tell the curves apart (e.g. `•`), if any.
    pub glyph: Option<&'static str>,
}

/// How an entry is written: its name shortened or not, its glyph shown or
/// not.
#[derive(Debug, Clone, Copy)]
struct Form {
    short: bool,
    glyph: bool,
}

/// The forms tried, longest first: names shorten before the glyphs go.
const FORMS: [Form; 4] = [
    Form {
        short: false,
        glyph: true,
    },
    Form {
        short: true,
        glyph: true,
    },
    Form {
        short: false,
        glyph: false,
    },
    Form {
        short: true,
        glyph: false,
    },
];

impl KeyEntry {
    fn name(&self, form: Form) -> &'static str {
        match (form.short, self.name) {
            (false, n) => n,
            (true, "rigid") => "rig",
            (true, n) => n.strip_prefix("w_").unwrap_or(n),
        }
    }

    fn glyph(&self, form: Form) -> Option<&'static str> {
        self.glyph.filter(|_| form.glyph)
    }

    fn width(&self, form: Form) -> usize {
        self.glyph(form).map_or(0, |g| g.chars().count() + 1)
            + self.name(form).chars().count()
            + match self.value.chars().count() {
                0 => 0,
                n => n + 1,
            }
    }

    fn spans(&self, form: Form) -> Vec<Span<'static>> {
        let mut out = Vec::new();
        if let Some(g) = self.glyph(form) {
            out.push(Span::styled(format!("{g} "), self.style));
        }
        out.push(Span::styled(self.name(form), self.style));
        if !self.value.is_empty() {
            out.push(Span::raw(format!(" {}", self.value)));
        }
        out
    }
}

/// Where each part of the key goes: lines for the top border (right
/// aligned) and the bottom border (left and right aligned), each with a
/// space of padding either side; `None` where nothing goes.
#[derive(Debug, Default)]
pub(crate) struct Placed {
    /// After the title, at the right of the top border.
    pub top_right: Option<Line<'static>>,
    /// At the left of the bottom border.
    pub bottom_left: Option<Line<'static>>,
    /// At the right of the bottom border.
    pub bottom_right: Option<Line<'static>>,
}

fn padded(spans: Vec<Span<'static>>) -> Line<'static> {
    let mut out = vec![Span::raw(" ")];
    out.extend(spans);
    out.push(Span::raw(" "));
    Line::from(out)
}

/// Place `entries` and the keys of `marks` (in their order, two spaces
/// apart) in the borders of a chart `width` cells wide whose title takes
/// `title_w` cells of the top border.
pub(crate) fn place_marks(
    entries: &[KeyEntry],
    marks: &[Mark],
    width: u16,
    title_w: usize,
) -> Placed {
    // the border row between the corners
    let room = usize::from(width.saturating_sub(2));
    // after the title, one cell of border, then the part with a space
    // after it (and one before it where there is room)
    let top_pad = |w: usize| {
        if title_w + 1 + w + 2 <= room {
            Some(true)
        } else if title_w + 1 + w < room {
            Some(false)
        } else {
            None
        }
    };
    // the curves on the bottom row, two spaces apart, padded
    let bottom_w = |es: &[KeyEntry], form: Form| {
        if es.is_empty() {
            0
        } else {
            es.iter().map(|e| e.width(form)).sum::<usize>() + 2 * (es.len() - 1) + 2
        }
    };
    let mut chosen = None;
    'search: for form in FORMS {
        // the first curve on top if it fits there, else every curve below
        let arrangements: [(bool, &[KeyEntry]); 2] =
            [(true, entries.get(1..).unwrap_or(&[])), (false, entries)];
        for (first_on_top, bottom) in arrangements {
            let top = if first_on_top {
                match entries.first().map(|e| top_pad(e.width(form))) {
                    Some(Some(lead)) => Some(lead),
                    _ => continue,
                }
            } else {
                None
            };
            if bottom_w(bottom, form) <= room {
                chosen = Some((form, top, bottom));
                break 'search;
            }
        }
    }
    // where no form fits every curve: the shortest, with each curve where
    // it fits (the first on top, the others below) and the rest left out
    // (the readout has every value)
    let fallback = || {
        let form = FORMS[FORMS.len() - 1];
        let top = entries.first().and_then(|e| top_pad(e.width(form)));
        let mut bottom: Vec<KeyEntry> = Vec::new();
        for e in entries.iter().skip(usize::from(top.is_some())) {
            bottom.push(e.clone());
            if bottom_w(&bottom, form) > room {
                bottom.pop();
            }
        }
        (form, top, bottom)
    };
    let (form, top, bottom) = match chosen {
        Some((form, top, bottom)) => (form, top, bottom.to_vec()),
        None => fallback(),
    };
    let bottom = bottom.as_slice();
    let mut placed = Placed {
        top_right: top.and_then(|lead| {
            entries.first().map(|e| {
                let mut spans = if lead {
                    vec![Span::raw(" ")]
                } else {
                    Vec::new()
                };
                spans.extend(e.spans(form));
                spans.push(Span::raw(" "));
                Line::from(spans)
            })
        }),
        bottom_left: (!bottom.is_empty()).then(|| {
            let mut spans = Vec::new();
            for (k, e) in bottom.iter().enumerate() {
                if k > 0 {
                    spans.push(Span::raw("  "));
                }
                spans.extend(e.spans(form));
            }
            padded(spans)
        }),
        bottom_right: None,
    };
    // one cell of border after the curves, then " ▄ word  ┄ words "
    let used = bottom_w(bottom, form);
    let gap = usize::from(used > 0);
    placed.bottom_right = marks_key(marks, room.saturating_sub(used + gap));
    placed
}

/// The keys of `marks` in at most `room` cells, padded: each in its longest
/// words that fit with the others in theirs (shortening them all together),
/// else without the marks that go first.
fn marks_key(marks: &[Mark], room: usize) -> Option<Line<'static>> {
    let mut shown: Vec<&Mark> = marks.iter().collect();
    while !shown.is_empty() {
        let levels = shown.iter().map(|m| m.words.len()).max().unwrap_or(0);
        for level in 0..levels {
            let word = |m: &Mark| m.words[level.min(m.words.len() - 1)];
            // " ▄ word" per mark, two spaces between, a space either side
            let w: usize = shown
                .iter()
                .map(|m| m.glyph.chars().count() + 1 + word(m).chars().count())
                .sum::<usize>()
                + 2 * (shown.len() - 1)
                + 2;
            if w <= room {
                let mut spans = Vec::new();
                for (k, m) in shown.iter().enumerate() {
                    if k > 0 {
                        spans.push(Span::raw("  "));
                    }
                    spans.push(Span::styled(m.glyph, m.style));
                    spans.push(Span::styled(format!(" {}", word(m)), m.word_style));
                }
                return Some(padded(spans));
            }
        }
        match shown.iter().position(|m| m.first_to_go) {
            Some(k) => {
                shown.remove(k);
            }
            None => {
                shown.pop();
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    /// [`place_marks`] with the band's key alone when `band` is Some (the
    /// band's style and the style of its word).
    fn place(
        entries: &[KeyEntry],
        band: Option<(Style, Style)>,
        width: u16,
        title_w: usize,
    ) -> Placed {
        let marks: Vec<Mark> = band
            .map(|(style, word_style)| Mark {
                glyph: "▄",
                style,
                words: &BAND_KEYS,
                word_style,
                first_to_go: true,
            })
            .into_iter()
            .collect();
        place_marks(entries, &marks, width, title_w)
    }

    fn entry(name: &'static str, value: &str) -> KeyEntry {
        KeyEntry {
            name,
            value: value.to_string(),
            style: Style::new(),
            glyph: None,
        }
    }

    fn text(l: &Option<Line<'_>>) -> String {
        l.as_ref().map(|l| l.to_string()).unwrap_or_default()
    }

    #[test]
    fn wide_charts_key_every_curve_and_the_band_in_full() {
        let e = [entry("rigid", "3.48"), entry("flex", "5.54")];
        let p = place(&e, Some((Style::new(), Style::new())), 40, 21);
        assert_eq!(text(&p.top_right), " rigid 3.48 ");
        assert_eq!(text(&p.bottom_left), " flex 5.54 ");
        assert_eq!(text(&p.bottom_right), " ▄ separated ");
    }

    #[test]
    fn narrow_charts_shorten_before_leaving_anything_out() {
        let e = [entry("w_max", "0.024"), entry("w_mid", "0.023")];
        // 80x24: charts 24 wide, title " W [m] " (7 cells)
        let p = place(&e, Some((Style::new(), Style::new())), 24, 7);
        assert_eq!(text(&p.top_right), " w_max 0.024 ");
        assert_eq!(text(&p.bottom_left), " w_mid 0.023 ");
        assert_eq!(text(&p.bottom_right), " ▄ sep. ");
        // a long title: the first curve joins the second at the bottom,
        // with short names, and the band's key is left out
        let p = place(&e, Some((Style::new(), Style::new())), 24, 16);
        assert!(p.top_right.is_none());
        assert_eq!(text(&p.bottom_left), " max 0.024  mid 0.023 ");
        assert!(p.bottom_right.is_none());
        // long values: "rigid" shortens to "rig" to stay on top
        let e = [entry("rigid", "-63.1"), entry("flex", "-63.0")];
        let p = place(&e, None, 24, 10);
        assert_eq!(text(&p.top_right), " rig -63.1 ");
        assert_eq!(text(&p.bottom_left), " flex -63.0 ");
        // and where even that cannot fit, each curve goes where it fits
        let e = [entry("rigid", "-1.23e-5"), entry("flex", "-1.23e-5")];
        let p = place(&e, None, 24, 10);
        assert!(p.top_right.is_none());
        assert_eq!(text(&p.bottom_left), " rig -1.23e-5 ");
        // a title that leaves just the room: the key keeps one cell of
        // border before it instead of a space
        let e = [entry("rigid", "3.48"), entry("flex", "5.54")];
        let p = place(&e, Some((Style::new(), Style::new())), 24, 10);
        assert_eq!(text(&p.top_right), "rigid 3.48 ");
        assert_eq!(text(&p.bottom_left), " flex 5.54 ");
        assert_eq!(text(&p.bottom_right), " ▄ sep. ");
    }

    #[test]
    fn the_band_and_the_stretches_beyond_the_motion_share_the_bottom_right() {
        let theme = Theme::new(crate::tui::app::ColorMode::None);
        let marks = [Mark::separated(&theme), Mark::beyond_motion(&theme)];
        let e = [entry("rigid", "3.48"), entry("flex", "5.54")];
        // a zoomed chart: both in full
        let p = place_marks(&e, &marks, 80, 21);
        assert_eq!(
            text(&p.bottom_right),
            " ▄ separated  ┄ before/after the motion "
        );
        // 120x40: both shortened together
        let p = place_marks(&e, &marks, 40, 21);
        assert_eq!(text(&p.bottom_right), " ▄ sep.  ┄ before/after ");
        // narrower: the band's key goes first, the motion's stays, short
        let p = place_marks(&e, &marks, 26, 10);
        assert_eq!(text(&p.bottom_right), " ┄ pre/post ");
        // 80x24's torque charts: neither fits beside the second curve (the
        // force chart, with room, keys them on the same screen)
        let p = place_marks(&e, &marks, 24, 10);
        assert!(p.bottom_right.is_none());
        let p = place_marks(&e[..1], &marks, 24, 10);
        assert_eq!(text(&p.bottom_right), " ▄ sep.  ┄ pre/post ");
        // alone, in full where it fits
        let p = place_marks(&e, &marks[1..], 40, 21);
        assert_eq!(text(&p.bottom_right), " ┄ before/after ");
        let p = place_marks(&e, &marks[1..], 41, 21);
        assert_eq!(text(&p.bottom_right), " ┄ before/after the motion ");
    }

    #[test]
    fn every_part_fits_its_row() {
        let e = [entry("rigid", "-66.8"), entry("flex", "-1.23e-5")];
        for width in 10..60u16 {
            for title_w in [5, 10, 21, 30] {
                let theme = Theme::new(crate::tui::app::ColorMode::None);
                let marks = [Mark::separated(&theme), Mark::beyond_motion(&theme)];
                let two = place_marks(&e, &marks, width, title_w);
                let left = two.bottom_left.as_ref().map_or(0, Line::width);
                let right = two.bottom_right.as_ref().map_or(0, Line::width);
                assert!(
                    left + usize::from(left > 0 && right > 0) + right <= usize::from(width - 2),
                    "{width} {title_w}: {:?} {:?}",
                    two.bottom_left.as_ref().map(Line::to_string),
                    two.bottom_right.as_ref().map(Line::to_string)
                );
                let p = place(&e, Some((Style::new(), Style::new())), width, title_w);
                let room = usize::from(width - 2);
                let top = p.top_right.as_ref().map_or(0, Line::width);
                if top > 0 {
                    assert!(title_w + 1 + top <= room, "{width} {title_w}");
                }
                let left = p.bottom_left.as_ref().map_or(0, Line::width);
                let gap = usize::from(left > 0);
                let bottom = left + p.bottom_right.as_ref().map_or(0, |l| l.width() + gap);
                assert!(bottom <= room, "{width} {title_w}: {bottom}");
            }
        }
    }
}
