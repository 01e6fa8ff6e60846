//! SUMO route files → [`Demand`].
//!
//! Understood: `vType`, `route`, `vehicle`, `trip`, `flow`, and
//! `routeDistribution` / `vTypeDistribution` holding a single member.
//! Trips and flows given by `from`/`to` (and `via`) are routed at load time
//! by shortest free-flow travel time ([`crate::router`]). Everything that
//! would change the traffic and is not understood (stops, persons,
//! multi-member distributions, random periods) is an error.

use std::collections::{HashMap, HashSet};
use std::path::Path;

use roxmltree::Node;

use super::vtype::{add_vtype, read_vtype};
use super::{parse_time, parse_xml, read_text, split_list, XmlFile};
use crate::error::ScenarioError;
use crate::model::Demand;
use crate::model::{
    DemandItem, DemandKind, DepartLane, DepartSpeed, EdgeFunction, FlowRate, Net, VType,
};
use crate::router::Router;

/// SUMO's default end of a flow that gives none: 24 hours after its begin.
pub const DEFAULT_FLOW_DURATION: f64 = 86400.0;

/// The id SUMO gives the vehicle type of vehicles that name none.
pub const DEFAULT_VTYPE_ID: &str = "DEFAULT_VEHTYPE";

/// Reads one route file into `demand` (several calls add up; vehicle types
/// read before stay known, named routes of an earlier call do not — use
/// [`read_route_files`] for demand split over files that share routes).
pub fn read_routes(path: &Path, net: &Net, demand: &mut Demand) -> Result<(), ScenarioError> {
    read_route_files(&[path], net, demand)
}

/// Reads several route files in order, as SUMO's `route-files` does: vehicle
/// types and named routes of one file are visible in the files after it.
pub fn read_route_files<P: AsRef<Path>>(
    paths: &[P],
    net: &Net,
    demand: &mut Demand,
) -> Result<(), ScenarioError> {
    let mut reader = RouteReader {
        net,
        router: Router::new(net),
        routes: HashMap::new(),
        vtype_alias: HashMap::new(),
        vehicle_ids: demand.items.iter().map(|i| i.id.clone()).collect(),
    };
    for p in paths {
        reader.read_file(p.as_ref(), demand)?;
    }
    Ok(())
}

struct RouteReader<'a> {
    net: &'a Net,
    router: Router<'a>,
    /// Named routes (`<route id>` and single-route distributions), as edge indices.
    routes: HashMap<String, Vec<usize>>,
    /// Single-member `vTypeDistribution` ids → the member's id.
    vtype_alias: HashMap<String, String>,
    /// Ids of vehicles and flows so far: SUMO refuses a second vehicle with
    /// the same id, and departures are named after them.
    vehicle_ids: HashSet<String>,
}

impl<'a> RouteReader<'a> {
    fn read_file(&mut self, path: &Path, demand: &mut Demand) -> Result<(), ScenarioError> {
        let text = read_text(path)?;
        let doc = parse_xml(path, &text)?;
        let f = XmlFile { path, doc: &doc };
        let root = doc.root_element();
        if root.tag_name().name() != "routes" {
            return Err(f.error(
                root,
                "expected a SUMO route file with root element <routes>",
            ));
        }
        // Definitions first, so a vehicle may name a type or route defined
        // further down (SUMO sorts these out by time; order in the file is
        // not significant for definitions).
        for node in root.children().filter(Node::is_element) {
            match node.tag_name().name() {
                "vType" => {
                    let vt = read_vtype(&f, node)?;
                    add_vtype(&f, node, demand, vt)?;
                }
                "route" => {
                    let id = f.req(node, "id")?.to_string();
                    let edges = self.read_edges(&f, node)?;
                    if self.routes.insert(id.clone(), edges).is_some() {
                        return Err(f.error(node, format!("duplicate route id \"{id}\"")));
                    }
                }
                "routeDistribution" => self.read_route_distribution(&f, node)?,
                "vTypeDistribution" => self.read_vtype_distribution(&f, node, demand)?,
                _ => {}
            }
        }
        for node in root.children().filter(Node::is_element) {
            match node.tag_name().name() {
                "vType" | "route" | "routeDistribution" | "vTypeDistribution" | "param" => {}
                tag @ ("vehicle" | "trip" | "flow") => {
                    let item = if tag == "flow" {
                        self.read_flow(&f, node, demand)?
                    } else {
                        self.read_vehicle(&f, node, demand)?
                    };
                    if !self.vehicle_ids.insert(item.id.clone()) {
                        return Err(f.error(
                            node,
                            format!("duplicate vehicle id \"{}\" (vehicles, trips and flows share one id space)", item.id),
                        ));
                    }
                    demand.items.push(item);
                }
                "person" | "personFlow" | "container" | "containerFlow" => {
                    return Err(f.unsupported(node, "greenwave simulates vehicles only"))
                }
                name => {
                    return Err(f.error(
                        node,
                        format!("unknown element <{name}> in a route file; expected vType, route, vehicle, trip, flow"),
                    ))
                }
            }
        }
        Ok(())
    }

