//! The learner's HTTP side: Prometheus metrics (`/metrics`), the status and
//! episode history as JSON (`/api/status`, `/api/episodes`) and a live
//! dashboard (`/`), all on `--metrics-listen`.
//!
//! Nothing here needs the bearer token, so that scrapers and browsers work
//! without one, and nothing here reveals it: what is served is the same
//! status `GetStatus` gives plus the episode records. Everything is read-only.

use std::collections::VecDeque;
use std::fmt::Write as _;
use std::net::SocketAddr;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use anyhow::{Context, Result};
use axum::extract::State;
use axum::http::{header, StatusCode, Uri};
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use axum::Router;
use serde_json::json;

use crate::server::service::LearnerService;
use crate::server::shared::Shared;

/// Seconds of history the `*_per_second` rates are computed over.
pub const RATE_WINDOW_S: f64 = 10.0;

/// Most episode records one `/api/episodes` answer carries; the page asks again for the rest.
pub const EPISODES_PER_ANSWER: usize = 5_000;

/// One sample of the growing counters, taken every second for the rates.
#[derive(Debug, Clone, Copy)]
struct Sample {
    at: Instant,
    transitions: u64,
    episodes: u64,
    updates: u64,
}

/// Counter samples over the last `RATE_WINDOW_S` seconds (and one older).
#[derive(Debug, Default)]
struct Rates {
    samples: VecDeque<Sample>,
}

impl Rates {
    fn push(&mut self, s: Sample) {
        self.samples.push_back(s);
        // Keep one sample at or beyond the window's start, so a rate always spans the window.
        while self.samples.len() > 2
            && s.at.duration_since(self.samples[1].at).as_secs_f64() >= RATE_WINDOW_S
        {
            self.samples.pop_front();
        }
    }

    /// (transitions/s, episodes/s, updates/s) from the oldest sample in the window to `now`.
    /// Counters that went back (they cannot within one process) count as no progress.
    fn per_second(&self, now: &Sample) -> (f64, f64, f64) {
        let Some(old) = self
            .samples
            .iter()
            .find(|s| now.at.duration_since(s.at).as_secs_f64() <= RATE_WINDOW_S + 1.0)
        else {
            return (0.0, 0.0, 0.0);
        };
        let dt = now.at.duration_since(old.at).as_secs_f64();
        if dt <= 0.0 {
            return (0.0, 0.0, 0.0);
        }
        let rate = |a: u64, b: u64| a.saturating_sub(b) as f64 / dt;
        (
            rate(now.transitions, old.transitions),
            rate(now.episodes, old.episodes),
            rate(now.updates, old.updates),
        )
    }
}

#[derive(Clone)]
struct App {
    shared: Arc<Shared>,
    rates: Arc<Mutex<Rates>>,
}

impl App {
    fn status(&self) -> proto::Status {
        LearnerService {
            shared: self.shared.clone(),
        }
        .status()
    }
}

fn sample(s: &proto::Status) -> Sample {
    Sample {
        at: Instant::now(),
        transitions: s.transitions_received,
        episodes: s.episodes_completed,
        updates: s.learner_steps,
    }
}

/// Binds the HTTP listener (port 0 picks a free one).
pub async fn bind(addr: &str) -> Result<tokio::net::TcpListener> {
    let parsed: SocketAddr = addr.parse().with_context(|| {
        format!("--metrics-listen {addr}: expected an address like 0.0.0.0:9090")
    })?;
    tokio::net::TcpListener::bind(parsed)
        .await
        .with_context(|| format!("--metrics-listen {addr}: listening"))
}

/// Serves metrics, JSON and the dashboard until the learner's shutdown signal.
pub async fn serve(shared: Arc<Shared>, listener: tokio::net::TcpListener) -> Result<()> {
    let app = App {
        shared: shared.clone(),
        rates: Arc::default(),
    };
    let sampler = {
        let app = app.clone();
        let mut stop = shared.shutdown.subscribe();
        async move {
            let mut tick = tokio::time::interval(Duration::from_secs(1));
            loop {
                tokio::select! {
                    _ = tick.tick() => {
                        let s = sample(&app.status());
                        app.rates.lock().unwrap_or_else(|e| e.into_inner()).push(s);
                    }
                    _ = stop.wait_for(|s| *s) => return,
                }
            }
        }
    };
    tokio::spawn(sampler);
    let router = Router::new()
        .route("/", get(dashboard))
        .route("/metrics", get(metrics))
        .route("/api/status", get(api_status))
        .route("/api/episodes", get(api_episodes))
        .with_state(app);
    let mut stop = shared.shutdown.subscribe();
    axum::serve(listener, router)
        .with_graceful_shutdown(async move {
            let _ = stop.wait_for(|s| *s).await;
        })
        .await
        .context("metrics HTTP server")
}

