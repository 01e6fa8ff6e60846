//! Policies as workers hold them: decoded from the learner's policy bytes,
//! swapped in whenever a newer version arrives, and read by the simulation
//! thread without ever waiting on the network.
//!
//! Every algorithm ends in the same cycle-preserving phase adjustment
//! (`PhaseLayout::adjust`), and every transition's action is one value per
//! controlled phase: the duration ratio (new over own duration) for DDPG,
//! `random` and `webster`, the chosen ratio before the adjustment for
//! Q-learning (what its agents learn about), 1.0 for `fixed`.

use std::sync::Arc;

use common::algo::Algo;
use common::phases::qnet::QPolicy;
use common::policies::{
    q_greedy, q_state_key, webster_weights, BaselinePolicy, QTables, WebsterPlan, Q_RATIOS,
};
use common::splits::actor::{NoiseConfig, NoiseState, PolicyActor};
use common::splits::adjustment::adjusted_durations;
use common::splits::adjustment::PhaseLayout;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use tokio::sync::watch;

use crate::splits::episode::{Action, Controller, StepInput};

/// A decoded policy of one version.
#[derive(Debug, Clone)]
pub enum PolicyModel {
    /// DDPG's target actor (boxed: it is far larger than the other variants).
    Actor(Box<PolicyActor>),
    /// One Q-table per controlled phase.
    QTables(QTables),
    /// A non-learning controller.
    Baseline(BaselinePolicy),
    /// DQN's network of the `phases` mode (run by `crate::phases::policy`).
    Q(QPolicy),
    /// A training-free `phases` rule: max-pressure or greedy.
    PhaseRule(Algo),
}

#[derive(Debug, Clone)]
pub struct LoadedPolicy {
    pub version: u64,
    pub model: PolicyModel,
}

/// Decodes the bytes of a `WatchPolicy` version for `algo` (its name, as
/// the wire carries it), checking their dimensions against the scenario's
/// phase layout.
pub fn decode(
    algo: &str,
    version: u64,
    bytes: &[u8],
    layout: &PhaseLayout,
) -> Result<LoadedPolicy, String> {
    let n_act = layout.n_actions();
    let Ok(algo) = algo.parse::<Algo>() else {
        return Err(format!(
            "policy for algorithm '{algo}': this worker knows {}",
            Algo::names()
        ));
    };
    let model = match algo {
        Algo::Ddpg => PolicyModel::Actor(Box::new(PolicyActor::from_safetensors(bytes, layout)?)),
        Algo::QLearning => {
            let t = QTables::from_bytes(bytes)?;
            if t.agents.len() != n_act {
                return Err(format!(
                    "Q-tables for {} agents, the scenario has {n_act} controlled phases",
                    t.agents.len()
                ));
            }
            PolicyModel::QTables(t)
        }
        Algo::Dqn => PolicyModel::Q(QPolicy::from_bytes(bytes)?),
        Algo::MaxPressure | Algo::Greedy => {
            let named: Algo = serde_json::from_slice(bytes)
                .map_err(|e| format!("policy for algorithm '{algo}': {e}"))?;
            if named != algo {
                return Err(format!(
                    "policy bytes are for '{named}', the run's algorithm is '{algo}'"
                ));
            }
            PolicyModel::PhaseRule(algo)
        }
        Algo::Random | Algo::Fixed | Algo::Webster => {
            let p: BaselinePolicy = serde_json::from_slice(bytes)
                .map_err(|e| format!("policy for algorithm '{algo}': {e}"))?;
            let named = match &p {
                BaselinePolicy::Random => Algo::Random,
                BaselinePolicy::Fixed => Algo::Fixed,
                BaselinePolicy::Webster(plan) => {
                    if plan.phases.len() != n_act {
                        return Err(format!(
                            "Webster plan for {} phases, the scenario has {n_act} controlled phases",
                            plan.phases.len()
                        ));
                    }
                    if !(plan.saturation_flow_veh_h > 0.0 && plan.interval_s > 0.0) {
                        return Err(format!(
                            "Webster plan: saturation flow {} veh/h and interval {} s, expected positive numbers",
                            plan.saturation_flow_veh_h, plan.interval_s
                        ));
                    }
                    Algo::Webster
                }
            };
            if named != algo {
                return Err(format!(
                    "policy bytes are for '{named}', the run's algorithm is '{algo}'"
                ));
            }
            PolicyModel::Baseline(p)
        }
    };
    Ok(LoadedPolicy { version, model })
}

