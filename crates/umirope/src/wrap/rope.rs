//! `WrapRope`: a core [`Rope`] plus the wrap state kept in lock-step with
//! its points, and the per-frame wrap/unwrap rule.
//!
//! # A frame ([`WrapRope::step`])
//!
//! 1. [`Rope::advance`]: reel, spring, Verlet.
//! 2. End collision, if on ([`EndCollision`]): each free end's path
//!    `last → pos` is cut short at the first surface (and slid along it).
//! 3. **Wrap end A, then end B.** Each end's segment, from its pivot
//!    (the neighbouring point, or the other end) to the end, sweeps the
//!    triangle `(pivot, last, pos)` as the end moves along its path. The
//!    sweep is cut into sub-sweeps at each event, earliest first:
//!    - **wrap**: a corner `q` inside the swept region (below) that
//!      [`Corner::holds`] the rope. The first one is the one with the
//!      smallest sweep angle from the start direction `d`
//!      (`q₁` before `q₂` ⇔ `σ·((q₁−P) × (q₂−P)) > 0`); of corners at the
//!      same angle, the farthest. It is pushed on the end's side of the
//!      deque with its winding, and the sweep goes on from `q` with
//!      `d = q − P`.
//!    - **unwrap**: the pivot `P` is a wrap point and the segment passes
//!      its straight direction `u = P − F` (`F` the pivot's other
//!      neighbour), turning against the stored winding: the turn at `P`
//!      changes sign through 0 (not through a fold-back over the corner,
//!      which flips the sign too). It comes first unless the first corner
//!      is strictly before `u`. `P` is popped and the sweep goes on from
//!      `F` with `d = u`.
//!
//!    The swept region of a sub-sweep from pivot `P` with start direction
//!    `d`, end path `o → n`, `e = n − P` and `σ = sign(d × e)` is every `q ≠ P`
//!    with
//!
//!    ```text
//!    σ·(d × v) ≥ 0, and v points along d (d·v > 0) if it is 0   (at or past the start ray)
//!    σ·(v × e) > 0                                           (strictly before the final ray)
//!    q on P's side of the path line o → n, or on it          (v = q − P)
//!    ```
//!
//!    A corner on the path line is one the end passes exactly through (or
//!    starts on): it is swept only if the end leaves it over its solid, an
//!    edge ray strictly inside the triangle's angle at `q`
//!    (`leaves_over`). An end that runs along an edge, or passes through
//!    a corner and on away from the solid, leaves it unwrapped whichever
//!    way it came — which is what makes out-and-back paths retrace.
//!
//!    Every test is an exact sign of an `i64` product ([`super::orient`]).
//!    The boundaries are chosen so that nothing is pushed that would make
//!    a zero-length segment (`q ≠ P`; `q = n` lies on the final ray) and
//!    a rope exactly straight through a corner is unwrapped: the state at
//!    a position does not depend on which way the end arrived, so going
//!    out and back along one path pairs every wrap with an unwrap.
//! 4. [`Rope::constrain`] (with `Arc`, on a frame whose wraps moved a
//!    pivot, the layer's own step first: "Arc and wrapping" below); with
//!    end collision on, a free end the solve's rounding left strictly
//!    inside a solid or carried across a wall is put back, to a clear
//!    point that leaves its segment no longer ([`collide::settle`], which
//!    states the excess a rigid rope keeps); the ends' motion in it
//!    (along their segments, up to rounding) is swept the same way, and the end positions are remembered as the
//!    start of next frame's sweep.
//!
//! End A's sweep runs with end B where it was at the start of the frame;
//! B's runs with A where it is now: the segment moves first at one end,
//! then at the other, which sweeps the same final configuration.
//!
//! # A pivot on a wall
//!
//! A wrap point can lie on a wall: a box's corner on a wall drawn along
//! the box's top, say. The rope then meets the wall at its pivot, and a
//! segment lying exactly along the wall keeps no record of which side of
//! the wall it lies on. When its end rises off the wall on the side away
//! from the rope's other leg, the two legs are on opposite sides of the
//! wall and meet on it; the turn at the pivot reverses, and unwrapping
//! would join them in one straight segment through the wall, with no
//! corner for the sweep from the far neighbour to catch. So before an
//! unwrap the layer asks whether the straightened segment crosses
//! anything ([`SceneryQuery::crosses_segment`], exact) and, if it does,
//! whether the sweep that follows the unwrap finds a corner; if it finds
//! none the unwrap is refused, and the rope keeps its two clear legs until
//! the end comes back. Elsewhere a straightened segment that crosses a
//! shape always leaves one of its corners in that sweep (the shape cannot
//! enter through the rope's clear legs), which is wrapped next as before,
//! so the rule changes nothing there (found by the `wrap_invariant` fuzz
//! target; `regression_fuzz_both_ends_free_on_a_wall`).
//!
//! # Arc and wrapping
//!
//! The core's [`Solve::Arc`] is the SHAKE step of a Verlet integrator:
//! the end is pulled from its predicted position along the constraint's
//! gradient at the start of the frame, `pivot − prev`, which keeps the
//! swing's energy. A wrapping rope's constraint is the length of the taut
//! rope round the corners, whose gradient at `prev` points at the pivot the
//! end swung about *then*. When the frame's wraps or unwraps moved the
//! pivot, the core would pull toward the new one — off that direction,
//! ahead of the end as it wraps — with a multiplier `share/|d|` that
//! assumes the pull runs along the segment: a pendulum on a surface of many
//! small corners then gained a few percent over fifty periods. On those
//! frames the layer makes the step itself (`WrapRope::arc_step`): along
//! the start-of-frame direction, by the exact multiplier that leaves the
//! segment the length the solve would. `tests/arc_energy.rs` (wrap crate)
//! measures it.

use core::hash::{Hash, Hasher};

use super::collide::{self, EndCollision};
use super::corner::{Corner, CornerId};
use super::orient::{P, cross_sign, diff, dot_sign, sign};
use super::query::SceneryQuery;
use super::wedge::Wedge;
use crate::rope::{HeldLengths, POS_LIMIT};
use crate::rsqrt::isqrt_round;
use crate::wide::{leading_zeros_u64, mul_i32_i64, mul_i32_wide, mul_u32_wide};
use crate::{End, Error, Fx, Lut, Magnitude, Metric, NoOps, Points, Recip, Rope, Side, Solve, Vec2};

/// Which way the rope bends at a wrap point, traversed from end A to end
/// B, as seen on screen (y down).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Winding {
    /// Not a wrap: a point the layer did not make (a pulley). Never unwrapped.
    #[default]
    Pinned,
    /// Turning clockwise on screen (`(p − prev) × (next − p) > 0`).
    Clockwise,
    /// Turning counter-clockwise on screen.
    CounterClockwise,
}

