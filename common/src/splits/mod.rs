//! The `splits` control mode, the paper's: once per episode step (the
//! scenario's cycle, 120 simulated seconds on the paper's networks) every
//! controlled junction's phase durations are re-split from one factor per
//! controlled phase, the cycle length kept. The factors come from the
//! detectors' speed scores (DDPG's actor) or from the other algorithms'
//! rules; all of them go through the one cycle-preserving adjustment.
//!
//! - [`adjustment`]: the adjustment itself, in f64 and as the actor's f32
//!   layer, and the scenario's [`adjustment::PhaseLayout`];
//! - [`actor`]: DDPG's actor as workers run it (plain f32 inference).

pub mod actor;
pub mod adjustment;
