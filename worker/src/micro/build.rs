//! Construction: a scenario's network, demand and signal programs checked
//! and resolved into the engine's index-addressed arrays, so that the step
//! loop never looks anything up.

use std::collections::VecDeque;

use common::model::{Departure, Scenario};

use super::actuated::Actuated;
use super::krauss::Krauss;
use super::lane_area::LaneAreas;
use super::movement::DetectorAcc;
use super::network::Network;
use super::routing::Rerouting;
use super::signals::TlState;
use super::{to_ms, Crossings, MicroSim};
use crate::backend::BackendError;

/// SUMO's default emergency deceleration for passenger cars, in m/s².
const EMERGENCY_DECEL: f64 = 9.0;

/// A demand item's vehicle type as insertion needs it, checked and clamped
/// once at construction.
#[derive(Debug, Clone, Copy)]
pub(super) struct VehicleType {
    pub(super) cf: Krauss,
    /// Length in m.
    pub(super) length: f64,
    /// Gap to the leader when standing, in m.
    pub(super) min_gap: f64,
    /// The type's top speed, in m/s.
    pub(super) max_speed: f64,
    /// Mean and deviation of the speed factor, the multiplier of lane speed
    /// limits each vehicle draws once.
    pub(super) speed_factor: f64,
    pub(super) speed_dev: f64,
}

/// The built-in engine's refusal of a scenario with constructs it does not
/// model: the first one, how many there are, and where to run it instead.
pub fn unmodelled_message(scenario: &Scenario, first: &common::error::ScenarioError) -> String {
    let more = scenario.unmodelled.len() - 1;
    let and_more = if more > 0 {
        format!(
            " (and {more} more; `greenwave scenario check {}` lists them)",
            scenario.dir.display()
        )
    } else {
        String::new()
    };
    format!(
        "scenario {}: the built-in engine does not model what SUMO would run here: {first}{and_more}. \
         Run it in SUMO with --backend sumo",
        scenario.dir.display()
    )
}

impl MicroSim {
    /// A simulation of `scenario` whose flows are expanded for `seed`.
    pub fn new(scenario: &Scenario, seed: u64) -> Result<MicroSim, BackendError> {
        let departures = common::scenario::expand_departures(scenario, seed);
        MicroSim::with_departures(scenario, seed, departures)
    }

