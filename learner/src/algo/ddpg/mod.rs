//! DDPG as the paper's Algorithm 1 sets it, with vector rewards: one learner
//! step is target y, critic loss, actor loss, gradient clipping, Adam, soft
//! target updates. Its safetensors (policy and checkpoint) are in
//! `checkpoint`.

mod checkpoint;

use anyhow::Result;
use common::splits::actor::{NoiseState, FACTOR_MAX, FACTOR_MIN};
use common::splits::adjustment::PhaseAdjustment;
use common::splits::adjustment::PhaseLayout;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::algo::adam::{clip_factor, global_norm, Adam};
use crate::algo::config::DdpgConfig;
use crate::algo::nets::{zero_grads, ActorNet, CriticNet, Mode, Param};
use crate::algo::replay::Batch;
use crate::algo::{Algo, Algorithm, StepStats};

/// Why a DDPG operation failed.
#[derive(Debug, thiserror::Error)]
pub enum DdpgError {
    #[error("DDPG configuration: key '{0}': {1}")]
    Config(&'static str, String),
    #[error("phase layout: {0}")]
    Layout(String),
    #[error("batch: {0}")]
    Batch(String),
    #[error("checkpoint: {0}")]
    Checkpoint(String),
}

/// What one update measured.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UpdateStats {
    /// Mean squared TD error over batch and detectors.
    pub critic_loss: f64,
    /// −mean Q(s, π(s)) over batch and detectors.
    pub actor_loss: f64,
    /// Global norm of the actor's gradient before clipping: the paper's
    /// convergence signal.
    pub actor_grad_norm: f64,
    /// Global norm of the critic's gradient before clipping.
    pub critic_grad_norm: f64,
    /// Mean of Q(s, a) over the batch's stored actions.
    pub mean_q: f64,
    /// The discount factor this update used.
    pub gamma: f64,
}

/// The four networks, their optimisers and the update counter.
#[derive(Debug, Clone)]
pub struct Ddpg {
    cfg: DdpgConfig,
    /// π
    actor: ActorNet,
    /// π'
    actor_target: ActorNet,
    /// Q
    critic: CriticNet,
    /// Q'
    critic_target: CriticNet,
    adam_actor: Adam,
    adam_critic: Adam,
    /// Updates applied so far.
    updates: u64,
    /// Gradient buffers reused by every update (contents are scratch).
    actor_grads: Vec<Vec<f32>>,
    critic_grads: Vec<Vec<f32>>,
}

fn sizes(params: &[Param]) -> Vec<usize> {
    params.iter().map(|p| p.data.len()).collect()
}

impl Ddpg {
    /// Fresh networks for a scenario with `n_det` detectors and `layout`'s
    /// controlled phases; the targets start as copies (Algorithm 1).
    pub fn new(n_det: usize, layout: &PhaseLayout, cfg: &DdpgConfig) -> Result<Ddpg, DdpgError> {
        cfg.validate().map_err(|(k, m)| DdpgError::Config(k, m))?;
        let adjustment = PhaseAdjustment::from_layout(layout).map_err(DdpgError::Layout)?;
        let n_act = adjustment.n_actions();
        if n_act == 0 || n_det == 0 {
            return Err(DdpgError::Layout(format!(
                "{n_det} detectors and {n_act} controlled phases, expected at least one of each"
            )));
        }
        let mut rng = ChaCha8Rng::seed_from_u64(cfg.seed);
        let actor = ActorNet::new(
            n_det,
            &cfg.actor_widths(n_det, n_act),
            adjustment,
            cfg.leaky_slope as f32,
            cfg.bn_eps as f32,
            cfg.bn_momentum as f32,
            &mut rng,
        );
        let critic = CriticNet::new(
            n_det,
            n_act,
            &cfg.critic_widths(n_det, n_act),
            cfg.leaky_slope as f32,
            &mut rng,
        );
        Ok(Ddpg {
            cfg: cfg.clone(),
            adam_actor: Adam::new(cfg.lr_actor, &sizes(&actor.params)),
            adam_critic: Adam::new(cfg.lr_critic, &sizes(&critic.params)),
            actor_target: actor.clone(),
            critic_target: critic.clone(),
            actor_grads: zero_grads(&actor.params),
            critic_grads: zero_grads(&critic.params),
            actor,
            critic,
            updates: 0,
        })
    }

