//! `SumoSim`: Eclipse SUMO behind the [`Simulation`] trait, in one of two
//! [`StepMode`]s. The [`Session`] (its own file) is what both modes share;
//! each mode's own stepping and folding of SUMO's answers lives in its file
//! ([`super::interval`], [`super::per_step`]).

use std::time::Duration;

use common::measures::{DetectorInterval, LaneAreaStep, TripSummary};
use common::model::Scenario;
use common::sumo::meandata::{read_meandata, MeanData};
use common::sumo::tripinfo::{read_tripinfo, TripInfos};

use super::client::Connection;
use super::codec::{id, Answer, Request, Value};
use super::interval::Interval;
use super::options::{StepMode, SumoOptions};
use super::per_step::PerStep;
use super::process::{read_teleports, SumoProcess};
use super::session::{sumo_err, Counters, Session, TlState};
use crate::backend::{BackendError, Simulation};

/// Duration differences below SUMO's 1 ms clock resolution are no change;
/// the phase adjustment's arithmetic leaves such residues.
pub(super) const SAME_DURATION: f64 = 1e-4;

/// Eclipse SUMO driven over TraCI.
pub struct SumoSim {
    session: Session,
    mode: Mode,
}

/// The step mode with its own state: detectors, and whatever else it needs
/// to fold SUMO's answers.
#[derive(Debug)]
enum Mode {
    PerStep(PerStep),
    Interval(Interval),
}

impl std::fmt::Debug for SumoSim {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SumoSim")
            .field("scenario", &self.session.scenario_name)
            .field("time", &self.session.time)
            .field("pid", &self.pid())
            .finish_non_exhaustive()
    }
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
        let mut session = Session::new(scenario, &opts);
        let conn = match opts.remote {
            Some(addr) => Connection::connect(addr, opts.start_timeout, opts.io_timeout, || Ok(()))
                .map_err(sumo_err)?,
            None => session.start(scenario, seed, &opts)?,
        };
        session.conn = Some(conn);
        let mode = match opts.mode {
            StepMode::PerStep => Mode::PerStep(PerStep::new(scenario)),
            StepMode::Interval => Mode::Interval(Interval::new(scenario)),
        };
        let mut sim = SumoSim { session, mode };
        sim.setup(scenario)?;
        Ok(sim)
    }

    /// Handshake, then the step mode's first reads.
    fn setup(&mut self, scenario: &Scenario) -> Result<(), BackendError> {
        let s = &mut self.session;
        let context = format!("scenario {}", s.scenario_name);
        let result = s.conn_mut()?.handshake();
        s.round_trips += 1;
        let (_api, _name) = result.map_err(|e| s.fail(e))?;

        for &tl in &scenario.controlled_tls {
            let logic = scenario.net.tl_logics.get(tl).ok_or_else(|| {
                BackendError::Invalid(format!(
                    "{context}: controlled traffic light index {tl} is not in the network's {} tlLogics",
                    scenario.net.tl_logics.len()
                ))
            })?;
            let own = logic.phases.iter().map(|p| p.duration).collect();
            s.tls.insert(tl, TlState::new(logic.id.clone(), own));
            s.tl_by_id.insert(logic.id.clone(), tl);
        }
        match &mut self.mode {
            Mode::PerStep(m) => m.setup(s),
            Mode::Interval(m) => m.setup(s),
        }
    }

    /// Round trips so far (a test and benchmark figure).
    pub fn round_trips(&self) -> u64 {
        self.session.round_trips
    }

    /// SUMO's process id, while it runs (tests kill it to check recovery).
    pub fn pid(&self) -> Option<u32> {
        self.session.process.as_ref().and_then(SumoProcess::id)
    }

    /// Watches traffic light `tl` (index into `Net::tl_logics`) so that
    /// [`Simulation::set_phase_durations`] works for it though the scenario
    /// does not control it.
    pub fn watch_tl(&mut self, scenario: &Scenario, tl: usize) -> Result<(), BackendError> {
        let s = &mut self.session;
        if s.tls.contains_key(&tl) {
            return Ok(());
        }
        let logic = scenario.net.tl_logics.get(tl).ok_or_else(|| {
            BackendError::Invalid(format!(
                "traffic light index {tl} is not in the network's {} tlLogics",
                scenario.net.tl_logics.len()
            ))
        })?;
        let own = logic.phases.iter().map(|p| p.duration).collect();
        s.tls.insert(tl, TlState::new(logic.id.clone(), own));
        s.tl_by_id.insert(logic.id.clone(), tl);
        match &mut self.mode {
            Mode::PerStep(m) => m.watch(s, &logic.id),
            Mode::Interval(m) => {
                m.selector.watch(&scenario.net, tl);
                m.watch(s, tl)
            }
        }
    }

    /// At the scenario's end: asks for the vehicles still waiting, closes
    /// SUMO so it completes the tripinfo file, and reads the trip measures.
    fn finish(&mut self) -> Result<(), BackendError> {
        let counters = self.counters();
        let s = &mut self.session;
        let mut req = Request::new();
        req.get_var(id::CMD_GET_SIM_VARIABLE, id::VAR_PENDING_VEHICLES, "");
        req.close();
        let answers = s.exchange(&req, "closing SUMO at the scenario's end")?;
        let waiting = match answers.first() {
            Some(Answer::Value(Value::StringList(l))) => l.len() as u64,
            _ => 0,
        };
        s.conn = None;
        if let Some(p) = s.process.as_mut() {
            p.wait_or_kill(Duration::from_secs(10));
        }
        let mut summary = s.counter_summary(waiting, &counters);
        if let Some(path) = &s.tripinfo {
            let trips = read_tripinfo(path).map_err(BackendError::Sumo)?;
            fill_final(&trips, &mut summary);
            if let Mode::Interval(_) = self.mode {
                summary.vehicle_steps = (trips.driven_seconds / s.step_length).round() as u64;
            }
        }
        if let Some(path) = &s.statistics {
            s.teleports = Some(read_teleports(path).map_err(BackendError::Sumo)?);
        }
        if let Some(path) = &s.lane_data {
            s.traffic = Some(read_meandata(path).map_err(|e| BackendError::Sumo(e.to_string()))?);
        }
        s.final_summary = Some(summary);
        Ok(())
    }

    /// Per-step mode's counters; interval mode has none (SUMO's tripinfo
    /// gives its trips).
    fn counters(&self) -> Counters {
        match &self.mode {
            Mode::PerStep(m) => m.counters,
            Mode::Interval(_) => Counters::default(),
        }
    }
}

