//! Test 2 of the issue: going out along a path and back along the same
//! path leaves the deque as it was; wraps and unwraps pair up, and no
//! corner chatters while the end moves steadily one way.

mod common;

use common::scenes::{self, Drive};
use proptest::prelude::*;
use umirope::{Config, End, FxRope, Side, Vec2, fx};
use umirope_wrap::{Event, Scenery, SceneryQuery, Shape, WrapRope};

#[test]
fn winding_four_and_a_half_times_round_a_post_and_back() {
    let scene = scenes::post_winding(4);
    let scenery = scene.scenery().unwrap();
    let drive = scene.drive.clone().unwrap();
    let out = drive.frames() / 2;
    let (mut wrapped, mut unwrapped, mut most) = (Vec::new(), Vec::new(), 0);
    scene
        .run::<32>(|f| {
            common::check(&scenery, f.rope).unwrap();
            most = most.max(f.rope.rope().points().len());
            for e in f.events {
                match *e {
                    Event::Wrapped { corner, .. } => {
                        assert!(f.index <= out, "a wrap on the way back, frame {}", f.index);
                        wrapped.push(corner);
                    }
                    Event::Unwrapped { corner, .. } => {
                        assert!(f.index > out, "an unwrap on the way out, frame {}", f.index);
                        unwrapped.push(corner);
                    }
                    e => panic!("{e:?}"),
                }
            }
        })
        .unwrap();
    assert_eq!(most, 18, "4½ laps round a box: 18 wraps");
    unwrapped.reverse();
    assert_eq!(wrapped, unwrapped, "unwraps are the wraps in reverse");
}

/// End B carried along `path` and back, three frames a leg.
fn drive(path: &[(i32, i32)]) -> Drive {
    let waypoints: Vec<_> = path.iter().map(|&(x, y)| Vec2::from_ints(x, y)).collect();
    Drive { side: Side::B, waypoints, frames_per_leg: 3, and_back: true }
}

/// Carries end B along `path` and back (see [`drive`]), and returns
/// the wrap deque after each frame.
fn there_and_back(scenery: &Scenery, hook: (i32, i32), path: &[(i32, i32)]) -> Vec<Vec<umirope_wrap::Wrap>> {
    there_and_back_on(scenery, scenery, hook, path)
}

/// [`there_and_back`] over any scenery (`checks`: the parry scenery of the
/// same shapes, for the bookkeeping checks).
fn there_and_back_on(
    scenery: &impl SceneryQuery,
    checks: &Scenery,
    hook: (i32, i32),
    path: &[(i32, i32)],
) -> Vec<Vec<umirope_wrap::Wrap>> {
    let drive = drive(path);
    let rope = FxRope::<64>::new(
        End::locked(Vec2::from_ints(hook.0, hook.1)),
        End::locked(drive.position(0)),
        fx!(10000),
        Config::default(),
    )
    .unwrap();
    let mut rope = WrapRope::new(rope);
    let mut states = vec![rope.wraps().iter().collect()];
    for f in 1..=drive.frames() {
        rope.set_end(Side::B, End::locked(drive.position(f))).unwrap();
        rope.step(scenery, |e| assert!(!matches!(e, Event::Refused { .. } | Event::Budget { .. }), "{e:?}"));
        // the carried end is not stopped by the boxes: only the bookkeeping holds
        common::check_state(checks, &rope).unwrap();
        states.push(rope.wraps().iter().collect());
    }
    states
}

proptest! {
    #![proptest_config(ProptestConfig { max_global_rejects: 1_000_000, ..ProptestConfig::default() })]

    /// Random boxes and a random path: the deque at each position on the
    /// way back is the deque at the same position on the way out.
    ///
    /// The carried end must go round the boxes: every frame's motion (the
    /// 16.16 positions the drive rounds to, not the whole-px waypoints) is
    /// checked exactly. Paths exactly through a corner, or along an edge,
    /// are kept: those are the hard cases. (A path rounded an ulp through a
    /// box's corner sweeps the rope across the box without meeting a corner
    /// that holds it, and back across it catching the far side: that was
    /// the case in the regressions file, `boxes = [(5, 1, 5, 2)]`,
    /// `path = [(202, 32), (300, 228)]`, an invalid input the old
    /// tolerance-based precondition let through.)
    #[test]
    fn the_way_back_retraces_the_way_out(
        boxes in proptest::collection::vec((0i32..8, 0i32..8, 2i32..24, 2i32..24), 1..6),
        path in proptest::collection::vec((-40i32..360, -40i32..360), 2..7),
    ) {
        // boxes on a 40 px grid, so they never overlap
        let cells: std::collections::BTreeMap<_, _> = boxes.iter().map(|&(i, j, w, h)| ((i, j), (w, h))).collect();
        let shapes: Vec<Shape> = cells
            .iter()
            .map(|(&(i, j), &(w, h))| Shape::rect(i * 40 + 2, j * 40 + 2, i * 40 + 2 + w.min(36), j * 40 + 2 + h.min(36)))
            .collect();
        let scenery = Scenery::new(shapes);
        prop_assume!(scenery.is_ok(), "a scenery parry accepts");
        let Ok(scenery) = scenery else { return Ok(()) };
        let hook = (-60, -60);
        let drive = drive(&path);
        let at: Vec<_> = (0..=drive.frames()).map(|f| drive.position(f)).collect();
        prop_assume!(at.windows(2).all(|w| !scenery.intersects_segment_exact(w[0], w[1])));
        prop_assume!(!scenery.intersects_segment_exact(umirope::Vec2::from_ints(hook.0, hook.1), at[0]));
        let states = there_and_back(&scenery, hook, &path);
        let n = states.len() - 1;
        for k in 0..=n / 2 {
            prop_assert_eq!(&states[k], &states[n - k], "frame {} vs {}", k, n - k);
        }
        // the core's array scenery (boxes only: the same corner ids) retraces the same states
        let on_array = common::with_array(scenery.shapes(), 4, |array| there_and_back_on(array, &scenery, hook, &path));
        prop_assert_eq!(on_array.as_ref(), Some(&states));
    }
}

#[test]
fn no_chattering_on_a_straight_pass() {
    // the end passes a row of posts in a straight line: each corner is
    // wrapped at most once and unwrapped at most once, in that order
    let shapes = (0..5).map(|i| Shape::rect(40 + i * 30, 100, 50 + i * 30, 110)).collect();
    let scenery = Scenery::new(shapes).unwrap();
    let path: Vec<_> = (0..=100).map(|i| (i * 3, 160)).collect();
    let states = there_and_back(&scenery, (100, 0), &path);
    let out = &states[..=states.len() / 2];
    // count changes of membership per corner on the way out
    let mut flips = std::collections::BTreeMap::new();
    for w in out.windows(2) {
        for c in 0..20u32 {
            let had = w[0].iter().any(|x| x.corner.0 == c);
            let has = w[1].iter().any(|x| x.corner.0 == c);
            if had != has {
                *flips.entry(c).or_insert(0) += 1;
            }
        }
    }
    assert!(!flips.is_empty());
    assert!(flips.values().all(|&n| n <= 2), "{flips:?}");
}
