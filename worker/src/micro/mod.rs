//! `micro`: greenwave's built-in microscopic traffic engine.
//!
//! Vehicles follow SUMO's default Krauss car-following model with SUMO's
//! semi-implicit Euler update, drive along lanes and junction-internal lanes
//! through the network's connections, stop at red (and at yellow when they
//! can stop comfortably; at SUMO's `s` they stop, then go), pick lanes that
//! lead to their next route edge, change to a neighbouring lane when it is
//! faster (SUMO's speed-gain motive: this is how vehicles get past a lane
//! held by a vehicle waiting for another movement's green), and wait in a
//! per-edge queue when their entry lane is full. A vehicle that stands at
//! the front of its lane longer than the scenario's time-to-teleport is
//! teleported ahead along its route, as SUMO does (`teleport.rs`).
//!
//! Invariants: the engine does no I/O and reads no clock; the same scenario
//! and seed give bit-identical results; the step loop allocates nothing in
//! steady state (per-lane vectors of vehicle slots keep their capacity).
//!
//! Every vehicle draws its random numbers (speed factor, dawdling) from its
//! own stream, seeded by the run's seed and its departure's index. Two runs
//! with the same seed but different signal timings therefore give each
//! vehicle the same driver, which keeps agent-versus-baseline comparisons
//! free of unrelated noise.
//!
//! The engine's parts are child modules named after SUMO's components; each
//! adds an `impl MicroSim` block to the one struct, so that every pass of
//! the step reads and writes the same flat per-lane arrays.

mod actuated;
mod build;
mod edge_data;
mod gridlock;
mod insertion;
mod inspect;
mod krauss;
mod lane_area;
mod lane_change;
mod lane_choice;
mod movement;
mod network;
mod plan;
mod right_of_way;
mod routing;
mod signals;
mod teleport;
mod vehicle;

use std::collections::VecDeque;

use common::measures::{DetectorInterval, LaneAreaStep, TripSummary};
use common::model::{DepartLane, DepartPosMode, DepartSpeed, Departure};
use common::sumo::meandata::MeanData;

use crate::backend::{BackendError, Simulation};
pub use build::unmodelled_message;
use build::VehicleType;
pub use edge_data::EdgeData;
pub use gridlock::{Gridlock, Wait, WaitReason};
pub use inspect::Crossings;
pub use krauss::Krauss;
use lane_area::LaneAreas;
use movement::DetectorAcc;
use network::Network;
use signals::TlState;
use teleport::Transfer;
use vehicle::Vehicle;

/// The built-in engine: one scenario, one seed. Cloning forks a run: the
/// copy goes on from the same state (for look-ahead experiments).
#[derive(Clone)]
pub struct MicroSim {
    net: Network,
    tls: Vec<TlState>,
    /// Vehicle slots; `None` slots are free.
    vehicles: Vec<Option<Vehicle>>,
    free_slots: Vec<u32>,
    /// Planned speeds of the current step, indexed like `vehicles`.
    vnext: Vec<f64>,
    /// Per lane, the vehicles on it sorted by position, back first.
    lane_veh: Vec<Vec<u32>>,
    /// One bit per lane: whether its list is non-empty.
    occupied: Vec<u64>,
    /// Scratch: the occupied lanes of the current pass, in lane order.
    active: Vec<u32>,
    /// Per lane, the summed length + min gap of the vehicles on it.
    lane_brutto: Vec<f64>,
    /// Per lane, the same sum for vehicles inside a junction heading to it.
    incoming_brutto: Vec<f64>,
    /// Per lane, the back position of a vehicle beside it that needs to
    /// change onto it (`-inf`: none); the vehicle behind that spot leaves a gap.
    yield_to: Vec<f64>,
    /// Flattened routes of the demand items (edge indices).
    routes: Vec<u32>,
    /// Per departure: (route start, route length); trips get theirs when due.
    dep_route: Vec<(u32, u32)>,
    /// Per demand item: a trip's stops (origin, vias..., destination), or empty.
    trip_stops: Vec<Vec<usize>>,
    /// Routing at departure; `None` when the demand has no trips.
    rerouting: Option<routing::Rerouting>,
    /// Per vehicle type of the demand (`Demand::vtypes`).
    types: Vec<VehicleType>,
    /// Per departure: its vehicle type, an index into `types`.
    dep_type: Vec<u32>,
    departures: Vec<Departure>,
    /// Demand items, kept for depart lane/speed/pos.
    items: Vec<(DepartLane, DepartSpeed, f64, DepartPosMode)>,
    /// Index of the next departure (sorted by time) not yet queued.
    next_departure: usize,
    /// Per edge, departures waiting for insertion, in departure order.
    insert_queue: Vec<VecDeque<u32>>,
    /// Edges whose queue is not empty, in first-queued order (kept sorted for determinism).
    queued_edges: Vec<u32>,
    /// Scratch list of vehicles needing a lane change (reused every step).
    scratch: Vec<u32>,
    /// Scratch list of vehicles that may change lanes for speed.
    scratch_gain: Vec<u32>,
    detectors: Vec<DetectorAcc>,
    det_interval_start: f64,
    /// Lane-area detectors, measured once someone asks for them.
    lane_area: LaneAreas,
    /// Standing longer than this at the front of its lane (ms) teleports a
    /// vehicle (`ScenarioConfig::teleport_after`); `None`: never.
    teleport_after_ms: Option<i64>,
    /// Teleporting vehicles, off the network, in departure order.
    transfer: Vec<Transfer>,
    /// Teleports so far (SUMO's "Teleports: N").
    teleports: u64,
    seed: u64,
    begin: f64,
    end: f64,
    dt: f64,
    dt_ms: i64,
    begin_ms: i64,
    steps: u64,
    crossings: Crossings,
    /// Per-lane traffic recorded after every step, once
    /// [`MicroSim::record_traffic`] asked for it.
    traffic: Option<Box<EdgeData>>,
    inserted: u64,
    arrived: u64,
    vehicle_steps: u64,
    sum_duration: f64,
    /// Time loss + departure delay of arrived vehicles.
    sum_delay_arrived: f64,
}