    /// The `edges` of a `<route>`, checked to exist and to be connected.
    fn read_edges(&self, f: &XmlFile, node: Node) -> Result<Vec<usize>, ScenarioError> {
        let raw = f.req(node, "edges")?;
        let mut edges = Vec::new();
        for id in split_list(raw) {
            let e = self.net.edge(id).ok_or_else(|| {
                f.error(
                    node,
                    format!("route edge \"{id}\" does not exist in the network"),
                )
            })?;
            if self.net.edges[e].function != EdgeFunction::Normal {
                return Err(f.error(
                    node,
                    format!("route edge \"{id}\" is not a normal road edge (internal or pedestrian edges cannot be part of a route)"),
                ));
            }
            if let Some(&prev) = edges.last() {
                if !self.router.is_connected(prev, e) {
                    return Err(f.error(
                        node,
                        format!(
                            "the route goes from edge \"{}\" to edge \"{id}\", but no connection for passenger cars leads from one to the other",
                            self.net.edges[prev].id
                        ),
                    ));
                }
            }
            edges.push(e);
        }
        if edges.is_empty() {
            return Err(f.error(
                node,
                "attribute `edges` is empty; a route needs at least one edge",
            ));
        }
        for child in node.children().filter(Node::is_element) {
            if !child.has_tag_name("param") {
                return Err(f.unsupported(child, "only <param> may appear inside <route>"));
            }
        }
        Ok(edges)
    }

    fn read_route_distribution(&mut self, f: &XmlFile, node: Node) -> Result<(), ScenarioError> {
        let id = f.req(node, "id")?.to_string();
        let mut members: Vec<Vec<usize>> = Vec::new();
        for child in node.children().filter(Node::is_element) {
            match child.tag_name().name() {
                "route" => {
                    let edges = if let Some(r) = child.attribute("refId") {
                        self.routes.get(r).cloned().ok_or_else(|| {
                            f.error(
                                child,
                                format!("attribute `refId`=\"{r}\" names no route defined before"),
                            )
                        })?
                    } else {
                        let edges = self.read_edges(f, child)?;
                        if let Some(rid) = child.attribute("id") {
                            self.routes.insert(rid.to_string(), edges.clone());
                        }
                        edges
                    };
                    members.push(edges);
                }
                "param" => {}
                _ => {
                    return Err(f.unsupported(child, "expected <route> inside <routeDistribution>"))
                }
            }
        }
        if let Some(list) = node.attribute("routes") {
            for r in split_list(list) {
                members.push(self.routes.get(r).cloned().ok_or_else(|| {
                    f.error(
                        node,
                        format!(
                            "attribute `routes` names route \"{r}\", which is not defined before"
                        ),
                    )
                })?);
            }
        }
        members.dedup();
        match members.len() {
            1 => {
                self.routes.insert(id, members.pop().expect("one member"));
                Ok(())
            }
            0 => Err(f.error(node, "a route distribution needs at least one route")),
            n => Err(f.unsupported(
                node,
                &format!("a distribution over {n} different routes is not supported; give each vehicle or flow its route, or keep one route in the distribution"),
            )),
        }
    }

    fn read_vtype_distribution(
        &mut self,
        f: &XmlFile,
        node: Node,
        demand: &mut Demand,
    ) -> Result<(), ScenarioError> {
        let id = f.req(node, "id")?.to_string();
        let mut members: Vec<String> = Vec::new();
        for child in node.children().filter(Node::is_element) {
            match child.tag_name().name() {
                "vType" => {
                    let vt = read_vtype(f, child)?;
                    members.push(vt.id.clone());
                    add_vtype(f, child, demand, vt)?;
                }
                "param" => {}
                _ => {
                    return Err(f.unsupported(child, "expected <vType> inside <vTypeDistribution>"))
                }
            }
        }
        if let Some(list) = node.attribute("vTypes") {
            members.extend(split_list(list).map(str::to_string));
        }
        members.dedup();
        match members.len() {
            1 => {
                self.vtype_alias.insert(id, members.pop().expect("one member"));
                Ok(())
            }
            0 => Err(f.error(node, "a vehicle-type distribution needs at least one vType")),
            n => Err(f.unsupported(
                node,
                &format!("a distribution over {n} vehicle types is not supported; split the demand into one flow per type"),
            )),
        }
    }

