//! `wedge`: a per-end certificate that no scenery corner lies in a sector
//! about the end's pivot — the cheap reject that lets a frame whose swept
//! triangle lies inside it skip the corner query, exactly.
//!
//! # The certificate
//!
//! A [`Wedge`] built on a scenery (named by its
//! [`fingerprint`](super::SceneryQuery::fingerprint)) about a pivot `P`
//! holds two directions `lo`, `hi` (`lo × hi > 0`, at most a quarter turn
//! apart) and a squared radius `R²`, and promises: no corner `q ≠ P` of the
//! scenery has `|q − P|² ≤ R²` and `q − P` strictly inside the angle
//! `lo → hi` (`lo × v > 0` and `v × hi > 0`).
//!
//! A sub-sweep from `P` with start `d = old − P` and end `e = new − P`
//! wraps only a corner inside the closed triangle `(P, old, new)`, other
//! than `P` ([`super::rope`]). If `d` and `e` are both strictly inside the
//! angle, so is every direction between them (the angle is less than a
//! half turn); if both have `|·|² ≤ R²`, so has every point of the triangle
//! (a disc is convex). The triangle then holds no corner, and the sweep
//! finds none without asking: [`Wedge::covers`] is four exact cross
//! products and two squared lengths.
//!
//! # Building one ([`Wedge::build`])
//!
//! About the end's direction `c = end − P` (at least [`MIN_LEN`] long):
//! `R = 9/8 |c|` (so `R² = |c|² + |c|²/4 + |c|²/64`, exact), the angle
//! capped at `c ± c⊥/2^s` (`c⊥` the quarter turn of `c`, `tan α = 2⁻ˢ`),
//! then narrowed to the nearest corner on each side of `c` among those in
//! the sector — from a query of the parallelogram that contains it
//! (`P + a·c + b·c⊥`, `0 ≤ a ≤ 5/4`, `|b| ≤ 3/2 · 2⁻ˢ`). A corner exactly
//! on the ray of `c` leaves an empty wedge. Every step is a sign of an
//! `i64` product or a shift: no divide, no rounding in any test.
//!
//! For a rope whose metric is not Euclidean ([`Wedge::build_reaching`]),
//! whose taut segment's Euclidean length changes as it turns, the wedge
//! reaches `R = 9/8 (|c_x| + |c_y|)` (at most `9/8·√2 |c|`), and the
//! parallelogram is `0 ≤ a ≤ 2`, `|b| ≤ 2 · 2⁻ˢ`.
//!
//! # Clipped to a wrap point's bent side ([`Wedge::clipped`])
//!
//! About a wrap point `P` with straight direction `u` (from its other
//! neighbour through `P`), the wedge is narrowed to the open half-plane on
//! `c`'s side of the line of `u`: a ray outside it is replaced by `u` or
//! `−u`, where the line enters or leaves the wedge. A sweep from `d` to
//! `e`, both strictly inside the (clipped, less than a half turn wide)
//! wedge, turns only through directions inside it, so it passes neither
//! `u` nor `−u` and ends off the line: the point is not unwrapped
//! ([`super::rope`]'s rule needs the segment to reach `u`), and the
//! triangle holds no corner. [`Wedge::certifies`] is that test.
//!
//! The scenery is trusted to be the one the wedge was built on when the
//! fingerprints are equal; a scenery that gives none
//! ([`SceneryQuery::fingerprint`]
//! returns `None`) is never cached. All-zero bytes are an empty wedge.

use super::orient::{P, diff};
use super::query::SceneryQuery;
use crate::wide::{mul_u32_wide, shr_i64};
use crate::{Fx, Vec2};

/// The shortest segment a wedge is built for (px): 1. A short segment
/// (the lure swinging on a few pixels of line round a corner) turns fast
/// but sweeps a small region, so its wedge is cheap to build and lasts a
/// few frames, where without one every frame asks the corner query.
pub const MIN_LEN: Fx = Fx::from_int(1);

/// A sector about a pivot in which the scenery has no corner (module doc).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Wedge {
    /// The fingerprint of the scenery it was built on.
    stamp: u64,
    /// The pivot.
    pivot: P,
    /// The angle's first ray (a direction from the pivot).
    lo: P,
    /// The angle's last ray.
    hi: P,
    /// `R²`, Q32.32; 0 for an empty wedge.
    r2: u64,
    /// The line it was clipped against ([`Wedge::clipped`]); `0` unclipped.
    clip: P,
    /// The last direction [`Wedge::certifies`] certified, if any.
    last: Option<P>,
}

