//! Instructions per rope step, for every core variant, as callgrind counts
//! them: the program behind `scripts/instructions.sh`.
//!
//! Each case (a variant in one setting) builds its rope, then runs it `N`
//! and, from the same start, `2N` steps, each run between two calls of
//! [`mark`]. Run under `valgrind --tool=callgrind --dump-before='*mark*'`,
//! every run becomes one profile dump; `(I(2N) − I(N)) / N` is then the cost
//! of a step with the set-up cancelled out, and the same figure for a call
//! of an empty function through the same loop (the `loop` case, printed
//! first) is the loop and call overhead that the script subtracts. A step is
//! called through a function pointer the compiler cannot see through, as a
//! game's frame loop would call it: its prologue and epilogue are counted.
//!
//! `cargo run --release -p umirope-harness --example instructions -- --list` prints
//! the cases in the order they run; without `--list` it runs them.
//!
//! The setting is `assets/scenes/pendulum_wide.ron`'s rope: a pivot locked
//! at (160, 20), the free end 100 px away at 30° from the vertical, at
//! rest, gravity 0.25 px/frame², no friction. `taut` swings it on its set
//! length (the solve runs every frame); `slack` gives it the longest set
//! length, 32767 px, which it never reaches (it falls to the domain's edge). With points, the pivot becomes the last of a zig-zag of
//! `n` pulleys 2 px apart and end A is locked 10 px beyond the first.

use std::hint::black_box;

use umirope::{Config, End, Fx, Lut, Magnitude, Metric, Recip, Rope, Solve, Variant, Vec2, fx, with_variant};

const CAP: usize = 16;
const N: u32 = 200;

/// Where callgrind dumps its counts (`--dump-before='*mark*'`).
#[inline(never)]
fn mark() {
    black_box(());
}

/// `n` calls of `f` on `rope`.
#[inline(never)]
fn run<T>(rope: &mut T, f: fn(&mut T), n: u32) {
    for _ in 0..n {
        f(black_box(&mut *rope));
    }
}

fn step<M: Metric, R: Recip>(r: &mut Rope<Fx, M, R, CAP>) {
    r.step();
}

fn nothing<T>(_: &mut T) {}

/// One measured case: `N` then `2N` calls from the same start.
fn measure<T: Copy>(rope: T, f: fn(&mut T)) {
    let f = black_box(f);
    let (mut once, mut twice) = (rope, rope);
    mark();
    run(&mut once, f, N);
    mark();
    run(&mut twice, f, 2 * N);
    mark();
    black_box((once, twice));
}

/// The settings of a variant, in column order.
const COLUMNS: [(&str, Solve<Fx>, usize, bool); 9] = [
    ("Arc taut", Solve::Arc, 0, false),
    ("Arc taut, 1 pt", Solve::Arc, 1, false),
    ("Arc taut, 8 pts", Solve::Arc, 8, false),
    ("Rigid taut", Solve::Rigid, 0, false),
    ("Rigid taut, 1 pt", Solve::Rigid, 1, false),
    ("Rigid taut, 8 pts", Solve::Rigid, 8, false),
    ("slack", Solve::Arc, 0, true),
    ("slack, 1 pt", Solve::Arc, 1, true),
    ("slack, 8 pts", Solve::Arc, 8, true),
];

fn pendulum<M: Metric, R: Recip>(solve: Solve<Fx>, points: usize, slack: bool) -> Rope<Fx, M, R, CAP> {
    let pivot = Vec2::new(fx!(160), fx!(20));
    let lure = End::free(Vec2::new(fx!(210), fx!(106.6025404)));
    let cfg = Config::default().with_gravity(Vec2::new(fx!(0), fx!(0.25))).with_solve(solve);
    let mut rope = if points == 0 {
        Rope::new(End::locked(pivot), lure, fx!(100), cfg)
    } else {
        let n = points as i32;
        let a = End::locked(pivot - Vec2::from_ints(2 * n + 10, 0));
        Rope::new(a, lure, fx!(100), cfg).and_then(|mut r| {
            for i in 0..n {
                r.push_back(pivot - Vec2::from_ints(2 * (n - 1 - i), (n - 1 - i) % 2))?;
            }
            r.set_length(r.measured_length())?;
            Ok(r)
        })
    }
    .expect("the pendulum builds");
    if slack {
        rope.set_length(umirope::rope::LENGTH_MAX).expect("in range");
    }
    rope
}

