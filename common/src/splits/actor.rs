//! The DDPG actor as the workers run it: inference only, in plain f32 loops.
//!
//! The learner trains the actor (its own forward and backward passes) and
//! ships the target actor's weights as safetensors bytes; this module reads those bytes and computes
//! the same function as the learner's actor in evaluation mode (batch
//! normalisation with its running statistics), so that the worker crate needs
//! no tensor library. The tensor names and layouts below are the contract
//! between the two sides.
//!
//! The actor, front to back, as the paper sets it:
//! dense Leaky-ReLU layers → batch normalisation → dense + ReLU →
//! clip to [0.2, 3.0] → exploration noise (clip again) → phase adjustment
//! ([`crate::splits::adjustment::PhaseAdjustment`]).
//! Its output is one duration *ratio* per controlled phase: new duration over
//! own duration, so a ratio of 1.0 leaves a phase as it is.

use std::collections::HashMap;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use serde::{Deserialize, Serialize};

use crate::splits::adjustment::{PhaseAdjustment, PhaseLayout};

/// Smallest factor the actor emits before the phase adjustment.
pub const FACTOR_MIN: f32 = 0.2;
/// Largest factor the actor emits before the phase adjustment.
pub const FACTOR_MAX: f32 = 3.0;

/// Name of hidden dense layer `i`'s weight, shaped `[in, out]`.
pub fn hidden_weight_name(i: usize) -> String {
    format!("hidden.{i}.w")
}
/// Name of hidden dense layer `i`'s bias, shaped `[out]`.
pub fn hidden_bias_name(i: usize) -> String {
    format!("hidden.{i}.b")
}
/// Batch normalisation scale, `[n_actions]`.
pub const BN_GAMMA: &str = "bn.gamma";
/// Batch normalisation shift, `[n_actions]`.
pub const BN_BETA: &str = "bn.beta";
/// Batch normalisation running mean, `[n_actions]`.
pub const BN_MEAN: &str = "bn.running_mean";
/// Batch normalisation running (unbiased) variance, `[n_actions]`.
pub const BN_VAR: &str = "bn.running_var";
/// The dense layer after batch normalisation, `[n_actions, n_actions]`.
pub const OUT_WEIGHT: &str = "out.w";
/// Its bias, `[n_actions]`.
pub const OUT_BIAS: &str = "out.b";
/// Metadata key: negative slope of the Leaky ReLUs.
pub const META_LEAKY_SLOPE: &str = "leaky_slope";
/// Metadata key: epsilon added to the variance in batch normalisation.
pub const META_BN_EPS: &str = "bn_eps";

/// Which random process drives exploration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum NoiseKind {
    /// Ornstein–Uhlenbeck: temporally correlated, as in the DDPG paper.
    Ou,
    /// Independent Gaussian noise at every step.
    Gaussian,
}

/// Exploration noise added to the clipped factors before the phase adjustment.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct NoiseConfig {
    /// The random process.
    pub kind: NoiseKind,
    /// Standard deviation of each step's innovation, in factor units (the
    /// factors live in [0.2, 3.0], so 0.2 is a sizeable push).
    pub scale: f32,
    /// Ornstein–Uhlenbeck mean reversion per step; unused for Gaussian noise.
    pub theta: f32,
}

impl Default for NoiseConfig {
    fn default() -> Self {
        NoiseConfig {
            kind: NoiseKind::Ou,
            scale: 0.2,
            theta: 0.15,
        }
    }
}

/// The state of one episode's exploration process, one value per action.
#[derive(Debug, Clone)]
pub struct NoiseState {
    config: NoiseConfig,
    /// Current Ornstein–Uhlenbeck value (or last Gaussian draw).
    x: Vec<f32>,
    /// Seeded, so an episode's exploration is reproducible from its seed.
    rng: ChaCha8Rng,
}

impl NoiseState {
    pub fn new(config: NoiseConfig, n_actions: usize, seed: u64) -> NoiseState {
        NoiseState {
            config,
            x: vec![0.0; n_actions],
            rng: ChaCha8Rng::seed_from_u64(seed),
        }
    }