/// The controller an episode runs: the newest policy the worker holds, with
/// exploration (DDPG's noise, Q-learning's ε-greedy) on explore episodes.
pub struct PolicyController {
    pub layout: PhaseLayout,
    pub policy: watch::Receiver<Option<Arc<LoadedPolicy>>>,
    pub noise_config: NoiseConfig,
    /// DDPG's exploration process of the running episode (explore episodes only).
    noise: Option<NoiseState>,
    /// Whether the running episode explores.
    explore: bool,
    /// Seeded per episode: `random`'s factors and Q-learning's exploration
    /// are reproducible from the episode's seed.
    rng: ChaCha8Rng,
    /// Own durations of the controlled phases, in action order.
    own: Vec<f64>,
    /// Junction of each action, for Webster's per-junction split.
    groups: Vec<usize>,
}

impl PolicyController {
    pub fn new(
        layout: PhaseLayout,
        policy: watch::Receiver<Option<Arc<LoadedPolicy>>>,
        noise_config: NoiseConfig,
    ) -> Self {
        PolicyController {
            own: layout.controlled_durations(),
            groups: layout.action_groups(),
            layout,
            policy,
            noise_config,
            noise: None,
            explore: false,
            rng: ChaCha8Rng::seed_from_u64(0),
        }
    }

    /// A controller that always runs one fixed policy (simulate, export checks, tests).
    pub fn fixed_policy(layout: PhaseLayout, policy: LoadedPolicy) -> Self {
        let (_, rx) = watch::channel(Some(Arc::new(policy)));
        PolicyController::new(layout, rx, NoiseConfig::default())
    }

    /// Durations from phase-adjustment weights, and the ratios they give.
    fn adjusted(&self, weights: &[f64]) -> (Vec<f32>, Vec<Vec<f64>>) {
        let durations = self.layout.adjust(weights);
        (self.layout.ratios(&durations), durations)
    }

    fn q_action(&mut self, t: &QTables, input: &StepInput<'_>) -> (Vec<f32>, Vec<Vec<f64>>) {
        let diff: Vec<f32> = input
            .state
            .iter()
            .zip(input.baseline_state)
            .map(|(a, b)| a - b)
            .collect();
        let mut ratios = Vec::with_capacity(t.agents.len());
        for agent in &t.agents {
            let greedy = q_greedy(&agent.values(q_state_key(&diff, &agent.detectors)));
            let a = if self.explore && self.rng.gen::<f32>() < t.epsilon {
                self.rng.gen_range(0..Q_RATIOS.len())
            } else {
                greedy
            };
            ratios.push(Q_RATIOS[a]);
        }
        // Weights a_p = ratio_p · d_p: ratio 1.0 everywhere is the identity.
        let weights: Vec<f64> = ratios
            .iter()
            .zip(&self.own)
            .map(|(r, d)| f64::from(*r) * d)
            .collect();
        (ratios, self.layout.adjust(&weights))
    }

    fn webster_action(
        &self,
        plan: &WebsterPlan,
        input: &StepInput<'_>,
    ) -> (Vec<f32>, Vec<Vec<f64>>) {
        let counts: Vec<u32> = input.intervals.iter().map(|i| i.count).collect();
        let y = plan.flow_ratios(&counts);
        self.adjusted(&webster_weights(&y, &self.own, &self.groups))
    }
}

impl Controller for PolicyController {
    fn begin_episode(&mut self, seed: u64, explore: bool) {
        self.explore = explore;
        self.rng = ChaCha8Rng::seed_from_u64(seed ^ 0x636f_6e74_726f_6c00);
        self.noise = explore.then(|| {
            NoiseState::new(
                self.noise_config,
                self.layout.n_actions(),
                seed ^ 0x6e6f697365,
            )
        });
    }

