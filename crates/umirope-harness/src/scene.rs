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
//!    *and* as an f64 core rope with [`variant::build_all`], so a value is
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

use std::collections::HashMap;
use std::fmt;
use std::path::{Path, PathBuf};

use ron::error::{Error as RonError, Position, SpannedError};
use ron::extensions::Extensions;

use crate::num::{F64, quantise};
use crate::spec::{DriveSpec, Effect, EndSpec, ReelSpec, RopeSpec, Scene, SolveSpec};
use crate::variant::{self, BuildError, SimRope};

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
    let options = ron::Options::default().with_default_extension(Extensions::IMPLICIT_SOME);
    let scene: Scene = options.from_str(src).map_err(|e| syntax_error(path, src, &e))?;
    validate(&scene).map_err(|e| range_error(path, src, e))?;
    Ok(scene)
}

/// Checks every value of `scene` against what the core accepts, as both
/// 16.16 and f64, and the scene-level limits (frames, reel program, view).
///
/// # Errors
/// A [`BuildError`] naming the first field out of range.
pub fn validate(scene: &Scene) -> Result<(), BuildError> {
    let bad = |field: &str, allowed: &str| BuildError { field: field.into(), allowed: allowed.into() };
    if !(1..=MAX_FRAMES).contains(&scene.frames) {
        return Err(bad("frames", &format!("[1, {MAX_FRAMES}]")));
    }
    if scene.ropes.is_empty() {
        return Err(bad("ropes", "at least one rope"));
    }
    let mut fixed = variant::build_all::<umirope::Fx>(scene)?;
    let mut float = variant::build_all::<F64>(scene)?;
    let n = scene.ropes.len();
    for (k, cue) in scene.reel_program.iter().enumerate() {
        let targets = match cue.rope {
            Some(i) if i < n => i..i + 1,
            Some(_) => {
                return Err(bad(&format!("reel_program[{k}].rope"), &format!("a rope index 0..={}", n - 1)));
            }
            None => 0..n,
        };
        for i in targets {
            for rope in [&mut fixed[i], &mut float[i]] {
                rope.set_reel_rate(cue.rate)
                    .map_err(|e| BuildError { field: format!("reel_program[{k}].rate"), allowed: e.allowed })?;
            }
        }
    }
    // the scenery and the carried ends, whether or not the scene wraps
    crate::wrapping::scenery(scene)?;
    crate::wrapping::validate_drives(scene)?;
    validate_view(scene)
}

fn validate_view(scene: &Scene) -> Result<(), BuildError> {
    let v = &scene.view;
    let bad = |field: &str, allowed: String| Err(BuildError { field: format!("view.{field}"), allowed });
    let side = format!("[16, {MAX_PICTURE}] px");
    if !(16..=MAX_PICTURE).contains(&v.width) {
        return bad("width", side);
    }
    if !(16..=MAX_PICTURE).contains(&v.height) {
        return bad("height", side);
    }
    if v.columns > 64 {
        return bad("columns", "[0, 64] (0: all ropes in one cell)".into());
    }
    for (k, x) in v.origin.iter().enumerate() {
        if !x.is_finite() || x.abs() > 32768.0 {
            return bad(&format!("origin[{k}]"), "[-32768, 32768] px".into());
        }
    }
    for (k, x) in v.extent.iter().enumerate() {
        if !(x.is_finite() && *x > 0.0 && *x <= 65536.0) {
            return bad(&format!("extent[{k}]"), "(0, 65536] px".into());
        }
    }
    Ok(())
}

