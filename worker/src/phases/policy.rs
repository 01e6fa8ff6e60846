//! The `phases` controller of a run through the learner: every junction
//! picks its next green with the newest published DQN network
//! (`common::phases::qnet`), from its block of green rows, ε-greedily on explore
//! episodes — or, in a max-pressure or greedy run, by that rule. Like the `splits`
//! controller it reads the policy from a watch channel and never waits on
//! the network; before the first policy arrives the junctions run their own
//! programs.

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

use common::algo::Algo;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use tokio::sync::watch;

use crate::phases::episode::{JunctionView, PhaseController};
use crate::splits::policy::{LoadedPolicy, PolicyModel};

pub struct QController {
    policy: watch::Receiver<Option<Arc<LoadedPolicy>>>,
    explore: bool,
    /// Seeded per episode, so exploration is reproducible from the seed.
    rng: ChaCha8Rng,
    /// The policy version of the latest decision (0: none yet), shared with
    /// whoever labels the transitions.
    version: Arc<AtomicU64>,
}

impl QController {
    pub fn new(policy: watch::Receiver<Option<Arc<LoadedPolicy>>>, explore: bool) -> QController {
        QController {
            policy,
            explore,
            rng: ChaCha8Rng::seed_from_u64(0),
            version: Arc::new(AtomicU64::new(0)),
        }
    }

    /// The version of the policy the latest decision used.
    pub fn version(&self) -> Arc<AtomicU64> {
        self.version.clone()
    }
}

impl PhaseController for QController {
    fn begin_episode(&mut self, seed: u64) {
        self.rng = ChaCha8Rng::seed_from_u64(seed ^ 0x6471_6e00);
    }

    fn decide(&mut self, junctions: &[JunctionView<'_>]) -> Vec<Option<usize>> {
        let current = self.policy.borrow().clone();
        let Some(p) = current else {
            return vec![None; junctions.len()];
        };
        self.version.store(p.version, Ordering::Relaxed);
        match &p.model {
            PolicyModel::Q(q) => junctions
                .iter()
                .map(|j| q.choose(j.features, self.explore, &mut self.rng))
                .collect(),
            PolicyModel::PhaseRule(Algo::Greedy) => junctions
                .iter()
                .map(|j| common::phases::pressure::greedy(j.program, j.readings, j.allowed))
                .collect(),
            PolicyModel::PhaseRule(_) => junctions
                .iter()
                .map(|j| common::phases::pressure::max_pressure(j.program, j.readings, j.allowed))
                .collect(),
            // Only a phases run's policies reach this controller (decode
            // checks the algorithm); anything else keeps the own programs.
            _ => vec![None; junctions.len()],
        }
    }
}
