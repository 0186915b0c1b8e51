//! Reciprocals without a divide: leading-zero normalisation, a compile-time
//! table, and optional Newton–Raphson steps; plus the source material's
//! integer-indexed table `1/n` as the baseline.
//!
//! Max relative error of the mantissa `1/f`, `f ∈ [1, 2)`, measured over
//! every 16-bit mantissa and a dense sweep of 31-bit ones by
//! `cargo test -p umirope --test recip` (the bounds below are the ones the
//! tests assert):
//!
//! | entries (bytes) | 0 NR | 1 NR | 2 NR | 1 NR folded ([`FoldedLut`], 8 B an entry) |
//! |---|---|---|---|---|
//! | 16 (32 B) | 3.04e-2 | 9.2e-4 | 8.5e-7 | 9.2e-4 |
//! | 64 (128 B) | 7.8e-3 | 6.02e-5 | 4.1e-9 | 6.02e-5 |
//! | 256 (512 B) | 1.96e-3 | 3.82e-6 | 9.4e-10 | 3.81e-6 |
//!
//! With 2 NR steps the Q1.31 arithmetic itself (truncation near 2⁻³¹) sets
//! the floor. `Fx::recip` (256 + 1 NR) is within 1 ulp of the correctly
//! rounded 16.16 result for every input in `[1, 256)` px.
//!
//! # The method
//!
//! For `x > 0` (raw 16.16 bits `b`), `lz = clz(b)` and `m = b << lz`, so `m`
//! is in `[2³¹, 2³²)` and stands for the mantissa `f = m / 2³¹ ∈ [1, 2)`,
//! with `x = f · 2^(15 − lz)` px. The top `log2(N)` bits of `m` below its
//! leading one index a table of `y₀ ≈ 1/f` (the value at which the
//! relative error is the same at both ends of the interval,
//! `2 / (a + b)`), stored as Q0.16. Each Newton–Raphson step
//! `y ← y · (2 − f·y)` squares the relative error and costs two multiplies.
//! One step from a constant `y₀` is a straight line in `f`
//! (`2y₀ − y₀²·f`), so the folded table ([`FoldedLut`]) stores its two
//! coefficients per interval and takes the step in one multiply.
//! The result is the mantissa `y` in Q1.31 and a shift, [`FxInv`]: then
//! `a / x = (a.bits · y) >> (46 − lz)` in 16.16, rounded, one more multiply.

use crate::fx::Fx;
use crate::inv::FxInv;
use crate::ops::{Op, Ops};
use crate::real::Real;
use crate::table::{self, Fold, Folded};
use crate::wide::{leading_zeros_u32, mul_u32_u64, mul_u32_wide};

/// The table of `y₀ ≈ 1/f` for `f ∈ [1, 2)` in `N` equal intervals, Q0.16:
/// entry `i` is `round(2¹⁶ · 2 / (a + b))` with `a = 1 + i/N`,
/// `b = 1 + (i+1)/N`, i.e. `round(2¹⁷·N / (2N + 2i + 1))`.
#[must_use]
#[allow(clippy::integer_division, clippy::integer_division_remainder_used)]
pub const fn recip_table<const N: usize>() -> [u16; N] {
    // Const evaluation only: this division runs on the build machine.
    // checked at compile time, for each table size used
    const { assert!(N.is_power_of_two() && N >= 2 && N <= 4096, "table size must be a power of two in [2, 4096]") };
    let mut t = [0u16; N];
    let mut i = 0;
    while i < N {
        let num = (1u64 << 17) * N as u64;
        let den = (2 * N + 2 * i + 1) as u64;
        t[i] = ((num + den / 2) / den) as u16;
        i += 1;
    }
    t
}

/// The table for `N` entries, built once at compile time.
struct RecipTable<const N: usize>;
impl<const N: usize> RecipTable<N> {
    const T: [u16; N] = recip_table::<N>();
    const LOG2: u32 = N.trailing_zeros();
}

