//! The `umirope` command line, shared by the `umirope` binary and the
//! workspace's default `cargo run --release`.
//!
//! ```text
//! umirope                         compare the built-in seed_grid.ron, and write
//!                                 ./out/seed_grid.png (2×2, labelled) and ./out/seed_grid.gif
//! umirope run SCENE [--frames N] [--trace FILE.csv] [--png FILE] [--gif FILE] [--events FILE.csv]
//! umirope compare SCENE [--frames N]
//! umirope report [--out DIR] [--quick] [--plots-from RUN.json]
//! umirope view [SCENE] [--play] [--paused] [--pause-at FRAME] [--quit-after FRAMES]
//! ```
//!
//! A SCENE is a path relative to the current folder; a bare file name with
//! no such file there is the built-in scene of that name ([`crate::builtin`]:
//! every scene of `assets/scenes/`, embedded), so the installed binary works
//! from any folder. Nothing is read from, or written to, the checkout it was
//! built in: `./out` is the current folder's.
//!
//! With `-` for `--trace` or `--events` the CSV is standard output and the
//! run's summary goes to standard error.
//!
//! `report` writes JSON, Markdown and plots to `--out` (default
//! `./out/report/`); `view`, the desktop viewer, is built with the crate's
//! default feature `viewer`.
//!
//! Errors print `error: …` to stderr and exit with code 2; nothing panics.
//! Outputs are checked before a run starts (never the input, never two on
//! one file) and written to what was named: a regular file whole or not at
//! all (a temporary sibling renamed over it), a device or FIFO straight,
//! `-` to standard output ([`crate::output`]).

use std::ffi::OsString;
use std::fmt;
use std::fs;
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand};

use umirope_harness::backend::{Snapshot, WrapKind, WrapLog, wrapping};
use umirope_harness::error::BuildError;
use umirope_harness::measure::compare::compare;
use umirope_harness::scene::{self, MAX_FRAMES};
use umirope_harness::sim::Sim;
use umirope_harness::spec::Scene;

pub use crate::error::{CliError, EXIT_ERROR};
use crate::output::{self, Sink, Target};
use crate::render;

/// The most pictures an animated GIF holds; longer runs skip frames.
pub const GIF_MAX_PICTURES: u32 = 120;

#[derive(Debug, Parser)]
#[command(
    name = "umirope",
    version,
    about = "Run, compare and draw umirope scenes (16.16 fixed-point ropes).",
    long_about = "Run, compare and draw umirope scenes (16.16 fixed-point ropes).\n\n\
                  With no subcommand: compare the built-in seed_grid.ron against the f64 \
                  reference and write ./out/seed_grid.png and ./out/seed_grid.gif (in the current folder).",
    after_help = crate::builtin::help()
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Run a scene on the 16.16 core: a summary, and optionally a CSV trace
    /// and pictures.
    Run(RunArgs),
    /// Compare the 16.16 core against the f64 reference, per rope.
    Compare(CompareArgs),
    /// Time, count and compare every variant; write JSON, Markdown and
    /// plots to ./out/report/ (run it from a release build).
    Report(crate::report::ReportArgs),
    /// Open the desktop viewer on a scene (default: the seed's 2×2 grid).
    #[cfg(feature = "viewer")]
    View(crate::viewer::ViewArgs),
}

#[derive(Debug, Args)]
struct RunArgs {
    /// The scene file (RON), relative to the current folder; with no such
    /// file, a bare name (`wrap_post.ron`) is the built-in scene of that name.
    scene: PathBuf,
    /// Frames to run, overriding the scene's `frames`.
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=i64::from(MAX_FRAMES)))]
    frames: Option<u32>,
    /// Write a CSV trace: one row per rope per state, raw 16.16 bits and px
    /// (`-`: standard output).
    #[arg(long, value_name = "FILE.csv")]
    trace: Option<PathBuf>,
    /// Write a picture of the last state (PNG).
    #[arg(long, value_name = "FILE")]
    png: Option<PathBuf>,
    /// Write the run as an animated GIF.
    #[arg(long, value_name = "FILE")]
    gif: Option<PathBuf>,
    /// Write every wrap event (wrap, unwrap, refusal, budget stop) as CSV
    /// (`-`: standard output).
    #[arg(long, value_name = "FILE.csv")]
    events: Option<PathBuf>,
}

