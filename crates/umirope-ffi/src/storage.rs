//! `storage`: what a rope's storage holds, byte for byte, and how a call
//! checks it and reaches the core rope inside it.
//!
//! # The bytes
//!
//! | bytes | what |
//! |---|---|
//! | 0–3 | the rope tag [`MAGIC`] ("UMR", layout version 3) |
//! | 4–7 | the variant: its number in the core's table (`umirope::Variant::id`) |
//! | 8–231 | the core rope `Rope<Fx, M, R, 16>` of that variant, in its stated layout (`umirope::rope::raw`) |
//! | 232–239 | zero |
//!
//! # Why the core rope itself, in the core's stated layout
//!
//! A call works on the rope where it lies: `umirope_step` checks the
//! bytes, reads them as the core rope and steps it in place, with no copy
//! in or out and no decoding. That is what keeps the C step near the Rust
//! one. It is sound because the core states its rope's layout instead of
//! leaving it to the compiler: the rope and every type in it are
//! `#[repr(C)]`, its effects are kept as plain numbers and tags rather than
//! `Option`s and enums, and every byte is an integer but two `bool`s and
//! the padding after them (`umirope::rope::raw` has the table;
//! `Rope::LAYOUT` the offsets, checked at compile time below). So the
//! storage can be checked from outside without undefined behaviour: the
//! two `bool` bytes and their padding as bytes, then everything else by
//! `Rope::is_sound` on the rope read in place — every position in the
//! domain, every index, count and tag in range, every effect's number in
//! the range the core takes (zero where off), the cached plan the one its
//! state derives. Nothing of the compiler's layout is guessed or learnt at
//! run time, and the layout is the same for every variant (checked below),
//! so calls that do not measure (the queries, `set_length`,
//! `set_locked`) need no dispatch on the variant at all.
//!
//! (An earlier layout stored the core's compiler-laid-out rope with its
//! `Option` config zeroed at rest and the config decoded from a plain
//! header into it on every call, and learnt the field offsets at run time
//! from a probe rope: about 290 instructions a step above the Rust one.)
//!
//! # Canonical bytes
//!
//! Every byte is a function of the rope's state, so two peers can compare
//! or hash their storage to detect a desync:
//!
//! - `umirope_rope_init` writes all of it (nothing of the caller's bytes
//!   is left);
//! - the three padding bytes after each end's `locked` byte are zero:
//!   every call that writes the rope zeroes them after the write;
//! - the point ring starts at slot 0 ([`umirope::Points::is_compact`]),
//!   whichever end the points were pushed on (the core's ring keeps its
//!   push history): [`store`] rotates a ring that does not
//!   (`Rope::compact_points`);
//! - the core keeps its effects with every unused number zero, its unused
//!   ring slots zero and its own last three bytes zero.
//!
//! A storage that breaks any of these is refused as corrupt, so an
//! accepted storage is always the bytes [`store`] would write for its rope.
//!
//! # What the checks cost
//!
//! `make -C examples/c instructions` (callgrind, the bench's pendulum: Arc
//! solve, no points) counts `umirope_step_all` at about 180 instructions a
//! rope above the Rust step it wraps, for every variant (Magnitude 596
//! against 415, Manhattan 322 against 142; the table is in
//! `docs/EMBEDDING.md`): some 165 for the check — about 60 fields, each a
//! compare and a branch not taken, the 128 bytes of unused point slots,
//! the plan recomputed from the state — and the rest the batch loop, the
//! second pass and the dispatch. It is the price of refusing a damaged
//! snapshot on every call; nothing is copied or decoded.

use core::mem::{align_of, offset_of, size_of};

use umirope::{End, Fx, Lut, Magnitude, Metric, Recip, Rope, Variant, with_variant};

use crate::{UMIROPE_CAPACITY, UMIROPE_ROPE_SIZE, UmiropeStatus};

/// The core rope of metric `M` and reciprocal `R` that a storage holds.
pub(crate) type FfiRope<M, R> = Rope<Fx, M, R, UMIROPE_CAPACITY>;
/// The rope type the variant-free calls read a storage as: every variant
/// has its layout (checked below), and the calls that use it never
/// measure.
pub(crate) type View = FfiRope<Magnitude, Lut<256, 1>>;

