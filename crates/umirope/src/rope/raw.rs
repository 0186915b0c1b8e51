//! `raw`: a rope as bytes — its stated layout, and which bytes are a rope.
//!
//! For code that keeps ropes in memory it does not type (a C ABI, a save
//! file, a network snapshot). A [`Rope`] is `#[repr(C)]` with its fields in
//! this order, and so are the types inside it ([`End`], [`Points`],
//! [`Vec2`], the effects), so its layout is fixed by the source, not by the
//! compiler. For `Rope<Fx, M, R, CAP>` (any `M` and `R`: they are types
//! only, and the layout is the same for every variant):
//!
//! | bytes (`CAP` = 16) | field |
//! |---|---|
//! | 0–19 | end A: `pos.x`, `pos.y`, `prev.x`, `prev.y` (`i32` raw 16.16), `locked` (`bool`), 3 padding bytes |
//! | 20–39 | end B, the same |
//! | 40–167 | the point ring's `CAP` slots: `x`, `y` (`i32`) each, unused slots zero |
//! | 168–171 | the ring's head and length (`u16` each) |
//! | 172–183 | `interior` (the cached length between the first and last point), `length` (the set length `L`), `len_prev` (the spring's last length): `i32` |
//! | 184–215 | the effects' numbers: gravity x, y, friction, the solve's two (fraction or stiffness, damping), the reel's rate, min, max: `i32`, zero where an effect is off |
//! | 216–219 | the effects' tags: on bits (gravity 1, friction 2, reel 4), the solve (0 off, 1 rigid, 2 arc, 3 fraction, 4 spring), log2 of the substeps (0 off), a zero byte |
//! | 220 | the plan (derived: what a frame runs) |
//! | 221–223 | zero |
//!
//! [`Rope::LAYOUT`] gives the offsets in code, and `8·CAP + 96` is the
//! size (checked at compile time for `CAP` = 16 below).
//!
//! # Which bytes are a rope
//!
//! Every byte is an integer except the two `locked` bytes (a `bool`: 0 or
//! 1, anything else is not a value of the type at all, so check them as
//! bytes before reading the rest as a rope) and the 3 padding bytes after
//! each, which may hold anything. Read as a rope, any other bytes give a
//! value the core's safe code steps without undefined behaviour;
//! [`Rope::is_sound`] says whether it is a rope the core's own
//! constructors and mutators could have made — every position in the
//! domain, every index and count in range, every tag one the core writes,
//! every effect's number in the range [`Rope::set_config`] takes (zero
//! where it is off), the plan the one the rest derives — and so one whose
//! stepping is bounded and overflows nothing. Its cost is a few tens of
//! instructions, all compares.
//!
//! Not checked: that the cached interior length is the sum of the interior
//! segments (re-measuring it would cost a square root a point). It is
//! range-checked, `[0, 32767]` px (0 with fewer than two points), and a
//! wrong one is a rope with a different hidden length, which the core
//! steps like any other. Nor that the whole rope measures at most
//! 32767 px: the core itself reaches longer ones (ends flung apart), and
//! the spring's last length is any number.
//!
//! Equal states are equal bytes when the ring starts at slot 0
//! ([`Points::is_compact`]; `push_front` moves the start) and the padding
//! after each `locked` byte is zeroed; a byte store of the rope can arrange
//! both.

use core::mem::{offset_of, size_of};

use super::effects::{self, FRICTION, GRAVITY, REEL};
use super::{GRAVITY_LIMIT, LENGTH_MAX, POS_LIMIT, Plan, REEL_RATE_LIMIT, Rope, SUBSTEPS_LOG2_MAX};
use crate::end::End;
use crate::fx::Fx;
use crate::metric::Metric;
use crate::points::Points;
use crate::real::Real;
use crate::recip::Recip;
use crate::vec2::Vec2;

/// Where a rope's fields are, bytes from its start ([`Rope::LAYOUT`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub struct Layout {
    /// End A.
    pub a: usize,
    /// End B.
    pub b: usize,
    /// The point ring's first slot.
    pub points: usize,
    /// The ring's head index (`u16`).
    pub ring_head: usize,
    /// The ring's length (`u16`).
    pub ring_len: usize,
    /// The cached interior length.
    pub interior: usize,
    /// The set length.
    pub length: usize,
    /// The spring's last length.
    pub len_prev: usize,
    /// The effects (numbers, then tags).
    pub effects: usize,
    /// Log2 of the substeps (`u8`, 0 off), among the effects' tags.
    pub substeps_log2: usize,
    /// The plan byte, then three zero bytes.
    pub plan: usize,
    /// The rope's size.
    pub size: usize,
}

