//! The `compact` feature's frames against the default build's, in one
//! build: the functions the `compact` build dispatches to (one copy that
//! reads the plan's bits at run time: `plain_any`, `verlet_any`,
//! `solve_any`; the full frame's `advance_full_compact` and
//! `constrain_full_compact`) are compiled into the unit tests too, and
//! each must leave a rope exactly as the default build's copy for its
//! plan does (`step`, `advance`, `constrain`, the full frame's two
//! dispatches), for every variant, on ropes anywhere in the domain: ends
//! at its edges (the clamped frame), ends flung apart (the solve at an
//! eighth of the size), any lock pattern, points or none, and every
//! effect. A substepped frame runs the full frame's two dispatches once a
//! substep, so it is covered by theirs.

extern crate std;

use proptest::prelude::*;
use std::vec;

use super::*;
use crate::Variant;

const LIM: i32 = POS_LIMIT.to_bits();

/// A coordinate of the domain, its edges and the middle seeded.
fn coord() -> impl Strategy<Value = i32> {
    prop_oneof![
        4 => -LIM..=LIM,
        2 => -(400 << 16)..=(400 << 16),
        1 => prop::sample::select(vec![-LIM, -LIM + 1, -1, 0, 1, LIM - 1, LIM]),
    ]
}

fn point() -> impl Strategy<Value = Vec2<Fx>> {
    (coord(), coord()).prop_map(|(x, y)| Vec2::new(Fx::from_bits(x), Fx::from_bits(y)))
}

/// An end: anywhere, moving at any speed that keeps `prev` in the domain,
/// or near its position.
fn end() -> impl Strategy<Value = End<Fx>> {
    let near = (point(), -(8i32 << 16)..=(8 << 16), -(8i32 << 16)..=(8 << 16)).prop_map(|(p, dx, dy)| {
        let prev = Vec2::new(
            Fx::from_bits((p.x.to_bits() + dx).clamp(-LIM, LIM)),
            Fx::from_bits((p.y.to_bits() + dy).clamp(-LIM, LIM)),
        );
        (p, prev)
    });
    (prop_oneof![near, (point(), point())], any::<bool>()).prop_map(|((pos, prev), locked)| End { pos, prev, locked })
}

/// A number in `[0, 1]` as 16.16 bits, its ends seeded.
fn unit() -> impl Strategy<Value = Fx> {
    prop_oneof![0i32..=1 << 16, prop::sample::select(vec![0, 1, 1 << 15, (1 << 16) - 1, 1 << 16])]
        .prop_map(Fx::from_bits)
}

fn config() -> impl Strategy<Value = Config<Fx>> {
    let solve = prop_oneof![
        3 => Just(Some(Solve::Arc)),
        3 => Just(Some(Solve::Rigid)),
        1 => unit().prop_map(|f| Some(Solve::Fraction(f.max(Fx::EPSILON)))),
        1 => (unit(), unit()).prop_map(|(k, c)| Some(Solve::Spring { stiffness: k.max(Fx::EPSILON), damping: c })),
        1 => Just(None),
    ];
    let gravity = prop::option::of((-(64 << 16)..=(64 << 16), -(64 << 16)..=(64 << 16)))
        .prop_map(|g| g.map(|(x, y)| Vec2::new(Fx::from_bits(x), Fx::from_bits(y))));
    let reel = prop::option::weighted(0.2, (-(256 << 16)..=(256 << 16), 1i32..=32767 << 16, 1i32..=32767 << 16))
        .prop_map(|r| {
            r.map(|(rate, a, b)| Reel {
                rate: Fx::from_bits(rate),
                min: Fx::from_bits(a.min(b)),
                max: Fx::from_bits(a.max(b)),
            })
        });
    (solve, gravity, prop::option::weighted(0.2, unit()), reel, prop::option::weighted(0.1, 1u8..=SUBSTEPS_LOG2_MAX))
        .prop_map(|(solve, gravity, friction, reel, substeps_log2)| Config {
            gravity,
            friction,
            solve,
            reel,
            substeps_log2,
        })
}

/// The set length: short, any, or at the longest.
fn length() -> impl Strategy<Value = Fx> {
    prop_oneof![1i32..=32767 << 16, 1i32..=(200 << 16), prop::sample::select(vec![1, 1 << 16, 32767 << 16])]
        .prop_map(Fx::from_bits)
}

