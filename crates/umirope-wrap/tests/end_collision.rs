//! End collision: the core's exact `Stop`, `Slide` and `Stick`, the one
//! rule of both sceneries (the core's array scenery and the parry
//! [`Scenery`]), the slide itself measured, the excess a rigid rope keeps
//! with it on, and the array scenery's validation and broad phase.

mod common;

use proptest::prelude::*;
use proptest::test_runner::TestCaseError;
use umirope::wrap::{ArrayScenery, ArraySceneryError, Buffers, Corner, Rect, Shapes, substeps_refused};
use umirope::{Config, End, Fx, FxRope, Side, Solve, Vec2, fx};
use umirope_wrap::{EndCollision, Event, Scenery, SceneryQuery, Shape, WrapRope};

type Rope = WrapRope<umirope::Magnitude, umirope::Lut<256, 1>, 8>;

fn f(x: Fx) -> f64 {
    f64::from(x.to_bits()) / 65536.0
}

fn p(x: i32, y: i32) -> Vec2<Fx> {
    Vec2::from_ints(x, y)
}

/// A slack rope (length 1000 px, so the solve never acts) from a hook at
/// `hook` to a free lure at `at` moving at `vel`, under `g` px/frame² down.
fn lure(hook: Vec2<Fx>, at: Vec2<Fx>, vel: Vec2<Fx>, g: Fx, mode: EndCollision) -> Rope {
    let cfg = Config::rigid().with_gravity(Vec2::new(Fx::ZERO, g));
    let rope = FxRope::<8>::new(End::locked(hook), End::free(at).with_velocity(vel), fx!(1000), cfg).unwrap();
    WrapRope::try_new(rope).unwrap().with_end_collision(Some(mode))
}

fn run(rope: &mut Rope, scenery: &impl SceneryQuery, frames: u32) -> Vec<Event> {
    let mut ev = Vec::new();
    for _ in 0..frames {
        rope.step(scenery, |e| ev.push(e));
    }
    ev
}

/// Free fall from rest, `n` frames of Verlet at `g`: `y₀ + g·n(n+1)/2`.
fn fallen(g: Fx, n: i32) -> Fx {
    Fx::from_bits(g.to_bits() * n * (n + 1) / 2)
}

#[test]
fn slide_on_a_whole_pixel_wall_slides_at_free_fall_speed() {
    // the lure is thrown right at a wall whose face is x = 100, whole px:
    // it lands exactly on the face and must slide down it as in free fall
    let wall = [Shape::rect(100, -200, 140, 400)];
    let g = fx!(0.25);
    for start_x in [96, 100] {
        common::with_array(&wall, 4, |array| {
            let mut r = lure(p(-300, -100), p(start_x, 0), Vec2::new(fx!(2), Fx::ZERO), g, EndCollision::Slide);
            let n = 40;
            run(&mut r, array, 40);
            let b = r.rope().b();
            assert_eq!(b.pos.x, fx!(100), "on the face");
            // the horizontal motion is stopped, the vertical one untouched: exact on an axis-aligned face
            assert_eq!(b.pos.y, fallen(g, n), "slid down at free-fall speed from x = {start_x}");
            assert_eq!(b.velocity(), Vec2::new(Fx::ZERO, Fx::from_bits(g.to_bits() * n)));
        })
        .unwrap();
    }
}

