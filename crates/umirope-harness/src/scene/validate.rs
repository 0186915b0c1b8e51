//! Range checks: every value of a scene against what the core accepts.

use super::{MAX_FRAMES, MAX_PICTURE};
use crate::backend::wrapping;
use crate::error::BuildError;
use crate::num::F64;
use crate::spec::Scene;
use crate::variant;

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
    let mut fixed = variant::build_all::<umirope::Fx>(scene)?;
    let mut float = variant::build_all::<F64>(scene)?;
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
    // the scenery and the carried ends, whether or not the scene wraps
    wrapping::scenery(scene)?;
    wrapping::validate_drives(scene)?;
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
