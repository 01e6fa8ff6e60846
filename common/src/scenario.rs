//! A scenario folder → [`Scenario`].
//!
//! A folder is a scenario when it has a `scenario.toml`, a `*.sumocfg`, or
//! exactly one `*.net.xml` plus route files. Each setting comes from the
//! first of: `scenario.toml`, the `.sumocfg`, greenwave's defaults
//! ([`ScenarioConfig::default`]). Files not named anywhere are found by
//! their SUMO extensions. A folder without induction loops gets generated
//! ones ([`generate_detectors`]), and one without lane-area detectors gets
//! generated ones too ([`generate_lane_area_detectors`]).

use std::collections::HashSet;
use std::path::{Path, PathBuf};

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::error::ScenarioError;
use crate::lane_area::{generate_lane_area_detectors, GENERATED_E2_REACH};
use crate::model::{
    Demand, DemandKind, Departure, Detector, FlowRate, LaneAreaDetector, Net, Scenario,
    ScenarioConfig,
};
use crate::sumo::additional::read_additional;
use crate::sumo::net::{read_net, read_programs};
use crate::sumo::routes::read_demand;
use crate::sumo::sumocfg::{read_sumocfg, SumoConfig};

/// The name of greenwave's own settings file inside a scenario folder.
pub const SCENARIO_TOML: &str = "scenario.toml";

/// Where generated loops sit relative to the stop line (incoming lanes) or
/// the lane start (outgoing lanes), in m; lanes shorter than twice this get
/// their loop in the middle.
pub const GENERATED_DETECTOR_OFFSET: f64 = 10.0;

