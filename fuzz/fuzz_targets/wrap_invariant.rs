//! Random scenery and random end motion on a wrapping 16.16 rope: after
//! every frame no rope segment crosses the inside of any shape (exactly,
//! [`Scenery::intersects_segment_exact`]), the wrap state is in lock-step
//! with the points, every wrap point sits on its corner, and the cached
//! interior length is exact. Nothing panics.
//!
//! The end motion is a free end under gravity with end collision, kicked by
//! random impulses, or a locked hand carried to random places along paths
//! that do not pass through scenery (a carried end is not collided: a path
//! through a solid would be an invalid input, not a wrap failure).
#![no_main]

use arbitrary::Arbitrary;
use libfuzzer_sys::fuzz_target;
use umirope::{Config, End, Fx, FxRope, Magnitude, Metric, NoOps, Side, Solve, Vec2};
use umirope_wrap::{EndCollision, Event, Scenery, Shape, WrapRope};

#[derive(Arbitrary, Debug, Clone, Copy)]
enum ShapeIn {
    Box(u8, u8, u8, u8),
    Tri(u8, u8, u8, u8, u8, u8),
    Wall(u8, u8, u8, u8, Option<(u8, u8)>),
}

#[derive(Arbitrary, Debug, Clone, Copy)]
enum Motion {
    /// Let the free end swing.
    Swing,
    /// Add this velocity (1/16 px/frame) to the free end.
    Kick(i8, i8),
    /// Carry the hand (end B, locked) by this much (1/4 px).
    Carry(i8, i8),
}

#[derive(Arbitrary, Debug)]
struct Input {
    shapes: Vec<ShapeIn>,
    hook: (u8, u8),
    bob: (u8, u8),
    /// Sub-pixel offsets of the ends (raw 16.16 fraction bits).
    frac: (u16, u16),
    stop: bool,
    bouncy: bool,
    hand: bool,
    motion: Vec<Motion>,
}

fn p(x: u8, y: u8) -> Vec2<Fx> {
    // a 256 × 256 px world, shapes on whole px
    Vec2::from_ints(i32::from(x), i32::from(y))
}

fn shape(s: ShapeIn) -> Shape {
    match s {
        ShapeIn::Box(x, y, w, h) => {
            let (x0, y0) = (i32::from(x), i32::from(y));
            Shape::rect(x0, y0, x0 + 1 + i32::from(w % 64), y0 + 1 + i32::from(h % 64))
        }
        ShapeIn::Tri(a, b, c, d, e, f) => Shape::Convex(vec![p(a, b), p(c, d), p(e, f)]),
        ShapeIn::Wall(a, b, c, d, more) => {
            let mut v = vec![p(a, b), p(c, d)];
            if let Some((e, f)) = more {
                v.push(p(e, f));
            }
            Shape::Polyline { points: v, closed: false }
        }
    }
}

type Rope = WrapRope<Magnitude, umirope::Lut<256, 1>, 32>;

fn check(scenery: &Scenery, r: &Rope) {
    let rope = r.rope();
    assert_eq!(r.wraps().len(), rope.points().len(), "lock-step");
    for (w, q) in r.wraps().iter().zip(rope.points().iter()) {
        if let Some(c) = scenery.corner(w.corner) {
            assert_eq!(c.pos, q, "a wrap point off its corner");
        }
    }
    let pts: Vec<_> = rope.points().iter().collect();
    let sum = pts.windows(2).fold(Fx::ZERO, |s, w| s + Magnitude::length(w[1] - w[0], &mut NoOps));
    assert_eq!(sum, rope.interior_length(), "cached interior length");
    let mut line = vec![rope.a().pos];
    line.extend(pts.iter().copied());
    line.push(rope.b().pos);
    for w in line.windows(2) {
        assert!(
            !scenery.intersects_segment_exact(w[0], w[1]),
            "segment {:?} → {:?} crosses the scenery: {line:?}",
            w[0],
            w[1]
        );
    }
}

fuzz_target!(|input: Input| {
    let shapes: Vec<Shape> = input.shapes.iter().take(8).map(|&s| shape(s)).collect();
    let Ok(scenery) = Scenery::new(shapes) else { return };
    let hook = p(input.hook.0, input.hook.1);
    let off = Vec2::new(Fx::from_bits(i32::from(input.frac.0)), Fx::from_bits(i32::from(input.frac.1)));
    let bob = p(input.bob.0, input.bob.1) + off;
    if hook == bob || scenery.intersects_segment_exact(hook, bob) || scenery.intersects_segment_exact(bob, bob) {
        return;
    }
    let mut cfg = Config::rigid().with_gravity(Vec2::new(Fx::ZERO, Fx::from_bits(1 << 14)));
    if input.bouncy {
        cfg = cfg.with_solve(Solve::Fraction(Fx::from_bits(1 << 14)));
    }
    let len = Magnitude::length(bob - hook, &mut NoOps);
    let b = if input.hand { End::locked(bob) } else { End::free(bob) };
    let Ok(rope) = FxRope::<32>::new(End::locked(hook), b, len.max(Fx::ONE), cfg) else { return };
    let mode = if input.stop { EndCollision::Stop } else { EndCollision::Slide };
    let mut rope: Rope = WrapRope::new(rope).with_end_collision(Some(mode));
    check(&scenery, &rope);
    for &m in input.motion.iter().take(400) {
        let end = *rope.rope().end(Side::B);
        match m {
            Motion::Swing => {}
            Motion::Kick(x, y) if !end.locked => {
                let kick = Vec2::new(Fx::from_bits(i32::from(x) << 12), Fx::from_bits(i32::from(y) << 12));
                let _ = rope.set_end(Side::B, End { prev: end.prev - kick, ..end });
            }
            Motion::Carry(x, y) if end.locked => {
                let step = Vec2::new(Fx::from_bits(i32::from(x) << 14), Fx::from_bits(i32::from(y) << 14));
                let to = end.pos + step;
                let pivot = rope.rope().points().iter().last().unwrap_or(rope.rope().a().pos);
                let clear = !scenery.intersects_segment_exact(end.pos, to)
                    && !scenery.blocks_end_path(pivot, end.pos, to)
                    && to != pivot;
                if clear {
                    let _ = rope.set_end(Side::B, End::locked(to));
                }
            }
            _ => {}
        }
        let mut refused = false;
        rope.step(&scenery, |e| refused |= matches!(e, Event::Refused { .. } | Event::Budget { .. }));
        if refused {
            // a refused wrap may leave the rope across a corner, by design
            return;
        }
        check(&scenery, &rope);
    }
});
