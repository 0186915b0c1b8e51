//! The machine a run measured: CPU model, cores, `rustc`, and the load
//! average, read from `/proc` (unknown or NaN where it is not there).

use std::fs;

use serde::{Deserialize, Serialize};

/// The machine a run measured.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Machine {
    /// `/proc/cpuinfo`'s model name.
    pub cpu: String,
    /// Logical cores.
    pub cores: u64,
    /// `rustc --version`, if it runs.
    pub rustc: Option<String>,
    /// `/proc/loadavg` (1, 5, 15 min) before measuring.
    pub load_before: [f64; 3],
    /// `/proc/loadavg` after.
    pub load_after: [f64; 3],
}

/// `/proc/loadavg`'s 1, 5 and 15 minute figures (NaN where unreadable).
#[must_use]
pub fn loadavg() -> [f64; 3] {
    let text = fs::read_to_string("/proc/loadavg").unwrap_or_default();
    let mut it = text.split_whitespace().map(|x| x.parse().unwrap_or(f64::NAN));
    [it.next().unwrap_or(f64::NAN), it.next().unwrap_or(f64::NAN), it.next().unwrap_or(f64::NAN)]
}

/// This machine, with `load_before` as measured before the run and the
/// load average now as `load_after`.
#[must_use]
pub fn machine(load_before: [f64; 3]) -> Machine {
    let cpu = fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|t| {
            t.lines()
                .find(|l| l.starts_with("model name"))
                .map(|l| l.split(':').nth(1).unwrap_or("").trim().to_string())
        })
        .unwrap_or_else(|| "unknown".into());
    let cores = std::thread::available_parallelism().map_or(0, |n| n.get() as u64);
    let rustc = std::process::Command::new("rustc")
        .arg("--version")
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string());
    Machine { cpu, cores, rustc, load_before, load_after: loadavg() }
}
