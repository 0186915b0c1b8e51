//! `Metric`: how a segment's length is measured, behind one trait.
//!
//! | metric | max error | multiplies (16.16) |
//! |---|---|---|
//! | [`Magnitude`] | ≤ ½ ulp (correctly rounded) | 2 + a square-root loop |
//! | [`MagnitudeLut<N, NR>`] | see [`crate::rsqrt`] (256 + 1 NR: 5.72e-6 + 1 ulp) | 2 + 3·NR + 1 |
//! | [`MagnitudeFolded<N>`] | 256: 5.69e-6 + 1 ulp (the folded step) | 2 + 1 + 1 |
//! | [`Manhattan`] | 0…+41.421% (`√2 − 1`, at 45°; exact on axes) | 0 |
//! | [`Octagonal`] | −2.9857%…+0.7782% + 2 ulp (`4/√17 − 1` at `m = M/4`, `√65/8 − 1` at `m = 4M/7`) | 0 |
//!
//! # The cheap metrics' bounds, derived
//!
//! Both are homogeneous, so only the direction matters: with
//! `M = max(|x|, |y|)`, `m = min(|x|, |y|)` and `t = m/M ∈ [0, 1]`, the
//! relative error is `f(t)/√(1 + t²) − 1`.
//!
//! - **Manhattan**, `f = 1 + t`: the derivative of `(1 + t)/√(1 + t²)` is
//!   `(1 − t)/(1 + t²)^{3/2} ≥ 0`, so the error rises from 0 at `t = 0`
//!   (the axes) to `√2 − 1 = +41.421%` at `t = 1` (45°).
//! - **Octagonal**, `f = max(1, 7/8 + t/2)`: below `t = 1/4` it is `1`,
//!   and `1/√(1 + t²) − 1` falls to `4/√17 − 1 = −2.9857%` at `t = 1/4`.
//!   Above, `g(t) = (7/8 + t/2)/√(1 + t²)` has `g' ∝ 1/2 − 7t/8`: a
//!   maximum `√65/8 − 1 = +0.7782%` at `t = 4/7`, then it falls to
//!   `11/(8√2) − 1 = −2.773%` at `t = 1`, above the minimum. So the range
//!   is `[4/√17 − 1, √65/8 − 1]`, attained at `y = x/4` and `y = 4x/7`
//!   (where the shifts are exact, the 16.16 form attains it too).
//!
//! Every metric is a norm (or, for the shift-only one, homogeneous up to
//! rounding), so moving an end toward its neighbour by `t · d / |d|` shortens
//! that segment by `t` in the same metric: the solve divides by the
//! segment's length *in the rope's own metric*.

use core::fmt::Debug;
use core::hash::Hash;

use crate::ops::{Op, Ops};
use crate::real::Real;
use crate::recip::Recip;
use crate::vec2::Vec2;

