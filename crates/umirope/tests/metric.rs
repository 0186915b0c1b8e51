//! Each metric's documented error bound, checked exactly over every angle
//! at several magnitudes (the metrics are homogeneous, so angle is what
//! matters; magnitude adds only the rounding term).

use umirope::{Fx, Magnitude, MagnitudeLut, Manhattan, Metric, NoOps, Octagonal, Vec2};

/// `(min, max)` of `(metric − exact)/exact`, with the absolute `ulps`
/// rounding allowance removed, over a dense sweep of directions.
fn error_range<M: Metric>(ulps: f64) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::MAX, f64::MIN);
    for &r in &[3.0f64, 100.0, 1000.0, 16000.0] {
        for k in 0..=40_000 {
            let t = k as f64 / 40_000.0 * std::f64::consts::TAU;
            let x = (r * t.cos() * 65536.0).round() as i32;
            let y = (r * t.sin() * 65536.0).round() as i32;
            let v = Vec2::new(Fx::from_bits(x), Fx::from_bits(y));
            let exact = ((x as f64).powi(2) + (y as f64).powi(2)).sqrt();
            let got = M::length(v, &mut NoOps).to_bits() as f64;
            let err = got - exact;
            // remove the rounding allowance toward zero
            let err = if err > 0.0 { (err - ulps).max(0.0) } else { (err + ulps).min(0.0) };
            lo = lo.min(err / exact);
            hi = hi.max(err / exact);
        }
    }
    (lo, hi)
}

#[test]
fn magnitude_exact_is_within_half_ulp() {
    let (lo, hi) = error_range::<Magnitude>(0.5);
    assert_eq!((lo, hi), (0.0, 0.0));
}

#[test]
fn manhattan_is_at_most_sqrt2_minus_1_long() {
    let (lo, hi) = error_range::<Manhattan>(0.0);
    let bound = std::f64::consts::SQRT_2 - 1.0;
    println!("manhattan: {lo:e} .. {hi:e}");
    // never short (exact on the axes), at most √2 − 1 long, attained at 45°
    assert!(lo >= 0.0);
    assert!(hi <= bound + 1e-9 && hi >= bound - 1e-6, "{hi}");
}

#[test]
fn octagonal_is_within_its_documented_range() {
    let (lo, hi) = error_range::<Octagonal>(2.0);
    println!("octagonal: {lo:e} .. {hi:e}");
    assert!((-0.02984..=-0.02983).contains(&lo), "{lo}");
    assert!((0.00777..=0.00779).contains(&hi), "{hi}");
}

#[test]
fn magnitude_lut_256_1_is_within_its_bound() {
    let (lo, hi) = error_range::<MagnitudeLut<256, 1>>(1.0);
    println!("magnitude-lut 256+1: {lo:e} .. {hi:e}");
    assert!(lo >= -5.72e-6 && hi <= 5.72e-6);
}

/// Every metric is exact on the axes (up to its rounding).
#[test]
fn metrics_are_exact_on_axes() {
    for px in [0, 1, 7, 181, 16383] {
        let v = Vec2::new(Fx::from_int(px), Fx::ZERO);
        assert_eq!(Magnitude::length(v, &mut NoOps), Fx::from_int(px));
        assert_eq!(Manhattan::length(v, &mut NoOps), Fx::from_int(px));
        assert_eq!(Octagonal::length(v, &mut NoOps), Fx::from_int(px));
        let w = Vec2::new(Fx::ZERO, -Fx::from_int(px));
        assert_eq!(Manhattan::length(w, &mut NoOps), Fx::from_int(px));
    }
}

/// Saturation instead of overflow at the domain corners.
#[test]
fn metrics_saturate_at_the_corners() {
    let v = Vec2::new(Fx::MIN, Fx::MIN);
    assert_eq!(Magnitude::length(v, &mut NoOps), Fx::MAX);
    assert_eq!(Manhattan::length(v, &mut NoOps), Fx::MAX);
    assert_eq!(Octagonal::length(v, &mut NoOps), Fx::MAX);
    assert_eq!(MagnitudeLut::<256, 1>::length(v, &mut NoOps), Fx::MAX);
}
