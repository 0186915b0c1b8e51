//! `Fx` to and from floats (feature `float`): exact one way, rounded to
//! nearest the other, refused outside the range by name.
#![cfg(feature = "float")]

use proptest::prelude::*;
use umirope::{Error, Fx, fx};

#[test]
fn every_fx_is_an_f64_and_comes_back() {
    for bits in [i32::MIN, i32::MIN + 1, -65536, -1, 0, 1, 32768, 65536, i32::MAX] {
        let x = Fx::from_bits(bits);
        assert_eq!(x.to_f64(), f64::from(bits) / 65536.0);
        assert_eq!(Fx::checked_from_f64(x.to_f64()), Some(x));
        assert_eq!(f64::from(x), x.to_f64());
    }
}

#[test]
fn halves_of_an_ulp_round_away_from_zero_and_less_rounds_down() {
    let ulp = 1.0 / 65536.0;
    assert_eq!(Fx::checked_from_f64(0.5 * ulp), Some(Fx::EPSILON));
    assert_eq!(Fx::checked_from_f64(-0.5 * ulp), Some(Fx::from_bits(-1)));
    assert_eq!(Fx::checked_from_f64(0.499_999 * ulp), Some(Fx::ZERO));
    assert_eq!(Fx::checked_from_f64(1.5 + 0.75 * ulp), Some(Fx::from_bits(0x18001)));
    assert_eq!(Fx::checked_from_f64(-1.5 - 0.25 * ulp), Some(fx!(-1.5)));
}

#[test]
fn out_of_range_and_nan_are_refused_by_name() {
    let max = f64::from(i32::MAX) / 65536.0;
    assert_eq!(Fx::checked_from_f64(max), Some(Fx::MAX));
    assert_eq!(Fx::checked_from_f64(32768.0), None, "rounds to 2³¹ raw");
    assert_eq!(Fx::checked_from_f64(-32768.0), Some(Fx::MIN));
    assert_eq!(Fx::checked_from_f64(-32768.0 - 0.5 / 65536.0), None, "rounds below MIN");
    assert_eq!(Fx::checked_from_f64(-32768.0 - 0.49 / 65536.0), Some(Fx::MIN));
    for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e300] {
        assert_eq!(Fx::checked_from_f64(x), None, "{x}");
    }
    let e = Fx::try_from(f64::NAN).unwrap_err();
    assert!(matches!(e, Error::OutOfRange { field: "value", .. }), "{e}");
    assert!(e.to_string().contains("[-32768, 32768)"), "{e}");
    assert!(Fx::try_from(f32::INFINITY).is_err());
    assert_eq!(Fx::try_from(2.25f32), Ok(fx!(2.25)));
}

#[test]
fn the_top_64_ulps_round_to_32768_in_f32_and_are_refused_back() {
    // an f32 just below 2¹⁵ px has an ulp of 2⁻⁹ px (128 raw): the last 64
    // raw values are nearer 32768 (or tie to its even mantissa)
    for bits in (i32::MAX - 63)..=i32::MAX {
        assert_eq!(Fx::from_bits(bits).to_f32(), 32768.0);
    }
    assert_eq!(Fx::checked_from_f32(32768.0), None);
    assert_eq!(Fx::from_bits(i32::MAX - 64).to_f32(), 32768.0 - 1.0 / 512.0);
}

#[test]
fn to_f32_is_the_nearest_f32() {
    // 256 px + 1 ulp needs 25 significant bits: an f32 rounds it to 256
    assert_eq!(Fx::from_bits((256 << 16) + 1).to_f32(), 256.0);
    assert_eq!(fx!(-3.75).to_f32(), -3.75);
    assert_eq!(f32::from(fx!(0.5)), 0.5);
}

proptest! {
    /// Rounding to nearest: the result is within half an ulp of `x`, and
    /// no other 16.16 value is nearer.
    #[test]
    fn from_f64_is_the_nearest_fx(x in -32767.9f64..32767.9) {
        let f = Fx::checked_from_f64(x).expect("in range");
        let err = (f.to_f64() - x).abs();
        prop_assert!(err <= 0.5 / 65536.0, "{x} -> {f:?}");
        for n in [f.to_bits() - 1, f.to_bits() + 1] {
            prop_assert!((Fx::from_bits(n).to_f64() - x).abs() >= err);
        }
    }

    #[test]
    fn to_f64_round_trips(bits in any::<i32>()) {
        let x = Fx::from_bits(bits);
        prop_assert_eq!(Fx::checked_from_f64(x.to_f64()), Some(x));
        // through f32: within f32's relative rounding, or (the top 64 ulps)
        // rounded up to 32768 px, which is out of range
        match Fx::checked_from_f32(x.to_f32()) {
            Some(y) => prop_assert!((y.to_f64() - x.to_f64()).abs() <= x.to_f64().abs() * f64::from(f32::EPSILON)),
            None => prop_assert!(x.to_f32() == 32768.0 && bits > i32::MAX - 64, "{bits}"),
        }
    }
}