impl Wedge {
    /// The empty wedge: covers nothing.
    pub const EMPTY: Self =
        Self { stamp: 0, pivot: P::ZERO, lo: P::ZERO, hi: P::ZERO, r2: 0, clip: P::ZERO, last: None };

    /// An empty wedge that remembers the scenery and the pivot it was
    /// asked about (so a pivot that stays put can be built on next time).
    #[must_use]
    pub const fn placeholder(stamp: u64, pivot: P) -> Self {
        Self { stamp, pivot, ..Self::EMPTY }
    }

    /// `true` if it was made on the scenery `stamp` about `pivot`.
    #[must_use]
    #[inline]
    pub fn is_about(&self, stamp: u64, pivot: P) -> bool {
        self.stamp == stamp && self.pivot == pivot
    }

    /// `true` if `x ≠ 0` (a direction from the pivot) is inside the sector.
    #[must_use]
    #[inline]
    pub fn contains(&self, x: P) -> bool {
        x.length_squared() <= self.r2 && self.lo.cross(x) > 0 && x.cross(self.hi) > 0
    }

    /// `true` if the triangle `(pivot, pivot + d, pivot + e)` on the
    /// scenery `stamp` holds no corner other than the pivot (module doc).
    #[must_use]
    #[inline]
    pub fn covers(&self, stamp: u64, pivot: P, d: P, e: P) -> bool {
        self.r2 != 0 && self.is_about(stamp, pivot) && self.contains(d) && self.contains(e)
    }

    /// The wedge narrowed to the open half-plane on `c`'s side of the line
    /// through the pivot along `u ≠ 0` (`c` a direction strictly inside it:
    /// the one it was built about), and remembering `u`: empty if `c` lies
    /// on that line. A sweep between two directions inside the clipped
    /// wedge then passes neither `u` nor `−u` ([`Wedge::certifies`]).
    #[must_use]
    pub fn clipped(self, u: P, c: P) -> Self {
        let empty = Self::placeholder(self.stamp, self.pivot);
        let k = u.cross(c).signum() as i32;
        if self.r2 == 0 || k == 0 || u.x == Fx::MIN || u.y == Fx::MIN {
            return empty;
        }
        // the side's boundary rays: entered at `k·u`, left at `−k·u`
        let (enter, leave) = if k > 0 { (u, -u) } else { (-u, u) };
        // the wedge is less than a half turn wide: with both rays strictly
        // on the side, so is all of it; else the line crosses it at the
        // ray where the side is entered or left
        let inside = |x: P| k * u.cross(x).signum() as i32 > 0;
        let (mut lo, mut hi) = (self.lo, self.hi);
        if !inside(lo) {
            lo = enter;
        }
        if !inside(hi) {
            hi = leave;
        }
        if lo.cross(hi) <= 0 || lo.cross(c) <= 0 || c.cross(hi) <= 0 {
            return empty;
        }
        Self { lo, hi, clip: u, last: None, ..self }
    }

    /// `true` if the wedge was made on the scenery `stamp` about `pivot`,
    /// clipped against `u` (or unclipped, for `u = 0`), and holds `d` and
    /// `e`: the triangle `(pivot, pivot + d, pivot + e)` then holds no
    /// corner other than the pivot, and (clipped) a sweep from `d` to `e`
    /// passes neither `u` nor `−u`, nor is either on the line of `u`.
    /// Remembers `e`, so that a next sweep starting there tests only its end.
    #[must_use]
    #[inline]
    pub fn certifies(&mut self, stamp: u64, pivot: P, u: P, d: P, e: P) -> bool {
        // an empty wedge (r2 = 0) contains nothing: `contains` says so
        let ok = self.is_about(stamp, pivot)
            && self.clip == u
            && (self.last == Some(d) || self.contains(d))
            && self.contains(e);
        if ok {
            self.last = Some(e);
        }
        ok
    }

    /// [`certifies`](Self::certifies) for the sweep that goes on from the
    /// end of the one it last certified, to `e`, about the same pivot and
    /// line, on the same scenery: the caller vouches for those (nothing
    /// moved the pivot or its neighbour since). Remembers `e`.
    #[must_use]
    #[inline]
    pub fn extends(&mut self, e: P) -> bool {
        let ok = self.last.is_some() && self.contains(e);
        if ok {
            self.last = Some(e);
        }
        ok
    }

