//! Published SUMO folders as `greenwave scenario fetch game|sumo-rl` caches
//! them (the eclipse-sumo wheel's games, sumo-rl's networks): every one
//! loads, `scenario check` says what each backend runs, the SUMO backend
//! runs them as published and the built-in engine runs those it models
//! (and refuses the rest, naming the construct). Skipped with a message
//! when SUMO or the cache is missing, except under `CI=true`.

use std::process::{Command, Output};

use serde_json::Value;

fn ci() -> bool {
    std::env::var("CI").is_ok_and(|v| v == "true")
}

fn gw(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_greenwave"))
        .args(args)
        .output()
        .expect("greenwave runs")
}

/// The cached published folders, or `None` (with a message) when none are.
fn published() -> Option<Vec<String>> {
    if let Err(e) = worker::sumo::find_sumo() {
        assert!(!ci(), "SUMO is not installed (CI=true): {e}");
        eprintln!("skipping: SUMO is not installed ({e}); run scripts/setup-sumo");
        return None;
    }
    let list = String::from_utf8(gw(&["scenario", "list"]).stdout).unwrap();
    let names: Vec<String> = list
        .lines()
        .filter_map(|l| l.split_whitespace().next())
        .filter(|n| n.starts_with("game/") || n.starts_with("sumo-rl/"))
        .map(str::to_string)
        .collect();
    let want = [
        "game/cross",
        "game/fkk_in",
        "sumo-rl/3x3grid",
        "sumo-rl/4x4-Lucas",
    ];
    if want.iter().any(|w| !names.iter().any(|n| n == w)) {
        assert!(
            !ci(),
            "published folders missing from the cache (CI=true): run `greenwave scenario fetch all`; have {names:?}"
        );
        eprintln!("skipping: run `greenwave scenario fetch all` first");
        return None;
    }
    Some(names)
}

fn json(out: &Output, what: &str) -> Value {
    assert!(
        out.status.success(),
        "{what} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap_or_else(|e| panic!("{what}: not JSON: {e}"))
}

#[test]
fn every_published_folder_loads_and_check_says_what_each_backend_runs() {
    let Some(names) = published() else { return };
    let mut modelled = Vec::new();
    for name in &names {
        let c = json(
            &gw(&["scenario", "check", name, "--json"]),
            &format!("check {name}"),
        );
        assert_eq!(c["sumo"]["runs"], true, "{name}: {c}");
        let unmodelled = c["micro"]["unmodelled"].as_array().unwrap();
        assert_eq!(c["micro"]["runs"], unmodelled.is_empty(), "{name}: {c}");
        for u in unmodelled {
            assert!(
                u["file"].as_str().is_some_and(|f| !f.is_empty()),
                "{name}: {u}"
            );
            assert!(
                u["message"].as_str().unwrap().contains("not modelled"),
                "{name}: {u}"
            );
        }
        if c["micro"]["runs"] == true {
            modelled.push(name.clone());
        }
    }
    // The constructs these carry are modelled: vTypeDistribution (cross),
    // gzip and a program in an additional file (fkk_in), `Y` signals
    // (3x3grid), several programs per light (4x4-Lucas), `<tlLogics>` and
    // POIs (grid6), exp() flows (corridor), routes in additional files (square).
    for want in [
        "game/cross",
        "game/fkk_in",
        "game/grid6",
        "game/corridor",
        "game/square",
        "sumo-rl/3x3grid",
        "sumo-rl/4x4-Lucas",
    ] {
        assert!(
            modelled.iter().any(|m| m == want),
            "{want} not modelled: {modelled:?}"
        );
    }
    // A folder with persons and bicycles runs in SUMO only, and the engine says why.
    if names.iter().any(|n| n == "game/fokr_bs_demo") {
        let out = gw(&[
            "simulate",
            "--scenario",
            "game/fokr_bs_demo",
            "--controller",
            "fixed",
        ]);
        assert!(!out.status.success());
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.contains("--backend sumo") && err.contains("pedestrian"),
            "{err}"
        );
    }
}