impl Winding {
    /// `1` clockwise, `-1` counter-clockwise, `0` pinned.
    #[must_use]
    pub const fn sign(self) -> i32 {
        match self {
            Self::Pinned => 0,
            Self::Clockwise => 1,
            Self::CounterClockwise => -1,
        }
    }

    fn from_sign(s: i32) -> Self {
        match s {
            1.. => Self::Clockwise,
            0 => Self::Pinned,
            _ => Self::CounterClockwise,
        }
    }
}

/// The wrap state of one point of the rope's deque.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Wrap {
    /// The corner it sits on ([`CornerId::NONE`] for a pinned point).
    pub corner: CornerId,
    /// Which way the rope bends there.
    pub winding: Winding,
}

/// What happened during a frame's wrapping.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Event {
    /// A corner was pushed on `side`'s end of the deque.
    Wrapped {
        /// Which end's segment caught it.
        side: Side,
        /// The corner.
        corner: CornerId,
        /// The bend it holds.
        winding: Winding,
    },
    /// A wrap point was popped from `side`'s end of the deque.
    Unwrapped {
        /// Which end's segment straightened past it.
        side: Side,
        /// The corner.
        corner: CornerId,
    },
    /// A corner should have been wrapped but the rope refused the point
    /// ([`Error::Full`] when the deque is full; [`Error::OutOfRange`] if the
    /// interior length would pass its limit). Nothing was pushed, the rope
    /// and the wrap state are consistent, and that end's sweep stopped for
    /// this frame: its segment may cross the corner until it is unwrapped
    /// or room is made.
    Refused {
        /// Which end.
        side: Side,
        /// The corner it could not hold.
        corner: CornerId,
        /// The core's reason.
        error: Error,
    },
    /// An end had more events in one frame than [`EVENT_BUDGET`]; its
    /// sweep stopped there (only degenerate motion gets here).
    Budget {
        /// Which end.
        side: Side,
    },
    /// A free end hit a surface with [`EndCollision::Stick`] and locked
    /// there (the lure hooked on).
    Hooked {
        /// Which end.
        side: Side,
        /// Where it holds (px).
        at: P,
    },
    /// A thrown end ([`WrapRope::throw`]) pulled its line taut before it
    /// hooked on: the line ran out, and the end was pulled back to the hand
    /// (the line is stowed, the rope limp).
    PulledBack {
        /// Which end was thrown.
        side: Side,
        /// Where it was when the line ran out (px).
        at: P,
    },
    /// The frame did not run: the rope asks for something the wrapping
    /// layer does not do. Today that is substeps ([`substeps_refused`]):
    /// nothing moved.
    Unsupported {
        /// What was refused, naming the field.
        error: Error,
    },
}

/// Why a rope with substeps cannot wrap: the error
/// [`WrapRope::try_new`] returns and [`Event::Unsupported`] carries.
///
/// The wrap sweep runs once a frame, between the core's `advance` and
/// `constrain`; the core's substeps run both several times inside
/// `Rope::step`, which the layer never calls. Rather than silently run one
/// step a frame, the combination is refused.
#[must_use]
pub const fn substeps_refused() -> Error {
    Error::OutOfRange {
        field: "config.substeps_log2",
        allowed: "off (None) on a wrapping rope: wrapping runs one step a frame",
    }
}

/// The most wrap/unwrap events one end may have in one frame (beyond
/// it, [`Event::Budget`]).
pub const EVENT_BUDGET: usize = 256;

/// What the play verbs ([`WrapRope::throw`], [`WrapRope::release`]) left a
/// [`WrapRope`] doing. All `None` for a rope no verb touched.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct PlayState {
    /// The end in flight after a throw, until it hooks on or is pulled back.
    pub thrown: Option<Side>,
    /// The end stowed at the other one (the line let go of, or a missed
    /// throw pulled back).
    pub stowed: Option<Side>,
}

/// A core rope that wraps around a scenery ([`SceneryQuery`]).
///
/// Plain `Copy` data, like the rope: the wrap state is a fixed-capacity
/// deque of [`Wrap`] in lock-step with [`Rope::points`], plus the end
/// positions the next sweep starts from. The frame does not allocate.
///
/// ```
/// use umirope::wrap::{ArrayScenery, Event, Rect, Shapes, Storage, WrapRope};
/// use umirope::{Config, End, FxRope, Vec2, fx};
///
/// // a hook, and a box to the right of the line hanging from it
/// let boxes = [Rect::from_ints(110, 60, 140, 80)];
/// let mut storage = Storage::<4, 20, 16>::new();
/// let scenery = ArrayScenery::new(Shapes { boxes: &boxes, ..Shapes::default() }, storage.buffers(), 4)?;
/// let hook = End::locked(Vec2::from_ints(100, 0));
/// let lure = End::free(Vec2::from_ints(20, 100));
/// let cfg = Config::rigid().with_gravity(Vec2::new(fx!(0), fx!(0.25)));
/// let rope = FxRope::<8>::new(hook, lure, fx!(128), cfg)?;
/// let mut rope = WrapRope::try_new(rope)?;
/// let mut wrapped = 0;
/// for _ in 0..120 {
///     rope.step(&scenery, |e| wrapped += matches!(e, Event::Wrapped { .. }) as u32);
/// }
/// assert!(wrapped > 0); // it swung under the box and caught its corner
/// # Ok::<(), Box<dyn core::error::Error>>(())
/// ```
#[derive(Clone, Copy, Debug)]
pub struct WrapRope<M = Magnitude, R = Lut<256, 1>, const CAP: usize = 16> {
    rope: Rope<Fx, M, R, CAP>,
    wraps: Points<Wrap, CAP>,
    /// Where each end was when the rope was last consistent (A, B).
    last: [P; 2],
    collision: Option<EndCollision>,
    /// Per end (A, B), a sector about its pivot known to hold no corner: a
    /// cache, not state (equality and hashing leave it out).
    wedges: [Wedge; 2],
    /// The lengths of the locked ends' segments ([`HeldLengths`]): a
    /// cache, not state, like the wedges.
    held: HeldLengths<Fx>,
    /// Per end, the point the `Arc` solve pulls it toward at the start of
    /// the frame (its pivot then, or the other end's `prev`): set by
    /// [`wrap`](Self::wrap), read by [`constrain`](Self::constrain).
    arc_from: [P; 2],
    /// A throw in flight, a stowed line ([`super::play`]); all `None` for
    /// a rope no play verb touched.
    pub(super) play: PlayState,
    /// A cache, not state: `true` when the last quiet frame
    /// ([`quiet_frame`](Self::quiet_frame)) found end A unmoved, off its
    /// pivot and bent there, with at least two points (so its pivot and
    /// the pivot's neighbour are points), and nothing has pushed or popped
    /// a point or moved an end since. Every other way in (`rope_mut`,
    /// `set_end`, `advance`, `wrap`, `constrain`, a sweep past its first
    /// test, a new rope) clears it.
    a_settled: bool,
}

