//! `Fx`: the 16.16 fixed-point scalar (`i32` bits, `i64` intermediates).
//!
//! A value is `bits / 65536`: it holds `[-32768, 32768 - 2⁻¹⁶]` px with a
//! resolution of `2⁻¹⁶` px (one *ulp*).
//!
//! # Overflow policy
//!
//! | operation | rule |
//! |---|---|
//! | `+`, `-`, unary `-`, `*` (operators) | **saturate** to [`Fx::MIN`], [`Fx::MAX`] |
//! | `wrapping_add/sub/mul/neg` | wrap modulo 2³² |
//! | `checked_add/sub/mul` | `None` on overflow |
//! | `saturating_*` | explicit synonyms of the operators |
//! | `shl`, `shr` | `shr` is arithmetic (rounds toward −∞); `saturating_shl` saturates |
//! | `abs` | saturates (`abs(MIN) = MAX`) |
//!
//! Saturation is the physics-friendly choice: a position that runs out of
//! the domain sticks to its edge instead of teleporting to the other side,
//! and no input can make the core panic, in debug or release.
//!
//! # Rounding
//!
//! `a * b` forms the exact `i64` product `a.bits · b.bits` (Q32.32) and
//! rounds it to Q16.16 **to nearest, ties toward +∞**:
//! `(p + 2¹⁵) >> 16`. The error of one multiply is at most ½ ulp.

use core::fmt;
use core::ops::{Add, AddAssign, Mul, Neg, Sub, SubAssign};

// `impl Real for Fx`, `Fx::recip` and `Fx::div_lut`: the parts of `Fx`
// that use the tables, in a child module so that the tables' modules can
// use `Fx` without a cycle.
mod real;

// `Fx` to and from `f32`/`f64`, for drawing and tools only.
#[cfg(feature = "float")]
mod float;

/// Number of fractional bits.
pub const FRAC_BITS: u32 = 16;

/// A 16.16 fixed-point number: `bits / 65536`.
///
/// ```
/// use umirope::{Fx, fx};
/// let a = Fx::from_int(3);
/// let b = fx!(0.5);
/// assert_eq!(a * b, fx!(1.5));
/// assert_eq!((a + b).to_bits(), 0x0003_8000);
/// ```
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Default)]
#[repr(transparent)]
pub struct Fx(i32);

impl Fx {
    /// 0 px.
    pub const ZERO: Self = Self(0);
    /// 1 px.
    pub const ONE: Self = Self(1 << FRAC_BITS);
    /// ½ px.
    pub const HALF: Self = Self(1 << (FRAC_BITS - 1));
    /// One ulp: 2⁻¹⁶ px.
    pub const EPSILON: Self = Self(1);
    /// The largest value, 32768 − 2⁻¹⁶.
    pub const MAX: Self = Self(i32::MAX);
    /// The smallest value, −32768.
    pub const MIN: Self = Self(i32::MIN);

    /// From raw 16.16 bits.
    #[must_use]
    #[inline(always)]
    pub const fn from_bits(bits: i32) -> Self {
        Self(bits)
    }

    /// The raw 16.16 bits.
    #[must_use]
    #[inline(always)]
    pub const fn to_bits(self) -> i32 {
        self.0
    }

    /// From a whole number of px, saturating outside `[-32768, 32767]`.
    #[must_use]
    pub const fn from_int(n: i32) -> Self {
        if n > 32767 {
            Self::MAX
        } else if n < -32768 {
            Self::MIN
        } else {
            Self(n << FRAC_BITS)
        }
    }

    /// From a whole number of px, `None` outside `[-32768, 32767]`.
    #[must_use]
    pub const fn checked_from_int(n: i32) -> Option<Self> {
        if n > 32767 || n < -32768 { None } else { Some(Self(n << FRAC_BITS)) }
    }

