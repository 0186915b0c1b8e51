//! `level`: the game's one room — the boxes the rope wraps round and the
//! hand lands on (a ceiling, two floor blocks, three posts, and a wall
//! just off each side of the GBA's 240×160 screen), their scenery's
//! sizes, where the game starts, and where the hand is lost.
//!
//! Coordinates are pixels (y down), and a box `[x0, y0, x1, y1]` covers
//! `x0 ≤ x < x1`, `y0 ≤ y < y1`. Each example draws the same numbers the
//! rope collides with ([`BOUNDS`]), so what is drawn is what is solid.

use umirope::wrap::{ArrayScenery, Rect, Shapes, Sizes, Storage};
use umirope::{Fx, Vec2};

/// The room's width (px): the GBA's screen; the web page scales it up.
pub const WIDTH: i32 = 240;
/// The room's height (px).
pub const HEIGHT: i32 = 160;

/// The boxes, `[x0, y0, x1, y1]` (px): ceiling, two floor blocks, three
/// posts, and the two walls that keep the hand in the room. The ceiling
/// and the floors run on into the walls, so where a floor meets a wall is
/// an inside corner of two faces, not a box's corner lying on another
/// box's face.
pub const BOUNDS: [[i32; 4]; 8] = [
    [-16, 0, 256, 20],
    [-16, 136, 120, 160],
    [120, 124, 256, 160],
    [36, 56, 48, 88],
    [150, 50, 162, 80],
    [92, 108, 108, 120],
    [-16, 0, 0, 160],
    [240, 0, 256, 160],
];

/// The boxes as the rope's scenery.
pub const BOXES: [Rect; BOUNDS.len()] = {
    let mut r = [Rect::from_ints(0, 0, 1, 1); BOUNDS.len()];
    let mut k = 0;
    while k < BOUNDS.len() {
        let [x0, y0, x1, y1] = BOUNDS[k];
        r[k] = Rect::from_ints(x0, y0, x1, y1);
        k += 1;
    }
    r
};

/// The level's shapes: boxes only.
pub const SHAPES: Shapes<'static> = Shapes { boxes: &BOXES, polygons: &[], polylines: &[] };

/// The scenery's grid: 32 px cells.
pub const CELL_LOG2: u8 = 5;

/// The scenery's buffer lengths, worked out by the compiler: an invalid
/// level is a compile error.
pub const SIZES: Sizes = match ArrayScenery::sizes(&SHAPES, CELL_LOG2) {
    Ok(s) => s,
    Err(_) => panic!("the level is invalid"),
};

/// The scenery's corners and grid, sized by [`SIZES`].
pub type LevelStorage = Storage<{ SIZES.corners }, { SIZES.cells }, { SIZES.entries }>;

/// Where the game starts hooked on: the underside of the ceiling.
pub const HOOK: Vec2<Fx> = Vec2::from_ints(120, 20);
/// Where the hand starts: 80 px from the hook (48² + 64² = 80²), held out
/// to the left, so the first swing sweeps the rope over the right-hand
/// post's lower corner.
pub const HAND: Vec2<Fx> = Vec2::from_ints(72, 84);
/// The length the game starts with: `|HAND − HOOK|` (px).
pub const START_LENGTH: i32 = 80;
const _: () = assert!(48 * 48 + 64 * 64 == START_LENGTH * START_LENGTH);

/// Whether pixel `(x, y)` is so far out of the room that the hand is lost
/// (the game starts again): the walls keep it in, so only a hand flung
/// past them (or over the ceiling) gets there.
#[must_use]
pub fn lost(x: i32, y: i32) -> bool {
    !(-40..WIDTH + 40).contains(&x) || !(-40..HEIGHT + 40).contains(&y)
}
