//! `golden`: the golden scenes as data for the no_std runner
//! (`umirope-golden`), and the harness's own trace hash that they must
//! reproduce on every CPU.
//!
//! [`rust_source`] writes `crates/umirope-golden/src/scenes.rs`: each
//! scene's ropes as the core builds them, its shapes for the core's array
//! scenery, and every reel cue, input verb and carried end's move of a
//! [`FRAMES`]-frame run expanded into one frame-ordered command list, in
//! the order [`crate::sim::Sim::step`] applies them (reel cues, then
//! inputs, then the carried end). Each scene carries the hash
//! [`trace_hash`] gives here, on the harness's own rope.

use std::fmt::Write as _;

use umirope::wrap::ArrayScenery;
use umirope::{Config, End, Fx, IntTable, Manhattan, Reel, Side, Solve, Vec2};
use umirope_wrap::ArrayShapes;

use crate::backend::{self, wrapping};
use crate::error::BuildError;
use crate::hash::Fnv;
use crate::num::fx_from_f64;
use crate::sim::run;
use crate::spec::{InputSchedule, ReelSchedule, Scene, VerbSpec};
use crate::variant;

/// The frames a golden trace runs: `FRAMES + 1` states are hashed.
pub const FRAMES: u32 = 600;

/// The array scenery's cell size in the generated data, `2^5` = 32 px
/// (the array scenery decides the same whatever its cells).
pub const CELL_LOG2: u8 = 5;

/// FNV-1a over every rope's raw 16.16 `a.pos`, `b.pos`, set length and
/// measured length at every state of a [`FRAMES`]-frame run, ropes in
/// scene order: the golden hash `tests/determinism.rs` pins.
///
/// # Errors
/// The scene does not build.
pub fn trace_hash(scene: &Scene) -> Result<u64, BuildError> {
    let frames = run::<Fx>(scene, FRAMES)?;
    let mut h = Fnv::new();
    for frame in &frames {
        for s in frame {
            let bits = |x: Option<i32>| x.unwrap_or_default();
            let (a, b) = (s.a_bits.unwrap_or_default(), s.b_bits.unwrap_or_default());
            for x in [a[0], a[1], b[0], b[1], bits(s.length_bits), bits(s.measured_bits)] {
                h.eat_i32(x);
            }
        }
    }
    Ok(h.0)
}

fn fx(x: f64, field: &str) -> Result<Fx, BuildError> {
    fx_from_f64(x)
        .ok_or_else(|| BuildError { field: field.into(), allowed: "[-32768, 32768) and finite (16.16)".into() })
}

fn f(x: Fx) -> String {
    format!("f({})", x.to_bits())
}

fn v(p: Vec2<Fx>) -> String {
    format!("v({}, {})", p.x.to_bits(), p.y.to_bits())
}

fn vec(p: [f64; 2], field: &str) -> Result<String, BuildError> {
    Ok(v(Vec2::new(fx(p[0], field)?, fx(p[1], field)?)))
}

fn end(e: &End<Fx>) -> String {
    format!("End {{ pos: {}, prev: {}, locked: {} }}", v(e.pos), v(e.prev), e.locked)
}

fn solve(s: &Solve<Fx>) -> String {
    match *s {
        Solve::Rigid => "Solve::Rigid".into(),
        Solve::Arc => "Solve::Arc".into(),
        Solve::Fraction(x) => format!("Solve::Fraction({})", f(x)),
        Solve::Spring { stiffness, damping } => {
            format!("Solve::Spring {{ stiffness: {}, damping: {} }}", f(stiffness), f(damping))
        }
        // `Solve` is non_exhaustive: a solve added to the core and not yet
        // here writes a file that does not compile, and says why
        other => format!("compile_error!(\"the golden generator cannot write {other:?}\")"),
    }
}

fn opt<T>(x: Option<T>, show: impl FnOnce(T) -> String) -> String {
    x.map_or_else(|| "None".into(), |x| format!("Some({})", show(x)))
}

/// `Config::new()` and a `with_*` call for each effect on (`Config` is
/// non_exhaustive: no struct literal outside the core).
fn config(c: &Config<Fx>) -> String {
    let reel = |r: Reel<Fx>| format!("Reel {{ rate: {}, min: {}, max: {} }}", f(r.rate), f(r.min), f(r.max));
    let mut out = String::from("Config::new()");
    if let Some(g) = c.gravity {
        out += &format!(".with_gravity({})", v(g));
    }
    if let Some(x) = c.friction {
        out += &format!(".with_friction({})", f(x));
    }
    if let Some(s) = &c.solve {
        out += &format!(".with_solve({})", solve(s));
    }
    if let Some(r) = c.reel {
        out += &format!(".with_reel({})", reel(r));
    }
    if let Some(k) = c.substeps_log2 {
        out += &format!(".with_substeps_log2({k})");
    }
    out
}

