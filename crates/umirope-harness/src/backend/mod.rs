//! Simulation backends: what a running rope is to the harness
//! ([`SimRope`]), what it reads back ([`Snapshot`], [`WrapLog`]), and the
//! three kinds behind it — the plain core rope (here), the wrapping core
//! rope ([`wrapping`]) and the f64 reference ([`reference`](mod@reference)).

pub mod reference;
pub mod wrapping;

use umirope::{Config, End, Metric, Recip, Reel, Rope, Side, Solve, Vec2};

use crate::error::BuildError;
use crate::hash::Fnv;
use crate::num::SimReal;
use crate::spec::{Effect, EndSpec, Scene, SolveSpec, VerbSpec};

/// Points a harness rope can hold between its ends.
pub const CAPACITY: usize = 64;

/// A rope's state, read back as f64 (and raw 16.16 bits where it has them).
#[derive(Clone, Debug, PartialEq)]
pub struct Snapshot {
    /// End A, px.
    pub a: [f64; 2],
    /// End B, px.
    pub b: [f64; 2],
    /// End A, raw 16.16.
    pub a_bits: Option<[i32; 2]>,
    /// End B, raw 16.16.
    pub b_bits: Option<[i32; 2]>,
    /// The set length L, px.
    pub length: f64,
    /// The measured length in the rope's own metric, px.
    pub measured: f64,
    /// L, raw 16.16.
    pub length_bits: Option<i32>,
    /// The measured length, raw 16.16.
    pub measured_bits: Option<i32>,
    /// The points between the ends, px.
    pub points: Vec<[f64; 2]>,
}

/// What a wrap event did.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum WrapKind {
    /// A corner was pushed on the end's side of the deque.
    Wrapped,
    /// A wrap point was popped.
    Unwrapped,
    /// A wrap was refused (the deque is full): the rope may cross the corner.
    Refused,
    /// An end ran out of its per-frame event budget.
    Budget,
    /// A free end hit a surface and locked there (end collision `Stick`);
    /// the "corner" is where it holds.
    Hooked,
    /// A thrown end's line ran out before it hooked on, and it was pulled
    /// back to the hand; the "corner" is where it was.
    PulledBack,
}

/// One wrap event of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WrapLog {
    /// The frame it happened in (0-based: the step from state `frame` to
    /// `frame + 1`).
    pub frame: u32,
    /// Which end's segment.
    pub side: Side,
    /// What happened.
    pub kind: WrapKind,
    /// Where the corner is, px (NaN for a budget event).
    pub corner: [f64; 2],
}

/// A core rope of some variant.
pub trait SimRope {
    /// One frame.
    fn step(&mut self);
    /// Reel, spring and Verlet (a wrapping layer runs after this).
    fn advance(&mut self);
    /// The positional solve.
    fn constrain(&mut self);
    /// Sets the reel rate (px/frame).
    ///
    /// # Errors
    /// The rate is outside the 16.16 domain or the core's range.
    fn set_reel_rate(&mut self, rate: f64) -> Result<(), BuildError>;
    /// The state now.
    fn snapshot(&self) -> Snapshot;
    /// A hash of the exact state (stable across runs and builds).
    fn state_hash(&self) -> u64;
    /// Every wrap event so far, in order (empty for a rope that does not
    /// wrap: see [`wrapping`]).
    fn wrap_log(&self) -> &[WrapLog] {
        &[]
    }
    /// A play verb on end `side` ([`VerbSpec`]; a throw turns on `solve`,
    /// the rope's). `Ok(false)`: the core refused it in the state it found
    /// (a push on a locked end) and nothing changed.
    ///
    /// # Errors
    /// A value outside the number system's domain (none in a loaded scene).
    fn play(&mut self, side: Side, verb: &VerbSpec, solve: SolveSpec) -> Result<bool, BuildError>;
    /// The end's velocity now, `pos − prev` (px/frame).
    fn velocity(&self, side: Side) -> [f64; 2];
    /// `true` if the rope has no length solve (released, or a throw pulled
    /// back): its line is not drawn taut.
    fn is_limp(&self) -> bool;
}

