//! The learner as a service: workers join over gRPC, run the episodes the
//! scheduler hands out and stream transitions, which the store keeps and a
//! training thread learns from; every new policy goes back to them.
//!
//! `run` wires the pieces together: `resume` rebuilds the run from its
//! state directory (`store`), `trainer` is the training thread, `service`
//! answers gRPC and `http` serves metrics and the dashboard. What they share
//! is `shared::Shared`: the run's fixed facts, the `state` behind one lock
//! (counters, the `scheduler`'s episodes and worker table, the evaluation
//! window) and the dashboard's `episode_log`. `config` is the process's
//! settings.

pub mod config;
pub mod episode_log;
pub mod http;
mod resume;
pub mod run;
pub mod scheduler;
pub mod service;
pub mod shared;
pub mod state;
pub mod store;
mod trainer;
