//! The f64 reference as a backend: a scene's rope as a [`RefRope`], its
//! scenery as a [`RefScenery`] and a wrapping rope as a [`RefWrapRope`] —
//! the scene's values as written, no quantisation (run on
//! [`crate::scene::quantised`] to start from the 16.16 run's values).

use glam::DVec2;
use umirope_reference::{
    RefCollision, RefDrive, RefEnd, RefEvent, RefMetric, RefReel, RefRope, RefScenery, RefShape, RefSolve, RefWrapRope,
};

use super::Snapshot;
use crate::spec::{CollisionSpec, Effect, EndSpec, MetricKind, ReelSpec, Scene, ShapeSpec, SideSpec, SolveSpec};

fn dvec(v: [f64; 2]) -> DVec2 {
    DVec2::new(v[0], v[1])
}

fn ref_end(e: &EndSpec) -> RefEnd {
    if e.locked { RefEnd::locked(dvec(e.pos)) } else { RefEnd::free(dvec(e.pos)).with_velocity(dvec(e.vel)) }
}

/// The metric the exact reference uses for a rope's metric.
#[must_use]
pub fn ref_metric(m: MetricKind) -> RefMetric {
    match m {
        MetricKind::Magnitude | MetricKind::MagnitudeLut | MetricKind::MagnitudeFolded => RefMetric::Magnitude,
        MetricKind::Manhattan => RefMetric::Manhattan,
        MetricKind::Octagonal => RefMetric::Octagonal,
    }
}

/// Rope `i` of `scene` as an f64 reference rope, with the scene's values as
/// written (no quantisation, no range checks: validate the scene first).
///
/// # Panics
/// If `i` is not a rope index of `scene`.
#[must_use]
pub fn reference_rope(scene: &Scene, i: usize) -> RefRope {
    let spec = &scene.ropes[i];
    let on = |e| scene.effects.contains(&e);
    let mut rope = RefRope::new(ref_end(&spec.a), ref_end(&spec.b), spec.length, ref_metric(spec.metric));
    if on(Effect::Gravity) {
        rope.gravity = Some(dvec(scene.gravity));
    }
    if on(Effect::Friction) {
        rope.friction = Some(scene.friction);
    }
    if on(Effect::Solve) {
        rope.solve = Some(match spec.solve {
            SolveSpec::Rigid => RefSolve::Rigid,
            SolveSpec::Arc => RefSolve::Arc,
            SolveSpec::Fraction(f) => RefSolve::Fraction(f),
            SolveSpec::Spring { stiffness, damping } => RefSolve::Spring { stiffness, damping },
        });
    }
    if on(Effect::Substeps) {
        rope.substeps = scene.substeps.max(1);
    }
    if on(Effect::Reel) {
        // the same default as `variant::config`
        let r = spec.reel.unwrap_or(ReelSpec { rate: 0.0, min: 1.0, max: 32767.0 });
        rope.reel = Some(RefReel { rate: r.rate, min: r.min, max: r.max });
    }
    for &p in &spec.points {
        rope.push_back(dvec(p));
    }
    rope
}

/// A reference rope's state as a [`Snapshot`] (no raw bits).
#[must_use]
pub fn ref_snapshot(r: &RefRope) -> Snapshot {
    Snapshot {
        a: r.a.pos.to_array(),
        b: r.b.pos.to_array(),
        a_bits: None,
        b_bits: None,
        length: r.length,
        measured: r.measured_length(),
        length_bits: None,
        measured_bits: None,
        points: r.points.iter().map(|p| p.to_array()).collect(),
    }
}

/// The scene's shapes as the reference takes them.
#[must_use]
pub fn ref_shapes(scene: &Scene) -> Vec<RefShape> {
    scene
        .scenery
        .iter()
        .map(|s| match s {
            ShapeSpec::Box { min, max } => RefShape::Box { min: dvec(*min), max: dvec(*max) },
            ShapeSpec::Convex(p) => RefShape::Convex(p.iter().copied().map(dvec).collect()),
            ShapeSpec::Polyline { points, closed } => {
                RefShape::Polyline { points: points.iter().copied().map(dvec).collect(), closed: *closed }
            }
        })
        .collect()
}

/// The scene's scenery on the reference.
#[must_use]
pub fn ref_scenery(scene: &Scene) -> RefScenery {
    RefScenery::new(&ref_shapes(scene))
}

/// Rope `i` of `scene` on the wrapping reference: its end collision and
/// its carried end as the scene says.
///
/// # Panics
/// If `i` is not a rope index of `scene`.
#[must_use]
pub fn ref_wrap_rope(scene: &Scene, i: usize) -> RefWrapRope {
    let spec = &scene.ropes[i];
    let collision = spec.collision.map(|c| match c {
        CollisionSpec::Stop => RefCollision::Stop,
        CollisionSpec::Slide => RefCollision::Slide,
        CollisionSpec::Stick => RefCollision::Stick,
    });
    let drive = spec.drive.as_ref().filter(|d| !d.waypoints.is_empty()).map(|d| RefDrive {
        a_side: d.side == SideSpec::A,
        waypoints: d.waypoints.iter().copied().map(dvec).collect(),
        per: d.frames_per_leg.max(1),
        and_back: d.and_back,
    });
    RefWrapRope::new(reference_rope(scene, i), collision, drive)
}

/// Runs every rope of `scene` on the wrapping reference for `frames` frames;
/// returns each rope's events.
#[must_use]
pub fn run_events(scene: &Scene, frames: u32) -> Vec<Vec<RefEvent>> {
    let scenery = ref_scenery(scene);
    let mut ropes: Vec<RefWrapRope> = (0..scene.ropes.len()).map(|i| ref_wrap_rope(scene, i)).collect();
    for _ in 0..frames {
        for r in &mut ropes {
            r.step(&scenery);
        }
    }
    ropes.into_iter().map(|r| r.events).collect()
}
