//! Links the umirope core into a `#![no_std]` static library with its own
//! panic handler. If anything in the core's dependency graph pulled in
//! `std`, the two panic handlers would clash and this would not build.

#![no_std]

use umirope::{Config, End, FxRope, Magnitude, MagnitudeLut, Manhattan, Octagonal, Rope, Vec2, fx};

/// Steps one rope of each metric for `frames` frames and returns a checksum
/// of end B's position, so every variant is compiled to machine code.
#[unsafe(no_mangle)]
pub extern "C" fn umirope_nostd_check(frames: u32) -> i32 {
    let a = End::locked(Vec2::new(fx!(0), fx!(0)));
    let b = End::free(Vec2::new(fx!(30), fx!(40)));
    let cfg = Config::rigid().with_gravity(Vec2::new(fx!(0), fx!(0.25)));
    let mut sum = 0i32;
    if let Ok(mut r) = FxRope::<4>::new(a, b, fx!(50), cfg) {
        sum = sum.wrapping_add(run(&mut r, frames));
    }
    if let Ok(mut r) = Rope::<_, MagnitudeLut<256, 1>, umirope::Lut<256, 1>, 4>::new(a, b, fx!(50), cfg) {
        sum = sum.wrapping_add(run(&mut r, frames));
    }
    if let Ok(mut r) = Rope::<_, Manhattan, umirope::Lut<256, 0>, 4>::new(a, b, fx!(50), cfg) {
        sum = sum.wrapping_add(run(&mut r, frames));
    }
    if let Ok(mut r) = Rope::<_, Octagonal, umirope::IntTable<256>, 4>::new(a, b, fx!(50), cfg) {
        sum = sum.wrapping_add(run(&mut r, frames));
    }
    let _ = Magnitude;
    sum
}

fn run<M: umirope::Metric, R: umirope::Recip>(r: &mut Rope<umirope::Fx, M, R, 4>, frames: u32) -> i32 {
    for _ in 0..frames {
        r.step();
    }
    r.b().pos.x.to_bits() ^ r.b().pos.y.to_bits()
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    loop {}
}
