//! `wrap`: the core's wrapping layer for C: the wrapping frame of a rope
//! whose wrap state lives in its storage, on a scenery of the `scenery`
//! module, with its events written to a caller buffer.

use core::ptr;

use umirope::wrap::{Contact, Corner, CornerId, EndCollision, Event, Face, SceneryQuery, WrapRope};
use umirope::{End, Fx, Metric, Recip, Side, Variant, with_variant};

use crate::cache::{self, UmiropeWrapCache};
use crate::scenery::{Held, P, held};
use crate::slot::{Slot, c_vec, checked, get, put, run, slot};
use crate::storage::{self, PHASE_ADVANCED, PHASE_REST, PHASE_WRAPPED, WrapBlock};
use crate::{UmiropeRope, UmiropeScenery, UmiropeStatus, UmiropeVec2};

/// A point's wrap (`umirope_get_wrap()`).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct UmiropeWrap {
    /// The scenery corner it sits on, or `UINT32_MAX` for a point the
    /// engine pushed (a pulley: never unwrapped).
    pub corner: u32,
    /// Which way the rope bends there, traversed from A to B, on screen:
    /// 1 clockwise, -1 counter-clockwise, 0 pinned.
    pub winding: i32,
}

/// The end collision of a wrapping rope (`umirope_set_end_collision()`):
/// what a free end does when its path meets a surface.
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UmiropeEndCollision {
    /// Off: the end passes through the scenery.
    Off = 0,
    /// It stops at the surface and loses its velocity.
    Stop = 1,
    /// It stops at the surface and keeps moving along it.
    Slide = 2,
    /// It stops at the surface and locks there (the lure hooks on):
    /// a `HOOKED` event.
    Stick = 3,
}

/// What a wrap event says happened (`UmiropeEvent.kind`).
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UmiropeEventKind {
    /// An event of a later version of the core this header does not name.
    Other = 0,
    /// A corner was pushed on `side`'s end of the deque.
    Wrapped = 1,
    /// A wrap point was popped from `side`'s end of the deque.
    Unwrapped = 2,
    /// A corner should have been wrapped but the rope refused the point
    /// (`status`: `FULL`, or `OUT_OF_RANGE` if the rope would be too
    /// long); that end's sweep stopped for the frame. The corner is not
    /// wrapped and not retried: the frame's constrain moves the sweep's
    /// start on to where the end is, so the rope's segment stays through
    /// the solid (no collision, no further event for that corner) until it
    /// sweeps back out across the corner the way it came, or the engine
    /// makes room and the segment meets a corner again. An engine that must
    /// not let a rope lie through a solid keeps the deque from filling
    /// (pops pins, or lets go) when it sees this event.
    Refused = 3,
    /// An end had more wrap events in one frame than the core's budget
    /// (256); its sweep stopped there.
    Budget = 4,
    /// A free end hit a surface with `UMIROPE_END_COLLISION_STICK` (or a
    /// thrown end, `umirope_throw()`, hit one) and locked there, at
    /// `at`.
    Hooked = 5,
    /// A thrown end pulled its line taut before it hooked on: the line ran
    /// out, and the end was pulled back to the hand, where it was when the
    /// line ran out is `at` (the line is stowed, the rope limp).
    PulledBack = 6,
}

/// One wrap event.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct UmiropeEvent {
    /// A `UmiropeEventKind` value.
    pub kind: u32,
    /// The end whose segment it happened to (`UmiropeSide` value).
    pub side: u32,
    /// The corner (`WRAPPED`, `UNWRAPPED`, `REFUSED`), or `UINT32_MAX`.
    pub corner: u32,
    /// `WRAPPED`: the bend it holds (1 clockwise, -1 counter-clockwise);
    /// else 0.
    pub winding: i32,
    /// The corner's position (`WRAPPED`, `UNWRAPPED`, `REFUSED`), where
    /// the end holds (`HOOKED`), or where the thrown end was when its line
    /// ran out (`PULLED_BACK`), raw 16.16 px; else (0, 0).
    pub at: UmiropeVec2,
    /// `REFUSED`: why (`FULL` or `OUT_OF_RANGE`); else `OK`.
    pub status: UmiropeStatus,
}

