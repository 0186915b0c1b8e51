//! `orient`: the exact orientation tests every wrap decision is made with.
//!
//! All inputs are 16.16 points inside the rope's domain (`|x|, |y| < 2¹⁴`
//! px, [`POS_LIMIT`](crate::rope::POS_LIMIT)), so a difference of two points is
//! exact in 16.16 and a cross or dot product of two differences is exact in
//! `i64` Q32.32 (each factor is below 2³¹ raw, each product below 2⁶²).
//! Nothing here rounds: the same inputs give the same answer on every
//! machine, which is what makes wrap events bit-exact.

use crate::{Fx, Vec2};

/// A 16.16 point or difference (px).
pub type P = Vec2<Fx>;

/// The sign of `a × b = aₓb_y − a_yb_x`, exactly: `1`, `0` or `-1`.
///
/// With y down (screen coordinates), `1` means `b` is clockwise from `a`
/// as seen on screen.
#[must_use]
#[inline]
pub const fn cross_sign(a: P, b: P) -> i32 {
    sign(a.cross(b))
}

/// The sign of the turn `o → a → b`: `cross_sign(a − o, b − a)`.
#[must_use]
#[inline]
pub const fn turn(o: P, a: P, b: P) -> i32 {
    cross_sign(sub(a, o), sub(b, a))
}

/// The sign of `a · b`, exactly.
#[must_use]
#[inline]
pub const fn dot_sign(a: P, b: P) -> i32 {
    sign(a.dot(b))
}

/// The sign of an `i64`.
#[must_use]
#[inline]
pub const fn sign(x: i64) -> i32 {
    if x > 0 {
        1
    } else if x < 0 {
        -1
    } else {
        0
    }
}

/// `a − b`, saturating like `a - b` (exact inside the domain), for `const`
/// code, where the `Sub` operator cannot be called.
#[must_use]
#[inline]
pub const fn sub(a: P, b: P) -> P {
    Vec2::new(a.x.saturating_sub(b.x), a.y.saturating_sub(b.y))
}

/// `a − b` for two points of the domain, where it is exact: a wrapping
/// subtraction, which never saturates or panics and equals `a - b`
/// there (the sweep's hot path, which `a - b`'s saturation test would
/// double).
#[must_use]
#[inline(always)]
pub const fn diff(a: P, b: P) -> P {
    Vec2::new(
        Fx::from_bits(a.x.to_bits().wrapping_sub(b.x.to_bits())),
        Fx::from_bits(a.y.to_bits().wrapping_sub(b.y.to_bits())),
    )
}

/// `a == b`, for `const` code.
#[must_use]
#[inline]
pub const fn same(a: P, b: P) -> bool {
    a.x.to_bits() == b.x.to_bits() && a.y.to_bits() == b.y.to_bits()
}

/// `true` if segments `[a, b]` and `[c, d]` cross properly: each one's
/// endpoints lie strictly on opposite sides of the other's line. Touching
/// at an endpoint or lying along each other does not count.
#[must_use]
pub fn segments_cross(a: P, b: P, c: P, d: P) -> bool {
    let ab = b - a;
    let cd = d - c;
    cross_sign(ab, c - a) * cross_sign(ab, d - a) < 0 && cross_sign(cd, a - c) * cross_sign(cd, b - c) < 0
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: i32, y: i32) -> P {
        Vec2::from_ints(x, y)
    }

    #[test]
    fn signs_at_the_domain_edge_are_exact() {
        // the largest differences the domain allows: 2^15 px − 1 ulp
        let big = Fx::from_bits(i32::MAX);
        let a = Vec2::new(big, big);
        let b = Vec2::new(big, Fx::from_bits(big.to_bits() - 1));
        assert_eq!(cross_sign(a, b), -1);
        assert_eq!(cross_sign(b, a), 1);
        assert_eq!(cross_sign(a, a), 0);
    }

    #[test]
    fn one_ulp_off_a_line_is_seen() {
        let o = p(0, 0);
        let a = p(1000, 1000);
        let b = Vec2::new(Fx::from_int(2000), Fx::from_bits((2000 << 16) + 1));
        assert_eq!(turn(o, a, b), 1);
        assert_eq!(turn(o, a, p(2000, 2000)), 0);
    }

    #[test]
    fn crossing_is_proper_only() {
        assert!(segments_cross(p(0, 0), p(10, 10), p(0, 10), p(10, 0)));
        // touching at an endpoint
        assert!(!segments_cross(p(0, 0), p(10, 10), p(10, 10), p(20, 0)));
        // T: an endpoint on the other segment
        assert!(!segments_cross(p(0, 0), p(10, 0), p(5, 0), p(5, 5)));
        // collinear overlap
        assert!(!segments_cross(p(0, 0), p(10, 0), p(5, 0), p(15, 0)));
    }
}
