//! What driving SUMO costs, in simulated seconds per wall second, on one
//! scenario (default the RESCO city `resco/cologne8`) with the scenario's
//! own begin, end and step length:
//!
//! 1. SUMO standalone on the same files and seed (no TraCI): the ceiling;
//! 2. greenwave's `SumoSim` in interval mode, what training and `simulate`
//!    use: one TraCI round trip per episode step (SUMO's own detector
//!    aggregation), plus one for the new programs;
//! 3. `SumoSim` in per-step mode: detectors read every simulation step (one
//!    round trip per step, through subscriptions);
//!
//!    both with new phase durations, through the phase adjustment, for
//!    every controlled traffic light every episode step;
//! 4. and 5. the sumo-rl package's environment with random actions, over
//!    TraCI and with `LIBSUMO_AS_TRACI=1`, as measured by
//!    `scripts/bench/run-sumo-rl-reference` (read from
//!    `.cache/bench/sumo_rl.json`; left out when that file is missing or was
//!    measured on other files or times).
//!
//! ```text
//! scripts/bench/run-sumo-rl-reference [scenario] [runs]
//! cargo run --release -p greenwave-worker --example sumo_speed [scenario] [runs]
//! ```
//!
//! `scenario` is a cached name (`resco/cologne8`, as `greenwave scenario
//! fetch resco` caches it) or a folder. Every figure includes starting SUMO
//! and loading the network, as one training episode pays it.

use std::path::{Path, PathBuf};
use std::time::Instant;

use common::model::Scenario;
use common::splits::adjustment::PhaseLayout;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use worker::backend::Simulation;
use worker::sumo::files::scenario_files;
use worker::sumo::process::{run_args, tripinfo_args, QUIET_ARGS};
use worker::sumo::{StepMode, SumoBinary, SumoOptions, SumoSim};

type Error = Box<dyn std::error::Error>;

/// Aims for greenwave's backend, as multiples of the other figures.
const AIM_VS_LIBSUMO: f64 = 1.0;
const AIM_VS_TRACI: f64 = 25.0;
const AIM_VS_STANDALONE: f64 = 0.6;

fn main() -> Result<(), Error> {
    let mut args = std::env::args().skip(1);
    let spec = args.next().unwrap_or_else(|| "resco/cologne8".into());
    let runs: usize = match args.next() {
        Some(r) => r
            .parse()
            .map_err(|e| format!("runs '{r}': expected a positive whole number ({e})"))?,
        None => 3,
    };
    if runs == 0 {
        return Err("runs must be at least 1".into());
    }
    let dir = resolve(&spec)?;
    let scenario = common::scenario::load(&dir)?;
    let cfg = &scenario.config;
    let sim_seconds = cfg.end - cfg.begin;
    let steps = (sim_seconds / cfg.step_length).round();

    let mut standalone = Vec::new();
    let mut interval = Vec::new();
    let mut per_step = Vec::new();
    // Interleaved, so that load from other work hits every kind alike.
    for seed in 0..runs as u64 {
        standalone.push(run_standalone(&scenario, seed)?);
        interval.push(run_sumo_sim(&scenario, seed, StepMode::Interval)?);
        per_step.push(run_sumo_sim(&scenario, seed, StepMode::PerStep)?);
    }
    let rate = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        sim_seconds / v[v.len() / 2]
    };
    // The median episode, for its rate and its breakdown.
    let median = |v: &mut Vec<Episode>| {
        v.sort_by(|a, b| a.wall.total_cmp(&b.wall));
        let e = v.swap_remove(v.len() / 2);
        (sim_seconds / e.wall, e)
    };
    let standalone = rate(&mut standalone);
    let (greenwave_rate, interval_episode) = median(&mut interval);
    let (per_step_rate, per_step_episode) = median(&mut per_step);

    println!(
        "scenario {} ({}): {sim_seconds} simulated s from {} s, step {} s ({steps} steps), \
         {} detectors, {} controlled traffic lights, action every {} s; median of {runs} runs",
        cfg.name,
        dir.display(),
        cfg.begin,
        cfg.step_length,
        scenario.detectors.len(),
        scenario.controlled_tls.len(),
        cfg.episode_step,
    );
    println!("                                   sim-s/s   interval ×");
    println!(
        "  1. SUMO standalone            {standalone:10.0}   {:8.2}",
        greenwave_rate / standalone
    );
    let breakdown = |e: &Episode| {
        format!(
            "({} round trips, {:.0} µs per step; CPU: greenwave {:.2} s, SUMO {:.2} s)",
            e.round_trips,
            e.wall / steps * 1e6,
            e.client_cpu,
            e.sumo_cpu
        )
    };
    println!(
        "  2. SumoSim, interval mode     {greenwave_rate:10.0}   {:8.2}   {}",
        1.0,
        breakdown(&interval_episode)
    );
    println!(
        "  3. SumoSim, per-step mode     {per_step_rate:10.0}   {:8.2}   {}",
        greenwave_rate / per_step_rate,
        breakdown(&per_step_episode)
    );
    let reference = sumo_rl_reference(&scenario, &dir);
    match &reference {
        Ok(r) => {
            println!(
                "  4. sumo-rl over TraCI         {:10.1}   {:8.2}",
                r.traci,
                greenwave_rate / r.traci
            );
            println!(
                "  5. sumo-rl with libsumo       {:10.0}   {:8.2}",
                r.libsumo,
                greenwave_rate / r.libsumo
            );
            println!(
                "  (sumo-rl {}, SUMO {}, {} agents, action every {} s, random actions)",
                r.version, r.sumo_version, r.agents, r.delta_time
            );
        }
        Err(why) => println!("  (no sumo-rl reference: {why})"),
    }
    println!("aims for greenwave's SumoSim (interval mode; per-step mode in brackets):");
    let aim = |name: &str, other: f64, want: f64| {
        let got = greenwave_rate / other;
        let verdict = if got >= want { "met" } else { "MISSED" };
        println!(
            "  ≥ {want:5.2} × {name:24} {got:8.2}  {verdict:6}  ({:.2})",
            per_step_rate / other
        );
    };
    aim("SUMO standalone", standalone, AIM_VS_STANDALONE);
    if let Ok(r) = &reference {
        aim("sumo-rl over TraCI", r.traci, AIM_VS_TRACI);
        aim("sumo-rl with libsumo", r.libsumo, AIM_VS_LIBSUMO);
    }
    Ok(())
}

