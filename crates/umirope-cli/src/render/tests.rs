//! The renderer's tests: pixels on the mapped geometry, the layout, the
//! text boxes, and PNG/GIF round trips.

use std::fs::{self, File};
use std::io;
use std::path::{Path, PathBuf};

use super::encode::indexed;
use super::layout::{LINE, MARGIN, fit};
use super::*;
use umirope_harness::backend::Snapshot;
use umirope_harness::spec::{EndSpec, MetricKind, RopeSpec, Scene, SolveSpec, View};

fn end(pos: [f64; 2], locked: bool) -> EndSpec {
    EndSpec { pos, vel: [0.0, 0.0], locked }
}

fn rope(name: &str, a: [f64; 2], b: [f64; 2], points: Vec<[f64; 2]>, metric: MetricKind, locked: bool) -> RopeSpec {
    RopeSpec {
        name: name.into(),
        a: end(a, locked),
        b: end(b, false),
        length: 100.0,
        points,
        metric,
        recip: umirope_harness::spec::RecipKind::default(),
        solve: SolveSpec::Rigid,
        reel: None,
        collision: None,
        drive: None,
    }
}

fn snap(r: &RopeSpec) -> Snapshot {
    let mut pts = vec![r.a.pos];
    pts.extend(&r.points);
    pts.push(r.b.pos);
    let measured = pts.windows(2).map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1])).sum();
    Snapshot {
        a: r.a.pos,
        b: r.b.pos,
        a_bits: None,
        b_bits: None,
        length: r.length,
        measured,
        length_bits: None,
        measured_bits: None,
        points: r.points.clone(),
    }
}

/// Four ropes in a 2×2 grid: straight, one pulley, two wrap points, and
/// one that leaves its cell (clipping).
fn grid_scene() -> Scene {
    Scene {
        title: "grid".into(),
        frames: 60,
        effects: vec![],
        gravity: [0.0, 0.25],
        friction: 1.0,
        substeps: 1,
        reel_program: vec![],
        input: vec![],
        view: View { width: 640, height: 480, columns: 2, origin: [0.0, 0.0], extent: [320.0, 240.0] },
        scenery: vec![],
        ropes: vec![
            rope("Magnitude / Free", [40.0, 60.0], [250.0, 190.0], vec![], MetricKind::Magnitude, false),
            rope("Manhattan / Locked", [160.0, 30.0], [90.0, 200.0], vec![[200.0, 120.5]], MetricKind::Manhattan, true),
            rope(
                "Octagonal / Locked",
                [30.0, 40.0],
                [290.0, 210.0],
                vec![[120.25, 70.75], [200.0, 180.0]],
                MetricKind::Octagonal,
                true,
            ),
            rope("MagnitudeLut / Free", [100.0, 100.0], [700.0, -300.0], vec![], MetricKind::MagnitudeLut, false),
        ],
    }
}

fn snaps(scene: &Scene) -> Vec<Snapshot> {
    scene.ropes.iter().map(snap).collect()
}

fn dist_to_segment(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len2 = dx * dx + dy * dy;
    let t = if len2 == 0.0 { 0.0 } else { (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0) };
    (p[0] - a[0] - t * dx).hypot(p[1] - a[1] - t * dy)
}

/// Every pixel of colour `col` has its centre within `tol` px of some segment.
fn assert_on_segments(c: &Canvas, col: u32, segs: &[([f64; 2], [f64; 2])], tol: f64) -> usize {
    let mut n = 0;
    for y in 0..c.height {
        for x in 0..c.width {
            if c.pixels[(y * c.width + x) as usize] != col {
                continue;
            }
            n += 1;
            let p = [f64::from(x) + 0.5, f64::from(y) + 0.5];
            let d = segs.iter().map(|&(a, b)| dist_to_segment(p, a, b)).fold(f64::INFINITY, f64::min);
            assert!(d <= tol, "pixel ({x}, {y}) of {col:06x} is {d:.3} px from the polyline");
        }
    }
    n
}

