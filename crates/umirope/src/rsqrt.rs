//! Euclidean length without a square-root loop or a divide: a compile-time
//! reciprocal-square-root table plus Newton–Raphson, which gives the length
//! `s · rsqrt(s)` and the inverse `rsqrt(s)` (the normalised direction) at
//! once; and the exact, correctly rounded integer square root beside it.
//!
//! Max relative error of `1/√g`, `g ∈ [1, 4)`, asserted by
//! `cargo test -p umirope --test rsqrt`:
//!
//! | entries (bytes) | 0 NR | 1 NR | 2 NR | 1 NR folded ([`hypot_folded`], 8 B an entry) |
//! |---|---|---|---|---|
//! | 16 (32 B) | 2.95e-2 | 1.32e-3 | 2.6e-6 | 1.32e-3 |
//! | 64 (128 B) | 7.71e-3 | 8.91e-5 | 1.24e-8 | 8.91e-5 |
//! | 256 (512 B) | 1.96e-3 | 5.72e-6 | 1.14e-9 | 5.69e-6 |
//!
//! The length `|v|` and the quotient `a / |v|` carry the same relative
//! error, plus at most 1 ulp of rounding.
//!
//! # The method
//!
//! `s = x² + y²` is formed exactly in Q32.32 (`u64`: a vector longer than
//! ~181 px overflows 32 bits, so no pre-shift is needed or wanted). With
//! `e = clz(s)` rounded down to even, `m = s << e ∈ [2⁶², 2⁶⁴)` stands for
//! `g = m / 2⁶² ∈ [1, 4)` and `√s = √g · 2^(15 − e/2)` px. Half the table
//! covers `[1, 2)`, half `[2, 4)`, each in equal intervals, with entries
//! `2 / (√a + √b)` (equal relative error at both ends) in Q0.16. A step
//! `y ← y · (3 − g·y²) / 2` costs three multiplies; folded into two
//! coefficients per interval (`1.5·y₀ − 0.5·y₀³·g`), one. Then
//! `|v| = g · y · 2^(…)` (one multiply) and `a / |v| = (a.bits · y) >> (46 − e/2)`.

use crate::fx::Fx;
use crate::inv::FxInv;
use crate::ops::{Op, Ops};
use crate::table::{self, Fold, Folded};
use crate::vec2::Vec2;
use crate::wide::{leading_zeros_u64, mul_u32_u64, mul_u32_wide, shl_u64, shr_u64};

/// The reciprocal-square-root table for `N` entries, Q0.16: entries
/// `0..N/2` cover `g ∈ [1, 2)` in steps of `2/N`, entries `N/2..N` cover
/// `[2, 4)` in steps of `4/N`; each is `round(2¹⁶ · 2 / (√a + √b))`.
#[must_use]
#[allow(clippy::integer_division, clippy::integer_division_remainder_used)]
pub const fn rsqrt_table<const N: usize>() -> [u16; N] {
    // Const evaluation only: these divisions run on the build machine.
    // checked at compile time, for each table size used
    const { assert!(N.is_power_of_two() && N >= 4 && N <= 4096, "table size must be a power of two in [4, 4096]") };
    let mut t = [0u16; N];
    let mut i = 0;
    while i < N {
        // round(2¹⁶ · 2 / (√a + √b)), the roots in Q.40
        let (sa, sb) = table::rsqrt_bounds_q40(i, N);
        let num = 2u128 << (16 + 40);
        let den = sa + sb;
        t[i] = ((num + den / 2) / den) as u16;
        i += 1;
    }
    t
}

struct RsqrtTable<const N: usize>;
impl<const N: usize> RsqrtTable<N> {
    const T: [u16; N] = rsqrt_table::<N>();
    const HALF_LOG2: u32 = N.trailing_zeros() - 1;
}

