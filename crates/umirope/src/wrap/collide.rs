//! `collide`: the optional end-collision effect, decided exactly — a free
//! end cannot pass into a solid or through a wall; it stops at the
//! surface, slides along it, or sticks to it (the lure hooks on).
//!
//! # The rule ([`resolve`])
//!
//! An end moved `last → pos` this frame. If the path is clear
//! ([`SceneryQuery::blocks_path`]) nothing happens. Otherwise the end goes
//! as far along it as it can: the farthest point of the path, found by
//! bisection on the parameter (`t = k/2ⁿ`, `n ≤ 24`, shifts only), from
//! which the way back to `last` is clear. Touching a solid's boundary is
//! clear; landing on a wall is not. Then:
//!
//! - **Stop**: the end stays there, velocity zero.
//! - **Stick**: the same, and the end is locked (`Event::Hooked`) — unless
//!   the other end is locked too and the rope, measured round its wraps,
//!   would then be longer than its set length (a frame's motion can carry
//!   an end past the line's reach before the solve pulls it back): no solve
//!   could take that excess out, so the end only stops there, free, and
//!   the solve pulls it back. A spring's line may stretch, and sticks
//!   anywhere.
//! - **Slide**: the rest of the motion `r = pos − stop` is projected on the
//!   face it met, `r_t = t̂ (r · t̂)` (`t̂` the unit edge direction; exact on
//!   an axis-aligned face, within a few ulps on others), kept on the
//!   outside of the face's line (nudged out by doubling ulp steps if the
//!   rounding put it in), and followed as far as it is clear. The velocity
//!   keeps its part along the face if it pointed in (`v − n(v·n)`), all of
//!   it otherwise: an inelastic contact.
//!
//! An end that sits exactly on a face (a whole-pixel wall, say) and moves
//! into it stops at once and slides from there: the slide leg along the
//! face's line is clear, so the end moves on, where a ray cast from the
//! boundary would report a hit at 0 and freeze it.
//!
//! After the solve ([`settle`]): the solve moves an end along its segment,
//! and its rounding may not carry the end into a solid or across a wall —
//! the farthest clear point of a path can lie a fraction of an ulp from a
//! wall, and a step of the rounded `d·(share/|d|)` toward the pivot can
//! land across it. Nor may keeping it out undo the pull: the end goes to
//! a clear point within 2 ulps that leaves its segment no longer, so a
//! `Rigid` solve still takes out the whole excess (the exact bound is
//! [`settle`]'s).
//!
//! No divide: the unit direction comes from the exact square root and the
//! reciprocal table (`Lut<256, 1>`), a bisection step is a shift.

use super::orient::{P, cross_sign};
use super::query::{Face, SceneryQuery};
use crate::rope::POS_LIMIT;
use crate::wide::{leading_zeros_u32, leading_zeros_u64, mul_i32_i64, shr_i64};
use crate::{End, Fx, NoOps, Real, Vec2};

/// How a free end meets scenery.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum EndCollision {
    /// It stops at the surface and loses its velocity.
    Stop,
    /// It stops at the surface and keeps moving along it.
    Slide,
    /// It stops at the surface and locks there (a lure hooking on):
    /// [`Event::Hooked`](super::Event::Hooked); never where, with the other
    /// end locked, the line would be longer than its set length (module
    /// doc).
    Stick,
}

/// The result of a collision: the path now bends at `via`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Contact {
    /// Where the end met the surface.
    pub via: P,
    /// The end after the collision: position, and `prev` set so that
    /// `pos − prev` is the velocity it keeps.
    pub end: End<Fx>,
}

/// The most bisection steps along a path (a 256 px motion resolves to 1 ulp).
const BISECT_BITS: u32 = 24;