#[derive(Debug, Args)]
struct CompareArgs {
    /// The scene file (RON), relative to the current folder; with no such
    /// file, a bare name (`wrap_post.ron`) is the built-in scene of that name.
    scene: PathBuf,
    /// Frames to run, overriding the scene's `frames`.
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=i64::from(MAX_FRAMES)))]
    frames: Option<u32>,
}

/// Runs the CLI on `args` (the first is the program name), printing to
/// stdout and stderr, and returns the process exit code.
pub fn main_with_args<I, T>(args: I) -> ExitCode
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let stdout = io::stdout();
    let stderr = io::stderr();
    ExitCode::from(run_with_args(args, &mut stdout.lock(), &mut stderr.lock()))
}

/// [`main_with_args`] with the output streams given: what tests drive.
/// Returns the exit code (0, or [`EXIT_ERROR`]).
pub fn run_with_args<I, T>(args: I, out: &mut dyn Write, err: &mut dyn Write) -> u8
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) => {
            // --help and --version are not errors
            let code = if e.use_stderr() { EXIT_ERROR } else { 0 };
            let text = e.render().to_string();
            // a closed pipe is no reason to panic
            let _ = if e.use_stderr() { err.write_all(text.as_bytes()) } else { out.write_all(text.as_bytes()) };
            return code;
        }
    };
    let result = match cli.command {
        None => default_run(out),
        Some(Command::Run(a)) => run_cmd(&a, out, err),
        Some(Command::Compare(a)) => compare_cmd(&a, out),
        Some(Command::Report(a)) => crate::report::main(&a, out),
        #[cfg(feature = "viewer")]
        Some(Command::View(a)) => return crate::viewer::main(&a, out, err),
    };
    match result {
        Ok(()) => 0,
        Err(e) => {
            let _ = writeln!(err, "error: {e}");
            EXIT_ERROR
        }
    }
}

/// Printing to a closed stdout (`umirope … | head`) ends the output, not
/// the program: the files are what matter.
fn say(out: &mut dyn Write, text: fmt::Arguments<'_>) {
    let _ = out.write_fmt(text);
}

fn build_err(path: &Path) -> impl Fn(BuildError) -> CliError + '_ {
    move |error| CliError::Build { path: path.to_path_buf(), error }
}

/// The default job: compare the seed grid, draw it, say where.
fn default_run(out: &mut dyn Write) -> Result<(), CliError> {
    let (path, s) = crate::builtin::named("seed_grid.ron")?;
    let c = compare::<umirope::Fx>(&s, s.frames).map_err(build_err(&path))?;
    say(out, format_args!("{c}\n"));
    // the current folder's, never the checkout the binary was built in
    let dir = PathBuf::from("out");
    fs::create_dir_all(&dir).map_err(|error| CliError::Write { path: dir.clone(), error })?;
    let png = dir.join("seed_grid.png");
    let gif = dir.join("seed_grid.gif");
    let outputs = Outputs::plan(&path, None, Some(&png), Some(&gif), None)?;
    simulate(&path, &s, s.frames, &outputs)?;
    say(out, format_args!("wrote {}\nwrote {}\n", png.display(), gif.display()));
    Ok(())
}

fn run_cmd(a: &RunArgs, out: &mut dyn Write, err: &mut dyn Write) -> Result<(), CliError> {
    // the outputs are checked before the scene is even read
    let outputs = Outputs::plan(&a.scene, a.trace.as_deref(), a.png.as_deref(), a.gif.as_deref(), a.events.as_deref())?;
    let (path, s) = crate::builtin::load(&a.scene)?;
    let frames = a.frames.unwrap_or(s.frames);
    let (last, logs) = simulate(&path, &s, frames, &outputs)?;
    // with a CSV on standard output, the summary goes to standard error
    let on_stdout = [&outputs.trace, &outputs.events].iter().any(|t| **t == Some(Target::Stdout));
    let out: &mut dyn Write = if on_stdout { err } else { out };
    let title = if s.title.is_empty() { "scene".to_string() } else { scene::printable(&s.title) };
    say(out, format_args!("{title}: {frames} frames on the 16.16 core\n"));
    for (i, (spec, snap)) in s.ropes.iter().zip(&last).enumerate() {
        say(
            out,
            format_args!(
                "rope {i} {:?}: A ({:.4}, {:.4})  B ({:.4}, {:.4})  L {:.4}  measured {:.4}  excess {:+.6} px\n",
                spec.name,
                snap.a[0],
                snap.a[1],
                snap.b[0],
                snap.b[1],
                snap.length,
                snap.measured,
                snap.measured - snap.length
            ),
        );
    }
    if wrapping::wraps(&s) {
        for (i, log) in logs.iter().enumerate() {
            say(out, format_args!("{}\n", wrap_summary(i, log)));
        }
    }
    for (what, p) in [("trace", &a.trace), ("png", &a.png), ("gif", &a.gif), ("events", &a.events)] {
        if let Some(p) = p {
            say(out, format_args!("wrote {what} {}\n", p.display()));
        }
    }
    Ok(())
}

