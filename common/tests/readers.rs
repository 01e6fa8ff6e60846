//! The SUMO readers and the scenario loader on real files (the project's
//! scenarios and the RESCO cities) and on broken inputs, whose errors must
//! name the file, the element and its line.

use std::path::{Path, PathBuf};

use common::lane_area::{generate_lane_area_detectors, lane_roles, GENERATED_E2_REACH};
use common::model::{
    DemandKind, DepartLane, DepartSpeed, Detector, DetectorRole, EdgeFunction, FlowRate, LaneSide,
    Scenario, SUMO_E2_JAM_THRESHOLD, SUMO_E2_SPEED_THRESHOLD, SUMO_E2_TIME_THRESHOLD,
};
use common::scenario::{expand_departures, generate_detectors, load};
use common::sumo::additional::{
    read_additional, read_detectors, read_lane_area_detectors, write_detectors,
    write_lane_area_detectors_with_period,
};
use common::sumo::net::read_net;
use common::sumo::routes::read_routes;
use common::sumo::sumocfg::read_sumocfg;

fn repo_scenario(name: &str) -> Option<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../scenarios")
        .join(name);
    if dir.join(format!("{name}.net.xml")).is_file() {
        Some(dir)
    } else {
        eprintln!("skipped: scenarios/{name} is not there yet");
        None
    }
}

/// The RESCO cache, where `greenwave scenario fetch resco` puts it:
/// `$GREENWAVE_CACHE/resco`, else the user cache folder (Linux's rule:
/// `$XDG_CACHE_HOME`, else `~/.cache`) plus `greenwave/resco`.
fn resco_root() -> PathBuf {
    match std::env::var_os("GREENWAVE_CACHE") {
        Some(c) if !c.is_empty() => PathBuf::from(c).join("resco"),
        _ => {
            let home = std::env::var_os("HOME")
                .map(PathBuf::from)
                .unwrap_or_default();
            let cache = std::env::var_os("XDG_CACHE_HOME")
                .filter(|c| !c.is_empty())
                .map(PathBuf::from)
                .unwrap_or_else(|| home.join(".cache"));
            cache.join("greenwave").join("resco")
        }
    }
}

fn resco(name: &str) -> Option<PathBuf> {
    let dir = resco_root().join(name);
    if dir.join(format!("{name}.net.xml")).is_file() {
        return Some(dir);
    }
    let ci = std::env::var("CI").is_ok_and(|v| !v.is_empty() && v != "false" && v != "0");
    assert!(
        !ci,
        "RESCO scenario {name} missing under {}: run `greenwave scenario fetch resco`",
        dir.display()
    );
    eprintln!(
        "skipped: run greenwave scenario fetch resco ({} has no {name})",
        resco_root().display()
    );
    None
}

/// Checks that hold for every scenario greenwave can run.
fn check_consistent(s: &Scenario) {
    let net = &s.net;
    assert!(!net.edges.is_empty() && !net.lanes.is_empty());
    for (i, e) in net.edges.iter().enumerate() {
        assert_eq!(net.edge_index[&e.id], i);
        for (k, &l) in e.lanes.iter().enumerate() {
            assert_eq!(net.lanes[l].edge, i);
            assert_eq!(net.lanes[l].index as usize, k);
            assert_eq!(net.lane_index[&net.lanes[l].id], l);
        }
        assert_eq!(e.function == EdgeFunction::Internal, e.id.starts_with(':'));
    }
    for c in &net.connections {
        assert!((c.from_lane as usize) < net.edges[c.from_edge].lanes.len());
        assert!((c.to_lane as usize) < net.edges[c.to_edge].lanes.len());
        if let Some(tl) = c.tl {
            let li = c.link_index.expect("controlled link has an index") as usize;
            assert!(li < net.tl_logics[tl].phases[0].state.len());
        }
    }
    assert!(!s.controlled_tls.is_empty());
    assert!(!s.detectors.is_empty());
    for d in &s.detectors {
        assert_eq!(net.lanes[d.lane_index].id, d.lane);
        assert!(d.pos >= 0.0 && d.pos <= net.lanes[d.lane_index].length);
    }
    let roles = lane_roles(net);
    let mut e2_ids = std::collections::HashSet::new();
    for d in &s.lane_area_detectors {
        assert!(
            e2_ids.insert(&d.id),
            "duplicate lane-area detector {}",
            d.id
        );
        assert_eq!(net.lanes[d.lane_index].id, d.lane);
        assert!(0.0 <= d.start && d.start < d.end, "{d:?}");
        assert!(d.end <= net.lanes[d.lane_index].length, "{d:?}");
        match d.extends {
            None => assert_eq!(d.roles, roles[d.lane_index]),
            // A continuation upstream counts for the lights its lane leads into.
            Some(l) => {
                assert!(!d.roles.is_empty(), "{d:?}");
                assert!(
                    d.roles
                        .iter()
                        .all(|r| r.side == LaneSide::Incoming && roles[l].contains(r)),
                    "{d:?}"
                );
                assert!(net.lanes[l].length < GENERATED_E2_REACH, "{d:?}");
            }
        }
    }
    // Every controlled traffic light has something for `phases` to observe.
    for &tl in &s.controlled_tls {
        assert!(
            s.lane_area_detectors
                .iter()
                .any(|d| d.has_role(tl, LaneSide::Incoming)),
            "{}: traffic light {} has no incoming lane-area detector",
            s.config.name,
            net.tl_logics[tl].id
        );
    }
    for item in &s.demand.items {
        assert!(item.vtype < s.demand.vtypes.len());
        assert!(!item.route.is_empty());
        for e in &item.route {
            assert_eq!(net.edges[*e].function, EdgeFunction::Normal);
        }
    }
    let deps = expand_departures(s, 7);
    assert!(!deps.is_empty(), "{}: no departures", s.config.name);
    assert!(deps.windows(2).all(|w| w[0].depart <= w[1].depart));
    assert!(deps
        .iter()
        .all(|d| d.depart >= s.config.begin && d.depart < s.config.end));
    for f in s.files() {
        assert!(
            s.dir.join(&f).is_file(),
            "{} listed but missing",
            f.display()
        );
    }
}

#[test]
fn network_a_loads() {
    let Some(dir) = repo_scenario("network-a") else {
        return;
    };
    let s = load(&dir).unwrap_or_else(|e| panic!("{e}"));
    check_consistent(&s);
    assert_eq!(s.config.name, "network-a");
    assert_eq!(s.controlled_tls.len(), 1);
    let tl = &s.net.tl_logics[s.controlled_tls[0]];
    let controlled: Vec<f64> = tl
        .phases
        .iter()
        .filter(|p| p.is_controlled())
        .map(|p| p.duration)
        .collect();
    assert_eq!(controlled.len(), 2, "network A has two phases");
    assert_eq!(s.detectors.len(), 8, "network A has 8 detectors");
    // 150 vehicles per hour on every origin–destination pair, one hour.
    let deps = expand_departures(&s, 1);
    assert!(deps.len() > 500, "{} departures", deps.len());
    assert_eq!(
        deps,
        expand_departures(&s, 2),
        "constant demand ignores the seed"
    );
}

#[test]
fn network_b_loads() {
    let Some(dir) = repo_scenario("network-b") else {
        return;
    };
    let s = load(&dir).unwrap_or_else(|e| panic!("{e}"));
    check_consistent(&s);
    assert_eq!(
        s.controlled_tls.len(),
        6,
        "network B has 6 signalised junctions"
    );
    let phases: usize = s
        .controlled_tls
        .iter()
        .map(|&t| {
            s.net.tl_logics[t]
                .phases
                .iter()
                .filter(|p| p.is_controlled())
                .count()
        })
        .sum();
    assert_eq!(phases, 30, "network B has 30 controlled phases");
    assert_eq!(s.detectors.len(), 17, "network B has 17 detectors");
}

