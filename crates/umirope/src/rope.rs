//! `Rope`: two Verlet ends, the points between them, and the solve.
//!
//! # The model
//!
//! A rope is end A → `p₀ → p₁ → … → pₙ₋₁` → end B. The points are fixed
//! (scenery corners it wraps, or pulleys); only the ends move. Its length is
//!
//! ```text
//! len = |p₀ − A| + Σ|pᵢ₊₁ − pᵢ| + |B − pₙ₋₁|        (or |B − A| with no points)
//! ```
//!
//! in the rope's [`Metric`]. The middle sum never changes between pushes and
//! pops, so it is cached (`interior`) and a frame costs O(1) in the number
//! of points.
//!
//! # A frame ([`Rope::step`] = [`Rope::advance`] then [`Rope::constrain`])
//!
//! Each effect runs only if the rope's [`Config`] turns it on.
//!
//! 1. **Reel**: `L ← clamp(L + rate, min, max)` (px, px/frame).
//! 2. **Spring** (if the solve is [`Solve::Spring`]), from the positions at
//!    the start of the frame: `excess = len − L`; if `excess > 0`,
//!    `T = max(0, k·excess + c·(len − len_prev))` (px/frame²), and each free
//!    end is accelerated toward its neighbour by `T · d/|d|`, the factor
//!    `T/|d|` clamped to 1. Both ends feel the whole tension. `len_prev` is
//!    the length the spring saw last frame (part of the rope's state).
//! 3. **Verlet** for each free end ([`End`]):
//!    `vel = (pos − prev)·friction; prev = pos; pos += vel + gravity + accel`,
//!    then `pos` is clamped into the domain `|x|, |y| ≤ POS_LIMIT`.
//! 4. **Positional solve** (if the solve is [`Solve::Rigid`], [`Solve::Arc`]
//!    or [`Solve::Fraction`]): `excess = len − L`; a rope pulls but never
//!    pushes, so if `excess ≤ 0` nothing happens. Otherwise
//!    `amount = excess · fraction` (rigid: `fraction = 1`, no multiply), and
//!    each free end takes `share = amount/2` when both are free, `amount`
//!    when the other is locked. The end moves toward its neighbour:
//!    `pos += d · (share / |d|)`, `d = neighbour − pos`, `|d|` in the rope's
//!    metric — or onto the neighbour if `share ≥ |d|` (an end never passes
//!    it, and a zero-length segment is never divided by). `prev` is left
//!    alone: that is the Verlet trick that turns the correction into
//!    velocity. With no points, both ends use the one segment `A → B`,
//!    measured once, before either moves.
//!
//! **Arc** ([`Solve::Arc`]) is the same solve with one change: the end is
//! pulled along `d_prev = neighbour − prev` (its direction at the start of
//! the frame), scaled by the same `share / |d|`:
//! `pos += d_prev · (share / |d|)`. The Verlet prediction is
//! `2·pos − prev + g`; pulling it back along the old radius keeps the
//! tangential part of that step whole, where pulling along the new radius
//! (Rigid) shortens it by `L/(L + δ)` every frame (δ = the frame's stretch),
//! which is where the rigid rope's swing energy goes. Measured by the tests
//! in `tests/energy.rs`.
//!
//! The division `share / |d|` is `share · inv` with `inv` from the rope's
//! reciprocal method `R` (or from the metric itself for [`MagnitudeLut`]).
//!
//! **A path past 16.16's range.** Ends may be anywhere in the domain, so a
//! path can measure up to ~46,300 px (ends at opposite corners), or more
//! over points, where 16.16 holds less than 32768 px. Such a path (only
//! ends flung apart get there: a frame starts it, the solve brings it
//! back) is solved at an eighth of its size: `len/8`, `excess/8`,
//! `share/8` and `|d/8|`, whose ratio `share/|d|` is the one the move
//! needs (the spring likewise, `T/8`). The check costs the in-range path
//! nothing: it is the branch the metric and the sums take where they
//! would saturate ([`Metric::measure_fit`], `Real::add_fit`). The
//! public [`Rope::measured_length`] and [`Rope::excess`] still saturate at
//! 32768 px.
//!
//! [`MagnitudeLut`]: crate::MagnitudeLut

