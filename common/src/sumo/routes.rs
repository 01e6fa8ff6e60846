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
use crate::error::ScenarioError;
use crate::model::Demand;
use crate::model::{
    DemandItem, DemandKind, DepartLane, DepartPosMode, DepartSpeed, EdgeFunction, FlowRate, Net,
    VType,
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
    let mut reader = RouteReader::new(net, demand);
    for p in paths {
        reader.read_file(p.as_ref(), demand, false)?;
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

    /// A `<routeDistribution>`: its routes (embedded or `refId`, with their
    /// `probability`; those its `routes` attribute names, weighted by
    /// `probabilities`; 1 each by default, as in SUMO), normalised. A
    /// vehicle naming it draws its route ([`DemandItem::route_of`]).
    fn read_route_distribution(&mut self, f: &XmlFile, node: Node) -> Result<(), ScenarioError> {
        let id = f.req(node, "id")?.to_string();
        let mut members: Vec<(Vec<usize>, f64)> = Vec::new();
        for child in node.children().filter(Node::is_element) {
            match child.tag_name().name() {
                "route" => {
                    let edges = if let Some(r) = child.attribute("refId") {
                        if let Some(e) = self.unmodelled_ids.get(r) {
                            return Err(e.clone());
                        }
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
                    let p = f.opt_num::<f64>(child, "probability")?.unwrap_or(1.0);
                    f.checked(child, "probability", p, p >= 0.0, "a non-negative weight")?;
                    members.push((edges, p));
                }
                "param" => {}
                _ => {
                    return Err(f.unsupported(child, "expected <route> inside <routeDistribution>"))
                }
            }
        }
        if let Some(named) = weighted_list(f, node, "routes", "route")? {
            for (r, p) in named {
                if let Some(e) = self.unmodelled_ids.get(r) {
                    return Err(e.clone());
                }
                let edges = self.routes.get(r).cloned().ok_or_else(|| {
                    f.error(
                        node,
                        format!(
                            "attribute `routes` names route \"{r}\", which is not defined before"
                        ),
                    )
                })?;
                members.push((edges, p));
            }
        }
        let (mut merged, total) = merge_weights(members);
        match merged.len() {
            0 => Err(f.error(node, "a route distribution needs at least one route")),
            1 => {
                self.routes.insert(id, merged.pop().expect("one member").0);
                Ok(())
            }
            _ if total <= 0.0 => Err(f.error(
                node,
                "the probabilities of the distribution's routes sum to 0; give at least one a positive weight",
            )),
            _ => {
                for m in &mut merged {
                    m.1 /= total;
                }
                self.routes.insert(id.clone(), merged[0].0.clone());
                self.route_mixes.insert(id, merged);
                Ok(())
            }
        }
    }

    /// A `<vTypeDistribution>`: its members (embedded `<vType>`s with their
    /// `probability`, and those its `vTypes` attribute names, weighted by
    /// `probabilities`; 1 each by default, as in SUMO), normalised.
    fn read_vtype_distribution(
        &mut self,
        f: &XmlFile,
        node: Node,
        demand: &mut Demand,
    ) -> Result<(), ScenarioError> {
        let id = f.req(node, "id")?.to_string();
        let mut members: Vec<(String, f64)> = Vec::new();
        let weight = |n: Node| -> Result<f64, ScenarioError> {
            let p = f.opt_num::<f64>(n, "probability")?.unwrap_or(1.0);
            f.checked(n, "probability", p, p >= 0.0, "a non-negative weight")
        };
        for child in node.children().filter(Node::is_element) {
            match child.tag_name().name() {
                "vType" => {
                    let vt = read_vtype(f, child)?;
                    members.push((vt.id.clone(), weight(child)?));
                    add_vtype(f, child, demand, vt)?;
                }
                "param" => {}
                _ => {
                    return Err(f.unsupported(child, "expected <vType> inside <vTypeDistribution>"))
                }
            }
        }
        if let Some(named) = weighted_list(f, node, "vTypes", "type")? {
            for (name, p) in named {
                if let Some(e) = self.unmodelled_ids.get(name) {
                    return Err(e.clone());
                }
                members.push((name.to_string(), p));
            }
        }
        let (mut merged, total) = merge_weights(members);
        match merged.len() {
            0 => Err(f.error(node, "a vehicle-type distribution needs at least one vType")),
            1 => {
                self.vtype_alias.insert(id, merged.pop().expect("one member").0);
                Ok(())
            }
            _ if total <= 0.0 => Err(f.error(
                node,
                "the probabilities of the distribution's types sum to 0; give at least one a positive weight",
            )),
            _ => {
                let mut mix = Vec::with_capacity(merged.len());
                for (name, p) in merged {
                    let Some(i) = demand.vtypes.iter().position(|v| v.id == name) else {
                        return Err(f.error(
                            node,
                            format!("attribute `vTypes` names type \"{name}\", which no <vType> before it defines"),
                        ));
                    };
                    mix.push((i, p / total));
                }
                self.vtype_mixes.insert(id, mix);
                Ok(())
            }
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
        if let Some(e) = self.unmodelled_ids.get(id) {
            return Err(e.clone());
        }
        if let Some(mix) = self.vtype_mixes.get(id) {
            return Ok(mix[0].0);
        }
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

/// A distribution's `list` attribute (`routes`, `vTypes`) with its weights:
/// `probabilities`, one non-negative number per name, 1 each when absent
/// (as in SUMO); `None` without the attribute.
fn weighted_list<'n>(
    f: &XmlFile,
    node: Node<'n, '_>,
    list: &str,
    what: &str,
) -> Result<Option<Vec<(&'n str, f64)>>, ScenarioError> {
    let Some(raw_list) = node.attribute(list) else {
        return Ok(None);
    };
    let names: Vec<&str> = split_list(raw_list).collect();
    let probs: Vec<f64> = match node.attribute("probabilities") {
        None => vec![1.0; names.len()],
        Some(raw) => {
            let p: Option<Vec<f64>> = split_list(raw)
                .map(|v| v.parse::<f64>().ok().filter(|p| p.is_finite() && *p >= 0.0))
                .collect();
            match p {
                Some(p) if p.len() == names.len() => p,
                _ => {
                    return Err(f.error(
                        node,
                        format!("attribute `probabilities`=\"{raw}\" must give one non-negative number per {what} of `{list}` ({})", names.len()),
                    ))
                }
            }
        }
    };
    Ok(Some(names.into_iter().zip(probs).collect()))
}

/// A distribution's members with equal ones merged (their weights summed),
/// in order of first appearance, and the weights' total.
fn merge_weights<T: PartialEq>(members: Vec<(T, f64)>) -> (Vec<(T, f64)>, f64) {
    let mut merged: Vec<(T, f64)> = Vec::new();
    for (m, p) in members {
        match merged.iter_mut().find(|(n, _)| *n == m) {
            Some(e) => e.1 += p,
            None => merged.push((m, p)),
        }
    }
    let total = merged.iter().map(|m| m.1).sum();
    (merged, total)
}
