//! DDPG hyperparameters: one struct with defaults, optionally read from TOML.

use std::path::Path;

use common::splits::actor::NoiseConfig;
use serde::{Deserialize, Serialize};

use crate::algo::gamma::GammaSchedule;

/// Everything that shapes DDPG training. Every field has a default, so a
/// TOML file names only what it changes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DdpgConfig {
    /// Widths of the actor's Leaky-ReLU layers between the state and the
    /// layer of one unit per phase. `None` derives them from the scenario
    /// (see `actor_widths`), so one file fits every network size.
    pub actor_hidden: Option<Vec<usize>>,
    /// Widths of the critic's Leaky-ReLU layers; `None` derives them
    /// (see `critic_widths`).
    pub critic_hidden: Option<Vec<usize>>,
    /// Adam step size of the actor.
    pub lr_actor: f64,
    /// Adam step size of the critic; larger than the actor's so that the
    /// critic tracks the policy it judges.
    pub lr_critic: f64,
    /// Soft target update rate: θ' ← τθ + (1−τ)θ'.
    pub tau: f64,
    /// Transitions per update.
    pub batch_size: usize,
    /// Transitions the replay buffer keeps; the oldest are overwritten.
    pub replay_capacity: usize,
    /// Global gradient-norm bound, applied to actor and critic separately.
    pub clip_norm: f64,
    /// Exploration noise the workers add during exploring episodes.
    pub noise: NoiseConfig,
    /// Discount factor per episode.
    pub gamma: GammaSchedule,
    /// Learner updates between two published policy versions (K).
    pub updates_per_policy: u64,
    /// Transitions stored before the first update, so early batches are not
    /// drawn from a handful of episodes.
    pub warmup_transitions: usize,
    /// Negative slope of every Leaky ReLU.
    pub leaky_slope: f64,
    /// Weight of the newest batch in batch normalisation's running statistics.
    pub bn_momentum: f64,
    /// Added to the variance in batch normalisation.
    pub bn_eps: f64,
    /// Seeds weight initialisation and replay sampling.
    pub seed: u64,
}

impl Default for DdpgConfig {
    fn default() -> Self {
        DdpgConfig {
            actor_hidden: None,
            critic_hidden: None,
            lr_actor: 1e-4,
            lr_critic: 1e-3,
            tau: 0.005,
            batch_size: 64,
            replay_capacity: 100_000,
            clip_norm: 0.5,
            noise: NoiseConfig::default(),
            gamma: GammaSchedule::default(),
            updates_per_policy: 50,
            warmup_transitions: 256,
            leaky_slope: 0.01,
            bn_momentum: 0.1,
            bn_eps: 1e-5,
            seed: 0,
        }
    }
}

/// Why a configuration file could not be used.
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    #[error("{file}: {message}")]
    Read { file: String, message: String },
    #[error("{file}: key '{key}': {message}")]
    Invalid {
        file: String,
        key: String,
        message: String,
    },
}

