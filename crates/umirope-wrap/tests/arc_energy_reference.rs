//! The f64 reference's `Arc` keeps a wrapping swing's energy as the wrap
//! layer's does: the pendulum of `arc_energy.rs` (frictionless, on cycloid
//! cheeks of 64 corners each, kicked from rest at the lowest point) run on
//! both, from the same 16.16 constants, for 50 periods.
//!
//! Each run's energy is the mean rise of its last five turns over that of
//! its first five. The two must agree to `DRIFT_AGREE` (3e-4: under a
//! third of `arc_energy.rs`'s 0.1% bound on the layer's own drift, and a
//! fiftieth of the gain this test exists to catch), and the reference's own
//! drift must be inside that same 0.1%.
//!
//! Measured (this test prints it), at rises of 40 and 48 px: the layer
//! 0.999960 and 0.999625, the reference 0.999990 and 0.999791 (apart by
//! 3.0e-5 and 1.7e-4). Before the reference made the `Arc` step along the
//! start-of-frame direction on a frame whose wraps moved the pivot
//! (`RefRope::arc_step_from`), it gained as the layer once did: 1.015656
//! and 1.045860.

use glam::DVec2;
use umirope::{Config, End, Fx, FxRope, Solve, Vec2};
use umirope_reference::{RefEnd, RefMetric, RefRope, RefScenery, RefShape, RefSolve, RefWrapRope};
use umirope_wrap::{Event, Scenery, Shape, WrapRope};

/// How far the two runs' energies may part (fraction of the energy).
const DRIFT_AGREE: f64 = 3e-4;

/// `L = 4a`, and the cheeks' generating circle's radius `a` (px).
const A: f64 = 25.0;
const L: i32 = 100;
const G: f64 = 0.25;
const PERIODS: u32 = 50;

fn f(x: Fx) -> f64 {
    f64::from(x.to_bits()) / 65536.0
}

/// 16.16 from f64, rounded (test data only).
fn q(x: f64) -> Fx {
    Fx::from_bits((x * 65536.0).round() as i32)
}

/// The two cheeks from the pivot at the origin (y down), each the cycloid
/// `(±a(θ − sin θ), a(1 − cos θ))`, `θ ∈ [0, π]`, as `n` segments, in 16.16.
fn cheeks(n: usize) -> Vec<Vec<Vec2<Fx>>> {
    let side = |s: f64| {
        (0..=n)
            .map(|k| {
                let t = std::f64::consts::PI * k as f64 / n as f64;
                Vec2::new(q(s * A * (t - t.sin())), q(A * (1.0 - t.cos())))
            })
            .collect()
    };
    vec![side(1.0), side(-1.0)]
}

/// What a swing measured: the rise at each turn on the right (px above the
/// lowest point), and the most wrap points the rope held.
#[derive(Debug)]
struct Swing {
    rises: Vec<f64>,
    most_points: usize,
}

impl Swing {
    /// The mean rise of the last five turns over that of the first five.
    fn energy(&self) -> f64 {
        let n = self.rises.len();
        self.rises[n - 5..].iter().sum::<f64>() / self.rises[..5].iter().sum::<f64>()
    }
}

/// Turns on the right: `vx` going from positive to negative.
struct Turns {
    swing: Swing,
    last_vx: f64,
}

impl Turns {
    fn new(v0: f64) -> Self {
        Self { swing: Swing { rises: vec![], most_points: 0 }, last_vx: v0 }
    }
    fn see(&mut self, vx: f64, y: f64, points: usize) {
        self.swing.most_points = self.swing.most_points.max(points);
        if self.last_vx > 0.0 && vx < 0.0 {
            self.swing.rises.push(f64::from(L) - y);
        }
        if vx != 0.0 {
            self.last_vx = vx;
        }
    }
}

const FRAMES: u32 = 126 * (PERIODS + 1);

/// The layer's swing: `Arc`, g = 0.25 px/frame², no friction, kicked at `v0`.
fn layer(cheeks: &[Vec<Vec2<Fx>>], v0: Fx) -> Swing {
    let shapes = cheeks.iter().map(|p| Shape::Polyline { points: p.clone(), closed: false }).collect();
    let scenery = Scenery::new(shapes).unwrap();
    let cfg = Config::rigid().with_gravity(Vec2::new(Fx::ZERO, q(G))).with_solve(Solve::Arc);
    let bob = End::free(Vec2::from_ints(0, L)).with_velocity(Vec2::new(v0, Fx::ZERO));
    let rope = FxRope::<128>::new(End::locked(Vec2::ZERO), bob, Fx::from_int(L), cfg).unwrap();
    let mut rope = WrapRope::try_new(rope).unwrap();
    let mut turns = Turns::new(f(v0));
    for _ in 0..FRAMES {
        rope.step(&scenery, |e| assert!(!matches!(e, Event::Refused { .. } | Event::Budget { .. }), "{e:?}"));
        let b = rope.rope().b();
        turns.see(f(b.pos.x - b.prev.x), f(b.pos.y), rope.rope().points().len());
    }
    turns.swing
}

/// The reference's swing, from the same 16.16 values.
fn reference(cheeks: &[Vec<Vec2<Fx>>], v0: Fx) -> Swing {
    let dv = |p: Vec2<Fx>| DVec2::new(f(p.x), f(p.y));
    let shapes: Vec<RefShape> = cheeks
        .iter()
        .map(|p| RefShape::Polyline { points: p.iter().copied().map(dv).collect(), closed: false })
        .collect();
    let scenery = RefScenery::new(&shapes);
    let bob = RefEnd::free(DVec2::new(0.0, f64::from(L))).with_velocity(DVec2::new(f(v0), 0.0));
    let rope = RefRope::new(RefEnd::locked(DVec2::ZERO), bob, f64::from(L), RefMetric::Magnitude)
        .with_solve(RefSolve::Arc)
        .with_gravity(DVec2::new(0.0, f(q(G))));
    let mut rope = RefWrapRope::new(rope, None, None);
    let mut turns = Turns::new(f(v0));
    for _ in 0..FRAMES {
        rope.step(&scenery);
        let b = rope.rope.b;
        turns.see(b.pos.x - b.prev.x, b.pos.y, rope.rope.points.len());
    }
    turns.swing
}

#[test]
fn the_reference_keeps_a_wrapping_arc_swings_energy_as_the_layer_does() {
    let cheeks = cheeks(64);
    for v0 in [4.5, 4.9] {
        let (fixed, exact) = (layer(&cheeks, q(v0)), reference(&cheeks, q(v0)));
        let (e_fixed, e_ref) = (fixed.energy(), exact.energy());
        println!(
            "v0 = {v0}: energy after {} turns: layer {e_fixed:.6} (rise {:.2} px, up to {} wrap points), reference \
             {e_ref:.6} over {} turns (rise {:.2} px, up to {} wrap points); apart by {:.2e}",
            fixed.rises.len(),
            fixed.rises[0],
            fixed.most_points,
            exact.rises.len(),
            exact.rises[0],
            exact.most_points,
            (e_ref - e_fixed).abs()
        );
        for s in [&fixed, &exact] {
            assert!(s.rises[0] > 39.0 && s.most_points > 40, "it swings high, wrapped on many corners: {s:?}");
            assert!(s.rises.len() > PERIODS as usize, "{} turns", s.rises.len());
        }
        assert!((e_ref - 1.0).abs() < 0.001, "the reference keeps the energy: {e_ref}");
        assert!((e_ref - e_fixed).abs() <= DRIFT_AGREE, "drifts apart: layer {e_fixed}, reference {e_ref}");
    }
}
