//! `greenwave compare`: how closely the built-in engine reproduces Eclipse
//! SUMO. Runs one scenario with the same seeds on both backends under the
//! scenario's own signal programs, or (`--mode phases --controller C`)
//! under a `phases` controller, averages every `simulate --json` measure
//! over the seeds and reports the relative difference (micro − sumo) / sumo
//! of the three measures training depends on, each against its target, and
//! the vehicles never inserted.

use std::time::Instant;

use anyhow::{bail, Context, Result};
use serde_json::{json, Map, Value};

use common::model::Scenario;
use common::sumo::meandata::MeanData;

use crate::simulate::Controller;
use worker::backend::BackendKind;

#[derive(clap::Args)]
pub struct Args {
    /// Built-in name, cached name (resco/cologne8) or folder.
    #[arg(long, required_unless_present = "corpus", conflicts_with = "corpus")]
    pub scenario: Option<String>,
    /// Number of seeds; runs seeds 1..=K on each backend.
    #[arg(long, default_value_t = 5)]
    pub seeds: u64,
    /// Print one JSON object instead of the readable table.
    #[arg(long)]
    pub json: bool,
    /// Also say where the built-in engine jams: every gridlock (vehicles
    /// standing 60 s or more in a cycle of waits, with what blocks whom)
    /// its runs pass through, both backends' teleports per seed, and the
    /// edges and lanes where the two differ most: vehicles entered,
    /// standing vehicle-seconds, mean standing vehicles, standing seconds
    /// per vehicle and time loss, against SUMO's laneData from one more
    /// SUMO run per seed (`explain` in the JSON). Under `--mode phases
    /// --controller C` the compared agents' own traffic, no gridlock search.
    #[arg(long, conflicts_with = "corpus")]
    pub explain: bool,
    /// What controls the lights in the compared runs: `splits`, the
    /// scenario's own programs (one plain run per seed and backend); or
    /// `phases`, the `--controller`'s phase selection (the agent of a
    /// `simulate --mode phases` run, on each backend).
    #[arg(long, value_enum, default_value = "splits")]
    pub mode: crate::simulate::Mode,
    /// `--mode phases`: fixed (the own program), max-pressure, greedy,
    /// random, policy:STATE_DIR or policy-best:STATE_DIR.
    #[arg(long, default_value = "fixed")]
    pub controller: Controller,
    /// Simulate at most this many seconds from the scenario's begin (both
    /// backends), for folders published with very long runs (sumo-rl's end
    /// at 100,000 s or more).
    #[arg(long, conflicts_with = "corpus", value_name = "SECONDS")]
    pub duration: Option<f64>,
    #[command(flatten)]
    pub corpus: crate::corpus::CorpusArgs,
}

/// One compared measure: the field of the simulate report it reads, the
/// name it has in `rel_diff`, and the largest relative difference that
/// still counts as agreement.
pub(crate) struct Target {
    pub(crate) field: &'static str,
    pub(crate) name: &'static str,
    /// Largest |(micro − sumo) / sumo| that counts as agreement. Travel
    /// time and delay drive the rewards, so 15 % keeps learned policies
    /// transferable; arrivals measure throughput and must agree closer.
    pub(crate) tolerance: f64,
}

pub(crate) const TARGETS: [Target; 3] = [
    Target {
        field: "mean_travel_time_s",
        name: "mean_travel_time",
        tolerance: 0.15,
    },
    Target {
        field: "mean_delay_s",
        name: "mean_delay",
        tolerance: 0.15,
    },
    Target {
        field: "vehicles_arrived",
        name: "vehicles_arrived",
        tolerance: 0.05,
    },
];

/// Vehicles never inserted (`vehicles_waiting` at the end) agree when the
/// two backends differ by at most this share of the vehicles due (SUMO's
/// inserted plus never inserted), or by at most
/// [`NEVER_INSERTED_SLACK`] vehicles: a starved entry shows here first.
pub(crate) const NEVER_INSERTED_TOLERANCE: f64 = 0.01;
pub(crate) const NEVER_INSERTED_SLACK: f64 = 5.0;

