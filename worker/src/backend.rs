//! The control surface every simulation backend offers the episode runner,
//! the backends' names, and opening one.

use common::measures::{DetectorInterval, LaneAreaStep, TripSummary};
use common::model::Scenario;

/// A running simulation of one scenario with one seed.
///
/// Traffic lights are addressed by `tl`, an index into `Net::tl_logics`
/// (not a position in `Scenario::controlled_tls`).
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
    /// Vehicles teleported so far for standing too long (SUMO's
    /// `--time-to-teleport`), where the backend can tell: the built-in
    /// engine always, SUMO once the run has ended.
    fn teleports(&self) -> Option<u64> {
        None
    }
    /// Per-lane and per-edge traffic of the run so far, counted as SUMO's
    /// `laneData` counts it (junction-internal lanes included; ids from
    /// `net`, the scenario's network), where the backend was opened to
    /// record it ([`open_recording`]); SUMO's once the run has ended.
    fn traffic(
        &mut self,
        net: &common::model::Net,
    ) -> Result<Option<common::sumo::meandata::MeanData>, BackendError> {
        let _ = net;
        Ok(None)
    }

    // Phase selection (the `phases` control mode). A traffic light that is
    // never given a phase runs its own program, so the baseline simulation
    // and the identity controller need none of these.

    /// Show green phase `phase` (a program index that
    /// `common::phases::program::ProgramPhases` lists as green) at traffic light `tl`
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

/// A simulation backend, by the name the command line, the learner's
/// configuration and the worker protocol give it (`micro`, `sumo`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum BackendKind {
    /// The built-in engine.
    Micro,
    /// Eclipse SUMO over TraCI.
    Sumo,
}

impl BackendKind {
    /// Every backend, in the order help texts list them.
    pub const ALL: [BackendKind; 2] = [BackendKind::Micro, BackendKind::Sumo];

    /// The backend's name.
    pub fn name(self) -> &'static str {
        match self {
            BackendKind::Micro => "micro",
            BackendKind::Sumo => "sumo",
        }
    }

    /// One line on what the backend is, for help texts.
    pub fn about(self) -> &'static str {
        match self {
            BackendKind::Micro => "The built-in engine",
            BackendKind::Sumo => "Eclipse SUMO over TraCI",
        }
    }
}

impl std::fmt::Display for BackendKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for BackendKind {
    type Err = BackendError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        BackendKind::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| {
                BackendError::Invalid(format!(
                    "--backend {s}: unknown backend, expected micro or sumo"
                ))
            })
    }
}

/// Opens a simulation of `scenario` with `seed` on backend `kind`, SUMO with
/// its default options.
pub fn open(
    kind: BackendKind,
    scenario: &Scenario,
    seed: u64,
) -> Result<Box<dyn Simulation + Send>, BackendError> {
    open_recording(kind, scenario, seed, false)
}

/// [`open`], and with `record` the simulation's traffic recorded per lane
/// for [`Simulation::traffic`] (`compare --explain`): one more pass over
/// the vehicles per step in the built-in engine, SUMO's own `laneData` in
/// SUMO.
pub fn open_recording(
    kind: BackendKind,
    scenario: &Scenario,
    seed: u64,
    record: bool,
) -> Result<Box<dyn Simulation + Send>, BackendError> {
    Ok(match kind {
        BackendKind::Micro => {
            let mut sim = crate::micro::MicroSim::new(scenario, seed)?;
            if record {
                sim.record_traffic();
            }
            Box::new(sim)
        }
        BackendKind::Sumo => {
            let mut options = crate::sumo::SumoOptions::for_scenario(scenario);
            options.lane_data = record;
            Box::new(crate::sumo::SumoSim::new(scenario, seed, options)?)
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_parse_back() {
        for k in BackendKind::ALL {
            assert_eq!(k.name().parse::<BackendKind>().unwrap(), k);
            assert_eq!(k.to_string(), k.name());
        }
        let e = "sumo-gui".parse::<BackendKind>().unwrap_err().to_string();
        assert!(e.contains("sumo-gui") && e.contains("micro or sumo"), "{e}");
    }
}
