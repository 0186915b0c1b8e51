//! Random sequences of rope API calls (the play verbs too), mixed with hand-picked hard values:
//! nothing panics, positions stay in the domain, and a rejected call leaves
//! the rope exactly as it was. `PROPTEST_CASES` sets the number of cases.

use proptest::prelude::*;
use umirope::rope::POS_LIMIT;
use umirope::{Config, End, Fx, Lut, Manhattan, Reel, Rope, Side, Solve, Vec2};

type R = Rope<Fx, Manhattan, Lut<16, 0>, 4>;
type E = Rope<Fx, umirope::Magnitude, Lut<256, 1>, 4>;

fn fx() -> impl Strategy<Value = Fx> {
    prop_oneof![
        any::<i32>().prop_map(Fx::from_bits),
        (-20000i32..20000).prop_map(Fx::from_int),
        prop::sample::select(vec![
            0,
            1,
            -1,
            0x8000,
            0x1_0000,
            0x3FFF_FFFF,
            -0x3FFF_FFFF,
            0x4000_0000,
            i32::MAX,
            i32::MIN,
            11_863_283,
        ])
        .prop_map(Fx::from_bits),
    ]
}

fn small() -> impl Strategy<Value = Fx> {
    prop_oneof![(0i32..=65536).prop_map(Fx::from_bits), fx()]
}

fn vec2() -> impl Strategy<Value = Vec2<Fx>> {
    (fx(), fx()).prop_map(|(x, y)| Vec2::new(x, y))
}

#[derive(Clone, Debug)]
enum Call {
    Step,
    Advance,
    Constrain,
    PushFront(Vec2<Fx>),
    PushBack(Vec2<Fx>),
    PopFront,
    PopBack,
    SetLength(Fx),
    SetEnd(bool, Vec2<Fx>, Vec2<Fx>, bool),
    SetConfig(Option<Vec2<Fx>>, Option<Fx>, u8, Fx, Fx, Option<(Fx, Fx, Fx)>),
    Reel(Fx),
    Lock(bool, bool),
    Push(bool, Vec2<Fx>),
    Pump(bool, i8, Fx),
    Release(bool),
    Throw(bool, Vec2<Fx>, Fx, u8, Fx),
}

fn call() -> impl Strategy<Value = Call> {
    prop_oneof![
        4 => Just(Call::Step),
        1 => Just(Call::Advance),
        1 => Just(Call::Constrain),
        1 => vec2().prop_map(Call::PushFront),
        1 => vec2().prop_map(Call::PushBack),
        1 => Just(Call::PopFront),
        1 => Just(Call::PopBack),
        1 => fx().prop_map(Call::SetLength),
        1 => (any::<bool>(), vec2(), vec2(), any::<bool>()).prop_map(|(s, p, v, l)| Call::SetEnd(s, p, v, l)),
        1 => (
            prop::option::of(vec2()),
            prop::option::of(small()),
            0u8..4,
            small(),
            small(),
            prop::option::of((fx(), fx(), fx()))
        )
            .prop_map(|(g, f, s, a, b, r)| Call::SetConfig(g, f, s, a, b, r)),
        1 => fx().prop_map(Call::Reel),
        1 => (any::<bool>(), any::<bool>()).prop_map(|(s, l)| Call::Lock(s, l)),
        1 => (any::<bool>(), vec2()).prop_map(|(s, a)| Call::Push(s, a)),
        1 => (any::<bool>(), -2i8..=2, small()).prop_map(|(s, i, k)| Call::Pump(s, i, k)),
        1 => any::<bool>().prop_map(Call::Release),
        1 => (any::<bool>(), vec2(), fx(), 0u8..4, small()).prop_map(|(s, v, l, k, f)| Call::Throw(s, v, l, k, f)),
    ]
}

fn in_domain<Rp: Copy>(a: &End<Fx>, b: &End<Fx>, _r: Rp) -> bool {
    [a.pos, b.pos].iter().all(|p| p.x.abs() <= POS_LIMIT && p.y.abs() <= POS_LIMIT)
}

