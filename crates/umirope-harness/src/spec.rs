//! Scene data types: what a scene file says, in px and per-frame units.
//!
//! These are plain serde types (f64, as a human writes them). The
//! [`crate::variant`] module turns a [`RopeSpec`] into a core rope of the
//! requested variant (quantising to 16.16 and validating), and
//! [`crate::backend::reference`] into an f64 reference rope.

use std::fmt;

use serde::{Deserialize, Serialize};
use umirope::{MetricId, RecipId, Variant};

/// A whole scene file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scene {
    /// A human title.
    #[serde(default)]
    pub title: String,
    /// Frames to run (60 per second).
    #[serde(default = "default_frames")]
    pub frames: u32,
    /// The effects this scene calls for; every other effect is off.
    pub effects: Vec<Effect>,
    /// Gravity, px/frame² (+y is down). Used only with `Effect::Gravity`.
    #[serde(default)]
    pub gravity: [f64; 2],
    /// Velocity multiplier per frame, `[0, 1]`. Used only with `Effect::Friction`.
    #[serde(default = "one")]
    pub friction: f64,
    /// Steps a frame: 1, 2, 4, 8 or 16. Used only with `Effect::Substeps`.
    #[serde(default = "one_step")]
    pub substeps: u32,
    /// Timed changes of the reel rate. Used only with `Effect::Reel`.
    #[serde(default)]
    pub reel_program: Vec<ReelCue>,
    /// The input track: per-frame play verbs (push, pump, reel, release,
    /// throw) on the ropes' ends, so that a play session is a replay.
    #[serde(default)]
    pub input: Vec<InputSpec>,
    /// Picture size and layout.
    #[serde(default)]
    pub view: View,
    /// Static shapes the ropes wrap around (px, y down). Used for wrapping
    /// with `Effect::Wrap`, and for end collision; drawn in every picture.
    #[serde(default)]
    pub scenery: Vec<ShapeSpec>,
    /// The ropes.
    pub ropes: Vec<RopeSpec>,
}

/// One piece of scenery, px (y down). Vertices are rounded to 16.16 and
/// must lie in the rope's domain `(-16384, 16384)`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum ShapeSpec {
    /// An axis-aligned box; each component of `min` strictly below `max`'s.
    Box {
        /// Top-left corner.
        min: [f64; 2],
        /// Bottom-right corner.
        max: [f64; 2],
    },
    /// A strictly convex polygon (at least 3 vertices, either order).
    Convex(Vec<[f64; 2]>),
    /// A zero-thickness wall through `points` (at least 2), closed back to
    /// the first if `closed` (a cave seen from inside).
    Polyline {
        /// The vertices in order.
        points: Vec<[f64; 2]>,
        /// Whether the last point joins the first.
        #[serde(default)]
        closed: bool,
    },
}

/// How a free end meets scenery (a rope's `collision`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum CollisionSpec {
    /// It stops at the surface and loses its velocity.
    Stop,
    /// It stops at the surface and keeps moving along it.
    Slide,
    /// It stops at the surface and locks there: the lure hooks on.
    Stick,
}

/// Which end of a rope.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum SideSpec {
    /// End A.
    A,
    /// End B.
    B,
}

/// A carried end: locked, and moved along `waypoints` (straight between
/// each pair, `frames_per_leg` frames a leg), then back the same way if
/// `and_back`. Before frame `f` (0-based) the end is put where the path is
/// at `f + 1`. Used only when the scene wraps (`Effect::Wrap` and scenery).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DriveSpec {
    /// Which end is carried.
    pub side: SideSpec,
    /// The path, px; the first point is where the end starts (it replaces
    /// the end's `pos`).
    pub waypoints: Vec<[f64; 2]>,
    /// Frames a leg, `[1, 100000]`.
    pub frames_per_leg: u32,
    /// Whether it comes back along the path.
    #[serde(default)]
    pub and_back: bool,
}

fn default_frames() -> u32 {
    600
}

fn one() -> f64 {
    1.0
}

fn one_step() -> u32 {
    1
}

/// An effect a scene can ask for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Effect {
    /// Gravity on free ends.
    Gravity,
    /// Velocity damping.
    Friction,
    /// The solve: each rope's `solve` holds its set length.
    Solve,
    /// Reeling (each rope's `reel`, driven by `reel_program`).
    Reel,
    /// Wrapping around scenery (the wrap crate).
    Wrap,
    /// Several steps a frame (`substeps`).
    Substeps,
}

