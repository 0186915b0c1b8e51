//! `BuildError`: why a scene value could not become a rope — a field, as a
//! path into the scene, and its allowed range.

use std::fmt;

use umirope::Error;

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
    /// The core's error `e` about a value under `prefix` (`ropes[1]`), as
    /// a path into the scene.
    #[must_use]
    pub fn core(prefix: &str, e: Error) -> Self {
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