/// Where a wrapping call writes its events: `capacity` slots at `events`,
/// of which the first `count` are taken. A call appends from `count` on
/// and adds to `count` (never past `capacity`) and to `dropped` (the
/// events that did not fit); the engine resets both when it has read them.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct UmiropeEvents {
    /// The caller's array of `capacity` events; null only with `capacity`
    /// 0 (then every event is counted in `dropped`). A null array with a
    /// `capacity` above 0 is refused with `NULL_POINTER`.
    pub events: *mut UmiropeEvent,
    /// Its length.
    pub capacity: usize,
    /// How many are taken (at most `capacity`).
    pub count: usize,
    /// How many events did not fit, in all the calls since it was reset.
    pub dropped: usize,
}

// ---------------------------------------------------------------------------
// the wrap state of a rope
// ---------------------------------------------------------------------------

/// Sets the end collision of a wrapping rope (an `UmiropeEndCollision`
/// value): what its free ends do when their path meets the scenery in a
/// wrapping call. Off at `umirope_rope_init()`.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`;
/// `INVALID_ENUM` for a value that names none.
///
/// # Safety
/// As `umirope_set_gravity()`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_set_end_collision(rope: *mut UmiropeRope, mode: u32) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let s = unsafe { slot(rope.cast_const()) }?;
        let code = u8::try_from(mode).ok().filter(|&c| storage::collision_of(c).is_some());
        let code = code.ok_or(UmiropeStatus::InvalidEnum)?;
        // SAFETY: checked; the caller guarantees it is writable.
        unsafe { storage::edit_wrap(s.base, |w| w.collision = code) };
        Ok(())
    })
}

/// Writes the rope's end collision (`UmiropeEndCollision` value) to `out`.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`.
///
/// # Safety
/// As `umirope_get_effects()`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_get_end_collision(rope: *const UmiropeRope, out: *mut u32) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let s = unsafe { slot(rope) }?;
        // SAFETY: checked; only read.
        let code = unsafe { storage::wrap_block(s.base) }.collision;
        checked(out)?;
        // SAFETY: checked; the caller guarantees it is writable.
        unsafe { put(out, u32::from(code)) };
        Ok(())
    })
}

/// Writes the wrap of point `index` (0 = end A's neighbour) to `out`: the
/// corner it sits on and the rope's bend there, or a pinned point.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`;
/// `OUT_OF_RANGE` if `index` is not below the point count.
///
/// # Safety
/// As `umirope_get_effects()`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_get_wrap(
    rope: *const UmiropeRope,
    index: usize,
    out: *mut UmiropeWrap,
) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let s = unsafe { slot(rope) }?;
        // SAFETY: checked; only read.
        let n = unsafe { s.view() }.points().len();
        // SAFETY: as above.
        let w = unsafe { storage::wrap_block(s.base) }.wrap(index).filter(|_| index < n);
        checked(out)?;
        let w = w.ok_or(UmiropeStatus::OutOfRange)?;
        // SAFETY: checked; the caller guarantees it is writable.
        unsafe { put(out, UmiropeWrap { corner: w.corner.0, winding: w.winding.sign() }) };
        Ok(())
    })
}

// ---------------------------------------------------------------------------
// wrapping calls
// ---------------------------------------------------------------------------

/// Where a call's events go: the caller's `UmiropeEvents`, checked.
struct Sink {
    out: *mut UmiropeEvents,
    events: *mut UmiropeEvent,
    capacity: usize,
    count: usize,
    dropped: usize,
}

