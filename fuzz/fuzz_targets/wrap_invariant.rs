//! Random scenery and random end motion on a wrapping 16.16 rope, on both
//! sceneries — the parry one and the core's no_std array scenery over the
//! same shapes: after every frame no rope segment crosses the inside of any
//! shape (exactly), the wrap state is in lock-step with the points, every
//! wrap point sits on its corner, and the cached interior length is exact.
//! Nothing panics.
//!
//! The shapes: up to 32 boxes, convex polygons (3 to 6 vertices, on a
//! circle) and walls, off the whole-pixel grid, in a 1024 px world. The
//! ends: one or both free (under gravity, kicked at random) or a locked
//! hand carried along paths that do not pass through scenery; end
//! collision Stop, Slide or Stick. A refused wrap (a full deque) lets a
//! rope cross a corner by design: after one, the run goes on and keeps the
//! bookkeeping checks, not the crossing check.
//!
//! Slide slides: the input's first box, alone, with a lure thrown at its
//! top or left face (whole-pixel or off the grid, from any height and at
//! any angle, no gravity, a slack line): on every frame it stays on the
//! face, its motion along the face is exactly its velocity along it, and
//! across it it rests within 2 ulps of the face.
#![no_main]

use arbitrary::Arbitrary;
use libfuzzer_sys::fuzz_target;
use umirope::wrap::{ArrayScenery, SceneryQuery};
use umirope::{Config, End, Fx, FxRope, Magnitude, Metric, NoOps, Side, Solve, Vec2};
use umirope_wrap::{EndCollision, Event, Scenery, Shape, WrapRope, with_array_scenery};

#[derive(Arbitrary, Debug, Clone, Copy)]
enum ShapeIn {
    /// x, y, w, h (px / 4 and px).
    Box(u8, u8, u8, u8),
    /// centre x, y, radius, vertices (3..=6), turn (1/256 of a circle).
    Poly(u8, u8, u8, u8, u8),
    /// a wall through two or three points.
    Wall(u8, u8, u8, u8, Option<(u8, u8)>),
}

#[derive(Arbitrary, Debug, Clone, Copy)]
enum Motion {
    /// Let the free ends swing.
    Swing,
    /// Add this velocity (1/16 px/frame) to a free end.
    Kick(bool, i8, i8),
    /// Carry the hand (end B, locked) by this much (1/4 px).
    Carry(i8, i8),
}

#[derive(Arbitrary, Debug)]
struct Input {
    shapes: Vec<ShapeIn>,
    hook: (u8, u8),
    bob: (u8, u8),
    /// Sub-pixel offsets: of the ends, and of the scenery (raw 16.16 bits).
    frac: (u16, u16),
    shape_frac: u16,
    /// 0 Stop, 1 Slide, 2 Stick.
    collision: u8,
    bouncy: bool,
    hand: bool,
    /// End A free too.
    both_free: bool,
    motion: Vec<Motion>,
}

/// World px: 4 px a step of the input, plus a sub-pixel offset.
fn p(x: u8, y: u8, frac: i32) -> Vec2<Fx> {
    let c = |v: u8| Fx::from_bits((i32::from(v) << 18) + frac);
    Vec2::new(c(x), c(y))
}

fn shape(s: ShapeIn, frac: i32) -> Shape {
    match s {
        ShapeIn::Box(x, y, w, h) => {
            let min = p(x, y, frac);
            let size = |v: u8| Fx::from_int(1 + i32::from(v % 96));
            Shape::Box { min, max: Vec2::new(min.x + size(w), min.y + size(h)) }
        }
        ShapeIn::Poly(x, y, r, n, turn) => {
            // a polygon on a circle: convex for any radius of a few px and up
            let c = p(x, y, frac);
            let r = 4.0 + f64::from(r % 64);
            let n = 3 + usize::from(n % 4);
            let t0 = f64::from(turn) / 256.0 * std::f64::consts::TAU;
            let v = (0..n)
                .map(|k| {
                    let a = t0 + std::f64::consts::TAU * k as f64 / n as f64;
                    let d = |x: f64| Fx::from_bits((x * 65536.0).round() as i32);
                    Vec2::new(c.x + d(r * a.cos()), c.y + d(r * a.sin()))
                })
                .collect();
            Shape::Convex(v)
        }
        ShapeIn::Wall(a, b, c, d, more) => {
            let mut v = vec![p(a, b, frac), p(c, d, frac)];
            if let Some((e, f)) = more {
                v.push(p(e, f, frac));
            }
            Shape::Polyline { points: v, closed: false }
        }
    }
}

type Rope = WrapRope<Magnitude, umirope::Lut<256, 1>, 32>;

