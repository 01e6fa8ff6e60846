//! Where the built-in engine and SUMO disagree: per lane, the vehicle-seconds
//! spent on it, the standing (waiting) seconds, the vehicles that left it
//! downstream and those that changed lane away from it, from one run of each on
//! the same files and seed under the fixed programs. SUMO's side comes from
//! its own `laneData` output. Prints the lanes with the largest differences
//! first; a diagnostic for the gaps `greenwave compare` reports.
//!
//!   cargo run --release -p greenwave-worker --example fidelity_lanes -- SCENARIO_DIR [SEED] [ROWS]
//!
//! e.g. `scenarios/network-b`, or a fetched city such as
//! `~/.cache/greenwave/resco/cologne1`.

use std::collections::HashMap;
use std::path::PathBuf;

use worker::backend::Simulation;
use worker::micro::MicroSim;
use worker::sumo::files::scenario_files;
use worker::sumo::process::{run_args, QUIET_ARGS};
use worker::sumo::SumoBinary;

type Error = Box<dyn std::error::Error>;

/// Vehicle-seconds, standing seconds, vehicles that left downstream and
/// vehicles that changed lane away, on one lane.
type Times = (f64, f64, f64, f64);
/// `Times` per lane id.
type LaneTimes = HashMap<String, Times>;

fn main() -> Result<(), Error> {
    let mut args = std::env::args().skip(1);
    let dir = PathBuf::from(
        args.next()
            .ok_or("usage: fidelity_lanes SCENARIO_DIR [SEED] [ROWS]")?,
    );
    let seed: u64 = args.next().map(|s| s.parse()).transpose()?.unwrap_or(1);
    let rows: usize = args.next().map(|s| s.parse()).transpose()?.unwrap_or(20);
    let scenario = common::scenario::load(&dir)?;
    let micro = run_micro(&scenario, seed)?;
    let sumo = run_sumo(&scenario, seed)?;

    let total = |t: &LaneTimes| t.values().fold((0.0, 0.0), |a, v| (a.0 + v.0, a.1 + v.1));
    let (mv, ms) = total(&micro);
    let (sv, ss) = total(&sumo);
    println!(
        "{}: seed {seed}; vehicle-seconds micro {mv:.0} / sumo {sv:.0}, standing micro {ms:.0} / sumo {ss:.0} (junction-internal lanes, named ':…', included: their 'left' counts each movement)",
        scenario.config.name
    );
    let mut diffs: Vec<(&String, Times, Times)> = sumo
        .keys()
        .chain(micro.keys())
        .collect::<std::collections::BTreeSet<_>>()
        .into_iter()
        .map(|l| {
            let m = micro.get(l).copied().unwrap_or_default();
            let s = sumo.get(l).copied().unwrap_or_default();
            (l, m, s)
        })
        .collect();
    diffs.sort_by(|a, b| (b.1 .0 - b.2 .0).abs().total_cmp(&(a.1 .0 - a.2 .0).abs()));
    println!(
        "{:<12} {:>9} {:>9} {:>9} {:>9} {:>7} {:>7} {:>7} {:>7}",
        "lane", "veh-s m", "veh-s s", "stand m", "stand s", "left m", "left s", "lc m", "lc s"
    );
    for (lane, m, s) in diffs.into_iter().take(rows) {
        println!(
            "{lane:<12} {:>9.0} {:>9.0} {:>9.0} {:>9.0} {:>7.0} {:>7.0} {:>7.0} {:>7.0}",
            m.0, s.0, m.1, s.1, m.2, s.2, m.3, s.3
        );
    }
    Ok(())
}

fn run_micro(scenario: &common::model::Scenario, seed: u64) -> Result<LaneTimes, Error> {
    let mut sim = MicroSim::new(scenario, seed)?;
    let dt = sim.step_length();
    let lanes = &scenario.net.lanes;
    let mut times: Vec<Times> = vec![(0.0, 0.0, 0.0, 0.0); lanes.len()];
    // Where each vehicle was after the previous step.
    let mut was_on: HashMap<String, usize> = HashMap::new();
    while !sim.finished() {
        sim.step();
        let mut now_on: HashMap<String, usize> = HashMap::with_capacity(was_on.len());
        for (l, t) in times.iter_mut().enumerate() {
            for (id, _, speed) in sim.vehicles_on_lane(l) {
                t.0 += dt;
                // SUMO's waiting time counts speeds below 0.1 m/s.
                if speed < 0.1 {
                    t.1 += dt;
                }
                now_on.insert(id.to_string(), l);
            }
        }
        for (id, &from) in &was_on {
            match now_on.get(id) {
                Some(&to) if to == from => {}
                // A move within the same edge is a lane change.
                Some(&to) if lanes[to].edge == lanes[from].edge => times[from].3 += 1.0,
                // Moved downstream, or arrived.
                _ => times[from].2 += 1.0,
            }
        }
        was_on = now_on;
    }
    Ok(times
        .into_iter()
        .enumerate()
        .filter(|(_, t)| t.0 > 0.0)
        .map(|(l, t)| (scenario.net.lanes[l].id.clone(), t))
        .collect())
}

fn run_sumo(scenario: &common::model::Scenario, seed: u64) -> Result<LaneTimes, Error> {
    let cfg = &scenario.config;
    let sumo = SumoBinary::find()?;
    let work = tempfile::tempdir()?;
    let out = work.path().join("lanes.xml");
    let lane_data = work.path().join("lanes.add.xml");
    std::fs::write(
        &lane_data,
        format!(
            "<additional>\n    <laneData id=\"fidelity\" file=\"{}\" period=\"{}\" withInternal=\"true\"/>\n</additional>\n",
            out.display(),
            cfg.end - cfg.begin
        ),
    )?;
    let mut files = scenario_files(scenario, work.path())?;
    match files.iter().position(|a| a == "-a") {
        Some(i) => files[i + 1] = format!("{},{}", files[i + 1], lane_data.display()),
        None => files.extend(["-a".to_string(), lane_data.display().to_string()]),
    }
    let status = sumo
        .command()
        .args(&files)
        .args(run_args(scenario, seed))
        .args(QUIET_ARGS)
        .status()?;
    if !status.success() {
        return Err(format!("{} exited with {status}", sumo.path().display()).into());
    }
    let text = std::fs::read_to_string(&out)?;
    let doc = roxmltree::Document::parse(&text).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut times = LaneTimes::new();
    for lane in doc.descendants().filter(|n| n.has_tag_name("lane")) {
        let num = |a: &str| {
            lane.attribute(a)
                .and_then(|v| v.parse::<f64>().ok())
                .unwrap_or(0.0)
        };
        let id = lane.attribute("id").unwrap_or_default().to_string();
        let e = times.entry(id).or_default();
        e.0 += num("sampledSeconds");
        e.1 += num("waitingTime");
        e.2 += num("left") + num("arrived");
        e.3 += num("laneChangedFrom");
    }
    Ok(times)
}
