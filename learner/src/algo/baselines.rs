//! The non-learning controllers of the comparison, as the learner holds
//! them: `random`, `fixed` and `webster`. They go through the same pipeline
//! as DDPG (workers, seeds, paired baseline, transitions, episode records)
//! so their measures compare one to one; the learner never updates them.
//! Their policy bytes are a small JSON object (`common::policies::BaselinePolicy`)
//! carrying what the workers need.

use std::collections::BTreeSet;

use anyhow::{bail, Result};
use common::model::Scenario;
use common::policies::{BaselinePolicy, WebsterLane, WebsterPlan};
use common::splits::adjustment::PhaseLayout;

use crate::algo::replay::Batch;
use crate::algo::{Algo, Algorithm, StepStats};

/// Saturation flow of one lane in vehicles per hour of green (the usual
/// planning value for a through lane).
pub const SATURATION_FLOW_VEH_H: f64 = 1800.0;

/// For every controlled phase (action order), the incoming lanes green in it
/// (lanes of the connections whose link shows `G` or `g`), each with the
/// indices of the detectors on it and the phase's share of its flow: own
/// duration over the summed own durations of the controlled phases the
/// lane is green in.
pub fn webster_plan(scenario: &Scenario, layout: &PhaseLayout) -> WebsterPlan {
    let net = &scenario.net;
    let mut phases = Vec::with_capacity(layout.n_actions());
    for t in &layout.tls {
        let logic = &net.tl_logics[t.tl_index];
        // (own duration, green incoming lanes) of each controlled phase.
        let green_lanes: Vec<(f64, BTreeSet<usize>)> = logic
            .phases
            .iter()
            .zip(&t.controlled)
            .filter(|(_, c)| **c)
            .map(|(phase, _)| {
                let green: Vec<bool> = phase.state.chars().map(|c| c == 'G' || c == 'g').collect();
                let lanes = net
                    .connections
                    .iter()
                    .filter(|c| c.tl == Some(t.tl_index))
                    .filter(|c| {
                        c.link_index
                            .is_some_and(|li| green.get(li as usize).copied().unwrap_or(false))
                    })
                    .filter_map(|c| {
                        net.edges
                            .get(c.from_edge)?
                            .lanes
                            .get(c.from_lane as usize)
                            .copied()
                    })
                    .collect();
                (phase.duration, lanes)
            })
            .collect();
        for (own, lanes) in &green_lanes {
            phases.push(
                lanes
                    .iter()
                    .map(|&lane| {
                        let served: f64 = green_lanes
                            .iter()
                            .filter(|(_, l)| l.contains(&lane))
                            .map(|(d, _)| d)
                            .sum();
                        WebsterLane {
                            detectors: scenario
                                .detectors
                                .iter()
                                .enumerate()
                                .filter(|(_, d)| d.lane_index == lane)
                                .map(|(i, _)| i as u32)
                                .collect(),
                            share: own / served,
                        }
                    })
                    .collect(),
            );
        }
    }
    WebsterPlan {
        saturation_flow_veh_h: SATURATION_FLOW_VEH_H,
        interval_s: scenario.config.episode_step,
        phases,
    }
}

/// A controller the learner publishes but never trains: one of the
/// `splits` baselines (its policy sent as JSON) or a `phases` rule,
/// max-pressure or greedy, which the workers apply from each junction's
/// detectors (the policy bytes name the rule).
pub struct Baseline {
    algo: Algo,
    /// The `splits` baseline's policy; `None` for a `phases` rule.
    policy: Option<BaselinePolicy>,
}

impl Baseline {
    /// The baseline `algo` names, set up for `scenario`.
    pub fn new(algo: Algo, scenario: &Scenario, layout: &PhaseLayout) -> Result<Baseline> {
        let policy = match algo {
            Algo::Random => Some(BaselinePolicy::Random),
            Algo::Fixed => Some(BaselinePolicy::Fixed),
            Algo::Webster => Some(BaselinePolicy::Webster(webster_plan(scenario, layout))),
            Algo::MaxPressure | Algo::Greedy => None,
            Algo::Ddpg | Algo::QLearning | Algo::Dqn => {
                bail!(
                    "'{algo}' is not a baseline; expected random, fixed, webster, max-pressure or greedy"
                )
            }
        };
        Ok(Baseline { algo, policy })
    }

