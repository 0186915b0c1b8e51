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
//! [`umirope_set_end`], [`umirope_push_point`], [`umirope_set_variant`]
//! or [`umirope_set_metric`] — measures at most 32767 px along its whole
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
//! [`umirope_wrap_advance`], [`umirope_wrap`], [`umirope_wrap_constrain`])
//! runs the core's `WrapRope` frame on it, with the end collision of
//! [`umirope_set_end_collision`], writing events into a caller buffer
//! ([`UmiropeEvents`]).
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
//! [`umirope_rope_init`], [`umirope_set_variant`] and
//! [`umirope_set_metric`] refuse it with [`UmiropeStatus::InvalidEnum`],
//! [`umirope_variant_name`] gives null, and a storage that holds it (a
//! snapshot from a build with more variants) is
//! [`UmiropeStatus::Corrupt`].
//!
//! The four `UMIROPE_METRIC_*` values of earlier versions name four of the
//! variants ([`UmiropeMetric`]); `umirope_set_metric` and
//! `umirope_get_metric` still take and give them.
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

mod play;
mod storage;
mod wrap;

pub use play::*;
pub use wrap::*;

use core::ffi::c_char;
use core::mem::{align_of, size_of};

use umirope::{Config, End, Error, Fx, Metric, Points, Recip, Reel, Side, Solve, Variant, Vec2, with_variant};

use storage::{FfiRope, View};

/// A 16.16 fixed-point number, raw bits: `value = bits / 65536`.
pub type UmiropeFx = i32;

/// Points a rope can hold between its ends (wrap points, pulleys).
pub const UMIROPE_CAPACITY: usize = 16;

/// Size of the opaque storage in 64-bit words.
pub const UMIROPE_ROPE_WORDS: usize = 44;

/// Size of a [`UmiropeRope`] in bytes (RAM cost of one rope).
pub const UMIROPE_ROPE_SIZE: usize = UMIROPE_ROPE_WORDS * 8;

/// A rope's storage: opaque to C, [`UMIROPE_ROPE_SIZE`] bytes. Declare it
/// anywhere (static, stack, inside an engine struct), then call
/// [`umirope_rope_init`]. Copying it with `memcpy` copies the rope, and two
/// ropes in the same state have the same bytes.
#[repr(C)]
pub struct UmiropeRope {
    opaque: [u64; UMIROPE_ROPE_WORDS],
}

/// A 2-vector of 16.16 numbers (px, px/frame or px/frame²).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct UmiropeVec2 {
    /// x, raw 16.16.
    pub x: UmiropeFx,
    /// y, raw 16.16 (+y is down).
    pub y: UmiropeFx,
}

/// One end of a rope, as the engine sets and reads it.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct UmiropeEnd {
    /// Position, px: each coordinate |x| ≤ 16384 − 2⁻¹⁶ (raw |bits| ≤
    /// 1073741823; ±16384 itself is outside).
    pub pos: UmiropeVec2,
    /// Velocity, px/frame (`pos − prev` of the Verlet particle); `pos − vel`
    /// must be in the domain too. Ignored when setting a locked end (it is
    /// at rest).
    pub vel: UmiropeVec2,
    /// 1 if the end is locked (never moves), 0 if free; other values are
    /// rejected with [`UmiropeStatus::InvalidEnum`].
    pub locked: u8,
}

/// What [`umirope_rope_init`] needs: the two ends, the set length and the
/// variant. Every effect starts off; turn effects on with the setters.
///
/// (The last field was `metric`, a [`UmiropeMetric`], before every variant
/// was offered: its old values are not the same variants' numbers. Name a
/// variant, e.g. `UMIROPE_VARIANT_MANHATTAN_NR1` for what
/// `UMIROPE_METRIC_MANHATTAN` was; [`UmiropeMetric`] lists the four.)
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct UmiropeRopeDesc {
    /// End A (the front of the point deque).
    pub a: UmiropeEnd,
    /// End B (the back of the point deque).
    pub b: UmiropeEnd,
    /// The set length `L`, px, in `(0, 32767]`.
    pub length: UmiropeFx,
    /// A [`UmiropeVariant`] value.
    pub variant: u32,
}

/// The result of every call. `UMIROPE_STATUS_OK` is 0; on any other value
/// nothing was changed.
#[repr(i32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UmiropeStatus {
    /// Done.
    Ok = 0,
    /// A required pointer was null.
    NullPointer = 1,
    /// A pointer was not aligned for its type (see [`umirope_rope_align`]).
    Misaligned = 2,
    /// The rope storage was never initialised by [`umirope_rope_init`]
    /// (its rope tag is not there), or a scenery was never made by
    /// `umirope_scenery_init` (its scenery tag is not there).
    NotInitialized = 3,
    /// A number outside its domain (a coordinate with |x| > 16384 − 2⁻¹⁶
    /// px, a length outside `(0, 32767]`, a rope that would measure more
    /// than 32767 px, a point index past the end, …).
    OutOfRange = 4,
    /// An enum or boolean argument that names no variant.
    InvalidEnum = 5,
    /// The point deque is full ([`UMIROPE_CAPACITY`] points).
    Full = 6,
    /// The point deque is empty.
    Empty = 7,
    /// The storage carries the rope tag but is not a rope: a damaged
    /// snapshot (an index, count, tag, substep count or flag out of range,
    /// a position outside the domain, a length out of range, a byte that
    /// should be zero). Every call refuses it and leaves it as it is. For
    /// a scenery: its words changed since `umirope_scenery_init` wrote them
    /// (its check word does not match: `UmiropeScenery`).
    Corrupt = 8,
    /// A scenery shape is invalid (a box with `min` not below `max`, a
    /// polygon that is not strictly convex, a polyline that folds back, a
    /// vertex outside the domain, …): [`umirope_scenery_check`] names the
    /// shape and the problem.
    InvalidShape = 9,
    /// A caller buffer is shorter than the call needs (the scenery's
    /// memory: [`umirope_scenery_sizes`]).
    BufferTooSmall = 10,
    /// The rope asks for something the wrapping layer does not do:
    /// substeps (`umirope_set_substeps`) on a wrapping call, a throw or a
    /// release, or substeps on a rope in play. Wrapping runs one step a
    /// frame.
    Unsupported = 11,
    /// A call out of the split wrapping frame's order: the frame is
    /// `umirope_wrap_advance`, then `umirope_wrap`, then
    /// `umirope_wrap_constrain`, each once; while it is open (after the
    /// advance, before its constrain) every other stepping call, and
    /// `umirope_set_substeps`, `umirope_throw` and `umirope_release`, are
    /// refused with this.
    OutOfOrder = 12,
}

/// The variants: every row of the core's table (`umirope::Variant`), by
/// its number there (a stable number: a new variant is only ever
/// appended). Each names how a segment is measured and how its reciprocal
/// is taken; [`umirope_variant_name`] spells the core's name. The header's
/// list is checked against the core's table by `tests/header.rs`.
///
/// Accuracy and cost of each: `docs/ACCURACY.md` and
/// `docs/PERFORMANCE.md` (the report's rows are these variants).
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UmiropeVariant {
    /// Exact Euclidean `√(x² + y²)` (integer square root, ≤ ½ ulp),
    /// reciprocal by the 256-entry table with one Newton–Raphson step.
    Magnitude = 0,
    /// Exact square root, the source material's `1/n` integer table.
    MagnitudeInt = 1,
    /// Euclidean by a 16-entry reciprocal-square-root table, no
    /// Newton–Raphson step (reciprocal table the same).
    Rsqrt16Nr0 = 2,
    /// The same, one step.
    Rsqrt16Nr1 = 3,
    /// The same, two steps.
    Rsqrt16Nr2 = 4,
    /// 64 entries, no step.
    Rsqrt64Nr0 = 5,
    /// 64 entries, one step.
    Rsqrt64Nr1 = 6,
    /// 64 entries, two steps.
    Rsqrt64Nr2 = 7,
    /// 256 entries, no step.
    Rsqrt256Nr0 = 8,
    /// 256 entries, one step (what `UMIROPE_METRIC_MAGNITUDE_LUT` was).
    Rsqrt256Nr1 = 9,
    /// 256 entries, two steps.
    Rsqrt256Nr2 = 10,
    /// 256 entries with the Newton–Raphson step folded into the table (one
    /// multiply): the cheapest variant under 1 px of end error.
    Rsqrt256Folded = 11,
    /// `max(M, 7/8·M + 1/2·m)` (−2.99%…+0.78%, shifts and adds), reciprocal
    /// by the 256-entry table, no step.
    Octagonal = 12,
    /// The same, one step (what `UMIROPE_METRIC_OCTAGONAL` was).
    OctagonalNr1 = 13,
    /// `|x| + |y|` (up to +41.4% at 45°, exact on the axes, no multiply),
    /// reciprocal by the 256-entry table, no step.
    Manhattan = 14,
    /// The same, one step (what `UMIROPE_METRIC_MANHATTAN` was).
    ManhattanNr1 = 15,
    /// The same, the step folded into the table.
    ManhattanFolded = 16,
    /// Manhattan, the source material's integer table.
    ManhattanInt = 17,
}

