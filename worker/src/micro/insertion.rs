//! Insertion (SUMO's `MSInsertionControl`): departures wait in per-edge
//! queues until their entry lane has room, then enter with a driver drawn
//! from their own random stream.

use common::model::{DepartLane, DepartPosMode, DepartSpeed};

use super::build::VehicleType;
use super::krauss::Krauss;
use super::network::NONE;
use super::routing::PRE_PERIOD_S;
use super::vehicle::{normal, splitmix, Vehicle};
use super::MicroSim;
use crate::backend::Simulation;

/// Speed-factor bounds relative to the type's mean, as SUMO's default
/// `normc(mean, dev, 0.2, 2)` distribution clips them.
const SPEED_FACTOR_MIN: f64 = 0.2;
const SPEED_FACTOR_MAX: f64 = 2.0;

impl MicroSim {
    /// Queue the departures due by `now`, then insert from every queue while
    /// the entry lane has room.
    pub(super) fn insert(&mut self, now: f64) {
        while let Some(d) = self.departures.get(self.next_departure) {
            if d.depart > now + 1e-9 {
                break;
            }
            let n = self.next_departure;
            let (start, _) = self.dep_route[n];
            let edge = self.routes[start as usize];
            if self.rerouting.is_some() {
                let (_, speed_factor) = self.driver(n as u32);
                if let Some(route) = self.route_trip(n as u32, speed_factor) {
                    self.dep_route[n] = route;
                }
            }
            if self.insert_queue[edge as usize].is_empty() {
                self.queued_edges.push(edge);
            }
            self.insert_queue[edge as usize].push_back(n as u32);
            self.next_departure += 1;
        }
        // As SUMO's `MSEdge::insertVehicle`: a vehicle that does not fit
        // blocks its lane for the rest of the step, not the edge; the
        // vehicles after it in the queue may still enter the other lanes.
        let mut i = 0;
        let mut failed: Vec<u32> = Vec::new();
        while i < self.queued_edges.len() {
            let edge = self.queued_edges[i];
            let n_lanes = self.net.edge_lanes[edge as usize].len();
            failed.clear();
            let mut k = 0;
            while k < self.insert_queue[edge as usize].len() && failed.len() < n_lanes {
                let d = self.insert_queue[edge as usize][k];
                match self.try_insert(d, now, &failed) {
                    Ok(()) => {
                        self.insert_queue[edge as usize].remove(k);
                    }
                    Err(lane) => {
                        failed.extend(lane);
                        k += 1;
                    }
                }
            }
            if self.insert_queue[edge as usize].is_empty() {
                self.queued_edges.remove(i);
            } else {
                i += 1;
            }
        }
    }

    /// Departure `d`'s driver: its random stream after the speed factor
    /// was drawn, and the speed factor.
    pub(super) fn driver(&self, d: u32) -> (u64, f64) {
        let VehicleType {
            speed_factor: sf_mean,
            speed_dev: sf_dev,
            ..
        } = self.types[self.dep_type[d as usize] as usize];
        let mut rng = self.seed ^ (d as u64).wrapping_mul(0xD1B5_4A32_D192_ED03);
        splitmix(&mut rng);
        let mut speed_factor = sf_mean;
        if sf_dev > 0.0 {
            let (lo, hi) = (SPEED_FACTOR_MIN * sf_mean, SPEED_FACTOR_MAX * sf_mean);
            speed_factor = (sf_mean + sf_dev * normal(&mut rng)).clamp(lo, hi);
        }
        // As in SUMO: a numeric departSpeed above the first edge's limit
        // times the drawn factor raises the factor, so that the vehicle
        // may depart at that speed.
        let item = self.departures[d as usize].item;
        if let (_, DepartSpeed::Value(v), _, _) = self.items[item] {
            let (start, _) = self.dep_route[d as usize];
            let edge = self.routes[start as usize] as usize;
            let limit = self.net.edge_lanes[edge]
                .iter()
                .map(|&l| self.net.lanes[l as usize].speed)
                .fold(0.0, f64::max);
            if limit > 0.0 {
                speed_factor = speed_factor.max(v / limit);
            }
        }
        (rng, speed_factor)
    }

