//! One file per subcommand; `main.rs` only parses and dispatches. Each command returns a
//! [`report::Report`] (its `Display` is what the binary prints); `cli_args.rs` holds the flags
//! (and the `run` that returns the report) of the commands whose files take plain values.

pub mod args;
pub mod batch;
pub mod bench;
pub mod bench_batch;
pub mod bench_profile;
pub mod cli_args;
pub mod config;
pub mod demo;
pub mod doctor;
pub mod eval;
pub mod fleet;
pub mod merge;
pub mod plot;
pub mod report;
pub mod sumo;
pub mod sweep;
pub mod sweep_channel;
pub mod sweep_fleet;
pub mod train;