impl<N, M, R, const CAP: usize> Rope<N, M, R, CAP> {
    /// The rope's layout (see the [module doc](self)).
    pub const LAYOUT: Layout = Layout {
        a: offset_of!(Self, a),
        b: offset_of!(Self, b),
        points: offset_of!(Self, points),
        ring_head: offset_of!(Self, points) + Points::<Vec2<N>, CAP>::HEAD_AT,
        ring_len: offset_of!(Self, points) + Points::<Vec2<N>, CAP>::LEN_AT,
        interior: offset_of!(Self, interior),
        length: offset_of!(Self, length),
        len_prev: offset_of!(Self, len_prev),
        effects: offset_of!(Self, effects),
        substeps_log2: offset_of!(Self, effects) + offset_of!(effects::Effects<N>, substeps_log2),
        plan: offset_of!(Self, plan),
        size: size_of::<Self>(),
    };
}

// The table of the module doc, for the 16.16 rope of 16 points.
const _: () = {
    type R16 = Rope<Fx, crate::Magnitude, crate::Lut<256, 1>, 16>;
    let l = R16::LAYOUT;
    assert!(size_of::<End<Fx>>() == 20 && offset_of!(End<Fx>, locked) == 16);
    assert!(l.a == 0 && l.b == 20 && l.points == 40 && l.ring_head == 168 && l.ring_len == 170);
    assert!(l.interior == 172 && l.length == 176 && l.len_prev == 180 && l.effects == 184);
    assert!(l.substeps_log2 == 218);
    assert!(size_of::<effects::Effects<Fx>>() == 36 && l.plan == 220 && l.size == 224);
    assert!(l.size == 8 * 16 + 96 && core::mem::align_of::<R16>() == 4);
};

impl<N: Real, M: Metric, R: Recip, const CAP: usize> Rope<N, M, R, CAP> {
    /// `true` if the rope is one the core's constructors and mutators
    /// could have made (for a rope read from bytes: see the
    /// [module doc](self) for what is checked and what is not). Every rope
    /// the API hands out is sound.
    #[must_use]
    #[inline(always)]
    pub fn is_sound(&self) -> bool {
        // Written for the machine code: a sound rope runs straight
        // through, each check a compare and a branch not taken (the ends'
        // eight coordinates together, as one vector compare where the
        // target has one); a damaged one leaves at its first fault.
        let within = |v: N, lo: N, hi: N| (lo <= v) & (v <= hi);
        let lim = N::from_fx(POS_LIMIT);
        let dom = |p: Vec2<N>| within(p.x, -lim, lim) & within(p.y, -lim, lim);
        let (zero, one, eps, max) = (N::ZERO, N::ONE, N::from_fx(Fx::EPSILON), N::from_fx(LENGTH_MAX));
        if !(dom(self.a.pos) & dom(self.a.prev) & dom(self.b.pos) & dom(self.b.prev)) {
            return false;
        }
        if !within(self.length, eps, max) | !within(self.interior, zero, max) {
            return false;
        }
        if (self.points.len() < 2) & (self.interior != zero) {
            return false;
        }
        let e = &self.effects;
        let kind = e.solve;
        if (e.on & !(GRAVITY | FRICTION | REEL) != 0)
            | (kind > effects::SOLVE_SPRING)
            | (e.substeps_log2 > SUBSTEPS_LOG2_MAX)
            | (e.zero != 0)
            | (self.zero != [0; 3])
        {
            return false;
        }
        if self.plan != Plan::of(e, &self.a, &self.b, !self.points.is_empty()) {
            return false;
        }
        // with reeling on, the set length lies in the reel's limits (what
        // `new`, `set_length` and `set_config` keep)
        if (e.on & REEL != 0) & !within(self.length, e.reel[1], e.reel[2]) {
            return false;
        }
        // Each effect's numbers in the ranges `set_config` takes, and zero
        // where the effect is off.
        let g = N::from_fx(GRAVITY_LIMIT);
        if e.on & GRAVITY != 0 {
            if !(within(e.gravity.x, -g, g) & within(e.gravity.y, -g, g)) {
                return false;
            }
        } else if (e.gravity.x != zero) | (e.gravity.y != zero) {
            return false;
        }
        if e.on & FRICTION != 0 {
            if !within(e.friction, zero, one) {
                return false;
            }
        } else if e.friction != zero {
            return false;
        }
        let [rate, min, top] = e.reel;
        if e.on & REEL != 0 {
            let rl = N::from_fx(REEL_RATE_LIMIT);
            if !(within(rate, -rl, rl) & within(min, eps, max) & within(top, min, max)) {
                return false;
            }
        } else if (rate != zero) | (min != zero) | (top != zero) {
            return false;
        }
        let (p, q) = (e.solve_p, e.solve_q);
        let solve = match kind {
            effects::SOLVE_FRACTION => within(p, eps, one) & (q == zero),
            effects::SOLVE_SPRING => within(p, eps, one) & within(q, zero, one),
            _ => (p == zero) & (q == zero),
        };
        solve && self.points.is_sound(dom)
    }
}

