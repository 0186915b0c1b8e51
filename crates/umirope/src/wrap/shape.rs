//! `shape`: the exact tests on one convex polygon or one wall (polyline)
//! that every scenery answers its queries with — validation, convex
//! corners, "does this segment meet the inside", "which face does this
//! motion enter". Both sceneries (the array one here, parry's in the wrap
//! crate) call these, so they decide alike.
//!
//! Every test is an exact sign of an `i64` (or, comparing two entry
//! parameters, `u128`) product of 16.16 coordinates inside the rope's
//! domain ([`super::orient`]). No `%` and no `/`: indices wrap by compare.

use super::corner::Corner;
use super::orient::{P, cross_sign, dot_sign, same, segments_cross, sub, turn};
use crate::rope::POS_LIMIT;
use crate::rope::domain_px;
use crate::wide::mul_u64_wide;
use crate::{Fx, Vec2};

/// `true` if `p` lies in the rope's domain, `|x|, |y| ≤ POS_LIMIT`.
#[must_use]
pub const fn in_domain(p: P) -> bool {
    p.x.abs().to_bits() <= POS_LIMIT.to_bits() && p.y.abs().to_bits() <= POS_LIMIT.to_bits()
}

/// `true` if every point of `pts` is [`in_domain`].
#[must_use]
pub const fn all_in_domain(pts: &[P]) -> bool {
    let mut k = 0;
    while k < pts.len() {
        if !in_domain(pts[k]) {
            return false;
        }
        k += 1;
    }
    true
}

/// Point `k` of `pts`, or the origin past the end (a bound the compiler
/// sees, so no panic path).
#[inline]
const fn at(pts: &[P], k: usize) -> P {
    if k < pts.len() { pts[k] } else { Vec2::new(Fx::ZERO, Fx::ZERO) }
}

#[inline]
const fn next(k: usize, n: usize) -> usize {
    if k + 1 >= n { 0 } else { k + 1 }
}

#[inline]
const fn prev(k: usize, n: usize) -> usize {
    if k == 0 { n - 1 } else { k - 1 }
}

/// `true` if the closed polygon `pts` is strictly convex, in O(n): every
/// turn has one sign (none straight), and the edge direction goes round
/// exactly once. With every turn of one sign the direction turns by less
/// than π an edge, always the same way, so it goes round once exactly when
/// it enters the upper half-plane once — which tells a convex polygon
/// from a star whose turns all have one sign too.
#[must_use]
pub const fn strictly_convex(pts: &[P]) -> bool {
    let n = pts.len();
    if n < 3 {
        return false;
    }
    let s = turn(at(pts, 0), at(pts, 1), at(pts, 2));
    if s == 0 {
        return false;
    }
    // the edge k → k+1 points into the upper half-plane [0, π) (y > 0, or
    // y = 0 and x > 0); count the edges where the turning direction enters it
    const fn upper(e: P) -> bool {
        let (x, y) = (e.x.to_bits(), e.y.to_bits());
        y > 0 || (y == 0 && x > 0)
    }
    let (mut k, mut entries) = (0, 0);
    while k < n {
        let (a, b, c) = (at(pts, k), at(pts, next(k, n)), at(pts, next(next(k, n), n)));
        if turn(a, b, c) != s {
            return false;
        }
        let (here, then) = (upper(sub(b, a)), upper(sub(c, b)));
        if (s > 0 && !here && then) || (s < 0 && here && !then) {
            entries += 1;
        }
        k += 1;
    }
    entries == 1
}

/// A strictly convex polygon, read in positive-turn order (the inside is
/// where every `(vₖ₊₁ − vₖ) × (x − vₖ) > 0`) whichever way it is stored.
#[derive(Clone, Copy, Debug)]
pub struct Convex<'a> {
    pts: &'a [P],
    reversed: bool,
}

impl<'a> Convex<'a> {
    /// A view of `pts` (at least 3 vertices, validated by
    /// [`Convex::check`]); reversed if they turn negatively.
    #[must_use]
    pub fn new(pts: &'a [P]) -> Self {
        let reversed = match pts {
            [a, b, c, ..] => turn(*a, *b, *c) < 0,
            _ => false,
        };
        Self { pts, reversed }
    }

