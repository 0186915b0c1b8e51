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
//! # Units
//!
//! Every number is raw 16.16 fixed point in an `int32_t` ([`UmiropeFx`]):
//! `value_px = bits / 65536`. px, px/frame, px/frame² at a fixed 60 Hz step,
//! +x right, +y down — the core's units (see the `umirope` crate).
//!
//! # Status codes
//!
//! Every function that touches a rope returns a [`UmiropeStatus`]. A bad
//! argument — a null or misaligned pointer, a rope that was never
//! initialised, a value out of its domain, an enum value that names no
//! variant, a push on a full deque or a pop from an empty one — returns an
//! error and **changes nothing**: neither the rope nor any output.
//!
//! # Variants
//!
//! One rope type for C: capacity [`UMIROPE_CAPACITY`] points, reciprocal by
//! the 256-entry table with one Newton–Raphson step, and a metric chosen at
//! run time ([`UmiropeMetric`]), kept as an enum inside the opaque storage.
//! Each metric is its own monomorphised core rope; the dispatch is one
//! `match` per call, not per operation.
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

use core::ffi::c_char;
use core::mem::{align_of, offset_of, size_of};

use umirope::{
    Config, End, Error, Fx, Lut, Magnitude, MagnitudeLut, Manhattan, Metric, Octagonal, Points, Reel, Rope, Side,
    Solve, Vec2,
};

/// A 16.16 fixed-point number, raw bits: `value = bits / 65536`.
pub type UmiropeFx = i32;

/// Points a rope can hold between its ends (wrap points, pulleys).
pub const UMIROPE_CAPACITY: usize = 16;

/// Size of the opaque storage in 64-bit words.
pub const UMIROPE_ROPE_WORDS: usize = 40;

/// Size of a [`UmiropeRope`] in bytes (RAM cost of one rope).
pub const UMIROPE_ROPE_SIZE: usize = UMIROPE_ROPE_WORDS * 8;

/// The storage tag that marks an initialised rope ("UMR" and layout version 1).
const MAGIC: u32 = 0x554D_5201;

/// A rope's storage: opaque to C, [`UMIROPE_ROPE_SIZE`] bytes. Declare it
/// anywhere (static, stack, inside an engine struct), then call
/// [`umirope_rope_init`]. Copying it with `memcpy` copies the rope.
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
    /// Position, px, each coordinate in `[-16384, 16384)`.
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
/// metric. Every effect starts off; turn effects on with the setters.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct UmiropeRopeDesc {
    /// End A (the front of the point deque).
    pub a: UmiropeEnd,
    /// End B (the back of the point deque).
    pub b: UmiropeEnd,
    /// The set length `L`, px, in `(0, 32767]`.
    pub length: UmiropeFx,
    /// A [`UmiropeMetric`] value.
    pub metric: u32,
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
    /// The rope storage was never initialised by [`umirope_rope_init`].
    NotInitialized = 3,
    /// A number outside its domain (a coordinate outside `[-16384, 16384)`,
    /// a length outside `(0, 32767]`, a point index past the end, …).
    OutOfRange = 4,
    /// An enum or boolean argument that names no variant.
    InvalidEnum = 5,
    /// The point deque is full ([`UMIROPE_CAPACITY`] points).
    Full = 6,
    /// The point deque is empty.
    Empty = 7,
}

/// How segment lengths are measured (the core's `Metric`).
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UmiropeMetric {
    /// Exact Euclidean `√(x² + y²)` (integer square root, ≤ ½ ulp).
    Magnitude = 0,
    /// Euclidean by the 256-entry reciprocal-square-root table, one
    /// Newton–Raphson step.
    MagnitudeLut = 1,
    /// `|x| + |y|`: up to +41.4% at 45°, exact on the axes, no multiply.
    Manhattan = 2,
    /// `max(M, 7/8·M + 1/2·m)`: −2.98%…+0.78%, shifts and adds only.
    Octagonal = 3,
}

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
/// Substeps: the frame runs as `2^k` smaller steps.
pub const UMIROPE_EFFECT_SUBSTEPS: u32 = 16;
/// Every effect bit.
pub const UMIROPE_EFFECT_ALL: u32 = 31;

