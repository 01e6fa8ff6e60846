//! `greenwave simulate`: one whole scenario on one backend, with the
//! scenario's own signal timings (`fixed`) or random phase splits every
//! episode step (`random`), printing the trip measures and detector totals.

pub mod phases;

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result};
use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
use clap::ValueEnum;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use common::algo::Algo;
use common::model::Scenario;
use common::splits::adjustment::PhaseLayout;
use worker::backend::{self, BackendKind};

/// `--backend`: one of [`BackendKind::ALL`], listed with its help in `--help`.
pub fn backend_parser() -> impl TypedValueParser<Value = BackendKind> {
    PossibleValuesParser::new(
        BackendKind::ALL.map(|k| PossibleValue::new(k.name()).help(k.about())),
    )
    .map(|name| {
        name.parse::<BackendKind>()
            .expect("PossibleValuesParser passes only the backends' names")
    })
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Controller {
    /// The scenario's own timings.
    Fixed,
    /// Random factors in [0, 1] per controlled phase every episode step,
    /// through the cycle-preserving phase adjustment.
    Random,
    /// Webster's splits from the last episode step's loop counts, through
    /// the same adjustment, against a baseline on the own timings.
    Webster,
    /// The trained policy of a learner's state directory, without
    /// exploration, against a baseline on the scenario's own timings.
    Policy(PathBuf),
    /// The same with the policy the learner kept for the run's best
    /// stretch of evaluations.
    PolicyBest(PathBuf),
    /// `--mode phases` only: max-pressure phase selection.
    MaxPressure,
    /// `--mode phases` only: greedy (RESCO's MaxWave) phase selection.
    Greedy,
}

impl Controller {
    /// The name `--controller` takes (a policy's without its folder).
    pub(crate) fn name(&self) -> &'static str {
        match self {
            Controller::Fixed => "fixed",
            Controller::Random => "random",
            Controller::Webster => "webster",
            Controller::Policy(_) => "policy",
            Controller::PolicyBest(_) => "policy-best",
            Controller::MaxPressure => "max-pressure",
            Controller::Greedy => "greedy",
        }
    }
}

/// How the controller acts on the traffic lights.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Mode {
    /// The paper's: phase durations of the own cycle, every episode step.
    Splits,
    /// Acyclic phase selection: the next green every decision interval.
    Phases,
}

impl std::str::FromStr for Controller {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "fixed" => Ok(Controller::Fixed),
            "random" => Ok(Controller::Random),
            "webster" => Ok(Controller::Webster),
            "max-pressure" => Ok(Controller::MaxPressure),
            "greedy" => Ok(Controller::Greedy),
            _ => match (s.strip_prefix("policy:"), s.strip_prefix("policy-best:")) {
                (Some(dir), _) if !dir.is_empty() => Ok(Controller::Policy(PathBuf::from(dir))),
                (_, Some(dir)) if !dir.is_empty() => Ok(Controller::PolicyBest(PathBuf::from(dir))),
                _ => Err(format!(
                    "'{s}': expected fixed, random, webster, max-pressure, greedy, policy:STATE_DIR or policy-best:STATE_DIR"
                )),
            },
        }
    }
}

#[derive(clap::Args)]
pub struct Args {
    /// Built-in name, cached name (resco/cologne8) or folder.
    #[arg(long)]
    pub scenario: String,
    /// Simulation backend.
    #[arg(long, value_parser = backend_parser(), default_value = "micro")]
    pub backend: BackendKind,
    /// Who sets the phase durations: fixed, random, webster (reported
    /// against the own timings), policy:STATE_DIR (a trained run's policy,
    /// reported against the scenario's own timings) or policy-best:STATE_DIR
    /// (the policy it kept for its best evaluations); with --mode phases:
    /// max-pressure, greedy, fixed or random.
    #[arg(long, default_value = "fixed")]
    pub controller: Controller,
    /// splits (phase durations, the paper's) or phases (acyclic phase
    /// selection, reported against the scenario's own program).
    #[arg(long, value_enum, default_value = "splits")]
    pub mode: Mode,
    #[command(flatten)]
    pub timing: crate::timing_flags::TimingFlags,
    /// Random seed (flows, drivers, the random controller).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Simulate at most this many seconds from the scenario's begin, for
    /// folders published with very long runs (sumo-rl's end at 100,000 s).
    #[arg(long, value_name = "SECONDS")]
    pub duration: Option<f64>,
    /// Print one JSON object instead of the readable summary.
    #[arg(long)]
    pub json: bool,
}

/// One detector's totals over the whole run.
#[derive(Debug, Serialize)]
struct DetectorTotal {
    id: String,
    lane: String,
    count: u64,
    /// Count-weighted mean speed in m/s (0 when nothing was counted).
    mean_speed: f64,
}

