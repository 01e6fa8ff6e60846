//! [`StepMode::Interval`](super::StepMode::Interval), the default: per
//! episode step, one `simulationStep` with the target time, so SUMO runs the
//! whole episode step on its own, then one message of plain reads: the
//! time, every detector's aggregates of the interval that just ended (SUMO's
//! own E1 aggregation, `period` = episode step) and every watched traffic
//! light's phase; plus, when an action changed durations, one message of new
//! programs before the step. Two or three round trips per episode step:
//! SUMO discards commands behind a multi-step `simulationStep` and the
//! answers to those in front of it, and it evaluates subscriptions after
//! every step, which is what per-step mode pays for.

use std::collections::HashMap;

use common::measures::DetectorInterval;
use common::model::Scenario;

use super::client::TraciError;
use super::codec::{id, Answer, Request, Value};
use super::phases::Selector;
use super::program::{find_program, program_durations, with_durations};
use super::session::Session;
use super::sim::{read_loop_step, SAME_DURATION};
use crate::backend::BackendError;

/// Interval mode's state beside the [`Session`].
#[derive(Debug)]
pub(super) struct Interval {
    detectors: Vec<IntervalDetector>,
    /// The scenario's begin: detector intervals start at begin + k·period.
    begin: f64,
    /// The detectors' `period` (the episode step): interval mode stops at
    /// every begin + k·period to read SUMO's completed intervals.
    period: f64,
    /// The boundary the detectors' state was last read at.
    interval_begin: f64,
    /// The program each watched traffic light runs, by index into
    /// `Net::tl_logics`; durations change by resending it.
    programs: HashMap<usize, Program>,
    /// The phases the watched lights show, and the greens chosen for them.
    pub(super) selector: Selector,
}

/// One detector's aggregation since the last `take_detector_intervals`.
#[derive(Debug, Clone, Default)]
struct IntervalDetector {
    id: String,
    /// Vehicles still on the loop at the last boundary, with their entry
    /// times (SUMO counts a vehicle in the interval it leaves the loop;
    /// greenwave in the interval it enters).
    on_loop: Vec<(String, f64)>,
    count: u32,
    /// Σ over counted vehicles of their speed.
    speed_sum: f64,
    /// Σ over completed intervals of occupancy × length (s).
    occupied_seconds: f64,
    /// Σ length of the completed intervals folded in (s).
    seconds: f64,
}

/// A traffic light's running program.
#[derive(Debug, Clone)]
struct Program {
    /// SUMO's program (a TraCI logic compound, as
    /// `TL_COMPLETE_DEFINITION_RYG` gives it), resent with new durations.
    logic: Value,
    /// The durations of the program SUMO runs now.
    running: Vec<f64>,
}

/// SUMO's aggregates of the interval that just ended, and the last step's
/// vehicles to move those on the loop at the boundary into the interval
/// they entered.
const DETECTOR_INTERVAL_VARS: [u8; 5] = [
    id::VAR_LAST_INTERVAL_NUMBER,
    id::VAR_LAST_INTERVAL_SPEED,
    id::VAR_LAST_INTERVAL_OCCUPANCY,
    id::LAST_STEP_VEHICLE_DATA,
    id::LAST_STEP_MEAN_SPEED,
];

/// What interval mode reads from one detector at a boundary.
#[derive(Debug, Clone, PartialEq)]
struct DetectorRead {
    /// Vehicles that left the loop in the interval (SUMO's `nVehContrib`).
    passed: u32,
    /// Their mean speed in m/s, -1 when none.
    speed: f64,
    /// Occupancy by completed passages, in percent.
    occupancy_pct: f64,
    /// The boundary step's vehicles still on the loop, with their entry times.
    still_on: Vec<(String, f64)>,
    /// The boundary step's mean speed on the loop in m/s, -1 when none.
    last_step_speed: f64,
}

/// Reads the answers to one detector's [`DETECTOR_INTERVAL_VARS`], in order.
fn read_detector(values: &[&Value]) -> Result<DetectorRead, String> {
    let [passed, speed, occupancy, vehicles, mean_speed] = values else {
        return Err(format!(
            "{} values for {} detector variables",
            values.len(),
            DETECTOR_INTERVAL_VARS.len()
        ));
    };
    let passed = passed.as_i32().ok_or("no last-interval vehicle number")?;
    let speed = speed.as_f64().ok_or("no last-interval speed")?;
    let occupancy_pct = occupancy.as_f64().ok_or("no last-interval occupancy")?;
    let last_step = read_loop_step(Some(*vehicles), Some(*mean_speed))?;
    Ok(DetectorRead {
        passed: passed.max(0) as u32,
        speed,
        occupancy_pct,
        still_on: last_step
            .vehicles
            .iter()
            .filter(|v| v.leave < 0.0)
            .map(|v| (v.id.clone(), v.entry))
            .collect(),
        last_step_speed: last_step.mean_speed,
    })
}

