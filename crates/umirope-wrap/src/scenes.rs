//! `scenes`: the wrapping scenes, built in one place for this crate's
//! tests (the harness's scene files `assets/scenes/wrap_*.ron` are ports
//! of them; the tests here need the knobs, e.g. the peg pendulum's `L`,
//! `d` and `g`).
//!
//! Each constructor returns a [`Scene`]: plain data (shapes, ends, set
//! length, effects, frame count and an optional scripted motion of one
//! end), which [`Scene::run`] plays.

use umirope::{Config, End, Error, Fx, Lut, Magnitude, Metric, NoOps, Rope, Side, Vec2, fx};

use crate::collide::EndCollision;
use crate::orient::P;
use crate::scenery::{Scenery, SceneryError, Shape};
use umirope::wrap::{Event, WrapRope};

/// A scripted end: it is locked and carried along `waypoints` (a
/// straight line between each pair, `frames_per_leg` frames a leg), then
/// back along the same path if `and_back`.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Drive {
    /// Which end is carried.
    pub side: Side,
    /// The path; the first point is where the end starts.
    pub waypoints: Vec<P>,
    /// Frames per leg (at least 1).
    pub frames_per_leg: u32,
    /// Whether it comes back along the path.
    pub and_back: bool,
}

impl Drive {
    /// Frames the drive takes.
    #[must_use]
    pub fn frames(&self) -> u32 {
        let legs = u32::try_from(self.waypoints.len().saturating_sub(1)).unwrap_or(0);
        legs * self.frames_per_leg.max(1) * if self.and_back { 2 } else { 1 }
    }

    /// Where the end is at `frame` (0 is the first waypoint); it stays at
    /// the last position after the drive is done.
    #[must_use]
    pub fn position(&self, frame: u32) -> P {
        let n = self.waypoints.len();
        let per = self.frames_per_leg.max(1);
        let legs = u32::try_from(n.saturating_sub(1)).unwrap_or(0);
        let Some(&first) = self.waypoints.first() else { return P::ZERO };
        if legs == 0 {
            return first;
        }
        let out = legs * per;
        let mut f = frame.min(self.frames());
        if f > out {
            f = 2 * out - f; // coming back
        }
        let (leg, k) = (f / per, f % per);
        let a = self.waypoints[(leg as usize).min(n - 1)];
        let Some(&b) = self.waypoints.get(leg as usize + 1) else { return a };
        // a + (b − a)·k/per, in raw 16.16 with an exact integer quotient
        let lerp = |a: Fx, b: Fx| {
            let d = i64::from(b.to_bits()) - i64::from(a.to_bits());
            Fx::from_bits(a.to_bits().saturating_add((d * i64::from(k) / i64::from(per)) as i32))
        };
        Vec2::new(lerp(a.x, b.x), lerp(a.y, b.y))
    }
}

/// A wrapping scene.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Scene {
    /// Short name (a future file name).
    pub name: &'static str,
    /// The scenery.
    pub shapes: Vec<Shape>,
    /// End A (the hook side).
    pub a: End<Fx>,
    /// End B.
    pub b: End<Fx>,
    /// Set length (px).
    pub length: Fx,
    /// The core's effects.
    pub config: Config<Fx>,
    /// End collision, if on.
    pub collision: Option<EndCollision>,
    /// How many frames to run.
    pub frames: u32,
    /// A scripted end, if any.
    pub drive: Option<Drive>,
}

/// One frame of a run, as [`Scene::run`] hands it over.
pub struct Frame<'a, const CAP: usize> {
    /// Frame number, from 1.
    pub index: u32,
    /// The rope after the frame.
    pub rope: &'a WrapRope<Magnitude, Lut<256, 1>, CAP>,
    /// The frame's events, in order.
    pub events: &'a [Event],
}

/// The exact Euclidean length of `b − a` in 16.16 (the core's metric).
#[must_use]
pub fn distance(a: P, b: P) -> Fx {
    Magnitude::length(b - a, &mut NoOps)
}

impl Scene {
    /// Builds the scenery.
    ///
    /// # Errors
    /// As [`Scenery::new`].
    pub fn scenery(&self) -> Result<Scenery, SceneryError> {
        Scenery::new(self.shapes.clone())
    }

    /// Builds the rope, with up to `CAP` wrap points.
    ///
    /// # Errors
    /// As [`Rope::new`].
    pub fn rope<const CAP: usize>(&self) -> Result<WrapRope<Magnitude, Lut<256, 1>, CAP>, Error> {
        let rope = Rope::new(self.a, self.b, self.length, self.config)?;
        Ok(WrapRope::new(rope).with_end_collision(self.collision))
    }

