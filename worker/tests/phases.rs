//! The `phases` control mode on the built-in engine: phase selection
//! (inter-phases played, greens held, bad phases refused), lane-area
//! readings, the paired phases episode (identity of the never-selecting
//! controller, min/max-green guards) and max-pressure against the own
//! program. Synthetic nets are built here; the shipped scenarios are used
//! when they are present.

use std::path::{Path, PathBuf};

mod support;

use common::lane_area::{generate_lane_area_detectors, GENERATED_E2_REACH};
use common::measures::{delay_change_pct, LaneAreaStep, TripSummary};
use common::model::*;
use common::phases::pressure::JunctionReadings;
use common::phases::program::{PhaseTiming, ProgramPhases};
use worker::backend::{BackendError, Simulation};
use worker::micro::MicroSim;
use worker::phases::control::{phase_controller, MaxPressure, OwnProgram};
use worker::phases::episode::{
    JunctionView, PhaseController, PhaseEpisode, PhaseOutcome, PhaseStep,
};

const SPEED: f64 = 13.89;

fn add_edge(net: &mut Net, id: &str, function: EdgeFunction, length: f64, speed: f64) -> usize {
    let e = net.edges.len();
    let l = net.lanes.len();
    let lane_id = format!("{id}_0");
    net.lane_index.insert(lane_id.clone(), l);
    net.lanes.push(Lane {
        id: lane_id,
        edge: e,
        index: 0,
        speed,
        length,
        allows_passenger: true,
        acceleration: false,
        shape: vec![],
    });
    net.edge_index.insert(id.into(), e);
    net.edges.push(Edge {
        id: id.into(),
        from: None,
        to: None,
        function,
        priority: 1,
        lanes: vec![l],
    });
    e
}

/// A connection from `from` to `to` through one internal lane, as link
/// `link` of traffic light 0.
fn connect(net: &mut Net, from: usize, to: usize, link: u32, internal_len: f64) {
    let k = net.connections.len();
    let via = add_edge(
        net,
        &format!(":C_{k}"),
        EdgeFunction::Internal,
        internal_len,
        SPEED,
    );
    let via_lane = net.edges[via].lanes[0];
    net.connections.push(Connection {
        from_edge: from,
        from_lane: 0,
        to_edge: to,
        to_lane: 0,
        via: Some(via_lane),
        tl: Some(0),
        link_index: Some(link),
        dir: Direction::Straight,
        state: 'o',
    });
    net.connections.push(Connection {
        from_edge: via,
        from_lane: 0,
        to_edge: to,
        to_lane: 0,
        via: None,
        tl: None,
        link_index: None,
        dir: Direction::Straight,
        state: 'M',
    });
}

/// Two one-lane roads crossing under traffic light `C`: `ns_in` → `ns_out`
/// (link 0) and `ew_in` → `ew_out` (link 1). The program gives each 30 s of
/// green with 4 s of yellow and 2 s of all-red after it; `vph` is the
/// demand of (north-south, east-west) in vehicles per hour, as evenly
/// spaced departures over the half hour.
fn crossing(vph: (f64, f64)) -> Scenario {
    let mut net = Net::default();
    let ns_in = add_edge(&mut net, "ns_in", EdgeFunction::Normal, 300.0, SPEED);
    let ns_out = add_edge(&mut net, "ns_out", EdgeFunction::Normal, 200.0, SPEED);
    let ew_in = add_edge(&mut net, "ew_in", EdgeFunction::Normal, 300.0, SPEED);
    let ew_out = add_edge(&mut net, "ew_out", EdgeFunction::Normal, 200.0, SPEED);
    connect(&mut net, ns_in, ns_out, 0, 15.0);
    connect(&mut net, ew_in, ew_out, 1, 15.0);
    let phase = |duration: f64, state: &str| Phase {
        duration,
        state: state.into(),
        min_dur: None,
        max_dur: None,
    };
    net.tl_logics.push(TlLogic {
        id: "C".into(),
        program_id: "0".into(),
        kind: "static".into(),
        offset: 0.0,
        phases: vec![
            phase(30.0, "Gr"),
            phase(4.0, "yr"),
            phase(2.0, "rr"),
            phase(30.0, "rG"),
            phase(4.0, "ry"),
            phase(2.0, "rr"),
        ],
        unmodelled: None,
        params: Vec::new(),
    });
    let flow = |id: &str, route: Vec<usize>, rate: f64| DemandItem {
        id: id.into(),
        vtype: 0,
        route,
        trip_stops: Vec::new(),
        kind: DemandKind::Flow {
            begin: 0.0,
            end: 1800.0,
            rate: FlowRate::VehsPerHour(rate),
        },
        depart_lane: DepartLane::Best,
        depart_speed: DepartSpeed::Max,
        depart_pos: 0.0,
        vtype_mix: Vec::new(),
        route_mix: Vec::new(),
        depart_pos_mode: common::model::DepartPosMode::Given,
    };
    let mut items = Vec::new();
    if vph.0 > 0.0 {
        items.push(flow("ns", vec![ns_in, ns_out], vph.0));
    }
    if vph.1 > 0.0 {
        items.push(flow("ew", vec![ew_in, ew_out], vph.1));
    }
    let lane_area_detectors = generate_lane_area_detectors(&net, &[0], GENERATED_E2_REACH);
    Scenario {
        config: ScenarioConfig {
            name: "crossing".into(),
            end: 1800.0,
            ..ScenarioConfig::default()
        },
        dir: PathBuf::from("synthetic/crossing"),
        net,
        demand: Demand {
            vtypes: vec![VType::default()],
            items,
            unmodelled: Vec::new(),
        },
        detectors: vec![],
        lane_area_detectors,
        controlled_tls: vec![0],
        unmodelled: Vec::new(),
    }
}

