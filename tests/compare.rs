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
    // network-a's files set no time-to-teleport: SUMO runs with its default.
    assert_eq!(r["sumo_options"]["time_to_teleport_s"], 300.0);
    assert_eq!(r["sumo_options"]["time_to_teleport_from"], "SUMO's default");
    assert_eq!(r["unsupported"], serde_json::json!([]));
}

/// `--explain` on the hand-built ring deadlock (teleporting off in its
/// scenario.toml): the engine's gridlock is named with what blocks whom,
/// and neither backend teleports; the readable form says the same. The
/// per-edge figures see 13 standing cars on every road on both backends.
#[test]
fn explain_names_the_ring_deadlock() {
    if !sumo_present() {
        return;
    }
    let ring = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/worker/tests/data/ring-deadlock"
    );
    let run = |json: bool| {
        let mut args = vec!["compare", "--scenario", ring, "--seeds", "1", "--explain"];
        if json {
            args.push("--json");
        }
        let out = Command::new(env!("CARGO_BIN_EXE_greenwave"))
            .args(&args)
            .output()
            .expect("greenwave runs");
        assert!(
            out.status.success(),
            "compare failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        out.stdout
    };
    let r: Value = serde_json::from_slice(&run(true)).expect("one JSON object");
    let e = &r["explain"];
    assert_eq!(r["sumo_options"]["time_to_teleport_s"], -1.0);
    assert_eq!(e["teleports"]["micro"], serde_json::json!([0]));
    assert_eq!(e["teleports"]["sumo"], serde_json::json!([0]));
    assert_eq!(r["micro"]["vehicles_arrived"], 0.0);
    assert_eq!(r["sumo"]["vehicles_arrived"], 0.0);
    let gridlocks = e["micro_gridlocks"].as_array().expect("a list");
    assert_eq!(gridlocks.len(), 1, "{e}");
    let waits = gridlocks[0]["waits"].as_array().expect("a list");
    assert_eq!(waits.len(), 4, "{e}");
    for w in waits {
        assert_eq!(w["reason"], "space", "{e}");
    }
    assert!(num(&gridlocks[0], "/standing_s") > 800.0, "{e}");
    // Edge by edge: 13 cars stand on each road of the ring all run long on
    // both backends; on both, each road's front car has crept into the
    // junction ahead, which has no foes and so is not kept clear.
    assert_eq!(e["period_s"], 900.0);
    let edges = e["edges"].as_array().expect("a list");
    for road in ["AB", "BC", "CD", "DA"] {
        let row = edges
            .iter()
            .find(|r| r["id"] == road)
            .unwrap_or_else(|| panic!("no row for {road}: {e}"));
        for side in ["micro", "sumo"] {
            let standing = num(row, &format!("/{side}/mean_standing"));
            assert!((11.5..=14.0).contains(&standing), "{road} {side}: {row}");
            assert_eq!(num(row, &format!("/{side}/departed")), 13.0, "{row}");
        }
    }
    let text = String::from_utf8(run(false)).expect("UTF-8");
    assert!(
        text.contains("edges where standing differs most") && text.contains("lanes where"),
        "{text}"
    );
    assert!(
        text.contains("micro: 1 gridlock (")
            && text.contains("on AB_0 (")
            && text.contains("waits for room on BC_0"),
        "{text}"
    );
    assert!(
        text.contains("teleports per seed: micro [0], sumo [0]"),
        "{text}"
    );
}