/// `y ≈ 2³¹ / f` (Q1.31) for the normalised mantissa `m = f · 2³¹`,
/// `m ∈ [2³¹, 2³²)`: table lookup and `NR` Newton–Raphson steps.
///
/// Max relative error of `y`: see the module table. `m < 2³¹` is treated as
/// if its top bit were set (the index is masked), so no input panics.
#[must_use]
#[inline(always)]
pub fn recip_mantissa<const N: usize, const NR: u32, O: Ops>(m: u32, ops: &mut O) -> u32 {
    // idx = the log2(N) bits below the leading one of m
    let idx = ((m >> (31 - RecipTable::<N>::LOG2)) as usize) & (N - 1);
    ops.op(Op::Shift((31 - RecipTable::<N>::LOG2) as u8));
    ops.op(Op::Lookup(2));
    // y₀ in Q1.31
    let mut y = (RecipTable::<N>::T[idx] as u32) << 15;
    let mut step = 0;
    while step < NR {
        // p = f·y (Q1.31); y ← y·(2 − p)      (2 multiplies, 1 subtract)
        let p = mul_u32_wide(m, y) >> 31;
        let t = (1u64 << 32).saturating_sub(p);
        y = (mul_u32_u64(y, t) >> 31) as u32;
        // the first step multiplies by the 16-bit table entry: 32×16
        let kind = if step == 0 { Op::MulHalf } else { Op::MulFull };
        ops.op(kind);
        ops.op(kind);
        ops.op(Op::Add);
        ops.op(Op::Shift(31));
        ops.op(Op::Shift(31));
        step += 1;
    }
    y
}

/// `1/x` as an [`FxInv`] by an `N`-entry table and `NR` Newton–Raphson
/// steps. `x <= 0` gives [`FxInv::ZERO`] (everything scales to 0).
#[must_use]
#[inline(always)]
pub fn inv_lut<const N: usize, const NR: u32, O: Ops>(x: Fx, ops: &mut O) -> FxInv {
    ops.op(Op::Cmp);
    if x.to_bits() <= 0 {
        return FxInv::ZERO;
    }
    let b = x.to_bits() as u32;
    let lz = leading_zeros_u32(b); // in [1, 31] for b > 0
    ops.op(Op::Clz);
    ops.op(Op::Shift(lz as u8));
    let y = recip_mantissa::<N, NR, O>(b << lz, ops);
    FxInv { y, shift: 46 - lz, narrow: NR == 0 }
}

/// The folded Newton–Raphson table for `N` intervals of `f ∈ [1, 2)`: one
/// step `y₁ = y₀(2 − f·y₀) = 2y₀ − y₀²·f` from the interval's `y₀` (the
/// value of [`recip_table`], held exactly) is a straight line in `f`, so
/// entry `i` stores its two coefficients, `(2y₀` in Q1.31, `y₀²` in Q0.32`)`,
/// and the step costs one multiply instead of two.
#[must_use]
pub const fn recip_folded_table<const N: usize>() -> [(u32, u32); N] {
    // checked at compile time, for each table size used
    const { assert!(N.is_power_of_two() && N >= 2 && N <= 4096, "table size must be a power of two in [2, 4096]") };
    table::folded::<N>(Fold::Recip)
}

/// `y ≈ 2³¹ / f` (Q1.31) for `m = f · 2³¹` by the folded table: one lookup
/// of two coefficients and **one** multiply, `y = a − b·f`. The same
/// relative error as one Newton–Raphson step from [`recip_table`]'s value,
/// without rounding `y₀` to 16 bits first (see the module table).
#[must_use]
#[inline(always)]
pub fn recip_mantissa_folded<const N: usize, O: Ops>(m: u32, ops: &mut O) -> u32 {
    let idx = ((m >> (31 - Folded::<N, false>::LOG2)) as usize) & (N - 1);
    ops.op(Op::Shift((31 - Folded::<N, false>::LOG2) as u8));
    ops.op(Op::Lookup(4));
    ops.op(Op::Lookup(4));
    let (a, b) = Folded::<N, false>::T[idx];
    // y = a − b·f: Q0.32 · Q1.31 = Q1.63, >> 32 → Q1.31
    let bf = mul_u32_wide(b, m) >> 32;
    ops.op(Op::MulFull);
    ops.op(Op::Shift(32));
    ops.op(Op::Add);
    // a ≥ b·f for every f the index selects, checked at compile time for
    // this table: the subtraction cannot wrap
    const { assert!(Folded::<N, false>::LINE_POSITIVE, "the folded line must stay positive") };
    ((a as u64) - bf) as u32
}

/// `1/x` as an [`FxInv`] by the folded `N`-entry table (one multiply).
/// `x <= 0` gives [`FxInv::ZERO`].
#[must_use]
#[inline(always)]
pub fn inv_folded<const N: usize, O: Ops>(x: Fx, ops: &mut O) -> FxInv {
    ops.op(Op::Cmp);
    if x.to_bits() <= 0 {
        return FxInv::ZERO;
    }
    let b = x.to_bits() as u32;
    let lz = leading_zeros_u32(b);
    ops.op(Op::Clz);
    ops.op(Op::Shift(lz as u8));
    FxInv { y: recip_mantissa_folded::<N, O>(b << lz, ops), shift: 46 - lz, narrow: false }
}

