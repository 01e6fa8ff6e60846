//! The control surface every simulation backend offers the episode runner.

use common::measures::{DetectorInterval, LaneAreaStep, TripSummary};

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

    // Phase selection (the `phases` control mode). A traffic light that is
    // never given a phase runs its own program, so the baseline simulation
    // and the identity controller need none of these.

    /// Show green phase `phase` (a program index that
    /// `common::phases::ProgramPhases` lists as green) at traffic light `tl`
    /// (index into `Net::tl_logics`) and hold it until the next call. When
    /// the light shows another green, the program's own inter-phases after
    /// that green (yellow, red) play first with their own durations. When it
    /// already shows `phase`, or is in the inter-phases leading to it,
    /// nothing changes. From the first call on, the light's greens no
    /// longer end by themselves.
    fn select_green(&mut self, tl: usize, phase: usize) -> Result<(), BackendError> {
        let _ = phase;
        Err(BackendError::Invalid(format!(
            "traffic light {tl}: this backend does not support phase selection"
        )))
    }
    /// The phase traffic light `tl` shows now (program index) and for how
    /// many seconds it has shown it.
    fn current_phase(&self, tl: usize) -> Result<(usize, f64), BackendError> {
        Err(BackendError::Invalid(format!(
            "traffic light {tl}: this backend does not report its phase"
        )))
    }
    /// Every lane-area detector's last-step values (`Scenario::lane_area_detectors`
    /// order), as SUMO's `lanearea` getters return them.
    fn lane_area_steps(&mut self) -> Result<Vec<LaneAreaStep>, BackendError> {
        Err(BackendError::Invalid(
            "this backend does not measure lane-area detectors".into(),
        ))
    }
}

#[derive(Debug, thiserror::Error)]
pub enum BackendError {
    #[error("{0}")]
    Invalid(String),
    #[error("SUMO: {0}")]
    Sumo(String),
}
