//! The `phases` episode: acyclic phase selection. The agent simulation
//! (greens chosen by a [`PhaseController`]) and the baseline simulation
//! (the scenario's own program) of the same scenario and seed advance in
//! lockstep one decision interval at a time. At every decision each
//! controlled junction may pick its next green among its program's green
//! phases; the min/max-green guards ([`PhaseTiming::guard`]) have the last
//! word, and the backend plays the program's own inter-phases on a change.
//! Those yellow what the program's *next* green stops; a switch that skips
//! a green also stops other links ([`ProgramPhases::abrupt_links`]), which
//! the backends yellow in the same inter-phases
//! ([`ProgramPhases::switch_states`]). Such switches stay allowed, as every
//! switch is in RESCO's and sumo-rl's action spaces: offering only the
//! yellow-complete ones (through the skipped greens, for min green each)
//! made max-pressure 25–50 % worse than the own program on cologne1 and
//! cologne8, with no vehicle crossing on red either way.
//!
//! What a junction observes comes from lane-area detectors only (what a
//! real junction's cameras or loops could measure) and its own signal: per
//! lane its greens use, the halting and total vehicles, the occupancy and
//! the mean speed; the green shown and for how long (see [`PhaseStep`]).
//! Its reward is how many fewer vehicles halt on its incoming detectors
//! than in the baseline at the same moment, so a controller that never
//! selects (the baseline's own program) earns exactly 0.
//!
//! Pure computation: no I/O, no clock. The caller owns sockets and time.

use std::collections::HashMap;

use common::measures::{LaneAreaStep, TripSummary};
use common::model::{LaneAreaDetector, LaneSide, Scenario};
use common::phases::features::{green_rows, max_greens, padded, JunctionState};
use common::phases::pressure::{JunctionReadings, LaneReading};
use common::phases::program::{PhaseTiming, ProgramPhases};
use common::phases::starvation::{pick_allowed, RedClock};

use crate::backend::{BackendError, Simulation};

/// One controlled junction as a [`PhaseController`] sees it at a decision.
#[derive(Debug, Clone, Copy)]
pub struct JunctionView<'a> {
    /// The traffic light's id, for messages.
    pub id: &'a str,
    pub program: &'a ProgramPhases,
    /// The green shown (index into `program.greens`) or, while inter-phases
    /// play, the green they lead to.
    pub green: usize,
    /// Seconds `green` has been shown (0 while inter-phases play).
    pub elapsed: f64,
    /// Whether inter-phases are playing toward `green`.
    pub switching: bool,
    /// The junction's lane-area detectors' last step.
    pub readings: &'a JunctionReadings,
    /// Which greens the min/max-green guards let a decision pick now
    /// ([`PhaseTiming::allowed`]).
    pub allowed: &'a [bool],
    /// The junction's observation vector ([`observation`]).
    pub observation: &'a [f32],
    /// The junction's green rows for a learner
    /// (`common::phases::features::green_rows`, padded to the scenario's most
    /// greens).
    pub features: &'a [f32],
}

