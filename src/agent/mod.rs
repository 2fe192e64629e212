//! The two learning agents: the vehicle's speed policy and the city's transmit policy.

pub mod city;
pub mod learning;
pub mod standard;
pub mod vehicle;