macro_rules! apply {
    ($r:expr, $c:expr) => {{
        let r = &mut $r;
        let before = *r;
        let res: Result<(), umirope::Error> = match $c.clone() {
            Call::Step => {
                r.step();
                Ok(())
            }
            Call::Advance => {
                r.advance();
                Ok(())
            }
            Call::Constrain => {
                r.constrain();
                Ok(())
            }
            Call::PushFront(p) => r.push_front(p),
            Call::PushBack(p) => r.push_back(p),
            Call::PopFront => r.pop_front().map(|_| ()),
            Call::PopBack => r.pop_back().map(|_| ()),
            Call::SetLength(l) => r.set_length(l),
            Call::SetEnd(s, p, v, l) => {
                let e = if l { End::locked(p) } else { End::free(p).with_velocity(v) };
                r.set_end(if s { Side::A } else { Side::B }, e)
            }
            Call::SetConfig(g, f, s, a, b, reel) => {
                let solve = match s {
                    0 => None,
                    1 => Some(Solve::Rigid),
                    2 => Some(Solve::Fraction(a)),
                    _ => Some(Solve::Spring { stiffness: a, damping: b }),
                };
                let reel = reel.map(|(rate, min, max)| Reel { rate, min, max });
                r.set_config({
                    let mut c = Config::new();
                    (c.gravity, c.friction, c.solve, c.reel) = (g, f, solve, reel);
                    c
                })
            }
            Call::Reel(x) => r.set_reel_rate(x),
            Call::Lock(s, l) => {
                r.set_locked(if s { Side::A } else { Side::B }, l);
                Ok(())
            }
            Call::Push(s, a) => r.push(if s { Side::A } else { Side::B }, a),
            Call::Pump(s, i, k) => r.pump(if s { Side::A } else { Side::B }, i, k).map(|_| ()),
            Call::Release(s) => {
                r.release(if s { Side::A } else { Side::B });
                Ok(())
            }
            Call::Throw(s, v, l, k, f) => {
                let solve = match k {
                    0 => Solve::Rigid,
                    1 => Solve::Arc,
                    2 => Solve::Fraction(f),
                    _ => Solve::Spring { stiffness: f, damping: f },
                };
                r.throw(if s { Side::A } else { Side::B }, v, l, solve)
            }
        };
        if res.is_err() {
            prop_assert_eq!(*r, before, "a rejected call changed the rope");
        }
        prop_assert!(in_domain(r.a(), r.b(), *r));
        // every rope the API makes is one a snapshot check accepts
        prop_assert!(r.is_sound(), "the API made a rope that is not sound: {:?}", r);
    }};
}

proptest! {
    #[test]
    fn random_calls_never_panic_and_rejections_change_nothing(
        a in vec2(), b in vec2(), len in fx(), calls in prop::collection::vec(call(), 1..120)
    ) {
        let cfg = Config::rigid().with_gravity(Vec2::new(Fx::ZERO, Fx::from_bits(16384)));
        if let (Ok(mut r), Ok(mut e)) = (R::new(End::free(a), End::free(b), len, cfg), E::new(End::free(a), End::free(b), len, cfg)) {
            for c in &calls {
                apply!(r, c);
                apply!(e, c);
            }
        }
    }

    /// Once nothing drives the ends (no gravity, a rigid solve, friction),
    /// each solve removes the excess up to the inverse's relative error
    /// (3.82e-6) plus rounding, and the excess decays to a few ulp.
    #[test]
    fn excess_decays_when_undriven(
        ax in -2000i32..2000, ay in -2000i32..2000, bx in -2000i32..2000, by in -2000i32..2000,
        len in 1i32..3000, lock in any::<bool>()
    ) {
        let a = if lock { End::locked(Vec2::from_ints(ax, ay)) } else { End::free(Vec2::from_ints(ax, ay)) };
        let b = End::free(Vec2::from_ints(bx, by));
        let mut r = E::new(a, b, Fx::from_int(len), Config::rigid().with_friction(Fx::from_ratio(9, 10))).unwrap();
        for _ in 0..400 {
            r.advance();
            let pre = r.excess().max(Fx::ZERO).to_bits() as f64;
            r.constrain();
            let post = r.excess().max(Fx::ZERO).to_bits() as f64;
            prop_assert!(post <= pre * 3.82e-6 + 4.0, "{} ulp left of {}", post, pre);
        }
        prop_assert!(r.excess() <= Fx::from_bits(4), "{:?}", r.excess());
    }
}

