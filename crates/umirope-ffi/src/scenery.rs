//! `scenery`: the core's `ArrayScenery` for C, over the engine's own
//! arrays of boxes, convex polygons and polylines, with its derived memory
//! in a caller buffer.
//!
//! # The scenery's memory
//!
//! A [`UmiropeScenery`] is a small fixed block ([`UMIROPE_SCENERY_WORDS`]
//! words) that refers to two kinds of caller memory, both of which must
//! stay where they are, unchanged, while the scenery is used:
//!
//! - the engine's shape arrays ([`UmiropeSceneryDesc`]: boxes, convex
//!   polygons and polylines as raw 16.16 coordinates), read in place;
//! - one buffer of 64-bit words for what the scenery derives from them —
//!   the views of the shapes the core reads, its convex corners and its
//!   grid — of the length [`umirope_scenery_sizes`] gives.
//!
//! The buffer is laid out as: the boxes as the core's `Rect`s, one view
//! (pointer and length) per polygon, one per polyline, the corners, the
//! grid's two rows of cell starts, and its entries, each part starting on
//! a word. Nothing is allocated.
//!
//! A scenery holds pointers: unlike a rope it is not plain data to save or
//! send. Rebuild it from the level's arrays with [`umirope_scenery_init`].

use core::mem::{align_of, size_of};

use umirope::wrap::{ArrayScenery, ArraySceneryError, Buffers, Corner, CornerId, Polyline, Rect, Shapes, Sizes};
use umirope::{Fx, Vec2};

use crate::slot::{c_vec, checked, fx, get, put, run};
use crate::{UmiropeStatus, UmiropeVec2};

/// A solid axis-aligned box, `min` to `max` (raw 16.16 px, y down; each
/// component of `min` strictly below `max`'s, both in the domain).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct UmiropeBox {
    /// Top-left corner.
    pub min: UmiropeVec2,
    /// Bottom-right corner.
    pub max: UmiropeVec2,
}

/// A solid strictly convex polygon: `count` (at least 3) vertices at
/// `points`, in either winding (its corners are numbered clockwise on
/// screen whichever it is: `UmiropeSceneryDesc`).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct UmiropePolygon {
    /// The vertices, in order.
    pub points: *const UmiropeVec2,
    /// How many.
    pub count: usize,
}

/// A zero-thickness wall through `count` points (at least 2, or 3 if
/// closed; no zero-length segment, no fold back), closed back to the first
/// if `closed` is 1.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct UmiropePolyline {
    /// The points, in order.
    pub points: *const UmiropeVec2,
    /// How many.
    pub count: usize,
    /// 1 if the last point joins the first, 0 if not.
    pub closed: u8,
}

/// The engine's scenery: three arrays (each may be null with a count of
/// 0) and the grid's cell size.
///
/// Corner ids, which wrap events carry, run in order through every box's
/// four corners, then each polygon's, then each polyline's convex corners;
/// `umirope_scenery_corner()` says where each one is. Within a shape:
///
/// - a box's four run clockwise on screen (+y down) from `min`: `min`,
///   (`max.x`, `min.y`), `max`, (`min.x`, `max.y`);
/// - a polygon's run clockwise on screen too, one a vertex: from `v0`
///   forward (`v0`, `v1`, …) if its vertices are stored clockwise, from
///   the last back (`vₙ₋₁`, …, `v0`) if they are stored counter-clockwise;
/// - a polyline's convex corners (its open ends and every vertex where it
///   bends) run in the order of its points.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct UmiropeSceneryDesc {
    /// Solid boxes.
    pub boxes: *const UmiropeBox,
    /// How many.
    pub box_count: usize,
    /// Solid convex polygons.
    pub polygons: *const UmiropePolygon,
    /// How many.
    pub polygon_count: usize,
    /// Walls.
    pub polylines: *const UmiropePolyline,
    /// How many.
    pub polyline_count: usize,
    /// The grid's cells are `2^cell_log2` px square, `cell_log2` in
    /// `[2, 12]`: about a frame's sweep, 16 to 64 px for ropes of 100 px.
    pub cell_log2: u8,
}