/// A length metric: a type parameter of [`Rope`](crate::Rope).
pub trait Metric: Copy + Default + Eq + Hash + Debug + 'static {
    /// A short name for reports.
    const NAME: &'static str;
    /// ROM cost of its own tables, bytes (0 for table-free metrics).
    const TABLE_BYTES: usize;
    /// `true` when [`Metric::surely_within`] can return `true` (the
    /// metrics with a root). With no points, the rope's plain frame then
    /// runs that test first and the rest of the solve out of line, so a
    /// slack frame saves none of the registers the solve needs; the
    /// results are the same either way. The default is `false`.
    const SLACK_TEST: bool = false;
    /// `true` when [`Metric::measure_fit_below_shift`] uses its shift (the
    /// table roots): the rope's plain frame then asks `Real::near_shift`
    /// first. The default is `false`.
    const NEAR_SHIFT: bool = false;
    /// `true` when the length is Euclidean up to its stated error (the
    /// metrics with a root): a segment of a set length keeps its Euclidean
    /// length as it turns. The wrap layer's wedge then reaches `9/8` of the
    /// segment; for the others (`Manhattan`, `Octagonal`), whose taut
    /// segment's Euclidean length changes as it turns (by up to `√2` for
    /// `Manhattan`), `9/8` of `|x| + |y|`, which no turn of the same length
    /// in them exceeds. The default is `false`.
    const EUCLIDEAN: bool = false;
    /// `|d|` in this metric.
    fn length<N: Real, O: Ops>(d: Vec2<N>, ops: &mut O) -> N;
    /// `|d|`, and `1/|d|` when the metric forms it on the way (then the
    /// rope's reciprocal `R` is not needed). Known at compile time per
    /// metric, so the `Option` costs nothing.
    #[inline(always)]
    fn measure<N: Real, O: Ops>(d: Vec2<N>, ops: &mut O) -> (N, Option<N::Inv>) {
        (Self::length(d, ops), None)
    }
    /// [`Metric::measure`], or `None` when the length is `Fx::MAX`
    /// (32768 − 2⁻¹⁶ px) or more, beyond what 16.16 holds (only a path
    /// between ends flung far apart gets there): then the rope solves at
    /// a smaller scale. The root metrics branch where they would
    /// saturate, so the in-range path pays nothing for the check.
    #[inline(always)]
    fn measure_fit<N: Real, O: Ops>(d: Vec2<N>, ops: &mut O) -> Option<(N, Option<N::Inv>)> {
        let (len, inv) = Self::measure(d, ops);
        if len < N::from_fx(crate::Fx::MAX) { Some((len, inv)) } else { None }
    }
    /// `true` only if `|d|` in this metric, as [`Metric::measure`]
    /// computes it, is surely at most `limit`: a test on squares that lets
    /// a slack rope skip the root (`false` is always correct). The metrics
    /// with a root pass the number system a margin `2⁻ᵏ` at least 8× their
    /// error bound, plus 2 ulp of rounding; the cheap metrics need none.
    #[inline(always)]
    fn surely_within<N: Real>(d: Vec2<N>, limit: N) -> bool {
        let _ = (d, limit);
        false
    }
    /// [`Metric::measure_fit`] for the solve, whose inverse is used only
    /// by `Real::scale_frac_below` (a numerator below the length): the
    /// same length, and an inverse that scales such a numerator the same
    /// way (the zero vector's may differ: its numerator is 0). `d` is a
    /// difference of two positions in the domain, so no component is the
    /// most negative value ([`Real::exact_abs`]). The default is
    /// [`Metric::measure_fit`].
    #[inline(always)]
    fn measure_fit_below<N: Real, O: Ops>(d: Vec2<N>, ops: &mut O) -> Option<(N, Option<N::Inv>)> {
        Self::measure_fit(d, ops)
    }
    /// [`Metric::measure_fit_below`] of a `d` whose root's normalising
    /// shift `Real::near_shift` gave (from the rope's set length, for a
    /// single segment): the same result, which a metric may reach sooner
    /// from it (`Real::hypot_folded_fit_below_shift`). The default ignores
    /// it.
    #[inline(always)]
    fn measure_fit_below_shift<N: Real, O: Ops>(d: Vec2<N>, shift: u32, ops: &mut O) -> Option<(N, Option<N::Inv>)> {
        let _ = shift;
        Self::measure_fit_below(d, ops)
    }
    /// `1/|d|` from a [`Metric::measure`] result: the metric's own, or `R`'s.
    #[inline(always)]
    fn inv<N: Real, R: Recip, O: Ops>(len: N, own: Option<N::Inv>, ops: &mut O) -> N::Inv {
        match own {
            Some(inv) => inv,
            None => R::inv(len, ops),
        }
    }
}

/// Euclidean length `√(x² + y²)`, exact: Q32.32 squares and a correctly
/// rounded integer square root (error ≤ ½ ulp; a square-root loop).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Magnitude;

impl Metric for Magnitude {
    const NAME: &'static str = "magnitude";
    const SLACK_TEST: bool = true;
    const EUCLIDEAN: bool = true;
    const TABLE_BYTES: usize = 0;
    #[inline(always)]
    fn surely_within<N: Real>(d: Vec2<N>, limit: N) -> bool {
        // correctly rounded: 2 ulp of margin are enough
        N::surely_within(d, limit, 31)
    }
    #[inline(always)]
    fn length<N: Real, O: Ops>(d: Vec2<N>, ops: &mut O) -> N {
        N::hypot(d, ops)
    }
    #[inline(always)]
    fn measure_fit<N: Real, O: Ops>(d: Vec2<N>, ops: &mut O) -> Option<(N, Option<N::Inv>)> {
        N::hypot_fit(d, ops).map(|len| (len, None))
    }
}

