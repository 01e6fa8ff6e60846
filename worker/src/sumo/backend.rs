//! `SumoSim`: Eclipse SUMO behind the [`Simulation`] trait, in one of two
//! [`StepMode`]s.
//!
//! - [`StepMode::Interval`] (the default): per episode step, one
//!   `simulationStep` with the target time, so SUMO runs the whole episode
//!   step on its own, then one message of plain reads: the time, every
//!   detector's aggregates of the interval that just ended (SUMO's own E1
//!   aggregation, `period` = episode step) and every watched traffic
//!   light's phase; plus, when an action changed durations, one message of
//!   new programs before the step. Two or three round trips per episode
//!   step: SUMO discards commands behind a multi-step `simulationStep`
//!   and the answers to those in front of it, and it evaluates
//!   subscriptions after every step, which is what per-step mode pays for.
//! - [`StepMode::PerStep`]: one round trip per simulation step; the client
//!   aggregates every detector's last-step vehicle data itself and sets
//!   each phase's duration as the phase starts. It reproduces SUMO's E1
//!   file output exactly but costs SUMO far more time serving TraCI.

use std::collections::HashMap;
use std::fmt::Write as _;
use std::net::{Ipv4Addr, SocketAddr};
use std::path::{Path, PathBuf};
use std::time::Duration;

use common::measures::{DetectorInterval, TripSummary};
use common::model::Scenario;

use super::client::{self, Connection, SumoProcess, TraciError};
use super::codec::{id, Answer, Request, SubscriptionResult, Value};
use crate::backend::{BackendError, Simulation};

/// How a [`SumoSim`] finds and runs SUMO.
#[derive(Debug, Clone)]
pub struct SumoOptions {
    /// The `sumo` binary; `None` looks in `$SUMO_BINARY`, `<repo>/.venv/bin/sumo`
    /// and `PATH` (see [`find_sumo`]).
    pub binary: Option<PathBuf>,
    /// Connect to a SUMO someone else started with `--remote-port` instead of
    /// starting one. Such a SUMO must have been given the scenario's files
    /// and seed; trip measures then need `tripinfo` below.
    pub remote: Option<SocketAddr>,
    /// The tripinfo file a remote SUMO writes (`--tripinfo-output`), if any.
    pub remote_tripinfo: Option<PathBuf>,
    /// How long SUMO may take to start listening.
    pub start_timeout: Duration,
    /// How long one answer may take before SUMO counts as hung. One step of a
    /// city takes milliseconds, so a minute means something is wrong.
    pub io_timeout: Duration,
    /// More SUMO options, appended last (they override greenwave's).
    pub extra_args: Vec<String>,
    /// Keep the work folder (SUMO's log, tripinfo, generated detectors) when
    /// the simulation is dropped, for inspection.
    pub keep_files: bool,
    /// How often greenwave talks to SUMO; interval mode unless a test or a
    /// benchmark asks for the per-step reference.
    pub mode: StepMode,
}

/// How [`SumoSim`] drives SUMO between episode-step boundaries.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum StepMode {
    /// One `simulationStep` to the target time per `advance_to`; detector
    /// intervals from SUMO's E1 aggregation; phase durations through a
    /// new program at the boundary. What training and `simulate` use.
    ///
    /// Differences from [`StepMode::PerStep`] in the detector intervals:
    /// - `count` is SUMO's interval vehicle number (`nVehContrib`: vehicles
    ///   that left the loop over its end in the interval), with vehicles on
    ///   the loop at a boundary moved to the interval they entered, as
    ///   per-step mode counts them. A vehicle that leaves the loop by a lane
    ///   change is not in SUMO's number, so counts can be lower (network-a:
    ///   216 of 240 counts equal, the rest 1 lower or, at boundaries, 1
    ///   higher; over the hour 0–4 % fewer per detector).
    /// - `mean_speed` is SUMO's interval speed: the mean, over vehicles
    ///   that *left* the loop in the interval, of their speed while on it
    ///   (per-step mode takes the loop's mean speed in the step a vehicle
    ///   entered). A vehicle that entered but had not left by the boundary
    ///   contributes the loop's last-step mean speed only when no vehicle
    ///   left at all.
    /// - `occupancy` is SUMO's occupancy of completed passages within the
    ///   interval plus, for vehicles still on the loop at the boundary, the
    ///   time since they (or the interval) began, as SUMO's E1 file output
    ///   computes it; per-step mode sums the same from every step's data
    ///   (network-a: within 0.7 percentage points; lane changers' time is
    ///   missing from SUMO's figure).
    /// - Durations change through a new program at the boundary, not by
    ///   setting each phase's remaining time as it starts; under the same
    ///   actions trips agree closely, not exactly (network-a, one skewed
    ///   split: mean travel time within 1 %).
    /// - `take_detector_intervals` reports intervals SUMO completed; an
    ///   `advance_to` that stops between boundaries leaves the partial
    ///   interval for the next take, and a scenario end off the boundaries
    ///   loses its last partial interval.
    /// - `vehicle_steps` of the trip summary comes from tripinfo (Σ trip
    ///   duration / step length) instead of counting running vehicles
    ///   after every step.
    #[default]
    Interval,
    /// One round trip per simulation step, aggregated by greenwave: the
    /// reference interval mode is checked against.
    PerStep,
}

impl Default for SumoOptions {
    fn default() -> Self {
        SumoOptions {
            binary: None,
            remote: None,
            remote_tripinfo: None,
            start_timeout: Duration::from_secs(60),
            io_timeout: Duration::from_secs(60),
            extra_args: Vec::new(),
            keep_files: false,
            mode: StepMode::Interval,
        }
    }
}

/// One detector's aggregation since the last `take_detector_intervals`.
#[derive(Debug, Clone, Default)]
struct DetectorState {
    id: String,
    /// Vehicles on (or just past) the loop in the previous step: a vehicle
    /// is counted in the step it first appears, so one passage counts once
    /// however many steps it takes.
    prev_vehicles: Vec<String>,
    count: u32,
    /// Σ over counted vehicles of the speed measured when they were counted.
    speed_sum: f64,
    /// Σ over steps of the occupied fraction of the step (from the vehicles'
    /// entry and leave times; SUMO's last-step occupancy rounds differently
    /// from its own interval output).
    occupancy_sum: f64,
    steps: u32,
    /// Interval mode: vehicles still on the loop at the last boundary, with
    /// their entry times (SUMO counts a vehicle in the interval it leaves
    /// the loop; greenwave in the interval it enters).
    on_loop: Vec<(String, f64)>,
    /// Interval mode: Σ over completed intervals of occupancy × length (s).
    occupied_seconds: f64,
    /// Interval mode: Σ length of the completed intervals folded in (s).
    seconds: f64,
}

/// A traffic light whose phases greenwave watches.
#[derive(Debug, Clone)]
struct TlState {
    id: String,
    /// The scenario's durations, to check SUMO runs the same program.
    own: Vec<f64>,
    /// Durations phases get when they start; `None` leaves SUMO's program alone.
    desired: Option<Vec<f64>>,
    /// Phase index seen after the previous step.
    phase: i32,
    /// Interval mode: SUMO's running program (a TraCI logic compound, as
    /// `TL_COMPLETE_DEFINITION_RYG` gives it), resent with new durations.
    program: Option<Value>,
    /// Interval mode: the durations of the program SUMO runs now.
    running: Vec<f64>,
}

/// Duration differences below SUMO's 1 ms clock resolution are no change;
/// the phase adjustment's arithmetic leaves such residues.
const SAME_DURATION: f64 = 1e-4;

/// Eclipse SUMO driven over TraCI.
pub struct SumoSim {
    conn: Option<Connection>,
    process: Option<SumoProcess>,
    /// SUMO's log, tripinfo and generated files; removed on drop unless kept.
    work: Option<tempfile::TempDir>,
    tripinfo: Option<PathBuf>,
    scenario_name: String,
    mode: StepMode,
    time: f64,
    step_length: f64,
    /// The scenario's begin: detector intervals start at begin + k·period.
    begin: f64,
    end: f64,
    /// The detectors' `period` (the episode step): interval mode stops at
    /// every begin + k·period to read SUMO's completed intervals.
    period: f64,
    /// Interval mode: the boundary the detectors' state was last read at.
    interval_begin: f64,
    detectors: Vec<DetectorState>,
    detector_index: HashMap<String, usize>,
    /// Watched traffic lights, by index into `Net::tl_logics`.
    tls: HashMap<usize, TlState>,
    tl_by_id: HashMap<String, usize>,
    /// Remaining durations to set before the next step (traffic light index, s).
    pending: Vec<(usize, f64)>,
    departed: u64,
    arrived: u64,
    loaded: u64,
    vehicle_steps: u64,
    /// TraCI round trips so far: the cost measure of this backend.
    round_trips: u64,
    /// The final measures, read once SUMO closed at the scenario's end.
    final_summary: Option<TripSummary>,
    /// Set by the first failure: the simulation cannot go on after one.
    failed: Option<String>,
}

