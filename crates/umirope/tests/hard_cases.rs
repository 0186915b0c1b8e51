//! Hard cases a hostile user found, one regression test each, named after
//! what broke, and the property tests that hold the fixes over random
//! ropes: every in-domain state is solved right (ends at opposite corners,
//! maximal velocities, every variant and solve); equal states compare and
//! hash equal; an end read back is accepted and changes nothing; a setter
//! that changes nothing about the length leaves the spring alone; a set
//! length outside the reel's limits is refused. `PROPTEST_CASES` sets the
//! cases per property.

use std::hash::{DefaultHasher, Hash, Hasher};

use proptest::prelude::*;
use umirope::rope::POS_LIMIT;
use umirope::{
    Config, End, Error, Fx, FxRope, Metric, MetricId, Points, Recip, Reel, Rope, Side, Solve, Variant, Vec2, fx,
    with_variant,
};

const CAP: usize = 4;

fn px(x: Fx) -> f64 {
    f64::from(x.to_bits()) / 65536.0
}

fn v(x: f64, y: f64) -> Vec2<Fx> {
    Vec2::new(Fx::from_bits((x * 65536.0).round() as i32), Fx::from_bits((y * 65536.0).round() as i32))
}

fn hash_of<T: Hash>(t: &T) -> u64 {
    let mut h = DefaultHasher::new();
    t.hash(&mut h);
    h.finish()
}

/// `|q − p|` in the metric, f64 px, from the exact 16.16 coordinates (no
/// saturation: this is what the rope should be solving).
fn seg(m: MetricId, p: Vec2<Fx>, q: Vec2<Fx>) -> f64 {
    let (x, y) = ((px(q.x) - px(p.x)).abs(), (px(q.y) - px(p.y)).abs());
    let (big, small) = (x.max(y), x.min(y));
    match m {
        MetricId::Magnitude | MetricId::MagnitudeLut | MetricId::MagnitudeFolded => x.hypot(y),
        MetricId::Manhattan => x + y,
        MetricId::Octagonal => big.max(big * 7.0 / 8.0 + small / 2.0),
    }
}

/// The whole path A → points → B in the metric, f64 px.
fn true_length<M: Metric, R: Recip>(m: MetricId, r: &Rope<Fx, M, R, CAP>) -> f64 {
    let mut at = r.a().pos;
    let mut len = 0.0;
    for p in r.points().iter().chain([r.b().pos]) {
        len += seg(m, at, p);
        at = p;
    }
    len
}

/// The relative error a variant's length and inverse carry (the bounds of
/// docs/ACCURACY.md, rounded up), or `None` for the source material's
/// whole-px table, whose error is unbounded past its 256 entries.
fn variant_error(v: Variant) -> Option<f64> {
    use umirope::RecipId::{Folded, IntTable, Lut};
    Some(match v.recip() {
        IntTable { .. } => return None,
        Lut { entries: 16, nr: 0 } => 3.1e-2,
        Lut { entries: 16, nr: 1 } => 1.4e-3,
        Lut { entries: 16, nr: 2 } => 3e-6,
        Lut { entries: 64, nr: 0 } => 7.8e-3,
        Lut { entries: 64, nr: 1 } => 9e-5,
        Lut { entries: 256, nr: 0 } => 2e-3,
        Lut { entries: 256, nr: 1 } | Folded { .. } => 6e-6,
        Lut { .. } => 1e-7,
    })
}

fn f(p: Vec2<Fx>) -> [f64; 2] {
    [px(p.x), px(p.y)]
}

/// Where an end should land, another place the variant's error may
/// take it instead (onto its neighbour, when the share is about the end
/// segment's length), and the tolerance, px.
type Want = ([f64; 2], Option<[f64; 2]>, f64);

