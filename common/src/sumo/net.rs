//! `*.net.xml` → [`Net`].
//!
//! The file is read in two passes: traffic-light programs, edges, lanes and
//! junctions first, connections second, because SUMO writes `<tlLogic>`
//! anywhere in the file and connections refer to all of them.

use std::collections::HashMap;
use std::path::Path;

use roxmltree::Node;

use super::{parse_bool, parse_xml, read_text, split_list, XmlFile};
use crate::error::ScenarioError;
use crate::model::{
    Connection, Direction, Edge, EdgeFunction, Junction, Lane, Net, Phase, Request, TlLogic,
};

/// Elements of a net file that do not change the traffic greenwave simulates
/// (geo-reference, edge-type defaults already applied by netconvert, drawing
/// hints, right-of-way already encoded in `<request>`).
const IGNORED_TOP: &[&str] = &["location", "type", "roundabout", "param", "prohibition"];

/// The signal letters of a phase's `state` that SUMO accepts (`Y` and `y`
/// are both yellow).
const SIGNAL_LETTERS: &str = "GgyYrsuoO";

/// Reads a SUMO network file.
pub fn read_net(path: &Path) -> Result<Net, ScenarioError> {
    let text = read_text(path)?;
    let doc = parse_xml(path, &text)?;
    let f = XmlFile { path, doc: &doc };
    let root = doc.root_element();
    if root.tag_name().name() != "net" {
        return Err(f.error(root, "expected a SUMO network file with root element <net>"));
    }

    let mut net = Net::default();
    for node in root.children().filter(Node::is_element) {
        match node.tag_name().name() {
            "edge" => read_edge(&f, node, &mut net)?,
            "junction" => {
                let j = read_junction(&f, node)?;
                if net
                    .junction_index
                    .insert(j.id.clone(), net.junctions.len())
                    .is_some()
                {
                    return Err(f.error(node, format!("duplicate junction id \"{}\"", j.id)));
                }
                net.junctions.push(j);
            }
            // SUMO runs the program loaded last for a light (unless a WAUT
            // or `--tls.*` option says otherwise): a later one replaces it.
            "tlLogic" => {
                let tl = read_tl_logic(&f, node)?;
                match net.tl_logics.iter().position(|t| t.id == tl.id) {
                    Some(i) => net.tl_logics[i] = tl,
                    None => net.tl_logics.push(tl),
                }
            }
            "connection" => {}
            name if IGNORED_TOP.contains(&name) => {}
            name => {
                return Err(f.error(
                    node,
                    format!("unknown element <{name}> in a network file; expected edge, junction, connection, tlLogic"),
                ))
            }
        }
    }

    for node in root
        .children()
        .filter(|n| n.is_element() && n.has_tag_name("connection"))
    {
        let (c, rail) = read_connection(&f, node, &net)?;
        net.connections.push(c);
        if let Some(e) = rail {
            // One note per rail crossing is enough.
            if !net.unmodelled.iter().any(|u| u.message == e.message) {
                net.unmodelled.push(e);
            }
        }
    }

    // Junction lane lists and requests refer to lanes by id; check them once
    // every lane is known.
    for node in root
        .children()
        .filter(|n| n.is_element() && n.has_tag_name("junction"))
    {
        let j = &net.junctions[net.junction_index[node.attribute("id").unwrap_or_default()]];
        for lane in j.inc_lanes.iter().chain(&j.int_lanes) {
            if !net.lane_index.contains_key(lane) {
                return Err(f.error(
                    node,
                    format!("lists lane \"{lane}\", which no <edge> of this file defines"),
                ));
            }
        }
    }
    for node in root
        .children()
        .filter(|n| n.is_element() && n.has_tag_name("edge"))
    {
        for attr in ["from", "to"] {
            if let Some(j) = node.attribute(attr) {
                if !net.junction_index.contains_key(j) {
                    return Err(f.error(
                        node,
                        format!(
                            "attribute `{attr}`=\"{j}\" names a junction this file does not define"
                        ),
                    ));
                }
            }
        }
    }
    Ok(net)
}

