//! The gridlock detector: vehicles standing at the front of their lanes
//! that wait on each other in a cycle (each for room on, the right of way
//! of, or the vehicle ahead on the lane of the next), which without
//! teleporting nothing would ever release. Read-only, for tests and
//! diagnostics (`greenwave compare --explain`); the step loop never calls it.

use serde::Serialize;

use super::network::{Link, NONE};
use super::right_of_way::CONFLICT_SHARE;
use super::MicroSim;

/// What a vehicle standing at the front of its lane waits for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum WaitReason {
    /// Room on the lane its link arrives on: the queue there stands.
    Space,
    /// A vehicle of a foe link it must give way to.
    RightOfWay,
    /// The vehicle ahead of it inside the junction or on the next lane.
    Leader,
}

impl WaitReason {
    fn phrase(self) -> &'static str {
        match self {
            WaitReason::Space => "waits for room on",
            WaitReason::RightOfWay => "gives way to the vehicle on",
            WaitReason::Leader => "follows the vehicle on",
        }
    }
}

/// One vehicle of a gridlock: who it is, where it stands, and whom it waits on.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Wait {
    pub vehicle: String,
    pub lane: String,
    /// How long it has stood without a break (SUMO's waiting time), in s.
    pub standing_s: f64,
    pub reason: WaitReason,
    /// The lane it waits on, and the vehicle at that lane's front, which
    /// holds that lane's queue (it is the next wait of the cycle).
    pub blocked_by_lane: String,
    pub blocked_by: String,
}

/// A cycle of waits: each vehicle waits on the next, the last on the first.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Gridlock {
    pub waits: Vec<Wait>,
}

impl Gridlock {
    /// The shortest standing time in the cycle, in s: how long the cycle
    /// has held at least.
    pub fn standing_s(&self) -> f64 {
        self.waits
            .iter()
            .map(|w| w.standing_s)
            .fold(f64::INFINITY, f64::min)
    }

    /// One line: who waits on whom, around the cycle.
    pub fn describe(&self) -> String {
        let waits: Vec<String> = self
            .waits
            .iter()
            .map(|w| {
                format!(
                    "'{}' on {} ({:.0} s) {} {} ('{}')",
                    w.vehicle,
                    w.lane,
                    w.standing_s,
                    w.reason.phrase(),
                    w.blocked_by_lane,
                    w.blocked_by
                )
            })
            .collect();
        format!(
            "gridlock of {} vehicles standing for {:.0} s or more: {}",
            self.waits.len(),
            self.standing_s(),
            waits.join("; ")
        )
    }
}

impl MicroSim {
    /// The gridlocks now: cycles of vehicles at the front of their lanes,
    /// each standing for at least `min_standing_s`, each waiting on the
    /// next. A vehicle waiting for a red light, for a lane change or at the
    /// end of its route is in none. Cycles in lane order, each starting at
    /// its lowest lane.
    pub fn gridlocks(&self, min_standing_s: f64) -> Vec<Gridlock> {
        let min_ms = (min_standing_s * 1000.0).round() as i64;
        let n = self.lane_veh.len();
        // Each standing front waits on at most one lane.
        let mut waits_on = vec![None; n];
        let standing = |lane: usize| {
            self.lane_veh[lane].last().is_some_and(|&v| {
                self.vehicles[v as usize].as_ref().expect("live").waiting_ms >= min_ms
            })
        };
        for (lane, slot) in waits_on.iter_mut().enumerate() {
            if standing(lane) {
                *slot = self.front_waits_on(lane).filter(|&(to, _)| standing(to));
            }
        }
        // Cycles of the functional graph: walk from each lane until a lane
        // seen before; a cycle is found when that lane was seen on this walk.
        let mut state = vec![0u8; n]; // 0 new, 1 on the current walk, 2 done
        let mut out = Vec::new();
        for start in 0..n {
            let mut path = Vec::new();
            let mut at = start;
            while state[at] == 0 {
                state[at] = 1;
                path.push(at);
                match waits_on[at] {
                    Some((to, _)) => at = to,
                    None => break,
                }
            }
            if state[at] == 1 && waits_on[at].is_some() {
                let from = path.iter().position(|&l| l == at).expect("on the walk");
                let mut cycle = path[from..].to_vec();
                let low = (0..cycle.len())
                    .min_by_key(|&i| cycle[i])
                    .expect("non-empty");
                cycle.rotate_left(low);
                out.push(self.describe_cycle(&cycle, &waits_on));
            }
            for l in path {
                state[l] = 2;
            }
        }
        out.sort_by_key(|g| g.waits[0].lane.clone());
        out
    }

