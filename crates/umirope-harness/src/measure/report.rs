//! The report's measurements, one [`Row`] per variant and solve mode: ns
//! per step, counted operations and SNES cycles, scene errors and energy
//! kept, gathered into a [`Report`] by [`build`].
//!
//! # What each figure is
//!
//! - **ns per step** (`taut`, `slack`): measured in process with
//!   [`std::time::Instant`] ([`time_steps`]): the median of
//!   [`Options::runs`] samples, each [`Options::iters`] copies of the rope
//!   stepped [`STEPS`] frames, on the timed scene (taut: as given, stretched
//!   every frame; slack: the same rope with a set length of 1000 px, never
//!   reached). A debug build is marked `"build": "debug"` and its times mean
//!   nothing. **Criterion (`cargo bench --bench step`) is the authoritative
//!   timing**; these figures are for the table and the plots, from one
//!   process.
//! - **ops per side** and **SNES cycles**: for the metric/reciprocal
//!   variants, [`opcount::count_variant`] (the same rows as
//!   `cargo bench --bench ops`: one taut frame of a rigid pendulum, per free
//!   side); for the solve-mode rows, the whole frame of the taut scene
//!   counted under [`Counted`] (every frame of it is taut), per free side.
//!   SNES cycles by [`crate::counts`].
//! - **error** ([`errors`]): per compared scene, the maximum over the
//!   scene's frames of the free ends' end-position error (px, Euclidean)
//!   against the f64 reference, with the scene's exact constants and with
//!   them quantised to 16.16 ([`crate::scene::quantised`]). The reference
//!   runs every rope with the exact Euclidean metric (the rope as physics
//!   has it), the variant runs every rope as a core rope of exactly the
//!   types it times — so a cheap metric pays for its own approximation
//!   here; each rope keeps its scene's solve (solve-mode rows: that mode on
//!   both sides). Scenes that wrap are left out ([`errors::comparable`]):
//!   the reference knows no scenery.
//! - **energy kept** ([`energy`]): the method of `tests/energy.rs` — a
//!   frictionless pendulum, L = 100 px, g = 0.25 px/frame², pivot locked,
//!   released from rest at 30° and 60°, 10 periods; energy
//!   `(1 − cos θ_last)/(1 − cos θ₀)` with `θ_last` the largest angle of the
//!   last period. Variant rows use the timed scene's solve; solve-mode rows
//!   their own mode.

use std::time::{SystemTime, UNIX_EPOCH};

use serde::{Deserialize, Serialize};
use umirope::{Fx, Lut, Magnitude, Metric, Recip, Rope, Variant, with_variant};
use umirope_reference::{RefRope, RefSolve};

use crate::backend::{CAPACITY, build_rope};
use crate::counts;
use crate::measure::energy::{self, AmplitudeSeries, EnergyKept, core_swing};
use crate::measure::errors::{self, SceneErrors, errors_on, with_solve};
use crate::measure::machine::{self, Machine};
use crate::measure::opcount;
use crate::measure::plain::PlainF64;
use crate::measure::swing::Pendulum;
use crate::measure::timing::{Options, STEPS, time_steps};
use crate::num::{Counted, F64, OpCounts, SimReal, count};
use crate::sim::reference_rope;
use crate::spec::{Scene, SolveSpec};

/// The version of the serialised [`Report`]'s layout.
pub const SCHEMA: u32 = 2;

/// How the timings were taken.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TimingSetup {
    /// Steps per iteration.
    pub steps: u64,
    /// Iterations per sample.
    pub iters: u64,
    /// Samples per figure.
    pub runs: u64,
    /// The timed scene.
    pub scene: String,
}

/// ns per step.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct NsPerStep {
    /// The swing, stretched every frame: the solve always runs.
    pub taut: f64,
    /// The same rope, never stretched.
    pub slack: f64,
}

