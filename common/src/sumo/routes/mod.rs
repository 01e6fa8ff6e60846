//! SUMO route files → [`Demand`].
//!
//! Understood: `vType`, `route`, `vehicle`, `trip`, `flow` (with a fixed,
//! probabilistic or exponentially distributed period), `vTypeDistribution`,
//! and `routeDistribution` holding a single route. Trips and flows given by
//! `from`/`to` (and `via`) are routed at load time by shortest free-flow
//! travel time ([`crate::router`]). Demand may also sit in additional files,
//! as SUMO allows; those are read before the route files.
//!
//! What SUMO runs and the built-in engine does not model (persons, stops,
//! rail, multi-route distributions, ...) is recorded in
//! [`Demand::unmodelled`] and the item left out, so that the scenario still
//! runs in SUMO; malformed input is an error that names file, element and value.

use std::collections::{HashMap, HashSet};
use std::path::Path;

use roxmltree::Node;

use super::vtype::{add_vtype, read_vtype};
use super::{parse_time, parse_xml, read_text, split_list, top_elements, XmlFile};

mod distributions;
use crate::error::ScenarioError;
use crate::model::Demand;
use crate::model::{
    DemandItem, DemandKind, DepartLane, DepartPosMode, DepartSpeed, EdgeFunction, FlowRate, Net,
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

/// Reads the demand of a SUMO run: the vehicle types, routes and vehicles
/// of the additional files (SUMO loads these first), then the route files,
/// in order. Elements of additional files that are not demand are left to
/// [`crate::sumo::additional::read_additional`].
pub fn read_demand<P: AsRef<Path>>(
    additional: &[P],
    routes: &[P],
    net: &Net,
    demand: &mut Demand,
) -> Result<(), ScenarioError> {
    let mut reader = RouteReader::new(net, demand);
    for p in additional {
        reader.read_file(p.as_ref(), demand, true)?;
    }
    for p in routes {
        reader.read_file(p.as_ref(), demand, false)?;
    }
    Ok(())
}

/// Reads several route files in order, as SUMO's `route-files` does: vehicle
/// types and named routes of one file are visible in the files after it.
pub fn read_route_files<P: AsRef<Path>>(
    paths: &[P],
    net: &Net,
    demand: &mut Demand,
) -> Result<(), ScenarioError> {
    read_demand::<P>(&[], paths, net, demand)
}

struct RouteReader<'a> {
    net: &'a Net,
    router: Router<'a>,
    /// Named routes (`<route id>` and single-route distributions), as edge indices.
    routes: HashMap<String, Vec<usize>>,
    /// Single-member `vTypeDistribution` ids → the member's id.
    vtype_alias: HashMap<String, String>,
    /// Multi-member `vTypeDistribution` ids → (vtype index, probability).
    vtype_mixes: HashMap<String, Vec<(usize, f64)>>,
    /// Multi-route `routeDistribution` ids → (route, probability).
    route_mixes: HashMap<String, Vec<(Vec<usize>, f64)>>,
    /// Types, routes and distributions that the engine does not model, by
    /// id: a vehicle naming one is not modelled either.
    unmodelled_ids: HashMap<String, ScenarioError>,
    /// Ids of vehicles and flows so far: SUMO refuses a second vehicle with
    /// the same id, and departures are named after them.
    vehicle_ids: HashSet<String>,
}

impl<'a> RouteReader<'a> {
    fn new(net: &'a Net, demand: &Demand) -> Self {
        RouteReader {
            net,
            router: Router::new(net),
            routes: HashMap::new(),
            vtype_alias: HashMap::new(),
            vtype_mixes: HashMap::new(),
            route_mixes: HashMap::new(),
            unmodelled_ids: HashMap::new(),
            vehicle_ids: demand.items.iter().map(|i| i.id.clone()).collect(),
        }
    }

