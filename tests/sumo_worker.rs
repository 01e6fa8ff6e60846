//! Training on the SUMO backend: a SUMO process killed mid-episode gives a
//! clear error in the worker's log, the episode is run again, and the
//! worker keeps training.

mod common;

use std::time::{Duration, Instant};

use common::*;

fn sumo_available() -> bool {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    std::env::var_os("SUMO_BINARY").is_some() || root.join(".venv/bin/sumo").exists()
}

/// SUMO processes whose parent is `pid`.
fn sumo_children(pid: u32) -> Vec<u32> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir("/proc").unwrap().flatten() {
        let Ok(child) = entry.file_name().to_string_lossy().parse::<u32>() else {
            continue;
        };
        let Ok(stat) = std::fs::read_to_string(format!("/proc/{child}/stat")) else {
            continue;
        };
        // pid (comm) state ppid ...
        let Some(close) = stat.rfind(')') else {
            continue;
        };
        let comm = &stat[stat.find('(').unwrap_or(0) + 1..close];
        let ppid: u32 = stat[close + 2..]
            .split_whitespace()
            .nth(1)
            .and_then(|p| p.parse().ok())
            .unwrap_or(0);
        if ppid == pid && comm.contains("sumo") {
            out.push(child);
        }
    }
    out
}

#[test]
fn a_killed_sumo_is_retried_and_the_worker_keeps_training() {
    if !sumo_available() {
        assert!(
            !in_ci(),
            "CI=true but SUMO is missing: run scripts/setup-sumo"
        );
        eprintln!("skipping: SUMO not found (run scripts/setup-sumo)");
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let learner = start_learner(
        &dir.path().join("state"),
        "127.0.0.1:0",
        &["--backend", "sumo"],
    );
    let url = learner.url();
    let log = dir.path().join("w.log");
    let mut w = start_worker(&url, "sumo-worker", log.clone());
    let pid = w.child.id();

    // Wait until the worker runs its two SUMO simulations, then kill one.
    let start = Instant::now();
    let victim = loop {
        if let Some(&p) = sumo_children(pid).first() {
            break p;
        }
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "the worker never started SUMO; see {}",
            log.display()
        );
        std::thread::sleep(Duration::from_millis(50));
    };
    std::thread::sleep(Duration::from_millis(300));
    unsafe {
        libc::kill(victim as i32, libc::SIGKILL);
    }

    let s = wait_for(
        &url,
        Duration::from_secs(180),
        "the worker to complete episodes after SUMO died",
        |s| worker_named(s, "sumo-worker").is_some_and(|w| w["episodes"].as_u64() >= Some(1)),
    );
    assert!(w.running(), "the worker survived SUMO's death: {s}");
    let text = std::fs::read_to_string(&log).unwrap();
    assert!(
        text.contains("episode failed; running it again"),
        "the worker retried the episode:\n{text}"
    );
    assert!(text.contains("SUMO"), "the error names SUMO:\n{text}");
    for p in sumo_children(pid) {
        assert_ne!(p, victim);
    }
}

/// `train --eval-backend sumo`: the explore episodes run on the built-in
/// engine, the evaluation episodes (which judge the kept best) on one more
/// worker that runs SUMO, real processes on loopback; the status says which
/// backend judges, and a worker on a backend the run does not use is refused.
#[test]
fn evaluation_episodes_run_in_sumo_on_their_own_worker() {
    if !sumo_available() {
        assert!(
            !in_ci(),
            "CI=true but SUMO is missing: run scripts/setup-sumo"
        );
        eprintln!("skipping: SUMO is not installed (scripts/setup-sumo)");
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let state = dir.path().join("state");
    let out = std::process::Command::new(exe())
        .args([
            "train",
            "--scenario",
            "network-a",
            "--algo",
            "dqn",
            "--workers",
            "1",
        ])
        .args([
            "--episodes",
            "10",
            "--eval-every",
            "5",
            "--eval-backend",
            "sumo",
            "--json",
        ])
        .arg("--state-dir")
        .arg(&state)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    let s: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(s["eval_backend"], "sumo", "{s}");
    assert_eq!(u(&s, "episodes_completed"), 10, "{s}");
    assert_eq!(u(&s, "evaluations_completed"), 2, "{s}");
    let workers = s["workers"].as_array().unwrap();
    let by = |b: &str| -> Vec<&serde_json::Value> {
        workers.iter().filter(|w| w["backend"] == b).collect()
    };
    assert_eq!(by("sumo").len(), 1, "{s}");
    assert_eq!(by("sumo")[0]["episodes"], 2, "the evaluations: {s}");
    assert_eq!(by("micro").len(), 1, "{s}");
    assert_eq!(by("micro")[0]["episodes"], 8, "the explore episodes: {s}");

    // A worker that asks for a backend the run does not use is refused.
    let learner = start_learner(&dir.path().join("other"), "127.0.0.1:0", &[]);
    let w = std::process::Command::new(exe())
        .args([
            "worker",
            "--learner",
            &learner.url(),
            "--backend",
            "sumo",
            "--give-up-after-s",
            "5",
        ])
        .output()
        .unwrap();
    let werr = String::from_utf8_lossy(&w.stderr);
    assert!(!w.status.success(), "{werr}");
    assert!(
        werr.contains("backend 'sumo'") && werr.contains("run 'micro'"),
        "{werr}"
    );
}
