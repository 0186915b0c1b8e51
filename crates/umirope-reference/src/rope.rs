//! An independent, textbook `f64` reference of the rope model.
//!
//! This is the check on the core crate's fixed-point solver, so it shares
//! none of its code: it imports nothing from `umirope`, uses
//! [`glam::DVec2`], exact `sqrt` and true division, and recomputes the
//! rope's length over every segment each time it is asked (no cached
//! interior length).
//!
//! # The model (as in the core's `rope.rs`)
//!
//! A rope is end A → `p₀ → p₁ → … → pₙ₋₁` → end B; the points are fixed and
//! only the ends move. Its length, in the rope's [`RefMetric`], is
//!
//! ```text
//! len = |p₀ − A| + Σ|pᵢ₊₁ − pᵢ| + |B − pₙ₋₁|        (or |B − A| with no points)
//! ```
//!
//! A frame ([`RefRope::step`]) is [`RefRope::advance`] (reel, spring,
//! Verlet) then [`RefRope::constrain`] (positional solve). Each effect runs
//! only when its field is `Some`.
//!
//! 1. **Reel**: `L ← clamp(L + rate, min, max)`.
//! 2. **Spring**, from the start-of-frame positions: `excess = len − L`;
//!    `len_prev` is updated to `len` every frame the spring runs; if
//!    `excess > 0`, `T = max(0, k·excess + c·(len − len_prev))` and each
//!    free end is accelerated by `d · min(T/|d|, 1)`, `d = neighbour − pos`.
//!    Both ends feel the whole tension.
//! 3. **Verlet** on each free end:
//!    `vel = (pos − prev)·friction; prev = pos; pos += vel + gravity + accel`,
//!    then each coordinate is clamped into `[−POS_LIMIT, POS_LIMIT]`.
//! 4. **Positional solve** (rigid or fraction): `excess = len − L`; nothing
//!    if `excess ≤ 0`; `amount = excess·fraction`; `share = amount/2` when
//!    both ends are free, else `amount`; each free end moves toward its
//!    neighbour by `share` (onto it if `share ≥ |d|`). `prev` is untouched.
//!    `Arc` moves it by `(pivot − prev)·(share/|d|)` instead, `pivot` the
//!    point it swung about at the start of the frame
//!    ([`RefRope::arc_pivots`]); a wrapping rope whose wraps moved that
//!    pivot first takes [`RefRope::arc_step_from`].
//!
//! With no points, B's neighbour is A and A's is B, and the one segment is
//! measured once, before either end moves (in the spring and the solve).

use glam::DVec2;

/// The largest coordinate magnitude, `2¹⁴ − 2⁻¹⁶` px (the core's domain).
pub const POS_LIMIT: f64 = 16384.0 - 1.0 / 65536.0;

/// The shortest set length the core allows, `2⁻¹⁶` px: the reel's lower
/// limit when [`RefRope::set_reel_rate`] turns reeling on.
pub const LENGTH_MIN: f64 = 1.0 / 65536.0;

/// The longest set length, 32767 px: the reel's upper limit when
/// [`RefRope::set_reel_rate`] turns reeling on.
pub const LENGTH_MAX: f64 = 32767.0;

/// How a segment's length is measured, exactly in `f64`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum RefMetric {
    /// Euclidean `√(x² + y²)`.
    #[default]
    Magnitude,
    /// `|x| + |y|`.
    Manhattan,
    /// `max(M, M − M/8 + m/2)`, `M = max(|x|,|y|)`, `m = min(|x|,|y|)`.
    Octagonal,
}

impl RefMetric {
    /// `|d|` in this metric.
    #[must_use]
    pub fn length(self, d: DVec2) -> f64 {
        match self {
            // |d| = √(x² + y²)
            Self::Magnitude => (d.x * d.x + d.y * d.y).sqrt(),
            // |d| = |x| + |y|
            Self::Manhattan => d.x.abs() + d.y.abs(),
            Self::Octagonal => {
                // M = max(|x|,|y|), m = min(|x|,|y|)
                let big = d.x.abs().max(d.y.abs());
                let small = d.x.abs().min(d.y.abs());
                // |d| = max(M, M − M/8 + m/2)
                big.max(big - big / 8.0 + small / 2.0)
            }
        }
    }
}

/// How the rope's length is enforced.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RefSolve {
    /// Remove the whole excess each frame.
    Rigid,
    /// Remove the whole excess each frame, pulling each end along its
    /// start-of-frame direction `neighbour − prev` (energy-faithful).
    Arc,
    /// Remove this fraction of the excess each frame, in `(0, 1]`.
    Fraction(f64),
    /// A spring: tension `k·excess + c·(stretch rate)` as an acceleration
    /// (px/frame²).
    Spring {
        /// `k`, per frame².
        stiffness: f64,
        /// `c`, per frame.
        damping: f64,
    },
}

