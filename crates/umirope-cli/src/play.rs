//! The viewer's play mode: `umirope view --play [SCENE]` — one rope whose
//! end B is the player, played with the keys.
//!
//! | input | effect |
//! |---|---|
//! | Left / Right (held) | pump the swing leftward / rightward along the tangent |
//! | Up / Down (held) | reel in at 8 / out at 4 px/frame |
//! | Z | throw the lure toward the pointer (at 60° up and forward if the pointer is not over the level) |
//! | C | throw the lure at 60° up and forward |
//! | X | let go |
//! | W | write the session so far as a scene with its input track (`out/play-session.ron`) |
//! | TAB | start again |
//! | SPACE | pause / run; `.` one frame while paused |
//! | ESC | quit |
//!
//! The keys are the harness's [`PlaySession`]: each frame they become the
//! core's play verbs, recorded as an input track, so the session written by
//! W replays bit for bit (`umirope run`). A scene that has an input track
//! plays it back first, as a demo, until its last entry or the first play
//! key (then the player takes over from there). The status strip shows the
//! line's set length, its stretch (none once let go), the player's speed,
//! the wraps, and whether the line is hooked, in flight or let go.
//!
//! Everything but the window is [`PlayViewer`], tested headless by its
//! pixels and its state.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

use umirope_harness::backend::WrapKind;
use umirope_harness::error::BuildError;
use umirope_harness::play::{Keys, PlaySession};
use umirope_harness::scene;
use umirope_harness::spec::{InputSchedule, InputSpec, Scene};

use crate::render::{self, Canvas, Rect, TextBox, theme};
use crate::window::{STEP, StripGroup, strip_height, strip_layout, strip_rows, widest};

/// Where W writes the session.
pub const SESSION_FILE: &str = "out/play-session.ron";

/// The play mode, without a window.
pub struct PlayViewer {
    scene: Scene,
    demo: InputSchedule,
    demo_end: u32,
    session: PlaySession,
    paused: bool,
    keys: Keys,
    live: bool,
    /// The strip's rows, fixed for the window (its widest wording's).
    strip_rows: usize,
}

impl PlayViewer {
    /// Plays `scene` from frame 0; its input track, if any, plays back
    /// first.
    ///
    /// # Errors
    /// A scene value the core rejects (none in a loaded scene).
    pub fn new(scene: Scene) -> Result<Self, BuildError> {
        let session = PlaySession::new(&scene)?;
        let demo = InputSchedule::new(&scene);
        let demo_end = scene.input.iter().map(|e| e.frame.saturating_add(e.frames)).max().unwrap_or(0);
        let live = scene.input.is_empty();
        let width = scene.view.width;
        let capacity = umirope_harness::backend::CAPACITY;
        let worst = |limp: bool, hooked: bool| {
            let st = umirope_harness::play::Status {
                length: 32767.0,
                stretch: -32767.0,
                speed: 9999.99,
                wraps: capacity,
                limp,
            };
            status_groups("PAUSED", &st, if hooked { "hooked" } else { "in flight" })
        };
        let rows = strip_rows(width, &widest(&worst(false, false), &worst(true, true)));
        Ok(Self { scene, demo, demo_end, session, paused: false, keys: Keys::default(), live, strip_rows: rows })
    }

    /// The window's size: the level over the strip.
    #[must_use]
    pub fn size(&self) -> (u32, u32) {
        (self.scene.view.width, self.scene.view.height + strip_height(self.strip_rows))
    }

    /// The strip's words now: the line's state, then the key help.
    #[must_use]
    pub fn strip_groups(&self) -> Vec<StripGroup> {
        let Some(s) = self.session.status() else { return help_groups() };
        let log = self.session.ropes().first().map(|r| r.wrap_log()).unwrap_or_default();
        let hooked = log.iter().rev().find(|e| matches!(e.kind, WrapKind::Hooked | WrapKind::PulledBack));
        let state = if s.limp {
            "let go"
        } else if hooked.is_some_and(|e| e.kind == WrapKind::Hooked) {
            "hooked"
        } else {
            "in flight"
        };
        let mode = if self.paused {
            "PAUSED"
        } else if self.live {
            "play"
        } else {
            "demo"
        };
        status_groups(mode, &s, state)
    }