/// At `frame`, set the reel rate of rope `rope` (index; `None`: all).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReelCue {
    /// The frame at which the rate changes.
    pub frame: u32,
    /// Which rope (index into `ropes`), or all.
    #[serde(default)]
    pub rope: Option<usize>,
    /// px/frame, positive pays line out.
    pub rate: f64,
}

/// One entry of the input track: for `frames` frames from `frame`
/// (0-based, applied just before each of those frames' steps, after the
/// reel program), `verb` on end `side` of rope `rope`. Entries of the
/// same frame apply in file order.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InputSpec {
    /// The first frame.
    pub frame: u32,
    /// How many frames it is held, `[1, 1000000]` (default 1).
    #[serde(default = "one_frame")]
    pub frames: u32,
    /// Which rope (index into `ropes`, default 0).
    #[serde(default)]
    pub rope: usize,
    /// Which end acts (default B: the player); for `Throw`, the end thrown.
    #[serde(default = "side_b")]
    pub side: SideSpec,
    /// What it does.
    pub verb: VerbSpec,
}

fn one_frame() -> u32 {
    1
}

fn side_b() -> SideSpec {
    SideSpec::B
}

/// A play verb ([`umirope::play`]).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum VerbSpec {
    /// An acceleration on the end for the frame, px/frame², each in
    /// `[-64, 64]`.
    Push([f64; 2]),
    /// A push along the rope's tangent at the end: `input` −1, 0 or 1
    /// (+1: counter-clockwise on screen about its neighbour), `strength`
    /// in `[0, 32]` px/frame².
    Pump {
        /// −1, 0 or 1.
        input: i8,
        /// px/frame².
        strength: f64,
    },
    /// Set the rope's reel rate, px/frame in `[-256, 256]` (+ pays out).
    Reel(f64),
    /// The rope lets go of the end: it flies on with its velocity.
    Release,
    /// Throw the end from the other one at `vel` px/frame (each in
    /// `[-256, 256]`) on a line of set length `length` px, `(0, 32767]`,
    /// with the rope's `solve`; in a scene that wraps it hooks on where it
    /// lands or is pulled back when the line runs out.
    Throw {
        /// px/frame.
        vel: [f64; 2],
        /// px.
        length: f64,
    },
}

/// The most frames the input track's entries are held, all together (a
/// long play session is a million frames: over four and a half hours).
pub const MAX_INPUT_FRAMES: u32 = 1_000_000;

/// A scene's input track expanded once into `(frame, entry index)` pairs,
/// sorted by frame (file order kept within a frame): a frame's verbs are
/// found by a binary search.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct InputSchedule {
    order: Vec<(u32, usize)>,
}

impl InputSchedule {
    /// The schedule of `scene`'s input track (at most
    /// [`MAX_INPUT_FRAMES`] entries once each is expanded to
    /// the frames it is held: a loaded scene is within that).
    #[must_use]
    pub fn new(scene: &Scene) -> Self {
        let mut order = Vec::new();
        let mut budget = MAX_INPUT_FRAMES;
        for (k, e) in scene.input.iter().enumerate() {
            let n = e.frames.min(budget);
            budget -= n;
            order.extend((0..n).map(|j| (e.frame.saturating_add(j), k)));
        }
        order.sort_by_key(|&(f, k)| (f, k));
        Self { order }
    }

    /// The entries in force before frame `frame`, in file order.
    pub fn at<'a>(&'a self, scene: &'a Scene, frame: u32) -> impl Iterator<Item = &'a InputSpec> + 'a {
        let start = self.order.partition_point(|&(f, _)| f < frame);
        let end = self.order.partition_point(|&(f, _)| f <= frame);
        self.order[start..end].iter().filter_map(move |&(_, k)| scene.input.get(k))
    }
}

/// The picture: world rectangle shown and grid layout.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct View {
    /// Width of the whole picture in px.
    pub width: u32,
    /// Height of the whole picture in px.
    pub height: u32,
    /// Cells across (ropes are laid out one per cell, row-major); 0 = all
    /// ropes drawn in one cell.
    pub columns: u32,
    /// World coordinates of a cell's top-left corner.
    pub origin: [f64; 2],
    /// World size shown by one cell.
    pub extent: [f64; 2],
}

