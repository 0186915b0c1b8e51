//! `FxInv`: the 16.16 form of an inverse `1/x`, and the two ways the rope
//! uses one ([`mul_inv`], [`scale_frac`]).
//!
//! A 16.16 value of `1/|d|` for a 100 px segment has only ~10 significant
//! bits, so an inverse is kept as a normalised Q1.31 mantissa and a shift:
//! `a / x = (a.bits · y) >> shift`. The reciprocal tables
//! ([`crate::recip`]) and the reciprocal-square-root tables
//! ([`crate::rsqrt`]) produce it; nothing here looks anything up.

use crate::fx::Fx;
use crate::vec2::Vec2;
use crate::wide::{mul_i32_i64, mul_i32_u32_wide, shl_u64, shr_i64};

/// The 16.16 form of an inverse: `a / x ≈ (a.bits · y) >> shift`, rounded.
///
/// `y` is a mantissa in Q1.31 (`2³¹` means 1.0) and `shift` is in
/// `[15, 47]` for every inverse the crate builds (a hand-built one may hold
/// anything: [`mul_inv`] and [`scale_frac`] accept any value without
/// panicking). Plain data, so a rope that holds one stays `Copy`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct FxInv {
    /// The mantissa, Q1.31.
    pub y: u32,
    /// The right shift that puts `a.bits · y` back into 16.16.
    pub shift: u32,
    /// `true` when `y` has at most 16 significant bits (a table entry used
    /// as is), so the scaling multiply is a 32×16 one.
    pub narrow: bool,
}

impl FxInv {
    /// The inverse that scales everything to 0 (for `1/0`).
    pub const ZERO: Self = Self { y: 0, shift: 16, narrow: true };
}

/// `a · inv` in 16.16, rounded to nearest, saturating:
/// `(a.bits · y + 2^(shift−1)) >> shift`.
#[must_use]
#[inline(always)]
pub fn mul_inv(a: Fx, inv: FxInv) -> Fx {
    // |a.bits| ≤ 2³¹ and y < 2³², so the product fits in i64; an `FxInv`
    // built by hand may hold any shift and y, so keep the shift in [1, 62]
    // and let the rounding term saturate rather than overflow
    let shift = inv.shift.clamp(1, 62);
    let p = mul_i32_u32_wide(a.to_bits(), inv.y);
    Fx::saturate_bits(shr_i64(p.saturating_add(shl_u64(1, shift - 1) as i64), shift))
}

/// `v · clamp(num/x, 0, 1)` for `inv = 1/x`, the ratio held in Q0.32:
/// `k = (num.bits · y) >> (shift − 16)`, then `(v · k + 2³¹) >> 32` per
/// component, rounded to nearest. A shift below 16 (only for
/// `x < 2⁻¹⁵ px`) takes any positive ratio as 1.
#[must_use]
#[inline(always)]
pub fn scale_frac(v: Vec2<Fx>, num: Fx, inv: FxInv) -> Vec2<Fx> {
    const ONE_Q32: i64 = 1 << 32;
    // |num.bits| ≤ 2³¹ and y < 2³²: the product fits in i64
    let p = mul_i32_u32_wide(num.to_bits(), inv.y);
    // shift − 16 in [0, 62] (any larger shift leaves only the sign: 62 does too)
    let k = shr_i64(p, inv.shift.saturating_sub(16).min(62));
    let k = if inv.shift < 16 { if p > 0 { ONE_Q32 } else { 0 } } else { k };
    scale_by(v, k.clamp(0, ONE_Q32))
}

