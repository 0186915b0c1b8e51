//! The f64 reference for wrapping — plain f64 geometry on `glam::DVec2`
//! around the f64 reference rope ([`RefRope`]), written apart from the
//! wrap crate so that a bug there cannot hide here. It follows the wrap
//! layer's documented event rule, decided on the signs of `f64` cross
//! products (rounded, where the layer's `i64` products are exact: at a
//! near tie the two may decide differently).
//!
//! - **Corners**: every vertex of a box or convex polygon (solid), and
//!   every vertex of a wall (polyline) whose two edges do not run straight
//!   on (its open ends have one edge, given twice), with the directions of
//!   its edges.
//! - **A frame** runs as the wrap layer's does: the carried end's move,
//!   advance, then per end (A with B where it was, then B with A where it
//!   is now) end collision and the sweep of its path (both legs, `last →
//!   stop → end`, when it slid), then the `Arc` step of a frame whose
//!   events moved a pivot ([`RefRope::arc_step_from`]), the solve, and the
//!   sweep of the solve's motion.
//! - **A sweep.** An end's segment, from its pivot `P` to the end, sweeps
//!   as the end moves `o → n`. It is cut into sub-sweeps at each event;
//!   each has a start direction `d` (`o − P` at first), `e = n − P` and the
//!   sense `σ = sign(d × e)`.
//!   - **Swept region**: every `q ≠ P` with `v = q − P`, `σ(d × v) ≥ 0`
//!     (and `d·v > 0` if it is 0), `σ(v × e) > 0`, on `P`'s side of the
//!     path line `o → n` — or on it, if the end leaves `q` over its solid
//!     (an edge ray strictly inside the angle at `q` between `P − q` and
//!     `n − o`, or for a solid one of those inside the solid's angle, or
//!     the two angles the same). A pivot on the path line sweeps nothing.
//!   - **Wrap**: a corner in the region that holds the rope — no edge ray
//!     behind it (`σ(v × r) < 0`), and one ahead of it or along it pointing
//!     away from `P`. The first is the one at the smallest sweep angle from
//!     `d`, the farthest at equal angles, the first listed at equal
//!     positions. It is pushed with its bend; the sweep goes on from it
//!     with `d = v`.
//!   - **Unwrap**: the pivot is a wrap point (`F` its other neighbour,
//!     `u = P − F`), the sub-sweep turns against its bend (`σ` equal to
//!     the bend for end A, its opposite for B), and passes `u`: `d` at or
//!     before it, `e` at or past it (past it or lying straight along it).
//!     With no rotation (`σ = 0`), an end that ends straight along `u`, or
//!     that started on `P` or passed back through it and ends on the
//!     unwound side, unwraps it; an end landing on `P` always does. The
//!     unwrap comes first unless the first corner is strictly before `u`.
//!     `P` is popped and the sweep goes on from `F` with `d = u`.
//!   - **A pivot on a wall**: before an unwrap, if the straightened
//!     segment `F → n` crosses the scenery (meets a solid's open inside, or
//!     crosses a wall) and the sweep from `F` that follows finds no corner,
//!     the unwrap is refused: the rope keeps its two clear legs.
//! - **End collision**: the end's path is cut at the first solid edge or
//!   wall it crosses (a segment–segment intersection) and backed off
//!   2⁻³⁰ px along the edge's normal, far below the 16.16 run's ulp and far
//!   above f64's rounding at these coordinates, so it rests on the
//!   surface as the layer's exact end does; sliding projects the rest of
//!   the motion on the edge; the velocity loses its part into the surface.
//!
//! The events are compared with the 16.16 run (their sequence, and their
//! frames within ±1: the suite's `tests/wrap.rs`), so the reference keeps
//! no ids: a corner is its position.

use glam::DVec2;

use crate::rope::{RefEnd, RefRope};

/// A piece of scenery, px (y down), as the reference takes it.
#[derive(Clone, Debug, PartialEq)]
pub enum RefShape {
    /// An axis-aligned box.
    Box {
        /// Top-left corner.
        min: DVec2,
        /// Bottom-right corner.
        max: DVec2,
    },
    /// A convex polygon, either order.
    Convex(Vec<DVec2>),
    /// A zero-thickness wall, closed back to its first point if `closed`.
    Polyline {
        /// The wall's points.
        points: Vec<DVec2>,
        /// Whether the last point joins the first.
        closed: bool,
    },
}

