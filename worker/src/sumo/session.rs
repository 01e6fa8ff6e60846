//! [`Session`]: one SUMO run over one TraCI connection, what both step
//! modes share: the process and its work folder, the clock, the watched
//! traffic lights, the round-trip count and the failure state.

use std::collections::HashMap;
use std::fmt::Write as _;
use std::net::{Ipv4Addr, SocketAddr};
use std::path::PathBuf;

use common::measures::TripSummary;
use common::model::Scenario;
use common::sumo::meandata::MeanData;

use super::client::{self, Connection, TraciError};
use super::codec::{Answer, Request};
use super::files::{add_additional, check_detector_periods, lane_data_additional, scenario_files};
use super::options::{StepMode, SumoOptions};
use super::process::{
    run_args, statistic_args, tripinfo_args, SumoBinary, SumoProcess, QUIET_ARGS,
};
use crate::backend::BackendError;

/// One SUMO run over one TraCI connection: what both step modes share.
pub(super) struct Session {
    pub(super) conn: Option<Connection>,
    pub(super) process: Option<SumoProcess>,
    /// SUMO's log, tripinfo and generated files; removed on drop unless kept.
    work: Option<tempfile::TempDir>,
    pub(super) tripinfo: Option<PathBuf>,
    /// SUMO's `--statistic-output`, read for the teleport count at the end.
    pub(super) statistics: Option<PathBuf>,
    pub(super) teleports: Option<u64>,
    /// SUMO's `laneData` output, when asked for (`SumoOptions::lane_data`),
    /// and what it held once SUMO closed.
    pub(super) lane_data: Option<PathBuf>,
    pub(super) traffic: Option<MeanData>,
    pub(super) scenario_name: String,
    pub(super) time: f64,
    pub(super) step_length: f64,
    pub(super) end: f64,
    /// Watched traffic lights, by index into `Net::tl_logics`.
    pub(super) tls: HashMap<usize, TlState>,
    pub(super) tl_by_id: HashMap<String, usize>,
    /// TraCI round trips so far: the cost measure of this backend.
    pub(super) round_trips: u64,
    /// The final measures, read once SUMO closed at the scenario's end.
    pub(super) final_summary: Option<TripSummary>,
    /// Set by the first failure: the simulation cannot go on after one.
    pub(super) failed: Option<String>,
    /// `Scenario::lane_area_detectors`' ids, in order.
    pub(super) lane_areas: Vec<String>,
}

/// A traffic light whose phases greenwave watches.
#[derive(Debug, Clone)]
pub(super) struct TlState {
    pub(super) id: String,
    /// The scenario's durations, to check SUMO runs the same program.
    pub(super) own: Vec<f64>,
    /// Durations phases get when they start; `None` leaves SUMO's program alone.
    pub(super) desired: Option<Vec<f64>>,
    /// Phase index seen after the previous step.
    pub(super) phase: i32,
}

impl TlState {
    pub(super) fn new(id: String, own: Vec<f64>) -> TlState {
        TlState {
            id,
            own,
            desired: None,
            phase: -1,
        }
    }
}

/// The simulation's vehicle counters, as per-step mode sums them.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Counters {
    pub(super) departed: u64,
    pub(super) arrived: u64,
    pub(super) loaded: u64,
    pub(super) vehicle_steps: u64,
}

pub(super) fn sumo_err(e: TraciError) -> BackendError {
    BackendError::Sumo(e.to_string())
}

impl Session {
    /// A session not yet connected, standing at the scenario's begin time.
    pub(super) fn new(scenario: &Scenario, opts: &SumoOptions) -> Session {
        let cfg = &scenario.config;
        Session {
            conn: None,
            process: None,
            work: None,
            tripinfo: opts.remote_tripinfo.clone(),
            statistics: None,
            teleports: None,
            lane_data: None,
            traffic: None,
            scenario_name: if cfg.name.is_empty() {
                scenario.dir.display().to_string()
            } else {
                cfg.name.clone()
            },
            time: cfg.begin,
            step_length: cfg.step_length,
            end: cfg.end,
            tls: HashMap::new(),
            tl_by_id: HashMap::new(),
            round_trips: 0,
            final_summary: None,
            failed: None,
            lane_areas: scenario
                .lane_area_detectors
                .iter()
                .map(|d| d.id.clone())
                .collect(),
        }
    }

