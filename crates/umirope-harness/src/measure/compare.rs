//! `umirope compare`: how far a core variant strays from the f64 reference,
//! per rope, with arithmetic error told apart from constant quantisation.
//!
//! Each rope of a scene runs three times in lockstep:
//!
//! - the core in number system `N` (16.16 for the CLI) on the scene;
//! - the f64 reference on the scene's exact constants ("exact");
//! - the f64 reference on [`quantised`] constants, the values the 16.16
//!   core really runs ("quantised").
//!
//! Against each reference, per state `f = 0..=frames` (see [`crate::sim`]):
//!
//! ```text
//! pos(f)   = max over free ends e of |e_core − e_ref|        (px, Euclidean)
//! len(f)   = |measured_core − measured_ref|                  (px, rope's own metric;
//!                                                             the reference measures exactly)
//! euclid(f)= |Σ|segment|_core − Σ|segment|_ref|              (px, true Euclidean polyline)
//! ```
//!
//! and the table shows each one's maximum over the run and its final value.
//! The gap between the "exact" and "quantised" rows is what the scene's
//! constants cost (9.8/3600 px/frame² is not a 16.16 value); the
//! "quantised" row alone is what the core's arithmetic costs.

use std::fmt;

use crate::backend::Snapshot;
use crate::error::BuildError;
use crate::num::SimReal;
use crate::scene::quantised;
use crate::sim::{RefSim, Sim, euclidean_length};
use crate::spec::{RopeSpec, Scene};

/// Maximum and final values of one error over a run.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Track {
    /// The largest value over every state.
    pub max: f64,
    /// The value in the last state.
    pub last: f64,
}

impl Track {
    fn push(&mut self, x: f64) {
        // NaN (a blown-up run) is kept visible rather than ignored by `max`
        self.max = if x.is_nan() || self.max.is_nan() { f64::NAN } else { self.max.max(x) };
        self.last = x;
    }
}

/// A core rope's errors against one reference run.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Errors {
    /// End position (px): the farther of the free ends.
    pub pos: Track,
    /// Measured length in the rope's own metric (px).
    pub len: Track,
    /// True Euclidean length of the polyline (px).
    pub euclid: Track,
}

impl Errors {
    fn push(&mut self, spec: &RopeSpec, core: &Snapshot, reference: &Snapshot) {
        let dist = |p: [f64; 2], q: [f64; 2]| (p[0] - q[0]).hypot(p[1] - q[1]);
        let mut pos: f64 = 0.0;
        if !spec.a.locked {
            pos = pos.max(dist(core.a, reference.a));
        }
        if !spec.b.locked {
            pos = pos.max(dist(core.b, reference.b));
        }
        self.pos.push(pos);
        self.len.push((core.measured - reference.measured).abs());
        self.euclid.push((euclidean_length(core) - euclidean_length(reference)).abs());
    }
}

/// One rope's comparison.
#[derive(Clone, Debug, PartialEq)]
pub struct RopeComparison {
    /// Its index in the scene.
    pub index: usize,
    /// Its name in the scene (may be empty).
    pub name: String,
    /// Metric, reciprocal method and solve, e.g. `Magnitude lut256/1 rigid`.
    pub variant: String,
    /// Against the f64 reference with the scene's exact constants.
    pub exact: Errors,
    /// Against the f64 reference with the constants quantised to 16.16.
    pub quantised: Errors,
}

/// A whole scene's comparison; [`fmt::Display`] prints the table.
#[derive(Clone, Debug, PartialEq)]
pub struct Comparison {
    /// The scene's title.
    pub title: String,
    /// The core's number system ([`SimReal::KIND`]).
    pub kind: &'static str,
    /// Frames run.
    pub frames: u32,
    /// Per rope, in scene order.
    pub ropes: Vec<RopeComparison>,
}

/// Runs `scene` for `frames` frames on the core in `N` and on both
/// references, and measures the differences (see the module doc).
///
/// # Errors
/// The first value the core rejects (none in a loaded scene); a scene with
/// an input track (the f64 reference has no play verbs, so the two would
/// part at the first one).
pub fn compare<N: SimReal>(scene: &Scene, frames: u32) -> Result<Comparison, BuildError> {
    if !scene.input.is_empty() {
        return Err(BuildError {
            field: "input".into(),
            allowed: "no input track: the f64 reference does not play (run the scene with `umirope run`)".into(),
        });
    }
    let q = quantised(scene);
    let mut core = Sim::new::<N>(scene)?;
    let mut exact = RefSim::new(scene);
    let mut quant = RefSim::new(&q);
    let mut errs = vec![(Errors::default(), Errors::default()); scene.ropes.len()];
    let mut measure = |core: &Sim<'_>, exact: &RefSim<'_>, quant: &RefSim<'_>| {
        let (c, e, q) = (core.snapshots(), exact.snapshots(), quant.snapshots());
        for (i, spec) in scene.ropes.iter().enumerate() {
            errs[i].0.push(spec, &c[i], &e[i]);
            errs[i].1.push(spec, &c[i], &q[i]);
        }
    };
    measure(&core, &exact, &quant);
    for _ in 0..frames {
        core.step()?;
        exact.step();
        quant.step();
        measure(&core, &exact, &quant);
    }
    let ropes = scene
        .ropes
        .iter()
        .zip(errs)
        .enumerate()
        .map(|(index, (spec, (exact, quantised)))| RopeComparison {
            index,
            name: spec.name.clone(),
            variant: variant_name(spec),
            exact,
            quantised,
        })
        .collect();
    Ok(Comparison { title: scene.title.clone(), kind: N::KIND, frames, ropes })
}

