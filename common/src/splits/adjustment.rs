//! The cycle-preserving phase adjustment, the paper's action.
//!
//! For junction j with controlled phases P and controlled cycle time
//! C = Σ d_p, factors a_p give new durations
//! `d'_p = 0.2·d_p + 0.8·C·a_p / Σ_{q∈P} a_q`, so Σ d'_p = C and every phase
//! keeps at least 20 % of its own duration. Uncontrolled phases (inter-phases,
//! phases of 2 s or less) keep their duration.
//!
//! One formula, two views: [`adjust_group`] / [`PhaseLayout::adjust`] in f64
//! with guards against non-positive factors (the classical controllers'
//! weights), and [`PhaseAdjustment`] in f32 as the actor's last layer
//! (its factors are clipped to be positive before it), whose ratios
//! [`adjusted_durations`] turns into durations.

use serde::{Deserialize, Serialize};

use crate::model::Scenario;

/// Share of each phase's own duration that it always keeps.
pub const MIN_SHARE: f64 = 0.2;

/// One controlled traffic light's phases, as the action vector sees them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TlPhases {
    pub tl_id: String,
    /// Index into `Net::tl_logics`.
    pub tl_index: usize,
    /// Every phase's own duration, in program order.
    pub durations: Vec<f64>,
    /// Whether greenwave adjusts each phase.
    pub controlled: Vec<bool>,
}

impl TlPhases {
    pub fn n_controlled(&self) -> usize {
        self.controlled.iter().filter(|c| **c).count()
    }
}

/// The layout of the action vector: controlled traffic lights in scenario
/// order, each contributing one factor per controlled phase.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PhaseLayout {
    pub tls: Vec<TlPhases>,
}

impl PhaseLayout {
    pub fn from_scenario(scenario: &Scenario) -> PhaseLayout {
        let tls = scenario
            .controlled_tls
            .iter()
            .map(|&i| {
                let logic = &scenario.net.tl_logics[i];
                TlPhases {
                    tl_id: logic.id.clone(),
                    tl_index: i,
                    durations: logic.phases.iter().map(|p| p.duration).collect(),
                    controlled: logic.phases.iter().map(|p| p.is_controlled()).collect(),
                }
            })
            .collect();
        PhaseLayout { tls }
    }

    /// Length of the action vector.
    pub fn n_actions(&self) -> usize {
        self.tls.iter().map(TlPhases::n_controlled).sum()
    }

    /// The controlled phases' own durations, in action order.
    pub fn controlled_durations(&self) -> Vec<f64> {
        self.tls
            .iter()
            .flat_map(|t| {
                t.durations
                    .iter()
                    .zip(&t.controlled)
                    .filter(|(_, c)| **c)
                    .map(|(d, _)| *d)
            })
            .collect()
    }

    /// For each action, the index of its traffic light in `tls`.
    pub fn action_groups(&self) -> Vec<usize> {
        self.tls
            .iter()
            .enumerate()
            .flat_map(|(g, t)| std::iter::repeat_n(g, t.n_controlled()))
            .collect()
    }

    /// New durations of every phase of every controlled traffic light, from one
    /// factor per controlled phase. Non-positive or non-finite factors are
    /// treated as zero weight; a junction whose weights are all zero keeps its
    /// own durations.
    pub fn adjust(&self, factors: &[f64]) -> Vec<Vec<f64>> {
        assert_eq!(
            factors.len(),
            self.n_actions(),
            "one factor per controlled phase"
        );
        let mut k = 0;
        self.tls
            .iter()
            .map(|t| {
                let n = t.n_controlled();
                let own: Vec<f64> = t
                    .durations
                    .iter()
                    .zip(&t.controlled)
                    .filter(|(_, c)| **c)
                    .map(|(d, _)| *d)
                    .collect();
                let weights: Vec<f64> = factors[k..k + n]
                    .iter()
                    .map(|a| if a.is_finite() && *a > 0.0 { *a } else { 0.0 })
                    .collect();
                k += n;
                let new = adjust_group(&own, &weights);
                let mut it = new.into_iter();
                t.durations
                    .iter()
                    .zip(&t.controlled)
                    .map(|(d, c)| {
                        if *c {
                            it.next().expect("one new duration per controlled phase")
                        } else {
                            *d
                        }
                    })
                    .collect()
            })
            .collect()
    }

