//! `array`: this crate's [`Shape`] list as the core's array scenery takes
//! it ([`umirope::wrap::Shapes`]: boxes, convex polygons and polylines in
//! three lists), and that scenery built from it, so that a scene can run
//! on either scenery.

use umirope::wrap::{ArrayScenery, ArraySceneryError, Buffers, Corner, Polyline, Rect, Shapes};
use umirope::{Fx, Vec2};

use crate::Shape;

/// The shape lists of an [`umirope::wrap::ArrayScenery`], borrowed from a
/// [`Shape`] list. The array scenery numbers its corners boxes first,
/// then polygons, then polylines; a [`crate::Scenery`] built from the same
/// list in that order numbers them the same way.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct ArrayShapes<'a> {
    /// The boxes, in list order.
    pub boxes: Vec<Rect>,
    /// The convex polygons, in list order.
    pub polygons: Vec<&'a [Vec2<Fx>]>,
    /// The polylines, in list order.
    pub polylines: Vec<Polyline<'a>>,
}

impl<'a> ArrayShapes<'a> {
    /// `shapes` split by kind, each kind in list order.
    #[must_use]
    pub fn of(shapes: &'a [Shape]) -> Self {
        let mut out = Self::default();
        for s in shapes {
            match s {
                Shape::Box { min, max } => out.boxes.push(Rect { min: *min, max: *max }),
                Shape::Convex(p) => out.polygons.push(p),
                Shape::Polyline { points, closed } => out.polylines.push(Polyline { points, closed: *closed }),
            }
        }
        out
    }

    /// The lists as the array scenery takes them.
    #[must_use]
    pub fn shapes(&self) -> Shapes<'_> {
        Shapes { boxes: &self.boxes, polygons: &self.polygons, polylines: &self.polylines }
    }
}

/// Builds the core's [`ArrayScenery`] over `shapes`, with cells of
/// `2^cell_log2` px and its buffers on the heap, and hands it to `f`.
///
/// The array scenery numbers its corners boxes first, then polygons, then
/// polylines ([`ArrayShapes`]); a [`crate::Scenery`] over the same list in
/// that order gives its corners the same ids.
///
/// ```
/// use umirope_wrap::{Shape, with_array_scenery};
/// let shapes = [Shape::rect(10, 10, 20, 20), Shape::polyline(&[(0, 40), (30, 40)], false)];
/// // four box corners and the wall's two open ends
/// let corners = with_array_scenery(&shapes, 5, |array| array.corners().len())?;
/// assert_eq!(corners, 6);
/// # Ok::<(), umirope::wrap::ArraySceneryError>(())
/// ```
///
/// # Errors
/// As [`ArrayScenery::sizes`]: the first shape the array scenery rejects,
/// or `cell_log2` outside its range.
pub fn with_array_scenery<R>(
    shapes: &[Shape],
    cell_log2: u8,
    f: impl FnOnce(&ArrayScenery<'_>) -> R,
) -> Result<R, ArraySceneryError> {
    let lists = ArrayShapes::of(shapes);
    let s = lists.shapes();
    let sizes = ArrayScenery::sizes(&s, cell_log2)?;
    let mut corners = vec![Corner::default(); sizes.corners];
    let mut cells = vec![0u32; sizes.cells];
    let mut entries = vec![0u32; sizes.entries];
    let buffers = Buffers { corners: &mut corners, cells: &mut cells, entries: &mut entries };
    let scenery = ArrayScenery::new(s, buffers, cell_log2)?;
    Ok(f(&scenery))
}
