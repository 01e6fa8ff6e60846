//! Detector readings, the speed score, rewards and trip measures: the numbers
//! both backends produce and the learner consumes.

use serde::{Deserialize, Serialize};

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
}
