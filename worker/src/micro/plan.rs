//! Speed planning (SUMO's `planMove` and `finalizeSpeed`): every vehicle's
//! next speed from the state at the start of the step, before anyone moves.

use super::krauss::Krauss;
use super::network::NONE;
use super::vehicle::{uniform, Vehicle};
use super::MicroSim;

/// Vehicles further than this from their lane's end (beyond their braking
/// distance) ignore the junction ahead; it saves work on long lanes.
const LOOKAHEAD_SLACK: f64 = 20.0;

impl MicroSim {
    /// Plan every vehicle's next speed (SUMO's planMove + finalizeSpeed),
    /// from the positions and speeds at the start of the step.
    pub(super) fn plan(&mut self) {
        let dt = self.dt;
        if self.vnext.len() < self.vehicles.len() {
            self.vnext.resize(self.vehicles.len(), 0.0);
        }
        // Lane changes may have filled lanes that were empty.
        self.collect_active();
        for i in 0..self.active.len() {
            let lane = self.active[i] as usize;
            let n = self.lane_veh[lane].len();
            if n == 0 {
                continue;
            }
            let info = &self.net.lanes[lane];
            let length = info.length;
            let mut yield_back = self.yield_to[lane];
            for k in (0..n).rev() {
                let v = self.lane_veh[lane][k];
                let veh = self.vehicles[v as usize].as_ref().expect("live");
                let lane_max = self.lane_max(veh, lane as u32);
                let mut v_pos = veh.cf.max_next_speed(veh.speed, lane_max, dt);
                let dist = length - veh.pos;
                let last_edge = !info.internal && veh.route_idx + 1 >= veh.route_len;
                let horizon = veh.speed * veh.speed / (2.0 * veh.cf.decel)
                    + veh.speed * veh.cf.tau
                    + LOOKAHEAD_SLACK;
                if k + 1 < n {
                    let leader = self.vehicles[self.lane_veh[lane][k + 1] as usize]
                        .as_ref()
                        .expect("live");
                    let gap = leader.pos - leader.length - veh.pos - veh.min_gap;
                    v_pos = v_pos.min(veh.cf.follow_speed(
                        veh.speed,
                        gap,
                        leader.speed,
                        leader.cf.decel,
                        lane_max,
                        dt,
                    ));
                }
                if !last_edge && dist < horizon {
                    if info.internal && self.waits_inside(veh, dist) {
                        v_pos = v_pos.min(veh.cf.stop_speed(veh.speed, dist, lane_max, dt));
                    } else if !info.internal && self.must_stop(veh, dist) {
                        v_pos = v_pos.min(self.stop_speed_at(veh, veh.link, dist, lane_max));
                    } else {
                        v_pos =
                            v_pos.min(self.look_ahead(veh, lane as u32, dist, horizon, k + 1 == n));
                    }
                }
                if !last_edge && !info.internal && veh.link == NONE {
                    v_pos = v_pos.min(self.merge_pace(veh, dist, lane_max));
                }
                if veh.pos < yield_back {
                    let gap = yield_back - veh.pos - veh.min_gap;
                    if gap >= 0.0 && Krauss::brake_gap(veh.speed, veh.cf.decel, dt) <= gap {
                        v_pos = v_pos.min(veh.cf.stop_speed(veh.speed, gap, lane_max, dt));
                        yield_back = f64::NEG_INFINITY;
                    }
                }
                let mut rng = veh.rng;
                let u = uniform(&mut rng);
                let next = veh
                    .cf
                    .finalize_speed(veh.speed, v_pos, lane_max, veh.type_max, dt, u);
                self.vnext[v as usize] = next;
                self.vehicles[v as usize].as_mut().expect("live").rng = rng;
            }
        }
    }

    /// Speed bound from the lanes beyond the current one: their speed limits,
    /// their last vehicles and vehicles merging from other links into the
    /// same lane (both only for the lane's front vehicle; the others follow
    /// their leader on the lane). For the front vehicle it goes on past the
    /// link's arrival lane while that lane ends within `horizon`, through
    /// the links its route takes next, and stops at the first one it must
    /// not pass (SUMO's `planMoveInternal` walks its lanes ahead the same
    /// way): a junction behind a lane shorter than the braking distance
    /// (netgenerate's turning lanes leave pieces of 0.2 m) is seen in time.
    fn look_ahead(&self, veh: &Vehicle, lane: u32, dist: f64, horizon: f64, front: bool) -> f64 {
        let dt = self.dt;
        let mut link = &self.net.links[veh.link as usize];
        let info = &self.net.lanes[lane as usize];
        let mut k = if info.internal {
            veh.chain as usize + 1
        } else {
            0
        };
        let mut seen = dist;
        let mut bound = f64::INFINITY;
        // Route index of the edge `link` leaves from.
        let mut idx = veh.route_idx;
        loop {
            let next = link.lane_at(k);
            let next_max = self.lane_max(veh, next);
            bound = bound.min(veh.cf.free_speed(seen, next_max, dt));
            if front {
                if next == link.to_lane && idx == veh.route_idx {
                    bound = bound.min(self.merge_bound(veh, seen));
                }
                if let Some(&l) = self.lane_veh[next as usize].first() {
                    let leader = self.vehicles[l as usize].as_ref().expect("live");
                    let gap = seen + leader.pos - leader.length - veh.min_gap;
                    bound = bound.min(veh.cf.safe_follow_speed(
                        gap,
                        veh.speed,
                        leader.speed,
                        leader.cf.decel,
                        dt,
                    ));
                    break;
                }
            }
            let next_len = self.net.lanes[next as usize].length;
            if next == link.to_lane {
                idx += 1;
                if !front || seen + next_len > horizon || idx + 1 >= veh.route_len {
                    break;
                }
                // The arrival lane ends within the horizon: its own link.
                let on = self.choose_link_at(veh, next, idx);
                let at = seen + next_len;
                if on == NONE || self.must_stop_at(veh, on, at) {
                    bound = bound.min(self.stop_speed_at(veh, on, at, next_max));
                    break;
                }
                link = &self.net.links[on as usize];
                seen = at;
                k = 0;
                continue;
            }
            seen += next_len;
            if seen > horizon {
                break;
            }
            k += 1;
        }
        bound
    }
}