fn read_edge(f: &XmlFile, node: Node, net: &mut Net) -> Result<(), ScenarioError> {
    let id = f.req(node, "id")?;
    let function = match node.attribute("function") {
        None | Some("normal") => EdgeFunction::Normal,
        Some("internal") => EdgeFunction::Internal,
        Some("connector") | Some("walkingarea") | Some("crossing") => EdgeFunction::Other,
        Some(other) => {
            return Err(f.error(
                node,
                format!("attribute `function`=\"{other}\" is not one of normal, internal, connector, walkingarea, crossing"),
            ))
        }
    };
    let (from, to) = if function == EdgeFunction::Normal {
        (
            Some(f.req(node, "from")?.to_string()),
            Some(f.req(node, "to")?.to_string()),
        )
    } else {
        (
            node.attribute("from").map(str::to_string),
            node.attribute("to").map(str::to_string),
        )
    };
    let priority = f.opt_num::<i32>(node, "priority")?.unwrap_or(-1);
    let edge_idx = net.edges.len();
    if net.edge_index.insert(id.to_string(), edge_idx).is_some() {
        return Err(f.error(node, format!("duplicate edge id \"{id}\"")));
    }

    let mut lanes: Vec<(u32, Lane, Node)> = Vec::new();
    for child in node.children().filter(Node::is_element) {
        match child.tag_name().name() {
            "lane" => lanes.push((
                f.req_num::<u32>(child, "index")?,
                read_lane(f, child, edge_idx)?,
                child,
            )),
            "param" | "stopOffset" | "neigh" => {}
            name => {
                return Err(f.error(
                    child,
                    format!("unknown element <{name}> inside <edge>; expected <lane>"),
                ))
            }
        }
    }
    if lanes.is_empty() {
        return Err(f.error(node, "an edge needs at least one <lane>"));
    }
    // Older netconvert versions wrote `index="0"` for every lane of some
    // internal edges; SUMO numbers those lanes in file order, and so does
    // greenwave.
    let numbered_in_order = {
        let mut seen: Vec<u32> = lanes.iter().map(|(i, _, _)| *i).collect();
        seen.sort_unstable();
        seen.windows(2).any(|w| w[0] == w[1])
    };
    if function == EdgeFunction::Internal && numbered_in_order {
        for (k, (index, lane, _)) in lanes.iter_mut().enumerate() {
            *index = k as u32;
            lane.index = k as u32;
        }
    }
    lanes.sort_by_key(|(i, _, _)| *i);
    let mut lane_ids = Vec::with_capacity(lanes.len());
    for (k, (index, lane, lane_node)) in lanes.into_iter().enumerate() {
        if index as usize != k {
            return Err(f.error(
                lane_node,
                format!("lane index {index} leaves a gap; the lanes of an edge are numbered 0, 1, 2, ..."),
            ));
        }
        let lane_idx = net.lanes.len();
        if net.lane_index.insert(lane.id.clone(), lane_idx).is_some() {
            return Err(f.error(lane_node, format!("duplicate lane id \"{}\"", lane.id)));
        }
        net.lanes.push(lane);
        lane_ids.push(lane_idx);
    }
    net.edges.push(Edge {
        id: id.to_string(),
        from,
        to,
        function,
        priority,
        lanes: lane_ids,
    });
    Ok(())
}

fn read_lane(f: &XmlFile, node: Node, edge: usize) -> Result<Lane, ScenarioError> {
    let id = f.req(node, "id")?.to_string();
    let index = f.req_num::<u32>(node, "index")?;
    let speed = f.req_num::<f64>(node, "speed")?;
    f.checked(node, "speed", speed, speed > 0.0, "a positive speed in m/s")?;
    let length = f.req_num::<f64>(node, "length")?;
    f.checked(
        node,
        "length",
        length,
        length >= 0.0,
        "a non-negative length in m",
    )?;
    let allows_passenger = match (node.attribute("allow"), node.attribute("disallow")) {
        (Some(allow), _) => split_list(allow).any(|c| c == "passenger" || c == "all"),
        (None, Some(disallow)) => !split_list(disallow).any(|c| c == "passenger" || c == "all"),
        (None, None) => true,
    };
    let acceleration = match node.attribute("acceleration") {
        None => false,
        Some(raw) => parse_bool(raw).ok_or_else(|| {
            f.error(
                node,
                format!("acceleration=\"{raw}\": expected a boolean (1, 0, true or false)"),
            )
        })?,
    };
    let shape = parse_shape(f, node, f.req(node, "shape")?)?;
    Ok(Lane {
        id,
        edge,
        index,
        speed,
        length,
        allows_passenger,
        acceleration,
        shape,
    })
}