/// Reads the scenario in `dir`.
pub fn load(dir: &Path) -> Result<Scenario, ScenarioError> {
    if !dir.is_dir() {
        return Err(ScenarioError::file(
            dir,
            "is not a scenario folder (not a directory)",
        ));
    }
    let entries = list_files(dir)?;
    let toml_path = dir.join(SCENARIO_TOML);
    let toml = if toml_path.is_file() {
        Some(TomlSource::read(&toml_path)?)
    } else {
        None
    };
    let sumocfgs: Vec<&String> = entries.iter().filter(|n| n.ends_with(".sumocfg")).collect();
    // Several: the one named after the folder, as published collections
    // name their main run (`simple/simple.sumocfg` beside `simple-traci.sumocfg`).
    let own_name = dir
        .file_name()
        .map(|n| format!("{}.sumocfg", n.to_string_lossy()));
    let sumocfg = match sumocfgs.as_slice() {
        [] => None,
        [one] => Some(read_sumocfg(&dir.join(one))?),
        many if own_name.as_ref().is_some_and(|o| many.contains(&o)) => {
            Some(read_sumocfg(&dir.join(own_name.as_ref().expect("checked")))?)
        }
        many => {
            return Err(ScenarioError::file(
                dir,
                format!(
                    "has {} .sumocfg files ({}); keep one, or name the main one after the folder, so that it is clear which run the scenario is",
                    many.len(),
                    many.iter().map(|s| s.as_str()).collect::<Vec<_>>().join(", ")
                ),
            ))
        }
    };

    let mut config = ScenarioConfig::default();
    let has = |key: &str| toml.as_ref().is_some_and(|t| t.keys.contains(key));
    let from_toml = toml.as_ref().map(|t| t.config.clone()).unwrap_or_default();
    config.name = if has("name") && !from_toml.name.is_empty() {
        from_toml.name.clone()
    } else {
        dir.file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| "scenario".into())
    };
    // Where each time setting came from, for error messages.
    let origin = |key: &str, toml_v: f64, cfg_v: Option<f64>, slot: &mut f64| -> Origin {
        if has(key) {
            *slot = toml_v;
            Origin::Toml
        } else if let Some(v) = cfg_v {
            *slot = v;
            Origin::SumoCfg
        } else {
            Origin::Default
        }
    };
    let cfg_ref = sumocfg.as_ref();
    let begin_from = origin(
        "begin",
        from_toml.begin,
        cfg_ref.and_then(|c| c.begin),
        &mut config.begin,
    );
    let end_from = origin(
        "end",
        from_toml.end,
        cfg_ref.and_then(|c| c.end),
        &mut config.end,
    );
    let step_from = origin(
        "step_length",
        from_toml.step_length,
        cfg_ref.and_then(|c| c.step_length),
        &mut config.step_length,
    );
    if has("episode_step") {
        config.episode_step = from_toml.episode_step;
    }
    config.controlled = from_toml.controlled.clone();
    config.time_to_teleport = if has("time_to_teleport") {
        from_toml.time_to_teleport
    } else {
        cfg_ref.and_then(|c| c.time_to_teleport)
    };
    config.sumo_options = cfg_ref.map(|c| c.options.clone()).unwrap_or_default();
    config.decision_interval = from_toml.decision_interval;
    config.min_green = from_toml.min_green;
    config.max_green = from_toml.max_green;
    config.max_red = from_toml.max_red;

    let source_error = |key: &str, cfg_key: &str, from: Origin, msg: String| match from {
        Origin::Toml => toml.as_ref().expect("toml origin").error(key, msg),
        Origin::SumoCfg => ScenarioError::new(
            &cfg_ref.expect("sumocfg origin").path,
            None,
            format!("<{cfg_key}>"),
            msg,
        ),
        Origin::Default => ScenarioError::new(&toml_path, None, format!("`{key}`"), msg),
    };
    if !(config.begin.is_finite() && config.end.is_finite() && config.end > config.begin) {
        return Err(source_error(
            "end",
            "end",
            end_from.max(begin_from),
            format!(
                "end ({} s) must be after begin ({} s)",
                config.end, config.begin
            ),
        ));
    }
    if !(config.step_length.is_finite() && config.step_length > 0.0) {
        return Err(source_error(
            "step_length",
            "step-length",
            step_from,
            format!("step length {} s must be positive", config.step_length),
        ));
    }
    let steps = config.episode_step / config.step_length;
    if !(config.episode_step.is_finite() && config.episode_step > 0.0)
        || (steps - steps.round()).abs() > 1e-6
    {
        return Err(source_error(
            "episode_step",
            "step-length",
            if has("episode_step") {
                Origin::Toml
            } else {
                step_from
            },
            format!(
                "episode step {} s must be a positive whole number of simulation steps of {} s",
                config.episode_step, config.step_length
            ),
        ));
    }

    // The `phases` timing is checked where the file sets some of it (the
    // defaults only matter to the `phases` mode, which checks them itself).
    let timing_keys = ["decision_interval", "min_green", "max_green", "max_red"];
    if let (Some(t), Some(first_given)) = (toml.as_ref(), timing_keys.iter().find(|k| has(k))) {
        if let Err(e) = config.phase_timing().validate(config.step_length) {
            // A default setting is off because of one the file gives: name that one.
            let key = if has(e.setting) {
                e.setting
            } else {
                first_given
            };
            return Err(t.error(key, e.to_string()));
        }
    }

    // Files: scenario.toml, then the .sumocfg, then the folder's SUMO files.
    let by_ext = |exts: &[&str], not: &[&str]| -> Vec<String> {
        entries
            .iter()
            .filter(|n| exts.iter().any(|e| n.ends_with(e)) && !not.iter().any(|e| n.ends_with(e)))
            .cloned()
            .collect()
    };
    config.net_file =
        if !from_toml.net_file.is_empty() {
            from_toml.net_file.clone()
        } else if let Some(n) = cfg_ref.and_then(|c| c.net_file.clone()) {
            relative_to(dir, cfg_ref.expect("sumocfg"), &n)
        } else {
            match by_ext(&[".net.xml", ".net.xml.gz"], &[]).as_slice() {
                [one] => one.clone(),
                [] => return Err(ScenarioError::file(
                    dir,
                    "has no *.net.xml network file (and no scenario.toml or .sumocfg naming one)",
                )),
                many => {
                    return Err(ScenarioError::file(
                        dir,
                        format!(
                            "has {} network files ({}); name one as `net_file` in scenario.toml",
                            many.len(),
                            many.join(", ")
                        ),
                    ))
                }
            }
        };
    config.route_files = if !from_toml.route_files.is_empty() {
        from_toml.route_files.clone()
    } else if let Some(c) = cfg_ref.filter(|c| !c.route_files.is_empty()) {
        c.route_files
            .iter()
            .map(|r| relative_to(dir, c, r))
            .collect()
    } else {
        by_ext(
            &[".rou.xml", ".trips.xml", ".rou.xml.gz", ".trips.xml.gz"],
            &[".rou.alt.xml", ".rou.alt.xml.gz"],
        )
    };
    config.additional_files = if !from_toml.additional_files.is_empty() {
        from_toml.additional_files.clone()
    } else if let Some(c) = cfg_ref.filter(|c| !c.additional_files.is_empty()) {
        c.additional_files
            .iter()
            .map(|r| relative_to(dir, c, r))
            .collect()
    } else {
        by_ext(&[".add.xml", ".det.xml", ".add.xml.gz"], &[])
    };

    let mut net = read_net(&dir.join(&config.net_file))?;
    let add_paths: Vec<PathBuf> = config
        .additional_files
        .iter()
        .map(|r| dir.join(r))
        .collect();
    // Programs in additional files replace the network's, in load order.
    for path in &add_paths {
        read_programs(path, &mut net)?;
    }
    let mut demand = Demand::default();
    let route_paths: Vec<PathBuf> = config.route_files.iter().map(|r| dir.join(r)).collect();
    read_demand(&add_paths, &route_paths, &net, &mut demand)?;
    if config.route_files.is_empty() && demand.items.is_empty() && demand.unmodelled.is_empty() {
        return Err(ScenarioError::file(
            dir,
            "has no route files (*.rou.xml, *.trips.xml), none are named in scenario.toml or the .sumocfg, and its additional files hold no vehicles",
        ));
    }
    let mut unmodelled = std::mem::take(&mut net.unmodelled);
    unmodelled.extend(net.tl_logics.iter().filter_map(|t| t.unmodelled.clone()));
    unmodelled.append(&mut demand.unmodelled);

    let controlled_tls = resolve_controlled(&net, &config, toml.as_ref(), &toml_path)?;

    let mut detectors: Vec<Detector> = Vec::new();
    let mut lane_area_detectors: Vec<LaneAreaDetector> = Vec::new();
    let duplicate = |path: &Path, tag: &str, id: &str| {
        ScenarioError::new(
            path,
            None,
            format!("<{tag} id=\"{id}\">"),
            "duplicate detector id: another additional file of the scenario already defines it",
        )
    };
    for add in &config.additional_files {
        let path = dir.join(add);
        let mut found = read_additional(&path, &net)?;
        unmodelled.append(&mut found.unmodelled);
        for d in found.loops {
            if detectors.iter().any(|o| o.id == d.id) {
                return Err(duplicate(&path, "inductionLoop", &d.id));
            }
            detectors.push(d);
        }
        for d in found.areas {
            if lane_area_detectors.iter().any(|o| o.id == d.id) {
                return Err(duplicate(&path, "laneAreaDetector", &d.id));
            }
            lane_area_detectors.push(d);
        }
    }
    // Each kind is generated on its own: a folder with loops but no
    // lane-area detectors (such as a RESCO city with greenwave's loops
    // written next to it) still gets lane-area detectors, and vice versa.
    if detectors.is_empty() {
        detectors = generate_detectors(&net, &controlled_tls);
    }
    if lane_area_detectors.is_empty() {
        lane_area_detectors =
            generate_lane_area_detectors(&net, &controlled_tls, GENERATED_E2_REACH);
    }

    Ok(Scenario {
        config,
        dir: dir.to_path_buf(),
        net,
        demand,
        detectors,
        lane_area_detectors,
        controlled_tls,
        unmodelled,
    })
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Origin {
    Default,
    SumoCfg,
    Toml,
}