fn to_ms(s: f64) -> i64 {
    (s * 1000.0).round() as i64
}

impl MicroSim {
    /// Advance by one simulation step.
    pub fn step(&mut self) {
        let now_ms = self.begin_ms + self.steps as i64 * self.dt_ms;
        self.update_signals(now_ms);
        self.change_lanes();
        self.plan();
        self.execute();
        if !self.transfer.is_empty() {
            self.place_teleported(now_ms);
        }
        self.insert(now_ms as f64 / 1000.0);
        if self.rerouting.is_some() {
            self.adapt_edge_speeds(now_ms);
        }
        if self.lane_area.enabled {
            self.measure_lane_areas(now_ms as f64 / 1000.0);
        }
        self.steps += 1;
        if let Some(mut acc) = self.traffic.take() {
            self.record_edge_data(&mut acc);
            self.traffic = Some(acc);
        }
    }

    /// Records every lane's traffic from now on, after each step (what
    /// [`Simulation::traffic`] returns), as [`MicroSim::record_edge_data`]
    /// counts it.
    pub fn record_traffic(&mut self) {
        self.traffic = Some(Box::new(EdgeData::new(self)));
    }

    /// Insert slot `v` into `lane`'s sorted list at position `pos`.
    #[inline]
    fn place_on_lane(&mut self, v: u32, lane: u32, pos: f64) {
        let vehicles = &self.vehicles;
        let list = &mut self.lane_veh[lane as usize];
        let at = list.partition_point(|&x| vehicles[x as usize].as_ref().expect("live").pos < pos);
        list.insert(at, v);
        self.occupied[lane as usize / 64] |= 1 << (lane % 64);
    }

    /// Clear `lane`'s occupied bit if its list became empty.
    #[inline]
    fn note_removal(&mut self, lane: usize) {
        if self.lane_veh[lane].is_empty() {
            self.occupied[lane / 64] &= !(1 << (lane % 64));
        }
    }

    /// Fill `active` with the occupied lanes, in lane order (which keeps
    /// every pass in one deterministic order without visiting empty lanes).
    fn collect_active(&mut self) {
        self.active.clear();
        for (w, &bits) in self.occupied.iter().enumerate() {
            let mut b = bits;
            while b != 0 {
                let i = b.trailing_zeros();
                self.active.push(w as u32 * 64 + i);
                b &= b - 1;
            }
        }
    }
}

impl MicroSim {
    fn no_tl(&self, tl: usize) -> BackendError {
        BackendError::Invalid(format!(
            "traffic light #{tl} does not exist (the network has {})",
            self.tls.len()
        ))
    }

    fn tl_mut(&mut self, tl: usize) -> Result<&mut TlState, BackendError> {
        if tl >= self.tls.len() {
            return Err(self.no_tl(tl));
        }
        Ok(&mut self.tls[tl])
    }
}

impl Simulation for MicroSim {
    fn time(&self) -> f64 {
        (self.begin_ms + self.steps as i64 * self.dt_ms) as f64 / 1000.0
    }

    fn step_length(&self) -> f64 {
        self.dt
    }

    fn advance_to(&mut self, until: f64) -> Result<(), BackendError> {
        let until = until.min(self.end);
        while self.time() + 0.5 * self.dt <= until + 1e-9 {
            self.step();
        }
        Ok(())
    }

    fn finished(&self) -> bool {
        self.time() + 0.5 * self.dt > self.end + 1e-9
    }

