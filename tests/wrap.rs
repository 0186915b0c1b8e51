//! Issue test 5: the wrapping scenes run on the 16.16 core through the
//! wrap crate and on the f64 reference with its own f64 wrapping
//! (`umirope_reference::wrap`, written apart from the wrap crate) agree on
//! the sequence of wrap/unwrap events — which end, which corner, wrap or
//! unwrap — and on each event's frame within ±1.
//!
//! The reference runs the quantised scene (the 16.16 run's own constants),
//! so the two differ by arithmetic alone. Every scene is compared over its
//! whole run; measured: every event on the same frame, except one event of
//! the two-free-ends scene one frame apart.

use umirope::Fx;
use umirope_harness::backend::reference::run_events;
use umirope_harness::backend::{WrapKind, WrapLog};
use umirope_harness::scene::{load, quantised, scenes_dir};
use umirope_harness::sim::Sim;
use umirope_reference::RefWrapKind;

/// (scene, frames compared).
const WINDOW: &[(&str, u32)] = &[
    // both ends locked, the hand carried 4½ times round the post and back: 36 events
    ("wrap_post.ron", 1330),
    // a slow pendulum, caught by the peg on every swing to the right: 32 events
    ("wrap_peg.ron", 3000),
    // the lure swinging under the box and round its corners, sliding: 9 events
    ("wrap_hook_box.ron", 600),
    // the stalactite and the spike: 10 events
    ("wrap_cave.ron", 900),
    // two free ends on one peg: 44 events
    ("wrap_shared_corners.ron", 900),
];

/// (frame, side is A, wrapped?, corner) of the 16.16 run.
fn fixed_events(file: &str, frames: u32) -> Vec<(u32, bool, bool, [f64; 2])> {
    let scene = load(scenes_dir().join(file)).expect("loads");
    let mut sim = Sim::new::<Fx>(&scene).expect("builds");
    for _ in 0..frames {
        sim.step().expect("steps");
    }
    let log: &[WrapLog] = sim.ropes()[0].wrap_log();
    log.iter()
        .map(|e| {
            assert!(matches!(e.kind, WrapKind::Wrapped | WrapKind::Unwrapped), "{file}: {e:?}");
            (e.frame, e.side == umirope::Side::A, e.kind == WrapKind::Wrapped, e.corner)
        })
        .collect()
}

fn reference_events(file: &str, frames: u32) -> Vec<(u32, bool, bool, [f64; 2])> {
    let scene = quantised(&load(scenes_dir().join(file)).expect("loads"));
    run_events(&scene, frames)[0]
        .iter()
        .map(|e| (e.frame, e.a_side, e.kind == RefWrapKind::Wrapped, e.corner))
        .collect()
}

#[test]
fn wrap_events_agree_with_the_f64_reference() {
    for &(file, frames) in WINDOW {
        let fixed = fixed_events(file, frames);
        let reference = reference_events(file, frames);
        let kinds = |v: &[(u32, bool, bool, [f64; 2])]| v.iter().map(|e| (e.1, e.2, e.3)).collect::<Vec<_>>();
        let worst = fixed.iter().zip(&reference).map(|(f, r)| f.0.abs_diff(r.0)).max().unwrap_or(0);
        println!("{file}: {} events in {frames} frames; worst frame difference {worst}", fixed.len());
        let first: Vec<String> = fixed
            .iter()
            .take(6)
            .map(|e| format!("{}{}@{}", if e.2 { "+" } else { "-" }, if e.1 { 'A' } else { 'B' }, e.0))
            .collect();
        println!("    first events (+wrap/-unwrap, end, frame): {}", first.join(" "));
        assert!(!fixed.is_empty(), "{file}: no wrap events");
        assert_eq!(
            kinds(&fixed),
            kinds(&reference),
            "{file}: the event sequences differ\n16.16 {fixed:?}\nf64   {reference:?}"
        );
        for (f, r) in fixed.iter().zip(&reference) {
            assert!(f.0.abs_diff(r.0) <= 1, "{file}: frames {} (16.16) and {} (f64) for {f:?}", f.0, r.0);
        }
    }
}

/// `lure_throw.ron`: the lure thrown on a slack line hooks onto the
/// ceiling's underside (end collision `Stick`) and locks there; the thrower
/// then swings under it on the taut line, touching nothing.
#[test]
fn the_thrown_lure_hooks_onto_the_ceiling_and_the_thrower_swings() {
    let scene = load(scenes_dir().join("lure_throw.ron")).expect("loads");
    let mut sim = Sim::new::<umirope::Fx>(&scene).expect("builds");
    let mut xs = Vec::new();
    for _ in 0..scene.frames {
        sim.step().expect("runs");
        xs.push(sim.snapshots()[0].b[0]);
    }
    let log = sim.ropes()[0].wrap_log();
    let hooks: Vec<&WrapLog> = log.iter().filter(|e| e.kind == WrapKind::Hooked).collect();
    assert_eq!(hooks.len(), 1, "one hook, the lure's: {log:?}");
    let hook = hooks[0];
    assert_eq!(hook.side, umirope::Side::A);
    assert_eq!(hook.corner[1], 20.0, "on the ceiling's underside: {hook:?}");
    let last = sim.snapshots()[0].clone();
    assert_eq!(last.a, hook.corner, "the hook holds where it hit");
    // taut, swinging: the thrower goes back and forth under the hook
    assert!((last.measured - last.length).abs() < 0.05, "{last:?}");
    let after: Vec<f64> = xs[hook.frame as usize + 40..].to_vec();
    let (lo, hi) = after.iter().fold((f64::MAX, f64::MIN), |(l, h), &x| (l.min(x), h.max(x)));
    assert!(lo < hook.corner[0] - 10.0 && hi > hook.corner[0] + 10.0, "swings either side of the hook: {lo}..{hi}");
}
