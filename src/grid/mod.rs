//! The paper's 2D semantic grid (§4): crossing pedestrians, crosswalks, city cameras, the
//! influence regions of eq. (4); the run loop, training and evaluation. The agents see only
//! [`crate::frame::SemanticFrame`]s.

pub mod config;
pub mod env;
pub mod eval;
pub mod run;
pub mod train;
