//! A homebrew engine's main loop with umirope embedded directly, wrapping
//! included.
//!
//! Everything the engine owns is fixed-size: the level is `static` arrays
//! of boxes, the scenery's corners and grid live in a fixed [`Storage`],
//! the ropes are an array of [`WrapRope`]s, and a character
//! "framebuffer" shows them. Nothing allocates; `std` is used only to
//! print. Each frame, per rope, one call: [`WrapRope::step`] — the core's
//! reel, spring and Verlet, the library's end collision (the lure slides
//! along or stops at the boxes, the floor and the screen's edges), the
//! wrap and unwrap sweep of both ends, and the positional solve. The
//! engine only counts the events.
//!
//! Every 30 frames the ropes are drawn into a 64×24 character framebuffer
//! (one character = 4×8 world px, so world → screen is two shifts) and
//! printed, with each rope's set and measured length and its wrap points.
//!
//! Run it with `cargo run --release --example homebrew`; it stops by itself
//! after 360 frames (6 s of game time at 60 Hz).

use std::io::{self, Write};

use umirope::wrap::{ArrayScenery, EndCollision, Event, Rect, Shapes, Sizes, Storage, WrapRope};
use umirope::{Config, End, Fx, FxRope, Lut, Magnitude, Reel, Solve, Vec2, fx};

/// Points a rope can hold: wrap points on box corners.
const CAP: usize = 8;

/// The engine's rope type: the everyday 16.16 rope (exact Euclidean length,
/// 256-entry reciprocal table + one Newton–Raphson step) with its wrap state.
type EngineRope = WrapRope<Magnitude, Lut<256, 1>, CAP>;

/// RAM: the plain rope is 96 bytes plus 8 per point, on every target (its
/// layout is stated: `umirope::rope::raw`); the wrap state adds 8 per point
/// and at most 216 bytes on a 64-bit target (the last positions, the end
/// collision, two wedge caches of 64 bytes, the held lengths' cache of 56
/// and the Arc step's start points).
const _: () = assert!(size_of::<FxRope<CAP>>() == 96 + 8 * CAP);
#[cfg(target_pointer_width = "64")]
const _: () = assert!(size_of::<EngineRope>() <= size_of::<FxRope<CAP>>() + 8 * CAP + 216);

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
const FLOOR: i32 = 184;

/// The level: a crate under the first hook, a ledge right of the second, a
/// post left of the third — and the floor and the screen's edges, as boxes
/// too (drawn apart).
const SOLIDS: [Rect; 6] = [
    Rect::from_ints(40, 48, 56, 64),
    Rect::from_ints(150, 40, 176, 48),
    Rect::from_ints(200, 84, 214, 150),
    Rect::from_ints(-16, FLOOR, 272, FLOOR + 16),
    Rect::from_ints(-16, -64, 0, FLOOR),
    Rect::from_ints(255, -64, 271, FLOOR),
];
/// The boxes drawn as `#` (the first three).
const DRAWN: usize = 3;

/// The level as the scenery reads it, with cells of 32 px.
const LEVEL: Shapes<'static> = Shapes { boxes: &SOLIDS, polygons: &[], polylines: &[] };
const CELL_LOG2: u8 = 5;

/// The scenery's memory (its corners, the grid over the level, the
/// entries), sized by the compiler: `ArrayScenery::sizes` is a `const fn`,
/// and an invalid level fails the build here.
const SIZES: Sizes = match ArrayScenery::sizes(&LEVEL, CELL_LOG2) {
    Ok(s) => s,
    Err(_) => panic!("the level is invalid"),
};
type LevelStorage = Storage<{ SIZES.corners }, { SIZES.cells }, { SIZES.entries }>;