use core::marker::PhantomData;

use crate::end::End;
use crate::error::Error;
use crate::fx::Fx;
use crate::metric::{Magnitude, Metric};
use crate::ops::NoOps;
use crate::points::Points;
use crate::real::Real;
use crate::recip::{Lut, Recip};
use crate::vec2::Vec2;

#[cfg(all(test, not(feature = "compact")))]
mod compact_tests;
mod config;
pub(crate) use config::{domain_px, pos_px};
pub(crate) mod effects;
mod full;
mod plain;
mod plan;
pub mod raw;

pub use config::{Config, GRAVITY_LIMIT, LENGTH_MAX, POS_LIMIT, REEL_RATE_LIMIT, Reel, SUBSTEPS_LOG2_MAX, Side, Solve};
pub(crate) use config::{GRAVITY_ALLOWED, LENGTH_ALLOWED, PUSH_IN_DOMAIN, THROW_IN_DOMAIN};
use config::{check, check_config, check_end, check_in_reel, check_length, check_pos};
use effects::Effects;
pub use plain::HeldLengths;
use plan::Plan;

/// A rope with up to `CAP` points between its ends, in number system `N`,
/// measured by metric `M`, dividing by reciprocal method `R`.
///
/// Plain `Copy` data: snapshot and restore it by copying; equal ropes hash
/// equal.
///
/// ```
/// use umirope::{Config, End, FxRope, Vec2, fx};
/// let hook = End::locked(Vec2::new(fx!(0), fx!(0)));
/// let lure = End::free(Vec2::new(fx!(30), fx!(40)));
/// let cfg = Config::rigid().with_gravity(Vec2::new(fx!(0), fx!(0.25)));
/// let mut rope = FxRope::<4>::new(hook, lure, fx!(50), cfg)?;
/// for _ in 0..60 {
///     rope.step();
/// }
/// assert_eq!(rope.a().pos, Vec2::new(fx!(0), fx!(0))); // locked
/// assert!(rope.excess() <= fx!(0.001));
/// # Ok::<(), umirope::Error>(())
/// ```
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rope<N, M = Magnitude, R = Lut<256, 1>, const CAP: usize = 16> {
    a: End<N>,
    b: End<N>,
    points: Points<Vec2<N>, CAP>,
    /// Σ|pᵢ₊₁ − pᵢ| in metric `M` (cached; kept exact under push/pop).
    interior: N,
    /// The set length `L`.
    length: N,
    /// The length the spring saw last frame.
    len_prev: N,
    /// The config, as plain numbers: every field a defined value, zero
    /// where an effect is off (gravity is added as it is: an `Option`'s
    /// `None` payload is uninitialised, and a float step that computed with
    /// it and masked the result would run on whatever bits were there).
    effects: Effects<N>,
    /// What a frame runs, chosen whenever the config, a lock or the point
    /// count changes.
    plan: Plan,
    /// Always zero: with it the rope has no padding of its own, so its
    /// last bytes are a function of its state too (see [`raw`]).
    zero: [u8; 3],
    kind: PhantomData<fn() -> (M, R)>,
}

/// Hashes, in this order, the ends, the points by contents ([`Points`]'
/// hash), the cached interior length (exact under push and pop, so a
/// function of the points), the set length, the spring's last length and
/// the config; not the plan, which is derived from those, nor the zero
/// bytes: equal ropes hash equal, whatever history built them.
impl<N: core::hash::Hash + Copy + Default, M, R, const CAP: usize> core::hash::Hash for Rope<N, M, R, CAP> {
    fn hash<H: core::hash::Hasher>(&self, state: &mut H) {
        self.a.hash(state);
        self.b.hash(state);
        self.points.hash(state);
        self.interior.hash(state);
        self.length.hash(state);
        self.len_prev.hash(state);
        self.effects.config().hash(state);
    }
}