fn variant<M: Metric, R: Recip>(name: &str, list: bool) {
    for (column, solve, points, slack) in COLUMNS {
        if list {
            println!("{name}\t{column}");
        } else {
            measure(pendulum::<M, R>(solve, points, slack), step::<M, R>);
        }
    }
}

/// Every row of the core's variant table, in table order, each labelled
/// by its name ([`Variant::name`]).
fn variants(list: bool) {
    for v in Variant::ALL {
        with_variant!(v, M, R => variant::<M, R>(v.name(), list));
    }
}

/// The tables the minimal steps read, built by the core's own `const fn`s:
/// the folded reciprocal-square-root table of `MagnitudeFolded<256>`, the
/// reciprocal-square-root table of `MagnitudeLut<256, _>` and the
/// reciprocal table of `Lut<256, _>`.
static RSQRT_FOLDED: [(u32, u32); 256] = umirope::rsqrt::rsqrt_folded_table::<256>();
static RSQRT: [u16; 256] = umirope::rsqrt::rsqrt_table::<256>();
static RECIP: [u16; 256] = umirope::recip::recip_table::<256>();

/// The domain's bound, `2¹⁴ − 2⁻¹⁶` px, raw.
const LIM: i64 = (1 << 30) - 1;

/// Minimal hand-written 16.16 steps of the pendulum (end A locked at the
/// pivot, B free, gravity, no points), one per variant and solve: plain
/// integers, no generics, no plan, the same arithmetic as the core in the
/// same order (up to exact rewrites, such as `(t << 15)² >> 31 = t² >> 1`
/// for a 16-bit table entry `t`) — each trajectory is checked bit for bit
/// against the core's before it is measured. They keep what the core's
/// guarantees need on this rope (the domain clamp, the slack test on
/// squares where the metric has one, the snap onto the pivot, the ratio
/// clamped to 1) and leave out what this rope never reaches (the long-path
/// solve of a length past 32768 px, which they treat as slack; other lock
/// patterns). The locked end's `prev` is its position, so the Arc
/// direction `a.prev − b.prev` is `pivot − prev`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Minimal {
    pivot: [i32; 2],
    pos: [i32; 2],
    prev: [i32; 2],
    g: [i32; 2],
    len: i32,
}

impl Minimal {
    fn of<M: Metric, R: Recip>(r: &Rope<Fx, M, R, CAP>) -> Self {
        let v = |p: Vec2<Fx>| [p.x.to_bits(), p.y.to_bits()];
        let g = r.config().gravity.unwrap_or(Vec2::new(fx!(0), fx!(0)));
        Self { pivot: v(r.a().pos), pos: v(r.b().pos), prev: v(r.b().prev), g: v(g), len: r.length().to_bits() }
    }

    /// Verlet, `clamp(2·pos − prev + g)`: the new position, written to
    /// `pos` (an out-parameter: a returned array is packed into one
    /// register, which costs instructions); `prev ← pos`.
    #[inline(always)]
    fn verlet(&mut self, pos: &mut [i32; 2]) {
        for (k, p) in pos.iter_mut().enumerate() {
            let (x, q) = (i64::from(self.pos[k]), i64::from(self.prev[k]));
            *p = (2 * x - q + i64::from(self.g[k])).clamp(-LIM, LIM) as i32;
        }
        self.prev = self.pos;
    }

    /// The segment `pos − pivot` (B − A), each component exact (both are
    /// in the domain).
    #[inline(always)]
    fn span(&self, pos: [i32; 2]) -> [i32; 2] {
        [pos[0] - self.pivot[0], pos[1] - self.pivot[1]]
    }

    /// The slack test on squares: `|d|² ≤ t²`, `t = L − 2 ulp − L·2⁻ᵏ`.
    #[inline(always)]
    fn slack(&self, s: u64, k: u32) -> bool {
        let l = i64::from(self.len);
        let t = l - 2 - (l >> k);
        t > 0 && s <= (t * t) as u64
    }

