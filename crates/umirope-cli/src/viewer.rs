//! The viewer: `umirope view [SCENE]`, a desktop window that steps a scene
//! at a fixed 60 Hz and draws it with [`render::draw`] — the same renderer
//! as the `--png`/`--gif` pictures of `umirope run`.
//!
//! | input | effect |
//! |---|---|
//! | ESC | quit |
//! | TAB | reset the scene as written (every toggle below undone) |
//! | SPACE | pause / run |
//! | `.` | one frame, while paused |
//! | B | rigid ⇄ bouncy (solve fraction 0.2) |
//! | S | spring (k 0.125, c 0.25; the scene's own if it has them) ⇄ rigid |
//! | M | every rope to the next row of the core's variant table ([`umirope::Variant::ALL`]), round to the first |
//! | Up / Down (held) | reel in / out at 2 px/frame |
//! | left mouse (held) | drag the free end nearest the pointer; release to throw it |
//!
//! With no scene it shows the built-in `seed_grid.ron` (embedded from
//! `assets/scenes/`, see [`crate::builtin`]): the source
//! material's four ropes in a 2×2 grid, each cell labelled with its variant,
//! its ends and its solve. A status strip under the cells shows the frame,
//! whether it runs, the points in each rope's deque, the reel rate and the
//! operations the core counted in the last frame (the ropes run as
//! [`Counted`]`<Fx>`, so the count is of the real code, not an estimate).
//!
//! A dragged rope steps once a frame (no substeps) with its end put under
//! the pointer between Verlet and the solve. Each rope runs as the variant
//! its scene names (its `metric` and `recip`), as `umirope run` runs it.
//!
//! Everything but the window is [`Viewer`], which is tested headless by its
//! pixels; [`main`] is the thin minifb loop around it. minifb loads X11 at
//! run time, so building needs no system library; running needs a display
//! (`DISPLAY`, e.g. Xvfb: see `scripts/viewer-screenshot.sh`).

use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

use umirope::{Config, End, Fx, Metric, Recip, Reel, Rope, Side, Solve, Variant, fx, with_variant};

use std::sync::Arc;

use umirope_harness::backend::wrapping::{self, WrapSim};
use umirope_harness::backend::{self, CAPACITY, SimRope, Snapshot, WrapKind, WrapLog};
use umirope_harness::error::BuildError;
use umirope_harness::num::{self, Counted, OpCounts};
use umirope_harness::spec::{ReelSchedule, Scene, SolveSpec};
use umirope_wrap::Scenery;

use crate::render::{self, Canvas, Rect, TextBox, theme};
use crate::window::{STEP, StripGroup, strip_height, strip_layout, strip_rows, widest};

/// Manual reel rate, px/frame.
pub const REEL_RATE: f64 = 2.0;
/// The "bouncy" solve fraction (the source material's).
pub const BOUNCY: Fx = fx!(0.2);
/// Spring constants when the scene gives none (`umihara.ron`'s).
pub const SPRING: (Fx, Fx) = (fx!(0.125), fx!(0.25));
/// How close (px on screen) the pointer must be to grab a free end.
pub const GRAB_PX: f64 = 16.0;
fn words(ws: &[&str]) -> Vec<String> {
    ws.iter().map(|w| (*w).to_string()).collect()
}

type N = Counted<Fx>;

/// What the viewer asks of a rope of any row of the variant table, counted.
trait ViewOps: std::fmt::Debug {
    fn variant(&self) -> Variant;
    fn snapshot(&self) -> Snapshot;
    fn step(&mut self);
    fn advance(&mut self);
    fn constrain(&mut self);
    fn config(&self) -> Config<N>;
    fn set_config(&mut self, c: Config<N>) -> Result<(), umirope::Error>;
    fn length(&self) -> N;
    fn end(&self, side: Side) -> End<N>;
    fn set_end(&mut self, side: Side, e: End<N>) -> Result<(), umirope::Error>;
    fn points(&self) -> Vec<umirope::Vec2<N>>;
    fn boxed(&self) -> Box<dyn ViewOps>;
    /// The wrap events so far, for a rope that wraps.
    fn wrap_log(&self) -> Option<&[WrapLog]> {
        None
    }
}

#[derive(Debug)]
struct Typed<M: Metric, R: Recip> {
    variant: Variant,
    rope: Rope<N, M, R, CAPACITY>,
}

impl<M: Metric + 'static, R: Recip + 'static> ViewOps for Typed<M, R> {
    fn variant(&self) -> Variant {
        self.variant
    }
    fn snapshot(&self) -> Snapshot {
        SimRope::snapshot(&self.rope)
    }
    fn step(&mut self) {
        self.rope.step();
    }
    fn advance(&mut self) {
        self.rope.advance();
    }
    fn constrain(&mut self) {
        self.rope.constrain();
    }
    fn config(&self) -> Config<N> {
        self.rope.config()
    }
    fn set_config(&mut self, c: Config<N>) -> Result<(), umirope::Error> {
        self.rope.set_config(c)
    }
    fn length(&self) -> N {
        self.rope.length()
    }
    fn end(&self, side: Side) -> End<N> {
        *self.rope.end(side)
    }
    fn set_end(&mut self, side: Side, e: End<N>) -> Result<(), umirope::Error> {
        self.rope.set_end(side, e)
    }
    fn points(&self) -> Vec<umirope::Vec2<N>> {
        self.rope.points().iter().collect()
    }
    fn boxed(&self) -> Box<dyn ViewOps> {
        Box::new(Self { variant: self.variant, rope: self.rope })
    }
}

