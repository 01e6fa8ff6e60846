//! `greenwave._engine`: greenwave's paired episodes stepped from Python.
//!
//! One [`Engine`] is one scenario on one backend in one control mode. Each
//! `reset(seed)` opens two fresh simulations of the same scenario and seed
//! (the agent, stepped by the caller's actions, and the baseline on the
//! scenario's own program) and each `step(actions)` advances both by one
//! episode step (`splits`: the scenario's episode step, 120 s by default)
//! or one decision interval (`phases`) through the very cursors the
//! workers run ([`worker::splits::episode::SplitsCursor`],
//! [`worker::phases::episode::PhaseCursor`]), so observations, actions and
//! rewards are the distributed pipeline's. The interpreter lock is released
//! while the simulations step.
//!
//! The gymnasium and PettingZoo environments (`greenwave.env`) are thin
//! Python over this module.

use std::sync::Mutex;

use common::detector_groups::junction_detectors;
use common::measures::TripSummary;
use common::model::Scenario;
use common::phases::features::{FEATURE_NAMES, GREEN_FEATURES};
use common::splits::adjustment::PhaseLayout;
use pyo3::exceptions::{PyException, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict};
use worker::backend::{self, BackendError, BackendKind, Simulation};
use worker::phases::episode::{JunctionShape, PhaseCursor, PhaseEpisode, PhaseStep, LANE_FEATURES};
use worker::splits::episode::{Action, SplitsCursor, Step};

pyo3::create_exception!(
    _engine,
    GreenwaveError,
    PyException,
    "A simulation failed, or the engine was used out of order (stepping before reset or after the end)."
);

/// The two control modes, as `greenwave train --mode` names them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Mode {
    Splits,
    Phases,
}

/// A `phases` junction's observation as `reset` and `step` return it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Observation {
    /// [`worker::phases::episode::JunctionView::observation`]: per lane
    /// detector values, the green shown, the seconds shown.
    Lanes,
    /// [`worker::phases::episode::JunctionView::features`]: the green rows
    /// greenwave's `dqn` reads.
    Greens,
}

enum Cursor {
    Splits(SplitsCursor),
    Phases(PhaseCursor),
}

/// One episode in progress.
struct Running {
    agent: Box<dyn Simulation + Send>,
    baseline: Box<dyn Simulation + Send>,
    cursor: Cursor,
    seed: u64,
    done: bool,
}

/// A scenario, a backend and a control mode; `reset` and `step` run its
/// paired episodes.
#[pyclass(module = "greenwave._engine")]
struct Engine {
    scenario: Scenario,
    backend: BackendKind,
    mode: Mode,
    layout: PhaseLayout,
    /// The `phases` episode (its junctions and timing); `None` in `splits`.
    phases: Option<PhaseEpisode>,
    /// `phases`: what `reset` and `step` return as each junction's
    /// observation.
    observation: Observation,
    /// `phases`: each junction's id and sizes (`PhaseEpisode::shapes`, read
    /// once: every step checks its action against them); empty in `splits`.
    shapes: Vec<JunctionShape>,
    running: Mutex<Option<Running>>,
}

fn invalid(e: BackendError) -> PyErr {
    match e {
        BackendError::Invalid(m) => PyValueError::new_err(m),
        BackendError::Sumo(m) => GreenwaveError::new_err(format!("SUMO: {m}")),
    }
}

fn summary<'py>(py: Python<'py>, s: &TripSummary) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("sim_seconds", s.sim_seconds)?;
    d.set_item("vehicles_inserted", s.vehicles_inserted)?;
    d.set_item("vehicles_arrived", s.vehicles_arrived)?;
    d.set_item("vehicles_unfinished", s.vehicles_unfinished)?;
    d.set_item("vehicles_waiting", s.vehicles_waiting)?;
    d.set_item("mean_travel_time_s", s.mean_travel_time_s)?;
    d.set_item("mean_delay_s", s.mean_delay_s)?;
    d.set_item("vehicle_steps", s.vehicle_steps)?;
    Ok(d)
}

impl Engine {
    fn phases(&self) -> &PhaseEpisode {
        self.phases.as_ref().expect("phases mode has its episode")
    }

