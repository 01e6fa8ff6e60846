//! Detector readings, the speed score, rewards and trip measures: the numbers
//! both backends produce and the learner consumes.

use std::collections::HashSet;

use serde::{Deserialize, Serialize};

use crate::model::LaneAreaDetector;

/// One detector's aggregate over one episode step.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct DetectorInterval {
    /// Vehicles that passed the detector (front crossed it) during the step.
    pub count: u32,
    /// Count-weighted mean speed of those vehicles in m/s (0 when none).
    pub mean_speed: f64,
    /// Fraction of the step's time the detector was occupied, in [0, 1].
    pub occupancy: f64,
}

impl DetectorInterval {
    /// The interval of `count` vehicles whose speeds sum to `speed_sum`
    /// (mean 0 when none), with `occupancy` clamped to [0, 1].
    pub fn from_sums(count: u32, speed_sum: f64, occupancy: f64) -> DetectorInterval {
        DetectorInterval {
            count,
            mean_speed: if count > 0 {
                speed_sum / count as f64
            } else {
                0.0
            },
            occupancy: occupancy.clamp(0.0, 1.0),
        }
    }
}

/// Occupancy at or above which a detector with no vehicle counted reads as a standing queue.
pub const QUEUE_OCCUPANCY: f64 = 0.5;

/// `min(avg_speed / max_speed, 1)`; with no vehicle counted, 0 for a
/// standing queue (occupancy ≥ 50 %) and 1 for an empty road.
pub fn speed_score(interval: &DetectorInterval, max_speed: f64) -> f64 {
    if interval.count == 0 {
        return if interval.occupancy >= QUEUE_OCCUPANCY {
            0.0
        } else {
            1.0
        };
    }
    (interval.mean_speed / max_speed).clamp(0.0, 1.0)
}

/// Reward scale α.
pub const REWARD_ALPHA: f64 = 1.0 / 50.0;

/// Reward of one detector: `α · count · (score − baseline_score)`.
pub fn detector_reward(count: u32, score: f64, baseline_score: f64) -> f64 {
    REWARD_ALPHA * count as f64 * (score - baseline_score)
}

/// What one simulation run measured over its whole duration.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct TripSummary {
    pub sim_seconds: f64,
    pub vehicles_inserted: u64,
    pub vehicles_arrived: u64,
    /// Inserted but not arrived when the simulation ended.
    pub vehicles_unfinished: u64,
    /// Due to depart before the end but still waiting for insertion.
    pub vehicles_waiting: u64,
    /// Mean travel time of arrived vehicles, in s.
    pub mean_travel_time_s: f64,
    /// Mean of time loss plus departure delay, per vehicle, unfinished and waiting ones included.
    pub mean_delay_s: f64,
    /// Simulated vehicle-steps (one vehicle advanced by one simulation step).
    pub vehicle_steps: u64,
}

/// Delay change of the agent against the baseline, in percent (negative is better).
pub fn delay_change_pct(agent_delay: f64, baseline_delay: f64) -> f64 {
    if baseline_delay.abs() < 1e-12 {
        return 0.0;
    }
    100.0 * (agent_delay - baseline_delay) / baseline_delay
}

/// What a lane-area detector read in the last simulation step: the values
/// TraCI's `lanearea` getters return, computed by [`LaneAreaCollector`].
/// A decision every few seconds reads these, not an aggregate.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct LaneAreaStep {
    /// `getLastStepVehicleNumber`: vehicles with some part on the detector
    /// at the end of the step.
    pub vehicle_number: u32,
    /// `getLastStepHaltingNumber`: vehicles of the step slower than the
    /// detector's `speedThreshold`.
    pub halting_number: u32,
    /// `getLastStepOccupancy`: share of the detector's length covered by
    /// vehicles at the end of the step, in percent (0–100).
    pub occupancy_pct: f64,
    /// `getLastStepMeanSpeed` in m/s, weighted by each vehicle's time on the
    /// detector during the step; `None` where TraCI returns −1 (no vehicle).
    pub mean_speed: Option<f64>,
    /// `getJamLengthVehicle`: vehicles in jams, summed over the step's jams.
    pub jam_length_vehicles: u32,
    /// `getJamLengthMeters`: lengths of the step's jams, summed, in m.
    pub jam_length_m: f64,
}

