//! `play`: the game's throw and release on a wrapping rope — a thrown end
//! that hooks on where it lands, or is pulled back when the line runs out,
//! and a line let go of and stowed at the hand.
//!
//! The core's verbs ([`crate::play`]) move ends and switch the solve; what
//! needs the scenery and a memory of the throw is here, in the layer that
//! has both. The memory is [`PlayState`]: which end is in flight, and which
//! (if any) is stowed at the other.
//!
//! # A frame with a throw in flight
//!
//! - The thrown end collides as [`EndCollision::Stick`] whatever the
//!   rope's own end collision is (the other end keeps the rope's): where it
//!   meets a surface it locks, [`Event::Hooked`].
//! - Before the solve: a thrown end that hooked ends the throw, and the line
//!   is taken up to the hook — the set length becomes the measured length
//!   (within the reel's limits), so the rope is taut from the frame it
//!   hooks. A thrown end still free on a line that has gone taut
//!   (`measured > L`) missed: [`Event::PulledBack`], and the line is stowed.
//!   The miss is checked again after the solve, so that a spring line
//!   that went taut during the frame is stowed before its tension pulls
//!   the thrower on the next.
//!
//! # A stowed line
//!
//! After [`WrapRope::release`], or a throw that missed, the rope is limp and
//! its other end rides at the hand: it has no end collision, the rope wraps
//! nothing, and after each frame the stowed end is put back on the hand
//! (its position and `prev`, so it moves as the hand does). The hand is a
//! free particle under the rope's gravity, with the rope's end collision.
//! The next [`WrapRope::throw`] launches the stowed end again.

use super::collide::EndCollision;
use super::rope::{Event, PlayState, WrapRope};
use crate::play::Released;
use crate::rope::LENGTH_MAX;
use crate::{End, Error, Fx, Metric, Recip, Side, Solve, Vec2};

const fn other(side: Side) -> Side {
    match side {
        Side::A => Side::B,
        Side::B => Side::A,
    }
}

impl<M: Metric, R: Recip, const CAP: usize> WrapRope<M, R, CAP> {
    /// Which end is in flight or stowed (module doc).
    #[must_use]
    pub fn play_state(&self) -> PlayState {
        self.play
    }

    /// The end collision `side` meets surfaces with: a thrown end's is
    /// [`EndCollision::Stick`], a stowed end has none, any other end the
    /// rope's ([`WrapRope::end_collision`]).
    #[must_use]
    pub fn collision_of(&self, side: Side) -> Option<EndCollision> {
        if self.play.stowed == Some(side) {
            None
        } else if self.play.thrown == Some(side) {
            Some(EndCollision::Stick)
        } else {
            self.end_collision()
        }
    }

    /// [`Rope::push`](crate::Rope::push) on the rope.
    ///
    /// # Errors
    /// As [`Rope::push`](crate::Rope::push); nothing changes.
    pub fn push(&mut self, side: Side, accel: Vec2<Fx>) -> Result<(), Error> {
        self.rope_mut().push(side, accel)
    }

    /// [`Rope::pump`](crate::Rope::pump) on the rope: along the tangent of
    /// the end's segment to its pivot (the last corner it wraps).
    ///
    /// # Errors
    /// As [`Rope::pump`](crate::Rope::pump); nothing changes.
    pub fn pump(&mut self, side: Side, input: i8, strength: Fx) -> Result<Vec2<Fx>, Error> {
        self.rope_mut().pump(side, input, strength)
    }

    /// Lets go of end `side` ([`Rope::release`](crate::Rope::release)): it
    /// flies on with its velocity, and the line comes back to it — the other
    /// end is stowed at `side` (module doc). Ends a throw in flight.
    ///
    /// ```
    /// use umirope::wrap::{ArrayScenery, Rect, Shapes, Storage, WrapRope};
    /// use umirope::{Config, End, FxRope, Side, Vec2, fx};
    /// let posts = [Rect::from_ints(0, 0, 200, 10)];
    /// let mut storage = Storage::<4, 64, 64>::new();
    /// let scenery = ArrayScenery::new(Shapes { boxes: &posts, ..Shapes::default() }, storage.buffers(), 5)?;
    /// let hook = End::locked(Vec2::from_ints(100, 10));
    /// let player = End::free(Vec2::from_ints(100, 60)).with_velocity(Vec2::from_ints(3, 0));
    /// let mut rope = WrapRope::try_new(FxRope::<8>::new(hook, player, fx!(50), Config::rigid())?)?;
    /// rope.step(&scenery, |_| {});
    /// let v = rope.rope().b().velocity();
    /// let r = rope.release(Side::B);
    /// assert_eq!(r.velocity, v);
    /// rope.step(&scenery, |_| {});
    /// assert_eq!(rope.rope().b().velocity(), v); // no gravity here: straight on
    /// assert_eq!(rope.rope().a().pos, rope.rope().b().pos); // the line came back
    /// # Ok::<(), Box<dyn core::error::Error>>(())
    /// ```
    pub fn release(&mut self, side: Side) -> Released<Fx> {
        let r = self.rope_mut().release(side);
        self.stow(other(side));
        r
    }

