//! Where things go: the cells of a view and their world → px map
//! ([`Cell`], [`layout`]), and the overlay text's lines and boxes
//! ([`TextBox`], [`flow`], [`text_layout`]).

use umirope_harness::backend::Snapshot;
use umirope_harness::spec::{RopeSpec, Scene, View};

use super::canvas::{Canvas, Rect};
use super::font::GLYPH;
use super::theme;

/// Line pitch of the overlay text, px.
pub(super) const LINE: i32 = 10;
/// Inner margin of a cell, px.
pub(super) const MARGIN: i32 = 4;

/// One cell of the layout: its pixel rectangle and the world → px map.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cell {
    /// The cell, px.
    pub rect: Rect,
    /// World px → canvas px, uniform.
    pub scale: f64,
    /// The canvas position of the world point `origin`, px.
    pub offset: [f64; 2],
    /// The world point at the top-left of the world rectangle.
    pub origin: [f64; 2],
    /// The world size shown.
    pub extent: [f64; 2],
}

impl Cell {
    fn new(rect: Rect, view: &View) -> Self {
        let ok = |e: f64| e.is_finite() && e > 0.0;
        let (w, h) = (f64::from(rect.w.max(0)), f64::from(rect.h.max(0)));
        let (scale, extent) = if ok(view.extent[0]) && ok(view.extent[1]) {
            ((w / view.extent[0]).min(h / view.extent[1]), view.extent)
        } else {
            // a degenerate extent shows the world 1:1 from the origin
            (1.0, [w, h])
        };
        let offset =
            [f64::from(rect.x) + (w - extent[0] * scale) / 2.0, f64::from(rect.y) + (h - extent[1] * scale) / 2.0];
        Self { rect, scale, offset, origin: view.origin, extent }
    }

    /// World px → canvas px: `offset + (p − origin) · scale`.
    #[must_use]
    pub fn to_px(&self, p: [f64; 2]) -> [f64; 2] {
        [self.offset[0] + (p[0] - self.origin[0]) * self.scale, self.offset[1] + (p[1] - self.origin[1]) * self.scale]
    }

    /// The canvas pixel holding world point `p`.
    #[must_use]
    pub fn to_pixel(&self, p: [f64; 2]) -> [i64; 2] {
        let q = self.to_px(p);
        // `as` saturates (and maps NaN to 0): far-off points stay far off
        [q[0].floor() as i64, q[1].floor() as i64]
    }

    /// The world rectangle in canvas px (rounded outward, within the cell).
    #[must_use]
    pub fn world_rect(&self) -> Rect {
        let a = self.to_px(self.origin);
        let b = self.to_px([self.origin[0] + self.extent[0], self.origin[1] + self.extent[1]]);
        let (x0, y0) = ((a[0].floor() as i32).max(self.rect.x), (a[1].floor() as i32).max(self.rect.y));
        let x1 = (b[0].ceil() as i32).min(self.rect.x + self.rect.w);
        let y1 = (b[1].ceil() as i32).min(self.rect.y + self.rect.h);
        Rect::new(x0, y0, x1 - x0, y1 - y0)
    }
}

/// The cells of `view` for `n` ropes (at least one cell), and, per rope,
/// the index of its cell.
#[must_use]
pub fn layout(view: &View, n: usize) -> (Vec<Cell>, Vec<usize>) {
    let full = |v: u32| i32::try_from(v).unwrap_or(i32::MAX);
    if view.columns == 0 {
        let cell = Cell::new(Rect::new(0, 0, full(view.width), full(view.height)), view);
        return (vec![cell], vec![0; n]);
    }
    let cols = view.columns as usize;
    let rows = n.div_ceil(cols).max(1);
    let cw = full(view.width / view.columns);
    let ch = full(view.height / u32::try_from(rows).unwrap_or(u32::MAX));
    let cells = (0..cols * rows)
        .map(|k| {
            let (c, r) = (i32::try_from(k % cols).unwrap_or(0), i32::try_from(k / cols).unwrap_or(0));
            Cell::new(Rect::new(c.saturating_mul(cw), r.saturating_mul(ch), cw, ch), view)
        })
        .collect();
    (cells, (0..n).collect())
}

/// A label for a rope from its spec: `"<metric> / <solve>"`, e.g.
/// `"Manhattan / Fraction(0.2)"`.
#[must_use]
pub fn default_label(spec: &RopeSpec) -> String {
    format!("{:?} / {}", spec.metric, spec.solve)
}

/// `s` cut to at most `max` chars, ending in `..` when cut.
pub(super) fn fit(s: &str, max: usize) -> String {
    if s.chars().count() <= max {
        s.to_string()
    } else {
        let mut t: String = s.chars().take(max.saturating_sub(2)).collect();
        t.push_str(&"..".chars().take(max).collect::<String>());
        t
    }
}

fn chars_in(px: i32) -> usize {
    usize::try_from(px.max(0) / GLYPH).unwrap_or(0)
}

/// What a line of overlay text is part of.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TextOf {
    /// Rope `i`'s label (one or more lines).
    Label(usize),
    /// Rope `i`'s `m … / L …` line.
    Lengths(usize),
    /// A cell's frame number.
    Frame,
    /// Line group `k` of the viewer's status strip (one or more lines).
    Strip(usize),
}

