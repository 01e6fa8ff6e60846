//! The `phases` control mode's view of a traffic-light program: acyclic
//! phase selection, as RESCO and sumo-rl do it. Every decision interval each
//! controlled traffic light picks its next green phase among its program's
//! green phases; a change first plays the program's own inter-phases
//! (yellow, all-red) that follow the current green; min-green and
//! max-green guards bound how long a green lasts.
//!
//! Choices, and where they differ from RESCO and sumo-rl:
//!
//! - A green phase is one greenwave would adjust in the `splits` mode
//!   ([`Phase::is_controlled`]): longer than 2 s, showing at least one
//!   green (`G`/`g`) and no yellow. sumo-rl takes every phase without `y`
//!   that is not all red (`traffic_signal.py`, `build_phases`); the 2 s
//!   floor keeps real-city programs' short transitional greens (a 1–2 s
//!   leading turn) with the inter-phases they belong to.
//! - Green phases are not deduplicated (neither RESCO nor sumo-rl does): a
//!   program that shows the same state twice in its cycle has two actions,
//!   each followed by its own inter-phases, and action k is always the k-th
//!   green phase in program order.
//! - RESCO and sumo-rl replace the program's inter-phases by one yellow
//!   they derive per pair of greens (`create_yellows`, `build_phases`);
//!   greenwave plays the program's own, which carry the city's real
//!   clearance times (all-red phases included, which sumo-rl does not
//!   support). They depend on the current green only: switching i → j
//!   plays what the program plays after i. [`ProgramPhases::abrupt_links`]
//!   names links that would then go from green straight to red, and
//!   [`ProgramPhases::switch_states`] the states that yellow them.

use serde::{Deserialize, Serialize};

use crate::model::{EdgeFunction, Net, Phase};

/// One link a green phase gives green (`G` or `g`): from an incoming lane
/// to an outgoing lane through the junction.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Movement {
    /// Position in the program's state strings (SUMO's `linkIndex`).
    pub link_index: u32,
    /// Index into `Net::lanes` of the lane the link starts on.
    pub from_lane: usize,
    /// Index into `Net::lanes` of the lane the link leads to.
    pub to_lane: usize,
}

/// The links of one green phase from one incoming edge to one outgoing
/// edge: a movement as RESCO's `phase_pairs` name them ("N-S", "N-W"),
/// its `lane_sets[direction]` and `lane_sets_outbound[direction]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Stream {
    /// Index into `Net::edges`.
    pub from_edge: usize,
    pub to_edge: usize,
    /// The distinct from-lanes of its links, in link-index order.
    pub in_lanes: Vec<usize>,
    /// The distinct to-lanes of its links, in link-index order.
    pub out_lanes: Vec<usize>,
}

/// A phase the `phases` mode can choose.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GreenPhase {
    /// Index into the program's phases.
    pub phase: usize,
    /// The vehicle links it gives green, in link-index order. Links from or
    /// to pedestrian crossings and walking areas are left out: no vehicle
    /// queues there.
    pub movements: Vec<Movement>,
    /// The movements' distinct from-lanes, in order of first appearance.
    pub in_lanes: Vec<usize>,
    /// The movements' distinct to-lanes, in order of first appearance.
    pub out_lanes: Vec<usize>,
    /// The movements grouped by (from edge, to edge), in order of first
    /// appearance. A lane whose links go several ways (a shared
    /// straight-and-left lane) is in one stream per way.
    pub streams: Vec<Stream>,
}

/// The green phases of one traffic light's program and what the program
/// plays between them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ProgramPhases {
    /// Index into `Net::tl_logics`.
    pub tl: usize,
    /// The green phases, in program order; a decision's action indexes this.
    pub greens: Vec<GreenPhase>,
    /// For each green, the program phases after it up to the next green.
    after: Vec<Vec<usize>>,
    /// Every program phase's state, to check transitions.
    states: Vec<String>,
}

fn is_green(c: char) -> bool {
    c == 'G' || c == 'g'
}

