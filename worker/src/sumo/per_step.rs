//! [`StepMode::PerStep`](super::StepMode::PerStep): one round trip per
//! simulation step. Every detector, the simulation's vehicle counters and
//! every watched traffic light are subscribed; greenwave aggregates each
//! detector's last-step vehicle data itself and sets each phase's duration
//! as the phase starts. It reproduces SUMO's E1 file output exactly but
//! costs SUMO far more time serving TraCI.

use std::collections::HashMap;

use common::measures::DetectorInterval;
use common::model::Scenario;

use super::client::TraciError;
use super::codec::{id, Answer, Request, SubscriptionResult, Value};
use super::session::{Counters, Session};
use super::sim::{read_loop_step, SAME_DURATION};
use crate::backend::BackendError;

/// Per-step mode's state beside the [`Session`].
#[derive(Debug)]
pub(super) struct PerStep {
    detectors: Vec<StepDetector>,
    detector_index: HashMap<String, usize>,
    /// Remaining durations to set before the next step (traffic light index, s).
    pending: Vec<(usize, f64)>,
    /// The simulation's vehicle counters, summed over the steps.
    pub(super) counters: Counters,
}

/// One detector's aggregation since the last `take_detector_intervals`.
#[derive(Debug, Clone, Default)]
struct StepDetector {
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
}

const DETECTOR_VARS: [u8; 2] = [id::LAST_STEP_VEHICLE_DATA, id::LAST_STEP_MEAN_SPEED];

const TL_VARS: [u8; 3] = [
    id::TL_CURRENT_PHASE,
    id::TL_NEXT_SWITCH,
    id::TL_PHASE_DURATION,
];