async fn metrics(State(app): State<App>) -> Response {
    let s = app.status();
    let now = sample(&s);
    let rates = app
        .rates
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .per_second(&now);
    (
        [(
            header::CONTENT_TYPE,
            "text/plain; version=0.0.4; charset=utf-8",
        )],
        render_metrics(&s, rates),
    )
        .into_response()
}

async fn api_status(State(app): State<App>) -> Response {
    json_response(&status_json(&app.status()))
}

/// `/api/episodes?from=K`: the records from position K on (completion order),
/// at most `EPISODES_PER_ANSWER`, with `first` (position of the first one)
/// and `total` (records ever completed) so the page can ask for the rest.
async fn api_episodes(State(app): State<App>, uri: Uri) -> Response {
    let from = match query_u64(&uri, "from") {
        Ok(v) => v.unwrap_or(0),
        Err(msg) => return (StatusCode::BAD_REQUEST, msg).into_response(),
    };
    let (first, total, mut records) = {
        let log = app
            .shared
            .episode_log
            .lock()
            .unwrap_or_else(|e| e.into_inner());
        let (first, records) = log.since(from);
        (first, log.total(), records)
    };
    records.truncate(EPISODES_PER_ANSWER);
    json_response(&json!({
        "first": first,
        "total": total,
        "episodes": records,
    }))
}

async fn dashboard() -> Response {
    (
        [
            (header::CONTENT_TYPE, "text/html; charset=utf-8"),
            (header::CACHE_CONTROL, "no-store"),
        ],
        DASHBOARD_HTML,
    )
        .into_response()
}

fn json_response(v: &serde_json::Value) -> Response {
    (
        [
            (header::CONTENT_TYPE, "application/json"),
            (header::CACHE_CONTROL, "no-store"),
        ],
        v.to_string(),
    )
        .into_response()
}

/// The value of `key` in the URI's query as a u64; an error names the value and what was expected.
fn query_u64(uri: &Uri, key: &str) -> Result<Option<u64>, String> {
    let Some(q) = uri.query() else {
        return Ok(None);
    };
    for pair in q.split('&') {
        let (k, v) = pair.split_once('=').unwrap_or((pair, ""));
        if k == key {
            return v
                .parse()
                .map(Some)
                .map_err(|_| format!("query parameter {key}={v}: expected a whole number ≥ 0\n"));
        }
    }
    Ok(None)
}

/// The status as `greenwave status --json` prints it.
pub fn status_json(s: &proto::Status) -> serde_json::Value {
    json!({
        "algo": s.algo,
        "scenario": s.scenario,
        "episodes_completed": s.episodes_completed,
        "episodes_target": s.episodes_target,
        "evaluations_completed": s.evaluations_completed,
        "unauthenticated": s.unauthenticated,
        "learner_steps": s.learner_steps,
        "transitions_received": s.transitions_received,
        "transitions_rejected": s.transitions_rejected,
        "requests_rejected": s.requests_rejected,
        "replay_size": s.replay_size,
        "policy_version": s.policy_version,
        "gamma": s.gamma,
        "recent_avg_reward": s.recent_avg_reward,
        "recent_delay_change_pct": s.recent_delay_change_pct,
        // The backend evaluation episodes run on: it judges the kept best.
        "eval_backend": s.eval_backend,
        // The best evaluation window so far; `policy_kept` is false while no
        // window has beaten the own program (policy-best runs it then).
        "best": (s.best_at_episode > 0).then(|| json!({
            "policy_kept": s.best_policy_version > 0,
            "policy_version": s.best_policy_version,
            "at_episode": s.best_at_episode,
            "delay_change_pct": s.best_delay_change_pct,
            "avg_reward": s.best_avg_reward,
        })),
        "actor_grad_norm": s.actor_grad_norm,
        "critic_loss": s.critic_loss,
        "uptime_s": s.uptime_s,
        "finished": s.finished,
        "workers": s.workers.iter().map(|w| json!({
            "id": w.id,
            "name": w.name,
            "episodes": w.episodes,
            "transitions": w.transitions,
            "last_seen_s": w.last_seen_s,
            "policy_lag": w.policy_lag,
            "policy_version": w.policy_version,
            "backend": w.backend,
        })).collect::<Vec<_>>(),
    })
}

/// A label value as the text format wants it: backslash, quote and newline escaped.
fn label(v: &str) -> String {
    v.replace('\\', "\\\\")
        .replace('"', "\\\"")
        .replace('\n', "\\n")
}