impl LaneAreaStep {
    /// Vehicles on the detector that are not halting (RESCO's "approach").
    pub fn approaching(&self) -> u32 {
        self.vehicle_number.saturating_sub(self.halting_number)
    }

    /// The readings of detectors of lengths `parts[k].1` m placed end to
    /// end read as one detector (SUMO's E2 over several lanes): counts and
    /// jams summed, occupancy weighted by length, mean speed by vehicles.
    pub fn joined(parts: &[(&LaneAreaStep, f64)]) -> LaneAreaStep {
        let length: f64 = parts.iter().map(|(_, l)| l).sum();
        let (mut speed_sum, mut speed_n) = (0.0, 0u32);
        for (s, _) in parts {
            if let Some(v) = s.mean_speed {
                speed_sum += v * f64::from(s.vehicle_number.max(1));
                speed_n += s.vehicle_number.max(1);
            }
        }
        LaneAreaStep {
            vehicle_number: parts.iter().map(|(s, _)| s.vehicle_number).sum(),
            halting_number: parts.iter().map(|(s, _)| s.halting_number).sum(),
            occupancy_pct: if length > 0.0 {
                parts.iter().map(|(s, l)| s.occupancy_pct * l).sum::<f64>() / length
            } else {
                0.0
            },
            mean_speed: (speed_n > 0).then(|| speed_sum / f64::from(speed_n)),
            jam_length_vehicles: parts.iter().map(|(s, _)| s.jam_length_vehicles).sum(),
            jam_length_m: parts.iter().map(|(s, _)| s.jam_length_m).sum(),
        }
    }
}

/// One lane-area detector's aggregate over an interval of simulation steps
/// (a decision interval or an episode step), with SUMO's E2 output
/// definitions (`MSE2Collector::writeXMLOutput`). With the detector's
/// `period` set to the interval, the SUMO backend reads the same values
/// with `lanearea.getParameter` under the names given.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct LaneAreaInterval {
    /// Mean over the steps of [`LaneAreaStep::halting_number`]. SUMO writes
    /// no such value; the SUMO backend averages `getLastStepHaltingNumber`.
    pub mean_halting: f64,
    /// `maxJamLengthInMeters`: the longest single jam of any step, in m.
    pub max_jam_length_m: f64,
    /// `meanMaxJamLengthInMeters`: mean over the steps of each step's
    /// longest jam, in m.
    pub mean_jam_length_m: f64,
    /// `meanOccupancy`: mean over the steps of the step occupancy, in percent.
    pub mean_occupancy_pct: f64,
    /// `meanSpeed` in m/s: Σ speed·time on detector / Σ time on detector
    /// over the interval; `None` where SUMO writes −1 (no vehicle).
    pub mean_speed: Option<f64>,
    /// `nVehSeen`: distinct vehicles on the detector in at least one step
    /// of the interval (those already there when it began included).
    pub vehicles_seen: u32,
    /// Simulation steps aggregated.
    pub steps: u32,
}

/// One vehicle as a lane-area detector sees it in one simulation step.
///
/// Positions are of the vehicle's front, in m from the start of the
/// detector's lane, at the end (`front`) and start (`prev_front`) of the
/// step. A vehicle that came from the lane before has a negative
/// `prev_front`; one that has driven on past the lane's end keeps counting
/// past it (SUMO keeps notifying a detector until a vehicle's back has left
/// it). Callers may pass every vehicle on or just off the lane: the
/// collector keeps those SUMO would.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct E2Vehicle {
    /// A key that stays the vehicle's for as long as it is near the detector.
    pub key: u64,
    pub front: f64,
    pub prev_front: f64,
    /// Vehicle length in m.
    pub length: f64,
    /// Speed at the end of the step, in m/s.
    pub speed: f64,
}

