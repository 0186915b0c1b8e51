#![allow(missing_docs)] // criterion_group! generates an undocumented fn
//! Time per rope step for every variant, side by side in one run, on the
//! same scenes: the f64 reference, the core in f64, 16.16 with each metric
//! and reciprocal method, the `fixed` crate's `I16F16` as a peer number
//! system through the core's `Real` trait, and a 32-particle Jakobsen
//! Verlet chain with 10 relaxation passes. (rapier2d's `RopeJoint` is in
//! `benches/peers.rs`, built only with `--features peers`.)
//!
//! Each measurement steps a copy of the scene's rope 100 frames, so the
//! figures are per 100 steps: divide by 100 for ns per step. `taut` is a
//! swing whose rope is stretched every frame (the solve always runs);
//! `slack` is the same rope with a set length it never reaches.
//!
//! `cargo bench --bench step`

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use glam::DVec2;
use umirope::{
    Fx, IntTable, LinLut, Lut, Magnitude, MagnitudeLin, MagnitudeLut, Manhattan, Metric, Octagonal, Recip, Rope,
};
use umirope_harness::backend::{CAPACITY, build_rope};
use umirope_harness::num::{F64, SimReal};
use umirope_harness::scene::{load, scenes_dir};
use umirope_harness::sim::reference_rope;
use umirope_harness::spec::Scene;
use umirope_reference::RefRope;

mod peer;

const STEPS: usize = 100;

fn pendulum(slack: bool) -> Scene {
    let mut s = load(scenes_dir().join("pendulum_wide.ron")).expect("scene");
    if slack {
        s.ropes[0].length = 1000.0;
    }
    s
}

fn core<N: SimReal, M: Metric, R: Recip>(s: &Scene) -> Rope<N, M, R, CAPACITY> {
    build_rope::<N, M, R>(s, 0).expect("builds")
}

fn bench_rope<N: SimReal, M: Metric, R: Recip>(c: &mut Criterion, group: &str, name: &str, s: &Scene) {
    let rope = core::<N, M, R>(s);
    c.bench_function(&format!("{group}/{name}"), |b| {
        b.iter(|| {
            let mut r = rope;
            for _ in 0..STEPS {
                r.step();
            }
            black_box(r)
        })
    });
}

fn bench_reference(c: &mut Criterion, group: &str, s: &Scene) {
    let rope: RefRope = reference_rope(s, 0);
    c.bench_function(&format!("{group}/f64 reference"), |b| {
        b.iter(|| {
            let mut r = rope.clone();
            for _ in 0..STEPS {
                r.step();
            }
            black_box(r.b.pos)
        })
    });
}

fn variants(c: &mut Criterion, group: &str, s: &Scene) {
    bench_reference(c, group, s);
    bench_rope::<F64, Magnitude, Lut<256, 1>>(c, group, "f64 core", s);
    bench_rope::<Fx, Magnitude, Lut<256, 1>>(c, group, "16.16 magnitude exact sqrt + lut256+1", s);
    bench_rope::<Fx, Magnitude, IntTable<256>>(c, group, "16.16 magnitude exact sqrt + int-table (source)", s);
    bench_rope::<Fx, MagnitudeLut<16, 0>, Lut<16, 0>>(c, group, "16.16 rsqrt16+0", s);
    bench_rope::<Fx, MagnitudeLut<16, 1>, Lut<16, 1>>(c, group, "16.16 rsqrt16+1", s);
    bench_rope::<Fx, MagnitudeLut<16, 2>, Lut<16, 2>>(c, group, "16.16 rsqrt16+2", s);
    bench_rope::<Fx, MagnitudeLut<64, 0>, Lut<64, 0>>(c, group, "16.16 rsqrt64+0", s);
    bench_rope::<Fx, MagnitudeLut<64, 1>, Lut<64, 1>>(c, group, "16.16 rsqrt64+1", s);
    bench_rope::<Fx, MagnitudeLut<64, 2>, Lut<64, 2>>(c, group, "16.16 rsqrt64+2", s);
    bench_rope::<Fx, MagnitudeLut<256, 0>, Lut<256, 0>>(c, group, "16.16 rsqrt256+0", s);
    bench_rope::<Fx, MagnitudeLut<256, 1>, Lut<256, 1>>(c, group, "16.16 rsqrt256+1", s);
    bench_rope::<Fx, MagnitudeLut<256, 2>, Lut<256, 2>>(c, group, "16.16 rsqrt256+2", s);
    bench_rope::<Fx, MagnitudeLin<256>, LinLut<256>>(c, group, "16.16 rsqrt256 folded", s);
    bench_rope::<Fx, Octagonal, Lut<256, 0>>(c, group, "16.16 octagonal + lut256+0", s);
    bench_rope::<Fx, Manhattan, Lut<256, 0>>(c, group, "16.16 manhattan + lut256+0", s);
    bench_rope::<Fx, Manhattan, LinLut<256>>(c, group, "16.16 manhattan + lut256 folded", s);
    bench_rope::<Fx, Manhattan, IntTable<256>>(c, group, "16.16 manhattan + int-table (source)", s);
    bench_rope::<peer::FixedI16F16, Magnitude, Lut<256, 1>>(c, group, "fixed::I16F16 (its sqrt and /)", s);
}

