//! `greenwave compare --explain`: where the built-in engine's run of a
//! scenario jams. Runs the engine again on each compared seed (the same,
//! deterministic run) and reports every gridlock it passes through: the
//! vehicles standing for `GRIDLOCK_STANDING_S` or more in a cycle of waits,
//! which lane each stands on and what blocks whom, with when the cycle was
//! first seen. Beside it, both backends' teleport counts per seed, and
//! where the two backends' traffic differs edge by edge: per edge and per
//! lane (junction-internal ones included), the vehicles that entered, the
//! vehicle-seconds standing (speed below 0.1 m/s), the mean number of
//! standing vehicles and the standing time per vehicle, of the engine
//! ([`worker::micro::EdgeData`]) against SUMO's own `laneData` on the same
//! files and seeds, means over the seeds, largest standing difference first.
//! Under a controller (`--mode phases --controller C`) the compared runs
//! record their agents' traffic themselves and the gridlock search is left
//! out.

use anyhow::{Context, Result};
use serde_json::{json, Value};

use common::model::Scenario;
use common::sumo::meandata::{MeanData, Traffic};
use worker::backend::Simulation;
use worker::micro::MicroSim;

/// A cycle counts as a gridlock once its every vehicle has stood this long (s).
pub const GRIDLOCK_STANDING_S: f64 = 60.0;

/// How often the run is searched for gridlocks, in simulated s.
const LOOK_EVERY_S: f64 = 10.0;

/// Edges (and lanes) listed in the readable explanation; the JSON has all.
const WORST_ROWS: usize = 10;

