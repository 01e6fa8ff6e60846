//! `greenwave export`: the trained DDPG actor of a state directory as a
//! safetensors file, plus a JSON sidecar that says what its inputs and
//! outputs mean (detector ids and lanes in, traffic-light phases out), so
//! the actor can run outside greenwave. A `dqn` run's network goes the
//! same way through `crate::export::dqn`.

pub mod dqn;

use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use common::algo::Algo;
use common::model::Scenario;
use common::splits::actor;
use common::splits::adjustment::PhaseLayout;
use serde::Serialize;

use crate::trained;

#[derive(clap::Args)]
pub struct Args {
    /// The learner's state directory (no learner may be running on it).
    #[arg(long)]
    pub state_dir: PathBuf,
    /// The safetensors file to write; the sidecar is the same path with `.json`.
    #[arg(long)]
    pub out: PathBuf,
    /// The scenario the run trained on (default: the name the run recorded).
    #[arg(long)]
    pub scenario: Option<String>,
    /// Export the policy the learner kept for the run's best stretch of
    /// evaluations instead of the last checkpoint's.
    #[arg(long)]
    pub best: bool,
}

/// One input of the actor.
#[derive(Debug, Serialize, serde::Deserialize, PartialEq)]
pub struct Input {
    pub index: usize,
    pub detector: String,
    pub lane: String,
    /// Position along the lane, in m.
    pub pos: f64,
    /// The lane's speed limit in m/s, the denominator of the speed score.
    pub lane_speed_limit_m_s: f64,
}

/// One output of the actor.
#[derive(Debug, Serialize, serde::Deserialize, PartialEq)]
pub struct Output {
    pub index: usize,
    pub tl: String,
    /// Index of the phase in the traffic light's program.
    pub phase: usize,
    /// The phase's own duration in s.
    pub own_duration_s: f64,
    /// SUMO's signal state string of the phase.
    pub state: String,
}

/// The sidecar: everything a user of the safetensors file needs to know.
#[derive(Debug, Serialize, serde::Deserialize, PartialEq)]
pub struct Sidecar {
    pub format: String,
    pub algo: String,
    pub scenario: String,
    pub policy_version: u64,
    pub learner_steps: u64,
    /// File name of the weights, next to this file.
    pub weights: String,
    pub episode_step_s: f64,
    /// What each input value is.
    pub input_meaning: String,
    pub inputs: Vec<Input>,
    /// What each output value is.
    pub output_meaning: String,
    pub outputs: Vec<Output>,
    /// How the tensors compute the outputs.
    pub network: String,
}

/// The sidecar's path for a weights file.
pub fn sidecar_path(out: &Path) -> PathBuf {
    out.with_extension("json")
}

/// Describes the actor's inputs and outputs on `scenario`.
pub fn describe(scenario: &Scenario) -> (Vec<Input>, Vec<Output>) {
    let inputs = scenario
        .detectors
        .iter()
        .enumerate()
        .map(|(index, d)| Input {
            index,
            detector: d.id.clone(),
            lane: d.lane.clone(),
            pos: d.pos,
            lane_speed_limit_m_s: scenario.net.lanes[d.lane_index].speed,
        })
        .collect();
    let layout = PhaseLayout::from_scenario(scenario);
    let mut outputs = Vec::new();
    for t in &layout.tls {
        let logic = &scenario.net.tl_logics[t.tl_index];
        for (phase, (d, c)) in t.durations.iter().zip(&t.controlled).enumerate() {
            if *c {
                outputs.push(Output {
                    index: outputs.len(),
                    tl: t.tl_id.clone(),
                    phase,
                    own_duration_s: *d,
                    state: logic.phases[phase].state.clone(),
                });
            }
        }
    }
    (inputs, outputs)
}

