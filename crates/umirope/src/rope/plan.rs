//! What a frame runs: a rope's [`Plan`] (its effects and lock pattern as
//! bits), the plain frame's view of those bits ([`PlanBits`], [`Bits`]), and
//! the 64-entry tables that pick, for each plan, the frame, advance and
//! solve [`Rope::step`], [`Rope::advance`] and [`Rope::constrain_held`] call.

use super::effects::{self, Effects};
use super::{HeldLengths, Rope};
use crate::end::End;
use crate::metric::Metric;
use crate::real::Real;
use crate::recip::Recip;

/// What a frame runs, as bits: chosen whenever the rope changes (config,
/// lock pattern, points or none), so that a frame makes one dispatch
/// instead of a check per effect and per end. Derived from the rest of
/// the state, so a copy of the rope carries the right one.
#[repr(transparent)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(super) struct Plan(pub(super) u8);

impl Plan {
    /// End A is free.
    pub(super) const A: u8 = 1;
    /// End B is free.
    pub(super) const B: u8 = 2;
    /// The Arc solve (else Rigid).
    pub(super) const ARC: u8 = 4;
    /// There are points between the ends.
    pub(super) const POINTS: u8 = 8;
    /// Gravity is on.
    pub(super) const GRAVITY: u8 = 16;
    /// The full frame: reel, friction, a fraction or spring solve, no
    /// solve, or substeps (the plain frame is Rigid or Arc with gravity
    /// at most).
    pub(super) const FULL: u8 = 32;
    /// Full frame: friction is on.
    pub(super) const FRICTION: u8 = 64;
    /// Full frame: reeling is on.
    pub(super) const REEL: u8 = 128;

