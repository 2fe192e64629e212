//! One file per subcommand; `main.rs` only parses and dispatches.

pub mod args;
pub mod batch;
pub mod bench;
pub mod config;
pub mod demo;
pub mod eval;
pub mod merge;
pub mod plot;
pub mod sumo;
pub mod sweep;
pub mod sweep_channel;
pub mod train;
