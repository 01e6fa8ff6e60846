//! The control surface every simulation backend offers the episode runner.

use common::measures::{DetectorInterval, TripSummary};

/// A running simulation of one scenario with one seed.
///
/// Traffic lights are addressed by their position in `Scenario::controlled_tls`
/// order is not required: `tl` is an index into `Net::tl_logics`.
pub trait Simulation {
    /// Current simulated time in s.
    fn time(&self) -> f64;
    /// Simulation step length in s.
    fn step_length(&self) -> f64;
    /// Advance until simulated time reaches `until` (or the scenario's end).
    fn advance_to(&mut self, until: f64) -> Result<(), BackendError>;
    /// Whether the scenario's end time is reached.
    fn finished(&self) -> bool;
    /// Every detector's aggregate since the previous call (in `Scenario::detectors`
    /// order), resetting the aggregation.
    fn take_detector_intervals(&mut self) -> Result<Vec<DetectorInterval>, BackendError>;
    /// Set the phase durations of traffic light `tl` (index into `Net::tl_logics`),
    /// one per phase in program order, from now on. Giving every phase its own
    /// duration changes nothing.
    fn set_phase_durations(&mut self, tl: usize, durations: &[f64]) -> Result<(), BackendError>;
    /// Trip measures so far (final once `finished()`).
    fn summary(&mut self) -> Result<TripSummary, BackendError>;
}

#[derive(Debug, thiserror::Error)]
pub enum BackendError {
    #[error("{0}")]
    Invalid(String),
    #[error("SUMO: {0}")]
    Sumo(String),
}