    /// Number of vertices.
    #[must_use]
    #[inline]
    pub fn len(&self) -> usize {
        self.pts.len()
    }

    /// `true` if it has no vertices (never, once validated).
    #[must_use]
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.pts.is_empty()
    }

    /// Vertex `k` in positive-turn order (`k < len`).
    #[must_use]
    #[inline]
    pub fn vertex(&self, k: usize) -> P {
        let n = self.pts.len();
        let i = if self.reversed { n.wrapping_sub(1).wrapping_sub(k) } else { k };
        self.pts.get(i).copied().unwrap_or_default()
    }

    /// Checks a polygon: at least 3 vertices in the domain, strictly
    /// convex (every turn of one sign, no edge crossing another).
    ///
    /// # Errors
    /// What is wrong: `"fewer than 3 vertices"`, `"a vertex outside (-16384, 16384) px"`
    /// or `"not strictly convex"`.
    pub const fn check(pts: &[P]) -> Result<(), &'static str> {
        let n = pts.len();
        if n < 3 {
            return Err("fewer than 3 vertices");
        }
        if !all_in_domain(pts) {
            return Err(concat!("a vertex outside ", domain_px!()));
        }
        if strictly_convex(pts) { Ok(()) } else { Err("not strictly convex") }
    }

    /// Its corners, in positive-turn order, each with the rays toward its
    /// two neighbours.
    pub fn corners(&self, shape: u32, mut f: impl FnMut(Corner)) {
        let n = self.len();
        for k in 0..n {
            let (p, c, q) = (self.vertex(prev(k, n)), self.vertex(k), self.vertex(next(k, n)));
            f(Corner { pos: c, rays: [p - c, q - c], shape, solid: true });
        }
    }

    /// `true` if `p` is strictly inside.
    #[must_use]
    pub fn strictly_contains(&self, p: P) -> bool {
        let n = self.len();
        (0..n).all(|k| {
            let v = self.vertex(k);
            cross_sign(self.vertex(next(k, n)) - v, p - v) > 0
        })
    }

    /// `true` if `[a, b]` meets the open inside. Two convex sets have
    /// disjoint insides exactly when a line weakly separates them, and for
    /// polygons one of their edge lines does: an edge with `a` and `b` both
    /// on its outer closed side, or the segment's own line with every
    /// vertex on one closed side. Touching a corner or lying along an edge
    /// does not count; a sliver of one ulp does.
    #[must_use]
    pub fn meets_segment(&self, a: P, b: P) -> bool {
        let n = self.len();
        let edge_separates = (0..n).any(|k| {
            let (v, e) = (self.vertex(k), self.vertex(next(k, n)) - self.vertex(k));
            cross_sign(e, a - v) <= 0 && cross_sign(e, b - v) <= 0
        });
        if edge_separates {
            return false;
        }
        if a == b {
            return true;
        }
        let s = b - a;
        let (mut pos, mut neg) = (false, false);
        for k in 0..n {
            let x = cross_sign(s, self.vertex(k) - a);
            pos |= x > 0;
            neg |= x < 0;
        }
        pos && neg
    }

    /// The edge `a → b` enters the polygon through, as `(vertex, edge)`:
    /// of the edges with `a` on their closed outer side and `b` strictly
    /// inside, the one crossed last (the entry of a clipped segment),
    /// ties to the lower index. `None` if there is none.
    #[must_use]
    pub fn entry_face(&self, a: P, b: P) -> Option<(P, P)> {
        let n = self.len();
        let d = b - a;
        // entry parameter t = num/den, num = −(e × (a − v)) ≥ 0, den = e × d > 0
        let mut best: Option<(u64, u64, P, P)> = None;
        for k in 0..n {
            let v = self.vertex(k);
            let e = self.vertex(next(k, n)) - v;
            let (sa, den) = (e.cross(a - v), e.cross(d));
            if sa > 0 || den <= 0 {
                continue;
            }
            let (num, den) = (sa.unsigned_abs(), den.unsigned_abs());
            // num/den > bn/bd, compared as exact 128-bit products
            let later = best.is_none_or(|(bn, bd, _, _)| mul_u64_wide(num, bd) > mul_u64_wide(bn, den));
            if later {
                best = Some((num, den, v, e));
            }
        }
        best.map(|(_, _, v, e)| (v, e))
    }
}