impl std::fmt::Debug for SumoSim {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SumoSim")
            .field("scenario", &self.scenario_name)
            .field("time", &self.time)
            .field("pid", &self.process.as_ref().and_then(SumoProcess::id))
            .finish_non_exhaustive()
    }
}

fn sumo_err(e: TraciError) -> BackendError {
    BackendError::Sumo(e.to_string())
}

impl SumoSim {
    /// Starts SUMO on `scenario` with `seed` (or connects to `opts.remote`),
    /// subscribes every detector and controlled traffic light, and stands at
    /// the scenario's begin time.
    pub fn new(scenario: &Scenario, seed: u64, opts: SumoOptions) -> Result<SumoSim, BackendError> {
        let cfg = &scenario.config;
        let valid = cfg.step_length > 0.0 && cfg.end > cfg.begin;
        if !valid {
            return Err(BackendError::Invalid(format!(
                "scenario {}: step_length {} and begin {} / end {} do not make a simulation",
                scenario.dir.display(),
                cfg.step_length,
                cfg.begin,
                cfg.end
            )));
        }
        let mut sim = SumoSim {
            conn: None,
            process: None,
            work: None,
            tripinfo: opts.remote_tripinfo.clone(),
            scenario_name: if cfg.name.is_empty() {
                scenario.dir.display().to_string()
            } else {
                cfg.name.clone()
            },
            mode: opts.mode,
            time: cfg.begin,
            step_length: cfg.step_length,
            begin: cfg.begin,
            end: cfg.end,
            period: cfg.episode_step.max(1.0),
            interval_begin: cfg.begin,
            detectors: scenario
                .detectors
                .iter()
                .map(|d| DetectorState {
                    id: d.id.clone(),
                    ..Default::default()
                })
                .collect(),
            detector_index: scenario
                .detectors
                .iter()
                .enumerate()
                .map(|(i, d)| (d.id.clone(), i))
                .collect(),
            tls: HashMap::new(),
            tl_by_id: HashMap::new(),
            pending: Vec::new(),
            departed: 0,
            arrived: 0,
            loaded: 0,
            vehicle_steps: 0,
            round_trips: 0,
            final_summary: None,
            failed: None,
        };
        let conn = match opts.remote {
            Some(addr) => Connection::connect(addr, opts.start_timeout, opts.io_timeout, || Ok(()))
                .map_err(sumo_err)?,
            None => sim.start(scenario, seed, &opts)?,
        };
        sim.conn = Some(conn);
        sim.setup(scenario)?;
        Ok(sim)
    }

    /// Starts a SUMO process and connects; retries with another port when
    /// SUMO dies before accepting (the port may have been taken meanwhile).
    fn start(
        &mut self,
        scenario: &Scenario,
        seed: u64,
        opts: &SumoOptions,
    ) -> Result<Connection, BackendError> {
        let binary = match &opts.binary {
            Some(b) => b.clone(),
            None => find_sumo()?,
        };
        let binary = unwrap_python_launcher(&binary);
        let mut builder = tempfile::Builder::new();
        builder.prefix("greenwave-sumo-");
        let work = builder.tempdir().map_err(|e| {
            BackendError::Sumo(format!("cannot create a work folder for SUMO: {e}"))
        })?;
        let files = scenario_files(scenario, work.path())?;
        if opts.mode == StepMode::Interval {
            check_detector_periods(scenario, &files)?;
        }
        let tripinfo = work.path().join("tripinfo.xml");
        let log = work.path().join("sumo.log");
        let mut last = None;
        for _attempt in 0..3 {
            let port = client::free_port().map_err(sumo_err)?;
            let mut args = files.clone();
            args.extend(
                [
                    "--begin",
                    &fmt_num(scenario.config.begin),
                    "--end",
                    &fmt_num(scenario.config.end),
                    "--step-length",
                    &fmt_num(scenario.config.step_length),
                    "--seed",
                    // SUMO takes a 32-bit seed.
                    &(seed % (1 << 31)).to_string(),
                    "--remote-port",
                    &port.to_string(),
                    "--tripinfo-output",
                    &tripinfo.display().to_string(),
                    "--tripinfo-output.write-unfinished",
                    "true",
                    "--tripinfo-output.write-undeparted",
                    "true",
                    "--no-step-log",
                    "true",
                    "--duration-log.disable",
                    "true",
                ]
                .map(String::from),
            );
            args.extend(opts.extra_args.iter().cloned());
            let home = sumo_home_for(&binary);
            let mut process =
                SumoProcess::spawn(&binary, &args, &log, home.as_deref()).map_err(sumo_err)?;
            let addr = SocketAddr::from((Ipv4Addr::LOCALHOST, port));
            match Connection::connect(addr, opts.start_timeout, opts.io_timeout, || {
                process.check_alive()
            }) {
                Ok(conn) => {
                    self.process = Some(process);
                    self.tripinfo = Some(tripinfo);
                    if opts.keep_files {
                        let kept = work.keep();
                        eprintln!("greenwave: keeping SUMO's files in {}", kept.display());
                    } else {
                        self.work = Some(work);
                    }
                    return Ok(conn);
                }
                Err(e @ TraciError::Exited(_)) => {
                    let tail = process.log_tail();
                    // Only a lost port race is worth another try.
                    if !tail.contains("ddress already in use") {
                        return Err(BackendError::Sumo(format!(
                            "{e}\ncommand: {}",
                            process.command_line
                        )));
                    }
                    last = Some(e);
                }
                Err(e) => {
                    return Err(BackendError::Sumo(format!(
                        "{e}\ncommand: {}",
                        process.command_line
                    )))
                }
            }
        }
        Err(sumo_err(last.unwrap_or_else(|| {
            TraciError::Start("no port could be bound after 3 attempts".into())
        })))
    }

    /// Handshake and subscriptions, in two round trips.
    fn setup(&mut self, scenario: &Scenario) -> Result<(), BackendError> {
        let context = format!("scenario {}", self.scenario_name);
        let result = self.conn_mut()?.handshake();
        self.round_trips += 1;
        let (_api, _name) = result.map_err(|e| self.fail(e))?;

        for &tl in &scenario.controlled_tls {
            let logic = scenario.net.tl_logics.get(tl).ok_or_else(|| {
                BackendError::Invalid(format!(
                    "{context}: controlled traffic light index {tl} is not in the network's {} tlLogics",
                    scenario.net.tl_logics.len()
                ))
            })?;
            let own: Vec<f64> = logic.phases.iter().map(|p| p.duration).collect();
            self.tls.insert(
                tl,
                TlState {
                    id: logic.id.clone(),
                    running: own.clone(),
                    own,
                    desired: None,
                    phase: -1,
                    program: None,
                },
            );
            self.tl_by_id.insert(logic.id.clone(), tl);
        }
        let mut req = Request::new();
        let end = self.end + 1.0;
        match self.mode {
            StepMode::PerStep => {
                req.subscribe(
                    id::CMD_SUBSCRIBE_SIM_VARIABLE,
                    0.0,
                    end,
                    "",
                    &[
                        id::VAR_TIME,
                        id::VAR_DEPARTED_VEHICLES_NUMBER,
                        id::VAR_ARRIVED_VEHICLES_NUMBER,
                        id::VAR_LOADED_VEHICLES_NUMBER,
                    ],
                );
                for d in &self.detectors {
                    req.subscribe(
                        id::CMD_SUBSCRIBE_INDUCTIONLOOP_VARIABLE,
                        0.0,
                        end,
                        &d.id,
                        &DETECTOR_VARS,
                    );
                }
                for t in self.sorted_tls() {
                    req.subscribe(
                        id::CMD_SUBSCRIBE_TL_VARIABLE,
                        0.0,
                        end,
                        &self.tls[&t].id,
                        &TL_VARS,
                    );
                }
            }
            // SUMO evaluates subscriptions after every step, even inside a
            // simulationStep to a later time; plain reads after the step
            // cost it once per episode step.
            StepMode::Interval => self.push_reads(&mut req),
        }
        let answers = self
            .exchange(&req, &format!("reading the detectors of {context}"))
            .map_err(|e| match e {
                BackendError::Sumo(m) => BackendError::Sumo(format!(
                    "{m} (does SUMO load the detectors and traffic lights of {context}?)"
                )),
                other => other,
            })?;
        match self.mode {
            StepMode::PerStep => {
                for a in answers {
                    if let Answer::Subscribed(Some(sub)) = a {
                        self.absorb(&sub, true)?;
                    }
                }
            }
            StepMode::Interval => {
                self.absorb_reads(&answers, true)?;
                let tls = self.sorted_tls();
                self.fetch_programs(&tls)?;
            }
        }
        Ok(())
    }

