//! The paper's multi-agent tabular Q-learning, trained centrally.
//!
//! One agent per controlled phase (action order). An agent's state is the
//! bins of a few detectors' values, each value being the detector's speed
//! score minus the baseline simulation's (`common::policies::q_bin`); its
//! actions are the duration ratios `Q_RATIOS` for its own phase; the
//! workers turn the chosen ratios into durations through the same phase
//! adjustment as DDPG. Agents do not communicate, but their inputs overlap:
//! every agent of one traffic light reads the detectors of its junction.
//!
//! The learner applies the one-step update
//! `Q(s,a) ← Q(s,a) + α·(r + γ·max_a' Q(s',a') − Q(s,a))` to every
//! transition exactly once, in arrival order, with the reward of an agent
//! being the sum of its detectors' rewards. Exploration is ε-greedy in the
//! workers on explore episodes, with ε decaying per completed episode and
//! published with the tables.
//!
//! Resuming: the tables are checkpointed every few seconds; transitions
//! acknowledged after the last checkpoint of a killed learner stay in the
//! replay buffer but are not learned from again (the store keeps no
//! baseline scores), so a crash costs Q-learning at most those updates.

use anyhow::{bail, Result};
pub use common::detector_groups::junction_detectors;
use common::model::Scenario;
use common::policies::{q_state_key, QAgent, QTables, Q_MAX_DETECTORS, Q_RATIOS};
use common::splits::adjustment::PhaseLayout;
use serde::{Deserialize, Serialize};

use crate::algo::replay::Batch;
use crate::algo::{Algo, Algorithm, Observation, StepStats};

/// Q-learning's settings (`[qlearning]` in the learner's TOML file).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct QLearningConfig {
    /// Step size α of the update.
    pub learning_rate: f64,
    /// Exploration rate of the first episode.
    pub epsilon_start: f64,
    /// Floor the exploration rate decays to.
    pub epsilon_end: f64,
    /// Factor applied to ε per completed episode.
    pub epsilon_decay: f64,
    /// Most detectors one agent reads: its table grows as 4^n.
    pub max_detectors: usize,
}

impl Default for QLearningConfig {
    fn default() -> Self {
        QLearningConfig {
            learning_rate: 0.1,
            epsilon_start: 0.3,
            epsilon_end: 0.02,
            epsilon_decay: 0.97,
            max_detectors: 8,
        }
    }
}

impl QLearningConfig {
    /// Checks ranges; the error names the key and what was expected.
    pub fn validate(&self) -> Result<(), (&'static str, String)> {
        if !(self.learning_rate > 0.0 && self.learning_rate <= 1.0) {
            return Err((
                "learning_rate",
                format!("{}, expected a value in (0, 1]", self.learning_rate),
            ));
        }
        for (k, v) in [
            ("epsilon_start", self.epsilon_start),
            ("epsilon_end", self.epsilon_end),
            ("epsilon_decay", self.epsilon_decay),
        ] {
            if !(0.0..=1.0).contains(&v) {
                return Err((k, format!("{v}, expected a value in [0, 1]")));
            }
        }
        if self.max_detectors == 0 || self.max_detectors > Q_MAX_DETECTORS {
            return Err((
                "max_detectors",
                format!("{}, expected 1 to {Q_MAX_DETECTORS}", self.max_detectors),
            ));
        }
        Ok(())
    }

    /// ε after `episodes` completed episodes.
    pub fn epsilon(&self, episodes: u64) -> f64 {
        let decayed = self.epsilon_start * self.epsilon_decay.powf(episodes as f64);
        decayed.max(self.epsilon_end.min(self.epsilon_start))
    }
}

/// Index of the ratio in `Q_RATIOS` closest to `ratio`.
pub fn action_index(ratio: f32) -> usize {
    let mut best = 0;
    for (i, r) in Q_RATIOS.iter().enumerate() {
        if (r - ratio).abs() < (Q_RATIOS[best] - ratio).abs() {
            best = i;
        }
    }
    best
}

