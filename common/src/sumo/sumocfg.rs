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
            _ => {}
        }
    }
    Ok(cfg)
}