/// One row of the report.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Row {
    /// The variant's name, as in `benches/step.rs`.
    pub variant: String,
    /// `baseline` (the plain f64 step), `variant` (a metric/reciprocal
    /// choice) or `solve` (a solve mode).
    pub kind: String,
    /// Number system.
    pub number: String,
    /// Metric.
    pub metric: String,
    /// Reciprocal method.
    pub recip: String,
    /// Solve mode of the energy column (and of the errors, for solve rows).
    pub solve: String,
    /// Measured ns per step.
    pub ns_per_step: NsPerStep,
    /// `ns_per_step.taut` over the plain f64 step's (the honest
    /// yardstick: a minimal f64 step of the same physics, [`PlainF64`]).
    pub ratio_to_plain_f64: f64,
    /// Counted operations per side per frame.
    pub ops_per_side: Option<OpCounts>,
    /// Where the counts come from.
    pub ops_source: String,
    /// Estimated SNES cycles per side per frame.
    pub snes_cycles: Option<u64>,
    /// Per compared scene.
    pub errors: Vec<SceneErrors>,
    /// Energy kept after 10 periods.
    pub energy_kept: EnergyKept,
}

impl Row {
    /// The largest end-position error over the compared scenes (exact
    /// constants, or quantised); `None` if no scene ran.
    #[must_use]
    pub fn worst(&self, quantised: bool) -> Option<f64> {
        self.errors
            .iter()
            .filter_map(|e| if quantised { e.pos_max_quantised_px } else { e.pos_max_exact_px })
            .reduce(|a, b| if a.is_nan() || b.is_nan() { f64::NAN } else { a.max(b) })
    }
}

/// A whole run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Report {
    /// [`SCHEMA`].
    pub schema: u32,
    /// When (s since 1970).
    pub unix_time: u64,
    /// `release` or `debug`.
    pub build: String,
    /// Where.
    pub machine: Machine,
    /// How the timings were taken.
    pub timing: TimingSetup,
    /// The scenes compared.
    pub scenes: Vec<String>,
    /// One row per variant, then one per solve mode.
    pub variants: Vec<Row>,
    /// The amplitude envelopes ([`energy::amplitude`]).
    pub amplitude: Vec<AmplitudeSeries>,
}

/// The slack copy of a timed scene: its first rope with a set length of
/// 1000 px, never reached.
#[must_use]
pub fn slack(taut: &Scene) -> Scene {
    let mut slack = taut.clone();
    slack.ropes[0].length = 1000.0;
    slack
}

fn solve_name(s: SolveSpec, substeps: u32) -> String {
    let base = s.to_string();
    if substeps > 1 { format!("{base} ×{substeps} substeps") } else { base }
}

/// What every row shares: the scenes and the options.
struct Ctx {
    o: Options,
    taut: Scene,
    slack: Scene,
    scenes: Vec<(String, Scene)>,
}

impl Ctx {
    fn errors_on<N: SimReal, M: Metric, R: Recip>(&self, make: impl Fn(&Scene) -> Scene) -> Vec<SceneErrors> {
        errors_on::<N, M, R>(&self.scenes, self.o.max_frames, make)
    }
}

/// A metric/reciprocal variant of the core in `N`.
fn variant_row<N: SimReal, M: Metric, R: Recip>(c: &Ctx, name: &str, v: Variant, plain_ns: f64) -> Row {
    let taut_rope = build_rope::<N, M, R>(&c.taut, 0).ok();
    let slack_rope = build_rope::<N, M, R>(&c.slack, 0).ok();
    let t = |r: Option<Rope<N, M, R, CAPACITY>>| r.map_or(f64::NAN, |r| time_steps(&c.o, &r, |r| r.step()));
    let ns = NsPerStep { taut: t(taut_rope), slack: t(slack_rope) };
    let solve = c.taut.ropes[0].solve;
    let ops = opcount::count_variant::<N, M, R>(name, solve);
    Row {
        variant: name.to_string(),
        kind: "variant".into(),
        number: N::KIND.into(),
        metric: v.metric().to_string(),
        recip: if N::KIND == "f64" { "divide".into() } else { v.recip().to_string() },
        solve: solve_name(solve, 1),
        ratio_to_plain_f64: ns.taut / plain_ns,
        ns_per_step: ns,
        ops_per_side: Some(ops.step_taut),
        ops_source: "opcount::count_variant (taut pendulum, the timed scene's solve)".into(),
        snes_cycles: Some(ops.snes_cycles),
        errors: c.errors_on::<N, M, R>(Scene::clone),
        energy_kept: energy::energy(|th| core_swing::<N, M, R>(th, solve, 1)),
    }
}

