//! Swing energy kept and the amplitude envelope of the standard pendulum
//! ([`Pendulum::STANDARD`]) run on the core, released at 30° and 60°.

use serde::{Deserialize, Serialize};
use umirope::{Fx, Lut, Magnitude, Metric, Recip, Solve};

use crate::backend;
use crate::measure::swing::{Pendulum, Swing};
use crate::num::SimReal;
use crate::spec::SolveSpec;

/// Swing energy kept after 10 periods.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct EnergyKept {
    /// Released at 30°.
    pub deg30: Option<f64>,
    /// Released at 60°.
    pub deg60: Option<f64>,
}

/// The amplitude envelope of one swing.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AmplitudeSeries {
    /// The solve mode.
    pub mode: String,
    /// Release angle (°).
    pub theta0_deg: f64,
    /// `[time in periods, amplitude in °]` at each turning point.
    pub points: Vec<[f64; 2]>,
}

/// The core's solve for a scene's (a value out of range: no swing).
fn core_solve<N: SimReal>(s: SolveSpec) -> Option<Solve<N>> {
    backend::solve::<N>(s, "solve").ok()
}

/// `substeps` as the core's log₂ field.
fn log2_substeps(substeps: u32) -> Option<u8> {
    (substeps > 1).then(|| u8::try_from(substeps.trailing_zeros()).unwrap_or(0))
}

/// The standard pendulum released at `theta0` (rad) on a core rope of
/// types `N, M, R` with `solve` and `substeps` steps a frame; no swing
/// where the core rejects the solve.
#[must_use]
pub fn core_swing<N: SimReal, M: Metric, R: Recip>(theta0: f64, solve: SolveSpec, substeps: u32) -> Swing {
    let Some(solve) = core_solve::<N>(solve) else { return Swing::default() };
    Pendulum::STANDARD.core::<N, M, R>(theta0, solve, log2_substeps(substeps))
}

/// The energy kept by `swing` (a release angle in rad to its swing) at 30°
/// and 60°.
pub fn energy(swing: impl Fn(f64) -> Swing) -> EnergyKept {
    EnergyKept { deg30: swing(30f64.to_radians()).energy, deg60: swing(60f64.to_radians()).energy }
}

/// The amplitude envelopes: Rigid, Arc, Rigid × 8 at 30° and 60°, 16.16.
#[must_use]
pub fn amplitude() -> Vec<AmplitudeSeries> {
    let mut out = Vec::new();
    for (mode, solve, sub) in
        [("Rigid", SolveSpec::Rigid, 1), ("Arc", SolveSpec::Arc, 1), ("Rigid ×8 substeps", SolveSpec::Rigid, 8)]
    {
        for deg in [30.0f64, 60.0] {
            let s = core_swing::<Fx, Magnitude, Lut<256, 1>>(deg.to_radians(), solve, sub);
            out.push(AmplitudeSeries { mode: mode.into(), theta0_deg: deg, points: s.envelope });
        }
    }
    out
}