#[test]
fn slide_on_an_off_grid_slope_slides_at_g_sin_theta() {
    // a 3:4 slope (sin θ = 3/5 along the face) with off-grid vertices, the
    // lure resting on it: it accelerates along the face at g·sin θ
    let o = Vec2::new(Fx::from_bits((50 << 16) + 12345), Fx::from_bits((100 << 16) + 777));
    let d = Vec2::new(fx!(400), fx!(300));
    let slope = [Shape::Convex(vec![o, o + d, Vec2::new(o.x, o.y + d.y)])];
    let g = fx!(0.25);
    let scenery = Scenery::new(slope.to_vec()).unwrap();
    // start just above the face, a tenth of the way down
    let at = Vec2::new(o.x + fx!(40), o.y + fx!(30) - fx!(0.5));
    common::with_array(&slope, 4, |array| {
        let mut r = lure(p(-300, -300), at, Vec2::ZERO, g, EndCollision::Slide);
        let mut exact = lure(p(-300, -300), at, Vec2::ZERO, g, EndCollision::Slide);
        let n = 60;
        for _ in 0..n {
            r.step(array, |_| {});
            exact.step(&scenery, |_| {});
            assert_eq!(r, exact, "the same on both sceneries");
            assert!(!scenery.contains_point(r.rope().b().pos) || !scenery.strictly_contains(r.rope().b().pos));
        }
        let v = r.rope().b().velocity();
        // speed along the face after n frames: about n·g·sin θ (the first
        // frame falls the half pixel onto it)
        let speed = f(v.x).hypot(f(v.y)) / (f64::from(n) * f(g) * 0.6);
        assert!((speed - 1.0).abs() < 0.03, "speed ratio {speed}, v = {v:?}");
        // and its direction is the face's
        let k = f(v.x) * 3.0 - f(v.y) * 4.0;
        assert!(k.abs() < 1e-3 * f(v.x), "not along the face: {v:?}");
        let b = r.rope().b().pos;
        assert!(!scenery.strictly_contains(b), "inside the slope: {b:?}");
    })
    .unwrap();
}

#[test]
fn stop_stops_dead_on_a_whole_pixel_wall() {
    let wall = [Shape::rect(100, -200, 140, 400)];
    common::with_array(&wall, 4, |array| {
        let mut r = lure(p(-300, -100), p(96, 0), Vec2::new(fx!(2), Fx::ZERO), fx!(0.25), EndCollision::Stop);
        run(&mut r, array, 3);
        // it reaches the face on frame 2 and stops there, all velocity lost
        let b = *r.rope().b();
        assert_eq!(b.pos.x, fx!(100));
        assert_eq!(b.velocity().x, Fx::ZERO);
        // then it falls along the face from rest (gravity does not press it in)
        run(&mut r, array, 10);
        assert_eq!(r.rope().b().pos, Vec2::new(fx!(100), b.pos.y + fallen(fx!(0.25), 10)));
    })
    .unwrap();
}

#[test]
fn stick_hooks_a_thrown_lure_onto_a_ceiling_and_the_thrower_swings_on_it() {
    // a ceiling slab; the thrower (end A) holds the line, the lure (end
    // B) is thrown up and right on a slack line
    let ceiling = [Shape::rect(0, 0, 400, 20)];
    let g = fx!(0.25);
    common::with_array(&ceiling, 4, |array| {
        let cfg = Config::rigid().with_gravity(Vec2::new(Fx::ZERO, g));
        let thrower = End::locked(p(100, 150));
        let thrown = End::free(p(100, 148)).with_velocity(Vec2::new(fx!(1.5), fx!(-9)));
        let rope = FxRope::<8>::new(thrower, thrown, fx!(180), cfg).unwrap();
        let mut r = WrapRope::try_new(rope).unwrap().with_end_collision(Some(EndCollision::Stick));
        let mut hooked = None;
        let mut frame = 0;
        while hooked.is_none() && frame < 100 {
            frame += 1;
            r.step(array, |e| {
                if let Event::Hooked { side, at } = e {
                    hooked = Some((side, at));
                }
            });
        }
        let (side, at) = hooked.expect("the lure hooked on");
        assert_eq!(side, Side::B);
        assert_eq!(at.y, fx!(20), "on the ceiling's underside: {at:?}");
        assert!(r.rope().b().locked);
        assert_eq!(r.rope().b().pos, at);
        // the thrower lets go of the ground and swings on the line: it stays
        // within reach of the hook, and the hook never moves
        r.rope_mut().set_locked(Side::A, false);
        for _ in 0..600 {
            r.step(array, |e| assert!(!matches!(e, Event::Hooked { .. }), "hooks once"));
            assert_eq!(r.rope().b().pos, at);
            assert!(r.rope().excess() <= fx!(0.01));
        }
        let a = r.rope().a().pos;
        assert!(a.y > fx!(100), "hangs below the hook: {a:?}");
        assert!(a.x != fx!(100), "and swings: {a:?}");
    })
    .unwrap();
}

