//! `storage`: what a rope's storage holds, byte for byte, and how a call
//! checks it and reaches the core rope inside it.
//!
//! # The bytes
//!
//! | bytes | what |
//! |---|---|
//! | 0–3 | the rope tag [`MAGIC`] ("UMR", layout version 6) |
//! | 4–7 | the variant: its number in the core's table (`umirope::Variant::id`) |
//! | 8–231 | the core rope `Rope<Fx, M, R, 16>` of that variant, in its stated layout (`umirope::rope::raw`) |
//! | 232–351 | the wrap state ([`WrapBlock`]): the wrap deque, the sweep's start, the end collision, the play state |
//!
//! # The wrap state
//!
//! Every rope carries the state of the core's wrapping layer
//! (`umirope::wrap::WrapState`), so a `memcpy` of the storage snapshots a
//! wrapping rope whole. It is kept in plain integers ([`WrapBlock`]):
//!
//! | bytes | what |
//! |---|---|
//! | 232–295 | the corner id of each point's wrap, front to back (`u32`; `u32::MAX` for a pinned point; 0 past the last point) |
//! | 296–311 | the winding of each point's wrap (`u8`: 0 pinned, 1 clockwise, 2 counter-clockwise; 0 past the last point) |
//! | 312–327 | where ends A and B were when the rope was last consistent (the next sweep's start), four 16.16 `i32`s |
//! | 328–343 | between `umirope_wrap_sweep` and the constrain that ends the frame: the points the `Arc` solve pulls the ends toward; zero otherwise |
//! | 344 | the end collision (0 off, 1 stop, 2 slide, 3 stick) |
//! | 345 | the split wrapping frame's phase ([`PHASE_REST`] 0 between frames, [`PHASE_ADVANCED`] 2 after `umirope_wrap_advance`, [`PHASE_WRAPPED`] 1 after `umirope_wrap_sweep`); not 0 with substeps |
//! | 346 | the end in flight after a throw (`umirope::wrap::PlayState::thrown`: 0 none, 1 A, 2 B) |
//! | 347 | the end stowed at the other (`PlayState::stowed`: 0 none, 1 A, 2 B); not both 346 and 347 |
//! | 348 | the ends pushed since the last advance (`umirope_push`, `umirope_pump`): bit 0 A, bit 1 B |
//! | 349–351 | zero |
//!
//! (A layout that gives bytes a new meaning has a tag of its own, so a
//! library of one layout refuses another's storage as not a rope rather
//! than misread it.)
//!
//! The play state is the wrapping layer's (a thrown end hooks on or is
//! pulled back in the frame's constrain, a stowed end follows the hand),
//! and the wrapping layer runs one step a frame: a rope with substeps
//! holds none (the play verbs and `umirope_set_substeps` refuse the
//! combination, and a storage holding both is corrupt).
//!
//! The wrap deque is in lock-step with the rope's points: a point the
//! engine pushes is pinned (a pulley), a pop removes its wrap too. The
//! per-end wedges of the core's `WrapRope` are a cache of the scenery, not
//! state: they are not stored (a wrapping call starts with none and finds
//! the same events, or with those of a `UmiropeWrapCache` the engine keeps
//! beside the rope: the `cache` module). A plain step or constrain is the wrapping layer's
//! with no scenery: it moves the sweep's start to where the ends are.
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
//!   ring slots zero and its own last three bytes zero;
//! - the wrap deque starts at slot 0 too, with every unused slot zero, and
//!   the `Arc` pull points are zero outside the middle of a frame.
//!
//! A storage that breaks any of these is refused as corrupt, so an
//! accepted storage is always the bytes [`store`] would write for its rope.
//!
//! # What the checks cost
//!
//! `make -C examples/c instructions` (callgrind, the bench's pendulum: Arc
//! solve, no points) counts `umirope_step_all` at about 290
//! instructions a rope above the Rust step it wraps, for every variant
//! (the table is `docs/report/c-abi.md`). That is the core's
//! `Rope::is_sound` (about 60 fields, the 128 bytes of unused point slots,
//! the plan recomputed from the state), the wrap state's check
//! ([`WrapBlock::is_sound`], without branches, the play state's codes
//! among it), the sweep's start written back, the batch loop (and its test
//! for a rope in play). It is the price of refusing a damaged snapshot on
//! every call; nothing is copied or decoded.
//!
//! `umirope_step_all_unchecked`, the frame loop's call, checks only what
//! keeps a step defined ([`BatchFaults`]: four loads and five ALU
//! operations a rope). It writes the same bytes, for about 20 instructions
//! a rope above the Rust step and about 50 a call.