    /// Builds the wedge about `pivot` around the direction `c` on
    /// `scenery` (fingerprint `stamp`), its angle capped at `tan α = 2⁻ˢ`
    /// (`s ≤ 8`). Empty if `c` is shorter than [`MIN_LEN`] or a corner lies
    /// on its ray within `R`.
    #[must_use]
    pub fn build<S: SceneryQuery + ?Sized>(scenery: &S, stamp: u64, pivot: P, c: P, s: u32) -> Self {
        Self::build_reaching(scenery, stamp, pivot, c, s, false)
    }

    /// [`Wedge::build`], reaching `R = 9/8 (|c_x| + |c_y|)` if `wide`
    /// instead of `9/8 |c|`: the reach a segment needs whose Euclidean
    /// length changes as it turns at a set length in its metric
    /// ([`Metric::EUCLIDEAN`](crate::Metric::EUCLIDEAN) is `false`).
    #[must_use]
    pub fn build_reaching<S: SceneryQuery + ?Sized>(
        scenery: &S,
        stamp: u64,
        pivot: P,
        c: P,
        s: u32,
        wide: bool,
    ) -> Self {
        let empty = Self::placeholder(stamp, pivot);
        let min = MIN_LEN.to_bits().unsigned_abs();
        if c.x.to_bits().unsigned_abs() < min && c.y.to_bits().unsigned_abs() < min {
            return empty;
        }
        let s = s.min(8);
        let raw = |v: P| (i64::from(v.x.to_bits()), i64::from(v.y.to_bits()));
        let (cx, cy) = raw(c);
        // c⊥ = (−c_y, c_x): c × c⊥ = |c|² > 0
        let (px, py) = (-cy, cx);
        // the caps c/4 ± c⊥/2^(s+2), a quarter of the size so they stay in i32
        let fx = |v: i64| Fx::saturate_bits(v);
        let (qx, qy) = (shr_i64(px, s + 2), shr_i64(py, s + 2));
        let (mut lo, mut hi) =
            (Vec2::new(fx((cx >> 2) - qx), fx((cy >> 2) - qy)), Vec2::new(fx((cx >> 2) + qx), fx((cy >> 2) + qy)));
        let len2 = if wide {
            // |c_x| + |c_y| ≤ 2³² (both differences of domain points)
            let m = c.x.to_bits().unsigned_abs() as u64 + c.y.to_bits().unsigned_abs() as u64;
            if m > u64::from(u32::MAX) { u64::MAX } else { mul_u32_wide(m as u32, m as u32) }
        } else {
            c.length_squared()
        };
        let r2 = len2.saturating_add(len2 >> 2).saturating_add(len2 >> 6);
        // the sector lies in P + a·c + b·c⊥, 0 ≤ a ≤ 5/4, |b| ≤ 3/2·2^-s
        // (wide: R/|c| ≤ 9/8·√2, so 0 ≤ a ≤ 2, |b| ≤ 2·2^-s)
        let (ax, ay, bx, by) = if wide {
            (cx << 1, cy << 1, shr_i64(px << 1, s), shr_i64(py << 1, s))
        } else {
            (cx + (cx >> 2), cy + (cy >> 2), shr_i64(px + (px >> 1), s), shr_i64(py + (py >> 1), s))
        };
        let (x0, y0) = (i64::from(pivot.x.to_bits()), i64::from(pivot.y.to_bits()));
        let xs = [x0 + bx, x0 - bx, x0 + ax + bx, x0 + ax - bx];
        let ys = [y0 + by, y0 - by, y0 + ay + by, y0 + ay - by];
        let (mut xmin, mut xmax, mut ymin, mut ymax) = (xs[0], xs[0], ys[0], ys[0]);
        for (&x, &y) in xs.iter().zip(ys.iter()) {
            (xmin, xmax, ymin, ymax) = (xmin.min(x), xmax.max(x), ymin.min(y), ymax.max(y));
        }
        let min = Vec2::new(fx(xmin), fx(ymin));
        let max = Vec2::new(fx(xmax), fx(ymax));
        let mut blocked = false;
        scenery.for_each_corner_in(min, max, |_, corner| {
            // both in the domain: exact
            let v = diff(corner.pos, pivot);
            if v == P::ZERO || v.length_squared() > r2 || lo.cross(v) <= 0 || v.cross(hi) <= 0 {
                return;
            }
            match c.cross(v) {
                k if k > 0 => hi = v,
                k if k < 0 => lo = v,
                _ => blocked = true,
            }
        });
        if blocked || lo.cross(c) <= 0 || c.cross(hi) <= 0 {
            return empty;
        }
        Self { stamp, pivot, lo, hi, r2, clip: P::ZERO, last: None }
    }
}

