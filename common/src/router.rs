//! Shortest-travel-time routing on a [`Net`], for trips and flows given only
//! by origin and destination (SUMO routes those at insertion with its
//! default router; greenwave routes them once, at load time, on the empty
//! network, which is what SUMO's router sees without rerouting).
//!
//! The graph: normal edges are nodes; edge A leads to edge B when some
//! connection goes from a passenger lane of A to a passenger lane of B.
//! An edge costs its length divided by its speed limit.

use std::cmp::Ordering;
use std::collections::{BinaryHeap, HashMap};
use std::rc::Rc;

use crate::model::{EdgeFunction, Net};

/// Routes on one network. Keeps one shortest-path tree per origin edge, as
/// real demand has many trips from few origins.
pub struct Router<'a> {
    net: &'a Net,
    /// Successor edges of each edge, as the graph above defines them.
    succ: Vec<Vec<usize>>,
    /// Free-flow travel time of each edge in s.
    cost: Vec<f64>,
    /// Predecessor of every edge in the shortest-path tree from an origin.
    trees: HashMap<usize, Rc<Vec<Option<usize>>>>,
}

impl<'a> Router<'a> {
    pub fn new(net: &'a Net) -> Self {
        let mut succ = vec![Vec::new(); net.edges.len()];
        for c in &net.connections {
            let (a, b) = (&net.edges[c.from_edge], &net.edges[c.to_edge]);
            if a.function != EdgeFunction::Normal || b.function != EdgeFunction::Normal {
                continue;
            }
            let from_ok = a
                .lanes
                .get(c.from_lane as usize)
                .is_some_and(|&l| net.lanes[l].allows_passenger);
            let to_ok = b
                .lanes
                .get(c.to_lane as usize)
                .is_some_and(|&l| net.lanes[l].allows_passenger);
            if from_ok && to_ok && !succ[c.from_edge].contains(&c.to_edge) {
                succ[c.from_edge].push(c.to_edge);
            }
        }
        let cost = net
            .edges
            .iter()
            .map(|e| {
                let lanes = e.lanes.iter().map(|&l| &net.lanes[l]);
                let length = lanes.clone().map(|l| l.length).fold(0.0, f64::max);
                let speed = lanes
                    .clone()
                    .filter(|l| l.allows_passenger)
                    .map(|l| l.speed)
                    .fold(0.0, f64::max);
                let speed = if speed > 0.0 {
                    speed
                } else {
                    lanes.map(|l| l.speed).fold(0.0, f64::max).max(1e-3)
                };
                length / speed
            })
            .collect();
        Router {
            net,
            succ,
            cost,
            trees: HashMap::new(),
        }
    }

    /// Whether a vehicle can drive from edge `a` directly onto edge `b`.
    pub fn is_connected(&self, a: usize, b: usize) -> bool {
        self.succ[a].contains(&b)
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
            at = tree[at]?;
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

    fn tree(&mut self, from: usize) -> Rc<Vec<Option<usize>>> {
        if let Some(t) = self.trees.get(&from) {
            return t.clone();
        }
        let n = self.net.edges.len();
        let mut dist = vec![f64::INFINITY; n];
        let mut pred = vec![None; n];
        let mut heap = BinaryHeap::new();
        dist[from] = 0.0;
        heap.push(Item(0.0, from));
        while let Some(Item(d, e)) = heap.pop() {
            if d > dist[e] {
                continue;
            }
            for &next in &self.succ[e] {
                let nd = d + self.cost[next];
                // Ties go to the lower edge index so routes do not depend on heap order.
                if nd < dist[next] || (nd == dist[next] && pred[next].is_some_and(|p| e < p)) {
                    dist[next] = nd;
                    pred[next] = Some(e);
                    heap.push(Item(nd, next));
                }
            }
        }
        let tree = Rc::new(pred);
        self.trees.insert(from, tree.clone());
        tree
    }
}

/// A heap entry ordered so that `BinaryHeap` pops the smallest distance.
struct Item(f64, usize);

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
