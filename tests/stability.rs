//! Hard cases stay numerically stable: random scenes within the domain,
//! mixed with hand-picked hard values, run on every metric and reciprocal
//! variant. `PROPTEST_CASES` sets the cases per property (CI: 2,000).
//!
//! Properties: nothing panics; positions stay in the domain; once the ends
//! are not driven (no gravity) the excess decays; on a damped run the
//! energy does not grow; a rejected scene value is named, not half-built.

use proptest::prelude::*;
use umirope::Fx;
use umirope_harness::backend::{CAPACITY, SimRope};
use umirope_harness::num::SimReal;
use umirope_harness::spec::{Effect, EndSpec, MetricKind, RecipKind, RopeSpec, Scene, SolveSpec, View};
use umirope_harness::variant::build;

const EDGE: f64 = 16383.99;

/// Coordinates: anywhere in the domain, near its edges, on exact 45°
/// lines, sub-pixel, or on a small set that makes segments coincide.
fn coord() -> impl Strategy<Value = f64> {
    prop_oneof![
        -EDGE..EDGE,
        -300.0..300.0f64,
        prop::sample::select(vec![0.0, 1.0 / 65536.0, -1.0 / 65536.0, 0.5, 100.0, -100.0, EDGE, -EDGE, 181.02]),
    ]
}

/// A corner of the domain: ends at opposite corners are ~46,300 px apart,
/// past what 16.16 measures (32768 px).
fn corner() -> impl Strategy<Value = [f64; 2]> {
    (any::<bool>(), any::<bool>()).prop_map(|(sx, sy)| [if sx { EDGE } else { -EDGE }, if sy { EDGE } else { -EDGE }])
}

fn point() -> impl Strategy<Value = [f64; 2]> {
    prop_oneof![
        4 => (coord(), coord()).prop_map(|(x, y)| [x, y]),
        // exact 45°
        1 => coord().prop_map(|x| [x, x]),
        1 => Just([100.0, 100.0]),
        1 => corner(),
    ]
}

fn velocity() -> impl Strategy<Value = [f64; 2]> {
    prop_oneof![
        Just([0.0, 0.0]),
        (-5.0..5.0f64, -5.0..5.0f64).prop_map(|(x, y)| [x, y]),
        Just([200.0, -200.0]),
        // the largest there are (a scene whose `pos − vel` leaves the
        // domain is refused, naming the field)
        corner().prop_map(|[x, y]| [x * 1.99, y * 1.99]),
        corner(),
    ]
}

fn end() -> impl Strategy<Value = EndSpec> {
    (point(), velocity(), any::<bool>()).prop_map(|(pos, vel, locked)| EndSpec { pos, vel, locked })
}

fn length() -> impl Strategy<Value = f64> {
    prop_oneof![1.0 / 65536.0..1.0, 1.0..500.0f64, Just(32767.0), Just(1.0 / 65536.0)]
}

fn metric() -> impl Strategy<Value = MetricKind> {
    prop::sample::select(vec![
        MetricKind::Magnitude,
        MetricKind::MagnitudeLut,
        MetricKind::Manhattan,
        MetricKind::Octagonal,
    ])
}

fn recip() -> impl Strategy<Value = RecipKind> {
    prop_oneof![
        (prop::sample::select(vec![16u32, 64, 256]), 0u32..3).prop_map(|(entries, nr)| RecipKind::Lut { entries, nr }),
        Just(RecipKind::IntTable),
    ]
}

fn solve() -> impl Strategy<Value = SolveSpec> {
    prop_oneof![
        Just(SolveSpec::Rigid),
        Just(SolveSpec::Arc),
        (1.0 / 65536.0..1.0f64).prop_map(SolveSpec::Fraction),
        (1.0 / 65536.0..1.0f64, 0.0..1.0f64).prop_map(|(stiffness, damping)| SolveSpec::Spring { stiffness, damping }),
    ]
}