/// What a scenery needs (`umirope_scenery_sizes()`).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct UmiropeScenerySizes {
    /// The 64-bit words of memory `umirope_scenery_init()` needs.
    pub words: usize,
    /// Of which: the convex corners (a wrap event's corner id is below
    /// this).
    pub corners: usize,
    /// The grid's cell starts (two rows of cells + 1).
    pub cells: usize,
    /// The grid's entries (one per corner, one per shape and cell its box
    /// overlaps).
    pub entries: usize,
}

/// Size of a `UmiropeScenery` in 64-bit words.
pub const UMIROPE_SCENERY_WORDS: usize = 24;

/// A scenery: opaque to C, `UMIROPE_SCENERY_WORDS` words; declare it
/// anywhere and call `umirope_scenery_init()`. It refers to the engine's
/// arrays and its memory buffer (as `umirope_scenery_init()` says): it is
/// not a snapshot, but
/// it may be copied with `memcpy` (it holds no pointer to itself).
///
/// What is checked, and what is trusted: every call that takes a scenery
/// checks its own words — the scenery tag (`NOT_INITIALIZED` without it)
/// and a check word over all the others that `umirope_scenery_init()`
/// wrote (`CORRUPT` if any changed: any change confined to one 64-bit
/// word is always caught, a change to several all but certainly, with
/// odds of about 2⁻⁶⁴ of a miss). That costs 23 multiplies a call,
/// whatever the scenery's size. What the scenery points to — the memory
/// buffer and the engine's shape arrays — is trusted, not checked: they
/// must stay as `umirope_scenery_init()` left them (its Safety section),
/// and a change there is undefined behaviour.
#[repr(C)]
pub struct UmiropeScenery {
    pub(crate) opaque: [u64; UMIROPE_SCENERY_WORDS],
}

/// Which list of a `UmiropeSceneryDesc` a report names.
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UmiropeShapeList {
    /// None (the problem is not a shape's).
    None = 0,
    /// `boxes`.
    Boxes = 1,
    /// `polygons`.
    Polygons = 2,
    /// `polylines`.
    Polylines = 3,
}

/// What is wrong with a scenery (`umirope_scenery_check()`).
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UmiropeShapeProblem {
    /// Nothing: the scenery is valid.
    None = 0,
    /// A vertex outside the domain: a coordinate with |x| > 16384 − 2⁻¹⁶
    /// px (raw |bits| > 1073741823; ±16384 itself is outside).
    OutsideDomain = 1,
    /// A box whose `min` is not below its `max` in x and y.
    MinNotBelowMax = 2,
    /// A polygon with fewer than 3 vertices, or a polyline with fewer than
    /// 2 points (3 if closed).
    TooFewPoints = 3,
    /// A polygon that is not strictly convex.
    NotConvex = 4,
    /// A polyline with two equal consecutive points.
    ZeroLengthSegment = 5,
    /// A polyline that folds back on itself.
    FoldsBack = 6,
    /// `cell_log2` outside `[2, 12]`.
    CellLog2 = 7,
    /// More shapes, corners or grid entries than a 32-bit index holds.
    TooLarge = 8,
    /// The memory buffer is shorter than `umirope_scenery_sizes()` says
    /// (`needed` and `given` in words).
    BufferTooSmall = 9,
    /// A null array or points pointer with a non-zero count.
    NullPointer = 10,
    /// An array or points pointer not aligned for its type.
    Misaligned = 11,
    /// A polyline's `closed` that is neither 0 nor 1.
    InvalidFlag = 12,
    /// A count too large to be an array in memory.
    CountTooLarge = 13,
}

/// The verdict on a scenery (`umirope_scenery_check()`): the status
/// `umirope_scenery_init()` would return and, if it is not `OK`, what is
/// wrong and where.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct UmiropeSceneryReport {
    /// What `umirope_scenery_init()` would return.
    pub status: UmiropeStatus,
    /// The problem (`UmiropeShapeProblem` value).
    pub problem: u32,
    /// The list of the shape at fault (`UmiropeShapeList` value).
    pub list: u32,
    /// Its index in that list.
    pub index: usize,
    /// For `BUFFER_TOO_SMALL`, the words needed; for `CELL_LOG2`, the
    /// largest allowed (12); else 0.
    pub needed: usize,
    /// For `BUFFER_TOO_SMALL`, the words given; for `CELL_LOG2`, the value
    /// given; else 0.
    pub given: usize,
}

