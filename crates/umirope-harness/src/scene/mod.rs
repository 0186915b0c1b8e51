//! Scene files: loading RON, validating every value against the core's
//! domain, quantising to 16.16, the list of asset scenes, and the reel
//! program.
//!
//! A scene is read in two passes, and either can fail with a
//! [`SceneError`] that names the file, line, column and field:
//!
//! 1. **Syntax and shape** ([`ron`] into [`Scene`]): malformed RON, an
//!    unknown or missing field, a value of the wrong type.
//! 2. **Range** ([`validate`]): every rope is built as a 16.16 core rope
//!    *and* as an f64 core rope with [`variant::build_all`](crate::variant::build_all), so a value is
//!    accepted exactly when the core accepts it (the core's own ranges, not
//!    a second copy of them here); then the frame count, the reel program's
//!    rope indices and rates, and the view.
//!
//! The field of an error is a path into the scene (`ropes[1].a.pos[0]`).
//! For syntax errors it is found by walking the RON text up to the error;
//! for range errors the same walk finds where the field was written (or
//! the nearest enclosing value, for a field left at its default).
//!
//! Scene files may write an `Option` without `Some(…)` (the RON
//! `implicit_some` extension is on): `rope: 1` and `rope: Some(1)` are the
//! same.

use std::fmt;
use std::path::{Path, PathBuf};

use ron::error::{Error as RonError, SpannedError};
use ron::extensions::Extensions;

use crate::error::BuildError;
use crate::spec::Scene;

mod locate;
mod quantise;
mod validate;

use locate::{Walk, line_col, offset_of};
pub use quantise::{quantise_shape, quantised};
pub use validate::{
    MAX_CUES, MAX_INPUT_FRAMES, MAX_INPUTS, MAX_ROPES, MAX_SHAPES, MAX_VERTICES, MAX_WAYPOINTS, validate,
};

/// The most frames a scene (or `--frames`) may ask for.
pub const MAX_FRAMES: u32 = 1_000_000;

/// The largest picture side, px.
pub const MAX_PICTURE: u32 = 4096;

/// Why a scene could not be loaded.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum SceneError {
    /// The file does not exist.
    NotFound {
        /// The file asked for.
        path: PathBuf,
    },
    /// The file exists but could not be read.
    Io {
        /// The file.
        path: PathBuf,
        /// What the operating system said.
        message: String,
    },
    /// Malformed RON, an unknown or missing field, or a value of the wrong
    /// type.
    Syntax {
        /// The file.
        path: PathBuf,
        /// 1-based line of the error.
        line: usize,
        /// 1-based column (in characters).
        column: usize,
        /// The field, as a path into the scene, where it can be told.
        field: Option<String>,
        /// What the parser said.
        message: String,
    },
    /// A value the core does not accept.
    OutOfRange {
        /// The file.
        path: PathBuf,
        /// Where the field (or its nearest enclosing value) is written;
        /// `None` if the scene does not write it at all.
        line: Option<usize>,
        /// The column of `line`.
        column: Option<usize>,
        /// The field, as a path into the scene.
        field: String,
        /// The allowed range or shape.
        allowed: String,
    },
}

impl SceneError {
    /// The file the error is about.
    #[must_use]
    pub fn path(&self) -> &Path {
        match self {
            Self::NotFound { path }
            | Self::Io { path, .. }
            | Self::Syntax { path, .. }
            | Self::OutOfRange { path, .. } => path,
        }
    }

    /// The field the error names, if any.
    #[must_use]
    pub fn field(&self) -> Option<&str> {
        match self {
            Self::Syntax { field, .. } => field.as_deref(),
            Self::OutOfRange { field, .. } => Some(field),
            Self::NotFound { .. } | Self::Io { .. } => None,
        }
    }

    /// `(line, column)`, if the error has a place in the file.
    #[must_use]
    pub fn position(&self) -> Option<(usize, usize)> {
        match self {
            Self::Syntax { line, column, .. } => Some((*line, *column)),
            Self::OutOfRange { line: Some(l), column: Some(c), .. } => Some((*l, *c)),
            _ => None,
        }
    }
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NotFound { path } => write!(f, "{}: not found", path.display()),
            Self::Io { path, message } => write!(f, "{}: {message}", path.display()),
            Self::Syntax { path, line, column, field, message } => {
                write!(f, "{}:{line}:{column}: ", path.display())?;
                if let Some(field) = field {
                    write!(f, "field {field}: ")?;
                }
                f.write_str(message)
            }
            Self::OutOfRange { path, line, column, field, allowed } => {
                write!(f, "{}", path.display())?;
                if let (Some(l), Some(c)) = (line, column) {
                    write!(f, ":{l}:{c}")?;
                }
                write!(f, ": field {field} is out of range: allowed {allowed}")
            }
        }
    }
}