/// A 16.16 core rope wrapping round the scene's scenery (the harness's
/// [`WrapSim`]): wrapping decides on exact 16.16 coordinates, so these
/// ropes run as `Fx` and their operations are not counted.
#[derive(Clone, Debug)]
struct WrapTyped<M: Metric, R: Recip> {
    variant: Variant,
    sim: WrapSim<M, R>,
}

/// `Fx` → the viewer's counted number.
fn up(x: Fx) -> N {
    Counted(x)
}

fn up_v(v: umirope::Vec2<Fx>) -> umirope::Vec2<N> {
    umirope::Vec2::new(up(v.x), up(v.y))
}

fn down_v(v: umirope::Vec2<N>) -> umirope::Vec2<Fx> {
    umirope::Vec2::new(v.x.0, v.y.0)
}

impl<M: Metric + 'static, R: Recip + 'static> ViewOps for WrapTyped<M, R> {
    fn variant(&self) -> Variant {
        self.variant
    }
    fn snapshot(&self) -> Snapshot {
        SimRope::snapshot(&self.sim)
    }
    fn step(&mut self) {
        SimRope::step(&mut self.sim);
    }
    fn advance(&mut self) {
        SimRope::advance(&mut self.sim);
    }
    fn constrain(&mut self) {
        SimRope::constrain(&mut self.sim);
    }
    fn config(&self) -> Config<N> {
        self.sim.wrap_rope().rope().config().map(up)
    }
    fn set_config(&mut self, c: Config<N>) -> Result<(), umirope::Error> {
        self.sim.wrap_rope_mut().rope_mut().set_config(c.map(|x: N| x.0))
    }
    fn length(&self) -> N {
        up(self.sim.wrap_rope().rope().length())
    }
    fn end(&self, side: Side) -> End<N> {
        let e = *self.sim.wrap_rope().rope().end(side);
        End { pos: up_v(e.pos), prev: up_v(e.prev), locked: e.locked }
    }
    fn set_end(&mut self, side: Side, e: End<N>) -> Result<(), umirope::Error> {
        self.sim.wrap_rope_mut().set_end(side, End { pos: down_v(e.pos), prev: down_v(e.prev), locked: e.locked })
    }
    fn points(&self) -> Vec<umirope::Vec2<N>> {
        self.sim.wrap_rope().rope().points().iter().map(up_v).collect()
    }
    fn boxed(&self) -> Box<dyn ViewOps> {
        Box::new(self.clone())
    }
    fn wrap_log(&self) -> Option<&[WrapLog]> {
        Some(SimRope::wrap_log(&self.sim))
    }
}

/// A rope of any variant, counted.
#[derive(Debug)]
struct ViewRope(Box<dyn ViewOps>);

impl Clone for ViewRope {
    fn clone(&self) -> Self {
        Self(self.0.boxed())
    }
}

impl ViewRope {
    /// Rope `i` of `scene`: counted, or — in a scene that wraps — wrapping
    /// round `scenery`.
    fn build(scene: &Scene, i: usize, scenery: Option<&Arc<Scenery>>) -> Result<Self, BuildError> {
        let v = umirope_harness::variant::variant_of(scene, i)?;
        with_variant!(v, M, R => {
            if let Some(scenery) = scenery {
                let rope = backend::build_rope::<Fx, M, R>(scene, i)?;
                let sim = WrapSim::new(scene, i, rope, Arc::clone(scenery))?;
                return Ok(Self(Box::new(WrapTyped::<M, R> { variant: v, sim })));
            }
            let rope = backend::build_rope::<N, M, R>(scene, i)?;
            Ok(Self(Box::new(Typed::<M, R> { variant: v, rope })))
        })
    }

    /// Whether it wraps.
    fn wraps(&self) -> bool {
        self.0.wrap_log().is_some()
    }

    fn variant(&self) -> Variant {
        self.0.variant()
    }

    /// The same rope as variant `v`: ends, set length, points and effects
    /// kept, the interior re-measured.
    fn with_variant(&self, v: Variant) -> Result<Self, umirope::Error> {
        if self.wraps() {
            // its wrap state is tied to its points: it keeps its variant
            return Ok(self.clone());
        }
        let r = &self.0;
        with_variant!(v, M, R => {
            let mut out = Rope::<N, M, R, CAPACITY>::new(r.end(Side::A), r.end(Side::B), r.length(), Config::default())?;
            for p in r.points() {
                out.push_back(p)?;
            }
            out.set_config(r.config())?;
            Ok(Self(Box::new(Typed::<M, R> { variant: v, rope: out })))
        })
    }

    fn snapshot(&self) -> Snapshot {
        self.0.snapshot()
    }
    fn step(&mut self) {
        self.0.step();
    }
    fn advance(&mut self) {
        self.0.advance();
    }
    fn constrain(&mut self) {
        self.0.constrain();
    }
    fn config(&self) -> Config<N> {
        self.0.config()
    }
    fn set_config(&mut self, c: Config<N>) -> Result<(), umirope::Error> {
        self.0.set_config(c)
    }
    fn length(&self) -> N {
        self.0.length()
    }
    fn end(&self, side: Side) -> End<N> {
        self.0.end(side)
    }
    fn set_end(&mut self, side: Side, e: End<N>) -> Result<(), umirope::Error> {
        self.0.set_end(side, e)
    }
    fn points(&self) -> usize {
        self.0.points().len()
    }
}

