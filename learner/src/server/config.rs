//! The learner process's settings: defaults, then an optional TOML file
//! (`--config`), then flags. The state directory records them, so tools
//! rebuild a run's algorithm with the settings it was trained with.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use serde::{Deserialize, Serialize};

use crate::algo::config::DdpgConfig;
use crate::algo::dqn::DqnConfig;
use crate::algo::gamma::GammaSchedule;
use crate::algo::qlearning::QLearningConfig;
use crate::algo::Algo;

/// Everything a learner process needs, filled from defaults, an optional
/// TOML file (`--config`) and flags, in that order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LearnerConfig {
    /// The algorithm trained (`--algo`).
    pub algo: Algo,
    /// Address the gRPC server listens on.
    pub listen: String,
    /// Simulation backend the workers run.
    pub backend: String,
    /// Backend of the evaluation episodes, which judge the kept best
    /// policy (`--eval-backend`); empty: `backend`. Where it differs,
    /// evaluation episodes go only to workers that run it.
    pub eval_backend: String,
    /// Episodes to complete; 0 = until stopped.
    pub episodes: u64,
    /// Every n-th episode is an evaluation (no noise, fixed seeds).
    pub eval_every: u64,
    /// Distinct evaluation seeds, cycled.
    pub eval_seeds: u64,
    /// Seed of explore episode e is `seed + e`.
    pub seed: u64,
    /// Transitions per batch workers send.
    pub batch_transitions: u32,
    /// Bound on updates per acknowledged transition, so a fast learner does
    /// not overfit a small buffer while workers are still simulating.
    pub max_updates_per_transition: f64,
    /// Seconds between checkpoints while training.
    pub checkpoint_every_s: f64,
    /// Largest gRPC message in or out, in bytes.
    pub max_message_bytes: usize,
    /// A worker silent this long loses its in-flight episode to another.
    pub stale_after_s: f64,
    /// Bearer token every call but health checks must carry (from
    /// `--token-file` or `GREENWAVE_TOKEN`, never from the TOML file).
    #[serde(skip)]
    pub token: Option<String>,
    /// Allow listening on a non-loopback address without a token.
    #[serde(skip)]
    pub insecure: bool,
    /// TLS certificate and key (PEM) of the gRPC server; plain HTTP/2 when unset.
    #[serde(skip)]
    pub tls_cert: Option<PathBuf>,
    #[serde(skip)]
    pub tls_key: Option<PathBuf>,
    /// Address of the HTTP server with Prometheus metrics and the dashboard
    /// (`--metrics-listen`); none when unset.
    #[serde(default)]
    pub metrics_listen: Option<String>,
    pub ddpg: DdpgConfig,
    /// Settings of `--algo qlearning` (its discount factor is `ddpg.gamma`'s schedule).
    pub qlearning: QLearningConfig,
    /// Settings of `--algo dqn` (its discount factor is `dqn.gamma`'s schedule).
    pub dqn: DqnConfig,
    /// The `phases` mode's timing over the scenario's (`[phases]`:
    /// `decision_interval`, `min_green`, `max_green`, `max_red`; the flags of the same
    /// names); the workers decide by it.
    pub phases: common::phases::program::TimingOverride,
}

impl Default for LearnerConfig {
    fn default() -> Self {
        LearnerConfig {
            algo: Algo::Ddpg,
            listen: "127.0.0.1:50051".into(),
            backend: "micro".into(),
            eval_backend: String::new(),
            episodes: 0,
            eval_every: 5,
            eval_seeds: 3,
            seed: 1,
            batch_transitions: 10,
            max_updates_per_transition: 8.0,
            checkpoint_every_s: 10.0,
            max_message_bytes: 16 << 20,
            stale_after_s: 60.0,
            token: None,
            insecure: false,
            metrics_listen: None,
            tls_cert: None,
            tls_key: None,
            ddpg: DdpgConfig::default(),
            qlearning: QLearningConfig::default(),
            dqn: DqnConfig::default(),
            phases: Default::default(),
        }
    }
}

