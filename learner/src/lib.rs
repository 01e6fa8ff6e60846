//! The learner side of greenwave, in two halves: `algo`, the algorithms and
//! their maths (no I/O), and `server`, the process that feeds them
//! transitions from workers and publishes their policies.
pub mod algo;
pub mod server;
