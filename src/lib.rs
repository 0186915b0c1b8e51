//! The suite package of the umirope workspace: it owns the cross-crate
//! tests (`tests/`) and benches (`benches/`) and has no code of its own.
//! It links the core, the wrap crate, the reference and the harness —
//! never the CLI — so `cargo test` builds no CLI, window or image crate.
