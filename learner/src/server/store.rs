//! The learner's state directory, kept in sled: checkpoints, the replay
//! buffer and the per-episode metric history.
//!
//! What must survive a crash is flushed before it is acknowledged: a batch of
//! transitions is written (with the acknowledged count, in one atomic sled
//! batch) and flushed before its `PushAck` goes out; an episode record is
//! flushed before its `ReportAck`. A checkpoint is one value under one key,
//! so a kill in the middle of writing one leaves the previous one in place.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use serde::{Deserialize, Serialize};

use crate::algo::replay::Transition;
use crate::algo::Algo;

/// Counters that only ever grow, persisted with every checkpoint.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Counters {
    pub learner_steps: u64,
    pub policy_version: u64,
    pub next_episode_id: u64,
    pub next_worker_id: u64,
}

/// What the learner checkpoints: counters plus the algorithm's own state
/// (networks, optimiser moments, noise and sampling state).
#[derive(Debug, Clone)]
pub struct Checkpoint {
    pub counters: Counters,
    pub algo_state: Vec<u8>,
}

/// Measures of one simulation over one episode.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct SimRecord {
    pub mean_travel_time_s: f64,
    pub mean_delay_s: f64,
    pub vehicles_inserted: u64,
    pub vehicles_arrived: u64,
    pub vehicles_unfinished: u64,
    pub vehicles_waiting: u64,
}

/// One episode's record in the metric history.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EpisodeRecord {
    pub episode_id: u64,
    pub algo: String,
    pub seed: u64,
    pub explore: bool,
    pub worker_id: u64,
    pub policy_version: u64,
    /// The paper's measure: mean reward over detectors and episode steps.
    pub avg_reward: f64,
    /// Discount factor in force when the episode completed.
    pub gamma: f64,
    /// The actor's gradient norm at the last update before the episode completed.
    pub actor_grad_norm: f64,
    pub critic_loss: f64,
    pub learner_steps: u64,
    pub agent: SimRecord,
    pub baseline: SimRecord,
    /// (agent − baseline) / baseline mean delay, in percent.
    pub delay_change_pct: f64,
    pub wall_seconds: f64,
    /// Seconds since the learner's run started (across restarts: since this process started).
    pub completed_at_s: f64,
}

/// The run's best stretch of evaluations so far: the lowest mean delay
/// change over `state::RECENT_EVALS` consecutive evaluation episodes, and the
/// policy that was published when that stretch ended. Kept beside the last
/// checkpoint so that a late slip in training does not cost the best policy.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BestInfo {
    pub policy_version: u64,
    /// Episodes completed when the stretch ended.
    pub at_episode: u64,
    /// Learner updates behind the kept policy.
    pub learner_steps: u64,
    pub delay_change_pct: f64,
    pub avg_reward: f64,
}

#[derive(Debug, Clone)]
pub struct BestPolicy {
    pub info: BestInfo,
    /// The policy as workers receive it.
    pub bytes: Vec<u8>,
}

/// Identity of a run, written once: a state directory belongs to one scenario and algorithm.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunIdentity {
    pub scenario: String,
    pub algo: Algo,
    pub n_detectors: usize,
    pub n_actions: usize,
}

pub struct Store {
    path: PathBuf,
    db: sled::Db,
    meta: sled::Tree,
    replay: sled::Tree,
    episodes: sled::Tree,
}

const KEY_CHECKPOINT: &[u8] = b"checkpoint";
const KEY_IDENTITY: &[u8] = b"identity";
const KEY_ACKED: &[u8] = b"transitions_acknowledged";
const KEY_POLICY_HIGH: &[u8] = b"policy_version_high";
const KEY_LEARNER_CONFIG: &[u8] = b"learner_config";
const KEY_BEST_POLICY: &[u8] = b"best_policy";

