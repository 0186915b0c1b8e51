//! `play`: the verbs a game drives a rope with, for C — push an end for one
//! frame, pump a swing, let go, throw — as the core's `WrapRope` has them
//! (`umirope::wrap::play`), on the rope and the wrap state in its storage.
//!
//! Each verb loads the core's `WrapRope` from the storage (the rope in
//! place, its wrap state and play state from the wrap block), runs the
//! core's verb on it and, if the verb succeeds, stores both back; a verb
//! the core refuses stores nothing, so a refused call leaves every byte as
//! it was. The play state (a throw in flight, a stowed line) lives in the
//! wrap block (the `storage` module's table), so a `memcpy` of a rope mid-
//! throw is a snapshot of the throw too.
//!
//! A thrown end hooks on in the wrapping frame's end collision
//! ([`crate::umirope_wrap_sweep`], or [`crate::umirope_wrap_step`]: a `HOOKED`
//! event), and the line is taken up to the hook, or pulled back when it
//! runs out (`PULLED_BACK`), in its constrain
//! ([`crate::umirope_wrap_constrain`]). The plain [`crate::umirope_step`] of a
//! rope in play is the wrapping step round an empty scenery, its events
//! discarded. The wrapping layer runs one step a frame, so the verbs that
//! start a play state ([`umirope_throw`], [`umirope_release`]) refuse a
//! rope with substeps (`UNSUPPORTED`), as the wrapping calls do.

use umirope::wrap::{Contact, Corner, CornerId, EndCollision, Face, SceneryQuery, WrapRope};
use umirope::{End, Fx, Side, Solve, Vec2, with_variant};

use crate::slot::{Slot, c_vec, checked, fx, put, run, slot};
use crate::storage::{self, WrapBlock};
use crate::{UmiropeFx, UmiropeRope, UmiropeSide, UmiropeStatus, UmiropeVec2};

/// The kind of a length solve (`UmiropeSolve.kind`); numbered from 1,
/// so that a zeroed `UmiropeSolve` names none and is refused.
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UmiropeSolveKind {
    /// The rigid solve (`umirope_set_solve_rigid()`).
    Rigid = 1,
    /// The energy-faithful rigid solve (`umirope_set_solve_arc()`).
    Arc = 2,
    /// A partial solve, `fraction` of the excess a frame
    /// (`umirope_set_solve_fraction()`).
    Fraction = 3,
    /// A spring, `stiffness` and `damping` (`umirope_set_solve_spring()`).
    Spring = 4,
}

/// A length solve, as `umirope_throw()` turns it on.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct UmiropeSolve {
    /// A `UmiropeSolveKind` value.
    pub kind: u32,
    /// `FRACTION`: the fraction of the excess removed a frame, `(0, 1]`;
    /// ignored by the other kinds.
    pub fraction: UmiropeFx,
    /// `SPRING`: `k`, `(0, 1]`; ignored by the other kinds.
    pub stiffness: UmiropeFx,
    /// `SPRING`: `c`, `[0, 1]`; ignored by the other kinds.
    pub damping: UmiropeFx,
}

/// "No end" in a `UmiropePlayState`.
pub const UMIROPE_NO_SIDE: u32 = u32::MAX;

/// What the play verbs left a rope doing (`umirope_get_play_state()`): the
/// core's `PlayState`. Both `UMIROPE_NO_SIDE` for a rope no verb touched.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct UmiropePlayState {
    /// The end in flight after a throw (`UmiropeSide` value), until it
    /// hooks on or is pulled back; else `UMIROPE_NO_SIDE`.
    pub thrown: u32,
    /// The end stowed at the other one (the line let go of, or a missed
    /// throw pulled back), which rides with it; else `UMIROPE_NO_SIDE`.
    pub stowed: u32,
}

/// What `umirope_release()` let go of: the core's `Released`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct UmiropeReleased {
    /// The end (`UmiropeSide` value).
    pub side: u32,
    /// Where it was let go, px.
    pub pos: UmiropeVec2,
    /// The velocity it flies on, `pos − prev`, px/frame: the velocity it
    /// had at the end of the last frame the rope held it.
    pub vel: UmiropeVec2,
}

/// A scenery with nothing in it: the plain frame of a rope in play is the
/// wrapping layer's round it.
struct Nothing;

