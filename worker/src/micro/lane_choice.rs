//! Lane choice along the route (SUMO's "best lanes"): which link a vehicle
//! takes out of a lane, and how far each lane lets it drive along its route
//! without changing lanes.

use super::network::NONE;
use super::vehicle::Vehicle;
use super::MicroSim;

/// How far beyond a lane's end lane choice looks along the route: lanes
/// from which a vehicle can drive at least this far past their end on its
/// route without changing lanes are equally good (SUMO's "best lanes" look
/// 3,000 m ahead; at 300 m vehicles took the wrong lane an edge before a
/// turn and got stuck beside its queue).
const ROUTE_LOOKAHEAD: f64 = 3000.0;

impl MicroSim {
    #[inline]
    pub(super) fn route_edge(&self, v: &Vehicle, k: u32) -> Option<u32> {
        (k < v.route_len).then(|| self.routes[(v.route_start + k) as usize])
    }

    /// The link a vehicle on normal lane `lane` takes toward its next route
    /// edge: preferring links whose arrival lane lets it drive furthest along
    /// its route without a lane change (up to `ROUTE_LOOKAHEAD`), then the
    /// least occupied arrival lane.
    pub(super) fn choose_link(&self, v: &Vehicle, lane: u32) -> u32 {
        self.choose_link_at(v, lane, v.route_idx)
    }

    /// [`Self::choose_link`] for `lane` on route edge `idx` (the vehicle's
    /// own edge or one ahead of it, for looking ahead).
    pub(super) fn choose_link_at(&self, v: &Vehicle, lane: u32, idx: u32) -> u32 {
        let Some(next) = self.route_edge(v, idx + 1) else {
            return NONE;
        };
        let mut best = NONE;
        let mut best_key = (f64::NEG_INFINITY, f64::INFINITY);
        for k in self.net.links_of(lane) {
            let link = &self.net.links[k];
            if link.to_edge != next {
                continue;
            }
            let to = link.to_lane;
            let reach = if self.net.lanes[to as usize].allows {
                self.route_reach(v, to, idx + 1)
            } else {
                -1.0
            };
            let occ = self.lane_brutto[to as usize] + self.incoming_brutto[to as usize];
            if best == NONE || reach > best_key.0 || (reach == best_key.0 && occ < best_key.1) {
                best = k as u32;
                best_key = (reach, occ);
            }
        }
        best
    }

    /// How far (m from `lane`'s start, at most `ROUTE_LOOKAHEAD` past its end)
    /// vehicle `v`, with route edge `idx` being `lane`'s edge, can drive
    /// along its route from `lane` without changing lanes.
    fn route_reach(&self, v: &Vehicle, lane: u32, idx: u32) -> f64 {
        self.lane_reach(v.route_start, v.route_len, lane, idx)
    }

    /// Sets `v`'s cached reaches (`reach`, `reach_side`, `reach_other`) for
    /// its current lane.
    pub(super) fn update_reaches(&mut self, v: u32) {
        let veh = self.vehicles[v as usize].as_ref().expect("live");
        let info = &self.net.lanes[veh.lane as usize];
        let mut side = [f64::NEG_INFINITY; 2];
        let mut other = f64::NEG_INFINITY;
        let mut own = 0.0;
        for &l in &self.net.edge_lanes[info.edge as usize] {
            let li = &self.net.lanes[l as usize];
            if l != veh.lane && !li.allows {
                continue;
            }
            let r = self.route_reach(veh, l, veh.route_idx);
            if l == veh.lane {
                own = r;
                continue;
            }
            other = other.max(r);
            if li.index + 1 == info.index {
                side[0] = r;
            } else if li.index == info.index + 1 {
                side[1] = r;
            }
        }
        let veh = self.vehicles[v as usize].as_mut().expect("live");
        veh.reach = own;
        veh.reach_side = side;
        veh.reach_other = other;
    }

    /// `route_reach` for the route `routes[start..start + len]`, also for a
    /// vehicle not yet inserted.
    pub(super) fn lane_reach(&self, start: u32, len: u32, lane: u32, idx: u32) -> f64 {
        self.lane_reach_and_jam(start, len, lane, idx).0
    }

    /// `lane_reach`, and the length of the vehicles (with their gaps) in the
    /// way on those lanes: `lane_brutto` summed along the continuation that
    /// reaches furthest (SUMO's occupation of a best-lanes entry).
    pub(super) fn lane_reach_and_jam(
        &self,
        start: u32,
        len: u32,
        lane: u32,
        idx: u32,
    ) -> (f64, f64) {
        let budget = self.net.lanes[lane as usize].length + ROUTE_LOOKAHEAD;
        self.reach_and_jam(start, len, lane, idx, budget)
    }

    /// How far (m from `lane`'s start, at most `budget`) a vehicle whose
    /// route edge `idx` is `lane`'s edge can drive along its route from
    /// `lane` without changing lanes (the last route edge goes on forever),
    /// and the jam on the way (see `lane_reach_and_jam`).
    fn reach_and_jam(&self, start: u32, len: u32, lane: u32, idx: u32, budget: f64) -> (f64, f64) {
        let info = &self.net.lanes[lane as usize];
        let own = self.lane_brutto[lane as usize];
        // Long enough, or the last route edge, which goes on forever.
        if info.length >= budget || idx + 1 >= len {
            return (budget, own);
        }
        let next = self.routes[(start + idx + 1) as usize];
        let mut best = (0.0f64, 0.0f64);
        for k in self.net.links_of(lane) {
            let link = &self.net.links[k];
            if link.to_edge != next || !self.net.lanes[link.to_lane as usize].allows {
                continue;
            }
            let via = self.via_length(link, 0);
            let rest = budget - info.length - via;
            let (beyond, jammed) = if rest > 0.0 {
                self.reach_and_jam(start, len, link.to_lane, idx + 1, rest)
            } else {
                (0.0, 0.0)
            };
            let r = via + beyond;
            if r > best.0 || (r == best.0 && jammed < best.1) {
                best = (r, jammed);
            }
        }
        ((info.length + best.0).min(budget), own + best.1)
    }
}
