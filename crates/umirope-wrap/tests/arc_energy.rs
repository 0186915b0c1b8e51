//! The `Arc` solve keeps a swing's energy while the rope wraps: a
//! frictionless pendulum on cycloid cheeks (Huygens' isochronous pendulum,
//! the cheeks polygonised into many small corners) swings at large
//! amplitude for 50 periods with its energy within 0.1% and its period
//! within 0.05% of the ideal cycloid's, `2π√(L/g)` whatever the amplitude
//! (measured: energy 0.99996 and 0.99962 at rises of 40 and 48 px, periods
//! 125.640 and 125.620 frames for 125.664).
//!
//! Before the layer made the solve's step itself on frames where a wrap or
//! an unwrap moved the pivot (`WrapRope::constrain`), the same swings
//! gained 1.5% (rise 40 px) and 4.6% (rise 48 px) over 50 periods: the
//! core pulls an end along `pivot − prev` with the pivot measured after the
//! frame's wraps, which is no longer the direction the end's velocity was
//! perpendicular to at the start of the frame, and its multiplier
//! `share/|d|` assumes the pull runs along the segment.

mod common;

use umirope::{Config, End, Fx, FxRope, Solve, Vec2, fx};
use umirope_wrap::{Event, Scenery, Shape, WrapRope};

fn f(x: Fx) -> f64 {
    f64::from(x.to_bits()) / 65536.0
}

/// 16.16 from f64, rounded (test data only).
fn q(x: f64) -> Fx {
    Fx::from_bits((x * 65536.0).round() as i32)
}

/// `L = 4a`, `g`, and the cheeks' generating circle's radius `a` (px).
const A: f64 = 25.0;
const L: i32 = 100;
const PERIODS: u32 = 50;

/// The two cheeks from the pivot at the origin (y down), each the cycloid
/// `(±a(θ − sin θ), a(1 − cos θ))`, `θ ∈ [0, π]`, as a polyline of `n`
/// segments: every vertex but the cusp is a corner the rope can wrap.
fn cheeks(n: usize) -> Vec<Shape> {
    let side = |s: f64| {
        let points = (0..=n)
            .map(|k| {
                let t = std::f64::consts::PI * k as f64 / n as f64;
                Vec2::new(q(s * A * (t - t.sin())), q(A * (1.0 - t.cos())))
            })
            .collect();
        Shape::Polyline { points, closed: false }
    };
    vec![side(1.0), side(-1.0)]
}

/// What a swing measured: the rise at each turn on the right (px above
/// the lowest point `L`), the frames of those turns, and the most wrap
/// points the rope held.
struct Swing {
    rises: Vec<f64>,
    turns: Vec<u32>,
    most_points: usize,
}

impl Swing {
    /// The mean rise of the last five turns over that of the first five
    /// (one turn's rise is sampled to a frame, ±0.1 px).
    fn energy(&self) -> f64 {
        let n = self.rises.len();
        self.rises[n - 5..].iter().sum::<f64>() / self.rises[..5].iter().sum::<f64>()
    }
    fn period(&self) -> f64 {
        let n = self.turns.len() - 1;
        f64::from(self.turns[n] - self.turns[0]) / n as f64
    }
}

/// The bob hangs at rest at the lowest point and is kicked sideways at
/// `v0` px/frame; `Arc` solve, g = 0.25 px/frame², no friction.
fn swing(shapes: &[Shape], v0: f64) -> Swing {
    let parry = Scenery::new(shapes.to_vec()).unwrap();
    let cfg = Config::rigid().with_gravity(Vec2::new(Fx::ZERO, fx!(0.25))).with_solve(Solve::Arc);
    let bob = End::free(Vec2::from_ints(0, L)).with_velocity(Vec2::new(q(v0), Fx::ZERO));
    let rope = FxRope::<128>::new(End::locked(Vec2::ZERO), bob, Fx::from_int(L), cfg).unwrap();
    let start = WrapRope::try_new(rope).unwrap();
    common::with_array(shapes, 4, |array| {
        let (mut on_parry, mut on_array) = (start, start);
        let mut s = Swing { rises: vec![], turns: vec![], most_points: 0 };
        let mut last_vx = v0;
        for frame in 1..=126 * (PERIODS + 1) {
            on_parry.step(&parry, |e| assert!(!matches!(e, Event::Refused { .. } | Event::Budget { .. }), "{e:?}"));
            on_array.step(array, |_| {});
            assert_eq!(on_parry, on_array, "frame {frame}: the same on both sceneries");
            s.most_points = s.most_points.max(on_parry.rope().points().len());
            let b = on_parry.rope().b();
            let vx = f(b.pos.x - b.prev.x);
            if last_vx > 0.0 && vx < 0.0 {
                s.rises.push(f64::from(L) - f(b.pos.y));
                s.turns.push(frame);
            }
            if vx != 0.0 {
                last_vx = vx;
            }
        }
        s
    })
    .unwrap()
}

#[test]
fn arc_keeps_the_energy_of_a_pendulum_wrapping_on_cycloid_cheeks() {
    let ideal = 2.0 * std::f64::consts::PI * (f64::from(L) / 0.25).sqrt();
    // rises of about 40 and 48 px: 80% and 96% of the cheeks' height 2a,
    // the free part of the rope down to a few px at the turns
    for v0 in [4.5, 4.9] {
        let s = swing(&cheeks(64), v0);
        let (energy, period) = (s.energy(), s.period());
        println!(
            "v0 = {v0}: rise {:.2} px → {:.2} px over {} periods (energy {energy:.5}), period {period:.3} frames \
             (ideal {ideal:.3}), up to {} wrap points",
            s.rises[0],
            s.rises[s.rises.len() - 1],
            s.turns.len() - 1,
            s.most_points
        );
        assert!(s.rises[0] > 39.0 && s.most_points > 40, "it swings high, wrapped on many corners");
        assert!(s.turns.len() > usize::try_from(PERIODS).unwrap(), "{} periods", s.turns.len() - 1);
        // measured: 0.99996 and 0.99962 (1.01469 and 1.04573 before)
        assert!((energy - 1.0).abs() < 0.001, "energy kept: {energy}");
        // measured: 125.640 and 125.620 frames for 125.664
        assert!((period / ideal - 1.0).abs() < 0.0005, "period {period} vs {ideal}");
    }
}