/// The core rope's verbs for [`SimRope::play`].
fn play_rope<N: SimReal, M: Metric, R: Recip, const CAP: usize>(
    r: &mut Rope<N, M, R, CAP>,
    side: Side,
    verb: &VerbSpec,
    solve: SolveSpec,
) -> Result<bool, BuildError> {
    let done = match *verb {
        VerbSpec::Push(a) => r.push(side, vec(a, "input.verb.Push")?),
        VerbSpec::Pump { input, strength } => {
            r.pump(side, input, num(strength, || "input.verb.Pump.strength".into())?).map(|_| ())
        }
        VerbSpec::Reel(rate) => r.set_reel_rate(num(rate, || "input.verb.Reel".into())?),
        VerbSpec::Release => {
            r.release(side);
            Ok(())
        }
        VerbSpec::Throw { vel, length } => r.throw(
            side,
            vec(vel, "input.verb.Throw.vel")?,
            positive(length, "(0, 32767] px", || "input.verb.Throw.length".into())?,
            self::solve(solve, "solve")?,
        ),
    };
    Ok(done.is_ok())
}

fn num<N: SimReal>(x: f64, field: impl FnOnce() -> String) -> Result<N, BuildError> {
    N::from_f64(x)
        .ok_or_else(|| BuildError { field: field(), allowed: format!("[-32768, 32768) and finite (16.16); got {x}") })
}

/// A value that must be above 0: refused, saying why, if it is above 0 but
/// rounds to 0 in 16.16 (where the core would see 0 and call it out of
/// range).
fn positive<N: SimReal>(x: f64, allowed: &str, field: impl FnOnce() -> String) -> Result<N, BuildError> {
    if x > 0.0 && crate::num::fx_from_f64(x) == Some(umirope::Fx::ZERO) {
        return Err(BuildError {
            field: field(),
            allowed: format!("{allowed}; {x} rounds to 0 in 16.16 (its step is 2⁻¹⁶ ≈ 0.0000153)"),
        });
    }
    num(x, field)
}

fn vec<N: SimReal>(v: [f64; 2], field: &str) -> Result<Vec2<N>, BuildError> {
    Ok(Vec2::new(num(v[0], || format!("{field}[0]"))?, num(v[1], || format!("{field}[1]"))?))
}

fn end<N: SimReal>(e: &EndSpec, field: &str) -> Result<End<N>, BuildError> {
    let pos = vec(e.pos, &format!("{field}.pos"))?;
    let vel = vec(e.vel, &format!("{field}.vel"))?;
    let end = if e.locked { End::locked(pos) } else { End::free(pos).with_velocity(vel) };
    Ok(end)
}

/// The core's [`Solve`] for a scene's, its values in `N`; `field` names
/// the scene's solve (`ropes[0].solve`).
///
/// # Errors
/// A value outside `N`'s domain, naming it.
pub fn solve<N: SimReal>(s: SolveSpec, field: &str) -> Result<Solve<N>, BuildError> {
    Ok(match s {
        SolveSpec::Rigid => Solve::Rigid,
        SolveSpec::Arc => Solve::Arc,
        SolveSpec::Fraction(f) => Solve::Fraction(positive(f, "(0, 1]", || format!("{field}.Fraction"))?),
        SolveSpec::Spring { stiffness, damping } => Solve::Spring {
            stiffness: positive(stiffness, "(0, 1]", || format!("{field}.stiffness"))?,
            damping: num(damping, || format!("{field}.damping"))?,
        },
    })
}

/// The core [`Config`] for a rope of a scene: only the effects the scene
/// lists are turned on.
///
/// # Errors
/// A value outside the 16.16 domain, naming its field.
pub fn config<N: SimReal>(scene: &Scene, i: usize) -> Result<Config<N>, BuildError> {
    let spec = &scene.ropes[i];
    let on = |e| scene.effects.contains(&e);
    let p = format!("ropes[{i}]");
    let mut c = Config::default();
    if on(Effect::Gravity) {
        c.gravity = Some(vec(scene.gravity, "gravity")?);
    }
    if on(Effect::Friction) {
        c.friction = Some(num(scene.friction, || "friction".into())?);
    }
    if on(Effect::Solve) {
        c.solve = Some(solve(spec.solve, &format!("{p}.solve"))?);
    }
    if on(Effect::Substeps) {
        c.substeps_log2 = match scene.substeps {
            1 => None,
            2 => Some(1),
            4 => Some(2),
            8 => Some(3),
            16 => Some(4),
            _ => return Err(BuildError { field: "substeps".into(), allowed: "1, 2, 4, 8 or 16".into() }),
        };
    }
    if on(Effect::Reel) {
        let r = spec.reel.unwrap_or(crate::spec::ReelSpec { rate: 0.0, min: 1.0, max: 32767.0 });
        c.reel = Some(Reel {
            rate: num(r.rate, || format!("{p}.reel.rate"))?,
            min: positive(r.min, "(0, max]", || format!("{p}.reel.min"))?,
            max: num(r.max, || format!("{p}.reel.max"))?,
        });
    }
    Ok(c)
}

