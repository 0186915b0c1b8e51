//! `umirope`: run, compare and draw scenes, report, view. See [`umirope_cli::cli`].
//!
//! With `UMIROPE_PEAK_RSS` set in the environment, the process prints its
//! peak resident memory (`VmHWM` of `/proc/self/status`, Linux) to standard
//! error as it exits: how the tests hold `run --gif` to a memory that does
//! not grow with the frame count.

fn main() -> std::process::ExitCode {
    let code = umirope_cli::cli::main_with_args(std::env::args_os());
    if std::env::var_os("UMIROPE_PEAK_RSS").is_some()
        && let Ok(status) = std::fs::read_to_string("/proc/self/status")
        && let Some(line) = status.lines().find(|l| l.starts_with("VmHWM:"))
    {
        eprintln!("peak rss: {}", line.trim_start_matches("VmHWM:").trim());
    }
    code
}
