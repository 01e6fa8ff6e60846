//! Additional files: the induction loops (E1 detectors) greenwave reads its
//! state from, and the writer that hands generated loops to SUMO.

use std::io::Write;
use std::path::Path;

use roxmltree::Node;

use super::{parse_xml, read_text, xml_escape, XmlFile};
use crate::error::ScenarioError;
use crate::model::{Detector, Net};

/// Elements of additional files that change neither the traffic nor what
/// greenwave measures: drawing, and SUMO's own aggregated outputs.
const IGNORED: &[&str] = &[
    "poly",
    "poi",
    "edgeData",
    "laneData",
    "param",
    "location",
    "edgeRelations",
    "tazRelation",
];

/// Aggregation period SUMO uses for loops written by [`write_detectors`]; it
/// only affects SUMO's file output, which goes to the null device.
pub const SUMO_DETECTOR_PERIOD: f64 = 120.0;

/// Reads the induction loops of an additional file.
pub fn read_detectors(path: &Path, net: &Net) -> Result<Vec<Detector>, ScenarioError> {
    let text = read_text(path)?;
    let doc = parse_xml(path, &text)?;
    let f = XmlFile { path, doc: &doc };
    let root = doc.root_element();
    if root.tag_name().name() != "additional" {
        return Err(f.error(
            root,
            "expected a SUMO additional file with root element <additional>",
        ));
    }
    let mut detectors: Vec<Detector> = Vec::new();
    for node in root.children().filter(Node::is_element) {
        match node.tag_name().name() {
            "inductionLoop" | "e1Detector" => {
                let d = read_loop(&f, node, net)?;
                if detectors.iter().any(|o| o.id == d.id) {
                    return Err(f.error(node, format!("duplicate detector id \"{}\"", d.id)));
                }
                detectors.push(d);
            }
            name if IGNORED.contains(&name) => {}
            "laneAreaDetector"
            | "e2Detector"
            | "entryExitDetector"
            | "e3Detector"
            | "instantInductionLoop" => {
                return Err(f.unsupported(
                    node,
                    "greenwave's state is read from induction loops only; use <inductionLoop>",
                ))
            }
            name => {
                return Err(f.unsupported(
                    node,
                    &format!(
                    "<{name}> may change the traffic or what is measured; greenwave understands \
                         <inductionLoop> (and ignores {})",
                    IGNORED.join(", ")
                ),
                ))
            }
        }
    }
    Ok(detectors)
}

fn read_loop(f: &XmlFile, node: Node, net: &Net) -> Result<Detector, ScenarioError> {
    let id = f.req(node, "id")?.to_string();
    let lane = f.req(node, "lane")?.to_string();
    let lane_index = net.lane(&lane).ok_or_else(|| {
        f.error(
            node,
            format!("attribute `lane`=\"{lane}\" names a lane the network does not have"),
        )
    })?;
    let length = net.lanes[lane_index].length;
    let raw = f.req_num::<f64>(node, "pos")?;
    let friendly = matches!(
        node.attribute("friendlyPos"),
        Some("true" | "1" | "yes" | "on" | "x")
    );
    let pos = if raw < 0.0 { length + raw } else { raw };
    let pos = if (0.0..=length).contains(&pos) {
        pos
    } else if friendly {
        // SUMO's friendlyPos moves an out-of-range loop onto the lane.
        pos.clamp(0.0, length)
    } else {
        return Err(f.error(
            node,
            format!(
                "attribute `pos`=\"{raw}\" is beyond lane \"{lane}\", which is {length} m long; \
                 expected a position in [-{length}, {length}] (negative counts from the lane end)"
            ),
        ));
    };
    Ok(Detector {
        id,
        lane,
        lane_index,
        pos,
    })
}

/// Writes detectors as an additional file SUMO loads, with SUMO's own output
/// sent to the null device (`NUL`): greenwave reads the loops over TraCI.
pub fn write_detectors(detectors: &[Detector], path: &Path) -> std::io::Result<()> {
    write_detectors_with_period(detectors, path, SUMO_DETECTOR_PERIOD)
}

/// [`write_detectors`] with a chosen aggregation period in s.
pub fn write_detectors_with_period(
    detectors: &[Detector],
    path: &Path,
    period: f64,
) -> std::io::Result<()> {
    let mut out = std::io::BufWriter::new(std::fs::File::create(path)?);
    writeln!(out, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>")?;
    writeln!(out, "<!-- induction loops written by greenwave -->")?;
    writeln!(out, "<additional>")?;
    for d in detectors {
        writeln!(
            out,
            "    <inductionLoop id=\"{}\" lane=\"{}\" pos=\"{}\" period=\"{}\" file=\"NUL\"/>",
            xml_escape(&d.id),
            xml_escape(&d.lane),
            d.pos,
            period
        )?;
    }
    writeln!(out, "</additional>")?;
    out.flush()
}
