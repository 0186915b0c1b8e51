//! The colours the renderer draws with (`0x00RRGGBB`): high contrast on a
//! dark background, and the fixed GIF palette that lists them all.

/// Outside every world rectangle (and between cells).
pub const BACKGROUND: u32 = 0x000E_1116;
/// Inside a cell's world rectangle.
pub const WORLD: u32 = 0x0016_1B22;
/// Cell borders.
pub const BORDER: u32 = 0x0030_363D;
/// Labels.
pub const TEXT: u32 = 0x00E6_EDF3;
/// The overlay (frame number, lengths).
pub const DIM: u32 = 0x008B_949E;
/// Fixed points between the ends (pulleys, wrap points).
pub const POINT: u32 = 0x00D2_A8FF;
/// A free end.
pub const FREE_END: u32 = 0x00FF_FFFF;
/// A locked end (the hook in the wall).
pub const LOCKED_END: u32 = 0x00FF_5555;
/// Rope `i` is drawn in `ROPES[i % ROPES.len()]`.
pub const ROPES: [u32; 6] = [0x00FF_D166, 0x0058_C4F6, 0x0056_D364, 0x00FF_A657, 0x00F7_78BA, 0x0039_D0C0];
/// Scenery: the inside of solid shapes (dim, under everything else).
pub const SCENERY: u32 = 0x0026_2D38;
/// Scenery: outlines and walls.
pub const SCENERY_EDGE: u32 = 0x004A_5566;
/// Every colour above, in a fixed order: the GIF palette (new colours
/// go at the end, so the older ones keep their indices).
pub const PALETTE: [u32; 16] = [
    BACKGROUND,
    WORLD,
    BORDER,
    TEXT,
    DIM,
    POINT,
    FREE_END,
    LOCKED_END,
    ROPES[0],
    ROPES[1],
    ROPES[2],
    ROPES[3],
    ROPES[4],
    ROPES[5],
    SCENERY,
    SCENERY_EDGE,
];

/// The colour of rope `i`.
#[must_use]
pub const fn rope_colour(i: usize) -> u32 {
    ROPES[i % ROPES.len()]
}
