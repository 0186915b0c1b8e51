//! `Scenery`: the static shapes a rope wraps around, their convex corners,
//! and the parry BVHs that answer the spatial queries.
//!
//! Shapes are given in 16.16 coordinates ([`Shape`]) and converted to
//! `parry2d-f64` shapes, which hold every 16.16 value exactly (a 16.16
//! number has 32 significant bits; an f64 has 53). parry answers *where to
//! look* — which corners lie near a swept triangle ([`Scenery::corners_near`]),
//! which shapes lie near a path — and the segment checks the tests use
//! ([`Scenery::intersects_segment`]). The wrap and end-collision decisions
//! themselves are exact integer tests ([`crate::orient`],
//! [`umirope::wrap::shape`]).
//!
//! # Corners
//!
//! Only a convex corner can hold a wrap. Each one is stored with the rays
//! along its edges ([`Corner::rays`]); the solid (or the wall, for a
//! polyline) lies between them. A rope that sweeps onto the corner may wrap
//! it only if no ray points behind the rope (see [`Corner::holds`]): that
//! rejects the concave corners of a cave seen from inside, and a corner the
//! rope is moving away from.

use parry2d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry2d_f64::math::{Pose, Vector};
use parry2d_f64::partitioning::{Bvh, BvhBuildStrategy, BvhNode};
use parry2d_f64::query::{self, PointQuery};
use parry2d_f64::shape::{ConvexPolygon, Polyline, Segment};
use umirope::rope::POS_LIMIT;
use umirope::{Fx, Vec2};

use umirope::wrap::shape::{Convex, Wall};
use umirope::wrap::{Corner, CornerId};

use crate::orient::{P, cross_sign, dot_sign, turn};

/// One piece of scenery, in 16.16 px (y down).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Shape {
    /// A strictly convex polygon: at least 3 vertices, in either winding
    /// order, no three consecutive ones collinear.
    Convex(Vec<P>),
    /// An axis-aligned box from `min` to `max` (each component of `min`
    /// strictly below `max`'s).
    Box {
        /// Top-left corner (smallest x and y).
        min: P,
        /// Bottom-right corner.
        max: P,
    },
    /// A zero-thickness wall through `points` (at least 2, no two
    /// consecutive ones equal), closed back to the first point if `closed`.
    /// Its open ends and the outer side of each bend are convex corners.
    Polyline {
        /// The vertices in order.
        points: Vec<P>,
        /// Whether the last point joins the first.
        closed: bool,
    },
}

impl Shape {
    /// A box from whole-px bounds.
    #[must_use]
    pub fn rect(x0: i32, y0: i32, x1: i32, y1: i32) -> Self {
        Self::Box { min: Vec2::from_ints(x0, y0), max: Vec2::from_ints(x1, y1) }
    }

    /// A polyline from whole-px points.
    #[must_use]
    pub fn polyline(points: &[(i32, i32)], closed: bool) -> Self {
        Self::Polyline { points: points.iter().map(|&(x, y)| Vec2::from_ints(x, y)).collect(), closed }
    }

    /// A convex polygon from whole-px points.
    #[must_use]
    pub fn convex(points: &[(i32, i32)]) -> Self {
        Self::Convex(points.iter().map(|&(x, y)| Vec2::from_ints(x, y)).collect())
    }
}

/// Why a [`Shape`] was rejected.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum SceneryError {
    /// A vertex outside the rope's domain `(-16384, 16384)` px.
    OutOfRange {
        /// The shape's index.
        shape: usize,
    },
    /// The shape's geometry is degenerate: the reason says how.
    Degenerate {
        /// The shape's index.
        shape: usize,
        /// What is wrong, e.g. `"polygon is not strictly convex"`.
        reason: &'static str,
    },
}

impl core::fmt::Display for SceneryError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Self::OutOfRange { shape } => write!(f, "shape {shape}: a vertex is outside (-16384, 16384) px"),
            Self::Degenerate { shape, reason } => write!(f, "shape {shape}: {reason}"),
        }
    }
}

impl std::error::Error for SceneryError {}

/// A parry shape, as stored.
#[derive(Clone, Debug)]
pub(crate) enum Solid {
    /// Convex polygons and boxes, with the vertices in 16.16 (positive
    /// turns: the inside is where every `(vₖ₊₁ − vₖ) × (x − vₖ) > 0`).
    Convex(ConvexPolygon, Vec<P>),
    /// A wall: the polyline for the broad phase, its points in 16.16 (and
    /// whether it is closed) for the exact tests.
    Wall(Polyline, Vec<P>, bool),
}

