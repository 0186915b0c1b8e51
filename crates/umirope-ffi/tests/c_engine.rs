//! The C engine in `examples/c/main.c`, compiled with the system C compiler
//! against the static library, prints a trace of raw 16.16 integers that is
//! bit-for-bit the trace of the same four ropes built with the core
//! directly — and those ropes are exactly the ones `seed_grid.ron` makes.

mod common;

use std::fmt::Write as _;
use std::process::Command;

use umirope::{Config, End, Fx, Lut, Magnitude, Manhattan, Metric, Recip, Rope, Vec2, fx};
use umirope_harness::backend::build_rope;
use umirope_harness::scene;
use umirope_harness::spec::{Effect, MetricKind, RecipKind, SolveSpec};

/// The frames `seed_grid.ron` runs.
const FRAMES: u32 = 600;

/// A rope that can print its trace line.
trait Traced {
    fn step(&mut self);
    fn line(&self, frame: u32, rope: usize) -> String;
}

impl<M: Metric, R: Recip, const CAP: usize> Traced for Rope<Fx, M, R, CAP> {
    fn step(&mut self) {
        Rope::step(self);
    }
    fn line(&self, frame: u32, rope: usize) -> String {
        let (a, b) = (self.a().pos, self.b().pos);
        format!(
            "{frame} {rope} {} {} {} {} {} {} {}",
            a.x.to_bits(),
            a.y.to_bits(),
            b.x.to_bits(),
            b.y.to_bits(),
            self.length().to_bits(),
            self.measured_length().to_bits(),
            self.points().len()
        )
    }
}

/// One seed rope, from the same literal numbers as `main.c`.
fn seed<M: Metric>(a_locked: bool) -> Rope<Fx, M, Lut<256, 1>, 16> {
    let cfg = Config::rigid().with_gravity(Vec2::new(fx!(0), fx!(0.3))).with_friction(fx!(0.99));
    let a = Vec2::new(fx!(60), fx!(130));
    let a = if a_locked { End::locked(a) } else { End::free(a) };
    let b = End::free(Vec2::new(fx!(250), fx!(110)));
    let mut r = Rope::new(a, b, fx!(230), cfg).expect("seed rope");
    r.push_back(Vec2::new(fx!(120), fx!(60))).expect("pulley");
    r.push_back(Vec2::new(fx!(200), fx!(60))).expect("pulley");
    r
}

fn seed_ropes() -> Vec<Box<dyn Traced>> {
    vec![
        Box::new(seed::<Magnitude>(false)),
        Box::new(seed::<Manhattan>(false)),
        Box::new(seed::<Magnitude>(true)),
        Box::new(seed::<Manhattan>(true)),
    ]
}

/// The trace `main.c` prints, made by stepping `ropes` directly.
fn trace(mut ropes: Vec<Box<dyn Traced>>, frames: u32) -> String {
    let mut s = String::from("# frame rope a.x a.y b.x b.y length measured points\n");
    for f in 0..=frames {
        if f > 0 {
            ropes.iter_mut().for_each(|r| r.step());
        }
        for (i, r) in ropes.iter().enumerate() {
            writeln!(s, "{}", r.line(f, i)).unwrap();
        }
    }
    s
}

#[test]
fn c_engine_trace_is_bit_for_bit_the_core_trace() {
    let lib = common::staticlib();
    let ws = common::workspace();
    let exe = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("umirope-c-engine");
    let cc = std::env::var_os("CC").unwrap_or_else(|| "cc".into());
    let out = Command::new(&cc)
        .args(["-std=c11", "-O2", "-Wall", "-Wextra", "-Wpedantic", "-Werror"])
        .arg("-I")
        .arg(ws.join("crates/umirope-ffi/include"))
        .arg(ws.join("examples/c/main.c"))
        .arg(&lib)
        .arg("-o")
        .arg(&exe)
        .output()
        .unwrap_or_else(|e| panic!("could not run the C compiler {cc:?}: {e}"));
    assert!(out.status.success(), "compiling main.c failed:\n{}", String::from_utf8_lossy(&out.stderr));

    let run = Command::new(&exe).arg(FRAMES.to_string()).output().expect("run the C engine");
    assert!(run.status.success(), "the C engine failed:\n{}", String::from_utf8_lossy(&run.stderr));
    let c = String::from_utf8(run.stdout).expect("utf-8 trace");
    let rust = trace(seed_ropes(), FRAMES);

    let (cl, rl): (Vec<&str>, Vec<&str>) = (c.lines().collect(), rust.lines().collect());
    assert_eq!(cl.len(), rl.len(), "trace lengths differ");
    assert_eq!(rl.len(), 1 + 4 * (FRAMES as usize + 1));
    for (k, (a, b)) in cl.iter().zip(&rl).enumerate() {
        assert_eq!(a, b, "line {} differs (C left, Rust right)", k + 1);
    }
    // the ropes really moved: the last state is not the first
    assert_ne!(rl[1].split_once(' ').unwrap().1, rl[rl.len() - 4].split_once(' ').unwrap().1);
    eprintln!("C trace == Rust trace: {} lines, {} values each, {} frames × 4 ropes", rl.len() - 1, 9, FRAMES);

    // and it says, on stderr, that bad arguments are refused
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(err.contains("push (20000, 0): value out of range"), "{err}");
    assert!(err.contains("step(NULL): null pointer"), "{err}");
    // that two ropes in one state are one set of bytes, and a damaged
    // snapshot is refused
    assert!(err.contains("canonical storage: same state, same bytes"), "{err}");
    assert!(err.contains("damaged snapshot: rope storage corrupt"), "{err}");
}

/// `main.c`'s literal numbers are `seed_grid.ron`'s: the ropes the scene
/// builds through the harness are field-for-field the literal ones and run
/// the same trace.
#[test]
fn literal_seed_ropes_are_the_seed_grid_scene() {
    let scene = scene::load(scene::scenes_dir().join("seed_grid.ron")).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(scene.ropes.len(), 4);
    assert_eq!(scene.frames, FRAMES);
    assert_eq!(scene.effects, [Effect::Gravity, Effect::Friction, Effect::Constraint]);
    let mut from_scene: Vec<Box<dyn Traced>> = Vec::new();
    for (i, spec) in scene.ropes.iter().enumerate() {
        assert_eq!(spec.recip, RecipKind::Lut { entries: 256, nr: 1 });
        assert_eq!(spec.solve, SolveSpec::Rigid);
        assert_eq!(spec.a.locked, i >= 2);
        match spec.metric {
            MetricKind::Magnitude => {
                let r = build_rope::<Fx, Magnitude, Lut<256, 1>>(&scene, i).unwrap();
                let lit = seed::<Magnitude>(i >= 2);
                assert_eq!((r.a(), r.b(), r.length(), r.config()), (lit.a(), lit.b(), lit.length(), lit.config()));
                assert!(r.points().iter().eq(lit.points().iter()));
                from_scene.push(Box::new(r));
            }
            MetricKind::Manhattan => {
                let r = build_rope::<Fx, Manhattan, Lut<256, 1>>(&scene, i).unwrap();
                let lit = seed::<Manhattan>(i >= 2);
                assert_eq!((r.a(), r.b(), r.length(), r.config()), (lit.a(), lit.b(), lit.length(), lit.config()));
                assert!(r.points().iter().eq(lit.points().iter()));
                from_scene.push(Box::new(r));
            }
            other => panic!("rope {i}: unexpected metric {other:?}"),
        }
    }
    assert_eq!(trace(from_scene, FRAMES), trace(seed_ropes(), FRAMES));
}