impl<M, R, const CAP: usize> PartialEq for WrapRope<M, R, CAP>
where
    Rope<Fx, M, R, CAP>: PartialEq,
{
    fn eq(&self, o: &Self) -> bool {
        self.rope == o.rope
            && self.wraps == o.wraps
            && self.last == o.last
            && self.collision == o.collision
            && self.play == o.play
    }
}

impl<M, R, const CAP: usize> Eq for WrapRope<M, R, CAP> where Rope<Fx, M, R, CAP>: Eq {}

impl<M, R, const CAP: usize> Hash for WrapRope<M, R, CAP>
where
    Rope<Fx, M, R, CAP>: Hash,
{
    fn hash<H: Hasher>(&self, h: &mut H) {
        self.rope.hash(h);
        self.wraps.hash(h);
        self.last.hash(h);
        self.collision.hash(h);
        // a rope no play verb touched hashes as it always did
        if self.play != PlayState::default() {
            self.play.hash(h);
        }
    }
}

/// The wrap state of a [`WrapRope`] apart from its rope: what a snapshot
/// must keep besides [`WrapRope::rope`] to restore the wrapping rope
/// exactly ([`WrapRope::state`], [`WrapRope::from_state`]). The per-end
/// wedges are a cache and are not part of it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct WrapState<const CAP: usize> {
    /// The wrap of each point, front (A's side) to back ([`WrapRope::wraps`]).
    pub wraps: Points<Wrap, CAP>,
    /// Where each end (A, B) was when the rope was last consistent: where
    /// the next sweep starts.
    pub last: [P; 2],
    /// Per end, the point the `Arc` solve pulls it toward, as
    /// [`WrapRope::wrap`] set it for the next [`WrapRope::constrain`].
    pub arc_from: [P; 2],
    /// The end-collision effect in force.
    pub collision: Option<EndCollision>,
    /// A throw in flight or a stowed line ([`WrapRope::play_state`]).
    pub play: PlayState,
}

impl<M: Metric, R: Recip, const CAP: usize> WrapRope<M, R, CAP> {
    /// The wrap state apart from the rope ([`WrapState`]).
    #[must_use]
    pub fn state(&self) -> WrapState<CAP> {
        WrapState {
            wraps: self.wraps,
            last: self.last,
            arc_from: self.arc_from,
            collision: self.collision,
            play: self.play,
        }
    }

    /// A wrapping rope from a rope and the wrap state [`state`](Self::state)
    /// gave: the same rope, wedges empty (a cache: the same events
    /// follow). A `wraps` deque not in lock-step with the rope's points is
    /// handled as [`wrap`](Self::wrap) handles it: every point pinned.
    #[must_use]
    pub fn from_state(rope: Rope<Fx, M, R, CAP>, state: WrapState<CAP>) -> Self {
        let WrapState { wraps, last, arc_from, collision, play } = state;
        Self {
            rope,
            wraps,
            last,
            collision,
            wedges: [Wedge::EMPTY; 2],
            held: HeldLengths::default(),
            arc_from,
            play,
            a_settled: false,
        }
    }
}

impl<M: Metric, R: Recip, const CAP: usize> WrapRope<M, R, CAP> {
    /// The caches the rope keeps besides its state: per end (A, B) its
    /// wedge, and the lengths of its locked ends' segments. For a caller
    /// that rebuilds the rope from its state each frame
    /// ([`from_state`](Self::from_state)) and keeps them beside it (the C
    /// ABI's `UmiropeWrapCache`).
    #[must_use]
    pub fn caches(&self) -> ([Wedge; 2], HeldLengths<Fx>) {
        (self.wedges, self.held)
    }

    /// Sets the caches ([`caches`](Self::caches)). Those of any rope of
    /// this metric give the same events, positions and points, bit for
    /// bit, as none (a wedge is used only on the scenery and about the
    /// pivot it was built for, a length only for the two points it was
    /// measured between).
    pub fn set_caches(&mut self, wedges: [Wedge; 2], held: HeldLengths<Fx>) {
        (self.wedges, self.held) = (wedges, held);
    }
}

impl<M: Metric, R: Recip, const CAP: usize> WrapRope<M, R, CAP> {
    /// Wraps a rope. Points it already has (pulleys) are pinned: they are
    /// never unwrapped.
    #[must_use]
    pub fn new(rope: Rope<Fx, M, R, CAP>) -> Self {
        let mut wraps = Points::new();
        for _ in rope.points().iter() {
            let _ = wraps.push_back(Wrap::default());
        }
        let last = [rope.a().pos, rope.b().pos];
        let arc_from = [arc_pivot(&rope, Side::A), arc_pivot(&rope, Side::B)];
        Self {
            rope,
            wraps,
            last,
            collision: None,
            wedges: [Wedge::EMPTY; 2],
            held: HeldLengths::default(),
            arc_from,
            play: PlayState::default(),
            a_settled: false,
        }
    }

    /// As [`WrapRope::new`], refusing a rope the layer cannot run.
    ///
    /// # Errors
    /// [`substeps_refused`] if the rope's config asks for substeps.
    pub fn try_new(rope: Rope<Fx, M, R, CAP>) -> Result<Self, Error> {
        if rope.substeps_log2().is_some() {
            return Err(substeps_refused());
        }
        Ok(Self::new(rope))
    }

    /// With the end-collision effect on (free ends stop at, or slide
    /// along, surfaces); `None` turns it off.
    #[must_use]
    pub fn with_end_collision(self, collision: Option<EndCollision>) -> Self {
        Self { collision, ..self }
    }

    /// The end-collision effect in force.
    #[must_use]
    pub fn end_collision(&self) -> Option<EndCollision> {
        self.collision
    }

    /// The rope.
    #[must_use]
    pub fn rope(&self) -> &Rope<Fx, M, R, CAP> {
        &self.rope
    }

    /// The rope, to change its ends, length, reel or config. Pushing or
    /// popping points through it breaks the lock-step: the next frame then
    /// pins every point (see [`WrapRope::new`]).
    pub fn rope_mut(&mut self) -> &mut Rope<Fx, M, R, CAP> {
        self.a_settled = false;
        &mut self.rope
    }

    /// The wrap state of each point, front (A's side) to back.
    #[must_use]
    pub fn wraps(&self) -> &Points<Wrap, CAP> {
        &self.wraps
    }