#[test]
fn line_pixels_lie_on_the_segment_and_light_both_ends() {
    // hand-seeded: axis-aligned, 45°, steep, shallow, sub-pixel, reversed, a point
    let cases = [
        [3.0, 4.0, 40.0, 4.0],
        [5.5, 5.5, 30.5, 30.5],
        [10.2, 2.7, 13.9, 44.1],
        [44.9, 3.1, 1.2, 9.8],
        [7.3, 7.3, 7.9, 7.6],
        [20.0, 20.0, 20.0, 20.0],
        [3.1, 5.9, 12.7, 14.2],
    ];
    for [x0, y0, x1, y1] in cases {
        let mut c = Canvas::new(48, 48, 0);
        c.line(x0, y0, x1, y1, 0xFF);
        let n = assert_on_segments(&c, 0xFF, &[([x0, y0], [x1, y1])], 0.7072);
        assert!(n as f64 >= (x1 - x0).abs().max((y1 - y0).abs()).floor(), "gaps in {x0},{y0} → {x1},{y1}");
        assert_eq!(c.get(x0.floor() as i64, y0.floor() as i64), Some(0xFF));
        assert_eq!(c.get(x1.floor() as i64, y1.floor() as i64), Some(0xFF));
        // no gaps: each lit pixel (but a lone one) has a lit 8-neighbour
        for y in 0..48_i64 {
            for x in 0..48_i64 {
                if c.get(x, y) == Some(0xFF) && n > 1 {
                    let near = (-1..=1).flat_map(|dy| (-1..=1).map(move |dx| (dx, dy))).filter(|&d| d != (0, 0));
                    assert!(near.into_iter().any(|(dx, dy)| c.get(x + dx, y + dy) == Some(0xFF)));
                }
            }
        }
    }
}

#[test]
fn line_far_outside_or_non_finite_draws_nothing_and_does_not_panic() {
    let mut c = Canvas::new(16, 16, 0);
    c.line(-1e300, 5.0, -1e299, 9.0, 1);
    c.line(f64::NAN, 0.0, 5.0, 5.0, 1);
    c.line(100.0, 100.0, 200.0, 300.0, 1);
    assert!(c.pixels.iter().all(|&p| p == 0));
    // crossing the whole canvas is clipped, not iterated over 1e9 columns
    c.line(-1e9, 8.5, 1e9, 8.5, 1);
    assert_eq!(c.pixels.iter().filter(|&&p| p == 1).count(), 16);
}

#[test]
fn rope_pixels_lie_on_the_mapped_polyline_and_vertices_are_lit() {
    let scene = grid_scene();
    let snaps = snaps(&scene);
    let c = draw(&scene, &snaps, &[], 7);
    let (cells, of) = layout(&scene.view, snaps.len());
    for (i, s) in snaps.iter().enumerate() {
        let cell = &cells[of[i]];
        let mut verts = vec![s.a];
        verts.extend(&s.points);
        verts.push(s.b);
        let px: Vec<[f64; 2]> = verts.iter().map(|&v| cell.to_px(v)).collect();
        let segs: Vec<_> = px.windows(2).map(|w| (w[0], w[1])).collect();
        let n = assert_on_segments(&c, rope_colour(i), &segs, 0.7072);
        assert!(n > 100, "rope {i}: only {n} rope pixels");
        // every rope pixel is inside the rope's own cell
        for y in 0..c.height {
            for x in 0..c.width {
                if c.pixels[(y * c.width + x) as usize] == rope_colour(i) {
                    assert!(cell.rect.contains(i64::from(x), i64::from(y)), "rope {i} leaked to ({x}, {y})");
                }
            }
        }
        // vertices inside the cell are lit: points as squares, ends as discs
        for (k, &v) in verts.iter().enumerate() {
            let [x, y] = cell.to_pixel(v);
            if !cell.rect.contains(x, y) {
                continue;
            }
            let want = if k == 0 && scene.ropes[i].a.locked {
                theme::LOCKED_END
            } else if k == 0 || k == verts.len() - 1 {
                theme::FREE_END
            } else {
                theme::POINT
            };
            assert_eq!(c.get(x, y), Some(want), "rope {i} vertex {k}");
        }
    }
}

