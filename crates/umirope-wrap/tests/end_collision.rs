//! End collision: the core's exact `Stop`, `Slide` and `Stick`, the one
//! rule of both sceneries (the core's array scenery and the parry
//! [`Scenery`]), the slide itself measured, the excess a rigid rope keeps
//! with it on, and the array scenery's validation and broad phase.

mod common;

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
