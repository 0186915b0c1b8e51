//! Swings that keep their energy: each solve mode's energy after 10
//! periods and its period, for the f64 reference, the core in f64 and the
//! core in 16.16, each with the bound that mode meets written here.
//!
//! The pendulum ([`Pendulum::STANDARD`]): pivot (end A) locked at the
//! origin, L = 100 px, g = 0.25 px/frame², friction off, released from rest
//! at θ₀, measured by the harness's one swing measurement (as the report's
//! energy column is).

use umirope::{Fx, Lut, Magnitude, MagnitudeLut, Metric, Recip, Solve};
use umirope_harness::measure::swing::{self as swing, Pendulum};
use umirope_harness::num::{F64, SimReal};
use umirope_reference::RefSolve;

/// What a run measured (the harness's measurement, unwrapped: every run
/// here swings).
#[derive(Debug)]
struct Swing {
    /// Energy kept after 10 periods: `(1 − cos θ_last)/(1 − cos θ₀)`.
    energy: f64,
    /// Mean period over the run divided by the formula's.
    period_ratio: f64,
}

fn swung(s: swing::Swing) -> Swing {
    Swing { energy: s.energy.expect("it swings"), period_ratio: s.period_ratio.expect("it swings") }
}

fn reference(theta0: f64, solve: RefSolve, substeps: u32) -> Swing {
    swung(Pendulum::STANDARD.reference(theta0, solve, substeps))
}

fn core<N: SimReal, M: Metric, R: Recip>(theta0: f64, solve: Solve<N>, substeps: Option<u8>) -> Swing {
    swung(Pendulum::STANDARD.core::<N, M, R>(theta0, solve, substeps))
}

fn deg(d: f64) -> f64 {
    d.to_radians()
}

/// The source material's rigid solve bleeds the swing: a tenth of the
/// energy or less is left after 10 periods, in f64 as in 16.16 (the
/// problem, measured, kept as a regression bound).
#[test]
fn rigid_solve_bleeds_swing_energy() {
    for th in [deg(30.0), deg(60.0)] {
        let r = reference(th, RefSolve::Rigid, 1);
        let f = core::<F64, Magnitude, Lut<256, 1>>(th, Solve::Rigid, None);
        let x = core::<Fx, Magnitude, Lut<256, 1>>(th, Solve::Rigid, None);
        println!("rigid θ₀ = {:.0}°: reference {r:?}, f64 {f:?}, 16.16 {x:?}", th.to_degrees());
        for s in [&r, &f, &x] {
            assert!(s.energy < 0.10, "{s:?}");
        }
    }
}

/// Eight substeps cut the rigid loss but do not remove it (measured: 65%
/// of the energy left at 30°, 57% at 60°), and the period runs short by
/// 0.35% at 30° and 1.9% at 60°.
#[test]
fn rigid_solve_with_eight_substeps() {
    for (th, min, period_tol) in [(deg(30.0), 0.60, 0.005), (deg(60.0), 0.55, 0.02)] {
        let r = reference(th, RefSolve::Rigid, 8);
        let x = core::<Fx, Magnitude, Lut<256, 1>>(th, Solve::Rigid, Some(3));
        println!("rigid ×8 θ₀ = {:.0}°: reference {r:?}, 16.16 {x:?}", th.to_degrees());
        for s in [&r, &x] {
            assert!(s.energy > min && s.energy < 1.0, "{s:?}");
            assert!((s.period_ratio - 1.0).abs() < period_tol, "{s:?}");
        }
    }
}

/// The arc solve keeps ≥ 95% of the energy at 30° and ≥ 90% at 60° over
/// 10 periods, its period within 0.5% of the exact one, in f64 and 16.16.
#[test]
fn arc_solve_keeps_swing_energy() {
    for (th, min) in [(deg(30.0), 0.95), (deg(60.0), 0.90)] {
        let runs = [
            ("reference", reference(th, RefSolve::Arc, 1)),
            ("f64", core::<F64, Magnitude, Lut<256, 1>>(th, Solve::Arc, None)),
            ("16.16 exact + lut256+1", core::<Fx, Magnitude, Lut<256, 1>>(th, Solve::Arc, None)),
            ("16.16 rsqrt256+1", core::<Fx, MagnitudeLut<256, 1>, Lut<256, 1>>(th, Solve::Arc, None)),
        ];
        for (name, s) in &runs {
            println!("arc θ₀ = {:.0}° {name}: {s:?}", th.to_degrees());
            assert!(s.energy >= min, "{name}: {s:?}");
            // and never gains more than rounding
            assert!(s.energy <= 1.01, "{name}: {s:?}");
            assert!((s.period_ratio - 1.0).abs() <= 0.005, "{name}: {s:?}");
        }
    }
}

/// A spring with zero damping never gains energy (≤ 1% growth over 10
/// periods).
#[test]
fn undamped_spring_never_gains_energy() {
    let th = deg(30.0);
    let r = reference(th, RefSolve::Spring { stiffness: 0.5, damping: 0.0 }, 1);
    let x = core::<Fx, Magnitude, Lut<256, 1>>(th, Solve::Spring { stiffness: Fx::HALF, damping: Fx::ZERO }, None);
    println!("spring θ₀ = 30°: reference {r:?}, 16.16 {x:?}");
    for s in [&r, &x] {
        assert!(s.energy <= 1.01, "{s:?}");
    }
}