impl Sink {
    /// The sink of `out` (null: events are discarded).
    ///
    /// # Safety
    /// `out` is null or points to a readable `UmiropeEvents` whose
    /// `events` is null or points to `capacity` writable events.
    unsafe fn new(out: *mut UmiropeEvents) -> Result<Self, UmiropeStatus> {
        if out.is_null() {
            return Ok(Self { out, events: ptr::null_mut(), capacity: 0, count: 0, dropped: 0 });
        }
        checked(out.cast_const())?;
        // SAFETY: checked; the caller guarantees it is readable.
        let e = unsafe { get(out.cast_const()) };
        if e.capacity > 0 {
            checked(e.events.cast_const())?;
        }
        if e.count > e.capacity {
            return Err(UmiropeStatus::OutOfRange);
        }
        Ok(Self { out, events: e.events, capacity: e.capacity, count: e.count, dropped: e.dropped })
    }

    /// Records `e` (or counts it dropped).
    fn push(&mut self, e: UmiropeEvent) {
        if self.count < self.capacity {
            // SAFETY: below the capacity of the caller's checked array.
            unsafe { self.events.add(self.count).write(e) };
            self.count += 1;
        } else {
            self.dropped = self.dropped.saturating_add(1);
        }
    }

    /// Writes the counts back.
    fn finish(self) {
        if !self.out.is_null() {
            // SAFETY: checked in `new`; the caller guarantees it is
            // writable.
            unsafe {
                (*self.out).count = self.count;
                (*self.out).dropped = self.dropped;
            }
        }
    }
}

/// A core event for C; corner positions from `scenery`.
fn c_event(e: Event, scenery: &Held) -> UmiropeEvent {
    use UmiropeEventKind as K;
    let at = |c: CornerId| scenery.corner(c).map_or(UmiropeVec2::default(), |c| c_vec(c.pos));
    let side = |s: Side| s as u32;
    let none = CornerId::NONE.0;
    let ev = |kind: K, s: Side, corner: CornerId| UmiropeEvent {
        kind: kind as u32,
        side: side(s),
        corner: corner.0,
        winding: 0,
        at: at(corner),
        status: UmiropeStatus::Ok,
    };
    match e {
        Event::Wrapped { side: s, corner, winding } => {
            UmiropeEvent { winding: winding.sign(), ..ev(K::Wrapped, s, corner) }
        }
        Event::Unwrapped { side: s, corner } => ev(K::Unwrapped, s, corner),
        Event::Refused { side: s, corner, error } => UmiropeEvent { status: error.into(), ..ev(K::Refused, s, corner) },
        Event::Budget { side: s } => ev(K::Budget, s, CornerId::NONE),
        Event::Hooked { side: s, at } => UmiropeEvent { at: c_vec(at), ..ev(K::Hooked, s, CornerId::NONE) },
        Event::PulledBack { side: s, at } => UmiropeEvent { at: c_vec(at), ..ev(K::PulledBack, s, CornerId::NONE) },
        _ => UmiropeEvent {
            kind: K::Other as u32,
            side: 0,
            corner: none,
            winding: 0,
            at: UmiropeVec2::default(),
            status: UmiropeStatus::Ok,
        },
    }
}

/// The scenery as a wrapping call asks it: the core's, with its
/// fingerprint only when the call has a cache (`stamp`), so that the
/// layer keeps its wedges only then. Without a cache the wedges built
/// during a call would be thrown away at its end: building them costs more
/// than the corner query they save in that one call. The events are the
/// same either way (the wedge is exact). One type for both, so that every
/// variant's frame is compiled once.
struct Query<'a> {
    held: &'a Held,
    stamp: Option<u64>,
}

