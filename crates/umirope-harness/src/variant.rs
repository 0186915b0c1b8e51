//! Variants: a scene's rope turned into a core rope of the number system
//! it runs in and the (metric, reciprocal) pair it names — one row of the
//! core's table [`umirope::Variant`], dispatched by
//! [`umirope::with_variant!`], behind the [`SimRope`] trait.
//!
//! Every row is a distinct monomorphised `Rope<N, M, R, 64>`; the harness
//! holds them as `Box<dyn SimRope>` so a scene can pick at run time. A
//! scene that wraps gets its 16.16 ropes wrapped ([`WrapSim`]).

use std::any::TypeId;
use std::sync::Arc;

use umirope::{Fx, Metric, Recip, Variant, with_variant};
use umirope_wrap::Scenery;

use crate::backend::wrapping::{self, WrapSim};
use crate::backend::{SimRope, build_rope};
use crate::error::BuildError;
use crate::num::SimReal;
use crate::spec::{Scene, variant_choices};

fn build_typed<N: SimReal, M: Metric, R: Recip>(
    scene: &Scene,
    i: usize,
    scenery: Option<&Arc<Scenery>>,
) -> Result<Box<dyn SimRope>, BuildError> {
    // wrapping decides on exact 16.16 coordinates: only the 16.16 rope wraps
    if let Some(scenery) = scenery
        && TypeId::of::<N>() == TypeId::of::<Fx>()
    {
        let rope = build_rope::<Fx, M, R>(scene, i)?;
        return Ok(Box::new(WrapSim::new(scene, i, rope, Arc::clone(scenery))?));
    }
    Ok(Box::new(build_rope::<N, M, R>(scene, i)?))
}

/// The table row rope `i` of `scene` names.
///
/// # Errors
/// A (metric, recip) pair the table does not have, naming the rope's
/// `recip` and listing the pairs it may name.
pub fn variant_of(scene: &Scene, i: usize) -> Result<Variant, BuildError> {
    scene.ropes[i].variant().ok_or_else(|| BuildError {
        field: format!("ropes[{i}].recip"),
        allowed: format!("with metric {:?}, one of the pairs: {}", scene.ropes[i].metric, variant_choices()),
    })
}

/// Rope `i` of `scene` as a core rope in number system `N`.
///
/// # Errors
/// A [`BuildError`] naming the first field that is out of range.
pub fn build<N: SimReal>(scene: &Scene, i: usize) -> Result<Box<dyn SimRope>, BuildError> {
    let scenery = if wrapping::wraps(scene) { Some(Arc::new(wrapping::scenery(scene)?)) } else { None };
    build_with::<N>(scene, i, scenery.as_ref())
}

/// As [`build`], with the scene's scenery already built (`Some` if the
/// scene wraps: [`wrapping::wraps`]), so that several ropes share it.
///
/// # Errors
/// A [`BuildError`] naming the first field that is out of range.
pub fn build_with<N: SimReal>(
    scene: &Scene,
    i: usize,
    scenery: Option<&Arc<Scenery>>,
) -> Result<Box<dyn SimRope>, BuildError> {
    with_variant!(variant_of(scene, i)?, M, R => build_typed::<N, M, R>(scene, i, scenery))
}

/// Every rope of `scene` in number system `N`.
///
/// # Errors
/// The first rope that fails to build.
pub fn build_all<N: SimReal>(scene: &Scene) -> Result<Vec<Box<dyn SimRope>>, BuildError> {
    // the scenery is built once per scene and shared by its ropes
    let scenery = if wrapping::wraps(scene) { Some(Arc::new(wrapping::scenery(scene)?)) } else { None };
    (0..scene.ropes.len()).map(|i| build_with::<N>(scene, i, scenery.as_ref())).collect()
}
