//! `Fx` to and from `f32` and `f64`, with the `float` feature: for
//! drawing (a renderer that wants floats) and for tools (a level editor
//! that stores them). Nothing the step runs calls these; the rope stays
//! integer, and the rest of the crate still denies float arithmetic.

// the only floating-point code in the crate: each conversion is a scale by
// a power of two (exact) and a rounding, written out because `core` has no
// `f64::round`
#![allow(clippy::float_arithmetic)]

use super::Fx;
use crate::Error;

/// `2¹⁶`: one px in raw bits.
const SCALE: f64 = 65536.0;
/// The allowed range, for errors.
const ALLOWED: &str = "[-32768, 32768) px once rounded to 2⁻¹⁶, not NaN";

impl Fx {
    /// The value as an `f64`, exactly (every 16.16 value is one).
    ///
    /// ```
    /// use umirope::{Fx, fx};
    /// assert_eq!(fx!(1.5).to_f64(), 1.5);
    /// assert_eq!(Fx::EPSILON.to_f64(), 1.0 / 65536.0);
    /// ```
    #[must_use]
    #[inline]
    pub fn to_f64(self) -> f64 {
        f64::from(self.to_bits()) * (1.0 / SCALE)
    }

    /// The value as an `f32`, rounded to nearest: an `f32` keeps 24
    /// significant bits, so values of 256 px and more lose their last ulps.
    #[must_use]
    #[inline]
    #[allow(clippy::cast_possible_truncation)] // the rounding asked for
    pub fn to_f32(self) -> f32 {
        self.to_f64() as f32
    }

    /// The nearest 16.16 value to `x` (ties away from zero), or `None` if
    /// `x` is NaN or rounds outside `[-32768, 32768)`.
    ///
    /// ```
    /// use umirope::{Fx, fx};
    /// assert_eq!(Fx::checked_from_f64(1.5), Some(fx!(1.5)));
    /// assert_eq!(Fx::checked_from_f64(0.5 / 65536.0), Some(Fx::EPSILON));
    /// assert_eq!(Fx::checked_from_f64(32768.0), None);
    /// assert_eq!(Fx::checked_from_f64(f64::NAN), None);
    /// ```
    #[must_use]
    pub fn checked_from_f64(x: f64) -> Option<Self> {
        let y = x * SCALE; // exact, or ±∞
        // the rounded value must be an i32: y in (MIN − ½, MAX + ½); NaN fails both
        if !(y > -2_147_483_648.5 && y < 2_147_483_647.5) {
            return None;
        }
        // |y| < 2³¹: the truncation and the remainder are exact
        #[allow(clippy::cast_possible_truncation)]
        let t = y as i64;
        #[allow(clippy::cast_precision_loss)]
        let frac = y - t as f64;
        let n = if frac >= 0.5 {
            t + 1
        } else if frac <= -0.5 {
            t - 1
        } else {
            t
        };
        i32::try_from(n).ok().map(Self::from_bits)
    }

    /// [`checked_from_f64`](Self::checked_from_f64) of an `f32` (every
    /// `f32` is an `f64`).
    #[must_use]
    pub fn checked_from_f32(x: f32) -> Option<Self> {
        Self::checked_from_f64(f64::from(x))
    }
}

impl From<Fx> for f64 {
    /// [`Fx::to_f64`]: exact.
    fn from(x: Fx) -> Self {
        x.to_f64()
    }
}

impl From<Fx> for f32 {
    /// [`Fx::to_f32`]: rounded to nearest.
    fn from(x: Fx) -> Self {
        x.to_f32()
    }
}

impl TryFrom<f64> for Fx {
    type Error = Error;
    /// [`Fx::checked_from_f64`], with an error naming the allowed range.
    fn try_from(x: f64) -> Result<Self, Error> {
        Self::checked_from_f64(x).ok_or(Error::OutOfRange { field: "value", allowed: ALLOWED })
    }
}

impl TryFrom<f32> for Fx {
    type Error = Error;
    /// [`Fx::checked_from_f32`], with an error naming the allowed range.
    fn try_from(x: f32) -> Result<Self, Error> {
        Self::checked_from_f32(x).ok_or(Error::OutOfRange { field: "value", allowed: ALLOWED })
    }
}