/// A corpus of one generated network: made by SUMO's tools, loaded,
/// compared on both backends and reported, its folder kept.
#[test]
fn generated_corpus_case_end_to_end() {
    if !sumo_present() {
        return;
    }
    let keep = tempfile::tempdir().unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_greenwave"))
        .args([
            "compare",
            "--corpus",
            "1",
            "--seed",
            CORPUS_SEED,
            "--seeds",
            "1",
        ])
        .args(["--horizon", "900", "--json", "--keep"])
        .arg(keep.path())
        .output()
        .expect("greenwave runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "compare --corpus failed: {stderr}");
    assert_eq!(
        stderr
            .lines()
            .filter(|l| l.starts_with("corpus case "))
            .count(),
        1,
        "one progress line per case: {stderr}"
    );
    let r: Value = serde_json::from_slice(&out.stdout).expect("one JSON object");
    assert_eq!(r["corpus"]["seed"], CORPUS_SEED.parse::<u64>().unwrap());
    assert_eq!(r["corpus"]["horizon_s"], 900.0);
    let case = &r["cases"][0];
    assert_eq!(case["status"], "compared", "{case}");

    // The folder is a scenario of SUMO's files with its parameters beside.
    let kept: Value =
        serde_json::from_str(&std::fs::read_to_string(keep.path().join("report.json")).unwrap())
            .unwrap();
    assert_eq!(kept, r, "the kept report.json is what --json printed");
    let dir = keep.path().join("case-00");
    for f in [
        "scenario.toml",
        "case.net.xml",
        "case.rou.xml",
        "params.json",
    ] {
        assert!(dir.join(f).is_file(), "{f} missing in {}", dir.display());
    }
    let recorded: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("params.json")).unwrap()).unwrap();
    assert_eq!(recorded["params"], case["params"]);
    assert!(recorded["commands"]["netgenerate"]
        .as_str()
        .unwrap()
        .contains("netgenerate"));
    trips_route_as_duarouter(&dir);

    for backend in ["micro", "sumo"] {
        assert_eq!(num(case, &format!("/{backend}/sim_seconds")), 900.0);
        assert!(
            num(case, &format!("/{backend}/vehicles_arrived")) > 0.0,
            "{case}"
        );
    }
    for name in ["mean_travel_time", "mean_delay", "vehicles_arrived"] {
        let m = num(case, &format!("/micro/{}", field_of(name)));
        let s = num(case, &format!("/sumo/{}", field_of(name)));
        let d = num(case, &format!("/rel_diff/{name}"));
        assert!((d - (m - s) / s).abs() < 1e-12, "{name}: {d} vs {m}/{s}");
    }
    let ratio = num(case, "/speed_ratio");
    let per_hour = |b: &str| num(case, &format!("/wall_seconds_per_sim_hour/{b}"));
    assert!((ratio - per_hour("sumo") / per_hour("micro")).abs() < 1e-9 * ratio);
    assert_eq!(r["distribution"]["cases"], 1);
    assert_eq!(r["distribution"]["worst_by_delay"], serde_json::json!([0]));
    assert_eq!(
        num(&r, "/distribution/median_abs_delay_diff"),
        num(case, "/rel_diff/mean_delay").abs()
    );
    assert_eq!(r["errors"]["cases"], 0);
}

/// randomTrips' trips of a kept case, routed by greenwave at load time,
/// take the routes SUMO's duarouter gave them (`build/routes.rou.xml`).
fn trips_route_as_duarouter(dir: &std::path::Path) {
    use common::model::Demand;
    use common::sumo::routes::read_routes;
    let net = common::sumo::net::read_net(&dir.join("case.net.xml")).unwrap();
    let (mut trips, mut routed) = (Demand::default(), Demand::default());
    read_routes(&dir.join("build/trips.xml"), &net, &mut trips).unwrap();
    read_routes(&dir.join("build/routes.rou.xml"), &net, &mut routed).unwrap();
    let duarouter: std::collections::HashMap<&str, &Vec<usize>> = routed
        .items
        .iter()
        .map(|i| (i.id.as_str(), &i.route))
        .collect();
    let differ: Vec<&str> = trips
        .items
        .iter()
        .filter(|t| duarouter.get(t.id.as_str()) != Some(&&t.route))
        .map(|t| t.id.as_str())
        .collect();
    assert!(trips.items.len() >= 20, "{} trips", trips.items.len());
    assert!(
        differ.is_empty(),
        "{} of {} trips routed otherwise than by duarouter: {differ:?}",
        differ.len(),
        trips.items.len()
    );
}

/// A seed whose case 0 is a small network: a 2×2 grid of traffic lights,
/// two lanes, 99 vehicles per hour and lane-km.
const CORPUS_SEED: &str = "287";

fn field_of(name: &str) -> &'static str {
    match name {
        "mean_travel_time" => "mean_travel_time_s",
        "mean_delay" => "mean_delay_s",
        _ => "vehicles_arrived",
    }
}

