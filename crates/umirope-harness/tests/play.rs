//! Play mode, headless: scripted key sequences on `assets/scenes/play_gap.ron`
//! through [`PlaySession`] (what `umirope view --play` runs), checked
//! against the physics — a throw hooks on, pumping with the swing raises
//! it, a released player flies on with the velocity it had, the line wraps
//! round the post and comes off it, a pump pushes along the tangent only —
//! and the recorded track, as a scene, replays the session bit for bit.

use umirope::Side;
use umirope_harness::backend::{Snapshot, WrapKind};
use umirope_harness::play::{Keys, PUMP, PlaySession};
use umirope_harness::scene::{load, parse, scenes_dir};
use umirope_harness::sim::run;
use umirope_harness::spec::Scene;

/// 18/64 px/frame², the scene's gravity.
const G: f64 = 0.28125;

fn level() -> Scene {
    load(scenes_dir().join("play_gap.ron")).expect("loads")
}

/// A key script: from frame `.0` for `.1` frames, these keys. `swing: true`
/// holds Right while the player moves right and Left while it moves left
/// (pumping with the swing).
#[derive(Clone, Copy, Default)]
struct Hold {
    from: u32,
    frames: u32,
    keys: Keys,
    swing: bool,
}

fn hold(from: u32, frames: u32, keys: Keys) -> Hold {
    Hold { from, frames, keys, swing: false }
}

const THROW: Keys = Keys { throw: true, left: false, right: false, up: false, down: false, release: false, aim: None };
const UP: Keys = Keys { up: true, ..NONE };
const RELEASE: Keys = Keys { release: true, ..NONE };
const NONE: Keys = Keys { left: false, right: false, up: false, down: false, throw: false, release: false, aim: None };

fn with_swing(from: u32, frames: u32) -> Hold {
    Hold { from, frames, keys: NONE, swing: true }
}

/// The keys of frame `f` of `script` for the session as it is.
fn keys_at(p: &PlaySession, script: &[Hold], f: u32) -> Keys {
    let mut k = NONE;
    for h in script {
        if (h.from..h.from + h.frames).contains(&f) {
            k = h.keys;
            if h.swing {
                let v = p.ropes()[0].velocity(Side::B);
                (k.right, k.left) = (v[0] >= 0.0, v[0] < 0.0);
            }
        }
    }
    k
}

/// Plays `frames` frames of `script`: the session and every state (state 0
/// first, as [`run`] returns them).
fn play(script: &[Hold], frames: u32) -> (PlaySession, Vec<Snapshot>) {
    let mut p = PlaySession::new(&level()).expect("builds");
    let mut states = vec![p.snapshots()[0].clone()];
    for f in 0..frames {
        let k = keys_at(&p, script, f);
        p.step(&k).expect("steps");
        states.push(p.snapshots()[0].clone());
    }
    (p, states)
}

/// The level's own session (its `input` track was recorded from these keys).
fn the_levels_keys() -> Vec<Hold> {
    vec![
        hold(0, 1, THROW),
        hold(20, 2, UP),
        with_swing(30, 247),
        hold(277, 1, RELEASE),
        hold(330, 1, Keys { left: true, ..THROW }),
    ]
}

fn hooks(p: &PlaySession, side: Side) -> Vec<(u32, [f64; 2])> {
    p.ropes()[0]
        .wrap_log()
        .iter()
        .filter(|e| e.kind == WrapKind::Hooked && e.side == side)
        .map(|e| (e.frame, e.corner))
        .collect()
}

#[test]
fn a_throw_hooks_on_the_ceiling_and_takes_the_line_up() {
    let (p, states) = play(&[hold(0, 1, THROW)], 30);
    let h = hooks(&p, Side::A);
    assert_eq!(h.len(), 1, "{h:?}");
    let (frame, at) = h[0];
    // on the ceiling's face, y = 48, within the 104 px line of the hand at (56, 130)
    assert_eq!(at[1], 48.0);
    assert!((at[0] - 56.0).hypot(at[1] - 130.0) <= 104.0);
    // the lure stays where it hooked; the line is the hook's distance
    let after = &states[frame as usize + 2];
    assert_eq!(after.a, at);
    let d = (after.a[0] - after.b[0]).hypot(after.a[1] - after.b[1]);
    assert!((after.length - d).abs() < 1e-3, "L {} for {d}", after.length);
    // and before it hooked, the lure flew the throw's parabola: 60° up and
    // forward at 10 px/frame, gravity bending it
    let s1 = &states[1];
    assert!((s1.a[0] - (56.0 + 5.0)).abs() < 1e-3 && (s1.a[1] - (130.0 - 8.66015625 + G)).abs() < 1e-3, "{s1:?}");
}

