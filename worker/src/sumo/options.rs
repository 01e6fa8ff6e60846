//! How a [`SumoSim`](super::SumoSim) finds, runs and drives SUMO.

use std::net::SocketAddr;
use std::path::PathBuf;
use std::time::Duration;

/// How a [`SumoSim`](super::SumoSim) finds and runs SUMO.
#[derive(Debug, Clone)]
pub struct SumoOptions {
    /// The `sumo` binary; `None` looks in `$SUMO_BINARY`, `<repo>/.venv/bin/sumo`
    /// and `PATH` (see [`find_sumo`](super::find_sumo)).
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
    /// Also have SUMO write its `laneData` over the whole run (junction-
    /// internal lanes included), read back at the end for
    /// [`Simulation::traffic`](crate::backend::Simulation::traffic).
    pub lane_data: bool,
}

/// How [`SumoSim`](super::SumoSim) drives SUMO between episode-step
/// boundaries.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum StepMode {
    /// One `simulationStep` to the target time per `advance_to`; detector
    /// intervals from SUMO's own E1 aggregation (`period` = episode step);
    /// phase durations through a new program at the boundary. What training
    /// and `simulate` use: a few round trips per episode step instead of one
    /// per simulation step. Its detector intervals differ slightly from
    /// [`StepMode::PerStep`]'s (SUMO counts a vehicle when it leaves the
    /// loop, and misses one that leaves it by a lane change), and its trips
    /// agree closely, not exactly, under the same actions; README.md
    /// ("SUMO over TraCI") gives the differences.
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
            lane_data: false,
        }
    }
}

impl SumoOptions {
    /// The options for `scenario`: SUMO's `--time-to-teleport` as its
    /// `time_to_teleport` (scenario.toml or the `.sumocfg`) says, else
    /// SUMO's own default, so that every SUMO run of a scenario (simulate,
    /// compare, training) treats a stuck vehicle the same way.
    ///
    /// The `.sumocfg`'s own options that change how SUMO simulates
    /// ([`ScenarioConfig::sumo_options`](common::model::ScenarioConfig::sumo_options))
    /// come first, so that SUMO runs the folder as `sumo -c` would.
    pub fn for_scenario(scenario: &common::model::Scenario) -> SumoOptions {
        let mut options = SumoOptions::default();
        for (name, value) in &scenario.config.sumo_options {
            options.extra_args.push(format!("--{name}"));
            options.extra_args.push(value.clone());
        }
        if let Some(t) = scenario.config.time_to_teleport {
            let t = if t.fract() == 0.0 {
                format!("{t:.0}")
            } else {
                t.to_string()
            };
            options.extra_args.extend(["--time-to-teleport".into(), t]);
        }
        options
    }
}