/// Computes a lane-area detector's readings step by step, as SUMO's
/// `MSE2Collector` does for a detector on one lane covering [s, e]:
///
/// - A vehicle counts in a step when its front is past the start
///   (`front > s`), unless its back was already past the end at the start
///   of the step (`prev_front − length ≥ e`): it drove onto the lane behind
///   the detector. It is *on* the detector at the end of the step when its
///   back is before the end (`front − length < e`).
/// - Its length on the detector is the overlap of [front − length, front]
///   with [s, e]; the occupancy is the sum of these over the detector
///   length, in percent.
/// - Its time on the detector during the step is the part of the step
///   between its front passing s and its back passing e, positions moving
///   linearly over the step (SUMO's default Euler update moves a vehicle
///   at its new speed for the whole step); a standing vehicle's is the step.
///   The mean speed weighs each vehicle's speed by this time.
/// - A vehicle halts when its speed is below `speedThreshold` (strictly).
///   Its halting time grows by the step length each step it halts in a row
///   (the first one included), and it is jammed once that exceeds
///   `timeThreshold` (strictly; counted in whole milliseconds, as SUMO
///   counts time).
/// - Vehicles are ordered by their front's distance to the end (nearest
///   first); a jam is a run of consecutive jammed vehicles in that order.
///   Its length runs from the first one's front (or the end, if it is past
///   it) to the last one's back (or the start): `max(d_last, 0) −
///   max(d_first, 0) + overlap_last`, with d the distance of the front to
///   the end. SUMO's `buildJam` also means to split a run where two
///   vehicles are more than `jamThreshold` apart, but compares the
///   distances the wrong way round, so it never does; greenwave measures
///   as SUMO does.
#[derive(Debug, Clone)]
pub struct LaneAreaCollector {
    start: f64,
    end: f64,
    speed_threshold: f64,
    time_threshold_ms: i64,
    /// Vehicles that halted in the last step, with their halting time in ms.
    halting: Vec<(u64, i64)>,
    next_halting: Vec<(u64, i64)>,
    seen_now: Vec<Seen>,
    /// The interval's sums; `None` for a collector whose caller reads last
    /// steps only ([`LaneAreaCollector::last_steps_only`]).
    interval: Option<IntervalSums>,
}

/// One counted vehicle of the current step.
#[derive(Debug, Clone, Copy)]
struct Seen {
    key: u64,
    dist_to_end: f64,
    length_on: f64,
    speed: f64,
}

#[derive(Debug, Clone, Default)]
struct IntervalSums {
    steps: u32,
    halting: u64,
    occupancy: f64,
    max_jam_sum: f64,
    max_jam: f64,
    speed_time: f64,
    time: f64,
    seen: HashSet<u64>,
}

/// Seconds to SUMO's milliseconds.
fn millis(seconds: f64) -> i64 {
    (seconds * 1000.0).round() as i64
}

impl LaneAreaCollector {
    pub fn new(detector: &LaneAreaDetector) -> Self {
        LaneAreaCollector {
            start: detector.start,
            end: detector.end,
            speed_threshold: detector.speed_threshold,
            time_threshold_ms: millis(detector.time_threshold),
            halting: Vec::new(),
            next_halting: Vec::new(),
            seen_now: Vec::new(),
            interval: Some(IntervalSums::default()),
        }
    }

    /// A collector for a caller that reads only last steps (the `phases`
    /// mode's observations): no interval sums, so no set of every vehicle
    /// seen to grow by a lookup per vehicle and step. Its last steps are the
    /// same as [`LaneAreaCollector::new`]'s.
    pub fn last_steps_only(detector: &LaneAreaDetector) -> Self {
        LaneAreaCollector {
            interval: None,
            ..LaneAreaCollector::new(detector)
        }
    }

    /// Time in s that a vehicle spent on the detector during a step of `dt` s.
    fn time_on(&self, v: &E2Vehicle, dt: f64) -> f64 {
        let moved = v.front - v.prev_front;
        if moved <= 0.0 {
            return dt;
        }
        let entry = if v.prev_front < self.start {
            (self.start - v.prev_front) / moved * dt
        } else {
            0.0
        };
        let exit_pos = v.front.min(self.end + v.length);
        let exit = if exit_pos >= v.front {
            dt
        } else {
            (exit_pos - v.prev_front) / moved * dt
        };
        (exit - entry).max(0.0)
    }

