//! Swing measurement: a pendulum's period, amplitude envelope and the energy
//! it keeps — one measuring function for the report and the tests.
//!
//! The pendulum: pivot (end A) locked at the origin, length `L`, gravity
//! `g` straight down (+y), friction off, released from rest at `θ₀`.
//! Energy is read off the amplitude of the last period, `E ∝ 1 − cos θ`,
//! which needs no velocity estimate; the period from interpolated zero
//! crossings of the free end's `x`.

use glam::DVec2;
use umirope::{Config, End, Metric, Recip, Rope, Solve, Vec2};
use umirope_reference::{RefEnd, RefMetric, RefRope, RefSolve};

use crate::backend::Snapshot;
use crate::num::SimReal;

/// The pendulum period at amplitude `θ₀` (series to `θ₀⁴`), frames:
/// `T = 2π√(L/g) · (1 + θ₀²/16 + 11θ₀⁴/3072)`.
#[must_use]
pub fn pendulum_period(length: f64, gravity: f64, theta0: f64) -> f64 {
    2.0 * std::f64::consts::PI
        * (length / gravity).sqrt()
        * (1.0 + theta0.powi(2) / 16.0 + 11.0 * theta0.powi(4) / 3072.0)
}

/// The times (fractional frames) at which `x` changes sign, linearly
/// interpolated between samples one frame apart.
#[must_use]
pub fn zero_crossings(x: impl IntoIterator<Item = f64>) -> Vec<f64> {
    let mut out = Vec::new();
    let mut prev: Option<f64> = None;
    for (f, q) in x.into_iter().enumerate() {
        if let Some(p) = prev
            && (p < 0.0) != (q < 0.0)
        {
            out.push(f as f64 - 1.0 + p / (p - q));
        }
        prev = Some(q);
    }
    out
}

/// The mean period of rope `rope`'s swing (`x_B − x_A`) over its first
/// `n` periods of a run ([`crate::sim::run`]'s states), or `None` if it
/// swung fewer.
#[must_use]
pub fn mean_period(states: &[Vec<Snapshot>], rope: usize, n: usize) -> Option<f64> {
    let c = zero_crossings(states.iter().map(|s| s[rope].b[0] - s[rope].a[0]));
    (n > 0 && c.len() > 2 * n).then(|| (c[2 * n] - c[0]) / n as f64)
}

/// A pendulum to measure: `L` px, `g` px/frame², released at rest.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pendulum {
    /// Length, px.
    pub length: f64,
    /// Gravity, px/frame², +y.
    pub gravity: f64,
    /// Periods to run.
    pub periods: f64,
}

/// What a swing measured.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Swing {
    /// Energy kept over the run, `(1 − cos θ_last)/(1 − cos θ₀)`, `θ_last`
    /// the largest angle in the last period; `None` if it did not swing.
    pub energy: Option<f64>,
    /// The mean period over the run divided by [`pendulum_period`]; `None`
    /// with fewer than two zero crossings.
    pub period_ratio: Option<f64>,
    /// `[periods, degrees]` at each turning point, from `[0, θ₀]`.
    pub envelope: Vec<[f64; 2]>,
}

impl Pendulum {
    /// The report's and the energy tests' pendulum: L = 100 px,
    /// g = 0.25 px/frame², 10 periods.
    pub const STANDARD: Self = Self { length: 100.0, gravity: 0.25, periods: 10.0 };

    /// Where the free end starts at `θ₀`, relative to the pivot.
    #[must_use]
    pub fn start(&self, theta0: f64) -> DVec2 {
        DVec2::new(self.length * theta0.sin(), self.length * theta0.cos())
    }