/// The number of variants ([`UmiropeVariant`] values are `0` to
/// `UMIROPE_VARIANT_COUNT − 1`).
pub const UMIROPE_VARIANT_COUNT: u32 = 18;
const _: () = assert!(UMIROPE_VARIANT_COUNT == Variant::TABLE_ROWS, "the C list is the core's table");
const _: () = assert!(UmiropeVariant::ManhattanInt as u32 + 1 == Variant::TABLE_ROWS);

/// The four metrics of earlier versions of this ABI, each the variant with
/// that metric and the 256-entry reciprocal table with one Newton–Raphson
/// step: what [`umirope_set_metric`] takes and [`umirope_get_metric`] gives.
/// New code names a [`UmiropeVariant`].
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UmiropeMetric {
    /// [`UmiropeVariant::Magnitude`].
    Magnitude = 0,
    /// [`UmiropeVariant::Rsqrt256Nr1`].
    MagnitudeLut = 1,
    /// [`UmiropeVariant::ManhattanNr1`].
    Manhattan = 2,
    /// [`UmiropeVariant::OctagonalNr1`].
    Octagonal = 3,
}

/// The numbers of the variants the four [`UmiropeMetric`] values name, by
/// metric value (numbers, not `Variant`s: a build may leave any of them
/// out).
const METRIC_VARIANTS: [u32; 4] = [
    UmiropeVariant::Magnitude as u32,
    UmiropeVariant::Rsqrt256Nr1 as u32,
    UmiropeVariant::ManhattanNr1 as u32,
    UmiropeVariant::OctagonalNr1 as u32,
];

/// Which end of a rope.
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UmiropeSide {
    /// End A, at the front of the point deque.
    A = 0,
    /// End B, at the back of the point deque.
    B = 1,
}

/// Gravity: added to each free end every frame.
pub const UMIROPE_EFFECT_GRAVITY: u32 = 1;
/// Friction: each free end's velocity multiplied every frame.
pub const UMIROPE_EFFECT_FRICTION: u32 = 2;
/// The length constraint (rigid, fraction or spring).
pub const UMIROPE_EFFECT_SOLVE: u32 = 4;
/// Reeling: the set length changes by the reel rate every frame.
pub const UMIROPE_EFFECT_REEL: u32 = 8;
/// Substeps: the frame runs as `2^log2_steps` smaller steps.
pub const UMIROPE_EFFECT_SUBSTEPS: u32 = 16;
/// Every effect bit.
pub const UMIROPE_EFFECT_ALL: u32 = 31;

// The storage must hold the state: checked at compile time, on every target.
const _: () = assert!(storage::ROPE_AT + storage::ROPE_BYTES <= size_of::<UmiropeRope>());
const _: () = assert!(align_of::<View>() <= align_of::<UmiropeRope>(), "UmiropeRope is under-aligned");
// The RAM budget of the core rope itself, on every target (its layout is
// stated: `umirope::rope::raw`).
const _: () = assert!(storage::ROPE_BYTES == 96 + 8 * UMIROPE_CAPACITY);

/// ROM cost of the tables the library links with every variant compiled
/// in (the default features; a build with fewer links fewer), bytes: each
/// table once (reciprocal tables of 16, 64 and 256 entries, 32 + 128 +
/// 512 B; reciprocal-square-root tables of the same sizes, 672 B; the
/// folded 256-entry reciprocal and reciprocal-square-root tables, 2 KiB
/// each; the 256-entry integer table, 512 B). Checked at compile time
/// against the core's `TABLE_BYTES` figures over its variant table (and,
/// in a build with fewer variants, to be at least what they use).
pub const UMIROPE_TABLE_BYTES: usize = 5952;
const _: () = assert!(if Variant::ALL.len() == Variant::TABLE_ROWS as usize {
    UMIROPE_TABLE_BYTES == table_bytes()
} else {
    UMIROPE_TABLE_BYTES >= table_bytes()
});

/// The bytes of the distinct tables the variants use: a variant's metric
/// table (keyed by kind and size) and its reciprocal table, each counted
/// once however many variants share it.
const fn table_bytes() -> usize {
    use umirope::variant::{MetricId, RecipId};
    // (kind, entries) of every table counted so far
    let mut seen = [(0u8, 0u16); 2 * Variant::ALL.len()];
    let (mut n, mut total, mut k) = (0, 0, 0);
    while k < Variant::ALL.len() {
        let v = Variant::ALL[k];
        let (m_bytes, r_bytes) = with_variant!(v, M, R => (<M as Metric>::TABLE_BYTES, <R as Recip>::TABLE_BYTES));
        let entries = match v.recip() {
            RecipId::Lut { entries, .. } | RecipId::Folded { entries } | RecipId::IntTable { entries } => entries,
        };
        let metric = match v.metric() {
            MetricId::MagnitudeLut => Some(1),
            MetricId::MagnitudeLin => Some(2),
            MetricId::Magnitude | MetricId::Manhattan | MetricId::Octagonal => None,
        };
        let recip = match v.recip() {
            RecipId::Lut { .. } => 3,
            RecipId::Folded { .. } => 4,
            RecipId::IntTable { .. } => 5,
        };
        let tables = [(metric, m_bytes), (Some(recip), r_bytes)];
        let mut t = 0;
        while t < 2 {
            if let (Some(kind), bytes) = tables[t] {
                let mut j = 0;
                while j < n && !(seen[j].0 == kind && seen[j].1 == entries) {
                    j += 1;
                }
                if j == n {
                    seen[n] = (kind, entries);
                    n += 1;
                    total += bytes;
                }
            }
            t += 1;
        }
        k += 1;
    }
    total
}

/// Everything a rope is, variant aside: what a change of variant carries
/// over.
struct Parts {
    a: End<Fx>,
    b: End<Fx>,
    length: Fx,
    config: Config<Fx>,
    points: Points<Vec2<Fx>, UMIROPE_CAPACITY>,
}

fn parts(r: &View) -> Parts {
    Parts { a: *r.a(), b: *r.b(), length: r.length(), config: r.config(), points: *r.points() }
}

/// A rope of metric `M` and reciprocal `R` from `p`: made, its points
/// pushed, and its config set last so the spring's previous length is
/// measured with the points; refused if its path is longer than the path
/// limit ([`path_fits`]).
fn assemble<M: Metric, R: Recip>(p: &Parts) -> Result<FfiRope<M, R>, UmiropeStatus> {
    let mut r = FfiRope::<M, R>::new(p.a, p.b, p.length, Config::default())?;
    for q in p.points.iter() {
        r.push_back(q)?;
    }
    r.set_config(p.config)?;
    path_fits(&r)?;
    Ok(r)
}

/// The path limit of a rope as placed: its whole path A → points → B,
/// measured in its variant's metric, at most 32767 px
/// ([`umirope::rope::LENGTH_MAX`]), else `OUT_OF_RANGE`. What
/// [`umirope_rope_init`], [`umirope_set_end`], [`umirope_push_point`] and
/// [`umirope_set_variant`] hold a rope to (the core's own constructors take
/// ends anywhere in the domain and solve a longer path at an eighth of
/// its size; this ABI keeps every rope it places inside 16.16, so that
/// [`umirope_measured_length`] is exact for it). The measure saturates
/// above 32767 px, so a longer path is never taken for a short one.
fn path_fits<M: Metric, R: Recip>(r: &FfiRope<M, R>) -> Result<(), UmiropeStatus> {
    if r.measured_length() <= umirope::rope::LENGTH_MAX { Ok(()) } else { Err(UmiropeStatus::OutOfRange) }
}

