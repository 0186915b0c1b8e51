//! A homebrew engine's main loop with the umirope core embedded directly.
//!
//! Everything the engine owns is fixed-size and lives in one struct: an
//! array of ropes, the winding of each wrap point, the tile-ish collision
//! boxes, and a character "framebuffer". Nothing allocates; `std` is used
//! only to print. Each frame, per rope:
//!
//! 1. `advance()` — reel, spring and Verlet (the core);
//! 2. the engine's own collision pushes the lure (end B) out of boxes and the
//!    floor, killing the velocity into the surface (`set_end`);
//! 3. the engine's own wrapping: a box corner swept by the last segment is
//!    pushed as a wrap point (`push_back`); a wrap point the rope has
//!    straightened past is popped (`pop_back`) — exact integer orientation
//!    tests on the 16.16 coordinates, at most one of each per frame;
//! 4. `constrain()` — the positional solve (the core).
//!
//! Every 30 frames the ropes are drawn into a 64×24 character framebuffer
//! (one character = 4×8 world px, so world → screen is two shifts) and
//! printed, with each rope's set and measured length and its wrap points.
//!
//! Run it with `cargo run --release --example homebrew`; it stops by itself
//! after 360 frames (6 s of game time at 60 Hz).

use std::io::{self, Write};

use umirope::{Config, End, Fx, FxRope, Reel, Side, Solve, Vec2, fx};

/// Points a rope can hold: wrap points on box corners.
const CAP: usize = 8;

/// The engine's rope type: the everyday 16.16 rope (exact Euclidean length,
/// 256-entry reciprocal table + one Newton–Raphson step).
type EngineRope = FxRope<CAP>;

/// RAM: one rope is 120 bytes plus 8 per point (64-bit targets: the deque's
/// indices are `usize`).
#[cfg(target_pointer_width = "64")]
const _: () = assert!(size_of::<EngineRope>() == 120 + 8 * CAP);

/// ROM: the reciprocal table the rope links (the exact metric has none).
const TABLE_BYTES: usize = <umirope::Lut<256, 1> as umirope::Recip>::TABLE_BYTES;
const _: () = assert!(TABLE_BYTES == 512);

const ROPES: usize = 3;
const FRAMES: u32 = 360;
const PRINT_EVERY: u32 = 30;

/// Framebuffer: 64×24 characters of 4×8 px, so the world is 256×192 px.
const COLS: usize = 64;
const ROWS: usize = 24;
const COL_SHIFT: i32 = 2;
const ROW_SHIFT: i32 = 3;

/// The floor (px): lures rest on it.
const FLOOR: Fx = fx!(184);
/// The walls (px): the screen's edges.
const WALL_L: Fx = fx!(0);
const WALL_R: Fx = fx!(255);

/// A solid box, whole px: `[x0, x1] × [y0, y1]`.
#[derive(Clone, Copy)]
struct Solid {
    x0: i32,
    y0: i32,
    x1: i32,
    y1: i32,
}

impl Solid {
    const fn corners(&self) -> [Vec2<Fx>; 4] {
        [
            Vec2::from_ints(self.x0, self.y0),
            Vec2::from_ints(self.x1, self.y0),
            Vec2::from_ints(self.x1, self.y1),
            Vec2::from_ints(self.x0, self.y1),
        ]
    }
}

/// The level: a crate under the first hook, a ledge right of the second, a
/// post left of the third.
const SOLIDS: [Solid; 3] = [
    Solid { x0: 40, y0: 48, x1: 56, y1: 64 },
    Solid { x0: 150, y0: 40, x1: 176, y1: 48 },
    Solid { x0: 200, y0: 84, x1: 214, y1: 150 },
];

/// Orientation of `b` relative to `a`: the sign of `a × b` (exact, i64).
fn turn(a: Vec2<Fx>, b: Vec2<Fx>) -> i8 {
    a.cross(b).signum() as i8
}

