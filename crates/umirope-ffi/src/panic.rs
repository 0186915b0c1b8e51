//! The C build's panic handler (feature `panic-handler`), and the
//! unwinder routine its link needs.

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    // Unreachable from the exported functions (see the crate doc); a
    // console has nowhere to report to, so halt here for the debugger.
    loop {
        core::hint::spin_loop();
    }
}

/// The unwinder's personality routine, which nothing calls: the C build
/// aborts on a panic (and no exported function reaches one), but the
/// precompiled `core` refers to the routine from the objects that hold its
/// formatting code, and the wrap layer's objects (which hold the `Display`
/// impls of its errors beside the code the C ABI calls) bring those in.
/// With `std` linked, `std` defines it.
#[unsafe(no_mangle)]
pub extern "C" fn rust_eh_personality() {}
