//! `play`: a play session — the keys of a player turned into the core's
//! play verbs on rope 0 of a scene, frame by frame, and recorded as the
//! scene's input track, so that the session is a replay.
//!
//! Rope 0's end B is the player and end A the lure. Each frame
//! ([`PlaySession::step`]), from the keys held or pressed:
//!
//! | keys | verb (on end B unless said) |
//! |---|---|
//! | Up / Down held | `Reel(-8)` / `Reel(+4)` px/frame when the rate changes, `Reel(0)` on letting go (scenes with `Reel`) |
//! | Left / Right held | `Pump` at [`PUMP`] px/frame², its sign chosen so that the push is leftward / rightward along the tangent |
//! | release | `Release`: the player lets go and flies on |
//! | throw | `Throw` of end A from the player at [`THROW_SPEED`] px/frame toward the pointer, or up and forward at 60° without one, plus the player's own velocity, on a line of [`LINE`] px |
//!
//! The verbs go through [`sim::apply_input`] exactly as a scene's input
//! track does, after the scene's reel program; [`PlaySession::replay`] is
//! the scene with the recorded track, and running it ([`sim::run`])
//! reproduces the session bit for bit.

use crate::backend::{SimRope, Snapshot};
use crate::error::BuildError;
use crate::scene::MAX_INPUTS;
use crate::sim;
use crate::spec::{Effect, InputSpec, ReelSchedule, Scene, SideSpec, VerbSpec};
use crate::variant;

/// The pump's strength, px/frame² (a quarter of the game's gravity).
pub const PUMP: f64 = 0.0625;
/// Reeling in, px/frame (the game's).
pub const REEL_IN: f64 = 8.0;
/// Reeling out, px/frame (the game's).
pub const REEL_OUT: f64 = 4.0;
/// The line a throw pays out, px (the game's longest line).
pub const LINE: f64 = 104.0;
/// The lure's speed off the hand, px/frame.
pub const THROW_SPEED: f64 = 10.0;

/// What the player does this frame.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Keys {
    /// Left held.
    pub left: bool,
    /// Right held.
    pub right: bool,
    /// Up held: reel in.
    pub up: bool,
    /// Down held: reel out.
    pub down: bool,
    /// Throw pressed this frame.
    pub throw: bool,
    /// Release pressed this frame.
    pub release: bool,
    /// Where the pointer is (world px), to throw toward; `None`: the fixed
    /// angle.
    pub aim: Option<[f64; 2]>,
}

/// What the status strip shows of the player's rope.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Status {
    /// The set length L, px.
    pub length: f64,
    /// measured − L, px (positive: stretched).
    pub stretch: f64,
    /// The player's speed, px/frame.
    pub speed: f64,
    /// Points the line wraps.
    pub wraps: usize,
    /// The line is limp (let go of, or a throw pulled back).
    pub limp: bool,
}

/// A scene being played: its ropes, the frame, the recorded track.
pub struct PlaySession {
    scene: Scene,
    reel_schedule: ReelSchedule,
    ropes: Vec<Box<dyn SimRope>>,
    frame: u32,
    reel: f64,
    facing: f64,
    track: Vec<InputSpec>,
}

/// A recorded track with each run of a pump held over consecutive frames
/// written as one entry (`frames: n`). The same verbs apply in the same
/// frames: a frame's verbs are recorded reel, pump, release, throw, so a
/// merged pump still comes before that frame's release or throw, and the
/// reel rate it now follows commutes with it (a pump reads positions, the
/// reel the set length).
#[must_use]
pub fn compact(track: &[InputSpec]) -> Vec<InputSpec> {
    let mut out: Vec<InputSpec> = Vec::with_capacity(track.len());
    // the index in `out` of the run each (rope, side) pump is in
    let mut runs: Vec<(usize, SideSpec, usize)> = Vec::new();
    for e in track {
        if let VerbSpec::Pump { .. } = e.verb
            && let Some(&(_, _, k)) = runs.iter().find(|(r, s, _)| *r == e.rope && *s == e.side)
            && let Some(run) = out.get_mut(k)
            && run.verb == e.verb
            && run.frame.saturating_add(run.frames) == e.frame
        {
            run.frames += 1;
            continue;
        }
        if let VerbSpec::Pump { .. } = e.verb {
            runs.retain(|(r, s, _)| !(*r == e.rope && *s == e.side));
            runs.push((e.rope, e.side, out.len()));
        }
        out.push(e.clone());
    }
    out
}

/// `x` rounded to 1/256: a value 16.16 holds exactly, printed exactly.
fn q(x: f64) -> f64 {
    (x * 256.0).round() / 256.0
}

impl PlaySession {
    /// `scene` to play, at state 0. Its own input track is set aside: the
    /// player's keys make the track.
    ///
    /// # Errors
    /// A rope the core rejects (none in a loaded scene).
    pub fn new(scene: &Scene) -> Result<Self, BuildError> {
        let scene = Scene { input: Vec::new(), ..scene.clone() };
        let ropes = variant::build_all::<umirope::Fx>(&scene)?;
        let reel = scene.ropes.first().and_then(|r| r.reel).map_or(0.0, |r| r.rate);
        Ok(Self {
            reel_schedule: ReelSchedule::new(&scene),
            scene,
            ropes,
            frame: 0,
            reel,
            facing: 1.0,
            track: Vec::new(),
        })
    }