    /// Each controlled phase's new duration over its own (in action order),
    /// from every phase's durations in layout order ([`PhaseLayout::adjust`]'s
    /// output): the ratios a transition stores as its action.
    pub fn ratios(&self, durations: &[Vec<f64>]) -> Vec<f32> {
        self.tls
            .iter()
            .zip(durations)
            .flat_map(|(t, new)| {
                t.durations
                    .iter()
                    .zip(new)
                    .zip(&t.controlled)
                    .filter(|(_, c)| **c)
                    .map(|((own, new), _)| (new / own) as f32)
                    .collect::<Vec<_>>()
            })
            .collect()
    }

    /// The factors that leave every phase at its own duration (a_p ∝ d_p).
    pub fn identity_factors(&self) -> Vec<f64> {
        self.tls
            .iter()
            .flat_map(|t| {
                let c: f64 = t
                    .durations
                    .iter()
                    .zip(&t.controlled)
                    .filter(|(_, c)| **c)
                    .map(|(d, _)| *d)
                    .sum();
                t.durations
                    .iter()
                    .zip(&t.controlled)
                    .filter(|(_, c)| **c)
                    .map(move |(d, _)| d / c)
                    .collect::<Vec<_>>()
            })
            .collect()
    }
}

/// The phase adjustment for one junction's controlled phases.
pub fn adjust_group(durations: &[f64], weights: &[f64]) -> Vec<f64> {
    let cycle: f64 = durations.iter().sum();
    let total: f64 = weights.iter().sum();
    if total <= 0.0 || !total.is_finite() {
        return durations.to_vec();
    }
    durations
        .iter()
        .zip(weights)
        .map(|(d, a)| MIN_SHARE * d + (1.0 - MIN_SHARE) * cycle * a / total)
        .collect()
}

/// The phase adjustment as the actor's last layer sees it: with factors `a`,
/// ratio_p = d'_p / d_p = 0.2 + gain_p · a_p / Σ_{q∈g(p)} a_q, where
/// gain_p = 0.8 · C_g / d_p. Precomputed once per layout.
#[derive(Debug, Clone, PartialEq)]
pub struct PhaseAdjustment {
    /// For each action, the index of its junction group (traffic light).
    pub groups: Vec<usize>,
    /// Number of groups (traffic lights in the layout, even those without
    /// controlled phases, so indices match `PhaseLayout::tls`).
    pub n_groups: usize,
    /// 0.8 · C_g / d_p per action.
    pub gain: Vec<f32>,
}

impl PhaseAdjustment {
    pub fn from_layout(layout: &PhaseLayout) -> Result<PhaseAdjustment, String> {
        let durations = layout.controlled_durations();
        let groups = layout.action_groups();
        let n_groups = layout.tls.len();
        let mut cycle = vec![0.0f64; n_groups];
        for (d, &g) in durations.iter().zip(&groups) {
            if !(d.is_finite() && *d > 0.0) {
                return Err(format!(
                    "traffic light '{}': controlled phase duration {d} s, expected a positive number",
                    layout.tls[g].tl_id
                ));
            }
            cycle[g] += d;
        }
        let gain = durations
            .iter()
            .zip(&groups)
            .map(|(d, &g)| ((1.0 - MIN_SHARE) * cycle[g] / d) as f32)
            .collect();
        Ok(PhaseAdjustment {
            groups,
            n_groups,
            gain,
        })
    }

    pub fn n_actions(&self) -> usize {
        self.groups.len()
    }

    /// Ratios from positive factors (one row).
    pub fn apply(&self, factors: &[f32]) -> Vec<f32> {
        let mut sums = vec![0.0f32; self.n_groups];
        for (a, &g) in factors.iter().zip(&self.groups) {
            sums[g] += a;
        }
        factors
            .iter()
            .zip(&self.groups)
            .zip(&self.gain)
            .map(|((a, &g), k)| MIN_SHARE as f32 + k * a / sums[g])
            .collect()
    }
}