use core::mem::{align_of, offset_of, size_of};

use umirope::rope::POS_LIMIT;
use umirope::wrap::{CornerId, EndCollision, PlayState, Winding, Wrap, WrapState};
use umirope::{End, Fx, Lut, Magnitude, Metric, Points, Recip, Rope, Side, Variant, Vec2, with_variant};

use crate::{UMIROPE_CAPACITY, UMIROPE_ROPE_SIZE, UmiropeStatus};

/// The core rope of metric `M` and reciprocal `R` that a storage holds.
pub(crate) type FfiRope<M, R> = Rope<Fx, M, R, UMIROPE_CAPACITY>;
/// The rope type the variant-free calls read a storage as: every variant
/// has its layout (checked below), and the calls that use it never
/// measure.
pub(crate) type View = FfiRope<Magnitude, Lut<256, 1>>;

/// The tag that marks an initialised rope: "UMR" and layout version 6.
pub(crate) const MAGIC: u32 = 0x554D_5206;

/// Where the core rope starts in the storage, bytes.
pub(crate) const ROPE_AT: usize = size_of::<Header>();
/// The core rope's size, bytes (the same for every variant).
pub(crate) const ROPE_BYTES: usize = View::LAYOUT.size;
/// Where the wrap state starts: right after the core rope.
pub(crate) const WRAP_AT: usize = ROPE_AT + ROPE_BYTES;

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
            && l.substeps_log2 == v.substeps_log2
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
    assert!(WRAP_AT + size_of::<WrapBlock>() == UMIROPE_ROPE_SIZE, "UMIROPE_ROPE_WORDS is not the layout");
    assert!(WRAP_AT.is_multiple_of(align_of::<WrapBlock>()) && align_of::<WrapBlock>() == 4);
    assert!(size_of::<WrapBlock>() == 120 && offset_of!(WrapBlock, collision) == 112);
    assert!(size_of::<Vec2<Fx>>() == 8 && align_of::<Vec2<Fx>>() == 4);
    assert!(END_BYTES == LOCKED_AT + 4 && size_of::<bool>() == 1, "locked, then 3 bytes of padding");
    assert!(align_of::<View>() <= 8 && align_of::<End<Fx>>() == 4);
};

/// The variant numbered `id` (its place in the core's table), if this
/// build has it.
#[inline(always)]
pub(crate) fn variant(id: u32) -> Option<Variant> {
    Variant::from_id(id)
}

/// Reads the header of the storage at `base` and checks the rope tag and
/// the variant.
///
/// # Errors
/// `NOT_INITIALIZED` if the tag is not there; `CORRUPT` for an unknown
/// variant.
///
/// # Safety
/// `base` is non-null, 8-aligned and points to [`UMIROPE_ROPE_SIZE`]
/// readable bytes.
#[inline(always)]
pub(crate) unsafe fn check_header(base: *const u8) -> Result<Variant, UmiropeStatus> {
    // SAFETY: the header is 8 plain-integer bytes at the start of the
    // storage.
    let h = unsafe { base.cast::<Header>().read() };
    if h.magic != MAGIC {
        return Err(UmiropeStatus::NotInitialized);
    }
    variant(h.variant).ok_or(UmiropeStatus::Corrupt)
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
    if !(r.points().is_compact() & r.is_sound()) {
        return false;
    }
    // SAFETY: the header was accepted, so the storage is a rope's.
    unsafe { wrap_block(base) }.is_sound(r.points().len(), r.substeps_log2().is_some())
}

/// One rope's [`BatchFaults`] verdict, its header aside: `true` if the
/// unchecked step takes its bytes.
///
/// # Safety
/// `base` is non-null, 8-aligned and points to [`UMIROPE_ROPE_SIZE`]
/// readable bytes.
#[cfg(test)]
pub(crate) unsafe fn check_bounded(base: *const u8) -> bool {
    // SAFETY: forwarded from the caller; the header compared with itself.
    let mut f = BatchFaults::of(unsafe { base.cast::<u64>().read() });
    // SAFETY: forwarded from the caller.
    unsafe { f.add(base) };
    !f.any()
}