    /// Every line of text the play mode draws: the level's (the rope's
    /// name, the frame number, the lengths), then the strip.
    #[must_use]
    pub fn text_boxes(&self) -> Vec<TextBox> {
        let snaps = self.session.snapshots();
        let labels: Vec<String> = self.scene.ropes.iter().map(|_| String::new()).collect();
        let mut out = render::text_layout(self.session.scene(), &snaps, &labels, self.session.frame());
        let (w, h) = self.size();
        let y0 = i32::try_from(self.scene.view.height).unwrap_or(i32::MAX);
        let within = Rect::new(0, y0, i32::try_from(w).unwrap_or(i32::MAX), i32::try_from(h).unwrap_or(0) - y0);
        out.extend(strip_layout(w, y0, &self.strip_groups()).into_iter().map(|t| TextBox { within, ..t }));
        out
    }

    /// The session.
    #[must_use]
    pub fn session(&self) -> &PlaySession {
        &self.session
    }

    /// `true` while paused.
    #[must_use]
    pub fn paused(&self) -> bool {
        self.paused
    }

    /// Pauses or runs.
    pub fn set_paused(&mut self, paused: bool) {
        self.paused = paused;
    }

    /// `true` once the player's keys drive the session (no demo, the demo
    /// over, or a play key pressed during it).
    #[must_use]
    pub fn live(&self) -> bool {
        self.live
    }

    /// The keys for the next frame. Throw and release are presses: they
    /// stay pending until a frame takes them. A play key during the demo
    /// hands the session to the player.
    pub fn set_keys(&mut self, keys: Keys) {
        let any = keys.left || keys.right || keys.up || keys.down || keys.throw || keys.release;
        if any {
            self.live = true;
        }
        self.keys = Keys { throw: self.keys.throw || keys.throw, release: self.keys.release || keys.release, ..keys };
    }

    /// Starts again from the scene as written (its demo too).
    pub fn reset(&mut self) -> Result<(), BuildError> {
        *self = Self { paused: self.paused, ..Self::new(self.scene.clone())? };
        Ok(())
    }

    /// One wall-clock tick of [`STEP`]: a frame, unless paused.
    ///
    /// # Errors
    /// A value the core rejects (none from keys).
    pub fn tick(&mut self) -> Result<(), BuildError> {
        if self.paused { Ok(()) } else { self.frame() }
    }

    /// One frame, paused or not: the demo's entries of this frame while it
    /// plays, else the keys.
    ///
    /// # Errors
    /// A value the core rejects (none from keys).
    pub fn frame(&mut self) -> Result<(), BuildError> {
        let f = self.session.frame();
        if !self.live && f >= self.demo_end {
            self.live = true;
        }
        if self.live {
            let keys = self.keys;
            self.keys = Keys { throw: false, release: false, ..keys };
            self.session.step(&keys)
        } else {
            let verbs: Vec<InputSpec> = self.demo.at(&self.scene, f).cloned().collect();
            self.session.step_verbs(verbs)
        }
    }

    /// Canvas px → world px (the scene's one cell).
    #[must_use]
    pub fn world_of(&self, p: [f64; 2]) -> Option<[f64; 2]> {
        let (cells, _) = render::layout(&self.scene.view, self.scene.ropes.len());
        let cell = cells.first()?;
        let inside = p[0] >= cell.offset[0]
            && p[1] >= cell.offset[1]
            && p[0] < cell.offset[0] + cell.extent[0] * cell.scale
            && p[1] < cell.offset[1] + cell.extent[1] * cell.scale;
        (cell.scale > 0.0 && inside).then(|| {
            [
                cell.origin[0] + (p[0] - cell.offset[0]) / cell.scale,
                cell.origin[1] + (p[1] - cell.offset[1]) / cell.scale,
            ]
        })
    }

    /// The status strip's first line (its words as one line).
    #[must_use]
    pub fn status_line(&self) -> String {
        self.strip_groups().first().map(|(w, _)| w.join("  ")).unwrap_or_default()
    }

    /// The picture: the level by [`render::draw`] over the status strip
    /// ([`PlayViewer::size`]).
    #[must_use]
    pub fn render(&self) -> Canvas {
        let snaps = self.session.snapshots();
        let labels: Vec<String> = self.scene.ropes.iter().map(|_| String::new()).collect();
        let scene = render::draw(self.session.scene(), &snaps, &labels, self.session.frame());
        let (w, h) = self.size();
        let mut c = Canvas::new(w, h, theme::BACKGROUND);
        c.pixels[..scene.pixels.len()].copy_from_slice(&scene.pixels);
        let y0 = i32::try_from(scene.height).unwrap_or(i32::MAX);
        for t in strip_layout(w, y0, &self.strip_groups()) {
            t.paint(&mut c);
        }
        c
    }