impl From<Error> for UmiropeStatus {
    fn from(e: Error) -> Self {
        match e {
            Error::Full { .. } => Self::Full,
            Error::Empty => Self::Empty,
            // OutOfRange, and whatever a later core adds
            _ => Self::OutOfRange,
        }
    }
}

/// Runs `f` and folds its result into a status.
#[inline(always)]
fn run(f: impl FnOnce() -> Result<(), UmiropeStatus>) -> UmiropeStatus {
    match f() {
        Ok(()) => UmiropeStatus::Ok,
        Err(s) => s,
    }
}

const fn fx(v: UmiropeVec2) -> Vec2<Fx> {
    Vec2::new(Fx::from_bits(v.x), Fx::from_bits(v.y))
}

const fn c_vec(v: Vec2<Fx>) -> UmiropeVec2 {
    UmiropeVec2 { x: v.x.to_bits(), y: v.y.to_bits() }
}
fn side(s: u32) -> Result<Side, UmiropeStatus> {
    match s {
        0 => Ok(Side::A),
        1 => Ok(Side::B),
        _ => Err(UmiropeStatus::InvalidEnum),
    }
}

fn flag(b: u8) -> Result<bool, UmiropeStatus> {
    match b {
        0 => Ok(false),
        1 => Ok(true),
        _ => Err(UmiropeStatus::InvalidEnum),
    }
}

fn core_end(e: &UmiropeEnd) -> Result<End<Fx>, UmiropeStatus> {
    let pos = fx(e.pos);
    Ok(if flag(e.locked)? { End::locked(pos) } else { End::free(pos).with_velocity(fx(e.vel)) })
}

fn c_end(e: &End<Fx>) -> UmiropeEnd {
    UmiropeEnd { pos: c_vec(e.pos), vel: c_vec(e.velocity()), locked: u8::from(e.locked) }
}

/// `p` checked non-null and aligned for `T`.
fn checked<T>(p: *const T) -> Result<(), UmiropeStatus> {
    if p.is_null() {
        Err(UmiropeStatus::NullPointer)
    } else if !p.is_aligned() {
        Err(UmiropeStatus::Misaligned)
    } else {
        Ok(())
    }
}

/// A checked storage: where it is and its variant. Its header, tail and
/// rope have been checked ([`slot`]).
#[derive(Clone, Copy)]
struct Slot {
    base: *mut u8,
    variant: Variant,
}

/// The storage behind `rope`, checked whole: pointer, rope tag, variant,
/// zero tail and the rope itself (`storage::check_rope`).
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`.
///
/// # Safety
/// `rope` is null or points to `UMIROPE_ROPE_SIZE` readable bytes. The
/// slot is written through only by functions whose caller guarantees the
/// bytes are writable.
#[inline(always)]
unsafe fn slot(rope: *const UmiropeRope) -> Result<Slot, UmiropeStatus> {
    checked(rope)?;
    let base = rope.cast::<u8>().cast_mut();
    // SAFETY: non-null, aligned, and the caller guarantees the bytes.
    let variant = unsafe { storage::check_header(base) }?;
    // SAFETY: the header was accepted.
    if unsafe { storage::check_rope(base) } { Ok(Slot { base, variant }) } else { Err(UmiropeStatus::Corrupt) }
}

impl Slot {
    /// The rope, read in place as the variant-free type.
    ///
    /// # Safety
    /// As [`slot`]; the storage is not written while the reference lives.
    #[inline(always)]
    unsafe fn view<'a>(&self) -> &'a View {
        // SAFETY: a checked storage.
        unsafe { storage::view(self.base) }
    }

    /// The rope, read in place as its own type (`M` and `R` are the
    /// variant's).
    ///
    /// # Safety
    /// As [`Slot::view`].
    #[inline(always)]
    unsafe fn rope<'a, M: Metric, R: Recip>(&self) -> &'a FfiRope<M, R> {
        // SAFETY: a checked storage, and every variant's rope has one
        // layout.
        unsafe { storage::view_as::<M, R>(self.base) }
    }

    /// Writes `r` over the whole storage, as variant `self.variant`.
    ///
    /// # Safety
    /// As [`slot`], and the storage is writable.
    #[inline(always)]
    unsafe fn store<M: Metric, R: Recip>(&self, r: &FfiRope<M, R>) {
        // SAFETY: forwarded from the caller.
        unsafe { storage::store(self.base, self.variant, r) };
    }
}

/// Reads a value from the checked rope behind `$rope`, read in place as
/// `$r` (a `&View`: every variant alike, for values that need no
/// measuring): `Result<T, UmiropeStatus>`. The storage is only read.
macro_rules! read {
    ($rope:expr, $r:ident => $value:expr) => {{
        // SAFETY: forwarded from the caller.
        let s = unsafe { slot($rope) }?;
        // SAFETY: checked; only read.
        let $r = unsafe { s.view() };
        Ok::<_, UmiropeStatus>($value)
    }};
}

/// [`read!`] with `$r` the rope as its own variant's type (for values that
/// measure).
macro_rules! read_measured {
    ($rope:expr, $r:ident => $value:expr) => {{
        // SAFETY: forwarded from the caller.
        let s = unsafe { slot($rope) }?;
        with_variant!(s.variant, M, R => {
            // SAFETY: checked; only read; `M` and `R` are its variant's.
            let $r = unsafe { s.rope::<M, R>() };
            Ok::<_, UmiropeStatus>($value)
        })
    }};
}

/// Runs `$body` on a copy (`$r`, mutable, its own variant's type) of the
/// checked rope behind `$rope` and stores it back if the body gets to its
/// end: a refused call (`?` in the body) changes no byte of the storage.
macro_rules! modify {
    ($rope:expr, $r:ident => $body:expr) => {{
        // SAFETY: forwarded from the caller.
        let s = unsafe { slot($rope.cast_const()) }?;
        with_variant!(s.variant, M, R => {
            // SAFETY: checked; `M` and `R` are its variant's.
            let mut $r = *unsafe { s.rope::<M, R>() };
            $body;
            // SAFETY: the caller guarantees the storage is writable.
            unsafe { s.store(&$r) };
            Ok::<(), UmiropeStatus>(())
        })
    }};
}

/// [`modify!`] for a body that does not measure: no dispatch, `$r` the
/// variant-free type.
macro_rules! modify_any {
    ($rope:expr, $r:ident => $body:expr) => {{
        // SAFETY: forwarded from the caller.
        let s = unsafe { slot($rope.cast_const()) }?;
        // SAFETY: checked.
        let mut $r = *unsafe { s.view() };
        $body;
        // SAFETY: the caller guarantees the storage is writable; every
        // variant's rope has this layout.
        unsafe { s.store(&$r) };
        Ok::<(), UmiropeStatus>(())
    }};
}

/// Writes a checked output.
///
/// # Safety
/// `out` passed [`checked`] and points to writable memory for a `T`.
unsafe fn put<T>(out: *mut T, v: T) {
    // SAFETY: forwarded from the caller.
    unsafe { out.write(v) }
}

/// Reads a checked input pointer.
///
/// # Safety
/// `p` passed [`checked`] and points to an initialised `T`.
unsafe fn get<T: Copy>(p: *const T) -> T {
    // SAFETY: forwarded from the caller.
    unsafe { p.read() }
}

// ---------------------------------------------------------------------------
// storage
// ---------------------------------------------------------------------------

/// `sizeof(UmiropeRope)`: the bytes one rope needs ([`UMIROPE_ROPE_SIZE`]).
/// (A constant: it returns the size, not a status.)
#[unsafe(no_mangle)]
pub extern "C" fn umirope_rope_size() -> usize {
    size_of::<UmiropeRope>()
}

/// The alignment a rope's storage needs, bytes. (A constant: it returns the
/// alignment, not a status.)
#[unsafe(no_mangle)]
pub extern "C" fn umirope_rope_align() -> usize {
    align_of::<UmiropeRope>()
}

/// The number of points a rope can hold ([`UMIROPE_CAPACITY`]). (A
/// constant: it returns the capacity, not a status.)
#[unsafe(no_mangle)]
pub extern "C" fn umirope_capacity() -> usize {
    UMIROPE_CAPACITY
}

/// The library's major version (the workspace's `version`; a 0.x minor
/// release may break the ABI, so the shared library's SONAME carries the
/// minor: `libumirope.so.0.1`).
pub const UMIROPE_VERSION_MAJOR: u32 = 0;

/// The library's minor version.
pub const UMIROPE_VERSION_MINOR: u32 = 1;

/// The library's patch version.
pub const UMIROPE_VERSION_PATCH: u32 = 0;

/// The version the header was made for, as one number: `major << 16 |
/// minor << 8 | patch`. Compare it with [`umirope_version`] at start-up to
/// catch a header and a library of different versions.
pub const UMIROPE_VERSION: u32 = (UMIROPE_VERSION_MAJOR << 16) | (UMIROPE_VERSION_MINOR << 8) | UMIROPE_VERSION_PATCH;

