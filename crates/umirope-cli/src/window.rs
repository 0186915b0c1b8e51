//! What the viewer and its play mode share on screen: the fixed 60 Hz
//! step of the window loop, and the status strip under the cells (its
//! groups of words flowed into lines at the window's width).

use std::time::Duration;

use crate::render::{self, Rect, TextBox, TextOf};

/// The fixed step: 60 frames per second of wall time, however fast the
/// display refreshes.
pub const STEP: Duration = Duration::from_nanos(16_666_667);
/// Pitch of the status strip's lines, px.
pub const STRIP_LINE: u32 = 10;

/// Height of a status strip of `rows` lines under the cells, px: 4 px
/// above the first and below the last line's 8 px glyphs, and the ones
/// between [`STRIP_LINE`] apart.
#[must_use]
pub fn strip_height(rows: usize) -> u32 {
    let rows = u32::try_from(rows.max(1)).unwrap_or(u32::MAX / STRIP_LINE);
    8 + STRIP_LINE * (rows - 1) + 8
}

/// The words of one group of the status strip (a status line, the key
/// help), in its colour: each group starts a line and flows on to more
/// lines at the window's width, its words kept whole.
pub type StripGroup = (Vec<String>, u32);

/// The strip's text for a window `width` px wide, its top at `y0`: each
/// group flowed ([`render::flow`]) into lines of `width − 8` px.
#[must_use]
pub fn strip_layout(width: u32, y0: i32, groups: &[StripGroup]) -> Vec<TextBox> {
    let w = i32::try_from(width).unwrap_or(i32::MAX);
    let chars = usize::try_from((w - 8).max(0) / render::GLYPH).unwrap_or(0);
    let within = Rect::new(0, y0, w, i32::MAX / 2);
    let mut out = Vec::new();
    let mut row = 0;
    for (k, (words, color)) in groups.iter().enumerate() {
        for line in render::flow(words, "  ", chars, chars) {
            let y = y0 + 4 + row * i32::try_from(STRIP_LINE).unwrap_or(10);
            out.push(TextBox { x: 4, y, text: line, color: *color, of: TextOf::Strip(k), within });
            row += 1;
        }
    }
    out
}

/// The rows a strip of `groups` takes at `width`.
#[must_use]
pub fn strip_rows(width: u32, groups: &[StripGroup]) -> usize {
    strip_layout(width, 0, groups).len()
}

/// Word by word the longer of two wordings of a strip: lines flowed from
/// it are never fewer than from either (a greedy flow of words no longer,
/// one for one, fits in as few lines).
#[must_use]
pub fn widest(a: &[StripGroup], b: &[StripGroup]) -> Vec<StripGroup> {
    a.iter()
        .zip(b)
        .map(|((wa, c), (wb, _))| {
            let n = wa.len().max(wb.len());
            let pick = |i: usize| {
                let (x, y) = (wa.get(i).map_or("", String::as_str), wb.get(i).map_or("", String::as_str));
                if x.chars().count() >= y.chars().count() { x.to_string() } else { y.to_string() }
            };
            ((0..n).map(pick).collect(), *c)
        })
        .collect()
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// No line of `boxes` leaves its cell or the window, none overlaps
    /// another, and every label and strip group is there whole: its lines,
    /// rejoined, are what was to be said.
    pub(crate) fn assert_text_fits(
        what: &str,
        size: (u32, u32),
        boxes: &[TextBox],
        labels: &[String],
        strip: &[StripGroup],
    ) {
        let window = Rect::new(0, 0, i32::try_from(size.0).unwrap(), i32::try_from(size.1).unwrap());
        for (i, t) in boxes.iter().enumerate() {
            let r = t.rect();
            assert!(window.holds(&r), "{what}: {:?} at {r:?} is cut off by the {size:?} window", t.text);
            assert!(t.within.holds(&r), "{what}: {:?} at {r:?} leaves its place {:?}", t.text, t.within);
            for u in &boxes[..i] {
                assert!(!r.overlaps(&u.rect()), "{what}: {:?} overlaps {:?}", t.text, u.text);
            }
        }
        let joined = |of: TextOf, sep: &str| {
            boxes.iter().filter(|t| t.of == of).map(|t| t.text.as_str()).collect::<Vec<_>>().join(sep)
        };
        for (i, l) in labels.iter().enumerate().filter(|(_, l)| !l.is_empty()) {
            assert_eq!(&joined(TextOf::Label(i), " "), l, "{what}: label {i} cut");
        }
        for (k, (words, _)) in strip.iter().enumerate() {
            assert_eq!(joined(TextOf::Strip(k), "  "), words.join("  "), "{what}: strip line {k} cut");
        }
    }
}
