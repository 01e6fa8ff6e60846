//! The discount-factor schedule, applied per episode across the experiment.
//!
//! A critic trained with a high gamma from the start diverges: its targets
//! bootstrap on its own untrained values. The schedule starts myopic
//! (gamma 0, the critic learns immediate rewards), then rises toward 0.9 with
//! periodic partial drops that let the critic settle before it reaches further.

use serde::{Deserialize, Serialize};

/// Knots `(episode, gamma)` with linear interpolation between them and flat
/// extension beyond the first and last knot.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct GammaSchedule {
    /// Strictly increasing episodes, each gamma in [0, 1).
    pub knots: Vec<(u64, f64)>,
}

impl Default for GammaSchedule {
    fn default() -> Self {
        GammaSchedule {
            knots: vec![
                (0, 0.0),
                (20, 0.5),
                (21, 0.3),
                (40, 0.7),
                (41, 0.5),
                (60, 0.8),
                (61, 0.65),
                (80, 0.9),
            ],
        }
    }
}

impl GammaSchedule {
    /// Checks the knots; the message names the offending knot.
    pub fn validate(&self) -> Result<(), String> {
        if self.knots.is_empty() {
            return Err(
                "gamma schedule has no knots, expected at least one (episode, gamma)".into(),
            );
        }
        for (i, &(e, g)) in self.knots.iter().enumerate() {
            if !(0.0..1.0).contains(&g) {
                return Err(format!(
                    "gamma knot {i} (episode {e}): gamma {g}, expected a value in [0, 1)"
                ));
            }
            if i > 0 && e <= self.knots[i - 1].0 {
                return Err(format!(
                    "gamma knot {i}: episode {e} after episode {}, expected strictly increasing episodes",
                    self.knots[i - 1].0
                ));
            }
        }
        Ok(())
    }

    /// Gamma for `episode`. An empty schedule (rejected by `validate`) reads as 0.
    pub fn gamma(&self, episode: u64) -> f64 {
        let (Some(first), Some(last)) = (self.knots.first(), self.knots.last()) else {
            return 0.0;
        };
        if episode <= first.0 {
            return first.1;
        }
        if episode >= last.0 {
            return last.1;
        }
        let i = self.knots.partition_point(|k| k.0 <= episode);
        let (e0, g0) = self.knots[i - 1];
        let (e1, g1) = self.knots[i];
        g0 + (g1 - g0) * (episode - e0) as f64 / (e1 - e0) as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_and_is_flat_beyond_the_ends() {
        let s = GammaSchedule {
            knots: vec![(10, 0.2), (20, 0.6), (30, 0.4)],
        };
        s.validate().unwrap();
        assert_eq!(s.gamma(0), 0.2);
        assert_eq!(s.gamma(10), 0.2);
        assert!((s.gamma(15) - 0.4).abs() < 1e-12);
        assert!((s.gamma(20) - 0.6).abs() < 1e-12);
        assert!((s.gamma(25) - 0.5).abs() < 1e-12);
        assert_eq!(s.gamma(30), 0.4);
        assert_eq!(s.gamma(1_000_000), 0.4);
    }

    #[test]
    fn default_rises_with_drops_to_ninety_percent() {
        let s = GammaSchedule::default();
        s.validate().unwrap();
        assert_eq!(s.gamma(0), 0.0);
        assert!(s.gamma(21) < s.gamma(20), "expected a partial drop");
        assert!((s.gamma(10_000) - 0.9).abs() < 1e-12);
        assert!((0..200).all(|e| s.gamma(e) < 0.9 + 1e-12));
    }

    #[test]
    fn rejects_bad_knots() {
        let unsorted = GammaSchedule {
            knots: vec![(5, 0.1), (5, 0.2)],
        };
        assert!(unsorted
            .validate()
            .unwrap_err()
            .contains("strictly increasing"));
        let one = GammaSchedule {
            knots: vec![(0, 1.0)],
        };
        assert!(one.validate().unwrap_err().contains("[0, 1)"));
        assert!(GammaSchedule { knots: vec![] }.validate().is_err());
    }
}
