//! `Real`: the small number-system trait the rope algorithm is written in.
//!
//! The rope is written once, generic over `N: Real`, and runs as 16.16
//! ([`Fx`]), as `f64` and under an operation-counting wrapper (both supplied
//! by std code: the core itself has no floating point). Plain arithmetic
//! goes through the operator traits; the composite primitives (square root,
//! reciprocal, reciprocal square root) are methods so that each number
//! system supplies its own: tables for 16.16, exact `sqrt` and `/` for f64.
//! The 16.16 implementation sits with [`Fx`] (`fx/real.rs`); this module
//! holds the trait and the vector operations written in it.

use core::fmt::Debug;
use core::ops::{Add, Mul, Neg, Sub};

use crate::fx::Fx;
use crate::ops::Ops;
use crate::vec2::Vec2;

/// A number system for the rope.
///
/// Operators follow the implementor's overflow rule; for [`Fx`] they
/// saturate. Composite methods report their internal operations to `ops`
/// (pass [`NoOps`](crate::NoOps) when not counting).
///
/// Beside the arithmetic shown here, the trait has provided methods hidden
/// from these docs: shortcuts a number system may override so that a
/// variant skips work (a test on squares before a root, a branch where a
/// sum or a length would saturate, a root's shift known early, a scale
/// without the checks a proved input does not need). Each default is the
/// plain arithmetic it shortcuts, so an implementor that overrides none of
/// them gets the same results; the rope's algorithm is their only caller.
pub trait Real:
    Copy
    + Debug
    + Default
    + PartialEq
    + PartialOrd
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Neg<Output = Self>
{
    /// An inverse `1/x`, in whatever form [`Real::mul_inv`] consumes best
    /// (for 16.16: a normalised mantissa and a shift, so that `a/x` keeps
    /// full relative precision even when `1/x` itself would underflow).
    type Inv: Copy + Debug;

    /// 0.
    const ZERO: Self;
    /// 1.
    const ONE: Self;

    /// The value of a 16.16 number in this system (exact for f64).
    fn from_fx(x: Fx) -> Self;

    /// `self + o` where the caller has proved that the exact sum is in
    /// range (a domain invariant, stated at each call). 16.16: a plain
    /// `i32` add, so a broken invariant panics in a build with overflow
    /// checks (the core's tests) and wraps otherwise, where `+` saturates.
    #[inline(always)]
    fn exact_add(self, o: Self) -> Self {
        self + o
    }
    /// `self − o` under the same contract as [`Real::exact_add`].
    #[inline(always)]
    fn exact_sub(self, o: Self) -> Self {
        self - o
    }
    /// `−self` under the same contract as [`Real::exact_add`].
    #[inline(always)]
    fn exact_neg(self) -> Self {
        -self
    }
    /// `|self|` under the same contract as [`Real::exact_add`] (`self` is
    /// not the most negative value: a difference of two positions in the
    /// domain never is). 16.16: a plain `i32` abs, where [`Real::abs`]
    /// saturates.
    #[inline(always)]
    fn exact_abs(self) -> Self {
        self.abs()
    }
    /// `(self + a).max(lo).min(hi)` for `lo ≤ hi`, as if the sum were
    /// formed exactly: the same value as the saturating form for every
    /// input, as the clamp range lies inside the number's range (a
    /// saturated sum is on the same side of it as the exact one). 16.16:
    /// an `i32` add whose overflow branches to the clamp.
    #[inline(always)]
    fn add_clamp(self, a: Self, lo: Self, hi: Self) -> Self {
        (self + a).max(lo).min(hi)
    }
    /// `(self + a + b).max(lo).min(hi)` with the sum formed exactly: the
    /// same value as the saturating form when `|b| ≤ 2¹⁴ px` and
    /// `|lo|, |hi| < 2¹⁴ px` (a saturated `self + a` then stays outside
    /// `[lo, hi]` whatever `b` adds).
    #[inline(always)]
    fn add2_clamp(self, a: Self, b: Self, lo: Self, hi: Self) -> Self {
        (self + a + b).max(lo).min(hi)
    }

    /// `(2·self − prev + g).max(lo).min(hi)`, the Verlet extrapolation,
    /// formed exactly (16.16: in `i64`): for `self`, `prev` in `[lo, hi]`
    /// and `|g| ≤ 2¹⁴ px` the same value as the saturating
    /// `(self + (self − prev) + g)` clamped (whose `self − prev` is then
    /// exact, and a saturated sum stays outside `[lo, hi]` whatever `g`
    /// adds), for `|lo|, |hi| < 2¹⁴ px`. The default is that form.
    #[inline(always)]
    fn extrapolate_clamp(self, prev: Self, g: Self, lo: Self, hi: Self) -> Self {
        self.add2_clamp(self.exact_sub(prev), g, lo, hi)
    }

    /// [`Real::extrapolate_clamp`] where the clamp leaves the value as it
    /// is, and `None` where it would move it (16.16: `2·self − prev + g`
    /// outside `[lo, hi]`), under the same contract (`self`, `prev` in
    /// `[lo, hi]`, `|lo|, |hi| < 2¹⁴ px`, `|g| ≤ 2¹⁴ px`; 16.16 then forms
    /// it in `i32`, see its impl): the rope's plain frame takes the clamped path
    /// for a `None`, so that the frame's common path carries no clamp on
    /// its dependency chain (the next frame starts from this value). The
    /// default is the clamped value, always `Some`.
    #[doc(hidden)]
    #[inline(always)]
    fn extrapolate_within(self, prev: Self, g: Self, lo: Self, hi: Self) -> Option<Self> {
        Some(self.extrapolate_clamp(prev, g, lo, hi))
    }

    /// `self + o` for two lengths, or `None` when the sum is past what
    /// 16.16 holds (`Fx::MAX`; a system that does not overflow may say
    /// `None` at `Fx::MAX` itself): a 16.16 system branches on the
    /// overflow where `+` would saturate. The rope solves such a path at
    /// a smaller scale.
    #[doc(hidden)]
    #[inline(always)]
    fn add_fit(self, o: Self) -> Option<Self> {
        let s = self + o;
        if s < Self::from_fx(Fx::MAX) { Some(s) } else { None }
    }

    /// `|self|`.
    fn abs(self) -> Self;
    /// The smaller of two.
    fn min(self, other: Self) -> Self;
    /// The larger of two.
    fn max(self, other: Self) -> Self;
    /// `self / 2ᵏ` (an arithmetic shift for 16.16, rounding toward −∞).
    fn shr(self, k: u32) -> Self;
    /// `self / 2ᵏ` rounded to nearest (16.16: `(bits + 2^(k−1)) >> k`).
    fn shr_round(self, k: u32) -> Self;
    /// `self · 2ᵏ` (16.16: a saturating shift left).
    fn shl(self, k: u32) -> Self;

    /// `true` only if `√(x² + y²) ≤ (limit − 2 ulp)·(1 − 2⁻ᵏ)`, decided on
    /// squares (no root): a cheap, conservative "surely shorter than"
    /// for metrics whose error is below `2⁻ᵏ` (see
    /// [`Metric::surely_within`](crate::Metric::surely_within)). `false`
    /// is always a correct answer, and is the default.
    #[doc(hidden)]
    #[inline(always)]
    fn surely_within(v: Vec2<Self>, limit: Self, k: u32) -> bool {
        let _ = (v, limit, k);
        false
    }
    /// `√(x² + y²)`, the exact Euclidean length (16.16: correctly rounded).
    fn hypot<O: Ops>(v: Vec2<Self>, ops: &mut O) -> Self;
    /// `(√(x² + y²), 1/√(x² + y²))` by an `N`-entry reciprocal-square-root
    /// table and `NR` Newton–Raphson steps (exact for f64).
    fn hypot_lut<const N: usize, const NR: u32, O: Ops>(v: Vec2<Self>, ops: &mut O) -> (Self, Self::Inv);
    /// `1/self` by an `N`-entry reciprocal table and `NR` Newton–Raphson
    /// steps (exact for f64). `self <= 0` gives an inverse that scales
    /// everything to 0.
    fn recip_lut<const N: usize, const NR: u32, O: Ops>(self, ops: &mut O) -> Self::Inv;
    /// `1/self` by the folded `N`-entry table (one Newton–Raphson step
    /// folded into two coefficients: one multiply). The default is the
    /// unfolded step, for number systems without such tables.
    #[inline(always)]
    fn recip_folded<const N: usize, O: Ops>(self, ops: &mut O) -> Self::Inv {
        self.recip_lut::<N, 1, O>(ops)
    }
    /// `(|v|, 1/|v|)` by the folded `N`-entry reciprocal-square-root table.
    /// The default is the unfolded step.
    #[inline(always)]
    fn hypot_folded<const N: usize, O: Ops>(v: Vec2<Self>, ops: &mut O) -> (Self, Self::Inv) {
        Self::hypot_lut::<N, 1, O>(v, ops)
    }
    /// [`Real::hypot`], or `None` when the length is `Fx::MAX` (32768 −
    /// 2⁻¹⁶ px) or more: a length the rope solves at a smaller scale. A
    /// 16.16 system branches where it would saturate; the default compares.
    #[doc(hidden)]
    #[inline(always)]
    fn hypot_fit<O: Ops>(v: Vec2<Self>, ops: &mut O) -> Option<Self> {
        let len = Self::hypot(v, ops);
        if len < Self::from_fx(Fx::MAX) { Some(len) } else { None }
    }
    /// [`Real::hypot_lut`], or `None` as for [`Real::hypot_fit`].
    #[doc(hidden)]
    #[inline(always)]
    fn hypot_lut_fit<const N: usize, const NR: u32, O: Ops>(v: Vec2<Self>, ops: &mut O) -> Option<(Self, Self::Inv)> {
        let (len, inv) = Self::hypot_lut::<N, NR, O>(v, ops);
        if len < Self::from_fx(Fx::MAX) { Some((len, inv)) } else { None }
    }
    /// [`Real::hypot_folded`], or `None` as for [`Real::hypot_fit`].
    #[doc(hidden)]
    #[inline(always)]
    fn hypot_folded_fit<const N: usize, O: Ops>(v: Vec2<Self>, ops: &mut O) -> Option<(Self, Self::Inv)> {
        let (len, inv) = Self::hypot_folded::<N, O>(v, ops);
        if len < Self::from_fx(Fx::MAX) { Some((len, inv)) } else { None }
    }
    /// [`Real::hypot_folded_fit`] for an inverse that only
    /// [`Real::scale_frac_below`] will use: the same length, and the same
    /// inverse except for the zero vector's, which may be any that scales
    /// a numerator below the length (0) to 0. The default is
    /// [`Real::hypot_folded_fit`].
    #[doc(hidden)]
    #[inline(always)]
    fn hypot_folded_fit_below<const N: usize, O: Ops>(v: Vec2<Self>, ops: &mut O) -> Option<(Self, Self::Inv)> {
        Self::hypot_folded_fit::<N, O>(v, ops)
    }
    /// The normalising shift of `v`'s root when `near` gives it — `v` "about
    /// `near` long" for this number system's roots, so that the shift is
    /// known as soon as `near` is, earlier than `v` in a step (16.16: `|v|²`
    /// and `near²` have the same leading-zero count; see
    /// `rsqrt::near_shift`) — for [`Real::hypot_folded_fit_below_shift`].
    /// Only a dispatch: the results are the same either way. The default is
    /// `None` (no such shortcut).
    #[doc(hidden)]
    #[inline(always)]
    fn near_shift(v: Vec2<Self>, near: Self) -> Option<u32> {
        let _ = (v, near);
        None
    }
    /// [`Real::hypot_lut_fit`] of a `v` whose normalising shift
    /// [`Real::near_shift`] gave: the same result (for another shift,
    /// another). The default ignores it.
    #[doc(hidden)]
    #[inline(always)]
    fn hypot_lut_fit_shift<const N: usize, const NR: u32, O: Ops>(
        v: Vec2<Self>,
        shift: u32,
        ops: &mut O,
    ) -> Option<(Self, Self::Inv)> {
        let _ = shift;
        Self::hypot_lut_fit::<N, NR, O>(v, ops)
    }
    /// [`Real::hypot_folded_fit_below`] of a `v` whose normalising shift
    /// [`Real::near_shift`] gave: the same result (for another shift,
    /// another). The default ignores it.
    #[doc(hidden)]
    #[inline(always)]
    fn hypot_folded_fit_below_shift<const N: usize, O: Ops>(
        v: Vec2<Self>,
        shift: u32,
        ops: &mut O,
    ) -> Option<(Self, Self::Inv)> {
        let _ = shift;
        Self::hypot_folded_fit_below::<N, O>(v, ops)
    }
    /// `1/self` from the source material's table of `1/n`, indexed by the
    /// length rounded to a whole px, with `N` entries.
    fn recip_int<const N: usize, O: Ops>(self, ops: &mut O) -> Self::Inv;
    /// `self · inv`, i.e. `self / x` for `inv = 1/x`.
    fn mul_inv<O: Ops>(self, inv: Self::Inv, ops: &mut O) -> Self;
    /// `v · clamp(num / x, 0, 1)` for `inv = 1/x`: the part of `v` that is
    /// `num` long when `v` is `x` long (three multiplies). 16.16 keeps the
    /// ratio to 32 fractional bits, so the result carries only the
    /// inverse's relative error, not a 16.16 rounding of the ratio times
    /// `|v|`.
    fn scale_frac<O: Ops>(v: Vec2<Self>, num: Self, inv: Self::Inv, ops: &mut O) -> Vec2<Self>;
    /// [`Real::scale_frac`] for a `num` the caller has proved to lie in
    /// `[0, x)` (`x` the length `inv` inverts, built by the crate's own
    /// tables): the same value, without the checks that only other inputs
    /// need. The rope's solve calls it with a share of the excess below the
    /// segment's length. The default is [`Real::scale_frac`].
    #[doc(hidden)]
    #[inline(always)]
    fn scale_frac_below<O: Ops>(v: Vec2<Self>, num: Self, inv: Self::Inv, ops: &mut O) -> Vec2<Self> {
        Self::scale_frac(v, num, inv, ops)
    }
}

impl<N: Real> Vec2<N> {
    /// The zero vector.
    pub const ZERO: Self = Self { x: N::ZERO, y: N::ZERO };

    /// Both components times `k` (two multiplies).
    #[must_use]
    #[inline(always)]
    pub fn scale(self, k: N) -> Self {
        Self::new(self.x * k, self.y * k)
    }

    /// Component-wise clamp into `[lo, hi]`.
    #[must_use]
    #[inline(always)]
    pub fn clamp(self, lo: N, hi: N) -> Self {
        Self::new(self.x.max(lo).min(hi), self.y.max(lo).min(hi))
    }
}