/// Evenly spaced departures: `vph[i]` vehicles per hour of demand item `i`.
fn departures(scenario: &Scenario, vph: &[f64]) -> Vec<Departure> {
    let mut out = Vec::new();
    for (item, &rate) in vph.iter().enumerate() {
        let headway = 3600.0 / rate;
        let mut k = 0;
        while (k as f64 + 0.5) * headway < scenario.config.end {
            out.push(Departure {
                id: format!("{}.{k}", scenario.demand.items[item].id),
                depart: (k as f64 + 0.5) * headway,
                item,
            });
            k += 1;
        }
    }
    out
}

fn sim(scenario: &Scenario, vph: &[f64]) -> MicroSim {
    MicroSim::with_departures(scenario, 1, departures(scenario, vph)).unwrap()
}

fn shipped(name: &str) -> Option<Scenario> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../scenarios")
        .join(name);
    if !dir.join("scenario.toml").is_file() {
        eprintln!("skipping: {} is not there", dir.display());
        return None;
    }
    Some(common::scenario::load(&dir).unwrap_or_else(|e| panic!("{name}: {e}")))
}

/// A simulation that records the phase of traffic light 0 after every
/// simulation step, advancing one step at a time.
struct Recorder {
    sim: MicroSim,
    /// (time, phase, seconds shown) after each step.
    trace: Vec<(f64, usize, f64)>,
}

impl Simulation for Recorder {
    fn time(&self) -> f64 {
        self.sim.time()
    }
    fn step_length(&self) -> f64 {
        self.sim.step_length()
    }
    fn advance_to(&mut self, until: f64) -> Result<(), BackendError> {
        while !self.sim.finished() && self.sim.time() + 0.5 * self.step_length() <= until {
            self.sim.step();
            let (p, shown) = self.sim.current_phase(0)?;
            self.trace.push((self.sim.time(), p, shown));
        }
        Ok(())
    }
    fn finished(&self) -> bool {
        self.sim.finished()
    }
    fn take_detector_intervals(
        &mut self,
    ) -> Result<Vec<common::measures::DetectorInterval>, BackendError> {
        self.sim.take_detector_intervals()
    }
    fn set_phase_durations(&mut self, tl: usize, durations: &[f64]) -> Result<(), BackendError> {
        self.sim.set_phase_durations(tl, durations)
    }
    fn summary(&mut self) -> Result<TripSummary, BackendError> {
        self.sim.summary()
    }
    fn select_green(&mut self, tl: usize, phase: usize) -> Result<(), BackendError> {
        self.sim.select_green(tl, phase)
    }
    fn current_phase(&self, tl: usize) -> Result<(usize, f64), BackendError> {
        self.sim.current_phase(tl)
    }
    fn lane_area_steps(&mut self) -> Result<Vec<LaneAreaStep>, BackendError> {
        self.sim.lane_area_steps()
    }
}

/// Runs of one phase in a trace: (phase, first time, last time).
fn runs(trace: &[(f64, usize, f64)]) -> Vec<(usize, f64, f64)> {
    let mut out: Vec<(usize, f64, f64)> = Vec::new();
    for &(t, p, _) in trace {
        match out.last_mut() {
            Some(run) if run.0 == p => run.2 = t,
            _ => out.push((p, t, t)),
        }
    }
    out
}

fn episode(
    scenario: &Scenario,
    agent: &mut dyn Simulation,
    baseline: &mut dyn Simulation,
    controller: &mut dyn PhaseController,
    timing: PhaseTiming,
) -> (PhaseOutcome, Vec<PhaseStep>) {
    let ep = PhaseEpisode::new(scenario, timing).unwrap();
    let mut steps = Vec::new();
    let out = ep
        .run(agent, baseline, controller, 1, &mut |s| steps.push(s))
        .unwrap();
    (out, steps)
}

#[test]
fn a_switch_plays_the_own_yellow_and_red_then_holds_the_target() {
    let sc = crossing((600.0, 600.0));
    let mut rec = Recorder {
        sim: sim(&sc, &[600.0, 600.0]),
        trace: Vec::new(),
    };
    rec.advance_to(10.5).unwrap();
    assert_eq!(rec.current_phase(0).unwrap().0, 0);
    // Asking for the green shown changes nothing but holds it past its 30 s.
    rec.select_green(0, 0).unwrap();
    rec.advance_to(60.0).unwrap();
    let (p, shown) = rec.current_phase(0).unwrap();
    assert_eq!((p, shown), (0, 60.0));
    rec.select_green(0, 3).unwrap();
    // The green ends at once; the program's yellow (4 s) and red (2 s) play.
    assert_eq!(rec.current_phase(0).unwrap(), (1, 0.0));
    // Asking again while they play changes nothing.
    rec.advance_to(62.25).unwrap();
    rec.select_green(0, 3).unwrap();
    rec.advance_to(200.0).unwrap();
    let after: Vec<(usize, f64, f64)> = runs(&rec.trace)
        .into_iter()
        .filter(|r| r.2 >= 60.0)
        .collect();
    let [(0, _, _), (1, y0, y1), (2, r0, r1), (3, g0, g1)] = after[..] else {
        panic!("phases after the switch: {after:?}");
    };
    // The trace has the phase of each step at the step's end. Phases change
    // as SUMO changes them, at the start of the step (0.75 s) whose interval
    // holds the scheduled time: the yellow from 60 s to 64 s shows up to the
    // step starting at 63 s, the red scheduled from 64 s begins with the
    // step at 63.75 s and ends at 66 s, on a step.
    assert_eq!((y0, y1), (60.75, 63.75), "4 s of yellow from 60 s");
    assert_eq!((r0, r1), (64.5, 66.0), "2 s of red from 64 s");
    assert_eq!((g0, g1), (66.75, 200.25), "the target green is held");
    assert_eq!(rec.current_phase(0).unwrap(), (3, 200.25 - 66.0));
    rec.advance_to(1800.0).unwrap();
    let c = rec.sim.crossings();
    assert_eq!(c.red, 0, "{c:?}");
    assert!(c.green > 0);
}