/// A sample value: Prometheus spells the non-finite ones `NaN`, `+Inf`, `-Inf`.
fn value(v: f64) -> String {
    if v.is_nan() {
        "NaN".into()
    } else if v.is_infinite() {
        if v > 0.0 { "+Inf" } else { "-Inf" }.into()
    } else {
        format!("{v}")
    }
}

/// The Prometheus text exposition of a status plus the rates
/// (transitions/s, episodes/s, updates/s).
pub fn render_metrics(s: &proto::Status, rates: (f64, f64, f64)) -> String {
    let mut out = String::with_capacity(4096);
    let mut one = |name: &str, kind: &str, help: &str, v: f64| {
        let _ = writeln!(out, "# HELP {name} {help}");
        let _ = writeln!(out, "# TYPE {name} {kind}");
        let _ = writeln!(
            out,
            "{name}{{algo=\"{}\",scenario=\"{}\"}} {}",
            label(&s.algo),
            label(&s.scenario),
            value(v)
        );
    };
    let c = "counter";
    let g = "gauge";
    one(
        "greenwave_episodes_completed_total",
        c,
        "Episodes completed and recorded (explore and evaluation).",
        s.episodes_completed as f64,
    );
    one(
        "greenwave_evaluations_completed_total",
        c,
        "Evaluation episodes (no noise, fixed seeds) completed.",
        s.evaluations_completed as f64,
    );
    one(
        "greenwave_learner_updates_total",
        c,
        "Learner updates; after a crash it restarts from the last checkpoint.",
        s.learner_steps as f64,
    );
    one(
        "greenwave_transitions_received_total",
        c,
        "Transitions acknowledged (stored and flushed) since the run began.",
        s.transitions_received as f64,
    );
    one(
        "greenwave_transitions_rejected_total",
        c,
        "Transitions refused as invalid by this learner process.",
        s.transitions_rejected as f64,
    );
    one(
        "greenwave_requests_rejected_total",
        c,
        "Calls refused (invalid input, unknown worker or episode) by this learner process.",
        s.requests_rejected as f64,
    );
    one(
        "greenwave_unauthenticated_total",
        c,
        "Calls refused for a missing or wrong token by this learner process.",
        s.unauthenticated as f64,
    );
    one(
        "greenwave_replay_size",
        g,
        "Transitions in the replay buffer.",
        s.replay_size as f64,
    );
    one(
        "greenwave_policy_version",
        g,
        "Newest published policy version.",
        s.policy_version as f64,
    );
    one("greenwave_gamma", g, "Discount factor in force.", s.gamma);
    one(
        "greenwave_actor_grad_norm",
        g,
        "Actor gradient norm at the last update.",
        s.actor_grad_norm,
    );
    one(
        "greenwave_critic_loss",
        g,
        "Critic loss at the last update.",
        s.critic_loss,
    );
    one(
        "greenwave_recent_avg_reward",
        g,
        "Mean reward of the recent evaluation episodes.",
        s.recent_avg_reward,
    );
    one(
        "greenwave_recent_delay_change_pct",
        g,
        "Mean delay change against the fixed-time baseline over the recent evaluation episodes, in percent.",
        s.recent_delay_change_pct,
    );
    one(
        "greenwave_episodes_target",
        g,
        "Episodes the run is to complete (0 = until stopped).",
        s.episodes_target as f64,
    );
    one(
        "greenwave_finished",
        g,
        "1 once the run has completed its episodes.",
        if s.finished { 1.0 } else { 0.0 },
    );
    one(
        "greenwave_uptime_seconds",
        g,
        "Seconds since this learner process started.",
        s.uptime_s,
    );
    one(
        "greenwave_workers",
        g,
        "Workers in the learner's table.",
        s.workers.len() as f64,
    );
    let window = format!("over the last {RATE_WINDOW_S} s");
    one(
        "greenwave_transitions_per_second",
        g,
        &format!("Transitions acknowledged per second {window}."),
        rates.0,
    );
    one(
        "greenwave_episodes_per_second",
        g,
        &format!("Episodes completed per second {window}."),
        rates.1,
    );
    one(
        "greenwave_learner_updates_per_second",
        g,
        &format!("Learner updates per second {window}."),
        rates.2,
    );
    type WorkerField = fn(&proto::WorkerStatus) -> f64;
    let per_worker: [(&str, &str, &str, WorkerField); 5] = [
        (
            "greenwave_worker_policy_lag",
            g,
            "Policy versions the worker is behind the newest.",
            |w| w.policy_lag as f64,
        ),
        (
            "greenwave_worker_last_seen_seconds",
            g,
            "Seconds since the worker's last call.",
            |w| w.last_seen_s,
        ),
        (
            "greenwave_worker_policy_version",
            g,
            "Newest policy version the worker reported using.",
            |w| w.policy_version as f64,
        ),
        (
            "greenwave_worker_episodes_total",
            c,
            "Episodes the worker completed.",
            |w| w.episodes as f64,
        ),
        (
            "greenwave_worker_transitions_total",
            c,
            "Transitions of the worker acknowledged by this learner process.",
            |w| w.transitions as f64,
        ),
    ];
    for (name, kind, help, f) in per_worker {
        let _ = writeln!(out, "# HELP {name} {help}");
        let _ = writeln!(out, "# TYPE {name} {kind}");
        for w in &s.workers {
            let _ = writeln!(
                out,
                "{name}{{worker=\"{}\",name=\"{}\"}} {}",
                w.id,
                label(&w.name),
                value(f(w))
            );
        }
    }
    out
}