    /// Measures one simulation step of `dt` s and adds it to the interval.
    pub fn step(&mut self, vehicles: &[E2Vehicle], dt: f64) -> LaneAreaStep {
        let (s, e) = (self.start, self.end);
        self.seen_now.clear();
        let mut out = LaneAreaStep::default();
        let (mut covered, mut speed_time, mut time) = (0.0, 0.0, 0.0);
        for v in vehicles {
            let entered_behind = v.prev_front - v.length >= e;
            if v.front <= s || entered_behind {
                continue;
            }
            let length_on = ((v.front - s).min(v.length) + (e - v.front).min(0.0)).max(0.0);
            if v.front - v.length < e {
                out.vehicle_number += 1;
            }
            let t = self.time_on(v, dt);
            covered += length_on;
            speed_time += v.speed * t;
            time += t;
            if let Some(sums) = &mut self.interval {
                sums.seen.insert(v.key);
            }
            self.seen_now.push(Seen {
                key: v.key,
                dist_to_end: e - v.front,
                length_on,
                speed: v.speed,
            });
        }
        out.occupancy_pct = covered / (e - s) * 100.0;
        out.mean_speed = (!self.seen_now.is_empty() && time > 0.0).then(|| speed_time / time);

        // Jams, nearest the end first (a stable sort keeps equal distances in input order).
        self.seen_now
            .sort_by(|a, b| a.dist_to_end.total_cmp(&b.dist_to_end));
        let dt_ms = millis(dt);
        self.next_halting.clear();
        let mut longest = 0.0f64;
        let mut run: Option<(Seen, Seen, u32)> = None;
        let mut close = |run: &mut Option<(Seen, Seen, u32)>, out: &mut LaneAreaStep| {
            if let Some((first, last, n)) = run.take() {
                let m = last.dist_to_end.max(0.0) - first.dist_to_end.max(0.0) + last.length_on;
                out.jam_length_m += m;
                out.jam_length_vehicles += n;
                longest = longest.max(m);
            }
        };
        for v in &self.seen_now {
            let mut jammed = false;
            if v.speed < self.speed_threshold {
                out.halting_number += 1;
                let before = self
                    .halting
                    .iter()
                    .find(|(k, _)| *k == v.key)
                    .map_or(0, |(_, ms)| *ms);
                let halted = before + dt_ms;
                self.next_halting.push((v.key, halted));
                jammed = halted > self.time_threshold_ms;
            }
            if jammed {
                run = Some(match run {
                    Some((first, _, n)) => (first, *v, n + 1),
                    None => (*v, *v, 1),
                });
            } else {
                close(&mut run, &mut out);
            }
        }
        close(&mut run, &mut out);
        std::mem::swap(&mut self.halting, &mut self.next_halting);

        if let Some(sums) = &mut self.interval {
            sums.steps += 1;
            sums.halting += u64::from(out.halting_number);
            sums.occupancy += out.occupancy_pct;
            sums.max_jam_sum += longest;
            sums.max_jam = sums.max_jam.max(longest);
            sums.speed_time += speed_time;
            sums.time += time;
        }
        out
    }

