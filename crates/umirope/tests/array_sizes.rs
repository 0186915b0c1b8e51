//! `ArrayScenery::sizes` is a `const fn`: a level known at compile time
//! sizes its `Storage` in a constant, with the same answer (and the same
//! refusals) as at run time.

use umirope::wrap::shape::Wall;
use umirope::wrap::{ArrayScenery, ArraySceneryError, Polyline, Rect, Shapes, Sizes, Storage};
use umirope::{Fx, Vec2};

const fn p(x: i32, y: i32) -> Vec2<Fx> {
    Vec2::from_ints(x, y)
}

const BOXES: [Rect; 2] = [Rect::from_ints(0, 200, 320, 240), Rect::from_ints(150, 90, 170, 110)];
const TRIANGLE: [Vec2<Fx>; 3] = [p(40, 40), p(60, 40), p(50, 20)];
const POLYGONS: [&[Vec2<Fx>]; 1] = [&TRIANGLE];
/// Open: two ends, a straight vertex at (110, 10) (no corner), a bend at
/// (120, 10): three corners.
const WALL: [Vec2<Fx>; 4] = [p(100, 10), p(110, 10), p(120, 10), p(120, 30)];
/// Closed, a square: four bends.
const RING: [Vec2<Fx>; 4] = [p(200, 20), p(230, 20), p(230, 50), p(200, 50)];
const POLYLINES: [Polyline<'static>; 2] =
    [Polyline { points: &WALL, closed: false }, Polyline { points: &RING, closed: true }];
const LEVEL: Shapes<'static> = Shapes { boxes: &BOXES, polygons: &POLYGONS, polylines: &POLYLINES };
const CELL_LOG2: u8 = 5;

const SIZES: Sizes = match ArrayScenery::sizes(&LEVEL, CELL_LOG2) {
    Ok(s) => s,
    Err(_) => panic!("the level is valid"),
};

#[test]
fn sizes_in_a_constant_are_the_run_time_sizes_and_build_the_level() {
    // 4 + 4 box corners, 3 triangle corners, 3 of the open wall, 4 of the ring
    assert_eq!(SIZES.corners, 18);
    assert_eq!(Ok(SIZES), ArrayScenery::sizes(&LEVEL, CELL_LOG2));
    // the grid spans (0, 10)..(320, 240) in 32 px cells: 11 × 8 cells, two rows of starts
    assert_eq!(SIZES.cells, 2 * (11 * 8 + 1));
    let mut storage = Storage::<{ SIZES.corners }, { SIZES.cells }, { SIZES.entries }>::new();
    let scenery = ArrayScenery::new(LEVEL, storage.buffers(), CELL_LOG2).expect("sized by SIZES");
    assert_eq!(scenery.corners().len(), SIZES.corners);
    // no two corners alike: every one was written, none left zeroed
    let c = scenery.corners();
    assert!((0..c.len()).all(|i| (i + 1..c.len()).all(|j| (c[i].pos, c[i].rays) != (c[j].pos, c[j].rays))));
}

#[test]
fn a_storage_one_short_in_any_buffer_is_refused_by_name() {
    let mut short = Storage::<{ SIZES.corners - 1 }, { SIZES.cells }, { SIZES.entries }>::new();
    let e = ArrayScenery::new(LEVEL, short.buffers(), CELL_LOG2).unwrap_err();
    assert_eq!(
        e,
        ArraySceneryError::Buffer { field: "buffers.corners", needed: SIZES.corners, given: SIZES.corners - 1 }
    );
    let mut short = Storage::<{ SIZES.corners }, { SIZES.cells - 1 }, { SIZES.entries }>::new();
    let e = ArrayScenery::new(LEVEL, short.buffers(), CELL_LOG2).unwrap_err();
    assert!(matches!(e, ArraySceneryError::Buffer { field: "buffers.cells", .. }), "{e}");
    let mut short = Storage::<{ SIZES.corners }, { SIZES.cells }, { SIZES.entries - 1 }>::new();
    let e = ArrayScenery::new(LEVEL, short.buffers(), CELL_LOG2).unwrap_err();
    assert!(matches!(e, ArraySceneryError::Buffer { field: "buffers.entries", .. }), "{e}");
}

/// A dented quadrilateral and a wall that folds back, refused in constants.
const DENT: [Vec2<Fx>; 4] = [p(0, 0), p(10, 0), p(5, 2), p(5, 10)];
const DENTED: [&[Vec2<Fx>]; 1] = [&DENT];
const BAD_POLYGON: Result<Sizes, ArraySceneryError> =
    ArrayScenery::sizes(&Shapes { boxes: &[], polygons: &DENTED, polylines: &[] }, CELL_LOG2);
const FOLD: [Vec2<Fx>; 3] = [p(0, 0), p(10, 0), p(5, 0)];
const FOLDS: [Polyline<'static>; 1] = [Polyline { points: &FOLD, closed: false }];
const BAD_WALL: Result<Sizes, ArraySceneryError> =
    ArrayScenery::sizes(&Shapes { boxes: &[], polygons: &[], polylines: &FOLDS }, CELL_LOG2);
const BAD_CELLS: Result<Sizes, ArraySceneryError> = ArrayScenery::sizes(&LEVEL, 13);

#[test]
fn invalid_levels_are_refused_in_constants_by_list_index_and_problem() {
    assert!(
        matches!(
            BAD_POLYGON,
            Err(ArraySceneryError::Shape { list: "polygons", index: 0, problem: "not strictly convex", .. })
        ),
        "{BAD_POLYGON:?}"
    );
    assert!(
        matches!(
            BAD_WALL,
            Err(ArraySceneryError::Shape { list: "polylines", index: 0, problem: "folds back on itself", .. })
        ),
        "{BAD_WALL:?}"
    );
    assert!(matches!(BAD_CELLS, Err(ArraySceneryError::CellLog2 { given: 13, .. })), "{BAD_CELLS:?}");
    assert_eq!(ArrayScenery::sizes(&LEVEL, 13), BAD_CELLS);
}

#[test]
fn a_wall_counts_the_corners_it_gives() {
    for (pts, closed) in [(&WALL[..], false), (&RING[..], true), (&WALL[..2], false), (&RING[..], false)] {
        let wall = Wall::new(pts, closed);
        let mut given = 0;
        wall.corners(0, |_| given += 1);
        assert_eq!(wall.corner_count(), given, "{pts:?} closed {closed}");
    }
}