/// A path from a `.sumocfg`, made relative to the scenario folder.
fn relative_to(dir: &Path, cfg: &SumoConfig, file: &str) -> String {
    let resolved = cfg.resolve(file);
    resolved
        .strip_prefix(dir)
        .unwrap_or(&resolved)
        .to_string_lossy()
        .into_owned()
}

fn list_files(dir: &Path) -> Result<Vec<String>, ScenarioError> {
    let rd = std::fs::read_dir(dir)
        .map_err(|e| ScenarioError::file(dir, format!("cannot list the scenario folder: {e}")))?;
    let mut names = Vec::new();
    for entry in rd {
        let entry = entry.map_err(|e| {
            ScenarioError::file(dir, format!("cannot list the scenario folder: {e}"))
        })?;
        if entry.path().is_file() {
            names.push(entry.file_name().to_string_lossy().into_owned());
        }
    }
    names.sort();
    Ok(names)
}

/// `scenario.toml`, read, with which keys it sets (so that a key set to its
/// default value still takes precedence over the `.sumocfg`).
struct TomlSource {
    path: PathBuf,
    text: String,
    keys: HashSet<String>,
    config: ScenarioConfig,
}

impl TomlSource {
    fn read(path: &Path) -> Result<Self, ScenarioError> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| ScenarioError::file(path, format!("cannot read the file: {e}")))?;
        let table: toml::Table = toml::from_str(&text).map_err(|e| toml_error(path, &text, &e))?;
        let config: ScenarioConfig =
            toml::from_str(&text).map_err(|e| toml_error(path, &text, &e))?;
        Ok(TomlSource {
            path: path.to_path_buf(),
            keys: table.keys().cloned().collect(),
            text,
            config,
        })
    }

    fn error(&self, key: &str, message: String) -> ScenarioError {
        let line = self
            .text
            .lines()
            .position(|l| {
                l.trim_start()
                    .strip_prefix(key)
                    .is_some_and(|rest| rest.trim_start().starts_with('='))
            })
            .map(|i| i as u32 + 1);
        ScenarioError::new(&self.path, line, format!("`{key}`"), message)
    }
}

