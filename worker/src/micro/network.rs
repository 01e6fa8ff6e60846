//! The engine's view of a scenario's network: drivable lanes with their
//! outgoing links (a connection plus the chain of junction-internal lanes a
//! vehicle drives through), flattened into index-addressed arrays so that the
//! step loop never looks up a string or allocates.

use std::collections::HashMap;

use common::model::{EdgeFunction, Scenario};

use crate::backend::BackendError;

/// Marks "none" in `u32` handles.
pub const NONE: u32 = u32::MAX;

/// Longest chain of internal lanes one connection may pass through (SUMO
/// splits an internal lane at most once, at its internal junction).
pub const MAX_VIA: usize = 4;

/// One drivable lane.
#[derive(Debug, Clone)]
pub struct LaneInfo {
    /// Length in m.
    pub length: f64,
    /// Speed limit in m/s.
    pub speed: f64,
    /// Index into `Net::edges`.
    pub edge: u32,
    /// Junction-internal lanes are driven through, never chosen.
    pub internal: bool,
    /// Whether passenger cars may drive here; lane choice skips the others.
    pub allows: bool,
    /// An on-ramp's acceleration lane (SUMO's `acceleration="1"`).
    pub acceleration: bool,
    /// SUMO's lane index within the edge (0 = rightmost), for lane changes.
    pub index: u32,
    /// Outgoing links (normal lanes only): `links[links_start..links_end]`.
    pub links_start: u32,
    pub links_end: u32,
    /// Detectors on this lane: `lane_dets[dets_start..dets_end]`.
    pub dets_start: u32,
    pub dets_end: u32,
    /// For a normal lane: the links ending here (indices into `links`),
    /// `feeders[feeders_start..feeders_end]`; their vehicles merge in order.
    pub feeders_start: u32,
    pub feeders_end: u32,
}

/// One way out of a normal lane: a connection and the internal lanes it uses.
#[derive(Debug, Clone, Copy)]
pub struct Link {
    /// The normal lane the link leaves from (index into `Net::lanes`).
    pub from_lane: u32,
    /// The edge this link leads to (index into `Net::edges`).
    pub to_edge: u32,
    /// The lane it ends on (index into `Net::lanes`).
    pub to_lane: u32,
    /// Internal lanes in driving order, `via[..n_via]`.
    pub via: [u32; MAX_VIA],
    pub n_via: u8,
    /// Controlling traffic light (index into `Net::tl_logics`) or `NONE`.
    pub tl: u32,
    /// Position in the traffic light's state string.
    pub link_index: u32,
    /// SUMO's state letter for uncontrolled links.
    pub state: u8,
    /// The links this one must yield to while its signal is minor (`g`,
    /// `m`, `=`, `s`): `yields[yields_start..yields_end]`, from the
    /// junction's `<request>` response bits.
    pub yields_start: u32,
    pub yields_end: u32,
    /// A signalised link with an internal junction (`cont="1"`, two or more
    /// internal lanes): a vehicle on a minor green crosses the stop line
    /// without yielding and gives way at the end of its first internal lane
    /// instead, SUMO's waiting position inside the junction. It frees the
    /// approach lane for the vehicles behind (a left turner waiting for a
    /// gap in the oncoming traffic no longer holds up those going straight).
    pub waits_inside: bool,
    /// Whether the junction gives the link foes (its request's `foes` bits;
    /// SUMO's `MSLink::hasFoes`): only such a link is kept clear, entered
    /// only with room beyond. Links without a request count as having foes.
    pub has_foes: bool,
}

impl Link {
    /// The lane after step `k` of the link (0 = the first internal lane).
    #[inline]
    pub fn lane_at(&self, k: usize) -> u32 {
        if k < self.n_via as usize {
            self.via[k]
        } else {
            self.to_lane
        }
    }
}

/// The flattened network.
#[derive(Debug, Clone)]
pub struct Network {
    /// Indexed like `Net::lanes`; lanes of `connector`/`walkingarea` edges are
    /// present (so indices stay the model's) but never reached.
    pub lanes: Vec<LaneInfo>,
    pub links: Vec<Link>,
    /// Detector indices (into `Scenario::detectors`) grouped by lane.
    pub lane_dets: Vec<u32>,
    /// Detector positions, indexed like `Scenario::detectors`.
    pub det_pos: Vec<f64>,
    /// Links grouped by the normal lane they end on.
    pub feeders: Vec<u32>,
    /// Per link, the foe links it yields to (see `Link::yields_start`).
    pub yields: Vec<u32>,
    /// Lanes (indices into `lanes`) of each edge, rightmost first.
    pub edge_lanes: Vec<Vec<u32>>,
    /// The lanes' ids, for reports.
    pub lane_ids: Vec<String>,
}

