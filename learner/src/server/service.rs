//! The learner's gRPC service: the calls of `proto/greenwave.proto`.
//!
//! Input from the network is never trusted: wrong dimensions, NaN or
//! infinite values, unknown workers and unknown episodes are refused with a
//! status that says what was wrong, counted, and never reach the buffer.

use std::pin::Pin;
use std::sync::Arc;
use std::time::Duration;

use proto::learner_server::Learner;
use proto::{
    EpisodeAssignment, EpisodeReport, JoinReply, JoinRequest, NextEpisodeRequest, PolicyChunk,
    PushAck, ReportAck, RunConfig, ScenarioBundle, ScenarioFile, SimMeasures, StatusRequest,
    TransitionBatch, WatchPolicyRequest, WorkerStatus,
};
use tokio_stream::{Stream, StreamExt};
use tonic::{Request, Response, Status, Streaming};

use crate::algo::replay::Transition;
use crate::algo::Observation;
use crate::server::shared::Shared;
use crate::server::state::State;
use crate::server::store::{BestInfo, BestPolicy, EpisodeRecord, SimRecord};

/// Policy bytes per `PolicyChunk`, well under the message limit.
pub const POLICY_CHUNK_BYTES: usize = 1 << 20;

pub struct LearnerService {
    pub shared: Arc<Shared>,
}

type BoxStream<T> = Pin<Box<dyn Stream<Item = Result<T, Status>> + Send + 'static>>;

/// Keeps the policy published now as the run's best: the evaluation window
/// that just ended has the lowest mean delay change so far. Only a window
/// that beats the own program (mean delay change below 0, what the paired
/// baseline scores by construction) keeps its policy; until one does, the
/// record keeps the best window's figures with no policy (version 0, no
/// bytes), and `policy-best` runs the own program: a run never hands on a
/// policy that did worse than doing nothing. Called with the state locked,
/// so concurrent reports replace the best in order; the write is flushed by
/// the caller. A failed write is logged and leaves the previous best;
/// training goes on either way.
fn keep_best(s: &Shared, st: &mut State, at_episode: u64, avg_reward: f64, delay_change_pct: f64) {
    let published = s.policy.borrow().clone();
    let beats_own = delay_change_pct < 0.0;
    let best = BestPolicy {
        info: BestInfo {
            policy_version: if beats_own { published.version } else { 0 },
            at_episode,
            learner_steps: st.counters.learner_steps,
            delay_change_pct,
            avg_reward,
        },
        bytes: if beats_own {
            published.bytes.clone()
        } else {
            Vec::new()
        },
    };
    match s.store.save_best_policy(&best) {
        Ok(()) => {
            if beats_own {
                tracing::info!(
                    version = best.info.policy_version,
                    episode = at_episode,
                    delay_change_pct,
                    "best evaluation window so far: policy kept"
                );
            } else {
                tracing::info!(
                    episode = at_episode,
                    delay_change_pct,
                    "best evaluation window so far does not beat the own program: no policy kept"
                );
            }
            st.best = Some(best.info);
        }
        Err(e) => tracing::warn!("keeping the best policy failed: {e:#}"),
    }
}

fn sim_record(m: Option<&SimMeasures>) -> Result<SimRecord, Status> {
    let m = m.ok_or_else(|| {
        Status::invalid_argument("episode report without measures for both simulations")
    })?;
    for (name, v) in [
        ("mean_travel_time_s", m.mean_travel_time_s),
        ("mean_delay_s", m.mean_delay_s),
    ] {
        if !v.is_finite() || v < 0.0 {
            return Err(Status::invalid_argument(format!(
                "episode report: {name} is {v}, expected a finite value ≥ 0"
            )));
        }
    }
    Ok(SimRecord {
        mean_travel_time_s: m.mean_travel_time_s,
        mean_delay_s: m.mean_delay_s,
        vehicles_inserted: m.vehicles_inserted,
        vehicles_arrived: m.vehicles_arrived,
        vehicles_unfinished: m.vehicles_unfinished,
        vehicles_waiting: m.vehicles_waiting,
    })
}

