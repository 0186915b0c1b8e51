//! `umirope-example-game`: the examples' game — one room, a hooked rope,
//! and what the keys do to it — as a `no_std` library with no dependency
//! but the core. The GBA ROM (`examples/gba`) and the web page
//! (`examples/web`) both run it: each turns its keys into an [`input`]
//! mask, calls [`play::Game::control`] and then [`play::Game::step`] (or
//! [`play::Game::step_with`], which hands the rope step to the caller's
//! timer) once a frame, and draws the rope its own way.
//!
//! - [`level`]: the boxes, their scenery's sizes and [`level::LevelStorage`],
//!   the start, and where the hand is lost.
//! - [`play`]: the rules — pump, walk, reel, throw, let go, restart.
//! - [`input`]: the mask's bits.
#![no_std]

pub mod input;
pub mod level;
pub mod play;
