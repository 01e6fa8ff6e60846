//! How much TraCI costs: one simulated hour of a scenario through
//! `SumoSim` (one round trip per simulation step, detectors subscribed)
//! against the same SUMO run standalone on the same files and seed.
//!
//! `cargo run --release -p greenwave-worker --example sumo_speed [scenario-dir] [runs]`

use std::path::PathBuf;
use std::process::Command;
use std::time::Instant;

use worker::backend::Simulation;
use worker::sumo::backend::{scenario_files, sumo_home_for, unwrap_python_launcher};
use worker::sumo::{find_sumo, SumoOptions, SumoSim};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let dir = args.next().map(PathBuf::from).unwrap_or_else(|| {
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../scenarios/network-a")
    });
    let runs: usize = args.next().map(|r| r.parse()).transpose()?.unwrap_or(3);
    let scenario = common::scenario::load(&dir)?;
    let binary = unwrap_python_launcher(&find_sumo()?);
    let work = tempfile::tempdir()?;
    let files = scenario_files(&scenario, work.path())?;
    let cfg = &scenario.config;

    let mut traci = Vec::new();
    let mut standalone = Vec::new();
    let mut round_trips = 0;
    for seed in 0..runs as u64 {
        let t = Instant::now();
        let mut sim = SumoSim::new(&scenario, seed, SumoOptions::default())?;
        let mut until = cfg.begin;
        while !sim.finished() {
            until += cfg.episode_step;
            sim.advance_to(until)?;
            sim.take_detector_intervals()?;
        }
        sim.summary()?;
        round_trips = sim.round_trips();
        drop(sim);
        traci.push(t.elapsed().as_secs_f64());

        let t = Instant::now();
        let mut cmd = Command::new(&binary);
        if let Some(home) = sumo_home_for(&binary) {
            cmd.env("SUMO_HOME", home);
        }
        let status = cmd
            .args(&files)
            .args([
                "--begin",
                &cfg.begin.to_string(),
                "--end",
                &cfg.end.to_string(),
            ])
            .args(["--step-length", &cfg.step_length.to_string()])
            .args(["--seed", &seed.to_string(), "--no-step-log", "true"])
            .arg("--tripinfo-output")
            .arg(work.path().join("standalone.tripinfo.xml"))
            .args(["--tripinfo-output.write-unfinished", "true"])
            .status()?;
        standalone.push(t.elapsed().as_secs_f64());
        if !status.success() {
            return Err(format!("standalone SUMO failed: {status}").into());
        }
    }
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let (a, b) = (median(&mut traci), median(&mut standalone));
    let steps = ((cfg.end - cfg.begin) / cfg.step_length).round();
    println!(
        "scenario {}: {} simulated s, {steps} steps, {} detectors, {runs} runs (median)",
        cfg.name,
        cfg.end - cfg.begin,
        scenario.detectors.len()
    );
    println!(
        "  through TraCI: {a:.3} s ({round_trips} round trips, {:.1} µs per step)",
        a / steps * 1e6
    );
    println!("  standalone:    {b:.3} s");
    println!("  ratio TraCI / standalone: {:.2}", a / b);
    Ok(())
}