/// The table index of `m = g · 2⁶²`: the octave (`g ∈ [2, 4)` is the top
/// half of the table) and the next `hb` bits below the leading one.
#[inline(always)]
fn octave_index<O: Ops>(m: u64, hb: u32, ops: &mut O) -> usize {
    let top = (m >> 63) as usize;
    ops.op(Op::Shift(1));
    ops.op(Op::Shift((63 - hb) as u8));
    // [2, 4) (top = 1): the bits from 63 down, the leading one the top
    // half's; [1, 2): the hb bits below bit 62. One shift and one mask.
    ((m >> (62 - hb + top as u32)) as usize) & (((1 << hb) - 1) | (top << hb))
}

/// `y ≈ 2³¹ / √g` (Q1.31) for `m = g · 2⁶²`, `m ∈ [2⁶², 2⁶⁴)`: table
/// lookup and `NR` Newton–Raphson steps. Max relative error: see the module
/// table. No input panics (`m < 2⁶²` reads the `[1, 2)` half).
#[must_use]
#[inline(always)]
pub fn rsqrt_mantissa<const N: usize, const NR: u32, O: Ops>(m: u64, ops: &mut O) -> u32 {
    let idx = octave_index(m, RsqrtTable::<N>::HALF_LOG2, ops);
    ops.op(Op::Lookup(2));
    let g = (m >> 32) as u32; // Q2.30
    let mut y = (RsqrtTable::<N>::T[idx] as u32) << 15; // Q1.31
    let mut step = 0;
    while step < NR {
        // y ← y·(3 − g·y²)/2                      (3 multiplies, 1 subtract)
        let y2 = mul_u32_wide(y, y) >> 31; // Q1.31
        let gy2 = mul_u32_u64(g, y2) >> 30; // Q1.31
        let t = (3u64 << 31).saturating_sub(gy2);
        y = (mul_u32_u64(y, t) >> 32) as u32;
        let kind = if step == 0 { Op::MulNarrow } else { Op::MulFull };
        ops.op(kind);
        ops.op(Op::MulFull);
        ops.op(if step == 0 { Op::MulHalf } else { Op::MulFull });
        ops.op(Op::Add);
        ops.op(Op::Shift(31));
        ops.op(Op::Shift(30));
        ops.op(Op::Shift(32));
        step += 1;
    }
    y
}

/// The folded Newton–Raphson table of reciprocal square roots, for the
/// same intervals as [`rsqrt_table`]: one step
/// `y₁ = y₀(3 − g·y₀²)/2 = 1.5·y₀ − 0.5·y₀³·g` from the interval's `y₀` is
/// a straight line in `g`; entry `i` holds `(1.5·y₀` in Q1.31,
/// `0.5·y₀³` in Q0.32`)`, so the step costs one multiply instead of three.
#[must_use]
pub const fn rsqrt_folded_table<const N: usize>() -> [(u32, u32); N] {
    // checked at compile time, for each table size used
    const { assert!(N.is_power_of_two() && N >= 4 && N <= 4096, "table size must be a power of two in [4, 4096]") };
    table::folded::<N>(Fold::Rsqrt)
}

/// `y ≈ 2³¹ / √g` (Q1.31) for `m = g · 2⁶²` by the folded table: one lookup
/// of two coefficients and **one** multiply, `y = a − b·g`.
#[must_use]
#[inline(always)]
pub fn rsqrt_mantissa_folded<const N: usize, O: Ops>(m: u64, ops: &mut O) -> u32 {
    let idx = octave_index(m, Folded::<N, true>::LOG2 - 1, ops);
    rsqrt_foldede::<N, O>(idx, m >> 32, ops)
}

/// The folded step `y = a − b·g` of entry `idx` (any index: masked) at
/// `g` (Q2.30, in the entry's interval or below it).
#[inline(always)]
fn rsqrt_foldede<const N: usize, O: Ops>(idx: usize, g: u64, ops: &mut O) -> u32 {
    ops.op(Op::Lookup(4));
    ops.op(Op::Lookup(4));
    let (a, b) = Folded::<N, true>::T[idx & (N - 1)];
    // y = a − b·g: Q0.32 · Q2.30 = Q2.62, >> 31 → Q1.31
    let bg = mul_u32_u64(b, g) >> 31;
    ops.op(Op::MulFull);
    ops.op(Op::Shift(31));
    ops.op(Op::Add);
    // a ≥ b·g for every g the index selects, checked at compile time for
    // this table: the subtraction cannot wrap
    const { assert!(Folded::<N, true>::LINE_POSITIVE, "the folded line must stay positive") };
    ((a as u64) - bg) as u32
}

