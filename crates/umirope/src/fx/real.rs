//! `Fx` as a rope number system: `impl Real for Fx` (the 16.16 routines
//! of [`crate::recip`], [`crate::rsqrt`] and [`crate::inv`] behind the
//! trait), and division by table, `Fx::recip` and `Fx::div_lut`.

use crate::fx::Fx;
use crate::inv::{self, FxInv};
use crate::ops::{NoOps, Op, Ops};
use crate::real::Real;
use crate::vec2::Vec2;
use crate::{recip, rsqrt};

impl Fx {
    /// `1/self` by a 256-entry table and one Newton–Raphson step (at most
    /// 1 ulp from the correctly rounded result for `self ∈ [1, 256)`);
    /// `None` for `self <= 0`. Saturates for `self < 2⁻¹⁵`.
    ///
    /// ```
    /// use umirope::{Fx, fx};
    /// assert_eq!(fx!(2).recip(), Some(fx!(0.5)));
    /// assert_eq!(Fx::ZERO.recip(), None);
    /// ```
    #[must_use]
    pub fn recip(self) -> Option<Self> {
        if self.to_bits() <= 0 {
            return None;
        }
        Some(inv::mul_inv(Fx::ONE, recip::inv_lut::<256, 1, _>(self, &mut NoOps)))
    }

    /// `self / d` by a 256-entry reciprocal table and one Newton–Raphson
    /// step (relative error ≤ 3.82e-6 plus ½ ulp), no divide instruction;
    /// `None` for `d <= 0`.
    ///
    /// ```
    /// use umirope::{Fx, fx};
    /// assert_eq!(fx!(3).div_lut(fx!(4)), Some(fx!(0.75)));
    /// ```
    #[must_use]
    pub fn div_lut(self, d: Self) -> Option<Self> {
        if d.to_bits() <= 0 {
            return None;
        }
        Some(self.mul_inv(d.recip_lut::<256, 1, _>(&mut NoOps), &mut NoOps))
    }
}

// The plain frame's two sums that can pass 16.16's range, in two forms
// that give the same value for every input of their contracts (the unit
// tests below check both against the exact sum): `narrow`, in `i32` with
// the overflow flag, for targets with 32-bit registers (an `i64` sum and
// compare there is a pair of instructions each); `wide`, in `i64`, for
// targets with 64-bit ones (on x86-64 an `i64` sum is one instruction,
// where the overflow flag costs a `seto` and an `or` to combine it).
#[cfg(not(target_pointer_width = "64"))]
use self::narrow as form;
#[cfg(target_pointer_width = "64")]
use self::wide as form;

/// The sums in `i32` (on a 64-bit target, only the tests call them).
#[cfg_attr(target_pointer_width = "64", allow(dead_code))]
mod narrow {
    /// `p + a` clamped into `[l, h]` (`l ≤ h`), equal to the exact sum
    /// clamped for every input:
    ///
    /// ```text
    /// clamp(p + a) = clamp(sat(p + a))        sat: saturate to [i32::MIN, i32::MAX]
    /// ```
    ///
    /// as `[l, h]` lies inside `i32`: a sum past `i32::MAX` is above `h`,
    /// and saturated it is `i32::MAX ≥ h`, which clamps to `h` as well
    /// (below `i32::MIN` likewise to `l`). A sum that does not overflow and
    /// lies in `[l, h]` (a position staying in the domain, nearly always)
    /// takes one predicted branch and falls through, so the clamp is off
    /// the step's dependency chain and out of its straight line.
    #[inline(always)]
    pub(super) fn add_clamp(p: i32, a: i32, l: i32, h: i32) -> i32 {
        match p.checked_add(a) {
            Some(s) if within(s, l, h) => s,
            _ => saturate_clamp(p, a, l, h),
        }
    }

    /// `clamp(sat(p + a))`, the out-of-range side of [`add_clamp`]. Cold,
    /// so the compiler lays it out of the step's straight line; it is
    /// still inlined, a block of the step's function and not a call (a
    /// call would keep the step's live values in callee-saved registers,
    /// saved and restored on every frame that reaches the step, the slack
    /// ones included).
    #[cold]
    fn saturate_clamp(p: i32, a: i32, l: i32, h: i32) -> i32 {
        // `max` then `min`, not `clamp`, which panics when l > h
        p.saturating_add(a).max(l).min(h)
    }