fn step_taut(c: &mut Criterion) {
    variants(c, "taut", &pendulum(false));
}

fn step_slack(c: &mut Criterion) {
    variants(c, "slack", &pendulum(true));
}

/// A frame is O(1) in the points between the ends: 1, 8 and 64.
fn points(c: &mut Criterion) {
    for n in [1usize, 8, 64] {
        let mut s = pendulum(false);
        // a zig-zag of pulleys above the pivot, the swing hanging off the last
        let (ax, ay) = (s.ropes[0].a.pos[0], s.ropes[0].a.pos[1]);
        s.ropes[0].points = (0..n).map(|i| [ax - (n - 1 - i) as f64 * 2.0, ay - (i % 2) as f64]).collect();
        let interior: f64 = s.ropes[0].points.windows(2).map(|w| DVec2::from(w[0]).distance(DVec2::from(w[1]))).sum();
        s.ropes[0].a.pos = [ax - (n as f64) * 2.0 - 10.0, ay];
        s.ropes[0].a.locked = true;
        s.ropes[0].length += interior + DVec2::from(s.ropes[0].a.pos).distance(DVec2::from(s.ropes[0].points[0]));
        bench_rope::<Fx, MagnitudeLut<256, 1>, Lut<256, 1>>(c, "points", &format!("{n} points"), &s);
    }
}

/// A scene with every effect against one with only the constraint.
fn effects(c: &mut Criterion) {
    use umirope_harness::spec::{Effect, ReelSpec, SolveSpec};
    let mut only = pendulum(false);
    only.effects = vec![Effect::Constraint];
    bench_rope::<Fx, MagnitudeLut<256, 1>, Lut<256, 1>>(c, "effects", "constraint only", &only);
    let mut all = pendulum(false);
    all.effects = vec![Effect::Gravity, Effect::Friction, Effect::Constraint, Effect::Reel];
    all.friction = 0.99;
    all.ropes[0].reel = Some(ReelSpec { rate: 0.01, min: 50.0, max: 150.0 });
    bench_rope::<Fx, MagnitudeLut<256, 1>, Lut<256, 1>>(c, "effects", "gravity+friction+constraint+reel", &all);
    let mut spring = all.clone();
    spring.ropes[0].solve = SolveSpec::Spring { stiffness: 0.3, damping: 0.1 };
    bench_rope::<Fx, MagnitudeLut<256, 1>, Lut<256, 1>>(c, "effects", "spring + gravity+friction+reel", &spring);
    let mut sub = all.clone();
    sub.effects.push(Effect::Substeps);
    sub.substeps = 8;
    bench_rope::<Fx, MagnitudeLut<256, 1>, Lut<256, 1>>(c, "effects", "all + 8 substeps", &sub);
}

/// The peer chain: 32 particles, 10 relaxation passes a frame.
fn chain(c: &mut Criterion) {
    peer::bench_chain(c, &pendulum(false), STEPS);
}

criterion_group!(benches, step_taut, step_slack, points, effects, chain);
criterion_main!(benches);
