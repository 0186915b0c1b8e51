//! Shared by the integration tests: the C build of the library, made once
//! per test binary in its own target directory (so it never clobbers or
//! waits on the workspace's own build).

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

/// The workspace root.
pub fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").canonicalize().expect("workspace root")
}

/// `cargo build -p umirope-ffi --release --features panic-handler` with
/// `panic = "abort"`: the library exactly as a C engine links it. Returns
/// the path of `libumirope_ffi.a`.
pub fn staticlib() -> PathBuf {
    static LIB: OnceLock<PathBuf> = OnceLock::new();
    LIB.get_or_init(|| {
        let target = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("umirope-ffi-c");
        let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
        let out = Command::new(cargo)
            .current_dir(workspace())
            .args(["build", "-p", "umirope-ffi", "--release", "--features", "panic-handler"])
            .args(["--config", "profile.release.panic=\"abort\""])
            .env("CARGO_TARGET_DIR", &target)
            .output()
            .expect("run cargo");
        assert!(out.status.success(), "building the C library failed:\n{}", String::from_utf8_lossy(&out.stderr));
        let lib = target.join("release/libumirope_ffi.a");
        assert!(lib.is_file(), "{} was not built", lib.display());
        lib
    })
    .clone()
}
