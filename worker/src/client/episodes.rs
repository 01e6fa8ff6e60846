//! Running one assigned episode on a blocking thread, for each control
//! mode, and batching its transitions into the outbox.

use std::sync::Arc;

use anyhow::Result;
use common::model::Scenario;
use common::phases::program::{PhaseTiming, TimingOverride};
use common::splits::actor::NoiseConfig;
use proto::{RunConfig, Transition, TransitionBatch};
use tokio::sync::watch;

use super::{Outbox, Session};
use crate::backend::{self, BackendKind};
use crate::phases::episode::{PhaseEpisode, PhaseStep};
use crate::phases::policy::QController;
use crate::splits::episode::{run_paired, EpisodeOutcome, Step};
use crate::splits::policy::{LoadedPolicy, PolicyController};

/// Transitions of one episode on their way to the outbox: batches of
/// `batch_n`, each with the one policy version that produced it, and the
/// last one flushed at the episode's end.
struct Batcher {
    outbox: Arc<Outbox>,
    worker_id: u64,
    episode_id: u64,
    batch_n: usize,
    pending: Vec<Transition>,
    pending_version: u64,
    /// Sequence number of the last batch handed to the outbox.
    last_seq: u64,
    /// The newest policy version seen.
    newest: u64,
}

impl Batcher {
    fn new(session: &Session, outbox: Arc<Outbox>, episode_id: u64) -> Batcher {
        let batch_n = session.config.batch_transitions.max(1) as usize;
        Batcher {
            outbox,
            worker_id: session.worker_id,
            episode_id,
            batch_n,
            pending: Vec::with_capacity(batch_n),
            pending_version: 0,
            last_seq: 0,
            newest: 0,
        }
    }

    fn flush(&mut self) {
        if !self.pending.is_empty() {
            self.last_seq = self.outbox.push_blocking(TransitionBatch {
                worker_id: self.worker_id,
                episode_id: self.episode_id,
                policy_version: self.pending_version,
                batch_seq: 0,
                transitions: std::mem::take(&mut self.pending),
            });
        }
    }

    /// Adds one step's transitions, produced by policy `version`.
    fn push(
        &mut self,
        version: u64,
        transitions: impl IntoIterator<Item = Transition>,
        done: bool,
    ) {
        if version != self.pending_version {
            self.flush();
            self.pending_version = version;
        }
        self.newest = self.newest.max(version);
        self.pending.extend(transitions);
        if self.pending.len() >= self.batch_n || done {
            self.flush();
        }
    }

    /// Flushes the rest; (last batch's sequence number, newest version).
    fn finish(mut self) -> (u64, u64) {
        self.flush();
        (self.last_seq, self.newest)
    }
}

/// One `splits` episode on a blocking thread: the paper's paired episode
/// with the newest policy, one transition per episode step.
pub(super) async fn run_splits_episode(
    session: &Session,
    outbox: Arc<Outbox>,
    policy_rx: watch::Receiver<Option<Arc<LoadedPolicy>>>,
    noise: NoiseConfig,
    (seed, explore, episode_id): (u64, bool, u64),
) -> Result<(EpisodeOutcome, u64, u64)> {
    let scenario = session.scenario.clone();
    let layout = session.layout.clone();
    let backend_name = session.config.backend.clone();
    let mut batcher = Batcher::new(session, outbox, episode_id);
    let mut controller = PolicyController::new(layout.clone(), policy_rx, noise);
    tokio::task::spawn_blocking(move || -> Result<_> {
        let kind: BackendKind = backend_name.parse()?;
        let mut agent = backend::open(kind, &scenario, seed)?;
        let mut baseline = backend::open(kind, &scenario, seed)?;
        let outcome = run_paired(
            &scenario,
            &layout,
            agent.as_mut(),
            baseline.as_mut(),
            &mut controller,
            seed,
            explore,
            &mut |s: Step| {
                let t = Transition {
                    state: s.state,
                    action: s.action,
                    reward: s.reward,
                    next_state: s.next_state,
                    done: s.done,
                    step: s.index,
                    baseline_state: s.baseline_state,
                    baseline_next_state: s.baseline_next_state,
                };
                batcher.push(s.policy_version, [t], s.done);
            },
        )?;
        let (last_seq, newest) = batcher.finish();
        Ok((outcome, last_seq, newest))
    })
    .await?
}

/// The timing the learner set ([`RunConfig`]'s, each 0 there: the
/// scenario's own).
fn run_timing(config: &RunConfig, scenario: &Scenario) -> PhaseTiming {
    let set = |v: f64| (v > 0.0).then_some(v);
    TimingOverride {
        decision_interval: set(config.decision_interval),
        min_green: set(config.min_green),
        max_green: set(config.max_green),
        max_red: match config.max_red {
            v if v > 0.0 => Some(v),
            v if v < 0.0 => Some(0.0),
            _ => None,
        },
    }
    .apply(scenario.config.phase_timing())
}

/// One `phases` episode of a learning run on a blocking thread: the
/// junctions choose greens with the newest policy ([`QController`]), and
/// every junction's decision is one transition (its green rows, the green
/// shown next, its reward, its rows at the interval's end).
pub(super) async fn run_phases_episode(
    session: &Session,
    outbox: Arc<Outbox>,
    policy_rx: watch::Receiver<Option<Arc<LoadedPolicy>>>,
    (seed, explore, episode_id): (u64, bool, u64),
) -> Result<(EpisodeOutcome, u64, u64)> {
    let scenario = session.scenario.clone();
    let backend_name = session.config.backend.clone();
    let timing = run_timing(&session.config, &scenario);
    let mut batcher = Batcher::new(session, outbox, episode_id);
    tokio::task::spawn_blocking(move || -> Result<_> {
        let kind: BackendKind = backend_name.parse()?;
        let episode = PhaseEpisode::new(&scenario, timing)?;
        let mut agent = backend::open(kind, &scenario, seed)?;
        let mut baseline = backend::open(kind, &scenario, seed)?;
        let mut controller = QController::new(policy_rx, explore);
        let version = controller.version();
        let outcome = episode.run(
            agent.as_mut(),
            baseline.as_mut(),
            &mut controller,
            seed,
            &mut |s: PhaseStep| {
                let v = version.load(std::sync::atomic::Ordering::Relaxed);
                let ts = s.features.into_iter().zip(s.next_features).enumerate().map(
                    |(k, (features, next))| Transition {
                        state: features,
                        action: vec![s.greens[k] as f32],
                        reward: vec![s.rewards[k]],
                        next_state: next,
                        done: s.done,
                        step: s.index,
                        baseline_state: Vec::new(),
                        baseline_next_state: Vec::new(),
                    },
                );
                batcher.push(v, ts, s.done);
            },
        )?;
        let (last_seq, newest) = batcher.finish();
        let outcome = EpisodeOutcome {
            agent: outcome.agent,
            baseline: outcome.baseline,
            avg_reward: outcome.avg_reward,
            steps: outcome.decisions,
        };
        Ok((outcome, last_seq, newest))
    })
    .await?
}