impl LearnerService {
    /// Validates and stores one batch; returns the acknowledgement.
    fn ingest(&self, batch: TransitionBatch) -> Result<PushAck, Status> {
        let s = &self.shared;
        let (dims, n_det) = (s.run.dims, s.run.dims.state);
        {
            let mut st = s.lock();
            let w = st.touch(batch.worker_id)?;
            if w.last_batch_seq.is_some_and(|last| batch.batch_seq <= last) {
                // Already stored: acknowledge again without storing twice.
                let total = st.transitions_acknowledged;
                return Ok(PushAck {
                    batch_seq: batch.batch_seq,
                    stored: 0,
                    total_acknowledged: total,
                });
            }
        }
        let mut ts = Vec::with_capacity(batch.transitions.len());
        let mut baselines = Vec::new();
        for (i, t) in batch.transitions.into_iter().enumerate() {
            if s.run.observes {
                if let Err(e) = validate_baseline(&t, n_det) {
                    let mut st = s.lock();
                    st.transitions_rejected += (i + 1) as u64;
                    st.requests_rejected += 1;
                    return Err(Status::invalid_argument(format!(
                        "batch {} of worker {}: transition {i}: {e}; the whole batch was refused",
                        batch.batch_seq, batch.worker_id
                    )));
                }
                baselines.push((t.baseline_state.clone(), t.baseline_next_state.clone()));
            }
            let t = Transition {
                state: t.state,
                action: t.action,
                reward: t.reward,
                next_state: t.next_state,
                done: t.done,
            };
            if let Err(e) = t.validate_dims(&dims) {
                let mut st = s.lock();
                st.transitions_rejected += (i + 1) as u64;
                st.requests_rejected += 1;
                return Err(Status::invalid_argument(format!(
                    "batch {} of worker {}: transition {i}: {e}; the whole batch was refused",
                    batch.batch_seq, batch.worker_id
                )));
            }
            ts.push(t);
        }
        let order = s.ingest.lock().unwrap_or_else(|e| e.into_inner());
        let total = s
            .store
            .append_transitions_unflushed(&ts, s.run.replay_capacity)
            .map_err(|e| Status::unavailable(format!("storing transitions failed: {e:#}")))?;
        {
            let mut replay = s.replay.lock().unwrap_or_else(|e| e.into_inner());
            for t in &ts {
                replay.push(t).expect("validated above");
            }
        }
        if s.run.observes {
            let mut q = s.observed.lock().unwrap_or_else(|e| e.into_inner());
            for (t, (b, bn)) in ts.iter().zip(baselines) {
                q.push(Observation {
                    transition: t.clone(),
                    baseline_state: b,
                    baseline_next_state: bn,
                });
            }
        }
        drop(order);
        // One fsync covers this batch and every batch written before it.
        s.store
            .flush()
            .map_err(|e| Status::unavailable(format!("flushing transitions failed: {e:#}")))?;
        let mut st = s.lock();
        st.transitions_acknowledged = st.transitions_acknowledged.max(total);
        if let Some(w) = st.workers.get_mut(&batch.worker_id) {
            w.transitions += ts.len() as u64;
            w.last_batch_seq = Some(batch.batch_seq);
            w.policy_version = w.policy_version.max(batch.policy_version);
        }
        Ok(PushAck {
            batch_seq: batch.batch_seq,
            stored: ts.len() as u32,
            total_acknowledged: total,
        })
    }

