//! Training-free controllers of the `phases` mode, as RESCO defines them
//! (`resco_benchmark/agents/maxpressure.py`, `maxwave.py`), on greenwave's
//! lane-area detectors: pure functions from a junction's phase structure
//! and its detectors' last-step readings to the green phase to show next.
//!
//! Both score a green phase per stream (the links from one incoming edge
//! to one outgoing edge, RESCO's "direction"), summed over the streams it
//! gives green: a lane shared by several movements (straight and left)
//! counts once for each movement the phase serves. Counting it once per
//! phase instead ties a protected-left phase with the phase that serves
//! the same lanes' straight-on traffic too, the tie goes to the lower
//! index, and through traffic starves (network-b, with shared lanes,
//! gridlocks that way).
//!
//! - Max-pressure: a stream's pressure is Σ halting vehicles on its
//!   incoming lanes − Σ halting vehicles on its outgoing lanes (RESCO's
//!   `mplight` state, which subtracts downstream queues only where the next
//!   junction is a controlled signal; greenwave reads the out-lanes' own
//!   detectors instead).
//! - Greedy (RESCO's MaxWave): a stream's score is Σ (halting +
//!   approaching) vehicles on its incoming lanes, i.e. every vehicle the
//!   in-lane detectors see (RESCO's `wave` state: queue + approach).
//!
//! Both pick the largest score among the allowed greens; ties go to the
//! lowest green index, as RESCO's `np.argmax` and its `valid_acts` loop
//! (strict `>`) do, not to the current green. A lane without a detector
//! reads as empty, as RESCO treats an out-lane into an uncontrolled
//! junction. Scores are whole numbers, so ties are exact.

use std::collections::HashMap;

use crate::measures::LaneAreaStep;
use crate::model::{LaneAreaDetector, LaneSide};
use crate::phases::program::ProgramPhases;

/// What the detectors on one lane read in the last step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct LaneReading {
    /// Halting vehicles ([`LaneAreaStep::halting_number`]).
    pub halting: u32,
    /// Vehicles on the detector that are not halting ([`LaneAreaStep::approaching`]).
    pub approaching: u32,
}

impl From<&LaneAreaStep> for LaneReading {
    fn from(step: &LaneAreaStep) -> Self {
        LaneReading {
            halting: step.halting_number,
            approaching: step.approaching(),
        }
    }
}

/// One traffic light's detector readings, by lane (indices into `Net::lanes`).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct JunctionReadings {
    /// Readings of detectors on lanes leading into the junction.
    pub incoming: HashMap<usize, LaneReading>,
    /// Readings of detectors on lanes leading out of it.
    pub outgoing: HashMap<usize, LaneReading>,
}

impl JunctionReadings {
    /// The readings of traffic light `tl` from every lane-area detector
    /// and its last step (`steps[k]` is `detectors[k]`'s). A detector counts
    /// on each side of `tl` its lane has a role on. Where one lane has
    /// several, the one nearest the junction stands for the lane: on an
    /// incoming lane the one ending nearest the stop line, on an outgoing
    /// lane the one starting nearest the lane start (the first listed on a
    /// tie). So a lane from one controlled junction to the next, with a
    /// generated detector at each end, gives each junction its own end's
    /// queue, and detectors from a file are never counted twice. Detectors
    /// that [`extend`](LaneAreaDetector::extends) an incoming lane upstream
    /// add their readings to that lane's.
    pub fn from_steps(
        tl: usize,
        detectors: &[LaneAreaDetector],
        steps: &[LaneAreaStep],
    ) -> JunctionReadings {
        // Per lane: how near the junction the chosen detector is, and its reading.
        let mut incoming: HashMap<usize, (f64, LaneReading)> = HashMap::new();
        let mut outgoing: HashMap<usize, (f64, LaneReading)> = HashMap::new();
        // Upstream continuations of incoming lanes, summed per lane.
        let mut upstream: HashMap<usize, LaneReading> = HashMap::new();
        for (d, step) in detectors.iter().zip(steps) {
            let r = LaneReading::from(step);
            if let Some(lane) = d.extends {
                if d.has_role(tl, LaneSide::Incoming) {
                    let u = upstream.entry(lane).or_default();
                    u.halting += r.halting;
                    u.approaching += r.approaching;
                }
                continue;
            }
            for (side, map, nearness) in [
                (LaneSide::Incoming, &mut incoming, d.end),
                (LaneSide::Outgoing, &mut outgoing, -d.start),
            ] {
                if !d.has_role(tl, side) {
                    continue;
                }
                match map.get(&d.lane_index) {
                    Some((best, _)) if *best >= nearness => {}
                    _ => {
                        map.insert(d.lane_index, (nearness, r));
                    }
                }
            }
        }
        for (lane, u) in upstream {
            let (_, r) = incoming
                .entry(lane)
                .or_insert((f64::INFINITY, LaneReading::default()));
            r.halting += u.halting;
            r.approaching += u.approaching;
        }
        let strip = |m: HashMap<usize, (f64, LaneReading)>| {
            m.into_iter().map(|(lane, (_, r))| (lane, r)).collect()
        };
        JunctionReadings {
            incoming: strip(incoming),
            outgoing: strip(outgoing),
        }
    }

