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

/// `examples/c/<name>.c` compiled with the system C compiler against the
/// C build of the library, strict warnings as errors.
fn compile(name: &str) -> std::path::PathBuf {
    let lib = common::staticlib();
    let ws = common::workspace();
    let exe = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("umirope-c-{name}"));
    let cc = std::env::var_os("CC").unwrap_or_else(|| "cc".into());
    let out = Command::new(&cc)
        .args(["-std=c11", "-O2", "-Wall", "-Wextra", "-Wpedantic", "-Werror"])
        .arg("-I")
        .arg(ws.join("crates/umirope-ffi/include"))
        .arg(ws.join(format!("examples/c/{name}.c")))
        .arg(&lib)
        .arg("-o")
        .arg(&exe)
        .output()
        .unwrap_or_else(|e| panic!("could not run the C compiler {cc:?}: {e}"));
    assert!(out.status.success(), "compiling {name}.c failed:\n{}", String::from_utf8_lossy(&out.stderr));
    exe
}

#[test]
fn c_engine_trace_is_bit_for_bit_the_core_trace() {
    let exe = compile("main");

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
    assert_eq!(scene.effects, [Effect::Gravity, Effect::Friction, Effect::Solve]);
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

// ---------------------------------------------------------------------------
// the wrapping engine, examples/c/wrap.c
// ---------------------------------------------------------------------------

/// The level `wrap.c` and `play.c` share, built by the core directly, and
/// an event as their trace lines number it.
mod level {
    use umirope::wrap::{ArrayScenery, Buffers, Corner, Event, Polyline, Rect, Shapes};
    use umirope::{Fx, Vec2};

    fn p(x: i32, y: i32) -> Vec2<Fx> {
        Vec2::from_ints(x, y)
    }

    /// Runs `f` on the examples' level: a box, a triangle and a wall.
    pub fn with_level<T>(f: impl FnOnce(&ArrayScenery<'_>) -> T) -> T {
        let boxes = [Rect::from_ints(110, 60, 140, 80)];
        let triangle = [p(40, 120), p(70, 150), p(20, 150)];
        let polygons: [&[Vec2<Fx>]; 1] = [&triangle];
        let wall = [p(160, 100), p(190, 120), p(195, 170)];
        let polylines = [Polyline { points: &wall, closed: false }];
        let shapes = Shapes { boxes: &boxes, polygons: &polygons, polylines: &polylines };
        let sizes = ArrayScenery::sizes(&shapes, 5).expect("the examples' level");
        let (mut corners, mut cells, mut entries) =
            (vec![Corner::default(); sizes.corners], vec![0; sizes.cells], vec![0; sizes.entries]);
        let buffers = Buffers { corners: &mut corners, cells: &mut cells, entries: &mut entries };
        f(&ArrayScenery::new(shapes, buffers, 5).expect("the examples' level"))
    }

    /// `kind side corner winding at.x at.y status`, as the header numbers
    /// them (a corner's event at the corner's position).
    pub fn event_fields(scenery: &ArrayScenery<'_>, e: Event) -> String {
        let at =
            |c: umirope::wrap::CornerId| scenery.corner(c).map_or((0, 0), |c| (c.pos.x.to_bits(), c.pos.y.to_bits()));
        let bits = |v: Vec2<Fx>| (v.x.to_bits(), v.y.to_bits());
        let (kind, side, corner, winding, (x, y), status) = match e {
            Event::Wrapped { side, corner, winding } => (1, side, corner.0, winding.sign(), at(corner), 0),
            Event::Unwrapped { side, corner } => (2, side, corner.0, 0, at(corner), 0),
            Event::Refused { side, corner, error } => {
                let st = if matches!(error, umirope::Error::Full { .. }) { 6 } else { 4 };
                (3, side, corner.0, 0, at(corner), st)
            }
            Event::Budget { side } => (4, side, u32::MAX, 0, (0, 0), 0),
            Event::Hooked { side, at } => (5, side, u32::MAX, 0, bits(at), 0),
            Event::PulledBack { side, at } => (6, side, u32::MAX, 0, bits(at), 0),
            other => panic!("the examples make no {other:?}"),
        };
        format!("{kind} {} {corner} {winding} {x} {y} {status}", side as u32)
    }
}

mod wrap_run {
    use std::fmt::Write as _;

    use umirope::wrap::{ArrayScenery, EndCollision, Event, WrapRope};
    use umirope::{
        Config, End, FoldedLut, Fx, Lut, Magnitude, MagnitudeFolded, Manhattan, Metric, Recip, Rope, Solve, Vec2, fx,
    };

    /// `wrap.c`'s frames.
    pub const FRAMES: u32 = 600;

    fn p(x: i32, y: i32) -> Vec2<Fx> {
        Vec2::from_ints(x, y)
    }

    /// A wrapping rope that can print `wrap.c`'s lines.
    pub trait Traced {
        fn step(&mut self, scenery: &ArrayScenery<'_>, events: &mut Vec<Event>);
        fn line(&self, frame: u32, rope: usize) -> String;
    }

    impl<M: Metric, R: Recip> Traced for WrapRope<M, R, 16> {
        fn step(&mut self, scenery: &ArrayScenery<'_>, events: &mut Vec<Event>) {
            WrapRope::step(self, scenery, |e| events.push(e));
        }
        fn line(&self, frame: u32, rope: usize) -> String {
            let r = self.rope();
            let (a, b) = (r.a(), r.b());
            format!(
                "s {frame} {rope} {} {} {} {} {} {} {}",
                a.pos.x.to_bits(),
                a.pos.y.to_bits(),
                b.pos.x.to_bits(),
                b.pos.y.to_bits(),
                r.measured_length().to_bits(),
                r.points().len(),
                u8::from(b.locked)
            )
        }
    }

    /// One of `wrap.c`'s ropes, from its literal numbers.
    fn rope<M: Metric, R: Recip>(
        arc: bool,
        collision: Option<EndCollision>,
        lure: (i32, i32),
        thrown: (i32, i32),
    ) -> WrapRope<M, R, 16> {
        let cfg = if arc { Config::default().with_solve(Solve::Arc) } else { Config::rigid() };
        let cfg = cfg.with_gravity(Vec2::new(fx!(0), fx!(0.25)));
        let a = End::locked(p(100, 0));
        let b = End::free(p(lure.0, lure.1)).with_velocity(p(thrown.0, thrown.1));
        let r = Rope::new(a, b, fx!(128), cfg).expect("a wrap.c rope");
        WrapRope::try_new(r).expect("no substeps").with_end_collision(collision)
    }

    pub fn ropes() -> Vec<Box<dyn Traced>> {
        vec![
            Box::new(rope::<Magnitude, Lut<256, 1>>(false, None, (20, 100), (2, 0))),
            Box::new(rope::<MagnitudeFolded<256>, FoldedLut<256>>(true, Some(EndCollision::Slide), (190, 60), (2, 0))),
            Box::new(rope::<Manhattan, Lut<256, 1>>(true, Some(EndCollision::Stick), (60, 40), (-3, -2))),
        ]
    }

    /// `wrap.c`'s level, built by the core directly, and the trace its
    /// ropes make on it.
    pub fn trace(frames: u32) -> String {
        super::level::with_level(|scenery| {
            let mut ropes = ropes();
            let mut s = String::from(
                "# s frame rope a.x a.y b.x b.y measured points b.locked\n\
             # e frame rope kind side corner winding at.x at.y status\n",
            );
            for (i, r) in ropes.iter().enumerate() {
                writeln!(s, "{}", r.line(0, i)).unwrap();
            }
            for f in 1..=frames {
                for (i, r) in ropes.iter_mut().enumerate() {
                    let mut events = Vec::new();
                    r.step(scenery, &mut events);
                    writeln!(s, "{}", r.line(f, i)).unwrap();
                    for e in events {
                        writeln!(s, "e {f} {i} {}", super::level::event_fields(scenery, e)).unwrap();
                    }
                }
            }
            s
        })
    }
}

/// Compiles `examples/c/<name>.c`, runs it for `frames` frames and checks
/// its stdout line for line against `rust`; the lines of `rust`, and what
/// the engine wrote on stderr.
fn same_trace<'a>(name: &str, frames: u32, rust: &'a str) -> (Vec<&'a str>, String) {
    let exe = compile(name);
    let run = Command::new(&exe).arg(frames.to_string()).output().expect("run the C engine");
    assert!(run.status.success(), "the C engine failed:\n{}", String::from_utf8_lossy(&run.stderr));
    let c = String::from_utf8(run.stdout).expect("utf-8 trace");
    let (cl, rl): (Vec<&str>, Vec<&str>) = (c.lines().collect(), rust.lines().collect());
    for (k, (a, b)) in cl.iter().zip(&rl).enumerate() {
        assert_eq!(a, b, "line {} differs (C left, Rust right)", k + 1);
    }
    assert_eq!(cl.len(), rl.len(), "trace lengths differ");
    (rl, String::from_utf8_lossy(&run.stderr).into_owned())
}

/// `examples/c/wrap.c` swings three ropes round its level through the
/// wrapping calls (the one-call step and the split, with each end
/// collision): its trace — every end, the measured length, the points and
/// every wrap event, each frame — is bit for bit the core's `WrapRope` on
/// the core's `ArrayScenery` over the same numbers.
#[test]
fn c_wrap_trace_is_bit_for_bit_the_rust_wrap_run() {
    let rust = wrap_run::trace(wrap_run::FRAMES);
    let (rl, err) = same_trace("wrap", wrap_run::FRAMES, &rust);
    let count = |kind: &str| rl.iter().filter(|l| l.starts_with("e ") && l.split(' ').nth(3) == Some(kind)).count();
    let (wraps, unwraps, hooks) = (count("1"), count("2"), count("5"));
    assert!(wraps > 5 && unwraps > 2 && hooks == 1, "the ropes wrap, unwrap and hook: {wraps} {unwraps} {hooks}");
    eprintln!(
        "C wrap trace == Rust wrap trace: {} lines, {} frames × 3 ropes, {wraps} wraps, {unwraps} unwraps, {hooks} hook",
        rl.len() - 2,
        wrap_run::FRAMES
    );
    assert!(err.contains("bad level: invalid scenery shape, list 1 index 1 problem 2"), "{err}");
    assert!(err.contains("mid-frame snapshot: same bytes"), "{err}");
}

// ---------------------------------------------------------------------------
// the playing engine, examples/c/play.c
// ---------------------------------------------------------------------------

mod play_run {
    use std::fmt::Write as _;

    use umirope::wrap::{ArrayScenery, EndCollision, Event, WrapRope};
    use umirope::{
        Config, End, FoldedLut, Fx, Lut, Magnitude, MagnitudeFolded, Metric, Recip, Rope, Side, Solve, Vec2, fx,
    };

    /// `play.c`'s frames.
    pub const FRAMES: u32 = 240;

    fn p(x: i32, y: i32) -> Vec2<Fx> {
        Vec2::from_ints(x, y)
    }

    /// A side for C (`UMIROPE_NO_SIDE` for none).
    fn c_side(s: Option<Side>) -> u32 {
        s.map_or(u32::MAX, |s| s as u32)
    }

    /// A player rope of `play.c` and its session, printing `play.c`'s lines.
    pub trait Player {
        fn play(&mut self, frame: u32, rope: usize, out: &mut String);
        fn step(&mut self, scenery: &ArrayScenery<'_>, events: &mut Vec<Event>);
        fn line(&self, frame: u32, rope: usize) -> String;
    }

    pub struct Session<M, R> {
        rope: WrapRope<M, R, 16>,
        hooked_at: Option<u32>,
    }

    impl<M: Metric, R: Recip> Session<M, R> {
        fn release(&mut self, frame: u32, rope: usize, out: &mut String) {
            let r = self.rope.release(Side::B);
            let (pos, vel) = (r.pos, r.velocity);
            writeln!(
                out,
                "r {frame} {rope} {} {} {} {} {}",
                r.side as u32,
                pos.x.to_bits(),
                pos.y.to_bits(),
                vel.x.to_bits(),
                vel.y.to_bits()
            )
            .unwrap();
        }
    }

    impl<M: Metric, R: Recip> Player for Session<M, R> {
        /// `play.c`'s `play`: the same verbs from the same state.
        fn play(&mut self, frame: u32, rope: usize, out: &mut String) {
            let ps = self.rope.play_state();
            let (a, b) = (*self.rope.rope().a(), *self.rope.rope().b());
            if frame == 0 {
                self.release(frame, rope, out);
                self.rope.rope_mut().set_locked(Side::B, true);
            } else if frame == 3 {
                self.rope.throw(Side::A, p(0, -6), fx!(104), Solve::Arc).expect("the throw");
            }
            if self.hooked_at.is_none() && frame > 3 && ps.thrown.is_none() && a.locked {
                self.hooked_at = Some(frame);
                self.rope.rope_mut().set_locked(Side::B, false);
            }
            if let Some(h) = self.hooked_at {
                let t = frame - h;
                // the pump, but at +20 the push (one push an end a frame)
                if (1..=80).contains(&t) && t != 20 {
                    let input = if b.velocity().x >= Fx::ZERO { 1 } else { -1 };
                    let push = self.rope.pump(Side::B, input, Fx::from_bits(8192)).expect("the pump");
                    writeln!(out, "p {frame} {rope} {input} {} {}", push.x.to_bits(), push.y.to_bits()).unwrap();
                }
                if t == 20 {
                    self.rope.push(Side::B, Vec2::new(Fx::from_bits(32768), Fx::from_bits(-16384))).expect("the push");
                }
                if t == 81 {
                    self.release(frame, rope, out);
                }
                if t == 84 {
                    let spring = Solve::Spring { stiffness: Fx::from_bits(32768), damping: Fx::from_bits(6554) };
                    self.rope.throw(Side::A, p(-9, 0), fx!(40), spring).expect("the second throw");
                }
            }
        }
        fn step(&mut self, scenery: &ArrayScenery<'_>, events: &mut Vec<Event>) {
            self.rope.step(scenery, |e| events.push(e));
        }
        fn line(&self, frame: u32, rope: usize) -> String {
            let r = self.rope.rope();
            let (a, b) = (r.a(), r.b());
            let ps = self.rope.play_state();
            format!(
                "s {frame} {rope} {} {} {} {} {} {} {} {} {} {}",
                a.pos.x.to_bits(),
                a.pos.y.to_bits(),
                b.pos.x.to_bits(),
                b.pos.y.to_bits(),
                r.measured_length().to_bits(),
                r.points().len(),
                u8::from(a.locked),
                c_side(ps.thrown),
                c_side(ps.stowed),
                u8::from(r.is_limp())
            )
        }
    }

    /// One of `play.c`'s players, from its literal numbers.
    fn player<M: Metric, R: Recip>(collision: Option<EndCollision>) -> Session<M, R> {
        let cfg = Config::default().with_gravity(Vec2::new(fx!(0), fx!(0.25)));
        let e = End::free(p(125, 140));
        let r = Rope::new(e, e, fx!(1), cfg).expect("a play.c rope");
        Session { rope: WrapRope::try_new(r).expect("no substeps").with_end_collision(collision), hooked_at: None }
    }

    pub fn players() -> Vec<Box<dyn Player>> {
        vec![
            Box::new(player::<Magnitude, Lut<256, 1>>(None)),
            Box::new(player::<MagnitudeFolded<256>, FoldedLut<256>>(Some(EndCollision::Slide))),
        ]
    }

    /// `play.c`'s level (wrap.c's), built by the core directly, and the
    /// trace its sessions make on it.
    pub fn trace(frames: u32) -> String {
        super::level::with_level(|scenery| {
            let mut ropes = players();
            let mut s = String::from(
                "# s frame rope a.x a.y b.x b.y measured points a.locked thrown stowed limp\n\
             # p frame rope input push.x push.y\n\
             # r frame rope side pos.x pos.y vel.x vel.y\n\
             # e frame rope kind side corner winding at.x at.y status\n",
            );
            for (i, r) in ropes.iter().enumerate() {
                writeln!(s, "{}", r.line(0, i)).unwrap();
            }
            for f in 0..frames {
                for (i, r) in ropes.iter_mut().enumerate() {
                    r.play(f, i, &mut s);
                    let mut events = Vec::new();
                    r.step(scenery, &mut events);
                    writeln!(s, "{}", r.line(f + 1, i)).unwrap();
                    for e in events {
                        writeln!(s, "e {} {i} {}", f + 1, super::level::event_fields(scenery, e)).unwrap();
                    }
                }
            }
            s
        })
    }
}

/// `examples/c/play.c` plays a scripted session on two players through
/// the play verbs — let go of the line, throw and hook on, pump the swing,
/// push, let go, throw again and run out of line — and its trace (every
/// end, the measured length, the points, the play state, each pump's push,
/// each release's report and every event, each frame) is bit for bit the
/// core's `WrapRope` verbs and frames on the core's `ArrayScenery`.
#[test]
fn c_play_trace_is_bit_for_bit_the_rust_play_session() {
    let rust = play_run::trace(play_run::FRAMES);
    let (rl, err) = same_trace("play", play_run::FRAMES, &rust);
    let count = |kind: &str| rl.iter().filter(|l| l.starts_with("e ") && l.split(' ').nth(3) == Some(kind)).count();
    let (hooks, pulled) = (count("5"), count("6"));
    let pumps = rl.iter().filter(|l| l.starts_with("p ") && !l.ends_with(" 0 0")).count();
    let releases = rl.iter().filter(|l| l.starts_with("r ")).count();
    assert_eq!((hooks, pulled, releases), (2, 2, 4), "each session hooks on, lets go twice and misses once");
    assert_eq!(pumps, 2 * 79, "every pump pushes");
    eprintln!(
        "C play trace == Rust play session: {} lines, {} frames × 2 players, {hooks} hooks, {pulled} pulled back, \
         {pumps} pumps, {releases} releases",
        rl.len() - 4,
        play_run::FRAMES
    );
    assert!(err.contains("pump input 2: value out of range, nothing changed"), "{err}");
    assert!(err.contains("throw with no solve kind: invalid enum value, nothing changed"), "{err}");
    assert!(err.contains("throw with substeps: unsupported by wrapping, nothing changed"), "{err}");
}