impl SceneryQuery for Nothing {
    fn is_empty(&self) -> bool {
        true
    }
    fn for_each_corner_in<F: FnMut(CornerId, &Corner)>(&self, _: Vec2<Fx>, _: Vec2<Fx>, _: F) {}
    fn strictly_contains(&self, _: Vec2<Fx>) -> bool {
        false
    }
    fn blocks_path(&self, _: Vec2<Fx>, _: Vec2<Fx>, _: Vec2<Fx>) -> bool {
        false
    }
    fn crosses_segment(&self, _: Vec2<Fx>, _: Vec2<Fx>) -> bool {
        false
    }
    fn face(&self, _: Vec2<Fx>, _: Vec2<Fx>, _: Vec2<Fx>) -> Option<Face> {
        None
    }
    fn resolve_end(&self, _: EndCollision, _: Vec2<Fx>, _: Vec2<Fx>, _: End<Fx>) -> Option<Contact> {
        None
    }
}

/// The plain frame's part `constrain_only` (else the whole step) of a
/// checked storage holding a play state: the core's `WrapRope` frame round
/// [`Nothing`], events discarded, stored back at rest.
///
/// # Safety
/// `s` is a checked, writable storage with no substeps that no one else
/// uses during the call, and no reference into it is live.
pub(crate) unsafe fn plain_frame(s: Slot, constrain_only: bool) {
    // SAFETY: checked; only read.
    let block = *unsafe { storage::wrap_block(s.base) };
    with_variant!(s.variant, M, R => {
        // SAFETY: checked; `M` and `R` are its variant's.
        let r = *unsafe { s.rope::<M, R>() };
        let mut wr = WrapRope::from_state(r, block.state(&r));
        // the Verlet step takes the pushes made for it
        let pushed = if constrain_only {
            wr.constrain(&Nothing, &mut |_| {});
            block.pushed
        } else {
            wr.step(&Nothing, |_| {});
            0
        };
        // SAFETY: the caller guarantees the storage is writable.
        unsafe {
            s.store(wr.rope());
            storage::store_wrap(s.base, &WrapBlock::of(wr.wraps(), &wr.state(), storage::PHASE_REST, pushed));
        }
    });
}

/// Runs `$body` on the core's `WrapRope` (`$w`, mutable, its own variant's
/// type) made from the checked rope behind `$rope` and its wrap state, and
/// stores both back if the body gets to its end, in the phase the storage
/// was in: a refused call (`?` in the body) changes no byte of the storage.
/// `Result<T, UmiropeStatus>` of the body's value.
macro_rules! play {
    ($rope:expr, $s:ident, $w:ident, $pushed:ident => $body:expr) => {{
        // SAFETY: forwarded from the caller.
        let $s = unsafe { slot($rope.cast_const()) }?;
        // SAFETY: checked; only read here.
        let block = *unsafe { storage::wrap_block($s.base) };
        #[allow(unused_mut)]
        let mut $pushed = block.pushed;
        with_variant!($s.variant, M, R => {
            // SAFETY: checked; `M` and `R` are its variant's.
            let r = *unsafe { $s.rope::<M, R>() };
            let mut $w = WrapRope::from_state(r, block.state(&r));
            let value = $body;
            // SAFETY: the caller guarantees the storage is writable.
            unsafe {
                $s.store($w.rope());
                storage::store_wrap($s.base, &WrapBlock::of($w.wraps(), &$w.state(), block.phase, $pushed));
            }
            Ok::<_, UmiropeStatus>(value)
        })
    }};
}

/// `OUT_OF_RANGE` if end `side` was pushed since the last advance (one
/// push an end a frame, so that a frame's push stays in its range), else
/// `pushed` with `side`'s bit set.
fn push_once(pushed: u8, side: Side) -> Result<u8, UmiropeStatus> {
    let bit = 1 << (side as u8);
    if pushed & bit != 0 { Err(UmiropeStatus::OutOfRange) } else { Ok(pushed | bit) }
}

/// `OUT_OF_ORDER` for a rope in the middle of a split wrapping frame.
fn at_rest(phase: u8) -> Result<(), UmiropeStatus> {
    if phase == storage::PHASE_REST { Ok(()) } else { Err(UmiropeStatus::OutOfOrder) }
}

/// An out-parameter that may be null, checked when it is not.
fn optional<T>(out: *mut T) -> Result<(), UmiropeStatus> {
    if out.is_null() { Ok(()) } else { checked(out.cast_const()) }
}

fn side(s: u32) -> Result<Side, UmiropeStatus> {
    crate::slot::side(s)
}