/// The everyday rope: 16.16, exact Euclidean length, 256-entry reciprocal
/// table with one Newton–Raphson step.
pub type FxRope<const CAP: usize = 16> = Rope<Fx, Magnitude, Lut<256, 1>, CAP>;

impl<N: Real, M: Metric, R: Recip, const CAP: usize> Rope<N, M, R, CAP> {
    /// A rope from end A to end B with set length `length` and no points.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] naming the field: a position (or `pos −
    /// velocity`) outside `(-16384, 16384)` px, a length outside
    /// `(0, 32767]` px or, with reeling on, outside the reel's
    /// `[min, max]`, or a config value outside its range.
    ///
    /// Ends anywhere in the domain are accepted, however far apart: a
    /// path longer than 16.16 can measure (32768 px; ends at opposite
    /// corners are 46341 px apart) is solved at an eighth of its size.
    pub fn new(a: End<N>, b: End<N>, length: N, config: Config<N>) -> Result<Self, Error> {
        check_end(&a, Side::A)?;
        check_end(&b, Side::B)?;
        check_length(length, "length")?;
        check_config(&config)?;
        check_in_reel(length, &config)?;
        let mut rope = Self {
            a,
            b,
            points: Points::new(),
            interior: N::ZERO,
            length,
            len_prev: N::ZERO,
            effects: Effects::of(&config),
            plan: Plan(0),
            zero: [0; 3],
            kind: PhantomData,
        };
        rope.replan();
        rope.len_prev = rope.measured_length();
        Ok(rope)
    }

    /// End A.
    #[must_use]
    #[inline]
    pub fn a(&self) -> &End<N> {
        &self.a
    }

    /// End B.
    #[must_use]
    #[inline]
    pub fn b(&self) -> &End<N> {
        &self.b
    }

    /// One end.
    #[must_use]
    #[inline]
    pub fn end(&self, side: Side) -> &End<N> {
        match side {
            Side::A => &self.a,
            Side::B => &self.b,
        }
    }

    /// Replaces one end (position, previous position, locked).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] if a coordinate (of `pos` or `prev`) is
    /// outside the domain; the rope is unchanged. An end read from the
    /// rope ([`Rope::end`]) is always accepted back and changes nothing.
    pub fn set_end(&mut self, side: Side, end: End<N>) -> Result<(), Error> {
        check_end(&end, side)?;
        match side {
            Side::A => self.a = end,
            Side::B => self.b = end,
        }
        self.replan();
        Ok(())
    }

    /// Derives the plan from the rest of the state: called by every
    /// mutator that can change it.
    #[inline]
    fn replan(&mut self) {
        self.plan = Plan::of(&self.effects, &self.a, &self.b, !self.points.is_empty());
    }

    /// The set length `L` (px).
    #[must_use]
    #[inline]
    pub fn length(&self) -> N {
        self.length
    }

    /// Sets `L`.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] outside `(0, 32767]` px or, with reeling on,
    /// outside the reel's `[min, max]`; the rope is unchanged.
    pub fn set_length(&mut self, length: N) -> Result<(), Error> {
        check_length(length, "length")?;
        check_in_reel(length, &self.config())?;
        self.length = length;
        Ok(())
    }

    /// The effects in force (rebuilt from the plain numbers the rope keeps
    /// them as: see [`raw`]).
    #[must_use]
    #[inline]
    pub fn config(&self) -> Config<N> {
        self.effects.config()
    }

    /// log2 of the substeps a frame, if substeps are on (the one field of
    /// [`Rope::config`] a frame loop asks for).
    #[must_use]
    #[inline]
    pub fn substeps_log2(&self) -> Option<u8> {
        self.effects.substeps()
    }

