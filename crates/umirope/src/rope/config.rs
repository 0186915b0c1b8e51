//! A rope's configuration and its limits: the domain and length bounds,
//! [`Side`], [`Solve`], [`Reel`], [`Config`], and the checks that hold every
//! value a rope is given to them.

use crate::end::End;
use crate::error::Error;
use crate::fx::Fx;
use crate::real::Real;
use crate::vec2::Vec2;

// Each limit's figure, written once: the constant and the allowed-range
// message an `Error` names are both built from it (`concat!` takes only
// literals, hence a macro a figure).
macro_rules! pos_px {
    () => {
        16384
    };
}
/// The domain as an allowed range, `(-16384, 16384) px`, for messages.
macro_rules! domain_px {
    () => {
        concat!("(-", $crate::rope::pos_px!(), ", ", $crate::rope::pos_px!(), ") px")
    };
}
pub(crate) use {domain_px, pos_px};
macro_rules! length_px {
    () => {
        32767
    };
}
macro_rules! gravity_px {
    () => {
        64
    };
}
macro_rules! reel_rate_px {
    () => {
        256
    };
}

/// The largest coordinate magnitude, `2¹⁴ − 2⁻¹⁶` px: any difference of two
/// positions then fits 16.16 exactly.
pub const POS_LIMIT: Fx = Fx::from_bits((pos_px!() << 16) - 1);
/// The domain as an allowed range: `±16384` px itself is outside it.
pub(crate) const POS_ALLOWED: &str = domain_px!();

/// [`Rope::push`](super::Rope::push)'s refusal of a push that would move
/// `prev` out of the domain.
pub(crate) const PUSH_IN_DOMAIN: &str = concat!("a push that keeps the end's prev − accel in ", domain_px!());
/// [`Rope::throw`](super::Rope::throw)'s refusal of a velocity that would
/// put the thrown end's `prev` out of the domain.
pub(crate) const THROW_IN_DOMAIN: &str =
    concat!("a velocity that keeps the hand's position − velocity in ", domain_px!());

/// The longest set length, 32767 px.
pub const LENGTH_MAX: Fx = Fx::from_int(length_px!());
/// A set length's allowed range.
pub(crate) const LENGTH_ALLOWED: &str = concat!("(0, ", length_px!(), "] px");
/// `reel.max`'s allowed range.
const REEL_MAX_ALLOWED: &str = concat!("[reel.min, ", length_px!(), "] px");
/// `reel.max`'s allowed range against a rope's set length.
pub(crate) const REEL_MAX_OF_LENGTH_ALLOWED: &str =
    concat!("[length, ", length_px!(), "] px: the set length must stay in [reel.min, reel.max]");

/// The largest gravity component, 64 px/frame².
pub const GRAVITY_LIMIT: Fx = Fx::from_int(gravity_px!());
/// A gravity (or push) component's allowed range.
pub(crate) const GRAVITY_ALLOWED: &str = concat!("[-", gravity_px!(), ", ", gravity_px!(), "] px/frame²");
/// The largest reel rate, 256 px/frame.
pub const REEL_RATE_LIMIT: Fx = Fx::from_int(reel_rate_px!());
/// A reel rate's (or throw velocity component's) allowed range.
pub(crate) const REEL_RATE_ALLOWED: &str = concat!("[-", reel_rate_px!(), ", ", reel_rate_px!(), "] px/frame");
/// The most substeps a frame takes: `2^SUBSTEPS_LOG2_MAX` = 16.
pub const SUBSTEPS_LOG2_MAX: u8 = 4;

/// Which end.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Side {
    /// End A, at the front of the point deque.
    A,
    /// End B, at the back of the point deque.
    B,
}

/// How the rope's length is enforced.
///
/// `#[non_exhaustive]`: a new solve may be added; a `match` in another
/// crate has a wildcard arm.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Solve<N> {
    /// Remove the whole excess each frame (the source material's rigid rope).
    /// It pulls each end along its *current* direction, which bleeds swing
    /// energy (≈ `g/L` of damping a frame).
    Rigid,
    /// Rigid, energy-faithful: remove the whole excess, pulling each end
    /// along its direction at the *start* of the frame (`neighbour − prev`)
    /// instead of its current one. Same cost as [`Solve::Rigid`]; a
    /// frictionless swing keeps its energy (see the module doc).
    Arc,
    /// Remove this fraction of the excess each frame, in `(0, 1]`
    /// (0.2 is the source material's "bouncy").
    Fraction(N),
    /// Pull as a spring: tension `k·excess + c·(stretch rate)` as an
    /// acceleration (px/frame²), `k ∈ (0, 1]`, `c ∈ [0, 1]`.
    Spring {
        /// `k`, per frame².
        stiffness: N,
        /// `c`, per frame.
        damping: N,
    },
}