    fn act(&mut self, input: &StepInput<'_>) -> Action {
        let current = self.policy.borrow().clone();
        let n = self.layout.n_actions();
        let unchanged = |version| Action {
            values: vec![1.0; n],
            durations: None,
            policy_version: version,
        };
        // No policy yet: keep the scenario's own timings.
        let Some(p) = current else {
            return unchanged(0);
        };
        let (values, durations) = match &p.model {
            PolicyModel::Actor(actor) => {
                let values = actor.act(input.state, self.noise.as_mut());
                let durations = adjusted_durations(&self.layout, &values).ok();
                (values, durations)
            }
            PolicyModel::QTables(t) => {
                let (v, d) = self.q_action(t, input);
                (v, Some(d))
            }
            // A `phases` policy chooses greens, not splits: the episode of
            // a dqn run is a `PhaseEpisode`, never this one.
            PolicyModel::Baseline(BaselinePolicy::Fixed)
            | PolicyModel::Q(_)
            | PolicyModel::PhaseRule(_) => return unchanged(p.version),
            PolicyModel::Baseline(BaselinePolicy::Random) => {
                let factors: Vec<f64> = (0..n).map(|_| self.rng.gen::<f64>()).collect();
                let (v, d) = self.adjusted(&factors);
                (v, Some(d))
            }
            PolicyModel::Baseline(BaselinePolicy::Webster(plan)) => {
                let (v, d) = self.webster_action(plan, input);
                (v, Some(d))
            }
        };
        Action {
            values,
            durations,
            policy_version: p.version,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use common::measures::DetectorInterval;
    use common::policies::{QAgent, WebsterLane};
    use common::splits::adjustment::TlPhases;

    fn layout() -> PhaseLayout {
        PhaseLayout {
            tls: vec![
                TlPhases {
                    tl_id: "a".into(),
                    tl_index: 0,
                    durations: vec![15.0, 5.0, 70.0, 5.0],
                    controlled: vec![true, false, true, false],
                },
                TlPhases {
                    tl_id: "b".into(),
                    tl_index: 1,
                    durations: vec![30.0, 3.0, 20.0, 3.0, 10.0],
                    controlled: vec![true, false, true, false, true],
                },
            ],
        }
    }

    fn controller(algo: Algo, bytes: &[u8]) -> PolicyController {
        let l = layout();
        let p = decode(algo.name(), 3, bytes, &l).unwrap();
        PolicyController::fixed_policy(l, p)
    }

    fn input<'a>(state: &'a [f32], base: &'a [f32], iv: &'a [DetectorInterval]) -> StepInput<'a> {
        StepInput {
            state,
            baseline_state: base,
            intervals: iv,
        }
    }

    #[test]
    fn random_factors_keep_cycles_and_are_seeded() {
        let bytes = serde_json::to_vec(&BaselinePolicy::Random).unwrap();
        let l = layout();
        let mut c = controller(Algo::Random, &bytes);
        let mut d = controller(Algo::Random, &bytes);
        c.begin_episode(9, true);
        d.begin_episode(9, true);
        let mut seen = Vec::new();
        for _ in 0..50 {
            let a = c.act(&input(&[], &[], &[]));
            assert_eq!(a, d.act(&input(&[], &[], &[])), "same seed, same factors");
            let durations = a.durations.unwrap();
            for (t, new) in l.tls.iter().zip(&durations) {
                let own: f64 = t.durations.iter().sum();
                assert!((own - new.iter().sum::<f64>()).abs() < 1e-9);
                for ((o, n), ctl) in t.durations.iter().zip(new).zip(&t.controlled) {
                    // Factors in [0, 1]: every controlled phase keeps 20 %,
                    // and none can take more than 20 % plus the whole rest.
                    assert!(*n >= 0.2 * o - 1e-9 && *n <= 0.2 * o + 0.8 * own + 1e-9);
                    if !ctl {
                        assert_eq!(o, n);
                    }
                }
            }
            seen.push(a.values[0]);
        }
        assert!(
            seen.iter().any(|v| (v - seen[0]).abs() > 1e-3),
            "factors vary"
        );
        let mut e = controller(Algo::Random, &bytes);
        e.begin_episode(10, true);
        assert_ne!(e.act(&input(&[], &[], &[])).values, seen[..1].to_vec());
    }

    #[test]
    fn fixed_leaves_timings_alone() {
        let bytes = serde_json::to_vec(&BaselinePolicy::Fixed).unwrap();
        let mut c = controller(Algo::Fixed, &bytes);
        c.begin_episode(1, true);
        let a = c.act(&input(&[], &[], &[]));
        assert_eq!(a.durations, None);
        assert_eq!(a.values, vec![1.0; 5]);
        assert_eq!(a.policy_version, 3);
    }