/// The few bytes that keep a step defined and its meaning the checked
/// step's, and nothing else, over a batch (what `umirope_step_all_unchecked`
/// checks): each rope's header the first rope's (one variant: one
/// dispatch), each end's `locked` byte 0 or 1 with zero padding (a `bool`:
/// any other byte is not a value of the type), and the rope at rest,
/// neither in play nor mid-frame (a rope in play takes the wrapping layer's
/// frame, which reads the whole wrap state; one mid-frame has pull points
/// to clear — the checked call takes both). Any bytes that pass read as a
/// core rope, which the core's safe code steps in bounded time whatever its
/// numbers (its loops run over at most `2¹⁶` points and 16 substeps); they
/// need not be a rope the core could have made ([`check_rope`] is that
/// check).
///
/// Every word it reads is ORed into one of three, rope by rope, and the
/// masks applied once at the end: the frame loop's call runs this for
/// every rope, four loads and five ALU operations a rope, no branch.
#[derive(Clone, Copy)]
pub(crate) struct BatchFaults {
    first: u64,
    header: u64,
    tails: u32,
    play: u32,
}

impl BatchFaults {
    /// No rope yet; headers are compared with `first`.
    #[inline(always)]
    pub(crate) const fn of(first: u64) -> Self {
        Self { first, header: 0, tails: 0, play: 0 }
    }

    /// Adds the rope at `base`.
    ///
    /// # Safety
    /// `base` is non-null, 8-aligned and points to [`UMIROPE_ROPE_SIZE`]
    /// readable bytes.
    #[inline(always)]
    pub(crate) unsafe fn add(&mut self, base: *const u8) {
        // SAFETY: 8 and 4 bytes at offsets inside the storage; little-
        // endian, so `[locked, 0, 0, 0]` is the word `locked` (as in
        // `check_rope`), and the wrap state's `[collision, phase, thrown,
        // stowed]` is zero but its low byte at rest.
        let word = |at: usize| u32::from_le_bytes(unsafe { base.add(at).cast::<[u8; 4]>().read() });
        // SAFETY: the 8-byte header, at the storage's (8-aligned) start.
        self.header |= unsafe { base.cast::<u64>().read() } ^ self.first;
        self.tails |= word(ROPE_AT + END_TAILS[0]) | word(ROPE_AT + END_TAILS[1]);
        self.play |= word(WRAP_AT + offset_of!(WrapBlock, collision));
    }

    /// Whether any rope added fails: a header other than the first's, a
    /// `locked` word other than 0 or 1, a play or phase byte set.
    #[inline(always)]
    pub(crate) const fn any(&self) -> bool {
        (self.header | (self.tails & !1) as u64 | (self.play & !0xFF) as u64) != 0
    }
}

/// The few bytes the unchecked wrapping frame checks
/// (`umirope_wrap_step_unchecked`), the header aside: each end's `locked`
/// byte 0 or 1 with zero padding (as [`BatchFaults`]), no substeps (the
/// wrapping layer runs one step a frame: the checked call refuses them),
/// and the rope at rest, neither mid-frame nor in play (the checked call
/// takes both). Any bytes that pass read as a core rope and a wrap state,
/// which the core's safe code steps in bounded time whatever their
/// numbers; they need not be a rope the core could have made.
///
/// # Safety
/// `base` is non-null, 8-aligned and points to [`UMIROPE_ROPE_SIZE`]
/// readable bytes.
#[inline(always)]
pub(crate) unsafe fn wraps_at_rest(base: *const u8) -> bool {
    // SAFETY: 4 bytes and 1 at offsets inside the storage (as in
    // `BatchFaults::add`).
    let word = |at: usize| u32::from_le_bytes(unsafe { base.add(at).cast::<[u8; 4]>().read() });
    // SAFETY: the substeps byte, inside the rope.
    let substeps = unsafe { base.add(ROPE_AT + View::LAYOUT.substeps_log2).read() };
    let tails = word(ROPE_AT + END_TAILS[0]) | word(ROPE_AT + END_TAILS[1]);
    // `[collision, phase, thrown, stowed]`: zero but the collision
    let play = word(WRAP_AT + offset_of!(WrapBlock, collision));
    (tails & !1) | (play & !0xFF) | u32::from(substeps) == 0
}

