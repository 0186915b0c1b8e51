//! Test 3 of the issue: the hard cases, by name.

mod common;

use umirope::{Config, End, Error, FxRope, Side, Vec2, fx};
use umirope_wrap::{CornerId, EndCollision, Event, Scenery, Shape, WrapRope};

type Rope<const CAP: usize> = WrapRope<umirope::Magnitude, umirope::Lut<256, 1>, CAP>;

fn p(x: i32, y: i32) -> Vec2<umirope::Fx> {
    Vec2::from_ints(x, y)
}

/// A slack rope from a hook at `a` to a hand at `b`, both locked.
fn hand_rope<const CAP: usize>(a: (i32, i32), b: (i32, i32)) -> Rope<CAP> {
    let rope = FxRope::<CAP>::new(End::locked(p(a.0, a.1)), End::locked(p(b.0, b.1)), fx!(10000), Config::default());
    WrapRope::new(rope.unwrap())
}

/// Moves end `side` to `to` and runs one frame; returns its events.
fn move_to<const CAP: usize>(r: &mut Rope<CAP>, scenery: &Scenery, side: Side, to: (i32, i32)) -> Vec<Event> {
    r.set_end(side, End::locked(p(to.0, to.1))).unwrap();
    let mut ev = Vec::new();
    r.step(scenery, |e| ev.push(e));
    common::check(scenery, r).unwrap();
    ev
}

fn points<const CAP: usize>(r: &Rope<CAP>) -> Vec<Vec2<umirope::Fx>> {
    r.rope().points().iter().collect()
}

#[test]
fn grazing_exactly_through_a_corner() {
    // the hand's path runs exactly over the box's corner (100, 100), the box
    // on the far side of the path: the rope only touches it, nothing wraps
    let scenery = Scenery::new(vec![Shape::rect(100, 100, 140, 140)]).unwrap();
    let mut r = hand_rope::<8>((0, 0), (90, 110));
    move_to(&mut r, &scenery, Side::B, (110, 90));
    assert!(points(&r).is_empty());
    // then down the box's right side: the top-right corner holds it
    move_to(&mut r, &scenery, Side::B, (150, 90));
    move_to(&mut r, &scenery, Side::B, (150, 150));
    assert_eq!(points(&r), [p(140, 100)]);
    // and back the same way
    move_to(&mut r, &scenery, Side::B, (150, 90));
    move_to(&mut r, &scenery, Side::B, (110, 90));
    move_to(&mut r, &scenery, Side::B, (90, 110));
    assert!(points(&r).is_empty());
}

#[test]
fn rope_exactly_straight_through_a_corner_does_not_wrap_until_it_passes() {
    // the box touches the line y = x only at its corner (100, 100)
    let scenery = Scenery::new(vec![Shape::rect(100, 60, 140, 100)]).unwrap();
    let mut r = hand_rope::<8>((0, 0), (150, 190));
    move_to(&mut r, &scenery, Side::B, (200, 200));
    assert!(points(&r).is_empty(), "final-ray corners do not wrap: no zero-turn point");
    // one px across the line, and it wraps
    move_to(&mut r, &scenery, Side::B, (201, 200));
    assert_eq!(points(&r), [p(100, 100)]);
    // exactly straight again: unwrapped
    move_to(&mut r, &scenery, Side::B, (200, 200));
    assert!(points(&r).is_empty());
}

#[test]
fn two_corners_collinear_with_the_pivot() {
    // two thin walls hanging from y = 0 whose tips (100, 50) and (200, 100)
    // lie on one ray from the hook at (0, 0)
    let walls = vec![Shape::polyline(&[(100, 0), (100, 50)], false), Shape::polyline(&[(200, 0), (200, 100)], false)];
    let scenery = Scenery::new(walls).unwrap();
    let mut r = hand_rope::<8>((0, 0), (300, 300));
    move_to(&mut r, &scenery, Side::B, (400, 100));
    // the farther tip holds; the rope passes the nearer one touching it
    assert_eq!(points(&r), [p(200, 100)]);
    move_to(&mut r, &scenery, Side::B, (300, 300));
    assert!(points(&r).is_empty());
}

#[test]
fn one_frame_sweeping_across_several_corners() {
    // an octagon right of the hook; the hand flies from below it to above it in one frame
    let oct =
        Shape::convex(&[(130, 50), (170, 50), (200, 80), (200, 120), (170, 150), (130, 150), (100, 120), (100, 80)]);
    let scenery = Scenery::new(vec![oct]).unwrap();
    let mut r = hand_rope::<16>((0, 100), (300, 300));
    let ev = move_to(&mut r, &scenery, Side::B, (300, -60));
    assert_eq!(points(&r), [p(130, 150), p(170, 150), p(200, 120)], "{ev:?}");
    // and straight back in one frame
    move_to(&mut r, &scenery, Side::B, (300, 300));
    assert!(points(&r).is_empty());
}

