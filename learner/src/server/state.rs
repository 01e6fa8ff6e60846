//! The learner's mutable state, behind one lock in `Shared`: the counters,
//! the worker table, the tallies the status reports, the window of recent
//! evaluations and the best one so far. Handing out episodes
//! (`scheduler.rs`) works on it too.

use std::collections::{BTreeMap, VecDeque};

use crate::algo::StepStats;
use crate::server::scheduler::{Assignment, InFlight, WorkerInfo};
use crate::server::store::{BestInfo, Counters, EpisodeRecord};

/// How many recent evaluation episodes the status averages over.
pub const RECENT_EVALS: usize = 10;

#[derive(Default)]
pub struct State {
    pub counters: Counters,
    pub workers: BTreeMap<u64, WorkerInfo>,
    /// Episodes handed out and not yet reported, by episode id.
    pub(super) in_flight: BTreeMap<u64, InFlight>,
    /// Episodes taken back (their worker rejoined, asked for another, or
    /// went silent), handed out again before new ones.
    pub(super) requeue: VecDeque<Assignment>,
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::server::scheduler::EVAL_SEED_BASE;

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
