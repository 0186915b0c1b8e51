//! The reciprocal tables against f64: every 16-bit mantissa, a dense sweep
//! of 32-bit ones, and each documented bound checked exactly.

#[macro_use]
mod common;

use umirope::inv::mul_inv;
use umirope::recip::{inv_int, inv_lut, recip_mantissa, recip_mantissa_folded};
use umirope::{Fx, NoOps};

/// Max relative error of `recip_mantissa::<N, NR>` over `m = (2³¹ + k·step)`.
fn max_err<const N: usize, const NR: u32>(step: u32) -> f64 {
    let mut worst = 0.0f64;
    let mut m: u64 = 1 << 31;
    while m < (1u64 << 32) {
        let y = recip_mantissa::<N, NR, _>(m as u32, &mut NoOps);
        // y ≈ 2³¹/f, f = m/2³¹  ⇒  y·m/2⁶² ≈ 1
        let err = ((y as f64) * (m as f64) / 2f64.powi(62) - 1.0).abs();
        worst = worst.max(err);
        m += u64::from(step);
    }
    worst
}

/// Every 16-bit mantissa (step 2¹⁶) and a sweep of 2²² odd-offset 32-bit
/// ones (step 2⁹ + 1, which visits every residue class of the low bits).
fn sweep<const N: usize, const NR: u32>() -> f64 {
    max_err::<N, NR>(1 << 16).max(max_err::<N, NR>((1 << 9) + 1))
}

macro_rules! bound_test {
    ($name:ident, $n:literal, $nr:literal, $bound:expr) => {
        bound_sweep_test!($name, concat!($n, " entries + ", $nr, " NR"), sweep::<$n, $nr>(), $bound);
    };
}

bound_test!(lut16_nr0, 16, 0, 3.04e-2);
bound_test!(lut16_nr1, 16, 1, 9.2e-4);
bound_test!(lut16_nr2, 16, 2, 8.5e-7);
bound_test!(lut64_nr0, 64, 0, 7.8e-3);
bound_test!(lut64_nr1, 64, 1, 6.02e-5);
bound_test!(lut64_nr2, 64, 2, 4.1e-9);
bound_test!(lut256_nr0, 256, 0, 1.96e-3);
bound_test!(lut256_nr1, 256, 1, 3.82e-6);
bound_test!(lut256_nr2, 256, 2, 9.4e-10);

/// `Fx::recip` (256 entries + 1 NR) is within 1 ulp of the correctly
/// rounded `1/x` for every 16.16 input in `[1, 256)` px.
#[test]
fn lut256_nr1_within_one_ulp_on_1_to_256() {
    let mut worst = 0i64;
    for bits in (1i32 << 16)..(256i32 << 16) {
        let got = Fx::from_bits(bits).recip().expect("positive").to_bits() as i64;
        // correctly rounded 2³² / bits
        let exact = ((1i128 << 33) / bits as i128 + 1) >> 1;
        worst = worst.max((got - exact as i64).abs());
    }
    assert!(worst <= 1, "{worst} ulp");
}

/// Hard values: the smallest inputs saturate, powers of two are exact.
#[test]
fn recip_hard_values() {
    assert_eq!(Fx::from_bits(1).recip(), Some(Fx::MAX));
    assert_eq!(Fx::from_bits(0).recip(), None);
    assert_eq!(Fx::from_bits(-1).recip(), None);
    assert_eq!(Fx::MIN.recip(), None);
    // powers of two: the table's relative error (3.82e-6) plus ½ ulp;
    // 2⁻¹⁵ px is the smallest input whose reciprocal (2¹⁵ px) nearly fits
    for k in 1..31 {
        let x = Fx::from_bits(1 << k);
        let got = x.recip().expect("positive").to_bits() as f64;
        let exact = 2f64.powi(32 - k);
        assert!((got - exact).abs() <= exact * 3.82e-6 + 0.5, "2^{k} raw: {got} vs {exact}");
    }
    // 32767.99998 px: 1/x ≈ 2 ulp
    assert_eq!(Fx::MAX.recip().map(Fx::to_bits), Some(2));
    // 181.02 px (the 32-bit square overflow edge)
    let x = Fx::from_bits(11_863_283);
    let exact = 65536.0 * 65536.0 / 11_863_283.0;
    assert!((x.recip().unwrap().to_bits() as f64 - exact).abs() <= 1.0);
}

