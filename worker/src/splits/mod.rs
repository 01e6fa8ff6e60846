//! The `splits` mode's episodes on the worker: every episode step the
//! controller gives each controlled phase a duration factor from the
//! agent simulation's speed scores, the adjustment re-splits the cycle,
//! and the step's detector readings against the baseline's make one
//! transition.
//!
//! - [`episode`]: the paired agent+baseline episode and its cursor;
//! - [`policy`]: policies as workers hold them (decoded from the learner's
//!   bytes, for every algorithm) and the `splits` controller that runs them.

pub mod episode;
pub mod policy;
