//! `Effects`: how a rope stores its [`Config`] — plain numbers and flags,
//! every field a defined value, zero where an effect is off.
//!
//! A [`Config`] is the API's form: `Option`s and an enum, whose tags,
//! padding and `None` payloads are wherever the compiler puts them. Stored
//! that way inside a rope they would make its bytes a function of its
//! history rather than its state, could not be checked from outside (a
//! snapshot with a flipped tag byte is not a rope at all), and a `None`'s
//! payload is uninitialised, which a float step that multiplies first and
//! masks after would compute with. So the rope keeps this form instead, and
//! [`Rope::config`](crate::Rope::config) rebuilds the API's on demand:
//!
//! ```text
//! gravity  Vec2<N>   px/frame², zero when off      (bytes 0–7 for Fx)
//! friction N         zero when off                 (8–11)
//! solve_p  N         the fraction or the stiffness (12–15)
//! solve_q  N         the damping                   (16–19)
//! reel     [N; 3]    rate, min, max; zero when off (20–31)
//! on       u8        GRAVITY | FRICTION | REEL     (32)
//! solve    u8        SOLVE_* (0: off)              (33)
//! substeps u8        log2 of the substeps, 0: off  (34)
//! zero     u8        always 0                      (35)
//! ```
//!
//! Equal configs are equal bytes; `Effects::config(Effects::of(c)) == c`
//! for every config the rope accepts.

use super::config::{Config, Reel, Solve};
use crate::real::Real;
use crate::vec2::Vec2;

/// `Effects::on`: gravity.
pub(crate) const GRAVITY: u8 = 1;
/// `Effects::on`: friction.
pub(crate) const FRICTION: u8 = 2;
/// `Effects::on`: reeling.
pub(crate) const REEL: u8 = 4;

/// `Effects::solve`: no constraint.
pub(crate) const SOLVE_OFF: u8 = 0;
/// `Effects::solve`: [`Solve::Rigid`].
pub(crate) const SOLVE_RIGID: u8 = 1;
/// `Effects::solve`: [`Solve::Arc`].
pub(crate) const SOLVE_ARC: u8 = 2;
/// `Effects::solve`: [`Solve::Fraction`] (`solve_p`).
pub(crate) const SOLVE_FRACTION: u8 = 3;
/// `Effects::solve`: [`Solve::Spring`] (`solve_p`, `solve_q`).
pub(crate) const SOLVE_SPRING: u8 = 4;

/// A rope's effects as stored (see the module doc).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Effects<N> {
    pub(crate) gravity: Vec2<N>,
    pub(crate) friction: N,
    pub(crate) solve_p: N,
    pub(crate) solve_q: N,
    pub(crate) reel: [N; 3],
    pub(crate) on: u8,
    pub(crate) solve: u8,
    pub(crate) substeps_log2: u8,
    pub(crate) zero: u8,
}

impl<N: Real> Effects<N> {
    /// The stored form of `c` (which the caller has checked).
    pub(crate) fn of(c: &Config<N>) -> Self {
        let z = N::ZERO;
        let bit = |on: bool, b: u8| if on { b } else { 0 };
        let (solve, solve_p, solve_q) = match c.solve {
            None => (SOLVE_OFF, z, z),
            Some(Solve::Rigid) => (SOLVE_RIGID, z, z),
            Some(Solve::Arc) => (SOLVE_ARC, z, z),
            Some(Solve::Fraction(f)) => (SOLVE_FRACTION, f, z),
            Some(Solve::Spring { stiffness, damping }) => (SOLVE_SPRING, stiffness, damping),
        };
        Self {
            gravity: c.gravity.unwrap_or(Vec2::ZERO),
            friction: c.friction.unwrap_or(z),
            solve_p,
            solve_q,
            reel: c.reel.map_or([z; 3], |r| [r.rate, r.min, r.max]),
            on: bit(c.gravity.is_some(), GRAVITY) | bit(c.friction.is_some(), FRICTION) | bit(c.reel.is_some(), REEL),
            solve,
            substeps_log2: c.substeps_log2.unwrap_or(0),
            zero: 0,
        }
    }
}

impl<N: Copy> Effects<N> {
    /// The API's form.
    #[inline]
    pub(crate) fn config(&self) -> Config<N> {
        Config {
            gravity: self.has(GRAVITY).then_some(self.gravity),
            friction: self.friction(),
            solve: self.solve(),
            reel: self.reel(),
            substeps_log2: self.substeps(),
        }
    }

    #[inline(always)]
    pub(crate) const fn has(&self, bit: u8) -> bool {
        self.on & bit != 0
    }

    /// The friction factor, if friction is on.
    #[inline(always)]
    pub(crate) fn friction(&self) -> Option<N> {
        self.has(FRICTION).then_some(self.friction)
    }

    /// The reel, if reeling is on.
    #[inline(always)]
    pub(crate) fn reel(&self) -> Option<Reel<N>> {
        let [rate, min, max] = self.reel;
        self.has(REEL).then_some(Reel { rate, min, max })
    }

    /// The solve, if one is on.
    #[inline(always)]
    pub(crate) fn solve(&self) -> Option<Solve<N>> {
        match self.solve {
            SOLVE_RIGID => Some(Solve::Rigid),
            SOLVE_ARC => Some(Solve::Arc),
            SOLVE_FRACTION => Some(Solve::Fraction(self.solve_p)),
            SOLVE_SPRING => Some(Solve::Spring { stiffness: self.solve_p, damping: self.solve_q }),
            _ => None,
        }
    }

    /// log2 of the substeps a frame, if substeps are on.
    #[inline(always)]
    pub(crate) fn substeps(&self) -> Option<u8> {
        (self.substeps_log2 != 0).then_some(self.substeps_log2)
    }
}