    pub fn n_det(&self) -> usize {
        self.actor.n_det
    }

    pub fn n_act(&self) -> usize {
        self.actor.n_act
    }

    pub fn config(&self) -> &DdpgConfig {
        &self.cfg
    }

    /// Updates applied so far.
    pub fn updates(&self) -> u64 {
        self.updates
    }

    pub fn actor(&self) -> &ActorNet {
        &self.actor
    }

    pub fn critic(&self) -> &CriticNet {
        &self.critic
    }

    /// One learner step on a minibatch, with discount `gamma`.
    pub fn update(&mut self, batch: &Batch, gamma: f64) -> Result<UpdateStats, DdpgError> {
        self.check_batch(batch)?;
        let (b, n_det) = (batch.len, self.n_det());
        let n_q = (b * n_det) as f32;
        let tau = self.cfg.tau as f32;

        // y = r + γ·Q'(s', π'(s')), element-wise; no bootstrap past `done`.
        let next_action = self
            .actor_target
            .forward_with(&batch.next_states, b, Mode::Eval);
        let q_next = self
            .critic_target
            .forward(&batch.next_states, &next_action.ratios, b)
            .q;
        let y: Vec<f32> = (0..b * n_det)
            .map(|k| {
                let live = 1.0 - batch.dones[k / n_det];
                batch.rewards[k] + gamma as f32 * live * q_next[k]
            })
            .collect();

        // Critic: minimise L = mean (y − Q(s, a))² over batch and detectors.
        let q = self.critic.forward(&batch.states, &batch.actions, b);
        let critic_loss =
            q.q.iter()
                .zip(&y)
                .map(|(q, y)| (q - y) * (q - y))
                .sum::<f32>()
                / n_q;
        let dq: Vec<f32> =
            q.q.iter()
                .zip(&y)
                .map(|(q, y)| 2.0 * (q - y) / n_q)
                .collect();
        self.critic
            .backward(&q, &dq, Some(&mut self.critic_grads), false);
        let critic_grad_norm = global_norm(&self.critic_grads);
        self.adam_critic.step(
            self.critic.params.iter_mut().map(|p| &mut p.data[..]),
            &self.critic_grads,
            clip_factor(critic_grad_norm, self.cfg.clip_norm),
        );

        // Actor: maximise mean Q(s, π(s)), i.e. minimise its negative; the
        // gradient reaches π through ∂Q/∂a.
        let pi = self.actor.forward(&batch.states, b, Mode::Train);
        let q_pi = self.critic.forward(&batch.states, &pi.ratios, b);
        let actor_loss = -q_pi.q.iter().sum::<f32>() / n_q;
        let d_action = self
            .critic
            .backward(&q_pi, &vec![-1.0 / n_q; b * n_det], None, true)
            .expect("action gradient requested");
        self.actor.backward(&pi, &d_action, &mut self.actor_grads);
        let actor_grad_norm = global_norm(&self.actor_grads);
        self.adam_actor.step(
            self.actor.params.iter_mut().map(|p| &mut p.data[..]),
            &self.actor_grads,
            clip_factor(actor_grad_norm, self.cfg.clip_norm),
        );

        // θ' ← τθ + (1−τ)θ' for both networks.
        self.critic_target.soft_update(&self.critic, tau);
        self.actor_target.soft_update(&self.actor, tau);

        self.updates += 1;
        Ok(UpdateStats {
            critic_loss: f64::from(critic_loss),
            actor_loss: f64::from(actor_loss),
            actor_grad_norm,
            critic_grad_norm,
            mean_q: f64::from(q.q.iter().sum::<f32>() / n_q),
            gamma,
        })
    }