    /// Moves an end (a hand, a teleport): the next frame's sweep runs from
    /// where the end was to `end.pos`, so the rope wraps on the way.
    ///
    /// # Errors
    /// As [`Rope::set_end`]; nothing changes.
    pub fn set_end(&mut self, side: Side, end: End<Fx>) -> Result<(), Error> {
        self.a_settled = false;
        self.rope.set_end(side, end)
    }

    /// One frame: [`advance`](Self::advance), [`wrap`](Self::wrap),
    /// [`constrain`](Self::constrain). Events go to `on_event` as they
    /// happen, A's before B's.
    ///
    /// A rope whose config asks for substeps does not move:
    /// [`Event::Unsupported`] (see [`substeps_refused`]).
    pub fn step<S: SceneryQuery + ?Sized>(&mut self, scenery: &S, mut on_event: impl FnMut(Event)) {
        if self.rope.substeps_log2().is_some() {
            on_event(Event::Unsupported { error: substeps_refused() });
            return;
        }
        self.rope.advance();
        if self.collision.is_none()
            && self.play == PlayState::default()
            && self.wraps.len() == self.rope.points().len()
            && !scenery.is_empty()
            && let Some(stamp) = scenery.fingerprint()
        {
            self.quiet_frame(scenery, stamp, &mut on_event);
            return;
        }
        self.full_frame(scenery, &mut on_event);
    }

    /// [`wrap`](Self::wrap) then [`constrain`](Self::constrain): the frame
    /// of a rope that is not quiet (end collision on, a play verb in force,
    /// points changed behind the layer's back, a scenery with no
    /// fingerprint). Out of line, so that a rope that is always quiet
    /// (a ROM that places its hot code in fast memory) need not place it.
    #[inline(never)]
    fn full_frame<S: SceneryQuery + ?Sized>(&mut self, scenery: &S, on_event: &mut impl FnMut(Event)) {
        self.wrap(scenery, on_event);
        self.constrain(scenery, on_event);
    }

    /// [`wrap`](Self::wrap) then [`constrain`](Self::constrain) on the
    /// frame most frames are: no end collision, no play verb in force, the
    /// wrap state in lock-step with the points, and a scenery with a
    /// fingerprint. The same tests in the same order, written out so that
    /// what does not change between them is found once: end B's pivot and
    /// its straight direction serve both of its sweeps when nothing
    /// between them moved a point or end A.
    fn quiet_frame<S: SceneryQuery + ?Sized>(&mut self, scenery: &S, stamp: u64, on_event: &mut impl FnMut(Event)) {
        // B's end pair serves its arc pivot now and, if A's test pushes or
        // pops nothing, its sweeps' pivot
        let pts = self.rope.points();
        let back = pts.end_pair(true);
        // one point: it is both ends' pivot
        let front = if pts.len() == 1 { back } else { pts.end_pair(false) };
        self.arc_from = [front.map_or(self.rope.b().prev, |(q, _)| q), back.map_or(self.rope.a().prev, |(q, _)| q)];
        let [old_a, old_b] = self.last;
        let a = self.rope.a().pos;
        // whether every sweep so far ended in its first test
        let mut calm = true;
        if old_a != a {
            self.a_settled = false;
            calm = false;
            self.sweep_out(scenery, Side::A, old_a, a, old_b, false, on_event);
        } else if !self.a_settled {
            if self.unmoved_and_bent(front, Side::A, a, old_b) {
                self.a_settled = self.rope.points().len() >= 2;
            } else {
                calm = false;
                self.sweep_out(scenery, Side::A, old_a, a, old_b, false, on_event);
            }
        }
        let (a, b) = (self.rope.a().pos, self.rope.b().pos);
        let (p, wrap, far) = if calm {
            // `pivot` from the pair found above: no point was pushed or popped
            match back {
                Some((q, far)) => (q, self.wraps.back(), far.unwrap_or(a)),
                None => (a, None, a),
            }
        } else {
            self.pivot(Side::B, a)
        };
        let u = match wrap {
            Some(w) if w.winding != Winding::Pinned => diff(p, far),
            _ => P::ZERO,
        };
        let e = diff(b, p);
        let still = old_b == b && e != P::ZERO && (u == P::ZERO || u.cross(e) != 0);
        // B's wedge certified its sweep to `e` (and is about `p` and `u`)
        let mut certified = false;
        if !still {
            certified = self.wedges[1].certifies(stamp, p, u, diff(old_b, p), e);
            if !certified {
                calm = false;
                self.sweep_out(scenery, Side::B, old_b, b, a, true, on_event);
            }
        }
        // constrain
        let pre = [self.rope.a().pos, self.rope.b().pos];
        self.arc_step();
        self.rope.constrain_held(&mut self.held);
        let post_a = self.rope.a().pos;
        if pre[0] != post_a {
            self.a_settled = false;
            calm = false;
            self.sweep_out(scenery, Side::A, pre[0], post_a, pre[1], false, on_event);
        }
        let post_b = self.rope.b().pos;
        if pre[1] != post_b {
            // calm: no point was pushed or popped and end A is where B's
            // first sweep saw it, so its pivot and `u` are the same
            let e2 = diff(post_b, p);
            let certified = calm
                && if certified {
                    self.wedges[1].extends(e2)
                } else {
                    self.wedges[1].certifies(stamp, p, u, diff(pre[1], p), e2)
                };
            if !certified {
                // calm: the test above was the sweep's first test
                self.sweep_out(scenery, Side::B, pre[1], post_b, post_a, calm, on_event);
            }
        }
        self.last = [self.rope.a().pos, self.rope.b().pos];
    }

    /// `true` if `side`'s end, which did not move and is at `at`, has
    /// nothing to sweep: it is off its pivot, and the pivot is not a wrap
    /// point or the rope is not straight there (the test [`sweep`] starts
    /// with for an end that did not move, on its own). `pair` is the
    /// points' end pair on `side` ([`Points::end_pair`]).
    ///
    /// [`sweep`]: Self::sweep
    #[inline(always)]
    fn unmoved_and_bent(&self, pair: Option<(P, Option<P>)>, side: Side, at: P, other: P) -> bool {
        let back = matches!(side, Side::B);
        let Some((p, far)) = pair else {
            return at != other;
        };
        let wound = match if back { self.wraps.back() } else { self.wraps.front() } {
            Some(w) => w.winding != Winding::Pinned,
            None => false,
        };
        let e = diff(at, p);
        e != P::ZERO && (!wound || diff(p, far.unwrap_or(other)).cross(e) != 0)
    }

