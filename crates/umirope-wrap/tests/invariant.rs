//! Test 1 of the issue: after every frame, no rope segment crosses the
//! inside of any shape — checked with parry against the segments
//! ([`Scenery::intersects_segment`], 1e-6 px of tolerance) and exactly on
//! the 16.16 coordinates ([`Scenery::intersects_segment_exact`], which also
//! sees a rope run straight through a wall's vertex, and the array
//! scenery's own exact test) — the wrap state is in lock-step with the
//! points and the cached interior length is exact. Each swing runs on the
//! parry scenery alone, and on both sceneries side by side (the same exact
//! end collision), which must agree event for event.
//!
//! `PROPTEST_CASES` sets the number of valid random swings each property
//! runs (CI: 2000; a degenerate swing is rejected and redrawn, and the
//! valid ones are counted). The long run is `long_run_random_swings`
//! (ignored by default): `UMIROPE_SWINGS` swings (default 100,000) drawn
//! from a fixed seed; `UMIROPE_SWINGS_FROM` replays one swing of it (the
//! swings before it are drawn, not run):
//!
//! ```text
//! UMIROPE_SWINGS=150000 cargo test --release -p umirope-wrap --test invariant -- --ignored --nocapture
//! ```
//!
//! Cases the long runs hold: a start state with the line straight through
//! a wall's vertex, wall on both sides (seen by the checks, so rejected as
//! invalid); and an end stopped a fraction of an ulp short of a wall and
//! then pulled across it by the rounding of the solve (kept out by
//! `umirope::wrap::collide::settle`,
//! `regression_the_solve_pulls_a_resting_end_across_a_wall`).

mod common;

use std::cell::Cell;

use proptest::prelude::*;
use proptest::test_runner::{FileFailurePersistence, TestCaseError, TestRunner};
use umirope::{Config, End, Fx, FxRope, Solve, Vec2, fx};
use umirope_wrap::{EndCollision, Event, Scenery, Shape, WrapRope};

/// The random parts of one swing, as plain numbers.
#[derive(Clone, Debug)]
struct Swing {
    /// Per cell of a 3×2 grid of 100 px cells from (0, 60): kind and 8 numbers in [0, 1000).
    cells: [(u8, [u16; 8]); 6],
    hook: (i32, i32),
    bob: (i32, i32),
    /// Initial velocity, 1/16 px/frame.
    vel: (i32, i32),
    stop: bool,
    bouncy: bool,
}

fn cell_shape(i: usize, kind: u8, r: [u16; 8]) -> Option<Shape> {
    let (cx, cy) = (i32::try_from(i % 3).unwrap() * 100, 60 + i32::try_from(i / 3).unwrap() * 100);
    // a coordinate in [lo, hi) of the cell from one random number
    let at = |k: usize, lo: i32, hi: i32| lo + i32::from(r[k]) * (hi - lo) / 1000;
    match kind % 4 {
        0 => None,
        1 => {
            let (x0, y0) = (at(0, 5, 60), at(1, 5, 60));
            let (x1, y1) = (at(2, x0 + 2, 95), at(3, y0 + 2, 95));
            Some(Shape::rect(cx + x0, cy + y0, cx + x1, cy + y1))
        }
        2 => {
            // a triangle around the cell centre, strictly convex
            let p = [
                (cx + at(0, 5, 45), cy + at(1, 5, 45)),
                (cx + at(2, 55, 95), cy + at(3, 5, 50)),
                (cx + at(4, 10, 90), cy + at(5, 60, 95)),
            ];
            Some(Shape::convex(&p))
        }
        _ => {
            let p = [
                (cx + at(0, 5, 95), cy + at(1, 5, 95)),
                (cx + at(2, 5, 95), cy + at(3, 5, 95)),
                (cx + at(4, 5, 95), cy + at(5, 5, 95)),
            ];
            let n = if r[6].is_multiple_of(2) { 2 } else { 3 };
            Some(Shape::polyline(&p[..n], false))
        }
    }
}

/// Builds the swing; `None` if the random numbers made a degenerate case
/// (a collinear triangle, a bob inside a shape, a first segment through one).
fn build(s: &Swing) -> Option<(Scenery, WrapRope<umirope::Magnitude, umirope::Lut<256, 1>, 32>)> {
    let scenery = Scenery::new(shapes(s)).ok()?;
    let rope = rope_for(s, &scenery)?;
    Some((scenery, rope))
}

fn shapes(s: &Swing) -> Vec<Shape> {
    s.cells.iter().enumerate().filter_map(|(i, &(k, r))| cell_shape(i, k, r)).collect()
}