    /// The Arc move: `pos + (pivot − prev)·k` (`k` the ratio in Q0.32,
    /// each component rounded to nearest), clamped into the domain.
    #[inline(always)]
    fn pull_arc(&mut self, mut pos: [i32; 2], k: i64) {
        for (c, p) in pos.iter_mut().enumerate() {
            let dir = i64::from(self.pivot[c] - self.prev[c]);
            *p = (i64::from(*p) + ((dir * k + (1 << 31)) >> 32)).clamp(-LIM, LIM) as i32;
        }
        self.pos = pos;
    }

    /// The ratio `excess / len` in Q0.32, clamped to 1, from an inverse
    /// `y` (Q1.31) with the shift `sh = shift − 16`.
    #[inline(always)]
    fn ratio(excess: i64, y: u64, sh: u32) -> i64 {
        ((excess as u64 * y) >> sh).min(1 << 32) as i64
    }

    /// `rsqrt256 folded` (`MagnitudeFolded<256>`), Arc.
    fn folded_arc(m: &mut Self) {
        let mut pos = [0i32; 2];
        for (k, p) in pos.iter_mut().enumerate() {
            let (x, q) = (i64::from(m.pos[k]), i64::from(m.prev[k]));
            *p = (2 * x - q + i64::from(m.g[k])).clamp(-LIM, LIM) as i32;
        }
        m.prev = m.pos;
        let d = [pos[0] - m.pivot[0], pos[1] - m.pivot[1]];
        let s = (i64::from(d[0]) * i64::from(d[0])) as u64 + (i64::from(d[1]) * i64::from(d[1])) as u64;
        let l = i64::from(m.len);
        let t = l - 2 - (l >> 14);
        if t > 0 && s <= (t * t) as u64 {
            m.pos = pos;
            return;
        }
        let e1 = (s | 1).leading_zeros();
        let odd = e1 & 1;
        let m1 = s << e1;
        let half_e = (e1 - odd) >> 1;
        let g = (m1 >> odd) >> 32;
        let (a, b) = RSQRT_FOLDED[(((m1 >> 56) as usize) ^ ((odd as usize) << 7)) & 255];
        let y = u64::from(a) - ((u64::from(b) * g) >> 31);
        let len = (((g * y) >> (29 + half_e)) + 1) >> 1;
        let excess = len as i64 - l;
        if len >= i32::MAX as u64 || excess <= 0 {
            m.pos = pos;
            return;
        }
        if excess >= len as i64 {
            m.pos = m.pivot;
            return;
        }
        let k = ((excess as u64 * y) >> (30 - half_e)).min(1 << 32) as i64;
        for (c, p) in pos.iter_mut().enumerate() {
            let dir = i64::from(m.pivot[c] - m.prev[c]);
            *p = (i64::from(*p) + ((dir * k + (1 << 31)) >> 32)).clamp(-LIM, LIM) as i32;
        }
        m.pos = pos;
    }

    /// `rsqrt256 folded`, Rigid: the move is along `pivot − pos`, which
    /// keeps the end between itself and the pivot (no clamp).
    fn folded_rigid(m: &mut Self) {
        let mut pos = [0i32; 2];
        m.verlet(&mut pos);
        let d = m.span(pos);
        let s = (i64::from(d[0]) * i64::from(d[0])) as u64 + (i64::from(d[1]) * i64::from(d[1])) as u64;
        if m.slack(s, 14) {
            m.pos = pos;
            return;
        }
        let (len, y, half_e) = Self::folded_root(s);
        let l = i64::from(m.len);
        let excess = len as i64 - l;
        if len >= i32::MAX as u64 || excess <= 0 {
            m.pos = pos;
            return;
        }
        if excess >= len as i64 {
            m.pos = m.pivot;
            return;
        }
        let k = Self::ratio(excess, y, 30 - half_e);
        for (p, dc) in pos.iter_mut().zip(d) {
            *p += ((-i64::from(dc) * k + (1 << 31)) >> 32) as i32;
        }
        m.pos = pos;
    }

    /// The folded root of `s = |d|²` (Q32.32): the raw 16.16 length
    /// (rounded), `y ≈ 1/√g` (Q1.31) and half the even normalising shift.
    #[inline(always)]
    fn folded_root(s: u64) -> (u64, u64, u32) {
        let e1 = (s | 1).leading_zeros();
        let odd = e1 & 1;
        let m1 = s << e1;
        let half_e = (e1 - odd) >> 1;
        let g = (m1 >> odd) >> 32;
        let (a, b) = RSQRT_FOLDED[(((m1 >> 56) as usize) ^ ((odd as usize) << 7)) & 255];
        let y = u64::from(a) - ((u64::from(b) * g) >> 31);
        ((((g * y) >> (29 + half_e)) + 1) >> 1, y, half_e)
    }