fn toml_error(path: &Path, text: &str, e: &toml::de::Error) -> ScenarioError {
    let line = e
        .span()
        .map(|s| text[..s.start.min(text.len())].matches('\n').count() as u32 + 1);
    let message = e.message().to_string();
    // serde names an unknown field between backticks ("unknown field `x`,
    // expected ..."); for a bad value, the key starts the offending line.
    let element = message
        .split('`')
        .nth(1)
        .map(str::to_string)
        .or_else(|| {
            let line = text.lines().nth(line? as usize - 1)?;
            let (key, _) = line.split_once('=')?;
            Some(key.trim().to_string())
        })
        .map(|field| format!("`{field}`"))
        .unwrap_or_default();
    ScenarioError::new(path, line, element, message)
}

fn resolve_controlled(
    net: &Net,
    config: &ScenarioConfig,
    toml: Option<&TomlSource>,
    toml_path: &Path,
) -> Result<Vec<usize>, ScenarioError> {
    if config.controlled.is_empty() {
        return Ok(net
            .tl_logics
            .iter()
            .enumerate()
            .filter(|(_, t)| t.phases.iter().any(|p| p.is_controlled()))
            .map(|(i, _)| i)
            .collect());
    }
    let error = |msg: String| match toml {
        Some(t) => t.error("controlled", msg),
        None => ScenarioError::new(toml_path, None, "`controlled`", msg),
    };
    let mut out = Vec::new();
    for id in &config.controlled {
        let Some(i) = net.tl_logic(id) else {
            let known: Vec<&str> = net
                .tl_logics
                .iter()
                .map(|t| t.id.as_str())
                .take(20)
                .collect();
            return Err(error(format!(
                "traffic light \"{id}\" has no <tlLogic> in the network; known ids: {}",
                known.join(", ")
            )));
        };
        if out.contains(&i) {
            return Err(error(format!("traffic light \"{id}\" is listed twice")));
        }
        if !net.tl_logics[i].phases.iter().any(|p| p.is_controlled()) {
            return Err(error(format!(
                "traffic light \"{id}\" has no phase greenwave can adjust (longer than 2 s and showing green)"
            )));
        }
        out.push(i);
    }
    Ok(out)
}

/// Induction loops for a network that has none: one on every incoming
/// passenger lane of each controlled traffic light, shortly before the stop
/// line, and one on every outgoing passenger lane, shortly after its start.
/// Ids are `gw_in_<lane>` / `gw_out_<lane>`; a lane shared by two junctions
/// gets one loop of each kind. A short lane that is both incoming and
/// outgoing keeps only its incoming loop, as both would sit mid-lane.
pub fn generate_detectors(net: &Net, controlled_tls: &[usize]) -> Vec<Detector> {
    let mut seen_in = HashSet::new();
    let mut seen_out = HashSet::new();
    let mut out = Vec::new();
    for &tl in controlled_tls {
        let links: Vec<_> = net
            .connections
            .iter()
            .filter(|c| c.tl == Some(tl))
            .collect();
        for c in &links {
            if let Some(l) = net.passenger_road_lane(c.from_edge, c.from_lane) {
                if seen_in.insert(l) {
                    let len = net.lanes[l].length;
                    let pos = if len >= 2.0 * GENERATED_DETECTOR_OFFSET {
                        len - GENERATED_DETECTOR_OFFSET
                    } else {
                        len / 2.0
                    };
                    out.push(detector(net, "gw_in_", l, pos));
                }
            }
        }
        for c in &links {
            if let Some(l) = net.passenger_road_lane(c.to_edge, c.to_lane) {
                let len = net.lanes[l].length;
                let short = len < 2.0 * GENERATED_DETECTOR_OFFSET;
                if (short && seen_in.contains(&l)) || !seen_out.insert(l) {
                    continue;
                }
                let pos = if short {
                    len / 2.0
                } else {
                    GENERATED_DETECTOR_OFFSET
                };
                out.push(detector(net, "gw_out_", l, pos));
            }
        }
    }
    out
}

fn detector(net: &Net, prefix: &str, lane: usize, pos: f64) -> Detector {
    let id = &net.lanes[lane].id;
    Detector {
        id: format!("{prefix}{id}"),
        lane: id.clone(),
        lane_index: lane,
        pos,
    }
}