    /// Runs `periods` periods of `step` (one frame; returns the free end
    /// relative to the pivot) and measures the swing.
    pub fn measure(&self, theta0: f64, mut step: impl FnMut() -> DVec2) -> Swing {
        let t = pendulum_period(self.length, self.gravity, theta0);
        let frames = (t * self.periods).ceil() as usize;
        let angle = |p: DVec2| p.x.atan2(p.y);
        let mut last_amp = 0.0f64;
        let mut xs = Vec::with_capacity(frames);
        let mut envelope = vec![[0.0, theta0.to_degrees()]];
        let first = step();
        xs.push(first.x);
        let (mut prev_th, mut prev_dth) = (angle(first), 0.0f64);
        for f in 1..frames {
            let p = step();
            xs.push(p.x);
            let th = angle(p);
            if f as f64 > frames as f64 - t {
                last_amp = last_amp.max(th.abs());
            }
            let dth = th - prev_th;
            if dth * prev_dth < 0.0 {
                envelope.push([(f - 1) as f64 / t, prev_th.abs().to_degrees()]);
            }
            if dth != 0.0 {
                prev_dth = dth;
            }
            prev_th = th;
        }
        let c = zero_crossings(xs);
        let period_ratio = (c.len() >= 2).then(|| (c[c.len() - 1] - c[0]) / (c.len() - 1) as f64 * 2.0 / t);
        let energy = (c.len() >= 2 && last_amp.is_finite()).then(|| (1.0 - last_amp.cos()) / (1.0 - theta0.cos()));
        Swing { energy, period_ratio, envelope }
    }

    /// The swing of the f64 reference with `solve` and `substeps` steps a frame.
    #[must_use]
    pub fn reference(&self, theta0: f64, solve: RefSolve, substeps: u32) -> Swing {
        let mut r = RefRope::new(
            RefEnd::locked(DVec2::ZERO),
            RefEnd::free(self.start(theta0)),
            self.length,
            RefMetric::Magnitude,
        )
        .with_solve(solve)
        .with_gravity(DVec2::new(0.0, self.gravity));
        r.substeps = substeps;
        self.measure(theta0, || {
            r.step();
            r.b.pos
        })
    }

    /// The swing of the core rope `Rope<N, M, R>` with `solve` and
    /// `2^substeps_log2` steps a frame (`None`: one); an empty [`Swing`] if
    /// the values do not fit `N`.
    #[must_use]
    pub fn core<N: SimReal, M: Metric, R: Recip>(
        &self,
        theta0: f64,
        solve: Solve<N>,
        substeps_log2: Option<u8>,
    ) -> Swing {
        let p = self.start(theta0);
        let (Some(zero), Some(g), Some(l), Some(x), Some(y)) =
            (N::from_f64(0.0), N::from_f64(self.gravity), N::from_f64(self.length), N::from_f64(p.x), N::from_f64(p.y))
        else {
            return Swing::default();
        };
        let mut cfg = Config::default().with_solve(solve).with_gravity(Vec2::new(zero, g));
        cfg.substeps_log2 = substeps_log2;
        let Ok(mut r) = Rope::<N, M, R, 4>::new(End::locked(Vec2::new(zero, zero)), End::free(Vec2::new(x, y)), l, cfg)
        else {
            return Swing::default();
        };
        self.measure(theta0, || {
            r.step();
            DVec2::new(r.b().pos.x.to_f64(), r.b().pos.y.to_f64())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zero_crossings_interpolate_between_frames() {
        assert_eq!(zero_crossings([1.0, -1.0, -3.0, 1.0]), vec![0.5, 2.75]);
        assert!(zero_crossings([1.0, 2.0]).is_empty());
    }

    #[test]
    fn an_exact_cosine_swing_measures_its_own_period_and_all_its_energy() {
        // x = L sin(θ₀ cos(2πt/T)): a swing whose period is T exactly
        let p = Pendulum::STANDARD;
        let th0 = 0.3;
        let t = pendulum_period(p.length, p.gravity, th0);
        let mut f = 0.0;
        let s = p.measure(th0, || {
            let th = th0 * (2.0 * std::f64::consts::PI * f / t).cos();
            f += 1.0;
            DVec2::new(p.length * th.sin(), p.length * th.cos())
        });
        assert!((s.period_ratio.unwrap() - 1.0).abs() < 1e-4, "{s:?}");
        assert!((s.energy.unwrap() - 1.0).abs() < 1e-3, "{s:?}");
    }
}