    /// Starts a new episode: the Ornstein–Uhlenbeck process returns to zero.
    pub fn reset(&mut self) {
        self.x.iter_mut().for_each(|v| *v = 0.0);
    }

    /// Advances the process one step and returns the noise to add.
    pub fn sample(&mut self) -> &[f32] {
        let NoiseConfig { kind, scale, theta } = self.config;
        for v in &mut self.x {
            let e: f32 = StandardNormal.sample(&mut self.rng);
            *v = match kind {
                NoiseKind::Ou => *v - theta * *v + scale * e,
                NoiseKind::Gaussian => scale * e,
            };
        }
        &self.x
    }
}

/// A dense layer, weight stored `[in, out]` row-major.
#[derive(Debug, Clone)]
struct Dense {
    w: Vec<f32>,
    b: Vec<f32>,
    n_in: usize,
    n_out: usize,
}

impl Dense {
    fn forward(&self, x: &[f32]) -> Vec<f32> {
        let mut y = self.b.clone();
        for (i, xi) in x.iter().enumerate() {
            let row = &self.w[i * self.n_out..(i + 1) * self.n_out];
            for (yj, wij) in y.iter_mut().zip(row) {
                *yj += xi * wij;
            }
        }
        y
    }
}

/// The target actor in evaluation mode, for the workers.
#[derive(Debug, Clone)]
pub struct PolicyActor {
    hidden: Vec<Dense>,
    bn_gamma: Vec<f32>,
    bn_beta: Vec<f32>,
    bn_mean: Vec<f32>,
    bn_var: Vec<f32>,
    bn_eps: f32,
    out: Dense,
    leaky_slope: f32,
    adjustment: PhaseAdjustment,
}

fn read_f32(
    st: &safetensors::SafeTensors<'_>,
    name: &str,
    shape: &[usize],
) -> Result<Vec<f32>, String> {
    let t = st
        .tensor(name)
        .map_err(|e| format!("actor weights: tensor '{name}': {e}"))?;
    if t.dtype() != safetensors::Dtype::F32 {
        return Err(format!(
            "actor weights: tensor '{name}' is {:?}, expected F32",
            t.dtype()
        ));
    }
    if t.shape() != shape {
        return Err(format!(
            "actor weights: tensor '{name}' has shape {:?}, expected {shape:?}",
            t.shape()
        ));
    }
    Ok(t.data()
        .chunks_exact(4)
        .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
        .collect())
}

fn read_meta(meta: &HashMap<String, String>, key: &str) -> Result<f32, String> {
    let v = meta
        .get(key)
        .ok_or_else(|| format!("actor weights: metadata '{key}' missing"))?;
    v.parse()
        .map_err(|_| format!("actor weights: metadata '{key}' = '{v}', expected a number"))
}

