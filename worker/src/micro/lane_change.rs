//! Lane changing (after SUMO's LC2013): strategic changes toward a lane that
//! leads on along the route, speed-gain changes past a blocked lane, and the
//! cooperative gaps vehicles leave for those that must change.

use super::network::NONE;
use super::vehicle::Vehicle;
use super::MicroSim;

/// A vehicle on a wrong lane this close to the lane's end asks the vehicles
/// behind it on the target lane to leave a gap (SUMO's cooperative lane
/// changing, simplified).
const COURTESY_DISTANCE: f64 = 150.0;

/// A follower on the main flow is asked to help a vehicle in from an
/// acceleration lane only if a second of its full deceleration leaves it at
/// this share of the ramp's speed limit or faster (SUMO's LC2013:
/// `onRampThreshold`, 0.8 of the limit with the default parameters).
const ONRAMP_SPEED_FACTOR: f64 = 0.8;

/// Speed-gain lane changing (after SUMO's LC2013): a vehicle accumulates
/// the relative speed it would gain on a neighbouring lane, `dt · gain`, and
/// changes once the sum passes this threshold (in seconds of full gain); the
/// sum halves every second without a gain. It lets vehicles pass a lane
/// blocked by a vehicle waiting for another movement's green.
const SPEED_GAIN_THRESHOLD: f64 = 0.2;
const SPEED_GAIN_DECAY_PER_S: f64 = 0.5;
/// Relative gains below this are noise, not a reason to change.
const SPEED_GAIN_MIN: f64 = 0.05;
/// Gains are relative to the faster lane's speed but never to less than
/// this (m/s), so creeping queues do not swap lanes over centimetres.
const SPEED_GAIN_NORM_MIN: f64 = 10.0;

/// A vehicle whose lane sequence ends within this distance (m) ahead moves
/// toward a lane that goes on further, before it has to stop at the end.
const STRATEGIC_DISTANCE: f64 = 150.0;

impl MicroSim {
    /// Vehicles on a lane without a link to their next edge move one lane
    /// toward a lane that has one, when the gaps on the target lane allow.
    pub(super) fn change_lanes(&mut self) {
        self.yield_to
            .iter_mut()
            .for_each(|y| *y = f64::NEG_INFINITY);
        let mut todo = std::mem::take(&mut self.scratch);
        todo.clear();
        let mut gain = std::mem::take(&mut self.scratch_gain);
        gain.clear();
        self.collect_active();
        for &lane in &self.active {
            if self.net.lanes[lane as usize].internal {
                continue;
            }
            let multi = self.net.edge_lanes[self.net.lanes[lane as usize].edge as usize].len() > 1;
            for &v in &self.lane_veh[lane as usize] {
                let veh = self.vehicles[v as usize].as_ref().expect("live");
                if veh.route_idx + 1 >= veh.route_len {
                    continue;
                }
                if veh.link == NONE {
                    todo.push(v);
                } else if multi {
                    // `speed_gain_change` hands over to a strategic change
                    // when the lane ends for the vehicle soon.
                    gain.push(v);
                }
            }
        }
        for &v in &todo {
            let veh = self.vehicles[v as usize].as_ref().expect("live");
            if veh.link != NONE {
                // Already moved by a swap this step.
                continue;
            }
            let lane = veh.lane;
            let Some(target) = self.wanted_lane(veh) else {
                continue;
            };
            if self.gap_allows(veh, target) {
                self.move_to_lane(v, target);
                continue;
            }
            let length = self.net.lanes[lane as usize].length;
            let standing_at_end = |x: &Vehicle, len: f64| x.speed < 0.1 && len - x.pos < 1.0;
            // Two vehicles standing side by side at the lane ends, each
            // needing the other's lane, swap places.
            if self.lane_veh[lane as usize].last() == Some(&v) && standing_at_end(veh, length) {
                if let Some(&w) = self.lane_veh[target as usize].last() {
                    let other = self.vehicles[w as usize].as_ref().expect("live");
                    let t_len = self.net.lanes[target as usize].length;
                    if other.link == NONE
                        && standing_at_end(other, t_len)
                        && self.wanted_lane(other) == Some(lane)
                        && self.swap_fits(v, w)
                    {
                        self.move_to_lane(v, target);
                        self.move_to_lane(w, lane);
                        continue;
                    }
                }
            }
            self.ask_for_gap(v, target);
        }
        self.scratch = todo;
        for &v in &gain {
            self.speed_gain_change(v);
        }
        self.scratch_gain = gain;
    }

