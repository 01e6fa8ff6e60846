//! Per-lane and per-edge traffic of a run, counted as SUMO's `laneData` and
//! `edgeData` count it (`common::sumo::meandata`), for setting the engine
//! beside SUMO edge by edge. The step loop records it only once
//! [`MicroSim::record_traffic`] asked for it (then [`MicroSim::record_edge_data`]
//! after each step, one pass over the vehicles; `Simulation::traffic`
//! returns the figures); otherwise nothing in the step loop touches it.

use common::model::Net;
use common::sumo::meandata::{MeanData, Traffic};

use super::vehicle::HALTING_SPEED;
use super::MicroSim;
use crate::backend::Simulation;

/// Not seen on the network yet.
const UNSEEN: u32 = u32::MAX;
/// Off the network, teleporting: SUMO counts a teleport in as neither
/// entered nor departed.
const TELEPORTED: u32 = u32::MAX - 1;

/// The accumulated traffic of one run, per lane (indexed like `Net::lanes`).
#[derive(Debug, Clone)]
pub struct EdgeData {
    lanes: Vec<Traffic>,
    /// Per departure, the lane it was on after the previous recorded step.
    last_lane: Vec<u32>,
    begin: f64,
    last_time: f64,
}

impl EdgeData {
    /// An empty accumulator for `sim`'s run, from its current time on.
    pub fn new(sim: &MicroSim) -> EdgeData {
        EdgeData {
            lanes: vec![Traffic::default(); sim.net.lanes.len()],
            last_lane: vec![UNSEEN; sim.departures.len()],
            begin: sim.time(),
            last_time: sim.time(),
        }
    }

    /// The figures per lane and per edge (ids from `net`, the network the
    /// run was built from); lanes and edges nobody used are left out, as
    /// SUMO leaves out their attributes.
    pub fn mean_data(&self, net: &Net) -> MeanData {
        let mut out = MeanData {
            period_s: self.last_time - self.begin,
            ..MeanData::default()
        };
        for (l, t) in self.lanes.iter().enumerate() {
            if *t == Traffic::default() {
                continue;
            }
            let lane = &net.lanes[l];
            out.lanes.insert(lane.id.clone(), *t);
            out.edges
                .entry(net.edges[lane.edge].id.clone())
                .or_default()
                .add(t);
        }
        out
    }
}

impl MicroSim {
    /// Adds the step just taken to `acc`: every vehicle on a lane adds the
    /// step length to its lane's vehicle-seconds (and to its standing
    /// seconds below 0.1 m/s, and its time loss against its own maximum
    /// speed there); a vehicle seen for the first time counts as departed
    /// on its lane, one seen on a lane of another edge than before as
    /// entered (a lane change within an edge enters nothing).
    pub fn record_edge_data(&self, acc: &mut EdgeData) {
        let dt = self.dt;
        acc.last_time = self.time();
        for t in &self.transfer {
            let veh = self.vehicles[t.slot as usize].as_ref().expect("live");
            acc.last_lane[veh.departure as usize] = TELEPORTED;
        }
        for (lane, list) in self.lane_veh.iter().enumerate() {
            for &v in list {
                let veh = self.vehicles[v as usize]
                    .as_ref()
                    .expect("listed slot is live");
                let t = &mut acc.lanes[lane];
                let prev = &mut acc.last_lane[veh.departure as usize];
                match *prev {
                    UNSEEN => t.departed += 1.0,
                    TELEPORTED => {}
                    p if p as usize == lane => {}
                    p if self.net.lanes[p as usize].edge == self.net.lanes[lane].edge => {}
                    _ => t.entered += 1.0,
                }
                *prev = lane as u32;
                t.sampled_s += dt;
                if veh.speed < HALTING_SPEED {
                    t.waiting_s += dt;
                }
                let max = self.lane_max(veh, lane as u32);
                if max > 0.0 {
                    t.time_loss_s += dt * (max - veh.speed).max(0.0) / max;
                }
            }
        }
    }
}
