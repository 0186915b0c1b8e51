//! The Rust side of the C ABI's step bench (`examples/c/bench.c`): the same
//! ropes, stepped through the Rust API (`Rope::step` on each rope of an
//! array, the loop `umirope_step_all` runs), timed the same way.
//!
//! ```text
//! cargo run --release -p umirope-ffi --example step_bench
//! cargo run --release -p umirope-ffi --example step_bench -- count VARIANT ROPES FRAMES
//! ```
//!
//! `make -C examples/c bench` runs it beside the C bench, and
//! `examples/c/instructions.sh` counts both under callgrind.

use std::hint::black_box;
use std::time::Instant;

use umirope::{Config, End, Fx, Metric, Recip, Rope, Variant, Vec2, with_variant};

/// The rope the C ABI holds for a variant of metric `M`, reciprocal `R`.
type FfiRope<M, R> = Rope<Fx, M, R, 16>;

const MAX_ROPES: usize = 64;

/// The variants `bench.c` benches (its `variants[]`), by number.
const BENCHED: [Variant; 6] = [
    Variant::Magnitude,
    Variant::Rsqrt256Nr1,
    Variant::Rsqrt256Folded,
    Variant::OctagonalNr1,
    Variant::ManhattanNr1,
    Variant::Manhattan,
];

/// `pendulum_wide.ron`: pivot A locked at (160, 20), B at 30° on a 100 px
/// rope, gravity 0.25 px/frame², the Arc solve — the numbers of `bench.c`.
fn pendulum<M: Metric, R: Recip>() -> FfiRope<M, R> {
    let a = End::locked(Vec2::new(Fx::from_int(160), Fx::from_int(20)));
    let b = End::free(Vec2::new(Fx::from_int(210), Fx::from_bits(6_986_264)));
    let cfg = Config::default().with_gravity(Vec2::new(Fx::ZERO, Fx::from_bits(16384))).with_solve(umirope::Solve::Arc);
    Rope::new(a, b, Fx::from_int(100), cfg).expect("the bench rope is valid")
}

#[inline(never)]
fn run<M: Metric, R: Recip>(ropes: &mut [FfiRope<M, R>], frames: u64) {
    for _ in 0..frames {
        for r in black_box(&mut *ropes).iter_mut() {
            r.step();
        }
    }
}

/// Best of 7 runs of about 2M rope-steps each, ns a rope-step.
fn bench<M: Metric, R: Recip>(n: usize) -> f64 {
    let frames = 2_000_000 / n as u64;
    let mut ropes = vec![pendulum::<M, R>(); n];
    run(&mut ropes, frames / 4);
    let mut best = f64::INFINITY;
    for _ in 0..7 {
        ropes.fill(pendulum::<M, R>());
        let t = Instant::now();
        run(&mut ropes, frames);
        best = best.min(t.elapsed().as_nanos() as f64 / (frames as f64 * n as f64));
    }
    black_box(&ropes);
    best
}

fn count<M: Metric, R: Recip>(n: usize, frames: u64) {
    let mut ropes = vec![pendulum::<M, R>(); n];
    run(&mut ropes, frames);
    black_box(&ropes);
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if let [mode, variant, n, frames] = args.as_slice()
        && mode == "count"
    {
        let n: usize = n.parse().expect("ropes");
        assert!((1..=MAX_ROPES).contains(&n), "ropes in [1, {MAX_ROPES}]");
        let frames: u64 = frames.parse().expect("frames");
        let v = Variant::from_id(variant.parse().expect("variant")).expect("a variant's number");
        with_variant!(v, M, R => count::<M, R>(n, frames));
        return;
    }
    println!("# side variant ropes ns_per_rope_step");
    for v in BENCHED {
        for n in [1, 4, 64] {
            let ns = with_variant!(v, M, R => bench::<M, R>(n));
            println!("rust {} {n} {ns:.2}", v.name().replace(' ', "-"));
        }
    }
}