/// The source material's table: entry `n` is `1/n` in Q0.16 (`1/1` held as
/// `0xFFFF`, entry 0 the same as entry 1), for `N` entries.
#[must_use]
#[allow(clippy::integer_division, clippy::integer_division_remainder_used)]
pub const fn int_table<const N: usize>() -> [u16; N] {
    // Const evaluation only.
    // checked at compile time, for each table size used
    const { assert!(N >= 2 && N <= 65536, "table size must be in [2, 65536]") };
    let mut t = [0u16; N];
    let mut n = 1;
    t[0] = 0xFFFF;
    while n < N {
        let v = ((1u32 << 16) + (n as u32) / 2) / n as u32;
        t[n] = if v > 0xFFFF { 0xFFFF } else { v as u16 };
        n += 1;
    }
    t
}

struct IntTableOf<const N: usize>;
impl<const N: usize> IntTableOf<N> {
    const T: [u16; N] = int_table::<N>();
}

/// `1/x` from the source material's table `1/n`, `n = round(x)` clamped to
/// `[0, N − 1]`: relative error up to `1/(2n)` (50% for `x ∈ [0.5, 1.5)`),
/// and unbounded beyond the table. The baseline the others are measured
/// against. `x <= 0` gives [`FxInv::ZERO`].
#[must_use]
#[inline(always)]
pub fn inv_int<const N: usize, O: Ops>(x: Fx, ops: &mut O) -> FxInv {
    ops.op(Op::Cmp);
    if x.to_bits() <= 0 {
        return FxInv::ZERO;
    }
    // n = round(x) = (bits + ½) >> 16, clamped to the table
    let n = ((x.to_bits() as u32).saturating_add(1 << 15) >> 16) as usize;
    let n = if n > N - 1 { N - 1 } else { n };
    ops.op(Op::Add);
    ops.op(Op::Shift(16));
    ops.op(Op::Cmp);
    ops.op(Op::Lookup(2));
    FxInv { y: (IntTableOf::<N>::T[n] as u32) << 15, shift: 31, narrow: true }
}

/// How a rope turns a segment length into its inverse: a type parameter of
/// [`Rope`](crate::Rope), so each variant is monomorphised.
pub trait Recip: Copy + Default + Eq + core::hash::Hash + core::fmt::Debug + 'static {
    /// A short name for reports (`"lut256+1nr"`).
    const NAME: &'static str;
    /// ROM cost of the table(s), bytes.
    const TABLE_BYTES: usize;
    /// `1/x` for `x > 0`.
    fn inv<N: Real, O: Ops>(x: N, ops: &mut O) -> N::Inv;
}

/// `N`-entry table + `NR` Newton–Raphson steps ([`inv_lut`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Lut<const N: usize, const NR: u32>;

impl<const N: usize, const NR: u32> Recip for Lut<N, NR> {
    const NAME: &'static str = lut_name(N, NR);
    const TABLE_BYTES: usize = 2 * N;
    #[inline(always)]
    fn inv<R: Real, O: Ops>(x: R, ops: &mut O) -> R::Inv {
        x.recip_lut::<N, NR, O>(ops)
    }
}

/// The folded Newton–Raphson table of `N` entries ([`inv_folded`]): the
/// accuracy of `Lut<N, 1>` for one multiply instead of two, and 8 bytes an
/// entry instead of 2.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct FoldedLut<const N: usize>;

impl<const N: usize> Recip for FoldedLut<N> {
    const NAME: &'static str = "folded";
    const TABLE_BYTES: usize = 8 * N;
    #[inline(always)]
    fn inv<R: Real, O: Ops>(x: R, ops: &mut O) -> R::Inv {
        x.recip_folded::<N, O>(ops)
    }
}

/// The source material's integer-indexed table of `N` entries ([`inv_int`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct IntTable<const N: usize>;

impl<const N: usize> Recip for IntTable<N> {
    const NAME: &'static str = "int-table";
    const TABLE_BYTES: usize = 2 * N;
    #[inline(always)]
    fn inv<R: Real, O: Ops>(x: R, ops: &mut O) -> R::Inv {
        x.recip_int::<N, O>(ops)
    }
}

const fn lut_name(n: usize, nr: u32) -> &'static str {
    match (n, nr) {
        (16, 0) => "lut16+0nr",
        (16, 1) => "lut16+1nr",
        (16, 2) => "lut16+2nr",
        (64, 0) => "lut64+0nr",
        (64, 1) => "lut64+1nr",
        (64, 2) => "lut64+2nr",
        (256, 0) => "lut256+0nr",
        (256, 1) => "lut256+1nr",
        (256, 2) => "lut256+2nr",
        _ => "lut",
    }
}