/// SUMO shapes: `x,y x,y ...`, optionally with a third (z) coordinate.
fn parse_shape(f: &XmlFile, node: Node, raw: &str) -> Result<Vec<(f64, f64)>, ScenarioError> {
    raw.split_whitespace()
        .map(|point| {
            let mut it = point.split(',').map(|v| v.parse::<f64>());
            match (it.next(), it.next()) {
                (Some(Ok(x)), Some(Ok(y))) if x.is_finite() && y.is_finite() => Ok((x, y)),
                _ => Err(f.error(
                    node,
                    format!("attribute `shape` has point \"{point}\"; expected \"x,y\" numbers separated by spaces"),
                )),
            }
        })
        .collect()
}

fn read_junction(f: &XmlFile, node: Node) -> Result<Junction, ScenarioError> {
    let id = f.req(node, "id")?.to_string();
    let kind = f.req(node, "type")?.to_string();
    let x = f.req_num::<f64>(node, "x")?;
    let y = f.req_num::<f64>(node, "y")?;
    let list = |attr: &str| -> Vec<String> {
        node.attribute(attr)
            .map(|v| split_list(v).map(str::to_string).collect())
            .unwrap_or_default()
    };
    let inc_lanes = list("incLanes");
    let int_lanes = list("intLanes");
    let mut requests = Vec::new();
    for child in node.children().filter(Node::is_element) {
        match child.tag_name().name() {
            "request" => requests.push(read_request(f, child)?),
            "param" => {}
            name => {
                return Err(f.error(
                    child,
                    format!("unknown element <{name}> inside <junction>; expected <request>"),
                ))
            }
        }
    }
    requests.sort_by_key(|r| r.index);
    Ok(Junction {
        id,
        kind,
        x,
        y,
        inc_lanes,
        int_lanes,
        requests,
    })
}

fn read_request(f: &XmlFile, node: Node) -> Result<Request, ScenarioError> {
    let index = f.req_num::<u32>(node, "index")?;
    let bits = |attr: &str| -> Result<Vec<bool>, ScenarioError> {
        let raw = f.req(node, attr)?;
        // The string's last character is link 0.
        raw.chars()
            .rev()
            .map(|c| match c {
                '0' => Ok(false),
                '1' => Ok(true),
                _ => Err(f.error(
                    node,
                    format!("attribute `{attr}`=\"{raw}\" must consist of 0 and 1"),
                )),
            })
            .collect()
    };
    let response = bits("response")?;
    let foes = bits("foes")?;
    let cont = match node.attribute("cont") {
        None | Some("0") => false,
        Some("1") => true,
        Some(other) => {
            return Err(f.error(node, format!("attribute `cont`=\"{other}\" must be 0 or 1")))
        }
    };
    Ok(Request {
        index,
        response,
        foes,
        cont,
    })
}

