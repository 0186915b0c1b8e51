//! The scripts build where cargo builds: no script names a path under a
//! literal `target/` folder, so each honours `CARGO_TARGET_DIR` (as
//! `"${CARGO_TARGET_DIR:-target}"`, say).

use std::fs;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Where `line` names a path rooted at a literal `target/` folder: the
/// word starts there (after a space, a quote, `=`, `(` or `./`), not after
/// a variable or a folder of its own (`$out/target`, `fuzz/target`).
fn literal_target(line: &str) -> Option<usize> {
    let code = line.trim_start();
    if code.starts_with('#') {
        return None;
    }
    let b = line.as_bytes();
    line.match_indices("target/").map(|(i, _)| i).find(|&i| {
        let before = if i >= 2 && &line[i - 2..i] == "./" {
            i.checked_sub(3).map(|k| b[k])
        } else {
            i.checked_sub(1).map(|k| b[k])
        };
        let start = if i >= 2 && &line[i - 2..i] == "./" { i - 2 } else { i };
        // `${CARGO_TARGET_DIR:-target}/…` is the default of the variable itself
        let in_default = line[..start].ends_with(":-");
        !in_default && matches!(before, None | Some(b' ' | b'"' | b'\'' | b'=' | b'('))
    })
}

#[test]
fn scripts_honour_cargo_target_dir() {
    let mut files: Vec<PathBuf> = fs::read_dir(root().join("scripts"))
        .expect("scripts/")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "sh"))
        .collect();
    files.push(root().join(".ci/run"));
    files.sort();
    assert!(files.len() > 10, "{files:?}");
    let mut found = Vec::new();
    for f in &files {
        let text = fs::read_to_string(f).expect("reads");
        for (n, line) in text.lines().enumerate() {
            if literal_target(line).is_some() {
                found.push(format!("{}:{}: {line}", f.file_name().unwrap().to_string_lossy(), n + 1));
            }
        }
    }
    assert!(found.is_empty(), "paths under a literal target/:\n{}", found.join("\n"));
}

#[test]
fn the_check_sees_a_literal_target_and_not_a_variable() {
    assert!(literal_target("bin=target/release/umirope").is_some());
    assert!(literal_target("./target/release/umirope run x").is_some());
    assert!(literal_target("python3 x.py target/criterion").is_some());
    assert!(literal_target(r#"bin="$target_dir/release/umirope""#).is_none());
    assert!(literal_target(r#"target_dir="${CARGO_TARGET_DIR:-target}""#).is_none());
    assert!(literal_target(r#""${CARGO_TARGET_DIR:-target}/release/umirope" run"#).is_none());
    assert!(literal_target("# goes to target/fuzz-logs").is_none());
    assert!(literal_target(r#"rom="$target/thumbv4t-none-eabi/release/x""#).is_none());
}
