//! The rope in 16.16: the model's promises (never pushes, locked ends stay,
//! slack ends fall freely), the cached interior length, degenerate
//! geometry, and errors that name their field and change nothing.

use umirope::rope::{LENGTH_MAX, POS_LIMIT};
use umirope::{
    Config, End, Error, Fx, FxRope, IntTable, Lut, MagnitudeLut, Manhattan, Metric, NoOps, Octagonal, Reel, Rope, Side,
    Solve, Vec2, fx,
};

fn v(x: f64, y: f64) -> Vec2<Fx> {
    Vec2::new(Fx::from_bits((x * 65536.0).round() as i32), Fx::from_bits((y * 65536.0).round() as i32))
}

fn g() -> Vec2<Fx> {
    Vec2::new(Fx::ZERO, fx!(0.25))
}

/// A slack rope exerts nothing: both ends follow the exact Verlet
/// parabola `xₙ = x₀ + n·v₀ + g·n(n+1)/2`, bit for bit.
#[test]
fn slack_rope_exerts_nothing() {
    let a = End::free(v(0.0, 0.0)).with_velocity(v(0.5, -1.0));
    let b = End::free(v(10.0, 0.0)).with_velocity(v(0.5, -1.0));
    let cfg = Config::rigid().with_gravity(g());
    let mut r = FxRope::<4>::new(a, b, fx!(50), cfg).unwrap();
    for n in 1..=100i64 {
        r.step();
        let want_y = -n * 65536 + (n * (n + 1) / 2) * 16384;
        assert_eq!(r.a().pos.y.to_bits() as i64, want_y, "frame {n}");
        assert_eq!(r.b().pos.x.to_bits() as i64, 10 * 65536 + n * 32768);
    }
}

/// A locked end never moves, whatever the other end does.
#[test]
fn locked_end_never_moves() {
    let hook = End::locked(v(100.0, 20.0));
    let lure = End::free(v(160.0, 20.0)).with_velocity(v(3.0, -5.0));
    for solve in [Solve::Rigid, Solve::Fraction(fx!(0.2)), Solve::Spring { stiffness: fx!(0.3), damping: fx!(0.1) }] {
        let cfg = Config::default().with_solve(solve).with_gravity(g()).with_friction(fx!(0.99));
        let mut r = FxRope::<4>::new(hook, lure, fx!(40), cfg).unwrap();
        r.push_back(v(120.0, 60.0)).unwrap();
        for _ in 0..1000 {
            r.step();
            assert_eq!(*r.a(), hook);
        }
    }
}

/// One rigid solve with A locked removes the excess up to the inverse's
/// relative error times the excess (plus 2 ulp of rounding); a second
/// solve then lands within 4 ulp of `L`. Both free: each end takes half.
#[test]
fn rigid_solve_reaches_the_set_length() {
    fn check<M: Metric>(rel: f64) {
        let lure = End::free(v(37.0, 71.5));
        for a in [End::locked(v(0.0, 0.0)), End::free(v(0.0, 0.0))] {
            let mut r = Rope::<Fx, M, Lut<256, 1>, 4>::new(a, lure, fx!(50), Config::rigid()).unwrap();
            let excess0 = r.excess().to_bits() as f64;
            r.constrain();
            let err = (r.measured_length() - fx!(50)).abs().to_bits() as f64;
            assert!(err <= rel * excess0 + 2.0, "{}: {err} ulp after one solve", M::NAME);
            r.constrain();
            let err = (r.measured_length() - fx!(50)).abs().to_bits();
            assert!(err <= 4, "{}: {err} ulp after two", M::NAME);
        }
    }
    // the 256-entry reciprocal with one NR step: 3.82e-6
    check::<umirope::Magnitude>(3.82e-6);
    check::<Manhattan>(3.82e-6);
    check::<Octagonal>(3.82e-6);
    // the rsqrt table's own inverse: 5.72e-6
    check::<MagnitudeLut<256, 1>>(5.72e-6);
}