    /// A simulation of `scenario` with an explicit list of departures (any order).
    pub fn with_departures(
        scenario: &Scenario,
        seed: u64,
        mut departures: Vec<Departure>,
    ) -> Result<MicroSim, BackendError> {
        let cfg = &scenario.config;
        let where_ = scenario.dir.display();
        if let Some(first) = scenario.unmodelled.first() {
            return Err(BackendError::Invalid(unmodelled_message(scenario, first)));
        }
        if !(cfg.step_length > 0.0 && cfg.step_length.is_finite()) {
            return Err(BackendError::Invalid(format!(
                "{where_}: step_length {} in scenario.toml, expected a positive number of seconds",
                cfg.step_length
            )));
        }
        if cfg.end.partial_cmp(&cfg.begin) != Some(std::cmp::Ordering::Greater) {
            return Err(BackendError::Invalid(format!(
                "{where_}: end {} is not after begin {} in scenario.toml",
                cfg.end, cfg.begin
            )));
        }
        let net = Network::build(scenario)?;

        let mut routes = Vec::new();
        let mut item_route = Vec::new();
        let mut items = Vec::new();
        for item in &scenario.demand.items {
            if item.route.is_empty() {
                return Err(BackendError::Invalid(format!(
                    "{where_}: vehicle/flow '{}' has an empty route",
                    item.id
                )));
            }
            let all_routes =
                std::iter::once(&item.route).chain(item.route_mix.iter().map(|m| &m.0));
            for w in all_routes.flat_map(|r| r.windows(2)) {
                let connected = net.edge_lanes[w[0]]
                    .iter()
                    .any(|&l| net.leads_to(l, w[1] as u32));
                if !connected {
                    return Err(BackendError::Invalid(format!(
                        "{where_}: route of '{}': no connection from edge '{}' to edge '{}'",
                        item.id, scenario.net.edges[w[0]].id, scenario.net.edges[w[1]].id
                    )));
                }
            }
            item_route.push((routes.len() as u32, item.route.len() as u32));
            routes.extend(item.route.iter().map(|&e| e as u32));
            for t in std::iter::once(item.vtype).chain(item.vtype_mix.iter().map(|m| m.0)) {
                if t >= scenario.demand.vtypes.len() {
                    return Err(BackendError::Invalid(format!(
                        "{where_}: '{}' refers to vehicle type #{t}, which does not exist",
                        item.id
                    )));
                }
            }
            items.push((
                item.depart_lane,
                item.depart_speed,
                item.depart_pos,
                item.depart_pos_mode,
            ));
        }
        let mut types = Vec::with_capacity(scenario.demand.vtypes.len());
        for vt in &scenario.demand.vtypes {
            if !(vt.accel > 0.0 && vt.decel > 0.0 && vt.tau > 0.0 && vt.length > 0.0) {
                return Err(BackendError::Invalid(format!(
                    "{where_}: vType '{}': accel, decel, tau and length must be positive (got {}, {}, {}, {})",
                    vt.id, vt.accel, vt.decel, vt.tau, vt.length
                )));
            }
            types.push(VehicleType {
                cf: Krauss {
                    accel: vt.accel,
                    decel: vt.decel,
                    emergency_decel: EMERGENCY_DECEL.max(vt.decel),
                    sigma: vt.sigma.clamp(0.0, 1.0),
                    tau: vt.tau,
                },
                length: vt.length,
                min_gap: vt.min_gap.max(0.0),
                max_speed: vt.max_speed,
                speed_factor: vt.speed_factor,
                speed_dev: vt.speed_dev.max(0.0),
            });
        }
        for d in &departures {
            if d.item >= items.len() {
                return Err(BackendError::Invalid(format!(
                    "{where_}: departure '{}' refers to demand item #{}, which does not exist",
                    d.id, d.item
                )));
            }
        }
        // Stable: equal times keep the readers' order, as SUMO's insertion does.
        departures.sort_by(|a, b| a.depart.total_cmp(&b.depart));
        let mut dep_route = Vec::with_capacity(departures.len());
        for d in &departures {
            let item = &scenario.demand.items[d.item];
            if item.route_mix.is_empty() {
                dep_route.push(item_route[d.item]);
            } else {
                // A route drawn from a distribution: appended for this vehicle.
                let r = item.route_of(&d.id, seed);
                dep_route.push((routes.len() as u32, r.len() as u32));
                routes.extend(r.iter().map(|&e| e as u32));
            }
        }
        let dep_type = departures
            .iter()
            .map(|d| scenario.demand.items[d.item].vtype_of(&d.id, seed) as u32)
            .collect();
        let trip_stops: Vec<Vec<usize>> = scenario
            .demand
            .items
            .iter()
            .map(|i| i.trip_stops.clone())
            .collect();
        let rerouting = trip_stops
            .iter()
            .any(|s| !s.is_empty())
            .then(|| Rerouting::new(&scenario.net, to_ms(cfg.begin)));

        let begin_ms = to_ms(cfg.begin);
        let mut tls = scenario
            .net
            .tl_logics
            .iter()
            .map(|logic| TlState::start(logic, begin_ms, to_ms(cfg.step_length).max(1)))
            .collect::<Vec<_>>();
        for (i, tl) in tls.iter_mut().enumerate() {
            // SUMO picks an actuated program's first phase as a static
            // one's, but starts it at the begin and decides first after
            // its minDur.
            if let Some(mut a) = Actuated::build(&scenario.net, i, begin_ms) {
                tl.phase_start_ms = begin_ms;
                a.next_check_ms = begin_ms + a.min_ms(tl.current);
                tl.actuated = Some(Box::new(a));
            }
        }
        for (tl, logic) in tls.iter().zip(&scenario.net.tl_logics) {
            if tl.states.is_empty() {
                return Err(BackendError::Invalid(format!(
                    "{where_}: traffic light '{}' has no phases",
                    logic.id
                )));
            }
        }

        let lane_area = LaneAreas::new(scenario, &net)?;
        let n_lanes = net.lanes.len();
        let n_edges = net.edge_lanes.len();
        Ok(MicroSim {
            tls,
            vehicles: Vec::new(),
            free_slots: Vec::new(),
            vnext: Vec::new(),
            lane_veh: vec![Vec::new(); n_lanes],
            lane_brutto: vec![0.0; n_lanes],
            incoming_brutto: vec![0.0; n_lanes],
            yield_to: vec![f64::NEG_INFINITY; n_lanes],
            occupied: vec![0; n_lanes.div_ceil(64)],
            active: Vec::new(),
            routes,
            dep_route,
            trip_stops,
            rerouting,
            types,
            dep_type,
            departures,
            items,
            next_departure: 0,
            insert_queue: vec![VecDeque::new(); n_edges],
            queued_edges: Vec::new(),
            scratch: Vec::new(),
            scratch_gain: Vec::new(),
            detectors: vec![DetectorAcc::default(); scenario.detectors.len()],
            det_interval_start: cfg.begin,
            lane_area,
            teleport_after_ms: cfg.teleport_after().map(to_ms),
            transfer: Vec::new(),
            teleports: 0,
            seed,
            begin: cfg.begin,
            end: cfg.end,
            dt: cfg.step_length,
            dt_ms: to_ms(cfg.step_length).max(1),
            begin_ms,
            steps: 0,
            crossings: Crossings::default(),
            traffic: None,
            inserted: 0,
            arrived: 0,
            vehicle_steps: 0,
            sum_duration: 0.0,
            sum_delay_arrived: 0.0,
            net,
        })
    }
}
