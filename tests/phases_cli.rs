//! `greenwave simulate --mode phases` end to end: the report against the
//! own program, the never-selecting identity, and the errors that name
//! the flag or controller to change; and `--controller webster`, the
//! paired splits report of a controller that needs no training.

use std::process::Command;

fn exe() -> &'static str {
    env!("CARGO_BIN_EXE_greenwave")
}

fn simulate(args: &[&str]) -> std::process::Output {
    Command::new(exe())
        .args(["simulate", "--scenario", "network-a", "--seed", "1"])
        .args(args)
        .output()
        .unwrap()
}

fn report(controller: &str) -> serde_json::Value {
    let out = simulate(&["--mode", "phases", "--controller", controller, "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn phases_mode_reports_against_the_own_program() {
    let fixed = report("fixed");
    assert_eq!(fixed["delay_change_pct"].as_f64(), Some(0.0), "{fixed}");
    assert_eq!(fixed["agent"], fixed["baseline"], "{fixed}");
    assert_eq!(fixed["switches"].as_u64(), Some(0));
    // The baseline is `simulate --controller fixed` (splits mode).
    let out = simulate(&["--json"]);
    let splits: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(fixed["baseline"]["mean_delay_s"], splits["mean_delay_s"]);
    let mp = report("max-pressure");
    assert!(mp["delay_change_pct"].as_f64().unwrap() < -20.0, "{mp}");
    assert_eq!(mp["baseline"], fixed["baseline"]);
    assert_eq!(mp["decision_interval_s"].as_f64(), Some(10.0));
}

#[test]
fn phases_mode_errors_name_what_to_change() {
    let err = |args: &[&str]| {
        let out = simulate(args);
        assert!(!out.status.success(), "{args:?}");
        String::from_utf8_lossy(&out.stderr).into_owned()
    };
    let e = err(&["--controller", "max-pressure"]);
    assert!(e.contains("--mode phases"), "{e}");
    let e = err(&[
        "--mode",
        "phases",
        "--controller",
        "greedy",
        "--max-green",
        "8",
    ]);
    assert!(e.contains("--max-green") && e.contains("8 s"), "{e}");
    let e = err(&[
        "--mode",
        "phases",
        "--controller",
        "greedy",
        "--min-green",
        "70",
    ]);
    assert!(e.contains("--max-green sets it") && e.contains("70"), "{e}");
    let e = err(&["--mode", "phases", "--controller", "webster"]);
    assert!(e.contains("webster") && e.contains("max-pressure"), "{e}");
}

#[test]
fn webster_reports_against_the_own_timings() {
    let out = simulate(&["--controller", "webster", "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let w: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(w["controller"], "webster", "{w}");
    assert_eq!(w["steps"].as_u64(), Some(30), "{w}");
    // The baseline is the own timings (`simulate --controller fixed`).
    let out = simulate(&["--json"]);
    let fixed: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(w["baseline"]["mean_delay_s"], fixed["mean_delay_s"], "{w}");
    // network-a's own splits are far from its flows: Webster's cut delay.
    assert!(w["delay_change_pct"].as_f64().unwrap() < -5.0, "{w}");
    let out = simulate(&["--controller", "webster"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("webster's splits") && text.contains("delay change"),
        "{text}"
    );
}
