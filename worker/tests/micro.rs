//! Behaviour of the built-in engine `micro`: determinism, conservation of
//! vehicles, signal obedience, no overlaps, and the identity of "own phase
//! durations" with no intervention. Synthetic nets are built here; the
//! shipped scenarios are used when they are present.

use std::collections::{HashMap, HashSet};
use std::path::{Path, PathBuf};

use common::measures::DetectorInterval;
use common::model::*;
use common::splits::adjustment::PhaseLayout;
use worker::backend::Simulation;
use worker::micro::MicroSim;

/// Builder of small networks in the model's terms.
struct NetBuilder {
    net: Net,
}

impl NetBuilder {
    fn new() -> Self {
        NetBuilder {
            net: Net::default(),
        }
    }

    fn edge(&mut self, id: &str, function: EdgeFunction, lanes: &[(f64, f64)]) -> usize {
        let e = self.net.edges.len();
        let mut ids = Vec::new();
        for (i, &(length, speed)) in lanes.iter().enumerate() {
            let l = self.net.lanes.len();
            let lane_id = format!("{id}_{i}");
            self.net.lane_index.insert(lane_id.clone(), l);
            self.net.lanes.push(Lane {
                id: lane_id,
                edge: e,
                index: i as u32,
                speed,
                length,
                allows_passenger: true,
                acceleration: false,
                shape: vec![],
            });
            ids.push(l);
        }
        self.net.edge_index.insert(id.into(), e);
        self.net.edges.push(Edge {
            id: id.into(),
            from: None,
            to: None,
            function,
            priority: 1,
            lanes: ids,
        });
        e
    }

    /// A connection through its own internal lane, controlled by `tl`.
    fn connect(
        &mut self,
        from: (usize, u32),
        to: (usize, u32),
        tl: Option<(usize, u32)>,
        internal_len: f64,
        speed: f64,
    ) {
        self.connect_via(from, to, tl, &[internal_len], speed);
    }

    /// A connection through a chain of internal lanes (`:C_k`, `:C_k_1`,
    /// ...) of the given lengths, controlled by `tl`.
    fn connect_via(
        &mut self,
        from: (usize, u32),
        to: (usize, u32),
        tl: Option<(usize, u32)>,
        internal_lens: &[f64],
        speed: f64,
    ) {
        let k = self.net.connections.len();
        let vias: Vec<usize> = internal_lens
            .iter()
            .enumerate()
            .map(|(i, &len)| {
                let id = if i == 0 {
                    format!(":C_{k}")
                } else {
                    format!(":C_{k}_{i}")
                };
                self.edge(&id, EdgeFunction::Internal, &[(len, speed)])
            })
            .collect();
        let lane_of = |b: &Self, e: usize| b.net.edges[e].lanes[0];
        self.net.connections.push(Connection {
            from_edge: from.0,
            from_lane: from.1,
            to_edge: to.0,
            to_lane: to.1,
            via: Some(lane_of(self, vias[0])),
            tl: tl.map(|t| t.0),
            link_index: tl.map(|t| t.1),
            dir: Direction::Straight,
            state: 'o',
        });
        for (i, &e) in vias.iter().enumerate() {
            let next = vias.get(i + 1).map(|&n| lane_of(self, n));
            self.net.connections.push(Connection {
                from_edge: e,
                from_lane: 0,
                to_edge: to.0,
                to_lane: to.1,
                via: next,
                tl: None,
                link_index: None,
                dir: Direction::Straight,
                state: 'M',
            });
        }
    }
}

/// A half-hour flow of the default type at the lane's maximum speed (the
/// departures themselves come from `poisson_departures`).
fn flow_item(id: &str, route: Vec<usize>, depart_lane: DepartLane) -> DemandItem {
    DemandItem {
        id: id.into(),
        vtype: 0,
        route,
        trip_stops: Vec::new(),
        kind: DemandKind::Flow {
            begin: 0.0,
            end: 1800.0,
            rate: FlowRate::VehsPerHour(1.0),
        },
        depart_lane,
        depart_speed: DepartSpeed::Max,
        depart_pos: 0.0,
        vtype_mix: Vec::new(),
        route_mix: Vec::new(),
        depart_pos_mode: common::model::DepartPosMode::Given,
    }
}

/// A T junction: a two-lane main road `in` → `out` (lane-keeping), a right
/// turn from `in` lane 0 to `down`, and a one-lane side road `north` → `out`,
/// under a four-phase signal. `flows` gives vehicles per hour of
/// (in→out best lane, in→down entering on lane 1, north→out).
fn t_junction(flows: (f64, f64, f64), seed: u64) -> (Scenario, Vec<Departure>) {
    let mut b = NetBuilder::new();
    let speed = 13.89;
    let inn = b.edge(
        "in",
        EdgeFunction::Normal,
        &[(300.0, speed), (300.0, speed)],
    );
    let out = b.edge(
        "out",
        EdgeFunction::Normal,
        &[(250.0, speed), (250.0, speed)],
    );
    let down = b.edge("down", EdgeFunction::Normal, &[(150.0, speed)]);
    let north = b.edge("north", EdgeFunction::Normal, &[(200.0, speed)]);
    b.net.tl_logics.push(TlLogic {
        id: "C".into(),
        program_id: "0".into(),
        kind: "static".into(),
        offset: 0.0,
        phases: vec![
            Phase {
                duration: 31.0,
                state: "GGGr".into(),
                min_dur: None,
                max_dur: None,
            },
            Phase {
                duration: 4.0,
                state: "yyyr".into(),
                min_dur: None,
                max_dur: None,
            },
            Phase {
                duration: 20.0,
                state: "rrrG".into(),
                min_dur: None,
                max_dur: None,
            },
            Phase {
                duration: 4.0,
                state: "rrry".into(),
                min_dur: None,
                max_dur: None,
            },
        ],
        unmodelled: None,
        params: Vec::new(),
    });
    b.connect((inn, 0), (out, 0), Some((0, 0)), 20.0, speed);
    b.connect((inn, 1), (out, 1), Some((0, 1)), 20.0, speed);
    b.connect((inn, 0), (down, 0), Some((0, 2)), 8.0, 6.5);
    b.connect((north, 0), (out, 0), Some((0, 3)), 14.0, 8.0);
    let net = b.net;

    let vt = VType::default();
    let demand = Demand {
        vtypes: vec![vt],
        items: vec![
            flow_item("main", vec![inn, out], DepartLane::Best),
            flow_item("turn", vec![inn, down], DepartLane::Index(1)),
            flow_item("side", vec![north, out], DepartLane::Best),
        ],
        unmodelled: Vec::new(),
    };
    let det = |id: &str, lane: &str, pos: f64| Detector {
        id: id.into(),
        lane: lane.into(),
        lane_index: net.lane(lane).expect("lane exists"),
        pos,
    };
    let detectors = vec![
        det("in0", "in_0", 290.0),
        det("in1", "in_1", 290.0),
        det("north0", "north_0", 190.0),
        det("out0", "out_0", 10.0),
        det("out1", "out_1", 10.0),
        det("down0", "down_0", 10.0),
    ];
    let scenario = Scenario {
        config: ScenarioConfig {
            name: "t-junction".into(),
            end: 1800.0,
            ..ScenarioConfig::default()
        },
        dir: PathBuf::from("synthetic/t-junction"),
        net,
        demand,
        detectors,
        lane_area_detectors: vec![],
        controlled_tls: vec![0],
        unmodelled: Vec::new(),
    };

    let departures = poisson_departures(&scenario, &[flows.0, flows.1, flows.2], seed);
    (scenario, departures)
}