/// The farthest point of `a → b` clear of the scenery from `a`, and the
/// first blocked point past it (`(a, a)` if `a` itself is inside a solid).
/// `b` must be blocked.
fn clear_until<S: SceneryQuery + ?Sized>(scenery: &S, pivot: P, a: P, b: P) -> (P, P) {
    if scenery.blocks_path(pivot, a, a) {
        return (a, a);
    }
    let (dx, dy) =
        (i64::from(b.x.to_bits()) - i64::from(a.x.to_bits()), i64::from(b.y.to_bits()) - i64::from(a.y.to_bits()));
    let most = dx.unsigned_abs().max(dy.unsigned_abs());
    // one step ≈ one ulp along the longer axis, at most 2^24 steps
    let bits = (u64::BITS - leading_zeros_u64(most)).min(BISECT_BITS);
    let at = |k: i32| {
        // a + d·k/2^bits, floor; between a and b, so in the domain
        // (|d| < 2³³ and k ≤ 2²⁴: the product fits in i64)
        let x = i64::from(a.x.to_bits()) + shr_i64(mul_i32_i64(k, dx), bits);
        let y = i64::from(a.y.to_bits()) + shr_i64(mul_i32_i64(k, dy), bits);
        Vec2::new(Fx::saturate_bits(x), Fx::saturate_bits(y))
    };
    // a probe that rounds back to `a` is the clear `[a, a]` asked above
    let blocked = |k: i32| {
        let x = at(k);
        x != a && scenery.blocks_path(pivot, a, x)
    };
    let (mut lo, mut hi) = (0i32, 1i32 << bits);
    if dx == 0 || dy == 0 {
        // an axis-aligned motion: every probe lies on the ray from a, and
        // each probed segment holds the shorter ones, so being blocked is
        // monotone along them (a segment that meets a solid's inside, or
        // lands on or crosses a wall, still does when it is longer). The
        // clear-to-blocked step bisection finds is then the only one, and
        // doubling from a finds it in 2·log₂ k probes: one or two for an
        // end resting on a surface, which bisection would spend `bits` on
        let mut k = 1;
        while k < hi {
            if blocked(k) {
                hi = k;
            } else {
                lo = k;
                k <<= 1;
            }
        }
    }
    while hi - lo > 1 {
        let mid = (lo + hi) >> 1;
        if blocked(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    (at(lo), at(hi))
}

/// `r` projected on the direction of `edge`: exact on an axis-aligned
/// edge, else `t̂ (r · t̂)` with `t̂` in 16.16 (error ≈ `|r| · 2⁻¹⁶`).
#[must_use]
pub fn project(r: P, edge: P) -> P {
    if edge.x == Fx::ZERO {
        return Vec2::new(Fx::ZERO, r.y);
    }
    if edge.y == Fx::ZERO {
        return Vec2::new(r.x, Fx::ZERO);
    }
    let unit = unit(edge);
    let s = Fx::saturate_bits(r.dot(unit) >> 16);
    unit.scale(s)
}

/// The unit vector along `v ≠ 0` in 16.16 (each component within a few
/// ulps), by the exact square root and the reciprocal table: `v` is first
/// scaled so its larger component is in `[2²⁸, 2²⁹)` raw, its length then
/// in `[4096, 11586)` px and `1/|v|` a precise `FxInv`.
#[must_use]
pub fn unit(v: P) -> P {
    let m = v.x.to_bits().unsigned_abs().max(v.y.to_bits().unsigned_abs());
    let lz = leading_zeros_u32(m);
    let scale = |c: Fx| {
        let b = c.to_bits();
        Fx::from_bits(if lz >= 3 { b << (lz - 3) } else { b >> (3 - lz) })
    };
    let e = Vec2::new(scale(v.x), scale(v.y));
    let len = Fx::hypot(e, &mut NoOps);
    let inv = len.recip_lut::<256, 1, _>(&mut NoOps);
    Fx::scale_frac(e, Fx::ONE, inv, &mut NoOps)
}

/// Which side of `face` is in: the sign of `edge × (x − from)` there, or
/// 0 if it cannot be told (a wall with the end and its pivot on its line).
fn inward(face: &Face, stop: P, pivot: P) -> i32 {
    if face.solid {
        return 1;
    }
    // a wall: the side the end is not on (or, on the wall, the pivot is not on)
    match cross_sign(face.edge, stop - face.from) {
        0 => -cross_sign(face.edge, pivot - face.from),
        s => -s,
    }
}

/// `target`, moved out of the face's inside: a solid's closed outside, or
/// strictly the end's side of a wall, by doubling ulp steps along the
/// outward normal's signs.
fn outside(face: &Face, inward: i32, target: P) -> P {
    let bad = |q: P| {
        let s = inward * cross_sign(face.edge, q - face.from);
        if face.solid { s > 0 } else { s >= 0 }
    };
    if inward == 0 || !bad(target) {
        return target;
    }
    // d(e × w)/dw = (−e_y, e_x): step against it, times the inward sign
    let sx = -inward * face.edge.y.to_bits().signum();
    let sy = inward * face.edge.x.to_bits().signum();
    let mut k = 1i32;
    while k < (1 << 20) {
        let q = Vec2::new(
            target.x.saturating_add(Fx::from_bits(sx * k)).clamp(-POS_LIMIT, POS_LIMIT),
            target.y.saturating_add(Fx::from_bits(sy * k)).clamp(-POS_LIMIT, POS_LIMIT),
        );
        if !bad(q) {
            return q;
        }
        k <<= 1;
    }
    target
}

/// The offsets (in ulps) of the points within 2 ulps of a point on both
/// axes, nearest first (ties in a fixed order): [`settle`]'s candidates.
#[rustfmt::skip]
const NEAR: [(i8, i8); 24] = [
    (0, -1), (-1, 0), (1, 0), (0, 1),
    (-1, -1), (1, -1), (-1, 1), (1, 1),
    (0, -2), (-2, 0), (2, 0), (0, 2),
    (-1, -2), (1, -2), (-2, -1), (2, -1), (-2, 1), (2, 1), (-1, 2), (1, 2),
    (-2, -2), (2, -2), (-2, 2), (2, 2),
];

/// Where the solve may leave a free end it moved `before → pos` (on a
/// rope whose segment runs to `pivot`, `before` clear): `pos` if that
/// motion is clear ([`SceneryQuery::blocks_path`]); else the nearest
/// point within 2 ulps of `pos` on both axes (of equal distances, the
/// first in a fixed order) whose motion from `before` is clear and that
/// `fits`; else, if none is, the farthest clear point of the motion, by
/// the bisection of [`resolve`].
/// The wrap layer's `fits` is: the end's segment, in the rope's metric,
/// no longer than at `pos`, or than `(2, 2)` ulps (when the solve put the
/// end on its pivot, a wall's vertex an end may not land on).
///
/// The solve moves an end along its segment, which is clear of the
/// scenery, so only its rounding (an ulp or so across the segment) can
/// block it, and only where the end rests on or within an ulp of a
/// surface — which the exact `Stop` and `Slide` leave it at, the farthest
/// clear point of its path: an end sliding along an edge, its segment
/// lying on that edge, can be rounded into the solid; an end sliding down
/// a wall, its segment running along the wall from the wall's end, onto
/// the wall's line or across it; an end pulled onto its pivot, a wall's
/// vertex, lands on the wall.
///
/// **The excess.** A `Rigid` rope with end collision on therefore ends a
/// frame with at most the excess the same solve leaves with end collision
/// off, from the same state, plus the length of `(2, 2)` ulps in the
/// rope's metric (3 ulps in `Magnitude`) for each free end: keeping an end
/// out takes nothing else from the solve's pull. The one exception is an
/// end wedged where no point within 2 ulps of the solve's is clear and
/// fits (a gap of less than 2 ulps between surfaces): it stops at the
/// farthest clear point of the solve's motion, and the rest of the excess
/// waits for the next frame
/// (`a_rigid_rope_keeps_its_length_with_end_collision_on`, wrap crate).
///
/// Without the test on the motion, an end resting a fraction of an ulp
/// from a wall would be pulled across it, and its segment would cross the
/// wall (`regression_the_solve_pulls_a_resting_end_across_a_wall`).
/// Without the nearby points, the bisection's probes of a motion along a
/// wall, rounded down, all lie on the wall's line: an end sliding down a
/// wall would be held where it is every frame, and the rope would stretch
/// without bound (`the_solve_pulls_an_end_sliding_down_a_wall_fully`).
/// Exact.
pub fn settle<S: SceneryQuery + ?Sized>(
    scenery: &S,
    pivot: P,
    before: P,
    pos: P,
    mut fits: impl FnMut(P) -> bool,
) -> P {
    let clear = |q: P| q == before || !scenery.blocks_path(pivot, before, q);
    if clear(pos) {
        return pos;
    }
    let near = NEAR.iter().map(|&(dx, dy)| {
        let q =
            Vec2::new(pos.x.saturating_add(Fx::from_bits(dx.into())), pos.y.saturating_add(Fx::from_bits(dy.into())));
        clamp(q)
    });
    for q in near {
        if fits(q) && clear(q) {
            return q;
        }
    }
    clear_until(scenery, pivot, before, pos).0
}

fn clamp(p: P) -> P {
    p.clamp(-POS_LIMIT, POS_LIMIT)
}

/// The exact end collision (module doc) for an end that moved
/// `last → end.pos` on a rope whose segment runs to `pivot`; `None` if the
/// path is clear.
pub fn resolve<S: SceneryQuery + ?Sized>(
    scenery: &S,
    mode: EndCollision,
    pivot: P,
    last: P,
    end: End<Fx>,
) -> Option<Contact> {
    if !scenery.blocks_path(pivot, last, end.pos) {
        return None;
    }
    let (stop, next) = clear_until(scenery, pivot, last, end.pos);
    let halt = |locked| Some(Contact { via: stop, end: End { pos: stop, prev: stop, locked } });
    match mode {
        EndCollision::Stop => halt(end.locked),
        EndCollision::Stick => halt(true),
        EndCollision::Slide => {
            let Some(face) = scenery.face(pivot, stop, next) else { return halt(end.locked) };
            let side = inward(&face, stop, pivot);
            // r_t = t̂ (r · t̂): the rest of the motion, along the face
            let along = project(end.pos - stop, face.edge);
            let target = outside(&face, side, clamp(stop + along));
            // (no motion left: `stop` is clear, so `[stop, stop]` is)
            let pos = if target != stop && scenery.blocks_path(pivot, stop, target) {
                clear_until(scenery, pivot, stop, target).0
            } else {
                target
            };
            // v − n(v·n) if v points in, else v
            let vel = end.pos - end.prev;
            let keep = if side * cross_sign(face.edge, vel) > 0 { project(vel, face.edge) } else { vel };
            let prev = clamp(pos - keep);
            Some(Contact { via: stop, end: End { pos, prev, locked: end.locked } })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `WrapRope::arc_step` keeps `b = a·û` in 32 bits on `|û| < 1 + 2⁻⁸`.
    #[test]
    fn a_unit_vector_is_never_longer_than_one_and_a_little() {
        let bound = (1u64 << 32) + (1 << 25); // (1 + 2⁻⁸)² < 1 + 2⁻⁷, Q32.32
        let mut seed = 0x9E37_79B9_7F4A_7C15u64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed
        };
        let edges = [i32::MIN, i32::MIN + 1, -1, 0, 1, 2, 3, 0xFFFF, 0x1_0000, i32::MAX];
        let pairs = edges.iter().flat_map(|&x| edges.iter().map(move |&y| (x, y)));
        let random = (0..200_000).map(|_| {
            let r = next();
            // every magnitude: a random word shifted down by a random amount
            let (sx, sy) = ((r >> 40) as u32 & 31, (r >> 45) as u32 & 31);
            ((r as i32) >> sx, ((r >> 32) as i32) >> sy)
        });
        for (x, y) in pairs.chain(random) {
            let v = Vec2::new(Fx::from_bits(x), Fx::from_bits(y));
            if v == P::ZERO {
                continue;
            }
            let u = unit(v);
            assert!(u.length_squared() < bound, "{x} {y}: |û|² = {:#x}", u.length_squared());
        }
    }
}
