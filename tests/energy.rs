//! Swings that keep their energy: each solve mode's energy after 10
//! periods and its period, for the f64 reference, the core in f64 and the
//! core in 16.16, each with the bound that mode meets written here.
//!
//! The pendulum: pivot (end A) locked at the origin, L = 100 px,
//! g = 0.25 px/frame², friction off, released from rest at θ₀. Energy is
//! read off the amplitude of the last period, `E ∝ 1 − cos θ`, which needs
//! no velocity estimate; the period from zero crossings over 10 periods.

use glam::DVec2;
use umirope::{Config, End, Fx, Lut, Magnitude, MagnitudeLut, Metric, Recip, Rope, Solve, Vec2};
use umirope_harness::num::{F64, SimReal};
use umirope_harness::reference::{RefEnd, RefMetric, RefRope, RefSolve};

const L: f64 = 100.0;
const G: f64 = 0.25;

/// The pendulum period at amplitude θ₀ (series to θ₀⁴).
fn period(theta0: f64) -> f64 {
    2.0 * std::f64::consts::PI * (L / G).sqrt() * (1.0 + theta0.powi(2) / 16.0 + 11.0 * theta0.powi(4) / 3072.0)
}

/// What a run measured.
#[derive(Debug)]
struct Swing {
    /// Energy kept after 10 periods: `(1 − cos θ_last)/(1 − cos θ₀)`.
    energy: f64,
    /// Mean period over the run divided by [`period`].
    period_ratio: f64,
}

/// Runs 10 periods of `step`, which advances one frame and returns the
/// free end's position relative to the pivot.
fn measure(theta0: f64, mut step: impl FnMut() -> DVec2) -> Swing {
    let t = period(theta0);
    let frames = (t * 10.0).ceil() as usize;
    let mut last_amp = 0.0f64;
    let mut crossings = Vec::new();
    let mut prev = step();
    for f in 1..frames {
        let p = step();
        if f as f64 > frames as f64 - t {
            last_amp = last_amp.max(p.x.atan2(p.y).abs());
        }
        if (prev.x < 0.0) != (p.x < 0.0) {
            // interpolated crossing time
            crossings.push(f as f64 - 1.0 + prev.x / (prev.x - p.x));
        }
        prev = p;
    }
    let half_periods = (crossings.len() - 1) as f64;
    let mean = (crossings[crossings.len() - 1] - crossings[0]) / half_periods * 2.0;
    Swing { energy: (1.0 - last_amp.cos()) / (1.0 - theta0.cos()), period_ratio: mean / t }
}

fn start(theta0: f64) -> DVec2 {
    DVec2::new(L * theta0.sin(), L * theta0.cos())
}

fn reference(theta0: f64, solve: RefSolve, substeps: u32) -> Swing {
    let mut r = RefRope::new(RefEnd::locked(DVec2::ZERO), RefEnd::free(start(theta0)), L, RefMetric::Magnitude)
        .with_solve(solve)
        .with_gravity(DVec2::new(0.0, G));
    r.substeps = substeps;
    measure(theta0, || {
        r.step();
        r.b.pos
    })
}

fn core<N: SimReal, M: Metric, R: Recip>(theta0: f64, solve: Solve<N>, substeps: Option<u8>) -> Swing {
    let n = |x: f64| N::from_f64(x).expect("in range");
    let p = start(theta0);
    let mut cfg = Config::default().with_solve(solve).with_gravity(Vec2::new(n(0.0), n(G)));
    cfg.substeps_log2 = substeps;
    let mut r = Rope::<N, M, R, 4>::new(
        End::locked(Vec2::new(n(0.0), n(0.0))),
        End::free(Vec2::new(n(p.x), n(p.y))),
        n(L),
        cfg,
    )
    .expect("valid");
    measure(theta0, || {
        r.step();
        DVec2::new(r.b().pos.x.to_f64(), r.b().pos.y.to_f64())
    })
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