/// The scenery of a scene: shapes, their convex corners, and two BVHs
/// (one over corners, one over shapes), built once.
///
/// ```
/// use umirope_wrap::{Scenery, Shape};
/// let scenery = Scenery::new(vec![Shape::rect(10, 10, 20, 20)])?;
/// assert_eq!(scenery.corners().len(), 4);
/// # Ok::<(), umirope_wrap::SceneryError>(())
/// ```
#[derive(Clone, Debug)]
pub struct Scenery {
    shapes: Vec<Shape>,
    solids: Vec<Solid>,
    pub(crate) corners: Vec<Corner>,
    pub(crate) corner_bvh: Bvh,
    shape_bvh: Bvh,
    /// [`Corner::fingerprint`] of `corners`.
    pub(crate) fingerprint: u64,
}

/// A 16.16 point as f64, exactly.
#[must_use]
pub fn to_f64(p: P) -> Vector {
    const K: f64 = 1.0 / 65536.0;
    Vector::new(f64::from(p.x.to_bits()) * K, f64::from(p.y.to_bits()) * K)
}

/// An f64 point rounded to the nearest 16.16 point, clamped into the
/// rope's domain.
#[must_use]
pub fn from_f64(v: Vector) -> P {
    let lim = f64::from(POS_LIMIT.to_bits());
    let q = |x: f64| Fx::from_bits((x * 65536.0).round().clamp(-lim, lim) as i32);
    Vec2::new(q(v.x), q(v.y))
}

fn in_domain(p: P) -> bool {
    let lim = POS_LIMIT;
    p.x.abs() <= lim && p.y.abs() <= lim
}

pub(crate) fn aabb_of(points: impl Iterator<Item = P>, pad: f64) -> Aabb {
    let mut mins = Vector::splat(f64::INFINITY);
    let mut maxs = Vector::splat(f64::NEG_INFINITY);
    for p in points {
        let v = to_f64(p);
        mins = mins.min(v);
        maxs = maxs.max(v);
    }
    Aabb::new(mins - Vector::splat(pad), maxs + Vector::splat(pad))
}

/// Tolerance of [`Scenery::intersects_segment`] (px of penetration).
pub const CROSSING_TOLERANCE: f64 = 1e-6;