/// End collision, as the reference does it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RefCollision {
    /// Stop at the surface.
    Stop,
    /// Slide along it.
    Slide,
    /// Stop at the surface and lock there (the lure hooks on).
    Stick,
}

/// What a reference wrap event did.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum RefWrapKind {
    /// A corner was pushed on the end's side.
    Wrapped,
    /// A wrap point was popped.
    Unwrapped,
}

/// How far short of a surface an end stops, px: 2⁻³⁰, on the surface to
/// well within a 16.16 ulp (2⁻¹⁶), yet clear of it after f64 rounding.
const MARGIN: f64 = 1.0 / 1_073_741_824.0;

/// The most events one end may have in one frame.
const BUDGET: usize = 256;

fn sgn(x: f64) -> i32 {
    if x > 0.0 {
        1
    } else if x < 0.0 {
        -1
    } else {
        0
    }
}

/// `a × b`, the sign of which says which way `b` turns from `a` (y down:
/// positive is clockwise on screen).
fn cross(a: DVec2, b: DVec2) -> f64 {
    a.perp_dot(b)
}

/// The sign of `a × b`.
fn turn(a: DVec2, b: DVec2) -> i32 {
    sgn(cross(a, b))
}

/// `x` strictly inside the angle from `a` to `b` (the one less than a half
/// turn); never when `a` and `b` are parallel.
fn strictly_inside(a: DVec2, b: DVec2, x: DVec2) -> bool {
    let k = turn(a, b);
    k != 0 && k * turn(a, x) > 0 && k * turn(x, b) > 0
}

/// `a` and `b` point the same way.
fn same_way(a: DVec2, b: DVec2) -> bool {
    turn(a, b) == 0 && a.dot(b) > 0.0
}

/// A corner: position, the directions of its edges, and whether a solid
/// fills the angle between them (a wall's corner: only the edges block).
#[derive(Clone, Copy, Debug)]
struct Corner {
    pos: DVec2,
    rays: [DVec2; 2],
    solid: bool,
}

impl Corner {
    /// Whether a rope from a pivot at `pos − v`, sweeping in sense `sigma`,
    /// may wrap this corner on reaching it: no edge points behind the
    /// rope, and one points ahead of it or along it away from the pivot.
    fn holds(&self, v: DVec2, sigma: i32) -> bool {
        let mut blocks = false;
        for &r in &self.rays {
            match sigma * turn(v, r) {
                s if s < 0 => return false,
                0 => blocks |= v.dot(r) > 0.0,
                _ => blocks = true,
            }
        }
        blocks
    }

    /// Whether an end leaving this corner along `t`, on a segment from it
    /// toward its pivot along `w`, sweeps over the corner's solid: the
    /// triangle's angle at the corner (between `w` and `t`) overlaps the
    /// solid's angle (between the edges). For a wall only the edges block.
    fn left_over(&self, w: DVec2, t: DVec2) -> bool {
        if turn(w, t) == 0 {
            return false;
        }
        if self.rays.iter().any(|&r| strictly_inside(w, t, r)) {
            return true;
        }
        let [r0, r1] = self.rays;
        self.solid
            && (strictly_inside(r0, r1, w)
                || strictly_inside(r0, r1, t)
                || (same_way(r0, w) && same_way(r1, t))
                || (same_way(r0, t) && same_way(r1, w)))
    }
}

/// The scenery as the reference sees it.
#[derive(Clone, Debug, Default)]
pub struct RefScenery {
    corners: Vec<Corner>,
    /// Solid polygons, counter-clockwise in the y-down sense (`(b − a) × (x − a) > 0` inside).
    solids: Vec<Vec<DVec2>>,
    /// Wall segments.
    walls: Vec<[DVec2; 2]>,
    /// The walls' interior vertices, each with its two neighbours
    /// (`[before, at, after]`): where a segment can cross a wall through a
    /// vertex.
    joints: Vec<[DVec2; 3]>,
}

