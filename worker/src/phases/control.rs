//! Training-free controllers of the `phases` mode: max-pressure and greedy
//! (RESCO's definitions, `common::phases::pressure`), the scenario's own program
//! (never selects) and uniform random choice, each among the greens the
//! min/max-green guards allow.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::backend::BackendError;
use crate::phases::episode::{JunctionView, PhaseController};

/// The controller names `phase_controller` knows.
pub const PHASE_CONTROLLERS: &[&str] = &["max-pressure", "greedy", "fixed", "random"];

/// Never selects: every junction runs its own program, as the baseline does.
pub struct OwnProgram;

impl PhaseController for OwnProgram {
    fn begin_episode(&mut self, _seed: u64) {}
    fn decide(&mut self, junctions: &[JunctionView<'_>]) -> Vec<Option<usize>> {
        vec![None; junctions.len()]
    }
}

/// Max-pressure: the allowed green with the most halting vehicles on its
/// in-lanes less those on its out-lanes.
pub struct MaxPressure;

impl PhaseController for MaxPressure {
    fn begin_episode(&mut self, _seed: u64) {}
    fn decide(&mut self, junctions: &[JunctionView<'_>]) -> Vec<Option<usize>> {
        junctions
            .iter()
            .map(|j| common::phases::pressure::max_pressure(j.program, j.readings, j.allowed))
            .collect()
    }
}

/// Greedy (RESCO's MaxWave): the allowed green with the most vehicles
/// queued or approaching on its in-lanes.
pub struct Greedy;

impl PhaseController for Greedy {
    fn begin_episode(&mut self, _seed: u64) {}
    fn decide(&mut self, junctions: &[JunctionView<'_>]) -> Vec<Option<usize>> {
        junctions
            .iter()
            .map(|j| common::phases::pressure::greedy(j.program, j.readings, j.allowed))
            .collect()
    }
}

/// A uniformly random allowed green at every decision, seeded per episode.
pub struct RandomPhases {
    rng: ChaCha8Rng,
}

impl Default for RandomPhases {
    fn default() -> Self {
        RandomPhases {
            rng: ChaCha8Rng::seed_from_u64(0),
        }
    }
}

impl PhaseController for RandomPhases {
    fn begin_episode(&mut self, seed: u64) {
        self.rng = ChaCha8Rng::seed_from_u64(seed ^ 0x7068_6173_6573_0000);
    }
    fn decide(&mut self, junctions: &[JunctionView<'_>]) -> Vec<Option<usize>> {
        junctions
            .iter()
            .map(|j| {
                let allowed: Vec<usize> = (0..j.allowed.len()).filter(|&k| j.allowed[k]).collect();
                (!allowed.is_empty()).then(|| allowed[self.rng.gen_range(0..allowed.len())])
            })
            .collect()
    }
}

/// The controller called `name` (one of [`PHASE_CONTROLLERS`]).
pub fn phase_controller(name: &str) -> Result<Box<dyn PhaseController + Send>, BackendError> {
    Ok(match name {
        "max-pressure" => Box::new(MaxPressure),
        "greedy" => Box::new(Greedy),
        "fixed" => Box::new(OwnProgram),
        "random" => Box::new(RandomPhases::default()),
        other => {
            return Err(BackendError::Invalid(format!(
                "phase controller '{other}': expected one of {}",
                PHASE_CONTROLLERS.join(", ")
            )))
        }
    })
}