/// Where the solve should put each end (f64, from the state before it,
/// with exact lengths in the metric), and how far off the variant's error
/// lets it be: the module doc of `umirope::rope`, step 4, written again.
fn expected<M: Metric, R: Recip>(
    m: MetricId,
    err: f64,
    solve: Solve<Fx>,
    r: &Rope<Fx, M, R, CAP>,
) -> [Option<Want>; 2] {
    let total = true_length(m, r);
    let excess = total - px(r.length());
    let (a, b) = (*r.a(), *r.b());
    if excess <= 0.0 || (a.locked && b.locked) {
        return [None, None];
    }
    let amount = match solve {
        Solve::Fraction(k) => excess * px(k),
        _ => excess,
    };
    let share = if !a.locked && !b.locked { amount / 2.0 } else { amount };
    let arc = matches!(solve, Solve::Arc);
    let (front, back) = (r.points().front(), r.points().back());
    let ends =
        [(a, front.unwrap_or(b.pos), front.unwrap_or(b.prev)), (b, back.unwrap_or(a.pos), back.unwrap_or(a.prev))];
    ends.map(|(e, nbr, nbr_then)| {
        if e.locked {
            return None;
        }
        let len = seg(m, e.pos, nbr);
        let (p, n) = (f(e.pos), f(nbr));
        let dir = if arc { f(nbr_then) } else { n };
        let base = if arc { f(e.prev) } else { p };
        let dir = [dir[0] - base[0], dir[1] - base[1]];
        let dlen = dir[0].hypot(dir[1]);
        let lim = px(POS_LIMIT);
        let k = if len > 0.0 { share / len } else { 1.0 };
        // the variant's error moves the share by `err · total` (the
        // length) and the ratio by `err · k` (the inverse)
        let dk = 2.0 * err * (total / len.max(1e-9) + k);
        let tol = dlen * dk + 0.01;
        let moved = [(p[0] + dir[0] * k).clamp(-lim, lim), (p[1] + dir[1] * k).clamp(-lim, lim)];
        // near `share = |d|` the variant's error may take either branch
        if k >= 1.0 + dk {
            Some((n, None, tol))
        } else if k < 1.0 - dk {
            Some((moved, None, tol))
        } else {
            Some((moved, Some(n), tol))
        }
    })
}

/// One frame split as `advance` + `constrain`, with each end checked
/// against [`expected`] (unless the variant's error is unbounded).
fn frame<M: Metric, R: Recip>(variant: Variant, solve: Solve<Fx>, r: &mut Rope<Fx, M, R, CAP>) -> Result<(), String> {
    let m = variant.metric();
    r.advance();
    let before = *r;
    let want = variant_error(variant).map(|err| expected(m, err, solve, r));
    r.constrain();
    let Some(want) = want else { return Ok(()) };
    for (side, (got, want)) in [r.a().pos, r.b().pos].into_iter().zip(want).enumerate() {
        let got = f(got);
        let (want, or, tol) = want.unwrap_or((got, None, 0.0));
        let off = |w: [f64; 2]| (got[0] - w[0]).hypot(got[1] - w[1]);
        let miss = off(want).min(or.map_or(f64::MAX, off));
        if miss > tol {
            return Err(format!(
                "{} {solve:?}: end {side} at {got:?}, want {want:?} (or {or:?}), {miss} px off (tolerance {tol}); before: {before:?}",
                variant.name()
            ));
        }
    }
    Ok(())
}

/// End B flung from the middle of the domain to the far corner, away from
/// a hook in the near one: the path measures ~45,700 px, past what 16.16
/// holds (32768 px). The solve must not see a saturated length (a rigid
/// rope that did would contract about 1 px a frame).
fn flung(solve: Solve<Fx>, both_free: bool) -> (End<Fx>, End<Fx>, Fx, Config<Fx>) {
    let a = if both_free { End::free(v(16000.0, 16000.0)) } else { End::locked(v(16000.0, 16000.0)) };
    let b = End::free(v(0.0, 0.0)).with_velocity(v(-16383.0, -16383.0));
    (a, b, fx!(100), Config::default().with_solve(solve))
}

