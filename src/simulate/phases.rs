//! `greenwave simulate --mode phases`: one whole scenario with acyclic
//! phase selection (max-pressure, greedy, random, or the own program) in
//! the agent simulation and the scenario's own program in the baseline
//! simulation, same seed, printing both simulations' trip measures and the
//! delay change.

use std::path::Path;
use std::sync::Arc;
use std::time::Instant;

use anyhow::{bail, Context, Result};
use serde::Serialize;

use common::algo::{Algo, ControlMode};
use common::model::Scenario;
use common::phases::program::{PhaseTiming, TimingOverride};
use common::splits::adjustment::PhaseLayout;
use common::sumo::meandata::MeanData;
use worker::phases::episode::{PhaseController, PhaseEpisode};
use worker::phases::policy::QController;
use worker::splits::policy::decode;

use worker::backend;

use crate::simulate::{Args, Controller, SimMeasures};

/// What `simulate --mode phases --json` prints.
#[derive(Debug, Serialize)]
pub(crate) struct PhasesReport {
    scenario: String,
    backend: &'static str,
    mode: &'static str,
    controller: &'static str,
    /// A trained run's algorithm and policy version (`policy:DIR`, `policy-best:DIR`).
    #[serde(skip_serializing_if = "Option::is_none")]
    algo: Option<Algo>,
    #[serde(skip_serializing_if = "Option::is_none")]
    policy_version: Option<u64>,
    seed: u64,
    decision_interval_s: f64,
    min_green_s: f64,
    max_green_s: f64,
    /// The starvation bound (`--max-red`), 0: none.
    max_red_s: f64,
    junctions: usize,
    decisions: u32,
    /// Decisions that started a change of green, over all junctions.
    switches: u64,
    pub(crate) wall_seconds: f64,
    /// Mean over junctions and decisions of the halting vehicles fewer than
    /// in the baseline on the junction's incoming detectors.
    avg_reward: f64,
    /// (agent − baseline) / baseline mean delay, in percent.
    delay_change_pct: f64,
    pub(crate) agent: SimMeasures,
    baseline: SimMeasures,
}

/// The scenario's timing with `run`'s (a trained run's) and the command
/// line's settings over it, checked; an error names the flag or
/// scenario.toml key to change.
fn timing(
    flags: &TimingOverride,
    scenario: &Scenario,
    run: &TimingOverride,
) -> Result<PhaseTiming> {
    flags
        .over(run)
        .timing_for(scenario)
        .map_err(|e| anyhow::anyhow!(e))
}