#[test]
fn a_throw_that_runs_out_of_line_is_pulled_back() {
    // thrown low to the right, under the ceiling, over the pit: no surface
    // within 104 px
    let flat = Keys { aim: Some([300.0, 100.0]), ..THROW };
    let (p, states) = play(&[hold(0, 1, flat)], 20);
    let back: Vec<_> = p.ropes()[0].wrap_log().iter().filter(|e| e.kind == WrapKind::PulledBack).collect();
    assert_eq!(back.len(), 1);
    assert!(hooks(&p, Side::A).is_empty());
    let last = states.last().expect("states");
    assert_eq!(last.a, last.b, "the line is stowed at the player");
    assert!(p.status().expect("a rope").limp);
}

/// Peak distances from the hook's vertical, one per half swing (between
/// reversals of the player's horizontal velocity), over `states`.
fn amplitudes(states: &[Snapshot], hook_x: f64) -> Vec<f64> {
    let mut out = Vec::new();
    let mut peak = 0.0f64;
    for w in states.windows(3) {
        peak = peak.max((w[1].b[0] - hook_x).abs());
        let (v0, v1) = (w[1].b[0] - w[0].b[0], w[2].b[0] - w[1].b[0]);
        if v0 != 0.0 && v1 != 0.0 && (v0 > 0.0) != (v1 > 0.0) {
            out.push(peak);
            peak = 0.0;
        }
    }
    out
}

#[test]
fn pumping_with_the_swing_raises_it_swing_after_swing() {
    let start = [hold(0, 1, THROW), hold(20, 2, UP)];
    let mut pumped = start.to_vec();
    pumped.push(with_swing(30, 150));
    let (_, still) = play(&start, 180);
    let (_, swung) = play(&pumped, 180);
    let hook_x = swung[40].a[0];
    let a_still = amplitudes(&still[30..], hook_x);
    let a_swung = amplitudes(&swung[30..], hook_x);
    println!("half-swing amplitudes: pumped {a_swung:?}, not pumped {a_still:?}");
    // (the third half swing reaches the post, which cuts it short)
    assert!(a_swung.len() >= 2 && a_still.len() >= 2, "{a_swung:?} {a_still:?}");
    assert!(a_swung[1] > a_swung[0] * 1.1, "pumped amplitudes {a_swung:?}");
    for (s, u) in a_swung.iter().zip(&a_still).take(2) {
        assert!(s > u, "pumped {a_swung:?}, not pumped {a_still:?}");
    }
    // and the swing's energy (½v² − g·y, per unit mass) grows frame after
    // frame while it is pumped: on most frames, and by far over the run
    let energy = |w: &[Snapshot]| {
        let (vx, vy) = (w[1].b[0] - w[0].b[0], w[1].b[1] - w[0].b[1]);
        0.5 * (vx * vx + vy * vy) - G * w[1].b[1]
    };
    let e: Vec<f64> = swung[30..150].windows(2).map(energy).collect();
    let rising = e.windows(2).filter(|w| w[1] > w[0]).count();
    println!("energy rose on {rising} of {} pumped frames, {} → {}", e.len(), e[0], e.last().expect("frames"));
    assert!(rising * 10 >= e.len() * 7, "{rising} of {} frames", e.len());
    assert!(e.last().expect("frames") - e[0] > 10.0, "{} → {}", e[0], e.last().expect("frames"));
}

#[test]
fn a_released_player_flies_on_with_the_velocity_of_the_frame_before() {
    let script = the_levels_keys();
    let (p, states) = play(&script, 290);
    // released before frame 277's step: the velocity it keeps is the one
    // state 277 has (after frame 276), and frame 277 adds gravity alone
    let v = |s: usize| [states[s].b[0] - states[s - 1].b[0], states[s].b[1] - states[s - 1].b[1]];
    let before = v(277);
    let after = v(278);
    assert_eq!(after[0], before[0]);
    assert_eq!(after[1], before[1] + G);
    // it was swinging fast, along the tangent: nearly perpendicular to the line
    let s = &states[277];
    let d = [s.a[0] - s.b[0], s.a[1] - s.b[1]];
    let speed = before[0].hypot(before[1]);
    let cos = (before[0] * d[0] + before[1] * d[1]) / (speed * d[0].hypot(d[1]));
    println!("released at {speed} px/frame, cos with the line {cos}");
    assert!(speed > 6.0 && cos.abs() < 0.15, "speed {speed}, cos {cos}");
    // then a free parabola, bit for bit, until it meets the far wall
    for n in 279..=285 {
        let (u, w) = (v(n), v(n - 1));
        assert_eq!((u[0], u[1]), (w[0], w[1] + G), "frame {n}");
    }
    assert!(p.status().expect("a rope").limp);
    // it crossed the gap and stands on the right ledge
    let last = states.last().expect("states");
    assert!(last.b[0] > 248.0 && last.b[1] <= 130.0, "{:?}", last.b);
}