/// Every vehicle and flow of the scenario as departures in
/// [begin, end), sorted by (departure time, order in the route files).
///
/// Flows are spaced as SUMO spaces them: `vehsPerHour`/`period` vehicles at
/// `begin + k·period`, `number` vehicles at `begin + k·(end − begin)/number`;
/// `probability` flows draw once per simulation step (with the probability
/// times the step length, as SUMO draws them) from a generator seeded by
/// `seed` and the flow's position, so one flow's draws do not depend on others;
/// `period="exp(rate)"` flows draw exponential headways from such a generator.
/// Flow vehicles are named `flowid.k`, as SUMO names them.
pub fn expand_departures(scenario: &Scenario, seed: u64) -> Vec<Departure> {
    let (begin, end) = (scenario.config.begin, scenario.config.end);
    let mut out = Vec::new();
    let mut push = |id: String, depart: f64, item: usize| {
        if depart >= begin && depart < end {
            out.push(Departure { id, depart, item });
        }
    };
    for (i, item) in scenario.demand.items.iter().enumerate() {
        match item.kind {
            DemandKind::Vehicle { depart } => push(item.id.clone(), depart, i),
            DemandKind::Flow {
                begin: fb,
                end: fe,
                rate,
            } => {
                let evenly = |period: f64, count: u64, push: &mut dyn FnMut(String, f64, usize)| {
                    for k in 0..count {
                        push(format!("{}.{k}", item.id), fb + k as f64 * period, i);
                    }
                };
                match rate {
                    FlowRate::VehsPerHour(_) | FlowRate::Period(_) => {
                        let period = match rate {
                            FlowRate::VehsPerHour(v) => 3600.0 / v,
                            FlowRate::Period(p) => p,
                            _ => unreachable!(),
                        };
                        // SUMO inserts ceil((end − begin) / period) vehicles.
                        let count = ((fe - fb) / period - 1e-9).ceil().max(0.0) as u64;
                        evenly(period, count, &mut push);
                    }
                    FlowRate::Number(n) => {
                        if n > 0 {
                            evenly((fe - fb) / n as f64, n, &mut push);
                        }
                    }
                    FlowRate::Exponential(rate) => {
                        let mut rng = ChaCha8Rng::seed_from_u64(seed);
                        rng.set_stream(i as u64);
                        let mut k = 0u64;
                        let mut t = fb;
                        loop {
                            // Inverse transform: −ln(1 − U)/rate, U in [0, 1).
                            t += -(1.0 - rng.gen::<f64>()).ln() / rate;
                            if t >= fe {
                                break;
                            }
                            push(format!("{}.{k}", item.id), t, i);
                            k += 1;
                        }
                    }
                    FlowRate::Probability(p) => {
                        // As SUMO: one draw per simulation step, with
                        // probability p times the step length.
                        let dt = scenario.config.step_length;
                        let mut rng = ChaCha8Rng::seed_from_u64(seed);
                        rng.set_stream(i as u64);
                        let mut k = 0u64;
                        let first = ((fb - begin) / dt - 1e-9).ceil().max(0.0) as u64;
                        let mut step = first;
                        loop {
                            let t = begin + step as f64 * dt;
                            if t >= fe {
                                break;
                            }
                            if rng.gen::<f64>() < p * dt {
                                push(format!("{}.{k}", item.id), t, i);
                                k += 1;
                            }
                            step += 1;
                        }
                    }
                }
            }
        }
    }
    // Stable: equal times keep file order, and flow vehicles their index.
    out.sort_by(|a, b| a.depart.total_cmp(&b.depart));
    out
}

impl Scenario {
    /// Every file the scenario consists of, relative to [`Scenario::dir`]:
    /// `scenario.toml` and the `.sumocfg` when present, the network, route
    /// and additional files. Shipping these reproduces the scenario (loops and
    /// lane-area detectors generated for a folder without any are generated
    /// again on load).
    pub fn files(&self) -> Vec<PathBuf> {
        let mut files = Vec::new();
        if self.dir.join(SCENARIO_TOML).is_file() {
            files.push(PathBuf::from(SCENARIO_TOML));
        }
        if let Ok(names) = list_files(&self.dir) {
            files.extend(
                names
                    .into_iter()
                    .filter(|n| n.ends_with(".sumocfg"))
                    .map(PathBuf::from),
            );
        }
        files.push(PathBuf::from(&self.config.net_file));
        files.extend(self.config.route_files.iter().map(PathBuf::from));
        files.extend(self.config.additional_files.iter().map(PathBuf::from));
        let mut seen = HashSet::new();
        files.retain(|f| seen.insert(f.clone()));
        files
    }
}
