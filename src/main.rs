//! The workspace's default binary: `cargo run --release` with no arguments
//! compares the seed's 2×2 grid against the f64 reference and writes its
//! pictures under `out/`. It is the `umirope` CLI (see
//! `umirope_harness::cli`), so it takes the same arguments.

fn main() -> std::process::ExitCode {
    umirope_harness::cli::main_with_args(std::env::args_os())
}
