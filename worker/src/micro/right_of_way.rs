//! Right of way (SUMO's junction logic): when a vehicle must stop before a
//! junction or inside it, for foes on conflicting links, for a jam beyond
//! it, and in which order vehicles of different links merge onto one lane.

use super::krauss::Krauss;
use super::network::{Link, NONE};
use super::vehicle::{Vehicle, HALTING_SPEED, POSITION_EPS};
use super::MicroSim;

/// Time margin (s) a vehicle at a minor link keeps to foe vehicles.
const YIELD_HEADWAY: f64 = 1.0;
/// SUMO's default foe visibility distance (m).
const FOE_VISIBILITY: f64 = 4.5;
/// How far before the stop line (m) a driver stops for a red or yellow
/// light, or at a link with priority that it must not enter (SUMO's
/// `jmStoplineGap` default, `DIST_TO_STOPLINE_EXPECT_PRIORITY`).
const STOPLINE_GAP: f64 = 1.0;
/// SUMO's `--time-to-impatience` default (s).
const TIME_TO_IMPATIENCE: f64 = 180.0;
/// Upper bound of a driver's speed factor, for how far back a foe could be
/// and still arrive in time.
const MAX_SPEED_FACTOR: f64 = 1.5;
/// Share of a link's way through the junction up to where it has crossed
/// its foes' paths (the conflict points lie near the middle).
pub(super) const CONFLICT_SHARE: f64 = 0.5;

impl MicroSim {
    /// Whether a vehicle `dist` before the stop line of minor link `link`
    /// must let a foe pass: a foe vehicle is inside the junction on a link
    /// this one yields to, or will reach its stop line before this vehicle
    /// has crossed (with `YIELD_HEADWAY` to spare) and not have cleared the
    /// junction by the time this one arrives.
    fn foe_comes(&self, veh: &Vehicle, link: &Link, dist: f64) -> bool {
        // The conflict points lie about halfway through the junction.
        self.foe_comes_before(veh, link, dist, CONFLICT_SHARE * self.via_length(link, 0))
    }

    /// Length of `link`'s internal lanes from the `from`-th on.
    pub(super) fn via_length(&self, link: &Link, from: usize) -> f64 {
        link.via[from..link.n_via as usize]
            .iter()
            .map(|&l| self.net.lanes[l as usize].length)
            .sum()
    }

    /// `foe_comes` for a vehicle `dist` before the point where it must give
    /// way, `ahead` metres before the far side of the conflict area.
    fn foe_comes_before(&self, veh: &Vehicle, link: &Link, dist: f64, ahead: f64) -> bool {
        self.foe_in_the_way(veh, link, dist, ahead).is_some()
    }