/// One line of overlay text: where it is drawn and what it says.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TextBox {
    /// Top-left, px.
    pub x: i32,
    /// Top, px.
    pub y: i32,
    /// The text (its glyphs, [`GLYPH`] px each).
    pub text: String,
    /// Its colour.
    pub color: u32,
    /// What it belongs to.
    pub of: TextOf,
    /// Where it must stay (its cell, or the strip).
    pub within: Rect,
}

impl TextBox {
    /// Its pixel box, `[x, x + GLYPH·chars) × [y, y + GLYPH)`.
    #[must_use]
    pub fn rect(&self) -> Rect {
        let n = i32::try_from(self.text.chars().count()).unwrap_or(i32::MAX);
        Rect::new(self.x, self.y, n.saturating_mul(GLYPH), GLYPH)
    }

    /// Paints it.
    pub fn paint(&self, c: &mut Canvas) {
        c.text(self.x, self.y, &self.text, self.color);
    }
}

/// `words` (each kept whole) flowed into lines of at most `first` chars for
/// the first line and `rest` for the others, joined by `sep`. A word longer
/// than its line is cut with `..` (`fit`): only then is text lost.
#[must_use]
pub fn flow<S: AsRef<str>>(words: &[S], sep: &str, first: usize, rest: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for w in words {
        let w = w.as_ref();
        let room = if lines.is_empty() { first } else { rest };
        let need = line.chars().count() + if line.is_empty() { 0 } else { sep.chars().count() } + w.chars().count();
        if !line.is_empty() && need > room {
            lines.push(std::mem::take(&mut line));
        }
        let room = if lines.is_empty() { first } else { rest };
        if line.is_empty() {
            line = fit(w, room);
        } else {
            line.push_str(sep);
            line.push_str(w);
        }
    }
    if !line.is_empty() || lines.is_empty() {
        lines.push(line);
    }
    lines
}

/// The lines of text [`draw`](super::draw) puts over the cells: each rope's label
/// top-left (wrapped at spaces to its cell's width, the first line beside
/// the frame number), the frame number top-right, and each rope's
/// `m <measured> / L <set>` bottom-left.
#[must_use]
pub fn text_layout(scene: &Scene, snaps: &[Snapshot], labels: &[String], frame: u32) -> Vec<TextBox> {
    let (cells, of) = layout(&scene.view, snaps.len());
    let mut out = Vec::new();
    let frame_text = format!("f {frame}");
    let frame_w = GLYPH * i32::try_from(frame_text.len()).unwrap_or(0);
    let mut top = vec![0_i32; cells.len()];
    let mut bottom = vec![0_i32; cells.len()];
    let count: Vec<i32> =
        (0..cells.len()).map(|k| i32::try_from(of.iter().filter(|&&o| o == k).count()).unwrap_or(i32::MAX)).collect();
    let shared: Vec<bool> = count.iter().map(|&n| n > 1).collect();
    for cell in &cells {
        let r = cell.rect;
        let text = frame_text.clone();
        out.push(TextBox {
            x: r.x + r.w - MARGIN - frame_w,
            y: r.y + MARGIN,
            text,
            color: theme::DIM,
            of: TextOf::Frame,
            within: r,
        });
    }
    for (i, s) in snaps.iter().enumerate() {
        let k = of[i];
        let r = cells[k].rect;
        let indent = if shared[k] { LINE } else { 0 };
        let x = r.x + MARGIN + indent;
        let label = labels
            .get(i)
            .filter(|l| !l.is_empty())
            .cloned()
            .or_else(|| scene.ropes.get(i).map(|r| r.name.clone()).filter(|n| !n.is_empty()))
            .or_else(|| scene.ropes.get(i).map(default_label))
            .unwrap_or_else(|| format!("rope {i}"));
        // the first label line of a cell shares its row with the frame number
        let full = chars_in(r.w - 2 * MARGIN - indent);
        let first = if top[k] == 0 { chars_in(r.w - 3 * MARGIN - frame_w - indent) } else { full };
        let words: Vec<&str> = label.split(' ').filter(|w| !w.is_empty()).collect();
        let mut lines = flow(&words, " ", first, full);
        // rows above the cell's block of length lines: a label that needs
        // more is cut there, its last row ending in `..`, never drawn over
        // the lengths or out of the cell
        // (row t's glyphs end at MARGIN + t·LINE + GLYPH; the lengths start
        // at h − MARGIN − GLYPH − (count − 1)·LINE)
        let free = r.h - 2 * MARGIN - 2 * GLYPH - (count[k] - 1) * LINE;
        let rows = if free < 0 { 0 } else { usize::try_from(free / LINE + 1 - top[k]).unwrap_or(0) };
        if lines.len() > rows {
            lines.truncate(rows);
            if let Some(last) = lines.last_mut() {
                let room = if rows == 1 && top[k] == 0 { first } else { full };
                *last = fit(&format!("{last} .."), room);
            }
        }
        for line in lines {
            let y = r.y + MARGIN + top[k] * LINE;
            out.push(TextBox { x, y, text: line, color: theme::TEXT, of: TextOf::Label(i), within: r });
            top[k] += 1;
        }
        let lengths = format!("m {:.2} / L {:.2}", s.measured, s.length);
        // the bottom block lists ropes in the same order as the labels
        let y = r.y + r.h - MARGIN - GLYPH - (count[k] - 1 - bottom[k]) * LINE;
        out.push(TextBox { x, y, text: fit(&lengths, full), color: theme::DIM, of: TextOf::Lengths(i), within: r });
        bottom[k] += 1;
    }
    out
}
