//! The Rust side of the C ABI's step bench (`examples/c/bench.c`): the same
//! ropes, stepped through the Rust API (`Rope::step` on each rope of an
//! array, the loop `umirope_step_all` runs), timed the same way.
//!
//! ```text
//! cargo run --release -p umirope-ffi --example step_bench
//! cargo run --release -p umirope-ffi --example step_bench -- count METRIC ROPES FRAMES
//! ```
//!
//! `make -C examples/c bench` runs it beside the C bench, and
//! `examples/c/instructions.sh` counts both under callgrind.

use std::hint::black_box;
use std::time::Instant;

use umirope::{Config, End, Fx, Lut, Magnitude, MagnitudeLut, Manhattan, Metric, Octagonal, Rope, Vec2};

/// The rope the C ABI holds for metric `M`.
type FfiRope<M> = Rope<Fx, M, Lut<256, 1>, 16>;

const MAX_ROPES: usize = 64;

/// `pendulum_wide.ron`: pivot A locked at (160, 20), B at 30° on a 100 px
/// rope, gravity 0.25 px/frame², the Arc solve — the numbers of `bench.c`.
fn pendulum<M: Metric>() -> FfiRope<M> {
    let a = End::locked(Vec2::new(Fx::from_int(160), Fx::from_int(20)));
    let b = End::free(Vec2::new(Fx::from_int(210), Fx::from_bits(6_986_264)));
    let cfg = Config::default().with_gravity(Vec2::new(Fx::ZERO, Fx::from_bits(16384))).with_solve(umirope::Solve::Arc);
    Rope::new(a, b, Fx::from_int(100), cfg).expect("the bench rope is valid")
}

#[inline(never)]
fn run<M: Metric>(ropes: &mut [FfiRope<M>], frames: u64) {
    for _ in 0..frames {
        for r in black_box(&mut *ropes).iter_mut() {
            r.step();
        }
    }
}

/// Best of 7 runs of about 2M rope-steps each, ns a rope-step.
fn bench<M: Metric>(n: usize) -> f64 {
    let frames = 2_000_000 / n as u64;
    let mut ropes = vec![pendulum::<M>(); n];
    run(&mut ropes, frames / 4);
    let mut best = f64::INFINITY;
    for _ in 0..7 {
        ropes.fill(pendulum::<M>());
        let t = Instant::now();
        run(&mut ropes, frames);
        best = best.min(t.elapsed().as_nanos() as f64 / (frames as f64 * n as f64));
    }
    black_box(&ropes);
    best
}

fn count<M: Metric>(n: usize, frames: u64) {
    let mut ropes = vec![pendulum::<M>(); n];
    run(&mut ropes, frames);
    black_box(&ropes);
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if let [mode, metric, n, frames] = args.as_slice()
        && mode == "count"
    {
        let n: usize = n.parse().expect("ropes");
        assert!((1..=MAX_ROPES).contains(&n), "ropes in [1, {MAX_ROPES}]");
        let frames: u64 = frames.parse().expect("frames");
        match metric.as_str() {
            "0" => count::<Magnitude>(n, frames),
            "1" => count::<MagnitudeLut<256, 1>>(n, frames),
            "2" => count::<Manhattan>(n, frames),
            "3" => count::<Octagonal>(n, frames),
            m => panic!("metric {m}: 0..=3"),
        }
        return;
    }
    println!("# side metric ropes ns_per_rope_step");
    type Bench = fn(usize) -> f64;
    let table: [(&str, Bench); 4] = [
        ("magnitude", bench::<Magnitude>),
        ("magnitude-rsqrt", bench::<MagnitudeLut<256, 1>>),
        ("manhattan", bench::<Manhattan>),
        ("octagonal", bench::<Octagonal>),
    ];
    for (name, f) in table {
        for n in [1, 4, 64] {
            println!("rust {name} {n} {:.2}", f(n));
        }
    }
}
