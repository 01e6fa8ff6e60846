//! End-to-end: every compared algorithm trains through the same learner and
//! worker processes, and a trained run's policy can be simulated and
//! exported afterwards.

use std::path::Path;
use std::process::Command;

use learner::algo::Algo;

fn exe() -> &'static str {
    env!("CARGO_BIN_EXE_greenwave")
}

/// `greenwave train --json` on network-a; returns the final status.
fn train(algo: Algo, state: &Path, episodes: u64) -> serde_json::Value {
    train_with(algo, state, episodes, &[])
}

fn train_with(algo: Algo, state: &Path, episodes: u64, extra: &[&str]) -> serde_json::Value {
    train_on("network-a", algo, state, episodes, extra)
}

/// `greenwave train --json` on `scenario` with one worker; returns the final status.
fn train_on(
    scenario: &str,
    algo: Algo,
    state: &Path,
    episodes: u64,
    extra: &[&str],
) -> serde_json::Value {
    let out = Command::new(exe())
        .args([
            "train",
            "--scenario",
            scenario,
            "--algo",
            algo.name(),
            "--workers",
            "1",
        ])
        .args(["--episodes", &episodes.to_string(), "--json"])
        .args(extra)
        .arg("--state-dir")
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
    simulate_controller(&format!("policy:{}", state.display()), seed)
}

fn simulate_controller(controller: &str, seed: u64) -> serde_json::Value {
    simulate(&[
        "--scenario",
        "network-a",
        "--seed",
        &seed.to_string(),
        "--controller",
        controller,
        "--json",
    ])
}

/// `greenwave simulate ARGS` must succeed; its output, as JSON when ARGS
/// hold `--json` (else as a string value).
fn simulate(args: &[&str]) -> serde_json::Value {
    let out = Command::new(exe())
        .arg("simulate")
        .args(args)
        .output()
        .expect("greenwave runs");
    assert!(
        out.status.success(),
        "simulate {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    if args.contains(&"--json") {
        serde_json::from_slice(&out.stdout).expect("simulate --json prints JSON")
    } else {
        serde_json::Value::String(String::from_utf8(out.stdout).unwrap())
    }
}

/// `greenwave export` of a run's actor to `out`; returns the sidecar beside it.
fn export(state: &Path, out: &Path, extra: &[&str]) -> serde_json::Value {
    let run = Command::new(exe())
        .arg("export")
        .args(extra)
        .arg("--state-dir")
        .arg(state)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    serde_json::from_slice(&std::fs::read(out.with_extension("json")).unwrap()).unwrap()
}

