//! What the bound tests of `tests/recip.rs` and `tests/rsqrt.rs` share:
//! a sweep's worst relative error held to its documented bound, exactly.

/// A test `$name` that the worst relative error a sweep measured,
/// `$worst`, is within the documented `$bound`, and no more than a fifth
/// below it (the documented figure is the measured one, not a loose
/// cover). `$what` names the approximation in the printed line.
macro_rules! bound_sweep_test {
    ($name:ident, $what:expr, $worst:expr, $bound:expr) => {
        #[test]
        fn $name() {
            let worst: f64 = $worst;
            let bound: f64 = $bound;
            println!("{}: max relative error {worst:.3e}", $what);
            assert!(worst <= bound, "{worst:e} > documented {bound:e}");
            assert!(worst >= bound * 0.8, "{worst:e} is well below documented {bound:e}: tighten the doc");
        }
    };
}