/// Picks greens for the agent simulation.
pub trait PhaseController {
    /// Called once before an episode's first decision.
    fn begin_episode(&mut self, seed: u64);
    /// Per junction (in `junctions` order): the green (index into its
    /// program's greens) to show next, or `None` to leave the junction as
    /// it is. A junction never given a green runs its own program; once
    /// given one, "keep" holds its green until max green ends it.
    fn decide(&mut self, junctions: &[JunctionView<'_>]) -> Vec<Option<usize>>;
}

/// One decision interval's transition.
#[derive(Debug, Clone, PartialEq)]
pub struct PhaseStep {
    pub index: u32,
    /// Simulated time of the decision, in s.
    pub time: f64,
    /// Per junction, its observation at the decision: for each in-lane of
    /// its greens, then each out-lane, [`LANE_FEATURES`] values; the green
    /// shown, one-hot; the seconds shown over max green.
    pub observations: Vec<Vec<f32>>,
    /// Per junction, what the controller asked for (`None`: keep).
    pub wanted: Vec<Option<usize>>,
    /// Per junction, the green given to the backend after the guards
    /// (`None`: nothing was selected, the program runs on).
    pub applied: Vec<Option<usize>>,
    /// Per junction, the reward over the interval (see [`PhaseEpisode`]).
    pub rewards: Vec<f32>,
    /// Per junction, its observation at the interval's end.
    pub next_observations: Vec<Vec<f32>>,
    /// Per junction, its green rows at the decision ([`JunctionView::features`]).
    pub features: Vec<Vec<f32>>,
    /// Per junction, the green it showed (or switched to) after the
    /// decision: the applied choice, else the green shown.
    pub greens: Vec<usize>,
    /// Per junction, its green rows at the interval's end.
    pub next_features: Vec<Vec<f32>>,
    pub done: bool,
}

#[derive(Debug, Clone, PartialEq)]
pub struct PhaseOutcome {
    pub agent: TripSummary,
    pub baseline: TripSummary,
    /// Mean reward over junctions and decisions.
    pub avg_reward: f64,
    pub decisions: u32,
    /// Decisions that started a change of green, over all junctions.
    pub switches: u64,
}

/// What an environment needs to size a junction's spaces before the
/// episode starts ([`PhaseEpisode::shapes`]).
#[derive(Debug, Clone, PartialEq)]
pub struct JunctionShape {
    pub id: String,
    /// Index into `Net::tl_logics`.
    pub tl: usize,
    /// Greens it can pick from.
    pub greens: usize,
    /// Length of its observation vector.
    pub observation: usize,
}

/// Where a junction reads its lanes: the detector nearest the junction on
/// each lane its greens use (as [`JunctionReadings::from_steps`] picks).
#[derive(Debug, Clone)]
struct Junction {
    tl: usize,
    id: String,
    program: ProgramPhases,
    /// Program phase count, to find the next green in program order.
    n_phases: usize,
    /// (lane, its detector, the lane's speed limit) for the greens' in-lanes and out-lanes.
    incoming: Vec<(usize, Option<usize>, f64)>,
    outgoing: Vec<(usize, Option<usize>, f64)>,
    /// For each incoming lane, the detectors read as one for it, with their
    /// lengths: its own, then those that continue it upstream
    /// ([`LaneAreaDetector::extends`]).
    parts: Vec<Vec<(usize, f64)>>,
}

/// The detector standing for `lane` on `side` of `tl`: on an incoming lane
/// the one ending nearest the stop line, on an outgoing lane the one
/// starting nearest the lane start, the first listed on a tie.
fn nearest_detector(
    detectors: &[LaneAreaDetector],
    tl: usize,
    side: LaneSide,
    lane: usize,
) -> Option<usize> {
    let nearness = |d: &LaneAreaDetector| match side {
        LaneSide::Incoming => d.end,
        LaneSide::Outgoing => -d.start,
    };
    let mut best: Option<(usize, f64)> = None;
    for (k, d) in detectors.iter().enumerate() {
        if d.lane_index != lane || !d.has_role(tl, side) {
            continue;
        }
        if best.is_none_or(|(_, b)| nearness(d) > b) {
            best = Some((k, nearness(d)));
        }
    }
    best.map(|(k, _)| k)
}

impl Junction {
    fn new(scenario: &Scenario, tl: usize) -> Junction {
        let program = ProgramPhases::new(&scenario.net, tl);
        let lanes = |side: LaneSide| {
            let mut out: Vec<(usize, Option<usize>, f64)> = Vec::new();
            for g in &program.greens {
                let list = match side {
                    LaneSide::Incoming => &g.in_lanes,
                    LaneSide::Outgoing => &g.out_lanes,
                };
                for &lane in list {
                    if out.iter().all(|(l, _, _)| *l != lane) {
                        let det = nearest_detector(&scenario.lane_area_detectors, tl, side, lane);
                        out.push((lane, det, scenario.net.lanes[lane].speed));
                    }
                }
            }
            out
        };
        let incoming = lanes(LaneSide::Incoming);
        let dets = &scenario.lane_area_detectors;
        let parts = incoming
            .iter()
            .map(|&(lane, own, _)| {
                let upstream = dets
                    .iter()
                    .enumerate()
                    .filter(|(_, d)| d.extends == Some(lane) && d.has_role(tl, LaneSide::Incoming));
                own.map(|k| (k, &dets[k]))
                    .into_iter()
                    .chain(upstream)
                    .map(|(k, d)| (k, d.length()))
                    .collect()
            })
            .collect();
        Junction {
            tl,
            id: scenario.net.tl_logics[tl].id.clone(),
            n_phases: scenario.net.tl_logics[tl].phases.len(),
            incoming,
            outgoing: lanes(LaneSide::Outgoing),
            parts,
            program,
        }
    }

    /// The reading of incoming lane `i` (its detector's, joined with the
    /// ones continuing it upstream), `None` without any.
    fn in_step(&self, i: usize, steps: &[LaneAreaStep]) -> Option<LaneAreaStep> {
        match self.parts[i].as_slice() {
            [] => None,
            [(k, _)] => Some(steps[*k]),
            parts => {
                let read: Vec<(&LaneAreaStep, f64)> =
                    parts.iter().map(|&(k, len)| (&steps[k], len)).collect();
                Some(LaneAreaStep::joined(&read))
            }
        }
    }

    /// Every lane's reading, incoming lanes then outgoing ones, with the
    /// lane's speed limit.
    fn lane_steps(&self, steps: &[LaneAreaStep]) -> Vec<(Option<LaneAreaStep>, f64)> {
        (0..self.incoming.len())
            .map(|i| (self.in_step(i, steps), self.incoming[i].2))
            .chain(
                self.outgoing
                    .iter()
                    .map(|&(_, det, speed)| (det.map(|d| steps[d]), speed)),
            )
            .collect()
    }

    fn readings(&self, steps: &[LaneAreaStep]) -> JunctionReadings {
        let lanes = self.lane_steps(steps);
        let (inn, out) = lanes.split_at(self.incoming.len());
        let pick = |lanes: &[(usize, Option<usize>, f64)], read: &[(Option<LaneAreaStep>, f64)]| {
            lanes
                .iter()
                .zip(read)
                .filter_map(|(&(lane, _, _), (s, _))| Some((lane, LaneReading::from(s.as_ref()?))))
                .collect::<HashMap<usize, LaneReading>>()
        };
        JunctionReadings {
            incoming: pick(&self.incoming, inn),
            outgoing: pick(&self.outgoing, out),
        }
    }

    /// Vehicles halting on the incoming lanes' detectors.
    fn halting_in(&self, steps: &[LaneAreaStep]) -> u32 {
        (0..self.incoming.len())
            .filter_map(|i| self.in_step(i, steps).map(|s| s.halting_number))
            .sum()
    }

    /// The green the program plays next after program phase `phase`.
    fn next_green(&self, phase: usize) -> usize {
        (1..=self.n_phases)
            .find_map(|k| self.program.green_of_phase((phase + k) % self.n_phases))
            .unwrap_or(0)
    }
}

/// Per lane of an observation: halting vehicles, vehicles, occupancy (0–1),
/// mean speed over the lane's speed limit (0 without vehicles).
pub const LANE_FEATURES: usize = 4;

/// A junction's observation (the learner's state): for each of its greens' in-lanes, then each
/// out-lane (in order of first use by the greens), [`LANE_FEATURES`]
/// values from the lane's detector (zeros for a lane without one); then
/// the green shown as a one-hot over the greens; then the seconds it has
/// been shown over `max_green`.
fn observation(
    lanes: &[(Option<LaneAreaStep>, f64)],
    n_greens: usize,
    green: usize,
    elapsed: f64,
    max_green: f64,
) -> Vec<f32> {
    let mut out = Vec::with_capacity(lanes.len() * LANE_FEATURES + n_greens + 1);
    for (step, speed_limit) in lanes {
        let speed_limit = *speed_limit;
        match step {
            Some(s) => out.extend([
                s.halting_number as f32,
                s.vehicle_number as f32,
                (s.occupancy_pct / 100.0) as f32,
                s.mean_speed
                    .map_or(0.0, |v| (v / speed_limit.max(1e-9)) as f32),
            ]),
            None => out.extend([0.0; LANE_FEATURES]),
        }
    }
    out.extend((0..n_greens).map(|k| if k == green { 1.0 } else { 0.0 }));
    out.push(if max_green > 0.0 {
        (elapsed / max_green) as f32
    } else {
        0.0
    });
    out
}

/// The paired `phases` episode of one scenario: its controlled junctions
/// with at least one green phase, and the timing.
pub struct PhaseEpisode {
    junctions: Vec<Junction>,
    /// Rows of a junction's block of green rows.
    max_greens: usize,
    timing: PhaseTiming,
    /// The scenario's end, in s.
    end: f64,
}

/// What one junction shows at a decision: (green, elapsed s, switching).
type Shown = (usize, f64, bool);

/// A paired `phases` episode in progress ([`PhaseEpisode::start`]): what
/// each junction shows and observes at the next decision, and the sums
/// for the outcome. [`PhaseEpisode::run`] loops over it with a
/// controller; a caller that decides itself (an environment stepped from
/// outside) calls [`PhaseEpisode::views`] and [`PhaseEpisode::step`].
#[derive(Debug, Clone)]
pub struct PhaseCursor {
    /// Per junction, the green last given to it, if any.
    targets: Vec<Option<usize>>,
    shown: Vec<Shown>,
    obs: Vec<Vec<f32>>,
    readings: Vec<JunctionReadings>,
    allowed: Vec<Vec<bool>>,
    features: Vec<Vec<f32>>,
    /// Per junction, when each link last had green (for `max_red`).
    clocks: Vec<RedClock>,
    /// Decisions taken so far.
    index: u32,
    switches: u64,
    reward_sum: f64,
}

impl PhaseCursor {
    /// Decisions taken so far.
    pub fn decisions(&self) -> u32 {
        self.index
    }
}

impl PhaseEpisode {
    /// Checks `timing` against the scenario's step length.
    pub fn new(scenario: &Scenario, timing: PhaseTiming) -> Result<PhaseEpisode, BackendError> {
        timing.validate(scenario.config.step_length).map_err(|e| {
            BackendError::Invalid(format!("scenario '{}': {e}", scenario.config.name))
        })?;
        let junctions = scenario
            .controlled_tls
            .iter()
            .map(|&tl| Junction::new(scenario, tl))
            .filter(|j| !j.program.greens.is_empty())
            .collect();
        Ok(PhaseEpisode {
            max_greens: max_greens(scenario),
            junctions,
            timing,
            end: scenario.config.end,
        })
    }

    /// Number of junctions that decide.
    pub fn n_junctions(&self) -> usize {
        self.junctions.len()
    }

    /// Each junction's traffic light (index into `Net::tl_logics`).
    pub fn tls(&self) -> Vec<usize> {
        self.junctions.iter().map(|j| j.tl).collect()
    }

    /// Each junction's traffic-light id, greens and observation length
    /// (what [`JunctionView::observation`] holds), in junction order.
    pub fn shapes(&self) -> Vec<JunctionShape> {
        self.junctions
            .iter()
            .map(|j| JunctionShape {
                id: j.id.clone(),
                tl: j.tl,
                greens: j.program.greens.len(),
                observation: (j.incoming.len() + j.outgoing.len()) * LANE_FEATURES
                    + j.program.greens.len()
                    + 1,
            })
            .collect()
    }

    /// Rows of every junction's block of green rows ([`JunctionView::features`]).
    pub fn max_greens(&self) -> usize {
        self.max_greens
    }

    /// The timing the episode decides by.
    pub fn timing(&self) -> PhaseTiming {
        self.timing
    }

    /// What each junction shows now in `sim`; `targets[j]` is the green
    /// last given to junction j, if any.
    fn shown(
        &self,
        sim: &dyn Simulation,
        targets: &[Option<usize>],
    ) -> Result<Vec<Shown>, BackendError> {
        self.junctions
            .iter()
            .zip(targets)
            .map(|(j, target)| {
                let (phase, secs) = sim.current_phase(j.tl)?;
                Ok(match j.program.green_of_phase(phase) {
                    Some(g) => (g, secs, false),
                    None => (target.unwrap_or_else(|| j.next_green(phase)), 0.0, true),
                })
            })
            .collect()
    }

    fn observations(&self, steps: &[LaneAreaStep], shown: &[Shown]) -> Vec<Vec<f32>> {
        self.junctions
            .iter()
            .zip(shown)
            .map(|(j, &(g, elapsed, _))| {
                observation(
                    &j.lane_steps(steps),
                    j.program.greens.len(),
                    g,
                    elapsed,
                    self.timing.max_green,
                )
            })
            .collect()
    }

    /// Records at `now` the greens shown (not while inter-phases play).
    fn record_shown(&self, clocks: &mut [RedClock], shown: &[Shown], now: f64) {
        for ((j, clock), &(g, _, switching)) in self.junctions.iter().zip(clocks).zip(shown) {
            if !switching {
                clock.shown(&j.program, g, now);
            }
        }
    }

    /// Each junction's readings, allowed greens and green rows, for what
    /// it shows (`shown`) at `now` with its detectors' last step `steps`.
    /// The allowed greens are the min/max-green guards', narrowed by the
    /// max-red bound where a link is overdue ([`RedClock::restrict`]).
    fn decision_inputs(
        &self,
        steps: &[LaneAreaStep],
        shown: &[Shown],
        clocks: &[RedClock],
        now: f64,
    ) -> (Vec<JunctionReadings>, Vec<Vec<bool>>, Vec<Vec<f32>>) {
        let readings: Vec<JunctionReadings> =
            self.junctions.iter().map(|j| j.readings(steps)).collect();
        let max_red = self.timing.max_red;
        let allowed: Vec<Vec<bool>> = self
            .junctions
            .iter()
            .zip(shown)
            .enumerate()
            .map(|(k, (j, &(g, e, _)))| {
                let mut allowed = self.timing.allowed(g, e, j.program.greens.len());
                if max_red > 0.0 {
                    clocks[k].restrict(&j.program, &readings[k], now, max_red, &mut allowed);
                }
                allowed
            })
            .collect();
        let features = self
            .junctions
            .iter()
            .enumerate()
            .map(|(k, j)| {
                let (green, elapsed, switching) = shown[k];
                padded(
                    green_rows(&JunctionState {
                        program: &j.program,
                        readings: &readings[k],
                        green,
                        elapsed,
                        switching,
                        allowed: &allowed[k],
                        max_green: self.timing.max_green,
                    }),
                    self.max_greens,
                )
            })
            .collect();
        (readings, allowed, features)
    }

    /// Starts a paired episode at the simulations' current time (the
    /// scenario's begin): reads both simulations' detectors once and what
    /// each junction shows. `agent` and `baseline` must be fresh
    /// simulations of the same scenario and seed.
    pub fn start(
        &self,
        agent: &mut dyn Simulation,
        baseline: &mut dyn Simulation,
    ) -> Result<PhaseCursor, BackendError> {
        let targets: Vec<Option<usize>> = vec![None; self.junctions.len()];
        let a_steps = agent.lane_area_steps()?;
        baseline.lane_area_steps()?;
        let shown = self.shown(agent, &targets)?;
        let obs = self.observations(&a_steps, &shown);
        let now = agent.time();
        let mut clocks: Vec<RedClock> = self
            .junctions
            .iter()
            .map(|j| RedClock::new(&j.program, now))
            .collect();
        self.record_shown(&mut clocks, &shown, now);
        let (readings, allowed, features) = self.decision_inputs(&a_steps, &shown, &clocks, now);
        Ok(PhaseCursor {
            targets,
            shown,
            obs,
            readings,
            allowed,
            features,
            clocks,
            index: 0,
            switches: 0,
            reward_sum: 0.0,
        })
    }

    /// What each junction looks like at the cursor's next decision, in
    /// junction order.
    pub fn views<'a>(&'a self, c: &'a PhaseCursor) -> Vec<JunctionView<'a>> {
        (0..self.junctions.len())
            .map(|k| JunctionView {
                id: &self.junctions[k].id,
                program: &self.junctions[k].program,
                green: c.shown[k].0,
                elapsed: c.shown[k].1,
                switching: c.shown[k].2,
                readings: &c.readings[k],
                allowed: &c.allowed[k],
                observation: &c.obs[k],
                features: &c.features[k],
            })
            .collect()
    }

    /// One decision: applies `wanted` (per junction, a green or `None` to
    /// keep; see [`PhaseController::decide`]) through the guards, advances
    /// both simulations one decision interval and returns its transition.
    /// The episode ends when `agent.finished()`.
    pub fn step(
        &self,
        c: &mut PhaseCursor,
        agent: &mut dyn Simulation,
        baseline: &mut dyn Simulation,
        wanted: Vec<Option<usize>>,
    ) -> Result<PhaseStep, BackendError> {
        let n = self.junctions.len();
        let dt = agent.step_length();
        let interval = f64::from(self.timing.decision_steps(dt)) * dt;
        if wanted.len() != n {
            return Err(BackendError::Invalid(format!(
                "phase controller gave {} decisions, expected one per junction ({n})",
                wanted.len()
            )));
        }
        let mut applied = vec![None; n];
        let mut greens = Vec::with_capacity(n);
        for (k, j) in self.junctions.iter().enumerate() {
            let n_greens = j.program.greens.len();
            let green = c.shown[k].0;
            let choice = match wanted[k] {
                Some(w) if w >= n_greens => {
                    return Err(BackendError::Invalid(format!(
                        "traffic light '{}': phase controller chose green {w}, it has {n_greens} greens (0 to {})",
                        j.id,
                        n_greens - 1
                    )))
                }
                Some(w) => Some(pick_allowed(&c.allowed[k], green, w)),
                // A held green only ends by a decision: max green (or max
                // red) makes one.
                None if c.targets[k].is_some() => Some(pick_allowed(&c.allowed[k], green, green)),
                None => None,
            };
            if let Some(g) = choice {
                if g != green {
                    c.switches += 1;
                }
                agent.select_green(j.tl, j.program.greens[g].phase)?;
                c.targets[k] = Some(g);
            }
            applied[k] = choice;
            greens.push(choice.unwrap_or(green));
        }
        let time = agent.time();
        let until = (time + interval).min(self.end);
        // SUMO closes its connection at the end: the last interval is
        // read one simulation step before it.
        let read_at = if until >= self.end - 1e-9 {
            (self.end - dt).max(time)
        } else {
            until
        };
        agent.advance_to(read_at)?;
        baseline.advance_to(read_at)?;
        let a_steps = agent.lane_area_steps()?;
        let b_steps = baseline.lane_area_steps()?;
        let rewards: Vec<f32> = self
            .junctions
            .iter()
            .map(|j| j.halting_in(&b_steps) as f32 - j.halting_in(&a_steps) as f32)
            .collect();
        c.reward_sum += rewards.iter().map(|r| f64::from(*r)).sum::<f64>();
        c.shown = self.shown(agent, &c.targets)?;
        let now = agent.time();
        self.record_shown(&mut c.clocks, &c.shown, now);
        let next_obs = self.observations(&a_steps, &c.shown);
        let next_inputs = self.decision_inputs(&a_steps, &c.shown, &c.clocks, now);
        if read_at < until {
            agent.advance_to(until)?;
            baseline.advance_to(until)?;
        }
        let step = PhaseStep {
            index: c.index,
            time,
            observations: std::mem::replace(&mut c.obs, next_obs.clone()),
            wanted,
            applied,
            rewards,
            next_observations: next_obs,
            features: std::mem::replace(&mut c.features, next_inputs.2.clone()),
            greens,
            next_features: next_inputs.2,
            done: agent.finished(),
        };
        (c.readings, c.allowed) = (next_inputs.0, next_inputs.1);
        c.index += 1;
        Ok(step)
    }

    /// The episode's outcome so far (final once `agent.finished()`).
    pub fn outcome(
        &self,
        c: &PhaseCursor,
        agent: &mut dyn Simulation,
        baseline: &mut dyn Simulation,
    ) -> Result<PhaseOutcome, BackendError> {
        let n = self.junctions.len();
        Ok(PhaseOutcome {
            agent: agent.summary()?,
            baseline: baseline.summary()?,
            avg_reward: if c.index == 0 || n == 0 {
                0.0
            } else {
                c.reward_sum / (f64::from(c.index) * n as f64)
            },
            decisions: c.index,
            switches: c.switches,
        })
    }

    /// Runs the paired episode from the simulations' current time (the
    /// scenario's begin) to the end. `agent` and `baseline` must be fresh
    /// simulations of the same scenario and seed.
    pub fn run(
        &self,
        agent: &mut dyn Simulation,
        baseline: &mut dyn Simulation,
        controller: &mut dyn PhaseController,
        seed: u64,
        on_step: &mut dyn FnMut(PhaseStep),
    ) -> Result<PhaseOutcome, BackendError> {
        controller.begin_episode(seed);
        let mut c = self.start(agent, baseline)?;
        while !agent.finished() {
            let wanted = controller.decide(&self.views(&c));
            on_step(self.step(&mut c, agent, baseline, wanted)?);
        }
        self.outcome(&c, agent, baseline)
    }
}