/// A key press the viewer acts on (the window maps its keys to these).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Input {
    /// TAB: the scene as written, every toggle undone.
    Reset,
    /// SPACE: pause or run.
    TogglePause,
    /// `.`: one frame, while paused.
    Step,
    /// B: rigid ⇄ bouncy.
    ToggleBouncy,
    /// S: spring ⇄ rigid.
    ToggleSpring,
    /// M: every rope's variant, one row on round the core's variant table.
    CycleMetric,
}

#[derive(Clone, Copy, Debug, PartialEq)]
struct Drag {
    rope: usize,
    side: Side,
    /// Where the pointer holds the end (world px), and where it held it
    /// the frame before: the end is thrown with the difference.
    target: [f64; 2],
    last: [f64; 2],
}

/// The viewer's state: a scene, its ropes, and what the user has done.
#[derive(Clone, Debug)]
pub struct Viewer {
    scene: Scene,
    schedule: ReelSchedule,
    ropes: Vec<ViewRope>,
    frame: u32,
    paused: bool,
    reel: f64,
    ops: OpCounts,
    drag: Option<Drag>,
    /// The strip's rows, fixed for the window: as many as its widest
    /// wording takes ([`Viewer::strip_groups`] at their largest).
    strip_rows: usize,
}

fn fx_n(x: f64) -> Option<N> {
    num::fx_from_f64(x).map(Counted)
}

impl Viewer {
    /// The viewer on `scene`, at frame 0, running.
    ///
    /// # Errors
    /// A scene value the core rejects (none in a loaded scene).
    pub fn new(scene: Scene) -> Result<Self, BuildError> {
        // the scenery is built once and shared by the scene's wrapping ropes
        let scenery = if wrapping::wraps(&scene) { Some(Arc::new(wrapping::scenery(&scene)?)) } else { None };
        let ropes =
            (0..scene.ropes.len()).map(|i| ViewRope::build(&scene, i, scenery.as_ref())).collect::<Result<_, _>>()?;
        let schedule = ReelSchedule::new(&scene);
        let mut v = Self {
            scene,
            schedule,
            ropes,
            frame: 0,
            paused: false,
            reel: 0.0,
            ops: OpCounts::default(),
            drag: None,
            strip_rows: 1,
        };
        v.strip_rows = strip_rows(v.scene.view.width, &v.widest_strip());
        Ok(v)
    }

    /// The status strip's words now: the frame line, the ops (or, for
    /// wrapping ropes, the wrap counts) and the key help.
    #[must_use]
    pub fn strip_groups(&self) -> Vec<StripGroup> {
        let points: Vec<String> = self.ropes.iter().map(|r| r.points().to_string()).collect();
        let state = if self.paused { "PAUSED" } else { "running" };
        self.groups_of(self.frame, state, &points.join("/"), self.reel, &self.ops, self.wrap_counts())
    }

    fn groups_of(
        &self,
        frame: u32,
        state: &str,
        points: &str,
        reel: f64,
        o: &OpCounts,
        wraps: Option<(usize, usize, usize)>,
    ) -> Vec<StripGroup> {
        let status = vec![
            format!("frame {frame}"),
            state.to_string(),
            "60 Hz".to_string(),
            format!("points {points}"),
            format!("reel {reel:+.0} px/f"),
        ];
        // wrapping ropes run as 16.16 (uncounted): their line is the wrap log
        let second = match wraps {
            Some((w, u, refused)) => {
                vec!["wrapping:".into(), format!("{w} wraps"), format!("{u} unwraps"), format!("{refused} refused")]
            }
            None => vec![
                "ops/frame:".into(),
                format!("{} mul", o.muls()),
                format!("{} div", o.div),
                format!("{} sqrt", o.sqrt_loop),
                format!("{} add", o.add),
                format!("{} cmp", o.cmp),
                format!("{} shift", o.shift),
                format!("{} lookup", o.lookup),
            ],
        };
        let help = words(&[
            "ESC quit",
            "TAB reset",
            "SPACE pause",
            ". step",
            "B bouncy",
            "S spring",
            "M metric",
            "Up/Dn reel",
            "mouse: drag an end",
        ]);
        vec![(status, theme::TEXT), (second, theme::DIM), (help, theme::DIM)]
    }

    /// The strip at its widest: a seven-digit frame, every deque full,
    /// six-digit counts.
    fn widest_strip(&self) -> Vec<StripGroup> {
        let full: Vec<String> = self.ropes.iter().map(|_| CAPACITY.to_string()).collect();
        let big = OpCounts {
            mul_full: 999_999,
            div: 999_999,
            sqrt_loop: 999_999,
            add: 999_999,
            cmp: 999_999,
            shift: 999_999,
            lookup: 999_999,
            ..OpCounts::default()
        };
        let wraps = self.wrap_counts().map(|_| (99_999, 99_999, 99_999));
        let a = self.groups_of(9_999_999, "running", &full.join("/"), -REEL_RATE, &big, wraps);
        let b = self.groups_of(9_999_999, "PAUSED", &full.join("/"), REEL_RATE, &big, wraps);
        widest(&a, &b)
    }

    /// The window's size: the scene's picture over the strip.
    #[must_use]
    pub fn size(&self) -> (u32, u32) {
        (self.scene.view.width, self.scene.view.height + strip_height(self.strip_rows))
    }

    /// Every line of text the viewer draws: the cells' labels, frame
    /// numbers and lengths, then the status strip.
    #[must_use]
    pub fn text_boxes(&self) -> Vec<TextBox> {
        let snaps = self.snapshots();
        let labels: Vec<String> = (0..self.ropes.len()).map(|i| self.label(i)).collect();
        let mut out = render::text_layout(&self.scene, &snaps, &labels, self.frame);
        let (w, h) = self.size();
        let y0 = i32::try_from(self.scene.view.height).unwrap_or(i32::MAX);
        let mut strip = strip_layout(w, y0, &self.strip_groups());
        for t in &mut strip {
            t.within = Rect::new(0, y0, i32::try_from(w).unwrap_or(i32::MAX), i32::try_from(h).unwrap_or(0) - y0);
        }
        out.extend(strip);
        out
    }

