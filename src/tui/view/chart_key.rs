//! A chart's key: each curve's name with its value at the time cursor, and
//! the key to the separation band, placed in the chart's top and bottom
//! border rows. The border is outside the plot, so the key can never cover
//! a curve or the cursor line, wherever they are, at any size.
//!
//! Where it goes: the first curve at the right of the top border (after the
//! title), the other curves at the left of the bottom border, the band's key
//! at the right of the bottom border. What does not fit where it belongs
//! moves to the bottom row; names shorten (`w_max` → `max`, `rigid` →
//! `rig`), then the
//! markers drawn before names without colours go, before anything is left
//! out; the band's key (explained in the help too) goes first.

use ratatui::style::Style;
use ratatui::text::{Line, Span};

/// The band's key, long and short.
const BAND_KEYS: [&str; 2] = ["separated", "sep."];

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

/// Place `entries` (and the band's key when `band` is Some: the band's
/// style and the style of its word) in the borders of a chart `width` cells
/// wide whose title takes `title_w` cells of the top border.
pub(crate) fn place(
    entries: &[KeyEntry],
    band: Option<(Style, Style)>,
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
    if let Some((band_style, dim)) = band {
        // one cell of border after the curves, then " ▄ word "
        let used = bottom_w(bottom, form);
        let gap = usize::from(used > 0);
        placed.bottom_right = BAND_KEYS
            .iter()
            .find(|word| used + gap + word.chars().count() + 4 <= room)
            .map(|word| {
                padded(vec![
                    Span::styled("▄", band_style),
                    Span::styled(format!(" {word}"), dim),
                ])
            });
    }
    placed
}

#[cfg(test)]
mod tests {
    use super::*;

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
    fn every_part_fits_its_row() {
        let e = [entry("rigid", "-66.8"), entry("flex", "-1.23e-5")];
        for width in 10..60u16 {
            for title_w in [5, 10, 21, 30] {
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