    /// The session so far as a scene with its input track, written to
    /// `path` (a temporary file renamed over it).
    ///
    /// # Errors
    /// The file cannot be written.
    pub fn write_session(&self, path: &Path) -> Result<(), String> {
        let text = scene::to_ron(&self.session.replay()).map_err(|e| e.to_string())?;
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        }
        let tmp = path.with_extension("ron.tmp");
        std::fs::write(&tmp, text).map_err(|e| format!("{}: {e}", tmp.display()))?;
        std::fs::rename(&tmp, path).map_err(|e| format!("{}: {e}", path.display()))
    }
}

/// The play keys' help, as strip words.
fn help_groups() -> Vec<StripGroup> {
    let help = [
        "Left/Right pump",
        "Up/Down reel",
        "Z throw at pointer",
        "C throw 60 deg",
        "X let go",
        "W write session",
        "TAB again",
        "SPACE pause",
        ". step",
        "ESC quit",
    ];
    vec![(help.iter().map(|w| (*w).to_string()).collect(), theme::DIM)]
}

/// The strip's words for the line's status `s`: `mode`, the set length, the
/// stretch (none for a line let go: it holds nothing), the speed, the wraps
/// and `state`; then the key help.
fn status_groups(mode: &str, s: &umirope_harness::play::Status, state: &str) -> Vec<StripGroup> {
    // a line let go is stowed at the hand: measured − set says nothing of it
    let stretch = if s.limp { "stretch none (no hook)".to_string() } else { format!("stretch {:+.2} px", s.stretch) };
    let status = vec![
        mode.to_string(),
        format!("line {:.1} px", s.length),
        stretch,
        format!("speed {:.2} px/f", s.speed),
        format!("wraps {}", s.wraps),
        state.to_string(),
    ];
    let mut out = vec![(status, theme::TEXT)];
    out.extend(help_groups());
    out
}

/// The level `view --play` opens with no scene: the built-in
/// `play_gap.ron`, named `play_gap.ron (built in)`.
///
/// # Errors
/// None in a built binary (the tests parse every built-in scene).
pub fn default_level() -> Result<(PathBuf, Scene), crate::error::CliError> {
    crate::builtin::named("play_gap.ron")
}

