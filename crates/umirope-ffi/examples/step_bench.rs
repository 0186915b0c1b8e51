//! The Rust side of the C ABI's step bench (`examples/c/bench.c`): the same
//! ropes, stepped through the Rust API (`Rope::step` on each rope of an
//! array, the loop `umirope_step_all` runs), timed the same way.
//!
//! ```text
//! cargo run --release -p umirope-ffi --example step_bench
//! cargo run --release -p umirope-ffi --example step_bench -- count VARIANT ROPES FRAMES
//! cargo run --release -p umirope-ffi --example step_bench -- interleaved
//! cargo run --release -p umirope-ffi --example step_bench -- wrap c|cached|unchecked|rust FRAMES
//! ```
//!
//! `wrap` runs `FRAMES` wrapping frames of `examples/c/wrap.c`'s first rope
//! (a lure swinging round its level) through the C ABI's
//! `umirope_wrap_step` (`c`), its `umirope_wrap_step_cached` with a
//! `UmiropeWrapCache` beside the rope (`cached`), or the core's
//! `WrapRope::step` (`rust`), and nothing else: for instruction counts
//! under callgrind.
//!
//! `interleaved` times the C ABI's `umirope_step_all` and
//! `umirope_step_all_unchecked` (called from here, on storages set up
//! through the C ABI) and the Rust API's `Rope::step` on the same ropes in
//! one process, in turn, so that the machine's load falls on all three
//! alike: best of 7 of each, ns a rope-step, and the two ratios to Rust.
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
    Variant::MagnitudeNr1,
    Variant::Rsqrt256Nr1,
    Variant::Rsqrt256Folded,
    Variant::OctagonalNr1,
    Variant::ManhattanNr1,
    Variant::ManhattanNr0,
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

/// The bench's ropes as C storages (`bench.c`'s `setup`).
fn c_ropes(v: Variant, n: usize) -> Vec<umirope_ffi::UmiropeRope> {
    use umirope_ffi::*;
    (0..n)
        .map(|_| {
            // SAFETY: the storage is a live local, zeroed, of the right size
            let mut r: UmiropeRope = unsafe { core::mem::zeroed() };
            let d = UmiropeRopeDesc {
                a: UmiropeEnd {
                    pos: UmiropeVec2 { x: 160 << 16, y: 20 << 16 },
                    vel: UmiropeVec2::default(),
                    locked: 1,
                },
                b: UmiropeEnd {
                    pos: UmiropeVec2 { x: 210 << 16, y: 6_986_264 },
                    vel: UmiropeVec2::default(),
                    locked: 0,
                },
                length: 100 << 16,
                variant: v.id(),
            };
            // SAFETY: pointers to live locals
            unsafe {
                assert_eq!(umirope_rope_init(&mut r, &d), UmiropeStatus::Ok);
                assert_eq!(umirope_set_gravity(&mut r, UmiropeVec2 { x: 0, y: 16384 }), UmiropeStatus::Ok);
                assert_eq!(umirope_set_solve_arc(&mut r), UmiropeStatus::Ok);
            }
            r
        })
        .collect()
}

/// A C ABI batch step: `umirope_step_all` or `umirope_step_all_unchecked`.
type StepAll = unsafe extern "C" fn(*mut umirope_ffi::UmiropeRope, usize) -> umirope_ffi::UmiropeStatus;

#[inline(never)]
fn run_c(step_all: StepAll, ropes: &mut [umirope_ffi::UmiropeRope], frames: u64) {
    for _ in 0..frames {
        let r = black_box(&mut *ropes);
        // SAFETY: `r` is a live array of initialised storages
        let st = unsafe { step_all(r.as_mut_ptr(), r.len()) };
        assert_eq!(st, umirope_ffi::UmiropeStatus::Ok);
    }
}

/// The C ABI's two batch steps and the Rust API, in turn in this process:
/// best of 7 each, ns a rope-step (checked, unchecked, Rust).
fn interleaved<M: Metric, R: Recip>(v: Variant, n: usize) -> [f64; 3] {
    let frames = 2_000_000 / n as u64;
    let mut best = [f64::INFINITY; 3];
    let sides: [StepAll; 2] = [umirope_ffi::umirope_step_all, umirope_ffi::umirope_step_all_unchecked];
    let mut r = vec![pendulum::<M, R>(); n];
    for step_all in sides {
        run_c(step_all, &mut c_ropes(v, n), frames / 4);
    }
    run(&mut r, frames / 4);
    for _ in 0..7 {
        for (k, step_all) in sides.into_iter().enumerate() {
            let mut c = c_ropes(v, n);
            let t = Instant::now();
            run_c(step_all, &mut c, frames);
            best[k] = best[k].min(t.elapsed().as_nanos() as f64 / (frames as f64 * n as f64));
            black_box(&c);
        }
        r.fill(pendulum::<M, R>());
        let t = Instant::now();
        run(&mut r, frames);
        best[2] = best[2].min(t.elapsed().as_nanos() as f64 / (frames as f64 * n as f64));
    }
    black_box(&r);
    best
}

/// How `wrap_count` steps the rope.
#[derive(Clone, Copy, PartialEq, Eq)]
enum WrapSide {
    /// `umirope_wrap_step`.
    C,
    /// `umirope_wrap_step_cached`.
    Cached,
    /// `umirope_wrap_step_unchecked`.
    Unchecked,
    /// `WrapRope::step`.
    Rust,
}

