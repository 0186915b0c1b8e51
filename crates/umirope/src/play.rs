//! `play`: the verbs a game drives a rope with — push an end for one frame,
//! pump a swing, let go of an end, throw one.
//!
//! Every verb is a mutator on top of the rope's public state: none of them
//! adds a field to [`Rope`] (its stated layout, [`rope::raw`](crate::rope::raw), is the same),
//! and none of them adds work to [`Rope::step`]. A rope that is never pushed,
//! pumped, released or thrown runs exactly the frame it always ran.
//!
//! # Push ([`Rope::push`])
//!
//! A push is an acceleration `a` (px/frame²) on one free end, for the next
//! [`advance`](Rope::advance) only. It is kept where Verlet keeps velocity,
//! in the end's previous position: `prev ← prev − a`. The next advance then
//! computes
//!
//! ```text
//! vel = (pos − prev + a)·friction;  prev = pos;  pos += vel + gravity
//! ```
//!
//! and overwrites `prev`, so the push is gone after that frame. Without
//! friction this is exactly `pos += vel + gravity + a` (the frame's
//! displacement and the end's new velocity both grow by `a`, bit for bit as
//! if gravity were `g + a` for that frame). With friction `f` the push joins
//! the velocity before friction scales it: it arrives as `a·f`. With
//! substeps (`2ᵏ` a frame) it is an impulse at the start of the frame: the
//! velocity the substeps start from is `v + a`, so the frame moves the end a
//! further `a` (to the `>> k` rounding) and it leaves `a` faster. The solve
//! and the spring read positions, not `prev`, so they see the push only
//! through where the end goes; `Arc`'s start-of-frame direction is taken
//! after Verlet has overwritten `prev`, so it is the same with or without a
//! push.
//!
//! # Pump ([`Rope::pump`])
//!
//! The push a pad's left/right makes on a swinging end: along the rope's
//! tangent at that end, perpendicular to its segment `d = neighbour − pos`,
//!
//! ```text
//! t̂ = (−d.y, d.x) · (1/|d|),   a = input · strength · t̂
//! ```
//!
//! with `1/|d|` from the rope's own metric and reciprocal (the inverse the
//! solve uses): no divide. The direction is exactly perpendicular to `d`
//! up to the rounding of two 16.16 products; its size carries the metric's
//! error (exact for `Magnitude` to the table's bound, up to −29% for
//! `Manhattan` off the axes). Input `+1` turns the end counter-clockwise on
//! screen (y down) about its neighbour: rightward at the bottom of a swing.
//! A push perpendicular to the line does not stretch or slacken it to first
//! order; the second-order `|a|²/(2|d|)` is what the solve removes.
//!
//! # Release and throw ([`Rope::release`], [`Rope::throw`])
//!
//! **Release** lets go: the length solve is turned off (the rope goes limp,
//! `config().solve == None`), the end is unlocked and keeps `pos` and `prev`,
//! so it flies on with the velocity it had, a free Verlet particle under the
//! rope's gravity and friction. [`Released`] reports where and how fast.
//!
//! **Throw** launches an end from the other end's position ("the hand") with
//! a velocity, on a slack line of the given set length, with the given solve
//! turned on. The line leaves the hand straight: every point is dropped.
//! Hooking on where it lands and the pull-back when the line runs out need
//! the scenery and a memory of the throw: they are the wrap layer's
//! ([`WrapRope::throw`](crate::WrapRope::throw)).
//!
//! Every verb validates its arguments and, on error, leaves the rope as it
//! was ([`Error::OutOfRange`] names the argument and its range).

use crate::end::End;
use crate::error::Error;
use crate::fx::Fx;
use crate::metric::Metric;
use crate::ops::NoOps;
use crate::real::Real;
use crate::recip::Recip;
use crate::rope::{
    Config, GRAVITY_ALLOWED, GRAVITY_LIMIT, LENGTH_ALLOWED, LENGTH_MAX, PUSH_IN_DOMAIN, Rope, Side, Solve,
    THROW_IN_DOMAIN,
};
use crate::vec2::Vec2;

