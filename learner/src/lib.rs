//! The learner side of greenwave.
pub mod adam;
pub mod autograd;
pub mod config;
pub mod ddpg;
pub mod gamma;
pub mod nets;
pub mod replay;
