//! `Error`: what a constructor or mutator rejected, and why.

use core::fmt;

/// A rejected input. On error, the rope is unchanged.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Error {
    /// A value outside its allowed range.
    OutOfRange {
        /// The field or argument, e.g. `"a.pos.x"`, `"length"`.
        field: &'static str,
        /// The allowed range, e.g. `"(-16384, 16384) px"`.
        allowed: &'static str,
    },
    /// The point deque is full.
    Full {
        /// Its capacity.
        capacity: usize,
    },
    /// The point deque is empty.
    Empty,
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::OutOfRange { field, allowed } => {
                write!(f, "{field} is out of range: allowed {allowed}")
            }
            Self::Full { capacity } => write!(f, "the point deque is full (capacity {capacity})"),
            Self::Empty => f.write_str("the point deque is empty"),
        }
    }
}

impl core::error::Error for Error {}