/// A point as one word: `x` in the low half, `y` in the high half.
const fn pack(v: P) -> u64 {
    (v.x.to_bits() as u32 as u64) | ((v.y.to_bits() as u32 as u64) << 32)
}

/// The point [`pack`] made `w` from.
const fn unpack(w: u64) -> P {
    Vec2::new(Fx::from_bits(w as u32 as i32), Fx::from_bits((w >> 32) as u32 as i32))
}

impl Wedge {
    /// How many words [`Wedge::to_words`] gives.
    pub const WORDS: usize = 8;

    /// The wedge as plain words, for a caller that keeps the cache
    /// outside the rope (the C ABI's `UmiropeWrapCache`):
    /// [`Wedge::from_words`] gives it back. The words are the wedge's
    /// promise about the scenery its fingerprint names, nothing more:
    /// words that are not a wedge's make a promise the scenery need not
    /// keep, so a caller checks them before it trusts them.
    #[must_use]
    #[inline]
    pub const fn to_words(&self) -> [u64; Self::WORDS] {
        let (has, last) = match self.last {
            Some(v) => (1, pack(v)),
            None => (0, 0),
        };
        [self.stamp, pack(self.pivot), pack(self.lo), pack(self.hi), self.r2, pack(self.clip), has, last]
    }

