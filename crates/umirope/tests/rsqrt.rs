//! The reciprocal-square-root tables and the exact square root against
//! f64 and exact integers, each documented bound checked exactly.

#[macro_use]
mod common;

use umirope::rsqrt::{
    hypot_exact, hypot_folded, hypot_lut, isqrt_round, isqrt_round_digits, isqrt_round_newton, rsqrt_mantissa,
    rsqrt_mantissa_folded,
};
use umirope::{Fx, NoOps, Vec2};

/// Max relative error of `rsqrt_mantissa::<N, NR>` over `m ∈ [2⁶², 2⁶⁴)`.
fn max_err<const N: usize, const NR: u32>(step: u64) -> f64 {
    let mut worst = 0.0f64;
    let mut m: u64 = 1 << 62;
    loop {
        let y = rsqrt_mantissa::<N, NR, _>(m, &mut NoOps);
        // y ≈ 2³¹/√g, g = m/2⁶²  ⇒  y·√g/2³¹ ≈ 1
        let g = m as f64 / 2f64.powi(62);
        let err = ((y as f64) * g.sqrt() / 2f64.powi(31) - 1.0).abs();
        worst = worst.max(err);
        match m.checked_add(step) {
            Some(n) => m = n,
            None => break,
        }
    }
    worst
}

fn sweep<const N: usize, const NR: u32>() -> f64 {
    max_err::<N, NR>(1 << 46).max(max_err::<N, NR>((1 << 42) + 1))
}

macro_rules! bound_test {
    ($name:ident, $n:literal, $nr:literal, $bound:expr) => {
        bound_sweep_test!($name, concat!($n, " entries + ", $nr, " NR"), sweep::<$n, $nr>(), $bound);
    };
}

bound_test!(rsqrt16_nr0, 16, 0, 2.95e-2);
bound_test!(rsqrt16_nr1, 16, 1, 1.32e-3);
bound_test!(rsqrt16_nr2, 16, 2, 2.6e-6);
bound_test!(rsqrt64_nr0, 64, 0, 7.71e-3);
bound_test!(rsqrt64_nr1, 64, 1, 8.91e-5);
bound_test!(rsqrt64_nr2, 64, 2, 1.24e-8);
bound_test!(rsqrt256_nr0, 256, 0, 1.96e-3);
bound_test!(rsqrt256_nr1, 256, 1, 5.72e-6);
bound_test!(rsqrt256_nr2, 256, 2, 1.14e-9);

/// Hand-picked hard components (raw 16.16): 0, ±1 ulp, powers of two, the
/// 32-bit square overflow edge (181.02 px), the domain edges.
const HARD: &[i32] = &[
    0,
    1,
    -1,
    2,
    3,
    0x7FFF,
    0x8000,
    0x1_0000,
    -0x1_0000,
    0x10_0000,
    11_863_283,
    11_863_284,
    -11_863_283,
    0x3FFF_FFFF,
    -0x3FFF_FFFF,
    0x4000_0000,
    i32::MAX,
    i32::MIN,
    i32::MIN + 1,
    0x7FFF_0000,
];

/// A small deterministic generator (no dependency needed for a sweep).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> i32 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        // mix magnitudes: shift by a random amount so small vectors are common too
        let v = (self.0 >> 32) as i32;
        v >> ((self.0 >> 27) & 31)
    }
}

fn cases() -> Vec<Vec2<Fx>> {
    let mut v = Vec::new();
    for &x in HARD {
        for &y in HARD {
            v.push(Vec2::new(Fx::from_bits(x), Fx::from_bits(y)));
        }
    }
    let mut r = Lcg(0x5EED);
    for _ in 0..400_000 {
        v.push(Vec2::new(Fx::from_bits(r.next()), Fx::from_bits(r.next())));
    }
    v
}

