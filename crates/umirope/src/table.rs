//! The folded Newton–Raphson tables: one compile-time builder for the
//! reciprocal ([`crate::recip`]) and the reciprocal-square-root
//! ([`crate::rsqrt`]) kinds.
//!
//! One Newton–Raphson step from a constant `y₀` is a straight line in the
//! mantissa, `y₁ = a − b·f`; a folded table stores `(a, b)` for each of its
//! `N` intervals, so the step costs one multiply. The two kinds differ only
//! in `y₀` and the line:
//!
//! | kind | intervals | `y₀` | `a` (Q1.31) | `b` (Q0.32) |
//! |---|---|---|---|---|
//! | [`Fold::Recip`] | `f ∈ [1, 2)` in `N` | `2 / (f_lo + f_hi)` | `2y₀` | `y₀²` |
//! | [`Fold::Rsqrt`] | `g ∈ [1, 2)` in `N/2`, `[2, 4)` in `N/2` | `2 / (√g_lo + √g_hi)` | `1.5·y₀` | `0.5·y₀³` |

/// Which folded table.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(crate) enum Fold {
    /// `1/f`, `y₁ = y₀(2 − f·y₀)`.
    Recip,
    /// `1/√g`, `y₁ = y₀(3 − g·y₀²)/2`.
    Rsqrt,
}

/// `(√g_lo, √g_hi)` in Q.40 for interval `i` of an `N`-entry
/// reciprocal-square-root table: entries `0..N/2` cover `g ∈ [1, 2)` in
/// steps of `2/N` (`g = (h + i)/h`, `h = N/2`), entries `N/2..N` cover
/// `[2, 4)` in steps of `4/N` (`g = 2i/h`).
#[allow(clippy::integer_division, clippy::integer_division_remainder_used)]
pub(crate) const fn rsqrt_bounds_q40(i: usize, n: usize) -> (u128, u128) {
    // Const evaluation only: these divisions run on the build machine.
    let (i, h) = (i as u128, (n / 2) as u128);
    let (na, nb) = if i < h { (h + i, h + i + 1) } else { (2 * i, 2 * i + 2) };
    (((na << 80) / h).isqrt(), ((nb << 80) / h).isqrt())
}

/// The `N` folded coefficients `(a, b)` of `fold`. The caller checks `N`
/// at compile time (a power of two, at least 2 for `Recip`, 4 for `Rsqrt`).
#[must_use]
#[allow(clippy::integer_division, clippy::integer_division_remainder_used)]
pub(crate) const fn folded<const N: usize>(fold: Fold) -> [(u32, u32); N] {
    // Const evaluation only: these divisions run on the build machine.
    let mut t = [(0u32, 0u32); N];
    let mut i = 0;
    while i < N {
        let (a, b) = match fold {
            Fold::Recip => {
                // y₀ = 2N / (2N + 2i + 1), exactly as a ratio; 2y₀ in Q1.31
                // and y₀² in Q0.32, rounded
                let num = 2 * N as u128;
                let den = (2 * N + 2 * i + 1) as u128;
                (((num << 32) + den / 2) / den, (((num * num) << 32) + den * den / 2) / (den * den))
            }
            Fold::Rsqrt => {
                // y₀ = 2 / (√a + √b) in Q.40
                let (sa, sb) = rsqrt_bounds_q40(i, N);
                let y0 = ((2u128 << 80) + (sa + sb) / 2) / (sa + sb);
                // 1.5·y₀ in Q1.31; 0.5·y₀³ in Q0.32 (y₀³ is Q.120)
                ((3 * y0 + (1 << 9)) >> 10, ((y0 * y0 * y0) + (1 << 88)) >> 89)
            }
        };
        t[i] = (a as u32, b as u32);
        i += 1;
    }
    t
}

/// A folded table of `N` entries, built once at compile time (`RSQRT`:
/// the reciprocal-square-root kind).
pub(crate) struct Folded<const N: usize, const RSQRT: bool>;

impl<const N: usize, const RSQRT: bool> Folded<N, RSQRT> {
    pub(crate) const T: [(u32, u32); N] = folded::<N>(if RSQRT { Fold::Rsqrt } else { Fold::Recip });
    /// `log2(N)`.
    pub(crate) const LOG2: u32 = N.trailing_zeros();
    /// `a ≥ b·x` for every entry and every mantissa `x` its index can
    /// select (the line's value at the top of the interval, the largest
    /// `x` there, is not negative): `a − b·x` then needs no saturation.
    pub(crate) const LINE_POSITIVE: bool = line_positive(&Self::T, RSQRT);
}

/// The check behind [`Folded::LINE_POSITIVE`]: for each entry, the line at
/// the largest mantissa its index selects, in the units the lookups use
/// (recip: `(b · m) >> 32`, `m < 2³¹ + (i+1)·2³¹/N`; rsqrt: `(b · g) >> 31`,
/// `g` the Q2.30 top of the interval of [`rsqrt_bounds_q40`]).
#[allow(clippy::integer_division, clippy::integer_division_remainder_used)]
const fn line_positive<const N: usize>(t: &[(u32, u32); N], rsqrt: bool) -> bool {
    // Const evaluation only: these divisions run on the build machine.
    let mut i = 0;
    while i < N {
        let (a, b) = (t[i].0 as u128, t[i].1 as u128);
        let bx = if rsqrt {
            let h = (N / 2) as u128;
            let nb = if (i as u128) < h { h + i as u128 + 1 } else { 2 * i as u128 + 2 };
            (b * ((nb << 30) / h - 1)) >> 31
        } else {
            let m_max = (1u128 << 31) + (((i as u128) + 1) << 31) / N as u128 - 1;
            (b * m_max) >> 32
        };
        if bx > a {
            return false;
        }
        i += 1;
    }
    true
}