    /// Near its lane's end, a vehicle that must change onto `target` asks the
    /// vehicles behind it there to leave a gap. From an on-ramp's
    /// acceleration lane it does not ask a follower that would have to fall
    /// below `ONRAMP_SPEED_FACTOR` of the ramp's limit to help within a
    /// second of its full deceleration: the main flow keeps going, and the
    /// vehicle waits for a gap in it (SUMO's `MSLCM_LC2013::informFollower`,
    /// "prevent vehicles on an on ramp stopping the main flow").
    fn ask_for_gap(&mut self, v: u32, target: u32) {
        let veh = self.vehicles[v as usize].as_ref().expect("live");
        let info = &self.net.lanes[veh.lane as usize];
        if info.length - veh.pos >= COURTESY_DISTANCE {
            return;
        }
        if info.acceleration && self.net.lanes[target as usize].index > info.index {
            let at = self.behind(target, veh.pos);
            if let Some(&f) = at
                .checked_sub(1)
                .map(|i| &self.lane_veh[target as usize][i])
            {
                let follower = self.vehicles[f as usize].as_ref().expect("live");
                if follower.speed - follower.cf.decel < ONRAMP_SPEED_FACTOR * info.speed {
                    return;
                }
            }
        }
        let back = veh.pos - veh.length;
        let y = &mut self.yield_to[target as usize];
        *y = y.max(back);
    }

    /// How many vehicles on `lane` are behind position `pos` (their fronts
    /// short of it): the index in `lane_veh` where a vehicle at `pos` would
    /// stand, its follower just before it and its leader at it.
    fn behind(&self, lane: u32, pos: f64) -> usize {
        self.lane_veh[lane as usize]
            .partition_point(|&x| self.vehicles[x as usize].as_ref().expect("live").pos < pos)
    }

    /// Speed bound for a vehicle that must change lanes (no link from its
    /// lane to its next edge) within `COURTESY_DISTANCE` of its lane's end:
    /// it keeps behind the vehicle ahead of it on the lane it must change
    /// onto instead of driving past that lane's queue to its own lane's end,
    /// where no gap opens (SUMO's LC2013 follows the blocking leader on the
    /// target lane when a change is urgent). Beside that vehicle it falls
    /// back behind it, so that it can change into the gap behind it.
    pub(super) fn merge_pace(&self, veh: &Vehicle, dist: f64, lane_max: f64) -> f64 {
        if veh.link != NONE || dist > COURTESY_DISTANCE {
            return f64::INFINITY;
        }
        let Some(target) = self.wanted_lane(veh) else {
            return f64::INFINITY;
        };
        let list = &self.lane_veh[target as usize];
        let at = list
            .partition_point(|&x| self.vehicles[x as usize].as_ref().expect("live").pos <= veh.pos);
        let Some(&l) = list.get(at) else {
            return f64::INFINITY;
        };
        let leader = self.vehicles[l as usize].as_ref().expect("live");
        let gap = leader.pos - leader.length - veh.pos - veh.min_gap;
        if gap < 0.0 {
            // Beside it: fall back behind it, braking comfortably.
            return leader
                .speed
                .min((veh.speed - veh.cf.decel * self.dt).max(0.0));
        }
        veh.cf.follow_speed(
            veh.speed,
            gap,
            leader.speed,
            leader.cf.decel,
            lane_max,
            self.dt,
        )
    }

    /// The speed vehicle `veh` could drive next on `lane` at its position:
    /// the lane's limit, its leader there, and a stop at the lane's end if
    /// the link it would take from there shows red (or leads into a jam).
    fn anticipated_speed(&self, veh: &Vehicle, lane: u32, link: u32) -> f64 {
        let dt = self.dt;
        let info = &self.net.lanes[lane as usize];
        let lane_max = self.lane_max(veh, lane);
        let mut v = veh.cf.max_next_speed(veh.speed, lane_max, dt);
        let list = &self.lane_veh[lane as usize];
        let at = list.partition_point(|&x| {
            let x = self.vehicles[x as usize].as_ref().expect("live");
            x.pos <= veh.pos
        });
        // On its own lane the vehicle itself is at `at - 1`; its leader is next.
        let leader = list[at..]
            .iter()
            .map(|&x| self.vehicles[x as usize].as_ref().expect("live"))
            .find(|x| x.pos > veh.pos);
        match leader {
            Some(leader) => {
                let gap = leader.pos - leader.length - veh.pos - veh.min_gap;
                if gap < 0.0 {
                    return 0.0;
                }
                v = v.min(veh.cf.follow_speed(
                    veh.speed,
                    gap,
                    leader.speed,
                    leader.cf.decel,
                    lane_max,
                    dt,
                ));
            }
            None => {
                let dist = info.length - veh.pos;
                if link == NONE || self.must_stop_at(veh, link, dist) {
                    v = v.min(self.stop_speed_at(veh, link, dist, lane_max));
                }
            }
        }
        v
    }

