//! The one renderer: scene snapshots drawn into an in-memory RGB [`Canvas`],
//! then encoded as PNG or GIF.
//!
//! Everything that puts a rope on screen goes through [`draw`]: the CLI's
//! PNG and GIF pictures, and the desktop viewer (which blits
//! [`Canvas::pixels`]).
//! Drawing is integer-exact and deterministic: no anti-aliasing, no
//! blending, so the same snapshot always gives the same pixels and every
//! pixel has one of the [`theme`] colours, which lets [`write_gif`] use one
//! fixed palette ([`theme::PALETTE`]) instead of quantising each frame.
//!
//! # Coordinates
//!
//! Canvas coordinates are px, +x right, +y down, with pixel `(i, j)`
//! covering `[i, i+1) × [j, j+1)`; a point at `(x, y)` lights pixel
//! `(⌊x⌋, ⌊y⌋)`. World coordinates (the scene's px) map to a cell by one
//! uniform scale, `p_px = offset + (p − origin) · scale` with
//! `scale = min(cell_w / extent_x, cell_h / extent_y)`, and the world
//! rectangle centred in the cell: when the view's extent has the cell's
//! aspect ratio (as in the shipped scenes) that is exactly
//! `origin..origin+extent → cell`; otherwise the world is letterboxed
//! rather than stretched, so a circle stays a circle and a 45° segment
//! stays at 45° (Manhattan's error is about angles; a stretched picture
//! would lie about it). See [`Cell`].
//!
//! # Layout
//!
//! With `view.columns > 0`, snapshot `i` goes in cell
//! `(i % columns, i / columns)` of a grid of `rows = ⌈n / columns⌉` rows,
//! each cell `⌊width / columns⌋ × ⌊height / rows⌋` px; with `columns == 0`
//! every rope shares one full-picture cell. Each cell shows its label(s)
//! top-left, the frame number top-right, and `m <measured> / L <set>` per
//! rope bottom-left.

mod canvas;
mod draw;
mod encode;
mod font;
mod layout;
pub mod theme;

pub use canvas::{Canvas, Rect};
pub use draw::draw;
pub use encode::{GifStream, encode_png, write_gif, write_png};
pub use font::GLYPH;
pub use layout::{Cell, TextBox, TextOf, default_label, flow, layout, text_layout};
pub use theme::rope_colour;

#[cfg(test)]
mod tests;