impl DdpgConfig {
    /// Reads a TOML file; keys it leaves out keep their defaults.
    pub fn from_toml_file(path: &Path) -> Result<DdpgConfig, ConfigError> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| ConfigError::Read {
            file: file.clone(),
            message: e.to_string(),
        })?;
        Self::from_toml_str(&text, &file)
    }

    /// Parses TOML text; `file` names the source in errors.
    pub fn from_toml_str(text: &str, file: &str) -> Result<DdpgConfig, ConfigError> {
        // toml's message names the key and shows the offending line.
        let cfg: DdpgConfig = toml::from_str(text).map_err(|e| ConfigError::Read {
            file: file.to_string(),
            message: e.to_string(),
        })?;
        cfg.validate()
            .map_err(|(key, message)| ConfigError::Invalid {
                file: file.to_string(),
                key: key.to_string(),
                message,
            })?;
        Ok(cfg)
    }

    /// Checks value ranges; the error is `(key, what was expected)`.
    pub fn validate(&self) -> Result<(), (&'static str, String)> {
        fn positive(key: &'static str, v: f64) -> Result<(), (&'static str, String)> {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err((key, format!("{v}, expected a positive number")))
            }
        }
        positive("lr_actor", self.lr_actor)?;
        positive("lr_critic", self.lr_critic)?;
        positive("clip_norm", self.clip_norm)?;
        positive("bn_eps", self.bn_eps)?;
        if !(self.tau > 0.0 && self.tau <= 1.0) {
            return Err(("tau", format!("{}, expected a value in (0, 1]", self.tau)));
        }
        if !(self.bn_momentum > 0.0 && self.bn_momentum <= 1.0) {
            return Err((
                "bn_momentum",
                format!("{}, expected a value in (0, 1]", self.bn_momentum),
            ));
        }
        if !(0.0..1.0).contains(&self.leaky_slope) {
            return Err((
                "leaky_slope",
                format!("{}, expected a value in [0, 1)", self.leaky_slope),
            ));
        }
        // Batch normalisation needs two rows for a variance.
        if self.batch_size < 2 {
            return Err((
                "batch_size",
                format!("{}, expected at least 2", self.batch_size),
            ));
        }
        if self.replay_capacity < self.batch_size {
            return Err((
                "replay_capacity",
                format!(
                    "{}, expected at least batch_size ({})",
                    self.replay_capacity, self.batch_size
                ),
            ));
        }
        if self.updates_per_policy == 0 {
            return Err(("updates_per_policy", "0, expected at least 1".into()));
        }
        if !(self.noise.scale.is_finite() && self.noise.scale >= 0.0) {
            return Err((
                "noise.scale",
                format!("{}, expected a number ≥ 0", self.noise.scale),
            ));
        }
        if !(0.0..=1.0).contains(&self.noise.theta) {
            return Err((
                "noise.theta",
                format!("{}, expected a value in [0, 1]", self.noise.theta),
            ));
        }
        for (key, widths) in [
            ("actor_hidden", &self.actor_hidden),
            ("critic_hidden", &self.critic_hidden),
        ] {
            if let Some(w) = widths {
                if w.contains(&0) {
                    return Err((key, format!("{w:?}, expected widths of at least 1")));
                }
            }
        }
        if self.critic_hidden.as_ref().is_some_and(Vec::is_empty) {
            return Err(("critic_hidden", "[], expected at least one layer".into()));
        }
        self.gamma.validate().map_err(|m| ("gamma", m))
    }

    /// The actor's hidden widths. Derived rule, with m = max(n_det, n_act):
    /// [2m, 4m], then the layer of n_act units — widening then shrinking as
    /// the paper draws it.
    pub fn actor_widths(&self, n_det: usize, n_act: usize) -> Vec<usize> {
        let m = n_det.max(n_act);
        self.actor_hidden
            .clone()
            .unwrap_or_else(|| vec![2 * m, 4 * m])
    }

    /// The critic's hidden widths. Derived rule, with m = max(n_det, n_act):
    /// [4m, 2m]; Network C (29 detectors, 102 phases) gets 131→408→204→29.
    pub fn critic_widths(&self, n_det: usize, n_act: usize) -> Vec<usize> {
        let m = n_det.max(n_act);
        self.critic_hidden
            .clone()
            .unwrap_or_else(|| vec![4 * m, 2 * m])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn partial_file_keeps_defaults() {
        let cfg = DdpgConfig::from_toml_str(
            "tau = 0.01\n[noise]\nkind = \"gaussian\"\n[[gamma]]\n",
            "x.toml",
        );
        // `gamma` is a list of [episode, gamma] pairs, not a table array.
        assert!(cfg.is_err());
        let cfg = DdpgConfig::from_toml_str(
            "tau = 0.01\ngamma = [[0, 0.0], [10, 0.5]]\n[noise]\nkind = \"gaussian\"\n",
            "x.toml",
        )
        .unwrap();
        assert_eq!(cfg.tau, 0.01);
        assert_eq!(cfg.noise.kind, common::splits::actor::NoiseKind::Gaussian);
        assert_eq!(cfg.noise.scale, NoiseConfig::default().scale);
        assert_eq!(cfg.gamma.knots, vec![(0, 0.0), (10, 0.5)]);
        assert_eq!(cfg.batch_size, 64);
    }

    #[test]
    fn errors_name_file_and_key() {
        let e = DdpgConfig::from_toml_str("tau = 2.0\n", "run.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("run.toml") && e.contains("'tau'"), "{e}");
        let e = DdpgConfig::from_toml_str("tua = 0.1\n", "run.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("run.toml") && e.contains("tua"), "{e}");
        let e = DdpgConfig::from_toml_str("gamma = [[0, 0.5], [0, 0.6]]\n", "run.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("'gamma'") && e.contains("increasing"), "{e}");
    }

    #[test]
    fn network_c_critic_matches_paper_size() {
        let cfg = DdpgConfig::default();
        assert_eq!(cfg.critic_widths(29, 102), vec![408, 204]);
        assert_eq!(cfg.actor_widths(8, 2), vec![16, 32]);
    }
}
