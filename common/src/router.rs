//! Fastest-route search on a [`Net`], as SUMO's router costs it, for trips
//! and flows given only by origin and destination.
//!
//! SUMO routes those at insertion (a trip gets a routing device). Its
//! router's graph: normal edges are nodes; edge A leads to edge B when a
//! connection goes from A to B, through the junction-internal edges of the
//! first such connection (the rightmost lane's). Leaving an edge costs its
//! effort plus the efforts of the internal edges driven through. An edge's
//! least effort is its minimum travel time: the length of its first lane
//! divided by that lane's speed limit (SUMO's `MSEdge::getMinimumTravelTime`
//! reads lane 0, even where lane 0 is a sidewalk), plus SUMO's time
//! penalties on an internal edge entered over a link that is neither
//! signalised nor major (the second part of a link split at an internal
//! junction is entered over such a link): `--weights.turnaround-penalty`
//! (5 s) where the link turns around, else `--weights.minor-penalty` (1.5 s).
//!
//! [`Router`] routes once, at load time, on those least efforts: the routes
//! SUMO's router gives on an empty network. The built-in engine routes trips
//! again at departure on the current travel times ([`RouteGraph`],
//! [`Search`]), as SUMO's routing device does.

use std::cmp::Ordering;
use std::collections::{BinaryHeap, HashMap};
use std::rc::Rc;

use crate::model::{Direction, EdgeFunction, Net};

/// SUMO's default `--weights.minor-penalty` in s.
pub const MINOR_PENALTY: f64 = 1.5;
/// SUMO's default `--weights.turnaround-penalty` in s.
pub const TURNAROUND_PENALTY: f64 = 5.0;

/// Marks "no predecessor" in a search.
const NO_EDGE: u32 = u32::MAX;

/// One way out of an edge: the next normal edge and the internal edges
/// driven through on the way (`RouteGraph::via[via_start..via_end]`).
#[derive(Debug, Clone, Copy)]
pub struct Successor {
    pub to: u32,
    pub via_start: u32,
    pub via_end: u32,
}

/// The router's graph and the edges' least efforts, indexed like
/// `Net::edges` (internal edges included: their efforts count too).
#[derive(Debug, Clone)]
pub struct RouteGraph {
    /// Per normal edge, where a passenger car can go next.
    pub succ: Vec<Vec<Successor>>,
    /// Internal edges of all successors, flattened.
    pub via: Vec<u32>,
    /// Per edge, the length of its first lane in m.
    pub length: Vec<f64>,
    /// Per edge, the speed limit of its first lane in m/s.
    pub speed: Vec<f64>,
    /// Per edge, SUMO's time penalty in s (internal edges of turnarounds
    /// and of minor links).
    pub penalty: Vec<f64>,
}

