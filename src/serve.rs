//! `greenwave learner`, `greenwave worker` and `greenwave status`: the
//! processes of a training run, and the status client.

use std::path::PathBuf;
use std::time::Duration;

use anyhow::{Context, Result};
use learner::server::config::LearnerConfig;
use proto::learner_client::LearnerClient;
use proto::StatusRequest;
use tokio_stream::StreamExt;
use worker::backend::BackendKind;

use crate::catalog;

/// Flags shared by `learner` and `train`: they fill one `LearnerConfig`
/// after the defaults and the optional `--config` file.
#[derive(clap::Args, Clone, Debug)]
pub struct RunFlags {
    /// Built-in name, cached name (resco/cologne8) or folder.
    #[arg(long)]
    pub scenario: String,
    /// Algorithm: ddpg (the paper's), qlearning, random, fixed, webster
    /// (all `splits` mode), dqn, max-pressure or greedy (`phases` mode).
    /// `train` defaults to dqn, `learner` to ddpg.
    #[arg(long)]
    pub algo: Option<String>,
    /// Simulation backend the workers run: micro or sumo.
    #[arg(long)]
    pub backend: Option<String>,
    /// Backend of the evaluation episodes, which judge the policy the run
    /// keeps as its best: micro or sumo (default: --backend). Where it
    /// differs, evaluation episodes go only to workers started with
    /// `--backend` set to it (`train` starts one more worker for them).
    #[arg(long)]
    pub eval_backend: Option<String>,
    /// Episodes to complete (0 = until stopped).
    #[arg(long)]
    pub episodes: Option<u64>,
    /// TOML file with learner and DDPG settings ([ddpg] section).
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Seed of the run (explore episode e runs seed + e).
    #[arg(long)]
    pub seed: Option<u64>,
    /// Every n-th episode is an evaluation without noise on fixed seeds.
    #[arg(long)]
    pub eval_every: Option<u64>,
    #[command(flatten)]
    pub timing: crate::timing_flags::TimingFlags,
}

impl RunFlags {
    pub fn config(&self) -> Result<LearnerConfig> {
        let mut cfg = match &self.config {
            Some(p) => LearnerConfig::from_toml_file(p)?,
            None => LearnerConfig::default(),
        };
        if let Some(a) = &self.algo {
            cfg.algo = a.parse().map_err(|e| anyhow::anyhow!("--algo {e}"))?;
        }
        if let Some(b) = &self.backend {
            cfg.backend = b.clone();
        }
        if let Some(b) = &self.eval_backend {
            cfg.eval_backend = if *b == cfg.backend {
                String::new()
            } else {
                b.clone()
            };
        }
        if let Some(e) = self.episodes {
            cfg.episodes = e;
        }
        if let Some(s) = self.seed {
            cfg.seed = s;
        }
        if let Some(e) = self.eval_every {
            cfg.eval_every = e;
        }
        cfg.phases = self.timing.overrides().over(&cfg.phases);
        if cfg.backend.parse::<BackendKind>().is_err() {
            anyhow::bail!("--backend {}: expected micro or sumo", cfg.backend);
        }
        if cfg.eval_backend().parse::<BackendKind>().is_err() {
            anyhow::bail!(
                "--eval-backend {}: expected micro or sumo",
                cfg.eval_backend
            );
        }
        Ok(cfg)
    }
}

#[derive(clap::Args)]
pub struct LearnerArgs {
    #[command(flatten)]
    pub run: RunFlags,
    /// Address to listen on.
    #[arg(long, default_value = "127.0.0.1:50051")]
    pub listen: String,
    /// State directory (checkpoints, replay buffer, episode history); resumed when it exists.
    #[arg(long)]
    pub state_dir: PathBuf,
    /// File holding the bearer token every call must carry (else GREENWAVE_TOKEN).
    #[arg(long)]
    pub token_file: Option<PathBuf>,
    /// Listen on a non-loopback address without a token.
    #[arg(long)]
    pub insecure: bool,
    /// TLS certificate (PEM) for the gRPC server.
    #[arg(long, requires = "tls_key")]
    pub tls_cert: Option<PathBuf>,
    /// TLS private key (PEM) for the gRPC server.
    #[arg(long, requires = "tls_cert")]
    pub tls_key: Option<PathBuf>,
    /// Address of the HTTP server with Prometheus metrics (/metrics) and the
    /// live dashboard (/), e.g. 0.0.0.0:9090; served without a token.
    #[arg(long)]
    pub metrics_listen: Option<String>,
}

/// The token from `--token-file`, else `GREENWAVE_TOKEN`.
pub fn token(file: Option<&std::path::Path>) -> Result<Option<String>> {
    proto::auth::load_token(file).map_err(|e| anyhow::anyhow!(e))
}

pub fn init_tracing() {
    let filter = tracing_subscriber::EnvFilter::try_from_default_env()
        .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new("info"));
    use std::io::IsTerminal;
    let _ = tracing_subscriber::fmt()
        .with_env_filter(filter)
        .with_ansi(std::io::stderr().is_terminal())
        .with_writer(std::io::stderr)
        .try_init();
}

fn runtime() -> Result<tokio::runtime::Runtime> {
    tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .context("starting the async runtime")
}

pub fn learner(args: LearnerArgs) -> Result<()> {
    init_tracing();
    let mut cfg = args.run.config()?;
    cfg.listen = args.listen.clone();
    cfg.token = token(args.token_file.as_deref())?;
    cfg.insecure = args.insecure;
    cfg.tls_cert = args.tls_cert.clone();
    cfg.tls_key = args.tls_key.clone();
    if args.metrics_listen.is_some() {
        cfg.metrics_listen = args.metrics_listen.clone();
    }
    let dir = catalog::resolve(&args.run.scenario)?;
    let (shutdown, _) = tokio::sync::watch::channel(false);
    runtime()?.block_on(learner::server::run::run(
        cfg,
        &dir,
        &args.state_dir,
        shutdown,
    ))
}

