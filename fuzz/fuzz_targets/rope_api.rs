//! Random sequences of rope API calls on 16.16 ropes of two variants: no
//! call panics, positions stay in the domain, and a rejected call leaves
//! the rope exactly as it was.
#![no_main]

use arbitrary::Arbitrary;
use libfuzzer_sys::fuzz_target;
use umirope::rope::POS_LIMIT;
use umirope::{Config, End, Fx, Lut, Magnitude, MagnitudeLut, Metric, Octagonal, Recip, Reel, Rope, Side, Solve, Vec2};

#[derive(Arbitrary, Debug, Clone, Copy)]
enum Call {
    Step,
    Advance,
    Constrain,
    PushFront(i32, i32),
    PushBack(i32, i32),
    PopFront,
    PopBack,
    SetLength(i32),
    SetEnd(bool, i32, i32, i32, i32, bool),
    SetConfig { gravity: Option<(i32, i32)>, friction: Option<i32>, solve: u8, a: i32, b: i32, reel: Option<(i32, i32, i32)>, substeps: Option<u8> },
    Reel(i32),
    Lock(bool, bool),
}

#[derive(Arbitrary, Debug)]
struct Input {
    a: (i32, i32),
    b: (i32, i32),
    len: i32,
    calls: Vec<Call>,
}

fn v(x: i32, y: i32) -> Vec2<Fx> {
    Vec2::new(Fx::from_bits(x), Fx::from_bits(y))
}

fn run<M: Metric, R: Recip>(input: &Input) {
    let cfg = Config::rigid().with_gravity(v(0, 16384));
    let Ok(mut r) = Rope::<Fx, M, R, 8>::new(End::free(v(input.a.0, input.a.1)), End::free(v(input.b.0, input.b.1)), Fx::from_bits(input.len), cfg) else {
        return;
    };
    for &c in input.calls.iter().take(256) {
        let before = r;
        let res = match c {
            Call::Step => Ok(r.step()),
            Call::Advance => Ok(r.advance()),
            Call::Constrain => Ok(r.constrain()),
            Call::PushFront(x, y) => r.push_front(v(x, y)),
            Call::PushBack(x, y) => r.push_back(v(x, y)),
            Call::PopFront => r.pop_front().map(|_| ()),
            Call::PopBack => r.pop_back().map(|_| ()),
            Call::SetLength(l) => r.set_length(Fx::from_bits(l)),
            Call::SetEnd(side, x, y, vx, vy, locked) => {
                let e = if locked { End::locked(v(x, y)) } else { End::free(v(x, y)).with_velocity(v(vx, vy)) };
                r.set_end(if side { Side::A } else { Side::B }, e)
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
                c.reel = reel.map(|(rate, min, max)| Reel { rate: Fx::from_bits(rate), min: Fx::from_bits(min), max: Fx::from_bits(max) });
                c.substeps_log2 = substeps;
                r.set_config(c)
            }
            Call::Reel(x) => r.set_reel_rate(Fx::from_bits(x)),
            Call::Lock(side, l) => Ok(r.set_locked(if side { Side::A } else { Side::B }, l)),
        };
        if res.is_err() {
            assert_eq!(r, before, "a rejected call changed the rope");
        }
        for e in [r.a(), r.b()] {
            assert!(e.pos.x.abs() <= POS_LIMIT && e.pos.y.abs() <= POS_LIMIT);
        }
    }
}

fuzz_target!(|input: Input| {
    run::<Magnitude, Lut<256, 1>>(&input);
    run::<MagnitudeLut<16, 0>, Lut<16, 0>>(&input);
    run::<Octagonal, umirope::IntTable<256>>(&input);
});
