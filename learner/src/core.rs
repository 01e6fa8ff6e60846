//! The learner's shared state: the scheduler that hands out episodes, the
//! worker table, the counters, the recent evaluation results and the
//! published policy. The gRPC service and the training thread both work on
//! one `Shared`.

use std::collections::{BTreeMap, VecDeque};
use std::sync::{Arc, Mutex};
use std::time::Instant;

use tokio::sync::watch;

use crate::algo::StepStats;
use crate::replay::ReplayBuffer;
use crate::store::{BestInfo, Counters, EpisodeRecord, Store};

/// How many recent evaluation episodes the status averages over.
pub const RECENT_EVALS: usize = 10;

/// Seeds of evaluation episodes: fixed, so evaluations are comparable over training.
pub const EVAL_SEED_BASE: u64 = 1_000_000;

/// Run settings the scheduler needs.
#[derive(Debug, Clone)]
pub struct Schedule {
    /// Episodes to complete; 0 = run until stopped.
    pub episodes: u64,
    /// Every `eval_every`-th episode is an evaluation (no noise, fixed seeds); 0 = never.
    pub eval_every: u64,
    /// Distinct evaluation seeds, cycled.
    pub eval_seeds: u64,
    /// Seed of explore episode e is `seed + e`.
    pub seed: u64,
    /// A worker silent for this long loses its in-flight episode to another.
    pub stale_after_s: f64,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Assignment {
    pub episode_id: u64,
    pub seed: u64,
    pub explore: bool,
}

#[derive(Debug, Clone)]
pub struct WorkerInfo {
    pub name: String,
    pub episodes: u64,
    pub transitions: u64,
    pub last_seen: Instant,
    /// Newest policy version this worker has reported using.
    pub policy_version: u64,
    /// Highest transition batch sequence number stored, so resent batches are stored once.
    pub last_batch_seq: Option<u64>,
}

struct InFlight {
    worker: u64,
    assignment: Assignment,
}

/// A policy as published to workers.
#[derive(Debug)]
pub struct Published {
    pub version: u64,
    pub algo: String,
    pub bytes: Vec<u8>,
}

#[derive(Default)]
pub struct State {
    pub counters: Counters,
    pub workers: BTreeMap<u64, WorkerInfo>,
    in_flight: BTreeMap<u64, InFlight>,
    requeue: VecDeque<Assignment>,
    pub episodes_completed: u64,
    pub evaluations_completed: u64,
    pub transitions_acknowledged: u64,
    pub transitions_rejected: u64,
    pub requests_rejected: u64,
    /// (avg_reward, delay_change_pct) of the most recent evaluation episodes.
    pub recent_evals: VecDeque<(f64, f64)>,
    pub last_stats: StepStats,
    pub gamma: f64,
    /// The best evaluation window so far and the policy version kept for it.
    pub best: Option<BestInfo>,
}

impl State {
    pub fn finished(&self, schedule: &Schedule) -> bool {
        schedule.episodes > 0 && self.episodes_completed >= schedule.episodes
    }

    pub fn touch(&mut self, worker: u64) -> Result<&mut WorkerInfo, tonic::Status> {
        match self.workers.get_mut(&worker) {
            Some(w) => {
                w.last_seen = Instant::now();
                Ok(w)
            }
            None => {
                self.requests_rejected += 1;
                Err(tonic::Status::not_found(format!(
                    "unknown worker id {worker}: call Join first (the learner may have restarted)"
                )))
            }
        }
    }

    /// Registers a worker; a worker that rejoins with its previous id keeps it.
    pub fn join(&mut self, name: String, previous: u64) -> u64 {
        let id = if previous > 0 && previous <= self.counters.next_worker_id {
            previous
        } else {
            self.counters.next_worker_id += 1;
            self.counters.next_worker_id
        };
        // Whatever it was running before is abandoned.
        self.release_worker(id);
        let old = self.workers.remove(&id);
        self.workers.insert(
            id,
            WorkerInfo {
                name,
                episodes: old.as_ref().map_or(0, |w| w.episodes),
                transitions: old.as_ref().map_or(0, |w| w.transitions),
                last_seen: Instant::now(),
                policy_version: old.as_ref().map_or(0, |w| w.policy_version),
                last_batch_seq: None,
            },
        );
        id
    }