    /// The core's reel, spring and Verlet step.
    /// With substeps asked for, it does nothing (see [`WrapRope::step`]).
    pub fn advance(&mut self) {
        self.a_settled = false;
        if self.rope.substeps_log2().is_some() {
            return;
        }
        self.rope.advance();
    }

    /// The core's positional solve, then a sweep of the ends' motion
    /// during it, and remembers the end positions as the start of the next
    /// sweep.
    ///
    /// The solve moves each end toward its pivot, along its segment — up
    /// to the rounding of `d·(share/|d|)`, which can turn the segment by an
    /// ulp past a corner it was touching. Sweeping that motion too (it is
    /// almost always empty) keeps the invariant exact.
    ///
    /// With substeps asked for, it does nothing (see [`WrapRope::step`]).
    pub fn constrain<S: SceneryQuery + ?Sized>(&mut self, scenery: &S, on_event: &mut impl FnMut(Event)) {
        self.a_settled = false;
        if self.rope.substeps_log2().is_some() {
            return;
        }
        if self.play.thrown.is_some() {
            self.play_rules(on_event);
        }
        let pre = [self.rope.a().pos, self.rope.b().pos];
        if !scenery.is_empty() {
            self.arc_step();
        }
        self.rope.constrain_held(&mut self.held);
        if !scenery.is_empty() {
            for side in [Side::A, Side::B] {
                if self.collision_of(side).is_some() {
                    self.keep_out(scenery, side, pre[side as usize]);
                }
            }
        }
        if !scenery.is_empty() && self.wraps.len() == self.rope.points().len() {
            let post_a = self.rope.a().pos;
            if pre[0] != post_a {
                self.sweep(scenery, Side::A, pre[0], post_a, pre[1], on_event);
            }
            let post_b = self.rope.b().pos;
            if pre[1] != post_b {
                self.sweep(scenery, Side::B, pre[1], post_b, post_a, on_event);
            }
        }
        self.last = [self.rope.a().pos, self.rope.b().pos];
        // a line that went taut in the solve's frame is a miss before the
        // next frame's spring can pull the thrower
        // a rope no play verb touched pays two tests a frame
        if self.play.thrown.is_some() {
            self.play_rules(on_event);
        }
        if self.play.stowed.is_some() {
            self.follow_hand();
        }
    }

    /// The `Arc` solve on a frame whose wraps or unwraps moved an end's
    /// pivot: the step the core's solve takes, made with the direction and
    /// the exact multiplier it stands for (module doc, "Arc and wrapping").
    ///
    /// Each free end moves from its predicted position `x` along `û`, the
    /// unit direction from its `prev` toward the point the solve pulled it
    /// toward at the start of the frame (`arc_from`), until its segment to
    /// its pivot `p` has the length the solve leaves it, `t = |x − p| −
    /// share`: `x' = x + λû`, `|x − p + λû| = t`, so with `a = x − p` and
    /// `b = a·û`, `λ = −b − √(b² − |a|² + t²)` (the near root). Exact `i64`
    /// products and the digit-by-digit square root; no divide. An end whose
    /// line along `û` misses that circle is left to the core's solve, which
    /// then runs as always (and finds the other ends' share done).
    fn arc_step(&mut self) {
        if !matches!(self.rope.config().solve, Some(Solve::Arc)) {
            return;
        }
        let now = [arc_pivot(&self.rope, Side::A), arc_pivot(&self.rope, Side::B)];
        if now == self.arc_from {
            // the pivots the solve pulls toward are those of the frame's start
            return;
        }
        self.arc_pull(now);
    }

    /// [`arc_step`](Self::arc_step) past its tests: a frame whose wraps or
    /// unwraps moved a pivot (an event frame: cold).
    #[cold]
    #[inline(never)]
    fn arc_pull(&mut self, now: [P; 2]) {
        let excess = self.rope.excess();
        if excess <= Fx::ZERO {
            return;
        }
        let (a_end, b_end) = (*self.rope.a(), *self.rope.b());
        let share = if !a_end.locked && !b_end.locked { Fx::from_bits(excess.to_bits() >> 1) } else { excess };
        for (side, end) in [(Side::A, a_end), (Side::B, b_end)] {
            let i = side as usize;
            let (Some(&p), Some(&from)) = (now.get(i), self.arc_from.get(i)) else { continue };
            let u = from - end.prev;
            if end.locked || u == P::ZERO {
                continue;
            }
            let a = end.pos - p;
            let len = M::length(a, &mut NoOps);
            let pos = if share >= len {
                p
            } else {
                let t = (len - share).to_bits();
                let uh = collide::unit(u);
                // b = a·û, 16.16 in i64; b² − |a|² + t², Q32.32. |a| < 2^31.5
                // raw (its components are i32) and |û| < 1 + 2⁻⁸, so
                // |b| < 2³² (Cauchy–Schwarz), b² < 2^63.1 and b² + t² < 2⁶⁴:
                // the sum is exact in u64, and negative exactly when
                // b² + t² < |a|²
                let b = a.dot(uh) >> 16;
                let bb = mul_u32_wide(b.unsigned_abs() as u32, b.unsigned_abs() as u32);
                let Some(disc) = (bb + mul_i32_wide(t, t) as u64).checked_sub(a.length_squared()) else { continue };
                // √disc < 2³²: an i64
                let lambda = -b - isqrt_round(disc) as i64;
                if lambda < 0 {
                    continue;
                }
                // λ < 2³³ and |û| components ≤ 2¹⁶ + a few: the product fits in i64
                let step = |c: Fx| Fx::saturate_bits((mul_i32_i64(c.to_bits(), lambda) + (1 << 15)) >> 16);
                (end.pos + Vec2::new(step(uh.x), step(uh.y))).clamp(-POS_LIMIT, POS_LIMIT)
            };
            let _ = self.rope.set_end(side, End { pos, ..end });
        }
    }

    /// With end collision on, the solve may not carry a free end into a
    /// solid or across a wall, nor be undone by keeping it out: the end
    /// goes to the nearest clear point no farther from its pivot, in the
    /// rope's metric, than the solve left it ([`collide::settle`]). Exact.
    fn keep_out<S: SceneryQuery + ?Sized>(&mut self, scenery: &S, side: Side, before: P) {
        let end = *self.rope.end(side);
        if end.locked || end.pos == before {
            return;
        }
        let other = match side {
            Side::A => self.rope.b().pos,
            Side::B => self.rope.a().pos,
        };
        let pivot = self.pivot(side, other).0;
        // no longer than the solve left it, or, if it put the end on its
        // pivot (a wall's vertex: the end may not land there), than a point
        // 2 ulps off it on both axes
        let two = Fx::from_bits(2);
        let reach = M::length(end.pos - pivot, &mut NoOps).max(M::length(Vec2::new(two, two), &mut NoOps));
        let fits = |q: P| M::length(q - pivot, &mut NoOps) <= reach;
        let pos = collide::settle(scenery, pivot, before, end.pos, fits);
        if pos == end.pos {
            return;
        }
        // within the domain: a point of the solve's motion or a neighbour of one
        if self.rope.set_end(side, End { pos, ..end }).is_err() {
            let _ = self.rope.set_end(side, End { pos: before, ..end });
        }
    }