/// Which phases of `logic` a phase controller may select: the greens
/// ([`Phase::is_controlled`](crate::model::Phase::is_controlled)) but a
/// lead-in, a green followed straight by another green that keeps every
/// link it gives green (real-city programs open a green in steps, as
/// Ingolstadt's `ggGGrrrrrrrrr` → `ggGGgrrrrrrrr`). A lead-in plays on the
/// way to the green it opens; selected itself, a switch away from it would
/// have no inter-phase to yellow the links it stops. Both backends select
/// by this, so that they agree on the greens.
pub fn selectable_phases(logic: &crate::model::TlLogic) -> Vec<bool> {
    let n = logic.phases.len();
    (0..n)
        .map(|i| {
            let p = &logic.phases[i];
            if !p.is_controlled() {
                return false;
            }
            let next = &logic.phases[(i + 1) % n];
            let lead_in = n > 1
                && next.is_controlled()
                && p.state
                    .chars()
                    .zip(next.state.chars())
                    .all(|(a, b)| !is_green(a) || is_green(b));
            !lead_in
        })
        .collect()
}

impl ProgramPhases {
    /// The phase structure of traffic light `tl` (an index into
    /// `Net::tl_logics`), with movements from the net's connections.
    pub fn new(net: &Net, tl: usize) -> ProgramPhases {
        let logic = &net.tl_logics[tl];
        let states: Vec<String> = logic.phases.iter().map(|p| p.state.clone()).collect();
        let green_idx: Vec<usize> = selectable_phases(logic)
            .into_iter()
            .enumerate()
            .filter(|(_, s)| *s)
            .map(|(i, _)| i)
            .collect();
        // Vehicle links of this traffic light: (link index, from lane, to lane).
        let road_lane = |edge: usize, lane: u32| -> Option<usize> {
            let e = &net.edges[edge];
            (e.function == EdgeFunction::Normal)
                .then(|| e.lanes.get(lane as usize).copied())
                .flatten()
        };
        let mut links: Vec<Movement> = net
            .connections
            .iter()
            .filter(|c| c.tl == Some(tl))
            .filter_map(|c| {
                Some(Movement {
                    link_index: c.link_index?,
                    from_lane: road_lane(c.from_edge, c.from_lane)?,
                    to_lane: road_lane(c.to_edge, c.to_lane)?,
                })
            })
            .collect();
        links.sort_by_key(|m| m.link_index);

        let greens = green_idx
            .iter()
            .map(|&p| {
                let state: Vec<char> = logic.phases[p].state.chars().collect();
                let movements: Vec<Movement> = links
                    .iter()
                    .filter(|m| {
                        state
                            .get(m.link_index as usize)
                            .copied()
                            .is_some_and(is_green)
                    })
                    .copied()
                    .collect();
                let mut in_lanes = Vec::new();
                let mut out_lanes = Vec::new();
                let mut streams: Vec<Stream> = Vec::new();
                for m in &movements {
                    let (from_edge, to_edge) =
                        (net.lanes[m.from_lane].edge, net.lanes[m.to_lane].edge);
                    let k = match streams
                        .iter()
                        .position(|s| s.from_edge == from_edge && s.to_edge == to_edge)
                    {
                        Some(k) => k,
                        None => {
                            streams.push(Stream {
                                from_edge,
                                to_edge,
                                in_lanes: Vec::new(),
                                out_lanes: Vec::new(),
                            });
                            streams.len() - 1
                        }
                    };
                    let stream = &mut streams[k];
                    if !stream.in_lanes.contains(&m.from_lane) {
                        stream.in_lanes.push(m.from_lane);
                    }
                    if !stream.out_lanes.contains(&m.to_lane) {
                        stream.out_lanes.push(m.to_lane);
                    }
                    if !in_lanes.contains(&m.from_lane) {
                        in_lanes.push(m.from_lane);
                    }
                    if !out_lanes.contains(&m.to_lane) {
                        out_lanes.push(m.to_lane);
                    }
                }
                GreenPhase {
                    phase: p,
                    movements,
                    in_lanes,
                    out_lanes,
                    streams,
                }
            })
            .collect();

        let n = logic.phases.len();
        let after = green_idx
            .iter()
            .map(|&g| {
                (1..n)
                    .map(|k| (g + k) % n)
                    .take_while(|q| !green_idx.contains(q))
                    .collect()
            })
            .collect();
        ProgramPhases {
            tl,
            greens,
            after,
            states,
        }
    }