/// Reeling: the set length changes by `rate` px/frame (positive pays line
/// out), clamped to `[min, max]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Reel<N> {
    /// px/frame, in `[-256, 256]`.
    pub rate: N,
    /// Shortest set length, in `(0, max]`.
    pub min: N,
    /// Longest set length, in `[min, 32767]`.
    pub max: N,
}

/// The effects a rope runs: each is `None` when off, and then costs
/// nothing per end.
///
/// ```
/// use umirope::{Config, Solve, Vec2, fx};
/// let cfg = Config::rigid().with_gravity(Vec2::new(fx!(0), fx!(0.25)));
/// assert_eq!(cfg.solve, Some(Solve::Rigid));
/// assert_eq!(cfg.friction, None);
/// ```
///
/// `Config` is `#[non_exhaustive]`: a new effect is a new field, so other
/// crates build one from [`Config::new`] (or `default()`) with the
/// `with_*` methods, which are `const`, and read or set its fields.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub struct Config<N> {
    /// Added to each free end's position every frame (px/frame²).
    pub gravity: Option<Vec2<N>>,
    /// Velocity multiplier per frame, in `[0, 1]`.
    pub friction: Option<N>,
    /// The length constraint.
    pub solve: Option<Solve<N>>,
    /// Reeling.
    pub reel: Option<Reel<N>>,
    /// Substeps: `2ᵏ` steps a frame for `Some(k)`, `k ∈ [1, 4]` (2 to 16
    /// steps). See [`Rope::step`](super::Rope::step) for how the per-frame figures are split.
    pub substeps_log2: Option<u8>,
}

impl<N> Solve<N> {
    /// The same solve with its numbers converted by `f` (for a model in
    /// another number system, a float reference say).
    #[must_use]
    pub fn map<T>(self, f: impl Fn(N) -> T) -> Solve<T> {
        match self {
            Self::Rigid => Solve::Rigid,
            Self::Arc => Solve::Arc,
            Self::Fraction(x) => Solve::Fraction(f(x)),
            Self::Spring { stiffness, damping } => Solve::Spring { stiffness: f(stiffness), damping: f(damping) },
        }
    }
}

impl<N> Reel<N> {
    /// The same reeling with its numbers converted by `f`.
    #[must_use]
    pub fn map<T>(self, f: impl Fn(N) -> T) -> Reel<T> {
        Reel { rate: f(self.rate), min: f(self.min), max: f(self.max) }
    }
}

impl<N> Config<N> {
    /// The same config with its numbers converted by `f`.
    #[must_use]
    pub fn map<T>(self, f: impl Fn(N) -> T + Copy) -> Config<T> {
        Config {
            gravity: self.gravity.map(|g| Vec2::new(f(g.x), f(g.y))),
            friction: self.friction.map(f),
            solve: self.solve.map(|s| s.map(f)),
            reel: self.reel.map(|r| r.map(f)),
            substeps_log2: self.substeps_log2,
        }
    }
}

impl<N> Default for Config<N> {
    /// Every effect off ([`Config::new`]).
    fn default() -> Self {
        Self::new()
    }
}

impl<N> Config<N> {
    /// Every effect off.
    #[must_use]
    pub const fn new() -> Self {
        Self { gravity: None, friction: None, solve: None, reel: None, substeps_log2: None }
    }
}