    /// Inserts departure `d` if it fits on the lane it departs on; else
    /// `Err` with that lane, or `Err(None)` when the lane is one of `failed`
    /// (tried and full this step).
    fn try_insert(&mut self, d: u32, now: f64, failed: &[u32]) -> Result<(), Option<u32>> {
        let dep = &self.departures[d as usize];
        let item = dep.item;
        let intended = dep.depart;
        let (mut route_start, mut route_len) = self.dep_route[d as usize];
        let VehicleType {
            cf,
            length,
            min_gap,
            max_speed: type_max,
            ..
        } = self.types[self.dep_type[d as usize] as usize];
        let (depart_lane, depart_speed, depart_pos, mode) = self.items[item];
        let edge = self.routes[route_start as usize];
        let (rng, speed_factor) = self.driver(d);

        let lanes = &self.net.edge_lanes[edge as usize];
        let lane = match depart_lane {
            DepartLane::Index(i) => match lanes.get(i as usize) {
                Some(&l) => l,
                None => lanes[0],
            },
            DepartLane::Best => {
                // Lanes toward the next edge, the one with most room at its start.
                let room = |l: u32| -> f64 {
                    match self.lane_veh[l as usize].first() {
                        Some(&b) => {
                            let b = self.vehicles[b as usize].as_ref().expect("live");
                            b.pos - b.length
                        }
                        None => self.net.lanes[l as usize].length,
                    }
                };
                let mut best = NONE;
                let mut best_key = (f64::NEG_INFINITY, f64::NEG_INFINITY);
                for &l in lanes {
                    let li = &self.net.lanes[l as usize];
                    if !li.allows {
                        continue;
                    }
                    let reach = self.lane_reach(route_start, route_len, l, 0);
                    let key = (reach, room(l));
                    if best == NONE
                        || key.0 > best_key.0
                        || (key.0 == best_key.0 && key.1 > best_key.1)
                    {
                        best = l;
                        best_key = key;
                    }
                }
                if best == NONE {
                    lanes[0]
                } else {
                    best
                }
            }
        };
        if failed.contains(&lane) {
            return Err(None);
        }
        let lane_len = self.net.lanes[lane as usize].length;
        let lane_max = (self.net.lanes[lane as usize].speed * speed_factor).min(type_max);
        let base = depart_pos.max(length).min(lane_len);
        let fit = |pos: f64| self.insertion_speed(lane, pos, d, lane_max, depart_speed, mode);
        let found = match mode {
            DepartPosMode::Given => fit(base).map(|v| (base, v)),
            DepartPosMode::Random => {
                let pos = self.random_depart_pos(d, 0, lane_len, length);
                fit(pos).map(|v| (pos, v))
            }
            DepartPosMode::RandomFree => (0..10)
                .map(|k| self.random_depart_pos(d, k, lane_len, length))
                .find_map(|pos| fit(pos).map(|v| (pos, v)))
                .or_else(|| {
                    self.free_depart_positions(lane, base, d, lane_max)
                        .into_iter()
                        .find_map(|pos| fit(pos).map(|v| (pos, v)))
                }),
            DepartPosMode::Free => self
                .free_depart_positions(lane, base, d, lane_max)
                .into_iter()
                .find_map(|pos| fit(pos).map(|v| (pos, v))),
            DepartPosMode::Last => self
                .last_depart_pos(lane, d, lane_max)
                .and_then(|pos| fit(pos).map(|v| (pos, v))),
        };
        let Some((pos, speed)) = found else {
            return Err(Some(lane));
        };
        // SUMO routes a trip once more when it enters long after it was due.
        if now - intended > PRE_PERIOD_S + 1e-9 {
            if let Some(route) = self.route_trip(d, speed_factor) {
                (route_start, route_len) = route;
                self.dep_route[d as usize] = route;
            }
        }
        let mut veh = Vehicle {
            pos,
            speed,
            lane,
            link: NONE,
            chain: 0,
            prev_lane: NONE,
            route_start,
            route_len,
            route_idx: 0,
            cf,
            length,
            min_gap,
            type_max,
            speed_factor,
            rng,
            departure: d,
            depart: now,
            time_loss: 0.0,
            waiting_ms: 0,
            speed_gain: 0.0,
            reach: 0.0,
            reach_side: [f64::NEG_INFINITY; 2],
            reach_other: f64::NEG_INFINITY,
        };
        veh.link = self.choose_link(&veh, lane);
        if let Some(bound) = self.signal_bound(&veh) {
            if bound + 1e-9 < veh.speed {
                if matches!(depart_speed, DepartSpeed::Value(_)) {
                    // A given speed that cannot stop for the signal: not now.
                    return Err(Some(lane));
                }
                veh.speed = bound;
            }
        }
        let brutto = veh.brutto();
        let slot = match self.free_slots.pop() {
            Some(s) => {
                self.vehicles[s as usize] = Some(veh);
                s
            }
            None => {
                self.vehicles.push(Some(veh));
                self.vnext.push(0.0);
                (self.vehicles.len() - 1) as u32
            }
        };
        self.place_on_lane(slot, lane, pos);
        self.lane_brutto[lane as usize] += brutto;
        self.update_reaches(slot);
        self.inserted += 1;
        Ok(())
    }