impl Scenery {
    /// Validates the shapes, finds their convex corners and builds the BVHs.
    ///
    /// # Errors
    /// [`SceneryError`] naming the first bad shape.
    pub fn new(shapes: Vec<Shape>) -> Result<Self, SceneryError> {
        let mut solids = Vec::with_capacity(shapes.len());
        let mut corners = Vec::new();
        for (i, shape) in shapes.iter().enumerate() {
            let id = u32::try_from(i).unwrap_or(u32::MAX);
            let degenerate = |reason| SceneryError::Degenerate { shape: i, reason };
            match shape {
                Shape::Convex(_) | Shape::Box { .. } => {
                    let mut pts = match shape {
                        Shape::Box { min, max } => {
                            if min.x >= max.x || min.y >= max.y {
                                return Err(degenerate("box min is not below max"));
                            }
                            vec![*min, Vec2::new(max.x, min.y), *max, Vec2::new(min.x, max.y)]
                        }
                        Shape::Convex(p) => p.clone(),
                        Shape::Polyline { .. } => unreachable!(),
                    };
                    if pts.len() < 3 {
                        return Err(degenerate("polygon has fewer than 3 vertices"));
                    }
                    if !pts.iter().all(|&p| in_domain(p)) {
                        return Err(SceneryError::OutOfRange { shape: i });
                    }
                    let n = pts.len();
                    // O(n): a 60,000-vertex polygon is checked in a blink
                    if !umirope::wrap::shape::strictly_convex(&pts) {
                        return Err(degenerate("polygon is not strictly convex"));
                    }
                    let s = turn(pts[0], pts[1], pts[2]);
                    // parry wants counter-clockwise in its (y-up) sense: a positive cross
                    if s < 0 {
                        pts.reverse();
                    }
                    for k in 0..n {
                        let (prev, cur, next) = (pts[(k + n - 1) % n], pts[k], pts[(k + 1) % n]);
                        corners.push(Corner { pos: cur, rays: [prev - cur, next - cur], shape: id, solid: true });
                    }
                    let poly = ConvexPolygon::from_convex_polyline_unmodified(pts.iter().map(|&p| to_f64(p)).collect())
                        .ok_or(degenerate("polygon is not strictly convex"))?;
                    solids.push(Solid::Convex(poly, pts));
                }
                Shape::Polyline { points, closed } => {
                    let n = points.len();
                    if n < 2 || (*closed && n < 3) {
                        return Err(degenerate("polyline has too few points"));
                    }
                    if !points.iter().all(|&p| in_domain(p)) {
                        return Err(SceneryError::OutOfRange { shape: i });
                    }
                    let segs: Vec<[P; 2]> =
                        (0..if *closed { n } else { n - 1 }).map(|k| [points[k], points[(k + 1) % n]]).collect();
                    if segs.iter().any(|[a, b]| a == b) {
                        return Err(degenerate("polyline has a zero-length segment"));
                    }
                    for k in 0..n {
                        let cur = points[k];
                        let prev = if k > 0 {
                            Some(points[k - 1])
                        } else if *closed {
                            Some(points[n - 1])
                        } else {
                            None
                        };
                        let next = if k + 1 < n {
                            Some(points[k + 1])
                        } else if *closed {
                            Some(points[0])
                        } else {
                            None
                        };
                        let rays = match (prev, next) {
                            (Some(a), Some(b)) => [a - cur, b - cur],
                            (Some(a), None) | (None, Some(a)) => [a - cur, a - cur],
                            (None, None) => unreachable!(),
                        };
                        if rays[0] != rays[1] && cross_sign(rays[0], rays[1]) == 0 {
                            if dot_sign(rays[0], rays[1]) < 0 {
                                continue; // a straight vertex holds nothing
                            }
                            return Err(degenerate("polyline folds back on itself"));
                        }
                        corners.push(Corner { pos: cur, rays, shape: id, solid: false });
                    }
                    let verts: Vec<Vector> = points.iter().map(|&p| to_f64(p)).collect();
                    let idx: Vec<[u32; 2]> = (0..segs.len())
                        .map(|k| {
                            let a = u32::try_from(k).unwrap_or(0);
                            let b = u32::try_from((k + 1) % n).unwrap_or(0);
                            [a, b]
                        })
                        .collect();
                    solids.push(Solid::Wall(Polyline::new(verts, Some(idx)), points.clone(), *closed));
                }
            }
        }
        let corner_bvh = Bvh::from_iter(
            BvhBuildStrategy::Binned,
            corners.iter().enumerate().map(|(i, c)| (i, aabb_of(core::iter::once(c.pos), 0.5))),
        );
        let shape_bvh = Bvh::from_iter(
            BvhBuildStrategy::Binned,
            solids.iter().enumerate().map(|(i, s)| (i, s.shape().compute_local_aabb().loosened(0.5))),
        );
        let fingerprint = Corner::fingerprint(&corners);
        Ok(Self { shapes, solids, corners, corner_bvh, shape_bvh, fingerprint })
    }

    /// An empty scenery: a rope with it never wraps and pays only a branch.
    #[must_use]
    pub fn empty() -> Self {
        Self {
            shapes: Vec::new(),
            solids: Vec::new(),
            corners: Vec::new(),
            corner_bvh: Bvh::new(),
            shape_bvh: Bvh::new(),
            fingerprint: Corner::fingerprint(&[]),
        }
    }

    /// The shapes, as given.
    #[must_use]
    pub fn shapes(&self) -> &[Shape] {
        &self.shapes
    }

    /// Every convex corner; a [`CornerId`] indexes this.
    #[must_use]
    pub fn corners(&self) -> &[Corner] {
        &self.corners
    }

    /// One corner (`None` for [`CornerId::NONE`] or out of range).
    #[must_use]
    pub fn corner(&self, id: CornerId) -> Option<&Corner> {
        self.corners.get(id.0 as usize)
    }

