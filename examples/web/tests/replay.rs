//! The host build of the page's game: scripted input tracks replayed on a
//! fresh world, their effects, and the hash a session ends in (pinned, so
//! a change to the rules, the level or the core's arithmetic shows).

use umirope_web::World;
use umirope_web::input::{LEFT, LET_GO, RESTART, RIGHT, THROW, UP};
use umirope_web::level::LevelStorage;
use umirope_web::play::{Mode, Tally};

/// Runs `(frames, mask)` runs on a fresh world; returns its hash, tally,
/// mode and frame count.
fn replay(script: &[(u32, u32)]) -> (u64, Tally, Mode, u32) {
    let mut storage = LevelStorage::new();
    let mut world = World::new(&mut storage);
    for &(frames, bits) in script {
        for _ in 0..frames {
            world.step(bits);
        }
    }
    (world.hash(), world.tally(), world.game().mode(), world.frame())
}

/// Let go, fall to the floor, throw up and right into the ceiling, swing
/// rightward, reel in.
const SESSION: [(u32, u32); 8] =
    [(30, 0), (1, LET_GO), (60, 0), (1, THROW), (60, 0), (90, RIGHT), (30, UP), (60, LEFT)];

#[test]
fn let_go_throw_and_hook_on_the_ceiling() {
    let (_, tally, mode, frames) = replay(&SESSION);
    assert_eq!(frames, SESSION.iter().map(|r| r.0).sum::<u32>());
    assert_eq!((tally.lets_go, tally.throws, tally.hooks, tally.pulled_back), (1, 1, 1, 0));
    assert_eq!(mode, Mode::Hooked);
}

#[test]
fn the_session_ends_in_its_pinned_hash() {
    let (hash, ..) = replay(&SESSION);
    assert_eq!(hash, 0x9f96_3969_202b_4838, "{hash:016x}");
}

#[test]
fn the_idle_swing_wraps_the_posts_corner() {
    let (_, tally, mode, _) = replay(&[(600, 0)]);
    assert_eq!(mode, Mode::Hooked);
    assert!(tally.wraps > 0 && tally.unwraps > 0, "{tally:?}");
    assert_eq!((tally.throws, tally.lets_go, tally.restarts), (0, 0, 0));
}

#[test]
fn the_keys_change_the_hash() {
    let frames = SESSION.iter().map(|r| r.0).sum();
    assert_ne!(replay(&SESSION).0, replay(&[(frames, 0)]).0);
}

#[test]
fn a_held_key_acts_once() {
    // throw held for 60 frames: one throw, as one press
    let (_, held, ..) = replay(&[(30, 0), (1, LET_GO), (60, 0), (60, THROW)]);
    let (_, tapped, ..) = replay(&[(30, 0), (1, LET_GO), (60, 0), (1, THROW), (59, 0)]);
    assert_eq!(held.throws, 1);
    assert_eq!(tapped.throws, 1);
}

#[test]
fn restart_is_the_start() {
    // 100 frames of pumping, then restart: the next 99 frames are a fresh
    // game's first 100 (the frame count goes on, so compare the rope)
    let mut s1 = LevelStorage::new();
    let mut s2 = LevelStorage::new();
    let mut a = World::new(&mut s1);
    let mut b = World::new(&mut s2);
    for _ in 0..100 {
        a.step(RIGHT);
    }
    a.step(RESTART);
    b.step(0);
    for _ in 0..99 {
        a.step(0);
        b.step(0);
    }
    assert_eq!(a.tally().restarts, 1);
    let (ra, rb) = (a.game().rope().rope(), b.game().rope().rope());
    assert_eq!((ra.a(), ra.b(), ra.length()), (rb.a(), rb.b(), rb.length()));
    assert!(ra.points().iter().eq(rb.points().iter()));
}

#[test]
fn reset_is_a_fresh_world() {
    let mut s1 = LevelStorage::new();
    let mut s2 = LevelStorage::new();
    let mut a = World::new(&mut s1);
    let b = World::new(&mut s2);
    for _ in 0..50 {
        a.step(RIGHT | THROW);
    }
    a.reset();
    assert_eq!((a.hash(), a.frame(), a.tally()), (b.hash(), b.frame(), b.tally()));
}

#[test]
fn bits_outside_the_mask_are_ignored() {
    let (plain, ..) = replay(&[(30, 0), (1, LET_GO), (60, RIGHT)]);
    let (noisy, ..) = replay(&[(30, 0xffff_ff80), (1, LET_GO | 0x100), (60, RIGHT | 0x8000_0000)]);
    assert_eq!(plain, noisy);
}

/// `Game::step_with` runs the same step as `Game::step`, once a frame,
/// inside the caller's closure, and hands back what the closure returns
/// (the GBA's stopwatch reading).
#[test]
fn step_with_runs_the_rope_step_inside_the_callers_closure() {
    use umirope::wrap::ArrayScenery;
    use umirope_web::level;
    use umirope_web::play::Game;

    let mut storage = LevelStorage::new();
    let scenery = ArrayScenery::new(level::SHAPES, storage.buffers(), level::CELL_LOG2).expect("the level");
    let (mut plain, mut timed) = (Game::new(), Game::new());
    let (mut plain_tally, mut timed_tally) = (Tally::default(), Tally::default());
    for frame in 0..240u32 {
        let bits = if frame % 40 < 20 { RIGHT } else { LEFT };
        plain.control(bits, &mut plain_tally);
        timed.control(bits, &mut timed_tally);
        plain.step(&scenery, &mut plain_tally);
        let before = timed.rope().rope().a().pos;
        let mut calls = 0;
        let got = timed.step_with(&scenery, &mut timed_tally, |rope_step| {
            rope_step();
            calls += 1;
            frame
        });
        assert_eq!((calls, got), (1, frame));
        assert_ne!(timed.rope().rope().a().pos, before, "frame {frame}: the hand moved");
        assert_eq!(timed.rope().rope().a().pos, plain.rope().rope().a().pos, "frame {frame}");
    }
    assert_eq!(timed_tally, plain_tally);
    assert!(plain_tally.wraps > 0, "the swing wrapped a corner: the events were counted");
    // the step is the closure's to run: one that never calls it leaves the
    // rope where it was
    let before = timed.rope().rope().a().pos;
    timed.step_with(&scenery, &mut timed_tally, |_| ());
    assert_eq!(timed.rope().rope().a().pos, before);
}