// The pump's and the throw's figures, written once: each limit and its
// allowed-range message are built from it (`concat!` takes only literals).
macro_rules! pump_px {
    () => {
        32
    };
}
macro_rules! throw_px {
    () => {
        256
    };
}
/// A throw velocity component's allowed range.
const THROW_ALLOWED: &str = concat!("[-", throw_px!(), ", ", throw_px!(), "] px/frame");

/// The largest push component, 64 px/frame² (as gravity's).
pub const PUSH_LIMIT: Fx = GRAVITY_LIMIT;
/// The largest pump strength, 32 px/frame²: `strength · t̂` then stays
/// within [`PUSH_LIMIT`] in every metric (the smallest, `Octagonal`,
/// measures at most 3% short).
pub const PUMP_LIMIT: Fx = Fx::from_int(pump_px!());
/// The largest throw velocity component, 256 px/frame.
pub const THROW_LIMIT: Fx = Fx::from_int(throw_px!());

/// What a release let go of.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Released<N> {
    /// Which end.
    pub side: Side,
    /// Where it was let go (px).
    pub pos: Vec2<N>,
    /// The velocity it flies on, `pos − prev` (px/frame): the velocity it
    /// had at the end of the last frame the rope held it.
    pub velocity: Vec2<N>,
}

fn check<N: Real>(v: N, lim: Fx, field: &'static str, allowed: &'static str) -> Result<(), Error> {
    // `!(lo <= v && v <= hi)` also rejects NaN for float systems
    if N::from_fx(-lim) <= v && v <= N::from_fx(lim) { Ok(()) } else { Err(Error::OutOfRange { field, allowed }) }
}

const FREE_ONLY: Error = Error::OutOfRange { field: "side", allowed: "a free end (a locked end never moves)" };

impl<N: Real, M: Metric, R: Recip, const CAP: usize> Rope<N, M, R, CAP> {
    /// Pushes end `side` by `accel` px/frame² for the next
    /// [`advance`](Rope::advance) only, by moving its `prev` (module doc,
    /// "Push": exact without friction; scaled by friction with it). Costs
    /// two subtracts when called and nothing when not.
    ///
    /// ```
    /// use umirope::{Config, End, FxRope, Side, Vec2, fx};
    /// let hook = End::locked(Vec2::new(fx!(0), fx!(0)));
    /// let lure = End::free(Vec2::new(fx!(0), fx!(40)));
    /// let mut rope = FxRope::<4>::new(hook, lure, fx!(50), Config::rigid())?;
    /// rope.push(Side::B, Vec2::new(fx!(0.5), fx!(0)))?;
    /// rope.step(); // slack: the push is all that moves it
    /// assert_eq!(rope.b().pos, Vec2::new(fx!(0.5), fx!(40)));
    /// rope.step(); // it keeps the velocity; the push itself is spent
    /// assert_eq!(rope.b().pos, Vec2::new(fx!(1), fx!(40)));
    /// # Ok::<(), umirope::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::OutOfRange`]: `accel.x` / `accel.y` outside `[-64, 64]`
    /// px/frame²; `side` a locked end; `accel` when `prev − accel` would
    /// leave the domain `(-16384, 16384)` px (an end within 64 px of its
    /// edge). The rope is unchanged.
    pub fn push(&mut self, side: Side, accel: Vec2<N>) -> Result<(), Error> {
        check(accel.x, PUSH_LIMIT, "accel.x", GRAVITY_ALLOWED)?;
        check(accel.y, PUSH_LIMIT, "accel.y", GRAVITY_ALLOWED)?;
        let end = *self.end(side);
        if end.locked {
            return Err(FREE_ONLY);
        }
        // prev − a: the next advance's pos − prev grows by a
        let prev = end.prev - accel;
        self.set_end(side, End { prev, ..end })
            .map_err(|_| Error::OutOfRange { field: "accel", allowed: PUSH_IN_DOMAIN })
    }