    /// The green index of program phase `phase`, if it is a green phase.
    pub fn green_of_phase(&self, phase: usize) -> Option<usize> {
        self.greens.iter().position(|g| g.phase == phase)
    }

    /// The program phases (indices into the program) a switch from green
    /// `from` to green `to` plays before `to`: those following `from` in
    /// program order up to the next green phase. Empty when `from == to`
    /// (the green goes on) or the program has none there.
    pub fn inter_phases(&self, from: usize, to: usize) -> &[usize] {
        if from == to {
            &[]
        } else {
            &self.after[from]
        }
    }

    /// Link indices that the switch `from` → `to` takes from green straight
    /// to red (`r`/`s`): green in the last state shown before `to` (the last
    /// inter-phase, or `from` itself) and red in `to`. The program's
    /// inter-phases yellow what its *next* green stops; switching elsewhere
    /// may stop other links, which the backends then yellow themselves
    /// ([`ProgramPhases::switch_states`]). Empty for every switch to the
    /// next green in program order of a well-formed program.
    pub fn abrupt_links(&self, from: usize, to: usize) -> Vec<u32> {
        if from == to {
            return Vec::new();
        }
        let last = self.after[from]
            .last()
            .copied()
            .unwrap_or(self.greens[from].phase);
        let before: Vec<char> = self.states[last].chars().collect();
        let target: Vec<char> = self.states[self.greens[to].phase].chars().collect();
        before
            .iter()
            .zip(&target)
            .enumerate()
            .filter(|(_, (b, t))| is_green(**b) && matches!(t, 'r' | 's'))
            .map(|(k, _)| k as u32)
            .collect()
    }

    /// The states the inter-phases of the switch `from` → `to` show
    /// ([`yellowed`]): the program's own, with the links that `to` stops
    /// and the program's next green would not have yellowed too. One state
    /// per inter-phase of [`ProgramPhases::inter_phases`].
    pub fn switch_states(&self, from: usize, to: usize) -> Vec<String> {
        let chain: Vec<&[u8]> = self
            .inter_phases(from, to)
            .iter()
            .map(|&p| self.states[p].as_bytes())
            .collect();
        yellowed(
            self.states[self.greens[from].phase].as_bytes(),
            &chain,
            self.states[self.greens[to].phase].as_bytes(),
        )
        .into_iter()
        .map(|s| String::from_utf8(s).expect("signal states are ASCII"))
        .collect()
    }

    /// Total duration in s of the inter-phases of `from` → `to`, with the
    /// program's durations in `phases`.
    pub fn inter_phase_time(&self, phases: &[Phase], from: usize, to: usize) -> f64 {
        self.inter_phases(from, to)
            .iter()
            .map(|&p| phases[p].duration)
            .sum()
    }
}

/// The states of a switch's inter-phases such that no link goes from green
/// straight to red: `before` is the green shown before them, `chain` holds
/// the inter-phases' own states in the order they play, `target` the state
/// of the green switched to. A link green in an inter-phase and red (`r`,
/// `s`) in `target` shows yellow (`y`) in the chain's first yellow phase
/// (one showing `y`/`Y`; the first inter-phase when none does) and red after
/// it; before it, it keeps its green. That is what the program's own yellow
/// does for the links its next green stops, and what RESCO's and sumo-rl's
/// derived yellows do. A link that the program's own inter-phases take from
/// green straight to red (published programs do) shows yellow in the
/// inter-phase where it turns red. A switch without inter-phases (one green
/// straight after another) has nothing to yellow.
pub fn yellowed(before: &[u8], chain: &[&[u8]], target: &[u8]) -> Vec<Vec<u8>> {
    let yellow_at = chain
        .iter()
        .position(|s| s.iter().any(|c| matches!(c, b'y' | b'Y')))
        .unwrap_or(0);
    let mut out: Vec<Vec<u8>> = chain.iter().map(|s| s.to_vec()).collect();
    for (k, t) in target.iter().enumerate() {
        if !matches!(t, b'r' | b's') {
            continue;
        }
        for (i, s) in out.iter_mut().enumerate() {
            match s.get_mut(k) {
                Some(c @ (b'G' | b'g')) if i >= yellow_at => {
                    *c = if i == yellow_at { b'y' } else { b'r' };
                }
                _ => {}
            }
        }
    }
    for i in 0..out.len() {
        let (done, rest) = out.split_at_mut(i);
        let prev: &[u8] = if i == 0 { before } else { &done[i - 1] };
        for (c, p) in rest[0].iter_mut().zip(prev) {
            if matches!(c, b'r' | b's') && matches!(p, b'G' | b'g') {
                *c = b'y';
            }
        }
    }
    out
}