/// Poisson-like departures over the scenario's duration from a fixed-seed
/// LCG: `vph[i]` vehicles per hour of demand item `i`.
fn poisson_departures(scenario: &Scenario, vph: &[f64], seed: u64) -> Vec<Departure> {
    let end = scenario.config.end;
    let mut departures = Vec::new();
    let mut state = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    let mut next_u = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 11) as f64) / ((1u64 << 53) as f64)
    };
    for (item, &vph) in vph.iter().enumerate() {
        if vph <= 0.0 {
            continue;
        }
        let mut t = 0.0;
        let mut k = 0;
        loop {
            t += -(1.0 - next_u()).ln() * 3600.0 / vph;
            if t >= end {
                break;
            }
            departures.push(Departure {
                id: format!("{}.{k}", scenario.demand.items[item].id),
                depart: t,
                item,
            });
            k += 1;
        }
    }
    departures.sort_by(|a, b| a.depart.total_cmp(&b.depart));
    departures
}

/// A small scenario on `b.net` under one traffic light `C` whose single
/// phase shows `state` for the whole half hour; demand items are
/// (id, route edges, depart lane), all at the lane's maximum speed.
fn one_phase_scenario(
    b: NetBuilder,
    name: &str,
    state: &str,
    items: Vec<(&str, Vec<usize>, DepartLane)>,
) -> Scenario {
    let mut net = b.net;
    net.tl_logics.push(TlLogic {
        id: "C".into(),
        program_id: "0".into(),
        kind: "static".into(),
        offset: 0.0,
        phases: vec![Phase {
            duration: 1800.0,
            state: state.into(),
            min_dur: None,
            max_dur: None,
        }],
        unmodelled: None,
        params: Vec::new(),
    });
    let items = items
        .into_iter()
        .map(|(id, route, depart_lane)| flow_item(id, route, depart_lane))
        .collect();
    Scenario {
        config: ScenarioConfig {
            name: name.into(),
            end: 1800.0,
            ..ScenarioConfig::default()
        },
        dir: PathBuf::from(format!("synthetic/{name}")),
        net,
        demand: Demand {
            vtypes: vec![VType::default()],
            items,
            unmodelled: Vec::new(),
        },
        detectors: vec![],
        lane_area_detectors: vec![],
        controlled_tls: vec![0],
        unmodelled: Vec::new(),
    }
}

/// A crossing on a permanent green: `in` → `out` straight (link 0) and
/// `in` → `left` turning across the oncoming `opp` → `opp_out` (link 2) on
/// a permissive `g` (link 1, through two internal lanes, yielding to link
/// 2). `cont` says whether the turn has SUMO's internal junction, a waiting
/// position between its two internal lanes.
fn left_turn_crossing(cont: bool) -> Scenario {
    let mut b = NetBuilder::new();
    let speed = 13.89;
    let inn = b.edge("in", EdgeFunction::Normal, &[(300.0, speed)]);
    let out = b.edge("out", EdgeFunction::Normal, &[(200.0, speed)]);
    let left = b.edge("left", EdgeFunction::Normal, &[(200.0, speed)]);
    let opp = b.edge("opp", EdgeFunction::Normal, &[(300.0, speed)]);
    let opp_out = b.edge("opp_out", EdgeFunction::Normal, &[(200.0, speed)]);
    b.connect((inn, 0), (out, 0), Some((0, 0)), 20.0, speed); // :C_0_0
    b.connect_via((inn, 0), (left, 0), Some((0, 1)), &[8.0, 10.0], 8.0); // :C_2_0, :C_2_1_0
    b.connect((opp, 0), (opp_out, 0), Some((0, 2)), 20.0, speed); // :C_5_0
    b.net.junctions.push(Junction {
        id: "C".into(),
        kind: "traffic_light".into(),
        x: 0.0,
        y: 0.0,
        inc_lanes: vec![],
        int_lanes: [":C_0_0", ":C_2_0", ":C_5_0"].map(String::from).to_vec(),
        requests: (0..3)
            .map(|k| Request {
                index: k,
                response: vec![false, false, k == 1],
                foes: vec![false, false, k == 1],
                cont: cont && k == 1,
            })
            .collect(),
    });
    one_phase_scenario(
        b,
        "left-turn-crossing",
        "GgG",
        vec![
            ("straight", vec![inn, out], DepartLane::Index(0)),
            ("turn", vec![inn, left], DepartLane::Index(0)),
            ("opp", vec![opp, opp_out], DepartLane::Index(0)),
        ],
    )
}

