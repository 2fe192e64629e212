//! Batch evaluation: a plan (configs × demands × seeds × policies × SUMO options, or the cell
//! road's and the grid's rates × seeds × policies) run as one worker process per run, with a
//! resumable `results.csv`, deterministic shards and their merge.
//!
//! - `plan.rs`: the plan file, its validation, its runs, their keys and the plan id.
//! - `results.rs`: the columns of `results.csv`, reading, appending, merging.
//! - `run.rs`: one run as a worker process, and the pool that runs them.
//! - `progress.rs`: the progress bar, or plain log lines.

pub mod plan;
pub mod progress;
pub mod results;
pub mod run;

pub use plan::{fnv1a64, Plan, PlanSpec, Run, Seeds, Shard, World};
pub use progress::Progress;
pub use results::{columns, MergeReport, ResultsFile, Row};
pub use run::{execute, run_pool, Finished};