/// Where a scenery corner is (`umirope_scenery_corner()`).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct UmiropeCorner {
    /// Its position, raw 16.16 px.
    pub pos: UmiropeVec2,
    /// Its shape's index, counting through boxes, polygons, then polylines.
    pub shape: u32,
    /// 1 for a solid's corner (box or polygon), 0 for a wall's.
    pub solid: u8,
}

// ---------------------------------------------------------------------------
// the scenery's storage
// ---------------------------------------------------------------------------

/// The tag of an initialised scenery: "UMS" and version 1.
const SCENERY_MAGIC: u64 = 0x554D_5301;

/// The scenery as the core holds it: it refers to the caller's memory,
/// which the caller keeps alive and unchanged while it is used.
pub(crate) type Held = ArrayScenery<'static>;

/// Where the core's scenery starts in a `UmiropeScenery`, bytes.
const HELD_AT: usize = 8;

/// The bytes of the core scenery's fields: eight slices (the three shape
/// lists, the corners, the grid's two rows of starts and two of items),
/// the grid's five `u32`s and the fingerprint. The rest of its size is
/// padding, after the grid (the one field of alignment 4, which the
/// compiler lays out after the fields of alignment 8): it is zeroed after
/// the scenery is written, so that every byte of a scenery is a function
/// of its level (two made from one level compare equal under `memcmp`).
const HELD_FIELDS: usize = 8 * size_of::<&[u32]>() + 5 * size_of::<u32>() + size_of::<u64>();

/// The word of a `UmiropeScenery` that holds its check word
/// ([`check_word`]): the last.
const CHECK_AT: usize = UMIROPE_SCENERY_WORDS - 1;

/// The check word of a scenery's other words: `h ← (h ⊕ wᵢ)·K` over
/// words 0 to [`CHECK_AT`] − 1 (`K` odd, so each step is a bijection of
/// `h`: any change confined to one word changes the result, and a change
/// to several is missed with odds of about 2⁻⁶⁴). 23 multiplies.
fn check_word(w: &[u64; UMIROPE_SCENERY_WORDS]) -> u64 {
    w.iter().take(CHECK_AT).fold(0x9E37_79B9_7F4A_7C15, |h, &x| (h ^ x).wrapping_mul(0xBF58_476D_1CE4_E5B9))
}

/// A point, as the core reads it (`Vec2<Fx>` has `UmiropeVec2`'s layout).
pub(crate) type P = Vec2<Fx>;
/// A polygon's view, as the core reads it.
type PolygonView = &'static [P];

