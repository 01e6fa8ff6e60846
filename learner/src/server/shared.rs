//! What the gRPC service, the training thread and the HTTP server share:
//! the run's fixed facts, the store, the replay buffer, the state, the
//! published policy and the one shutdown signal. Each piece has its own
//! lock, and the training thread holds none while it updates.

use std::sync::{Arc, Mutex};
use std::time::Instant;

use tokio::sync::watch;

use common::algo::ControlMode;

use crate::algo::replay::{Dims, ReplayBuffer};
use crate::algo::{Algo, Observation};
use crate::server::episode_log::EpisodeLog;
use crate::server::scheduler::Schedule;
use crate::server::state::State;
use crate::server::store::Store;

/// A policy as published to workers.
#[derive(Debug)]
pub struct Published {
    pub version: u64,
    pub algo: Algo,
    pub bytes: Vec<u8>,
}

/// Fixed facts of the run.
#[derive(Debug, Clone)]
pub struct RunInfo {
    pub algo: Algo,
    pub scenario: String,
    pub backend: String,
    /// The backend of evaluation episodes (the kept best is judged by it).
    pub eval_backend: String,
    /// How the run's policies control the junctions.
    pub mode: ControlMode,
    /// The `phases` mode's timing (the scenario's with the run's settings over it).
    pub timing: common::phases::program::PhaseTiming,
    /// The widths of the run's transitions.
    pub dims: Dims,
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
    pub observed: Mutex<Vec<Observation>>,
    /// Calls refused for a missing or wrong token.
    pub unauthenticated: std::sync::atomic::AtomicU64,
    /// Recent episode records, for the dashboard's curves without a store scan per poll.
    pub episode_log: Mutex<EpisodeLog>,
}

impl Shared {
    pub fn lock(&self) -> std::sync::MutexGuard<'_, State> {
        self.state.lock().unwrap_or_else(|e| e.into_inner())
    }
}