impl RefScenery {
    /// The scene's shapes (values as written).
    #[must_use]
    pub fn new(shapes: &[RefShape]) -> Self {
        let mut s = Self::default();
        for shape in shapes {
            match shape {
                RefShape::Box { min, max } => {
                    s.solid(vec![*min, DVec2::new(max.x, min.y), *max, DVec2::new(min.x, max.y)]);
                }
                RefShape::Convex(p) => s.solid(p.clone()),
                RefShape::Polyline { points, closed } => {
                    let p: Vec<DVec2> = points.clone();
                    let n = p.len();
                    let segs = if *closed { n } else { n.saturating_sub(1) };
                    for k in 0..segs {
                        s.walls.push([p[k], p[(k + 1) % n]]);
                    }
                    let inner = if *closed { 0..n } else { 1..n.saturating_sub(1) };
                    for k in inner {
                        s.joints.push([p[(k + n - 1) % n], p[k], p[(k + 1) % n]]);
                    }
                    for k in 0..n {
                        let prev = if k > 0 {
                            Some(p[k - 1])
                        } else if *closed {
                            Some(p[n - 1])
                        } else {
                            None
                        };
                        let next = if k + 1 < n {
                            Some(p[k + 1])
                        } else if *closed {
                            Some(p[0])
                        } else {
                            None
                        };
                        let rays = match (prev, next) {
                            (Some(a), Some(b)) => [a - p[k], b - p[k]],
                            (Some(a), None) | (None, Some(a)) => [a - p[k], a - p[k]],
                            (None, None) => continue,
                        };
                        if rays[0].perp_dot(rays[1]) == 0.0 && rays[0].dot(rays[1]) < 0.0 {
                            continue; // straight on: holds nothing
                        }
                        s.corners.push(Corner { pos: p[k], rays, solid: false });
                    }
                }
            }
        }
        s
    }

    fn solid(&mut self, mut p: Vec<DVec2>) {
        if p.len() >= 3 && (p[1] - p[0]).perp_dot(p[2] - p[1]) < 0.0 {
            p.reverse();
        }
        let n = p.len();
        for k in 0..n {
            self.corners.push(Corner {
                pos: p[k],
                rays: [p[(k + n - 1) % n] - p[k], p[(k + 1) % n] - p[k]],
                solid: true,
            });
        }
        self.solids.push(p);
    }

    /// `true` if `x` is strictly inside a solid.
    #[must_use]
    pub fn inside(&self, x: DVec2) -> bool {
        self.solids.iter().any(|p| (0..p.len()).all(|k| (p[(k + 1) % p.len()] - p[k]).perp_dot(x - p[k]) > 0.0))
    }

    /// `true` if the segment `[a, b]` meets the open inside of a solid or
    /// crosses a wall: what no segment of a rope may do. Touching a corner,
    /// lying along an edge or ending on a wall does not count.
    ///
    /// A solid's inside is missed exactly when a line weakly separates the
    /// two: one of its edge lines with `a` and `b` on its outer closed
    /// side, or the segment's own line with every vertex on one closed
    /// side. A wall is crossed where the segment properly crosses one of
    /// its segments, or runs through one of its vertices strictly inside
    /// `[a, b]` with the vertex's neighbours strictly on opposite sides.
    #[must_use]
    pub fn crosses_segment(&self, a: DVec2, b: DVec2) -> bool {
        let s = b - a;
        let meets = |p: &Vec<DVec2>| {
            let n = p.len();
            let separated = (0..n).any(|k| {
                let e = p[(k + 1) % n] - p[k];
                cross(e, a - p[k]) <= 0.0 && cross(e, b - p[k]) <= 0.0
            });
            if separated {
                return false;
            }
            if a == b {
                return true;
            }
            p.iter().any(|&v| cross(s, v - a) > 0.0) && p.iter().any(|&v| cross(s, v - a) < 0.0)
        };
        let proper = |[c, d]: [DVec2; 2]| {
            let t = d - c;
            turn(s, c - a) * turn(s, d - a) < 0 && turn(t, a - c) * turn(t, b - c) < 0
        };
        let through = |[before, v, after]: [DVec2; 3]| {
            turn(s, v - a) == 0 && (v - a).dot(v - b) < 0.0 && turn(s, before - a) * turn(s, after - a) < 0
        };
        self.solids.iter().any(meets)
            || self.walls.iter().copied().any(proper)
            || self.joints.iter().copied().any(through)
    }