    fn release_worker(&mut self, worker: u64) {
        let abandoned: Vec<u64> = self
            .in_flight
            .iter()
            .filter(|(_, f)| f.worker == worker)
            .map(|(e, _)| *e)
            .collect();
        for e in abandoned {
            let f = self.in_flight.remove(&e).expect("listed above");
            self.requeue.push_back(f.assignment);
        }
    }

    /// The next episode for `worker`: `Ok(Some)` to run, `Ok(None)` to stop,
    /// `Err(ms)` to ask again later.
    pub fn next_episode(
        &mut self,
        worker: u64,
        schedule: &Schedule,
    ) -> Result<Option<Assignment>, u32> {
        self.release_worker(worker);
        let now = Instant::now();
        let stale: Vec<u64> = self
            .workers
            .iter()
            .filter(|(_, w)| now.duration_since(w.last_seen).as_secs_f64() > schedule.stale_after_s)
            .map(|(id, _)| *id)
            .collect();
        for w in stale {
            self.release_worker(w);
        }
        let a = if let Some(a) = self.requeue.pop_front() {
            a
        } else if schedule.episodes == 0 || self.counters.next_episode_id < schedule.episodes {
            let e = self.counters.next_episode_id;
            self.counters.next_episode_id += 1;
            let evaluate = schedule.eval_every > 0 && (e + 1).is_multiple_of(schedule.eval_every);
            let seed = if evaluate {
                EVAL_SEED_BASE + ((e + 1) / schedule.eval_every - 1) % schedule.eval_seeds.max(1)
            } else {
                schedule.seed.wrapping_add(e)
            };
            Assignment {
                episode_id: e,
                seed,
                explore: !evaluate,
            }
        } else if self.finished(schedule) || self.in_flight.is_empty() {
            return Ok(None);
        } else {
            return Err(500);
        };
        self.in_flight.insert(
            a.episode_id,
            InFlight {
                worker,
                assignment: a,
            },
        );
        Ok(Some(a))
    }

    /// Accepts an episode's report if `worker` holds that episode.
    pub fn complete(&mut self, worker: u64, episode: u64) -> Result<Assignment, tonic::Status> {
        match self.in_flight.get(&episode) {
            Some(f) if f.worker == worker => {
                let a = self.in_flight.remove(&episode).expect("present").assignment;
                Ok(a)
            }
            _ => {
                self.requests_rejected += 1;
                Err(tonic::Status::failed_precondition(format!(
                    "episode {episode} is not assigned to worker {worker} (reassigned or unknown)"
                )))
            }
        }
    }

    /// Adds an evaluation episode to the recent window. Returns the window's
    /// (avg_reward, delay_change_pct) means when the window is full and its
    /// mean delay change is the lowest so far (below `self.best`): the
    /// moment to keep the published policy as the run's best.
    pub fn record_evaluation(&mut self, r: &EpisodeRecord) -> Option<(f64, f64)> {
        self.evaluations_completed += 1;
        self.recent_evals
            .push_back((r.avg_reward, r.delay_change_pct));
        while self.recent_evals.len() > RECENT_EVALS {
            self.recent_evals.pop_front();
        }
        if self.recent_evals.len() < RECENT_EVALS {
            return None;
        }
        let (reward, delay) = self.recent_means();
        let better = self
            .best
            .as_ref()
            .is_none_or(|b| delay < b.delay_change_pct);
        better.then_some((reward, delay))
    }