/// The engine's state: fixed-size, owned, `Copy` (a save state is a copy).
#[derive(Clone, Copy)]
struct Engine {
    ropes: [EngineRope; ROPES],
    /// The bend direction (±1) at each wrap point, back of the deque last.
    winding: [[i8; CAP]; ROPES],
    wraps: [u32; ROPES],
    unwraps: [u32; ROPES],
    frame: u32,
}

impl Engine {
    fn new() -> Result<Self, umirope::Error> {
        let g = Vec2::new(fx!(0), fx!(0.28125)); // the real game's 18/64 px/frame²
        let rigid = Config::rigid().with_gravity(g);
        let bouncy = Config::default().with_gravity(g).with_solve(Solve::Fraction(fx!(0.2))).with_friction(fx!(0.995));
        let spring = Config::default()
            .with_gravity(g)
            .with_solve(Solve::Spring { stiffness: fx!(0.125), damping: fx!(0.25) })
            .with_reel(Reel { rate: fx!(0), min: fx!(16), max: fx!(104) });
        let ropes = [
            // released from rest, level with the hook: falls onto the crate
            EngineRope::new(End::locked(Vec2::from_ints(24, 8)), End::free(Vec2::from_ints(104, 8)), fx!(80), rigid)?,
            // hanging, kicked right: swings up under the ledge
            EngineRope::new(
                End::locked(Vec2::from_ints(128, 8)),
                End::free(Vec2::from_ints(128, 78)).with_velocity(Vec2::new(fx!(4), fx!(0))),
                fx!(70),
                bouncy,
            )?,
            // a spring line, kicked left, paid out and reeled in by the "player"
            EngineRope::new(
                End::locked(Vec2::from_ints(216, 8)),
                End::free(Vec2::from_ints(216, 60)).with_velocity(Vec2::new(fx!(-2), fx!(0))),
                fx!(52),
                spring,
            )?,
        ];
        Ok(Self { ropes, winding: [[0; CAP]; ROPES], wraps: [0; ROPES], unwraps: [0; ROPES], frame: 0 })
    }

    /// The player's input, scripted: rope 2 pays out, then reels in.
    fn input(&mut self) -> Result<(), umirope::Error> {
        let rate = match self.frame {
            60 => Some(fx!(2)),
            80 | 250 => Some(fx!(0)),
            240 => Some(fx!(-4)),
            _ => None,
        };
        match rate {
            Some(r) => self.ropes[2].set_reel_rate(r),
            None => Ok(()),
        }
    }

    fn step(&mut self) -> Result<(), umirope::Error> {
        self.input()?;
        for i in 0..ROPES {
            let before = self.ropes[i].b().pos;
            self.ropes[i].advance();
            collide(&mut self.ropes[i])?;
            if !self.unwrap(i)? {
                self.wrap(i, before)?;
            }
            self.ropes[i].constrain();
        }
        self.frame += 1;
        Ok(())
    }

    /// The point the last segment hangs from (the back wrap point, or the
    /// hook) and the one before it.
    fn pivots(r: &EngineRope) -> (Vec2<Fx>, Vec2<Fx>) {
        let pts = r.points();
        let n = pts.len();
        let pivot = pts.back().unwrap_or(r.a().pos);
        let before = if n >= 2 { pts.get(n - 2).unwrap_or(r.a().pos) } else { r.a().pos };
        (pivot, before)
    }

    /// Pops the back wrap point if the rope has swung back past it: the bend
    /// `(L − Q) × (B − L)` has turned against the winding it was made with.
    fn unwrap(&mut self, i: usize) -> Result<bool, umirope::Error> {
        let r = &self.ropes[i];
        let n = r.points().len();
        if n == 0 {
            return Ok(false);
        }
        let (l, q) = Self::pivots(r);
        let bend = turn(l - q, r.b().pos - l);
        if bend != 0 && bend != self.winding[i][n - 1] {
            self.ropes[i].pop_back()?;
            self.winding[i][n - 1] = 0;
            self.unwraps[i] += 1;
            return Ok(true);
        }
        Ok(false)
    }

