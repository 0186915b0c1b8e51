//! Shared checks for the wrap tests.
#![allow(dead_code)]

pub mod scenes;

use umirope::{Fx, Magnitude, Metric, NoOps, Recip, Vec2};
use umirope_wrap::{Scenery, WrapRope};

/// The rope's polyline: A, points, B.
pub fn polyline<M: Metric, R: Recip, const CAP: usize>(r: &WrapRope<M, R, CAP>) -> Vec<Vec2<Fx>> {
    let rope = r.rope();
    let mut v = vec![rope.a().pos];
    v.extend(rope.points().iter());
    v.push(rope.b().pos);
    v
}

/// Every invariant the layer keeps, or a description of the first broken one.
pub fn check<const CAP: usize>(
    scenery: &Scenery,
    r: &WrapRope<Magnitude, umirope::Lut<256, 1>, CAP>,
) -> Result<(), String> {
    check_state(scenery, r)?;
    for (i, w) in polyline(r).windows(2).enumerate() {
        if scenery.intersects_segment(w[0], w[1]) || scenery.intersects_segment_exact(w[0], w[1]) {
            return Err(format!("segment {i} {:?} → {:?} crosses the scenery (rope {:?})", w[0], w[1], polyline(r)));
        }
    }
    Ok(())
}

/// The bookkeeping invariants: lock-step, corners in place, exact interior
/// length, no zero-length interior segment.
pub fn check_state<const CAP: usize>(
    scenery: &Scenery,
    r: &WrapRope<Magnitude, umirope::Lut<256, 1>, CAP>,
) -> Result<(), String> {
    let rope = r.rope();
    if r.wraps().len() != rope.points().len() {
        return Err(format!("lock-step broken: {} wraps, {} points", r.wraps().len(), rope.points().len()));
    }
    for (w, p) in r.wraps().iter().zip(rope.points().iter()) {
        if let Some(c) = scenery.corner(w.corner)
            && c.pos != p
        {
            return Err(format!("wrap {w:?} is not at its corner: {p:?} vs {:?}", c.pos));
        }
    }
    // the cached interior length is exactly the sum of the interior segments
    let pts: Vec<_> = rope.points().iter().collect();
    let sum = pts.windows(2).fold(Fx::ZERO, |s, w| s + Magnitude::length(w[1] - w[0], &mut NoOps));
    if sum != rope.interior_length() {
        return Err(format!("interior {:?} != sum {:?}", rope.interior_length(), sum));
    }
    for w in pts.windows(2) {
        if w[0] == w[1] {
            return Err(format!("zero-length interior segment at {:?}", w[0]));
        }
    }
    Ok(())
}