fn compare_cmd(a: &CompareArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let (path, s) = crate::builtin::load(&a.scene)?;
    if !s.input.is_empty() {
        let name = a.scene.display();
        return Err(CliError::Unsupported {
            path,
            reason: format!(
                "compare cannot check a scene with an input track ({} entries of play verbs: throw, pump, reel, \
                 release), because the f64 reference has no play verbs; run it on the 16.16 core with `umirope \
                 run {name}`, or compare a copy of the scene without its `input`",
                s.input.len()
            ),
        });
    }
    let frames = a.frames.unwrap_or(s.frames);
    let c = compare::<umirope::Fx>(&s, frames).map_err(build_err(&path))?;
    say(out, format_args!("{c}"));
    Ok(())
}

/// Rope `i`'s wrap summary line; the refusal note only when the deque
/// refused a corner.
#[must_use]
pub fn wrap_summary(i: usize, log: &[WrapLog]) -> String {
    let n = |k: WrapKind| log.iter().filter(|e| e.kind == k).count();
    let refused = match n(WrapKind::Refused) {
        0 => "0 refused".to_string(),
        r => format!("{r} refused (deque full: the rope may cross a corner)"),
    };
    format!(
        "rope {i} wrapping: {} wraps, {} unwraps, {refused}, {} budget stops, {} hooked",
        n(WrapKind::Wrapped),
        n(WrapKind::Unwrapped),
        n(WrapKind::Budget),
        n(WrapKind::Hooked)
    )
}

/// The trace's header.
pub const TRACE_HEADER: &str = "frame,rope,ax_bits,ay_bits,bx_bits,by_bits,length_bits,measured_bits,\
                                ax_px,ay_px,bx_px,by_px,length_px,measured_px";

/// One trace row: state `frame`, rope `rope` (raw 16.16 bits, then px;
/// px are exact decimal renderings of the 16.16 values).
#[must_use]
pub fn trace_row(frame: u32, rope: usize, s: &Snapshot) -> String {
    let bits = |b: Option<i32>| b.map_or_else(String::new, |b| b.to_string());
    let [ax, ay] = s.a_bits.map_or([None, None], |v| [Some(v[0]), Some(v[1])]);
    let [bx, by] = s.b_bits.map_or([None, None], |v| [Some(v[0]), Some(v[1])]);
    format!(
        "{frame},{rope},{},{},{},{},{},{},{},{},{},{},{},{}",
        bits(ax),
        bits(ay),
        bits(bx),
        bits(by),
        bits(s.length_bits),
        bits(s.measured_bits),
        s.a[0],
        s.a[1],
        s.b[0],
        s.b[1],
        s.length,
        s.measured
    )
}

/// Where a run writes: each output checked and resolved before it starts.
#[derive(Debug, Default)]
struct Outputs {
    trace: Option<Target>,
    png: Option<Target>,
    gif: Option<Target>,
    events: Option<Target>,
}