#[test]
fn both_ends_on_the_same_corner() {
    let scenery = Scenery::new(vec![Shape::rect(100, 100, 120, 120)]).unwrap();
    let mut r = hand_rope::<8>((60, 60), (160, 80));
    // A swings down: its segment (pivot B) catches the top-left corner
    move_to(&mut r, &scenery, Side::A, (60, 140));
    assert_eq!(points(&r), [p(100, 100)], "A → corner → B: both ends pivot on it");
    // both move in one frame: A straightens past it, B swings down and catches it again
    r.set_end(Side::A, End::locked(p(40, 110))).unwrap();
    r.set_end(Side::B, End::locked(p(150, 150))).unwrap();
    let mut ev = Vec::new();
    r.step(&scenery, |e| ev.push(e));
    common::check(&scenery, &r).unwrap();
    let c = scenery.corners().iter().position(|c| c.pos == p(100, 100)).unwrap();
    let c = CornerId(u32::try_from(c).unwrap());
    assert_eq!(ev.first(), Some(&Event::Unwrapped { side: Side::A, corner: c }), "{ev:?}");
    assert_eq!(points(&r), [p(100, 100), p(120, 100)], "{ev:?}");
}

#[test]
fn an_end_moving_more_than_a_segment_length_in_one_frame() {
    let scenery = Scenery::new(vec![Shape::rect(100, 100, 120, 120)]).unwrap();
    let mut r = hand_rope::<8>((0, 0), (130, 90));
    move_to(&mut r, &scenery, Side::B, (130, 130));
    assert_eq!(points(&r), [p(120, 100)]);
    // from 14 px past the pivot to 300 px away on the far side, through the pivot's line
    move_to(&mut r, &scenery, Side::B, (-200, 300));
    move_to(&mut r, &scenery, Side::B, (500, -100));
    move_to(&mut r, &scenery, Side::B, (120, 100)); // onto the corner itself
    move_to(&mut r, &scenery, Side::B, (130, 90));
}

#[test]
fn a_wall_thinner_than_one_frame_of_motion() {
    // a zero-thickness wall and a 1 px box; the lure moves 40 px a frame at them
    let scenery =
        Scenery::new(vec![Shape::polyline(&[(100, 0), (100, 200)], false), Shape::rect(150, 0, 151, 200)]).unwrap();
    for mode in [EndCollision::Stop, EndCollision::Slide] {
        let rope = FxRope::<8>::new(
            End::locked(p(60, 100)),
            End::free(p(80, 120)).with_velocity(Vec2::new(fx!(40), fx!(3))),
            fx!(300),
            Config::rigid(),
        )
        .unwrap();
        let mut r = WrapRope::new(rope).with_end_collision(Some(mode));
        for _ in 0..20 {
            r.step(&scenery, |_| {});
            common::check(&scenery, &r).unwrap();
            assert!(r.rope().b().pos.x < fx!(100), "{mode:?}: {:?}", r.rope().b().pos);
        }
    }
}

#[test]
fn a_corner_exactly_at_the_end_position() {
    let scenery = Scenery::new(vec![Shape::rect(100, 100, 120, 120)]).unwrap();
    let mut r = hand_rope::<8>((0, 0), (110, 60));
    // the hand lands exactly on the corner: no point (it would make a zero-length segment)
    move_to(&mut r, &scenery, Side::B, (120, 100));
    assert!(points(&r).is_empty());
    // and leaves it down the box's side: now it wraps, with a segment of non-zero length
    move_to(&mut r, &scenery, Side::B, (125, 115));
    assert_eq!(points(&r), [p(120, 100)]);
    // back onto the corner: the end on its pivot unwraps it, so the state
    // there is the one it had on the way out
    move_to(&mut r, &scenery, Side::B, (120, 100));
    assert!(points(&r).is_empty());
    move_to(&mut r, &scenery, Side::B, (110, 60));
    assert!(points(&r).is_empty());
}