    /// `true` if the triangle `(p, p + d, p + e)` swept by `side`'s segment
    /// holds no corner by `side`'s wedge ([`super::wedge`]). A wedge that
    /// does not cover it is rebuilt about `e` first if its pivot stays put
    /// (a point of the rope, or the pivot the wedge was last asked about),
    /// its angle about sixteen frames of this motion each way (at least
    /// `tan α = 1/8`), and kept
    /// clipped to the bent side of `u`, the pivot's straight direction if
    /// it is a wrap point (`0` if not). A cache only: `false` sends the
    /// sweep to the corner query, which finds the same corners the wedge
    /// would have ruled out.
    #[inline]
    #[allow(clippy::too_many_arguments)]
    fn clear<S: SceneryQuery + ?Sized>(
        &mut self,
        scenery: &S,
        side: Side,
        p: P,
        u: P,
        fixed: bool,
        d: P,
        e: P,
    ) -> bool {
        let Some(stamp) = scenery.fingerprint() else { return false };
        let Some(w) = self.wedges.get_mut(side as usize) else { return false };
        if w.covers(stamp, p, d, e) {
            return true;
        }
        let i = side as usize;
        let moved = self.rope.end(side).pos - self.last.get(i).copied().unwrap_or_default();
        let Some(w) = self.wedges.get_mut(i) else { return false };
        *w = rebuild(scenery, stamp, w, p, fixed, moved, e, !M::EUCLIDEAN);
        let covered = w.covers(stamp, p, d, e);
        // kept clipped to the pivot's bent side (`u`, if it is a wrap
        // point), for the next sweeps' first test ([`Wedge::certifies`])
        if u != P::ZERO {
            *w = w.clipped(u, e);
        }
        covered
    }

    /// End collision (if on), then the wrap/unwrap sweep of both ends from
    /// where they were at the last [`constrain`](Self::constrain) (or
    /// construction) to where they are now. An empty scenery costs one
    /// branch.
    ///
    /// With substeps asked for, it reports [`Event::Unsupported`] and does
    /// nothing (see [`WrapRope::step`]).
    pub fn wrap<S: SceneryQuery + ?Sized>(&mut self, scenery: &S, on_event: &mut impl FnMut(Event)) {
        self.a_settled = false;
        if self.rope.substeps_log2().is_some() {
            on_event(Event::Unsupported { error: substeps_refused() });
            return;
        }
        if self.wraps.len() != self.rope.points().len() {
            // points were pushed or popped behind our back: pin them all
            *self = Self { collision: self.collision, last: self.last, play: self.play, ..Self::new(self.rope) };
        }
        if scenery.is_empty() {
            return;
        }
        self.arc_from = [arc_pivot(&self.rope, Side::A), arc_pivot(&self.rope, Side::B)];
        if self.collision.is_none() && self.play == PlayState::default() {
            // no end collision (`collision_of` is `None` for both ends):
            // each end's one leg, as below
            let [old_a, old_b] = self.last;
            let a = self.rope.a().pos;
            self.sweep(scenery, Side::A, old_a, a, old_b, on_event);
            let (a, b) = (self.rope.a().pos, self.rope.b().pos);
            self.sweep(scenery, Side::B, old_b, b, a, on_event);
            return;
        }
        for side in [Side::A, Side::B] {
            let i = side as usize;
            let old = self.last[i];
            let end = *self.rope.end(side);
            // A sweeps with B where it was; B with A where it is now
            let other = match side {
                Side::A => self.last[1],
                Side::B => self.rope.a().pos,
            };
            let mut legs = [old, end.pos, end.pos];
            let mut n = 2;
            let mut hooked = None;
            if let Some(mode) = self.collision_of(side).filter(|_| !end.locked) {
                let pivot = self.pivot(side, other).0;
                if let Some(hit) = scenery.resolve_end(mode, pivot, old, end) {
                    legs = [old, hit.via, hit.end.pos];
                    n = 3;
                    // within the domain: both points came from it
                    if self.rope.set_end(side, hit.end).is_ok() && hit.end.locked {
                        hooked = Some(hit.end.pos);
                    }
                }
            }
            // a stowed line wraps nothing: its ends are together
            let sweeps = if self.play.stowed.is_some() { 1 } else { n };
            for k in 1..sweeps {
                if !self.sweep(scenery, side, legs[k - 1], legs[k], other, on_event) {
                    break;
                }
            }
            if let Some(at) = hooked {
                if self.beyond_reach(side) {
                    // stuck where the line cannot reach: it stops there, free
                    let _ = self.rope.set_end(side, End { locked: false, ..*self.rope.end(side) });
                } else {
                    on_event(Event::Hooked { side, at });
                }
            }
        }
    }

    /// Whether `side`'s end, just locked by `Stick`, holds the rope longer
    /// than its set length with the other end locked too: no solve could
    /// take the excess out again (a spring's line may stretch, and so is
    /// never beyond its reach). Such an end stops where it hit, free, and
    /// the solve pulls it back.
    #[cold]
    fn beyond_reach(&self, side: Side) -> bool {
        let other = match side {
            Side::A => self.rope.b(),
            Side::B => self.rope.a(),
        };
        let solve = self.rope.config().solve;
        other.locked && !matches!(solve, None | Some(Solve::Spring { .. })) && self.rope.excess() > Fx::ZERO
    }

    /// The pivot of `side`'s segment, its wrap (if it is a point) and the
    /// pivot's other neighbour.
    fn pivot(&self, side: Side, other: P) -> (P, Option<Wrap>, P) {
        let back = matches!(side, Side::B);
        match self.rope.points().end_pair(back) {
            Some((p, far)) => {
                let wrap = if back { self.wraps.back() } else { self.wraps.front() };
                (p, wrap, far.unwrap_or(other))
            }
            None => (other, None, other),
        }
    }

    /// Sweeps `side`'s segment as its end moves `old → new` (see the
    /// module doc). Returns `false` if the sweep had to stop early.
    ///
    /// Most frames end in the first test: no unwrap, and no corner to find
    /// (the end did not turn about its pivot, or the triangle it swept lies
    /// in its wedge, [`WrapRope::clear`]).
    #[inline(always)]
    fn sweep<S: SceneryQuery + ?Sized>(
        &mut self,
        scenery: &S,
        side: Side,
        old: P,
        new: P,
        other: P,
        on_event: &mut impl FnMut(Event),
    ) -> bool {
        self.sweep_tested(scenery, side, old, new, other, false, on_event)
    }