type FfiRope<M> = Rope<Fx, M, Lut<256, 1>, UMIROPE_CAPACITY>;

/// The rope of each metric. `repr(u32)`: the tag is a `u32` at offset 0, so
/// it can be checked before the storage is read as this type.
#[repr(u32)]
#[derive(Clone, Copy)]
enum Inner {
    Magnitude(FfiRope<Magnitude>) = 0,
    MagnitudeLut(FfiRope<MagnitudeLut<256, 1>>) = 1,
    Manhattan(FfiRope<Manhattan>) = 2,
    Octagonal(FfiRope<Octagonal>) = 3,
}

/// What the opaque storage holds once initialised.
#[repr(C)]
#[derive(Clone, Copy)]
struct State {
    magic: u32,
    inner: Inner,
}

// The storage must hold the state: checked at compile time, on every target.
const _: () = assert!(size_of::<State>() <= size_of::<UmiropeRope>(), "UMIROPE_ROPE_WORDS is too small");
const _: () = assert!(align_of::<State>() <= align_of::<UmiropeRope>(), "UmiropeRope is under-aligned");
const _: () = assert!(offset_of!(State, magic) == 0);
// The RAM budget of the core rope itself, on 64-bit targets (usize indices).
#[cfg(target_pointer_width = "64")]
const _: () = assert!(size_of::<FfiRope<Magnitude>>() == CORE_ROPE_BYTES);
#[cfg(target_pointer_width = "64")]
// magic and tag, 4 bytes each: the core rope is 4-byte aligned
const _: () = assert!(size_of::<State>() == CORE_ROPE_BYTES + 8);

/// `size_of` a core `FxRope<16>` on a 64-bit target: 8 bytes per point
/// plus 120 bytes (ends, cached lengths, config, deque indices).
#[cfg(target_pointer_width = "64")]
const CORE_ROPE_BYTES: usize = 120 + 8 * UMIROPE_CAPACITY;

/// ROM cost of the tables the library links, bytes: the 256-entry
/// reciprocal table (every metric, 512 B) and the 256-entry
/// reciprocal-square-root table ([`UmiropeMetric::MagnitudeLut`], 512 B).
pub const UMIROPE_TABLE_BYTES: usize = 1024;
const _: () =
    assert!(UMIROPE_TABLE_BYTES == <Lut<256, 1> as umirope::Recip>::TABLE_BYTES + MagnitudeLut::<256, 1>::TABLE_BYTES);

macro_rules! each {
    ($inner:expr, $r:ident => $body:expr) => {
        match $inner {
            Inner::Magnitude($r) => $body,
            Inner::MagnitudeLut($r) => $body,
            Inner::Manhattan($r) => $body,
            Inner::Octagonal($r) => $body,
        }
    };
}

/// Everything a rope is, metric aside: what a change of metric carries over.
struct Parts {
    a: End<Fx>,
    b: End<Fx>,
    length: Fx,
    config: Config<Fx>,
    points: Points<Vec2<Fx>, UMIROPE_CAPACITY>,
}

fn parts<M: Metric>(r: &FfiRope<M>) -> Parts {
    Parts { a: *r.a(), b: *r.b(), length: r.length(), config: *r.config(), points: *r.points() }
}

/// A rope of metric `M` from `p`: made, its points pushed, and its config
/// set last so the spring's previous length is measured with the points.
fn assemble<M: Metric>(p: &Parts) -> Result<FfiRope<M>, Error> {
    let mut r = FfiRope::<M>::new(p.a, p.b, p.length, Config::default())?;
    for q in p.points.iter() {
        r.push_back(q)?;
    }
    r.set_config(p.config)?;
    Ok(r)
}

