//! The scenario model: SUMO's nouns (net, edge, lane, junction, connection,
//! traffic light, phase, vehicle type, route, flow, detector) with SUMO's
//! meanings. The readers in `sumo` fill it from SUMO files; both simulation
//! backends and the learner read it. Indices into the `Vec`s are the stable
//! handles used everywhere else (no string lookups on hot paths).

use std::collections::HashMap;
use std::path::PathBuf;

use serde::{Deserialize, Serialize};

/// A road network, as read from one `*.net.xml`.
#[derive(Debug, Clone, Default)]
pub struct Net {
    pub edges: Vec<Edge>,
    pub lanes: Vec<Lane>,
    pub junctions: Vec<Junction>,
    /// Every `<connection>` of the file, internal ones (from an internal lane) included.
    pub connections: Vec<Connection>,
    pub tl_logics: Vec<TlLogic>,
    pub edge_index: HashMap<String, usize>,
    pub lane_index: HashMap<String, usize>,
    pub junction_index: HashMap<String, usize>,
    /// What the network holds that SUMO runs and the built-in engine does
    /// not model (rail crossings, ...). See [`Scenario::unmodelled`].
    pub unmodelled: Vec<crate::error::ScenarioError>,
}

impl Net {
    /// Lane `lane` of edge `edge` (a connection's from/to lane), when it is
    /// a lane of a normal edge that passenger cars may use: where generated
    /// detectors (induction loops and lane areas) go.
    pub fn passenger_road_lane(&self, edge: usize, lane: u32) -> Option<usize> {
        let e = &self.edges[edge];
        let l = *e.lanes.get(lane as usize)?;
        (e.function == EdgeFunction::Normal && self.lanes[l].allows_passenger).then_some(l)
    }

