//! A wrap or an unwrap is continuous: the tension is normal to the
//! velocity, so the event may not kick the swing (the core's
//! `umirope::wrap::reseat`).
//!
//! - No gravity: a line circling a locked hook winds round a small post
//!   (wraps), then is turned back and unwinds (unwraps). With `Arc`, the
//!   speed `|pos − prev|` changes by at most [`SPEED_ULP`] on an event
//!   frame, the bound every ordinary frame keeps too; a `Rigid` line's
//!   event frame changes it no more than its ordinary frames do (their
//!   solve shortens the chord) and never speeds it up by more than
//!   [`SPEED_ULP`].
//! - Gravity: a pendulum swinging past a 2×2 px peg wraps it and unwraps
//!   it every swing. The energy changes across each event's window
//!   `[k − 1, k + 1]` by no more than across any window of that span with
//!   no event, in the same run.
//!
//! The speed is compared from a settled state: the core's `Arc` solve
//! holds a taut end a little outside the exact circle (about 0.003 px for
//! a 3 px/frame line of 35 px), the layer's exact step on an event frame
//! puts it on the circle, and the core's solve takes it back out over the
//! next few frames ([`SETTLE`]), which changes the speed by about
//! `s·e/r` (up to 55 ulp in `events_are_continuous_on_hand_picked_swings`;
//! so does a start on the exact circle). Frames within [`SETTLE`] of the
//! start, the turn or an event are left out of both the events and the
//! ordinary frames; that settling is the core's solve, not the event.
//!
//! Both sceneries (parry's `Scenery`, the core's `ArrayScenery`), which
//! must agree frame by frame.

mod common;

use proptest::prelude::*;
use umirope::{Config, End, Fx, FxRope, Lut, Magnitude, Side, Solve, Vec2};
use umirope_wrap::{Event, Scenery, Shape, WrapRope};

type Wr = WrapRope<Magnitude, Lut<256, 1>, 16>;

/// The most the speed may change in a frame, event or not, with no
/// gravity and the `Arc` solve (ulp of 16.16, 2⁻¹⁶ px/frame).
const SPEED_ULP: f64 = 2.0;

/// The frames after an event (and after the start) in which the core's solve
/// settles the end out to the radius its rounding holds it at.
const SETTLE: u32 = 8;

fn f(x: Fx) -> f64 {
    f64::from(x.to_bits()) / 65536.0
}

/// 16.16 from f64, rounded (test data only).
fn q(x: f64) -> Fx {
    Fx::from_bits((x * 65536.0).round() as i32)
}

/// `|pos − prev|` of end B, in ulp.
fn speed(r: &Wr) -> f64 {
    let v = r.rope().b().velocity();
    f64::from(v.x.to_bits()).hypot(f64::from(v.y.to_bits()))
}

fn is_event(e: &Event) -> bool {
    matches!(e, Event::Wrapped { .. } | Event::Unwrapped { .. })
}

/// One frame on both sceneries; whether it had a wrap or unwrap.
fn step(on_parry: &mut Wr, on_array: &mut Wr, parry: &Scenery, array: &umirope::wrap::ArrayScenery<'_>) -> bool {
    let mut events = 0;
    on_parry.step(parry, |e| events += usize::from(is_event(&e)));
    on_array.step(array, |_| {});
    assert_eq!(on_parry, on_array, "the same on both sceneries");
    events > 0
}

/// What [`circling`] measured: the speed change (ulp) of each frame.
struct Run {
    /// On frames with a wrap or an unwrap, at least [`SETTLE`] frames after
    /// the start, the turn and the last event.
    at_events: Vec<f64>,
    /// On the frames within [`SETTLE`] of the start, the turn or an event.
    settling: Vec<f64>,
    /// On every other frame.
    ordinary: Vec<f64>,
    wraps: u32,
    unwraps: u32,
}