    /// Pushes the first box corner that the last segment swept across this
    /// frame (pivot, B before, B now), if any.
    fn wrap(&mut self, i: usize, before: Vec2<Fx>) -> Result<(), umirope::Error> {
        let r = &self.ropes[i];
        if r.points().is_full() {
            return Ok(());
        }
        let (p, _) = Self::pivots(r);
        let now = r.b().pos;
        let (d0, d1) = (before - p, now - p);
        let sweep = turn(d0, d1);
        if sweep == 0 {
            return Ok(());
        }
        // the near side of the chord before → now, where the pivot is
        let chord = now - before;
        let near = turn(chord, p - before);
        let mut hit: Option<Vec2<Fx>> = None;
        for c in SOLIDS.iter().flat_map(Solid::corners) {
            let dc = c - p;
            if dc == Vec2::new(fx!(0), fx!(0)) {
                continue;
            }
            let inside = turn(d0, dc) == sweep && turn(dc, d1) == sweep && turn(chord, c - before) == near;
            // the first corner the sweep meets: no other hit is before it
            let first = match hit {
                None => true,
                Some(h) => turn(dc, h - p) == sweep,
            };
            if inside && first {
                hit = Some(c);
            }
        }
        if let Some(c) = hit {
            let n = self.ropes[i].points().len();
            self.ropes[i].push_back(c)?;
            self.winding[i][n] = sweep;
            self.wraps[i] += 1;
        }
        Ok(())
    }
}

/// The engine's end collision: the lure is pushed out of a box along the
/// axis of least penetration, and onto the floor; the velocity into the
/// surface is removed (`prev` set level with `pos` on that axis). The
/// screen's edges are walls.
fn collide(r: &mut EngineRope) -> Result<(), umirope::Error> {
    let mut e = *r.b();
    for s in &SOLIDS {
        let (x0, y0, x1, y1) = (Fx::from_int(s.x0), Fx::from_int(s.y0), Fx::from_int(s.x1), Fx::from_int(s.y1));
        let p = e.pos;
        if p.x > x0 && p.x < x1 && p.y > y0 && p.y < y1 {
            let (dl, dr, du, dd) = (p.x - x0, x1 - p.x, p.y - y0, y1 - p.y);
            let m = dl.min(dr).min(du).min(dd);
            if m == dl || m == dr {
                e.pos.x = if m == dl { x0 } else { x1 };
                e.prev.x = e.pos.x;
            } else {
                e.pos.y = if m == du { y0 } else { y1 };
                e.prev.y = e.pos.y;
            }
        }
    }
    if e.pos.y > FLOOR {
        e.pos.y = FLOOR;
        e.prev.y = FLOOR;
    }
    for wall in [WALL_L, WALL_R] {
        if (wall == WALL_L && e.pos.x < wall) || (wall == WALL_R && e.pos.x > wall) {
            e.pos.x = wall;
            e.prev.x = wall;
        }
    }
    if e != *r.b() { r.set_end(Side::B, e) } else { Ok(()) }
}

/// A character framebuffer.
struct Frame([[u8; COLS]; ROWS]);

impl Frame {
    /// World px → cell, by shifts; `None` off screen.
    fn cell(p: Vec2<Fx>) -> Option<(usize, usize)> {
        let (c, r) = (p.x.floor_int() >> COL_SHIFT, p.y.floor_int() >> ROW_SHIFT);
        let (c, r) = (usize::try_from(c).ok()?, usize::try_from(r).ok()?);
        (c < COLS && r < ROWS).then_some((c, r))
    }

    fn plot(&mut self, p: Vec2<Fx>, ch: u8) {
        if let Some((c, r)) = Self::cell(p) {
            self.0[r][c] = ch;
        }
    }