    /// The foe link (index into `links`) that `foe_comes_before` gives way
    /// to, the first found; `None` when the way is clear. As SUMO's
    /// `MSLink::blockedByFoe`: a foe blocks when it arrives before this
    /// vehicle has crossed (with `YIELD_HEADWAY`), and, ending on the same
    /// lane, also when it comes later but faster than this vehicle would
    /// leave the junction, as fast as it could still come braking; once
    /// this vehicle has stood, it expects foes to brake in proportion to
    /// its impatience.
    pub(super) fn foe_in_the_way(
        &self,
        veh: &Vehicle,
        link: &Link,
        dist: f64,
        ahead: f64,
    ) -> Option<u32> {
        let own_arrive = dist / veh.speed.max(1.0);
        // SUMO's impatience: grows with the time stood, up to 1 after
        // `TIME_TO_IMPATIENCE`; an impatient driver counts on foes braking.
        let impatience = (veh.waiting_ms as f64 / 1000.0 / TIME_TO_IMPATIENCE).min(1.0);
        // Speed when leaving the link (SUMO's estimatedLeaveSpeed): from the
        // arrival speed, accelerating over the link, within its speed limit.
        let arrive_speed = veh.speed.max(veh.cf.accel * self.dt);
        let rest = ahead / CONFLICT_SHARE;
        let leave_speed = (arrive_speed * arrive_speed + 2.0 * veh.cf.accel * rest)
            .sqrt()
            .min(self.net.lanes[link.lane_at(0) as usize].speed * veh.speed_factor);
        // When this vehicle has crossed. Without a signal as SUMO's leave
        // time (MSLink::getLeaveTime): the whole link and the vehicle's
        // length at the mean of arrival and leave speed. At a signal the
        // time to the conflict points in the middle of the junction: SUMO's
        // estimate there tipped a near-saturated 3-lane signalised grid of a
        // fresh corpus into jams SUMO does not have (docs/fidelity.md).
        let own_clear = if link.tl == NONE {
            own_arrive + (rest + veh.length) / (0.5 * (arrive_speed + leave_speed))
        } else {
            let to_clear = ahead + veh.length;
            own_arrive
                + if veh.speed < 1.0 {
                    (2.0 * to_clear / veh.cf.accel).sqrt()
                } else {
                    to_clear / veh.speed
                }
        };
        for &f in &self.net.yields[link.yields_start as usize..link.yields_end as usize] {
            let foe = &self.net.links[f as usize];
            let foe_minor = matches!(self.signal(foe), b'g' | b'm' | b'=' | b's');
            let mut via = 0.0;
            for (k, &l) in foe.via[..foe.n_via as usize].iter().enumerate() {
                // A foe inside the junction is crossing now, unless it
                // stands at its waiting position there, giving way itself.
                if own_arrive < YIELD_HEADWAY * 2.0 {
                    if let Some(&x) = self.lane_veh[l as usize].last() {
                        let waiting = k == 0
                            && foe.waits_inside
                            && self.vehicles[x as usize].as_ref().expect("live").speed < 0.5;
                        if !waiting {
                            return Some(f);
                        }
                    }
                }
                via += self.net.lanes[l as usize].length;
            }
            let from = foe.from_lane as usize;
            let Some(other) = self.first_taking(from, f, own_clear + YIELD_HEADWAY) else {
                continue;
            };
            let d = self.net.lanes[from].length - other.pos;
            if !self.signal_lets_go(other, foe, d) {
                continue;
            }
            // A foe that will stop at its line for want of room beyond has
            // no request (SUMO's checkRewindLinkLanes withdraws it while
            // the foe can still brake for the line).
            if Krauss::brake_gap(other.speed, other.cf.decel, self.dt) <= d
                && self.exit_blocked(other, foe.to_lane as usize, true)
            {
                continue;
            }
            // A foe standing at its line on a minor signal is yielding: to
            // this vehicle's link, or at a junction of equal roads or a stop
            // sign. One with priority over this vehicle that stands for its
            // own foes is still owed the way (SUMO: it still requests the
            // link), so the chain of right of way holds.
            if foe_minor
                && other.speed < 0.5
                && (matches!(self.signal(foe), b'=' | b's') || self.yields_to(foe, link))
            {
                continue;
            }
            let mut arrive = d / other.speed.max(1.0);
            let clear = arrive + (via + other.length) / other.speed.max(2.0);
            // How fast the foe would come in braking as an impatient driver
            // expects (SUMO's computeFoeArrivalTimeBraking).
            let arrive_speed_braking = if impatience > 0.0 && own_arrive < arrive {
                let (later, speed) =
                    foe_braking(own_arrive, arrive, d, other.cf.decel * impatience, self.dt);
                arrive = (1.0 - impatience) * arrive + impatience * later;
                speed
            } else {
                // The lowest speed it could still arrive with, braking hard.
                (other.speed * other.speed - 2.0 * other.cf.decel * d)
                    .max(0.0)
                    .sqrt()
            };
            if arrive < own_clear + YIELD_HEADWAY {
                if clear > own_arrive - YIELD_HEADWAY {
                    return Some(f);
                }
            } else if foe.to_lane == link.to_lane
                && leave_speed * leave_speed / veh.cf.decel
                    <= arrive_speed_braking * arrive_speed_braking / other.cf.decel
            {
                // Merging ahead of it onto the same lane, this vehicle would
                // leave slower than the foe could brake for (SUMO's
                // unsafeMergeSpeeds).
                return Some(f);
            }
        }
        None
    }

    /// Whether `link` is among those `foe` yields to.
    fn yields_to(&self, foe: &Link, link: &Link) -> bool {
        self.net.yields[foe.yields_start as usize..foe.yields_end as usize]
            .iter()
            .any(|&y| std::ptr::eq(&self.net.links[y as usize], link))
    }