impl<N: Copy> Config<N> {
    /// Only the rigid constraint.
    #[must_use]
    pub const fn rigid() -> Self {
        Self::new().with_solve(Solve::Rigid)
    }
    /// With gravity.
    #[must_use]
    pub const fn with_gravity(self, g: Vec2<N>) -> Self {
        Self { gravity: Some(g), ..self }
    }
    /// With friction.
    #[must_use]
    pub const fn with_friction(self, f: N) -> Self {
        Self { friction: Some(f), ..self }
    }
    /// With a solve.
    #[must_use]
    pub const fn with_solve(self, s: Solve<N>) -> Self {
        Self { solve: Some(s), ..self }
    }
    /// With reeling.
    #[must_use]
    pub const fn with_reel(self, r: Reel<N>) -> Self {
        Self { reel: Some(r), ..self }
    }
    /// With `2ᵏ` substeps a frame (`k ∈ [1, 4]`; checked when the config
    /// is given to a rope).
    #[must_use]
    pub const fn with_substeps_log2(self, k: u8) -> Self {
        Self { substeps_log2: Some(k), ..self }
    }
}

pub(super) fn check<N: Real>(v: N, lo: N, hi: N, field: &'static str, allowed: &'static str) -> Result<(), Error> {
    // `!(lo <= v && v <= hi)` also rejects NaN for float systems
    if lo <= v && v <= hi { Ok(()) } else { Err(Error::OutOfRange { field, allowed }) }
}

pub(super) fn check_pos<N: Real>(p: Vec2<N>, fx: &'static str, fy: &'static str) -> Result<(), Error> {
    let lim = N::from_fx(POS_LIMIT);
    check(p.x, -lim, lim, fx, POS_ALLOWED)?;
    check(p.y, -lim, lim, fy, POS_ALLOWED)
}

pub(super) fn check_end<N: Real>(e: &End<N>, side: Side) -> Result<(), Error> {
    match side {
        Side::A => {
            check_pos(e.pos, "a.pos.x", "a.pos.y")?;
            check_pos(e.prev, "a.prev.x (pos − velocity)", "a.prev.y (pos − velocity)")
        }
        Side::B => {
            check_pos(e.pos, "b.pos.x", "b.pos.y")?;
            check_pos(e.prev, "b.prev.x (pos − velocity)", "b.prev.y (pos − velocity)")
        }
    }
}

pub(super) fn check_length<N: Real>(l: N, field: &'static str) -> Result<(), Error> {
    check(l, N::from_fx(Fx::EPSILON), N::from_fx(LENGTH_MAX), field, LENGTH_ALLOWED)
}

/// With reeling on, the set length must lie in the reel's `[min, max]`
/// (else the first frame would snap it there): refused, not clamped.
pub(super) fn check_in_reel<N: Real>(l: N, c: &Config<N>) -> Result<(), Error> {
    match c.reel {
        Some(r) => check(l, r.min, r.max, "length", "[reel.min, reel.max] px (the reel's limits)"),
        None => Ok(()),
    }
}

/// Validates every field of a [`Config`].
pub(super) fn check_config<N: Real>(c: &Config<N>) -> Result<(), Error> {
    if let Some(g) = c.gravity {
        let lim = N::from_fx(GRAVITY_LIMIT);
        check(g.x, -lim, lim, "gravity.x", GRAVITY_ALLOWED)?;
        check(g.y, -lim, lim, "gravity.y", GRAVITY_ALLOWED)?;
    }
    if let Some(f) = c.friction {
        check(f, N::ZERO, N::ONE, "friction", "[0, 1]")?;
    }
    match c.solve {
        Some(Solve::Fraction(f)) => {
            check(f, N::from_fx(Fx::EPSILON), N::ONE, "solve.fraction", "(0, 1]")?;
        }
        Some(Solve::Spring { stiffness, damping }) => {
            check(stiffness, N::from_fx(Fx::EPSILON), N::ONE, "solve.stiffness", "(0, 1]")?;
            check(damping, N::ZERO, N::ONE, "solve.damping", "[0, 1]")?;
        }
        Some(Solve::Rigid | Solve::Arc) | None => {}
    }
    if let Some(k) = c.substeps_log2
        && !(1..=SUBSTEPS_LOG2_MAX).contains(&k)
    {
        return Err(Error::OutOfRange { field: "substeps_log2", allowed: "[1, 4] (2 to 16 steps a frame)" });
    }
    if let Some(r) = c.reel {
        let lim = N::from_fx(REEL_RATE_LIMIT);
        check(r.rate, -lim, lim, "reel.rate", REEL_RATE_ALLOWED)?;
        check_length(r.min, "reel.min")?;
        check(r.max, r.min, N::from_fx(LENGTH_MAX), "reel.max", REEL_MAX_ALLOWED)?;
    }
    Ok(())
}