/// The means of a summary from a tripinfo file, complete or not.
fn fill_means(trips: &TripInfos, s: &mut TripSummary) {
    s.mean_travel_time_s = trips.mean_travel_time();
    s.mean_delay_s = trips.mean_delay();
}

/// Completes a summary at the scenario's end: the file then holds every
/// vehicle, unfinished and undeparted ones included.
fn fill_final(trips: &TripInfos, s: &mut TripSummary) {
    fill_means(trips, s);
    s.vehicles_arrived = trips.arrived;
    s.vehicles_unfinished = trips.unfinished;
    s.vehicles_inserted = trips.departed;
    s.vehicles_waiting = s.vehicles_waiting.max(trips.undeparted);
}

impl Simulation for SumoSim {
    fn time(&self) -> f64 {
        self.session.time
    }

    fn step_length(&self) -> f64 {
        self.session.step_length
    }

    fn advance_to(&mut self, until: f64) -> Result<(), BackendError> {
        if !until.is_finite() {
            return Err(BackendError::Invalid(format!(
                "advance_to({until}): expected a finite time"
            )));
        }
        let s = &mut self.session;
        let target = until.min(s.end);
        match &mut self.mode {
            Mode::PerStep(m) => m.advance_to(s, target)?,
            Mode::Interval(m) => m.advance_to(s, target)?,
        }
        if self.finished() && self.session.final_summary.is_none() && self.session.conn.is_some() {
            self.finish()?;
        }
        Ok(())
    }

    fn finished(&self) -> bool {
        self.session.time >= self.session.end - 5e-4
    }

    fn take_detector_intervals(&mut self) -> Result<Vec<DetectorInterval>, BackendError> {
        if let Some(m) = &self.session.failed {
            return Err(BackendError::Sumo(m.clone()));
        }
        Ok(match &mut self.mode {
            Mode::PerStep(m) => m.take_detector_intervals(),
            Mode::Interval(m) => m.take_detector_intervals(),
        })
    }

    fn set_phase_durations(&mut self, tl: usize, durations: &[f64]) -> Result<(), BackendError> {
        if let Some(bad) = durations.iter().find(|d| !(d.is_finite() && **d > 0.0)) {
            return Err(BackendError::Invalid(format!(
                "traffic light {tl}: phase duration {bad} is not a positive number of seconds"
            )));
        }
        let Some(t) = self.session.tls.get_mut(&tl) else {
            return Err(BackendError::Invalid(format!(
                "traffic light index {tl} is not watched in scenario {}; SumoSim watches the scenario's controlled traffic lights (use SumoSim::watch_tl for others)",
                self.session.scenario_name
            )));
        };
        if durations.len() != t.own.len() {
            return Err(BackendError::Invalid(format!(
                "traffic light {}: {} durations given, its program has {} phases",
                t.id,
                durations.len(),
                t.own.len()
            )));
        }
        if let Mode::Interval(m) = &self.mode {
            if m.selector.selecting(tl) {
                return Err(BackendError::Invalid(format!(
                    "traffic light {}: phase durations cannot be set once a green was selected",
                    t.id
                )));
            }
        }
        t.desired = Some(durations.to_vec());
        Ok(())
    }

    fn select_green(&mut self, tl: usize, phase: usize) -> Result<(), BackendError> {
        match &mut self.mode {
            Mode::Interval(m) => m.select_green(&self.session, tl, phase),
            Mode::PerStep(_) => Err(BackendError::Invalid(format!(
                "traffic light {tl}: SUMO's per-step mode does not support phase selection (use interval mode)"
            ))),
        }
    }

