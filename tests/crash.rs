//! Crash loop: a learner training with two real workers is killed with
//! SIGKILL at random moments and restarted on the same state directory and
//! port, again and again. What the design promises across such a crash:
//!
//! - every acknowledged transition survives (a batch is flushed before its
//!   ack), so the acknowledged count never goes below the highest seen;
//! - every acknowledged episode survives (flushed before its ack);
//! - a restarted learner never reuses a policy version;
//! - the last checkpoint loads and training goes on, the workers rejoining.
//!
//! Not promised: `learner_steps` goes back to the last checkpoint, since
//! updates between checkpoints are recomputed rather than persisted.

mod common;

use std::time::{Duration, Instant};

use common::*;
use proto::learner_client::LearnerClient;
use proto::StatusRequest;
use rand::{Rng, SeedableRng};

const T: Duration = Duration::from_secs(180);
const KILLS: usize = 6;

/// The highest values seen of what must never go back.
#[derive(Debug, Default, Clone, Copy)]
struct Seen {
    acknowledged: u64,
    episodes: u64,
    policy_version: u64,
}

/// Polls `GetStatus` every ~50 ms for `period`, checking that nothing goes
/// back within this process and keeping the highest values seen.
fn watch(rt: &tokio::runtime::Runtime, url: &str, period: Duration, seen: &mut Seen) {
    let end = Instant::now() + period;
    rt.block_on(async {
        let mut client = None;
        while Instant::now() < end {
            if client.is_none() {
                client = LearnerClient::connect(url.to_string()).await.ok();
            }
            if let Some(c) = client.as_mut() {
                match c.get_status(StatusRequest::default()).await {
                    Ok(s) => {
                        let s = s.into_inner();
                        assert!(
                            s.transitions_received >= seen.acknowledged
                                && s.episodes_completed >= seen.episodes
                                && s.policy_version >= seen.policy_version,
                            "a counter went back while running: seen {seen:?}, now {s:?}"
                        );
                        seen.acknowledged = s.transitions_received;
                        seen.episodes = s.episodes_completed;
                        seen.policy_version = s.policy_version;
                    }
                    Err(_) => client = None,
                }
            }
            tokio::time::sleep(Duration::from_millis(50)).await;
        }
    });
}

#[test]
fn kill_9_at_random_moments_loses_nothing_acknowledged() {
    let dir = tempfile::tempdir().unwrap();
    let state = dir.path().join("state");
    // Checkpoints every half second, so that kills land before, during and
    // after checkpoint writes.
    let config = dir.path().join("learner.toml");
    std::fs::write(&config, "checkpoint_every_s = 0.5\n").unwrap();
    let config = config.to_str().unwrap().to_string();
    let args = ["--config", config.as_str()];
    let mut learner = start_learner(&state, "127.0.0.1:0", &args);
    let addr = learner.addr.clone();
    let url = learner.url();
    let _w1 = start_worker(&url, "w1", dir.path().join("w1.log"));
    let _w2 = start_worker(&url, "w2", dir.path().join("w2.log"));
    wait_for(&url, T, "both workers to complete an episode", |s| {
        ["w1", "w2"]
            .iter()
            .all(|n| worker_named(s, n).is_some_and(|w| w["episodes"].as_u64() >= Some(1)))
    });
    let capacity = learner::server::config::LearnerConfig::default()
        .ddpg
        .replay_capacity as u64;
    let rt = tokio::runtime::Runtime::new().unwrap();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0x6b11);
    let mut seen = Seen::default();
    for kill in 0..KILLS {
        let wait = Duration::from_secs_f64(rng.gen_range(0.3..1.5));
        watch(&rt, &url, wait, &mut seen);
        learner.proc.kill9();
        let log = state.with_extension("learner.log");
        let _ = std::fs::rename(&log, state.with_extension(format!("learner-{kill}.log")));
        // Coming up at all means the store and the last checkpoint loaded.
        learner = start_learner(&state, &addr, &args);
        let s = wait_for(&url, T, "the restarted learner to answer", |_| true);
        let after = |k| u(&s, k);
        assert!(
            after("transitions_received") >= seen.acknowledged,
            "kill {kill}: acknowledged transitions lost: seen {seen:?}, after restart {s}"
        );
        assert!(
            after("replay_size") >= seen.acknowledged.min(capacity),
            "kill {kill}: the replay buffer lost acknowledged transitions: seen {seen:?}, after {s}"
        );
        assert!(
            after("episodes_completed") >= seen.episodes,
            "kill {kill}: recorded episodes lost: seen {seen:?}, after {s}"
        );
        assert!(
            after("policy_version") > seen.policy_version,
            "kill {kill}: a restarted learner must not reuse a policy version: seen {seen:?}, after {s}"
        );
        eprintln!(
            "kill {kill} after {:.2} s: seen {seen:?}; restarted with {} acknowledged, {} episodes, policy v{}, {} updates",
            wait.as_secs_f64(),
            after("transitions_received"),
            after("episodes_completed"),
            after("policy_version"),
            after("learner_steps")
        );
        seen.acknowledged = after("transitions_received");
        seen.episodes = after("episodes_completed");
        seen.policy_version = after("policy_version");
    }
    let (e0, t0) = (seen.episodes, seen.acknowledged);
    let s = wait_for(
        &url,
        T,
        "both workers to rejoin the last learner and training to go on",
        |s| {
            u(s, "episodes_completed") >= e0 + 4
                && ["w1", "w2"]
                    .iter()
                    .all(|n| worker_named(s, n).is_some_and(|w| w["episodes"].as_u64() >= Some(1)))
        },
    );
    assert!(u(&s, "transitions_received") > t0, "{s}");
    assert_eq!(u(&s, "transitions_rejected"), 0, "{s}");
    drop(learner);
}