/// What controls the lights in a compared run.
#[derive(Debug, Clone)]
pub(crate) enum Control {
    /// The scenario's own programs: `simulate --controller fixed`.
    OwnPrograms,
    /// A `phases` controller in the agent simulation of a paired
    /// `simulate --mode phases` run; its agent's measures are compared.
    Phases(Controller),
}

impl Control {
    fn describe(&self) -> String {
        match self {
            Control::OwnPrograms => "own signal programs".into(),
            Control::Phases(c) => format!("--mode phases --controller {}", c.name()),
        }
    }
}

/// Scalar measures shown in the readable table, in this order.
const TABLE_FIELDS: [&str; 10] = [
    "vehicles_inserted",
    "vehicles_arrived",
    "vehicles_unfinished",
    "vehicles_waiting",
    "mean_travel_time_s",
    "mean_delay_s",
    "vehicle_steps",
    "teleports",
    "sim_seconds",
    "wall_seconds",
];

pub fn run(args: Args) -> Result<()> {
    if args.seeds == 0 {
        bail!("--seeds 0: expected at least one seed");
    }
    // Fail before the micro runs rather than after them.
    worker::sumo::find_sumo()
        .map_err(|e| anyhow::anyhow!("{e}"))
        .context("greenwave compare needs Eclipse SUMO; install it with scripts/setup-sumo")?;
    let seeds: Vec<u64> = (1..=args.seeds).collect();
    let control = match args.mode {
        crate::simulate::Mode::Splits if args.controller != Controller::Fixed => bail!(
            "--controller {}: compare --mode splits compares the own programs; \
             a controller is compared with --mode phases",
            args.controller.name()
        ),
        crate::simulate::Mode::Splits => Control::OwnPrograms,
        crate::simulate::Mode::Phases if args.controller == Controller::Webster => bail!(
            "--controller webster re-splits each junction's cycle: compare --mode phases \
             takes fixed, max-pressure, greedy, random or a trained phases run"
        ),
        crate::simulate::Mode::Phases => Control::Phases(args.controller.clone()),
    };
    if let Some(cases) = args.corpus.corpus {
        return crate::corpus::run(&args.corpus, cases, &seeds, &control, args.json);
    }
    let spec = args
        .scenario
        .as_deref()
        .context("--scenario or --corpus is required")?;
    let dir = crate::catalog::resolve(spec)?;
    let mut scenario =
        common::scenario::load(&dir).with_context(|| format!("loading scenario '{spec}'"))?;
    crate::simulate::cap_duration(&mut scenario, args.duration, "compare")?;
    if let Some(first) = scenario.unmodelled.first() {
        anyhow::bail!("{}", worker::micro::unmodelled_message(&scenario, first));
    }
    let unsupported = crate::engine_support::check(&scenario);
    for u in &unsupported {
        eprintln!(
            "compare {}: warning: the built-in engine does not model {u}; expect a mismatch",
            scenario.config.name
        );
    }
    // Under a controller the explanation reads the compared runs' own
    // traffic; under the own programs it runs the engine again to search it
    // for gridlocks.
    let record = args.explain && matches!(control, Control::Phases(_));
    let (mut result, traffic) = compare_recorded(&scenario, &seeds, &control, true, record)?;
    result["unsupported"] = unsupported
        .iter()
        .map(|u| json!({"kind": u.kind, "detail": u.detail}))
        .collect();
    if record {
        result["explain"] = crate::explain::explain_recorded(&result, &traffic);
    } else if args.explain {
        result["explain"] = crate::explain::explain(&scenario, &seeds, &result)?;
    }

    use std::io::Write;
    let mut out = std::io::stdout().lock();
    if args.json {
        writeln!(out, "{}", serde_json::to_string(&result)?)?;
    } else {
        print_readable(&mut out, &result)?;
        if args.explain {
            crate::explain::print(&mut out, &result["explain"])?;
        }
    }
    Ok(())
}

/// A run of one backend that failed, as the context of its error, so that
/// a caller can tell which backend it was.
#[derive(Debug)]
pub(crate) struct RunFailed {
    pub scenario: String,
    pub seed: u64,
    pub backend: &'static str,
}

impl std::fmt::Display for RunFailed {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{}: seed {} on {}",
            self.scenario, self.seed, self.backend
        )
    }
}