impl SceneryQuery for Query<'_> {
    #[inline]
    fn is_empty(&self) -> bool {
        self.held.is_empty()
    }
    #[inline]
    fn for_each_corner_in<F: FnMut(CornerId, &Corner)>(&self, min: P, max: P, f: F) {
        self.held.for_each_corner_in(min, max, f);
    }
    #[inline]
    fn strictly_contains(&self, p: P) -> bool {
        self.held.strictly_contains(p)
    }
    #[inline]
    fn blocks_path(&self, pivot: P, a: P, b: P) -> bool {
        self.held.blocks_path(pivot, a, b)
    }
    #[inline]
    fn face(&self, pivot: P, a: P, b: P) -> Option<Face> {
        self.held.face(pivot, a, b)
    }
    #[inline]
    fn crosses_segment(&self, a: P, b: P) -> bool {
        self.held.crosses_segment(a, b)
    }
    #[inline]
    fn fingerprint(&self) -> Option<u64> {
        self.stamp
    }
    #[inline]
    fn resolve_end(&self, mode: EndCollision, pivot: P, last: P, end: End<Fx>) -> Option<Contact> {
        self.held.resolve_end(mode, pivot, last, end)
    }
}

/// What a wrapping call runs.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Wrapping {
    Step,
    Wrap,
    Constrain,
}

/// Checks the rope, the scenery, the cache and the events, then runs `w`
/// ([`frame_on`]).
///
/// # Safety
/// As `umirope_wrap_step_cached()`.
unsafe fn wrapping(
    rope: *mut UmiropeRope,
    scenery: *const UmiropeScenery,
    cache: *mut UmiropeWrapCache,
    events: *mut UmiropeEvents,
    w: Wrapping,
) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let s = unsafe { slot(rope.cast_const()) }?;
        // SAFETY: forwarded from the caller.
        let sc = unsafe { held(scenery) }?;
        if !cache.is_null() {
            checked(cache.cast_const())?;
        }
        // SAFETY: forwarded from the caller.
        let mut sink = unsafe { Sink::new(events) }?;
        // SAFETY: checked; only read here.
        if unsafe { s.view() }.substeps_log2().is_some() {
            return Err(UmiropeStatus::Unsupported);
        }
        // SAFETY: checked.
        let phase = unsafe { storage::wrap_block(s.base) }.phase;
        // the split frame's order: advance, wrap, constrain
        let needs = match w {
            Wrapping::Step => PHASE_REST,
            Wrapping::Wrap => PHASE_ADVANCED,
            Wrapping::Constrain => PHASE_WRAPPED,
        };
        if phase != needs {
            return Err(UmiropeStatus::OutOfOrder);
        }
        with_variant!(s.variant, M, R => {
            // SAFETY: checked; `M` and `R` are its variant's; the caller
            // guarantees the storage and the cache are writable.
            unsafe { frame_on::<M, R, true>(s, sc, cache, &mut sink, w) };
        });
        sink.finish();
        Ok(())
    })
}