#[test]
fn a_long_rope_flung_apart_is_pulled_back_in_one_frame() {
    for variant in Variant::ALL {
        for solve in [Solve::Rigid, Solve::Arc, Solve::Fraction(fx!(0.5))] {
            for both_free in [false, true] {
                with_variant!(variant, M, R => {
                    let (a, b, len, cfg) = flung(solve, both_free);
                    let mut r = Rope::<Fx, M, R, CAP>::new(a, b, len, cfg).unwrap();
                    for _ in 0..200 {
                        frame(variant, solve, &mut r).unwrap();
                    }
                    if solve == Solve::Rigid && variant_error(variant).is_some() {
                        // and it settles to its length
                        let m = variant.metric();
                        let excess = true_length(m, &r) - 100.0;
                        assert!(excess < 100.0 * variant_error(variant).unwrap() * 4.0 + 0.01, "{}: {excess}", variant.name());
                    }
                });
            }
        }
    }
}

/// The same through a pulley: 32,000 px from the hook to the pulley, and
/// end B flung 32,383 px past it, so the sum is past 16.16's range though
/// each segment is not.
#[test]
fn a_long_rope_over_a_pulley_is_pulled_back_in_one_frame() {
    for variant in Variant::ALL {
        for solve in [Solve::Rigid, Solve::Arc, Solve::Fraction(fx!(0.25))] {
            with_variant!(variant, M, R => {
                let a = End::locked(v(-16000.0, 16000.0));
                let b = End::free(v(16000.0, 0.0)).with_velocity(v(0.0, -16383.0));
                let cfg = Config::default().with_solve(solve);
                let mut r = Rope::<Fx, M, R, CAP>::new(a, b, fx!(32100), cfg).unwrap();
                r.push_back(v(16000.0, 16000.0)).unwrap();
                for _ in 0..50 {
                    frame(variant, solve, &mut r).unwrap();
                }
            });
        }
    }
}

/// A spring past 16.16's range pulls with the whole excess: `T = k·excess`.
#[test]
fn a_long_spring_pulls_with_its_whole_excess() {
    for variant in Variant::ALL {
        let Some(err) = variant_error(variant) else { continue };
        with_variant!(variant, M, R => {
            let a = End::locked(v(16000.0, 16000.0));
            let b = End::free(v(-16000.0, -16000.0));
            let cfg = Config::default().with_solve(Solve::Spring { stiffness: fx!(0.5), damping: fx!(0.25) });
            let mut r = Rope::<Fx, M, R, CAP>::new(a, b, fx!(100), cfg).unwrap();
            let m = variant.metric();
            let before = true_length(m, &r);
            r.step();
            // at rest, no rate: B moves T = k·(len − L) toward A
            let want = before - 0.5 * (before - 100.0);
            let got = true_length(m, &r);
            assert!((got - want).abs() <= 2.0 * err * before + 0.01, "{}: {got} px, want {want}", variant.name());
        });
    }
}

#[test]
fn push_back_and_push_front_give_equal_deques_and_hashes() {
    let p = v(3.0, 4.0);
    let (mut back, mut front) = (Points::<Vec2<Fx>, 4>::new(), Points::<Vec2<Fx>, 4>::new());
    back.push_back(p).unwrap();
    front.push_front(p).unwrap();
    assert_eq!(back, front);
    assert_eq!(hash_of(&back), hash_of(&front));
    // a ring that has moved on: [b, c] pushed after a popped a
    let (a, b, c) = (v(1.0, 0.0), v(2.0, 0.0), v(3.0, 0.0));
    let mut moved = Points::<Vec2<Fx>, 4>::new();
    for q in [a, b, a, a] {
        moved.push_back(q).unwrap();
    }
    for _ in 0..3 {
        moved.pop_back().unwrap();
    }
    moved.pop_front().unwrap();
    moved.push_front(b).unwrap();
    moved.push_back(c).unwrap();
    let mut fresh = Points::<Vec2<Fx>, 4>::new();
    fresh.push_back(b).unwrap();
    fresh.push_back(c).unwrap();
    assert_eq!(moved, fresh);
    assert_eq!(hash_of(&moved), hash_of(&fresh));
    // and unequal contents are unequal
    fresh.push_back(c).unwrap();
    assert_ne!(moved, fresh);
}