    /// `2p − q + g` if it lies in `[l, h]`, for `p`, `q` in `[l, h]`,
    /// `|l|, |h| < 2³⁰` and `|g| ≤ 2³⁰` (2¹⁴ px):
    ///
    /// ```text
    /// 2p − q + g = (p + g) + (p − q),   |p + g| ≤ 2³¹ − 1,  |p − q| ≤ 2³¹ − 2
    /// ```
    ///
    /// so both parts are exact in `i32`, and a sum of them that overflows
    /// is 2³¹ or more from 0, outside `[l, h]`: `None`, as for the exact
    /// sum.
    #[inline(always)]
    pub(super) fn extrapolate_within(p: i32, q: i32, g: i32, l: i32, h: i32) -> Option<i32> {
        let s = (p + g).checked_add(p - q)?;
        within(s, l, h).then_some(s)
    }

    /// `l ≤ s ≤ h` (`l ≤ h`) as one unsigned compare: `h − l` is exact in
    /// `u32`, and `s − l` taken mod 2³² is `s − l` for `s ≥ l` and
    /// `2³² + s − l > h − l` for `s < l` (as `s ≥ i32::MIN > h − 2³²`).
    #[inline(always)]
    fn within(s: i32, l: i32, h: i32) -> bool {
        (s.wrapping_sub(l) as u32) <= (h.wrapping_sub(l) as u32)
    }
}

/// The sums in `i64`, exact for every `i32` input (on a 32-bit target,
/// only the tests call them).
#[cfg_attr(not(target_pointer_width = "64"), allow(dead_code))]
mod wide {
    /// `p + a` clamped into `[l, h]` (`l ≤ h`): the sum is exact in `i64`,
    /// and `l ≤ s ≤ h` one unsigned compare (`s − l` and `h − l` are exact
    /// in `i64`, and `s − l` wraps to a huge `u64` below `l`).
    #[inline(always)]
    pub(super) fn add_clamp(p: i32, a: i32, l: i32, h: i32) -> i32 {
        let (s, l, h) = (i64::from(p) + i64::from(a), i64::from(l), i64::from(h));
        if (s.wrapping_sub(l) as u64) <= (h.wrapping_sub(l) as u64) {
            s as i32
        } else {
            // `max` then `min`, not `clamp`, which panics when l > h
            s.max(l).min(h) as i32
        }
    }

    /// `2p − q + g` if it lies in `[l, h]` (`|2p − q + g| < 2³⁴`: exact in
    /// `i64`), the compare as in [`add_clamp`].
    #[inline(always)]
    pub(super) fn extrapolate_within(p: i32, q: i32, g: i32, l: i32, h: i32) -> Option<i32> {
        let (p, q, l, h) = (i64::from(p), i64::from(q), i64::from(l), i64::from(h));
        let s = p + p - q + i64::from(g);
        ((s.wrapping_sub(l) as u64) <= (h.wrapping_sub(l) as u64)).then_some(s as i32)
    }
}

impl Real for Fx {
    type Inv = FxInv;
    const ZERO: Self = Fx::ZERO;
    const ONE: Self = Fx::ONE;

