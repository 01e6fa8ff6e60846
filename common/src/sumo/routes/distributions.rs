//! `<routeDistribution>` and `<vTypeDistribution>`: their members, from
//! embedded elements and from the names their list attribute gives, with
//! their weights merged and normalised; and the vehicle type an item names.

use roxmltree::Node;

use super::{RouteReader, DEFAULT_VTYPE_ID};
use crate::error::ScenarioError;
use crate::model::{Demand, VType};
use crate::sumo::split_list;
use crate::sumo::vtype::{add_vtype, read_vtype};
use crate::sumo::XmlFile;

impl RouteReader<'_> {
    /// A `<routeDistribution>`: its routes (embedded or `refId`, with their
    /// `probability`; those its `routes` attribute names, weighted by
    /// `probabilities`; 1 each by default, as in SUMO), normalised. A
    /// vehicle naming it draws its route ([`DemandItem::route_of`]).
    pub(super) fn read_route_distribution(
        &mut self,
        f: &XmlFile,
        node: Node,
    ) -> Result<(), ScenarioError> {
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
    pub(super) fn read_vtype_distribution(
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

    /// The vehicle type of an item: its `type` (a distribution's first
    /// member, an alias's type), SUMO's default type when it names none.
    pub(super) fn vtype_index(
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
