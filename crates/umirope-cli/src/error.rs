//! `CliError`: why a command failed — the one error type of the CLI, the
//! report and the viewer.

use std::fmt;
use std::io;
use std::path::PathBuf;

use umirope_harness::error::BuildError;
use umirope_harness::scene::SceneError;

/// The exit code of every error.
pub const EXIT_ERROR: u8 = 2;

/// Why a command failed.
#[derive(Debug)]
#[non_exhaustive]
pub enum CliError {
    /// The scene could not be loaded.
    Scene(SceneError),
    /// No scene file at the path given, and no built-in scene of that name.
    NoScene {
        /// The path as given.
        path: PathBuf,
        /// The built-in scenes' names, comma-separated.
        builtins: String,
    },
    /// A scene value the core rejected while running.
    Build {
        /// The scene file.
        path: PathBuf,
        /// What was rejected.
        error: BuildError,
    },
    /// An output the run would not write: it is the input, another
    /// output, a directory, or in a folder that does not exist.
    Output {
        /// The option that names it (`--png`).
        flag: &'static str,
        /// The path as given.
        path: PathBuf,
        /// Why.
        reason: String,
    },
    /// A command that cannot do what was asked of this scene (`compare` on
    /// a scene with an input track).
    Unsupported {
        /// The scene file.
        path: PathBuf,
        /// What is wrong and what to do instead.
        reason: String,
    },
    /// A file could not be written.
    Write {
        /// The file.
        path: PathBuf,
        /// What the system said.
        error: io::Error,
    },
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Scene(e) => e.fmt(f),
            Self::NoScene { path, builtins } => write!(
                f,
                "{}: not found (a path is taken from the current folder); the built-in scenes, found by \
                 bare name: {builtins}",
                path.display()
            ),
            Self::Build { path, error } => write!(f, "{}: {error}", path.display()),
            Self::Output { flag, path, reason } => {
                write!(f, "{flag} {}: {reason}; nothing was written", path.display())
            }
            Self::Unsupported { path, reason } => write!(f, "{}: {reason}", path.display()),
            Self::Write { path, error } => write!(f, "{}: cannot write: {error}", path.display()),
        }
    }
}

impl std::error::Error for CliError {}

impl From<SceneError> for CliError {
    fn from(e: SceneError) -> Self {
        Self::Scene(e)
    }
}