    /// Speed-gain lane changing for vehicle `v` (on a normal lane that has a
    /// link to its next edge): only onto neighbours that also have one.
    fn speed_gain_change(&mut self, v: u32) {
        let veh = self.vehicles[v as usize].as_ref().expect("live");
        let Some(next) = self.route_edge(veh, veh.route_idx + 1) else {
            return;
        };
        let info = &self.net.lanes[veh.lane as usize];
        let edge_lanes = &self.net.edge_lanes[info.edge as usize];
        if let Some(target) = self.wanted_lane(veh) {
            // The route needs another lane soon: that comes first.
            if self.gap_allows(veh, target) {
                self.move_to_lane(v, target);
                self.vehicles[v as usize].as_mut().expect("live").speed_gain = 0.0;
            } else {
                self.ask_for_gap(v, target);
            }
            return;
        }
        let here = self.anticipated_speed(veh, veh.lane, veh.link);
        if here >= self.lane_max(veh, veh.lane) - 1e-6 {
            // Free to drive at its own limit: no lane does better.
            let veh = self.vehicles[v as usize].as_mut().expect("live");
            veh.speed_gain *= SPEED_GAIN_DECAY_PER_S.powf(self.dt);
            return;
        }
        let side_gain = |index: Option<u32>| -> Option<(u32, f64)> {
            let &l = edge_lanes.get(index? as usize)?;
            let li = &self.net.lanes[l as usize];
            if !li.allows || veh.pos > li.length || !self.net.leads_to(l, next) {
                return None;
            }
            let link = self.choose_link(veh, l);
            // Never onto a lane from which the route goes on less far without
            // a change (within the look-ahead): changing back on a busy edge
            // often fails and then blocks a lane.
            let reach = veh.reach_side[usize::from(li.index > info.index)];
            if link == NONE || reach + 1.0 < veh.reach {
                return None;
            }
            let there = self.anticipated_speed(veh, l, link);
            Some((l, (there - here) / there.max(here).max(SPEED_GAIN_NORM_MIN)))
        };
        let left = side_gain(Some(info.index + 1));
        let right = side_gain(info.index.checked_sub(1));
        let dt = self.dt;
        let mut sg = veh.speed_gain;
        let best = match (left, right) {
            (Some(l), Some(r)) => Some(if l.1 >= r.1 { (l, 1.0) } else { (r, -1.0) }),
            (Some(l), None) => Some((l, 1.0)),
            (None, Some(r)) => Some((r, -1.0)),
            (None, None) => None,
        };
        let mut target = None;
        match best {
            Some(((lane, g), sign)) if g > SPEED_GAIN_MIN => {
                // A wish toward the other side is dropped first.
                if sg * sign < 0.0 {
                    sg = 0.0;
                }
                sg += sign * g * dt;
                if sg * sign > SPEED_GAIN_THRESHOLD {
                    target = Some(lane);
                }
            }
            _ => sg *= SPEED_GAIN_DECAY_PER_S.powf(dt),
        }
        if let Some(t) = target {
            if self.gap_allows(veh, t) {
                self.move_to_lane(v, t);
                sg = 0.0;
            }
        }
        self.vehicles[v as usize].as_mut().expect("live").speed_gain = sg;
    }