impl Inner {
    fn from_parts(metric: u32, p: &Parts) -> Result<Self, UmiropeStatus> {
        let inner = match metric {
            0 => Self::Magnitude(assemble(p)?),
            1 => Self::MagnitudeLut(assemble(p)?),
            2 => Self::Manhattan(assemble(p)?),
            3 => Self::Octagonal(assemble(p)?),
            _ => return Err(UmiropeStatus::InvalidEnum),
        };
        Ok(inner)
    }

    fn metric(&self) -> u32 {
        match self {
            Self::Magnitude(_) => UmiropeMetric::Magnitude as u32,
            Self::MagnitudeLut(_) => UmiropeMetric::MagnitudeLut as u32,
            Self::Manhattan(_) => UmiropeMetric::Manhattan as u32,
            Self::Octagonal(_) => UmiropeMetric::Octagonal as u32,
        }
    }

    fn parts(&self) -> Parts {
        each!(self, r => parts(r))
    }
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

/// The state behind `rope`, after checking the pointer, the magic tag and
/// the metric tag.
///
/// # Safety
/// `rope` is null or points to `UMIROPE_ROPE_SIZE` readable bytes that no
/// one else accesses for `'a`.
unsafe fn state<'a>(rope: *const UmiropeRope) -> Result<&'a State, UmiropeStatus> {
    checked(rope)?;
    let base = rope.cast::<u8>();
    // SAFETY: non-null and aligned for UmiropeRope, whose alignment is at
    // least u32's; offset 0 and the tag offset are inside the storage
    // (const-asserted sizes). The caller guarantees the bytes are readable.
    let (magic, tag) = unsafe { (base.cast::<u32>().read(), base.add(offset_of!(State, inner)).cast::<u32>().read()) };
    if magic != MAGIC || tag > UmiropeMetric::Octagonal as u32 {
        return Err(UmiropeStatus::NotInitialized);
    }
    // SAFETY: the storage was written as a `State` by `umirope_rope_init`
    // (magic and enum tag check out), is large and aligned enough
    // (const-asserted), and the caller guarantees exclusive access.
    Ok(unsafe { &*rope.cast::<State>() })
}

/// [`state`], mutable.
///
/// # Safety
/// As [`state`], and the bytes are writable.
unsafe fn state_mut<'a>(rope: *mut UmiropeRope) -> Result<&'a mut State, UmiropeStatus> {
    // SAFETY: forwarded from the caller.
    unsafe { state(rope) }?;
    // SAFETY: as in `state`, and the caller guarantees the bytes are
    // writable and not aliased.
    Ok(unsafe { &mut *rope.cast::<State>() })
}

/// Writes `v` to a checked output pointer.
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
        _ => c"unknown status",
    };
    s.as_ptr()
}

