//! Inspection: read-only views of a running engine for tests, examples and
//! diagnosing jams; nothing in the step loop calls them.

use super::network::NONE;
use super::MicroSim;
use crate::backend::Simulation;

/// How many vehicles crossed a stop line into a junction, by the signal they saw.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Crossings {
    /// `G`, `g`, `o`, `O`.
    pub green: u64,
    /// `y`, `Y`: vehicles that could not stop comfortably.
    pub yellow: u64,
    /// `s` (SUMO's right turn on red): after a stop at the line.
    pub after_stop: u64,
    /// `r`, `u`: must never happen.
    pub red: u64,
    /// Links without a traffic light.
    pub uncontrolled: u64,
}

impl MicroSim {
    /// Stop-line crossings so far, by the signal shown at the moment of crossing.
    pub fn crossings(&self) -> Crossings {
        self.crossings
    }

    /// The signal state traffic light `tl` (an index into `Net::tl_logics`)
    /// shows now, one letter per link index.
    pub fn signal_state(&self, tl: usize) -> String {
        String::from_utf8_lossy(self.tls[tl].state()).into_owned()
    }

    /// Vehicles teleported so far for standing longer than the scenario's
    /// time-to-teleport at the front of their lane (SUMO's "Teleports: N").
    pub fn teleports(&self) -> u64 {
        self.teleports
    }

    /// Teleporting vehicles now off the network, waiting for room ahead.
    pub fn teleporting(&self) -> usize {
        self.transfer.len()
    }

    /// Ids of the vehicles now on the network, in lane order.
    pub fn vehicle_ids(&self) -> Vec<&str> {
        self.lane_veh
            .iter()
            .flatten()
            .map(|&v| {
                let veh = self.vehicles[v as usize]
                    .as_ref()
                    .expect("listed slot is live");
                self.departures[veh.departure as usize].id.as_str()
            })
            .collect()
    }

    /// The vehicles on `lane` (index into `Net::lanes`), back first, as
    /// (id, front position in m, speed in m/s). For tests and inspection.
    pub fn vehicles_on_lane(&self, lane: usize) -> Vec<(&str, f64, f64)> {
        self.lane_veh
            .get(lane)
            .into_iter()
            .flatten()
            .map(|&v| {
                let veh = self.vehicles[v as usize]
                    .as_ref()
                    .expect("listed slot is live");
                (
                    self.departures[veh.departure as usize].id.as_str(),
                    veh.pos,
                    veh.speed,
                )
            })
            .collect()
    }

    /// One line per lane whose front vehicle stands within a metre of the
    /// lane's end: what holds it. For diagnosing jams.
    pub fn standing_fronts(&self) -> Vec<String> {
        let mut out = Vec::new();
        for (lane, list) in self.lane_veh.iter().enumerate() {
            let Some(&v) = list.last() else { continue };
            let veh = self.vehicles[v as usize].as_ref().expect("live");
            let info = &self.net.lanes[lane];
            if veh.speed > 0.1 || info.length - veh.pos > 1.0 {
                continue;
            }
            let why = if info.internal {
                "inside a junction".to_string()
            } else if veh.link == NONE {
                "on a lane without a link to its next edge".to_string()
            } else {
                let link = &self.net.links[veh.link as usize];
                let to = link.to_lane as usize;
                format!(
                    "signal '{}', arrival lane #{to} holds {} vehicles ({:.1} of {:.1} m used, {:.1} m incoming)",
                    self.signal(link) as char,
                    self.lane_veh[to].len(),
                    self.lane_brutto[to],
                    self.net.lanes[to].length,
                    self.incoming_brutto[to]
                )
            };
            out.push(format!(
                "lane #{lane}: '{}' ({} queued): {why}",
                self.departures[veh.departure as usize].id,
                list.len()
            ));
        }
        out
    }

    /// Checks the engine's structural invariants: every live vehicle is on
    /// exactly one lane, lanes are sorted, and no two vehicles on a lane
    /// overlap. Meant for tests; it allocates.
    pub fn check_invariants(&self) -> Result<(), String> {
        let mut seen = vec![false; self.vehicles.len()];
        for (lane, list) in self.lane_veh.iter().enumerate() {
            let mut brutto = 0.0;
            for (k, &v) in list.iter().enumerate() {
                let Some(veh) = self.vehicles[v as usize].as_ref() else {
                    return Err(format!("lane #{lane} lists the free slot {v}"));
                };
                if seen[v as usize] {
                    return Err(format!("vehicle slot {v} is listed twice"));
                }
                seen[v as usize] = true;
                if veh.lane as usize != lane {
                    return Err(format!(
                        "vehicle slot {v} is listed on lane #{lane} but says {}",
                        veh.lane
                    ));
                }
                brutto += veh.brutto();
                if k + 1 < list.len() {
                    let ahead = self.vehicles[list[k + 1] as usize].as_ref().expect("live");
                    if ahead.pos - ahead.length < veh.pos - 1e-6 {
                        return Err(format!(
                            "t={}: vehicles '{}' (front {:.3}) and '{}' (back {:.3}) overlap on lane #{lane}",
                            self.time(),
                            self.departures[veh.departure as usize].id,
                            veh.pos,
                            self.departures[ahead.departure as usize].id,
                            ahead.pos - ahead.length
                        ));
                    }
                }
            }
            if (brutto - self.lane_brutto[lane]).abs() > 1e-6 {
                return Err(format!(
                    "lane #{lane}: occupancy bookkeeping {} != {brutto}",
                    self.lane_brutto[lane]
                ));
            }
        }
        for t in &self.transfer {
            if seen[t.slot as usize] || self.vehicles[t.slot as usize].is_none() {
                return Err(format!(
                    "teleporting vehicle slot {} is on a lane or free",
                    t.slot
                ));
            }
            seen[t.slot as usize] = true;
        }
        for (i, v) in self.vehicles.iter().enumerate() {
            if v.is_some() && !seen[i] {
                return Err(format!("vehicle slot {i} is on no lane"));
            }
        }
        Ok(())
    }
}
