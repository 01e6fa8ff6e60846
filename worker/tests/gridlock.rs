//! Gridlocks and teleporting on a hand-built deadlock (tests/data/ring-deadlock:
//! a one-way ring of four roads so full that every front car waits for room
//! on the next): the built-in engine's gridlock detector names the cycle,
//! and teleporting follows SUMO's `--time-to-teleport` (off at 0 or below,
//! SUMO's 300 s when the scenario says nothing), as SUMO does on the same
//! files.

use std::collections::BTreeSet;
use std::path::Path;

use common::model::Scenario;
use worker::backend::Simulation;
use worker::micro::{MicroSim, WaitReason};
use worker::sumo::{SumoOptions, SumoSim};

mod support;
use support::{network_a, sumo_or_skip};

/// Cars in the ring: 13 on each of its four roads.
const CARS: u64 = 52;

fn ring(time_to_teleport: Option<f64>) -> Scenario {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/ring-deadlock");
    let mut scenario = common::scenario::load(&dir).expect("ring-deadlock loads");
    assert_eq!(
        scenario.config.time_to_teleport,
        Some(-1.0),
        "the scenario's own setting is off"
    );
    scenario.config.time_to_teleport = time_to_teleport;
    scenario
}

/// Runs the engine to `until`, checking its invariants every second.
fn run_to(sim: &mut MicroSim, until: f64) {
    while sim.time() < until - 1e-9 && !sim.finished() {
        sim.advance_to(sim.time() + 1.0).unwrap();
        sim.check_invariants().unwrap();
    }
}

fn next_on_ring(lane: &str) -> &'static str {
    match lane {
        "AB_0" => "BC_0",
        "BC_0" => "CD_0",
        "CD_0" => "DA_0",
        "DA_0" => "AB_0",
        other => panic!("lane {other} is not a ring road"),
    }
}

#[test]
fn ring_deadlock_holds_without_teleporting_and_the_detector_names_the_cycle() {
    let scenario = ring(Some(-1.0));
    let mut sim = MicroSim::new(&scenario, 1).unwrap();
    run_to(&mut sim, 30.0);
    assert!(
        sim.gridlocks(60.0).is_empty(),
        "nobody has stood 60 s at t=30"
    );
    run_to(&mut sim, scenario.config.end);
    let summary = sim.summary().unwrap();
    assert_eq!(summary.vehicles_inserted, CARS);
    assert_eq!(summary.vehicles_arrived, 0, "{summary:?}");
    assert_eq!(sim.teleports(), 0);

    let gridlocks = sim.gridlocks(60.0);
    assert_eq!(gridlocks.len(), 1, "{gridlocks:?}");
    let g = &gridlocks[0];
    let lanes: BTreeSet<&str> = g.waits.iter().map(|w| w.lane.as_str()).collect();
    assert_eq!(
        lanes,
        BTreeSet::from(["AB_0", "BC_0", "CD_0", "DA_0"]),
        "{}",
        g.describe()
    );
    for (k, w) in g.waits.iter().enumerate() {
        let next = &g.waits[(k + 1) % g.waits.len()];
        assert_eq!(w.reason, WaitReason::Space, "{}", g.describe());
        assert_eq!(w.blocked_by_lane, next_on_ring(&w.lane));
        assert_eq!(w.blocked_by_lane, next.lane, "each waits on the next");
        assert_eq!(w.blocked_by, next.vehicle);
        assert!(w.standing_s > 800.0, "{}", g.describe());
        assert!(w.vehicle.starts_with(&w.lane[..2]), "{}", g.describe());
    }
    assert!(g.describe().contains("waits for room on"));
    assert!(
        sim.gridlocks(g.standing_s() + 1.0).is_empty(),
        "a cycle standing for less than asked is no gridlock"
    );
}