    /// Everything at the cursor: `phases`: per junction its observation,
    /// green rows, green shown and allowed greens; `splits`: the agent's and
    /// the baseline's speed scores per detector.
    fn view_of<'py>(&self, py: Python<'py>, run: &Running) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        match &run.cursor {
            Cursor::Splits(c) => {
                let input = c.input();
                d.set_item("state", input.state)?;
                d.set_item("baseline_state", input.baseline_state)?;
            }
            Cursor::Phases(c) => {
                let views = self.phases().views(c);
                let obs: Vec<&[f32]> = views.iter().map(|v| v.observation).collect();
                let features: Vec<&[f32]> = views.iter().map(|v| v.features).collect();
                let green: Vec<usize> = views.iter().map(|v| v.green).collect();
                let allowed: Vec<&[bool]> = views.iter().map(|v| v.allowed).collect();
                d.set_item("observations", obs)?;
                d.set_item("features", features)?;
                d.set_item("green", green)?;
                d.set_item("allowed", allowed)?;
            }
        }
        d.set_item("time", run.agent.time())?;
        Ok(d)
    }

    /// The observation at the cursor as one buffer of native-endian f32:
    /// `splits`: every detector's speed score; `phases`: every junction's
    /// observation (`Observation`), concatenated in junction order
    /// (`describe()["junctions"][k]["obs_size"]` values each). Python reads
    /// it with one `numpy.frombuffer`, without a float object per value.
    fn obs_bytes<'py>(&self, py: Python<'py>, run: &Running) -> Bound<'py, PyBytes> {
        let mut out: Vec<u8> = Vec::new();
        let mut put = |xs: &[f32]| {
            for x in xs {
                out.extend_from_slice(&x.to_ne_bytes());
            }
        };
        match &run.cursor {
            Cursor::Splits(c) => put(c.input().state),
            Cursor::Phases(c) => {
                for v in self.phases().views(c) {
                    put(match self.observation {
                        Observation::Lanes => v.observation,
                        Observation::Greens => v.features,
                    });
                }
            }
        }
        PyBytes::new(py, &out)
    }

    /// What `reset` and `step` return of the cursor: the observation
    /// buffer and the simulated time.
    fn observe<'py>(&self, py: Python<'py>, run: &Running, d: &Bound<'py, PyDict>) -> PyResult<()> {
        d.set_item("obs", self.obs_bytes(py, run))?;
        d.set_item("time", run.agent.time())
    }

    /// Checks a `splits` action: one finite, non-negative factor per
    /// controlled phase (a junction whose factors are all zero keeps its own
    /// durations, as `PhaseLayout::adjust` says).
    fn splits_action(&self, factors: Option<Vec<f64>>) -> PyResult<Action> {
        let n = self.layout.n_actions();
        let Some(factors) = factors else {
            return Ok(Action {
                values: vec![1.0; n],
                durations: None,
                policy_version: 0,
            });
        };
        if factors.len() != n {
            return Err(PyValueError::new_err(format!(
                "splits action has {} factors, expected one per controlled phase ({n})",
                factors.len()
            )));
        }
        if let Some((i, f)) = factors
            .iter()
            .enumerate()
            .find(|(_, f)| !(f.is_finite() && **f >= 0.0))
        {
            return Err(PyValueError::new_err(format!(
                "splits action factor {i} is {f}, expected a finite number ≥ 0"
            )));
        }
        let durations = self.layout.adjust(&factors);
        let values = self.layout.ratios(&durations);
        Ok(Action {
            values,
            durations: Some(durations),
            policy_version: 0,
        })
    }

    /// Checks a `phases` action: per junction a green index below its
    /// greens, or `None` to keep.
    fn phases_action(&self, wanted: &[Option<i64>]) -> PyResult<Vec<Option<usize>>> {
        let shapes = &self.shapes;
        if wanted.len() != shapes.len() {
            return Err(PyValueError::new_err(format!(
                "phases action has {} entries, expected one per junction ({}: {})",
                wanted.len(),
                shapes.len(),
                shapes
                    .iter()
                    .map(|s| s.id.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            )));
        }
        wanted
            .iter()
            .zip(shapes)
            .map(|(w, s)| match *w {
                None => Ok(None),
                Some(g) if g >= 0 && (g as usize) < s.greens => Ok(Some(g as usize)),
                Some(g) => Err(PyValueError::new_err(format!(
                    "traffic light '{}': green {g}, expected 0 to {} (or None to keep)",
                    s.id,
                    s.greens - 1
                ))),
            })
            .collect()
    }

    fn splits_step<'py>(py: Python<'py>, step: &Step) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("rewards", &step.reward)?;
        d.set_item("action", &step.action)?;
        d.set_item("done", step.done)?;
        Ok(d)
    }

    fn phases_step<'py>(py: Python<'py>, step: &PhaseStep) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("rewards", &step.rewards)?;
        d.set_item("applied", &step.applied)?;
        d.set_item("greens", &step.greens)?;
        d.set_item("done", step.done)?;
        Ok(d)
    }
}

