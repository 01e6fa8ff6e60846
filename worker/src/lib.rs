//! The worker side of greenwave: simulation backends (the built-in engine
//! `micro`, SUMO over TraCI) behind one `Simulation` trait, named by
//! `backend::BackendKind` and opened by `backend::open`, and the paired
//! agent+baseline episode runners (`splits`: phase durations; `phases`:
//! acyclic phase selection).

pub mod backend;
pub mod client;
pub mod micro;
pub mod phases;
pub mod splits;
pub mod sumo;