    /// The learner's status as `GetStatus` answers it (also served over HTTP).
    pub fn status(&self) -> proto::Status {
        let s = &self.shared;
        let version = s.policy.borrow().version;
        let replay_size = s.replay.lock().unwrap_or_else(|e| e.into_inner()).len() as u64;
        let st = s.lock();
        let (recent_reward, recent_delay) = st.recent_means();
        let now = std::time::Instant::now();
        proto::Status {
            algo: s.run.algo.to_string(),
            scenario: s.run.scenario.clone(),
            episodes_completed: st.episodes_completed,
            episodes_target: s.schedule.episodes,
            learner_steps: st.counters.learner_steps,
            transitions_received: st.transitions_acknowledged,
            transitions_rejected: st.transitions_rejected,
            replay_size,
            policy_version: version,
            gamma: st.gamma,
            recent_avg_reward: recent_reward,
            recent_delay_change_pct: recent_delay,
            best_policy_version: st.best.as_ref().map_or(0, |b| b.policy_version),
            best_at_episode: st.best.as_ref().map_or(0, |b| b.at_episode),
            best_delay_change_pct: st.best.as_ref().map_or(0.0, |b| b.delay_change_pct),
            best_avg_reward: st.best.as_ref().map_or(0.0, |b| b.avg_reward),
            eval_backend: self.shared.run.eval_backend.clone(),
            actor_grad_norm: st.last_stats.actor_grad_norm,
            critic_loss: st.last_stats.critic_loss,
            workers: st
                .workers
                .iter()
                .map(|(id, w)| WorkerStatus {
                    id: *id,
                    name: w.name.clone(),
                    episodes: w.episodes,
                    last_seen_s: now.duration_since(w.last_seen).as_secs_f64(),
                    policy_lag: version.saturating_sub(w.policy_version),
                    transitions: w.transitions,
                    policy_version: w.policy_version,
                    backend: w.backend.clone(),
                })
                .collect(),
            requests_rejected: st.requests_rejected,
            uptime_s: s.started.elapsed().as_secs_f64(),
            finished: st.finished(&s.schedule),
            evaluations_completed: st.evaluations_completed,
            unauthenticated: s.unauthenticated.load(std::sync::atomic::Ordering::Relaxed),
        }
    }
}

#[tonic::async_trait]
impl Learner for LearnerService {
    async fn join(&self, req: Request<JoinRequest>) -> Result<Response<JoinReply>, Status> {
        let req = req.into_inner();
        let s = &self.shared;
        let backend = if req.backend.is_empty() {
            s.run.backend.clone()
        } else {
            req.backend.clone()
        };
        if backend != s.run.backend && backend != s.run.eval_backend {
            s.lock().requests_rejected += 1;
            return Err(Status::invalid_argument(format!(
                "worker {}: backend '{backend}': this run's workers run '{}'{}",
                req.name,
                s.run.backend,
                if s.run.eval_backend != s.run.backend {
                    format!(" (evaluations: '{}')", s.run.eval_backend)
                } else {
                    String::new()
                }
            )));
        }
        let id = s.lock().join(req.name.clone(), req.previous_id, &backend);
        tracing::info!(worker = id, name = %req.name, %backend, "worker joined");
        Ok(Response::new(JoinReply {
            worker_id: id,
            config: Some(RunConfig {
                algo: s.run.algo.to_string(),
                scenario: s.run.scenario.clone(),
                backend: s.run.backend.clone(),
                eval_backend: s.run.eval_backend.clone(),
                n_detectors: s.run.dims.state as u32,
                n_actions: s.run.dims.action as u32,
                mode: s.run.mode.name().to_string(),
                decision_interval: s.run.timing.decision_interval,
                min_green: s.run.timing.min_green,
                max_green: s.run.timing.max_green,
                // 0 on the wire is the scenario's own: no bound is sent as −1.
                max_red: if s.run.timing.max_red > 0.0 {
                    s.run.timing.max_red
                } else {
                    -1.0
                },
                batch_transitions: s.run.batch_transitions,
                noise: s.run.noise.clone(),
                noise_scale: s.run.noise_scale,
                max_message_bytes: s.run.max_message_bytes as u64,
            }),
            scenario: Some(ScenarioBundle {
                name: s.run.scenario.clone(),
                files: s
                    .run
                    .files
                    .iter()
                    .map(|(path, content)| ScenarioFile {
                        path: path.clone(),
                        content: content.clone(),
                    })
                    .collect(),
            }),
        }))
    }

    async fn next_episode(
        &self,
        req: Request<NextEpisodeRequest>,
    ) -> Result<Response<EpisodeAssignment>, Status> {
        let worker = req.into_inner().worker_id;
        let s = &self.shared;
        let mut st = s.lock();
        st.touch(worker)?;
        let reply = match st.next_episode(worker, &s.schedule) {
            Ok(Some(a)) => EpisodeAssignment {
                episode_id: a.episode_id,
                seed: a.seed,
                explore: a.explore,
                ..Default::default()
            },
            Ok(None) => EpisodeAssignment {
                stop: true,
                ..Default::default()
            },
            Err(ms) => EpisodeAssignment {
                retry_after_ms: ms,
                ..Default::default()
            },
        };
        Ok(Response::new(reply))
    }

