//! `greenwave compare` against a real SUMO: the report's structure, its
//! relative differences recomputed from its own means, and network-a's
//! agreement within the fidelity targets. Skipped with a message when SUMO
//! is not installed, except under `CI=true`, where that fails.

use std::process::Command;

use serde_json::Value;

fn sumo_present() -> bool {
    match worker::sumo::find_sumo() {
        Ok(_) => true,
        Err(e) if std::env::var("CI").is_ok_and(|v| v == "true") => {
            panic!("SUMO is not installed (CI=true): {e}; run scripts/setup-sumo")
        }
        Err(e) => {
            eprintln!("skipping: SUMO is not installed ({e}); run scripts/setup-sumo");
            false
        }
    }
}

fn num(v: &Value, path: &str) -> f64 {
    v.pointer(path)
        .and_then(Value::as_f64)
        .unwrap_or_else(|| panic!("compare report has no number at {path}"))
}

#[test]
fn network_a_report_structure_and_fidelity() {
    if !sumo_present() {
        return;
    }
    let out = Command::new(env!("CARGO_BIN_EXE_greenwave"))
        .args([
            "compare",
            "--scenario",
            "network-a",
            "--seeds",
            "2",
            "--json",
        ])
        .output()
        .expect("greenwave runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "compare failed: {stderr}");
    // Progress goes to stderr, one line per run, so stdout stays one object.
    assert_eq!(
        stderr.lines().filter(|l| l.starts_with("compare ")).count(),
        4,
        "{stderr}"
    );
    let r: Value =
        serde_json::from_slice(&out.stdout).expect("compare --json prints one JSON object");

    assert_eq!(r["seeds"], serde_json::json!([1, 2]));
    for backend in ["micro", "sumo"] {
        let runs = r["per_seed"][backend]
            .as_array()
            .unwrap_or_else(|| panic!("per_seed.{backend} is not a list: {r}"));
        assert_eq!(runs.len(), 2);
        for (run, seed) in runs.iter().zip([1, 2]) {
            assert_eq!(run["backend"], backend);
            assert_eq!(run["seed"], seed);
            assert_eq!(run["controller"], "fixed");
        }
        // Every simulate measure is present in the means, and is the mean
        // of the per-seed values.
        for field in [
            "step_s",
            "sim_seconds",
            "wall_seconds",
            "vehicles_inserted",
            "vehicles_arrived",
            "vehicles_unfinished",
            "vehicles_waiting",
            "mean_travel_time_s",
            "mean_delay_s",
            "vehicle_steps",
        ] {
            let mean = num(&r, &format!("/{backend}/{field}"));
            let expected = runs
                .iter()
                .map(|x| x[field].as_f64().expect("per-seed field is a number"))
                .sum::<f64>()
                / 2.0;
            assert!(
                (mean - expected).abs() <= 1e-9 * expected.abs().max(1.0),
                "{backend}.{field}: {mean} is not the mean {expected}"
            );
        }
        // Both report the simulated duration (not SUMO's end time).
        assert_eq!(num(&r, &format!("/{backend}/sim_seconds")), 3600.0);
        assert_eq!(r[backend]["backend"], backend);
        assert!(r[backend]["detectors"].is_array());
        assert!(num(&r, &format!("/{backend}/vehicles_arrived")) > 0.0);
    }

    for (name, field, tolerance) in [
        ("mean_travel_time", "mean_travel_time_s", 0.15),
        ("mean_delay", "mean_delay_s", 0.15),
        ("vehicles_arrived", "vehicles_arrived", 0.05),
    ] {
        let m = num(&r, &format!("/micro/{field}"));
        let s = num(&r, &format!("/sumo/{field}"));
        let d = num(&r, &format!("/rel_diff/{name}"));
        assert!(
            (d - (m - s) / s).abs() < 1e-12,
            "rel_diff.{name} = {d}, but (micro − sumo)/sumo = {}",
            (m - s) / s
        );
        assert_eq!(num(&r, &format!("/tolerance/{name}")), tolerance);
        assert_eq!(r["within_target"][name], d.abs() <= tolerance);
        assert!(
            d.abs() <= tolerance,
            "network-a {name}: micro {m:.2} vs sumo {s:.2} differ by {:+.1} % (target ±{:.0} %)",
            d * 100.0,
            tolerance * 100.0
        );
    }
    assert_eq!(r["all_within_target"], true);
}

#[test]
fn zero_seeds_is_refused() {
    let out = Command::new(env!("CARGO_BIN_EXE_greenwave"))
        .args(["compare", "--scenario", "network-a", "--seeds", "0"])
        .output()
        .expect("greenwave runs");
    assert!(!out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("--seeds 0"), "{stderr}");
}
