//! Double DQN for the `phases` mode, one network shared by every junction.
//!
//! A transition is one junction's decision: its block of green rows
//! (`common::phases::features`, padded to the scenario's most greens), the
//! green it showed next (after the guards), its reward (vehicles halting on
//! its incoming detectors in the baseline less in the agent simulation over
//! the interval), and the block at the interval's end. The network scores
//! each row with the block's mean row as context (`common::phases::qnet`), so
//! junctions of every shape share it and learn from each other's traffic.
//!
//! One update on a sampled batch: the online network picks the best
//! allowed green of the next block, the target network values it (double
//! DQN), `y = reward_scale·r + γ·(1 − done)·Q'(s', a*)`, Huber loss on
//! `Q(s, a) − y`, gradient clipping, Adam, and a soft target update.
//! Gradients come from candle's autograd; parameters and Adam's moments
//! live in plain vectors so that the checkpoint resumes exactly.
//!
//! Workers explore ε-greedily on explore episodes, ε decaying per episode
//! and published with the network.

use anyhow::{anyhow, bail, Result};
use candle_core::{DType, Device, Tensor, Var};
use common::model::Scenario;
use common::phases::features::{max_greens, ALLOWED, GREEN_FEATURES, VALID};
use common::phases::qnet::{Dense, QPolicy};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::algo::adam::{clip_factor, global_norm, Adam};
use crate::algo::gamma::GammaSchedule;
use crate::algo::replay::{Batch, Dims};
use crate::algo::{Algo, Algorithm, StepStats};

/// DQN's settings (`[dqn]` in the learner's TOML file).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DqnConfig {
    /// Widths of the hidden layers.
    pub hidden: Vec<usize>,
    pub learning_rate: f64,
    pub batch_size: usize,
    /// Transitions to collect before the first update.
    pub warmup_transitions: usize,
    /// Soft target update: θ' ← τ·θ + (1 − τ)·θ'.
    pub tau: f64,
    /// Largest global gradient norm.
    pub clip_norm: f64,
    /// Rewards (vehicles) are multiplied by this before the target.
    pub reward_scale: f64,
    pub epsilon_start: f64,
    pub epsilon_end: f64,
    /// Factor applied to ε per completed episode.
    pub epsilon_decay: f64,
    /// Updates between two published networks.
    pub updates_per_policy: u64,
    /// Seed of the initial weights.
    pub seed: u64,
    /// Discount factor per completed episode. Its own schedule, not the
    /// paper's `ddpg.gamma`: myopic at first, then held at 0.5 (about two
    /// decisions ahead). The reward is the paired baseline's halting less
    /// the agent's, whose baseline half no action changes; with the
    /// paper's rise to 0.9 its sum over ten decisions swamped the
    /// differences between greens, and ingolstadt7's evaluations fell from
    /// −80 % to −59 % over 300 episodes, where 0.5 holds −80 %
    /// (docs/benchmarks.md, "Training that holds").
    pub gamma: GammaSchedule,
}

/// [`DqnConfig::gamma`]'s default: 0 rising to 0.5 over 20 episodes, then
/// held.
pub fn default_dqn_gamma() -> GammaSchedule {
    GammaSchedule {
        knots: vec![(0, 0.0), (20, 0.5)],
    }
}

impl Default for DqnConfig {
    fn default() -> Self {
        DqnConfig {
            hidden: vec![64, 64],
            learning_rate: 1e-3,
            batch_size: 64,
            warmup_transitions: 1000,
            tau: 0.01,
            clip_norm: 10.0,
            reward_scale: 0.1,
            epsilon_start: 0.3,
            epsilon_end: 0.02,
            epsilon_decay: 0.95,
            updates_per_policy: 50,
            seed: 1,
            gamma: default_dqn_gamma(),
        }
    }
}

