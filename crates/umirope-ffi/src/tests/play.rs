//! The play verbs from Rust, against the core's `WrapRope` verbs on the
//! core's `ArrayScenery` over the same arrays: bit for bit over scripted
//! sessions, every refusal changing nothing, the play state in the
//! storage.

use std::vec;
use std::vec::Vec;

use umirope::Side;
use umirope::wrap::{EndCollision, Event, WrapRope};

use super::wrapping::{NO_EVENT, describe, events_of, pi, scenery, want_event, wrap_rope_of};
use super::*;

/// One verb of a session.
#[derive(Clone, Copy, Debug)]
enum Verb {
    Push(u32, UmiropeVec2),
    Pump(u32, i32, Fx),
    Release(u32),
    Throw(u32, UmiropeVec2, Fx, UmiropeSolve),
    Lock(u32, u8),
}

fn core_side(s: u32) -> Side {
    if s == A { Side::A } else { Side::B }
}

fn core_solve(s: UmiropeSolve) -> Solve<Fx> {
    match s.kind {
        1 => Solve::Rigid,
        2 => Solve::Arc,
        3 => Solve::Fraction(Fx::from_bits(s.fraction)),
        _ => Solve::Spring { stiffness: Fx::from_bits(s.stiffness), damping: Fx::from_bits(s.damping) },
    }
}

const ARC: UmiropeSolve = UmiropeSolve { kind: UmiropeSolveKind::Arc as u32, fraction: 0, stiffness: 0, damping: 0 };
const SPRING: UmiropeSolve =
    UmiropeSolve { kind: UmiropeSolveKind::Spring as u32, fraction: 0, stiffness: 32768, damping: 6554 };

/// Applies `verb` through the C ABI and to the core's rope: the same
/// status, the same value returned (the pump's push, the release's
/// report).
fn apply<M: Metric, R: Recip>(r: &mut UmiropeRope, core: &mut WrapRope<M, R, UMIROPE_CAPACITY>, verb: Verb) {
    match verb {
        Verb::Push(side, a) => {
            let want = core.push(core_side(side), fx_of(a)).map_err(S::from).err().unwrap_or(S::Ok);
            assert_eq!(unsafe { umirope_push(r, side, a) }, want, "{verb:?}");
        }
        Verb::Pump(side, input, strength) => {
            let want = core.pump(core_side(side), i8::try_from(input).unwrap(), strength);
            let mut got = UmiropeVec2 { x: 7, y: 7 };
            let st = unsafe { umirope_pump(r, side, input, strength.to_bits(), &mut got) };
            match want {
                Ok(a) => assert_eq!((st, got), (S::Ok, c_vec(a)), "{verb:?}"),
                Err(e) => assert_eq!((st, got), (S::from(e), UmiropeVec2 { x: 7, y: 7 }), "{verb:?}"),
            }
        }
        Verb::Release(side) => {
            let want = core.release(core_side(side));
            let mut got = UmiropeReleased::default();
            assert_eq!(unsafe { umirope_release(r, side, &mut got) }, S::Ok);
            let want = UmiropeReleased { side: want.side as u32, pos: c_vec(want.pos), vel: c_vec(want.velocity) };
            assert_eq!(got, want);
        }
        Verb::Throw(side, vel, length, solve) => {
            let want = core.throw(core_side(side), fx_of(vel), length, core_solve(solve));
            let want = want.map_err(S::from).err().unwrap_or(S::Ok);
            assert_eq!(unsafe { umirope_throw(r, side, vel, length.to_bits(), solve) }, want, "{verb:?}");
        }
        Verb::Lock(side, locked) => {
            core.rope_mut().set_locked(core_side(side), locked == 1);
            assert_eq!(unsafe { umirope_set_locked(r, side, locked) }, S::Ok);
        }
    }
}

fn fx_of(p: UmiropeVec2) -> Vec2<Fx> {
    super::wrapping::fx_of(p)
}