/// The engine's state: fixed-size, owned, `Copy` (a save state is a copy).
#[derive(Clone, Copy)]
struct Engine {
    ropes: [EngineRope; ROPES],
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
        let rope = |a: End<Fx>, b: End<Fx>, len: Fx, cfg, mode| -> Result<EngineRope, umirope::Error> {
            Ok(WrapRope::try_new(FxRope::<CAP>::new(a, b, len, cfg)?)?.with_end_collision(Some(mode)))
        };
        let ropes = [
            // released from rest, level with the hook: falls onto the crate and slides off it
            rope(
                End::locked(Vec2::from_ints(24, 8)),
                End::free(Vec2::from_ints(104, 8)),
                fx!(80),
                rigid,
                EndCollision::Slide,
            )?,
            // hanging, kicked right: swings up under the ledge and wraps it; stops where it hits
            rope(
                End::locked(Vec2::from_ints(128, 8)),
                End::free(Vec2::from_ints(128, 78)).with_velocity(Vec2::new(fx!(4), fx!(0))),
                fx!(70),
                bouncy,
                EndCollision::Stop,
            )?,
            // a spring line, kicked left, paid out and reeled in by the "player"
            rope(
                End::locked(Vec2::from_ints(216, 8)),
                End::free(Vec2::from_ints(216, 60)).with_velocity(Vec2::new(fx!(-2), fx!(0))),
                fx!(52),
                spring,
                EndCollision::Slide,
            )?,
        ];
        Ok(Self { ropes, wraps: [0; ROPES], unwraps: [0; ROPES], frame: 0 })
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
            Some(r) => self.ropes[2].rope_mut().set_reel_rate(r),
            None => Ok(()),
        }
    }

    fn step(&mut self, level: &ArrayScenery<'_>) -> Result<(), umirope::Error> {
        self.input()?;
        for i in 0..ROPES {
            let (wraps, unwraps) = (&mut self.wraps[i], &mut self.unwraps[i]);
            self.ropes[i].step(level, |e| match e {
                Event::Wrapped { .. } => *wraps += 1,
                Event::Unwrapped { .. } => *unwraps += 1,
                _ => {}
            });
        }
        self.frame += 1;
        Ok(())
    }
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
        for s in &SOLIDS[..DRAWN] {
            let (x0, y0, x1, y1) = (s.min.x.floor_int(), s.min.y.floor_int(), s.max.x.floor_int(), s.max.y.floor_int());
            for y in (y0 >> ROW_SHIFT)..=((y1 - 1) >> ROW_SHIFT) {
                for x in (x0 >> COL_SHIFT)..=((x1 - 1) >> COL_SHIFT) {
                    f.plot(Vec2::from_ints(x << COL_SHIFT, y << ROW_SHIFT), b'#');
                }
            }
        }
        f.0[(FLOOR >> ROW_SHIFT) as usize].fill(b'=');
        for r in e.ropes.iter().map(WrapRope::rope) {
            let mut from = r.a().pos;
            for p in r.points().iter().chain([r.b().pos]) {
                f.line(from, p, b'.');
                from = p;
            }
        }
        for r in e.ropes.iter().map(WrapRope::rope) {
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
    for (i, r) in e.ropes.iter().map(WrapRope::rope).enumerate() {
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
    let mut storage = LevelStorage::new();
    let level = ArrayScenery::new(LEVEL, storage.buffers(), CELL_LOG2)?;
    let mut engine = Engine::new()?;
    let stdout = io::stdout();
    let mut out = stdout.lock();
    writeln!(
        out,
        "homebrew: {ROPES} ropes of capacity {CAP} in a fixed {} byte array ({} B each), {TABLE_BYTES} B of tables, \
         a level of {} corners in {} B",
        size_of::<[EngineRope; ROPES]>(),
        size_of::<EngineRope>(),
        level.corners().len(),
        size_of::<LevelStorage>()
    )?;
    report(&engine, &mut out)?;
    while engine.frame < FRAMES {
        engine.step(&level)?;
        if engine.frame % PRINT_EVERY == 0 {
            report(&engine, &mut out)?;
        }
    }
    let total: u32 = engine.wraps.iter().sum::<u32>() + engine.unwraps.iter().sum::<u32>();
    writeln!(out, "done: {FRAMES} frames, {total} wrap events")?;
    Ok(())
}
