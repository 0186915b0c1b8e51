//! `umirope-web`: the rope game a web page plays — the examples' shared
//! game (`umirope-example-game`, `examples/game`: the level and the rules,
//! re-exported here as [`input`], [`level`] and [`play`]) with the web's
//! state hash and input track — as a plain `no_std` library, so the page's
//! wasm module (`src/wasm.rs`, built for `wasm32-unknown-unknown`) and the
//! host's replay (`src/bin/replay.rs`, the tests) run the same Rust.
//!
//! A [`World`] is the scenery and the game; [`World::step`] takes a
//! frame's [`input`] mask, and [`World::hash`] is the state's FNV-1a
//! hash. Replaying the page's input track on the host gives the page's
//! hash, bit for bit: the browser test checks exactly that.
#![no_std]
#![deny(unsafe_code)]

// On the host the `cdylib` needs a runtime (a panic handler, unwinding):
// std's, linked but never named. The code stays `no_std` (no std prelude),
// and the wasm build, which has no std, proves it.
#[cfg(not(target_arch = "wasm32"))]
extern crate std;

pub mod hash;
pub mod track;
#[doc(inline)]
pub use umirope_example_game::{input, level, play};
#[cfg(target_arch = "wasm32")]
mod wasm;

use umirope::wrap::{ArrayScenery, Winding};

use hash::Fnv1a;
use level::LevelStorage;
use play::{Game, Tally};

/// The scenery, the game, the frame count and the tally.
pub struct World<'a> {
    scenery: ArrayScenery<'a>,
    game: Game,
    frame: u32,
    tally: Tally,
}

impl<'a> World<'a> {
    /// The level's scenery built in `storage`, and the game at its start.
    ///
    /// # Panics
    /// If the core refuses the level (a bug in its constants: every test
    /// builds it).
    #[must_use]
    pub fn new(storage: &'a mut LevelStorage) -> Self {
        let scenery =
            ArrayScenery::new(level::SHAPES, storage.buffers(), level::CELL_LOG2).expect("the level's scenery");
        Self { scenery, game: Game::new(), frame: 0, tally: Tally::default() }
    }

    /// Starts again from frame 0 with the tally cleared (the scenery is
    /// kept).
    pub fn reset(&mut self) {
        self.game = Game::new();
        self.frame = 0;
        self.tally = Tally::default();
    }

    /// One frame: the keys `bits` (an [`input`] mask; bits outside
    /// [`input::ALL`] are ignored), then the rope's step.
    pub fn step(&mut self, bits: u32) {
        self.game.control(bits & input::ALL, &mut self.tally);
        self.game.step(&self.scenery, &mut self.tally);
        self.frame = self.frame.wrapping_add(1);
    }

    /// Frames stepped.
    #[must_use]
    pub fn frame(&self) -> u32 {
        self.frame
    }

    /// The game.
    #[must_use]
    pub fn game(&self) -> &Game {
        &self.game
    }

    /// What has happened so far.
    #[must_use]
    pub fn tally(&self) -> Tally {
        self.tally
    }

    /// The state's FNV-1a hash: the frame, the mode and the facing, then
    /// the rope's raw 16.16 bits — each end's `pos`, `prev` and lock, the
    /// set length, the interior points, and each wrap's corner and bend.
    #[must_use]
    pub fn hash(&self) -> u64 {
        let mut h = Fnv1a::new();
        let wrap = self.game.rope();
        let rope = wrap.rope();
        h.u32(self.frame);
        h.bytes(&[self.game.mode() as u8, self.game.facing() as u8]);
        for end in [rope.a(), rope.b()] {
            for v in [end.pos, end.prev] {
                h.i32(v.x.to_bits());
                h.i32(v.y.to_bits());
            }
            h.bytes(&[u8::from(end.locked)]);
        }
        h.i32(rope.length().to_bits());
        h.u32(rope.points().len() as u32);
        for p in rope.points().iter() {
            h.i32(p.x.to_bits());
            h.i32(p.y.to_bits());
        }
        h.u32(wrap.wraps().len() as u32);
        for w in wrap.wraps().iter() {
            h.u32(w.corner.0);
            h.bytes(&[match w.winding {
                Winding::Pinned => 0,
                Winding::Clockwise => 1,
                Winding::CounterClockwise => 2,
            }]);
        }
        h.finish()
    }
}