    #[inline(always)]
    fn from_fx(x: Fx) -> Self {
        x
    }
    #[inline(always)]
    fn abs(self) -> Self {
        Fx::abs(self)
    }
    // The unchecked operations: plain `i32` arithmetic, overflow-checked in
    // the tests' builds, under the invariant stated at each call.
    #[inline(always)]
    fn exact_add(self, o: Self) -> Self {
        Fx::from_bits(self.to_bits() + o.to_bits())
    }
    #[inline(always)]
    fn exact_sub(self, o: Self) -> Self {
        Fx::from_bits(self.to_bits() - o.to_bits())
    }
    #[inline(always)]
    fn exact_neg(self) -> Self {
        Fx::from_bits(-self.to_bits())
    }
    #[inline(always)]
    fn exact_abs(self) -> Self {
        Fx::from_bits(self.to_bits().abs())
    }
    #[inline(always)]
    fn add_fit(self, o: Self) -> Option<Self> {
        self.checked_add(o)
    }
    #[inline(always)]
    fn add_clamp(self, a: Self, lo: Self, hi: Self) -> Self {
        Fx::from_bits(form::add_clamp(self.to_bits(), a.to_bits(), lo.to_bits(), hi.to_bits()))
    }
    #[inline(always)]
    fn add2_clamp(self, a: Self, b: Self, lo: Self, hi: Self) -> Self {
        // three i32 fit in i64
        let s = self.to_bits() as i64 + a.to_bits() as i64 + b.to_bits() as i64;
        Fx::from_bits(s.max(lo.to_bits() as i64).min(hi.to_bits() as i64) as i32)
    }
    #[inline(always)]
    fn extrapolate_clamp(self, prev: Self, g: Self, lo: Self, hi: Self) -> Self {
        // 2·|self| + |prev| + |g| < 2³⁴: exact in i64, and the clamp in i32
        let (p, q) = (self.to_bits() as i64, prev.to_bits() as i64);
        let s = p + p - q + g.to_bits() as i64;
        Fx::from_bits(s.max(lo.to_bits() as i64).min(hi.to_bits() as i64) as i32)
    }
    #[inline(always)]
    fn extrapolate_within(self, prev: Self, g: Self, lo: Self, hi: Self) -> Option<Self> {
        // the trait's contract is `narrow::extrapolate_within`'s
        form::extrapolate_within(self.to_bits(), prev.to_bits(), g.to_bits(), lo.to_bits(), hi.to_bits())
            .map(Fx::from_bits)
    }
    #[inline(always)]
    fn min(self, other: Self) -> Self {
        Fx::min(self, other)
    }
    #[inline(always)]
    fn max(self, other: Self) -> Self {
        Fx::max(self, other)
    }
    #[inline(always)]
    fn shr(self, k: u32) -> Self {
        Fx::shr(self, k)
    }
    #[inline(always)]
    fn shr_round(self, k: u32) -> Self {
        Fx::shr_round(self, k)
    }
    #[inline(always)]
    fn shl(self, k: u32) -> Self {
        Fx::saturating_shl(self, k)
    }
    #[inline(always)]
    fn surely_within(v: Vec2<Self>, limit: Self, k: u32) -> bool {
        // t = limit − 2 ulp − limit·2⁻ᵏ (raw); |v|² ≤ t², both exact in
        // i64 (t < 2³¹, and |v|² ≤ 2⁶³ compared as u64)
        let l = limit.to_bits() as i64;
        let t = l - 2 - (l >> k.min(31));
        t > 0 && v.length_squared() <= crate::wide::mul_u32_wide(t as u32, t as u32)
    }
    #[inline(always)]
    fn hypot<O: Ops>(v: Vec2<Self>, ops: &mut O) -> Self {
        rsqrt::hypot_exact(v, ops)
    }
    #[inline(always)]
    fn hypot_lut<const N: usize, const NR: u32, O: Ops>(v: Vec2<Self>, ops: &mut O) -> (Self, FxInv) {
        rsqrt::hypot_lut::<N, NR, O>(v, ops)
    }
    #[inline(always)]
    fn recip_lut<const N: usize, const NR: u32, O: Ops>(self, ops: &mut O) -> FxInv {
        recip::inv_lut::<N, NR, O>(self, ops)
    }
    #[inline(always)]
    fn recip_folded<const N: usize, O: Ops>(self, ops: &mut O) -> FxInv {
        recip::inv_folded::<N, O>(self, ops)
    }
    #[inline(always)]
    fn hypot_folded<const N: usize, O: Ops>(v: Vec2<Self>, ops: &mut O) -> (Self, FxInv) {
        rsqrt::hypot_folded::<N, O>(v, ops)
    }
    #[inline(always)]
    fn hypot_fit<O: Ops>(v: Vec2<Self>, ops: &mut O) -> Option<Self> {
        rsqrt::hypot_exact_fit(v, ops)
    }
    #[inline(always)]
    fn hypot_lut_fit<const N: usize, const NR: u32, O: Ops>(v: Vec2<Self>, ops: &mut O) -> Option<(Self, FxInv)> {
        rsqrt::hypot_lut_fit::<N, NR, O>(v, ops)
    }
    #[inline(always)]
    fn hypot_folded_fit<const N: usize, O: Ops>(v: Vec2<Self>, ops: &mut O) -> Option<(Self, FxInv)> {
        rsqrt::hypot_folded_fit::<N, O>(v, ops)
    }
    #[inline(always)]
    fn hypot_folded_fit_below<const N: usize, O: Ops>(v: Vec2<Self>, ops: &mut O) -> Option<(Self, FxInv)> {
        rsqrt::hypot_folded_fit_below::<N, O>(v, ops)
    }
    #[inline(always)]
    fn near_shift(v: Vec2<Self>, near: Self) -> Option<u32> {
        rsqrt::near_shift(v, near)
    }
    #[inline(always)]
    fn hypot_lut_fit_shift<const N: usize, const NR: u32, O: Ops>(
        v: Vec2<Self>,
        shift: u32,
        ops: &mut O,
    ) -> Option<(Self, FxInv)> {
        rsqrt::hypot_lut_fit_shift::<N, NR, O>(v, shift, ops)
    }
    #[inline(always)]
    fn hypot_folded_fit_below_shift<const N: usize, O: Ops>(
        v: Vec2<Self>,
        shift: u32,
        ops: &mut O,
    ) -> Option<(Self, FxInv)> {
        rsqrt::hypot_folded_fit_below_shift::<N, O>(v, shift, ops)
    }
    #[inline(always)]
    fn recip_int<const N: usize, O: Ops>(self, ops: &mut O) -> FxInv {
        recip::inv_int::<N, O>(self, ops)
    }
    #[inline(always)]
    fn mul_inv<O: Ops>(self, inv: FxInv, ops: &mut O) -> Self {
        ops.op(if inv.narrow { Op::MulHalf } else { Op::MulFull });
        ops.op(Op::Add);
        ops.op(Op::Shift(inv.shift as u8));
        inv::mul_inv(self, inv)
    }
    #[inline(always)]
    fn scale_frac<O: Ops>(v: Vec2<Self>, num: Self, inv: FxInv, ops: &mut O) -> Vec2<Self> {
        count_scale_frac(inv, ops);
        inv::scale_frac(v, num, inv)
    }
    #[inline(always)]
    fn scale_frac_below<O: Ops>(v: Vec2<Self>, num: Self, inv: FxInv, ops: &mut O) -> Vec2<Self> {
        // the same operations: what it leaves out are checks, not arithmetic
        count_scale_frac(inv, ops);
        inv::scale_frac_below(v, num, inv)
    }
}