    fn sorted_tls(&self) -> Vec<usize> {
        let mut tls: Vec<usize> = self.tls.keys().copied().collect();
        tls.sort_unstable();
        tls
    }

    /// Interval mode: the reads that follow every simulationStep, in the
    /// order [`SumoSim::absorb_reads`] takes them.
    fn push_reads(&self, req: &mut Request) {
        req.get_var(id::CMD_GET_SIM_VARIABLE, id::VAR_TIME, "");
        for d in &self.detectors {
            for var in DETECTOR_INTERVAL_VARS {
                req.get_var(id::CMD_GET_INDUCTIONLOOP_VARIABLE, var, &d.id);
            }
        }
        for t in self.sorted_tls() {
            req.get_var(
                id::CMD_GET_TL_VARIABLE,
                id::TL_CURRENT_PHASE,
                &self.tls[&t].id,
            );
        }
    }

    /// Folds the answers to [`SumoSim::push_reads`] into the state, as the
    /// subscription results they stand for.
    fn absorb_reads(&mut self, answers: &[Answer], initial: bool) -> Result<(), BackendError> {
        let tls = self.sorted_tls();
        let want = 1 + DETECTOR_INTERVAL_VARS.len() * self.detectors.len() + tls.len();
        let values: Vec<&Value> = answers
            .iter()
            .filter_map(|a| match a {
                Answer::Value(v) => Some(v),
                _ => None,
            })
            .collect();
        if values.len() != want {
            let e = TraciError::Framing {
                during: format!("reading detectors and traffic lights at t={}", self.time),
                message: format!("{} values for {want} reads", values.len()),
            };
            return Err(self.fail(e));
        }
        let result =
            |response: u8, object_id: &str, vars: &[u8], values: &[&Value]| SubscriptionResult {
                response,
                object_id: object_id.to_string(),
                vars: vars
                    .iter()
                    .zip(values)
                    .map(|(var, v)| (*var, Ok((*v).clone())))
                    .collect(),
            };
        let mut at = 0;
        let mut subs = vec![result(
            id::RESPONSE_SUBSCRIBE_SIM_VARIABLE,
            "",
            &[id::VAR_TIME],
            &values[..1],
        )];
        at += 1;
        let n = DETECTOR_INTERVAL_VARS.len();
        for d in &self.detectors {
            subs.push(result(
                id::RESPONSE_SUBSCRIBE_INDUCTIONLOOP_VARIABLE,
                &d.id,
                &DETECTOR_INTERVAL_VARS,
                &values[at..at + n],
            ));
            at += n;
        }
        for t in tls {
            subs.push(result(
                id::RESPONSE_SUBSCRIBE_TL_VARIABLE,
                &self.tls[&t].id,
                &[id::TL_CURRENT_PHASE],
                &values[at..at + 1],
            ));
            at += 1;
        }
        for sub in &subs {
            self.absorb(sub, initial)?;
        }
        Ok(())
    }

    /// Interval mode: reads the program each traffic light runs, in one
    /// round trip, and checks it is the scenario's. Interval mode changes
    /// durations by resending this program, so it must be SUMO's own.
    fn fetch_programs(&mut self, tls: &[usize]) -> Result<(), BackendError> {
        if tls.is_empty() {
            return Ok(());
        }
        let mut req = Request::new();
        for tl in tls {
            let id = &self.tls[tl].id;
            req.get_var(id::CMD_GET_TL_VARIABLE, id::TL_CURRENT_PROGRAM, id);
            req.get_var(id::CMD_GET_TL_VARIABLE, id::TL_COMPLETE_DEFINITION_RYG, id);
        }
        let answers = self.exchange(&req, "reading the traffic lights' programs")?;
        if answers.len() != 2 * tls.len() {
            let e = TraciError::Framing {
                during: "reading the traffic lights' programs".into(),
                message: format!("{} answers to {} questions", answers.len(), 2 * tls.len()),
            };
            return Err(self.fail(e));
        }
        let name = self.scenario_name.clone();
        for (tl, pair) in tls.iter().zip(answers.chunks_exact(2)) {
            let t = self.tls.get_mut(tl).expect("tls lists watched lights");
            let (Answer::Value(Value::String(program_id)), Answer::Value(all)) =
                (&pair[0], &pair[1])
            else {
                return Err(BackendError::Sumo(format!(
                    "traffic light {}: SUMO's answer {pair:?} is not a program id and its programs",
                    t.id
                )));
            };
            let program = find_program(all, program_id).map_err(|m| {
                BackendError::Sumo(format!("traffic light {} program {program_id}: {m}", t.id))
            })?;
            let durations = program_durations(&program).map_err(|m| {
                BackendError::Sumo(format!("traffic light {} program {program_id}: {m}", t.id))
            })?;
            let same = durations.len() == t.own.len()
                && durations
                    .iter()
                    .zip(&t.own)
                    .all(|(a, b)| (a - b).abs() <= 1e-3);
            if !same {
                return Err(BackendError::Sumo(format!(
                    "SUMO runs program {program_id} of traffic light {} with durations {durations:?}, but scenario {name} says {:?} (is another program active?)",
                    t.id, t.own
                )));
            }
            if t.phase < 0 {
                // Not read yet (a light watched later): the running
                // program's own record of its phase.
                if let Value::Compound(items) = &program {
                    t.phase = items.get(2).and_then(Value::as_i32).unwrap_or(0);
                }
            }
            t.running = durations;
            t.program = Some(program);
        }
        Ok(())
    }

    fn conn_mut(&mut self) -> Result<&mut Connection, BackendError> {
        if let Some(m) = &self.failed {
            return Err(BackendError::Sumo(m.clone()));
        }
        self.conn.as_mut().ok_or_else(|| {
            BackendError::Sumo("the TraCI connection is closed (the simulation ended)".into())
        })
    }

    /// Records a failure, adds SUMO's own last words, and kills SUMO: a
    /// simulation that failed once cannot be trusted to continue.
    fn fail(&mut self, e: TraciError) -> BackendError {
        let mut message = format!("{} (scenario {}, t={})", e, self.scenario_name, self.time);
        if let Some(p) = self.process.as_mut() {
            match p.check_alive() {
                Err(exited) => {
                    let _ = write!(message, "; {exited}");
                }
                Ok(()) => {
                    let tail = p.log_tail();
                    if !tail.is_empty() {
                        let _ = write!(message, "; SUMO's last output:\n{tail}");
                    }
                }
            }
            p.kill();
        }
        self.conn = None;
        self.failed = Some(message.clone());
        BackendError::Sumo(message)
    }

    fn exchange(&mut self, req: &Request, during: &str) -> Result<Vec<Answer>, BackendError> {
        let result = self.conn_mut()?.exchange(req, during);
        self.round_trips += 1;
        result.map_err(|e| self.fail(e))
    }

    /// Round trips so far (a test and benchmark figure).
    pub fn round_trips(&self) -> u64 {
        self.round_trips
    }

    /// SUMO's process id, while it runs (tests kill it to check recovery).
    pub fn pid(&self) -> Option<u32> {
        self.process.as_ref().and_then(SumoProcess::id)
    }

    /// One simulation step, with pending traffic-light commands in front.
    fn step(&mut self) -> Result<(), BackendError> {
        let mut req = Request::new();
        for (tl, remaining) in std::mem::take(&mut self.pending) {
            if let Some(t) = self.tls.get(&tl) {
                req.set_var(
                    id::CMD_SET_TL_VARIABLE,
                    id::TL_PHASE_DURATION,
                    &t.id,
                    &Value::Double(remaining),
                );
            }
        }
        req.simulation_step(0.0);
        let during = format!("stepping from t={}", self.time);
        let answers = self.exchange(&req, &during)?;
        let Some(Answer::Step(subs)) = answers.into_iter().last() else {
            let e = TraciError::Framing {
                during,
                message: "the last answer is not a simulation step".into(),
            };
            return Err(self.fail(e));
        };
        // The simulation's own variables first: detector times are read
        // against the new simulation time.
        let (sim_vars, others): (Vec<_>, Vec<_>) = subs
            .iter()
            .partition(|s| s.response == id::RESPONSE_SUBSCRIBE_SIM_VARIABLE);
        for sub in sim_vars.into_iter().chain(others) {
            self.absorb(sub, false)?;
        }
        self.vehicle_steps += self.departed.saturating_sub(self.arrived);
        Ok(())
    }

