//! # umirope-harness
//!
//! The std side of umirope that the tests, benches and the CLI share — no
//! CLI, window, plotting or image crate in it:
//!
//! - [`spec`]: the scene format (plain serde data); [`scene`]: loading RON
//!   with file/line/field errors, validation, quantisation; [`drive`]: a
//!   scripted end; [`hash`]: the golden hashes' FNV-1a; [`play`]: a play
//!   session, keys turned into play verbs and recorded as an input track.
//! - [`num`]: the core's algorithm run as f64 ([`num::F64`]) and counted
//!   ([`num::Counted`]); [`counts`]: the counts and their SNES cost.
//! - [`backend`]: a running rope behind one trait ([`backend::SimRope`]) —
//!   the plain core rope, the wrapping core rope, and the independent f64
//!   reference of `umirope-reference`; [`variant`]: a scene's rope built as
//!   a row of the core's variant table; [`sim`]: scenes run frame by frame.
//! - [`measure`]: comparison against the reference, op counts, the swing
//!   measurements (period, amplitude, energy), and the report's figures
//!   per variant (time per step, scene errors, energy kept, the machine).
//!
//! ```
//! use umirope_harness::{num::F64, scene, sim};
//!
//! let scene = scene::load(scene::scenes_dir().join("pendulum_small.ron"))?;
//! let fixed = sim::run::<umirope::Fx>(&scene, 60)?;
//! let float = sim::run::<F64>(&scene, 60)?;
//! let d = (fixed[60][0].b[0] - float[60][0].b[0]).abs();
//! assert!(d < 0.01, "16.16 and f64 part by {d} px in a second");
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod backend;
pub mod counts;
pub mod drive;
pub mod error;
pub mod golden;
pub mod hash;
pub mod measure;
pub mod num;
pub mod play;
pub mod scene;
pub mod sim;
pub mod spec;
pub mod variant;