/// The operations of [`Real::scale_frac`] (and `scale_frac_below`): the
/// ratio `num·inv` shifted into Q0.32 and clamped, then one multiply and
/// shift per component.
#[inline(always)]
fn count_scale_frac<O: Ops>(inv: FxInv, ops: &mut O) {
    ops.op(if inv.narrow { Op::MulHalf } else { Op::MulFull });
    ops.op(Op::Shift(inv.shift.saturating_sub(16) as u8));
    ops.op(Op::Cmp);
    ops.op(Op::MulFull);
    ops.op(Op::MulFull);
    ops.op(Op::Shift(32));
    ops.op(Op::Shift(32));
}

#[cfg(test)]
mod tests {
    use super::{narrow, wide};

    const LIM: i32 = (1 << 30) - 1;

    /// Words at every edge a sum meets: 0, ±1, the domain's edge ±2¹⁴ px
    /// and its neighbours, twice it, 2³⁰, the ends of `i32`.
    fn edges() -> [i32; 25] {
        let mut v = [0i32; 25];
        let base = [0, 1, 2, LIM - 1, LIM, LIM + 1, 2 * LIM - 1, 2 * LIM, 2 * LIM + 1, 1 << 30, i32::MAX - 1, i32::MAX];
        for (k, &b) in base.iter().enumerate() {
            v[2 * k] = b;
            v[2 * k + 1] = -b;
        }
        v[24] = i32::MIN;
        v
    }

    fn xorshift(seed: &mut u64) -> u64 {
        *seed ^= *seed << 13;
        *seed ^= *seed >> 7;
        *seed ^= *seed << 17;
        *seed
    }