/// `isqrt_round` is `round(√s)`: `(2r − 1)² < 4s < (2r + 1)²` exactly.
#[test]
fn isqrt_round_is_correctly_rounded() {
    let mut r = Lcg(7);
    let mut ss: Vec<u64> = vec![0, 1, 2, 3, 4, 5, u64::MAX, u64::MAX - 1, 1 << 62, (1 << 62) - 1];
    for k in 0..64 {
        ss.push(1u64 << k);
        ss.push((1u64 << k).wrapping_sub(1));
    }
    for _ in 0..200_000 {
        ss.push(((r.next() as u64) << 32) ^ (r.next() as u32 as u64));
    }
    for s in ss {
        let q = isqrt_round(s) as u128;
        let s4 = 4 * s as u128;
        assert!(q == 0 || (2 * q - 1) * (2 * q - 1) < s4, "s = {s}: {q} too big");
        assert!(s4 < (2 * q + 1) * (2 * q + 1), "s = {s}: {q} too small");
    }
}

/// The two methods behind `isqrt_round` (the table-and-Newton one where a
/// long multiply is native, digit by digit elsewhere) agree on every input
/// tried: every `s` below 2²⁰, the squares `k²` and their neighbours
/// `k² − 1`, `k² + k` and `k² + k + 1` (where rounding turns) for small,
/// random and the largest `k`, and random `s` of every size.
#[test]
fn isqrt_round_methods_agree() {
    let check = |s: u64| assert_eq!(isqrt_round_newton(s), isqrt_round_digits(s), "s = {s}");
    for s in 0..1u64 << 20 {
        check(s);
    }
    let mut x = 11u64;
    let mut next = move || {
        x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        x
    };
    let mut ks: Vec<u64> = (0..4096).chain((1u64 << 32) - 4096..1 << 32).collect();
    for _ in 0..100_000 {
        ks.push(next() >> 32);
    }
    for k in ks {
        let k2 = k * k;
        for s in [k2.wrapping_sub(1), k2, k2.wrapping_add(k), k2.wrapping_add(k).wrapping_add(1)] {
            check(s);
        }
    }
    for _ in 0..200_000 {
        // every size: the top bit anywhere
        let s = next();
        check(s >> (s % 64));
    }
}

/// `Magnitude` (`hypot_exact`): within ½ ulp of `√(x² + y²)`, saturating.
#[test]
fn hypot_exact_within_half_ulp() {
    for v in cases() {
        let got = hypot_exact(v, &mut NoOps).to_bits() as f64;
        let exact = (v.length_squared() as f64).sqrt();
        if exact >= i32::MAX as f64 {
            assert_eq!(got, i32::MAX as f64, "{v:?} saturates");
        } else {
            // f64's own √ of a 63-bit integer is good to ~2⁻²¹ ulp here
            assert!((got - exact).abs() <= 0.5 + 1e-6, "{v:?}: {got} vs {exact}");
        }
    }
}

fn hypot_lut_bound<const N: usize, const NR: u32>(rel: f64) {
    let mut worst = 0.0f64;
    for v in cases() {
        let (len, inv) = hypot_lut::<N, NR, _>(v, &mut NoOps);
        let exact = (v.length_squared() as f64).sqrt();
        let got = len.to_bits() as f64;
        if exact >= i32::MAX as f64 {
            // saturates, or lands within the approximation's error of MAX
            assert!(got >= ((1.0 - rel) * exact - 1.0).min(i32::MAX as f64), "{v:?} saturates: {got}");
            continue;
        }
        // the mantissa's relative error, plus ½ ulp rounding and ½ ulp of
        // Q1.31 truncation
        assert!((got - exact).abs() <= rel * exact + 1.0, "{v:?}: {got} vs {exact}");
        if exact > 65536.0 {
            worst = worst.max(((got - exact).abs() - 1.0) / exact);
        }
        if exact > 0.0 {
            // the inverse: |v| · (1/|v|) ≈ 1 (checked as 1 px / |v| px)
            let q = umirope::inv::mul_inv(Fx::ONE, inv).to_bits() as f64;
            let want = 65536.0 * 65536.0 / exact;
            if want > i32::MAX as f64 {
                assert!(q >= (1.0 - rel) * i32::MAX as f64 - 1.0, "{v:?}: 1/len {q} saturates");
                continue;
            }
            assert!((q - want).abs() <= rel * want + 1.0, "{v:?}: 1/len {q} vs {want}");
        } else {
            assert_eq!(inv, umirope::FxInv::ZERO);
        }
    }
    assert!(worst <= rel && worst >= 0.5 * rel, "{N} + {NR}: worst length error {worst:e} vs {rel:e}");
}