    pub fn edge(&self, id: &str) -> Option<usize> {
        self.edge_index.get(id).copied()
    }
    pub fn lane(&self, id: &str) -> Option<usize> {
        self.lane_index.get(id).copied()
    }
    pub fn tl_logic(&self, id: &str) -> Option<usize> {
        self.tl_logics.iter().position(|t| t.id == id)
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EdgeFunction {
    /// A road (no `function` attribute).
    Normal,
    /// A junction-internal edge (`function="internal"`, id starting with ':').
    Internal,
    /// `connector`, `walkingarea`, `crossing`: kept so lane ids resolve, never driven.
    Other,
}

#[derive(Debug, Clone)]
pub struct Edge {
    pub id: String,
    /// Junction ids at both ends; `None` for internal edges.
    pub from: Option<String>,
    pub to: Option<String>,
    pub function: EdgeFunction,
    pub priority: i32,
    /// Indices into `Net::lanes`, ordered by SUMO lane index (0 = rightmost).
    pub lanes: Vec<usize>,
}

#[derive(Debug, Clone)]
pub struct Lane {
    pub id: String,
    /// Index into `Net::edges`.
    pub edge: usize,
    /// SUMO's lane index within its edge (0 = rightmost).
    pub index: u32,
    /// Speed limit in m/s.
    pub speed: f64,
    /// Length in m.
    pub length: f64,
    /// Whether passenger cars may use this lane (from `allow`/`disallow`).
    pub allows_passenger: bool,
    /// SUMO's `acceleration="1"`: an on-ramp's acceleration lane, whose
    /// vehicles do not ask the main flow to slow down much to let them in
    /// (`MSLCM_LC2013::informFollower`).
    pub acceleration: bool,
    /// The lane's shape as read from the file (x, y) pairs; used for drawing and detector placement.
    pub shape: Vec<(f64, f64)>,
}

#[derive(Debug, Clone)]
pub struct Junction {
    pub id: String,
    /// SUMO's junction type: `traffic_light`, `priority`, `right_before_left`, `dead_end`, `internal`, ...
    pub kind: String,
    pub x: f64,
    pub y: f64,
    /// Ids of incoming (normal) lanes, in the file's order (defines request indices).
    pub inc_lanes: Vec<String>,
    /// Ids of internal lanes, in the file's order.
    pub int_lanes: Vec<String>,
    /// `<request>` rows, indexed by link index within the junction.
    pub requests: Vec<Request>,
}

/// One `<request>` of a junction: which other links this link must yield to.
#[derive(Debug, Clone)]
pub struct Request {
    pub index: u32,
    /// `response` bits, with character k (from the right) meaning "yield to link k".
    pub response: Vec<bool>,
    /// `foes` bits, same orientation.
    pub foes: Vec<bool>,
    /// `cont="1"`: the link has an internal junction (waiting position inside the junction).
    pub cont: bool,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Direction {
    Straight,
    Left,
    Right,
    PartLeft,
    PartRight,
    Turn,
    Invalid,
}

#[derive(Debug, Clone)]
pub struct Connection {
    /// Indices into `Net::edges` / lane index within the edge.
    pub from_edge: usize,
    pub from_lane: u32,
    pub to_edge: usize,
    pub to_lane: u32,
    /// The internal lane (index into `Net::lanes`) a vehicle drives through, if any.
    pub via: Option<usize>,
    /// Index into `Net::tl_logics` of the controlling traffic light.
    pub tl: Option<usize>,
    /// Position in the controlling traffic light's state string.
    pub link_index: Option<u32>,
    pub dir: Direction,
    /// SUMO's link state letter for uncontrolled links (`M` major, `m` minor, `=` allway stop, `s` stop, `w` wait, `o`/`O` off).
    pub state: char,
}

/// A traffic-light program (`<tlLogic>`).
#[derive(Debug, Clone)]
pub struct TlLogic {
    pub id: String,
    pub program_id: String,
    /// `static`, `actuated`, `delay_based`, ...
    pub kind: String,
    pub offset: f64,
    pub phases: Vec<Phase>,
    /// The program's `<param key value>` children (an actuated program's
    /// `max-gap`, `detector-gap`, ...).
    pub params: Vec<(String, String)>,
    /// Why the built-in engine cannot run this program as SUMO does (a type
    /// other than `static`, phases with `next`, conditions); SUMO runs it,
    /// and the SUMO backend's phase control replaces it when it controls
    /// the light.
    pub unmodelled: Option<crate::error::ScenarioError>,
}

#[derive(Debug, Clone)]
pub struct Phase {
    /// Duration in s.
    pub duration: f64,
    /// One letter per link index: `G`, `g`, `y`, `r`, `s`, `u`, `o`, `O`.
    pub state: String,
    /// `minDur` and `maxDur` in s, for actuated programs (absent: the
    /// `duration`, so that the phase is not actuated).
    pub min_dur: Option<f64>,
    pub max_dur: Option<f64>,
}

impl Phase {
    /// Phases greenwave adjusts: longer than 2 s, showing at least one green
    /// and no yellow. Inter-phases (yellow, all-red, and the yellow phases
    /// of real-city programs that keep some links green) keep their duration.
    pub fn is_controlled(&self) -> bool {
        self.duration > 2.0
            && self.state.chars().any(|c| c == 'G' || c == 'g')
            && !self.state.chars().any(|c| c == 'y' || c == 'Y')
    }
}

/// A vehicle type (`<vType>`), with SUMO's defaults for passenger cars.
#[derive(Debug, Clone, PartialEq)]
pub struct VType {
    pub id: String,
    pub accel: f64,
    pub decel: f64,
    pub sigma: f64,
    pub tau: f64,
    pub length: f64,
    pub min_gap: f64,
    pub max_speed: f64,
    /// Mean of the speed factor (SUMO's `speedFactor`; default 1.0).
    pub speed_factor: f64,
    /// Deviation of the speed factor (SUMO's `speedDev`; default 0.1).
    pub speed_dev: f64,
}

impl Default for VType {
    fn default() -> Self {
        VType {
            id: "DEFAULT_VEHTYPE".into(),
            accel: 2.6,
            decel: 4.5,
            sigma: 0.5,
            tau: 1.0,
            length: 5.0,
            min_gap: 2.5,
            max_speed: 55.55,
            speed_factor: 1.0,
            speed_dev: 0.1,
        }
    }
}

/// How a flow spreads its vehicles over [begin, end).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FlowRate {
    VehsPerHour(f64),
    Period(f64),
    /// Probability of one insertion per second.
    Probability(f64),
    /// SUMO's `period="exp(rate)"`: exponentially distributed headways with
    /// `rate` vehicles per second (a Poisson process).
    Exponential(f64),
    /// Total number, spread evenly.
    Number(u64),
}

/// Where on its first lane a vehicle starts (SUMO's `departLane`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DepartLane {
    /// A given lane index.
    Index(u32),
    /// SUMO's `best`, `free`, `random`, `allowed`, `first`: greenwave picks the best lane for the route.
    Best,
}

/// SUMO's `departSpeed`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DepartSpeed {
    Value(f64),
    /// `max`, `desired`, `speedLimit`, `last`.
    Max,
    /// `avg` (SUMO's default): the mean speed of the vehicles on the depart
    /// lane, or the lane's limit when it is empty; never above what is safe.
    Avg,
    /// Default: 0.
    Zero,
}