/// The core's solve of a `UmiropeSolve` (its numbers are checked by the
/// core when it is turned on).
fn solve(s: UmiropeSolve) -> Result<Solve<Fx>, UmiropeStatus> {
    Ok(match s.kind {
        1 => Solve::Rigid,
        2 => Solve::Arc,
        3 => Solve::Fraction(Fx::from_bits(s.fraction)),
        4 => Solve::Spring { stiffness: Fx::from_bits(s.stiffness), damping: Fx::from_bits(s.damping) },
        _ => return Err(UmiropeStatus::InvalidEnum),
    })
}

/// A play state's end for C.
fn c_side(s: Option<Side>) -> u32 {
    s.map_or(UMIROPE_NO_SIDE, |s| s as u32)
}

/// Pushes end `side` (`UmiropeSide`) by `accel` px/frame² for the next
/// frame only (the core's `WrapRope::push`): kept where Verlet keeps
/// velocity, `prev ← prev − accel`, so without friction the next frame is
/// bit for bit the frame with gravity `g + accel`.
///
/// One push an end a frame: a second non-zero push (or pump) of the same
/// end before the next frame's Verlet step (`umirope_wrap_step()`,
/// `umirope_wrap_advance()`, `umirope_step()`, `umirope_step_all()`,
/// `umirope_step_all_unchecked()`, `umirope_advance()`) is refused with
/// `OUT_OF_RANGE`, so a frame's push stays within `[-64, 64]` px/frame²;
/// add the accelerations and push once. A zero push is always accepted
/// and changes nothing.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`,
/// `INVALID_ENUM` (side); `OUT_OF_RANGE` for a component of `accel`
/// outside `[-64, 64]` px/frame², a locked end, a push that would take
/// the end's `prev − accel` out of the domain, or a second push of the
/// end this frame.
///
/// # Safety
/// As `umirope_set_gravity()`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_push(rope: *mut UmiropeRope, side: u32, accel: UmiropeVec2) -> UmiropeStatus {
    run(|| {
        let side = self::side(side);
        play!(rope, _s, w, pushed => {
            let side = side?;
            w.push(side, fx(accel))?;
            if accel != UmiropeVec2::default() {
                pushed = push_once(pushed, side)?;
            }
        })
    })
}

/// Pumps end `side` (`UmiropeSide`): a push of `input · strength`
/// px/frame² along the rope's tangent there, perpendicular to the end's
/// segment to its neighbour (the last wrap point, or the other end), the
/// core's `WrapRope::pump` (`1/|d|` from the rope's own metric: no
/// divide). `input` 1 turns the end counter-clockwise on screen about its
/// neighbour (rightward at the bottom of a swing), -1 the other way, 0 not
/// at all. Writes the push made to `applied` (null: not written): zero for
/// input 0, strength 0, or an end on its neighbour.
///
/// # Errors
/// `NULL_POINTER` (rope), `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`,
/// `INVALID_ENUM` (side); `OUT_OF_RANGE` for `input` not -1, 0 or 1,
/// `strength` outside `[0, 32]` px/frame², a locked end, or as
/// `umirope_push()` (a non-zero pump is the end's one push this frame).
///
/// # Safety
/// As `umirope_set_gravity()`; `applied` is null or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_pump(
    rope: *mut UmiropeRope,
    side: u32,
    input: i32,
    strength: UmiropeFx,
    applied: *mut UmiropeVec2,
) -> UmiropeStatus {
    run(|| {
        let side = self::side(side);
        let a = play!(rope, _s, w, pushed => {
            let side = side?;
            optional(applied)?;
            // outside i8, as outside -1..=1: the core's refusal of `input`
            let input = i8::try_from(input).unwrap_or(i8::MAX);
            let a = w.pump(side, input, Fx::from_bits(strength))?;
            if a != Vec2::new(Fx::ZERO, Fx::ZERO) {
                pushed = push_once(pushed, side)?;
            }
            a
        })?;
        if !applied.is_null() {
            // SAFETY: checked; the caller guarantees it is writable.
            unsafe { put(applied, c_vec(a)) };
        }
        Ok(())
    })
}