/// What `simulate --json` prints for the fixed and random controllers;
/// `greenwave compare` averages these over seeds.
#[derive(Debug, Serialize)]
pub(crate) struct Report {
    scenario: String,
    backend: &'static str,
    controller: &'static str,
    seed: u64,
    step_s: f64,
    sim_seconds: f64,
    wall_seconds: f64,
    vehicles_inserted: u64,
    vehicles_arrived: u64,
    vehicles_unfinished: u64,
    vehicles_waiting: u64,
    mean_travel_time_s: f64,
    mean_delay_s: f64,
    vehicle_steps: u64,
    /// Vehicles teleported for standing longer than the time-to-teleport
    /// (SUMO's "Teleports: N"); null where the backend cannot tell.
    teleports: Option<u64>,
    detectors: Vec<DetectorTotal>,
}

pub fn run(args: Args) -> Result<()> {
    let dir = crate::catalog::resolve(&args.scenario)?;
    let mut scenario = common::scenario::load(&dir)
        .with_context(|| format!("loading scenario '{}'", args.scenario))?;
    cap_duration(&mut scenario, args.duration, "simulate")?;
    if args.mode == Mode::Phases {
        return crate::simulate::phases::run(&args, &scenario);
    }
    match &args.controller {
        Controller::Policy(state_dir) => return run_policy(&args, &scenario, state_dir, false),
        Controller::PolicyBest(state_dir) => return run_policy(&args, &scenario, state_dir, true),
        Controller::MaxPressure | Controller::Greedy => anyhow::bail!(
            "--controller {} selects phases: it needs --mode phases",
            args.controller.name()
        ),
        Controller::Webster => return run_webster(&args, &scenario),
        Controller::Fixed | Controller::Random => {}
    }
    let report = run_once(&scenario, args.backend, &args.controller, args.seed)?;
    if args.json {
        use std::io::Write;
        writeln!(
            std::io::stdout().lock(),
            "{}",
            serde_json::to_string(&report)?
        )?;
    } else {
        print_readable(&report)?;
    }
    Ok(())
}

/// Runs a loaded scenario once to its end under the fixed or random
/// controller (a policy controller is handled by `run_policy`).
pub(crate) fn run_once(
    scenario: &Scenario,
    backend: BackendKind,
    controller: &Controller,
    seed: u64,
) -> Result<Report> {
    let started = Instant::now();
    let mut sim = backend::open(backend, scenario, seed)?;
    let layout = PhaseLayout::from_scenario(scenario);
    let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x5EED_C0A7_7011_E500);

    let n_det = scenario.detectors.len();
    let mut counts = vec![0u64; n_det];
    let mut speed_sums = vec![0.0f64; n_det];
    while !sim.finished() {
        let until = sim.time() + scenario.config.episode_step;
        sim.advance_to(until)?;
        for (i, iv) in sim.take_detector_intervals()?.iter().enumerate() {
            counts[i] += iv.count as u64;
            speed_sums[i] += iv.mean_speed * iv.count as f64;
        }
        if *controller == Controller::Random && layout.n_actions() > 0 {
            let factors: Vec<f64> = (0..layout.n_actions()).map(|_| rng.gen::<f64>()).collect();
            for (tl, durations) in layout.tls.iter().zip(layout.adjust(&factors)) {
                sim.set_phase_durations(tl.tl_index, &durations)?;
            }
        }
    }
    // The simulated duration: the backends' own `sim_seconds` differ (SUMO
    // gives its clock, which starts at `begin`).
    let sim_seconds = sim.time() - scenario.config.begin;
    let summary = sim.summary()?;
    let teleports = sim.teleports();
    let wall = started.elapsed().as_secs_f64();
    drop(sim);

    let report = Report {
        scenario: scenario.config.name.clone(),
        backend: backend.name(),
        controller: controller.name(),
        seed,
        step_s: scenario.config.step_length,
        sim_seconds,
        wall_seconds: wall,
        vehicles_inserted: summary.vehicles_inserted,
        vehicles_arrived: summary.vehicles_arrived,
        vehicles_unfinished: summary.vehicles_unfinished,
        vehicles_waiting: summary.vehicles_waiting,
        mean_travel_time_s: summary.mean_travel_time_s,
        mean_delay_s: summary.mean_delay_s,
        vehicle_steps: summary.vehicle_steps,
        teleports,
        detectors: scenario
            .detectors
            .iter()
            .enumerate()
            .map(|(i, d)| DetectorTotal {
                id: d.id.clone(),
                lane: d.lane.clone(),
                count: counts[i],
                mean_speed: if counts[i] > 0 {
                    speed_sums[i] / counts[i] as f64
                } else {
                    0.0
                },
            })
            .collect(),
    };
    Ok(report)
}