/// Writes the weights and the sidecar; returns the sidecar's path.
pub fn export(state_dir: &Path, out: &Path, scenario: Option<&str>, best: bool) -> Result<PathBuf> {
    let id = trained::identity(state_dir)?;
    if !matches!(id.algo, Algo::Ddpg | Algo::Dqn) {
        bail!(
            "{}: holds a {} run; export writes DDPG actors and DQN networks",
            state_dir.display(),
            id.algo
        );
    }
    let spec = scenario.unwrap_or(&id.scenario);
    let dir = crate::catalog::resolve(spec)?;
    let scenario =
        common::scenario::load(&dir).with_context(|| format!("loading scenario '{spec}'"))?;
    let run = trained::load_policy(state_dir, &scenario, best)?;
    if let Some(window) = run.own_program {
        bail!(
            "{}: no evaluation window of this run beat the own program (the best averaged {window:+.1} % \
             delay change), so the kept best is the scenario's own timings: there is no trained policy \
             to export with --best (without --best: the last checkpoint's)",
            state_dir.display()
        );
    }
    let sidecar = sidecar_path(out);
    if sidecar == out {
        bail!(
            "--out {}: the sidecar would overwrite the weights; name the weights file e.g. actor.safetensors",
            out.display()
        );
    }
    if id.algo == Algo::Dqn {
        return crate::export::dqn::export(&run, &scenario, out, &sidecar);
    }
    // Checked before anything is written: the file must be what workers run.
    actor::PolicyActor::from_safetensors(&run.policy_bytes, &PhaseLayout::from_scenario(&scenario))
        .map_err(|e| anyhow::anyhow!("the checkpoint's actor does not load: {e}"))?;
    let (inputs, outputs) = describe(&scenario);
    let meta = Sidecar {
        format: "greenwave-ddpg-actor/1".into(),
        algo: run.identity.algo.to_string(),
        scenario: scenario.config.name.clone(),
        policy_version: run.policy_version,
        learner_steps: run.learner_steps,
        weights: out
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default(),
        episode_step_s: scenario.config.episode_step,
        input_meaning: format!(
            "speed score of each detector over one episode step ({} s): min(count-weighted mean \
             speed / lane speed limit, 1); with no vehicle counted 0 if mean occupancy >= 50 % \
             (a standing queue), else 1",
            scenario.config.episode_step
        ),
        inputs,
        output_meaning: "duration ratio of each controlled phase: new duration = ratio x own \
             duration; the ratios of one traffic light keep its cycle (sum of its controlled \
             phases) and every phase keeps at least 20 % of its own duration; uncontrolled \
             phases (inter-phases) keep their duration"
            .into(),
        outputs,
        network: format!(
            "x = inputs; for each i: x = leaky_relu(x @ {w} + {b}) (weights [in, out], slope = \
             metadata '{slope}'); batch normalisation in evaluation mode: x = (x - {mean}) / \
             sqrt({var} + metadata '{eps}') * {gamma} + {beta}; a = clamp(relu(x @ {ow} + {ob}), \
             {min}, {max}); per traffic light g with own durations d and cycle C: ratio_p = 0.2 + \
             0.8 * C / d_p * a_p / sum(a over g)",
            w = actor::hidden_weight_name(0).replace(".0.", ".i."),
            b = actor::hidden_bias_name(0).replace(".0.", ".i."),
            slope = actor::META_LEAKY_SLOPE,
            mean = actor::BN_MEAN,
            var = actor::BN_VAR,
            eps = actor::META_BN_EPS,
            gamma = actor::BN_GAMMA,
            beta = actor::BN_BETA,
            ow = actor::OUT_WEIGHT,
            ob = actor::OUT_BIAS,
            min = actor::FACTOR_MIN,
            max = actor::FACTOR_MAX,
        ),
    };
    if let Some(parent) = out.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent)
            .with_context(|| format!("creating {}", parent.display()))?;
    }
    std::fs::write(out, &run.policy_bytes).with_context(|| format!("writing {}", out.display()))?;
    std::fs::write(&sidecar, serde_json::to_vec_pretty(&meta)?)
        .with_context(|| format!("writing {}", sidecar.display()))?;
    Ok(sidecar)
}