impl LearnerConfig {
    /// The discount-factor schedule of this run's algorithm: `dqn.gamma`
    /// for dqn, the paper's `ddpg.gamma` for the others.
    pub fn gamma_schedule(&self) -> &GammaSchedule {
        match self.algo {
            Algo::Dqn => &self.dqn.gamma,
            _ => &self.ddpg.gamma,
        }
    }

    /// The backend evaluation episodes run on.
    pub fn eval_backend(&self) -> &str {
        if self.eval_backend.is_empty() {
            &self.backend
        } else {
            &self.eval_backend
        }
    }

    pub fn from_toml_file(path: &Path) -> Result<LearnerConfig> {
        let text =
            std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
        let cfg: LearnerConfig =
            toml::from_str(&text).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
        cfg.ddpg
            .validate()
            .map_err(|(k, m)| anyhow::anyhow!("{}: key 'ddpg.{k}': {m}", path.display()))?;
        cfg.qlearning
            .validate()
            .map_err(|(k, m)| anyhow::anyhow!("{}: key 'qlearning.{k}': {m}", path.display()))?;
        cfg.dqn
            .validate()
            .map_err(|(k, m)| anyhow::anyhow!("{}: key 'dqn.{k}': {m}", path.display()))?;
        Ok(cfg)
    }
}

/// The state directory `greenwave train` uses when none is given.
pub fn default_state_dir(scenario: &str, algo: Algo) -> PathBuf {
    PathBuf::from("greenwave-runs").join(format!("{}-{algo}", scenario.replace('/', "-")))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The long-run settings shipped in examples/ load through the same path
    /// as `--config` and change only what they say: gamma held at 0.5 after
    /// a myopic start.
    #[test]
    fn shipped_long_run_config_holds_gamma_at_half() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/long-run.toml");
        let cfg = LearnerConfig::from_toml_file(&path).unwrap();
        let g = &cfg.ddpg.gamma;
        assert_eq!(g.gamma(0), 0.0);
        assert!((g.gamma(10) - 0.25).abs() < 1e-12);
        assert_eq!(g.gamma(20), 0.5);
        assert_eq!(g.gamma(2000), 0.5);
        let defaults = LearnerConfig::default();
        let ddpg = DdpgConfig {
            gamma: defaults.ddpg.gamma.clone(),
            ..cfg.ddpg.clone()
        };
        assert_eq!(ddpg, defaults.ddpg);
        assert_eq!(cfg.episodes, defaults.episodes);
    }

    /// dqn discounts by its own schedule (myopic, then held at 0.5), the
    /// other algorithms by the paper's; `[dqn] gamma` sets it from the TOML
    /// file and a bad knot is named.
    #[test]
    fn dqn_discounts_by_its_own_schedule() {
        let mut cfg = LearnerConfig {
            algo: Algo::Dqn,
            ..LearnerConfig::default()
        };
        let g = cfg.gamma_schedule();
        assert_eq!(g.gamma(0), 0.0);
        assert_eq!(g.gamma(20), 0.5);
        assert_eq!(g.gamma(100_000), 0.5);
        cfg.algo = Algo::Ddpg;
        assert!((cfg.gamma_schedule().gamma(100_000) - 0.9).abs() < 1e-12);

        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("run.toml");
        std::fs::write(
            &path,
            "algo = \"dqn\"\n[dqn]\ngamma = [[0, 0.2], [10, 0.8]]\n",
        )
        .unwrap();
        let cfg = LearnerConfig::from_toml_file(&path).unwrap();
        assert!((cfg.gamma_schedule().gamma(5) - 0.5).abs() < 1e-12);
        assert_eq!(cfg.ddpg.gamma, GammaSchedule::default());
        std::fs::write(&path, "[dqn]\ngamma = [[0, 0.2], [10, 1.5]]\n").unwrap();
        let e = LearnerConfig::from_toml_file(&path)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("dqn.gamma") && e.contains("1.5") && e.contains("[0, 1)"),
            "{e}"
        );
    }
}