fn print_readable(r: &Report) -> std::io::Result<()> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    writeln!(
        out,
        "{} on {} ({} timings, seed {}): {:.0} s simulated in steps of {} s, {:.3} s wall",
        r.scenario, r.backend, r.controller, r.seed, r.sim_seconds, r.step_s, r.wall_seconds
    )?;
    writeln!(
        out,
        "  vehicles: {} inserted, {} arrived, {} still driving, {} never inserted",
        r.vehicles_inserted, r.vehicles_arrived, r.vehicles_unfinished, r.vehicles_waiting
    )?;
    writeln!(
        out,
        "  mean travel time {:.1} s, mean delay {:.1} s, {} vehicle-steps ({:.0} per wall second)",
        r.mean_travel_time_s,
        r.mean_delay_s,
        r.vehicle_steps,
        r.vehicle_steps as f64 / r.wall_seconds.max(1e-9)
    )?;
    if let Some(n) = r.teleports {
        writeln!(out, "  teleports: {n} (vehicles that stood too long)")?;
    }
    if !r.detectors.is_empty() {
        writeln!(out, "  detectors (count, mean speed m/s):")?;
        for d in &r.detectors {
            writeln!(
                out,
                "    {:<24} {:<16} {:>6} {:>6.2}",
                d.id, d.lane, d.count, d.mean_speed
            )?;
        }
    }
    Ok(())
}

/// One simulation's measures in the policy report.
#[derive(Debug, Serialize)]
pub(crate) struct SimMeasures {
    vehicles_inserted: u64,
    vehicles_arrived: u64,
    vehicles_unfinished: u64,
    vehicles_waiting: u64,
    mean_travel_time_s: f64,
    mean_delay_s: f64,
}

/// The readable lines of a paired run: the agent's and the baseline's measures.
pub(crate) fn write_pair(
    out: &mut impl std::io::Write,
    agent: &SimMeasures,
    baseline: &SimMeasures,
) -> std::io::Result<()> {
    for (name, m) in [("agent", agent), ("baseline", baseline)] {
        writeln!(
            out,
            "  {name:<8} mean delay {:>7.1} s, mean travel time {:>7.1} s, {} arrived, {} still driving, {} never inserted",
            m.mean_delay_s, m.mean_travel_time_s, m.vehicles_arrived, m.vehicles_unfinished, m.vehicles_waiting
        )?;
    }
    Ok(())
}

impl From<&common::measures::TripSummary> for SimMeasures {
    fn from(s: &common::measures::TripSummary) -> Self {
        SimMeasures {
            vehicles_inserted: s.vehicles_inserted,
            vehicles_arrived: s.vehicles_arrived,
            vehicles_unfinished: s.vehicles_unfinished,
            vehicles_waiting: s.vehicles_waiting,
            mean_travel_time_s: s.mean_travel_time_s,
            mean_delay_s: s.mean_delay_s,
        }
    }
}

/// What `--controller policy:DIR` reports: the measures training records
/// per episode, for one evaluation run.
#[derive(Debug, Serialize)]
struct PolicyReport {
    scenario: String,
    backend: &'static str,
    controller: String,
    algo: Algo,
    policy_version: u64,
    seed: u64,
    steps: u32,
    wall_seconds: f64,
    /// The paper's measure: mean reward over detectors and episode steps.
    avg_reward: f64,
    /// (agent − baseline) / baseline mean delay, in percent.
    delay_change_pct: f64,
    agent: SimMeasures,
    baseline: SimMeasures,
}

/// Runs a trained policy (no exploration) in the agent simulation and the
/// scenario's own timings in the baseline simulation, same seed.
fn run_policy(args: &Args, scenario: &Scenario, state_dir: &Path, best: bool) -> Result<()> {
    let trained = crate::trained::load_policy(state_dir, scenario, best)?;
    // The control mode follows from the trained run.
    if trained.identity.algo.mode() == common::algo::ControlMode::Phases {
        return crate::simulate::phases::run(args, scenario);
    }
    let layout = PhaseLayout::from_scenario(scenario);
    let mut controller: Box<dyn worker::splits::episode::Controller> = match trained.own_program {
        // No evaluation window beat the own program: it is the kept best.
        Some(_) => Box::new(worker::splits::episode::FixedController {
            n_actions: layout.n_actions(),
        }),
        None => {
            let policy = worker::splits::policy::decode(
                trained.identity.algo.name(),
                trained.policy_version,
                &trained.policy_bytes,
                &layout,
            )
            .map_err(|e| anyhow::anyhow!("{}: the trained policy: {e}", state_dir.display()))?;
            Box::new(worker::splits::policy::PolicyController::fixed_policy(
                layout.clone(),
                policy,
            ))
        }
    };
    let label = format!(
        "{}:{}",
        if best { "policy-best" } else { "policy" },
        state_dir.display()
    );
    let origin = format!(
        "{} policy v{} from {}",
        trained.identity.algo,
        trained.policy_version,
        state_dir.display()
    );
    let note = trained.own_program.map(|window| {
        format!("the kept best is the own program: no evaluation window of the run beat it (best {window:+.1} %)")
    });
    run_against_own(
        args,
        scenario,
        controller.as_mut(),
        Labels {
            controller: label,
            algo: trained.identity.algo,
            policy_version: trained.policy_version,
            origin,
            note,
        },
    )
}