/// One source of vehicles: a single `<vehicle>`/`<trip>` or a `<flow>`.
#[derive(Debug, Clone)]
pub struct DemandItem {
    pub id: String,
    /// Index into `Demand::vtypes` (with a `vtype_mix`, its first member).
    pub vtype: usize,
    /// A `<vTypeDistribution>` with several members: (index into
    /// `Demand::vtypes`, probability), the probabilities summing to 1; each
    /// vehicle draws its type ([`DemandItem::vtype_of`]). Empty: every
    /// vehicle is of `vtype`.
    pub vtype_mix: Vec<(usize, f64)>,
    /// The route as edge indices (trips: the fastest route on an empty
    /// network, see [`crate::router`]; with a `route_mix`, its first member).
    pub route: Vec<usize>,
    /// A `<routeDistribution>` with several routes: (route, probability),
    /// the probabilities summing to 1; each vehicle draws its route
    /// ([`DemandItem::route_of`]). Empty: every vehicle takes `route`.
    pub route_mix: Vec<(Vec<usize>, f64)>,
    /// A trip's stops as edge indices: origin, vias..., destination; empty
    /// for an item with an explicit route. SUMO routes trips again when
    /// they depart, on the travel times of the moment; so does the
    /// built-in engine.
    pub trip_stops: Vec<usize>,
    pub kind: DemandKind,
    pub depart_lane: DepartLane,
    pub depart_speed: DepartSpeed,
    /// SUMO's `departPos` as metres from the lane start (default 0; `base`),
    /// when `depart_pos_mode` is [`DepartPosMode::Given`].
    pub depart_pos: f64,
    /// How the position is found: given, or one of SUMO's procedures.
    pub depart_pos_mode: DepartPosMode,
}

/// SUMO's `departPos` procedures (`MSLane::insertVehicle`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DepartPosMode {
    /// A number, or `base` (the lane start): `DemandItem::depart_pos`.
    #[default]
    Given,
    /// `random`: a uniform position on the lane, drawn at every attempt.
    Random,
    /// `free`: behind the lane's last vehicle, else the first gap along the
    /// lane that fits the vehicle with the secure gaps on both sides.
    Free,
    /// `random_free`: ten random positions, then as `free`.
    RandomFree,
    /// `last`: behind the lane's last vehicle at a secure gap, or at the
    /// lane's end when the lane is empty.
    Last,
}

#[derive(Debug, Clone, PartialEq)]
pub enum DemandKind {
    Vehicle {
        depart: f64,
    },
    Flow {
        begin: f64,
        end: f64,
        rate: FlowRate,
    },
}