    /// The first corner the sub-sweep from pivot `p` reaches (see the
    /// module doc): start direction `d`, final `e`, sense `sigma ≠ 0`, the
    /// end's path `old → new`.
    fn first_corner(&self, p: DVec2, d: DVec2, e: DVec2, sigma: i32, old: DVec2, new: DVec2) -> Option<Corner> {
        let path = new - old;
        // which side of the path line the pivot is on
        let side_p = turn(path, p - old);
        if side_p == 0 {
            return None;
        }
        let mut best: Option<Corner> = None;
        for c in &self.corners {
            let v = c.pos - p;
            if v == DVec2::ZERO {
                continue;
            }
            // at or past the start ray, strictly before the final ray
            let from = sigma * turn(d, v);
            if from < 0 || (from == 0 && d.dot(v) <= 0.0) || sigma * turn(v, e) <= 0 || !c.holds(v, sigma) {
                continue;
            }
            // on the pivot's side of the path line, or on it and left over its solid
            let side = side_p * turn(path, c.pos - old);
            if side < 0 || (side == 0 && !c.left_over(p - c.pos, path)) {
                continue;
            }
            let first = best.is_none_or(|b| {
                let w = b.pos - p;
                let k = sigma * turn(v, w);
                k > 0 || (k == 0 && v.length_squared() > w.length_squared())
            });
            if first {
                best = Some(*c);
            }
        }
        best
    }

    /// The first surface crossing on `a → b`: the parameter `t ∈ (0, 1]` and the
    /// edge's unit normal pointing back to `a`'s side.
    fn first_hit(&self, a: DVec2, b: DVec2) -> Option<(f64, DVec2)> {
        let edges = self
            .solids
            .iter()
            .flat_map(|p| (0..p.len()).map(move |k| [p[k], p[(k + 1) % p.len()]]))
            .chain(self.walls.iter().copied());
        let d = b - a;
        let mut best: Option<(f64, DVec2)> = None;
        for [c, e] in edges {
            let s = e - c;
            let den = d.perp_dot(s);
            if den == 0.0 {
                continue;
            }
            let t = (c - a).perp_dot(s) / den;
            let u = (c - a).perp_dot(d) / den;
            // entering from a's side: a strictly off the edge's line
            let side = s.perp_dot(a - c);
            if side == 0.0 || !(t > 0.0 && t <= 1.0 && (0.0..=1.0).contains(&u)) {
                continue;
            }
            if best.is_none_or(|(bt, _)| t < bt) {
                let n = DVec2::new(-s.y, s.x).normalize() * f64::from(sgn(side));
                best = Some((t, n));
            }
        }
        best
    }
}

/// One reference wrap event.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RefEvent {
    /// The frame (0-based).
    pub frame: u32,
    /// `true` for end A.
    pub a_side: bool,
    /// Wrapped or unwrapped.
    pub kind: RefWrapKind,
    /// The corner, px.
    pub corner: [f64; 2],
}

/// A carried end, in f64: locked, moved along straight legs between
/// waypoints, `per` frames a leg, and back again if `and_back`.
#[derive(Clone, Debug)]
pub struct RefDrive {
    /// `true` for end A.
    pub a_side: bool,
    /// The path; the first point is where the end starts (at least one).
    pub waypoints: Vec<DVec2>,
    /// Frames a leg (at least 1).
    pub per: u32,
    /// Whether it comes back along the path.
    pub and_back: bool,
}

impl RefDrive {
    /// Where the end is at `frame`.
    #[must_use]
    pub fn position(&self, frame: u32) -> DVec2 {
        let Some(&first) = self.waypoints.first() else { return DVec2::ZERO };
        // in u64, saturating: a long path of long legs does not wrap round
        let legs = self.waypoints.len().saturating_sub(1) as u64;
        if legs == 0 {
            return first;
        }
        let per = u64::from(self.per.max(1));
        let out = legs.saturating_mul(per);
        let total = if self.and_back { out.saturating_mul(2) } else { out };
        let mut f = u64::from(frame).min(total);
        if f > out {
            f = out.saturating_mul(2) - f;
        }
        let (leg, k) = (usize::try_from(f / per).unwrap_or(usize::MAX), f % per);
        let a = self.waypoints[leg.min(self.waypoints.len() - 1)];
        let Some(&b) = self.waypoints.get(leg.saturating_add(1)) else { return a };
        a + (b - a) * (k as f64 / per as f64)
    }
}

/// A rope of a scene on the f64 reference, wrapping.
#[derive(Clone, Debug)]
pub struct RefWrapRope {
    /// The reference rope.
    pub rope: RefRope,
    /// The bend at each point (`1` clockwise on screen, `-1` counter-clockwise, `0` a pulley).
    pub bends: Vec<i32>,
    collision: Option<RefCollision>,
    drive: Option<RefDrive>,
    last: [DVec2; 2],
    frame: u32,
    /// Every event so far.
    pub events: Vec<RefEvent>,
}