    /// A word near an edge (within 3) or anywhere, or in the domain.
    fn word(seed: &mut u64) -> i32 {
        let r = xorshift(seed);
        let e = edges();
        match r & 3 {
            0 => e[((r >> 8) & 15) as usize + ((r >> 12) & 7) as usize].saturating_add(((r >> 16) & 7) as i32 - 3),
            1 => ((r >> 8) as i32).clamp(-LIM, LIM),
            _ => (r >> 16) as i32,
        }
    }

    fn exact_clamp(p: i32, a: i32, l: i32, h: i32) -> i32 {
        (i64::from(p) + i64::from(a)).max(i64::from(l)).min(i64::from(h)) as i32
    }

    fn exact_within(p: i32, q: i32, g: i32, l: i32, h: i32) -> Option<i32> {
        let s = 2 * i64::from(p) - i64::from(q) + i64::from(g);
        (i64::from(l) <= s && s <= i64::from(h)).then_some(s as i32)
    }

    /// Both forms are the exact sum clamped, for every `l ≤ h`: every pair
    /// of edges against every range of edges, then random words.
    #[test]
    fn add_clamp_forms_are_the_exact_sum_clamped() {
        let e = edges();
        for &l in &e {
            for &h in e.iter().filter(|&&h| h >= l) {
                for &p in &e {
                    for &a in &e {
                        let want = exact_clamp(p, a, l, h);
                        assert_eq!(narrow::add_clamp(p, a, l, h), want, "{p} {a} [{l}, {h}]");
                        assert_eq!(wide::add_clamp(p, a, l, h), want, "{p} {a} [{l}, {h}]");
                    }
                }
            }
        }
        let mut seed = 0x9e37_79b9_7f4a_7c15;
        for _ in 0..1_000_000 {
            let (p, a, l, h) = (word(&mut seed), word(&mut seed), word(&mut seed), word(&mut seed));
            let (l, h) = (l.min(h), l.max(h));
            let want = exact_clamp(p, a, l, h);
            assert_eq!(narrow::add_clamp(p, a, l, h), want, "{p} {a} [{l}, {h}]");
            assert_eq!(wide::add_clamp(p, a, l, h), want, "{p} {a} [{l}, {h}]");
        }
    }

    /// Both forms are the exact `2p − q + g` tested against `[l, h]` on
    /// the narrow form's contract (`p`, `q` in `[l, h]`, `|l|, |h| < 2³⁰`,
    /// `|g| ≤ 2³⁰`): every triple of edges in it, then random ones.
    #[test]
    fn extrapolate_within_forms_are_the_exact_sum_tested() {
        let in_domain = |x: i32| (-LIM..=LIM).contains(&x);
        let e = edges();
        let coords = || e.iter().copied().filter(|&x| in_domain(x));
        let gs = || e.iter().copied().filter(|x| x.unsigned_abs() <= 1 << 30);
        let ranges = [(-LIM, LIM), (0, 0), (-1, 1), (-LIM, 0), (0, LIM), (LIM, LIM), (-LIM, -LIM)];
        let check = |p: i32, q: i32, g: i32, l: i32, h: i32| {
            let want = exact_within(p, q, g, l, h);
            assert_eq!(narrow::extrapolate_within(p, q, g, l, h), want, "{p} {q} {g} [{l}, {h}]");
            assert_eq!(wide::extrapolate_within(p, q, g, l, h), want, "{p} {q} {g} [{l}, {h}]");
        };
        for (l, h) in ranges {
            for p in coords().filter(|&p| l <= p && p <= h) {
                for q in coords().filter(|&q| l <= q && q <= h) {
                    for g in gs() {
                        check(p, q, g, l, h);
                    }
                }
            }
        }
        let mut seed = 0x2545_f491_4f6c_dd1d;
        for _ in 0..1_000_000 {
            let (a, b) = (word(&mut seed).clamp(-LIM, LIM), word(&mut seed).clamp(-LIM, LIM));
            let (l, h) = if xorshift(&mut seed) & 1 == 0 { (-LIM, LIM) } else { (a.min(b), a.max(b)) };
            let (p, q) = (word(&mut seed).clamp(l, h), word(&mut seed).clamp(l, h));
            let g = word(&mut seed).clamp(-(1 << 30), 1 << 30);
            check(p, q, g, l, h);
        }
    }
}
