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
//! The honest yardstick is `plain f64`: a minimal f64 step of the same
//! physics (Verlet with gravity, the Arc solve toward a locked pivot),
//! written for speed, with no validation, no domain clamp and no generic
//! code. Ratios in the docs are to it. The `ropes` group steps 1, 4, 16 and
//! 64 independent ropes in one loop (an engine's `step_all`), per rope-step
//! figures being the group's time / (ropes × 100).
//!
//! Before the timed groups, a check that would have caught the subnormal
//! `None` payload (a float step that multiplied by an unset `Option`'s
//! bytes and masked the result): the f64 core is timed on configs whose
//! unset fields were planted with a subnormal payload against the same
//! configs with a zero payload, in this process; the two must be within
//! 15% (a subnormal operand costs a microcode assist: ≈ 2×). It prints
//! the f64 core's time beside the plain f64 step's.
//!
//! `cargo bench --bench step`

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use glam::DVec2;
use std::time::Instant;

use umirope::{Config, Fx, Lut, Magnitude, MagnitudeLut, Metric, Recip, Reel, Rope, Variant, Vec2, with_variant};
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

fn bench_plain(c: &mut Criterion, group: &str, s: &Scene) {
    let rope = peer::PlainF64::new(s);
    c.bench_function(&format!("{group}/plain f64"), |b| {
        b.iter(|| {
            let mut r = rope;
            for _ in 0..STEPS {
                r.step();
            }
            black_box(r)
        })
    });
}