/// Rope `i` of `scene` as a concrete core rope of the given types (the
/// scene's own metric and reciprocal choice are ignored): what the benches
/// time, with no dynamic dispatch in the way.
///
/// # Errors
/// A [`BuildError`] naming the first field that is out of range.
pub fn build_rope<N: SimReal, M: Metric, R: Recip>(
    scene: &Scene,
    i: usize,
) -> Result<Rope<N, M, R, CAPACITY>, BuildError> {
    let spec = &scene.ropes[i];
    let p = format!("ropes[{i}]");
    let a = end::<N>(&spec.a, &format!("{p}.a"))?;
    let b = end::<N>(&spec.b, &format!("{p}.b"))?;
    let length = positive(spec.length, "(0, 32767] px", || format!("{p}.length"))?;
    let cfg = config::<N>(scene, i)?;
    let mut rope = Rope::<N, M, R, CAPACITY>::new(a, b, length, cfg).map_err(|e| BuildError::core(&p, e))?;
    if spec.points.len() > CAPACITY {
        return Err(BuildError { field: format!("{p}.points"), allowed: format!("at most {CAPACITY} points") });
    }
    for (k, q) in spec.points.iter().enumerate() {
        let q = vec::<N>(*q, &format!("{p}.points[{k}]"))?;
        rope.push_back(q).map_err(|e| BuildError::core(&format!("{p}.points[{k}]"), e))?;
    }
    Ok(rope)
}

fn pair<N: SimReal>(v: Vec2<N>) -> [f64; 2] {
    [v.x.to_f64(), v.y.to_f64()]
}

fn pair_bits<N: SimReal>(v: Vec2<N>) -> Option<[i32; 2]> {
    Some([v.x.bits()?, v.y.bits()?])
}

impl<N: SimReal, M: Metric, R: Recip> SimRope for Rope<N, M, R, CAPACITY> {
    fn step(&mut self) {
        Rope::step(self);
    }
    fn advance(&mut self) {
        Rope::advance(self);
    }
    fn constrain(&mut self) {
        Rope::constrain(self);
    }
    fn set_reel_rate(&mut self, rate: f64) -> Result<(), BuildError> {
        let r = num::<N>(rate, || "reel_program.rate".into())?;
        Rope::set_reel_rate(self, r).map_err(|e| BuildError::core("reel_program", e))
    }
    fn snapshot(&self) -> Snapshot {
        let a = self.end(Side::A).pos;
        let b = self.end(Side::B).pos;
        let measured = self.measured_length();
        Snapshot {
            a: pair(a),
            b: pair(b),
            a_bits: pair_bits(a),
            b_bits: pair_bits(b),
            length: self.length().to_f64(),
            measured: measured.to_f64(),
            length_bits: self.length().bits(),
            measured_bits: measured.bits(),
            points: self.points().iter().map(pair).collect(),
        }
    }
    fn play(&mut self, side: Side, verb: &VerbSpec, solve: SolveSpec) -> Result<bool, BuildError> {
        play_rope(self, side, verb, solve)
    }
    fn velocity(&self, side: Side) -> [f64; 2] {
        pair(self.end(side).velocity())
    }
    fn is_limp(&self) -> bool {
        Rope::is_limp(self)
    }
    fn state_hash(&self) -> u64 {
        // FNV-1a over the exact state as read back: stable across runs,
        // builds and platforms (std's SipHash keys are not promised stable)
        let s = self.snapshot();
        let mut h = Fnv::new();
        let mut eat = |x: u64| h.eat_u64(x);
        for v in [s.a[0], s.a[1], s.b[0], s.b[1], s.length, s.measured] {
            eat(v.to_bits());
        }
        for p in &s.points {
            eat(p[0].to_bits());
            eat(p[1].to_bits());
        }
        eat(u64::from(self.end(Side::A).locked) | u64::from(self.end(Side::B).locked) << 1);
        h.0
    }
}