/// The session's player rope: lure A and player B at `at`, 1 px of line,
/// gravity 0.25 px/frame², no solve, the rope's end collision
/// `collision`; in C and in the core.
fn player<M: Metric, R: Recip>(
    variant: Variant,
    at: UmiropeVec2,
    collision: Option<EndCollision>,
) -> (UmiropeRope, WrapRope<M, R, UMIROPE_CAPACITY>) {
    let mut r = filled();
    let end = UmiropeEnd { pos: at, vel: UmiropeVec2::default(), locked: 0 };
    let d = UmiropeRopeDesc { a: end, b: end, length: fx!(1).to_bits(), variant: variant.id() };
    unsafe {
        assert_eq!(umirope_rope_init(&mut r, &d), S::Ok);
        assert_eq!(umirope_set_gravity(&mut r, v(fx!(0), fx!(0.25))), S::Ok);
        assert_eq!(umirope_set_end_collision(&mut r, u32::from(storage::collision_code(collision))), S::Ok);
    }
    let cfg = Config::default().with_gravity(Vec2::new(fx!(0), fx!(0.25)));
    let e = End::free(fx_of(at));
    let core = WrapRope::try_new(Rope::new(e, e, fx!(1), cfg).unwrap()).unwrap().with_end_collision(collision);
    (r, core)
}

/// What a scripted session saw.
#[derive(Default, Debug)]
struct Seen {
    hooked: usize,
    pulled_back: usize,
    pumped: usize,
    released: usize,
}

/// The verbs of the session at `frame`, given what the rope is doing (the
/// core's, which the C rope equals): stand, throw up at the box and hook
/// on, let go of the ground and pump the swing, let go of the line, throw
/// sideways on a short spring line that runs out and is pulled back.
fn script(
    frame: u32,
    core: &WrapRope<impl Metric, impl Recip, UMIROPE_CAPACITY>,
    hooked_at: &mut Option<u32>,
) -> Vec<Verb> {
    let mut out = Vec::new();
    let p = core.play_state();
    match frame {
        0 => out.extend([Verb::Release(B), Verb::Lock(B, 1)]),
        3 => out.push(Verb::Throw(A, pi(0, -6), fx!(104), ARC)),
        _ => {}
    }
    if hooked_at.is_none() && frame > 3 && p.thrown.is_none() && core.rope().a().locked {
        *hooked_at = Some(frame);
        out.push(Verb::Lock(B, 0));
    }
    if let Some(h) = *hooked_at {
        let t = frame - h;
        if t == 20 {
            // the frame's one push of B, in place of its pump
            out.push(Verb::Push(B, v(fx!(0.5), fx!(-0.25))));
        } else if (1..=80).contains(&t) {
            // pump with the swing: +1 while the player moves right
            let input = if core.rope().b().velocity().x >= Fx::ZERO { 1 } else { -1 };
            out.push(Verb::Pump(B, input, fx!(0.125)));
        }
        if t == 81 {
            out.push(Verb::Release(B));
        }
        if t == 84 {
            out.push(Verb::Throw(A, pi(-9, 0), fx!(40), SPRING));
        }
    }
    out
}