#[test]
fn cologne8_loads_with_generated_detectors() {
    let Some(dir) = resco("cologne8") else {
        return;
    };
    let s = load(&dir).unwrap_or_else(|e| panic!("{e}"));
    check_consistent(&s);
    assert_eq!(
        (s.config.begin, s.config.end),
        (25200.0, 28800.0),
        "from the .sumocfg"
    );
    assert_eq!(s.config.step_length, 0.75, "greenwave's default");
    assert_eq!(s.net.tl_logics.len(), 8);
    assert_eq!(s.controlled_tls.len(), 8);
    // Every trip was routed from its origin to its destination.
    let trips = s.demand.items.len();
    assert_eq!(trips, 2046);
    assert_eq!(s.demand.vtypes.len(), 1);
    assert_eq!(s.demand.vtypes[0].length, 4.3);
    assert_eq!(s.demand.vtypes[0].min_gap, 1.5);
    assert_eq!(s.demand.vtypes[0].accel, 2.6, "SUMO default kept");
    // Loops on the lanes into and out of each controlled light.
    assert!(s.detectors.iter().any(|d| d.id.starts_with("gw_in_")));
    assert!(s.detectors.iter().any(|d| d.id.starts_with("gw_out_")));
    let ids: std::collections::HashSet<_> = s.detectors.iter().map(|d| &d.id).collect();
    assert_eq!(ids.len(), s.detectors.len(), "generated ids are unique");
    assert_eq!(
        s.detectors,
        generate_detectors(&s.net, &s.controlled_tls),
        "generation is stable"
    );
    let deps = expand_departures(&s, 3);
    assert_eq!(deps.len(), 2046);
}

/// Every RESCO scenario found in the cache loads (the set greenwave ships).
#[test]
fn every_cached_resco_scenario_loads() {
    let root = resco_root();
    let Ok(rd) = std::fs::read_dir(&root) else {
        eprintln!(
            "skipped: run greenwave scenario fetch resco ({} missing)",
            root.display()
        );
        return;
    };
    let mut names: Vec<_> = rd
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.is_dir())
        .collect();
    names.sort();
    for dir in names {
        let s = load(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
        check_consistent(&s);
        eprintln!(
            "{}: {} edges, {} lanes, {} connections, {} controlled lights, {} detectors, {} demand items, {} departures",
            s.config.name,
            s.net.edges.len(),
            s.net.lanes.len(),
            s.net.connections.len(),
            s.controlled_tls.len(),
            s.detectors.len(),
            s.demand.items.len(),
            expand_departures(&s, 0).len()
        );
    }
}

// ---------------------------------------------------------------------------
// Small hand-written scenarios: semantics.

/// A T-less corridor: W →(J1, traffic light)→ E, plus a side road S → J1 → E,
/// and a dead-end edge X nothing leads to.
const NET: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<net version="1.9">
    <location netOffset="0,0" convBoundary="0,0,200,100"/>
    <type id="road" priority="1" numLanes="1" speed="13.89"/>
    <edge id=":J1_0" function="internal">
        <lane id=":J1_0_0" index="0" speed="13.89" length="5.00" shape="95,0 105,0"/>
    </edge>
    <edge id=":J1_1" function="internal">
        <lane id=":J1_1_0" index="0" speed="8.00" length="7.00" shape="100,-5 105,0"/>
    </edge>
    <edge id="W" from="A" to="J1" priority="2">
        <lane id="W_0" index="0" speed="13.89" length="95.00" shape="0,0 95,0"/>
        <lane id="W_1" index="1" speed="13.89" length="95.00" allow="bus" shape="0,3 95,3"/>
    </edge>
    <edge id="S" from="C" to="J1" priority="1">
        <lane id="S_0" index="0" speed="13.89" length="15.00" disallow="pedestrian" shape="100,-20 100,-5"/>
    </edge>
    <edge id="E" from="J1" to="B" priority="2">
        <lane id="E_0" index="0" speed="13.89" length="95.00" shape="105,0 200,0"/>
    </edge>
    <edge id="X" from="D" to="B" priority="1">
        <lane id="X_0" index="0" speed="13.89" length="50.00" acceleration="1" shape="150,50 200,0"/>
    </edge>
    <tlLogic id="J1" type="static" programID="0" offset="0">
        <phase duration="30" state="Gr"/>
        <phase duration="3"  state="yr"/>
        <phase duration="20" state="rG"/>
        <phase duration="3"  state="ry"/>
    </tlLogic>
    <junction id="A" type="dead_end" x="0" y="0" incLanes="" intLanes=""/>
    <junction id="B" type="dead_end" x="200" y="0" incLanes="E_0 X_0" intLanes=""/>
    <junction id="C" type="dead_end" x="100" y="-20" incLanes="" intLanes=""/>
    <junction id="D" type="dead_end" x="150" y="50" incLanes="" intLanes=""/>
    <junction id="J1" type="traffic_light" x="100" y="0" incLanes="W_0 W_1 S_0" intLanes=":J1_0_0 :J1_1_0">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <connection from="W" to="E" fromLane="0" toLane="0" via=":J1_0_0" tl="J1" linkIndex="0" dir="s" state="o"/>
    <connection from="S" to="E" fromLane="0" toLane="0" via=":J1_1_0" tl="J1" linkIndex="1" dir="r" state="o"/>
    <connection from=":J1_0" to="E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1" to="E" fromLane="0" toLane="0" dir="r" state="M"/>
</net>
"#;

const ROUTES: &str = r#"<routes>
    <vType id="car" accel="3.0" sigma="0.2" speedFactor="normc(1.2,0.05,0.2,2)"/>
    <vType id="bus" vClass="bus"/>
    <route id="main" edges="W E"/>
    <vehicle id="v0" type="car" route="main" depart="5" departLane="best" departSpeed="max" departPos="-5"/>
    <vehicle id="v1" depart="5">
        <route edges="S E"/>
    </vehicle>
    <trip id="t0" type="bus" depart="2" from="W" to="E"/>
    <flow id="f_vph" route="main" begin="0" end="60" vehsPerHour="360"/>
    <flow id="f_num" from="S" to="E" begin="10" end="20" number="4"/>
    <flow id="f_per" route="main" begin="100" period="10" number="3"/>
    <flow id="f_prob" route="main" begin="0" end="3600" probability="0.25"/>
</routes>
"#;

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn small_scenario() -> tempfile::TempDir {
    let tmp = tempfile::tempdir().unwrap();
    write(tmp.path(), "t.net.xml", NET);
    write(tmp.path(), "t.rou.xml", ROUTES);
    tmp
}

