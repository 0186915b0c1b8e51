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
//! would saturate ([`Metric::measure_fit`], [`Real::add_fit`]). The
//! public [`Rope::measured_length`] and [`Rope::excess`] still saturate at
//! 32768 px.
//!
//! [`MagnitudeLut`]: crate::MagnitudeLut

use core::marker::PhantomData;

use crate::effects::{self, Effects};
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
pub mod raw;

/// The largest coordinate magnitude, `2¹⁴ − 2⁻¹⁶` px: any difference of two
/// positions then fits 16.16 exactly.
pub const POS_LIMIT: Fx = Fx::from_bits((1 << 30) - 1);
const POS_ALLOWED: &str = "[-16384, 16384) px";

/// The longest set length, 32767 px.
pub const LENGTH_MAX: Fx = Fx::from_int(32767);
const LENGTH_ALLOWED: &str = "(0, 32767] px";

/// A path that measures 32768 px or more (beyond 16.16) is solved with
/// its lengths shifted right by this: at an eighth of their size.
const WIDE_SHIFT: u32 = 3;

/// The largest gravity component, 64 px/frame².
pub const GRAVITY_LIMIT: Fx = Fx::from_int(64);
/// The largest reel rate, 256 px/frame.
pub const REEL_RATE_LIMIT: Fx = Fx::from_int(256);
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
    /// steps). See [`Rope::step`] for how the per-frame figures are split.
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

/// Hashes the state and not what is derived from it (the cached gravity and
/// plan), in the order and form it always has, the points by contents
/// ([`Points`]' hash): equal ropes hash equal, whatever history built them.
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

/// What a frame runs, as bits: chosen whenever the rope changes (config,
/// lock pattern, points or none), so that a frame makes one dispatch
/// instead of a check per effect and per end. Derived from the rest of
/// the state, so a copy of the rope carries the right one.
#[repr(transparent)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
struct Plan(u8);

impl Plan {
    /// End A is free.
    const A: u8 = 1;
    /// End B is free.
    const B: u8 = 2;
    /// The Arc solve (else Rigid).
    const ARC: u8 = 4;
    /// There are points between the ends.
    const POINTS: u8 = 8;
    /// Gravity is on.
    const GRAVITY: u8 = 16;
    /// The full frame: reel, friction, a fraction or spring solve, no
    /// solve, or substeps (the plain frame is Rigid or Arc with gravity
    /// at most).
    const FULL: u8 = 32;
    /// Full frame: friction is on.
    const FRICTION: u8 = 64;
    /// Full frame: reeling is on.
    const REEL: u8 = 128;

    #[inline]
    fn of<N>(e: &Effects<N>, a: &End<N>, b: &End<N>, points: bool) -> Self {
        let bit = |on: bool, b: u8| if on { b } else { 0 };
        let plain = matches!(e.solve, effects::SOLVE_RIGID | effects::SOLVE_ARC)
            & (e.on & (effects::FRICTION | effects::REEL) == 0)
            & (e.substeps_log2 == 0);
        Self(
            bit(!a.locked, Self::A)
                | bit(!b.locked, Self::B)
                | bit(e.solve == effects::SOLVE_ARC, Self::ARC)
                | bit(points, Self::POINTS)
                | bit(e.on & effects::GRAVITY != 0, Self::GRAVITY)
                | bit(!plain, Self::FULL)
                | bit(e.on & effects::FRICTION != 0, Self::FRICTION)
                | bit(e.on & effects::REEL != 0, Self::REEL),
        )
    }

    #[inline(always)]
    const fn has(self, bit: u8) -> bool {
        self.0 & bit != 0
    }
}

/// The plan bits the plain frame branches on, known at compile time
/// (`Fixed`) or read at run time ([`Plan`] itself). The plain frame is
/// written once, over [`Bits`]: with `Fixed` each plan has a copy of its
/// own, holding only the code the plan runs (the fast frame: each test of
/// a bit is on a constant, so the code generator leaves out the branch
/// not taken); with [`Plan`] one copy serves every plan and branches on
/// its bits (the `compact` feature's plain frame, when `Fixed` is not
/// built). A plan runs the same operations on the same values through
/// either, so both leave the same bits.
trait PlanBits: Copy {
    /// The bits, when they are known at compile time.
    const KNOWN: Option<u8>;
    /// The bits the taut solve of a rope with no points reads (neither
    /// points nor gravity), for the one function of its own it has.
    type Taut: PlanBits;
    /// The bits at run time.
    fn read(self) -> u8;
    /// The bits of [`PlanBits::Taut`].
    fn taut(self) -> Self::Taut;
}

/// A plan's bits as a type: one copy of the plain frame per plan.
#[cfg(not(feature = "compact"))]
#[derive(Clone, Copy)]
struct Fixed<const ARC: bool, const A: bool, const B: bool, const POINTS: bool, const GRAVITY: bool>;

#[cfg(not(feature = "compact"))]
impl<const ARC: bool, const A: bool, const B: bool, const POINTS: bool, const GRAVITY: bool>
    Fixed<ARC, A, B, POINTS, GRAVITY>
{
    const BITS: u8 = (ARC as u8 * Plan::ARC)
        | (A as u8 * Plan::A)
        | (B as u8 * Plan::B)
        | (POINTS as u8 * Plan::POINTS)
        | (GRAVITY as u8 * Plan::GRAVITY);
}

#[cfg(not(feature = "compact"))]
impl<const ARC: bool, const A: bool, const B: bool, const POINTS: bool, const GRAVITY: bool> PlanBits
    for Fixed<ARC, A, B, POINTS, GRAVITY>
{
    const KNOWN: Option<u8> = Some(Self::BITS);
    type Taut = Fixed<ARC, A, B, false, false>;
    #[inline(always)]
    fn read(self) -> u8 {
        Self::BITS
    }
    #[inline(always)]
    fn taut(self) -> Self::Taut {
        Fixed
    }
}

/// A plan's bits at run time: one copy of the plain frame for every plan.
impl PlanBits for Plan {
    const KNOWN: Option<u8> = None;
    type Taut = Plan;
    #[inline(always)]
    fn read(self) -> u8 {
        self.0
    }
    #[inline(always)]
    fn taut(self) -> Plan {
        self
    }
}

/// The plain frame's view of a plan's bits (see [`PlanBits`]).
#[derive(Clone, Copy)]
struct Bits<P>(P);

