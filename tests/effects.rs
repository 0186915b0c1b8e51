//! "Simulate only the effects a scene calls for", shown by counted
//! operations: the same scene rope run under `Counted<Fx>` with different
//! effect lists; an effect that is not listed does no work at all.

use umirope::Fx;
use umirope_harness::num::{Counted, OpCounts, count};
use umirope_harness::scene::{load, scenes_dir};
use umirope_harness::spec::{Effect, Scene};
use umirope_harness::variant::build;

/// Ops of one frame (after 10 frames of warm-up) of rope `i` of `scene`
/// with only `effects` on.
fn frame_ops(scene: &Scene, i: usize, effects: &[Effect]) -> OpCounts {
    frame_ops_after(scene, i, effects, 10)
}

fn frame_ops_after(scene: &Scene, i: usize, effects: &[Effect], warm_up: usize) -> OpCounts {
    let mut s = scene.clone();
    s.effects = effects.to_vec();
    let mut rope = build::<Counted<Fx>>(&s, i).expect("builds");
    for _ in 0..warm_up {
        rope.step();
    }
    count(|| rope.step()).1
}

#[test]
fn effects_not_listed_do_no_work() {
    let scene = load(scenes_dir().join("seed_grid.ron")).expect("loads");
    // rope 2: Magnitude, A locked — one free end
    let none = frame_ops(&scene, 2, &[]);
    // Verlet alone: vel = pos − prev (2 subtracts), pos + vel (2 adds), and
    // the domain clamp (2 compares per coordinate); nothing else
    assert_eq!(none, OpCounts { add: 4, cmp: 4, ..OpCounts::default() });

    let gravity = frame_ops(&scene, 2, &[Effect::Gravity]);
    assert_eq!(gravity, OpCounts { add: none.add + 2, ..none }, "gravity: two adds per free end");

    let friction = frame_ops(&scene, 2, &[Effect::Friction]);
    assert_eq!(friction, OpCounts { mul_full: 2, ..none }, "friction: two multiplies per free end");

    // the constraint on its own: measuring and solving, and only that
    // (first frame: the rope starts stretched, so both solve)
    let constraint = frame_ops_after(&scene, 2, &[Effect::Solve], 0);
    assert!(constraint.muls() > 0 && constraint.sqrt_loop > 0);
    let all = frame_ops_after(&scene, 2, &[Effect::Gravity, Effect::Friction, Effect::Solve], 0);
    assert_eq!(all.muls(), constraint.muls() + 2, "friction's two multiplies and nothing else");
    assert_eq!(all.sqrt_loop, constraint.sqrt_loop);

    // reel listed but the scene has no reel program: the set length is
    // clamped each frame (one add and two compares), nothing more
    let reel = frame_ops(&scene, 2, &[Effect::Reel]);
    assert_eq!(reel, OpCounts { add: none.add + 1, cmp: none.cmp + 2, ..none });
}

/// Both ends locked and no effects: a frame does nothing at all.
#[test]
fn nothing_listed_and_nothing_free_costs_nothing() {
    let mut scene = load(scenes_dir().join("seed_grid.ron")).expect("loads");
    scene.ropes[2].b.locked = true;
    let ops = frame_ops(&scene, 2, &[]);
    assert_eq!(ops, OpCounts::default());
}

/// The play verbs are opt-in like the effects: a frame after a push counts
/// exactly what the same frame counts without one (the push lives in the
/// end's `prev`, which the frame reads anyway), and the push itself is two
/// subtracts and its range checks — no multiply, no divide. A
/// pump adds the end segment's measure and inverse and a scaled tangent,
/// still with no divide.
#[test]
fn a_push_costs_the_frame_nothing_and_a_pump_divides_nothing() {
    use umirope::{Config, End, Lut, Magnitude, Rope, Side, Solve, Vec2};
    use umirope_harness::num::SimReal;
    let c = |x: f64| Counted(Fx::from_f64(x).expect("16.16"));
    let hook = End::locked(Vec2::new(c(160.0), c(20.0)));
    let lure = End::free(Vec2::new(c(200.0), c(90.0))).with_velocity(Vec2::new(c(1.0), c(0.0)));
    let cfg = Config::default().with_solve(Solve::Arc).with_gravity(Vec2::new(c(0.0), c(0.28125)));
    let mut plain = Rope::<Counted<Fx>, Magnitude, Lut<256, 1>, 4>::new(hook, lure, c(80.0), cfg).expect("builds");
    for _ in 0..10 {
        plain.step();
    }
    let mut pushed = plain;
    let (r, push) = count(|| pushed.push(Side::B, Vec2::new(c(0.125), c(-0.25))));
    r.expect("in range");
    // prev − a (two subtracts); the end's domain check negates its limit
    // for each coordinate of pos and prev (four more); compares for the
    // range checks
    assert_eq!(push, OpCounts { add: 6, cmp: push.cmp, ..OpCounts::default() }, "{push:?}");
    let frame = count(|| plain.step()).1;
    let frame_pushed = count(|| pushed.step()).1;
    assert!(plain.excess() > c(-0.01) && pushed.excess() > c(-0.01), "both taut: the same branches");
    assert_eq!(frame, frame_pushed);
    let (r, pump) = count(|| pushed.pump(Side::B, 1, c(0.0625)));
    r.expect("in range");
    assert_eq!(pump.div, 0);
    assert!(pump.muls() > 0, "{pump:?}");
}