/// Runs `w` through the core's `WrapRope` made from the rope in `s`, its
/// stored wrap state and the caches in `cache` (null: none), and stores
/// all three back. `CHECK`: the cache is read only if its check word
/// holds ([`cache::load`]); else it is trusted as the storage is (the
/// unchecked frame, [`cache::load_trusted`]).
///
/// # Safety
/// `s.base` is a storage of variant `M`, `R` whose bytes read as a rope
/// (its `bool`s valid), writable and used by no one else during the call;
/// `cache` is null or a writable, aligned cache, used by no one else.
#[inline(always)]
unsafe fn frame_on<M: Metric, R: Recip, const CHECK: bool>(
    s: Slot,
    sc: &Held,
    cache: *mut UmiropeWrapCache,
    sink: &mut Sink,
    w: Wrapping,
) {
    // SAFETY: forwarded from the caller; only read here.
    let block = unsafe { storage::wrap_block(s.base) };
    let pushed = block.pushed;
    // whether the frame had an event: only an event pushes or pops a wrap
    let mut any = false;
    let mut on = |e: Event| {
        any = true;
        sink.push(c_event(e, sc));
    };
    let q = &Query { held: sc, stamp: if cache.is_null() { None } else { sc.fingerprint() } };
    // SAFETY: forwarded from the caller; `M` and `R` are its variant's.
    let r = unsafe { s.rope::<M, R>() };
    // the state first, so that the rope is copied once, into the `WrapRope`
    let state = block.state(r);
    let wraps = state.wraps.len();
    let mut wr = WrapRope::from_state(*r, state);
    if !cache.is_null() {
        // SAFETY: forwarded from the caller (any bytes are a cache).
        let c = unsafe { &*cache };
        let (wedges, held) = if CHECK { cache::load(c, s.variant) } else { cache::load_trusted(c, s.variant) };
        wr.set_caches(wedges, held);
    }
    // a frame's Verlet step takes the pushes made for it
    let (phase, pushed) = match w {
        Wrapping::Step => {
            wr.step(q, &mut on);
            (PHASE_REST, 0)
        }
        Wrapping::Wrap => {
            wr.wrap(q, &mut on);
            (PHASE_WRAPPED, pushed)
        }
        Wrapping::Constrain => {
            wr.constrain(q, &mut on);
            (PHASE_REST, pushed)
        }
    };
    // SAFETY: forwarded from the caller.
    unsafe {
        s.store(wr.rope());
        let state = wr.state();
        if any || wr.wraps().len() != wraps {
            storage::store_wrap(s.base, &WrapBlock::of(wr.wraps(), &state, phase, pushed));
        } else {
            // no event: the wraps are the storage's already
            storage::store_frame(s.base, &state, phase, pushed);
            // (for a storage the checked call accepted: the unchecked one
            // may leave a damaged storage's other bytes as they were)
            #[cfg(test)]
            if CHECK {
                let full = WrapBlock::of(wr.wraps(), &state, phase, pushed);
                assert_eq!(*storage::wrap_block(s.base), full, "a frame with no event wrote another wrap block");
            }
        }
        if !cache.is_null() {
            let (wedges, held) = wr.caches();
            cache::store::<CHECK>(cache, &wedges, &held, s.variant);
        }
    }
}

/// One wrapping frame: reel, spring and Verlet; end collision (if on);
/// the wrap and unwrap sweep of both ends round `scenery`; the length
/// solve — the core's `WrapRope::step`, bit for bit. Events go to
/// `events` (null: discarded), A's before B's, in the order they happen.
///
/// # Errors
/// `NULL_POINTER` (the rope, the scenery, or an `events` whose array is
/// null with a `capacity` above 0), `MISALIGNED`, `NOT_INITIALIZED`
/// (rope or scenery), `CORRUPT` (rope or scenery: `UmiropeScenery`);
/// `OUT_OF_RANGE` for an `events` whose `count` is past its `capacity`;
/// `UNSUPPORTED` for a rope with substeps; `OUT_OF_ORDER` in the middle
/// of a split frame (`umirope_wrap_advance()`). Then nothing is changed:
/// neither the rope nor `events`.
///
/// # Safety
/// As `umirope_set_gravity()`; `scenery` is null or a scenery as
/// `umirope_scenery_init()` requires; `events` is null or points to a
/// writable `UmiropeEvents` whose `events` points to `capacity`
/// writable `UmiropeEvent`s (or is null, with `capacity` 0).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_wrap_step(
    rope: *mut UmiropeRope,
    scenery: *const UmiropeScenery,
    events: *mut UmiropeEvents,
) -> UmiropeStatus {
    // SAFETY: forwarded from the caller.
    unsafe { wrapping(rope, scenery, ptr::null_mut(), events, Wrapping::Step) }
}