#[test]
fn ring_deadlock_teleports_after_time_to_teleport_and_everyone_arrives() {
    let scenario = ring(Some(60.0));
    let mut sim = MicroSim::new(&scenario, 1).unwrap();
    run_to(&mut sim, 60.0);
    assert_eq!(sim.teleports(), 0, "nobody has stood longer than 60 s yet");
    assert_eq!(sim.gridlocks(50.0).len(), 1);
    run_to(&mut sim, 63.0);
    assert!(sim.teleports() > 0, "the front cars teleport at 61 s");
    assert!(
        sim.gridlocks(50.0).is_empty(),
        "teleporting broke the cycle"
    );
    run_to(&mut sim, scenario.config.end);
    let summary = sim.summary().unwrap();
    assert_eq!(summary.vehicles_arrived, CARS, "{summary:?}");
    assert_eq!(summary.vehicles_unfinished, 0);
    assert_eq!(sim.teleporting(), 0);
    assert_eq!(Simulation::teleports(&sim), Some(sim.teleports()));
}

#[test]
fn sumo_default_time_to_teleport_applies_when_the_scenario_says_nothing() {
    let scenario = ring(None);
    let mut sim = MicroSim::new(&scenario, 1).unwrap();
    run_to(&mut sim, 300.0);
    assert_eq!(sim.teleports(), 0);
    assert_eq!(sim.summary().unwrap().vehicles_arrived, 0);
    run_to(&mut sim, 303.0);
    assert!(sim.teleports() > 0, "SUMO's default is 300 s");
}

#[test]
fn zero_time_to_teleport_turns_teleporting_off() {
    let scenario = ring(Some(0.0));
    let mut sim = MicroSim::new(&scenario, 1).unwrap();
    run_to(&mut sim, scenario.config.end);
    assert_eq!(sim.teleports(), 0);
    assert_eq!(sim.summary().unwrap().vehicles_arrived, 0);
}

#[test]
fn queues_at_red_lights_are_no_gridlock() {
    let scenario = network_a();
    let mut sim = MicroSim::new(&scenario, 1).unwrap();
    let mut t = 0.0;
    while !sim.finished() {
        t += 30.0;
        sim.advance_to(t).unwrap();
        let g = sim.gridlocks(20.0);
        assert!(g.is_empty(), "t={t}: {}", g[0].describe());
    }
    assert_eq!(sim.teleports(), 0);
}

#[test]
fn sumo_agrees_on_the_ring_deadlock_with_teleporting_off_and_on() {
    let Some(sumo) = sumo_or_skip("sumo_agrees_on_the_ring_deadlock_with_teleporting_off_and_on")
    else {
        return;
    };
    for (teleport, arrived) in [(-1.0, 0), (60.0, CARS)] {
        let scenario = ring(Some(teleport));
        let options = SumoOptions {
            binary: Some(sumo.path().to_path_buf()),
            ..SumoOptions::for_scenario(&scenario)
        };
        let mut sumo_sim = SumoSim::new(&scenario, 1, options).unwrap();
        sumo_sim.advance_to(scenario.config.end).unwrap();
        let s = sumo_sim.summary().unwrap();
        let mut micro = MicroSim::new(&scenario, 1).unwrap();
        micro.advance_to(scenario.config.end).unwrap();
        let m = micro.summary().unwrap();
        let (st, mt) = (sumo_sim.teleports(), Simulation::teleports(&micro));
        let context = format!(
            "time-to-teleport {teleport}: SUMO {s:?}, {st:?} teleports; micro {m:?}, {mt:?} teleports"
        );
        assert_eq!(s.vehicles_inserted, CARS, "{context}");
        assert_eq!(s.vehicles_arrived, arrived, "{context}");
        assert_eq!(m.vehicles_arrived, arrived, "{context}");
        if teleport > 0.0 {
            assert!(st.unwrap() > 0 && mt.unwrap() > 0, "{context}");
        } else {
            assert_eq!((st, mt), (Some(0), Some(0)), "{context}");
        }
    }
}
