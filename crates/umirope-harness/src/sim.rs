//! The simulation driver: a scene run frame by frame, on core ropes of any
//! number system ([`Sim`]) or on the f64 reference ([`RefSim`]), with the
//! reel program applied before each frame's step.
//!
//! # Frames
//!
//! State `0` is the scene as written; frame `f` (0-based) is the step from
//! state `f` to state `f + 1`, and the reel cues whose `frame` is `f` are
//! applied just before it, then the input track's entries in force at
//! `f` (play verbs: [`crate::spec::InputSpec`]). A run of `n` frames therefore has `n + 1`
//! states, and [`run`] returns all of them: `run(scene, n)[f][i]` is rope
//! `i` in state `f`.
//!
//! # The reference rope of a scene
//!
//! [`reference_rope`] builds a [`RefRope`] by the same effects rule as
//! [`crate::backend::config`]: only the effects the scene lists are on, a
//! `Reel` effect without a rope `reel` gets limits `[1, 32767]` at rate 0,
//! and `Substeps` runs `substeps` steps a frame.
//! The reference is exact, so `MagnitudeLut` and `MagnitudeFolded` map to `Magnitude`, and the
//! reciprocal method has no counterpart. Points are pushed after the rope is
//! made, exactly as the core ropes are built; on both sides a push moves the
//! spring's `len_prev` by the length it adds, so a pulley is not read as a
//! stretch on the first frame.

use umirope_reference::{RefRope, RefScenery, RefWrapRope};

pub use crate::backend::reference::{ref_metric, ref_snapshot, reference_rope};
use crate::backend::reference::{ref_scenery, ref_wrap_rope};
use crate::backend::{SimRope, Snapshot, wrapping};
use crate::error::BuildError;
use crate::num::SimReal;
use crate::spec::{InputSchedule, InputSpec, ReelSchedule, Scene};
use crate::variant;

/// A scene running on core ropes.
pub struct Sim<'s> {
    scene: &'s Scene,
    reel: ReelSchedule,
    input: InputSchedule,
    ropes: Vec<Box<dyn SimRope>>,
    frame: u32,
}

impl<'s> Sim<'s> {
    /// Every rope of `scene` as a core rope in number system `N`, at state 0.
    ///
    /// # Errors
    /// The first value the core rejects (none in a loaded scene).
    pub fn new<N: SimReal>(scene: &'s Scene) -> Result<Self, BuildError> {
        Ok(Self {
            scene,
            reel: ReelSchedule::new(scene),
            input: InputSchedule::new(scene),
            ropes: variant::build_all::<N>(scene)?,
            frame: 0,
        })
    }

    /// The state number (frames stepped so far).
    #[must_use]
    pub fn frame(&self) -> u32 {
        self.frame
    }

    /// The ropes, in scene order.
    #[must_use]
    pub fn ropes(&self) -> &[Box<dyn SimRope>] {
        &self.ropes
    }

    /// The ropes, to change (the viewer's play mode applies its verbs
    /// through [`apply_input`]).
    pub fn ropes_mut(&mut self) -> &mut [Box<dyn SimRope>] {
        &mut self.ropes
    }

    /// One frame: this frame's reel cues and input, then every rope's step.
    ///
    /// # Errors
    /// A reel rate the core rejects (none in a loaded scene).
    pub fn step(&mut self) -> Result<(), BuildError> {
        apply_reel_program(self.scene, &self.reel, self.frame, &mut self.ropes)?;
        let input: Vec<&InputSpec> = self.input.at(self.scene, self.frame).collect();
        apply_input(self.scene, input, &mut self.ropes)?;
        for rope in &mut self.ropes {
            rope.step();
        }
        self.frame = self.frame.saturating_add(1);
        Ok(())
    }

    /// Every rope's state now.
    #[must_use]
    pub fn snapshots(&self) -> Vec<Snapshot> {
        self.ropes.iter().map(|r| r.snapshot()).collect()
    }
}

/// Runs `scene` for `frames` frames on core ropes in number system `N`:
/// `frames + 1` states (see the module doc), each one snapshot per rope.
///
/// # Errors
/// The first value the core rejects (none in a loaded scene).
pub fn run<N: SimReal>(scene: &Scene, frames: u32) -> Result<Vec<Vec<Snapshot>>, BuildError> {
    let mut sim = Sim::new::<N>(scene)?;
    let mut out = Vec::with_capacity(frames as usize + 1);
    out.push(sim.snapshots());
    for _ in 0..frames {
        sim.step()?;
        out.push(sim.snapshots());
    }
    Ok(out)
}

/// Applies the reel program's cues for frame `frame` to core ropes (see
/// [`ReelSchedule::at`]); call it before that frame's step.
///
/// # Errors
/// A rate the core rejects (none in a loaded scene); the cues before it
/// are applied.
pub fn apply_reel_program(
    scene: &Scene,
    reel: &ReelSchedule,
    frame: u32,
    ropes: &mut [Box<dyn SimRope>],
) -> Result<(), BuildError> {
    for (i, rate) in reel.at(scene, frame) {
        if let Some(rope) = ropes.get_mut(i) {
            rope.set_reel_rate(rate)?;
        }
    }
    Ok(())
}