/// Reeling: the set length changes by `rate` px/frame, clamped to
/// `[min, max]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RefReel {
    /// px/frame (positive pays line out).
    pub rate: f64,
    /// Shortest set length (px).
    pub min: f64,
    /// Longest set length (px).
    pub max: f64,
}

/// One end of the rope: a Verlet particle, free or locked.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RefEnd {
    /// Position this frame (px).
    pub pos: DVec2,
    /// Position last frame (px); `pos − prev` is the velocity.
    pub prev: DVec2,
    /// A locked end never moves.
    pub locked: bool,
}

impl RefEnd {
    /// A free end at rest at `pos`.
    #[must_use]
    pub fn free(pos: DVec2) -> Self {
        Self { pos, prev: pos, locked: false }
    }

    /// A locked end at `pos`.
    #[must_use]
    pub fn locked(pos: DVec2) -> Self {
        Self { pos, prev: pos, locked: true }
    }

    /// The same end moving at `v` px/frame.
    #[must_use]
    pub fn with_velocity(self, v: DVec2) -> Self {
        // prev = pos − v
        Self { prev: self.pos - v, ..self }
    }

    /// The velocity, px/frame.
    #[must_use]
    pub fn velocity(&self) -> DVec2 {
        // v = pos − prev
        self.pos - self.prev
    }

    /// One Verlet step with the summed acceleration `accel` (gravity plus
    /// the spring's pull); nothing for a locked end.
    fn integrate(&mut self, friction: Option<f64>, gravity: Option<DVec2>, accel: DVec2) {
        if self.locked {
            return;
        }
        // vel = (pos − prev) · friction. Multiply by defined values only:
        // `if let Some(f)` compiles to a branchless multiply by the `None`
        // payload, which is uninitialised — a subnormal there costs every
        // step a microcode assist. 1.0 and +0.0 change nothing.
        let vel = (self.pos - self.prev) * friction.unwrap_or(1.0);
        // prev = pos
        self.prev = self.pos;
        // pos += vel + gravity + accel
        let pos = self.pos + vel + gravity.unwrap_or(DVec2::ZERO) + accel;
        // |x|, |y| ≤ POS_LIMIT
        self.pos = pos.clamp(DVec2::splat(-POS_LIMIT), DVec2::splat(POS_LIMIT));
    }
}

/// The rope: two ends, the fixed points between them, the set length and
/// the effects in force.
#[derive(Clone, Debug, PartialEq)]
pub struct RefRope {
    /// End A (at the front of `points`).
    pub a: RefEnd,
    /// End B (at the back of `points`).
    pub b: RefEnd,
    /// The fixed points between the ends, front (A's side) to back.
    pub points: Vec<DVec2>,
    /// The set length `L` (px).
    pub length: f64,
    /// How lengths are measured (solve, spring and measured length).
    pub metric: RefMetric,
    /// The length constraint (`None`: no constraint).
    pub solve: Option<RefSolve>,
    /// Added to each free end's position every frame (px/frame²).
    pub gravity: Option<DVec2>,
    /// Velocity multiplier per frame.
    pub friction: Option<f64>,
    /// Reeling.
    pub reel: Option<RefReel>,
    /// Steps a frame (1: no substeps).
    pub substeps: u32,
    /// The length the spring saw last frame.
    len_prev: f64,
}

impl RefRope {
    /// A rope from `a` to `b` with set length `length`, no points and every
    /// effect off; `len_prev` starts at the measured length. Turn effects
    /// on with the `with_*` methods (or the public fields).
    #[must_use]
    pub fn new(a: RefEnd, b: RefEnd, length: f64, metric: RefMetric) -> Self {
        let mut rope = Self {
            a,
            b,
            points: Vec::new(),
            length,
            metric,
            solve: None,
            gravity: None,
            friction: None,
            reel: None,
            substeps: 1,
            len_prev: 0.0,
        };
        rope.len_prev = rope.measured_length();
        rope
    }

    /// With a solve.
    #[must_use]
    pub fn with_solve(self, solve: RefSolve) -> Self {
        Self { solve: Some(solve), ..self }
    }

    /// With gravity (px/frame²).
    #[must_use]
    pub fn with_gravity(self, gravity: DVec2) -> Self {
        Self { gravity: Some(gravity), ..self }
    }

    /// With friction.
    #[must_use]
    pub fn with_friction(self, friction: f64) -> Self {
        Self { friction: Some(friction), ..self }
    }

    /// With reeling.
    #[must_use]
    pub fn with_reel(self, reel: RefReel) -> Self {
        Self { reel: Some(reel), ..self }
    }

    /// The length the spring saw last frame (px).
    #[must_use]
    pub fn len_prev(&self) -> f64 {
        self.len_prev
    }

    /// Sets `len_prev` to the measured length now, as the core does when
    /// a new config turns its spring on.
    pub fn sync_len_prev(&mut self) {
        self.len_prev = self.measured_length();
    }

