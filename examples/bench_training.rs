//! Training benchmarks: learning on network-a, episodes per second with 1
//! and 2 workers, and transitions ingested per second over gRPC from several
//! concurrent streams. Prints figures; asserts nothing about time.
//!
//!   cargo build --release && cargo run --release --example bench_training [-- EPISODES | ingest]
//!
//! Uses the `greenwave` binary next to this program (target/release).
//! `GW_INGEST_CONFIG=FILE` passes a learner TOML to the ingest runs (e.g.
//! `max_updates_per_transition = 0.0` to measure ingest without training).

use std::path::Path;
use std::process::Command;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

use proto::learner_client::LearnerClient;
use proto::{JoinRequest, Transition, TransitionBatch};
use tokio_stream::StreamExt;

#[path = "support/mod.rs"]
mod support;

use support::{greenwave, start_learner};

fn train(scenario: &str, workers: usize, episodes: u64, dir: &Path) -> (f64, serde_json::Value) {
    let start = Instant::now();
    let out = Command::new(greenwave())
        .args([
            "train",
            "--scenario",
            scenario,
            "--workers",
            &workers.to_string(),
        ])
        .args(["--episodes", &episodes.to_string(), "--json", "--state-dir"])
        .arg(dir)
        .output()
        .expect("run greenwave train");
    assert!(
        out.status.success(),
        "train failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    (
        start.elapsed().as_secs_f64(),
        serde_json::from_slice(&out.stdout).expect("status JSON"),
    )
}

fn learning(episodes: u64) {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("learning");
    let (wall, status) = train("network-a", 2, episodes, &dir);
    let history = learner::store::read_history(&dir).expect("history");
    let evals: Vec<_> = history.iter().filter(|r| !r.explore).collect();
    println!("learning: DDPG on network-a, {episodes} episodes, 2 workers: {wall:.1} s wall");
    let first_good = evals
        .iter()
        .find(|r| r.avg_reward > 0.0 && r.delay_change_pct < 0.0);
    match first_good {
        Some(r) => println!(
            "  first evaluation with positive reward and lower delay: episode {} after {:.1} s (reward {:+.5}, delay {:+.1} %)",
            r.episode_id, r.completed_at_s, r.avg_reward, r.delay_change_pct
        ),
        None => println!("  no evaluation reached a positive reward with a lower delay"),
    }
    // A fresh actor drives the scenario's own timings (≈0 %), so the time to
    // a real gain is what shows learning.
    for target in [10.0, 15.0] {
        match evals.iter().find(|r| r.avg_reward > 0.0 && r.delay_change_pct <= -target) {
            Some(r) => println!(
                "  first evaluation at ≥ {target} % lower delay: episode {} after {:.1} s (delay {:+.1} %)",
                r.episode_id, r.completed_at_s, r.delay_change_pct
            ),
            None => println!("  no evaluation reached {target} % lower delay"),
        }
    }
    let last: Vec<_> = evals.iter().rev().take(10).collect();
    let n = last.len().max(1) as f64;
    let mean_d = last.iter().map(|r| r.delay_change_pct).sum::<f64>() / n;
    let sd_d = (last
        .iter()
        .map(|r| (r.delay_change_pct - mean_d).powi(2))
        .sum::<f64>()
        / n)
        .sqrt();
    let mean_r = last.iter().map(|r| r.avg_reward).sum::<f64>() / n;
    let agent = last.iter().map(|r| r.agent.mean_delay_s).sum::<f64>() / n;
    let base = last.iter().map(|r| r.baseline.mean_delay_s).sum::<f64>() / n;
    println!(
        "  last {} evaluations: reward {mean_r:+.5}, mean delay {agent:.1} s vs baseline {base:.1} s, change {mean_d:+.1} % (sd {sd_d:.1})",
        last.len()
    );
    println!(
        "  learner updates {}, policy versions {}",
        status["learner_steps"], status["policy_version"]
    );
    let (split, best) = best_constant_split("network-a", &eval_seeds(&evals));
    println!(
        "  reference: the best constant split on the same evaluation seeds ({:.0} % of the controlled cycle to phase 1, every step) gives {best:+.1} %; DDPG reaches {:.0} % of that reduction",
        split * 100.0,
        100.0 * mean_d / best
    );
    let candidates = lookahead_shares(split);
    let bound = lookahead_bound("network-a", &eval_seeds(&evals), split, &candidates);
    println!(
        "  upper bound: a clairvoyant controller (every episode step it forks the simulation, tries phase-1 shares from {:.0} to {:.0} % for that step followed by the constant split, and keeps the best) gives {bound:+.1} %; it sees the future randomness, so a controller that only reads the detectors can expect less",
        candidates[0] * 100.0,
        candidates[candidates.len() - 1] * 100.0
    );
}