impl Default for View {
    fn default() -> Self {
        Self { width: 640, height: 480, columns: 0, origin: [0.0, 0.0], extent: [320.0, 240.0] }
    }
}

/// One rope.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RopeSpec {
    /// A label for pictures and tables.
    #[serde(default)]
    pub name: String,
    /// End A (the front of the point deque).
    pub a: EndSpec,
    /// End B.
    pub b: EndSpec,
    /// Set length L, px.
    pub length: f64,
    /// Fixed points between the ends, A's side first (px).
    #[serde(default)]
    pub points: Vec<[f64; 2]>,
    /// How lengths are measured.
    #[serde(default)]
    pub metric: MetricKind,
    /// How the solve divides.
    #[serde(default)]
    pub recip: RecipKind,
    /// How the length is enforced (used with `Effect::Solve`).
    #[serde(default)]
    pub solve: SolveSpec,
    /// Reel limits (used with `Effect::Reel`).
    #[serde(default)]
    pub reel: Option<ReelSpec>,
    /// End collision with the scenery (used when the scene wraps): a free
    /// end stops at, or slides along, surfaces. `None`: ends pass through.
    #[serde(default)]
    pub collision: Option<CollisionSpec>,
    /// A carried end (used when the scene wraps).
    #[serde(default)]
    pub drive: Option<DriveSpec>,
}

/// One end.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EndSpec {
    /// Position, px.
    pub pos: [f64; 2],
    /// Initial velocity, px/frame.
    #[serde(default)]
    pub vel: [f64; 2],
    /// A locked end never moves.
    #[serde(default)]
    pub locked: bool,
}

/// The length metric.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum MetricKind {
    /// Exact Euclidean (integer square root).
    #[default]
    Magnitude,
    /// Euclidean by the reciprocal-square-root table sized by `recip`
    /// (a `Lut`).
    MagnitudeLut,
    /// Euclidean by the folded reciprocal-square-root table sized by
    /// `recip` (a `Folded`).
    MagnitudeFolded,
    /// `|x| + |y|`.
    Manhattan,
    /// `max(M, 7/8·M + 1/2·m)`.
    Octagonal,
}

/// The reciprocal method.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum RecipKind {
    /// A table of `entries` (16, 64 or 256) and `nr` (0, 1 or 2)
    /// Newton–Raphson steps.
    Lut {
        /// 16, 64 or 256.
        entries: u32,
        /// 0, 1 or 2.
        nr: u32,
    },
    /// A table of `entries` with one Newton–Raphson step folded into its
    /// coefficients (one multiply).
    Folded {
        /// 256.
        entries: u32,
    },
    /// The source material's table `1/n` by whole-px length (256 entries).
    IntTable,
}

impl Default for RecipKind {
    fn default() -> Self {
        Self::Lut { entries: 256, nr: 1 }
    }
}

/// The solve.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub enum SolveSpec {
    /// Remove the whole excess (the source material's rigid rope).
    #[default]
    Rigid,
    /// Remove the whole excess, pulling along the start-of-frame direction:
    /// rigid and energy-faithful.
    Arc,
    /// Remove this fraction of the excess, `(0, 1]`.
    Fraction(f64),
    /// A spring: `stiffness` `(0, 1]` per frame², `damping` `[0, 1]` per frame.
    Spring {
        /// `k`.
        stiffness: f64,
        /// `c`.
        damping: f64,
    },
}

/// Reel limits.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReelSpec {
    /// Initial rate, px/frame.
    #[serde(default)]
    pub rate: f64,
    /// Shortest set length, px.
    pub min: f64,
    /// Longest set length, px.
    pub max: f64,
}

impl MetricKind {
    /// The core's name for this metric.
    #[must_use]
    pub const fn id(self) -> MetricId {
        match self {
            Self::Magnitude => MetricId::Magnitude,
            Self::MagnitudeLut => MetricId::MagnitudeLut,
            Self::MagnitudeFolded => MetricId::MagnitudeFolded,
            Self::Manhattan => MetricId::Manhattan,
            Self::Octagonal => MetricId::Octagonal,
        }
    }

