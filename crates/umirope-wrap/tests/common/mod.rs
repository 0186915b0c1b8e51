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

use umirope::End;
use umirope::wrap::{ArrayScenery, Contact, Corner, CornerId, EndCollision, Face, SceneryQuery};
use umirope_wrap::Shape;

/// `shapes` in the order the array scenery numbers them: boxes, convex
/// polygons, polylines (a parry scenery built from this list numbers its
/// corners the same way).
pub fn array_order(shapes: &[Shape]) -> Vec<Shape> {
    let rank = |s: &Shape| match s {
        Shape::Box { .. } => 0,
        Shape::Convex(_) => 1,
        Shape::Polyline { .. } => 2,
    };
    let mut v = shapes.to_vec();
    v.sort_by_key(rank);
    v
}

/// Builds the core's array scenery from `shapes` (in [`array_order`]) with
/// cells of `2^cell_log2` px, and hands it to `f`; `None` if it rejects them.
pub fn with_array<R>(shapes: &[Shape], cell_log2: u8, f: impl FnOnce(&ArrayScenery<'_>) -> R) -> Option<R> {
    umirope_wrap::with_array_scenery(&array_order(shapes), cell_log2, f).ok()
}

/// A scenery with no fingerprint: the wrap layer keeps no wedge for it and
/// asks for the corners every frame. A rope stepped over it must do exactly
/// what one stepped over the scenery itself does.
pub struct Uncached<S>(pub S);

impl<S: SceneryQuery> SceneryQuery for Uncached<S> {
    fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
    fn for_each_corner_in<F: FnMut(CornerId, &Corner)>(&self, min: Vec2<Fx>, max: Vec2<Fx>, f: F) {
        self.0.for_each_corner_in(min, max, f);
    }
    fn strictly_contains(&self, p: Vec2<Fx>) -> bool {
        self.0.strictly_contains(p)
    }
    fn blocks_path(&self, pivot: Vec2<Fx>, a: Vec2<Fx>, b: Vec2<Fx>) -> bool {
        self.0.blocks_path(pivot, a, b)
    }
    fn crosses_segment(&self, a: Vec2<Fx>, b: Vec2<Fx>) -> bool {
        self.0.crosses_segment(a, b)
    }
    fn face(&self, pivot: Vec2<Fx>, a: Vec2<Fx>, b: Vec2<Fx>) -> Option<Face> {
        self.0.face(pivot, a, b)
    }
    fn resolve_end(&self, mode: EndCollision, pivot: Vec2<Fx>, last: Vec2<Fx>, end: End<Fx>) -> Option<Contact> {
        self.0.resolve_end(mode, pivot, last, end)
    }
}