pub fn run(args: Args) -> Result<()> {
    let sidecar = export(
        &args.state_dir,
        &args.out,
        args.scenario.as_deref(),
        args.best,
    )?;
    println!(
        "wrote {} (weights) and {} (inputs and outputs)",
        args.out.display(),
        sidecar.display()
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use learner::server::config::LearnerConfig;
    use learner::server::store::{BestInfo, BestPolicy, Checkpoint, Counters, RunIdentity, Store};

    #[test]
    fn exported_actor_loads_back_and_acts_the_same() {
        let dir = tempfile::tempdir().unwrap();
        let sc = common::scenario::load(&crate::catalog::resolve("network-a").unwrap()).unwrap();
        let layout = PhaseLayout::from_scenario(&sc);
        let cfg = LearnerConfig::default();
        let algo = learner::algo::make(cfg.algo, &sc, &layout, &cfg.ddpg, &cfg.qlearning, &cfg.dqn)
            .unwrap();
        {
            let store = Store::open(dir.path()).unwrap();
            store
                .check_identity(&RunIdentity {
                    scenario: sc.config.name.clone(),
                    algo: Algo::Ddpg,
                    n_detectors: sc.detectors.len(),
                    n_actions: layout.n_actions(),
                })
                .unwrap();
            store.save_learner_config(&cfg).unwrap();
            store
                .save_checkpoint(&Checkpoint {
                    counters: Counters {
                        policy_version: 7,
                        ..Default::default()
                    },
                    algo_state: algo.save_state().unwrap(),
                })
                .unwrap();
        }
        let out = dir.path().join("out/actor.safetensors");
        let sidecar = export(dir.path(), &out, None, false).unwrap();
        assert_eq!(sidecar, dir.path().join("out/actor.json"));
        let exported =
            actor::PolicyActor::from_safetensors(&std::fs::read(&out).unwrap(), &layout).unwrap();
        let original =
            actor::PolicyActor::from_safetensors(&algo.policy_bytes().unwrap(), &layout).unwrap();
        for k in 0..20 {
            let state: Vec<f32> = (0..sc.detectors.len())
                .map(|i| ((i * 7 + k * 3) % 11) as f32 / 10.0)
                .collect();
            assert_eq!(exported.act(&state, None), original.act(&state, None));
        }
        let meta: Sidecar = serde_json::from_slice(&std::fs::read(&sidecar).unwrap()).unwrap();
        assert_eq!(meta.policy_version, 7);
        assert_eq!(meta.inputs.len(), 8);
        assert_eq!(meta.inputs[0].detector, sc.detectors[0].id);
        assert_eq!(meta.inputs[0].lane, sc.detectors[0].lane);
        let phases: Vec<(String, usize, f64)> = meta
            .outputs
            .iter()
            .map(|o| (o.tl.clone(), o.phase, o.own_duration_s))
            .collect();
        assert_eq!(
            phases,
            vec![("C".to_string(), 0, 15.0), ("C".to_string(), 3, 70.0)]
        );
        assert_eq!(meta.weights, "actor.safetensors");
        // An --out ending in .json would be overwritten by its own sidecar.
        let e = export(dir.path(), &dir.path().join("x.json"), None, false).unwrap_err();
        assert!(format!("{e:#}").contains("overwrite"), "{e:#}");

        // --best: none kept yet is an error that says why.
        let best_out = dir.path().join("best/actor.safetensors");
        let e = export(dir.path(), &best_out, None, true).unwrap_err();
        assert!(
            format!("{e:#}").contains("no best policy kept yet"),
            "{e:#}"
        );
        // Once the learner kept one (here: the same actor with one output bias
        // halved or doubled), --best writes exactly those bytes, with its
        // version and updates, and the default stays the checkpoint's.
        let mut best_bytes = algo.policy_bytes().unwrap();
        *best_bytes.last_mut().unwrap() ^= 1;
        actor::PolicyActor::from_safetensors(&best_bytes, &layout).expect("still a valid actor");
        {
            let store = Store::open(dir.path()).unwrap();
            store
                .save_best_policy(&BestPolicy {
                    info: BestInfo {
                        policy_version: 5,
                        at_episode: 60,
                        learner_steps: 4000,
                        delay_change_pct: -21.0,
                        avg_reward: 0.002,
                    },
                    bytes: best_bytes.clone(),
                })
                .unwrap();
            store.flush().unwrap();
        }
        let sidecar = export(dir.path(), &best_out, None, true).unwrap();
        assert!(
            std::fs::read(&best_out).unwrap() == best_bytes,
            "--best writes the kept bytes"
        );
        let meta: Sidecar = serde_json::from_slice(&std::fs::read(&sidecar).unwrap()).unwrap();
        assert_eq!((meta.policy_version, meta.learner_steps), (5, 4000));
        export(dir.path(), &out, None, false).unwrap();
        assert!(
            std::fs::read(&out).unwrap() != best_bytes,
            "without --best the checkpoint's actor, not the kept one"
        );
    }
}