impl DqnConfig {
    /// Checks ranges; the error names the key and what was expected.
    pub fn validate(&self) -> Result<(), (&'static str, String)> {
        if self.hidden.is_empty() || self.hidden.contains(&0) {
            return Err((
                "hidden",
                format!("{:?}, expected one or more positive widths", self.hidden),
            ));
        }
        for (k, v) in [
            ("learning_rate", self.learning_rate),
            ("clip_norm", self.clip_norm),
            ("reward_scale", self.reward_scale),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err((k, format!("{v}, expected a positive number")));
            }
        }
        for (k, v) in [
            ("tau", self.tau),
            ("epsilon_start", self.epsilon_start),
            ("epsilon_end", self.epsilon_end),
            ("epsilon_decay", self.epsilon_decay),
        ] {
            if !(0.0..=1.0).contains(&v) {
                return Err((k, format!("{v}, expected a value in [0, 1]")));
            }
        }
        if self.batch_size == 0 {
            return Err(("batch_size", "0, expected at least 1".into()));
        }
        self.gamma.validate().map_err(|m| ("gamma", m))
    }

    /// ε after `episodes` completed episodes.
    pub fn epsilon(&self, episodes: u64) -> f64 {
        let decayed = self.epsilon_start * self.epsilon_decay.powf(episodes as f64);
        decayed.max(self.epsilon_end.min(self.epsilon_start))
    }
}

/// The widths of a `phases` run's transitions on `scenario`: one
/// junction's block of green rows, one action (the green), one reward.
pub fn phase_dims(scenario: &Scenario) -> Dims {
    Dims {
        state: max_greens(scenario) * GREEN_FEATURES,
        action: 1,
        reward: 1,
    }
}

/// What the checkpoint holds.
#[derive(Serialize, Deserialize)]
struct DqnState {
    online: Vec<Dense>,
    target: Vec<Dense>,
    adam_step: u64,
    adam_m: Vec<Vec<f32>>,
    adam_v: Vec<Vec<f32>>,
    updates: u64,
    episodes: u64,
}

pub struct Dqn {
    cfg: DqnConfig,
    /// Rows per block.
    n_greens: usize,
    online: Vec<Dense>,
    target: Vec<Dense>,
    adam: Adam,
    updates: u64,
    episodes: u64,
    device: Device,
}

/// Layers of the given widths, weights uniform in ±1/√inputs (PyTorch's
/// default for a linear layer), seeded.
fn init_layers(hidden: &[usize], seed: u64) -> Vec<Dense> {
    use rand::Rng;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut widths = vec![QPolicy::INPUTS];
    widths.extend_from_slice(hidden);
    widths.push(1);
    widths
        .windows(2)
        .map(|w| {
            let bound = 1.0 / (w[0] as f32).sqrt();
            let mut draw =
                |n: usize| -> Vec<f32> { (0..n).map(|_| rng.gen_range(-bound..bound)).collect() };
            Dense {
                inputs: w[0],
                outputs: w[1],
                weight: draw(w[0] * w[1]),
                bias: draw(w[1]),
            }
        })
        .collect()
}

impl Dqn {
    pub fn new(scenario: &Scenario, cfg: &DqnConfig) -> Result<Dqn> {
        let n_greens = max_greens(scenario);
        if n_greens == 0 {
            bail!(
                "scenario {}: no controlled junction has a green phase; dqn chooses greens",
                scenario.config.name
            );
        }
        Self::with_greens(n_greens, cfg)
    }

    /// A fresh learner over blocks of `n_greens` rows (tests, tools).
    pub fn with_greens(n_greens: usize, cfg: &DqnConfig) -> Result<Dqn> {
        cfg.validate().map_err(|(k, m)| anyhow!("dqn.{k}: {m}"))?;
        let online = init_layers(&cfg.hidden, cfg.seed);
        let sizes: Vec<usize> = online
            .iter()
            .flat_map(|l| [l.weight.len(), l.bias.len()])
            .collect();
        Ok(Dqn {
            adam: Adam::new(cfg.learning_rate, &sizes),
            target: online.clone(),
            online,
            cfg: cfg.clone(),
            n_greens,
            updates: 0,
            episodes: 0,
            device: Device::Cpu,
        })
    }

    /// The network workers act with, and this episode count's ε.
    pub fn policy(&self) -> QPolicy {
        QPolicy {
            epsilon: self.cfg.epsilon(self.episodes) as f32,
            layers: self.online.clone(),
        }
    }

    fn tensors(&self, layers: &[Dense]) -> Result<Vec<(Tensor, Tensor)>> {
        layers
            .iter()
            .map(|l| {
                Ok((
                    Tensor::from_slice(&l.weight, (l.outputs, l.inputs), &self.device)?,
                    Tensor::from_slice(&l.bias, l.outputs, &self.device)?,
                ))
            })
            .collect()
    }

