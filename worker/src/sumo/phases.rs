//! Phase selection (the `phases` control mode) and lane-area detector
//! readings for the SUMO backend.
//!
//! [`Selector`] keeps, for every watched traffic light, which program phase
//! it shows and since when. Once a light is given a green, greenwave sends
//! SUMO a copy of the light's own program whose greens last
//! [`HOLD`] seconds (so they never end by themselves) and whose last
//! inter-phase after the green being left leads (`next`) to the chosen
//! green; a switch then starts the first of those inter-phases with
//! `setPhase`. The commands go in front of the next `simulationStep`, in the
//! same message: phase selection costs no round trip of its own.

use std::collections::HashMap;

use common::measures::LaneAreaStep;
use common::model::{Net, Scenario};
use common::phases::program::ProgramPhases;

use super::client::TraciError;
use super::codec::{id, Answer, Request, Value};
use super::session::Session;
use crate::backend::BackendError;

/// The program id of the static copy that replaces a light's own program
/// when that one is not static.
const HELD_PROGRAM_ID: &str = "greenwave-held";

/// Duration in s that held greens get: longer than any simulation.
pub(super) const HOLD: f64 = 1e7;

/// The lanearea getters one [`LaneAreaStep`] is read from, in the order
/// [`read_lane_area`] takes their answers.
const LANE_AREA_VARS: [u8; 6] = [
    id::LAST_STEP_VEHICLE_NUMBER,
    id::LAST_STEP_VEHICLE_HALTING_NUMBER,
    id::LAST_STEP_OCCUPANCY,
    id::LAST_STEP_MEAN_SPEED,
    id::JAM_LENGTH_VEHICLE,
    id::JAM_LENGTH_METERS,
];

/// Every lane-area detector's last-step values, in one message.
pub(super) fn read_lane_areas(
    s: &mut Session,
    ids: &[String],
) -> Result<Vec<LaneAreaStep>, BackendError> {
    if ids.is_empty() {
        return Ok(Vec::new());
    }
    let mut req = Request::new();
    for d in ids {
        for var in LANE_AREA_VARS {
            req.get_var(id::CMD_GET_LANEAREA_VARIABLE, var, d);
        }
    }
    let during = format!("reading the lane-area detectors at t={}", s.time);
    let answers = s.exchange(&req, &during)?;
    let values: Vec<&Value> = answers
        .iter()
        .filter_map(|a| match a {
            Answer::Value(v) => Some(v),
            _ => None,
        })
        .collect();
    if values.len() != LANE_AREA_VARS.len() * ids.len() {
        let message = format!(
            "{} values for {} reads",
            values.len(),
            LANE_AREA_VARS.len() * ids.len()
        );
        return Err(s.fail(TraciError::Framing { during, message }));
    }
    values
        .chunks_exact(LANE_AREA_VARS.len())
        .zip(ids)
        .map(|(v, d)| {
            read_lane_area(v)
                .map_err(|m| BackendError::Sumo(format!("lane-area detector {d}: {m}")))
        })
        .collect()
}

/// One detector's answers to [`LANE_AREA_VARS`].
fn read_lane_area(v: &[&Value]) -> Result<LaneAreaStep, String> {
    let [number, halting, occupancy, speed, jam_vehicles, jam_m] = v else {
        return Err(format!(
            "{} values for {} variables",
            v.len(),
            LANE_AREA_VARS.len()
        ));
    };
    let int = |x: &Value, what: &str| {
        x.as_i32()
            .map(|n| n.max(0) as u32)
            .ok_or_else(|| format!("{what} {x:?} is not an integer"))
    };
    let num = |x: &Value, what: &str| {
        x.as_f64()
            .ok_or_else(|| format!("{what} {x:?} is not a number"))
    };
    let mean_speed = num(speed, "mean speed")?;
    Ok(LaneAreaStep {
        vehicle_number: int(number, "vehicle number")?,
        halting_number: int(halting, "halting number")?,
        occupancy_pct: num(occupancy, "occupancy")?,
        mean_speed: (mean_speed >= 0.0).then_some(mean_speed),
        jam_length_vehicles: int(jam_vehicles, "jam length in vehicles")?,
        jam_length_m: num(jam_m, "jam length in metres")?,
    })
}