    /// Interval mode: one `simulationStep` to `target`, after any changed
    /// traffic-light programs (they take effect at this boundary, as
    /// per-step mode's durations do: the running phase keeps its end,
    /// phases that start later get the new durations).
    fn step_to(&mut self, target: f64) -> Result<(), BackendError> {
        let mut programs = Request::new();
        let mut ids: Vec<usize> = self.tls.keys().copied().collect();
        ids.sort_unstable();
        for tl in ids {
            let t = self.tls.get_mut(&tl).expect("key of tls");
            let Some(want) = t.desired.as_ref() else {
                continue;
            };
            let changed = want
                .iter()
                .zip(&t.running)
                .any(|(a, b)| (a - b).abs() > SAME_DURATION);
            if !changed {
                continue;
            }
            let Some(program) = t.program.as_ref() else {
                continue;
            };
            let update = with_durations(program, want, t.phase)
                .map_err(|m| BackendError::Sumo(format!("traffic light {}: {m}", t.id)))?;
            programs.set_var(
                id::CMD_SET_TL_VARIABLE,
                id::TL_COMPLETE_PROGRAM_RYG,
                &t.id,
                &update,
            );
            t.running = want.clone();
            t.program = Some(update);
        }
        if !programs.is_empty() {
            // A round trip of their own: SUMO drops the answers to commands
            // in front of a simulationStep that runs more than one step
            // (it resets its output after every step but the last).
            let during = format!("setting traffic-light programs at t={}", self.time);
            self.exchange(&programs, &during)?;
        }
        let mut req = Request::new();
        // SUMO's clock counts milliseconds: ask for the millisecond it
        // reaches, not a float residue just below it.
        let target = (target * 1000.0).round() / 1000.0;
        req.simulation_step(target);
        let during = format!("stepping from t={} to t={target}", self.time);
        let answers = self.exchange(&req, &during)?;
        if !matches!(answers.first(), Some(Answer::Step(_))) {
            let e = TraciError::Framing {
                during,
                message: "the answer is not a simulation step".into(),
            };
            return Err(self.fail(e));
        }
        // SUMO discards the commands behind a simulationStep that runs more
        // than one step, so the reads are a message of their own.
        let mut reads = Request::new();
        self.push_reads(&mut reads);
        let answers = self.exchange(&reads, &format!("reading the detectors at t={target}"))?;
        self.absorb_reads(&answers, false)?;
        if self.time < target - 5e-4 {
            let e = TraciError::Framing {
                during,
                message: format!("SUMO stopped at t={} before the target", self.time),
            };
            return Err(self.fail(e));
        }
        if self.on_boundary(self.time) {
            self.interval_begin = self.time;
        }
        Ok(())
    }

    /// Whether `t` is a detector-interval boundary (SUMO's clock resolution).
    fn on_boundary(&self, t: f64) -> bool {
        let k = ((t - self.begin) / self.period).round();
        (self.begin + k * self.period - t).abs() < 5e-4
    }

    /// The next detector-interval boundary after `t`: begin + k·period.
    fn next_boundary(&self, t: f64) -> f64 {
        let k = ((t - self.begin) / self.period + 1e-6).floor() + 1.0;
        self.begin + k * self.period
    }

    /// Folds one subscription result into the state. `initial` is the answer
    /// to the subscription itself (before any step): it sets the traffic
    /// lights' phases but counts nothing.
    fn absorb(&mut self, sub: &SubscriptionResult, initial: bool) -> Result<(), BackendError> {
        match sub.response {
            id::RESPONSE_SUBSCRIBE_SIM_VARIABLE => {
                if let Some(t) = sub.var(id::VAR_TIME).and_then(Value::as_f64) {
                    self.time = t;
                }
                if !initial {
                    let n = |v| sub.var(v).and_then(Value::as_i32).unwrap_or(0).max(0) as u64;
                    self.departed += n(id::VAR_DEPARTED_VEHICLES_NUMBER);
                    self.arrived += n(id::VAR_ARRIVED_VEHICLES_NUMBER);
                    self.loaded += n(id::VAR_LOADED_VEHICLES_NUMBER);
                }
            }
            id::RESPONSE_SUBSCRIBE_INDUCTIONLOOP_VARIABLE if self.mode == StepMode::Interval => {
                let Some(&i) = self.detector_index.get(&sub.object_id) else {
                    return Ok(());
                };
                let read = read_detector_interval(sub).map_err(|m| {
                    self.fail(TraciError::Framing {
                        during: format!("reading detector {}", sub.object_id),
                        message: m,
                    })
                })?;
                let (t0, t1) = (self.interval_begin, self.time);
                if !self.on_boundary(t1) {
                    // SUMO's last interval is still the one folded in at
                    // the previous boundary.
                    return Ok(());
                }
                let d = &mut self.detectors[i];
                let still_on: Vec<(String, f64)> = read
                    .last_step
                    .vehicles
                    .iter()
                    .filter(|v| v.leave < 0.0)
                    .map(|v| (v.id.clone(), v.entry))
                    .collect();
                if !initial && t1 > t0 {
                    // SUMO counts a vehicle when it leaves the loop;
                    // greenwave when it enters: move the vehicles on the
                    // loop at either boundary to the interval they entered.
                    let left_from_before = d
                        .on_loop
                        .iter()
                        .filter(|(id, _)| !still_on.iter().any(|(s, _)| s == id))
                        .count() as i64;
                    let entered_still_on = still_on
                        .iter()
                        .filter(|(id, _)| !d.on_loop.iter().any(|(p, _)| p == id))
                        .count() as i64;
                    let count = (read.passed as i64 - left_from_before + entered_still_on).max(0);
                    let speed = if read.passed > 0 && read.speed >= 0.0 {
                        read.speed
                    } else if count > 0 {
                        read.last_step.mean_speed.max(0.0)
                    } else {
                        0.0
                    };
                    // SUMO's last-interval occupancy holds completed
                    // passages only; its E1 file output also counts the
                    // time of the vehicles still on the loop.
                    let on_now: f64 = still_on.iter().map(|(_, entry)| t1 - entry.max(t0)).sum();
                    let occupied =
                        (read.occupancy_pct / 100.0 * (t1 - t0) + on_now).clamp(0.0, t1 - t0);
                    d.count += count as u32;
                    d.speed_sum += speed * count as f64;
                    d.occupied_seconds += occupied;
                    d.seconds += t1 - t0;
                }
                d.on_loop = still_on;
            }
            id::RESPONSE_SUBSCRIBE_INDUCTIONLOOP_VARIABLE => {
                let Some(&i) = self.detector_index.get(&sub.object_id) else {
                    return Ok(());
                };
                let step = read_detector_step(sub).map_err(|m| {
                    self.fail(TraciError::Framing {
                        during: format!("reading detector {}", sub.object_id),
                        message: m,
                    })
                })?;
                let d = &mut self.detectors[i];
                if !initial {
                    for v in &step.vehicles {
                        if !d.prev_vehicles.contains(&v.id) {
                            d.count += 1;
                            d.speed_sum += if step.mean_speed >= 0.0 {
                                step.mean_speed
                            } else if v.leave > v.entry {
                                v.length / (v.leave - v.entry)
                            } else {
                                0.0
                            };
                        }
                    }
                    // The occupied part of the step, from entry and leave
                    // times, as SUMO's own E1 output computes it.
                    let (t1, t0) = (self.time, self.time - self.step_length);
                    let occupied: f64 = step
                        .vehicles
                        .iter()
                        .map(|v| {
                            let leave = if v.leave < 0.0 { t1 } else { v.leave.min(t1) };
                            (leave - v.entry.max(t0)).max(0.0)
                        })
                        .sum();
                    d.occupancy_sum += (occupied / self.step_length).clamp(0.0, 1.0);
                    d.steps += 1;
                }
                d.prev_vehicles = step.vehicles.into_iter().map(|v| v.id).collect();
            }
            id::RESPONSE_SUBSCRIBE_TL_VARIABLE if self.mode == StepMode::Interval => {
                let Some(&tl) = self.tl_by_id.get(&sub.object_id) else {
                    return Ok(());
                };
                let Some(phase) = sub.var(id::TL_CURRENT_PHASE).and_then(Value::as_i32) else {
                    let e = TraciError::Framing {
                        during: format!("reading traffic light {}", sub.object_id),
                        message: format!("phase missing in {sub:?}"),
                    };
                    return Err(self.fail(e));
                };
                let t = self.tls.get_mut(&tl).expect("tl_by_id indexes tls");
                if usize::try_from(phase).map_or(true, |p| p >= t.own.len()) {
                    let m = format!(
                        "SUMO runs traffic light {} in phase {phase}, but scenario {} gives it {} phases",
                        t.id,
                        self.scenario_name,
                        t.own.len()
                    );
                    return Err(BackendError::Sumo(m));
                }
                t.phase = phase;
            }
            id::RESPONSE_SUBSCRIBE_TL_VARIABLE => {
                let Some(&tl) = self.tl_by_id.get(&sub.object_id) else {
                    return Ok(());
                };
                let phase = sub.var(id::TL_CURRENT_PHASE).and_then(Value::as_i32);
                let next = sub.var(id::TL_NEXT_SWITCH).and_then(Value::as_f64);
                let duration = sub.var(id::TL_PHASE_DURATION).and_then(Value::as_f64);
                let (Some(phase), Some(next), Some(duration)) = (phase, next, duration) else {
                    let e = TraciError::Framing {
                        during: format!("reading traffic light {}", sub.object_id),
                        message: format!("phase, next switch or duration missing in {sub:?}"),
                    };
                    return Err(self.fail(e));
                };
                let time = self.time;
                let name = self.scenario_name.clone();
                let t = self.tls.get_mut(&tl).expect("tl_by_id indexes tls");
                if phase == t.phase {
                    return Ok(());
                }
                t.phase = phase;
                let Some(own) = usize::try_from(phase).ok().and_then(|p| t.own.get(p)) else {
                    let m = format!(
                        "SUMO runs traffic light {} in phase {phase}, but scenario {name} gives it {} phases",
                        t.id,
                        t.own.len()
                    );
                    return Err(BackendError::Sumo(m));
                };
                if (own - duration).abs() > 1e-3 {
                    let m = format!(
                        "SUMO runs phase {phase} of traffic light {} for {duration} s, but scenario {name} says {own} s (is another program active?)",
                        t.id
                    );
                    return Err(BackendError::Sumo(m));
                }
                if initial {
                    return Ok(());
                }
                if let Some(want) = t.desired.as_ref().map(|d| d[phase as usize]) {
                    if (want - duration).abs() > SAME_DURATION {
                        // SUMO measures the new phase from its start; keep that
                        // start and move only the end.
                        let remaining = (next - time + want - duration).max(0.0);
                        self.pending.push((tl, remaining));
                    }
                }
            }
            _ => {}
        }
        Ok(())
    }

