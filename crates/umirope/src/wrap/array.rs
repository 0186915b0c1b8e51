//! `array`: a no_std, no-alloc scenery over caller-owned arrays (boxes,
//! convex polygons, polylines), with a uniform grid as its broad phase.
//!
//! The caller owns everything: the shape arrays ([`Shapes`]) and the
//! memory the scenery derives from them ([`Buffers`]: its convex corners
//! and the grid). [`ArrayScenery::sizes`] says how much that is;
//! [`ArrayScenery::new`] validates every shape and fills the buffers, or
//! names the first bad field ([`ArraySceneryError`]).
//!
//! # The grid
//!
//! Square cells of `2^cell_log2` px over the scenery's bounding box; a
//! coordinate's cell is an arithmetic shift of its 16.16 bits (no divide).
//! Each cell lists the corners in it (each corner in exactly one cell) and
//! the shapes whose bounding box overlaps it, in two compressed rows
//! (`start[c]..start[c + 1]` into the entries). A query visits the cells
//! of its box only, so a frame's cost depends on the scenery *near* the
//! rope, not on the size of the level. Choose cells about the size of the
//! motion of a frame's swept triangle's short side: 16 to 64 px for ropes
//! of 100 px.
//!
//! Corner ids are assigned in order: every box's four corners (from `min`,
//! clockwise on screen), then each polygon's (in positive-turn order), then
//! each polyline's convex corners; shape indices likewise run through the
//! boxes, the polygons, then the polylines. A parry scenery built from the
//! same shapes in that order numbers them the same way.

use core::fmt;

use super::corner::{Corner, CornerId};
use super::orient::P;
use super::query::{Face, SceneryQuery};
use super::shape::{AxisBox, Convex, Wall, in_domain};
use crate::rope::domain_px;
use crate::{Fx, Vec2};

/// An axis-aligned box, `min` to `max` (px, y down).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Rect {
    /// Top-left corner (smallest x and y).
    pub min: P,
    /// Bottom-right corner (each component strictly greater than `min`'s).
    pub max: P,
}

impl Rect {
    /// A box from whole-px bounds.
    #[must_use]
    pub const fn from_ints(x0: i32, y0: i32, x1: i32, y1: i32) -> Self {
        Self { min: Vec2::from_ints(x0, y0), max: Vec2::from_ints(x1, y1) }
    }

    /// Its vertices in positive-turn order: `min`, top-right, `max`, bottom-left.
    #[must_use]
    pub const fn vertices(&self) -> [P; 4] {
        [self.min, Vec2::new(self.max.x, self.min.y), self.max, Vec2::new(self.min.x, self.max.y)]
    }
}

/// A zero-thickness wall through `points`, closed back to the first if
/// `closed`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Polyline<'a> {
    /// The vertices in order (at least 2, or 3 if closed; no two
    /// consecutive ones equal).
    pub points: &'a [P],
    /// Whether the last point joins the first.
    pub closed: bool,
}

/// The caller's shapes.
#[derive(Clone, Copy, Debug, Default)]
pub struct Shapes<'a> {
    /// Solid boxes.
    pub boxes: &'a [Rect],
    /// Solid strictly convex polygons (at least 3 vertices, either winding).
    pub polygons: &'a [&'a [P]],
    /// Walls.
    pub polylines: &'a [Polyline<'a>],
}

/// The caller's memory for what the scenery derives: its corners and its
/// grid. [`ArrayScenery::sizes`] gives the lengths needed; longer is fine.
#[derive(Debug)]
pub struct Buffers<'a> {
    /// One per convex corner.
    pub corners: &'a mut [Corner],
    /// Two rows of `cells + 1` starts (corners, shapes).
    pub cells: &'a mut [u32],
    /// One per corner, plus one per (shape, overlapped cell).
    pub entries: &'a mut [u32],
}

/// Buffer lengths a scenery needs ([`ArrayScenery::sizes`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Sizes {
    /// `Buffers::corners`.
    pub corners: usize,
    /// `Buffers::cells`.
    pub cells: usize,
    /// `Buffers::entries`.
    pub entries: usize,
}

