//! Which of the paper's detectors (the E1 loops of `Scenario::detectors`)
//! belong to which controlled junction: a Q-learning agent's state and a
//! per-junction environment's observation and reward read these.

use std::collections::BTreeSet;

use crate::model::Scenario;

/// Where a detector is: the point at its position along its lane's shape.
pub fn detector_xy(scenario: &Scenario, det: usize) -> Option<(f64, f64)> {
    let d = &scenario.detectors[det];
    let shape = &scenario.net.lanes.get(d.lane_index)?.shape;
    let mut left = d.pos.max(0.0);
    for w in shape.windows(2) {
        let ((x0, y0), (x1, y1)) = (w[0], w[1]);
        let len = ((x1 - x0).powi(2) + (y1 - y0).powi(2)).sqrt();
        if left <= len && len > 0.0 {
            let f = left / len;
            return Some((x0 + f * (x1 - x0), y0 + f * (y1 - y0)));
        }
        left -= len;
    }
    shape.last().copied()
}

/// The detectors an agent of traffic light `tl_index` reads: those on the
/// lanes entering and leaving its junction (the lanes of the connections
/// it controls), or when there are none, the nearest ones to the junction;
/// at most `max` of them, nearest first kept, in detector order.
pub fn junction_detectors(scenario: &Scenario, tl_index: usize, max: usize) -> Vec<u32> {
    let net = &scenario.net;
    let lane_of = |edge: usize, index: u32| net.edges.get(edge)?.lanes.get(index as usize).copied();
    let mut lanes = BTreeSet::new();
    for c in net.connections.iter().filter(|c| c.tl == Some(tl_index)) {
        lanes.extend(lane_of(c.from_edge, c.from_lane));
        lanes.extend(lane_of(c.to_edge, c.to_lane));
    }
    let on_lanes: Vec<usize> = (0..scenario.detectors.len())
        .filter(|&i| lanes.contains(&scenario.detectors[i].lane_index))
        .collect();
    let candidates = if on_lanes.is_empty() {
        (0..scenario.detectors.len()).collect()
    } else {
        on_lanes
    };
    let tl_id = &net.tl_logics[tl_index].id;
    let centre = net
        .junction_index
        .get(tl_id)
        .map(|&j| (net.junctions[j].x, net.junctions[j].y));
    let distance = |i: usize| match (centre, detector_xy(scenario, i)) {
        (Some((cx, cy)), Some((x, y))) => ((x - cx).powi(2) + (y - cy).powi(2)).sqrt(),
        _ => f64::INFINITY,
    };
    let mut ranked: Vec<(f64, usize)> = candidates.into_iter().map(|i| (distance(i), i)).collect();
    ranked.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    let mut chosen: Vec<u32> = ranked.iter().take(max).map(|(_, i)| *i as u32).collect();
    chosen.sort_unstable();
    chosen
}