#[test]
fn hypot_lut256_nr1_length_and_inverse() {
    hypot_lut_bound::<256, 1>(5.72e-6);
}

#[test]
fn hypot_lut64_nr1_length_and_inverse() {
    hypot_lut_bound::<64, 1>(8.91e-5);
}

#[test]
fn hypot_lut16_nr2_length_and_inverse() {
    hypot_lut_bound::<16, 2>(2.6e-6);
}

#[test]
fn hypot_lut256_nr0_length_and_inverse() {
    hypot_lut_bound::<256, 0>(1.96e-3);
}

/// Sub-pixel vectors keep their length: no pre-shift loses them.
#[test]
fn sub_pixel_vectors_keep_their_length() {
    for bits in [1, 2, 3, 100, 512, 513] {
        let v = Vec2::new(Fx::from_bits(bits), Fx::from_bits(bits));
        let exact = (bits as f64) * 2f64.sqrt();
        assert!((hypot_exact(v, &mut NoOps).to_bits() as f64 - exact).abs() <= 0.5);
        let (l, _) = hypot_lut::<256, 1, _>(v, &mut NoOps);
        assert!((l.to_bits() as f64 - exact).abs() <= 1.0, "{bits}: {l:?}");
    }
}

fn max_err_folded<const N: usize>(step: u64) -> f64 {
    let mut worst = 0.0f64;
    let mut m: u64 = 1 << 62;
    loop {
        let y = rsqrt_mantissa_folded::<N, _>(m, &mut NoOps);
        let g = m as f64 / 2f64.powi(62);
        worst = worst.max(((y as f64) * g.sqrt() / 2f64.powi(31) - 1.0).abs());
        match m.checked_add(step) {
            Some(n) => m = n,
            None => break,
        }
    }
    worst
}

macro_rules! folded_bound_test {
    ($name:ident, $n:literal, $bound:expr) => {
        bound_sweep_test!(
            $name,
            concat!($n, " entries folded"),
            max_err_folded::<$n>(1 << 46).max(max_err_folded::<$n>((1 << 42) + 1)),
            $bound
        );
    };
}

folded_bound_test!(rsqrt_folded16, 16, 1.32e-3);
folded_bound_test!(rsqrt_folded64, 64, 8.91e-5);
folded_bound_test!(rsqrt_folded256, 256, 5.69e-6);

/// `MagnitudeFolded<256>`: length and inverse within 5.69e-6 + 1 ulp.
#[test]
fn hypot_folded256_length_and_inverse() {
    let mut worst = 0.0f64;
    for v in cases() {
        let (len, inv) = hypot_folded::<256, _>(v, &mut NoOps);
        let exact = (v.length_squared() as f64).sqrt();
        if exact >= i32::MAX as f64 || exact == 0.0 {
            continue;
        }
        let got = len.to_bits() as f64;
        assert!((got - exact).abs() <= 1.0 + 5.69e-6 * exact, "{v:?}: {got} vs {exact}");
        let q = umirope::inv::mul_inv(Fx::ONE, inv).to_bits() as f64;
        let want = 65536.0 * 65536.0 / exact;
        if want < i32::MAX as f64 {
            assert!((q - want).abs() <= 1.0 + 5.69e-6 * want, "{v:?}: 1/len {q} vs {want}");
        }
        if exact > 65536.0 {
            worst = worst.max(((got - exact).abs() - 1.0) / exact);
        }
    }
    assert!(worst >= 0.5 * 5.69e-6, "the bound is attained: {worst:e}");
}