#[test]
fn regression_the_solve_pulls_a_resting_end_across_a_wall() {
    // found by the invariant's long run (swing 1055): a bouncy rope's end,
    // stopped by the exact rule 0.07 ulp short of a wall (the farthest
    // clear point of its path), was pulled across the wall's line by the
    // rounding of the solve's step toward the hook, and its segment then
    // crossed the wall. The state of the frame before, rebuilt
    let wall = [Shape::polyline(&[(66, 72), (45, 150), (68, 68)], false)];
    let scenery = Scenery::new(wall.to_vec()).unwrap();
    let hook = p(81, 4);
    let pos = Vec2::new(Fx::from_bits(0x3f_f9bb), Fx::from_bits(0x4f_8500));
    let prev = Vec2::new(Fx::from_bits(0x3f_f9ba), Fx::from_bits(0x4f_8503));
    let cfg = Config::rigid().with_gravity(Vec2::new(fx!(0), fx!(0.25))).with_solve(Solve::Fraction(fx!(0.2)));
    let len = common::scenes::distance(hook, p(13, 41));
    let rope = FxRope::<8>::new(End::locked(hook), End { pos, prev, locked: false }, len, cfg).unwrap();
    // the wall's line through (66, 72) and (45, 150): the hook's side is positive
    let side = |q: Vec2<Fx>| umirope_wrap::orient::cross_sign(p(45, 150) - p(66, 72), q - p(66, 72));
    assert_eq!((side(hook), side(pos)), (1, 1));
    common::with_array(&wall, 4, |array| {
        for mode in [EndCollision::Stop, EndCollision::Slide] {
            let mut on_array = WrapRope::try_new(rope).unwrap().with_end_collision(Some(mode));
            let mut on_parry = on_array;
            for _ in 0..20 {
                on_array.step(array, |_| {});
                on_parry.step(&scenery, |_| {});
                assert_eq!(on_array, on_parry);
                let b = on_array.rope().b().pos;
                assert_eq!(side(b), 1, "{mode:?}: the end went onto or across the wall: {b:?}");
                assert!(!scenery.intersects_segment_exact(hook, b), "{mode:?}: the segment crosses the wall");
            }
        }
    })
    .unwrap();
}

#[test]
fn the_parry_slide_on_a_whole_pixel_wall() {
    // the parry scenery answers with the core's exact rule: it slides from
    // a whole-pixel face at free-fall speed, bit for bit as the array does
    let wall = [Shape::rect(100, -200, 140, 400)];
    let scenery = Scenery::new(wall.to_vec()).unwrap();
    let g = fx!(0.25);
    let start = lure(p(-300, -100), p(96, 0), Vec2::new(fx!(2), Fx::ZERO), g, EndCollision::Slide);
    let mut r = start;
    run(&mut r, &scenery, 40);
    assert_eq!(r.rope().b().pos, Vec2::new(fx!(100), fallen(g, 40)), "on the face, in free fall");
    common::with_array(&wall, 4, |array| {
        let mut on_array = start;
        run(&mut on_array, array, 40);
        assert_eq!(on_array, r);
    })
    .unwrap();
}

#[test]
fn substeps_and_wrapping_are_refused() {
    let cfg = Config::rigid().with_substeps_log2(2);
    let rope = FxRope::<8>::new(End::locked(p(0, 0)), End::free(p(10, 10)), fx!(20), cfg).unwrap();
    assert_eq!(WrapRope::try_new(rope).err(), Some(substeps_refused()));
    // given anyway (or set later through rope_mut), the frame does not run, visibly
    let mut r = WrapRope::new(rope);
    let scenery = Scenery::new(vec![Shape::rect(100, 100, 110, 110)]).unwrap();
    let mut ev = Vec::new();
    r.step(&scenery, |e| ev.push(e));
    assert_eq!(ev, [Event::Unsupported { error: substeps_refused() }]);
    assert_eq!(*r.rope(), rope);
    assert!(substeps_refused().to_string().contains("config.substeps_log2"));
}

