//! Handing out episodes: which episode a worker runs next (explore or
//! evaluation, with which seed), the worker table, and taking episodes back
//! from workers that rejoin or go silent, so every episode is reported once.

use std::time::Instant;

use crate::server::state::State;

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
    /// The backend evaluation episodes run on, where it is not the explore
    /// episodes': they go only to workers on it, explore episodes only to
    /// the others. `None`: any worker runs either kind.
    pub eval_backend: Option<String>,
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
    /// The backend it runs.
    pub backend: String,
}

/// An episode handed out, and to whom.
pub(super) struct InFlight {
    worker: u64,
    assignment: Assignment,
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

    /// Registers a worker that runs `backend`; a worker that rejoins with
    /// its previous id keeps it.
    pub fn join(&mut self, name: String, previous: u64, backend: &str) -> u64 {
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
                backend: backend.to_string(),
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
        // Which episodes this worker may run: any, or with evaluations on
        // their own backend only evaluations (a worker on it) or only
        // explore episodes (the others).
        let wants_explore = match (self.workers.get(&worker), &schedule.eval_backend) {
            (Some(w), Some(eval)) => Some(w.backend != *eval),
            _ => None,
        };
        let fits = |a: &Assignment| wants_explore.is_none_or(|x| a.explore == x);
        let a = loop {
            if let Some(k) = self.requeue.iter().position(fits) {
                break self.requeue.remove(k).expect("found above");
            }
            if schedule.episodes == 0 || self.counters.next_episode_id < schedule.episodes {
                let e = self.counters.next_episode_id;
                self.counters.next_episode_id += 1;
                let evaluate =
                    schedule.eval_every > 0 && (e + 1).is_multiple_of(schedule.eval_every);
                let seed = if evaluate {
                    EVAL_SEED_BASE
                        + ((e + 1) / schedule.eval_every - 1) % schedule.eval_seeds.max(1)
                } else {
                    schedule.seed.wrapping_add(e)
                };
                let a = Assignment {
                    episode_id: e,
                    seed,
                    explore: !evaluate,
                };
                if fits(&a) {
                    break a;
                }
                // For a worker of the other kind.
                self.requeue.push_back(a);
                continue;
            }
            if self.finished(schedule) || (self.in_flight.is_empty() && self.requeue.is_empty()) {
                return Ok(None);
            }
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
}

#[cfg(test)]
mod tests {
    use super::*;

    fn schedule(eval_backend: Option<&str>) -> Schedule {
        Schedule {
            episodes: 20,
            eval_every: 5,
            eval_seeds: 3,
            seed: 1,
            stale_after_s: 60.0,
            eval_backend: eval_backend.map(str::to_string),
        }
    }

    /// Runs the schedule to its end with the given workers, each completing
    /// what it gets at once; returns (worker, assignment) in order.
    fn run(s: &Schedule, workers: &[&str]) -> Vec<(u64, Assignment)> {
        let mut st = State::default();
        let ids: Vec<u64> = workers
            .iter()
            .map(|backend| st.join(format!("w-{backend}"), 0, backend))
            .collect();
        let mut out = Vec::new();
        let mut done = vec![false; ids.len()];
        while !done.iter().all(|d| *d) {
            for (k, &id) in ids.iter().enumerate() {
                if done[k] {
                    continue;
                }
                match st.next_episode(id, s) {
                    Ok(Some(a)) => {
                        st.complete(id, a.episode_id).unwrap();
                        st.episodes_completed += 1;
                        out.push((id, a));
                    }
                    Ok(None) => done[k] = true,
                    Err(_) => {}
                }
            }
        }
        out
    }

    #[test]
    fn evaluations_go_to_the_evaluating_worker_when_split() {
        let s = schedule(Some("sumo"));
        let got = run(&s, &["micro", "micro", "sumo"]);
        let eval_worker = 3;
        let mut ids: Vec<u64> = got.iter().map(|(_, a)| a.episode_id).collect();
        ids.sort_unstable();
        assert_eq!(ids, (0..20).collect::<Vec<_>>(), "every episode once");
        for (w, a) in &got {
            assert_eq!(*w == eval_worker, !a.explore, "{w}: {a:?}");
        }
        assert_eq!(got.iter().filter(|(_, a)| !a.explore).count(), 4);
        // Without the split any worker runs either kind.
        let plain = run(&schedule(None), &["micro", "micro"]);
        assert_eq!(plain.len(), 20);
        assert!(
            plain.iter().any(|(w, a)| *w == 1 && !a.explore)
                || plain.iter().any(|(w, a)| *w == 2 && !a.explore)
        );
    }
}