fn variants(c: &mut Criterion, group: &str, s: &Scene) {
    bench_plain(c, group, s);
    bench_reference(c, group, s);
    bench_rope::<F64, Magnitude, Lut<256, 1>>(c, group, "f64 core", s);
    // every row of the core's variant table, by its name
    for v in Variant::ALL {
        with_variant!(v, M, R => bench_rope::<Fx, M, R>(c, group, &format!("16.16 {}", v.name()), s));
    }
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
    only.effects = vec![Effect::Solve];
    bench_rope::<Fx, MagnitudeLut<256, 1>, Lut<256, 1>>(c, "effects", "constraint only", &only);
    let mut all = pendulum(false);
    all.effects = vec![Effect::Gravity, Effect::Friction, Effect::Solve, Effect::Reel];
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

/// `n` copies of the pendulum, each released 1 px further out, so that no
/// two ropes are in the same state.
fn copies<T>(n: usize, s: &Scene, build: impl Fn(&Scene) -> T) -> Vec<T> {
    (0..n)
        .map(|i| {
            let mut s = s.clone();
            s.ropes[0].b.pos[0] += i as f64;
            build(&s)
        })
        .collect()
}

fn bench_many<T: Clone>(c: &mut Criterion, name: &str, ropes: &[T], step: impl Fn(&mut T)) {
    c.bench_function(&format!("ropes/{name} x{}", ropes.len()), |b| {
        b.iter(|| {
            let mut rs = ropes.to_vec();
            for _ in 0..STEPS {
                for r in &mut rs {
                    step(r);
                }
            }
            black_box(rs)
        })
    });
}

/// An engine's `step_all`: 1, 4, 16 and 64 independent ropes stepped in
/// one loop, for the plain f64 step, the f64 core and two 16.16 variants
/// (whether the out-of-order core overlaps independent ropes' steps).
fn many(c: &mut Criterion) {
    let s = pendulum(false);
    for n in [1usize, 4, 16, 64] {
        bench_many(c, "plain f64", &copies(n, &s, peer::PlainF64::new), peer::PlainF64::step);
        bench_many(c, "f64 core", &copies(n, &s, core::<F64, Magnitude, Lut<256, 1>>), |r| r.step());
        for v in [Variant::Rsqrt256Folded, Variant::ManhattanNr0] {
            with_variant!(v, M, R => {
                bench_many(c, &format!("16.16 {}", v.name()), &copies(n, &s, core::<Fx, M, R>), |r| r.step());
            });
        }
    }
}

/// The fastest of 7 runs of `frames` steps of `rope`, ns a step.
fn ns_per_step<T: Copy>(rope: T, frames: u32, step: impl Fn(&mut T)) -> f64 {
    (0..7)
        .map(|_| {
            let mut r = black_box(rope);
            let t = Instant::now();
            for _ in 0..frames {
                step(&mut r);
            }
            black_box(r);
            t.elapsed().as_secs_f64() * 1e9 / f64::from(frames)
        })
        .fold(f64::INFINITY, f64::min)
}

/// `cfg` with every unset number field's bytes planted with `payload`: the
/// field is set to `Some(payload)` and then back to `None`, which rewrites
/// the tag and, in practice, leaves the payload's bytes where they were.
fn planted(cfg: Config<F64>, payload: f64) -> Config<F64> {
    let mut c = cfg;
    let p = F64(payload);
    if cfg.friction.is_none() {
        c.friction = black_box(Some(p));
        c.friction = black_box(None);
    }
    if cfg.gravity.is_none() {
        c.gravity = black_box(Some(Vec2::new(p, p)));
        c.gravity = black_box(None);
    }
    if cfg.reel.is_none() {
        c.reel = black_box(Some(Reel { rate: p, min: p, max: p }));
        c.reel = black_box(None);
    }
    c
}

/// The check described in the module doc: the f64 core on a planted
/// subnormal payload against a zero one, on the plain frame and on the
/// full one (reeling on, friction off), and beside the plain f64 step.
fn subnormal_check(_: &mut Criterion) {
    const FRAMES: u32 = 200_000;
    let s = pendulum(false);
    let base = core::<F64, Magnitude, Lut<256, 1>>(&s);
    let plain = ns_per_step(peer::PlainF64::new(&s), FRAMES, peer::PlainF64::step);
    let reel = Reel { rate: F64(0.0), min: F64(1.0), max: F64(32767.0) };
    for (name, cfg) in [("plain frame", base.config()), ("full frame", base.config().with_reel(reel))] {
        let time = |payload: f64| {
            let mut r = base;
            r.set_config(planted(cfg, payload)).expect("valid");
            ns_per_step(r, FRAMES, |r| r.step())
        };
        let (zero, sub) = (time(0.0), time(4.7e-310));
        println!(
            "subnormal check, {name}: f64 core {zero:.2} ns a step with a zero payload, {sub:.2} ns with a \
             subnormal one ({:.2}×); plain f64 step {plain:.2} ns (core {:.2}× it)",
            sub / zero,
            zero / plain
        );
        assert!(sub < zero * 1.15, "the f64 core computes with an unset Option's payload ({name})");
    }
}

/// The single-rope steps the docs compare, timed interleaved in this
/// process: each round times every contender once (`FRAMES` steps from the
/// same start, the fastest of 3), in turn, so that a change in the
/// machine's load lands on all of them alike; the figures are medians over
/// the rounds, and each ratio is the median of the per-round ratios to the
/// plain f64 step. Runs only when `UMIROPE_INTERLEAVED_MD` names a file,
/// which it writes as a Markdown table (and prints):
///
/// `UMIROPE_INTERLEAVED_MD=docs/report/interleaved.md cargo bench --bench step -- interleaved`
fn interleaved(_: &mut Criterion) {
    const FRAMES: u32 = 100_000;
    const ROUNDS: usize = 21;
    let Some(out) = std::env::var_os("UMIROPE_INTERLEAVED_MD") else { return };
    let s = pendulum(false);
    type Timer = Box<dyn Fn() -> f64>;
    // `step` a type of its own, not a pointer: each contender's step is
    // called directly (and inlined where it can be), as in its criterion
    // benchmark
    fn timer<T: Copy + 'static>(rope: T, step: impl Fn(&mut T) + 'static) -> Timer {
        Box::new(move || {
            (0..3)
                .map(|_| {
                    let mut r = black_box(rope);
                    let t = Instant::now();
                    // as criterion's loops: the state between steps is the
                    // compiler's to keep (an inlined f64 step keeps it in
                    // registers; the core's step, a call, in memory)
                    for _ in 0..FRAMES {
                        step(&mut r);
                    }
                    black_box(r);
                    t.elapsed().as_secs_f64() * 1e9 / f64::from(FRAMES)
                })
                .fold(f64::INFINITY, f64::min)
        })
    }
    let mut contenders: Vec<(String, Timer)> = vec![
        ("plain f64".into(), timer(peer::PlainF64::new(&s), peer::PlainF64::step)),
        ("f64 core".into(), timer(core::<F64, Magnitude, Lut<256, 1>>(&s), |r| r.step())),
    ];
    for v in Variant::ALL {
        with_variant!(v, M, R => contenders.push((format!("16.16 {}", v.name()), timer(core::<Fx, M, R>(&s), |r| r.step()))));
    }
    let mut ns = vec![Vec::with_capacity(ROUNDS); contenders.len()];
    for _ in 0..ROUNDS {
        for (k, (_, t)) in contenders.iter().enumerate() {
            ns[k].push(t());
        }
    }
    let median = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let load = std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    let load = load.split_whitespace().next().unwrap_or("?").to_string();
    let mut md = format!(
        "Single-rope taut step (`pendulum_wide.ron`, Arc), timed interleaved in one process: {ROUNDS} rounds, each \
         timing every row in turn ({FRAMES} steps, the fastest of 3); medians over the rounds, the ratio the median \
         of the per-round ratios to the plain f64 step. Load average {load} at the end. \
         `UMIROPE_INTERLEAVED_MD=docs/report/interleaved.md cargo bench --bench step -- interleaved`\n\n\
         | step | ns/step | × plain f64 |\n|---|---:|---:|\n"
    );
    for (k, (name, _)) in contenders.iter().enumerate() {
        let ratio = median((0..ROUNDS).map(|r| ns[k][r] / ns[0][r]).collect());
        md += &format!("| {name} | {:.2} | {ratio:.2} |\n", median(ns[k].clone()));
    }
    print!("{md}");
    std::fs::write(&out, md).expect("writes the interleaved table");
}

/// The peer chain: 32 particles, 10 relaxation passes a frame.
fn chain(c: &mut Criterion) {
    peer::bench_chain(c, &pendulum(false), STEPS);
}

criterion_group!(benches, subnormal_check, interleaved, step_taut, step_slack, points, effects, many, chain);
criterion_main!(benches);