/// A scripted session through the C ABI is the core's `WrapRope` session
/// bit for bit — each verb's status and value, every event, the rope, the
/// wrap state and the play state after every frame — for several
/// variants and end collisions; the session hooks on, pumps, lets go and
/// pulls a missed throw back.
#[test]
fn play_session_is_the_core_wrap_rope_bit_for_bit() {
    let sc = scenery();
    let core_sc = sc.core();
    let mut seen = Seen::default();
    for variant in [Variant::MagnitudeNr1, Variant::Rsqrt256Folded, Variant::ManhattanNr1, Variant::OctagonalNr1] {
        for collision in [None, Some(EndCollision::Slide)] {
            with_variant!(variant, M, R => {
                let (mut r, mut core) = player::<M, R>(variant, pi(125, 140), collision);
                let mut hooked_at = None;
                for frame in 0..220 {
                    for verb in script(frame, &core, &mut hooked_at) {
                        apply(&mut r, &mut core, verb);
                        seen.pumped += usize::from(matches!(verb, Verb::Pump(..)));
                        seen.released += usize::from(matches!(verb, Verb::Release(..)));
                        assert_eq!(wrap_rope_of::<M, R>(&r), core, "{variant} {collision:?} frame {frame} {verb:?}");
                    }
                    let mut got = [NO_EVENT; 8];
                    let mut ev = events_of(&mut got);
                    assert_eq!(unsafe { umirope_wrap_step(&mut r, &*sc.scenery, &mut ev) }, S::Ok);
                    let mut events = Vec::new();
                    core.step(&core_sc, |e| events.push(e));
                    let want: Vec<_> = events.iter().map(|e| want_event(e, &core_sc)).collect();
                    assert_eq!(&got[..ev.count], &want[..], "{variant} {collision:?} frame {frame}");
                    seen.hooked += events.iter().filter(|e| matches!(e, Event::Hooked { .. })).count();
                    seen.pulled_back += events.iter().filter(|e| matches!(e, Event::PulledBack { .. })).count();
                    let mine = wrap_rope_of::<M, R>(&r);
                    assert_eq!(mine, core, "{variant} {collision:?} frame {frame}");
                    assert_eq!(mine.play_state(), core.play_state());
                    let mut ps = UmiropePlayState::default();
                    assert_eq!(unsafe { umirope_get_play_state(&r, &mut ps) }, S::Ok);
                    let c = |s: Option<Side>| s.map_or(UMIROPE_NO_SIDE, |s| s as u32);
                    assert_eq!((ps.thrown, ps.stowed), (c(core.play_state().thrown), c(core.play_state().stowed)));
                    let mut limp = 9;
                    assert_eq!(unsafe { umirope_is_limp(&r, &mut limp) }, S::Ok);
                    assert_eq!(limp, u8::from(core.rope().is_limp()));
                }
                assert!(hooked_at.is_some(), "{variant} {collision:?}: the throw hooks on");
            });
        }
    }
    std::eprintln!("{seen:?}, each the core's");
    assert_eq!(seen.hooked, 8, "one hook a session");
    assert_eq!(seen.pulled_back, 8, "one miss a session");
    assert_eq!(seen.released, 16);
    // pumps on frames 1 to 80 after the hook, but the 20th's push
    assert_eq!(seen.pumped, 8 * 79);
}

/// Storage bytes 346 and 347 hold the play state, one end each (0 none,
/// 1 A, 2 B): a throw sets 346, a release 347, a hook clears 346.
#[test]
fn the_play_state_is_two_bytes_of_the_wrap_block() {
    let bytes = |r: &UmiropeRope| {
        let b = unsafe { r.opaque.as_ptr().cast::<u8>().add(346).cast::<[u8; 2]>().read() };
        let w = *unsafe { storage::wrap_block(r.opaque.as_ptr().cast()) };
        assert_eq!([w.thrown, w.stowed], b);
        b
    };
    let mut r = seed_rope(UmiropeVariant::MagnitudeNr1);
    assert_eq!(bytes(&r), [0, 0]);
    assert_eq!(unsafe { umirope_throw(&mut r, B, pi(1, 0), fx!(300).to_bits(), ARC) }, S::Ok);
    assert_eq!(bytes(&r), [2, 0]);
    assert_eq!(unsafe { umirope_release(&mut r, A, ptr::null_mut()) }, S::Ok);
    assert_eq!(bytes(&r), [0, 2]);
    assert_eq!(unsafe { umirope_throw(&mut r, B, pi(0, 1), fx!(300).to_bits(), ARC) }, S::Ok);
    assert_eq!(unsafe { umirope_release(&mut r, B, ptr::null_mut()) }, S::Ok);
    assert_eq!(bytes(&r), [0, 1]);
    // every pair of codes: a code past 2, or both ends, is corrupt
    for t in 0..=3u8 {
        for w in 0..=3u8 {
            let mut x = r_copy(&r);
            unsafe { x.opaque.as_mut_ptr().cast::<u8>().add(346).cast::<[u8; 2]>().write([t, w]) };
            let ok = t <= 2 && w <= 2 && (t == 0 || w == 0);
            let before = x.opaque;
            assert_eq!(unsafe { umirope_step(&mut x) }, if ok { S::Ok } else { S::Corrupt }, "{t} {w}");
            if !ok {
                assert_eq!(x.opaque, before);
            }
        }
    }
}