    /// Starts a SUMO process and connects; retries with another port when
    /// SUMO dies before accepting (the port may have been taken meanwhile).
    pub(super) fn start(
        &mut self,
        scenario: &Scenario,
        seed: u64,
        opts: &SumoOptions,
    ) -> Result<Connection, BackendError> {
        let sumo = SumoBinary::given_or_found(opts.binary.as_deref())?;
        let mut builder = tempfile::Builder::new();
        builder.prefix("greenwave-sumo-");
        let work = builder.tempdir().map_err(|e| {
            BackendError::Sumo(format!("cannot create a work folder for SUMO: {e}"))
        })?;
        let mut files = scenario_files(scenario, work.path())?;
        if opts.lane_data {
            let out = work.path().join("lanes.xml");
            let add = lane_data_additional(
                work.path(),
                &out,
                scenario.config.end - scenario.config.begin,
            )?;
            add_additional(&mut files, &add);
            self.lane_data = Some(out);
        }
        if opts.mode == StepMode::Interval {
            check_detector_periods(scenario, &files)?;
        }
        let tripinfo = work.path().join("tripinfo.xml");
        let statistics = work.path().join("statistics.xml");
        let log = work.path().join("sumo.log");
        let mut last = None;
        for _attempt in 0..3 {
            let port = client::free_port().map_err(sumo_err)?;
            let mut args = files.clone();
            args.extend(run_args(scenario, seed));
            args.extend(["--remote-port".to_string(), port.to_string()]);
            args.extend(tripinfo_args(&tripinfo));
            args.extend(statistic_args(&statistics));
            args.extend(QUIET_ARGS.map(String::from));
            args.extend(opts.extra_args.iter().cloned());
            let mut process = sumo.spawn(&args, &log).map_err(sumo_err)?;
            let addr = SocketAddr::from((Ipv4Addr::LOCALHOST, port));
            match Connection::connect(addr, opts.start_timeout, opts.io_timeout, || {
                process.check_alive()
            }) {
                Ok(conn) => {
                    self.process = Some(process);
                    self.tripinfo = Some(tripinfo);
                    self.statistics = Some(statistics);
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

    pub(super) fn sorted_tls(&self) -> Vec<usize> {
        let mut tls: Vec<usize> = self.tls.keys().copied().collect();
        tls.sort_unstable();
        tls
    }

    pub(super) fn conn_mut(&mut self) -> Result<&mut Connection, BackendError> {
        if let Some(m) = &self.failed {
            return Err(BackendError::Sumo(m.clone()));
        }
        self.conn.as_mut().ok_or_else(|| {
            BackendError::Sumo("the TraCI connection is closed (the simulation ended)".into())
        })
    }

    /// Records a failure, adds SUMO's own last words, and kills SUMO: a
    /// simulation that failed once cannot be trusted to continue.
    pub(super) fn fail(&mut self, e: TraciError) -> BackendError {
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

    pub(super) fn exchange(
        &mut self,
        req: &Request,
        during: &str,
    ) -> Result<Vec<Answer>, BackendError> {
        let result = self.conn_mut()?.exchange(req, during);
        self.round_trips += 1;
        result.map_err(|e| self.fail(e))
    }

    /// The step mode's first exchange, which asks SUMO for every detector
    /// and traffic light: a failure asks whether SUMO loaded them.
    pub(super) fn exchange_setup(&mut self, req: &Request) -> Result<Vec<Answer>, BackendError> {
        let context = format!("scenario {}", self.scenario_name);
        self.exchange(req, &format!("reading the detectors of {context}"))
            .map_err(|e| match e {
                BackendError::Sumo(m) => BackendError::Sumo(format!(
                    "{m} (does SUMO load the detectors and traffic lights of {context}?)"
                )),
                other => other,
            })
    }

    pub(super) fn counter_summary(&self, waiting: u64, c: &Counters) -> TripSummary {
        TripSummary {
            sim_seconds: self.time,
            vehicles_inserted: c.departed,
            vehicles_arrived: c.arrived,
            vehicles_unfinished: c.departed.saturating_sub(c.arrived),
            vehicles_waiting: waiting,
            mean_travel_time_s: 0.0,
            mean_delay_s: 0.0,
            vehicle_steps: c.vehicle_steps,
        }
    }
}
