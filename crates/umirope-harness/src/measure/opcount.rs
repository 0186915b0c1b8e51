//! Counted operations per side per frame, for every variant, by running the
//! real solver under [`Counted`] — not by reading the code.
//!
//! The scene is a pendulum: end A locked at the pivot, end B free, so each
//! frame's count is one side's. The taut phase (the solve runs every frame)
//! and the slack phase (the rope only measures itself) are counted apart,
//! because the taut phase is the real cost.

use umirope::{Config, End, Fx, Lut, Magnitude, Metric, Recip, Rope, Variant, Vec2, with_variant};

use crate::backend;
use crate::counts as cost;
use crate::num::{Counted, F64, OpCounts, SimReal, count};
use crate::spec::SolveSpec;

/// One variant's counts.
#[derive(Clone, Debug, serde::Serialize)]
pub struct OpsRow {
    /// The variant: number system, metric, reciprocal method.
    pub variant: String,
    /// ROM bytes of its tables.
    pub table_bytes: usize,
    /// The positional solve of one taut frame, per free side.
    pub solve_taut: OpCounts,
    /// The positional solve of one slack frame (measuring only).
    pub solve_slack: OpCounts,
    /// A whole taut frame (reel, Verlet with gravity, solve), per free side.
    pub step_taut: OpCounts,
    /// Estimated SNES cycles of `step_taut`.
    pub snes_cycles: u64,
    /// Ropes that fit in 10% of a 60 Hz frame.
    pub ropes_per_tenth_frame: u64,
}

const FRAMES: usize = 64;

fn pendulum<N: SimReal, M: Metric, R: Recip>(len: f64, solve: SolveSpec) -> Rope<Counted<N>, M, R, 64> {
    let c = |x: f64| Counted(N::from_f64(x).unwrap_or(N::ZERO));
    let a = End::locked(Vec2::new(c(0.0), c(0.0)));
    let b = End::free(Vec2::new(c(60.0), c(80.0)));
    let solve = backend::solve::<Counted<N>>(solve, "solve").unwrap_or(umirope::Solve::Rigid);
    let cfg = Config::default().with_solve(solve).with_gravity(Vec2::new(c(0.0), c(0.25)));
    match Rope::new(a, b, c(len), cfg) {
        Ok(r) => r,
        // the figures above are in range for every number system
        Err(e) => unreachable!("pendulum: {e}"),
    }
}

/// Counts one variant, solving with `solve`.
#[must_use]
pub fn count_variant<N: SimReal, M: Metric, R: Recip>(name: &str, solve: SolveSpec) -> OpsRow {
    // taut: L = 100 and the end starts at 100 px, falling
    let mut rope = pendulum::<N, M, R>(100.0, solve);
    let (mut solved, mut step) = (OpCounts::default(), OpCounts::default());
    let mut taut_frames = 0;
    for _ in 0..FRAMES {
        let ((), adv) = count(|| rope.advance());
        let taut = rope.excess() > Counted(N::ZERO);
        let ((), sol) = count(|| rope.constrain());
        if taut {
            taut_frames += 1;
            solved += sol;
            step += adv;
            step += sol;
        }
    }
    // slack: L = 200, the end 100 px from the pivot
    let mut slack = pendulum::<N, M, R>(200.0, solve);
    let mut loose = OpCounts::default();
    for _ in 0..8 {
        slack.advance();
        let ((), sol) = count(|| slack.constrain());
        loose += sol;
    }
    let step_taut = step.per(taut_frames);
    let snes_cycles = cost::cycles(&step_taut);
    OpsRow {
        variant: name.to_string(),
        table_bytes: M::TABLE_BYTES + if M::TABLE_BYTES > 0 { 0 } else { R::TABLE_BYTES },
        solve_taut: solved.per(taut_frames),
        solve_slack: loose.per(8),
        step_taut,
        snes_cycles,
        ropes_per_tenth_frame: cost::ropes_per_tenth_frame(snes_cycles),
    }
}

/// Every row of the core's variant table in 16.16, and the same algorithm
/// in f64, counted with `solve`.
#[must_use]
pub fn count_all(solve: SolveSpec) -> Vec<OpsRow> {
    let mut rows = vec![count_variant::<F64, Magnitude, Lut<256, 1>>("f64 core (sqrt + divide)", solve)];
    for v in Variant::ALL {
        rows.push(with_variant!(v, M, R => count_variant::<Fx, M, R>(&format!("16.16 {v}"), solve)));
    }
    rows
}