    /// `num / den` px, rounded to nearest, for **compile-time** constants
    /// (`const X: Fx = Fx::from_ratio(9, 3600);`). Saturates; `den == 0`
    /// gives `ZERO`.
    ///
    /// This is the one place the crate divides: const evaluation runs on the
    /// build machine, never on the target. At run time, use the reciprocal
    /// tables in [`crate::recip`].
    #[must_use]
    #[allow(clippy::integer_division, clippy::integer_division_remainder_used)]
    pub const fn from_ratio(num: i64, den: i64) -> Self {
        if den == 0 {
            return Self::ZERO;
        }
        let (num, den) = if den < 0 { (-num, -den) } else { (num, den) };
        let scaled = (num as i128) << FRAC_BITS;
        let half = (den as i128) >> 1;
        let q = if scaled >= 0 { (scaled + half) / den as i128 } else { (scaled - half) / den as i128 };
        Self::saturate_i128(q)
    }

    /// Parses a decimal literal (`"-12.375"`, `_` separators allowed),
    /// rounded to nearest and saturating; `None` if it is not one. A `const
    /// fn` with no panic: [`fx!`](macro@crate::fx) turns `None` into a
    /// compile error.
    ///
    /// ```
    /// use umirope::{Fx, fx};
    /// assert_eq!(Fx::parse_decimal("1.5"), Some(fx!(1.5)));
    /// assert_eq!(Fx::parse_decimal("1.2.3"), None);
    /// ```
    #[must_use]
    pub const fn parse_decimal(s: &str) -> Option<Self> {
        let b = s.as_bytes();
        let mut i = 0;
        let neg = !b.is_empty() && b[0] == b'-';
        if neg || (!b.is_empty() && b[0] == b'+') {
            i = 1;
        }
        let mut num: i128 = 0;
        let mut den: i128 = 1;
        let mut seen_point = false;
        let mut digits = 0;
        while i < b.len() {
            let c = b[i];
            if c == b'.' {
                if seen_point {
                    return None;
                }
                seen_point = true;
            } else if c != b'_' {
                if !c.is_ascii_digit() {
                    return None;
                }
                // past 30 significant digits the rest cannot move a 16.16 value
                if num < (1i128 << 100) {
                    num = num * 10 + (c - b'0') as i128;
                    if seen_point {
                        den *= 10;
                    }
                }
                digits += 1;
            }
            i += 1;
        }
        if digits == 0 {
            return None;
        }
        let num = if neg { -num } else { num };
        Some(Self::from_ratio_i128(num, den))
    }

    #[allow(clippy::integer_division, clippy::integer_division_remainder_used)]
    const fn from_ratio_i128(num: i128, den: i128) -> Self {
        let scaled = num << FRAC_BITS;
        let half = den >> 1;
        let q = if scaled >= 0 { (scaled + half) / den } else { (scaled - half) / den };
        Self::saturate_i128(q)
    }

    const fn saturate_i128(q: i128) -> Self {
        if q > i32::MAX as i128 {
            Self::MAX
        } else if q < i32::MIN as i128 {
            Self::MIN
        } else {
            Self(q as i32)
        }
    }

    /// Saturates an `i64` of raw bits into `Fx`.
    #[must_use]
    #[inline(always)]
    pub const fn saturate_bits(bits: i64) -> Self {
        if bits > i32::MAX as i64 {
            Self::MAX
        } else if bits < i32::MIN as i64 {
            Self::MIN
        } else {
            Self(bits as i32)
        }
    }

    /// The whole-px part, rounded toward −∞.
    #[must_use]
    #[inline(always)]
    pub const fn floor_int(self) -> i32 {
        self.0 >> FRAC_BITS
    }

    /// Saturating addition (same as `+`).
    #[must_use]
    #[inline(always)]
    pub const fn saturating_add(self, rhs: Self) -> Self {
        Self(self.0.saturating_add(rhs.0))
    }

    /// Saturating subtraction (same as `-`).
    #[must_use]
    #[inline(always)]
    pub const fn saturating_sub(self, rhs: Self) -> Self {
        Self(self.0.saturating_sub(rhs.0))
    }

    /// Saturating negation (same as unary `-`): `-MIN = MAX`.
    #[must_use]
    #[inline(always)]
    pub const fn saturating_neg(self) -> Self {
        Self(self.0.saturating_neg())
    }

