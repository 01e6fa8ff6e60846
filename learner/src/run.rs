//! The learner process: configuration, resume from the state directory, the
//! training thread, and the gRPC server (greenwave's service, standard
//! health and reflection). One shutdown signal stops all of them; the last
//! act is a checkpoint.

use std::net::SocketAddr;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use anyhow::{bail, Context, Result};
use common::model::Scenario;
use common::phase::PhaseLayout;
use rand::SeedableRng;
use serde::{Deserialize, Serialize};
use tokio::sync::watch;

use crate::algo::Algorithm;
use crate::baselines::Baseline;
use crate::config::DdpgConfig;
use crate::core::{Published, RunInfo, Schedule, Shared, State};
use crate::qlearning::{QLearning, QLearningConfig};
use crate::replay::ReplayBuffer;
use crate::service::LearnerService;
use crate::store::{Checkpoint, RunIdentity, Store};

/// Everything a learner process needs, filled from defaults, an optional
/// TOML file (`--config`) and flags, in that order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LearnerConfig {
    pub algo: String,
    /// Address the gRPC server listens on.
    pub listen: String,
    /// Simulation backend the workers run.
    pub backend: String,
    /// Episodes to complete; 0 = until stopped.
    pub episodes: u64,
    /// Every n-th episode is an evaluation (no noise, fixed seeds).
    pub eval_every: u64,
    /// Distinct evaluation seeds, cycled.
    pub eval_seeds: u64,
    /// Seed of explore episode e is `seed + e`.
    pub seed: u64,
    /// Transitions per batch workers send.
    pub batch_transitions: u32,
    /// Bound on updates per acknowledged transition, so a fast learner does
    /// not overfit a small buffer while workers are still simulating.
    pub max_updates_per_transition: f64,
    /// Seconds between checkpoints while training.
    pub checkpoint_every_s: f64,
    /// Largest gRPC message in or out, in bytes.
    pub max_message_bytes: usize,
    /// A worker silent this long loses its in-flight episode to another.
    pub stale_after_s: f64,
    /// Bearer token every call but health checks must carry (from
    /// `--token-file` or `GREENWAVE_TOKEN`, never from the TOML file).
    #[serde(skip)]
    pub token: Option<String>,
    /// Allow listening on a non-loopback address without a token.
    #[serde(skip)]
    pub insecure: bool,
    /// TLS certificate and key (PEM) of the gRPC server; plain HTTP/2 when unset.
    #[serde(skip)]
    pub tls_cert: Option<PathBuf>,
    #[serde(skip)]
    pub tls_key: Option<PathBuf>,
    /// Address of the HTTP server with Prometheus metrics and the dashboard
    /// (`--metrics-listen`); none when unset.
    #[serde(default)]
    pub metrics_listen: Option<String>,
    pub ddpg: DdpgConfig,
    /// Settings of `--algo qlearning` (its discount factor is `ddpg.gamma`'s schedule).
    pub qlearning: QLearningConfig,
}

impl Default for LearnerConfig {
    fn default() -> Self {
        LearnerConfig {
            algo: "ddpg".into(),
            listen: "127.0.0.1:50051".into(),
            backend: "micro".into(),
            episodes: 0,
            eval_every: 5,
            eval_seeds: 3,
            seed: 1,
            batch_transitions: 10,
            max_updates_per_transition: 8.0,
            checkpoint_every_s: 10.0,
            max_message_bytes: 16 << 20,
            stale_after_s: 60.0,
            token: None,
            insecure: false,
            metrics_listen: None,
            tls_cert: None,
            tls_key: None,
            ddpg: DdpgConfig::default(),
            qlearning: QLearningConfig::default(),
        }
    }
}

impl LearnerConfig {
    pub fn from_toml_file(path: &Path) -> Result<LearnerConfig> {
        let text =
            std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
        let cfg: LearnerConfig =
            toml::from_str(&text).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
        cfg.ddpg
            .validate()
            .map_err(|(k, m)| anyhow::anyhow!("{}: key 'ddpg.{k}': {m}", path.display()))?;
        cfg.qlearning
            .validate()
            .map_err(|(k, m)| anyhow::anyhow!("{}: key 'qlearning.{k}': {m}", path.display()))?;
        Ok(cfg)
    }
}

pub const ALGOS: &[&str] = &["ddpg", "qlearning", "random", "fixed", "webster"];