    /// Throws end `side` from the other end (the hand) at `velocity`
    /// px/frame on a slack line of set length `length`, with `solve` on
    /// ([`Rope::throw`](crate::Rope::throw)). Until it hooks on it collides
    /// as [`EndCollision::Stick`]; if the line goes taut first it is pulled
    /// back ([`Event::PulledBack`]). The wrap state starts afresh: the line
    /// leaves the hand straight.
    ///
    /// ```
    /// use umirope::wrap::{ArrayScenery, Event, Rect, Shapes, Storage, WrapRope};
    /// use umirope::{Config, End, FxRope, Side, Solve, Vec2, fx};
    /// // a ceiling 60 px above the player's hand
    /// let ceiling = [Rect::from_ints(0, 0, 200, 20)];
    /// let mut storage = Storage::<4, 64, 64>::new();
    /// let scenery = ArrayScenery::new(Shapes { boxes: &ceiling, ..Shapes::default() }, storage.buffers(), 5)?;
    /// let lure = End::free(Vec2::from_ints(100, 80));
    /// let player = End::locked(Vec2::from_ints(100, 80));
    /// let mut rope = WrapRope::try_new(FxRope::<8>::new(lure, player, fx!(1), Config::default())?)?;
    /// rope.throw(Side::A, Vec2::from_ints(1, -8), fx!(104), Solve::Arc)?;
    /// let mut hooked = false;
    /// for _ in 0..20 {
    ///     rope.step(&scenery, |e| hooked |= matches!(e, Event::Hooked { side: Side::A, .. }));
    /// }
    /// assert!(hooked && rope.rope().a().locked);
    /// assert_eq!(rope.rope().a().pos.y, fx!(20)); // on the ceiling's face
    /// # Ok::<(), Box<dyn core::error::Error>>(())
    /// ```
    ///
    /// # Errors
    /// As [`Rope::throw`](crate::Rope::throw); nothing changes.
    pub fn throw(&mut self, side: Side, velocity: Vec2<Fx>, length: Fx, solve: Solve<Fx>) -> Result<(), Error> {
        let mut rope = *self.rope();
        rope.throw(side, velocity, length, solve)?;
        self.restart(rope, PlayState { thrown: Some(side), stowed: None });
        Ok(())
    }

    /// The wrap state afresh for `rope` (no points), keeping the end
    /// collision.
    fn restart(&mut self, rope: crate::Rope<Fx, M, R, CAP>, play: PlayState) {
        let collision = self.end_collision();
        *self = Self::new(rope).with_end_collision(collision);
        self.play = play;
    }

    /// Stows end `side` at the other end: the rope limp, no points, the
    /// end free on the hand.
    fn stow(&mut self, side: Side) {
        let mut rope = *self.rope();
        let _ = rope.release(side);
        while rope.pop_back().is_ok() {}
        let hand = *rope.end(other(side));
        // the hand's position and prev are in the domain: accepted
        let _ = rope.set_end(side, End { locked: false, ..hand });
        self.restart(rope, PlayState { thrown: None, stowed: Some(side) });
    }

    /// The throw's rules, before the solve (module doc): a hooked end takes
    /// the line up; a free one on a taut line is pulled back.
    #[cold]
    #[inline(never)]
    pub(super) fn play_rules(&mut self, on_event: &mut impl FnMut(Event)) {
        let Some(side) = self.play.thrown else { return };
        let end = *self.rope().end(side);
        if end.locked {
            self.play.thrown = None;
            let (lo, hi) = match self.rope().config().reel {
                Some(r) => (r.min, r.max),
                None => (Fx::EPSILON, LENGTH_MAX),
            };
            let taken_up = self.rope().measured_length().max(lo).min(hi);
            // within the length's range and the reel's limits: accepted
            let _ = self.rope_mut().set_length(taken_up);
            return;
        }
        if self.rope().excess() > Fx::ZERO {
            on_event(Event::PulledBack { side, at: end.pos });
            self.stow(side);
        }
    }

    /// After a frame: a stowed end is put back on the hand.
    #[cold]
    #[inline(never)]
    pub(super) fn follow_hand(&mut self) {
        let Some(side) = self.play.stowed else { return };
        let hand = *self.rope().end(other(side));
        let end = End { locked: false, ..hand };
        if *self.rope().end(side) != end || !self.rope().points().is_empty() {
            let mut rope = *self.rope();
            while rope.pop_back().is_ok() {}
            let _ = rope.set_end(side, end);
            self.restart(rope, self.play);
        }
    }
}
