//! Range checks: every value of a scene against what the core accepts.

use std::sync::Arc;

use super::{MAX_FRAMES, MAX_PICTURE};
use crate::backend::wrapping;
use crate::error::BuildError;
use crate::num::F64;
pub use crate::spec::MAX_INPUT_FRAMES;
use crate::spec::{Effect, Scene, ShapeSpec, VerbSpec};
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
/// The most entries of the input track.
pub const MAX_INPUTS: usize = 65_536;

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
    if scene.input.len() > MAX_INPUTS {
        return over("input".into(), MAX_INPUTS, scene.input.len());
    }
    let held: u64 = scene.input.iter().map(|e| u64::from(e.frames)).sum();
    if held > u64::from(MAX_INPUT_FRAMES) {
        return Err(BuildError {
            field: "input".into(),
            allowed: format!("at most {MAX_INPUT_FRAMES} frames held, all entries together (the track holds {held})"),
        });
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
    validate_input(scene)?;
    validate_view(scene)
}

/// Checks every entry of the input track: its frames, its rope, and its
/// verb's values against the core's ranges ([`umirope::play`]). Whether a
/// verb applies in the state it finds (a push on a locked end) is the
/// run's to say: there it does nothing.
fn validate_input(scene: &Scene) -> Result<(), BuildError> {
    let n = scene.ropes.len();
    for (k, e) in scene.input.iter().enumerate() {
        let f = format!("input[{k}]");
        let bad = |field: &str, allowed: String| Err(BuildError { field: format!("{f}.{field}"), allowed });
        if e.frame >= MAX_FRAMES {
            return bad("frame", format!("[0, {MAX_FRAMES})"));
        }
        if !(1..=MAX_FRAMES).contains(&e.frames) {
            return bad("frames", format!("[1, {MAX_FRAMES}]"));
        }
        if e.rope >= n {
            return bad("rope", format!("a rope index 0..={}", n - 1));
        }
        let within = |x: f64, lim: f64| x.is_finite() && (-lim..=lim).contains(&x);
        match e.verb {
            VerbSpec::Push(a) => {
                for (c, x) in a.iter().enumerate() {
                    if !within(*x, 64.0) {
                        return bad(&format!("verb.Push[{c}]"), "[-64, 64] px/frame²".into());
                    }
                }
            }
            VerbSpec::Pump { input, strength } => {
                if !(-1..=1).contains(&input) {
                    return bad("verb.Pump.input", "-1, 0 or 1".into());
                }
                if !(strength.is_finite() && (0.0..=32.0).contains(&strength)) {
                    return bad("verb.Pump.strength", "[0, 32] px/frame²".into());
                }
            }
            VerbSpec::Reel(rate) => {
                if !within(rate, 256.0) {
                    return bad("verb.Reel", "[-256, 256] px/frame".into());
                }
                if !scene.effects.contains(&Effect::Reel) {
                    return bad("verb.Reel", "a scene that lists Reel in `effects`".into());
                }
            }
            VerbSpec::Release => {}
            VerbSpec::Throw { vel, length } => {
                for (c, x) in vel.iter().enumerate() {
                    if !within(*x, 256.0) {
                        return bad(&format!("verb.Throw.vel[{c}]"), "[-256, 256] px/frame".into());
                    }
                }
                let reel = scene.ropes[e.rope].reel.filter(|_| scene.effects.contains(&Effect::Reel));
                let (lo, hi) = reel.map_or((0.0, 32767.0), |r| (r.min, r.max));
                if !(length.is_finite() && length > 0.0 && lo <= length && length <= hi) {
                    return bad("verb.Throw.length", format!("(0, 32767] px, within the rope's reel [{lo}, {hi}]"));
                }
                if crate::num::fx_from_f64(length) == Some(umirope::Fx::ZERO) {
                    return bad("verb.Throw.length", "(0, 32767] px; it rounds to 0 in 16.16".into());
                }
                if !scene.effects.contains(&Effect::Solve) {
                    return bad("verb", "Throw in a scene that lists Solve in `effects` (the line's solve)".into());
                }
            }
        }
    }
    Ok(())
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