/// The sweep's start where the ends are now: what a plain step leaves of
/// the wrap state of a rope that [`BatchFaults`] found at rest (its pull
/// points and phase are zero already; [`rest_wrap`] is the whole of it,
/// this and those).
///
/// # Safety
/// As [`rest_wrap`].
#[inline(always)]
pub(crate) unsafe fn rest_sweep(base: *mut u8) {
    // SAFETY: the ends and the wrap state are plain integers inside the
    // storage; the ends are read, then the wrap state written.
    //
    // Coordinate by coordinate, in 4-byte loads: the step has just stored
    // the ends' coordinates one by one, and an 8-byte load of two of them
    // cannot take its value from those stores while they are in flight
    // (it waits for them to reach the cache, which costs more time than
    // the rest of a cheap step). `read_volatile` keeps the loads 4 bytes
    // wide: merged, they would be that load again.
    unsafe {
        let from = base.add(ROPE_AT).cast::<i32>();
        let to = base.add(WRAP_AT + offset_of!(WrapBlock, last)).cast::<i32>();
        for (k, at) in [View::LAYOUT.a, View::LAYOUT.a + 4, View::LAYOUT.b, View::LAYOUT.b + 4].into_iter().enumerate()
        {
            to.add(k).write(from.byte_add(at).read_volatile());
        }
    }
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
        // the whole word `[locked, 0, 0, 0]` in one store, the width of
        // the next call's load of it (see `rest_sweep` on loads wider than
        // the stores in flight to them)
        // SAFETY: `locked` and the three padding bytes after it, inside
        // the rope, 4-aligned (the storage is 8-aligned, the rope at 8 and
        // the tails at 16 and 36 in it); `locked` was checked to be 0 or 1.
        unsafe {
            let tail = base.add(ROPE_AT + at);
            tail.cast::<u32>().write(u32::from(tail.read()));
        }
    }
}
const _: () = assert!((ROPE_AT + END_TAILS[0]).is_multiple_of(4) && (ROPE_AT + END_TAILS[1]).is_multiple_of(4));

/// Writes rope `r` of variant `v` to the storage at `base`: header and
/// rope (ring at slot 0, padding zero). The wrap state is left as it is.
///
/// # Safety
/// `base` is non-null, 8-aligned and points to [`UMIROPE_ROPE_SIZE`]
/// writable bytes that no one else uses; `M` and `R` are `v`'s types (or
/// the rope's layout is theirs: every variant's is).
pub(crate) unsafe fn store<M: Metric, R: Recip>(base: *mut u8, v: Variant, r: &FfiRope<M, R>) {
    // SAFETY: every write is inside the storage and aligned for its type
    // (the storage is 8-aligned; the rope at ROPE_AT, a multiple of its
    // alignment; the tail a word at a multiple of 8); the rope is written
    // whole, then its ring rotated in place (no reference into the storage
    // is live).
    unsafe {
        base.cast::<Header>().write(Header { magic: MAGIC, variant: v.id() });
        let at = base.add(ROPE_AT).cast::<FfiRope<M, R>>();
        at.write(*r);
        (*at).compact_points();
        settle(base);
    }
}

/// Writes the wrap state `w` to the storage at `base`.
///
/// # Safety
/// As [`store`].
#[inline(always)]
pub(crate) unsafe fn store_wrap(base: *mut u8, w: &WrapBlock) {
    // SAFETY: the wrap state's bytes are inside the storage, aligned for it.
    unsafe { base.add(WRAP_AT).cast::<WrapBlock>().write(*w) };
}

