//! The RGB framebuffer [`Canvas`] and its integer pixel [`Rect`]: clipped
//! lines, discs, squares, convex fills and text.

use super::font::{GLYPH, glyph};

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

    pub(super) fn put_in(&mut self, clip: Rect, x: i64, y: i64, color: u32) {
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