    /// Watches a traffic light that is not among the scenario's controlled ones.
    fn watch(&mut self, tl: usize, id: String, own: Vec<f64>) -> Result<(), BackendError> {
        self.tls.insert(
            tl,
            TlState {
                id: id.clone(),
                running: own.clone(),
                own,
                desired: None,
                phase: -1,
                program: None,
            },
        );
        self.tl_by_id.insert(id.clone(), tl);
        if self.mode == StepMode::Interval {
            // Its phase comes with the reads after every step; the program
            // read also gives the phase it runs now.
            return self.fetch_programs(&[tl]);
        }
        let mut req = Request::new();
        req.subscribe(
            id::CMD_SUBSCRIBE_TL_VARIABLE,
            0.0,
            self.end + 1.0,
            &id,
            &TL_VARS,
        );
        let answers = self.exchange(&req, &format!("subscribing traffic light {id}"))?;
        for a in answers {
            if let Answer::Subscribed(Some(sub)) = a {
                self.absorb(&sub, true)?;
            }
        }
        Ok(())
    }

    /// At the scenario's end: asks for the vehicles still waiting, closes
    /// SUMO so it completes the tripinfo file, and reads the trip measures.
    fn finish(&mut self) -> Result<(), BackendError> {
        let mut req = Request::new();
        req.get_var(id::CMD_GET_SIM_VARIABLE, id::VAR_PENDING_VEHICLES, "");
        req.close();
        let answers = self.exchange(&req, "closing SUMO at the scenario's end")?;
        let waiting = match answers.first() {
            Some(Answer::Value(Value::StringList(l))) => l.len() as u64,
            _ => 0,
        };
        self.conn = None;
        if let Some(p) = self.process.as_mut() {
            p.wait_or_kill(Duration::from_secs(10));
        }
        let mut s = self.counter_summary(waiting);
        if let Some(path) = &self.tripinfo {
            let trips = read_tripinfo(path).map_err(BackendError::Sumo)?;
            trips.fill(&mut s);
            if self.mode == StepMode::Interval {
                s.vehicle_steps = (trips.driven_seconds / self.step_length).round() as u64;
            }
        }
        self.final_summary = Some(s);
        Ok(())
    }

    fn counter_summary(&self, waiting: u64) -> TripSummary {
        TripSummary {
            sim_seconds: self.time,
            vehicles_inserted: self.departed,
            vehicles_arrived: self.arrived,
            vehicles_unfinished: self.departed.saturating_sub(self.arrived),
            vehicles_waiting: waiting,
            mean_travel_time_s: 0.0,
            mean_delay_s: 0.0,
            vehicle_steps: self.vehicle_steps,
        }
    }
}

const DETECTOR_VARS: [u8; 2] = [id::LAST_STEP_VEHICLE_DATA, id::LAST_STEP_MEAN_SPEED];

/// Interval mode: SUMO's aggregates of the interval that just ended, and
/// the last step's vehicles to move those on the loop at the boundary into
/// the interval they entered.
const DETECTOR_INTERVAL_VARS: [u8; 5] = [
    id::VAR_LAST_INTERVAL_NUMBER,
    id::VAR_LAST_INTERVAL_SPEED,
    id::VAR_LAST_INTERVAL_OCCUPANCY,
    id::LAST_STEP_VEHICLE_DATA,
    id::LAST_STEP_MEAN_SPEED,
];

const TL_VARS: [u8; 3] = [
    id::TL_CURRENT_PHASE,
    id::TL_NEXT_SWITCH,
    id::TL_PHASE_DURATION,
];

impl Simulation for SumoSim {
    fn time(&self) -> f64 {
        self.time
    }

    fn step_length(&self) -> f64 {
        self.step_length
    }

    fn advance_to(&mut self, until: f64) -> Result<(), BackendError> {
        if !until.is_finite() {
            return Err(BackendError::Invalid(format!(
                "advance_to({until}): expected a finite time"
            )));
        }
        let target = until.min(self.end);
        // SUMO's clock counts milliseconds; half a millisecond absorbs
        // the float residue of summed step lengths.
        match self.mode {
            StepMode::PerStep => {
                while self.time < target - 5e-4 {
                    self.step()?;
                }
            }
            StepMode::Interval => {
                // Stopping at every boundary on the way keeps each of
                // SUMO's intervals; the worker's episode step is one.
                while self.time < target - 5e-4 {
                    let next = self.next_boundary(self.time).min(target);
                    self.step_to(next)?;
                }
            }
        }
        if self.finished() && self.final_summary.is_none() && self.conn.is_some() {
            self.finish()?;
        }
        Ok(())
    }

    fn finished(&self) -> bool {
        self.time >= self.end - 5e-4
    }

    fn take_detector_intervals(&mut self) -> Result<Vec<DetectorInterval>, BackendError> {
        if let Some(m) = &self.failed {
            return Err(BackendError::Sumo(m.clone()));
        }
        Ok(self
            .detectors
            .iter_mut()
            .map(|d| {
                let occupancy = if d.steps > 0 {
                    d.occupancy_sum / d.steps as f64
                } else if d.seconds > 0.0 {
                    d.occupied_seconds / d.seconds
                } else {
                    0.0
                };
                let i = DetectorInterval {
                    count: d.count,
                    mean_speed: if d.count > 0 {
                        d.speed_sum / d.count as f64
                    } else {
                        0.0
                    },
                    occupancy: occupancy.clamp(0.0, 1.0),
                };
                d.count = 0;
                d.speed_sum = 0.0;
                d.occupancy_sum = 0.0;
                d.steps = 0;
                d.occupied_seconds = 0.0;
                d.seconds = 0.0;
                i
            })
            .collect())
    }

    fn set_phase_durations(&mut self, tl: usize, durations: &[f64]) -> Result<(), BackendError> {
        if let Some(bad) = durations.iter().find(|d| !(d.is_finite() && **d > 0.0)) {
            return Err(BackendError::Invalid(format!(
                "traffic light {tl}: phase duration {bad} is not a positive number of seconds"
            )));
        }
        if !self.tls.contains_key(&tl) {
            return Err(BackendError::Invalid(format!(
                "traffic light index {tl} is not watched in scenario {}; SumoSim watches the scenario's controlled traffic lights (use SumoSim::watch_tl for others)",
                self.scenario_name
            )));
        }
        let t = self.tls.get_mut(&tl).expect("checked above");
        if durations.len() != t.own.len() {
            return Err(BackendError::Invalid(format!(
                "traffic light {}: {} durations given, its program has {} phases",
                t.id,
                durations.len(),
                t.own.len()
            )));
        }
        t.desired = Some(durations.to_vec());
        Ok(())
    }

