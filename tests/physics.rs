//! Analytic physics, for the f64 reference and the 16.16 core alike: the
//! small-amplitude pendulum period, a rope that never pushes, and a locked
//! end that never moves — on the asset scenes the CLI runs.

use umirope::Fx;
use umirope_harness::backend::Snapshot;
use umirope_harness::measure::swing::{self, mean_period};
use umirope_harness::scene::{load, scenes_dir};
use umirope_harness::sim::{run, run_reference};
use umirope_harness::spec::Scene;

fn scene(file: &str) -> Scene {
    load(scenes_dir().join(file)).expect("loads")
}

/// The mean period of rope 0's swing over its first `n` periods.
fn measured_period(frames: &[Vec<Snapshot>], n: usize) -> f64 {
    mean_period(frames, 0, n).unwrap_or_else(|| panic!("swung fewer than {n} periods"))
}

/// `2π√(L/g) · (1 + θ₀²/16 + 11θ₀⁴/3072)` for rope 0 of `scene`.
fn pendulum_period(scene: &Scene) -> f64 {
    let r = &scene.ropes[0];
    let (dx, dy) = (r.b.pos[0] - r.a.pos[0], r.b.pos[1] - r.a.pos[1]);
    swing::pendulum_period(r.length, scene.gravity[1], dx.atan2(dy))
}

/// The pendulum keeps its period within 0.5% of the formula, in the
/// reference and in 16.16, over 4 periods: at 5° with the source
/// material's rigid solve, at 30° with the energy-faithful arc solve (the
/// rigid one damps a wide swing too fast for its period to stay put).
#[test]
fn pendulum_period_within_half_a_percent() {
    for file in ["pendulum_small.ron", "pendulum_wide.ron"] {
        let s = scene(file);
        let want = pendulum_period(&s);
        let reference = measured_period(&run_reference(&s, s.frames), 4);
        let fixed = measured_period(&run::<Fx>(&s, s.frames).expect("builds"), 4);
        println!("{file}: formula {want:.3}, reference {reference:.3}, 16.16 {fixed:.3} frames");
        for got in [reference, fixed] {
            assert!((got / want - 1.0).abs() <= 0.005, "{file}: {got} vs {want}");
        }
    }
}

/// A slack rope exerts nothing: a rope much longer than the distance between
/// its ends, under gravity, lets both ends fall exactly as free particles
/// (`y(n) = y₀ + g·n(n+1)/2`), in the reference and, bit for bit, in 16.16.
#[test]
fn a_slack_rope_never_pushes() {
    let mut s = scene("pendulum_small.ron");
    s.ropes[0].a.locked = false;
    s.ropes[0].length = 1000.0;
    let g = s.gravity[1];
    let frames = 40;
    let y0 = s.ropes[0].b.pos[1];
    let fixed = run::<Fx>(&s, frames).expect("builds");
    let reference = run_reference(&s, frames);
    let y0q = (y0 * 65536.0).round() / 65536.0;
    // state 0 is the start, state n is after n frames
    for n in 1..=frames as usize {
        let k = n as f64;
        let free = y0 + g * k * (k + 1.0) / 2.0;
        assert!((reference[n][0].b[1] - free).abs() < 1e-9, "frame {n}");
        assert_eq!(fixed[n][0].b[1], y0q + g * k * (k + 1.0) / 2.0, "frame {n}");
    }
}

/// A locked end never moves, on every asset scene, in both.
#[test]
fn locked_ends_never_move_on_any_scene() {
    for path in umirope_harness::scene::asset_scenes().expect("scenes") {
        let s = load(&path).expect("loads");
        let fixed = run::<Fx>(&s, 600).expect("builds");
        let reference = run_reference(&s, 600);
        for (i, spec) in s.ropes.iter().enumerate() {
            // a carried end (`drive`) is locked but moved by the hand carrying it
            let carried = |side| spec.drive.as_ref().is_some_and(|d| d.side == side);
            let a_fixed = spec.a.locked && !carried(umirope_harness::spec::SideSpec::A);
            let b_fixed = spec.b.locked && !carried(umirope_harness::spec::SideSpec::B);
            for frames in [&fixed, &reference] {
                for f in frames.iter() {
                    if a_fixed {
                        assert!((f[i].a[0] - spec.a.pos[0]).abs() <= 1.0 / 131072.0, "{}: A moved", path.display());
                        assert!((f[i].a[1] - spec.a.pos[1]).abs() <= 1.0 / 131072.0);
                    }
                    if b_fixed {
                        assert!((f[i].b[0] - spec.b.pos[0]).abs() <= 1.0 / 131072.0, "{}: B moved", path.display());
                    }
                }
            }
        }
    }
}
