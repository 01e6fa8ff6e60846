//! Teleporting (SUMO's `--time-to-teleport` and `MSVehicleTransfer`): a
//! vehicle that has stood at the front of its lane for longer than the
//! scenario's time-to-teleport leaves the lane, travels along its route
//! off the network, and comes back on the first edge ahead with room for it;
//! a vehicle whose route ends first arrives. Without it a gridlock would hold
//! its vehicles for the rest of the run, as SUMO's `-1` does.

use super::krauss::Krauss;
use super::network::NONE;
use super::vehicle::POSITION_EPS;
use super::MicroSim;

/// SUMO's `MSVehicleTransfer::TeleportMinSpeed`: the slowest a teleporting
/// vehicle travels off the network, in m/s.
const TELEPORT_MIN_SPEED: f64 = 1.0;

/// A vehicle off the network between its teleport and its return.
#[derive(Debug, Clone, Copy)]
pub(super) struct Transfer {
    /// Vehicle slot; the vehicle's `route_idx` is the edge it tries to enter.
    pub(super) slot: u32,
    /// When it goes on to the next edge if it has found no room by then
    /// (ms); `None` until its first try.
    pub(super) proceed_ms: Option<i64>,
}

impl MicroSim {
    /// Teleports the front vehicle of every lane that has stood longer than
    /// the time-to-teleport (SUMO's check at the end of `executeMovements`):
    /// it leaves its lane and goes into the transfer, or arrives when its
    /// route ends on the edge it stands on.
    pub(super) fn teleport_stuck(&mut self, arrival_time: f64) {
        let Some(limit) = self.teleport_after_ms else {
            return;
        };
        for i in 0..self.active.len() {
            let lane = self.active[i] as usize;
            let Some(&v) = self.lane_veh[lane].last() else {
                continue;
            };
            let veh = self.vehicles[v as usize].as_ref().expect("live");
            if veh.waiting_ms <= limit {
                continue;
            }
            let brutto = veh.brutto();
            let info = &self.net.lanes[lane];
            if info.internal {
                // Its length counted as heading to the link's arrival lane.
                let to = self.net.links[veh.link as usize].to_lane;
                self.incoming_brutto[to as usize] -= brutto;
            }
            let last_edge = !info.internal && veh.route_idx + 1 >= veh.route_len;
            self.lane_veh[lane].pop();
            self.note_removal(lane);
            self.lane_brutto[lane] -= brutto;
            self.teleports += 1;
            if last_edge {
                self.arrive(v, arrival_time);
                continue;
            }
            let veh = self.vehicles[v as usize].as_mut().expect("live");
            veh.route_idx += 1;
            veh.lane = NONE;
            veh.link = NONE;
            veh.prev_lane = NONE;
            veh.chain = 0;
            veh.speed = 0.0;
            let departure = veh.departure;
            let at = self
                .transfer
                .partition_point(|t| t.slot_order(&self.vehicles) < departure);
            self.transfer.insert(
                at,
                Transfer {
                    slot: v,
                    proceed_ms: None,
                },
            );
        }
    }

    /// SUMO's `MSVehicleTransfer::checkInsertions`: every teleporting
    /// vehicle, in departure order, tries to come back on the edge it has
    /// reached; one that finds no room goes on to the next edge after the
    /// time it would take to drive the edge (at least 1 m/s), and arrives
    /// when its route ends.
    pub(super) fn place_teleported(&mut self, now_ms: i64) {
        let arrival_time = (now_ms + self.dt_ms) as f64 / 1000.0;
        let mut i = 0;
        while i < self.transfer.len() {
            let Transfer { slot, proceed_ms } = self.transfer[i];
            let veh = self.vehicles[slot as usize].as_ref().expect("live");
            let edge = self.routes[(veh.route_start + veh.route_idx) as usize];
            if self.try_place(slot, edge) {
                self.transfer.remove(i);
                continue;
            }
            let travel_ms = self.edge_travel_ms(edge);
            match proceed_ms {
                None => self.transfer[i].proceed_ms = Some(now_ms + travel_ms),
                Some(t) if t < now_ms => {
                    let veh = self.vehicles[slot as usize].as_mut().expect("live");
                    if veh.route_idx + 1 >= veh.route_len {
                        self.transfer.remove(i);
                        self.arrive(slot, arrival_time);
                        continue;
                    }
                    veh.route_idx += 1;
                    self.transfer[i].proceed_ms = Some(now_ms + travel_ms);
                }
                Some(_) => {}
            }
            i += 1;
        }
    }

    /// SUMO's `getCurrentTravelTime(TeleportMinSpeed)`: the edge's length
    /// over the mean speed on it (its speed limit when empty), in ms.
    fn edge_travel_ms(&self, edge: u32) -> i64 {
        let lanes = &self.net.edge_lanes[edge as usize];
        let length = self.net.lanes[lanes[0] as usize].length;
        let (mut sum, mut n) = (0.0, 0usize);
        for &l in lanes {
            for &v in &self.lane_veh[l as usize] {
                sum += self.vehicles[v as usize].as_ref().expect("live").speed;
                n += 1;
            }
        }
        let mean = if n > 0 {
            sum / n as f64
        } else {
            self.net.lanes[lanes[0] as usize].speed
        };
        (length / mean.max(TELEPORT_MIN_SPEED) * 1000.0).round() as i64
    }