/// `(|v|, 1/|v|)` by the folded `N`-entry reciprocal-square-root table (one
/// multiply for the root); otherwise as [`hypot_lut`].
#[must_use]
#[inline(always)]
pub fn hypot_folded<const N: usize, O: Ops>(v: Vec2<Fx>, ops: &mut O) -> (Fx, FxInv) {
    let (len, inv) = hypot_folded_raw::<N, O>(v, ops);
    (saturate(len), inv)
}

/// [`hypot_folded`], or `None` when `|v|` rounds to 32768 − 2⁻¹⁶ px or more
/// (the lengths 16.16 cannot hold, and its largest): the branch a caller
/// takes instead of the saturation.
#[must_use]
#[inline(always)]
pub fn hypot_folded_fit<const N: usize, O: Ops>(v: Vec2<Fx>, ops: &mut O) -> Option<(Fx, FxInv)> {
    let (len, inv) = hypot_folded_raw::<N, O>(v, ops);
    fit(len).map(|len| (len, inv))
}

/// [`hypot_folded_fit`] for an inverse that only a numerator below the
/// length will use (`Real::scale_frac_below`): the zero vector's
/// inverse is left as the path computes it (a table entry's line at
/// `g = 0`), where [`hypot_folded_fit`] replaces it by [`FxInv::ZERO`]. Its
/// length is 0, so no numerator is below it.
#[must_use]
#[inline(always)]
pub fn hypot_folded_fit_below<const N: usize, O: Ops>(v: Vec2<Fx>, ops: &mut O) -> Option<(Fx, FxInv)> {
    let (_, len, inv) = hypot_folded_unfixed::<N, O>(v, ops);
    fit(len).map(|len| (len, inv))
}

/// [`hypot_folded_fit_below`] of a `v` whose `|v|² | 1` has `shift` leading
/// zeros ([`near_shift`] gives it): the same result, reached sooner on a
/// superscalar CPU.
///
/// The table's normalising shift is the leading-zero count of `|v|²`,
/// which a serial step would wait for: the step's chain runs through it.
/// Taken from the square of a length known from the start of the frame
/// (the rope's set length, which a taut segment is a little over), it is
/// there before `|v|²` is, and the check that it is `|v|²`'s own only
/// decides the caller's predicted branch. For another `shift` the result
/// is another (no panic: any `shift` below 64 is a shift).
#[must_use]
#[inline(always)]
pub fn hypot_folded_fit_below_shift<const N: usize, O: Ops>(
    v: Vec2<Fx>,
    shift: u32,
    ops: &mut O,
) -> Option<(Fx, FxInv)> {
    let s = sum_sq(v, ops);
    let (len, inv) = hypot_folded_from::<N, O>(s, shift & 63, ops);
    fit(len).map(|len| (len, inv))
}

/// The leading-zero count of `|v|²` when it is that of `near²` (`near`'s
/// bits read as unsigned: the square is exact in `u64`), which is known
/// before `|v|²` is: the shift [`hypot_folded_fit_below_shift`] takes;
/// `None` where the two differ (the squares on two sides of a power of
/// two) or either is 0. Decided without counting `|v|²`'s zeros: two
/// words have their top bit in one place exactly when their XOR is below
/// their AND (the AND keeps that bit, the XOR clears it and is below it;
/// with the top bits apart the XOR keeps the higher; with either 0 the AND
/// is 0 and nothing is below it).
#[must_use]
#[inline(always)]
pub fn near_shift(v: Vec2<Fx>, near: Fx) -> Option<u32> {
    let l = near.to_bits().cast_unsigned();
    let (a, b) = (v.length_squared(), mul_u32_wide(l, l));
    // b > 0 where the test passes: `| 1` changes neither its count nor
    // (for a nonzero `a`) `a | 1`'s, which the root counts
    ((a ^ b) < (a & b)).then(|| leading_zeros_u64(b | 1))
}