    /// The first vehicle on `lane`, from its front, that will take link
    /// `f`: SUMO checks every vehicle approaching a foe link, so a vehicle
    /// behind one turning elsewhere counts too. None when a standing vehicle
    /// holds the ones behind it, or none could arrive within `within` s.
    fn first_taking(&self, lane: usize, f: u32, within: f64) -> Option<&Vehicle> {
        let length = self.net.lanes[lane].length;
        let fastest = self.net.lanes[lane].speed * MAX_SPEED_FACTOR;
        for &v in self.lane_veh[lane].iter().rev() {
            let other = self.vehicles[v as usize].as_ref().expect("live");
            if other.link == f {
                return Some(other);
            }
            if other.speed < 0.5 || (length - other.pos) > within * fastest {
                return None;
            }
        }
        None
    }

    /// Whether a vehicle on the first internal lane of a `waits_inside`
    /// link, `dist` before its end, must wait there for foes: unless its
    /// signal is a major green, as at the stop line of a minor link.
    pub(super) fn waits_inside(&self, veh: &Vehicle, dist: f64) -> bool {
        let link = &self.net.links[veh.link as usize];
        if !link.waits_inside || veh.chain != 0 || matches!(self.signal(link), b'G' | b'O') {
            return false;
        }
        self.foe_comes_before(veh, link, dist, CONFLICT_SHARE * self.via_length(link, 1))
    }

    /// Whether a vehicle must stop at the end of its normal lane, `dist` away.
    #[inline]
    pub(super) fn must_stop(&self, veh: &Vehicle, dist: f64) -> bool {
        if veh.link == NONE {
            // No way on from this lane (wrong lane), unless this is the last edge.
            return veh.route_idx + 1 < veh.route_len;
        }
        self.must_stop_at(veh, veh.link, dist)
    }

    /// Whether a vehicle taking `link` must stop at its stop line, `dist` away.
    #[inline]
    pub(super) fn must_stop_at(&self, veh: &Vehicle, link: u32, dist: f64) -> bool {
        let link = &self.net.links[link as usize];
        if !self.signal_lets_go(veh, link, dist) {
            return true;
        }
        // Without priority a driver approaches as if it had to stop until it
        // is close enough to see its foes (SUMO's foe visibility distance),
        // unless it can no longer brake for the line (processLinkApproaches).
        if matches!(self.signal(link), b'g' | b'm' | b'=')
            && !link.waits_inside
            && dist > FOE_VISIBILITY
            && dist > Krauss::brake_gap(veh.speed, veh.cf.decel, self.dt)
        {
            return true;
        }
        if matches!(self.signal(link), b'g' | b'm' | b'=' | b's')
            && link.yields_end > link.yields_start
            && !link.waits_inside
            && self.foe_comes(veh, link, dist)
        {
            return true;
        }
        // Don't enter a junction with foes that cannot be left (SUMO keeps
        // only those clear).
        link.has_foes && self.exit_blocked(veh, link.to_lane as usize, true)
    }

    /// The speed at which `veh`, `dist` before the stop line of `link`
    /// (`NONE`: its lane leads nowhere on its route), stops in time (SUMO's
    /// `planMoveInternal`, `laneStopOffset`): a red or yellow light and a
    /// link with priority are stopped at [`STOPLINE_GAP`] before the line, a
    /// minor link at [`POSITION_EPS`], each nearer where braking for the gap
    /// would take more than the vehicle's deceleration; a lane's end
    /// without a link at the end itself.
    pub(super) fn stop_speed_at(&self, veh: &Vehicle, link: u32, dist: f64, lane_max: f64) -> f64 {
        let dt = self.dt;
        if link == NONE {
            return veh.cf.stop_speed(veh.speed, dist, lane_max, dt);
        }
        let state = self.signal(&self.net.links[link as usize]);
        let red_or_yellow = matches!(state, b'r' | b'u' | b'y' | b'Y');
        let mut offset = if red_or_yellow {
            STOPLINE_GAP
        } else if state.is_ascii_uppercase() {
            STOPLINE_GAP.min(FOE_VISIBILITY - POSITION_EPS)
        } else {
            0.0
        };
        // SUMO brakes for a light with at least its `--tls.yellow.min-decel`
        // (3 m/s²).
        let decel = if red_or_yellow {
            veh.cf.decel.max(3.0)
        } else {
            veh.cf.decel
        };
        let brake = Krauss::brake_gap(veh.speed, decel, dt);
        if dist >= brake {
            offset = offset.min(dist - brake);
        }
        let offset = offset.max(POSITION_EPS);
        veh.cf
            .stop_speed(veh.speed, (dist - offset).max(0.0), lane_max, dt)
    }