/// The swing's rope, or `None` if it starts in or through the scenery.
fn rope_for(s: &Swing, scenery: &Scenery) -> Option<WrapRope<umirope::Magnitude, umirope::Lut<256, 1>, 32>> {
    let hook = Vec2::from_ints(s.hook.0, s.hook.1);
    let bob = Vec2::from_ints(s.bob.0, s.bob.1);
    if hook == bob || scenery.contains_point(bob) || scenery.intersects_segment_exact(hook, bob) {
        return None;
    }
    let vel = Vec2::new(Fx::from_bits(s.vel.0 << 12), Fx::from_bits(s.vel.1 << 12));
    let mut cfg = Config::rigid().with_gravity(Vec2::new(fx!(0), fx!(0.25)));
    if s.bouncy {
        cfg = cfg.with_solve(Solve::Fraction(fx!(0.2)));
    }
    let len = common::scenes::distance(hook, bob);
    let rope = FxRope::<32>::new(End::locked(hook), End::free(bob).with_velocity(vel), len, cfg).ok()?;
    let mode = if s.stop { EndCollision::Stop } else { EndCollision::Slide };
    Some(WrapRope::new(rope).with_end_collision(Some(mode)))
}

const FRAMES: u32 = 300;

/// Runs one swing on the parry scenery, in the swing's shape order: `Err`
/// names the frame and the broken invariant; `Ok(None)` if the swing is
/// degenerate ([`build`]), else the number of wrap events.
fn run(s: &Swing) -> Result<Option<usize>, String> {
    let Some((scenery, mut rope)) = build(s) else { return Ok(None) };
    common::check(&scenery, &rope).map_err(|e| format!("frame 0: {e}"))?;
    let mut wraps = 0;
    for f in 1..=FRAMES {
        let mut refused = None;
        rope.step(&scenery, |e| match e {
            Event::Wrapped { .. } => wraps += 1,
            Event::Refused { .. } | Event::Budget { .. } => refused = Some(e),
            _ => {}
        });
        if let Some(e) = refused {
            return Err(format!("frame {f}: {e:?}"));
        }
        common::check(&scenery, &rope).map_err(|e| format!("frame {f}: {e}"))?;
    }
    Ok(Some(wraps))
}

/// Runs one swing on the core's array scenery and on the parry scenery,
/// shapes in the array's order, and on the array scenery with no wedges
/// ([`common::Uncached`]):
/// the same events and the same rope after every frame, and the
/// whole invariant (no segment through a solid, checked with parry, exactly
/// on the parry shapes and exactly on the array's) after every frame.
/// `Ok(None)` if the swing is degenerate, else the number of wrap events.
fn run_both(s: &Swing) -> Result<Option<usize>, String> {
    let shapes = common::array_order(&shapes(s));
    let Ok(parry) = Scenery::new(shapes.clone()) else { return Ok(None) };
    let Some(start) = rope_for(s, &parry) else { return Ok(None) };
    let run = common::with_array(&shapes, 4, |array| {
        let (mut on_parry, mut on_array, mut uncached) = (start, start, start);
        let mut wraps = 0;
        for f in 1..=FRAMES {
            let (mut ep, mut ea, mut eu) = (Vec::new(), Vec::new(), Vec::new());
            on_parry.step(&parry, |e| ep.push(e));
            on_array.step(array, |e| ea.push(e));
            uncached.step(&common::Uncached(array), |e| eu.push(e));
            if ep != ea || on_parry != on_array {
                return Err(format!("frame {f}: parry {ep:?} vs array {ea:?}"));
            }
            if eu != ea || uncached != on_array {
                return Err(format!("frame {f}: with wedges {ea:?} vs without {eu:?}"));
            }
            if let Some(e) = ea.iter().find(|e| matches!(e, Event::Refused { .. } | Event::Budget { .. })) {
                return Err(format!("frame {f}: {e:?}"));
            }
            wraps += ea.iter().filter(|e| matches!(e, Event::Wrapped { .. })).count();
            common::check(&parry, &on_array).map_err(|e| format!("frame {f} (array): {e}"))?;
            for (i, w) in common::polyline(&on_array).windows(2).enumerate() {
                if array.intersects_segment_exact(w[0], w[1]) {
                    return Err(format!("frame {f}: segment {i} crosses the array scenery"));
                }
            }
        }
        Ok(Some(wraps))
    });
    run.unwrap_or_else(|| Err("the array scenery rejected shapes parry accepted".into()))
}