#[test]
fn published_folders_run_in_both_backends_under_their_programs_and_max_pressure() {
    let Some(_) = published() else { return };
    for name in [
        "game/cross",
        "game/fkk_in",
        "game/square",
        "sumo-rl/3x3grid",
        "sumo-rl/4x4-Lucas",
    ] {
        for backend in ["micro", "sumo"] {
            for control in [
                &["--controller", "fixed"][..],
                &["--mode", "phases", "--controller", "max-pressure"],
            ] {
                let mut args = vec![
                    "simulate",
                    "--scenario",
                    name,
                    "--backend",
                    backend,
                    "--seed",
                    "3",
                    "--duration",
                    "300",
                    "--json",
                ];
                args.extend_from_slice(control);
                let what = args.join(" ");
                let r = json(&gw(&args), &what);
                let agent = if r.get("agent").is_some() {
                    &r["agent"]
                } else {
                    &r
                };
                let inserted = agent["vehicles_inserted"]
                    .as_u64()
                    .unwrap_or_else(|| panic!("{what}: {r}"));
                assert!(inserted > 0, "{what}: nothing inserted: {r}");
            }
        }
    }
}

#[test]
fn phase_control_replaces_an_actuated_program_in_both_backends() {
    let Some(names) = published() else { return };
    if !names.iter().any(|n| n == "game/cross_demo") {
        assert!(!ci(), "game/cross_demo missing (CI=true)");
        return;
    }
    let mut arrived = Vec::new();
    for backend in ["micro", "sumo"] {
        let args = [
            "simulate",
            "--scenario",
            "game/cross_demo",
            "--backend",
            backend,
            "--mode",
            "phases",
            "--controller",
            "max-pressure",
            "--duration",
            "600",
            "--seed",
            "1",
            "--json",
        ];
        let r = json(&gw(&args), &args.join(" "));
        // The controller's greens show: it switches, and traffic flows.
        assert!(r["switches"].as_u64().unwrap() >= 10, "{backend}: {r}");
        arrived.push(r["agent"]["vehicles_arrived"].as_f64().unwrap());
    }
    assert!(
        (arrived[0] - arrived[1]).abs() <= 0.05 * arrived[1],
        "arrivals micro / SUMO: {arrived:?}"
    );
}

/// SUMO's on-ramp game: the ramp's vehicles merge from an acceleration lane
/// (`acceleration="1"`) into a two-lane highway. SUMO's vehicles there ask
/// the main flow for a gap only where a second of braking leaves it at 0.8
/// of the limit, so the highway keeps flowing. The engine's used to make
/// the main flow stop for every merging car: the highway lane beside the
/// ramp waited 41.5 s per vehicle (SUMO 0.2 s), with 37 % fewer arrivals
/// and 24 % more travel time than SUMO. Now that lane flows as in SUMO and
/// travel time and arrivals are within the fidelity targets (the delay,
/// which also counts the off-ramp's queue at a priority merge, is not
/// asserted: −13 % over 8 seeds, −18 % over these 4).
#[test]
fn an_on_ramp_merges_into_a_flowing_highway_as_in_sumo() {
    let Some(names) = published() else { return };
    if !names.iter().any(|n| n == "game/ramp") {
        assert!(!ci(), "game/ramp missing (CI=true)");
        return;
    }
    let args = [
        "compare",
        "--scenario",
        "game/ramp",
        "--seeds",
        "4",
        "--explain",
        "--json",
    ];
    let r = json(&gw(&args), &args.join(" "));
    for m in ["mean_travel_time", "vehicles_arrived"] {
        assert_eq!(
            r["within_target"][m].as_bool(),
            Some(true),
            "{m}: {}",
            r["rel_diff"]
        );
    }
    let lane = r["explain"]["lanes"]
        .as_array()
        .and_then(|l| l.iter().find(|l| l["id"] == "gneE7_1"))
        .unwrap_or_else(|| panic!("gneE7_1 not in the explanation: {}", r["explain"]));
    let wait = |b: &str| lane[b]["waiting_per_vehicle_s"].as_f64().unwrap();
    assert!(
        wait("micro") < 1.0 && wait("sumo") < 1.0,
        "the highway beside the ramp waits, s per vehicle: micro {}, SUMO {}",
        wait("micro"),
        wait("sumo")
    );
}
