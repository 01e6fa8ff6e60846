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
use common::phase::PhaseLayout;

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

/// Decides phase durations from the state.
pub trait Controller {
    /// Called once before an episode's first step.
    fn begin_episode(&mut self, seed: u64, explore: bool);
    fn act(&mut self, state: &[f32]) -> Action;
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

/// Runs one paired episode from the scenario's begin to its end.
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
    let n_det = scenario.detectors.len();
    let cfg = &scenario.config;
    controller.begin_episode(seed, explore);
    // Before anything moves, every road is empty: the readings say so.
    let mut state = speed_scores(scenario, &agent.take_detector_intervals()?);
    baseline.take_detector_intervals()?;
    let mut t = cfg.begin;
    let mut index = 0u32;
    let mut reward_sum = 0.0f64;
    while t < cfg.end - 1e-9 {
        let action = controller.act(&state);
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
        let next_t = (t + cfg.episode_step).min(cfg.end);
        agent.advance_to(next_t)?;
        baseline.advance_to(next_t)?;
        let a = agent.take_detector_intervals()?;
        let b = baseline.take_detector_intervals()?;
        let next_state = speed_scores(scenario, &a);
        let base_scores = speed_scores(scenario, &b);
        let reward: Vec<f32> = (0..n_det)
            .map(|i| {
                detector_reward(
                    a[i].count,
                    f64::from(next_state[i]),
                    f64::from(base_scores[i]),
                ) as f32
            })
            .collect();
        reward_sum += reward.iter().map(|r| f64::from(*r)).sum::<f64>();
        let done = next_t >= cfg.end - 1e-9;
        on_step(Step {
            index,
            state: std::mem::replace(&mut state, next_state.clone()),
            action: action.values,
            reward,
            next_state,
            done,
            policy_version: action.policy_version,
        });
        index += 1;
        t = next_t;
    }
    let steps = index;
    Ok(EpisodeOutcome {
        agent: agent.summary()?,
        baseline: baseline.summary()?,
        avg_reward: if steps == 0 || n_det == 0 {
            0.0
        } else {
            reward_sum / (steps as f64 * n_det as f64)
        },
        steps,
    })
}

/// Leaves every phase at its own duration.
pub struct FixedController {
    pub n_actions: usize,
}

impl Controller for FixedController {
    fn begin_episode(&mut self, _seed: u64, _explore: bool) {}
    fn act(&mut self, _state: &[f32]) -> Action {
        Action {
            values: vec![1.0; self.n_actions],
            durations: None,
            policy_version: 0,
        }
    }
}

/// Opens a simulation of `scenario` on the named backend.
pub fn open_backend(
    kind: &str,
    scenario: &Scenario,
    seed: u64,
) -> Result<Box<dyn Simulation + Send>, BackendError> {
    match kind {
        "micro" => Ok(Box::new(crate::micro::MicroSim::new(scenario, seed)?)),
        "sumo" => Ok(Box::new(crate::sumo::SumoSim::new(
            scenario,
            seed,
            crate::sumo::SumoOptions::default(),
        )?)),
        other => Err(BackendError::Invalid(format!(
            "--backend {other}: unknown backend, expected micro or sumo"
        ))),
    }
}