#[test]
fn ropes_wrapped_from_either_end_compare_and_hash_equal() {
    let mk = || FxRope::<4>::new(End::locked(v(0.0, 0.0)), End::free(v(0.0, 50.0)), fx!(60), Config::rigid()).unwrap();
    let (mut back, mut front) = (mk(), mk());
    back.push_back(v(10.0, 10.0)).unwrap();
    front.push_front(v(10.0, 10.0)).unwrap();
    assert_eq!(back, front);
    assert_eq!(hash_of(&back), hash_of(&front));
    for _ in 0..30 {
        back.step();
        front.step();
    }
    assert_eq!(back, front);
    assert_eq!(hash_of(&back), hash_of(&front));
}

/// With 16 substeps an end at the domain's edge, accelerated away from it,
/// comes out of the frame with `pos − 16·u` inside the domain, so writing
/// it back is accepted.
#[test]
fn an_end_at_the_edge_after_16_substeps_is_accepted_back() {
    let lim = px(POS_LIMIT);
    let cfg = Config::rigid().with_gravity(v(64.0, 0.0)).with_substeps_log2(4);
    let mut r = FxRope::<4>::new(End::locked(v(0.0, 0.0)), End::free(v(-lim, 0.0)), fx!(32767), cfg).unwrap();
    for _ in 0..3 {
        r.step();
        for side in [Side::A, Side::B] {
            let before = r;
            let e = *r.end(side);
            assert_eq!(r.set_end(side, e), Ok(()));
            assert_eq!(r, before);
            let rebuilt = End { locked: e.locked, ..End::free(e.pos).with_velocity(e.velocity()) };
            assert_eq!(rebuilt, e);
        }
    }
    // the end still accelerates away from the edge
    assert!(r.b().velocity().x > Fx::ZERO);
}

/// Re-applying the same config (and reel rate, and set length) every
/// frame keeps the spring's last length, so the trajectory is that of a
/// rope configured once.
#[test]
fn reapplying_the_same_config_every_frame_keeps_the_trajectory() {
    let reel = Reel { rate: fx!(0.5), min: fx!(20), max: fx!(200) };
    let cfg = Config::default()
        .with_gravity(v(0.0, 0.28125))
        .with_friction(fx!(0.99))
        .with_solve(Solve::Spring { stiffness: fx!(0.125), damping: fx!(0.25) })
        .with_reel(reel);
    for substeps in [None, Some(2)] {
        let mut cfg = cfg;
        cfg.substeps_log2 = substeps;
        let a = End::locked(v(160.0, 64.0));
        let b = End::free(v(100.0, 124.0)).with_velocity(v(3.0, 0.0));
        let mut plain = FxRope::<4>::new(a, b, fx!(80), cfg).unwrap();
        let mut poked = plain;
        for k in 0..300 {
            poked.set_config(cfg).unwrap();
            poked.set_reel_rate(reel.rate).unwrap();
            poked.set_length(poked.length()).unwrap();
            poked.set_locked(Side::A, true);
            let b = *poked.b();
            poked.set_end(Side::B, b).unwrap();
            assert_eq!(poked, plain, "frame {k}, substeps {substeps:?}");
            plain.step();
            poked.step();
        }
    }
}

/// Turning the spring on starts it from the length now: a stale length
/// from before is not read as a stretch rate.
#[test]
fn turning_the_spring_on_starts_from_the_length_now() {
    let spring = Config::default().with_solve(Solve::Spring { stiffness: fx!(0.25), damping: fx!(1) });
    let a = End::locked(v(0.0, 0.0));
    let b = End::free(v(0.0, 120.0));
    let fresh = FxRope::<4>::new(a, b, fx!(100), spring).unwrap();
    // the same state reached with the spring off, the end moved far and back
    let mut late = FxRope::<4>::new(a, End::free(v(0.0, 4000.0)), fx!(100), Config::default()).unwrap();
    late.set_end(Side::B, b).unwrap();
    late.set_config(spring).unwrap();
    assert_eq!(late, fresh);
}