    /// Saturating multiply, rounded to nearest with ties toward +∞ (same
    /// as `*`). At most ½ ulp of error when the result is in range.
    #[must_use]
    #[inline(always)]
    pub const fn saturating_mul(self, rhs: Self) -> Self {
        Self::saturate_bits(Self::mul_bits(self.0, rhs.0))
    }

    /// The rounded Q16.16 product as `i64` (never overflows: the exact
    /// product of two `i32` is below 2⁶²).
    #[inline(always)]
    const fn mul_bits(a: i32, b: i32) -> i64 {
        (crate::wide::mul_i32_wide(a, b) + (1 << (FRAC_BITS - 1))) >> FRAC_BITS
    }

    /// Wrapping addition.
    #[must_use]
    #[inline(always)]
    pub const fn wrapping_add(self, rhs: Self) -> Self {
        Self(self.0.wrapping_add(rhs.0))
    }

    /// Wrapping subtraction.
    #[must_use]
    #[inline(always)]
    pub const fn wrapping_sub(self, rhs: Self) -> Self {
        Self(self.0.wrapping_sub(rhs.0))
    }

    /// Wrapping negation.
    #[must_use]
    #[inline(always)]
    pub const fn wrapping_neg(self) -> Self {
        Self(self.0.wrapping_neg())
    }

    /// Wrapping multiply (rounded like `*`, then truncated to 32 bits).
    #[must_use]
    #[inline(always)]
    pub const fn wrapping_mul(self, rhs: Self) -> Self {
        Self(Self::mul_bits(self.0, rhs.0) as i32)
    }

    /// Checked addition: `None` on overflow.
    #[must_use]
    #[inline(always)]
    pub const fn checked_add(self, rhs: Self) -> Option<Self> {
        match self.0.checked_add(rhs.0) {
            Some(v) => Some(Self(v)),
            None => None,
        }
    }

    /// Checked subtraction: `None` on overflow.
    #[must_use]
    #[inline(always)]
    pub const fn checked_sub(self, rhs: Self) -> Option<Self> {
        match self.0.checked_sub(rhs.0) {
            Some(v) => Some(Self(v)),
            None => None,
        }
    }

    /// Checked multiply (rounded like `*`): `None` if out of range.
    #[must_use]
    #[inline(always)]
    pub const fn checked_mul(self, rhs: Self) -> Option<Self> {
        let p = Self::mul_bits(self.0, rhs.0);
        if p > i32::MAX as i64 || p < i32::MIN as i64 { None } else { Some(Self(p as i32)) }
    }

    /// Absolute value, saturating: `abs(MIN) = MAX`.
    #[must_use]
    #[inline(always)]
    pub const fn abs(self) -> Self {
        Self(self.0.saturating_abs())
    }

    /// The smaller of two values.
    #[must_use]
    #[inline(always)]
    pub const fn min(self, rhs: Self) -> Self {
        if self.0 < rhs.0 { self } else { rhs }
    }

    /// The larger of two values.
    #[must_use]
    #[inline(always)]
    pub const fn max(self, rhs: Self) -> Self {
        if self.0 > rhs.0 { self } else { rhs }
    }

    /// Clamps into `[lo, hi]` (`lo <= hi` assumed; otherwise `lo` wins).
    #[must_use]
    #[inline(always)]
    pub const fn clamp(self, lo: Self, hi: Self) -> Self {
        if self.0 < lo.0 {
            lo
        } else if self.0 > hi.0 {
            hi
        } else {
            self
        }
    }

    /// Arithmetic shift right by `k` bits (divides by 2ᵏ, rounding toward
    /// −∞); `k >= 32` gives `0` or `-ulp`.
    #[must_use]
    #[inline(always)]
    pub const fn shr(self, k: u32) -> Self {
        Self(self.0 >> if k > 31 { 31 } else { k })
    }

    /// Arithmetic shift right by `k` bits, rounded to nearest (ties toward
    /// +∞): `(bits + 2^(k−1)) >> k`; `k = 0` is the identity.
    #[must_use]
    #[inline(always)]
    pub const fn shr_round(self, k: u32) -> Self {
        if k == 0 {
            return self;
        }
        let k = if k > 32 { 32 } else { k };
        Self(((self.0 as i64 + (1i64 << (k - 1))) >> k) as i32)
    }

