//! Encoding: a [`Canvas`] as an RGB PNG, and frames as a looping GIF with
//! the fixed palette [`theme::PALETTE`], written without half-written files.

use std::io::{self, Write};
use std::path::Path;

use super::canvas::Canvas;
use super::theme;
use crate::output::{self, Target};

/// Encodes `c` as an 8-bit RGB PNG into `w`.
///
/// # Errors
/// Writing fails, or the PNG encoder refuses the canvas (e.g. zero width).
pub fn encode_png(w: impl Write, c: &Canvas) -> io::Result<()> {
    let mut enc = png::Encoder::new(w, c.width, c.height);
    enc.set_color(png::ColorType::Rgb);
    enc.set_depth(png::BitDepth::Eight);
    let mut writer = enc.write_header()?;
    writer.write_image_data(&c.to_rgb8())?;
    writer.finish()?;
    Ok(())
}

/// Writes `c` as a PNG at `path` (via a temporary file and a rename, so
/// `path` is never half-written).
///
/// # Errors
/// As [`encode_png`], or the file cannot be created or renamed.
pub fn write_png(path: &Path, c: &Canvas) -> io::Result<()> {
    output::write_with(&Target::Replace(path.to_path_buf()), |w| encode_png(w, c))
}

/// Maps each pixel to its index in [`theme::PALETTE`]: exact for every
/// colour the renderer draws with; any other colour goes to the nearest
/// palette entry (squared RGB distance, first on ties), deterministically.
pub(super) fn indexed(c: &Canvas) -> Vec<u8> {
    let nearest = |p: u32| -> u8 {
        let ch = |v: u32, s: u32| i32::from((v >> s) as u8);
        let mut best = (i32::MAX, 0_u8);
        for (k, &q) in theme::PALETTE.iter().enumerate() {
            let d = [16, 8, 0].iter().map(|&s| (ch(p, s) - ch(q, s)).pow(2)).sum::<i32>();
            if d < best.0 {
                best = (d, k as u8);
            }
        }
        best.1
    };
    // drawings are long runs of one colour: remember the last lookup
    let mut last = (theme::PALETTE[0], 0_u8);
    c.pixels
        .iter()
        .map(|&p| {
            if p != last.0 {
                last = (p, nearest(p));
            }
            last.1
        })
        .collect()
}

fn gif_err(e: gif::EncodingError) -> io::Error {
    match e {
        gif::EncodingError::Io(e) => e,
        other => io::Error::other(other),
    }
}

/// A looping GIF written a frame at a time, with the fixed global palette
/// [`theme::PALETTE`] (no per-frame quantisation: fast and deterministic).
/// It holds one frame at a time, so memory does not grow with the run.
pub struct GifStream<W: Write> {
    enc: gif::Encoder<W>,
    size: (u16, u16),
    delay_cs: u16,
}

impl<W: Write> GifStream<W> {
    /// A GIF of `width × height` frames, `delay_cs` hundredths of a second each.
    ///
    /// # Errors
    /// `InvalidInput` if a side exceeds 65535 px; or writing the header fails.
    pub fn new(w: W, width: u32, height: u32, delay_cs: u16) -> io::Result<Self> {
        let invalid = |m: &str| io::Error::new(io::ErrorKind::InvalidInput, m.to_string());
        let gw = u16::try_from(width).map_err(|_| invalid("gif: width exceeds 65535"))?;
        let gh = u16::try_from(height).map_err(|_| invalid("gif: height exceeds 65535"))?;
        let palette: Vec<u8> =
            theme::PALETTE.iter().flat_map(|&p| [(p >> 16) as u8, (p >> 8) as u8, p as u8]).collect();
        let mut enc = gif::Encoder::new(w, gw, gh, &palette).map_err(gif_err)?;
        enc.set_repeat(gif::Repeat::Infinite).map_err(gif_err)?;
        Ok(Self { enc, size: (gw, gh), delay_cs })
    }

    /// Appends a frame.
    ///
    /// # Errors
    /// `InvalidInput` if `c` is not the stream's size; or writing fails.
    pub fn push(&mut self, c: &Canvas) -> io::Result<()> {
        if (c.width, c.height) != (u32::from(self.size.0), u32::from(self.size.1)) {
            return Err(io::Error::new(io::ErrorKind::InvalidInput, "gif: frames differ in size"));
        }
        let mut frame = gif::Frame::from_indexed_pixels(self.size.0, self.size.1, indexed(c), None);
        frame.delay = self.delay_cs;
        self.enc.write_frame(&frame).map_err(gif_err)
    }

    /// Ends the GIF and hands back the writer.
    ///
    /// # Errors
    /// Writing the trailer fails.
    pub fn finish(self) -> io::Result<W> {
        self.enc.into_inner().map_err(gif_err)
    }
}

/// Writes `frames` as a looping GIF at `path`, `delay_cs` hundredths of a
/// second per frame ([`GifStream`]), via a temporary file and a rename.
///
/// # Errors
/// `InvalidInput` if there are no frames, the frames differ in size, or a
/// side exceeds 65535 px; otherwise any error creating, encoding, writing
/// or renaming the file.
pub fn write_gif(path: &Path, frames: &[Canvas], delay_cs: u16) -> io::Result<()> {
    let first = frames.first().ok_or_else(|| io::Error::new(io::ErrorKind::InvalidInput, "gif: no frames"))?;
    output::write_with(&Target::Replace(path.to_path_buf()), |w| {
        let mut g = GifStream::new(w, first.width, first.height, delay_cs)?;
        for f in frames {
            g.push(f)?;
        }
        g.finish()?.flush()
    })
}
