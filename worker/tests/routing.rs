//! Trips routed as SUMO routes them, on a hand-built detour
//! (tests/data/jam-detour: from OJ to DZ either over JS and the slow
//! bottleneck SD, or around over JL and LD). On the empty network the way
//! over the bottleneck is the fastest, so that is every trip's load-time
//! route; the bottleneck takes fewer cars than the demand, a queue grows on
//! JS, and trips that depart later take the detour, routed at departure on
//! the travel times of the moment (SUMO's routing device).

use std::path::Path;

use common::model::Scenario;
use common::sumo::meandata::MeanData;
use worker::backend::Simulation;
use worker::micro::MicroSim;
use worker::sumo::lane_data::sumo_lane_data;

// Only SUMO's detection is needed here, not the shipped scenarios.
#[allow(dead_code)]
mod support;
use support::{micro_edge_data, sumo_or_skip};

fn detour() -> Scenario {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/jam-detour");
    common::scenario::load(&dir).expect("jam-detour loads")
}

fn edge_ids(scenario: &Scenario, edges: &[usize]) -> Vec<String> {
    edges
        .iter()
        .map(|&e| scenario.net.edges[e].id.clone())
        .collect()
}

/// Vehicles that came onto `edge`, and the share of those that came onto
/// the detour's first edge among all that left the origin's junction.
fn came_onto(d: &MeanData, edge: &str) -> f64 {
    d.edges.get(edge).map_or(0.0, |t| t.entered + t.departed)
}

fn detour_share(d: &MeanData) -> f64 {
    let (short, long) = (came_onto(d, "JS"), came_onto(d, "JL"));
    long / (short + long).max(1.0)
}

#[test]
fn a_trip_keeps_its_stops_and_gets_the_empty_network_route() {
    let scenario = detour();
    let item = &scenario.demand.items[0];
    assert_eq!(edge_ids(&scenario, &item.trip_stops), ["OJ", "DZ"]);
    assert_eq!(
        edge_ids(&scenario, &item.route),
        ["OJ", "JS", "SD", "DZ"],
        "over the bottleneck: 21.6 s + 25 s against 61.6 s around"
    );
}

#[test]
fn trips_take_the_detour_once_the_bottleneck_jams() {
    let scenario = detour();
    let routed = micro_edge_data(&scenario, 1);
    let share = detour_share(&routed);
    assert!(
        share > 0.5,
        "trips routed at departure: {:.0} % took the detour",
        100.0 * share
    );
    assert!(
        came_onto(&routed, "JS") > 30.0,
        "the first trips go over the bottleneck"
    );

    // The same demand with its load-time route fixed: nobody detours, and
    // the queue before the bottleneck (back to the insertion backlog)
    // costs far more.
    let mut fixed = scenario.clone();
    fixed.demand.items[0].trip_stops.clear();
    let fixed_data = micro_edge_data(&fixed, 1);
    assert_eq!(came_onto(&fixed_data, "JL"), 0.0);
    let delay = |s: &Scenario| {
        let mut sim = MicroSim::new(s, 1).unwrap();
        sim.advance_to(s.config.end).unwrap();
        sim.summary().unwrap().mean_delay_s
    };
    let (d_fixed, d_routed) = (delay(&fixed), delay(&scenario));
    assert!(
        d_fixed > 2.0 * d_routed,
        "mean delay {d_fixed:.0} s with fixed routes, {d_routed:.0} s routed at departure"
    );

    // Deterministic: the same seed routes every trip the same way.
    let again = micro_edge_data(&scenario, 1);
    assert_eq!(came_onto(&again, "JL"), came_onto(&routed, "JL"));
}

/// SUMO on the same files: its trips detour too, in a share close to the
/// engine's.
#[test]
fn sumo_detours_as_much() {
    if sumo_or_skip("sumo_detours_as_much").is_none() {
        return;
    }
    let scenario = detour();
    for seed in [1, 2] {
        let micro = detour_share(&micro_edge_data(&scenario, seed));
        let sumo = detour_share(&sumo_lane_data(&scenario, seed).unwrap());
        assert!(
            sumo > 0.5,
            "seed {seed}: SUMO detours {:.0} %",
            100.0 * sumo
        );
        assert!(
            (micro - sumo).abs() < 0.15,
            "seed {seed}: detour share micro {:.2}, SUMO {:.2}",
            micro,
            sumo
        );
    }
}