/// [`scale_frac`] for `num ∈ [0, x)` and an inverse of `x` that the
/// crate's tables built (`shift ∈ [15, 47]`): the same value, with the
/// checks that only other inputs need left out (the rope's solve, whose
/// share of the excess is below the segment's length).
///
/// For such inputs `p = num.bits · y` is in `[0, 2⁶³)`, so the ratio
/// `k = p >> (shift − 16)` needs no lower clamp; a shift of 15 comes only
/// from `x ≤ 1 ulp`, where `num < x` leaves `num = 0` and `p = 0`, which
/// every shift maps to the same `k = 0` as [`scale_frac`]'s rule. The
/// shift is masked to `[0, 63]`, so no input panics; outside the stated
/// inputs the value is not [`scale_frac`]'s.
#[must_use]
#[inline(always)]
pub(crate) fn scale_frac_below(v: Vec2<Fx>, num: Fx, inv: FxInv) -> Vec2<Fx> {
    const ONE_Q32: i64 = 1 << 32;
    // |num.bits| ≤ 2³¹ and y < 2³²: the product fits in i64
    let p = mul_i32_u32_wide(num.to_bits(), inv.y);
    let k = shr_i64(p, inv.shift.wrapping_sub(16) & 63).min(ONE_Q32);
    // a negative num (outside the contract) would give k < 0: kept above
    // −2³² so that the products below stay in i64
    scale_by(v, k.max(-ONE_Q32))
}

/// `v · k` for `k ∈ [−2³², 2³²]` (Q0.32), each component rounded to
/// nearest: `(c.bits · k + 2³¹) >> 32`.
#[inline(always)]
fn scale_by(v: Vec2<Fx>, k: i64) -> Vec2<Fx> {
    // |c.bits| ≤ 2³¹ and |k| ≤ 2³², so the products fit in i64
    let scale = |c: Fx| Fx::from_bits(((mul_i32_i64(c.to_bits(), k) + (1 << 31)) >> 32) as i32);
    Vec2::new(scale(v.x), scale(v.y))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ops::NoOps;
    use crate::{recip, rsqrt};

    /// A length from a seed: every octave from 1 ulp to 32767 px.
    fn length(k: u64) -> i32 {
        let bits = ((k & 31) as u32).min(30);
        let mant = (k >> 8) as i32 & ((1 << bits) - 1);
        ((1i32 << bits) | mant).min(i32::MAX - 1)
    }

    /// `scale_frac_below` is `scale_frac` for every numerator in `[0, x)`
    /// and every inverse of `x` the crate builds (the reciprocal tables
    /// and the folded root's, whose zero vector's inverse it leaves alone).
    #[test]
    fn scale_frac_below_is_scale_frac_for_a_numerator_below_the_length() {
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed
        };
        for _ in 0..200_000 {
            let x = Fx::from_bits(length(next()));
            let lim = (1i64 << 30) - 1;
            let c = |r: u64| Fx::from_bits((((r >> 1) as i64 & ((1 << 31) - 1)) - (1 << 30)).max(-lim) as i32);
            let v = Vec2::new(c(next()), c(next()));
            let d = Vec2::new(c(next()).shr((next() as u32 & 31).min(29)), c(next()).shr((next() as u32 & 31).min(29)));
            let invs = [
                recip::inv_lut::<256, 1, _>(x, &mut NoOps),
                recip::inv_lut::<16, 0, _>(x, &mut NoOps),
                recip::inv_folded::<256, _>(x, &mut NoOps),
                recip::inv_int::<256, _>(x, &mut NoOps),
            ];
            let r = next();
            let num = Fx::from_bits(match r & 3 {
                0 => 0,
                1 => x.to_bits() - 1,
                _ => ((r >> 2) as i32 & i32::MAX).min(x.to_bits() - 1),
            });
            for inv in invs {
                assert_eq!(scale_frac_below(v, num, inv), scale_frac(v, num, inv), "{x:?} {num:?} {inv:?}");
            }
            // the folded root's inverse, the zero vector's included
            if let Some((len, inv)) = rsqrt::hypot_folded_fit_below::<256, _>(d, &mut NoOps) {
                let full = rsqrt::hypot_folded_fit::<256, _>(d, &mut NoOps);
                assert_eq!(Some(len), full.map(|f| f.0));
                let full_inv = full.map_or(inv, |f| f.1);
                for num in [0, len.to_bits() >> 1, len.to_bits() - 1] {
                    let num = Fx::from_bits(num.max(0));
                    if num < len || num.to_bits() == 0 {
                        assert_eq!(scale_frac_below(v, num, inv), scale_frac(v, num, full_inv), "{d:?} {num:?}");
                    }
                }
            }
        }
    }
}