/// `wrap.c`'s first rope round its level, `frames` frames, through the C
/// ABI (with a cache or without) or the core.
fn wrap_count(side: WrapSide, frames: u64) {
    use umirope::wrap::{ArrayScenery, Buffers, Corner, Polyline, Rect, Shapes, WrapRope};
    use umirope_ffi::*;
    let px = |x: i32, y: i32| UmiropeVec2 { x: x << 16, y: y << 16 };
    let p = |v: UmiropeVec2| Vec2::new(Fx::from_bits(v.x), Fx::from_bits(v.y));
    let boxes = [UmiropeBox { min: px(110, 60), max: px(140, 80) }];
    let triangle = [px(40, 120), px(70, 150), px(20, 150)];
    let wall = [px(160, 100), px(190, 120), px(195, 170)];
    if side != WrapSide::Rust {
        let polygons = [UmiropePolygon { points: triangle.as_ptr(), count: 3 }];
        let polylines = [UmiropePolyline { points: wall.as_ptr(), count: 3, closed: 0 }];
        let desc = UmiropeSceneryDesc {
            boxes: boxes.as_ptr(),
            box_count: 1,
            polygons: polygons.as_ptr(),
            polygon_count: 1,
            polylines: polylines.as_ptr(),
            polyline_count: 1,
            cell_log2: 5,
        };
        let mut memory = vec![0u64; 256];
        // SAFETY: every pointer is to a live local that outlives its use
        unsafe {
            let mut scenery: UmiropeScenery = core::mem::zeroed();
            let st = umirope_scenery_init(&mut scenery, &desc, memory.as_mut_ptr(), memory.len());
            assert_eq!(st, UmiropeStatus::Ok);
            let mut r: UmiropeRope = core::mem::zeroed();
            let d = UmiropeRopeDesc {
                a: UmiropeEnd { pos: px(100, 0), vel: UmiropeVec2::default(), locked: 1 },
                b: UmiropeEnd { pos: px(20, 100), vel: px(2, 0), locked: 0 },
                length: 128 << 16,
                variant: Variant::MagnitudeNr1.id(),
            };
            assert_eq!(umirope_rope_init(&mut r, &d), UmiropeStatus::Ok);
            assert_eq!(umirope_set_gravity(&mut r, UmiropeVec2 { x: 0, y: 16384 }), UmiropeStatus::Ok);
            assert_eq!(umirope_set_solve_rigid(&mut r), UmiropeStatus::Ok);
            let mut cache: UmiropeWrapCache = core::mem::zeroed();
            for _ in 0..frames {
                let st = match side {
                    WrapSide::Cached => {
                        umirope_wrap_step_cached(black_box(&mut r), &scenery, &mut cache, core::ptr::null_mut())
                    }
                    WrapSide::Unchecked => {
                        umirope_wrap_step_unchecked(black_box(&mut r), &scenery, &mut cache, core::ptr::null_mut())
                    }
                    _ => umirope_wrap_step(black_box(&mut r), &scenery, core::ptr::null_mut()),
                };
                assert_eq!(st, UmiropeStatus::Ok);
            }
            black_box(&r);
            black_box(&cache);
        }
    } else {
        let rects = [Rect { min: p(boxes[0].min), max: p(boxes[0].max) }];
        let tri = triangle.map(p);
        let polygons: [&[Vec2<Fx>]; 1] = [&tri];
        let w = wall.map(p);
        let polylines = [Polyline { points: &w, closed: false }];
        let shapes = Shapes { boxes: &rects, polygons: &polygons, polylines: &polylines };
        let sizes = ArrayScenery::sizes(&shapes, 5).expect("the level");
        let (mut corners, mut cells, mut entries) =
            (vec![Corner::default(); sizes.corners], vec![0; sizes.cells], vec![0; sizes.entries]);
        let buffers = Buffers { corners: &mut corners, cells: &mut cells, entries: &mut entries };
        let scenery = ArrayScenery::new(shapes, buffers, 5).expect("the level");
        let cfg = Config::rigid().with_gravity(Vec2::new(Fx::ZERO, Fx::from_bits(16384)));
        let a = End::locked(p(px(100, 0)));
        let b = End::free(p(px(20, 100))).with_velocity(p(px(2, 0)));
        let rope: FfiRope<umirope::Magnitude, umirope::Lut<256, 1>> = Rope::new(a, b, Fx::from_int(128), cfg).unwrap();
        let mut r = WrapRope::try_new(rope).unwrap();
        for _ in 0..frames {
            black_box(&mut r).step(&scenery, |e| {
                black_box(e);
            });
        }
        black_box(&r);
    }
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
    if let [mode, side, frames] = args.as_slice()
        && mode == "wrap"
    {
        let side = match side.as_str() {
            "c" => WrapSide::C,
            "cached" => WrapSide::Cached,
            "unchecked" => WrapSide::Unchecked,
            "rust" => WrapSide::Rust,
            _ => panic!("wrap c|cached|unchecked|rust FRAMES"),
        };
        wrap_count(side, frames.parse().expect("frames"));
        return;
    }
    if let [mode] = args.as_slice()
        && mode == "interleaved"
    {
        println!(
            "# variant ropes checked_ns unchecked_ns rust_ns checked/rust unchecked/rust \
             (best of 7 each, in turn, one process)"
        );
        for v in BENCHED {
            for n in [1, 4, 64] {
                let [c, u, r] = with_variant!(v, M, R => interleaved::<M, R>(v, n));
                println!("{} {n} {c:.2} {u:.2} {r:.2} {:.3} {:.3}", v.name().replace(' ', "-"), c / r, u / r);
            }
        }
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