    fn summary(&mut self) -> Result<TripSummary, BackendError> {
        if let Some(s) = &self.final_summary {
            return Ok(s.clone());
        }
        let mut req = Request::new();
        req.get_var(id::CMD_GET_SIM_VARIABLE, id::VAR_PENDING_VEHICLES, "");
        if self.mode == StepMode::Interval {
            // Interval mode has no per-step counters to sum.
            req.get_var(id::CMD_GET_VEHICLE_VARIABLE, id::ID_COUNT, "");
        }
        let answers = self.exchange(&req, "asking for the vehicles waiting to depart")?;
        let waiting = match answers.first() {
            Some(Answer::Value(Value::StringList(l))) => l.len() as u64,
            _ => 0,
        };
        let running = match (self.mode, answers.get(1)) {
            (StepMode::Interval, Some(Answer::Value(Value::Int(n)))) => Some((*n).max(0) as u64),
            _ => None,
        };
        let mut s = self.counter_summary(waiting);
        if let Some(path) = &self.tripinfo {
            // Only the vehicles that arrived so far are in the file (as far
            // as SUMO has flushed it).
            if let Ok(trips) = read_tripinfo(path) {
                trips.fill_means(&mut s);
                if let Some(running) = running {
                    s.vehicles_arrived = trips.arrived;
                    s.vehicles_unfinished = running;
                    s.vehicles_inserted = trips.arrived + running;
                }
            }
        }
        Ok(s)
    }
}

impl SumoSim {
    /// Watches traffic light `tl` (index into `Net::tl_logics`) so that
    /// [`Simulation::set_phase_durations`] works for it though the scenario
    /// does not control it.
    pub fn watch_tl(&mut self, scenario: &Scenario, tl: usize) -> Result<(), BackendError> {
        if self.tls.contains_key(&tl) {
            return Ok(());
        }
        let logic = scenario.net.tl_logics.get(tl).ok_or_else(|| {
            BackendError::Invalid(format!(
                "traffic light index {tl} is not in the network's {} tlLogics",
                scenario.net.tl_logics.len()
            ))
        })?;
        self.watch(
            tl,
            logic.id.clone(),
            logic.phases.iter().map(|p| p.duration).collect(),
        )
    }
}

impl Drop for SumoSim {
    fn drop(&mut self) {
        if let Some(conn) = self.conn.as_mut() {
            // A polite close lets SUMO finish its files; the process is
            // killed below regardless.
            let mut req = Request::new();
            req.close();
            let _ = conn.exchange(&req, "closing SUMO");
        }
        if let Some(p) = self.process.as_mut() {
            p.wait_or_kill(Duration::from_millis(200));
        }
    }
}

/// One vehicle in a detector's last-step data.
#[derive(Debug, Clone, PartialEq)]
struct LoopVehicle {
    id: String,
    length: f64,
    entry: f64,
    /// -1 while the vehicle is still on the loop.
    leave: f64,
}

#[derive(Debug, Clone, PartialEq)]
struct DetectorStep {
    vehicles: Vec<LoopVehicle>,
    /// Mean speed of the vehicles on the loop in m/s, -1 when none.
    mean_speed: f64,
}

/// Reads `LAST_STEP_VEHICLE_DATA` (compound: int n, then per vehicle id,
/// length, entry time, leave time, type) and the mean speed.
fn read_detector_step(sub: &SubscriptionResult) -> Result<DetectorStep, String> {
    let mean_speed = sub
        .var(id::LAST_STEP_MEAN_SPEED)
        .and_then(Value::as_f64)
        .ok_or("no mean speed")?;
    let Some(Value::Compound(items)) = sub.var(id::LAST_STEP_VEHICLE_DATA) else {
        return Err(format!("vehicle data is not a compound in {sub:?}"));
    };
    let n = items
        .first()
        .and_then(Value::as_i32)
        .ok_or("vehicle data does not start with a count")?;
    if n < 0 || items.len() != 1 + 5 * n as usize {
        return Err(format!(
            "vehicle data announces {n} vehicles in {} items; expected 1 + 5 per vehicle",
            items.len()
        ));
    }
    let vehicles = items[1..]
        .chunks_exact(5)
        .map(|c| match c {
            [Value::String(id), Value::Double(length), Value::Double(entry), Value::Double(leave), Value::String(_)] => {
                Ok(LoopVehicle {
                    id: id.clone(),
                    length: *length,
                    entry: *entry,
                    leave: *leave,
                })
            }
            other => Err(format!(
                "vehicle data entry {other:?} is not (id, length, entry, leave, type)"
            )),
        })
        .collect::<Result<_, _>>()?;
    Ok(DetectorStep {
        vehicles,
        mean_speed,
    })
}

/// What interval mode reads from one detector at a boundary.
#[derive(Debug, Clone, PartialEq)]
struct DetectorIntervalRead {
    /// Vehicles that left the loop in the interval (SUMO's `nVehContrib`).
    passed: u32,
    /// Their mean speed in m/s, -1 when none.
    speed: f64,
    /// Occupancy by completed passages, in percent.
    occupancy_pct: f64,
    /// The boundary step's vehicles, for those still on the loop.
    last_step: DetectorStep,
}

fn read_detector_interval(sub: &SubscriptionResult) -> Result<DetectorIntervalRead, String> {
    let passed = sub
        .var(id::VAR_LAST_INTERVAL_NUMBER)
        .and_then(Value::as_i32)
        .ok_or("no last-interval vehicle number")?;
    let speed = sub
        .var(id::VAR_LAST_INTERVAL_SPEED)
        .and_then(Value::as_f64)
        .ok_or("no last-interval speed")?;
    let occupancy_pct = sub
        .var(id::VAR_LAST_INTERVAL_OCCUPANCY)
        .and_then(Value::as_f64)
        .ok_or("no last-interval occupancy")?;
    Ok(DetectorIntervalRead {
        passed: passed.max(0) as u32,
        speed,
        occupancy_pct,
        last_step: read_detector_step(sub)?,
    })
}

/// The logic compound of `program_id` among a traffic light's programs
/// (`TL_COMPLETE_DEFINITION_RYG`: a compound of logics, each a compound of
/// program id, type, phase index, phases and parameters).
fn find_program(all: &Value, program_id: &str) -> Result<Value, String> {
    let Value::Compound(logics) = all else {
        return Err(format!(
            "the programs are a {}, expected a compound",
            all.type_name()
        ));
    };
    logics
        .iter()
        .find(|l| matches!(l, Value::Compound(items) if items.first().and_then(Value::as_str) == Some(program_id)))
        .cloned()
        .ok_or_else(|| format!("not among SUMO's {} programs", logics.len()))
}

/// The phases of a logic compound: each a compound of duration, state,
/// minDur, maxDur, next phases and name.
fn program_phases(logic: &Value) -> Result<&[Value], String> {
    match logic {
        Value::Compound(items) if items.len() == 5 => match &items[3] {
            Value::Compound(phases) => Ok(phases),
            other => Err(format!(
                "phases are a {}, expected a compound",
                other.type_name()
            )),
        },
        other => Err(format!("the logic {other:?} is not a compound of 5 items")),
    }
}

fn program_durations(logic: &Value) -> Result<Vec<f64>, String> {
    program_phases(logic)?
        .iter()
        .map(|p| match p {
            Value::Compound(f) if f.len() == 6 => f[0]
                .as_f64()
                .ok_or_else(|| format!("phase duration {:?} is not a number", f[0])),
            other => Err(format!("phase {other:?} is not a compound of 6 items")),
        })
        .collect()
}

/// `logic` with new phase durations and `phase` as the current phase, as
/// `TL_COMPLETE_PROGRAM_RYG` takes it. SUMO keeps the running phase's
/// scheduled end when the program it replaces has the same id.
fn with_durations(logic: &Value, durations: &[f64], phase: i32) -> Result<Value, String> {
    let n = program_phases(logic)?.len();
    if durations.len() != n {
        return Err(format!(
            "{} durations for a program of {n} phases",
            durations.len()
        ));
    }
    let Value::Compound(items) = logic else {
        unreachable!("program_phases checked the compound");
    };
    let mut items = items.clone();
    items[2] = Value::Int(phase.max(0));
    if let Value::Compound(phases) = &mut items[3] {
        for (p, d) in phases.iter_mut().zip(durations) {
            if let Value::Compound(f) = p {
                f[0] = Value::Double(*d);
            }
        }
    }
    Ok(Value::Compound(items))
}

