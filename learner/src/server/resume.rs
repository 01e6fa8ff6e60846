//! Starting a learner from its state directory: a new directory records the
//! run, an existing one gives back the checkpointed algorithm, counters,
//! episode history, kept best and replay buffer, so a restarted learner goes
//! on where it stopped.

use std::sync::{Arc, Mutex};
use std::time::Instant;

use anyhow::{bail, Context, Result};
use common::algo::ControlMode;
use common::model::Scenario;
use common::splits::adjustment::PhaseLayout;
use tokio::sync::watch;

use crate::algo::replay::ReplayBuffer;
use crate::algo::{self, Algorithm};
use crate::server::config::LearnerConfig;
use crate::server::episode_log::EpisodeLog;
use crate::server::scheduler::Schedule;
use crate::server::shared::{Published, RunInfo, Shared};
use crate::server::state::State;
use crate::server::store::{RunIdentity, Store};

/// The shared state of a learner on `scenario` and the algorithm the
/// training thread takes, both as the state directory left them. The first
/// policy is published (and its version on disk) before this returns.
pub(super) fn resume(
    cfg: &LearnerConfig,
    scenario: &Scenario,
    state_dir: &std::path::Path,
    shutdown: watch::Sender<bool>,
) -> Result<(Arc<Shared>, Box<dyn Algorithm>)> {
    let layout = PhaseLayout::from_scenario(scenario);
    let mode = cfg.algo.mode();
    let dims = algo::dims(cfg.algo, scenario, &layout);
    match mode {
        ControlMode::Splits if dims.state == 0 || dims.action == 0 => bail!(
            "scenario {} has {} detectors and {} controlled phases; training needs at least one of each",
            scenario.config.name,
            dims.state,
            dims.action
        ),
        ControlMode::Phases if dims.state == 0 => bail!(
            "scenario {}: no controlled junction has a green phase; --algo {} chooses greens",
            scenario.config.name,
            cfg.algo
        ),
        _ => {}
    }
    // The timing the workers decide by, checked before anything starts.
    let timing = match mode {
        ControlMode::Phases => cfg
            .phases
            .timing_for(scenario)
            .map_err(|e| anyhow::anyhow!(e))?,
        ControlMode::Splits if !cfg.phases.is_empty() => bail!(
            "--algo {} re-splits cycles (splits mode): --decision-interval, --min-green, --max-green \
             and --max-red ([phases]) are for the phases mode's algorithms",
            cfg.algo
        ),
        ControlMode::Splits => scenario.config.phase_timing(),
    };
    let files = scenario_files(scenario)?;

    let store = Store::open(state_dir)?;
    store.check_identity(&RunIdentity {
        scenario: scenario.config.name.clone(),
        algo: cfg.algo,
        n_detectors: dims.state,
        n_actions: dims.action,
    })?;
    let mut algo = algo::make(
        cfg.algo,
        scenario,
        &layout,
        &cfg.ddpg,
        &cfg.qlearning,
        &cfg.dqn,
    )?;
    // Read back by `greenwave simulate --controller policy:DIR` and `greenwave export`,
    // which rebuild the algorithm with the widths it was trained with.
    store.save_learner_config(cfg)?;
    let (mut state, episode_log) = restore_state(&store, algo.as_mut())?;
    let mut replay = ReplayBuffer::with_dims(dims, cfg.ddpg.replay_capacity);
    for t in store.load_transitions(cfg.ddpg.replay_capacity)? {
        replay
            .push(&t)
            .map_err(|e| anyhow::anyhow!("{}: stored transition: {e}", store.path().display()))?;
    }
    state.transitions_acknowledged = store.transitions_acknowledged()?;
    let schedule = Schedule {
        episodes: cfg.episodes,
        eval_every: cfg.eval_every,
        eval_seeds: cfg.eval_seeds,
        seed: cfg.seed,
        stale_after_s: cfg.stale_after_s,
        eval_backend: (cfg.eval_backend() != cfg.backend).then(|| cfg.eval_backend().to_string()),
    };
    state.gamma = cfg.gamma_schedule().gamma(state.episodes_completed);
    algo.set_episodes_completed(state.episodes_completed);
    let first = Published {
        version: state.counters.policy_version,
        algo: algo.algo(),
        bytes: algo.policy_bytes()?,
    };
    store.note_policy_version(first.version)?;
    // Workers see this version as soon as they join: on disk before that.
    store.flush()?;
    let (policy_tx, _) = watch::channel(Arc::new(first));

    let shared = Arc::new(Shared {
        run: RunInfo {
            algo: cfg.algo,
            scenario: scenario.config.name.clone(),
            backend: cfg.backend.clone(),
            eval_backend: cfg.eval_backend().to_string(),
            mode,
            timing,
            dims,
            batch_transitions: cfg.batch_transitions,
            noise: serde_json::to_string(&cfg.ddpg.noise)?,
            noise_scale: f64::from(cfg.ddpg.noise.scale),
            max_message_bytes: cfg.max_message_bytes,
            files,
            replay_capacity: cfg.ddpg.replay_capacity,
            observes: algo.observes(),
        },
        schedule,
        store,
        replay: Mutex::new(replay),
        state: Mutex::new(state),
        policy: policy_tx,
        shutdown,
        started: Instant::now(),
        ingest: Mutex::new(()),
        observed: Mutex::new(Vec::new()),
        unauthenticated: Default::default(),
        episode_log: Mutex::new(episode_log),
    });
    Ok((shared, algo))
}

/// The scenario's files (relative path, bytes), which joining workers receive.
fn scenario_files(scenario: &Scenario) -> Result<Vec<(String, Vec<u8>)>> {
    let mut files = Vec::new();
    for rel in scenario.files() {
        let p = scenario.dir.join(&rel);
        let bytes =
            std::fs::read(&p).with_context(|| format!("reading scenario file {}", p.display()))?;
        files.push((rel.to_string_lossy().into_owned(), bytes));
    }
    Ok(files)
}

/// The checkpoint loaded into `algo`, and the state and dashboard log
/// rebuilt from the checkpoint's counters and the episode history.
fn restore_state(store: &Store, algo: &mut dyn Algorithm) -> Result<(State, EpisodeLog)> {
    let mut state = State::default();
    if let Some(ck) = store.load_checkpoint()? {
        algo.load_state(&ck.algo_state)
            .context("loading the checkpoint into the algorithm")?;
        state.counters = ck.counters;
        tracing::info!(
            steps = state.counters.learner_steps,
            version = state.counters.policy_version,
            "resumed from checkpoint"
        );
    }
    // Episodes already recorded are done; the scheduler continues after the highest id.
    let history = store.episodes()?;
    state.episodes_completed = history.len() as u64;
    if let Some(max) = history.iter().map(|r| r.episode_id).max() {
        state.counters.next_episode_id = state.counters.next_episode_id.max(max + 1);
    }
    for r in history.iter().filter(|r| !r.explore) {
        state.record_evaluation(r);
    }
    // The kept best is the one to beat (the replay above only refills the window).
    state.best = store.load_best_policy()?.map(|b| b.info);
    let mut episode_log = EpisodeLog::default();
    for r in &history {
        episode_log.push(r.clone());
    }
    if let Some(last) = history.last() {
        state.last_stats.actor_grad_norm = last.actor_grad_norm;
        state.last_stats.critic_loss = last.critic_loss;
    }
    // A restarted learner never reuses a policy version number.
    state.counters.policy_version = state
        .counters
        .policy_version
        .max(store.policy_version_high()?)
        + 1;
    Ok((state, episode_log))
}