const _: () = {
    assert!(HELD_AT + size_of::<Held>() <= CHECK_AT * 8, "UMIROPE_SCENERY_WORDS is too small");
    // the padding is the tail (see HELD_FIELDS); a core scenery with
    // other fields is a layout to look at again
    assert!(size_of::<Held>() == HELD_FIELDS.next_multiple_of(align_of::<Held>()) && HELD_FIELDS < size_of::<Held>());
    assert!(align_of::<Held>() <= 8 && align_of::<UmiropeScenery>() == 8);
    // the C vertices are read in place as the core's points
    assert!(size_of::<P>() == size_of::<UmiropeVec2>() && align_of::<P>() == align_of::<UmiropeVec2>());
    assert!(core::mem::offset_of!(UmiropeVec2, y) == 4);
    // every part of the memory buffer starts on a word
    assert!(align_of::<Rect>() <= 8 && align_of::<PolygonView>() <= 8 && align_of::<Polyline<'static>>() <= 8);
    assert!(align_of::<Corner>() <= 8 && align_of::<u32>() <= 8);
};

/// The scenery behind `scenery`, checked: non-null, aligned, initialised,
/// its words unchanged since `umirope_scenery_init()` wrote them (its
/// check word, [`check_word`]).
///
/// # Safety
/// `scenery` is null or points to `UMIROPE_SCENERY_WORDS` readable
/// words; if they are a scenery's that `umirope_scenery_init()` wrote
/// (whatever was changed in them since), its arrays and memory are alive
/// and unchanged.
pub(crate) unsafe fn held<'a>(scenery: *const UmiropeScenery) -> Result<&'a Held, UmiropeStatus> {
    checked(scenery)?;
    // SAFETY: non-null and aligned; the caller guarantees the words (plain
    // integers: any bits are a value).
    let words = unsafe { &(*scenery).opaque };
    if words[0] != SCENERY_MAGIC {
        return Err(UmiropeStatus::NotInitialized);
    }
    if check_word(words) != words[CHECK_AT] {
        return Err(UmiropeStatus::Corrupt);
    }
    // SAFETY: the tag and the check word say `umirope_scenery_init` wrote
    // these bytes as a scenery, and the caller keeps what it refers to
    // alive.
    Ok(unsafe { &*scenery.cast::<u8>().add(HELD_AT).cast::<Held>() })
}

// ---------------------------------------------------------------------------
// reading the engine's arrays
// ---------------------------------------------------------------------------

/// What is wrong, with where: the report without its status.
type Fault = (UmiropeStatus, UmiropeShapeProblem, UmiropeShapeList, usize, usize, usize);

fn fault(status: UmiropeStatus, problem: UmiropeShapeProblem, list: UmiropeShapeList, index: usize) -> Fault {
    (status, problem, list, index, 0, 0)
}

/// The `count` values at `p`, checked: null only with a count of 0,
/// aligned, and a count that fits in memory.
///
/// # Safety
/// `p` is null or points to `count` readable values that stay alive and
/// unchanged while the slice is used.
unsafe fn array<'a, T>(p: *const T, count: usize, list: UmiropeShapeList, index: usize) -> Result<&'a [T], Fault> {
    use UmiropeShapeProblem as Pr;
    if count == 0 {
        return Ok(&[]);
    }
    if count > isize::MAX.cast_unsigned() >> 6 {
        return Err(fault(UmiropeStatus::OutOfRange, Pr::CountTooLarge, list, index));
    }
    match checked(p) {
        Err(UmiropeStatus::NullPointer) => Err(fault(UmiropeStatus::NullPointer, Pr::NullPointer, list, index)),
        Err(_) => Err(fault(UmiropeStatus::Misaligned, Pr::Misaligned, list, index)),
        // SAFETY: non-null, aligned, and the caller guarantees `count`
        // readable values (fewer than isize::MAX bytes: counts are capped
        // at 2⁵⁷ values of at most 64 bytes).
        Ok(()) => Ok(unsafe { core::slice::from_raw_parts(p, count) }),
    }
}

/// A polygon's or polyline's points as the core's points.
///
/// # Safety
/// As [`array`].
unsafe fn points<'a>(
    p: *const UmiropeVec2,
    count: usize,
    list: UmiropeShapeList,
    index: usize,
) -> Result<&'a [P], Fault> {
    // SAFETY: forwarded from the caller.
    let v = unsafe { array(p, count, list, index) }?;
    // SAFETY: `Vec2<Fx>` is `#[repr(C)]` over two `Fx`, each a
    // `#[repr(transparent)]` `i32`: `UmiropeVec2`'s layout (checked above),
    // and every bit pattern is a value.
    Ok(unsafe { core::slice::from_raw_parts(v.as_ptr().cast::<P>(), v.len()) })
}

/// The engine's three arrays, checked as arrays (not yet as shapes).
struct Arrays<'a> {
    boxes: &'a [UmiropeBox],
    polygons: &'a [UmiropePolygon],
    polylines: &'a [UmiropePolyline],
    cell_log2: u8,
}

/// # Safety
/// `d`'s pointers are null or point to their counts of readable values.
unsafe fn arrays<'a>(d: &UmiropeSceneryDesc) -> Result<Arrays<'a>, Fault> {
    use UmiropeShapeList as L;
    // SAFETY: forwarded from the caller.
    unsafe {
        Ok(Arrays {
            boxes: array(d.boxes, d.box_count, L::Boxes, 0)?,
            polygons: array(d.polygons, d.polygon_count, L::Polygons, 0)?,
            polylines: array(d.polylines, d.polyline_count, L::Polylines, 0)?,
            cell_log2: d.cell_log2,
        })
    }
}

fn rect(b: &UmiropeBox) -> Rect {
    Rect { min: fx(b.min), max: fx(b.max) }
}