/// One scene's `Scene { .. }` literal; `sizes` grows to hold its scenery.
fn scene_source(
    name: &str,
    scene: &Scene,
    sizes: &mut [usize; 3],
    pairs: &mut std::collections::BTreeSet<(u32, bool, String)>,
) -> Result<String, BuildError> {
    let wraps = wrapping::wraps(scene);
    let mut s = String::new();
    let w = &mut s;
    let hash = trace_hash(scene)?;
    let _ = writeln!(w, "    Scene {{\n        name: {name:?},\n        hash: {hash:#018x},\n        ropes: &[");
    for i in 0..scene.ropes.len() {
        let spec = &scene.ropes[i];
        let var = variant::variant_of(scene, i)?;
        pairs.insert((var.id(), wraps, format!("{var:?}")));
        // the rope as the harness builds it (the types do not change its numbers)
        let rope = backend::build_rope::<Fx, Manhattan, IntTable<256>>(scene, i)?;
        let drive = if wraps { wrapping::drive(scene, i)? } else { None };
        let start = opt(drive.as_ref(), |d| format!("(Side::{:?}, {})", d.side, v(d.position(0))));
        let collision = if wraps { spec.collision.map(wrapping::collision) } else { None };
        let points: Vec<String> = rope.points().iter().map(v).collect();
        let _ = writeln!(
            w,
            "            RopeSetup {{\n                variant: Variant::{var:?},\n                a: {},\n                b: {},\n                \
             length: {},\n                config: {},\n                points: &[{}],\n                collision: {},\n                \
             start: {start},\n            }},",
            end(rope.end(Side::A)),
            end(rope.end(Side::B)),
            f(rope.length()),
            config(&rope.config()),
            points.join(", "),
            opt(collision, |c| format!("EndCollision::{c:?}")),
        );
    }
    let _ = writeln!(w, "        ],");
    if wraps {
        let shapes = wrapping::shapes(scene)?;
        let array = ArrayShapes::of(&shapes);
        let (boxes, polys, lines) = (&array.boxes, &array.polygons, &array.polylines);
        let need = ArrayScenery::sizes(&array.shapes(), CELL_LOG2)
            .map_err(|e| BuildError { field: format!("{name}: scenery"), allowed: format!("{e:?}") })?;
        for (s, n) in sizes.iter_mut().zip([need.corners, need.cells, need.entries]) {
            *s = (*s).max(n);
        }
        let list = |ps: &[Vec2<Fx>]| ps.iter().map(|&p| v(p)).collect::<Vec<_>>().join(", ");
        let _ = writeln!(w, "        scenery: Some(SceneryData {{");
        let b: Vec<String> = boxes.iter().map(|r| format!("Rect {{ min: {}, max: {} }}", v(r.min), v(r.max))).collect();
        let _ = writeln!(w, "            boxes: &[{}],", b.join(", "));
        let p: Vec<String> = polys.iter().map(|p| format!("&[{}]", list(p))).collect();
        let _ = writeln!(w, "            polygons: &[{}],", p.join(", "));
        let l: Vec<String> = lines
            .iter()
            .map(|l| format!("Polyline {{ points: &[{}], closed: {} }}", list(l.points), l.closed))
            .collect();
        let _ = writeln!(w, "            polylines: &[{}],", l.join(", "));
        let _ = writeln!(w, "            cell_log2: {CELL_LOG2},\n        }}),");
    } else {
        let _ = writeln!(w, "        scenery: None,");
    }
    let _ = writeln!(w, "        commands: &[");
    let (reel, input) = (ReelSchedule::new(scene), InputSchedule::new(scene));
    let drives: Vec<_> = (0..scene.ropes.len())
        .map(|i| if wraps { wrapping::drive(scene, i) } else { Ok(None) })
        .collect::<Result<_, _>>()?;
    for frame in 0..FRAMES {
        let mut cmd = |rope: usize, action: String| {
            let _ = writeln!(w, "            Command {{ frame: {frame}, rope: {rope}, action: {action} }},");
        };
        for (i, rate) in reel.at(scene, frame) {
            cmd(i, format!("Action::Reel({})", f(fx(rate, "reel_program.rate")?)));
        }
        for e in input.at(scene, frame) {
            let Some(spec) = scene.ropes.get(e.rope) else { continue };
            let side = format!("Side::{:?}", wrapping::side(e.side));
            let action = match e.verb {
                VerbSpec::Push(a) => format!("Action::Push({side}, {})", vec(a, "input.verb.Push")?),
                VerbSpec::Pump { input, strength } => {
                    format!("Action::Pump({side}, {input}, {})", f(fx(strength, "input.verb.Pump.strength")?))
                }
                VerbSpec::Reel(rate) => format!("Action::Reel({})", f(fx(rate, "input.verb.Reel")?)),
                VerbSpec::Release => format!("Action::Release({side})"),
                VerbSpec::Throw { vel, length } => format!(
                    "Action::Throw({side}, {}, {}, {})",
                    vec(vel, "input.verb.Throw.vel")?,
                    f(fx(length, "input.verb.Throw.length")?),
                    solve(&backend::solve::<Fx>(spec.solve, "solve")?)
                ),
            };
            cmd(e.rope, action);
        }
        for (i, d) in drives.iter().enumerate() {
            if let Some(d) = d {
                cmd(i, format!("Action::Carry(Side::{:?}, {})", d.side, v(d.position(frame.saturating_add(1)))));
            }
        }
    }
    let _ = writeln!(w, "        ],\n    }},");
    Ok(s)
}

