//! `greenwave scenario ...` end to end: the built binary, run from an empty
//! working directory with an empty cache, so the built-in scenarios can only
//! come from what is embedded in the binary.

use std::path::Path;
use std::process::{Command, Output};

use serde_json::Value;

fn greenwave(cwd: &Path, cache: &Path, args: &[&str]) -> Output {
    let out = Command::new(env!("CARGO_BIN_EXE_greenwave"))
        .args(args)
        .current_dir(cwd)
        .env("GREENWAVE_CACHE", cache)
        .output()
        .expect("the greenwave binary runs");
    assert!(
        out.status.success(),
        "greenwave {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

struct Sandbox {
    cwd: tempfile::TempDir,
    cache: tempfile::TempDir,
}

impl Sandbox {
    fn new() -> Self {
        Sandbox {
            cwd: tempfile::tempdir().unwrap(),
            cache: tempfile::tempdir().unwrap(),
        }
    }
    fn run(&self, args: &[&str]) -> Output {
        greenwave(self.cwd.path(), self.cache.path(), args)
    }
    fn show_json(&self, name: &str) -> Value {
        let out = self.run(&["scenario", "show", name, "--json"]);
        serde_json::from_slice(&out.stdout).expect("scenario show --json prints JSON")
    }
}

/// (junctions, controlled phases, detectors, controlled durations in order).
fn summary(v: &Value) -> (usize, usize, usize, Vec<f64>) {
    let junctions = v["junctions"].as_array().expect("junctions array");
    let controlled: Vec<f64> = junctions
        .iter()
        .flat_map(|j| j["phases"].as_array().expect("phases array"))
        .filter(|p| p["controlled"].as_bool().expect("controlled is a bool"))
        .map(|p| p["duration_s"].as_f64().expect("duration_s is a number"))
        .collect();
    let detectors = v["detectors"].as_array().expect("detectors array").len();
    (junctions.len(), controlled.len(), detectors, controlled)
}

#[test]
fn list_shows_both_builtins_as_built_in() {
    let sb = Sandbox::new();
    let text = String::from_utf8(sb.run(&["scenario", "list"]).stdout).unwrap();
    for name in ["network-a", "network-b"] {
        let line = text
            .lines()
            .find(|l| l.split_whitespace().next() == Some(name))
            .unwrap_or_else(|| panic!("{name} not listed in:\n{text}"));
        assert!(line.contains("built-in"), "{line}");
        // The listed folder is the extracted copy inside the cache, and it
        // holds the scenario's files.
        let path = Path::new(line.split_whitespace().last().unwrap());
        assert!(path.starts_with(sb.cache.path()), "{line}");
        assert!(path.join(format!("{name}.net.xml")).is_file(), "{line}");
    }
}

#[test]
fn network_a_has_one_junction_two_controlled_phases_and_eight_detectors() {
    let sb = Sandbox::new();
    let v = sb.show_json("network-a");
    assert_eq!(v["name"], "network-a");
    let (junctions, controlled, detectors, durations) = summary(&v);
    assert_eq!(junctions, 1);
    assert_eq!(controlled, 2);
    assert_eq!(durations, vec![15.0, 70.0]);
    assert_eq!(detectors, 8);
    // Inter-phases (yellow, all-red) are listed but not controlled.
    let phases = v["junctions"][0]["phases"].as_array().unwrap();
    assert!(phases.len() > 2);
    let cycle: f64 = phases
        .iter()
        .map(|p| p["duration_s"].as_f64().unwrap())
        .sum();
    assert_eq!(cycle, 95.0);
    for d in v["detectors"].as_array().unwrap() {
        assert!(d["id"].is_string() && d["lane"].is_string(), "{d}");
    }
}

#[test]
fn network_b_has_six_junctions_thirty_controlled_phases_and_17_detectors() {
    let sb = Sandbox::new();
    let v = sb.show_json("network-b");
    let (junctions, controlled, detectors, _) = summary(&v);
    assert_eq!(junctions, 6);
    assert_eq!(controlled, 30);
    assert_eq!(detectors, 17);
    // Four junctions with 5 controlled phases, one with 4, one with 6.
    let mut per_junction: Vec<usize> = v["junctions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|j| {
            j["phases"]
                .as_array()
                .unwrap()
                .iter()
                .filter(|p| p["controlled"] == true)
                .count()
        })
        .collect();
    per_junction.sort();
    assert_eq!(per_junction, vec![4, 5, 5, 5, 5, 6]);
}

#[test]
fn show_json_has_exactly_the_documented_keys() {
    let sb = Sandbox::new();
    let v = sb.show_json("network-a");
    let keys = |v: &Value| {
        let mut k: Vec<String> = v.as_object().unwrap().keys().cloned().collect();
        k.sort();
        k
    };
    assert_eq!(keys(&v), ["detectors", "junctions", "name"]);
    assert_eq!(keys(&v["junctions"][0]), ["id", "phases"]);
    assert_eq!(
        keys(&v["junctions"][0]["phases"][0]),
        ["controlled", "duration_s"]
    );
    assert_eq!(keys(&v["detectors"][0]), ["id", "lane"]);
}

#[test]
fn a_folder_path_and_a_cached_name_resolve_too() {
    let sb = Sandbox::new();
    // A copy of network-a, under the cache as `local/copy` and as a plain folder.
    let listed = String::from_utf8(sb.run(&["scenario", "list"]).stdout).unwrap();
    let line = listed.lines().find(|l| l.starts_with("network-a")).unwrap();
    let src = Path::new(line.split_whitespace().last().unwrap()).to_path_buf();
    let copy = sb.cache.path().join("local").join("copy");
    std::fs::create_dir_all(&copy).unwrap();
    for entry in std::fs::read_dir(&src).unwrap() {
        let p = entry.unwrap().path();
        std::fs::copy(&p, copy.join(p.file_name().unwrap())).unwrap();
    }
    let by_name = summary(&sb.show_json("local/copy"));
    let by_path = summary(&sb.show_json(copy.to_str().unwrap()));
    assert_eq!(by_name.0, 1);
    assert_eq!(by_name, by_path);
    let listed = String::from_utf8(sb.run(&["scenario", "list"]).stdout).unwrap();
    assert!(
        listed
            .lines()
            .any(|l| l.starts_with("local/copy") && l.contains("cached")),
        "{listed}"
    );
}

#[test]
fn an_unknown_name_fails_listing_what_exists() {
    let sb = Sandbox::new();
    let out = Command::new(env!("CARGO_BIN_EXE_greenwave"))
        .args(["scenario", "show", "no-such-network"])
        .current_dir(sb.cwd.path())
        .env("GREENWAVE_CACHE", sb.cache.path())
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("no-such-network"), "{err}");
    assert!(
        err.contains("network-a") && err.contains("network-b"),
        "{err}"
    );
    assert!(err.contains("scenario fetch resco"), "{err}");
}