/// The raw 16.16 bits of `|v|` (any `u64`: not yet saturated) and `1/|v|`.
#[inline(always)]
fn hypot_folded_raw<const N: usize, O: Ops>(v: Vec2<Fx>, ops: &mut O) -> (u64, FxInv) {
    let (s, len, inv) = hypot_folded_unfixed::<N, O>(v, ops);
    // the zero vector's inverse is replaced: no branch, no merge of two
    // inverses
    let zero = s == 0;
    (len, FxInv { y: if zero { 0 } else { inv.y }, shift: if zero { 16 } else { inv.shift }, narrow: zero })
}

/// `x² + y²`, the raw 16.16 bits of `|v|` (not yet saturated) and `1/|v|`;
/// the zero vector takes the same path (its `m` is 0, so its root is 0,
/// and its inverse is a table entry's line at `g = 0`).
#[inline(always)]
fn hypot_folded_unfixed<const N: usize, O: Ops>(v: Vec2<Fx>, ops: &mut O) -> (u64, u64, FxInv) {
    let s = sum_sq(v, ops);
    let (len, inv) = hypot_folded_from::<N, O>(s, leading_zeros_u64(s | 1), ops);
    (s, len, inv)
}

/// The raw 16.16 bits of `√s` (not yet saturated) and `1/√s`, for `s` of
/// leading-zero count `e1` (of `s | 1`).
#[inline(always)]
fn hypot_folded_from<const N: usize, O: Ops>(s: u64, e1: u32, ops: &mut O) -> (u64, FxInv) {
    ops.op(Op::Cmp);
    // normalised by the exact leading-zero count, `m1 = s << e1` has its
    // top bit set; the even shift of the method is `e = e1 − odd`, so
    // `m = m1 >> odd` (m1's low bit is 0 when odd), and the index of `m`
    // ([`octave_index`]: the top half for g ∈ [2, 4), i.e. e1 even) is
    // m1's top bits with the leading one cleared for an odd e1
    let odd = e1 & 1;
    let m1 = shl_u64(s, e1);
    let e = e1 - odd;
    let m = shr_u64(m1, odd);
    ops.op(Op::Clz);
    ops.op(Op::Shift(e as u8));
    let hb = Folded::<N, true>::LOG2 - 1;
    ops.op(Op::Shift(1));
    ops.op(Op::Shift((63 - hb) as u8));
    let idx = ((m1 >> (63 - hb)) as usize) ^ ((odd as usize) << hb);
    let y = rsqrt_foldede::<N, O>(idx, m >> 32, ops);
    root_and_inverse(m, e, y, false, ops)
}

/// `x² + y²` in Q32.32: exact (`u64` holds any `Vec2<Fx>`).
#[inline(always)]
fn sum_sq<O: Ops>(v: Vec2<Fx>, ops: &mut O) -> u64 {
    ops.op(Op::MulFull);
    ops.op(Op::MulFull);
    ops.op(Op::Add);
    v.length_squared()
}

/// `(|v|, 1/|v|)` by an `N`-entry reciprocal-square-root table and `NR`
/// steps; `|v|` saturates at [`Fx::MAX`] (vectors longer than 32768 px).
/// The zero vector gives `(0, FxInv::ZERO)`.
#[must_use]
#[inline(always)]
pub fn hypot_lut<const N: usize, const NR: u32, O: Ops>(v: Vec2<Fx>, ops: &mut O) -> (Fx, FxInv) {
    let (len, inv) = hypot_lut_raw::<N, NR, O>(v, ops);
    (saturate(len), inv)
}

/// [`hypot_lut`], or `None` when `|v|` rounds to 32768 − 2⁻¹⁶ px or more.
#[must_use]
#[inline(always)]
pub fn hypot_lut_fit<const N: usize, const NR: u32, O: Ops>(v: Vec2<Fx>, ops: &mut O) -> Option<(Fx, FxInv)> {
    let (len, inv) = hypot_lut_raw::<N, NR, O>(v, ops);
    fit(len).map(|len| (len, inv))
}