fn rope() -> impl Strategy<Value = RopeSpec> {
    (end(), end(), length(), prop::collection::vec(point(), 0..=CAPACITY), metric(), recip(), solve(), any::<bool>())
        .prop_map(|(a, mut b, length, points, metric, recip, solve, on_pulley)| {
            // an end sitting exactly on its pulley
            if on_pulley && let Some(p) = points.last() {
                b.pos = *p;
            }
            RopeSpec {
                name: String::new(),
                a,
                b,
                length,
                points,
                metric,
                recip,
                solve,
                reel: None,
                collision: None,
                drive: None,
            }
        })
}

fn scene(r: RopeSpec, gravity: bool, friction: f64) -> Scene {
    let mut effects = vec![Effect::Solve, Effect::Friction];
    if gravity {
        effects.push(Effect::Gravity);
    }
    Scene {
        title: String::new(),
        frames: 200,
        effects,
        gravity: [0.0, 0.25],
        friction,
        substeps: 1,
        reel_program: vec![],
        input: vec![],
        view: View::default(),
        scenery: vec![],
        ropes: vec![r],
    }
}

fn in_domain(r: &dyn SimRope) -> bool {
    let s = r.snapshot();
    [s.a, s.b].iter().flatten().all(|c| c.abs() <= 16384.0)
}

/// Energy of a pendulum's free end B: kinetic `½|pos − prev|²` plus
/// potential `−g·y` (y is down), with `y` read at the rope's set length
/// (B pulled back onto the circle of radius `L` about A if it sits past
/// it), so a solve's leftover stretch is not counted as lost height.
fn energy(r: &dyn SimRope, prev: &umirope_harness::backend::Snapshot, g: f64) -> f64 {
    let s = r.snapshot();
    let ke = 0.5 * ((s.b[0] - prev.b[0]).powi(2) + (s.b[1] - prev.b[1]).powi(2));
    let (dx, dy) = (s.b[0] - s.a[0], s.b[1] - s.a[1]);
    let k = (s.length / (dx * dx + dy * dy).sqrt()).min(1.0);
    ke - g * (s.a[1] + dy * k)
}

