//! `wrapping`: scenes that wrap — the scene's scenery as a wrap-crate
//! [`Scenery`], and a 16.16 core rope run through [`WrapRope`] behind the
//! harness's [`SimRope`] trait.
//!
//! A scene wraps when it lists [`Effect::Wrap`] *and* has scenery
//! ([`wraps`]); only then, and only for the 16.16 number system (the wrap
//! crate decides with exact integer tests on 16.16 coordinates), does
//! [`variant::build_all`](crate::variant::build_all) hand out a
//! [`WrapSim`] instead of the plain core rope. Every other scene runs the
//! core rope exactly as before: wrapping costs a scene nothing unless it
//! asks. The scenery is built once per scene and shared by its ropes
//! through an [`Arc`].
//!
//! The f64 reference of a wrapping scene ([`crate::sim::RefSim`]) wraps
//! by its own f64 rule ([`umirope_reference::wrap`]), so `umirope compare`
//! holds like against like.
//!
//! A rope's `collision` turns on the wrap crate's end collision; its
//! `drive` carries an end along a path ([`Drive`]): before frame `f`
//! (0-based) the end is put, locked, where the path is at `f + 1`.

use std::sync::Arc;

use umirope::{End, Fx, Metric, Recip, Rope, Side, Vec2};
use umirope_wrap::{EndCollision, Event, Scenery, SceneryError, Shape, WrapRope};

use crate::num::SimReal;

use super::{CAPACITY, SimRope, Snapshot, WrapKind, WrapLog};
use crate::drive::Drive;
use crate::error::BuildError;
use crate::spec::{CollisionSpec, Effect, Scene, ShapeSpec, SideSpec, SolveSpec, VerbSpec};

/// `true` if `scene` wraps: it lists [`Effect::Wrap`] and has scenery.
#[must_use]
pub fn wraps(scene: &Scene) -> bool {
    scene.effects.contains(&Effect::Wrap) && !scene.scenery.is_empty()
}

const DOMAIN: &str = "|x|, |y| ≤ 16384 − 2⁻¹⁶ px (16383.9999847: the rope's domain), finite";

fn point(v: [f64; 2], field: &str) -> Result<Vec2<Fx>, BuildError> {
    let c = |x: f64, k: usize| {
        Fx::from_f64(x)
            .filter(|f| f.abs() <= umirope::rope::POS_LIMIT)
            .ok_or_else(|| BuildError { field: format!("{field}[{k}]"), allowed: DOMAIN.into() })
    };
    Ok(Vec2::new(c(v[0], 0)?, c(v[1], 1)?))
}

fn points(v: &[[f64; 2]], field: &str) -> Result<Vec<Vec2<Fx>>, BuildError> {
    v.iter().enumerate().map(|(k, &p)| point(p, &format!("{field}[{k}]"))).collect()
}

/// The scene's shapes in 16.16, each vertex rounded to nearest.
///
/// # Errors
/// A vertex outside the domain, naming it (`scenery[2].Box.min[0]`).
pub fn shapes(scene: &Scene) -> Result<Vec<Shape>, BuildError> {
    scene
        .scenery
        .iter()
        .enumerate()
        .map(|(k, s)| {
            let f = format!("scenery[{k}]");
            Ok(match s {
                ShapeSpec::Box { min, max } => Shape::Box {
                    min: point(*min, &format!("{f}.Box.min"))?,
                    max: point(*max, &format!("{f}.Box.max"))?,
                },
                ShapeSpec::Convex(p) => Shape::Convex(points(p, &format!("{f}.Convex"))?),
                ShapeSpec::Polyline { points: p, closed } => {
                    Shape::Polyline { points: points(p, &format!("{f}.Polyline.points"))?, closed: *closed }
                }
            })
        })
        .collect()
}

/// The scene's [`Scenery`] (shapes, corners, BVHs), validated.
///
/// # Errors
/// A vertex out of range, or a degenerate shape (a box whose `min` is not
/// below its `max`, a polygon that is not strictly convex, a polyline with
/// too few points or a zero-length segment), naming the shape.
pub fn scenery(scene: &Scene) -> Result<Scenery, BuildError> {
    Scenery::new(shapes(scene)?).map_err(|e| match e {
        SceneryError::Degenerate { shape, reason } => BuildError {
            field: format!("scenery[{shape}]"),
            allowed: format!(
                "a box with min < max, a strictly convex polygon of 3 or more vertices, or a polyline of 2 or more \
                 distinct consecutive points; here: {reason}"
            ),
        },
        SceneryError::OutOfRange { shape } => BuildError { field: format!("scenery[{shape}]"), allowed: DOMAIN.into() },
        other => BuildError { field: "scenery".into(), allowed: other.to_string() },
    })
}