#[test]
fn array_scenery_names_the_bad_field() {
    let boxes = [Rect::from_ints(0, 0, 10, 10), Rect::from_ints(20, 20, 20, 30)];
    let shapes = Shapes { boxes: &boxes, ..Shapes::default() };
    let e = ArrayScenery::sizes(&shapes, 4).unwrap_err();
    assert!(matches!(e, ArraySceneryError::Shape { list: "boxes", index: 1, .. }), "{e:?}");
    assert!(e.to_string().starts_with("boxes[1]: min is not below max"), "{e}");
    let tri: &[Vec2<Fx>] = &[p(0, 0), p(10, 10), p(20, 20)];
    let polys = [tri];
    let e = ArrayScenery::sizes(&Shapes { polygons: &polys, ..Shapes::default() }, 4).unwrap_err();
    assert!(matches!(e, ArraySceneryError::Shape { list: "polygons", index: 0, problem: "not strictly convex", .. }));
    let ok = Shapes { boxes: &boxes[..1], ..Shapes::default() };
    assert!(matches!(ArrayScenery::sizes(&ok, 1), Err(ArraySceneryError::CellLog2 { given: 1, .. })));
    let sizes = ArrayScenery::sizes(&ok, 4).unwrap();
    let mut corners = vec![Corner::default(); sizes.corners - 1];
    let (mut cells, mut entries) = (vec![0; sizes.cells], vec![0; sizes.entries]);
    let e = ArrayScenery::new(ok, Buffers { corners: &mut corners, cells: &mut cells, entries: &mut entries }, 4);
    assert_eq!(e.unwrap_err(), ArraySceneryError::Buffer { field: "buffers.corners", needed: 4, given: 3 });
}

#[test]
fn the_grid_visits_only_the_corners_near_the_query() {
    // 10,000 corners on a 40 px pitch: a 100 px query box sees a few dozen
    let shapes: Vec<Shape> =
        (0..2500).map(|i| Shape::rect((i % 50) * 40, (i / 50) * 40, (i % 50) * 40 + 6, (i / 50) * 40 + 6)).collect();
    common::with_array(&shapes, 5, |array| {
        assert_eq!(array.corners().len(), 10_000);
        let mut seen = 0;
        array.for_each_corner_in(p(500, 500), p(600, 600), |_, _| seen += 1);
        assert!((16..=100).contains(&seen), "{seen} corners visited");
    })
    .unwrap();
}

#[test]
fn regression_fuzz_both_ends_free_on_a_wall() {
    // the wrap_invariant fuzz finding: a 1 × 64 px box at the origin and a
    // wall along its top, y = 0 from (112, 0) to (0, 0); both ends free and
    // bouncy, starting on the wall. The rope falls under the wall onto the
    // box, wrapping both of its top corners; end A swings up round the
    // left one and, on frame 8, over the wall: its leg and B's then lie on
    // opposite sides of the wall and meet at the pivot (1, 0), which is on
    // it. Unwrapping that pivot joined them in a segment through the wall;
    // the unwrap is refused instead (module doc of `WrapRope`, "A pivot on
    // a wall")
    type R = WrapRope<umirope::Magnitude, umirope::Lut<256, 1>, 32>;
    let shapes = vec![Shape::rect(0, 0, 1, 64), Shape::polyline(&[(112, 0), (0, 0)], false)];
    let scenery = Scenery::new(shapes.clone()).unwrap();
    let cfg = Config::rigid()
        .with_gravity(Vec2::new(Fx::ZERO, Fx::from_bits(1 << 14)))
        .with_solve(Solve::Fraction(Fx::from_bits(1 << 14)));
    let rope = FxRope::<32>::new(End::free(p(0, 0)), End::free(p(8, 0)), fx!(8), cfg).unwrap();
    let start: R = WrapRope::try_new(rope).unwrap().with_end_collision(Some(EndCollision::Stop));
    let kick = |r: &mut R, side: Side, x: i32, y: i32| {
        let end = *r.rope().end(side);
        let k = Vec2::new(Fx::from_bits(x << 12), Fx::from_bits(y << 12));
        r.set_end(side, End { prev: end.prev - k, ..end }).unwrap();
    };
    let run = |scenery: &dyn Fn(&mut R) -> Vec<Event>| {
        let mut r = start;
        for frame in 0..40 {
            match frame {
                5 => kick(&mut r, Side::A, -1, -1),
                6 => kick(&mut r, Side::B, 108, 108),
                _ => {}
            }
            scenery(&mut r);
            common::check(&Scenery::new(shapes.clone()).unwrap(), &r).unwrap_or_else(|e| panic!("frame {frame}: {e}"));
            if frame == 8 {
                let a = r.rope().a().pos;
                assert!(a.y < Fx::ZERO, "end A is over the wall: {a:?}");
                assert_eq!(r.rope().points().iter().collect::<Vec<_>>(), [p(1, 0)], "the pivot on the wall holds");
            }
        }
        r
    };
    let on_parry = run(&|r: &mut R| {
        let mut ev = Vec::new();
        r.step(&scenery, |e| ev.push(e));
        ev
    });
    common::with_array(&shapes, 4, |array| {
        let on_array = run(&|r: &mut R| {
            let mut ev = Vec::new();
            r.step(array, |e| ev.push(e));
            ev
        });
        assert_eq!(on_array, on_parry, "both sceneries alike");
    })
    .unwrap();
}

