//! Stepping: one rope's frame (whole or in its two halves), a batch of
//! ropes checked whole, and the unchecked batch step with its per-variant
//! dispatch.

use umirope::{Metric, Recip, Variant, with_variant};

use crate::slot::{Slot, checked, run, slot};
use crate::storage::{self, FfiRope};
use crate::{UmiropeRope, UmiropeStatus, play};

/// What a frame call runs on the rope, in place.
#[derive(Clone, Copy)]
pub(crate) enum Work {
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
pub(crate) unsafe fn work_on(s: Slot, w: Work) {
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
/// (after `umirope_wrap_advance()`, before its `umirope_wrap_constrain()`).
///
/// # Safety
/// `s` is a checked storage.
#[inline(always)]
pub(crate) unsafe fn at_rest(s: Slot) -> Result<(), UmiropeStatus> {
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
/// As `umirope_set_gravity()`.
#[inline(always)]
pub(crate) unsafe fn frame(rope: *mut UmiropeRope, w: Work) -> UmiropeStatus {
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
/// `umirope_get_play_state()`) takes the wrapping frame round an empty
/// scenery (`umirope_wrap_step()` with nothing to wrap on, its events
/// discarded): the throw still runs out of line, the stowed end still
/// follows the hand.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`;
/// `OUT_OF_ORDER` in the middle of a split wrapping frame
/// (`umirope_wrap_advance()`).
///
/// # Safety
/// As `umirope_set_gravity()`.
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

/// `umirope_step_all()` without checking each rope whole first: for the
/// frame loop's ropes, which only this library's calls write.
///
/// It checks the pointer, that every rope has the rope tag and the first
/// rope's variant, and the few bytes that keep a step defined and its
/// meaning the checked one's: each end's `locked` byte (a `bool` in the
/// core's rope) and that no rope is in play or mid-frame. A batch that
/// fails any of these goes to `umirope_step_all()`, which checks it whole
/// and refuses or steps it. Otherwise each rope is stepped as
/// `umirope_step_all()` would step it, to the same bytes, for a fraction
/// of the checks' cost (`docs/report/c-abi.md` has both counted).
///
/// What it does not check is the rest of what `umirope_step_all()` does:
/// every position in the domain, every effect's number in range, the
/// bytes canonical. A storage damaged there is stepped as whatever rope
/// its bytes read as, without undefined behaviour and in bounded time, but
/// not as any rope the library could make, and it may stay non-canonical
/// (and a debug build of the library may stop at an arithmetic overflow).
/// After writing a storage's bytes yourself — restoring a snapshot,
/// loading a save, receiving one — check it once with
/// `umirope_rope_check()` (or step it with `umirope_step_all()`).
///
/// # Errors
/// `NULL_POINTER` (with `count > 0`), `MISALIGNED`; and for a batch that
/// goes to `umirope_step_all()`, its errors (then no rope is stepped or
/// changed).
///
/// # Safety
/// As `umirope_step_all()`.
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

/// `umirope_step_all()`, where the unchecked step sends a batch it will
/// not take.
///
/// # Safety
/// As `umirope_step_all()`.
#[cold]
#[inline(never)]
unsafe fn step_all_checked(ropes: *mut UmiropeRope, count: usize) -> UmiropeStatus {
    // SAFETY: forwarded from the caller.
    unsafe { umirope_step_all(ropes, count) }
}

/// Checks the storage behind `rope` whole, as every call but
/// `umirope_step_all_unchecked()` does: the rope tag, the variant, and the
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
/// this and `umirope_constrain()`.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`;
/// `OUT_OF_ORDER` in the middle of a split wrapping frame.
///
/// # Safety
/// As `umirope_set_gravity()`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_advance(rope: *mut UmiropeRope) -> UmiropeStatus {
    // SAFETY: forwarded from the caller.
    unsafe { frame(rope, Work::Advance) }
}

/// The positional solve only (a spring rope does nothing here); for a
/// rope in play, the wrapping layer's constrain round an empty scenery, as
/// in `umirope_step()`.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`;
/// `OUT_OF_ORDER` in the middle of a split wrapping frame.
///
/// # Safety
/// As `umirope_set_gravity()`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_constrain(rope: *mut UmiropeRope) -> UmiropeStatus {
    // SAFETY: forwarded from the caller.
    unsafe { frame(rope, Work::Constrain) }
}