/// What both sceneries must answer alike for the checks.
trait Check: SceneryQuery {
    fn crosses(&self, a: Vec2<Fx>, b: Vec2<Fx>) -> bool;
    fn corner_at(&self, id: umirope::wrap::CornerId) -> Option<Vec2<Fx>>;
}

impl Check for Scenery {
    fn crosses(&self, a: Vec2<Fx>, b: Vec2<Fx>) -> bool {
        self.intersects_segment_exact(a, b)
    }
    fn corner_at(&self, id: umirope::wrap::CornerId) -> Option<Vec2<Fx>> {
        self.corner(id).map(|c| c.pos)
    }
}

impl Check for ArrayScenery<'_> {
    fn crosses(&self, a: Vec2<Fx>, b: Vec2<Fx>) -> bool {
        self.intersects_segment_exact(a, b)
    }
    fn corner_at(&self, id: umirope::wrap::CornerId) -> Option<Vec2<Fx>> {
        self.corner(id).map(|c| c.pos)
    }
}

fn check(scenery: &impl Check, r: &Rope, crossing: bool) {
    let rope = r.rope();
    assert_eq!(r.wraps().len(), rope.points().len(), "lock-step");
    for (w, q) in r.wraps().iter().zip(rope.points().iter()) {
        if let Some(c) = scenery.corner_at(w.corner) {
            assert_eq!(c, q, "a wrap point off its corner");
        }
    }
    let pts: Vec<_> = rope.points().iter().collect();
    let sum = pts.windows(2).fold(Fx::ZERO, |s, w| s + Magnitude::length(w[1] - w[0], &mut NoOps));
    assert_eq!(sum, rope.interior_length(), "cached interior length");
    if !crossing {
        return;
    }
    let mut line = vec![rope.a().pos];
    line.extend(pts.iter().copied());
    line.push(rope.b().pos);
    for w in line.windows(2) {
        assert!(!scenery.crosses(w[0], w[1]), "segment {:?} → {:?} crosses the scenery: {line:?}", w[0], w[1]);
    }
}

/// Runs the input's motion on `scenery`.
fn run(input: &Input, scenery: &impl Check, rope: Rope) {
    let mut rope = rope;
    let mut crossing = true;
    check(scenery, &rope, crossing);
    for &m in input.motion.iter().take(400) {
        match m {
            Motion::Swing => {}
            Motion::Kick(a_side, x, y) => {
                let side = if a_side { Side::A } else { Side::B };
                let end = *rope.rope().end(side);
                if !end.locked {
                    let kick = Vec2::new(Fx::from_bits(i32::from(x) << 12), Fx::from_bits(i32::from(y) << 12));
                    let _ = rope.set_end(side, End { prev: end.prev - kick, ..end });
                }
            }
            Motion::Carry(x, y) => {
                let end = *rope.rope().end(Side::B);
                if end.locked && input.hand {
                    let step = Vec2::new(Fx::from_bits(i32::from(x) << 14), Fx::from_bits(i32::from(y) << 14));
                    let to = end.pos + step;
                    let pivot = rope.rope().points().iter().last().unwrap_or(rope.rope().a().pos);
                    let clear =
                        !scenery.crosses(end.pos, to) && !scenery.blocks_path(pivot, end.pos, to) && to != pivot;
                    if clear {
                        let _ = rope.set_end(Side::B, End::locked(to));
                    }
                }
            }
        }
        let mut refused = false;
        rope.step(scenery, |e| refused |= matches!(e, Event::Refused { .. } | Event::Budget { .. }));
        // a refused wrap may leave the rope across a corner, by design
        crossing &= !refused;
        check(scenery, &rope, crossing);
    }
}

fuzz_target!(|input: Input| {
    let frac = i32::from(input.shape_frac);
    let shapes: Vec<Shape> = input.shapes.iter().take(32).map(|&s| shape(s, frac)).collect();
    let Ok(parry) = Scenery::new(shapes.clone()) else { return };
    let off = Vec2::new(Fx::from_bits(i32::from(input.frac.0)), Fx::from_bits(i32::from(input.frac.1)));
    let hook = p(input.hook.0, input.hook.1, 0);
    let bob = p(input.bob.0, input.bob.1, 0) + off;
    if hook == bob || parry.crosses(hook, bob) || parry.strictly_contains(hook) || parry.strictly_contains(bob) {
        return;
    }
    let mut cfg = Config::rigid().with_gravity(Vec2::new(Fx::ZERO, Fx::from_bits(1 << 14)));
    if input.bouncy {
        cfg = cfg.with_solve(Solve::Fraction(Fx::from_bits(1 << 14)));
    }
    let len = Magnitude::length(bob - hook, &mut NoOps);
    let a = if input.both_free && !input.hand { End::free(hook) } else { End::locked(hook) };
    let b = if input.hand { End::locked(bob) } else { End::free(bob) };
    let Ok(core) = FxRope::<32>::new(a, b, len.max(Fx::ONE), cfg) else { return };
    let mode = match input.collision % 3 {
        0 => EndCollision::Stop,
        1 => EndCollision::Slide,
        _ => EndCollision::Stick,
    };
    let Ok(rope) = WrapRope::try_new(core) else { return };
    let rope: Rope = rope.with_end_collision(Some(mode));
    run(&input, &parry, rope);

    // the same shapes on the core's array scenery, in its order (boxes,
    // polygons, walls)
    if with_array_scenery(&shapes, 5, |array| run(&input, array, rope)).is_err() {
        return;
    }

    slide(&input);
});