/// Fixed-capacity storage for [`Buffers`], for a scenery whose size is known
/// at compile time (`CORNERS`, `CELLS`, `ENTRIES` as [`Sizes`]).
#[derive(Clone, Debug)]
pub struct Storage<const CORNERS: usize, const CELLS: usize, const ENTRIES: usize> {
    corners: [Corner; CORNERS],
    cells: [u32; CELLS],
    entries: [u32; ENTRIES],
}

impl<const CORNERS: usize, const CELLS: usize, const ENTRIES: usize> Default for Storage<CORNERS, CELLS, ENTRIES> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const CORNERS: usize, const CELLS: usize, const ENTRIES: usize> Storage<CORNERS, CELLS, ENTRIES> {
    /// Zeroed storage.
    #[must_use]
    pub const fn new() -> Self {
        const ZERO: Corner = Corner {
            pos: Vec2::new(Fx::ZERO, Fx::ZERO),
            rays: [Vec2::new(Fx::ZERO, Fx::ZERO); 2],
            shape: 0,
            solid: false,
        };
        Self { corners: [ZERO; CORNERS], cells: [0; CELLS], entries: [0; ENTRIES] }
    }

    /// The buffers, borrowed.
    pub fn buffers(&mut self) -> Buffers<'_> {
        Buffers { corners: &mut self.corners, cells: &mut self.cells, entries: &mut self.entries }
    }
}

/// Why an [`ArrayScenery`] was not built. Nothing was kept.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum ArraySceneryError {
    /// A shape is invalid.
    Shape {
        /// Which list: `"boxes"`, `"polygons"` or `"polylines"`.
        list: &'static str,
        /// Its index in that list.
        index: usize,
        /// What is wrong with it.
        problem: &'static str,
        /// What is allowed.
        allowed: &'static str,
    },
    /// A buffer is too short.
    Buffer {
        /// Which: `"buffers.corners"`, `"buffers.cells"` or `"buffers.entries"`.
        field: &'static str,
        /// The length needed.
        needed: usize,
        /// The length given.
        given: usize,
    },
    /// `cell_log2` is out of range.
    CellLog2 {
        /// The value given.
        given: u8,
        /// The allowed range.
        allowed: &'static str,
    },
    /// More corners, cells or entries than a `u32` index holds.
    TooLarge {
        /// Which count.
        field: &'static str,
    },
}

impl fmt::Display for ArraySceneryError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Shape { list, index, problem, allowed } => {
                write!(f, "{list}[{index}]: {problem}; allowed: {allowed}")
            }
            Self::Buffer { field, needed, given } => write!(f, "{field}: {given} entries given, {needed} needed"),
            Self::CellLog2 { given, allowed } => write!(f, "cell_log2 = {given} is out of range: allowed {allowed}"),
            Self::TooLarge { field } => write!(f, "{field}: more than u32::MAX"),
        }
    }
}

impl core::error::Error for ArraySceneryError {}

const CELL_LOG2_ALLOWED: &str = "[2, 12] (cells of 4 to 4096 px)";
const BOX_ALLOWED: &str = concat!("min < max in both x and y, both in ", domain_px!());
const POLYGON_ALLOWED: &str = concat!("3 or more vertices in ", domain_px!(), ", strictly convex, either winding");
const POLYLINE_ALLOWED: &str =
    concat!("2 or more points (3 if closed) in ", domain_px!(), ", no zero-length segment, no fold back");

/// The grid's placement: cell `(i, j)` covers raw bits
/// `[(x0 + i) << shift, (x0 + i + 1) << shift)` in x (likewise y).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
struct Grid {
    shift: u32,
    x0: i32,
    y0: i32,
    cols: i32,
    rows: i32,
}

impl Grid {
    /// The cell range `[i0, i1] × [j0, j1]` the box `[lo, hi]` overlaps,
    /// clamped to the grid; `None` if it misses the grid.
    #[inline]
    const fn range(&self, lo: P, hi: P) -> Option<(i32, i32, i32, i32)> {
        let i0 = (lo.x.to_bits() >> self.shift) - self.x0;
        let j0 = (lo.y.to_bits() >> self.shift) - self.y0;
        let i1 = (hi.x.to_bits() >> self.shift) - self.x0;
        let j1 = (hi.y.to_bits() >> self.shift) - self.y0;
        if i1 < 0 || j1 < 0 || i0 >= self.cols || j0 >= self.rows {
            return None;
        }
        let (last_i, last_j) = (self.cols - 1, self.rows - 1);
        Some((
            if i0 > 0 { i0 } else { 0 },
            if j0 > 0 { j0 } else { 0 },
            if i1 < last_i { i1 } else { last_i },
            if j1 < last_j { j1 } else { last_j },
        ))
    }