/// Lets go of end `side` (`UmiropeSide`), the core's
/// `WrapRope::release`: the rope goes limp (its solve is turned off), the
/// end is unlocked and flies on with the velocity it has, and the line
/// comes back to it — the other end is stowed there and rides with it (no
/// end collision, no wrapping; its points are dropped). Ends a throw in
/// flight. Writes what was let go to `out` (null: not written).
///
/// # Errors
/// `NULL_POINTER` (rope), `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`,
/// `INVALID_ENUM` (side); `UNSUPPORTED` for a rope with substeps (a stowed
/// line is the wrapping layer's, which runs one step a frame);
/// `OUT_OF_ORDER` in the middle of a split wrapping frame
/// (`umirope_wrap_advance()`).
///
/// # Safety
/// As `umirope_set_gravity()`; `out` is null or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_release(
    rope: *mut UmiropeRope,
    side: u32,
    out: *mut UmiropeReleased,
) -> UmiropeStatus {
    run(|| {
        let side = self::side(side);
        let r = play!(rope, s, w, _pushed => {
            let side = side?;
            optional(out)?;
            // SAFETY: checked; only read.
            at_rest(unsafe { storage::wrap_block(s.base) }.phase)?;
            // SAFETY: checked; only read.
            if unsafe { s.view() }.substeps_log2().is_some() {
                return Err(UmiropeStatus::Unsupported);
            }
            w.release(side)
        })?;
        if !out.is_null() {
            let v = UmiropeReleased { side: r.side as u32, pos: c_vec(r.pos), vel: c_vec(r.velocity) };
            // SAFETY: checked; the caller guarantees it is writable.
            unsafe { put(out, v) };
        }
        Ok(())
    })
}

/// Throws end `side` (`UmiropeSide`) from the other end's position (the
/// hand) at `velocity` px/frame (the end's own, not relative to the hand),
/// on a slack line of set length `length`, with `solve` turned on — the
/// core's `WrapRope::throw`. Every point is dropped and the wrap state
/// starts afresh (the line leaves the hand straight). Until it hooks on,
/// the thrown end collides as `UMIROPE_END_COLLISION_STICK` whatever the
/// rope's end collision: where it meets the scenery it locks (`HOOKED`),
/// and the line is taken up to the hook (the set length becomes the
/// measured length, within the reel's limits). If the line goes taut
/// first it is pulled back to the hand and stowed (`PULLED_BACK`).
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`;
/// `INVALID_ENUM` for a side or solve kind that names none;
/// `OUT_OF_RANGE` for a component of `velocity` outside `[-256, 256]`
/// px/frame or one that takes the end's `prev` out of the domain, a
/// `length` outside `(0, 32767]` px or the reel's limits, or a solve's
/// number outside its range; `UNSUPPORTED` for a rope with substeps;
/// `OUT_OF_ORDER` in the middle of a split wrapping frame
/// (`umirope_wrap_advance()`).
///
/// # Safety
/// As `umirope_set_gravity()`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_throw(
    rope: *mut UmiropeRope,
    side: u32,
    velocity: UmiropeVec2,
    length: UmiropeFx,
    solve: UmiropeSolve,
) -> UmiropeStatus {
    run(|| {
        let (side, solve) = (self::side(side), self::solve(solve));
        play!(rope, s, w, _pushed => {
            let (side, solve) = (side?, solve?);
            // SAFETY: checked; only read.
            at_rest(unsafe { storage::wrap_block(s.base) }.phase)?;
            // SAFETY: checked; only read.
            if unsafe { s.view() }.substeps_log2().is_some() {
                return Err(UmiropeStatus::Unsupported);
            }
            w.throw(side, fx(velocity), Fx::from_bits(length), solve)?
        })
    })
}

/// Writes 1 to `out` if the rope has no length solve (a released rope,
/// whose ends fly as free particles, or one whose solve was never turned
/// on), else 0: the core's `Rope::is_limp`.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`.
///
/// # Safety
/// As `umirope_get_effects()`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_is_limp(rope: *const UmiropeRope, out: *mut u8) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let s = unsafe { slot(rope) }?;
        // SAFETY: checked; only read.
        let limp = unsafe { s.view() }.is_limp();
        checked(out)?;
        // SAFETY: checked; the caller guarantees it is writable.
        unsafe { put(out, u8::from(limp)) };
        Ok(())
    })
}

/// Writes which end is in flight after a throw and which is stowed to
/// `out`: the core's `WrapRope::play_state`.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`, `NOT_INITIALIZED`, `CORRUPT`.
///
/// # Safety
/// As `umirope_get_effects()`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_get_play_state(rope: *const UmiropeRope, out: *mut UmiropePlayState) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let s = unsafe { slot(rope) }?;
        // SAFETY: checked; only read.
        let b = unsafe { storage::wrap_block(s.base) };
        let v = b.play();
        checked(out)?;
        let v = UmiropePlayState { thrown: c_side(v.thrown), stowed: c_side(v.stowed) };
        // SAFETY: checked; the caller guarantees it is writable.
        unsafe { put(out, v) };
        Ok(())
    })
}

const _: () = assert!(UmiropeSide::B as u32 == 1 && UMIROPE_NO_SIDE > 1);