/// Checks that no rope of a wrapping scene starts through a solid: each
/// segment of A → points → B (as written, rounded to 16.16) must not meet
/// the open inside of a box or polygon — wrapping keeps a rope out of the
/// scenery, it cannot take one out that starts inside.
///
/// # Errors
/// The first rope that crosses a solid, naming the rope, its segment and
/// the shape.
pub fn validate_start(scene: &Scene, scenery: &Scenery) -> Result<(), BuildError> {
    if !wraps(scene) {
        return Ok(());
    }
    let solids: Vec<(usize, Vec<Vec2<Fx>>)> = shapes(scene)?
        .into_iter()
        .enumerate()
        .filter_map(|(k, s)| match s {
            Shape::Box { min, max } => Some((k, vec![min, Vec2::new(max.x, min.y), max, Vec2::new(min.x, max.y)])),
            Shape::Convex(p) => Some((k, p)),
            Shape::Polyline { .. } => None,
        })
        .collect();
    for (i, r) in scene.ropes.iter().enumerate() {
        let mut path = vec![point(r.a.pos, &format!("ropes[{i}].a.pos"))?];
        path.extend(points(&r.points, &format!("ropes[{i}].points"))?);
        path.push(point(r.b.pos, &format!("ropes[{i}].b.pos"))?);
        if let Some(d) = &r.drive
            && let Some(&w) = d.waypoints.first()
        {
            // a carried end starts at its first waypoint
            let at = point(w, &format!("ropes[{i}].drive.waypoints[0]"))?;
            let k = if d.side == SideSpec::A { 0 } else { path.len() - 1 };
            path[k] = at;
        }
        for (s, seg) in path.windows(2).enumerate() {
            if !scenery.meets_solid(seg[0], seg[1]) {
                continue;
            }
            let shape = solids
                .iter()
                .find(|(_, pts)| umirope::wrap::shape::Convex::new(pts).meets_segment(seg[0], seg[1]))
                .map_or_else(|| "a solid".to_string(), |(k, _)| format!("scenery[{k}]"));
            return Err(BuildError {
                field: format!("ropes[{i}]"),
                allowed: format!(
                    "a rope that starts outside the scenery; its segment {s} (of A → points → B) crosses {shape}"
                ),
            });
        }
    }
    Ok(())
}

/// The most frames a leg of a drive may take.
pub const MAX_FRAMES_PER_LEG: u32 = 100_000;

/// Checks every rope's `drive`: at least one waypoint, each in the domain,
/// and `frames_per_leg` in `[1, MAX_FRAMES_PER_LEG]`.
///
/// # Errors
/// The first bad value, naming it.
pub fn validate_drives(scene: &Scene) -> Result<(), BuildError> {
    for (i, r) in scene.ropes.iter().enumerate() {
        if r.drive.is_some() {
            drive(scene, i)?;
        }
    }
    Ok(())
}

/// Rope `i`'s drive in 16.16, if it has one.
///
/// # Errors
/// As [`validate_drives`].
pub fn drive(scene: &Scene, i: usize) -> Result<Option<Drive>, BuildError> {
    let Some(d) = scene.ropes.get(i).and_then(|r| r.drive.as_ref()) else { return Ok(None) };
    let f = format!("ropes[{i}].drive");
    if d.waypoints.is_empty() {
        return Err(BuildError { field: format!("{f}.waypoints"), allowed: "at least one point".into() });
    }
    if !(1..=MAX_FRAMES_PER_LEG).contains(&d.frames_per_leg) {
        return Err(BuildError { field: format!("{f}.frames_per_leg"), allowed: format!("[1, {MAX_FRAMES_PER_LEG}]") });
    }
    Ok(Some(Drive {
        side: side(d.side),
        waypoints: points(&d.waypoints, &format!("{f}.waypoints"))?,
        frames_per_leg: d.frames_per_leg,
        and_back: d.and_back,
    }))
}

/// The core's side for a scene's.
#[must_use]
pub fn side(s: SideSpec) -> Side {
    match s {
        SideSpec::A => Side::A,
        SideSpec::B => Side::B,
    }
}

/// The wrap crate's end collision for a scene's.
#[must_use]
pub fn collision(c: CollisionSpec) -> EndCollision {
    match c {
        CollisionSpec::Stop => EndCollision::Stop,
        CollisionSpec::Slide => EndCollision::Slide,
        CollisionSpec::Stick => EndCollision::Stick,
    }
}

/// A 16.16 core rope of metric `M` and reciprocal `R`, wrapping around the
/// scene's scenery: what the harness runs for a rope of a scene that wraps.
#[derive(Clone, Debug)]
pub struct WrapSim<M: Metric, R: Recip> {
    rope: WrapRope<M, R, CAPACITY>,
    scenery: Arc<Scenery>,
    drive: Option<Drive>,
    frame: u32,
    log: Vec<WrapLog>,
}