    /// Replaces the effects.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] naming the first field out of range, or
    /// `reel.min` / `reel.max` when the reel's limits would leave out the
    /// set length; the rope is unchanged.
    ///
    /// The spring's memory (the length it saw last frame, which its
    /// damping reads a stretch rate from) is kept, except when this call
    /// turns the spring on: then it starts from the length now, so that a
    /// stale length is not read as a stretch. Re-applying the same config,
    /// or changing gravity, friction, reeling or the spring's constants,
    /// leaves the trajectory exactly as it was.
    pub fn set_config(&mut self, config: Config<N>) -> Result<(), Error> {
        check_config(&config)?;
        if let Some(r) = config.reel {
            check(
                r.min,
                N::from_fx(Fx::EPSILON),
                self.length,
                "reel.min",
                "(0, length] px: the set length must stay in [reel.min, reel.max]",
            )?;
            check(r.max, self.length, N::from_fx(LENGTH_MAX), "reel.max", config::REEL_MAX_OF_LENGTH_ALLOWED)?;
        }
        let spring_on =
            matches!(config.solve, Some(Solve::Spring { .. })) && self.effects.solve != effects::SOLVE_SPRING;
        self.effects = Effects::of(&config);
        self.replan();
        if spring_on {
            self.len_prev = self.measured_length();
        }
        Ok(())
    }

    /// Sets the reel rate (px/frame, positive pays out), turning reeling on
    /// with limits `(0, 32767]` if it was off.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] outside `[-256, 256]`; the rope is unchanged.
    pub fn set_reel_rate(&mut self, rate: N) -> Result<(), Error> {
        let reel = match self.effects.reel() {
            Some(r) => Reel { rate, ..r },
            None => Reel { rate, min: N::from_fx(Fx::EPSILON), max: N::from_fx(LENGTH_MAX) },
        };
        self.set_config(Config { reel: Some(reel), ..self.config() })
    }

    /// The points between the ends, front (A's side) to back.
    #[must_use]
    #[inline]
    pub fn points(&self) -> &Points<Vec2<N>, CAP> {
        &self.points
    }

    /// The cached length between the first and last point.
    #[must_use]
    #[inline]
    pub fn interior_length(&self) -> N {
        self.interior
    }

    /// Validates a point to push and returns the interior length with the
    /// new segment `seg` (if there is a neighbouring point) added.
    fn grown_interior(&self, p: Vec2<N>, seg: Option<Vec2<N>>) -> Result<N, Error> {
        check_pos(p, "point.x", "point.y")?;
        if self.points.is_full() {
            return Err(Error::Full { capacity: CAP });
        }
        let Some(seg) = seg else { return Ok(self.interior) };
        let interior = self.interior + M::length(seg, &mut NoOps);
        let max = N::from_fx(LENGTH_MAX);
        check(interior, N::ZERO, max, "point (interior length)", "total interior length ≤ 32767 px")?;
        Ok(interior)
    }

    /// Pushes a point on the front (end A's side).
    ///
    /// # Errors
    /// [`Error::Full`] at capacity; [`Error::OutOfRange`] outside the
    /// domain, or if the interior length (between the first and last
    /// point) would measure more than 32767 px. On error the rope is
    /// unchanged.
    pub fn push_front(&mut self, p: Vec2<N>) -> Result<(), Error> {
        let interior = self.grown_interior(p, self.points.front().map(|q| q - p))?;
        // B's segment is the same before and after when there are points:
        // measured once
        let kept = self.end_measure(Side::B);
        let before = self.measured_keeping(kept);
        self.points.push_front(p).map_err(|_| Error::Full { capacity: CAP })?;
        self.interior = interior;
        self.carry_len_prev(before, kept);
        Ok(())
    }

    /// Pushes a point on the back (end B's side).
    ///
    /// # Errors
    /// [`Error::Full`] at capacity; [`Error::OutOfRange`] outside the
    /// domain, or if the interior length (between the first and last
    /// point) would measure more than 32767 px. On error the rope is
    /// unchanged.
    pub fn push_back(&mut self, p: Vec2<N>) -> Result<(), Error> {
        let interior = self.grown_interior(p, self.points.back().map(|q| p - q))?;
        let kept = self.end_measure(Side::A);
        let before = self.measured_keeping(kept);
        self.points.push_back(p).map_err(|_| Error::Full { capacity: CAP })?;
        self.interior = interior;
        self.carry_len_prev(before, kept);
        Ok(())
    }

