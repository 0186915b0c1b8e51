//! The C contract of `include/umirope.h`, checked by a C client written
//! against the header alone (`tests/c/contract.c`): the path limit, the
//! reel's limits, the split frame's order, one push an end a frame, a
//! damaged or re-made scenery, the domain's edge, events with no array,
//! the corners' order, what a refused wrap leaves, the wrapping frame's
//! cache (a cache, not state), and the unchecked wrapping frame.

mod common;

use std::process::Command;

/// Every check `contract.c` runs, by the name it prints: each must print
/// `ok`, so a check that stops running is a failure too.
const CHECKS: &[&str] = &[
    "path limit: init, ends at opposite corners of the domain, every variant",
    "path limit: init, ends 32767 px apart accepted, 32767 px + 1 raw refused",
    "path limit: init in the variant's metric (Manhattan, ends at +-11000 px)",
    "path limit: set_variant re-measures the path",
    "path limit: push_point",
    "path limit: set_end",
    "set_reel: limits that leave out the set length are refused, as the header says",
    "split frame: wrap and constrain without an advance are refused",
    "split frame: a second advance, or a constrain before the wrap, is refused",
    "split frame: every other stepping call is refused while it is open",
    "split frame: set_substeps, throw and release are refused while it is open",
    "split frame: advance, wrap, constrain is wrap_step bit for bit, and a snapshot mid-frame resumes it",
    "push: a second push of an end in one frame is refused; the frame takes one",
    "push: every frame call takes the frame's pushes (wrap_step, step, step_all_unchecked, wrap_advance)",
    "push: the frame's velocity change is the one push, not the sum",
    "scenery: every single-bit flip of a UmiropeScenery is refused by every call, and the rope is unchanged",
    "scenery: two made from one level are equal bytewise, whatever the memory held before",
    "domain: |x| <= 16384 - 2^-16 px; -16384 px itself is outside, for ropes and for shapes",
    "events: a null array with capacity 0 takes none (all dropped); with capacity > 0 it is NULL_POINTER",
    "corners: a box's from min clockwise on screen; a polygon's clockwise on screen, from v0 if stored so, else from its last vertex",
    "refused wrap: one REFUSED event; the rope then lies through the solid, no collision, no event, until it swings back",
    "cache: wrap_step_cached and the split frame's cached calls are the uncached ones bit for bit, whatever cache they are given (zeroed, another rope's, another scenery's, stale, null)",
    "cache: every single-bit flip of a UmiropeWrapCache, and caches of any byte, give the uncached frame",
    "cache: a refused cached call changes neither the rope nor the cache; a misaligned cache is MISALIGNED",
    "unchecked wrap: wrap_step_unchecked is wrap_step_cached bit for bit on ropes the library writes \
     (three variants, Rigid and Arc, every end collision, a release and a throw, sceneries changing, \
     caches kept, shared or mixed with checked calls)",
    "unchecked wrap: what it refuses, wrap_step_cached refuses with the same status, and nothing changes \
     (rope, cache, events)",
    "unchecked wrap: any bytes in a rope's storage or its cache give a defined, bounded frame \
     (random damage to ropes the library wrote, caches of any byte: the call returns, and a refusal is \
     the checked call's and changes nothing)",
    "version: umirope_version() is UMIROPE_VERSION, packed from its major, minor and patch",
    "desc: umirope_rope_desc_default() makes the rope it describes, and a field set on it is kept",
];

#[test]
fn c_client_from_the_header_alone_finds_every_promise_kept() {
    let lib = common::staticlib();
    let ws = common::workspace();
    let exe = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("umirope-c-contract");
    let cc = std::env::var_os("CC").unwrap_or_else(|| "cc".into());
    let out = Command::new(&cc)
        .args(["-std=c11", "-O2", "-Wall", "-Wextra", "-Wpedantic", "-Werror"])
        .arg("-I")
        .arg(ws.join("crates/umirope-ffi/include"))
        .arg(ws.join("crates/umirope-ffi/tests/c/contract.c"))
        .arg(&lib)
        .arg("-o")
        .arg(&exe)
        .output()
        .unwrap_or_else(|e| panic!("could not run the C compiler {cc:?}: {e}"));
    assert!(out.status.success(), "compiling contract.c failed:\n{}", String::from_utf8_lossy(&out.stderr));

    let run = Command::new(&exe).output().expect("run the C client");
    let text = String::from_utf8_lossy(&run.stdout);
    eprintln!("{text}");
    let failed: Vec<&str> = text.lines().filter(|l| l.starts_with("FAIL")).collect();
    assert!(failed.is_empty(), "broken promises:\n{}", failed.join("\n"));
    assert!(run.status.success(), "the C client failed:\n{text}\n{}", String::from_utf8_lossy(&run.stderr));
    for name in CHECKS {
        assert!(text.lines().any(|l| l == format!("ok   {name}")), "check {name:?} did not report ok:\n{text}");
    }
    let ran = text.lines().filter(|l| l.starts_with("ok   ")).count();
    assert_eq!(ran, CHECKS.len(), "contract.c runs checks this list does not name:\n{text}");
}
