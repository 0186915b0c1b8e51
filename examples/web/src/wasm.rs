//! `wasm`: the page's module — the [`World`] in a `static`, and the
//! `extern "C"` functions the page's loader calls (`www/main.js`).
//!
//! The page steps the world once a frame with that frame's input mask and
//! reads back what it draws: the level's boxes, the rope's points, the
//! state line's figures and the hash. Every wrap decision is made here;
//! the page only draws. Values are pixels as `i32`, or 16.16 raw bits
//! (`*_raw`, divide by 65536 to draw); an index out of range reads 0.
//!
//! The module is single-threaded (wasm32 without threads): the two
//! `static`s are only reached through [`with_world`], which no export
//! re-enters, so at most one reference to the world is live at a time.
#![allow(unsafe_code)]

use core::cell::UnsafeCell;

use crate::World;
use crate::level::{self, LevelStorage};

/// A `static` the single-threaded module mutates.
struct Slot<T>(UnsafeCell<T>);

// SAFETY: wasm32-unknown-unknown without the atomics feature has one
// thread; the module doc says why no two references overlap.
unsafe impl<T> Sync for Slot<T> {}

/// The scenery's buffers: borrowed once, by the world, for the rest of
/// the run.
static STORAGE: Slot<LevelStorage> = Slot(UnsafeCell::new(LevelStorage::new()));
/// The world, built on first use over [`STORAGE`].
static WORLD: Slot<Option<World<'static>>> = Slot(UnsafeCell::new(None));

/// Runs `f` on the world, building it first if need be. Each export calls
/// this once and nothing in `f` calls it again, so the `&mut` it makes is
/// the only reference to the world while it lives.
fn with_world<T>(f: impl FnOnce(&mut World<'static>) -> T) -> T {
    // SAFETY: see the module doc and above: no other reference to WORLD
    // is live while `f` runs.
    let world = unsafe { &mut *WORLD.0.get() };
    let world = world.get_or_insert_with(|| {
        // SAFETY: this runs once (WORLD is `None` only before it), so this
        // is the only reference ever made to STORAGE, and the world that
        // holds it lives in a static too.
        let storage = unsafe { &mut *STORAGE.0.get() };
        World::new(storage)
    });
    f(world)
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo<'_>) -> ! {
    core::arch::wasm32::unreachable()
}

/// Starts the game (again): frame 0, the tally cleared. The scenery is
/// built once.
#[unsafe(no_mangle)]
pub extern "C" fn umirope_init() {
    with_world(World::reset);
}

/// Steps one frame with the input mask `bits` ([`crate::input`]).
#[unsafe(no_mangle)]
pub extern "C" fn umirope_step(bits: u32) {
    with_world(|w| w.step(bits));
}

/// The state hash's low 32 bits.
#[unsafe(no_mangle)]
pub extern "C" fn umirope_hash_lo() -> u32 {
    with_world(|w| w.hash()) as u32
}

/// The state hash's high 32 bits.
#[unsafe(no_mangle)]
pub extern "C" fn umirope_hash_hi() -> u32 {
    (with_world(|w| w.hash()) >> 32) as u32
}

/// Frames stepped since [`umirope_init`].
#[unsafe(no_mangle)]
pub extern "C" fn umirope_frame() -> u32 {
    with_world(|w| w.frame())
}

/// The line's mode: 0 hooked on, 1 thrown, 2 let go (`play::Mode`).
#[unsafe(no_mangle)]
pub extern "C" fn umirope_mode() -> u32 {
    with_world(|w| w.game().mode() as u32)
}

/// The rope's vertices, hand to hook: the two ends and the points
/// between.
#[unsafe(no_mangle)]
pub extern "C" fn umirope_vertex_count() -> u32 {
    with_world(|w| w.game().rope().rope().points().len() as u32 + 2)
}

fn vertex(i: u32) -> Option<umirope::Vec2<umirope::Fx>> {
    with_world(|w| {
        let rope = w.game().rope().rope();
        let n = rope.points().len() as u32;
        match i {
            0 => Some(rope.a().pos),
            i if i <= n => rope.points().get(i as usize - 1),
            i if i == n + 1 => Some(rope.b().pos),
            _ => None,
        }
    })
}

/// Vertex `i`'s x (16.16 raw).
#[unsafe(no_mangle)]
pub extern "C" fn umirope_vertex_x_raw(i: u32) -> i32 {
    vertex(i).map_or(0, |p| p.x.to_bits())
}

/// Vertex `i`'s y (16.16 raw).
#[unsafe(no_mangle)]
pub extern "C" fn umirope_vertex_y_raw(i: u32) -> i32 {
    vertex(i).map_or(0, |p| p.y.to_bits())
}

/// Corners the rope is wrapped round now.
#[unsafe(no_mangle)]
pub extern "C" fn umirope_wrap_count() -> u32 {
    with_world(|w| w.game().rope().wraps().len() as u32)
}

/// The set length (16.16 raw).
#[unsafe(no_mangle)]
pub extern "C" fn umirope_length_raw() -> i32 {
    with_world(|w| w.game().rope().rope().length().to_bits())
}

/// The tally, by field: 0 throws, 1 hooks, 2 pulled back, 3 lets go,
/// 4 wraps, 5 unwraps, 6 restarts; any other reads 0.
#[unsafe(no_mangle)]
pub extern "C" fn umirope_tally(field: u32) -> u32 {
    let t = with_world(|w| w.tally());
    match field {
        0 => t.throws,
        1 => t.hooks,
        2 => t.pulled_back,
        3 => t.lets_go,
        4 => t.wraps,
        5 => t.unwraps,
        6 => t.restarts,
        _ => 0,
    }
}

/// The level's boxes.
#[unsafe(no_mangle)]
pub extern "C" fn umirope_box_count() -> u32 {
    level::BOUNDS.len() as u32
}

/// Box `i`'s bound `k` (px): 0 x0, 1 y0, 2 x1, 3 y1.
#[unsafe(no_mangle)]
pub extern "C" fn umirope_box(i: u32, k: u32) -> i32 {
    level::BOUNDS.get(i as usize).and_then(|b| b.get(k as usize)).copied().unwrap_or(0)
}

/// The room's width (px).
#[unsafe(no_mangle)]
pub extern "C" fn umirope_width() -> i32 {
    level::WIDTH
}

/// The room's height (px).
#[unsafe(no_mangle)]
pub extern "C" fn umirope_height() -> i32 {
    level::HEIGHT
}