/// Initialises a rope in `rope`'s storage from `desc`: the two ends, the set
/// length and the metric, no points, every effect off. Overwrites whatever
/// the storage held (an initialised rope included).
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`; `OUT_OF_RANGE` for a coordinate, velocity
/// or length outside its domain; `INVALID_ENUM` for a metric or `locked`
/// value that names nothing. On error the storage is untouched.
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
        let inner = Inner::from_parts(d.metric, &p)?;
        // SAFETY: checked non-null and aligned; the caller guarantees
        // UMIROPE_ROPE_SIZE writable bytes, which hold a State (const-asserted).
        unsafe { put(rope.cast::<State>(), State { magic: MAGIC, inner }) };
        Ok(())
    })
}

// ---------------------------------------------------------------------------
// options
// ---------------------------------------------------------------------------

/// Applies `f` to the config and validates the result through the core.
///
/// # Safety
/// As [`state_mut`].
unsafe fn configure(
    rope: *mut UmiropeRope,
    f: impl FnOnce(Config<Fx>) -> Result<Config<Fx>, UmiropeStatus>,
) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let s = unsafe { state_mut(rope) }?;
        each!(&mut s.inner, r => {
            let c = f(*r.config())?;
            r.set_config(c)?;
        });
        Ok(())
    })
}

/// Turns gravity on: `g` px/frame² added to each free end every frame, each
/// component in `[-64, 64]`.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `OUT_OF_RANGE`.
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
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `OUT_OF_RANGE`.
///
/// # Safety
/// As [`umirope_set_gravity`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_set_friction(rope: *mut UmiropeRope, f: UmiropeFx) -> UmiropeStatus {
    // SAFETY: forwarded from the caller.
    unsafe { configure(rope, |c| Ok(c.with_friction(Fx::from_bits(f)))) }
}

/// Turns the constraint on as the rigid solve: the whole excess is removed
/// every frame.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`.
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
/// the start of the frame (a frictionless swing keeps its energy).
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`.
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
/// material's "bouncy").
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `OUT_OF_RANGE`.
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
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `OUT_OF_RANGE`.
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
/// `0 < min ≤ max ≤ 32767` px.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `OUT_OF_RANGE`.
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
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `OUT_OF_RANGE`.
///
/// # Safety
/// As [`umirope_set_gravity`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_set_reel_rate(rope: *mut UmiropeRope, rate: UmiropeFx) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let s = unsafe { state_mut(rope) }?;
        each!(&mut s.inner, r => r.set_reel_rate(Fx::from_bits(rate))?);
        Ok(())
    })
}

/// Runs each frame as `2^log2` steps (`log2` in `[1, 4]`: 2 to 16 steps,
/// gravity, friction, spring and reel rate scaled to match); 0 turns
/// substeps off.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `OUT_OF_RANGE`.
///
/// # Safety
/// As [`umirope_set_gravity`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_set_substeps(rope: *mut UmiropeRope, log2: u8) -> UmiropeStatus {
    // SAFETY: forwarded from the caller.
    unsafe { configure(rope, |c| Ok(Config { substeps_log2: (log2 != 0).then_some(log2), ..c })) }
}

/// Turns off the effects whose bits are set in `mask`
/// (`UMIROPE_EFFECT_*`; 0 does nothing).
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`; `INVALID_ENUM` for a
/// bit outside [`UMIROPE_EFFECT_ALL`].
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
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`.
///
/// # Safety
/// As [`umirope_set_gravity`]; `out` is null or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_get_effects(rope: *const UmiropeRope, out: *mut u32) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let s = unsafe { state(rope) }?;
        checked(out)?;
        let c = each!(&s.inner, r => *r.config());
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

/// Changes the metric ([`UmiropeMetric`]), keeping the ends, the set
/// length, the points and the effects. The cached interior length is
/// re-measured in the new metric.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`; `INVALID_ENUM` for an
/// unknown metric; `OUT_OF_RANGE` if the interior length would pass
/// 32767 px in the new metric.
///
/// # Safety
/// As [`umirope_set_gravity`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_set_metric(rope: *mut UmiropeRope, metric: u32) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let s = unsafe { state_mut(rope) }?;
        if s.inner.metric() == metric {
            return Ok(());
        }
        s.inner = Inner::from_parts(metric, &s.inner.parts())?;
        Ok(())
    })
}

/// Writes the rope's metric ([`UmiropeMetric`] value) to `out`.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`.
///
/// # Safety
/// As [`umirope_get_effects`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_get_metric(rope: *const UmiropeRope, out: *mut u32) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let s = unsafe { state(rope) }?;
        checked(out)?;
        // SAFETY: checked; the caller guarantees it is writable.
        unsafe { put(out, s.inner.metric()) };
        Ok(())
    })
}

// ---------------------------------------------------------------------------
// stepping
// ---------------------------------------------------------------------------

