//! SUMO co-simulation through libsumo, embedded with pyo3. Every pyo3 call of the crate lives
//! under this module; the rest of the crate sees only Rust types and `crate::error::Error`.
//!
//! - `venv`: finds (or creates) the Python venv that has libsumo; pure Rust, no Python.
//! - `runtime`: the embedded interpreter, `Runtime` and the `Simulation` handle.
//! - `conv`: the one place where Python exceptions become `Error`.

pub mod bridge;
mod conv;
pub mod cosim;
pub mod runtime;
pub mod venv;

pub use runtime::{Runtime, Simulation};
pub use venv::{Search, Source, Venv};