/// Steps `rope` for `frames` frames by the default build's frame, and at
/// each frame checks that the `compact` build's functions leave the rope
/// the default build's do: the whole frame, each of its halves.
fn same_as_compact<M: Metric, R: Recip>(mut rope: Rope<Fx, M, R, 4>, frames: usize) -> Result<(), TestCaseError> {
    for frame in 0..frames {
        let full = rope.plan.has(Plan::FULL);
        let (mut default, mut compact) = (rope, rope);
        if full {
            default.advance_full_dispatch();
            compact.advance_full_compact();
            prop_assert_eq!(default, compact, "frame {}: full advance, {}", frame, M::NAME);
            default.constrain_full_dispatch();
            compact.constrain_full_compact();
            prop_assert_eq!(default, compact, "frame {}: full solve, {}", frame, M::NAME);
        } else {
            default.step();
            if rope.plan.0 & (Plan::A | Plan::B) != 0 {
                compact.plain_any();
            }
            prop_assert_eq!(default, compact, "frame {}: plain frame, plan {:#x}, {}", frame, rope.plan.0, M::NAME);
            let (mut default, mut compact) = (rope, rope);
            default.advance();
            compact.verlet_any();
            prop_assert_eq!(default, compact, "frame {}: plain advance, plan {:#x}, {}", frame, rope.plan.0, M::NAME);
            default.constrain();
            compact.solve_any();
            prop_assert_eq!(default, compact, "frame {}: plain solve, plan {:#x}, {}", frame, rope.plan.0, M::NAME);
        }
        rope.step();
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    /// Every variant, any rope the API takes: the `compact` build's frame
    /// leaves the bits the default build's does, frame after frame.
    #[test]
    fn the_compact_frames_are_the_default_ones(
        a in end(), b in end(), len in length(), cfg in config(),
        points in prop::collection::vec(point(), 0..=3),
    ) {
        for v in Variant::ALL {
            with_variant!(v, M, R => {
                let Ok(mut rope) = Rope::<Fx, M, R, 4>::new(a, b, len, cfg) else { return Ok(()) };
                for &p in &points {
                    // a point that would make the interior too long is refused
                    let _ = rope.push_back(p);
                }
                same_as_compact(rope, 16)?;
            });
        }
    }
}

/// The property's corners by hand: ends at opposite corners (the long-path
/// solve), an end at the domain's edge moving out (the clamped frame), both
/// ends free, locked and one of each, with points and without.
#[test]
fn the_compact_frames_are_the_default_ones_at_the_corners() {
    let p = |x: i32, y: i32| Vec2::new(Fx::from_bits(x), Fx::from_bits(y));
    let g = Vec2::new(Fx::from_int(64), Fx::from_int(-64));
    let ends = [
        (End::free(p(-LIM, -LIM)), End::free(p(LIM, LIM))),
        (End::locked(p(0, 0)), End { pos: p(LIM, LIM), prev: p(-LIM, -LIM), locked: false }),
        (End { pos: p(-LIM, 0), prev: p(LIM, 0), locked: false }, End::locked(p(LIM, 0))),
        (End::locked(p(-LIM, 0)), End::locked(p(LIM, 0))),
    ];
    let cfgs = [
        Config::default().with_solve(Solve::Arc).with_gravity(g),
        Config::rigid(),
        Config::default().with_solve(Solve::Fraction(Fx::from_bits(1 << 15))).with_friction(Fx::from_bits(3 << 14)),
        Config::default().with_solve(Solve::Spring { stiffness: Fx::ONE, damping: Fx::ONE }).with_gravity(g),
        Config::default().with_solve(Solve::Arc).with_substeps_log2(SUBSTEPS_LOG2_MAX),
    ];
    for v in Variant::ALL {
        with_variant!(v, M, R => {
            for (a, b) in ends {
                for cfg in cfgs {
                    for points in [&[][..], &[p(0, 0)], &[p(LIM, -LIM), p(-LIM, LIM)]] {
                        for len in [Fx::ONE, LENGTH_MAX] {
                            let mut rope = Rope::<Fx, M, R, 4>::new(a, b, len, cfg).expect("in range");
                            for &q in points {
                                let _ = rope.push_back(q);
                            }
                            same_as_compact(rope, 24).unwrap();
                        }
                    }
                }
            }
        });
    }
}