impl std::error::Error for SceneError {}

/// Reads and validates the scene file at `path`.
///
/// # Errors
/// [`SceneError::NotFound`] if there is no such file, [`SceneError::Io`] if
/// it cannot be read, otherwise as [`parse`].
pub fn load(path: impl AsRef<Path>) -> Result<Scene, SceneError> {
    let path = path.as_ref();
    let bytes = std::fs::read(path).map_err(|e| match e.kind() {
        std::io::ErrorKind::NotFound => SceneError::NotFound { path: path.to_path_buf() },
        _ => SceneError::Io { path: path.to_path_buf(), message: e.to_string() },
    })?;
    match std::str::from_utf8(&bytes) {
        Ok(src) => parse(path, src),
        Err(e) => {
            let (line, column) = line_col(&bytes[..e.valid_up_to()]);
            Err(SceneError::Syntax {
                path: path.to_path_buf(),
                line,
                column,
                field: None,
                message: format!("not UTF-8: {e}"),
            })
        }
    }
}

/// Parses and validates scene text; `path` only names the source in errors.
/// This is the whole of [`load`] after the file is read, and never panics
/// on any input (the scene fuzz target drives it).
///
/// # Errors
/// [`SceneError::Syntax`] for malformed RON, an unknown or missing field or
/// a wrong type; [`SceneError::OutOfRange`] for a value the core rejects.
pub fn parse(path: impl AsRef<Path>, src: &str) -> Result<Scene, SceneError> {
    let path = path.as_ref();
    // a byte-order mark is not part of the text (editors on some systems write one)
    let src = src.strip_prefix('\u{feff}').unwrap_or(src);
    let options = ron::Options::default().with_default_extension(Extensions::IMPLICIT_SOME);
    let scene: Scene = options.from_str(src).map_err(|e| syntax_error(path, src, &e))?;
    validate(&scene).map_err(|e| range_error(path, src, e))?;
    Ok(scene)
}

/// The workspace root (where `Cargo.toml`, `assets/` and `out/` are), as
/// this crate was built.
#[must_use]
pub fn workspace_root() -> PathBuf {
    let raw = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    std::fs::canonicalize(&raw).unwrap_or(raw)
}

/// The folder of the asset scenes, `assets/scenes/` under the workspace root.
#[must_use]
pub fn scenes_dir() -> PathBuf {
    workspace_root().join("assets").join("scenes")
}

/// Every `*.ron` file in [`scenes_dir`], sorted by name.
///
/// # Errors
/// [`SceneError::NotFound`] / [`SceneError::Io`] if the folder cannot be read.
pub fn asset_scenes() -> Result<Vec<PathBuf>, SceneError> {
    let dir = scenes_dir();
    let entries = std::fs::read_dir(&dir).map_err(|e| match e.kind() {
        std::io::ErrorKind::NotFound => SceneError::NotFound { path: dir.clone() },
        _ => SceneError::Io { path: dir.clone(), message: e.to_string() },
    })?;
    let mut out = Vec::new();
    for entry in entries {
        let entry = entry.map_err(|e| SceneError::Io { path: dir.clone(), message: e.to_string() })?;
        let path = entry.path();
        if path.extension().is_some_and(|x| x == "ron") && path.is_file() {
            out.push(path);
        }
    }
    out.sort();
    Ok(out)
}

// ---------------------------------------------------------------------------
// Error places: which field is at a place in the text, and where a field is.