/// The report of a core error about one shape (or none), at `index` in
/// `list`.
fn core_fault(e: ArraySceneryError, list: UmiropeShapeList, index: usize) -> Fault {
    use UmiropeShapeProblem as Pr;
    match e {
        ArraySceneryError::Shape { problem, .. } => {
            // the core's texts (`umirope::wrap::shape`, `array`), each a
            // problem of its own; tests hold every one to its value
            let p = match problem.as_bytes() {
                b"a corner outside the domain"
                | b"a vertex outside (-16384, 16384) px"
                | b"a point outside (-16384, 16384) px" => Pr::OutsideDomain,
                b"min is not below max" => Pr::MinNotBelowMax,
                b"fewer than 3 vertices" | b"too few points (2, or 3 if closed)" => Pr::TooFewPoints,
                b"not strictly convex" => Pr::NotConvex,
                b"a zero-length segment" => Pr::ZeroLengthSegment,
                _ => Pr::FoldsBack,
            };
            fault(UmiropeStatus::InvalidShape, p, list, index)
        }
        ArraySceneryError::CellLog2 { given, .. } => {
            (UmiropeStatus::OutOfRange, Pr::CellLog2, UmiropeShapeList::None, 0, 12, usize::from(given))
        }
        // `TooLarge`, and a buffer the layout below sized (never short)
        _ => fault(UmiropeStatus::OutOfRange, Pr::TooLarge, UmiropeShapeList::None, 0),
    }
}

/// The scenery's parts in its memory buffer (module doc): byte offsets,
/// each on a word, and the words in all.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
struct Layout {
    sizes: Sizes,
    rects: usize,
    polygons: usize,
    polylines: usize,
    corners: usize,
    cells: usize,
    entries: usize,
    words: usize,
}