    /// How many cells `[lo, hi]` overlaps.
    const fn cover_count(&self, (lo, hi): (P, P)) -> usize {
        match self.range(lo, hi) {
            Some((i0, j0, i1, j1)) => ((i1 - i0 + 1) as usize).saturating_mul((j1 - j0 + 1) as usize),
            None => 0,
        }
    }

    const fn cells(&self) -> usize {
        (self.cols as usize).saturating_mul(self.rows as usize)
    }
}

/// One shape, by index.
enum ShapeRef<'a> {
    Box(AxisBox),
    Polygon(&'a [P]),
    Wall(Wall<'a>),
}

/// A scenery over caller-owned arrays (module doc): no_std, no alloc, a
/// uniform grid broad phase.
///
/// ```
/// use umirope::wrap::{ArrayScenery, Rect, Shapes, Storage};
/// let boxes = [Rect::from_ints(10, 10, 20, 20)];
/// let shapes = Shapes { boxes: &boxes, ..Shapes::default() };
/// let sizes = ArrayScenery::sizes(&shapes, 4)?;
/// assert_eq!(sizes.corners, 4);
/// assert_eq!((sizes.cells, sizes.entries), (10, 8)); // 2×2 cells of 16 px
/// let mut storage = Storage::<4, 10, 8>::new();
/// let scenery = ArrayScenery::new(shapes, storage.buffers(), 4)?;
/// assert_eq!(scenery.corners().len(), 4);
/// # Ok::<(), umirope::wrap::ArraySceneryError>(())
/// ```
#[derive(Debug)]
pub struct ArrayScenery<'a> {
    shapes: Shapes<'a>,
    corners: &'a [Corner],
    corner_start: &'a [u32],
    corner_items: &'a [u32],
    shape_start: &'a [u32],
    shape_items: &'a [u32],
    grid: Grid,
    fingerprint: u64,
}

const fn shape_error(
    list: &'static str,
    index: usize,
    problem: &'static str,
    allowed: &'static str,
) -> ArraySceneryError {
    ArraySceneryError::Shape { list, index, problem, allowed }
}

const fn to_u32(n: usize, field: &'static str) -> Result<u32, ArraySceneryError> {
    if n > u32::MAX as usize { Err(ArraySceneryError::TooLarge { field }) } else { Ok(n as u32) }
}

/// The bounding box of `pts`, `(lo, hi)`; an empty `pts` gives
/// `lo = MAX`, `hi = MIN`.
const fn bounds_of(pts: &[P], lo: P, hi: P) -> (P, P) {
    let (mut lo, mut hi, mut k) = (lo, hi, 0);
    while k < pts.len() {
        let p = pts[k];
        lo = Vec2::new(lo.x.min(p.x), lo.y.min(p.y));
        hi = Vec2::new(hi.x.max(p.x), hi.y.max(p.y));
        k += 1;
    }
    (lo, hi)
}

/// The empty bounding box [`bounds_of`] grows from.
const EMPTY_BOUNDS: (P, P) = (Vec2::new(Fx::MAX, Fx::MAX), Vec2::new(Fx::MIN, Fx::MIN));

impl<'a> ArrayScenery<'a> {
    /// Validates `shapes` and returns the buffer lengths [`new`](Self::new)
    /// needs with cells of `2^cell_log2` px.
    ///
    /// A `const fn`: a level known at compile time gets its [`Storage`]
    /// sized by the compiler, and an invalid level is a compile error:
    ///
    /// ```
    /// use umirope::wrap::{ArrayScenery, Rect, Shapes, Sizes, Storage};
    /// const BOXES: [Rect; 2] = [Rect::from_ints(0, 200, 320, 240), Rect::from_ints(150, 90, 170, 110)];
    /// const SHAPES: Shapes<'static> = Shapes { boxes: &BOXES, polygons: &[], polylines: &[] };
    /// const SIZES: Sizes = match ArrayScenery::sizes(&SHAPES, 5) {
    ///     Ok(s) => s,
    ///     Err(_) => panic!("the level is invalid"),
    /// };
    /// type LevelStorage = Storage<{ SIZES.corners }, { SIZES.cells }, { SIZES.entries }>;
    /// let mut storage = LevelStorage::new(); // or a `static`, in the engine's RAM
    /// let scenery = ArrayScenery::new(SHAPES, storage.buffers(), 5)?;
    /// assert_eq!(scenery.corners().len(), 8);
    /// # Ok::<(), umirope::wrap::ArraySceneryError>(())
    /// ```
    ///
    /// # Errors
    /// The first invalid shape, or `cell_log2` outside `[2, 12]`.
    pub const fn sizes(shapes: &Shapes<'_>, cell_log2: u8) -> Result<Sizes, ArraySceneryError> {
        match Self::layout(shapes, cell_log2) {
            Ok((sizes, _)) => Ok(sizes),
            Err(e) => Err(e),
        }
    }