/// A short name of a rope's variant: metric, reciprocal method, solve.
#[must_use]
pub fn variant_name(spec: &RopeSpec) -> String {
    match spec.variant() {
        Some(v) => format!("{v} {}", spec.solve),
        None => format!("{} {} {}", spec.metric, spec.recip, spec.solve),
    }
}

/// `x` in a short scientific form (`0` for exactly zero).
#[must_use]
pub fn sci(x: f64) -> String {
    if x == 0.0 { "0".to_string() } else { format!("{x:.2e}") }
}

impl Comparison {
    /// The table's rows (header first), as cells.
    #[must_use]
    pub fn rows(&self) -> Vec<Vec<String>> {
        let mut rows = vec![
            [
                "rope",
                "variant",
                "reference",
                "pos max",
                "pos final",
                "len max",
                "len final",
                "euclid max",
                "euclid final",
            ]
            .map(str::to_string)
            .to_vec(),
        ];
        for r in &self.ropes {
            let name = if r.name.is_empty() {
                format!("{}", r.index)
            } else {
                format!("{} {}", r.index, crate::scene::printable(&r.name))
            };
            for (which, e) in [("exact", &r.exact), ("quantised", &r.quantised)] {
                let first = which == "exact";
                rows.push(vec![
                    if first { name.clone() } else { String::new() },
                    if first { r.variant.clone() } else { String::new() },
                    which.to_string(),
                    sci(e.pos.max),
                    sci(e.pos.last),
                    sci(e.len.max),
                    sci(e.len.last),
                    sci(e.euclid.max),
                    sci(e.euclid.last),
                ]);
            }
        }
        rows
    }
}

impl fmt::Display for Comparison {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let title = if self.title.is_empty() { "scene".to_string() } else { crate::scene::printable(&self.title) };
        writeln!(
            f,
            "{title}: {} core against the f64 reference (exact and 16.16-quantised constants), \
             {} frames; errors in px",
            self.kind, self.frames
        )?;
        writeln!(f)?;
        let rows = self.rows();
        let cols = rows[0].len();
        let width: Vec<usize> =
            (0..cols).map(|c| rows.iter().map(|r| r[c].chars().count()).max().unwrap_or(0)).collect();
        // text columns left, numbers right
        let numeric = |c: usize| c >= 3;
        let line = |f: &mut fmt::Formatter<'_>, row: &[String]| -> fmt::Result {
            f.write_str("|")?;
            for (c, cell) in row.iter().enumerate() {
                if numeric(c) {
                    write!(f, " {cell:>w$} |", w = width[c])?;
                } else {
                    write!(f, " {cell:<w$} |", w = width[c])?;
                }
            }
            writeln!(f)
        };
        line(f, &rows[0])?;
        f.write_str("|")?;
        for (c, w) in width.iter().enumerate() {
            let dashes = "-".repeat(*w);
            if numeric(c) {
                write!(f, "-{dashes}:|")?;
            } else {
                write!(f, "-{dashes}-|")?;
            }
        }
        writeln!(f)?;
        for row in &rows[1..] {
            line(f, row)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::num::F64;
    use crate::scene;

    fn asset(name: &str) -> Scene {
        scene::load(scene::scenes_dir().join(name)).unwrap_or_else(|e| panic!("{e}"))
    }

    #[test]
    fn the_core_as_f64_matches_the_exact_reference() {
        let s = asset("seed_grid.ron");
        let c = compare::<F64>(&s, 600).unwrap();
        for r in &c.ropes {
            assert!(r.exact.pos.max < 1e-9, "{c}");
            assert!(r.exact.len.max < 1e-9, "{c}");
            assert!(r.exact.euclid.max < 1e-9, "{c}");
        }
    }

    #[test]
    fn the_table_has_a_header_and_two_rows_per_rope() {
        let s = asset("seed_grid.ron");
        let c = compare::<umirope::Fx>(&s, 60).unwrap();
        let text = c.to_string();
        let lines: Vec<&str> = text.lines().filter(|l| l.starts_with('|')).collect();
        assert_eq!(lines.len(), 2 + 2 * s.ropes.len(), "{text}");
        assert!(lines[0].contains("pos max") && lines[0].contains("euclid final"), "{text}");
        // aligned: every table line has the same width
        let w = lines[0].chars().count();
        assert!(lines.iter().all(|l| l.chars().count() == w), "{text}");
        // the 16.16 core is close to the quantised reference on the damped seed
        for r in &c.ropes {
            assert!(r.quantised.pos.max < 0.5, "{text}");
        }
    }
}