impl Layout {
    /// The parts for `boxes`, `polygons` and `polylines` shapes and the
    /// core's `sizes`; `None` if the bytes overflow.
    fn of(boxes: usize, polygons: usize, polylines: usize, sizes: Sizes) -> Option<Self> {
        let mut at = 0usize;
        let mut part = |count: usize, size: usize| -> Option<usize> {
            let start = at;
            let bytes = count.checked_mul(size)?.checked_add(7)? & !7;
            at = at.checked_add(bytes)?;
            Some(start)
        };
        let rects = part(boxes, size_of::<Rect>())?;
        let polygons = part(polygons, size_of::<PolygonView>())?;
        let polylines = part(polylines, size_of::<Polyline<'static>>())?;
        let corners = part(sizes.corners, size_of::<Corner>())?;
        let cells = part(sizes.cells, size_of::<u32>())?;
        let entries = part(sizes.entries, size_of::<u32>())?;
        // below isize::MAX bytes, so that the buffer can be one slice
        if at > isize::MAX.cast_unsigned() {
            return None;
        }
        Some(Self { sizes, rects, polygons, polylines, corners, cells, entries, words: at >> 3 })
    }
}

/// Checks every shape through the core, one at a time (their views need
/// no memory that way), and sizes the scenery: each shape's corners and
/// grid entries are its own in any grid (a cell is a shift of the
/// coordinates), and the grid's cells follow from the box around every
/// vertex, which a polyline across it spans.
fn analyse(a: &Arrays<'_>) -> Result<Layout, Fault> {
    use UmiropeShapeList as L;
    let too_large = || fault(UmiropeStatus::OutOfRange, UmiropeShapeProblem::TooLarge, L::None, 0);
    let c = a.cell_log2;
    ArrayScenery::sizes(&Shapes::default(), c).map_err(|e| core_fault(e, L::None, 0))?;
    let (mut corners, mut entries) = (0usize, 0usize);
    let (mut lo, mut hi) = (Vec2::new(Fx::MAX, Fx::MAX), Vec2::new(Fx::MIN, Fx::MIN));
    let mut add = |s: Sizes, pts: &mut dyn Iterator<Item = P>| -> Result<(), Fault> {
        corners = corners.checked_add(s.corners).ok_or_else(too_large)?;
        entries = entries.checked_add(s.entries).ok_or_else(too_large)?;
        for p in pts {
            lo = Vec2::new(lo.x.min(p.x), lo.y.min(p.y));
            hi = Vec2::new(hi.x.max(p.x), hi.y.max(p.y));
        }
        Ok(())
    };
    for (i, b) in a.boxes.iter().enumerate() {
        let r = [rect(b)];
        let s = ArrayScenery::sizes(&Shapes { boxes: &r, ..Shapes::default() }, c)
            .map_err(|e| core_fault(e, L::Boxes, i))?;
        add(s, &mut [r[0].min, r[0].max].into_iter())?;
    }
    for (i, g) in a.polygons.iter().enumerate() {
        // SAFETY: the caller of `arrays` guarantees the polygons' points.
        let pts = unsafe { points(g.points, g.count, L::Polygons, i) }?;
        let one = [pts];
        let s = ArrayScenery::sizes(&Shapes { polygons: &one, ..Shapes::default() }, c)
            .map_err(|e| core_fault(e, L::Polygons, i))?;
        add(s, &mut pts.iter().copied())?;
    }
    for (i, l) in a.polylines.iter().enumerate() {
        // SAFETY: as above.
        let pts = unsafe { points(l.points, l.count, L::Polylines, i) }?;
        let closed = match l.closed {
            0 => false,
            1 => true,
            _ => return Err(fault(UmiropeStatus::InvalidEnum, UmiropeShapeProblem::InvalidFlag, L::Polylines, i)),
        };
        let one = [Polyline { points: pts, closed }];
        let s = ArrayScenery::sizes(&Shapes { polylines: &one, ..Shapes::default() }, c)
            .map_err(|e| core_fault(e, L::Polylines, i))?;
        add(s, &mut pts.iter().copied())?;
    }
    let shapes = a.boxes.len().checked_add(a.polygons.len()).and_then(|n| n.checked_add(a.polylines.len()));
    if shapes.is_none_or(|n| u32::try_from(n).is_err()) || u32::try_from(entries).is_err() {
        return Err(too_large());
    }
    let cells = if corners == 0 && lo.x > hi.x {
        ArrayScenery::sizes(&Shapes::default(), c).map_err(|e| core_fault(e, L::None, 0))?.cells
    } else {
        // every valid shape spans more than a point, so lo ≠ hi
        let span = [lo, hi];
        let one = [Polyline { points: &span, closed: false }];
        ArrayScenery::sizes(&Shapes { polylines: &one, ..Shapes::default() }, c)
            .map_err(|e| core_fault(e, L::None, 0))?
            .cells
    };
    if u32::try_from(cells).is_err() {
        return Err(too_large());
    }
    let sizes = Sizes { corners, cells, entries };
    Layout::of(a.boxes.len(), a.polygons.len(), a.polylines.len(), sizes).ok_or_else(too_large)
}

/// Reads and analyses the description behind `desc`.
///
/// # Safety
/// `desc` is null or readable, its arrays as [`arrays`] needs.
unsafe fn described<'a>(desc: *const UmiropeSceneryDesc) -> Result<(Arrays<'a>, Layout), Fault> {
    checked(desc).map_err(|s| fault(s, UmiropeShapeProblem::None, UmiropeShapeList::None, 0))?;
    // SAFETY: checked; the caller guarantees it is readable.
    let d = unsafe { get(desc) };
    // SAFETY: forwarded from the caller.
    let a = unsafe { arrays(&d) }?;
    let l = analyse(&a)?;
    Ok((a, l))
}

// ---------------------------------------------------------------------------
// scenery calls
// ---------------------------------------------------------------------------

