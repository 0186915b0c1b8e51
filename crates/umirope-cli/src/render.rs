//! The one renderer: scene snapshots drawn into an in-memory RGB [`Canvas`],
//! then encoded as PNG or GIF.
//!
//! Everything that puts a rope on screen goes through [`draw`]: the CLI's
//! PNG and GIF pictures, and the desktop viewer (which blits
//! [`Canvas::pixels`]).
//! Drawing is integer-exact and deterministic: no anti-aliasing, no
//! blending, so the same snapshot always gives the same pixels and every
//! pixel has one of the [`theme`] colours, which lets [`write_gif`] use one
//! fixed palette ([`theme::PALETTE`]) instead of quantising each frame.
//!
//! # Coordinates
//!
//! Canvas coordinates are px, +x right, +y down, with pixel `(i, j)`
//! covering `[i, i+1) × [j, j+1)`; a point at `(x, y)` lights pixel
//! `(⌊x⌋, ⌊y⌋)`. World coordinates (the scene's px) map to a cell by one
//! uniform scale, `p_px = offset + (p − origin) · scale` with
//! `scale = min(cell_w / extent_x, cell_h / extent_y)`, and the world
//! rectangle centred in the cell: when the view's extent has the cell's
//! aspect ratio (as in the shipped scenes) that is exactly
//! `origin..origin+extent → cell`; otherwise the world is letterboxed
//! rather than stretched, so a circle stays a circle and a 45° segment
//! stays at 45° (Manhattan's error is about angles; a stretched picture
//! would lie about it). See [`Cell`].
//!
//! # Layout
//!
//! With `view.columns > 0`, snapshot `i` goes in cell
//! `(i % columns, i / columns)` of a grid of `rows = ⌈n / columns⌉` rows,
//! each cell `⌊width / columns⌋ × ⌊height / rows⌋` px; with `columns == 0`
//! every rope shares one full-picture cell. Each cell shows its label(s)
//! top-left, the frame number top-right, and `m <measured> / L <set>` per
//! rope bottom-left.

use std::io::{self, Write};
use std::path::Path;

use font8x8::legacy::{BASIC_LEGACY, LATIN_LEGACY};

use crate::output::{self, Target};

use umirope_harness::backend::Snapshot;
use umirope_harness::spec::{RopeSpec, Scene, ShapeSpec, View};

/// The colours the renderer draws with (`0x00RRGGBB`): high contrast on a
/// dark background.
pub mod theme {
    /// Outside every world rectangle (and between cells).
    pub const BACKGROUND: u32 = 0x000E_1116;
    /// Inside a cell's world rectangle.
    pub const WORLD: u32 = 0x0016_1B22;
    /// Cell borders.
    pub const BORDER: u32 = 0x0030_363D;
    /// Labels.
    pub const TEXT: u32 = 0x00E6_EDF3;
    /// The overlay (frame number, lengths).
    pub const DIM: u32 = 0x008B_949E;
    /// Fixed points between the ends (pulleys, wrap points).
    pub const POINT: u32 = 0x00D2_A8FF;
    /// A free end.
    pub const FREE_END: u32 = 0x00FF_FFFF;
    /// A locked end (the hook in the wall).
    pub const LOCKED_END: u32 = 0x00FF_5555;
    /// Rope `i` is drawn in `ROPES[i % ROPES.len()]`.
    pub const ROPES: [u32; 6] = [0x00FF_D166, 0x0058_C4F6, 0x0056_D364, 0x00FF_A657, 0x00F7_78BA, 0x0039_D0C0];
    /// Scenery: the inside of solid shapes (dim, under everything else).
    pub const SCENERY: u32 = 0x0026_2D38;
    /// Scenery: outlines and walls.
    pub const SCENERY_EDGE: u32 = 0x004A_5566;
    /// Every colour above, in a fixed order: the GIF palette (new colours
    /// go at the end, so the older ones keep their indices).
    pub const PALETTE: [u32; 16] = [
        BACKGROUND,
        WORLD,
        BORDER,
        TEXT,
        DIM,
        POINT,
        FREE_END,
        LOCKED_END,
        ROPES[0],
        ROPES[1],
        ROPES[2],
        ROPES[3],
        ROPES[4],
        ROPES[5],
        SCENERY,
        SCENERY_EDGE,
    ];
}

/// The colour of rope `i`.
#[must_use]
pub const fn rope_colour(i: usize) -> u32 {
    theme::ROPES[i % theme::ROPES.len()]
}

/// Glyph cell of [`Canvas::text`], px (the font is 8×8).
pub const GLYPH: i32 = 8;
/// Line pitch of the overlay text, px.
const LINE: i32 = 10;
/// Inner margin of a cell, px.
const MARGIN: i32 = 4;
/// Disc radius of a free end, px.
const FREE_R: i32 = 3;
/// Disc radius of a locked end, px.
const LOCKED_R: i32 = 4;
/// Half side of a point's square, px (a 5×5 square).
const POINT_HALF: i32 = 2;

/// An integer pixel rectangle, `[x, x+w) × [y, y+h)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rect {
    /// Left column.
    pub x: i32,
    /// Top row.
    pub y: i32,
    /// Width, px (≤ 0: empty).
    pub w: i32,
    /// Height, px (≤ 0: empty).
    pub h: i32,
}

impl Rect {
    /// `[x, x+w) × [y, y+h)`.
    #[must_use]
    pub const fn new(x: i32, y: i32, w: i32, h: i32) -> Self {
        Self { x, y, w, h }
    }

    /// Whether pixel `(x, y)` is inside.
    #[must_use]
    pub const fn contains(&self, x: i64, y: i64) -> bool {
        x >= self.x as i64
            && y >= self.y as i64
            && x < self.x as i64 + self.w as i64
            && y < self.y as i64 + self.h as i64
    }
}

/// An RGB framebuffer: `pixels[y * width + x]` is `0x00RRGGBB`, row-major,
/// top row first. Every drawing call clips to the canvas (and `*_in` calls
/// to a rectangle too); nothing panics on out-of-range or non-finite input.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Canvas {
    /// Width, px.
    pub width: u32,
    /// Height, px.
    pub height: u32,
    /// `width × height` pixels, `0x00RRGGBB`.
    pub pixels: Vec<u32>,
}