    /// [`sweep`](Self::sweep), its first test skipped if `tested`: the
    /// caller made it (on the same pivot, line and points) and it failed.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn sweep_tested<S: SceneryQuery + ?Sized>(
        &mut self,
        scenery: &S,
        side: Side,
        old: P,
        new: P,
        other: P,
        tested: bool,
        on_event: &mut impl FnMut(Event),
    ) -> bool {
        let (p, wrap, far) = self.pivot(side, other);
        // every point here is in the domain: the differences are exact
        let (d, e) = (diff(old, p), diff(new, p));
        // a wrap point unwraps where the segment passes its straight
        // direction u (a pinned point or the other end never does): a
        // wedge clipped to u's bent side certifies both that and no corner
        let u = match wrap {
            Some(w) if w.winding != Winding::Pinned => diff(p, far),
            _ => P::ZERO,
        };
        // an end that did not move sweeps nothing, and unwraps its pivot
        // only if it lies on it or the rope is straight there (`unwraps`,
        // no rotation): neither when the turn at a wrap point is not 0
        if tested {
            // the caller's first test failed: on to the corner query
        } else if old == new && d != P::ZERO && (u == P::ZERO || u.cross(e) != 0) {
            return true;
        } else if let Some(stamp) = scenery.fingerprint()
            && let Some(w) = self.wedges.get_mut(side as usize)
            && w.certifies(stamp, p, u, d, e)
        {
            return true;
        }
        let sigma = cross_sign(d, e);
        let unwrap = wrap.is_some_and(|w| unwraps(side, p - far, d, e, sigma, w.winding));
        // the triangle (p, old, new) in a sector known to hold no corner: none to find
        let clear = sigma == 0 || self.clear(scenery, side, p, u, wrap.is_some(), d, e);
        if clear && !unwrap {
            return true;
        }
        self.sweep_events(scenery, side, old, new, other, clear, on_event)
    }

    /// [`sweep_tested`](Self::sweep_tested), out of line: the quiet frame's
    /// sweeps, which run only when its own first tests fail (a wedge to
    /// rebuild, an event), share one copy.
    #[inline(never)]
    #[allow(clippy::too_many_arguments)]
    fn sweep_out<S: SceneryQuery + ?Sized>(
        &mut self,
        scenery: &S,
        side: Side,
        old: P,
        new: P,
        other: P,
        tested: bool,
        on_event: &mut impl FnMut(Event),
    ) -> bool {
        self.sweep_tested(scenery, side, old, new, other, tested, on_event)
    }

    /// The sweep past its first test: the sub-sweeps one event at a time
    /// (`clear`: the first one has no corner to find).
    #[inline(never)]
    #[allow(clippy::too_many_arguments)]
    fn sweep_events<S: SceneryQuery + ?Sized>(
        &mut self,
        scenery: &S,
        side: Side,
        old: P,
        new: P,
        other: P,
        clear: bool,
        on_event: &mut impl FnMut(Event),
    ) -> bool {
        // a point may be pushed or popped
        self.a_settled = false;
        let mut start: Option<P> = None;
        for _ in 0..EVENT_BUDGET {
            let (p, wrap, far) = self.pivot(side, other);
            let d = start.unwrap_or(old - p);
            let e = new - p;
            let sigma = cross_sign(d, e);
            let u = p - far;
            let unwrap = wrap.is_some_and(|w| unwraps(side, u, d, e, sigma, w.winding));
            let first = if sigma == 0 || (start.is_none() && clear) {
                None
            } else {
                first_corner(scenery, p, d, e, sigma, old, new)
            };
            let pop = match first {
                None => unwrap,
                Some((_, v)) => unwrap && sigma * cross_sign(u, v) >= 0,
            };
            // a pivot on a wall: the straightened segment must not cross
            // it with no corner to catch it (module doc, "A pivot on a wall")
            let pop = pop && !through_pivot(scenery, far, u, new - far, old, new);
            if pop {
                let w = wrap.unwrap_or_default();
                let popped = match side {
                    Side::A => self.rope.pop_front().map(|_| self.wraps.pop_front()),
                    Side::B => self.rope.pop_back().map(|_| self.wraps.pop_back()),
                };
                debug_assert!(popped.is_ok());
                on_event(Event::Unwrapped { side, corner: w.corner });
                start = Some(u);
                continue;
            }
            let Some((id, v)) = first else { return true };
            let q = p + v;
            // the bend at q, traversed A → B: A → q → p, or p → q → B
            let bend = match side {
                Side::A => cross_sign(q - new, p - q),
                Side::B => cross_sign(v, new - q),
            };
            let w = Wrap { corner: id, winding: Winding::from_sign(bend) };
            let pushed = match side {
                Side::A => self.rope.push_front(q),
                Side::B => self.rope.push_back(q),
            };
            if let Err(error) = pushed {
                on_event(Event::Refused { side, corner: id, error });
                return false;
            }
            let ok = match side {
                Side::A => self.wraps.push_front(w),
                Side::B => self.wraps.push_back(w),
            };
            debug_assert!(ok.is_ok(), "the wrap deque has the rope's capacity");
            on_event(Event::Wrapped { side, corner: id, winding: w.winding });
            start = Some(v);
        }
        on_event(Event::Budget { side });
        false
    }
}

/// The point the core's `Arc` solve pulls `side`'s end toward: its
/// neighbouring point, or with no points the other end's `prev`.
fn arc_pivot<M: Metric, R: Recip, const CAP: usize>(rope: &Rope<Fx, M, R, CAP>, side: Side) -> P {
    let pts = rope.points();
    match side {
        Side::A => pts.front().unwrap_or(rope.b().prev),
        Side::B => pts.back().unwrap_or(rope.a().prev),
    }
}

/// A new wedge for a sweep from `p` that `w` does not cover: built about
/// `e` if the pivot stays put (`fixed`, or the pivot `w` was asked about),
/// else a placeholder remembering `p`. `tan α = 2⁻ˢ` is about sixteen times
/// the angle the end turns in a frame, `|e × moved| / |e|²`, and at least
/// `1/8`: a slow end (a swing starting from rest) speeds up, and a wedge
/// as narrow as its first frames' turn would be rebuilt every few frames
/// (the nearest corners narrow it anyway).
#[inline(never)]
#[allow(clippy::too_many_arguments)]
fn rebuild<S: SceneryQuery + ?Sized>(
    scenery: &S,
    stamp: u64,
    w: &Wedge,
    p: P,
    fixed: bool,
    moved: P,
    e: P,
    wide: bool,
) -> Wedge {
    if !fixed && !w.is_about(stamp, p) {
        return Wedge::placeholder(stamp, p);
    }
    let lg = |x: u64| u64::BITS - leading_zeros_u64(x);
    let turn = e.cross(moved).unsigned_abs();
    let s = lg(e.length_squared()).saturating_sub(lg(turn)).saturating_sub(4).min(3);
    Wedge::build_reaching(scenery, stamp, p, e, s, wide)
}