impl<P: PlanBits> Bits<P> {
    #[inline(always)]
    fn has(self, bit: u8) -> bool {
        match P::KNOWN {
            Some(known) => known & bit != 0,
            None => self.0.read() & bit != 0,
        }
    }
    /// Arc (else Rigid).
    #[inline(always)]
    fn arc(self) -> bool {
        self.has(Plan::ARC)
    }
    /// End A is free.
    #[inline(always)]
    fn a(self) -> bool {
        self.has(Plan::A)
    }
    /// End B is free.
    #[inline(always)]
    fn b(self) -> bool {
        self.has(Plan::B)
    }
    /// There are points between the ends.
    #[inline(always)]
    fn points(self) -> bool {
        self.has(Plan::POINTS)
    }
    /// Gravity is on.
    #[inline(always)]
    fn gravity(self) -> bool {
        self.has(Plan::GRAVITY)
    }
    /// The bits the taut solve reads.
    #[inline(always)]
    fn taut(self) -> Bits<P::Taut> {
        Bits(self.0.taut())
    }
}

/// The lengths of a rope's locked ends' segments, remembered between
/// frames by [`Rope::constrain_held`]: a cache, not state. Each end's
/// entry holds the end's position, its neighbouring point and what the
/// metric measured between them; it is used only while both are where they
/// were, so a stale one is measured again, never used. `default()` is empty.
///
/// Keep one per rope (a rope of another metric measures differently).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct HeldLengths<N> {
    /// Per end (A, B): the end's position, its neighbour, and the
    /// measure (`None`: too long for the plain solve).
    ends: [Option<HeldLength<N>>; 2],
}

/// One end's entry of [`HeldLengths`].
type HeldLength<N> = (Vec2<N>, Vec2<N>, Option<N>);

impl<N: Real> HeldLengths<N> {
    /// The plain solve's measure of the segment from `end` to `pivot`
    /// (its length; no inverse: a locked end is not moved), from the
    /// cache if `side`'s entry is for these two points.
    #[inline]
    fn get<M: Metric>(&mut self, side: Side, pivot: Vec2<N>, end: Vec2<N>) -> Option<(N, Option<N::Inv>)> {
        let slot = &mut self.ends[side as usize];
        let len = match *slot {
            Some((e, p, len)) if e == end && p == pivot => len,
            _ => {
                // both points are in the domain: the difference is exact
                let d = Vec2::new(pivot.x.exact_sub(end.x), pivot.y.exact_sub(end.y));
                let len = M::measure_fit_below(d, &mut NoOps).map(|(l, _)| l);
                *slot = Some((end, pivot, len));
                len
            }
        };
        len.map(|l| (l, None))
    }
}

/// The everyday rope: 16.16, exact Euclidean length, 256-entry reciprocal
/// table with one Newton–Raphson step.
pub type FxRope<const CAP: usize = 16> = Rope<Fx, Magnitude, Lut<256, 1>, CAP>;

fn check<N: Real>(v: N, lo: N, hi: N, field: &'static str, allowed: &'static str) -> Result<(), Error> {
    // `!(lo <= v && v <= hi)` also rejects NaN for float systems
    if lo <= v && v <= hi { Ok(()) } else { Err(Error::OutOfRange { field, allowed }) }
}

fn check_pos<N: Real>(p: Vec2<N>, fx: &'static str, fy: &'static str) -> Result<(), Error> {
    let lim = N::from_fx(POS_LIMIT);
    check(p.x, -lim, lim, fx, POS_ALLOWED)?;
    check(p.y, -lim, lim, fy, POS_ALLOWED)
}