/// An axis-aligned solid box `[min, max]` (`min < max` in x and y): the
/// [`Convex`] tests of its four vertices (`min`, `(max.x, min.y)`, `max`,
/// `(min.x, max.y)`, positive-turn order), with each edge's sign read off a
/// compare. The top edge is `e = (w, 0)` from `min`, so
/// `e × (x − min) = w·(x.y − min.y)` has the sign of `x.y − min.y`; the
/// others likewise. Same answers as [`Convex`] on every input (the tests),
/// with no product but the segment's own line test.
#[derive(Clone, Copy, Debug)]
pub struct AxisBox {
    min: P,
    max: P,
}

impl AxisBox {
    /// The box from `min` to `max` (validated by the caller: `min < max`).
    #[must_use]
    #[inline]
    pub const fn new(min: P, max: P) -> Self {
        Self { min, max }
    }

    /// Its vertices in positive-turn order.
    #[must_use]
    #[inline]
    pub const fn vertices(&self) -> [P; 4] {
        [self.min, P::new(self.max.x, self.min.y), self.max, P::new(self.min.x, self.max.y)]
    }

    /// [`Convex::strictly_contains`]: strictly inside every edge.
    #[must_use]
    #[inline]
    pub fn strictly_contains(&self, p: P) -> bool {
        p.y > self.min.y && p.x < self.max.x && p.y < self.max.y && p.x > self.min.x
    }

    /// [`Convex::meets_segment`]: no edge has `a` and `b` on its outer
    /// closed side (`a.y ≤ min.y` and `b.y ≤ min.y` for the top edge, …),
    /// and the segment's line has a vertex strictly on each side.
    #[must_use]
    #[inline]
    pub fn meets_segment(&self, a: P, b: P) -> bool {
        let (lo, hi) = (self.min, self.max);
        let edge_separates = (a.y <= lo.y && b.y <= lo.y)
            || (a.x >= hi.x && b.x >= hi.x)
            || (a.y >= hi.y && b.y >= hi.y)
            || (a.x <= lo.x && b.x <= lo.x);
        if edge_separates {
            return false;
        }
        if a == b {
            return true;
        }
        let s = b - a;
        let (mut pos, mut neg) = (false, false);
        for v in self.vertices() {
            let x = cross_sign(s, v - a);
            pos |= x > 0;
            neg |= x < 0;
        }
        pos && neg
    }
}

/// A wall's vertex, as [`Wall::check`] and [`Wall::corners`] read it.
enum WallVertex {
    /// A convex corner, with its rays toward its neighbours.
    Corner([P; 2]),
    /// Straight on: it holds nothing.
    Straight,
    /// The wall folds back on itself here (invalid).
    Fold,
    /// No neighbour (a one-point polyline, invalid).
    Lone,
}

/// A zero-thickness wall: a polyline, closed back to its first point if
/// `closed`.
#[derive(Clone, Copy, Debug)]
pub struct Wall<'a> {
    pts: &'a [P],
    closed: bool,
}

impl<'a> Wall<'a> {
    /// A view of a polyline (validated by [`Wall::check`]).
    #[must_use]
    pub const fn new(pts: &'a [P], closed: bool) -> Self {
        Self { pts, closed }
    }

    /// Number of segments.
    #[must_use]
    #[inline]
    pub fn segments(&self) -> usize {
        let n = self.pts.len();
        if self.closed { n } else { n.saturating_sub(1) }
    }

    /// Segment `k` (`k < segments()`).
    #[must_use]
    #[inline]
    pub fn segment(&self, k: usize) -> [P; 2] {
        let n = self.pts.len();
        let at = |i: usize| self.pts.get(i).copied().unwrap_or_default();
        [at(k), at(next(k, n))]
    }