/// The tag that marks an initialised rope: "UMR" and layout version 3.
pub(crate) const MAGIC: u32 = 0x554D_5203;

/// Where the core rope starts in the storage, bytes.
pub(crate) const ROPE_AT: usize = size_of::<Header>();
/// The core rope's size, bytes (the same for every variant).
pub(crate) const ROPE_BYTES: usize = View::LAYOUT.size;
/// The zero bytes after the core rope.
const TAIL_AT: usize = ROPE_AT + ROPE_BYTES;
const TAIL_BYTES: usize = UMIROPE_ROPE_SIZE - TAIL_AT;

/// Where `locked` is in an end, and the padding after it.
const LOCKED_AT: usize = offset_of!(End<Fx>, locked);
const END_BYTES: usize = size_of::<End<Fx>>();
/// The bytes of the two ends' `locked` and padding: `[locked, 0, 0, 0]`
/// at rest.
const END_TAILS: [usize; 2] = [View::LAYOUT.a + LOCKED_AT, View::LAYOUT.b + LOCKED_AT];

/// The first 8 bytes of a rope's storage.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Header {
    /// [`MAGIC`].
    pub(crate) magic: u32,
    /// The variant's number.
    pub(crate) variant: u32,
}

/// Every variant's rope has the layout of [`View`].
const fn same_layout_for_every_variant() -> bool {
    let v = View::LAYOUT;
    let mut k = 0;
    while k < Variant::ALL.len() {
        let l = with_variant!(Variant::ALL[k], M, R => FfiRope::<M, R>::LAYOUT);
        let same = l.a == v.a
            && l.b == v.b
            && l.points == v.points
            && l.ring_head == v.ring_head
            && l.ring_len == v.ring_len
            && l.interior == v.interior
            && l.length == v.length
            && l.len_prev == v.len_prev
            && l.effects == v.effects
            && l.plan == v.plan
            && l.size == v.size;
        if !same {
            return false;
        }
        k += 1;
    }
    true
}

const _: () = {
    assert!(size_of::<Header>() == 8 && ROPE_AT.is_multiple_of(align_of::<View>()));
    assert!(same_layout_for_every_variant(), "a variant's rope is laid out differently");
    assert!(TAIL_AT <= UMIROPE_ROPE_SIZE, "UMIROPE_ROPE_WORDS is too small");
    assert!(TAIL_AT.is_multiple_of(8) && TAIL_BYTES == 8, "the tail is one zero word");
    assert!(END_BYTES == LOCKED_AT + 4 && size_of::<bool>() == 1, "locked, then 3 bytes of padding");
    assert!(align_of::<View>() <= 8 && align_of::<End<Fx>>() == 4);
};

/// The variant numbered `id`: its place in the core's table.
#[inline(always)]
pub(crate) fn variant(id: u32) -> Option<Variant> {
    Variant::ALL.get(id as usize).copied()
}

/// Reads the header of the storage at `base` and checks the rope tag, the
/// variant and the zero tail.
///
/// # Errors
/// `NOT_INITIALIZED` if the tag is not there; `CORRUPT` for an unknown
/// variant or a tail that is not zero.
///
/// # Safety
/// `base` is non-null, 8-aligned and points to [`UMIROPE_ROPE_SIZE`]
/// readable bytes.
#[inline(always)]
pub(crate) unsafe fn check_header(base: *const u8) -> Result<Variant, UmiropeStatus> {
    // SAFETY: the header is 8 plain-integer bytes at the start of the
    // storage, and the tail one aligned word at its end.
    let (h, tail) = unsafe { (base.cast::<Header>().read(), base.add(TAIL_AT).cast::<u64>().read()) };
    if h.magic != MAGIC {
        return Err(UmiropeStatus::NotInitialized);
    }
    match variant(h.variant) {
        Some(v) if tail == 0 => Ok(v),
        _ => Err(UmiropeStatus::Corrupt),
    }
}