impl Store {
    pub fn open(dir: &Path) -> Result<Store> {
        std::fs::create_dir_all(dir)
            .with_context(|| format!("creating state directory {}", dir.display()))?;
        let path = dir.join("greenwave.sled");
        let db = sled::Config::new()
            .path(&path)
            .open()
            .with_context(|| format!("opening the learner store {}", path.display()))?;
        Ok(Store {
            meta: db.open_tree("meta")?,
            replay: db.open_tree("replay")?,
            episodes: db.open_tree("episodes")?,
            db,
            path,
        })
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The run this directory belongs to, once a learner has recorded it.
    pub fn identity(&self) -> Result<Option<RunIdentity>> {
        match self.meta.get(KEY_IDENTITY)? {
            Some(bytes) => Ok(Some(
                serde_json::from_slice(&bytes).context("reading the run identity")?,
            )),
            None => Ok(None),
        }
    }

    /// Records the learner's configuration (as JSON), so that tools can
    /// rebuild the algorithm with the settings it was trained with.
    pub fn save_learner_config<T: Serialize>(&self, cfg: &T) -> Result<()> {
        self.meta
            .insert(KEY_LEARNER_CONFIG, serde_json::to_vec(cfg)?)?;
        self.db.flush()?;
        Ok(())
    }

    /// The configuration `save_learner_config` recorded, if any.
    pub fn learner_config<T: serde::de::DeserializeOwned>(&self) -> Result<Option<T>> {
        match self.meta.get(KEY_LEARNER_CONFIG)? {
            Some(bytes) => Ok(Some(serde_json::from_slice(&bytes).with_context(|| {
                format!(
                    "{}: reading the recorded learner configuration",
                    self.path.display()
                )
            })?)),
            None => Ok(None),
        }
    }

    /// Checks that this directory holds the same run, or records it when new.
    pub fn check_identity(&self, id: &RunIdentity) -> Result<()> {
        match self.meta.get(KEY_IDENTITY)? {
            Some(bytes) => {
                let have: RunIdentity =
                    serde_json::from_slice(&bytes).context("reading the run identity")?;
                if &have != id {
                    anyhow::bail!(
                        "state directory {} belongs to another run ({} with {} on {} detectors/{} actions), \
                         expected {} with {} on {} detectors/{} actions; use a new --state-dir",
                        self.path.display(),
                        have.scenario,
                        have.algo,
                        have.n_detectors,
                        have.n_actions,
                        id.scenario,
                        id.algo,
                        id.n_detectors,
                        id.n_actions
                    );
                }
            }
            None => {
                self.meta.insert(KEY_IDENTITY, serde_json::to_vec(id)?)?;
                self.db.flush()?;
            }
        }
        Ok(())
    }

    /// Writes a checkpoint atomically (one key) and flushes it.
    pub fn save_checkpoint(&self, c: &Checkpoint) -> Result<()> {
        let value = framed(&serde_json::to_vec(&c.counters)?, &c.algo_state);
        self.meta.insert(KEY_CHECKPOINT, value)?;
        self.db.flush()?;
        Ok(())
    }

    pub fn load_checkpoint(&self) -> Result<Option<Checkpoint>> {
        let Some(value) = self.meta.get(KEY_CHECKPOINT)? else {
            return Ok(None);
        };
        let (header, body) = self.unframed(&value, "the checkpoint")?;
        let counters: Counters =
            serde_json::from_slice(header).context("reading the checkpoint's counters")?;
        Ok(Some(Checkpoint {
            counters,
            algo_state: body.to_vec(),
        }))
    }

    /// Replaces the best policy (one key, so a kill leaves the previous one);
    /// on disk after the next `flush`.
    pub fn save_best_policy(&self, b: &BestPolicy) -> Result<()> {
        let value = framed(&serde_json::to_vec(&b.info)?, &b.bytes);
        self.meta.insert(KEY_BEST_POLICY, value)?;
        Ok(())
    }

    pub fn load_best_policy(&self) -> Result<Option<BestPolicy>> {
        let Some(value) = self.meta.get(KEY_BEST_POLICY)? else {
            return Ok(None);
        };
        let (header, body) = self.unframed(&value, "the best policy")?;
        let info: BestInfo =
            serde_json::from_slice(header).context("reading the best policy's record")?;
        Ok(Some(BestPolicy {
            info,
            bytes: body.to_vec(),
        }))
    }

    /// Splits a value written by `framed` into its JSON header and its body.
    fn unframed<'a>(&self, value: &'a [u8], what: &str) -> Result<(&'a [u8], &'a [u8])> {
        let bad = || {
            anyhow::anyhow!(
                "{}: {what} is damaged (truncated header)",
                self.path.display()
            )
        };
        let n = u64::from_le_bytes(value.get(..8).ok_or_else(bad)?.try_into().expect("8 bytes"))
            as usize;
        let header = value.get(8..8usize.saturating_add(n)).ok_or_else(bad)?;
        Ok((header, &value[8 + n..]))
    }

    /// Records the highest policy version ever reserved (the learner reserves
    /// blocks before publishing from them), so that a learner restarted from
    /// an older checkpoint never reuses a version number.
    pub fn note_policy_version(&self, v: u64) -> Result<()> {
        self.meta.insert(KEY_POLICY_HIGH, &v.to_be_bytes())?;
        Ok(())
    }

    pub fn policy_version_high(&self) -> Result<u64> {
        Ok(self
            .meta
            .get(KEY_POLICY_HIGH)?
            .map(|v| be_u64(&v))
            .unwrap_or(0))
    }

    /// Total transitions ever acknowledged.
    pub fn transitions_acknowledged(&self) -> Result<u64> {
        Ok(self.replay.get(KEY_ACKED)?.map(|v| be_u64(&v)).unwrap_or(0))
    }