#[test]
fn stick_never_locks_an_end_beyond_the_ropes_reach() {
    // the thrower is locked 130 px under a ceiling; the lure flies straight
    // up at 12 px/frame. A frame's motion carries it past the line's reach
    // before the solve pulls it back, so with a 125 px line it meets the
    // ceiling 5 px beyond its reach: it must not hook there (both ends
    // locked, no solve could take the excess out). With 135 px it hooks.
    let ceiling = [Shape::rect(0, 0, 400, 20)];
    let parry = Scenery::new(ceiling.to_vec()).unwrap();
    for (length, reaches) in [(125, false), (135, true)] {
        let make = || {
            let cfg = Config::rigid();
            let thrower = End::locked(p(100, 150));
            let thrown = End::free(p(100, 140)).with_velocity(Vec2::new(Fx::ZERO, fx!(-12)));
            let rope = FxRope::<8>::new(thrower, thrown, Fx::from_int(length), cfg).unwrap();
            WrapRope::try_new(rope).unwrap().with_end_collision(Some(EndCollision::Stick))
        };
        let check = |name: &str, r: &mut Rope, scenery: &dyn Fn(&mut Rope) -> Vec<Event>| {
            let mut hooks = 0;
            for frame in 0..40 {
                let ev = scenery(r);
                hooks += ev.iter().filter(|e| matches!(e, Event::Hooked { .. })).count();
                let b = r.rope().b();
                assert!(
                    !b.locked || r.rope().excess() <= Fx::ZERO,
                    "{name}, L {length}, frame {frame}: locked {:.4} px beyond its reach",
                    f(r.rope().excess())
                );
                assert_eq!(b.locked, hooks > 0, "{name}, L {length}: locked exactly when hooked");
                // Rigid: the whole excess is gone after every frame
                assert!(
                    r.rope().excess() <= Fx::from_bits(2),
                    "{name}, L {length}, frame {frame}: {:?}",
                    r.rope().excess()
                );
            }
            assert_eq!(hooks > 0, reaches, "{name}, L {length}: hooked {hooks} times");
        };
        common::with_array(&ceiling, 4, |array| {
            let mut r = make();
            check("array", &mut r, &|r: &mut Rope| run(r, array, 1));
        })
        .unwrap();
        let mut r = make();
        check("parry", &mut r, &|r: &mut Rope| run(r, &parry, 1));
    }
}

#[test]
fn an_end_sliding_on_a_floor_rests_on_it() {
    // a lure dropped off the grid onto a whole-pixel floor, y = 100, moving
    // right: it lands on the floor's line and slides along it, resting on
    // the face exactly (no gap above it), on both sceneries alike
    let floor = [Shape::rect(-400, 100, 800, 140)];
    let parry = Scenery::new(floor.to_vec()).unwrap();
    let at = Vec2::new(Fx::from_bits((20 << 16) + 0x1234), Fx::from_bits((90 << 16) + 0x0567));
    let start = lure(p(-300, -100), at, Vec2::new(fx!(1.5), Fx::ZERO), fx!(0.25), EndCollision::Slide);
    common::with_array(&floor, 4, |array| {
        let (mut on_parry, mut on_array) = (start, start);
        let mut landed = None;
        for frame in 0..120 {
            run(&mut on_parry, &parry, 1);
            run(&mut on_array, array, 1);
            assert_eq!(on_parry, on_array, "frame {frame}: the same on both sceneries");
            let b = on_parry.rope().b().pos;
            assert!(b.y <= fx!(100), "frame {frame}: into the floor: {b:?}");
            if landed.is_none() && b.y == fx!(100) {
                landed = Some(frame);
            }
            if landed.is_some() {
                assert_eq!(b.y, fx!(100), "frame {frame}: off the floor: {b:?}");
            }
        }
        let landed = landed.expect("it landed");
        assert!(landed < 30, "landed on frame {landed}");
        let b = on_parry.rope().b();
        // it slides on at the speed it came with, all of it along the floor
        assert_eq!(b.velocity(), Vec2::new(fx!(1.5), Fx::ZERO));
    })
    .unwrap();
}