    /// Sets the reel rate (px/frame), turning reeling on with limits
    /// `[LENGTH_MIN, LENGTH_MAX]` if it was off. Like the core, it leaves
    /// the spring's `len_prev` alone: the length has not changed.
    pub fn set_reel_rate(&mut self, rate: f64) {
        self.reel = Some(match self.reel {
            Some(r) => RefReel { rate, ..r },
            None => RefReel { rate, min: LENGTH_MIN, max: LENGTH_MAX },
        });
    }

    /// Pushes a point on the front (A's side).
    pub fn push_front(&mut self, p: DVec2) {
        let before = self.measured_length();
        self.points.insert(0, p);
        self.len_prev += self.measured_length() - before;
    }

    /// Pushes a point on the back (B's side). Like every push and pop, the
    /// spring's `len_prev` moves by the measured length's change, so a new
    /// pulley is not read as a stretch rate.
    pub fn push_back(&mut self, p: DVec2) {
        let before = self.measured_length();
        self.points.push(p);
        self.len_prev += self.measured_length() - before;
    }

    /// Pops the front point, if any.
    pub fn pop_front(&mut self) -> Option<DVec2> {
        let before = self.measured_length();
        let p = if self.points.is_empty() { None } else { Some(self.points.remove(0)) };
        self.len_prev += self.measured_length() - before;
        p
    }

    /// Pops the back point, if any.
    pub fn pop_back(&mut self) -> Option<DVec2> {
        let before = self.measured_length();
        let p = self.points.pop();
        self.len_prev += self.measured_length() - before;
        p
    }

    /// The rope's length now, summed over every segment in its metric (px).
    #[must_use]
    pub fn measured_length(&self) -> f64 {
        // len = |p₀ − A| + Σ|pᵢ₊₁ − pᵢ| + |B − pₙ₋₁|   (|B − A| with no points)
        let mut len = 0.0;
        let mut from = self.a.pos;
        for &p in self.points.iter().chain(core::iter::once(&self.b.pos)) {
            len += self.metric.length(p - from);
            from = p;
        }
        len
    }

    /// `measured_length − L` (px): positive when stretched.
    #[must_use]
    pub fn excess(&self) -> f64 {
        self.measured_length() - self.length
    }

    /// One frame: [`advance`](Self::advance) then
    /// [`constrain`](Self::constrain); with `n = substeps > 1`, `n` such
    /// steps of `1/n` frame: velocity `/n` before and `·n` after, and per
    /// step gravity `/n²`, reel rate `/n`, spring stiffness `/n²`, damping
    /// `/n`, friction `1 − (1 − f)/n`.
    pub fn step(&mut self) {
        if self.substeps <= 1 {
            self.advance();
            self.constrain();
            return;
        }
        let n = f64::from(self.substeps);
        let frame = (self.gravity, self.friction, self.solve, self.reel);
        self.gravity = frame.0.map(|g| g / (n * n));
        self.friction = frame.1.map(|f| 1.0 - (1.0 - f) / n);
        if let Some(RefSolve::Spring { stiffness, damping }) = frame.2 {
            self.solve = Some(RefSolve::Spring { stiffness: stiffness / (n * n), damping: damping / n });
        }
        self.reel = frame.3.map(|r| RefReel { rate: r.rate / n, ..r });
        // a locked end never moves: its `prev` is left as it is
        for end in [&mut self.a, &mut self.b].into_iter().filter(|e| !e.locked) {
            end.prev = end.pos - end.velocity() / n;
        }
        for _ in 0..self.substeps {
            self.advance();
            self.constrain();
        }
        for end in [&mut self.a, &mut self.b].into_iter().filter(|e| !e.locked) {
            end.prev = end.pos - end.velocity() * n;
        }
        (self.gravity, self.friction, self.solve, self.reel) = frame;
    }

    /// The neighbours of A and B, measured before anything moves: A's
    /// neighbour is `p₀` (or B), B's is `pₙ₋₁` (or A).
    fn neighbours(&self) -> (DVec2, DVec2) {
        match (self.points.first(), self.points.last()) {
            (Some(&p0), Some(&pn)) => (p0, pn),
            _ => (self.b.pos, self.a.pos),
        }
    }

    /// Reel, spring and Verlet (steps 1–3 of the module doc).
    pub fn advance(&mut self) {
        if let Some(r) = self.reel {
            // L ← clamp(L + rate, min, max)
            self.length = (self.length + r.rate).max(r.min).min(r.max);
        }
        let (mut acc_a, mut acc_b) = (DVec2::ZERO, DVec2::ZERO);
        if let Some(RefSolve::Spring { stiffness, damping }) = self.solve {
            (acc_a, acc_b) = self.spring(stiffness, damping);
        }
        self.a.integrate(self.friction, self.gravity, acc_a);
        self.b.integrate(self.friction, self.gravity, acc_b);
    }