    /// Stores transitions under sequence numbers following the acknowledged
    /// count, evicts the oldest beyond `capacity`, and flushes. Returns the
    /// new acknowledged total.
    pub fn append_transitions(&self, ts: &[Transition], capacity: usize) -> Result<u64> {
        let total = self.append_transitions_unflushed(ts, capacity)?;
        self.db.flush()?;
        Ok(total)
    }

    /// As `append_transitions`, without the flush: callers that ingest
    /// concurrently write under one lock and flush outside it, so that one
    /// fsync covers every batch written before it (group commit).
    pub fn append_transitions_unflushed(&self, ts: &[Transition], capacity: usize) -> Result<u64> {
        let first = self.transitions_acknowledged()?;
        let total = first + ts.len() as u64;
        // One sled value per batch: [count u32][len u32, transition bytes]...,
        // under the sequence number of its first transition.
        let mut value =
            Vec::with_capacity(4 + ts.iter().map(|t| 4 + t.to_bytes().len()).sum::<usize>());
        value.extend_from_slice(&(ts.len() as u32).to_le_bytes());
        for t in ts {
            let b = t.to_bytes();
            value.extend_from_slice(&(b.len() as u32).to_le_bytes());
            value.extend_from_slice(&b);
        }
        let mut batch = sled::Batch::default();
        if !ts.is_empty() {
            batch.insert(&seq_key(first), value);
        }
        // Evict the batches that fall wholly out of the window
        // [total - capacity, total); a batch that straddles its start stays
        // and `load_transitions` skips its old part.
        let keep_from = total.saturating_sub(capacity as u64);
        for kv in self.replay.range(seq_key(0)..seq_key(keep_from)) {
            let (k, v) = kv?;
            let start = key_seq(&k).unwrap_or(u64::MAX);
            if start.saturating_add(u64::from(batch_count(&v))) <= keep_from {
                batch.remove(k);
            }
        }
        batch.insert(KEY_ACKED, &total.to_be_bytes());
        self.replay.apply_batch(batch)?;
        Ok(total)
    }

    /// The stored transitions, oldest first (at most the buffer's capacity).
    pub fn load_transitions(&self, capacity: usize) -> Result<Vec<Transition>> {
        let keep_from = self
            .transitions_acknowledged()?
            .saturating_sub(capacity as u64);
        let damaged = |what: &str| {
            anyhow::anyhow!("{}: stored transition batch: {what}", self.path.display())
        };
        let mut out = Vec::new();
        for kv in self.replay.range(seq_key(0)..seq_key(u64::MAX)) {
            let (k, v) = kv?;
            let Some(start) = key_seq(&k) else { continue };
            let n = batch_count(&v) as usize;
            let mut at = 4;
            for i in 0..n {
                let len = v
                    .get(at..at + 4)
                    .ok_or_else(|| damaged("truncated length"))?;
                let len = u32::from_le_bytes(len.try_into().expect("4 bytes")) as usize;
                let bytes = v
                    .get(at + 4..at + 4 + len)
                    .ok_or_else(|| damaged("truncated transition"))?;
                at += 4 + len;
                if start + i as u64 >= keep_from {
                    out.push(Transition::from_bytes(bytes).map_err(|e| damaged(&e.to_string()))?);
                }
            }
        }
        Ok(out)
    }

    pub fn append_episode(&self, r: &EpisodeRecord) -> Result<()> {
        self.episodes
            .insert(r.episode_id.to_be_bytes(), serde_json::to_vec(r)?)?;
        self.db.flush()?;
        Ok(())
    }

    pub fn episodes(&self) -> Result<Vec<EpisodeRecord>> {
        self.episodes
            .iter()
            .map(|kv| {
                let (_, v) = kv?;
                Ok(serde_json::from_slice(&v)?)
            })
            .collect()
    }

    pub fn episode_count(&self) -> usize {
        self.episodes.len()
    }

    pub fn flush(&self) -> Result<()> {
        self.db.flush()?;
        Ok(())
    }
}

/// A JSON header's length (8 bytes, little-endian), the header, then the body.
fn framed(header: &[u8], body: &[u8]) -> Vec<u8> {
    let mut value = Vec::with_capacity(8 + header.len() + body.len());
    value.extend_from_slice(&(header.len() as u64).to_le_bytes());
    value.extend_from_slice(header);
    value.extend_from_slice(body);
    value
}

/// Transition keys: a 't' prefix, then the sequence number big-endian so that
/// sled's order is insertion order.
fn seq_key(s: u64) -> [u8; 9] {
    let mut k = [0u8; 9];
    k[0] = b't';
    k[1..].copy_from_slice(&s.to_be_bytes());
    k
}

