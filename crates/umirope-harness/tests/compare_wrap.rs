//! `umirope compare` on every wrap scene with no input track: the 16.16 run, wrapping through
//! the wrap crate, against the f64 reference wrapping by its own rule, on
//! the scene's 16.16-quantised constants (the "quantised" row, so only the
//! core's arithmetic is left), over the scene's own frame count.
//!
//! The bound is 5e-3 px on the end position, the measured length and the
//! Euclidean length. One scene is held to a wider end-position bound, for a
//! reason the comparison cannot remove: `wrap_shared_corners.ron` drapes a
//! rope over a peg with both ends free, so nothing restores how its length
//! is shared between the two sides, and the difference grows steadily over
//! the run instead of decaying (measured 4.1e-4 px at frame 20, 4.8e-3 at
//! 200, 6.8e-2 at 900), as the both-free ropes of the bouncy seed grid do
//! (the suite's `tests/reference.rs`). Its lengths stay within 5e-3.
//!
//! Measured end-position maxima: lure throw 4.03e-3 (its length 2.1e-5),
//! cave 2.47e-3, hook and box 1.48e-3, peg 4.31e-3, post 0, shared corners
//! 6.83e-2.

use umirope_harness::backend::wrapping::wraps;
use umirope_harness::measure::compare::compare;
use umirope_harness::scene::{asset_scenes, load};

/// px, on every error of every wrap scene but the one below.
const BOUND: f64 = 5e-3;

/// px, the end position of the both-ends-free scene over its 900 frames.
const SHARED_CORNERS_POS: f64 = 0.1;

#[test]
fn compare_on_the_wrap_scenes_stays_within_its_bounds() {
    let mut seen = 0;
    for path in asset_scenes().expect("assets/scenes") {
        let scene = load(&path).expect("loads");
        if !wraps(&scene) || !scene.input.is_empty() {
            continue;
        }
        let file = path.file_name().unwrap().to_string_lossy().into_owned();
        let c = compare::<umirope::Fx>(&scene, scene.frames).expect("compares");
        for r in &c.ropes {
            let e = &r.quantised;
            println!(
                "{file} rope {}: pos max {:.2e}, len max {:.2e}, euclid max {:.2e} px over {} frames",
                r.index, e.pos.max, e.len.max, e.euclid.max, c.frames
            );
            let pos = if file == "wrap_shared_corners.ron" { SHARED_CORNERS_POS } else { BOUND };
            assert!(e.pos.max <= pos, "{file} rope {}: end position {:e} px > {pos}\n{c}", r.index, e.pos.max);
            assert!(e.len.max <= BOUND, "{file} rope {}: length {:e} px\n{c}", r.index, e.len.max);
            assert!(e.euclid.max <= BOUND, "{file} rope {}: Euclidean length {:e} px\n{c}", r.index, e.euclid.max);
        }
        seen += 1;
    }
    assert!(seen >= 6, "the wrap scenes: {seen}");
}