/// The source material's own count of its solve, per side: one divide, two
/// multiplies to normalise and two to scale.
#[must_use]
pub fn source_material_row() -> OpsRow {
    let c = OpCounts { div: 1, mul_full: 4, ..OpCounts::default() };
    let snes = cost::cycles(&c);
    OpsRow {
        variant: "source material, as it counts itself".into(),
        table_bytes: 0,
        solve_taut: c,
        solve_slack: OpCounts::default(),
        step_taut: c,
        snes_cycles: snes,
        ropes_per_tenth_frame: cost::ropes_per_tenth_frame(snes),
    }
}

/// The counts as a Markdown table.
#[must_use]
pub fn markdown(rows: &[OpsRow]) -> String {
    let mut s = String::from(
        "| variant | table B | solve: mul 32×32 / 32×16 / 16×16 | div | add | shift (bits) | cmp | lookup | sqrt loop | slack solve muls | whole step muls | SNES cycles/step | ropes in 10% frame |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        let t = &r.solve_taut;
        s += &format!(
            "| {} | {} | {} / {} / {} | {} | {} | {} ({}) | {} | {} | {} | {} | {} | {} | {} |\n",
            r.variant,
            r.table_bytes,
            t.mul_full,
            t.mul_half,
            t.mul_narrow,
            t.div,
            t.add,
            t.shift,
            t.shift_bits,
            t.cmp,
            t.lookup,
            t.sqrt_loop,
            r.solve_slack.muls(),
            r.step_taut.muls(),
            r.snes_cycles,
            r.ropes_per_tenth_frame
        );
    }
    s
}

#[cfg(test)]
mod tests {
    use umirope::{MagnitudeLut, Octagonal};

    use super::*;

    /// The goals of the counting report, held as figures of the real code:
    /// a shift-only metric needs at most 3 multiplies and 0 divides per
    /// side; Euclidean by table at most 9 multiplies, 0 divides and no
    /// square-root loop.
    #[test]
    fn per_side_goals() {
        let oct = count_variant::<Fx, Octagonal, Lut<256, 0>>("oct", SolveSpec::Rigid);
        assert!(oct.solve_taut.muls() <= 3, "{:?}", oct.solve_taut);
        assert_eq!(oct.solve_taut.div, 0);
        let eu = count_variant::<Fx, MagnitudeLut<256, 1>, Lut<256, 1>>("eu", SolveSpec::Rigid);
        assert!(eu.solve_taut.muls() <= 9, "{:?}", eu.solve_taut);
        assert_eq!((eu.solve_taut.div, eu.solve_taut.sqrt_loop), (0, 0));
        let f = count_variant::<F64, Magnitude, Lut<256, 1>>("f64", SolveSpec::Rigid);
        assert_eq!(f.solve_taut.div, 1, "the float solve divides once per side");
    }

    /// Effects a rope does not turn on do no work: the slack solve of a
    /// rope with no constraint counts nothing at all.
    #[test]
    fn off_effects_cost_nothing() {
        let c = |x: f64| Counted(Fx::from_f64(x).unwrap());
        let a = End::locked(Vec2::new(c(0.0), c(0.0)));
        let b = End::free(Vec2::new(c(60.0), c(80.0)));
        let mut bare = Rope::<Counted<Fx>, Magnitude, Lut<256, 1>, 4>::new(a, b, c(50.0), Config::default()).unwrap();
        let ((), n) = count(|| bare.step());
        // a free end with no gravity and no friction: only `pos − prev` and
        // `pos + vel` (4 adds) and the domain clamp (4 × 2 compares)
        assert_eq!(n.muls(), 0);
        assert_eq!(n.add, 4);
        let mut g = bare;
        g.set_config(Config::default().with_gravity(Vec2::new(c(0.0), c(0.25)))).unwrap();
        let ((), with_g) = count(|| g.step());
        assert_eq!(with_g.add, n.add + 2, "gravity adds two adds a free end and nothing else");
        assert_eq!(with_g.muls(), 0);
    }
}
