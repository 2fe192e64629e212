//! SUMO co-simulation through libsumo (or traci), embedded with pyo3. Every pyo3 call of the
//! crate lives under this module; the rest of the crate sees only Rust types and
//! `crate::error::Error` (SUMO's and Python's failures as `Error::Sumo`).
//!
//! - `venv`: finds (or creates) the Python venv that has libsumo; pure Rust, no Python.
//! - `conv`: starts the embedded interpreter, and is the one place where Python exceptions
//!   become `Error`.
//! - `runtime`: `Runtime` (the venv, the interpreter, libsumo and `bridge.py` loaded once) and
//!   `Simulation`, the one owner of a run's start, step and close on either backend; runs can
//!   follow one another in one process.
//! - `bridge` (+ `bridge.py`, its Python side): `Bridge`, a `Simulation` plus the EV and the
//!   cameras, with typed results (`Observation`, `Person`, `EvState`, `Route`, `CameraPoi`;
//!   `Stepped` and `Collision` from `runtime`).
//! - `profile`: where a run's time goes (`goalcom bench sumo --profile`); free when off.
//! - `safety`: the hazard rule and the body distances (pure functions).
//! - `perception`: what a sensor can see: camera sectors and vehicles hiding persons (pure).
//! - `demand`: the run's route files and where its EV is defined, checked before SUMO starts.
//! - `scenario`: what SUMO runs: a `.sumocfg`, or a network with its route and additional files.
//! - `cosim`: the controller: SUMO → semantic frames → the grid's rules → the EV's speed.
//! - `fleet`: the one loop that drives SUMO for 1..N controlled vehicles (the single EV is a
//!   fleet of one).
//! - `callable`: a Python callable as the city or the vehicle (`--policy python:MODULE:FUNCTION`).
//! - `train`: the grid's learners and the one protocol trained in the co-simulation (`train sumo`).

pub mod bridge;
pub mod callable;
mod conv;
pub mod cosim;
pub mod demand;
pub mod fleet;
pub mod perception;
pub mod profile;
pub mod runtime;
pub mod safety;
pub mod scenario;
pub mod venv;

pub use runtime::{Backend, Runtime, Simulation, Stepped};
pub use venv::{Search, Source, Venv};