    /// The strip's rows.
    #[must_use]
    pub fn strip_rows(&self) -> usize {
        self.strip_rows
    }

    /// The scene shown.
    #[must_use]
    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    /// Frames stepped since the last reset.
    #[must_use]
    pub fn frame(&self) -> u32 {
        self.frame
    }

    /// Whether time is stopped.
    #[must_use]
    pub fn paused(&self) -> bool {
        self.paused
    }

    /// The operations the core counted in the last frame, all ropes.
    #[must_use]
    pub fn ops(&self) -> OpCounts {
        self.ops
    }

    /// Every rope's state now.
    #[must_use]
    pub fn snapshots(&self) -> Vec<Snapshot> {
        self.ropes.iter().map(ViewRope::snapshot).collect()
    }

    /// Rope `i`'s label: metric, ends, solve (`"Manhattan, A locked, rigid"`).
    #[must_use]
    pub fn label(&self, i: usize) -> String {
        let Some(r) = self.ropes.get(i) else { return String::new() };
        let ends = match (r.end(Side::A).locked, r.end(Side::B).locked) {
            (false, false) => "both free",
            (true, false) => "A locked",
            (false, true) => "B locked",
            (true, true) => "both locked",
        };
        let solve = match r.config().solve {
            None => "no constraint".to_string(),
            Some(Solve::Rigid) => "rigid".to_string(),
            Some(Solve::Arc) => "arc".to_string(),
            Some(Solve::Fraction(f)) if f.0 == BOUNCY => "bouncy".to_string(),
            Some(Solve::Fraction(f)) => format!("fraction {:.2}", f.0),
            Some(Solve::Spring { .. }) => "spring".to_string(),
            Some(other) => format!("{other:?}"),
        };
        format!("{}, {ends}, {solve}", r.variant())
    }

    /// Acts on a key press.
    pub fn input(&mut self, key: Input) {
        match key {
            Input::Reset => {
                if let Ok(fresh) = Self::new(self.scene.clone()) {
                    *self = Self { paused: self.paused, ..fresh };
                }
            }
            Input::TogglePause => self.paused = !self.paused,
            Input::Step => {
                if self.paused {
                    self.step();
                }
            }
            Input::ToggleBouncy => self.map_solve(|s, _| match s {
                Some(Solve::Fraction(_)) => Some(Solve::Rigid),
                _ => Some(Solve::Fraction(Counted(BOUNCY))),
            }),
            Input::ToggleSpring => self.map_solve(|s, own| match s {
                Some(Solve::Spring { .. }) => Some(Solve::Rigid),
                _ => Some(own),
            }),
            Input::CycleMetric => {
                for r in &mut self.ropes {
                    // the next row of the variant table, round to the first
                    let k = Variant::ALL.iter().position(|&v| v == r.variant()).unwrap_or(0);
                    let next = Variant::ALL[(k + 1) % Variant::ALL.len()];
                    // a rope whose interior would pass 32767 px keeps its variant
                    if let Ok(n) = r.with_variant(next) {
                        *r = n;
                    }
                }
            }
        }
    }

    /// Replaces every rope's solve by `f(current, the rope's spring)`.
    fn map_solve(&mut self, f: impl Fn(Option<Solve<N>>, Solve<N>) -> Option<Solve<N>>) {
        for (i, r) in self.ropes.iter_mut().enumerate() {
            let (k, c) = match self.scene.ropes.get(i).map(|s| s.solve) {
                Some(SolveSpec::Spring { stiffness, damping }) => {
                    (fx_n(stiffness).unwrap_or(Counted(SPRING.0)), fx_n(damping).unwrap_or(Counted(SPRING.1)))
                }
                _ => (Counted(SPRING.0), Counted(SPRING.1)),
            };
            let own = Solve::Spring { stiffness: k, damping: c };
            let mut cfg = r.config();
            cfg.solve = f(cfg.solve, own);
            // values from the scene or constants in range: never refused
            let _ = r.set_config(cfg);
        }
    }

    /// Sets the manual reel: `-1` reels in, `1` pays out, `0` stops (the
    /// window calls it every frame from Up/Down).
    pub fn set_reel(&mut self, dir: i8) {
        let rate = f64::from(dir.signum()) * REEL_RATE;
        if rate == self.reel {
            return;
        }
        self.reel = rate;
        for r in &mut self.ropes {
            let cfg = r.config();
            let reel = match cfg.reel {
                Some(reel) => Reel { rate: fx_n(rate).unwrap_or_default(), ..reel },
                None => {
                    // reeling a rope whose scene has none: from 8 px to twice its length
                    let max = (r.length().0 + r.length().0).min(umirope::rope::LENGTH_MAX).max(fx!(8));
                    Reel { rate: fx_n(rate).unwrap_or_default(), min: Counted(fx!(8)), max: Counted(max) }
                }
            };
            let mut cfg = cfg;
            cfg.reel = Some(reel);
            let _ = r.set_config(cfg);
        }
    }