/// Interval mode reads SUMO's own E1 aggregation, so every scenario loop
/// must aggregate over exactly the episode step (intervals then end at
/// begin + k·episode_step, SUMO's default detector begin being the
/// simulation's). `files` are the SUMO options [`scenario_files`] made.
pub fn check_detector_periods(scenario: &Scenario, files: &[String]) -> Result<(), BackendError> {
    let want = scenario.config.episode_step.max(1.0);
    let additionals = files
        .iter()
        .position(|a| a == "-a")
        .and_then(|i| files.get(i + 1))
        .map(|a| a.split(',').map(PathBuf::from).collect::<Vec<_>>())
        .unwrap_or_default();
    for path in additionals {
        let text = std::fs::read_to_string(&path).map_err(|e| {
            BackendError::Invalid(format!(
                "cannot read additional file {}: {e}",
                path.display()
            ))
        })?;
        if !text.contains("<inductionLoop") && !text.contains("<e1Detector") {
            continue;
        }
        let doc = roxmltree::Document::parse(&text)
            .map_err(|e| BackendError::Invalid(format!("{}: {e}", path.display())))?;
        for e in doc
            .descendants()
            .filter(|n| n.has_tag_name("inductionLoop") || n.has_tag_name("e1Detector"))
        {
            let id = e.attribute("id").unwrap_or("?");
            if !scenario.detectors.iter().any(|d| d.id == id) {
                continue;
            }
            let line = doc.text_pos_at(e.range().start).row;
            let period = e.attribute("period").or_else(|| e.attribute("freq"));
            let ok = period
                .and_then(|p| p.parse::<f64>().ok())
                .is_some_and(|p| (p - want).abs() < 1e-6);
            if !ok {
                return Err(BackendError::Invalid(format!(
                    "{}:{line}: <inductionLoop id=\"{id}\">: period=\"{}\", expected period=\"{}\" (the scenario's episode_step: SumoSim's interval mode reads SUMO's own aggregation over it)",
                    path.display(),
                    period.unwrap_or("(none)"),
                    fmt_num(want)
                )));
            }
            if let Some(begin) = e.attribute("begin") {
                return Err(BackendError::Invalid(format!(
                    "{}:{line}: <inductionLoop id=\"{id}\">: begin=\"{begin}\" moves its intervals off the episode steps; remove it",
                    path.display()
                )));
            }
        }
    }
    Ok(())
}

/// Trip measures from a SUMO tripinfo file.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TripInfos {
    /// Vehicles that departed (arrived or not).
    pub departed: u64,
    pub arrived: u64,
    /// Departed but still driving at the end (`write-unfinished`).
    pub unfinished: u64,
    /// Never inserted (`write-undeparted`).
    pub undeparted: u64,
    /// Σ duration of arrived vehicles.
    pub arrived_duration_sum: f64,
    /// Σ (timeLoss + departDelay) over every vehicle in the file.
    pub delay_sum: f64,
    /// Vehicles in the file.
    pub vehicles: u64,
    /// Σ duration of departed vehicles, arrived or not: the time vehicles
    /// spent in the network, for `vehicle_steps` when greenwave does not
    /// watch every step.
    pub driven_seconds: f64,
}

impl TripInfos {
    pub fn mean_travel_time(&self) -> f64 {
        if self.arrived == 0 {
            0.0
        } else {
            self.arrived_duration_sum / self.arrived as f64
        }
    }

    pub fn mean_delay(&self) -> f64 {
        if self.vehicles == 0 {
            0.0
        } else {
            self.delay_sum / self.vehicles as f64
        }
    }

    fn fill_means(&self, s: &mut TripSummary) {
        s.mean_travel_time_s = self.mean_travel_time();
        s.mean_delay_s = self.mean_delay();
    }

    /// Completes a summary at the scenario's end: the file then holds every
    /// vehicle, unfinished and undeparted ones included.
    fn fill(&self, s: &mut TripSummary) {
        self.fill_means(s);
        s.vehicles_arrived = self.arrived;
        s.vehicles_unfinished = self.unfinished;
        s.vehicles_inserted = self.departed;
        s.vehicles_waiting = s.vehicles_waiting.max(self.undeparted);
    }
}

/// Reads a tripinfo file, complete or still being written: SUMO writes one
/// `<tripinfo .../>` per line, so each complete line is read on its own.
pub fn read_tripinfo(path: &Path) -> Result<TripInfos, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read SUMO's tripinfo file {}: {e}", path.display()))?;
    let mut t = TripInfos::default();
    for (n, line) in text.lines().enumerate() {
        let line = line.trim();
        if !line.starts_with("<tripinfo ") || !line.ends_with("/>") {
            continue;
        }
        let doc = roxmltree::Document::parse(line)
            .map_err(|e| format!("{}:{}: <tripinfo>: {e}", path.display(), n + 1))?;
        let e = doc.root_element();
        let num = |a: &str| -> Result<f64, String> {
            let v = e.attribute(a).ok_or_else(|| {
                format!(
                    "{}:{}: <tripinfo id=\"{}\">: attribute {a} is missing",
                    path.display(),
                    n + 1,
                    e.attribute("id").unwrap_or("?")
                )
            })?;
            v.parse::<f64>().map_err(|_| {
                format!(
                    "{}:{}: <tripinfo>: {a}=\"{v}\" is not a number",
                    path.display(),
                    n + 1
                )
            })
        };
        let depart = num("depart")?;
        let arrival = num("arrival")?;
        t.vehicles += 1;
        t.delay_sum += num("timeLoss")? + num("departDelay")?;
        if depart < 0.0 {
            t.undeparted += 1;
        } else {
            t.departed += 1;
            t.driven_seconds += num("duration")?.max(0.0);
            if arrival < 0.0 {
                t.unfinished += 1;
            } else {
                t.arrived += 1;
                t.arrived_duration_sum += num("duration")?;
            }
        }
    }
    Ok(t)
}

/// A number as SUMO's option parser reads it: Rust's `Display` for `f64`
/// writes plain decimals (never an exponent) and drops a trailing `.0`.
fn fmt_num(v: f64) -> String {
    format!("{v}")
}

/// SUMO's input options for the scenario's files: `-n`, `-r`, `-a`.
///
/// Files named in `scenario.toml` win; otherwise the folder's `*.net.xml`,
/// `*.rou.xml` and `*.add.xml`. Detectors that none of the additional files
/// define (generated ones) are written into `work` as one more additional
/// file.
pub fn scenario_files(scenario: &Scenario, work: &Path) -> Result<Vec<String>, BackendError> {
    let cfg = &scenario.config;
    let dir = &scenario.dir;
    let in_dir = |names: &[String]| -> Vec<PathBuf> { names.iter().map(|n| dir.join(n)).collect() };
    let nets = if cfg.net_file.is_empty() {
        files_ending(dir, ".net.xml")?
    } else {
        in_dir(std::slice::from_ref(&cfg.net_file))
    };
    let [net] = nets.as_slice() else {
        return Err(BackendError::Invalid(format!(
            "scenario {}: expected one *.net.xml (or net_file in scenario.toml), found {}",
            dir.display(),
            nets.len()
        )));
    };
    let routes = if cfg.route_files.is_empty() {
        files_ending(dir, ".rou.xml")?
    } else {
        in_dir(&cfg.route_files)
    };
    let mut additionals = if cfg.additional_files.is_empty() {
        files_ending(dir, ".add.xml")?
    } else {
        in_dir(&cfg.additional_files)
    };
    for f in std::iter::once(net).chain(&routes).chain(&additionals) {
        if !f.is_file() {
            return Err(BackendError::Invalid(format!(
                "scenario {}: file {} does not exist",
                dir.display(),
                f.display()
            )));
        }
    }
    let defines_loops = additionals.iter().any(|f| {
        std::fs::read_to_string(f)
            .map(|t| t.contains("<inductionLoop"))
            .unwrap_or(false)
    });
    if !defines_loops && !scenario.detectors.is_empty() {
        let path = work.join("greenwave.det.add.xml");
        write_detectors(&path, scenario)?;
        additionals.push(path);
    }
    let join = |v: &[PathBuf]| {
        v.iter()
            .map(|p| p.display().to_string())
            .collect::<Vec<_>>()
            .join(",")
    };
    let mut args = vec!["-n".to_string(), net.display().to_string()];
    if !routes.is_empty() {
        args.extend(["-r".to_string(), join(&routes)]);
    }
    if !additionals.is_empty() {
        args.extend(["-a".to_string(), join(&additionals)]);
    }
    Ok(args)
}

fn files_ending(dir: &Path, suffix: &str) -> Result<Vec<PathBuf>, BackendError> {
    let entries = std::fs::read_dir(dir).map_err(|e| {
        BackendError::Invalid(format!(
            "cannot list scenario folder {}: {e}",
            dir.display()
        ))
    })?;
    let mut v: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            p.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| n.ends_with(suffix))
        })
        .collect();
    v.sort();
    Ok(v)
}