    /// Pumps end `side`: a push of `input · strength` px/frame² along the
    /// rope's tangent there, perpendicular to the end's segment (module doc,
    /// "Pump"); `+1` turns the end counter-clockwise on screen about its
    /// neighbour. Returns the push made: zero for input 0, strength 0, or
    /// an end sitting on its neighbour (no tangent). Costs, when called,
    /// the end segment's measure and inverse in the rope's metric and three
    /// multiplies (`Real::scale_frac`; a segment shorter than `strength`
    /// is doubled until it is not, and measured again); nothing when not.
    ///
    /// ```
    /// use umirope::{Config, End, FxRope, Side, Vec2, fx};
    /// // hanging straight down from a hook: the tangent is horizontal
    /// let hook = End::locked(Vec2::new(fx!(0), fx!(0)));
    /// let lure = End::free(Vec2::new(fx!(0), fx!(40)));
    /// let mut rope = FxRope::<4>::new(hook, lure, fx!(40), Config::rigid())?;
    /// let a = rope.pump(Side::B, 1, fx!(0.25))?;
    /// assert_eq!(a, Vec2::new(fx!(0.25), fx!(0)));
    /// assert_eq!(rope.pump(Side::B, -1, fx!(0.25))?, Vec2::new(fx!(-0.25), fx!(0)));
    /// # Ok::<(), umirope::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::OutOfRange`]: `input` not −1, 0 or 1; `strength` outside
    /// `[0, 32]` px/frame²; `side` a locked end; or as [`Rope::push`]. The
    /// rope is unchanged.
    pub fn pump(&mut self, side: Side, input: i8, strength: N) -> Result<Vec2<N>, Error> {
        if !(-1..=1).contains(&input) {
            return Err(Error::OutOfRange { field: "input", allowed: "-1, 0 or 1" });
        }
        let lim = N::from_fx(PUMP_LIMIT);
        if !(N::ZERO <= strength && strength <= lim) {
            return Err(Error::OutOfRange { field: "strength", allowed: concat!("[0, ", pump_px!(), "] px/frame²") });
        }
        let end = *self.end(side);
        if end.locked {
            return Err(FREE_ONLY);
        }
        let d = self.tangent_segment(side);
        if input == 0 || strength == N::ZERO || d == Vec2::ZERO {
            return Ok(Vec2::ZERO);
        }
        let mut ops = NoOps;
        let (len, own) = M::measure(d, &mut ops);
        let inv = M::inv::<N, R, _>(len, own, &mut ops);
        // |d| < 2¹⁵ px componentwise (both ends in the domain): −d fits
        let perp = if input > 0 { Vec2::new(-d.y, d.x) } else { Vec2::new(d.y, -d.x) };
        // a = perp · (strength/|d|), the ratio kept to 32 fractional bits:
        // only the inverse's relative error and one rounding
        let a = if strength <= len {
            N::scale_frac(perp, strength, inv, &mut ops)
        } else {
            // a segment shorter than the push (below 32 px): doubled until
            // it is at least as long (shifts; below 64 px, no overflow),
            // then measured again, so that its own rounding is not scaled up
            let (mut l, mut k) = (len, 0u32);
            while l < strength && k < 24 {
                (l, k) = (l.shl(1), k + 1);
            }
            let long = Vec2::new(perp.x.shl(k), perp.y.shl(k));
            let (ll, lown) = M::measure(long, &mut ops);
            let linv = M::inv::<N, R, _>(ll, lown, &mut ops);
            N::scale_frac(long, strength, linv, &mut ops)
        };
        self.push(side, a)?;
        Ok(a)
    }

    /// `neighbour − pos` for `side`: its segment, pointing away from the end.
    fn tangent_segment(&self, side: Side) -> Vec2<N> {
        let (end, neighbour) = match side {
            Side::A => (self.a().pos, self.points().front().unwrap_or(self.b().pos)),
            Side::B => (self.b().pos, self.points().back().unwrap_or(self.a().pos)),
        };
        // both in the domain: the difference is exact
        neighbour - end
    }

    /// `true` if the rope has no length solve: a released (or cut) rope,
    /// whose ends fly as free particles.
    #[must_use]
    pub fn is_limp(&self) -> bool {
        self.config().solve.is_none()
    }