/// Runs `scenario` with every seed on both backends under `control` and
/// builds the compare report ([`summarize`]) with the SUMO options used.
/// `progress` prints a line per run to stderr.
pub(crate) fn compare_scenario(
    scenario: &Scenario,
    seeds: &[u64],
    control: &Control,
    progress: bool,
) -> Result<Value> {
    Ok(compare_recorded(scenario, seeds, control, progress, false)?.0)
}

/// [`compare_scenario`], and with `record` (under a controller) each
/// backend's agent traffic per lane and edge, one per seed: micro's, then
/// SUMO's.
pub(crate) fn compare_recorded(
    scenario: &Scenario,
    seeds: &[u64],
    control: &Control,
    progress: bool,
    record: bool,
) -> Result<(Value, [Vec<MeanData>; 2])> {
    let mut traffic: [Vec<MeanData>; 2] = [Vec::new(), Vec::new()];
    let mut per_seed: [Vec<Value>; 2] = [Vec::new(), Vec::new()];
    for (i, &seed) in seeds.iter().enumerate() {
        for (slot, backend) in [BackendKind::Micro, BackendKind::Sumo]
            .into_iter()
            .enumerate()
        {
            let name = backend.name();
            let started = Instant::now();
            let failed = || RunFailed {
                scenario: scenario.config.name.clone(),
                seed,
                backend: name,
            };
            let value = match control {
                Control::OwnPrograms => serde_json::to_value(
                    crate::simulate::run_once(scenario, backend, &Controller::Fixed, seed)
                        .context(failed())?,
                )?,
                Control::Phases(c) => {
                    let (report, recorded) = crate::simulate::phases::episode_recorded(
                        scenario,
                        backend,
                        seed,
                        c,
                        &Default::default(),
                        record,
                    )
                    .context(failed())?;
                    traffic[slot].extend(recorded);
                    // The agent's measures, as a plain run reports them.
                    let mut v = serde_json::to_value(&report.agent)?;
                    v["scenario"] = json!(scenario.config.name);
                    v["backend"] = json!(name);
                    v["seed"] = json!(seed);
                    v["wall_seconds"] = json!(report.wall_seconds);
                    v
                }
            };
            if progress {
                eprintln!(
                    "compare {}: seed {seed} ({}/{}) on {name}: {} arrived, mean travel time {:.1} s, {:.2} s wall",
                    scenario.config.name,
                    i + 1,
                    seeds.len(),
                    value["vehicles_arrived"],
                    value["mean_travel_time_s"].as_f64().unwrap_or(f64::NAN),
                    started.elapsed().as_secs_f64()
                );
            }
            per_seed[slot].push(value);
        }
    }
    let [micro_runs, sumo_runs] = per_seed;
    let mut result = summarize(seeds, micro_runs, sumo_runs)?;
    result["sumo_options"] = crate::sumo_options::describe(scenario);
    result["control"] = json!(control.describe());
    Ok((result, traffic))
}

/// Builds the compare report from each backend's per-seed simulate reports
/// (same seeds, same order).
pub(crate) fn summarize(
    seeds: &[u64],
    micro_runs: Vec<Value>,
    sumo_runs: Vec<Value>,
) -> Result<Value> {
    let micro = mean_report(&micro_runs, seeds)?;
    let sumo = mean_report(&sumo_runs, seeds)?;
    let mut rel = Map::new();
    let mut within = Map::new();
    let mut tolerances = Map::new();
    for t in &TARGETS {
        let m = micro[t.field].as_f64();
        let s = sumo[t.field].as_f64();
        let (Some(m), Some(s)) = (m, s) else {
            bail!("the mean reports lack the numeric measure '{}'", t.field);
        };
        let d = rel_diff(m, s);
        rel.insert(t.name.into(), d.map_or(Value::Null, Value::from));
        within.insert(
            t.name.into(),
            Value::Bool(d.is_some_and(|d| d.abs() <= t.tolerance)),
        );
        tolerances.insert(t.name.into(), Value::from(t.tolerance));
    }
    let all = within.values().all(|v| v == &Value::Bool(true));
    // Never inserted: an absolute difference against the vehicles due,
    // reported beside the three targets.
    let never = |r: &Value| r["vehicles_waiting"].as_f64().unwrap_or(0.0);
    let due = sumo["vehicles_inserted"].as_f64().unwrap_or(0.0) + never(&sumo);
    let never_diff = never(&micro) - never(&sumo);
    let never_allowed = (NEVER_INSERTED_TOLERANCE * due).max(NEVER_INSERTED_SLACK);
    Ok(json!({
        "scenario": micro["scenario"],
        "seeds": seeds,
        "micro": micro,
        "sumo": sumo,
        "rel_diff": rel,
        "tolerance": tolerances,
        "within_target": within,
        "all_within_target": all,
        "never_inserted": {
            "micro": never(&micro),
            "sumo": never(&sumo),
            "difference": never_diff,
            "allowed": never_allowed,
            "within": never_diff.abs() <= never_allowed,
        },
        "per_seed": {"micro": micro_runs, "sumo": sumo_runs},
    }))
}