#[test]
fn the_solve_pulls_an_end_sliding_down_a_wall_fully() {
    // found by a random search: a lure swings round the top of an open
    // wall, x = 100, and slides down its right face 1 ulp off its line,
    // the rope along the wall from its top. The solve's pull toward the top
    // rounds the end onto the wall's line; the end was then kept where it
    // was, every frame, and the Rigid rope stretched to 162 px over its
    // set length before the end reached the wall's foot. The pull is
    // kept whole now: no excess is left after any frame (Rigid, one end
    // locked: the solve's rounding, well under an ulp here)
    let wall = [Shape::polyline(&[(100, 43), (100, 206)], false)];
    let parry = Scenery::new(wall.to_vec()).unwrap();
    let (hook, at) = (p(80, 8), p(120, 16));
    let cfg = Config::rigid().with_gravity(Vec2::new(Fx::ZERO, fx!(0.25)));
    let len = common::scenes::distance(hook, at);
    let rope = FxRope::<8>::new(
        End::locked(hook),
        End::free(at).with_velocity(Vec2::new(fx!(-1.3125), fx!(1.4375))),
        len,
        cfg,
    )
    .unwrap();
    let start: Rope = WrapRope::try_new(rope).unwrap().with_end_collision(Some(EndCollision::Slide));
    common::with_array(&wall, 4, |array| {
        let (mut on_parry, mut on_array) = (start, start);
        let mut on_wall = 0;
        for frame in 0..200 {
            run(&mut on_parry, &parry, 1);
            run(&mut on_array, array, 1);
            assert_eq!(on_parry, on_array, "frame {frame}: the same on both sceneries");
            let r = on_parry.rope();
            assert!(r.excess() <= Fx::ZERO, "frame {frame}: {:?} over the set length", r.excess());
            let b = r.b().pos;
            assert!(b.x > fx!(100) || r.points().is_empty(), "frame {frame}: across the wall: {b:?}");
            on_wall += usize::from(r.points().len() == 1 && b.x - fx!(100) <= Fx::from_bits(2));
        }
        assert!(on_wall >= 20, "slid along the wall on {on_wall} frames");
    })
    .unwrap();
}

/// A rigid frame's excess with end collision on, against the same frame
/// with it off for the solve (from the state the frame's collision left):
/// the docs' bound (`umirope::wrap::collide::settle`, the wrap module's
/// step 4) is at most `(2, 2)` ulps' length more (3 ulps in the Magnitude
/// metric) for each free end, the same events in the solve's sweep —
/// unless an end is wedged: no point within 2 ulps of where the solve put
/// it is clear of the scenery and leaves its segment no longer.
fn rigid_frame<const CAP: usize>(
    r: &mut WrapRope<umirope::Magnitude, umirope::Lut<256, 1>, CAP>,
    scenery: &impl SceneryQuery,
) -> Result<(), String> {
    r.advance();
    r.wrap(scenery, &mut |_| {});
    let pre = *r;
    let mut off = pre.with_end_collision(None);
    let (mut on_events, mut off_events) = (Vec::new(), Vec::new());
    off.constrain(scenery, &mut |e| off_events.push(e));
    r.constrain(scenery, &mut |e| on_events.push(e));
    let two = Fx::from_bits(2);
    let near = common::scenes::distance(Vec2::ZERO, Vec2::new(two, two));
    let free = [pre.rope().a(), pre.rope().b()].iter().filter(|e| !e.locked).count();
    let bound = off.rope().excess() + Fx::from_bits(near.to_bits() * i32::try_from(free).unwrap());
    if r.rope().excess() <= bound {
        return Ok(());
    }
    // the exception: an end the solve put where no point near it will do
    let wedged = |side: Side| {
        let (before, solved) = (pre.rope().end(side).pos, off.rope().end(side).pos);
        let pts = pre.rope().points();
        let pivot = match side {
            Side::A => pts.front().unwrap_or(off.rope().b().pos),
            Side::B => pts.back().unwrap_or(r.rope().a().pos),
        };
        let reach = common::scenes::distance(pivot, solved).max(near);
        (-2..=2).all(|dy| {
            (-2..=2).all(|dx| {
                let q = Vec2::new(solved.x + Fx::from_bits(dx), solved.y + Fx::from_bits(dy));
                common::scenes::distance(pivot, q) > reach || (q != before && scenery.blocks_path(pivot, before, q))
            })
        })
    };
    if [Side::A, Side::B].into_iter().any(|s| !pre.rope().end(s).locked && wedged(s)) {
        return Ok(());
    }
    Err(format!(
        "excess {:?} with collision, {:?} without; events {on_events:?} with, {off_events:?} without",
        r.rope().excess(),
        off.rope().excess()
    ))
}