#[test]
fn single_cell_draws_every_rope_in_the_full_picture() {
    let mut scene = grid_scene();
    scene.view = View { width: 320, height: 240, columns: 0, origin: [0.0, 0.0], extent: [320.0, 240.0] };
    scene.ropes.truncate(3);
    let snaps = snaps(&scene);
    let c = draw(&scene, &snaps, &[], 0);
    let (cells, _) = layout(&scene.view, 3);
    assert_eq!(cells.len(), 1);
    assert_eq!(cells[0].scale, 1.0);
    // the label swatches are in the rope colour too: skip the text rows
    let mut c2 = c.clone();
    c2.fill_rect(0, 0, 320, MARGIN + 3 * LINE, theme::BACKGROUND);
    c2.fill_rect(0, 240 - MARGIN - 3 * LINE, 320, MARGIN + 3 * LINE, theme::BACKGROUND);
    for (i, s) in snaps.iter().enumerate() {
        let mut verts = vec![s.a];
        verts.extend(&s.points);
        verts.push(s.b);
        let segs: Vec<_> = verts.windows(2).map(|w| (w[0], w[1])).collect();
        assert!(assert_on_segments(&c2, rope_colour(i), &segs, 0.7072) > 100);
    }
}

#[test]
fn letterboxed_view_keeps_aspect_and_centres_the_world() {
    let view = View { width: 400, height: 100, columns: 0, origin: [10.0, 20.0], extent: [100.0, 100.0] };
    let (cells, _) = layout(&view, 1);
    let cell = cells[0];
    assert_eq!(cell.scale, 1.0);
    assert_eq!(cell.to_px([10.0, 20.0]), [150.0, 0.0]);
    assert_eq!(cell.to_px([110.0, 120.0]), [250.0, 100.0]);
    assert_eq!(cell.world_rect(), Rect::new(150, 0, 100, 100));
}

#[test]
fn grid_layout_is_row_major_with_ceil_rows() {
    let view = View { width: 640, height: 480, columns: 2, origin: [0.0, 0.0], extent: [320.0, 160.0] };
    let (cells, of) = layout(&view, 5);
    assert_eq!(cells.len(), 6);
    assert_eq!(of, vec![0, 1, 2, 3, 4]);
    assert_eq!(cells[3].rect, Rect::new(320, 160, 320, 160));
    assert_eq!(cells[4].rect, Rect::new(0, 320, 320, 160));
    assert_eq!(cells[3].to_px([0.0, 0.0]), [320.0, 160.0]);
}

#[test]
fn drawing_the_same_snapshot_twice_is_identical() {
    let scene = grid_scene();
    let snaps = snaps(&scene);
    let labels: Vec<String> = vec!["one".into(), String::new()];
    let a = draw(&scene, &snaps, &labels, 42);
    let b = draw(&scene, &snaps, &labels, 42);
    assert_eq!(a, b);
    // and every pixel is a palette colour (what write_gif relies on)
    assert!(a.pixels.iter().all(|p| theme::PALETTE.contains(p)));
}

#[test]
fn text_lights_pixels_only_in_its_box() {
    let mut c = Canvas::new(200, 30, 0);
    let s = "Magnitude / Free";
    let end = c.text(10, 10, s, 0xFFFFFF);
    assert_eq!(end, 10 + 8 * 16);
    let mut lit = 0;
    for y in 0..30_i64 {
        for x in 0..200_i64 {
            if c.get(x, y) == Some(0xFFFFFF) {
                lit += 1;
                assert!((10..i64::from(end)).contains(&x) && (10..18).contains(&y), "({x}, {y}) outside");
            }
        }
    }
    assert!(lit > 16 * 8, "only {lit} pixels for {s:?}");
    // each non-space glyph paints something in its own 8×8 box
    for (k, ch) in s.chars().enumerate() {
        let x0 = 10 + 8 * k as i64;
        let any = (10..18).any(|y| (x0..x0 + 8).any(|x| c.get(x, y) == Some(0xFFFFFF)));
        assert_eq!(any, ch != ' ', "glyph {k} {ch:?}");
    }
}

