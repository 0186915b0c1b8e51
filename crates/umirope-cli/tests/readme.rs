//! README's "How fast, measured" bullets against the generated files under
//! `docs/report/` they quote: every figure in the bullets is computed here
//! from its file, and no other figure may appear in them.

use std::fs;
use std::path::PathBuf;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn read(rel: &str) -> String {
    fs::read_to_string(root().join(rel)).unwrap_or_else(|e| panic!("{rel}: {e}"))
}

/// The rows of the first Markdown table after the line starting with
/// `after` (the file's start if empty), each split into trimmed cells; the
/// header first, the `|---|` line left out.
fn table(md: &str, after: &str) -> Vec<Vec<String>> {
    let start = if after.is_empty() { 0 } else { md.find(after).unwrap_or_else(|| panic!("no {after:?}")) };
    md[start..]
        .lines()
        .skip_while(|l| !l.starts_with('|'))
        .take_while(|l| l.starts_with('|'))
        .filter(|l| !l.starts_with("|---"))
        .map(|l| l.trim().trim_matches('|').split('|').map(|c| c.trim().to_string()).collect())
        .collect()
}

/// The number in column `col` of every row `pick` takes.
fn column(t: &[Vec<String>], col: &str, pick: impl Fn(&[String]) -> bool) -> Vec<f64> {
    let k = t[0].iter().position(|h| h == col).unwrap_or_else(|| panic!("no column {col:?} in {:?}", t[0]));
    let v: Vec<f64> = t[1..]
        .iter()
        .filter(|r| pick(r))
        .map(|r| r[k].trim_end_matches('×').replace(',', "").parse().unwrap_or_else(|e| panic!("{:?}: {e}", r[k])))
        .collect();
    assert!(!v.is_empty(), "no row for {col:?}");
    v
}

fn cell(t: &[Vec<String>], row: &str, col: &str) -> f64 {
    let v = column(t, col, |r| r[0] == row);
    assert_eq!(v.len(), 1, "{row:?}");
    v[0]
}

fn min_max(v: &[f64]) -> (f64, f64) {
    (v.iter().copied().fold(f64::INFINITY, f64::min), v.iter().copied().fold(f64::NEG_INFINITY, f64::max))
}

/// `1234` as `1,234`.
fn thousands(x: f64) -> String {
    let s = format!("{x:.0}");
    let mut out = String::new();
    for (i, c) in s.chars().enumerate() {
        if i > 0 && (s.len() - i) % 3 == 0 {
            out.push(',');
        }
        out.push(c);
    }
    out
}