#[pymethods]
impl Engine {
    /// Loads `scenario` (a built-in name, a cached name such as
    /// `resco/cologne8`, or a folder) for `backend` (`micro` or `sumo`) in
    /// control `mode` (`splits` or `phases`); the `phases` timing defaults
    /// to the scenario's.
    #[new]
    // Python's keyword arguments, one per setting.
    #[allow(clippy::too_many_arguments)]
    #[pyo3(signature = (scenario, backend = "micro", mode = "phases", observation = "lanes", decision_interval = None, min_green = None, max_green = None, max_red = None))]
    fn new(
        scenario: &str,
        backend: &str,
        mode: &str,
        observation: &str,
        decision_interval: Option<f64>,
        min_green: Option<f64>,
        max_green: Option<f64>,
        max_red: Option<f64>,
    ) -> PyResult<Engine> {
        let backend: BackendKind = backend
            .parse()
            .map_err(|e: BackendError| PyValueError::new_err(e.to_string()))?;
        let mode = match mode {
            "splits" => Mode::Splits,
            "phases" => Mode::Phases,
            other => {
                return Err(PyValueError::new_err(format!(
                    "mode '{other}': unknown control mode, expected splits or phases"
                )))
            }
        };
        let observation = match observation {
            "lanes" => Observation::Lanes,
            "greens" => Observation::Greens,
            other => {
                return Err(PyValueError::new_err(format!(
                    "observation '{other}': expected lanes or greens"
                )))
            }
        };
        if mode == Mode::Splits && observation == Observation::Greens {
            return Err(PyValueError::new_err(
                "observation 'greens' is the phases mode's: splits observes the induction loops' speed scores",
            ));
        }
        let dir = common::catalog::resolve(scenario)
            .map_err(|e| PyValueError::new_err(format!("{e:#}")))?;
        let scenario = common::scenario::load(&dir)
            .map_err(|e| PyValueError::new_err(format!("loading scenario '{scenario}': {e}")))?;
        let layout = PhaseLayout::from_scenario(&scenario);
        let phases = match mode {
            Mode::Splits => None,
            Mode::Phases => {
                let mut timing = scenario.config.phase_timing();
                if let Some(v) = decision_interval {
                    timing.decision_interval = v;
                }
                if let Some(v) = min_green {
                    timing.min_green = v;
                }
                if let Some(v) = max_green {
                    timing.max_green = v;
                }
                if let Some(v) = max_red {
                    timing.max_red = v;
                }
                let ep = PhaseEpisode::new(&scenario, timing).map_err(invalid)?;
                if ep.n_junctions() == 0 {
                    return Err(PyValueError::new_err(format!(
                        "scenario '{}' has no controlled traffic light with a green phase",
                        scenario.config.name
                    )));
                }
                Some(ep)
            }
        };
        if mode == Mode::Splits && layout.n_actions() == 0 {
            return Err(PyValueError::new_err(format!(
                "scenario '{}' has no controlled phase to re-split",
                scenario.config.name
            )));
        }
        Ok(Engine {
            scenario,
            backend,
            mode,
            layout,
            shapes: phases
                .as_ref()
                .map(PhaseEpisode::shapes)
                .unwrap_or_default(),
            phases,
            observation,
            running: Mutex::new(None),
        })
    }

