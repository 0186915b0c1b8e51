#![allow(missing_docs)] // criterion_group! generates an undocumented fn
//! Wrapping against scenery of 100, 1,000 and 10,000 corners (and none),
//! on the parry scenery (BVH) and on the core's array scenery (uniform
//! grid of 32 px cells over caller-owned memory), beside the plain step:
//! the swing of `pendulum_wide.ron` (pivot (160, 20), L = 100 px, 30°,
//! g = 0.25 px/frame², rigid solve, 16.16 with the exact square root and
//! the 256-entry reciprocal table) through a field of 6×6 px boxes on a
//! 40 px grid.
//!
//! The field is the `n / 4` grid cells nearest the pivot, so every size has
//! the same boxes around the swing (the 100-corner field already covers a
//! radius of about 110 px) and differs only in how many lie farther away:
//! the timing shows what the BVH costs as the scenery grows, with the same
//! wraps and unwraps each time. Boxes the rope's starting segment crosses,
//! or that hold the pivot, are left out (a rope must start outside the
//! scenery). Each measurement steps a copy of the rope 100 frames: figures
//! are per 100 steps.
//!
//! `cargo bench --bench wrap`: `plain` is the core rope's own step (no
//! wrapping layer), `parry/N` and `array/N` the wrapping step on N corners.
//!
//! Instruction counts (load-proof): `UMIROPE_WRAP_CASE=<name>` runs only
//! that case's 100 frames, 100 times, in [`counted`], with no criterion, so
//! callgrind can count just those:
//!
//! ```text
//! cargo bench --bench wrap --no-run
//! UMIROPE_WRAP_CASE="array/100 corners" valgrind --tool=callgrind \
//!     --toggle-collect='*counted*' target/release/deps/wrap-<hash>
//! ```
//!
//! (divide the `Collected` count by 10,000 for instructions per step).
//!
//! Two long swings on the 100- and 10,000-corner fields are counted the
//! same way, over frames 200..2200 (the first 200 frames run before
//! counting): `steady` (the rigid 30° swing above, 53 events in those
//! frames) and `dense` (an `Arc` swing from 60°, which wraps and unwraps
//! about three times as often). `UMIROPE_WRAP_CASE="steady/array/100
//! corners"` counts one; `steady/plain` and `dense/plain` are the core's
//! plain step on the same swing. `scripts/wrap-instructions.sh` writes the
//! table of all of them. `UMIROPE_WRAP_CASE=interleaved` times the steady
//! swing's plain and wrapping steps (array scenery, 100 corners) in turn
//! in one process and prints their ratio.

use std::hint::black_box;

use criterion::{Criterion, criterion_group};
use umirope::wrap::{ArrayScenery, Buffers, Corner, Rect, SceneryQuery, Shapes};
use umirope::{Config, End, Fx, FxRope, Solve, Vec2};
use umirope_harness::num::SimReal;
use umirope_wrap::{Event, Scenery, Shape, WrapRope};

const STEPS: usize = 100;
const PITCH: i32 = 40;
const SIZE: i32 = 6;
const PIVOT: (i32, i32) = (160, 20);

/// Does the segment `p`–`q` (px) touch the box at `(x0, y0)`–`(x1, y1)`?
/// (A sampled test: the segment is 100 px and the box 6 px, so 1/8 px
/// steps cannot miss it.)
fn crosses(p: (f64, f64), q: (f64, f64), x0: i32, y0: i32, x1: i32, y1: i32) -> bool {
    (0..=800).any(|k| {
        let t = f64::from(k) / 800.0;
        let (x, y) = (p.0 + (q.0 - p.0) * t, p.1 + (q.1 - p.1) * t);
        x >= f64::from(x0) - 1.0 && x <= f64::from(x1) + 1.0 && y >= f64::from(y0) - 1.0 && y <= f64::from(y1) + 1.0
    })
}

fn start() -> (f64, f64) {
    start_at(30.0)
}

/// The free end `degrees` off straight down, 100 px from the pivot.
fn start_at(degrees: f64) -> (f64, f64) {
    let th = degrees.to_radians();
    (f64::from(PIVOT.0) + 100.0 * th.sin(), f64::from(PIVOT.1) + 100.0 * th.cos())
}

/// The `corners / 4` boxes nearest the pivot.
fn field(corners: usize) -> Vec<Shape> {
    let (p, q) = ((f64::from(PIVOT.0), f64::from(PIVOT.1)), start());
    let r = 80;
    let mut cells: Vec<(i64, i32, i32)> = Vec::new();
    for j in -r..=r {
        for i in -r..=r {
            // cells centred half a pitch off the pivot, so it sits between boxes
            let (cx, cy) = (PIVOT.0 + PITCH / 2 + i * PITCH, PIVOT.1 + PITCH / 2 + j * PITCH);
            let (dx, dy) = (i64::from(cx - PIVOT.0), i64::from(cy - PIVOT.1));
            cells.push((dx * dx + dy * dy, cx, cy));
        }
    }
    cells.sort_unstable();
    cells
        .into_iter()
        .map(|(_, cx, cy)| (cx - SIZE / 2, cy - SIZE / 2, cx + SIZE / 2, cy + SIZE / 2))
        .filter(|&(x0, y0, x1, y1)| !crosses(p, q, x0, y0, x1, y1))
        .take(corners / 4)
        .map(|(x0, y0, x1, y1)| Shape::rect(x0, y0, x1, y1))
        .collect()
}