/// The algorithm `cfg.algo` names, fresh, for a scenario and its phase layout.
pub fn make_algorithm(
    cfg: &LearnerConfig,
    scenario: &Scenario,
    layout: &PhaseLayout,
) -> Result<Box<dyn Algorithm>> {
    let n_det = scenario.detectors.len();
    match cfg.algo.as_str() {
        "ddpg" => Ok(Box::new(crate::ddpg::Ddpg::new(n_det, layout, &cfg.ddpg)?)),
        "qlearning" => Ok(Box::new(QLearning::new(scenario, layout, &cfg.qlearning)?)),
        "random" | "fixed" | "webster" => Ok(Box::new(Baseline::new(&cfg.algo, scenario, layout)?)),
        other => bail!(
            "--algo {other}: unknown algorithm, expected one of {}",
            ALGOS.join(", ")
        ),
    }
}

/// Runs a learner until `shutdown` fires (or the process gets SIGINT/SIGTERM).
pub async fn run(
    cfg: LearnerConfig,
    scenario_dir: &Path,
    state_dir: &Path,
    shutdown: watch::Sender<bool>,
) -> Result<()> {
    let scenario = common::scenario::load(scenario_dir).map_err(|e| anyhow::anyhow!("{e}"))?;
    let layout = PhaseLayout::from_scenario(&scenario);
    let n_det = scenario.detectors.len();
    let n_act = layout.n_actions();
    if n_det == 0 || n_act == 0 {
        bail!(
            "scenario {} has {n_det} detectors and {n_act} controlled phases; training needs at least one of each",
            scenario.config.name
        );
    }
    let mut files = Vec::new();
    for rel in scenario.files() {
        let p = scenario.dir.join(&rel);
        let bytes =
            std::fs::read(&p).with_context(|| format!("reading scenario file {}", p.display()))?;
        files.push((rel.to_string_lossy().into_owned(), bytes));
    }

    let store = Store::open(state_dir)?;
    store.check_identity(&RunIdentity {
        scenario: scenario.config.name.clone(),
        algo: cfg.algo.clone(),
        n_detectors: n_det,
        n_actions: n_act,
    })?;
    let mut algo = make_algorithm(&cfg, &scenario, &layout)?;
    // Read back by `greenwave simulate --controller policy:DIR` and `greenwave export`,
    // which rebuild the algorithm with the widths it was trained with.
    store.save_learner_config(&cfg)?;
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
    let mut episode_log = crate::core::EpisodeLog::default();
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
    let mut replay = ReplayBuffer::new(n_det, n_act, cfg.ddpg.replay_capacity);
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
    };
    state.gamma = cfg.ddpg.gamma.gamma(state.episodes_completed);
    algo.set_episodes_completed(state.episodes_completed);
    let first = Published {
        version: state.counters.policy_version,
        algo: algo.name().into(),
        bytes: algo.policy_bytes()?,
    };
    store.note_policy_version(first.version)?;
    // Workers see this version as soon as they join: on disk before that.
    store.flush()?;
    let (policy_tx, _) = watch::channel(Arc::new(first));

    let shared = Arc::new(Shared {
        run: RunInfo {
            algo: cfg.algo.clone(),
            scenario: scenario.config.name.clone(),
            backend: cfg.backend.clone(),
            n_detectors: n_det,
            n_actions: n_act,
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

    let trainer = {
        let shared = shared.clone();
        let cfg = cfg.clone();
        std::thread::Builder::new()
            .name("greenwave-train".into())
            .spawn(move || train_loop(&shared, algo, &cfg))
            .context("starting the training thread")?
    };

    let addr: SocketAddr = cfg.listen.parse().with_context(|| {
        format!(
            "--listen {}: expected an address like 127.0.0.1:50051",
            cfg.listen
        )
    })?;
    if !addr.ip().is_loopback() && cfg.token.is_none() && !cfg.insecure {
        bail!(
            "--listen {addr}: a learner reachable from other machines needs a token (--token-file or \
             GREENWAVE_TOKEN); pass --insecure to listen without one"
        );
    }
    let svc = proto::learner_server::LearnerServer::new(LearnerService {
        shared: shared.clone(),
    })
    .max_decoding_message_size(cfg.max_message_bytes)
    .max_encoding_message_size(cfg.max_message_bytes);
    let auth = {
        let shared = shared.clone();
        let token = cfg.token.clone();
        move |req: tonic::Request<()>| -> Result<tonic::Request<()>, tonic::Status> {
            let Some(expected) = &token else {
                return Ok(req);
            };
            proto::auth::check(expected, &req)
                .map(|()| req)
                .inspect_err(|_| {
                    shared
                        .unauthenticated
                        .fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                })
        }
    };
    let svc = tonic::service::interceptor::InterceptedService::new(svc, auth.clone());
    let (health_reporter, health) = tonic_health::server::health_reporter();
    health_reporter
        .set_serving::<proto::learner_server::LearnerServer<LearnerService>>()
        .await;
    let reflection = tonic_reflection::server::Builder::configure()
        .register_encoded_file_descriptor_set(proto::v1::FILE_DESCRIPTOR_SET)
        .register_encoded_file_descriptor_set(tonic_health::pb::FILE_DESCRIPTOR_SET)
        .build_v1()
        .context("building the reflection service")?;
    // Bound before the gRPC port, so that once a client sees "learner
    // listening" the metrics address has been printed too.
    let http = match &cfg.metrics_listen {
        Some(a) => {
            let l = crate::http::bind(a).await?;
            let local = l.local_addr()?;
            tracing::info!(%local, "metrics and dashboard listening");
            println!("greenwave metrics listening on {local}");
            Some(tokio::spawn(crate::http::serve(shared.clone(), l)))
        }
        None => None,
    };
    let listener = tokio::net::TcpListener::bind(addr)
        .await
        .with_context(|| format!("listening on {addr}"))?;
    let local = listener.local_addr()?;
    tracing::info!(%local, algo = %cfg.algo, scenario = %shared.run.scenario, "learner listening");
    // Machine-readable for `greenwave train`, which may ask for port 0.
    println!("greenwave learner listening on {local}");

    let mut stop = shared.shutdown.subscribe();
    let signals = async move {
        let mut term =
            tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()).ok();
        tokio::select! {
            _ = tokio::signal::ctrl_c() => {},
            _ = async { match term.as_mut() { Some(t) => { t.recv().await; } None => std::future::pending().await } } => {},
            _ = stop.wait_for(|s| *s) => {},
        }
    };
    let shutdown_tx = shared.shutdown.clone();
    let mut builder = tonic::transport::Server::builder();
    match (&cfg.tls_cert, &cfg.tls_key) {
        (Some(cert), Some(key)) => {
            let read = |p: &PathBuf, what: &str| {
                std::fs::read(p).with_context(|| format!("--tls-{what} {}", p.display()))
            };
            let identity =
                tonic::transport::Identity::from_pem(read(cert, "cert")?, read(key, "key")?);
            builder = builder
                .tls_config(tonic::transport::ServerTlsConfig::new().identity(identity))
                .with_context(|| {
                    format!(
                        "--tls-cert {} / --tls-key {}: expected a PEM certificate and its private key",
                        cert.display(),
                        key.display()
                    )
                })?;
        }
        (None, None) => {}
        _ => bail!("--tls-cert and --tls-key go together: give both or neither"),
    }
    let served = builder
        .add_service(health)
        .add_service(tonic::service::interceptor::InterceptedService::new(
            reflection, auth,
        ))
        .add_service(svc)
        .serve_with_incoming_shutdown(
            tokio_stream::wrappers::TcpListenerStream::new(listener),
            async move {
                signals.await;
                let _ = shutdown_tx.send(true);
            },
        )
        .await;
    let _ = shared.shutdown.send(true);
    let joined = tokio::task::spawn_blocking(move || trainer.join()).await?;
    match joined {
        Ok(r) => r?,
        Err(_) => bail!("the training thread panicked"),
    }
    served.context("gRPC server")?;
    if let Some(h) = http {
        h.await.context("metrics HTTP server task")??;
    }
    tracing::info!("learner stopped");
    Ok(())
}

/// Policy versions reserved in the store at a time. A version is on disk
/// before any worker sees it, so a learner killed before its next flush
/// still never reuses one on restart; reserving a block costs one flush per
/// block instead of one per publish.
const POLICY_VERSION_BLOCK: u64 = 64;

/// Sends a new policy version to every worker; `reserved` is the highest
/// version recorded (and flushed) in the store so far.
fn publish(shared: &Shared, algo: &dyn Algorithm, version: u64, reserved: &mut u64) -> Result<()> {
    let bytes = algo.policy_bytes()?;
    if version > *reserved {
        *reserved = version + POLICY_VERSION_BLOCK;
        shared.store.note_policy_version(*reserved)?;
        shared.store.flush()?;
    }
    shared.policy.send_replace(Arc::new(Published {
        version,
        algo: algo.name().into(),
        bytes,
    }));
    Ok(())
}

fn checkpoint(shared: &Shared, algo: &dyn Algorithm) -> Result<()> {
    let counters = shared.lock().counters.clone();
    shared.store.save_checkpoint(&Checkpoint {
        counters,
        algo_state: algo.save_state()?,
    })
}

/// Trains while transitions arrive: sample, update, publish every K updates,
/// checkpoint every few seconds and once more at shutdown.
fn train_loop(shared: &Shared, mut algo: Box<dyn Algorithm>, cfg: &LearnerConfig) -> Result<()> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(cfg.ddpg.seed ^ 0x5eed);
    let shutdown = shared.shutdown.subscribe();
    let mut last_checkpoint = Instant::now();
    let mut dirty = false;
    let mut reserved = 0;
    let idle = Duration::from_millis(5);
    while !*shutdown.borrow() {
        let (episodes, acked, steps) = {
            let st = shared.lock();
            (
                st.episodes_completed,
                st.transitions_acknowledged,
                st.counters.learner_steps,
            )
        };
        let gamma = cfg.ddpg.gamma.gamma(episodes);
        shared.lock().gamma = gamma;
        if algo.observes() {
            let fresh =
                std::mem::take(&mut *shared.observed.lock().unwrap_or_else(|e| e.into_inner()));
            if !fresh.is_empty() {
                algo.set_episodes_completed(episodes);
                let stats = algo.observe(&fresh, gamma)?;
                dirty = true;
                let version = {
                    let mut st = shared.lock();
                    st.counters.learner_steps += fresh.len() as u64;
                    st.last_stats = stats;
                    st.counters.policy_version += 1;
                    st.counters.policy_version
                };
                publish(shared, algo.as_ref(), version, &mut reserved)?;
                continue;
            }
        }
        let replay_len = shared
            .replay
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .len();
        let allowed = (acked as f64 * cfg.max_updates_per_transition) as u64;
        if !algo.learns()
            || algo.observes()
            || replay_len < algo.warmup().max(algo.batch_size())
            || steps >= allowed
        {
            if dirty && last_checkpoint.elapsed().as_secs_f64() >= cfg.checkpoint_every_s {
                checkpoint(shared, algo.as_ref())?;
                last_checkpoint = Instant::now();
                dirty = false;
            }
            std::thread::sleep(idle);
            continue;
        }
        let batch = shared
            .replay
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .sample(algo.batch_size(), &mut rng);
        let stats = algo.update(&batch, gamma)?;
        dirty = true;
        let publish = {
            let mut st = shared.lock();
            st.counters.learner_steps += 1;
            st.last_stats = stats;
            if st
                .counters
                .learner_steps
                .is_multiple_of(algo.updates_per_policy().max(1))
            {
                st.counters.policy_version += 1;
                Some(st.counters.policy_version)
            } else {
                None
            }
        };
        if let Some(version) = publish {
            self::publish(shared, algo.as_ref(), version, &mut reserved)?;
        }
        if last_checkpoint.elapsed().as_secs_f64() >= cfg.checkpoint_every_s {
            checkpoint(shared, algo.as_ref())?;
            last_checkpoint = Instant::now();
            dirty = false;
        }
    }
    checkpoint(shared, algo.as_ref())?;
    shared.store.flush()?;
    Ok(())
}

/// The state directory `greenwave train` uses when none is given.
pub fn default_state_dir(scenario: &str, algo: &str) -> PathBuf {
    PathBuf::from("greenwave-runs").join(format!("{}-{algo}", scenario.replace('/', "-")))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The long-run settings shipped in examples/ load through the same path
    /// as `--config` and change only what they say: gamma held at 0.5 after
    /// a myopic start.
    #[test]
    fn shipped_long_run_config_holds_gamma_at_half() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/long-run.toml");
        let cfg = LearnerConfig::from_toml_file(&path).unwrap();
        let g = &cfg.ddpg.gamma;
        assert_eq!(g.gamma(0), 0.0);
        assert!((g.gamma(10) - 0.25).abs() < 1e-12);
        assert_eq!(g.gamma(20), 0.5);
        assert_eq!(g.gamma(2000), 0.5);
        let defaults = LearnerConfig::default();
        let ddpg = crate::config::DdpgConfig {
            gamma: defaults.ddpg.gamma.clone(),
            ..cfg.ddpg.clone()
        };
        assert_eq!(ddpg, defaults.ddpg);
        assert_eq!(cfg.episodes, defaults.episodes);
    }
}