    /// The fastest a vehicle about to enter (`veh`, on its lane, link
    /// chosen) may go to stop for the first signal within its braking
    /// distance that does not let it pass, along its route through the
    /// junctions ahead (a lane of a metre before a red light included);
    /// `None` when none holds it. SUMO's `MSLane::isInsertionSuccess` walks
    /// the lanes ahead the same way and lowers a `max` departure speed to
    /// what stops in time (a given one fails).
    fn signal_bound(&self, veh: &Vehicle) -> Option<f64> {
        let dt = self.dt;
        let reach = Krauss::brake_gap(veh.speed, veh.cf.decel, dt);
        let mut seen = self.net.lanes[veh.lane as usize].length - veh.pos;
        let mut link_k = veh.link;
        let mut idx = veh.route_idx;
        for _ in 0..8 {
            if link_k == NONE || seen > reach {
                return None;
            }
            let link = &self.net.links[link_k as usize];
            if !self.signal_lets_go(veh, link, seen) {
                return Some(veh.cf.safe_stop_speed(seen.max(0.0), 0.0, dt));
            }
            seen += (0..link.n_via as usize)
                .map(|k| self.net.lanes[link.lane_at(k) as usize].length)
                .sum::<f64>()
                + self.net.lanes[link.to_lane as usize].length;
            idx += 1;
            if idx + 1 >= veh.route_len {
                return None;
            }
            link_k = self.choose_link_at(veh, link.to_lane, idx);
        }
        None
    }

    /// The speed departure `d` enters `lane` with, its front at `pos`, or
    /// `None` when it does not fit there now: the leader's back and the
    /// follower's front must leave the vehicles' minimum gaps, and away from
    /// the lane start (SUMO's `free`, `random`, `last`) the follower's
    /// secure gap too, so that nobody behind has to brake hard.
    fn insertion_speed(
        &self,
        lane: u32,
        pos: f64,
        d: u32,
        lane_max: f64,
        depart_speed: DepartSpeed,
        mode: DepartPosMode,
    ) -> Option<f64> {
        let VehicleType {
            cf,
            length,
            min_gap,
            ..
        } = self.types[self.dep_type[d as usize] as usize];
        let list = &self.lane_veh[lane as usize];
        let at =
            list.partition_point(|&x| self.vehicles[x as usize].as_ref().expect("live").pos < pos);
        let mut safe = lane_max;
        if let Some(&l) = list.get(at) {
            let leader = self.vehicles[l as usize].as_ref().expect("live");
            let gap = leader.pos - leader.length - pos - min_gap;
            if gap < 0.0 {
                return None;
            }
            safe = safe.min(cf.safe_follow_speed(gap, 0.0, leader.speed, leader.cf.decel, self.dt));
        } else if mode == DepartPosMode::Last && list.is_empty() {
            // At the lane's end: able to stop at it, whatever the signal.
            safe = safe.min(cf.safe_stop_speed(
                self.net.lanes[lane as usize].length - pos,
                0.0,
                self.dt,
            ));
        }
        let speed = match depart_speed {
            DepartSpeed::Zero => 0.0,
            DepartSpeed::Max => safe,
            DepartSpeed::Avg if list.is_empty() => safe,
            DepartSpeed::Avg => {
                let sum: f64 = list
                    .iter()
                    .map(|&x| self.vehicles[x as usize].as_ref().expect("live").speed)
                    .sum();
                safe.min(sum / list.len() as f64)
            }
            DepartSpeed::Value(v) => {
                if v > safe + 1e-9 {
                    return None;
                }
                v.min(lane_max)
            }
        };
        if at > 0 {
            let follower = self.vehicles[list[at - 1] as usize].as_ref().expect("live");
            let mut need = follower.min_gap;
            if mode != DepartPosMode::Given {
                need += secure_gap(&follower.cf, follower.speed, speed, cf.decel, self.dt);
            }
            if pos - length - follower.pos < need {
                return None;
            }
        }
        Some(speed)
    }