/// The phase-1 shares the look-ahead tries: `split` ± 15 points in steps of 5.
fn lookahead_shares(split: f64) -> Vec<f64> {
    (-3..=3).map(|k| split + 0.05 * f64::from(k)).collect()
}

/// A clairvoyant reference for adapting within the hour: one-step
/// look-ahead over the constant split `split`, with perfect knowledge of the
/// future (each candidate is tried on a fork of the same run, random state
/// included). Returns the delay change in % over `seeds` (ratio of sums, as
/// for the constant split).
fn lookahead_bound(scenario: &str, seeds: &[u64], split: f64, candidates: &[f64]) -> f64 {
    use worker::backend::Simulation;
    use worker::micro::MicroSim;

    let (sc, layout) = builtin(scenario);
    let set = |sim: &mut MicroSim, share: f64| {
        for (tl, d) in layout.tls.iter().zip(layout.adjust(&[share, 1.0 - share])) {
            sim.set_phase_durations(tl.tl_index, &d).expect("durations");
        }
    };
    let (end, step) = (sc.config.end, sc.config.episode_step);
    let (mut agent, mut base) = (0.0, 0.0);
    for &seed in seeds {
        let mut b = MicroSim::new(&sc, seed).expect("engine");
        b.advance_to(end).expect("baseline run");
        base += b.summary().expect("summary").mean_delay_s;
        let mut sim = MicroSim::new(&sc, seed).expect("engine");
        let mut t = sc.config.begin;
        while t < end - 1e-9 {
            let next = (t + step).min(end);
            let mut best = (f64::INFINITY, split);
            for &share in candidates {
                let mut fork = sim.clone();
                set(&mut fork, share);
                fork.advance_to(next).expect("fork step");
                set(&mut fork, split);
                fork.advance_to(end).expect("fork run");
                let d = fork.summary().expect("summary").mean_delay_s;
                if d < best.0 {
                    best = (d, share);
                }
            }
            set(&mut sim, best.1);
            sim.advance_to(next).expect("step");
            t = next;
        }
        agent += sim.summary().expect("summary").mean_delay_s;
    }
    100.0 * (agent / base - 1.0)
}

/// A built-in scenario and its phase layout.
fn builtin(scenario: &str) -> (common::model::Scenario, common::phase::PhaseLayout) {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("scenarios")
        .join(scenario);
    let sc = common::scenario::load(&dir).expect("built-in scenario");
    let layout = common::phase::PhaseLayout::from_scenario(&sc);
    (sc, layout)
}

/// The evaluation seeds that occur in a run's history.
fn eval_seeds(evals: &[&learner::store::EpisodeRecord]) -> Vec<u64> {
    let mut seeds: Vec<u64> = evals.iter().map(|r| r.seed).collect();
    seeds.sort_unstable();
    seeds.dedup();
    seeds
}

/// Ceiling of non-adaptive control under the cycle-keeping phase
/// adjustment: the same factors every episode step, searched over a grid of
/// splits on a two-phase scenario. Returns (split, delay change in %).
fn best_constant_split(scenario: &str, seeds: &[u64]) -> (f64, f64) {
    use worker::episode::{run_paired, Action, Controller, StepInput};

    struct Constant {
        factors: Vec<f64>,
        durations: Vec<Vec<f64>>,
    }
    impl Controller for Constant {
        fn begin_episode(&mut self, _seed: u64, _explore: bool) {}
        fn act(&mut self, _input: &StepInput<'_>) -> Action {
            Action {
                values: self.factors.iter().map(|f| *f as f32).collect(),
                durations: Some(self.durations.clone()),
                policy_version: 0,
            }
        }
    }

    let (sc, layout) = builtin(scenario);
    assert_eq!(layout.n_actions(), 2, "{scenario}: a two-phase scenario");
    let mut best = (0.5, f64::INFINITY);
    for i in 0..=40 {
        let split = 0.3 + 0.01 * i as f64;
        let factors = vec![split, 1.0 - split];
        let mut c = Constant {
            durations: layout.adjust(&factors),
            factors,
        };
        let (mut agent, mut base) = (0.0, 0.0);
        for &seed in seeds {
            let mut a = worker::micro::MicroSim::new(&sc, seed).expect("engine");
            let mut b = worker::micro::MicroSim::new(&sc, seed).expect("engine");
            let o = run_paired(
                &sc,
                &layout,
                &mut a,
                &mut b,
                &mut c,
                seed,
                false,
                &mut |_| {},
            )
            .expect("episode");
            agent += o.agent.mean_delay_s;
            base += o.baseline.mean_delay_s;
        }
        let change = 100.0 * (agent / base - 1.0);
        if change < best.1 {
            best = (split, change);
        }
    }
    best
}

