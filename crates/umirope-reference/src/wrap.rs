//! The f64 reference for wrapping — plain f64 geometry on `glam::DVec2`
//! around the f64 reference rope ([`RefRope`]), written apart from the
//! wrap crate so that a bug there cannot hide here.
//!
//! It is the textbook rule, simpler than the wrap crate's:
//!
//! - **Corners**: every vertex of a box or convex polygon, and every vertex
//!   of a wall (polyline) whose two edges do not run straight on, with the
//!   directions of its edges.
//! - **Wrap**: as an end moves `e₀ → e₁`, its segment from the pivot `P`
//!   sweeps the triangle `(P, e₀, e₁)`. A corner strictly inside it (f64
//!   orientation signs), or on the rope as the sweep starts, whose edges
//!   both lie ahead of the sweeping rope is hit; the first one is the one at the smallest angle from `e₀ − P`
//!   (the farthest of equal ones). It is pushed with its bend; the rest of
//!   the sweep runs from it, starting where the ray `P → corner` meets the
//!   path.
//! - **Unwrap**: when the turn at the pivot, `(P − F) × (e − P)` (`F` the
//!   pivot's other neighbour) has the opposite sign to the stored bend, or
//!   is 0, the pivot is popped.
//! - **End collision**: the end's path is cut at the first solid edge or
//!   wall it crosses (a segment–segment intersection) and backed off
//!   1/256 px along the edge's normal; sliding projects the rest of the
//!   motion on the edge; the velocity loses its part into the surface.
//! - The frame runs as the wrap crate's does: drive, advance, collision,
//!   sweep both ends, solve, sweep the solve's motion.
//!
//! Only events are compared with the 16.16 run (their sequence, and their
//! frames within ±1: `tests/wrap.rs`), so the reference keeps no ids: a
//! corner is its position.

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

/// How far short of a surface an end stops, px.
const MARGIN: f64 = 1.0 / 256.0;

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

/// A corner: position and the directions of its edges.
#[derive(Clone, Copy, Debug)]
struct Corner {
    pos: DVec2,
    rays: [DVec2; 2],
}