    /// Lets go of end `side`: the rope goes limp (its solve is turned off),
    /// the end is unlocked and flies on with the velocity it has (module
    /// doc, "Release and throw"). Never fails; releasing a limp rope again
    /// only reports.
    ///
    /// ```
    /// use umirope::{Config, End, FxRope, Side, Vec2, fx};
    /// let hook = End::locked(Vec2::new(fx!(0), fx!(0)));
    /// let lure = End::free(Vec2::new(fx!(0), fx!(40))).with_velocity(Vec2::new(fx!(2), fx!(0)));
    /// let mut rope = FxRope::<4>::new(hook, lure, fx!(40), Config::rigid())?;
    /// rope.step();
    /// let before = rope.b().velocity();
    /// let r = rope.release(Side::B);
    /// assert_eq!(r.velocity, before);
    /// assert!(rope.is_limp());
    /// rope.step(); // no gravity here: straight on
    /// assert_eq!(rope.b().velocity(), before);
    /// # Ok::<(), umirope::Error>(())
    /// ```
    pub fn release(&mut self, side: Side) -> Released<N> {
        let end = *self.end(side);
        // the config in force was accepted and the length is unchanged: the
        // same config with no solve is accepted too
        let _ = self.set_config(Config { solve: None, ..self.config() });
        self.set_locked(side, false);
        Released { side, pos: end.pos, velocity: end.velocity() }
    }

    /// Throws end `side` from the other end's position (the hand) at
    /// `velocity` px/frame, on a line of set length `length`, with `solve`
    /// turned on: the line starts slack (both ends at the hand) and goes
    /// taut when the end is `length` away. Every point is dropped (the line
    /// leaves the hand straight); the thrown end is free. `velocity` is the
    /// end's own, not relative to the hand.
    ///
    /// ```
    /// use umirope::{Config, End, FxRope, Side, Solve, Vec2, fx};
    /// let lure = End::free(Vec2::new(fx!(0), fx!(0)));
    /// let hand = End::free(Vec2::new(fx!(10), fx!(100)));
    /// let mut rope = FxRope::<4>::new(lure, hand, fx!(1), Config::default())?;
    /// rope.throw(Side::A, Vec2::new(fx!(1), fx!(-6)), fx!(104), Solve::Arc)?;
    /// assert_eq!(rope.a().pos, rope.b().pos);
    /// assert_eq!(rope.a().velocity(), Vec2::new(fx!(1), fx!(-6)));
    /// assert_eq!(rope.length(), fx!(104));
    /// # Ok::<(), umirope::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::OutOfRange`]: `velocity.x` / `velocity.y` outside
    /// `[-256, 256]` px/frame, or `velocity` taking `prev` out of the
    /// domain; `length` outside `(0, 32767]` px or outside the reel's
    /// limits; a `solve` value outside its range (as
    /// [`Rope::set_config`]). The rope is unchanged.
    pub fn throw(&mut self, side: Side, velocity: Vec2<N>, length: N, solve: Solve<N>) -> Result<(), Error> {
        check(velocity.x, THROW_LIMIT, "velocity.x", THROW_ALLOWED)?;
        check(velocity.y, THROW_LIMIT, "velocity.y", THROW_ALLOWED)?;
        if !(N::from_fx(Fx::EPSILON) <= length && length <= N::from_fx(LENGTH_MAX)) {
            return Err(Error::OutOfRange { field: "length", allowed: LENGTH_ALLOWED });
        }
        // built on a copy: on any error the rope is as it was
        let mut r = *self;
        while r.pop_back().is_ok() {}
        let hand = match side {
            Side::A => r.b().pos,
            Side::B => r.a().pos,
        };
        r.set_end(side, End::free(hand).with_velocity(velocity))
            .map_err(|_| Error::OutOfRange { field: "velocity", allowed: THROW_IN_DOMAIN })?;
        r.set_length(length)?;
        r.set_config(Config { solve: Some(solve), ..r.config() })?;
        *self = r;
        Ok(())
    }
}