/// The demand, as read from the route files.
#[derive(Debug, Clone, Default)]
pub struct Demand {
    pub vtypes: Vec<VType>,
    pub items: Vec<DemandItem>,
    /// What the route files (and the demand in additional files) hold that
    /// SUMO runs and the built-in engine does not model; the items it
    /// concerns are left out of `items`. See [`Scenario::unmodelled`].
    pub unmodelled: Vec<crate::error::ScenarioError>,
}

impl DemandItem {
    /// The vehicle type of vehicle `vehicle` (its SUMO id) in a run with
    /// `seed`: `vtype`, or a draw from `vtype_mix` that depends on the seed
    /// and the id only, so that it does not change with the order in which
    /// vehicles are inserted.
    pub fn vtype_of(&self, vehicle: &str, seed: u64) -> usize {
        if self.vtype_mix.is_empty() {
            return self.vtype;
        }
        let k = pick(self.vtype_mix.iter().map(|m| m.1), draw(vehicle, seed, 1));
        self.vtype_mix[k].0
    }

    /// The route of vehicle `vehicle` in a run with `seed`: `route`, or a
    /// draw from `route_mix` (on the seed and the id only, like
    /// [`DemandItem::vtype_of`], from a draw of its own).
    pub fn route_of(&self, vehicle: &str, seed: u64) -> &[usize] {
        if self.route_mix.is_empty() {
            return &self.route;
        }
        let k = pick(self.route_mix.iter().map(|m| m.1), draw(vehicle, seed, 2));
        &self.route_mix[k].0
    }
}

/// A uniform number in [0, 1) from a vehicle id, a seed and which draw it
/// is: FNV-1a over the id, mixed with both by splitmix64's finaliser.
fn draw(vehicle: &str, seed: u64, which: u64) -> f64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in vehicle.bytes() {
        h = (h ^ b as u64).wrapping_mul(0x0100_0000_01b3);
    }
    let mut z =
        h ^ seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ which.wrapping_mul(0xD6E8_FEB8_6659_FD93);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 53) as f64
}

/// The member that `u` in [0, 1) falls on, members weighted by `probs` (summing to 1).
fn pick(probs: impl Iterator<Item = f64>, u: f64) -> usize {
    let mut acc = 0.0;
    let mut last = 0;
    for (k, p) in probs.enumerate() {
        acc += p;
        last = k;
        if u < acc {
            return k;
        }
    }
    last
}

/// One vehicle to insert, after flows are expanded for a seed.
#[derive(Debug, Clone, PartialEq)]
pub struct Departure {
    /// SUMO's vehicle id (`flowid.k` for flows).
    pub id: String,
    /// Intended departure time in s.
    pub depart: f64,
    /// Index into `Demand::items`.
    pub item: usize,
}

/// An induction loop (E1 detector) from an additional file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Detector {
    pub id: String,
    /// The lane id, as in the file.
    pub lane: String,
    /// Index into `Net::lanes`.
    pub lane_index: usize,
    /// Position along the lane in m (negative values in the file are resolved from the lane end).
    pub pos: f64,
}

/// Which side of a traffic light's junction a lane-area detector watches.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub enum LaneSide {
    /// The lane is the from-lane of a link the traffic light controls.
    Incoming,
    /// The lane is the to-lane of such a link.
    Outgoing,
}

/// One traffic light a lane-area detector's lane leads into or out of.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub struct DetectorRole {
    /// Index into `Net::tl_logics`.
    pub tl: usize,
    pub side: LaneSide,
}