    /// `true` if there is nothing to wrap on.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.corners.is_empty() && self.solids.is_empty()
    }

    /// The corners whose position may lie in the box around `points`
    /// (a superset: the caller decides exactly). Lazy and allocation-free
    /// (parry's traversal stack lives on the stack for shallow trees).
    pub fn corners_near(&self, points: &[P]) -> impl Iterator<Item = (CornerId, &Corner)> + '_ {
        let query = BvhNode::leaf(aabb_of(points.iter().copied(), 0.5), 0);
        self.corner_bvh
            .leaves(move |node: &BvhNode| node.intersects(&query))
            .filter_map(move |i| self.corners.get(i as usize).map(|c| (CornerId(i), c)))
    }

    /// `true` if `p` is inside (or on) a solid shape (walls have no inside).
    #[must_use]
    pub fn contains_point(&self, p: P) -> bool {
        let v = to_f64(p);
        let aabb = Aabb::new(v, v);
        self.shape_bvh.intersect_aabb(&aabb).any(|i| match self.solids.get(i as usize) {
            Some(Solid::Convex(c, _)) => c.contains_local_point(v),
            _ => false,
        })
    }

    /// `true` if the segment `[a, b]` passes through the inside of a solid
    /// shape deeper than [`CROSSING_TOLERANCE`] (parry's `contact` depth), or
    /// properly crosses a wall segment (exact). A rope lying along an edge
    /// or touching a corner does not intersect. This is the invariant the
    /// wrapping keeps; the tests check it after every frame.
    #[must_use]
    pub fn intersects_segment(&self, a: P, b: P) -> bool {
        let seg = Segment::new(to_f64(a), to_f64(b));
        let aabb = aabb_of([a, b].into_iter(), 0.0);
        self.shape_bvh.intersect_aabb(&aabb).any(|i| match self.solids.get(i as usize) {
            Some(Solid::Convex(c, _)) => {
                query::intersection_test(&Pose::IDENTITY, &seg, &Pose::IDENTITY, c).is_ok_and(|x| x.intersecting)
                    && query::contact(&Pose::IDENTITY, &seg, &Pose::IDENTITY, c, 0.0)
                        .ok()
                        .flatten()
                        .is_some_and(|k| k.dist < -CROSSING_TOLERANCE)
            }
            Some(Solid::Wall(_, pts, closed)) => Wall::new(pts, *closed).crosses(a, b),
            None => false,
        })
    }

    /// [`intersects_segment`](Self::intersects_segment) decided exactly on
    /// the 16.16 coordinates, with no tolerance: `true` if `[a, b]` meets
    /// the open inside of a solid shape (a separating-axis test on the
    /// shape's edge lines and the segment's line, exact signs of `i64`
    /// products), or crosses a wall. Touching a corner or lying along an
    /// edge does not count; a sliver of one ulp does.
    #[must_use]
    pub fn intersects_segment_exact(&self, a: P, b: P) -> bool {
        let aabb = aabb_of([a, b].into_iter(), 0.5);
        self.shape_bvh.intersect_aabb(&aabb).any(|i| match self.solids.get(i as usize) {
            Some(Solid::Convex(_, pts)) => Convex::new(pts).meets_segment(a, b),
            Some(Solid::Wall(_, pts, closed)) => Wall::new(pts, *closed).crosses(a, b),
            None => false,
        })
    }
}

impl Solid {
    fn shape(&self) -> &dyn parry2d_f64::shape::Shape {
        match self {
            Self::Convex(c, _) => c,
            Self::Wall(p, _, _) => p,
        }
    }
}

impl Scenery {
    /// `true` if `[a, b]` meets the open inside of a solid shape (exact;
    /// walls are not asked).
    #[must_use]
    pub fn meets_solid(&self, a: P, b: P) -> bool {
        let (lo, hi) = bounds(a, b);
        self.solids_near(lo, hi)
            .any(|(_, s)| matches!(s, Solid::Convex(_, pts) if Convex::new(pts).meets_segment(a, b)))
    }

    /// The shapes whose BVH box meets `[lo, hi]` (loosened by 0.5 px).
    pub(crate) fn solids_near(&self, lo: P, hi: P) -> impl Iterator<Item = (u32, &Solid)> + '_ {
        let query = BvhNode::leaf(aabb_of([lo, hi].into_iter(), 0.5), 0);
        self.shape_bvh
            .leaves(move |node: &BvhNode| node.intersects(&query))
            .filter_map(move |i| self.solids.get(i as usize).map(|s| (i, s)))
    }
}

pub(crate) fn bounds(a: P, b: P) -> (P, P) {
    (Vec2::new(a.x.min(b.x), a.y.min(b.y)), Vec2::new(a.x.max(b.x), a.y.max(b.y)))
}
