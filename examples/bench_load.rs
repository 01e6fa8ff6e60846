//! Load test of the learner: 16 simulated workers join and stream
//! transition batches of network-a's dimensions (8 detectors, 2 actions) as
//! fast as the learner acknowledges them, for SECONDS (default 60), while
//! the learner trains DDPG on them. Meanwhile the learner's resident memory
//! is sampled every second and `GetStatus` is timed every 200 ms.
//!
//! At the end the workers' own acknowledged counts are compared with the
//! learner's `transitions_received`, and, after a SIGKILL and a restart on
//! the same state directory, with what the store holds: nothing
//! acknowledged may be lost. Prints figures; asserts only that nothing was lost.
//!
//!   cargo build --release && cargo run --release --example bench_load [-- SECONDS]
//!
//! Uses the `greenwave` binary next to this program (target/release).

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

use proto::learner_client::LearnerClient;
use proto::{JoinRequest, StatusRequest, Transition, TransitionBatch};
use rand::{Rng, SeedableRng};
use tokio_stream::StreamExt;

#[path = "support/mod.rs"]
mod support;

use support::start_learner;

const WORKERS: usize = 16;
const N_DETECTORS: usize = 8;
const N_ACTIONS: usize = 2;

/// Resident memory of a process in KiB, from /proc/PID/status.
fn rss_kib(pid: u32) -> Option<u64> {
    let text = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    text.lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
}

/// One simulated worker: joins, then streams batches until `deadline`;
/// returns the transitions the learner acknowledged as stored.
async fn worker(url: String, k: usize, deadline: Instant) -> u64 {
    let mut c = LearnerClient::connect(url)
        .await
        .expect("connect")
        .max_decoding_message_size(64 << 20);
    let reply = c
        .join(JoinRequest {
            name: format!("load-{k}"),
            previous_id: 0,
            ..Default::default()
        })
        .await
        .expect("join")
        .into_inner();
    let cfg = reply.config.expect("run config in JoinReply");
    assert_eq!(
        (cfg.n_detectors as usize, cfg.n_actions as usize),
        (N_DETECTORS, N_ACTIONS),
        "network-a's dimensions"
    );
    let id = reply.worker_id;
    let per_batch = cfg.batch_transitions.max(1) as usize;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(k as u64);
    let mut seq = 0u64;
    // Batches are made as the stream is polled: HTTP/2 flow control and the
    // learner's bounded ack channel decide how many are in flight.
    let batches = tokio_stream::iter(std::iter::from_fn(move || {
        if Instant::now() >= deadline {
            return None;
        }
        seq += 1;
        let transitions = (0..per_batch)
            .map(|_| {
                let state: Vec<f32> = (0..N_DETECTORS).map(|_| rng.gen_range(0.0..1.0)).collect();
                Transition {
                    next_state: state.iter().map(|x| (x * 0.9).min(1.0)).collect(),
                    state,
                    action: (0..N_ACTIONS).map(|_| rng.gen_range(-1.0..1.0)).collect(),
                    reward: (0..N_DETECTORS).map(|_| rng.gen_range(-0.1..0.1)).collect(),
                    done: false,
                    step: seq as u32,
                    baseline_state: Vec::new(),
                    baseline_next_state: Vec::new(),
                }
            })
            .collect();
        Some(TransitionBatch {
            worker_id: id,
            episode_id: 0,
            policy_version: 0,
            batch_seq: seq,
            transitions,
        })
    }));
    let mut acks = c
        .push_transitions(batches)
        .await
        .expect("PushTransitions")
        .into_inner();
    let mut acked = 0u64;
    while let Some(a) = acks.next().await {
        acked += u64::from(a.expect("ack").stored);
    }
    acked
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    sorted[((sorted.len() - 1) as f64 * p).round() as usize]
}