/// A lure thrown at one face of a lone box slides along it (module doc).
fn slide(input: &Input) {
    let Some(&ShapeIn::Box(x, y, w, h)) = input.shapes.iter().find(|s| matches!(s, ShapeIn::Box(..))) else { return };
    let Shape::Box { min, max } = shape(ShapeIn::Box(x, y, w, h), i32::from(input.shape_frac)) else { return };
    // the face: the top (`left` false) or the left side, in (along, across)
    // coordinates with `across` growing into the box
    let left = input.bouncy;
    let swap = |v: Vec2<Fx>| if left { Vec2::new(v.y, v.x) } else { v };
    let (lo, hi) = (swap(min), swap(max));
    if hi.x - lo.x < Fx::from_int(2) {
        return;
    }
    // the start: above the face by up to 8 px, over its first half; the
    // velocity: up to ±4 px/frame along, 1/256 to 4 px/frame in
    let along = Fx::from_bits(((hi.x - lo.x).to_bits() >> 1).saturating_mul(i32::from(input.bob.0)) >> 8);
    let start = Vec2::new(
        lo.x + along,
        lo.y - Fx::from_bits((i32::from(input.bob.1) + 1) << 11) - Fx::from_bits(i32::from(input.frac.0)),
    );
    let vel = Vec2::new(
        Fx::from_bits((i32::from(input.hook.0) - 128) << 11),
        Fx::from_bits((i32::from(input.hook.1) + 1) << 10),
    );
    let hook = swap(Vec2::new(start.x - Fx::from_int(300), lo.y - Fx::from_int(300)));
    let cfg = Config::rigid().with_gravity(Vec2::ZERO);
    let Ok(core) =
        FxRope::<32>::new(End::locked(hook), End::free(swap(start)).with_velocity(swap(vel)), Fx::from_int(2000), cfg)
    else {
        return;
    };
    let Ok(rope) = WrapRope::try_new(core) else { return };
    let rope: Rope = rope.with_end_collision(Some(EndCollision::Slide));
    let shapes = [Shape::Box { min, max }];
    let Ok(parry) = Scenery::new(shapes.to_vec()) else { return };
    let Ok(on_array) = with_array_scenery(&shapes, 5, |array| slide_run(array, rope, start, vel, lo, hi, swap)) else {
        return;
    };
    let on_parry = slide_run(&parry, rope, start, vel, lo, hi, swap);
    assert_eq!(on_array, on_parry, "both sceneries slide alike");
}

/// Runs the lure of [`slide`] while it is over the face, checking each
/// frame; returns the final state.
fn slide_run(
    scenery: &impl SceneryQuery,
    mut rope: Rope,
    start: Vec2<Fx>,
    vel: Vec2<Fx>,
    lo: Vec2<Fx>,
    hi: Vec2<Fx>,
    swap: impl Fn(Vec2<Fx>) -> Vec2<Fx>,
) -> Rope {
    let ulp2 = Fx::from_bits(2);
    for k in 1..200i32 {
        rope.step(scenery, |_| {});
        let at = swap(rope.rope().b().pos);
        // where it would be with no box, exactly (no gravity, no friction)
        let free = start + Vec2::new(Fx::from_bits(vel.x.to_bits() * k), Fx::from_bits(vel.y.to_bits() * k));
        if free.x <= lo.x || free.x >= hi.x {
            break; // off the face's end
        }
        assert_eq!(at.x, free.x, "frame {k}: the motion along the face is its velocity along it");
        if free.y < lo.y - ulp2 {
            assert_eq!(at.y, free.y, "frame {k}: in free flight before the face");
        } else {
            assert!(at.y <= lo.y && at.y >= lo.y - ulp2, "frame {k}: on the face, {at:?} (face at {:?})", lo.y);
        }
    }
    rope
}