/// Timing of the `phases` mode.
///
/// A green's elapsed time is the time it has been shown since its
/// inter-phases ended (sumo-rl counts its yellow in, `min_green +
/// yellow_time`; greenwave's inter-phases differ per switch, so the guards
/// count green only).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PhaseTiming {
    /// Seconds between two decisions. RESCO decides every 10 s on the
    /// cities (`map_config.py`, `step_length`; 5 s on its arterial grids);
    /// sumo-rl's default is 5 s (`delta_time`).
    pub decision_interval: f64,
    /// A green is kept at least this long, in s. sumo-rl's default is 5 s
    /// (`min_green`); RESCO has none beyond its decision interval.
    pub min_green: f64,
    /// A green shown this long, in s, must end at the next decision.
    /// sumo-rl's default is 50 s (`env.py`, `max_green`, which its
    /// `TrafficSignal` keeps but never enforces); RESCO has none. Greenwave's 60 s leaves a
    /// heavy approach a little more than sumo-rl does while still ending a
    /// green that max-pressure would otherwise hold for as long as its
    /// queue stays the longest.
    pub max_green: f64,
    /// A link with a vehicle waiting that has had no green for this long,
    /// in s, is served at the next decision min green allows
    /// ([`crate::phases::starvation`]); 0: no bound (as RESCO and
    /// sumo-rl). Greenwave's default of 60 s is measured in SUMO on every
    /// RESCO city, for the training-free controllers and under training
    /// (docs/benchmarks.md, "The starvation bound").
    pub max_red: f64,
}

impl Default for PhaseTiming {
    fn default() -> Self {
        PhaseTiming {
            decision_interval: 10.0,
            min_green: 5.0,
            max_green: 60.0,
            max_red: 60.0,
        }
    }
}

/// Changes to a scenario's `phases` timing (`--decision-interval`,
/// `--min-green`, `--max-green`, `--max-red`; a learner's `[phases]` section): each value
/// set replaces the scenario's (its scenario.toml's, else the default).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TimingOverride {
    pub decision_interval: Option<f64>,
    pub min_green: Option<f64>,
    pub max_green: Option<f64>,
    pub max_red: Option<f64>,
}

impl TimingOverride {
    /// Whether it changes nothing.
    pub fn is_empty(&self) -> bool {
        *self == TimingOverride::default()
    }

    /// `base` with the values set here in place of its own.
    pub fn apply(&self, base: PhaseTiming) -> PhaseTiming {
        PhaseTiming {
            decision_interval: self.decision_interval.unwrap_or(base.decision_interval),
            min_green: self.min_green.unwrap_or(base.min_green),
            max_green: self.max_green.unwrap_or(base.max_green),
            max_red: self.max_red.unwrap_or(base.max_red),
        }
    }

    /// This override over `below` (what is set here wins).
    pub fn over(&self, below: &TimingOverride) -> TimingOverride {
        TimingOverride {
            decision_interval: self.decision_interval.or(below.decision_interval),
            min_green: self.min_green.or(below.min_green),
            max_green: self.max_green.or(below.max_green),
            max_red: self.max_red.or(below.max_red),
        }
    }

    /// Whether `setting` (a [`PhaseTiming`] field name) is set here.
    pub fn sets(&self, setting: &str) -> bool {
        match setting {
            "decision_interval" => self.decision_interval.is_some(),
            "min_green" => self.min_green.is_some(),
            "max_green" => self.max_green.is_some(),
            "max_red" => self.max_red.is_some(),
            _ => false,
        }
    }