    /// Q of every row of `states` (`[batch, n_greens·F]`): `[batch, n_greens]`.
    fn q_values(&self, params: &[(Tensor, Tensor)], states: &Tensor) -> Result<Tensor> {
        let b = states.dim(0)?;
        let (g, f) = (self.n_greens, GREEN_FEATURES);
        let rows = states.reshape((b, g, f))?;
        let valid = rows.narrow(2, VALID, 1)?;
        let count = valid.sum_keepdim(1)?.clamp(1.0, f64::INFINITY)?;
        let context = rows
            .broadcast_mul(&valid)?
            .sum_keepdim(1)?
            .broadcast_div(&count)?;
        let x = Tensor::cat(&[&rows, &context.broadcast_as((b, g, f))?], 2)?;
        let mut h = x.reshape((b * g, 2 * f))?;
        let last = params.len() - 1;
        for (i, (w, bias)) in params.iter().enumerate() {
            h = h.matmul(&w.t()?)?.broadcast_add(bias)?;
            if i < last {
                h = h.relu()?;
            }
        }
        Ok(h.reshape((b, g))?)
    }

    /// The loss of one batch and its gradients (one per weight and bias, in
    /// layer order), with the loss's value.
    fn loss_and_grads(&self, batch: &Batch, gamma: f64) -> Result<(f64, Vec<Vec<f32>>)> {
        let expect = self.n_greens * GREEN_FEATURES;
        if batch.n_det != expect || batch.n_act != 1 || batch.n_reward != 1 {
            bail!(
                "dqn batch of {} state values, {} actions, {} rewards; expected {expect}, 1, 1",
                batch.n_det,
                batch.n_act,
                batch.n_reward
            );
        }
        let n = batch.len;
        let dev = &self.device;
        let s = Tensor::from_slice(&batch.states, (n, expect), dev)?;
        let s2 = Tensor::from_slice(&batch.next_states, (n, expect), dev)?;
        let actions: Vec<u32> = batch
            .actions
            .iter()
            .map(|&a| (a.max(0.0).round() as u32).min(self.n_greens as u32 - 1))
            .collect();
        let a = Tensor::from_vec(actions, (n, 1), dev)?;
        // Target: online picks among the allowed rows, target network values.
        let mask: Vec<f32> = batch
            .next_states
            .chunks_exact(GREEN_FEATURES)
            .map(|r| {
                if r[VALID] > 0.5 && r[ALLOWED] > 0.5 {
                    0.0
                } else {
                    -1e9
                }
            })
            .collect();
        let mask = Tensor::from_vec(mask, (n, self.n_greens), dev)?;
        let online = self.tensors(&self.online)?;
        let target = self.tensors(&self.target)?;
        let next_online = (self.q_values(&online, &s2)? + &mask)?;
        let best = next_online.argmax_keepdim(1)?;
        let next_q = self.q_values(&target, &s2)?.gather(&best, 1)?;
        let r = Tensor::from_slice(&batch.rewards, (n, 1), dev)?;
        let not_done: Vec<f32> = batch.dones.iter().map(|d| 1.0 - d).collect();
        let not_done = Tensor::from_vec(not_done, (n, 1), dev)?;
        let y = ((r * self.cfg.reward_scale)? + (next_q * not_done)?.affine(gamma, 0.0)?)?.detach();
        // Q(s, a) through variables, for the gradients.
        let vars: Vec<(Var, Var)> = self
            .online
            .iter()
            .map(|l| {
                Ok((
                    Var::from_slice(&l.weight, (l.outputs, l.inputs), dev)?,
                    Var::from_slice(&l.bias, l.outputs, dev)?,
                ))
            })
            .collect::<Result<_>>()?;
        let params: Vec<(Tensor, Tensor)> = vars
            .iter()
            .map(|(w, b)| (w.as_tensor().clone(), b.as_tensor().clone()))
            .collect();
        let q = self.q_values(&params, &s)?.gather(&a, 1)?;
        let d = (q - y)?;
        let abs = d.abs()?;
        let small = abs.clamp(0.0, 1.0)?;
        // Huber with δ = 1: ½·min(|d|,1)² + (|d| − min(|d|,1)).
        let loss = ((small.sqr()? * 0.5)? + (abs - &small)?)?.mean_all()?;
        let grads = loss.backward()?;
        let mut out = Vec::with_capacity(2 * vars.len());
        for (w, b) in &vars {
            for v in [w, b] {
                let g = grads
                    .get(v.as_tensor())
                    .ok_or_else(|| anyhow!("dqn: no gradient for a parameter"))?;
                out.push(g.flatten_all()?.to_vec1::<f32>()?);
            }
        }
        Ok((f64::from(loss.to_dtype(DType::F32)?.to_vec0::<f32>()?), out))
    }