/// The first part of a wrapping frame split for an engine's own code:
/// reel, spring and Verlet (`umirope_advance()`), refusing a rope
/// with substeps as the wrapping calls do. Then `umirope_wrap_sweep()`, then
/// `umirope_wrap_constrain()`: the three are `umirope_wrap_step()`.
///
/// The order is enforced, and kept in the rope's storage (so a snapshot
/// taken mid-frame resumes it): `umirope_wrap_advance()`, then
/// `umirope_wrap_sweep()`, then `umirope_wrap_constrain()`, each once, and only
/// between frames a new advance. While the frame is open every other
/// stepping call (`umirope_step()`, `umirope_step_all()`,
/// `umirope_step_all_unchecked()`, `umirope_advance()`, `umirope_constrain()`,
/// `umirope_wrap_step()`, a second `umirope_wrap_advance()` or
/// `umirope_wrap_sweep()`, a `umirope_wrap_constrain()` before the wrap), and
/// `umirope_set_substeps()`, `umirope_throw()` and `umirope_release()`, return
/// `OUT_OF_ORDER` and change nothing. The other calls (the queries, the
/// setters, the points, `umirope_push()` for the next frame) are taken
/// between the three as at any time.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`;
/// `UNSUPPORTED` for a rope with substeps; `OUT_OF_ORDER` unless the rope
/// is between frames.
///
/// # Safety
/// As `umirope_set_gravity()`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_wrap_advance(rope: *mut UmiropeRope) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let s = unsafe { slot(rope.cast_const()) }?;
        // SAFETY: checked; only read.
        if unsafe { s.view() }.substeps_log2().is_some() {
            return Err(UmiropeStatus::Unsupported);
        }
        // SAFETY: forwarded from the caller (`OUT_OF_ORDER` unless the
        // rope is between frames).
        match unsafe { crate::umirope_advance(rope) } {
            // SAFETY: checked; the caller guarantees it is writable.
            UmiropeStatus::Ok => unsafe { storage::edit_wrap(s.base, |b| b.phase = PHASE_ADVANCED) },
            e => return Err(e),
        }
        Ok(())
    })
}

/// The middle of a split wrapping frame: end collision (if on), then the
/// wrap and unwrap sweep of both ends from where they were at the last
/// constrain to where they are now (`WrapRope::wrap`). The rope keeps what
/// the following `umirope_wrap_constrain()` needs in its storage (a
/// snapshot taken between the two restores the frame midway).
///
/// # Errors
/// As `umirope_wrap_step()`; `OUT_OF_ORDER` unless the last stepping call
/// was `umirope_wrap_advance()`.
///
/// # Safety
/// As `umirope_wrap_step()`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_wrap_sweep(
    rope: *mut UmiropeRope,
    scenery: *const UmiropeScenery,
    events: *mut UmiropeEvents,
) -> UmiropeStatus {
    // SAFETY: forwarded from the caller.
    unsafe { wrapping(rope, scenery, ptr::null_mut(), events, Wrapping::Wrap) }
}

/// The end of a split wrapping frame: the length solve (with the `Arc`
/// solve, along the pull directions `umirope_wrap_sweep()` kept), the end
/// collision's check of the solve's motion, its sweep, and the sweep's
/// start set to where the ends are (`WrapRope::constrain`).
///
/// # Errors
/// As `umirope_wrap_step()`; `OUT_OF_ORDER` unless the last stepping call
/// was `umirope_wrap_sweep()`.
///
/// # Safety
/// As `umirope_wrap_step()`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_wrap_constrain(
    rope: *mut UmiropeRope,
    scenery: *const UmiropeScenery,
    events: *mut UmiropeEvents,
) -> UmiropeStatus {
    // SAFETY: forwarded from the caller.
    unsafe { wrapping(rope, scenery, ptr::null_mut(), events, Wrapping::Constrain) }
}