impl PolicyActor {
    /// Reads the learner's actor weights. `layout` must be the scenario's
    /// phase layout the learner trained on; shapes are checked against it.
    pub fn from_safetensors(bytes: &[u8], layout: &PhaseLayout) -> Result<PolicyActor, String> {
        let (_, header) = safetensors::SafeTensors::read_metadata(bytes)
            .map_err(|e| format!("actor weights: {e}"))?;
        let meta = header.metadata().clone().unwrap_or_default();
        let st = safetensors::SafeTensors::deserialize(bytes)
            .map_err(|e| format!("actor weights: {e}"))?;
        let adjustment = PhaseAdjustment::from_layout(layout)?;
        let n_act = adjustment.n_actions();

        let mut hidden = Vec::new();
        let mut n_in = None;
        while let Ok(t) = st.tensor(&hidden_weight_name(hidden.len())) {
            let i = hidden.len();
            let &[rows, cols] = t.shape() else {
                return Err(format!(
                    "actor weights: tensor '{}' has shape {:?}, expected [in, out]",
                    hidden_weight_name(i),
                    t.shape()
                ));
            };
            if let Some(prev) = n_in {
                if prev != rows {
                    return Err(format!(
                        "actor weights: tensor '{}' takes {rows} inputs, the layer before gives {prev}",
                        hidden_weight_name(i)
                    ));
                }
            }
            hidden.push(Dense {
                w: read_f32(&st, &hidden_weight_name(i), &[rows, cols])?,
                b: read_f32(&st, &hidden_bias_name(i), &[cols])?,
                n_in: rows,
                n_out: cols,
            });
            n_in = Some(cols);
        }
        let last = hidden
            .last()
            .ok_or_else(|| format!("actor weights: no '{}'", hidden_weight_name(0)))?;
        if last.n_out != n_act {
            return Err(format!(
                "actor weights give {} actions, the scenario has {n_act} controlled phases",
                last.n_out
            ));
        }
        Ok(PolicyActor {
            bn_gamma: read_f32(&st, BN_GAMMA, &[n_act])?,
            bn_beta: read_f32(&st, BN_BETA, &[n_act])?,
            bn_mean: read_f32(&st, BN_MEAN, &[n_act])?,
            bn_var: read_f32(&st, BN_VAR, &[n_act])?,
            bn_eps: read_meta(&meta, META_BN_EPS)?,
            out: Dense {
                w: read_f32(&st, OUT_WEIGHT, &[n_act, n_act])?,
                b: read_f32(&st, OUT_BIAS, &[n_act])?,
                n_in: n_act,
                n_out: n_act,
            },
            leaky_slope: read_meta(&meta, META_LEAKY_SLOPE)?,
            hidden,
            adjustment,
        })
    }

    /// Number of detector readings the actor expects.
    pub fn n_inputs(&self) -> usize {
        self.hidden[0].n_in
    }

    /// Number of controlled phases, the length of `act`'s output.
    pub fn n_actions(&self) -> usize {
        self.adjustment.n_actions()
    }

    /// The clipped factors in [0.2, 3.0], noise included when given.
    pub fn factors(&self, state: &[f32], noise: Option<&mut NoiseState>) -> Vec<f32> {
        let mut x = state.to_vec();
        for layer in &self.hidden {
            x = layer.forward(&x);
            for v in &mut x {
                if *v < 0.0 {
                    *v *= self.leaky_slope;
                }
            }
        }
        for (j, v) in x.iter_mut().enumerate() {
            *v = (*v - self.bn_mean[j]) / (self.bn_var[j] + self.bn_eps).sqrt() * self.bn_gamma[j]
                + self.bn_beta[j];
        }
        let mut a = self.out.forward(&x);
        for v in &mut a {
            *v = v.max(0.0).clamp(FACTOR_MIN, FACTOR_MAX);
        }
        if let Some(noise) = noise {
            for (v, e) in a.iter_mut().zip(noise.sample()) {
                *v = (*v + e).clamp(FACTOR_MIN, FACTOR_MAX);
            }
        }
        a
    }

    /// The action: one duration ratio per controlled phase, each junction's
    /// cycle kept. `state` must hold `n_inputs()` values (the caller checks
    /// dimensions against the scenario once; extra values are ignored,
    /// missing ones read as absent inputs).
    pub fn act(&self, state: &[f32], noise: Option<&mut NoiseState>) -> Vec<f32> {
        self.adjustment.apply(&self.factors(state, noise))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ou_noise_is_seeded_and_mean_reverting() {
        let cfg = NoiseConfig::default();
        let mut a = NoiseState::new(cfg, 3, 7);
        let mut b = NoiseState::new(cfg, 3, 7);
        for _ in 0..10 {
            assert_eq!(a.sample(), b.sample());
        }
        let quiet = NoiseConfig { scale: 0.0, ..cfg };
        let mut c = NoiseState::new(quiet, 1, 1);
        c.x[0] = 1.0;
        assert!((c.sample()[0] - 0.85).abs() < 1e-6);
    }
}