    fn describe_cycle(
        &self,
        cycle: &[usize],
        waits_on: &[Option<(usize, WaitReason)>],
    ) -> Gridlock {
        let front = |lane: usize| {
            let v = *self.lane_veh[lane].last().expect("standing front");
            self.vehicles[v as usize].as_ref().expect("live")
        };
        let waits = cycle
            .iter()
            .map(|&lane| {
                let (to, reason) = waits_on[lane].expect("in a cycle");
                let veh = front(lane);
                Wait {
                    vehicle: self.departures[veh.departure as usize].id.clone(),
                    lane: self.net.lane_ids[lane].clone(),
                    standing_s: veh.waiting_ms as f64 / 1000.0,
                    reason,
                    blocked_by_lane: self.net.lane_ids[to].clone(),
                    blocked_by: self.departures[front(to).departure as usize].id.clone(),
                }
            })
            .collect();
        Gridlock { waits }
    }

    /// What the front vehicle of `lane` waits on, as the step's rules decide
    /// (`must_stop_at` before a junction, `waits_inside` in it): the lane
    /// whose vehicles hold it, and why. `None` for a red light, a lane
    /// change it needs, or the end of its route.
    fn front_waits_on(&self, lane: usize) -> Option<(usize, WaitReason)> {
        let &v = self.lane_veh[lane].last()?;
        let veh = self.vehicles[v as usize].as_ref().expect("live");
        let info = &self.net.lanes[lane];
        if veh.link == NONE || (!info.internal && veh.route_idx + 1 >= veh.route_len) {
            return None;
        }
        let link = &self.net.links[veh.link as usize];
        let dist = info.length - veh.pos;
        let next_step = if info.internal {
            if self.waits_inside(veh, dist) {
                let ahead = CONFLICT_SHARE * self.via_length(link, 1);
                let foe = self.foe_in_the_way(veh, link, dist, ahead)?;
                return Some((self.foe_holder(foe)?, WaitReason::RightOfWay));
            }
            veh.chain as usize + 1
        } else {
            if !self.signal_lets_go(veh, link, dist) {
                return None;
            }
            let minor = matches!(self.signal(link), b'g' | b'm' | b'=' | b's');
            if minor && link.yields_end > link.yields_start && !link.waits_inside {
                let ahead = CONFLICT_SHARE * self.via_length(link, 0);
                if let Some(foe) = self.foe_in_the_way(veh, link, dist, ahead) {
                    return Some((self.foe_holder(foe)?, WaitReason::RightOfWay));
                }
            }
            0
        };
        let to = link.to_lane as usize;
        if self.exit_blocked(veh, to, !info.internal) {
            return Some((to, WaitReason::Space));
        }
        (next_step..=link.n_via as usize)
            .map(|k| link.lane_at(k) as usize)
            .find(|&l| !self.lane_veh[l].is_empty())
            .map(|l| (l, WaitReason::Leader))
    }

    /// The lane of the vehicle of foe link `foe` that is given way to: the
    /// first of its internal lanes with a vehicle, else its approach lane.
    fn foe_holder(&self, foe: u32) -> Option<usize> {
        let link: &Link = &self.net.links[foe as usize];
        link.via[..link.n_via as usize]
            .iter()
            .map(|&l| l as usize)
            .find(|&l| !self.lane_veh[l].is_empty())
            .or_else(|| {
                let from = link.from_lane as usize;
                (!self.lane_veh[from].is_empty()).then_some(from)
            })
    }
}
