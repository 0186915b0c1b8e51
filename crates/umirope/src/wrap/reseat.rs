//! `reseat`: a free end's Verlet state put on its new pivot's circle after
//! a frame whose wraps or unwraps moved that pivot, so that the event
//! gives the swing no kick.
//!
//! # Why
//!
//! An end's velocity is `pos − prev` (Verlet). On a taut rope whose other
//! end is locked, the end moves on a circle about its pivot, and on an
//! ordinary frame both `prev` and `pos` lie on that circle: the chord
//! between them is the velocity, and the `Arc` solve keeps its length
//! exactly (no gravity). On a frame where a wrap or an unwrap moved the
//! pivot from `P` to `q`, the solve leaves `pos` on the new circle (about
//! `q`) while `prev` is still on the old one (about `P`): the chord
//! `pos − prev` then has a part along the new radius, the next frames'
//! solve removes it and the speed jumps (up at a wrap, down at an unwrap),
//! which no tension normal to the velocity could do.
//!
//! # The rule
//!
//! On such a frame, with the end free, the other end locked, the solve
//! `Rigid` or `Arc`, the rope taut (the solve moved the end) and the end's
//! `prev` where the last frame left it (no collision or push set it), the
//! end's `prev` is replaced by `prev'`, the point of the circle about `q`
//! through `pos` (radius `r = |pos − q|`) a chord `s'` behind `pos`:
//!
//! ```text
//! c = pos − q,   k₁ = s'²/(2r²),   k₂ = √(k₁(2 − k₁))
//! pos − prev' = k₁·c + σ·k₂·c⊥          (σ: the sense the end turns about q)
//! ```
//!
//! so that `|pos − prev'| = s'` and both lie on the new circle, as on an
//! ordinary frame. The speed `s'` is the one an ordinary frame would have
//! given: the `Arc` step about the old pivot `P` from the same state, `x* =
//! x + λ*·û` (`x` the predicted position, `û` the unit direction from
//! `prev` to `P`, `λ*` the near root of `|x + λû − P| = |prev − P|`), whose
//! chord is `v* = x* − prev`; with gravity `g`, the work done between the
//! midpoints of that chord and of the new one is added:
//!
//! ```text
//! s'² = |v*|² + 2g·(pos − x*) − g·(v' − v*)      (v' = pos − prev', once refined)
//! ```
//!
//! With no gravity `s' = |v*|`: the speed across the event is the speed
//! before it, to the rounding of one `prev` (an ulp or two, as on an ordinary
//! frame; `tests/continuity.rs` in the wrap crate measures it). A `Rigid`
//! rope is given the same speed, which is at most what an ordinary `Rigid`
//! frame keeps (its solve shortens the chord every frame).
//!
//! The end is left where the solve put it: on the event frame that is the
//! layer's exact `Arc` step ([`WrapRope`](super::WrapRope), "Arc and
//! wrapping"), which lands on the exact circle, while the core's solve on
//! the ordinary frames after it holds a taut end a little outside it
//! (its rounding: about 0.003 px for a 3 px/frame line of 35 px). Over the
//! next few frames the end settles out to that radius, and its speed `s`
//! changes by about `s·e/r` (`e` the radius it settles out by) as it does
//! after a start on the exact circle: that is the core's solve, not the
//! event.
//!
//! A rope with both ends free is left as the solve made it: its ends trade
//! energy through the tension, so neither moves on a circle about its
//! pivot. A slack rope (the solve did not move the end) keeps its
//! velocity: it has no tension to kick it.
//!
//! Exact integer arithmetic: `i64`/`i128` products, the digit-by-digit
//! square root ([`isqrt_round`]), and `1/r²` from the reciprocal square root
//! with two Newton steps ([`rsqrt_mantissa`], relative error 1.1e-9). No
//! divide, no float; an input it cannot handle (a chord longer than the
//! circle's diameter, a prediction off the old circle, a result outside
//! the domain) leaves the end as the solve left it.

use super::collide;
use super::orient::P;
use crate::rope::POS_LIMIT;
use crate::rsqrt::{isqrt_round, rsqrt_mantissa};
use crate::wide::leading_zeros_u64;
use crate::{End, Fx, Metric, NoOps, Recip, Rope, Side, Solve, Vec2};

/// One px in the working scale of [`reseat`]: 2³² (16.16 raw `<< 16`).
const Q: u32 = 32;

/// Puts `side`'s free end's `prev` on the circle about its pivot `to`
/// through its position (module doc), after the solve of a frame whose
/// events moved its pivot from `from`. `pre`: its position before the
/// solve (the Verlet prediction); `last`: where the last frame left it.
#[cold]
#[inline(never)]
pub(super) fn reseat<M: Metric, R: Recip, const CAP: usize>(
    rope: &mut Rope<Fx, M, R, CAP>,
    side: Side,
    pre: P,
    from: P,
    to: P,
    last: P,
) {
    let cfg = rope.config();
    if !matches!(cfg.solve, Some(Solve::Rigid | Solve::Arc)) {
        return;
    }
    let (end, other) = match side {
        Side::A => (*rope.a(), *rope.b()),
        Side::B => (*rope.b(), *rope.a()),
    };
    if end.locked || !other.locked || end.prev != last || end.pos == pre {
        return;
    }
    let g = cfg.gravity.unwrap_or(Vec2::ZERO);
    if let Some(prev) = reseated_prev(end, pre, from, to, g) {
        // in the domain (clamped): accepted
        let _ = rope.set_end(side, End { prev, ..end });
    }
}

