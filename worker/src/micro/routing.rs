//! Routing at departure (SUMO's routing device and `MSRoutingEngine`): a
//! trip, given only by its origin, vias and destination, takes the fastest
//! route on the travel times of the moment it departs, not of an empty
//! network. That is how SUMO spreads trips away from jammed edges.
//!
//! As in SUMO with its default options: every `--device.rerouting.
//! adaptation-interval` (1 s) at the end of a step, each edge's current
//! mean speed (SUMO's `MSEdge::getMeanSpeed`: per lane the mean speed of
//! the vehicles on it, or its speed limit when empty, weighted by the
//! lane's vehicle count but at least 1, sidewalks included) enters a
//! moving average over the last 180 samples (`adaptation-steps`). An edge's
//! routing effort is its length over that speed, at least its minimum
//! travel time for the vehicle ([`RouteGraph::min_travel_time`]). A trip is
//! routed when it is due to depart, and once more when it is inserted more
//! than 60 s later (`pre-period`). Samples are taken only after the first
//! vehicle has departed.

use std::sync::Arc;

use common::model::Net;
use common::router::{RouteGraph, Search};

use super::MicroSim;

/// SUMO's `--device.rerouting.adaptation-steps`.
const ADAPTATION_STEPS: usize = 180;
/// SUMO's `--device.rerouting.adaptation-interval` in ms.
const ADAPTATION_INTERVAL_MS: i64 = 1000;
/// SUMO's `--device.rerouting.pre-period` in s: a trip inserted later than
/// this after its intended departure is routed again.
pub(super) const PRE_PERIOD_S: f64 = 60.0;

/// The routing engine's state: smoothed edge speeds and a reusable search.
#[derive(Debug, Clone)]
pub(super) struct Rerouting {
    graph: Arc<RouteGraph>,
    search: Search,
    /// Per edge, the moving average of its mean speed in m/s.
    speed: Vec<f64>,
    /// Per edge, the last `ADAPTATION_STEPS` samples: `past[e * STEPS + k]`.
    past: Vec<f64>,
    /// Ring position of the next sample.
    index: usize,
    /// Time of the next sample, in ms.
    next_ms: i64,
    /// Per edge, the sum of its lanes' speed limits and its lane count:
    /// the mean speed of the empty edge is their quotient.
    empty_sum: Vec<f64>,
    lane_count: Vec<f64>,
    /// Scratch per edge: speed sum and weight of the current sample.
    acc_sum: Vec<f64>,
    acc_weight: Vec<f64>,
    /// Scratch for one route's edges.
    route: Vec<u32>,
}

impl Rerouting {
    /// The engine for a network, sampling from `begin_ms` on.
    pub(super) fn new(net: &Net, begin_ms: i64) -> Self {
        let graph = RouteGraph::new(net);
        let n = graph.length.len();
        let empty_sum: Vec<f64> = net
            .edges
            .iter()
            .map(|e| e.lanes.iter().map(|&l| net.lanes[l].speed).sum())
            .collect();
        let lane_count: Vec<f64> = net.edges.iter().map(|e| e.lanes.len() as f64).collect();
        let speed: Vec<f64> = (0..n)
            .map(|e| {
                if lane_count[e] > 0.0 {
                    empty_sum[e] / lane_count[e]
                } else {
                    graph.speed[e]
                }
            })
            .collect();
        let mut past = Vec::with_capacity(n * ADAPTATION_STEPS);
        for &s in &speed {
            past.extend(std::iter::repeat_n(s, ADAPTATION_STEPS));
        }
        Rerouting {
            search: Search::new(&graph),
            graph: Arc::new(graph),
            speed,
            past,
            index: 0,
            next_ms: begin_ms,
            empty_sum,
            lane_count,
            acc_sum: vec![0.0; n],
            acc_weight: vec![0.0; n],
            route: Vec::new(),
        }
    }
}

impl MicroSim {
    /// Takes a speed sample when one is due (end of step at `now_ms`).
    pub(super) fn adapt_edge_speeds(&mut self, now_ms: i64) {
        let Some(r) = self.rerouting.as_mut() else {
            return;
        };
        if now_ms < r.next_ms {
            return;
        }
        r.next_ms = now_ms + ADAPTATION_INTERVAL_MS;
        if self.inserted == 0 {
            return;
        }
        // Start from the empty edges; each occupied lane replaces its
        // speed limit (weight 1) by its vehicles' speeds (weight: count).
        r.acc_sum.copy_from_slice(&r.empty_sum);
        r.acc_weight.copy_from_slice(&r.lane_count);
        for (w, &bits) in self.occupied.iter().enumerate() {
            let mut b = bits;
            while b != 0 {
                let lane = w * 64 + b.trailing_zeros() as usize;
                b &= b - 1;
                let list = &self.lane_veh[lane];
                let info = &self.net.lanes[lane];
                let sum: f64 = list
                    .iter()
                    .map(|&v| self.vehicles[v as usize].as_ref().expect("live").speed)
                    .sum();
                let e = info.edge as usize;
                r.acc_sum[e] += sum - info.speed;
                r.acc_weight[e] += list.len() as f64 - 1.0;
            }
        }
        let k = r.index;
        for e in 0..r.speed.len() {
            let current = if r.acc_weight[e] > 0.0 {
                r.acc_sum[e] / r.acc_weight[e]
            } else {
                r.graph.speed[e]
            };
            let slot = &mut r.past[e * ADAPTATION_STEPS + k];
            r.speed[e] += (current - *slot) / ADAPTATION_STEPS as f64;
            *slot = current;
        }
        r.index = (k + 1) % ADAPTATION_STEPS;
    }

    /// Routes departure `d` (a trip of demand item `item`) on the current
    /// travel times for a driver with `speed_factor`; the route is appended
    /// to `routes` and its (start, length) returned. `None` when the engine
    /// has no routing (no trips) or the trip has no route now (it keeps
    /// the one it has).
    pub(super) fn route_trip(&mut self, d: u32, speed_factor: f64) -> Option<(u32, u32)> {
        let item = self.departures[d as usize].item;
        let type_max = self.types[self.dep_type[d as usize] as usize].max_speed;
        let r = self.rerouting.as_mut()?;
        let stops = &self.trip_stops[item];
        if stops.is_empty() {
            return None;
        }
        let graph = &r.graph;
        let speed = &r.speed;
        r.route.clear();
        r.search
            .route_via(
                graph,
                stops,
                |e| {
                    let min = graph.min_travel_time(e, speed_factor, type_max);
                    (graph.length[e] / speed[e].max(1e-3)).max(min)
                },
                &mut r.route,
            )
            .ok()?;
        let start = self.routes.len() as u32;
        self.routes.extend_from_slice(&r.route);
        Some((start, r.route.len() as u32))
    }
}
