//! `greenwave export` of a `dqn` run: the shared network as safetensors
//! and a JSON sidecar that says what a row is, which greens each junction
//! chooses among and how the network scores them, so that the controller
//! can run outside greenwave.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use common::model::Scenario;
use common::phases::features::{COUNT_SCALE, FEATURE_NAMES, GREEN_FEATURES};
use common::phases::program::ProgramPhases;
use common::phases::qnet::QPolicy;
use serde::Serialize;

use crate::trained::Trained;

/// One green a junction can choose.
#[derive(Debug, Serialize, serde::Deserialize, PartialEq)]
pub struct Green {
    /// The row (and action) index.
    pub index: usize,
    /// Index of the phase in the traffic light's program.
    pub phase: usize,
    /// SUMO's signal state string of the phase.
    pub state: String,
    /// Lanes whose vehicles the green serves (the in-lanes of its rows' counts).
    pub in_lanes: Vec<String>,
    pub out_lanes: Vec<String>,
}

#[derive(Debug, Serialize, serde::Deserialize, PartialEq)]
pub struct Junction {
    pub tl: String,
    pub greens: Vec<Green>,
}

/// The sidecar of an exported `dqn` network.
#[derive(Debug, Serialize, serde::Deserialize, PartialEq)]
pub struct DqnSidecar {
    pub format: String,
    pub algo: String,
    pub scenario: String,
    pub policy_version: u64,
    pub learner_steps: u64,
    /// File name of the weights, next to this file.
    pub weights: String,
    pub decision_interval_s: f64,
    pub min_green_s: f64,
    pub max_green_s: f64,
    /// The starvation bound the run trained with (0: none): a link with a
    /// vehicle waiting that has had no green this long is served next.
    #[serde(default)]
    pub max_red_s: f64,
    /// The columns of one row, in order; counts are divided by `count_scale`.
    pub row_features: Vec<String>,
    pub count_scale: f32,
    pub junctions: Vec<Junction>,
    /// How the tensors score a junction's greens.
    pub network: String,
}

/// Writes the network of `run` and its sidecar; returns the sidecar's path.
pub fn export(run: &Trained, scenario: &Scenario, out: &Path, sidecar: &Path) -> Result<PathBuf> {
    let policy = QPolicy::from_bytes(&run.policy_bytes)
        .map_err(|e| anyhow::anyhow!("the checkpoint's network does not load: {e}"))?;
    let net = &scenario.net;
    let lane_ids = |ls: &[usize]| ls.iter().map(|&l| net.lanes[l].id.clone()).collect();
    let junctions = scenario
        .controlled_tls
        .iter()
        .map(|&tl| {
            let program = ProgramPhases::new(net, tl);
            Junction {
                tl: net.tl_logics[tl].id.clone(),
                greens: program
                    .greens
                    .iter()
                    .enumerate()
                    .map(|(index, g)| Green {
                        index,
                        phase: g.phase,
                        state: net.tl_logics[tl].phases[g.phase].state.clone(),
                        in_lanes: lane_ids(&g.in_lanes),
                        out_lanes: lane_ids(&g.out_lanes),
                    })
                    .collect(),
            }
        })
        .filter(|j| !j.greens.is_empty())
        .collect();
    let timing = run.timing.apply(scenario.config.phase_timing());
    let meta = DqnSidecar {
        format: "greenwave-dqn-network/1".into(),
        algo: run.identity.algo.to_string(),
        scenario: scenario.config.name.clone(),
        policy_version: run.policy_version,
        learner_steps: run.learner_steps,
        weights: out
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default(),
        decision_interval_s: timing.decision_interval,
        min_green_s: timing.min_green,
        max_green_s: timing.max_green,
        max_red_s: timing.max_red,
        row_features: FEATURE_NAMES.iter().map(|s| s.to_string()).collect(),
        count_scale: COUNT_SCALE,
        junctions,
        network: format!(
            "every decision interval, per junction: one row of {GREEN_FEATURES} values per green \
             (lane-area detectors' last step); context = mean of the rows; for each green k: \
             x = concat(row_k, context); for each layer i but the last: x = relu(layers.i.weight \
             @ x + layers.i.bias); Q_k = last layer's output; show the allowed green with the \
             largest Q (the lowest index on a tie); a change plays the program's own inter-phases"
        ),
    };
    if let Some(parent) = out.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent)
            .with_context(|| format!("creating {}", parent.display()))?;
    }
    std::fs::write(out, policy.to_safetensors())
        .with_context(|| format!("writing {}", out.display()))?;
    std::fs::write(sidecar, serde_json::to_vec_pretty(&meta)?)
        .with_context(|| format!("writing {}", sidecar.display()))?;
    Ok(sidecar.to_path_buf())
}
