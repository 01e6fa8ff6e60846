//! `*.sumocfg`: the files and times of a SUMO run.

use std::path::{Path, PathBuf};

use roxmltree::Node;

use super::{parse_time, parse_xml, read_text, split_list, XmlFile};
use crate::error::ScenarioError;

/// What greenwave takes from a SUMO configuration file. Paths are as written
/// in the file; SUMO resolves them against the configuration file's folder
/// ([`SumoConfig::resolve`]).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SumoConfig {
    /// The configuration file itself (relative paths resolve against its folder).
    pub path: PathBuf,
    /// `net-file`.
    pub net_file: Option<String>,
    /// `route-files`, in order (SUMO's lists are comma or space separated).
    pub route_files: Vec<String>,
    /// `additional-files`, in order.
    pub additional_files: Vec<String>,
    /// `begin` in s.
    pub begin: Option<f64>,
    /// `end` in s.
    pub end: Option<f64>,
    /// `step-length` in s.
    pub step_length: Option<f64>,
    /// `time-to-teleport` in s (negative: never teleport).
    pub time_to_teleport: Option<f64>,
    /// Every other option that changes how SUMO simulates, as (name,
    /// value), in file order; see [`passes_on`].
    pub options: Vec<(String, String)>,
}

/// Whether a `.sumocfg` option goes on to greenwave's SUMO runs: not the
/// ones greenwave sets itself (files, times, seed, outputs, TraCI, logging),
/// and not those of the GUI, which the command-line `sumo` refuses.
fn passes_on(name: &str, section: &str) -> bool {
    const OWN: &[&str] = &[
        "configuration-file",
        "net-file",
        "route-files",
        "additional-files",
        "begin",
        "end",
        "step-length",
        "time-to-teleport",
        "seed",
        "random",
        "remote-port",
        "num-clients",
        "summary",
        "netstate-dump",
        "log",
        "message-log",
        "error-log",
        "verbose",
        "print-options",
        "no-step-log",
        "step-log.period",
        "duration-log.disable",
        "duration-log.statistics",
        "save-configuration",
        "save-template",
        "save-schema",
        "output-prefix",
        "precision",
        "human-readable-time",
        // greenwave's runs are about the lights: a folder that switches
        // them all off (a taxi demo, say) runs with its programs.
        "tls.all-off",
        // sumo-gui only
        "gui-settings-file",
        "osg-view",
        "start",
        "quit-on-end",
        "game",
        "game.mode",
        "delay",
        "breakpoints",
        "window-size",
        "window-pos",
        "demo",
        "tracker-interval",
        "registry-viewport",
        "alternative-net-file",
        "edgedata-files",
        "gui-testing",
        "gui-testing-debug",
        "gui-testing.setting-output",
        "input-gui-settings-file",
    ];
    !matches!(section, "gui_only" | "output")
        && !OWN.contains(&name)
        && !name.ends_with("-output")
        && !name.contains("-output.")
        && !name.ends_with(".output")
}

impl SumoConfig {
    /// A path of the file, resolved the way SUMO resolves it.
    pub fn resolve(&self, file: &str) -> PathBuf {
        self.path
            .parent()
            .unwrap_or_else(|| Path::new(""))
            .join(file)
    }
}

/// Reads a SUMO configuration file.
pub fn read_sumocfg(path: &Path) -> Result<SumoConfig, ScenarioError> {
    let text = read_text(path)?;
    let doc = parse_xml(path, &text)?;
    let f = XmlFile { path, doc: &doc };
    let root = doc.root_element();
    if !matches!(
        root.tag_name().name(),
        "configuration" | "sumoConfiguration"
    ) {
        return Err(f.error(
            root,
            "expected a SUMO configuration file with root element <configuration>",
        ));
    }
    let mut cfg = SumoConfig {
        path: path.to_path_buf(),
        ..SumoConfig::default()
    };
    // Options sit inside topic sections (<input>, <time>, ...), but SUMO also
    // accepts them directly under the root.
    for node in root.descendants().filter(Node::is_element) {
        let value = || f.req(node, "value");
        let time = |name: &str| -> Result<f64, ScenarioError> {
            let raw = value()?;
            parse_time(raw).ok_or_else(|| {
                f.error(node, format!("<{name} value=\"{raw}\"> is not a time in s"))
            })
        };
        match node.tag_name().name() {
            "net-file" => cfg.net_file = Some(value()?.to_string()),
            "route-files" => cfg.route_files = split_list(value()?).map(str::to_string).collect(),
            "additional-files" => {
                cfg.additional_files = split_list(value()?).map(str::to_string).collect()
            }
            "begin" => cfg.begin = Some(time("begin")?),
            "end" => cfg.end = Some(time("end")?),
            "step-length" => {
                let v = time("step-length")?;
                if v <= 0.0 {
                    return Err(f.error(node, format!("step-length {v} must be positive")));
                }
                cfg.step_length = Some(v);
            }
            "time-to-teleport" => cfg.time_to_teleport = Some(time("time-to-teleport")?),
            name if node.has_attribute("value") => {
                let section = node
                    .parent_element()
                    .filter(|p| *p != root)
                    .map(|p| p.tag_name().name())
                    .unwrap_or("");
                if passes_on(name, section) {
                    let raw = value()?;
                    // Input files are named relative to the configuration.
                    let v = if name.ends_with("-files") || name.ends_with("-file") {
                        split_list(raw)
                            .map(|p| cfg.resolve(p).display().to_string())
                            .collect::<Vec<_>>()
                            .join(",")
                    } else {
                        raw.to_string()
                    };
                    cfg.options.push((name.to_string(), v));
                }
            }
            _ => {}
        }
    }
    Ok(cfg)
}