    /// Pops the front point.
    ///
    /// # Errors
    /// [`Error::Empty`] if there are no points; the rope is unchanged.
    pub fn pop_front(&mut self) -> Result<Vec2<N>, Error> {
        // B's segment stays when a point is left after the pop
        let kept = if self.points.len() > 1 { self.end_measure(Side::B) } else { None };
        let before = self.measured_keeping(kept);
        let p = self.points.pop_front().ok_or(Error::Empty)?;
        self.interior = match self.points.front() {
            // subtracting the same value that was added: exact in 16.16
            Some(q) if self.points.len() > 1 => self.interior - M::length(q - p, &mut NoOps),
            _ => N::ZERO,
        };
        self.carry_len_prev(before, kept);
        Ok(p)
    }

    /// Pops the back point.
    ///
    /// # Errors
    /// [`Error::Empty`] if there are no points; the rope is unchanged.
    pub fn pop_back(&mut self) -> Result<Vec2<N>, Error> {
        let kept = if self.points.len() > 1 { self.end_measure(Side::A) } else { None };
        let before = self.measured_keeping(kept);
        let p = self.points.pop_back().ok_or(Error::Empty)?;
        self.interior = match self.points.back() {
            Some(q) if self.points.len() > 1 => self.interior - M::length(p - q, &mut NoOps),
            _ => N::ZERO,
        };
        self.carry_len_prev(before, kept);
        Ok(p)
    }

    /// After a push or pop (`before`: the measured length before it): the
    /// spring's `len_prev` moves by the same step as the measured length,
    /// so a point added off the rope's line (a pulley) is not read as a
    /// stretch rate on the next frame, and a wrap point on the line
    /// changes nothing.
    ///
    /// `kept`: the measure of an end's segment that the push or pop did not
    /// change ([`Rope::end_measure`]), or `None`.
    fn carry_len_prev(&mut self, before: N, kept: Option<(Side, N)>) {
        self.replan();
        self.len_prev = self.len_prev + (self.measured_keeping(kept) - before);
    }

    /// `side`'s end segment's measure, from the end to its neighbouring
    /// point (`None` with no points), as [`Rope::measured_length`] takes it.
    #[inline]
    fn end_measure(&self, side: Side) -> Option<(Side, N)> {
        let mut ops = NoOps;
        match side {
            Side::A => self.points.front().map(|p0| (side, M::length(p0 - self.a.pos, &mut ops))),
            Side::B => self.points.back().map(|pn| (side, M::length(pn - self.b.pos, &mut ops))),
        }
    }

    /// [`Rope::measured_length`], with the measure of one end's segment
    /// given (`kept`, [`Rope::end_measure`] of the same segment): the same
    /// sum, one root fewer.
    fn measured_keeping(&self, kept: Option<(Side, N)>) -> N {
        let mut ops = NoOps;
        match (self.points.front(), self.points.back(), kept) {
            (Some(_), Some(pn), Some((Side::A, la))) => la + self.interior + M::length(pn - self.b.pos, &mut ops),
            (Some(p0), Some(_), Some((Side::B, lb))) => M::length(p0 - self.a.pos, &mut ops) + self.interior + lb,
            _ => self.measured_length(),
        }
    }

    /// Locks or frees an end (a locked end never moves).
    #[inline]
    pub fn set_locked(&mut self, side: Side, locked: bool) {
        match side {
            Side::A => self.a.locked = locked,
            Side::B => self.b.locked = locked,
        }
        self.replan();
    }

    /// The rope's length now, in its metric (px), saturating at 32768 px
    /// (a longer path, which only ends flung apart reach, is solved right
    /// all the same: see the module doc).
    #[must_use]
    pub fn measured_length(&self) -> N {
        let mut ops = NoOps;
        match (self.points.front(), self.points.back()) {
            (Some(p0), Some(pn)) => {
                M::length(p0 - self.a.pos, &mut ops) + self.interior + M::length(pn - self.b.pos, &mut ops)
            }
            _ => M::length(self.b.pos - self.a.pos, &mut ops),
        }
    }