/// Webster's splits in the agent simulation, the own timings in the
/// baseline simulation, same seed.
fn run_webster(args: &Args, scenario: &Scenario) -> Result<()> {
    let layout = PhaseLayout::from_scenario(scenario);
    let plan = learner::algo::baselines::webster_plan(scenario, &layout);
    let bytes = serde_json::to_vec(&common::policies::BaselinePolicy::Webster(plan))?;
    let policy = worker::splits::policy::decode(Algo::Webster.name(), 1, &bytes, &layout)
        .map_err(|e| anyhow::anyhow!("scenario '{}': webster: {e}", scenario.config.name))?;
    let mut controller = worker::splits::policy::PolicyController::fixed_policy(layout, policy);
    run_against_own(
        args,
        scenario,
        &mut controller,
        Labels {
            controller: "webster".into(),
            algo: Algo::Webster,
            policy_version: 1,
            origin: "webster's splits from each episode step's loop counts".into(),
            note: None,
        },
    )
}

/// What a paired run's report says of its controller.
struct Labels {
    controller: String,
    algo: Algo,
    policy_version: u64,
    /// Who decided, for the readable report.
    origin: String,
    /// A line to add to the readable report.
    note: Option<String>,
}

/// Runs `controller` (no exploration) in the agent simulation and the
/// scenario's own timings in the baseline simulation, same seed, and
/// prints the report.
fn run_against_own(
    args: &Args,
    scenario: &Scenario,
    controller: &mut dyn worker::splits::episode::Controller,
    labels: Labels,
) -> Result<()> {
    let layout = PhaseLayout::from_scenario(scenario);
    let started = Instant::now();
    let mut agent = backend::open(args.backend, scenario, args.seed)?;
    let mut baseline = backend::open(args.backend, scenario, args.seed)?;
    let outcome = worker::splits::episode::run_paired(
        scenario,
        &layout,
        agent.as_mut(),
        baseline.as_mut(),
        controller,
        args.seed,
        false,
        &mut |_| {},
    )?;
    let report = PolicyReport {
        scenario: scenario.config.name.clone(),
        backend: args.backend.name(),
        controller: labels.controller,
        algo: labels.algo,
        policy_version: labels.policy_version,
        seed: args.seed,
        steps: outcome.steps,
        wall_seconds: started.elapsed().as_secs_f64(),
        avg_reward: outcome.avg_reward,
        delay_change_pct: common::measures::delay_change_pct(
            outcome.agent.mean_delay_s,
            outcome.baseline.mean_delay_s,
        ),
        agent: (&outcome.agent).into(),
        baseline: (&outcome.baseline).into(),
    };
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    if args.json {
        writeln!(out, "{}", serde_json::to_string(&report)?)?;
        return Ok(());
    }
    writeln!(
        out,
        "{} on {}: {} (no exploration) vs the own timings, seed {}, {} steps, {:.3} s wall",
        report.scenario,
        report.backend,
        labels.origin,
        report.seed,
        report.steps,
        report.wall_seconds
    )?;
    if let Some(note) = &labels.note {
        writeln!(out, "  {note}")?;
    }
    write_pair(&mut out, &report.agent, &report.baseline)?;
    writeln!(
        out,
        "  delay change {:+.1} %, average reward {:+.5}",
        report.delay_change_pct, report.avg_reward
    )?;
    Ok(())
}

/// Ends `scenario` at most `duration` seconds after its begin (`--duration`),
/// saying so on stderr when that shortens it.
pub(crate) fn cap_duration(
    scenario: &mut common::model::Scenario,
    duration: Option<f64>,
    who: &str,
) -> Result<()> {
    let Some(d) = duration else {
        return Ok(());
    };
    if !(d.is_finite() && d > 0.0) {
        anyhow::bail!("--duration {d}: expected a positive number of seconds");
    }
    let end = scenario.config.begin + d;
    if end < scenario.config.end {
        eprintln!(
            "{who} {}: simulating {} s to {end} s (--duration {d}) instead of to {} s",
            scenario.config.name, scenario.config.begin, scenario.config.end
        );
        scenario.config.end = end;
    }
    Ok(())
}
