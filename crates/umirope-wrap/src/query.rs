//! `query`: the parry [`Scenery`] as the core's [`SceneryQuery`] — the
//! core's exact per-shape tests behind parry's BVHs. End collision is the
//! trait's provided method, the core's exact rule
//! ([`umirope::wrap::collide`]), as on the core's array scenery.

use parry2d_f64::partitioning::BvhNode;
use umirope::wrap::shape::{Convex, Wall};
use umirope::wrap::{Corner, CornerId, Face, SceneryQuery};

use crate::orient::P;
use crate::scenery::{Scenery, Solid, aabb_of, bounds};

/// The exact queries, with the core's per-shape tests
/// ([`umirope::wrap::shape`]) — the same the core's array scenery runs —
/// and parry's BVHs as the broad phase. End collision (`Stop`, `Slide`,
/// `Stick`) is the core's exact rule, the trait's provided
/// [`resolve_end`](SceneryQuery::resolve_end): the same swings give the
/// same events and the same ropes on both sceneries.
impl SceneryQuery for Scenery {
    #[inline]
    fn is_empty(&self) -> bool {
        Scenery::is_empty(self)
    }

    #[inline]
    fn fingerprint(&self) -> Option<u64> {
        Some(self.fingerprint)
    }

    #[inline]
    fn for_each_corner_in<F: FnMut(CornerId, &Corner)>(&self, min: P, max: P, mut f: F) {
        let query = BvhNode::leaf(aabb_of([min, max].into_iter(), 0.5), 0);
        for i in self.corner_bvh.leaves(|node: &BvhNode| node.intersects(&query)) {
            if let Some(c) = self.corners.get(i as usize) {
                f(CornerId(i), c);
            }
        }
    }

    fn strictly_contains(&self, p: P) -> bool {
        self.solids_near(p, p).any(|(_, s)| matches!(s, Solid::Convex(_, pts) if Convex::new(pts).strictly_contains(p)))
    }

    fn crosses_segment(&self, a: P, b: P) -> bool {
        self.intersects_segment_exact(a, b)
    }

    fn blocks_path(&self, pivot: P, a: P, b: P) -> bool {
        let (lo, hi) = bounds(a, b);
        self.solids_near(lo, hi).any(|(_, s)| match s {
            Solid::Convex(_, pts) => Convex::new(pts).meets_segment(a, b),
            Solid::Wall(_, pts, closed) => Wall::new(pts, *closed).blocking_segment(pivot, a, b).is_some(),
        })
    }

    fn face(&self, pivot: P, a: P, b: P) -> Option<Face> {
        let (lo, hi) = bounds(a, b);
        self.solids_near(lo, hi)
            .filter_map(|(i, s)| {
                let face = match s {
                    Solid::Convex(_, pts) => {
                        let c = Convex::new(pts);
                        if c.meets_segment(a, b) {
                            c.entry_face(a, b).map(|(from, edge)| Face { from, edge, solid: true })
                        } else {
                            None
                        }
                    }
                    Solid::Wall(_, pts, closed) => Wall::new(pts, *closed)
                        .blocking_segment(pivot, a, b)
                        .map(|[c, d]| Face { from: c, edge: d - c, solid: false }),
                };
                face.map(|f| (i, f))
            })
            .min_by_key(|&(i, _)| i)
            .map(|(_, f)| f)
    }
}