    /// [`sizes`](Self::sizes) and the grid they were counted on: one
    /// validation for both.
    const fn layout(shapes: &Shapes<'_>, cell_log2: u8) -> Result<(Sizes, Grid), ArraySceneryError> {
        let grid = match Self::validate(shapes, cell_log2) {
            Ok(grid) => grid,
            Err(e) => return Err(e),
        };
        let corners = Self::corner_count(shapes);
        let entries = corners.saturating_add(Self::shape_cell_count(shapes, &grid));
        let cells = grid.cells().saturating_add(1).saturating_mul(2);
        Ok((Sizes { corners, cells, entries }, grid))
    }

    /// Validates `shapes` and builds the corners and the grid in `buffers`.
    ///
    /// # Errors
    /// The first invalid shape, `cell_log2` outside `[2, 12]`, or a buffer
    /// shorter than [`sizes`](Self::sizes) says.
    pub fn new(shapes: Shapes<'a>, buffers: Buffers<'a>, cell_log2: u8) -> Result<Self, ArraySceneryError> {
        let (sizes, grid) = Self::layout(&shapes, cell_log2)?;
        to_u32(sizes.corners, "corners")?;
        to_u32(sizes.entries, "entries")?;
        to_u32(sizes.cells, "cells")?;
        let Buffers { corners, cells, entries } = buffers;
        let check = |field, needed, given| {
            if given < needed { Err(ArraySceneryError::Buffer { field, needed, given }) } else { Ok(()) }
        };
        check("buffers.corners", sizes.corners, corners.len())?;
        check("buffers.cells", sizes.cells, cells.len())?;
        check("buffers.entries", sizes.entries, entries.len())?;
        let n = grid.cells();
        let too_short = |field, given| ArraySceneryError::Buffer { field, needed: 0, given };
        let corners = corners.get_mut(..sizes.corners).ok_or(too_short("buffers.corners", 0))?;
        let mut k = 0;
        Self::each_corner(&shapes, |c| {
            if let Some(slot) = corners.get_mut(k) {
                *slot = c;
            }
            k += 1;
        });
        // (the lengths were checked above: no panic path here)
        let cells = cells.get_mut(..sizes.cells).ok_or(too_short("buffers.cells", 0))?;
        let (corner_start, shape_start) = cells.split_at_mut_checked(n + 1).ok_or(too_short("buffers.cells", 0))?;
        let entries = entries.get_mut(..sizes.entries).ok_or(too_short("buffers.entries", 0))?;
        let (corner_items, shape_items) =
            entries.split_at_mut_checked(sizes.corners).ok_or(too_short("buffers.entries", 0))?;
        // compressed rows: count, prefix-sum, place (advancing each start),
        // then shift the starts back
        corner_start.fill(0);
        shape_start.fill(0);
        let cell_of = |p: P| {
            let i = (p.x.to_bits() >> grid.shift) - grid.x0;
            let j = (p.y.to_bits() >> grid.shift) - grid.y0;
            (j as usize) * (grid.cols as usize) + i as usize
        };
        for c in corners.iter() {
            if let Some(s) = corner_start.get_mut(cell_of(c.pos) + 1) {
                *s += 1;
            }
        }
        Self::each_shape_cells(&shapes, &grid, |_, cell| {
            if let Some(s) = shape_start.get_mut(cell + 1) {
                *s += 1;
            }
        });
        for row in [&mut *corner_start, &mut *shape_start] {
            let mut sum = 0u32;
            for x in row.iter_mut() {
                sum = sum.saturating_add(*x);
                *x = sum;
            }
        }
        for (id, c) in corners.iter().enumerate() {
            let cell = cell_of(c.pos);
            if let Some(s) = corner_start.get_mut(cell) {
                if let Some(e) = corner_items.get_mut(*s as usize) {
                    *e = id as u32;
                }
                *s += 1;
            }
        }
        Self::each_shape_cells(&shapes, &grid, |shape, cell| {
            if let Some(s) = shape_start.get_mut(cell) {
                if let Some(e) = shape_items.get_mut(*s as usize) {
                    *e = shape;
                }
                *s += 1;
            }
        });
        for row in [&mut *corner_start, &mut *shape_start] {
            // each start now holds its cell's end: shift them back by one
            let mut before = 0u32;
            for x in row.iter_mut() {
                before = core::mem::replace(x, before);
            }
        }
        let fingerprint = Corner::fingerprint(corners);
        Ok(Self { shapes, corners, corner_start, corner_items, shape_start, shape_items, grid, fingerprint })
    }

