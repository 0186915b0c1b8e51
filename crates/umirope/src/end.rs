//! `End`: a Verlet end particle, free or locked.
//!
//! Per frame, in px, px/frame and px/frame² (a fixed 60 Hz step):
//!
//! ```text
//! vel  = (pos − prev) · friction      (the multiply only if friction is on)
//! prev = pos
//! pos  = pos + vel + gravity + accel   (accel: the spring's pull, if any)
//! ```
//!
//! A locked end never moves. Velocity lives only in `pos − prev`: a solve
//! that moves `pos` but not `prev` turns its correction into velocity.

use crate::real::Real;
use crate::vec2::Vec2;

/// One end of a rope.
///
/// ```
/// use umirope::{End, Vec2, fx};
/// let hook = End::locked(Vec2::new(fx!(10), fx!(0)));
/// let lure = End::free(Vec2::new(fx!(10), fx!(50))).with_velocity(Vec2::new(fx!(2), fx!(0)));
/// assert_eq!(lure.velocity(), Vec2::new(fx!(2), fx!(0)));
/// assert!(hook.locked);
/// ```
/// `#[repr(C)]`: `pos`, `prev`, `locked`, then the padding to `N`'s
/// alignment (a stated layout: see [`rope::raw`](crate::rope::raw)).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct End<N> {
    /// Position this frame (px).
    pub pos: Vec2<N>,
    /// Position last frame (px); `pos − prev` is the velocity.
    pub prev: Vec2<N>,
    /// A locked end never moves.
    pub locked: bool,
}

impl<N: Real> End<N> {
    /// A free end at rest at `pos`.
    #[must_use]
    pub fn free(pos: Vec2<N>) -> Self {
        Self { pos, prev: pos, locked: false }
    }

    /// A locked end at `pos`.
    #[must_use]
    pub fn locked(pos: Vec2<N>) -> Self {
        Self { pos, prev: pos, locked: true }
    }

    /// The same end moving at `vel` px/frame (`prev = pos − vel`).
    #[must_use]
    pub fn with_velocity(self, vel: Vec2<N>) -> Self {
        Self { prev: self.pos - vel, ..self }
    }

    /// `pos − prev`, px/frame.
    #[must_use]
    #[inline(always)]
    pub fn velocity(&self) -> Vec2<N> {
        self.pos - self.prev
    }

    /// One Verlet step (see the module doc), saturating; `pos` is then
    /// clamped into `[lo, hi]²`. Does nothing to a locked end. `friction`
    /// is applied only with `FRICTION` (a defined value: never an unset
    /// `Option`'s payload).
    #[inline(always)]
    pub(crate) fn integrate<const FRICTION: bool>(&mut self, friction: N, push: Option<Vec2<N>>, lo: N, hi: N) {
        if self.locked {
            return;
        }
        let mut vel = self.pos - self.prev;
        if FRICTION {
            vel = vel.scale(friction);
        }
        self.prev = self.pos;
        let mut pos = self.pos + vel;
        if let Some(p) = push {
            pos = pos + p;
        }
        self.pos = pos.clamp(lo, hi);
    }
}