#[test]
fn net_reader_fills_the_model() {
    let tmp = small_scenario();
    let net = read_net(&tmp.path().join("t.net.xml")).unwrap();
    assert_eq!(net.edges.len(), 6);
    let w = &net.edges[net.edge("W").unwrap()];
    assert_eq!(w.function, EdgeFunction::Normal);
    assert_eq!(
        (w.from.as_deref(), w.to.as_deref(), w.priority),
        (Some("A"), Some("J1"), 2)
    );
    assert!(net.lanes[w.lanes[0]].allows_passenger);
    assert!(!net.lanes[w.lanes[1]].allows_passenger, "allow=\"bus\"");
    assert!(
        net.lanes[net.lane("S_0").unwrap()].allows_passenger,
        "disallow=\"pedestrian\""
    );
    // An on-ramp's acceleration lane, as SUMO marks it; the others are not.
    assert!(net.lanes[net.lane("X_0").unwrap()].acceleration);
    assert!(!net.lanes[w.lanes[0]].acceleration);
    assert_eq!(
        net.edges[net.edge(":J1_0").unwrap()].function,
        EdgeFunction::Internal
    );
    let tl = &net.tl_logics[0];
    assert_eq!((tl.id.as_str(), tl.phases.len()), ("J1", 4));
    let c = &net.connections[1];
    assert_eq!(c.tl, Some(0));
    assert_eq!(c.link_index, Some(1));
    assert_eq!(c.via, net.lane(":J1_1_0"));
    let j1 = &net.junctions[net.junction_index["J1"]];
    assert_eq!(j1.requests.len(), 2);
    // "01": link 0 (rightmost character) is a foe of link 1's request.
    assert_eq!(j1.requests[1].response, vec![true, false]);
    assert_eq!(
        net.lanes[net.lane("W_0").unwrap()].shape,
        vec![(0.0, 0.0), (95.0, 0.0)]
    );
}

#[test]
fn routes_trips_and_flows() {
    let tmp = small_scenario();
    let s = load(tmp.path()).unwrap();
    let d = &s.demand;
    let item = |id: &str| d.items.iter().find(|i| i.id == id).unwrap();
    let names = |r: &[usize]| {
        r.iter()
            .map(|&e| s.net.edges[e].id.clone())
            .collect::<Vec<_>>()
    };
    assert_eq!(names(&item("t0").route), ["W", "E"], "trip routed");
    assert_eq!(names(&item("f_num").route), ["S", "E"]);
    let car = &d.vtypes[item("v0").vtype];
    assert_eq!((car.accel, car.sigma, car.decel), (3.0, 0.2, 4.5));
    assert_eq!((car.speed_factor, car.speed_dev), (1.2, 0.05));
    assert_eq!(
        item("v0").depart_pos,
        90.0,
        "negative departPos counts from the lane end"
    );
    assert_eq!(d.vtypes[item("v1").vtype].id, "DEFAULT_VEHTYPE");
    // Without departLane/departSpeed, SUMO 1.28's defaults (best_prob, avg).
    assert_eq!(
        (item("t0").depart_lane, item("t0").depart_speed),
        (DepartLane::Best, DepartSpeed::Avg)
    );
    assert_eq!(
        (item("v0").depart_lane, item("v0").depart_speed),
        (DepartLane::Best, DepartSpeed::Max)
    );
    let bus = &d.vtypes[item("t0").vtype];
    assert_eq!((bus.length, bus.accel), (12.0, 1.2), "SUMO's bus defaults");
    assert_eq!(
        item("f_per").kind,
        DemandKind::Flow {
            begin: 100.0,
            end: 130.0,
            rate: FlowRate::Period(10.0)
        }
    );

    let deps = expand_departures(&s, 42);
    let times = |prefix: &str| -> Vec<f64> {
        deps.iter()
            .filter(|x| x.id.starts_with(prefix))
            .map(|x| x.depart)
            .collect()
    };
    assert_eq!(
        times("f_vph."),
        (0..6).map(|k| k as f64 * 10.0).collect::<Vec<_>>()
    );
    assert_eq!(times("f_num."), [10.0, 12.5, 15.0, 17.5]);
    assert_eq!(times("f_per."), [100.0, 110.0, 120.0]);
    let prob = times("f_prob.");
    assert!(
        (700..1100).contains(&prob.len()),
        "p=0.25 over 3600 s: {}",
        prob.len()
    );
    let dt = s.config.step_length;
    assert!(
        prob.iter()
            .all(|t| ((t / dt) - (t / dt).round()).abs() < 1e-9),
        "one draw per simulation step of {dt} s"
    );
    assert_eq!(
        deps,
        expand_departures(&s, 42),
        "same seed, same departures"
    );
    assert_ne!(times("f_prob."), {
        let other = expand_departures(&s, 43);
        other
            .iter()
            .filter(|x| x.id.starts_with("f_prob."))
            .map(|x| x.depart)
            .collect::<Vec<_>>()
    });
    // Sorted by time, file order within a time: v0 before v1 at 5 s.
    let at5: Vec<&str> = deps
        .iter()
        .filter(|x| x.depart == 5.0 && x.id.starts_with('v'))
        .map(|x| x.id.as_str())
        .collect();
    assert_eq!(at5, ["v0", "v1"]);
}

#[test]
fn scenario_defaults_and_generated_detectors() {
    let tmp = small_scenario();
    let s = load(tmp.path()).unwrap();
    assert_eq!(
        s.config.name,
        tmp.path().file_name().unwrap().to_string_lossy()
    );
    assert_eq!(
        (
            s.config.begin,
            s.config.end,
            s.config.step_length,
            s.config.episode_step
        ),
        (0.0, 3600.0, 0.75, 120.0)
    );
    assert_eq!(s.controlled_tls, vec![0]);
    let ids: Vec<(&str, f64)> = s.detectors.iter().map(|d| (d.id.as_str(), d.pos)).collect();
    // W_1 is a bus lane; S_0 is short, so its loop sits mid-lane.
    assert_eq!(
        ids,
        [
            ("gw_in_W_0", 85.0),
            ("gw_in_S_0", 7.5),
            ("gw_out_E_0", 10.0)
        ]
    );
    // Lane-area detectors: both incoming lanes are shorter than the reach,
    // so they are covered whole, as is the outgoing one.
    let areas: Vec<(&str, f64, f64)> = s
        .lane_area_detectors
        .iter()
        .map(|d| (d.id.as_str(), d.start, d.end))
        .collect();
    assert_eq!(
        areas,
        [
            ("e2_in_W_0", 0.0, 95.0),
            ("e2_in_S_0", 0.0, 15.0),
            ("e2_out_E_0", 0.0, 95.0)
        ]
    );
    let w = &s.lane_area_detectors[0];
    assert_eq!(
        w.roles,
        [DetectorRole {
            tl: 0,
            side: LaneSide::Incoming
        }]
    );
    assert_eq!((w.speed_threshold, w.time_threshold), (0.1, 1.0));
    assert_eq!(w.period, None);
    // A shorter reach ends at the stop line and starts at the lane start.
    let short = generate_lane_area_detectors(&s.net, &s.controlled_tls, 30.0);
    assert_eq!((short[0].start, short[0].end), (65.0, 95.0));
    assert_eq!((short[2].start, short[2].end), (0.0, 30.0));
    assert_eq!(
        generate_lane_area_detectors(&s.net, &s.controlled_tls, GENERATED_E2_REACH),
        s.lane_area_detectors
    );
    assert_eq!(
        s.files(),
        [PathBuf::from("t.net.xml"), PathBuf::from("t.rou.xml")]
    );
}