impl Canvas {
    /// A `w × h` canvas filled with `bg`.
    #[must_use]
    pub fn new(w: u32, h: u32, bg: u32) -> Self {
        Self { width: w, height: h, pixels: vec![bg; w as usize * h as usize] }
    }

    /// The whole canvas as a [`Rect`].
    #[must_use]
    pub fn bounds(&self) -> Rect {
        Rect::new(0, 0, i32::try_from(self.width).unwrap_or(i32::MAX), i32::try_from(self.height).unwrap_or(i32::MAX))
    }

    fn index(&self, x: i64, y: i64) -> Option<usize> {
        let (w, h) = (i64::from(self.width), i64::from(self.height));
        ((0..w).contains(&x) && (0..h).contains(&y)).then(|| (y * w + x) as usize)
    }

    /// Pixel `(x, y)`, or `None` outside the canvas.
    #[must_use]
    pub fn get(&self, x: i64, y: i64) -> Option<u32> {
        self.index(x, y).map(|i| self.pixels[i])
    }

    /// Sets pixel `(x, y)`; outside the canvas it does nothing.
    pub fn put(&mut self, x: i64, y: i64, color: u32) {
        if let Some(i) = self.index(x, y) {
            self.pixels[i] = color;
        }
    }

    fn put_in(&mut self, clip: Rect, x: i64, y: i64, color: u32) {
        if clip.contains(x, y) {
            self.put(x, y, color);
        }
    }

    /// A 1 px line from `(x0, y0)` to `(x1, y1)` (px, f64), clipped to the canvas.
    ///
    /// A DDA on the exact endpoints: one pixel per column (x-major) or row
    /// (y-major), sampled at the pixel centre's abscissa clamped to the
    /// segment, so every lit pixel's centre is within `√2 / 2` px of the
    /// segment; both endpoint pixels are always lit.
    pub fn line(&mut self, x0: f64, y0: f64, x1: f64, y1: f64, color: u32) {
        self.line_in(self.bounds(), x0, y0, x1, y1, color);
    }

    /// [`Canvas::line`], clipped to `clip` as well: nothing is drawn outside it.
    pub fn line_in(&mut self, clip: Rect, x0: f64, y0: f64, x1: f64, y1: f64, color: u32) {
        if ![x0, y0, x1, y1].iter().all(|v| v.is_finite()) || clip.w <= 0 || clip.h <= 0 {
            return;
        }
        let min = [f64::from(clip.x), f64::from(clip.y)];
        let max = [min[0] + f64::from(clip.w), min[1] + f64::from(clip.h)];
        let Some(([x0, y0], [x1, y1])) = clip_segment([x0, y0], [x1, y1], min, max) else {
            return;
        };
        let (dx, dy) = (x1 - x0, y1 - y0);
        // plot (u, v) along the major axis u: v = v0 + (u − u0) · dv/du
        let mut run = |u0: f64, v0: f64, du: f64, dv: f64, swap: bool| {
            let (ua, ub) = if du >= 0.0 { (u0, u0 + du) } else { (u0 + du, u0) };
            let slope = if du == 0.0 { 0.0 } else { dv / du };
            for i in (ua.floor() as i64)..=(ub.floor() as i64) {
                let u = (i as f64 + 0.5).clamp(ua, ub);
                let v = (v0 + (u - u0) * slope).floor() as i64;
                let (x, y) = if swap { (v, i) } else { (i, v) };
                self.put_in(clip, x, y, color);
            }
        };
        if dx.abs() >= dy.abs() {
            run(x0, y0, dx, dy, false);
        } else {
            run(y0, x0, dy, dx, true);
        }
        self.put_in(clip, x0.floor() as i64, y0.floor() as i64, color);
        self.put_in(clip, x1.floor() as i64, y1.floor() as i64, color);
    }