/// A lane-area detector (SUMO's E2, `<laneAreaDetector>`) on one lane.
///
/// It covers the lane from `start` to `end` (m from the lane start); what it measures is
/// defined in [`crate::measures::LaneAreaCollector`]. The thresholds are
/// SUMO's and keep SUMO's defaults when a file leaves them out, so that both
/// backends measure a detector the same way.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LaneAreaDetector {
    pub id: String,
    /// The lane id, as in the file.
    pub lane: String,
    /// Index into `Net::lanes`.
    pub lane_index: usize,
    /// Start position along the lane in m (SUMO's `pos`, resolved: 0 ≤ start < end).
    pub start: f64,
    /// End position along the lane in m (SUMO's `endPos`, resolved: end ≤ lane length).
    pub end: f64,
    /// SUMO's aggregation period (`period`, formerly `freq`) in s; `None`
    /// when the file gives none (SUMO then aggregates over the whole run).
    /// It only shapes SUMO's file output and interval getters.
    pub period: Option<f64>,
    /// `speedThreshold` in m/s: a vehicle slower than this is halting.
    pub speed_threshold: f64,
    /// `timeThreshold` in s: a vehicle halting for longer than this is jammed.
    pub time_threshold: f64,
    /// `jamThreshold` in m. Kept to be written back to SUMO; see
    /// [`crate::measures::LaneAreaCollector`] for why it never splits a jam.
    pub jam_threshold: f64,
    /// The traffic lights whose links start (incoming) or end (outgoing) on
    /// the lane, every traffic light of the net, ordered by (tl, side). On a
    /// detector that [`extends`](Self::extends) another lane: that lane's
    /// incoming roles.
    pub roles: Vec<DetectorRole>,
    /// For a detector that continues an incoming lane's queue upstream
    /// (generated where that lane is shorter than the detectors' reach,
    /// [`crate::lane_area::generate_lane_area_detectors`]): the lane (index
    /// into `Net::lanes`) whose queue it adds to, as one SUMO E2 spanning
    /// several lanes would. `None` for every other detector.
    #[serde(default)]
    pub extends: Option<usize>,
}

impl LaneAreaDetector {
    /// Covered length in m.
    pub fn length(&self) -> f64 {
        self.end - self.start
    }

    /// The lane whose queue the detector measures: its own, or the one it
    /// [`extends`](Self::extends).
    pub fn queue_lane(&self) -> usize {
        self.extends.unwrap_or(self.lane_index)
    }

    /// Whether the detector's lane is on `side` of traffic light `tl`.
    pub fn has_role(&self, tl: usize, side: LaneSide) -> bool {
        self.roles.contains(&DetectorRole { tl, side })
    }
}

/// SUMO's default `speedThreshold` for lane-area detectors: 5 km/h in m/s,
/// computed in single precision as `NLHandler::addE2Detector` does
/// (`5.0f / 3.6f`), so that the value is SUMO's to the last bit.
pub const SUMO_E2_SPEED_THRESHOLD: f64 = (5.0f32 / 3.6f32) as f64;
/// SUMO's default `timeThreshold` for lane-area detectors, in s.
pub const SUMO_E2_TIME_THRESHOLD: f64 = 1.0;
/// SUMO's default `jamThreshold` for lane-area detectors, in m.
pub const SUMO_E2_JAM_THRESHOLD: f64 = 10.0;