/// The phases shown by every watched traffic light, and the greens chosen.
#[derive(Debug, Default)]
pub(super) struct Selector {
    begin: f64,
    step: f64,
    lights: HashMap<usize, Light>,
}

#[derive(Debug)]
struct Light {
    /// Program indices of the green phases.
    greens: Vec<usize>,
    /// For each program phase that follows a green before the next green,
    /// that green's program index.
    owner: Vec<Option<usize>>,
    /// For each green (by program index), the phases after it up to the
    /// next green.
    after: HashMap<usize, Vec<usize>>,
    durations: Vec<f64>,
    /// The program phase shown and its scheduled start, s (the previous
    /// phase's scheduled end: SUMO adds durations to event times exactly;
    /// what its elapsed time counts from, as the engine's); `None` before
    /// the first read.
    shown: Option<(usize, f64)>,
    /// The green (program index) last asked for, until it is sent.
    want: Option<usize>,
    /// Once phase selection started: SUMO's own program and the route sent.
    held: Option<Held>,
}

#[derive(Debug)]
struct Held {
    original: Value,
    /// (last inter-phase, green) its `next` leads to, in the program sent.
    route: Option<(usize, usize)>,
    /// Whether SUMO runs the held program yet.
    sent: bool,
}

impl Light {
    fn new(net: &Net, tl: usize) -> Light {
        let pp = ProgramPhases::new(net, tl);
        let greens: Vec<usize> = pp.greens.iter().map(|g| g.phase).collect();
        let n = net.tl_logics[tl].phases.len();
        let mut owner = vec![None; n];
        let mut after = HashMap::new();
        for &g in &greens {
            let list: Vec<usize> = (1..n)
                .map(|k| (g + k) % n)
                .take_while(|q| !greens.contains(q))
                .collect();
            for &q in &list {
                owner[q] = Some(g);
            }
            after.insert(g, list);
        }
        Light {
            greens,
            owner,
            after,
            durations: net.tl_logics[tl]
                .phases
                .iter()
                .map(|p| p.duration)
                .collect(),
            shown: None,
            want: None,
            held: None,
        }
    }

    fn n(&self) -> usize {
        self.durations.len()
    }

    fn duration(&self, p: usize) -> f64 {
        if self.held.is_some() && self.greens.contains(&p) {
            f64::INFINITY
        } else {
            self.durations[p]
        }
    }

    /// The phase SUMO shows after `p` ends.
    fn next(&self, p: usize) -> usize {
        if let (Some(h), Some(g)) = (&self.held, self.owner[p]) {
            let list = &self.after[&g];
            if list.last() == Some(&p) {
                if let Some((last, to)) = h.route {
                    if last == p {
                        return to;
                    }
                }
            }
        }
        (p + 1) % self.n()
    }
}

impl Selector {
    pub(super) fn new(scenario: &Scenario) -> Selector {
        let mut s = Selector {
            begin: scenario.config.begin,
            step: scenario.config.step_length,
            lights: HashMap::new(),
        };
        for &tl in &scenario.controlled_tls {
            if tl < scenario.net.tl_logics.len() {
                s.watch(&scenario.net, tl);
            }
        }
        s
    }

    pub(super) fn watch(&mut self, net: &Net, tl: usize) {
        self.lights.entry(tl).or_insert_with(|| Light::new(net, tl));
    }

    /// Whether traffic light `tl` is under phase selection.
    pub(super) fn selecting(&self, tl: usize) -> bool {
        self.lights
            .get(&tl)
            .is_some_and(|l| l.held.is_some() || l.want.is_some())
    }

