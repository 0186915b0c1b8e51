//! Placing a rope and configuring it: the initialisation, the variant,
//! and the setters and getters of its effects, each held to the path limit.

use core::ffi::c_char;

use umirope::{Config, End, Fx, Metric, Points, Recip, Reel, Solve, Variant, Vec2, with_variant};

use crate::slot::{Slot, checked, core_end, fx, get, put, run, slot};
use crate::step::at_rest;
use crate::storage::{self, FfiRope, View};
use crate::*;

/// Everything a rope is, variant aside: what a change of variant carries
/// over.
pub(crate) struct Parts {
    a: End<Fx>,
    b: End<Fx>,
    length: Fx,
    config: Config<Fx>,
    points: Points<Vec2<Fx>, UMIROPE_CAPACITY>,
}

pub(crate) fn parts(r: &View) -> Parts {
    Parts { a: *r.a(), b: *r.b(), length: r.length(), config: r.config(), points: *r.points() }
}

/// A rope of metric `M` and reciprocal `R` from `p`: made, its points
/// pushed, and its config set last so the spring's previous length is
/// measured with the points; refused if its path is longer than the path
/// limit ([`path_fits`]).
pub(crate) fn assemble<M: Metric, R: Recip>(p: &Parts) -> Result<FfiRope<M, R>, UmiropeStatus> {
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
/// `umirope_rope_init()`, `umirope_set_end()`, `umirope_push_point()` and
/// `umirope_set_variant()` hold a rope to (the core's own constructors take
/// ends anywhere in the domain and solve a longer path at an eighth of
/// its size; this ABI keeps every rope it places inside 16.16, so that
/// `umirope_measured_length()` is exact for it). The measure saturates
/// above 32767 px, so a longer path is never taken for a short one.
pub(crate) fn path_fits<M: Metric, R: Recip>(r: &FfiRope<M, R>) -> Result<(), UmiropeStatus> {
    if r.measured_length() <= umirope::rope::LENGTH_MAX { Ok(()) } else { Err(UmiropeStatus::OutOfRange) }
}

/// Initialises a rope in `rope`'s storage from `desc`: the two ends, the set
/// length and the variant, no points, every effect off. Writes every byte
/// of the storage (whatever it held, an initialised rope included), so the
/// result depends on `desc` alone.
///
/// The rope as placed must measure at most 32767 px in its variant's
/// metric (for a new rope, the segment A → B): the path limit, which
/// `umirope_set_end()`, `umirope_push_point()` and `umirope_set_variant()`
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
/// `rope` is null or points to `UMIROPE_ROPE_SIZE` writable bytes; `desc`
/// is null or points to a readable `UmiropeRopeDesc`.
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

/// The number of variants, `UMIROPE_VARIANT_COUNT`. (A constant: it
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
/// As `umirope_set_gravity()`.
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
/// As `umirope_set_gravity()`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_set_friction(rope: *mut UmiropeRope, f: UmiropeFx) -> UmiropeStatus {
    // SAFETY: forwarded from the caller.
    unsafe { configure(rope, |c| Ok(c.with_friction(Fx::from_bits(f)))) }
}

/// Turns the constraint on as the rigid solve, the source material's: the
/// whole excess is removed every frame, pulling each end along its
/// *current* direction. That bleeds swing energy (about `g/L` of damping a
/// frame: a frictionless 30° swing keeps about 4% of its energy after 10
/// periods); `umirope_set_solve_arc()` does not, at the same cost.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`.
///
/// # Safety
/// As `umirope_set_gravity()`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_set_solve_rigid(rope: *mut UmiropeRope) -> UmiropeStatus {
    // SAFETY: forwarded from the caller.
    unsafe { configure(rope, |c| Ok(c.with_solve(Solve::Rigid))) }
}

/// Turns the constraint on as the energy-faithful rigid solve: the whole
/// excess is removed every frame, pulling each end along its direction at
/// the start of the frame, so a frictionless swing keeps its energy (the
/// rigid solve of `umirope_set_solve_rigid()` bleeds it). Same cost.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`.
///
/// # Safety
/// As `umirope_set_gravity()`.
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
/// As `umirope_set_gravity()`.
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
/// As `umirope_set_gravity()`.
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
/// length into them first with `umirope_set_length()`).
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`;
/// `OUT_OF_RANGE` for a rate, `min` or `max` outside its range, or limits
/// that leave out the set length.
///
/// # Safety
/// As `umirope_set_gravity()`.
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
/// As `umirope_set_gravity()`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_set_reel_rate(rope: *mut UmiropeRope, rate: UmiropeFx) -> UmiropeStatus {
    run(|| modify!(rope, r => r.set_reel_rate(Fx::from_bits(rate))?))
}

/// Runs each frame as `2^substeps_log2` steps. The argument is a base-2
/// logarithm, not a count: `substeps_log2` in `[1, 4]` gives 2, 4, 8 or 16
/// steps a frame (gravity, friction, spring and reel rate scaled to
/// match); 0 turns substeps off (one step a frame).
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`;
/// `OUT_OF_RANGE` for `substeps_log2 > 4`; `UNSUPPORTED` for substeps on a
/// rope with a throw in flight or a stowed line (`umirope_get_play_state()`:
/// the play state is the wrapping layer's, which runs one step a frame);
/// `OUT_OF_ORDER` in the middle of a split wrapping frame
/// (`umirope_wrap_advance()`).
///
/// # Safety
/// As `umirope_set_gravity()`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_set_substeps(rope: *mut UmiropeRope, substeps_log2: u8) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let s = unsafe { slot(rope.cast_const()) }?;
        // SAFETY: checked.
        unsafe { at_rest(s) }?;
        // SAFETY: checked; only read.
        if substeps_log2 != 0 && unsafe { storage::wrap_block(s.base) }.in_play() {
            return Err(UmiropeStatus::Unsupported);
        }
        // SAFETY: forwarded from the caller.
        match unsafe {
            configure(rope, |mut c| {
                c.substeps_log2 = (substeps_log2 != 0).then_some(substeps_log2);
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
/// `INVALID_ENUM` for a bit outside `UMIROPE_EFFECT_ALL`.
///
/// # Safety
/// As `umirope_set_gravity()`.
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
/// As `umirope_set_gravity()`; `out` is null or writable.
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

/// Changes the variant (`UmiropeVariant`), keeping the ends, the set
/// length, the points and the effects. The cached interior length and the
/// spring's last length are re-measured in the new variant's metric.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`;
/// `INVALID_ENUM` for a number that names no variant; `OUT_OF_RANGE` if
/// the rope would measure more than 32767 px in the new metric.
///
/// # Safety
/// As `umirope_set_gravity()`.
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

/// Writes the rope's variant (`UmiropeVariant` value) to `out`.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`.
///
/// # Safety
/// As `umirope_get_effects()`.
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