/// (micro − sumo) / sumo; 0 when both are 0, none when only SUMO's is 0
/// (no finite relative difference exists).
pub(crate) fn rel_diff(micro: f64, sumo: f64) -> Option<f64> {
    if sumo == 0.0 {
        return (micro == 0.0).then_some(0.0);
    }
    Some((micro - sumo) / sumo)
}

/// Means over seeds of one backend's simulate reports: every numeric field
/// is averaged, text fields are kept from the first run, `seed` becomes
/// the list `seeds`. Detectors are matched by id; their counts are averaged
/// and their mean speeds pooled (count-weighted), so a seed in which a
/// detector saw nothing does not pull its speed towards 0.
fn mean_report(runs: &[Value], seeds: &[u64]) -> Result<Value> {
    let Some(first) = runs.first().and_then(Value::as_object) else {
        bail!("no simulate report to average");
    };
    let n = runs.len() as f64;
    let mut out = Map::new();
    for (key, v) in first {
        match (key.as_str(), v) {
            ("seed", _) => {
                out.insert("seeds".into(), json!(seeds));
            }
            ("detectors", _) => {
                out.insert(key.clone(), mean_detectors(runs)?);
            }
            (_, Value::Number(_)) => {
                let mut sum = 0.0;
                for r in runs {
                    sum += r[key].as_f64().with_context(|| {
                        format!("simulate report field '{key}' is not a number in every run")
                    })?;
                }
                out.insert(key.clone(), Value::from(sum / n));
            }
            _ => {
                out.insert(key.clone(), v.clone());
            }
        }
    }
    Ok(Value::Object(out))
}

fn mean_detectors(runs: &[Value]) -> Result<Value> {
    let empty = Vec::new();
    let first = runs[0]["detectors"].as_array().unwrap_or(&empty);
    let n = runs.len() as f64;
    let mut out = Vec::with_capacity(first.len());
    for d in first {
        let id = d["id"].as_str().context("a detector total without an id")?;
        let (mut count, mut speed_sum) = (0.0, 0.0);
        for r in runs {
            let found = r["detectors"]
                .as_array()
                .and_then(|ds| ds.iter().find(|x| x["id"] == id))
                .with_context(|| format!("detector '{id}' is missing from one run's report"))?;
            let c = found["count"].as_f64().unwrap_or(0.0);
            count += c;
            speed_sum += c * found["mean_speed"].as_f64().unwrap_or(0.0);
        }
        out.push(json!({
            "id": id,
            "lane": d["lane"],
            "count": count / n,
            "mean_speed": if count > 0.0 { speed_sum / count } else { 0.0 },
        }));
    }
    Ok(Value::Array(out))
}

