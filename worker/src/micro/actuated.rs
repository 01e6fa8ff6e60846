//! Actuated programs (`<tlLogic type="actuated">`) as SUMO's
//! `MSActuatedTrafficLightLogic` runs them in the common case (no custom
//! conditions, `next` or `earliestEnd`): induction loops it places itself
//! before the stop lines, and a green that goes on while a vehicle crossed
//! one of its loops less than `max-gap` seconds ago, between `minDur` and
//! `maxDur`.

use common::model::{EdgeFunction, Net, TlLogic};

/// SUMO's defaults (`max-gap`, `detector-gap`, `passing-time`), in s.
const MAX_GAP: f64 = 3.0;
const DETECTOR_GAP: f64 = 2.0;
const PASSING_TIME: f64 = 1.9;
/// SUMO's vehicle length for loop placement (`(minDur / passing-time + 0.5) * 7.5`).
const PLACEMENT_LENGTH: f64 = 7.5;

/// One loop: the lane it lies on and its position (m from the lane start).
#[derive(Debug, Clone)]
pub(super) struct ActLoop {
    pub(super) lane: u32,
    pub(super) pos: f64,
}

/// The actuated state of one traffic light.
#[derive(Debug, Clone)]
pub(super) struct Actuated {
    pub(super) loops: Vec<ActLoop>,
    /// Per loop, when a vehicle was last over it (ms).
    pub(super) last_detect_ms: Vec<i64>,
    /// Per phase, the loops its gap control reads.
    phase_loops: Vec<Vec<u32>>,
    min_ms: Vec<i64>,
    max_ms: Vec<i64>,
    /// Per phase: shows green and no yellow (SUMO's `isGreenPhase`).
    green: Vec<bool>,
    max_gap_ms: i64,
    detector_gap_ms: i64,
    /// When the logic decides next (ms).
    pub(super) next_check_ms: i64,
}

fn ms(s: f64) -> i64 {
    (s * 1000.0).round() as i64
}

fn param(logic: &TlLogic, key: &str, default: f64) -> f64 {
    logic
        .params
        .iter()
        .find(|(k, _)| k == key)
        .and_then(|(_, v)| v.trim().parse::<f64>().ok())
        .filter(|v| v.is_finite())
        .unwrap_or(default)
}

/// A phase's `minDur` and `maxDur` in s as SUMO loads them: a missing
/// `minDur` is the duration; a missing `maxDur` is unbounded when `minDur`
/// is given, else the duration; a `maxDur` below `minDur` is the duration.
pub(super) fn min_max(p: &common::model::Phase) -> (f64, f64) {
    let min = p.min_dur.unwrap_or(p.duration);
    let max = match (p.min_dur, p.max_dur) {
        (_, Some(m)) if m >= min => m,
        (_, Some(_)) => p.duration,
        (Some(_), None) => f64::from(i32::MAX) / 1000.0,
        (None, None) => p.duration,
    };
    (min, max)
}