    /// The `splits` baseline's policy (`None` for a `phases` rule).
    pub fn policy(&self) -> Option<&BaselinePolicy> {
        self.policy.as_ref()
    }
}

impl Algorithm for Baseline {
    fn algo(&self) -> Algo {
        self.algo
    }
    fn learns(&self) -> bool {
        false
    }
    fn batch_size(&self) -> usize {
        1
    }
    fn warmup(&self) -> usize {
        0
    }
    fn updates_per_policy(&self) -> u64 {
        1
    }
    fn update(&mut self, _batch: &Batch, _gamma: f64) -> Result<StepStats> {
        Ok(StepStats::default())
    }
    fn policy_bytes(&self) -> Result<Vec<u8>> {
        Ok(match &self.policy {
            Some(p) => serde_json::to_vec(p)?,
            None => serde_json::to_vec(&self.algo)?,
        })
    }
    /// Nothing changes while training: the state is rebuilt from the scenario.
    fn save_state(&self) -> Result<Vec<u8>> {
        Ok(Vec::new())
    }
    fn load_state(&mut self, _bytes: &[u8]) -> Result<()> {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn network_a_webster_plan_measures_both_phases() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/network-a");
        if !dir.join("scenario.toml").is_file() {
            return;
        }
        let sc = common::scenario::load(&dir).unwrap();
        let layout = PhaseLayout::from_scenario(&sc);
        let plan = webster_plan(&sc, &layout);
        assert_eq!(plan.phases.len(), 2);
        assert_eq!(plan.interval_s, 120.0);
        let mut all = BTreeSet::new();
        for (p, lanes) in plan.phases.iter().enumerate() {
            // Two two-lane roads: each phase serves one road in both
            // directions (4 lanes), and only lane 0 of each arm has a loop.
            assert_eq!(lanes.len(), 4, "phase {p}: {lanes:?}");
            assert!(
                lanes.iter().all(|l| l.share == 1.0),
                "no lane is green in both phases"
            );
            let dets: Vec<u32> = lanes.iter().flat_map(|l| l.detectors.clone()).collect();
            assert_eq!(dets.len(), 2, "phase {p}: {lanes:?}");
            for d in dets {
                assert!(sc.detectors[d as usize].id.ends_with("_before"));
                assert!(all.insert(d), "a detector in two phases");
            }
        }
        let b = Baseline::new(Algo::Webster, &sc, &layout).unwrap();
        assert_eq!(b.algo(), Algo::Webster);
        let back: BaselinePolicy = serde_json::from_slice(&b.policy_bytes().unwrap()).unwrap();
        assert_eq!(Some(&back), b.policy());
        assert!(!Baseline::new(Algo::Fixed, &sc, &layout).unwrap().learns());
        assert!(Baseline::new(Algo::Ddpg, &sc, &layout).is_err());
    }

    #[test]
    fn network_b_shared_lanes_split_their_flow() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/network-b");
        if !dir.join("scenario.toml").is_file() {
            return;
        }
        let sc = common::scenario::load(&dir).unwrap();
        let layout = PhaseLayout::from_scenario(&sc);
        let plan = webster_plan(&sc, &layout);
        assert_eq!(plan.phases.len(), 30);
        // Summed over the phases a lane is green in, its shares make one.
        let mut total = std::collections::BTreeMap::<(usize, Vec<u32>), f64>::new();
        for (lanes, g) in plan.phases.iter().zip(layout.action_groups()) {
            for l in lanes.iter().filter(|l| !l.detectors.is_empty()) {
                assert!(l.share > 0.0 && l.share <= 1.0);
                *total.entry((g, l.detectors.clone())).or_default() += l.share;
            }
        }
        assert!(!total.is_empty());
        for (k, v) in &total {
            // Lanes that share detectors but not phases add up to more than one.
            assert!(*v >= 1.0 - 1e-9, "{k:?}: {v}");
        }
        assert!(plan.phases.iter().flatten().any(|l| l.share < 1.0));
    }
}