/// Writes the wrap state `s` to the storage at `base` but its wraps: the
/// sweep's start, the `Arc` pull points (kept only in [`PHASE_WRAPPED`]),
/// the end collision, the play state, the phase and the ends `pushed`. For
/// a frame with no event and as many wraps as it started with, whose wraps
/// are the storage's already ([`WrapBlock::of`] would write those bytes as
/// they are, for a storage [`check_rope`] accepts): only a push or a pop
/// changes them, and each is an event.
///
/// # Safety
/// As [`store`].
#[inline(always)]
pub(crate) unsafe fn store_frame(base: *mut u8, s: &WrapState<UMIROPE_CAPACITY>, phase: u8, pushed: u8) {
    // SAFETY: plain integers of the wrap state, inside the storage and
    // aligned for it; no reference into it is live.
    unsafe {
        let w = base.add(WRAP_AT).cast::<WrapBlock>();
        (*w).last = s.last;
        (*w).arc_from = if phase == PHASE_WRAPPED { s.arc_from } else { [ZERO; 2] };
        (*w).collision = collision_code(s.collision);
        (*w).thrown = side_code(s.play.thrown);
        (*w).stowed = side_code(s.play.stowed);
        (*w).phase = phase;
        (*w).pushed = pushed;
    }
}

/// Changes the wrap state in the storage at `base` by `f`.
///
/// # Safety
/// As [`store`].
#[inline(always)]
pub(crate) unsafe fn edit_wrap(base: *mut u8, f: impl FnOnce(&mut WrapBlock)) {
    // SAFETY: forwarded from the caller.
    let mut w = *unsafe { wrap_block(base) };
    f(&mut w);
    // SAFETY: forwarded from the caller.
    unsafe { store_wrap(base, &w) };
}

/// The wrap state in the storage at `base`, read in place.
///
/// # Safety
/// `base` is non-null, 8-aligned and points to [`UMIROPE_ROPE_SIZE`]
/// readable bytes, not written while the reference lives.
#[inline(always)]
pub(crate) unsafe fn wrap_block<'a>(base: *const u8) -> &'a WrapBlock {
    // SAFETY: every byte of a `WrapBlock` is a plain integer (any bits are
    // a value); inside the storage and aligned for it.
    unsafe { &*base.add(WRAP_AT).cast::<WrapBlock>() }
}

/// What a plain step or constrain leaves of the wrap state: the sweep's
/// start where the ends are now, the frame over (the wrapping layer's
/// constrain with no scenery).
///
/// # Safety
/// `base` is a checked, writable storage with no reference into it live.
#[inline(always)]
pub(crate) unsafe fn rest_wrap(base: *mut u8) {
    // SAFETY: the ends and the wrap state are plain integers inside the
    // storage; the ends are read, then the wrap state written.
    unsafe {
        rest_sweep(base);
        let w = base.add(WRAP_AT).cast::<WrapBlock>();
        (*w).arc_from = [ZERO; 2];
        (*w).phase = 0;
    }
}

/// No end pushed since this advance: what every call that runs the
/// Verlet step leaves (a push is for the next frame only).
///
/// # Safety
/// As [`rest_wrap`].
#[inline(always)]
pub(crate) unsafe fn clear_pushed(base: *mut u8) {
    // SAFETY: a plain byte of the wrap state, inside the storage.
    unsafe { base.add(WRAP_AT + offset_of!(WrapBlock, pushed)).write(0) };
}

/// The origin.
const ZERO: Vec2<Fx> = Vec2::new(Fx::ZERO, Fx::ZERO);

/// The frame's phase in [`WrapBlock::phase`]: 0 outside a frame.
pub(crate) const PHASE_REST: u8 = 0;
/// Between `umirope_wrap_sweep` and the constrain that ends the frame.
pub(crate) const PHASE_WRAPPED: u8 = 1;
/// Between `umirope_wrap_advance` and `umirope_wrap_sweep`.
pub(crate) const PHASE_ADVANCED: u8 = 2;

/// The wrap state of a rope in plain integers (the module doc's table):
/// every bit pattern is a value, so it is read from any bytes and then
/// checked ([`WrapBlock::is_sound`]).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct WrapBlock {
    /// The corner of each point's wrap, front to back; 0 past the last.
    pub(crate) corners: [u32; UMIROPE_CAPACITY],
    /// The winding of each point's wrap (0 pinned, 1 clockwise, 2
    /// counter-clockwise); 0 past the last.
    pub(crate) windings: [u8; UMIROPE_CAPACITY],
    /// Where each end was when the rope was last consistent.
    pub(crate) last: [Vec2<Fx>; 2],
    /// The `Arc` solve's pull points, in phase [`PHASE_WRAPPED`]; zero
    /// otherwise.
    pub(crate) arc_from: [Vec2<Fx>; 2],
    /// 0 off, 1 stop, 2 slide, 3 stick.
    pub(crate) collision: u8,
    /// [`PHASE_REST`], [`PHASE_ADVANCED`] or [`PHASE_WRAPPED`].
    pub(crate) phase: u8,
    /// The end in flight after a throw: 0 none, 1 A, 2 B ([`side_code`]).
    pub(crate) thrown: u8,
    /// The end stowed at the other: 0 none, 1 A, 2 B; 0 if `thrown` is not.
    pub(crate) stowed: u8,
    /// The ends pushed since the last advance: bit 0 A, bit 1 B (one
    /// push an end a frame: `umirope_push`).
    pub(crate) pushed: u8,
    /// Zero.
    pub(crate) zero: [u8; 3],
}

