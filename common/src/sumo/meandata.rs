//! SUMO's `edgeData` and `laneData` output (its "meandata"): per edge and
//! per lane, the vehicles that entered, departed on it and left it, the
//! vehicle-seconds spent on it, the seconds they stood (speed below
//! 0.1 m/s) and their time loss, summed over the file's intervals. The
//! built-in engine's per-edge figures (`MicroSim` with an edge-data
//! accumulator) come in the same struct, so the two can be set side by side.

use std::collections::BTreeMap;
use std::path::Path;

use super::{parse_xml, read_text, XmlFile};
use crate::error::ScenarioError;

/// Traffic on one edge or lane over a run.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Traffic {
    /// Vehicles that moved onto it from upstream (SUMO's `entered`: neither
    /// departures nor teleports in).
    pub entered: f64,
    /// Vehicles inserted on it.
    pub departed: f64,
    /// Vehicle-seconds spent on it (`sampledSeconds`).
    pub sampled_s: f64,
    /// Vehicle-seconds standing on it, speed below 0.1 m/s (`waitingTime`).
    pub waiting_s: f64,
    /// Seconds lost against driving at the vehicle's own maximum speed (`timeLoss`).
    pub time_loss_s: f64,
}

impl Traffic {
    /// Adds `other` to `self`.
    pub fn add(&mut self, other: &Traffic) {
        self.entered += other.entered;
        self.departed += other.departed;
        self.sampled_s += other.sampled_s;
        self.waiting_s += other.waiting_s;
        self.time_loss_s += other.time_loss_s;
    }

    /// Every figure multiplied by `f` (for means over runs).
    pub fn scaled(&self, f: f64) -> Traffic {
        Traffic {
            entered: self.entered * f,
            departed: self.departed * f,
            sampled_s: self.sampled_s * f,
            waiting_s: self.waiting_s * f,
            time_loss_s: self.time_loss_s * f,
        }
    }

    /// Mean standing seconds per vehicle that came onto it (entered or departed).
    pub fn waiting_per_vehicle_s(&self) -> f64 {
        let n = self.entered + self.departed;
        if n > 0.0 {
            self.waiting_s / n
        } else {
            0.0
        }
    }
}

/// Per edge and per lane traffic of one run (ids as in the network file),
/// over `period_s` seconds.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct MeanData {
    pub period_s: f64,
    pub edges: BTreeMap<String, Traffic>,
    pub lanes: BTreeMap<String, Traffic>,
}

impl MeanData {
    /// The mean of several runs' figures (period and ids joined; an id
    /// missing from a run counts as 0 there).
    pub fn mean(runs: &[MeanData]) -> MeanData {
        let mut out = MeanData::default();
        if runs.is_empty() {
            return out;
        }
        let f = 1.0 / runs.len() as f64;
        for r in runs {
            out.period_s += r.period_s * f;
            for (id, t) in &r.edges {
                out.edges.entry(id.clone()).or_default().add(&t.scaled(f));
            }
            for (id, t) in &r.lanes {
                out.lanes.entry(id.clone()).or_default().add(&t.scaled(f));
            }
        }
        out
    }
}