impl<M: Metric, R: Recip> WrapSim<M, R> {
    /// Rope `i` of `scene`, already built as a core rope, wrapped. A carried
    /// end is put, locked, at its path's first point before anything runs.
    ///
    /// # Errors
    /// A bad drive (as [`validate_drives`]) or a waypoint the core rejects.
    pub fn new(
        scene: &Scene,
        i: usize,
        mut rope: Rope<Fx, M, R, CAPACITY>,
        scenery: Arc<Scenery>,
    ) -> Result<Self, BuildError> {
        let drive = drive(scene, i)?;
        if let Some(d) = &drive {
            rope.set_end(d.side, End::locked(d.position(0)))
                .map_err(|e| BuildError { field: format!("ropes[{i}].drive.waypoints[0]"), allowed: e.to_string() })?;
        }
        let collision = scene.ropes.get(i).and_then(|r| r.collision).map(collision);
        // the wrap sweep runs once a frame: substeps and wrapping are refused
        let rope = WrapRope::try_new(rope)
            .map_err(|e| BuildError {
                field: "substeps".into(),
                allowed: format!("1 in a scene that wraps (Effect::Wrap with scenery); the core says: {e}"),
            })?
            .with_end_collision(collision);
        Ok(Self { rope, scenery, drive, frame: 0, log: Vec::new() })
    }

    /// The wrapping rope.
    #[must_use]
    pub fn wrap_rope(&self) -> &WrapRope<M, R, CAPACITY> {
        &self.rope
    }

    /// The wrapping rope, to change (an end put under a pointer, a solve
    /// switched): its wrap state stays in lock-step with its points.
    pub fn wrap_rope_mut(&mut self) -> &mut WrapRope<M, R, CAPACITY> {
        &mut self.rope
    }

    fn carry(&mut self) {
        if let Some(d) = &self.drive {
            let p = d.position(self.frame.saturating_add(1));
            // a validated waypoint path stays in the domain
            let _ = self.rope.set_end(d.side, End::locked(p));
        }
    }

    fn record(scenery: &Scenery, log: &mut Vec<WrapLog>, frame: u32, e: Event) {
        let at = |c| scenery.corner(c).map_or([f64::NAN; 2], |c| [c.pos.x.to_f64(), c.pos.y.to_f64()]);
        let (side, kind, corner) = match e {
            Event::Wrapped { side, corner, .. } => (side, WrapKind::Wrapped, at(corner)),
            Event::Unwrapped { side, corner } => (side, WrapKind::Unwrapped, at(corner)),
            Event::Refused { side, corner, .. } => (side, WrapKind::Refused, at(corner)),
            Event::Budget { side } => (side, WrapKind::Budget, [f64::NAN; 2]),
            Event::Hooked { side, at } => (side, WrapKind::Hooked, [at.x.to_f64(), at.y.to_f64()]),
            Event::PulledBack { side, at } => (side, WrapKind::PulledBack, [at.x.to_f64(), at.y.to_f64()]),
            _ => return,
        };
        log.push(WrapLog { frame, side, kind, corner });
    }
}

impl<M: Metric, R: Recip> SimRope for WrapSim<M, R> {
    fn step(&mut self) {
        self.advance();
        self.constrain();
    }
    /// The carried end's move, then the core's reel, spring and Verlet.
    fn advance(&mut self) {
        self.carry();
        self.rope.advance();
    }
    /// End collision and wrapping, then the solve and its sweep. End
    /// collision is the core's exact rule for every mode (the parry
    /// scenery's only one), so a scene runs bit for bit as it does on the
    /// core's array scenery, on any CPU.
    fn constrain(&mut self) {
        let (scenery, log, frame) = (&*self.scenery, &mut self.log, self.frame);
        let mut on = |e| Self::record(scenery, log, frame, e);
        self.rope.wrap(scenery, &mut on);
        self.rope.constrain(scenery, &mut on);
        self.frame = self.frame.saturating_add(1);
    }
    fn set_reel_rate(&mut self, rate: f64) -> Result<(), BuildError> {
        SimRope::set_reel_rate(self.rope.rope_mut(), rate)
    }
    fn snapshot(&self) -> Snapshot {
        SimRope::snapshot(self.rope.rope())
    }
    fn state_hash(&self) -> u64 {
        SimRope::state_hash(self.rope.rope())
    }
    fn wrap_log(&self) -> &[WrapLog] {
        &self.log
    }
    /// The wrap layer's verbs: a release stows the line at the released
    /// end, a throw hooks on or is pulled back ([`umirope::wrap::play`]).
    fn play(&mut self, side: Side, verb: &VerbSpec, solve: SolveSpec) -> Result<bool, BuildError> {
        let done = match *verb {
            VerbSpec::Release => {
                self.rope.release(side);
                Ok(())
            }
            VerbSpec::Throw { vel, length } => {
                let v = point(vel, "input.verb.Throw.vel")?;
                let l = Fx::from_f64(length).ok_or_else(|| BuildError {
                    field: "input.verb.Throw.length".into(),
                    allowed: "(0, 32767] px".into(),
                })?;
                self.rope.throw(side, v, l, super::solve::<Fx>(solve, "solve")?)
            }
            VerbSpec::Push(_) | VerbSpec::Pump { .. } | VerbSpec::Reel(_) => {
                return SimRope::play(self.rope.rope_mut(), side, verb, solve);
            }
        };
        Ok(done.is_ok())
    }
    fn velocity(&self, side: Side) -> [f64; 2] {
        SimRope::velocity(self.rope.rope(), side)
    }
    fn is_limp(&self) -> bool {
        self.rope.rope().is_limp()
    }
}