/// A decimal number from Cargo's version fields, at compile time.
const fn decimal(s: &str) -> u32 {
    let b = s.as_bytes();
    let (mut i, mut n) = (0, 0u32);
    while i < b.len() {
        n = n * 10 + (b[i] - b'0') as u32;
        i += 1;
    }
    n
}

// the header's version is the crate's: a release that forgets to bump one
// of them fails to build
const _: () = assert!(
    UMIROPE_VERSION_MAJOR == decimal(env!("CARGO_PKG_VERSION_MAJOR"))
        && UMIROPE_VERSION_MINOR == decimal(env!("CARGO_PKG_VERSION_MINOR"))
        && UMIROPE_VERSION_PATCH == decimal(env!("CARGO_PKG_VERSION_PATCH"))
);

/// The library's version, as [`UMIROPE_VERSION`] packs it. (A constant:
/// it returns the version, not a status.)
#[unsafe(no_mangle)]
pub extern "C" fn umirope_version() -> u32 {
    UMIROPE_VERSION
}

/// A description to start from: end A locked at the origin, end B free and
/// at rest 100 px below it, a set length of 100 px, and the variant a game
/// should start with, `UMIROPE_VARIANT_RSQRT256_FOLDED` (a library built
/// without it refuses it with `UMIROPE_STATUS_INVALID_ENUM`: set another).
/// Set the fields you need on it rather than on a zeroed struct, so that a
/// field a later version adds starts at its default in your code too.
#[unsafe(no_mangle)]
pub extern "C" fn umirope_rope_desc_default() -> UmiropeRopeDesc {
    let px = |n: i32| n << 16;
    UmiropeRopeDesc {
        a: UmiropeEnd { pos: UmiropeVec2 { x: 0, y: 0 }, vel: UmiropeVec2::default(), locked: 1 },
        b: UmiropeEnd { pos: UmiropeVec2 { x: 0, y: px(100) }, vel: UmiropeVec2::default(), locked: 0 },
        length: px(100),
        variant: UmiropeVariant::Rsqrt256Folded as u32,
    }
}

/// A short, static, NUL-terminated name for a status value
/// (`"ok"`, `"null pointer"`, …; `"unknown status"` for other values).
#[unsafe(no_mangle)]
pub extern "C" fn umirope_status_name(status: i32) -> *const c_char {
    let s: &'static core::ffi::CStr = match status {
        0 => c"ok",
        1 => c"null pointer",
        2 => c"misaligned pointer",
        3 => c"rope not initialised",
        4 => c"value out of range",
        5 => c"invalid enum value",
        6 => c"point deque full",
        7 => c"point deque empty",
        8 => c"rope storage corrupt",
        9 => c"invalid scenery shape",
        10 => c"buffer too small",
        11 => c"unsupported by wrapping",
        12 => c"call out of the frame's order",
        _ => c"unknown status",
    };
    s.as_ptr()
}

/// Initialises a rope in `rope`'s storage from `desc`: the two ends, the set
/// length and the variant, no points, every effect off. Writes every byte
/// of the storage (whatever it held, an initialised rope included), so the
/// result depends on `desc` alone.
///
/// The rope as placed must measure at most 32767 px in its variant's
/// metric (for a new rope, the segment A → B): the path limit, which
/// [`umirope_set_end`], [`umirope_push_point`] and [`umirope_set_variant`]
/// hold too.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`; `OUT_OF_RANGE` for a coordinate, velocity
/// or length outside its domain, or ends further apart than 32767 px in the
/// metric; `INVALID_ENUM` for a variant or `locked` value that names
/// nothing (a variant this build left out names nothing). On error the
/// storage is untouched.
///
/// # Safety
/// `rope` is null or points to [`UMIROPE_ROPE_SIZE`] writable bytes; `desc`
/// is null or points to a readable [`UmiropeRopeDesc`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_rope_init(rope: *mut UmiropeRope, desc: *const UmiropeRopeDesc) -> UmiropeStatus {
    run(|| {
        checked(rope)?;
        checked(desc)?;
        // SAFETY: checked, and the caller guarantees it is readable.
        let d = unsafe { get(desc) };
        let p = Parts {
            a: core_end(&d.a)?,
            b: core_end(&d.b)?,
            length: Fx::from_bits(d.length),
            config: Config::default(),
            points: Points::new(),
        };
        let v = storage::variant(d.variant).ok_or(UmiropeStatus::InvalidEnum)?;
        with_variant!(v, M, R => {
            let r = assemble::<M, R>(&p)?;
            // SAFETY: checked non-null and aligned; the caller guarantees
            // UMIROPE_ROPE_SIZE writable bytes.
            unsafe {
                storage::store(rope.cast::<u8>(), v, &r);
                storage::store_wrap(rope.cast::<u8>(), &storage::WrapBlock::fresh(p.a.pos, p.b.pos));
            }
        });
        Ok(())
    })
}

/// The number of variants, [`UMIROPE_VARIANT_COUNT`]. (A constant: it
/// returns the count, not a status.)
#[unsafe(no_mangle)]
pub extern "C" fn umirope_variant_count() -> u32 {
    UMIROPE_VARIANT_COUNT
}

/// The core's short, static, NUL-terminated name of variant `variant`
/// (`"magnitude+lut256+1"`, `"rsqrt256 folded"`, …), or null for a number
/// that names no variant (past the list, or a variant this build of the
/// library left out).
#[unsafe(no_mangle)]
pub extern "C" fn umirope_variant_name(variant: u32) -> *const c_char {
    match storage::variant(variant) {
        Some(v) => VARIANT_NAMES.as_ptr().wrapping_add(VARIANT_NAME_AT[v.id() as usize]).cast(),
        None => core::ptr::null(),
    }
}

/// Every variant's name, NUL-terminated, one after the other (built at
/// compile time from the core's table).
const VARIANT_NAME_BYTES: usize = {
    let mut n = 0;
    let mut k = 0;
    while k < Variant::ALL.len() {
        n += Variant::ALL[k].name().len() + 1;
        k += 1;
    }
    n
};
static VARIANT_NAMES: [u8; VARIANT_NAME_BYTES] = {
    let mut b = [0u8; VARIANT_NAME_BYTES];
    let (mut at, mut k) = (0, 0);
    while k < Variant::ALL.len() {
        let name = Variant::ALL[k].name().as_bytes();
        let mut i = 0;
        while i < name.len() {
            b[at + i] = name[i];
            i += 1;
        }
        at += name.len() + 1;
        k += 1;
    }
    b
};
/// Where each variant's name starts in [`VARIANT_NAMES`], by its number
/// (0 for a row this build left out: no name is read for it).
const VARIANT_NAME_AT: [usize; Variant::TABLE_ROWS as usize] = {
    let mut o = [0; Variant::TABLE_ROWS as usize];
    let (mut at, mut k) = (0, 0);
    while k < Variant::ALL.len() {
        o[Variant::ALL[k].id() as usize] = at;
        at += Variant::ALL[k].name().len() + 1;
        k += 1;
    }
    o
};

// ---------------------------------------------------------------------------
// options
// ---------------------------------------------------------------------------

/// Applies `f` to the config and validates the result through the core.
///
/// # Safety
/// As [`umirope_set_gravity`].
unsafe fn configure(
    rope: *mut UmiropeRope,
    f: impl FnOnce(Config<Fx>) -> Result<Config<Fx>, UmiropeStatus>,
) -> UmiropeStatus {
    run(|| {
        modify!(rope, r => {
            let c = f(r.config())?;
            r.set_config(c)?;
        })
    })
}