impl<N: Real, M, R, const CAP: usize> Rope<N, M, R, CAP> {
    /// Rotates the point ring to start at slot 0 ([`Points::compact`]):
    /// the same rope (the same points, lengths and everything else), laid
    /// out as if every point had been pushed on the back, so that equal
    /// states are equal bytes.
    pub fn compact_points(&mut self) {
        self.points.compact();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rope::{Config, Reel, Solve};
    use crate::{FxRope, fx};

    fn base() -> FxRope<16> {
        let a = End::locked(Vec2::new(fx!(0), fx!(0)));
        let b = End::free(Vec2::new(fx!(30), fx!(40)));
        FxRope::<16>::new(a, b, fx!(50), Config::rigid()).unwrap()
    }

    /// The config ranges of `is_sound` are `set_config`'s, one rule: a
    /// rope whose effects hold a config is sound exactly when the rope
    /// takes that config.
    #[test]
    fn sound_effects_are_the_configs_set_config_takes() {
        let f = Fx::from_bits;
        let (one, g, rl, lm) =
            (Fx::ONE.to_bits(), GRAVITY_LIMIT.to_bits(), REEL_RATE_LIMIT.to_bits(), LENGTH_MAX.to_bits());
        let (mut cfgs, mut n) = ([Config::default(); 128], 0);
        let mut push = |c: Config<Fx>| {
            cfgs[n] = c;
            n += 1;
        };
        for x in [-g - 1, -g, 0, g, g + 1] {
            push(Config::default().with_gravity(Vec2::new(f(x), f(0))));
            push(Config::default().with_gravity(Vec2::new(f(0), f(x))));
        }
        for x in [-1, 0, 1, one, one + 1] {
            push(Config::default().with_friction(f(x)));
            push(Config::default().with_solve(Solve::Fraction(f(x))));
            for k in [0, 1, one, one + 1] {
                push(Config::default().with_solve(Solve::Spring { stiffness: f(k), damping: f(x) }));
            }
        }
        push(Config::rigid());
        push(Config::default().with_solve(Solve::Arc));
        for rate in [-rl - 1, -rl, 0, rl, rl + 1] {
            for (min, max) in [(0, 1), (1, 1), (1, lm), (2, 1), (lm, lm), (1, lm + 1), (-1, 5)] {
                push(Config::default().with_reel(Reel { rate: f(rate), min: f(min), max: f(max) }));
            }
        }
        for k in 0..=6 {
            push(Config::default().with_substeps_log2(k));
        }
        let cfgs = &cfgs[..n];
        let mut both = 0;
        for c in cfgs {
            let takes = base().set_config(*c).is_ok();
            if effects::Effects::of(c).config() != *c {
                // `substeps_log2: Some(0)` has no stored form (0 is off),
                // and the core refuses it
                assert!(!takes, "{c:?}");
                continue;
            }
            let mut r = base();
            r.effects = effects::Effects::of(c);
            r.replan();
            assert_eq!(r.is_sound(), takes, "{c:?}");
            both += usize::from(takes);
        }
        assert!(both > 20 && both < cfgs.len(), "{both} of {} taken", cfgs.len());
    }

    /// Any bytes step in bounded time: a substep count past the limit
    /// (which no constructor or mutator makes, and `is_sound` refuses)
    /// runs as the limit, not as `2²⁵⁵` substeps.
    #[test]
    fn a_substep_count_past_the_limit_runs_as_the_limit() {
        let mut r = base();
        r.set_config(Config::default().with_gravity(Vec2::new(fx!(0), fx!(0.25))).with_substeps_log2(4)).unwrap();
        let mut past = r;
        past.effects.substeps_log2 = 255;
        assert!(!past.is_sound());
        for _ in 0..20 {
            r.step();
            past.step();
            assert_eq!((past.a, past.b), (r.a, r.b));
        }
    }

    #[test]
    fn ropes_the_api_makes_are_sound_and_damaged_ones_are_not() {
        let mut r = base();
        assert!(r.is_sound());
        r.push_front(Vec2::new(fx!(10), fx!(0))).unwrap();
        r.push_back(Vec2::new(fx!(20), fx!(0))).unwrap();
        assert!(r.is_sound() && !r.points().is_compact());
        let mut c = r;
        c.compact_points();
        assert!(c.is_sound() && c.points().is_compact());
        assert!(c.points().iter().eq(r.points().iter()) && c.measured_length() == r.measured_length());
        for _ in 0..10 {
            r.step();
        }
        assert!(r.is_sound());
        let damaged: [fn(&mut FxRope<16>); 6] = [
            |r| r.a.prev.x = Fx::from_bits(i32::MIN),
            |r| r.length = Fx::ZERO,
            |r| r.interior = fx!(-1),
            |r| r.plan = Plan(r.plan.0 ^ Plan::ARC),
            |r| r.effects.substeps_log2 = 5,
            |r| r.zero[1] = 1,
        ];
        for (k, d) in damaged.iter().enumerate() {
            let mut x = r;
            d(&mut x);
            assert!(!x.is_sound(), "damage {k}");
        }
    }
}
