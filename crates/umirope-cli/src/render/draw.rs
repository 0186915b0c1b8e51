//! Scene drawing: the snapshots of one frame, the scenery and the overlay
//! text painted into a [`Canvas`] by [`draw`].

use umirope_harness::backend::Snapshot;
use umirope_harness::spec::{Scene, ShapeSpec};

use super::canvas::Canvas;
use super::layout::{Cell, LINE, TextOf, layout, text_layout};
use super::theme::{self, rope_colour};

/// Disc radius of a free end, px.
const FREE_R: i32 = 3;
/// Disc radius of a locked end, px.
const LOCKED_R: i32 = 4;
/// Half side of a point's square, px (a 5×5 square).
const POINT_HALF: i32 = 2;

/// Draws `snaps` (one per rope, in scene order) at frame `frame`, laid out
/// per `scene.view` (see the module doc).
///
/// Rope `i`'s label is `labels[i]` if present and non-empty, else
/// `scene.ropes[i].name`, else [`default_label`](super::default_label); its ends are drawn locked
/// or free per `scene.ropes[i]` (free if the scene has no such rope). Each
/// rope is its polyline A → points → B in [`rope_colour`]`(i)`, its own
/// points (pulleys, `scene.ropes[i].points`) as filled 5×5 squares and any
/// other point (a wrap point on a scenery corner) as a 7×7 ring, the ends
/// as discs ([`theme::LOCKED_END`], radius 4, or [`theme::FREE_END`],
/// radius 3), all clipped to the rope's cell, over the scene's scenery
/// (solids filled in [`theme::SCENERY`], outlines and walls in
/// [`theme::SCENERY_EDGE`]). A cell that holds several ropes
/// (`columns == 0`) marks each label and length line with a swatch of the
/// rope's colour.
#[must_use]
pub fn draw(scene: &Scene, snaps: &[Snapshot], labels: &[String], frame: u32) -> Canvas {
    let view = &scene.view;
    let mut c = Canvas::new(view.width, view.height, theme::BACKGROUND);
    let (cells, of) = layout(view, snaps.len());
    for cell in &cells {
        let w = cell.world_rect();
        c.fill_rect(w.x, w.y, w.w, w.h, theme::WORLD);
        c.rect(cell.rect.x, cell.rect.y, cell.rect.w, cell.rect.h, theme::BORDER);
    }

    // scenery under everything: solids filled (dim) and outlined, walls as lines
    for cell in &cells {
        draw_scenery(&mut c, cell, &scene.scenery);
    }

    // ropes, then points, then ends, so ends sit on top
    for (i, s) in snaps.iter().enumerate() {
        let cell = &cells[of[i]];
        let mut prev = cell.to_px(s.a);
        for &p in s.points.iter().chain(std::iter::once(&s.b)) {
            let q = cell.to_px(p);
            c.line_in(cell.rect, prev[0], prev[1], q[0], q[1], rope_colour(i));
            prev = q;
        }
    }
    for (i, s) in snaps.iter().enumerate() {
        let cell = &cells[of[i]];
        let pulleys = scene.ropes.get(i).map_or(&[][..], |r| &r.points[..]);
        for &p in &s.points {
            let [x, y] = cell.to_pixel(p);
            if pulleys.iter().any(|q| (q[0] - p[0]).abs() < 1e-4 && (q[1] - p[1]).abs() < 1e-4) {
                c.dot_in(cell.rect, x, y, POINT_HALF, theme::POINT);
            } else {
                // a wrap point (not one of the rope's own points): a ring
                let h = POINT_HALF + 1;
                for d in -h..=h {
                    for (dx, dy) in [(d, -h), (d, h), (-h, d), (h, d)] {
                        c.put_in(cell.rect, x + i64::from(dx), y + i64::from(dy), theme::POINT);
                    }
                }
            }
        }
        let spec = scene.ropes.get(i);
        for (pos, locked) in [(s.a, spec.is_some_and(|r| r.a.locked)), (s.b, spec.is_some_and(|r| r.b.locked))] {
            let [x, y] = cell.to_pixel(pos);
            let (r, col) = if locked { (LOCKED_R, theme::LOCKED_END) } else { (FREE_R, theme::FREE_END) };
            c.disc_in(cell.rect, x, y, r, col);
        }
    }

    // text: labels top-left, frame top-right, lengths bottom-left; a
    // shared cell's swatches mark each rope's first label line and lengths
    let shared = of.len() > 1 && scene.view.columns == 0;
    let mut marked = vec![false; snaps.len()];
    for t in text_layout(scene, snaps, labels, frame) {
        if shared {
            match t.of {
                TextOf::Label(i) if !marked[i] => {
                    marked[i] = true;
                    c.fill_rect(t.x - LINE, t.y + 1, 6, 6, rope_colour(i));
                }
                TextOf::Lengths(i) => c.fill_rect(t.x - LINE, t.y + 1, 6, 6, rope_colour(i)),
                _ => {}
            }
        }
        t.paint(&mut c);
    }
    c
}

/// The scene's scenery in `cell`: boxes and convex polygons filled in
/// [`theme::SCENERY`] and outlined in [`theme::SCENERY_EDGE`], polylines
/// (walls) as lines in the edge colour.
fn draw_scenery(c: &mut Canvas, cell: &Cell, scenery: &[ShapeSpec]) {
    let outline = |c: &mut Canvas, pts: &[[f64; 2]], closed: bool| {
        let n = pts.len();
        let segs = if closed { n } else { n.saturating_sub(1) };
        for k in 0..segs {
            let (p, q) = (pts[k], pts[(k + 1) % n]);
            c.line_in(cell.rect, p[0], p[1], q[0], q[1], theme::SCENERY_EDGE);
        }
    };
    for shape in scenery {
        match shape {
            ShapeSpec::Box { min, max } => {
                let pts = [*min, [max[0], min[1]], *max, [min[0], max[1]]].map(|p| cell.to_px(p));
                c.fill_convex_in(cell.rect, &pts, theme::SCENERY);
                outline(c, &pts, true);
            }
            ShapeSpec::Convex(v) => {
                let pts: Vec<[f64; 2]> = v.iter().map(|&p| cell.to_px(p)).collect();
                c.fill_convex_in(cell.rect, &pts, theme::SCENERY);
                outline(c, &pts, true);
            }
            ShapeSpec::Polyline { points, closed } => {
                let pts: Vec<[f64; 2]> = points.iter().map(|&p| cell.to_px(p)).collect();
                outline(c, &pts, *closed);
            }
        }
    }
}