    fn vtype_index(
        &self,
        f: &XmlFile,
        node: Node,
        demand: &mut Demand,
    ) -> Result<usize, ScenarioError> {
        let id = node.attribute("type").unwrap_or(DEFAULT_VTYPE_ID);
        let id = self.vtype_alias.get(id).map(String::as_str).unwrap_or(id);
        if let Some(i) = demand.vtypes.iter().position(|v| v.id == id) {
            return Ok(i);
        }
        if id == DEFAULT_VTYPE_ID {
            demand.vtypes.push(VType::default());
            return Ok(demand.vtypes.len() - 1);
        }
        Err(f.error(
            node,
            format!("attribute `type`=\"{id}\" names no <vType> defined in the route files"),
        ))
    }

    /// The route of a vehicle, trip or flow: `route=`, an embedded `<route>`,
    /// or `from`/`to`/`via` routed on the network.
    /// The item's route, and for a trip its stops (origin, vias..., destination).
    fn item_route(
        &mut self,
        f: &XmlFile,
        node: Node,
    ) -> Result<(Vec<usize>, Vec<usize>), ScenarioError> {
        let mut embedded = None;
        for child in node.children().filter(Node::is_element) {
            match child.tag_name().name() {
                "route" => {
                    if embedded.is_some() {
                        return Err(
                            f.error(child, "a second embedded <route>; a vehicle has one route")
                        );
                    }
                    embedded = Some(self.read_edges(f, child)?);
                }
                "param" => {}
                "stop" => {
                    return Err(
                        f.unsupported(child, "vehicles with stops are not simulated by greenwave")
                    )
                }
                _ => {
                    return Err(f.unsupported(
                        child,
                        "only <route> and <param> may appear inside a vehicle or flow",
                    ))
                }
            }
        }
        for attr in [
            "fromTaz",
            "toTaz",
            "fromJunction",
            "toJunction",
            "fromXY",
            "toXY",
            "fromLonLat",
            "toLonLat",
        ] {
            if node.has_attribute(attr) {
                return Err(f.error(
                    node,
                    format!("attribute `{attr}` is not supported; give origin and destination as edges with `from` and `to`"),
                ));
            }
        }
        let named = node.attribute("route");
        let od = node.has_attribute("from") || node.has_attribute("to");
        match (named, embedded, od) {
            (Some(r), None, false) => match self.routes.get(r) {
                Some(route) => Ok((route.clone(), Vec::new())),
                None => Err(f.error(node, format!("attribute `route`=\"{r}\" names no route defined in the route files"))),
            },
            (None, Some(edges), false) => Ok((edges, Vec::new())),
            (None, None, true) => self.route_od(f, node),
            (None, None, false) => Err(f.error(
                node,
                "has no route: expected a `route` attribute, an embedded <route>, or `from` and `to` edges",
            )),
            _ => Err(f.error(
                node,
                "gives its route more than one way; use exactly one of `route`, an embedded <route>, or `from`/`to`",
            )),
        }
    }

    fn route_od(
        &mut self,
        f: &XmlFile,
        node: Node,
    ) -> Result<(Vec<usize>, Vec<usize>), ScenarioError> {
        let edge = |attr: &str, id: &str| -> Result<usize, ScenarioError> {
            let e = self.net.edge(id).ok_or_else(|| {
                f.error(node, format!("attribute `{attr}` names edge \"{id}\", which does not exist in the network"))
            })?;
            if self.net.edges[e].function != EdgeFunction::Normal {
                return Err(f.error(
                    node,
                    format!(
                        "attribute `{attr}` names edge \"{id}\", which is not a normal road edge"
                    ),
                ));
            }
            Ok(e)
        };
        let from = edge("from", f.req(node, "from")?)?;
        let to = edge("to", f.req(node, "to")?)?;
        let mut stops = vec![from];
        if let Some(via) = node.attribute("via") {
            for id in split_list(via) {
                stops.push(edge("via", id)?);
            }
        }
        stops.push(to);
        let route = self.router.route_via(&stops).map_err(|(a, b)| {
            let (a, b) = (&self.net.edges[a].id, &self.net.edges[b].id);
            let whole = format!(
                "\"{}\" to \"{}\"",
                self.net.edges[from].id, self.net.edges[to].id
            );
            if stops.len() > 2 {
                f.error(node, format!("destination unreachable: no route from edge \"{a}\" to edge \"{b}\" (on the way from {whole} via `via`)"))
            } else {
                f.error(node, format!("destination unreachable: no route from edge \"{a}\" to edge \"{b}\" for passenger cars"))
            }
        })?;
        Ok((route, stops))
    }

