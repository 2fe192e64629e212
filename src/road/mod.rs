//! The paper's 1D cell road (§3): pedestrians, environment, and the road as a pipeline world
//! (trained and evaluated by [`crate::protocol`]).

pub mod binomial;
pub mod cells;
pub mod chain;
pub mod config;
pub mod env;
pub mod world;
