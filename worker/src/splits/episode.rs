//! The paired episode: the agent simulation (phase durations set by a
//! controller) and the baseline simulation (the scenario's own timings) of
//! the same scenario and seed, advanced in lockstep one episode step at a
//! time. Every step yields a transition: the state (speed scores), the
//! action, the per-detector reward vector against the baseline, the next
//! state.
//!
//! Pure computation: no I/O, no clock. The caller owns sockets and time.

use common::measures::{detector_reward, speed_score, DetectorInterval, TripSummary};
use common::model::Scenario;
use common::splits::adjustment::PhaseLayout;

use crate::backend::{BackendError, Simulation};

/// What a controller decides for one episode step.
#[derive(Debug, Clone, PartialEq)]
pub struct Action {
    /// The action as stored in the transition (for DDPG: the actor's output,
    /// the duration ratio per controlled phase after noise and adjustment).
    pub values: Vec<f32>,
    /// New durations of every phase of every controlled traffic light, in
    /// `PhaseLayout` order; `None` leaves the agent on its current timings.
    pub durations: Option<Vec<Vec<f64>>>,
    /// Version of the policy that decided.
    pub policy_version: u64,
}

/// What a controller sees at the start of an episode step.
#[derive(Debug, Clone, Copy)]
pub struct StepInput<'a> {
    /// The agent simulation's speed score per detector (the DDPG state).
    pub state: &'a [f32],
    /// The baseline simulation's speed score per detector at the same
    /// moment: Q-learning's state is the difference to it.
    pub baseline_state: &'a [f32],
    /// The agent simulation's raw readings of the last episode step (all
    /// zero before the first): Webster counts vehicles from them.
    pub intervals: &'a [DetectorInterval],
}

/// Decides phase durations from what the detectors read.
pub trait Controller {
    /// Called once before an episode's first step.
    fn begin_episode(&mut self, seed: u64, explore: bool);
    fn act(&mut self, input: &StepInput<'_>) -> Action;
}

/// One episode step's transition.
#[derive(Debug, Clone, PartialEq)]
pub struct Step {
    pub index: u32,
    pub state: Vec<f32>,
    pub action: Vec<f32>,
    pub reward: Vec<f32>,
    pub next_state: Vec<f32>,
    pub done: bool,
    pub policy_version: u64,
    /// The baseline simulation's speed scores at the step's start and end,
    /// so that a learner can form the difference to baseline (Q-learning's
    /// state) without the detector counts.
    pub baseline_state: Vec<f32>,
    pub baseline_next_state: Vec<f32>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct EpisodeOutcome {
    pub agent: TripSummary,
    pub baseline: TripSummary,
    /// The paper's measure: mean reward over detectors and steps.
    pub avg_reward: f64,
    pub steps: u32,
}

/// Speed score of every detector, from one step's intervals.
pub fn speed_scores(scenario: &Scenario, intervals: &[DetectorInterval]) -> Vec<f32> {
    scenario
        .detectors
        .iter()
        .zip(intervals)
        .map(|(d, i)| speed_score(i, scenario.net.lanes[d.lane_index].speed) as f32)
        .collect()
}

/// A paired `splits` episode in progress ([`SplitsCursor::start`]): the
/// state and readings at the next episode step and the sums for the
/// outcome. [`run_paired`] loops over it with a controller; a caller that
/// decides itself (an environment stepped from outside) calls
/// [`SplitsCursor::input`] and [`SplitsCursor::step`].
#[derive(Debug, Clone)]
pub struct SplitsCursor {
    intervals: Vec<DetectorInterval>,
    state: Vec<f32>,
    base_state: Vec<f32>,
    /// Simulated time of the next step's start.
    t: f64,
    index: u32,
    reward_sum: f64,
}

impl SplitsCursor {
    /// Starts a paired episode at the scenario's begin: `agent` and
    /// `baseline` must be fresh simulations of the same scenario and seed.
    pub fn start(
        scenario: &Scenario,
        agent: &mut dyn Simulation,
        baseline: &mut dyn Simulation,
    ) -> Result<SplitsCursor, BackendError> {
        // Before anything moves, every road is empty: the readings say so.
        let intervals = agent.take_detector_intervals()?;
        let state = speed_scores(scenario, &intervals);
        let base_state = speed_scores(scenario, &baseline.take_detector_intervals()?);
        Ok(SplitsCursor {
            intervals,
            state,
            base_state,
            t: scenario.config.begin,
            index: 0,
            reward_sum: 0.0,
        })
    }