/// Sixteen zero words, then sixteen all-ones: `PAST_U32[16 − n..32 − n]`
/// masks the slots at or past `n` (128 bytes of ROM).
static PAST_U32: [u32; 2 * UMIROPE_CAPACITY] = {
    let mut w = [0; 2 * UMIROPE_CAPACITY];
    let mut i = UMIROPE_CAPACITY;
    while i < 2 * UMIROPE_CAPACITY {
        w[i] = u32::MAX;
        i += 1;
    }
    w
};

/// [`PAST_U32`] in bytes (32 bytes of ROM).
static PAST_U8: [u8; 2 * UMIROPE_CAPACITY] = {
    let mut w = [0; 2 * UMIROPE_CAPACITY];
    let mut i = UMIROPE_CAPACITY;
    while i < 2 * UMIROPE_CAPACITY {
        w[i] = u8::MAX;
        i += 1;
    }
    w
};

/// `(x, y)` in the rope's domain, `|x|, |y| ≤ POS_LIMIT`: one unsigned
/// compare per coordinate.
#[inline(always)]
fn in_domain(p: Vec2<Fx>) -> bool {
    let lim = POS_LIMIT.to_bits();
    let ok = |v: i32| v.wrapping_add(lim).cast_unsigned() <= lim.cast_unsigned().wrapping_mul(2);
    ok(p.x.to_bits()) & ok(p.y.to_bits())
}

/// A winding's byte.
pub(crate) const fn winding_code(w: Winding) -> u8 {
    match w {
        Winding::Pinned => 0,
        Winding::Clockwise => 1,
        Winding::CounterClockwise => 2,
    }
}

/// The winding of a byte that [`WrapBlock::is_sound`] accepted.
const fn winding_of(code: u8) -> Winding {
    match code {
        1 => Winding::Clockwise,
        2 => Winding::CounterClockwise,
        _ => Winding::Pinned,
    }
}

/// An end collision's byte.
pub(crate) const fn collision_code(c: Option<EndCollision>) -> u8 {
    match c {
        None => 0,
        Some(EndCollision::Stop) => 1,
        Some(EndCollision::Slide) => 2,
        Some(EndCollision::Stick) => 3,
    }
}

/// The end collision of a byte, `None` for a byte that names none.
pub(crate) const fn collision_of(code: u8) -> Option<Option<EndCollision>> {
    match code {
        0 => Some(None),
        1 => Some(Some(EndCollision::Stop)),
        2 => Some(Some(EndCollision::Slide)),
        3 => Some(Some(EndCollision::Stick)),
        _ => None,
    }
}

/// A play state's byte for an end: 0 none, 1 A, 2 B.
pub(crate) const fn side_code(s: Option<Side>) -> u8 {
    match s {
        None => 0,
        Some(Side::A) => 1,
        Some(Side::B) => 2,
    }
}

/// The end of a play state's byte that [`WrapBlock::is_sound`] accepted.
const fn side_of(code: u8) -> Option<Side> {
    match code {
        1 => Some(Side::A),
        2 => Some(Side::B),
        _ => None,
    }
}

impl WrapBlock {
    /// A throw in flight or a stowed line: the frame's constrain is the
    /// wrapping layer's.
    #[inline(always)]
    pub(crate) fn in_play(&self) -> bool {
        u16::from_le_bytes([self.thrown, self.stowed]) != 0
    }

