//! Any bytes given to the scene parser, then — if they parse, so the scene
//! is validated — a run of up to 600 frames on the 16.16 core, a comparison
//! against the f64 reference, and (with `--features pictures`) the PNG and
//! GIF writers. An error is fine; a panic, an end outside the domain, a
//! locked end that moves, or a NaN is a bug.
//!
//! The work per input is budgeted (ropes × frames, picture area), so one
//! input cannot stall the fuzzer. The seeds, committed, are the asset
//! scenes in `fuzz/seeds/scene_parser/`: pass that folder after the corpus,
//! `cargo fuzz run scene_parser fuzz/corpus/scene_parser fuzz/seeds/scene_parser`.
#![no_main]

use libfuzzer_sys::fuzz_target;
use umirope_harness::measure::compare::compare;
use umirope_harness::sim::Sim;

/// Rope-frames one input may run.
const BUDGET: u32 = 20_000;
/// The domain: |x|, |y| ≤ 16384 − 2⁻¹⁶ px.
const LIMIT: f64 = 16384.0 - 1.0 / 65536.0;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let Ok(mut s) = umirope_harness::scene::parse("fuzz.ron", text) else { return };
    let ropes = u32::try_from(s.ropes.len()).unwrap_or(u32::MAX).max(1);
    s.frames = s.frames.min(600).min(BUDGET / ropes).max(1);
    // a parsed scene has been validated: it must build and run
    let mut sim = Sim::new::<umirope::Fx>(&s).expect("a validated scene builds");
    let first = sim.snapshots();
    for _ in 0..s.frames {
        sim.step().expect("a validated scene runs");
        for (i, (now, then)) in sim.snapshots().iter().zip(&first).enumerate() {
            for p in [now.a, now.b] {
                assert!(p.iter().all(|x| x.is_finite() && x.abs() <= LIMIT), "rope {i} left the domain: {p:?}");
            }
            let carried = |side| s.ropes[i].drive.as_ref().is_some_and(|d| d.side == side);
            if s.ropes[i].a.locked && !carried(umirope_harness::spec::SideSpec::A) {
                assert_eq!(now.a_bits, then.a_bits, "rope {i}: a locked end A moved");
            }
            if s.ropes[i].b.locked && !carried(umirope_harness::spec::SideSpec::B) {
                assert_eq!(now.b_bits, then.b_bits, "rope {i}: a locked end B moved");
            }
        }
    }
    // the comparison runs the reference beside it; a short one
    let c = compare::<umirope::Fx>(&s, s.frames.min(120)).expect("a validated scene compares");
    let _ = c.to_string();
    #[cfg(feature = "pictures")]
    pictures(&s, &sim.snapshots());
});

#[cfg(feature = "pictures")]
fn pictures(s: &umirope_harness::spec::Scene, snaps: &[umirope_harness::backend::Snapshot]) {
    use umirope_cli::render;
    // a picture of at most a million pixels
    if u64::from(s.view.width) * u64::from(s.view.height) > 1 << 20 {
        return;
    }
    let canvas = render::draw(s, snaps, &[], s.frames);
    let mut png = Vec::new();
    render::encode_png(&mut png, &canvas).expect("a drawn canvas encodes");
    let mut gif =
        render::GifStream::new(Vec::new(), canvas.width, canvas.height, 5).expect("a drawn canvas fits a GIF");
    gif.push(&canvas).expect("one frame");
    gif.push(&canvas).expect("two frames");
    assert!(!gif.finish().expect("the trailer").is_empty());
}