/// Runs the whole scenario in episode steps; after each, `hook` may change
/// timings. Returns the summary (as JSON, for bit-exact comparison) and the
/// detector series.
fn run(
    sim: &mut MicroSim,
    scenario: &Scenario,
    mut hook: impl FnMut(&mut MicroSim, usize),
    check_every_step: bool,
) -> (String, Vec<Vec<DetectorInterval>>) {
    let mut series = Vec::new();
    let mut k = 0;
    while !sim.finished() {
        let until = sim.time() + scenario.config.episode_step;
        if check_every_step {
            while sim.time() + 1e-9 < until && !sim.finished() {
                sim.step();
                if let Err(e) = sim.check_invariants() {
                    panic!("{}: {e}", scenario.config.name);
                }
            }
        } else {
            sim.advance_to(until).unwrap();
        }
        series.push(sim.take_detector_intervals().unwrap());
        hook(sim, k);
        k += 1;
    }
    let summary = sim.summary().unwrap();
    (serde_json::to_string(&summary).unwrap(), series)
}

fn synthetic() -> (Scenario, Vec<Departure>) {
    t_junction((700.0, 150.0, 300.0), 7)
}

#[test]
fn synthetic_runs_are_deterministic() {
    let (sc, deps) = synthetic();
    let mut a = MicroSim::with_departures(&sc, 42, deps.clone()).unwrap();
    let mut b = MicroSim::with_departures(&sc, 42, deps.clone()).unwrap();
    let ra = run(&mut a, &sc, |_, _| {}, false);
    let rb = run(&mut b, &sc, |_, _| {}, false);
    assert_eq!(ra, rb);
    let mut c = MicroSim::with_departures(&sc, 43, deps).unwrap();
    let rc = run(&mut c, &sc, |_, _| {}, false);
    assert_ne!(ra.0, rc.0, "another seed should give other drivers");
}

#[test]
fn synthetic_conserves_vehicles_and_obeys_signals() {
    let (sc, deps) = synthetic();
    let n_due = deps.iter().filter(|d| d.depart < sc.config.end).count() as u64;
    let mut sim = MicroSim::with_departures(&sc, 1, deps).unwrap();
    let (summary, series) = run(&mut sim, &sc, |_, _| {}, true);
    let s: common::measures::TripSummary = serde_json::from_str(&summary).unwrap();
    assert_eq!(
        s.vehicles_inserted,
        s.vehicles_arrived + s.vehicles_unfinished
    );
    assert_eq!(n_due, s.vehicles_inserted + s.vehicles_waiting);
    assert!(
        s.vehicles_arrived > n_due * 8 / 10,
        "most vehicles arrive: {s:?}"
    );
    let c = sim.crossings();
    assert_eq!(c.red, 0, "a vehicle crossed on red: {c:?}");
    assert!(c.green > 0);
    // Every vehicle that reached `out`, `down` passed a junction.
    assert!(c.green + c.yellow >= s.vehicles_arrived);
    // The turning vehicles entered on lane 1 and had to change to lane 0.
    let down: u32 = series.iter().map(|iv| iv[5].count).sum();
    assert!(down > 30, "turning vehicles reached `down`: {down}");
    // No id on the network twice.
    let ids = sim.vehicle_ids();
    let unique: HashSet<&str> = ids.iter().copied().collect();
    assert_eq!(ids.len(), unique.len());
}

#[test]
fn free_flow_travel_time_matches_the_speed_limit() {
    // One vehicle, green all the way: travel time close to length / speed.
    let (mut sc, _) = t_junction((0.0, 0.0, 0.0), 1);
    sc.net.tl_logics[0].phases = vec![Phase {
        duration: 100.0,
        state: "GGGG".into(),
        min_dur: None,
        max_dur: None,
    }];
    for vt in &mut sc.demand.vtypes {
        vt.speed_dev = 0.0;
        vt.sigma = 0.0;
    }
    let deps = vec![Departure {
        id: "main.0".into(),
        depart: 10.0,
        item: 0,
    }];
    let mut sim = MicroSim::with_departures(&sc, 1, deps).unwrap();
    sim.advance_to(200.0).unwrap();
    let s = sim.summary().unwrap();
    assert_eq!(s.vehicles_arrived, 1);
    // 300 + 20 + 250 m at 13.89 m/s ≈ 41 s; the vehicle starts at full speed.
    let ideal = (300.0 - 5.0 + 20.0 + 250.0) / 13.89;
    assert!(
        (s.mean_travel_time_s - ideal).abs() < 2.0,
        "travel time {} against ideal {ideal}",
        s.mean_travel_time_s
    );
    assert!(s.mean_delay_s < 2.0, "delay {}", s.mean_delay_s);
}

#[test]
fn red_light_holds_traffic() {
    // The main road never gets green: no vehicle from `in` may pass, with
    // teleporting off (SUMO's `--time-to-teleport -1`).
    let (mut sc, deps) = t_junction((600.0, 0.0, 0.0), 3);
    sc.net.tl_logics[0].phases = vec![Phase {
        duration: 60.0,
        state: "rrrG".into(),
        min_dur: None,
        max_dur: None,
    }];
    sc.config.time_to_teleport = Some(-1.0);
    let mut sim = MicroSim::with_departures(&sc, 5, deps.clone()).unwrap();
    let (summary, series) = run(&mut sim, &sc, |_, _| {}, true);
    let s: common::measures::TripSummary = serde_json::from_str(&summary).unwrap();
    assert_eq!(s.vehicles_arrived, 0);
    assert_eq!(sim.teleports(), 0);
    assert_eq!(sim.crossings().green + sim.crossings().red, 0);
    assert!(
        s.vehicles_waiting > 0,
        "the queue spills back to insertion: {s:?}"
    );
    // The loops before the stop line see a standing queue.
    let last = series.last().unwrap();
    assert!(
        last[0].occupancy > 0.5 || last[1].occupancy > 0.5,
        "{last:?}"
    );
    // With SUMO's default time-to-teleport (300 s) the car at the line of
    // each of the two lanes is teleported past the red light after 300 s
    // of standing, then the next one, and they arrive (the last ones may
    // still be on their way).
    sc.config.time_to_teleport = None;
    let mut sim = MicroSim::with_departures(&sc, 5, deps).unwrap();
    let (summary, _) = run(&mut sim, &sc, |_, _| {}, true);
    let s: common::measures::TripSummary = serde_json::from_str(&summary).unwrap();
    let n = sim.teleports();
    assert!(
        (2..=2 * sc.config.end as u64 / 300).contains(&n),
        "{n} teleports"
    );
    assert!(
        (n - 2..=n).contains(&s.vehicles_arrived),
        "the {n} teleported cars arrive: {s:?}"
    );
    assert_eq!(sim.crossings().green + sim.crossings().red, 0);
}