impl Interval {
    pub(super) fn new(scenario: &Scenario) -> Interval {
        let cfg = &scenario.config;
        Interval {
            detectors: scenario
                .detectors
                .iter()
                .map(|d| IntervalDetector {
                    id: d.id.clone(),
                    ..Default::default()
                })
                .collect(),
            begin: cfg.begin,
            period: cfg.episode_step.max(1.0),
            interval_begin: cfg.begin,
            programs: HashMap::new(),
            selector: Selector::new(scenario),
        }
    }

    /// The first reads, then every watched traffic light's program: two
    /// round trips. SUMO evaluates subscriptions after every step, even
    /// inside a simulationStep to a later time; plain reads after the step
    /// cost it once per episode step.
    pub(super) fn setup(&mut self, s: &mut Session) -> Result<(), BackendError> {
        let mut req = Request::new();
        self.push_reads(s, &mut req);
        let answers = s.exchange_setup(&req)?;
        self.absorb_reads(s, &answers, true)?;
        let tls = s.sorted_tls();
        self.fetch_programs(s, &tls)
    }

    /// Reads the program of traffic light `tl`, newly watched. Its phase
    /// comes with the reads after every step; the program read also gives
    /// the phase it runs now.
    pub(super) fn watch(&mut self, s: &mut Session, tl: usize) -> Result<(), BackendError> {
        self.fetch_programs(s, &[tl])
    }

    /// Chooses green `phase` for traffic light `tl` from the next step on.
    pub(super) fn select_green(
        &mut self,
        s: &Session,
        tl: usize,
        phase: usize,
    ) -> Result<(), BackendError> {
        let program = self.programs.get(&tl).map(|p| &p.logic);
        self.selector.select(s, tl, phase, program)
    }

    pub(super) fn advance_to(&mut self, s: &mut Session, target: f64) -> Result<(), BackendError> {
        // Stopping at every boundary on the way keeps each of SUMO's
        // intervals; the worker's episode step is one. Half a millisecond
        // absorbs the float residue of summed step lengths.
        while s.time < target - 5e-4 {
            let next = self.next_boundary(s.time).min(target);
            self.step_to(s, next)?;
        }
        Ok(())
    }

    /// The reads that follow every simulationStep, in the order
    /// [`Interval::absorb_reads`] takes them.
    fn push_reads(&self, s: &Session, req: &mut Request) {
        req.get_var(id::CMD_GET_SIM_VARIABLE, id::VAR_TIME, "");
        for d in &self.detectors {
            for var in DETECTOR_INTERVAL_VARS {
                req.get_var(id::CMD_GET_INDUCTIONLOOP_VARIABLE, var, &d.id);
            }
        }
        for t in s.sorted_tls() {
            req.get_var(id::CMD_GET_TL_VARIABLE, id::TL_CURRENT_PHASE, &s.tls[&t].id);
        }
    }

    /// Folds the answers to [`Interval::push_reads`] into the state: the
    /// time first (the detectors are read against it), then every detector,
    /// then every traffic light's phase. `initial` is the read before any
    /// step: it sets the traffic lights' phases and the vehicles on the
    /// loops but counts nothing.
    fn absorb_reads(
        &mut self,
        s: &mut Session,
        answers: &[Answer],
        initial: bool,
    ) -> Result<(), BackendError> {
        let tls = s.sorted_tls();
        let n = DETECTOR_INTERVAL_VARS.len();
        let want = 1 + n * self.detectors.len() + tls.len();
        let values: Vec<&Value> = answers
            .iter()
            .filter_map(|a| match a {
                Answer::Value(v) => Some(v),
                _ => None,
            })
            .collect();
        if values.len() != want {
            let e = TraciError::Framing {
                during: format!("reading detectors and traffic lights at t={}", s.time),
                message: format!("{} values for {want} reads", values.len()),
            };
            return Err(s.fail(e));
        }
        if let Some(t) = values[0].as_f64() {
            s.time = t;
        }
        let (detector_values, tl_values) = values[1..].split_at(n * self.detectors.len());
        for (i, read) in detector_values.chunks_exact(n).enumerate() {
            self.fold_detector(s, i, read, initial)?;
        }
        for (tl, value) in tls.into_iter().zip(tl_values) {
            read_phase(s, tl, value)?;
            self.selector.observe(tl, s.tls[&tl].phase as usize, s.time);
        }
        Ok(())
    }

