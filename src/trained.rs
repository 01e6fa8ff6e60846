//! A trained policy read back from a learner's state directory: the run's
//! identity and configuration, the algorithm rebuilt from its last
//! checkpoint, and the policy bytes the workers would receive; or the best
//! policy the learner kept (`load_best`). Used by `greenwave simulate
//! --controller policy:DIR` / `policy-best:DIR` and `greenwave export`.
//!
//! sled allows one process per directory, so this works while no learner
//! runs on it.

use std::path::Path;

use anyhow::{bail, Context, Result};
use common::model::Scenario;
use common::phases::program::TimingOverride;
use common::splits::adjustment::PhaseLayout;
use learner::server::config::LearnerConfig;
use learner::server::store::{RunIdentity, Store};

pub struct Trained {
    pub identity: RunIdentity,
    /// Version of the last published policy at checkpoint time (0 without a checkpoint).
    pub policy_version: u64,
    pub learner_steps: u64,
    /// The policy as workers receive it (for DDPG: the target actor as safetensors).
    pub policy_bytes: Vec<u8>,
    /// `Some(best window's mean delay change)` when the kept best is the
    /// scenario's own program: no evaluation window of the run beat it, so
    /// `policy-best` runs the own timings (`policy_bytes` is empty).
    pub own_program: Option<f64>,
    /// The run's changes to the scenario's `phases` timing (its learner's
    /// `--decision-interval`, `--min-green`, `--max-green`): a replay of its
    /// policy decides as the run did.
    pub timing: TimingOverride,
}

/// The `phases` timing the run's learner recorded (none for a run from
/// before timing could be set, or a `splits` run).
fn recorded_timing(store: &Store) -> Result<TimingOverride> {
    Ok(store
        .learner_config::<LearnerConfig>()?
        .map(|c| c.phases)
        .unwrap_or_default())
}

/// Checks that the run's policy can run on `scenario`. A `phases` run's
/// `dqn` network scores one junction's greens row by row, the same for
/// junctions of any shape, so it runs on any scenario (a scenario other
/// than its own is a zero-shot transfer, said on stderr). A `splits`
/// run's policy has one input per detector and one output per controlled
/// phase: it runs where those counts are the run's.
pub fn check_scenario(id: &RunIdentity, dir: &Path, scenario: &Scenario) -> Result<()> {
    let layout = PhaseLayout::from_scenario(scenario);
    let dims = learner::algo::dims(id.algo, scenario, &layout);
    let same_shape = id.n_detectors == dims.state && id.n_actions == dims.action;
    let row_by_row = id.algo == common::algo::Algo::Dqn;
    if !same_shape && !row_by_row {
        let (what_state, what_action) = match id.algo.mode() {
            common::algo::ControlMode::Splits => ("detectors", "controlled phases"),
            common::algo::ControlMode::Phases => ("values per junction", "actions"),
        };
        bail!(
            "{} holds a {} run trained on scenario {} ({} {what_state}, {} {what_action}), \
             but scenario {} has {} {what_state} and {} {what_action}: a {} policy runs only \
             on a scenario with the same numbers",
            dir.display(),
            id.algo,
            id.scenario,
            id.n_detectors,
            id.n_actions,
            scenario.config.name,
            dims.state,
            dims.action,
            id.algo,
        );
    }
    if id.scenario != scenario.config.name {
        eprintln!(
            "note: {} was trained on scenario {}; running it on {} zero-shot",
            dir.display(),
            id.scenario,
            scenario.config.name
        );
    }
    Ok(())
}

/// The run's identity, without rebuilding anything.
pub fn identity(dir: &Path) -> Result<RunIdentity> {
    let store = open(dir)?;
    store.identity()?.ok_or_else(|| {
        anyhow::anyhow!(
            "{}: no run recorded (a learner never started on it)",
            dir.display()
        )
    })
}

fn open(dir: &Path) -> Result<Store> {
    if !dir.join("greenwave.sled").exists() {
        bail!(
            "{}: not a learner state directory (no greenwave.sled inside)",
            dir.display()
        );
    }
    Store::open(dir).with_context(|| {
        format!(
            "opening {} (is a learner still running on it? sled allows one process per directory)",
            dir.display()
        )
    })
}

/// The store of a recorded run on `scenario`, and the run's identity.
fn open_run(dir: &Path, scenario: &Scenario) -> Result<(Store, RunIdentity)> {
    let store = open(dir)?;
    let identity = store.identity()?.ok_or_else(|| {
        anyhow::anyhow!(
            "{}: no run recorded (a learner never started on it)",
            dir.display()
        )
    })?;
    check_scenario(&identity, dir, scenario)?;
    Ok((store, identity))
}

/// Rebuilds the run's algorithm on `scenario` from the last checkpoint.
pub fn load(dir: &Path, scenario: &Scenario) -> Result<Trained> {
    let (store, identity) = open_run(dir, scenario)?;
    // The configuration the learner recorded (defaults for a directory
    // that recorded none): the networks' widths come from it.
    let mut config: LearnerConfig = store.learner_config()?.unwrap_or_default();
    config.algo = identity.algo;
    let layout = PhaseLayout::from_scenario(scenario);
    let mut algo = learner::algo::make(
        config.algo,
        scenario,
        &layout,
        &config.ddpg,
        &config.qlearning,
        &config.dqn,
    )?;
    let (mut policy_version, mut learner_steps) = (0, 0);
    if let Some(ck) = store.load_checkpoint()? {
        algo.load_state(&ck.algo_state).with_context(|| {
            format!(
                "{}: loading the checkpoint into a fresh {}",
                dir.display(),
                identity.algo
            )
        })?;
        policy_version = ck.counters.policy_version;
        learner_steps = ck.counters.learner_steps;
    } else if algo.learns() {
        bail!(
            "{}: no checkpoint yet; train first (the learner writes one every few seconds and when it stops)",
            dir.display()
        );
    }
    let policy_bytes = algo.policy_bytes()?;
    Ok(Trained {
        identity,
        policy_version,
        learner_steps,
        policy_bytes,
        own_program: None,
        timing: config.phases,
    })
}

/// The policy the learner kept for the run's best stretch of evaluations
/// (the lowest mean delay change over a full window of evaluation episodes),
/// or the own program when no window beat it (`Trained::own_program`).
pub fn load_best(dir: &Path, scenario: &Scenario) -> Result<Trained> {
    let (store, identity) = open_run(dir, scenario)?;
    let best = store.load_best_policy()?.ok_or_else(|| {
        anyhow::anyhow!(
            "{}: no best policy kept yet; the learner keeps one once a full window of \
             {} evaluation episodes has completed",
            dir.display(),
            learner::server::state::RECENT_EVALS
        )
    })?;
    let own_program = best.bytes.is_empty().then_some(best.info.delay_change_pct);
    let timing = recorded_timing(&store)?;
    Ok(Trained {
        identity,
        policy_version: best.info.policy_version,
        learner_steps: best.info.learner_steps,
        policy_bytes: best.bytes,
        own_program,
        timing,
    })
}

/// The kept best policy when `best`, else the last checkpoint's.
pub fn load_policy(dir: &Path, scenario: &Scenario, best: bool) -> Result<Trained> {
    if best {
        load_best(dir, scenario)
    } else {
        load(dir, scenario)
    }
}