/// A set length outside the reel's `[min, max]` is refused, not snapped
/// into the limits on the first frame.
#[test]
fn a_length_outside_the_reels_limits_is_refused() {
    let reel = Reel { rate: Fx::ZERO, min: fx!(2), max: fx!(8) };
    let cfg = Config::rigid().with_reel(reel);
    let (a, b) = (End::locked(v(0.0, 0.0)), End::free(v(0.0, 5.0)));
    let field = |e: Error| match e {
        Error::OutOfRange { field, .. } => field,
        other => panic!("{other:?}"),
    };
    assert_eq!(field(FxRope::<4>::new(a, b, fx!(10), cfg).unwrap_err()), "length");
    assert_eq!(field(FxRope::<4>::new(a, b, fx!(1), cfg).unwrap_err()), "length");
    let mut r = FxRope::<4>::new(a, b, fx!(8), cfg).unwrap();
    let before = r;
    assert_eq!(field(r.set_length(fx!(10)).unwrap_err()), "length");
    assert_eq!(field(r.set_length(fx!(1.5)).unwrap_err()), "length");
    assert_eq!(r, before);
    // limits that leave out the set length
    let limits = |min, max| Config::rigid().with_reel(Reel { rate: Fx::ZERO, min, max });
    assert_eq!(field(r.set_config(limits(fx!(9), fx!(20))).unwrap_err()), "reel.min");
    assert_eq!(field(r.set_config(limits(fx!(1), fx!(7))).unwrap_err()), "reel.max");
    assert_eq!(r, before);
    // inside, and at the limits, it is fine; reeling holds it there
    r.set_length(fx!(2)).unwrap();
    r.set_config(limits(fx!(2), fx!(2))).unwrap();
    for _ in 0..10 {
        r.step();
        assert_eq!(r.length(), fx!(2));
    }
}

// ---- properties ----------------------------------------------------------

/// A coordinate anywhere in the domain, the edges, the corners and zero
/// seeded.
fn coord() -> impl Strategy<Value = Fx> {
    let lim = POS_LIMIT.to_bits();
    prop_oneof![
        2 => (-lim..=lim).prop_map(Fx::from_bits),
        1 => prop::sample::select(vec![-lim, -lim + 1, -1, 0, 1, lim - 1, lim]).prop_map(Fx::from_bits),
    ]
}

fn domain_vec() -> impl Strategy<Value = Vec2<Fx>> {
    (coord(), coord()).prop_map(|(x, y)| Vec2::new(x, y))
}

/// A corner of the domain (the ends flung as far apart as they go).
fn corner() -> impl Strategy<Value = Vec2<Fx>> {
    (any::<bool>(), any::<bool>()).prop_map(|(sx, sy)| {
        let c = |s: bool| if s { POS_LIMIT } else { -POS_LIMIT };
        Vec2::new(c(sx), c(sy))
    })
}

fn place() -> impl Strategy<Value = Vec2<Fx>> {
    prop_oneof![2 => domain_vec(), 1 => corner()]
}

fn solve() -> impl Strategy<Value = Solve<Fx>> {
    prop_oneof![
        Just(Solve::Rigid),
        Just(Solve::Arc),
        (1i32..=65536).prop_map(|f| Solve::Fraction(Fx::from_bits(f))),
        (1i32..=65536, 0i32..=65536)
            .prop_map(|(k, c)| Solve::Spring { stiffness: Fx::from_bits(k), damping: Fx::from_bits(c) }),
    ]
}

/// An end: a position and a previous position anywhere in the domain
/// (velocities up to 2¹⁵ px a frame, the largest there are), free or locked.
fn end() -> impl Strategy<Value = End<Fx>> {
    (place(), place(), any::<bool>()).prop_map(|(pos, prev, locked)| End { pos, prev, locked })
}