/// A rope in play with substeps is not one the API makes: a throw and a
/// release refuse a rope with substeps, substeps are refused on a rope in
/// play, and a storage holding both is corrupt.
#[test]
fn substeps_and_a_play_state_never_meet() {
    let mut r = seed_rope(UmiropeVariant::MagnitudeNr1);
    assert_eq!(unsafe { umirope_set_substeps(&mut r, 2) }, S::Ok);
    let before = r.opaque;
    let mut out = UmiropeReleased { side: 9, ..UmiropeReleased::default() };
    assert_eq!(unsafe { umirope_throw(&mut r, B, pi(1, 0), fx!(300).to_bits(), ARC) }, S::Unsupported);
    assert_eq!(unsafe { umirope_release(&mut r, B, &mut out) }, S::Unsupported);
    assert_eq!((r.opaque, out.side), (before, 9));
    // push and pump are the core rope's: they work with substeps
    assert_eq!(unsafe { umirope_push(&mut r, B, v(fx!(0.5), fx!(0))) }, S::Ok);
    let mut r = seed_rope(UmiropeVariant::MagnitudeNr1);
    assert_eq!(unsafe { umirope_throw(&mut r, B, pi(1, 0), fx!(300).to_bits(), ARC) }, S::Ok);
    let before = r.opaque;
    assert_eq!(unsafe { umirope_set_substeps(&mut r, 1) }, S::Unsupported);
    assert_eq!(r.opaque, before);
    assert_eq!(unsafe { umirope_set_substeps(&mut r, 0) }, S::Ok, "off is not substeps");
    // both, written by hand: corrupt
    let mut x = seed_rope(UmiropeVariant::MagnitudeNr1);
    assert_eq!(unsafe { umirope_set_substeps(&mut x, 1) }, S::Ok);
    unsafe { x.opaque.as_mut_ptr().cast::<u8>().add(347).write(1) };
    let before = x.opaque;
    assert_eq!(unsafe { umirope_step(&mut x) }, S::Corrupt);
    assert_eq!(x.opaque, before);
}

/// A plain step (and a plain constrain) of a rope in play is the wrapping
/// step round an empty scenery, byte for byte: a throw runs out of line
/// and is pulled back, a stowed end follows the hand, in `umirope_step`,
/// `umirope_step_all` and `umirope_advance` + `umirope_constrain` alike.
#[test]
fn a_plain_step_in_play_is_a_wrap_step_round_nothing() {
    let empty_sc = describe(Vec::new(), Vec::new(), Vec::new(), 4).built();
    let mut x = seed_rope(UmiropeVariant::MagnitudeNr1);
    assert_eq!(unsafe { umirope_set_gravity(&mut x, v(fx!(0), fx!(0.25))) }, S::Ok);
    assert_eq!(unsafe { umirope_throw(&mut x, B, pi(6, -2), fx!(120).to_bits(), ARC) }, S::Ok);
    let (mut y, mut z, mut batch) = (r_copy(&x), r_copy(&x), [r_copy(&x), r_copy(&x)]);
    let mut pulled = 0;
    for f in 0..120 {
        let mut got = [NO_EVENT; 4];
        let mut ev = events_of(&mut got);
        unsafe {
            assert_eq!(umirope_step(&mut x), S::Ok);
            assert_eq!(umirope_wrap_step(&mut y, &*empty_sc.scenery, &mut ev), S::Ok);
            assert_eq!(umirope_advance(&mut z), S::Ok);
            assert_eq!(umirope_constrain(&mut z), S::Ok);
            assert_eq!(umirope_step_all(batch.as_mut_ptr(), 2), S::Ok);
        }
        pulled += got[..ev.count].iter().filter(|e| e.kind == UmiropeEventKind::PulledBack as u32).count();
        assert!(same(&x, &y) && same(&x, &z) && same(&x, &batch[0]) && same(&x, &batch[1]), "frame {f}");
    }
    assert_eq!(pulled, 1, "the throw ran out of line and was pulled back");
    let mut ps = UmiropePlayState::default();
    assert_eq!(unsafe { umirope_get_play_state(&x, &mut ps) }, S::Ok);
    assert_eq!((ps.thrown, ps.stowed), (UMIROPE_NO_SIDE, B));
    // the stowed end rides with the hand
    assert_eq!(end_of(&x, A).pos, end_of(&x, B).pos);
}

