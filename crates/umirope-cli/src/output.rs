//! Output files: checked before a run starts, and written to what the user
//! named.
//!
//! - `-` is standard output.
//! - A regular file (or a name that does not exist yet) is written to a
//!   temporary sibling and renamed over the target on [`Sink::commit`]: the
//!   target is either untouched or complete, and a failed write or rename
//!   leaves no temporary behind. A symbolic link to a regular file is
//!   followed: the file it names is replaced, the link is kept.
//! - Anything else — a FIFO, a character device such as `/dev/null`, a
//!   link to one — is written straight, never replaced by a regular file.
//!
//! [`plan`] refuses, before anything runs: an output that is the input, two
//! outputs that are the same file, a directory, and a name whose folder
//! does not exist.

use std::ffi::OsString;
use std::fs::{self, File, OpenOptions};
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

use crate::error::CliError;

/// Where an output goes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Target {
    /// Standard output (`-`).
    Stdout,
    /// A regular file (existing or not), written by temporary file and rename.
    Replace(PathBuf),
    /// Anything else (FIFO, device), written straight.
    Straight(PathBuf),
}

impl Target {
    /// The path (`-` for standard output).
    #[must_use]
    pub fn path(&self) -> &Path {
        match self {
            Self::Stdout => Path::new("-"),
            Self::Replace(p) | Self::Straight(p) => p,
        }
    }

    /// Opens the target for writing.
    ///
    /// # Errors
    /// The file or its temporary cannot be created.
    pub fn create(&self) -> io::Result<Sink> {
        Ok(match self {
            Self::Stdout => Sink { inner: Inner::Stdout(io::stdout()), tmp: None },
            Self::Straight(p) => {
                Sink { inner: Inner::File(BufWriter::new(OpenOptions::new().write(true).open(p)?)), tmp: None }
            }
            Self::Replace(p) => {
                let tmp = temp_path(p);
                let file = File::create(&tmp)?;
                Sink { inner: Inner::File(BufWriter::new(file)), tmp: Some((tmp, p.clone())) }
            }
        })
    }
}

/// A sibling temporary path of `path`: `.<name>.<pid>.tmp`.
fn temp_path(path: &Path) -> PathBuf {
    let mut name = OsString::from(".");
    name.push(path.file_name().unwrap_or_else(|| "out".as_ref()));
    name.push(format!(".{}.tmp", std::process::id()));
    path.with_file_name(name)
}

enum Inner {
    Stdout(io::Stdout),
    File(BufWriter<File>),
    Done,
}

/// An open output; [`commit`](Self::commit) makes it final. Dropped
/// uncommitted, a temporary file is removed and the target left as it was.
pub struct Sink {
    inner: Inner,
    /// (temporary, target) for a replaced file.
    tmp: Option<(PathBuf, PathBuf)>,
}

impl Write for Sink {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        match &mut self.inner {
            Inner::Stdout(s) => s.write(buf),
            Inner::File(f) => f.write(buf),
            Inner::Done => Err(io::Error::other("output already committed")),
        }
    }

    fn flush(&mut self) -> io::Result<()> {
        match &mut self.inner {
            Inner::Stdout(s) => s.flush(),
            Inner::File(f) => f.flush(),
            Inner::Done => Ok(()),
        }
    }
}

impl Sink {
    /// Flushes and, for a replaced file, renames the temporary over the
    /// target.
    ///
    /// # Errors
    /// Flushing, syncing or renaming failed; the temporary is removed.
    pub fn commit(mut self) -> io::Result<()> {
        let result = (|| {
            match std::mem::replace(&mut self.inner, Inner::Done) {
                Inner::Stdout(mut s) => s.flush()?,
                Inner::File(f) => {
                    let file = f.into_inner().map_err(io::IntoInnerError::into_error)?;
                    if self.tmp.is_some() {
                        file.sync_all()?;
                    }
                }
                Inner::Done => {}
            }
            if let Some((tmp, target)) = &self.tmp {
                fs::rename(tmp, target)?;
            }
            Ok(())
        })();
        if result.is_ok() {
            self.tmp = None;
        }
        result
    }
}

impl Drop for Sink {
    fn drop(&mut self) {
        self.inner = Inner::Done;
        if let Some((tmp, _)) = self.tmp.take() {
            let _ = fs::remove_file(tmp);
        }
    }
}

/// Writes through `f` to `target` and commits: the convenience for an
/// output written in one go.
///
/// # Errors
/// Anything `f`, creating or committing returns.
pub fn write_with(target: &Target, f: impl FnOnce(&mut Sink) -> io::Result<()>) -> io::Result<()> {
    let mut sink = target.create()?;
    f(&mut sink)?;
    sink.commit()
}

/// The file `p` names, as an absolute path with its folder resolved (`p`
/// itself need not exist), and what is there now.
fn resolve(p: &Path) -> io::Result<(PathBuf, Option<fs::Metadata>)> {
    // follow a link to what it names
    let p = match fs::canonicalize(p) {
        Ok(real) => real,
        Err(_) => {
            let name = p.file_name().ok_or_else(|| io::Error::other("not a file name"))?;
            let parent = match p.parent() {
                Some(d) if !d.as_os_str().is_empty() => d,
                _ => Path::new("."),
            };
            let dir = fs::canonicalize(parent).map_err(|e| io::Error::new(e.kind(), "its folder does not exist"))?;
            dir.join(name)
        }
    };
    let meta = fs::metadata(&p).ok();
    Ok((p, meta))
}

