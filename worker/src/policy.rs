//! Policies as workers hold them: decoded from the learner's policy bytes,
//! swapped in whenever a newer version arrives, and read by the simulation
//! thread without ever waiting on the network.

use std::sync::Arc;

use common::actor::{adjusted_durations, NoiseConfig, NoiseState, PolicyActor};
use common::phase::PhaseLayout;
use tokio::sync::watch;

use crate::episode::{Action, Controller};

/// A decoded policy of one version.
pub enum PolicyModel {
    /// DDPG's target actor.
    Actor(PolicyActor),
}

pub struct LoadedPolicy {
    pub version: u64,
    pub model: PolicyModel,
}

/// Decodes the bytes of a `WatchPolicy` version for `algo`.
pub fn decode(
    algo: &str,
    version: u64,
    bytes: &[u8],
    layout: &PhaseLayout,
) -> Result<LoadedPolicy, String> {
    let model = match algo {
        "ddpg" => PolicyModel::Actor(PolicyActor::from_safetensors(bytes, layout)?),
        other => {
            return Err(format!(
                "policy for algorithm '{other}': this worker does not know it"
            ))
        }
    };
    Ok(LoadedPolicy { version, model })
}

/// The controller an episode runs: the newest policy the worker holds, with
/// exploration noise on explore episodes.
pub struct PolicyController {
    pub layout: PhaseLayout,
    pub policy: watch::Receiver<Option<Arc<LoadedPolicy>>>,
    pub noise_config: NoiseConfig,
    noise: Option<NoiseState>,
}

impl PolicyController {
    pub fn new(
        layout: PhaseLayout,
        policy: watch::Receiver<Option<Arc<LoadedPolicy>>>,
        noise_config: NoiseConfig,
    ) -> Self {
        PolicyController {
            layout,
            policy,
            noise_config,
            noise: None,
        }
    }
}

impl Controller for PolicyController {
    fn begin_episode(&mut self, seed: u64, explore: bool) {
        self.noise = explore.then(|| {
            NoiseState::new(
                self.noise_config,
                self.layout.n_actions(),
                seed ^ 0x6e6f697365,
            )
        });
    }

    fn act(&mut self, state: &[f32]) -> Action {
        let current = self.policy.borrow().clone();
        let n = self.layout.n_actions();
        let Some(p) = current else {
            // No policy yet: keep the scenario's own timings.
            return Action {
                values: vec![1.0; n],
                durations: None,
                policy_version: 0,
            };
        };
        let values = match &p.model {
            PolicyModel::Actor(actor) => actor.act(state, self.noise.as_mut()),
        };
        let durations = adjusted_durations(&self.layout, &values).ok();
        Action {
            values,
            durations,
            policy_version: p.version,
        }
    }
}
