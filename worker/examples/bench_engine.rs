//! Speed of the built-in engine against Eclipse SUMO on the same files.
//!
//! `cargo run --release -p greenwave-worker --example bench_engine [-- REPEATS]`
//!
//! For network-a, network-b and the cached RESCO cologne8 (skipped with a
//! message when `greenwave scenario fetch resco` has not run), it prints the
//! simulated vehicle-steps per wall second, the wall time per simulated hour,
//! and, when SUMO is found (`$SUMO_BINARY`, `.venv/bin/sumo`, `PATH`), the wall
//! time of `sumo` on the same files with the same step length, begin and end,
//! measured in this run, and the ratio. Each figure is the best of REPEATS
//! runs (default 3), so that a busy machine disturbs both sides alike.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use common::model::Scenario;
use worker::backend::Simulation;
use worker::micro::MicroSim;

fn cache_dir() -> PathBuf {
    match std::env::var_os("GREENWAVE_CACHE") {
        Some(v) if !v.is_empty() => PathBuf::from(v),
        _ => std::env::var_os("HOME")
            .map(|h| PathBuf::from(h).join(".cache"))
            .unwrap_or_else(std::env::temp_dir)
            .join("greenwave"),
    }
}

/// One full run of the engine: (wall seconds, vehicle-steps, arrived).
fn run_micro(scenario: &Scenario) -> Result<(f64, u64, u64), String> {
    let started = Instant::now();
    let mut sim = MicroSim::new(scenario, 1).map_err(|e| e.to_string())?;
    while !sim.finished() {
        let until = sim.time() + scenario.config.episode_step;
        sim.advance_to(until).map_err(|e| e.to_string())?;
        sim.take_detector_intervals().map_err(|e| e.to_string())?;
    }
    let s = sim.summary().map_err(|e| e.to_string())?;
    Ok((
        started.elapsed().as_secs_f64(),
        s.vehicle_steps,
        s.vehicles_arrived,
    ))
}

/// SUMO's arguments for the scenario's own files and times.
fn sumo_args(scenario: &Scenario) -> Result<Vec<String>, String> {
    let files = |v: &[String]| {
        v.iter()
            .map(|f| scenario.dir.join(f).display().to_string())
            .collect::<Vec<_>>()
            .join(",")
    };
    let cfg = &scenario.config;
    if cfg.net_file.is_empty() || cfg.route_files.is_empty() {
        return Err("the scenario does not name its network and route files".into());
    }
    let mut args = vec![
        "-n".into(),
        scenario.dir.join(&cfg.net_file).display().to_string(),
        "-r".into(),
        files(&cfg.route_files),
    ];
    if !cfg.additional_files.is_empty() {
        args.push("-a".into());
        args.push(files(&cfg.additional_files));
    }
    args.extend(
        [
            "--begin",
            &cfg.begin.to_string(),
            "--end",
            &cfg.end.to_string(),
            "--step-length",
            &cfg.step_length.to_string(),
            "--no-step-log",
            "--duration-log.disable",
            "--no-warnings",
            "--seed",
            "1",
        ]
        .map(String::from),
    );
    Ok(args)
}

fn run_sumo(binary: &Path, args: &[String], work: &Path) -> Result<f64, String> {
    let started = Instant::now();
    let out = Command::new(binary)
        .args(args)
        .current_dir(work)
        .output()
        .map_err(|e| format!("cannot run {}: {e}", binary.display()))?;
    let wall = started.elapsed().as_secs_f64();
    if !out.status.success() {
        return Err(format!(
            "{} failed: {}",
            binary.display(),
            String::from_utf8_lossy(&out.stderr).trim()
        ));
    }
    Ok(wall)
}

fn main() {
    let repeats: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(3)
        .max(1);
    let repo = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let scenarios = [
        ("network-a", repo.join("scenarios/network-a")),
        ("network-b", repo.join("scenarios/network-b")),
        ("cologne8", cache_dir().join("resco/cologne8")),
    ];
    let sumo = worker::sumo::find_sumo();
    if let Err(e) = &sumo {
        println!("SUMO not found ({e}); engine figures only");
    }
    let work = std::env::temp_dir().join(format!("greenwave-bench-{}", std::process::id()));
    let _ = std::fs::create_dir_all(&work);

    println!(
        "{:<10} {:>6} {:>12} {:>9} {:>14} {:>13} {:>12} {:>8}",
        "scenario", "step", "veh-steps", "arrived", "veh-steps/s", "micro s/h", "sumo s/h", "ratio"
    );
    for (name, dir) in &scenarios {
        if !dir.is_dir() {
            println!(
                "{name:<10} skipped: {} is missing (greenwave scenario fetch resco)",
                dir.display()
            );
            continue;
        }
        let scenario = match common::scenario::load(dir) {
            Ok(s) => s,
            Err(e) => {
                println!("{name:<10} skipped: {e}");
                continue;
            }
        };
        let hours = (scenario.config.end - scenario.config.begin) / 3600.0;
        let mut best = f64::INFINITY;
        let mut figures = (0, 0);
        for _ in 0..repeats {
            match run_micro(&scenario) {
                Ok((wall, steps, arrived)) => {
                    best = best.min(wall);
                    figures = (steps, arrived);
                }
                Err(e) => {
                    println!("{name:<10} micro failed: {e}");
                    break;
                }
            }
        }
        if !best.is_finite() {
            continue;
        }
        let micro_per_hour = best / hours;
        let sumo_per_hour = match &sumo {
            Ok(binary) => sumo_args(&scenario).and_then(|args| {
                let mut b = f64::INFINITY;
                for _ in 0..repeats {
                    b = b.min(run_sumo(binary, &args, &work)?);
                }
                Ok(b / hours)
            }),
            Err(_) => Err("no SUMO".into()),
        };
        let (sumo_col, ratio_col) = match &sumo_per_hour {
            Ok(s) => (format!("{s:.3}"), format!("{:.1}x", s / micro_per_hour)),
            Err(e) => {
                if sumo.is_ok() {
                    println!("{name:<10} SUMO run failed: {e}");
                }
                ("-".into(), "-".into())
            }
        };
        println!(
            "{:<10} {:>6} {:>12} {:>9} {:>14.0} {:>13.4} {:>12} {:>8}",
            name,
            scenario.config.step_length,
            figures.0,
            figures.1,
            figures.0 as f64 / best,
            micro_per_hour,
            sumo_col,
            ratio_col
        );
    }
    let _ = std::fs::remove_dir_all(&work);
}