    fn incoming(&self, lane: usize) -> LaneReading {
        self.incoming.get(&lane).copied().unwrap_or_default()
    }

    fn outgoing(&self, lane: usize) -> LaneReading {
        self.outgoing.get(&lane).copied().unwrap_or_default()
    }
}

/// Each green phase's pressure, in green order.
pub fn pressures(program: &ProgramPhases, readings: &JunctionReadings) -> Vec<i64> {
    program
        .greens
        .iter()
        .map(|g| {
            g.streams
                .iter()
                .map(|s| {
                    let inn: i64 = s
                        .in_lanes
                        .iter()
                        .map(|&l| i64::from(readings.incoming(l).halting))
                        .sum();
                    let out: i64 = s
                        .out_lanes
                        .iter()
                        .map(|&l| i64::from(readings.outgoing(l).halting))
                        .sum();
                    inn - out
                })
                .sum()
        })
        .collect()
}

/// Each green phase's greedy score (queue + approaching on its streams' in-lanes), in green order.
pub fn waves(program: &ProgramPhases, readings: &JunctionReadings) -> Vec<i64> {
    program
        .greens
        .iter()
        .map(|g| {
            g.streams
                .iter()
                .flat_map(|s| &s.in_lanes)
                .map(|&l| {
                    let r = readings.incoming(l);
                    i64::from(r.halting) + i64::from(r.approaching)
                })
                .sum()
        })
        .collect()
}

/// The index of the largest score among the allowed ones, the lowest on a
/// tie; `None` when none is allowed. `allowed[k]` says whether green k may
/// be chosen (see [`crate::phases::program::PhaseTiming::allowed`]); missing entries
/// are not allowed.
pub fn best_allowed(scores: &[i64], allowed: &[bool]) -> Option<usize> {
    let mut best: Option<(usize, i64)> = None;
    for (k, &s) in scores.iter().enumerate() {
        if !allowed.get(k).copied().unwrap_or(false) {
            continue;
        }
        if best.is_none_or(|(_, b)| s > b) {
            best = Some((k, s));
        }
    }
    best.map(|(k, _)| k)
}

/// Max-pressure's choice: the allowed green with the largest pressure.
pub fn max_pressure(
    program: &ProgramPhases,
    readings: &JunctionReadings,
    allowed: &[bool],
) -> Option<usize> {
    best_allowed(&pressures(program, readings), allowed)
}

/// Greedy's choice: the allowed green with the most vehicles queued or
/// approaching on its in-lanes.
pub fn greedy(
    program: &ProgramPhases,
    readings: &JunctionReadings,
    allowed: &[bool],
) -> Option<usize> {
    best_allowed(&waves(program, readings), allowed)
}