/// A scenario argument as greenwave's catalog (`src/catalog.rs`) resolves a
/// cached name: `group/name` under `$GREENWAVE_CACHE`, else under the
/// user's cache folder plus `greenwave`; anything else is a folder.
fn resolve(spec: &str) -> Result<PathBuf, Error> {
    let cache = match std::env::var_os("GREENWAVE_CACHE") {
        Some(v) if !v.is_empty() => PathBuf::from(v),
        _ => dirs::cache_dir()
            .unwrap_or_else(std::env::temp_dir)
            .join("greenwave"),
    };
    let rel = Path::new(spec);
    let plain = rel.components().count() == 2
        && rel
            .components()
            .all(|c| matches!(c, std::path::Component::Normal(_)));
    if plain && cache.join(rel).is_dir() {
        return Ok(cache.join(rel));
    }
    if rel.is_dir() {
        return Ok(rel.to_path_buf());
    }
    Err(format!(
        "scenario '{spec}' is neither cached under {} nor a folder; \
         `greenwave scenario fetch resco` caches the RESCO scenarios (resco/cologne8, ...)",
        cache.display()
    )
    .into())
}

/// Wall seconds of one standalone SUMO run on the scenario's files, with
/// the same outputs SumoSim asks for (tripinfo) and no TraCI port.
fn run_standalone(scenario: &Scenario, seed: u64) -> Result<f64, Error> {
    let sumo = SumoBinary::find()?;
    let work = tempfile::tempdir()?;
    let files = scenario_files(scenario, work.path())?;
    let mut cmd = sumo.command();
    cmd.args(&files)
        .args(run_args(scenario, seed))
        .args(QUIET_ARGS)
        .args(tripinfo_args(&work.path().join("standalone.tripinfo.xml")))
        .stdout(std::process::Stdio::null());
    let t = Instant::now();
    let out = cmd.stderr(std::process::Stdio::piped()).output()?;
    let wall = t.elapsed().as_secs_f64();
    if !out.status.success() {
        return Err(format!(
            "standalone SUMO ({}) failed with {}: {}",
            sumo.path().display(),
            out.status,
            String::from_utf8_lossy(&out.stderr)
        )
        .into());
    }
    Ok(wall)
}