    /// The spring's accelerations on A and B from the start-of-frame
    /// positions (step 2), updating `len_prev`.
    fn spring(&mut self, k: f64, c: f64) -> (DVec2, DVec2) {
        let len = self.measured_length();
        // rate = len − len_prev; len_prev ← len (even when slack)
        let rate = len - self.len_prev;
        self.len_prev = len;
        // excess = len − L
        let excess = len - self.length;
        if excess <= 0.0 {
            return (DVec2::ZERO, DVec2::ZERO);
        }
        // T = max(0, k·excess + c·rate)
        let t = (k * excess + c * rate).max(0.0);
        let (na, nb) = self.neighbours();
        let metric = self.metric;
        let pull = |end: &RefEnd, neighbour: DVec2| {
            if end.locked {
                return DVec2::ZERO;
            }
            // d = neighbour − pos
            let d = neighbour - end.pos;
            let dist = metric.length(d);
            if dist == 0.0 {
                return DVec2::ZERO;
            }
            // accel = d · min(T/|d|, 1)
            d * (t / dist).min(1.0)
        };
        (pull(&self.a, na), pull(&self.b, nb))
    }

    /// The positional solve (step 4); nothing for a spring or no solve.
    pub fn constrain(&mut self) {
        let (fraction, arc) = match self.solve {
            Some(RefSolve::Rigid) => (1.0, false),
            Some(RefSolve::Arc) => (1.0, true),
            Some(RefSolve::Fraction(f)) => (f, false),
            Some(RefSolve::Spring { .. }) | None => return,
        };
        if self.a.locked && self.b.locked {
            return;
        }
        // excess = len − L; a rope never pushes
        let excess = self.excess();
        if excess <= 0.0 {
            return;
        }
        // amount = excess · fraction
        let amount = excess * fraction;
        // share = amount/2 with both ends free, else amount
        let share = if !self.a.locked && !self.b.locked { amount / 2.0 } else { amount };
        let (na, nb) = self.neighbours();
        // the points the arc solve pulls toward: the neighbours, or the
        // other end's start-of-frame position
        let [pa, pb] = self.arc_pivots();
        let metric = self.metric;
        let pull = |end: &mut RefEnd, neighbour: DVec2, old_neighbour: DVec2| {
            if end.locked {
                return;
            }
            // d = neighbour − pos
            let d = neighbour - end.pos;
            let dist = metric.length(d);
            if share >= dist {
                // never past the neighbour
                end.pos = neighbour;
            } else if arc {
                // pos += (old_neighbour − prev) · (share / |d|)
                end.pos += (old_neighbour - end.prev) * (share / dist);
            } else {
                // pos += d · (share / |d|)
                end.pos += d * (share / dist);
            }
        };
        pull(&mut self.a, na, pa);
        pull(&mut self.b, nb, pb);
    }

    /// The point the `Arc` solve pulls each end (A, B) toward: its
    /// neighbouring point, or with no points the other end's `prev` (its
    /// position at the start of the frame).
    #[must_use]
    pub fn arc_pivots(&self) -> [DVec2; 2] {
        match (self.points.first(), self.points.last()) {
            (Some(&p0), Some(&pn)) => [p0, pn],
            _ => [self.b.prev, self.a.prev],
        }
    }

    /// The `Arc` solve's step on a frame whose wraps or unwraps changed the
    /// points: `from` is [`arc_pivots`](Self::arc_pivots) as it was at the
    /// start of the frame, before the wrapping pushed or popped points.
    /// Nothing unless the solve is `Arc` and an end's pivot moved; the
    /// ordinary [`constrain`](Self::constrain) runs after it either way
    /// (and then finds the excess this step took out gone).
    ///
    /// The rope's length constraint is the length of the taut rope round
    /// the corners; its gradient at a free end's `prev` points at the pivot
    /// the end swung about *then*, `from`. So the end is pulled from its
    /// predicted position `x` along the unit `û = (from − prev)/|from −
    /// prev|`, not toward the new pivot `p`, and by the exact amount that
    /// leaves its segment the length the solve would, `t = |x − p| −
    /// share` (`share` as in [`constrain`](Self::constrain), `|·|` in the
    /// rope's metric):
    ///
    /// ```text
    /// |x + λû − p| = t,  a = x − p,  b = a·û:   λ = −b − √(b² − |a|² + t²)
    /// ```
    ///
    /// the nearer root, the circle taken Euclidean. An end onto which the
    /// share would pull past its pivot goes onto it; one whose line along
    /// `û` misses the circle (negative root) or would move backward
    /// (`λ < 0`) is left to [`constrain`](Self::constrain).
    pub fn arc_step_from(&mut self, from: [DVec2; 2]) {
        if self.solve != Some(RefSolve::Arc) || (self.a.locked && self.b.locked) {
            return;
        }
        let now = self.arc_pivots();
        if now == from {
            return;
        }
        let excess = self.excess();
        if excess <= 0.0 {
            return;
        }
        let share = if !self.a.locked && !self.b.locked { excess / 2.0 } else { excess };
        let metric = self.metric;
        for (end, p, f) in [(&mut self.a, now[0], from[0]), (&mut self.b, now[1], from[1])] {
            let u = f - end.prev;
            if end.locked || u == DVec2::ZERO {
                continue;
            }
            let a = end.pos - p;
            let len = metric.length(a);
            if share >= len {
                end.pos = p;
                continue;
            }
            // t = |x − p| − share
            let t = len - share;
            let uh = u / u.length();
            // b = a·û; the roots of λ² + 2bλ + |a|² − t² = 0
            let b = a.dot(uh);
            let disc = b * b - a.length_squared() + t * t;
            if disc < 0.0 {
                continue;
            }
            let lambda = -b - disc.sqrt();
            if lambda < 0.0 {
                continue;
            }
            // x' = x + λû, in the domain
            end.pos = (end.pos + uh * lambda).clamp(DVec2::splat(-POS_LIMIT), DVec2::splat(POS_LIMIT));
        }
    }
}