fn main() {
    let seconds: f64 = std::env::args()
        .nth(1)
        .map(|a| {
            a.parse()
                .unwrap_or_else(|_| panic!("SECONDS: expected a number, got {a}"))
        })
        .unwrap_or(60.0);
    let tmp = tempfile::tempdir().unwrap();
    let state = tmp.path().join("load");
    let (mut learner, url) = start_learner(&state, "127.0.0.1:0", &[]);
    let pid = learner.id();
    let rt = tokio::runtime::Runtime::new().unwrap();

    let done = Arc::new(AtomicBool::new(false));
    let rss = {
        let done = done.clone();
        std::thread::spawn(move || {
            let mut samples = Vec::new();
            while !done.load(Ordering::Relaxed) {
                if let Some(r) = rss_kib(pid) {
                    samples.push(r);
                }
                std::thread::sleep(Duration::from_secs(1));
            }
            samples
        })
    };
    let start = Instant::now();
    let deadline = start + Duration::from_secs_f64(seconds);
    let (acked, latencies) = rt.block_on(async {
        let probe = {
            let url = url.clone();
            let done = done.clone();
            tokio::spawn(async move {
                let mut c = LearnerClient::connect(url).await.expect("connect");
                let mut lat = Vec::new();
                let mut tick = tokio::time::interval(Duration::from_millis(200));
                while !done.load(Ordering::Relaxed) {
                    tick.tick().await;
                    let t = Instant::now();
                    c.get_status(StatusRequest::default())
                        .await
                        .expect("GetStatus");
                    lat.push(t.elapsed().as_secs_f64() * 1e3);
                }
                lat
            })
        };
        let tasks: Vec<_> = (0..WORKERS)
            .map(|k| tokio::spawn(worker(url.clone(), k, deadline)))
            .collect();
        let mut acked = Vec::new();
        for t in tasks {
            acked.push(t.await.expect("worker task"));
        }
        done.store(true, Ordering::Relaxed);
        (acked, probe.await.expect("status probe"))
    });
    let wall = start.elapsed().as_secs_f64();
    let rss = rss.join().expect("RSS sampler");
    let total: u64 = acked.iter().sum();

    let received = rt.block_on(async {
        let mut c = LearnerClient::connect(url.clone()).await.expect("connect");
        c.get_status(StatusRequest::default())
            .await
            .expect("GetStatus")
            .into_inner()
    });
    // SIGKILL: what was acknowledged must be on disk without a clean shutdown.
    learner.kill().expect("kill learner");
    learner.wait().expect("wait learner");
    let (mut again, url2) = start_learner(&state, "127.0.0.1:0", &[]);
    let restarted = rt.block_on(async {
        let mut c = LearnerClient::connect(url2).await.expect("connect");
        c.get_status(StatusRequest::default())
            .await
            .expect("GetStatus")
            .into_inner()
    });
    again.kill().expect("kill learner");
    again.wait().expect("wait learner");
    let store = learner::server::store::Store::open(&state).expect("open the store");
    let stored_total = store
        .transitions_acknowledged()
        .expect("acknowledged count");
    let capacity = learner::server::config::LearnerConfig::default()
        .ddpg
        .replay_capacity as u64;
    let stored_records = store
        .load_transitions(capacity as usize)
        .expect("stored transitions")
        .len() as u64;

    let mut lat = latencies;
    lat.sort_by(f64::total_cmp);
    let (rss0, rss_max) = (
        rss.first().copied().unwrap_or(0),
        rss.iter().copied().max().unwrap_or(0),
    );
    let rss_last = rss.last().copied().unwrap_or(0);
    println!(
        "load: {WORKERS} workers, {seconds} s, batches of the learner's batch_transitions, network-a dimensions ({N_DETECTORS} detectors, {N_ACTIONS} actions)"
    );
    println!(
        "  acknowledged {total} transitions in {wall:.1} s = {:.0}/s (per worker min {} max {})",
        total as f64 / wall,
        acked.iter().min().unwrap(),
        acked.iter().max().unwrap()
    );
    println!(
        "  learner: {} updates, policy v{}, replay {}",
        received.learner_steps, received.policy_version, received.replay_size
    );
    println!(
        "  learner RSS: first {:.1} MiB, max {:.1} MiB, last {:.1} MiB, growth {:+.1} MiB over the run ({} samples)",
        rss0 as f64 / 1024.0,
        rss_max as f64 / 1024.0,
        rss_last as f64 / 1024.0,
        (rss_last as f64 - rss0 as f64) / 1024.0,
        rss.len()
    );
    println!(
        "  GetStatus latency under load: p50 {:.2} ms, p99 {:.2} ms, max {:.2} ms ({} calls)",
        percentile(&lat, 0.5),
        percentile(&lat, 0.99),
        lat.last().copied().unwrap_or(f64::NAN),
        lat.len()
    );
    println!(
        "  workers acknowledged {total}; learner transitions_received {}; after kill -9 and restart {} (replay {}); store {} acknowledged, {} records (capacity {capacity})",
        received.transitions_received,
        restarted.transitions_received,
        restarted.replay_size,
        stored_total,
        stored_records
    );
    let lost = total.saturating_sub(stored_total.min(restarted.transitions_received));
    println!("  lost: {lost}");
    assert_eq!(
        received.transitions_received, total,
        "learner's count against the workers'"
    );
    assert_eq!(
        restarted.transitions_received, total,
        "count after the restart"
    );
    assert_eq!(stored_total, total, "store's acknowledged count");
    assert_eq!(
        stored_records,
        total.min(capacity),
        "transition records in the store"
    );
}