fn key_seq(k: &[u8]) -> Option<u64> {
    (k.len() == 9 && k[0] == b't').then(|| be_u64(&k[1..]))
}

fn batch_count(v: &[u8]) -> u32 {
    v.get(..4)
        .map_or(0, |b| u32::from_le_bytes(b.try_into().expect("4 bytes")))
}

fn be_u64(v: &[u8]) -> u64 {
    let mut b = [0u8; 8];
    let n = v.len().min(8);
    b[..n].copy_from_slice(&v[..n]);
    u64::from_be_bytes(b)
}

/// Reads a state directory's episode history without taking the learner's
/// lock for long (sled allows one process per directory, so this opens it
/// only when no learner is running there).
pub fn read_history(dir: &Path) -> Result<Vec<EpisodeRecord>> {
    Store::open(dir)?.episodes()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn t(x: f32) -> Transition {
        Transition {
            state: vec![x; 2],
            action: vec![1.0],
            reward: vec![x; 2],
            next_state: vec![x; 2],
            done: false,
        }
    }

    #[test]
    fn best_policy_survives_reopen_and_is_replaced_whole() {
        let dir = tempfile::tempdir().unwrap();
        let best = |v: u64, bytes: &[u8]| BestPolicy {
            info: BestInfo {
                policy_version: v,
                at_episode: 10 * v,
                learner_steps: 100 * v,
                delay_change_pct: -(v as f64),
                avg_reward: 0.001,
            },
            bytes: bytes.to_vec(),
        };
        {
            let s = Store::open(dir.path()).unwrap();
            assert!(s.load_best_policy().unwrap().is_none());
            s.save_best_policy(&best(3, &[1, 2, 3, 4, 5])).unwrap();
            s.save_best_policy(&best(7, &[9, 8])).unwrap();
            s.flush().unwrap();
        }
        let s = Store::open(dir.path()).unwrap();
        let got = s.load_best_policy().unwrap().unwrap();
        assert_eq!(got.info, best(7, &[]).info);
        assert_eq!(got.bytes, vec![9, 8]);
        // The checkpoint under its own key is untouched by it.
        assert!(s.load_checkpoint().unwrap().is_none());
    }

    #[test]
    fn transitions_survive_reopen_and_evict_oldest() {
        let dir = tempfile::tempdir().unwrap();
        {
            let s = Store::open(dir.path()).unwrap();
            assert_eq!(
                s.append_transitions(&[t(1.0), t(2.0), t(3.0)], 4).unwrap(),
                3
            );
            assert_eq!(s.append_transitions(&[t(4.0), t(5.0)], 4).unwrap(), 5);
        }
        let s = Store::open(dir.path()).unwrap();
        assert_eq!(s.transitions_acknowledged().unwrap(), 5);
        let got: Vec<f32> = s
            .load_transitions(4)
            .unwrap()
            .iter()
            .map(|t| t.state[0])
            .collect();
        assert_eq!(got, vec![2.0, 3.0, 4.0, 5.0]);
        // Whole batches below the window go; the one straddling it stays.
        s.append_transitions(&[t(6.0), t(7.0), t(8.0)], 4).unwrap();
        let got: Vec<f32> = s
            .load_transitions(4)
            .unwrap()
            .iter()
            .map(|t| t.state[0])
            .collect();
        assert_eq!(got, vec![5.0, 6.0, 7.0, 8.0]);
        let batches = s
            .replay
            .range(seq_key(0)..seq_key(u64::MAX))
            .filter(|kv| key_seq(&kv.as_ref().unwrap().0).is_some())
            .count();
        assert_eq!(
            batches, 2,
            "the first batch was evicted, the straddling one kept"
        );
    }

    #[test]
    fn checkpoint_round_trip_and_identity() {
        let dir = tempfile::tempdir().unwrap();
        let s = Store::open(dir.path()).unwrap();
        assert!(s.load_checkpoint().unwrap().is_none());
        let c = Checkpoint {
            counters: Counters {
                learner_steps: 7,
                policy_version: 2,
                next_episode_id: 3,
                next_worker_id: 1,
            },
            algo_state: vec![1, 2, 3],
        };
        s.save_checkpoint(&c).unwrap();
        let back = s.load_checkpoint().unwrap().unwrap();
        assert_eq!(back.counters, c.counters);
        assert_eq!(back.algo_state, c.algo_state);
        let id = RunIdentity {
            scenario: "a".into(),
            algo: Algo::Ddpg,
            n_detectors: 8,
            n_actions: 2,
        };
        s.check_identity(&id).unwrap();
        s.check_identity(&id).unwrap();
        let other = RunIdentity {
            algo: Algo::Random,
            ..id
        };
        let e = s.check_identity(&other).unwrap_err().to_string();
        assert!(e.contains("another run") && e.contains("random"), "{e}");
    }
}
