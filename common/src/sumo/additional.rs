//! Additional files: the induction loops (E1 detectors) greenwave reads the
//! paper's state from, the lane-area detectors (E2) the `phases` mode
//! observes, and the writers that hand generated detectors to SUMO.

use std::io::Write;
use std::path::Path;

use roxmltree::Node;

use super::{parse_xml, read_text, top_elements, xml_escape, XmlFile};
use crate::error::ScenarioError;
use crate::lane_area::lane_roles;
use crate::model::{
    Detector, DetectorRole, LaneAreaDetector, Net, SUMO_E2_JAM_THRESHOLD, SUMO_E2_SPEED_THRESHOLD,
    SUMO_E2_TIME_THRESHOLD,
};

/// Elements of additional files that change neither the traffic nor what
/// greenwave measures: drawing, SUMO's own outputs and detectors greenwave
/// does not read, districts (used only by trips that name them, which the
/// route reader judges).
const IGNORED: &[&str] = &[
    "poly",
    "poi",
    "edgeData",
    "laneData",
    "meandata",
    "param",
    "location",
    "edgeRelations",
    "tazRelation",
    "timedEvent",
    "routeProbe",
    "vTypeProbe",
    "entryExitDetector",
    "e3Detector",
    "instantInductionLoop",
    "taz",
    "tazs",
    "include",
    "viewsettings",
    "breakpoints",
];

/// Elements of additional files that are demand or signal programs: the
/// route reader ([`crate::sumo::routes::read_demand`]) and the program
/// reader ([`crate::sumo::net::read_programs`]) read them.
const READ_ELSEWHERE: &[&str] = &[
    "vType",
    "vTypeDistribution",
    "route",
    "routeDistribution",
    "vehicle",
    "trip",
    "flow",
    "person",
    "personFlow",
    "container",
    "containerFlow",
    "tlLogic",
];

/// Aggregation period SUMO uses for loops written by [`write_detectors`]; it
/// only affects SUMO's file output, which goes to the null device.
pub const SUMO_DETECTOR_PERIOD: f64 = 120.0;

/// The detectors of one additional file.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Additional {
    /// `<inductionLoop>` / `<e1Detector>`, in file order.
    pub loops: Vec<Detector>,
    /// `<laneAreaDetector>` / `<e2Detector>`, in file order.
    pub areas: Vec<LaneAreaDetector>,
    /// Elements SUMO runs that change the traffic and that the built-in
    /// engine does not model (bus stops, rerouters, WAUTs, ...).
    pub unmodelled: Vec<ScenarioError>,
}

/// Reads the induction loops of an additional file.
pub fn read_detectors(path: &Path, net: &Net) -> Result<Vec<Detector>, ScenarioError> {
    Ok(read_additional(path, net)?.loops)
}

/// Reads the lane-area detectors of an additional file.
pub fn read_lane_area_detectors(
    path: &Path,
    net: &Net,
) -> Result<Vec<LaneAreaDetector>, ScenarioError> {
    Ok(read_additional(path, net)?.areas)
}