#[cfg(test)]
// exact comparisons are meant: these values are exact in f64
#[allow(clippy::float_cmp)]
mod tests {
    use super::*;

    const G: f64 = 0.25;

    fn v(x: f64, y: f64) -> DVec2 {
        DVec2::new(x, y)
    }

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol
    }

    fn vclose(a: DVec2, b: DVec2, tol: f64) -> bool {
        close(a.x, b.x, tol) && close(a.y, b.y, tol)
    }

    const ALL_METRICS: [RefMetric; 3] = [RefMetric::Magnitude, RefMetric::Manhattan, RefMetric::Octagonal];

    const ALL_SOLVES: [RefSolve; 3] =
        [RefSolve::Rigid, RefSolve::Fraction(0.2), RefSolve::Spring { stiffness: 0.5, damping: 0.1 }];

    #[test]
    fn metrics() {
        let d = v(3.0, -4.0);
        assert_eq!(RefMetric::Magnitude.length(d), 5.0);
        assert_eq!(RefMetric::Manhattan.length(d), 7.0);
        // M = 4, m = 3: max(4, 4 − 0.5 + 1.5) = 5
        assert_eq!(RefMetric::Octagonal.length(d), 5.0);
        // on an axis every metric is exact
        for m in ALL_METRICS {
            assert_eq!(m.length(v(0.0, -7.0)), 7.0);
        }
        // at 45°: M − M/8 + M/2 = 11/8 M
        assert_eq!(RefMetric::Octagonal.length(v(8.0, 8.0)), 11.0);
        // max(M, …) matters only for m < M/4: M − M/8 + m/2 ≥ M ⇔ m ≥ M/4
        assert_eq!(RefMetric::Octagonal.length(v(8.0, 1.0)), 8.0);
    }

    #[test]
    fn measured_length_sums_all_segments() {
        let mut rope =
            RefRope::new(RefEnd::locked(v(0.0, 0.0)), RefEnd::free(v(100.0, 300.0)), 1.0, RefMetric::Magnitude);
        assert_eq!(rope.measured_length(), 100.0 * 10f64.sqrt());
        rope.push_back(v(100.0, 0.0));
        rope.push_back(v(100.0, 100.0));
        assert_eq!(rope.measured_length(), 400.0);
        rope.push_front(v(0.0, -30.0));
        assert_eq!(rope.points, vec![v(0.0, -30.0), v(100.0, 0.0), v(100.0, 100.0)]);
        // 30 + √(100² + 30²) + 100 + 200
        assert!(close(rope.measured_length(), 330.0 + 10900f64.sqrt(), 1e-12));
        assert_eq!(rope.pop_front(), Some(v(0.0, -30.0)));
        assert_eq!(rope.pop_back(), Some(v(100.0, 100.0)));
        assert_eq!(rope.pop_back(), Some(v(100.0, 0.0)));
        assert_eq!(rope.pop_back(), None);
        assert_eq!(rope.pop_front(), None);
    }

    /// Verlet with constant gravity from `pos = x₀`, `pos − prev = v₀`:
    /// `xₙ = x₀ + n·v₀ + g·n(n+1)/2`, the parabola `x₀ + (v₀ + g/2)·t + g·t²/2`.
    fn ballistic(x0: DVec2, v0: DVec2, g: DVec2, n: f64) -> DVec2 {
        x0 + v0 * n + g * (n * (n + 1.0) / 2.0)
    }

    #[test]
    fn slack_rope_exerts_nothing() {
        let g = v(0.0, G);
        let (xa, xb, vel) = (v(-5.0, -100.0), v(5.0, -100.0), v(1.5, -3.0));
        for metric in ALL_METRICS {
            for solve in ALL_SOLVES {
                // both ends free, same velocity: the ends stay 10 px apart, L = 50
                let mut rope = RefRope::new(
                    RefEnd::free(xa).with_velocity(vel),
                    RefEnd::free(xb).with_velocity(vel),
                    50.0,
                    metric,
                )
                .with_solve(solve)
                .with_gravity(g);
                for n in 1..=100 {
                    rope.step();
                    let n = f64::from(n);
                    assert!(vclose(rope.a.pos, ballistic(xa, vel, g, n), 1e-9), "{metric:?} {solve:?}");
                    assert!(vclose(rope.b.pos, ballistic(xb, vel, g, n), 1e-9), "{metric:?} {solve:?}");
                    assert!(vclose(rope.b.velocity(), vel + g * (n + 1.0) - g, 1e-9));
                }
                // a slack spring still tracks the length it saw
                if let RefSolve::Spring { .. } = solve {
                    assert!(close(rope.len_prev(), rope.measured_length(), 1e-9));
                }
            }
        }
    }

    #[test]
    fn slack_with_a_point_and_a_locked_end() {
        // A locked, a point above B; B falls 50 frames (≈ 319 px) inside L = 1000
        let g = v(0.0, G);
        let xb = v(40.0, 0.0);
        let mut rope = RefRope::new(RefEnd::locked(v(0.0, 0.0)), RefEnd::free(xb), 1000.0, RefMetric::Magnitude)
            .with_solve(RefSolve::Rigid)
            .with_gravity(g);
        rope.push_back(v(20.0, -20.0));
        for n in 1..=50 {
            rope.step();
            assert!(rope.excess() < 0.0);
            assert!(vclose(rope.b.pos, ballistic(xb, DVec2::ZERO, g, f64::from(n)), 1e-9));
        }
    }

    #[test]
    fn locked_end_never_moves() {
        for metric in ALL_METRICS {
            for solve in ALL_SOLVES {
                let (pa, pb) = (v(10.0, -20.0), v(150.0, 20.0));
                let mut rope = RefRope::new(
                    RefEnd::locked(pa).with_velocity(v(3.0, 3.0)),
                    RefEnd::free(pb).with_velocity(v(-4.0, 9.0)),
                    80.0,
                    metric,
                )
                .with_solve(solve)
                .with_gravity(v(0.5, G))
                .with_friction(0.99);
                rope.set_reel_rate(-0.25);
                for _ in 0..500 {
                    rope.step();
                    assert_eq!(rope.a.pos, pa);
                    assert_eq!(rope.a.prev, pa - v(3.0, 3.0));
                }
                assert_ne!(rope.b.pos, pb);
                // both locked: nothing moves at all
                rope.b.locked = true;
                let b = rope.b;
                for _ in 0..50 {
                    rope.step();
                    assert_eq!(rope.b, b);
                    assert_eq!(rope.a.pos, pa);
                }
            }
        }
    }

    #[test]
    fn rigid_solve_reaches_set_length() {
        for metric in ALL_METRICS {
            // one end locked: the free one takes the whole excess
            let mut rope = RefRope::new(RefEnd::locked(v(0.0, 0.0)), RefEnd::free(v(300.0, 400.0)), 100.0, metric)
                .with_solve(RefSolve::Rigid);
            assert!(rope.excess() > 0.0);
            rope.constrain();
            assert!(close(rope.measured_length(), 100.0, 1e-9), "{metric:?}");
            // along the line to A, prev untouched (the correction is velocity)
            assert!(close(rope.b.pos.x * 4.0, rope.b.pos.y * 3.0, 1e-9));
            assert_eq!(rope.b.prev, v(300.0, 400.0));

            // both free: each takes half, and both move
            let (pa, pb) = (v(-50.0, 10.0), v(250.0, 70.0));
            let mut rope = RefRope::new(RefEnd::free(pa), RefEnd::free(pb), 100.0, metric).with_solve(RefSolve::Rigid);
            let half = rope.excess() / 2.0;
            rope.constrain();
            assert!(close(rope.measured_length(), 100.0, 1e-9), "{metric:?}");
            assert!(close(metric.length(rope.a.pos - pa), half, 1e-9));
            assert!(close(metric.length(rope.b.pos - pb), half, 1e-9));

            // taut at rest under gravity: every frame ends at L
            let mut rope = RefRope::new(RefEnd::locked(v(0.0, 0.0)), RefEnd::free(v(60.0, 0.0)), 100.0, metric)
                .with_solve(RefSolve::Rigid)
                .with_gravity(v(0.0, G));
            for _ in 0..1000 {
                rope.step();
                assert!(rope.excess() <= 1e-9);
            }
            assert!(close(rope.measured_length(), 100.0, 1e-9));
        }
    }

    #[test]
    fn solve_with_points_and_overshoot() {
        // A → (100,0) → (100,100) → B at (100,300): 400 px
        let mut rope =
            RefRope::new(RefEnd::locked(v(0.0, 0.0)), RefEnd::free(v(100.0, 300.0)), 250.0, RefMetric::Magnitude)
                .with_solve(RefSolve::Rigid);
        rope.push_back(v(100.0, 0.0));
        rope.push_back(v(100.0, 100.0));
        rope.constrain();
        assert_eq!(rope.b.pos, v(100.0, 150.0));
        assert_eq!(rope.measured_length(), 250.0);

        // excess 300 ≥ |d| = 200: B goes onto its neighbour, not past it
        rope.b = RefEnd::free(v(100.0, 300.0));
        rope.length = 100.0;
        rope.constrain();
        assert_eq!(rope.b.pos, v(100.0, 100.0));
        assert_eq!(rope.measured_length(), 200.0);
    }

    #[test]
    fn fraction_solve_removes_its_fraction() {
        let mut rope =
            RefRope::new(RefEnd::locked(v(0.0, 0.0)), RefEnd::free(v(0.0, 200.0)), 100.0, RefMetric::Octagonal)
                .with_solve(RefSolve::Fraction(0.2));
        // excess 100 → 80 → 64 …
        for i in 1..=5 {
            rope.constrain();
            assert!(close(rope.excess(), 100.0 * 0.8f64.powi(i), 1e-9));
        }
    }

    #[test]
    fn spring_pull() {
        let (k, c) = (0.1, 0.5);
        let spring = RefSolve::Spring { stiffness: k, damping: c };
        // both free, 150 px apart, L = 100: T = k·50 = 5 on each end
        let mut rope =
            RefRope::new(RefEnd::free(v(0.0, 0.0)), RefEnd::free(v(150.0, 0.0)), 100.0, RefMetric::Magnitude)
                .with_solve(spring);
        rope.step();
        assert_eq!(rope.a.pos, v(5.0, 0.0));
        assert_eq!(rope.b.pos, v(145.0, 0.0));
        assert_eq!(rope.len_prev(), 150.0);
        // the positional solve does nothing for a spring
        assert!(rope.excess() > 0.0);
        // next frame: len = 140, rate = −10, T = 4 − 5 < 0 → 0: coasts
        rope.step();
        assert_eq!(rope.a.pos, v(10.0, 0.0));
        assert_eq!(rope.b.pos, v(140.0, 0.0));
        assert_eq!(rope.len_prev(), 140.0);

        // T/|d| clamps to 1: the pull never passes the neighbour in a frame
        let mut rope =
            RefRope::new(RefEnd::locked(v(0.0, 0.0)), RefEnd::free(v(0.0, 300.0)), 1.0, RefMetric::Manhattan)
                .with_solve(RefSolve::Spring { stiffness: 1.0, damping: 0.0 })
                .with_reel(RefReel { rate: 0.0, min: 1.0, max: 1.0 });
        rope.push_back(v(0.0, 299.0));
        rope.advance();
        assert_eq!(rope.b.pos, v(0.0, 299.0));

        // stretch rate uses len_prev from the last frame the spring ran, slack or not
        let mut rope = RefRope::new(
            RefEnd::locked(v(0.0, 0.0)),
            RefEnd::free(v(90.0, 0.0)).with_velocity(v(20.0, 0.0)),
            100.0,
            RefMetric::Magnitude,
        )
        .with_solve(spring);
        rope.advance(); // len 90: slack, len_prev ← 90; B → 110
        assert_eq!(rope.len_prev(), 90.0);
        assert_eq!(rope.b.pos, v(110.0, 0.0));
        rope.advance(); // len 110: T = 0.1·10 + 0.5·20 = 11
        assert!(close(rope.b.pos.x, 110.0 + 20.0 - 11.0, 1e-12));
    }

    #[test]
    fn domain_clamp() {
        let mut rope = RefRope::new(
            RefEnd::locked(v(0.0, 0.0)),
            RefEnd::free(v(16380.0, -16380.0)).with_velocity(v(100.0, -100.0)),
            32767.0,
            RefMetric::Magnitude,
        );
        rope.step();
        assert_eq!(rope.b.pos, v(POS_LIMIT, -POS_LIMIT));
        assert_eq!(rope.b.prev, v(16380.0, -16380.0));
    }

    #[test]
    fn reel_clamps() {
        let reel = RefReel { rate: 10.0, min: 50.0, max: 120.0 };
        let mut rope =
            RefRope::new(RefEnd::locked(v(0.0, 0.0)), RefEnd::free(v(0.0, 100.0)), 100.0, RefMetric::Magnitude)
                .with_reel(reel);
        let mut lengths = Vec::new();
        for _ in 0..4 {
            rope.step();
            lengths.push(rope.length);
        }
        assert_eq!(lengths, [110.0, 120.0, 120.0, 120.0]);
        rope.set_reel_rate(-30.0);
        assert_eq!(rope.reel, Some(RefReel { rate: -30.0, ..reel }));
        lengths.clear();
        for _ in 0..4 {
            rope.step();
            lengths.push(rope.length);
        }
        assert_eq!(lengths, [90.0, 60.0, 50.0, 50.0]);

        // off → on with the core's limits; len_prev is left alone (a reel
        // rate changes nothing about the length, as in the core)
        let mut rope = RefRope::new(RefEnd::locked(v(0.0, 0.0)), RefEnd::free(v(0.0, 5.0)), 3.0, RefMetric::Magnitude);
        rope.b.pos = v(0.0, 7.0);
        rope.set_reel_rate(-2.0);
        assert_eq!(rope.reel, Some(RefReel { rate: -2.0, min: LENGTH_MIN, max: LENGTH_MAX }));
        assert_eq!(rope.len_prev(), 5.0);
        rope.step();
        assert_eq!(rope.length, 1.0);
        rope.step();
        assert_eq!(rope.length, LENGTH_MIN);
        rope.set_reel_rate(256.0);
        for _ in 0..200 {
            rope.step();
        }
        assert_eq!(rope.length, LENGTH_MAX);

        // reeling in a rigid rope pulls the end in, the same frame
        let mut rope =
            RefRope::new(RefEnd::locked(v(0.0, 0.0)), RefEnd::free(v(0.0, 100.0)), 100.0, RefMetric::Magnitude)
                .with_solve(RefSolve::Rigid)
                .with_reel(RefReel { rate: -1.0, min: 10.0, max: 200.0 });
        rope.step();
        assert_eq!(rope.b.pos, v(0.0, 99.0));
    }

    /// A rigid pendulum (`L = len`, gravity `G` down, no friction) released
    /// at rest at `theta0` from the vertical below a locked pivot, run for
    /// `half_swings` half swings: the interpolated times (frames) of the
    /// zero crossings of `x − x_pivot`, and each half swing's amplitude
    /// (the largest `|θ|` between two crossings, the first from release).
    fn pendulum(theta0: f64, len: f64, half_swings: usize) -> (Vec<f64>, Vec<f64>) {
        let pivot = v(0.0, 0.0);
        let bob = pivot + v(theta0.sin(), theta0.cos()) * len;
        let mut rope = RefRope::new(RefEnd::locked(pivot), RefEnd::free(bob), len, RefMetric::Magnitude)
            .with_solve(RefSolve::Rigid)
            .with_gravity(v(0.0, G));
        let (mut crossings, mut amps) = (Vec::new(), Vec::new());
        let mut x_old = bob.x - pivot.x;
        let mut amp = theta0;
        let mut frame = 0u32;
        while crossings.len() < half_swings + 1 {
            rope.step();
            frame += 1;
            let r = rope.b.pos - pivot;
            amp = amp.max(r.x.atan2(r.y).abs());
            if (r.x < 0.0) != (x_old < 0.0) {
                // linear interpolation between the frames either side
                crossings.push(f64::from(frame) - r.x / (r.x - x_old));
                amps.push(amp);
                amp = 0.0;
            }
            x_old = r.x;
            assert!(frame < 100_000);
        }
        (crossings, amps)
    }

    /// `T ≈ 2π√(L/g)·(1 + θ₀²/16 + 11θ₀⁴/3072)`.
    fn period_formula(theta0: f64, len: f64, g: f64) -> f64 {
        let t2 = theta0 * theta0;
        core::f64::consts::TAU * (len / g).sqrt() * (1.0 + t2 / 16.0 + 11.0 * t2 * t2 / 3072.0)
    }

    #[test]
    fn pendulum_period_matches_formula() {
        // over 8 periods (16 half periods between the first and last crossing)
        let len = 100.0;
        for theta0 in [0.05, 0.1, 0.2] {
            let (c, _) = pendulum(theta0, len, 16);
            let measured = (c[16] - c[0]) / 8.0;
            let formula = period_formula(theta0, len, G);
            let err = measured / formula - 1.0;
            println!("θ₀ = {theta0}: period {measured:.4} frames, formula {formula:.4}, {:+.4}%", err * 100.0);
            assert!(err.abs() < 0.005, "θ₀ = {theta0}: {measured} vs {formula}");
        }
    }

    #[test]
    fn pendulum_large_amplitude_and_decay() {
        // The rigid solve projects B back along its new direction, which
        // shortens each frame's swing by the factor L/(L + g·cos θ): a drag
        // of γ ≈ g/L per frame, so the amplitude decays as e^(−γt/2).
        // Each half period, against the formula at that half swing's
        // amplitude:
        let len = 100.0;
        let gamma = G / len;
        for theta0 in [0.3, 0.6] {
            let (c, amps) = pendulum(theta0, len, 8);
            for i in 1..8 {
                let half = c[i] - c[i - 1];
                let formula = period_formula(amps[i], len, G) / 2.0;
                let err = half / formula - 1.0;
                println!(
                    "θ₀ = {theta0}, half swing {i}: amplitude {:.4}, {half:.4} frames, formula {formula:.4}, {:+.4}%",
                    amps[i],
                    err * 100.0
                );
                assert!(err.abs() < 0.002, "θ₀ = {theta0}, half swing {i}: {half} vs {formula}");
            }
            // small amplitude once decayed: e^(−γ·T/4) per half swing
            let ratio = amps[7] / amps[6];
            let expected = (-gamma * period_formula(0.0, len, G) / 4.0).exp();
            println!("θ₀ = {theta0}: decay per half swing {ratio:.4}, e^(−γT/4) = {expected:.4}");
            assert!((ratio / expected - 1.0).abs() < 0.01);
        }
    }
}
