//! Movement (SUMO's `executeMove`): vehicles drive their planned speeds,
//! pass detectors, cross lane ends onto the next lanes of their links, and
//! arrive.

use super::network::NONE;
use super::vehicle::HALTING_SPEED;
use super::MicroSim;

/// One detector's counts since the last interval was taken.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct DetectorAcc {
    pub(super) count: u32,
    pub(super) speed_sum: f64,
    pub(super) occupied: f64,
}

impl MicroSim {
    /// Apply the planned speeds: move, account, pass detectors, change lanes
    /// at lane ends, arrive.
    pub(super) fn execute(&mut self) {
        let dt = self.dt;
        let dt_ms = self.dt_ms;
        let arrival_time = (self.begin_ms + (self.steps as i64 + 1) * self.dt_ms) as f64 / 1000.0;
        for i in 0..self.active.len() {
            let lane = self.active[i] as usize;
            let n = self.lane_veh[lane].len();
            if n == 0 {
                continue;
            }
            let (ds, de) = (
                self.net.lanes[lane].dets_start as usize,
                self.net.lanes[lane].dets_end as usize,
            );
            let lane_speed = self.net.lanes[lane].speed;
            for k in 0..n {
                let v = self.lane_veh[lane][k];
                let speed = self.vnext[v as usize];
                let veh = self.vehicles[v as usize].as_mut().expect("live");
                let old = veh.pos;
                veh.speed = speed;
                veh.pos += speed * dt;
                if speed <= HALTING_SPEED {
                    veh.waiting_ms += dt_ms;
                } else {
                    veh.waiting_ms = 0;
                }
                let vmax = (lane_speed * veh.speed_factor).min(veh.type_max);
                if vmax > 0.0 {
                    veh.time_loss += dt * (vmax - speed) / vmax;
                }
                let new = veh.pos;
                for &d in &self.net.lane_dets[ds..de] {
                    let p = self.net.det_pos[d as usize];
                    if old < p && p <= new {
                        let acc = &mut self.detectors[d as usize];
                        acc.count += 1;
                        acc.speed_sum += speed;
                    }
                }
            }
            self.vehicle_steps += n as u64;
        }
        // Lane ends: the vehicles past their lane's end are the last ones of its list.
        // A vehicle that stopped with its front on the end (a stop line) has
        // not passed it.
        for i in 0..self.active.len() {
            let lane = self.active[i] as usize;
            while let Some(&v) = self.lane_veh[lane].last() {
                let length = self.net.lanes[lane].length;
                let veh = self.vehicles[v as usize].as_ref().expect("live");
                if veh.pos < length || (veh.pos == length && veh.speed == 0.0) {
                    break;
                }
                let brutto = veh.brutto();
                self.lane_veh[lane].pop();
                self.note_removal(lane);
                self.lane_brutto[lane] -= brutto;
                self.leave_lane(v, lane as u32, arrival_time);
            }
        }
        self.collect_active();
        if self.teleport_after_ms.is_some() {
            self.teleport_stuck(arrival_time);
        }
        // Occupancy: bodies over detector positions at the end of the step.
        for i in 0..self.active.len() {
            let lane = self.active[i] as usize;
            let info = &self.net.lanes[lane];
            for &v in &self.lane_veh[lane] {
                let veh = self.vehicles[v as usize].as_ref().expect("live");
                for &d in &self.net.lane_dets[info.dets_start as usize..info.dets_end as usize] {
                    let p = self.net.det_pos[d as usize];
                    if veh.pos - veh.length <= p && p <= veh.pos {
                        self.detectors[d as usize].occupied += dt;
                    }
                }
                if veh.pos < veh.length && veh.prev_lane != NONE {
                    let prev = &self.net.lanes[veh.prev_lane as usize];
                    let back = prev.length - (veh.length - veh.pos);
                    for &d in &self.net.lane_dets[prev.dets_start as usize..prev.dets_end as usize]
                    {
                        if back <= self.net.det_pos[d as usize] {
                            self.detectors[d as usize].occupied += dt;
                        }
                    }
                }
            }
        }
    }

    /// Vehicle `v`, already off every lane, arrives at `arrival_time`.
    pub(super) fn arrive(&mut self, v: u32, arrival_time: f64) {
        let veh = self.vehicles[v as usize].take().expect("live");
        self.free_slots.push(v);
        self.arrived += 1;
        let intended = self.departures[veh.departure as usize].depart;
        self.sum_duration += arrival_time - veh.depart;
        self.sum_delay_arrived += veh.time_loss + (veh.depart - intended);
    }

    /// Vehicle `v` has passed the end of `lane`: arrive, or move it onto the
    /// next lane(s) of its link.
    fn leave_lane(&mut self, v: u32, lane: u32, arrival_time: f64) {
        let mut lane = lane;
        loop {
            let info = &self.net.lanes[lane as usize];
            let veh = self.vehicles[v as usize].as_ref().expect("live");
            if !info.internal && (veh.route_idx + 1 >= veh.route_len || veh.link == NONE) {
                // Last edge (a vehicle without a link was stopped by `must_stop`
                // unless it is on its last edge).
                self.arrive(v, arrival_time);
                return;
            }
            let link = self.net.links[veh.link as usize];
            let brutto = veh.brutto();
            let (next, chain) = if info.internal {
                let c = veh.chain as usize + 1;
                (link.lane_at(c), c as u8)
            } else {
                match self.signal(&link) {
                    b'r' | b'u' => self.crossings.red += 1,
                    b's' => self.crossings.after_stop += 1,
                    b'y' | b'Y' => self.crossings.yellow += 1,
                    _ if link.tl == NONE => self.crossings.uncontrolled += 1,
                    _ => self.crossings.green += 1,
                }
                if link.n_via > 0 {
                    self.incoming_brutto[link.to_lane as usize] += brutto;
                }
                (link.lane_at(0), 0)
            };
            let arrives_normal = next == link.to_lane;
            if arrives_normal && link.n_via > 0 {
                self.incoming_brutto[next as usize] -= brutto;
            }
            let length = info.length;
            let veh = self.vehicles[v as usize].as_mut().expect("live");
            veh.pos -= length;
            veh.prev_lane = lane;
            veh.lane = next;
            veh.chain = chain;
            let pos = veh.pos;
            let speed = veh.speed;
            if arrives_normal {
                veh.route_idx += 1;
                let veh = self.vehicles[v as usize].as_ref().expect("live");
                let new_link = self.choose_link(veh, next);
                self.vehicles[v as usize].as_mut().expect("live").link = new_link;
                self.update_reaches(v);
            }
            let ni = &self.net.lanes[next as usize];
            for &d in &self.net.lane_dets[ni.dets_start as usize..ni.dets_end as usize] {
                if self.net.det_pos[d as usize] <= pos {
                    let acc = &mut self.detectors[d as usize];
                    acc.count += 1;
                    acc.speed_sum += speed;
                }
            }
            if pos >= ni.length {
                lane = next;
                continue;
            }
            self.place_on_lane(v, next, pos);
            self.lane_brutto[next as usize] += brutto;
            return;
        }
    }
}