/// Reads one of SUMO's meandata files: `<meandata>` with `<interval>`s of
/// `<edge>` elements (edgeData), each possibly holding `<lane>` elements
/// (laneData). Figures of the same id are summed over intervals; the
/// period is the summed length of the intervals. An edge element's own
/// figures go to `edges`; with lanes inside, the edge gets their sum.
pub fn read_meandata(path: &Path) -> Result<MeanData, ScenarioError> {
    let text = read_text(path)?;
    let doc = parse_xml(path, &text)?;
    let file = XmlFile { path, doc: &doc };
    let root = doc.root_element();
    if !root.has_tag_name("meandata") {
        return Err(file.error(
            root,
            format!(
                "expected SUMO's meandata output (<meandata>), found <{}>",
                root.tag_name().name()
            ),
        ));
    }
    let mut out = MeanData::default();
    for interval in root.children().filter(|n| n.has_tag_name("interval")) {
        let begin: f64 = file.req_num(interval, "begin")?;
        let end: f64 = file.req_num(interval, "end")?;
        out.period_s += end - begin;
        for edge in interval.children().filter(|n| n.has_tag_name("edge")) {
            let id = file.req(edge, "id")?.to_string();
            let lanes: Vec<_> = edge.children().filter(|n| n.has_tag_name("lane")).collect();
            let mut sum = Traffic::default();
            if lanes.is_empty() {
                sum = traffic(&file, edge)?;
            }
            for lane in lanes {
                let t = traffic(&file, lane)?;
                sum.add(&t);
                let lane_id = file.req(lane, "id")?.to_string();
                out.lanes.entry(lane_id).or_default().add(&t);
            }
            out.edges.entry(id).or_default().add(&sum);
        }
    }
    Ok(out)
}

/// The figures of one `<edge>` or `<lane>`; SUMO leaves out the attributes
/// of an element nobody drove on, which count as 0.
fn traffic(file: &XmlFile, node: roxmltree::Node) -> Result<Traffic, ScenarioError> {
    let num = |a: &str| -> Result<f64, ScenarioError> {
        Ok(file.opt_num::<f64>(node, a)?.unwrap_or(0.0))
    };
    Ok(Traffic {
        entered: num("entered")?,
        departed: num("departed")?,
        sampled_s: num("sampledSeconds")?,
        waiting_s: num("waitingTime")?,
        time_loss_s: num("timeLoss")?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(text: &str) -> Result<MeanData, ScenarioError> {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("edges.xml");
        std::fs::write(&p, text).unwrap();
        read_meandata(&p)
    }

    #[test]
    fn edge_and_lane_data_sum_over_intervals() {
        let m = read(
            r#"<meandata>
  <interval begin="0.00" end="100.00" id="e">
    <edge id="A" sampledSeconds="50.5" entered="3" departed="1" waitingTime="10" timeLoss="12.5"/>
    <edge id="B"/>
  </interval>
  <interval begin="100.00" end="300.00" id="e">
    <edge id="A" sampledSeconds="20" entered="2" waitingTime="0"/>
    <edge id="C">
      <lane id="C_0" entered="4" waitingTime="2" sampledSeconds="8"/>
      <lane id="C_1" entered="1" waitingTime="1" sampledSeconds="3"/>
    </edge>
  </interval>
</meandata>"#,
        )
        .unwrap();
        assert_eq!(m.period_s, 300.0);
        let a = m.edges["A"];
        assert_eq!((a.entered, a.departed, a.sampled_s), (5.0, 1.0, 70.5));
        assert_eq!((a.waiting_s, a.time_loss_s), (10.0, 12.5));
        assert_eq!(m.edges["B"], Traffic::default());
        assert_eq!(m.edges["C"].entered, 5.0);
        assert_eq!(m.edges["C"].waiting_s, 3.0);
        assert_eq!(m.lanes["C_1"].sampled_s, 3.0);
        assert_eq!(a.waiting_per_vehicle_s(), 10.0 / 6.0);
        let mean = MeanData::mean(&[m.clone(), MeanData::default()]);
        assert_eq!(mean.edges["A"].entered, 2.5);
        assert_eq!(mean.period_s, 150.0);
    }

    #[test]
    fn errors_name_file_element_and_value() {
        let e = read("<additional/>").unwrap_err().to_string();
        assert!(e.contains("edges.xml") && e.contains("meandata"), "{e}");
        let e = read(
            r#"<meandata><interval begin="0" end="10"><edge id="A" entered="many"/></interval></meandata>"#,
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("edges.xml") && e.contains("entered") && e.contains("many"),
            "{e}"
        );
        let e = read(r#"<meandata><interval begin="0"><edge id="A"/></interval></meandata>"#)
            .unwrap_err()
            .to_string();
        assert!(e.contains("end"), "{e}");
    }
}