    /// What the spaces are made of: the scenario, the mode, and per
    /// junction its id and sizes.
    fn describe<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        let cfg = &self.scenario.config;
        d.set_item("scenario", &cfg.name)?;
        d.set_item("folder", self.scenario.dir.display().to_string())?;
        d.set_item("backend", self.backend.name())?;
        d.set_item("begin", cfg.begin)?;
        d.set_item("end", cfg.end)?;
        d.set_item("step_length", cfg.step_length)?;
        let junctions: Vec<Bound<'py, PyDict>> = match self.mode {
            Mode::Splits => {
                d.set_item("mode", "splits")?;
                d.set_item("seconds_per_step", cfg.episode_step)?;
                d.set_item(
                    "detectors",
                    self.scenario
                        .detectors
                        .iter()
                        .map(|x| x.id.as_str())
                        .collect::<Vec<_>>(),
                )?;
                d.set_item("identity_factors", self.layout.identity_factors())?;
                self.layout
                    .tls
                    .iter()
                    .map(|t| {
                        let j = PyDict::new(py);
                        j.set_item("id", &t.tl_id)?;
                        j.set_item("actions", t.n_controlled())?;
                        j.set_item(
                            "detectors",
                            junction_detectors(&self.scenario, t.tl_index, usize::MAX),
                        )?;
                        j.set_item("obs_size", self.scenario.detectors.len())?;
                        Ok(j)
                    })
                    .collect::<PyResult<_>>()?
            }
            Mode::Phases => {
                let ep = self.phases();
                let timing = ep.timing();
                d.set_item("mode", "phases")?;
                d.set_item(
                    "observation",
                    match self.observation {
                        Observation::Lanes => "lanes",
                        Observation::Greens => "greens",
                    },
                )?;
                d.set_item("seconds_per_step", timing.decision_interval)?;
                d.set_item("min_green", timing.min_green)?;
                d.set_item("max_green", timing.max_green)?;
                d.set_item("max_red", timing.max_red)?;
                d.set_item("max_greens", ep.max_greens())?;
                d.set_item("feature_names", FEATURE_NAMES.to_vec())?;
                d.set_item("green_features", GREEN_FEATURES)?;
                d.set_item("lane_features", LANE_FEATURES)?;
                self.shapes
                    .iter()
                    .map(|s| {
                        let j = PyDict::new(py);
                        j.set_item("id", &s.id)?;
                        j.set_item("greens", s.greens)?;
                        j.set_item("observation", s.observation)?;
                        j.set_item(
                            "obs_size",
                            match self.observation {
                                Observation::Lanes => s.observation,
                                Observation::Greens => ep.max_greens() * GREEN_FEATURES,
                            },
                        )?;
                        Ok(j)
                    })
                    .collect::<PyResult<_>>()?
            }
        };
        d.set_item("junctions", junctions)?;
        Ok(d)
    }

    /// Starts a paired episode with `seed`: both simulations fresh. Returns
    /// the first observation.
    fn reset<'py>(&self, py: Python<'py>, seed: u64) -> PyResult<Bound<'py, PyDict>> {
        let mut slot = self.running.lock().expect("engine lock");
        // A SUMO episode left running is closed before the next opens.
        *slot = None;
        let run = py
            .detach(|| -> Result<Running, BackendError> {
                let mut agent = backend::open(self.backend, &self.scenario, seed)?;
                let mut baseline = backend::open(self.backend, &self.scenario, seed)?;
                let cursor = match &self.phases {
                    None => Cursor::Splits(SplitsCursor::start(
                        &self.scenario,
                        agent.as_mut(),
                        baseline.as_mut(),
                    )?),
                    Some(ep) => Cursor::Phases(ep.start(agent.as_mut(), baseline.as_mut())?),
                };
                Ok(Running {
                    agent,
                    baseline,
                    cursor,
                    seed,
                    done: false,
                })
            })
            .map_err(invalid)?;
        let d = PyDict::new(py);
        self.observe(py, &run, &d)?;
        *slot = Some(run);
        Ok(d)
    }

    /// One step. `splits`: `factors`, one per controlled phase (the
    /// paper's cycle-preserving adjustment, `describe()["identity_factors"]`
    /// keeps the own timings), or `None` for the own timings. `phases`: per
    /// junction a green index or `None` (keep: the own program until a
    /// green is first given, the green shown after). Returns the next
    /// observation, the rewards and whether the episode ended.
    #[pyo3(signature = (splits = None, phases = None))]
    fn step<'py>(
        &self,
        py: Python<'py>,
        splits: Option<Vec<f64>>,
        phases: Option<Vec<Option<i64>>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let mut slot = self.running.lock().expect("engine lock");
        let Some(run) = slot.as_mut() else {
            return Err(GreenwaveError::new_err(
                "step() before reset(): start an episode with reset(seed) first",
            ));
        };
        if run.done {
            return Err(GreenwaveError::new_err(format!(
                "step() after the episode's end (seed {}, t = {} s): call reset() to start another",
                run.seed,
                run.agent.time()
            )));
        }
        let d = match (&mut run.cursor, self.mode) {
            (Cursor::Splits(c), Mode::Splits) => {
                if phases.is_some() {
                    return Err(PyValueError::new_err(
                        "a splits engine takes splits=[factors], not phases=",
                    ));
                }
                let action = self.splits_action(splits)?;
                let (agent, baseline) = (run.agent.as_mut(), run.baseline.as_mut());
                let (scenario, layout) = (&self.scenario, &self.layout);
                let step = py
                    .detach(|| c.step(scenario, layout, agent, baseline, action))
                    .map_err(invalid)?;
                run.done = step.done;
                Engine::splits_step(py, &step)?
            }
            (Cursor::Phases(c), Mode::Phases) => {
                if splits.is_some() {
                    return Err(PyValueError::new_err(
                        "a phases engine takes phases=[green or None per junction], not splits=",
                    ));
                }
                let Some(wanted) = phases else {
                    return Err(PyValueError::new_err(
                        "a phases engine needs phases=[green or None per junction]",
                    ));
                };
                let wanted = self.phases_action(&wanted)?;
                let (agent, baseline) = (run.agent.as_mut(), run.baseline.as_mut());
                let ep = self.phases();
                let step = py
                    .detach(|| ep.step(c, agent, baseline, wanted))
                    .map_err(invalid)?;
                run.done = step.done;
                Engine::phases_step(py, &step)?
            }
            _ => unreachable!("the cursor follows the engine's mode"),
        };
        self.observe(py, run, &d)?;
        if run.done {
            d.set_item("outcome", self.outcome_of(py, run)?)?;
        }
        Ok(d)
    }

    /// Everything the cursor shows now, as lists (`phases`: per junction
    /// its observation, green rows, green shown, allowed greens; `splits`:
    /// the agent's and the baseline's speed scores).
    fn view<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let slot = self.running.lock().expect("engine lock");
        let Some(run) = slot.as_ref() else {
            return Err(GreenwaveError::new_err(
                "view() before reset(): start an episode with reset(seed) first",
            ));
        };
        self.view_of(py, run)
    }

    /// The running episode's measures so far (agent, baseline, mean reward,
    /// steps); final once it ended.
    fn outcome<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let mut slot = self.running.lock().expect("engine lock");
        let Some(run) = slot.as_mut() else {
            return Err(GreenwaveError::new_err(
                "outcome() before reset(): no episode has run",
            ));
        };
        self.outcome_of(py, run)
    }

    /// Ends the running episode (SUMO's processes stop).
    fn close(&self) {
        *self.running.lock().expect("engine lock") = None;
    }
}