/// A random scene of three whole-pixel shapes (open walls, boxes,
/// triangles) in a 300 × 240 px field, from plain numbers.
fn random_shapes(kinds: [u8; 3], r: [[u16; 6]; 3]) -> Vec<Shape> {
    let mut v = Vec::new();
    for (kind, r) in kinds.into_iter().zip(r) {
        let at = |k: usize, lo: i32, hi: i32| lo + i32::from(r[k]) * (hi - lo) / 1000;
        let (x, y) = (at(0, 0, 300), at(1, 40, 240));
        v.push(match kind % 3 {
            0 => Shape::polyline(&[(x, y), (x + at(2, -40, 40), y + at(3, -40, 40))], false),
            1 => Shape::rect(x, y, x + at(2, 2, 60), y + at(3, 2, 60)),
            _ => Shape::convex(&[(x, y), (x + at(2, 10, 60), y + at(4, 0, 20)), (x + at(5, 0, 30), y + at(3, 10, 60))]),
        });
    }
    common::array_order(&v)
}

proptest! {
    #![proptest_config(ProptestConfig { max_global_rejects: 100_000, ..ProptestConfig::default() })]

    /// Rigid, with `Stop`, `Slide` or `Stick`, on both sceneries: every
    /// frame's excess is within the docs' bound ([`rigid_frame`]), and the
    /// two sceneries agree bit for bit.
    #[test]
    fn a_rigid_rope_keeps_its_length_with_end_collision_on(
        kinds in proptest::array::uniform3(0u8..3),
        numbers in proptest::array::uniform3(proptest::array::uniform6(0u16..1000)),
        hook in (0i32..300, 0i32..40),
        bob in (-50i32..350, 0i32..280),
        vel in (-32i32..32, -32i32..32),
        mode in 0u8..3,
        both_free in any::<bool>(),
    ) {
        let shapes = random_shapes(kinds, numbers);
        let parry = Scenery::new(shapes.clone());
        prop_assume!(parry.is_ok(), "a degenerate shape");
        let parry = parry.unwrap();
        let (hook, bob) = (p(hook.0, hook.1), p(bob.0, bob.1));
        prop_assume!(hook != bob && !parry.contains_point(bob) && !parry.contains_point(hook));
        prop_assume!(!parry.intersects_segment_exact(hook, bob), "a first segment through the scenery");
        let mode = [EndCollision::Stop, EndCollision::Slide, EndCollision::Stick][usize::from(mode)];
        let cfg = Config::rigid().with_gravity(Vec2::new(Fx::ZERO, fx!(0.25)));
        let a = if both_free { End::free(hook) } else { End::locked(hook) };
        let b = End::free(bob).with_velocity(Vec2::new(Fx::from_bits(vel.0 << 12), Fx::from_bits(vel.1 << 12)));
        let rope = FxRope::<16>::new(a, b, common::scenes::distance(hook, bob), cfg).unwrap();
        let start = WrapRope::<umirope::Magnitude, umirope::Lut<256, 1>, 16>::try_new(rope).unwrap()
            .with_end_collision(Some(mode));
        let ran = common::with_array(&shapes, 4, |array| {
            let (mut on_parry, mut on_array) = (start, start);
            for frame in 1..=200 {
                rigid_frame(&mut on_parry, &parry).map_err(|e| format!("frame {frame}, parry: {e}"))?;
                rigid_frame(&mut on_array, array).map_err(|e| format!("frame {frame}, array: {e}"))?;
                if on_parry != on_array {
                    return Err(format!("frame {frame}: the sceneries differ"));
                }
            }
            Ok(())
        });
        prop_assert!(ran.is_some(), "the array scenery rejected shapes parry accepted");
        if let Some(Err(e)) = ran {
            return Err(TestCaseError::fail(e));
        }
    }
}
