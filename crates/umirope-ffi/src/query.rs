//! A rope's ends, lengths and points: reading them, and the engine's
//! edits of them (dragging an end, pushing or popping a point).

use umirope::{Fx, Side, Vec2};

use crate::config::path_fits;
use crate::slot::{c_end, c_vec, checked, core_end, flag, fx, get, put, run, side, slot};
use crate::storage;
use crate::*;

/// Writes end `side` (`UmiropeSide`) to `out`: position, velocity
/// (`pos − prev`, px/frame) and whether it is locked.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`,
/// `INVALID_ENUM`.
///
/// # Safety
/// As `umirope_get_effects()`.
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

/// Replaces end `side` (`UmiropeSide`) with `end` (a locked end is set at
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
/// As `umirope_set_gravity()`; `end` is null or readable.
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
/// As `umirope_set_gravity()`.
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
/// As `umirope_get_effects()`.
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
/// in the reel's `[min, max]` (`umirope_set_reel()`).
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`;
/// `OUT_OF_RANGE` outside those.
///
/// # Safety
/// As `umirope_set_gravity()`.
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
/// As `umirope_get_effects()`.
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
/// As `umirope_get_effects()`.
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
/// As `umirope_get_effects()`.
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

/// Pushes point `p` on end `side`'s end of the deque (`UmiropeSide`): a
/// wrap point the engine found, or a pulley.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`,
/// `INVALID_ENUM`; `FULL` at `UMIROPE_CAPACITY` points; `OUT_OF_RANGE`
/// for a coordinate with |x| > 16384 − 2⁻¹⁶ px, or if the rope's path
/// A → points → B would measure more than 32767 px with the point.
///
/// # Safety
/// As `umirope_set_gravity()`.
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

/// Pops the point next to end `side` (`UmiropeSide`) and writes it to
/// `out`, which may be null to discard it.
///
/// # Errors
/// `NULL_POINTER` (rope), `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`,
/// `INVALID_ENUM`; `EMPTY` with no points.
///
/// # Safety
/// As `umirope_set_gravity()`; `out` is null or writable.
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
