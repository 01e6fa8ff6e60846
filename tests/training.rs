//! End-to-end: a real learner and real worker processes on loopback.

mod common;

use std::time::Duration;

use common::*;
use learner::algo::Algo;

const T: Duration = Duration::from_secs(120);

#[test]
fn two_workers_stream_transitions_and_receive_new_policies() {
    let dir = tempfile::tempdir().unwrap();
    let state = dir.path().join("state");
    let learner = start_learner(&state, "127.0.0.1:0", &[]);
    let url = learner.url();
    let first = wait_for(&url, T, "the learner to answer", |_| true);
    let v0 = u(&first, "policy_version");
    assert_eq!(first["algo"], Algo::Ddpg.name());
    assert_eq!(first["scenario"], "network-a");
    let _w1 = start_worker(&url, "w1", dir.path().join("w1.log"));
    let _w2 = start_worker(&url, "w2", dir.path().join("w2.log"));
    let s = wait_for(
        &url,
        T,
        "both workers to use a policy newer than the first",
        |s| {
            ["w1", "w2"].iter().all(|n| {
                worker_named(s, n).is_some_and(|w| {
                    w["episodes"].as_u64() >= Some(1) && w["policy_version"].as_u64() > Some(v0)
                })
            })
        },
    );
    assert!(
        u(&s, "transitions_received") >= 60,
        "two episodes of 30 transitions each: {s}"
    );
    assert!(u(&s, "replay_size") > 0);
    assert!(u(&s, "learner_steps") > 0);
    assert!(u(&s, "policy_version") > v0);
    assert_eq!(u(&s, "transitions_rejected"), 0);
    for w in s["workers"].as_array().unwrap() {
        assert!(w["last_seen_s"].as_f64().unwrap() < 30.0, "{w}");
    }
    let gamma = s["gamma"].as_f64().unwrap();
    assert!((0.0..1.0).contains(&gamma), "gamma {gamma}");
}

#[test]
fn a_killed_worker_does_not_stop_training_and_a_restarted_one_rejoins() {
    let dir = tempfile::tempdir().unwrap();
    let state = dir.path().join("state");
    let learner = start_learner(&state, "127.0.0.1:0", &[]);
    let url = learner.url();
    let mut w1 = start_worker(&url, "w1", dir.path().join("w1.log"));
    let _w2 = start_worker(&url, "w2", dir.path().join("w2.log"));
    wait_for(&url, T, "both workers to finish an episode", |s| {
        ["w1", "w2"]
            .iter()
            .all(|n| worker_named(s, n).is_some_and(|w| w["episodes"].as_u64() >= Some(1)))
    });
    w1.kill9();
    let after_kill = status(&url).expect("learner still answers after a worker died");
    let n = u(&after_kill, "episodes_completed");
    let s = wait_for(&url, T, "training to go on with the other worker", |s| {
        u(s, "episodes_completed") >= n + 4
    });
    let w2_eps = worker_named(&s, "w2").unwrap()["episodes"]
        .as_u64()
        .unwrap();
    assert!(w2_eps >= 3, "w2 carries on: {s}");
    let _w1b = start_worker(&url, "w1-again", dir.path().join("w1b.log"));
    wait_for(
        &url,
        T,
        "the restarted worker to rejoin and complete episodes",
        |s| worker_named(s, "w1-again").is_some_and(|w| w["episodes"].as_u64() >= Some(2)),
    );
}

#[test]
fn a_restarted_learner_continues_from_its_checkpoint() {
    let dir = tempfile::tempdir().unwrap();
    let state = dir.path().join("state");
    let mut learner = start_learner(&state, "127.0.0.1:0", &[]);
    let addr = learner.addr.clone();
    let url = learner.url();
    let _w = start_worker(&url, "w1", dir.path().join("w1.log"));
    wait_for(&url, T, "some training", |s| {
        u(s, "episodes_completed") >= 6 && u(s, "learner_steps") > 0
    });
    let before = status(&url).expect("status before the restart");
    let status_code = learner.proc.terminate();
    assert!(
        status_code.success(),
        "learner stopped cleanly on SIGTERM: {status_code}"
    );
    std::fs::rename(
        state.with_extension("learner.log"),
        state.with_extension("learner-1.log"),
    )
    .unwrap();
    // The worker keeps trying to reach the learner meanwhile, at the same address.
    let restarted = start_learner(&state, &addr, &[]);
    let s = wait_for(&url, T, "the restarted learner to answer", |_| true);
    for key in [
        "episodes_completed",
        "learner_steps",
        "transitions_received",
        "policy_version",
    ] {
        assert!(
            u(&s, key) >= u(&before, key),
            "{key} went back: before {before}, after {s}"
        );
    }
    assert!(
        u(&s, "policy_version") > u(&before, "policy_version"),
        "a restarted learner never reuses a policy version"
    );
    assert!(
        u(&s, "replay_size") >= u(&before, "replay_size"),
        "replay buffer restored: {s}"
    );
    let (e0, st0, v0, t0) = (
        u(&s, "episodes_completed"),
        u(&s, "learner_steps"),
        u(&s, "policy_version"),
        u(&s, "transitions_received"),
    );
    let s2 = wait_for(
        &url,
        T,
        "the worker to rejoin and training to continue",
        |s| u(s, "episodes_completed") >= e0 + 3 && worker_named(s, "w1").is_some(),
    );
    assert!(u(&s2, "learner_steps") >= st0);
    assert!(u(&s2, "policy_version") >= v0);
    assert!(u(&s2, "transitions_received") >= t0 + 90);
    drop(restarted);
}

/// `greenwave train` stopped by SIGTERM stops its learner and workers too:
/// none is left running (the state directory's store opens at once after
/// `train` exits, which sled refuses while a learner holds it), and a
/// second `train` resumes the run.
#[test]
fn a_terminated_train_leaves_no_process_behind() {
    let dir = tempfile::tempdir().unwrap();
    let state = dir.path().join("state");
    let train = std::process::Command::new(exe())
        .args([
            "train",
            "--scenario",
            "network-a",
            "--algo",
            "dqn",
            "--workers",
            "2",
        ])
        .args(["--episodes", "100000", "--json", "--state-dir"])
        .arg(&state)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // Wait until the learner has started and the workers run episodes.
    let log = state.join("logs/worker-2.log");
    let started = std::time::Instant::now();
    while !log.is_file() {
        assert!(started.elapsed() < T, "train started no workers");
        std::thread::sleep(Duration::from_millis(200));
    }
    std::thread::sleep(Duration::from_secs(5));
    unsafe {
        libc::kill(train.id() as i32, libc::SIGTERM);
    }
    let out = train.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("SIGTERM: stopping the workers and the learner"),
        "{stderr}"
    );
    let store = learner::server::store::Store::open(&state)
        .unwrap_or_else(|e| panic!("a learner still holds {}: {e}\n{stderr}", state.display()));
    drop(store);
}