    /// Puts teleporting vehicle `v` back on `edge` if it has room (SUMO's
    /// `getFreeLane` and `freeInsertion`): on the lane toward its next edge
    /// with the most room at its start, in the first gap from the back where
    /// neither it nor the vehicle behind it would have to brake harder than
    /// it can.
    fn try_place(&mut self, v: u32, edge: u32) -> bool {
        let veh = self.vehicles[v as usize].as_ref().expect("live");
        let next = (veh.route_idx + 1 < veh.route_len)
            .then(|| self.routes[(veh.route_start + veh.route_idx + 1) as usize]);
        let mut lane = NONE;
        let mut most_room = f64::NEG_INFINITY;
        for &l in &self.net.edge_lanes[edge as usize] {
            let info = &self.net.lanes[l as usize];
            if !info.allows || next.is_some_and(|n| !self.net.leads_to(l, n)) {
                continue;
            }
            let room = match self.lane_veh[l as usize].first() {
                Some(&b) => self.vehicles[b as usize].as_ref().expect("live").pos,
                None => info.length,
            };
            if room > most_room {
                most_room = room;
                lane = l;
            }
        }
        if lane == NONE {
            return false;
        }
        let Some((pos, speed)) = self.free_position(v, lane, next.is_none()) else {
            return false;
        };
        let brutto = veh.brutto();
        let veh = self.vehicles[v as usize].as_mut().expect("live");
        veh.lane = lane;
        veh.pos = pos;
        veh.speed = speed;
        veh.waiting_ms = 0;
        veh.speed_gain = 0.0;
        let veh = self.vehicles[v as usize].as_ref().expect("live");
        let link = self.choose_link(veh, lane);
        self.vehicles[v as usize].as_mut().expect("live").link = link;
        self.place_on_lane(v, lane, pos);
        self.lane_brutto[lane as usize] += brutto;
        self.update_reaches(v);
        true
    }

    /// Where on `lane` vehicle `v` fits, and how fast it may start there:
    /// fully on the lane, behind the lane's last vehicle, else in the first
    /// gap ahead of it; `None` when no gap is long enough.
    fn free_position(&self, v: u32, lane: u32, last_edge: bool) -> Option<(f64, f64)> {
        let dt = self.dt;
        let veh = self.vehicles[v as usize].as_ref().expect("live");
        let info = &self.net.lanes[lane as usize];
        let max_speed = self.lane_max(veh, lane);
        let min_pos = veh.length.min(info.length);
        let list = &self.lane_veh[lane as usize];
        // Behind every vehicle of the lane, then behind each vehicle in turn.
        for k in 0..=list.len() {
            let pos = match k {
                0 => min_pos,
                _ => {
                    let f = self.vehicles[list[k - 1] as usize].as_ref().expect("live");
                    let behind = Krauss::brake_gap(f.speed, f.cf.decel, dt);
                    (f.pos + f.min_gap + behind + veh.length + POSITION_EPS).max(min_pos)
                }
            };
            if pos > info.length {
                return None;
            }
            let speed = match list.get(k) {
                Some(&l) => {
                    let leader = self.vehicles[l as usize].as_ref().expect("live");
                    let gap = leader.pos - leader.length - pos - veh.min_gap;
                    if gap < 0.0 {
                        continue;
                    }
                    let safe =
                        veh.cf
                            .safe_follow_speed(gap, 0.0, leader.speed, leader.cf.decel, dt);
                    max_speed.min(leader.speed).min(safe)
                }
                // Able to stop at the lane's end.
                None if !last_edge => {
                    max_speed.min(veh.cf.safe_stop_speed(info.length - pos, dt, dt))
                }
                None => max_speed,
            };
            if k == 0 && !self.rear_gap_free(lane, pos - veh.length) {
                continue;
            }
            return Some((pos, speed));
        }
        None
    }

    /// Whether no vehicle about to enter `lane` from a junction would run
    /// into a back at `back` (SUMO's `getMissingRearGap`): each link into the
    /// lane whose nearest vehicle goes on must leave it room to brake.
    fn rear_gap_free(&self, lane: u32, back: f64) -> bool {
        let info = &self.net.lanes[lane as usize];
        if info.internal {
            return true;
        }
        for &f in &self.net.feeders[info.feeders_start as usize..info.feeders_end as usize] {
            if let Some((dist, other)) = self.merge_candidate(f) {
                let gap = dist + back - other.min_gap;
                if gap < Krauss::brake_gap(other.speed, other.cf.decel, self.dt) {
                    return false;
                }
            }
        }
        true
    }
}

impl Transfer {
    /// The departure index of the vehicle: transfers are kept in this order.
    fn slot_order(&self, vehicles: &[Option<super::vehicle::Vehicle>]) -> u32 {
        vehicles[self.slot as usize]
            .as_ref()
            .expect("teleporting vehicle is live")
            .departure
    }
}