    /// Every convex corner; a [`CornerId`] indexes this.
    #[must_use]
    pub fn corners(&self) -> &[Corner] {
        self.corners
    }

    /// One corner (`None` for [`CornerId::NONE`] or out of range).
    #[must_use]
    pub fn corner(&self, id: CornerId) -> Option<&Corner> {
        self.corners.get(id.0 as usize)
    }

    /// The shapes, as given.
    #[must_use]
    pub fn shapes(&self) -> &Shapes<'a> {
        &self.shapes
    }

    /// `true` if `[a, b]` meets the open inside of a solid or crosses a
    /// wall (exact; touching does not count): the invariant the wrapping
    /// keeps for every rope segment.
    #[must_use]
    pub fn intersects_segment_exact(&self, a: P, b: P) -> bool {
        let (lo, hi) = bounds(a, b);
        self.any_shape_in(lo, hi, |s| match self.shape(s) {
            Some(ShapeRef::Box(r)) => r.meets_segment(a, b),
            Some(ShapeRef::Polygon(p)) => Convex::new(p).meets_segment(a, b),
            Some(ShapeRef::Wall(w)) => w.crosses(a, b),
            None => false,
        })
    }

    const fn validate(shapes: &Shapes<'_>, cell_log2: u8) -> Result<Grid, ArraySceneryError> {
        if cell_log2 < 2 || cell_log2 > 12 {
            return Err(ArraySceneryError::CellLog2 { given: cell_log2, allowed: CELL_LOG2_ALLOWED });
        }
        let (boxes, polygons, polylines) = (shapes.boxes, shapes.polygons, shapes.polylines);
        let mut bounds = EMPTY_BOUNDS;
        let mut i = 0;
        while i < boxes.len() {
            let r = boxes[i];
            if !in_domain(r.min) || !in_domain(r.max) {
                return Err(shape_error("boxes", i, "a corner outside the domain", BOX_ALLOWED));
            }
            if r.min.x.to_bits() >= r.max.x.to_bits() || r.min.y.to_bits() >= r.max.y.to_bits() {
                return Err(shape_error("boxes", i, "min is not below max", BOX_ALLOWED));
            }
            bounds = bounds_of(&[r.min, r.max], bounds.0, bounds.1);
            i += 1;
        }
        i = 0;
        while i < polygons.len() {
            if let Err(e) = Convex::check(polygons[i]) {
                return Err(shape_error("polygons", i, e, POLYGON_ALLOWED));
            }
            bounds = bounds_of(polygons[i], bounds.0, bounds.1);
            i += 1;
        }
        i = 0;
        while i < polylines.len() {
            let l = polylines[i];
            if let Err(e) = Wall::check(l.points, l.closed) {
                return Err(shape_error("polylines", i, e, POLYLINE_ALLOWED));
            }
            bounds = bounds_of(l.points, bounds.0, bounds.1);
            i += 1;
        }
        let total = boxes.len().saturating_add(polygons.len()).saturating_add(polylines.len());
        if let Err(e) = to_u32(total, "shapes") {
            return Err(e);
        }
        let shift = 16 + cell_log2 as u32;
        let (lo, hi) = bounds;
        if lo.x.to_bits() > hi.x.to_bits() {
            // no vertex at all
            return Ok(Grid { shift, x0: 0, y0: 0, cols: 0, rows: 0 });
        }
        let (x0, y0) = (lo.x.to_bits() >> shift, lo.y.to_bits() >> shift);
        let cols = (hi.x.to_bits() >> shift) - x0 + 1;
        let rows = (hi.y.to_bits() >> shift) - y0 + 1;
        Ok(Grid { shift, x0, y0, cols, rows })
    }

    /// How many corners [`each_corner`](Self::each_corner) gives.
    const fn corner_count(shapes: &Shapes<'_>) -> usize {
        let mut count = shapes.boxes.len().saturating_mul(4);
        let mut i = 0;
        while i < shapes.polygons.len() {
            count = count.saturating_add(shapes.polygons[i].len());
            i += 1;
        }
        i = 0;
        while i < shapes.polylines.len() {
            let l = shapes.polylines[i];
            count = count.saturating_add(Wall::new(l.points, l.closed).corner_count());
            i += 1;
        }
        count
    }

    /// How many times [`each_shape_cells`](Self::each_shape_cells) calls back.
    const fn shape_cell_count(shapes: &Shapes<'_>, grid: &Grid) -> usize {
        let mut count = 0usize;
        let mut i = 0;
        while i < shapes.boxes.len() {
            let r = shapes.boxes[i];
            count = count.saturating_add(grid.cover_count(bounds_of(&[r.min, r.max], EMPTY_BOUNDS.0, EMPTY_BOUNDS.1)));
            i += 1;
        }
        i = 0;
        while i < shapes.polygons.len() {
            count =
                count.saturating_add(grid.cover_count(bounds_of(shapes.polygons[i], EMPTY_BOUNDS.0, EMPTY_BOUNDS.1)));
            i += 1;
        }
        i = 0;
        while i < shapes.polylines.len() {
            let pts = shapes.polylines[i].points;
            count = count.saturating_add(grid.cover_count(bounds_of(pts, EMPTY_BOUNDS.0, EMPTY_BOUNDS.1)));
            i += 1;
        }
        count
    }

    fn each_corner(shapes: &Shapes<'_>, mut f: impl FnMut(Corner)) {
        let mut id = 0u32;
        for r in shapes.boxes {
            Convex::new(&r.vertices()).corners(id, &mut f);
            id = id.wrapping_add(1);
        }
        for p in shapes.polygons {
            Convex::new(p).corners(id, &mut f);
            id = id.wrapping_add(1);
        }
        for l in shapes.polylines {
            Wall::new(l.points, l.closed).corners(id, &mut f);
            id = id.wrapping_add(1);
        }
    }

    /// Calls `f(shape, cell)` for every cell each shape's bounding box overlaps.
    fn each_shape_cells(shapes: &Shapes<'_>, grid: &Grid, mut f: impl FnMut(u32, usize)) {
        let mut cover = |id: u32, pts: &[P]| {
            let (lo, hi) = bounds_of(pts, EMPTY_BOUNDS.0, EMPTY_BOUNDS.1);
            if let Some((i0, j0, i1, j1)) = grid.range(lo, hi) {
                for j in j0..=j1 {
                    for i in i0..=i1 {
                        f(id, (j as usize) * (grid.cols as usize) + i as usize);
                    }
                }
            }
        };
        let mut id = 0u32;
        for r in shapes.boxes {
            cover(id, &[r.min, r.max]);
            id = id.wrapping_add(1);
        }
        for p in shapes.polygons {
            cover(id, p);
            id = id.wrapping_add(1);
        }
        for l in shapes.polylines {
            cover(id, l.points);
            id = id.wrapping_add(1);
        }
    }

    fn shape(&self, id: u32) -> Option<ShapeRef<'a>> {
        let mut i = id as usize;
        if let Some(r) = self.shapes.boxes.get(i) {
            return Some(ShapeRef::Box(AxisBox::new(r.min, r.max)));
        }
        i -= self.shapes.boxes.len();
        if let Some(p) = self.shapes.polygons.get(i) {
            return Some(ShapeRef::Polygon(p));
        }
        i -= self.shapes.polygons.len();
        self.shapes.polylines.get(i).map(|l| ShapeRef::Wall(Wall::new(l.points, l.closed)))
    }

    /// `true` if `pred` holds for a shape listed in a cell of `[lo, hi]`
    /// (a shape may be asked more than once).
    #[inline]
    fn any_shape_in(&self, lo: P, hi: P, mut pred: impl FnMut(u32) -> bool) -> bool {
        let Some((i0, j0, i1, j1)) = self.grid.range(lo, hi) else { return false };
        let cols = self.grid.cols as usize;
        for j in j0..=j1 {
            let row = j as usize * cols;
            let (a, b) =
                (self.start(self.shape_start, row + i0 as usize), self.start(self.shape_start, row + i1 as usize + 1));
            if self.shape_items.get(a..b).is_some_and(|items| items.iter().any(|&s| pred(s))) {
                return true;
            }
        }
        false
    }

    #[inline(always)]
    fn start(&self, row: &[u32], i: usize) -> usize {
        row.get(i).copied().unwrap_or(0) as usize
    }
}