    fn take_detector_intervals(&mut self) -> Result<Vec<DetectorInterval>, BackendError> {
        let now = self.time();
        let span = now - self.det_interval_start;
        let out = self
            .detectors
            .iter()
            .map(|a| {
                let occupancy = if span > 0.0 { a.occupied / span } else { 0.0 };
                DetectorInterval::from_sums(a.count, a.speed_sum, occupancy)
            })
            .collect();
        self.detectors
            .iter_mut()
            .for_each(|a| *a = DetectorAcc::default());
        self.det_interval_start = now;
        Ok(out)
    }

    fn set_phase_durations(&mut self, tl: usize, durations: &[f64]) -> Result<(), BackendError> {
        let n_tls = self.tls.len();
        let Some(state) = self.tls.get_mut(tl) else {
            return Err(BackendError::Invalid(format!(
                "traffic light #{tl} does not exist (the network has {n_tls})"
            )));
        };
        if durations.len() != state.durations_ms.len() {
            return Err(BackendError::Invalid(format!(
                "traffic light #{tl}: {} phase durations given, its program has {} phases",
                durations.len(),
                state.durations_ms.len()
            )));
        }
        if let Some(bad) = durations.iter().find(|d| !(d.is_finite() && **d >= 0.0)) {
            return Err(BackendError::Invalid(format!(
                "traffic light #{tl}: phase duration {bad} is not a non-negative number of seconds"
            )));
        }
        if durations.iter().all(|d| to_ms(*d) == 0) {
            return Err(BackendError::Invalid(format!(
                "traffic light #{tl}: every phase duration is zero"
            )));
        }
        for (slot, d) in state.durations_ms.iter_mut().zip(durations) {
            *slot = to_ms(*d);
        }
        Ok(())
    }

    fn select_green(&mut self, tl: usize, phase: usize) -> Result<(), BackendError> {
        let now_ms = self.begin_ms + self.steps as i64 * self.dt_ms;
        let state = self.tl_mut(tl)?;
        let n = state.states.len();
        if phase >= n {
            return Err(BackendError::Invalid(format!(
                "traffic light '{}': phase {phase} does not exist, its program has {n} phases (0 to {})",
                state.id,
                n - 1
            )));
        }
        if !state.selectable[phase] {
            let greens: Vec<String> = (0..n)
                .filter(|&p| state.selectable[p])
                .map(|p| p.to_string())
                .collect();
            return Err(BackendError::Invalid(format!(
                "traffic light '{}': phase {phase} ('{}') is not a green phase; its green phases are [{}]",
                state.id,
                String::from_utf8_lossy(&state.states[phase]),
                greens.join(", ")
            )));
        }
        state.select(phase, now_ms);
        Ok(())
    }

    fn current_phase(&self, tl: usize) -> Result<(usize, f64), BackendError> {
        let now_ms = self.begin_ms + self.steps as i64 * self.dt_ms;
        let Some(state) = self.tls.get(tl) else {
            return Err(self.no_tl(tl));
        };
        Ok((state.current, state.elapsed_s(now_ms)))
    }

    fn lane_area_steps(&mut self) -> Result<Vec<LaneAreaStep>, BackendError> {
        Ok(self.last_lane_area_steps())
    }

    fn teleports(&self) -> Option<u64> {
        Some(self.teleports)
    }

    fn traffic(&mut self, net: &common::model::Net) -> Result<Option<MeanData>, BackendError> {
        Ok(self.traffic.as_ref().map(|acc| acc.mean_data(net)))
    }

    fn summary(&mut self) -> Result<TripSummary, BackendError> {
        let now = self.time();
        let mut unfinished = 0u64;
        let mut delay = self.sum_delay_arrived;
        for veh in self.vehicles.iter().flatten() {
            unfinished += 1;
            delay += veh.time_loss + (veh.depart - self.departures[veh.departure as usize].depart);
        }
        let waiting = self.waiting();
        let due = self.departures.partition_point(|d| d.depart < now - 1e-9);
        let mut waited = 0.0;
        let mut counted = 0;
        // The waiting ones are the due departures not inserted; they are
        // exactly those still queued or not yet queued.
        for queue in &self.insert_queue {
            for &d in queue {
                waited += now - self.departures[d as usize].depart;
                counted += 1;
            }
        }
        for d in &self.departures[self.next_departure.min(due)..due] {
            waited += now - d.depart;
            counted += 1;
        }
        debug_assert_eq!(counted, waiting);
        delay += waited;
        let n = self.arrived + unfinished + waiting;
        Ok(TripSummary {
            sim_seconds: now - self.begin,
            vehicles_inserted: self.inserted,
            vehicles_arrived: self.arrived,
            vehicles_unfinished: unfinished,
            vehicles_waiting: waiting,
            mean_travel_time_s: if self.arrived > 0 {
                self.sum_duration / self.arrived as f64
            } else {
                0.0
            },
            mean_delay_s: if n > 0 { delay / n as f64 } else { 0.0 },
            vehicle_steps: self.vehicle_steps,
        })
    }
}