/// A coordinate anywhere in the domain, the edges and zero seeded.
fn coord() -> impl Strategy<Value = Fx> {
    let lim = POS_LIMIT.to_bits();
    prop_oneof![
        (-lim..=lim).prop_map(Fx::from_bits),
        prop::sample::select(vec![-lim, -lim + 1, -1, 0, 1, lim - 1, lim]).prop_map(Fx::from_bits),
    ]
}

fn domain_vec() -> impl Strategy<Value = Vec2<Fx>> {
    (coord(), coord()).prop_map(|(x, y)| Vec2::new(x, y))
}

proptest! {
    /// The plain frame (Rigid or Arc, gravity at most) does its arithmetic
    /// unchecked where the domain invariant proves it cannot overflow:
    /// positions and previous positions anywhere in the domain (so
    /// velocities up to 2¹⁵ px a frame), points at its edges, any lock
    /// pattern, the largest gravity. This build has overflow checks on, so
    /// a broken invariant panics here; the ends stay in the domain.
    #[test]
    fn plain_frame_unchecked_arithmetic_holds_at_the_domain_edges(
        a in domain_vec(), a_prev in domain_vec(), b in domain_vec(), b_prev in domain_vec(),
        points in prop::collection::vec(domain_vec(), 0..3),
        len in 1i32..=32767, arc in any::<bool>(), gravity in any::<bool>(), gx in -64i32..=64, gy in -64i32..=64,
        lock_a in any::<bool>(), lock_b in any::<bool>(), split in any::<bool>(),
    ) {
        let solve = if arc { Solve::Arc } else { Solve::Rigid };
        let mut cfg = Config::default().with_solve(solve);
        if gravity {
            cfg = cfg.with_gravity(Vec2::new(Fx::from_int(gx), Fx::from_int(gy)));
        }
        let end = |p: Vec2<Fx>, prev: Vec2<Fx>, locked: bool| {
            if locked { End::locked(p) } else { End::free(p).with_velocity(p - prev) }
        };
        for_each_metric(end(a, a_prev, lock_a), end(b, b_prev, lock_b), Fx::from_int(len), cfg, &points, split)?;
    }
}

fn for_each_metric(
    a: End<Fx>,
    b: End<Fx>,
    len: Fx,
    cfg: Config<Fx>,
    points: &[Vec2<Fx>],
    split: bool,
) -> Result<(), TestCaseError> {
    fn run<M: umirope::Metric, Rc: umirope::Recip>(
        a: End<Fx>,
        b: End<Fx>,
        len: Fx,
        cfg: Config<Fx>,
        points: &[Vec2<Fx>],
        split: bool,
    ) -> Result<(), TestCaseError> {
        let rope = Rope::<Fx, M, Rc, 4>::new(a, b, len, cfg);
        prop_assume!(rope.is_ok(), "a rope the core accepts");
        let Ok(mut r) = rope else { return Ok(()) };
        for &p in points {
            let _ = r.push_back(p);
        }
        for _ in 0..40 {
            if split {
                r.advance();
                r.constrain();
            } else {
                r.step();
            }
            prop_assert!(in_domain(r.a(), r.b(), ()));
        }
        Ok(())
    }
    run::<umirope::MagnitudeFolded<256>, umirope::FoldedLut<256>>(a, b, len, cfg, points, split)?;
    run::<umirope::Magnitude, Lut<256, 1>>(a, b, len, cfg, points, split)?;
    run::<umirope::MagnitudeLut<16, 0>, Lut<16, 0>>(a, b, len, cfg, points, split)?;
    run::<Manhattan, umirope::IntTable<256>>(a, b, len, cfg, points, split)?;
    run::<umirope::Octagonal, umirope::FoldedLut<256>>(a, b, len, cfg, points, split)
}