/// Checks the scenery `desc` describes and writes what it needs to `out`:
/// the words of memory `umirope_scenery_init()` takes, and the counts the
/// core derives. Ask once (at start-up, or while making the level) and
/// declare the memory statically.
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED` (for `desc`, `out`, or an array of the
/// description); `INVALID_SHAPE` for an invalid shape, `INVALID_ENUM` for a
/// polyline's `closed` that is neither 0 nor 1, `OUT_OF_RANGE` for
/// `cell_log2` outside `[2, 12]` or a scenery too large to index
/// (`umirope_scenery_check()` says which shape and what).
///
/// # Safety
/// `desc` is null or points to a readable description whose arrays (and
/// each shape's points) are null or readable for their counts; `out` is
/// null or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_scenery_sizes(
    desc: *const UmiropeSceneryDesc,
    out: *mut UmiropeScenerySizes,
) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let (_, l) = unsafe { described(desc) }.map_err(|f| f.0)?;
        checked(out)?;
        let s = UmiropeScenerySizes {
            words: l.words,
            corners: l.sizes.corners,
            cells: l.sizes.cells,
            entries: l.sizes.entries,
        };
        // SAFETY: checked; the caller guarantees it is writable.
        unsafe { put(out, s) };
        Ok(())
    })
}

/// Says what `umirope_scenery_init()` would make of `desc` with `words`
/// words of memory: writes the status it would return to `out->status`
/// and, if that is not `OK`, the problem, the shape at fault (its list and
/// index) and, for a short buffer, the words needed and given.
///
/// Returns `OK` when it wrote the report (whatever the verdict).
///
/// # Errors
/// `NULL_POINTER` or `MISALIGNED` for `out`; then nothing is written.
///
/// # Safety
/// As `umirope_scenery_sizes()`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_scenery_check(
    desc: *const UmiropeSceneryDesc,
    words: usize,
    out: *mut UmiropeSceneryReport,
) -> UmiropeStatus {
    run(|| {
        checked(out)?;
        // SAFETY: forwarded from the caller.
        let f = match unsafe { described(desc) } {
            Ok((_, l)) if l.words > words => (
                UmiropeStatus::BufferTooSmall,
                UmiropeShapeProblem::BufferTooSmall,
                UmiropeShapeList::None,
                0,
                l.words,
                words,
            ),
            Ok(_) => fault(UmiropeStatus::Ok, UmiropeShapeProblem::None, UmiropeShapeList::None, 0),
            Err(f) => f,
        };
        let (status, problem, list, index, needed, given) = f;
        let r = UmiropeSceneryReport { status, problem: problem as u32, list: list as u32, index, needed, given };
        // SAFETY: checked; the caller guarantees it is writable.
        unsafe { put(out, r) };
        Ok(())
    })
}

/// Builds the scenery `desc` describes into `scenery`, over `words` words
/// of memory at `memory` (at least `umirope_scenery_sizes()`'s `words`):
/// validates every shape, then lays out the core's views of the shapes,
/// its convex corners and its grid in `memory`. The shape arrays are read
/// in place from then on.
///
/// While the scenery is used, the shape arrays, their points and `memory`
/// must stay where they are and must not change (call it again after
/// changing the level). Every byte it writes is a function of the level
/// and of where its arrays and `memory` are (padding included): two
/// sceneries made from one level over the same memory are equal under
/// `memcmp`, and so are their memories.
///
/// # Errors
/// As `umirope_scenery_sizes()`, for `scenery` too; `BUFFER_TOO_SMALL` if
/// `words` is short; `NULL_POINTER`/`MISALIGNED` for `memory`. On error
/// neither `scenery` nor `memory` is changed.
///
/// # Safety
/// As `umirope_scenery_sizes()`; `scenery` is null or points to a writable
/// `UmiropeScenery`; `memory` is null or points to `words` writable
/// words, used by nothing else while the scenery is.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_scenery_init(
    scenery: *mut UmiropeScenery,
    desc: *const UmiropeSceneryDesc,
    memory: *mut u64,
    words: usize,
) -> UmiropeStatus {
    run(|| {
        checked(scenery)?;
        // SAFETY: forwarded from the caller; the arrays stay alive while
        // the scenery is used (the caller's promise), hence `'static`.
        let (a, l) = unsafe { described::<'static>(desc) }.map_err(|f| f.0)?;
        if l.words > words {
            return Err(UmiropeStatus::BufferTooSmall);
        }
        checked(memory)?;
        let base = memory.cast::<u8>();
        // SAFETY: every write below is inside the caller's `words` words
        // (the layout's parts end at `l.words` ≤ `words`), at an offset on
        // a word, so aligned for every part's type (checked above); each
        // slice is made after its values are written, and the parts do not
        // overlap. The memory is the scenery's alone from now on.
        let held = unsafe {
            base.write_bytes(0, l.words << 3);
            let rects = base.add(l.rects).cast::<Rect>();
            for (i, b) in a.boxes.iter().enumerate() {
                rects.add(i).write(rect(b));
            }
            let polygons = base.add(l.polygons).cast::<PolygonView>();
            for (i, g) in a.polygons.iter().enumerate() {
                // checked by `analyse`
                let pts = points(g.points, g.count, UmiropeShapeList::Polygons, i).unwrap_or(&[]);
                polygons.add(i).write(pts);
            }
            let lines = base.add(l.polylines).cast::<Polyline<'static>>();
            for (i, w) in a.polylines.iter().enumerate() {
                let pts = points(w.points, w.count, UmiropeShapeList::Polylines, i).unwrap_or(&[]);
                lines.add(i).write(Polyline { points: pts, closed: w.closed == 1 });
            }
            let corners = base.add(l.corners).cast::<Corner>();
            for i in 0..l.sizes.corners {
                corners.add(i).write(Corner::default());
            }
            let shapes = Shapes {
                boxes: core::slice::from_raw_parts(rects, a.boxes.len()),
                polygons: core::slice::from_raw_parts(polygons, a.polygons.len()),
                polylines: core::slice::from_raw_parts(lines, a.polylines.len()),
            };
            let buffers = Buffers {
                corners: core::slice::from_raw_parts_mut(corners, l.sizes.corners),
                cells: core::slice::from_raw_parts_mut(base.add(l.cells).cast::<u32>(), l.sizes.cells),
                entries: core::slice::from_raw_parts_mut(base.add(l.entries).cast::<u32>(), l.sizes.entries),
            };
            ArrayScenery::new(shapes, buffers, a.cell_log2)
        };
        // `analyse` ran the core's checks on every shape and sized the
        // buffers: the core accepts what it accepted
        let held = held.map_err(|e| core_fault(e, UmiropeShapeList::None, 0).0)?;
        // SAFETY: checked non-null and aligned; the caller guarantees it
        // is writable; the scenery fits (checked at compile time).
        unsafe {
            let s = scenery.cast::<u8>();
            s.write_bytes(0, size_of::<UmiropeScenery>());
            s.add(HELD_AT).cast::<Held>().write(held);
            // the padding after the fields, which the write may have left
            // as anything
            s.add(HELD_AT + HELD_FIELDS).write_bytes(0, size_of::<Held>() - HELD_FIELDS);
            s.cast::<u64>().write(SCENERY_MAGIC);
            let check = check_word(&(*scenery).opaque);
            s.cast::<u64>().add(CHECK_AT).write(check);
        }
        Ok(())
    })
}