/// `scene` with every simulation value rounded to the nearest 16.16 value
/// ([`quantise`]): what the 16.16 core actually runs. The f64 reference run
/// on this scene differs from the core by arithmetic alone, not by the
/// constants. The view (picture layout) is left as it is.
#[must_use]
pub fn quantised(scene: &Scene) -> Scene {
    let q2 = |v: [f64; 2]| [quantise(v[0]), quantise(v[1])];
    let end = |e: &EndSpec| EndSpec { pos: q2(e.pos), vel: q2(e.vel), locked: e.locked };
    let rope = |r: &RopeSpec| RopeSpec {
        name: r.name.clone(),
        a: end(&r.a),
        b: end(&r.b),
        length: quantise(r.length),
        points: r.points.iter().copied().map(q2).collect(),
        metric: r.metric,
        recip: r.recip,
        solve: match r.solve {
            SolveSpec::Rigid => SolveSpec::Rigid,
            SolveSpec::Arc => SolveSpec::Arc,
            SolveSpec::Fraction(f) => SolveSpec::Fraction(quantise(f)),
            SolveSpec::Spring { stiffness, damping } => {
                SolveSpec::Spring { stiffness: quantise(stiffness), damping: quantise(damping) }
            }
        },
        reel: r.reel.map(|r| ReelSpec { rate: quantise(r.rate), min: quantise(r.min), max: quantise(r.max) }),
        collision: r.collision,
        drive: r
            .drive
            .as_ref()
            .map(|d| DriveSpec { waypoints: d.waypoints.iter().copied().map(q2).collect(), ..d.clone() }),
    };
    let mut out = scene.clone();
    out.gravity = q2(scene.gravity);
    out.friction = quantise(scene.friction);
    for cue in &mut out.reel_program {
        cue.rate = quantise(cue.rate);
    }
    out.ropes = scene.ropes.iter().map(rope).collect();
    out.scenery = scene.scenery.iter().map(|sh| crate::wrapping::quantise_shape(sh, q2)).collect();
    out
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

/// The reel program's changes before frame `frame` (0-based: frame `f` is
/// the step from state `f` to state `f + 1`), as `(rope index, rate)`, in
/// file order, with a cue for all ropes expanded to each. Empty unless the
/// scene lists [`Effect::Reel`]; cues naming a rope the scene does not have
/// are skipped (a loaded scene has none: [`validate`] rejects them).
pub fn reel_cues(scene: &Scene, frame: u32) -> impl Iterator<Item = (usize, f64)> + '_ {
    let n = scene.ropes.len();
    let on = scene.effects.contains(&Effect::Reel);
    scene.reel_program.iter().filter(move |c| on && c.frame == frame).flat_map(move |c| {
        let ropes = match c.rope {
            Some(i) if i < n => i..i + 1,
            Some(_) => 0..0,
            None => 0..n,
        };
        ropes.map(move |i| (i, c.rate))
    })
}

/// Applies the reel program's cues for frame `frame` to core ropes (see
/// [`reel_cues`]); call it before that frame's step.
///
/// # Errors
/// A rate the core rejects (none in a loaded scene); the cues before it
/// are applied.
pub fn apply_reel_program(scene: &Scene, frame: u32, ropes: &mut [Box<dyn SimRope>]) -> Result<(), BuildError> {
    for (i, rate) in reel_cues(scene, frame) {
        if let Some(rope) = ropes.get_mut(i) {
            rope.set_reel_rate(rate)?;
        }
    }
    Ok(())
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
    SceneError::Syntax {
        path: path.to_path_buf(),
        line: e.span.start.line,
        column: e.span.start.col,
        field,
        message: e.code.to_string(),
    }
}

/// A core field name, as [`BuildError::core`](crate::variant) prefixes it,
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
    BuildError { field, allowed }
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

/// The byte offset of a 1-based (line, column-in-chars) position, clamped
/// to the text.
fn offset_of(src: &str, p: Position) -> usize {
    let (mut line, mut col) = (1, 1);
    for (i, c) in src.char_indices() {
        if line > p.line || (line == p.line && col >= p.col) {
            return i;
        }
        if c == '\n' {
            line += 1;
            col = 1;
        } else {
            col += 1;
        }
    }
    src.len()
}