/// Applies input entries (in order) to core ropes; call it before the
/// frame's step, after the reel program. A verb the core refuses in the
/// state it finds (a push on a locked end, a pump on a locked end) does
/// nothing, as a game ignores a button that does not apply; the count of
/// those is returned.
///
/// # Errors
/// A value the number system cannot hold (none in a loaded scene).
pub fn apply_input<'a>(
    scene: &Scene,
    input: impl IntoIterator<Item = &'a InputSpec>,
    ropes: &mut [Box<dyn SimRope>],
) -> Result<u32, BuildError> {
    let mut refused = 0u32;
    for e in input {
        let (Some(rope), Some(spec)) = (ropes.get_mut(e.rope), scene.ropes.get(e.rope)) else { continue };
        if !rope.play(wrapping::side(e.side), &e.verb, spec.solve)? {
            refused = refused.saturating_add(1);
        }
    }
    Ok(refused)
}

/// A scene running on the f64 reference — with the reference's own f64
/// wrapping ([`umirope_reference::wrap`]) when the scene wraps.
#[derive(Clone, Debug)]
pub struct RefSim<'s> {
    scene: &'s Scene,
    reel: ReelSchedule,
    ropes: Vec<RefRope>,
    wrapping: Option<(RefScenery, Vec<RefWrapRope>)>,
    frame: u32,
}

impl<'s> RefSim<'s> {
    /// Every rope of `scene` as a reference rope, at state 0.
    #[must_use]
    pub fn new(scene: &'s Scene) -> Self {
        let wrapping = wrapping::wraps(scene).then(|| {
            let ropes: Vec<RefWrapRope> = (0..scene.ropes.len()).map(|i| ref_wrap_rope(scene, i)).collect();
            (ref_scenery(scene), ropes)
        });
        let ropes = match &wrapping {
            Some((_, w)) => w.iter().map(|w| w.rope.clone()).collect(),
            None => (0..scene.ropes.len()).map(|i| reference_rope(scene, i)).collect(),
        };
        Self { scene, reel: ReelSchedule::new(scene), ropes, wrapping, frame: 0 }
    }

    /// The state number (frames stepped so far).
    #[must_use]
    pub fn frame(&self) -> u32 {
        self.frame
    }

    /// The ropes, in scene order.
    #[must_use]
    pub fn ropes(&self) -> &[RefRope] {
        &self.ropes
    }

    /// One frame: this frame's reel cues, then every rope's step.
    pub fn step(&mut self) {
        if let Some((scenery, wraps)) = &mut self.wrapping {
            for (i, rate) in self.reel.at(self.scene, self.frame) {
                wraps[i].rope.set_reel_rate(rate);
            }
            for (w, r) in wraps.iter_mut().zip(&mut self.ropes) {
                w.step(scenery);
                r.clone_from(&w.rope);
            }
        } else {
            for (i, rate) in self.reel.at(self.scene, self.frame) {
                self.ropes[i].set_reel_rate(rate);
            }
            for rope in &mut self.ropes {
                rope.step();
            }
        }
        self.frame = self.frame.saturating_add(1);
    }

    /// Every rope's state now.
    #[must_use]
    pub fn snapshots(&self) -> Vec<Snapshot> {
        self.ropes.iter().map(ref_snapshot).collect()
    }
}

/// Runs `scene` for `frames` frames on the f64 reference: `frames + 1`
/// states, as [`run`].
#[must_use]
pub fn run_reference(scene: &Scene, frames: u32) -> Vec<Vec<Snapshot>> {
    let mut sim = RefSim::new(scene);
    let mut out = Vec::with_capacity(frames as usize + 1);
    out.push(sim.snapshots());
    for _ in 0..frames {
        sim.step();
        out.push(sim.snapshots());
    }
    out
}

/// The true Euclidean length of a snapshot's polyline A → points → B (px),
/// whatever the rope's own metric.
#[must_use]
pub fn euclidean_length(s: &Snapshot) -> f64 {
    let mut len = 0.0;
    let mut from = s.a;
    for &p in s.points.iter().chain(std::iter::once(&s.b)) {
        len += (p[0] - from[0]).hypot(p[1] - from[1]);
        from = p;
    }
    len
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
    fn a_run_has_one_state_per_frame_and_one_snapshot_per_rope() {
        let s = asset("seed_grid.ron");
        let fixed = run::<umirope::Fx>(&s, 10).unwrap();
        let reference = run_reference(&s, 10);
        assert_eq!(fixed.len(), 11);
        assert_eq!(reference.len(), 11);
        assert!(fixed.iter().chain(&reference).all(|f| f.len() == s.ropes.len()));
        assert!(fixed[10][0].a_bits.is_some());
    }

    #[test]
    fn the_core_as_f64_follows_the_reference_through_the_reel_program() {
        let s = asset("umihara.ron");
        let core = run::<F64>(&s, s.frames).unwrap();
        let reference = run_reference(&s, s.frames);
        let lengths: Vec<f64> = core.iter().map(|f| f[0].length).collect();
        // the program reels both out and in
        assert!(lengths.windows(2).any(|w| w[1] > w[0]));
        assert!(lengths.windows(2).any(|w| w[1] < w[0]));
        for (c, r) in core.iter().zip(&reference) {
            for (c, r) in c.iter().zip(r) {
                assert!((c.length - r.length).abs() < 1e-9);
                let d = (c.b[0] - r.b[0]).hypot(c.b[1] - r.b[1]);
                assert!(d < 1e-9, "{d}");
            }
        }
    }

    #[test]
    fn euclidean_length_sums_the_polyline() {
        let s = Snapshot {
            a: [0.0, 0.0],
            b: [3.0, 4.0 + 10.0],
            a_bits: None,
            b_bits: None,
            length: 0.0,
            measured: 0.0,
            length_bits: None,
            measured_bits: None,
            points: vec![[3.0, 4.0]],
        };
        assert_eq!(euclidean_length(&s), 15.0);
    }
}