/// `scenario.toml`: what SUMO's files do not say. Every field has a default so
/// that a plain SUMO folder is a scenario.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ScenarioConfig {
    pub name: String,
    /// Simulation begin time in s.
    pub begin: f64,
    /// Simulation end time in s.
    pub end: f64,
    /// Simulation step length in s.
    pub step_length: f64,
    /// Episode step (one transition) in simulated s.
    pub episode_step: f64,
    /// Traffic-light ids greenwave controls; empty means all.
    pub controlled: Vec<String>,
    /// Network file, relative to the scenario folder (found when empty).
    pub net_file: String,
    /// Route files, relative to the scenario folder (found when empty).
    pub route_files: Vec<String>,
    /// Additional files with detectors (found when empty; generated when none exist).
    pub additional_files: Vec<String>,
    /// SUMO's `--time-to-teleport` in s (0 or negative: never); none leaves
    /// SUMO's default, [`SUMO_DEFAULT_TIME_TO_TELEPORT`]. The built-in
    /// engine follows the same rule ([`ScenarioConfig::teleport_after`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub time_to_teleport: Option<f64>,
    /// The `phases` mode's timing, in s; `None` keeps
    /// [`crate::phases::program::PhaseTiming::default`]'s (see [`ScenarioConfig::phase_timing`]).
    pub decision_interval: Option<f64>,
    pub min_green: Option<f64>,
    pub max_green: Option<f64>,
    pub max_red: Option<f64>,
    /// The `.sumocfg`'s other options that change how SUMO simulates
    /// (`xml-validation`, `ignore-route-errors`, `default.*`, `tls.*`, ...),
    /// as (name, value), passed on to every SUMO run of the scenario; file
    /// values are resolved against the `.sumocfg`'s folder. Not part of
    /// `scenario.toml`.
    #[serde(skip)]
    pub sumo_options: Vec<(String, String)>,
}

/// SUMO's own `--time-to-teleport` when nothing sets it: a vehicle that has
/// stood this long at the front of its lane is moved ahead along its route.
pub const SUMO_DEFAULT_TIME_TO_TELEPORT: f64 = 300.0;

impl ScenarioConfig {
    /// After how many seconds of standing at the front of its lane a vehicle
    /// is teleported, as SUMO runs the scenario: `time_to_teleport` when
    /// given, else SUMO's default; `None` when that is 0 or negative (SUMO's
    /// way of turning teleporting off).
    pub fn teleport_after(&self) -> Option<f64> {
        let t = self
            .time_to_teleport
            .unwrap_or(SUMO_DEFAULT_TIME_TO_TELEPORT);
        (t > 0.0).then_some(t)
    }

    /// The `phases` mode's timing: the settings given, defaults for the rest.
    pub fn phase_timing(&self) -> crate::phases::program::PhaseTiming {
        let d = crate::phases::program::PhaseTiming::default();
        crate::phases::program::PhaseTiming {
            decision_interval: self.decision_interval.unwrap_or(d.decision_interval),
            min_green: self.min_green.unwrap_or(d.min_green),
            max_green: self.max_green.unwrap_or(d.max_green),
            max_red: self.max_red.unwrap_or(d.max_red),
        }
    }
}

impl Default for ScenarioConfig {
    fn default() -> Self {
        ScenarioConfig {
            name: String::new(),
            begin: 0.0,
            end: 3600.0,
            step_length: 0.75,
            episode_step: 120.0,
            controlled: Vec::new(),
            net_file: String::new(),
            route_files: Vec::new(),
            additional_files: Vec::new(),
            time_to_teleport: None,
            decision_interval: None,
            min_green: None,
            max_green: None,
            max_red: None,
            sumo_options: Vec::new(),
        }
    }
}

/// A whole scenario: a folder of SUMO files, read.
#[derive(Debug, Clone)]
pub struct Scenario {
    pub config: ScenarioConfig,
    /// The folder the files were read from.
    pub dir: PathBuf,
    pub net: Net,
    pub demand: Demand,
    pub detectors: Vec<Detector>,
    /// Lane-area detectors (E2), read from the additional files or generated
    /// ([`crate::lane_area::generate_lane_area_detectors`]); the `phases`
    /// mode observes these, the paper's state does not.
    pub lane_area_detectors: Vec<LaneAreaDetector>,
    /// Indices into `Net::tl_logics` that greenwave controls, in a stable order
    /// (the order of the action vector's junction groups).
    pub controlled_tls: Vec<usize>,
    /// Constructs of the scenario's files that SUMO runs and the built-in
    /// engine does not model (persons, vehicles with stops, rail, actuated
    /// programs, ...), each naming its file, line and element. The SUMO
    /// backend runs the scenario as it is; the built-in engine refuses it
    /// while this is not empty, rather than simulate something different.
    pub unmodelled: Vec<crate::error::ScenarioError>,
}