fn syntax_error(path: &Path, src: &str, e: &SpannedError) -> SceneError {
    let at = offset_of(src, e.span.start);
    let walk = Walk::run(src, Some(at));
    let join =
        |name: &str| if walk.container.is_empty() { name.to_string() } else { format!("{}.{name}", walk.container) };
    let field = match &e.code {
        RonError::MissingStructField { field, .. } | RonError::DuplicateStructField { field, .. } => Some(join(field)),
        RonError::NoSuchStructField { found, .. } => Some(join(found)),
        _ => Some(walk.value).filter(|v| !v.is_empty()),
    };
    // `frames: 10.0`: RON reads the integer 10, then trips on `.0`
    let message = match &e.code {
        RonError::ExpectedComma if src[at..].starts_with('.') && src[..at].ends_with(|c: char| c.is_ascii_digit()) => {
            "a whole number is expected here (no decimal point)".to_string()
        }
        // the allowed names are the enum's own (serde's list), without the
        // Rust type's name
        RonError::NoSuchEnumVariant { expected, found, .. } => {
            let quoted: Vec<String> = expected.iter().map(|v| format!("`{v}`")).collect();
            let allowed = match quoted.split_last() {
                None => "none".to_string(),
                Some((last, [])) => last.clone(),
                Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
            };
            format!("unknown value `{found}`: allowed {allowed}")
        }
        other => other.to_string(),
    };
    SceneError::Syntax { path: path.to_path_buf(), line: e.span.start.line, column: e.span.start.col, field, message }
}

/// A core field name, as [`BuildError::core`] prefixes it,
/// spelled as the scene's path to the value (`ropes[0].b.pos.y` →
/// `ropes[0].b.pos[1]`, `ropes[2].gravity.x` → `gravity[0]`), with the
/// allowed range reworded where the scene writes the value differently
/// (`prev = pos − vel`).
fn scene_field(e: BuildError) -> BuildError {
    let BuildError { field, allowed } = e;
    // `ropes[i].` and the rest
    let (rope, rest) = match field.strip_prefix("ropes[").and_then(|r| r.split_once("].")) {
        Some((i, rest)) => (format!("ropes[{i}]."), rest.to_string()),
        None => return BuildError { field, allowed },
    };
    let xy = |s: &str| s.replace(".x", "[0]").replace(".y", "[1]");
    let (field, allowed) = if let Some(g) = rest.strip_prefix("gravity") {
        // gravity and friction are the scene's, not the rope's
        (format!("gravity{}", xy(g)), allowed)
    } else if rest == "friction" {
        (rest, allowed)
    } else if let Some((end, coord)) = rest.split_once(".prev.") {
        let coord = coord.split(' ').next().unwrap_or("");
        (format!("{rope}{end}.vel{}", xy(&format!(".{coord}"))), format!("pos − vel in {allowed}"))
    } else if rest == "solve.fraction" {
        (format!("{rope}solve.Fraction"), allowed)
    } else if let Some((at, what)) = rest.split_once(".point") {
        // `points[k].point.x`, `points[k].point (interior length)`
        let what = what.strip_prefix(' ').map_or_else(|| xy(what), |_| String::new());
        (format!("{rope}{at}{what}"), allowed)
    } else {
        (format!("{rope}{}", xy(&rest)), allowed)
    };
    // a core field that is a description, not a name (`points[0].measured
    // length`): the path is the value written, the description says why
    match field.rsplit_once('.') {
        Some((path, what)) if what.contains(' ') => {
            BuildError { field: path.to_string(), allowed: format!("{what}: {allowed}") }
        }
        _ => BuildError { field, allowed },
    }
}

/// `scene` as RON text that [`parse`] reads back as the same scene (a
/// recorded play session written out, say).
///
/// # Errors
/// The serializer's, which a scene of plain numbers does not give.
pub fn to_ron(scene: &Scene) -> Result<String, ron::Error> {
    ron::ser::to_string_pretty(scene, ron::ser::PrettyConfig::default())
}

/// `text` as it can go to a terminal or into a table: control characters
/// (newlines, escapes, tabs) written as Rust escapes, everything else as it is.
#[must_use]
pub fn printable(text: &str) -> String {
    text.chars().map(|c| if c.is_control() { c.escape_default().to_string() } else { c.to_string() }).collect()
}

