//! The C types and constants of the ABI: the opaque rope, the vectors
//! and ends, the status codes, the variants, the effect bits, the version,
//! and the calls that only report a constant of them.

use core::ffi::c_char;
use core::mem::{align_of, size_of};

use umirope::{Error, Metric, Recip, Variant, with_variant};

use crate::storage::{self, View};

/// A 16.16 fixed-point number, raw bits: `value = bits / 65536`.
pub type UmiropeFx = i32;

/// Points a rope can hold between its ends (wrap points, pulleys).
pub const UMIROPE_CAPACITY: usize = 16;

/// Size of the opaque storage in 64-bit words.
pub const UMIROPE_ROPE_WORDS: usize = 44;

/// Size of a `UmiropeRope` in bytes (RAM cost of one rope).
pub const UMIROPE_ROPE_SIZE: usize = UMIROPE_ROPE_WORDS * 8;

/// A rope's storage: opaque to C, `UMIROPE_ROPE_SIZE` bytes. Declare it
/// anywhere (static, stack, inside an engine struct), then call
/// `umirope_rope_init()`. Copying it with `memcpy` copies the rope, and two
/// ropes in the same state have the same bytes.
#[repr(C)]
pub struct UmiropeRope {
    pub(crate) opaque: [u64; UMIROPE_ROPE_WORDS],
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
    /// rejected with `UMIROPE_STATUS_INVALID_ENUM`.
    pub locked: u8,
}

/// What `umirope_rope_init()` needs: the two ends, the set length and the
/// variant. Every effect starts off; turn effects on with the setters.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct UmiropeRopeDesc {
    /// End A (the front of the point deque).
    pub a: UmiropeEnd,
    /// End B (the back of the point deque).
    pub b: UmiropeEnd,
    /// The set length `L`, px, in `(0, 32767]`.
    pub length: UmiropeFx,
    /// A `UmiropeVariant` value.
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
    /// A pointer was not aligned for its type (see `umirope_rope_align()`).
    Misaligned = 2,
    /// The rope storage was never initialised by `umirope_rope_init()`
    /// (its rope tag is not there), or a scenery was never made by
    /// `umirope_scenery_init()` (its scenery tag is not there).
    NotInitialized = 3,
    /// A number outside its domain (a coordinate with |x| > 16384 − 2⁻¹⁶
    /// px, a length outside `(0, 32767]`, a rope that would measure more
    /// than 32767 px, a point index past the end, …).
    OutOfRange = 4,
    /// An enum or boolean argument that names no variant.
    InvalidEnum = 5,
    /// The point deque is full (`UMIROPE_CAPACITY` points).
    Full = 6,
    /// The point deque is empty.
    Empty = 7,
    /// The storage carries the rope tag but is not a rope: a damaged
    /// snapshot (an index, count, tag, substep count or flag out of range,
    /// a position outside the domain, a length out of range, a byte that
    /// should be zero). Every call refuses it and leaves it as it is. For
    /// a scenery: its words changed since `umirope_scenery_init()` wrote them
    /// (its check word does not match: `UmiropeScenery`).
    Corrupt = 8,
    /// A scenery shape is invalid (a box with `min` not below `max`, a
    /// polygon that is not strictly convex, a polyline that folds back, a
    /// vertex outside the domain, …): `umirope_scenery_check()` names the
    /// shape and the problem.
    InvalidShape = 9,
    /// A caller buffer is shorter than the call needs (the scenery's
    /// memory: `umirope_scenery_sizes()`).
    BufferTooSmall = 10,
    /// The rope asks for something the wrapping layer does not do:
    /// substeps (`umirope_set_substeps()`) on a wrapping call, a throw or a
    /// release, or substeps on a rope in play. Wrapping runs one step a
    /// frame.
    Unsupported = 11,
    /// A call out of the split wrapping frame's order: the frame is
    /// `umirope_wrap_advance()`, then `umirope_wrap_sweep()`, then
    /// `umirope_wrap_constrain()`, each once; while it is open (after the
    /// advance, before its constrain) every other stepping call, and
    /// `umirope_set_substeps()`, `umirope_throw()` and `umirope_release()`, are
    /// refused with this.
    OutOfOrder = 12,
}

/// The variants: every row of the core's table (`umirope::Variant`), by
/// its number there (a stable number: a new variant is only ever
/// appended). Each names how a segment is measured and how its reciprocal
/// is taken; `umirope_variant_name()` spells the core's name. The header's
/// list is checked against the core's table by `tests/header.rs`.
///
/// Accuracy and cost of each: `docs/ACCURACY.md` and
/// `docs/PERFORMANCE.md` (the report's rows are these variants).
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UmiropeVariant {
    /// Exact Euclidean `√(x² + y²)` (integer square root, ≤ ½ ulp),
    /// reciprocal by the 256-entry table with one Newton–Raphson step.
    MagnitudeNr1 = 0,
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
    /// 256 entries, one step.
    Rsqrt256Nr1 = 9,
    /// 256 entries, two steps.
    Rsqrt256Nr2 = 10,
    /// 256 entries with the Newton–Raphson step folded into the table (one
    /// multiply): the cheapest variant under 1 px of end error.
    Rsqrt256Folded = 11,
    /// `max(M, 7/8·M + 1/2·m)` (−2.99%…+0.78%, shifts and adds), reciprocal
    /// by the 256-entry table, no step.
    OctagonalNr0 = 12,
    /// The same, one step.
    OctagonalNr1 = 13,
    /// `|x| + |y|` (up to +41.4% at 45°, exact on the axes, no multiply),
    /// reciprocal by the 256-entry table, no step.
    ManhattanNr0 = 14,
    /// The same, one step.
    ManhattanNr1 = 15,
    /// The same, the step folded into the table.
    ManhattanFolded = 16,
    /// Manhattan, the source material's integer table.
    ManhattanInt = 17,
}

/// The number of variants (`UmiropeVariant` values are `0` to
/// `UMIROPE_VARIANT_COUNT − 1`).
pub const UMIROPE_VARIANT_COUNT: u32 = 18;
const _: () = assert!(UMIROPE_VARIANT_COUNT == Variant::TABLE_ROWS, "the C list is the core's table");
const _: () = assert!(UmiropeVariant::ManhattanInt as u32 + 1 == Variant::TABLE_ROWS);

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
/// Substeps: the frame runs as `2^substeps_log2` smaller steps.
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
            MetricId::MagnitudeFolded => Some(2),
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

/// `sizeof(UmiropeRope)`: the bytes one rope needs (`UMIROPE_ROPE_SIZE`).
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

/// The number of points a rope can hold (`UMIROPE_CAPACITY`). (A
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
/// minor << 8 | patch`. Compare it with `umirope_version()` at start-up to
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

/// The library's version, as `UMIROPE_VERSION` packs it. (A constant:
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
