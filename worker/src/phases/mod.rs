//! The `phases` mode's episodes on the worker: every decision interval
//! each controlled junction may switch to another green of its program,
//! chosen from its lane-area detectors' counts; one transition per
//! junction and decision, rewarded by halting vehicles.
//!
//! - [`episode`]: the paired agent+baseline episode, its cursor and the
//!   junctions' observations;
//! - [`control`]: the training-free controllers (max-pressure, greedy,
//!   random, the own program);
//! - [`policy`]: a learning run's controller (the newest `dqn` network,
//!   ε-greedy on explore episodes).

pub mod control;
pub mod episode;
pub mod policy;
