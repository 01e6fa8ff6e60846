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
