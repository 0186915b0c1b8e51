//! Variants: a scene's [`RopeSpec`](crate::spec::RopeSpec) turned into a core rope of the number
//! system, metric and reciprocal method it asks for, behind one trait.
//!
//! Every combination is a distinct monomorphised `Rope<N, M, R, 64>`; the
//! harness holds them as `Box<dyn SimRope>` so a scene can pick at run time.

use std::any::TypeId;
use std::fmt;
use std::sync::Arc;

use umirope::{
    Config, End, Error, IntTable, Lut, Magnitude, MagnitudeLut, Manhattan, Metric, Octagonal, Recip, Reel, Rope, Side,
    Solve, Vec2,
};

use umirope::Fx;
use umirope_wrap::Scenery;

use crate::num::SimReal;
use crate::spec::{Effect, EndSpec, MetricKind, RecipKind, Scene, SolveSpec};
use crate::wrapping::{self, WrapLog, WrapSim};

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
    /// wrap: see [`crate::wrapping`]).
    fn wrap_log(&self) -> &[WrapLog] {
        &[]
    }
}

/// Why a scene value could not become a rope.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BuildError {
    /// The field, as a path into the scene (`ropes[1].a.pos[0]`).
    pub field: String,
    /// The allowed range or shape.
    pub allowed: String,
}

impl fmt::Display for BuildError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} is out of range: allowed {}", self.field, self.allowed)
    }
}

impl std::error::Error for BuildError {}

impl BuildError {
    fn core(prefix: &str, e: Error) -> Self {
        match e {
            Error::OutOfRange { field, allowed } => {
                Self { field: format!("{prefix}.{field}"), allowed: allowed.to_string() }
            }
            Error::Full { capacity } => {
                Self { field: format!("{prefix}.points"), allowed: format!("at most {capacity} points") }
            }
            other => Self { field: prefix.to_string(), allowed: other.to_string() },
        }
    }
}

fn num<N: SimReal>(x: f64, field: impl FnOnce() -> String) -> Result<N, BuildError> {
    N::from_f64(x)
        .ok_or_else(|| BuildError { field: field(), allowed: format!("[-32768, 32768) and finite (16.16); got {x}") })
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
    if on(Effect::Constraint) {
        c.solve = Some(match spec.solve {
            SolveSpec::Rigid => Solve::Rigid,
            SolveSpec::Arc => Solve::Arc,
            SolveSpec::Fraction(f) => Solve::Fraction(num(f, || format!("{p}.solve.Fraction"))?),
            SolveSpec::Spring { stiffness, damping } => Solve::Spring {
                stiffness: num(stiffness, || format!("{p}.solve.stiffness"))?,
                damping: num(damping, || format!("{p}.solve.damping"))?,
            },
        });
    }
    if on(Effect::Substeps) && scene.substeps > 1 {
        c.substeps_log2 = match scene.substeps {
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
            min: num(r.min, || format!("{p}.reel.min"))?,
            max: num(r.max, || format!("{p}.reel.max"))?,
        });
    }
    Ok(c)
}