#[derive(clap::Args)]
pub struct WorkerArgs {
    /// The learner's URL, e.g. http://127.0.0.1:50051.
    #[arg(long)]
    pub learner: String,
    /// Name in the learner's worker table (default host:pid).
    #[arg(long)]
    pub name: Option<String>,
    /// Give up after the learner has been unreachable this many seconds (0 = never).
    #[arg(long, default_value_t = 120)]
    pub give_up_after_s: u64,
    /// File holding the learner's bearer token (else GREENWAVE_TOKEN).
    #[arg(long)]
    pub token_file: Option<PathBuf>,
    /// CA certificate (PEM) of the learner's TLS certificate (with an https:// URL).
    #[arg(long)]
    pub tls_ca: Option<PathBuf>,
    /// Run this backend instead of the run's: the learner's
    /// `--eval-backend` (micro or sumo), to run its evaluation episodes.
    #[arg(long)]
    pub backend: Option<String>,
}

pub fn worker(args: WorkerArgs) -> Result<()> {
    init_tracing();
    let mut opts = worker::client::WorkerOptions::new(&normalise_url(&args.learner));
    if let Some(n) = args.name {
        opts.name = n;
    }
    opts.token = token(args.token_file.as_deref())?;
    opts.tls_ca = args.tls_ca.clone();
    if let Some(b) = &args.backend {
        b.parse::<BackendKind>()
            .map_err(|e| anyhow::anyhow!("{e}"))?;
        opts.backend = Some(b.clone());
    }
    opts.give_up_after =
        (args.give_up_after_s > 0).then(|| Duration::from_secs(args.give_up_after_s));
    runtime()?.block_on(worker::client::run(opts))
}

/// `127.0.0.1:50051` → `http://127.0.0.1:50051`.
pub fn normalise_url(s: &str) -> String {
    if s.contains("://") {
        s.to_string()
    } else {
        format!("http://{s}")
    }
}

#[derive(clap::Args)]
pub struct StatusArgs {
    /// The learner's URL.
    #[arg(long, default_value = "http://127.0.0.1:50051")]
    pub learner: String,
    /// Print the status as one JSON object (per line with --watch).
    #[arg(long)]
    pub json: bool,
    /// Keep printing, once per interval.
    #[arg(long)]
    pub watch: bool,
    /// Interval for --watch, in milliseconds.
    #[arg(long, default_value_t = 1000)]
    pub interval_ms: u32,
    /// File holding the learner's bearer token (else GREENWAVE_TOKEN).
    #[arg(long)]
    pub token_file: Option<PathBuf>,
    /// CA certificate (PEM) of the learner's TLS certificate (with an https:// URL).
    #[arg(long)]
    pub tls_ca: Option<PathBuf>,
}

pub fn status_json(s: &proto::Status) -> serde_json::Value {
    learner::server::http::status_json(s)
}

pub fn status_text(s: &proto::Status) -> String {
    let mut out = format!(
        "{} on {}: {} episodes ({} evaluations), {} updates, policy v{}, gamma {:.3}\n\
         transitions {} received, {} rejected; replay {}\n\
         recent evaluation (on {}): reward {:.4}, delay change {:+.1} %; actor grad norm {:.4}, critic loss {:.5}\n",
        s.algo,
        s.scenario,
        s.episodes_completed,
        s.evaluations_completed,
        s.learner_steps,
        s.policy_version,
        s.gamma,
        s.transitions_received,
        s.transitions_rejected,
        s.replay_size,
        s.eval_backend,
        s.recent_avg_reward,
        s.recent_delay_change_pct,
        s.actor_grad_norm,
        s.critic_loss
    );
    for w in &s.workers {
        out.push_str(&format!(
            "  worker {} ({}, {}): {} episodes, seen {:.1} s ago, policy lag {}\n",
            w.id, w.name, w.backend, w.episodes, w.last_seen_s, w.policy_lag
        ));
    }
    out
}

pub type Client = worker::client::Client;

pub async fn connect(
    url: &str,
    token: Option<&str>,
    tls_ca: Option<&std::path::Path>,
) -> Result<Client> {
    let url = normalise_url(url);
    let ch = worker::client::endpoint(&url, tls_ca)?
        .connect()
        .await
        .with_context(|| format!("connecting to the learner at {url}"))?;
    Ok(LearnerClient::with_interceptor(
        ch,
        proto::auth::SendToken::new(token),
    ))
}

pub fn status(args: StatusArgs) -> Result<()> {
    runtime()?.block_on(async {
        let mut client = connect(
            &args.learner,
            token(args.token_file.as_deref())?.as_deref(),
            args.tls_ca.as_deref(),
        )
        .await?;
        let print = |s: &proto::Status| {
            if args.json {
                println!("{}", status_json(s));
            } else {
                print!("{}", status_text(s));
            }
        };
        if args.watch {
            let mut stream = client
                .watch_status(StatusRequest {
                    interval_ms: args.interval_ms,
                })
                .await?
                .into_inner();
            while let Some(s) = stream.next().await {
                print(&s?);
            }
        } else {
            let s = client
                .get_status(StatusRequest::default())
                .await
                .context("GetStatus")?
                .into_inner();
            print(&s);
        }
        Ok(())
    })
}