    /// `measured_length − L` (px): positive when the rope is stretched.
    #[must_use]
    pub fn excess(&self) -> N {
        self.measured_length() - self.length
    }

    /// One frame: [`advance`](Self::advance), then [`constrain`](Self::constrain).
    ///
    /// With substeps (`2ᵏ` a frame) the frame runs as `2ᵏ` such steps of
    /// `1/2ᵏ` frame each: velocity `pos − prev` is rescaled to the substep
    /// (`>> k`, rounded) and back (`<< k`) around them, and each substep
    /// uses gravity `>> 2k`, reel rate `>> k`, spring stiffness `>> 2k`,
    /// damping `>> k` and friction `1 − (1 − f) >> k` (the first-order
    /// split of `f` per frame). Those shifts round to the 16.16 grid: a
    /// per-frame figure below `2ᵏ` ulp (or `4ᵏ` for gravity) loses bits.
    ///
    /// After a substepped frame an end's velocity `pos − prev` is its
    /// velocity at the end of the frame (the last substep's, times `2ᵏ`),
    /// which is what the next frame continues from, not the frame's mean
    /// displacement: `prev` is then `pos − 2ᵏ·u`, clamped into the domain
    /// (an end moving fast away from the domain's edge keeps the part of
    /// its velocity that fits). A locked end's `prev` is left alone.
    #[inline]
    pub fn step(&mut self) {
        // one indexed call: the plan's low six bits pick the frame (the
        // plain frames by lock pattern, solve, points and gravity; the full
        // frame for every plan with `FULL` set; nothing when both ends are
        // locked and nothing else runs). The mask keeps any byte in range.
        let frames: &[fn(&mut Self); 64] = &Self::FRAMES;
        frames[usize::from(self.plan.0 & 63)](self)
    }

    /// Reel, spring and Verlet (steps 1–3 of the module doc). A wrapping
    /// layer runs between this and [`constrain`](Self::constrain).
    ///
    /// One indexed call, as [`step`](Self::step): each plan's advance is a
    /// function of its own, so a caller's code holds none of the others
    /// (what a game places in fast memory is the plan it runs).
    #[inline]
    pub fn advance(&mut self) {
        let advances: &[fn(&mut Self); 64] = &Self::ADVANCES;
        advances[usize::from(self.plan.0 & 63)](self)
    }

    /// The positional solve (step 4 of the module doc); a spring rope
    /// does nothing here. One indexed call, as [`advance`](Self::advance).
    #[inline]
    pub fn constrain(&mut self) {
        self.constrain_held(&mut HeldLengths::default());
    }

    /// [`constrain`](Self::constrain), reading the length of a locked
    /// end's segment from `held` when that end and its neighbouring point
    /// are where they were when `held` last measured it (and measuring it
    /// into `held` when not). The same result as `constrain`, bit for bit,
    /// for one square root less a frame: for a caller that keeps a rope's
    /// points and locked ends still from frame to frame, such as a
    /// wrapping layer with the hand locked.
    ///
    /// ```
    /// use umirope::rope::HeldLengths;
    /// use umirope::{Config, End, FxRope, Vec2, fx};
    ///
    /// let hand = End::locked(Vec2::from_ints(0, 0));
    /// let lure = End::free(Vec2::from_ints(60, 90));
    /// let mut rope = FxRope::<4>::new(hand, lure, fx!(100), Config::rigid())?;
    /// rope.push_front(Vec2::from_ints(10, 40))?; // a peg the line runs over
    /// let (mut plain, mut held) = (rope, HeldLengths::default());
    /// for _ in 0..3 {
    ///     plain.advance();
    ///     plain.constrain();
    ///     rope.advance();
    ///     rope.constrain_held(&mut held);
    ///     assert_eq!(rope, plain);
    /// }
    /// # Ok::<(), umirope::Error>(())
    /// ```
    #[inline]
    pub fn constrain_held(&mut self, held: &mut HeldLengths<N>) {
        let constrains: &[fn(&mut Self, &mut HeldLengths<N>); 64] = &Self::CONSTRAINS;
        constrains[usize::from(self.plan.0 & 63)](self, held)
    }
}
