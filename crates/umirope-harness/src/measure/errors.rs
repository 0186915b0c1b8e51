//! Scene errors: the maximum end-position error (px) of a scene's core
//! ropes against the exact Euclidean f64 reference, with the scene's exact
//! constants and with them quantised to 16.16.

use serde::{Deserialize, Serialize};
use umirope::{Metric, Recip};

use crate::backend::{SimRope, Snapshot, build_rope};
use crate::num::SimReal;
use crate::scene;
use crate::sim::{RefSim, apply_reel_program};
use crate::spec::{Effect, MetricKind, ReelSchedule, Scene, SolveSpec};

/// One scene's end-position errors.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SceneErrors {
    /// The scene file's name.
    pub scene: String,
    /// Max end-position error (px) against the reference with exact constants.
    pub pos_max_exact_px: Option<f64>,
    /// The same against the reference with the constants quantised to 16.16.
    pub pos_max_quantised_px: Option<f64>,
}

/// The scenes of `scenes` an error is measured on: those that do not
/// wrap (the f64 reference knows no scenery, so an error against it would
/// measure the wrapping, not the arithmetic).
#[must_use]
pub fn comparable(scenes: Vec<(String, Scene)>) -> Vec<(String, Scene)> {
    scenes.into_iter().filter(|(_, s)| !s.effects.contains(&Effect::Wrap)).collect()
}

/// `s` with every rope's solve replaced and `substeps` steps a frame.
#[must_use]
pub fn with_solve(s: &Scene, solve: SolveSpec, substeps: u32) -> Scene {
    let mut s = s.clone();
    for r in &mut s.ropes {
        r.solve = solve;
    }
    s.effects.retain(|e| *e != Effect::Substeps);
    if substeps > 1 {
        s.effects.push(Effect::Substeps);
    }
    s.substeps = substeps;
    s
}

/// The larger distance (px) between the free ends of `c` and `r`; NaN if
/// either is NaN.
fn end_error(spec_a_locked: bool, spec_b_locked: bool, c: &Snapshot, r: &Snapshot) -> f64 {
    let d = |p: [f64; 2], q: [f64; 2]| (p[0] - q[0]).hypot(p[1] - q[1]);
    let mut e: f64 = 0.0;
    for (locked, p, q) in [(spec_a_locked, c.a, r.a), (spec_b_locked, c.b, r.b)] {
        if !locked {
            let x = d(p, q);
            // NaN (a blown-up run) stays visible
            e = if x.is_nan() { f64::NAN } else { e.max(x) };
        }
    }
    e
}

/// Max end-position error of every rope of `scene` run as core ropes of
/// exactly the types `N, M, R` (the scene's own metric and reciprocal
/// choice are ignored, as in the benches), against `reference` (exact
/// Euclidean) and its quantised copy, over `frames` frames. Frames run as
/// [`crate::sim::Sim::step`] runs them: the reel cues, then each rope's
/// step. `None` where the core rejects the scene.
#[must_use]
pub fn scene_errors<N: SimReal, M: Metric, R: Recip>(
    scene: &Scene,
    reference: &Scene,
    frames: u32,
) -> (Option<f64>, Option<f64>) {
    let q = scene::quantised(reference);
    let ropes: Result<Vec<Box<dyn SimRope>>, _> = (0..scene.ropes.len())
        .map(|i| build_rope::<N, M, R>(scene, i).map(|r| Box::new(r) as Box<dyn SimRope>))
        .collect();
    let Ok(mut ropes) = ropes else { return (None, None) };
    let (mut exact, mut quant) = (RefSim::new(reference), RefSim::new(&q));
    let reel = ReelSchedule::new(scene);
    let (mut e, mut eq) = (0.0f64, 0.0f64);
    let worse = |m: f64, x: f64| if m.is_nan() || x.is_nan() { f64::NAN } else { m.max(x) };
    for f in 0..=frames {
        if f > 0 {
            if apply_reel_program(scene, &reel, f - 1, &mut ropes).is_err() {
                return (None, None);
            }
            for r in &mut ropes {
                r.step();
            }
            exact.step();
            quant.step();
        }
        let (x, y) = (exact.snapshots(), quant.snapshots());
        for (i, spec) in scene.ropes.iter().enumerate() {
            let c = ropes[i].snapshot();
            e = worse(e, end_error(spec.a.locked, spec.b.locked, &c, &x[i]));
            eq = worse(eq, end_error(spec.a.locked, spec.b.locked, &c, &y[i]));
        }
    }
    (Some(e), Some(eq))
}

/// Errors on every scene of `scenes` for core ropes of types `N, M, R`,
/// over at most `max_frames` frames each; `make` turns a scene into the
/// one both sides run (before the reference is made Euclidean).
pub fn errors_on<N: SimReal, M: Metric, R: Recip>(
    scenes: &[(String, Scene)],
    max_frames: Option<u32>,
    make: impl Fn(&Scene) -> Scene,
) -> Vec<SceneErrors> {
    scenes
        .iter()
        .map(|(name, s)| {
            let s = make(s);
            let frames = max_frames.map_or(s.frames, |m| m.min(s.frames));
            let (e, q) = scene_errors::<N, M, R>(&s, &euclidean(&s), frames);
            SceneErrors { scene: name.clone(), pos_max_exact_px: e, pos_max_quantised_px: q }
        })
        .collect()
}

/// The Euclidean reference of a scene: every rope measured exactly.
#[must_use]
pub fn euclidean(s: &Scene) -> Scene {
    let mut s = s.clone();
    for r in &mut s.ropes {
        r.metric = MetricKind::Magnitude;
    }
    s
}