proptest! {
    #[test]
    fn random_scenes_never_panic_and_stay_in_the_domain(r in rope(), gravity in any::<bool>()) {
        let s = scene(r, gravity, 0.99);
        // a scene the core rejects must say which field; otherwise run it
        match build::<Fx>(&s, 0) {
            Err(e) => prop_assert!(e.field.starts_with("ropes[0]") || e.field == "gravity", "{e}"),
            Ok(mut rope) => {
                for _ in 0..200 {
                    rope.step();
                    prop_assert!(in_domain(rope.as_ref()));
                }
            }
        }
    }

    /// Undriven (no gravity), damped, rigid, at most one end free of a lock:
    /// the excess ends within a few ulp of zero.
    #[test]
    fn excess_decays_when_undriven(
        mut r in rope(),
        pts in prop::collection::vec((-300.0..300.0f64, -300.0..300.0f64), 0..4),
        len in 1.0..3000.0f64,
    ) {
        r.points = pts.into_iter().map(|(x, y)| [x, y]).collect();
        r.length = len;
        r.solve = SolveSpec::Rigid;
        r.recip = RecipKind::Lut { entries: 256, nr: 1 };
        r.a.vel = [0.0, 0.0];
        r.b.vel = [0.0, 0.0];
        // a rope whose fixed interior is longer than its set length can never
        // reach it: every metric is at most Manhattan, so bound it by that
        // (and a locked end's own segment is as fixed as the interior)
        let manhattan = |p: [f64; 2], q: [f64; 2]| (p[0] - q[0]).abs() + (p[1] - q[1]).abs();
        let mut fixed: f64 = r.points.windows(2).map(|w| manhattan(w[0], w[1])).sum();
        match (r.points.first(), r.points.last()) {
            (Some(&p0), Some(&pn)) => {
                if r.a.locked { fixed += manhattan(r.a.pos, p0); }
                if r.b.locked { fixed += manhattan(r.b.pos, pn); }
            }
            _ => r.b.locked = r.b.locked && !r.a.locked,
        }
        // so the set length is always reachable
        r.length = fixed + len;
        let s = scene(r, false, 0.9);
        if let Ok(mut rope) = build::<Fx>(&s, 0) {
            for _ in 0..400 {
                rope.step();
            }
            let snap = rope.snapshot();
            let excess = snap.measured - snap.length;
            prop_assert!(excess <= 8.0 / 65536.0, "excess {} px", excess);
        }
    }

    /// A damped swing's energy does not grow: between frame 50 (after the
    /// start-up snap) and frame 300, with friction 0.95. The tolerance,
    /// g × 0.01 px, covers the reading itself: the energy is read off
    /// Verlet states, whose `½|pos − prev|²` lags the true speed by half a
    /// step.
    #[test]
    fn damped_energy_does_not_grow(
        ax in -200.0..200.0f64, ay in -200.0..200.0f64, bx in -200.0..200.0f64, by in -200.0..200.0f64,
        len in 20.0..300.0f64, arc in any::<bool>()
    ) {
        let r = RopeSpec {
            name: String::new(),
            a: EndSpec { pos: [ax, ay], vel: [0.0, 0.0], locked: true },
            b: EndSpec { pos: [bx, by], vel: [0.0, 0.0], locked: false },
            length: len,
            points: vec![],
            metric: MetricKind::Magnitude,
            recip: RecipKind::Lut { entries: 256, nr: 1 },
            solve: if arc { SolveSpec::Arc } else { SolveSpec::Rigid },
            reel: None,
            collision: None,
            drive: None,
        };
        let s = scene(r, true, 0.95);
        let mut rope = build::<Fx>(&s, 0).expect("in range");
        let mut prev = rope.snapshot();
        let mut e50 = 0.0;
        for f in 1..=300 {
            rope.step();
            if f == 50 { e50 = energy(rope.as_ref(), &prev, 0.25); }
            if f == 300 {
                let e300 = energy(rope.as_ref(), &prev, 0.25);
                prop_assert!(e300 <= e50 + 0.25 * 0.01, "{} → {}", e50, e300);
            }
            prev = rope.snapshot();
        }
    }
}

/// The variants of the core's table, as scene fields.
fn variant_kinds() -> Vec<(MetricKind, RecipKind)> {
    use umirope::{MetricId, RecipId};
    umirope::Variant::ALL
        .iter()
        .map(|v| {
            let m = match v.metric() {
                MetricId::Magnitude => MetricKind::Magnitude,
                MetricId::MagnitudeLut => MetricKind::MagnitudeLut,
                MetricId::MagnitudeFolded => MetricKind::MagnitudeFolded,
                MetricId::Manhattan => MetricKind::Manhattan,
                MetricId::Octagonal => MetricKind::Octagonal,
            };
            let r = match v.recip() {
                RecipId::Lut { entries, nr } => RecipKind::Lut { entries: entries.into(), nr: nr.into() },
                RecipId::Folded { entries } => RecipKind::Folded { entries: entries.into() },
                RecipId::IntTable { .. } => RecipKind::IntTable,
            };
            (m, r)
        })
        .collect()
}

/// The path A → points → B in the metric, f64 px, from a snapshot.
fn path_length(m: MetricKind, a: [f64; 2], points: &[[f64; 2]], b: [f64; 2]) -> f64 {
    let seg = |p: [f64; 2], q: [f64; 2]| {
        let (x, y) = ((q[0] - p[0]).abs(), (q[1] - p[1]).abs());
        match m {
            MetricKind::Manhattan => x + y,
            MetricKind::Octagonal => x.max(y).max(x.max(y) * 7.0 / 8.0 + x.min(y) / 2.0),
            _ => x.hypot(y),
        }
    };
    let mut at = a;
    let mut len = 0.0;
    for &p in points.iter().chain([&b]) {
        len += seg(at, p);
        at = p;
    }
    len
}

