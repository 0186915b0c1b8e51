#![allow(missing_docs)]
use std::hint::black_box;
use umirope::{Config, End, Fx, LinLut, MagnitudeLin, Rope, Solve, Vec2, fx};
type T = Rope<Fx, MagnitudeLin<256>, LinLut<256>, 16>;
#[inline(never)]
fn step_it(r: &mut T) { r.step(); }
fn main() {
    let slack = std::env::args().count() > 1;
    let cfg = Config::default().with_gravity(Vec2::new(fx!(0), fx!(0.25))).with_solve(Solve::Arc);
    let mut r = T::new(End::locked(Vec2::new(fx!(160), fx!(20))), End::free(Vec2::new(fx!(210), fx!(106.6025404))), if slack { fx!(32767) } else { fx!(100) }, cfg).unwrap();
    let f: fn(&mut T) = black_box(step_it);
    for _ in 0..1000 { f(black_box(&mut r)); }
    black_box(r);
}