/// One frame: reel, spring, Verlet, then the positional solve.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`.
///
/// # Safety
/// As [`umirope_set_gravity`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_step(rope: *mut UmiropeRope) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let s = unsafe { state_mut(rope) }?;
        each!(&mut s.inner, r => r.step());
        Ok(())
    })
}

/// One frame for each of `count` ropes in the array `ropes`. Every rope is
/// checked before any is stepped.
///
/// # Errors
/// `NULL_POINTER` (with `count > 0`), `MISALIGNED`, `NOT_INITIALIZED` if
/// any rope is not initialised; then no rope is stepped.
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
        for i in 0..count {
            // SAFETY: inside the caller's array of `count` ropes.
            unsafe { state(ropes.add(i)) }?;
        }
        for i in 0..count {
            // SAFETY: as above; checked just now.
            let s = unsafe { state_mut(ropes.add(i)) }?;
            each!(&mut s.inner, r => r.step());
        }
        Ok(())
    })
}

/// Reel, spring and Verlet only: an engine's own wrapping runs between
/// this and [`umirope_constrain`].
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`.
///
/// # Safety
/// As [`umirope_set_gravity`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_advance(rope: *mut UmiropeRope) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let s = unsafe { state_mut(rope) }?;
        each!(&mut s.inner, r => r.advance());
        Ok(())
    })
}

/// The positional solve only (a spring rope does nothing here).
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`.
///
/// # Safety
/// As [`umirope_set_gravity`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_constrain(rope: *mut UmiropeRope) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let s = unsafe { state_mut(rope) }?;
        each!(&mut s.inner, r => r.constrain());
        Ok(())
    })
}

// ---------------------------------------------------------------------------
// ends and lengths
// ---------------------------------------------------------------------------

/// Writes end `side` ([`UmiropeSide`]) to `out`: position, velocity
/// (`pos − prev`, px/frame) and whether it is locked.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `INVALID_ENUM`.
///
/// # Safety
/// As [`umirope_get_effects`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_get_end(rope: *const UmiropeRope, side: u32, out: *mut UmiropeEnd) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let s = unsafe { state(rope) }?;
        let side = self::side(side)?;
        checked(out)?;
        let e = each!(&s.inner, r => c_end(r.end(side)));
        // SAFETY: checked; the caller guarantees it is writable.
        unsafe { put(out, e) };
        Ok(())
    })
}

/// Replaces end `side` ([`UmiropeSide`]) with `end` (a locked end is set at
/// rest: its `vel` is ignored). This is how an engine drags or teleports an
/// end.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `INVALID_ENUM`,
/// `OUT_OF_RANGE` (`pos` or `pos − vel` outside `[-16384, 16384)`).
///
/// # Safety
/// As [`umirope_set_gravity`]; `end` is null or readable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_set_end(rope: *mut UmiropeRope, side: u32, end: *const UmiropeEnd) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let s = unsafe { state_mut(rope) }?;
        let side = self::side(side)?;
        checked(end)?;
        // SAFETY: checked; the caller guarantees it is readable.
        let e = core_end(&unsafe { get(end) })?;
        each!(&mut s.inner, r => r.set_end(side, e)?);
        Ok(())
    })
}

/// Locks (`locked = 1`) or frees (`0`) end `side`, keeping its position and
/// velocity.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `INVALID_ENUM`.
///
/// # Safety
/// As [`umirope_set_gravity`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_set_locked(rope: *mut UmiropeRope, side: u32, locked: u8) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let s = unsafe { state_mut(rope) }?;
        let (side, locked) = (self::side(side)?, flag(locked)?);
        each!(&mut s.inner, r => r.set_locked(side, locked));
        Ok(())
    })
}

/// Writes the set length `L` (px) to `out`.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`.
///
/// # Safety
/// As [`umirope_get_effects`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_get_length(rope: *const UmiropeRope, out: *mut UmiropeFx) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let s = unsafe { state(rope) }?;
        checked(out)?;
        // SAFETY: checked; the caller guarantees it is writable.
        unsafe { put(out, each!(&s.inner, r => r.length().to_bits())) };
        Ok(())
    })
}

