//! Any bytes given to the scene parser, then (if they parse) to the
//! validator and a short run: an error is fine, a panic is a bug.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Ok(scene) = umirope_harness::scene::parse("fuzz.ron", text) {
        // a parsed scene has been validated: it must build and run
        let mut s = scene;
        s.frames = s.frames.min(60);
        let frames = s.frames;
        let _ = umirope_harness::sim::run::<umirope::Fx>(&s, frames).expect("a validated scene builds");
    }
});
