//! `greenwave compare --explain`: where the built-in engine's run of a
//! scenario jams. Runs the engine again on each compared seed (the same,
//! deterministic run) and reports every gridlock it passes through: the
//! vehicles standing for `GRIDLOCK_STANDING_S` or more in a cycle of waits,
//! which lane each stands on and what blocks whom, with when the cycle was
//! first seen. Beside it, both backends' teleport counts per seed.

use anyhow::{Context, Result};
use serde_json::{json, Value};

use common::model::Scenario;
use worker::backend::Simulation;
use worker::micro::MicroSim;

/// A cycle counts as a gridlock once its every vehicle has stood this long (s).
pub const GRIDLOCK_STANDING_S: f64 = 60.0;

/// How often the run is searched for gridlocks, in simulated s.
const LOOK_EVERY_S: f64 = 10.0;

/// The explanation of a compare report: `micro_gridlocks` (per seed, each
/// distinct cycle with `first_seen_s`, `standing_s` and its `waits`),
/// `teleports` per seed on both backends.
pub fn explain(scenario: &Scenario, seeds: &[u64], report: &Value) -> Result<Value> {
    let mut gridlocks = Vec::new();
    for &seed in seeds {
        let mut sim = MicroSim::new(scenario, seed)
            .with_context(|| format!("{}: seed {seed} on micro", scenario.config.name))?;
        let mut seen: Vec<(Vec<String>, Value)> = Vec::new();
        while !sim.finished() {
            let until = sim.time() + LOOK_EVERY_S;
            sim.advance_to(until)?;
            for g in sim.gridlocks(GRIDLOCK_STANDING_S) {
                let mut lanes: Vec<String> = g.waits.iter().map(|w| w.lane.clone()).collect();
                lanes.sort();
                match seen.iter_mut().find(|(l, _)| *l == lanes) {
                    Some((_, v)) => v["standing_s"] = json!(g.standing_s()),
                    None => seen.push((
                        lanes,
                        json!({
                            "seed": seed,
                            "first_seen_s": sim.time(),
                            "standing_s": g.standing_s(),
                            "description": g.describe(),
                            "waits": g.waits,
                        }),
                    )),
                }
            }
        }
        gridlocks.extend(seen.into_iter().map(|(_, v)| v));
    }
    let teleports = |backend: &str| -> Value {
        report["per_seed"][backend]
            .as_array()
            .map(|runs| runs.iter().map(|r| r["teleports"].clone()).collect())
            .unwrap_or_default()
    };
    Ok(json!({
        "gridlock_standing_s": GRIDLOCK_STANDING_S,
        "micro_gridlocks": gridlocks,
        "teleports": {"micro": teleports("micro"), "sumo": teleports("sumo")},
    }))
}

/// The readable lines of an explanation.
pub fn print(out: &mut impl std::io::Write, e: &Value) -> std::io::Result<()> {
    let fmt = |v: &Value| -> String {
        v.as_array()
            .map(|a| {
                a.iter()
                    .map(|x| x.to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            })
            .unwrap_or_default()
    };
    writeln!(
        out,
        "  teleports per seed: micro [{}], sumo [{}]",
        fmt(&e["teleports"]["micro"]),
        fmt(&e["teleports"]["sumo"])
    )?;
    let gridlocks = e["micro_gridlocks"].as_array().cloned().unwrap_or_default();
    if gridlocks.is_empty() {
        return writeln!(
            out,
            "  micro: no gridlock (no cycle of waits standing {GRIDLOCK_STANDING_S:.0} s or more)"
        );
    }
    writeln!(
        out,
        "  micro: {} gridlock{} (cycles of waits standing {GRIDLOCK_STANDING_S:.0} s or more):",
        gridlocks.len(),
        if gridlocks.len() == 1 { "" } else { "s" }
    )?;
    for g in &gridlocks {
        writeln!(
            out,
            "    seed {}, from t={} s, longest {:.0} s: {}",
            g["seed"],
            g["first_seen_s"],
            g["standing_s"].as_f64().unwrap_or(f64::NAN),
            g["description"].as_str().unwrap_or("?")
        )?;
    }
    Ok(())
}