/// The figures the bullets must say, each as the README writes it.
fn expected() -> Vec<String> {
    let ins = read("docs/report/instructions.md");
    let main = table(&ins, "");
    let minimal = table(&ins, "Minimal forms");
    let ratio = |r: &[String]| r[0] == "rsqrt256 folded" && r[1] == "Arc taut";
    let inter = table(&read("docs/report/interleaved.md"), "");
    let crit = table(&read("docs/report/criterion.md"), "");
    let peers = table(&read("docs/report/peers.md"), "");
    let mean = |name: &str| {
        let r = crit.iter().find(|r| r[0] == name).unwrap_or_else(|| panic!("{name}"));
        r[1].trim_end_matches(" µs").parse::<f64>().unwrap()
    };
    let c_abi = table(&read("docs/report/c-abi.md"), "## Time a rope-step");
    let (u1, u64_) = (
        min_max(&column(&c_abi, "unchecked × Rust", |r| r[1] == "1")),
        min_max(&column(&c_abi, "unchecked × Rust", |r| r[1] == "64")),
    );
    let checked = min_max(&column(&c_abi, "checked × Rust", |_| true));
    let report = read("docs/report/report.md");
    let snes = report.lines().find(|l| l.starts_with("SNES")).expect("the SNES paragraph");
    let after = |key: &str| -> f64 {
        let rest = &snes[snes.find(key).unwrap_or_else(|| panic!("{key}")) + key.len()..];
        rest.split_whitespace().next().unwrap().parse().unwrap()
    };
    // criterion's folded step over its plain f64 step: in the peers group
    // and in the taut group
    let criterion_folded = (
        cell(&peers, "peers/16.16 rsqrt256 folded", "× peers/plain f64"),
        mean("taut/16.16 rsqrt256 folded") / mean("taut/plain f64"),
    );
    let (c_lo, c_hi) = min_max(&[criterion_folded.0, criterion_folded.1]);
    vec![
        format!("{:.0} instructions", cell(&main, "rsqrt256 folded", "Arc taut")),
        format!("{:.0} a slack one", cell(&main, "rsqrt256 folded", "slack")),
        format!("within {:.2}×", column(&minimal, "core / minimal", ratio)[0]),
        format!("within {:.2}× of it", min_max(&column(&minimal, "core / minimal", |_| true)).1),
        format!("{:.2}× the time of a plain f64 step", cell(&inter, "16.16 rsqrt256 folded", "× plain f64")),
        format!("Manhattan is {:.2}×", cell(&inter, "16.16 manhattan+lut256+0", "× plain f64")),
        format!("as f64 is {:.2}×", cell(&inter, "f64 core", "× plain f64")),
        format!("at {c_lo:.2}–{c_hi:.2}×"),
        format!("one rope in {:.2}–{:.2}×", u1.0, u1.1),
        format!("64 in {:.2}–{:.2}×", u64_.0, u64_.1),
        format!("at {:.1}–{:.1}×", checked.0, checked.1),
        format!("takes {:.0}× the plain f64", cell(&peers, "peers/rapier2d RopeJoint", "× peers/plain f64")),
        format!("chain {:.0}×", cell(&peers, "peers/jakobsen chain 32x10", "× peers/plain f64")),
        format!("{} cycles a frame", thousands(after("folded**,"))),
        format!("{} of them", thousands(after("multiplies"))),
    ]
}

/// The bullets of README's "How fast, measured", joined into one line each.
fn bullets() -> Vec<String> {
    let readme = read("README.md");
    let start = readme.find("## How fast, measured").expect("the section");
    let section = &readme[start..];
    let section = &section[..section[3..].find("\n## ").map_or(section.len(), |e| e + 3)];
    let mut out: Vec<String> = Vec::new();
    for l in section.lines() {
        if let Some(b) = l.strip_prefix("- ") {
            out.push(b.to_string());
        } else if let (Some(last), true) = (out.last_mut(), l.starts_with("  ")) {
            last.push(' ');
            last.push_str(l.trim());
        }
    }
    out
}

/// Numbers of `s` standing alone (not part of a name like `f64`,
/// `rsqrt256` or `c-figures`).
fn numbers(s: &str) -> Vec<String> {
    let b = s.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if b[i].is_ascii_digit()
            && (i == 0 || !(b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_' || b[i - 1] == b'-'))
        {
            let j = i + s[i..].find(|c: char| !(c.is_ascii_digit() || c == '.' || c == ',')).unwrap_or(s.len() - i);
            let n = s[i..j].trim_end_matches(['.', ',']);
            if !(j < b.len() && (b[j].is_ascii_alphabetic() || b[j] == b'_')) {
                out.push(n.to_string());
            }
            i = j;
        } else {
            i += 1;
        }
    }
    out
}

#[test]
fn the_readme_speed_bullets_quote_the_generated_reports() {
    let bullets = bullets();
    assert_eq!(bullets.len(), 5, "{bullets:#?}");
    let text = bullets.join("\n");
    let expected = expected();
    for e in &expected {
        assert!(text.contains(e.as_str()), "README's How fast bullets should say {e:?}:\n{text}");
    }
    // every figure in the bullets is one of those (the counts that name a
    // setup, not a measurement, aside: 64 ropes, the 32-particle chain,
    // criterion's 100-frame iterations)
    let known: Vec<String> = expected.iter().flat_map(|e| numbers(e)).collect();
    for n in numbers(&text) {
        assert!(
            known.contains(&n) || ["64", "32", "100"].contains(&n.as_str()),
            "README's How fast bullets say {n}, which no generated file gives:\n{text}"
        );
    }
}