impl Actuated {
    /// The actuated state of traffic light `tl` (an index into
    /// `Net::tl_logics`), or `None` for a program that is not actuated.
    pub(super) fn build(net: &Net, tl: usize, begin_ms: i64) -> Option<Actuated> {
        let logic = &net.tl_logics[tl];
        if logic.kind != "actuated" {
            return None;
        }
        let phases = &logic.phases;
        let bounds: Vec<(f64, f64)> = phases.iter().map(min_max).collect();
        let actuated_phase = |p: usize| (bounds[p].0 - bounds[p].1).abs() > 1e-9;
        let is_green = |c: u8| c == b'G' || c == b'g';
        // The light's links by incoming lane: (lane, link indices).
        let mut by_lane: Vec<(usize, Vec<usize>)> = Vec::new();
        for c in net.connections.iter().filter(|c| c.tl == Some(tl)) {
            let (Some(li), Some(&lane)) = (
                c.link_index,
                net.edges[c.from_edge].lanes.get(c.from_lane as usize),
            ) else {
                continue;
            };
            if net.edges[c.from_edge].function != EdgeFunction::Normal
                || !net.lanes[lane].allows_passenger
            {
                continue;
            }
            match by_lane.iter_mut().find(|(l, _)| *l == lane) {
                Some((_, links)) => links.push(li as usize),
                None => by_lane.push((lane, vec![li as usize])),
            }
        }
        let max_gap = param(logic, "max-gap", MAX_GAP);
        let detector_gap = param(logic, "detector-gap", DETECTOR_GAP);
        let passing_time = param(logic, "passing-time", PASSING_TIME);
        let state =
            |p: usize, li: usize| phases[p].state.as_bytes().get(li).copied().unwrap_or(b'r');

        let mut loops = Vec::new();
        let mut loop_lane_links: Vec<(usize, Vec<usize>)> = Vec::new();
        for (lane, links) in &by_lane {
            // The smallest minDur of the actuated phases that give this lane green.
            let min_dur = (0..phases.len())
                .filter(|&p| actuated_phase(p) && links.iter().any(|&li| is_green(state(p, li))))
                .map(|p| bounds[p].0)
                .fold(f64::INFINITY, f64::min);
            if !min_dur.is_finite() {
                continue;
            }
            let l = &net.lanes[*lane];
            let d = (detector_gap * l.speed).min((min_dur / passing_time + 0.5) * PLACEMENT_LENGTH);
            let mut at = *lane;
            let mut pos = l.length - d;
            // Upstream over single, uncontrolled predecessors while short.
            while pos < 0.0 {
                let mut preds = net.connections.iter().filter(|c| {
                    net.edges[c.to_edge].lanes.get(c.to_lane as usize) == Some(&at)
                        && net.edges[c.from_edge].function == EdgeFunction::Normal
                });
                let (Some(c), None) = (preds.next(), preds.next()) else {
                    break;
                };
                if c.tl.is_some() {
                    break;
                }
                let Some(&p) = net.edges[c.from_edge].lanes.get(c.from_lane as usize) else {
                    break;
                };
                at = p;
                pos += net.lanes[p].length;
            }
            loops.push(ActLoop {
                lane: at as u32,
                pos: pos.max(0.0),
            });
            loop_lane_links.push((*lane, links.clone()));
        }
        // A loop counts for a phase when every link of its lane is green
        // there: `G`, or `g` that the lane's own `G` accompanies and that is
        // never `G` itself, or `g` on an edge of one lane.
        let phase_loops = (0..phases.len())
            .map(|p| {
                if !actuated_phase(p) {
                    return Vec::new();
                }
                loop_lane_links
                    .iter()
                    .enumerate()
                    .filter(|(_, (lane, links))| {
                        let lane_has_g = links.iter().any(|&li| state(p, li) == b'G');
                        let one_lane = net.edges[net.lanes[*lane].edge].lanes.len() == 1;
                        links.iter().all(|&li| match state(p, li) {
                            b'G' => true,
                            b'g' => {
                                let never_g = (0..phases.len()).all(|q| state(q, li) != b'G');
                                (never_g && lane_has_g) || one_lane
                            }
                            _ => false,
                        })
                    })
                    .map(|(k, _)| k as u32)
                    .collect()
            })
            .collect();
        let green = phases
            .iter()
            .map(|p| {
                p.state.bytes().any(is_green) && !p.state.bytes().any(|c| c == b'y' || c == b'Y')
            })
            .collect();
        Some(Actuated {
            last_detect_ms: vec![begin_ms; loops.len()],
            loops,
            phase_loops,
            min_ms: bounds.iter().map(|b| ms(b.0)).collect(),
            max_ms: bounds.iter().map(|b| ms(b.1.min(1e9))).collect(),
            green,
            max_gap_ms: ms(max_gap),
            detector_gap_ms: ms(detector_gap),
            next_check_ms: begin_ms,
        })
    }

    /// The phase's `minDur` in ms.
    pub(super) fn min_ms(&self, phase: usize) -> i64 {
        self.min_ms[phase]
    }

    /// SUMO's `trySwitch` at `now_ms` for phase `phase`, shown for
    /// `act_ms`: `Some(next check)` to keep the phase, `None` to switch.
    pub(super) fn keep(&self, phase: usize, act_ms: i64, now_ms: i64) -> Option<i64> {
        if !self.green[phase] || act_ms >= self.max_ms[phase] {
            return None;
        }
        let gap = self.phase_loops[phase]
            .iter()
            .map(|&l| now_ms - self.last_detect_ms[l as usize])
            .filter(|&g| g < self.max_gap_ms)
            .min()?;
        let mut next = (self.min_ms[phase] - act_ms)
            .max(self.detector_gap_ms - gap)
            .max(1);
        if next % 1000 != 0 {
            next = ((next + act_ms) / 1000 + 1) * 1000 - act_ms;
        }
        Some(next.min(self.max_ms[phase] - act_ms))
    }
}