    /// The scene played (without an input track).
    #[must_use]
    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    /// The state number (frames stepped so far).
    #[must_use]
    pub fn frame(&self) -> u32 {
        self.frame
    }

    /// The ropes.
    #[must_use]
    pub fn ropes(&self) -> &[Box<dyn SimRope>] {
        &self.ropes
    }

    /// Every rope's state now.
    #[must_use]
    pub fn snapshots(&self) -> Vec<Snapshot> {
        self.ropes.iter().map(|r| r.snapshot()).collect()
    }

    /// The track recorded so far.
    #[must_use]
    pub fn track(&self) -> &[InputSpec] {
        &self.track
    }

    /// The scene with the recorded track, compacted ([`compact`]), and
    /// `frames` the session's length (within a scene's `[1, MAX_FRAMES]`):
    /// a replay of the whole session, whatever the scene played ran for.
    #[must_use]
    pub fn replay(&self) -> Scene {
        let frames = self.frame.clamp(1, crate::scene::MAX_FRAMES);
        Scene { input: compact(&self.track), frames, ..self.scene.clone() }
    }

    /// The player's rope, for the status strip.
    #[must_use]
    pub fn status(&self) -> Option<Status> {
        let r = self.ropes.first()?;
        let s = r.snapshot();
        let v = r.velocity(umirope::Side::B);
        Some(Status {
            length: s.length,
            stretch: s.measured - s.length,
            speed: v[0].hypot(v[1]),
            wraps: s.points.len(),
            limp: r.is_limp(),
        })
    }

    /// The verbs `keys` make this frame, in the order they apply.
    fn verbs(&mut self, keys: &Keys) -> Vec<InputSpec> {
        let Some(rope) = self.ropes.first() else { return Vec::new() };
        let s = rope.snapshot();
        let at = |side, verb| InputSpec { frame: self.frame, frames: 1, rope: 0, side, verb };
        let mut out = Vec::new();
        if self.scene.effects.contains(&Effect::Reel) {
            let rate = match (keys.up, keys.down) {
                (true, false) => -REEL_IN,
                (false, true) => REEL_OUT,
                _ => 0.0,
            };
            if rate != self.reel {
                self.reel = rate;
                out.push(at(SideSpec::B, VerbSpec::Reel(rate)));
            }
        }
        let dir = f64::from(i8::from(keys.right) - i8::from(keys.left));
        if dir != 0.0 {
            self.facing = dir;
        }
        if dir != 0.0 && !rope.is_limp() {
            // the tangent of +1 is (−d.y, d.x), d = neighbour − player: its
            // x tells which sign pushes the way the key points
            let neighbour = s.points.last().copied().unwrap_or(s.a);
            let tx = -(neighbour[1] - s.b[1]);
            let input = if tx == 0.0 {
                0
            } else if (tx > 0.0) == (dir > 0.0) {
                1
            } else {
                -1
            };
            if input != 0 {
                out.push(at(SideSpec::B, VerbSpec::Pump { input, strength: PUMP }));
            }
        }
        if keys.release {
            out.push(at(SideSpec::B, VerbSpec::Release));
        }
        if keys.throw && self.scene.effects.contains(&Effect::Solve) {
            let (dx, dy) = match keys.aim {
                Some(p) if (p[0] - s.b[0]).hypot(p[1] - s.b[1]) > 1.0 => {
                    let (dx, dy) = (p[0] - s.b[0], p[1] - s.b[1]);
                    let n = dx.hypot(dy);
                    (dx / n, dy / n)
                }
                _ => (0.5 * self.facing, -(3f64.sqrt()) / 2.0),
            };
            let v = rope.velocity(umirope::Side::B);
            let vel = [q(v[0] + THROW_SPEED * dx), q(v[1] + THROW_SPEED * dy)];
            out.push(at(SideSpec::A, VerbSpec::Throw { vel, length: LINE }));
        }
        out
    }

    /// One frame: the scene's reel cues, the verbs `keys` make (recorded),
    /// then every rope's step. Once the track holds
    /// [`crate::scene::MAX_INPUTS`] entries, further keys do nothing (a
    /// replay could not hold them).
    ///
    /// # Errors
    /// A value the core rejects (none from keys).
    pub fn step(&mut self, keys: &Keys) -> Result<(), BuildError> {
        let verbs = self.verbs(keys);
        self.step_verbs(verbs)
    }

    /// One frame with these verbs (each taken as this frame's, whatever
    /// `frame` it says), recorded: how a recorded track is played back
    /// ([`PlaySession::step`] is this with the keys' verbs).
    ///
    /// # Errors
    /// A value the core rejects (none from keys or a loaded scene).
    pub fn step_verbs(&mut self, verbs: Vec<InputSpec>) -> Result<(), BuildError> {
        let mut verbs = verbs;
        verbs.truncate(MAX_INPUTS.saturating_sub(self.track.len()));
        for v in &mut verbs {
            (v.frame, v.frames) = (self.frame, 1);
            if let (0, VerbSpec::Reel(rate)) = (v.rope, v.verb) {
                self.reel = rate;
            }
        }
        sim::apply_reel_program(&self.scene, &self.reel_schedule, self.frame, &mut self.ropes)?;
        sim::apply_input(&self.scene, &verbs, &mut self.ropes)?;
        self.track.extend(verbs);
        for r in &mut self.ropes {
            r.step();
        }
        self.frame = self.frame.saturating_add(1);
        Ok(())
    }
}