    /// The aggregate since the last call (or since the start), which starts
    /// a new interval. Halting times carry over, as in SUMO. All zero for a
    /// [`LaneAreaCollector::last_steps_only`] collector.
    pub fn take_interval(&mut self) -> LaneAreaInterval {
        let sums = self
            .interval
            .as_mut()
            .map(std::mem::take)
            .unwrap_or_default();
        let per_step = |x: f64| {
            if sums.steps == 0 {
                0.0
            } else {
                x / f64::from(sums.steps)
            }
        };
        LaneAreaInterval {
            mean_halting: per_step(sums.halting as f64),
            max_jam_length_m: sums.max_jam,
            mean_jam_length_m: per_step(sums.max_jam_sum),
            mean_occupancy_pct: per_step(sums.occupancy),
            mean_speed: (sums.time > 0.0).then(|| sums.speed_time / sums.time),
            vehicles_seen: sums.seen.len() as u32,
            steps: sums.steps,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn speed_score_cases() {
        let empty = DetectorInterval {
            count: 0,
            mean_speed: 0.0,
            occupancy: 0.1,
        };
        let queue = DetectorInterval {
            count: 0,
            mean_speed: 0.0,
            occupancy: 0.5,
        };
        let fast = DetectorInterval {
            count: 3,
            mean_speed: 20.0,
            occupancy: 0.1,
        };
        let slow = DetectorInterval {
            count: 3,
            mean_speed: 5.0,
            occupancy: 0.4,
        };
        assert_eq!(speed_score(&empty, 13.9), 1.0);
        assert_eq!(speed_score(&queue, 13.9), 0.0);
        assert_eq!(speed_score(&fast, 13.9), 1.0);
        assert!((speed_score(&slow, 10.0) - 0.5).abs() < 1e-12);
        assert!((detector_reward(10, 0.6, 0.5) - 0.02).abs() < 1e-12);
    }

    fn detector(start: f64, end: f64) -> LaneAreaDetector {
        LaneAreaDetector {
            id: "d".into(),
            lane: "l_0".into(),
            lane_index: 0,
            start,
            end,
            period: None,
            speed_threshold: 0.1,
            time_threshold: 1.0,
            jam_threshold: 10.0,
            roles: vec![],
            extends: None,
        }
    }

    fn car(key: u64, prev_front: f64, front: f64, speed: f64) -> E2Vehicle {
        E2Vehicle {
            key,
            front,
            prev_front,
            length: 5.0,
            speed,
        }
    }

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-9
    }

    #[test]
    fn standing_queue_becomes_a_jam_after_the_time_threshold() {
        let mut c = LaneAreaCollector::new(&detector(0.0, 100.0));
        // A waits at the stop line; B joins 2.5 m behind it one step later;
        // C drives by upstream.
        let a = car(1, 100.0, 100.0, 0.0);
        let b = car(2, 92.5, 92.5, 0.0);
        let s1 = c.step(&[a], 1.0);
        assert_eq!((s1.halting_number, s1.vehicle_number), (1, 1));
        // Halting for 1 s is not more than timeThreshold: no jam yet.
        assert_eq!((s1.jam_length_vehicles, s1.jam_length_m), (0, 0.0));
        assert!(close(s1.occupancy_pct, 5.0));
        assert_eq!(s1.mean_speed, Some(0.0));

        let s2 = c.step(&[a, b, car(3, 40.0, 50.0, 10.0)], 1.0);
        assert_eq!((s2.halting_number, s2.vehicle_number), (2, 3));
        assert_eq!(s2.approaching(), 1);
        // A is jammed, B only started halting: the jam is A alone.
        assert_eq!(s2.jam_length_vehicles, 1);
        assert!(close(s2.jam_length_m, 5.0));
        assert!(close(s2.occupancy_pct, 15.0));
        assert!(close(s2.mean_speed.unwrap(), 10.0 / 3.0));

        let s3 = c.step(&[b, a], 1.0);
        // From A's front at the end to B's back: 12.5 m, input order aside.
        assert_eq!(s3.jam_length_vehicles, 2);
        assert!(close(s3.jam_length_m, 12.5));

        let i = c.take_interval();
        assert_eq!(i.steps, 3);
        assert_eq!(i.vehicles_seen, 3);
        assert!(close(i.mean_halting, 5.0 / 3.0));
        assert!(close(i.max_jam_length_m, 12.5));
        assert!(close(i.mean_jam_length_m, (0.0 + 5.0 + 12.5) / 3.0));
        assert!(close(i.mean_occupancy_pct, (5.0 + 15.0 + 10.0) / 3.0));
        // 10 m/s for 1 s out of 6 vehicle-seconds.
        assert!(close(i.mean_speed.unwrap(), 10.0 / 6.0));
        // A new interval starts empty, but halting times carry over.
        let s4 = c.step(&[a], 1.0);
        assert_eq!(s4.jam_length_vehicles, 1);
        let i2 = c.take_interval();
        assert_eq!((i2.steps, i2.vehicles_seen), (1, 1));
    }

    #[test]
    fn a_moving_car_splits_a_queue_into_two_jams() {
        let mut c = LaneAreaCollector::new(&detector(0.0, 100.0));
        let queue = [
            car(1, 100.0, 100.0, 0.0),
            car(2, 90.0, 90.5, 0.5),
            car(3, 80.0, 80.0, 0.0),
            car(4, 72.5, 72.5, 0.0),
        ];
        c.step(&queue, 1.0);
        let s = c.step(&queue, 1.0);
        // Car 2 crawls at 0.5 m/s: not halting, so it ends the first jam.
        assert_eq!(s.halting_number, 3);
        assert_eq!(s.jam_length_vehicles, 3);
        // Jams [car 1] = 5 m and [cars 3, 4] = 20 + 7.5 + 5 − 20 = 12.5 m.
        assert!(close(s.jam_length_m, 5.0 + 12.5));
        let i = c.take_interval();
        assert!(close(i.max_jam_length_m, 12.5));
        assert!(close(i.mean_jam_length_m, 12.5 / 2.0));
    }

    #[test]
    fn entering_and_leaving_vehicles_count_for_part_of_the_step() {
        let mut c = LaneAreaCollector::new(&detector(50.0, 100.0));
        // Front crosses the start half-way through the step.
        let entering = car(1, 45.0, 55.0, 10.0);
        // Back crosses the end 0.3 s into the step; it is no longer on the
        // detector but still counted in this step (as SUMO does).
        let leaving = car(2, 102.0, 112.0, 10.0);
        // Drove onto the lane behind the detector, or has not reached it.
        let behind = car(3, 106.0, 116.0, 10.0);
        let before = car(4, 40.0, 50.0, 10.0);
        let s = c.step(&[entering, leaving, behind, before], 1.0);
        assert_eq!(s.vehicle_number, 1);
        assert_eq!(s.halting_number, 0);
        // The entering car covers 5 m of 50; the leaving one nothing.
        assert!(close(s.occupancy_pct, 10.0));
        assert!(close(s.mean_speed.unwrap(), 10.0));
        let i = c.take_interval();
        assert_eq!(i.vehicles_seen, 2);
        assert!(close(i.mean_speed.unwrap(), 10.0));
        // An empty detector has no mean speed, as TraCI's −1.
        assert_eq!(c.step(&[], 1.0).mean_speed, None);
        assert_eq!(c.take_interval().mean_speed, None);
    }

    #[test]
    fn a_last_steps_only_collector_reads_the_same_last_steps() {
        let d = detector(0.0, 100.0);
        let (mut full, mut last) = (
            LaneAreaCollector::new(&d),
            LaneAreaCollector::last_steps_only(&d),
        );
        let a = car(1, 100.0, 100.0, 0.0);
        let b = car(2, 60.0, 61.0, 1.0);
        for vehicles in [vec![a], vec![a, b], vec![a, b], vec![b], vec![]] {
            assert_eq!(full.step(&vehicles, 1.0), last.step(&vehicles, 1.0));
        }
        assert_eq!(full.take_interval().steps, 5);
        assert_eq!(last.take_interval(), LaneAreaInterval::default());
    }

    #[test]
    fn halting_times_are_counted_in_whole_milliseconds() {
        // Ten steps of 0.1 s make exactly 1 s, which is not above the threshold.
        let mut c = LaneAreaCollector::new(&detector(0.0, 100.0));
        let a = car(1, 100.0, 100.0, 0.0);
        for _ in 0..10 {
            assert_eq!(c.step(&[a], 0.1).jam_length_vehicles, 0);
        }
        assert_eq!(c.step(&[a], 0.1).jam_length_vehicles, 1);
    }
}