    /// Q of every row of one block as the learner computes it (checks).
    pub fn block_values(&self, rows: &[f32]) -> Result<Vec<f32>> {
        let s = Tensor::from_slice(rows, (1, rows.len()), &self.device)?;
        let q = self.q_values(&self.tensors(&self.online)?, &s)?;
        Ok(q.squeeze(0)?.to_vec1::<f32>()?)
    }
}

impl Algorithm for Dqn {
    fn algo(&self) -> Algo {
        Algo::Dqn
    }
    fn learns(&self) -> bool {
        true
    }
    fn batch_size(&self) -> usize {
        self.cfg.batch_size
    }
    fn warmup(&self) -> usize {
        self.cfg.warmup_transitions
    }
    fn updates_per_policy(&self) -> u64 {
        self.cfg.updates_per_policy
    }
    fn update(&mut self, batch: &Batch, gamma: f64) -> Result<StepStats> {
        let (loss, grads) = self.loss_and_grads(batch, gamma)?;
        let norm = global_norm(&grads);
        let scale = clip_factor(norm, self.cfg.clip_norm);
        let params = self
            .online
            .iter_mut()
            .flat_map(|l| [l.weight.as_mut_slice(), l.bias.as_mut_slice()]);
        self.adam.step(params, &grads, scale);
        let tau = self.cfg.tau as f32;
        for (t, o) in self.target.iter_mut().zip(&self.online) {
            for (tv, ov) in t
                .weight
                .iter_mut()
                .zip(&o.weight)
                .chain(t.bias.iter_mut().zip(&o.bias))
            {
                *tv = tau * ov + (1.0 - tau) * *tv;
            }
        }
        self.updates += 1;
        Ok(StepStats {
            critic_loss: loss,
            actor_grad_norm: norm,
        })
    }
    fn policy_bytes(&self) -> Result<Vec<u8>> {
        Ok(self.policy().to_bytes())
    }
    fn save_state(&self) -> Result<Vec<u8>> {
        Ok(serde_json::to_vec(&DqnState {
            online: self.online.clone(),
            target: self.target.clone(),
            adam_step: self.adam.step,
            adam_m: self.adam.m.clone(),
            adam_v: self.adam.v.clone(),
            updates: self.updates,
            episodes: self.episodes,
        })?)
    }
    fn load_state(&mut self, bytes: &[u8]) -> Result<()> {
        let st: DqnState =
            serde_json::from_slice(bytes).map_err(|e| anyhow!("dqn checkpoint: {e}"))?;
        let shape = |ls: &[Dense]| -> Vec<(usize, usize)> {
            ls.iter().map(|l| (l.inputs, l.outputs)).collect()
        };
        if shape(&st.online) != shape(&self.online) || shape(&st.target) != shape(&self.online) {
            bail!(
                "dqn checkpoint: layers {:?}, this run's network has {:?} (inputs, outputs)",
                shape(&st.online),
                shape(&self.online)
            );
        }
        // The published form checks every layer's lengths.
        QPolicy::from_bytes(
            &QPolicy {
                epsilon: 0.0,
                layers: st.online.clone(),
            }
            .to_bytes(),
        )
        .map_err(|e| anyhow!("dqn checkpoint: {e}"))?;
        self.online = st.online;
        self.target = st.target;
        self.adam.step = st.adam_step;
        self.adam.m = st.adam_m;
        self.adam.v = st.adam_v;
        self.updates = st.updates;
        self.episodes = st.episodes;
        Ok(())
    }
    fn set_episodes_completed(&mut self, episodes: u64) {
        self.episodes = episodes;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algo::replay::Transition;
    use rand::Rng;

    fn block(rng: &mut ChaCha8Rng, n_greens: usize, valid: usize) -> Vec<f32> {
        let mut rows = vec![0.0; n_greens * GREEN_FEATURES];
        for k in 0..valid {
            let r = &mut rows[k * GREEN_FEATURES..(k + 1) * GREEN_FEATURES];
            for v in r.iter_mut() {
                *v = rng.gen_range(0.0..2.0);
            }
            r[VALID] = 1.0;
            r[ALLOWED] = 1.0;
        }
        rows
    }

    /// Workers' forward pass (common::phases::qnet) and the learner's (candle) agree.
    #[test]
    fn worker_and_learner_values_agree() {
        let dqn = Dqn::with_greens(4, &DqnConfig::default()).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        for valid in [4, 2] {
            let rows = block(&mut rng, 4, valid);
            let worker = dqn.policy().values(&rows);
            let learner = dqn.block_values(&rows).unwrap();
            for k in 0..valid {
                assert!(
                    (worker[k] - learner[k]).abs() < 1e-5,
                    "{worker:?} vs {learner:?}"
                );
            }
        }
    }

    /// On a one-step task where green k pays its row's feature 7 (halting
    /// in, as a good controller would serve the longest queue), the learned
    /// network prefers the row with the larger queue.
    #[test]
    fn learns_to_serve_the_longer_queue() {
        let cfg = DqnConfig {
            warmup_transitions: 0,
            ..DqnConfig::default()
        };
        let mut dqn = Dqn::with_greens(2, &cfg).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        let mut ts = Vec::new();
        for _ in 0..512 {
            let s = block(&mut rng, 2, 2);
            let a = rng.gen_range(0..2usize);
            let reward = 10.0 * s[a * GREEN_FEATURES + 7];
            ts.push(Transition {
                state: s.clone(),
                action: vec![a as f32],
                reward: vec![reward],
                next_state: s,
                done: true,
            });
        }
        for i in 0..1500 {
            let pick: Vec<Transition> = (0..64)
                .map(|k| ts[(i * 64 + k) % ts.len()].clone())
                .collect();
            dqn.update(&Batch::from_transitions(&pick), 0.0).unwrap();
        }
        let mut right = 0;
        for t in ts.iter().take(200) {
            let q = dqn.policy().values(&t.state);
            let want = usize::from(t.state[GREEN_FEATURES + 7] > t.state[7]);
            let got = usize::from(q[1] > q[0]);
            right += usize::from(want == got);
        }
        assert!(right >= 180, "{right}/200 choices serve the longer queue");
    }

    #[test]
    fn checkpoint_resumes_exactly_and_bad_batches_are_named() {
        let mut a = Dqn::with_greens(3, &DqnConfig::default()).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        let ts: Vec<Transition> = (0..32)
            .map(|i| Transition {
                state: block(&mut rng, 3, 3),
                action: vec![(i % 3) as f32],
                reward: vec![i as f32 - 10.0],
                next_state: block(&mut rng, 3, 2),
                done: i % 7 == 0,
            })
            .collect();
        let batch = Batch::from_transitions(&ts);
        a.update(&batch, 0.5).unwrap();
        let mut b = Dqn::with_greens(3, &DqnConfig::default()).unwrap();
        b.load_state(&a.save_state().unwrap()).unwrap();
        a.update(&batch, 0.5).unwrap();
        b.update(&batch, 0.5).unwrap();
        assert_eq!(a.policy_bytes().unwrap(), b.policy_bytes().unwrap());
        let mut wide = Dqn::with_greens(4, &DqnConfig::default()).unwrap();
        let e = wide.update(&batch, 0.5).unwrap_err().to_string();
        assert!(
            e.contains("36 state values") && e.contains("expected 48"),
            "{e}"
        );
        let mut other = Dqn::with_greens(
            3,
            &DqnConfig {
                hidden: vec![8],
                ..DqnConfig::default()
            },
        )
        .unwrap();
        assert!(other
            .load_state(&a.save_state().unwrap())
            .unwrap_err()
            .to_string()
            .contains("layers"));
    }
}