/// The core rope in the storage at `base` is a sound rope at rest: its
/// `locked` bytes 0 or 1 with zero padding after them, its point ring
/// starting at slot 0, and [`Rope::is_sound`]. Reads only.
///
/// # Safety
/// `base` is a storage whose header [`check_header`] accepted.
#[inline(always)]
pub(crate) unsafe fn check_rope(base: *const u8) -> bool {
    // SAFETY: the rope's bytes are inside the storage.
    let p = unsafe { base.add(ROPE_AT) };
    // SAFETY: the 4 bytes from each end's `locked` (inside the rope);
    // little-endian, `[locked, 0, 0, 0]` is the word `locked`.
    let tail = |at: usize| u32::from_le_bytes(unsafe { p.add(at).cast::<[u8; 4]>().read() });
    if (tail(END_TAILS[0]) > 1) | (tail(END_TAILS[1]) > 1) {
        return false;
    }
    // SAFETY: every byte with a validity rule is valid: the `bool`s were
    // just checked, and every other byte of the rope is an integer (its
    // stated layout); aligned, as the storage is 8-aligned and the rope
    // at a multiple of its alignment; only read while the reference lives.
    let r = unsafe { &*p.cast::<View>() };
    r.points().is_compact() & r.is_sound()
}

/// The rope in a checked storage, as the variant-free type (every variant
/// has its layout).
///
/// # Safety
/// `base` passed [`check_header`] and [`check_rope`], and is not written
/// while the reference lives.
#[inline(always)]
pub(crate) unsafe fn view<'a>(base: *const u8) -> &'a View {
    // SAFETY: as in `check_rope`, which accepted these bytes.
    unsafe { &*base.add(ROPE_AT).cast::<View>() }
}

/// The rope in a checked storage as its own variant's type, in place,
/// read only.
///
/// # Safety
/// As [`view`], and `M` and `R` are the storage's variant's types.
#[inline(always)]
pub(crate) unsafe fn view_as<'a, M: Metric, R: Recip>(base: *const u8) -> &'a FfiRope<M, R> {
    // SAFETY: as in `check_rope`, which accepted these bytes: every
    // variant's rope has this layout.
    unsafe { &*base.add(ROPE_AT).cast::<FfiRope<M, R>>() }
}

/// The rope in a checked storage as its own type, in place.
///
/// # Safety
/// `base` passed [`check_header`] (naming the variant of `M` and `R`) and
/// [`check_rope`], is writable, and no one else uses it while the
/// reference lives; leave with [`settle`].
#[inline(always)]
pub(crate) unsafe fn place<'a, M: Metric, R: Recip>(base: *mut u8) -> &'a mut FfiRope<M, R> {
    // SAFETY: as in `check_rope`, which accepted these bytes.
    unsafe { &mut *base.add(ROPE_AT).cast::<FfiRope<M, R>>() }
}

/// Zeroes the padding after each end's `locked` byte (a write of a whole
/// end may have left anything there).
///
/// # Safety
/// `base` is a storage with no reference into its rope live.
#[inline(always)]
pub(crate) unsafe fn settle(base: *mut u8) {
    for at in END_TAILS {
        // SAFETY: the three padding bytes after `locked`, inside the rope.
        unsafe { base.add(ROPE_AT + at + 1).write_bytes(0, 3) };
    }
}

/// Writes rope `r` of variant `v` to the storage at `base`, every byte of
/// it: header, rope (ring at slot 0, padding zero) and the zero tail.
///
/// # Safety
/// `base` is non-null, 8-aligned and points to [`UMIROPE_ROPE_SIZE`]
/// writable bytes that no one else uses; `M` and `R` are `v`'s types (or
/// the rope's layout is theirs: every variant's is).
pub(crate) unsafe fn store<M: Metric, R: Recip>(base: *mut u8, v: Variant, r: &FfiRope<M, R>) {
    let mut r = *r;
    r.compact_points();
    // SAFETY: every write is inside the storage and aligned for its type
    // (the storage is 8-aligned; the rope at ROPE_AT, a multiple of its
    // alignment; the tail a word at a multiple of 8).
    unsafe {
        base.cast::<Header>().write(Header { magic: MAGIC, variant: v.id() });
        base.add(ROPE_AT).cast::<FfiRope<M, R>>().write(r);
        settle(base);
        base.add(TAIL_AT).cast::<u64>().write(0);
    }
}