/// [`hypot_lut_fit`] of a `v` whose `|v|²` has `shift` leading zeros
/// ([`near_shift`] gives it): the same result, sooner, as
/// [`hypot_folded_fit_below_shift`] for the folded table. (`|v|² > 0` where
/// `near_shift` gave a shift.)
#[must_use]
#[inline(always)]
pub fn hypot_lut_fit_shift<const N: usize, const NR: u32, O: Ops>(
    v: Vec2<Fx>,
    shift: u32,
    ops: &mut O,
) -> Option<(Fx, FxInv)> {
    let s = sum_sq(v, ops);
    ops.op(Op::Cmp);
    let (len, inv) = hypot_lut_from::<N, NR, O>(s, shift, ops);
    fit(len).map(|len| (len, inv))
}

/// The raw 16.16 bits of `|v|` (not yet saturated) and `1/|v|`.
#[inline(always)]
fn hypot_lut_raw<const N: usize, const NR: u32, O: Ops>(v: Vec2<Fx>, ops: &mut O) -> (u64, FxInv) {
    let s = sum_sq(v, ops);
    ops.op(Op::Cmp);
    if s == 0 {
        return (0, FxInv::ZERO);
    }
    hypot_lut_from::<N, NR, O>(s, leading_zeros_u64(s), ops)
}

/// The raw 16.16 bits of `√s` (not yet saturated) and `1/√s`, for `s > 0`
/// of leading-zero count `lz`.
#[inline(always)]
fn hypot_lut_from<const N: usize, const NR: u32, O: Ops>(s: u64, lz: u32, ops: &mut O) -> (u64, FxInv) {
    let e = lz & 62; // even, in [0, 62]
    let m = shl_u64(s, e);
    ops.op(Op::Clz);
    ops.op(Op::Shift(e as u8));
    let y = rsqrt_mantissa::<N, NR, O>(m, ops);
    root_and_inverse(m, e, y, NR == 0, ops)
}

/// `|v| = g·y · 2^(…)` and the inverse `y` with its shift, from the
/// normalised `m = s << e` and `y ≈ 1/√g` (`narrow`: `y` has 16 bits).
#[inline(always)]
fn root_and_inverse<O: Ops>(m: u64, e: u32, y: u32, narrow: bool, ops: &mut O) -> (u64, FxInv) {
    let half_e = e >> 1;
    // |v| = √g · 2^(31 − e/2) raw, √g = g·y: Q2.30 · Q1.31 = Q3.61
    let g = m >> 32;
    let sh = 30 + half_e;
    // rounded to nearest: ((p >> (sh − 1)) + 1) >> 1 is (p + 2^(sh−1)) >> sh
    // (p = q·2^(sh−1) + r, r < 2^(sh−1): both are ⌊(q + 1)/2⌋)
    let len = (shr_u64(mul_u32_u64(y, g), sh - 1) + 1) >> 1;
    ops.op(if narrow { Op::MulHalf } else { Op::MulFull });
    ops.op(Op::Add);
    ops.op(Op::Shift(sh as u8));
    (len, FxInv { y, shift: 46 - half_e, narrow })
}

/// Raw 16.16 bits as [`Fx`], saturating at [`Fx::MAX`].
#[inline(always)]
fn saturate(raw: u64) -> Fx {
    if raw > i32::MAX as u64 { Fx::MAX } else { Fx::from_bits(raw as i32) }
}

/// Raw 16.16 bits as [`Fx`] when below [`Fx::MAX`] (a length that
/// saturates, or is the largest 16.16 holds, is `None`).
#[inline(always)]
fn fit(raw: u64) -> Option<Fx> {
    if raw < i32::MAX as u64 { Some(Fx::from_bits(raw as i32)) } else { None }
}