impl Engine {
    fn outcome_of<'py>(&self, py: Python<'py>, run: &mut Running) -> PyResult<Bound<'py, PyDict>> {
        let (agent, baseline) = (run.agent.as_mut(), run.baseline.as_mut());
        let d = PyDict::new(py);
        let (a, b, avg, steps) = match &run.cursor {
            Cursor::Splits(c) => {
                let o = c
                    .outcome(&self.scenario, agent, baseline)
                    .map_err(invalid)?;
                (o.agent, o.baseline, o.avg_reward, o.steps)
            }
            Cursor::Phases(c) => {
                let o = self.phases().outcome(c, agent, baseline).map_err(invalid)?;
                d.set_item("switches", o.switches)?;
                (o.agent, o.baseline, o.avg_reward, o.decisions)
            }
        };
        d.set_item(
            "delay_change_pct",
            common::measures::delay_change_pct(a.mean_delay_s, b.mean_delay_s),
        )?;
        d.set_item("agent", summary(py, &a)?)?;
        d.set_item("baseline", summary(py, &b)?)?;
        d.set_item("avg_reward", avg)?;
        d.set_item("steps", steps)?;
        d.set_item("teleports", run.agent.teleports())?;
        Ok(d)
    }
}

#[pymodule]
fn _engine(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Engine>()?;
    m.add("GreenwaveError", m.py().get_type::<GreenwaveError>())?;
    Ok(())
}