impl RouteGraph {
    pub fn new(net: &Net) -> Self {
        let n = net.edges.len();
        let lane0 = |e: usize| net.edges[e].lanes.first().map(|&l| &net.lanes[l]);
        let length: Vec<f64> = (0..n).map(|e| lane0(e).map_or(0.0, |l| l.length)).collect();
        let speed: Vec<f64> = (0..n)
            .map(|e| lane0(e).map_or(1.0, |l| l.speed.max(1e-3)))
            .collect();
        // An internal edge's penalty comes from the link its first lane is
        // entered over (SUMO: the first incoming lane's via link).
        let mut penalty = vec![0.0; n];
        let mut seen = vec![false; n];
        // Where an internal lane leads, toward which normal edge.
        let mut internal_next: HashMap<usize, Vec<(usize, Option<usize>)>> = HashMap::new();
        for c in &net.connections {
            if net.edges[c.from_edge].function == EdgeFunction::Internal {
                if let Some(&l) = net.edges[c.from_edge].lanes.get(c.from_lane as usize) {
                    internal_next.entry(l).or_default().push((c.to_edge, c.via));
                }
            }
            let Some(v) = c.via else { continue };
            let ie = net.lanes[v].edge;
            if net.edges[ie].lanes.first() == Some(&v) && !seen[ie] {
                seen[ie] = true;
                if c.tl.is_none() && !c.state.is_ascii_uppercase() {
                    penalty[ie] = if c.dir == Direction::Turn {
                        TURNAROUND_PENALTY
                    } else {
                        MINOR_PENALTY
                    };
                }
            }
        }
        let mut succ: Vec<Vec<Successor>> = vec![Vec::new(); n];
        let mut via = Vec::new();
        // SUMO takes the internal edges of the first connection from A to B
        // in lane order, whatever its lane allows; passenger cars may use
        // the pair when some connection between them is theirs.
        let mut order: Vec<usize> = (0..net.connections.len()).collect();
        order.sort_by_key(|&i| {
            let c = &net.connections[i];
            (c.from_edge, c.from_lane)
        });
        let mut first_via: HashMap<(usize, usize), (u32, u32)> = HashMap::new();
        for &i in &order {
            let c = &net.connections[i];
            let (a, b) = (&net.edges[c.from_edge], &net.edges[c.to_edge]);
            if a.function != EdgeFunction::Normal || b.function != EdgeFunction::Normal {
                continue;
            }
            let &mut (via_start, via_end) = first_via
                .entry((c.from_edge, c.to_edge))
                .or_insert_with(|| {
                    let start = via.len();
                    let mut next = c.via;
                    while let Some(v) = next {
                        let ie = net.lanes[v].edge as u32;
                        if via[start..].contains(&ie) {
                            break;
                        }
                        via.push(ie);
                        next = internal_next
                            .get(&v)
                            .and_then(|outs| outs.iter().find(|o| o.0 == c.to_edge))
                            .and_then(|o| o.1);
                    }
                    (start as u32, via.len() as u32)
                });
            let from_ok = a
                .lanes
                .get(c.from_lane as usize)
                .is_some_and(|&l| net.lanes[l].allows_passenger);
            let to_ok = b
                .lanes
                .get(c.to_lane as usize)
                .is_some_and(|&l| net.lanes[l].allows_passenger);
            let to = c.to_edge as u32;
            if from_ok && to_ok && !succ[c.from_edge].iter().any(|s| s.to == to) {
                succ[c.from_edge].push(Successor {
                    to,
                    via_start,
                    via_end,
                });
            }
        }
        RouteGraph {
            succ,
            via,
            length,
            speed,
            penalty,
        }
    }

    /// Edge `e`'s minimum travel time for a driver going `speed_factor`
    /// times the limit, at most `max_speed` (SUMO's `getMinimumTravelTime`).
    #[inline]
    pub fn min_travel_time(&self, e: usize, speed_factor: f64, max_speed: f64) -> f64 {
        let v = (self.speed[e] * speed_factor).min(max_speed).max(1e-3);
        self.length[e] / v + self.penalty[e]
    }

    /// Whether a vehicle can drive from edge `a` directly onto edge `b`.
    pub fn is_connected(&self, a: usize, b: usize) -> bool {
        self.succ[a].iter().any(|s| s.to as usize == b)
    }
}

/// A reusable fastest-path search (SUMO's Dijkstra router): scratch arrays
/// sized to the network, cleared lazily between searches.
#[derive(Debug, Clone)]
pub struct Search {
    dist: Vec<f64>,
    pred: Vec<u32>,
    /// Search number that last touched each edge; others are unvisited.
    stamp: Vec<u32>,
    round: u32,
    heap: BinaryHeap<Item>,
}

impl Search {
    pub fn new(graph: &RouteGraph) -> Self {
        let n = graph.length.len();
        Search {
            dist: vec![f64::INFINITY; n],
            pred: vec![NO_EDGE; n],
            stamp: vec![0; n],
            round: 0,
            heap: BinaryHeap::new(),
        }
    }

    /// Searches from `from` under `effort` (s per edge, internal edges
    /// included), stopping once `to` is settled (`None`: settle all).
    fn run(
        &mut self,
        graph: &RouteGraph,
        from: usize,
        to: Option<usize>,
        effort: &mut impl FnMut(usize) -> f64,
    ) {
        self.round = self.round.wrapping_add(1);
        if self.round == 0 {
            self.stamp.iter_mut().for_each(|s| *s = 0);
            self.round = 1;
        }
        let round = self.round;
        self.heap.clear();
        self.stamp[from] = round;
        self.dist[from] = 0.0;
        self.pred[from] = NO_EDGE;
        self.heap.push(Item(0.0, from as u32));
        while let Some(Item(d, e)) = self.heap.pop() {
            let e = e as usize;
            if d > self.dist[e] {
                continue;
            }
            if Some(e) == to {
                return;
            }
            let leave = d + effort(e);
            for s in &graph.succ[e] {
                let mut nd = leave;
                for &v in &graph.via[s.via_start as usize..s.via_end as usize] {
                    nd += effort(v as usize);
                }
                let next = s.to as usize;
                let fresh = self.stamp[next] != round;
                // Ties go to the lower edge index so routes do not depend on heap order.
                if fresh
                    || nd < self.dist[next]
                    || (nd == self.dist[next]
                        && self.pred[next] != NO_EDGE
                        && e < self.pred[next] as usize)
                {
                    self.stamp[next] = round;
                    self.dist[next] = nd;
                    self.pred[next] = e as u32;
                    self.heap.push(Item(nd, next as u32));
                }
            }
        }
    }