    fn read_vehicle(
        &mut self,
        f: &XmlFile,
        node: Node,
        demand: &mut Demand,
    ) -> Result<DemandItem, ScenarioError> {
        let id = f.req(node, "id")?.to_string();
        let raw = f.req(node, "depart")?;
        let depart = parse_time(raw).ok_or_else(|| {
            f.error(
                node,
                format!("attribute `depart`=\"{raw}\" is not a time in s (triggered departures are not supported)"),
            )
        })?;
        f.checked(node, "depart", depart, depart >= 0.0, "a non-negative time")?;
        let vtype = self.vtype_index(f, node, demand)?;
        let route = self.item_route(f, node)?;
        self.finish_item(f, node, id, vtype, route, DemandKind::Vehicle { depart })
    }

    fn read_flow(
        &mut self,
        f: &XmlFile,
        node: Node,
        demand: &mut Demand,
    ) -> Result<DemandItem, ScenarioError> {
        let id = f.req(node, "id")?.to_string();
        let time = |attr: &str| -> Result<Option<f64>, ScenarioError> {
            match node.attribute(attr) {
                None => Ok(None),
                Some(raw) => parse_time(raw).map(Some).ok_or_else(|| {
                    f.error(
                        node,
                        format!("attribute `{attr}`=\"{raw}\" is not a time in s"),
                    )
                }),
            }
        };
        let begin = time("begin")?.unwrap_or(0.0);
        f.checked(node, "begin", begin, begin >= 0.0, "a non-negative time")?;
        let end = time("end")?;

        let vph = match (
            f.opt_num::<f64>(node, "vehsPerHour")?,
            f.opt_num::<f64>(node, "perHour")?,
        ) {
            (Some(_), Some(_)) => {
                return Err(f.error(
                    node,
                    "gives both `vehsPerHour` and `perHour`; give one rate",
                ))
            }
            (a, b) => a.or(b),
        };
        let period = match node.attribute("period") {
            Some(raw) if raw.trim_start().starts_with("exp(") => {
                return Err(f.error(
                    node,
                    format!("attribute `period`=\"{raw}\" (random, exponentially distributed periods) is not supported; use `probability` or a fixed period"),
                ))
            }
            _ => f.opt_num::<f64>(node, "period")?,
        };
        let prob = f.opt_num::<f64>(node, "probability")?;
        let number = f.opt_num::<u64>(node, "number")?;

        let rates: Vec<&str> = [
            vph.map(|_| "vehsPerHour"),
            period.map(|_| "period"),
            prob.map(|_| "probability"),
        ]
        .into_iter()
        .flatten()
        .collect();
        if rates.len() > 1 {
            return Err(f.error(
                node,
                format!(
                    "gives two rates ({}); a flow needs exactly one of vehsPerHour, period, probability, number",
                    rates.join(" and ")
                ),
            ));
        }
        if let Some(v) = vph {
            f.checked(
                node,
                "vehsPerHour",
                v,
                v > 0.0,
                "a positive number of vehicles per hour",
            )?;
        }
        if let Some(p) = period {
            f.checked(node, "period", p, p > 0.0, "a positive time in s")?;
        }
        if let Some(p) = prob {
            f.checked(
                node,
                "probability",
                p,
                p > 0.0 && p <= 1.0,
                "a probability in (0, 1]",
            )?;
        }

        let (rate, end) = match (vph, period, prob, number) {
            (None, None, None, None) => {
                return Err(f.error(
                    node,
                    "gives no rate; a flow needs exactly one of vehsPerHour, period, probability, number",
                ))
            }
            (None, None, None, Some(n)) => (
                FlowRate::Number(n),
                end.unwrap_or(begin + DEFAULT_FLOW_DURATION),
            ),
            // SUMO: a rate together with `number` ends the flow after
            // `number` vehicles, and then `end` must not be given.
            (vph, period, None, Some(n)) => {
                if end.is_some() {
                    return Err(f.error(
                        node,
                        "gives `number`, a rate and `end`; with a rate give at most one of `end` and `number`",
                    ));
                }
                let p = period.unwrap_or_else(|| 3600.0 / vph.expect("a rate is present"));
                let rate = match vph {
                    Some(v) => FlowRate::VehsPerHour(v),
                    None => FlowRate::Period(p),
                };
                (rate, begin + n as f64 * p)
            }
            (_, _, Some(_), Some(_)) => {
                return Err(f.error(
                    node,
                    "`probability` together with `number` (at most n vehicles) is not supported; give `end` instead of `number`",
                ))
            }
            (vph, period, prob, None) => {
                let rate = match (vph, period, prob) {
                    (Some(v), _, _) => FlowRate::VehsPerHour(v),
                    (_, Some(p), _) => FlowRate::Period(p),
                    (_, _, Some(p)) => FlowRate::Probability(p),
                    _ => unreachable!("one rate is present"),
                };
                (rate, end.unwrap_or(begin + DEFAULT_FLOW_DURATION))
            }
        };
        if end < begin {
            return Err(f.error(node, format!("ends ({end} s) before it begins ({begin} s)")));
        }
        let vtype = self.vtype_index(f, node, demand)?;
        let route = self.item_route(f, node)?;
        self.finish_item(
            f,
            node,
            id,
            vtype,
            route,
            DemandKind::Flow { begin, end, rate },
        )
    }