/// The plain f64 row (and its taut ns, the ratios' denominator): timed
/// only; its errors are not measured (it runs one scene's rope).
fn plain_row(c: &Ctx) -> Row {
    let (taut, slack) = (PlainF64::new(&c.taut), PlainF64::new(&c.slack));
    let ns =
        NsPerStep { taut: time_steps(&c.o, &taut, PlainF64::step), slack: time_steps(&c.o, &slack, PlainF64::step) };
    Row {
        variant: "plain f64".into(),
        kind: "baseline".into(),
        number: "f64".into(),
        metric: "Magnitude".into(),
        recip: "divide".into(),
        solve: solve_name(SolveSpec::Arc, 1),
        ratio_to_plain_f64: 1.0,
        ns_per_step: ns,
        ops_per_side: None,
        ops_source: "none (the bench's yardstick, not counted)".into(),
        snes_cycles: None,
        errors: c
            .scenes
            .iter()
            .map(|(name, _)| SceneErrors { scene: name.clone(), pos_max_exact_px: None, pos_max_quantised_px: None })
            .collect(),
        energy_kept: EnergyKept { deg30: None, deg60: None },
    }
}

/// The f64 reference row.
fn reference_row(c: &Ctx, plain_ns: f64) -> Row {
    let (taut, slack) = (reference_rope(&c.taut, 0), reference_rope(&c.slack, 0));
    let ns = NsPerStep { taut: time_steps(&c.o, &taut, RefRope::step), slack: time_steps(&c.o, &slack, RefRope::step) };
    let solve = c.taut.ropes[0].solve;
    let ref_solve = match solve {
        SolveSpec::Rigid => RefSolve::Rigid,
        SolveSpec::Arc => RefSolve::Arc,
        SolveSpec::Fraction(f) => RefSolve::Fraction(f),
        SolveSpec::Spring { stiffness, damping } => RefSolve::Spring { stiffness, damping },
    };
    Row {
        variant: "f64 reference".into(),
        kind: "variant".into(),
        number: "f64".into(),
        metric: "Magnitude".into(),
        recip: "divide".into(),
        solve: solve_name(solve, 1),
        ratio_to_plain_f64: ns.taut / plain_ns,
        ns_per_step: ns,
        ops_per_side: None,
        ops_source: "none (independent f64 code, not counted)".into(),
        snes_cycles: None,
        errors: c
            .scenes
            .iter()
            .map(|(name, _)| SceneErrors {
                scene: name.clone(),
                pos_max_exact_px: Some(0.0),
                pos_max_quantised_px: None,
            })
            .collect(),
        energy_kept: energy::energy(|th| Pendulum::STANDARD.reference(th, ref_solve, 1)),
    }
}