    #[inline]
    pub(super) fn of<N>(e: &Effects<N>, a: &End<N>, b: &End<N>, points: bool) -> Self {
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
    pub(super) const fn has(self, bit: u8) -> bool {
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
pub(super) trait PlanBits: Copy {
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
pub(super) struct Fixed<const ARC: bool, const A: bool, const B: bool, const POINTS: bool, const GRAVITY: bool>;

#[cfg(not(feature = "compact"))]
impl<const ARC: bool, const A: bool, const B: bool, const POINTS: bool, const GRAVITY: bool>
    Fixed<ARC, A, B, POINTS, GRAVITY>
{
    pub(super) const BITS: u8 = (ARC as u8 * Plan::ARC)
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
pub(super) struct Bits<P>(pub(super) P);

impl<P: PlanBits> Bits<P> {
    #[inline(always)]
    pub(super) fn has(self, bit: u8) -> bool {
        match P::KNOWN {
            Some(known) => known & bit != 0,
            None => self.0.read() & bit != 0,
        }
    }
    /// Arc (else Rigid).
    #[inline(always)]
    pub(super) fn arc(self) -> bool {
        self.has(Plan::ARC)
    }
    /// End A is free.
    #[inline(always)]
    pub(super) fn a(self) -> bool {
        self.has(Plan::A)
    }
    /// End B is free.
    #[inline(always)]
    pub(super) fn b(self) -> bool {
        self.has(Plan::B)
    }
    /// There are points between the ends.
    #[inline(always)]
    pub(super) fn points(self) -> bool {
        self.has(Plan::POINTS)
    }
    /// Gravity is on.
    #[inline(always)]
    pub(super) fn gravity(self) -> bool {
        self.has(Plan::GRAVITY)
    }
    /// The bits the taut solve reads.
    #[inline(always)]
    pub(super) fn taut(self) -> Bits<P::Taut> {
        Bits(self.0.taut())
    }
}

/// The flags of plan bits `i` in the order of the plain frame's type
/// parameters: `(ARC, A, B, POINTS, GRAVITY)`.
#[cfg(not(feature = "compact"))]
const fn flags(i: usize) -> (bool, bool, bool, bool, bool) {
    (
        i & Plan::ARC as usize != 0,
        i & Plan::A as usize != 0,
        i & Plan::B as usize != 0,
        i & Plan::POINTS as usize != 0,
        i & Plan::GRAVITY as usize != 0,
    )
}

/// A 64-entry plan table, indexed by a plan's bits 0–5, built at compile
/// time: `$full` for every plan with [`Plan::FULL`] set, `$nothing` where
/// both ends are locked and nothing else runs, and `$plain(i)` for the
/// other plans. The one loop behind [`Rope::FRAMES`], [`Rope::ADVANCES`]
/// and [`Rope::CONSTRAINS`] (a macro: a `const fn` cannot take the
/// functions it picks from as arguments).
macro_rules! plan_table {
    ($entry:ty, full: $full:expr, nothing: $nothing:expr, plain: $plain:expr $(,)?) => {{
        let mut t: [$entry; 64] = [$nothing; 64];
        let mut i = 0;
        while i < 64 {
            t[i] = if i & Plan::FULL as usize != 0 {
                $full
            } else if i & (Plan::A | Plan::B) as usize == 0 {
                $nothing
            } else {
                $plain(i)
            };
            i += 1;
        }
        t
    }};
}

impl<N: Real, M: Metric, R: Recip, const CAP: usize> Rope<N, M, R, CAP> {
    /// The frame each plan runs (see [`Rope::step`]): the full frame, or
    /// nothing when both ends are locked, or the plan's plain frame.
    pub(super) const FRAMES: [fn(&mut Self); 64] =
        plan_table!(fn(&mut Self), full: Self::step_full, nothing: Self::frame_nothing, plain: Self::plain_frame_of);

    /// Each plan's [`advance`](Self::advance), indexed as [`Rope::FRAMES`].
    pub(super) const ADVANCES: [fn(&mut Self); 64] = plan_table!(
        fn(&mut Self),
        full: Self::advance_full_dispatch,
        nothing: Self::frame_nothing,
        plain: Self::advance_of,
    );

    /// Each plan's [`constrain_held`](Self::constrain_held), indexed as
    /// [`Rope::FRAMES`].
    pub(super) const CONSTRAINS: [fn(&mut Self, &mut HeldLengths<N>); 64] = plan_table!(
        fn(&mut Self, &mut HeldLengths<N>),
        full: Self::constrain_full_held,
        nothing: Self::constrain_nothing,
        plain: Self::constrain_of,
    );

    /// The plain frame of plan `i` (at least one end free): a copy of its
    /// own, its type parameters the plan's [`flags`].
    #[cfg(not(feature = "compact"))]
    const fn plain_frame_of(i: usize) -> fn(&mut Self) {
        match flags(i) {
            (false, true, false, false, false) => Self::plain::<false, true, false, false, false>,
            (false, false, true, false, false) => Self::plain::<false, false, true, false, false>,
            (false, true, true, false, false) => Self::plain::<false, true, true, false, false>,
            (true, true, false, false, false) => Self::plain::<true, true, false, false, false>,
            (true, false, true, false, false) => Self::plain::<true, false, true, false, false>,
            (true, true, true, false, false) => Self::plain::<true, true, true, false, false>,
            (false, true, false, true, false) => Self::plain::<false, true, false, true, false>,
            (false, false, true, true, false) => Self::plain::<false, false, true, true, false>,
            (false, true, true, true, false) => Self::plain::<false, true, true, true, false>,
            (true, true, false, true, false) => Self::plain::<true, true, false, true, false>,
            (true, false, true, true, false) => Self::plain::<true, false, true, true, false>,
            (true, true, true, true, false) => Self::plain::<true, true, true, true, false>,
            (false, true, false, false, true) => Self::plain::<false, true, false, false, true>,
            (false, false, true, false, true) => Self::plain::<false, false, true, false, true>,
            (false, true, true, false, true) => Self::plain::<false, true, true, false, true>,
            (true, true, false, false, true) => Self::plain::<true, true, false, false, true>,
            (true, false, true, false, true) => Self::plain::<true, false, true, false, true>,
            (true, true, true, false, true) => Self::plain::<true, true, true, false, true>,
            (false, true, false, true, true) => Self::plain::<false, true, false, true, true>,
            (false, false, true, true, true) => Self::plain::<false, false, true, true, true>,
            (false, true, true, true, true) => Self::plain::<false, true, true, true, true>,
            (true, true, false, true, true) => Self::plain::<true, true, false, true, true>,
            (true, false, true, true, true) => Self::plain::<true, false, true, true, true>,
            (true, true, true, true, true) => Self::plain::<true, true, true, true, true>,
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

    /// The advance of plain plan `i` (at least one end free): a copy of its
    /// own, its type parameters the plan's `(A, B, GRAVITY)` [`flags`].
    #[cfg(not(feature = "compact"))]
    const fn advance_of(i: usize) -> fn(&mut Self) {
        let (_, a, b, _, gravity) = flags(i);
        match (a, b, gravity) {
            (true, false, false) => Self::advance_plain::<true, false, false>,
            (false, true, false) => Self::advance_plain::<false, true, false>,
            (true, true, false) => Self::advance_plain::<true, true, false>,
            (true, false, true) => Self::advance_plain::<true, false, true>,
            (false, true, true) => Self::advance_plain::<false, true, true>,
            _ => Self::advance_plain::<true, true, true>,
        }
    }

    /// The advance of plain plan `i`, `compact` build: one copy for every
    /// plan ([`Rope::verlet_any`]).
    #[cfg(feature = "compact")]
    const fn advance_of(_: usize) -> fn(&mut Self) {
        Self::verlet_any
    }

    /// The solve of plain plan `i` (at least one end free): a copy of its
    /// own, its type parameters the plan's `(ARC, A, B, POINTS)` [`flags`].
    #[cfg(not(feature = "compact"))]
    const fn constrain_of(i: usize) -> fn(&mut Self, &mut HeldLengths<N>) {
        let (arc, a, b, points, _) = flags(i);
        match (arc, a, b, points) {
            (false, true, false, false) => Self::constrain_plain::<false, true, false, false>,
            (false, false, true, false) => Self::constrain_plain::<false, false, true, false>,
            (false, true, true, false) => Self::constrain_plain::<false, true, true, false>,
            (true, true, false, false) => Self::constrain_plain::<true, true, false, false>,
            (true, false, true, false) => Self::constrain_plain::<true, false, true, false>,
            (true, true, true, false) => Self::constrain_plain::<true, true, true, false>,
            (false, true, false, true) => Self::constrain_plain::<false, true, false, true>,
            (false, false, true, true) => Self::constrain_plain::<false, false, true, true>,
            (false, true, true, true) => Self::constrain_plain::<false, true, true, true>,
            (true, true, false, true) => Self::constrain_plain::<true, true, false, true>,
            (true, false, true, true) => Self::constrain_plain::<true, false, true, true>,
            _ => Self::constrain_plain::<true, true, true, true>,
        }
    }

    /// The solve of plain plan `i`, `compact` build: one copy for every
    /// plan ([`Rope::constrain_any`]).
    #[cfg(feature = "compact")]
    const fn constrain_of(_: usize) -> fn(&mut Self, &mut HeldLengths<N>) {
        Self::constrain_any
    }

    /// The full plans' [`constrain_held`](Self::constrain_held) (they
    /// measure every segment).
    fn constrain_full_held(&mut self, _: &mut HeldLengths<N>) {
        self.constrain_full_dispatch();
    }

    /// Nothing to solve: both ends locked.
    fn constrain_nothing(&mut self, _: &mut HeldLengths<N>) {}
}