    /// Folds detector `i`'s reads into its aggregation when SUMO completed
    /// an interval.
    fn fold_detector(
        &mut self,
        s: &mut Session,
        i: usize,
        values: &[&Value],
        initial: bool,
    ) -> Result<(), BackendError> {
        let read = read_detector(values).map_err(|m| {
            s.fail(TraciError::Framing {
                during: format!("reading detector {}", self.detectors[i].id),
                message: m,
            })
        })?;
        let (t0, t1) = (self.interval_begin, s.time);
        if !self.on_boundary(t1) {
            // SUMO's last interval is still the one folded in at the
            // previous boundary.
            return Ok(());
        }
        let d = &mut self.detectors[i];
        let still_on = read.still_on;
        if !initial && t1 > t0 {
            // SUMO counts a vehicle when it leaves the loop; greenwave when
            // it enters: move the vehicles on the loop at either boundary to
            // the interval they entered.
            let left_from_before = d
                .on_loop
                .iter()
                .filter(|(id, _)| !still_on.iter().any(|(v, _)| v == id))
                .count() as i64;
            let entered_still_on = still_on
                .iter()
                .filter(|(id, _)| !d.on_loop.iter().any(|(p, _)| p == id))
                .count() as i64;
            let count = (read.passed as i64 - left_from_before + entered_still_on).max(0);
            let speed = if read.passed > 0 && read.speed >= 0.0 {
                read.speed
            } else if count > 0 {
                read.last_step_speed.max(0.0)
            } else {
                0.0
            };
            // SUMO's last-interval occupancy holds completed passages only;
            // its E1 file output also counts the time of the vehicles still
            // on the loop.
            let on_now: f64 = still_on.iter().map(|(_, entry)| t1 - entry.max(t0)).sum();
            let occupied = (read.occupancy_pct / 100.0 * (t1 - t0) + on_now).clamp(0.0, t1 - t0);
            d.count += count as u32;
            d.speed_sum += speed * count as f64;
            d.occupied_seconds += occupied;
            d.seconds += t1 - t0;
        }
        d.on_loop = still_on;
        Ok(())
    }

