//! # umirope-harness
//!
//! The std side of umirope: an independent f64 reference of the rope model
//! ([`mod@reference`]) and of wrapping ([`refwrap`]), the scene files
//! ([`spec`], [`scene`]), the core's algorithm run as f64 and counted
//! ([`num`]), variants chosen at run time ([`variant`]), scenes that wrap
//! around scenery ([`wrapping`], on the wrap crate), and the `umirope` CLI
//! that compares, traces and draws.

pub mod cli;
pub mod compare;
pub mod cost;
pub mod num;
pub mod opcount;
pub mod reference;
pub mod refwrap;
pub mod render;
pub mod report;
pub mod scene;
pub mod sim;
pub mod spec;
pub mod variant;
#[cfg(feature = "viewer")]
pub mod viewer;
pub mod wrapping;