    /// The pointer (canvas px, `None` outside the window) and whether the
    /// left button is held: grabs, drags and throws free ends.
    pub fn mouse(&mut self, pos: Option<[f64; 2]>, down: bool) {
        match (pos, down) {
            (Some(p), true) => {
                if let Some(d) = self.drag {
                    if let Some(w) = self.world_of(d.rope, p) {
                        self.drag = Some(Drag { target: w, ..d });
                    }
                } else if let Some((rope, side)) = self.grab(p)
                    && let Some(w) = self.world_of(rope, p)
                {
                    self.drag = Some(Drag { rope, side, target: w, last: w });
                }
            }
            _ => self.drag = None,
        }
    }

    /// The free end nearest canvas point `p`, within [`GRAB_PX`].
    fn grab(&self, p: [f64; 2]) -> Option<(usize, Side)> {
        let (cells, of) = render::layout(&self.scene.view, self.ropes.len());
        let mut best: Option<(f64, usize, Side)> = None;
        for (i, r) in self.ropes.iter().enumerate() {
            let cell = &cells[of[i]];
            for side in [Side::A, Side::B] {
                let e = r.end(side);
                if e.locked {
                    continue;
                }
                let q = cell.to_px([num::fx_to_f64(e.pos.x.0), num::fx_to_f64(e.pos.y.0)]);
                let d = (q[0] - p[0]).hypot(q[1] - p[1]);
                if d <= GRAB_PX && best.is_none_or(|(bd, _, _)| d < bd) {
                    best = Some((d, i, side));
                }
            }
        }
        best.map(|(_, i, s)| (i, s))
    }

    /// Canvas px → rope `i`'s world px, clamped to the core's domain.
    fn world_of(&self, i: usize, p: [f64; 2]) -> Option<[f64; 2]> {
        let (cells, of) = render::layout(&self.scene.view, self.ropes.len());
        let cell = cells.get(*of.get(i)?)?;
        (cell.scale > 0.0).then(|| {
            let lim = 16383.0;
            [
                (cell.origin[0] + (p[0] - cell.offset[0]) / cell.scale).clamp(-lim, lim),
                (cell.origin[1] + (p[1] - cell.offset[1]) / cell.scale).clamp(-lim, lim),
            ]
        })
    }

    /// One wall-clock tick of [`STEP`]: a frame, unless paused.
    pub fn tick(&mut self) {
        if !self.paused {
            self.step();
        }
    }

    /// One frame: the scene's reel cues, then each rope's advance, the
    /// drag, and the solve, counted.
    fn step(&mut self) {
        for (i, rate) in self.schedule.at(&self.scene, self.frame).collect::<Vec<_>>() {
            if let (Some(r), Some(rate)) = (self.ropes.get_mut(i), fx_n(rate)) {
                let mut cfg = r.config();
                cfg.reel = cfg.reel.map(|reel| Reel { rate, ..reel });
                let _ = r.set_config(cfg);
            }
        }
        let drag = self.drag;
        let ((), ops) = num::count(|| {
            for (i, r) in self.ropes.iter_mut().enumerate() {
                let Some(d) = drag.filter(|d| d.rope == i) else {
                    r.step();
                    continue;
                };
                // a dragged rope: one plain step (no substeps), the end put
                // under the pointer between Verlet and the solve
                r.advance();
                if let (Some(x), Some(y), Some(lx), Some(ly)) =
                    (fx_n(d.target[0]), fx_n(d.target[1]), fx_n(d.last[0]), fx_n(d.last[1]))
                {
                    let pos = umirope::Vec2::new(x, y);
                    let prev = umirope::Vec2::new(lx, ly);
                    let _ = r.set_end(d.side, End { pos, prev, locked: false });
                }
                r.constrain();
            }
        });
        if let Some(d) = &mut self.drag {
            d.last = d.target;
        }
        self.ops = ops;
        self.frame = self.frame.saturating_add(1);
    }

    /// Wraps, unwraps and refusals so far over every wrapping rope; `None`
    /// if no rope wraps.
    #[must_use]
    pub fn wrap_counts(&self) -> Option<(usize, usize, usize)> {
        let logs: Vec<&[WrapLog]> = self.ropes.iter().filter_map(|r| r.0.wrap_log()).collect();
        (!logs.is_empty()).then(|| {
            let n = |k: WrapKind| logs.iter().map(|l| l.iter().filter(|e| e.kind == k).count()).sum();
            (n(WrapKind::Wrapped), n(WrapKind::Unwrapped), n(WrapKind::Refused))
        })
    }

    /// The picture: the scene by [`render::draw`], with the viewer's
    /// labels, over the status strip ([`Viewer::size`]).
    #[must_use]
    pub fn render(&self) -> Canvas {
        let snaps = self.snapshots();
        let labels: Vec<String> = (0..self.ropes.len()).map(|i| self.label(i)).collect();
        let scene = render::draw(&self.scene, &snaps, &labels, self.frame);
        let (w, h) = self.size();
        let mut c = Canvas::new(w, h, theme::BACKGROUND);
        c.pixels[..scene.pixels.len()].copy_from_slice(&scene.pixels);
        let y0 = i32::try_from(scene.height).unwrap_or(i32::MAX);
        for t in strip_layout(w, y0, &self.strip_groups()) {
            t.paint(&mut c);
        }
        c
    }
}

/// `umirope view`'s arguments.
#[derive(Debug, Clone, clap::Args)]
pub struct ViewArgs {
    /// The scene file (RON), relative to the current folder; with no such
    /// file, a bare name is the built-in scene of that name (default: the
    /// built-in seed_grid.ron).
    pub scene: Option<PathBuf>,
    /// Start paused.
    #[arg(long)]
    pub paused: bool,
    /// Quit by itself after this many frames (for scripts).
    #[arg(long, value_name = "FRAMES")]
    pub quit_after: Option<u32>,
    /// Play mode: rope 0's end B is the player (default scene: the
    /// built-in play_gap.ron); see docs/PLAY.md.
    #[arg(long)]
    pub play: bool,
    /// Pause by itself at this frame (for screenshots).
    #[arg(long, value_name = "FRAME")]
    pub pause_at: Option<u32>,
}