#[test]
fn labels_are_drawn_in_each_cells_label_box() {
    let scene = grid_scene();
    let snaps = snaps(&scene);
    let labels = vec!["Magnitude / Free".to_string()];
    let c = draw(&scene, &snaps, &labels, 3);
    let (cells, _) = layout(&scene.view, 4);
    for (i, cell) in cells.iter().enumerate() {
        let r = cell.rect;
        let want = if i == 0 { labels[0].clone() } else { scene.ropes[i].name.clone() };
        let (x0, y0) = (i64::from(r.x + MARGIN), i64::from(r.y + MARGIN));
        let x1 = x0 + 8 * want.len() as i64;
        let text_px = (y0..y0 + 8).flat_map(|y| (x0..x1).map(move |x| (x, y)));
        let lit = text_px.filter(|&(x, y)| c.get(x, y) == Some(theme::TEXT)).count();
        assert!(lit > 8 * want.len(), "cell {i}: {lit} label pixels");
        // and it is exactly the glyphs of the label
        let mut alone = Canvas::new(c.width, c.height, 0);
        alone.text(r.x + MARGIN, r.y + MARGIN, &want, 1);
        for y in y0..y0 + 8 {
            for x in x0..x1 {
                assert_eq!(c.get(x, y) == Some(theme::TEXT), alone.get(x, y) == Some(1), "cell {i} ({x}, {y})");
            }
        }
    }
    // with no labels and no names the spec gives one
    let mut unnamed = scene.clone();
    unnamed.ropes[2].name.clear();
    assert_eq!(default_label(&unnamed.ropes[2]), "Octagonal / Rigid");
}

#[test]
fn long_labels_are_cut_to_their_cell() {
    assert_eq!(fit("abcdef", 6), "abcdef");
    assert_eq!(fit("abcdefg", 6), "abcd..");
    assert_eq!(fit("abc", 1), ".");
    let mut scene = grid_scene();
    scene.view = View { width: 200, height: 200, columns: 2, origin: [0.0, 0.0], extent: [320.0, 240.0] };
    let snaps = snaps(&scene);
    let long = vec!["x".repeat(200); 4];
    let c = draw(&scene, &snaps, &long, 0);
    // cell 0's label stops short of its frame number, inside the cell
    let frame_x = i64::from(100 - MARGIN - GLYPH * 3);
    let mut lit = 0;
    for y in 0..100_i64 {
        for x in 0..100_i64 {
            if c.get(x, y) == Some(theme::TEXT) {
                lit += 1;
                assert!(x < frame_x - i64::from(MARGIN), "({x}, {y})");
            }
        }
    }
    assert!(lit > 0);
    // a label wider than the canvas on a canvas-edge cell does not panic
    let mut edge = Canvas::new(10, 10, 0);
    edge.fill_rect(20, 0, 5, 5, 1);
    edge.fill_rect(-5, -5, 100, 100, 1);
    assert!(edge.pixels.iter().all(|&p| p == 1));
}

/// Many-word labels wrap within their cell and, in a cell too low for
/// them, stop above the lengths with `..`: no line leaves its cell or
/// lies on another, in a grid and in a shared cell.
#[test]
fn wrapped_labels_stay_in_their_cell_and_off_the_lengths() {
    let long = vec!["magnitude+lut256+1, both free, fraction 0.35, and more words than fit".to_string(); 4];
    for (w, h, columns) in [(200, 60, 2), (200, 200, 2), (640, 480, 2), (160, 90, 0), (640, 480, 0)] {
        let mut scene = grid_scene();
        scene.view = View { width: w, height: h, columns, origin: [0.0, 0.0], extent: [320.0, 240.0] };
        let boxes = text_layout(&scene, &snaps(&scene), &long, 360);
        for (i, t) in boxes.iter().enumerate() {
            assert!(t.within.holds(&t.rect()), "{w}×{h}/{columns}: {:?} leaves {:?}", t.text, t.within);
            for u in &boxes[..i] {
                assert!(!t.rect().overlaps(&u.rect()), "{w}×{h}/{columns}: {:?} on {:?}", t.text, u.text);
            }
        }
        let label0: Vec<&str> = boxes.iter().filter(|t| t.of == TextOf::Label(0)).map(|t| t.text.as_str()).collect();
        if (w, h, columns) == (640, 480, 2) {
            assert_eq!(label0.join(" "), long[0], "room enough: the whole label");
            assert!(label0.len() > 1);
        } else if (w, h) == (200, 60) {
            assert!(label0.last().is_some_and(|l| l.ends_with("..")), "{label0:?}");
        }
    }
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("umirope-render-{}-{name}", std::process::id()));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    dir
}

fn dir_names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> =
        fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    v.sort();
    v
}