/// `|v|` exactly: the integer square root of the Q32.32 `x² + y²`,
/// correctly rounded to 16.16 (error ≤ ½ ulp); saturates at [`Fx::MAX`].
#[must_use]
#[inline(always)]
pub fn hypot_exact<O: Ops>(v: Vec2<Fx>, ops: &mut O) -> Fx {
    let s = sum_sq(v, ops);
    ops.op(Op::SqrtLoop);
    saturate(isqrt_round(s))
}

/// [`hypot_exact`], or `None` when `|v|` rounds to 32768 − 2⁻¹⁶ px or more.
#[must_use]
#[inline(always)]
pub fn hypot_exact_fit<O: Ops>(v: Vec2<Fx>, ops: &mut O) -> Option<Fx> {
    let s = sum_sq(v, ops);
    ops.op(Op::SqrtLoop);
    fit(isqrt_round(s))
}

/// `round(√s)` for any `u64` (ties cannot occur: `√s` is never `k + ½`),
/// exactly, with no divide (`u64::isqrt` is not used: its method divides).
///
/// Where a `32 × 32 → 64` product is one instruction
/// ([`crate::wide::LONG_MUL`]: x86-64, ARM state, Thumb-2), a root from
/// the 256-entry table and two Newton–Raphson steps ([`rsqrt_mantissa`],
/// relative error below 2⁻²⁹), put right by exact squares
/// ([`isqrt_round_newton`]); elsewhere (Thumb-1) digit by digit
/// ([`isqrt_round_digits`]). Both give the same result for every `s`.
#[must_use]
#[inline(always)]
pub fn isqrt_round(s: u64) -> u64 {
    if crate::wide::LONG_MUL { isqrt_round_newton(s) } else { isqrt_round_digits(s) }
}

/// [`isqrt_round`] from an estimate: `√m ≈ m·y / 2⁶²` for `m = s·4ᵏ ∈
/// [2⁶², 2⁶⁴)` and `y ≈ 2³¹/√(m/2⁶²)` ([`rsqrt_mantissa`], 256 entries, 2
/// steps), shifted back by `k`; then stepped to `⌊√s⌋` by comparing exact
/// squares (the estimate is within a few units, so a step or two), and
/// rounded (`√s ≥ r + ½ ⇔ s − r² > r`). Exact for every `s`, whatever the
/// estimate: the steps only stop at `r² ≤ s < (r + 1)²`.
#[must_use]
#[inline]
pub fn isqrt_round_newton(s: u64) -> u64 {
    if s < 2 {
        return s;
    }
    let e = leading_zeros_u64(s) & !1;
    let m = shl_u64(s, e);
    let y = rsqrt_mantissa::<256, 2, _>(m, &mut crate::ops::NoOps);
    // √m ≈ (m / 2³²)·y / 2³⁰ < 2³³; then / 2^(e/2); ⌊√s⌋ < 2³²
    let est = shr_u64(mul_u32_wide((m >> 32) as u32, y) >> 30, e >> 1);
    let mut r = if est > u64::from(u32::MAX) { u32::MAX } else { est as u32 };
    while mul_u32_wide(r, r) > s {
        r -= 1;
    }
    while r < u32::MAX && mul_u32_wide(r + 1, r + 1) <= s {
        r += 1;
    }
    let r = u64::from(r);
    // s − r² ≥ 0 here
    if s - mul_u32_wide(r as u32, r as u32) > r { r + 1 } else { r }
}

/// [`isqrt_round`] digit by digit: shifts, adds and compares only, 32
/// iterations at most.
#[must_use]
#[inline(always)]
pub fn isqrt_round_digits(s: u64) -> u64 {
    let mut rem = s;
    let mut r: u64 = 0;
    // the highest power of four ≤ s (1 for s ≤ 1)
    let mut bit: u64 = shl_u64(1, (63 - leading_zeros_u64(s | 1)) & !1);
    while bit != 0 {
        if rem >= r + bit {
            rem -= r + bit;
            r = (r >> 1) + bit;
        } else {
            r >>= 1;
        }
        bit >>= 2;
    }
    // r = ⌊√s⌋ and rem = s − r²; √s ≥ r + ½ ⇔ s − r² > r (integers)
    if rem > r { r + 1 } else { r }
}
