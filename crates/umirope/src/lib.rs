//! # umirope
//!
//! The stiff, wrapping, elastic fishing-line rope of *Umihara Kawase*,
//! written the way SNES-class hardware forces you to: 16.16 fixed point, no
//! floating point, no run-time divide (reciprocal tables instead), no heap.
//!
//! A rope is two Verlet end particles, each free or locked, and a
//! fixed-capacity deque of points between them (scenery corners it wraps,
//! or pulleys). See [`rope`] for the model and the equations of a frame.
//!
//! ```
//! use umirope::{Config, End, FoldedRope, Solve, Vec2, fx};
//!
//! // a hook in the ceiling and a lure hanging 40 px below, swinging
//! let hook = End::locked(Vec2::new(fx!(100), fx!(0)));
//! let lure = End::free(Vec2::new(fx!(100), fx!(40))).with_velocity(Vec2::new(fx!(1.5), fx!(0)));
//! let cfg = Config::default().with_solve(Solve::Arc).with_gravity(Vec2::new(fx!(0), fx!(0.28125)));
//! let mut rope = FoldedRope::<8>::new(hook, lure, fx!(40), cfg)?;
//! for _ in 0..600 {
//!     rope.step();
//! }
//! assert!(rope.excess() < fx!(0.01));
//! # Ok::<(), umirope::Error>(())
//! ```
//!
//! [`FoldedRope`] is the rope a game should start with, and `Solve::Arc`
//! the solve that keeps a swing's energy; `docs/EMBEDDING.md` says why and
//! when to pick another.
//!
//! # Guarantees, by construction
//!
//! - `#![no_std]`, no `alloc`, `#![forbid(unsafe_code)]`.
//! - No floating point and no run-time `/` or `%`: the crate denies
//!   `clippy::float_arithmetic`, `clippy::integer_division` and
//!   `clippy::integer_division_remainder_used`. Tables are built by
//!   `const fn` at compile time (the only divisions, marked where they are).
//! - No input panics: arithmetic saturates (see [`fx`](mod@fx)), constructors and
//!   mutators validate and return [`Error`], leaving the rope unchanged.
//! - A [`Rope`] is plain `Copy` data with a stable `Hash`, and a stated
//!   `#[repr(C)]` layout: [`rope::raw`] says which bytes are a rope, and
//!   [`Rope::is_sound`] checks bytes read back as one.
//!
//! # Play
//!
//! [`play`]: the verbs a game drives a rope with — [`Rope::push`] an end
//! for one frame, [`Rope::pump`] a swing along its tangent,
//! [`Rope::release`] an end, [`Rope::throw`] one — and, with the scenery,
//! [`WrapRope::throw`]: a lure that hooks on where it lands or is pulled
//! back when the line runs out.
//!
//! # Wrapping
//!
//! [`wrap`]: the wrap decision (sweep, unwrap rule, exact predicates, the
//! wrap deque, end collision) behind a scenery query trait, and a scenery
//! over caller-owned arrays — all no_std and no alloc like the rest.
//!
//! # Variants
//!
//! The rope is generic over its number system ([`Real`]: [`Fx`] here; f64
//! and an operation counter in the harness), its [`Metric`] and its
//! reciprocal method ([`Recip`]); each combination is monomorphised. The pairs
//! the project ships are one table, [`Variant`], turned into types by
//! [`with_variant!`].
//!
//! # Feature flags
//!
//! The crate has no dependencies. Its features choose the rows of the
//! variant table compiled in ([`variant`]); each costs its own
//! monomorphised rope and the tables it alone uses, in every program that
//! dispatches on [`Variant`] at run time (a program that names one rope
//! type links that one whatever the features).
//!
//! - `all-variants` (default): every row below.
//! - `variant-magnitude-lut256-1`: the integer square root and the 256-entry reciprocal table.
//! - `variant-magnitude-int256`: the integer square root and the 256-entry `1/n` integer table.
//! - `variant-rsqrt16-0`: the 16-entry reciprocal-square-root and reciprocal tables.
//! - `variant-rsqrt16-1`: the 16-entry tables and one Newton–Raphson step.
//! - `variant-rsqrt16-2`: the 16-entry tables and two Newton–Raphson steps.
//! - `variant-rsqrt64-0`: the 64-entry reciprocal-square-root and reciprocal tables.
//! - `variant-rsqrt64-1`: the 64-entry tables and one Newton–Raphson step.
//! - `variant-rsqrt64-2`: the 64-entry tables and two Newton–Raphson steps.
//! - `variant-rsqrt256-0`: the 256-entry reciprocal-square-root and reciprocal tables.
//! - `variant-rsqrt256-1`: the 256-entry tables and one Newton–Raphson step.
//! - `variant-rsqrt256-2`: the 256-entry tables and two Newton–Raphson steps.
//! - `variant-rsqrt256-folded`: the folded 256-entry reciprocal-square-root and reciprocal tables.
//! - `variant-octagonal-lut256-0`: the octagonal metric (shifts and adds) and the 256-entry reciprocal table.
//! - `variant-octagonal-lut256-1`: the octagonal metric, the 256-entry reciprocal table and one step.
//! - `variant-manhattan-lut256-0`: the Manhattan metric (adds) and the 256-entry reciprocal table.
//! - `variant-manhattan-lut256-1`: the Manhattan metric, the 256-entry reciprocal table and one step.
//! - `variant-manhattan-lut256-folded`: the Manhattan metric and the folded 256-entry reciprocal table.
//! - `variant-manhattan-int256`: the Manhattan metric and the 256-entry `1/n` integer table.
//!
//! And one that trades speed for code size:
//!
//! - `compact` (off by default): the plain frame (Rigid or Arc, gravity at
//!   most), its two halves ([`Rope::advance`], [`Rope::constrain`]) and the
//!   full frame are each one copy that reads the rope's plan at run time,
//!   instead of a copy for each combination of effects and locked ends.
//!   The results are the same, bit for bit (the frames are one source; a
//!   unit test runs both forms side by side), in a fraction of the code:
//!   one variant's rope links into less than 64 KB of thumbv4t code
//!   (`scripts/sizes.sh`, `docs/report/sizes.md`), where the default
//!   build's does not. The step is slower (`docs/report/instructions-compact.md`
//!   against `docs/report/instructions.md`): for a ROM that must be small, not
//!   for a game that has the room.