/// The per-frame speed changes (ulp) of a line from a hook at the origin
/// circling at `v` px/frame from `(l, 0)` round a 2×2 px post at `post`,
/// wound for `wind` frames and then turned back for as many (its `prev`
/// mirrored about its segment: the same speed the other way): (event
/// frames, ordinary frames, wraps, unwraps).
fn circling(solve: Solve<Fx>, post: (i32, i32), l: i32, v: Fx, wind: u32) -> Option<Run> {
    let shapes = vec![Shape::rect(post.0, post.1, post.0 + 2, post.1 + 2)];
    let parry = Scenery::new(shapes.clone()).ok()?;
    let cfg = Config::rigid().with_solve(solve);
    // prev on the circle too, a chord v behind (to rounding): no start-up transient
    let (r, half) = (f64::from(l), (f(v) / (2.0 * f64::from(l))).asin());
    let prev = Vec2::new(q(r * (2.0 * half).cos()), q(-r * (2.0 * half).sin()));
    let b = End { pos: Vec2::from_ints(l, 0), prev, locked: false };
    let rope = FxRope::<16>::new(End::locked(Vec2::ZERO), b, Fx::from_int(l), cfg).ok()?;
    let start = WrapRope::try_new(rope).ok()?;
    common::with_array(&shapes, 4, |array| {
        let (mut p, mut a) = (start, start);
        let (mut at_events, mut ordinary, mut settling, mut wraps, mut unwraps) = (vec![], vec![], vec![], 0, 0);
        // frames since the start, the turn or the last event
        let mut quiet = 0;
        let mut last = speed(&p);
        for frame in 0..2 * wind {
            if frame == wind {
                for r in [&mut p, &mut a] {
                    let e = *r.rope().b();
                    let pivot = r.rope().points().back().unwrap_or(Vec2::ZERO);
                    r.set_end(Side::B, End { prev: mirror(e.prev, pivot, e.pos), ..e }).unwrap();
                }
                last = speed(&p);
                quiet = 0;
            }
            let before = p.rope().points().len();
            let event = step(&mut p, &mut a, &parry, array);
            let after = p.rope().points().len();
            wraps += u32::from(after > before);
            unwraps += u32::from(after < before);
            let s = speed(&p);
            // an event is measured from a settled state: not within SETTLE
            // frames of the start, the turn or another event
            let settled = quiet >= SETTLE;
            match (event, settled) {
                (true, true) => at_events.push(s - last),
                (false, true) => ordinary.push(s - last),
                _ => settling.push(s - last),
            }
            quiet = if event { 0 } else { quiet + 1 };
            last = s;
        }
        Run { at_events, ordinary, settling, wraps, unwraps }
    })
}