/// The explanation of a compare report: `micro_gridlocks` (per seed, each
/// distinct cycle with `first_seen_s`, `standing_s` and its `waits`),
/// `teleports` per seed on both backends, and `edges` and `lanes`: every
/// edge and lane either backend used with both backends' figures
/// ([`traffic_rows`]).
pub fn explain(scenario: &Scenario, seeds: &[u64], report: &Value) -> Result<Value> {
    let mut gridlocks = Vec::new();
    let mut micro_data = Vec::new();
    let mut sumo_data = Vec::new();
    for &seed in seeds {
        let mut sim = MicroSim::new(scenario, seed)
            .with_context(|| format!("{}: seed {seed} on micro", scenario.config.name))?;
        sim.record_traffic();
        let mut seen: Vec<(Vec<String>, Value)> = Vec::new();
        while !sim.finished() {
            sim.advance_to((sim.time() + LOOK_EVERY_S).min(scenario.config.end))?;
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
        micro_data.push(
            sim.traffic(&scenario.net)?
                .expect("the engine records its traffic once asked to"),
        );
        sumo_data.push(
            worker::sumo::lane_data::sumo_lane_data(scenario, seed).with_context(|| {
                format!(
                    "{}: seed {seed} on sumo, for its laneData",
                    scenario.config.name
                )
            })?,
        );
    }
    let mut e = traffic_explanation(report, &micro_data, &sumo_data);
    e["micro_gridlocks"] = json!(gridlocks);
    Ok(e)
}

/// The explanation of a compare report run under a controller, from the
/// agents' traffic the compared runs recorded (per seed, micro's and
/// SUMO's: `compare::compare_recorded`): `teleports`, `edges` and `lanes`
/// as [`explain`] gives them. The engine's gridlock search runs under the
/// own programs only (`micro_gridlocks` is absent).
pub fn explain_recorded(report: &Value, traffic: &[Vec<MeanData>; 2]) -> Value {
    let mut e = traffic_explanation(report, &traffic[0], &traffic[1]);
    e["control"] = report["control"].clone();
    e
}

/// `teleports` per seed on both backends from `report`, and the traffic
/// rows of the seeds' mean figures ([`traffic_rows`]).
fn traffic_explanation(report: &Value, micro: &[MeanData], sumo: &[MeanData]) -> Value {
    let (micro, sumo) = (MeanData::mean(micro), MeanData::mean(sumo));
    let teleports = |backend: &str| -> Value {
        report["per_seed"][backend]
            .as_array()
            .map(|runs| runs.iter().map(|r| r["teleports"].clone()).collect())
            .unwrap_or_default()
    };
    json!({
        "gridlock_standing_s": GRIDLOCK_STANDING_S,
        "teleports": {"micro": teleports("micro"), "sumo": teleports("sumo")},
        "period_s": sumo.period_s,
        "edges": traffic_rows(&micro.edges, &sumo.edges, sumo.period_s),
        "lanes": traffic_rows(&micro.lanes, &sumo.lanes, sumo.period_s),
    })
}

/// One row per id either side has: `id`, `micro` and `sumo` (`entered`,
/// `departed`, `vehicles_in` (the two summed), `sampled_s`, `waiting_s`, `time_loss_s`, and
/// `mean_standing`: standing vehicle-seconds over the period, the mean
/// number of standing vehicles; `waiting_per_vehicle_s`: standing seconds
/// per vehicle that came onto it) and `waiting_diff_s` (micro − sumo),
/// largest |difference| first.
pub fn traffic_rows(
    micro: &std::collections::BTreeMap<String, Traffic>,
    sumo: &std::collections::BTreeMap<String, Traffic>,
    period_s: f64,
) -> Value {
    let side = |t: &Traffic| {
        json!({
            "entered": t.entered,
            "departed": t.departed,
            "vehicles_in": t.entered + t.departed,
            "sampled_s": t.sampled_s,
            "waiting_s": t.waiting_s,
            "time_loss_s": t.time_loss_s,
            "mean_standing": if period_s > 0.0 { t.waiting_s / period_s } else { 0.0 },
            "waiting_per_vehicle_s": t.waiting_per_vehicle_s(),
        })
    };
    let ids: std::collections::BTreeSet<&String> = micro.keys().chain(sumo.keys()).collect();
    let mut rows: Vec<(f64, Value)> = ids
        .into_iter()
        .map(|id| {
            let m = micro.get(id).copied().unwrap_or_default();
            let s = sumo.get(id).copied().unwrap_or_default();
            let diff = m.waiting_s - s.waiting_s;
            let row =
                json!({"id": id, "micro": side(&m), "sumo": side(&s), "waiting_diff_s": diff});
            (diff, row)
        })
        .collect();
    rows.sort_by(|a, b| b.0.abs().total_cmp(&a.0.abs()));
    rows.into_iter().map(|(_, r)| r).collect()
}

/// The readable table of the first `WORST_ROWS` rows of `traffic_rows`.
fn print_rows(out: &mut impl std::io::Write, what: &str, rows: &Value) -> std::io::Result<()> {
    let rows = rows.as_array().cloned().unwrap_or_default();
    if rows.is_empty() {
        return Ok(());
    }
    writeln!(
        out,
        "  {what} where standing differs most (micro / sumo, means over seeds; ':' inside junctions):"
    )?;
    writeln!(
        out,
        "    {:<24} {:>15} {:>17} {:>13} {:>15} {:>17}",
        what.trim_end_matches('s'),
        "vehicles in",
        "standing veh-s",
        "mean standing",
        "standing s/veh",
        "time loss s"
    )?;
    let f = |r: &Value, side: &str, k: &str| r[side][k].as_f64().unwrap_or(f64::NAN);
    for r in rows.iter().take(WORST_ROWS) {
        let pair = |k: &str, prec: usize| {
            format!("{:.prec$} / {:.prec$}", f(r, "micro", k), f(r, "sumo", k))
        };
        writeln!(
            out,
            "    {:<24} {:>15} {:>17} {:>13} {:>15} {:>17}",
            r["id"].as_str().unwrap_or("?"),
            pair("vehicles_in", 0),
            pair("waiting_s", 0),
            pair("mean_standing", 1),
            pair("waiting_per_vehicle_s", 1),
            pair("time_loss_s", 0),
        )?;
    }
    Ok(())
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
    print_rows(out, "edges", &e["edges"])?;
    print_rows(out, "lanes", &e["lanes"])?;
    let Some(gridlocks) = e["micro_gridlocks"].as_array().cloned() else {
        return writeln!(
            out,
            "  micro: no gridlock search under {} (it runs under the own programs)",
            e["control"].as_str().unwrap_or("a controller")
        );
    };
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
