//! `play`: the player's rope and what the keys do to it, driven by an
//! [`input`] mask (the GBA's pad and the web page's keyboard
//! both turn into one).
//!
//! End A is the hand: a free particle under gravity that slides on the
//! boxes it meets. End B is the hook (locked in the scenery) or the lure
//! in flight. The rope wraps round the boxes' corners.
//!
//! | key (GBA)        | hooked on         | line stowed (falling, standing) |
//! |------------------|-------------------|---------------------------------|
//! | Left/Right       | pump the swing    | walk (on a floor)               |
//! | Up/Down          | reel in / pay out | —                               |
//! | throw (A)        | throw the lure    | throw the lure                  |
//! | let go (B)       | let go            | —                               |
//! | restart (Select) | start again       | start again                     |
//!
//! The rope is `rsqrt256 folded` ([`VARIANT`]) with [`Solve::Arc`], the
//! energy-keeping solve: a swing only grows by pumping and reeling in.

use umirope::wrap::{ArrayScenery, EndCollision, Event, WrapRope};
use umirope::{
    Config, End, FoldedLut, Fx, MagnitudeFolded, MetricId, RecipId, Reel, Rope, Side, Solve, Variant, Vec2, fx,
};

use crate::input;
use crate::level;

/// The variant the rope runs, by its row in the core's table.
pub const VARIANT: Variant = Variant::Rsqrt256Folded;
// the types below are that row's metric and reciprocal
const _: () = assert!(
    matches!(VARIANT.metric(), MetricId::MagnitudeFolded)
        && matches!(VARIANT.recip(), RecipId::Folded { entries: 256 })
);

/// Corners the rope can wrap at once.
pub const CAP: usize = 16;
/// The player's rope.
pub type GameRope = WrapRope<MagnitudeFolded<256>, FoldedLut<256>, CAP>;

/// px/frame², the source material's 18/64.
const GRAVITY: Vec2<Fx> = Vec2::new(Fx::ZERO, fx!(0.28125));
/// A pump's push along the tangent (px/frame²).
const PUMP: Fx = fx!(0.0625);
/// Reel rates (px/frame): in, and out.
const REEL_IN: Fx = fx!(-1.5);
const REEL_OUT: Fx = fx!(1);
/// The shortest and longest line (px); a throw pays out the longest.
pub const LINE_MIN: Fx = fx!(12);
/// The longest line (px).
pub const LINE_MAX: Fx = fx!(128);
/// The throw's velocity (px/frame) when facing right: up and forward at
/// about 73° (mirrored when facing left).
const THROW: Vec2<Fx> = Vec2::from_ints(3, -10);
/// Walking: the most a frame's push changes the speed, and the top speed
/// (px/frame², px/frame).
const WALK: Fx = fx!(0.125);
const WALK_TOP: Fx = fx!(1.5);

/// What the line is doing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum Mode {
    /// Hooked on: the hand swings on it.
    Hooked = 0,
    /// The lure is in flight.
    Thrown = 1,
    /// Let go of (or a throw missed): the line is stowed at the hand.
    Free = 2,
}

impl Mode {
    /// The state line's word for it.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Hooked => "HOOKED",
            Self::Thrown => "THROWN",
            Self::Free => "FREE",
        }
    }
}

/// What has happened since the game began (the web page's load, a
/// replay's start): the proof that the keys did something.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Tally {
    /// Throws made.
    pub throws: u32,
    /// Throws that hooked on.
    pub hooks: u32,
    /// Throws pulled back (the line went taut first).
    pub pulled_back: u32,
    /// Lets go.
    pub lets_go: u32,
    /// Corners wrapped.
    pub wraps: u32,
    /// Corners unwrapped.
    pub unwraps: u32,
    /// Starts again (the restart key, or the hand lost).
    pub restarts: u32,
}

impl Tally {
    fn count(&mut self, event: &Event) {
        match event {
            Event::Hooked { .. } => self.hooks += 1,
            Event::PulledBack { .. } => self.pulled_back += 1,
            Event::Wrapped { .. } => self.wraps += 1,
            Event::Unwrapped { .. } => self.unwraps += 1,
            _ => {}
        }
    }
}

/// The game: the rope, which way the player faces, and the keys held the
/// frame before.
pub struct Game {
    rope: GameRope,
    /// +1 right, −1 left: the way the next throw goes.
    facing: i8,
    held: u32,
}

impl Game {
    /// The start: hooked on the ceiling, the hand held out to the left.
    ///
    /// # Panics
    /// If the core refuses the level's start (a bug in the constants,
    /// caught by every test, since each starts here).
    #[must_use]
    pub fn new() -> Self {
        let hand = End::free(level::HAND);
        let hook = End::locked(level::HOOK);
        let cfg = Config::default().with_gravity(GRAVITY).with_solve(Solve::Arc).with_reel(Reel {
            rate: Fx::ZERO,
            min: LINE_MIN,
            max: LINE_MAX,
        });
        let length = Fx::from_int(level::START_LENGTH);
        let rope = Rope::new(hand, hook, length, cfg).expect("the start's rope");
        let rope = WrapRope::try_new(rope).expect("a rope without substeps");
        Self { rope: rope.with_end_collision(Some(EndCollision::Slide)), facing: 1, held: 0 }
    }