/// Turns gravity on: `g` px/frame² added to each free end every frame, each
/// component in `[-64, 64]`.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`,
/// `OUT_OF_RANGE`.
///
/// # Safety
/// `rope` is null or points to a rope's storage that no one else uses
/// during the call (the same holds for every function taking a rope).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_set_gravity(rope: *mut UmiropeRope, g: UmiropeVec2) -> UmiropeStatus {
    // SAFETY: forwarded from the caller.
    unsafe { configure(rope, |c| Ok(c.with_gravity(fx(g)))) }
}

/// Turns friction on: each free end's velocity is multiplied by `f`, in
/// `[0, 1]` (raw `[0, 65536]`), every frame.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`,
/// `OUT_OF_RANGE`.
///
/// # Safety
/// As [`umirope_set_gravity`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_set_friction(rope: *mut UmiropeRope, f: UmiropeFx) -> UmiropeStatus {
    // SAFETY: forwarded from the caller.
    unsafe { configure(rope, |c| Ok(c.with_friction(Fx::from_bits(f)))) }
}

/// Turns the constraint on as the rigid solve, the source material's: the
/// whole excess is removed every frame, pulling each end along its
/// *current* direction. That bleeds swing energy (about `g/L` of damping a
/// frame: a frictionless 30° swing keeps about 4% of its energy after 10
/// periods); [`umirope_set_solve_arc`] does not, at the same cost.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`.
///
/// # Safety
/// As [`umirope_set_gravity`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_set_solve_rigid(rope: *mut UmiropeRope) -> UmiropeStatus {
    // SAFETY: forwarded from the caller.
    unsafe { configure(rope, |c| Ok(c.with_solve(Solve::Rigid))) }
}

/// Turns the constraint on as the energy-faithful rigid solve: the whole
/// excess is removed every frame, pulling each end along its direction at
/// the start of the frame, so a frictionless swing keeps its energy (the
/// rigid solve of [`umirope_set_solve_rigid`] bleeds it). Same cost.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`.
///
/// # Safety
/// As [`umirope_set_gravity`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_set_solve_arc(rope: *mut UmiropeRope) -> UmiropeStatus {
    // SAFETY: forwarded from the caller.
    unsafe { configure(rope, |c| Ok(c.with_solve(Solve::Arc))) }
}

/// Turns the constraint on as a partial solve: `fraction` of the excess,
/// in `(0, 1]`, is removed every frame (0.2 = 13107 is the source
/// material's "bouncy"), pulling along the current direction as the rigid
/// solve does.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`,
/// `OUT_OF_RANGE`.
///
/// # Safety
/// As [`umirope_set_gravity`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_set_solve_fraction(rope: *mut UmiropeRope, fraction: UmiropeFx) -> UmiropeStatus {
    // SAFETY: forwarded from the caller.
    unsafe { configure(rope, |c| Ok(c.with_solve(Solve::Fraction(Fx::from_bits(fraction))))) }
}

/// Turns the constraint on as a spring: tension `k·excess + c·(stretch
/// rate)` pulls the free ends as an acceleration; `stiffness` `k` in
/// `(0, 1]`, `damping` `c` in `[0, 1]`.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`,
/// `OUT_OF_RANGE`.
///
/// # Safety
/// As [`umirope_set_gravity`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_set_solve_spring(
    rope: *mut UmiropeRope,
    stiffness: UmiropeFx,
    damping: UmiropeFx,
) -> UmiropeStatus {
    let solve = Solve::Spring { stiffness: Fx::from_bits(stiffness), damping: Fx::from_bits(damping) };
    // SAFETY: forwarded from the caller.
    unsafe { configure(rope, |c| Ok(c.with_solve(solve))) }
}

/// Turns reeling on: the set length changes by `rate` px/frame (positive
/// pays line out, `[-256, 256]`), clamped to `[min, max]` with
/// `0 < min ≤ L ≤ max ≤ 32767` px, `L` the set length now: the limits
/// must hold the set length (to reel to limits that leave it out, set the
/// length into them first with [`umirope_set_length`]).
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`;
/// `OUT_OF_RANGE` for a rate, `min` or `max` outside its range, or limits
/// that leave out the set length.
///
/// # Safety
/// As [`umirope_set_gravity`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_set_reel(
    rope: *mut UmiropeRope,
    rate: UmiropeFx,
    min: UmiropeFx,
    max: UmiropeFx,
) -> UmiropeStatus {
    let reel = Reel { rate: Fx::from_bits(rate), min: Fx::from_bits(min), max: Fx::from_bits(max) };
    // SAFETY: forwarded from the caller.
    unsafe { configure(rope, |c| Ok(c.with_reel(reel))) }
}

/// Sets the reel rate (px/frame, `[-256, 256]`), keeping the limits; turns
/// reeling on with limits `(0, 32767]` if it was off.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`,
/// `OUT_OF_RANGE`.
///
/// # Safety
/// As [`umirope_set_gravity`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_set_reel_rate(rope: *mut UmiropeRope, rate: UmiropeFx) -> UmiropeStatus {
    run(|| modify!(rope, r => r.set_reel_rate(Fx::from_bits(rate))?))
}

/// Runs each frame as `2^log2_steps` steps. The argument is a base-2
/// logarithm, not a count: `log2_steps` in `[1, 4]` gives 2, 4, 8 or 16
/// steps a frame (gravity, friction, spring and reel rate scaled to
/// match); 0 turns substeps off (one step a frame).
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`;
/// `OUT_OF_RANGE` for `log2_steps > 4`; `UNSUPPORTED` for substeps on a
/// rope with a throw in flight or a stowed line ([`umirope_get_play_state`]:
/// the play state is the wrapping layer's, which runs one step a frame);
/// `OUT_OF_ORDER` in the middle of a split wrapping frame
/// ([`umirope_wrap_advance`]).
///
/// # Safety
/// As [`umirope_set_gravity`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_set_substeps(rope: *mut UmiropeRope, log2_steps: u8) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let s = unsafe { slot(rope.cast_const()) }?;
        // SAFETY: checked.
        unsafe { at_rest(s) }?;
        // SAFETY: checked; only read.
        if log2_steps != 0 && unsafe { storage::wrap_block(s.base) }.in_play() {
            return Err(UmiropeStatus::Unsupported);
        }
        // SAFETY: forwarded from the caller.
        match unsafe {
            configure(rope, |mut c| {
                c.substeps_log2 = (log2_steps != 0).then_some(log2_steps);
                Ok(c)
            })
        } {
            UmiropeStatus::Ok => Ok(()),
            e => Err(e),
        }
    })
}

/// Turns off the effects whose bits are set in `mask`
/// (`UMIROPE_EFFECT_*`; 0 does nothing).
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`;
/// `INVALID_ENUM` for a bit outside [`UMIROPE_EFFECT_ALL`].
///
/// # Safety
/// As [`umirope_set_gravity`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_clear_effects(rope: *mut UmiropeRope, mask: u32) -> UmiropeStatus {
    // SAFETY: forwarded from the caller.
    unsafe {
        configure(rope, |mut c| {
            if mask & !UMIROPE_EFFECT_ALL != 0 {
                return Err(UmiropeStatus::InvalidEnum);
            }
            if mask & UMIROPE_EFFECT_GRAVITY != 0 {
                c.gravity = None;
            }
            if mask & UMIROPE_EFFECT_FRICTION != 0 {
                c.friction = None;
            }
            if mask & UMIROPE_EFFECT_SOLVE != 0 {
                c.solve = None;
            }
            if mask & UMIROPE_EFFECT_REEL != 0 {
                c.reel = None;
            }
            if mask & UMIROPE_EFFECT_SUBSTEPS != 0 {
                c.substeps_log2 = None;
            }
            Ok(c)
        })
    }
}