/// Whether the wrap point `p` (other neighbour `far`, winding `w`) is
/// unwrapped in the sub-sweep of `side`'s segment from direction `d` to
/// `e = end − p` (sense `sigma`): the segment passes the straight direction
/// `u = p − far` (at or past `d`, at or before `e`) turning the unwinding
/// way (`sigma = w` for A, `−w` for B). Passing `−u` instead (folding back
/// over the corner) flips the turn's sign too but unwraps nothing. An end
/// that starts on `p` (`d = 0`) or passes exactly through it unwraps it if
/// its turn at `e` is the unwound one or straight. One that ends on `p`
/// unwraps it: `far → p → end` is then the straight `far → end`, the same
/// polyline, and a corner at the end's position is never wrapped on the
/// way out, so the state at a position does not depend on the way the end
/// came (`regression_an_end_landing_on_its_pivot_unwraps_it`). Exact.
fn unwraps(side: Side, u: P, d: P, e: P, sigma: i32, w: Winding) -> bool {
    let w = match side {
        Side::A => w.sign(),
        Side::B => -w.sign(),
    };
    if w == 0 {
        return false;
    }
    if e == P::ZERO {
        return true;
    }
    let straight = |x: P| cross_sign(u, x) == 0 && sign(u.dot(x)) > 0;
    if sigma == 0 {
        // no rotation. An end that starts on p, or passes through it (its
        // direction reverses), is judged by where it ends up: unwrapped if
        // its turn there is the unwound one, as a sweep past u would leave it
        let through = d == P::ZERO || sign(d.dot(e)) < 0;
        return straight(e) || (through && w * cross_sign(u, e) > 0);
    }
    if sigma != w {
        return false;
    }
    let from = sigma * cross_sign(d, u);
    let to = sigma * cross_sign(u, e);
    (from > 0 || (from == 0 && sign(d.dot(u)) > 0)) && (to > 0 || straight(e))
}

/// Whether unwrapping a pivot would join its two legs in a segment
/// `far → new` through the scenery that the sweep from `far` (start
/// direction `u`, to `e = new − far`) cannot catch on a corner: the
/// scenery then enters that sweep's triangle through the pivot itself, a
/// wrap point lying on a wall (module doc, "A pivot on a wall"). Asked
/// only on an unwrap. Exact.
#[cold]
fn through_pivot<S: SceneryQuery + ?Sized>(scenery: &S, far: P, u: P, e: P, old: P, new: P) -> bool {
    if !scenery.crosses_segment(far, new) {
        return false;
    }
    let sigma = cross_sign(u, e);
    sigma == 0 || first_corner(scenery, far, u, e, sigma, old, new).is_none()
}

/// The first corner the sub-sweep from `p` reaches (module doc), as its id
/// and `v = q − p`.
fn first_corner<S: SceneryQuery + ?Sized>(
    scenery: &S,
    p: P,
    d: P,
    e: P,
    sigma: i32,
    old: P,
    new: P,
) -> Option<(CornerId, P)> {
    // corners and the rope's points are in the domain: differences are exact
    let path = diff(new, old);
    let sp = cross_sign(path, diff(p, old));
    if sp == 0 {
        // the pivot is on the end's path: the segment slides along it, sweeping nothing
        return None;
    }
    let mut best: Option<(CornerId, P)> = None;
    let lo = Vec2::new(p.x.min(old.x).min(new.x), p.y.min(old.y).min(new.y));
    let hi = Vec2::new(p.x.max(old.x).max(new.x), p.y.max(old.y).max(new.y));
    scenery.for_each_corner_in(lo, hi, |id, c| {
        let v = diff(c.pos, p);
        // a corner on the path line is one the end passes through: it is
        // swept only if the end leaves it over its solid
        if !in_sweep(c, v, d, e, sigma) {
            return;
        }
        let side = sp * cross_sign(path, diff(c.pos, old));
        if side < 0 || (side == 0 && !leaves_over(c, diff(p, c.pos), path)) {
            return;
        }
        best = match best {
            None => Some((id, v)),
            Some((bid, w)) => {
                let s = sigma * cross_sign(v, w);
                let (lv, lw) = (v.length_squared(), w.length_squared());
                let first = s > 0 || (s == 0 && (lv > lw || (lv == lw && id < bid)));
                if first { Some((id, v)) } else { best }
            }
        };
    });
    best
}

/// Whether an end leaving the corner `c` along `t`, on a segment running
/// from `c` toward its pivot along `w`, sweeps over the corner's solid:
/// the swept triangle's angle at `c` (between `w` and `t`) overlaps the
/// solid's angle (between its edge rays) — an edge ray strictly inside the
/// triangle's angle, or (a solid corner) `w` or `t` strictly inside the
/// solid's, or the two angles the same. For a wall only the rays block.
/// An end that slides along an edge, or leaves a corner the other way
/// (back past the pivot's side), leaves the straight rope clear. Exact.
fn leaves_over(c: &Corner, w: P, t: P) -> bool {
    // x strictly inside the angle from a to b (less than a half turn)
    let inside = |a: P, b: P, x: P| {
        let k = cross_sign(a, b);
        k != 0 && k * cross_sign(a, x) > 0 && k * cross_sign(x, b) > 0
    };
    let same = |a: P, b: P| cross_sign(a, b) == 0 && dot_sign(a, b) > 0;
    if cross_sign(w, t) == 0 {
        return false;
    }
    if c.rays.iter().any(|&r| inside(w, t, r)) {
        return true;
    }
    let [r0, r1] = c.rays;
    c.solid && (inside(r0, r1, w) || inside(r0, r1, t) || (same(r0, w) && same(r1, t)) || (same(r0, t) && same(r1, w)))
}

/// The wedge part of the swept region, and the corner's own test.
fn in_sweep(c: &Corner, v: P, d: P, e: P, sigma: i32) -> bool {
    if v == P::ZERO {
        return false;
    }
    let s = sigma * cross_sign(d, v);
    if s < 0 || (s == 0 && sign(d.dot(v)) <= 0) {
        return false;
    }
    sigma * cross_sign(v, e) > 0 && c.holds(v, sigma)
}