proptest! {
    /// Any in-domain state (ends at opposite corners, maximal velocities,
    /// a pulley anywhere) on every variant: a rigid or Arc solve removes
    /// the whole excess, a fraction its share, up to the inverse's error.
    #[test]
    fn every_in_domain_state_is_solved_right(
        a in end(), b in end(), points in prop::collection::vec(domain_vec(), 0..3),
        len in 1i32..=32767, fraction in 1i32..=65536, pick in 0usize..3,
    ) {
        let solve = [Solve::Rigid, Solve::Arc, Solve::Fraction(Fx::from_bits(fraction))][pick];
        for variant in Variant::ALL {
            with_variant!(variant, M, R => {
                let cfg = Config::default().with_solve(solve);
                let mut r = Rope::<Fx, M, R, CAP>::new(a, b, Fx::from_int(len), cfg).unwrap();
                for &p in &points {
                    let _ = r.push_back(p);
                }
                for _ in 0..3 {
                    let res = frame(variant, solve, &mut r);
                    prop_assert!(res.is_ok(), "{}", res.unwrap_err());
                    for e in [r.a(), r.b()] {
                        prop_assert!(e.pos.x.abs() <= POS_LIMIT && e.pos.y.abs() <= POS_LIMIT);
                    }
                }
            });
        }
    }

    /// Reading an end and writing it back is always accepted and changes
    /// nothing (the rope compares and hashes the same), after any number of
    /// frames with 0 to 4 as the substeps' log2, at the domain's edges; the
    /// end rebuilt from its position and velocity is the same end.
    #[test]
    fn an_end_read_back_is_accepted_and_changes_nothing(
        a in end(), b in end(), len in 1i32..=32767, solve in solve(), k in 0u8..=4,
        gx in -64i32..=64, gy in -64i32..=64, frames in 0usize..8, variant in 0usize..Variant::ALL.len(),
    ) {
        let mut cfg = Config::default().with_solve(solve).with_gravity(Vec2::from_ints(gx, gy));
        if k > 0 {
            cfg = cfg.with_substeps_log2(k);
        }
        let variant = Variant::ALL[variant];
        with_variant!(variant, M, R => {
            let mut r = Rope::<Fx, M, R, CAP>::new(a, b, Fx::from_int(len), cfg).unwrap();
            for _ in 0..frames {
                r.step();
            }
            for side in [Side::A, Side::B] {
                let before = r;
                let e = *r.end(side);
                prop_assert_eq!(r.set_end(side, e), Ok(()));
                prop_assert_eq!(r, before);
                prop_assert_eq!(hash_of(&r), hash_of(&before));
                let rebuilt = End { locked: e.locked, ..End::free(e.pos).with_velocity(e.velocity()) };
                prop_assert_eq!(rebuilt, e);
            }
        });
    }

    /// Equal contents compare and hash equal, whatever sequence of pushes
    /// and pops built them: each deque is checked against a fresh one
    /// filled from the back with the same points.
    #[test]
    fn equal_contents_compare_and_hash_equal(ops in prop::collection::vec((0u8..4, -100i32..100), 0..40)) {
        let mut d = Points::<Vec2<Fx>, 5>::new();
        for (op, x) in ops {
            let p = Vec2::from_ints(x, -x);
            let _ = match op {
                0 => d.push_back(p).map_err(|_| ()),
                1 => d.push_front(p).map_err(|_| ()),
                2 => d.pop_back().map(|_| ()).ok_or(()),
                _ => d.pop_front().map(|_| ()).ok_or(()),
            };
            let mut fresh = Points::<Vec2<Fx>, 5>::new();
            for q in d.iter() {
                fresh.push_back(q).unwrap();
            }
            prop_assert_eq!(d, fresh);
            prop_assert_eq!(hash_of(&d), hash_of(&fresh));
        }
    }
}