/// The learner's Q-learning: one table per controlled phase.
pub struct QLearning {
    cfg: QLearningConfig,
    n_det: usize,
    tables: QTables,
    episodes: u64,
    /// Transitions learned from (for the checkpoint and the status).
    updates: u64,
}

impl QLearning {
    pub fn new(
        scenario: &Scenario,
        layout: &PhaseLayout,
        cfg: &QLearningConfig,
    ) -> Result<QLearning> {
        cfg.validate()
            .map_err(|(k, m)| anyhow::anyhow!("qlearning.{k}: {m}"))?;
        let agents = layout
            .tls
            .iter()
            .flat_map(|t| {
                let detectors = junction_detectors(scenario, t.tl_index, cfg.max_detectors);
                (0..t.n_controlled()).map(move |_| QAgent {
                    detectors: detectors.clone(),
                    q: Default::default(),
                })
            })
            .collect();
        Ok(Self::with_agents(cfg, scenario.detectors.len(), agents))
    }

    /// An empty learner over given agents (tests, tools).
    pub fn with_agents(cfg: &QLearningConfig, n_det: usize, agents: Vec<QAgent>) -> QLearning {
        QLearning {
            tables: QTables {
                epsilon: cfg.epsilon(0) as f32,
                agents,
            },
            cfg: cfg.clone(),
            n_det,
            episodes: 0,
            updates: 0,
        }
    }

    pub fn tables(&self) -> &QTables {
        &self.tables
    }

    /// One update per agent from one observation; returns the squared TD errors' sum.
    pub fn learn(&mut self, o: &Observation, gamma: f64) -> Result<f64> {
        let t = &o.transition;
        let n_act = self.tables.agents.len();
        if t.action.len() != n_act {
            bail!(
                "transition has {} actions, Q-learning has {n_act} agents",
                t.action.len()
            );
        }
        for (name, v) in [
            ("state", &t.state),
            ("reward", &t.reward),
            ("next_state", &t.next_state),
            ("baseline_state", &o.baseline_state),
            ("baseline_next_state", &o.baseline_next_state),
        ] {
            if v.len() != self.n_det {
                bail!(
                    "transition field '{name}' has {} values, expected {} (one per detector)",
                    v.len(),
                    self.n_det
                );
            }
        }
        let diff =
            |a: &[f32], b: &[f32]| -> Vec<f32> { a.iter().zip(b).map(|(x, y)| x - y).collect() };
        let s = diff(&t.state, &o.baseline_state);
        let s_next = diff(&t.next_state, &o.baseline_next_state);
        let alpha = self.cfg.learning_rate;
        let mut sq = 0.0;
        for (agent, ratio) in self.tables.agents.iter_mut().zip(&t.action) {
            let a = action_index(*ratio);
            let key = q_state_key(&s, &agent.detectors);
            let reward: f64 = agent
                .detectors
                .iter()
                .map(|&d| f64::from(t.reward[d as usize]))
                .sum();
            let bootstrap = if t.done {
                0.0
            } else {
                let next = agent.values(q_state_key(&s_next, &agent.detectors));
                f64::from(next.iter().copied().fold(f32::NEG_INFINITY, f32::max))
            };
            let q = agent.q.entry(key).or_insert([0.0; 5]);
            let td = reward + gamma * bootstrap - f64::from(q[a]);
            q[a] = (f64::from(q[a]) + alpha * td) as f32;
            sq += td * td;
        }
        self.updates += 1;
        Ok(sq)
    }
}

