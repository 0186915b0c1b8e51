//! `include/umirope.h` is what cbindgen makes of `src/lib.rs` and its
//! modules, byte for byte: the committed header is never stale.
//! `UMIROPE_BLESS=1` rewrites it. The doc comments cbindgen copies are
//! written in C's names (`umirope_step()`, `UMIROPE_STATUS_CORRUPT`), with
//! no rustdoc link markup.

use std::path::Path;

/// CamelCase → SCREAMING_SNAKE_CASE, as cbindgen renames
/// (`Rsqrt256Folded` → `RSQRT256_FOLDED`).
fn screaming(name: &str) -> String {
    let mut s = String::new();
    for (i, c) in name.chars().enumerate() {
        if c.is_ascii_uppercase() && i > 0 {
            s.push('_');
        }
        s.push(c.to_ascii_uppercase());
    }
    s
}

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

/// The header's comments speak C: no rustdoc link markup, no Rust path to
/// one of its own types or functions.
#[test]
fn header_comments_use_c_names() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let header = std::fs::read_to_string(dir.join("include/umirope.h")).expect("the header");
    for (n, line) in header.lines().enumerate() {
        let rust = line.contains("[`") || line.contains("crate::");
        let path = line.split('`').skip(1).step_by(2).any(|code| code.starts_with("Umirope") && code.contains("::"));
        assert!(!rust && !path, "line {} of the header names a Rust item: {line}", n + 1);
    }
}

/// The header's `UMIROPE_VARIANT_*` list is the core's variant table: one
/// entry per row, in table order, each named after the row
/// (`Rsqrt256Folded` is `UMIROPE_VARIANT_RSQRT256_FOLDED`) and numbered by
/// its place.
#[test]
fn header_lists_every_variant_of_the_core_table() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let header = std::fs::read_to_string(dir.join("include/umirope.h")).expect("the header");
    let listed: Vec<(String, u32)> = header
        .lines()
        .filter_map(|l| {
            let (name, value) = l.trim().strip_suffix(',')?.split_once(" = ")?;
            let name = name.strip_prefix("UMIROPE_VARIANT_")?;
            Some((name.to_string(), value.parse().ok()?))
        })
        .collect();
    let want: Vec<(String, u32)> =
        umirope::Variant::ALL.iter().map(|v| (screaming(&format!("{v:?}")), v.id())).collect();
    assert_eq!(listed, want, "the header's variants are not the core's table");
    assert!(header.contains(&format!("#define UMIROPE_VARIANT_COUNT {}", want.len())));
}