/// The own program changes phase as SUMO does: at the start of the step
/// whose interval holds the scheduled change (`MSEventControl::execute`
/// runs every event before the step's end), with the schedule kept exact,
/// so no phase drifts. With 0.75 s steps the crossing's 30 s green ends on a
/// step, its 4 s yellow at 34 s inside the step from 33.75 s, its 2 s red at
/// 36 s on a step again. SUMO's own record of the same phases
/// (`SaveTLSStates`) matches the engine step by step
/// (`both_backends_change_phases_in_the_same_steps`, worker/tests/sumo_phases.rs).
#[test]
fn the_own_program_changes_phase_at_the_step_holding_the_change() {
    let sc = crossing((300.0, 300.0));
    let mut rec = Recorder {
        sim: sim(&sc, &[300.0, 300.0]),
        trace: Vec::new(),
    };
    rec.advance_to(150.0).unwrap();
    let r = runs(&rec.trace);
    // The trace has each step's phase at the step's end.
    assert_eq!(
        &r[..4],
        &[
            (0, 0.75, 30.0),
            (1, 30.75, 33.75),
            (2, 34.5, 36.0),
            (3, 36.75, 66.0)
        ]
    );
    // The next cycle starts on schedule (72 s), not a step late.
    assert_eq!((r[6].0, r[6].1), (0, 72.75), "{r:?}");
    // Elapsed time counts from the scheduled start (34 s), not from the
    // step that began to show it (33.75 s).
    assert_eq!(
        rec.trace.iter().find(|x| x.0 == 34.5).map(|x| (x.1, x.2)),
        Some((2, 0.5))
    );
}

#[test]
fn select_green_refuses_bad_phases_naming_them() {
    let sc = crossing((600.0, 0.0));
    let mut s = sim(&sc, &[600.0]);
    let msg = s.select_green(0, 9).unwrap_err().to_string();
    assert!(
        msg.contains("'C'") && msg.contains("phase 9") && msg.contains("6 phases"),
        "{msg}"
    );
    let msg = s.select_green(0, 1).unwrap_err().to_string();
    assert!(
        msg.contains("'C'") && msg.contains("phase 1 ('yr')") && msg.contains("[0, 3]"),
        "{msg}"
    );
    let msg = s.select_green(4, 0).unwrap_err().to_string();
    assert!(msg.contains("#4"), "{msg}");
    assert!(s.current_phase(4).is_err());
    // Refused selections leave the program running.
    s.advance_to(40.0).unwrap();
    assert_eq!(s.current_phase(0).unwrap().0, 3);
}

#[test]
fn lane_area_readings_count_the_queue_at_red() {
    let sc = crossing((600.0, 600.0));
    let mut s = sim(&sc, &[600.0, 600.0]);
    // East-west is red for the first 36 s: its vehicles queue at the line.
    s.advance_to(35.25).unwrap();
    let steps = s.lane_area_steps().unwrap();
    let ew = sc.net.lane("ew_in_0").unwrap();
    let k = sc
        .lane_area_detectors
        .iter()
        .position(|d| d.lane_index == ew && d.id.starts_with("e2_in_"))
        .unwrap();
    let d = &sc.lane_area_detectors[k];
    let on: Vec<_> = s
        .vehicles_on_lane(ew)
        .into_iter()
        .filter(|(_, pos, _)| *pos > d.start)
        .collect();
    let halting = on.iter().filter(|(_, _, v)| *v < d.speed_threshold).count();
    assert!(halting >= 2, "{on:?}");
    assert_eq!(steps[k].halting_number as usize, halting, "{on:?}");
    assert_eq!(steps[k].vehicle_number as usize, on.len());
    // Collection started now: nobody has halted longer than 1 s yet.
    assert_eq!(steps[k].jam_length_vehicles, 0);
    s.advance_to(36.0).unwrap();
    let steps = s.lane_area_steps().unwrap();
    assert!(steps[k].jam_length_vehicles >= 2, "{:?}", steps[k]);
    let r = JunctionReadings::from_steps(0, &sc.lane_area_detectors, &steps);
    assert_eq!(r.incoming[&ew].halting, steps[k].halting_number);
}

/// Asks for another green at every decision.
struct AlwaysSwitch;