/// Euclidean length by an `N`-entry reciprocal-square-root table and `NR`
/// Newton–Raphson steps (error per [`crate::rsqrt`]; no loop, no divide).
/// The same table gives the inverse, so the rope's `R` is not used.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct MagnitudeLut<const N: usize, const NR: u32>;

impl<const T: usize, const NR: u32> Metric for MagnitudeLut<T, NR> {
    const NAME: &'static str = "magnitude-rsqrt";
    const SLACK_TEST: bool = true;
    const EUCLIDEAN: bool = true;
    const NEAR_SHIFT: bool = true;
    const TABLE_BYTES: usize = 2 * T;
    #[inline(always)]
    fn surely_within<N: Real>(d: Vec2<N>, limit: N) -> bool {
        // 2⁻ᵏ ≥ 8× the error of `crate::rsqrt`'s table: 0 NR ≈ 1/(2T), so
        // k = log2(T) − 2; 1 NR or more ≈ 0.37/T², so k = 2·log2(T) − 2
        let lg = T.trailing_zeros();
        let k = if NR == 0 { lg.saturating_sub(2) } else { (2 * lg).saturating_sub(2) };
        T >= 16 && k > 0 && N::surely_within(d, limit, k)
    }
    #[inline(always)]
    fn length<N: Real, O: Ops>(d: Vec2<N>, ops: &mut O) -> N {
        N::hypot_lut::<T, NR, O>(d, ops).0
    }
    #[inline(always)]
    fn measure<N: Real, O: Ops>(d: Vec2<N>, ops: &mut O) -> (N, Option<N::Inv>) {
        let (len, inv) = N::hypot_lut::<T, NR, O>(d, ops);
        (len, Some(inv))
    }
    #[inline(always)]
    fn measure_fit<N: Real, O: Ops>(d: Vec2<N>, ops: &mut O) -> Option<(N, Option<N::Inv>)> {
        N::hypot_lut_fit::<T, NR, O>(d, ops).map(|(len, inv)| (len, Some(inv)))
    }
    #[inline(always)]
    fn measure_fit_below_shift<N: Real, O: Ops>(d: Vec2<N>, shift: u32, ops: &mut O) -> Option<(N, Option<N::Inv>)> {
        N::hypot_lut_fit_shift::<T, NR, O>(d, shift, ops).map(|(len, inv)| (len, Some(inv)))
    }
}

/// Euclidean length by the folded `N`-entry reciprocal-square-root table
/// ([`crate::rsqrt::hypot_folded`]): the accuracy of `MagnitudeLut<N, 1>` with
/// one multiply for the root instead of three. Its own inverse; the rope's
/// `R` is not used.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct MagnitudeFolded<const N: usize>;

impl<const T: usize> Metric for MagnitudeFolded<T> {
    const NAME: &'static str = "magnitude-rsqrt-folded";
    const SLACK_TEST: bool = true;
    const EUCLIDEAN: bool = true;
    const NEAR_SHIFT: bool = true;
    const TABLE_BYTES: usize = 8 * T;
    #[inline(always)]
    fn surely_within<N: Real>(d: Vec2<N>, limit: N) -> bool {
        // the error of one folded step, ≈ 0.37/T² (256: 5.69e-6): 2⁻ᵏ ≥ 8× it
        let k = (2 * T.trailing_zeros()).saturating_sub(2);
        T >= 16 && k > 0 && N::surely_within(d, limit, k)
    }
    #[inline(always)]
    fn length<N: Real, O: Ops>(d: Vec2<N>, ops: &mut O) -> N {
        N::hypot_folded::<T, O>(d, ops).0
    }
    #[inline(always)]
    fn measure<N: Real, O: Ops>(d: Vec2<N>, ops: &mut O) -> (N, Option<N::Inv>) {
        let (len, inv) = N::hypot_folded::<T, O>(d, ops);
        (len, Some(inv))
    }
    #[inline(always)]
    fn measure_fit<N: Real, O: Ops>(d: Vec2<N>, ops: &mut O) -> Option<(N, Option<N::Inv>)> {
        N::hypot_folded_fit::<T, O>(d, ops).map(|(len, inv)| (len, Some(inv)))
    }
    #[inline(always)]
    fn measure_fit_below<N: Real, O: Ops>(d: Vec2<N>, ops: &mut O) -> Option<(N, Option<N::Inv>)> {
        N::hypot_folded_fit_below::<T, O>(d, ops).map(|(len, inv)| (len, Some(inv)))
    }
    #[inline(always)]
    fn measure_fit_below_shift<N: Real, O: Ops>(d: Vec2<N>, shift: u32, ops: &mut O) -> Option<(N, Option<N::Inv>)> {
        N::hypot_folded_fit_below_shift::<T, O>(d, shift, ops).map(|(len, inv)| (len, Some(inv)))
    }
}