/// The bounding box of two points.
#[inline]
fn bounds(a: P, b: P) -> (P, P) {
    (Vec2::new(a.x.min(b.x), a.y.min(b.y)), Vec2::new(a.x.max(b.x), a.y.max(b.y)))
}

impl SceneryQuery for ArrayScenery<'_> {
    #[inline]
    fn is_empty(&self) -> bool {
        self.corners.is_empty()
            && self.shapes.boxes.is_empty()
            && self.shapes.polygons.is_empty()
            && self.shapes.polylines.is_empty()
    }

    #[inline]
    fn fingerprint(&self) -> Option<u64> {
        Some(self.fingerprint)
    }

    #[inline]
    fn for_each_corner_in<F: FnMut(CornerId, &Corner)>(&self, min: P, max: P, mut f: F) {
        let Some((i0, j0, i1, j1)) = self.grid.range(min, max) else { return };
        let cols = self.grid.cols as usize;
        for j in j0..=j1 {
            // the cells of a row are contiguous: one run of entries
            let row = j as usize * cols;
            let (a, b) = (
                self.start(self.corner_start, row + i0 as usize),
                self.start(self.corner_start, row + i1 as usize + 1),
            );
            for &id in self.corner_items.get(a..b).unwrap_or(&[]) {
                if let Some(c) = self.corners.get(id as usize) {
                    f(CornerId(id), c);
                }
            }
        }
    }

    fn strictly_contains(&self, p: P) -> bool {
        self.any_shape_in(p, p, |s| match self.shape(s) {
            Some(ShapeRef::Box(r)) => r.strictly_contains(p),
            Some(ShapeRef::Polygon(v)) => Convex::new(v).strictly_contains(p),
            _ => false,
        })
    }

    fn crosses_segment(&self, a: P, b: P) -> bool {
        self.intersects_segment_exact(a, b)
    }

    fn blocks_path(&self, pivot: P, a: P, b: P) -> bool {
        let (lo, hi) = bounds(a, b);
        self.any_shape_in(lo, hi, |s| match self.shape(s) {
            Some(ShapeRef::Box(r)) => r.meets_segment(a, b),
            Some(ShapeRef::Polygon(v)) => Convex::new(v).meets_segment(a, b),
            Some(ShapeRef::Wall(w)) => w.blocking_segment(pivot, a, b).is_some(),
            None => false,
        })
    }

    fn face(&self, pivot: P, a: P, b: P) -> Option<Face> {
        let (lo, hi) = bounds(a, b);
        let mut best: Option<(u32, Face)> = None;
        self.any_shape_in(lo, hi, |s| {
            if best.is_some_and(|(b, _)| b <= s) {
                return false;
            }
            let solid = |meets: bool, c: Convex<'_>| {
                if meets { c.entry_face(a, b).map(|(from, edge)| Face { from, edge, solid: true }) } else { None }
            };
            let face = match self.shape(s) {
                Some(ShapeRef::Box(r)) => solid(r.meets_segment(a, b), Convex::new(&r.vertices())),
                Some(ShapeRef::Polygon(v)) => {
                    let c = Convex::new(v);
                    solid(c.meets_segment(a, b), c)
                }
                Some(ShapeRef::Wall(w)) => {
                    w.blocking_segment(pivot, a, b).map(|[c, d]| Face { from: c, edge: d - c, solid: false })
                }
                None => None,
            };
            if let Some(f) = face {
                best = Some((s, f));
            }
            false
        });
        best.map(|(_, f)| f)
    }
}
