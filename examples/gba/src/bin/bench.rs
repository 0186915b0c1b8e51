//! The cycle bench: what one rope step costs on the GBA's CPU, timed by
//! its own hardware timers, for every variant of the core.
//!
//! The clock is TM0 at the CPU clock (prescaler 1, 16.78 MHz) cascaded
//! into TM1 (count-up): a 32-bit cycle counter. An interval's cost is
//!
//! ```text
//! cycles = (TM1 << 16 | TM0) − overhead
//! ```
//!
//! where `overhead` is the median reading of an empty interval (starting
//! and stopping the timers). Each case times `STEPS` consecutive steps one
//! by one and prints the median, mean, least and most of them.
//!
//! The cases, for every row of [`Variant::ALL`]:
//!
//! - `taut-arc`: a 30° pendulum (hand locked at (160, 20), end B free,
//!   L = 100 px, gravity (0, 0.25) px/frame², Arc solve), warmed up
//!   `WARMUP` frames. Only steps that solved are kept (B is not where
//!   Verlet alone puts it, `pos + (pos − prev) + g`): a table metric's
//!   rope is slack some frames of the swing, and those are the `slack`
//!   case's cost. It runs until `STEPS` taut steps are timed, at most
//!   `4·STEPS` frames.
//! - `slack`: the same rope with L = 1000 px and B 50 px under the hand at
//!   rest: it falls the whole time and never reaches its length (the
//!   slack test ends every frame, no solve).
//!
//! and for the default variant, the folded table and the cheapest one:
//!
//! - `wrap-100`: `umirope::wrap::WrapRope` on an [`ArrayScenery`] (32 px
//!   cells) of the 25 boxes nearest the hand (100 corners), the field of
//!   the host's wrapping bench (`benches/wrap.rs`: 6×6 px boxes on a 40 px
//!   grid, cells centred half a pitch off the hand, no box the starting
//!   segment crosses), the 30° Rigid swing of that bench, its first
//!   `STEPS` frames from rest (every frame kept: wraps and unwraps are
//!   part of the cost).
//!
//! Output, one line a measurement on mGBA's debug log, then `done`:
//!
//! ```text
//! cycles isa=<thumb|arm> case=<case> median=<n> mean=<n> min=<n> max=<n> steps=<n> frames=<n> variant=<Variant::name()>
//! ```
//!
//! and before each variant's cases `types metric=<type> recip=<type>
//! variant=<name>`. `frames` is how many steps ran to time `steps` of them. Where the code
//! sits (ROM or IWRAM) is the linker's choice; `scripts/gba-report.sh`
//! reads it from the ELF.

#![no_std]
#![no_main]

extern crate alloc;

use alloc::vec;
use alloc::vec::Vec;
use core::any::type_name;
use core::hint::black_box;

use agb::timer::{Divider, Timer};
use umirope::wrap::{ArrayScenery, Buffers, Corner, Rect, Shapes, WrapRope};
use umirope::{Config, End, Fx, Metric, Recip, Rope, Solve, Variant, Vec2, fx, with_variant};

/// Steps timed a case (a power of two: the mean is a shift).
const STEPS: usize = 64;
/// Frames run before a taut case is timed.
const WARMUP: usize = 8;
/// The hand (px).
const HAND: (i32, i32) = (160, 20);
/// End B 30° off the vertical, 100 px from the hand: (160 + 100 sin 30°, 20 + 100 cos 30°).
const SWING_B: (Fx, Fx) = (fx!(210), fx!(106.6025));
/// The wrap field: box size and pitch (px), and how many boxes.
const BOX: i32 = 6;
const PITCH: i32 = 40;
const BOXES: usize = 25;
/// The array scenery's cells: 32 px.
const CELL_LOG2: u8 = 5;
/// Points a rope may hold (the wrap case's corners).
const CAP: usize = 16;

/// TM0 (prescaler 1) cascaded into TM1: a 32-bit count of CPU cycles.
struct Clock {
    lo: Timer,
    hi: Timer,
}

impl Clock {
    fn new(mut lo: Timer, mut hi: Timer) -> Self {
        // reload 0 on both: each counts the full 65,536 before it wraps
        lo.set_enabled(false).set_cascade(false).set_divider(Divider::Divider1).set_overflow_amount(0);
        hi.set_enabled(false).set_cascade(true).set_divider(Divider::Divider1).set_overflow_amount(0);
        Self { lo, hi }
    }

    /// Restarts the count from 0 (enabling a timer loads its reload value).
    #[inline(always)]
    fn start(&mut self) {
        self.lo.set_enabled(false);
        self.hi.set_enabled(false);
        self.hi.set_enabled(true);
        self.lo.set_enabled(true);
    }