/// Manhattan length `|x| + |y|`: 0…+41.421% (`√2 − 1`, at 45°; exact on
/// the axes; derived in the module doc).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Manhattan;

impl Metric for Manhattan {
    const NAME: &'static str = "manhattan";
    const TABLE_BYTES: usize = 0;
    #[inline(always)]
    fn length<N: Real, O: Ops>(d: Vec2<N>, ops: &mut O) -> N {
        ops.op(Op::Cmp);
        ops.op(Op::Cmp);
        ops.op(Op::Add);
        d.x.abs() + d.y.abs()
    }
    #[inline(always)]
    fn measure_fit<N: Real, O: Ops>(d: Vec2<N>, ops: &mut O) -> Option<(N, Option<N::Inv>)> {
        ops.op(Op::Cmp);
        ops.op(Op::Cmp);
        ops.op(Op::Add);
        d.x.abs().add_fit(d.y.abs()).map(|len| (len, None))
    }
    #[inline(always)]
    fn measure_fit_below<N: Real, O: Ops>(d: Vec2<N>, ops: &mut O) -> Option<(N, Option<N::Inv>)> {
        ops.op(Op::Cmp);
        ops.op(Op::Cmp);
        ops.op(Op::Add);
        // a difference of two positions in the domain: plain absolute values
        d.x.exact_abs().add_fit(d.y.exact_abs()).map(|len| (len, None))
    }
}

/// Octagonal length `max(M, M − M/8 + m/2)`, `M = max(|x|,|y|)`,
/// `m = min(|x|,|y|)`: −2.9857%…+0.7782% of `√(x²+y²)` (`4/√17 − 1` at
/// `m = M/4`, `√65/8 − 1` at `m = 4M/7`; derived in the module doc), plus
/// at most 2 ulp of shift truncation; shifts and adds only.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Octagonal;

impl Metric for Octagonal {
    const NAME: &'static str = "octagonal";
    const TABLE_BYTES: usize = 0;
    #[inline(always)]
    fn length<N: Real, O: Ops>(d: Vec2<N>, ops: &mut O) -> N {
        let ax = d.x.abs();
        let ay = d.y.abs();
        let big = ax.max(ay);
        let small = ax.min(ay);
        // M − M/8 + m/2, never below M
        let oct = big - big.shr(3) + small.shr(1);
        for _ in 0..5 {
            ops.op(Op::Cmp);
        }
        ops.op(Op::Shift(3));
        ops.op(Op::Shift(1));
        ops.op(Op::Add);
        ops.op(Op::Add);
        big.max(oct)
    }
    #[inline(always)]
    fn measure_fit<N: Real, O: Ops>(d: Vec2<N>, ops: &mut O) -> Option<(N, Option<N::Inv>)> {
        let ax = d.x.abs();
        let ay = d.y.abs();
        let big = ax.max(ay);
        let small = ax.min(ay);
        for _ in 0..5 {
            ops.op(Op::Cmp);
        }
        ops.op(Op::Shift(3));
        ops.op(Op::Shift(1));
        ops.op(Op::Add);
        ops.op(Op::Add);
        // M − M/8 never overflows (M ≥ 0); the sum with m/2 may
        (big - big.shr(3)).add_fit(small.shr(1)).map(|oct| (big.max(oct), None))
    }
}
