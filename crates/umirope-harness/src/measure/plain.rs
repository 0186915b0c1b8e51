//! The plain f64 step: a minimal f64 step of the timed pendulum's physics,
//! written for speed — the honest yardstick every published ratio divides
//! by (the benches and `umirope report`), beside the f64 reference (which
//! is for accuracy).

use glam::DVec2;

use crate::spec::Scene;

/// The plain f64 step: one free end hanging from a locked pivot, Verlet
/// with gravity, then the Arc solve (pull along the start-of-frame
/// direction, onto the pivot if the excess is the whole length) — the
/// yardstick the benches' and the report's ratios divide by. It runs only the timed pendulum (end A locked, B
/// free, no points).
#[derive(Clone, Copy, Debug)]
pub struct PlainF64 {
    pivot: DVec2,
    pos: DVec2,
    prev: DVec2,
    gravity: DVec2,
    length: f64,
}

impl PlainF64 {
    /// The timed pendulum of `s` (its first rope's ends and length, the
    /// scene's gravity).
    #[must_use]
    pub fn new(s: &Scene) -> Self {
        let r = &s.ropes[0];
        let pos = DVec2::from(r.b.pos);
        Self {
            pivot: DVec2::from(r.a.pos),
            pos,
            prev: pos - DVec2::from(r.b.vel),
            gravity: DVec2::from(s.gravity),
            length: r.length,
        }
    }

    /// The free end's position (px).
    #[must_use]
    pub fn pos(&self) -> DVec2 {
        self.pos
    }

    /// One frame.
    #[inline]
    pub fn step(&mut self) {
        let vel = self.pos - self.prev;
        self.prev = self.pos;
        self.pos += vel + self.gravity;
        let d = self.pivot - self.pos;
        let len = d.length();
        let excess = len - self.length;
        if excess > 0.0 {
            if excess >= len {
                self.pos = self.pivot;
            } else {
                self.pos += (self.pivot - self.prev) * (excess / len);
            }
        }
    }
}
