//! umirope on the Game Boy Advance: a playable room. The hand hangs on a
//! hooked rope, swings (Left/Right), reels (Up/Down), throws the lure (A)
//! and lets go (B); the rope wraps round the posts' corners. The ceiling
//! carries a state line: the set length, the number of points (wraps) in
//! the rope and the CPU cycles of the last rope step, counted by the
//! hardware timers.
//!
//! A frame: read the pad, turn it into the shared game's input mask,
//! apply the rules to it, step the rope (timed by timers 0+1), draw on the hidden page, wait for vertical blank, show it.
//! The frame's work is timed too (timers 2+3); once a second mGBA's log
//! gets the state line and the worst step and frame of that second.
//!
//! - [`umirope_example_game`] (`examples/game`, shared with the web
//!   example): the room's boxes, the start, and the rules — what the keys
//!   do to the rope.
//! - [`game::pad`]: the pad as that game's input mask.
//! - [`game::level`]: where the text goes, the palette and backdrop.
//! - [`game::draw`]: drawing the rope and erasing it.
//! - [`game::video`]: the two mode-4 pages (every `unsafe` but the one
//!   that takes the timers, below).
//! - [`game::font`]: the 3×5 font and a text line.
//! - [`game::stopwatch`]: the cascaded timers.

#![no_std]
#![no_main]

mod game {
    pub mod draw;
    pub mod font;
    pub mod level;
    pub mod pad;
    pub mod stopwatch;
    pub mod video;
}

use core::fmt::Write;

use agb::input::ButtonController;
use agb::interrupt::VBlank;
use umirope::wrap::ArrayScenery;
use umirope_example_game::level::{self as room, LevelStorage};
use umirope_example_game::play::{self, Game, Tally};

use game::draw::Drawn;
use game::font::{self, Line};
use game::level::{self, ink};
use game::pad;
use game::stopwatch::Stopwatch;
use game::video::{HEIGHT, Screen};

/// Log the state line and the worst figures every this many frames.
const LOG_EVERY: u32 = 60;
/// CPU cycles in a 60 Hz frame: 228 scanlines of 1,232.
const FRAME_CYCLES: u32 = 228 * 1232;

#[agb::entry]
fn main(mut gba: agb::Gba) -> ! {
    // SAFETY: timers 0 and 1 belong to agb's sound mixer, which this ROM
    // never starts.
    let timers = unsafe { gba.timers.all_timers() };
    // timers 0+1 time the rope step (the state line's figure), 2+3 the
    // whole frame's work (the log's)
    let mut step_watch = Stopwatch::new(timers.timer0, timers.timer1);
    let mut frame_watch = Stopwatch::new(timers.timer2, timers.timer3);

    let mut storage = LevelStorage::new();
    let scenery = ArrayScenery::new(room::SHAPES, storage.buffers(), room::CELL_LOG2).expect("the level's scenery");

    let mut screen = Screen::new(&level::PALETTE);
    let mut title = Line::new();
    let _ = write!(title, "UMIROPE  {}  ARC", play::VARIANT.name());
    for _ in 0..2 {
        screen.paint_rows(0, HEIGHT, level::backdrop);
        font::draw(&mut screen, 4, level::TITLE_ROW, title.padded(), ink::TEXT, ink::BOX);
        for (x, y, hint) in level::HINTS {
            font::draw(&mut screen, x, y, hint, ink::EDGE, ink::BOX);
        }
        screen.flip();
    }
    agb::println!(
        "umirope-gba: {}, Solve::Arc; stopwatch overhead {} cycles (taken off each figure)",
        play::VARIANT.name(),
        step_watch.overhead()
    );

    let mut game = Game::new();
    // the game's count of throws, wraps and restarts (the GBA shows none)
    let mut tally = Tally::default();
    // CPU cycles of the last rope step
    let mut cycles = 0u32;
    let mut pad = ButtonController::new();
    let vblank = VBlank::get();
    // what each page shows: the rope, and the state line
    let mut drawn = [Drawn::nothing(); 2];
    let mut written = [Line::new(); 2];
    let mut frame = 0u32;
    let mut worst = Worst::default();
    loop {
        let ((), work) = frame_watch.time(|| {
            pad.update();
            game.control(pad::mask(&pad), &mut tally);
            cycles = game.step_with(&scenery, &mut tally, |rope_step| step_watch.time(rope_step).1);
            let page = screen.hidden();
            drawn[page].erase(&mut screen);
            drawn[page] = Drawn::of(&game);
            drawn[page].draw(&mut screen);
            let state = state_line(&game, cycles);
            font::redraw(&mut screen, 4, level::STATE_ROW, state.padded(), written[page].padded(), ink::TEXT, ink::BOX);
            written[page] = state;
        });
        worst.step = worst.step.max(cycles);
        worst.work = worst.work.max(work);
        frame = frame.wrapping_add(1);
        if frame.is_multiple_of(LOG_EVERY) {
            agb::println!(
                "frames to {}: {}; worst rope step {} cycles, worst frame's work {} of {} cycles",
                frame,
                core::str::from_utf8(written[screen.hidden()].padded()).unwrap_or("").trim_end(),
                worst.step,
                worst.work,
                FRAME_CYCLES
            );
            worst = Worst::default();
        }

        vblank.wait_for_vblank();
        screen.flip();
    }
}

/// The most cycles since the last log line.
#[derive(Default)]
struct Worst {
    /// A rope step took.
    step: u32,
    /// A frame's work took: pad, play verbs, rope step, drawing.
    work: u32,
}

/// The state line: the set length, the points in the rope, the last
/// step's `cycles` and what the line is doing.
fn state_line(game: &Game, cycles: u32) -> Line {
    let r = game.rope().rope();
    let len = r.length().to_bits();
    let mut state = Line::new();
    // the length to a tenth of a pixel: its integer part and ⌊frac·10⌋ of
    // its 16 fraction bits
    let _ = write!(
        state,
        "LEN {}.{}  PTS {}  CYC {}  {}",
        len >> 16,
        ((len & 0xFFFF) * 10) >> 16,
        r.points().len(),
        cycles,
        game.mode().name()
    );
    state
}