fn print_readable(out: &mut impl std::io::Write, r: &Value) -> std::io::Result<()> {
    let seeds = r["seeds"].as_array().map_or(0, Vec::len);
    writeln!(
        out,
        "{}: built-in engine (micro) vs Eclipse SUMO, {}, means over {seeds} seeds",
        r["scenario"].as_str().unwrap_or("?"),
        r["control"].as_str().unwrap_or("own signal programs")
    )?;
    writeln!(
        out,
        "  {}",
        crate::sumo_options::summary_line(&r["sumo_options"])
    )?;
    writeln!(
        out,
        "  {:<22} {:>12} {:>12} {:>9}  target",
        "measure", "micro", "sumo", "rel diff"
    )?;
    for field in TABLE_FIELDS {
        if r["micro"].get(field).is_none() {
            // Not measured by this kind of run (a phases episode's agent).
            continue;
        }
        let m = r["micro"][field].as_f64().unwrap_or(f64::NAN);
        let s = r["sumo"][field].as_f64().unwrap_or(f64::NAN);
        let target = TARGETS.iter().find(|t| t.field == field);
        let d = match target {
            Some(t) => r["rel_diff"][t.name].as_f64(),
            None => rel_diff(m, s),
        };
        let d_text = d.map_or("n/a".to_string(), |d| format!("{:+.1} %", d * 100.0));
        let mark = match target {
            Some(t) => format!(
                "±{:.0} % {}",
                t.tolerance * 100.0,
                if r["within_target"][t.name] == Value::Bool(true) {
                    "within"
                } else {
                    "OUTSIDE"
                }
            ),
            None => String::new(),
        };
        writeln!(out, "  {field:<22} {m:>12.2} {s:>12.2} {d_text:>9}  {mark}")?;
    }
    let n = &r["never_inserted"];
    writeln!(
        out,
        "  {:<22} {:>12.2} {:>12.2} {:>9}  ±{:.0} vehicles {}",
        "never inserted",
        n["micro"].as_f64().unwrap_or(f64::NAN),
        n["sumo"].as_f64().unwrap_or(f64::NAN),
        format!("{:+.1}", n["difference"].as_f64().unwrap_or(f64::NAN)),
        n["allowed"].as_f64().unwrap_or(f64::NAN),
        if n["within"] == Value::Bool(true) {
            "within"
        } else {
            "OUTSIDE"
        }
    )?;
    for u in r["unsupported"].as_array().into_iter().flatten() {
        writeln!(
            out,
            "  not modelled by the built-in engine: {} ({})",
            u["kind"].as_str().unwrap_or("?"),
            u["detail"].as_str().unwrap_or("")
        )?;
    }
    writeln!(
        out,
        "  {}",
        if r["all_within_target"] == Value::Bool(true) {
            "all three measures within target"
        } else {
            "not all measures within target"
        }
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(seed: u64, arrived: u64, tt: f64, det_count: u64, det_speed: f64) -> Value {
        json!({
            "scenario": "x", "backend": "micro", "controller": "fixed", "seed": seed,
            "step_s": 1.0, "vehicles_arrived": arrived, "mean_travel_time_s": tt,
            "mean_delay_s": tt / 2.0,
            "detectors": [{"id": "d", "lane": "l", "count": det_count, "mean_speed": det_speed}],
        })
    }

    #[test]
    fn means_relative_differences_and_targets() {
        let micro = vec![run(1, 100, 60.0, 0, 0.0), run(2, 110, 80.0, 10, 8.0)];
        let sumo = vec![run(1, 100, 50.0, 5, 10.0), run(2, 100, 50.0, 5, 6.0)];
        let r = summarize(&[1, 2], micro, sumo).unwrap();
        assert_eq!(r["micro"]["vehicles_arrived"], 105.0);
        assert_eq!(r["micro"]["mean_travel_time_s"], 70.0);
        assert_eq!(r["micro"]["seeds"], json!([1, 2]));
        assert!(r["micro"].get("seed").is_none());
        // Pooled: the seed with no count does not drag the speed to 4.
        assert_eq!(r["micro"]["detectors"][0]["mean_speed"], 8.0);
        assert_eq!(r["sumo"]["detectors"][0]["mean_speed"], 8.0);
        assert_eq!(r["micro"]["detectors"][0]["count"], 5.0);
        assert_eq!(r["rel_diff"]["mean_travel_time"], 0.4);
        assert_eq!(r["rel_diff"]["vehicles_arrived"], 0.05);
        assert_eq!(r["within_target"]["vehicles_arrived"], true);
        assert_eq!(r["within_target"]["mean_travel_time"], false);
        assert_eq!(r["all_within_target"], false);
    }

    #[test]
    fn relative_difference_of_zero_reference() {
        assert_eq!(rel_diff(0.0, 0.0), Some(0.0));
        assert_eq!(rel_diff(3.0, 0.0), None);
        assert_eq!(rel_diff(90.0, 100.0), Some(-0.1));
    }
}