#[test]
fn every_algorithm_trains_through_learner_and_workers() {
    let dir = tempfile::tempdir().unwrap();
    for algo in Algo::SPLITS.into_iter().filter(|a| *a != Algo::Ddpg) {
        let state = dir.path().join(algo.name());
        let s = train(algo, &state, 6);
        assert_eq!(s["algo"], algo.name());
        assert_eq!(s["finished"], true, "{s}");
        assert_eq!(u(&s, "episodes_completed"), 6, "{s}");
        assert_eq!(u(&s, "transitions_received"), 6 * 30, "{s}");
        assert_eq!(u(&s, "transitions_rejected"), 0, "{s}");
        match algo {
            // Every transition learned from exactly once.
            Algo::QLearning => {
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
        if algo == Algo::Fixed {
            assert_eq!(reward, 0.0, "{s}");
            assert_eq!(delay, 0.0, "{s}");
        } else if algo != Algo::QLearning {
            // They change the timings on evaluation episodes too (a barely
            // trained Q-table may still choose ratio 1.0 everywhere).
            assert_ne!(delay, 0.0, "{algo}: {s}");
        }
        // The trained run replays outside training, deterministically per seed.
        let a = simulate_policy(&state, 1_000_000);
        let b = simulate_policy(&state, 1_000_000);
        assert_eq!(a["algo"], algo.name());
        assert_eq!(a["steps"], 30);
        assert_eq!(a["agent"], b["agent"]);
        if algo == Algo::Fixed {
            assert_eq!(a["agent"], a["baseline"]);
            assert_eq!(a["delay_change_pct"], 0.0);
            assert_eq!(a["avg_reward"], 0.0);
        }
    }
}

/// The `phases` learner through real learner and worker processes: every
/// junction's decision arrives as one transition, the network learns and is
/// published, and the trained run replays in `phases` mode, deterministically.
#[test]
fn dqn_trains_through_learner_and_workers_and_replays_in_phases_mode() {
    let dir = tempfile::tempdir().unwrap();
    let state = dir.path().join("dqn");
    let s = train(Algo::Dqn, &state, 12);
    assert_eq!(s["algo"], "dqn");
    assert_eq!(s["finished"], true, "{s}");
    assert_eq!(u(&s, "episodes_completed"), 12, "{s}");
    // network-a: one junction, 3,700 s at a decision every 10 s.
    assert_eq!(u(&s, "transitions_received"), 12 * 370, "{s}");
    assert_eq!(u(&s, "transitions_rejected"), 0, "{s}");
    assert!(u(&s, "learner_steps") > 100, "{s}");
    assert!(u(&s, "policy_version") > 2, "{s}");
    let a = simulate_policy(&state, 1_000_000);
    let b = simulate_policy(&state, 1_000_000);
    assert_eq!(a["mode"], "phases", "{a}");
    assert_eq!(a["algo"], "dqn", "{a}");
    assert_eq!(a["decisions"], 370, "{a}");
    assert_eq!(a["agent"], b["agent"]);
    assert_ne!(a["agent"], a["baseline"], "the network chose greens: {a}");
    // The network scores a junction's greens row by row, whatever the
    // junction's shape: it runs zero-shot on another scenario, and says so.
    let policy = format!("policy:{}", state.display());
    let out = Command::new(exe())
        .args([
            "simulate",
            "--scenario",
            "network-b",
            "--mode",
            "phases",
            "--json",
        ])
        .args(["--seed", "3", "--controller", &policy])
        .output()
        .expect("greenwave runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(
        stderr.contains("trained on scenario network-a") && stderr.contains("network-b zero-shot"),
        "{stderr}"
    );
    let other: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(other["scenario"], "network-b");
    assert_ne!(other["agent"], other["baseline"], "{other}");
    // export writes the network and says what its rows and greens are.
    let meta = export(&state, &dir.path().join("dqn.safetensors"), &[]);
    assert_eq!(meta["format"], "greenwave-dqn-network/1");
    assert_eq!(meta["row_features"].as_array().unwrap().len(), 12);
    let greens = meta["junctions"][0]["greens"].as_array().unwrap();
    assert_eq!(meta["junctions"][0]["tl"], "C");
    assert_eq!(greens.len(), 2, "{meta}");
    assert!(
        std::fs::metadata(dir.path().join("dqn.safetensors"))
            .unwrap()
            .len()
            > 1000
    );
}

/// The training-free phase rules run through the same pipeline: nothing
/// learned, every decision streamed, and the recorded run replays exactly
/// what `simulate --mode phases --controller RULE` does on the same seed.
#[test]
fn max_pressure_and_greedy_run_through_the_pipeline() {
    let dir = tempfile::tempdir().unwrap();
    for algo in [Algo::MaxPressure, Algo::Greedy] {
        let state = dir.path().join(algo.name());
        let s = train(algo, &state, 5);
        assert_eq!(s["finished"], true, "{s}");
        assert_eq!(u(&s, "learner_steps"), 0, "{s}");
        assert_eq!(u(&s, "transitions_received"), 5 * 370, "{s}");
        assert!(
            s["recent_delay_change_pct"].as_f64().unwrap() < -20.0,
            "{s}"
        );
        let replay = simulate_policy(&state, 11);
        let direct = simulate(&[
            "--scenario",
            "network-a",
            "--mode",
            "phases",
            "--json",
            "--seed",
            "11",
            "--controller",
            algo.name(),
        ]);
        assert_eq!(replay["algo"], algo.name());
        assert_eq!(replay["agent"], direct["agent"], "{algo}");
        assert_eq!(replay["switches"], direct["switches"], "{algo}");
    }
}

/// `greenwave train` without --algo (or a config naming one) trains the
/// `phases` learner; a config that names its algorithm keeps it.
#[test]
fn train_defaults_to_dqn_unless_told() {
    let dir = tempfile::tempdir().unwrap();
    let run = |extra: &[&str], name: &str| -> serde_json::Value {
        let out = Command::new(exe())
            .args(["train", "--scenario", "network-a", "--workers", "1"])
            .args(["--episodes", "1", "--json", "--state-dir"])
            .arg(dir.path().join(name))
            .args(extra)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        serde_json::from_slice(&out.stdout).unwrap()
    };
    assert_eq!(run(&[], "default")["algo"], "dqn");
    let cfg = dir.path().join("fixed.toml");
    std::fs::write(&cfg, "algo = \"fixed\"\n").unwrap();
    let c = cfg.to_str().unwrap();
    assert_eq!(run(&["--config", c], "named")["algo"], "fixed");
}

#[test]
fn a_ddpg_run_exports_and_replays() {
    let dir = tempfile::tempdir().unwrap();
    let state = dir.path().join("ddpg");
    let s = train(Algo::Ddpg, &state, 2);
    assert_eq!(s["finished"], true, "{s}");
    let out = dir.path().join("actor.safetensors");
    let meta = export(&state, &out, &[]);
    assert_eq!(meta["inputs"].as_array().unwrap().len(), 8);
    assert_eq!(meta["outputs"].as_array().unwrap().len(), 2);
    assert_eq!(meta["outputs"][1]["tl"], "C");
    assert!(std::fs::metadata(&out).unwrap().len() > 100);
    let r = simulate_policy(&state, 3);
    assert_eq!(r["algo"], Algo::Ddpg.name());
    // A DDPG actor has one input per detector and one output per phase: on
    // a scenario with other numbers it is refused, and the message says why.
    let out = Command::new(exe())
        .args(["simulate", "--scenario", "network-b", "--controller"])
        .arg(format!("policy:{}", state.display()))
        .output()
        .expect("greenwave runs");
    assert!(!out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("trained on scenario network-a (8 detectors")
            && stderr.contains("runs only on a scenario with the same numbers"),
        "{stderr}"
    );
    // Export refuses what it cannot write.
    let other = dir.path().join("fixed");
    train(Algo::Fixed, &other, 1);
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

#[test]
fn the_learner_keeps_the_policy_of_the_best_evaluation_window() {
    let dir = tempfile::tempdir().unwrap();
    let state = dir.path().join("ddpg");
    // Too few evaluations for a full window: nothing kept, and policy-best says why.
    let s = train_with(Algo::Ddpg, &state, 6, &["--eval-every", "2"]);
    assert!(s["best"].is_null(), "{s}");
    let out = Command::new(exe())
        .args(["simulate", "--scenario", "network-a", "--controller"])
        .arg(format!("policy-best:{}", state.display()))
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("no best policy kept yet"), "{err}");

    // Continued to 30 episodes: 15 evaluations, so windows of 10 complete,
    // the first at the 10th evaluation, and the record is the best so far.
    let s = train_with(Algo::Ddpg, &state, 30, &["--eval-every", "2"]);
    let first = &s["best"];
    assert!(
        (20..=30).contains(&u(first, "at_episode")),
        "the 10th evaluation is episode 20: {s}"
    );
    assert!(
        first["delay_change_pct"].as_f64().unwrap()
            <= s["recent_delay_change_pct"].as_f64().unwrap() + 1e-9,
        "{s}"
    );

    // Continued to 80 episodes: DDPG has learned a better split of
    // network-a's cycles than its own (−18 to −19 % here), so a window beats
    // the own program and its policy is kept. (Until one does, nothing is:
    // a_run_that_never_beats_the_own_program_keeps_none_….)
    let s = train_with(Algo::Ddpg, &state, 80, &["--eval-every", "2"]);
    let best = &s["best"];
    assert_eq!(best["policy_kept"], true, "{s}");
    let version = u(best, "policy_version");
    let at = u(best, "at_episode");
    let delay = best["delay_change_pct"].as_f64().unwrap();
    assert!(delay < 0.0, "{s}");
    assert!((20..=80).contains(&at), "{s}");
    assert!(version >= 1 && version <= u(&s, "policy_version"), "{s}");
    // The kept window is the best so far, so no worse than the last one.
    assert!(
        delay <= s["recent_delay_change_pct"].as_f64().unwrap() + 1e-9,
        "{s}"
    );
    let r = simulate_controller(&format!("policy-best:{}", state.display()), 3);
    assert_eq!(r["policy_version"].as_u64(), Some(version), "{r}");
    assert_eq!(r["controller"], format!("policy-best:{}", state.display()));

    // A resumed run starts from the kept best: it only ever improves.
    let s2 = train_with(Algo::Ddpg, &state, 90, &["--eval-every", "2"]);
    let delay2 = s2["best"]["delay_change_pct"].as_f64().unwrap();
    assert!(delay2 <= delay + 1e-9, "{s} then {s2}");
    if u(&s2["best"], "policy_version") == version {
        assert_eq!(u(&s2["best"], "at_episode"), at, "{s2}");
    } else {
        assert!(delay2 < delay && u(&s2["best"], "at_episode") > 80, "{s2}");
    }

    // export --best writes the kept policy.
    let meta = export(&state, &dir.path().join("best.safetensors"), &["--best"]);
    assert_eq!(
        meta["policy_version"].as_u64(),
        Some(u(&s2["best"], "policy_version"))
    );
}

#[test]
fn a_run_that_never_beats_the_own_program_keeps_none_and_policy_best_runs_it() {
    // Random splits on network-b are far worse than its own program: no
    // evaluation window beats it, so no policy of the run is kept.
    let dir = tempfile::tempdir().unwrap();
    let state = dir.path().join("random-b");
    let s = train_on(
        "network-b",
        Algo::Random,
        &state,
        24,
        &["--eval-every", "2"],
    );
    let best = &s["best"];
    let window = best["delay_change_pct"].as_f64().unwrap();
    assert!(window > 0.0, "random splits beat network-b's program? {s}");
    assert_eq!(best["policy_kept"], false, "{s}");
    assert_eq!(u(best, "policy_version"), 0, "{s}");
    assert!(u(best, "at_episode") >= 20, "{s}");

    // policy-best runs the own timings: exactly the baseline.
    let controller = format!("policy-best:{}", state.display());
    let run = |extra: &[&str]| {
        let own = [
            "--scenario",
            "network-b",
            "--seed",
            "3",
            "--controller",
            &controller,
        ];
        simulate(&[&own[..], extra].concat())
    };
    let r = run(&["--json"]);
    assert_eq!(r["delay_change_pct"].as_f64(), Some(0.0), "{r}");
    assert_eq!(r["agent"], r["baseline"], "{r}");
    assert_eq!(u(&r, "policy_version"), 0, "{r}");
    let text = run(&[]);
    let text = text.as_str().unwrap();
    assert!(
        text.contains("the kept best is the own program")
            && text.contains(&format!("{window:+.1} %")),
        "{text}"
    );
}

#[test]
fn the_phases_timing_flags_reach_the_workers_the_replay_and_the_export() {
    let dir = tempfile::tempdir().unwrap();
    let state = dir.path().join("dqn-20s");
    let timing = [
        "--decision-interval",
        "20",
        "--min-green",
        "10",
        "--max-green",
        "80",
        "--max-red",
        "90",
    ];
    let s = train_with(Algo::Dqn, &state, 3, &timing);
    // What a decision every 20 s gives on network-a, one junction.
    let phases = ["--scenario", "network-a", "--mode", "phases", "--json"];
    let fixed = simulate(&[&phases[..], &timing].concat());
    let decisions = u(&fixed, "decisions");
    assert!((170..=200).contains(&decisions), "{fixed}");
    assert_eq!(u(&s, "transitions_received"), 3 * decisions, "{s}");
    // A replay of the run decides as the run did, without the flags.
    let r = simulate_policy(&state, 5);
    assert_eq!(r["decision_interval_s"].as_f64(), Some(20.0), "{r}");
    assert_eq!(r["min_green_s"].as_f64(), Some(10.0), "{r}");
    assert_eq!(r["max_green_s"].as_f64(), Some(80.0), "{r}");
    assert_eq!(r["max_red_s"].as_f64(), Some(90.0), "{r}");
    assert_eq!(u(&r, "decisions"), decisions, "{r}");
    let meta = export(&state, &dir.path().join("n.safetensors"), &[]);
    assert_eq!(meta["decision_interval_s"].as_f64(), Some(20.0), "{meta}");
    assert_eq!(meta["max_red_s"].as_f64(), Some(90.0), "{meta}");

    // Errors name the flag; splits algorithms take none of them.
    let fails = |algo: &str, extra: &[&str]| {
        let out = Command::new(exe())
            .args([
                "train",
                "--scenario",
                "network-a",
                "--algo",
                algo,
                "--episodes",
                "1",
            ])
            .args(extra)
            .arg("--state-dir")
            .arg(dir.path().join(format!("bad-{algo}")))
            .output()
            .unwrap();
        assert!(!out.status.success(), "{algo} {extra:?}");
        String::from_utf8_lossy(&out.stderr).into_owned()
    };
    let e = fails("ddpg", &["--decision-interval", "20"]);
    assert!(
        e.contains("--decision-interval") && e.contains("phases"),
        "{e}"
    );
    let e = fails("dqn", &["--max-green", "5"]);
    assert!(e.contains("--max-green") && e.contains("5"), "{e}");
    let e = fails("dqn", &["--max-red", "3"]);
    assert!(
        e.contains("--max-red") && e.contains("at least one decision interval"),
        "{e}"
    );
}