/// 16.16 `v` in the working scale (2⁻³² px), as `i128`.
fn wide(v: P) -> [i128; 2] {
    [i128::from(v.x.to_bits()) << 16, i128::from(v.y.to_bits()) << 16]
}

/// `a·b` of two working-scale vectors, in 2⁻⁶⁴ px². The components are
/// below 2⁴⁸ in magnitude (16.16 values, differences of two, or steps of
/// a few px), so each product is below 2⁹⁶: exact in `i128`.
fn dot(a: [i128; 2], b: [i128; 2]) -> i128 {
    a[0] * b[0] + a[1] * b[1]
}

/// The new `prev` of [`reseat`]'s end, or `None` where the rule does not
/// apply.
fn reseated_prev(end: End<Fx>, pre: P, from: P, to: P, g: P) -> Option<P> {
    let x = end.prev;
    // the ordinary `Arc` step about the old pivot: x* = pre + λ*·û, on
    // the circle of radius |x − P| (the root as in `WrapRope::arc_step`)
    let toward = from - x;
    if toward == P::ZERO {
        return None;
    }
    let uh = collide::unit(toward);
    let radius = isqrt_round(toward.length_squared());
    let a = pre - from;
    // b = a·û, 16.16 in i64: |a| < 2^31.5 raw and |û| < 1 + 2⁻⁸, so |b| < 2³²
    let b = a.dot(uh) >> 16;
    let disc = i128::from(b) * i128::from(b) - i128::from(a.length_squared()) + i128::from(radius) * i128::from(radius);
    if disc < 0 {
        return None;
    }
    let root = i128::from(isqrt_round(u64::try_from(disc).ok()?));
    // λ* ≥ 0: a prediction inside the circle is not pulled
    let lambda = (-i128::from(b) - root).max(0);
    let step = [lambda * i128::from(uh.x.to_bits()), lambda * i128::from(uh.y.to_bits())];
    let (pre_w, pos_w, x_w) = (wide(pre), wide(end.pos), wide(x));
    let star = [pre_w[0] + step[0], pre_w[1] + step[1]];
    let vs = [star[0] - x_w[0], star[1] - x_w[1]];
    let g_w = wide(g);
    // s'² = |v*|² + 2g·(pos − x*) − g·(v' − v*), in 2⁻⁶⁴ px²
    let base = dot(vs, vs) + 2 * dot(g_w, [pos_w[0] - star[0], pos_w[1] - star[1]]);
    let c = end.pos - to;
    // the sense the end turns about its new pivot: that of its motion this frame
    let sense = match c.cross(end.pos - x).signum() {
        0 => return None,
        s => i128::from(s),
    };
    let mut v = chord(c, base, sense)?;
    if g != P::ZERO {
        // once refined: the new chord's midpoint is pos − v'/2
        v = chord(c, base - dot(g_w, [v[0] - vs[0], v[1] - vs[1]]), sense)?;
    }
    // prev' = pos − v', rounded to 16.16 (half up)
    let half = 1i128 << (Q - 17);
    let back = |p: Fx, v: i128| {
        let bits = i128::from(p.to_bits()) - ((v + half) >> (Q - 16));
        let bits = bits.clamp(i128::from(i64::MIN), i128::from(i64::MAX));
        Fx::saturate_bits(i64::try_from(bits).unwrap_or(0)).clamp(-POS_LIMIT, POS_LIMIT)
    };
    Some(Vec2::new(back(end.pos.x, v[0]), back(end.pos.y, v[1])))
}

/// The chord `pos − prev'` of the circle of radius `|c|` ending at `pos`
/// (`c = pos − q`), of squared length `s2` (2⁻⁶⁴ px²), turning with
/// `sense`, in the working scale; `None` if `s2 ≤ 0`, `c = 0` or the chord
/// would be longer than the diameter.
fn chord(c: P, s2: i128, sense: i128) -> Option<[i128; 2]> {
    let rr = c.length_squared();
    if s2 <= 0 || rr == 0 {
        return None;
    }
    // s'² in raw² units (2⁻³² px², like |c|²): below 2⁶⁴ for a chord
    // within the domain
    let t = u64::try_from(s2 >> Q).ok()?;
    // 1/r² = y²·2^(e − 124), y ≈ 2³¹/√g, g = (r² << e)/2⁶² ∈ [1, 4)
    let e = leading_zeros_u64(rr) & !1;
    let y = u128::from(rsqrt_mantissa::<256, 2, _>(rr << e, &mut NoOps));
    // k₁ = s'²/(2r²), Q.62: t·y²·2^(e − 63)
    let k1 = u128::from(t).checked_mul(y * y)? >> (63 - e);
    let two = 1u128 << 63;
    if k1 > two {
        return None;
    }
    // k₂ = √(k₁(2 − k₁)), Q.31 (the product, Q.124, is at most 2¹²⁴)
    let k2 = i128::from(isqrt_round(u64::try_from((k1 * (two - k1)) >> 62).ok()?));
    let k1 = i128::try_from(k1).ok()?;
    let (cx, cy) = (i128::from(c.x.to_bits()), i128::from(c.y.to_bits()));
    // k₁·c (Q.62 × 16.16 → 2⁻³² px: >> 46) + σ·k₂·c⊥ (Q.31 × 16.16: >> 15), c⊥ = (−c_y, c_x)
    let round = |v: i128, k: u32| (v + (1 << (k - 1))) >> k;
    Some([round(k1 * cx, 46) + sense * round(-k2 * cy, 15), round(k1 * cy, 46) + sense * round(k2 * cx, 15)])
}