fn rope() -> WrapRope<umirope::Magnitude, umirope::Lut<256, 1>, 64> {
    rope_from(30.0, Solve::Rigid)
}

/// The bench's rope, its free end `degrees` off straight down, with `solve`.
fn rope_from(degrees: f64, solve: Solve<Fx>) -> WrapRope<umirope::Magnitude, umirope::Lut<256, 1>, 64> {
    let n = |x: f64| Fx::from_f64(x).expect("in range");
    let (x, y) = start_at(degrees);
    let cfg = Config::rigid().with_solve(solve).with_gravity(Vec2::new(Fx::ZERO, n(0.25)));
    let r = FxRope::<64>::new(
        End::locked(Vec2::from_ints(PIVOT.0, PIVOT.1)),
        End::free(Vec2::new(n(x), n(y))),
        n(100.0),
        cfg,
    )
    .expect("valid rope");
    WrapRope::new(r)
}

type BenchRope = WrapRope<umirope::Magnitude, umirope::Lut<256, 1>, 64>;

/// Runs `start` for [`STEPS`] frames, `REPEAT` times: what callgrind counts.
const REPEAT: usize = 100;

#[inline(never)]
fn counted(mut step: impl FnMut()) {
    for _ in 0..REPEAT * STEPS {
        step();
    }
}

/// The long swings' frames before counting, and counted.
const SKIP: usize = 200;
const LONG: usize = 2000;

/// Runs `step` for [`LONG`] frames: what callgrind counts for a long swing.
#[inline(never)]
fn counted_long(mut step: impl FnMut()) {
    for _ in 0..LONG {
        step();
    }
}

/// The long swings: name, start angle, solve.
const SWINGS: [(&str, f64, Solve<Fx>); 2] = [("steady", 30.0, Solve::Rigid), ("dense", 60.0, Solve::Arc)];

/// Counts `UMIROPE_WRAP_CASE` if it names a long swing of `start` on
/// `scenery` (`name` the scenery part), and prints its events to stderr.
fn long_on(name: &str, start: BenchRope, swing: &str, scenery: &impl SceneryQuery) {
    if only().as_deref() != Some(&format!("{swing}/{name}")) {
        return;
    }
    let mut r = start;
    for _ in 0..SKIP {
        r.step(scenery, |_| {});
    }
    let mut events = 0u32;
    if std::env::var_os("SCRATCH_HASH").is_some() {
        use std::hash::{Hash, Hasher};
        let mut h = std::collections::hash_map::DefaultHasher::new();
        for _ in 0..20_000 {
            r.step(scenery, |e| { events += 1; format!("{e:?}").hash(&mut h); });
            r.hash(&mut h);
        }
        println!("{swing}/{name}: hash {:016x} events {events}", h.finish());
        return;
    }
    counted_long(|| {
        r.step(scenery, |e| {
            events += u32::from(matches!(e, Event::Wrapped { .. } | Event::Unwrapped { .. }));
            black_box(e);
        });
    });
    eprintln!("{swing}/{name}: {events} events in frames {SKIP}..{}", SKIP + LONG);
    black_box(r);
}

/// The case `UMIROPE_WRAP_CASE` names, if any.
fn only() -> Option<String> {
    std::env::var("UMIROPE_WRAP_CASE").ok()
}

/// Counts what the timed frames do, once, and times them.
fn bench_on(c: &mut Criterion, name: &str, start: BenchRope, scenery: &impl SceneryQuery) {
    if let Some(case) = only() {
        if case == name {
            let mut r = start;
            let mut k = 0;
            counted(|| {
                if k % STEPS == 0 {
                    r = start;
                }
                k += 1;
                r.step(scenery, |e| {
                    black_box(e);
                });
            });
            black_box(r);
        }
        return;
    }
    let (mut wraps, mut unwraps, mut other) = (0, 0, 0);
    let mut r = start;
    for _ in 0..STEPS {
        r.step(scenery, |e| match e {
            Event::Wrapped { .. } => wraps += 1,
            Event::Unwrapped { .. } => unwraps += 1,
            _ => other += 1,
        });
    }
    eprintln!(
        "{name}: {wraps} wraps, {unwraps} unwraps, {other} other events in {STEPS} frames ({} points at the end)",
        r.rope().points().len()
    );
    c.bench_function(name, |b| {
        b.iter(|| {
            let mut r = start;
            for _ in 0..STEPS {
                r.step(scenery, |e| {
                    black_box(e);
                });
            }
            black_box(r)
        })
    });
}

/// The array scenery's cells: 32 px.
const CELL_LOG2: u8 = 5;