    fn current_phase(&self, tl: usize) -> Result<(usize, f64), BackendError> {
        let s = &self.session;
        let unknown = || {
            BackendError::Invalid(format!(
                "traffic light index {tl} is not watched in scenario {}",
                s.scenario_name
            ))
        };
        match &self.mode {
            Mode::Interval(m) => m.selector.current(tl, s.time).ok_or_else(unknown),
            Mode::PerStep(_) => Err(BackendError::Invalid(format!(
                "traffic light {tl}: SUMO's per-step mode does not report phase times (use interval mode)"
            ))),
        }
    }

    fn lane_area_steps(&mut self) -> Result<Vec<LaneAreaStep>, BackendError> {
        let ids = std::mem::take(&mut self.session.lane_areas);
        let result = super::phases::read_lane_areas(&mut self.session, &ids);
        self.session.lane_areas = ids;
        result
    }

    fn teleports(&self) -> Option<u64> {
        self.session.teleports
    }

    fn traffic(&mut self, _net: &common::model::Net) -> Result<Option<MeanData>, BackendError> {
        Ok(self.session.traffic.clone())
    }

    fn summary(&mut self) -> Result<TripSummary, BackendError> {
        if let Some(s) = &self.session.final_summary {
            return Ok(s.clone());
        }
        let interval = matches!(self.mode, Mode::Interval(_));
        let mut req = Request::new();
        req.get_var(id::CMD_GET_SIM_VARIABLE, id::VAR_PENDING_VEHICLES, "");
        if interval {
            // Interval mode has no per-step counters to sum.
            req.get_var(id::CMD_GET_VEHICLE_VARIABLE, id::ID_COUNT, "");
        }
        let counters = self.counters();
        let s = &mut self.session;
        let answers = s.exchange(&req, "asking for the vehicles waiting to depart")?;
        let waiting = match answers.first() {
            Some(Answer::Value(Value::StringList(l))) => l.len() as u64,
            _ => 0,
        };
        let running = match answers.get(1) {
            Some(Answer::Value(Value::Int(n))) if interval => Some((*n).max(0) as u64),
            _ => None,
        };
        let mut summary = s.counter_summary(waiting, &counters);
        if let Some(path) = &s.tripinfo {
            // Only the vehicles that arrived so far are in the file (as far
            // as SUMO has flushed it).
            if let Ok(trips) = read_tripinfo(path) {
                fill_means(&trips, &mut summary);
                if let Some(running) = running {
                    summary.vehicles_arrived = trips.arrived;
                    summary.vehicles_unfinished = running;
                    summary.vehicles_inserted = trips.arrived + running;
                }
            }
        }
        Ok(summary)
    }
}

impl Drop for SumoSim {
    fn drop(&mut self) {
        let s = &mut self.session;
        if let Some(conn) = s.conn.as_mut() {
            // A polite close lets SUMO finish its files; the process is
            // killed below regardless.
            let mut req = Request::new();
            req.close();
            let _ = conn.exchange(&req, "closing SUMO");
        }
        if let Some(p) = s.process.as_mut() {
            p.wait_or_kill(Duration::from_millis(200));
        }
    }
}

/// One vehicle in a detector's last-step data.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct LoopVehicle {
    pub(super) id: String,
    pub(super) length: f64,
    pub(super) entry: f64,
    /// -1 while the vehicle is still on the loop.
    pub(super) leave: f64,
}

/// A detector's last simulation step.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct LoopStep {
    pub(super) vehicles: Vec<LoopVehicle>,
    /// Mean speed of the vehicles on the loop in m/s, -1 when none.
    pub(super) mean_speed: f64,
}

/// Reads a detector's `LAST_STEP_VEHICLE_DATA` (compound: int n, then per
/// vehicle id, length, entry time, leave time, type) and
/// `LAST_STEP_MEAN_SPEED`.
pub(super) fn read_loop_step(
    vehicle_data: Option<&Value>,
    mean_speed: Option<&Value>,
) -> Result<LoopStep, String> {
    let mean_speed = mean_speed.and_then(Value::as_f64).ok_or("no mean speed")?;
    let Some(Value::Compound(items)) = vehicle_data else {
        return Err(format!("vehicle data is not a compound: {vehicle_data:?}"));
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
    Ok(LoopStep {
        vehicles,
        mean_speed,
    })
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
        let vehicles = data(&[("a", 1.0, -1.0)]);
        let speed = Value::Double(12.5);
        let s = read_loop_step(Some(&vehicles), Some(&speed)).unwrap();
        assert_eq!(s.vehicles.len(), 1);
        assert_eq!(s.vehicles[0].id, "a");
        assert_eq!(s.mean_speed, 12.5);

        let bad = Value::Compound(vec![Value::Int(2)]);
        assert!(read_loop_step(Some(&bad), Some(&speed)).is_err());
        assert!(read_loop_step(Some(&vehicles), None).is_err());
    }
}
