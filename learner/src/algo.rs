//! The algorithms a learner can train, behind one trait, so that every
//! comparison goes through the same pipeline (same workers, seeds, scenario
//! and phase adjustment).

use anyhow::Result;

use crate::replay::{Batch, Transition};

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
    /// The `--algo` name, also sent with every policy.
    fn name(&self) -> &'static str;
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

impl Algorithm for crate::ddpg::Ddpg {
    fn name(&self) -> &'static str {
        "ddpg"
    }
    fn learns(&self) -> bool {
        true
    }
    fn batch_size(&self) -> usize {
        self.config().batch_size
    }
    fn warmup(&self) -> usize {
        self.config().warmup_transitions
    }
    fn updates_per_policy(&self) -> u64 {
        self.config().updates_per_policy
    }
    fn update(&mut self, batch: &Batch, gamma: f64) -> Result<StepStats> {
        let s = crate::ddpg::Ddpg::update(self, batch, gamma)?;
        Ok(StepStats {
            critic_loss: s.critic_loss,
            actor_grad_norm: s.actor_grad_norm,
        })
    }
    fn policy_bytes(&self) -> Result<Vec<u8>> {
        // Workers act with the target actor (DESIGN.md: the learner pushes target-actor weights).
        Ok(self.actor_weights_safetensors(true))
    }
    fn save_state(&self) -> Result<Vec<u8>> {
        Ok(crate::ddpg::Ddpg::save_state(self))
    }
    fn load_state(&mut self, bytes: &[u8]) -> Result<()> {
        Ok(crate::ddpg::Ddpg::load_state(self, bytes)?)
    }
}