impl Network {
    pub fn build(scenario: &Scenario) -> Result<Network, BackendError> {
        let net = &scenario.net;
        let lane_of = |edge: usize, index: u32, what: &str| -> Result<u32, BackendError> {
            net.edges
                .get(edge)
                .and_then(|e| e.lanes.get(index as usize))
                .map(|&l| l as u32)
                .ok_or_else(|| {
                    BackendError::Invalid(format!(
                        "{}: {what} refers to lane {index} of edge #{edge}, which does not exist",
                        scenario.dir.display()
                    ))
                })
        };

        // Internal connections, keyed by their internal from-lane: where a vehicle goes next.
        let mut internal_next: HashMap<u32, Vec<(usize, u32, Option<usize>)>> = HashMap::new();
        for c in &net.connections {
            if net.edges[c.from_edge].function == EdgeFunction::Internal {
                let from = lane_of(c.from_edge, c.from_lane, "an internal connection")?;
                let to = lane_of(c.to_edge, c.to_lane, "an internal connection")?;
                internal_next
                    .entry(from)
                    .or_default()
                    .push((c.to_edge, to, c.via));
            }
        }

        let mut lanes: Vec<LaneInfo> = net
            .lanes
            .iter()
            .map(|l| LaneInfo {
                length: l.length.max(0.1),
                speed: l.speed,
                edge: l.edge as u32,
                internal: net.edges[l.edge].function == EdgeFunction::Internal,
                allows: l.allows_passenger,
                acceleration: l.acceleration,
                index: l.index,
                links_start: 0,
                links_end: 0,
                dets_start: 0,
                dets_end: 0,
                feeders_start: 0,
                feeders_end: 0,
            })
            .collect();

        let mut by_lane: Vec<Vec<Link>> = vec![Vec::new(); lanes.len()];
        for c in &net.connections {
            if net.edges[c.from_edge].function != EdgeFunction::Normal
                || net.edges[c.to_edge].function != EdgeFunction::Normal
            {
                continue;
            }
            let from = lane_of(c.from_edge, c.from_lane, "a connection")?;
            let to = lane_of(c.to_edge, c.to_lane, "a connection")?;
            let mut link = Link {
                from_lane: from,
                to_edge: c.to_edge as u32,
                to_lane: to,
                via: [NONE; MAX_VIA],
                n_via: 0,
                tl: c.tl.map_or(NONE, |t| t as u32),
                link_index: c.link_index.unwrap_or(0),
                yields_start: 0,
                yields_end: 0,
                waits_inside: false,
                has_foes: true,
                state: if c.state.is_ascii() {
                    c.state as u8
                } else {
                    b'M'
                },
            };
            if let (Some(t), Some(k)) = (c.tl, c.link_index) {
                let logic = &net.tl_logics[t];
                if logic.phases.iter().any(|p| p.state.len() <= k as usize) {
                    return Err(BackendError::Invalid(format!(
                        "{}: traffic light '{}': a connection uses link index {k}, but a phase state is shorter",
                        scenario.dir.display(),
                        logic.id
                    )));
                }
            }
            let mut next = c.via;
            while let Some(v) = next {
                if link.n_via as usize == MAX_VIA {
                    return Err(BackendError::Invalid(format!(
                        "{}: connection to lane '{}' passes through more than {MAX_VIA} internal lanes",
                        scenario.dir.display(),
                        net.lanes[to as usize].id
                    )));
                }
                link.via[link.n_via as usize] = v as u32;
                link.n_via += 1;
                // Follow the internal connection that continues toward the link's edge.
                next = internal_next
                    .get(&(v as u32))
                    .and_then(|outs| outs.iter().find(|o| o.0 == c.to_edge))
                    .and_then(|o| o.2);
            }
            by_lane[from as usize].push(link);
        }
        let mut links = Vec::new();
        for (l, ls) in by_lane.into_iter().enumerate() {
            lanes[l].links_start = links.len() as u32;
            links.extend(ls);
            lanes[l].links_end = links.len() as u32;
        }

        let yields = right_of_way(scenario, &mut links);

        let mut feeders_by: Vec<Vec<u32>> = vec![Vec::new(); lanes.len()];
        for (k, link) in links.iter().enumerate() {
            feeders_by[link.to_lane as usize].push(k as u32);
        }
        let mut feeders = Vec::new();
        for (l, fs) in feeders_by.into_iter().enumerate() {
            lanes[l].feeders_start = feeders.len() as u32;
            feeders.extend(fs);
            lanes[l].feeders_end = feeders.len() as u32;
        }

        let mut dets_by: Vec<Vec<u32>> = vec![Vec::new(); lanes.len()];
        let mut det_pos = Vec::with_capacity(scenario.detectors.len());
        for (i, d) in scenario.detectors.iter().enumerate() {
            let Some(lane) = lanes.get(d.lane_index) else {
                return Err(BackendError::Invalid(format!(
                    "{}: detector '{}' is on lane #{} ('{}'), which is not in the network",
                    scenario.dir.display(),
                    d.id,
                    d.lane_index,
                    d.lane
                )));
            };
            det_pos.push(d.pos.clamp(0.0, lane.length));
            dets_by[d.lane_index].push(i as u32);
        }
        let mut lane_dets = Vec::new();
        for (l, ds) in dets_by.into_iter().enumerate() {
            lanes[l].dets_start = lane_dets.len() as u32;
            lane_dets.extend(ds);
            lanes[l].dets_end = lane_dets.len() as u32;
        }

        let edge_lanes = net
            .edges
            .iter()
            .map(|e| e.lanes.iter().map(|&l| l as u32).collect())
            .collect();
        Ok(Network {
            lane_ids: net.lanes.iter().map(|l| l.id.clone()).collect(),
            lanes,
            links,
            lane_dets,
            det_pos,
            feeders,
            yields,
            edge_lanes,
        })
    }