/// A bouncy rope removes a fifth of the excess a frame.
#[test]
fn fraction_solve_removes_that_fraction() {
    let hook = End::locked(v(0.0, 0.0));
    let lure = End::free(v(0.0, 150.0));
    let cfg = Config::default().with_solve(Solve::Fraction(fx!(0.2)));
    let mut r = FxRope::<4>::new(hook, lure, fx!(50), cfg).unwrap();
    let mut want = 100.0f64;
    // 0.2 quantised to 16.16
    let keep = 1.0 - fx!(0.2).to_bits() as f64 / 65536.0;
    for _ in 0..10 {
        r.constrain();
        want *= keep;
        let got = r.excess().to_bits() as f64 / 65536.0;
        assert!((got - want).abs() < 1e-3, "{got} vs {want}");
    }
}

/// The cached interior length always equals the sum recomputed from the
/// points, through any sequence of pushes and pops.
#[test]
fn interior_cache_matches_recomputed_sum() {
    let mut r = FxRope::<8>::new(End::free(v(0.0, 0.0)), End::free(v(1.0, 1.0)), fx!(10), Config::rigid()).unwrap();
    let pts = [v(3.0, 4.0), v(-7.25, 9.5), v(100.0, -3.0), v(0.0, 0.0), v(0.0, 0.0), v(55.5, 12.125)];
    let mut seed = 1u32;
    for step in 0..2000 {
        seed = seed.wrapping_mul(1_103_515_245).wrapping_add(12345);
        let p = pts[(seed >> 16) as usize % pts.len()];
        let _ = match (seed >> 8) % 4 {
            0 => r.push_front(p),
            1 => r.push_back(p),
            2 => r.pop_front().map(|_| ()),
            _ => r.pop_back().map(|_| ()),
        };
        let pts_now: Vec<_> = r.points().iter().collect();
        let sum = pts_now.windows(2).fold(Fx::ZERO, |s, w| s + umirope::Magnitude::length(w[1] - w[0], &mut NoOps));
        assert_eq!(r.interior_length(), sum, "step {step}: {pts_now:?}");
    }
}

/// Full and empty deques are errors, and the rope is unchanged.
#[test]
fn full_and_empty_deques_leave_the_rope_unchanged() {
    let mut r = FxRope::<2>::new(End::free(v(0.0, 0.0)), End::free(v(1.0, 1.0)), fx!(10), Config::rigid()).unwrap();
    assert_eq!(r.pop_front(), Err(Error::Empty));
    assert_eq!(r.pop_back(), Err(Error::Empty));
    r.push_back(v(5.0, 5.0)).unwrap();
    r.push_front(v(2.0, 2.0)).unwrap();
    let before = r;
    assert_eq!(r.push_back(v(9.0, 9.0)), Err(Error::Full { capacity: 2 }));
    assert_eq!(r.push_front(v(9.0, 9.0)), Err(Error::Full { capacity: 2 }));
    assert_eq!(r, before);
    assert_eq!(r.pop_front(), Ok(v(2.0, 2.0)));
    assert_eq!(r.pop_back(), Ok(v(5.0, 5.0)));
    assert_eq!(r.interior_length(), Fx::ZERO);
}