    /// Reads the program each traffic light runs, in one round trip, and
    /// checks it is the scenario's. Durations change by resending this
    /// program, so it must be SUMO's own.
    fn fetch_programs(&mut self, s: &mut Session, tls: &[usize]) -> Result<(), BackendError> {
        if tls.is_empty() {
            return Ok(());
        }
        let mut req = Request::new();
        for tl in tls {
            let id = &s.tls[tl].id;
            req.get_var(id::CMD_GET_TL_VARIABLE, id::TL_CURRENT_PROGRAM, id);
            req.get_var(id::CMD_GET_TL_VARIABLE, id::TL_COMPLETE_DEFINITION_RYG, id);
        }
        let answers = s.exchange(&req, "reading the traffic lights' programs")?;
        if answers.len() != 2 * tls.len() {
            let e = TraciError::Framing {
                during: "reading the traffic lights' programs".into(),
                message: format!("{} answers to {} questions", answers.len(), 2 * tls.len()),
            };
            return Err(s.fail(e));
        }
        let name = &s.scenario_name;
        for (tl, pair) in tls.iter().zip(answers.chunks_exact(2)) {
            let t = s.tls.get_mut(tl).expect("tls lists watched lights");
            let (Answer::Value(Value::String(program_id)), Answer::Value(all)) =
                (&pair[0], &pair[1])
            else {
                return Err(BackendError::Sumo(format!(
                    "traffic light {}: SUMO's answer {pair:?} is not a program id and its programs",
                    t.id
                )));
            };
            let logic = find_program(all, program_id).map_err(|m| {
                BackendError::Sumo(format!("traffic light {} program {program_id}: {m}", t.id))
            })?;
            let durations = program_durations(&logic).map_err(|m| {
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
                if let Value::Compound(items) = &logic {
                    t.phase = items.get(2).and_then(Value::as_i32).unwrap_or(0);
                }
            }
            self.programs.insert(
                *tl,
                Program {
                    logic,
                    running: durations,
                },
            );
        }
        Ok(())
    }

    /// One `simulationStep` to `target`, after any changed traffic-light
    /// programs (they take effect at this boundary, as per-step mode's
    /// durations do: the running phase keeps its end, phases that start
    /// later get the new durations).
    fn step_to(&mut self, s: &mut Session, target: f64) -> Result<(), BackendError> {
        let mut programs = Request::new();
        for tl in s.sorted_tls() {
            let t = &s.tls[&tl];
            let Some(want) = t.desired.as_ref() else {
                continue;
            };
            if self.selector.selecting(tl) {
                continue;
            }
            let Some(program) = self.programs.get_mut(&tl) else {
                continue;
            };
            let changed = want
                .iter()
                .zip(&program.running)
                .any(|(a, b)| (a - b).abs() > SAME_DURATION);
            if !changed {
                continue;
            }
            let update = with_durations(&program.logic, want, t.phase)
                .map_err(|m| BackendError::Sumo(format!("traffic light {}: {m}", t.id)))?;
            programs.set_var(
                id::CMD_SET_TL_VARIABLE,
                id::TL_COMPLETE_PROGRAM_RYG,
                &t.id,
                &update,
            );
            program.running = want.clone();
            program.logic = update;
        }
        if !programs.is_empty() {
            // A round trip of their own: SUMO drops the answers to commands
            // in front of a simulationStep that runs more than one step
            // (it resets its output after every step but the last).
            let during = format!("setting traffic-light programs at t={}", s.time);
            s.exchange(&programs, &during)?;
        }
        let mut req = Request::new();
        // SUMO's clock counts milliseconds: ask for the millisecond it
        // reaches, not a float residue just below it.
        let target = (target * 1000.0).round() / 1000.0;
        // Chosen greens go in front of the step, in the same message.
        let steps = ((target - s.time) / s.step_length).round();
        self.selector.push_commands(s, &mut req, steps > 1.0)?;
        req.simulation_step(target);
        let during = format!("stepping from t={} to t={target}", s.time);
        let answers = s.exchange(&req, &during)?;
        if !matches!(answers.last(), Some(Answer::Step(_))) {
            let e = TraciError::Framing {
                during,
                message: "the answer is not a simulation step".into(),
            };
            return Err(s.fail(e));
        }
        // SUMO discards the commands behind a simulationStep that runs more
        // than one step, so the reads are a message of their own.
        let mut reads = Request::new();
        self.push_reads(s, &mut reads);
        let answers = s.exchange(&reads, &format!("reading the detectors at t={target}"))?;
        self.absorb_reads(s, &answers, false)?;
        if s.time < target - 5e-4 {
            let e = TraciError::Framing {
                during,
                message: format!("SUMO stopped at t={} before the target", s.time),
            };
            return Err(s.fail(e));
        }
        if self.on_boundary(s.time) {
            self.interval_begin = s.time;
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

    /// Every detector's aggregate over the intervals SUMO completed since
    /// the previous take, resetting it. An `advance_to` that stops between
    /// boundaries leaves the partial interval for the next take.
    pub(super) fn take_detector_intervals(&mut self) -> Vec<DetectorInterval> {
        self.detectors
            .iter_mut()
            .map(|d| {
                let occupancy = if d.seconds > 0.0 {
                    d.occupied_seconds / d.seconds
                } else {
                    0.0
                };
                let i = DetectorInterval::from_sums(d.count, d.speed_sum, occupancy);
                d.count = 0;
                d.speed_sum = 0.0;
                d.occupied_seconds = 0.0;
                d.seconds = 0.0;
                i
            })
            .collect()
    }
}

/// Sets traffic light `tl`'s phase from its read, checking the scenario
/// has that phase.
fn read_phase(s: &mut Session, tl: usize, value: &Value) -> Result<(), BackendError> {
    let Some(phase) = value.as_i32() else {
        let e = TraciError::Framing {
            during: format!("reading traffic light {}", s.tls[&tl].id),
            message: format!("expected the phase index, got {value:?}"),
        };
        return Err(s.fail(e));
    };
    let name = &s.scenario_name;
    let t = s.tls.get_mut(&tl).expect("sorted_tls lists watched lights");
    if usize::try_from(phase).map_or(true, |p| p >= t.own.len()) {
        let m = format!(
            "SUMO runs traffic light {} in phase {phase}, but scenario {name} gives it {} phases",
            t.id,
            t.own.len()
        );
        return Err(BackendError::Sumo(m));
    }
    t.phase = phase;
    Ok(())
}