    /// Outgoing links of a lane.
    #[inline]
    pub fn links_of(&self, lane: u32) -> std::ops::Range<usize> {
        let l = &self.lanes[lane as usize];
        l.links_start as usize..l.links_end as usize
    }

    /// Whether `lane` has a link to `edge`.
    #[inline]
    pub fn leads_to(&self, lane: u32, edge: u32) -> bool {
        self.links[self.links_of(lane)]
            .iter()
            .any(|k| k.to_edge == edge)
    }
}

/// Fills every link's yield list from its junction's `<request>` rows and
/// returns the flattened lists. A junction's request index k is the link
/// whose internal lane is the k-th of the junction's `intLanes` (for a link
/// with an internal junction that is its second internal lane, so each of
/// a link's internal lanes is tried). Links without a request, on networks
/// written without internal lanes, yield to nobody.
fn right_of_way(scenario: &Scenario, links: &mut [Link]) -> Vec<u32> {
    let net = &scenario.net;
    // Internal lane -> (junction, request index).
    let mut slot: HashMap<u32, (usize, u32)> = HashMap::new();
    for (j, junction) in net.junctions.iter().enumerate() {
        // Internal junctions list the foes' lanes of a waiting position, not links.
        if junction.kind == "internal" {
            continue;
        }
        for (k, id) in junction.int_lanes.iter().enumerate() {
            if let Some(l) = net.lane(id) {
                slot.insert(l as u32, (j, k as u32));
            }
        }
    }
    let link_slot: Vec<Option<(usize, u32)>> = links
        .iter()
        .map(|link| {
            link.via[..link.n_via as usize]
                .iter()
                .find_map(|v| slot.get(v).copied())
        })
        .collect();
    let by_slot: HashMap<(usize, u32), u32> = link_slot
        .iter()
        .enumerate()
        .filter_map(|(i, s)| s.map(|s| (s, i as u32)))
        .collect();
    let mut yields = Vec::new();
    for (i, link) in links.iter_mut().enumerate() {
        link.yields_start = yields.len() as u32;
        if let Some((j, k)) = link_slot[i] {
            if let Some(req) = net.junctions[j].requests.iter().find(|r| r.index == k) {
                link.waits_inside = req.cont && link.n_via >= 2 && link.tl != NONE;
                link.has_foes = req.foes.iter().any(|&b| b);
                for (foe, &bit) in req.response.iter().enumerate() {
                    if bit {
                        if let Some(&f) = by_slot.get(&(j, foe as u32)) {
                            yields.push(f);
                        }
                    }
                }
            }
        }
        link.yields_end = yields.len() as u32;
    }
    yields
}