/// Wall seconds and round trips of one episode through SumoSim in `mode`:
/// detector intervals taken and random phase durations set every episode
/// step, as a training worker's episode does.
fn run_sumo_sim(scenario: &Scenario, seed: u64, mode: StepMode) -> Result<Episode, Error> {
    let cfg = &scenario.config;
    let layout = PhaseLayout::from_scenario(scenario);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let t = Instant::now();
    let (self0, children0) = (
        cpu_seconds(libc::RUSAGE_SELF),
        cpu_seconds(libc::RUSAGE_CHILDREN),
    );
    let opts = SumoOptions {
        mode,
        ..SumoOptions::default()
    };
    let mut sim = SumoSim::new(scenario, seed, opts)?;
    let mut until = cfg.begin;
    while !sim.finished() {
        let factors: Vec<f64> = (0..layout.n_actions())
            .map(|_| rng.gen_range(0.2..3.0))
            .collect();
        for (t, durations) in layout.tls.iter().zip(layout.adjust(&factors)) {
            sim.set_phase_durations(t.tl_index, &durations)?;
        }
        until += cfg.episode_step;
        sim.advance_to(until)?;
        sim.take_detector_intervals()?;
    }
    sim.summary()?;
    let trips = sim.round_trips();
    // Dropping waits for SUMO, so its CPU time is in RUSAGE_CHILDREN.
    drop(sim);
    Ok(Episode {
        wall: t.elapsed().as_secs_f64(),
        round_trips: trips,
        client_cpu: cpu_seconds(libc::RUSAGE_SELF) - self0,
        sumo_cpu: cpu_seconds(libc::RUSAGE_CHILDREN) - children0,
    })
}

/// One SumoSim episode's costs.
struct Episode {
    wall: f64,
    round_trips: u64,
    /// CPU seconds of this process: where greenwave's own share shows.
    client_cpu: f64,
    /// CPU seconds of SUMO: the simulation plus serving TraCI.
    sumo_cpu: f64,
}

/// User plus system CPU seconds of this process or its waited-for children.
fn cpu_seconds(who: libc::c_int) -> f64 {
    // SAFETY: getrusage only writes the struct it is given.
    let mut u: libc::rusage = unsafe { std::mem::zeroed() };
    unsafe { libc::getrusage(who, &mut u) };
    let t = |v: libc::timeval| v.tv_sec as f64 + v.tv_usec as f64 * 1e-6;
    t(u.ru_utime) + t(u.ru_stime)
}

/// sumo-rl's figures from `.cache/bench/sumo_rl.json`.
struct Reference {
    traci: f64,
    libsumo: f64,
    version: String,
    sumo_version: String,
    agents: u64,
    delta_time: f64,
}

/// Reads the reference and checks it ran the same network, routes, times
/// and step length as this scenario: a figure from other settings is no
/// comparison.
fn sumo_rl_reference(scenario: &Scenario, dir: &Path) -> Result<Reference, String> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../.cache/bench/sumo_rl.json");
    let run = "run scripts/bench/run-sumo-rl-reference for figures 3 and 4";
    let text = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot read {} ({e}); {run}", path.display()))?;
    let v: serde_json::Value = serde_json::from_str(&text)
        .map_err(|e| format!("{}: not JSON ({e}); {run}", path.display()))?;
    let num = |key: &str| {
        v[key]
            .as_f64()
            .ok_or_else(|| format!("{}: '{key}' is missing or not a number", path.display()))
    };
    let rate = |mode: &str| {
        v[mode]["sim_s_per_s"].as_f64().ok_or_else(|| {
            format!(
                "{}: '{mode}.sim_s_per_s' is missing or not a number",
                path.display()
            )
        })
    };
    let cfg = &scenario.config;
    for (key, want) in [
        ("begin", cfg.begin),
        ("end", cfg.end),
        ("step_length", cfg.step_length),
    ] {
        let got = num(key)?;
        if (got - want).abs() > 1e-9 {
            return Err(format!(
                "{} was measured with {key} {got}, this scenario has {want}; {run}",
                path.display()
            ));
        }
    }
    let net = dir.join(&cfg.net_file);
    let same_net = v["net"]
        .as_str()
        .map(|n| Path::new(n).canonicalize().ok() == net.canonicalize().ok())
        .unwrap_or(false);
    if !same_net {
        return Err(format!(
            "{} was measured on network {}, this scenario's is {}; {run}",
            path.display(),
            v["net"],
            net.display()
        ));
    }
    Ok(Reference {
        traci: rate("traci")?,
        libsumo: rate("libsumo_as_traci")?,
        version: v["sumo_rl"].as_str().unwrap_or("?").to_string(),
        sumo_version: v["eclipse_sumo"].as_str().unwrap_or("?").to_string(),
        agents: v["traci"]["agents"].as_u64().unwrap_or(0),
        delta_time: num("delta_time")?,
    })
}