/// Each out-of-range value is rejected with its field and range named, and
/// the rope is unchanged.
#[test]
fn bad_values_name_their_field_and_change_nothing() {
    let ok = FxRope::<2>::new(End::free(v(0.0, 0.0)), End::free(v(1.0, 1.0)), fx!(10), Config::rigid()).unwrap();
    let field = |e: Error| match e {
        Error::OutOfRange { field, .. } => field,
        other => panic!("{other:?}"),
    };
    let far = Vec2::new(Fx::from_int(20000), Fx::ZERO);
    let e = FxRope::<2>::new(End::free(far), End::free(v(1.0, 1.0)), fx!(10), Config::rigid()).unwrap_err();
    assert_eq!(field(e), "a.pos.x");
    assert_eq!(e.to_string(), "a.pos.x is out of range: allowed (-16384, 16384) px");
    let e = FxRope::<2>::new(End::free(v(0.0, 0.0)), End::free(v(1.0, 1.0)), Fx::ZERO, Config::rigid()).unwrap_err();
    assert_eq!(field(e), "length");
    let fast = End::free(v(16000.0, 0.0)).with_velocity(v(-1000.0, 0.0));
    let e = FxRope::<2>::new(End::free(v(0.0, 0.0)), fast, fx!(10), Config::rigid()).unwrap_err();
    assert_eq!(field(e), "b.prev.x (pos − velocity)");

    let mut r = ok;
    assert_eq!(field(r.set_length(-fx!(1)).unwrap_err()), "length");
    assert_eq!(field(r.set_length(LENGTH_MAX + Fx::EPSILON).unwrap_err()), "length");
    let bad = [
        (Config::default().with_friction(fx!(1.5)), "friction"),
        (Config::default().with_friction(-fx!(0.5)), "friction"),
        (Config::default().with_solve(Solve::Fraction(Fx::ZERO)), "solve.fraction"),
        (Config::default().with_solve(Solve::Fraction(fx!(1.01))), "solve.fraction"),
        (Config::default().with_solve(Solve::Spring { stiffness: fx!(2), damping: fx!(0) }), "solve.stiffness"),
        (Config::default().with_solve(Solve::Spring { stiffness: fx!(0.5), damping: fx!(-1) }), "solve.damping"),
        (Config::default().with_gravity(Vec2::new(fx!(0), fx!(65))), "gravity.y"),
        (Config::default().with_reel(Reel { rate: fx!(300), min: fx!(1), max: fx!(2) }), "reel.rate"),
        (Config::default().with_reel(Reel { rate: fx!(1), min: fx!(0), max: fx!(2) }), "reel.min"),
        (Config::default().with_reel(Reel { rate: fx!(1), min: fx!(5), max: fx!(2) }), "reel.max"),
    ];
    for (cfg, name) in bad {
        assert_eq!(field(r.set_config(cfg).unwrap_err()), name);
    }
    assert_eq!(field(r.set_reel_rate(fx!(-257)).unwrap_err()), "reel.rate");
    assert_eq!(field(r.push_back(Vec2::new(Fx::MIN, Fx::ZERO)).unwrap_err()), "point.x");
    assert_eq!(field(r.set_end(Side::A, End::free(Vec2::new(Fx::ZERO, Fx::MAX))).unwrap_err()), "a.pos.y");
    assert_eq!(r, ok);
    // the interior may not outgrow the longest length
    let mut r =
        FxRope::<4>::new(End::free(v(-16000.0, 10.0)), End::free(v(16000.0, 10.0)), fx!(10), Config::rigid()).unwrap();
    r.push_back(v(-16000.0, 0.0)).unwrap();
    r.push_back(v(16000.0, 0.0)).unwrap();
    let before = r;
    assert_eq!(field(r.push_back(v(16000.0, 1000.0)).unwrap_err()), "point (interior length)");
    assert_eq!(r, before);
    // the whole rope may be longer than 16.16 measures (it is solved at a
    // eighth of its size): ends 16000 px from their pulley, ends at
    // opposite corners
    let mut r =
        FxRope::<4>::new(End::free(v(-8000.0, 0.0)), End::free(v(8000.0, 0.0)), fx!(10), Config::rigid()).unwrap();
    r.push_back(v(0.0, 16000.0)).unwrap();
    let mut r =
        FxRope::<4>::new(End::free(v(-16000.0, -16000.0)), End::free(v(-16000.0, -15000.0)), fx!(10), Config::rigid())
            .unwrap();
    r.set_end(Side::B, End::free(v(16000.0, 16000.0))).unwrap();
    FxRope::<4>::new(End::free(v(-16000.0, -16000.0)), End::free(v(16000.0, 16000.0)), fx!(10), Config::rigid())
        .unwrap();
}

