//! Where lane-area detectors (SUMO's E2) sit relative to the traffic
//! lights: which traffic lights a lane leads into or out of, and the
//! detectors generated for a scenario whose additional files define none.
//!
//! The `phases` mode reads, for every controlled traffic light, a detector
//! ending at the stop line of each incoming lane (the queue it can serve) and
//! one starting at the start of each outgoing lane (the queue its traffic
//! runs into, which max-pressure subtracts).
//!
//! An incoming lane shorter than the detectors' reach is continued upstream,
//! lane by lane, as far as traffic on the lanes before it can only be
//! heading for this light: a queue at a light whose approach lane is a few
//! metres long (a short edge after a priority junction or a lane-number
//! change, common in imported city networks) stands mostly on the lanes
//! before it, and a controller reading the short lane alone never sees it.
//! The continuation covers the internal lanes of the junction before the
//! short lane too: SUMO's cars stop a metre before a red stop line, and
//! before a lane of 0.2 m that is inside the junction before it.

use std::collections::HashSet;

use crate::model::{
    DetectorRole, LaneAreaDetector, LaneSide, Net, SUMO_E2_JAM_THRESHOLD, SUMO_E2_TIME_THRESHOLD,
};

/// How far generated detectors reach, in m: upstream from the stop line on
/// incoming lanes, downstream from the lane start on outgoing lanes. Lanes
/// shorter than this are covered whole. RESCO limits what its controllers
/// see to 200 m for max-pressure and 50 m for MaxWave (`agent_config.py`,
/// `max_distance`); 100 m holds a queue of some 13 cars (5 m long, 2.5 m
/// apart) per lane.
pub const GENERATED_E2_REACH: f64 = 100.0;

/// `speedThreshold` of generated detectors, in m/s: SUMO's halting speed
/// (`SUMO_const_haltingSpeed`), the one its waiting time and
/// `lane.getLastStepHaltingNumber` use. RESCO counts a vehicle as queued
/// once it has waiting time, sumo-rl counts the lane's halting number; both
/// mean "stopped", where SUMO's E2 default (5 km/h) also counts crawling cars.
pub const GENERATED_E2_SPEED_THRESHOLD: f64 = 0.1;

/// Lanes shorter than this (SUMO's `POSITION_EPS`, in m) get no detector.
const MIN_LENGTH: f64 = 0.1;

/// For every lane of the net (indexed like `Net::lanes`), the traffic lights
/// it leads into (it is the from-lane of a link they control) or out of (the
/// to-lane of one), ordered by (tl, side) without repeats.
pub fn lane_roles(net: &Net) -> Vec<Vec<DetectorRole>> {
    let mut roles: Vec<Vec<DetectorRole>> = vec![Vec::new(); net.lanes.len()];
    for c in &net.connections {
        let Some(tl) = c.tl else { continue };
        let ends = [
            (c.from_edge, c.from_lane, LaneSide::Incoming),
            (c.to_edge, c.to_lane, LaneSide::Outgoing),
        ];
        for (edge, lane, side) in ends {
            if let Some(&l) = net.edges[edge].lanes.get(lane as usize) {
                roles[l].push(DetectorRole { tl, side });
            }
        }
    }
    for r in &mut roles {
        r.sort();
        r.dedup();
    }
    roles
}

/// Lane-area detectors for a scenario without any: on every incoming
/// passenger lane of each controlled traffic light one that ends at the
/// stop line and reaches `reach` m upstream, and on every outgoing passenger
/// lane one that starts at the lane start and reaches `reach` m downstream;
/// lanes shorter than `reach` are covered whole. An incoming lane shorter
/// than `reach` is continued upstream ([`upstream_lanes`]) by detectors
/// `e2_up_<lane>` that [`extend`](LaneAreaDetector::extends) it, until the
/// whole covers `reach` m. Ids are `e2_in_<lane>` /
/// `e2_out_<lane>`, in the order of the controlled traffic lights and, for
/// each, of the network file's connections, incoming lanes first. A lane
/// that is incoming to one controlled traffic light and outgoing from
/// another gets one detector of each kind. Lanes that forbid passenger cars
/// (bus lanes, sidewalks) get none, as for the generated induction loops,
/// and junction-internal lanes only as part of a continuation upstream.
pub fn generate_lane_area_detectors(
    net: &Net,
    controlled_tls: &[usize],
    reach: f64,
) -> Vec<LaneAreaDetector> {
    let roles = lane_roles(net);
    let mut seen = HashSet::new();
    let mut out = Vec::new();
    for &tl in controlled_tls {
        let links: Vec<_> = net
            .connections
            .iter()
            .filter(|c| c.tl == Some(tl))
            .collect();
        for side in [LaneSide::Incoming, LaneSide::Outgoing] {
            for c in &links {
                let lane = match side {
                    LaneSide::Incoming => net.passenger_road_lane(c.from_edge, c.from_lane),
                    LaneSide::Outgoing => net.passenger_road_lane(c.to_edge, c.to_lane),
                };
                let Some(l) = lane else { continue };
                if !seen.insert((l, side)) {
                    continue;
                }
                let len = net.lanes[l].length;
                if len < MIN_LENGTH {
                    // SUMO stretches a shorter detector to 0.1 m anyway.
                    continue;
                }
                let (prefix, start, end) = match side {
                    LaneSide::Incoming => ("e2_in_", (len - reach).max(0.0), len),
                    LaneSide::Outgoing => ("e2_out_", 0.0, reach.min(len)),
                };
                out.push(generated(net, l, prefix, start, end, roles[l].clone()));
                if side == LaneSide::Incoming && len < reach {
                    for (p, start) in upstream_lanes(net, &roles, tl, l, reach - len) {
                        if !seen.insert((p, LaneSide::Incoming)) {
                            continue;
                        }
                        let incoming_roles = roles[l]
                            .iter()
                            .copied()
                            .filter(|r| r.side == LaneSide::Incoming)
                            .collect();
                        let end = net.lanes[p].length;
                        let mut d = generated(net, p, "e2_up_", start, end, incoming_roles);
                        d.extends = Some(l);
                        out.push(d);
                    }
                }
            }
        }
    }
    out
}