#[test]
fn stop_then_go_link_passes_after_a_stop() {
    // The right turn shows SUMO's `s` (turn on red after stopping) all the
    // time, the main road red: turning vehicles pass, each after a stop.
    let (mut sc, deps) = t_junction((0.0, 300.0, 0.0), 4);
    for vt in &mut sc.demand.vtypes {
        vt.sigma = 0.0;
        vt.speed_dev = 0.0;
    }
    sc.net.tl_logics[0].phases = vec![Phase {
        duration: 60.0,
        state: "rrsG".into(),
        min_dur: None,
        max_dur: None,
    }];
    let mut sim = MicroSim::with_departures(&sc, 2, deps.clone()).unwrap();
    let (summary, _) = run(&mut sim, &sc, |_, _| {}, true);
    let s: common::measures::TripSummary = serde_json::from_str(&summary).unwrap();
    let c = sim.crossings();
    assert_eq!(c.red, 0, "{c:?}");
    assert!(c.after_stop > 50, "turners passed after a stop: {c:?}");
    assert_eq!(c.after_stop, c.green + c.yellow + c.after_stop);
    assert!(s.vehicles_arrived > 50, "{s:?}");
    // The same turn at `G`: no stop, so a shorter drive (a stop from the
    // turn's 6.5 m/s and the start again cost about two seconds).
    sc.net.tl_logics[0].phases[0].state = "rrGG".into();
    let mut free = MicroSim::with_departures(&sc, 2, deps.clone()).unwrap();
    let (free_summary, _) = run(&mut free, &sc, |_, _| {}, false);
    let f: common::measures::TripSummary = serde_json::from_str(&free_summary).unwrap();
    assert!(
        s.mean_travel_time_s > f.mean_travel_time_s + 1.5,
        "travel time {} after a stop against {} without",
        s.mean_travel_time_s,
        f.mean_travel_time_s
    );

    // The same link at `r` holds them all (with teleporting off).
    sc.net.tl_logics[0].phases[0].state = "rrrG".into();
    sc.config.time_to_teleport = Some(-1.0);
    let mut held = MicroSim::with_departures(&sc, 2, deps).unwrap();
    let (summary, _) = run(&mut held, &sc, |_, _| {}, false);
    let s: common::measures::TripSummary = serde_json::from_str(&summary).unwrap();
    assert_eq!(s.vehicles_arrived, 0);
}

#[test]
fn vehicles_change_lanes_to_pass_a_lane_held_at_red() {
    // Lane 1 of `in` never gets green, lane 0 always does; both lead to
    // `out`. Vehicles that entered on lane 1 move over and pass.
    let (mut sc, deps) = t_junction((500.0, 0.0, 0.0), 6);
    sc.net.tl_logics[0].phases = vec![Phase {
        duration: 60.0,
        state: "GrGr".into(),
        min_dur: None,
        max_dur: None,
    }];
    let lane1 = sc.net.lane("in_1").unwrap();
    let mut sim = MicroSim::with_departures(&sc, 3, deps).unwrap();
    let mut on_lane1_max = 0;
    let mut k = 0;
    while !sim.finished() {
        sim.step();
        k += 1;
        if k % 40 == 0 {
            on_lane1_max = on_lane1_max.max(sim.vehicles_on_lane(lane1).len());
            sim.check_invariants().unwrap();
        }
    }
    let s = sim.summary().unwrap();
    assert_eq!(sim.crossings().red, 0);
    assert!(
        s.vehicles_arrived + 10 >= s.vehicles_inserted,
        "nearly all pass: {s:?}"
    );
    assert!(
        on_lane1_max <= 6,
        "no queue builds up on the held lane: at most {on_lane1_max} vehicles"
    );
}

#[test]
fn minor_link_yields_to_its_foes() {
    // The side road `north` joins `out` on a permissive green (`g`); its
    // junction's request says it yields to both lanes of the main road
    // (links 0 and 1). Dense main traffic then holds the side road back;
    // without the request it would merge freely.
    let (mut sc, deps) = t_junction((1400.0, 0.0, 300.0), 9);
    sc.net.tl_logics[0].phases = vec![Phase {
        duration: 60.0,
        state: "GGGg".into(),
        min_dur: None,
        max_dur: None,
    }];
    let side = sc.net.lane("north_0").unwrap();
    let queue_at_end = |sc: &Scenario| {
        let mut sim = MicroSim::with_departures(sc, 4, deps.clone()).unwrap();
        let mut k = 0;
        while !sim.finished() {
            sim.step();
            k += 1;
            if k % 80 == 0 {
                sim.check_invariants().unwrap();
            }
        }
        assert_eq!(sim.crossings().red, 0);
        sim.vehicles_on_lane(side).len()
    };
    let free = queue_at_end(&sc);

    sc.net
        .junctions
        .push(t_junction_logic(&[&[], &[], &[], &[0, 1]]));
    let yielding = queue_at_end(&sc);
    assert!(
        free <= 5 && yielding >= free + 10,
        "side-road queue at the end: {free} merging freely, {yielding} yielding"
    );
}

/// The side road's link 3 of `t_junction` under one whole-run phase `state`,
/// yielding to link 0 (the main road's lane 0, which ends on the same lane)
/// when its signal is minor; the main road's vehicles keep lane 0.
fn side_road_merge(state: &str) -> Scenario {
    let (mut sc, _) = t_junction((0.0, 0.0, 0.0), 1);
    sc.net.tl_logics[0].phases = vec![Phase {
        duration: 1800.0,
        state: state.into(),
        min_dur: None,
        max_dur: None,
    }];
    sc.demand.items[0].depart_lane = DepartLane::Index(0);
    sc.net
        .junctions
        .push(t_junction_logic(&[&[], &[], &[], &[0]]));
    sc
}

/// A junction's requests without internal junctions: link k yields to
/// (and conflicts with) the links in `responses[k]`.
fn requests(responses: &[&[usize]]) -> Vec<Request> {
    let n = responses.len();
    responses
        .iter()
        .enumerate()
        .map(|(k, yields)| {
            let bits: Vec<bool> = (0..n).map(|j| yields.contains(&j)).collect();
            Request {
                index: k as u32,
                foes: bits.clone(),
                response: bits,
                cont: false,
            }
        })
        .collect()
}