    /// The scene's name for a core metric.
    #[must_use]
    pub const fn from_id(id: MetricId) -> Self {
        match id {
            MetricId::Magnitude => Self::Magnitude,
            MetricId::MagnitudeLut => Self::MagnitudeLut,
            MetricId::MagnitudeFolded => Self::MagnitudeFolded,
            MetricId::Manhattan => Self::Manhattan,
            MetricId::Octagonal => Self::Octagonal,
        }
    }
}

impl RecipKind {
    /// The core's name for this reciprocal method, if its sizes fit one.
    #[must_use]
    pub fn id(self) -> Option<RecipId> {
        Some(match self {
            Self::Lut { entries, nr } => {
                RecipId::Lut { entries: u16::try_from(entries).ok()?, nr: u8::try_from(nr).ok()? }
            }
            Self::Folded { entries } => RecipId::Folded { entries: u16::try_from(entries).ok()? },
            Self::IntTable => RecipId::IntTable { entries: 256 },
        })
    }

    /// The scene's name for a core reciprocal method.
    #[must_use]
    pub fn from_id(id: RecipId) -> Self {
        match id {
            RecipId::Lut { entries, nr } => Self::Lut { entries: entries.into(), nr: nr.into() },
            RecipId::Folded { entries } => Self::Folded { entries: entries.into() },
            RecipId::IntTable { .. } => Self::IntTable,
        }
    }
}

/// The pairs a rope may name, as a scene writes them (for error messages).
#[must_use]
pub fn variant_choices() -> String {
    Variant::ALL
        .iter()
        .map(|v| format!("{:?} + {:?}", MetricKind::from_id(v.metric()), RecipKind::from_id(v.recip())))
        .collect::<Vec<_>>()
        .join(", ")
}

impl RopeSpec {
    /// The row of the core's variant table this rope's `metric` and `recip`
    /// name, if the table has it.
    #[must_use]
    pub fn variant(&self) -> Option<Variant> {
        Variant::find(self.metric.id(), self.recip.id()?)
    }
}

impl fmt::Display for MetricKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.id().fmt(f)
    }
}

impl fmt::Display for RecipKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.id() {
            Some(id) => id.fmt(f),
            None => write!(f, "{self:?}"),
        }
    }
}

impl fmt::Display for SolveSpec {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::Rigid => f.write_str("Rigid"),
            Self::Arc => f.write_str("Arc"),
            Self::Fraction(x) => write!(f, "Fraction({x})"),
            Self::Spring { stiffness, damping } => write!(f, "Spring(k={stiffness}, c={damping})"),
        }
    }
}

/// A scene's reel program sorted once by frame (file order kept within a
/// frame), so that a frame's cues are found by a binary search, not a scan
/// of every cue every frame.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct ReelSchedule {
    /// `(frame, cue index)`, sorted.
    order: Vec<(u32, usize)>,
    ropes: usize,
    on: bool,
}

impl ReelSchedule {
    /// The schedule of `scene`'s reel program. Empty unless the scene lists
    /// [`Effect::Reel`].
    #[must_use]
    pub fn new(scene: &Scene) -> Self {
        let mut order: Vec<(u32, usize)> = scene.reel_program.iter().enumerate().map(|(k, c)| (c.frame, k)).collect();
        order.sort_unstable();
        Self { order, ropes: scene.ropes.len(), on: scene.effects.contains(&Effect::Reel) }
    }

    /// The reel program's changes before frame `frame` (0-based: frame `f`
    /// is the step from state `f` to state `f + 1`), as `(rope index,
    /// rate)`, in file order, with a cue for all ropes expanded to each.
    /// Cues naming a rope the scene does not have are skipped (a loaded
    /// scene has none: [`crate::scene::validate`] rejects them).
    pub fn at<'a>(&'a self, scene: &'a Scene, frame: u32) -> impl Iterator<Item = (usize, f64)> + 'a {
        let start = self.order.partition_point(|&(f, _)| f < frame);
        let end = self.order.partition_point(|&(f, _)| f <= frame);
        let n = self.ropes;
        let cues = if self.on { &self.order[start..end] } else { &[][..] };
        cues.iter().filter_map(move |&(_, k)| scene.reel_program.get(k)).flat_map(move |c| {
            let ropes = match c.rope {
                Some(i) if i < n => i..i + 1,
                Some(_) => 0..0,
                None => 0..n,
            };
            ropes.map(move |i| (i, c.rate))
        })
    }
}