/// The play mode's window loop (see the module doc); `pause_at` pauses at
/// that frame, `quit_after` quits after that many.
///
/// # Errors
/// The scene does not load, no display, the window fails.
pub fn run(
    path: Option<&Path>,
    paused: bool,
    pause_at: Option<u32>,
    quit_after: Option<u32>,
    out: &mut dyn Write,
) -> Result<(), String> {
    use minifb::{Key, KeyRepeat, MouseMode, Window, WindowOptions};

    let (path, s) = path.map_or_else(default_level, crate::builtin::load).map_err(|e| e.to_string())?;
    let title = format!(
        "umirope view --play: {}",
        if s.title.is_empty() { path.display().to_string() } else { s.title.clone() }
    );
    let mut v = PlayViewer::new(s).map_err(|e| format!("{}: {e}", path.display()))?;
    v.set_paused(paused);
    let first = v.render();
    let (w, h) = (first.width as usize, first.height as usize);
    let mut win = Window::new(&title, w, h, WindowOptions::default())
        .map_err(|e| format!("cannot open a window (is DISPLAY set? try Xvfb): {e}"))?;
    win.set_target_fps(120);
    let _ = writeln!(out, "{title}: arrows pump and reel, Z/C throw, X let go, W write session, TAB again, ESC quit");
    let mut due = Instant::now();
    let mut canvas = first;
    while win.is_open() && !win.is_key_down(Key::Escape) && !win.is_key_pressed(Key::Escape, KeyRepeat::No) {
        if win.is_key_pressed(Key::Space, KeyRepeat::No) {
            v.set_paused(!v.paused());
        }
        if win.is_key_pressed(Key::Tab, KeyRepeat::No) {
            v.reset().map_err(|e| e.to_string())?;
        }
        if win.is_key_pressed(Key::W, KeyRepeat::No) {
            let target = Path::new(SESSION_FILE);
            v.write_session(target)?;
            let _ = writeln!(out, "wrote {}", target.display());
        }
        if v.paused() && win.is_key_pressed(Key::Period, KeyRepeat::Yes) {
            v.frame().map_err(|e| e.to_string())?;
        }
        let pointer = win.get_mouse_pos(MouseMode::Discard).and_then(|(x, y)| v.world_of([f64::from(x), f64::from(y)]));
        let at_pointer = win.is_key_pressed(Key::Z, KeyRepeat::No);
        let fixed = win.is_key_pressed(Key::C, KeyRepeat::No);
        v.set_keys(Keys {
            left: win.is_key_down(Key::Left),
            right: win.is_key_down(Key::Right),
            up: win.is_key_down(Key::Up),
            down: win.is_key_down(Key::Down),
            throw: at_pointer || fixed,
            release: win.is_key_pressed(Key::X, KeyRepeat::No),
            aim: if at_pointer { pointer } else { None },
        });
        let mut steps = 0;
        while Instant::now() >= due && steps < 4 {
            v.tick().map_err(|e| e.to_string())?;
            due += STEP;
            steps += 1;
            if pause_at.is_some_and(|n| v.session().frame() >= n) {
                v.set_paused(true);
            }
        }
        if Instant::now() >= due {
            due = Instant::now() + STEP;
        }
        if steps > 0 || v.paused() {
            canvas = v.render();
        }
        win.update_with_buffer(&canvas.pixels, w, h).map_err(|e| format!("window: {e}"))?;
        if quit_after.is_some_and(|n| v.session().frame() >= n) {
            break;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use umirope_harness::sim::run as run_scene;

    fn level() -> PlayViewer {
        PlayViewer::new(default_level().expect("loads").1).expect("builds")
    }

    fn press(v: &mut PlayViewer, keys: Keys, frames: u32) {
        for _ in 0..frames {
            v.set_keys(keys);
            v.frame().expect("steps");
        }
    }

    /// The level's demo is its input track: played back, it is the run
    /// `umirope run` makes of the scene, state for state.
    #[test]
    fn the_demo_plays_the_scenes_track() {
        let mut v = level();
        let scene = default_level().expect("loads").1;
        let want = run_scene::<umirope::Fx>(&scene, 200).expect("runs");
        for f in 0..200 {
            assert!(!v.live(), "a demo until its last entry");
            v.frame().expect("steps");
            assert_eq!(v.session().snapshots()[0].b_bits, want[f + 1][0].b_bits, "state {}", f + 1);
        }
    }

    /// A key during the demo hands it over; then a throw hooks on, and the
    /// strip says so.
    #[test]
    fn keys_take_over_and_the_strip_shows_the_line() {
        let mut v = level();
        press(&mut v, Keys { release: true, ..Keys::default() }, 1);
        assert!(v.live());
        assert!(v.status_line().contains("let go"), "{}", v.status_line());
        press(&mut v, Keys::default(), 20);
        press(&mut v, Keys { throw: true, ..Keys::default() }, 1);
        press(&mut v, Keys::default(), 30);
        let line = v.status_line();
        assert!(line.contains("hooked") && line.contains("line ") && line.contains("speed"), "{line}");
        let c = v.render();
        assert_eq!((c.width, c.height), v.size());
    }

    /// A throw press between two frames is not lost; a pause stops frames.
    #[test]
    fn a_press_waits_for_its_frame_and_pause_holds() {
        let mut v = PlayViewer::new(Scene { input: Vec::new(), ..default_level().expect("loads").1 }).expect("builds");
        v.set_keys(Keys { throw: true, ..Keys::default() });
        v.set_keys(Keys::default());
        v.set_paused(true);
        v.tick().expect("paused");
        assert_eq!(v.session().frame(), 0);
        v.set_paused(false);
        v.tick().expect("steps");
        assert_eq!(v.session().track().len(), 1, "the throw");
        v.set_paused(true);
        let a = v.render();
        v.tick().expect("paused");
        assert!(a.pixels == v.render().pixels, "a paused frame draws the same");
    }

    /// W's file is a scene whose run, for its own `frames`, is the whole
    /// session, bit for bit: a session longer than the scene it started
    /// from (play_gap.ron runs 360 frames) replays to its end.
    #[test]
    fn the_written_session_replays_whole_for_its_own_frames() {
        let mut v = level();
        let written_for = v.scene.frames;
        // the scene's own length, then more
        press(&mut v, Keys::default(), written_for + 40);
        press(&mut v, Keys::default(), 60);
        press(&mut v, Keys { right: true, ..Keys::default() }, 30);
        press(&mut v, Keys { up: true, ..Keys::default() }, 3);
        press(&mut v, Keys { left: true, down: true, ..Keys::default() }, 20);
        press(&mut v, Keys { release: true, ..Keys::default() }, 1);
        press(&mut v, Keys::default(), 10);
        let dir = std::env::temp_dir().join(format!("umirope-play-{}", std::process::id()));
        let path = dir.join("session.ron");
        v.write_session(&path).expect("writes");
        let scene = scene::load(&path).expect("the session is a scene");
        assert!(v.session().frame() > written_for);
        // the file says how long to run, as `umirope run` reads it
        let replay = run_scene::<umirope::Fx>(&scene, scene.frames).expect("runs");
        assert_eq!(replay.len(), v.session().frame() as usize + 1, "every state of the session, no more");
        let end = replay.last().expect("a state")[0].clone();
        let now = &v.session().snapshots()[0];
        assert_eq!((end.a_bits, end.b_bits, end.length_bits), (now.a_bits, now.b_bits, now.length_bits));
        let _ = std::fs::remove_dir_all(&dir);
    }

    /// The event listing in docs/PLAY.md is what `umirope run play_gap.ron
    /// --events -` prints.
    #[test]
    fn the_documented_events_are_the_runs() {
        let scene = default_level().expect("loads").1;
        let mut sim = umirope_harness::sim::Sim::new::<umirope::Fx>(&scene).expect("builds");
        for _ in 0..scene.frames {
            sim.step().expect("steps");
        }
        let mut rows = vec![crate::cli::EVENTS_HEADER.to_string()];
        rows.extend(sim.ropes()[0].wrap_log().iter().map(|e| crate::cli::event_row(0, e)));
        let doc = std::fs::read_to_string(scene::workspace_root().join("docs/PLAY.md")).expect("docs/PLAY.md");
        let block = doc.split("```text\n").nth(1).and_then(|b| b.split("```").next()).expect("a text block");
        assert_eq!(block.lines().collect::<Vec<_>>(), rows);
    }

    /// The play mode's strip fits its window in every scene it can play,
    /// in each state of the line, and at its widest.
    #[test]
    fn the_play_strip_fits_every_scenes_window() {
        for path in scene::asset_scenes().expect("scenes") {
            let name = path.file_name().unwrap().to_string_lossy().into_owned();
            let s = scene::load(&path).expect("loads");
            if !s.effects.contains(&umirope_harness::spec::Effect::Wrap) {
                continue; // play needs a level to hook on
            }
            let Ok(mut v) = PlayViewer::new(s) else { continue };
            let check = |v: &PlayViewer, when: &str| {
                crate::window::tests::assert_text_fits(
                    &format!("{name} {when}"),
                    v.size(),
                    &v.text_boxes(),
                    &[],
                    &v.strip_groups(),
                );
                assert_eq!((v.render().width, v.render().height), v.size());
            };
            check(&v, "at the start");
            press(&mut v, Keys { release: true, ..Keys::default() }, 1);
            check(&v, "let go");
            press(&mut v, Keys { throw: true, ..Keys::default() }, 1);
            check(&v, "thrown");
            press(&mut v, Keys::default(), 40);
            v.set_paused(true);
            check(&v, "later, paused");
        }
    }

    /// A line let go holds nothing: the strip shows no stretch for it (it
    /// showed measured − set, −104 px, for the line stowed at the hand).
    #[test]
    fn a_line_let_go_shows_no_stretch() {
        let mut v = level();
        press(&mut v, Keys { release: true, ..Keys::default() }, 1);
        press(&mut v, Keys::default(), 5);
        let line = v.status_line();
        assert!(line.contains("let go") && line.contains("stretch none (no hook)"), "{line}");
        assert!(!line.contains("stretch -") && !line.contains("stretch +"), "{line}");
        press(&mut v, Keys { throw: true, ..Keys::default() }, 1);
        press(&mut v, Keys::default(), 30);
        assert!(v.status_line().contains("stretch +") || v.status_line().contains("stretch -"), "{}", v.status_line());
    }

    #[test]
    fn the_pointer_maps_into_the_level() {
        let v = level();
        // 640 × 400 px for 320 × 200 world px: twice
        assert_eq!(v.world_of([100.0, 60.0]), Some([50.0, 30.0]));
        assert_eq!(v.world_of([-1.0, 60.0]), None);
    }
}