/// `x` mirrored about the line through `o` and `p`, rounded to 16.16.
fn mirror(x: Vec2<Fx>, o: Vec2<Fx>, p: Vec2<Fx>) -> Vec2<Fx> {
    let (ux, uy) = (f(p.x - o.x), f(p.y - o.y));
    let (dx, dy) = (f(x.x - o.x), f(x.y - o.y));
    let k = 2.0 * (dx * ux + dy * uy) / (ux * ux + uy * uy);
    Vec2::new(o.x + q(k * ux - dx), o.y + q(k * uy - dy))
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

/// A pendulum from a hook at the origin, `L = 100`, released at rest at
/// `x0` px left of the vertical, swinging past a 2×2 px peg at `peg` with
/// gravity `0.25` px/frame²: per event frame `k`, the energy change across
/// the window of frames `[k − 1, k + 1]` round it, and the largest change
/// across a window of that span with no event (px²/frame²). The energy is
/// `½|pos − prev|² − g·(pos + prev)/2`: the Verlet velocity's, with the
/// height of the chord's midpoint.
fn pendulum(solve: Solve<Fx>, peg: (i32, i32), x0: i32, frames: u32) -> Option<(Vec<f64>, f64, u32)> {
    let l = 100;
    let y0 = f64::from(l * l - x0 * x0).sqrt();
    let shapes = vec![Shape::rect(peg.0, peg.1, peg.0 + 2, peg.1 + 2)];
    let parry = Scenery::new(shapes.clone()).ok()?;
    let g = 0.25;
    let cfg = Config::rigid().with_solve(solve).with_gravity(Vec2::new(Fx::ZERO, Fx::from_bits(16384)));
    let b = End::free(Vec2::new(Fx::from_int(-x0), Fx::from_bits((y0 * 65536.0).round() as i32)));
    let rope = FxRope::<16>::new(End::locked(Vec2::ZERO), b, Fx::from_int(l), cfg).ok()?;
    let start = WrapRope::try_new(rope).ok()?;
    common::with_array(&shapes, 4, |array| {
        let (mut p, mut a) = (start, start);
        let mut es = vec![];
        let mut ev = vec![];
        let mut events = 0;
        for _ in 0..frames {
            let event = step(&mut p, &mut a, &parry, array);
            events += u32::from(event);
            ev.push(event);
            let e = p.rope().b();
            let (vx, vy) = (f(e.pos.x - e.prev.x), f(e.pos.y - e.prev.y));
            es.push(0.5 * (vx * vx + vy * vy) - g * 0.5 * (f(e.pos.y) + f(e.prev.y)));
        }
        let (mut at, mut ordinary) = (vec![], 0.0f64);
        for k in 1..es.len() - 1 {
            let d = es[k + 1] - es[k - 1];
            if ev[k] {
                at.push(d);
            } else if !ev[k + 1] {
                ordinary = ordinary.max(d.abs());
            }
        }
        (at, ordinary, events)
    })
}

/// The frames a circling line winds for: about a quarter turn and a half.
fn wind(l: i32, v: Fx) -> u32 {
    (2.4 * f64::from(l) / f(v)) as u32
}

/// Hand-picked swings (printed with `--nocapture`), held to the same bounds
/// as the properties below.
#[test]
fn events_are_continuous_on_hand_picked_swings() {
    for solve in [Solve::Arc, Solve::Rigid] {
        for (post, l, v) in [((4, 4), 60, 2.0), ((3, 1), 40, 3.0), ((6, 3), 30, 2.5)] {
            let v = q(v);
            let r = circling(solve, post, l, v, wind(l, v)).unwrap();
            println!(
                "{solve:?}, no gravity, post at {post:?}, L = {l}, v = {:.2}: {} wraps, {} unwraps; speed change \
                 at the events {:?} ulp, at most {:.2} ulp on an ordinary frame, {:.2} settling",
                f(v),
                r.wraps,
                r.unwraps,
                r.at_events.iter().map(|x| format!("{x:+.2}")).collect::<Vec<_>>(),
                max_abs(&r.ordinary),
                max_abs(&r.settling)
            );
            assert!(r.wraps > 0 && r.unwraps > 0);
            check_speed(solve, &r.at_events, &r.ordinary);
        }
        for (peg, x0) in [((10, 40), 60), ((-5, 50), 70)] {
            let (at, ord, n) = pendulum(solve, peg, x0, 600).unwrap();
            println!(
                "{solve:?}, g = 0.25, peg at {peg:?}, from {x0} px left: {n} event frames; energy change across \
                 them {:?}, at most {ord:.2e} across an ordinary window (px²/frame²)",
                at.iter().map(|x| format!("{x:+.1e}")).collect::<Vec<_>>()
            );
            assert!(n > 1);
            assert!(max_abs(&at) <= ord, "event {:.3e} vs ordinary {ord:.3e}", max_abs(&at));
        }
    }
}

/// `Arc`: every frame's speed change within [`SPEED_ULP`]; `Rigid` (whose
/// ordinary frames shorten the chord): an event frame's within the largest
/// ordinary frame's change, and it gains no more than [`SPEED_ULP`].
fn check_speed(solve: Solve<Fx>, at_events: &[f64], ordinary: &[f64]) {
    let (e, o) = (max_abs(at_events), max_abs(ordinary));
    match solve {
        Solve::Arc => {
            assert!(o <= SPEED_ULP, "an ordinary frame changed the speed by {o:.2} ulp");
            assert!(e <= SPEED_ULP, "an event changed the speed by {e:.2} ulp ({at_events:?})");
        }
        _ => {
            assert!(e <= o + SPEED_ULP, "an event changed the speed by {e:.2} ulp, ordinary frames {o:.2}");
            assert!(at_events.iter().all(|&d| d <= SPEED_ULP), "an event sped the line up: {at_events:?}");
        }
    }
}

fn solves() -> impl Strategy<Value = Solve<Fx>> {
    prop_oneof![Just(Solve::Arc), Just(Solve::Rigid)]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    /// No gravity: a line round a post near its hook, wound and unwound.
    #[test]
    fn with_no_gravity_the_speed_is_continuous_at_wraps_and_unwraps(
        solve in solves(),
        post in (2i32..8, 1i32..6),
        l in 24i32..64,
        v in 65536i32..196608,
    ) {
        let v = Fx::from_bits(v);
        let run = circling(solve, post, l, v, wind(l, v));
        prop_assume!(run.is_some());
        let r = run.unwrap();
        prop_assume!(r.wraps > 0 && r.unwraps > 0);
        check_speed(solve, &r.at_events, &r.ordinary);
    }

    /// Gravity: a pendulum past a peg, which it wraps and unwraps.
    #[test]
    fn with_gravity_an_event_moves_the_energy_no_more_than_an_ordinary_frame(
        solve in solves(),
        peg in (-15i32..15, 30i32..60),
        x0 in 40i32..75,
    ) {
        let run = pendulum(solve, peg, x0, 600);
        prop_assume!(run.is_some());
        let (at, ord, n) = run.unwrap();
        prop_assume!(n > 1);
        prop_assert!(max_abs(&at) <= ord, "event {:.3e} vs ordinary {:.3e}: {:?}", max_abs(&at), ord, at);
    }
}