    type PushTransitionsStream = BoxStream<PushAck>;

    async fn push_transitions(
        &self,
        req: Request<Streaming<TransitionBatch>>,
    ) -> Result<Response<Self::PushTransitionsStream>, Status> {
        let mut input = req.into_inner();
        let svc = LearnerService {
            shared: self.shared.clone(),
        };
        // Bounded: a client that does not read its acks stops being read.
        let (tx, rx) = tokio::sync::mpsc::channel(16);
        tokio::spawn(async move {
            while let Some(item) = input.next().await {
                let reply = match item {
                    Ok(batch) => {
                        let shared = svc.shared.clone();
                        // sled's flush blocks: keep it off the async workers.
                        match tokio::task::spawn_blocking(move || {
                            LearnerService { shared }.ingest(batch)
                        })
                        .await
                        {
                            Ok(r) => r,
                            Err(e) => Err(Status::internal(format!("ingest task failed: {e}"))),
                        }
                    }
                    Err(e) => {
                        svc.shared.lock().requests_rejected += 1;
                        Err(e)
                    }
                };
                let fatal = reply.is_err();
                if tx.send(reply).await.is_err() || fatal {
                    break;
                }
            }
        });
        Ok(Response::new(Box::pin(
            tokio_stream::wrappers::ReceiverStream::new(rx),
        )))
    }

    type WatchPolicyStream = BoxStream<PolicyChunk>;

    async fn watch_policy(
        &self,
        req: Request<WatchPolicyRequest>,
    ) -> Result<Response<Self::WatchPolicyStream>, Status> {
        let req = req.into_inner();
        self.shared.lock().touch(req.worker_id)?;
        let mut rx = self.shared.policy.subscribe();
        let mut shutdown = self.shared.shutdown.subscribe();
        let have = req.have_version;
        let stream = async_stream(move |tx| async move {
            let mut first = true;
            loop {
                let p = rx.borrow_and_update().clone();
                if !(first && p.version == have && have != 0) {
                    let chunks: Vec<&[u8]> = if p.bytes.is_empty() {
                        vec![&[][..]]
                    } else {
                        p.bytes.chunks(POLICY_CHUNK_BYTES).collect()
                    };
                    let n = chunks.len() as u32;
                    for (i, c) in chunks.into_iter().enumerate() {
                        let chunk = PolicyChunk {
                            version: p.version,
                            algo: p.algo.to_string(),
                            chunk_index: i as u32,
                            chunk_count: n,
                            data: c.to_vec(),
                        };
                        if tx.send(Ok(chunk)).await.is_err() {
                            return;
                        }
                    }
                }
                first = false;
                tokio::select! {
                    r = rx.changed() => if r.is_err() { return },
                    _ = shutdown.changed() => return,
                }
            }
        });
        Ok(Response::new(stream))
    }