fn wrap(c: &mut Criterion) {
    let start = rope();
    let plain = *start.rope();
    for (swing, degrees, solve) in SWINGS {
        if only().as_deref() == Some(&format!("{swing}/plain")) {
            let mut r = *rope_from(degrees, solve).rope();
            for _ in 0..SKIP {
                r.step();
            }
            counted_long(|| r.step());
            black_box(r);
        }
    }
    if let Some(case) = only() {
        if case == "plain" {
            let mut r = plain;
            let mut k = 0;
            counted(|| {
                if k % STEPS == 0 {
                    r = plain;
                }
                k += 1;
                r.step();
            });
            black_box(r);
        }
    } else {
        c.bench_function("plain", |b| {
            b.iter(|| {
                let mut r = plain;
                for _ in 0..STEPS {
                    r.step();
                }
                black_box(r)
            })
        });
    }
    for corners in [0usize, 100, 1_000, 10_000] {
        let shapes = field(corners);
        let scenery = Scenery::new(shapes.clone()).expect("valid scenery");
        assert_eq!(scenery.corners().len(), corners, "every box corner is convex");
        bench_on(c, &format!("parry/{corners} corners"), start, &scenery);
        for (swing, degrees, solve) in SWINGS {
            long_on(&format!("parry/{corners} corners"), rope_from(degrees, solve), swing, &scenery);
        }
        with_array(&shapes, |array| {
            bench_on(c, &format!("array/{corners} corners"), start, array);
            for (swing, degrees, solve) in SWINGS {
                long_on(&format!("array/{corners} corners"), rope_from(degrees, solve), swing, array);
            }
        });
    }
}

/// Runs `f` on the array scenery of the field `shapes`.
fn with_array<T>(shapes: &[Shape], f: impl FnOnce(&ArrayScenery<'_>) -> T) -> T {
    let boxes: Vec<Rect> = shapes
        .iter()
        .map(|s| match s {
            Shape::Box { min, max } => Rect { min: *min, max: *max },
            _ => unreachable!("the field is boxes"),
        })
        .collect();
    let shapes = Shapes { boxes: &boxes, ..Shapes::default() };
    let sizes = ArrayScenery::sizes(&shapes, CELL_LOG2).expect("valid shapes");
    let mut k = vec![Corner::default(); sizes.corners];
    let (mut cells, mut entries) = (vec![0u32; sizes.cells], vec![0u32; sizes.entries]);
    let buffers = Buffers { corners: &mut k, cells: &mut cells, entries: &mut entries };
    f(&ArrayScenery::new(shapes, buffers, CELL_LOG2).expect("valid scenery"))
}

/// `UMIROPE_WRAP_CASE=interleaved`: the steady swing's frames 200..2200,
/// the core's plain step against the wrapping step on the array scenery
/// of 100 corners, timed in turn in one process (21 rounds, each row the
/// fastest of 3 runs); prints the medians and the median of the per-round
/// ratios, as a Markdown table.
fn interleaved() {
    use std::time::Instant;
    let (_, degrees, solve) = SWINGS[0];
    let mut wrap = rope_from(degrees, solve);
    let mut plain = *wrap.rope();
    with_array(&field(100), |array| {
        for _ in 0..SKIP {
            wrap.step(array, |_| {});
            plain.step();
        }
        let (wrap0, plain0) = (wrap, plain);
        let best = |f: &mut dyn FnMut()| {
            (0..3)
                .map(|_| {
                    let t = Instant::now();
                    f();
                    t.elapsed().as_secs_f64() * 1e9 / LONG as f64
                })
                .fold(f64::INFINITY, f64::min)
        };
        let (mut ps, mut ws, mut rs) = (Vec::new(), Vec::new(), Vec::new());
        for _ in 0..21 {
            let p = best(&mut || {
                let mut r = plain0;
                for _ in 0..LONG {
                    r.step();
                }
                black_box(r);
            });
            let w = best(&mut || {
                let mut r = wrap0;
                for _ in 0..LONG {
                    r.step(array, |e| {
                        black_box(e);
                    });
                }
                black_box(r);
            });
            ps.push(p);
            ws.push(w);
            rs.push(w / p);
        }
        let median = |v: &mut Vec<f64>| {
            v.sort_by(f64::total_cmp);
            v[v.len() / 2]
        };
        let (p, w, r) = (median(&mut ps), median(&mut ws), median(&mut rs));
        println!("| step (steady swing, frames {SKIP}..{}) | ns/step | × the plain step |", SKIP + LONG);
        println!("|---|---:|---:|");
        println!("| the core's plain step | {p:.2} | 1.00 |");
        println!("| wrapping, array scenery, 100 corners | {w:.2} | {r:.2} |");
    });
}

criterion_group!(benches, wrap);

fn main() {
    if only().as_deref() == Some("interleaved") {
        interleaved();
        return;
    }
    if only().is_some() {
        // one case, counted, no criterion
        wrap(&mut Criterion::default());
        return;
    }
    benches();
    Criterion::default().configure_from_args().final_summary();
}
