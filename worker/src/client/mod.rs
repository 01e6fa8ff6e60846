//! The worker process: joins a learner, runs the episodes it assigns, streams
//! transitions, follows the policy stream, and rides through a learner that
//! goes away (backoff, rejoin, resend what was not acknowledged).
//!
//! Tasks per session, each owned by the session: the policy watcher and the
//! transition sender. Simulations run on a blocking thread and only ever
//! read the newest policy from a watch channel, so the network never holds
//! them up; the outbox is bounded, so a slow learner slows the worker down
//! instead of growing its memory.

use std::collections::{BTreeMap, VecDeque};
use std::path::PathBuf;
use std::sync::{Arc, Condvar, Mutex};
use std::time::{Duration, Instant};

use anyhow::{anyhow, bail, Context, Result};
use common::algo::ControlMode;
use common::model::Scenario;
use common::phases::features::{max_greens, GREEN_FEATURES};
use common::splits::actor::NoiseConfig;
use common::splits::adjustment::PhaseLayout;
use proto::learner_client::LearnerClient;
use proto::{
    EpisodeReport, JoinRequest, NextEpisodeRequest, RunConfig, SimMeasures, TransitionBatch,
    WatchPolicyRequest,
};
use tokio::sync::watch;
use tokio_stream::StreamExt;
use tonic::service::interceptor::InterceptedService;
use tonic::transport::{Channel, Endpoint};

/// Tries of one episode before the worker gives it back to the learner.
const EPISODE_ATTEMPTS: u32 = 3;

/// A learner client that sends the run's bearer token with every call.
pub type Client = LearnerClient<InterceptedService<Channel, proto::auth::SendToken>>;

mod episodes;

use self::episodes::{run_phases_episode, run_splits_episode};
use crate::splits::policy::{decode, LoadedPolicy};

#[derive(Debug, Clone)]
pub struct WorkerOptions {
    /// The learner's URL, e.g. `http://127.0.0.1:50051`.
    pub learner: String,
    /// Name in the learner's worker table.
    pub name: String,
    /// Backoff bounds when the learner is unreachable.
    pub backoff_min: Duration,
    pub backoff_max: Duration,
    /// Give up after being unable to reach the learner this long (None: never).
    pub give_up_after: Option<Duration>,
    /// Batches kept unacknowledged before the simulation waits.
    pub outbox_batches: usize,
    /// Where to unpack the scenario the learner sends.
    pub scratch: Option<PathBuf>,
    /// Bearer token for the learner (`--token-file` or `GREENWAVE_TOKEN`).
    pub token: Option<String>,
    /// CA certificate (PEM) that signed the learner's TLS certificate.
    pub tls_ca: Option<PathBuf>,
    /// The backend to run instead of the run's (`--backend`): the run's
    /// evaluation backend, to run its evaluation episodes.
    pub backend: Option<String>,
}

impl WorkerOptions {
    pub fn new(learner: &str) -> WorkerOptions {
        WorkerOptions {
            learner: learner.to_string(),
            name: format!("{}:{}", hostname(), std::process::id()),
            backoff_min: Duration::from_millis(200),
            backoff_max: Duration::from_secs(5),
            give_up_after: Some(Duration::from_secs(120)),
            outbox_batches: 256,
            scratch: None,
            token: None,
            tls_ca: None,
            backend: None,
        }
    }
}

/// The learner's endpoint: `https://` URLs (or a given CA) use TLS with
/// rustls, checking the learner's certificate against `tls_ca`.
pub fn endpoint(url: &str, tls_ca: Option<&std::path::Path>) -> Result<Endpoint> {
    let mut ep = Endpoint::from_shared(url.to_string())
        .with_context(|| format!("--learner {url}: expected a URL like http://host:50051"))?
        .connect_timeout(Duration::from_secs(5))
        .tcp_nodelay(true);
    if let Some(ca) = tls_ca {
        if !url.starts_with("https://") {
            bail!("--tls-ca given but --learner {url} is not an https:// URL");
        }
        let pem = std::fs::read(ca).with_context(|| format!("--tls-ca {}", ca.display()))?;
        let tls = tonic::transport::ClientTlsConfig::new()
            .ca_certificate(tonic::transport::Certificate::from_pem(pem));
        ep = ep
            .tls_config(tls)
            .with_context(|| format!("--tls-ca {}: not a usable PEM certificate", ca.display()))?;
    } else if url.starts_with("https://") {
        ep = ep
            .tls_config(tonic::transport::ClientTlsConfig::new().with_enabled_roots())
            .context("TLS with the system's roots")?;
    }
    Ok(ep)
}

