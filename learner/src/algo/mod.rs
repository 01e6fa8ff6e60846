//! The algorithms a learner can train, behind one trait, so that every
//! comparison goes through the same pipeline (same workers, seeds, scenario
//! and phase adjustment), and the maths they are built from. Nothing here
//! does I/O: `crate::server` feeds them and publishes what they learn.

pub mod adam;
pub mod autograd;
pub mod baselines;
pub mod config;
pub mod ddpg;
pub mod dqn;
pub mod gamma;
pub mod nets;
pub mod qlearning;
pub mod replay;

use anyhow::Result;
use common::model::Scenario;
use common::splits::adjustment::PhaseLayout;

/// The one list of algorithms, shared with the worker and the command line.
pub use common::algo::{Algo, UnknownAlgo};

use self::baselines::Baseline;
use self::config::DdpgConfig;
use self::ddpg::Ddpg;
use self::dqn::{Dqn, DqnConfig};
use self::qlearning::{QLearning, QLearningConfig};
use self::replay::{Batch, Dims, Transition};
use common::algo::ControlMode;

/// A transition as ingested, with what only some algorithms need beside
/// it: the baseline simulation's speed scores at the step's start and end
/// (Q-learning's state is the agent's scores minus these).
#[derive(Debug, Clone, PartialEq)]
pub struct Observation {
    pub transition: Transition,
    pub baseline_state: Vec<f32>,
    pub baseline_next_state: Vec<f32>,
}

/// What one learner update reports.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StepStats {
    pub critic_loss: f64,
    /// Before clipping: the paper's convergence signal.
    pub actor_grad_norm: f64,
}

/// A learning (or non-learning) controller as the learner holds it.
pub trait Algorithm: Send {
    /// Which algorithm this is; its name is sent with every policy.
    fn algo(&self) -> Algo;
    /// Whether the learner should run updates at all.
    fn learns(&self) -> bool;
    /// Transitions per update.
    fn batch_size(&self) -> usize;
    /// Transitions to collect before the first update.
    fn warmup(&self) -> usize;
    /// Updates between two published policy versions.
    fn updates_per_policy(&self) -> u64;
    /// One update on a batch with discount factor `gamma`.
    fn update(&mut self, batch: &Batch, gamma: f64) -> Result<StepStats>;
    /// The policy the workers run (for DDPG: the target actor as safetensors).
    fn policy_bytes(&self) -> Result<Vec<u8>>;
    /// Everything needed to resume exactly.
    fn save_state(&self) -> Result<Vec<u8>>;
    fn load_state(&mut self, bytes: &[u8]) -> Result<()>;
    /// Whether the learner hands this algorithm every ingested transition
    /// once, in arrival order (`observe`), instead of sampling batches from
    /// the replay buffer (`update`).
    fn observes(&self) -> bool {
        false
    }
    /// Learns from transitions just ingested, with discount factor `gamma`.
    fn observe(&mut self, _observations: &[Observation], _gamma: f64) -> Result<StepStats> {
        Ok(StepStats::default())
    }
    /// Episodes completed so far, before a policy is published (e.g. for an
    /// exploration rate that decays per episode).
    fn set_episodes_completed(&mut self, _episodes: u64) {}
}

/// The widths of `algo`'s transitions on `scenario`: per detector and
/// controlled phase in `splits` mode, one junction's green rows in `phases`.
pub fn dims(algo: Algo, scenario: &Scenario, layout: &PhaseLayout) -> Dims {
    match algo.mode() {
        ControlMode::Splits => Dims::per_detector(scenario.detectors.len(), layout.n_actions()),
        ControlMode::Phases => dqn::phase_dims(scenario),
    }
}

/// A fresh `algo` for a scenario and its phase layout; the learning ones
/// take their settings from `ddpg`, `qlearning` and `dqn`.
pub fn make(
    algo: Algo,
    scenario: &Scenario,
    layout: &PhaseLayout,
    ddpg: &DdpgConfig,
    qlearning: &QLearningConfig,
    dqn: &DqnConfig,
) -> Result<Box<dyn Algorithm>> {
    let n_det = scenario.detectors.len();
    Ok(match algo {
        Algo::Ddpg => Box::new(Ddpg::new(n_det, layout, ddpg)?),
        Algo::QLearning => Box::new(QLearning::new(scenario, layout, qlearning)?),
        Algo::Dqn => Box::new(Dqn::new(scenario, dqn)?),
        Algo::Random | Algo::Fixed | Algo::Webster | Algo::MaxPressure | Algo::Greedy => {
            Box::new(Baseline::new(algo, scenario, layout)?)
        }
    })
}