/// The scenery as the reference sees it.
#[derive(Clone, Debug, Default)]
pub struct RefScenery {
    corners: Vec<Corner>,
    /// Solid polygons, counter-clockwise in the y-down sense (`(b − a) × (x − a) > 0` inside).
    solids: Vec<Vec<DVec2>>,
    /// Wall segments.
    walls: Vec<[DVec2; 2]>,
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
                        s.corners.push(Corner { pos: p[k], rays });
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
            self.corners.push(Corner { pos: p[k], rays: [p[(k + n - 1) % n] - p[k], p[(k + 1) % n] - p[k]] });
        }
        self.solids.push(p);
    }

    /// `true` if `x` is strictly inside a solid.
    #[must_use]
    pub fn inside(&self, x: DVec2) -> bool {
        self.solids.iter().any(|p| (0..p.len()).all(|k| (p[(k + 1) % p.len()] - p[k]).perp_dot(x - p[k]) > 0.0))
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

    /// One frame.
    pub fn step(&mut self, scenery: &RefScenery) {
        if let Some(d) = &self.drive {
            let p = RefEnd::locked(d.position(self.frame + 1));
            if d.a_side { self.rope.a = p } else { self.rope.b = p }
        }
        self.rope.advance();
        let from = [self.held_pivot(true), self.held_pivot(false)];
        // A moves first (with B where it was), then B (with A where it is now)
        for a_side in [true, false] {
            let end = if a_side { self.rope.a } else { self.rope.b };
            let old = self.last[usize::from(!a_side)];
            let other = if a_side { self.last[1] } else { self.rope.a.pos };
            let mut to = end.pos;
            if let (Some(mode), false) = (self.collision, end.locked) {
                to = self.collide(scenery, a_side, mode, old, end);
            }
            self.sweep(scenery, a_side, old, to, other);
        }
        let pre = [self.rope.a.pos, self.rope.b.pos];
        self.rope.constrain();
        for (k, a_side) in [true, false].into_iter().enumerate() {
            let post = if a_side { self.rope.a.pos } else { self.rope.b.pos };
            let other = if a_side { pre[1] } else { self.rope.a.pos };
            if post != pre[k] {
                self.sweep(scenery, a_side, pre[k], post, other);
            }
        }
        for (k, a_side) in [true, false].into_iter().enumerate() {
            if from[k] != self.held_pivot(a_side) {
                self.reseat(a_side, pre[k], from[k]);
            }
        }
        self.last = [self.rope.a.pos, self.rope.b.pos];
        self.frame += 1;
    }

    /// The point `a_side`'s end swings about: its neighbouring point, or
    /// the other end.
    fn held_pivot(&self, a_side: bool) -> DVec2 {
        let (point, other) = if a_side {
            (self.rope.points.first(), self.rope.b.pos)
        } else {
            (self.rope.points.last(), self.rope.a.pos)
        };
        point.copied().unwrap_or(other)
    }

    /// After a frame whose wraps or unwraps moved `a_side`'s pivot from
    /// `from`: a free end on a taut `Rigid` or `Arc` rope whose other end
    /// is locked gets its `prev` on the new pivot's circle through its
    /// position, a chord behind it as long as the one an ordinary `Arc`
    /// frame about `from` would have given (plus, with gravity, the work
    /// done between the two chords' midpoints). `pre`: its position before
    /// the solve. A collision that set the end's velocity this frame, a
    /// slack rope or two free ends leave it as the solve made it.
    fn reseat(&mut self, a_side: bool, pre: DVec2, from: DVec2) {
        use crate::rope::RefSolve;
        if !matches!(self.rope.solve, Some(RefSolve::Rigid | RefSolve::Arc)) {
            return;
        }
        let to = self.held_pivot(a_side);
        let (end, other, last) =
            if a_side { (self.rope.a, self.rope.b, self.last[0]) } else { (self.rope.b, self.rope.a, self.last[1]) };
        if end.locked || !other.locked || end.prev != last || end.pos == pre {
            return;
        }
        let g = self.rope.gravity.unwrap_or(DVec2::ZERO);
        let x = end.prev;
        let radius = (from - x).length();
        if radius == 0.0 {
            return;
        }
        // the ordinary Arc step about `from`: x* = pre + λ·û on its circle
        let u = (from - x) / radius;
        let a = pre - from;
        let b = a.dot(u);
        let disc = b * b - a.length_squared() + radius * radius;
        if disc < 0.0 {
            return;
        }
        let star = pre + u * (-b - disc.sqrt()).max(0.0);
        let vs = star - x;
        let base = vs.length_squared() + 2.0 * g.dot(end.pos - star);
        let c = end.pos - to;
        let sense = c.perp_dot(end.pos - x).signum();
        if c == DVec2::ZERO || sense == 0.0 {
            return;
        }
        // the chord of the circle |c| ending at pos, of squared length s2
        let chord = |s2: f64| {
            let k1 = s2 / (2.0 * c.length_squared());
            (s2 > 0.0 && k1 <= 2.0).then(|| c * k1 + c.perp() * (sense * (k1 * (2.0 - k1)).sqrt()))
        };
        let Some(mut v) = chord(base) else { return };
        if g != DVec2::ZERO {
            let Some(w) = chord(base - g.dot(v - vs)) else { return };
            v = w;
        }
        let prev = end.pos - v;
        if a_side { self.rope.a.prev = prev } else { self.rope.b.prev = prev }
    }

    /// End collision: where the end ends up (and its velocity is fixed up).
    fn collide(&mut self, scenery: &RefScenery, a_side: bool, mode: RefCollision, old: DVec2, end: RefEnd) -> DVec2 {
        let Some((t, n)) = scenery.first_hit(old, end.pos) else {
            return if scenery.inside(end.pos) { self.set(a_side, old, old) } else { end.pos };
        };
        let stop = old + (end.pos - old) * t + n * MARGIN;
        let stop = if scenery.inside(stop) || scenery.first_hit(old, stop).is_some() { old } else { stop };
        match mode {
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
        }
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

    fn sweep(&mut self, scenery: &RefScenery, a_side: bool, mut e0: DVec2, e1: DVec2, other: DVec2) {
        for _ in 0..BUDGET {
            let (p, bend, far) = self.pivot(a_side, other);
            // the turn at the pivot, traversed A → B
            if let Some(w) = bend.filter(|&w| w != 0) {
                let turn = if a_side { sgn((p - e1).perp_dot(far - p)) } else { sgn((p - far).perp_dot(e1 - p)) };
                if turn != w {
                    if a_side {
                        self.rope.pop_front();
                        self.bends.remove(0);
                    } else {
                        self.rope.pop_back();
                        self.bends.pop();
                    }
                    self.log(a_side, RefWrapKind::Unwrapped, p);
                    // the rest of the sweep starts where the line far → p meets the path
                    e0 = meet(far, p, e0, e1).unwrap_or(e0);
                    continue;
                }
            }
            let (d, e) = (e0 - p, e1 - p);
            let sigma = sgn(d.perp_dot(e));
            if sigma == 0 {
                return;
            }
            let s = f64::from(sigma);
            let mut best: Option<Corner> = None;
            for c in &scenery.corners {
                let q = c.pos - p;
                // past the start ray, or on the rope itself as the sweep starts
                let start = s * d.perp_dot(q);
                let on_rope = start == 0.0 && d.dot(q) > 0.0 && q.length_squared() < d.length_squared();
                let inside = (start > 0.0 || on_rope)
                    && s * q.perp_dot(e) > 0.0
                    && s * (e1 - e0).perp_dot(c.pos - e0) > 0.0
                    && q != DVec2::ZERO;
                let ahead = c.rays.iter().all(|r| s * q.perp_dot(*r) >= 0.0);
                if !(inside && ahead) {
                    continue;
                }
                let first = best.is_none_or(|b| {
                    let w = b.pos - p;
                    let k = s * q.perp_dot(w);
                    k > 0.0 || (k == 0.0 && q.length_squared() > w.length_squared())
                });
                if first {
                    best = Some(*c);
                }
            }
            let Some(c) = best else { return };
            let bend =
                if a_side { sgn((c.pos - e1).perp_dot(p - c.pos)) } else { sgn((c.pos - p).perp_dot(e1 - c.pos)) };
            if a_side {
                self.rope.push_front(c.pos);
                self.bends.insert(0, bend);
            } else {
                self.rope.push_back(c.pos);
                self.bends.push(bend);
            }
            self.log(a_side, RefWrapKind::Wrapped, c.pos);
            e0 = meet(p, c.pos, e0, e1).unwrap_or(e0);
        }
    }

    fn log(&mut self, a_side: bool, kind: RefWrapKind, at: DVec2) {
        self.events.push(RefEvent { frame: self.frame, a_side, kind, corner: at.to_array() });
    }
}

/// Where the line through `a` and `b` meets the segment `e0 → e1`, if it does.
fn meet(a: DVec2, b: DVec2, e0: DVec2, e1: DVec2) -> Option<DVec2> {
    let (d, s) = (b - a, e1 - e0);
    let den = s.perp_dot(d);
    if den == 0.0 {
        return None;
    }
    let t = (a - e0).perp_dot(d) / den;
    (0.0..=1.0).contains(&t).then(|| e0 + s * t)
}
