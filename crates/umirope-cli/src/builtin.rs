//! The built-in scenes: every file of `assets/scenes/` embedded in the
//! binary, so the installed `umirope` needs no checkout.
//!
//! A scene argument is a path, relative to the current folder. When no file
//! is there and the argument is a bare file name (no folder part), the
//! built-in scene of that name is used: `umirope run wrap_post.ron` works
//! from any folder. A file on disk always wins over a built-in scene.

use std::path::{Component, Path, PathBuf};

use umirope_harness::scene::{self, SceneError};
use umirope_harness::spec::Scene;

use crate::error::CliError;

/// `(file name, text)` of each built-in scene, sorted by name: the files of
/// `assets/scenes/` when the binary was built.
pub const SCENES: &[(&str, &str)] = &[
    ("lure_throw.ron", include_str!("../../../assets/scenes/lure_throw.ron")),
    ("pendulum_small.ron", include_str!("../../../assets/scenes/pendulum_small.ron")),
    ("pendulum_wide.ron", include_str!("../../../assets/scenes/pendulum_wide.ron")),
    ("play_gap.ron", include_str!("../../../assets/scenes/play_gap.ron")),
    ("seed_grid.ron", include_str!("../../../assets/scenes/seed_grid.ron")),
    ("seed_grid_bouncy.ron", include_str!("../../../assets/scenes/seed_grid_bouncy.ron")),
    ("umihara.ron", include_str!("../../../assets/scenes/umihara.ron")),
    ("wrap_cave.ron", include_str!("../../../assets/scenes/wrap_cave.ron")),
    ("wrap_hook_box.ron", include_str!("../../../assets/scenes/wrap_hook_box.ron")),
    ("wrap_peg.ron", include_str!("../../../assets/scenes/wrap_peg.ron")),
    ("wrap_post.ron", include_str!("../../../assets/scenes/wrap_post.ron")),
    ("wrap_shared_corners.ron", include_str!("../../../assets/scenes/wrap_shared_corners.ron")),
];

/// The names of the built-in scenes, comma-separated.
#[must_use]
pub fn names() -> String {
    SCENES.iter().map(|(n, _)| *n).collect::<Vec<_>>().join(", ")
}

/// The `--help` paragraph on scene arguments and the built-in scenes.
#[must_use]
pub fn help() -> String {
    format!(
        "A SCENE is a path relative to the current folder. When there is no such file and SCENE is a bare \
         file name, the built-in scene of that name is used (every scene of the project's assets/scenes/, \
         embedded in the binary): {}.",
        names()
    )
}

/// How a built-in scene is named in messages: `seed_grid.ron (built in)`.
#[must_use]
pub fn label(name: &str) -> PathBuf {
    PathBuf::from(format!("{name} (built in)"))
}

/// The built-in scene `name` (a file name such as `seed_grid.ron`), parsed;
/// `None` if there is none of that name.
///
/// # Errors
/// The embedded text does not parse (a defect the tests catch).
pub fn get(name: &str) -> Option<Result<(PathBuf, Scene), SceneError>> {
    let (name, src) = SCENES.iter().find(|(n, _)| *n == name)?;
    let path = label(name);
    Some(scene::parse(&path, src).map(|s| (path, s)))
}

/// The built-in scene `name`, which exists (the CLI's defaults).
///
/// # Errors
/// `name` is no built-in scene, or does not parse.
pub fn named(name: &str) -> Result<(PathBuf, Scene), CliError> {
    Ok(get(name).ok_or_else(|| CliError::NoScene { path: PathBuf::from(name), builtins: names() })??)
}

/// A bare file name: one normal component, no folder.
fn bare(path: &Path) -> Option<&str> {
    let mut c = path.components();
    match (c.next(), c.next()) {
        (Some(Component::Normal(n)), None) => n.to_str(),
        _ => None,
    }
}

/// Loads the scene argument `path`: the file, or — when there is no such
/// file and `path` is a bare file name — the built-in scene of that name.
/// Returns the name to show in messages (the path, or
/// `name.ron (built in)`) and the scene.
///
/// # Errors
/// [`CliError::NoScene`] naming the path and the built-in scenes when
/// neither exists; the scene's own error when it does not load.
pub fn load(path: &Path) -> Result<(PathBuf, Scene), CliError> {
    match scene::load(path) {
        Ok(s) => Ok((path.to_path_buf(), s)),
        Err(SceneError::NotFound { .. }) => match bare(path).and_then(get) {
            Some(r) => Ok(r?),
            None => Err(CliError::NoScene { path: path.to_path_buf(), builtins: names() }),
        },
        Err(e) => Err(e.into()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The embedded set is the asset folder, file for file and byte for
    /// byte: a scene added to `assets/scenes/` must be added here.
    #[test]
    fn the_built_in_scenes_are_the_asset_folder() {
        let files = scene::asset_scenes().expect("assets/scenes");
        let names: Vec<String> =
            files.iter().map(|p| p.file_name().expect("a name").to_string_lossy().into_owned()).collect();
        let embedded: Vec<&str> = SCENES.iter().map(|(n, _)| *n).collect();
        assert_eq!(names, embedded);
        for (p, (_, src)) in files.iter().zip(SCENES) {
            assert_eq!(std::fs::read_to_string(p).expect("reads"), *src, "{}", p.display());
        }
    }

    #[test]
    fn every_built_in_scene_parses() {
        for (name, _) in SCENES {
            let (path, _) = get(name).expect("listed").unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(path, Path::new(&format!("{name} (built in)")));
        }
    }

    #[test]
    fn only_a_bare_name_falls_back_to_a_built_in_scene() {
        assert_eq!(bare(Path::new("wrap_post.ron")), Some("wrap_post.ron"));
        for p in ["./wrap_post.ron", "x/wrap_post.ron", "/wrap_post.ron", "..", ""] {
            assert_eq!(bare(Path::new(p)), None, "{p}");
        }
        let missing = Path::new("no-such-folder-here/wrap_post.ron");
        let err = load(missing).map(|_| ()).unwrap_err().to_string();
        assert!(err.starts_with("no-such-folder-here/wrap_post.ron: not found"), "{err}");
        assert!(err.contains("wrap_post.ron, wrap_shared_corners.ron"), "{err}");
    }
}