    /// A uniform position on a lane of length `lane_len` for the `k`-th
    /// draw of departure `d` at this step (SUMO draws again at every
    /// attempt), no nearer the lane start than the vehicle is long.
    fn random_depart_pos(&self, d: u32, k: u64, lane_len: f64, length: f64) -> f64 {
        let mut h = self.seed
            ^ (d as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15)
            ^ self.steps.wrapping_mul(0xC2B2_AE3D_27D4_EB4F)
            ^ k.wrapping_mul(0x1656_67B1_9E37_79F9);
        let u = (splitmix(&mut h) >> 11) as f64 / (1u64 << 53) as f64;
        (u * lane_len).max(length.min(lane_len))
    }

    /// SUMO's `free` candidates on `lane` (`MSLane::freeInsertion`): the
    /// lane start (`base`) behind the last vehicle, then just ahead of each
    /// vehicle at its secure gap, upstream to downstream.
    fn free_depart_positions(&self, lane: u32, base: f64, d: u32, lane_max: f64) -> Vec<f64> {
        let length = self.types[self.dep_type[d as usize] as usize].length;
        let decel = self.types[self.dep_type[d as usize] as usize].cf.decel;
        let lane_len = self.net.lanes[lane as usize].length;
        let mut out = vec![base];
        for &f in &self.lane_veh[lane as usize] {
            let f = self.vehicles[f as usize].as_ref().expect("live");
            let speed = lane_max.min(f.speed.max(0.0));
            let pos = f.pos
                + f.min_gap
                + secure_gap(&f.cf, f.speed, speed, decel, self.dt)
                + length
                + 0.1;
            if pos <= lane_len {
                out.push(pos);
            }
        }
        out
    }

    /// SUMO's `last` position on `lane` (`MSLane::lastInsertion`): behind
    /// the lane's last vehicle at the secure gap for entering at `lane_max`,
    /// or the lane's end when it is empty; `None` when the last vehicle
    /// leaves no room.
    fn last_depart_pos(&self, lane: u32, d: u32, lane_max: f64) -> Option<f64> {
        let VehicleType {
            cf,
            length,
            min_gap,
            ..
        } = self.types[self.dep_type[d as usize] as usize];
        let lane_len = self.net.lanes[lane as usize].length;
        let end = (lane_len - 0.1).max(length.min(lane_len));
        let Some(&last) = self.lane_veh[lane as usize].first() else {
            return Some(end);
        };
        let last = self.vehicles[last as usize].as_ref().expect("live");
        let back = last.pos - last.length;
        let need = secure_gap(&cf, lane_max, last.speed, last.cf.decel, self.dt) + min_gap + 0.1;
        (back >= need).then(|| (back - need).min(end).max(length.min(lane_len)))
    }

    /// Departures due (intended depart before now) that were never inserted.
    pub(super) fn waiting(&self) -> u64 {
        let now = self.time();
        let due = self.departures.partition_point(|d| d.depart < now - 1e-9) as u64;
        due.saturating_sub(self.inserted)
    }
}

/// SUMO's secure gap for Krauss (`MSCFModel::getSecureGap`): the distance a
/// follower at `speed` needs behind a leader at `leader_speed` braking with
/// `leader_decel`, so that it can always stop in time.
fn secure_gap(cf: &Krauss, speed: f64, leader_speed: f64, leader_decel: f64, dt: f64) -> f64 {
    let own = Krauss::brake_gap(speed, cf.decel, dt) + speed * cf.tau;
    (own - Krauss::brake_gap(leader_speed, leader_decel, dt)).max(0.0)
}