    /// `rsqrt256+1` (`MagnitudeLut<256, 1>`), Arc: the table's `y₀` and
    /// one Newton step `y = y₀(3 − g·y₀²)/2`, then the root `g·y`.
    fn rsqrt1_arc(m: &mut Self) {
        let mut pos = [0i32; 2];
        m.verlet(&mut pos);
        let d = m.span(pos);
        let s = (i64::from(d[0]) * i64::from(d[0])) as u64 + (i64::from(d[1]) * i64::from(d[1])) as u64;
        if m.slack(s, 14) {
            m.pos = pos;
            return;
        }
        // s > 0 past the slack test (or len = 0 below, as the core's)
        let e1 = (s | 1).leading_zeros();
        let odd = e1 & 1;
        let m1 = s << e1;
        let half_e = (e1 - odd) >> 1;
        let g = (m1 >> odd) >> 32;
        let t = u64::from(RSQRT[(((m1 >> 56) as usize) ^ ((odd as usize) << 7)) & 255]);
        // y₀ = t << 15 (Q1.31): y₀² >> 31 = t² >> 1, and y₀·x >> 32 =
        // t·x >> 17; g·y₀² is within 0.4% of 1 (Q1.31), far below 3
        let gy2 = (g * ((t * t) >> 1)) >> 30;
        let y = (t * ((3 << 31) - gy2)) >> 17;
        let len = (((g * y) >> (29 + half_e)) + 1) >> 1;
        let l = i64::from(m.len);
        let excess = len as i64 - l;
        if len >= i32::MAX as u64 || excess <= 0 {
            m.pos = pos;
            return;
        }
        if excess >= len as i64 {
            m.pos = m.pivot;
            return;
        }
        m.pull_arc(pos, Self::ratio(excess, y, 30 - half_e));
    }

    /// `magnitude+lut256+1` (`Magnitude, Lut<256, 1>`), Arc:
    /// the correctly rounded root digit by digit, then `1/len` by the
    /// reciprocal table and one Newton step `y = y₀(2 − f·y₀)`.
    fn exact_arc(m: &mut Self) {
        let mut pos = [0i32; 2];
        m.verlet(&mut pos);
        let d = m.span(pos);
        let s = (i64::from(d[0]) * i64::from(d[0])) as u64 + (i64::from(d[1]) * i64::from(d[1])) as u64;
        // correctly rounded: a margin of 2 ulp (L > 0, so L >> 31 = 0)
        let l = i64::from(m.len);
        let t = l - 2;
        if t > 0 && s <= (t * t) as u64 {
            m.pos = pos;
            return;
        }
        // round(√s), digit by digit: the core's own integer root (plain
        // integers in, plain integers out)
        let len = umirope::rsqrt::isqrt_round(s);
        let excess = len as i64 - l;
        if len >= i32::MAX as u64 || excess <= 0 {
            m.pos = pos;
            return;
        }
        if excess >= len as i64 {
            m.pos = m.pivot;
            return;
        }
        // 1/len: f = len << lz (Q1.31), y₀ = t << 15: f·y₀ >> 31 = f·t >> 16,
        // y₀·x >> 31 = t·x >> 16; f·y₀ is within 0.2% of 1, below 2
        let lz = (len as u32).leading_zeros();
        let f = u64::from((len as u32) << lz);
        let t = u64::from(RECIP[(f >> 23) as usize & 255]);
        let y = (t * ((1 << 32) - ((f * t) >> 16))) >> 16;
        m.pull_arc(pos, Self::ratio(excess, y, 30 - lz));
    }

    /// `1/len` by the bare 256-entry reciprocal table (`Lut<256, 0>`):
    /// the ratio `excess / len` in Q0.32, clamped to 1 (`len > 0`).
    #[inline(always)]
    fn recip0_ratio(excess: i64, len: u32) -> i64 {
        let lz = len.leading_zeros();
        let y = u64::from(RECIP[((len << lz) >> 23) as usize & 255]) << 15;
        Self::ratio(excess, y, 30 - lz)
    }

