//! What the SUMO test files share: the shipped scenarios and SUMO itself,
//! required under CI and skipped with a message elsewhere.

use std::path::{Path, PathBuf};

use common::model::Scenario;
use worker::sumo::SumoBinary;

pub fn scenario_dir(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../scenarios")
        .join(name)
}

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