fn check_end<N: Real>(e: &End<N>, side: Side) -> Result<(), Error> {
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

fn check_length<N: Real>(l: N, field: &'static str) -> Result<(), Error> {
    check(l, N::from_fx(Fx::EPSILON), N::from_fx(LENGTH_MAX), field, LENGTH_ALLOWED)
}

/// With reeling on, the set length must lie in the reel's `[min, max]`
/// (else the first frame would snap it there): refused, not clamped.
fn check_in_reel<N: Real>(l: N, c: &Config<N>) -> Result<(), Error> {
    match c.reel {
        Some(r) => check(l, r.min, r.max, "length", "[reel.min, reel.max] px (the reel's limits)"),
        None => Ok(()),
    }
}

/// Validates every field of a [`Config`].
fn check_config<N: Real>(c: &Config<N>) -> Result<(), Error> {
    if let Some(g) = c.gravity {
        let lim = N::from_fx(GRAVITY_LIMIT);
        check(g.x, -lim, lim, "gravity.x", "[-64, 64] px/frame²")?;
        check(g.y, -lim, lim, "gravity.y", "[-64, 64] px/frame²")?;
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
        check(r.rate, -lim, lim, "reel.rate", "[-256, 256] px/frame")?;
        check_length(r.min, "reel.min")?;
        check(r.max, r.min, N::from_fx(LENGTH_MAX), "reel.max", "[reel.min, 32767] px")?;
    }
    Ok(())
}

/// The measured state of the end segments, before anything moves.
struct Seg<N: Real> {
    /// `neighbour − end`.
    d: Vec2<N>,
    len: N,
    inv: Option<N::Inv>,
}

impl<N: Real, M: Metric, R: Recip, const CAP: usize> Rope<N, M, R, CAP> {
    /// A rope from end A to end B with set length `length` and no points.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] naming the field: a position (or `pos −
    /// velocity`) outside `[-16384, 16384)` px, a length outside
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
            check(
                r.max,
                self.length,
                N::from_fx(LENGTH_MAX),
                "reel.max",
                "[length, 32767] px: the set length must stay in [reel.min, reel.max]",
            )?;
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
        let before = self.measured_length();
        self.points.push_front(p).map_err(|_| Error::Full { capacity: CAP })?;
        self.interior = interior;
        self.carry_len_prev(before);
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
        let before = self.measured_length();
        self.points.push_back(p).map_err(|_| Error::Full { capacity: CAP })?;
        self.interior = interior;
        self.carry_len_prev(before);
        Ok(())
    }

    /// Pops the front point.
    ///
    /// # Errors
    /// [`Error::Empty`] if there are no points; the rope is unchanged.
    pub fn pop_front(&mut self) -> Result<Vec2<N>, Error> {
        let before = self.measured_length();
        let p = self.points.pop_front().ok_or(Error::Empty)?;
        self.interior = match self.points.front() {
            // subtracting the same value that was added: exact in 16.16
            Some(q) if self.points.len() > 1 => self.interior - M::length(q - p, &mut NoOps),
            _ => N::ZERO,
        };
        self.carry_len_prev(before);
        Ok(p)
    }

    /// Pops the back point.
    ///
    /// # Errors
    /// [`Error::Empty`] if there are no points; the rope is unchanged.
    pub fn pop_back(&mut self) -> Result<Vec2<N>, Error> {
        let before = self.measured_length();
        let p = self.points.pop_back().ok_or(Error::Empty)?;
        self.interior = match self.points.back() {
            Some(q) if self.points.len() > 1 => self.interior - M::length(p - q, &mut NoOps),
            _ => N::ZERO,
        };
        self.carry_len_prev(before);
        Ok(p)
    }

    /// After a push or pop (`before`: the measured length before it): the
    /// spring's `len_prev` moves by the same step as the measured length,
    /// so a point added off the rope's line (a pulley) is not read as a
    /// stretch rate on the next frame, and a wrap point on the line
    /// changes nothing.
    fn carry_len_prev(&mut self, before: N) {
        self.replan();
        self.len_prev = self.len_prev + (self.measured_length() - before);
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

    /// The frame each plan runs, indexed by the plan's bits 0–5 (see
    /// [`Rope::step`]); built at compile time.
    const FRAMES: [fn(&mut Self); 64] = {
        let mut t: [fn(&mut Self); 64] = [Self::frame_nothing; 64];
        let mut i = 0;
        while i < 64 {
            t[i] = if i & Plan::FULL as usize != 0 {
                Self::step_full
            } else if i & (Plan::A | Plan::B) as usize == 0 {
                // both ends locked, nothing reeled: nothing changes
                Self::frame_nothing
            } else {
                Self::plain_frame_of(i)
            };
            i += 1;
        }
        t
    };

    /// The plain frame of plan `i` (bits A 1, B 2, ARC 4, POINTS 8,
    /// GRAVITY 16; at least one end free): a copy of its own.
    #[cfg(not(feature = "compact"))]
    const fn plain_frame_of(i: usize) -> fn(&mut Self) {
        match i {
            1 => Self::plain::<false, true, false, false, false>,
            2 => Self::plain::<false, false, true, false, false>,
            3 => Self::plain::<false, true, true, false, false>,
            5 => Self::plain::<true, true, false, false, false>,
            6 => Self::plain::<true, false, true, false, false>,
            7 => Self::plain::<true, true, true, false, false>,
            9 => Self::plain::<false, true, false, true, false>,
            10 => Self::plain::<false, false, true, true, false>,
            11 => Self::plain::<false, true, true, true, false>,
            13 => Self::plain::<true, true, false, true, false>,
            14 => Self::plain::<true, false, true, true, false>,
            15 => Self::plain::<true, true, true, true, false>,
            17 => Self::plain::<false, true, false, false, true>,
            18 => Self::plain::<false, false, true, false, true>,
            19 => Self::plain::<false, true, true, false, true>,
            21 => Self::plain::<true, true, false, false, true>,
            22 => Self::plain::<true, false, true, false, true>,
            23 => Self::plain::<true, true, true, false, true>,
            25 => Self::plain::<false, true, false, true, true>,
            26 => Self::plain::<false, false, true, true, true>,
            27 => Self::plain::<false, true, true, true, true>,
            29 => Self::plain::<true, true, false, true, true>,
            30 => Self::plain::<true, false, true, true, true>,
            31 => Self::plain::<true, true, true, true, true>,
            _ => Self::frame_nothing,
        }
    }

    /// The plain frame of plan `i`, `compact` build: one copy for every
    /// plan ([`Rope::plain_any`]).
    #[cfg(feature = "compact")]
    const fn plain_frame_of(_: usize) -> fn(&mut Self) {
        Self::plain_any
    }

    /// Nothing to do: the frame, advance and solve of a plain rope with
    /// both ends locked.
    fn frame_nothing(&mut self) {}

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

    /// Each plan's [`advance`](Self::advance), indexed by the plan's bits
    /// 0–5 (A 1, B 2, ARC 4, POINTS 8, GRAVITY 16, FULL 32).
    const ADVANCES: [fn(&mut Self); 64] = {
        let mut t: [fn(&mut Self); 64] = [Self::frame_nothing; 64];
        let mut i = 0;
        while i < 64 {
            t[i] = if i & Plan::FULL as usize != 0 {
                Self::advance_full_dispatch
            } else if i & (Plan::A | Plan::B) as usize == 0 {
                Self::frame_nothing
            } else {
                Self::advance_of(i)
            };
            i += 1;
        }
        t
    };

    /// Each plan's [`constrain_held`](Self::constrain_held), indexed as
    /// [`Rope::ADVANCES`].
    const CONSTRAINS: [fn(&mut Self, &mut HeldLengths<N>); 64] = {
        let mut t: [fn(&mut Self, &mut HeldLengths<N>); 64] = [Self::constrain_nothing; 64];
        let mut i = 0;
        while i < 64 {
            t[i] = if i & Plan::FULL as usize != 0 {
                Self::constrain_full_held
            } else if i & (Plan::A | Plan::B) as usize == 0 {
                Self::constrain_nothing
            } else {
                Self::constrain_of(i)
            };
            i += 1;
        }
        t
    };

    /// The advance of plain plan `i` (at least one end free): a copy of its own.
    #[cfg(not(feature = "compact"))]
    const fn advance_of(i: usize) -> fn(&mut Self) {
        match i & (Plan::A | Plan::B | Plan::GRAVITY) as usize {
            1 => Self::advance_plain::<true, false, false>,
            2 => Self::advance_plain::<false, true, false>,
            3 => Self::advance_plain::<true, true, false>,
            17 => Self::advance_plain::<true, false, true>,
            18 => Self::advance_plain::<false, true, true>,
            _ => Self::advance_plain::<true, true, true>,
        }
    }

    /// The advance of plain plan `i`, `compact` build: one copy for every
    /// plan ([`Rope::verlet_any`]).
    #[cfg(feature = "compact")]
    const fn advance_of(_: usize) -> fn(&mut Self) {
        Self::verlet_any
    }

    /// The solve of plain plan `i` (at least one end free): a copy of its own.
    #[cfg(not(feature = "compact"))]
    const fn constrain_of(i: usize) -> fn(&mut Self, &mut HeldLengths<N>) {
        match i & (Plan::A | Plan::B | Plan::ARC | Plan::POINTS) as usize {
            1 => Self::constrain_plain::<false, true, false, false>,
            2 => Self::constrain_plain::<false, false, true, false>,
            3 => Self::constrain_plain::<false, true, true, false>,
            5 => Self::constrain_plain::<true, true, false, false>,
            6 => Self::constrain_plain::<true, false, true, false>,
            7 => Self::constrain_plain::<true, true, true, false>,
            9 => Self::constrain_plain::<false, true, false, true>,
            10 => Self::constrain_plain::<false, false, true, true>,
            11 => Self::constrain_plain::<false, true, true, true>,
            13 => Self::constrain_plain::<true, true, false, true>,
            14 => Self::constrain_plain::<true, false, true, true>,
            _ => Self::constrain_plain::<true, true, true, true>,
        }
    }

    /// The solve of plain plan `i`, `compact` build: one copy for every
    /// plan ([`Rope::constrain_any`]).
    #[cfg(feature = "compact")]
    const fn constrain_of(_: usize) -> fn(&mut Self, &mut HeldLengths<N>) {
        Self::constrain_any
    }

    /// The plain plans' [`advance`](Self::advance): Verlet, gravity at most.
    #[cfg(not(feature = "compact"))]
    #[inline(never)]
    fn advance_plain<const A: bool, const B: bool, const GRAVITY: bool>(&mut self) {
        self.verlet(Bits(Fixed::<false, A, B, false, GRAVITY>));
    }

    /// The plain plans' [`constrain_held`](Self::constrain_held): the
    /// Rigid or Arc solve.
    #[cfg(not(feature = "compact"))]
    #[inline(never)]
    fn constrain_plain<const ARC: bool, const A: bool, const B: bool, const POINTS: bool>(
        &mut self,
        held: &mut HeldLengths<N>,
    ) {
        let p = Bits(Fixed::<ARC, A, B, POINTS, false>);
        if let Some((pa, pb)) = self.solve_at(p, self.a.pos, self.b.pos, Some(held)) {
            self.store(p, pa, pb);
        }
    }

    /// [`constrain_held`](Self::constrain_held)'s solve for a plain plan,
    /// `compact` build: one copy that reads the plan's bits.
    #[cfg(feature = "compact")]
    #[inline(never)]
    fn constrain_any(&mut self, held: &mut HeldLengths<N>) {
        let p = Bits(self.plan);
        if let Some((pa, pb)) = self.solve_at(p, self.a.pos, self.b.pos, Some(held)) {
            self.store(p, pa, pb);
        }
    }

    /// The full plans' [`constrain_held`](Self::constrain_held) (they
    /// measure every segment).
    fn constrain_full_held(&mut self, _: &mut HeldLengths<N>) {
        self.constrain_full_dispatch();
    }

    /// Nothing to solve: both ends locked.
    fn constrain_nothing(&mut self, _: &mut HeldLengths<N>) {}

    /// [`Rope::advance`]'s Verlet step for a plain plan, `compact` build:
    /// one copy that reads the plan's bits.
    #[cfg(any(test, feature = "compact"))]
    #[inline(never)]
    fn verlet_any(&mut self) {
        self.verlet(Bits(self.plan));
    }

    /// [`Rope::constrain`]'s solve for a plain plan in one copy that reads
    /// the plan's bits (nothing when both ends are locked): the `compact`
    /// build's [`Rope::constrain_any`] with no cache, for the unit test that
    /// holds it to the default build's copies.
    #[cfg(all(test, not(feature = "compact")))]
    #[inline(never)]
    fn solve_any(&mut self) {
        let p = Bits(self.plan);
        if p.a() || p.b() {
            self.solve(p);
        }
    }

    /// The plain frame: Verlet with gravity at most, then the Rigid or Arc
    /// solve, for free ends `A`, `B` and with or without points. A function
    /// of its own per plan, so that each saves only the registers it needs.
    ///
    /// With no points and a metric with a slack test
    /// ([`Metric::SLACK_TEST`]), the frame ends here when the test passes
    /// and the rest of the solve is a function of its own
    /// ([`Rope::solve_taut`]): the slack frame then saves none of the
    /// registers the solve needs (a layout choice: the results are the
    /// same).
    #[cfg(not(feature = "compact"))]
    #[inline(never)]
    fn plain<const ARC: bool, const A: bool, const B: bool, const POINTS: bool, const GRAVITY: bool>(&mut self) {
        self.plain_frame(Bits(Fixed::<ARC, A, B, POINTS, GRAVITY>));
    }

    /// `Rope::plain` for every plan in one copy, which reads the plan's
    /// bits (the `compact` build's plain frame).
    #[cfg(any(test, feature = "compact"))]
    #[inline(never)]
    fn plain_any(&mut self) {
        self.plain_frame(Bits(self.plan));
    }

    /// The plain frame of the plan `p` (its bits as the rope's own).
    #[inline(always)]
    fn plain_frame<P: PlanBits>(&mut self, p: Bits<P>) {
        // Verlet with no clamp on the chain: a free end that would leave
        // the domain takes the clamped frame instead (nothing is stored
        // before the choice)
        let Some((pa, pb)) = self.verlet_within(p) else {
            return self.plain_clamped(p);
        };
        if p.a() {
            self.a.prev = self.a.pos;
        }
        if p.b() {
            self.b.prev = self.b.pos;
        }
        self.store(p, pa, pb);
        self.plain_solve(p);
    }

    /// [`Rope::plain_frame`] for a frame whose Verlet step reaches the
    /// domain's edge (clamped there).
    #[cold]
    #[inline(never)]
    fn plain_clamped<P: PlanBits>(&mut self, p: Bits<P>) {
        self.verlet(p);
        self.plain_solve(p);
    }

    /// The plain frame's solve, after its Verlet step.
    #[inline(always)]
    fn plain_solve<P: PlanBits>(&mut self, p: Bits<P>) {
        if !p.points() && M::SLACK_TEST {
            // both ends are in the domain: the difference is exact
            let d = Vec2::new(self.b.pos.x.exact_sub(self.a.pos.x), self.b.pos.y.exact_sub(self.a.pos.y));
            if M::surely_within(d, self.length) {
                return;
            }
            // a segment about as long as the set length (nearly every taut
            // frame) is normalised by the set length's shift, known from
            // the start of the frame (see `Real::near_shift`)
            if M::NEAR_SHIFT
                && let Some(shift) = N::near_shift(d, self.length)
            {
                return self.solve_taut::<P::Taut, true>(p.taut(), d, shift);
            }
            return self.solve_taut::<P::Taut, false>(p.taut(), d, 0);
        }
        self.solve(p);
    }

    /// The plain solve of a rope with no points past its slack test,
    /// `d = B − A` (see [`Rope::plain`]).
    #[inline(never)]
    fn solve_taut<P: PlanBits, const NEAR: bool>(&mut self, p: Bits<P>, d: Vec2<N>, shift: u32) {
        if let Some((pa, pb)) = self.solve_one_at::<P, NEAR>(p, self.a.pos, self.b.pos, d, shift) {
            self.store(p, pa, pb);
        }
    }

    /// Stores the free ends' positions.
    #[inline(always)]
    fn store<P: PlanBits>(&mut self, p: Bits<P>, pa: Vec2<N>, pb: Vec2<N>) {
        if p.a() {
            self.a.pos = pa;
        }
        if p.b() {
            self.b.pos = pb;
        }
    }

    /// Verlet for the free ends, gravity at most (the plain frame):
    /// `pos ← clamp(pos + (pos − prev) + g)`, `prev ← pos`.
    #[inline(always)]
    fn verlet<P: PlanBits>(&mut self, p: Bits<P>) {
        let (pa, pb) = self.verlet_at(p);
        self.store(p, pa, pb);
    }

    /// The free ends' Verlet positions where each stays in the domain
    /// unclamped ([`Real::extrapolate_within`]), nothing stored; `None`
    /// where one would be clamped. A locked end's position is returned as
    /// it is.
    #[inline(always)]
    fn verlet_within<P: PlanBits>(&self, p: Bits<P>) -> Option<(Vec2<N>, Vec2<N>)> {
        let (lo, hi) = (N::from_fx(-POS_LIMIT), N::from_fx(POS_LIMIT));
        let g = if p.gravity() { self.effects.gravity } else { Vec2::ZERO };
        let within = |e: &End<N>| -> Option<Vec2<N>> {
            Some(Vec2::new(
                e.pos.x.extrapolate_within(e.prev.x, g.x, lo, hi)?,
                e.pos.y.extrapolate_within(e.prev.y, g.y, lo, hi)?,
            ))
        };
        let pa = if p.a() { within(&self.a)? } else { self.a.pos };
        let pb = if p.b() { within(&self.b)? } else { self.b.pos };
        Some((pa, pb))
    }

    /// [`Rope::verlet`] with the new positions returned, not stored (`prev`
    /// is): a locked end's position is returned as it is.
    #[inline(always)]
    fn verlet_at<P: PlanBits>(&mut self, p: Bits<P>) -> (Vec2<N>, Vec2<N>) {
        let (lo, hi) = (N::from_fx(-POS_LIMIT), N::from_fx(POS_LIMIT));
        let g = if p.gravity() { self.effects.gravity } else { Vec2::ZERO };
        let pa = if p.a() { verlet_end(&mut self.a, g, lo, hi) } else { self.a.pos };
        let pb = if p.b() { verlet_end(&mut self.b, g, lo, hi) } else { self.b.pos };
        (pa, pb)
    }

    /// The Rigid or Arc solve (the plain frame), for free ends `A`, `B`.
    #[inline(always)]
    fn solve<P: PlanBits>(&mut self, p: Bits<P>) {
        if let Some((pa, pb)) = self.solve_at(p, self.a.pos, self.b.pos, None) {
            self.store(p, pa, pb);
        }
    }

    /// The Rigid or Arc solve (the plain frame), for free ends `A`, `B` at
    /// `pa`, `pb` (their stored positions are not read): the positions it
    /// leaves them at, not stored (a locked end's as it was given), or
    /// `None` when nothing moved (the rope is slack) or the wide solve
    /// took over and stored them itself. A locked end's segment length is
    /// read from `held` if given ([`Rope::constrain_held`]).
    #[inline(always)]
    fn solve_at<P: PlanBits>(
        &mut self,
        p: Bits<P>,
        mut pa: Vec2<N>,
        mut pb: Vec2<N>,
        held: Option<&mut HeldLengths<N>>,
    ) -> Option<(Vec2<N>, Vec2<N>)> {
        let mut ops = NoOps;
        // every position here is in the domain, so each difference of two
        // is exact in 16.16 (|Δ| < 2¹⁵ px)
        let diff = |u: Vec2<N>, v: Vec2<N>| Vec2::new(u.x.exact_sub(v.x), u.y.exact_sub(v.y));
        let (lo, hi) = (N::from_fx(-POS_LIMIT), N::from_fx(POS_LIMIT));
        if p.points() {
            let (p0, pn) = self.points.front_back();
            let (da, db) = (diff(p0, pa), diff(pn, pb));
            // a length or a sum past 32768 px (only ends flung apart get
            // there) is solved at an eighth of the size: the metric and
            // the sums branch where they would saturate
            // a locked end's segment: from `held` when it has it
            let mut held = held;
            let fa = match held.as_mut() {
                Some(h) if !p.a() => h.get::<M>(Side::A, p0, pa),
                _ => M::measure_fit_below(da, &mut ops),
            };
            let Some((la, own_a)) = fa else { return self.wide_at(p, pa, pb) };
            let fb = match held.as_mut() {
                Some(h) if !p.b() => h.get::<M>(Side::B, pn, pb),
                _ => M::measure_fit_below(db, &mut ops),
            };
            let Some((lb, own_b)) = fb else { return self.wide_at(p, pa, pb) };
            let Some(total) = la.add_fit(self.interior).and_then(|t| t.add_fit(lb)) else {
                return self.wide_at(p, pa, pb);
            };
            // total ∈ [0, 32768) px and L ∈ (0, 32767] px, so excess =
            // total − L fits; a rope never pushes
            let excess = total.exact_sub(self.length);
            if excess <= N::ZERO {
                return None;
            }
            let share = if p.a() && p.b() { excess.shr(1) } else { excess };
            if p.a() {
                let inv = M::inv::<N, R, _>(la, own_a, &mut ops);
                let dir = if p.arc() { Some(diff(p0, self.a.prev)) } else { None };
                pull_plain(&mut pa, da, dir, la, inv, share, lo, hi);
            }
            if p.b() {
                let inv = M::inv::<N, R, _>(lb, own_b, &mut ops);
                let dir = if p.arc() { Some(diff(pn, self.b.prev)) } else { None };
                pull_plain(&mut pb, db, dir, lb, inv, share, lo, hi);
            }
        } else {
            // one segment, A → B, measured once before either end moves
            let d = diff(pb, pa);
            // a slack rope is told apart on squares, before any root
            if M::surely_within(d, self.length) {
                return None;
            }
            return self.solve_one_at::<P, false>(p, pa, pb, d, 0);
        }
        Some((pa, pb))
    }

    /// [`Rope::solve_at`] with no points, past the slack test: `d = pb − pa`.
    #[inline(always)]
    ///
    /// `NEAR`: `shift` is the root's normalising shift, which the caller
    /// had from [`Real::near_shift`] ([`Metric::measure_fit_below_shift`]);
    /// otherwise it is not used.
    fn solve_one_at<P: PlanBits, const NEAR: bool>(
        &mut self,
        p: Bits<P>,
        mut pa: Vec2<N>,
        mut pb: Vec2<N>,
        d: Vec2<N>,
        shift: u32,
    ) -> Option<(Vec2<N>, Vec2<N>)> {
        let mut ops = NoOps;
        // both ends are in the domain: each difference of two positions is
        // exact in 16.16
        let diff = |u: Vec2<N>, v: Vec2<N>| Vec2::new(u.x.exact_sub(v.x), u.y.exact_sub(v.y));
        let (lo, hi) = (N::from_fx(-POS_LIMIT), N::from_fx(POS_LIMIT));
        // a length that saturates (ends 32768 px apart or more, which
        // only ends flung apart reach) is solved at an eighth of the
        // size: the metric branches where it would saturate
        let fit = if NEAR { M::measure_fit_below_shift(d, shift, &mut ops) } else { M::measure_fit_below(d, &mut ops) };
        let Some((len, own)) = fit else {
            return self.wide_at(p, pa, pb);
        };
        // len ∈ [0, 32768) px and L ∈ (0, 32767] px: the difference
        // fits; a rope never pushes
        let excess = len.exact_sub(self.length);
        if excess <= N::ZERO {
            return None;
        }
        let share = if p.a() && p.b() { excess.shr(1) } else { excess };
        let inv = M::inv::<N, R, _>(len, own, &mut ops);
        // the start-of-frame direction (Arc): `prev` is where each end
        // was, and the other end is its neighbour
        let dir_a = if p.arc() { Some(diff(self.b.prev, self.a.prev)) } else { None };
        let dir_b = if p.arc() { Some(diff(self.a.prev, self.b.prev)) } else { None };
        if p.a() {
            pull_plain(&mut pa, d, dir_a, len, inv, share, lo, hi);
        }
        if p.b() {
            // |d| < 2¹⁵ px componentwise: −d fits
            let nd = Vec2::new(d.x.exact_neg(), d.y.exact_neg());
            pull_plain(&mut pb, nd, dir_b, len, inv, share, lo, hi);
        }
        Some((pa, pb))
    }

    /// The wide solve from the plain one: the positions stored, then
    /// solved and stored by [`Rope::solve_wide`] (`None`: nothing is left
    /// to store).
    #[inline(always)]
    fn wide_at<P: PlanBits>(&mut self, p: Bits<P>, pa: Vec2<N>, pb: Vec2<N>) -> Option<(Vec2<N>, Vec2<N>)> {
        self.store(p, pa, pb);
        self.solve_wide(None);
        None
    }

    /// The full frame, for every config the plain one does not cover.
    #[inline(never)]
    fn step_full(&mut self) {
        if self.effects.substeps_log2 != 0 {
            return self.step_substeps();
        }
        self.advance_full_dispatch();
        self.constrain_full_dispatch();
    }

    /// A frame of `2ᵏ` substeps (see [`Rope::step`]).
    #[cold]
    #[inline(never)]
    fn step_substeps(&mut self) {
        let Some(k) = self.effects.substeps() else { return };
        // a rope read from bytes may hold any count: bounded here, so that
        // any bytes run in bounded time (every rope the core makes has
        // k ≤ SUBSTEPS_LOG2_MAX, which this leaves as it is)
        let k = u32::from(k.min(SUBSTEPS_LOG2_MAX));
        let frame = self.effects;
        // the substep's figures (a field of an effect that is off is zero,
        // and stays zero shifted); the plan's bits stay right (no effect
        // turns on or off)
        let mut sub = frame;
        sub.gravity = Vec2::new(frame.gravity.x.shr_round(2 * k), frame.gravity.y.shr_round(2 * k));
        if frame.has(effects::FRICTION) {
            sub.friction = N::ONE - (N::ONE - frame.friction).shr_round(k);
        }
        if frame.solve == effects::SOLVE_SPRING {
            (sub.solve_p, sub.solve_q) = (frame.solve_p.shr_round(2 * k), frame.solve_q.shr_round(k));
        }
        sub.reel[0] = frame.reel[0].shr_round(k);
        sub.substeps_log2 = 0;
        self.effects = sub;
        // a locked end keeps its `prev` as it is (it never moves)
        for end in [&mut self.a, &mut self.b] {
            if !end.locked {
                end.prev = end.pos - end.velocity().map(|c| c.shr_round(k));
            }
        }
        for _ in 0..(1u32 << k) {
            self.advance_full_dispatch();
            self.constrain_full_dispatch();
        }
        // back to frame scale: `prev = pos − 2ᵏ·u`, u the last substep's
        // velocity, which the next frame continues from (the frame's mean
        // velocity would lose half of each frame's gravity); kept in the
        // domain like every position, so an end read back is accepted
        let (lo, hi) = (N::from_fx(-POS_LIMIT), N::from_fx(POS_LIMIT));
        for end in [&mut self.a, &mut self.b] {
            if !end.locked {
                end.prev = (end.pos - end.velocity().map(|c| c.shl(k))).clamp(lo, hi);
            }
        }
        self.effects = frame;
    }

    /// The full advance, one copy per friction and reel on or off: each
    /// copy reads those `Option`s' payloads only when they are `Some`.
    #[inline(never)]
    fn advance_full_dispatch(&mut self) {
        #[cfg(feature = "compact")]
        self.advance_full_compact();
        #[cfg(not(feature = "compact"))]
        match (self.plan.has(Plan::FRICTION), self.plan.has(Plan::REEL)) {
            (false, false) => self.advance_full::<false, false>(),
            (true, false) => self.advance_full::<true, false>(),
            (false, true) => self.advance_full::<false, true>(),
            (true, true) => self.advance_full::<true, true>(),
        }
    }

    #[inline(always)]
    fn advance_full<const FRICTION: bool, const REEL: bool>(&mut self) {
        let e = self.effects;
        if REEL && let Some(r) = e.reel() {
            // L ← clamp(L + rate, min, max)
            self.length = (self.length + r.rate).max(r.min).min(r.max);
        }
        let grav = self.plan.has(Plan::GRAVITY);
        let (mut push_a, mut push_b) = (e.gravity, e.gravity);
        let (mut on_a, mut on_b) = (grav, grav);
        if e.solve == effects::SOLVE_SPRING
            && let Some((acc_a, acc_b)) = self.spring(e.solve_p, e.solve_q)
        {
            // both accelerations are defined values (zero for a locked end)
            push_a = if grav { push_a + acc_a } else { acc_a };
            push_b = if grav { push_b + acc_b } else { acc_b };
            (on_a, on_b) = (!self.a.locked, !self.b.locked);
        }
        let f = if FRICTION { e.friction } else { N::ONE };
        let (lo, hi) = (N::from_fx(-POS_LIMIT), N::from_fx(POS_LIMIT));
        self.a.integrate::<FRICTION>(f, on_a.then_some(push_a), lo, hi);
        self.b.integrate::<FRICTION>(f, on_b.then_some(push_b), lo, hi);
    }

    /// [`Rope::advance_full_dispatch`], `compact` build: two copies, by
    /// friction. Reeling is read from the effects in both (a reel that is
    /// off is `None` there, as the plan's bit says), and the spring is a
    /// function of its own.
    #[cfg(any(test, feature = "compact"))]
    #[inline(always)]
    fn advance_full_compact(&mut self) {
        match self.plan.has(Plan::FRICTION) {
            false => self.advance_full::<false, true>(),
            true => self.advance_full::<true, true>(),
        }
    }

    /// The full positional solve, one copy per solve kind that carries a
    /// number (a fraction) or not.
    #[inline(never)]
    fn constrain_full_dispatch(&mut self) {
        #[cfg(feature = "compact")]
        self.constrain_full_compact();
        #[cfg(not(feature = "compact"))]
        match self.effects.solve {
            effects::SOLVE_FRACTION => self.constrain_full(Some(self.effects.solve_p)),
            effects::SOLVE_RIGID | effects::SOLVE_ARC => self.constrain_full(None),
            _ => {}
        }
    }

    /// [`Rope::constrain_full_dispatch`], `compact` build: one copy, the
    /// fraction an `Option` at run time.
    #[cfg(any(test, feature = "compact"))]
    #[inline(always)]
    fn constrain_full_compact(&mut self) {
        let fraction = match self.effects.solve {
            effects::SOLVE_FRACTION => Some(Some(self.effects.solve_p)),
            effects::SOLVE_RIGID | effects::SOLVE_ARC => Some(None),
            _ => None,
        };
        if let Some(fraction) = fraction {
            self.constrain_full(fraction);
        }
    }

    /// Moves each free end toward its neighbour by `share` (step 4 of the
    /// module doc): along its segment `sa`/`sb`, or for Arc along its
    /// start-of-frame direction. Shared by the full solve and the wide
    /// one, which differ only in the scale of `share` and the segments.
    #[inline(always)]
    fn pull_ends(&mut self, sa: &Seg<N>, sb: Option<&Seg<N>>, share: N, arc: bool) {
        let mut ops = NoOps;
        let (db, lb) = match sb {
            Some(sb) => (sb.d, sb.len),
            None => (-sa.d, sa.len),
        };
        // pull along the start-of-frame directions (Arc), measured before
        // either end moves
        let (na, nb) = match (self.points.front(), self.points.back()) {
            (Some(p0), Some(pn)) => (p0, pn),
            _ => (self.b.prev, self.a.prev),
        };
        let (lo, hi) = (N::from_fx(-POS_LIMIT), N::from_fx(POS_LIMIT));
        // an inverse only where an end moves, from defined lengths
        if !self.a.locked {
            let inv = M::inv::<N, R, _>(sa.len, sa.inv, &mut ops);
            let dir = arc.then(|| na - self.a.prev);
            pull_full(&mut self.a.pos, sa.d, dir, sa.len, inv, share, lo, hi);
        }
        if !self.b.locked {
            let inv = match sb {
                Some(sb) => M::inv::<N, R, _>(sb.len, sb.inv, &mut ops),
                None => M::inv::<N, R, _>(sa.len, sa.inv, &mut ops),
            };
            let dir = arc.then(|| nb - self.b.prev);
            pull_full(&mut self.b.pos, db, dir, lb, inv, share, lo, hi);
        }
    }

    #[inline(always)]
    fn constrain_full(&mut self, fraction: Option<N>) {
        let arc = self.effects.solve == effects::SOLVE_ARC;
        if self.a.locked && self.b.locked {
            return;
        }
        let (sa, sb, total) = self.measure();
        if total >= N::from_fx(Fx::MAX) {
            return self.solve_wide(fraction);
        }
        // excess = len − L; a rope never pushes
        let excess = total - self.length;
        if excess <= N::ZERO {
            return;
        }
        let amount = match fraction {
            Some(f) => excess * f,
            None => excess,
        };
        let both = !self.a.locked && !self.b.locked;
        let share = if both { amount.shr(1) } else { amount };
        // the neighbour of B is A itself when there are no points
        self.pull_ends(&sa, sb.as_ref(), share, arc);
    }

    /// End segments before anything moves: A's, B's (`None` when there are
    /// no points: then A's segment is `A → B`) and the total length.
    #[inline(always)]
    fn measure(&self) -> (Seg<N>, Option<Seg<N>>, N) {
        let mut ops = NoOps;
        match (self.points.front(), self.points.back()) {
            (Some(p0), Some(pn)) => {
                let da = p0 - self.a.pos;
                let db = pn - self.b.pos;
                let (la, ia) = M::measure(da, &mut ops);
                let (lb, ib) = M::measure(db, &mut ops);
                let total = la + self.interior + lb;
                (Seg { d: da, len: la, inv: ia }, Some(Seg { d: db, len: lb, inv: ib }), total)
            }
            _ => {
                let d = self.b.pos - self.a.pos;
                let (len, inv) = M::measure(d, &mut ops);
                (Seg { d, len, inv }, None, len)
            }
        }
    }

    /// As [`Rope::measure`] with every length (and the total) taken at an
    /// eighth of its size, `|d/8|`: the form of a path too long for the
    /// number system (16.16 holds less than 32768 px). The end segments'
    /// `d` stay whole; their `len` and inverse are of `d/8`. Each end
    /// segment is below 2¹⁶ px in every metric (Manhattan's worst: both
    /// components below 2¹⁵ px) and the interior at most 32767 px, so the
    /// eighth total is below 20480 px and fits.
    #[inline(always)]
    fn measure_eighth(&self) -> (Seg<N>, Option<Seg<N>>, N) {
        let mut ops = NoOps;
        let eighth = |d: Vec2<N>| Vec2::new(d.x.shr(WIDE_SHIFT), d.y.shr(WIDE_SHIFT));
        match (self.points.front(), self.points.back()) {
            (Some(p0), Some(pn)) => {
                let da = p0 - self.a.pos;
                let db = pn - self.b.pos;
                let (la, ia) = M::measure(eighth(da), &mut ops);
                let (lb, ib) = M::measure(eighth(db), &mut ops);
                let total = la + self.interior.shr(WIDE_SHIFT) + lb;
                (Seg { d: da, len: la, inv: ia }, Some(Seg { d: db, len: lb, inv: ib }), total)
            }
            _ => {
                let d = self.b.pos - self.a.pos;
                let (len, inv) = M::measure(eighth(d), &mut ops);
                (Seg { d, len, inv }, None, len)
            }
        }
    }

    /// The positional solve of a path whose length saturates the number
    /// system (32768 px or more; only ends flung apart get there): the
    /// same solve as the rest of the module, every length at an eighth of
    /// its size. The move `d · (share/|d|)` depends only on the ratio,
    /// which is the same at any scale: `excess/8 = len/8 + interior/8 −
    /// L/8`, `share/8` from it, and each end moves by `d · (share/8) /
    /// |d/8|` (Arc: `d_prev · …`), onto its neighbour when `share/8 ≥
    /// |d/8|`. The scale costs 3 bits of resolution (2⁻¹³ px) on a rope
    /// this long. Cold: an in-range rope never comes here.
    #[cold]
    #[inline(never)]
    fn solve_wide(&mut self, fraction: Option<N>) {
        if self.a.locked && self.b.locked {
            return;
        }
        let arc = self.effects.solve == effects::SOLVE_ARC;
        let (sa, sb, total) = self.measure_eighth();
        // excess/8 = len/8 − L/8; a rope never pushes
        let excess = total - self.length.shr(WIDE_SHIFT);
        if excess <= N::ZERO {
            return;
        }
        let amount = match fraction {
            Some(f) => excess * f,
            None => excess,
        };
        let share = if !self.a.locked && !self.b.locked { amount.shr(1) } else { amount };
        self.pull_ends(&sa, sb.as_ref(), share, arc);
    }

    /// The spring's accelerations on A and B (step 2 of the module doc),
    /// zero for a locked end; `None` when the rope is slack or the tension
    /// is not positive. Inlined in each copy of the full advance, or with
    /// the `compact` feature a function of its own that both call.
    #[cfg_attr(not(feature = "compact"), inline(always))]
    #[cfg_attr(feature = "compact", inline(never))]
    fn spring(&mut self, k: N, c: N) -> Option<(Vec2<N>, Vec2<N>)> {
        let mut ops = NoOps;
        let (mut sa, mut sb, total) = self.measure();
        let (excess, rate);
        if total >= N::from_fx(Fx::MAX) {
            // a path too long for the number system: lengths, excess, rate
            // and tension at an eighth of their size (see `solve_wide`);
            // `T/|d|` is the same at any scale. `len_prev` holds at most
            // 32768 px: after a frame that long the rate is not known, and
            // the damping term is left out until the rope is back in range
            let (qa, qb, qt) = self.measure_eighth();
            rate = if self.len_prev >= N::from_fx(Fx::MAX) { N::ZERO } else { qt - self.len_prev.shr(WIDE_SHIFT) };
            excess = qt - self.length.shr(WIDE_SHIFT);
            (sa, sb) = (qa, qb);
        } else {
            rate = total - self.len_prev;
            excess = total - self.length;
        }
        self.len_prev = total;
        if excess <= N::ZERO {
            return None;
        }
        // T = max(0, k·excess + c·rate)
        let t = k * excess + c * rate;
        if t <= N::ZERO {
            return None;
        }
        let acc = |seg: &Seg<N>, d: Vec2<N>, ops: &mut NoOps| {
            let inv = M::inv::<N, R, _>(seg.len, seg.inv, ops);
            // accel = d · min(T/|d|, 1): never past the neighbour in a frame
            N::scale_frac(d, t, inv, ops)
        };
        let acc_a = if self.a.locked { Vec2::ZERO } else { acc(&sa, sa.d, &mut ops) };
        let acc_b = if self.b.locked {
            Vec2::ZERO
        } else {
            match &sb {
                Some(sb) => acc(sb, sb.d, &mut ops),
                None => acc(&sa, -sa.d, &mut ops),
            }
        };
        Some((acc_a, acc_b))
    }
}

/// One free end's plain Verlet step: `prev ← pos`, and the new position
/// `clamp(2·pos − prev + g)` returned (not stored).
#[inline(always)]
fn verlet_end<N: Real>(e: &mut End<N>, g: Vec2<N>, lo: N, hi: N) -> Vec2<N> {
    let (pos, prev) = (e.pos, e.prev);
    e.prev = pos;
    // formed exactly and clamped: what the saturating `pos + vel + g` then
    // clamp gives, as |g| ≤ 64 px and pos, prev are in the domain
    Vec2::new(pos.x.extrapolate_clamp(prev.x, g.x, lo, hi), pos.y.extrapolate_clamp(prev.y, g.y, lo, hi))
}

/// The plain solve's move of one end toward its neighbour `pos + d`, by
/// `share` (px, in the rope's metric): onto the neighbour when
/// `share ≥ |d|`; else Rigid `pos += d · (share/|d|)`, Arc
/// `pos += dir · (share/|d|)` along the start-of-frame direction `dir`.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn pull_plain<N: Real>(
    pos: &mut Vec2<N>,
    d: Vec2<N>,
    dir: Option<Vec2<N>>,
    len: N,
    inv: N::Inv,
    share: N,
    lo: N,
    hi: N,
) {
    if share >= len {
        // pos + d is the neighbour, in the domain
        *pos = Vec2::new(pos.x.exact_add(d.x), pos.y.exact_add(d.y));
    } else if let Some(dir) = dir {
        // `dir` is not `d`: the move can leave the convex hull of the end
        // and its neighbour, so it is clamped into the domain again. It is
        // not bounded by the excess either: |m| = |dir|·share/|d| ≤ |dir|,
        // and dir (a difference of two positions) is up to 2¹⁵ px, so
        // pos + m can pass 16.16's range, and `add_clamp` branches on the
        // overflow (16.16 on a 32-bit target: an `i32` add, saturated past
        // it, then clamped)
        let m = N::scale_frac_below(dir, share, inv, &mut NoOps);
        *pos = Vec2::new(pos.x.add_clamp(m.x, lo, hi), pos.y.add_clamp(m.y, lo, hi));
    } else {
        // d·k with k ∈ [0, 1] is between 0 and d componentwise: pos + d·k
        // lies between the end and its neighbour, in the domain
        let m = N::scale_frac_below(d, share, inv, &mut NoOps);
        *pos = Vec2::new(pos.x.exact_add(m.x), pos.y.exact_add(m.y));
    }
}

/// The full solve's move (saturating arithmetic throughout): as
/// [`pull_plain`].
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn pull_full<N: Real>(
    pos: &mut Vec2<N>,
    d: Vec2<N>,
    dir: Option<Vec2<N>>,
    len: N,
    inv: N::Inv,
    share: N,
    lo: N,
    hi: N,
) {
    if share >= len {
        *pos = *pos + d;
    } else if let Some(dir) = dir {
        let moved = *pos + N::scale_frac(dir, share, inv, &mut NoOps);
        *pos = moved.clamp(lo, hi);
    } else {
        *pos = *pos + N::scale_frac(d, share, inv, &mut NoOps);
    }
}
