//! The plain frame, the hot path: Verlet with gravity at most, then the
//! Rigid or Arc solve, one copy per plan (or one for all with the
//! `compact` feature), and the cache of locked ends' segment lengths it
//! can read ([`HeldLengths`]).

use super::Rope;
use super::config::{POS_LIMIT, Side};
#[cfg(not(feature = "compact"))]
use super::plan::Fixed;
use super::plan::{Bits, PlanBits};
use crate::end::End;
use crate::fx::Fx;
use crate::metric::Metric;
use crate::ops::NoOps;
use crate::real::Real;
use crate::recip::Recip;
use crate::vec2::Vec2;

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
    #[inline(always)]
    fn get<M: Metric>(&mut self, side: Side, pivot: Vec2<N>, end: Vec2<N>) -> Option<(N, Option<N::Inv>)> {
        let len = match self.ends[side as usize] {
            Some((e, p, len)) if e == end && p == pivot => len,
            _ => self.measure::<M>(side, pivot, end),
        };
        len.map(|l| (l, None))
    }

    /// [`HeldLengths::get`] on a miss: measures and remembers (a frame
    /// after an end or its neighbour moved: out of line).
    #[inline(never)]
    fn measure<M: Metric>(&mut self, side: Side, pivot: Vec2<N>, end: Vec2<N>) -> Option<N> {
        // both points are in the domain: the difference is exact
        let d = Vec2::new(pivot.x.exact_sub(end.x), pivot.y.exact_sub(end.y));
        let len = M::measure_fit_below(d, &mut NoOps).map(|(l, _)| l);
        self.ends[side as usize] = Some((end, pivot, len));
        len
    }
}

impl HeldLengths<Fx> {
    /// How many words [`HeldLengths::to_words`] gives.
    pub const WORDS: usize = 6;

    /// The cache as plain words, for a caller that keeps it outside the
    /// rope (the C ABI's `UmiropeWrapCache`): per end, the end and its
    /// neighbour (`x` in the low half of a word, `y` in the high), then
    /// the measure in the low half of a third word with bit 32 set if
    /// there is one and bit 33 if the entry is there.
    /// [`HeldLengths::from_words`] gives it back. An entry is a promise of
    /// what the metric measures between its two points: words that are
    /// not this metric's make one the rope need not keep, so a caller
    /// checks them before it trusts them.
    #[must_use]
    #[inline]
    pub fn to_words(&self) -> [u64; Self::WORDS] {
        let pack =
            |v: Vec2<Fx>| u64::from(v.x.to_bits().cast_unsigned()) | (u64::from(v.y.to_bits().cast_unsigned()) << 32);
        let end = |e: Option<HeldLength<Fx>>| match e {
            None => [0; 3],
            Some((at, pivot, len)) => {
                let len = len.map_or(0, |l| u64::from(l.to_bits().cast_unsigned()) | 1 << 32);
                [pack(at), pack(pivot), len | 1 << 33]
            }
        };
        let ([a0, a1, a2], [b0, b1, b2]) = (end(self.ends[0]), end(self.ends[1]));
        [a0, a1, a2, b0, b1, b2]
    }

    /// The cache [`HeldLengths::to_words`] made `w` from (any words are
    /// one; its doc on what it then promises).
    #[must_use]
    #[inline]
    pub fn from_words(w: [u64; Self::WORDS]) -> Self {
        let low = |x: u64| Fx::from_bits((x as u32).cast_signed());
        let unpack = |x: u64| Vec2::new(low(x), low(x >> 32));
        let end = |at: u64, pivot: u64, len: u64| {
            let measure = if len & 1 << 32 != 0 { Some(low(len)) } else { None };
            (len & 1 << 33 != 0).then(|| (unpack(at), unpack(pivot), measure))
        };
        let [a0, a1, a2, b0, b1, b2] = w;
        Self { ends: [end(a0, a1, a2), end(b0, b1, b2)] }
    }
}

impl<N: Real, M: Metric, R: Recip, const CAP: usize> Rope<N, M, R, CAP> {
    /// The plain plans' [`advance`](Self::advance): Verlet, gravity at most.
    #[cfg(not(feature = "compact"))]
    #[inline(never)]
    pub(super) fn advance_plain<const A: bool, const B: bool, const GRAVITY: bool>(&mut self) {
        self.verlet(Bits(Fixed::<false, A, B, false, GRAVITY>));
    }