/// Every refused verb changes no byte of the storage and writes no output;
/// the refusals are the core's, typed as the crate's statuses.
#[test]
fn refused_play_verbs_change_nothing() {
    let sc = scenery();
    let fresh = || {
        // a rope mid-throw with a pulley, B locked, gravity, arc
        let mut r = seed_rope(UmiropeVariant::MagnitudeNr1);
        unsafe {
            assert_eq!(umirope_set_gravity(&mut r, v(fx!(0), fx!(0.25))), S::Ok);
            assert_eq!(umirope_throw(&mut r, B, pi(3, 0), fx!(200).to_bits(), ARC), S::Ok);
            assert_eq!(umirope_set_locked(&mut r, A, 1), S::Ok);
            for _ in 0..3 {
                assert_eq!(umirope_wrap_step(&mut r, &*sc.scenery, ptr::null_mut()), S::Ok);
            }
        }
        r
    };
    let o = S::OutOfRange;
    let mut out = UmiropeVec2 { x: 5, y: 5 };
    let mut rel = UmiropeReleased { side: 5, ..UmiropeReleased::default() };
    let mut bad_out = [0u32; 4];
    let mis = unsafe { bad_out.as_mut_ptr().cast::<u8>().add(1) };
    type Call<'a> = &'a dyn Fn(*mut UmiropeRope, *mut UmiropeVec2, *mut UmiropeReleased, *mut u8) -> S;
    let cases: Vec<(S, &str, Call<'_>)> = vec![
        (o, "push accel.x 64.5", &|r, _, _, _| unsafe { umirope_push(r, B, v(fx!(64.5), fx!(0))) }),
        (o, "push accel.y -65", &|r, _, _, _| unsafe { umirope_push(r, B, v(fx!(0), fx!(-65))) }),
        (o, "push a locked end", &|r, _, _, _| unsafe { umirope_push(r, A, v(fx!(1), fx!(0))) }),
        (S::InvalidEnum, "push side 2", &|r, _, _, _| unsafe { umirope_push(r, 2, v(fx!(1), fx!(0))) }),
        (S::NullPointer, "push null", &|_, _, _, _| unsafe { umirope_push(ptr::null_mut(), B, v(fx!(1), fx!(0))) }),
        (o, "pump input 2", &|r, a, _, _| unsafe { umirope_pump(r, B, 2, fx!(0.5).to_bits(), a) }),
        (o, "pump input 257", &|r, a, _, _| unsafe { umirope_pump(r, B, 257, fx!(0.5).to_bits(), a) }),
        (o, "pump input i32::MIN", &|r, a, _, _| unsafe { umirope_pump(r, B, i32::MIN, fx!(0.5).to_bits(), a) }),
        (o, "pump strength 32.5", &|r, a, _, _| unsafe { umirope_pump(r, B, 1, fx!(32.5).to_bits(), a) }),
        (o, "pump strength -1 ulp", &|r, a, _, _| unsafe { umirope_pump(r, B, 1, -1, a) }),
        (o, "pump a locked end", &|r, a, _, _| unsafe { umirope_pump(r, A, 1, fx!(0.5).to_bits(), a) }),
        (S::InvalidEnum, "pump side 7", &|r, a, _, _| unsafe { umirope_pump(r, 7, 1, fx!(0.5).to_bits(), a) }),
        (S::Misaligned, "pump misaligned out", &|r, _, _, m| unsafe {
            umirope_pump(r, B, 1, fx!(0.5).to_bits(), m.cast())
        }),
        (S::InvalidEnum, "release side 2", &|r, _, x, _| unsafe { umirope_release(r, 2, x) }),
        (S::Misaligned, "release misaligned out", &|r, _, _, m| unsafe { umirope_release(r, B, m.cast()) }),
        (o, "throw velocity.x 257", &|r, _, _, _| unsafe { umirope_throw(r, A, pi(257, 0), fx!(100).to_bits(), ARC) }),
        (o, "throw velocity.y -300", &|r, _, _, _| unsafe {
            umirope_throw(r, A, pi(0, -300), fx!(100).to_bits(), ARC)
        }),
        (o, "throw length 0", &|r, _, _, _| unsafe { umirope_throw(r, A, pi(1, 0), 0, ARC) }),
        (o, "throw length 32768", &|r, _, _, _| unsafe {
            umirope_throw(r, A, pi(1, 0), fx!(32767).to_bits() + 1, ARC)
        }),
        (o, "throw fraction 0", &|r, _, _, _| unsafe {
            let s = UmiropeSolve { kind: UmiropeSolveKind::Fraction as u32, ..UmiropeSolve::default() };
            umirope_throw(r, A, pi(1, 0), fx!(100).to_bits(), s)
        }),
        (o, "throw spring stiffness 2", &|r, _, _, _| unsafe {
            let s = UmiropeSolve { stiffness: fx!(2).to_bits(), ..SPRING };
            umirope_throw(r, A, pi(1, 0), fx!(100).to_bits(), s)
        }),
        (S::InvalidEnum, "throw solve kind 0", &|r, _, _, _| unsafe {
            umirope_throw(r, A, pi(1, 0), fx!(100).to_bits(), UmiropeSolve::default())
        }),
        (S::InvalidEnum, "throw solve kind 5", &|r, _, _, _| unsafe {
            umirope_throw(r, A, pi(1, 0), fx!(100).to_bits(), UmiropeSolve { kind: 5, ..ARC })
        }),
        (S::InvalidEnum, "throw side 2", &|r, _, _, _| unsafe {
            umirope_throw(r, 2, pi(1, 0), fx!(100).to_bits(), ARC)
        }),
        (S::NullPointer, "is_limp null out", &|r, _, _, _| unsafe { umirope_is_limp(r, ptr::null_mut()) }),
        (S::Misaligned, "play state misaligned out", &|r, _, _, m| unsafe { umirope_get_play_state(r, m.cast()) }),
    ];
    for (want, name, f) in cases {
        let mut r = fresh();
        let before = r.opaque;
        assert_eq!(f(&mut r, &mut out, &mut rel, mis), want, "{name}");
        assert_eq!(r.opaque, before, "{name}: a refused call changed the rope");
        assert_eq!((out, rel.side, bad_out), (UmiropeVec2 { x: 5, y: 5 }, 5, [0; 4]), "{name}: an output written");
    }
    // the throw's velocity must keep the hand's position − velocity in the
    // domain: a hand at the domain's edge
    let mut r = fresh();
    let edge = UmiropeEnd { pos: v(fx!(16383), fx!(0)), vel: UmiropeVec2::default(), locked: 1 };
    assert_eq!(unsafe { umirope_set_end(&mut r, A, &edge) }, S::Ok);
    let before = r.opaque;
    assert_eq!(unsafe { umirope_throw(&mut r, B, pi(-2, 0), fx!(100).to_bits(), ARC) }, o);
    assert_eq!(r.opaque, before);
    // a damaged rope: every verb says so and changes nothing
    let mut r = fresh();
    r.opaque[43] ^= 1 << 20; // byte 346: the thrown code 2 becomes 2 | 16
    let before = r.opaque;
    let mut limp = 3;
    let mut ps = UmiropePlayState { thrown: 9, stowed: 9 };
    unsafe {
        assert_eq!(umirope_push(&mut r, B, v(fx!(1), fx!(0))), S::Corrupt);
        assert_eq!(umirope_pump(&mut r, B, 1, fx!(0.5).to_bits(), &mut out), S::Corrupt);
        assert_eq!(umirope_release(&mut r, B, &mut rel), S::Corrupt);
        assert_eq!(umirope_throw(&mut r, B, pi(1, 0), fx!(100).to_bits(), ARC), S::Corrupt);
        assert_eq!(umirope_is_limp(&r, &mut limp), S::Corrupt);
        assert_eq!(umirope_get_play_state(&r, &mut ps), S::Corrupt);
    }
    assert_eq!(r.opaque, before);
    assert_eq!((out, rel.side, limp, ps.thrown), (UmiropeVec2 { x: 5, y: 5 }, 5, 3, 9));
    // and a verb the core accepts writes its outputs (null discards them)
    let mut r = fresh();
    unsafe {
        assert_eq!(umirope_pump(&mut r, B, 1, fx!(0.5).to_bits(), ptr::null_mut()), S::Ok);
        assert_eq!(umirope_release(&mut r, B, ptr::null_mut()), S::Ok);
    }
}