    /// The adjacent lane a vehicle changes to for its route: one step toward
    /// the nearest lane of its edge from which it can drive further along
    /// its route (`route_reach`). Only when its own lane has no link to its
    /// next edge at all, or ends for it within `STRATEGIC_DISTANCE` per lane
    /// to cross, counted from the tail of the vehicles queued on the target
    /// lanes (SUMO's LC2013 subtracts that occupation too): a vehicle has to
    /// be on the right lane before it reaches the queue it must join.
    fn wanted_lane(&self, veh: &Vehicle) -> Option<u32> {
        let info = &self.net.lanes[veh.lane as usize];
        let edge_lanes = &self.net.edge_lanes[info.edge as usize];
        let here = if veh.link == NONE {
            info.length
        } else {
            veh.reach
        };
        // No other lane goes on further.
        if veh.reach_other < here + 1.0 {
            return None;
        }
        let mut target: Option<(u32, f64, f64)> = None;
        for &l in edge_lanes {
            let li = &self.net.lanes[l as usize];
            if !li.allows || l == veh.lane || li.length < veh.pos {
                continue;
            }
            let (reach, jam) =
                self.lane_reach_and_jam(veh.route_start, veh.route_len, l, veh.route_idx);
            // Worth a change: it goes on clearly further than this lane.
            if reach < here + 1.0 {
                continue;
            }
            let d = li.index.abs_diff(info.index);
            let better = match target {
                None => true,
                Some((t, r, _)) => {
                    let td = t.abs_diff(info.index);
                    d < td || (d == td && reach > r)
                }
            };
            if better {
                target = Some((li.index, reach, jam));
            }
        }
        let (t, _, jam) = target?;
        let lanes_to_cross = f64::from(t.abs_diff(info.index));
        if veh.link != NONE && (here - veh.pos - jam) / lanes_to_cross >= STRATEGIC_DISTANCE {
            return None;
        }
        let step_to = if t > info.index {
            info.index + 1
        } else {
            info.index - 1
        };
        let &target = edge_lanes.get(step_to as usize)?;
        let ti = &self.net.lanes[target as usize];
        // The target lane must exist where the vehicle is.
        (ti.allows && veh.pos <= ti.length).then_some(target)
    }

    /// Whether vehicles `a` and `b`, each the front of its lane, fit into
    /// each other's lane ahead of the other lane's next vehicle.
    fn swap_fits(&self, a: u32, b: u32) -> bool {
        let fits = |x: u32, onto_front: u32| {
            let x = self.vehicles[x as usize].as_ref().expect("live");
            let front = self.vehicles[onto_front as usize].as_ref().expect("live");
            let list = &self.lane_veh[front.lane as usize];
            match list.len().checked_sub(2).map(|i| list[i]) {
                Some(f) => {
                    let follower = self.vehicles[f as usize].as_ref().expect("live");
                    x.pos - x.length - follower.pos - follower.min_gap >= 0.0
                        && follower.speed < 0.1
                }
                None => true,
            }
        };
        fits(a, b) && fits(b, a)
    }

    /// Move vehicle `v` sideways onto `target` at its position.
    fn move_to_lane(&mut self, v: u32, target: u32) {
        let veh = self.vehicles[v as usize].as_ref().expect("live");
        let (lane, pos, brutto) = (veh.lane, veh.pos, veh.brutto());
        let list = &mut self.lane_veh[lane as usize];
        let at = list
            .iter()
            .position(|&x| x == v)
            .expect("vehicle is on its lane");
        list.remove(at);
        self.note_removal(lane as usize);
        self.lane_brutto[lane as usize] -= brutto;
        self.place_on_lane(v, target, pos);
        self.lane_brutto[target as usize] += brutto;
        let veh = self.vehicles[v as usize].as_mut().expect("live");
        veh.lane = target;
        let veh = self.vehicles[v as usize].as_ref().expect("live");
        let link = self.choose_link(veh, target);
        self.vehicles[v as usize].as_mut().expect("live").link = link;
        self.update_reaches(v);
    }

    /// Whether `veh` fits into `target` at its position: both the new leader
    /// and the new follower keep a safe gap.
    fn gap_allows(&self, veh: &Vehicle, target: u32) -> bool {
        let list = &self.lane_veh[target as usize];
        let at = self.behind(target, veh.pos);
        if let Some(&l) = list.get(at) {
            let leader = self.vehicles[l as usize].as_ref().expect("live");
            let gap = leader.pos - leader.length - veh.pos - veh.min_gap;
            if gap < 0.0
                || veh.speed
                    > veh.cf.safe_follow_speed(
                        gap,
                        veh.speed,
                        leader.speed,
                        leader.cf.decel,
                        self.dt,
                    )
            {
                return false;
            }
        }
        let follower_ok = |follower: &Vehicle, gap: f64| {
            gap >= 0.0
                && follower.speed
                    <= follower.cf.safe_follow_speed(
                        gap,
                        follower.speed,
                        veh.speed,
                        veh.cf.decel,
                        self.dt,
                    )
        };
        if at > 0 {
            let follower = self.vehicles[list[at - 1] as usize].as_ref().expect("live");
            return follower_ok(
                follower,
                veh.pos - veh.length - follower.pos - follower.min_gap,
            );
        }
        // No follower on the lane yet: the vehicles about to enter it are followers too.
        let info = &self.net.lanes[target as usize];
        for &f in &self.net.feeders[info.feeders_start as usize..info.feeders_end as usize] {
            if let Some((d, other)) = self.merge_candidate(f) {
                if !follower_ok(other, veh.pos - veh.length + d - other.min_gap) {
                    return false;
                }
            }
        }
        true
    }
}
