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
    let p = (a.to_bits() as i64) * (inv.y as i64);
    Fx::saturate_bits(p.saturating_add(1i64 << (shift - 1)) >> shift)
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
    let p = (num.to_bits() as i64) * (inv.y as i64);
    // shift − 16 in [0, 62] (any larger shift leaves only the sign: 62 does too)
    let k = p >> inv.shift.saturating_sub(16).min(62);
    let k = if inv.shift < 16 { if p > 0 { ONE_Q32 } else { 0 } } else { k };
    let k = k.clamp(0, ONE_Q32);
    // |v.bits| ≤ 2³¹ and k ≤ 2³², so the products fit in i64
    let scale = |c: Fx| Fx::from_bits((((c.to_bits() as i64) * k + (1 << 31)) >> 32) as i32);
    Vec2::new(scale(v.x), scale(v.y))
}