    /// Shift left by `k` bits (multiplies by 2ᵏ), saturating.
    #[must_use]
    #[inline(always)]
    pub const fn saturating_shl(self, k: u32) -> Self {
        let k = if k > 32 { 32 } else { k };
        Self::saturate_bits((self.0 as i64) << k)
    }

    /// `true` if the value is `> 0`.
    #[must_use]
    #[inline(always)]
    pub const fn is_positive(self) -> bool {
        self.0 > 0
    }
}

/// A compile-time 16.16 literal: `fx!(1.25)`, `fx!(-0.5)`, `fx!(100)`.
///
/// The decimal text is parsed and rounded to nearest at compile time (no
/// floating point is involved, on the host or the target).
///
/// ```
/// use umirope::{Fx, fx};
/// const G: Fx = fx!(0.28125); // 18/64 px/frame²
/// assert_eq!(G, Fx::from_ratio(18, 64));
/// assert_eq!(fx!(-1.5).to_bits(), -0x18000);
/// ```
///
/// Anything but a decimal number is a compile error, never a run-time one:
///
/// ```compile_fail
/// let x = umirope::fx!("one");
/// ```
#[macro_export]
macro_rules! fx {
    (- $lit:literal) => {{
        const V: $crate::Fx = match $crate::Fx::parse_decimal(concat!("-", stringify!($lit))) {
            Some(v) => v,
            None => panic!("fx!: not a decimal literal"),
        };
        V
    }};
    ($lit:literal) => {{
        const V: $crate::Fx = match $crate::Fx::parse_decimal(stringify!($lit)) {
            Some(v) => v,
            None => panic!("fx!: not a decimal literal"),
        };
        V
    }};
}

impl Add for Fx {
    type Output = Self;
    /// Saturating.
    #[inline(always)]
    fn add(self, rhs: Self) -> Self {
        self.saturating_add(rhs)
    }
}

impl Sub for Fx {
    type Output = Self;
    /// Saturating.
    #[inline(always)]
    fn sub(self, rhs: Self) -> Self {
        self.saturating_sub(rhs)
    }
}

impl Mul for Fx {
    type Output = Self;
    /// Saturating, rounded to nearest (ties toward +∞).
    #[inline(always)]
    fn mul(self, rhs: Self) -> Self {
        self.saturating_mul(rhs)
    }
}

impl Neg for Fx {
    type Output = Self;
    /// Saturating.
    #[inline(always)]
    fn neg(self) -> Self {
        self.saturating_neg()
    }
}

impl AddAssign for Fx {
    #[inline(always)]
    fn add_assign(&mut self, rhs: Self) {
        *self = *self + rhs;
    }
}

impl SubAssign for Fx {
    #[inline(always)]
    fn sub_assign(&mut self, rhs: Self) {
        *self = *self - rhs;
    }
}

impl fmt::Debug for Fx {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Fx({self} = {:#x})", self.0)
    }
}

impl fmt::Display for Fx {
    /// Exact decimal form (16.16 values have at most 16 decimal places);
    /// `{:.N}` rounds to `N` places toward zero.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let neg = self.0 < 0;
        let mag = (self.0 as i64).unsigned_abs();
        let int = mag >> FRAC_BITS;
        let mut frac = mag & 0xFFFF;
        if neg {
            f.write_str("-")?;
        }
        write!(f, "{int}")?;
        let places = f.precision().unwrap_or(16);
        if places == 0 || (frac == 0 && f.precision().is_none()) {
            return Ok(());
        }
        f.write_str(".")?;
        let mut written = 0;
        while written < places && (frac != 0 || f.precision().is_some()) {
            frac = frac.wrapping_mul(10);
            let digit = frac >> FRAC_BITS;
            frac &= 0xFFFF;
            write!(f, "{digit}")?;
            written += 1;
        }
        Ok(())
    }
}