impl RefWrapRope {
    /// `rope`, wrapping, with end collision `collision` and the carried
    /// end `drive` (put at its first waypoint now).
    #[must_use]
    pub fn new(mut rope: RefRope, collision: Option<RefCollision>, drive: Option<RefDrive>) -> Self {
        if let Some(d) = &drive
            && let Some(&first) = d.waypoints.first()
        {
            let end = RefEnd::locked(first);
            if d.a_side { rope.a = end } else { rope.b = end }
        }
        let bends = vec![0; rope.points.len()];
        let last = [rope.a.pos, rope.b.pos];
        Self { rope, bends, collision, drive, last, frame: 0, events: Vec::new() }
    }

    /// One frame (the module doc's order).
    pub fn step(&mut self, scenery: &RefScenery) {
        if let Some(d) = &self.drive {
            let p = RefEnd::locked(d.position(self.frame + 1));
            if d.a_side { self.rope.a = p } else { self.rope.b = p }
        }
        self.rope.advance();
        // what the Arc solve pulls toward before this frame's events
        let arc_from = self.rope.arc_pivots();
        // A moves first (with B where it was), then B (with A where it is now)
        for a_side in [true, false] {
            let end = if a_side { self.rope.a } else { self.rope.b };
            let old = self.last[usize::from(!a_side)];
            let other = if a_side { self.last[1] } else { self.rope.a.pos };
            let legs = match (self.collision, end.locked) {
                (Some(mode), false) => self.collide(scenery, a_side, mode, old, end),
                _ => vec![old, end.pos],
            };
            for leg in legs.windows(2) {
                if !self.sweep(scenery, a_side, leg[0], leg[1], other) {
                    break;
                }
            }
        }
        let pre = [self.rope.a.pos, self.rope.b.pos];
        self.rope.arc_step_from(arc_from);
        self.rope.constrain();
        for (k, a_side) in [true, false].into_iter().enumerate() {
            let post = if a_side { self.rope.a.pos } else { self.rope.b.pos };
            let other = if a_side { pre[1] } else { self.rope.a.pos };
            if post != pre[k] {
                self.sweep(scenery, a_side, pre[k], post, other);
            }
        }
        self.last = [self.rope.a.pos, self.rope.b.pos];
        self.frame += 1;
    }

    /// End collision: the path the end took, as the points it bends at
    /// (`old`, then where it stopped, then where it slid to), its position
    /// and velocity fixed up.
    fn collide(
        &mut self,
        scenery: &RefScenery,
        a_side: bool,
        mode: RefCollision,
        old: DVec2,
        end: RefEnd,
    ) -> Vec<DVec2> {
        let Some((t, n)) = scenery.first_hit(old, end.pos) else {
            return if scenery.inside(end.pos) { vec![old, self.set(a_side, old, old)] } else { vec![old, end.pos] };
        };
        let stop = old + (end.pos - old) * t + n * MARGIN;
        let stop = if scenery.inside(stop) || scenery.first_hit(old, stop).is_some() { old } else { stop };
        let to = match mode {
            RefCollision::Stop => self.set(a_side, stop, stop),
            RefCollision::Stick => {
                let pos = self.set(a_side, stop, stop);
                if a_side {
                    self.rope.a.locked = true
                } else {
                    self.rope.b.locked = true
                }
                pos
            }
            RefCollision::Slide => {
                let rest = end.pos - stop;
                let target = stop + (rest - n * rest.dot(n));
                let pos = match scenery.first_hit(stop, target) {
                    Some((t2, n2)) => {
                        let p = stop + (target - stop) * t2 + n2 * MARGIN;
                        if scenery.inside(p) || scenery.first_hit(stop, p).is_some() { stop } else { p }
                    }
                    None if scenery.inside(target) => stop,
                    None => target,
                };
                let vel = end.pos - end.prev;
                let vn = vel.dot(n);
                let keep = if vn < 0.0 { vel - n * vn } else { vel };
                self.set(a_side, pos, pos - keep)
            }
        };
        vec![old, stop, to]
    }

    fn set(&mut self, a_side: bool, pos: DVec2, prev: DVec2) -> DVec2 {
        let e = if a_side { &mut self.rope.a } else { &mut self.rope.b };
        e.pos = pos;
        e.prev = prev;
        pos
    }