    /// The play state held here (a block [`is_sound`](Self::is_sound)
    /// accepted).
    pub(crate) fn play(&self) -> PlayState {
        PlayState { thrown: side_of(self.thrown), stowed: side_of(self.stowed) }
    }

    /// The wrap state of a new rope with ends at `a` and `b`: no points,
    /// the sweep starting where the ends are, no end collision.
    pub(crate) const fn fresh(a: Vec2<Fx>, b: Vec2<Fx>) -> Self {
        Self {
            corners: [0; UMIROPE_CAPACITY],
            windings: [0; UMIROPE_CAPACITY],
            last: [a, b],
            arc_from: [ZERO; 2],
            collision: 0,
            phase: PHASE_REST,
            thrown: 0,
            stowed: 0,
            pushed: 0,
            zero: [0; 3],
        }
    }

    /// `true` if these bytes are the wrap state of a rope with `n ≤ CAP`
    /// points, with substeps or not (`substeps`): a winding code for each
    /// point and zero past them, the sweep's start in the domain, the `Arc`
    /// pull points in the domain mid-frame and zero otherwise, a known end
    /// collision and phase, a play state (at most one of a thrown and a
    /// stowed end, each 0, 1 or 2; none with substeps), the zero bytes
    /// zero.
    ///
    /// Written for the machine code, as it runs on every call: no branch,
    /// whole words at a time (the 16 windings as one `u128`, the tail's
    /// eight bytes as one `u64`, the corners masked by a window of
    /// [`PAST_U32`] in four vector ands).
    #[inline(always)]
    pub(crate) fn is_sound(&self, n: usize, substeps: bool) -> bool {
        // the masks of the slots at or past n: a window into a row of
        // sixteen zeros then sixteen ones, at 16 − n (n ≤ 16)
        let k = UMIROPE_CAPACITY.saturating_sub(n);
        let corners = if n == 0 {
            // the common case (no points): every slot unused, one vector OR
            self.corners.iter().fold(0, |acc, &c| acc | c)
        } else {
            let corner_past = PAST_U32.get(k..k + UMIROPE_CAPACITY).unwrap_or(&[0; UMIROPE_CAPACITY]);
            self.corners.iter().zip(corner_past).fold(0, |acc, (&c, &m)| acc | (c & m))
        };
        let past = PAST_U8.get(k..k + UMIROPE_CAPACITY).and_then(|m| <[u8; UMIROPE_CAPACITY]>::try_from(m).ok());
        let past = u128::from_le_bytes(past.unwrap_or([0; UMIROPE_CAPACITY]));
        let w = u128::from_le_bytes(self.windings);
        // a winding byte is 0, 1 or 2: its top six bits clear, and not 3
        let high = u128::from_le_bytes([0xFC; UMIROPE_CAPACITY]);
        let low = u128::from_le_bytes([0x01; UMIROPE_CAPACITY]);
        let threes = w & (w >> 1) & low;
        let windings = (w & high) | threes | (w & past);
        // the tail: collision ≤ 3, phase ≤ 2 (and 0 with substeps), thrown
        // and stowed ≤ 2 and not both set (nor either with substeps), the
        // pushed ends ≤ 3, three zero bytes
        let tail = u64::from_le_bytes([
            self.collision,
            self.phase,
            self.thrown,
            self.stowed,
            self.pushed,
            self.zero[0],
            self.zero[1],
            self.zero[2],
        ]);
        // with both codes ≤ 3 (the mask below), `thrown + 4·stowed` is in
        // 0..16; the pairs a rope can hold are (0, 0), (1, 0), (2, 0),
        // (0, 1), (0, 2): bits 0, 1, 2, 4 and 8 — only bit 0 with substeps
        let k = u32::from(self.thrown & 3) | (u32::from(self.stowed & 3) << 2);
        let pairs: u32 = if substeps { 0x001 } else { 0x117 };
        let play = (pairs >> k) & 1 != 0;
        let mid = self.phase == PHASE_WRAPPED;
        let [p, q] = self.arc_from;
        let arc_zero = (p.x.to_bits() | p.y.to_bits() | q.x.to_bits() | q.y.to_bits()) == 0;
        let arc = if mid { in_domain(p) & in_domain(q) } else { arc_zero };
        let phase = (self.phase != 3) & !(substeps & (self.phase != PHASE_REST));
        (windings == 0)
            & (corners == 0)
            & (tail & !0x03_0303_0303 == 0)
            & phase
            & play
            & in_domain(self.last[0])
            & in_domain(self.last[1])
            & arc
    }

