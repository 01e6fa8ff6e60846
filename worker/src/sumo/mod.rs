//! The `sumo` backend: Eclipse SUMO driven over TraCI by greenwave's own
//! client.
//!
//! - [`codec`]: TraCI's framing and typed values, pure functions over bytes.
//! - [`client`]: the TCP connection to SUMO, one round trip at a time, with
//!   time-outs.
//! - [`process`]: finding and starting SUMO (for the backend, the tests and
//!   the examples alike), keeping the process from outliving its owner.
//! - [`files`]: the scenario's files as SUMO options, and the detector file
//!   greenwave writes when the scenario has none.
//! - [`options`]: [`SumoOptions`] and [`StepMode`].
//! - [`lane_data`]: a plain run writing SUMO's `laneData`, read back per
//!   lane and edge (for `compare --explain`).
//! - `sim`: [`SumoSim`], the [`crate::backend::Simulation`] over SUMO;
//!   `session`: what both step modes share (process, connection, clock,
//!   watched lights, failure state); `interval` (the default: a few round trips
//!   per episode step) and `per_step` (one round trip per simulation step,
//!   the reference) each step SUMO and fold its answers their own way;
//!   `program` edits traffic-light programs for interval mode; `phases`
//!   holds chosen greens (interval mode) and reads lane-area detectors.

pub mod client;
pub mod codec;
pub mod files;
mod interval;
pub mod lane_data;
pub mod options;
mod per_step;
mod phases;
pub mod process;
mod program;
mod session;
mod sim;

pub use options::{StepMode, SumoOptions};
pub use process::{find_sumo, SumoBinary};
pub use sim::SumoSim;