/// The junction logic of `t_junction`'s crossing `C`, whose links 0..3 use
/// the internal lanes :C_0_0, :C_2_0, :C_4_0, :C_6_0, with `requests`.
fn t_junction_logic(responses: &[&[usize]]) -> Junction {
    Junction {
        id: "C".into(),
        kind: "traffic_light".into(),
        x: 0.0,
        y: 0.0,
        inc_lanes: vec![],
        int_lanes: [":C_0_0", ":C_2_0", ":C_4_0", ":C_6_0"]
            .map(String::from)
            .to_vec(),
        requests: requests(responses),
    }
}

/// Departures of `side_road_merge`'s main-road (item 0) and side-road
/// (item 2) vehicles: (id, item, time).
fn departures(list: &[(&str, usize, f64)]) -> Vec<Departure> {
    list.iter()
        .map(|&(id, item, depart)| Departure {
            id: id.into(),
            depart,
            item,
        })
        .collect()
}

#[test]
fn a_vehicle_slows_before_a_minor_link_until_it_sees_its_foes() {
    // SUMO: a vehicle approaching a link without priority drives as if it
    // had to stop at the line until it is within the link's visibility
    // distance (4.5 m), then may go on (MSVehicle's processLinkApproaches);
    // on a major link it only slows to the junction's speed (8 m/s here).
    let lowest = |state: &str| {
        let sc = side_road_merge(state);
        let side = sc.net.lane("north_0").unwrap();
        let length = sc.net.lanes[side].length;
        let deps = departures(&[("side.0", 2, 5.0)]);
        let mut sim = MicroSim::with_departures(&sc, 3, deps).unwrap();
        let mut lowest = f64::INFINITY;
        while !sim.finished() {
            sim.step();
            for (_, pos, speed) in sim.vehicles_on_lane(side) {
                if pos > length - 40.0 {
                    lowest = lowest.min(speed);
                }
            }
        }
        lowest
    };
    let major = lowest("GGGG");
    let minor = lowest("GGGg");
    assert!(major > 7.5, "lowest speed on a major link: {major:.2} m/s");
    assert!(
        minor < 0.8 * major && minor > 1.0,
        "lowest speed on a minor link without foes: {minor:.2} m/s (major {major:.2})"
    );
}

#[test]
fn a_driver_who_stood_lets_a_faster_foe_onto_its_lane_first() {
    // `side.0` has to stop for `main.0`; `main.1` comes 8 s later, time
    // enough to cross ahead of it. SUMO: once a driver has stood it is
    // impatient, counts on the foe braking and asks how fast the foe would
    // still come; merging onto the foe's lane slower than that is unsafe
    // (MSLink::blockedByFoe, unsafeMergeSpeeds), so it lets `main.1` go
    // first. A driver who did not stop takes the same gap.
    let entered_out = |list: &[(&str, usize, f64)]| {
        let sc = side_road_merge("GGGg");
        let out = sc.net.lane("out_0").unwrap();
        let mut sim = MicroSim::with_departures(&sc, 3, departures(list)).unwrap();
        let mut order: Vec<String> = Vec::new();
        while !sim.finished() {
            sim.step();
            for (id, _, _) in sim.vehicles_on_lane(out) {
                if !order.iter().any(|o| o == id) {
                    order.push(id.to_string());
                }
            }
        }
        assert_eq!(sim.crossings().red, 0);
        order
    };
    let stood = entered_out(&[("main.0", 0, 2.5), ("side.0", 2, 10.0), ("main.1", 0, 13.0)]);
    assert_eq!(
        stood,
        ["main.0", "main.1", "side.0"],
        "order onto `out` after a stop"
    );
    let rolled = entered_out(&[("side.0", 2, 10.0), ("main.1", 0, 13.0)]);
    assert_eq!(
        rolled,
        ["side.0", "main.1"],
        "order onto `out` without a stop"
    );
}

#[test]
fn a_driver_waits_for_a_foe_with_priority_that_stands_for_its_own_foes() {
    // `left_turn_crossing` without an internal junction, plus a side road
    // joining `left` on a `g` that yields to the turn (link 1). The turner
    // stands at its line for the oncoming stream. SUMO: it keeps
    // requesting its link while it waits, so the side road waits for it in
    // turn (right of way is a chain); only a foe that yields to the waiting
    // vehicle's own link, or stands at a junction of equal roads, is passed.
    let mut sc = left_turn_crossing(false);
    let speed = 13.89;
    let mut b = NetBuilder {
        net: sc.net.clone(),
    };
    let side = b.edge("side", EdgeFunction::Normal, &[(200.0, speed)]);
    let left = sc.net.edges.iter().position(|e| e.id == "left").unwrap();
    let via = format!(":C_{}_0", b.net.connections.len());
    b.connect((side, 0), (left, 0), Some((0, 3)), 14.0, 8.0);
    sc.net = b.net;
    sc.net.junctions[0].int_lanes.push(via);
    sc.net.tl_logics[0].phases[0].state = "GgGg".into();
    sc.net.junctions[0].requests = requests(&[&[], &[2], &[], &[1]]);
    sc.demand
        .items
        .push(flow_item("side", vec![side, left], DepartLane::Index(0)));
    let mut deps: Vec<Departure> = (0..30)
        .map(|k| Departure {
            id: format!("opp.{k}"),
            depart: 2.0 * k as f64,
            item: 2,
        })
        .collect();
    deps.push(Departure {
        id: "turn.0".into(),
        depart: 0.5,
        item: 1,
    });
    deps.push(Departure {
        id: "side.0".into(),
        depart: 30.0,
        item: 3,
    });
    deps.sort_by(|a, b| a.depart.total_cmp(&b.depart));
    let out = sc.net.lane("left_0").unwrap();
    let mut sim = MicroSim::with_departures(&sc, 3, deps).unwrap();
    let mut order: Vec<String> = Vec::new();
    while !sim.finished() {
        sim.step();
        for (id, _, _) in sim.vehicles_on_lane(out) {
            if !order.iter().any(|o| o == id) {
                order.push(id.to_string());
            }
        }
    }
    assert_eq!(sim.crossings().red, 0);
    assert_eq!(order, ["turn.0", "side.0"], "order onto `left`");
}

