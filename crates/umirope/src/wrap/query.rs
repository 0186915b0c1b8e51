//! `query`: what the wrap layer asks a scenery — the [`SceneryQuery`]
//! trait — and the [`Face`] an end collides with.
//!
//! A scenery answers only *where to look* and the exact per-shape tests of
//! [`super::shape`]; every wrap, unwrap and collision decision is made by
//! the layer on exact signs. Two answers ship: [`super::ArrayScenery`]
//! (no_std, no alloc, a uniform grid over caller-owned arrays) and the wrap
//! crate's parry scenery (std, a BVH).

use super::collide::{self, Contact, EndCollision};
use super::corner::{Corner, CornerId};
use super::orient::P;
use crate::{End, Fx};

/// A surface an end meets: the edge from `from` along `edge`. The inside
/// of a solid is where `edge × (x − from) > 0`; a wall has no inside.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Face {
    /// A point of the edge's line (its first vertex), px.
    pub from: P,
    /// The edge's direction and length, px.
    pub edge: P,
    /// `true` for a solid's edge, `false` for a wall segment.
    pub solid: bool,
}

/// The questions the wrap layer asks a scenery. Every answer is exact on
/// the 16.16 coordinates, except that the broad phase of
/// [`for_each_corner_in`](Self::for_each_corner_in) may hand out more
/// corners than asked for (the layer decides exactly).
///
/// Corner ids must be stable, and a scenery must hand out each corner at
/// most once per call (the layer's choice among corners is then independent
/// of the order they come in).
pub trait SceneryQuery {
    /// `true` if there is nothing to wrap on or collide with: the layer
    /// then does nothing but this branch.
    fn is_empty(&self) -> bool;

    /// Calls `f` with every corner whose position may lie in the box
    /// `[min, max]` (a superset is fine; each corner at most once).
    fn for_each_corner_in<F: FnMut(CornerId, &Corner)>(&self, min: P, max: P, f: F);

    /// `true` if `p` is strictly inside a solid (walls have no inside).
    fn strictly_contains(&self, p: P) -> bool;

    /// `true` if an end moving `a → b`, on a rope whose segment runs to
    /// `pivot`, is blocked: `[a, b]` meets the open inside of a solid
    /// ([`Convex::meets_segment`](super::shape::Convex::meets_segment)), or
    /// lands on or crosses a wall
    /// ([`Wall::blocking_segment`](super::shape::Wall::blocking_segment)).
    fn blocks_path(&self, pivot: P, a: P, b: P) -> bool;

    /// `true` if the segment `[a, b]` meets the open inside of a solid or
    /// crosses a wall ([`Wall::crosses`](super::shape::Wall::crosses)):
    /// what no segment of a rope may do. Touching, lying along an edge or
    /// ending on a wall does not count. The layer asks it only before an
    /// unwrap (see [`super::WrapRope`], "A pivot on a wall").
    fn crosses_segment(&self, a: P, b: P) -> bool;

    /// The surface a short blocked motion `a → b` (`a` clear) meets: the
    /// entry face of a solid it enters, or the wall segment it lands on or
    /// crosses; of several, the shape with the lowest index.
    fn face(&self, pivot: P, a: P, b: P) -> Option<Face>;

    /// A fingerprint of the scenery's corners: equal fingerprints promise
    /// the same corners at the same positions (for instance
    /// [`Corner::fingerprint`] of the list, computed once when the scenery
    /// is built). The layer then keeps, per rope end, a sector about its
    /// pivot known to hold no corner ([`super::wedge`]) and skips the corner
    /// query for a frame that sweeps inside it. `None` (the provided
    /// method) turns that off: every frame asks.
    fn fingerprint(&self) -> Option<u64> {
        None
    }

    /// The end-collision effect for an end that moved `last → end.pos` on a
    /// rope whose segment runs to `pivot`: `None` if its path is clear.
    /// The provided method is the exact one ([`collide::resolve`]); a
    /// scenery overrides it to answer by a rule of its own, or (a wrapper)
    /// to forward to the scenery it wraps.
    fn resolve_end(&self, mode: EndCollision, pivot: P, last: P, end: End<Fx>) -> Option<Contact> {
        collide::resolve(self, mode, pivot, last, end)
    }
}

impl<S: SceneryQuery + ?Sized> SceneryQuery for &S {
    #[inline]
    fn is_empty(&self) -> bool {
        (**self).is_empty()
    }
    #[inline]
    fn for_each_corner_in<F: FnMut(CornerId, &Corner)>(&self, min: P, max: P, f: F) {
        (**self).for_each_corner_in(min, max, f);
    }
    #[inline]
    fn strictly_contains(&self, p: P) -> bool {
        (**self).strictly_contains(p)
    }
    #[inline]
    fn blocks_path(&self, pivot: P, a: P, b: P) -> bool {
        (**self).blocks_path(pivot, a, b)
    }
    #[inline]
    fn crosses_segment(&self, a: P, b: P) -> bool {
        (**self).crosses_segment(a, b)
    }
    #[inline]
    fn face(&self, pivot: P, a: P, b: P) -> Option<Face> {
        (**self).face(pivot, a, b)
    }
    #[inline]
    fn fingerprint(&self) -> Option<u64> {
        (**self).fingerprint()
    }
    #[inline]
    fn resolve_end(&self, mode: EndCollision, pivot: P, last: P, end: End<Fx>) -> Option<Contact> {
        (**self).resolve_end(mode, pivot, last, end)
    }
}