fn hostname() -> String {
    std::fs::read_to_string("/etc/hostname")
        .map(|s| s.trim().to_string())
        .unwrap_or_else(|_| "worker".into())
}

/// Unacknowledged transition batches, kept across reconnects.
struct Outbox {
    inner: Mutex<OutboxState>,
    /// Wakes the simulation thread when room frees up.
    room: Condvar,
    /// Wakes the sender task when a batch is queued.
    queued: tokio::sync::Notify,
    capacity: usize,
}

#[derive(Default)]
struct OutboxState {
    unsent: VecDeque<TransitionBatch>,
    unacked: BTreeMap<u64, TransitionBatch>,
    next_seq: u64,
}

impl Outbox {
    fn new(capacity: usize) -> Outbox {
        Outbox {
            inner: Mutex::new(OutboxState::default()),
            room: Condvar::new(),
            queued: tokio::sync::Notify::new(),
            capacity: capacity.max(1),
        }
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, OutboxState> {
        self.inner.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Queues a batch, waiting (on the simulation thread) while the outbox is full.
    fn push_blocking(&self, mut batch: TransitionBatch) -> u64 {
        let mut st = self.lock();
        while st.unsent.len() + st.unacked.len() >= self.capacity {
            st = self.room.wait(st).unwrap_or_else(|e| e.into_inner());
        }
        st.next_seq += 1;
        batch.batch_seq = st.next_seq;
        let seq = st.next_seq;
        st.unsent.push_back(batch);
        drop(st);
        self.queued.notify_one();
        seq
    }

    fn ack(&self, seq: u64) {
        self.lock().unacked.remove(&seq);
        self.room.notify_all();
    }

    /// After a broken stream: everything unacknowledged goes out again, in order.
    fn requeue_unacked(&self) {
        let mut st = self.lock();
        let unacked = std::mem::take(&mut st.unacked);
        for (_, b) in unacked.into_iter().rev() {
            st.unsent.push_front(b);
        }
    }

    fn pending(&self) -> usize {
        let st = self.lock();
        st.unsent.len() + st.unacked.len()
    }

    fn all_acked_through(&self, seq: u64) -> bool {
        let st = self.lock();
        st.unsent.iter().all(|b| b.batch_seq > seq) && st.unacked.keys().all(|s| *s > seq)
    }
}

struct Session {
    client: Client,
    worker_id: u64,
    config: RunConfig,
    mode: ControlMode,
    scenario: Arc<Scenario>,
    layout: PhaseLayout,
}

/// Runs a worker until the learner says stop.
pub async fn run(opts: WorkerOptions) -> Result<()> {
    let outbox = Arc::new(Outbox::new(opts.outbox_batches));
    let (policy_tx, policy_rx) = watch::channel::<Option<Arc<LoadedPolicy>>>(None);
    let mut previous_id = 0u64;
    let mut scratch_keep: Option<tempfile::TempDir> = None;
    let mut backoff = opts.backoff_min;
    let mut unreachable_since: Option<Instant> = None;
    loop {
        let session = match connect(&opts, previous_id, &mut scratch_keep).await {
            Ok(s) => s,
            Err(e) => {
                let since = *unreachable_since.get_or_insert_with(Instant::now);
                if opts.give_up_after.is_some_and(|g| since.elapsed() > g) {
                    return Err(e.context(format!(
                        "learner {} unreachable for {:?}",
                        opts.learner,
                        since.elapsed()
                    )));
                }
                tracing::warn!(error = %format!("{e:#}"), retry_in = ?backoff, "cannot join the learner");
                tokio::time::sleep(backoff).await;
                backoff = (backoff * 2).min(opts.backoff_max);
                continue;
            }
        };
        unreachable_since = None;
        backoff = opts.backoff_min;
        previous_id = session.worker_id;
        tracing::info!(worker = session.worker_id, scenario = %session.scenario.config.name, "joined the learner");
        match run_session(&session, &outbox, &policy_tx, &policy_rx).await {
            Ok(()) => {
                tracing::info!(worker = session.worker_id, "learner says stop");
                return Ok(());
            }
            Err(e) => {
                tracing::warn!(error = %format!("{e:#}"), "lost the learner; rejoining");
                outbox.requeue_unacked();
                tokio::time::sleep(backoff).await;
            }
        }
    }
}

async fn connect(
    opts: &WorkerOptions,
    previous_id: u64,
    scratch_keep: &mut Option<tempfile::TempDir>,
) -> Result<Session> {
    let channel = endpoint(&opts.learner, opts.tls_ca.as_deref())?
        .connect()
        .await
        .with_context(|| format!("connecting to {}", opts.learner))?;
    let mut client = LearnerClient::with_interceptor(
        channel,
        proto::auth::SendToken::new(opts.token.as_deref()),
    )
    .max_decoding_message_size(64 << 20)
    .max_encoding_message_size(64 << 20);
    let reply = client
        .join(JoinRequest {
            name: opts.name.clone(),
            previous_id,
            backend: opts.backend.clone().unwrap_or_default(),
        })
        .await
        .map_err(|s| anyhow!("Join refused: {}", s.message()))?
        .into_inner();
    let mut config = reply
        .config
        .ok_or_else(|| anyhow!("Join reply without a run configuration"))?;
    if let Some(b) = &opts.backend {
        // The learner accepted it: the run's evaluation backend.
        config.backend = b.clone();
    }
    let bundle = reply
        .scenario
        .ok_or_else(|| anyhow!("Join reply without the scenario"))?;
    client = client
        .max_decoding_message_size(config.max_message_bytes as usize)
        .max_encoding_message_size(config.max_message_bytes as usize);
    let dir = match &opts.scratch {
        Some(d) => d.join(format!("scenario-{}", std::process::id())),
        None => {
            let t = tempfile::Builder::new()
                .prefix("greenwave-worker-")
                .tempdir()?;
            let p = t.path().to_path_buf();
            *scratch_keep = Some(t);
            p
        }
    };
    for f in &bundle.files {
        let rel = std::path::Path::new(&f.path);
        if rel.is_absolute()
            || rel
                .components()
                .any(|c| matches!(c, std::path::Component::ParentDir))
        {
            bail!(
                "the learner sent scenario file '{}': expected a relative path inside the scenario",
                f.path
            );
        }
        let p = dir.join(rel);
        if let Some(parent) = p.parent() {
            std::fs::create_dir_all(parent)?;
        }
        std::fs::write(&p, &f.content).with_context(|| format!("writing {}", p.display()))?;
    }
    let scenario =
        common::scenario::load(&dir).map_err(|e| anyhow!("scenario from the learner: {e}"))?;
    let layout = PhaseLayout::from_scenario(&scenario);
    let mode: ControlMode = if config.mode.is_empty() {
        ControlMode::Splits
    } else {
        config
            .mode
            .parse()
            .map_err(|e: String| anyhow!("run configuration from the learner: {e}"))?
    };
    match mode {
        ControlMode::Splits => {
            if scenario.detectors.len() != config.n_detectors as usize
                || layout.n_actions() != config.n_actions as usize
            {
                bail!(
                    "scenario from the learner has {} detectors and {} controlled phases, but the run expects {} and {}",
                    scenario.detectors.len(),
                    layout.n_actions(),
                    config.n_detectors,
                    config.n_actions
                );
            }
        }
        ControlMode::Phases => {
            let width = max_greens(&scenario) * GREEN_FEATURES;
            if width != config.n_detectors as usize || config.n_actions != 1 {
                bail!(
                    "scenario from the learner gives {width} values per junction and 1 action, but the run expects {} and {}",
                    config.n_detectors,
                    config.n_actions
                );
            }
        }
    }
    Ok(Session {
        client,
        worker_id: reply.worker_id,
        mode,
        config,
        scenario: Arc::new(scenario),
        layout,
    })
}

async fn run_session(
    session: &Session,
    outbox: &Arc<Outbox>,
    policy_tx: &watch::Sender<Option<Arc<LoadedPolicy>>>,
    policy_rx: &watch::Receiver<Option<Arc<LoadedPolicy>>>,
) -> Result<()> {
    let (fail_tx, mut fail_rx) = tokio::sync::mpsc::channel::<anyhow::Error>(2);
    let watcher = tokio::spawn(watch_policy(
        session.client.clone(),
        session.worker_id,
        session.config.algo.clone(),
        session.layout.clone(),
        policy_tx.clone(),
        fail_tx.clone(),
    ));
    let sender = tokio::spawn(send_transitions(
        session.client.clone(),
        session.worker_id,
        outbox.clone(),
        fail_tx,
    ));
    let result = tokio::select! {
        r = episodes(session, outbox, policy_rx) => r,
        Some(e) = fail_rx.recv() => Err(e),
    };
    watcher.abort();
    sender.abort();
    result
}

async fn episodes(
    session: &Session,
    outbox: &Arc<Outbox>,
    policy_rx: &watch::Receiver<Option<Arc<LoadedPolicy>>>,
) -> Result<()> {
    let mut client = session.client.clone();
    let noise: NoiseConfig = serde_json::from_str(&session.config.noise).unwrap_or_default();
    loop {
        let a = client
            .next_episode(NextEpisodeRequest {
                worker_id: session.worker_id,
            })
            .await
            .map_err(|s| anyhow!("NextEpisode: {}", s.message()))?
            .into_inner();
        if a.stop {
            // Everything must be acknowledged before the worker leaves.
            while outbox.pending() > 0 {
                tokio::time::sleep(Duration::from_millis(20)).await;
            }
            return Ok(());
        }
        if a.retry_after_ms > 0 {
            tokio::time::sleep(Duration::from_millis(u64::from(a.retry_after_ms))).await;
            continue;
        }
        // The learner publishes a policy when it starts; an episode begun
        // before it arrives would run its first steps on the own timings.
        let mut have_policy = policy_rx.clone();
        let _ = tokio::time::timeout(
            Duration::from_secs(10),
            have_policy.wait_for(|p| p.is_some()),
        )
        .await;
        let started = Instant::now();
        let (seed, explore, episode_id) = (a.seed, a.explore, a.episode_id);
        // A failed simulation (a SUMO that died or hung) is run again from
        // its start with the same seed; the worker itself carries on.
        let mut attempt = 0u32;
        let (outcome, last_seq, version) = loop {
            attempt += 1;
            let assignment = (seed, explore, episode_id);
            let attempt_result = match session.mode {
                ControlMode::Splits => {
                    run_splits_episode(
                        session,
                        outbox.clone(),
                        policy_rx.clone(),
                        noise,
                        assignment,
                    )
                    .await
                }
                ControlMode::Phases => {
                    run_phases_episode(session, outbox.clone(), policy_rx.clone(), assignment).await
                }
            };
            match attempt_result {
                Ok(done) => break done,
                Err(e) if attempt < EPISODE_ATTEMPTS => tracing::warn!(
                    episode = episode_id,
                    attempt,
                    error = %format!("{e:#}"),
                    "episode failed; running it again"
                ),
                Err(e) => {
                    return Err(e.context(format!("episode {episode_id} failed {attempt} times")))
                }
            }
        };
        // Report only once the episode's transitions are stored.
        while !outbox.all_acked_through(last_seq) {
            tokio::time::sleep(Duration::from_millis(5)).await;
        }
        let m = |s: &common::measures::TripSummary| SimMeasures {
            mean_travel_time_s: s.mean_travel_time_s,
            mean_delay_s: s.mean_delay_s,
            vehicles_inserted: s.vehicles_inserted,
            vehicles_arrived: s.vehicles_arrived,
            vehicles_unfinished: s.vehicles_unfinished,
            vehicles_waiting: s.vehicles_waiting,
        };
        let report = EpisodeReport {
            worker_id: session.worker_id,
            episode_id,
            seed,
            explore,
            policy_version: version,
            avg_reward: outcome.avg_reward,
            agent: Some(m(&outcome.agent)),
            baseline: Some(m(&outcome.baseline)),
            steps: outcome.steps,
            wall_seconds: started.elapsed().as_secs_f64(),
        };
        match client.report_episode(report).await {
            Ok(_) => {}
            // Reassigned while we ran (e.g. we were silent too long): the
            // transitions are still good data; move on.
            Err(s) if s.code() == tonic::Code::FailedPrecondition => {
                tracing::warn!(episode = episode_id, reason = %s.message(), "episode report not taken")
            }
            Err(s) => bail!("ReportEpisode: {}", s.message()),
        }
    }
}

async fn watch_policy(
    mut client: Client,
    worker_id: u64,
    algo: String,
    layout: PhaseLayout,
    tx: watch::Sender<Option<Arc<LoadedPolicy>>>,
    fail: tokio::sync::mpsc::Sender<anyhow::Error>,
) {
    let have = tx.borrow().as_ref().map_or(0, |p| p.version);
    let mut stream = match client
        .watch_policy(WatchPolicyRequest {
            worker_id,
            have_version: have,
        })
        .await
    {
        Ok(r) => r.into_inner(),
        Err(s) => {
            let _ = fail.send(anyhow!("WatchPolicy: {}", s.message())).await;
            return;
        }
    };
    let mut parts: Vec<u8> = Vec::new();
    let mut expect = 0u32;
    loop {
        match stream.next().await {
            Some(Ok(chunk)) => {
                if chunk.chunk_index == 0 {
                    parts.clear();
                    expect = 0;
                }
                if chunk.chunk_index != expect {
                    let _ = fail
                        .send(anyhow!("policy chunk {} out of order", chunk.chunk_index))
                        .await;
                    return;
                }
                parts.extend_from_slice(&chunk.data);
                expect += 1;
                if expect == chunk.chunk_count {
                    match decode(&algo, chunk.version, &parts, &layout) {
                        Ok(p) => {
                            tracing::debug!(version = p.version, "new policy");
                            tx.send_replace(Some(Arc::new(p)));
                        }
                        Err(e) => {
                            let _ = fail
                                .send(anyhow!("policy version {}: {e}", chunk.version))
                                .await;
                            return;
                        }
                    }
                }
            }
            Some(Err(s)) => {
                let _ = fail.send(anyhow!("policy stream: {}", s.message())).await;
                return;
            }
            None => {
                let _ = fail
                    .send(anyhow!("the learner closed the policy stream"))
                    .await;
                return;
            }
        }
    }
}

async fn send_transitions(
    mut client: Client,
    worker_id: u64,
    outbox: Arc<Outbox>,
    fail: tokio::sync::mpsc::Sender<anyhow::Error>,
) {
    let (tx, rx) = tokio::sync::mpsc::channel::<TransitionBatch>(8);
    let mut acks = match client
        .push_transitions(tokio_stream::wrappers::ReceiverStream::new(rx))
        .await
    {
        Ok(r) => r.into_inner(),
        Err(s) => {
            let _ = fail.send(anyhow!("PushTransitions: {}", s.message())).await;
            return;
        }
    };
    let feeder = {
        let outbox = outbox.clone();
        async move {
            loop {
                let next = {
                    let mut st = outbox.lock();
                    st.unsent.pop_front().map(|mut b| {
                        b.worker_id = worker_id;
                        st.unacked.insert(b.batch_seq, b.clone());
                        b
                    })
                };
                match next {
                    Some(b) => {
                        if tx.send(b).await.is_err() {
                            return;
                        }
                    }
                    None => outbox.queued.notified().await,
                }
            }
        }
    };
    let reader = async {
        while let Some(item) = acks.next().await {
            match item {
                Ok(ack) => outbox.ack(ack.batch_seq),
                Err(s) => return anyhow!("transition stream: {}", s.message()),
            }
        }
        anyhow!("the learner closed the transition stream")
    };
    tokio::select! {
        _ = feeder => {}
        e = reader => { let _ = fail.send(e).await; }
    }
}
