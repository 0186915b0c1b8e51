//! Random sequences of rope API calls on 16.16 ropes of every variant
//! (each row of `umirope::Variant::ALL`, through `with_variant!`), with the
//! harness's capacity, every solve and substeps, and the long-rope states
//! (ends flung to opposite corners at the largest velocities). After every
//! call: nothing panicked, positions are in the domain, a rejected call
//! changed nothing, the cached interior length is the sum of its segments,
//! an end read back is accepted and changes nothing, and the points compare
//! and hash equal to a fresh deque of the same points.
#![no_main]

use std::hash::{DefaultHasher, Hash, Hasher};

use arbitrary::Arbitrary;
use libfuzzer_sys::fuzz_target;
use umirope::rope::POS_LIMIT;
use umirope::{Config, End, Fx, Metric, NoOps, Points, Recip, Reel, Rope, Side, Solve, Variant, Vec2, with_variant};
use umirope_harness::backend::CAPACITY;

#[derive(Arbitrary, Debug, Clone, Copy)]
enum Call {
    Step,
    Advance,
    Constrain,
    Steps(u8),
    PushFront(i32, i32),
    PushBack(i32, i32),
    PopFront,
    PopBack,
    SetLength(i32),
    SetEnd(bool, i32, i32, i32, i32, bool),
    /// An end at a corner of the domain, moving at the largest velocity
    /// toward the opposite one (the long-rope states).
    Fling(bool, bool, bool),
    SetConfig {
        gravity: Option<(i32, i32)>,
        friction: Option<i32>,
        solve: u8,
        a: i32,
        b: i32,
        reel: Option<(i32, i32, i32)>,
        substeps: Option<u8>,
    },
    Reel(i32),
    Lock(bool, bool),
}

#[derive(Arbitrary, Debug)]
struct Input {
    variant: u8,
    a: (i32, i32),
    b: (i32, i32),
    len: i32,
    calls: Vec<Call>,
}

fn v(x: i32, y: i32) -> Vec2<Fx> {
    Vec2::new(Fx::from_bits(x), Fx::from_bits(y))
}

fn hash_of<T: Hash>(t: &T) -> u64 {
    let mut h = DefaultHasher::new();
    t.hash(&mut h);
    h.finish()
}

fn side(s: bool) -> Side {
    if s { Side::A } else { Side::B }
}

fn check<M: Metric, R: Recip>(r: &mut Rope<Fx, M, R, CAPACITY>) {
    for e in [r.a(), r.b()] {
        for c in [e.pos.x, e.pos.y, e.prev.x, e.prev.y] {
            assert!(c.abs() <= POS_LIMIT, "a position left the domain: {e:?}");
        }
    }
    // the cached interior is the sum of its segments, exactly: push and pop
    // add and subtract the same 16.16 values, and it never saturates
    let pts: Vec<Vec2<Fx>> = r.points().iter().collect();
    let sum = pts.windows(2).fold(Fx::ZERO, |s, w| s + M::length(w[1] - w[0], &mut NoOps));
    assert_eq!(r.interior_length(), sum, "the interior length drifted");
    assert!(sum <= umirope::rope::LENGTH_MAX);
    // equal contents compare and hash equal, whatever the ring's layout
    let mut fresh = Points::<Vec2<Fx>, CAPACITY>::new();
    for &p in &pts {
        fresh.push_back(p).unwrap();
    }
    assert_eq!(*r.points(), fresh);
    assert_eq!(hash_of(r.points()), hash_of(&fresh));
    // an end read back is accepted and changes nothing
    for s in [Side::A, Side::B] {
        let before = *r;
        let e = *r.end(s);
        assert_eq!(r.set_end(s, e), Ok(()), "an end read back was refused");
        assert_eq!(*r, before);
        assert_eq!(hash_of(r), hash_of(&before));
        let rebuilt = End { locked: e.locked, ..End::free(e.pos).with_velocity(e.velocity()) };
        assert_eq!(rebuilt, e, "pos − velocity is not prev");
    }
}

fn run<M: Metric, R: Recip>(input: &Input) {
    let cfg = Config::rigid().with_gravity(v(0, 16384));
    let Ok(mut r) = Rope::<Fx, M, R, CAPACITY>::new(
        End::free(v(input.a.0, input.a.1)),
        End::free(v(input.b.0, input.b.1)),
        Fx::from_bits(input.len),
        cfg,
    ) else {
        return;
    };
    check(&mut r);
    for &c in input.calls.iter().take(256) {
        let before = r;
        let res = match c {
            Call::Step => Ok(r.step()),
            Call::Advance => Ok(r.advance()),
            Call::Constrain => Ok(r.constrain()),
            Call::Steps(n) => {
                for _ in 0..n % 32 {
                    r.step();
                }
                Ok(())
            }
            Call::PushFront(x, y) => r.push_front(v(x, y)),
            Call::PushBack(x, y) => r.push_back(v(x, y)),
            Call::PopFront => r.pop_front().map(|_| ()),
            Call::PopBack => r.pop_back().map(|_| ()),
            Call::SetLength(l) => r.set_length(Fx::from_bits(l)),
            Call::SetEnd(s, x, y, vx, vy, locked) => {
                let e = if locked { End::locked(v(x, y)) } else { End::free(v(x, y)).with_velocity(v(vx, vy)) };
                r.set_end(side(s), e)
            }
            Call::Fling(s, sx, sy) => {
                let lim = POS_LIMIT.to_bits();
                let c = |b: bool| if b { lim } else { -lim };
                // at a corner, `prev` at the opposite one: moving at 2¹⁵ px a frame
                let e = End { pos: v(c(sx), c(sy)), prev: v(c(!sx), c(!sy)), locked: false };
                r.set_end(side(s), e)
            }
            Call::SetConfig { gravity, friction, solve, a, b, reel, substeps } => {
                let solve = match solve % 5 {
                    0 => None,
                    1 => Some(Solve::Rigid),
                    2 => Some(Solve::Arc),
                    3 => Some(Solve::Fraction(Fx::from_bits(a))),
                    _ => Some(Solve::Spring { stiffness: Fx::from_bits(a), damping: Fx::from_bits(b) }),
                };
                let mut c = Config::default();
                c.gravity = gravity.map(|(x, y)| v(x, y));
                c.friction = friction.map(Fx::from_bits);
                c.solve = solve;
                c.reel = reel.map(|(rate, min, max)| Reel {
                    rate: Fx::from_bits(rate),
                    min: Fx::from_bits(min),
                    max: Fx::from_bits(max),
                });
                c.substeps_log2 = substeps;
                r.set_config(c)
            }
            Call::Reel(x) => r.set_reel_rate(Fx::from_bits(x)),
            Call::Lock(s, l) => Ok(r.set_locked(side(s), l)),
        };
        if res.is_err() {
            assert_eq!(r, before, "a rejected call changed the rope");
        }
        if let Some(reel) = r.config().reel {
            assert!(reel.min <= r.length() && r.length() <= reel.max, "the set length left the reel's limits");
        }
        check(&mut r);
    }
}

fuzz_target!(|input: Input| {
    let variant = Variant::ALL[usize::from(input.variant) % Variant::ALL.len()];
    with_variant!(variant, M, R => run::<M, R>(&input));
});
