//! The learner side of greenwave.
pub mod adam;
pub mod algo;
pub mod autograd;
pub mod baselines;
pub mod config;
pub mod core;
pub mod ddpg;
pub mod gamma;
pub mod http;
pub mod nets;
pub mod qlearning;
pub mod replay;
pub mod run;
pub mod service;
pub mod store;