#[test]
fn left_turner_waits_inside_the_junction() {
    // With an internal junction the turner crosses the stop line and gives
    // way to the oncoming traffic at its waiting position, so the vehicles
    // going straight behind it are no longer held up.
    let run = |cont: bool| {
        let sc = left_turn_crossing(cont);
        let deps = poisson_departures(&sc, &[600.0, 120.0, 1100.0], 21);
        let mut sim = MicroSim::with_departures(&sc, 5, deps).unwrap();
        let (out, wait) = (
            sc.net.lane("out_0").unwrap(),
            sc.net.lane(":C_2_0").unwrap(),
        );
        let mut straight = HashSet::new();
        let mut waited_inside = 0;
        let mut k = 0;
        while !sim.finished() {
            sim.step();
            k += 1;
            for (id, _, _) in sim.vehicles_on_lane(out) {
                straight.insert(id.to_string());
            }
            if sim.vehicles_on_lane(wait).iter().any(|v| v.2 < 0.1) {
                waited_inside += 1;
            }
            if k % 40 == 0 {
                sim.check_invariants().unwrap();
            }
        }
        assert_eq!(sim.crossings().red, 0);
        (straight.len(), waited_inside, sim.summary().unwrap())
    };
    let (straight_inside, waited, inside) = run(true);
    let (straight_line, waited_line, line) = run(false);
    assert!(
        waited > 100,
        "turners stood at the waiting position for {waited} steps"
    );
    assert_eq!(
        waited_line, 0,
        "without an internal junction they wait at the line"
    );
    assert!(
        straight_inside >= straight_line,
        "{straight_inside} vs {straight_line}"
    );
    assert!(
        inside.mean_delay_s < 0.7 * line.mean_delay_s,
        "mean delay {:.1} s with a waiting position, {:.1} s without",
        inside.mean_delay_s,
        line.mean_delay_s
    );
}

#[test]
fn lane_choice_looks_past_the_next_junction() {
    // Only lane 1 of `b` turns into `side`; `a`'s lanes lead straight onto
    // `b`'s. Vehicles bound for `side` are inserted on `a`'s lane 1, two
    // edges (over 600 m) before the turn, and never need to change lanes.
    let mut b = NetBuilder::new();
    let speed = 13.89;
    let a = b.edge("a", EdgeFunction::Normal, &[(300.0, speed), (300.0, speed)]);
    let bb = b.edge("b", EdgeFunction::Normal, &[(400.0, speed), (400.0, speed)]);
    let out = b.edge("out", EdgeFunction::Normal, &[(200.0, speed)]);
    let side = b.edge("side", EdgeFunction::Normal, &[(200.0, speed)]);
    b.connect((a, 0), (bb, 0), Some((0, 0)), 15.0, speed);
    b.connect((a, 1), (bb, 1), Some((0, 1)), 15.0, speed);
    b.connect((bb, 0), (out, 0), Some((0, 2)), 15.0, speed);
    b.connect((bb, 1), (side, 0), Some((0, 3)), 10.0, 8.0);
    let sc = one_phase_scenario(
        b,
        "two-edges-ahead",
        "GGGG",
        vec![
            ("turn", vec![a, bb, side], DepartLane::Best),
            ("straight", vec![a, bb, out], DepartLane::Best),
        ],
    );
    let deps = poisson_departures(&sc, &[400.0, 400.0], 8);
    let mut sim = MicroSim::with_departures(&sc, 1, deps).unwrap();
    let lane = |id: &str| sc.net.lane(id).unwrap();
    let mut seen: HashMap<String, HashSet<usize>> = HashMap::new();
    while !sim.finished() {
        sim.step();
        for l in [lane("a_0"), lane("a_1"), lane("b_0"), lane("b_1")] {
            for (id, _, _) in sim.vehicles_on_lane(l) {
                seen.entry(id.to_string()).or_default().insert(l);
            }
        }
    }
    let turners: Vec<_> = seen
        .iter()
        .filter(|(id, _)| id.starts_with("turn."))
        .collect();
    assert!(turners.len() > 150, "{} turners", turners.len());
    for (id, lanes) in turners {
        assert!(
            !lanes.contains(&lane("a_0")) && !lanes.contains(&lane("b_0")),
            "{id} drove on lane 0 before its turn: {lanes:?}"
        );
    }
    let s = sim.summary().unwrap();
    assert!(s.vehicles_arrived + 30 >= s.vehicles_inserted, "{s:?}");
}

/// The one-phase program of `sc` runs its second 15 minutes only; the first
/// 15 minutes show `state` (a red for the link that gets its queue).
fn red_first(sc: &mut Scenario, state: &str) {
    let phases = &mut sc.net.tl_logics[0].phases;
    phases[0].duration = 900.0;
    phases.insert(
        0,
        Phase {
            duration: 900.0,
            state: state.into(),
            min_dur: None,
            max_dur: None,
        },
    );
}

#[test]
fn vehicles_join_the_lane_they_need_before_its_queue() {
    // Vehicles from `a` drive on lane 0 of `b` and `d`; those bound for
    // `side` need lane 1 of `d`, where a queue stands at a red light for the
    // first 15 minutes, growing back well past the last 150 m of `d`. They
    // must change before they reach its tail, here already on `b`: beside
    // standing vehicles no gap opens, and they would stop at the end of
    // `d`'s lane 0, blocking those going straight.
    let mut b = NetBuilder::new();
    let speed = 13.89;
    let two = [(400.0, speed), (400.0, speed)];
    let a = b.edge("a", EdgeFunction::Normal, &[(200.0, speed)]);
    let bb = b.edge("b", EdgeFunction::Normal, &two);
    let d = b.edge("d", EdgeFunction::Normal, &two);
    let out = b.edge("out", EdgeFunction::Normal, &[(200.0, speed)]);
    let side = b.edge("side", EdgeFunction::Normal, &[(200.0, speed)]);
    b.connect((a, 0), (bb, 0), Some((0, 0)), 15.0, speed);
    b.connect((bb, 0), (d, 0), Some((0, 1)), 15.0, speed);
    b.connect((bb, 1), (d, 1), Some((0, 2)), 15.0, speed);
    b.connect((d, 0), (out, 0), Some((0, 3)), 15.0, speed);
    b.connect((d, 1), (side, 0), Some((0, 4)), 10.0, 8.0);
    let mut sc = one_phase_scenario(
        b,
        "queue-ahead",
        "GGGGG",
        vec![
            ("queue", vec![d, side], DepartLane::Index(1)),
            ("late", vec![a, bb, d, side], DepartLane::Index(0)),
            ("straight", vec![a, bb, d, out], DepartLane::Index(0)),
        ],
    );
    red_first(&mut sc, "GGGGr");
    let deps = poisson_departures(&sc, &[200.0, 60.0, 300.0], 13);
    let mut sim = MicroSim::with_departures(&sc, 2, deps).unwrap();
    let (d0, d1) = (sc.net.lane("d_0").unwrap(), sc.net.lane("d_1").unwrap());
    let (mut stuck, mut long_queue, mut k) = (0, 0, 0);
    while !sim.finished() {
        sim.step();
        k += 1;
        if let Some(&(id, pos, speed)) = sim.vehicles_on_lane(d0).last() {
            if id.starts_with("late.") && pos > 399.0 && speed < 0.1 {
                stuck += 1;
            }
        }
        if sim.vehicles_on_lane(d1).len() > 25 {
            long_queue += 1;
        }
        if k % 80 == 0 {
            sim.check_invariants().unwrap();
        }
    }
    assert_eq!(sim.crossings().red, 0);
    assert!(
        long_queue > 200,
        "the queue on lane 1 grew past 150 m in {long_queue} steps"
    );
    assert!(
        stuck < 40,
        "a vehicle for `side` stood at the end of lane 0 in {stuck} of {k} steps"
    );
}