/// Something a caller does to a rope between frames, for
/// [`constrain_held_is_constrain`]: each can make a `HeldLengths` entry stale.
#[derive(Clone, Copy, Debug)]
enum Between {
    Nothing,
    MoveEnd(bool, Vec2<Fx>),
    Lock(bool, bool),
    PushFront(Vec2<Fx>),
    PushBack(Vec2<Fx>),
    PopFront,
    PopBack,
}

fn between() -> impl Strategy<Value = Between> {
    prop_oneof![
        6 => Just(Between::Nothing),
        1 => (any::<bool>(), domain_vec()).prop_map(|(a, p)| Between::MoveEnd(a, p)),
        1 => (any::<bool>(), any::<bool>()).prop_map(|(a, l)| Between::Lock(a, l)),
        1 => domain_vec().prop_map(Between::PushFront),
        1 => domain_vec().prop_map(Between::PushBack),
        1 => Just(Between::PopFront),
        1 => Just(Between::PopBack),
    ]
}

proptest! {
    /// `Rope::constrain_held` is `Rope::constrain` bit for bit, whatever
    /// the caller does between frames (moving, locking and freeing ends,
    /// pushing and popping points), with one `HeldLengths` kept throughout:
    /// every metric, both solves, ends anywhere in the domain.
    #[test]
    fn constrain_held_is_constrain(
        a in domain_vec(), b in domain_vec(), points in prop::collection::vec(domain_vec(), 0..3),
        len in 1i32..=32767, arc in any::<bool>(), lock_a in any::<bool>(), lock_b in any::<bool>(),
        calls in prop::collection::vec(between(), 1..40),
    ) {
        fn run<M: umirope::Metric, Rc: umirope::Recip>(
            a: End<Fx>, b: End<Fx>, len: Fx, cfg: Config<Fx>, points: &[Vec2<Fx>], calls: &[Between],
        ) -> Result<(), TestCaseError> {
            let rope = Rope::<Fx, M, Rc, 4>::new(a, b, len, cfg);
            prop_assume!(rope.is_ok(), "a rope the core accepts");
            let Ok(mut plain) = rope else { return Ok(()) };
            for &p in points {
                let _ = plain.push_back(p);
            }
            let (mut held_rope, mut held) = (plain, umirope::rope::HeldLengths::default());
            for &call in calls {
                for r in [&mut plain, &mut held_rope] {
                    let side = |a: bool| if a { Side::A } else { Side::B };
                    let _ = match call {
                        Between::Nothing => Ok(()),
                        Between::MoveEnd(a, p) => r.set_end(side(a), End { pos: p, ..*r.end(side(a)) }),
                        Between::Lock(a, l) => {
                            r.set_locked(side(a), l);
                            Ok(())
                        }
                        Between::PushFront(p) => r.push_front(p),
                        Between::PushBack(p) => r.push_back(p),
                        Between::PopFront => r.pop_front().map(|_| ()),
                        Between::PopBack => r.pop_back().map(|_| ()),
                    };
                }
                plain.advance();
                plain.constrain();
                held_rope.advance();
                held_rope.constrain_held(&mut held);
                prop_assert_eq!(held_rope, plain);
            }
            Ok(())
        }
        let cfg = Config::default()
            .with_solve(if arc { Solve::Arc } else { Solve::Rigid })
            .with_gravity(Vec2::new(Fx::ZERO, Fx::from_bits(1 << 14)));
        let end = |p: Vec2<Fx>, locked: bool| if locked { End::locked(p) } else { End::free(p) };
        let (a, b, len) = (end(a, lock_a), end(b, lock_b), Fx::from_int(len));
        run::<umirope::MagnitudeFolded<256>, umirope::FoldedLut<256>>(a, b, len, cfg, &points, &calls)?;
        run::<umirope::Magnitude, Lut<256, 1>>(a, b, len, cfg, &points, &calls)?;
        run::<umirope::MagnitudeLut<16, 0>, Lut<16, 0>>(a, b, len, cfg, &points, &calls)?;
        run::<Manhattan, umirope::IntTable<256>>(a, b, len, cfg, &points, &calls)?;
        run::<umirope::Octagonal, umirope::FoldedLut<256>>(a, b, len, cfg, &points, &calls)?;
    }
}