fn read_tl_logic(f: &XmlFile, node: Node) -> Result<TlLogic, ScenarioError> {
    let id = f.req(node, "id")?.to_string();
    let kind = node.attribute("type").unwrap_or("static").to_string();
    let mut unmodelled = None;
    if !matches!(kind.as_str(), "static" | "actuated") {
        unmodelled = Some(f.unmodelled_value(
            node,
            "type",
            &kind,
            "the engine runs static and actuated programs; SUMO runs this one as it is (--backend sumo)",
        ));
    }
    let program_id = node.attribute("programID").unwrap_or("0").to_string();
    let offset = f.opt_num::<f64>(node, "offset")?.unwrap_or(0.0);
    let mut phases: Vec<Phase> = Vec::new();
    let mut params: Vec<(String, String)> = Vec::new();
    for child in node.children().filter(Node::is_element) {
        match child.tag_name().name() {
            "phase" => {
                if let Some(next) = child.attribute("next") {
                    unmodelled.get_or_insert_with(|| {
                        f.unmodelled_value(
                            child,
                            "next",
                            next,
                            "the engine runs the phases in the order they are listed",
                        )
                    });
                }
                let duration = f.req_num::<f64>(child, "duration")?;
                f.checked(
                    child,
                    "duration",
                    duration,
                    duration > 0.0,
                    "a positive duration in s",
                )?;
                let state = f.req(child, "state")?;
                if let Some(bad) = state.chars().find(|c| !SIGNAL_LETTERS.contains(*c)) {
                    return Err(f.error(
                        child,
                        format!("attribute `state`=\"{state}\" has signal '{bad}'; expected letters of {SIGNAL_LETTERS}"),
                    ));
                }
                if let Some(first) = phases.first() {
                    if first.state.len() != state.len() {
                        return Err(f.error(
                            child,
                            format!(
                                "attribute `state` has {} signals but the first phase has {}; every phase must give one signal per link",
                                state.len(),
                                first.state.len()
                            ),
                        ));
                    }
                }
                let min_dur = f.opt_num::<f64>(child, "minDur")?;
                let max_dur = f.opt_num::<f64>(child, "maxDur")?;
                phases.push(Phase {
                    duration,
                    state: state.to_string(),
                    min_dur,
                    max_dur,
                });
            }
            "param" => {
                params.push((
                    f.req(child, "key")?.to_string(),
                    child.attribute("value").unwrap_or_default().to_string(),
                ));
            }
            name @ ("condition" | "assignment" | "function") => {
                unmodelled.get_or_insert_with(|| {
                    f.unsupported(
                        child,
                        &format!("<{name}> makes the program switch on conditions; the engine runs fixed-time programs"),
                    )
                });
            }
            name => {
                return Err(f.error(
                    child,
                    format!("element <{name}> inside <tlLogic> is not one of phase, param, condition, assignment, function"),
                ))
            }
        }
    }
    if phases.is_empty() {
        return Err(f.error(node, "a traffic-light program needs at least one <phase>"));
    }
    Ok(TlLogic {
        id,
        program_id,
        kind,
        offset,
        phases,
        params,
        unmodelled,
    })
}