/// Sets the set length `L`, px, in `(0, 32767]`.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `OUT_OF_RANGE`.
///
/// # Safety
/// As [`umirope_set_gravity`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_set_length(rope: *mut UmiropeRope, length: UmiropeFx) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let s = unsafe { state_mut(rope) }?;
        each!(&mut s.inner, r => r.set_length(Fx::from_bits(length))?);
        Ok(())
    })
}

/// Writes the measured length now (px, in the rope's metric: end A →
/// points → end B) to `out`.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`.
///
/// # Safety
/// As [`umirope_get_effects`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_measured_length(rope: *const UmiropeRope, out: *mut UmiropeFx) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let s = unsafe { state(rope) }?;
        checked(out)?;
        // SAFETY: checked; the caller guarantees it is writable.
        unsafe { put(out, each!(&s.inner, r => r.measured_length().to_bits())) };
        Ok(())
    })
}

// ---------------------------------------------------------------------------
// points
// ---------------------------------------------------------------------------

/// Writes the number of points between the ends to `out`.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`.
///
/// # Safety
/// As [`umirope_get_effects`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_point_count(rope: *const UmiropeRope, out: *mut usize) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let s = unsafe { state(rope) }?;
        checked(out)?;
        // SAFETY: checked; the caller guarantees it is writable.
        unsafe { put(out, each!(&s.inner, r => r.points().len())) };
        Ok(())
    })
}

/// Writes point `index` (0 = end A's neighbour) to `out`.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`; `OUT_OF_RANGE` if
/// `index` is not below the point count.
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
        // SAFETY: forwarded from the caller.
        let s = unsafe { state(rope) }?;
        checked(out)?;
        let p = each!(&s.inner, r => r.points().get(index)).ok_or(UmiropeStatus::OutOfRange)?;
        // SAFETY: checked; the caller guarantees it is writable.
        unsafe { put(out, c_vec(p)) };
        Ok(())
    })
}

/// Pushes point `p` on end `side`'s end of the deque ([`UmiropeSide`]): a
/// wrap point the engine found, or a pulley.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `INVALID_ENUM`; `FULL`
/// at [`UMIROPE_CAPACITY`] points; `OUT_OF_RANGE` for a coordinate outside
/// `[-16384, 16384)` or an interior length past 32767 px.
///
/// # Safety
/// As [`umirope_set_gravity`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_push_point(rope: *mut UmiropeRope, side: u32, p: UmiropeVec2) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let s = unsafe { state_mut(rope) }?;
        let side = self::side(side)?;
        each!(&mut s.inner, r => match side {
            Side::A => r.push_front(fx(p))?,
            Side::B => r.push_back(fx(p))?,
        });
        Ok(())
    })
}

/// Pops the point next to end `side` ([`UmiropeSide`]) and writes it to
/// `out`, which may be null to discard it.
///
/// # Errors
/// `NULL_POINTER` (rope), `MISALIGNED`, `NOT_INITIALIZED`, `INVALID_ENUM`;
/// `EMPTY` with no points.
///
/// # Safety
/// As [`umirope_set_gravity`]; `out` is null or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_pop_point(rope: *mut UmiropeRope, side: u32, out: *mut UmiropeVec2) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let s = unsafe { state_mut(rope) }?;
        let side = self::side(side)?;
        if !out.is_null() {
            checked(out)?;
        }
        let p = each!(&mut s.inner, r => match side {
            Side::A => r.pop_front()?,
            Side::B => r.pop_back()?,
        });
        if !out.is_null() {
            // SAFETY: checked; the caller guarantees it is writable.
            unsafe { put(out, c_vec(p)) };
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

#[cfg(test)]
mod tests;
