//! The paper's 1D cell road (§3): pedestrians, environment, the run loop, training and
//! evaluation.

pub mod cells;
pub mod chain;
pub mod config;
pub mod env;
pub mod eval;
pub mod run;
pub mod train;