#[test]
fn png_round_trips() {
    let dir = scratch("png");
    let scene = grid_scene();
    let c = draw(&scene, &snaps(&scene), &[], 1);
    let path = dir.join("grid.png");
    write_png(&path, &c).unwrap();
    assert_eq!(dir_names(&dir), vec!["grid.png"], "temporary file left behind");
    let dec = png::Decoder::new(io::BufReader::new(File::open(&path).unwrap()));
    let mut reader = dec.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!((info.width, info.height), (c.width, c.height));
    assert_eq!(info.color_type, png::ColorType::Rgb);
    assert_eq!(&buf[..info.buffer_size()], &c.to_rgb8()[..]);
    fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn gif_round_trips_every_frame_exactly() {
    let dir = scratch("gif");
    let scene = grid_scene();
    let mut s = snaps(&scene);
    let frames: Vec<Canvas> = (0..3)
        .map(|f| {
            s[0].b[1] += 10.0;
            draw(&scene, &s, &[], f)
        })
        .collect();
    let path = dir.join("grid.gif");
    write_gif(&path, &frames, 4).unwrap();
    assert_eq!(dir_names(&dir), vec!["grid.gif"]);
    let mut opts = gif::DecodeOptions::new();
    opts.set_color_output(gif::ColorOutput::RGBA);
    let mut dec = opts.read_info(io::BufReader::new(File::open(&path).unwrap())).unwrap();
    let mut n = 0;
    while let Some(f) = dec.read_next_frame().unwrap() {
        assert_eq!(f.delay, 4);
        let rgb: Vec<u8> = f.buffer.chunks(4).flat_map(|p| [p[0], p[1], p[2]]).collect();
        assert_eq!(rgb, frames[n].to_rgb8(), "frame {n}");
        n += 1;
    }
    assert_eq!(n, 3);
    fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn gif_quantises_foreign_colours_to_the_nearest_palette_entry() {
    let mut c = Canvas::new(2, 1, theme::BACKGROUND);
    c.put(1, 0, 0x00FE_FEFE);
    let idx = indexed(&c);
    assert_eq!(idx, vec![0, theme::PALETTE.iter().position(|&p| p == theme::FREE_END).unwrap() as u8]);
}

#[test]
fn failed_write_leaves_nothing_behind() {
    let dir = scratch("fail");
    let path = dir.join("bad.gif");
    let frames = [Canvas::new(4, 4, 0), Canvas::new(5, 4, 0)];
    assert_eq!(write_gif(&path, &frames, 2).unwrap_err().kind(), io::ErrorKind::InvalidInput);
    assert_eq!(write_gif(&path, &[], 2).unwrap_err().kind(), io::ErrorKind::InvalidInput);
    // an encoder error mid-way (PNG refuses a 0×0 image) removes the temporary file
    assert!(write_png(&dir.join("empty.png"), &Canvas::new(0, 0, 0)).is_err());
    assert!(dir_names(&dir).is_empty(), "{:?}", dir_names(&dir));
    // and an existing file is not clobbered by a failed write
    fs::write(&path, b"old").unwrap();
    assert!(write_gif(&path, &frames, 2).is_err());
    assert_eq!(fs::read(&path).unwrap(), b"old");
    fs::remove_dir_all(&dir).unwrap();
}

/// Writes `$TMPDIR/render_demo.png` and `.gif` to look at:
/// `cargo test -p umirope-cli --lib render::tests::demo -- --ignored`.
#[test]
#[ignore = "writes a demo picture for a human to look at"]
fn demo() {
    let scene = grid_scene();
    let mut s = snaps(&scene);
    let png_path = std::env::temp_dir().join("render_demo.png");
    write_png(&png_path, &draw(&scene, &s, &[], 123)).unwrap();
    let frames: Vec<Canvas> = (0..30)
        .map(|f| {
            let t = f64::from(f) / 30.0 * std::f64::consts::TAU;
            s[0].b = [145.0 + 105.0 * t.cos(), 125.0 + 65.0 * t.sin()];
            draw(&scene, &s, &[], f)
        })
        .collect();
    write_gif(&std::env::temp_dir().join("render_demo.gif"), &frames, 4).unwrap();
    let mut one = scene.clone();
    one.view = View { width: 480, height: 360, columns: 0, origin: [0.0, 0.0], extent: [320.0, 240.0] };
    one.ropes.truncate(3);
    write_png(&std::env::temp_dir().join("render_demo_single.png"), &draw(&one, &snaps(&one), &[], 9)).unwrap();
    println!("wrote {}", png_path.display());
}