/// Writes the number of convex corners of the scenery to `out` (a wrap
/// event's corner id is below it).
///
/// # Errors
/// `NULL_POINTER`, `MISALIGNED`; `NOT_INITIALIZED` for a scenery
/// `umirope_scenery_init()` did not make (no scenery tag), `CORRUPT` for
/// one whose words changed since (`UmiropeScenery`).
///
/// # Safety
/// `scenery` is null or a scenery as `umirope_scenery_init()` requires;
/// `out` is null or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_scenery_corner_count(
    scenery: *const UmiropeScenery,
    out: *mut usize,
) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let n = unsafe { held(scenery) }?.corners().len();
        checked(out)?;
        // SAFETY: checked; the caller guarantees it is writable.
        unsafe { put(out, n) };
        Ok(())
    })
}

/// Writes corner `id` of the scenery (a wrap event's `corner`) to `out`.
///
/// # Errors
/// As `umirope_scenery_corner_count()`; `OUT_OF_RANGE` for an id that
/// names no corner.
///
/// # Safety
/// As `umirope_scenery_corner_count()`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umirope_scenery_corner(
    scenery: *const UmiropeScenery,
    id: u32,
    out: *mut UmiropeCorner,
) -> UmiropeStatus {
    run(|| {
        // SAFETY: forwarded from the caller.
        let c = unsafe { held(scenery) }?.corner(CornerId(id)).copied();
        checked(out)?;
        let c = c.ok_or(UmiropeStatus::OutOfRange)?;
        let v = UmiropeCorner { pos: c_vec(c.pos), shape: c.shape, solid: u8::from(c.solid) };
        // SAFETY: checked; the caller guarantees it is writable.
        unsafe { put(out, v) };
        Ok(())
    })
}

/// How a scenery of the core is described to C: the test's way to build
/// the same scenery on both sides.
#[cfg(test)]
pub(crate) fn held_of(scenery: &UmiropeScenery) -> &ArrayScenery<'_> {
    // SAFETY: a test's scenery, made by `umirope_scenery_init`.
    unsafe { held(scenery) }.expect("an initialised scenery")
}
