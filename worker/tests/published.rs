//! Published scenarios hold what the built-in engine does not model: it
//! refuses them, naming the construct and pointing to SUMO, and the SUMO
//! backend runs the folder as it is (skipped with a message when SUMO is not
//! installed, failing when `CI=true`).

use std::path::Path;

use worker::backend::Simulation;
use worker::micro::MicroSim;
use worker::sumo::{SumoOptions, SumoSim};

mod support;
use support::{scenario_dir, sumo_or_skip};

/// network-a's network and loops, one vehicle on N→C→S, and a `.sumocfg`;
/// `vehicle` is the vehicle element.
fn folder(dir: &Path, vehicle: &str) {
    let a = scenario_dir("network-a");
    for f in ["network-a.net.xml", "network-a.det.add.xml"] {
        std::fs::copy(a.join(f), dir.join(f)).unwrap();
    }
    std::fs::write(
        dir.join("t.rou.xml"),
        format!("<routes>\n  <route id=\"ns\" edges=\"N2C C2S\"/>\n  {vehicle}\n</routes>\n"),
    )
    .unwrap();
    std::fs::write(
        dir.join("t.sumocfg"),
        "<configuration><input><net-file value=\"network-a.net.xml\"/><route-files value=\"t.rou.xml\"/>\
         <additional-files value=\"network-a.det.add.xml\"/></input><time><begin value=\"0\"/><end value=\"600\"/></time></configuration>\n",
    )
    .unwrap();
}

fn sumo_travel_time(dir: &Path) -> f64 {
    let scenario = common::scenario::load(dir).unwrap();
    let mut sim = SumoSim::new(&scenario, 1, SumoOptions::for_scenario(&scenario))
        .expect("SUMO runs the folder");
    sim.advance_to(scenario.config.end).unwrap();
    let trips = sim.summary().unwrap();
    assert_eq!(trips.vehicles_arrived, 1, "{trips:?}");
    trips.mean_travel_time_s
}

#[test]
fn a_vehicle_with_a_stop_is_refused_by_the_engine_and_stops_in_sumo() {
    let stops = tempfile::tempdir().unwrap();
    folder(
        stops.path(),
        "<vehicle id=\"v\" route=\"ns\" depart=\"0\"><stop lane=\"C2S_0\" endPos=\"200\" duration=\"60\"/></vehicle>",
    );
    let scenario = common::scenario::load(stops.path()).unwrap();
    assert_eq!(scenario.unmodelled.len(), 1, "{:?}", scenario.unmodelled);
    let err = MicroSim::new(&scenario, 1)
        .err()
        .expect("the engine refuses it")
        .to_string();
    for says in ["<stop>", "t.rou.xml:3", "--backend sumo"] {
        assert!(err.contains(says), "{says:?} missing from: {err}");
    }

    let Some(_) = sumo_or_skip("a_vehicle_with_a_stop_is_refused_by_the_engine_and_stops_in_sumo")
    else {
        return;
    };
    let plain = tempfile::tempdir().unwrap();
    folder(
        plain.path(),
        "<vehicle id=\"v\" route=\"ns\" depart=\"0\"/>",
    );
    let (with_stop, without) = (
        sumo_travel_time(stops.path()),
        sumo_travel_time(plain.path()),
    );
    // The stop's 60 s, and the braking and starting around it.
    assert!(
        with_stop - without >= 60.0,
        "travel time with the stop {with_stop} s, without {without} s"
    );
}

/// network-a with its light running `type`: the same greens of 40 s, for
/// an actuated program between 5 and 80 s.
fn network_a_with_program(dir: &Path, actuated: bool) {
    let a = scenario_dir("network-a");
    for f in [
        "network-a.net.xml",
        "network-a.rou.xml",
        "network-a.det.add.xml",
    ] {
        std::fs::copy(a.join(f), dir.join(f)).unwrap();
    }
    let (kind, bounds) = if actuated {
        ("actuated", "minDur=\"5\" maxDur=\"80\"")
    } else {
        ("static", "")
    };
    std::fs::write(
        dir.join("program.add.xml"),
        format!(
            "<additional>\n  <tlLogic id=\"C\" type=\"{kind}\" programID=\"1\" offset=\"0\">\n\
             <phase duration=\"40\" {bounds} state=\"rrrGGGrrrGGG\"/>\n<phase duration=\"3\" state=\"rrryyyrrryyy\"/>\n\
             <phase duration=\"2\" state=\"rrrrrrrrrrrr\"/>\n<phase duration=\"40\" {bounds} state=\"GGGrrrGGGrrr\"/>\n\
             <phase duration=\"3\" state=\"yyyrrryyyrrr\"/>\n<phase duration=\"2\" state=\"rrrrrrrrrrrr\"/>\n\
             </tlLogic>\n</additional>\n"
        ),
    )
    .unwrap();
    std::fs::write(
        dir.join("t.sumocfg"),
        "<configuration><input><net-file value=\"network-a.net.xml\"/><route-files value=\"network-a.rou.xml\"/>\
         <additional-files value=\"network-a.det.add.xml,program.add.xml\"/></input>\
         <time><begin value=\"0\"/><end value=\"3600\"/><step-length value=\"0.75\"/></time></configuration>\n",
    )
    .unwrap();
}

/// Mean delay over seeds 1 and 2, in the built-in engine and in SUMO.
fn mean_delays(dir: &Path) -> (f64, f64) {
    let scenario = common::scenario::load(dir).unwrap();
    assert!(scenario.unmodelled.is_empty(), "{:?}", scenario.unmodelled);
    let (mut micro, mut sumo) = (0.0, 0.0);
    for seed in [1, 2] {
        let mut m = MicroSim::new(&scenario, seed).unwrap();
        m.advance_to(scenario.config.end).unwrap();
        micro += m.summary().unwrap().mean_delay_s / 2.0;
        let mut s = SumoSim::new(&scenario, seed, SumoOptions::for_scenario(&scenario)).unwrap();
        s.advance_to(scenario.config.end).unwrap();
        sumo += s.summary().unwrap().mean_delay_s / 2.0;
    }
    (micro, sumo)
}

#[test]
fn an_actuated_program_runs_as_sumo_runs_it() {
    let Some(_) = sumo_or_skip("an_actuated_program_runs_as_sumo_runs_it") else {
        return;
    };
    let (act, fixed) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    network_a_with_program(act.path(), true);
    network_a_with_program(fixed.path(), false);
    let (act_micro, act_sumo) = mean_delays(act.path());
    let (fixed_micro, fixed_sumo) = mean_delays(fixed.path());
    // The actuation matters: SUMO's actuated program cuts the delay of the
    // same program run fixed-time by far more than the fidelity target ...
    assert!(
        act_sumo < 0.75 * fixed_sumo,
        "SUMO: actuated {act_sumo:.1} s, fixed {fixed_sumo:.1} s"
    );
    // ... and the built-in engine follows SUMO in both (targets: ±15 %).
    for (what, micro, sumo) in [
        ("actuated", act_micro, act_sumo),
        ("fixed", fixed_micro, fixed_sumo),
    ] {
        assert!(
            ((micro - sumo) / sumo).abs() <= 0.15,
            "{what}: micro {micro:.2} s, SUMO {sumo:.2} s"
        );
    }
}