/// A rope no verb touched is in no play state; `is_limp` is the core's
/// (no solve), not the play state.
#[test]
fn a_rope_no_verb_touched_is_not_in_play() {
    let mut r = seed_rope(UmiropeVariant::MagnitudeNr1);
    let mut ps = UmiropePlayState::default();
    let mut limp = 9;
    unsafe {
        assert_eq!(umirope_get_play_state(&r, &mut ps), S::Ok);
        assert_eq!(umirope_is_limp(&r, &mut limp), S::Ok);
    }
    assert_eq!((ps.thrown, ps.stowed, limp), (UMIROPE_NO_SIDE, UMIROPE_NO_SIDE, 0), "the seed rope's rigid solve");
    assert_eq!(unsafe { umirope_clear_effects(&mut r, UMIROPE_EFFECT_SOLVE) }, S::Ok);
    assert_eq!(unsafe { umirope_is_limp(&r, &mut limp) }, S::Ok);
    assert_eq!(limp, 1, "no solve: limp");
    assert_eq!(unsafe { umirope_get_play_state(&r, &mut ps) }, S::Ok);
    assert_eq!((ps.thrown, ps.stowed), (UMIROPE_NO_SIDE, UMIROPE_NO_SIDE), "limp is not released");
}

/// A `memcpy` of a rope in play is a snapshot of the play too: copied mid-
/// throw (between frames and between `umirope_wrap_sweep` and its constrain) and
/// stowed, the copy runs on as the original, byte for byte, and the throw
/// still hooks on.
#[test]
fn a_copy_of_a_rope_in_play_is_a_snapshot() {
    let sc = scenery();
    let (mut r, _) = player::<Magnitude, Lut<256, 1>>(Variant::MagnitudeNr1, pi(125, 140), None);
    unsafe {
        assert_eq!(umirope_set_locked(&mut r, B, 1), S::Ok);
        assert_eq!(umirope_throw(&mut r, A, pi(0, -6), fx!(104).to_bits(), ARC), S::Ok);
    }
    let mut hooked = 0;
    for frame in 0..40 {
        let mut snap = r_copy(&r);
        let mut got = [NO_EVENT; 4];
        let mut ev = events_of(&mut got);
        unsafe {
            assert_eq!(umirope_wrap_advance(&mut r), S::Ok);
            assert_eq!(umirope_wrap_sweep(&mut r, &*sc.scenery, &mut ev), S::Ok);
        }
        let mut mid = r_copy(&r);
        unsafe {
            assert_eq!(umirope_wrap_constrain(&mut r, &*sc.scenery, &mut ev), S::Ok);
            assert_eq!(umirope_wrap_constrain(&mut mid, &*sc.scenery, ptr::null_mut()), S::Ok);
            assert_eq!(umirope_wrap_step(&mut snap, &*sc.scenery, ptr::null_mut()), S::Ok);
        }
        hooked += got[..ev.count].iter().filter(|e| e.kind == UmiropeEventKind::Hooked as u32).count();
        assert!(same(&r, &mid) && same(&r, &snap), "frame {frame}");
        if frame == 30 {
            assert_eq!(unsafe { umirope_release(&mut r, B, ptr::null_mut()) }, S::Ok);
        }
    }
    assert_eq!(hooked, 1, "the throw hooks on the box");
    let mut ps = UmiropePlayState::default();
    assert_eq!(unsafe { umirope_get_play_state(&r, &mut ps) }, S::Ok);
    assert_eq!((ps.thrown, ps.stowed), (UMIROPE_NO_SIDE, A), "let go of, the lure stowed");
}