proptest! {
    /// A long rope: ends flung to opposite corners of the domain at the
    /// largest velocities (the path ~46,300 px, past what 16.16 measures),
    /// on every variant and solve, over a pulley or not. Damped and
    /// undriven, the rope comes back to its length rather than creeping
    /// back a pixel a frame.
    #[test]
    fn long_ropes_flung_to_opposite_corners_come_back(
        sx in any::<bool>(), sy in any::<bool>(), variant in 0usize..umirope::Variant::ALL.len(),
        solve in prop_oneof![Just(SolveSpec::Rigid), Just(SolveSpec::Arc), Just(SolveSpec::Fraction(0.5))],
        both_free in any::<bool>(), pulley in any::<bool>(), len in 1.0..2000.0f64,
    ) {
        let (metric, recip) = variant_kinds()[variant];
        let c = |s: bool| if s { EDGE } else { -EDGE };
        let far = [c(sx), c(sy)];
        let near = [-far[0], -far[1]];
        // B in the middle, moving at the largest velocity toward `far`
        let b = EndSpec { pos: [0.0, 0.0], vel: far, locked: false };
        let a = EndSpec { pos: near, vel: [0.0, 0.0], locked: !both_free };
        let points = if pulley { vec![[near[0], 0.0]] } else { vec![] };
        let fixed = if pulley { EDGE } else { 0.0 };
        let r = RopeSpec {
            name: String::new(), a, b, length: fixed + len, points: points.clone(), metric, recip,
            solve, reel: None, collision: None, drive: None,
        };
        let s = scene(r, false, 0.9);
        let mut rope = build::<Fx>(&s, 0).expect("in range");
        rope.step();
        for _ in 0..300 {
            rope.step();
            prop_assert!(in_domain(rope.as_ref()));
        }
        // the source material's whole-px table is unbounded past its 256
        // entries (docs/ACCURACY.md): its ratio clamps to 1, so two free
        // ends of a long rope trade places each frame, in range or not
        if recip == RecipKind::IntTable {
            return Ok(());
        }
        // back to its length: the path in true px. A reciprocal-square-root
        // table with no Newton step measures a long segment a few percent
        // off (1.6% seen for 16 entries), and the rope settles where its own
        // metric reads the length, so those variants get 5%; the bug this
        // guards against left a rope 35% too long
        let snap = rope.snapshot();
        let got = path_length(metric, snap.a, &points, snap.b);
        let coarse = metric == MetricKind::MagnitudeLut && matches!(recip, RecipKind::Lut { nr: 0, .. });
        let tolerance = if coarse { 0.05 } else { 0.001 };
        prop_assert!(got <= (fixed + len) * (1.0 + tolerance) + 1.0, "{:?} {:?} {:?}: {} px for {}", metric, recip, solve, got, fixed + len);
    }
}

/// Capacity-full point lists build; one more point is a named error.
#[test]
fn capacity_full_and_one_more() {
    let pts: Vec<[f64; 2]> = (0..CAPACITY).map(|i| [i as f64, (i % 2) as f64]).collect();
    let r = RopeSpec {
        name: String::new(),
        a: EndSpec { pos: [0.0, 0.0], vel: [0.0, 0.0], locked: true },
        b: EndSpec { pos: [70.0, 0.0], vel: [0.0, 0.0], locked: false },
        length: 100.0,
        points: pts.clone(),
        metric: MetricKind::Magnitude,
        recip: RecipKind::default(),
        solve: SolveSpec::Rigid,
        reel: None,
        collision: None,
        drive: None,
    };
    assert!(build::<Fx>(&scene(r.clone(), true, 0.99), 0).is_ok());
    let mut more = r;
    more.points.push([1.0, 1.0]);
    let e = build::<Fx>(&scene(more, true, 0.99), 0).err().expect("rejected");
    assert_eq!(e.field, "ropes[0].points");
    assert!(e.allowed.contains("64"));
    let _ = Fx::from_f64(0.0);
}
