//! The files a SUMO run of a scenario reads: the scenario's own network,
//! routes and additional files, and the detector files greenwave writes when
//! none of those defines the scenario's induction loops or lane-area
//! detectors.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use common::model::Scenario;
use common::sumo::additional::write_lane_area_detectors_with_period;

use super::process::fmt_num;
use crate::backend::BackendError;

/// SUMO's input options for the scenario's files: `-n`, `-r`, `-a`.
///
/// Files named in `scenario.toml` win; otherwise the folder's `*.net.xml`,
/// `*.rou.xml` and `*.add.xml`. Detectors that none of the additional files
/// define (generated ones) are written into `work` as one more additional
/// file.
pub fn scenario_files(scenario: &Scenario, work: &Path) -> Result<Vec<String>, BackendError> {
    let cfg = &scenario.config;
    let dir = &scenario.dir;
    let in_dir = |names: &[String]| -> Vec<PathBuf> { names.iter().map(|n| dir.join(n)).collect() };
    let nets = if cfg.net_file.is_empty() {
        files_ending(dir, ".net.xml")?
    } else {
        in_dir(std::slice::from_ref(&cfg.net_file))
    };
    let [net] = nets.as_slice() else {
        return Err(BackendError::Invalid(format!(
            "scenario {}: expected one *.net.xml (or net_file in scenario.toml), found {}",
            dir.display(),
            nets.len()
        )));
    };
    let routes = if cfg.route_files.is_empty() {
        files_ending(dir, ".rou.xml")?
    } else {
        in_dir(&cfg.route_files)
    };
    let mut additionals = if cfg.additional_files.is_empty() {
        files_ending(dir, ".add.xml")?
    } else {
        in_dir(&cfg.additional_files)
    };
    for f in std::iter::once(net).chain(&routes).chain(&additionals) {
        if !f.is_file() {
            return Err(BackendError::Invalid(format!(
                "scenario {}: file {} does not exist",
                dir.display(),
                f.display()
            )));
        }
    }
    let defines_loops = additionals.iter().any(|f| {
        std::fs::read_to_string(f)
            .map(|t| t.contains("<inductionLoop"))
            .unwrap_or(false)
    });
    if !defines_loops && !scenario.detectors.is_empty() {
        let path = work.join("greenwave.det.add.xml");
        write_detectors(&path, scenario)?;
        additionals.push(path);
    }
    let defines_areas = additionals.iter().any(|f| {
        std::fs::read_to_string(f)
            .map(|t| t.contains("<laneAreaDetector") || t.contains("<e2Detector"))
            .unwrap_or(false)
    });
    if !defines_areas && !scenario.lane_area_detectors.is_empty() {
        // The generated lane-area detectors (`e2_in_<lane>`, `e2_out_<lane>`),
        // so that SUMO measures exactly `Scenario::lane_area_detectors`.
        let path = work.join("greenwave.e2.add.xml");
        let period = scenario.config.episode_step.max(1.0);
        write_lane_area_detectors_with_period(&scenario.lane_area_detectors, &path, period)
            .map_err(|e| {
                BackendError::Sumo(format!(
                    "cannot write the lane-area detector file {}: {e}",
                    path.display()
                ))
            })?;
        additionals.push(path);
    }
    let join = |v: &[PathBuf]| {
        v.iter()
            .map(|p| p.display().to_string())
            .collect::<Vec<_>>()
            .join(",")
    };
    let mut args = vec!["-n".to_string(), net.display().to_string()];
    if !routes.is_empty() {
        args.extend(["-r".to_string(), join(&routes)]);
    }
    if !additionals.is_empty() {
        args.extend(["-a".to_string(), join(&additionals)]);
    }
    Ok(args)
}

fn files_ending(dir: &Path, suffix: &str) -> Result<Vec<PathBuf>, BackendError> {
    let entries = std::fs::read_dir(dir).map_err(|e| {
        BackendError::Invalid(format!(
            "cannot list scenario folder {}: {e}",
            dir.display()
        ))
    })?;
    let mut v: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            p.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| n.ends_with(suffix))
        })
        .collect();
    v.sort();
    Ok(v)
}

/// Writes the scenario's detectors as SUMO `inductionLoop`s. Their own
/// output goes nowhere: greenwave reads them over TraCI.
fn write_detectors(path: &Path, scenario: &Scenario) -> Result<(), BackendError> {
    let mut s = String::from("<additional>\n");
    for d in &scenario.detectors {
        let _ = writeln!(
            s,
            "    <inductionLoop id=\"{}\" lane=\"{}\" pos=\"{}\" period=\"{}\" file=\"NUL\"/>",
            xml_escape(&d.id),
            xml_escape(&d.lane),
            d.pos,
            scenario.config.episode_step.max(1.0)
        );
    }
    s.push_str("</additional>\n");
    std::fs::write(path, s).map_err(|e| {
        BackendError::Sumo(format!(
            "cannot write the detector file {}: {e}",
            path.display()
        ))
    })
}

