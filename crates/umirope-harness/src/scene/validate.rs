//! Range checks: every value of a scene against what the core accepts.

use std::sync::Arc;

use super::{MAX_FRAMES, MAX_PICTURE};
use crate::backend::wrapping;
use crate::error::BuildError;
use crate::num::F64;
use crate::spec::{Scene, ShapeSpec};
use crate::variant;

/// The most ropes a scene may have.
pub const MAX_ROPES: usize = 256;
/// The most shapes of scenery.
pub const MAX_SHAPES: usize = 16_384;
/// The most vertices of all the scenery's shapes together.
pub const MAX_VERTICES: usize = 65_536;
/// The most cues of the reel program.
pub const MAX_CUES: usize = 65_536;
/// The most waypoints of one drive.
pub const MAX_WAYPOINTS: usize = 4_096;

/// Checks the counts a scene may hold (so that a level loads in well under
/// a second, and a hostile file cannot ask for unbounded work).
fn validate_counts(scene: &Scene) -> Result<(), BuildError> {
    let over = |field: String, max: usize, got: usize| {
        Err(BuildError { field, allowed: format!("at most {max} (the scene has {got})") })
    };
    if scene.ropes.len() > MAX_ROPES {
        return over("ropes".into(), MAX_ROPES, scene.ropes.len());
    }
    if scene.scenery.len() > MAX_SHAPES {
        return over("scenery".into(), MAX_SHAPES, scene.scenery.len());
    }
    let vertices: usize = scene
        .scenery
        .iter()
        .map(|s| match s {
            ShapeSpec::Box { .. } => 4,
            ShapeSpec::Convex(p) => p.len(),
            ShapeSpec::Polyline { points, .. } => points.len(),
        })
        .sum();
    if vertices > MAX_VERTICES {
        return over("scenery (vertices of all shapes)".into(), MAX_VERTICES, vertices);
    }
    if scene.reel_program.len() > MAX_CUES {
        return over("reel_program".into(), MAX_CUES, scene.reel_program.len());
    }
    for (i, r) in scene.ropes.iter().enumerate() {
        if let Some(d) = &r.drive
            && d.waypoints.len() > MAX_WAYPOINTS
        {
            return over(format!("ropes[{i}].drive.waypoints"), MAX_WAYPOINTS, d.waypoints.len());
        }
    }
    Ok(())
}

/// Checks every value of `scene` against what the core accepts, as both
/// 16.16 and f64, and the scene-level limits (frames, reel program, view).
///
/// # Errors
/// A [`BuildError`] naming the first field out of range.
pub fn validate(scene: &Scene) -> Result<(), BuildError> {
    let bad = |field: &str, allowed: &str| BuildError { field: field.into(), allowed: allowed.into() };
    if !(1..=MAX_FRAMES).contains(&scene.frames) {
        return Err(bad("frames", &format!("[1, {MAX_FRAMES}]")));
    }
    if scene.ropes.is_empty() {
        return Err(bad("ropes", "at least one rope"));
    }
    validate_counts(scene)?;
    // the scenery and the carried ends, whether or not the scene wraps; the
    // scenery is built once, for both number systems
    let scenery = Arc::new(wrapping::scenery(scene)?);
    wrapping::validate_drives(scene)?;
    wrapping::validate_start(scene, &scenery)?;
    let shared = wrapping::wraps(scene).then_some(&scenery);
    let build = |fixed: bool| {
        (0..scene.ropes.len())
            .map(|i| {
                if fixed {
                    variant::build_with::<umirope::Fx>(scene, i, shared)
                } else {
                    variant::build_with::<F64>(scene, i, shared)
                }
            })
            .collect::<Result<Vec<_>, _>>()
    };
    let mut fixed = build(true)?;
    let mut float = build(false)?;
    let n = scene.ropes.len();
    for (k, cue) in scene.reel_program.iter().enumerate() {
        let targets = match cue.rope {
            Some(i) if i < n => i..i + 1,
            Some(_) => {
                return Err(bad(&format!("reel_program[{k}].rope"), &format!("a rope index 0..={}", n - 1)));
            }
            None => 0..n,
        };
        for i in targets {
            for rope in [&mut fixed[i], &mut float[i]] {
                rope.set_reel_rate(cue.rate)
                    .map_err(|e| BuildError { field: format!("reel_program[{k}].rate"), allowed: e.allowed })?;
            }
        }
    }
    validate_view(scene)
}

fn validate_view(scene: &Scene) -> Result<(), BuildError> {
    let v = &scene.view;
    let bad = |field: &str, allowed: String| Err(BuildError { field: format!("view.{field}"), allowed });
    let side = format!("[16, {MAX_PICTURE}] px");
    if !(16..=MAX_PICTURE).contains(&v.width) {
        return bad("width", side);
    }
    if !(16..=MAX_PICTURE).contains(&v.height) {
        return bad("height", side);
    }
    if v.columns > 64 {
        return bad("columns", "[0, 64] (0: all ropes in one cell)".into());
    }
    for (k, x) in v.origin.iter().enumerate() {
        if !x.is_finite() || x.abs() > 32768.0 {
            return bad(&format!("origin[{k}]"), "[-32768, 32768] px".into());
        }
    }
    for (k, x) in v.extent.iter().enumerate() {
        if !(x.is_finite() && *x > 0.0 && *x <= 65536.0) {
            return bad(&format!("extent[{k}]"), "(0, 65536] px".into());
        }
    }
    Ok(())
}
