//! End-to-end: every compared algorithm trains through the same learner and
//! worker processes, and a trained run's policy can be simulated and
//! exported afterwards.

use std::path::Path;
use std::process::Command;

fn exe() -> &'static str {
    env!("CARGO_BIN_EXE_greenwave")
}

/// `greenwave train --json` on network-a; returns the final status.
fn train(algo: &str, state: &Path, episodes: u64) -> serde_json::Value {
    let out = Command::new(exe())
        .args([
            "train",
            "--scenario",
            "network-a",
            "--algo",
            algo,
            "--workers",
            "1",
        ])
        .args(["--episodes", &episodes.to_string(), "--json", "--state-dir"])
        .arg(state)
        .output()
        .expect("greenwave runs");
    assert!(
        out.status.success(),
        "train --algo {algo}: {}\n{}",
        String::from_utf8_lossy(&out.stderr),
        String::from_utf8_lossy(&out.stdout)
    );
    serde_json::from_slice(&out.stdout).unwrap_or_else(|e| {
        panic!(
            "train --algo {algo}: status is not JSON ({e}): {}",
            String::from_utf8_lossy(&out.stdout)
        )
    })
}

fn u(v: &serde_json::Value, k: &str) -> u64 {
    v[k].as_u64()
        .unwrap_or_else(|| panic!("status has no integer '{k}': {v}"))
}

fn simulate_policy(state: &Path, seed: u64) -> serde_json::Value {
    let out = Command::new(exe())
        .args(["simulate", "--scenario", "network-a", "--json", "--seed"])
        .arg(seed.to_string())
        .arg("--controller")
        .arg(format!("policy:{}", state.display()))
        .output()
        .expect("greenwave runs");
    assert!(
        out.status.success(),
        "simulate: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("simulate --json prints JSON")
}

#[test]
fn every_algorithm_trains_through_learner_and_workers() {
    let dir = tempfile::tempdir().unwrap();
    for algo in ["qlearning", "random", "fixed", "webster"] {
        let state = dir.path().join(algo);
        let s = train(algo, &state, 6);
        assert_eq!(s["algo"], algo);
        assert_eq!(s["finished"], true, "{s}");
        assert_eq!(u(&s, "episodes_completed"), 6, "{s}");
        assert_eq!(u(&s, "transitions_received"), 6 * 30, "{s}");
        assert_eq!(u(&s, "transitions_rejected"), 0, "{s}");
        match algo {
            // Every transition learned from exactly once.
            "qlearning" => {
                assert_eq!(u(&s, "learner_steps"), 180, "{s}");
                assert!(
                    u(&s, "policy_version") > 1,
                    "new tables were published: {s}"
                );
            }
            _ => assert_eq!(u(&s, "learner_steps"), 0, "{algo} never updates: {s}"),
        }
        let reward = s["recent_avg_reward"].as_f64().unwrap();
        let delay = s["recent_delay_change_pct"].as_f64().unwrap();
        if algo == "fixed" {
            assert_eq!(reward, 0.0, "{s}");
            assert_eq!(delay, 0.0, "{s}");
        } else if algo != "qlearning" {
            // They change the timings on evaluation episodes too (a barely
            // trained Q-table may still choose ratio 1.0 everywhere).
            assert_ne!(delay, 0.0, "{algo}: {s}");
        }
        // The trained run replays outside training, deterministically per seed.
        let a = simulate_policy(&state, 1_000_000);
        let b = simulate_policy(&state, 1_000_000);
        assert_eq!(a["algo"], algo);
        assert_eq!(a["steps"], 30);
        assert_eq!(a["agent"], b["agent"]);
        if algo == "fixed" {
            assert_eq!(a["agent"], a["baseline"]);
            assert_eq!(a["delay_change_pct"], 0.0);
            assert_eq!(a["avg_reward"], 0.0);
        }
    }
}

#[test]
fn a_ddpg_run_exports_and_replays() {
    let dir = tempfile::tempdir().unwrap();
    let state = dir.path().join("ddpg");
    let s = train("ddpg", &state, 2);
    assert_eq!(s["finished"], true, "{s}");
    let out = dir.path().join("actor.safetensors");
    let run = Command::new(exe())
        .args(["export", "--state-dir"])
        .arg(&state)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let meta: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.path().join("actor.json")).unwrap()).unwrap();
    assert_eq!(meta["inputs"].as_array().unwrap().len(), 8);
    assert_eq!(meta["outputs"].as_array().unwrap().len(), 2);
    assert_eq!(meta["outputs"][1]["tl"], "C");
    assert!(std::fs::metadata(&out).unwrap().len() > 100);
    let r = simulate_policy(&state, 3);
    assert_eq!(r["algo"], "ddpg");
    // Export refuses what it cannot write.
    let other = dir.path().join("fixed");
    train("fixed", &other, 1);
    let run = Command::new(exe())
        .args(["export", "--state-dir"])
        .arg(&other)
        .arg("--out")
        .arg(dir.path().join("x.safetensors"))
        .output()
        .unwrap();
    assert!(!run.status.success());
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(err.contains("fixed run") && err.contains("DDPG"), "{err}");
}