fn range_error(path: &Path, src: &str, e: BuildError) -> SceneError {
    let e = scene_field(e);
    let places = Walk::run(src, None).places;
    // the field itself, else the nearest enclosing value written in the file
    let mut key = e.field.as_str();
    let place = loop {
        if let Some(&p) = places.get(key) {
            break Some(p);
        }
        match key.rfind(['.', '[']) {
            Some(cut) if cut > 0 => key = &key[..cut],
            _ => break None,
        }
    };
    SceneError::OutOfRange {
        path: path.to_path_buf(),
        line: place.map(|p| p.0),
        column: place.map(|p| p.1),
        field: e.field,
        allowed: e.allowed,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::backend;
    use crate::spec::{Effect, ReelSchedule, SolveSpec};

    const OK: &str = r#"(
        title: "t",
        frames: 10,
        effects: [Gravity, Friction, Solve, Reel],
        gravity: (0.0, 0.25),
        reel_program: [(frame: 2, rope: 0, rate: 1.0), (frame: 3, rate: -2.0)],
        ropes: [
            (
                a: (pos: (0.0, 0.0), locked: true),
                b: (pos: (30.0, 40.0)),
                length: 50.0,
                points: [(10.0, 10.0)],
                solve: Fraction(0.5),
                reel: (rate: 0.0, min: 10.0, max: 80.0),
            ),
        ],
    )"#;

    fn p() -> &'static Path {
        Path::new("test.ron")
    }

    #[test]
    fn a_good_scene_parses() {
        let s = parse(p(), OK).unwrap();
        assert_eq!(s.frames, 10);
        assert_eq!(s.reel_program[0].rope, Some(0));
        assert_eq!(s.ropes[0].solve, SolveSpec::Fraction(0.5));
        assert!(s.ropes[0].reel.is_some());
    }

    #[test]
    fn a_malformed_scene_names_line_column_and_field() {
        // line 7: a string where a number belongs
        let src = OK.replace("length: 50.0", "length: \"long\"");
        let e = parse(p(), &src).unwrap_err();
        let SceneError::Syntax { line, column, field, .. } = &e else { panic!("{e:?}") };
        assert_eq!(*line, 11, "{e}");
        assert!(*column > 1, "{e}");
        assert_eq!(field.as_deref(), Some("ropes[0].length"), "{e}");
        let text = e.to_string();
        assert!(text.starts_with("test.ron:11:"), "{text}");
        assert!(text.contains("ropes[0].length"), "{text}");
    }

    #[test]
    fn a_missing_bracket_names_its_line() {
        let src = OK.replace("b: (pos: (30.0, 40.0)),", "b: (pos: (30.0, 40.0),");
        let e = parse(p(), &src).unwrap_err();
        assert!(matches!(e, SceneError::Syntax { .. }), "{e:?}");
        assert!(e.position().is_some_and(|(l, _)| l >= 10), "{e}");
    }

    #[test]
    fn an_unknown_field_is_named_with_its_path() {
        let src = OK.replace("length: 50.0", "lenght: 50.0");
        let e = parse(p(), &src).unwrap_err();
        assert_eq!(e.field(), Some("ropes[0].lenght"), "{e}");
        assert_eq!(e.position().map(|x| x.0), Some(11), "{e}");
        assert!(e.to_string().contains("lenght"), "{e}");
    }

    #[test]
    fn a_missing_field_is_named_with_its_path() {
        let src = OK.replace("length: 50.0,", "");
        let e = parse(p(), &src).unwrap_err();
        assert_eq!(e.field(), Some("ropes[0].length"), "{e}");
    }

    #[test]
    fn a_wrong_variant_is_named_with_its_path() {
        let src = OK.replace("[Gravity, Friction, Solve, Reel]", "[Gravity, Gravty]");
        let e = parse(p(), &src).unwrap_err();
        assert_eq!(e.field(), Some("effects[1]"), "{e}");
        assert_eq!(e.position().map(|x| x.0), Some(4), "{e}");
    }

    #[test]
    fn an_out_of_range_value_names_the_field_and_range() {
        let src = OK.replace("b: (pos: (30.0, 40.0))", "b: (pos: (30.0, 40000.0))");
        let e = parse(p(), &src).unwrap_err();
        let SceneError::OutOfRange { field, allowed, line, .. } = &e else { panic!("{e:?}") };
        assert_eq!(field, "ropes[0].b.pos[1]");
        assert!(allowed.contains("32768"), "{allowed}");
        assert_eq!(*line, Some(10), "{e}");
        assert!(e.to_string().contains("allowed"), "{e}");

        // inside 16.16 but outside the core's domain
        let src = OK.replace("b: (pos: (30.0, 40.0))", "b: (pos: (30.0, 20000.0))");
        let e = parse(p(), &src).unwrap_err();
        assert_eq!(e.field(), Some("ropes[0].b.pos[1]"), "{e}");
        assert!(e.to_string().contains("(-16384, 16384)"), "{e}");
        assert_eq!(e.position().map(|x| x.0), Some(10), "{e}");
    }

    #[test]
    fn core_ranges_are_named() {
        let cases = [
            ("solve: Fraction(0.5)", "solve: Fraction(1.5)", "ropes[0].solve.Fraction", "(0, 1]"),
            ("length: 50.0", "length: -1.0", "ropes[0].length", "(0, 32767]"),
            ("gravity: (0.0, 0.25)", "gravity: (0.0, 100.0)", "gravity[1]", "[-64, 64]"),
            ("gravity: (0.0, 0.25),", "gravity: (0.0, 0.25), friction: 1.5,", "friction", "[0, 1]"),
            (
                "(pos: (30.0, 40.0))",
                "(pos: (30.0, 40.0), vel: (-16380.0, 0))",
                "ropes[0].b.vel[0]",
                "pos − vel in (-16384",
            ),
            ("points: [(10.0, 10.0)]", "points: [(10.0, 16385.0)]", "ropes[0].points[0][1]", "(-16384, 16384)"),
            ("frames: 10", "frames: 0", "frames", "[1, 1000000]"),
            ("frames: 10", "frames: 1000001", "frames", "[1, 1000000]"),
            ("rope: 0, rate: 1.0", "rope: 3, rate: 1.0", "reel_program[0].rope", "0..=0"),
            ("rate: -2.0", "rate: -300.0", "reel_program[1].rate", "[-256, 256]"),
        ];
        for (from, to, field, allowed) in cases {
            let src = OK.replace(from, to);
            assert_ne!(src, OK, "{from}");
            let e = parse(p(), &src).unwrap_err();
            let SceneError::OutOfRange { field: f, allowed: a, .. } = &e else { panic!("{e:?}") };
            assert_eq!(f, field, "{e}");
            assert!(a.contains(allowed), "{e}");
        }
    }

    #[test]
    fn scenery_and_drive_values_are_named() {
        let with = |scenery: &str, extra: &str| {
            OK.replace("reel_program:", &format!("scenery: [{scenery}], reel_program:"))
                .replace("solve: Fraction(0.5),", &format!("solve: Fraction(0.5), {extra}"))
        };
        let ok = with("Box(min: (50.0, 50.0), max: (60.0, 60.0))", "collision: Slide,");
        let s = parse(p(), &ok).unwrap();
        assert_eq!(s.scenery.len(), 1);
        assert_eq!(s.ropes[0].collision, Some(crate::spec::CollisionSpec::Slide));
        let cases = [
            ("Box(min: (50.0, 50.0), max: (40.0, 60.0))", "", "scenery[0]", "min < max"),
            ("Box(min: (50.0, 50.0), max: (16385.0, 60.0))", "", "scenery[0].Box.max[0]", "16384 − 2⁻¹⁶"),
            ("Convex([(0.0, 0.0), (16384.0, 0.0), (20.0, 20.0)])", "", "scenery[0].Convex[1][0]", "16383.9999847"),
            ("Convex([(0.0, 0.0), (10.0, 0.0), (20.0, 0.0)])", "", "scenery[0]", "strictly convex"),
            ("Polyline(points: [(1.0, 1.0)])", "", "scenery[0]", "polyline"),
            (
                "Box(min: (50.0, 50.0), max: (60.0, 60.0))",
                "drive: (side: B, waypoints: [], frames_per_leg: 3),",
                "ropes[0].drive.waypoints",
                "at least one",
            ),
            (
                "Box(min: (50.0, 50.0), max: (60.0, 60.0))",
                "drive: (side: B, waypoints: [(0.0, 0.0)], frames_per_leg: 0),",
                "ropes[0].drive.frames_per_leg",
                "[1, 100000]",
            ),
        ];
        for (scenery, extra, field, allowed) in cases {
            let e = parse(p(), &with(scenery, extra)).unwrap_err();
            let SceneError::OutOfRange { field: f, allowed: a, .. } = &e else { panic!("{e:?}") };
            assert_eq!(f, field, "{e}");
            assert!(a.contains(allowed), "{e}");
        }
    }

    #[test]
    fn too_many_points_names_the_capacity() {
        let pts: Vec<String> = (0..=backend::CAPACITY).map(|k| format!("({k}.0, 1.0)")).collect();
        let src = OK.replace("points: [(10.0, 10.0)]", &format!("points: [{}]", pts.join(", ")));
        let e = parse(p(), &src).unwrap_err();
        assert!(e.to_string().contains(&format!("at most {}", backend::CAPACITY)), "{e}");
    }

    #[test]
    fn a_missing_file_says_not_found() {
        let e = load("/nonexistent/nowhere.ron").unwrap_err();
        assert_eq!(e, SceneError::NotFound { path: "/nonexistent/nowhere.ron".into() });
        assert_eq!(e.to_string(), "/nonexistent/nowhere.ron: not found");
    }

    #[test]
    fn every_asset_scene_loads() {
        let scenes = asset_scenes().unwrap();
        let names: Vec<String> =
            scenes.iter().filter_map(|p| p.file_name()).map(|n| n.to_string_lossy().into_owned()).collect();
        for want in ["seed_grid.ron", "seed_grid_bouncy.ron", "umihara.ron", "pendulum_small.ron", "pendulum_wide.ron"]
        {
            assert!(names.iter().any(|n| n == want), "{want} missing from {names:?}");
        }
        for path in scenes {
            let s = load(&path).unwrap_or_else(|e| panic!("{e}"));
            assert!(!s.title.is_empty(), "{}", path.display());
            // quantising twice changes nothing, and a quantised scene is valid
            let q = quantised(&s);
            assert_eq!(quantised(&q), q);
            validate(&q).unwrap();
        }
    }

    #[test]
    fn the_readme_example_is_a_valid_scene() {
        let readme = std::fs::read_to_string(workspace_root().join("README.md")).unwrap();
        let section = readme.split("## Scene files").nth(1).expect("README has a Scene files section");
        let example = section.split("```ron\n").nth(1).and_then(|s| s.split("```").next()).unwrap();
        let s = parse("README.md", example).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(s.ropes.len(), 1);
    }

    #[test]
    fn implicit_and_explicit_some_agree() {
        let a = parse(p(), OK).unwrap();
        let b = parse(p(), &OK.replace("rope: 0,", "rope: Some(0),")).unwrap();
        assert_eq!(a, b);
    }

    #[test]
    fn reel_cues_expand_and_follow_the_effect() {
        let s = parse(p(), OK).unwrap();
        assert_eq!(ReelSchedule::new(&s).at(&s, 2).collect::<Vec<_>>(), [(0, 1.0)]);
        assert_eq!(ReelSchedule::new(&s).at(&s, 3).collect::<Vec<_>>(), [(0, -2.0)]);
        assert_eq!(ReelSchedule::new(&s).at(&s, 4).count(), 0);
        let mut off = s.clone();
        off.effects.retain(|e| *e != Effect::Reel);
        assert_eq!(ReelSchedule::new(&off).at(&off, 2).count(), 0);
    }

    #[test]
    fn regression_a_byte_order_mark_is_not_a_syntax_error() {
        let s = parse(p(), &format!("\u{feff}{OK}")).unwrap();
        assert_eq!(s.frames, 10);
    }

    #[test]
    fn regression_a_decimal_frame_count_says_a_whole_number_is_expected() {
        let e = parse(p(), &OK.replace("frames: 10,", "frames: 10.0,")).unwrap_err();
        let text = e.to_string();
        assert!(text.contains("field frames") && text.contains("whole number"), "{text}");
    }

    #[test]
    fn regression_a_value_that_rounds_to_zero_in_16_16_says_so() {
        for (from, to, field) in [
            ("length: 50.0", "length: 1e-300", "ropes[0].length"),
            ("solve: Fraction(0.5)", "solve: Fraction(0.000001)", "ropes[0].solve.Fraction"),
        ] {
            let e = parse(p(), &OK.replace(from, to)).unwrap_err();
            let SceneError::OutOfRange { field: f, allowed, .. } = &e else { panic!("{e:?}") };
            assert_eq!(f, field, "{e}");
            assert!(allowed.contains("rounds to 0 in 16.16"), "{e}");
        }
    }

    #[test]
    fn regression_a_point_that_makes_the_rope_too_long_is_named_by_its_path() {
        let src = OK.replace("points: [(10.0, 10.0)]", "points: [(16000.0, 16000.0), (-16000.0, -16000.0)]");
        let e = parse(p(), &src).unwrap_err();
        let SceneError::OutOfRange { field, allowed, .. } = &e else { panic!("{e:?}") };
        assert!(!field.contains(' '), "a field path, not a description: {e}");
        assert!(field.starts_with("ropes[0].points"), "{e}");
        assert!(allowed.contains("32767"), "{e}");
    }

    /// `OK` with an input track.
    fn with_input(track: &str) -> String {
        OK.replace("reel_program:", &format!("input: [{track}], reel_program:"))
    }

    #[test]
    fn an_input_track_parses_with_its_defaults() {
        let s = parse(
            p(),
            &with_input(
                "(frame: 3, verb: Push((0.5, -1.0))), (frame: 4, frames: 10, rope: 0, side: A, \
                 verb: Pump(input: -1, strength: 0.0625)), (frame: 5, verb: Reel(-8.0)), (frame: 6, verb: Release), \
                 (frame: 7, side: A, verb: Throw(vel: (3.0, -9.0), length: 60.0))",
            ),
        )
        .unwrap();
        assert_eq!(s.input.len(), 5);
        assert_eq!((s.input[0].frames, s.input[0].rope, s.input[0].side), (1, 0, crate::spec::SideSpec::B));
        assert_eq!(s.input[1].verb, crate::spec::VerbSpec::Pump { input: -1, strength: 0.0625 });
        // the schedule holds each entry on every frame it is held, in file order
        let sched = crate::spec::InputSchedule::new(&s);
        let at = |f| sched.at(&s, f).map(|e| e.frame).collect::<Vec<_>>();
        assert_eq!((at(3), at(5), at(13), at(14)), (vec![3], vec![4, 5], vec![4], vec![]));
    }

    #[test]
    fn input_values_are_named_with_their_range() {
        let cases = [
            ("(frame: 1, rope: 1, verb: Release)", "input[0].rope", "0..=0"),
            ("(frame: 1, frames: 0, verb: Release)", "input[0].frames", "[1, 1000000]"),
            ("(frame: 1000000, verb: Release)", "input[0].frame", "[0, 1000000)"),
            ("(frame: 1, verb: Push((65.0, 0.0)))", "input[0].verb.Push[0]", "[-64, 64]"),
            ("(frame: 1, verb: Pump(input: 2, strength: 0.1))", "input[0].verb.Pump.input", "-1, 0 or 1"),
            ("(frame: 1, verb: Pump(input: 1, strength: 33.0))", "input[0].verb.Pump.strength", "[0, 32]"),
            ("(frame: 1, verb: Reel(300.0))", "input[0].verb.Reel", "[-256, 256]"),
            ("(frame: 1, verb: Throw(vel: (0.0, -300.0), length: 50.0))", "input[0].verb.Throw.vel[1]", "[-256, 256]"),
            ("(frame: 1, verb: Throw(vel: (0.0, -3.0), length: 90.0))", "input[0].verb.Throw.length", "[10, 80]"),
            ("(frame: 1, verb: Release), (frame: 2, verb: Push((0.0, 1e400)))", "input[1].verb.Push[1]", "[-64, 64]"),
        ];
        for (track, field, allowed) in cases {
            let e = parse(p(), &with_input(track)).unwrap_err();
            let SceneError::OutOfRange { field: f, allowed: a, .. } = &e else { panic!("{track}: {e:?}") };
            assert_eq!(f, field, "{e}");
            assert!(a.contains(allowed), "{e}");
        }
        // a verb that needs an effect the scene does not list
        let no_reel = with_input("(frame: 1, verb: Reel(1.0))").replace("Solve, Reel]", "Solve]");
        let e = parse(p(), &no_reel).unwrap_err();
        assert!(e.to_string().contains("Reel in `effects`"), "{e}");
        let no_solve =
            with_input("(frame: 1, verb: Throw(vel: (1.0, 1.0), length: 50.0))").replace("Solve, Reel]", "Reel]");
        let e = parse(p(), &no_solve).unwrap_err();
        assert!(e.to_string().contains("Solve"), "{e}");
        // an unknown verb is a syntax error naming the field
        let e = parse(p(), &with_input("(frame: 1, verb: Jump)")).unwrap_err();
        assert!(e.to_string().contains("input"), "{e}");
    }

    #[test]
    fn counts_past_the_limits_are_refused_naming_the_limit() {
        let entry = "(frame: 1, verb: Release), ";
        let e = parse(p(), &with_input(&entry.repeat(MAX_INPUTS + 1))).unwrap_err();
        assert_eq!(e.field(), Some("input"), "{e}");
        assert!(e.to_string().contains(&format!("at most {MAX_INPUTS}")), "{e}");
        let held = format!("(frame: 1, frames: {MAX_FRAMES}, verb: Release), (frame: 2, verb: Release)");
        let e = parse(p(), &with_input(&held)).unwrap_err();
        assert_eq!(e.field(), Some("input"), "{e}");
        assert!(e.to_string().contains(&format!("{MAX_INPUT_FRAMES} frames held")), "{e}");
        let cue = "(frame: 1, rate: 0.5), ";
        let src = OK.replace("reel_program: [", &format!("reel_program: [{}", cue.repeat(MAX_CUES)));
        let e = parse(p(), &src).unwrap_err();
        assert_eq!(e.field(), Some("reel_program"), "{e}");
        assert!(e.to_string().contains(&format!("at most {MAX_CUES}")), "{e}");
        let boxes = "Box(min: (50.0, 50.0), max: (60.0, 60.0)), ".repeat(MAX_SHAPES + 1);
        let e = parse(p(), &OK.replace("reel_program:", &format!("scenery: [{boxes}], reel_program:"))).unwrap_err();
        assert_eq!(e.field(), Some("scenery"), "{e}");
    }

    #[test]
    fn the_reel_schedule_finds_each_frames_cues_in_file_order() {
        let mut s = parse(p(), OK).unwrap();
        s.reel_program = vec![
            crate::spec::ReelCue { frame: 5, rope: None, rate: 1.0 },
            crate::spec::ReelCue { frame: 2, rope: Some(0), rate: 2.0 },
            crate::spec::ReelCue { frame: 5, rope: Some(0), rate: 3.0 },
        ];
        let r = ReelSchedule::new(&s);
        assert_eq!(r.at(&s, 2).collect::<Vec<_>>(), [(0, 2.0)]);
        assert_eq!(r.at(&s, 5).collect::<Vec<_>>(), [(0, 1.0), (0, 3.0)]);
        assert_eq!(r.at(&s, 3).count(), 0);
    }

    #[test]
    fn regression_control_characters_are_escaped_for_the_terminal() {
        assert_eq!(printable("a\nb\u{1b}[2Jc\td"), "a\\nb\\u{1b}[2Jc\\td");
        assert_eq!(printable("Umihara – ウミハラ"), "Umihara – ウミハラ");
    }

    #[test]
    fn regression_a_rope_that_starts_through_a_solid_is_refused_naming_rope_and_shape() {
        let src = OK.replace("effects: [Gravity, Friction, Solve, Reel],", "effects: [Gravity, Solve, Wrap],").replace(
            "reel_program:",
            "scenery: [Box(min: (100.0, 100.0), max: (110.0, 110.0)), Box(min: (12.0, 12.0), max: (20.0, 30.0))], reel_program:",
        );
        let e = parse(p(), &src).unwrap_err();
        let SceneError::OutOfRange { field, allowed, .. } = &e else { panic!("{e:?}") };
        assert_eq!(field, "ropes[0]", "{e}");
        assert!(allowed.contains("segment 1") && allowed.contains("scenery[1]"), "{e}");
        // without Wrap the scenery is only drawn, and the rope may cross it
        let drawn = src.replace("effects: [Gravity, Solve, Wrap],", "effects: [Gravity, Solve],");
        assert!(parse(p(), &drawn).is_ok());
    }

    #[test]
    fn substeps_in_a_scene_that_wraps_are_refused() {
        let src = OK
            .replace("effects: [Gravity, Friction, Solve, Reel],", "effects: [Gravity, Solve, Wrap, Substeps],")
            .replace("frames: 10,", "frames: 10, substeps: 4,")
            .replace("reel_program:", "scenery: [Box(min: (100.0, 100.0), max: (110.0, 110.0))], reel_program:");
        let e = parse(p(), &src).unwrap_err();
        assert_eq!(e.field(), Some("substeps"), "{e}");
        assert!(e.to_string().contains("wraps"), "{e}");
    }

    #[test]
    fn regression_zero_substeps_are_refused() {
        let src = OK
            .replace("effects: [Gravity, Friction, Solve, Reel],", "effects: [Gravity, Solve, Substeps],")
            .replace("frames: 10,", "frames: 10, substeps: 0,");
        let e = parse(p(), &src).unwrap_err();
        assert_eq!(e.field(), Some("substeps"), "{e}");
        assert!(e.to_string().contains("1, 2, 4, 8 or 16"), "{e}");
        assert!(parse(p(), &src.replace("substeps: 0,", "substeps: 1,")).is_ok());
    }

    #[test]
    fn garbage_never_panics() {
        for src in ["", "(", ")", "[[[", "\"", "'", "/*", "r#\"", "(a: (b: [1, 2", "(ropes: [(a: ", "é(ü:"] {
            assert!(parse(p(), src).is_err());
        }
    }
}