    async fn report_episode(
        &self,
        req: Request<EpisodeReport>,
    ) -> Result<Response<ReportAck>, Status> {
        let r = req.into_inner();
        let s = self.shared.clone();
        let agent = sim_record(r.agent.as_ref());
        let baseline = sim_record(r.baseline.as_ref());
        let (agent, baseline) = match (agent, baseline, r.avg_reward.is_finite()) {
            (Ok(a), Ok(b), true) => (a, b),
            (a, b, _) => {
                s.lock().requests_rejected += 1;
                return Err(a.err().or(b.err()).unwrap_or_else(|| {
                    Status::invalid_argument(format!(
                        "episode report: avg_reward is {}, expected a finite value",
                        r.avg_reward
                    ))
                }));
            }
        };
        let record = {
            let mut st = s.lock();
            st.touch(r.worker_id)?;
            let a = st.complete(r.worker_id, r.episode_id)?;
            EpisodeRecord {
                episode_id: r.episode_id,
                algo: s.run.algo.to_string(),
                seed: a.seed,
                explore: a.explore,
                worker_id: r.worker_id,
                policy_version: r.policy_version,
                avg_reward: r.avg_reward,
                gamma: st.gamma,
                actor_grad_norm: st.last_stats.actor_grad_norm,
                critic_loss: st.last_stats.critic_loss,
                learner_steps: st.counters.learner_steps,
                delay_change_pct: common::measures::delay_change_pct(
                    agent.mean_delay_s,
                    baseline.mean_delay_s,
                ),
                agent,
                baseline,
                wall_seconds: r.wall_seconds,
                completed_at_s: s.started.elapsed().as_secs_f64(),
            }
        };
        let store_shared = s.clone();
        let rec = record.clone();
        tokio::task::spawn_blocking(move || store_shared.store.append_episode(&rec))
            .await
            .map_err(|e| Status::internal(format!("store task failed: {e}")))?
            .map_err(|e| Status::unavailable(format!("storing the episode failed: {e:#}")))?;
        s.episode_log
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .push(record.clone());
        let (episodes_completed, kept_best) = {
            let mut st = s.lock();
            st.episodes_completed += 1;
            let new_best = if record.explore {
                None
            } else {
                st.record_evaluation(&record)
            };
            if let Some((avg_reward, delay_change_pct)) = new_best {
                let at = st.episodes_completed;
                keep_best(&s, &mut st, at, avg_reward, delay_change_pct);
            }
            if let Some(w) = st.workers.get_mut(&r.worker_id) {
                w.episodes += 1;
                w.policy_version = w.policy_version.max(r.policy_version);
            }
            (st.episodes_completed, new_best.is_some())
        };
        if kept_best {
            let store_shared = s.clone();
            let flushed = tokio::task::spawn_blocking(move || store_shared.store.flush()).await;
            if let Err(e) = flushed.map_err(anyhow::Error::from).and_then(|r| r) {
                tracing::warn!("flushing the best policy failed: {e:#}");
            }
        }
        tracing::info!(
            episode = record.episode_id,
            worker = r.worker_id,
            explore = record.explore,
            reward = record.avg_reward,
            delay_change_pct = record.delay_change_pct,
            "episode completed"
        );
        Ok(Response::new(ReportAck { episodes_completed }))
    }

    async fn get_status(
        &self,
        _req: Request<StatusRequest>,
    ) -> Result<Response<proto::Status>, Status> {
        Ok(Response::new(self.status()))
    }

    type WatchStatusStream = BoxStream<proto::Status>;

    async fn watch_status(
        &self,
        req: Request<StatusRequest>,
    ) -> Result<Response<Self::WatchStatusStream>, Status> {
        let interval = match req.into_inner().interval_ms {
            0 => Duration::from_secs(1),
            ms => Duration::from_millis(u64::from(ms.clamp(50, 60_000))),
        };
        let shared = self.shared.clone();
        let mut shutdown = self.shared.shutdown.subscribe();
        let stream = async_stream(move |tx| async move {
            let svc = LearnerService { shared };
            let mut tick = tokio::time::interval(interval);
            loop {
                tokio::select! {
                    _ = tick.tick() => {
                        if tx.send(Ok(svc.status())).await.is_err() {
                            return;
                        }
                    }
                    _ = shutdown.changed() => return,
                }
            }
        });
        Ok(Response::new(stream))
    }
}

/// The baseline scores an observing algorithm (Q-learning) needs: one
/// finite value per detector at the step's start and end.
fn validate_baseline(t: &proto::Transition, n_det: usize) -> Result<(), String> {
    for (field, v) in [
        ("baseline_state", &t.baseline_state),
        ("baseline_next_state", &t.baseline_next_state),
    ] {
        if v.len() != n_det {
            return Err(format!(
                "transition field '{field}' has {} values, expected {n_det} (this algorithm learns from the difference to baseline)",
                v.len()
            ));
        }
        if let Some((i, x)) = v.iter().enumerate().find(|(_, x)| !x.is_finite()) {
            return Err(format!(
                "transition field '{field}' value {i} is {x}, expected a finite number"
            ));
        }
    }
    Ok(())
}

/// A server stream fed by a task that owns a bounded sender.
fn async_stream<T, F, Fut>(f: F) -> BoxStream<T>
where
    T: Send + 'static,
    F: FnOnce(tokio::sync::mpsc::Sender<Result<T, Status>>) -> Fut,
    Fut: std::future::Future<Output = ()> + Send + 'static,
{
    let (tx, rx) = tokio::sync::mpsc::channel(4);
    tokio::spawn(f(tx));
    Box::pin(tokio_stream::wrappers::ReceiverStream::new(rx))
}
