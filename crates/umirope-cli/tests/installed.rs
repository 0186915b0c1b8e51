//! The `umirope` binary installed away from the checkout: a copy of the
//! built binary in a temporary folder, run there with a `PATH` and a `HOME`
//! that lead nowhere near the checkout. It finds its default scenes inside
//! itself, its scene arguments in the current folder, and writes to the
//! current folder's `out/`, never into the checkout it was built in.

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::SystemTime;

/// The checkout (the tests may read it; the binary may not).
fn checkout() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// A temporary "installation": `<tmp>/bin/umirope`, a `HOME` and a work
/// folder, all outside the checkout.
struct Install {
    root: PathBuf,
}

impl Install {
    fn new(name: &str) -> Self {
        let root = std::env::temp_dir().join(format!("umirope-installed-{name}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&root);
        for d in ["bin", "home", "work"] {
            fs::create_dir_all(root.join(d)).expect("temp folders");
        }
        fs::copy(env!("CARGO_BIN_EXE_umirope"), root.join("bin/umirope")).expect("copies the binary");
        let here = fs::canonicalize(&root).expect("canonical");
        let repo = fs::canonicalize(checkout()).expect("canonical");
        assert!(!here.starts_with(&repo), "the temporary folder must be away from the checkout");
        Self { root }
    }

    fn work(&self) -> PathBuf {
        self.root.join("work")
    }

    /// `umirope ARGS` in the work folder, with nothing of the build's
    /// environment.
    ///
    /// A binary just copied can be busy for a moment: a test beside this
    /// one that forks while the copy is open hands its child the copy's
    /// write handle until the child execs (ETXTBSY), so that is retried.
    fn run(&self, args: &[&str]) -> Output {
        const ETXTBSY: i32 = 26;
        let mut tries = 0;
        loop {
            let o = Command::new(self.root.join("bin/umirope"))
                .args(args)
                .current_dir(self.work())
                .env_clear()
                .env("PATH", self.root.join("bin"))
                .env("HOME", self.root.join("home"))
                .output();
            match o {
                Err(e) if e.raw_os_error() == Some(ETXTBSY) && tries < 100 => {
                    tries += 1;
                    std::thread::sleep(std::time::Duration::from_millis(20));
                }
                o => return o.expect("runs"),
            }
        }
    }
}

impl Drop for Install {
    fn drop(&mut self) {
        let _ = fs::remove_dir_all(&self.root);
    }
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// Every file under `dir` (recursively) with its size and modification
/// time: what a run that writes into `dir` changes.
fn snapshot(dir: &Path) -> BTreeMap<PathBuf, (u64, Option<SystemTime>)> {
    let mut out = BTreeMap::new();
    let Ok(entries) = fs::read_dir(dir) else { return out };
    for e in entries.flatten() {
        let p = e.path();
        let Ok(m) = e.metadata() else { continue };
        if m.is_dir() {
            out.extend(snapshot(&p));
        } else {
            out.insert(p, (m.len(), m.modified().ok()));
        }
    }
    out
}

/// The asset folder's scene names: what the binary embeds.
fn asset_names() -> Vec<String> {
    let mut names: Vec<String> = fs::read_dir(checkout().join("assets/scenes"))
        .expect("assets/scenes")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".ron"))
        .collect();
    names.sort();
    names
}

/// `umirope` with no arguments writes `./out/seed_grid.png` and `.gif` in
/// the current folder, and nothing in the checkout.
#[test]
fn the_default_job_writes_to_the_current_folder_not_the_checkout() {
    let i = Install::new("default");
    let before = (snapshot(&checkout().join("out")), snapshot(&checkout().join("assets")));
    let o = i.run(&[]);
    let (out, err) = (text(&o.stdout), text(&o.stderr));
    assert!(o.status.success(), "{err}");
    assert!(out.contains("| rope"), "the comparison table: {out}");
    assert!(out.contains("wrote out/seed_grid.png\nwrote out/seed_grid.gif\n"), "{out}");
    let png = fs::read(i.work().join("out/seed_grid.png")).expect("./out/seed_grid.png");
    let gif = fs::read(i.work().join("out/seed_grid.gif")).expect("./out/seed_grid.gif");
    assert!(png.starts_with(b"\x89PNG") && gif.starts_with(b"GIF89a"));
    // the work folder holds out/ and nothing else; the checkout is as it was
    let made: Vec<PathBuf> = snapshot(&i.work()).into_keys().collect();
    assert_eq!(made, [i.work().join("out/seed_grid.gif"), i.work().join("out/seed_grid.png")]);
    assert_eq!((snapshot(&checkout().join("out")), snapshot(&checkout().join("assets"))), before);
}

/// A scene file in the current folder, by a relative path; its pictures
/// where they were named, relative to the current folder.
#[test]
fn run_reads_a_scene_file_from_the_current_folder() {
    let i = Install::new("file");
    // a name no built-in scene has: only the file can answer
    let src = fs::read_to_string(checkout().join("assets/scenes/pendulum_small.ron")).expect("reads");
    fs::write(i.work().join("my_scene.ron"), &src).expect("writes");
    let o = i.run(&["run", "my_scene.ron", "--frames", "20", "--png", "pic.png"]);
    let (out, err) = (text(&o.stdout), text(&o.stderr));
    assert!(o.status.success(), "{err}");
    assert!(out.contains(": 20 frames on the 16.16 core") && out.contains("wrote png pic.png"), "{out}");
    assert!(fs::read(i.work().join("pic.png")).expect("./pic.png").starts_with(b"\x89PNG"));
    let o = i.run(&["compare", "my_scene.ron", "--frames", "20"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(text(&o.stdout).contains("| rope"), "{}", text(&o.stdout));
}

/// A bare name with no such file is the built-in scene; a file of that
/// name in the current folder wins over it.
#[test]
fn a_built_in_scene_by_name_and_a_file_before_it() {
    let i = Install::new("builtin");
    let o = i.run(&["run", "wrap_post.ron", "--frames", "30"]);
    let (out, err) = (text(&o.stdout), text(&o.stderr));
    assert!(o.status.success(), "{err}");
    assert!(out.contains("30 frames on the 16.16 core") && out.contains("rope 0 wrapping: "), "{out}");
    let o = i.run(&["compare", "pendulum_small.ron", "--frames", "30"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(text(&o.stdout).contains("| rope"), "{}", text(&o.stdout));
    // a play scene's refusal names the built-in scene as such
    let o = i.run(&["compare", "play_gap.ron"]);
    assert!(!o.status.success());
    let err = text(&o.stderr);
    assert!(err.starts_with("error: play_gap.ron (built in): compare cannot check"), "{err}");
    assert!(err.contains("`umirope run play_gap.ron`"), "{err}");
    // a wrap_post.ron of the user's own, which does not wrap, is the one run
    let src = fs::read_to_string(checkout().join("assets/scenes/pendulum_small.ron")).expect("reads");
    fs::write(i.work().join("wrap_post.ron"), src).expect("writes");
    let o = i.run(&["run", "wrap_post.ron", "--frames", "30"]);
    let out = text(&o.stdout);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(!out.contains("wrapping"), "the file, not the built-in scene: {out}");
}

/// A scene that is neither a file nor a built-in scene: code 2, naming the
/// path and every built-in scene. A path with a folder never falls back.
#[test]
fn a_missing_scene_names_the_path_and_the_built_in_scenes() {
    let i = Install::new("missing");
    for arg in ["nope.ron", "sub/wrap_post.ron", "./wrap_post.ron"] {
        let o = i.run(&["run", arg]);
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{arg}: {err}");
        assert!(o.stdout.is_empty(), "{arg}");
        assert!(err.starts_with(&format!("error: {arg}: not found")), "{err}");
        for name in asset_names() {
            assert!(err.contains(&name), "{arg}: {name} not named: {err}");
        }
    }
    // --help says how a scene is found and names the built-in scenes
    let o = i.run(&["--help"]);
    let out = text(&o.stdout);
    assert!(o.status.success() && out.contains("relative to the current folder") && out.contains("built-in"), "{out}");
    for name in asset_names() {
        assert!(out.contains(&name), "{name} not in --help: {out}");
    }
    assert!(!i.work().join("out").exists(), "an error writes nothing");
}

/// `report` measures the built-in scenes and writes to `./out/report/`
/// by default, nothing under the checkout (it wrote to the checkout's
/// `target/umirope-report/`).
#[test]
fn the_report_writes_to_the_current_folder() {
    let i = Install::new("report");
    let watched = || (snapshot(&checkout().join("out")), snapshot(&checkout().join("target/umirope-report")));
    let before = watched();
    let o = i.run(&["report", "--quick"]);
    let (out, err) = (text(&o.stdout), text(&o.stderr));
    assert!(o.status.success(), "{err}");
    assert!(out.contains("wrote out/report/report.md"), "{out}");
    let md = fs::read_to_string(i.work().join("out/report/report.md")).expect("./out/report/report.md");
    // the error table names every asset scene that does not wrap
    assert!(md.contains("pendulum_wide.ron") && md.contains("seed_grid.ron"), "{md}");
    assert_eq!(watched(), before);
}
