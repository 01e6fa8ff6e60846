//! Per-edge traffic of the built-in engine (`micro::EdgeData`) against
//! SUMO's own laneData (`sumo::lane_data`) on the same files and seed: the
//! same edge ids, and flows that agree.

use std::collections::BTreeSet;

use common::model::EdgeFunction;
use common::sumo::meandata::MeanData;
use worker::backend::Simulation;
use worker::micro::{EdgeData, MicroSim};
use worker::sumo::lane_data::sumo_lane_data;

mod support;
use support::{network_a, sumo_or_skip};

fn micro_edge_data(scenario: &common::model::Scenario, seed: u64) -> (MeanData, u64) {
    let mut sim = MicroSim::new(scenario, seed).unwrap();
    let mut acc = EdgeData::new(&sim);
    while !sim.finished() {
        sim.step();
        sim.record_edge_data(&mut acc);
    }
    let inserted = sim.summary().unwrap().vehicles_inserted;
    (acc.mean_data(&scenario.net), inserted)
}

/// The engine's own bookkeeping: every inserted vehicle departs on exactly
/// one edge, the period is the run's, and vehicle-seconds are the
/// engine's vehicle-steps times the step length (but for a step per vehicle).
#[test]
fn micro_edge_data_accounts_for_every_vehicle() {
    let scenario = network_a();
    let (m, inserted) = micro_edge_data(&scenario, 1);
    let departed: f64 = m.edges.values().map(|t| t.departed).sum();
    assert_eq!(departed, inserted as f64);
    assert_eq!(m.period_s, scenario.config.end - scenario.config.begin);
    let mut sim = MicroSim::new(&scenario, 1).unwrap();
    sim.advance_to(scenario.config.end).unwrap();
    let steps = sim.summary().unwrap().vehicle_steps as f64;
    let sampled: f64 = m.edges.values().map(|t| t.sampled_s).sum();
    // The engine counts a vehicle-step while moving it (an arriving
    // vehicle's last step included, an inserted one's first not); the
    // accumulator after the step: they differ by at most a step per vehicle.
    let recorded = sampled / scenario.config.step_length;
    assert!(
        (recorded - steps).abs() <= inserted as f64,
        "{recorded} recorded vehicle-steps against the engine's {steps} ({inserted} inserted)"
    );
    for (id, t) in &m.edges {
        assert!(
            t.waiting_s <= t.sampled_s && t.time_loss_s <= t.sampled_s + 1e-9,
            "{id}: {t:?}"
        );
    }
}

/// network-a, seed 1: both backends report the same normal edges, and on
/// each the vehicles that came onto it (entered + departed) agree within
/// 2 % or 3 vehicles; total vehicle-seconds within 10 %.
#[test]
fn micro_edge_flows_match_sumo_lane_data() {
    if sumo_or_skip("micro_edge_flows_match_sumo_lane_data").is_none() {
        return;
    }
    let scenario = network_a();
    let (m, _) = micro_edge_data(&scenario, 1);
    let s = sumo_lane_data(&scenario, 1).unwrap();
    assert_eq!(s.period_s, m.period_s);
    let normal = |d: &MeanData| -> BTreeSet<String> {
        d.edges
            .iter()
            .filter(|(id, t)| {
                let e = scenario
                    .net
                    .edge(id)
                    .unwrap_or_else(|| panic!("unknown edge {id}"));
                scenario.net.edges[e].function == EdgeFunction::Normal && t.sampled_s > 0.0
            })
            .map(|(id, _)| id.clone())
            .collect()
    };
    let ids = normal(&m);
    assert_eq!(ids, normal(&s));
    assert!(ids.len() >= 8, "{ids:?}");
    for id in &ids {
        let (a, b) = (m.edges[id], s.edges[id]);
        let (fa, fb) = (a.entered + a.departed, b.entered + b.departed);
        assert!(fb > 50.0, "{id}: SUMO's flow {fb}");
        assert!(
            (fa - fb).abs() <= (0.02 * fb).max(3.0),
            "{id}: micro {fa} vehicles against SUMO's {fb} ({a:?} / {b:?})"
        );
    }
    let total = |d: &MeanData| d.edges.values().map(|t| t.sampled_s).sum::<f64>();
    let (tm, ts) = (total(&m), total(&s));
    assert!(
        (tm - ts).abs() < 0.1 * ts,
        "vehicle-seconds micro {tm} / sumo {ts}"
    );
}