impl Algorithm for QLearning {
    fn algo(&self) -> Algo {
        Algo::QLearning
    }
    fn learns(&self) -> bool {
        true
    }
    fn batch_size(&self) -> usize {
        1
    }
    fn warmup(&self) -> usize {
        0
    }
    fn updates_per_policy(&self) -> u64 {
        1
    }
    fn update(&mut self, _batch: &Batch, _gamma: f64) -> Result<StepStats> {
        bail!("Q-learning learns from every transition once (observe), not from sampled batches")
    }
    fn observes(&self) -> bool {
        true
    }
    fn observe(&mut self, observations: &[Observation], gamma: f64) -> Result<StepStats> {
        let mut sq = 0.0;
        for o in observations {
            sq += self.learn(o, gamma)?;
        }
        let n = (observations.len() * self.tables.agents.len()).max(1) as f64;
        Ok(StepStats {
            // Mean squared TD error: the tabular counterpart of the critic loss.
            critic_loss: sq / n,
            actor_grad_norm: 0.0,
        })
    }
    fn set_episodes_completed(&mut self, episodes: u64) {
        self.episodes = episodes;
        self.tables.epsilon = self.cfg.epsilon(episodes) as f32;
    }
    fn policy_bytes(&self) -> Result<Vec<u8>> {
        Ok(self.tables.to_bytes())
    }
    fn save_state(&self) -> Result<Vec<u8>> {
        let mut out = Vec::new();
        out.extend_from_slice(&self.updates.to_le_bytes());
        out.extend_from_slice(&self.episodes.to_le_bytes());
        out.extend_from_slice(&self.tables.to_bytes());
        Ok(out)
    }
    fn load_state(&mut self, bytes: &[u8]) -> Result<()> {
        if bytes.len() < 16 {
            bail!(
                "Q-learning checkpoint: {} bytes, expected a 16-byte header",
                bytes.len()
            );
        }
        let tables = QTables::from_bytes(&bytes[16..])
            .map_err(|e| anyhow::anyhow!("Q-learning checkpoint: {e}"))?;
        let have: Vec<&Vec<u32>> = self.tables.agents.iter().map(|a| &a.detectors).collect();
        let got: Vec<&Vec<u32>> = tables.agents.iter().map(|a| &a.detectors).collect();
        if have != got {
            bail!(
                "Q-learning checkpoint: its agents read detectors {got:?}, this scenario's agents read {have:?}"
            );
        }
        self.updates = u64::from_le_bytes(bytes[0..8].try_into().expect("8 bytes"));
        let episodes = u64::from_le_bytes(bytes[8..16].try_into().expect("8 bytes"));
        self.tables = tables;
        self.set_episodes_completed(episodes);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algo::replay::Transition;

    fn obs(
        state: Vec<f32>,
        base: Vec<f32>,
        action: Vec<f32>,
        reward: Vec<f32>,
        done: bool,
    ) -> Observation {
        Observation {
            transition: Transition {
                next_state: state.clone(),
                state,
                action,
                reward,
                done,
            },
            baseline_next_state: base.clone(),
            baseline_state: base,
        }
    }

    fn learner() -> QLearning {
        // Two agents over three detectors: agent 0 reads 0 and 1, agent 1 reads 2.
        let agents = vec![
            QAgent {
                detectors: vec![0, 1],
                q: Default::default(),
            },
            QAgent {
                detectors: vec![2],
                q: Default::default(),
            },
        ];
        let cfg = QLearningConfig {
            learning_rate: 0.5,
            ..Default::default()
        };
        QLearning::with_agents(&cfg, 3, agents)
    }

    #[test]
    fn one_step_update_by_hand() {
        let mut q = learner();
        // diffs: −0.5 (bin 0), 0.0 (bin 2), 0.05 (bin 3) → agent 0 key 0·4+2 = 2, agent 1 key 3.
        let o = obs(
            vec![0.3, 0.8, 0.9],
            vec![0.8, 0.8, 0.85],
            vec![3.5, 0.2],
            vec![0.1, 0.3, -0.2],
            true,
        );
        q.learn(&o, 0.9).unwrap();
        // Terminal: Q ← 0 + 0.5·(r − 0); agent 0 r = 0.4 on ratio 3.5 (index 4).
        assert_eq!(q.tables().agents[0].values(2), [0.0, 0.0, 0.0, 0.0, 0.2]);
        assert_eq!(q.tables().agents[1].values(3), [-0.1, 0.0, 0.0, 0.0, 0.0]);
        // Not terminal: the same state is s' too, so the target bootstraps on
        // max Q(s', ·) = 0.2: Q ← 0.2 + 0.5·(0.4 + 0.9·0.2 − 0.2) = 0.39.
        let o2 = Observation {
            transition: Transition {
                done: false,
                ..o.transition.clone()
            },
            ..o
        };
        q.learn(&o2, 0.9).unwrap();
        let v = q.tables().agents[0].values(2)[4];
        assert!((v - 0.39).abs() < 1e-6, "{v}");
        // Agent 1: max Q(s',·) = 0 (ratio 0.5.. untouched), Q ← −0.1 + 0.5·(−0.2 + 0 + 0.1) = −0.15.
        let v = q.tables().agents[1].values(3)[0];
        assert!((v + 0.15).abs() < 1e-6, "{v}");
    }

    #[test]
    fn epsilon_decays_per_episode_to_its_floor() {
        let cfg = QLearningConfig::default();
        assert!((cfg.epsilon(0) - 0.3).abs() < 1e-12);
        assert!((cfg.epsilon(1) - 0.3 * 0.97).abs() < 1e-12);
        assert!((cfg.epsilon(10_000) - 0.02).abs() < 1e-12);
        let mut q = learner();
        q.set_episodes_completed(2);
        let t = QTables::from_bytes(&q.policy_bytes().unwrap()).unwrap();
        assert!((f64::from(t.epsilon) - 0.3 * 0.97 * 0.97).abs() < 1e-6);
    }

    #[test]
    fn checkpoint_round_trip_and_mismatch() {
        let mut q = learner();
        let o = obs(
            vec![0.3, 0.8, 0.9],
            vec![0.8, 0.8, 0.85],
            vec![1.0, 2.0],
            vec![0.1, 0.3, -0.2],
            true,
        );
        q.observe(&[o], 0.5).unwrap();
        q.set_episodes_completed(4);
        let bytes = q.save_state().unwrap();
        let mut back = learner();
        back.load_state(&bytes).unwrap();
        assert_eq!(back.tables(), q.tables());
        let mut other = QLearning::with_agents(
            &QLearningConfig::default(),
            3,
            vec![QAgent::default(), QAgent::default()],
        );
        let e = other.load_state(&bytes).unwrap_err().to_string();
        assert!(e.contains("read detectors"), "{e}");
        let short = learner().load_state(&[1, 2]).unwrap_err().to_string();
        assert!(short.contains("16-byte header"), "{short}");
    }

    #[test]
    fn wrong_dimensions_are_errors() {
        let mut q = learner();
        let o = obs(
            vec![0.3, 0.8],
            vec![0.8, 0.8],
            vec![1.0, 1.0],
            vec![0.0, 0.0],
            true,
        );
        let e = q.learn(&o, 0.5).unwrap_err().to_string();
        assert!(e.contains("'state' has 2 values, expected 3"), "{e}");
        assert_eq!(action_index(3.4), 4);
        assert_eq!(action_index(0.9), 2);
    }

    #[test]
    fn network_a_agents_read_the_junction_detectors() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/network-a");
        if !dir.join("scenario.toml").is_file() {
            return;
        }
        let sc = common::scenario::load(&dir).unwrap();
        let layout = PhaseLayout::from_scenario(&sc);
        let q = QLearning::new(&sc, &layout, &QLearningConfig::default()).unwrap();
        assert_eq!(q.tables().agents.len(), 2);
        // All 8 loops are before or after the one junction.
        assert_eq!(q.tables().agents[0].detectors, (0..8).collect::<Vec<u32>>());
        let few = junction_detectors(&sc, layout.tls[0].tl_index, 3);
        assert_eq!(few.len(), 3);
    }
}