/// The text of `umirope-golden`'s `scenes.rs` for `scenes` (file name and
/// scene, in the order given).
///
/// # Errors
/// A scene that does not build, or a value 16.16 cannot hold, naming it.
pub fn rust_source(scenes: &[(String, Scene)]) -> Result<String, BuildError> {
    let mut sizes = [1usize; 3];
    let mut pairs = std::collections::BTreeSet::new();
    let mut body = String::new();
    for (name, scene) in scenes {
        body.push_str(&scene_source(name, scene, &mut sizes, &mut pairs)?);
    }
    let mut arms = String::new();
    for (_, wraps, v) in &pairs {
        let types = format!("metric_of::{v}, recip_of::{v}");
        let call = if *wraps {
            format!("crate::wrapped::<{types}>(scene, scenery, k, setup, slots)")
        } else {
            format!("crate::plain::<{types}>(scene, k, setup, slots)")
        };
        let _ = writeln!(arms, "        (Variant::{v}, {}) => {call},", if *wraps { "Some(_)" } else { "None" });
    }
    Ok(format!(
        "//! The golden scenes as data: generated from `assets/scenes/` by\n\
         //! `umirope_harness::golden::rust_source`; do not edit. Regenerate with\n\
         //! `UMIROPE_BLESS=1 cargo test --test golden`.\n\n\
         use umirope::wrap::{{EndCollision, Polyline, Rect}};\n\
         use umirope::{{Config, End, Fx, Reel, Side, Solve, Variant, Vec2}};\n\n\
         use umirope::variant::{{metric_of, recip_of}};\n\
         use umirope::wrap::ArrayScenery;\n\n\
         use crate::{{Action, Command, GoldenError, RopeSetup, Scene, SceneryData, Slots}};\n\n\
         const fn f(bits: i32) -> Fx {{\n    Fx::from_bits(bits)\n}}\n\n\
         const fn v(x: i32, y: i32) -> Vec2<Fx> {{\n    Vec2::new(f(x), f(y))\n}}\n\n\
         /// Corners the largest golden scenery holds.\npub const CORNERS: usize = {};\n\
         /// Grid cells the largest golden scenery needs.\npub const CELLS: usize = {};\n\
         /// Cell entries the largest golden scenery needs.\npub const ENTRIES: usize = {};\n\n\
         /// Rope `k` of `scene` built as its variant's type (wrapping where\n\
         /// the scene has scenery), for the pairs the scenes use alone.\n\
         #[rustfmt::skip]\npub(crate) fn dispatch(\n    scene: &Scene,\n    scenery: Option<&ArrayScenery<'_>>,\n    k: usize,\n    \
         setup: &RopeSetup,\n    slots: Slots<'_>,\n) -> Result<u64, GoldenError> {{\n    \
         match (setup.variant, scenery) {{\n{arms}        _ => Err(GoldenError::Unsupported),\n    }}\n}}\n\n\
         /// Every golden scene, by file name.\n#[rustfmt::skip]\npub static SCENES: &[Scene] = &[\n{body}];\n",
        sizes[0], sizes[1], sizes[2]
    ))
}