    /// Asks for green `phase` (program index) at `tl`; sent with the next step.
    pub(super) fn select(
        &mut self,
        s: &Session,
        tl: usize,
        phase: usize,
        program: Option<&Value>,
    ) -> Result<(), BackendError> {
        let (Some(light), Some(t)) = (self.lights.get_mut(&tl), s.tls.get(&tl)) else {
            return Err(BackendError::Invalid(format!(
                "traffic light index {tl} is not watched in scenario {}",
                s.scenario_name
            )));
        };
        if !light.greens.contains(&phase) {
            return Err(BackendError::Invalid(format!(
                "traffic light {}: phase {phase} is not a green phase of its program (greens: {:?})",
                t.id, light.greens
            )));
        }
        if light.held.is_none() {
            let Some(original) = program else {
                return Err(BackendError::Sumo(format!(
                    "traffic light {}: its program was not read",
                    t.id
                )));
            };
            light.held = Some(Held {
                original: original.clone(),
                route: None,
                sent: false,
            });
        }
        light.want = Some(phase);
        Ok(())
    }

    /// The phase traffic light `tl` shows and for how long, at `now`.
    pub(super) fn current(&self, tl: usize, now: f64) -> Option<(usize, f64)> {
        let (p, since) = self.lights.get(&tl)?.shown?;
        Some((p, (now - since).max(0.0)))
    }

    /// Brings light `tl`'s record to `now`, where SUMO shows `read`.
    pub(super) fn observe(&mut self, tl: usize, read: usize, now: f64) {
        let (begin, step) = (self.begin, self.step);
        // The step SUMO runs a change scheduled for `t` at: the first whose
        // interval holds it (`MSEventControl::execute` runs, at a step's
        // start, every event before the step's end).
        let exec = |t: f64| {
            if !t.is_finite() || step <= 0.0 {
                return t;
            }
            begin + ((t - begin) / step + 1e-6).floor() * step
        };
        let Some(light) = self.lights.get_mut(&tl) else {
            return;
        };
        if read >= light.n() {
            return;
        }
        let Some((mut p, mut sched)) = light.shown else {
            light.shown = Some((read, now));
            return;
        };
        // A change run at the step starting at `at` shows in what is read
        // at that step's end.
        for _ in 0..4 * light.n() {
            let end = sched + light.duration(p);
            let at = exec(end);
            if at + step > now + 1e-6 {
                break;
            }
            p = light.next(p);
            sched = end;
        }
        if p != read {
            // The record is off: SUMO's phase wins, shown since the last step.
            p = read;
            sched = now - step;
        }
        light.shown = Some((p, sched));
    }

    /// Puts the commands for every light with a new green in front of the
    /// coming step; `unanswered` when the step runs more than one
    /// simulation step (SUMO then discards their statuses).
    pub(super) fn push_commands(
        &mut self,
        s: &Session,
        req: &mut Request,
        unanswered: bool,
    ) -> Result<(), BackendError> {
        let mut tls: Vec<usize> = self
            .lights
            .iter()
            .filter(|(_, l)| l.want.is_some())
            .map(|(tl, _)| *tl)
            .collect();
        tls.sort_unstable();
        let now = s.time;
        for tl in tls {
            let id = &s.tls[&tl].id;
            let light = self.lights.get_mut(&tl).expect("listed above");
            let want = light.want.take().expect("filtered on want");
            let Some((p, _)) = light.shown else {
                continue;
            };
            let mut set = |var: u8, value: Value| {
                if unanswered {
                    req.set_var_unanswered(id::CMD_SET_TL_VARIABLE, var, id, &value);
                } else {
                    req.set_var(id::CMD_SET_TL_VARIABLE, var, id, &value);
                }
            };
            let first = light.held.as_ref().is_some_and(|h| !h.sent);
            // (route, phase to start now)
            let (route, start) = if light.greens.contains(&p) {
                if p == want {
                    (None, None)
                } else {
                    let list = &light.after[&p];
                    match list.last() {
                        Some(&last) => (Some((last, want)), Some(list[0])),
                        None => (None, Some(want)),
                    }
                }
            } else {
                match light.owner[p] {
                    Some(g) => (light.after[&g].last().map(|&l| (l, want)), None),
                    None => (None, None),
                }
            };
            let held = light.held.as_mut().expect("select sets held");
            if first || route != held.route {
                let chain = route
                    .and_then(|(last, _)| light.owner[last])
                    .map_or(&[][..], |g| light.after[&g].as_slice());
                let program =
                    held_program(&held.original, &light.greens, route, chain, p as i32)
                        .map_err(|m| BackendError::Sumo(format!("traffic light {id}: {m}")))?;
                set(id::TL_COMPLETE_PROGRAM_RYG, program);
                held.route = route;
                held.sent = true;
            }
            match start {
                Some(q) => {
                    set(id::TL_PHASE_INDEX, Value::Int(q as i32));
                    light.shown = Some((q, now));
                }
                None if first && light.greens.contains(&p) => {
                    // The green shown keeps its scheduled end otherwise.
                    set(id::TL_PHASE_DURATION, Value::Double(HOLD));
                }
                None => {}
            }
        }
        Ok(())
    }
}