    /// Stops TM0 (TM1 then cannot move) and reads both.
    #[inline(always)]
    fn stop(&mut self) -> u32 {
        self.lo.set_enabled(false);
        (u32::from(self.hi.value()) << 16) | u32::from(self.lo.value())
    }

    /// `STEPS` intervals of `f`, one by one, each less `overhead`, keeping
    /// those for which `f` returns true; at most `4·STEPS` tries. Also
    /// returns how many it ran.
    #[inline(always)]
    fn sample(&mut self, overhead: u32, mut f: impl FnMut() -> bool) -> Option<(Stats, usize)> {
        let mut c = [0u32; STEPS];
        let (mut kept, mut ran) = (0, 0);
        while kept < STEPS && ran < 4 * STEPS {
            self.start();
            let keep = f();
            let t = self.stop();
            ran += 1;
            if keep {
                c[kept] = t.saturating_sub(overhead);
                kept += 1;
            }
        }
        (kept == STEPS).then(|| (Stats::of(c), ran))
    }
}

/// The median, mean, least and most of a case's intervals (cycles).
struct Stats {
    median: u32,
    mean: u32,
    min: u32,
    max: u32,
}

impl Stats {
    fn of(mut c: [u32; STEPS]) -> Self {
        c.sort_unstable();
        let sum: u32 = c.iter().sum();
        Self { median: c[STEPS / 2], mean: sum >> STEPS.trailing_zeros(), min: c[0], max: c[STEPS - 1] }
    }
}

/// Prints one measurement line (see the module doc).
fn report(case: &str, v: Variant, s: Option<(Stats, usize)>) {
    let isa = if cfg!(target_feature = "thumb-mode") { "thumb" } else { "arm" };
    let Some((s, frames)) = s else {
        agb::println!("error case={case} variant={}: fewer than {STEPS} steps to time", v.name());
        return;
    };
    agb::println!(
        "cycles isa={isa} case={case} median={} mean={} min={} max={} steps={STEPS} frames={frames} variant={}",
        s.median,
        s.mean,
        s.min,
        s.max,
        v.name()
    );
}

fn swing_config(solve: Solve<Fx>) -> Config<Fx> {
    Config::default().with_solve(solve).with_gravity(Vec2::new(fx!(0), fx!(0.25)))
}

fn hand() -> End<Fx> {
    End::locked(Vec2::from_ints(HAND.0, HAND.1))
}

/// Did the step that took B from `before` to `after` solve? Verlet alone
/// puts it at `pos + (pos − prev) + g` (no clamp near the hand).
fn solved(before: End<Fx>, after: End<Fx>) -> bool {
    let g = Vec2::new(fx!(0), fx!(0.25));
    after.pos != before.pos + (before.pos - before.prev) + g
}

/// The `taut-arc` and `slack` cases of one variant, after a line naming
/// its types (what the report finds the variant's functions in the ELF by).
/// A function of its own (as [`wrap_case`]), so that the report can find it.
#[inline(never)]
fn rope_cases<M: Metric, R: Recip>(clock: &mut Clock, overhead: u32, v: Variant) {
    agb::println!("types metric={} recip={} variant={}", type_name::<M>(), type_name::<R>(), v.name());
    let b = End::free(Vec2::new(SWING_B.0, SWING_B.1));
    let Ok(mut taut) = Rope::<Fx, M, R, CAP>::new(hand(), b, fx!(100), swing_config(Solve::Arc)) else {
        agb::println!("error case=taut-arc variant={}: rope refused", v.name());
        return;
    };
    for _ in 0..WARMUP {
        taut.step();
    }
    let s = clock.sample(overhead, || {
        let before = *taut.b();
        black_box(&mut taut).step();
        solved(before, *taut.b())
    });
    report("taut-arc", v, s);

    let b = End::free(Vec2::from_ints(HAND.0, HAND.1 + 50));
    let Ok(mut slack) = Rope::<Fx, M, R, CAP>::new(hand(), b, fx!(1000), swing_config(Solve::Arc)) else {
        agb::println!("error case=slack variant={}: rope refused", v.name());
        return;
    };
    let s = clock.sample(overhead, || {
        black_box(&mut slack).step();
        true
    });
    report("slack", v, s);
}

/// Does the segment `p`–`q` (16.16 bits) touch the box `r` grown by 1 px?
/// Sampled at 1,024 points: the segment is 100 px and the box 6 px, so
/// steps under 1/8 px cannot miss it (the host bench's test, in integers).
fn crosses(p: (i64, i64), q: (i64, i64), r: &Rect) -> bool {
    let one = 1i64 << 16;
    let (x0, y0) = (i64::from(r.min.x.to_bits()) - one, i64::from(r.min.y.to_bits()) - one);
    let (x1, y1) = (i64::from(r.max.x.to_bits()) + one, i64::from(r.max.y.to_bits()) + one);
    (0..=1024i64).any(|k| {
        let (x, y) = (p.0 + (((q.0 - p.0) * k) >> 10), p.1 + (((q.1 - p.1) * k) >> 10));
        x >= x0 && x <= x1 && y >= y0 && y <= y1
    })
}

