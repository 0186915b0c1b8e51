//! # umirope-harness
//!
//! The std side of umirope: an independent f64 reference of the rope model
//! ([`reference`]), the scene files ([`spec`], [`scene`]), the core's
//! algorithm run as f64 and counted ([`num`]), variants chosen at run time
//! ([`variant`]), and the `umirope` CLI that compares, traces and draws.

pub mod cli;
pub mod compare;
pub mod cost;
pub mod num;
pub mod opcount;
pub mod reference;
pub mod render;
pub mod scene;
pub mod sim;
pub mod spec;
pub mod variant;
#[cfg(feature = "viewer")]
pub mod viewer;