/// Reads the induction loops and lane-area detectors of an additional file.
/// Ids must be unique per kind, as in SUMO, which keeps one list per kind.
pub fn read_additional(path: &Path, net: &Net) -> Result<Additional, ScenarioError> {
    let text = read_text(path)?;
    let doc = parse_xml(path, &text)?;
    let f = XmlFile { path, doc: &doc };
    // SUMO does not check the root element (`<additional>` is usual;
    // `<add>`, `<tlLogics>` occur in published scenarios).
    let root = doc.root_element();
    let mut out = Additional::default();
    let mut roles: Option<Vec<Vec<DetectorRole>>> = None;
    for node in top_elements(root) {
        match node.tag_name().name() {
            "inductionLoop" | "e1Detector" => {
                let d = read_loop(&f, node, net)?;
                if out.loops.iter().any(|o| o.id == d.id) {
                    return Err(f.error(node, format!("duplicate detector id \"{}\"", d.id)));
                }
                out.loops.push(d);
            }
            "laneAreaDetector" | "e2Detector" => {
                let roles = roles.get_or_insert_with(|| lane_roles(net));
                let d = read_area(&f, node, net, roles)?;
                if out.areas.iter().any(|o| o.id == d.id) {
                    return Err(f.error(
                        node,
                        format!("duplicate lane-area detector id \"{}\"", d.id),
                    ));
                }
                out.areas.push(d);
            }
            name if IGNORED.contains(&name) || READ_ELSEWHERE.contains(&name) => {}
            "busStop" | "trainStop" | "containerStop" | "parkingArea" | "chargingStation"
            | "overheadWire" => out.unmodelled.push(f.unsupported(
                node,
                "the engine runs no stops; vehicles that stop there run in SUMO (--backend sumo)",
            )),
            name => out.unmodelled.push(f.unsupported(
                node,
                &format!(
                    "<{name}> may change the traffic; the engine reads <inductionLoop>, \
                     <laneAreaDetector>, signal programs and demand (and ignores {})",
                    IGNORED.join(", ")
                ),
            )),
        }
    }
    Ok(out)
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
    let friendly = friendly_pos(node);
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

/// SUMO's `friendlyPos`: move a detector that lies beyond its lane onto it.
fn friendly_pos(node: Node) -> bool {
    node.attribute("friendlyPos")
        .and_then(super::parse_bool)
        .unwrap_or(false)
}

/// SUMO's `POSITION_EPS`, in m: detector ends this close to a lane end snap to it.
const POSITION_EPS: f64 = 0.1;

/// A lane-area detector on one lane. Positions follow `NLHandler::addE2Detector`
/// for the single-lane forms `[lane, pos, length]`, `[lane, endPos, length]`
/// and `[lane, pos, endPos]` (negative positions count from the lane end; a
/// missing `pos` is the lane start, a missing `endPos` the lane end; with
/// `pos` and `length`, `endPos` is ignored). SUMO continues a detector whose
/// length runs past its lane onto the next lanes; greenwave's detectors lie
/// on one lane, so that is an error, as are filters (`vTypes`, `nextEdges`,
/// `detectPersons`) that would make SUMO count other vehicles than greenwave.
fn read_area(
    f: &XmlFile,
    node: Node,
    net: &Net,
    roles: &[Vec<DetectorRole>],
) -> Result<LaneAreaDetector, ScenarioError> {
    let id = f.req(node, "id")?.to_string();
    let lane = match node.attribute("lanes") {
        Some(raw) => {
            let lanes: Vec<&str> = super::split_list(raw).collect();
            match lanes.as_slice() {
                [one] => one.to_string(),
                _ => {
                    return Err(f.error(
                        node,
                        format!(
                            "attribute `lanes`=\"{raw}\" names {} lanes; greenwave's lane-area \
                             detectors lie on one lane: expected one lane id (or one detector per lane)",
                            lanes.len()
                        ),
                    ))
                }
            }
        }
        None => f.req(node, "lane")?.to_string(),
    };
    let lane_index = net.lane(&lane).ok_or_else(|| {
        f.error(
            node,
            format!("attribute `lane`=\"{lane}\" names a lane the network does not have"),
        )
    })?;
    for attr in ["vTypes", "nextEdges"] {
        if let Some(v) = node.attribute(attr).filter(|v| !v.trim().is_empty()) {
            return Err(f.error(
                node,
                format!(
                    "attribute `{attr}`=\"{v}\" makes SUMO count only some vehicles; greenwave's \
                     detectors count every vehicle: expected no `{attr}`"
                ),
            ));
        }
    }
    if let Some(v) = node
        .attribute("detectPersons")
        .filter(|v| !matches!(v.trim(), "" | "none"))
    {
        return Err(f.error(
            node,
            format!(
                "attribute `detectPersons`=\"{v}\" makes SUMO count persons; greenwave's detectors \
                 count vehicles: expected \"none\" or no `detectPersons`"
            ),
        ));
    }

    let len = net.lanes[lane_index].length;
    let from_end = |v: f64| if v < 0.0 { len + v } else { v };
    let pos = f.opt_num::<f64>(node, "pos")?;
    let end_pos = f.opt_num::<f64>(node, "endPos")?;
    let length = f.opt_num::<f64>(node, "length")?;
    if let Some(l) = length {
        f.checked(node, "length", l, l > 0.0, "positive (in m)")?;
    }
    let friendly = friendly_pos(node);
    // Where the detector's start or end lies beyond the lane: friendlyPos
    // moves it onto the lane, as SUMO does; otherwise it is an error.
    let on_lane = |attr: &str, raw: f64, v: f64, is_end: bool| -> Result<f64, ScenarioError> {
        let ok = if is_end {
            v > 0.0 && v <= len
        } else {
            (0.0..len).contains(&v)
        };
        if ok {
            Ok(v)
        } else if friendly {
            Ok(if is_end {
                v.clamp(POSITION_EPS.min(len), len)
            } else {
                v.clamp(0.0, (len - POSITION_EPS).max(0.0))
            })
        } else {
            let range = if is_end {
                format!("(-{len}, {len}]")
            } else {
                format!("[-{len}, {len})")
            };
            Err(f.error(
                node,
                format!(
                    "attribute `{attr}`=\"{raw}\" lies off lane \"{lane}\", which is {len} m long; \
                     expected a position in {range} (negative counts from the lane end), \
                     or friendlyPos=\"true\""
                ),
            ))
        }
    };
    let (start, end) = match (pos, end_pos, length) {
        (Some(p), _, Some(l)) => {
            let start = on_lane("pos", p, from_end(p), false)?;
            if start + l > len + POSITION_EPS {
                return Err(f.error(
                    node,
                    format!(
                        "attribute `length`=\"{l}\" from position {start} m runs {} m past the end of \
                         lane \"{lane}\", which is {len} m long; SUMO would continue the detector on \
                         the next lane, greenwave's lane-area detectors lie on one lane: expected \
                         `pos` + `length` ≤ {len}",
                        start + l - len
                    ),
                ));
            }
            (start, (start + l).min(len))
        }
        (None, Some(e), Some(l)) => {
            let end = on_lane("endPos", e, from_end(e), true)?;
            if end - l < -POSITION_EPS {
                return Err(f.error(
                    node,
                    format!(
                        "attribute `length`=\"{l}\" up to position {end} m starts {} m before lane \
                         \"{lane}\" begins; SUMO would continue the detector on the lane before, \
                         greenwave's lane-area detectors lie on one lane: expected `length` ≤ `endPos`",
                        l - end
                    ),
                ));
            }
            ((end - l).max(0.0), end)
        }
        (p, e, None) => {
            let start = match p {
                Some(p) => on_lane("pos", p, from_end(p), false)?,
                None => 0.0,
            };
            let end = match e {
                Some(e) => on_lane("endPos", e, from_end(e), true)?,
                None => len,
            };
            (start, end)
        }
        (None, None, Some(l)) => {
            if (l - len).abs() > 1e-3 {
                return Err(f.error(
                    node,
                    format!(
                        "attribute `length`=\"{l}\" without `pos` or `endPos` leaves open where on lane \
                         \"{lane}\" ({len} m) the detector lies; expected `pos` or `endPos` with it"
                    ),
                ));
            }
            (0.0, len)
        }
    };
    // SUMO snaps ends within POSITION_EPS of a lane end onto it.
    let start = if start < POSITION_EPS { 0.0 } else { start };
    let end = if end > len - POSITION_EPS { len } else { end };
    if start >= end {
        return Err(f.error(
            node,
            format!(
                "covers [{start}, {end}] m of lane \"{lane}\"; expected its start (`pos`) before its \
                 end (`endPos`)"
            ),
        ));
    }

    let period = match (
        f.opt_num::<f64>(node, "period")?,
        f.opt_num::<f64>(node, "freq")?,
    ) {
        (Some(p), _) => Some(f.checked(node, "period", p, p > 0.0, "positive (in s)")?),
        (None, Some(q)) => Some(f.checked(node, "freq", q, q > 0.0, "positive (in s)")?),
        (None, None) => None,
    };
    let threshold = |attr: &str, default: f64, unit: &str| -> Result<f64, ScenarioError> {
        match f.opt_num::<f64>(node, attr)? {
            Some(v) => f.checked(
                node,
                attr,
                v,
                v >= 0.0,
                &format!("non-negative (in {unit})"),
            ),
            None => Ok(default),
        }
    };
    Ok(LaneAreaDetector {
        id,
        lane,
        lane_index,
        start,
        end,
        period,
        speed_threshold: threshold("speedThreshold", SUMO_E2_SPEED_THRESHOLD, "m/s")?,
        time_threshold: threshold("timeThreshold", SUMO_E2_TIME_THRESHOLD, "s")?,
        jam_threshold: threshold("jamThreshold", SUMO_E2_JAM_THRESHOLD, "m")?,
        roles: roles[lane_index].clone(),
        extends: None,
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

/// Writes lane-area detectors as an additional file SUMO loads, aggregating
/// every [`SUMO_DETECTOR_PERIOD`] s, with SUMO's own output sent to the null
/// device: greenwave reads them over TraCI.
pub fn write_lane_area_detectors(
    detectors: &[LaneAreaDetector],
    path: &Path,
) -> std::io::Result<()> {
    write_lane_area_detectors_with_period(detectors, path, SUMO_DETECTOR_PERIOD)
}

/// [`write_lane_area_detectors`] with a chosen aggregation period in s (the
/// one SUMO's interval getters, such as `meanOccupancy`, restart with). The
/// thresholds are written out, so that SUMO measures with the model's.
pub fn write_lane_area_detectors_with_period(
    detectors: &[LaneAreaDetector],
    path: &Path,
    period: f64,
) -> std::io::Result<()> {
    let mut out = std::io::BufWriter::new(std::fs::File::create(path)?);
    writeln!(out, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>")?;
    writeln!(out, "<!-- lane-area detectors written by greenwave -->")?;
    writeln!(out, "<additional>")?;
    for d in detectors {
        writeln!(
            out,
            "    <laneAreaDetector id=\"{}\" lane=\"{}\" pos=\"{}\" endPos=\"{}\" period=\"{}\" \
             speedThreshold=\"{}\" timeThreshold=\"{}\" jamThreshold=\"{}\" file=\"NUL\"/>",
            xml_escape(&d.id),
            xml_escape(&d.lane),
            d.start,
            d.end,
            period,
            d.speed_threshold,
            d.time_threshold,
            d.jam_threshold,
        )?;
    }
    writeln!(out, "</additional>")?;
    out.flush()
}