/// `umirope_wrap_step()` with the frame's caches kept in `cache` between
/// calls (`UmiropeWrapCache`; null: none, and this is
/// `umirope_wrap_step()`): the rope, the events and the status are
/// `umirope_wrap_step()`'s, bit for bit, whatever the cache holds, and
/// the frame skips the corner query while the rope's ends swing inside a
/// sector the cache knows to be clear. On `OK` the cache is rewritten; on
/// any other status nothing is changed, the cache included.
///
/// # Errors
/// As `umirope_wrap_step()`; `MISALIGNED` for a cache not aligned to 8.
///
/// # Safety
/// As `umirope_wrap_step()`; `cache` is null or points to a writable
/// `UmiropeWrapCache` (initialised: any bytes).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_wrap_step_cached(
    rope: *mut UmiropeRope,
    scenery: *const UmiropeScenery,
    cache: *mut UmiropeWrapCache,
    events: *mut UmiropeEvents,
) -> UmiropeStatus {
    // SAFETY: forwarded from the caller.
    unsafe { wrapping(rope, scenery, cache, events, Wrapping::Step) }
}

/// `umirope_wrap_step_cached()` without checking the rope whole first:
/// for the frame loop's ropes and caches, which only this library's calls
/// write (the wrapping frame's `umirope_step_all_unchecked()`).
///
/// It checks the pointers, the rope tag and the variant, and the few
/// bytes that keep the frame defined and its meaning the checked one's:
/// each end's `locked` byte, that the rope has no substeps, and that it is
/// neither in play nor mid-frame. A rope that fails any of these goes to
/// `umirope_wrap_step_cached()`, which checks it whole and refuses or
/// steps it. The scenery and the events are checked as every wrapping
/// call checks them (a scenery holds pointers). Otherwise the rope, the
/// events and the status are `umirope_wrap_step_cached()`'s with the same
/// cache, bit for bit, for a fraction of the checks' cost
/// (`docs/report/c-abi.md` has both counted).
///
/// What it does not check is the rest of what the checked call does: the
/// rope's positions, effects and wrap state in range and canonical, and
/// the cache's check word. The cache is trusted as the rope is: its key
/// alone says whether it holds a cache, and of which variant, and on `OK`
/// it is rewritten with its check word 0, so a checked call given it next
/// starts from an empty cache, to the same results. A storage or cache damaged
/// there is stepped as whatever its bytes read as, without undefined
/// behaviour and in bounded time, but not as any rope the library could
/// make (a damaged wedge can hide a corner), and the storage may stay
/// non-canonical (and a debug build of the library may stop at an
/// arithmetic overflow). After writing a storage's bytes yourself, check
/// it once with `umirope_rope_check()` (or step it with a checked call),
/// and zero its cache (or step it once with `umirope_wrap_step_cached()`).
///
/// # Errors
/// `NULL_POINTER` or `MISALIGNED` for the rope; then as
/// `umirope_wrap_step_cached()` (for a rope that goes to it, all of its
/// errors; then nothing is changed).
///
/// # Safety
/// As `umirope_wrap_step_cached()`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_wrap_step_unchecked(
    rope: *mut UmiropeRope,
    scenery: *const UmiropeScenery,
    cache: *mut UmiropeWrapCache,
    events: *mut UmiropeEvents,
) -> UmiropeStatus {
    if rope.is_null() {
        return UmiropeStatus::NullPointer;
    }
    if !rope.is_aligned() {
        return UmiropeStatus::Misaligned;
    }
    let base = rope.cast::<u8>();
    // SAFETY: non-null and aligned; the caller's rope; only read.
    let first = unsafe { base.cast::<storage::Header>().read() };
    // SAFETY: as above.
    let at_rest = unsafe { storage::wraps_at_rest(base) };
    let (variant, frame) = match WRAP_AT_REST.get(first.variant as usize) {
        Some(&Some(row)) if at_rest & (first.magic == storage::MAGIC) => row,
        // SAFETY: forwarded from the caller.
        _ => return unsafe { wrap_step_checked(rope, scenery, cache, events) },
    };
    run(|| {
        // SAFETY: forwarded from the caller.
        let sc = unsafe { held(scenery) }?;
        if !cache.is_null() {
            checked(cache.cast_const())?;
        }
        // SAFETY: forwarded from the caller.
        let mut sink = unsafe { Sink::new(events) }?;
        // SAFETY: the header names this variant and the bytes read as a
        // rope at rest with no substeps (`storage::wraps_at_rest`); the
        // caller guarantees the rest.
        unsafe { frame(Slot { base, variant }, sc, cache, &mut sink) };
        sink.finish();
        Ok(())
    })
}