    fn check_batch(&self, batch: &Batch) -> Result<(), DdpgError> {
        let (b, nd, na) = (batch.len, self.n_det(), self.n_act());
        if batch.n_det != nd || batch.n_act != na {
            return Err(DdpgError::Batch(format!(
                "{} detectors and {} actions, the networks expect {nd} and {na}",
                batch.n_det, batch.n_act
            )));
        }
        if b < 2 {
            return Err(DdpgError::Batch(format!(
                "{b} transitions, expected at least 2 (batch normalisation needs a variance)"
            )));
        }
        for (name, v, want) in [
            ("states", &batch.states, b * nd),
            ("actions", &batch.actions, b * na),
            ("rewards", &batch.rewards, b * nd),
            ("next_states", &batch.next_states, b * nd),
            ("dones", &batch.dones, b),
        ] {
            if v.len() != want {
                return Err(DdpgError::Batch(format!(
                    "'{name}' holds {} values, expected {want}",
                    v.len()
                )));
            }
        }
        Ok(())
    }

    /// The actor's action for one state (evaluation-mode batch
    /// normalisation), with exploration noise when given.
    pub fn act(
        &self,
        state: &[f32],
        noise: Option<&mut NoiseState>,
    ) -> Result<Vec<f32>, DdpgError> {
        if state.len() != self.n_det() {
            return Err(DdpgError::Batch(format!(
                "state has {} values, expected {}",
                state.len(),
                self.n_det()
            )));
        }
        let tape = self.actor.forward_with(state, 1, Mode::Eval);
        let Some(noise) = noise else {
            return Ok(tape.ratios);
        };
        let factors: Vec<f32> = tape
            .factors
            .iter()
            .zip(noise.sample())
            .map(|(a, e)| (a + e).clamp(FACTOR_MIN, FACTOR_MAX))
            .collect();
        Ok(self.actor.adjust(&factors, 1).1)
    }
}

impl Algorithm for Ddpg {
    fn algo(&self) -> Algo {
        Algo::Ddpg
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
        let s = Ddpg::update(self, batch, gamma)?;
        Ok(StepStats {
            critic_loss: s.critic_loss,
            actor_grad_norm: s.actor_grad_norm,
        })
    }
    fn policy_bytes(&self) -> Result<Vec<u8>> {
        // Workers act with the target actor, as in the paper: it trails the
        // actor by τ per update, so consecutive policy versions differ little.
        Ok(self.actor_weights_safetensors(true))
    }
    fn save_state(&self) -> Result<Vec<u8>> {
        Ok(Ddpg::save_state(self))
    }
    fn load_state(&mut self, bytes: &[u8]) -> Result<()> {
        Ok(Ddpg::load_state(self, bytes)?)
    }
}