/// Turns the actor's ratios into every phase's duration of every controlled
/// traffic light (ratio × own duration for controlled phases, own duration
/// for the others), in `layout` order.
pub fn adjusted_durations(layout: &PhaseLayout, ratios: &[f32]) -> Result<Vec<Vec<f64>>, String> {
    if ratios.len() != layout.n_actions() {
        return Err(format!(
            "{} duration ratios, expected one per controlled phase ({})",
            ratios.len(),
            layout.n_actions()
        ));
    }
    if let Some(r) = ratios.iter().find(|r| !(r.is_finite() && **r > 0.0)) {
        return Err(format!("duration ratio {r}, expected a positive number"));
    }
    let mut it = ratios.iter();
    Ok(layout
        .tls
        .iter()
        .map(|t| {
            t.durations
                .iter()
                .zip(&t.controlled)
                .map(|(d, &c)| {
                    if c {
                        d * f64::from(*it.next().expect("length checked above"))
                    } else {
                        *d
                    }
                })
                .collect()
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn layout() -> PhaseLayout {
        PhaseLayout {
            tls: vec![
                TlPhases {
                    tl_id: "a".into(),
                    tl_index: 0,
                    durations: vec![15.0, 5.0, 70.0, 5.0],
                    controlled: vec![true, false, true, false],
                },
                TlPhases {
                    tl_id: "b".into(),
                    tl_index: 1,
                    durations: vec![30.0, 3.0, 20.0, 3.0, 10.0, 2.0],
                    controlled: vec![true, false, true, false, true, false],
                },
            ],
        }
    }

    #[test]
    fn keeps_every_cycle_and_twenty_percent() {
        let l = layout();
        for factors in [
            vec![1.0, 1.0, 1.0, 1.0, 1.0],
            vec![0.2, 3.0, 3.0, 0.2, 0.2],
            vec![3.0, 0.0, 1e-9, 1e-9, 5.0],
            vec![0.5, 0.7, 2.9, 1.1, 0.3],
        ] {
            let new = l.adjust(&factors);
            for (t, d) in l.tls.iter().zip(&new) {
                let own: f64 = t.durations.iter().sum();
                let got: f64 = d.iter().sum();
                assert!(
                    (own - got).abs() < 1e-9,
                    "cycle {own} became {got} for {factors:?}"
                );
                for ((o, n), c) in t.durations.iter().zip(d).zip(&t.controlled) {
                    assert!(*n >= 0.2 * o - 1e-12, "phase {o} fell to {n}");
                    if !c {
                        assert_eq!(o, n, "an uncontrolled phase changed");
                    }
                }
            }
        }
    }

    #[test]
    fn hand_computed_example() {
        // C = 85; a = (1, 1): d' = 0.2·15 + 0.8·85/2 = 37, 0.2·70 + 34 = 48.
        let new = adjust_group(&[15.0, 70.0], &[1.0, 1.0]);
        assert!(
            (new[0] - 37.0).abs() < 1e-12 && (new[1] - 48.0).abs() < 1e-12,
            "{new:?}"
        );
    }

    #[test]
    fn identity_factors_give_own_durations() {
        let l = layout();
        let new = l.adjust(&l.identity_factors());
        for (t, d) in l.tls.iter().zip(&new) {
            for (o, n) in t.durations.iter().zip(d) {
                assert!((o - n).abs() < 1e-9);
            }
        }
        assert_eq!(l.n_actions(), 5);
        assert_eq!(l.action_groups(), vec![0, 0, 1, 1, 1]);
    }

    /// A layout whose last junction ends on a controlled phase.
    fn actor_layout() -> PhaseLayout {
        let mut l = layout();
        l.tls[1].durations.pop();
        l.tls[1].controlled.pop();
        l
    }

    #[test]
    fn adjustment_matches_phase_layout() {
        let l = actor_layout();
        let adj = PhaseAdjustment::from_layout(&l).unwrap();
        let factors = [0.5f32, 2.0, 3.0, 0.2, 1.1];
        let ratios = adj.apply(&factors);
        let got = adjusted_durations(&l, &ratios).unwrap();
        let want = l.adjust(&factors.map(f64::from));
        for (g, w) in got.iter().flatten().zip(want.iter().flatten()) {
            assert!((g - w).abs() < 1e-4, "{got:?} vs {want:?}");
        }
    }

    #[test]
    fn bad_ratio_count_is_an_error() {
        let err = adjusted_durations(&actor_layout(), &[1.0]).unwrap_err();
        assert!(
            err.contains("expected one per controlled phase (5)"),
            "{err}"
        );
    }
}