    /// A filled convex polygon (px, f64), clipped to `clip`: the pixels
    /// whose centre lies inside it or on its boundary (a scanline at each
    /// row's centre). Nothing is drawn for fewer than 3 vertices or a
    /// non-finite one.
    pub fn fill_convex_in(&mut self, clip: Rect, pts: &[[f64; 2]], color: u32) {
        if pts.len() < 3 || !pts.iter().flatten().all(|v| v.is_finite()) {
            return;
        }
        let (lo, hi) = pts.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| (a.min(p[1]), b.max(p[1])));
        let rows = (lo.floor().max(f64::from(clip.y)) as i64)..=(hi.ceil().min(f64::from(clip.y + clip.h)) as i64);
        for j in rows {
            let yc = j as f64 + 0.5;
            let (mut x0, mut x1) = (f64::INFINITY, f64::NEG_INFINITY);
            for (k, p) in pts.iter().enumerate() {
                let q = pts[(k + 1) % pts.len()];
                if (p[1] <= yc && q[1] > yc) || (q[1] <= yc && p[1] > yc) {
                    let x = p[0] + (yc - p[1]) * (q[0] - p[0]) / (q[1] - p[1]);
                    x0 = x0.min(x);
                    x1 = x1.max(x);
                }
            }
            if x0 > x1 {
                continue;
            }
            let from = ((x0 - 0.5).ceil().max(f64::from(clip.x))) as i64;
            let to = ((x1 - 0.5).floor().min(f64::from(clip.x + clip.w))) as i64;
            for i in from..=to {
                self.put_in(clip, i, j, color);
            }
        }
    }

    /// A filled rectangle `[x, x+w) × [y, y+h)`.
    pub fn fill_rect(&mut self, x: i32, y: i32, w: i32, h: i32, color: u32) {
        let b = self.bounds();
        let (x0, y0) = (x.max(0), y.max(0));
        let (x1, y1) = (x.saturating_add(w).min(b.w), y.saturating_add(h).min(b.h));
        if x0 >= x1 {
            return;
        }
        for yy in y0..y1 {
            let row = yy as usize * self.width as usize;
            self.pixels[row + x0 as usize..row + x1 as usize].fill(color);
        }
    }

    /// A 1 px rectangle outline on the edge pixels of `[x, x+w) × [y, y+h)`.
    pub fn rect(&mut self, x: i32, y: i32, w: i32, h: i32, color: u32) {
        if w <= 0 || h <= 0 {
            return;
        }
        self.fill_rect(x, y, w, 1, color);
        self.fill_rect(x, y + h - 1, w, 1, color);
        self.fill_rect(x, y, 1, h, color);
        self.fill_rect(x + w - 1, y, 1, h, color);
    }

    /// A filled disc of radius `r` px centred on pixel `(cx, cy)`: the
    /// pixels with `dx² + dy² ≤ r² + r` (rounder than `≤ r²` at small r).
    pub fn disc(&mut self, cx: i64, cy: i64, r: i32, color: u32) {
        self.disc_in(self.bounds(), cx, cy, r, color);
    }

    /// [`Canvas::disc`] clipped to `clip`.
    pub fn disc_in(&mut self, clip: Rect, cx: i64, cy: i64, r: i32, color: u32) {
        let r = i64::from(r.max(0));
        for dy in -r..=r {
            for dx in -r..=r {
                if dx * dx + dy * dy <= r * r + r {
                    self.put_in(clip, cx + dx, cy + dy, color);
                }
            }
        }
    }

    /// A filled square of side `2·half + 1` px centred on pixel `(cx, cy)`.
    pub fn dot(&mut self, cx: i64, cy: i64, half: i32, color: u32) {
        self.dot_in(self.bounds(), cx, cy, half, color);
    }

    /// [`Canvas::dot`] clipped to `clip`.
    pub fn dot_in(&mut self, clip: Rect, cx: i64, cy: i64, half: i32, color: u32) {
        let h = i64::from(half.max(0));
        for y in cy - h..=cy + h {
            for x in cx - h..=cx + h {
                self.put_in(clip, x, y, color);
            }
        }
    }

    /// `s` in the 8×8 bitmap font, top-left at `(x, y)`, one glyph per
    /// [`GLYPH`] px; returns the x just past the last glyph. ASCII and
    /// Latin-1 are drawn; any other char is drawn as `?`. Only set bits are
    /// painted (the background shows through).
    pub fn text(&mut self, x: i32, y: i32, s: &str, color: u32) -> i32 {
        let mut pen = x;
        for ch in s.chars() {
            let glyph = glyph(ch);
            for (row, bits) in glyph.iter().enumerate() {
                for col in 0..8 {
                    // the font's least significant bit is the leftmost pixel
                    if bits >> col & 1 == 1 {
                        self.put(i64::from(pen) + col, i64::from(y) + row as i64, color);
                    }
                }
            }
            pen = pen.saturating_add(GLYPH);
        }
        pen
    }

    /// The pixels as packed RGB bytes, `[r, g, b, r, g, b, …]`, row-major.
    #[must_use]
    pub fn to_rgb8(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(self.pixels.len() * 3);
        for &p in &self.pixels {
            out.extend_from_slice(&[(p >> 16) as u8, (p >> 8) as u8, p as u8]);
        }
        out
    }
}

fn glyph(ch: char) -> [u8; 8] {
    let c = ch as usize;
    match c {
        0x20..0x80 => BASIC_LEGACY[c],
        0xA0..0x100 => LATIN_LEGACY[c - 0xA0],
        _ => BASIC_LEGACY[usize::from(b'?')],
    }
}