/// The unchecked wrapping frame of a rope of one variant.
type WrapAtRest = unsafe fn(Slot, &Held, *mut UmiropeWrapCache, &mut Sink);

/// Each variant and its [`WrapAtRest`], by its number (`None` for a row
/// this build left out).
static WRAP_AT_REST: [Option<(Variant, WrapAtRest)>; Variant::TABLE_ROWS as usize] = {
    let mut t: [Option<(Variant, WrapAtRest)>; Variant::TABLE_ROWS as usize] = [None; Variant::TABLE_ROWS as usize];
    let mut k = 0;
    while k < Variant::ALL.len() {
        let v = Variant::ALL[k];
        t[v.id() as usize] = Some((v, with_variant!(v, M, R => wrap_at_rest::<M, R>)));
        k += 1;
    }
    t
};

/// The unchecked wrapping frame: [`frame_on`], the cache trusted.
///
/// # Safety
/// `s` is a storage of variant `M`, `R` (`s.variant`) that
/// `storage::wraps_at_rest` accepted, writable and used by no one else;
/// `cache` is null or an aligned, writable cache.
unsafe fn wrap_at_rest<M: Metric, R: Recip>(s: Slot, sc: &Held, cache: *mut UmiropeWrapCache, sink: &mut Sink) {
    // SAFETY: forwarded from the caller.
    unsafe { frame_on::<M, R, false>(s, sc, cache, sink, Wrapping::Step) };
}

/// `umirope_wrap_step_cached()`, where the unchecked frame sends a rope it
/// will not take.
///
/// # Safety
/// As `umirope_wrap_step_cached()`.
#[cold]
#[inline(never)]
unsafe fn wrap_step_checked(
    rope: *mut UmiropeRope,
    scenery: *const UmiropeScenery,
    cache: *mut UmiropeWrapCache,
    events: *mut UmiropeEvents,
) -> UmiropeStatus {
    // SAFETY: forwarded from the caller.
    unsafe { wrapping(rope, scenery, cache, events, Wrapping::Step) }
}

/// `umirope_wrap_sweep()` with the caches in `cache`, as
/// `umirope_wrap_step_cached()` keeps them (null: none).
///
/// # Errors
/// As `umirope_wrap_sweep()`; `MISALIGNED` for a cache not aligned to 8.
///
/// # Safety
/// As `umirope_wrap_step_cached()`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_wrap_sweep_cached(
    rope: *mut UmiropeRope,
    scenery: *const UmiropeScenery,
    cache: *mut UmiropeWrapCache,
    events: *mut UmiropeEvents,
) -> UmiropeStatus {
    // SAFETY: forwarded from the caller.
    unsafe { wrapping(rope, scenery, cache, events, Wrapping::Wrap) }
}

/// `umirope_wrap_constrain()` with the caches in `cache`, as
/// `umirope_wrap_step_cached()` keeps them (null: none).
///
/// # Errors
/// As `umirope_wrap_constrain()`; `MISALIGNED` for a cache not aligned to
/// 8.
///
/// # Safety
/// As `umirope_wrap_step_cached()`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_wrap_constrain_cached(
    rope: *mut UmiropeRope,
    scenery: *const UmiropeScenery,
    cache: *mut UmiropeWrapCache,
    events: *mut UmiropeEvents,
) -> UmiropeStatus {
    // SAFETY: forwarded from the caller.
    unsafe { wrapping(rope, scenery, cache, events, Wrapping::Constrain) }
}
