//! What the SUMO test files share: the shipped scenarios and SUMO itself,
//! required under CI and skipped with a message elsewhere.

use std::path::{Path, PathBuf};

use common::model::Scenario;
use common::sumo::meandata::MeanData;
use worker::backend::Simulation;
use worker::micro::MicroSim;
use worker::sumo::SumoBinary;

pub fn scenario_dir(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../scenarios")
        .join(name)
}

#[allow(dead_code)]
pub fn network_a() -> Scenario {
    common::scenario::load(&scenario_dir("network-a")).expect("network-a loads")
}

/// SUMO's binary, or `None` (with a message) when it is not installed.
pub fn sumo_or_skip(test: &str) -> Option<SumoBinary> {
    match SumoBinary::find() {
        Ok(p) => Some(p),
        Err(e) if std::env::var("CI").as_deref() == Ok("true") => {
            panic!("{test}: SUMO is required when CI=true: {e}")
        }
        Err(e) => {
            eprintln!("skipping {test}: {e}");
            None
        }
    }
}

/// The built-in engine's edge and lane data (SUMO's edgeData/laneData
/// measures) over one whole run of `scenario`.
#[allow(dead_code)]
pub fn micro_edge_data(scenario: &Scenario, seed: u64) -> MeanData {
    let mut sim = MicroSim::new(scenario, seed).unwrap();
    sim.record_traffic();
    sim.advance_to(scenario.config.end).unwrap();
    sim.traffic(&scenario.net)
        .unwrap()
        .expect("the engine records its traffic once asked to")
}