#[cfg(test)]
impl Ddpg {
    pub(crate) fn set_actor_for_tests(&mut self, actor: ActorNet) {
        self.actor = actor;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algo::replay::{ReplayBuffer, Transition};
    use common::splits::adjustment::TlPhases;
    use rand::Rng;

    pub(super) fn layout() -> PhaseLayout {
        PhaseLayout {
            tls: vec![TlPhases {
                tl_id: "c".into(),
                tl_index: 0,
                durations: vec![15.0, 5.0, 70.0, 5.0],
                controlled: vec![true, false, true, false],
            }],
        }
    }

    pub(super) fn filled_buffer(n_det: usize, n_act: usize, seed: u64) -> ReplayBuffer {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut r = ReplayBuffer::new(n_det, n_act, 500);
        for k in 0..200 {
            let mut v = |n: usize| {
                (0..n)
                    .map(|_| rng.gen_range(0.0..1.0))
                    .collect::<Vec<f32>>()
            };
            r.push(&Transition {
                state: v(n_det),
                action: v(n_act),
                reward: v(n_det),
                next_state: v(n_det),
                done: k % 30 == 29,
            })
            .unwrap();
        }
        r
    }

    #[test]
    fn td_target_and_critic_loss_by_hand() {
        // A critic whose weights are all zero outputs its last bias: Q ≡ c.
        let cfg = DdpgConfig::default();
        let mut d = Ddpg::new(2, &layout(), &cfg).unwrap();
        let c = 0.5f32;
        for net in [&mut d.critic, &mut d.critic_target] {
            for p in &mut net.params {
                p.data.iter_mut().for_each(|v| *v = 0.0);
            }
            net.params
                .last_mut()
                .unwrap()
                .data
                .iter_mut()
                .for_each(|v| *v = c);
        }
        let t = |r: [f32; 2], done: bool| Transition {
            state: vec![0.1, 0.2],
            action: vec![1.0, 1.0],
            reward: r.to_vec(),
            next_state: vec![0.3, 0.4],
            done,
        };
        let batch = Batch::from_transitions(&[t([1.0, -1.0], false), t([0.0, 2.0], true)]);
        let gamma = 0.5;
        // y = r + γ·c where not done: (1.25, −0.75), then r: (0, 2).
        // TD errors c − y: (−0.75, 1.25, 0.5, −1.5); mean square = 4.625/4.
        let stats = d.update(&batch, gamma).unwrap();
        assert!((stats.critic_loss - 4.625 / 4.0).abs() < 1e-6, "{stats:?}");
        assert!((stats.mean_q - 0.5).abs() < 1e-6);
        // Only the last bias gets a gradient: dL/dc_i = (2/4)·Σ_batch (c − y)
        // for detector i = (−0.125, −0.125); norm 0.125·√2.
        assert!(
            (stats.critic_grad_norm - 0.125 * 2f64.sqrt()).abs() < 1e-6,
            "{stats:?}"
        );
    }

    #[test]
    fn soft_update_and_counters() {
        let cfg = DdpgConfig {
            tau: 0.25,
            ..DdpgConfig::default()
        };
        let mut d = Ddpg::new(3, &layout(), &cfg).unwrap();
        let buf = filled_buffer(3, 2, 5);
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        let before = d.critic_target.clone();
        let actor_before = d.actor_target.clone();
        d.update(&buf.sample(64, &mut rng), 0.9).unwrap();
        for ((t, o), b) in d
            .critic_target
            .params
            .iter()
            .zip(&d.critic.params)
            .zip(&before.params)
        {
            for ((t, o), b) in t.data.iter().zip(&o.data).zip(&b.data) {
                assert!((t - (0.25 * o + 0.75 * b)).abs() < 1e-6);
            }
        }
        let m = &d.actor_target.running_mean;
        for ((t, o), b) in m
            .iter()
            .zip(&d.actor.running_mean)
            .zip(&actor_before.running_mean)
        {
            assert!((t - (0.25 * o + 0.75 * b)).abs() < 1e-6);
        }
        assert_eq!(d.updates(), 1);
        assert_eq!(d.adam_actor.step, 1);
    }

    #[test]
    fn clipping_applies_to_large_gradients() {
        // With a huge learning rate the first Adam step moves each weight by
        // ≈ lr whatever the gradient scale, so check the norm reported is the
        // unclipped one and training stays finite across many updates.
        let cfg = DdpgConfig::default();
        let mut d = Ddpg::new(3, &layout(), &cfg).unwrap();
        let buf = filled_buffer(3, 2, 6);
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let mut batch = buf.sample(64, &mut rng);
        batch.rewards.iter_mut().for_each(|r| *r *= 1000.0);
        let s = d.update(&batch, 0.0).unwrap();
        assert!(
            s.critic_grad_norm > 0.5,
            "test needs a gradient above the bound: {s:?}"
        );
        for _ in 0..50 {
            let s = d.update(&buf.sample(64, &mut rng), 0.9).unwrap();
            assert!(s.critic_loss.is_finite() && s.actor_grad_norm.is_finite());
        }
    }

    #[test]
    fn rejects_mismatched_batches() {
        let mut d = Ddpg::new(3, &layout(), &DdpgConfig::default()).unwrap();
        let buf = filled_buffer(4, 2, 8);
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        let e = d
            .update(&buf.sample(8, &mut rng), 0.5)
            .unwrap_err()
            .to_string();
        assert!(e.contains("4 detectors"), "{e}");
        assert!(d.act(&[0.0; 2], None).is_err());
    }
}