#[test]
fn a_vehicle_on_the_wrong_lane_waits_behind_the_queue_it_must_join() {
    // Vehicles for `side` come from `a` onto lane 0 of `d`, which leads only
    // to `out`; `side` is reached from lane 1, where a queue stands at a red
    // light for the first 15 minutes and fills it. Beside standing vehicles
    // no gap opens: once its lane ends within 150 m, a vehicle that must
    // change keeps behind the vehicle ahead of it on lane 1, falling back
    // where it is beside it (SUMO's LC2013 follows the blocking leader of an
    // urgent change), instead of driving past the queue to the end of lane
    // 0, and changes when the queue moves.
    let mut b = NetBuilder::new();
    let speed = 13.89;
    let two = [(400.0, speed), (400.0, speed)];
    let a = b.edge("a", EdgeFunction::Normal, &[(200.0, speed)]);
    let d = b.edge("d", EdgeFunction::Normal, &two);
    let out = b.edge("out", EdgeFunction::Normal, &[(200.0, speed)]);
    let side = b.edge("side", EdgeFunction::Normal, &[(200.0, speed)]);
    b.connect((a, 0), (d, 0), Some((0, 0)), 15.0, speed);
    b.connect((d, 0), (out, 0), Some((0, 1)), 15.0, speed);
    b.connect((d, 1), (side, 0), Some((0, 2)), 10.0, 8.0);
    let mut sc = one_phase_scenario(
        b,
        "wrong-lane",
        "GGG",
        vec![
            ("queue", vec![d, side], DepartLane::Index(1)),
            ("late", vec![a, d, side], DepartLane::Index(0)),
        ],
    );
    red_first(&mut sc, "GGr");
    let deps = poisson_departures(&sc, &[300.0, 40.0], 17);
    let mut sim = MicroSim::with_departures(&sc, 3, deps).unwrap();
    let (d0, d1) = (sc.net.lane("d_0").unwrap(), sc.net.lane("d_1").unwrap());
    let (mut at_the_end, mut beside, mut k) = (0, 0, 0);
    while !sim.finished() {
        sim.step();
        k += 1;
        let queue_stands = sim.vehicles_on_lane(d1).iter().all(|v| v.2 < 0.1);
        for &(id, pos, speed) in &sim.vehicles_on_lane(d0) {
            if id.starts_with("late.") && speed < 0.1 && queue_stands {
                if pos > 390.0 {
                    at_the_end += 1;
                } else {
                    beside += 1;
                }
            }
        }
        if k % 80 == 0 {
            sim.check_invariants().unwrap();
        }
    }
    assert_eq!(sim.crossings().red, 0);
    assert!(
        beside > 1000,
        "wrong-lane vehicles stood beside the queue in {beside} vehicle-steps"
    );
    assert!(
        at_the_end < beside / 20,
        "standing at the end of lane 0 in {at_the_end} vehicle-steps, beside the queue in {beside}"
    );
    let s = sim.summary().unwrap();
    assert!(s.vehicles_arrived + 40 >= s.vehicles_inserted, "{s:?}");
}

#[test]
fn avg_depart_speed_is_the_lanes_mean_speed() {
    // SUMO's default `avg`: an empty lane lets a vehicle start at the
    // limit; behind a standing queue it starts slow.
    let (mut sc, _) = t_junction((0.0, 0.0, 0.0), 1);
    for vt in &mut sc.demand.vtypes {
        vt.sigma = 0.0;
        vt.speed_dev = 0.0;
    }
    sc.demand.items[0].depart_speed = DepartSpeed::Avg;
    sc.demand.items[0].depart_lane = DepartLane::Index(0);
    let lane = sc.net.lane("in_0").unwrap();
    let first = vec![Departure {
        id: "main.0".into(),
        depart: 1.0,
        item: 0,
    }];
    let mut free = MicroSim::with_departures(&sc, 1, first).unwrap();
    free.advance_to(2.5).unwrap();
    let on = free.vehicles_on_lane(lane);
    assert_eq!(on.len(), 1);
    assert!(
        on[0].2 > 13.0,
        "empty lane: starts near 13.89 m/s, got {}",
        on[0].2
    );

    // A queue held at red on lane 0: a later vehicle starts at their mean speed.
    sc.net.tl_logics[0].phases = vec![Phase {
        duration: 600.0,
        state: "rrrG".into(),
        min_dur: None,
        max_dur: None,
    }];
    let deps: Vec<Departure> = (0..8)
        .map(|k| Departure {
            id: format!("main.{k}"),
            depart: 1.0 + 4.0 * k as f64,
            item: 0,
        })
        .chain(std::iter::once(Departure {
            id: "main.late".into(),
            depart: 200.0,
            item: 0,
        }))
        .collect();
    let mut queued = MicroSim::with_departures(&sc, 1, deps).unwrap();
    queued.advance_to(199.5).unwrap();
    assert!(
        queued.vehicles_on_lane(lane).iter().all(|v| v.2 < 0.1),
        "the queue stands"
    );
    queued.advance_to(200.75).unwrap();
    let late = queued
        .vehicles_on_lane(lane)
        .into_iter()
        .find(|v| v.0 == "main.late")
        .expect("inserted behind the queue");
    assert!(
        late.2 < 2.0,
        "behind a standing queue it starts slow: {}",
        late.2
    );
}

