//! What both sides of greenwave need: the scenario model and its SUMO-format
//! readers, the cycle-preserving phase adjustment (`splits` mode), the
//! phase structure and classical controllers of the `phases` mode, the
//! traffic measures, and the algorithms by name.
//!
//! Nothing here does network I/O or reads a clock; the readers only read the
//! files they are pointed at, and the scenario catalog (`catalog`) writes
//! only the built-in scenarios into its cache folder.

pub mod algo;
pub mod catalog;
pub mod detector_groups;
pub mod error;
pub mod lane_area;
pub mod measures;
pub mod model;
pub mod phases;
pub mod policies;
pub mod router;
pub mod scenario;
pub mod splits;
pub mod sumo;