/// Writes the bits of the effects that are on (`UMIROPE_EFFECT_*`) to `out`.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`.
///
/// # Safety
/// As [`umirope_set_gravity`]; `out` is null or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_get_effects(rope: *const UmiropeRope, out: *mut u32) -> UmiropeStatus {
    run(|| {
        let c = read!(rope, r => r.config())?;
        checked(out)?;
        let bit = |on: bool, b: u32| if on { b } else { 0 };
        let mask = bit(c.gravity.is_some(), UMIROPE_EFFECT_GRAVITY)
            | bit(c.friction.is_some(), UMIROPE_EFFECT_FRICTION)
            | bit(c.solve.is_some(), UMIROPE_EFFECT_SOLVE)
            | bit(c.reel.is_some(), UMIROPE_EFFECT_REEL)
            | bit(c.substeps_log2.is_some(), UMIROPE_EFFECT_SUBSTEPS);
        // SAFETY: checked; the caller guarantees it is writable.
        unsafe { put(out, mask) };
        Ok(())
    })
}

/// Changes the variant ([`UmiropeVariant`]), keeping the ends, the set
/// length, the points and the effects. The cached interior length and the
/// spring's last length are re-measured in the new variant's metric.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`;
/// `INVALID_ENUM` for a number that names no variant; `OUT_OF_RANGE` if
/// the rope would measure more than 32767 px in the new metric.
///
/// # Safety
/// As [`umirope_set_gravity`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_set_variant(rope: *mut UmiropeRope, variant: u32) -> UmiropeStatus {
    run(|| {
        let p = read!(rope.cast_const(), r => parts(r))?;
        let v = storage::variant(variant).ok_or(UmiropeStatus::InvalidEnum)?;
        // SAFETY: forwarded from the caller (checked just now).
        let s = unsafe { slot(rope.cast_const()) }?;
        if s.variant == v {
            return Ok(());
        }
        with_variant!(v, M, R => {
            let r = assemble::<M, R>(&p)?;
            // SAFETY: the caller guarantees the storage is writable; the
            // slot now names the new variant, whose types `M` and `R` are.
            unsafe { Slot { variant: v, ..s }.store(&r) };
        });
        Ok(())
    })
}

/// Writes the rope's variant ([`UmiropeVariant`] value) to `out`.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`.
///
/// # Safety
/// As [`umirope_get_effects`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_get_variant(rope: *const UmiropeRope, out: *mut u32) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let v = unsafe { slot(rope) }?.variant;
        checked(out)?;
        // SAFETY: checked; the caller guarantees it is writable.
        unsafe { put(out, v.id()) };
        Ok(())
    })
}

/// [`umirope_set_variant`] by one of the four metrics of earlier versions
/// ([`UmiropeMetric`]): the variant with that metric and the 256-entry
/// reciprocal table with one Newton–Raphson step.
///
/// # Errors
/// As [`umirope_set_variant`]; `INVALID_ENUM` for a value that names no
/// [`UmiropeMetric`].
///
/// # Safety
/// As [`umirope_set_gravity`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_set_metric(rope: *mut UmiropeRope, metric: u32) -> UmiropeStatus {
    match METRIC_VARIANTS.get(metric as usize) {
        // SAFETY: forwarded from the caller.
        Some(&v) => unsafe { umirope_set_variant(rope, v) },
        None => run(|| {
            // the rope is checked first, as every call does
            read!(rope.cast_const(), _r => ())?;
            Err(UmiropeStatus::InvalidEnum)
        }),
    }
}

/// Writes the rope's metric as a [`UmiropeMetric`] value to `out`, for a
/// rope of one of the four variants those values name.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`;
/// `OUT_OF_RANGE` for a rope of any other variant (ask
/// [`umirope_get_variant`]).
///
/// # Safety
/// As [`umirope_get_effects`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_get_metric(rope: *const UmiropeRope, out: *mut u32) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let v = unsafe { slot(rope) }?.variant;
        checked(out)?;
        let m = METRIC_VARIANTS.iter().position(|&w| w == v.id()).ok_or(UmiropeStatus::OutOfRange)?;
        // SAFETY: checked; the caller guarantees it is writable.
        unsafe { put(out, m as u32) };
        Ok(())
    })
}

// ---------------------------------------------------------------------------
// stepping
// ---------------------------------------------------------------------------

/// What a frame call runs on the rope, in place.
#[derive(Clone, Copy)]
enum Work {
    Step,
    Advance,
    Constrain,
}

impl Work {
    #[inline(always)]
    fn on<M: Metric, R: Recip>(self, r: &mut FfiRope<M, R>) {
        match self {
            Self::Step => r.step(),
            Self::Advance => r.advance(),
            Self::Constrain => r.constrain(),
        }
    }
}

/// Runs `w` on the rope of a checked storage, in place (no copy of the
/// rope in or out), and leaves its padding zero.
///
/// # Safety
/// `s` is a checked, writable storage that no one else uses during the
/// call.
#[inline(always)]
unsafe fn work_on(s: Slot, w: Work) {
    // SAFETY: checked; only read.
    if !matches!(w, Work::Advance) && unsafe { storage::wrap_block(s.base) }.in_play() {
        // a throw in flight or a stowed line: the wrapping layer's frame
        // round nothing (a checked storage in play has no substeps)
        // SAFETY: forwarded from the caller.
        unsafe { play::plain_frame(s, matches!(w, Work::Constrain)) };
        return;
    }
    with_variant!(s.variant, M, R => {
        // SAFETY: checked; `M` and `R` are its variant's; exclusive.
        w.on(unsafe { storage::place::<M, R>(s.base) });
    });
    // SAFETY: the reference above is gone.
    unsafe { storage::settle(s.base) };
    if !matches!(w, Work::Advance) {
        // SAFETY: as above.
        unsafe { storage::rest_wrap(s.base) };
    }
    if !matches!(w, Work::Constrain) {
        // SAFETY: as above.
        unsafe { storage::clear_pushed(s.base) };
    }
}

/// `OUT_OF_ORDER` for a rope in the middle of a split wrapping frame
/// (after `umirope_wrap_advance`, before its `umirope_wrap_constrain`).
///
/// # Safety
/// `s` is a checked storage.
#[inline(always)]
unsafe fn at_rest(s: Slot) -> Result<(), UmiropeStatus> {
    // SAFETY: checked; only read.
    if unsafe { storage::wrap_block(s.base) }.phase == storage::PHASE_REST {
        Ok(())
    } else {
        Err(UmiropeStatus::OutOfOrder)
    }
}

/// Checks the rope behind `rope` and runs `w` on it in the storage itself.
///
/// # Safety
/// As [`umirope_set_gravity`].
#[inline(always)]
unsafe fn frame(rope: *mut UmiropeRope, w: Work) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let s = unsafe { slot(rope.cast_const()) }?;
        // SAFETY: checked.
        unsafe { at_rest(s) }?;
        // SAFETY: checked; the caller guarantees exclusive, writable bytes.
        unsafe { work_on(s, w) };
        Ok(())
    })
}

/// One frame: reel, spring, Verlet, then the positional solve.
///
/// A free end that would cross the domain's edge is clamped onto it
/// (each coordinate to ±(16384 − 2⁻¹⁶) px): its velocity on that axis is
/// cut to what was left to the edge, and is zero once it rests there; it
/// is not reflected.
///
/// A rope in play (a throw in flight or a stowed line,
/// [`umirope_get_play_state`]) takes the wrapping frame round an empty
/// scenery ([`umirope_wrap_step`] with nothing to wrap on, its events
/// discarded): the throw still runs out of line, the stowed end still
/// follows the hand.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`;
/// `OUT_OF_ORDER` in the middle of a split wrapping frame
/// ([`umirope_wrap_advance`]).
///
/// # Safety
/// As [`umirope_set_gravity`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_step(rope: *mut UmiropeRope) -> UmiropeStatus {
    // SAFETY: forwarded from the caller.
    unsafe { frame(rope, Work::Step) }
}

