//! The `sumo` backend: Eclipse SUMO driven over TraCI by greenwave's own
//! client.
//!
//! - [`codec`]: TraCI's framing and typed values, pure functions over bytes.
//! - [`client`]: starting SUMO, the TCP connection, time-outs, and keeping
//!   the SUMO process from outliving its owner.
//! - [`backend`]: [`SumoSim`], the [`crate::backend::Simulation`] over SUMO,
//!   with one TraCI round trip per episode step (interval mode, the
//!   default) or per simulation step (the per-step reference).

pub mod backend;
pub mod client;
pub mod codec;

pub use backend::{find_sumo, read_tripinfo, StepMode, SumoOptions, SumoSim, TripInfos};