    /// What a controller sees at the next step.
    pub fn input(&self) -> StepInput<'_> {
        StepInput {
            state: &self.state,
            baseline_state: &self.base_state,
            intervals: &self.intervals,
        }
    }

    /// Whether the scenario's end is reached.
    pub fn finished(&self, scenario: &Scenario) -> bool {
        self.t >= scenario.config.end - 1e-9
    }

    /// Steps taken so far.
    pub fn steps(&self) -> u32 {
        self.index
    }

    /// One episode step: sets the agent's durations from `action`, advances
    /// both simulations one episode step and returns its transition.
    pub fn step(
        &mut self,
        scenario: &Scenario,
        layout: &PhaseLayout,
        agent: &mut dyn Simulation,
        baseline: &mut dyn Simulation,
        action: Action,
    ) -> Result<Step, BackendError> {
        let cfg = &scenario.config;
        if let Some(durations) = &action.durations {
            if durations.len() != layout.tls.len() {
                return Err(BackendError::Invalid(format!(
                    "controller gave durations for {} traffic lights, expected {}",
                    durations.len(),
                    layout.tls.len()
                )));
            }
            for (tl, d) in layout.tls.iter().zip(durations) {
                agent.set_phase_durations(tl.tl_index, d)?;
            }
        }
        let next_t = (self.t + cfg.episode_step).min(cfg.end);
        agent.advance_to(next_t)?;
        baseline.advance_to(next_t)?;
        let a = agent.take_detector_intervals()?;
        let b = baseline.take_detector_intervals()?;
        let next_state = speed_scores(scenario, &a);
        let base_scores = speed_scores(scenario, &b);
        let reward: Vec<f32> = (0..scenario.detectors.len())
            .map(|i| {
                detector_reward(
                    a[i].count,
                    f64::from(next_state[i]),
                    f64::from(base_scores[i]),
                ) as f32
            })
            .collect();
        self.reward_sum += reward.iter().map(|r| f64::from(*r)).sum::<f64>();
        let done = next_t >= cfg.end - 1e-9;
        let step = Step {
            index: self.index,
            state: std::mem::replace(&mut self.state, next_state.clone()),
            action: action.values,
            reward,
            next_state,
            done,
            policy_version: action.policy_version,
            baseline_state: std::mem::replace(&mut self.base_state, base_scores.clone()),
            baseline_next_state: base_scores,
        };
        self.intervals = a;
        self.index += 1;
        self.t = next_t;
        Ok(step)
    }

    /// The episode's outcome so far (final once finished).
    pub fn outcome(
        &self,
        scenario: &Scenario,
        agent: &mut dyn Simulation,
        baseline: &mut dyn Simulation,
    ) -> Result<EpisodeOutcome, BackendError> {
        let n_det = scenario.detectors.len();
        let steps = self.index;
        Ok(EpisodeOutcome {
            agent: agent.summary()?,
            baseline: baseline.summary()?,
            avg_reward: if steps == 0 || n_det == 0 {
                0.0
            } else {
                self.reward_sum / (steps as f64 * n_det as f64)
            },
            steps,
        })
    }
}

/// Runs one paired episode from the scenario's begin to its end.
// Each argument is one independent part of the episode (two simulations, a
// controller, the seed, the mode, the sink); a struct would only rename them.
#[allow(clippy::too_many_arguments)]
pub fn run_paired(
    scenario: &Scenario,
    layout: &PhaseLayout,
    agent: &mut dyn Simulation,
    baseline: &mut dyn Simulation,
    controller: &mut dyn Controller,
    seed: u64,
    explore: bool,
    on_step: &mut dyn FnMut(Step),
) -> Result<EpisodeOutcome, BackendError> {
    controller.begin_episode(seed, explore);
    let mut c = SplitsCursor::start(scenario, agent, baseline)?;
    while !c.finished(scenario) {
        let action = controller.act(&c.input());
        on_step(c.step(scenario, layout, agent, baseline, action)?);
    }
    c.outcome(scenario, agent, baseline)
}

/// Leaves every phase at its own duration.
pub struct FixedController {
    pub n_actions: usize,
}

impl Controller for FixedController {
    fn begin_episode(&mut self, _seed: u64, _explore: bool) {}
    fn act(&mut self, _input: &StepInput<'_>) -> Action {
        Action {
            values: vec![1.0; self.n_actions],
            durations: None,
            policy_version: 0,
        }
    }
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use common::policies::BaselinePolicy;

