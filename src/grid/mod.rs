//! The paper's 2D semantic grid (§4): crossing pedestrians, crosswalks, city cameras, the
//! influence regions of eq. (4), and the grid as a pipeline world (trained and evaluated by
//! [`crate::protocol`]). The agents see only [`crate::frame::SemanticFrame`]s.

pub mod config;
pub mod env;
pub mod world;
