//! Lane-area detectors (SUMO's E2) on the built-in engine: every step, the
//! vehicles on each detector's lane, and those whose front has left it but
//! whose back still covers its end, go through one
//! `common::measures::LaneAreaCollector` per detector, which defines what
//! is measured.
//!
//! Collection starts with the first `lane_area_steps` call: a run that
//! never asks (the `splits` mode, benchmarks) pays one branch per step.
//! The readings that call returns are of the state at that moment, and
//! SUMO's `timeThreshold` (jam lengths) counts halting time from there on,
//! so jams read short during the first `timeThreshold` seconds of a late
//! start; halting numbers, vehicle numbers, occupancy and mean speed have
//! no memory and are exact from the first call. The `phases` episode asks
//! before the first step, where both starts agree.

use common::measures::{E2Vehicle, LaneAreaCollector, LaneAreaStep};
use common::model::Scenario;

use super::network::Network;
use super::MicroSim;
use crate::backend::{BackendError, Simulation};

/// One detector's place in the engine's network.
#[derive(Debug, Clone)]
struct Site {
    /// The detector's lane (index into `Network::lanes`).
    lane: u32,
    start: f64,
    /// The lanes a vehicle's front goes onto when it leaves `lane` (first
    /// internal lanes of its links, or their to-lanes; for an internal lane
    /// the next lane of its link), without repeats.
    successors: Vec<u32>,
}

/// Every lane-area detector's collector and last reading.
#[derive(Debug, Clone)]
pub(super) struct LaneAreas {
    /// Whether the collectors are fed every step.
    pub(super) enabled: bool,
    sites: Vec<Site>,
    collectors: Vec<LaneAreaCollector>,
    /// The last step's readings, in `Scenario::lane_area_detectors` order.
    last: Vec<LaneAreaStep>,
    /// Scratch: the vehicles one detector sees this step.
    scratch: Vec<E2Vehicle>,
}

impl LaneAreas {
    pub(super) fn new(scenario: &Scenario, net: &Network) -> Result<LaneAreas, BackendError> {
        let mut sites = Vec::with_capacity(scenario.lane_area_detectors.len());
        for d in &scenario.lane_area_detectors {
            let Some(info) = net.lanes.get(d.lane_index) else {
                return Err(BackendError::Invalid(format!(
                    "{}: lane-area detector '{}' is on lane #{} ('{}'), which is not in the network",
                    scenario.dir.display(),
                    d.id,
                    d.lane_index,
                    d.lane
                )));
            };
            if !(d.start < d.end && d.start >= 0.0) {
                return Err(BackendError::Invalid(format!(
                    "{}: lane-area detector '{}' covers [{}, {}] m of lane '{}', expected 0 <= start < end",
                    scenario.dir.display(),
                    d.id,
                    d.start,
                    d.end,
                    d.lane
                )));
            }
            let mut successors = Vec::new();
            let mut add = |next: u32| {
                if !successors.contains(&next) {
                    successors.push(next);
                }
            };
            if info.internal {
                // A junction-internal lane (a continuation upstream of a
                // short approach): the lane after it on its link.
                let lane = d.lane_index as u32;
                for link in &net.links {
                    if let Some(k) = link.via[..link.n_via as usize]
                        .iter()
                        .position(|&v| v == lane)
                    {
                        add(link.lane_at(k + 1));
                    }
                }
            } else {
                for link in &net.links[info.links_start as usize..info.links_end as usize] {
                    add(link.lane_at(0));
                }
            }
            sites.push(Site {
                lane: d.lane_index as u32,
                start: d.start,
                successors,
            });
        }
        Ok(LaneAreas {
            enabled: false,
            collectors: scenario
                .lane_area_detectors
                .iter()
                .map(LaneAreaCollector::last_steps_only)
                .collect(),
            last: vec![LaneAreaStep::default(); sites.len()],
            sites,
            scratch: Vec::new(),
        })
    }
}

impl MicroSim {
    /// Feeds every collector the vehicles as they stand now, at the end of
    /// the step that began at `step_start` s.
    pub(super) fn measure_lane_areas(&mut self, step_start: f64) {
        let dt = self.dt;
        let areas = &mut self.lane_area;
        for (k, site) in areas.sites.iter().enumerate() {
            areas.scratch.clear();
            let list = &self.lane_veh[site.lane as usize];
            // Lists are sorted by front position: skip those not yet at the start.
            let from = list.partition_point(|&v| {
                self.vehicles[v as usize].as_ref().expect("live").pos <= site.start
            });
            let seen = |offset: f64, veh: &super::vehicle::Vehicle| {
                let front = offset + veh.pos;
                E2Vehicle {
                    key: u64::from(veh.departure),
                    front,
                    // The Euler update moved it by speed · dt; a vehicle
                    // inserted in this step has not moved.
                    prev_front: if veh.depart == step_start {
                        front
                    } else {
                        front - veh.speed * dt
                    },
                    length: veh.length,
                    speed: veh.speed,
                }
            };
            for &v in &list[from..] {
                areas
                    .scratch
                    .push(seen(0.0, self.vehicles[v as usize].as_ref().expect("live")));
            }
            let lane_length = self.net.lanes[site.lane as usize].length;
            for &next in &site.successors {
                for &v in &self.lane_veh[next as usize] {
                    let veh = self.vehicles[v as usize].as_ref().expect("live");
                    if veh.pos < veh.length && veh.prev_lane == site.lane {
                        areas.scratch.push(seen(lane_length, veh));
                    }
                }
            }
            areas.last[k] = areas.collectors[k].step(&areas.scratch, dt);
        }
    }

    /// The last step's readings, starting collection on the first call.
    pub(super) fn last_lane_area_steps(&mut self) -> Vec<LaneAreaStep> {
        if !self.lane_area.enabled {
            self.lane_area.enabled = true;
            let step_start = self.time() - self.dt;
            self.measure_lane_areas(step_start);
        }
        self.lane_area.last.clone()
    }
}