/// A generated detector `<prefix><lane id>` on lane `l` from `start` to
/// `end`, with `roles`.
fn generated(
    net: &Net,
    l: usize,
    prefix: &str,
    start: f64,
    end: f64,
    roles: Vec<DetectorRole>,
) -> LaneAreaDetector {
    let id = &net.lanes[l].id;
    LaneAreaDetector {
        id: format!("{prefix}{id}"),
        lane: id.clone(),
        lane_index: l,
        start,
        end,
        period: None,
        speed_threshold: GENERATED_E2_SPEED_THRESHOLD,
        time_threshold: SUMO_E2_TIME_THRESHOLD,
        jam_threshold: SUMO_E2_JAM_THRESHOLD,
        roles,
        extends: None,
    }
}

/// The lanes before incoming lane `lane` of traffic light `tl` that carry
/// its queue upstream for `remaining` m, each with the position its part
/// starts at (it ends at the lane's end): every passenger lane with an
/// unsignalised link into `lane` (or into a lane already taken) whose links
/// all lead to incoming lanes of `tl`, so that every vehicle on it is
/// heading for this light, and that no traffic light's link starts on,
/// each after the junction-internal lanes of its link (their lengths count
/// towards `remaining`). A lane is taken whole while `remaining` is longer;
/// the walk stops at a branch, at a signal, and after `remaining` m.
pub fn upstream_lanes(
    net: &Net,
    roles: &[Vec<DetectorRole>],
    tl: usize,
    lane: usize,
    remaining: f64,
) -> Vec<(usize, f64)> {
    let incoming_of_tl = |l: usize| {
        roles[l].contains(&DetectorRole {
            tl,
            side: LaneSide::Incoming,
        })
    };
    let mut out: Vec<(usize, f64)> = Vec::new();
    let mut front = vec![(lane, remaining)];
    while let Some((l, left)) = front.pop() {
        for c in &net.connections {
            if c.tl.is_some() || net.passenger_road_lane(c.to_edge, c.to_lane) != Some(l) {
                continue;
            }
            let Some(p) = net.passenger_road_lane(c.from_edge, c.from_lane) else {
                continue;
            };
            if p == lane
                || out.iter().any(|(q, _)| *q == p)
                || roles[p].iter().any(|r| r.side == LaneSide::Incoming)
            {
                continue;
            }
            let leads_only_here = net
                .connections
                .iter()
                .filter(|d| net.passenger_road_lane(d.from_edge, d.from_lane) == Some(p))
                .all(|d| {
                    net.passenger_road_lane(d.to_edge, d.to_lane)
                        .is_some_and(|q| {
                            q == l || incoming_of_tl(q) || out.iter().any(|(o, _)| *o == q)
                        })
                });
            if !leads_only_here {
                continue;
            }
            // The link's own lanes inside the junction come first: a car
            // that stops for the light a metre before a short lane's stop
            // line (SUMO's `jmStoplineGap`) stands there, on neither lane.
            let mut left = left;
            for v in via_lanes(net, c) {
                if left <= 0.0 {
                    break;
                }
                let len = net.lanes[v].length;
                if len >= MIN_LENGTH && !out.iter().any(|(q, _)| *q == v) {
                    out.push((v, (len - left).max(0.0)));
                }
                left -= len;
            }
            if left <= 0.0 {
                continue;
            }
            let len = net.lanes[p].length;
            if len < MIN_LENGTH {
                continue;
            }
            out.push((p, (len - left).max(0.0)));
            if len < left {
                front.push((p, left - len));
            }
        }
    }
    out
}

/// The junction-internal lanes a vehicle on connection `c` drives through,
/// last (nearest its to-lane) first: `c`'s `via` lane, and after it those of
/// the internal connections that continue it (a link with an internal
/// junction has two or more).
fn via_lanes(net: &Net, c: &crate::model::Connection) -> Vec<usize> {
    let mut chain = Vec::new();
    let mut next = c.via;
    while let Some(v) = next {
        if chain.contains(&v) || chain.len() > 8 {
            break;
        }
        chain.push(v);
        next = net
            .connections
            .iter()
            .find(|d| {
                net.edges[d.from_edge].lanes.get(d.from_lane as usize) == Some(&v)
                    && d.to_edge == c.to_edge
                    && d.to_lane == c.to_lane
            })
            .and_then(|d| d.via);
    }
    chain.reverse();
    chain
}
