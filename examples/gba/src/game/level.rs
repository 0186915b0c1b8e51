//! `level`: how the GBA draws the game's one room — where the text goes,
//! the palette, and the colour of every backdrop pixel. The room itself
//! (its boxes, the start, where the hand is lost) is the shared game's
//! [`umirope_example_game::level`].
//!
//! Coordinates are screen pixels (y down), and a box `[x0, y0, x1, y1]`
//! covers the pixels `x0 ≤ x < x1`, `y0 ≤ y < y1`. The same numbers
//! ([`BOUNDS`]) build the scenery the rope collides with and the picture
//! ([`backdrop`]), so what is drawn is what is solid.

use umirope_example_game::level::BOUNDS;

use super::video::rgb;

/// The row the title is written on (inside the ceiling).
pub const TITLE_ROW: i32 = 3;
/// The row the state line is written on (inside the ceiling).
pub const STATE_ROW: i32 = 11;
/// The controls, written inside the floor blocks: `(x, y, text)`.
pub const HINTS: [(i32, i32, &[u8]); 3] =
    [(4, 142, b"<> SWING   ^V REEL"), (4, 150, b"A THROW   B LET GO"), (172, 150, b"SELECT  RESTART")];

/// Palette indices.
pub mod ink {
    /// A box's inside.
    pub const BOX: u8 = 1;
    /// A box's outline.
    pub const EDGE: u8 = 2;
    /// The rope.
    pub const ROPE: u8 = 3;
    /// The hand (end A).
    pub const HAND: u8 = 4;
    /// The hook or lure (end B).
    pub const LURE: u8 = 5;
    /// Text.
    pub const TEXT: u8 = 6;
    /// A corner the rope is wrapped round.
    pub const WRAP: u8 = 7;
    /// The first of the sky's bands, one each 16 rows.
    pub const SKY: u8 = 8;
}

/// The palette, by [`ink`] index.
pub const PALETTE: [u16; 18] = [
    rgb(0, 0, 0),
    rgb(11, 8, 6),
    rgb(19, 15, 10),
    rgb(31, 31, 24),
    rgb(31, 10, 10),
    rgb(31, 20, 4),
    rgb(31, 31, 31),
    rgb(8, 31, 12),
    // sky: ten bands, dark blue at the top to a paler blue at the bottom
    rgb(2, 3, 9),
    rgb(2, 4, 10),
    rgb(3, 5, 11),
    rgb(3, 6, 12),
    rgb(4, 7, 13),
    rgb(4, 8, 14),
    rgb(5, 9, 15),
    rgb(5, 10, 16),
    rgb(6, 11, 17),
    rgb(6, 12, 18),
];

/// The backdrop's colour at pixel `(x, y)`: a box's outline or inside, or
/// the sky's band for the row.
#[must_use]
pub fn backdrop(x: i32, y: i32) -> u8 {
    for [x0, y0, x1, y1] in BOUNDS {
        if (x0..x1).contains(&x) && (y0..y1).contains(&y) {
            let edge = x == x0 || x == x1 - 1 || y == y0 || y == y1 - 1;
            return if edge { ink::EDGE } else { ink::BOX };
        }
    }
    // y in 0..160 on screen: ten bands of 16 rows
    ink::SKY + (y.clamp(0, 159) >> 4) as u8
}