    /// The fastest route through `stops` in order (origin, vias...,
    /// destination) under `effort`, appended to `out` as edge indices
    /// (origin and destination included). On failure, returns the leg
    /// `(a, b)` that has no route and leaves `out` as it was.
    pub fn route_via(
        &mut self,
        graph: &RouteGraph,
        stops: &[usize],
        mut effort: impl FnMut(usize) -> f64,
        out: &mut Vec<u32>,
    ) -> Result<(), (usize, usize)> {
        let start = out.len();
        out.push(stops[0] as u32);
        for leg in stops.windows(2) {
            let (a, b) = (leg[0], leg[1]);
            if a == b {
                continue;
            }
            self.run(graph, a, Some(b), &mut effort);
            if self.stamp[b] != self.round {
                out.truncate(start);
                return Err((a, b));
            }
            let at = out.len();
            let mut e = b;
            while e != a {
                out.push(e as u32);
                e = self.pred[e] as usize;
            }
            out[at..].reverse();
        }
        Ok(())
    }
}

/// Routes on one network at load time, on the edges' least efforts. Keeps
/// one shortest-path tree per origin edge, as real demand has many trips
/// from few origins.
pub struct Router<'a> {
    net: &'a Net,
    graph: RouteGraph,
    search: Search,
    /// Predecessor of every edge in the shortest-path tree from an origin.
    trees: HashMap<usize, Rc<Vec<u32>>>,
}

impl<'a> Router<'a> {
    pub fn new(net: &'a Net) -> Self {
        let graph = RouteGraph::new(net);
        let search = Search::new(&graph);
        Router {
            net,
            graph,
            search,
            trees: HashMap::new(),
        }
    }

    /// Whether a vehicle can drive from edge `a` directly onto edge `b`.
    pub fn is_connected(&self, a: usize, b: usize) -> bool {
        self.graph.is_connected(a, b)
    }

    /// The fastest route from `from` to `to` as edge indices, both included;
    /// `None` when `to` cannot be reached.
    pub fn route(&mut self, from: usize, to: usize) -> Option<Vec<usize>> {
        if from == to {
            return Some(vec![from]);
        }
        let tree = self.tree(from);
        let mut path = vec![to];
        let mut at = to;
        while at != from {
            let p = tree[at];
            if p == NO_EDGE {
                return None;
            }
            at = p as usize;
            path.push(at);
        }
        path.reverse();
        Some(path)
    }

    /// A route through `stops` in order (origin, vias..., destination).
    /// On failure, returns the leg `(a, b)` that has no route.
    pub fn route_via(&mut self, stops: &[usize]) -> Result<Vec<usize>, (usize, usize)> {
        let mut route = vec![stops[0]];
        for leg in stops.windows(2) {
            let part = self.route(leg[0], leg[1]).ok_or((leg[0], leg[1]))?;
            route.extend_from_slice(&part[1..]);
        }
        Ok(route)
    }

    fn tree(&mut self, from: usize) -> Rc<Vec<u32>> {
        if let Some(t) = self.trees.get(&from) {
            return t.clone();
        }
        let g = &self.graph;
        self.search.run(g, from, None, &mut |e| {
            g.min_travel_time(e, 1.0, f64::INFINITY)
        });
        let round = self.search.round;
        let tree: Vec<u32> = (0..self.net.edges.len())
            .map(|e| {
                if self.search.stamp[e] == round {
                    self.search.pred[e]
                } else {
                    NO_EDGE
                }
            })
            .collect();
        let tree = Rc::new(tree);
        self.trees.insert(from, tree.clone());
        tree
    }
}

/// A heap entry ordered so that `BinaryHeap` pops the smallest distance
/// (ties: the lower edge index).
#[derive(Debug, Clone, Copy)]
struct Item(f64, u32);

impl PartialEq for Item {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Item {}
impl PartialOrd for Item {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Item {
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .0
            .total_cmp(&self.0)
            .then_with(|| other.1.cmp(&self.1))
    }
}
