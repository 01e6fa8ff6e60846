//! SUMO's default car-following model (`MSCFModel_Krauss`) under SUMO's default
//! semi-implicit Euler position update, written as SUMO computes it so that
//! the two backends agree vehicle by vehicle where their inputs agree.

/// Slack SUMO subtracts from every stopping gap (`NUMERICAL_EPS`).
pub const NUMERICAL_EPS: f64 = 0.001;

/// SUMO's `EMERGENCY_DECEL_AMPLIFIER`: emergency braking asks a bit more than needed.
const EMERGENCY_DECEL_AMPLIFIER: f64 = 1.2;

/// One vehicle type's car-following parameters, resolved once per vehicle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Krauss {
    /// Maximum acceleration in m/s².
    pub accel: f64,
    /// Comfortable deceleration in m/s²; also the leader's assumed braking.
    pub decel: f64,
    /// Maximum physical deceleration in m/s² (SUMO's passenger default 9).
    pub emergency_decel: f64,
    /// Driver imperfection (dawdling) in [0, 1].
    pub sigma: f64,
    /// Desired time headway in s.
    pub tau: f64,
}

impl Krauss {
    /// Distance needed to stop from `speed` braking `decel·dt` per step (SUMO's `brakeGapEuler`, headway 0).
    #[inline]
    pub fn brake_gap(speed: f64, decel: f64, dt: f64) -> f64 {
        let reduction = decel * dt;
        let steps = (speed / reduction).floor();
        dt * (steps * speed - reduction * steps * (steps + 1.0) / 2.0)
    }

    /// Highest speed from which the vehicle can still stop within `gap`
    /// (SUMO's `maximumSafeStopSpeedEuler`).
    #[inline]
    pub fn safe_stop_speed(&self, gap: f64, headway: f64, dt: f64) -> f64 {
        let g = gap - NUMERICAL_EPS;
        if g <= 0.0 {
            return 0.0;
        }
        let b = self.decel * dt;
        let t = headway;
        let s = dt;
        let n =
            (0.5 - (t + (s * s + 4.0 * (s * (2.0 * g / b - t) + t * t)).sqrt() * -0.5) / s).floor();
        let h = 0.5 * n * (n - 1.0) * b * s + n * b * t;
        let r = (g - h) / (n * s + t);
        (n * b + r).max(0.0)
    }

    /// Speed toward a stop point `gap` metres ahead (SUMO's `stopSpeed`: headway
    /// is the step length, so the stop is approached with uniform braking).
    #[inline]
    pub fn stop_speed(&self, speed: f64, gap: f64, max_speed: f64, dt: f64) -> f64 {
        self.safe_stop_speed(gap, dt, dt)
            .min(self.max_next_speed(speed, max_speed, dt))
    }

    /// SUMO's `maximumSafeFollowSpeed`, with its emergency-braking correction.
    #[inline]
    pub fn safe_follow_speed(
        &self,
        gap: f64,
        speed: f64,
        leader_speed: f64,
        leader_decel: f64,
        dt: f64,
    ) -> f64 {
        let mut x = self.safe_stop_speed(
            gap + Self::brake_gap(leader_speed, self.decel.max(leader_decel), dt),
            self.tau,
            dt,
        );
        if self.decel != self.emergency_decel {
            let orig_safe_decel = (speed - x) / dt;
            if orig_safe_decel > self.decel + NUMERICAL_EPS {
                let safe_decel = (EMERGENCY_DECEL_AMPLIFIER
                    * self.emergency_deceleration(gap, speed, leader_speed, leader_decel))
                .max(self.decel)
                .min(orig_safe_decel);
                x = (speed - safe_decel * dt).max(0.0);
            }
        }
        x
    }

    /// SUMO's `calculateEmergencyDeceleration`.
    fn emergency_deceleration(
        &self,
        gap: f64,
        speed: f64,
        leader_speed: f64,
        leader_decel: f64,
    ) -> f64 {
        let leader_brake = 0.5 * leader_speed * leader_speed / leader_decel;
        let b1 = 0.5 * speed * speed / (gap + leader_brake);
        if b1 <= leader_decel {
            return b1;
        }
        if gap <= 0.0 {
            // SUMO returns a negative value here, which the caller's max() turns into `decel`.
            return -self.emergency_decel;
        }
        0.5 * (speed * speed - leader_speed * leader_speed) / gap
    }

    /// Krauss's follow speed: safe speed capped by what the vehicle can reach.
    #[inline]
    pub fn follow_speed(
        &self,
        speed: f64,
        gap: f64,
        leader_speed: f64,
        leader_decel: f64,
        max_speed: f64,
        dt: f64,
    ) -> f64 {
        self.safe_follow_speed(gap, speed, leader_speed, leader_decel, dt)
            .min(self.max_next_speed(speed, max_speed, dt))
    }