    #[test]
    fn webster_splits_from_counts() {
        // Junction a: phase 0 measured by detector 0, phase 1 by detector 1.
        // Junction b: nothing measured → own timings.
        let plan = WebsterPlan {
            saturation_flow_veh_h: 1800.0,
            interval_s: 120.0,
            phases: vec![
                vec![WebsterLane {
                    detectors: vec![0],
                    share: 1.0,
                }],
                vec![WebsterLane {
                    detectors: vec![1],
                    share: 1.0,
                }],
                vec![],
                vec![],
                vec![],
            ],
        };
        let bytes = serde_json::to_vec(&BaselinePolicy::Webster(plan)).unwrap();
        let mut c = controller(Algo::Webster, &bytes);
        c.begin_episode(1, false);
        let iv = |n| DetectorInterval {
            count: n,
            ..Default::default()
        };
        let a = c.act(&input(&[], &[], &[iv(30), iv(10)]));
        let d = a.durations.unwrap();
        // y = (0.5, 1/6), C = 85: d'_0 = 3 + 68·0.75 = 54, d'_1 = 14 + 68·0.25 = 31.
        assert!(
            (d[0][0] - 54.0).abs() < 1e-9 && (d[0][2] - 31.0).abs() < 1e-9,
            "{d:?}"
        );
        assert_eq!(d[0][1], 5.0);
        assert!((a.values[0] - 54.0 / 15.0).abs() < 1e-6);
        for (o, n) in layout().tls[1].durations.iter().zip(&d[1]) {
            assert!((o - n).abs() < 1e-9);
        }
    }

    #[test]
    fn q_tables_greedy_and_epsilon() {
        let mut agents: Vec<QAgent> = (0..5)
            .map(|_| QAgent {
                detectors: vec![0],
                q: Default::default(),
            })
            .collect();
        // Agent 0, detector 0 worse than baseline by 0.5 (bin 0) → prefers ratio 3.5.
        agents[0].q.insert(0, [0.0, 0.0, 0.0, 0.0, 1.0]);
        let t = QTables {
            epsilon: 1.0,
            agents,
        };
        let mut c = controller(Algo::QLearning, &t.to_bytes());
        c.begin_episode(4, false);
        let a = c.act(&input(&[0.3], &[0.8], &[]));
        assert_eq!(a.values, vec![3.5, 1.0, 1.0, 1.0, 1.0]);
        // Weights 3.5·15 and 1·70 at junction a: C = 85,
        // d'_0 = 3 + 68·52.5/122.5.
        let d = a.durations.unwrap();
        assert!(
            (d[0][0] - (3.0 + 68.0 * 52.5 / 122.5)).abs() < 1e-9,
            "{d:?}"
        );
        // All ratios 1.0 is the identity.
        let a = c.act(&input(&[0.8], &[0.8], &[]));
        assert_eq!(a.values, vec![1.0; 5]);
        for (t, new) in layout().tls.iter().zip(a.durations.unwrap()) {
            for (o, n) in t.durations.iter().zip(new) {
                assert!((o - n).abs() < 1e-9);
            }
        }
        // ε = 1 on an explore episode: random actions.
        c.begin_episode(4, true);
        let explored: Vec<Vec<f32>> = (0..20)
            .map(|_| c.act(&input(&[0.8], &[0.8], &[])).values)
            .collect();
        assert!(explored.iter().any(|v| v != &vec![1.0; 5]));
    }

    #[test]
    fn decode_checks_dimensions_and_names() {
        let l = layout();
        let e = decode(
            Algo::QLearning.name(),
            1,
            &QTables::default().to_bytes(),
            &l,
        )
        .unwrap_err();
        assert!(e.contains("0 agents") && e.contains("5 controlled"), "{e}");
        let fixed = serde_json::to_vec(&BaselinePolicy::Fixed).unwrap();
        let e = decode(Algo::Random.name(), 1, &fixed, &l).unwrap_err();
        assert!(e.contains("'fixed'") && e.contains("'random'"), "{e}");
        assert!(decode("sarsa", 1, &[], &l).unwrap_err().contains("sarsa"));
    }
}