/// Writes the scenario's detectors as SUMO `inductionLoop`s. Their own
/// output goes nowhere: greenwave reads them over TraCI.
fn write_detectors(path: &Path, scenario: &Scenario) -> Result<(), BackendError> {
    let mut s = String::from("<additional>\n");
    for d in &scenario.detectors {
        let _ = writeln!(
            s,
            "    <inductionLoop id=\"{}\" lane=\"{}\" pos=\"{}\" period=\"{}\" file=\"NUL\"/>",
            xml_escape(&d.id),
            xml_escape(&d.lane),
            d.pos,
            scenario.config.episode_step.max(1.0)
        );
    }
    s.push_str("</additional>\n");
    std::fs::write(path, s).map_err(|e| {
        BackendError::Sumo(format!(
            "cannot write the detector file {}: {e}",
            path.display()
        ))
    })
}

fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Finds SUMO: `$SUMO_BINARY`, else `.venv/bin/sumo` in the repository
/// (searched upwards from the current folder and from this crate's source
/// folder), else `sumo` on `PATH`.
pub fn find_sumo() -> Result<PathBuf, BackendError> {
    let mut tried = Vec::new();
    if let Some(b) = std::env::var_os("SUMO_BINARY").filter(|b| !b.is_empty()) {
        let p = PathBuf::from(b);
        if p.is_file() {
            return Ok(p);
        }
        return Err(BackendError::Sumo(format!(
            "SUMO_BINARY={} is not a file",
            p.display()
        )));
    }
    let starts = [
        std::env::current_dir().ok(),
        Some(PathBuf::from(env!("CARGO_MANIFEST_DIR"))),
    ];
    for start in starts.into_iter().flatten() {
        for dir in start.ancestors() {
            let p = dir.join(".venv/bin/sumo");
            if p.is_file() {
                return Ok(p);
            }
            tried.push(p.display().to_string());
            if dir.join(".git").exists() {
                break;
            }
        }
    }
    if let Some(path) = std::env::var_os("PATH") {
        for dir in std::env::split_paths(&path) {
            let p = dir.join("sumo");
            if p.is_file() {
                return Ok(p);
            }
        }
    }
    tried.push("sumo on PATH".into());
    Err(BackendError::Sumo(format!(
        "SUMO not found (set SUMO_BINARY or run scripts/setup-sumo); tried {}",
        tried.join(", ")
    )))
}

/// The `eclipse-sumo` wheel installs `bin/sumo` as a Python script that runs
/// the real binary as its child. Killing that script would leave SUMO
/// running, so greenwave runs the real binary, found next to the package.
pub fn unwrap_python_launcher(binary: &Path) -> PathBuf {
    let head = std::fs::read(binary)
        .map(|b| b[..b.len().min(512)].to_vec())
        .unwrap_or_default();
    let text = String::from_utf8_lossy(&head);
    if !(text.starts_with("#!") && text.contains("from sumo import")) {
        return binary.to_path_buf();
    }
    let name = binary
        .file_name()
        .map(|n| n.to_os_string())
        .unwrap_or_else(|| "sumo".into());
    let venv = binary.parent().and_then(Path::parent);
    if let Some(lib) = venv.map(|v| v.join("lib")) {
        if let Ok(entries) = std::fs::read_dir(&lib) {
            for e in entries.flatten() {
                let real = e.path().join("site-packages/sumo/bin").join(&name);
                if real.is_file() {
                    return real;
                }
            }
        }
    }
    binary.to_path_buf()
}

/// The SUMO_HOME of a binary inside a SUMO tree (`<home>/bin/sumo` next to
/// `<home>/data`), unless the environment already sets one. SUMO reads its
/// XML schemas from there.
pub fn sumo_home_for(binary: &Path) -> Option<PathBuf> {
    if std::env::var_os("SUMO_HOME").is_some_and(|h| !h.is_empty()) {
        return None;
    }
    let home = binary.parent()?.parent()?;
    home.join("data").is_dir().then(|| home.to_path_buf())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn data(vehicles: &[(&str, f64, f64)]) -> Value {
        let mut items = vec![Value::Int(vehicles.len() as i32)];
        for (id, entry, leave) in vehicles {
            items.extend([
                Value::String(id.to_string()),
                Value::Double(5.0),
                Value::Double(*entry),
                Value::Double(*leave),
                Value::String("car".into()),
            ]);
        }
        Value::Compound(items)
    }

    #[test]
    fn reads_detector_step() {
        let sub = SubscriptionResult {
            response: id::RESPONSE_SUBSCRIBE_INDUCTIONLOOP_VARIABLE,
            object_id: "d".into(),
            vars: vec![
                (id::LAST_STEP_VEHICLE_DATA, Ok(data(&[("a", 1.0, -1.0)]))),
                (id::LAST_STEP_MEAN_SPEED, Ok(Value::Double(12.5))),
            ],
        };
        let s = read_detector_step(&sub).unwrap();
        assert_eq!(s.vehicles.len(), 1);
        assert_eq!(s.vehicles[0].id, "a");
        assert_eq!(s.mean_speed, 12.5);

        let mut bad = sub.clone();
        bad.vars[0].1 = Ok(Value::Compound(vec![Value::Int(2)]));
        assert!(read_detector_step(&bad).is_err());
    }

    #[test]
    fn reads_partial_and_complete_tripinfo() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("t.xml");
        std::fs::write(
            &p,
            r#"<tripinfos>
    <tripinfo id="a" depart="1.00" departDelay="1.00" arrival="11.00" duration="10.00" timeLoss="2.00"/>
    <tripinfo id="b" depart="2.00" departDelay="0.00" arrival="-1.00" duration="5.00" timeLoss="3.00" vaporized="end"/>
    <tripinfo id="c" depart="-1.00" departDelay="6.00" arrival="-1.00" duration="-1.00" timeLoss="0.00"/>
    <tripinfo id="d" depart="3.00" depa"#,
        )
        .unwrap();
        let t = read_tripinfo(&p).unwrap();
        assert_eq!(
            (t.departed, t.arrived, t.unfinished, t.undeparted),
            (2, 1, 1, 1)
        );
        assert_eq!(t.mean_travel_time(), 10.0);
        assert_eq!(t.mean_delay(), (3.0 + 3.0 + 6.0) / 3.0);
    }

    fn logic(id: &str, durations: &[f64]) -> Value {
        let phase = |d: f64| {
            Value::Compound(vec![
                Value::Double(d),
                Value::String("Gr".into()),
                Value::Double(d),
                Value::Double(d),
                Value::Compound(vec![]),
                Value::String(String::new()),
            ])
        };
        Value::Compound(vec![
            Value::String(id.into()),
            Value::Int(0),
            Value::Int(0),
            Value::Compound(durations.iter().map(|d| phase(*d)).collect()),
            Value::Compound(vec![]),
        ])
    }

    #[test]
    fn programs_are_found_and_given_new_durations() {
        let all = Value::Compound(vec![logic("off", &[1.0]), logic("0", &[30.0, 3.0])]);
        let p = find_program(&all, "0").unwrap();
        assert_eq!(program_durations(&p).unwrap(), vec![30.0, 3.0]);
        assert!(find_program(&all, "missing").is_err());

        let q = with_durations(&p, &[20.0, 3.0], 1).unwrap();
        assert_eq!(program_durations(&q).unwrap(), vec![20.0, 3.0]);
        let Value::Compound(items) = &q else {
            unreachable!()
        };
        assert_eq!(items[2], Value::Int(1), "the running phase is kept");
        assert_eq!(items[0], Value::String("0".into()), "the same program id");
        assert!(with_durations(&p, &[20.0], 0).is_err());
    }

    #[test]
    fn detector_periods_must_be_the_episode_step() {
        let dir = tempfile::tempdir().unwrap();
        let mut scenario = common::scenario::load(
            &Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/network-a"),
        )
        .unwrap();
        scenario.config.episode_step = 120.0;
        scenario.detectors.truncate(1);
        scenario.detectors[0].id = "d1".into();
        let add = dir.path().join("x.add.xml");
        let files = vec!["-a".to_string(), add.display().to_string()];
        std::fs::write(
            &add,
            r#"<additional><inductionLoop id="d1" lane="e_0" pos="10" period="120" file="NUL"/></additional>"#,
        )
        .unwrap();
        check_detector_periods(&scenario, &files).unwrap();
        std::fs::write(
            &add,
            "<additional>\n<inductionLoop id=\"d1\" lane=\"e_0\" pos=\"10\" period=\"60\" file=\"NUL\"/></additional>",
        )
        .unwrap();
        let e = check_detector_periods(&scenario, &files)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("x.add.xml:2") && e.contains("period=\"60\"") && e.contains("120"),
            "{e}"
        );
    }

    #[test]
    fn numbers_for_sumo_options() {
        assert_eq!(fmt_num(3600.0), "3600");
        assert_eq!(fmt_num(0.75), "0.75");
        assert_eq!(fmt_num(1e-7), "0.0000001");
    }
}
