//! The full frame: every config the plain frame does not cover (reeling,
//! friction, the fraction and spring solves, no solve, substeps), and the
//! solve of a path too long for 16.16, at an eighth of its size.

use super::Rope;
use super::config::{POS_LIMIT, SUBSTEPS_LOG2_MAX};
use super::effects;
use super::plan::Plan;
use crate::fx::Fx;
use crate::metric::Metric;
use crate::ops::NoOps;
use crate::real::Real;
use crate::recip::Recip;
use crate::vec2::Vec2;

/// A path that measures 32768 px or more (beyond 16.16) is solved with
/// its lengths shifted right by this: at an eighth of their size.
const LONG_SHIFT: u32 = 3;

/// The measured state of the end segments, before anything moves.
struct Seg<N: Real> {
    /// `neighbour − end`.
    d: Vec2<N>,
    len: N,
    inv: Option<N::Inv>,
}

impl<N: Real, M: Metric, R: Recip, const CAP: usize> Rope<N, M, R, CAP> {
    /// The full frame, for every config the plain one does not cover.
    #[inline(never)]
    pub(super) fn step_full(&mut self) {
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
    pub(super) fn advance_full_dispatch(&mut self) {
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
    pub(super) fn advance_full_compact(&mut self) {
        match self.plan.has(Plan::FRICTION) {
            false => self.advance_full::<false, true>(),
            true => self.advance_full::<true, true>(),
        }
    }

    /// The full positional solve, one copy per solve kind that carries a
    /// number (a fraction) or not.
    #[inline(never)]
    pub(super) fn constrain_full_dispatch(&mut self) {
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
    pub(super) fn constrain_full_compact(&mut self) {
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
    /// start-of-frame direction. Shared by the full solve and the long-path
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
            return self.solve_long(fraction);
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
    fn measure_long(&self) -> (Seg<N>, Option<Seg<N>>, N) {
        let mut ops = NoOps;
        let eighth = |d: Vec2<N>| Vec2::new(d.x.shr(LONG_SHIFT), d.y.shr(LONG_SHIFT));
        match (self.points.front(), self.points.back()) {
            (Some(p0), Some(pn)) => {
                let da = p0 - self.a.pos;
                let db = pn - self.b.pos;
                let (la, ia) = M::measure(eighth(da), &mut ops);
                let (lb, ib) = M::measure(eighth(db), &mut ops);
                let total = la + self.interior.shr(LONG_SHIFT) + lb;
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
    pub(super) fn solve_long(&mut self, fraction: Option<N>) {
        if self.a.locked && self.b.locked {
            return;
        }
        let arc = self.effects.solve == effects::SOLVE_ARC;
        let (sa, sb, total) = self.measure_long();
        // excess/8 = len/8 − L/8; a rope never pushes
        let excess = total - self.length.shr(LONG_SHIFT);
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
            // and tension at an eighth of their size (see `solve_long`);
            // `T/|d|` is the same at any scale. `len_prev` holds at most
            // 32768 px: after a frame that long the rate is not known, and
            // the damping term is left out until the rope is back in range
            let (qa, qb, qt) = self.measure_long();
            rate = if self.len_prev >= N::from_fx(Fx::MAX) { N::ZERO } else { qt - self.len_prev.shr(LONG_SHIFT) };
            excess = qt - self.length.shr(LONG_SHIFT);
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