    /// Checks a polyline: at least 2 points (3 if closed) in the domain,
    /// no zero-length segment, no vertex where it folds back on itself.
    ///
    /// # Errors
    /// What is wrong.
    pub const fn check(pts: &[P], closed: bool) -> Result<(), &'static str> {
        let n = pts.len();
        if n < 2 || (closed && n < 3) {
            return Err("too few points (2, or 3 if closed)");
        }
        if !all_in_domain(pts) {
            return Err(concat!("a point outside ", domain_px!()));
        }
        let segments = if closed { n } else { n - 1 };
        let mut k = 0;
        while k < segments {
            if same(at(pts, k), at(pts, next(k, n))) {
                return Err("a zero-length segment");
            }
            k += 1;
        }
        let (w, mut k) = (Wall::new(pts, closed), 0);
        while k < n {
            if let WallVertex::Fold = w.vertex(k) {
                return Err("folds back on itself");
            }
            k += 1;
        }
        Ok(())
    }

    /// Its convex corners: its open ends, and every vertex where it bends
    /// (both sides of a bend are convex for a wall; a straight vertex holds
    /// nothing).
    pub fn corners(&self, shape: u32, mut f: impl FnMut(Corner)) {
        for k in 0..self.pts.len() {
            if let WallVertex::Corner(rays) = self.vertex(k) {
                f(Corner { pos: at(self.pts, k), rays, shape, solid: false });
            }
        }
    }

    /// How many corners [`corners`](Self::corners) gives.
    #[must_use]
    pub const fn corner_count(&self) -> usize {
        let (mut k, mut count) = (0, 0);
        while k < self.pts.len() {
            if let WallVertex::Corner(_) = self.vertex(k) {
                count += 1;
            }
            k += 1;
        }
        count
    }

    /// What vertex `k` is: a corner with the rays toward its neighbours (an
    /// open end has one neighbour, its ray given twice), a straight vertex,
    /// or a fold back.
    const fn vertex(&self, k: usize) -> WallVertex {
        let (pts, n) = (self.pts, self.pts.len());
        let cur = at(pts, k);
        let before = if k > 0 {
            Some(at(pts, k - 1))
        } else if self.closed {
            Some(at(pts, n.wrapping_sub(1)))
        } else {
            None
        };
        let after = if k + 1 < n {
            Some(at(pts, k + 1))
        } else if self.closed {
            Some(at(pts, 0))
        } else {
            None
        };
        let rays = match (before, after) {
            (Some(a), Some(b)) => [sub(a, cur), sub(b, cur)],
            (Some(a), None) | (None, Some(a)) => [sub(a, cur), sub(a, cur)],
            (None, None) => return WallVertex::Lone,
        };
        if !same(rays[0], rays[1]) && cross_sign(rays[0], rays[1]) == 0 {
            return if dot_sign(rays[0], rays[1]) < 0 { WallVertex::Straight } else { WallVertex::Fold };
        }
        WallVertex::Corner(rays)
    }

    /// `true` if `[a, b]` crosses the wall: properly crosses one of its
    /// segments, or runs through one of its vertices strictly inside
    /// `[a, b]` with the wall's neighbouring vertices strictly on opposite
    /// sides of the line `a → b` (the wall passes from one side of the rope
    /// to the other there). Lying along a segment, touching a vertex whose
    /// edges are on one side, or ending on the wall does not cross it.
    #[must_use]
    pub fn crosses(&self, a: P, b: P) -> bool {
        let n = self.segments();
        if (0..n).any(|k| {
            let [c, d] = self.segment(k);
            segments_cross(a, b, c, d)
        }) {
            return true;
        }
        let closed = n >= 3 && self.segment(n - 1)[1] == self.segment(0)[0];
        let s = b - a;
        // vertex k joins segment k − 1 and segment k
        (if closed { 0 } else { 1 }..n).any(|k| {
            let (before, v, after) = (self.segment(prev(k, n))[0], self.segment(k)[0], self.segment(k)[1]);
            cross_sign(s, v - a) == 0
                && dot_sign(v - a, v - b) < 0
                && cross_sign(s, before - a) * cross_sign(s, after - a) < 0
        })
    }

    /// The first segment (by index) an end moving `a → b`, on a rope whose
    /// segment runs to `pivot`, would land on or cross: the closed path
    /// meets it and `b` ends on the wall or past it, or `a` sits on it and
    /// `b` leaves it for the side away from the pivot. Moving along the
    /// wall's line is allowed.
    #[must_use]
    pub fn blocking_segment(&self, pivot: P, a: P, b: P) -> Option<[P; 2]> {
        (0..self.segments()).map(|k| self.segment(k)).find(|&[c, d]| {
            let (o1, o2) = (turn(a, b, c), turn(a, b, d));
            let (sa, sb) = (cross_sign(d - c, a - c), cross_sign(d - c, b - c));
            if (o1 == 0 && o2 == 0) || o1 * o2 > 0 || sa * sb > 0 {
                return false; // collinear (along the wall), or apart
            }
            if sa != 0 {
                return true; // from one side onto the wall or through it
            }
            let sp = cross_sign(d - c, pivot - c);
            sb != 0 && sp != 0 && sb != sp
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Fx, Vec2};

    fn p(x: i32, y: i32) -> P {
        Vec2::from_ints(x, y)
    }

    #[test]
    fn either_winding_reads_positive() {
        let cw = [p(0, 0), p(10, 0), p(10, 10), p(0, 10)];
        let ccw = [p(0, 10), p(10, 10), p(10, 0), p(0, 0)];
        for pts in [&cw[..], &ccw[..]] {
            let c = Convex::new(pts);
            assert!(c.strictly_contains(p(5, 5)));
            assert!(!c.strictly_contains(p(10, 5)), "the boundary is not inside");
            assert!(c.meets_segment(p(-5, 5), p(5, 5)));
            assert!(!c.meets_segment(p(-5, 0), p(15, 0)), "along an edge");
            assert_eq!(c.entry_face(p(-5, 5), p(5, 5)).map(|(_, e)| e.x.to_bits() == 0), Some(true));
        }
    }

    #[test]
    fn a_box_answers_as_its_convex_polygon() {
        // coordinates on a small lattice of whole and off-by-an-ulp values,
        // so that segments touch, graze and run along the edges
        let mut seed = 0x2545_F491_4F6C_DD1Du64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed
        };
        // a whole px in [−4, 3], then −1 to +2 ulps
        let mut coord = || {
            let r = next();
            Fx::from_bits((((r & 7) as i32 - 4) << 16) + ((r >> 3) & 3) as i32 - 1)
        };
        for _ in 0..200_000 {
            let (x0, x1) = (coord(), coord());
            let (y0, y1) = (coord(), coord());
            if x0 >= x1 || y0 >= y1 {
                continue;
            }
            let (min, max) = (Vec2::new(x0, y0), Vec2::new(x1, y1));
            let b = AxisBox::new(min, max);
            let v = b.vertices();
            let c = Convex::new(&v);
            let a = Vec2::new(coord(), coord());
            let e = Vec2::new(coord(), coord());
            assert_eq!(b.meets_segment(a, e), c.meets_segment(a, e), "{min:?} {max:?} {a:?} {e:?}");
            assert_eq!(b.meets_segment(a, a), c.meets_segment(a, a), "{min:?} {max:?} {a:?}");
            assert_eq!(b.strictly_contains(a), c.strictly_contains(a), "{min:?} {max:?} {a:?}");
        }
    }

    #[test]
    fn a_folding_wall_is_rejected() {
        assert_eq!(Wall::check(&[p(0, 0), p(10, 0), p(5, 0)], false), Err("folds back on itself"));
        assert_eq!(Wall::check(&[p(0, 0), p(0, 0)], false), Err("a zero-length segment"));
        assert!(Wall::check(&[p(0, 0), p(10, 0), p(10, 10)], false).is_ok());
    }
}