    /// The core's wrap state of `rope` held here (a block [`is_sound`]
    /// accepted for it): the wraps of its points, the sweep's start, the
    /// end collision, and the `Arc` pull points — the stored ones mid-frame,
    /// else those the layer would take for the rope as it is.
    ///
    /// [`is_sound`]: Self::is_sound
    #[inline(always)]
    pub(crate) fn state<M: Metric, R: Recip>(&self, rope: &FfiRope<M, R>) -> WrapState<UMIROPE_CAPACITY> {
        let mut wraps = Points::new();
        for (&c, &w) in self.corners.iter().zip(&self.windings).take(rope.points().len()) {
            let _ = wraps.push_back(Wrap { corner: CornerId(c), winding: winding_of(w) });
        }
        // the pull points `WrapRope::new` takes: each end's neighbouring
        // point, or with none the other end's `prev`
        let (pts, a, b) = (rope.points(), rope.a(), rope.b());
        let arc_from = if self.phase == PHASE_WRAPPED {
            self.arc_from
        } else {
            [pts.front().unwrap_or(b.prev), pts.back().unwrap_or(a.prev)]
        };
        WrapState {
            wraps,
            last: self.last,
            arc_from,
            collision: collision_of(self.collision).unwrap_or(None),
            play: self.play(),
        }
    }

    /// The block holding wrap state `s` in phase `phase` (the `Arc` pull
    /// points kept only in [`PHASE_WRAPPED`]), with the ends `pushed`; its
    /// wraps from `wraps` (`s.wraps`, or the `WrapRope`'s own, which a
    /// caller that has one passes to spare a copy).
    #[inline(always)]
    pub(crate) fn of(
        wraps: &Points<Wrap, UMIROPE_CAPACITY>,
        s: &WrapState<UMIROPE_CAPACITY>,
        phase: u8,
        pushed: u8,
    ) -> Self {
        let mut b = Self::fresh(s.last[0], s.last[1]);
        for ((c, w), x) in b.corners.iter_mut().zip(b.windings.iter_mut()).zip(wraps.iter()) {
            *c = x.corner.0;
            *w = winding_code(x.winding);
        }
        b.collision = collision_code(s.collision);
        (b.thrown, b.stowed) = (side_code(s.play.thrown), side_code(s.play.stowed));
        if phase == PHASE_WRAPPED {
            b.arc_from = s.arc_from;
        }
        b.phase = phase;
        b.pushed = pushed;
        b
    }

    /// The wraps of the points, front to back.
    pub(crate) fn wrap(&self, i: usize) -> Option<Wrap> {
        let (&c, &w) = (self.corners.get(i)?, self.windings.get(i)?);
        Some(Wrap { corner: CornerId(c), winding: winding_of(w) })
    }

    /// A pinned point pushed on the front (`front`) or the back of a deque
    /// of `n` wraps (`n < CAP`).
    pub(crate) fn push(&mut self, front: bool, n: usize) {
        let (c, w) = (self.corners, self.windings);
        // slot i takes slot i − 1's wrap (front), or the new one at n (back)
        let from = |i: usize| {
            if front {
                i.wrapping_sub(1)
            } else if i == n {
                usize::MAX
            } else {
                i
            }
        };
        self.corners = core::array::from_fn(|i| c.get(from(i)).copied().unwrap_or(CornerId::NONE.0));
        self.windings = core::array::from_fn(|i| w.get(from(i)).copied().unwrap_or(0));
    }

    /// The front (`front`) or back wrap of a deque of `n ≥ 1` popped.
    pub(crate) fn pop(&mut self, front: bool, n: usize) {
        let (c, w) = (self.corners, self.windings);
        // slot i takes slot i + 1's wrap (front), or is cleared at n − 1 (back)
        let from = |i: usize| {
            if front {
                i + 1
            } else if i + 1 == n {
                usize::MAX
            } else {
                i
            }
        };
        self.corners = core::array::from_fn(|i| c.get(from(i)).copied().unwrap_or(0));
        self.windings = core::array::from_fn(|i| w.get(from(i)).copied().unwrap_or(0));
    }
}
