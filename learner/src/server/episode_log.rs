//! The recent episode records the dashboard draws, kept in memory so a poll
//! does not scan the store.

use std::collections::VecDeque;

use crate::server::store::EpisodeRecord;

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