/// `a / x` through an inverse keeps full relative precision even where
/// `1/x` alone would round to a few ulp: 1 px / 30000 px.
#[test]
fn mul_inv_keeps_relative_precision() {
    let inv = inv_lut::<256, 1, _>(Fx::from_int(30000), &mut NoOps);
    let q = mul_inv(Fx::from_int(10000), inv);
    let exact = 10000.0 / 30000.0 * 65536.0;
    assert!((q.to_bits() as f64 - exact).abs() <= 1.0, "{q:?}");
    // and negative numerators round symmetrically enough
    let qn = mul_inv(Fx::from_int(-10000), inv);
    assert!((qn.to_bits() as f64 + exact).abs() <= 1.0, "{qn:?}");
    // a hand-built inverse with any shift scales without panicking
    for shift in [0, 1, 63, u32::MAX] {
        let _ = mul_inv(Fx::MAX, umirope::FxInv { y: u32::MAX, shift, narrow: false });
        let v = umirope::Vec2::new(Fx::MIN, Fx::MAX);
        let _ = umirope::inv::scale_frac(v, Fx::MAX, umirope::FxInv { y: u32::MAX, shift, narrow: false });
    }
    // saturation instead of overflow
    let tiny = inv_lut::<256, 1, _>(Fx::EPSILON, &mut NoOps);
    assert_eq!(mul_inv(Fx::MAX, tiny), Fx::MAX);
    assert_eq!(mul_inv(Fx::MIN, tiny), Fx::MIN);
}

/// The source material's table: relative error ≤ 1/(2n) + table rounding
/// for `x ∈ [n − ½, n + ½)`, `n = round(x)`, inside the table.
#[test]
fn int_table_error_is_half_over_n() {
    let mut worst_rel_n = 0.0f64;
    for bits in (1i32 << 15)..(255i32 << 16) {
        let x = bits as f64 / 65536.0;
        let n = x.round();
        let q = mul_inv(Fx::ONE, inv_int::<256, _>(Fx::from_bits(bits), &mut NoOps)).to_bits() as f64 / 65536.0;
        let rel = (q * x - 1.0).abs();
        let bound = 1.0 / (2.0 * n) + 2.0 * x / 65536.0;
        assert!(rel <= bound, "x = {x}: {rel} > {bound}");
        worst_rel_n = worst_rel_n.max(rel * 2.0 * n);
    }
    assert!(worst_rel_n > 0.99, "the 1/(2n) bound is attained: {worst_rel_n}");
    assert_eq!(inv_int::<256, _>(Fx::ZERO, &mut NoOps).y, 0);
}

/// Max relative error of the folded table `recip_mantissa_folded::<N>`.
fn max_err_folded<const N: usize>(step: u32) -> f64 {
    let mut worst = 0.0f64;
    let mut m: u64 = 1 << 31;
    while m < (1u64 << 32) {
        let y = recip_mantissa_folded::<N, _>(m as u32, &mut NoOps);
        worst = worst.max(((y as f64) * (m as f64) / 2f64.powi(62) - 1.0).abs());
        m += u64::from(step);
    }
    worst
}

macro_rules! folded_bound_test {
    ($name:ident, $n:literal, $bound:expr) => {
        bound_sweep_test!(
            $name,
            concat!($n, " entries folded"),
            max_err_folded::<$n>(1 << 16).max(max_err_folded::<$n>((1 << 9) + 1)),
            $bound
        );
    };
}

folded_bound_test!(folded16, 16, 9.2e-4);
folded_bound_test!(folded64, 64, 6.02e-5);
folded_bound_test!(folded256, 256, 3.81e-6);