/// Checks every output against the input and each other, and says how each
/// will be written. `outputs` are `(flag, path)`, e.g. `("--png", p)`.
///
/// # Errors
/// [`CliError::Output`] naming the flag and the path: it is the input, the
/// same file as an earlier output, a directory, two outputs on standard
/// output, or a name whose folder does not exist.
pub fn plan(input: &Path, outputs: &[(&'static str, &Path)]) -> Result<Vec<Target>, CliError> {
    let input = fs::canonicalize(input).ok();
    let mut seen: Vec<(&'static str, PathBuf)> = Vec::new();
    let mut stdout: Option<&'static str> = None;
    let mut out = Vec::with_capacity(outputs.len());
    for &(flag, path) in outputs {
        let refuse = |reason: String| CliError::Output { flag, path: path.to_path_buf(), reason };
        if path.as_os_str() == "-" {
            if let Some(first) = stdout {
                return Err(refuse(format!("{first} already writes to standard output")));
            }
            stdout = Some(flag);
            out.push(Target::Stdout);
            continue;
        }
        let (real, meta) = resolve(path).map_err(|e| refuse(e.to_string()))?;
        if input.as_ref() == Some(&real) {
            return Err(refuse("is the scene file being read".into()));
        }
        if let Some((other, _)) = seen.iter().find(|(_, p)| *p == real) {
            return Err(refuse(format!("is the same file as {other}")));
        }
        let target = match &meta {
            Some(m) if m.is_dir() => return Err(refuse("is a directory".into())),
            Some(m) if !m.is_file() => Target::Straight(real.clone()),
            _ => Target::Replace(real.clone()),
        };
        seen.push((flag, real));
        out.push(target);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dir(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("umirope-output-{name}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&d);
        fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn an_output_that_is_the_input_is_refused_before_anything_is_written() {
        let d = dir("input");
        let scene = d.join("p.ron");
        fs::write(&scene, "scene").unwrap();
        let e = plan(&scene, &[("--trace", &scene)]).unwrap_err();
        assert!(e.to_string().contains("--trace") && e.to_string().contains("scene file"), "{e}");
        // the same file by another spelling
        let other = d.join(".").join("p.ron");
        assert!(plan(&scene, &[("--png", &other)]).is_err());
        assert_eq!(fs::read_to_string(&scene).unwrap(), "scene");
    }

    #[test]
    fn two_outputs_on_one_file_are_refused() {
        let d = dir("twice");
        let scene = d.join("p.ron");
        fs::write(&scene, "scene").unwrap();
        let x = d.join("x");
        let e = plan(&scene, &[("--trace", &x), ("--png", &x), ("--gif", &x)]).unwrap_err();
        assert!(e.to_string().contains("--png") && e.to_string().contains("--trace"), "{e}");
        let dash = Path::new("-");
        assert!(plan(&scene, &[("--trace", dash), ("--png", dash)]).is_err());
        assert_eq!(plan(&scene, &[("--trace", dash)]).unwrap(), [Target::Stdout]);
    }

    #[test]
    fn a_directory_or_a_missing_folder_is_refused_and_a_device_is_written_straight() {
        let d = dir("kinds");
        let scene = d.join("p.ron");
        fs::write(&scene, "scene").unwrap();
        assert!(plan(&scene, &[("--png", &d)]).unwrap_err().to_string().contains("directory"));
        assert!(plan(&scene, &[("--png", &d.join("no/such/x.png"))]).is_err());
        assert_eq!(plan(&scene, &[("--png", Path::new("/dev/null"))]).unwrap(), [Target::Straight("/dev/null".into())]);
        // writing to the device leaves it a device
        write_with(&Target::Straight("/dev/null".into()), |w| w.write_all(b"x")).unwrap();
        assert!(!fs::metadata("/dev/null").unwrap().is_file());
    }

    #[cfg(unix)]
    #[test]
    fn a_link_is_followed_and_kept() {
        let d = dir("link");
        let scene = d.join("p.ron");
        fs::write(&scene, "scene").unwrap();
        let real = d.join("real.csv");
        fs::write(&real, "old").unwrap();
        let link = d.join("link.csv");
        std::os::unix::fs::symlink(&real, &link).unwrap();
        let t = plan(&scene, &[("--trace", &link)]).unwrap();
        write_with(&t[0], |w| w.write_all(b"new")).unwrap();
        assert!(fs::symlink_metadata(&link).unwrap().file_type().is_symlink());
        assert_eq!(fs::read_to_string(&real).unwrap(), "new");
        // and a link to the input is the input
        let to_input = d.join("to_input");
        std::os::unix::fs::symlink(&scene, &to_input).unwrap();
        assert!(plan(&scene, &[("--trace", &to_input)]).is_err());
    }

    #[test]
    fn a_failed_rename_leaves_no_temporary_behind() {
        let d = dir("rename");
        let target = d.join("sub");
        // a directory appears where the file was to go after the plan
        let t = Target::Replace(target.clone());
        let mut sink = t.create().unwrap();
        sink.write_all(b"x").unwrap();
        fs::create_dir(&target).unwrap();
        fs::write(target.join("keep"), "k").unwrap();
        assert!(sink.commit().is_err());
        let left: Vec<_> = fs::read_dir(&d).unwrap().map(|e| e.unwrap().file_name()).collect();
        assert_eq!(left, [OsString::from("sub")], "{left:?}");
    }

    #[test]
    fn a_dropped_sink_leaves_the_target_as_it_was() {
        let d = dir("drop");
        let target = d.join("t.png");
        fs::write(&target, "old").unwrap();
        let mut sink = Target::Replace(target.clone()).create().unwrap();
        sink.write_all(b"half").unwrap();
        drop(sink);
        assert_eq!(fs::read_to_string(&target).unwrap(), "old");
        assert_eq!(fs::read_dir(&d).unwrap().count(), 1);
    }
}
