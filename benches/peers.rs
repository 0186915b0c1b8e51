#![allow(missing_docs)] // criterion_group! generates an undocumented fn
//! Peers, side by side in one run: rapier2d's `RopeJoint` against the plain
//! f64 step (the benches' yardstick), the f64 reference rope, the core in
//! 16.16 and the 32×10 Jakobsen chain, all on the swing of
//! `pendulum_wide.ron` (L = 100 px, 30°, g = 0.25 px/frame²).
//!
//! rapier2d: a fixed body at the pivot and a dynamic ball (radius 5 px,
//! default density) on a `RopeJoint` of max distance L; default
//! `IntegrationParameters` (dt = 1/60 s, its default solver iterations). The
//! scene is in metres, 1 m = 100 px (rapier's default `length_unit` is 1),
//! so gravity is 0.25 px/frame² · 3600 / 100 = 9 m/s², y up. A
//! `PhysicsWorld` cannot be cloned, so it is stepped on and on across
//! iterations: the 30° swing stays taut throughout, as the rope's does.
//!
//! Figures are per 100 steps, as in `benches/step.rs`.
//!
//! `cargo bench --features peers --bench peers`

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use rapier2d::prelude::*;
use umirope::{FoldedLut, Fx, Lut, MagnitudeFolded, MagnitudeLut};
use umirope_harness::backend::build_rope;
use umirope_harness::scene::{load, scenes_dir};
use umirope_harness::sim::reference_rope;
use umirope_harness::spec::Scene;
use umirope_reference::RefRope;

#[allow(dead_code)] // the I16F16 peer is timed in benches/step.rs
mod peer;

const STEPS: usize = 100;

fn pendulum() -> Scene {
    load(scenes_dir().join("pendulum_wide.ron")).expect("scene")
}

/// The scene's rope 0 as a rapier world: returns the world and the ball.
fn rapier_world(s: &Scene) -> (PhysicsWorld, RigidBodyHandle) {
    let r = &s.ropes[0];
    // px (y down) → m (y up)
    let m = |p: [f64; 2]| Vector::new(p[0] as f32 / 100.0, -p[1] as f32 / 100.0);
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::new(s.gravity[0] as f32 * 36.0, -s.gravity[1] as f32 * 36.0);
    let pivot = world.bodies.insert(RigidBodyBuilder::fixed().translation(m(r.a.pos)));
    let ball = world.bodies.insert(RigidBodyBuilder::dynamic().translation(m(r.b.pos)).can_sleep(false));
    world.colliders.insert_with_parent(ColliderBuilder::ball(0.05), ball, &mut world.bodies);
    let joint = RopeJointBuilder::new(r.length as f32 / 100.0);
    world.impulse_joints.insert(pivot, ball, joint, true);
    (world, ball)
}

fn peers(c: &mut Criterion) {
    let s = pendulum();

    // the yardstick every ratio divides by (benches/step.rs)
    let plain = peer::PlainF64::new(&s);
    c.bench_function("peers/plain f64", |b| {
        b.iter(|| {
            let mut r = plain;
            for _ in 0..STEPS {
                r.step();
            }
            black_box(r)
        })
    });

    let rope: RefRope = reference_rope(&s, 0);
    c.bench_function("peers/f64 reference", |b| {
        b.iter(|| {
            let mut r = rope.clone();
            for _ in 0..STEPS {
                r.step();
            }
            black_box(r.b.pos)
        })
    });

    let fx = build_rope::<Fx, MagnitudeLut<256, 1>, Lut<256, 1>>(&s, 0).expect("builds");
    c.bench_function("peers/16.16 rsqrt256+1", |b| {
        b.iter(|| {
            let mut r = fx;
            for _ in 0..STEPS {
                r.step();
            }
            black_box(r)
        })
    });

    let folded = build_rope::<Fx, MagnitudeFolded<256>, FoldedLut<256>>(&s, 0).expect("builds");
    c.bench_function("peers/16.16 rsqrt256 folded", |b| {
        b.iter(|| {
            let mut r = folded;
            for _ in 0..STEPS {
                r.step();
            }
            black_box(r)
        })
    });

    peer::bench_chain(c, &s, STEPS);

    let (mut world, ball) = rapier_world(&s);
    c.bench_function("peers/rapier2d RopeJoint", |b| {
        b.iter(|| {
            for _ in 0..STEPS {
                world.step();
            }
            black_box(world.bodies[ball].translation())
        })
    });
    // the ball is still on its rope (a broken setup would time a free fall)
    let d = world.bodies[ball].translation()
        - world.bodies.iter().find(|(h, _)| *h != ball).map(|(_, b)| b.translation()).unwrap_or_default();
    assert!((d.length() - 1.0).abs() < 0.05, "rapier's ball left its rope: |d| = {}", d.length());
}

criterion_group!(benches, peers);
criterion_main!(benches);