impl PhaseController for AlwaysSwitch {
    fn begin_episode(&mut self, _seed: u64) {}
    fn decide(&mut self, junctions: &[JunctionView<'_>]) -> Vec<Option<usize>> {
        junctions
            .iter()
            .map(|j| Some((j.green + 1) % j.program.greens.len()))
            .collect()
    }
}

/// Asks to keep the green shown at every decision.
struct AlwaysKeep;

impl PhaseController for AlwaysKeep {
    fn begin_episode(&mut self, _seed: u64) {}
    fn decide(&mut self, junctions: &[JunctionView<'_>]) -> Vec<Option<usize>> {
        junctions.iter().map(|j| Some(j.green)).collect()
    }
}

#[test]
fn min_and_max_green_bound_every_selected_green() {
    let sc = crossing((600.0, 600.0));
    let timing = PhaseTiming {
        decision_interval: 5.0,
        min_green: 12.0,
        max_green: 40.0,
        max_red: 0.0,
    };
    let step = sc.config.step_length;
    let interval = f64::from(timing.decision_steps(step)) * step;
    for (name, controller) in [
        ("switch", &mut AlwaysSwitch as &mut dyn PhaseController),
        ("keep", &mut AlwaysKeep),
    ] {
        let mut agent = Recorder {
            sim: sim(&sc, &[600.0, 600.0]),
            trace: Vec::new(),
        };
        let mut baseline = sim(&sc, &[600.0, 600.0]);
        let (out, _) = episode(&sc, &mut agent, &mut baseline, controller, timing);
        let greens: Vec<(usize, f64, f64)> = runs(&agent.trace)
            .into_iter()
            .filter(|r| r.0 == 0 || r.0 == 3)
            .collect();
        // The first green began before the run; the last is cut by its end.
        // A green counts from its nominal start (the end of the red before
        // it), which may lie up to one step before the step that shows it.
        for &(p, t0, t1) in &greens[1..greens.len() - 1] {
            let shown = t1 - t0 + step;
            assert!(
                shown + step + 1e-9 >= timing.min_green,
                "{name}: green {p} from {t0} s shown {shown} s"
            );
            assert!(
                shown <= timing.max_green + interval + 1e-9,
                "{name}: green {p} from {t0} s shown {shown} s"
            );
        }
        if name == "switch" {
            assert!(greens.len() > 50, "{name}: {} greens", greens.len());
        } else {
            // Max green ends every green, and no sooner.
            assert!(greens[1..greens.len() - 1]
                .iter()
                .all(|&(_, t0, t1)| t1 - t0 + 2.0 * step >= timing.max_green));
        }
        assert_eq!(agent.sim.crossings().red, 0, "{name}");
        assert!(out.switches > 0);
    }
}

/// A never-selecting controller leaves the agent the baseline's twin: every
/// reward is exactly 0 and the trip measures are those of a plain run.
fn identity(sc: &Scenario, seed: u64) {
    let name = &sc.config.name;
    let mut agent = MicroSim::new(sc, seed).unwrap();
    let mut baseline = MicroSim::new(sc, seed).unwrap();
    let ep = PhaseEpisode::new(sc, sc.config.phase_timing()).unwrap();
    let mut steps = Vec::new();
    let out = ep
        .run(&mut agent, &mut baseline, &mut OwnProgram, seed, &mut |s| {
            steps.push(s)
        })
        .unwrap();
    assert_eq!(out.agent, out.baseline, "{name}");
    assert_eq!(out.avg_reward, 0.0, "{name}");
    assert_eq!(out.switches, 0, "{name}");
    assert!(steps.len() > 100, "{name}: {} decisions", steps.len());
    for s in &steps {
        assert!(s.rewards.iter().all(|r| *r == 0.0), "{name}: {s:?}");
        assert!(s.applied.iter().all(Option::is_none), "{name}");
    }
    assert!(steps.last().unwrap().done && !steps[0].done);
    // The readings moved: the observations are not all empty roads.
    assert!(steps
        .iter()
        .any(|s| s.observations.iter().flatten().take(4).any(|x| *x > 0.0)));
    // `simulate --controller fixed`: one simulation, detector intervals every episode step.
    let mut plain = MicroSim::new(sc, seed).unwrap();
    while !plain.finished() {
        plain
            .advance_to(plain.time() + sc.config.episode_step)
            .unwrap();
        plain.take_detector_intervals().unwrap();
    }
    assert_eq!(out.agent, plain.summary().unwrap(), "{name}");
}

#[test]
fn never_selecting_is_the_own_program_on_the_crossing() {
    let mut sc = crossing((600.0, 300.0));
    // Seeded flows, as `simulate` runs them.
    sc.config.end = 1800.0;
    identity(&sc, 3);
}

#[test]
fn never_selecting_is_the_own_program_on_network_a_and_b() {
    for name in ["network-a", "network-b"] {
        if let Some(sc) = shipped(name) {
            identity(&sc, 1);
        }
    }
}

fn delay(sc: &Scenario, vph: &[f64], controller: &mut dyn PhaseController) -> (f64, f64) {
    let mut agent = sim(sc, vph);
    let mut baseline = sim(sc, vph);
    let (out, steps) = episode(
        sc,
        &mut agent,
        &mut baseline,
        controller,
        PhaseTiming::default(),
    );
    assert_eq!(agent.crossings().red, 0);
    assert!(steps.iter().all(|s| s.rewards.len() == 1));
    (out.agent.mean_delay_s, out.baseline.mean_delay_s)
}

#[test]
fn max_pressure_cuts_delay_on_an_asymmetric_crossing() {
    // 600 veh/h north-south against 120 east-west under a 30/30 s program.
    let sc = crossing((600.0, 120.0));
    let vph = [600.0, 120.0];
    let (mp, base) = delay(&sc, &vph, &mut MaxPressure);
    let change = delay_change_pct(mp, base);
    eprintln!("max-pressure {mp:.1} s vs own program {base:.1} s: {change:+.1} %");
    assert!(change < -20.0, "max-pressure {mp} s vs {base} s");
    let (own, base2) = delay(&sc, &vph, &mut OwnProgram);
    assert_eq!((own, base2), (base, base));
    let mut greedy = phase_controller("greedy").unwrap();
    let (g, _) = delay(&sc, &vph, greedy.as_mut());
    assert!(
        delay_change_pct(g, base) < -20.0,
        "greedy {g} s vs {base} s"
    );
}

#[test]
fn phase_episodes_are_deterministic_and_controllers_are_named() {
    let sc = crossing((600.0, 300.0));
    let run = |name: &str| {
        let mut c = phase_controller(name).unwrap();
        let mut a = MicroSim::new(&sc, 4).unwrap();
        let mut b = MicroSim::new(&sc, 4).unwrap();
        episode(&sc, &mut a, &mut b, c.as_mut(), PhaseTiming::default())
    };
    for name in ["random", "max-pressure"] {
        assert_eq!(run(name), run(name), "{name}");
    }
    let (random, steps) = run("random");
    assert_ne!(random.agent, random.baseline);
    assert!(steps.iter().any(|s| s.rewards[0] != 0.0));
    let msg = phase_controller("webster").err().unwrap().to_string();
    assert!(
        msg.contains("webster") && msg.contains("max-pressure"),
        "{msg}"
    );
}

/// Max-pressure and greedy on a shipped or cached scenario: (agent delay,
/// baseline delay, red crossings).
fn classic_on(sc: &Scenario, name: &str) -> (f64, f64, u64) {
    let mut c = phase_controller(name).unwrap();
    let mut agent = MicroSim::new(sc, 1).unwrap();
    let mut baseline = MicroSim::new(sc, 1).unwrap();
    let (out, _) = episode(
        sc,
        &mut agent,
        &mut baseline,
        c.as_mut(),
        PhaseTiming::default(),
    );
    (
        out.agent.mean_delay_s,
        out.baseline.mean_delay_s,
        agent.crossings().red,
    )
}

#[test]
fn classic_controllers_cut_delay_on_network_b_without_running_a_red() {
    // network-b's lanes carry straight and turning movements together:
    // phases are scored per movement, or its protected-left phases win
    // every tie with the through phases and the grid locks up.
    let Some(sc) = shipped("network-b") else {
        return;
    };
    for name in ["max-pressure", "greedy"] {
        let (agent, base, red) = classic_on(&sc, name);
        assert_eq!(red, 0, "{name}");
        assert!(
            delay_change_pct(agent, base) < -30.0,
            "{name}: {agent} s vs {base} s"
        );
    }
}

#[test]
fn the_phases_episode_runs_on_sumo_to_the_end() {
    let Some(sc) = shipped("network-a") else {
        return;
    };
    if support::sumo_or_skip("the_phases_episode_runs_on_sumo_to_the_end").is_none() {
        return;
    }
    let open = || worker::sumo::SumoSim::new(&sc, 1, worker::sumo::SumoOptions::default()).unwrap();
    // SUMO closes its connection at the end: the episode reads its last
    // interval before that, and the never-selecting identity holds there too.
    let (own, steps) = episode(
        &sc,
        &mut open(),
        &mut open(),
        &mut OwnProgram,
        PhaseTiming::default(),
    );
    assert_eq!(own.agent, own.baseline);
    assert!(steps.iter().all(|s| s.rewards.iter().all(|r| *r == 0.0)));
    assert!(steps.last().unwrap().done);
    let (mp, _) = episode(
        &sc,
        &mut open(),
        &mut open(),
        &mut MaxPressure,
        PhaseTiming::default(),
    );
    let change = delay_change_pct(mp.agent.mean_delay_s, mp.baseline.mean_delay_s);
    assert!(change < -20.0, "SUMO: max-pressure {change:+.1} %");
}

/// worker/tests/data/short-approach: the west approach ends in a lane
/// 0.2 m long, so its queue stands on the edge before it, and it has a
/// green of its own, last in the program.
fn short_approach() -> Scenario {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/short-approach");
    common::scenario::load(&dir).unwrap_or_else(|e| panic!("short-approach: {e}"))
}

#[test]
fn an_approach_shorter_than_its_detector_reads_the_lanes_before_it() {
    let sc = short_approach();
    let net = &sc.net;
    let lane = |id: &str| net.lane(id).unwrap_or_else(|| panic!("lane {id}"));
    let dets = &sc.lane_area_detectors;
    let own = dets
        .iter()
        .find(|d| d.id == "e2_in_PC_0")
        .expect("e2_in_PC_0");
    assert!(own.length() < 1.0, "{own:?}");
    let up: Vec<_> = dets
        .iter()
        .filter(|d| d.extends == Some(lane("PC_0")))
        .collect();
    // The junction P's internal lane whole, then the end of WP_0.
    let lanes: Vec<_> = up.iter().map(|d| d.lane.as_str()).collect();
    assert_eq!(lanes, [":P_0_0", "WP_0"], "{up:?}");
    assert_eq!(
        (up[0].start, up[0].end),
        (0.0, net.lanes[lane(":P_0_0")].length)
    );
    // Together they reach as far as a detector on a long lane.
    let covered: f64 = own.length() + up.iter().map(|d| d.length()).sum::<f64>();
    assert!((covered - GENERATED_E2_REACH).abs() < 1e-9, "{covered}");
    assert_eq!(up[1].end, net.lanes[lane("WP_0")].length);
    // Long approaches are not continued.
    assert!(dets
        .iter()
        .all(|d| d.extends.is_none() || d.extends == Some(lane("PC_0"))));

    // Queued on WP_0 at red: the junction reads them as the short lane's queue.
    let mut steps = vec![LaneAreaStep::default(); dets.len()];
    let k = dets.iter().position(|d| d.id == up[1].id).unwrap();
    steps[k].vehicle_number = 7;
    steps[k].halting_number = 6;
    let r = JunctionReadings::from_steps(0, dets, &steps);
    let read = r.incoming[&lane("PC_0")];
    assert_eq!((read.halting, read.approaching), (6, 1));
}

/// worker/tests/data/short-approach-inside: the west approach's last lane
/// (0.2 m) lies behind a priority junction 7.6 m long.
fn short_approach_inside() -> Scenario {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/short-approach-inside");
    common::scenario::load(&dir).unwrap_or_else(|e| panic!("short-approach-inside: {e}"))
}

/// For every step of the first `until` s of `sim`: the readings of the
/// detector `id` and what the junction reads for lane `queue_lane`.
fn readings_of(
    sim: &mut dyn Simulation,
    sc: &Scenario,
    id: &str,
    queue_lane: usize,
    until: f64,
) -> Vec<(f64, LaneAreaStep, u32)> {
    let dets = &sc.lane_area_detectors;
    let k = dets.iter().position(|d| d.id == id).expect(id);
    let mut out = Vec::new();
    let mut t = sc.config.begin;
    while t < until {
        t += sc.config.step_length;
        sim.advance_to(t).unwrap();
        let steps = sim.lane_area_steps().unwrap();
        let read = JunctionReadings::from_steps(0, dets, &steps).incoming[&queue_lane];
        out.push((t, steps[k], read.halting));
    }
    out
}

/// A car waiting at red stops a metre before the stop line (SUMO's
/// `jmStoplineGap`), so before a lane of 0.2 m it stands wholly inside the
/// junction before it. The approach's detectors cover that junction's
/// internal lane, and the light counts the car as its queue, on both
/// backends. Without them SUMO's max-pressure never saw such a car: on a
/// generated network whose turning lanes leave such pieces (corpus 36,
/// case 20) its delay was 64.3 s against the engine's 15.9 s, now 15.8 s.
#[test]
fn a_car_waiting_inside_the_junction_before_a_short_approach_is_seen() {
    let sc = short_approach_inside();
    let net = &sc.net;
    let inside = net.lane(":P_0_0").unwrap();
    let pc = net.lane("PC_0").unwrap();
    assert!(net.lanes[pc].length < 1.0 && net.lanes[inside].length > 7.0);
    let det = sc
        .lane_area_detectors
        .iter()
        .find(|d| d.lane_index == inside)
        .expect("a detector on :P_0_0");
    assert_eq!(det.extends, Some(pc));
    assert_eq!((det.start, det.end), (0.0, net.lanes[inside].length));

    // The west approach is red for the first 56 s; its first car (it
    // departs at 0 s, 285 m away) waits from about 25 s on.
    let mut micro = MicroSim::new(&sc, 1).unwrap();
    let read = readings_of(&mut micro, &sc, &det.id, pc, 50.0);
    let (_, last, halting) = read.last().unwrap();
    assert_eq!(last.halting_number, 1, "{read:?}");
    assert_eq!(*halting, 1, "{read:?}");
    let front = micro.vehicles_on_lane(inside);
    assert_eq!(front.len(), 1, "{front:?}");
    // Its front stands a metre before the stop line, at the end of PC_0.
    let to_line = net.lanes[inside].length + net.lanes[pc].length - front[0].1;
    assert!(
        (to_line - 1.0).abs() < 0.2,
        "{front:?}: {to_line} m before the line"
    );
    assert!(micro.vehicles_on_lane(pc).is_empty());

    if support::sumo_or_skip("the SUMO half of the car waiting inside the junction").is_none() {
        return;
    }
    let mut sumo =
        worker::sumo::SumoSim::new(&sc, 1, worker::sumo::SumoOptions::default()).unwrap();
    let read = readings_of(&mut sumo, &sc, &det.id, pc, 50.0);
    let (_, last, halting) = read.last().unwrap();
    assert_eq!(last.halting_number, 1, "SUMO: {read:?}");
    assert_eq!(*halting, 1, "SUMO: {read:?}");
    // The detector on PC_0 itself does not see it.
    let own = sc
        .lane_area_detectors
        .iter()
        .position(|d| d.lane_index == pc)
        .unwrap();
    assert_eq!(sumo.lane_area_steps().unwrap()[own].vehicle_number, 0);
}

/// Runs max-pressure and greedy on `sc` against its own program, seed 1,
/// first in the built-in engine, then in SUMO (skipped without SUMO, a
/// failure when `CI=true`), and hands each run to `check` with its backend,
/// controller and delay change (%). The starvation bound is off, so that
/// what serves an approach is what the controllers read, not `--max-red`.
fn under_max_pressure_and_greedy_on_both_backends(
    sc: &Scenario,
    check: &dyn Fn(&str, &str, &PhaseOutcome, f64),
) {
    let timing = PhaseTiming {
        max_red: 0.0,
        ..sc.config.phase_timing()
    };
    let run =
        |backend: &str, agent: &mut dyn Simulation, baseline: &mut dyn Simulation, name: &str| {
            let mut c = phase_controller(name).unwrap();
            let (out, _) = episode(sc, agent, baseline, c.as_mut(), timing);
            let change = delay_change_pct(out.agent.mean_delay_s, out.baseline.mean_delay_s);
            eprintln!("{backend} {name}: {change:+.1} %, {:?}", out.agent);
            check(backend, name, &out, change);
        };
    for name in ["max-pressure", "greedy"] {
        let (mut a, mut b) = (MicroSim::new(sc, 1).unwrap(), MicroSim::new(sc, 1).unwrap());
        run("micro", &mut a, &mut b, name);
    }
    if support::sumo_or_skip("the SUMO half of the controllers on both backends").is_none() {
        return;
    }
    let open = || worker::sumo::SumoSim::new(sc, 1, worker::sumo::SumoOptions::default()).unwrap();
    for name in ["max-pressure", "greedy"] {
        run("sumo", &mut open(), &mut open(), name);
    }
}

/// Under max-pressure and greedy the short approach is served, in the
/// built-in engine and in SUMO: every vehicle gets in, and delay falls below
/// the own program's. Reading the short lane alone, SUMO's queue stood
/// unseen before it: max-pressure +665 % delay, 71 vehicles never inserted.
#[test]
fn an_approach_shorter_than_its_detector_is_not_starved() {
    let sc = short_approach();
    under_max_pressure_and_greedy_on_both_backends(&sc, &|backend, name, out, change| {
        assert_eq!(
            out.agent.vehicles_waiting, 0,
            "{backend} {name}: {:?}",
            out.agent
        );
        assert_eq!(out.agent.vehicles_inserted, out.baseline.vehicles_inserted);
        assert!(change < -20.0, "{backend} {name}: {change:+.1} %");
    });
}

/// Whatever greens a controller picks, in whatever order, no link goes from
/// green straight to red (every switch's inter-phases yellow what the new
/// green stops, `common::phases::program::yellowed`), and no vehicle enters
/// a junction on red: on the shipped networks and every cached scenario the
/// engine models (the RESCO cities, sumo-rl's networks, SUMO's games), under
/// random phase selection every 10 s (no min green) and under max-pressure.
#[test]
fn no_green_turns_red_without_yellow_and_nobody_crosses_on_red() {
    let mut scenarios: Vec<Scenario> = ["network-a", "network-b"]
        .iter()
        .filter_map(|n| shipped(n))
        .collect();
    scenarios.push(short_approach());
    let cached = common::catalog::cached();
    if cached.is_empty() {
        assert_ne!(
            std::env::var("CI").as_deref(),
            Ok("true"),
            "the RESCO cities are required when CI=true: run `greenwave scenario fetch resco`"
        );
        eprintln!("RESCO cities skipped: run `greenwave scenario fetch resco`");
    }
    for (name, dir) in &cached {
        let sc = common::scenario::load(dir).unwrap_or_else(|e| panic!("{name}: {e}"));
        // What the engine refuses (persons, rail, ...) it does not run.
        if sc.unmodelled.is_empty() {
            scenarios.push(sc);
        }
    }
    for sc in &scenarios {
        let name = &sc.config.name;
        let tls: Vec<(usize, ProgramPhases)> = sc
            .controlled_tls
            .iter()
            .map(|&tl| (tl, ProgramPhases::new(&sc.net, tl)))
            .filter(|(_, p)| p.greens.len() > 1)
            .collect();
        let mut sim = MicroSim::new(sc, 3).unwrap();
        let mut rng = 12345u64;
        let mut abrupt_in_program = 0;
        let mut last: Vec<String> = tls.iter().map(|(tl, _)| sim.signal_state(*tl)).collect();
        let mut shown: Vec<usize> = vec![usize::MAX; tls.len()];
        // 20 simulated minutes, a random green every 10 s, 1 s steps.
        let end = (sc.config.begin + 1200.0).min(sc.config.end);
        let mut t = sc.config.begin;
        while t < end && !sim.finished() {
            if ((t - sc.config.begin) as u64).is_multiple_of(10) {
                for (k, (tl, p)) in tls.iter().enumerate() {
                    rng = rng
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    let g = (rng >> 33) as usize % p.greens.len();
                    if shown[k] != usize::MAX && shown[k] != g {
                        abrupt_in_program += usize::from(!p.abrupt_links(shown[k], g).is_empty());
                    }
                    shown[k] = g;
                    sim.select_green(*tl, p.greens[g].phase).unwrap();
                }
            }
            t += 1.0;
            sim.advance_to(t).unwrap();
            for (k, (tl, _)) in tls.iter().enumerate() {
                let now = sim.signal_state(*tl);
                for (i, (a, b)) in last[k].bytes().zip(now.bytes()).enumerate() {
                    assert!(
                        !(matches!(a, b'G' | b'g') && matches!(b, b'r' | b's')),
                        "{name}: light {} link {i} went from green to red at t={t}: {} -> {now}",
                        sc.net.tl_logics[*tl].id,
                        last[k]
                    );
                }
                last[k] = now;
            }
        }
        eprintln!("{name}: {abrupt_in_program} switches the program's own inter-phases would not have yellowed");
        assert_eq!(sim.crossings().red, 0, "{name}: {:?}", sim.crossings());
        // Max-pressure, the whole run: nobody crosses on red either.
        let mut agent = MicroSim::new(sc, 4).unwrap();
        let mut baseline = MicroSim::new(sc, 4).unwrap();
        episode(
            sc,
            &mut agent,
            &mut baseline,
            &mut MaxPressure,
            sc.config.phase_timing(),
        );
        assert_eq!(agent.crossings().red, 0, "{name}: {:?}", agent.crossings());
    }
}

/// worker/tests/data/long-approach: the west approach is 700 m long and
/// carries more than its share of the program's green passes, so its queue
/// grows far past the generated 100 m detector; the other three carry 250
/// vehicles an hour.
fn long_approach() -> Scenario {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/long-approach");
    common::scenario::load(&dir).unwrap_or_else(|e| panic!("long-approach: {e}"))
}

/// Under max-pressure and greedy the long approach is served although its
/// detector sees only its first 100 m: every vehicle gets in (the own
/// program leaves 55 waiting to enter at the end), and delay falls below
/// the own program's, in the built-in engine and in SUMO.
#[test]
fn an_approach_longer_than_its_detector_is_not_starved() {
    let sc = long_approach();
    under_max_pressure_and_greedy_on_both_backends(&sc, &|backend, name, out, change| {
        assert!(out.baseline.vehicles_waiting > 20, "{:?}", out.baseline);
        assert_eq!(
            out.agent.vehicles_waiting, 0,
            "{backend} {name}: {:?}",
            out.agent
        );
        assert!(change < -20.0, "{backend} {name}: {change:+.1} %");
    });
}

/// Wraps a controller and measures, at its decisions, the longest time a
/// link of any junction has been without green while a vehicle stood or
/// approached on its lane's detector (time counted in decisions from the
/// scenario's begin).
struct LongestRed<'c> {
    inner: &'c mut dyn PhaseController,
    interval: f64,
    decisions: u32,
    /// (junction, link) → time its link was last seen green.
    last_green: std::collections::HashMap<(usize, u32), f64>,
    longest: f64,
}

impl PhaseController for LongestRed<'_> {
    fn begin_episode(&mut self, seed: u64) {
        self.inner.begin_episode(seed);
    }
    fn decide(&mut self, junctions: &[JunctionView<'_>]) -> Vec<Option<usize>> {
        let now = f64::from(self.decisions) * self.interval;
        self.decisions += 1;
        for (k, j) in junctions.iter().enumerate() {
            if !j.switching {
                for m in &j.program.greens[j.green].movements {
                    self.last_green.insert((k, m.link_index), now);
                }
            }
            for m in j.program.greens.iter().flat_map(|g| &g.movements) {
                let waiting = j
                    .readings
                    .incoming
                    .get(&m.from_lane)
                    .is_some_and(|r| r.halting + r.approaching > 0);
                let since = *self.last_green.get(&(k, m.link_index)).unwrap_or(&0.0);
                if waiting {
                    self.longest = self.longest.max(now - since);
                }
            }
        }
        self.inner.decide(junctions)
    }
}

/// `--max-red`: no link with a vehicle waiting stays red much past the
/// bound (one decision to notice, one for min green, the inter-phases, one
/// to see the green), under max-pressure and greedy, on the long approach,
/// on it with a light west approach beside busy others, and on network-b.
/// Without the bound, max-pressure and greedy leave the light approach's
/// lone vehicles red for minutes (250 s and 370 s measured).
#[test]
fn max_red_bounds_how_long_a_waiting_link_stays_red() {
    // The long approach turned light (60 vehicles an hour) beside busy
    // others: max-pressure and greedy leave its lone vehicles waiting
    // while the other greens' queues stay longer.
    let mut light_west = long_approach();
    for item in &mut light_west.demand.items {
        let rate = match item.id.as_str() {
            "we" => 60.0,
            "ew" => 700.0,
            _ => 500.0,
        };
        if let DemandKind::Flow { rate: r, .. } = &mut item.kind {
            *r = FlowRate::VehsPerHour(rate);
        }
    }
    let light_name = "long-approach, light west";
    light_west.config.name = light_name.into();
    let mut scenarios = vec![long_approach(), light_west];
    scenarios.extend(shipped("network-b"));
    for sc in &scenarios {
        for name in ["max-pressure", "greedy"] {
            let longest = |max_red: f64| {
                let timing = PhaseTiming {
                    max_red,
                    ..sc.config.phase_timing()
                };
                let mut inner = phase_controller(name).unwrap();
                let mut rec = LongestRed {
                    inner: inner.as_mut(),
                    interval: f64::from(timing.decision_steps(sc.config.step_length))
                        * sc.config.step_length,
                    decisions: 0,
                    last_green: Default::default(),
                    longest: 0.0,
                };
                let (mut a, mut b) = (MicroSim::new(sc, 1).unwrap(), MicroSim::new(sc, 1).unwrap());
                let (out, _) = episode(sc, &mut a, &mut b, &mut rec, timing);
                (rec.longest, rec.interval, out)
            };
            let (free, interval, _) = longest(0.0);
            let max_red = 60.0;
            let (bounded, _, out) = longest(max_red);
            eprintln!(
                "{} {name}: longest red with a vehicle waiting {free:.0} s, with --max-red {max_red}: {bounded:.0} s; {:?}",
                sc.config.name, out.agent
            );
            assert!(
                bounded <= max_red + 3.0 * interval + 6.0 + 1e-6,
                "{} {name}: {bounded} s",
                sc.config.name
            );
            if sc.config.name == light_name {
                assert!(free > 2.0 * max_red, "{light_name} {name}: {free} s");
            }
        }
    }
}