#[test]
fn the_line_wraps_round_the_post_and_comes_off_it() {
    let (p, states) = play(&the_levels_keys(), 200);
    let log = p.ropes()[0].wrap_log();
    let post = |c: [f64; 2]| (196.0..=204.0).contains(&c[0]) && (84.0..=92.0).contains(&c[1]);
    let wrap = log.iter().find(|e| e.kind == WrapKind::Wrapped && post(e.corner)).expect("wraps the post");
    let unwrap = log
        .iter()
        .find(|e| e.kind == WrapKind::Unwrapped && e.corner == wrap.corner && e.frame > wrap.frame)
        .expect("and comes off it");
    assert!(states[wrap.frame as usize + 1].points.len() == 1, "a point on the post while wrapped");
    assert!(states[unwrap.frame as usize + 1].points.is_empty(), "none after");
}

#[test]
fn a_pump_pushes_along_the_tangent_and_leaves_the_length() {
    // two sessions in lock-step to a swinging frame; one holds Right there
    let start = [hold(0, 1, THROW), hold(20, 2, UP)];
    for at in [40u32, 55, 70, 100] {
        let mut p = PlaySession::new(&level()).expect("builds");
        let mut q = PlaySession::new(&level()).expect("builds");
        for f in 0..at {
            let k = keys_at(&p, &start, f);
            p.step(&k).expect("steps");
            q.step(&k).expect("steps");
        }
        let before = p.snapshots()[0].clone();
        p.step(&Keys { right: true, ..NONE }).expect("steps");
        q.step(&NONE).expect("steps");
        let (sp, sq) = (&p.snapshots()[0], &q.snapshots()[0]);
        // the spring and gravity saw the same positions: the push is all
        // that parts them, and it points along the tangent of the line the
        // frame started with
        let push = [sp.b[0] - sq.b[0], sp.b[1] - sq.b[1]];
        let d = [before.a[0] - before.b[0], before.a[1] - before.b[1]];
        let size = push[0].hypot(push[1]);
        let cos = (push[0] * d[0] + push[1] * d[1]) / (size * d[0].hypot(d[1]));
        assert!((size - PUMP).abs() < 1e-4, "frame {at}: push {push:?}");
        // each component of the push is rounded to 16.16 (half an ulp)
        assert!(cos.abs() <= 1.5 / 65536.0 / size, "frame {at}: cos {cos}");
        assert!(push[0] > 0.0, "Right pushes right: {push:?}");
        // the line's length moves only by the second-order |a|²/(2|d|) and
        // the rounding: the pump adds speed, not stretch
        let dl = sp.measured - sq.measured;
        let tangent_move = [sq.b[0] - before.b[0], sq.b[1] - before.b[1]];
        let first_order = (push[0] * tangent_move[0] + push[1] * tangent_move[1]).abs() / d[0].hypot(d[1]);
        assert!(dl.abs() <= first_order + PUMP * PUMP / d[0].hypot(d[1]) + 1e-4, "frame {at}: {dl}");
    }
}

/// The session's recorded track, as a scene file, reproduces the session
/// bit for bit for the file's own `frames`: every state of every frame,
/// through the loader.
#[test]
fn the_recorded_track_replays_the_session_bit_for_bit() {
    let (p, states) = play(&the_levels_keys(), 360);
    let text = ron::ser::to_string_pretty(&p.replay(), ron::ser::PrettyConfig::default()).expect("writes");
    let scene = parse("replay.ron", &text).expect("the replay is a valid scene");
    // the file's own length: the session's
    assert_eq!(scene.frames, p.frame());
    let replayed = run::<umirope::Fx>(&scene, scene.frames).expect("runs");
    assert_eq!(replayed.len(), states.len());
    for (f, (r, s)) in replayed.iter().zip(&states).enumerate() {
        assert_eq!((r[0].a_bits, r[0].b_bits, r[0].length_bits), (s.a_bits, s.b_bits, s.length_bits), "state {f}");
    }
}

/// `play_gap.ron`'s `input` is the track these keys record: the asset is a
/// recorded session, and stays one.
#[test]
fn the_levels_track_is_the_recorded_session() {
    let (p, _) = play(&the_levels_keys(), 360);
    assert_eq!(p.replay().input, level().input);
}