    /// Plays the scene for [`Scene::frames`] frames, calling `on_frame`
    /// after each one.
    ///
    /// # Errors
    /// If the scenery or the rope cannot be built.
    pub fn run<const CAP: usize>(
        &self,
        mut on_frame: impl FnMut(Frame<'_, CAP>),
    ) -> Result<(), Box<dyn std::error::Error>> {
        let scenery = self.scenery()?;
        let mut rope = self.rope::<CAP>()?;
        let mut events = Vec::new();
        for index in 1..=self.frames {
            if let Some(drive) = &self.drive {
                let p = drive.position(index);
                rope.set_end(drive.side, End::locked(p))?;
            }
            events.clear();
            rope.step(&scenery, |e| events.push(e));
            on_frame(Frame { index, rope: &rope, events: &events });
        }
        Ok(())
    }
}

fn g(y: Fx) -> Config<Fx> {
    Config::rigid().with_gravity(Vec2::new(Fx::ZERO, y))
}

/// A hook on a ceiling; the lure swings down, under a box and up around
/// two of its corners, sliding when it meets the box.
#[must_use]
pub fn hook_box_swing() -> Scene {
    let hook = Vec2::from_ints(160, 20);
    let lure = Vec2::from_ints(48, 85);
    Scene {
        name: "wrap_hook_box",
        shapes: vec![Shape::rect(0, 0, 320, 20), Shape::rect(175, 60, 205, 100)],
        a: End::locked(hook),
        b: End::free(lure),
        length: distance(hook, lure),
        config: g(fx!(0.25)),
        collision: Some(EndCollision::Slide),
        frames: 600,
        drive: None,
    }
}

/// The waypoints of one turn around the post of [`post_winding`],
/// counter-clockwise on screen, starting and ending below it.
const LAP: [(i32, i32); 5] = [(200, 260), (260, 260), (260, 140), (140, 140), (140, 260)];

/// A 20 px post; end B is carried `laps` times around it (4 laps and a
/// half: 18 wraps), then back the same way (every wrap unwound). The line
/// is slack, so only the wrapping acts.
#[must_use]
pub fn post_winding(laps: usize) -> Scene {
    let mut waypoints: Vec<P> = Vec::new();
    for _ in 0..laps {
        waypoints.extend(LAP.iter().map(|&(x, y)| Vec2::from_ints(x, y)));
    }
    // the half lap
    waypoints.extend(LAP[..3].iter().map(|&(x, y)| Vec2::from_ints(x, y)));
    waypoints.dedup();
    let drive = Drive { side: Side::B, waypoints, frames_per_leg: 30, and_back: true };
    let frames = drive.frames() + 10;
    Scene {
        name: "wrap_post_winding",
        shapes: vec![Shape::rect(190, 190, 210, 210)],
        a: End::locked(Vec2::from_ints(120, 200)),
        b: End::locked(drive.position(0)),
        length: fx!(4000),
        config: Config::rigid(),
        collision: None,
        frames,
        drive: Some(drive),
    }
}

/// A concave cave (a closed polyline, the rope inside) with a stalactite
/// and a floor spike: their tips are convex corners, the room's inner
/// corners are concave and never hold the rope.
#[must_use]
pub fn cave() -> Scene {
    let hook = Vec2::from_ints(140, 22);
    let lure = Vec2::from_ints(40, 100);
    let outline = [
        (20, 20),
        (150, 20),
        (170, 110),
        (190, 20),
        (380, 20),
        (380, 300),
        (260, 300),
        (230, 180),
        (200, 300),
        (20, 300),
    ];
    Scene {
        name: "wrap_cave",
        shapes: vec![Shape::polyline(&outline, true)],
        a: End::locked(hook),
        b: End::free(lure),
        length: distance(hook, lure),
        config: g(fx!(0.25)),
        collision: Some(EndCollision::Slide),
        frames: 900,
        drive: None,
    }
}

/// A pendulum of length `length` (px) from a hook, caught by a peg at
/// `depth` below the hook: the peg is a box whose bottom-left corner is
/// straight below the hook, so the line hangs along its left side and
/// bends at that corner when the bob swings right (a collinear pair of
/// corners: the far one holds). The bob starts at rest `dx` px to the
/// left of the vertical. No end collision: the bob swings under the peg.
#[must_use]
pub fn peg_pendulum_with(length: i32, depth: i32, dx: i32, gravity: Fx) -> Scene {
    let hook = Vec2::from_ints(1000, 100);
    let dy = isqrt(i64::from(length) * i64::from(length) - i64::from(dx) * i64::from(dx));
    let lure = Vec2::new(Fx::from_int(1000 - dx), Fx::from_int(100) + dy);
    let peg_y = 100 + depth;
    Scene {
        name: "wrap_peg_pendulum",
        shapes: vec![Shape::rect(1000, peg_y - 4, 1008, peg_y)],
        a: End::locked(hook),
        b: End::free(lure),
        length: distance(hook, lure),
        config: g(gravity),
        collision: None,
        frames: 3000,
        drive: None,
    }
}

/// [`peg_pendulum_with`] at a viewing scale: 120 px, peg at 60 px.
#[must_use]
pub fn peg_pendulum() -> Scene {
    peg_pendulum_with(120, 60, 40, fx!(0.1))
}

/// A rope draped over a small peg with both ends free: each end swings
/// around the same four corners, so the deque's front and back wrap and
/// unwrap on shared corners (and the one-point deque has both ends
/// pivoting on one corner).
#[must_use]
pub fn shared_corners() -> Scene {
    let a = Vec2::from_ints(150, 96);
    let b = Vec2::from_ints(250, 96);
    Scene {
        name: "wrap_shared_corners",
        shapes: vec![Shape::rect(196, 96, 204, 104)],
        a: End::free(a).with_velocity(Vec2::new(fx!(2), fx!(-1))),
        b: End::free(b).with_velocity(Vec2::new(fx!(-1.5), fx!(-2))),
        length: fx!(100),
        config: g(fx!(0.2)).with_friction(fx!(0.998)),
        collision: Some(EndCollision::Slide),
        frames: 900,
        drive: None,
    }
}

/// Every scene, by name.
#[must_use]
pub fn all() -> Vec<Scene> {
    vec![hook_box_swing(), post_winding(4), cave(), peg_pendulum(), shared_corners()]
}

/// `√(n)` px as 16.16, rounded down (`n` in px², up to 2⁴⁰).
fn isqrt(n: i64) -> Fx {
    // on raw Q32.32: √(n·2³²) = √n · 2¹⁶
    let x = u64::try_from(n.max(0)).unwrap_or(0) << 32;
    Fx::from_bits(i32::try_from(x.isqrt()).unwrap_or(i32::MAX))
}