/// Liang–Barsky: the part of segment `p0 → p1` inside `[min, max]`, or
/// `None`. An endpoint inside the box is returned bit-for-bit unchanged.
fn clip_segment(p0: [f64; 2], p1: [f64; 2], min: [f64; 2], max: [f64; 2]) -> Option<([f64; 2], [f64; 2])> {
    let d = [p1[0] - p0[0], p1[1] - p0[1]];
    let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
    for k in 0..2 {
        // inside ⇔ p·t ≤ q for both edges of axis k
        for (p, q) in [(-d[k], p0[k] - min[k]), (d[k], max[k] - p0[k])] {
            if p == 0.0 {
                if q < 0.0 {
                    return None;
                }
            } else {
                let r = q / p;
                if p < 0.0 {
                    t0 = t0.max(r);
                } else {
                    t1 = t1.min(r);
                }
                if t0 > t1 {
                    return None;
                }
            }
        }
    }
    let at = |t: f64| {
        if t == 0.0 {
            p0
        } else if t == 1.0 {
            p1
        } else {
            [p0[0] + t * d[0], p0[1] + t * d[1]]
        }
    };
    Some((at(t0), at(t1)))
}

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
fn fit(s: &str, max: usize) -> String {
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

impl Rect {
    /// Whether `o` lies wholly inside.
    #[must_use]
    pub const fn holds(&self, o: &Self) -> bool {
        o.x >= self.x && o.y >= self.y && o.x + o.w <= self.x + self.w && o.y + o.h <= self.y + self.h
    }

    /// Whether the two share a pixel.
    #[must_use]
    pub const fn overlaps(&self, o: &Self) -> bool {
        self.x < o.x + o.w && o.x < self.x + self.w && self.y < o.y + o.h && o.y < self.y + self.h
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

/// The lines of text [`draw`] puts over the cells: each rope's label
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

/// Draws `snaps` (one per rope, in scene order) at frame `frame`, laid out
/// per `scene.view` (see the module doc).
///
/// Rope `i`'s label is `labels[i]` if present and non-empty, else
/// `scene.ropes[i].name`, else [`default_label`]; its ends are drawn locked
/// or free per `scene.ropes[i]` (free if the scene has no such rope). Each
/// rope is its polyline A → points → B in [`rope_colour`]`(i)`, its own
/// points (pulleys, `scene.ropes[i].points`) as filled 5×5 squares and any
/// other point (a wrap point on a scenery corner) as a 7×7 ring, the ends
/// as discs ([`theme::LOCKED_END`], radius 4, or [`theme::FREE_END`],
/// radius 3), all clipped to the rope's cell, over the scene's scenery
/// (solids filled in [`theme::SCENERY`], outlines and walls in
/// [`theme::SCENERY_EDGE`]). A cell that holds several ropes
/// (`columns == 0`) marks each label and length line with a swatch of the
/// rope's colour.
#[must_use]
pub fn draw(scene: &Scene, snaps: &[Snapshot], labels: &[String], frame: u32) -> Canvas {
    let view = &scene.view;
    let mut c = Canvas::new(view.width, view.height, theme::BACKGROUND);
    let (cells, of) = layout(view, snaps.len());
    for cell in &cells {
        let w = cell.world_rect();
        c.fill_rect(w.x, w.y, w.w, w.h, theme::WORLD);
        c.rect(cell.rect.x, cell.rect.y, cell.rect.w, cell.rect.h, theme::BORDER);
    }

    // scenery under everything: solids filled (dim) and outlined, walls as lines
    for cell in &cells {
        draw_scenery(&mut c, cell, &scene.scenery);
    }

    // ropes, then points, then ends, so ends sit on top
    for (i, s) in snaps.iter().enumerate() {
        let cell = &cells[of[i]];
        let mut prev = cell.to_px(s.a);
        for &p in s.points.iter().chain(std::iter::once(&s.b)) {
            let q = cell.to_px(p);
            c.line_in(cell.rect, prev[0], prev[1], q[0], q[1], rope_colour(i));
            prev = q;
        }
    }
    for (i, s) in snaps.iter().enumerate() {
        let cell = &cells[of[i]];
        let pulleys = scene.ropes.get(i).map_or(&[][..], |r| &r.points[..]);
        for &p in &s.points {
            let [x, y] = cell.to_pixel(p);
            if pulleys.iter().any(|q| (q[0] - p[0]).abs() < 1e-4 && (q[1] - p[1]).abs() < 1e-4) {
                c.dot_in(cell.rect, x, y, POINT_HALF, theme::POINT);
            } else {
                // a wrap point (not one of the rope's own points): a ring
                let h = POINT_HALF + 1;
                for d in -h..=h {
                    for (dx, dy) in [(d, -h), (d, h), (-h, d), (h, d)] {
                        c.put_in(cell.rect, x + i64::from(dx), y + i64::from(dy), theme::POINT);
                    }
                }
            }
        }
        let spec = scene.ropes.get(i);
        for (pos, locked) in [(s.a, spec.is_some_and(|r| r.a.locked)), (s.b, spec.is_some_and(|r| r.b.locked))] {
            let [x, y] = cell.to_pixel(pos);
            let (r, col) = if locked { (LOCKED_R, theme::LOCKED_END) } else { (FREE_R, theme::FREE_END) };
            c.disc_in(cell.rect, x, y, r, col);
        }
    }

    // text: labels top-left, frame top-right, lengths bottom-left; a
    // shared cell's swatches mark each rope's first label line and lengths
    let shared = of.len() > 1 && scene.view.columns == 0;
    let mut marked = vec![false; snaps.len()];
    for t in text_layout(scene, snaps, labels, frame) {
        if shared {
            match t.of {
                TextOf::Label(i) if !marked[i] => {
                    marked[i] = true;
                    c.fill_rect(t.x - LINE, t.y + 1, 6, 6, rope_colour(i));
                }
                TextOf::Lengths(i) => c.fill_rect(t.x - LINE, t.y + 1, 6, 6, rope_colour(i)),
                _ => {}
            }
        }
        t.paint(&mut c);
    }
    c
}

/// The scene's scenery in `cell`: boxes and convex polygons filled in
/// [`theme::SCENERY`] and outlined in [`theme::SCENERY_EDGE`], polylines
/// (walls) as lines in the edge colour.
fn draw_scenery(c: &mut Canvas, cell: &Cell, scenery: &[ShapeSpec]) {
    let outline = |c: &mut Canvas, pts: &[[f64; 2]], closed: bool| {
        let n = pts.len();
        let segs = if closed { n } else { n.saturating_sub(1) };
        for k in 0..segs {
            let (p, q) = (pts[k], pts[(k + 1) % n]);
            c.line_in(cell.rect, p[0], p[1], q[0], q[1], theme::SCENERY_EDGE);
        }
    };
    for shape in scenery {
        match shape {
            ShapeSpec::Box { min, max } => {
                let pts = [*min, [max[0], min[1]], *max, [min[0], max[1]]].map(|p| cell.to_px(p));
                c.fill_convex_in(cell.rect, &pts, theme::SCENERY);
                outline(c, &pts, true);
            }
            ShapeSpec::Convex(v) => {
                let pts: Vec<[f64; 2]> = v.iter().map(|&p| cell.to_px(p)).collect();
                c.fill_convex_in(cell.rect, &pts, theme::SCENERY);
                outline(c, &pts, true);
            }
            ShapeSpec::Polyline { points, closed } => {
                let pts: Vec<[f64; 2]> = points.iter().map(|&p| cell.to_px(p)).collect();
                outline(c, &pts, *closed);
            }
        }
    }
}

/// Encodes `c` as an 8-bit RGB PNG into `w`.
///
/// # Errors
/// Writing fails, or the PNG encoder refuses the canvas (e.g. zero width).
pub fn encode_png(w: impl Write, c: &Canvas) -> io::Result<()> {
    let mut enc = png::Encoder::new(w, c.width, c.height);
    enc.set_color(png::ColorType::Rgb);
    enc.set_depth(png::BitDepth::Eight);
    let mut writer = enc.write_header()?;
    writer.write_image_data(&c.to_rgb8())?;
    writer.finish()?;
    Ok(())
}

/// Writes `c` as a PNG at `path` (via a temporary file and a rename, so
/// `path` is never half-written).
///
/// # Errors
/// As [`encode_png`], or the file cannot be created or renamed.
pub fn write_png(path: &Path, c: &Canvas) -> io::Result<()> {
    output::write_with(&Target::Replace(path.to_path_buf()), |w| encode_png(w, c))
}

/// Maps each pixel to its index in [`theme::PALETTE`]: exact for every
/// colour the renderer draws with; any other colour goes to the nearest
/// palette entry (squared RGB distance, first on ties), deterministically.
fn indexed(c: &Canvas) -> Vec<u8> {
    let nearest = |p: u32| -> u8 {
        let ch = |v: u32, s: u32| i32::from((v >> s) as u8);
        let mut best = (i32::MAX, 0_u8);
        for (k, &q) in theme::PALETTE.iter().enumerate() {
            let d = [16, 8, 0].iter().map(|&s| (ch(p, s) - ch(q, s)).pow(2)).sum::<i32>();
            if d < best.0 {
                best = (d, k as u8);
            }
        }
        best.1
    };
    // drawings are long runs of one colour: remember the last lookup
    let mut last = (theme::PALETTE[0], 0_u8);
    c.pixels
        .iter()
        .map(|&p| {
            if p != last.0 {
                last = (p, nearest(p));
            }
            last.1
        })
        .collect()
}

fn gif_err(e: gif::EncodingError) -> io::Error {
    match e {
        gif::EncodingError::Io(e) => e,
        other => io::Error::other(other),
    }
}

/// A looping GIF written a frame at a time, with the fixed global palette
/// [`theme::PALETTE`] (no per-frame quantisation: fast and deterministic).
/// It holds one frame at a time, so memory does not grow with the run.
pub struct GifStream<W: Write> {
    enc: gif::Encoder<W>,
    size: (u16, u16),
    delay_cs: u16,
}

impl<W: Write> GifStream<W> {
    /// A GIF of `width × height` frames, `delay_cs` hundredths of a second each.
    ///
    /// # Errors
    /// `InvalidInput` if a side exceeds 65535 px; or writing the header fails.
    pub fn new(w: W, width: u32, height: u32, delay_cs: u16) -> io::Result<Self> {
        let invalid = |m: &str| io::Error::new(io::ErrorKind::InvalidInput, m.to_string());
        let gw = u16::try_from(width).map_err(|_| invalid("gif: width exceeds 65535"))?;
        let gh = u16::try_from(height).map_err(|_| invalid("gif: height exceeds 65535"))?;
        let palette: Vec<u8> =
            theme::PALETTE.iter().flat_map(|&p| [(p >> 16) as u8, (p >> 8) as u8, p as u8]).collect();
        let mut enc = gif::Encoder::new(w, gw, gh, &palette).map_err(gif_err)?;
        enc.set_repeat(gif::Repeat::Infinite).map_err(gif_err)?;
        Ok(Self { enc, size: (gw, gh), delay_cs })
    }

    /// Appends a frame.
    ///
    /// # Errors
    /// `InvalidInput` if `c` is not the stream's size; or writing fails.
    pub fn push(&mut self, c: &Canvas) -> io::Result<()> {
        if (c.width, c.height) != (u32::from(self.size.0), u32::from(self.size.1)) {
            return Err(io::Error::new(io::ErrorKind::InvalidInput, "gif: frames differ in size"));
        }
        let mut frame = gif::Frame::from_indexed_pixels(self.size.0, self.size.1, indexed(c), None);
        frame.delay = self.delay_cs;
        self.enc.write_frame(&frame).map_err(gif_err)
    }

    /// Ends the GIF and hands back the writer.
    ///
    /// # Errors
    /// Writing the trailer fails.
    pub fn finish(self) -> io::Result<W> {
        self.enc.into_inner().map_err(gif_err)
    }
}

/// Writes `frames` as a looping GIF at `path`, `delay_cs` hundredths of a
/// second per frame ([`GifStream`]), via a temporary file and a rename.
///
/// # Errors
/// `InvalidInput` if there are no frames, the frames differ in size, or a
/// side exceeds 65535 px; otherwise any error creating, encoding, writing
/// or renaming the file.
pub fn write_gif(path: &Path, frames: &[Canvas], delay_cs: u16) -> io::Result<()> {
    let first = frames.first().ok_or_else(|| io::Error::new(io::ErrorKind::InvalidInput, "gif: no frames"))?;
    output::write_with(&Target::Replace(path.to_path_buf()), |w| {
        let mut g = GifStream::new(w, first.width, first.height, delay_cs)?;
        for f in frames {
            g.push(f)?;
        }
        g.finish()?.flush()
    })
}

#[cfg(test)]
mod tests {
    use std::fs::{self, File};
    use std::path::PathBuf;

    use super::*;
    use umirope_harness::spec::{EndSpec, MetricKind, RopeSpec, SolveSpec};

    fn end(pos: [f64; 2], locked: bool) -> EndSpec {
        EndSpec { pos, vel: [0.0, 0.0], locked }
    }

    fn rope(name: &str, a: [f64; 2], b: [f64; 2], points: Vec<[f64; 2]>, metric: MetricKind, locked: bool) -> RopeSpec {
        RopeSpec {
            name: name.into(),
            a: end(a, locked),
            b: end(b, false),
            length: 100.0,
            points,
            metric,
            recip: umirope_harness::spec::RecipKind::default(),
            solve: SolveSpec::Rigid,
            reel: None,
            collision: None,
            drive: None,
        }
    }

    fn snap(r: &RopeSpec) -> Snapshot {
        let mut pts = vec![r.a.pos];
        pts.extend(&r.points);
        pts.push(r.b.pos);
        let measured = pts.windows(2).map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1])).sum();
        Snapshot {
            a: r.a.pos,
            b: r.b.pos,
            a_bits: None,
            b_bits: None,
            length: r.length,
            measured,
            length_bits: None,
            measured_bits: None,
            points: r.points.clone(),
        }
    }

    /// Four ropes in a 2×2 grid: straight, one pulley, two wrap points, and
    /// one that leaves its cell (clipping).
    fn grid_scene() -> Scene {
        Scene {
            title: "grid".into(),
            frames: 60,
            effects: vec![],
            gravity: [0.0, 0.25],
            friction: 1.0,
            substeps: 1,
            reel_program: vec![],
            input: vec![],
            view: View { width: 640, height: 480, columns: 2, origin: [0.0, 0.0], extent: [320.0, 240.0] },
            scenery: vec![],
            ropes: vec![
                rope("Magnitude / Free", [40.0, 60.0], [250.0, 190.0], vec![], MetricKind::Magnitude, false),
                rope(
                    "Manhattan / Locked",
                    [160.0, 30.0],
                    [90.0, 200.0],
                    vec![[200.0, 120.5]],
                    MetricKind::Manhattan,
                    true,
                ),
                rope(
                    "Octagonal / Locked",
                    [30.0, 40.0],
                    [290.0, 210.0],
                    vec![[120.25, 70.75], [200.0, 180.0]],
                    MetricKind::Octagonal,
                    true,
                ),
                rope("MagnitudeLut / Free", [100.0, 100.0], [700.0, -300.0], vec![], MetricKind::MagnitudeLut, false),
            ],
        }
    }

    fn snaps(scene: &Scene) -> Vec<Snapshot> {
        scene.ropes.iter().map(snap).collect()
    }

    fn dist_to_segment(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let len2 = dx * dx + dy * dy;
        let t = if len2 == 0.0 { 0.0 } else { (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0) };
        (p[0] - a[0] - t * dx).hypot(p[1] - a[1] - t * dy)
    }

    /// Every pixel of colour `col` has its centre within `tol` px of some segment.
    fn assert_on_segments(c: &Canvas, col: u32, segs: &[([f64; 2], [f64; 2])], tol: f64) -> usize {
        let mut n = 0;
        for y in 0..c.height {
            for x in 0..c.width {
                if c.pixels[(y * c.width + x) as usize] != col {
                    continue;
                }
                n += 1;
                let p = [f64::from(x) + 0.5, f64::from(y) + 0.5];
                let d = segs.iter().map(|&(a, b)| dist_to_segment(p, a, b)).fold(f64::INFINITY, f64::min);
                assert!(d <= tol, "pixel ({x}, {y}) of {col:06x} is {d:.3} px from the polyline");
            }
        }
        n
    }

    #[test]
    fn line_pixels_lie_on_the_segment_and_light_both_ends() {
        // hand-seeded: axis-aligned, 45°, steep, shallow, sub-pixel, reversed, a point
        let cases = [
            [3.0, 4.0, 40.0, 4.0],
            [5.5, 5.5, 30.5, 30.5],
            [10.2, 2.7, 13.9, 44.1],
            [44.9, 3.1, 1.2, 9.8],
            [7.3, 7.3, 7.9, 7.6],
            [20.0, 20.0, 20.0, 20.0],
            [3.1, 5.9, 12.7, 14.2],
        ];
        for [x0, y0, x1, y1] in cases {
            let mut c = Canvas::new(48, 48, 0);
            c.line(x0, y0, x1, y1, 0xFF);
            let n = assert_on_segments(&c, 0xFF, &[([x0, y0], [x1, y1])], 0.7072);
            assert!(n as f64 >= (x1 - x0).abs().max((y1 - y0).abs()).floor(), "gaps in {x0},{y0} → {x1},{y1}");
            assert_eq!(c.get(x0.floor() as i64, y0.floor() as i64), Some(0xFF));
            assert_eq!(c.get(x1.floor() as i64, y1.floor() as i64), Some(0xFF));
            // no gaps: each lit pixel (but a lone one) has a lit 8-neighbour
            for y in 0..48_i64 {
                for x in 0..48_i64 {
                    if c.get(x, y) == Some(0xFF) && n > 1 {
                        let near = (-1..=1).flat_map(|dy| (-1..=1).map(move |dx| (dx, dy))).filter(|&d| d != (0, 0));
                        assert!(near.into_iter().any(|(dx, dy)| c.get(x + dx, y + dy) == Some(0xFF)));
                    }
                }
            }
        }
    }

    #[test]
    fn line_far_outside_or_non_finite_draws_nothing_and_does_not_panic() {
        let mut c = Canvas::new(16, 16, 0);
        c.line(-1e300, 5.0, -1e299, 9.0, 1);
        c.line(f64::NAN, 0.0, 5.0, 5.0, 1);
        c.line(100.0, 100.0, 200.0, 300.0, 1);
        assert!(c.pixels.iter().all(|&p| p == 0));
        // crossing the whole canvas is clipped, not iterated over 1e9 columns
        c.line(-1e9, 8.5, 1e9, 8.5, 1);
        assert_eq!(c.pixels.iter().filter(|&&p| p == 1).count(), 16);
    }

    #[test]
    fn rope_pixels_lie_on_the_mapped_polyline_and_vertices_are_lit() {
        let scene = grid_scene();
        let snaps = snaps(&scene);
        let c = draw(&scene, &snaps, &[], 7);
        let (cells, of) = layout(&scene.view, snaps.len());
        for (i, s) in snaps.iter().enumerate() {
            let cell = &cells[of[i]];
            let mut verts = vec![s.a];
            verts.extend(&s.points);
            verts.push(s.b);
            let px: Vec<[f64; 2]> = verts.iter().map(|&v| cell.to_px(v)).collect();
            let segs: Vec<_> = px.windows(2).map(|w| (w[0], w[1])).collect();
            let n = assert_on_segments(&c, rope_colour(i), &segs, 0.7072);
            assert!(n > 100, "rope {i}: only {n} rope pixels");
            // every rope pixel is inside the rope's own cell
            for y in 0..c.height {
                for x in 0..c.width {
                    if c.pixels[(y * c.width + x) as usize] == rope_colour(i) {
                        assert!(cell.rect.contains(i64::from(x), i64::from(y)), "rope {i} leaked to ({x}, {y})");
                    }
                }
            }
            // vertices inside the cell are lit: points as squares, ends as discs
            for (k, &v) in verts.iter().enumerate() {
                let [x, y] = cell.to_pixel(v);
                if !cell.rect.contains(x, y) {
                    continue;
                }
                let want = if k == 0 && scene.ropes[i].a.locked {
                    theme::LOCKED_END
                } else if k == 0 || k == verts.len() - 1 {
                    theme::FREE_END
                } else {
                    theme::POINT
                };
                assert_eq!(c.get(x, y), Some(want), "rope {i} vertex {k}");
            }
        }
    }

    #[test]
    fn single_cell_draws_every_rope_in_the_full_picture() {
        let mut scene = grid_scene();
        scene.view = View { width: 320, height: 240, columns: 0, origin: [0.0, 0.0], extent: [320.0, 240.0] };
        scene.ropes.truncate(3);
        let snaps = snaps(&scene);
        let c = draw(&scene, &snaps, &[], 0);
        let (cells, _) = layout(&scene.view, 3);
        assert_eq!(cells.len(), 1);
        assert_eq!(cells[0].scale, 1.0);
        // the label swatches are in the rope colour too: skip the text rows
        let mut c2 = c.clone();
        c2.fill_rect(0, 0, 320, MARGIN + 3 * LINE, theme::BACKGROUND);
        c2.fill_rect(0, 240 - MARGIN - 3 * LINE, 320, MARGIN + 3 * LINE, theme::BACKGROUND);
        for (i, s) in snaps.iter().enumerate() {
            let mut verts = vec![s.a];
            verts.extend(&s.points);
            verts.push(s.b);
            let segs: Vec<_> = verts.windows(2).map(|w| (w[0], w[1])).collect();
            assert!(assert_on_segments(&c2, rope_colour(i), &segs, 0.7072) > 100);
        }
    }

    #[test]
    fn letterboxed_view_keeps_aspect_and_centres_the_world() {
        let view = View { width: 400, height: 100, columns: 0, origin: [10.0, 20.0], extent: [100.0, 100.0] };
        let (cells, _) = layout(&view, 1);
        let cell = cells[0];
        assert_eq!(cell.scale, 1.0);
        assert_eq!(cell.to_px([10.0, 20.0]), [150.0, 0.0]);
        assert_eq!(cell.to_px([110.0, 120.0]), [250.0, 100.0]);
        assert_eq!(cell.world_rect(), Rect::new(150, 0, 100, 100));
    }

    #[test]
    fn grid_layout_is_row_major_with_ceil_rows() {
        let view = View { width: 640, height: 480, columns: 2, origin: [0.0, 0.0], extent: [320.0, 160.0] };
        let (cells, of) = layout(&view, 5);
        assert_eq!(cells.len(), 6);
        assert_eq!(of, vec![0, 1, 2, 3, 4]);
        assert_eq!(cells[3].rect, Rect::new(320, 160, 320, 160));
        assert_eq!(cells[4].rect, Rect::new(0, 320, 320, 160));
        assert_eq!(cells[3].to_px([0.0, 0.0]), [320.0, 160.0]);
    }

    #[test]
    fn drawing_the_same_snapshot_twice_is_identical() {
        let scene = grid_scene();
        let snaps = snaps(&scene);
        let labels: Vec<String> = vec!["one".into(), String::new()];
        let a = draw(&scene, &snaps, &labels, 42);
        let b = draw(&scene, &snaps, &labels, 42);
        assert_eq!(a, b);
        // and every pixel is a palette colour (what write_gif relies on)
        assert!(a.pixels.iter().all(|p| theme::PALETTE.contains(p)));
    }

    #[test]
    fn text_lights_pixels_only_in_its_box() {
        let mut c = Canvas::new(200, 30, 0);
        let s = "Magnitude / Free";
        let end = c.text(10, 10, s, 0xFFFFFF);
        assert_eq!(end, 10 + 8 * 16);
        let mut lit = 0;
        for y in 0..30_i64 {
            for x in 0..200_i64 {
                if c.get(x, y) == Some(0xFFFFFF) {
                    lit += 1;
                    assert!((10..i64::from(end)).contains(&x) && (10..18).contains(&y), "({x}, {y}) outside");
                }
            }
        }
        assert!(lit > 16 * 8, "only {lit} pixels for {s:?}");
        // each non-space glyph paints something in its own 8×8 box
        for (k, ch) in s.chars().enumerate() {
            let x0 = 10 + 8 * k as i64;
            let any = (10..18).any(|y| (x0..x0 + 8).any(|x| c.get(x, y) == Some(0xFFFFFF)));
            assert_eq!(any, ch != ' ', "glyph {k} {ch:?}");
        }
    }

    #[test]
    fn labels_are_drawn_in_each_cells_label_box() {
        let scene = grid_scene();
        let snaps = snaps(&scene);
        let labels = vec!["Magnitude / Free".to_string()];
        let c = draw(&scene, &snaps, &labels, 3);
        let (cells, _) = layout(&scene.view, 4);
        for (i, cell) in cells.iter().enumerate() {
            let r = cell.rect;
            let want = if i == 0 { labels[0].clone() } else { scene.ropes[i].name.clone() };
            let (x0, y0) = (i64::from(r.x + MARGIN), i64::from(r.y + MARGIN));
            let x1 = x0 + 8 * want.len() as i64;
            let text_px = (y0..y0 + 8).flat_map(|y| (x0..x1).map(move |x| (x, y)));
            let lit = text_px.filter(|&(x, y)| c.get(x, y) == Some(theme::TEXT)).count();
            assert!(lit > 8 * want.len(), "cell {i}: {lit} label pixels");
            // and it is exactly the glyphs of the label
            let mut alone = Canvas::new(c.width, c.height, 0);
            alone.text(r.x + MARGIN, r.y + MARGIN, &want, 1);
            for y in y0..y0 + 8 {
                for x in x0..x1 {
                    assert_eq!(c.get(x, y) == Some(theme::TEXT), alone.get(x, y) == Some(1), "cell {i} ({x}, {y})");
                }
            }
        }
        // with no labels and no names the spec gives one
        let mut unnamed = scene.clone();
        unnamed.ropes[2].name.clear();
        assert_eq!(default_label(&unnamed.ropes[2]), "Octagonal / Rigid");
    }

    #[test]
    fn long_labels_are_cut_to_their_cell() {
        assert_eq!(fit("abcdef", 6), "abcdef");
        assert_eq!(fit("abcdefg", 6), "abcd..");
        assert_eq!(fit("abc", 1), ".");
        let mut scene = grid_scene();
        scene.view = View { width: 200, height: 200, columns: 2, origin: [0.0, 0.0], extent: [320.0, 240.0] };
        let snaps = snaps(&scene);
        let long = vec!["x".repeat(200); 4];
        let c = draw(&scene, &snaps, &long, 0);
        // cell 0's label stops short of its frame number, inside the cell
        let frame_x = i64::from(100 - MARGIN - GLYPH * 3);
        let mut lit = 0;
        for y in 0..100_i64 {
            for x in 0..100_i64 {
                if c.get(x, y) == Some(theme::TEXT) {
                    lit += 1;
                    assert!(x < frame_x - i64::from(MARGIN), "({x}, {y})");
                }
            }
        }
        assert!(lit > 0);
        // a label wider than the canvas on a canvas-edge cell does not panic
        let mut edge = Canvas::new(10, 10, 0);
        edge.fill_rect(20, 0, 5, 5, 1);
        edge.fill_rect(-5, -5, 100, 100, 1);
        assert!(edge.pixels.iter().all(|&p| p == 1));
    }

    /// Many-word labels wrap within their cell and, in a cell too low for
    /// them, stop above the lengths with `..`: no line leaves its cell or
    /// lies on another, in a grid and in a shared cell.
    #[test]
    fn wrapped_labels_stay_in_their_cell_and_off_the_lengths() {
        let long = vec!["magnitude+lut256+1, both free, fraction 0.35, and more words than fit".to_string(); 4];
        for (w, h, columns) in [(200, 60, 2), (200, 200, 2), (640, 480, 2), (160, 90, 0), (640, 480, 0)] {
            let mut scene = grid_scene();
            scene.view = View { width: w, height: h, columns, origin: [0.0, 0.0], extent: [320.0, 240.0] };
            let boxes = text_layout(&scene, &snaps(&scene), &long, 360);
            for (i, t) in boxes.iter().enumerate() {
                assert!(t.within.holds(&t.rect()), "{w}×{h}/{columns}: {:?} leaves {:?}", t.text, t.within);
                for u in &boxes[..i] {
                    assert!(!t.rect().overlaps(&u.rect()), "{w}×{h}/{columns}: {:?} on {:?}", t.text, u.text);
                }
            }
            let label0: Vec<&str> =
                boxes.iter().filter(|t| t.of == TextOf::Label(0)).map(|t| t.text.as_str()).collect();
            if (w, h, columns) == (640, 480, 2) {
                assert_eq!(label0.join(" "), long[0], "room enough: the whole label");
                assert!(label0.len() > 1);
            } else if (w, h) == (200, 60) {
                assert!(label0.last().is_some_and(|l| l.ends_with("..")), "{label0:?}");
            }
        }
    }

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("umirope-render-{}-{name}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        fs::create_dir_all(&dir).unwrap();
        dir
    }

    fn dir_names(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> =
            fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
        v.sort();
        v
    }

    #[test]
    fn png_round_trips() {
        let dir = scratch("png");
        let scene = grid_scene();
        let c = draw(&scene, &snaps(&scene), &[], 1);
        let path = dir.join("grid.png");
        write_png(&path, &c).unwrap();
        assert_eq!(dir_names(&dir), vec!["grid.png"], "temporary file left behind");
        let dec = png::Decoder::new(io::BufReader::new(File::open(&path).unwrap()));
        let mut reader = dec.read_info().unwrap();
        let mut buf = vec![0; reader.output_buffer_size().unwrap()];
        let info = reader.next_frame(&mut buf).unwrap();
        assert_eq!((info.width, info.height), (c.width, c.height));
        assert_eq!(info.color_type, png::ColorType::Rgb);
        assert_eq!(&buf[..info.buffer_size()], &c.to_rgb8()[..]);
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn gif_round_trips_every_frame_exactly() {
        let dir = scratch("gif");
        let scene = grid_scene();
        let mut s = snaps(&scene);
        let frames: Vec<Canvas> = (0..3)
            .map(|f| {
                s[0].b[1] += 10.0;
                draw(&scene, &s, &[], f)
            })
            .collect();
        let path = dir.join("grid.gif");
        write_gif(&path, &frames, 4).unwrap();
        assert_eq!(dir_names(&dir), vec!["grid.gif"]);
        let mut opts = gif::DecodeOptions::new();
        opts.set_color_output(gif::ColorOutput::RGBA);
        let mut dec = opts.read_info(io::BufReader::new(File::open(&path).unwrap())).unwrap();
        let mut n = 0;
        while let Some(f) = dec.read_next_frame().unwrap() {
            assert_eq!(f.delay, 4);
            let rgb: Vec<u8> = f.buffer.chunks(4).flat_map(|p| [p[0], p[1], p[2]]).collect();
            assert_eq!(rgb, frames[n].to_rgb8(), "frame {n}");
            n += 1;
        }
        assert_eq!(n, 3);
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn gif_quantises_foreign_colours_to_the_nearest_palette_entry() {
        let mut c = Canvas::new(2, 1, theme::BACKGROUND);
        c.put(1, 0, 0x00FE_FEFE);
        let idx = indexed(&c);
        assert_eq!(idx, vec![0, theme::PALETTE.iter().position(|&p| p == theme::FREE_END).unwrap() as u8]);
    }

    #[test]
    fn failed_write_leaves_nothing_behind() {
        let dir = scratch("fail");
        let path = dir.join("bad.gif");
        let frames = [Canvas::new(4, 4, 0), Canvas::new(5, 4, 0)];
        assert_eq!(write_gif(&path, &frames, 2).unwrap_err().kind(), io::ErrorKind::InvalidInput);
        assert_eq!(write_gif(&path, &[], 2).unwrap_err().kind(), io::ErrorKind::InvalidInput);
        // an encoder error mid-way (PNG refuses a 0×0 image) removes the temporary file
        assert!(write_png(&dir.join("empty.png"), &Canvas::new(0, 0, 0)).is_err());
        assert!(dir_names(&dir).is_empty(), "{:?}", dir_names(&dir));
        // and an existing file is not clobbered by a failed write
        fs::write(&path, b"old").unwrap();
        assert!(write_gif(&path, &frames, 2).is_err());
        assert_eq!(fs::read(&path).unwrap(), b"old");
        fs::remove_dir_all(&dir).unwrap();
    }

    /// Writes `$TMPDIR/render_demo.png` and `.gif` to look at:
    /// `cargo test -p umirope-harness --lib render::tests::demo -- --ignored`.
    #[test]
    #[ignore = "writes a demo picture for a human to look at"]
    fn demo() {
        let scene = grid_scene();
        let mut s = snaps(&scene);
        let png_path = std::env::temp_dir().join("render_demo.png");
        write_png(&png_path, &draw(&scene, &s, &[], 123)).unwrap();
        let frames: Vec<Canvas> = (0..30)
            .map(|f| {
                let t = f64::from(f) / 30.0 * std::f64::consts::TAU;
                s[0].b = [145.0 + 105.0 * t.cos(), 125.0 + 65.0 * t.sin()];
                draw(&scene, &s, &[], f)
            })
            .collect();
        write_gif(&std::env::temp_dir().join("render_demo.gif"), &frames, 4).unwrap();
        let mut one = scene.clone();
        one.view = View { width: 480, height: 360, columns: 0, origin: [0.0, 0.0], extent: [320.0, 240.0] };
        one.ropes.truncate(3);
        write_png(&std::env::temp_dir().join("render_demo_single.png"), &draw(&one, &snaps(&one), &[], 9)).unwrap();
        println!("wrote {}", png_path.display());
    }
}
