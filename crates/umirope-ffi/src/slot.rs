//! Argument and storage checks: the pointer checks, the checked storage
//! ([`Slot`]) every call reaches its rope through, the conversions between
//! the C and the core types, and the macros that read or modify a rope.

use umirope::{End, Fx, Metric, Recip, Side, Variant, Vec2};

use crate::storage::{self, FfiRope, View};
use crate::{UmiropeEnd, UmiropeRope, UmiropeStatus, UmiropeVec2};

/// Runs `f` and folds its result into a status.
#[inline(always)]
pub(crate) fn run(f: impl FnOnce() -> Result<(), UmiropeStatus>) -> UmiropeStatus {
    match f() {
        Ok(()) => UmiropeStatus::Ok,
        Err(s) => s,
    }
}

pub(crate) const fn fx(v: UmiropeVec2) -> Vec2<Fx> {
    Vec2::new(Fx::from_bits(v.x), Fx::from_bits(v.y))
}

pub(crate) const fn c_vec(v: Vec2<Fx>) -> UmiropeVec2 {
    UmiropeVec2 { x: v.x.to_bits(), y: v.y.to_bits() }
}
pub(crate) fn side(s: u32) -> Result<Side, UmiropeStatus> {
    match s {
        0 => Ok(Side::A),
        1 => Ok(Side::B),
        _ => Err(UmiropeStatus::InvalidEnum),
    }
}

pub(crate) fn flag(b: u8) -> Result<bool, UmiropeStatus> {
    match b {
        0 => Ok(false),
        1 => Ok(true),
        _ => Err(UmiropeStatus::InvalidEnum),
    }
}

pub(crate) fn core_end(e: &UmiropeEnd) -> Result<End<Fx>, UmiropeStatus> {
    let pos = fx(e.pos);
    Ok(if flag(e.locked)? { End::locked(pos) } else { End::free(pos).with_velocity(fx(e.vel)) })
}

pub(crate) fn c_end(e: &End<Fx>) -> UmiropeEnd {
    UmiropeEnd { pos: c_vec(e.pos), vel: c_vec(e.velocity()), locked: u8::from(e.locked) }
}

/// `p` checked non-null and aligned for `T`.
pub(crate) fn checked<T>(p: *const T) -> Result<(), UmiropeStatus> {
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
pub(crate) struct Slot {
    pub(crate) base: *mut u8,
    pub(crate) variant: Variant,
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
pub(crate) unsafe fn slot(rope: *const UmiropeRope) -> Result<Slot, UmiropeStatus> {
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
    pub(crate) unsafe fn view<'a>(&self) -> &'a View {
        // SAFETY: a checked storage.
        unsafe { storage::view(self.base) }
    }

    /// The rope, read in place as its own type (`M` and `R` are the
    /// variant's).
    ///
    /// # Safety
    /// As [`Slot::view`].
    #[inline(always)]
    pub(crate) unsafe fn rope<'a, M: Metric, R: Recip>(&self) -> &'a FfiRope<M, R> {
        // SAFETY: a checked storage, and every variant's rope has one
        // layout.
        unsafe { storage::view_as::<M, R>(self.base) }
    }

    /// Writes `r` over the whole storage, as variant `self.variant`.
    ///
    /// # Safety
    /// As [`slot`], and the storage is writable.
    #[inline(always)]
    pub(crate) unsafe fn store<M: Metric, R: Recip>(&self, r: &FfiRope<M, R>) {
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
        umirope::with_variant!(s.variant, M, R => {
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
        umirope::with_variant!(s.variant, M, R => {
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
pub(crate) unsafe fn put<T>(out: *mut T, v: T) {
    // SAFETY: forwarded from the caller.
    unsafe { out.write(v) }
}

/// Reads a checked input pointer.
///
/// # Safety
/// `p` passed [`checked`] and points to an initialised `T`.
pub(crate) unsafe fn get<T: Copy>(p: *const T) -> T {
    // SAFETY: forwarded from the caller.
    unsafe { p.read() }
}