#[test]
fn precedence_toml_over_sumocfg_over_defaults() {
    let tmp = small_scenario();
    write(
        tmp.path(),
        "t.sumocfg",
        r#"<configuration><input><net-file value="t.net.xml"/><route-files value="t.rou.xml"/></input>
           <time><begin value="100"/><end value="1000"/><step-length value="1"/></time>
           <processing><time-to-teleport value="-1"/></processing></configuration>"#,
    );
    let s = load(tmp.path()).unwrap();
    assert_eq!(
        (s.config.begin, s.config.end, s.config.step_length),
        (100.0, 1000.0, 1.0)
    );
    assert_eq!(s.config.time_to_teleport, Some(-1.0));
    write(
        tmp.path(),
        "scenario.toml",
        "name = \"small\"\nbegin = 0.0\ncontrolled = [\"J1\"]\n",
    );
    let s = load(tmp.path()).unwrap();
    assert_eq!(s.config.name, "small");
    assert_eq!(
        (s.config.begin, s.config.end, s.config.step_length),
        (0.0, 1000.0, 1.0)
    );
    assert_eq!(s.config.time_to_teleport, Some(-1.0), "from the .sumocfg");
    write(
        tmp.path(),
        "scenario.toml",
        "name = \"small\"\nbegin = 0.0\ncontrolled = [\"J1\"]\ntime_to_teleport = 120.0\n",
    );
    assert_eq!(
        load(tmp.path()).unwrap().config.time_to_teleport,
        Some(120.0)
    );
    write(
        tmp.path(),
        "scenario.toml",
        "name = \"small\"\nbegin = 0.0\ncontrolled = [\"J1\"]\n",
    );
    assert_eq!(
        s.files(),
        ["scenario.toml", "t.sumocfg", "t.net.xml", "t.rou.xml"].map(PathBuf::from)
    );
    let cfg = read_sumocfg(&tmp.path().join("t.sumocfg")).unwrap();
    assert_eq!(cfg.route_files, ["t.rou.xml"]);
}

#[test]
fn detectors_round_trip_through_an_additional_file() {
    let tmp = small_scenario();
    let net = read_net(&tmp.path().join("t.net.xml")).unwrap();
    let dets = vec![
        Detector {
            id: "d<1>".into(),
            lane: "W_0".into(),
            lane_index: net.lane("W_0").unwrap(),
            pos: 12.5,
        },
        Detector {
            id: "d2".into(),
            lane: "E_0".into(),
            lane_index: net.lane("E_0").unwrap(),
            pos: 80.0,
        },
    ];
    let path = tmp.path().join("gw.add.xml");
    write_detectors(&dets, &path).unwrap();
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(text.contains("file=\"NUL\""), "{text}");
    assert_eq!(read_detectors(&path, &net).unwrap(), dets);
    // Negative positions count from the lane end, as in SUMO.
    let p = write(
        tmp.path(),
        "neg.add.xml",
        r#"<additional><e1Detector id="n" lane="E_0" pos="-15" period="60" file="x.xml"/><poly id="p" shape="0,0 1,1"/></additional>"#,
    );
    assert_eq!(read_detectors(&p, &net).unwrap()[0].pos, 80.0);
}

// ---------------------------------------------------------------------------
// Broken inputs: every message names the file, the element and the line.

/// Asserts the error names `file`, `element` (substring) and `line`, and that
/// its message contains `says`.
fn assert_error(
    err: common::error::ScenarioError,
    file: &Path,
    element: &str,
    line: Option<u32>,
    says: &str,
) {
    let shown = err.to_string();
    assert_eq!(err.file, file, "{shown}");
    assert!(
        err.element.contains(element),
        "element {:?} lacks {element:?}: {shown}",
        err.element
    );
    assert_eq!(err.line, line, "{shown}");
    assert!(
        err.message.contains(says),
        "message lacks {says:?}: {shown}"
    );
    assert!(shown.contains(&file.display().to_string()), "{shown}");
}

fn broken_net(find: &str, replace: &str) -> (tempfile::TempDir, PathBuf, u32) {
    assert!(NET.contains(find), "fixture lacks {find}");
    let tmp = tempfile::tempdir().unwrap();
    let text = NET.replacen(find, replace, 1);
    let line = text[..text.find(replace).unwrap()].matches('\n').count() as u32 + 1;
    let p = write(tmp.path(), "b.net.xml", &text);
    (tmp, p, line)
}

#[test]
fn missing_attribute() {
    let (_t, p, line) = broken_net(
        r#"<lane id="E_0" index="0" speed="13.89" length="95.00""#,
        r#"<lane id="E_0" index="0" speed="13.89""#,
    );
    assert_error(
        read_net(&p).unwrap_err(),
        &p,
        r#"<lane id="E_0" index="0">"#,
        Some(line),
        "`length`",
    );
}

