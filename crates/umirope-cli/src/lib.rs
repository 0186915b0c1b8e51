//! # umirope-cli
//!
//! The `umirope` command over the harness: [`cli`] (argument parsing and
//! the subcommands `run`, `compare`, `report`, `view`), [`report`] (the
//! accuracy / ops / time report as JSON, Markdown and plots), [`render`]
//! (PNG and GIF pictures of a run), [`viewer`] (the desktop viewer),
//! [`play`] (its play mode, `view --play`) and [`window`] (what the two
//! share on screen: the 60 Hz step and the status strip); [`builtin`] embeds the asset
//! scenes, so the binary needs no checkout to run.
//! Everything it shows is computed by `umirope-harness`; nothing here
//! simulates.

pub mod builtin;
pub mod cli;
pub mod error;
pub mod output;
#[cfg(feature = "viewer")]
pub mod play;
pub mod render;
pub mod report;
#[cfg(feature = "viewer")]
pub mod viewer;
#[cfg(feature = "viewer")]
pub mod window;
