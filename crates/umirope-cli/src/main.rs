//! `umirope`: run, compare and draw scenes, report, view. See [`umirope_cli::cli`].

fn main() -> std::process::ExitCode {
    umirope_cli::cli::main_with_args(std::env::args_os())
}