#[test]
fn bad_number() {
    let (_t, p, line) = broken_net(r#"length="15.00""#, r#"length="fifteen""#);
    assert_error(
        read_net(&p).unwrap_err(),
        &p,
        r#"<lane id="S_0""#,
        Some(line),
        "\"fifteen\" is not a finite number",
    );
}

#[test]
fn bad_boolean() {
    let (_t, p, line) = broken_net(r#"acceleration="1""#, r#"acceleration="maybe""#);
    assert_error(
        read_net(&p).unwrap_err(),
        &p,
        r#"<lane id="X_0""#,
        Some(line),
        "acceleration=\"maybe\": expected a boolean",
    );
}

#[test]
fn negative_length() {
    let (_t, p, line) = broken_net(r#"length="15.00""#, r#"length="-15""#);
    assert_error(
        read_net(&p).unwrap_err(),
        &p,
        r#"<lane id="S_0""#,
        Some(line),
        "non-negative length",
    );
}

#[test]
fn unknown_lane_in_connection() {
    let (_t, p, line) = broken_net(
        r#"<connection from="S" to="E" fromLane="0""#,
        r#"<connection from="S" to="E" fromLane="3""#,
    );
    assert_error(
        read_net(&p).unwrap_err(),
        &p,
        r#"<connection from="S" to="E" fromLane="3" toLane="0">"#,
        Some(line),
        "S_3",
    );
}

#[test]
fn link_index_beyond_the_traffic_light() {
    let (_t, p, line) = broken_net(r#"tl="J1" linkIndex="1""#, r#"tl="J1" linkIndex="2""#);
    assert_error(
        read_net(&p).unwrap_err(),
        &p,
        r#"<connection from="S" to="E""#,
        Some(line),
        "linkIndex",
    );
}

#[test]
fn a_later_program_for_a_traffic_light_replaces_the_earlier() {
    // SUMO runs the program loaded last; so does greenwave.
    let (_t, p, _line) = broken_net(
        r#"    <junction id="A""#,
        "    <tlLogic id=\"J1\" type=\"static\" programID=\"night\" offset=\"0\"><phase duration=\"60\" state=\"GG\"/></tlLogic>\n    <junction id=\"A\"",
    );
    let net = read_net(&p).unwrap();
    let tl = &net.tl_logics[net.tl_logic("J1").unwrap()];
    assert_eq!(tl.program_id, "night");
    assert_eq!(tl.phases.len(), 1);
    assert_eq!(net.tl_logics.iter().filter(|t| t.id == "J1").count(), 1);
}

#[test]
fn malformed_xml() {
    let (_t, p, line) = broken_net(
        r#"<edge id="X" from="D" to="B" priority="1">"#,
        r#"<edge id="X" from="D" to="B" priority="1"><oops"#,
    );
    let err = read_net(&p).unwrap_err();
    assert_eq!(err.file, p);
    assert!(err.message.contains("malformed XML"), "{err}");
    let l = err.line.expect("a line");
    assert!(
        l == line || l == line + 1,
        "line {l}, expected about {line}: {err}"
    );
}

fn broken_routes(routes: &str) -> (tempfile::TempDir, PathBuf, u32) {
    let tmp = small_scenario();
    let p = write(tmp.path(), "t.rou.xml", routes);
    let line = routes[..routes.find("BAD").unwrap_or(0)]
        .matches('\n')
        .count() as u32
        + 1;
    (tmp, p, line)
}

fn read_broken_routes(tmp: &Path, p: &Path) -> common::error::ScenarioError {
    let net = read_net(&tmp.join("t.net.xml")).unwrap();
    let mut demand = Default::default();
    read_routes(p, &net, &mut demand).unwrap_err()
}

#[test]
fn unknown_edge_in_route() {
    let (t, p, line) =
        broken_routes("<routes>\n  <route id=\"r\" edges=\"W NOPE\"/><!--BAD-->\n</routes>\n");
    assert_error(
        read_broken_routes(t.path(), &p),
        &p,
        r#"<route id="r">"#,
        Some(line),
        "\"NOPE\" does not exist",
    );
}

#[test]
fn unreachable_trip() {
    let (t, p, line) = broken_routes(
        "<routes>\n  <trip id=\"lost\" depart=\"0\" from=\"E\" to=\"X\"/><!--BAD-->\n</routes>\n",
    );
    assert_error(
        read_broken_routes(t.path(), &p),
        &p,
        r#"<trip id="lost" from="E" to="X">"#,
        Some(line),
        "no route from edge \"E\" to edge \"X\"",
    );
}

#[test]
fn flow_with_two_rates() {
    let (t, p, line) = broken_routes(
        "<routes>\n\n  <flow id=\"twice\" route=\"r\" begin=\"0\" end=\"60\" vehsPerHour=\"100\" period=\"5\"/><!--BAD-->\n  <route id=\"r\" edges=\"W E\"/>\n</routes>\n",
    );
    assert_error(
        read_broken_routes(t.path(), &p),
        &p,
        r#"<flow id="twice">"#,
        Some(line),
        "two rates",
    );
}

#[test]
fn multi_route_distribution_draws_a_route_per_vehicle() {
    let tmp = small_scenario();
    write(
        tmp.path(),
        "t.rou.xml",
        "<routes>\n  <routeDistribution id=\"rd\">\n    <route id=\"a\" edges=\"W E\" probability=\"3\"/>\n    <route id=\"b\" edges=\"S E\" probability=\"1\"/>\n  </routeDistribution>\n  <flow id=\"f\" route=\"rd\" begin=\"0\" end=\"3600\" period=\"1\"/>\n</routes>\n",
    );
    let s = load(tmp.path()).unwrap();
    assert!(s.unmodelled.is_empty(), "{:?}", s.unmodelled);
    let item = &s.demand.items[0];
    assert_eq!(item.route_mix.len(), 2);
    assert!((item.route_mix[0].1 - 0.75).abs() < 1e-12);
    let deps = expand_departures(&s, 5);
    let west = s.net.edge("W").unwrap();
    let via_west = deps
        .iter()
        .filter(|d| item.route_of(&d.id, 5)[0] == west)
        .count() as f64;
    let share = via_west / deps.len() as f64;
    // 3,600 draws of p = 0.75: σ ≈ 0.007.
    assert!((share - 0.75).abs() < 0.03, "share {share}");
    // The draw depends on the seed and the vehicle, not on anything else.
    assert_eq!(item.route_of("f.7", 5), item.route_of("f.7", 5));
}

#[test]
fn detector_beyond_its_lane() {
    let tmp = small_scenario();
    let p = write(
        tmp.path(),
        "d.add.xml",
        "<additional>\n  <inductionLoop id=\"far\" lane=\"S_0\" pos=\"40\" period=\"60\" file=\"NUL\"/>\n</additional>\n",
    );
    let net = read_net(&tmp.path().join("t.net.xml")).unwrap();
    assert_error(
        read_detectors(&p, &net).unwrap_err(),
        &p,
        r#"<inductionLoop id="far" lane="S_0">"#,
        Some(2),
        "15 m long",
    );
    // The loader reports the same, through the folder.
    assert_error(
        load(tmp.path()).unwrap_err(),
        &p,
        r#"id="far""#,
        Some(2),
        "beyond lane",
    );
}

#[test]
fn other_additional_elements_are_named_as_unmodelled() {
    let tmp = small_scenario();
    let p = write(
        tmp.path(),
        "d.add.xml",
        "<additional>\n  <poly id=\"p\" shape=\"0,0 1,1\"/>\n  <rerouter id=\"rr\" edges=\"W\"/>\n</additional>\n",
    );
    let net = read_net(&tmp.path().join("t.net.xml")).unwrap();
    let found = read_additional(&p, &net).unwrap();
    assert_eq!(found.unmodelled.len(), 1, "{:?}", found.unmodelled);
    let e = found.unmodelled[0].clone();
    assert!(e.unmodelled);
    assert_error(e, &p, r#"<rerouter id="rr">"#, Some(3), "not modelled");
    // The folder loads (SUMO runs it) and names the rerouter.
    let s = load(tmp.path()).unwrap();
    assert_eq!(s.unmodelled.len(), 1);
}

#[test]
fn unknown_scenario_toml_field() {
    let tmp = small_scenario();
    let p = write(
        tmp.path(),
        "scenario.toml",
        "name = \"x\"\nepisode_lenght = 60.0\n",
    );
    assert_error(
        load(tmp.path()).unwrap_err(),
        &p,
        "`episode_lenght`",
        Some(2),
        "unknown field",
    );
}

#[test]
fn unknown_controlled_traffic_light() {
    let tmp = small_scenario();
    let p = write(
        tmp.path(),
        "scenario.toml",
        "name = \"x\"\n\ncontrolled = [\"J9\"]\n",
    );
    assert_error(
        load(tmp.path()).unwrap_err(),
        &p,
        "`controlled`",
        Some(3),
        "\"J9\"",
    );
}

#[test]
fn bad_scenario_toml_value_names_the_key() {
    let tmp = small_scenario();
    let p = write(
        tmp.path(),
        "scenario.toml",
        "name = \"x\"\nend = \"late\"\n",
    );
    assert_error(load(tmp.path()).unwrap_err(), &p, "`end`", Some(2), "");
    let p = write(tmp.path(), "scenario.toml", "begin = 100.0\nend = 50.0\n");
    assert_error(
        load(tmp.path()).unwrap_err(),
        &p,
        "`end`",
        Some(2),
        "after begin",
    );
}

#[test]
fn route_files_add_up_and_share_definitions() {
    let tmp = small_scenario();
    std::fs::remove_file(tmp.path().join("t.rou.xml")).unwrap();
    write(
        tmp.path(),
        "a.rou.xml",
        r#"<routes><vType id="slow" maxSpeed="5"/><route id="r" edges="W E"/>
           <vehicle id="a0" type="slow" route="r" depart="1"/></routes>"#,
    );
    write(
        tmp.path(),
        "b.rou.xml",
        r#"<routes><vehicle id="b0" type="slow" route="r" depart="0"/></routes>"#,
    );
    let s = load(tmp.path()).unwrap();
    assert_eq!(s.config.route_files, ["a.rou.xml", "b.rou.xml"]);
    let ids: Vec<_> = expand_departures(&s, 0).into_iter().map(|d| d.id).collect();
    assert_eq!(ids, ["b0", "a0"], "sorted by departure time across files");
    assert_eq!(s.demand.vtypes[s.demand.items[1].vtype].max_speed, 5.0);

    let p = write(
        tmp.path(),
        "b.rou.xml",
        "<routes>\n<vehicle id=\"a0\" route=\"r\" depart=\"0\"/>\n</routes>",
    );
    assert_error(
        load(tmp.path()).unwrap_err(),
        &p,
        r#"<vehicle id="a0">"#,
        Some(2),
        "duplicate vehicle id",
    );
}

// ---------------------------------------------------------------------------
// Lane-area detectors (E2).

#[test]
fn lane_area_detectors_in_each_of_sumos_forms() {
    let tmp = small_scenario();
    let net = read_net(&tmp.path().join("t.net.xml")).unwrap();
    let p = write(
        tmp.path(),
        "e2.add.xml",
        r#"<additional>
    <inductionLoop id="loop" lane="W_0" pos="50" period="60" file="NUL"/>
    <laneAreaDetector id="a" lane="W_0" pos="10" length="50" period="60" file="a.xml"/>
    <e2Detector id="b" lane="W_0" endPos="-5" length="30" freq="30" file="b.xml"/>
    <laneAreaDetector id="c" lane="E_0" pos="0" endPos="-0.05" file="c.xml"/>
    <laneAreaDetector id="d" lanes="S_0" speedThreshold="0.1" timeThreshold="2" jamThreshold="5" file="d.xml"/>
    <laneAreaDetector id="e" lane="X_0" pos="5" file="e.xml" tl="J1" detectPersons="none"/>
    <laneAreaDetector id="f" lane="S_0" length="15" file="f.xml"/>
    <laneAreaDetector id="g" lane="S_0" pos="3" endPos="40" friendlyPos="true" file="g.xml"/>
    <laneAreaDetector id="h" lane="W_0" pos="10" endPos="20" length="30" file="h.xml"/>
</additional>
"#,
    );
    let add = read_additional(&p, &net).unwrap();
    assert_eq!(add.loops.len(), 1);
    assert_eq!(read_lane_area_detectors(&p, &net).unwrap(), add.areas);
    let got: Vec<(&str, &str, f64, f64, Option<f64>)> = add
        .areas
        .iter()
        .map(|d| (d.id.as_str(), d.lane.as_str(), d.start, d.end, d.period))
        .collect();
    assert_eq!(
        got,
        [
            ("a", "W_0", 10.0, 60.0, Some(60.0)),
            // endPos counts from the lane end; length reaches upstream.
            ("b", "W_0", 60.0, 90.0, Some(30.0)),
            // Within SUMO's 0.1 m of the lane end: snapped onto it.
            ("c", "E_0", 0.0, 95.0, None),
            ("d", "S_0", 0.0, 15.0, None),
            ("e", "X_0", 5.0, 50.0, None),
            ("f", "S_0", 0.0, 15.0, None),
            // friendlyPos moves the end onto the lane.
            ("g", "S_0", 3.0, 15.0, None),
            // With pos and length, SUMO ignores endPos.
            ("h", "W_0", 10.0, 40.0, None),
        ]
    );
    let a = &add.areas[0];
    assert_eq!(
        (a.speed_threshold, a.time_threshold, a.jam_threshold),
        (
            SUMO_E2_SPEED_THRESHOLD,
            SUMO_E2_TIME_THRESHOLD,
            SUMO_E2_JAM_THRESHOLD
        )
    );
    assert!((SUMO_E2_SPEED_THRESHOLD - 5.0 / 3.6).abs() < 1e-6);
    let d = &add.areas[3];
    assert_eq!(
        (d.speed_threshold, d.time_threshold, d.jam_threshold),
        (0.1, 2.0, 5.0)
    );
    let incoming = DetectorRole {
        tl: 0,
        side: LaneSide::Incoming,
    };
    let outgoing = DetectorRole {
        tl: 0,
        side: LaneSide::Outgoing,
    };
    assert_eq!(a.roles, [incoming]);
    assert_eq!(add.areas[2].roles, [outgoing]);
    // X leads to a dead end, past no traffic light.
    assert!(add.areas[4].roles.is_empty());
}

#[test]
fn lane_area_detectors_round_trip_through_an_additional_file() {
    let tmp = small_scenario();
    let s = load(tmp.path()).unwrap();
    let path = tmp.path().join("gw.e2.add.xml");
    write_lane_area_detectors_with_period(&s.lane_area_detectors, &path, 10.0).unwrap();
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(text.contains(r#"<laneAreaDetector id="e2_in_W_0" lane="W_0" pos="0" endPos="95" period="10" speedThreshold="0.1" timeThreshold="1" jamThreshold="10" file="NUL"/>"#), "{text}");
    let back = read_lane_area_detectors(&path, &s.net).unwrap();
    let mut expected = s.lane_area_detectors.clone();
    for d in &mut expected {
        d.period = Some(10.0);
    }
    assert_eq!(back, expected);
    // Loaded with the scenario, they replace the generated ones, while the
    // loops (none in the file) are still generated.
    let s2 = load(tmp.path()).unwrap();
    assert_eq!(s2.lane_area_detectors, expected);
    assert_eq!(s2.detectors, s.detectors);
    assert_eq!(s2.config.additional_files, ["gw.e2.add.xml"]);
}

#[test]
fn a_folder_with_loops_only_still_gets_lane_area_detectors() {
    let tmp = small_scenario();
    write(
        tmp.path(),
        "loops.add.xml",
        r#"<additional><inductionLoop id="mine" lane="W_0" pos="50" period="60" file="NUL"/></additional>"#,
    );
    let s = load(tmp.path()).unwrap();
    assert_eq!(s.detectors.len(), 1);
    assert_eq!(s.lane_area_detectors.len(), 3);
}

/// Writes `element` as the only child of an additional file (on line 2)
/// and reads it.
fn broken_area(element: &str) -> (tempfile::TempDir, PathBuf, common::error::ScenarioError) {
    let tmp = small_scenario();
    let p = write(
        tmp.path(),
        "e2.add.xml",
        &format!("<additional>\n    {element}\n</additional>\n"),
    );
    let net = read_net(&tmp.path().join("t.net.xml")).unwrap();
    let err = read_lane_area_detectors(&p, &net).unwrap_err();
    (tmp, p, err)
}

#[test]
fn lane_area_detector_on_a_missing_lane() {
    let (tmp, p, err) =
        broken_area(r#"<laneAreaDetector id="m" lane="Q_0" pos="0" length="10" file="NUL"/>"#);
    assert_error(
        err,
        &p,
        r#"<laneAreaDetector id="m" lane="Q_0">"#,
        Some(2),
        "attribute `lane`=\"Q_0\" names a lane the network does not have",
    );
    // The loader reports the same, through the folder.
    assert_error(
        load(tmp.path()).unwrap_err(),
        &p,
        r#"id="m""#,
        Some(2),
        "\"Q_0\"",
    );
}

#[test]
fn lane_area_detector_errors_name_the_value_and_what_was_expected() {
    let cases: &[(&str, &str, &str)] = &[
        (
            r#"<laneAreaDetector id="x" pos="0" length="10"/>"#,
            r#"<laneAreaDetector id="x">"#,
            "missing required attribute `lane`",
        ),
        (
            r#"<laneAreaDetector id="x" lane="S_0" pos="5" length="20"/>"#,
            r#"<laneAreaDetector id="x" lane="S_0">"#,
            "attribute `length`=\"20\" from position 5 m runs 10 m past the end of lane \"S_0\", which is 15 m long",
        ),
        (
            r#"<laneAreaDetector id="x" lane="S_0" endPos="10" length="20"/>"#,
            r#"id="x""#,
            "starts 10 m before lane \"S_0\" begins",
        ),
        (
            r#"<laneAreaDetector id="x" lane="S_0" pos="0" endPos="40"/>"#,
            r#"id="x""#,
            "attribute `endPos`=\"40\" lies off lane \"S_0\", which is 15 m long; expected a position in (-15, 15]",
        ),
        (
            r#"<laneAreaDetector id="x" lane="S_0" pos="-20" endPos="10"/>"#,
            r#"id="x""#,
            "attribute `pos`=\"-20\" lies off lane \"S_0\", which is 15 m long; expected a position in [-15, 15)",
        ),
        (
            r#"<laneAreaDetector id="x" lane="W_0" pos="10" endPos="5"/>"#,
            r#"id="x""#,
            "covers [10, 5] m of lane \"W_0\"; expected its start (`pos`) before its end (`endPos`)",
        ),
        (
            r#"<laneAreaDetector id="x" lane="W_0" length="10"/>"#,
            r#"id="x""#,
            "attribute `length`=\"10\" without `pos` or `endPos`",
        ),
        (
            r#"<laneAreaDetector id="x" lane="W_0" pos="0" length="-3"/>"#,
            r#"id="x""#,
            "attribute `length`=\"-3\" must be positive (in m)",
        ),
        (
            r#"<laneAreaDetector id="x" lanes="W_0 E_0" pos="0" endPos="10"/>"#,
            r#"<laneAreaDetector id="x">"#,
            "attribute `lanes`=\"W_0 E_0\" names 2 lanes",
        ),
        (
            r#"<laneAreaDetector id="x" lane="W_0" vTypes="bus"/>"#,
            r#"id="x""#,
            "attribute `vTypes`=\"bus\" makes SUMO count only some vehicles",
        ),
        (
            r#"<laneAreaDetector id="x" lane="W_0" detectPersons="walk"/>"#,
            r#"id="x""#,
            "attribute `detectPersons`=\"walk\"",
        ),
        (
            r#"<laneAreaDetector id="x" lane="W_0" speedThreshold="-1"/>"#,
            r#"id="x""#,
            "attribute `speedThreshold`=\"-1\" must be non-negative (in m/s)",
        ),
        (
            r#"<laneAreaDetector id="x" lane="W_0" period="0"/>"#,
            r#"id="x""#,
            "attribute `period`=\"0\" must be positive (in s)",
        ),
        (
            r#"<laneAreaDetector id="x" lane="W_0" timeThreshold="soon"/>"#,
            r#"id="x""#,
            "attribute `timeThreshold`=\"soon\" is not a finite number",
        ),
    ];
    for (element, shown, says) in cases {
        let (_tmp, p, err) = broken_area(element);
        assert_error(err, &p, shown, Some(2), says);
    }
}

#[test]
fn duplicate_lane_area_detector_ids() {
    let tmp = small_scenario();
    let net = read_net(&tmp.path().join("t.net.xml")).unwrap();
    let p = write(
        tmp.path(),
        "a.add.xml",
        "<additional>\n  <laneAreaDetector id=\"d\" lane=\"W_0\"/>\n  <laneAreaDetector id=\"d\" lane=\"E_0\"/>\n</additional>\n",
    );
    assert_error(
        read_lane_area_detectors(&p, &net).unwrap_err(),
        &p,
        r#"<laneAreaDetector id="d" lane="E_0">"#,
        Some(3),
        "duplicate lane-area detector id \"d\"",
    );
    // Across files, the loader names the second file. A loop may share an
    // id with a lane-area detector: SUMO keeps one list per kind.
    write(
        tmp.path(),
        "a.add.xml",
        r#"<additional><laneAreaDetector id="d" lane="W_0"/><inductionLoop id="d" lane="W_0" pos="5"/></additional>"#,
    );
    let b = write(
        tmp.path(),
        "b.add.xml",
        r#"<additional><laneAreaDetector id="d" lane="E_0"/></additional>"#,
    );
    assert_error(
        load(tmp.path()).unwrap_err(),
        &b,
        r#"<laneAreaDetector id="d">"#,
        None,
        "duplicate detector id",
    );
}

#[test]
fn phase_timing_comes_from_scenario_toml_and_is_checked() {
    let tmp = small_scenario();
    write(
        tmp.path(),
        "scenario.toml",
        "name = \"x\"\ndecision_interval = 15.0\nmax_green = 45.0\nmax_red = 90.0\n",
    );
    let sc = load(tmp.path()).unwrap();
    let t = sc.config.phase_timing();
    assert_eq!(
        (t.decision_interval, t.min_green, t.max_green, t.max_red),
        (15.0, 5.0, 45.0, 90.0)
    );
    let p = write(tmp.path(), "scenario.toml", "name = \"x\"\nmax_red = 4.0\n");
    assert_error(
        load(tmp.path()).unwrap_err(),
        &p,
        "`max_red`",
        Some(2),
        "0 (no bound) or at least one decision interval (10 s)",
    );
    // Off against a default: the error names the key the file sets.
    let p = write(
        tmp.path(),
        "scenario.toml",
        "name = \"x\"\n\nmin_green = 70.0\n",
    );
    assert_error(
        load(tmp.path()).unwrap_err(),
        &p,
        "`min_green`",
        Some(3),
        "at least min_green (70 s)",
    );
    let p = write(tmp.path(), "scenario.toml", "decision_interval = 0.5\n");
    assert_error(
        load(tmp.path()).unwrap_err(),
        &p,
        "`decision_interval`",
        Some(1),
        "at least one simulation step",
    );
}

// Constructs of published SUMO scenarios (the eclipse-sumo wheel's games,
// sumo-rl's networks): each hand-built on the small network above.

fn gzip(text: &str) -> Vec<u8> {
    use std::io::Write;
    let mut enc = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::default());
    enc.write_all(text.as_bytes()).unwrap();
    enc.finish().unwrap()
}

#[test]
fn gzip_compressed_files_read_as_the_plain_ones() {
    let tmp = tempfile::tempdir().unwrap();
    std::fs::write(tmp.path().join("t.net.xml.gz"), gzip(NET)).unwrap();
    std::fs::write(tmp.path().join("t.rou.xml.gz"), gzip(ROUTES)).unwrap();
    let zipped = load(tmp.path()).unwrap();
    let plain = load(small_scenario().path()).unwrap();
    assert_eq!(zipped.config.net_file, "t.net.xml.gz");
    assert_eq!(zipped.net.edges.len(), plain.net.edges.len());
    assert_eq!(zipped.net.connections.len(), plain.net.connections.len());
    assert_eq!(zipped.demand.items.len(), plain.demand.items.len());
    assert_eq!(expand_departures(&zipped, 3), expand_departures(&plain, 3));
}

#[test]
fn programs_and_demand_in_additional_files_with_any_root() {
    let tmp = tempfile::tempdir().unwrap();
    write(tmp.path(), "t.net.xml", NET);
    // A `<tlLogics>` root (netconvert's --tllogic-output) replaces the
    // network's program; an `<add>` root holds demand, some of it inside a
    // `<routes>` container, as sumo-rl's 4x4loop writes it.
    write(
        tmp.path(),
        "p.tll.xml",
        "<tlLogics>\n  <tlLogic id=\"J1\" type=\"static\" programID=\"new\" offset=\"0\">\n    <phase duration=\"40\" state=\"GY\"/>\n    <phase duration=\"10\" state=\"rG\"/>\n  </tlLogic>\n</tlLogics>\n",
    );
    write(
        tmp.path(),
        "d.add.xml",
        "<add>\n  <routes>\n    <route id=\"r\" edges=\"W E\"/>\n  </routes>\n  <flow id=\"f\" route=\"r\" begin=\"0\" end=\"100\" period=\"10\"/>\n</add>\n",
    );
    write(
        tmp.path(),
        "t.sumocfg",
        "<configuration><input><net-file value=\"t.net.xml\"/><additional-files value=\"p.tll.xml,d.add.xml\"/></input>\n<time><end value=\"200\"/></time><processing><ignore-route-errors value=\"true\"/></processing>\n<gui_only><osg-view value=\"true\"/></gui_only></configuration>\n",
    );
    let s = load(tmp.path()).unwrap();
    assert!(s.config.route_files.is_empty());
    assert!(s.unmodelled.is_empty(), "{:?}", s.unmodelled);
    let tl = &s.net.tl_logics[0];
    assert_eq!(tl.program_id, "new");
    assert_eq!(
        tl.phases[0].state, "GY",
        "`Y` is one of SUMO's signal letters"
    );
    assert_eq!(s.demand.items.len(), 1);
    assert_eq!(expand_departures(&s, 1).len(), 10);
    // The .sumocfg's simulation options go on to SUMO; the GUI's do not.
    assert_eq!(
        s.config.sumo_options,
        vec![("ignore-route-errors".to_string(), "true".to_string())]
    );
}

#[test]
fn a_program_for_a_light_the_network_lacks_is_refused() {
    let tmp = small_scenario();
    let p = write(
        tmp.path(),
        "p.add.xml",
        "<additional>\n  <tlLogic id=\"NOPE\" programID=\"1\" offset=\"0\"><phase duration=\"5\" state=\"G\"/></tlLogic>\n</additional>\n",
    );
    assert_error(
        load(tmp.path()).unwrap_err(),
        &p,
        r#"<tlLogic id="NOPE">"#,
        Some(2),
        "does not define",
    );
}

#[test]
fn vtype_distribution_draws_a_type_per_vehicle() {
    let tmp = small_scenario();
    write(
        tmp.path(),
        "t.rou.xml",
        "<routes>\n  <vTypeDistribution id=\"DEFAULT_VEHTYPE\">\n    <vType id=\"car\" probability=\"3\"/>\n    <vType id=\"lorry\" vClass=\"truck\" probability=\"1\"/>\n  </vTypeDistribution>\n  <flow id=\"f\" begin=\"0\" end=\"4000\" period=\"1\"><route edges=\"W E\"/></flow>\n</routes>\n",
    );
    let s = load(tmp.path()).unwrap();
    let item = &s.demand.items[0];
    let car = s.demand.vtypes.iter().position(|v| v.id == "car").unwrap();
    let lorry = s
        .demand
        .vtypes
        .iter()
        .position(|v| v.id == "lorry")
        .unwrap();
    assert_eq!(item.vtype_mix, vec![(car, 0.75), (lorry, 0.25)]);
    let deps = expand_departures(&s, 9);
    let lorries = deps
        .iter()
        .filter(|d| item.vtype_of(&d.id, 9) == lorry)
        .count() as f64;
    // 4,000 draws of p = 0.25: σ ≈ 0.007.
    assert!((lorries / deps.len() as f64 - 0.25).abs() < 0.03);
    assert!(s.demand.vtypes[lorry].length > 7.0, "truck defaults");
}

#[test]
fn exponential_periods_are_a_poisson_process() {
    let tmp = small_scenario();
    write(
        tmp.path(),
        "t.rou.xml",
        "<routes>\n  <route id=\"r\" edges=\"W E\"/>\n  <flow id=\"f\" route=\"r\" begin=\"0\" end=\"3600\" period=\"exp(0.1)\"/>\n</routes>\n",
    );
    let s = load(tmp.path()).unwrap();
    assert_eq!(
        s.demand.items[0].kind,
        DemandKind::Flow {
            begin: 0.0,
            end: 3600.0,
            rate: FlowRate::Exponential(0.1)
        }
    );
    let counts: Vec<usize> = (0..5)
        .map(|seed| expand_departures(&s, seed).len())
        .collect();
    for &n in &counts {
        // Poisson, mean 360, σ 19: within 4σ.
        assert!((n as f64 - 360.0).abs() < 76.0, "{counts:?}");
    }
    assert!(
        counts.windows(2).any(|w| w[0] != w[1]),
        "the seed changes the draws: {counts:?}"
    );
    let deps = expand_departures(&s, 0);
    assert!(deps.windows(2).all(|w| w[0].depart <= w[1].depart));
}

#[test]
fn internal_lanes_numbered_zero_by_older_netconvert_read_in_file_order() {
    let text = NET.replacen(
        r#"<edge id=":J1_1" function="internal">
        <lane id=":J1_1_0" index="0" speed="8.00" length="7.00" shape="100,-5 105,0"/>"#,
        r#"<edge id=":J1_1" function="internal">
        <lane id=":J1_1_0" index="0" speed="8.00" length="7.00" shape="100,-5 105,0"/>
        <lane id=":J1_1_1" index="0" speed="8.00" length="7.00" shape="101,-5 106,0"/>"#,
        1,
    );
    assert_ne!(text, NET);
    let tmp = tempfile::tempdir().unwrap();
    let p = write(tmp.path(), "t.net.xml", &text);
    let net = read_net(&p).unwrap();
    let e = &net.edges[net.edge(":J1_1").unwrap()];
    let ids: Vec<&str> = e.lanes.iter().map(|&l| net.lanes[l].id.as_str()).collect();
    assert_eq!(ids, [":J1_1_0", ":J1_1_1"]);
    assert_eq!(net.lanes[e.lanes[1]].index, 1);
    // A normal edge with a gap in its numbering stays an error.
    let (_t, p, _) = broken_net(r#"<lane id="W_1" index="1""#, r#"<lane id="W_1" index="2""#);
    assert!(read_net(&p).unwrap_err().message.contains("gap"));
}

#[test]
fn what_the_engine_does_not_model_loads_and_is_named() {
    let tmp = small_scenario();
    let routes = write(
        tmp.path(),
        "t.rou.xml",
        "<routes>\n  <route id=\"r\" edges=\"W E\"/>\n  <vType id=\"train\" vClass=\"rail\"/>\n  <vehicle id=\"ok\" route=\"r\" depart=\"0\"/>\n  <vehicle id=\"stops\" route=\"r\" depart=\"1\"><stop lane=\"E_0\" duration=\"20\"/></vehicle>\n  <vehicle id=\"rail\" type=\"train\" route=\"r\" depart=\"2\"/>\n  <person id=\"p\" depart=\"0\"><walk edges=\"W E\"/></person>\n</routes>\n",
    );
    let add = write(
        tmp.path(),
        "s.add.xml",
        "<additional>\n  <busStop id=\"bs\" lane=\"E_0\" startPos=\"10\" endPos=\"30\"/>\n  <tlLogic id=\"J1\" type=\"delay_based\" programID=\"a\" offset=\"0\"><phase duration=\"30\" minDur=\"5\" maxDur=\"50\" state=\"Gr\"/><phase duration=\"30\" state=\"rG\"/></tlLogic>\n</additional>\n",
    );
    let s = load(tmp.path()).unwrap();
    let at: Vec<(PathBuf, Option<u32>)> = s
        .unmodelled
        .iter()
        .map(|e| (e.file.clone(), e.line))
        .collect();
    for want in [
        (add.clone(), Some(3)),    // the delay-based program
        (routes.clone(), Some(3)), // the rail type
        (routes.clone(), Some(5)), // the vehicle with a stop
        (routes.clone(), Some(7)), // the person
        (add.clone(), Some(2)),    // the bus stop
    ] {
        assert!(at.contains(&want), "{want:?} not in {:#?}", s.unmodelled);
    }
    assert!(s
        .unmodelled
        .iter()
        .all(|e| e.unmodelled && e.message.contains("not modelled")));
    // What the engine models stays: the plain vehicle.
    assert_eq!(s.demand.items.len(), 1);
    assert_eq!(s.demand.items[0].id, "ok");
    // Malformed input is still an error, not a construct to skip.
    write(
        tmp.path(),
        "t.rou.xml",
        "<routes>\n  <vehicle id=\"bad\" route=\"nowhere\" depart=\"0\"/>\n</routes>\n",
    );
    let e = load(tmp.path()).unwrap_err();
    assert!(!e.unmodelled && e.message.contains("names no route"), "{e}");
}
