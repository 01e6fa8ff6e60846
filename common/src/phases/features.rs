//! What a `phases`-mode learner sees of one junction at a decision: one
//! row of [`GREEN_FEATURES`] numbers per green phase the junction could
//! show next, built from its lane-area detectors and its own signal only.
//!
//! A row describes choosing that green: the detectors' counts on the
//! lanes it serves (its pressure and wave as `common::phases::pressure` scores
//! them, its in- and out-lanes' halting and approaching vehicles), whether
//! the guards allow it, whether it is the green shown and for how long, and
//! the junction's totals. A network scoring rows one by one (with the
//! junction's mean row as context, see `common::phases::qnet`) is shared by
//! junctions of any shape: a junction with fewer greens pads its block
//! with rows of zeros, whose `valid` flag is 0.
//!
//! Counts are divided by [`COUNT_SCALE`] so that typical queues read near 1.

use std::collections::BTreeSet;

use crate::model::Scenario;
use crate::phases::pressure::{pressures, waves, JunctionReadings};
use crate::phases::program::ProgramPhases;

/// Numbers per green row.
pub const GREEN_FEATURES: usize = 12;

/// What each column of a row is (counts over [`COUNT_SCALE`]).
pub const FEATURE_NAMES: [&str; GREEN_FEATURES] = [
    "valid: 1 for a green of the junction, 0 for a padding row",
    "allowed: 1 if the min/max-green guards let a decision pick this green now",
    "shown: 1 if this green is shown",
    "switching_to: 1 if inter-phases are playing toward this green",
    "elapsed: seconds this green has been shown over max green (0 unless shown)",
    "pressure: halting on its streams' in-lanes minus on their out-lanes, per stream",
    "wave: halting plus approaching vehicles on its streams' in-lanes",
    "halting_in: halting vehicles on its in-lanes",
    "halting_out: halting vehicles on its out-lanes",
    "approaching_in: moving vehicles on its in-lanes",
    "junction_halting: halting vehicles on all incoming lanes of the junction",
    "junction_vehicles: vehicles on all incoming lanes of the junction",
];

/// Vehicles per unit in the count features.
pub const COUNT_SCALE: f32 = 10.0;

/// Column of the row's `valid` flag (1: a real green, 0: padding).
pub const VALID: usize = 0;
/// Column of the row's `allowed` flag (1: the guards let a decision pick it now).
pub const ALLOWED: usize = 1;

/// One junction at a decision, as its greens' rows are built from.
#[derive(Debug, Clone, Copy)]
pub struct JunctionState<'a> {
    pub program: &'a ProgramPhases,
    pub readings: &'a JunctionReadings,
    /// The green shown or, while inter-phases play, the one they lead to.
    pub green: usize,
    /// Seconds `green` has been shown (0 while switching).
    pub elapsed: f64,
    pub switching: bool,
    /// Per green, whether a decision may pick it now.
    pub allowed: &'a [bool],
    /// The max-green guard, in s (scales `elapsed`).
    pub max_green: f64,
}

/// The junction's rows, one per green in green order, each
/// [`GREEN_FEATURES`] long, back to back.
pub fn green_rows(j: &JunctionState<'_>) -> Vec<f32> {
    let n = j.program.greens.len();
    let pressure = pressures(j.program, j.readings);
    let wave = waves(j.program, j.readings);
    let scale = |v: f64| (v / f64::from(COUNT_SCALE)) as f32;
    let total_halting: u32 = j.readings.incoming.values().map(|r| r.halting).sum();
    let total_vehicles: u32 = j
        .readings
        .incoming
        .values()
        .map(|r| r.halting + r.approaching)
        .sum();
    let elapsed = if j.max_green > 0.0 {
        (j.elapsed / j.max_green) as f32
    } else {
        0.0
    };
    let mut out = Vec::with_capacity(n * GREEN_FEATURES);
    for (k, g) in j.program.greens.iter().enumerate() {
        let lanes = |ls: &[usize]| ls.iter().copied().collect::<BTreeSet<usize>>();
        let (ins, outs) = (lanes(&g.in_lanes), lanes(&g.out_lanes));
        let halting_in: u32 = ins
            .iter()
            .filter_map(|l| j.readings.incoming.get(l))
            .map(|r| r.halting)
            .sum();
        let approaching_in: u32 = ins
            .iter()
            .filter_map(|l| j.readings.incoming.get(l))
            .map(|r| r.approaching)
            .sum();
        let halting_out: u32 = outs
            .iter()
            .filter_map(|l| j.readings.outgoing.get(l))
            .map(|r| r.halting)
            .sum();
        let shown = k == j.green;
        let flag = |b: bool| if b { 1.0 } else { 0.0 };
        out.extend([
            1.0,
            flag(j.allowed.get(k).copied().unwrap_or(false)),
            flag(shown && !j.switching),
            flag(shown && j.switching),
            if shown { elapsed } else { 0.0 },
            scale(pressure[k] as f64),
            scale(wave[k] as f64),
            scale(f64::from(halting_in)),
            scale(f64::from(halting_out)),
            scale(f64::from(approaching_in)),
            scale(f64::from(total_halting)),
            scale(f64::from(total_vehicles)),
        ]);
    }
    out
}

/// `rows` (a junction's [`green_rows`]) padded with zero rows to
/// `max_greens` rows.
pub fn padded(mut rows: Vec<f32>, max_greens: usize) -> Vec<f32> {
    rows.resize(max_greens * GREEN_FEATURES, 0.0);
    rows
}

/// The most greens any controlled junction of `scenario` has: the rows of
/// one junction's block in a `phases` transition.
pub fn max_greens(scenario: &Scenario) -> usize {
    scenario
        .controlled_tls
        .iter()
        .map(|&tl| ProgramPhases::new(&scenario.net, tl).greens.len())
        .max()
        .unwrap_or(0)
}