    /// The wedge [`Wedge::to_words`] made `w` from (any words are a
    /// `Wedge`; module doc on what it then promises).
    #[must_use]
    #[inline]
    pub const fn from_words(w: [u64; Self::WORDS]) -> Self {
        let [stamp, pivot, lo, hi, r2, clip, has, last] = w;
        let last = if has != 0 { Some(unpack(last)) } else { None };
        Self { stamp, pivot: unpack(pivot), lo: unpack(lo), hi: unpack(hi), r2, clip: unpack(clip), last }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wrap::{ArrayScenery, Rect, Shapes, Storage};

    fn p(x: i32, y: i32) -> P {
        Vec2::from_ints(x, y)
    }

    #[test]
    fn a_wedge_stops_at_the_nearest_corner_on_each_side() {
        // a box right of a rope hanging from (0, 0), another left of it
        let boxes = [Rect::from_ints(10, 60, 20, 70), Rect::from_ints(-30, 80, -20, 90)];
        let mut storage = Storage::<8, 64, 64>::new();
        let scenery = ArrayScenery::new(Shapes { boxes: &boxes, ..Shapes::default() }, storage.buffers(), 5).unwrap();
        let w = Wedge::build(&scenery, 1, P::ZERO, p(0, 100), 0);
        assert!(w.contains(p(0, 100)));
        assert!(w.contains(p(1, 100)) && w.contains(p(-1, 100)));
        // the nearest corners by angle bound it: (10, 70) and (−20, 90)
        assert!(!w.contains(p(10, 70)) && !w.contains(p(20, 140)));
        assert!(!w.contains(p(-20, 90)));
        assert!(w.contains(p(9, 70)) && w.contains(p(-19, 90)));
        // beyond R = 112.5 px: not covered
        assert!(!w.contains(p(0, 113)) && w.contains(p(0, 112)));
        assert!(w.covers(1, P::ZERO, p(0, 100), p(5, 100)));
        assert!(!w.covers(2, P::ZERO, p(0, 100), p(5, 100)), "another scenery");
        // a corner on the rope's own ray: nothing is certified
        let w = Wedge::build(&scenery, 1, P::ZERO, p(15, 105), 0);
        assert!(!w.contains(p(15, 105)));
        // shorter than MIN_LEN: nothing is built
        let tiny = Vec2::new(Fx::from_bits(1 << 14), Fx::from_bits(1 << 14));
        assert_eq!(Wedge::build(&scenery, 1, P::ZERO, tiny, 0), Wedge::placeholder(1, P::ZERO));
        assert!(Wedge::build(&scenery, 1, P::ZERO, p(3, 4), 0).contains(p(3, 4)), "a 5 px segment has one");
    }

    #[test]
    fn a_wide_wedge_reaches_nine_eighths_of_the_manhattan_length() {
        // nothing near: the sector is bounded by its reach alone
        let boxes = [Rect::from_ints(500, 500, 510, 510)];
        let mut storage = Storage::<4, 64, 64>::new();
        let scenery = ArrayScenery::new(Shapes { boxes: &boxes, ..Shapes::default() }, storage.buffers(), 5).unwrap();
        // |c| = 100, |c_x| + |c_y| = 140: R = 112.5 px, or 157.5 px wide
        let c = p(60, 80);
        let (narrow, wide) =
            (Wedge::build(&scenery, 1, P::ZERO, c, 2), Wedge::build_reaching(&scenery, 1, P::ZERO, c, 2, true));
        assert!(narrow.contains(p(66, 88)) && !narrow.contains(p(78, 104)), "1.1 |c| in, 1.3 |c| out");
        assert!(wide.contains(p(78, 104)) && wide.contains(p(93, 124)), "1.3 and 1.55 |c| in");
        assert!(!wide.contains(p(96, 128)), "1.6 |c| out");
        // the same angle either way
        assert_eq!((narrow.lo, narrow.hi), (wide.lo, wide.hi));
    }

    #[test]
    fn a_wedge_round_trips_through_its_words() {
        let boxes = [Rect::from_ints(10, 60, 20, 70)];
        let mut storage = Storage::<4, 64, 64>::new();
        let scenery = ArrayScenery::new(Shapes { boxes: &boxes, ..Shapes::default() }, storage.buffers(), 5).unwrap();
        let mut w = Wedge::build(&scenery, 7, p(-3, 2), p(-40, 100), 2).clipped(p(-1, 3), p(-40, 100));
        assert!(w.certifies(7, p(-3, 2), p(-1, 3), p(-40, 100), p(-41, 100)), "a wedge with a last direction");
        for w in [w, Wedge::EMPTY, Wedge::placeholder(u64::MAX, p(-16000, 16000))] {
            assert_eq!(Wedge::from_words(w.to_words()), w);
        }
    }

    #[test]
    fn a_clipped_wedge_keeps_to_the_bent_side_of_its_line() {
        // nothing near: the wedge about straight down is c ± 45°
        let boxes = [Rect::from_ints(500, 500, 510, 510)];
        let mut storage = Storage::<4, 64, 64>::new();
        let scenery = ArrayScenery::new(Shapes { boxes: &boxes, ..Shapes::default() }, storage.buffers(), 5).unwrap();
        let c = p(0, 100);
        let w = Wedge::build(&scenery, 1, P::ZERO, c, 0);
        assert!(w.contains(p(-60, 80)) && w.contains(p(60, 80)));
        // a wrap point whose straight direction is 20° off c, to the right
        let u = p(36, 100);
        let mut k = w.clipped(u, c);
        // c's side is kept, the line itself and the far side are not
        assert!(k.contains(p(-60, 80)) && k.contains(p(35, 100)));
        assert!(!k.contains(p(36, 100)) && !k.contains(p(72, 200)) && !k.contains(p(60, 80)));
        // certifies: only for the line it was clipped against
        assert!(k.certifies(1, P::ZERO, u, p(0, 100), p(-10, 100)));
        assert!(!k.certifies(1, P::ZERO, p(37, 100), p(0, 100), p(-10, 100)));
        assert!(!k.certifies(1, P::ZERO, u, p(0, 100), p(40, 100)), "past the line");
        // the line on the other side: the left ray is the cut
        let mut k = w.clipped(p(-36, 100), c);
        assert!(k.contains(p(60, 80)) && !k.contains(p(-60, 80)) && !k.contains(p(-36, 100)));
        assert!(k.certifies(1, P::ZERO, p(-36, 100), p(1, 100), p(30, 100)));
        // c on the line: nothing certified
        assert_eq!(w.clipped(p(0, 50), c), Wedge::placeholder(1, P::ZERO));
        // the line outside the wedge: unchanged but for the record of it
        let k = w.clipped(p(100, -10), c);
        assert!(k.contains(p(-60, 80)) && k.contains(p(60, 80)));
    }
}