    /// A Bresenham line between the cells of `a` and `b` (integer only).
    fn line(&mut self, a: Vec2<Fx>, b: Vec2<Fx>, ch: u8) {
        let (mut x, mut y) = (a.x.floor_int() >> COL_SHIFT, a.y.floor_int() >> ROW_SHIFT);
        let (x1, y1) = (b.x.floor_int() >> COL_SHIFT, b.y.floor_int() >> ROW_SHIFT);
        let (dx, dy) = ((x1 - x).abs(), -(y1 - y).abs());
        let (sx, sy) = ((x1 - x).signum(), (y1 - y).signum());
        let mut err = dx + dy;
        loop {
            if let (Ok(c), Ok(r)) = (usize::try_from(x), usize::try_from(y))
                && c < COLS
                && r < ROWS
            {
                self.0[r][c] = ch;
            }
            if x == x1 && y == y1 {
                break;
            }
            let e2 = 2 * err;
            if e2 >= dy {
                err += dy;
                x += sx;
            }
            if e2 <= dx {
                err += dx;
                y += sy;
            }
        }
    }

    fn draw(e: &Engine) -> Self {
        let mut f = Self([[b' '; COLS]; ROWS]);
        for s in &SOLIDS {
            for y in (s.y0 >> ROW_SHIFT)..=((s.y1 - 1) >> ROW_SHIFT) {
                for x in (s.x0 >> COL_SHIFT)..=((s.x1 - 1) >> COL_SHIFT) {
                    f.plot(Vec2::from_ints(x << COL_SHIFT, y << ROW_SHIFT), b'#');
                }
            }
        }
        f.0[(FLOOR.floor_int() >> ROW_SHIFT) as usize].fill(b'=');
        for r in &e.ropes {
            let mut from = r.a().pos;
            for p in r.points().iter().chain([r.b().pos]) {
                f.line(from, p, b'.');
                from = p;
            }
        }
        for r in &e.ropes {
            for p in r.points().iter() {
                f.plot(p, b'+');
            }
            f.plot(r.a().pos, b'A');
            f.plot(r.b().pos, b'@');
        }
        f
    }

    fn print(&self, out: &mut impl Write) -> io::Result<()> {
        let rule = [b'-'; COLS];
        let edge = |out: &mut dyn Write| -> io::Result<()> {
            out.write_all(b"+")?;
            out.write_all(&rule)?;
            out.write_all(b"+\n")
        };
        edge(out)?;
        for row in &self.0 {
            out.write_all(b"|")?;
            out.write_all(row)?;
            out.write_all(b"|\n")?;
        }
        edge(out)
    }
}

fn report(e: &Engine, out: &mut impl Write) -> io::Result<()> {
    writeln!(out, "frame {}", e.frame)?;
    Frame::draw(e).print(out)?;
    for (i, r) in e.ropes.iter().enumerate() {
        let b = r.b().pos;
        write!(
            out,
            "rope {i}: L {:.2} measured {:.2} lure ({:.2}, {:.2}) wraps {} unwraps {} points [",
            r.length(),
            r.measured_length(),
            b.x,
            b.y,
            e.wraps[i],
            e.unwraps[i]
        )?;
        for (k, p) in r.points().iter().enumerate() {
            let sep = if k == 0 { "" } else { " " };
            write!(out, "{sep}({}, {})", p.x, p.y)?;
        }
        writeln!(out, "]")?;
    }
    writeln!(out)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut engine = Engine::new()?;
    let stdout = io::stdout();
    let mut out = stdout.lock();
    writeln!(
        out,
        "homebrew: {ROPES} ropes of capacity {CAP} in a fixed {} byte array ({} B each), {TABLE_BYTES} B of tables",
        size_of::<[EngineRope; ROPES]>(),
        size_of::<EngineRope>()
    )?;
    report(&engine, &mut out)?;
    while engine.frame < FRAMES {
        engine.step()?;
        if engine.frame % PRINT_EVERY == 0 {
            report(&engine, &mut out)?;
        }
    }
    let total: u32 = engine.wraps.iter().sum::<u32>() + engine.unwraps.iter().sum::<u32>();
    writeln!(out, "done: {FRAMES} frames, {total} wrap events")?;
    Ok(())
}
