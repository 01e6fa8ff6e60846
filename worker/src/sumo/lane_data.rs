//! One plain SUMO run of a scenario (no TraCI) that writes its `laneData`
//! (junction-internal lanes included) and reads it back: the per-lane and
//! per-edge traffic SUMO's own meandata counts, to set beside the
//! engine's ([`crate::micro::EdgeData`]) on the same files and seed.

use common::model::Scenario;
use common::sumo::meandata::{read_meandata, MeanData};

use super::files::{add_additional, lane_data_additional, scenario_files};
use super::process::{run_args, SumoBinary, QUIET_ARGS};
use super::SumoOptions;
use crate::backend::BackendError;

/// Runs `scenario` with `seed` on SUMO under its own programs, with the
/// options `compare` gives it (`SumoOptions::for_scenario`), and returns
/// its traffic per lane and per edge over the whole run.
pub fn sumo_lane_data(scenario: &Scenario, seed: u64) -> Result<MeanData, BackendError> {
    let cfg = &scenario.config;
    let sumo = SumoBinary::find()?;
    let work = tempfile::Builder::new()
        .prefix("greenwave-lanedata-")
        .tempdir()
        .map_err(|e| BackendError::Sumo(format!("cannot create a work folder: {e}")))?;
    let out = work.path().join("lanes.xml");
    let add = lane_data_additional(work.path(), &out, cfg.end - cfg.begin)?;
    let mut args = scenario_files(scenario, work.path())?;
    add_additional(&mut args, &add);
    args.extend(run_args(scenario, seed));
    args.extend(QUIET_ARGS.map(String::from));
    args.extend(SumoOptions::for_scenario(scenario).extra_args);
    let output = sumo
        .command()
        .args(&args)
        .stdin(std::process::Stdio::null())
        .output()
        .map_err(|e| BackendError::Sumo(format!("cannot run {}: {e}", sumo.path().display())))?;
    if !output.status.success() {
        let err = String::from_utf8_lossy(&output.stderr);
        let tail: String = err.lines().rev().take(5).collect::<Vec<_>>().join(" | ");
        return Err(BackendError::Sumo(format!(
            "{} on scenario {} (seed {seed}) exited with {}: {tail}",
            sumo.path().display(),
            scenario.dir.display(),
            output.status
        )));
    }
    read_meandata(&out).map_err(|e| BackendError::Sumo(e.to_string()))
}