#![no_std]
#![forbid(unsafe_code)]
#![deny(missing_docs)]
#![deny(
    clippy::float_arithmetic,
    clippy::integer_division,
    clippy::integer_division_remainder_used,
    clippy::std_instead_of_core,
    clippy::alloc_instead_of_core
)]

// first, so that `with_variant!` is in scope by its name in the modules
// below (the rope's unit tests)
#[macro_use]
pub mod variant;

pub mod end;
pub mod error;
pub mod fx;
pub mod inv;
pub mod metric;
pub mod ops;
pub mod play;
pub mod points;
pub mod real;
pub mod recip;
pub mod rope;
pub mod rsqrt;
mod table;
pub mod vec2;
pub mod wide;
pub mod wrap;

pub use end::End;
pub use error::Error;
pub use fx::Fx;
pub use inv::FxInv;
pub use metric::{Magnitude, MagnitudeFolded, MagnitudeLut, Manhattan, Metric, Octagonal};
pub use ops::{NoOps, Op, Ops};
pub use play::Released;
pub use points::Points;
pub use real::Real;
pub use recip::{FoldedLut, IntTable, Lut, Recip};
pub use rope::{Config, FxRope, Reel, Rope, Side, Solve};
pub use variant::{MetricId, RecipId, Variant};
pub use vec2::Vec2;
pub use wrap::{ArrayScenery, EndCollision, Event, SceneryQuery, WrapRope};

/// The rope a game should start with: the `rsqrt256 folded` row of
/// [`Variant`], Euclidean length from a 256-entry reciprocal-square-root
/// table with its Newton–Raphson step folded in ([`MagnitudeFolded`]), and the
/// folded reciprocal table ([`FoldedLut`]): the cheapest variant whose end
/// error stays under 1 px (`docs/ACCURACY.md`, and the instruction counts
/// in `docs/report/instructions.md`). [`FxRope`] is the exact-root one.
pub type FoldedRope<const CAP: usize = 16> = Rope<Fx, MagnitudeFolded<256>, FoldedLut<256>, CAP>;

// The crate's README, the workspace README's and the embedding guide's
// Rust examples, compiled and run as doc tests (`cargo test --doc -p
// umirope`), so they stay true.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct CrateReadmeExamples;

#[cfg(doctest)]
#[doc = include_str!("../../../README.md")]
struct ReadmeExamples;

#[cfg(doctest)]
#[doc = include_str!("../../../docs/EMBEDDING.md")]
struct EmbeddingExamples;