    use super::*;
    use crate::backend::{open, BackendKind};
    use crate::splits::policy::{decode, PolicyController};

    fn network_a() -> Option<Scenario> {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/network-a");
        if !dir.join("scenario.toml").is_file() {
            eprintln!("skipping: {} is not there", dir.display());
            return None;
        }
        Some(common::scenario::load(&dir).expect("network-a loads"))
    }

    fn paired(sc: &Scenario, policy: &BaselinePolicy, seed: u64) -> (EpisodeOutcome, Vec<Step>) {
        let layout = PhaseLayout::from_scenario(sc);
        let algo = match policy {
            BaselinePolicy::Random => "random",
            BaselinePolicy::Fixed => "fixed",
            BaselinePolicy::Webster(_) => "webster",
        };
        let p = decode(algo, 1, &serde_json::to_vec(policy).unwrap(), &layout).unwrap();
        let mut c = PolicyController::fixed_policy(layout.clone(), p);
        let mut agent = open(BackendKind::Micro, sc, seed).unwrap();
        let mut baseline = open(BackendKind::Micro, sc, seed).unwrap();
        let mut steps = Vec::new();
        let out = run_paired(
            sc,
            &layout,
            agent.as_mut(),
            baseline.as_mut(),
            &mut c,
            seed,
            true,
            &mut |s| steps.push(s),
        )
        .unwrap();
        (out, steps)
    }

    #[test]
    fn fixed_gives_exactly_zero_rewards_and_no_delay_change() {
        let Some(sc) = network_a() else { return };
        let (out, steps) = paired(&sc, &BaselinePolicy::Fixed, 5);
        assert_eq!(out.steps, 30);
        assert_eq!(steps.len(), 30);
        assert!(out.agent.vehicles_arrived > 0);
        assert_eq!(out.agent, out.baseline);
        assert_eq!(out.avg_reward, 0.0);
        assert_eq!(
            common::measures::delay_change_pct(out.agent.mean_delay_s, out.baseline.mean_delay_s),
            0.0
        );
        for s in &steps {
            assert!(
                s.reward.iter().all(|r| *r == 0.0),
                "step {}: {:?}",
                s.index,
                s.reward
            );
            assert_eq!(s.state, s.baseline_state);
            assert_eq!(s.next_state, s.baseline_next_state);
            assert_eq!(s.action, vec![1.0; 2]);
        }
        assert!(steps.last().unwrap().done && !steps[0].done);
    }

    #[test]
    fn random_changes_the_agent_only_and_is_seeded() {
        let Some(sc) = network_a() else { return };
        let (a, sa) = paired(&sc, &BaselinePolicy::Random, 5);
        let (b, sb) = paired(&sc, &BaselinePolicy::Random, 5);
        assert_eq!(a, b);
        assert_eq!(sa, sb);
        let (f, _) = paired(&sc, &BaselinePolicy::Fixed, 5);
        assert_eq!(
            a.baseline, f.baseline,
            "the baseline never sees the controller"
        );
        assert_ne!(a.agent, a.baseline);
        assert!(sa.iter().any(|s| s.reward.iter().any(|r| *r != 0.0)));
    }
}
