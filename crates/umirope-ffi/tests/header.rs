//! `include/umirope.h` is what cbindgen makes of `src/lib.rs` now: the
//! committed header is never stale. `UMIROPE_BLESS=1` rewrites it.

use std::path::Path;

#[test]
fn committed_header_is_current() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let config = cbindgen::Config::from_file(dir.join("cbindgen.toml")).expect("cbindgen.toml");
    let bindings = cbindgen::Builder::new()
        .with_config(config)
        .with_src(dir.join("src/lib.rs"))
        .generate()
        .expect("cbindgen could not generate the header");
    let mut fresh = Vec::new();
    bindings.write(&mut fresh);
    let fresh = String::from_utf8(fresh).expect("utf-8 header");
    let path = dir.join("include/umirope.h");
    if std::env::var_os("UMIROPE_BLESS").is_some() {
        std::fs::write(&path, &fresh).expect("write the header");
        return;
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    if committed != fresh {
        let line = committed.lines().zip(fresh.lines()).position(|(a, b)| a != b);
        panic!(
            "{} is stale (first difference at line {}); regenerate it with\n  \
             UMIROPE_BLESS=1 cargo test -p umirope-ffi --test header",
            path.display(),
            line.map_or_else(|| "end".to_string(), |l| (l + 1).to_string()),
        );
    }
}
