//! Quantisation: a scene with its values rounded to what 16.16 holds.

use crate::num::quantise;
use crate::spec::{DriveSpec, EndSpec, ReelSpec, RopeSpec, Scene, ShapeSpec, SolveSpec};

/// `scene` with every simulation value rounded to the nearest 16.16 value
/// ([`quantise`]): what the 16.16 core actually runs. The f64 reference run
/// on this scene differs from the core by arithmetic alone, not by the
/// constants. The view (picture layout) is left as it is.
#[must_use]
pub fn quantised(scene: &Scene) -> Scene {
    let q2 = |v: [f64; 2]| [quantise(v[0]), quantise(v[1])];
    let end = |e: &EndSpec| EndSpec { pos: q2(e.pos), vel: q2(e.vel), locked: e.locked };
    let rope = |r: &RopeSpec| RopeSpec {
        name: r.name.clone(),
        a: end(&r.a),
        b: end(&r.b),
        length: quantise(r.length),
        points: r.points.iter().copied().map(q2).collect(),
        metric: r.metric,
        recip: r.recip,
        solve: match r.solve {
            SolveSpec::Rigid => SolveSpec::Rigid,
            SolveSpec::Arc => SolveSpec::Arc,
            SolveSpec::Fraction(f) => SolveSpec::Fraction(quantise(f)),
            SolveSpec::Spring { stiffness, damping } => {
                SolveSpec::Spring { stiffness: quantise(stiffness), damping: quantise(damping) }
            }
        },
        reel: r.reel.map(|r| ReelSpec { rate: quantise(r.rate), min: quantise(r.min), max: quantise(r.max) }),
        collision: r.collision,
        drive: r
            .drive
            .as_ref()
            .map(|d| DriveSpec { waypoints: d.waypoints.iter().copied().map(q2).collect(), ..d.clone() }),
    };
    let mut out = scene.clone();
    out.gravity = q2(scene.gravity);
    out.friction = quantise(scene.friction);
    for cue in &mut out.reel_program {
        cue.rate = quantise(cue.rate);
    }
    out.ropes = scene.ropes.iter().map(rope).collect();
    out.scenery = scene.scenery.iter().map(|sh| quantise_shape(sh, q2)).collect();
    out
}

/// `shape` with every vertex passed through `q` (the scene quantiser).
#[must_use]
pub fn quantise_shape(shape: &ShapeSpec, q: impl Fn([f64; 2]) -> [f64; 2]) -> ShapeSpec {
    match shape {
        ShapeSpec::Box { min, max } => ShapeSpec::Box { min: q(*min), max: q(*max) },
        ShapeSpec::Convex(p) => ShapeSpec::Convex(p.iter().copied().map(q).collect()),
        ShapeSpec::Polyline { points, closed } => {
            ShapeSpec::Polyline { points: points.iter().copied().map(q).collect(), closed: *closed }
        }
    }
}