/// The `BOXES` boxes nearest the hand that the starting segment does not cross.
fn field() -> Vec<Rect> {
    let p = (i64::from(HAND.0) << 16, i64::from(HAND.1) << 16);
    let q = (i64::from(SWING_B.0.to_bits()), i64::from(SWING_B.1.to_bits()));
    // the 9×9 cells round the hand hold the nearest 25 with room to spare
    let mut cells: Vec<(i32, i32, i32)> = Vec::new();
    for j in -4..=4 {
        for i in -4..=4 {
            let (cx, cy) = (HAND.0 + PITCH / 2 + i * PITCH, HAND.1 + PITCH / 2 + j * PITCH);
            let (dx, dy) = (cx - HAND.0, cy - HAND.1);
            cells.push((dx * dx + dy * dy, cx, cy));
        }
    }
    cells.sort_unstable();
    cells
        .into_iter()
        .map(|(_, cx, cy)| Rect::from_ints(cx - BOX / 2, cy - BOX / 2, cx + BOX / 2, cy + BOX / 2))
        .filter(|r| !crosses(p, q, r))
        .take(BOXES)
        .collect()
}

/// The `wrap-100` case of one variant.
#[inline(never)]
fn wrap_case<M: Metric, R: Recip>(clock: &mut Clock, overhead: u32, v: Variant, scenery: &ArrayScenery<'_>) {
    let b = End::free(Vec2::new(SWING_B.0, SWING_B.1));
    let Ok(rope) = Rope::<Fx, M, R, CAP>::new(hand(), b, fx!(100), swing_config(Solve::Rigid)) else {
        agb::println!("error case=wrap-100 variant={}: rope refused", v.name());
        return;
    };
    let Ok(mut rope) = WrapRope::try_new(rope) else {
        agb::println!("error case=wrap-100 variant={}: rope starts in the scenery", v.name());
        return;
    };
    let mut events = 0u32;
    let s = clock.sample(overhead, || {
        wrap_step(black_box(&mut rope), scenery, &mut events);
        true
    });
    report("wrap-100", v, s);
    agb::println!("wrap variant={} events={events} points={}", v.name(), rope.rope().points().len());
}

/// One wrapping frame, counting its events: a function of its own, so that
/// the report can place what it reaches (the game's per-frame call) in IWRAM.
#[inline(never)]
fn wrap_step<M: Metric, R: Recip>(rope: &mut WrapRope<M, R, CAP>, scenery: &ArrayScenery<'_>, events: &mut u32) {
    rope.step(scenery, |_| *events += 1);
}

/// [`wrap_case`] for the named rows of the variant table only (one copy of
/// the wrapping layer each, where `with_variant!` would make one a row).
macro_rules! wrap_cases {
    ($clock:expr, $overhead:expr, $scenery:expr, $($row:ident),*) => {
        $(wrap_case::<umirope::variant::metric_of::$row, umirope::variant::recip_of::$row>(
            $clock, $overhead, Variant::$row, $scenery,
        );)*
    };
}

#[agb::entry]
fn main(mut gba: agb::Gba) -> ! {
    // SAFETY: this ROM plays no sound, so nothing else uses TM0 and TM1
    let timers = unsafe { gba.timers.all_timers() };
    let mut clock = Clock::new(timers.timer0, timers.timer1);
    let overhead = clock.sample(0, || true).map_or(0, |(s, _)| s.median);
    agb::println!("overhead cycles={overhead}");

    for v in Variant::ALL {
        with_variant!(v, M, R => rope_cases::<M, R>(&mut clock, overhead, v));
    }

    let boxes = field();
    let shapes = Shapes { boxes: &boxes, ..Shapes::default() };
    match ArrayScenery::sizes(&shapes, CELL_LOG2) {
        Ok(sizes) => {
            let mut corners = vec![Corner::default(); sizes.corners];
            let (mut cells, mut entries) = (vec![0u32; sizes.cells], vec![0u32; sizes.entries]);
            let buffers = Buffers { corners: &mut corners, cells: &mut cells, entries: &mut entries };
            match ArrayScenery::new(shapes, buffers, CELL_LOG2) {
                Ok(scenery) => {
                    agb::println!("scenery corners={}", scenery.corners().len());
                    wrap_cases!(&mut clock, overhead, &scenery, MagnitudeNr1, Rsqrt256Folded, ManhattanNr0);
                }
                Err(e) => agb::println!("error scenery: {e}"),
            }
        }
        Err(e) => agb::println!("error scenery: {e}"),
    }

    agb::println!("done");
    loop {
        agb::halt();
    }
}