#[test]
fn corpus_needs_a_seed() {
    let out = Command::new(env!("CARGO_BIN_EXE_greenwave"))
        .args(["compare", "--corpus", "3"])
        .output()
        .expect("greenwave runs");
    assert!(!out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("--seed"), "{stderr}");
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

fn compare_json(args: &[&str]) -> Value {
    let out = Command::new(env!("CARGO_BIN_EXE_greenwave"))
        .arg("compare")
        .args(args)
        .arg("--json")
        .output()
        .expect("greenwave runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "compare {args:?} failed: {stderr}");
    serde_json::from_slice(&out.stdout).expect("compare --json prints one JSON object")
}

/// Under `--mode phases --controller fixed` the agent never selects: it is
/// the own program, so the report is today's compare. Under max-pressure
/// both backends run the controller and the agents' runs are compared,
/// never-inserted vehicles included.
#[test]
fn compare_under_a_controller_and_its_identity() {
    if !sumo_present() {
        return;
    }
    let dir = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/worker/tests/data/short-approach"
    );
    let plain = compare_json(&["--scenario", dir, "--seeds", "1"]);
    let fixed = compare_json(&[
        "--scenario",
        dir,
        "--seeds",
        "1",
        "--mode",
        "phases",
        "--controller",
        "fixed",
    ]);
    for m in ["mean_delay", "mean_travel_time", "vehicles_arrived"] {
        assert_eq!(plain["rel_diff"][m], fixed["rel_diff"][m], "{m}");
    }
    assert_eq!(plain["never_inserted"], fixed["never_inserted"]);
    assert_eq!(fixed["control"], "--mode phases --controller fixed");

    let mp = compare_json(&[
        "--scenario",
        dir,
        "--seeds",
        "1",
        "--mode",
        "phases",
        "--controller",
        "max-pressure",
    ]);
    assert_eq!(mp["control"], "--mode phases --controller max-pressure");
    // Max-pressure serves the short approach in both engines: its delay is
    // well under the own program's, and the two agree.
    assert!(
        num(&mp, "/sumo/mean_delay_s") < 0.8 * num(&plain, "/sumo/mean_delay_s"),
        "{mp}"
    );
    assert_eq!(mp["all_within_target"], true, "{mp}");
    assert_eq!(mp["never_inserted"]["within"], true, "{mp}");
    let d = num(&mp, "/never_inserted/difference");
    assert_eq!(
        d,
        num(&mp, "/micro/vehicles_waiting") - num(&mp, "/sumo/vehicles_waiting")
    );
}

#[test]
fn compare_refuses_a_controller_without_the_phases_mode() {
    let out = Command::new(env!("CARGO_BIN_EXE_greenwave"))
        .args([
            "compare",
            "--scenario",
            "network-a",
            "--controller",
            "max-pressure",
        ])
        .output()
        .expect("greenwave runs");
    assert!(!out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("--mode phases"), "{stderr}");
}

/// `--explain` under a controller reads the compared runs' own traffic:
/// under `--mode phases --controller fixed` (the identity) every edge and
/// lane row equals the own-program explanation's on both backends, which
/// runs the engine and SUMO once more; under max-pressure the rows are the
/// controlled agents' (their entries differ from the own program's), and
/// the gridlock search is said to be left out.
#[test]
fn explain_under_a_controller_reads_the_compared_runs() {
    if !sumo_present() {
        return;
    }
    let run = |extra: &[&str]| -> Value {
        let out = Command::new(env!("CARGO_BIN_EXE_greenwave"))
            .args([
                "compare",
                "--scenario",
                "network-a",
                "--seeds",
                "1",
                "--explain",
                "--json",
            ])
            .args(extra)
            .output()
            .expect("greenwave runs");
        assert!(
            out.status.success(),
            "compare failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        serde_json::from_slice(&out.stdout).expect("one JSON object")
    };
    let own = run(&[]);
    let fixed = run(&["--mode", "phases", "--controller", "fixed"]);
    let mp = run(&["--mode", "phases", "--controller", "max-pressure"]);
    let rows = |r: &Value, what: &str| r["explain"][what].as_array().expect("a list").clone();
    for what in ["edges", "lanes"] {
        assert!(!rows(&own, what).is_empty());
        assert_eq!(rows(&fixed, what), rows(&own, what), "{what}");
    }
    assert!(own["explain"]["micro_gridlocks"].is_array());
    assert!(fixed["explain"].get("micro_gridlocks").is_none());
    assert_eq!(
        fixed["explain"]["control"],
        "--mode phases --controller fixed"
    );
    // Under max-pressure both sides carry traffic and differ from the own program's.
    let mp_edges = rows(&mp, "edges");
    for side in ["micro", "sumo"] {
        let sampled: f64 = mp_edges
            .iter()
            .map(|r| num(r, &format!("/{side}/sampled_s")))
            .sum();
        assert!(sampled > 0.0, "{side}: {mp}");
    }
    assert_ne!(mp_edges, rows(&own, "edges"));
    assert_eq!(mp["explain"]["period_s"], own["explain"]["period_s"]);
}
