//! What the built-in engine does not model, found in a loaded scenario
//! before it is compared with SUMO. The engine reads such networks without
//! complaint and would simulate something else than SUMO does (an all-way
//! stop as a free-flowing junction, a delay-based program as a fixed one), so
//! `greenwave compare` names them instead of reporting a silent mismatch.

use std::collections::BTreeMap;

use common::model::{EdgeFunction, Scenario};

/// One kind of network feature the engine does not model, with where it
/// occurs.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Unsupported {
    /// Short and the same for every network that has it, so that a corpus
    /// report can count cases per kind.
    pub kind: String,
    /// How many elements have it and the first few ids.
    pub detail: String,
}

impl std::fmt::Display for Unsupported {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} ({})", self.kind, self.detail)
    }
}

/// Junction types whose right of way the engine does not implement.
const JUNCTION_TYPES: [(&str, &str); 4] = [
    (
        "allway_stop",
        "every vehicle stops, first come first served",
    ),
    ("zipper", "merging lanes alternate"),
    ("rail_signal", "rail signals"),
    ("rail_crossing", "rail crossings"),
];

/// Link states the engine drives by (SUMO's letters): red, red-yellow,
/// yellow, major and minor green, stop, off without signal, and the
/// uncontrolled major, minor and equal-rank links.
const LINK_STATES: &str = "rRuyYGgsOMm=";

/// Every feature of `scenario` the engine does not model, one entry per
/// kind; empty when the engine models the whole network.
pub fn check(scenario: &Scenario) -> Vec<Unsupported> {
    let net = &scenario.net;
    let mut found: BTreeMap<String, Vec<String>> = BTreeMap::new();
    let mut note = |kind: String, id: &str| {
        let ids = found.entry(kind).or_default();
        if !ids.iter().any(|i| i == id) {
            ids.push(id.to_string());
        }
    };

    for j in &net.junctions {
        if let Some((kind, what)) = JUNCTION_TYPES.iter().find(|(k, _)| *k == j.kind) {
            note(format!("junction type {kind} ({what})"), &j.id);
        }
    }
    for tl in &net.tl_logics {
        if !matches!(tl.kind.as_str(), "static" | "actuated") {
            note(
                format!(
                    "traffic-light type {} (the engine runs static and actuated programs)",
                    tl.kind
                ),
                &tl.id,
            );
        }
        for p in &tl.phases {
            for c in p.state.chars().filter(|c| !LINK_STATES.contains(*c)) {
                note(format!("signal state '{c}'"), &tl.id);
            }
        }
    }
    for c in &net.connections {
        let from = &net.edges[c.from_edge];
        if c.tl.is_none() && from.function == EdgeFunction::Normal && !LINK_STATES.contains(c.state)
        {
            note(
                format!("link state '{}'", c.state),
                from.to.as_deref().unwrap_or(&from.id),
            );
        }
    }
    // Without internal lanes the engine finds no foes for a link and every
    // minor link drives as if it had the right of way.
    let has_internal = net
        .edges
        .iter()
        .any(|e| e.function == EdgeFunction::Internal);
    if !has_internal {
        for j in &net.junctions {
            if j.requests.iter().any(|r| r.response.iter().any(|&b| b)) {
                note(
                    "network without internal lanes (built with --no-internal-links): right of way is not modelled"
                        .into(),
                    &j.id,
                );
            }
        }
    }

    found
        .into_iter()
        .map(|(kind, mut ids)| {
            let n = ids.len();
            ids.truncate(3);
            let quoted: Vec<String> = ids.iter().map(|i| format!("'{i}'")).collect();
            Unsupported {
                kind,
                detail: format!(
                    "at {n} place{}: {}{}",
                    if n == 1 { "" } else { "s" },
                    quoted.join(", "),
                    if n > 3 { ", ..." } else { "" }
                ),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use common::model::{Junction, Phase, TlLogic};

    fn junction(id: &str, kind: &str) -> Junction {
        Junction {
            id: id.into(),
            kind: kind.into(),
            x: 0.0,
            y: 0.0,
            inc_lanes: Vec::new(),
            int_lanes: Vec::new(),
            requests: Vec::new(),
        }
    }

    fn scenario() -> Scenario {
        Scenario {
            config: Default::default(),
            dir: "x".into(),
            net: Default::default(),
            demand: Default::default(),
            detectors: Vec::new(),
            lane_area_detectors: Vec::new(),
            controlled_tls: Vec::new(),
            unmodelled: Vec::new(),
        }
    }

    #[test]
    fn names_what_the_engine_does_not_model_by_kind() {
        let mut s = scenario();
        assert!(check(&s).is_empty());
        s.net.junctions = vec![
            junction("a", "traffic_light"),
            junction("b", "allway_stop"),
            junction("c", "allway_stop"),
            junction("d", "priority"),
        ];
        s.net.tl_logics = vec![TlLogic {
            id: "a".into(),
            program_id: "0".into(),
            kind: "delay_based".into(),
            offset: 0.0,
            unmodelled: None,
            phases: vec![
                Phase {
                    duration: 30.0,
                    state: "GgrrGgrr".into(),
                    min_dur: None,
                    max_dur: None,
                },
                Phase {
                    duration: 3.0,
                    state: "ooooyyyy".into(),
                    min_dur: None,
                    max_dur: None,
                },
            ],
            params: Vec::new(),
        }];
        let found = check(&s);
        let kinds: Vec<&str> = found.iter().map(|u| u.kind.as_str()).collect();
        assert_eq!(
            kinds,
            [
                "junction type allway_stop (every vehicle stops, first come first served)",
                "signal state 'o'",
                "traffic-light type delay_based (the engine runs static and actuated programs)",
            ]
        );
        assert_eq!(found[0].detail, "at 2 places: 'b', 'c'");
        assert_eq!(found[1].detail, "at 1 place: 'a'");
    }
}