/// Writes, into `work`, an additional file that has SUMO write its
/// `laneData` (junction-internal lanes included) to `out` in one interval
/// of `period_s`, and returns its path.
pub fn lane_data_additional(
    work: &Path,
    out: &Path,
    period_s: f64,
) -> Result<PathBuf, BackendError> {
    let add = work.join("lanes.add.xml");
    let text = format!(
        "<additional>\n    <laneData id=\"greenwave\" file=\"{}\" period=\"{}\" withInternal=\"true\"/>\n</additional>\n",
        xml_escape(&out.display().to_string()),
        fmt_num(period_s)
    );
    std::fs::write(&add, text)
        .map_err(|e| BackendError::Sumo(format!("cannot write {}: {e}", add.display())))?;
    Ok(add)
}

/// Adds `add` to the additional files of SUMO options `files` (made by
/// [`scenario_files`]), loaded after the scenario's own.
pub fn add_additional(files: &mut Vec<String>, add: &Path) {
    match files.iter().position(|a| a == "-a") {
        Some(i) if i + 1 < files.len() => {
            files[i + 1] = format!("{},{}", files[i + 1], add.display())
        }
        _ => files.extend(["-a".to_string(), add.display().to_string()]),
    }
}

fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Interval mode reads SUMO's own E1 aggregation, so every scenario loop
/// must aggregate over exactly the episode step (intervals then end at
/// begin + k·episode_step, SUMO's default detector begin being the
/// simulation's). `files` are the SUMO options [`scenario_files`] made.
pub fn check_detector_periods(scenario: &Scenario, files: &[String]) -> Result<(), BackendError> {
    let want = scenario.config.episode_step.max(1.0);
    let additionals = files
        .iter()
        .position(|a| a == "-a")
        .and_then(|i| files.get(i + 1))
        .map(|a| a.split(',').map(PathBuf::from).collect::<Vec<_>>())
        .unwrap_or_default();
    for path in additionals {
        let text = std::fs::read_to_string(&path).map_err(|e| {
            BackendError::Invalid(format!(
                "cannot read additional file {}: {e}",
                path.display()
            ))
        })?;
        if !text.contains("<inductionLoop") && !text.contains("<e1Detector") {
            continue;
        }
        let doc = roxmltree::Document::parse(&text)
            .map_err(|e| BackendError::Invalid(format!("{}: {e}", path.display())))?;
        for e in doc
            .descendants()
            .filter(|n| n.has_tag_name("inductionLoop") || n.has_tag_name("e1Detector"))
        {
            let id = e.attribute("id").unwrap_or("?");
            if !scenario.detectors.iter().any(|d| d.id == id) {
                continue;
            }
            let line = doc.text_pos_at(e.range().start).row;
            let period = e.attribute("period").or_else(|| e.attribute("freq"));
            let ok = period
                .and_then(|p| p.parse::<f64>().ok())
                .is_some_and(|p| (p - want).abs() < 1e-6);
            if !ok {
                return Err(BackendError::Invalid(format!(
                    "{}:{line}: <inductionLoop id=\"{id}\">: period=\"{}\", expected period=\"{}\" (the scenario's episode_step: SumoSim's interval mode reads SUMO's own aggregation over it)",
                    path.display(),
                    period.unwrap_or("(none)"),
                    fmt_num(want)
                )));
            }
            if let Some(begin) = e.attribute("begin") {
                return Err(BackendError::Invalid(format!(
                    "{}:{line}: <inductionLoop id=\"{id}\">: begin=\"{begin}\" moves its intervals off the episode steps; remove it",
                    path.display()
                )));
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn detector_periods_must_be_the_episode_step() {
        let dir = tempfile::tempdir().unwrap();
        let mut scenario = common::scenario::load(
            &Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/network-a"),
        )
        .unwrap();
        scenario.config.episode_step = 120.0;
        scenario.detectors.truncate(1);
        scenario.detectors[0].id = "d1".into();
        let add = dir.path().join("x.add.xml");
        let files = vec!["-a".to_string(), add.display().to_string()];
        std::fs::write(
            &add,
            r#"<additional><inductionLoop id="d1" lane="e_0" pos="10" period="120" file="NUL"/></additional>"#,
        )
        .unwrap();
        check_detector_periods(&scenario, &files).unwrap();
        std::fs::write(
            &add,
            "<additional>\n<inductionLoop id=\"d1\" lane=\"e_0\" pos=\"10\" period=\"60\" file=\"NUL\"/></additional>",
        )
        .unwrap();
        let e = check_detector_periods(&scenario, &files)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("x.add.xml:2") && e.contains("period=\"60\"") && e.contains("120"),
            "{e}"
        );
    }
}