/// Runs `umirope view`: opens the window and loops until ESC, the window is
/// closed, or `--quit-after` frames. Returns the exit code: 0, or 2 with
/// `error: …` on `err` (a scene that does not load, no display).
pub fn main(args: &ViewArgs, out: &mut dyn Write, err: &mut dyn Write) -> u8 {
    match run(args, out) {
        Ok(()) => 0,
        Err(e) => {
            let _ = writeln!(err, "error: {e}");
            crate::error::EXIT_ERROR
        }
    }
}

fn run(args: &ViewArgs, out: &mut dyn Write) -> Result<(), String> {
    use minifb::{Key, KeyRepeat, MouseButton, MouseMode, Window, WindowOptions};

    if args.play {
        return crate::play::run(args.scene.as_deref(), args.paused, args.pause_at, args.quit_after, out);
    }

    let (path, s) = match &args.scene {
        Some(p) => crate::builtin::load(p),
        None => crate::builtin::named("seed_grid.ron"),
    }
    .map_err(|e| e.to_string())?;
    let mut v = Viewer::new(s).map_err(|e| format!("{}: {e}", path.display()))?;
    v.paused = args.paused;
    let first = v.render();
    let (w, h) = (first.width as usize, first.height as usize);
    let title = format!("umirope view: {}", display_name(&path, v.scene()));
    let mut win = Window::new(&title, w, h, WindowOptions::default())
        .map_err(|e| format!("cannot open a window (is DISPLAY set? try Xvfb): {e}"))?;
    // the display's pace, not the simulation's: the fixed step below keeps 60 Hz
    win.set_target_fps(120);
    let _ = writeln!(out, "{title}: ESC quit, TAB reset, SPACE pause, . step, B/S/M toggles, Up/Down reel");
    let keys = [
        (Key::Tab, Input::Reset),
        (Key::Space, Input::TogglePause),
        (Key::Period, Input::Step),
        (Key::B, Input::ToggleBouncy),
        (Key::S, Input::ToggleSpring),
        (Key::M, Input::CycleMetric),
    ];
    let mut due = Instant::now();
    let mut canvas = first;
    // ESC as a press, not a held key: a short press between two polls of a
    // busy frame still quits
    while win.is_open() && !win.is_key_down(Key::Escape) && !win.is_key_pressed(Key::Escape, KeyRepeat::No) {
        for (k, input) in keys {
            if win.is_key_pressed(k, KeyRepeat::No) {
                v.input(input);
            }
        }
        let dir = i8::from(win.is_key_down(Key::Down)) - i8::from(win.is_key_down(Key::Up));
        v.set_reel(dir);
        let pointer = win.get_mouse_pos(MouseMode::Discard).map(|(x, y)| [f64::from(x), f64::from(y)]);
        v.mouse(pointer, win.get_mouse_down(MouseButton::Left));
        // fixed 60 Hz: as many steps as wall time asks, at most 4 to catch up
        let mut steps = 0;
        while Instant::now() >= due && steps < 4 {
            v.tick();
            due += STEP;
            steps += 1;
            if args.pause_at.is_some_and(|n| v.frame() >= n) {
                v.paused = true;
            }
        }
        if Instant::now() >= due {
            due = Instant::now() + STEP; // too far behind: drop time, not frames
        }
        if steps > 0 || v.paused() {
            canvas = v.render();
        }
        win.update_with_buffer(&canvas.pixels, w, h).map_err(|e| format!("window: {e}"))?;
        if args.quit_after.is_some_and(|n| v.frame() >= n) {
            break;
        }
    }
    Ok(())
}