/// One frame for each of `count` ropes in the array `ropes`, in place.
/// Every rope is checked before any is stepped.
///
/// # Errors
/// `NULL_POINTER` (with `count > 0`), `MISALIGNED`, `NOT_INITIALIZED` or
/// `CORRUPT` if any rope is, `OUT_OF_ORDER` if any is in the middle of a
/// split wrapping frame; then no rope is stepped or changed.
///
/// # Safety
/// `ropes` is null or points to `count` rope storages that no one else
/// uses during the call.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_step_all(ropes: *mut UmiropeRope, count: usize) -> UmiropeStatus {
    run(|| {
        if count == 0 {
            return Ok(());
        }
        checked(ropes)?;
        // SAFETY: the first of the caller's `count` ropes; only read.
        let s = unsafe { slot(ropes.cast_const()) }?;
        let first = s.variant;
        // every rope's phase ORed: none may be mid-frame (one test after
        // the loop, no branch in it)
        // SAFETY: checked; only read.
        let mut phases = unsafe { storage::wrap_block(s.base) }.phase;
        let mut one_variant = true;
        for i in 1..count {
            // SAFETY: inside the caller's array of `count` ropes; only read.
            let s = unsafe { slot(ropes.add(i).cast_const()) }?;
            one_variant &= s.variant == first;
            // SAFETY: checked; only read.
            phases |= unsafe { storage::wrap_block(s.base) }.phase;
        }
        if phases != storage::PHASE_REST {
            return Err(UmiropeStatus::OutOfOrder);
        }
        if one_variant {
            // the engine's usual batch: one dispatch for all of it
            with_variant!(first, M, R => {
                for i in 0..count {
                    let base = ropes.wrapping_add(i).cast::<u8>();
                    // SAFETY: checked just now; only read.
                    if unsafe { storage::wrap_block(base) }.in_play() {
                        // a throw in flight or a stowed line: the wrapping
                        // frame round nothing
                        // SAFETY: as below.
                        unsafe { play::plain_frame(Slot { base, variant: first }, false) };
                        continue;
                    }
                    // SAFETY: checked just now, of this variant (stepping
                    // one rope writes no other); the caller guarantees
                    // exclusive access.
                    unsafe {
                        storage::place::<M, R>(base).step();
                        storage::settle(base);
                        storage::rest_wrap(base);
                        storage::clear_pushed(base);
                    }
                }
            });
            return Ok(());
        }
        for i in 0..count {
            let base = ropes.wrapping_add(i).cast::<u8>();
            // SAFETY: checked just now (stepping one rope writes no other);
            // the variant's number is read again, not trusted.
            let id = unsafe { base.cast::<storage::Header>().read() }.variant;
            if let Some(variant) = storage::variant(id) {
                // SAFETY: checked; the caller guarantees exclusive access.
                unsafe { work_on(Slot { base, variant }, Work::Step) };
            }
        }
        Ok(())
    })
}

/// [`umirope_step_all`] without checking each rope whole first: for the
/// frame loop's ropes, which only this library's calls write.
///
/// It checks the pointer, that every rope has the rope tag and the first
/// rope's variant, and the few bytes that keep a step defined and its
/// meaning the checked one's: each end's `locked` byte (a `bool` in the
/// core's rope) and that no rope is in play or mid-frame. A batch that
/// fails any of these goes to [`umirope_step_all`], which checks it whole
/// and refuses or steps it. Otherwise each rope is stepped as
/// `umirope_step_all` would step it, to the same bytes, for a fraction
/// of the checks' cost (`docs/report/c-abi.md` has both counted).
///
/// What it does not check is the rest of what [`umirope_step_all`] does:
/// every position in the domain, every effect's number in range, the
/// bytes canonical. A storage damaged there is stepped as whatever rope
/// its bytes read as, without undefined behaviour and in bounded time, but
/// not as any rope the library could make, and it may stay non-canonical
/// (and a debug build of the library may stop at an arithmetic overflow).
/// After writing a storage's bytes yourself — restoring a snapshot,
/// loading a save, receiving one — check it once with
/// [`umirope_rope_check`] (or step it with [`umirope_step_all`]).
///
/// # Errors
/// `NULL_POINTER` (with `count > 0`), `MISALIGNED`; and for a batch that
/// goes to [`umirope_step_all`], its errors (then no rope is stepped or
/// changed).
///
/// # Safety
/// As [`umirope_step_all`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_step_all_unchecked(ropes: *mut UmiropeRope, count: usize) -> UmiropeStatus {
    if count == 0 {
        return UmiropeStatus::Ok;
    }
    if ropes.is_null() {
        return UmiropeStatus::NullPointer;
    }
    if !ropes.is_aligned() {
        return UmiropeStatus::Misaligned;
    }
    // SAFETY: non-null and aligned; the caller's first rope; only read.
    let mut faults = storage::BatchFaults::of(unsafe { ropes.cast::<u64>().read() });
    for i in 0..count {
        // SAFETY: inside the caller's array of `count` ropes; only read.
        unsafe { faults.add(ropes.wrapping_add(i).cast::<u8>()) };
    }
    // SAFETY: as above.
    let first = unsafe { ropes.cast::<storage::Header>().read() };
    let faults = faults.any() | (first.magic != storage::MAGIC);
    match STEP_AT_REST.get(first.variant as usize) {
        // SAFETY: every rope has this variant and bytes that read as a
        // rope at rest (`BatchFaults`); the caller guarantees the rest.
        Some(Some(step)) if !faults => unsafe { step(ropes, count) },
        // SAFETY: forwarded from the caller.
        _ => unsafe { step_all_checked(ropes, count) },
    }
}

/// The unchecked step's batch for each variant, by its number (`None`
/// for a row this build left out).
type StepAtRest = unsafe fn(*mut UmiropeRope, usize) -> UmiropeStatus;
static STEP_AT_REST: [Option<StepAtRest>; Variant::TABLE_ROWS as usize] = {
    let mut t: [Option<StepAtRest>; Variant::TABLE_ROWS as usize] = [None; Variant::TABLE_ROWS as usize];
    let mut k = 0;
    while k < Variant::ALL.len() {
        let v = Variant::ALL[k];
        t[v.id() as usize] = Some(with_variant!(v, M, R => step_at_rest::<M, R>));
        k += 1;
    }
    t
};

/// The unchecked step's batch: one frame for each rope, then the padding
/// and the sweep's start as every plain step leaves them.
///
/// # Safety
/// `ropes` points to `count` storages of variant `M`, `R` that
/// [`storage::BatchFaults`] accepted, which no one else uses.
unsafe fn step_at_rest<M: Metric, R: Recip>(ropes: *mut UmiropeRope, count: usize) -> UmiropeStatus {
    for i in 0..count {
        let base = ropes.wrapping_add(i).cast::<u8>();
        // SAFETY: of this variant, with bytes that read as a rope (its
        // `bool`s valid) at rest; stepping one rope writes no other.
        unsafe {
            storage::place::<M, R>(base).step();
            storage::settle(base);
            storage::rest_sweep(base);
            storage::clear_pushed(base);
        }
    }
    UmiropeStatus::Ok
}

/// [`umirope_step_all`], where the unchecked step sends a batch it will
/// not take.
///
/// # Safety
/// As [`umirope_step_all`].
#[cold]
#[inline(never)]
unsafe fn step_all_checked(ropes: *mut UmiropeRope, count: usize) -> UmiropeStatus {
    // SAFETY: forwarded from the caller.
    unsafe { umirope_step_all(ropes, count) }
}

/// Checks the storage behind `rope` whole, as every call but
/// [`umirope_step_all_unchecked`] does: the rope tag, the variant, and the
/// rope itself — every position in the domain, every index, count, tag
/// and effect's number in range, the bytes canonical, the wrap state
/// consistent. For a storage whose bytes were written from outside (a
/// snapshot restored, a save loaded) before it goes to the unchecked step.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`.
///
/// # Safety
/// `rope` is null or points to `UMIROPE_ROPE_SIZE` readable bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_rope_check(rope: *const UmiropeRope) -> UmiropeStatus {
    // SAFETY: forwarded from the caller.
    run(|| unsafe { slot(rope) }.map(|_| ()))
}

/// Reel, spring and Verlet only: an engine's own wrapping runs between
/// this and [`umirope_constrain`].
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`;
/// `OUT_OF_ORDER` in the middle of a split wrapping frame.
///
/// # Safety
/// As [`umirope_set_gravity`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_advance(rope: *mut UmiropeRope) -> UmiropeStatus {
    // SAFETY: forwarded from the caller.
    unsafe { frame(rope, Work::Advance) }
}

/// The positional solve only (a spring rope does nothing here); for a
/// rope in play, the wrapping layer's constrain round an empty scenery, as
/// in [`umirope_step`].
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`;
/// `OUT_OF_ORDER` in the middle of a split wrapping frame.
///
/// # Safety
/// As [`umirope_set_gravity`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_constrain(rope: *mut UmiropeRope) -> UmiropeStatus {
    // SAFETY: forwarded from the caller.
    unsafe { frame(rope, Work::Constrain) }
}