fn episode_rate(episodes: u64) {
    for workers in [1, 2] {
        let tmp = tempfile::tempdir().unwrap();
        let (wall, _) = train("network-a", workers, episodes, &tmp.path().join("rate"));
        println!(
            "episodes/s on network-a with {workers} worker(s): {:.1} ({episodes} episodes in {wall:.1} s, learner start-up included)",
            episodes as f64 / wall
        );
    }
}

fn ingest(streams: usize, seconds: f64) {
    let tmp = tempfile::tempdir().unwrap();
    let config: Vec<String> = std::env::var("GW_INGEST_CONFIG")
        .map(|c| vec!["--config".to_string(), c])
        .unwrap_or_default();
    let (mut learner, url) = start_learner(&tmp.path().join("ingest"), "127.0.0.1:0", &config);
    let acked = Arc::new(AtomicU64::new(0));
    let rt = tokio::runtime::Runtime::new().unwrap();
    let batch_size = 256;
    let start = Instant::now();
    rt.block_on(async {
        let mut tasks = Vec::new();
        for k in 0..streams {
            let url = url.clone();
            let acked = acked.clone();
            tasks.push(tokio::spawn(async move {
                let mut c = LearnerClient::connect(url).await.unwrap();
                let id = c
                    .join(JoinRequest {
                        name: format!("load-{k}"),
                        previous_id: 0,
                    })
                    .await
                    .unwrap()
                    .into_inner()
                    .worker_id;
                let t = Transition {
                    state: vec![0.5; 8],
                    action: vec![1.0; 2],
                    reward: vec![0.01; 8],
                    next_state: vec![0.5; 8],
                    done: false,
                    step: 0,
                    baseline_state: vec![0.5; 8],
                    baseline_next_state: vec![0.5; 8],
                };
                let deadline = Instant::now() + Duration::from_secs_f64(seconds);
                let batches = async_stream_batches(id, t, batch_size, deadline);
                let mut acks = c.push_transitions(batches).await.unwrap().into_inner();
                while let Some(a) = acks.next().await {
                    acked.fetch_add(u64::from(a.unwrap().stored), Ordering::Relaxed);
                }
            }));
        }
        for t in tasks {
            t.await.unwrap();
        }
    });
    let wall = start.elapsed().as_secs_f64();
    let n = acked.load(Ordering::Relaxed);
    println!(
        "ingest: {streams} concurrent streams, batches of {batch_size}: {n} transitions acknowledged (stored and flushed) in {wall:.1} s = {:.0}/s",
        n as f64 / wall
    );
    let _ = learner.kill();
    let _ = learner.wait();
}

/// Batches until the deadline; HTTP/2 flow control bounds what is in flight.
fn async_stream_batches(
    worker_id: u64,
    t: Transition,
    n: usize,
    deadline: Instant,
) -> impl tokio_stream::Stream<Item = TransitionBatch> {
    let mut seq = 0u64;
    tokio_stream::iter(std::iter::from_fn(move || {
        if Instant::now() >= deadline {
            return None;
        }
        seq += 1;
        Some(TransitionBatch {
            worker_id,
            episode_id: 0,
            policy_version: 0,
            batch_seq: seq,
            transitions: vec![t.clone(); n],
        })
    }))
}

fn main() {
    let arg = std::env::args().nth(1).unwrap_or_default();
    if arg != "ingest" {
        learning(arg.parse().unwrap_or(300));
        episode_rate(100);
    }
    for streams in [1, 4, 8] {
        ingest(streams, 5.0);
    }
}
