//! `umirope-ffi`: the C ABI of the umirope core, for homebrew engines.
//!
//! A rope lives in memory the caller owns: a [`UmiropeRope`] is an opaque,
//! fixed-size block ([`UMIROPE_ROPE_SIZE`] bytes, aligned to
//! [`umirope_rope_align`]) that C can declare statically
//! (`static UmiropeRope ropes[4];`). Nothing here allocates, and nothing
//! keeps a pointer: a rope is plain data, so an engine snapshots it for
//! rollback or replays with `memcpy` and restores it the same way.
//!
//! The C header `include/umirope.h` is generated from this file by
//! cbindgen; `tests/header.rs` regenerates it and fails if the committed
//! copy is stale (`UMIROPE_BLESS=1 cargo test -p umirope-ffi --test header`
//! rewrites it).
//!
//! # Units and domain
//!
//! Every number is raw 16.16 fixed point in an `int32_t` ([`UmiropeFx`]):
//! `value_px = bits / 65536`. px, px/frame, px/frame² at a fixed 60 Hz step,
//! +x right, +y down — the core's units (see the `umirope` crate).
//!
//! Positions live in the open square |x|, |y| < 16384 px: each coordinate
//! satisfies |x| ≤ 16384 − 2⁻¹⁶ px, raw |bits| ≤ 0x3FFF_FFFF (1073741823),
//! so −16384 px is outside it too.
//!
//! # Storage
//!
//! Every byte of a rope's storage is a function of the rope's state: two
//! ropes in the same state (however they got there, whatever the storage
//! held before [`umirope_rope_init`]) are equal under `memcmp`, so an engine
//! can compare or hash rope storage to detect a desync. The layout is
//! described in the `storage` module; C treats it as opaque.
//!
//! # Status codes
//!
//! Every function that touches a rope returns a [`UmiropeStatus`]. A bad
//! argument — a null or misaligned pointer, a rope that was never
//! initialised, a value out of its domain, an enum value that names no
//! variant, a push on a full deque or a pop from an empty one — returns an
//! error and **changes nothing**: neither the rope nor any output.
//!
//! Storage that carries the rope tag but breaks any invariant of a rope (a
//! snapshot damaged on disk or on the wire: an index, count, tag or substep
//! count out of range, a position outside the domain, a length out of
//! range, a byte that should be zero) is refused by every call with
//! [`UmiropeStatus::Corrupt`], and is not changed. Nothing in a damaged
//! snapshot can crash or hang the library.
//!
//! # The path limit
//!
//! A rope as the engine places it — by [`umirope_rope_init`],
//! [`umirope_set_end`], [`umirope_push_point`] or [`umirope_set_variant`]
//! — measures at most 32767 px along its whole
//! path A → points → B, in its variant's metric (a Manhattan rope's
//! `|x| + |y|`): each of those calls returns `OUT_OF_RANGE` and changes
//! nothing otherwise. So every rope placed is inside 16.16, and
//! [`umirope_measured_length`] is exact for it. In motion, ends flung
//! apart can stretch a rope past 32767 px (the core solves such a path at
//! an eighth of its size and pulls it back); the measured length then
//! saturates, and the calls above refuse to place it further out.
//!
//! # Wrapping
//!
//! Every rope carries the state of the core's wrapping layer in its
//! storage (the `storage` module's table), so a snapshot of a wrapping rope
//! is still a `memcpy`. [`umirope_scenery_init`] builds the core's
//! `ArrayScenery` over the engine's own arrays of boxes, convex polygons
//! and polylines, with the memory it derives in a caller buffer
//! ([`umirope_scenery_sizes`]); [`umirope_wrap_step`] (or
//! [`umirope_wrap_advance`], [`umirope_wrap_sweep`], [`umirope_wrap_constrain`])
//! runs the core's `WrapRope` frame on it, with the end collision of
//! [`umirope_set_end_collision`], writing events into a caller buffer
//! ([`UmiropeEvents`]). [`umirope_wrap_step_cached`] (and the split
//! frame's cached calls) keeps the frame's caches — the per-end wedges that
//! spare the corner query, the held lengths — in a [`UmiropeWrapCache`]
//! the engine keeps beside the rope: the same results, bit for bit, for a
//! cheaper frame. [`umirope_wrap_step_unchecked`] is that frame for ropes
//! and caches only the library writes, without the whole-rope check (as
//! [`umirope_step_all_unchecked`] is for the plain step).
//!
//! # Playing
//!
//! The core's play verbs on a wrapping rope (`umirope::wrap::play`) are
//! here too, bit for bit, with the play state (a throw in flight, a stowed
//! line) in the storage: [`umirope_push`], [`umirope_pump`],
//! [`umirope_release`], [`umirope_throw`], [`umirope_is_limp`],
//! [`umirope_get_play_state`]; a throw hooks on or is pulled back in the
//! wrapping frame (`UMIROPE_EVENT_KIND_HOOKED`, `_PULLED_BACK`).
//!
//! # Variants
//!
//! Every row of the core's variant table (`umirope::Variant`: a metric and
//! a reciprocal method) is offered to C, by its number ([`UmiropeVariant`],
//! `umirope::Variant::id`), chosen at run time and kept in the storage.
//! Each is its own monomorphised core rope, reached through the core's
//! `with_variant!` dispatch: one `match` per call (per rope in
//! [`umirope_step_all`]), not per operation, and only in the calls that
//! measure (the others read every variant's rope alike: one layout). The
//! library links every variant's tables: [`UMIROPE_TABLE_BYTES`].
//!
//! The cargo features choose which rows are compiled in (the core's
//! features, forwarded): every one by default, or one `variant-*` feature
//! each, so an engine that uses one variant links that variant's step and
//! tables alone (`scripts/sizes.sh` measures what each selection links:
//! `docs/report/sizes.md`). Every variant keeps its number, and a number
//! whose row is left out names no variant in that build:
//! [`umirope_rope_init`] and [`umirope_set_variant`] refuse it with [`UmiropeStatus::InvalidEnum`],
//! [`umirope_variant_name`] gives null, and a storage that holds it (a
//! snapshot from a build with more variants) is
//! [`UmiropeStatus::Corrupt`].
//!
//! # Panics
//!
//! The core never panics (its arithmetic saturates and its mutators
//! validate), and this crate only calls it after validating every argument;
//! `tests/machine_code.rs` checks that no exported function's machine code
//! can reach a panic. The C build (feature `panic-handler`, with
//! `panic = "abort"`) still needs a `#[panic_handler]` to link: it spins
//! forever. Without the feature the crate links `std` for its panic
//! machinery only (that is what `cargo test` and Rust users get); the code
//! itself uses `core` alone either way.
//!
//! # Feature flags
//!
//! - `panic-handler`: no `std` at all, and this crate's own panic handler.
//!   For the C build only; a test build with it would have two handlers.
//! - `all-variants` (default): every variant.
//! - `variant-*`, one for each variant (`variant-rsqrt256-folded`, …, the
//!   core's list): that variant compiled in. At least one must be on.
//! - `compact`: the core's `compact` (each frame one copy that reads the
//!   rope's plan, not a copy per plan): the same results in less code, for
//!   a slower step. With one variant, what fits a small ROM:
//!   `--no-default-features --features variant-X,compact,panic-handler`
//!   (`scripts/sizes.sh` measures it).

#![no_std]
#![deny(missing_docs)]
// The core's own constraints, held here too: no float, no run-time divide,
// no `std` paths (the C build has no `std`).
#![deny(
    clippy::float_arithmetic,
    clippy::integer_division,
    clippy::integer_division_remainder_used,
    clippy::std_instead_of_core,
    clippy::alloc_instead_of_core
)]

#[cfg(any(test, not(feature = "panic-handler")))]
extern crate std;

// cbindgen writes the header's functions module by module in the order
// declared here (each group its own, so that rustfmt keeps the order).
mod types;

#[macro_use]
mod slot;

mod config;

mod step;

mod query;

mod play;

mod scenery;

mod wrap;

mod cache;

mod storage;

#[cfg(all(feature = "panic-handler", not(test)))]
mod panic;

pub use cache::{UMIROPE_WRAP_CACHE_WORDS, UmiropeWrapCache};
pub use config::*;
pub use play::*;
pub use query::*;
pub use scenery::*;
pub use step::*;
pub use types::*;
pub use wrap::*;

#[cfg(test)]
mod tests;