impl Outputs {
    /// Checks the outputs named for a run of `scene` ([`output::plan`]).
    fn plan(
        scene: &Path,
        trace: Option<&Path>,
        png: Option<&Path>,
        gif: Option<&Path>,
        events: Option<&Path>,
    ) -> Result<Self, CliError> {
        let named: Vec<(&'static str, &Path)> =
            [("--trace", trace), ("--png", png), ("--gif", gif), ("--events", events)]
                .into_iter()
                .filter_map(|(f, p)| Some((f, p?)))
                .collect();
        let mut planned = output::plan(scene, &named)?.into_iter();
        let mut take = |p: Option<&Path>| p.and_then(|_| planned.next());
        Ok(Self { trace: take(trace), png: take(png), gif: take(gif), events: take(events) })
    }
}

/// A GIF of a `frames`-frame run has a picture of every `every`-th state
/// and of the last: `ceil(frames / every) + 1` pictures, at most
/// [`GIF_MAX_PICTURES`]. `every` is a multiple of 3 frames (5/100 s at
/// 60 Hz), so the GIF's delay is exact.
#[must_use]
pub fn gif_every(frames: u32) -> u32 {
    frames.div_ceil(GIF_MAX_PICTURES - 1).div_ceil(3).max(1) * 3
}

/// Runs `s` for `frames` frames on the 16.16 core, streaming the trace and
/// the GIF's pictures as it goes (memory does not grow with the run);
/// returns the last state. Every file is written whole or not at all.
fn simulate(
    path: &Path,
    s: &Scene,
    frames: u32,
    out: &Outputs,
) -> Result<(Vec<Snapshot>, Vec<Vec<WrapLog>>), CliError> {
    let fail = |t: &Target| {
        let path = t.path().to_path_buf();
        move |error| CliError::Write { path, error }
    };
    let mut sim = Sim::new::<umirope::Fx>(s).map_err(build_err(path))?;
    let mut trace = match &out.trace {
        Some(t) => Some((t.create().map_err(fail(t))?, t)),
        None => None,
    };
    let every = gif_every(frames);
    let labels: Vec<String> = Vec::new();
    let mut snaps = sim.snapshots();
    let mut gif = match &out.gif {
        Some(t) => {
            let first = render::draw(s, &snaps, &labels, 0);
            let delay = u16::try_from(every / 3 * 5).unwrap_or(u16::MAX);
            let sink = t.create().map_err(fail(t))?;
            Some((render::GifStream::new(sink, first.width, first.height, delay).map_err(fail(t))?, t))
        }
        None => None,
    };
    loop {
        let f = sim.frame();
        if let Some((w, t)) = &mut trace {
            if f == 0 {
                writeln!(w, "{TRACE_HEADER}").map_err(fail(t))?;
            }
            for (i, snap) in snaps.iter().enumerate() {
                writeln!(w, "{}", trace_row(f, i, snap)).map_err(fail(t))?;
            }
        }
        if let Some((g, t)) = &mut gif
            && (f % every == 0 || f == frames)
        {
            g.push(&render::draw(s, &snaps, &labels, f)).map_err(fail(t))?;
        }
        if f == frames {
            break;
        }
        sim.step().map_err(build_err(path))?;
        snaps = sim.snapshots();
    }
    if let Some((w, t)) = trace {
        w.commit().map_err(fail(t))?;
    }
    if let Some(t) = &out.png {
        let canvas = render::draw(s, &snaps, &labels, frames);
        output::write_with(t, |w| render::encode_png(w, &canvas)).map_err(fail(t))?;
    }
    if let Some((g, t)) = gif {
        g.finish().and_then(Sink::commit).map_err(fail(t))?;
    }
    let logs: Vec<Vec<WrapLog>> = sim.ropes().iter().map(|r| r.wrap_log().to_vec()).collect();
    if let Some(t) = &out.events {
        output::write_with(t, |w| {
            writeln!(w, "{EVENTS_HEADER}")?;
            for (i, log) in logs.iter().enumerate() {
                for e in log {
                    writeln!(w, "{}", event_row(i, e))?;
                }
            }
            Ok(())
        })
        .map_err(fail(t))?;
    }
    Ok((snaps, logs))
}

/// The event log's header.
pub const EVENTS_HEADER: &str = "frame,rope,side,event,corner_x_px,corner_y_px";

/// One event row: the frame it happened in (0-based), the rope, the end
/// (`A`/`B`), what happened, and the corner (empty for a budget stop).
#[must_use]
pub fn event_row(rope: usize, e: &WrapLog) -> String {
    let side = match e.side {
        umirope::Side::A => "A",
        umirope::Side::B => "B",
    };
    let kind = match e.kind {
        WrapKind::Wrapped => "wrapped",
        WrapKind::Unwrapped => "unwrapped",
        WrapKind::Refused => "refused",
        WrapKind::Budget => "budget",
        WrapKind::Hooked => "hooked",
        WrapKind::PulledBack => "pulled back",
    };
    let c = |x: f64| if x.is_finite() { x.to_string() } else { String::new() };
    format!("{},{rope},{side},{kind},{},{}", e.frame, c(e.corner[0]), c(e.corner[1]))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cli(args: &[&str]) -> (u8, String, String) {
        let (mut out, mut err) = (Vec::new(), Vec::new());
        let code = run_with_args(std::iter::once("umirope").chain(args.iter().copied()), &mut out, &mut err);
        (code, String::from_utf8_lossy(&out).into_owned(), String::from_utf8_lossy(&err).into_owned())
    }

    fn tmp_dir(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("umirope-cli-{name}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&d);
        fs::create_dir_all(&d).unwrap();
        d
    }

    fn asset(name: &str) -> String {
        scene::scenes_dir().join(name).to_string_lossy().into_owned()
    }

    /// The synopsis lines (`umirope …`) of the first ```text block of `text`
    /// that has any (a doc comment's `//! ` prefix taken off).
    fn synopsis(text: &str) -> Vec<String> {
        let lines: Vec<&str> = text.lines().map(|l| l.strip_prefix("//!").map_or(l, str::trim_start)).collect();
        let mut at = 0;
        while let Some(open) = lines[at..].iter().position(|l| l.trim() == "```text") {
            let start = at + open + 1;
            let end = start + lines[start..].iter().position(|l| l.trim() == "```").expect("the block's end");
            let found: Vec<String> =
                lines[start..end].iter().filter(|l| l.starts_with("umirope")).map(|l| (*l).to_string()).collect();
            if !found.is_empty() {
                return found;
            }
            at = end + 1;
        }
        panic!("no ```text block with a synopsis")
    }

    /// The synopsis of this module's doc and of docs/SCENES.md is the
    /// command clap parses: a line per subcommand, every long flag and
    /// positional of it in its line, and no flag clap does not know.
    #[cfg(feature = "viewer")]
    #[test]
    fn the_synopsis_is_the_command_line_clap_parses() {
        use clap::CommandFactory;
        let scenes_md = fs::read_to_string(scene::workspace_root().join("docs/SCENES.md")).expect("docs/SCENES.md");
        let cmd = Cli::command();
        for (doc, lines) in [("cli.rs", synopsis(include_str!("cli.rs"))), ("docs/SCENES.md", synopsis(&scenes_md))] {
            let line_of = |name: &str| {
                let head = format!("umirope {name} ");
                lines.iter().find(|l| l.starts_with(&head) || **l == head.trim_end()).cloned()
            };
            // the bare command: `umirope`, then its description after a gap
            assert!(
                lines.iter().any(|l| l == "umirope" || l.starts_with("umirope  ")),
                "{doc}: the bare `umirope` line"
            );
            for sub in cmd.get_subcommands() {
                let name = sub.get_name();
                let line = line_of(name).unwrap_or_else(|| panic!("{doc}: no synopsis line for `umirope {name}`"));
                let words: Vec<&str> =
                    line.split_whitespace().map(|w| w.trim_matches(|c| c == '[' || c == ']')).collect();
                for arg in sub.get_arguments().filter(|a| !matches!(a.get_id().as_str(), "help" | "version")) {
                    if let Some(long) = arg.get_long() {
                        let flag = format!("--{long}");
                        assert!(words.contains(&flag.as_str()), "{doc}: `umirope {name}` lacks {flag}: {line}");
                    } else {
                        let value = arg
                            .get_value_names()
                            .and_then(|v| v.first())
                            .map_or_else(|| arg.get_id().as_str().to_uppercase(), ToString::to_string);
                        assert!(words.contains(&value.as_str()), "{doc}: `umirope {name}` lacks {value}: {line}");
                    }
                }
                for w in words.iter().filter(|w| w.starts_with("--")) {
                    assert!(
                        sub.get_arguments().any(|a| a.get_long() == Some(&w[2..])),
                        "{doc}: `umirope {name}` has no {w}: {line}"
                    );
                }
            }
            for l in &lines {
                let sub = l.strip_prefix("umirope ").filter(|s| !s.starts_with(' '));
                if let Some(w) = sub.and_then(|s| s.split_whitespace().next()) {
                    assert!(cmd.find_subcommand(w).is_some(), "{doc}: `umirope {w}` is no subcommand: {l}");
                }
            }
        }
    }

    #[test]
    fn a_missing_scene_is_an_error_with_code_2() {
        let (code, out, err) = cli(&["run", "/nonexistent/x.ron"]);
        assert_eq!(code, EXIT_ERROR);
        assert!(out.is_empty());
        assert!(err.starts_with("error: /nonexistent/x.ron: not found"), "{err}");
        assert!(err.contains("seed_grid.ron") && err.ends_with("wrap_shared_corners.ron\n"), "{err}");
    }

    #[test]
    fn bad_arguments_are_code_2_and_help_is_not() {
        assert_eq!(cli(&["run"]).0, EXIT_ERROR);
        assert_eq!(cli(&["run", "x.ron", "--frames", "0"]).0, EXIT_ERROR);
        assert_eq!(cli(&["frobnicate"]).0, EXIT_ERROR);
        let (code, out, _) = cli(&["--help"]);
        assert_eq!(code, 0);
        assert!(out.contains("compare"), "{out}");
    }

    #[test]
    fn run_writes_a_trace_with_a_header_and_a_row_per_rope_per_state() {
        let d = tmp_dir("trace");
        let trace = d.join("t.csv");
        let (code, out, err) =
            cli(&["run", &asset("seed_grid.ron"), "--frames", "5", "--trace", &trace.to_string_lossy()]);
        assert_eq!(code, 0, "{err}");
        assert!(out.contains("wrote trace"), "{out}");
        let text = fs::read_to_string(&trace).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[0], TRACE_HEADER);
        assert_eq!(lines.len(), 1 + 6 * 4);
        assert!(lines[1].starts_with("0,0,"));
        assert!(lines[24].starts_with("5,3,"));
        // bits and px agree
        let cells: Vec<&str> = lines[24].split(',').collect();
        let bits: f64 = cells[4].parse().unwrap();
        let px: f64 = cells[10].parse().unwrap();
        assert_eq!(bits / 65536.0, px);
        // no temporary left behind
        assert_eq!(fs::read_dir(&d).unwrap().count(), 1);
        let _ = fs::remove_dir_all(&d);
    }

    #[test]
    fn a_failed_write_leaves_nothing_behind() {
        let d = tmp_dir("fail");
        // the trace's folder does not exist
        let trace = d.join("missing").join("t.csv");
        let (code, _, err) =
            cli(&["run", &asset("seed_grid.ron"), "--frames", "2", "--trace", &trace.to_string_lossy()]);
        assert_eq!(code, EXIT_ERROR);
        // refused before the run, naming the option and why
        assert!(err.starts_with("error: --trace ") && err.contains("folder does not exist"), "{err}");
        assert_eq!(fs::read_dir(&d).unwrap().count(), 0);
        let _ = fs::remove_dir_all(&d);
    }

    #[test]
    fn a_bad_scene_names_file_line_and_field() {
        let d = tmp_dir("bad");
        let p = d.join("bad.ron");
        fs::write(&p, "(\n  effects: [],\n  ropes: [(a: (pos: (0, 0)), b: (pos: (1, \"x\")), length: 1)],\n)\n")
            .unwrap();
        let (code, _, err) = cli(&["compare", &p.to_string_lossy()]);
        assert_eq!(code, EXIT_ERROR);
        assert!(err.contains("bad.ron:3:"), "{err}");
        assert!(err.contains("ropes[0].b.pos[1]"), "{err}");
        let _ = fs::remove_dir_all(&d);
    }

    #[test]
    fn compare_prints_the_table() {
        let (code, out, err) = cli(&["compare", &asset("pendulum_small.ron"), "--frames", "30"]);
        assert_eq!(code, 0, "{err}");
        assert!(out.contains("| rope"), "{out}");
        assert!(out.contains("quantised"), "{out}");
    }

    /// `compare` on a play scene says what is wrong and what to run
    /// instead, not a range error on a field.
    #[test]
    fn compare_on_a_scene_with_an_input_track_says_what_to_do() {
        let (code, out, err) = cli(&["compare", &asset("play_gap.ron")]);
        assert_eq!(code, EXIT_ERROR);
        assert!(out.is_empty(), "{out}");
        assert!(err.contains("compare cannot check a scene with an input track"), "{err}");
        assert!(err.contains("`umirope run ") && err.contains("play_gap.ron`"), "{err}");
        assert!(!err.contains("out of range") && !err.contains("allowed"), "{err}");
    }

    /// A misspelt solve names every solve the scene format has.
    #[test]
    fn an_unknown_solve_names_the_allowed_solves() {
        let d = tmp_dir("solve");
        let p = d.join("s.ron");
        let text = fs::read_to_string(asset("pendulum_small.ron")).unwrap();
        assert!(text.contains("solve: Rigid"), "the scene names its solve");
        fs::write(&p, text.replacen("solve: Rigid", "solve: Rigd", 1)).unwrap();
        let (code, _, err) = cli(&["run", &p.to_string_lossy()]);
        assert_eq!(code, EXIT_ERROR);
        assert!(err.contains("field ropes[0].solve: unknown value `Rigd`"), "{err}");
        assert!(err.contains("allowed `Rigid`, `Arc`, `Fraction` or `Spring`"), "{err}");
        assert!(!err.contains("SolveSpec"), "the Rust type is no name of the scene's: {err}");
        let _ = fs::remove_dir_all(&d);
    }

    /// The refusal note is printed with a refusal, and only then.
    #[test]
    fn the_refused_note_only_when_something_was_refused() {
        let (code, out, err) = cli(&["run", &asset("wrap_post.ron")]);
        assert_eq!(code, 0, "{err}");
        assert!(out.contains("rope 0 wrapping: ") && out.contains(" 0 refused,"), "{out}");
        assert!(!out.contains("deque full"), "{out}");
        let e = |kind| WrapLog { frame: 3, side: umirope::Side::B, kind, corner: [1.0, 2.0] };
        let line = wrap_summary(0, &[e(WrapKind::Wrapped), e(WrapKind::Refused), e(WrapKind::Refused)]);
        assert!(
            line.contains("1 wraps") && line.contains("2 refused (deque full: the rope may cross a corner)"),
            "{line}"
        );
    }

    /// With the events on standard output the summary is on standard
    /// error: neither is lost, nor mixed into the other.
    #[test]
    fn with_events_on_stdout_the_summary_goes_to_stderr() {
        let (code, out, err) = cli(&["run", &asset("wrap_post.ron"), "--events", "-"]);
        assert_eq!(code, 0, "{err}");
        assert!(err.contains("frames on the 16.16 core") && err.contains("rope 0 wrapping: "), "{err}");
        assert!(!out.contains("frames on the 16.16 core"), "{out}");
    }

    /// The GIF holds at most [`GIF_MAX_PICTURES`] pictures, whatever the
    /// length, and every `every`-th state and the last.
    #[test]
    fn a_gif_has_at_most_the_promised_pictures() {
        for frames in [1, 2, 3, 4, 118, 119, 120, 121, 237, 238, 239, 357, 358, 360, 361, 1000, MAX_FRAMES] {
            let every = gif_every(frames);
            let pictures = frames.div_ceil(every) + 1;
            assert!(pictures <= GIF_MAX_PICTURES && every.is_multiple_of(3), "{frames} frames: {pictures} pictures");
        }
        let d = tmp_dir("gifcount");
        for frames in ["360", "7"] {
            let gif = d.join(format!("g{frames}.gif"));
            let (code, _, err) =
                cli(&["run", &asset("pendulum_small.ron"), "--frames", frames, "--gif", &gif.to_string_lossy()]);
            assert_eq!(code, 0, "{err}");
            let mut dec = gif::DecodeOptions::new().read_info(fs::File::open(&gif).unwrap()).unwrap();
            let mut n = 0;
            while dec.read_next_frame().unwrap().is_some() {
                n += 1;
            }
            let f: u32 = frames.parse().unwrap();
            assert!(n <= GIF_MAX_PICTURES, "{frames} frames: {n} pictures");
            assert_eq!(n, f.div_ceil(gif_every(f)) + 1, "{frames} frames");
        }
        let _ = fs::remove_dir_all(&d);
    }

    #[test]
    fn run_draws_png_and_gif() {
        let d = tmp_dir("pics");
        let (png, gif) = (d.join("a.png"), d.join("a.gif"));
        let (code, _, err) = cli(&[
            "run",
            &asset("umihara.ron"),
            "--frames",
            "30",
            "--png",
            &png.to_string_lossy(),
            "--gif",
            &gif.to_string_lossy(),
        ]);
        assert_eq!(code, 0, "{err}");
        assert!(fs::read(&png).unwrap().starts_with(b"\x89PNG"));
        assert!(fs::read(&gif).unwrap().starts_with(b"GIF89a"));
        let _ = fs::remove_dir_all(&d);
    }
}