    /// The rope.
    #[must_use]
    pub fn rope(&self) -> &GameRope {
        &self.rope
    }

    /// +1 facing right, −1 left.
    #[must_use]
    pub fn facing(&self) -> i8 {
        self.facing
    }

    /// What the line is doing.
    #[must_use]
    pub fn mode(&self) -> Mode {
        let play = self.rope.play_state();
        if play.thrown.is_some() {
            Mode::Thrown
        } else if play.stowed.is_some() {
            Mode::Free
        } else {
            Mode::Hooked
        }
    }

    /// Applies this frame's keys, `bits` (an [`input`] mask), to the rope
    /// (the module doc's table). The core refuses nothing these arguments
    /// can be (each is within its range and the hand is free), so the
    /// results are not inspected.
    pub fn control(&mut self, bits: u32, tally: &mut Tally) {
        let pressed = bits & !self.held;
        self.held = bits;
        if pressed & input::RESTART != 0 {
            *self = Self { held: bits, ..Self::new() };
            tally.restarts += 1;
            return;
        }
        let dir = input::axis(bits, input::LEFT, input::RIGHT);
        if dir != 0 {
            self.facing = dir;
        }
        let mode = self.mode();
        let reel = match (mode, input::axis(bits, input::UP, input::DOWN)) {
            (Mode::Hooked, -1) => REEL_IN,
            (Mode::Hooked, 1) => REEL_OUT,
            _ => Fx::ZERO,
        };
        let _ = self.rope.rope_mut().set_reel_rate(reel);
        match mode {
            Mode::Hooked => self.pump(dir),
            Mode::Free => self.walk(dir),
            Mode::Thrown => {}
        }
        if pressed & input::THROW != 0 && mode != Mode::Thrown {
            let vx = if self.facing < 0 { -THROW.x } else { THROW.x };
            if self.rope.throw(Side::B, Vec2::new(vx, THROW.y), LINE_MAX, Solve::Arc).is_ok() {
                tally.throws += 1;
            }
        }
        if pressed & input::LET_GO != 0 && mode != Mode::Free {
            let _ = self.rope.release(Side::A);
            tally.lets_go += 1;
        }
    }

    /// Pumps the hand towards `dir` (−1, 0, +1). The core's `+1` turns
    /// the end counter-clockwise on screen about its pivot: rightward
    /// where the pivot is above the hand, leftward where it is below.
    fn pump(&mut self, dir: i8) {
        let r = self.rope.rope();
        let pivot = r.points().front().unwrap_or(r.b().pos);
        let input = if pivot.y <= r.a().pos.y { dir } else { -dir };
        let _ = self.rope.pump(Side::A, input, PUMP);
    }

    /// On a floor (the hand's vertical velocity exactly zero: it slid
    /// along a face this frame), moves the walking speed towards
    /// `dir · WALK_TOP` by at most `WALK`; that also brings a hand that
    /// lands moving to a stop.
    fn walk(&mut self, dir: i8) {
        let v = self.rope.rope().a().velocity();
        if v.y != Fx::ZERO {
            return;
        }
        let target = match dir {
            1 => WALK_TOP,
            -1 => -WALK_TOP,
            _ => Fx::ZERO,
        };
        let a = (target - v.x).clamp(-WALK, WALK);
        let _ = self.rope.push(Side::A, Vec2::new(a, Fx::ZERO));
    }

    /// Steps the rope one frame, counting its events; starts again if the
    /// hand has left the room.
    pub fn step(&mut self, scenery: &ArrayScenery<'_>, tally: &mut Tally) {
        self.step_with(scenery, tally, |rope_step| rope_step());
    }

    /// [`step`](Self::step), with the rope's step (and nothing else) run
    /// inside the caller's `time`: `time` gets the step as a closure, must
    /// call it once, and what it returns is returned — the GBA passes its
    /// hardware stopwatch, `|rope_step| watch.time(rope_step).1`, and gets
    /// the step's cycles. The hand-lost check runs after `time` returns.
    pub fn step_with<T>(
        &mut self,
        scenery: &ArrayScenery<'_>,
        tally: &mut Tally,
        time: impl FnOnce(&mut dyn FnMut()) -> T,
    ) -> T {
        let rope = &mut self.rope;
        let out = time(&mut || rope.step(scenery, |e| tally.count(&e)));
        let hand = self.rope.rope().a().pos;
        if level::lost(hand.x.floor_int(), hand.y.floor_int()) {
            *self = Self { held: self.held, ..Self::new() };
            tally.restarts += 1;
        }
        out
    }
}

impl Default for Game {
    fn default() -> Self {
        Self::new()
    }
}
