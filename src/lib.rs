//! goalcom: goal-oriented ("effective") communication for cooperative driving.
//!
//! A smart city and an ego vehicle learn, by tabular Q-learning on a semantic picture of the
//! road, to drive fast and safely while the city sends almost nothing. See ARCHITECTURE.md.

pub mod agent;
pub mod batch;
pub mod channel;
pub mod checks;
pub mod cmd;
pub mod domain;
pub mod error;
pub mod frame;
pub mod frames;
pub mod geometry;
pub mod grid;
pub mod io;
pub mod lock;
pub mod message;
pub mod metrics;
pub mod objects;
pub mod pipeline;
pub mod policy;
pub mod protocol;
#[cfg(feature = "python")]
pub mod py;
pub mod receiver;
pub mod record;
pub mod request;
pub mod rewards;
pub mod rich;
pub mod road;
pub mod seed;
pub mod signals;
pub mod sumo;
pub mod sumo_train;
pub mod world;