/// A connection, and why the engine does not model it where it does not
/// (a link of a rail crossing).
fn read_connection(
    f: &XmlFile,
    node: Node,
    net: &Net,
) -> Result<(Connection, Option<ScenarioError>), ScenarioError> {
    let mut rail = None;
    let edge = |attr: &str| -> Result<usize, ScenarioError> {
        let id = f.req(node, attr)?;
        net.edge(id).ok_or_else(|| {
            f.error(
                node,
                format!("attribute `{attr}`=\"{id}\" names an edge this file does not define"),
            )
        })
    };
    let from_edge = edge("from")?;
    let to_edge = edge("to")?;
    let lane = |attr: &str, edge: usize| -> Result<u32, ScenarioError> {
        let index = f.req_num::<u32>(node, attr)?;
        let n = net.edges[edge].lanes.len();
        if index as usize >= n {
            return Err(f.error(
                node,
                format!(
                    "attribute `{attr}`=\"{index}\" names lane {}_{index}, which does not exist: edge \"{}\" has {n} lane(s)",
                    net.edges[edge].id, net.edges[edge].id
                ),
            ));
        }
        Ok(index)
    };
    let from_lane = lane("fromLane", from_edge)?;
    let to_lane = lane("toLane", to_edge)?;
    let via = match node.attribute("via") {
        None => None,
        // SUMO writes `via` as a space-separated list for chained internal
        // lanes; the first one is where a vehicle enters the junction.
        Some(raw) => {
            let first = split_list(raw).next().unwrap_or_default();
            Some(net.lane(first).ok_or_else(|| {
                f.error(
                    node,
                    format!("attribute `via`=\"{raw}\" names a lane this file does not define"),
                )
            })?)
        }
    };
    let tl = match node.attribute("tl") {
        None => None,
        Some(id) => match net.tl_logic(id) {
            Some(tl) => Some(tl),
            // SUMO builds the signals of rail crossings and rail signals
            // itself; they have no <tlLogic>.
            None if net.junction_index.get(id).is_some_and(|&j| {
                matches!(
                    net.junctions[j].kind.as_str(),
                    "rail_crossing" | "rail_signal"
                )
            }) =>
            {
                rail = Some(f.unmodelled_value(
                    node,
                    "tl",
                    id,
                    "a rail crossing or rail signal, which SUMO runs itself; the engine does not simulate trains",
                ));
                None
            }
            None => {
                return Err(f.error(
                    node,
                    format!("attribute `tl`=\"{id}\" names a traffic light without a <tlLogic> in this file"),
                ))
            }
        },
    };
    let link_index = f.opt_num::<i32>(node, "linkIndex")?;
    // netconvert writes linkIndex="-1" for links a traffic light does not control.
    let link_index = link_index.filter(|&i| i >= 0).map(|i| i as u32);
    if let Some(tl) = tl {
        let Some(li) = link_index else {
            return Err(f.error(
                node,
                "a connection controlled by a traffic light (`tl`) needs a non-negative `linkIndex`",
            ));
        };
        let n = net.tl_logics[tl].phases[0].state.len();
        if li as usize >= n {
            return Err(f.error(
                node,
                format!(
                    "attribute `linkIndex`=\"{li}\" is beyond traffic light \"{}\", whose phases have {n} signal(s) (link indices 0..{})",
                    net.tl_logics[tl].id,
                    n.saturating_sub(1)
                ),
            ));
        }
    }
    let dir = match node.attribute("dir").unwrap_or("s") {
        "s" => Direction::Straight,
        "l" => Direction::Left,
        "r" => Direction::Right,
        "L" => Direction::PartLeft,
        "R" => Direction::PartRight,
        "t" => Direction::Turn,
        "invalid" => Direction::Invalid,
        other => {
            return Err(f.error(
                node,
                format!("attribute `dir`=\"{other}\" is not one of s, l, r, L, R, t, invalid"),
            ))
        }
    };
    let state_raw = node.attribute("state").unwrap_or("M");
    let mut chars = state_raw.chars();
    let state = match (chars.next(), chars.next()) {
        (Some(c), None) if "MmsowOZ=-".contains(c) => c,
        _ => {
            return Err(f.error(
                node,
                format!(
                    "attribute `state`=\"{state_raw}\" is not one of M, m, =, s, w, o, O, Z, -"
                ),
            ))
        }
    };
    for child in node.children().filter(Node::is_element) {
        if !child.has_tag_name("param") {
            return Err(f.error(
                child,
                format!(
                    "unknown element <{}> inside <connection>",
                    child.tag_name().name()
                ),
            ));
        }
    }
    Ok((
        Connection {
            from_edge,
            from_lane,
            to_edge,
            to_lane,
            via,
            tl,
            link_index: if rail.is_some() { None } else { link_index },
            dir,
            state,
        },
        rail,
    ))
}

/// Reads the signal programs (`<tlLogic>`) of an additional file into `net`:
/// as in SUMO, a program loaded later replaces the one a light runs.
pub fn read_programs(path: &Path, net: &mut Net) -> Result<(), ScenarioError> {
    let text = read_text(path)?;
    if !text.contains("<tlLogic") {
        return Ok(());
    }
    let doc = parse_xml(path, &text)?;
    let f = XmlFile { path, doc: &doc };
    for node in super::top_elements(doc.root_element())
        .into_iter()
        .filter(|n| n.has_tag_name("tlLogic"))
    {
        let tl = read_tl_logic(&f, node)?;
        let Some(i) = net.tl_logic(&tl.id) else {
            return Err(f.error(
                node,
                format!(
                    "a program for traffic light \"{}\", which the network does not define (its connections name no such `tl`)",
                    tl.id
                ),
            ));
        };
        let links = net
            .connections
            .iter()
            .filter(|c| c.tl == Some(i))
            .filter_map(|c| c.link_index)
            .max()
            .map_or(0, |m| m as usize + 1);
        let signals = tl.phases[0].state.len();
        if signals < links {
            return Err(f.error(
                node,
                format!(
                    "its phases give {signals} signal(s), but traffic light \"{}\" controls {links} link(s) in the network (link indices 0..{})",
                    tl.id,
                    links - 1
                ),
            ));
        }
        net.tl_logics[i] = tl;
    }
    Ok(())
}

/// Convenience for callers that look connections up by edge pair.
pub fn connections_by_edge(net: &Net) -> HashMap<(usize, usize), Vec<usize>> {
    let mut map: HashMap<(usize, usize), Vec<usize>> = HashMap::new();
    for (i, c) in net.connections.iter().enumerate() {
        map.entry((c.from_edge, c.to_edge)).or_default().push(i);
    }
    map
}
