//! `input`: a frame's keys as a bitmask, what [`Game::control`] reads.
//!
//! Each example turns its keys into these bits: the web page from the
//! keyboard (and records one mask per step, its input track), the GBA
//! from its pad (A throw, B let go, Select restart, the arrows). A mask is
//! the keys *held* that frame; the game finds the presses itself, as the
//! bits set now and clear the frame before, so a key held across frames
//! is one press.
//!
//! [`Game::control`]: crate::play::Game::control

/// Pump (hooked on) or walk (on a floor) leftward; faces left.
pub const LEFT: u32 = 1 << 0;
/// Pump or walk rightward; faces right.
pub const RIGHT: u32 = 1 << 1;
/// Reel in.
pub const UP: u32 = 1 << 2;
/// Pay out.
pub const DOWN: u32 = 1 << 3;
/// Throw the lure (on the press).
pub const THROW: u32 = 1 << 4;
/// Let go (on the press).
pub const LET_GO: u32 = 1 << 5;
/// Start again (on the press).
pub const RESTART: u32 = 1 << 6;
/// Every bit a mask may carry; [`Game::control`](crate::play::Game::control)
/// ignores the others.
pub const ALL: u32 = (1 << 7) - 1;

/// A pair of opposite keys as −1, 0, +1 (both or neither: 0).
#[must_use]
pub const fn axis(bits: u32, negative: u32, positive: u32) -> i8 {
    (bits & positive != 0) as i8 - (bits & negative != 0) as i8
}