/// Degenerate geometry is handled, not divided by.
#[test]
fn degenerate_geometry() {
    let cfg = Config::rigid().with_gravity(g());
    // an end sitting exactly on its pulley, and both ends coincident
    let mut r = FxRope::<2>::new(End::free(v(5.0, 5.0)), End::free(v(5.0, 5.0)), fx!(1), cfg).unwrap();
    r.push_back(v(5.0, 5.0)).unwrap();
    for _ in 0..10 {
        r.step();
    }
    assert!(r.excess() <= Fx::ZERO);
    // an excess longer than the end segment: the end lands on its neighbour
    let mut r = FxRope::<2>::new(End::free(v(0.0, 0.0)), End::locked(v(0.0, 200.0)), fx!(10), Config::rigid()).unwrap();
    r.push_back(v(0.0, 1.0)).unwrap();
    r.push_back(v(0.0, 190.0)).unwrap();
    r.constrain();
    assert_eq!(r.a().pos, v(0.0, 1.0));
    // at the domain edge, with everything saturating, positions stay in it
    let edge = Vec2::new(POS_LIMIT, -POS_LIMIT);
    let big = Config::rigid().with_gravity(Vec2::new(fx!(64), fx!(-64)));
    let mut r = FxRope::<2>::new(
        End::free(edge).with_velocity(Vec2::new(fx!(1000), fx!(-1000))),
        End::free(Vec2::new(POS_LIMIT - fx!(30000), -POS_LIMIT)),
        LENGTH_MAX,
        big,
    )
    .unwrap();
    for _ in 0..100 {
        r.step();
        for e in [r.a(), r.b()] {
            assert!(e.pos.x.abs() <= POS_LIMIT && e.pos.y.abs() <= POS_LIMIT);
        }
    }
}

/// Reeling changes the set length by its rate, within its limits.
#[test]
fn reel_clamps() {
    let cfg = Config::default().with_reel(Reel { rate: fx!(4), min: fx!(20), max: fx!(104) });
    let mut r = FxRope::<2>::new(End::locked(v(0.0, 0.0)), End::free(v(0.0, 50.0)), fx!(96), cfg).unwrap();
    r.step();
    assert_eq!(r.length(), fx!(100));
    r.step();
    r.step();
    assert_eq!(r.length(), fx!(104));
    r.set_reel_rate(fx!(-8)).unwrap();
    for _ in 0..20 {
        r.step();
    }
    assert_eq!(r.length(), fx!(20));
}

/// The state is plain data: a copy runs identically and hashes equal.
#[test]
fn copies_run_identically() {
    use std::hash::{Hash, Hasher};
    let cfg = Config::rigid().with_gravity(g()).with_friction(fx!(0.99));
    let mut r =
        Rope::<Fx, Octagonal, IntTable<256>, 4>::new(End::locked(v(0.0, 0.0)), End::free(v(40.0, 0.0)), fx!(30), cfg)
            .unwrap();
    r.push_back(v(10.0, 10.0)).unwrap();
    for _ in 0..50 {
        r.step();
    }
    let mut snap = r;
    for _ in 0..50 {
        r.step();
        snap.step();
    }
    assert_eq!(r, snap);
    let h = |x: &Rope<Fx, Octagonal, IntTable<256>, 4>| {
        let mut s = std::collections::hash_map::DefaultHasher::new();
        x.hash(&mut s);
        s.finish()
    };
    assert_eq!(h(&r), h(&snap));
}

/// Both ends locked: nothing moves and nothing is computed wrongly.
#[test]
fn both_ends_locked() {
    let a = End::locked(v(0.0, 0.0));
    let b = End::locked(v(300.0, 0.0));
    let mut r = FxRope::<2>::new(a, b, fx!(10), Config::rigid().with_gravity(g())).unwrap();
    for _ in 0..10 {
        r.step();
    }
    assert_eq!((*r.a(), *r.b()), (a, b));
}

/// Regression: a spring rope given a pulley after construction read the
/// pulley's added length as a stretch rate on its first frame. A push now
/// carries the spring's memory of the last length along with it.
#[test]
fn spring_rope_built_with_a_pulley_has_no_false_stretch_rate() {
    let spring = Config::default().with_solve(Solve::Spring { stiffness: fx!(0.2), damping: fx!(1) });
    let mut pushed = FxRope::<4>::new(End::locked(v(0.0, 0.0)), End::free(v(100.0, 50.0)), fx!(120), spring).unwrap();
    pushed.push_back(v(100.0, 0.0)).unwrap();
    // the same rope, its spring memory taken fresh from the geometry
    let mut fresh = pushed;
    fresh.set_config(spring).unwrap();
    pushed.step();
    fresh.step();
    assert_eq!(pushed, fresh);
}