/// SUMO's program `original` with every green lasting [`HOLD`] s, the
/// `next` of inter-phase `route.0` set to `route.1`, the inter-phases of
/// that switch (`chain`, in the order they play) showing the states that
/// yellow every link the target green stops
/// (`common::phases::program::yellowed`), and `current` as the phase shown.
fn held_program(
    original: &Value,
    greens: &[usize],
    route: Option<(usize, usize)>,
    chain: &[usize],
    current: i32,
) -> Result<Value, String> {
    let Value::Compound(items) = original else {
        return Err(format!("the program {original:?} is not a compound"));
    };
    let mut items = items.clone();
    if items.len() != 5 {
        return Err(format!("the program has {} items, expected 5", items.len()));
    }
    // An actuated or delay-based original would run the held greens on
    // its own detectors, and SUMO keeps a program's type when its phases
    // are replaced: the copy is a static program of its own.
    if matches!(items[1], Value::Int(t) if t != 0) {
        items[0] = Value::String(HELD_PROGRAM_ID.into());
        items[1] = Value::Int(0);
    }
    items[2] = Value::Int(current.max(0));
    let Value::Compound(phases) = &mut items[3] else {
        return Err("the program's phases are not a compound".into());
    };
    for (i, p) in phases.iter_mut().enumerate() {
        let Value::Compound(f) = p else {
            return Err(format!("phase {i} is not a compound"));
        };
        if f.len() != 6 {
            return Err(format!("phase {i} has {} items, expected 6", f.len()));
        }
        if greens.contains(&i) {
            f[0] = Value::Double(HOLD);
            f[2] = Value::Double(HOLD);
            f[3] = Value::Double(HOLD);
        }
        if let Some((last, to)) = route {
            if last == i {
                f[4] = Value::Compound(vec![Value::Int(to as i32)]);
            }
        }
    }
    if let (Some((_, to)), false) = (route, chain.is_empty()) {
        let state = |k: usize| -> Result<String, String> {
            match phases.get(k) {
                Some(Value::Compound(f)) => f[1]
                    .as_str()
                    .map(str::to_string)
                    .ok_or_else(|| format!("phase {k}'s state {:?} is not a string", f[1])),
                _ => Err(format!("phase {k} is not in the program")),
            }
        };
        let own: Vec<String> = chain.iter().map(|&k| state(k)).collect::<Result<_, _>>()?;
        let target = state(to)?;
        // The green the chain follows: the phase before its first.
        let before = state((chain[0] + phases.len() - 1) % phases.len())?;
        let own: Vec<&[u8]> = own.iter().map(|s| s.as_bytes()).collect();
        let states = common::phases::program::yellowed(before.as_bytes(), &own, target.as_bytes());
        for (&k, st) in chain.iter().zip(states) {
            if let Some(Value::Compound(f)) = phases.get_mut(k) {
                f[1] = Value::String(String::from_utf8(st).expect("signal states are ASCII"));
            }
        }
    }
    Ok(Value::Compound(items))
}