    /// (pivot, its bend if it is a point, its other neighbour), with the
    /// other end at `other`.
    fn pivot(&self, a_side: bool, other: DVec2) -> (DVec2, Option<i32>, DVec2) {
        let (pts, n) = (&self.rope.points, self.rope.points.len());
        if n == 0 {
            return (other, None, other);
        }
        let (i, j) = if a_side { (0, 1) } else { (n - 1, n.wrapping_sub(2)) };
        (pts[i], Some(self.bends[i]), pts.get(j).copied().unwrap_or(other))
    }

    /// Sweeps an end's segment as the end moves `old → new`, one
    /// sub-sweep per event (the module doc). `false` if it stopped at the
    /// event budget.
    fn sweep(&mut self, scenery: &RefScenery, a_side: bool, old: DVec2, new: DVec2, other: DVec2) -> bool {
        let mut start: Option<DVec2> = None;
        for _ in 0..BUDGET {
            let (p, bend, far) = self.pivot(a_side, other);
            let d = start.unwrap_or(old - p);
            let e = new - p;
            let sigma = turn(d, e);
            let u = p - far;
            let unwrap = bend.is_some_and(|w| unwraps(a_side, u, d, e, sigma, w));
            let first = if sigma == 0 { None } else { scenery.first_corner(p, d, e, sigma, old, new) };
            // the unwrap first, unless the first corner is strictly before u
            let pop = unwrap && first.is_none_or(|c| sigma * turn(u, c.pos - p) >= 0);
            // a pivot on a wall: no straightening through the scenery
            // with no corner to catch the rope
            let pop = pop && !through_pivot(scenery, far, u, new - far, old, new);
            if pop {
                if a_side {
                    self.rope.pop_front();
                    self.bends.remove(0);
                } else {
                    self.rope.pop_back();
                    self.bends.pop();
                }
                self.log(a_side, RefWrapKind::Unwrapped, p);
                start = Some(u);
                continue;
            }
            let Some(c) = first else { return true };
            // the bend at the corner, traversed A → B: A → c → p, or p → c → B
            let bend = if a_side { turn(c.pos - new, p - c.pos) } else { turn(c.pos - p, new - c.pos) };
            if a_side {
                self.rope.push_front(c.pos);
                self.bends.insert(0, bend);
            } else {
                self.rope.push_back(c.pos);
                self.bends.push(bend);
            }
            self.log(a_side, RefWrapKind::Wrapped, c.pos);
            start = Some(c.pos - p);
        }
        false
    }

    fn log(&mut self, a_side: bool, kind: RefWrapKind, at: DVec2) {
        self.events.push(RefEvent { frame: self.frame, a_side, kind, corner: at.to_array() });
    }
}

/// Whether a sub-sweep of an end's segment unwraps its pivot, a wrap point
/// of bend `w` (`0`: a pulley, never) whose straight direction is `u = P −
/// F`: start direction `d`, final `e`, sense `sigma` (the module doc).
fn unwraps(a_side: bool, u: DVec2, d: DVec2, e: DVec2, sigma: i32, w: i32) -> bool {
    // the sense that unwinds it
    let w = if a_side { w } else { -w };
    if w == 0 {
        return false;
    }
    if e == DVec2::ZERO {
        // landed on the pivot: F → P → end is the straight F → end
        return true;
    }
    let straight = |x: DVec2| turn(u, x) == 0 && u.dot(x) > 0.0;
    if sigma == 0 {
        // no rotation: judged by where it ends, if it started on P or
        // passed back through it
        let through = d == DVec2::ZERO || d.dot(e) < 0.0;
        return straight(e) || (through && w * turn(u, e) > 0);
    }
    if sigma != w {
        return false;
    }
    // d at or before u (on u itself only pointing along it), e past it or straight along it
    let from = sigma * turn(d, u);
    let to = sigma * turn(u, e);
    (from > 0 || (from == 0 && d.dot(u) > 0.0)) && (to > 0 || straight(e))
}