impl PerStep {
    pub(super) fn new(scenario: &Scenario) -> PerStep {
        PerStep {
            detectors: scenario
                .detectors
                .iter()
                .map(|d| StepDetector {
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
            pending: Vec::new(),
            counters: Counters::default(),
        }
    }

    /// Subscribes the simulation's variables, every detector and every
    /// watched traffic light, in one round trip.
    pub(super) fn setup(&mut self, s: &mut Session) -> Result<(), BackendError> {
        let mut req = Request::new();
        let end = s.end + 1.0;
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
        for t in s.sorted_tls() {
            req.subscribe(
                id::CMD_SUBSCRIBE_TL_VARIABLE,
                0.0,
                end,
                &s.tls[&t].id,
                &TL_VARS,
            );
        }
        let answers = s.exchange_setup(&req)?;
        for a in answers {
            if let Answer::Subscribed(Some(sub)) = a {
                self.absorb(s, &sub, true)?;
            }
        }
        Ok(())
    }

    /// Subscribes traffic light `id`, newly watched.
    pub(super) fn watch(&mut self, s: &mut Session, id: &str) -> Result<(), BackendError> {
        let mut req = Request::new();
        req.subscribe(
            id::CMD_SUBSCRIBE_TL_VARIABLE,
            0.0,
            s.end + 1.0,
            id,
            &TL_VARS,
        );
        let answers = s.exchange(&req, &format!("subscribing traffic light {id}"))?;
        for a in answers {
            if let Answer::Subscribed(Some(sub)) = a {
                self.absorb(s, &sub, true)?;
            }
        }
        Ok(())
    }

    pub(super) fn advance_to(&mut self, s: &mut Session, target: f64) -> Result<(), BackendError> {
        // SUMO's clock counts milliseconds; half a millisecond absorbs
        // the float residue of summed step lengths.
        while s.time < target - 5e-4 {
            self.step(s)?;
        }
        Ok(())
    }

    /// One simulation step, with pending traffic-light commands in front.
    fn step(&mut self, s: &mut Session) -> Result<(), BackendError> {
        let mut req = Request::new();
        for (tl, remaining) in std::mem::take(&mut self.pending) {
            if let Some(t) = s.tls.get(&tl) {
                req.set_var(
                    id::CMD_SET_TL_VARIABLE,
                    id::TL_PHASE_DURATION,
                    &t.id,
                    &Value::Double(remaining),
                );
            }
        }
        req.simulation_step(0.0);
        let during = format!("stepping from t={}", s.time);
        let answers = s.exchange(&req, &during)?;
        let Some(Answer::Step(subs)) = answers.into_iter().last() else {
            let e = TraciError::Framing {
                during,
                message: "the last answer is not a simulation step".into(),
            };
            return Err(s.fail(e));
        };
        // The simulation's own variables first: detector times are read
        // against the new simulation time.
        let (sim_vars, others): (Vec<_>, Vec<_>) = subs
            .iter()
            .partition(|r| r.response == id::RESPONSE_SUBSCRIBE_SIM_VARIABLE);
        for sub in sim_vars.into_iter().chain(others) {
            self.absorb(s, sub, false)?;
        }
        let c = &mut self.counters;
        c.vehicle_steps += c.departed.saturating_sub(c.arrived);
        Ok(())
    }

    /// Folds one subscription result into the state. `initial` is the answer
    /// to the subscription itself (before any step): it sets the traffic
    /// lights' phases but counts nothing.
    fn absorb(
        &mut self,
        s: &mut Session,
        sub: &SubscriptionResult,
        initial: bool,
    ) -> Result<(), BackendError> {
        match sub.response {
            id::RESPONSE_SUBSCRIBE_SIM_VARIABLE => {
                if let Some(t) = sub.var(id::VAR_TIME).and_then(Value::as_f64) {
                    s.time = t;
                }
                if !initial {
                    let n = |v| sub.var(v).and_then(Value::as_i32).unwrap_or(0).max(0) as u64;
                    let c = &mut self.counters;
                    c.departed += n(id::VAR_DEPARTED_VEHICLES_NUMBER);
                    c.arrived += n(id::VAR_ARRIVED_VEHICLES_NUMBER);
                    c.loaded += n(id::VAR_LOADED_VEHICLES_NUMBER);
                }
            }
            id::RESPONSE_SUBSCRIBE_INDUCTIONLOOP_VARIABLE => {
                let Some(&i) = self.detector_index.get(&sub.object_id) else {
                    return Ok(());
                };
                let step = read_loop_step(
                    sub.var(id::LAST_STEP_VEHICLE_DATA),
                    sub.var(id::LAST_STEP_MEAN_SPEED),
                )
                .map_err(|m| {
                    s.fail(TraciError::Framing {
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
                    let (t1, t0) = (s.time, s.time - s.step_length);
                    let occupied: f64 = step
                        .vehicles
                        .iter()
                        .map(|v| {
                            let leave = if v.leave < 0.0 { t1 } else { v.leave.min(t1) };
                            (leave - v.entry.max(t0)).max(0.0)
                        })
                        .sum();
                    d.occupancy_sum += (occupied / s.step_length).clamp(0.0, 1.0);
                    d.steps += 1;
                }
                d.prev_vehicles = step.vehicles.into_iter().map(|v| v.id).collect();
            }
            id::RESPONSE_SUBSCRIBE_TL_VARIABLE => {
                let Some(&tl) = s.tl_by_id.get(&sub.object_id) else {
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
                    return Err(s.fail(e));
                };
                let time = s.time;
                let name = &s.scenario_name;
                let t = s.tls.get_mut(&tl).expect("tl_by_id indexes tls");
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

    /// Every detector's aggregate since the previous take, resetting it.
    pub(super) fn take_detector_intervals(&mut self) -> Vec<DetectorInterval> {
        self.detectors
            .iter_mut()
            .map(|d| {
                let occupancy = if d.steps > 0 {
                    d.occupancy_sum / d.steps as f64
                } else {
                    0.0
                };
                let i = DetectorInterval::from_sums(d.count, d.speed_sum, occupancy);
                d.count = 0;
                d.speed_sum = 0.0;
                d.occupancy_sum = 0.0;
                d.steps = 0;
                i
            })
            .collect()
    }
}
