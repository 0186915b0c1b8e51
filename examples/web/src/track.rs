//! `track`: the input track's text form, what the page hands out and the
//! host replays — one frame's [`input`](crate::input) mask a line, in
//! decimal; blank lines and lines starting with `#` are skipped.

use core::fmt;

/// A line of a track that is not a mask.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum TrackError {
    /// Line `line` (1-based) is not a decimal integer in
    /// `0..=input::ALL`.
    Mask {
        /// The line number, from 1.
        line: usize,
    },
}

impl fmt::Display for TrackError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Mask { line } => {
                write!(f, "track line {line}: an input mask must be a decimal integer in 0..={}", crate::input::ALL)
            }
        }
    }
}

impl core::error::Error for TrackError {}

/// The masks of `text`, in order, each handed to `each`; stops at the
/// first bad line (the masks before it have been handed on).
///
/// # Errors
/// [`TrackError::Mask`] naming the first line that is not a mask.
pub fn parse(text: &str, mut each: impl FnMut(u32)) -> Result<usize, TrackError> {
    let mut n = 0;
    for (k, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        match line.parse::<u32>() {
            Ok(bits) if bits <= crate::input::ALL => each(bits),
            _ => return Err(TrackError::Mask { line: k + 1 }),
        }
        n += 1;
    }
    Ok(n)
}

#[cfg(test)]
mod tests {
    use super::{TrackError, parse};

    #[test]
    fn a_track_parses_skipping_comments_and_blanks() {
        let mut got = [0u32; 4];
        let mut k = 0;
        let n = parse("# a track\n0\n\n16\n 3 \n127\n", |b| {
            got[k] = b;
            k += 1;
        });
        assert_eq!(n, Ok(4));
        assert_eq!(got, [0, 16, 3, 127]);
    }

    #[test]
    fn a_bad_mask_names_its_line() {
        assert_eq!(parse("0\n128\n", |_| {}), Err(TrackError::Mask { line: 2 }));
        assert_eq!(parse("0\n\n-1\n", |_| {}), Err(TrackError::Mask { line: 3 }));
        assert_eq!(parse("x", |_| {}), Err(TrackError::Mask { line: 1 }));
    }
}
