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

/// The documented bounds, in the closed forms derived in `metric.rs`.
const MANHATTAN_MAX: f64 = std::f64::consts::SQRT_2 - 1.0;
fn octagonal_min() -> f64 {
    4.0 / 17f64.sqrt() - 1.0
}
fn octagonal_max() -> f64 {
    65f64.sqrt() / 8.0 - 1.0
}

/// The relative error of a metric at `(x, y)` px, no rounding allowance
/// (the worst directions are chosen so that the shifts are exact).
fn error_at<M: Metric>(x: i32, y: i32) -> f64 {
    let v = Vec2::from_ints(x, y);
    let got = f64::from(M::length(v, &mut NoOps).to_bits()) / 65536.0;
    got / f64::from(x).hypot(f64::from(y)) - 1.0
}

#[test]
fn documented_cheap_metric_bounds_are_the_closed_forms() {
    // the figures in the docs, to the digits they give
    assert_eq!(format!("{:.3}", MANHATTAN_MAX * 100.0), "41.421");
    assert_eq!(format!("{:.4}", octagonal_min() * 100.0), "-2.9857");
    assert_eq!(format!("{:.4}", octagonal_max() * 100.0), "0.7782");
}

#[test]
fn manhattan_is_at_most_sqrt2_minus_1_long() {
    let (lo, hi) = error_range::<Manhattan>(0.0);
    println!("manhattan: {lo:e} .. {hi:e}");
    // never short (exact on the axes), never past √2 − 1 long
    assert!(lo >= 0.0);
    assert!(hi <= MANHATTAN_MAX + 1e-12, "{hi}");
    // attained exactly at 45°, and 0 on the axes
    for k in [1, 7, 1000, 11585] {
        assert!((error_at::<Manhattan>(k, k) - MANHATTAN_MAX).abs() < 1e-12);
        assert!((error_at::<Manhattan>(-k, k) - MANHATTAN_MAX).abs() < 1e-12);
        assert_eq!(error_at::<Manhattan>(k, 0), 0.0);
    }
}

/// The octagonal bound was once fitted to a sweep that missed the worst
/// angle (−2.984% documented, −2.9857% true, at y = x/4).
#[test]
fn octagonal_bound_is_attained_at_y_equals_x_over_4() {
    // the worst directions, where M/8 and m/2 are exact in 16.16
    for k in [8, 64, 1000, 4000] {
        for (sx, sy) in [(1, 1), (-1, 1), (1, -1), (-1, -1)] {
            let lo = error_at::<Octagonal>(sx * 4 * k, sy * k);
            assert!((lo - octagonal_min()).abs() < 1e-12, "{lo}");
            let lo = error_at::<Octagonal>(sx * k, sy * 4 * k);
            assert!((lo - octagonal_min()).abs() < 1e-12, "{lo}");
            let hi = error_at::<Octagonal>(sx * 7 * k / 2, sy * 4 * k / 2);
            assert!((hi - octagonal_max()).abs() < 1e-12, "{hi}");
        }
    }
}

#[test]
fn octagonal_is_within_its_documented_range() {
    let (lo, hi) = error_range::<Octagonal>(2.0);
    println!("octagonal: {lo:e} .. {hi:e}");
    // never past the closed-form bounds (the sweep need not hit them)
    assert!(lo >= octagonal_min() - 1e-12, "{lo}");
    assert!(hi <= octagonal_max() + 1e-12, "{hi}");
    // (that they are attained, so not loose, is checked at the worst
    // directions themselves: a sweep can step over them)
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