    /// The scenario's timing with this override, checked against its step
    /// length; an error names the flag (`--min-green`) when the value came
    /// from here, else the scenario.toml key and the flag that sets it.
    pub fn timing_for(&self, scenario: &crate::model::Scenario) -> Result<PhaseTiming, String> {
        let t = self.apply(scenario.config.phase_timing());
        t.validate(scenario.config.step_length).map_err(|e| {
            let flag = format!("--{}", e.setting.replace('_', "-"));
            let source = if self.sets(e.setting) {
                flag
            } else {
                format!(
                    "{} from scenario.toml or the default ({flag} sets it)",
                    e.setting
                )
            };
            format!("scenario '{}': {source}: {e}", scenario.config.name)
        })?;
        Ok(t)
    }
}

/// A [`PhaseTiming`] setting that cannot be used, with what it must be.
#[derive(Debug, Clone, PartialEq)]
pub struct TimingError {
    /// The setting's name, as in [`PhaseTiming`].
    pub setting: &'static str,
    pub value: f64,
    pub expected: String,
}

impl std::fmt::Display for TimingError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "phase timing `{}` = {} s: expected {}",
            self.setting, self.value, self.expected
        )
    }
}

impl std::error::Error for TimingError {}

/// Slack for comparing times that are sums of simulation steps.
const TIME_EPS: f64 = 1e-9;

impl PhaseTiming {
    /// Checks the settings against a simulation step of `step_length` s:
    /// the decision interval spans at least one step, 0 ≤ min green ≤ max
    /// green, max green spans at least one decision interval (or every
    /// decision would have to switch), and max red is 0 (off) or spans at
    /// least one decision interval (or every decision would be forced).
    pub fn validate(&self, step_length: f64) -> Result<(), TimingError> {
        let err = |setting, value, expected: String| {
            Err(TimingError {
                setting,
                value,
                expected,
            })
        };
        if !(self.decision_interval.is_finite() && self.decision_interval + TIME_EPS >= step_length)
        {
            return err(
                "decision_interval",
                self.decision_interval,
                format!("at least one simulation step ({step_length} s)"),
            );
        }
        if !(self.min_green.is_finite() && self.min_green >= 0.0) {
            return err(
                "min_green",
                self.min_green,
                "a non-negative number of seconds".into(),
            );
        }
        if !(self.max_green.is_finite() && self.max_green >= self.min_green) {
            return err(
                "max_green",
                self.max_green,
                format!("at least min_green ({} s)", self.min_green),
            );
        }
        if self.max_green < self.decision_interval {
            return err(
                "max_green",
                self.max_green,
                format!(
                    "at least one decision interval ({} s), or every decision would have to switch",
                    self.decision_interval
                ),
            );
        }
        if !(self.max_red == 0.0
            || (self.max_red.is_finite() && self.max_red + TIME_EPS >= self.decision_interval))
        {
            return err(
                "max_red",
                self.max_red,
                format!(
                    "0 (no bound) or at least one decision interval ({} s)",
                    self.decision_interval
                ),
            );
        }
        Ok(())
    }

    /// Simulation steps of `step_length` s between two decisions: the
    /// decision interval rounded to the nearest whole number of steps, at
    /// least one. Decisions fall on steps; with greenwave's default step of
    /// 0.75 s, the default 10 s interval is 13 steps (9.75 s).
    pub fn decision_steps(&self, step_length: f64) -> u32 {
        ((self.decision_interval / step_length).round() as u32).max(1)
    }

    /// Which of `n_greens` greens a decision may pick while green `current`
    /// has been shown `elapsed` s: only `current` before min green, any but
    /// `current` from max green on (unless it is the only green), else any.
    pub fn allowed(&self, current: usize, elapsed: f64, n_greens: usize) -> Vec<bool> {
        if elapsed + TIME_EPS < self.min_green {
            (0..n_greens).map(|k| k == current).collect()
        } else if elapsed + TIME_EPS >= self.max_green && n_greens > 1 {
            (0..n_greens).map(|k| k != current).collect()
        } else {
            vec![true; n_greens]
        }
    }

    /// The green a decision for `wanted` results in: `current` before min
    /// green; from max green on, `wanted` if it is another green, else the
    /// green after `current` in program order (as a fixed cycle would go
    /// on); otherwise `wanted`. A `wanted` beyond the greens counts as not
    /// allowed.
    pub fn guard(&self, current: usize, elapsed: f64, wanted: usize, n_greens: usize) -> usize {
        let allowed = self.allowed(current, elapsed, n_greens);
        crate::phases::starvation::pick_allowed(&allowed, current, wanted)
    }
}