    /// The plain plans' [`constrain_held`](Self::constrain_held): the
    /// Rigid or Arc solve.
    #[cfg(not(feature = "compact"))]
    #[inline(never)]
    pub(super) fn constrain_plain<const ARC: bool, const A: bool, const B: bool, const POINTS: bool>(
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
    pub(super) fn constrain_any(&mut self, held: &mut HeldLengths<N>) {
        let p = Bits(self.plan);
        if let Some((pa, pb)) = self.solve_at(p, self.a.pos, self.b.pos, Some(held)) {
            self.store(p, pa, pb);
        }
    }

    /// [`Rope::advance`]'s Verlet step for a plain plan, `compact` build:
    /// one copy that reads the plan's bits.
    #[cfg(any(test, feature = "compact"))]
    #[inline(never)]
    pub(super) fn verlet_any(&mut self) {
        self.verlet(Bits(self.plan));
    }

    /// [`Rope::constrain`]'s solve for a plain plan in one copy that reads
    /// the plan's bits (nothing when both ends are locked): the `compact`
    /// build's [`Rope::constrain_any`] with no cache, for the unit test that
    /// holds it to the default build's copies.
    #[cfg(all(test, not(feature = "compact")))]
    #[inline(never)]
    pub(super) fn solve_any(&mut self) {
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
    pub(super) fn plain<const ARC: bool, const A: bool, const B: bool, const POINTS: bool, const GRAVITY: bool>(
        &mut self,
    ) {
        self.plain_frame(Bits(Fixed::<ARC, A, B, POINTS, GRAVITY>));
    }

    /// `Rope::plain` for every plan in one copy, which reads the plan's
    /// bits (the `compact` build's plain frame).
    #[cfg(any(test, feature = "compact"))]
    #[inline(never)]
    pub(super) fn plain_any(&mut self) {
        self.plain_frame(Bits(self.plan));
    }

    /// The plain frame of the plan `p` (its bits as the rope's own).
    #[inline(always)]
    pub(super) fn plain_frame<P: PlanBits>(&mut self, p: Bits<P>) {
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
    pub(super) fn plain_clamped<P: PlanBits>(&mut self, p: Bits<P>) {
        self.verlet(p);
        self.plain_solve(p);
    }

    /// The plain frame's solve, after its Verlet step.
    #[inline(always)]
    pub(super) fn plain_solve<P: PlanBits>(&mut self, p: Bits<P>) {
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
    pub(super) fn solve_taut<P: PlanBits, const NEAR: bool>(&mut self, p: Bits<P>, d: Vec2<N>, shift: u32) {
        if let Some((pa, pb)) = self.solve_one_at::<P, NEAR>(p, self.a.pos, self.b.pos, d, shift) {
            self.store(p, pa, pb);
        }
    }

    /// Stores the free ends' positions.
    #[inline(always)]
    pub(super) fn store<P: PlanBits>(&mut self, p: Bits<P>, pa: Vec2<N>, pb: Vec2<N>) {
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
    pub(super) fn verlet<P: PlanBits>(&mut self, p: Bits<P>) {
        let (pa, pb) = self.verlet_at(p);
        self.store(p, pa, pb);
    }

    /// The free ends' Verlet positions where each stays in the domain
    /// unclamped (`Real::extrapolate_within`), nothing stored; `None`
    /// where one would be clamped. A locked end's position is returned as
    /// it is.
    #[inline(always)]
    pub(super) fn verlet_within<P: PlanBits>(&self, p: Bits<P>) -> Option<(Vec2<N>, Vec2<N>)> {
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
    pub(super) fn verlet_at<P: PlanBits>(&mut self, p: Bits<P>) -> (Vec2<N>, Vec2<N>) {
        let (lo, hi) = (N::from_fx(-POS_LIMIT), N::from_fx(POS_LIMIT));
        let g = if p.gravity() { self.effects.gravity } else { Vec2::ZERO };
        let pa = if p.a() { verlet_end(&mut self.a, g, lo, hi) } else { self.a.pos };
        let pb = if p.b() { verlet_end(&mut self.b, g, lo, hi) } else { self.b.pos };
        (pa, pb)
    }

    /// The Rigid or Arc solve (the plain frame), for free ends `A`, `B`.
    #[inline(always)]
    pub(super) fn solve<P: PlanBits>(&mut self, p: Bits<P>) {
        if let Some((pa, pb)) = self.solve_at(p, self.a.pos, self.b.pos, None) {
            self.store(p, pa, pb);
        }
    }

    /// The Rigid or Arc solve (the plain frame), for free ends `A`, `B` at
    /// `pa`, `pb` (their stored positions are not read): the positions it
    /// leaves them at, not stored (a locked end's as it was given), or
    /// `None` when nothing moved (the rope is slack) or the long-path solve
    /// took over and stored them itself. A locked end's segment length is
    /// read from `held` if given ([`Rope::constrain_held`]).
    #[inline(always)]
    pub(super) fn solve_at<P: PlanBits>(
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
    /// had from `Real::near_shift` ([`Metric::measure_fit_below_shift`]);
    /// otherwise it is not used.
    pub(super) fn solve_one_at<P: PlanBits, const NEAR: bool>(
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

    /// The long-path solve from the plain one: the positions stored, then
    /// solved and stored by [`Rope::solve_long`] (`None`: nothing is left
    /// to store).
    #[inline(always)]
    pub(super) fn wide_at<P: PlanBits>(&mut self, p: Bits<P>, pa: Vec2<N>, pb: Vec2<N>) -> Option<(Vec2<N>, Vec2<N>)> {
        self.store(p, pa, pb);
        self.solve_long(None);
        None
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rope::Config;
    use crate::{FxRope, fx};

    #[test]
    fn held_lengths_round_trip_through_their_words() {
        let hand = End::locked(Vec2::from_ints(-3, 7));
        let lure = End::free(Vec2::from_ints(60, 90));
        let mut rope = FxRope::<4>::new(hand, lure, fx!(100), Config::rigid()).unwrap();
        rope.push_front(Vec2::from_ints(10, 40)).unwrap();
        let mut held = HeldLengths::default();
        assert_eq!(HeldLengths::from_words(held.to_words()), held, "empty");
        rope.advance();
        rope.constrain_held(&mut held);
        assert_ne!(held, HeldLengths::default(), "the hand's segment is measured");
        assert_eq!(HeldLengths::from_words(held.to_words()), held);
        let far = HeldLengths { ends: [None, Some((Vec2::from_ints(-16000, 5), Vec2::from_ints(16000, -5), None))] };
        assert_eq!(HeldLengths::from_words(far.to_words()), far, "an entry with no measure");
    }
}
