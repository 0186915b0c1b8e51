//! Bit-exact determinism: a golden hash of the 16.16 trace of every asset
//! scene, pinned here — a scene's input track included, so a recorded play
//! session (`play_gap.ron`) is a regression test too. Fixed point makes this meaningful: the same inputs
//! give the same bits on any machine, in debug and in release (CI runs this
//! file in both profiles).
//!
//! If a change to the core moves these hashes, it changed the simulation:
//! say why in the commit, then re-pin with
//! `cargo test --test determinism -- --nocapture`.

use umirope_harness::scene::{load, scenes_dir};

/// (scene file, FNV-1a of its 600-frame 16.16 trace).
const GOLDEN: &[(&str, u64)] = &[
    ("lure_throw.ron", 0xcb851cfd6807b95e),
    ("pendulum_small.ron", 0x64ab10c4407f1989),
    ("pendulum_wide.ron", 0x8df5b5b5fe08ea44),
    // a play session: the scene's input track (throw, reel, pump, release,
    // throw) replayed; its sliding end takes the core's exact end
    // collision, as on every CPU
    ("play_gap.ron", 0x0b35517afc4c4b81),
    ("seed_grid.ron", 0x083e904a7d08eaf0),
    ("seed_grid_bouncy.ron", 0x9228da8e08b1f085),
    ("umihara.ron", 0x92f6fe09572d1a2b),
    ("wrap_cave.ron", 0x024f89b34ecc1337),
    ("wrap_hook_box.ron", 0x2011a6cf5d979a8b),
    ("wrap_peg.ron", 0xd68b80ac63c68c55),
    ("wrap_post.ron", 0x6bb1d996e739d7e8),
    ("wrap_shared_corners.ron", 0x1c723e40512b639c),
];

/// The harness's golden trace hash of an asset scene
/// ([`umirope_harness::golden::trace_hash`]).
fn trace_hash(file: &str) -> u64 {
    let scene = load(scenes_dir().join(file)).expect("loads");
    umirope_harness::golden::trace_hash(&scene).expect("builds")
}

#[test]
fn golden_trace_hashes() {
    let mut files: Vec<String> = umirope_harness::scene::asset_scenes()
        .expect("scenes")
        .iter()
        .map(|p| p.file_name().expect("file").to_string_lossy().into_owned())
        .collect();
    files.sort();
    let got: Vec<(String, u64)> = files.iter().map(|f| (f.clone(), trace_hash(f))).collect();
    for (f, h) in &got {
        println!("    (\"{f}\", {h:#018x}),");
    }
    let want: Vec<(String, u64)> = GOLDEN.iter().map(|(f, h)| (f.to_string(), *h)).collect();
    assert_eq!(got, want, "a trace changed (or a scene was added): see the module doc");
}
