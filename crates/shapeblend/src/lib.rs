//! placeholder

pub mod correspond;