/// Whether unwrapping a pivot would join its legs in a segment `far → new`
/// through the scenery that the sweep from `far` (start direction `u`, to
/// `e = new − far`) catches on no corner (module doc, "a pivot on a wall").
fn through_pivot(scenery: &RefScenery, far: DVec2, u: DVec2, e: DVec2, old: DVec2, new: DVec2) -> bool {
    if !scenery.crosses_segment(far, new) {
        return false;
    }
    let sigma = turn(u, e);
    sigma == 0 || scenery.first_corner(far, u, e, sigma, old, new).is_none()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rope::{RefMetric, RefSolve};

    fn v(x: f64, y: f64) -> DVec2 {
        DVec2::new(x, y)
    }

    /// A hook at the origin and end B carried along `path` (`per` frames a
    /// leg), no solve: the ends go where they are put.
    fn carried(path: &[DVec2], per: u32, and_back: bool) -> RefWrapRope {
        let rope = RefRope::new(RefEnd::locked(v(0.0, 0.0)), RefEnd::locked(path[0]), 1000.0, RefMetric::Magnitude);
        RefWrapRope::new(rope, None, Some(RefDrive { a_side: false, waypoints: path.to_vec(), per, and_back }))
    }

    fn run(rope: &mut RefWrapRope, scenery: &RefScenery, frames: u32) {
        for _ in 0..frames {
            rope.step(scenery);
        }
    }

    /// Out round a box's corners and back the same way: every wrap is
    /// undone, in reverse, and the rope ends as it began.
    #[test]
    fn out_and_back_round_a_box_retraces() {
        let scenery = RefScenery::new(&[RefShape::Box { min: v(20.0, 20.0), max: v(40.0, 40.0) }]);
        let path = [v(60.0, 10.0), v(60.0, 60.0), v(10.0, 60.0), v(10.0, 80.0)];
        let mut rope = carried(&path, 25, true);
        run(&mut rope, &scenery, 150);
        let kinds: Vec<(RefWrapKind, [f64; 2])> = rope.events.iter().map(|e| (e.kind, e.corner)).collect();
        let n = kinds.len() / 2;
        assert!(n >= 2, "it wraps on the way out: {kinds:?}");
        for k in 0..n {
            assert_eq!(kinds[k].0, RefWrapKind::Wrapped, "{kinds:?}");
            assert_eq!(kinds[kinds.len() - 1 - k], (RefWrapKind::Unwrapped, kinds[k].1), "{kinds:?}");
        }
        assert!(rope.rope.points.is_empty() && rope.bends.is_empty());
    }

    /// Wrapped on a wall's end, the segment folding back over the corner
    /// (past `−u`, toward the far neighbour) flips the turn's sign but
    /// unwraps nothing; swinging back out past the straight direction `u`
    /// does.
    #[test]
    fn folding_back_over_the_corner_does_not_unwrap() {
        let scenery =
            RefScenery::new(&[RefShape::Polyline { points: vec![v(10.0, 0.0), v(10.0, -20.0)], closed: false }]);
        // up past the wall's end (wrapped), over to the left and down
        // through the line of the hook and the corner (the fold)
        let path = [v(20.0, 5.0), v(20.0, -10.0), v(2.0, -10.0), v(2.0, 10.0)];
        let mut rope = carried(&path, 10, false);
        run(&mut rope, &scenery, 30);
        assert_eq!(rope.rope.points, vec![v(10.0, 0.0)], "{:?}", rope.events);
        assert_eq!(rope.events.len(), 1);
        // the fold held: the turn at the corner is now the other way
        let (p, b) = (rope.rope.points[0], rope.rope.b.pos);
        assert_eq!(sgn(cross(p - v(0.0, 0.0), b - p)), -rope.bends[0]);
        // back round under the corner and out past straight: unwrapped
        let mut rope = carried(&[v(20.0, 5.0), v(20.0, -10.0), v(20.0, 5.0)], 10, false);
        run(&mut rope, &scenery, 20);
        let kinds: Vec<RefWrapKind> = rope.events.iter().map(|e| e.kind).collect();
        assert_eq!(kinds, [RefWrapKind::Wrapped, RefWrapKind::Unwrapped]);
    }

    /// A pivot on a wall: a 1 px wide box's top-right corner under a wall
    /// drawn along the box's top, the hook's leg below the wall and the
    /// end's above it. The end swings past the straight direction against
    /// the bend, but the straightened rope would cross the wall and the
    /// sweep from the hook finds no corner to catch it: the unwrap is
    /// refused, every frame, and the rope keeps both legs.
    #[test]
    fn a_pivot_on_a_wall_is_not_unwrapped_through_the_wall() {
        let scenery = RefScenery::new(&[
            RefShape::Box { min: v(0.0, 0.0), max: v(1.0, 64.0) },
            RefShape::Polyline { points: vec![v(112.0, 0.0), v(0.0, 0.0)], closed: false },
        ]);
        let (hook, pivot) = (v(20.0, 30.0), v(1.0, 0.0));
        let path = [v(-10.0, -10.0), v(-4.0, -30.0)];
        let mut rope = RefRope::new(RefEnd::locked(hook), RefEnd::locked(path[0]), 1000.0, RefMetric::Magnitude);
        rope.push_back(pivot);
        let mut rope = RefWrapRope::new(
            rope,
            None,
            Some(RefDrive { a_side: false, waypoints: path.to_vec(), per: 10, and_back: false }),
        );
        // hook → pivot → end turns counter-clockwise on screen
        rope.bends = vec![-1];
        run(&mut rope, &scenery, 12);
        let (u, e) = (pivot - hook, rope.rope.b.pos - pivot);
        assert!(cross(u, e) > 0.0, "the end is past the straight direction, the unwinding way");
        assert!(scenery.crosses_segment(hook, rope.rope.b.pos), "straight, the rope would cross the wall");
        assert!(rope.events.is_empty() && rope.rope.points == [pivot], "{:?}", rope.events);
    }

    /// What `crosses_segment` counts: through a solid's inside or across a
    /// wall, not touching a corner, lying along an edge or ending on a wall.
    #[test]
    fn crossing_the_scenery() {
        let scenery = RefScenery::new(&[
            RefShape::Box { min: v(0.0, 0.0), max: v(10.0, 10.0) },
            RefShape::Polyline { points: vec![v(20.0, 0.0), v(30.0, 10.0), v(40.0, 0.0)], closed: false },
        ]);
        assert!(scenery.crosses_segment(v(-5.0, 5.0), v(15.0, 5.0)), "through the box");
        assert!(!scenery.crosses_segment(v(-5.0, 5.0), v(5.0, -5.0)), "touching its corner (0, 0)");
        assert!(!scenery.crosses_segment(v(-5.0, 0.0), v(15.0, 0.0)), "along its top edge");
        assert!(scenery.crosses_segment(v(20.0, 5.0), v(30.0, 0.0)), "across the wall's first segment");
        assert!(!scenery.crosses_segment(v(20.0, 5.0), v(25.0, 5.0)), "ending on the wall");
        // through the wall's bend, its neighbours either side
        assert!(scenery.crosses_segment(v(30.0, 5.0), v(30.0, 15.0)));
        // onto the bend from below, its neighbours both above: touching
        assert!(!scenery.crosses_segment(v(20.0, 10.0), v(40.0, 10.0)));
    }

    /// On a frame whose wrap moved the pivot, `Arc` pulls the end along the
    /// start-of-frame direction, to the length the solve leaves; on others
    /// (and for every other solve) `arc_step_from` does nothing.
    #[test]
    fn the_arc_step_runs_along_the_old_direction() {
        let hook = v(0.0, 0.0);
        // the end swung about the hook, now 110 px away past a new point (30, 0)
        let end = RefEnd { pos: v(60.0, 80.0), prev: v(58.0, 76.0), locked: false };
        let mut rope = RefRope::new(RefEnd::locked(hook), end, 100.0, RefMetric::Magnitude).with_solve(RefSolve::Arc);
        let from = rope.arc_pivots();
        assert_eq!(from, [end.prev, hook]);
        rope.push_back(v(30.0, 0.0));
        let (len, seg) = (rope.measured_length(), (end.pos - v(30.0, 0.0)).length());
        rope.arc_step_from(from);
        let moved = rope.b.pos - end.pos;
        // along hook − prev, by the exact amount: the rope is L long
        assert!(cross(moved, hook - end.prev).abs() < 1e-9 && moved.dot(hook - end.prev) > 0.0, "{moved}");
        assert!((rope.measured_length() - 100.0).abs() < 1e-9);
        assert!(((rope.b.pos - v(30.0, 0.0)).length() - (seg - (len - 100.0))).abs() < 1e-9);
        // no event: nothing
        let before = rope.clone();
        rope.b.pos = v(60.0, 80.0);
        let same = rope.arc_pivots();
        let held = rope.clone();
        rope.arc_step_from(same);
        assert_eq!(rope, held);
        // Rigid: nothing either
        let mut rigid = before;
        rigid.solve = Some(RefSolve::Rigid);
        rigid.b.pos = v(60.0, 80.0);
        let held = rigid.clone();
        rigid.arc_step_from(from);
        assert_eq!(rigid, held);
    }
}
