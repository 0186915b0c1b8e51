//! The 8×8 bitmap font: a glyph per char (ASCII and Latin-1; anything
//! else as `?`), from `font8x8`.

use font8x8::legacy::{BASIC_LEGACY, LATIN_LEGACY};

/// Glyph cell of [`Canvas::text`](super::Canvas::text), px (the font is 8×8).
pub const GLYPH: i32 = 8;

pub(super) fn glyph(ch: char) -> [u8; 8] {
    let c = ch as usize;
    match c {
        0x20..0x80 => BASIC_LEGACY[c],
        0xA0..0x100 => LATIN_LEGACY[c - 0xA0],
        _ => BASIC_LEGACY[usize::from(b'?')],
    }
}