    /// Reads the `depart*` attributes, which depend on the route's first edge.
    fn finish_item(
        &self,
        f: &XmlFile,
        node: Node,
        id: String,
        vtype: usize,
        (route, trip_stops): (Vec<usize>, Vec<usize>),
        kind: DemandKind,
    ) -> Result<DemandItem, ScenarioError> {
        let first = &self.net.edges[route[0]];
        let depart_lane = match node.attribute("departLane") {
            // SUMO 1.28's default (`--default.departlane` is `best_prob`):
            // lanes that serve the route, by their room.
            None => DepartLane::Best,
            Some("best" | "best_prob" | "free" | "random" | "allowed" | "first") => {
                DepartLane::Best
            }
            Some(raw) => match raw.parse::<u32>() {
                Ok(i) if (i as usize) < first.lanes.len() => DepartLane::Index(i),
                Ok(i) => {
                    return Err(f.error(
                        node,
                        format!(
                            "attribute `departLane`=\"{i}\" but the first edge \"{}\" has {} lane(s)",
                            first.id,
                            first.lanes.len()
                        ),
                    ))
                }
                Err(_) => {
                    return Err(f.error(
                        node,
                        format!("attribute `departLane`=\"{raw}\" is not a lane index or one of best, free, random, allowed, first"),
                    ))
                }
            },
        };
        let depart_speed = match node.attribute("departSpeed") {
            // SUMO's default (`--default.departspeed`) is `avg`.
            None | Some("avg") => DepartSpeed::Avg,
            Some("max" | "desired" | "speedLimit" | "last") => DepartSpeed::Max,
            Some(raw) => match raw.parse::<f64>() {
                Ok(v) if v.is_finite() && v >= 0.0 => DepartSpeed::Value(v),
                _ => {
                    return Err(f.error(
                        node,
                        format!("attribute `departSpeed`=\"{raw}\" is not a speed in m/s or one of max, desired, speedLimit, avg, last"),
                    ))
                }
            },
        };
        let lane_len = {
            let lane = match depart_lane {
                DepartLane::Index(i) => first.lanes[i as usize],
                DepartLane::Best => first.lanes[0],
            };
            self.net.lanes[lane].length
        };
        // Random or gap-seeking insertion positions are inserted at the lane
        // start (SUMO's `base`): the engine's insertion is deterministic and
        // waits for space, which is what these modes approximate on entry edges.
        let depart_pos = match node.attribute("departPos") {
            None | Some("base" | "random" | "free" | "random_free" | "last") => 0.0,
            Some(raw) => match raw.parse::<f64>() {
                Ok(v) if v.is_finite() => {
                    let pos = if v < 0.0 { lane_len + v } else { v };
                    if !(0.0..=lane_len).contains(&pos) {
                        return Err(f.error(
                            node,
                            format!(
                                "attribute `departPos`=\"{raw}\" is outside the first lane of edge \"{}\" (length {lane_len} m)",
                                first.id
                            ),
                        ));
                    }
                    pos
                }
                _ => {
                    return Err(f.error(
                        node,
                        format!("attribute `departPos`=\"{raw}\" is not a position in m or one of base, random, free, random_free, last"),
                    ))
                }
            },
        };
        Ok(DemandItem {
            id,
            vtype,
            route,
            trip_stops,
            kind,
            depart_lane,
            depart_speed,
            depart_pos,
        })
    }
}
