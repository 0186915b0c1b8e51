//! The `umirope` binary as a user runs it: outputs that never eat the
//! input, writes to what was named, and memory that does not grow with the
//! run.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn umirope(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_umirope")).args(args).output().expect("runs")
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("umirope-cli-{name}-{}", std::process::id()));
    let _ = fs::remove_dir_all(&d);
    fs::create_dir_all(&d).unwrap();
    d
}

fn asset(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/scenes").join(name)
}

/// A copy of an asset scene in `dir`, with `frames` frames.
fn scene_copy(dir: &Path, name: &str, frames: Option<u32>) -> PathBuf {
    let mut text = fs::read_to_string(asset(name)).unwrap();
    if let Some(f) = frames {
        let at = text.find("frames:").expect("the scene names its frames");
        let end = at + text[at..].find(',').unwrap();
        text.replace_range(at..end, &format!("frames: {f}"));
    }
    let p = dir.join(name);
    fs::write(&p, text).unwrap();
    p
}

#[test]
fn run_refuses_a_trace_over_its_own_scene_and_leaves_it_whole() {
    let d = scratch("input");
    let p = scene_copy(&d, "pendulum_small.ron", None);
    let before = fs::read(&p).unwrap();
    let o = umirope(&["run", p.to_str().unwrap(), "--trace", p.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("--trace") && err.contains("scene file"), "{err}");
    assert_eq!(fs::read(&p).unwrap(), before);
}

#[test]
fn run_refuses_three_outputs_on_one_file_before_writing_any() {
    let d = scratch("same");
    let p = scene_copy(&d, "pendulum_small.ron", None);
    let x = d.join("x");
    let xs = x.to_str().unwrap();
    let o = umirope(&["run", p.to_str().unwrap(), "--trace", xs, "--png", xs, "--gif", xs]);
    assert_eq!(o.status.code(), Some(2), "{}", String::from_utf8_lossy(&o.stdout));
    assert!(!x.exists());
    assert_eq!(fs::read_dir(&d).unwrap().count(), 1, "nothing but the scene");
}

#[test]
fn run_writes_the_trace_to_standard_output_with_a_dash() {
    let d = scratch("stdout");
    let p = scene_copy(&d, "pendulum_small.ron", Some(3));
    let o = umirope(&["run", p.to_str().unwrap(), "--trace", "-"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8(o.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert!(lines[0].starts_with("frame,rope,"), "{text}");
    // a header and one row per rope per state, and no summary mixed in
    assert_eq!(lines.len(), 1 + 4, "{text}");
}

#[cfg(unix)]
#[test]
fn run_writes_through_a_device_without_replacing_it() {
    let d = scratch("device");
    let p = scene_copy(&d, "pendulum_small.ron", Some(3));
    let o = umirope(&["run", p.to_str().unwrap(), "--png", "/dev/null"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(!fs::metadata("/dev/null").unwrap().is_file());
}

#[test]
fn run_names_a_directory_output_and_leaves_no_temporary() {
    let d = scratch("dir");
    let p = scene_copy(&d, "pendulum_small.ron", Some(3));
    let sub = d.join("sub");
    fs::create_dir(&sub).unwrap();
    let o = umirope(&["run", p.to_str().unwrap(), "--png", sub.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("directory"));
    assert_eq!(fs::read_dir(&d).unwrap().count(), 2, "the scene and the folder only");
}

fn peak_kib(scene: &Path, gif: &Path) -> u64 {
    let o = Command::new(env!("CARGO_BIN_EXE_umirope"))
        .args(["run", scene.to_str().unwrap(), "--gif", gif.to_str().unwrap()])
        .env("UMIROPE_PEAK_RSS", "1")
        .output()
        .expect("runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let err = String::from_utf8_lossy(&o.stderr);
    let line = err.lines().find_map(|l| l.strip_prefix("peak rss: ")).expect("the peak is printed");
    line.trim_end_matches(" kB").trim().parse().expect("kB")
}

/// The GIF is streamed to its encoder: a run ten times longer (and with
/// its 101 pictures instead of 21) peaks within 10% of the same memory.
#[cfg(target_os = "linux")]
#[test]
fn run_gif_peak_memory_does_not_grow_with_the_frame_count() {
    let d = scratch("peak");
    // a big picture, so that holding the frames would show
    let mut text = fs::read_to_string(asset("wrap_post.ron")).unwrap();
    assert!(text.contains("width: 480, height: 480"));
    text = text.replacen("width: 480, height: 480", "width: 512, height: 512", 1);
    let base = |frames: u32| {
        let at = text.find("frames:").unwrap();
        let end = at + text[at..].find(',').unwrap();
        let mut t = text.clone();
        t.replace_range(at..end, &format!("frames: {frames}"));
        let p = d.join(format!("s{frames}.ron"));
        fs::write(&p, t).unwrap();
        p
    };
    let (short, long) = (base(60), base(600));
    let a = peak_kib(&short, &d.join("a.gif"));
    let b = peak_kib(&long, &d.join("b.gif"));
    println!("peak rss: 60 frames {a} kB, 600 frames {b} kB");
    assert!((b as f64) <= (a as f64) * 1.10, "60 frames {a} kB, 600 frames {b} kB");
}