mod near {
    use proptest::prelude::*;
    use umirope::rsqrt::{
        hypot_folded_fit_below, hypot_folded_fit_below_shift, hypot_lut_fit, hypot_lut_fit_shift, near_shift,
    };
    use umirope::{Fx, NoOps, Vec2};

    /// The step's shortcut: normalised by the set length's shift when the
    /// segment's square has it, the table roots are the exact path's, bit
    /// for bit (length and inverse): the folded table of 16 and 256
    /// entries, and the tables with 0, 1 and 2 Newton–Raphson steps.
    fn same(x: i32, y: i32, near: i32) -> bool {
        let (v, near) = (Vec2::new(Fx::from_bits(x), Fx::from_bits(y)), Fx::from_bits(near));
        let Some(shift) = near_shift(v, near) else {
            return false;
        };
        assert_eq!(shift, (v.length_squared() | 1).leading_zeros(), "the shift is |v|²'s own");
        let want = (hypot_folded_fit_below::<256, _>(v, &mut NoOps), hypot_folded_fit_below::<16, _>(v, &mut NoOps));
        let got = (
            hypot_folded_fit_below_shift::<256, _>(v, shift, &mut NoOps),
            hypot_folded_fit_below_shift::<16, _>(v, shift, &mut NoOps),
        );
        assert_eq!(got, want, "v = ({x}, {y}), near = {near:?}");
        // and the tables with Newton–Raphson steps
        let want = (
            hypot_lut_fit::<256, 0, _>(v, &mut NoOps),
            hypot_lut_fit::<256, 1, _>(v, &mut NoOps),
            hypot_lut_fit::<16, 2, _>(v, &mut NoOps),
        );
        let got = (
            hypot_lut_fit_shift::<256, 0, _>(v, shift, &mut NoOps),
            hypot_lut_fit_shift::<256, 1, _>(v, shift, &mut NoOps),
            hypot_lut_fit_shift::<16, 2, _>(v, shift, &mut NoOps),
        );
        assert_eq!(got, want, "v = ({x}, {y}), near = {near:?}");
        true
    }

    proptest! {
        /// Segments a little over the set length (a taut rope), at any
        /// angle and scale: where the shift holds, the results agree.
        #[test]
        fn near_the_set_length_the_shortcut_is_the_exact_path(
            near in 1i32..=i32::MAX,
            stretch in 0u32..(1 << 12),
            angle in 0u32..1024,
        ) {
            // |v| ≈ near·(1 + stretch·2⁻¹⁶) at `angle`·2π/1024, in i64 so that
            // a long segment does not wrap
            let len = i64::from(near) + ((i64::from(near) * i64::from(stretch)) >> 16);
            let t = f64::from(angle) * core::f64::consts::TAU / 1024.0;
            let (x, y) = ((len as f64 * t.cos()) as i64, (len as f64 * t.sin()) as i64);
            prop_assume!(i32::try_from(x).is_ok() && i32::try_from(y).is_ok());
            prop_assume!(same(x as i32, y as i32, near));
        }

        /// Any vector and any length: where the shift holds, the results
        /// agree.
        #[test]
        fn anywhere_the_shift_holds_the_shortcut_is_the_exact_path(x in any::<i32>(), y in any::<i32>(), near in 1i32..=i32::MAX) {
            // most pairs miss: pick `near` with the square's shift instead
            let s = (i64::from(x).pow(2) + i64::from(y).pow(2)) as u64;
            let root = s.isqrt().min(i32::MAX as u64) as i32;
            let near = if root > 0 { root } else { near };
            prop_assume!(same(x, y, near));
        }
    }

    #[test]
    fn the_shift_misses_across_a_power_of_two() {
        // |v|² just over 2³² and near² just under it: the shortcut is not taken
        let v = Vec2::new(Fx::from_bits(1 << 16), Fx::from_bits(1));
        assert_eq!(near_shift(v, Fx::from_bits((1 << 16) - 1)), None);
        assert_eq!(near_shift(v, Fx::from_bits(1 << 16)), Some(31));
    }
}
