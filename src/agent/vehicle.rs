//! The vehicle's Table 1 states and speed actions: see [`crate::domain::VehicleState`] and
//! [`crate::domain::VehicleAction`]; this module gives the paper's expected table.

use crate::domain::{VehicleAction, VehicleState};

/// The paper's expected actions of Table 1 as a table over state indices: S0 slow, S1 idle,
/// S2 slow, S3 fast.
pub fn table1() -> Vec<usize> {
    VehicleState::ALL
        .iter()
        .map(|s| s.table1().index())
        .collect()
}

/// Number of vehicle states.
pub const STATES: usize = VehicleState::COUNT;
/// Number of vehicle actions.
pub const ACTIONS: usize = VehicleAction::COUNT;