fn swing() -> impl Strategy<Value = Swing> {
    let cell = (0u8..4, proptest::array::uniform8(0u16..1000));
    (
        proptest::array::uniform6(cell),
        (0i32..300, 0i32..50),
        (-150i32..450, 0i32..280),
        (-64i32..64, -64i32..64),
        any::<bool>(),
        any::<bool>(),
    )
        .prop_map(|(cells, hook, bob, vel, stop, bouncy)| Swing { cells, hook, bob, vel, stop, bouncy })
}

/// Runs `PROPTEST_CASES` (default 256) valid random swings through `one`
/// and counts them: a degenerate swing is rejected (`prop_assume!`) and
/// replaced by a new one, never passed as a success. Failures persist to
/// `invariant.proptest-regressions`, replayed first.
fn property(one: fn(&Swing) -> Result<Option<usize>, String>) {
    let defaults = ProptestConfig::default();
    // about 30% of the random swings are degenerate: room for 4 rejects a case
    let config = ProptestConfig {
        source_file: Some(file!()),
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        max_global_rejects: defaults.cases.saturating_mul(4).max(defaults.max_global_rejects),
        ..defaults
    };
    let cases = config.cases;
    let (valid, wraps) = (Cell::new(0u32), Cell::new(0usize));
    let mut runner = TestRunner::new(config);
    let result = runner.run(&swing(), |s| {
        let outcome = one(&s).map_err(TestCaseError::fail)?;
        prop_assume!(outcome.is_some(), "a degenerate swing");
        let w = outcome.unwrap_or_default();
        valid.set(valid.get() + 1);
        wraps.set(wraps.get() + w);
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}\n{runner}");
    }
    // proptest counts the passing cases it drew (the persisted failures run
    // first, on top); ours says each of them ran a valid swing to the end
    assert!(valid.get() >= cases, "{} valid swings run, {cases} asked for", valid.get());
    assert!(wraps.get() >= valid.get() as usize, "{} wraps in {} swings", wraps.get(), valid.get());
    println!("{} valid swings, {} wraps", valid.get(), wraps.get());
}

#[test]
fn no_segment_crosses_the_scenery() {
    property(run);
}

/// The same random swings give the same events on both sceneries, and no
/// segment crosses a solid.
#[test]
fn same_events_on_both_sceneries_and_no_segment_crosses() {
    property(run_both);
}

/// A small deterministic generator for the long run (xorshift64*).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn range(&mut self, lo: i32, hi: i32) -> i32 {
        lo + i32::try_from(self.next() % u64::try_from(hi - lo).unwrap()).unwrap()
    }
}

fn random_swing(rng: &mut Rng) -> Swing {
    let mut cells = [(0u8, [0u16; 8]); 6];
    for c in &mut cells {
        c.0 = u8::try_from(rng.range(0, 4)).unwrap();
        for v in &mut c.1 {
            *v = u16::try_from(rng.range(0, 1000)).unwrap();
        }
    }
    Swing {
        cells,
        hook: (rng.range(0, 300), rng.range(0, 50)),
        bob: (rng.range(-150, 450), rng.range(0, 280)),
        vel: (rng.range(-64, 64), rng.range(-64, 64)),
        stop: rng.next().is_multiple_of(2),
        bouncy: rng.next().is_multiple_of(2),
    }
}

#[test]
#[ignore = "the long run: UMIROPE_SWINGS (default 100000), in --release"]
fn long_run_random_swings() {
    let var = |k: &str| std::env::var(k).ok().and_then(|v| v.parse::<u64>().ok());
    let n = var("UMIROPE_SWINGS").unwrap_or(100_000);
    // UMIROPE_SWINGS_FROM: draw the swings before it but do not run them (to replay one)
    let from = var("UMIROPE_SWINGS_FROM").unwrap_or(0);
    let mut rng = Rng(0x005E_ED0F_0BE5);
    let (mut built, mut both, mut wraps, mut failures) = (0u64, 0u64, 0usize, 0u64);
    let clock = std::time::Instant::now();
    for i in 0..n {
        let s = random_swing(&mut rng);
        if i < from {
            continue;
        }
        match run(&s).and_then(|w| run_both(&s).map(|v| (w, v))) {
            Ok((w, v)) => {
                built += u64::from(w.is_some());
                both += u64::from(v.is_some());
                wraps += w.unwrap_or(0) + v.unwrap_or(0);
            }
            Err(e) => {
                failures += 1;
                if failures <= 5 {
                    println!("swing {i}: {e}\n{s:?}");
                }
            }
        }
    }
    println!(
        "{n} swings ({built} valid on parry, {both} on both sceneries, {FRAMES} frames each): {wraps} wraps, \
         {failures} failures, {:.1} s",
        clock.elapsed().as_secs_f64()
    );
    assert_eq!(failures, 0);
}