    /// `manhattan+lut256+0` (`Manhattan, Lut<256, 0>`), Arc: `|dx| + |dy|`.
    fn manhattan_arc(m: &mut Self) {
        let mut pos = [0i32; 2];
        m.verlet(&mut pos);
        let d = m.span(pos);
        // each |dc| < 2³¹: the sum fits u32
        let len = d[0].unsigned_abs() + d[1].unsigned_abs();
        let excess = i64::from(len) - i64::from(m.len);
        if len > i32::MAX as u32 || excess <= 0 {
            m.pos = pos;
            return;
        }
        if excess >= i64::from(len) {
            m.pos = m.pivot;
            return;
        }
        m.pull_arc(pos, Self::recip0_ratio(excess, len));
    }

    /// `octagonal+lut256+0` (`Octagonal, Lut<256, 0>`), Arc:
    /// `max(M, M − M/8 + m/2)`.
    fn octagonal_arc(m: &mut Self) {
        let mut pos = [0i32; 2];
        m.verlet(&mut pos);
        let d = m.span(pos);
        let (ax, ay) = (d[0].unsigned_abs(), d[1].unsigned_abs());
        let (big, small) = (ax.max(ay), ax.min(ay));
        // big, small < 2³¹: the sum fits u32 (the two steps are written
        // out each: as one shared helper they cost the minimal forms three
        // instructions)
        let len = big.max(big - (big >> 3) + (small >> 1));
        let excess = i64::from(len) - i64::from(m.len);
        if len > i32::MAX as u32 || excess <= 0 {
            m.pos = pos;
            return;
        }
        if excess >= i64::from(len) {
            m.pos = m.pivot;
            return;
        }
        m.pull_arc(pos, Self::recip0_ratio(excess, len));
    }
}

/// The minimal steps, each beside the core variant and setting it
/// reproduces: (the core's row and column in the table, the step).
type Case = (Variant, &'static str, fn(&mut Minimal));

/// One minimal step's case: its trajectory checked against the core's
/// over 600 frames (a panic if one bit differs), then measured.
fn minimal_case((v, column, step): Case, list: bool) {
    if list {
        println!("minimal: {}\t{column}", v.name());
        return;
    }
    with_variant!(v, M, R => minimal_measured::<M, R>(v.name(), column, step));
}

/// [`minimal_case`]'s check and measurement, in the variant's types.
fn minimal_measured<M: Metric, R: Recip>(name: &str, column: &str, step: fn(&mut Minimal)) {
    let (_, solve, points, slack) = COLUMNS.into_iter().find(|c| c.0 == column).expect("a column of the table");
    let mut core = pendulum::<M, R>(solve, points, slack);
    let start = Minimal::of(&core);
    let mut m = start;
    for frame in 0..600 {
        core.step();
        step(&mut m);
        assert_eq!(
            m,
            Minimal::of(&core),
            "the minimal step of {name}, {column} left the core's trajectory at frame {frame}"
        );
    }
    measure(start, step);
}

/// Every minimal step, after the core's cases.
fn minimal(list: bool) {
    minimal_case((Variant::Rsqrt256Folded, "Arc taut", Minimal::folded_arc), list);
    minimal_case((Variant::Rsqrt256Folded, "Rigid taut", Minimal::folded_rigid), list);
    minimal_case((Variant::Rsqrt256Folded, "slack", Minimal::folded_arc), list);
    minimal_case((Variant::Rsqrt256Nr1, "Arc taut", Minimal::rsqrt1_arc), list);
    minimal_case((Variant::MagnitudeNr1, "Arc taut", Minimal::exact_arc), list);
    minimal_case((Variant::OctagonalNr0, "Arc taut", Minimal::octagonal_arc), list);
    minimal_case((Variant::ManhattanNr0, "Arc taut", Minimal::manhattan_arc), list);
}

fn main() {
    let list = std::env::args().any(|a| a == "--list");
    if list {
        println!("loop\t");
    } else {
        let rope = pendulum::<Magnitude, Lut<256, 1>>(Solve::Arc, 0, false);
        measure(rope, nothing);
    }
    variants(list);
    minimal(list);
}