fn own_durations_every_step_change_nothing(sc: &Scenario, make: &dyn Fn() -> MicroSim) {
    let mut plain = make();
    let base = run(&mut plain, sc, |_, _| {}, false);
    let layout = PhaseLayout::from_scenario(sc);
    let own = layout.adjust(&layout.identity_factors());
    let mut same = make();
    let with_own = run(
        &mut same,
        sc,
        |sim, _| {
            for (t, d) in layout.tls.iter().zip(&own) {
                sim.set_phase_durations(t.tl_index, d).unwrap();
            }
        },
        false,
    );
    assert_eq!(
        base, with_own,
        "{}: own durations changed the outcome",
        sc.config.name
    );

    // Shifting time between phases changes what vehicles experience.
    let mut changed = make();
    let other = run(
        &mut changed,
        sc,
        |sim, k| {
            let factors: Vec<f64> = (0..layout.n_actions())
                .map(|i| if (i + k) % 2 == 0 { 3.0 } else { 0.2 })
                .collect();
            for (t, d) in layout.tls.iter().zip(layout.adjust(&factors)) {
                sim.set_phase_durations(t.tl_index, &d).unwrap();
            }
        },
        false,
    );
    assert_ne!(
        base.1, other.1,
        "{}: new durations changed nothing",
        sc.config.name
    );
}

#[test]
fn synthetic_phase_durations() {
    let (sc, deps) = synthetic();
    own_durations_every_step_change_nothing(&sc, &|| {
        MicroSim::with_departures(&sc, 9, deps.clone()).unwrap()
    });
}

#[test]
fn bad_phase_durations_are_rejected() {
    let (sc, deps) = synthetic();
    let mut sim = MicroSim::with_departures(&sc, 9, deps).unwrap();
    assert!(sim.set_phase_durations(0, &[10.0, 4.0]).is_err());
    assert!(sim
        .set_phase_durations(0, &[10.0, f64::NAN, 1.0, 1.0])
        .is_err());
    assert!(sim.set_phase_durations(3, &[10.0, 4.0, 1.0, 1.0]).is_err());
}

#[test]
fn disconnected_route_is_an_error_that_names_the_edges() {
    let (mut sc, deps) = synthetic();
    let down = sc.net.edge("down").unwrap();
    let north = sc.net.edge("north").unwrap();
    sc.demand.items[0].route = vec![north, down];
    let err = MicroSim::with_departures(&sc, 1, deps)
        .err()
        .expect("rejected")
        .to_string();
    assert!(
        err.contains("north") && err.contains("down") && err.contains("main"),
        "{err}"
    );
}

fn shipped(name: &str) -> Option<Scenario> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../scenarios")
        .join(name);
    if !dir.join("scenario.toml").is_file() {
        eprintln!("skipping: {} is not there", dir.display());
        return None;
    }
    Some(common::scenario::load(&dir).unwrap_or_else(|e| panic!("{name}: {e}")))
}

fn shipped_scenario_checks(name: &str) {
    let Some(sc) = shipped(name) else { return };
    let n_due = common::scenario::expand_departures(&sc, 11)
        .iter()
        .filter(|d| d.depart < sc.config.end)
        .count() as u64;
    let mut a = MicroSim::new(&sc, 11).unwrap();
    let ra = run(&mut a, &sc, |_, _| {}, true);
    let mut b = MicroSim::new(&sc, 11).unwrap();
    let rb = run(&mut b, &sc, |_, _| {}, false);
    assert_eq!(ra, rb, "{name}: two runs with one seed differ");
    let s: common::measures::TripSummary = serde_json::from_str(&ra.0).unwrap();
    assert_eq!(
        s.vehicles_inserted,
        s.vehicles_arrived + s.vehicles_unfinished,
        "{name}: {s:?}"
    );
    assert_eq!(
        n_due,
        s.vehicles_inserted + s.vehicles_waiting,
        "{name}: {s:?}"
    );
    assert!(s.vehicles_arrived > 0, "{name}: {s:?}");
    assert_eq!(a.crossings().red, 0, "{name}: crossed on red");
    let counts: HashMap<usize, u32> =
        ra.1.iter()
            .flat_map(|iv| iv.iter().enumerate().map(|(i, d)| (i, d.count)))
            .fold(HashMap::new(), |mut m, (i, c)| {
                *m.entry(i).or_default() += c;
                m
            });
    assert!(
        counts.values().any(|&c| c > 0),
        "{name}: no detector counted anything"
    );
    own_durations_every_step_change_nothing(&sc, &|| MicroSim::new(&sc, 11).unwrap());
}

#[test]
fn network_a() {
    shipped_scenario_checks("network-a");
}

#[test]
fn network_b() {
    shipped_scenario_checks("network-b");
}

/// netgenerate's turning lanes leave pieces of road shorter than a car's
/// braking distance before the stop line (4.8 m here, 0.2 m in the
/// corpus's case 15). A car must see the signal at the piece's end before
/// it reaches the piece: before, the engine looked only as far as the next
/// lane and drove through the piece and over the red line in one step
/// (273 of 1,137 signalised crossings on red in this run).
#[test]
fn short_lane_before_a_signal_is_seen_in_time() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/short-turn-lanes");
    let sc = common::scenario::load(&dir).expect("short-turn-lanes loads");
    let short = sc
        .net
        .lanes
        .iter()
        .filter(|l| !l.id.starts_with(':') && l.length < 5.0)
        .count();
    assert!(short >= 16, "{short} pieces shorter than 5 m");
    let mut sim = MicroSim::new(&sc, 1).unwrap();
    sim.advance_to(sc.config.end).unwrap();
    let c = sim.crossings();
    assert_eq!(c.red, 0, "vehicles crossed on red: {c:?}");
    assert!(c.green > 800, "{c:?}");
    let s = sim.summary().unwrap();
    assert!(s.vehicles_arrived > 500, "{s:?}");
}