/// The 1-based (line, column-in-chars) just after `bytes` (lossy UTF-8).
fn line_col(bytes: &[u8]) -> (usize, usize) {
    let text = String::from_utf8_lossy(bytes);
    let line = 1 + text.matches('\n').count();
    let col = 1 + text.rsplit('\n').next().map_or(0, |l| l.chars().count());
    (line, col)
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Bracket {
    Paren,
    Seq,
    Map,
}

/// An open bracket while walking the text.
struct Frame {
    bracket: Bracket,
    /// The identifier before `(` (a struct name or an enum variant).
    name: Option<String>,
    /// The last `name:` seen at this level since the last comma.
    field: Option<String>,
    /// Commas seen at this level.
    index: usize,
    /// Whether a `name:` key was seen at this level (a struct, not a tuple).
    keyed: bool,
}

impl Frame {
    /// This frame's part of a path to the value being read in it.
    fn segment(&self) -> String {
        match (self.bracket, &self.field, self.name.as_deref()) {
            (Bracket::Seq, ..) => format!("[{}]", self.index),
            (Bracket::Map, ..) => String::new(),
            (Bracket::Paren, Some(field), _) => format!(".{field}"),
            // between a struct's fields
            (Bracket::Paren, None, _) if self.keyed => String::new(),
            // `Some(x)` is x
            (Bracket::Paren, None, Some("Some")) => String::new(),
            (Bracket::Paren, None, Some(name)) if self.index == 0 => format!(".{name}"),
            (Bracket::Paren, None, Some(name)) => format!(".{name}[{}]", self.index),
            (Bracket::Paren, None, None) if self.index == 0 => String::new(),
            (Bracket::Paren, None, None) => format!("[{}]", self.index),
        }
    }
}

/// A light walk over RON text that tracks the path of the value being read
/// (`ropes[1].a.pos[0]`): brackets, `name:`, commas, strings, comments. It
/// does not check the syntax (the parser did or will), and never panics.
struct Walk {
    /// The path of the value at the stopping place.
    value: String,
    /// The path of the innermost open bracket at the stopping place.
    container: String,
    /// Where each value's path first starts, as (line, column).
    places: HashMap<String, (usize, usize)>,
}

impl Walk {
    fn run(src: &str, stop: Option<usize>) -> Self {
        let chars: Vec<(usize, char)> = src.char_indices().collect();
        let mut frames: Vec<Frame> = Vec::new();
        let mut places = HashMap::new();
        let mut pending = true;
        let mut pending_name: Option<String> = None;
        let (mut line, mut col) = (1usize, 1usize);
        let mut i = 0;
        let path = |frames: &[Frame]| -> String {
            let p: String = frames.iter().map(Frame::segment).collect();
            p.strip_prefix('.').map(str::to_string).unwrap_or(p)
        };
        // advance one char, keeping line and column
        let step = |i: &mut usize, line: &mut usize, col: &mut usize| {
            if chars[*i].1 == '\n' {
                *line += 1;
                *col = 1;
            } else {
                *col += 1;
            }
            *i += 1;
        };
        while i < chars.len() {
            let (at, c) = chars[i];
            if stop.is_some_and(|s| at >= s) {
                break;
            }
            let next = chars.get(i + 1).map(|x| x.1);
            // whitespace and comments
            if c.is_whitespace() {
                step(&mut i, &mut line, &mut col);
                continue;
            }
            if c == '/' && next == Some('/') {
                while i < chars.len() && chars[i].1 != '\n' {
                    step(&mut i, &mut line, &mut col);
                }
                continue;
            }
            if c == '/' && next == Some('*') {
                skip_block_comment(&chars, &mut i, &mut line, &mut col, step);
                continue;
            }
            // a value starts here: remember where its path first appears
            let starts_value = !matches!(c, ',' | ':' | ')' | ']' | '}');
            if starts_value && pending && !is_key(&chars, i) {
                let p = path(&frames);
                if !p.is_empty() {
                    places.entry(p).or_insert((line, col));
                }
                pending = false;
            }
            match c {
                '(' | '[' | '{' => {
                    let bracket = match c {
                        '(' => Bracket::Paren,
                        '[' => Bracket::Seq,
                        _ => Bracket::Map,
                    };
                    frames.push(Frame { bracket, name: pending_name.take(), field: None, index: 0, keyed: false });
                    pending = true;
                    step(&mut i, &mut line, &mut col);
                }
                ')' | ']' | '}' => {
                    frames.pop();
                    pending_name = None;
                    step(&mut i, &mut line, &mut col);
                }
                ',' => {
                    if let Some(f) = frames.last_mut() {
                        f.index += 1;
                        f.field = None;
                    }
                    pending = true;
                    step(&mut i, &mut line, &mut col);
                }
                ':' => {
                    pending = true;
                    step(&mut i, &mut line, &mut col);
                }
                '"' | '\'' => {
                    skip_quoted(&chars, &mut i, &mut line, &mut col, step);
                    pending_name = None;
                }
                c if c.is_alphanumeric() || c == '_' || c == '#' || c == '-' || c == '+' || c == '.' => {
                    let start = i;
                    while i < chars.len() && is_word(chars[i].1) {
                        step(&mut i, &mut line, &mut col);
                    }
                    let word: String = chars[start..i].iter().map(|x| x.1).collect();
                    // raw and byte strings: r"…", r#"…"#, b"…", br"…"
                    let raw =
                        matches!(word.as_str(), "r" | "b" | "br") || word.starts_with("r#") || word.starts_with("br#");
                    if raw && chars.get(i).is_some_and(|x| x.1 == '"' || x.1 == '\'') {
                        let hashes = word.chars().filter(|&h| h == '#').count();
                        skip_raw(&chars, &mut i, &mut line, &mut col, hashes, step);
                        continue;
                    }
                    let word = word.strip_prefix("r#").map(str::to_string).unwrap_or(word);
                    match next_significant(&chars, i) {
                        Some(':') => {
                            if let Some(f) = frames.last_mut() {
                                f.field = Some(word);
                                f.keyed = true;
                            }
                        }
                        Some('(') => pending_name = Some(word),
                        _ => pending_name = None,
                    }
                }
                _ => step(&mut i, &mut line, &mut col),
            }
        }
        let value = path(&frames);
        let container = path(&frames[..frames.len().saturating_sub(1)]);
        Self { value, container, places }
    }
}

fn is_word(c: char) -> bool {
    c.is_alphanumeric() || matches!(c, '_' | '#' | '-' | '+' | '.')
}

/// Whether the word at `i` is a `name:` key.
fn is_key(chars: &[(usize, char)], i: usize) -> bool {
    let mut j = i;
    if !chars.get(j).is_some_and(|x| x.1.is_alphabetic() || x.1 == '_') {
        return false;
    }
    while j < chars.len() && is_word(chars[j].1) {
        j += 1;
    }
    next_significant(chars, j) == Some(':')
}

/// The next char from `i` that is not whitespace or inside a comment.
fn next_significant(chars: &[(usize, char)], mut i: usize) -> Option<char> {
    while let Some(&(_, c)) = chars.get(i) {
        let next = chars.get(i + 1).map(|x| x.1);
        if c.is_whitespace() {
            i += 1;
        } else if c == '/' && next == Some('/') {
            while chars.get(i).is_some_and(|x| x.1 != '\n') {
                i += 1;
            }
        } else if c == '/' && next == Some('*') {
            let (mut l, mut k) = (0, 0);
            skip_block_comment(chars, &mut i, &mut l, &mut k, |i, _, _| *i += 1);
        } else {
            return Some(c);
        }
    }
    None
}

fn skip_block_comment(
    chars: &[(usize, char)],
    i: &mut usize,
    line: &mut usize,
    col: &mut usize,
    step: impl Fn(&mut usize, &mut usize, &mut usize),
) {
    // RON block comments nest
    let mut depth = 0usize;
    while *i < chars.len() {
        let c = chars[*i].1;
        let next = chars.get(*i + 1).map(|x| x.1);
        if c == '/' && next == Some('*') {
            depth += 1;
            step(i, line, col);
            step(i, line, col);
        } else if c == '*' && next == Some('/') {
            step(i, line, col);
            step(i, line, col);
            depth = depth.saturating_sub(1);
            if depth == 0 {
                return;
            }
        } else {
            step(i, line, col);
        }
    }
}

fn skip_quoted(
    chars: &[(usize, char)],
    i: &mut usize,
    line: &mut usize,
    col: &mut usize,
    step: impl Fn(&mut usize, &mut usize, &mut usize),
) {
    let quote = chars[*i].1;
    step(i, line, col);
    while *i < chars.len() {
        let c = chars[*i].1;
        step(i, line, col);
        if c == '\\' {
            if *i < chars.len() {
                step(i, line, col);
            }
        } else if c == quote {
            return;
        }
    }
}

fn skip_raw(
    chars: &[(usize, char)],
    i: &mut usize,
    line: &mut usize,
    col: &mut usize,
    hashes: usize,
    step: impl Fn(&mut usize, &mut usize, &mut usize),
) {
    if hashes == 0 {
        // b"…" / b'…' take escapes like a plain string; r"…" has none, but
        // skipping an escape there only matters for a backslash right
        // before the closing quote
        skip_quoted(chars, i, line, col, step);
        return;
    }
    step(i, line, col);
    while *i < chars.len() {
        let c = chars[*i].1;
        step(i, line, col);
        if c == '"' && (0..hashes).all(|k| chars.get(*i + k).is_some_and(|x| x.1 == '#')) {
            for _ in 0..hashes {
                step(i, line, col);
            }
            return;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const OK: &str = r#"(
        title: "t",
        frames: 10,
        effects: [Gravity, Friction, Constraint, Reel],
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
        let src = OK.replace("[Gravity, Friction, Constraint, Reel]", "[Gravity, Gravty]");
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
        assert!(e.to_string().contains("[-16384, 16384)"), "{e}");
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
                "pos − vel in [-16384",
            ),
            ("points: [(10.0, 10.0)]", "points: [(10.0, 16385.0)]", "ropes[0].points[0][1]", "[-16384, 16384)"),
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
            ("Box(min: (50.0, 50.0), max: (16385.0, 60.0))", "", "scenery[0].max[0]", "[-16384, 16384)"),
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
        let pts: Vec<String> = (0..=variant::CAPACITY).map(|k| format!("({k}.0, 1.0)")).collect();
        let src = OK.replace("points: [(10.0, 10.0)]", &format!("points: [{}]", pts.join(", ")));
        let e = parse(p(), &src).unwrap_err();
        assert!(e.to_string().contains(&format!("at most {}", variant::CAPACITY)), "{e}");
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
        assert_eq!(reel_cues(&s, 2).collect::<Vec<_>>(), [(0, 1.0)]);
        assert_eq!(reel_cues(&s, 3).collect::<Vec<_>>(), [(0, -2.0)]);
        assert_eq!(reel_cues(&s, 4).count(), 0);
        let mut off = s.clone();
        off.effects.retain(|e| *e != Effect::Reel);
        assert_eq!(reel_cues(&off, 2).count(), 0);
    }

    #[test]
    fn garbage_never_panics() {
        for src in ["", "(", ")", "[[[", "\"", "'", "/*", "r#\"", "(a: (b: [1, 2", "(ropes: [(a: ", "é(ü:"] {
            assert!(parse(p(), src).is_err());
        }
    }
}