    /// Whether `veh` would find no room on `to`, the lane its link arrives
    /// on, with vehicles standing there (SUMO's `checkRewindLinkLanes` with
    /// `getSpaceTillLastStanding`): the room is the back of the last
    /// vehicle standing (below 0.1 m/s, SUMO's halting speed) less the
    /// lengths and gaps of the vehicles still moving behind it, and, with
    /// `incoming`, of those inside the junction heading there. A lane with
    /// nobody standing never blocks: its queue may still move up.
    pub(super) fn exit_blocked(&self, veh: &Vehicle, to: usize, incoming: bool) -> bool {
        let mut moving = 0.0;
        for &t in &self.lane_veh[to] {
            let tail = self.vehicles[t as usize].as_ref().expect("live");
            if tail.speed < HALTING_SPEED {
                let mut room = tail.pos - tail.length - moving;
                if incoming {
                    room -= self.incoming_brutto[to];
                }
                return room < veh.brutto();
            }
            moving += tail.brutto();
        }
        false
    }

    /// Vehicles of different links that end on the same lane enter it in the
    /// order of their distance to it (ties: lower link index first); `dist` is
    /// this vehicle's distance to the lane's start.
    pub(super) fn merge_bound(&self, veh: &Vehicle, dist: f64) -> f64 {
        let own = veh.link;
        let to = &self.net.lanes[self.net.links[own as usize].to_lane as usize];
        let mut bound = f64::INFINITY;
        if to.feeders_end - to.feeders_start < 2 {
            return bound;
        }
        for &f in &self.net.feeders[to.feeders_start as usize..to.feeders_end as usize] {
            if f == own {
                continue;
            }
            let Some((other_dist, other)) = self.merge_candidate(f) else {
                continue;
            };
            if other_dist < dist || (other_dist == dist && f < own) {
                let gap = dist - other_dist - other.length - veh.min_gap;
                bound = bound.min(veh.cf.safe_follow_speed(
                    gap,
                    veh.speed,
                    other.speed,
                    other.cf.decel,
                    self.dt,
                ));
            }
        }
        bound
    }

    /// The vehicle of link `li` nearest its arrival lane, with its distance to
    /// it: the front vehicle inside the junction, else the approach lane's
    /// front vehicle if it takes this link and will not stop at the line.
    pub(super) fn merge_candidate(&self, li: u32) -> Option<(f64, &Vehicle)> {
        let link = &self.net.links[li as usize];
        let mut after = 0.0;
        for k in (0..link.n_via as usize).rev() {
            let lane = link.via[k] as usize;
            if let Some(&v) = self.lane_veh[lane].last() {
                let veh = self.vehicles[v as usize].as_ref().expect("live");
                let dist = self.net.lanes[lane].length - veh.pos;
                // Giving way at its waiting position, it merges later.
                if self.waits_inside(veh, dist) {
                    return None;
                }
                return Some((dist + after, veh));
            }
            after += self.net.lanes[lane].length;
        }
        let from = link.from_lane as usize;
        let &v = self.lane_veh[from].last()?;
        let veh = self.vehicles[v as usize].as_ref().expect("live");
        let dist = self.net.lanes[from].length - veh.pos;
        (veh.link == li && !self.must_stop(veh, dist)).then_some((dist + after, veh))
    }
}

/// When a foe `dist` away, due at `foe_arrive` s, arrives if it brakes at
/// `decel` from the moment this vehicle arrives (`arrive` s), and how fast
/// (SUMO's `computeFoeArrivalTimeBraking`): 30 s later and at a standstill
/// when it can stop before the junction.
fn foe_braking(arrive: f64, foe_arrive: f64, dist: f64, decel: f64, dt: f64) -> (f64, f64) {
    let v = dist / (foe_arrive + dt);
    let dist2 = dist - v * arrive;
    if decel <= 0.0 || 0.5 * v * v / decel <= dist2 {
        return (foe_arrive + 30.0, 0.0);
    }
    let gap = foe_arrive - arrive;
    let d = gap * decel;
    let a = gap * d / 2.0;
    let disc = ((v - d) * (v - d) - 2.0 * decel * a).max(0.0);
    let x = (v - d - disc.sqrt()) / decel;
    (foe_arrive + x, (v - (gap + x) * decel).max(0.0))
}
