//! A pendulum built with the public API and stepped for ten seconds at
//! 60 frames a second: the rope is a plain value on the stack (no heap, no
//! float), and std is used only to print where its free end is.
//!
//! `cargo run --release -p umirope --example pendulum`

use umirope::{Config, End, Error, FoldedRope, Solve, Vec2, fx};

fn main() -> Result<(), Error> {
    // a hook in the ceiling and a lure 60 px away at rest, 30° off the
    // vertical (x = 60·sin 30°, y = 60·cos 30°)
    let hook = End::locked(Vec2::new(fx!(100), fx!(20)));
    let lure = End::free(Vec2::new(fx!(130), fx!(71.9615242)));
    let cfg = Config::default().with_solve(Solve::Arc).with_gravity(Vec2::new(fx!(0), fx!(0.25)));
    let mut rope = FoldedRope::<4>::new(hook, lure, fx!(60), cfg)?;
    for second in 1..=10 {
        for _ in 0..60 {
            rope.step();
        }
        let end = rope.b().pos;
        println!("t = {second:2} s: end B at ({}, {}) px, excess {} px", end.x, end.y, rope.excess());
    }
    Ok(())
}