fn display_name(path: &Path, s: &Scene) -> String {
    if s.title.is_empty() { path.display().to_string() } else { s.title.clone() }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::render::TextOf;
    use crate::window::tests::assert_text_fits;
    use umirope_harness::scene;

    fn seed() -> Viewer {
        let s = scene::load(scene::scenes_dir().join("seed_grid.ron")).unwrap_or_else(|e| panic!("{e}"));
        Viewer::new(s).unwrap()
    }

    fn dist_to_segment(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let l2 = dx * dx + dy * dy;
        let t = if l2 == 0.0 { 0.0 } else { (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2).clamp(0.0, 1.0) };
        (p[0] - a[0] - t * dx).hypot(p[1] - a[1] - t * dy)
    }

    #[test]
    fn a_paused_frame_renders_identically_twice() {
        let mut v = seed();
        for _ in 0..37 {
            v.tick();
        }
        v.input(Input::TogglePause);
        let a = v.render();
        for _ in 0..10 {
            v.tick(); // paused: time stands still
        }
        let b = v.render();
        assert_eq!(v.frame(), 37);
        assert_eq!(a, b, "a paused frame must render the same pixels");
        assert_eq!((a.width, a.height), (640, 480 + strip_height(v.strip_rows())));
        assert!(a.pixels.iter().all(|p| theme::PALETTE.contains(p)));
    }

    #[test]
    fn rope_pixels_lie_on_their_segments_in_each_labelled_cell() {
        let mut v = seed();
        for _ in 0..90 {
            v.tick();
        }
        let c = v.render();
        let (cells, of) = render::layout(&v.scene().view, 4);
        for (i, s) in v.snapshots().iter().enumerate() {
            let cell = &cells[of[i]];
            let mut verts = vec![s.a];
            verts.extend(&s.points);
            verts.push(s.b);
            let px: Vec<[f64; 2]> = verts.iter().map(|&p| cell.to_px(p)).collect();
            let colour = render::rope_colour(i);
            let mut n = 0;
            for y in 0..480 {
                for x in 0..640 {
                    if c.get(x, y) == Some(colour) && cell.rect.contains(x, y) {
                        // the label swatch is not drawn (one rope per cell)
                        let p = [x as f64 + 0.5, y as f64 + 0.5];
                        let d = px.windows(2).map(|w| dist_to_segment(p, w[0], w[1])).fold(f64::INFINITY, f64::min);
                        assert!(d <= 0.7072, "rope {i}: pixel ({x}, {y}) is {d:.3} px off its polyline");
                        n += 1;
                    }
                }
            }
            assert!(n > 100, "rope {i}: only {n} pixels");
            // the cell is labelled with the rope's variant and ends
            assert!(
                v.label(i).starts_with(["magnitude+", "manhattan+", "magnitude+", "manhattan+"][i]),
                "{}",
                v.label(i)
            );
            assert!(v.label(i).contains(if i < 2 { "both free" } else { "A locked" }), "{}", v.label(i));
        }
    }

    #[test]
    fn single_step_advances_exactly_one_frame_while_paused_and_counts_ops() {
        let mut v = seed();
        v.input(Input::Step); // not paused: ignored
        assert_eq!(v.frame(), 0);
        v.input(Input::TogglePause);
        let before = v.render();
        v.input(Input::Step);
        assert_eq!(v.frame(), 1);
        assert_ne!(before, v.render());
        let ops = v.ops();
        // two Magnitude ropes and two Manhattan ropes, each taut on frame 1
        assert!(ops.muls() > 0 && ops.sqrt_loop >= 2, "{ops:?}");
        assert_eq!(ops.div, 0, "the 16.16 core never divides");
        // a frame stepped by the viewer is the harness's frame, bit for bit
        let mut sim = umirope_harness::sim::Sim::new::<Fx>(v.scene()).unwrap();
        sim.step().unwrap();
        for (a, b) in v.snapshots().iter().zip(sim.snapshots()) {
            assert_eq!((a.a_bits, a.b_bits, a.measured_bits), (b.a_bits, b.b_bits, b.measured_bits));
        }
    }

    #[test]
    fn toggles_change_solve_and_metric_and_reset_undoes_them() {
        let mut v = seed();
        v.input(Input::ToggleBouncy);
        assert!(v.label(0).ends_with("bouncy"));
        v.input(Input::ToggleBouncy);
        assert!(v.label(0).ends_with("rigid"));
        v.input(Input::ToggleSpring);
        assert!(v.label(3).ends_with("spring"));
        // the next row of the variant table
        v.input(Input::CycleMetric);
        assert!(v.label(0).starts_with("magnitude+int256"), "{}", v.label(0));
        assert!(v.label(1).starts_with("manhattan+lut256 folded"), "{}", v.label(1));
        for _ in 0..20 {
            v.tick();
        }
        v.input(Input::Reset);
        assert_eq!(v.frame(), 0);
        assert_eq!(v.label(0), "magnitude+lut256+1, both free, rigid");
        assert_eq!(v.render(), seed().render());
    }

    #[test]
    fn reel_keys_change_the_set_length() {
        let mut v = seed();
        let l0 = v.snapshots()[0].length;
        v.set_reel(-1);
        for _ in 0..10 {
            v.tick();
        }
        assert_eq!(v.snapshots()[0].length, l0 - 20.0);
        v.set_reel(0);
        v.tick();
        assert_eq!(v.snapshots()[0].length, l0 - 20.0);
        v.set_reel(1);
        v.tick();
        assert_eq!(v.snapshots()[0].length, l0 - 18.0);
    }

    #[test]
    fn the_mouse_drags_a_free_end_and_not_a_locked_one() {
        let mut v = seed();
        let (cells, _) = render::layout(&v.scene().view, 4);
        // rope 0's end B sits at world (250, 110) in cell 0
        let at = cells[0].to_px([250.0, 110.0]);
        v.mouse(Some(at), true);
        let to = cells[0].to_px([200.0, 150.0]);
        v.mouse(Some(to), true);
        v.tick();
        let b = v.snapshots()[0].b;
        assert!((b[0] - 200.0).hypot(b[1] - 150.0) < 40.0, "dragged end at {b:?}");
        v.mouse(Some(to), false);
        // rope 2's end A is locked: grabbing there does nothing
        let mut w = seed();
        let a = cells[2].to_px([60.0, 130.0]);
        w.mouse(Some(a), true);
        w.mouse(Some(cells[2].to_px([10.0, 10.0])), true);
        w.tick();
        assert_eq!(w.snapshots()[2].a, [60.0, 130.0]);
    }

    /// A post, a hook to its left and a free end dragged once round it by
    /// the mouse: the viewer wraps it (four corners, then the first again
    /// on the way back under it), counts the wraps in the status strip, never
    /// draws the rope inside the post, and unwraps it all when the end is
    /// dragged back the way it came.
    #[test]
    fn dragging_an_end_round_a_post_wraps_and_unwraps_it() {
        let src = r#"(
            title: "drag round a post",
            effects: [Solve, Wrap],
            view: (width: 400, height: 400, columns: 0, origin: (0.0, 0.0), extent: (200.0, 200.0)),
            scenery: [Box(min: (90.0, 90.0), max: (110.0, 110.0))],
            ropes: [(a: (pos: (0.0, 100.0), locked: true), b: (pos: (100.0, 160.0)), length: 1000.0)],
        )"#;
        let scene = scene::parse("drag.ron", src).unwrap();
        let mut v = Viewer::new(scene).unwrap();
        assert_eq!(v.wrap_counts(), Some((0, 0, 0)));
        let (cells, _) = render::layout(&v.scene().view, 1);
        let path = [[100.0, 160.0], [160.0, 160.0], [160.0, 40.0], [40.0, 40.0], [40.0, 160.0], [100.0, 160.0]];
        let drag = |v: &mut Viewer, path: &[[f64; 2]]| {
            for w in path.windows(2) {
                for k in 1..=10 {
                    let t = f64::from(k) / 10.0;
                    let p = [w[0][0] + (w[1][0] - w[0][0]) * t, w[0][1] + (w[1][1] - w[0][1]) * t];
                    v.mouse(Some(cells[0].to_px(p)), true);
                    v.tick();
                }
            }
        };
        v.mouse(Some(cells[0].to_px(path[0])), true);
        drag(&mut v, &path);
        let (wraps, unwraps, refused) = v.wrap_counts().unwrap();
        assert_eq!((wraps, unwraps, refused), (5, 0, 0), "once round: the four corners and the first again");
        assert_eq!(v.snapshots()[0].points.len(), 5);
        // the rope is drawn round the post, never across it
        let c = v.render();
        let inside = cells[0].to_px([92.0, 92.0]);
        let far = cells[0].to_px([108.0, 108.0]);
        for y in inside[1] as i64..far[1] as i64 {
            for x in inside[0] as i64..far[0] as i64 {
                assert_ne!(c.get(x, y), Some(render::rope_colour(0)), "rope drawn inside the post at ({x}, {y})");
            }
        }
        // back the way it came: every wrap undone
        let back: Vec<[f64; 2]> = path.iter().rev().copied().collect();
        drag(&mut v, &back);
        let (_, unwraps, _) = v.wrap_counts().unwrap();
        assert_eq!(unwraps, 5);
        assert!(v.snapshots()[0].points.is_empty());
    }

    fn assert_viewer_fits(what: &str, v: &Viewer) {
        let labels: Vec<String> = (0..v.ropes.len()).map(|i| v.label(i)).collect();
        assert_text_fits(what, v.size(), &v.text_boxes(), &labels, &v.strip_groups());
        // and the picture drawn is that size
        let c = v.render();
        assert_eq!((c.width, c.height), v.size(), "{what}");
    }

    /// At every asset scene's window size, the cells' labels (the solve
    /// included, whatever B, S and M made of it), the frame numbers, the
    /// lengths and the whole status strip (the key help too) fit, each in
    /// its place, none cut off, none over another; its widest wording too.
    #[test]
    fn the_strip_and_the_labels_fit_every_scenes_window() {
        let scenes = scene::asset_scenes().unwrap();
        assert!(scenes.len() >= 10);
        for path in scenes {
            let name = path.file_name().unwrap().to_string_lossy().into_owned();
            let mut v = Viewer::new(scene::load(&path).unwrap()).unwrap();
            for _ in 0..90 {
                v.tick();
            }
            assert_viewer_fits(&name, &v);
            // the strip's widest wording takes no more rows than reserved
            assert!(strip_rows(v.size().0, &v.widest_strip()) <= v.strip_rows(), "{name}");
            let mut w = v.clone();
            w.ops = OpCounts { mul_full: 999_999, add: 999_999, cmp: 999_999, ..OpCounts::default() };
            w.frame = 9_999_999;
            assert_viewer_fits(&format!("{name}, widest"), &w);
            for (key, n) in [(Input::ToggleBouncy, 1), (Input::ToggleSpring, 1), (Input::TogglePause, 1)] {
                for _ in 0..n {
                    v.input(key);
                }
                assert_viewer_fits(&format!("{name} after {key:?}"), &v);
            }
            // every row of the variant table
            for k in 0..Variant::ALL.len() {
                v.input(Input::CycleMetric);
                assert_viewer_fits(&format!("{name}, variant {k} on"), &v);
            }
        }
    }

    /// The labels show the solve, so B and S are seen to act.
    #[test]
    fn the_seed_grids_labels_show_the_solve() {
        let mut v = seed();
        v.input(Input::ToggleBouncy);
        let shown: String = v
            .text_boxes()
            .iter()
            .filter(|t| matches!(t.of, TextOf::Label(_)))
            .map(|t| format!("{} ", t.text))
            .collect();
        assert_eq!(shown.matches("bouncy").count(), 4, "{shown}");
    }

    #[test]
    fn the_status_strip_shows_frame_and_ops() {
        let mut v = seed();
        v.tick();
        let c = v.render();
        let strip = (480..480 + i64::from(strip_height(v.strip_rows()))).flat_map(|y| (0..640).map(move |x| (x, y)));
        let lit = strip.filter(|&(x, y)| c.get(x, y) == Some(theme::TEXT)).count();
        assert!(lit > 200, "only {lit} text pixels in the strip");
        let mut alone = Canvas::new(640, 20, 0);
        alone.text(4, 0, "frame 1  running", 1);
        for y in 0..8 {
            for x in 0..(4 + 8 * 16) {
                assert_eq!(c.get(x, 484 + y) == Some(theme::TEXT), alone.get(x, y) == Some(1), "({x}, {y})");
            }
        }
    }
}