    #[inline]
    pub fn max_next_speed(&self, speed: f64, max_speed: f64, dt: f64) -> f64 {
        (speed + self.accel * dt).min(max_speed)
    }

    /// SUMO's `freeSpeed`: the highest speed from which the vehicle can slow to
    /// `max_speed` within `seen` metres.
    #[inline]
    pub fn free_speed(&self, seen: f64, max_speed: f64, dt: f64) -> f64 {
        let v = max_speed * dt;
        if seen < v {
            return max_speed;
        }
        let b = self.decel * dt * dt;
        let y = (((b + 2.0 * v) * (b + 2.0 * v) + 8.0 * b * seen).sqrt() - b) * 0.5 - v;
        let y = (y / b).max(0.0);
        let y_full = y.floor();
        let exact =
            (y_full * y_full + y_full) * 0.5 * b + y_full * v + if y > y_full { v } else { 0.0 };
        (seen - exact).max(0.0) / dt / (y_full + 1.0) + y_full * self.decel * dt + max_speed
    }

    /// SUMO's `finalizeSpeed` for Krauss: bound the planned speed `v_pos` by the
    /// vehicle's acceleration and deceleration and by `lane_max` (the lane's
    /// limit times the speed factor), then dawdle with the uniform draw `u` in [0, 1).
    /// Braking below the comfortable bound is allowed down to `v_pos`, so a
    /// vehicle that must stop (red light, leader) always does.
    #[inline]
    pub fn finalize_speed(
        &self,
        speed: f64,
        v_pos: f64,
        lane_max: f64,
        type_max: f64,
        dt: f64,
        u: f64,
    ) -> f64 {
        let v_min_normal = (speed - self.decel * dt).max(0.0);
        let v_min = v_min_normal.min(v_pos.max(0.0));
        let v_max = lane_max
            .min(self.max_next_speed(speed, type_max, dt))
            .min(v_pos)
            .max(v_min);
        self.dawdle(v_max, u, dt).max(v_min)
    }

    /// SUMO's `dawdle2`: a random slow-down of up to `sigma·accel·dt`
    /// (proportionally less when slower than `accel`, so a starting car starts).
    #[inline]
    pub fn dawdle(&self, speed: f64, u: f64, dt: f64) -> f64 {
        let v = if speed < self.accel {
            speed - dt * self.sigma * speed * u
        } else {
            speed - dt * self.sigma * self.accel * u
        };
        v.max(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn car() -> Krauss {
        Krauss {
            accel: 2.6,
            decel: 4.5,
            emergency_decel: 9.0,
            sigma: 0.5,
            tau: 1.0,
        }
    }

    #[test]
    fn stops_within_the_gap() {
        let k = car();
        let dt = 0.75;
        // Approaching a stop line from 13.89 m/s: the vehicle never passes it.
        let mut v = 13.89;
        let mut pos = 0.0;
        let line = 60.0;
        for _ in 0..200 {
            let vp = k.stop_speed(v, line - pos, 13.89, dt);
            v = k.finalize_speed(v, vp, 13.89, 55.0, dt, 0.0);
            pos += v * dt;
            assert!(pos <= line, "passed the stop line: {pos}");
        }
        assert!(v < 0.01 && line - pos < 1.0, "v {v} pos {pos}");
    }

    #[test]
    fn follower_never_hits_a_braking_leader() {
        let k = car();
        let dt = 1.0;
        let (mut xl, mut vl) = (30.0, 13.0);
        let (mut xf, mut vf) = (0.0, 13.0);
        for step in 0..100 {
            let gap = xl - 5.0 - 2.5 - xf;
            let vp = k.follow_speed(vf, gap, vl, 4.5, 13.9, dt);
            vf = k.finalize_speed(vf, vp, 13.9, 55.0, dt, 0.5);
            // The leader brakes at full comfortable deceleration after 5 steps.
            if step > 5 {
                vl = (vl - 4.5 * dt).max(0.0);
            }
            xl += vl * dt;
            xf += vf * dt;
            assert!(xl - 5.0 - xf >= 0.0, "collision at step {step}");
        }
    }

    #[test]
    fn dawdling_slows_by_at_most_sigma_accel_dt() {
        let k = car();
        assert_eq!(k.dawdle(10.0, 0.0, 1.0), 10.0);
        assert!((k.dawdle(10.0, 1.0, 1.0) - (10.0 - 0.5 * 2.6)).abs() < 1e-12);
        assert!((k.dawdle(2.0, 1.0, 1.0) - 1.0).abs() < 1e-12);
    }
}