    /// Reads one file. SUMO does not check a file's root element, so
    /// neither does greenwave (`<routes>` is usual). In an `additional` file,
    /// elements other than demand belong to the additional reader.
    fn read_file(
        &mut self,
        path: &Path,
        demand: &mut Demand,
        additional: bool,
    ) -> Result<(), ScenarioError> {
        let text = read_text(path)?;
        let doc = parse_xml(path, &text)?;
        let f = XmlFile { path, doc: &doc };
        let root = doc.root_element();
        // Definitions first, so a vehicle may name a type or route defined
        // further down (SUMO sorts these out by time; order in the file is
        // not significant for definitions).
        for node in top_elements(root) {
            let done = match node.tag_name().name() {
                "vType" => read_vtype(&f, node).and_then(|vt| add_vtype(&f, node, demand, vt)),
                "route" => (|| {
                    let id = f.req(node, "id")?.to_string();
                    if self.routes.contains_key(&id) || self.unmodelled_ids.contains_key(&id) {
                        return Err(f.error(node, format!("duplicate route id \"{id}\"")));
                    }
                    let edges = self.read_edges(&f, node)?;
                    self.routes.insert(id, edges);
                    Ok(())
                })(),
                "routeDistribution" => self.read_route_distribution(&f, node),
                "vTypeDistribution" => self.read_vtype_distribution(&f, node, demand),
                _ => Ok(()),
            };
            if let Err(e) = done {
                if !e.unmodelled {
                    return Err(e);
                }
                if let Some(id) = node.attribute("id") {
                    self.unmodelled_ids.insert(id.to_string(), e.clone());
                }
                demand.unmodelled.push(e);
            }
        }
        for node in top_elements(root) {
            match node.tag_name().name() {
                "vType" | "route" | "routeDistribution" | "vTypeDistribution" | "param" => {}
                tag @ ("vehicle" | "trip" | "flow") => {
                    let item = if tag == "flow" {
                        self.read_flow(&f, node, demand)
                    } else {
                        self.read_vehicle(&f, node, demand)
                    };
                    let item = match item {
                        Ok(item) => item,
                        Err(e) if e.unmodelled => {
                            demand.unmodelled.push(e);
                            continue;
                        }
                        Err(e) => return Err(e),
                    };
                    if !self.vehicle_ids.insert(item.id.clone()) {
                        return Err(f.error(
                            node,
                            format!("duplicate vehicle id \"{}\" (vehicles, trips and flows share one id space)", item.id),
                        ));
                    }
                    demand.items.push(item);
                }
                "person" | "personFlow" | "container" | "containerFlow" => demand
                    .unmodelled
                    .push(f.unsupported(node, "greenwave's engine simulates vehicles only")),
                // Demand of other kinds and everything else of an additional
                // file is the additional reader's.
                _ if additional => {}
                "include" | "interval" => demand.unmodelled.push(f.unsupported(
                    node,
                    "greenwave's engine reads vehicles, trips and flows directly under the root",
                )),
                name => demand.unmodelled.push(f.unsupported(
                    node,
                    &format!("<{name}> is not demand greenwave's engine reads (vType, route, vehicle, trip, flow and their distributions)"),
                )),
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
                    // Connected for other vehicle classes (rail, bicycles,
                    // buses on their own lanes): SUMO judges that route.
                    if self
                        .net
                        .connections
                        .iter()
                        .any(|c| c.from_edge == prev && c.to_edge == e)
                    {
                        return Err(f.unsupported(
                            node,
                            &format!(
                                "the route goes from edge \"{}\" to edge \"{id}\" over a connection that passenger cars may not use; the engine routes passenger cars",
                                self.net.edges[prev].id
                            ),
                        ));
                    }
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
            if let Some(raw) = node.attribute(attr) {
                return Err(f.unmodelled_value(
                    node,
                    attr,
                    raw,
                    "the engine routes between edges given by `from` and `to`",
                ));
            }
        }
        let named = node.attribute("route");
        let od = node.has_attribute("from") || node.has_attribute("to");
        match (named, embedded, od) {
            (Some(r), None, false) => match self.routes.get(r) {
                Some(route) => Ok((route.clone(), Vec::new())),
                None if self.unmodelled_ids.contains_key(r) => Err(self.unmodelled_ids[r].clone()),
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
        if matches!(
            raw.trim(),
            "triggered" | "containerTriggered" | "split" | "begin"
        ) {
            return Err(f.unmodelled_value(
                node,
                "depart",
                raw,
                "the engine inserts vehicles at a given time",
            ));
        }
        let depart = parse_time(raw).ok_or_else(|| {
            f.error(
                node,
                format!("attribute `depart`=\"{raw}\" is not a time in s or one of triggered, containerTriggered, split, begin"),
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
        // `period="exp(rate)"`: exponentially distributed headways.
        let mut exp_rate = None;
        let period = match node.attribute("period") {
            Some(raw) if raw.trim_start().starts_with("exp(") => {
                let rate = raw
                    .trim()
                    .strip_prefix("exp(")
                    .and_then(|r| r.strip_suffix(')'))
                    .and_then(|r| r.trim().parse::<f64>().ok())
                    .filter(|r| r.is_finite() && *r > 0.0)
                    .ok_or_else(|| {
                        f.error(
                            node,
                            format!("attribute `period`=\"{raw}\" must be a time in s or exp(RATE) with a positive rate in vehicles per second"),
                        )
                    })?;
                exp_rate = Some(rate);
                Some(1.0 / rate)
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
                    (_, Some(_), _) if exp_rate.is_some() => {
                        FlowRate::Exponential(exp_rate.expect("checked"))
                    }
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
        let type_id = node.attribute("type").unwrap_or(DEFAULT_VTYPE_ID);
        let type_id = self
            .vtype_alias
            .get(type_id)
            .map(String::as_str)
            .unwrap_or(type_id);
        let vtype_mix = self.vtype_mixes.get(type_id).cloned().unwrap_or_default();
        let route_mix = node
            .attribute("route")
            .and_then(|r| self.route_mixes.get(r))
            .cloned()
            .unwrap_or_default();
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
        let depart_pos_mode = match node.attribute("departPos") {
            Some("random") => DepartPosMode::Random,
            Some("free") => DepartPosMode::Free,
            Some("random_free") => DepartPosMode::RandomFree,
            Some("last") => DepartPosMode::Last,
            _ => DepartPosMode::Given,
        };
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
            vtype_mix,
            route,
            route_mix,
            trip_stops,
            kind,
            depart_lane,
            depart_speed,
            depart_pos,
            depart_pos_mode,
        })
    }
}