    pub fn recent_means(&self) -> (f64, f64) {
        let n = self.recent_evals.len().max(1) as f64;
        let r = self.recent_evals.iter().map(|e| e.0).sum::<f64>() / n;
        let d = self.recent_evals.iter().map(|e| e.1).sum::<f64>() / n;
        (r, d)
    }
}

/// Fixed facts of the run.
#[derive(Debug, Clone)]
pub struct RunInfo {
    pub algo: String,
    pub scenario: String,
    pub backend: String,
    pub n_detectors: usize,
    pub n_actions: usize,
    pub batch_transitions: u32,
    pub noise: String,
    pub noise_scale: f64,
    pub max_message_bytes: usize,
    /// Scenario files (relative path, bytes), shipped to joining workers.
    pub files: Vec<(String, Vec<u8>)>,
    pub replay_capacity: usize,
    /// The algorithm learns from every ingested transition once
    /// (`Algorithm::observe`): ingest queues them in `Shared::observed`.
    pub observes: bool,
}

pub struct Shared {
    pub run: RunInfo,
    pub schedule: Schedule,
    pub store: Store,
    pub replay: Mutex<ReplayBuffer>,
    pub state: Mutex<State>,
    pub policy: watch::Sender<Arc<Published>>,
    /// One shutdown signal for the server, the training thread and every stream.
    pub shutdown: watch::Sender<bool>,
    pub started: Instant,
    /// Serialises sled writes of transitions so sequence numbers stay contiguous.
    pub ingest: Mutex<()>,
    /// Transitions ingested but not yet observed by the algorithm (only
    /// when `RunInfo::observes`), with their baseline scores.
    pub observed: Mutex<Vec<crate::algo::Observation>>,
    /// Calls refused for a missing or wrong token.
    pub unauthenticated: std::sync::atomic::AtomicU64,
    /// Recent episode records, for the dashboard's curves without a store scan per poll.
    pub episode_log: Mutex<EpisodeLog>,
}

/// How many episode records the learner keeps in memory for the dashboard.
pub const EPISODE_LOG_CAPACITY: usize = 20_000;

/// The most recent episode records in completion order, bounded, with
/// absolute positions so that a poller can ask only for what is new.
#[derive(Debug, Default)]
pub struct EpisodeLog {
    /// Records dropped from the front: the position of `records[0]`.
    dropped: u64,
    records: VecDeque<EpisodeRecord>,
}

impl EpisodeLog {
    pub fn push(&mut self, r: EpisodeRecord) {
        self.records.push_back(r);
        while self.records.len() > EPISODE_LOG_CAPACITY {
            self.records.pop_front();
            self.dropped += 1;
        }
    }

    /// Records ever pushed (dropped ones included).
    pub fn total(&self) -> u64 {
        self.dropped + self.records.len() as u64
    }

    /// The records at positions ≥ `from` still held, and the position of the first returned.
    pub fn since(&self, from: u64) -> (u64, Vec<EpisodeRecord>) {
        let first = from.max(self.dropped);
        let skip = (first - self.dropped) as usize;
        (first, self.records.iter().skip(skip).cloned().collect())
    }
}

impl Shared {
    pub fn lock(&self) -> std::sync::MutexGuard<'_, State> {
        self.state.lock().unwrap_or_else(|e| e.into_inner())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eval(delay_change_pct: f64) -> EpisodeRecord {
        EpisodeRecord {
            episode_id: 0,
            algo: "ddpg".into(),
            seed: EVAL_SEED_BASE,
            explore: false,
            worker_id: 1,
            policy_version: 1,
            avg_reward: -delay_change_pct / 1000.0,
            gamma: 0.0,
            actor_grad_norm: 0.0,
            critic_loss: 0.0,
            learner_steps: 0,
            agent: Default::default(),
            baseline: Default::default(),
            delay_change_pct,
            wall_seconds: 0.0,
            completed_at_s: 0.0,
        }
    }

    fn best(delay_change_pct: f64) -> BestInfo {
        BestInfo {
            policy_version: 1,
            at_episode: 0,
            learner_steps: 0,
            delay_change_pct,
            avg_reward: 0.0,
        }
    }

    #[test]
    fn a_best_window_needs_a_full_window_that_beats_the_best() {
        let mut st = State::default();
        // Nine evaluations: no full window yet, however good.
        for _ in 0..RECENT_EVALS - 1 {
            assert_eq!(st.record_evaluation(&eval(-30.0)), None);
        }
        // The tenth fills it: mean (9 × −30 − 20) / 10 = −29.
        let (reward, delay) = st
            .record_evaluation(&eval(-20.0))
            .expect("first full window");
        assert!((delay + 29.0).abs() < 1e-9, "{delay}");
        assert!((reward - 0.029).abs() < 1e-12, "{reward}");
        st.best = Some(best(delay));
        // −30 leaves, −40 arrives: mean −30, better.
        let (_, delay) = st.record_evaluation(&eval(-40.0)).expect("better window");
        assert!((delay + 30.0).abs() < 1e-9, "{delay}");
        st.best = Some(best(delay));
        // −30 leaves, −30 arrives: mean −30 again, not strictly better.
        assert_eq!(st.record_evaluation(&eval(-30.0)), None);
        // Worse evaluations never replace the best.
        for _ in 0..2 * RECENT_EVALS {
            assert_eq!(st.record_evaluation(&eval(-5.0)), None);
        }
        assert_eq!(st.evaluations_completed, 3 * RECENT_EVALS as u64 + 2);
    }
}