/// The trained `phases` policy of a run's state directory, as a controller
/// without exploration, with the run's algorithm and policy version.
fn trained_controller(
    scenario: &Scenario,
    state_dir: &Path,
    best: bool,
) -> Result<(Box<dyn PhaseController + Send>, Algo, u64, TimingOverride)> {
    let trained = crate::trained::load_policy(state_dir, scenario, best)?;
    let algo = trained.identity.algo;
    if algo.mode() != ControlMode::Phases {
        bail!(
            "{}: a trained {algo} run sets phase durations (--mode splits); --mode phases needs a run of {}",
            state_dir.display(),
            Algo::ALL
                .iter()
                .filter(|a| a.mode() == ControlMode::Phases)
                .map(|a| a.name())
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    if trained.own_program.is_some() {
        // No evaluation window beat the own program: it is the kept best.
        return Ok((
            Box::new(worker::phases::control::OwnProgram),
            algo,
            trained.policy_version,
            trained.timing,
        ));
    }
    let layout = PhaseLayout::from_scenario(scenario);
    let policy = decode(
        algo.name(),
        trained.policy_version,
        &trained.policy_bytes,
        &layout,
    )
    .map_err(|e| anyhow::anyhow!("{}: the trained policy: {e}", state_dir.display()))?;
    let (_tx, rx) = tokio::sync::watch::channel(Some(Arc::new(policy)));
    Ok((
        Box::new(QController::new(rx, false)),
        algo,
        trained.policy_version,
        trained.timing,
    ))
}

pub fn run(args: &Args, scenario: &Scenario) -> Result<()> {
    let report = episode_report(
        scenario,
        args.backend,
        args.seed,
        &args.controller,
        &args.timing.overrides(),
    )?;
    print(&report, args.json)
}

/// One paired `phases` episode of `scenario` on `backend` with `seed`:
/// `controller` in the agent simulation, the own program in the baseline,
/// timing from `flags` over a trained run's over the scenario's.
pub(crate) fn episode_report(
    scenario: &Scenario,
    backend: backend::BackendKind,
    seed: u64,
    controller: &Controller,
    flags: &TimingOverride,
) -> Result<PhasesReport> {
    Ok(episode_recorded(scenario, backend, seed, controller, flags, false)?.0)
}

/// [`episode_report`], and with `record` the agent simulation's traffic per
/// lane and edge ([`backend::Simulation::traffic`], for `compare --explain`).
pub(crate) fn episode_recorded(
    scenario: &Scenario,
    backend: backend::BackendKind,
    seed: u64,
    controller: &Controller,
    flags: &TimingOverride,
    record: bool,
) -> Result<(PhasesReport, Option<MeanData>)> {
    let name = controller.name();
    let (mut controller, algo, policy_version, run_timing) = match controller {
        Controller::Policy(dir) | Controller::PolicyBest(dir) => {
            let best = matches!(controller, Controller::PolicyBest(_));
            let (c, algo, v, t) = trained_controller(scenario, dir, best)?;
            (c, Some(algo), Some(v), t)
        }
        Controller::Webster => bail!(
            "--controller webster re-splits each junction's cycle: it runs in --mode splits; \
             --mode phases takes max-pressure, greedy, fixed, random or a trained phases run"
        ),
        _ => (
            worker::phases::control::phase_controller(name)?,
            None,
            None,
            TimingOverride::default(),
        ),
    };
    let timing = timing(flags, scenario, &run_timing)?;
    let episode = PhaseEpisode::new(scenario, timing)?;
    let started = Instant::now();
    let mut agent = backend::open_recording(backend, scenario, seed, record)?;
    let mut baseline = backend::open(backend, scenario, seed)?;
    let outcome = episode
        .run(
            agent.as_mut(),
            baseline.as_mut(),
            controller.as_mut(),
            seed,
            &mut |_| {},
        )
        .with_context(|| format!("scenario '{}', --mode phases", scenario.config.name))?;
    let report = PhasesReport {
        scenario: scenario.config.name.clone(),
        backend: backend.name(),
        mode: "phases",
        controller: name,
        algo,
        policy_version,
        seed,
        decision_interval_s: timing.decision_interval,
        min_green_s: timing.min_green,
        max_green_s: timing.max_green,
        max_red_s: timing.max_red,
        junctions: episode.n_junctions(),
        decisions: outcome.decisions,
        switches: outcome.switches,
        wall_seconds: started.elapsed().as_secs_f64(),
        avg_reward: outcome.avg_reward,
        delay_change_pct: common::measures::delay_change_pct(
            outcome.agent.mean_delay_s,
            outcome.baseline.mean_delay_s,
        ),
        agent: (&outcome.agent).into(),
        baseline: (&outcome.baseline).into(),
    };
    let traffic = agent.traffic(&scenario.net)?;
    Ok((report, traffic))
}

fn print(report: &PhasesReport, json: bool) -> Result<()> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    if json {
        writeln!(out, "{}", serde_json::to_string(&report)?)?;
        return Ok(());
    }
    writeln!(
        out,
        "{} on {}: {} phase selection at {} junctions vs the own program, seed {}, {} decisions every {} s (green {}–{} s{}), {} switches, {:.3} s wall",
        report.scenario,
        report.backend,
        report.controller,
        report.junctions,
        report.seed,
        report.decisions,
        report.decision_interval_s,
        report.min_green_s,
        report.max_green_s,
        if report.max_red_s > 0.0 {
            format!(", red at most {} s with a vehicle waiting", report.max_red_s)
        } else {
            String::new()
        },
        report.switches,
        report.wall_seconds
    )?;
    crate::simulate::write_pair(&mut out, &report.agent, &report.baseline)?;
    writeln!(
        out,
        "  delay change {:+.1} %, average reward {:+.3} halting vehicles per junction",
        report.delay_change_pct, report.avg_reward
    )?;
    Ok(())
}