/// A solve mode, on 16.16 with the exact square root and the 256-entry
/// reciprocal (the energy tests' variant).
fn solve_row(c: &Ctx, name: &'static str, solve: SolveSpec, substeps: u32, plain_ns: f64) -> Row {
    type M = Magnitude;
    type R = Lut<256, 1>;
    let taut_s = with_solve(&c.taut, solve, substeps);
    let slack_s = with_solve(&c.slack, solve, substeps);
    let t = |s: &Scene| build_rope::<Fx, M, R>(s, 0).map_or(f64::NAN, |r| time_steps(&c.o, &r, |r| r.step()));
    let ns = NsPerStep { taut: t(&taut_s), slack: t(&slack_s) };
    // the whole frame, counted, every frame of the taut scene
    let ops = build_rope::<Counted<Fx>, M, R>(&taut_s, 0).ok().map(|mut r| {
        const FRAMES: u64 = 64;
        let mut total = OpCounts::default();
        for _ in 0..FRAMES {
            let ((), n) = count(|| r.step());
            total += n;
        }
        total.per(FRAMES)
    });
    Row {
        variant: name.to_string(),
        kind: "solve".into(),
        number: Fx::KIND.into(),
        metric: "Magnitude".into(),
        recip: "lut256+1".into(),
        solve: solve_name(solve, substeps),
        ratio_to_plain_f64: ns.taut / plain_ns,
        ns_per_step: ns,
        snes_cycles: ops.as_ref().map(counts::cycles),
        ops_per_side: ops,
        ops_source: "the taut scene's whole frame under Counted, 64 frames".into(),
        errors: c.errors_on::<Fx, M, R>(|s| with_solve(s, solve, substeps)),
        energy_kept: energy::energy(|th| core_swing::<Fx, M, R>(th, solve, substeps)),
    }
}

/// Measures everything (see the module doc): `timed` (named `timed_name`)
/// is the timed scene, `scenes` the scenes compared, by file name (those
/// that wrap are left out, [`errors::comparable`]).
#[must_use]
pub fn build(o: &Options, timed_name: &str, timed: &Scene, scenes: Vec<(String, Scene)>) -> Report {
    let load_before = machine::loadavg();
    let c = Ctx { o: o.clone(), taut: timed.clone(), slack: slack(timed), scenes: errors::comparable(scenes) };
    let plain = plain_row(&c);
    let plain_ns = plain.ns_per_step.taut;
    let mut rows = vec![plain, reference_row(&c, plain_ns)];
    rows.push(variant_row::<F64, Magnitude, Lut<256, 1>>(&c, "f64 core", Variant::MagnitudeNr1, plain_ns));
    for v in Variant::ALL {
        rows.push(with_variant!(v, M, R => variant_row::<Fx, M, R>(&c, &format!("16.16 {v}"), v, plain_ns)));
    }
    for (name, solve, sub) in [
        ("solve: Rigid", SolveSpec::Rigid, 1),
        ("solve: Arc", SolveSpec::Arc, 1),
        ("solve: Rigid ×8 substeps", SolveSpec::Rigid, 8),
        ("solve: Spring k=0.5 c=0", SolveSpec::Spring { stiffness: 0.5, damping: 0.0 }, 1),
    ] {
        rows.push(solve_row(&c, name, solve, sub, plain_ns));
    }
    let unix_time = SystemTime::now().duration_since(UNIX_EPOCH).map_or(0, |d| d.as_secs());
    Report {
        schema: SCHEMA,
        unix_time,
        build: if cfg!(debug_assertions) { "debug" } else { "release" }.into(),
        machine: machine::machine(load_before),
        timing: TimingSetup {
            steps: STEPS as u64,
            iters: o.iters as u64,
            runs: o.runs as u64,
            scene: timed_name.into(),
        },
        scenes: c.scenes.iter().map(|(n, _)| n.clone()).collect(),
        variants: rows,
        amplitude: energy::amplitude(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene;

    /// The plain f64 step is the physics of the timed scene: it follows
    /// the f64 reference's rope (Arc, exact) over 600 frames.
    #[test]
    fn the_plain_f64_step_follows_the_reference() {
        let taut = scene::load(scene::scenes_dir().join("pendulum_wide.ron")).unwrap_or_else(|e| panic!("{e}"));
        let (mut plain, mut reference) = (PlainF64::new(&taut), reference_rope(&taut, 0));
        let mut worst = 0f64;
        for _ in 0..600 {
            plain.step();
            reference.step();
            worst = worst.max(plain.pos().distance(reference.b.pos));
        }
        assert!(worst < 1e-6, "{worst}");
    }

    #[test]
    fn the_median_is_the_middle_sample() {
        assert_eq!(crate::measure::timing::median(vec![3.0, 1.0, 2.0]), 2.0);
        assert!(crate::measure::timing::median(Vec::new()).is_nan());
    }
}
