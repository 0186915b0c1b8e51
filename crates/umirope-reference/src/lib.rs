//! # umirope-reference
//!
//! The independent, textbook `f64` reference of the umirope rope model
//! ([`rope`]) and of its wrapping ([`wrap`]): [`glam::DVec2`], exact `sqrt`
//! and true division, every length recomputed when it is asked for.
//!
//! It is the check on the 16.16 core, so it shares none of its code — and
//! the cargo graph enforces that: this crate depends on glam alone and
//! cannot name `umirope`, nor the harness's scene types. The harness builds
//! reference ropes from scenes (`umirope_harness::backend::reference`).
//!
//! ```
//! use glam::DVec2;
//! use umirope_reference::{RefEnd, RefMetric, RefRope, RefSolve};
//!
//! let mut rope = RefRope::new(
//!     RefEnd::locked(DVec2::new(0.0, 0.0)),
//!     RefEnd::free(DVec2::new(30.0, 40.0)),
//!     40.0,
//!     RefMetric::Magnitude,
//! );
//! rope.solve = Some(RefSolve::Rigid);
//! rope.step();
//! assert!((rope.measured_length() - 40.0).abs() < 1e-9);
//! ```

#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub mod rope;
pub mod wrap;

pub use rope::{RefEnd, RefMetric, RefReel, RefRope, RefSolve};
pub use wrap::{RefCollision, RefDrive, RefEvent, RefScenery, RefShape, RefWrapKind, RefWrapRope};