/// The dashboard: one self-contained page (no external URLs) that polls the
/// JSON endpoints and draws the curves as inline SVG. Each chart's `svg`
/// carries `data-rendered` = points drawn, the worker table `data-rendered`
/// = rows, so a headless browser can check what was drawn.
pub const DASHBOARD_HTML: &str = include_str!("dashboard.html");

#[cfg(test)]
mod tests {
    use super::*;

    fn status() -> proto::Status {
        proto::Status {
            algo: "ddpg".into(),
            scenario: "network-a".into(),
            episodes_completed: 7,
            learner_steps: 120,
            transitions_received: 210,
            gamma: 0.25,
            critic_loss: f64::NAN,
            workers: vec![proto::WorkerStatus {
                id: 3,
                name: "w\"1\\\n".into(),
                policy_lag: 2,
                last_seen_s: 0.5,
                ..Default::default()
            }],
            ..Default::default()
        }
    }

    #[test]
    fn metrics_have_help_type_and_escaped_labels() {
        let text = render_metrics(&status(), (21.0, 0.5, 12.0));
        assert!(text.contains("# TYPE greenwave_episodes_completed_total counter\n"));
        assert!(text.contains(
            "greenwave_transitions_received_total{algo=\"ddpg\",scenario=\"network-a\"} 210\n"
        ));
        assert!(text.contains("greenwave_gamma{algo=\"ddpg\",scenario=\"network-a\"} 0.25\n"));
        assert!(text.contains("greenwave_critic_loss{algo=\"ddpg\",scenario=\"network-a\"} NaN\n"));
        assert!(
            text.contains("greenwave_worker_policy_lag{worker=\"3\",name=\"w\\\"1\\\\\\n\"} 2\n")
        );
        assert!(text.contains(
            "greenwave_transitions_per_second{algo=\"ddpg\",scenario=\"network-a\"} 21\n"
        ));
        // Every sample line follows its HELP and TYPE lines.
        let mut declared = std::collections::HashSet::new();
        for line in text.lines() {
            if let Some(rest) = line.strip_prefix("# TYPE ") {
                declared.insert(rest.split(' ').next().unwrap().to_string());
            } else if !line.starts_with('#') {
                let name = line.split('{').next().unwrap();
                assert!(declared.contains(name), "{name} has no TYPE line");
            }
        }
    }

    #[test]
    fn rates_span_the_window_and_ignore_counters_going_back() {
        let t0 = Instant::now();
        let at = |s: u64| t0 + Duration::from_secs(s);
        let mut r = Rates::default();
        for k in 0..30u64 {
            r.push(Sample {
                at: at(k),
                transitions: 100 * k,
                episodes: k,
                updates: 10 * k,
            });
        }
        let now = Sample {
            at: at(30),
            transitions: 3000,
            episodes: 30,
            updates: 300,
        };
        let (t, e, u) = r.per_second(&now);
        assert!((t - 100.0).abs() < 1e-9, "{t}");
        assert!((e - 1.0).abs() < 1e-9 && (u - 10.0).abs() < 1e-9);
        assert!(r.samples.len() <= 12, "bounded: {}", r.samples.len());
        let back = Sample {
            transitions: 0,
            ..now
        };
        assert_eq!(r.per_second(&back).0, 0.0);
        assert_eq!(Rates::default().per_second(&now), (0.0, 0.0, 0.0));
    }

    #[test]
    fn episodes_query_is_checked() {
        let uri: Uri = "/api/episodes?from=12".parse().unwrap();
        assert_eq!(query_u64(&uri, "from"), Ok(Some(12)));
        let uri: Uri = "/api/episodes".parse().unwrap();
        assert_eq!(query_u64(&uri, "from"), Ok(None));
        let uri: Uri = "/api/episodes?from=-1".parse().unwrap();
        let e = query_u64(&uri, "from").unwrap_err();
        assert!(e.contains("from=-1") && e.contains("whole number"), "{e}");
    }
}
