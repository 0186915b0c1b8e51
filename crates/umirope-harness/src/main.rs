//! `umirope`: run, compare and draw scenes. See [`umirope_harness::cli`].

fn main() -> std::process::ExitCode {
    umirope_harness::cli::main_with_args(std::env::args_os())
}