fn build_typed<N: SimReal, M: Metric, R: Recip>(
    scene: &Scene,
    i: usize,
    scenery: Option<&Arc<Scenery>>,
) -> Result<Box<dyn SimRope>, BuildError> {
    // wrapping decides on exact 16.16 coordinates: only the 16.16 rope wraps
    if let Some(scenery) = scenery
        && TypeId::of::<N>() == TypeId::of::<Fx>()
    {
        let rope = build_rope::<Fx, M, R>(scene, i)?;
        return Ok(Box::new(WrapSim::new(scene, i, rope, Arc::clone(scenery))?));
    }
    Ok(Box::new(build_rope::<N, M, R>(scene, i)?))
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
    let length = num(spec.length, || format!("{p}.length"))?;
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

macro_rules! lut_rope {
    ($t:literal, $nr:literal, $n:ty, $i:expr, $metric:expr, $scene:expr, $w:expr) => {
        match $metric {
            MetricKind::Magnitude => build_typed::<$n, Magnitude, Lut<$t, $nr>>($scene, $i, $w),
            MetricKind::MagnitudeLut => build_typed::<$n, MagnitudeLut<$t, $nr>, Lut<$t, $nr>>($scene, $i, $w),
            MetricKind::Manhattan => build_typed::<$n, Manhattan, Lut<$t, $nr>>($scene, $i, $w),
            MetricKind::Octagonal => build_typed::<$n, Octagonal, Lut<$t, $nr>>($scene, $i, $w),
        }
    };
}

/// Rope `i` of `scene` as a core rope in number system `N`.
///
/// # Errors
/// A [`BuildError`] naming the first field that is out of range.
pub fn build<N: SimReal>(scene: &Scene, i: usize) -> Result<Box<dyn SimRope>, BuildError> {
    let scenery = if wrapping::wraps(scene) { Some(Arc::new(wrapping::scenery(scene)?)) } else { None };
    build_with::<N>(scene, i, scenery.as_ref())
}

/// As [`build`], with the scene's scenery already built (`Some` if the
/// scene wraps: [`wrapping::wraps`]), so that several ropes share it.
///
/// # Errors
/// A [`BuildError`] naming the first field that is out of range.
pub fn build_with<N: SimReal>(
    scene: &Scene,
    i: usize,
    scenery: Option<&Arc<Scenery>>,
) -> Result<Box<dyn SimRope>, BuildError> {
    let w = scenery;
    let spec = &scene.ropes[i];
    match spec.recip {
        RecipKind::IntTable => match spec.metric {
            MetricKind::Magnitude => build_typed::<N, Magnitude, IntTable<256>>(scene, i, w),
            // the int table has no square-root counterpart: the rsqrt metric
            // uses the 256-entry table with no Newton–Raphson step
            MetricKind::MagnitudeLut => build_typed::<N, MagnitudeLut<256, 0>, IntTable<256>>(scene, i, w),
            MetricKind::Manhattan => build_typed::<N, Manhattan, IntTable<256>>(scene, i, w),
            MetricKind::Octagonal => build_typed::<N, Octagonal, IntTable<256>>(scene, i, w),
        },
        RecipKind::Lut { entries, nr } => match (entries, nr) {
            (16, 0) => lut_rope!(16, 0, N, i, spec.metric, scene, w),
            (16, 1) => lut_rope!(16, 1, N, i, spec.metric, scene, w),
            (16, 2) => lut_rope!(16, 2, N, i, spec.metric, scene, w),
            (64, 0) => lut_rope!(64, 0, N, i, spec.metric, scene, w),
            (64, 1) => lut_rope!(64, 1, N, i, spec.metric, scene, w),
            (64, 2) => lut_rope!(64, 2, N, i, spec.metric, scene, w),
            (256, 0) => lut_rope!(256, 0, N, i, spec.metric, scene, w),
            (256, 1) => lut_rope!(256, 1, N, i, spec.metric, scene, w),
            (256, 2) => lut_rope!(256, 2, N, i, spec.metric, scene, w),
            _ => Err(BuildError {
                field: format!("ropes[{i}].recip"),
                allowed: "Lut(entries: 16 | 64 | 256, nr: 0 | 1 | 2) or IntTable".into(),
            }),
        },
    }
}

/// Every rope of `scene` in number system `N`.
///
/// # Errors
/// The first rope that fails to build.
pub fn build_all<N: SimReal>(scene: &Scene) -> Result<Vec<Box<dyn SimRope>>, BuildError> {
    // the scenery is built once per scene and shared by its ropes
    let scenery = if wrapping::wraps(scene) { Some(Arc::new(wrapping::scenery(scene)?)) } else { None };
    (0..scene.ropes.len()).map(|i| build_with::<N>(scene, i, scenery.as_ref())).collect()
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
    fn state_hash(&self) -> u64 {
        // FNV-1a over the exact state as read back: stable across runs,
        // builds and platforms (std's SipHash keys are not promised stable)
        let s = self.snapshot();
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        let mut eat = |x: u64| {
            for byte in x.to_le_bytes() {
                h ^= u64::from(byte);
                h = h.wrapping_mul(0x0100_0000_01b3);
            }
        };
        for v in [s.a[0], s.a[1], s.b[0], s.b[1], s.length, s.measured] {
            eat(v.to_bits());
        }
        for p in &s.points {
            eat(p[0].to_bits());
            eat(p[1].to_bits());
        }
        eat(u64::from(self.end(Side::A).locked) | u64::from(self.end(Side::B).locked) << 1);
        h
    }
}