// ---------------------------------------------------------------------------
// ends and lengths
// ---------------------------------------------------------------------------

/// Writes end `side` ([`UmiropeSide`]) to `out`: position, velocity
/// (`pos − prev`, px/frame) and whether it is locked.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`,
/// `INVALID_ENUM`.
///
/// # Safety
/// As [`umirope_get_effects`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_get_end(rope: *const UmiropeRope, side: u32, out: *mut UmiropeEnd) -> UmiropeStatus {
    run(|| {
        let (a, b) = read!(rope, r => (*r.a(), *r.b()))?;
        let side = self::side(side)?;
        checked(out)?;
        let e = c_end(match side {
            Side::A => &a,
            Side::B => &b,
        });
        // SAFETY: checked; the caller guarantees it is writable.
        unsafe { put(out, e) };
        Ok(())
    })
}

/// Replaces end `side` ([`UmiropeSide`]) with `end` (a locked end is set at
/// rest: its `vel` is ignored). This is how an engine drags or teleports an
/// end. The rope as placed — the whole path A → points → B in its metric —
/// must still measure at most 32767 px.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`,
/// `INVALID_ENUM`; `OUT_OF_RANGE` for `pos` or `pos − vel` outside the
/// domain (|x| ≤ 16384 − 2⁻¹⁶ px), or a path A → points → B longer than
/// 32767 px.
///
/// # Safety
/// As [`umirope_set_gravity`]; `end` is null or readable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_set_end(rope: *mut UmiropeRope, side: u32, end: *const UmiropeEnd) -> UmiropeStatus {
    run(|| {
        modify!(rope, r => {
            let side = self::side(side)?;
            checked(end)?;
            // SAFETY: checked; the caller guarantees it is readable.
            let e = core_end(&unsafe { get(end) })?;
            r.set_end(side, e)?;
            path_fits(&r)?;
        })
    })
}

/// Locks (`locked = 1`) or frees (`0`) end `side`, keeping its position and
/// velocity.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`,
/// `INVALID_ENUM`.
///
/// # Safety
/// As [`umirope_set_gravity`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_set_locked(rope: *mut UmiropeRope, side: u32, locked: u8) -> UmiropeStatus {
    run(|| {
        modify_any!(rope, r => {
            let (side, locked) = (self::side(side)?, flag(locked)?);
            r.set_locked(side, locked);
        })
    })
}

/// Writes the set length `L` (px) to `out`.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`.
///
/// # Safety
/// As [`umirope_get_effects`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_get_length(rope: *const UmiropeRope, out: *mut UmiropeFx) -> UmiropeStatus {
    run(|| {
        let v = read!(rope, r => r.length().to_bits())?;
        checked(out)?;
        // SAFETY: checked; the caller guarantees it is writable.
        unsafe { put(out, v) };
        Ok(())
    })
}

/// Sets the set length `L`, px, in `(0, 32767]` and, with reeling on,
/// in the reel's `[min, max]` ([`umirope_set_reel`]).
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`;
/// `OUT_OF_RANGE` outside those.
///
/// # Safety
/// As [`umirope_set_gravity`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_set_length(rope: *mut UmiropeRope, length: UmiropeFx) -> UmiropeStatus {
    run(|| modify_any!(rope, r => r.set_length(Fx::from_bits(length))?))
}

/// Writes the measured length now (px, in the rope's metric: the whole path
/// end A → points → end B) to `out`. The rope as placed measures at most
/// 32767 px; ends flung apart in motion can stretch it past that, and the
/// figure then saturates.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`.
///
/// # Safety
/// As [`umirope_get_effects`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_measured_length(rope: *const UmiropeRope, out: *mut UmiropeFx) -> UmiropeStatus {
    run(|| {
        let v = read_measured!(rope, r => r.measured_length().to_bits())?;
        checked(out)?;
        // SAFETY: checked; the caller guarantees it is writable.
        unsafe { put(out, v) };
        Ok(())
    })
}

// ---------------------------------------------------------------------------
// points
// ---------------------------------------------------------------------------

/// Writes the number of points between the ends to `out`.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`.
///
/// # Safety
/// As [`umirope_get_effects`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_point_count(rope: *const UmiropeRope, out: *mut usize) -> UmiropeStatus {
    run(|| {
        let n = read!(rope, r => r.points().len())?;
        checked(out)?;
        // SAFETY: checked; the caller guarantees it is writable.
        unsafe { put(out, n) };
        Ok(())
    })
}

/// Writes point `index` (0 = end A's neighbour) to `out`.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`;
/// `OUT_OF_RANGE` if `index` is not below the point count.
///
/// # Safety
/// As [`umirope_get_effects`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_get_point(
    rope: *const UmiropeRope,
    index: usize,
    out: *mut UmiropeVec2,
) -> UmiropeStatus {
    run(|| {
        let p = read!(rope, r => r.points().get(index))?;
        checked(out)?;
        let p = p.ok_or(UmiropeStatus::OutOfRange)?;
        // SAFETY: checked; the caller guarantees it is writable.
        unsafe { put(out, c_vec(p)) };
        Ok(())
    })
}

/// Pushes point `p` on end `side`'s end of the deque ([`UmiropeSide`]): a
/// wrap point the engine found, or a pulley.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`,
/// `INVALID_ENUM`; `FULL` at [`UMIROPE_CAPACITY`] points; `OUT_OF_RANGE`
/// for a coordinate with |x| > 16384 − 2⁻¹⁶ px, or if the rope's path
/// A → points → B would measure more than 32767 px with the point.
///
/// # Safety
/// As [`umirope_set_gravity`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_push_point(rope: *mut UmiropeRope, side: u32, p: UmiropeVec2) -> UmiropeStatus {
    run(|| {
        let (front, n);
        modify!(rope, r => {
            let side = self::side(side)?;
            (front, n) = (side == Side::A, r.points().len());
            match side {
                Side::A => r.push_front(fx(p))?,
                Side::B => r.push_back(fx(p))?,
            }
            path_fits(&r)?;
        })?;
        // the wrap deque in lock-step: a pushed point is pinned
        // SAFETY: a checked storage (just written); the caller guarantees
        // it is writable.
        unsafe { storage::edit_wrap(rope.cast(), |w| w.push(front, n)) };
        Ok(())
    })
}

/// Pops the point next to end `side` ([`UmiropeSide`]) and writes it to
/// `out`, which may be null to discard it.
///
/// # Errors
/// `NULL_POINTER` (rope), `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`,
/// `INVALID_ENUM`; `EMPTY` with no points.
///
/// # Safety
/// As [`umirope_set_gravity`]; `out` is null or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_pop_point(rope: *mut UmiropeRope, side: u32, out: *mut UmiropeVec2) -> UmiropeStatus {
    run(|| {
        let popped: Vec2<Fx>;
        let (front, n);
        modify!(rope, r => {
            let side = self::side(side)?;
            if !out.is_null() {
                checked(out)?;
            }
            (front, n) = (side == Side::A, r.points().len());
            popped = match side {
                Side::A => r.pop_front()?,
                Side::B => r.pop_back()?,
            };
        })?;
        // SAFETY: as in `umirope_push_point`.
        unsafe { storage::edit_wrap(rope.cast(), |w| w.pop(front, n)) };
        if !out.is_null() {
            // SAFETY: checked; the caller guarantees it is writable.
            unsafe { put(out, c_vec(popped)) };
        }
        Ok(())
    })
}

#[cfg(all(feature = "panic-handler", not(test)))]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    // Unreachable from the exported functions (see the crate doc); a
    // console has nowhere to report to, so halt here for the debugger.
    loop {
        core::hint::spin_loop();
    }
}

/// The unwinder's personality routine, which nothing calls: the C build
/// aborts on a panic (and no exported function reaches one), but the
/// precompiled `core` refers to the routine from the objects that hold its
/// formatting code, and the wrap layer's objects (which hold the `Display`
/// impls of its errors beside the code the C ABI calls) bring those in.
/// With `std` linked, `std` defines it.
#[cfg(all(feature = "panic-handler", not(test)))]
#[unsafe(no_mangle)]
pub extern "C" fn rust_eh_personality() {}

#[cfg(test)]
mod tests;