#[test]
fn the_solve_pulling_an_end_onto_its_pivot() {
    // a free end with no length to spare is put exactly on the corner it wraps
    let scenery = Scenery::new(vec![Shape::rect(100, 100, 120, 120)]).unwrap();
    let rope = FxRope::<8>::new(End::locked(p(0, 0)), End::free(p(90, 130)), fx!(141.42), Config::rigid()).unwrap();
    let mut r = WrapRope::new(rope);
    r.set_end(Side::B, End::free(p(130, 90)).with_velocity(Vec2::new(fx!(40), fx!(-40)))).unwrap();
    for _ in 0..10 {
        r.step(&scenery, |_| {});
        common::check(&scenery, &r).unwrap();
    }
}

#[test]
fn a_full_deque_is_an_event_and_the_rope_stays_consistent() {
    // three wraps wanted, room for two
    let scenery = Scenery::new(vec![Shape::rect(90, 90, 110, 110)]).unwrap();
    let mut r = hand_rope::<2>((0, 100), (100, 160));
    let mut refused = Vec::new();
    for to in [(160, 160), (160, 40), (40, 40)] {
        // a refused corner may be crossed (Event::Refused): only the bookkeeping holds
        r.set_end(Side::B, End::locked(p(to.0, to.1))).unwrap();
        r.step(&scenery, |e| {
            if let Event::Refused { error, corner, .. } = e {
                refused.push((error, corner));
            }
        });
        common::check_state(&scenery, &r).unwrap();
    }
    assert_eq!(r.rope().points().len(), 2);
    assert!(!refused.is_empty());
    assert!(refused.iter().all(|&(e, c)| e == Error::Full { capacity: 2 } && c != CornerId::NONE));
    // going back undoes the two it holds
    for to in [(160, 40), (160, 160), (100, 160)] {
        move_to(&mut r, &scenery, Side::B, to);
    }
    assert!(r.rope().points().is_empty());
}

#[test]
fn a_concave_corner_never_holds_the_rope() {
    // inside an L-shaped room: the inner corner (100, 100) is concave from inside
    let room = Shape::polyline(&[(0, 0), (100, 0), (100, 100), (200, 100), (200, 200), (0, 200)], true);
    let scenery = Scenery::new(vec![room]).unwrap();
    let held: Vec<_> = scenery.corners().iter().map(|c| c.pos).collect();
    assert!(held.contains(&p(100, 100)));
    let mut r = hand_rope::<8>((50, 50), (50, 150));
    move_to(&mut r, &scenery, Side::B, (150, 150));
    // the rope from (50, 50) to (150, 150) runs exactly through (100, 100): a touch, no wrap
    assert!(points(&r).is_empty());
    move_to(&mut r, &scenery, Side::B, (190, 150));
    // now it bends round the convex side of (100, 100) as seen from inside: the corner holds it
    assert_eq!(points(&r), [p(100, 100)]);
}

#[test]
fn golden_hash_of_the_post_winding() {
    use std::hash::{Hash, Hasher};
    use umirope_harness::hash::Fnv;
    let scene = common::scenes::post_winding(4);
    let mut h = Fnv::new();
    scene
        .run::<32>(|f| {
            f.rope.hash(&mut h);
            f.events.hash(&mut h);
        })
        .unwrap();
    // pins bit-exact wrapping: change only with a reason
    let got = h.finish();
    println!("golden hash {got:#x}");
    assert_eq!(got, GOLDEN);
}

// re-pinned after core commit 546f0df (a push or pop carries the spring's last
// length along: it is in the rope's state); the events and positions are unchanged
const GOLDEN: u64 = 0x0636_ca60_fcc2_86d7;

#[test]
fn regression_an_end_landing_on_its_pivot_unwraps_it() {
    // found by the_way_back_retraces_the_way_out: box (122, 42)–(135, 62),
    // the hand carried from (79, 90) through the corner (135, 62) to
    // (163, 48) and back, three frames a leg, landing exactly on the corner
    let scenery = Scenery::new(vec![Shape::rect(122, 42, 135, 62)]).unwrap();
    let mut r = hand_rope::<8>((-60, -60), (79, 90));
    let mut out = Vec::new();
    for to in [(107, 76), (135, 62), (163, 48)] {
        move_to(&mut r, &scenery, Side::B, to);
        out.push(points(&r));
    }
    // on the way out the end lands on (135, 62): the rope runs along the
    // box's underside from (122, 62), no point at the end's own position
    assert_eq!(out[1], [p(122, 62)]);
    assert_eq!(out[2], [p(122, 62), p(135, 62)]);
    // back onto the corner: its pivot is unwrapped, as it was on the way out
    move_to(&mut r, &scenery, Side::B, (135, 62));
    assert_eq!(points(&r), out[1]);
    move_to(&mut r, &scenery, Side::B, (107, 76));
    move_to(&mut r, &scenery, Side::B, (79, 90));
    assert!(points(&r).is_empty());
}
