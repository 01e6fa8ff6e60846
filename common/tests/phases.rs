//! The `phases` mode's pure parts on a hand-written four-arm junction: the
//! phase structure of its program, the timing guards, and the classical
//! controllers on hand-set detector readings.

use std::collections::HashMap;

use common::lane_area::generate_lane_area_detectors;
use common::measures::LaneAreaStep;
use common::model::{DetectorRole, LaneAreaDetector, LaneSide, Net};
use common::phases::pressure::{
    best_allowed, greedy, max_pressure, pressures, waves, JunctionReadings, LaneReading,
};
use common::phases::program::{yellowed, PhaseTiming, ProgramPhases};
use common::phases::starvation::{pick_allowed, RedClock};
use common::sumo::net::read_net;

/// Junction C with four arms. Links: 0 north → south, 1 south → north
/// (both straight), 2 east → west, 3 west → east (lane 0), 4 west → north
/// (left, from lane 1), 5 a pedestrian crossing. Green NS (phase 0), its
/// yellow and an all-red, green EW (phase 3), its yellow.
const CROSS: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<net version="1.9">
    <edge id=":C_c0" function="crossing" crossingEdges="e_in w_out">
        <lane id=":C_c0_0" index="0" speed="1.00" length="8.00" shape="4,4 4,-4"/>
    </edge>
    <edge id=":C_w0" function="walkingarea">
        <lane id=":C_w0_0" index="0" speed="1.00" length="2.00" shape="4,4 5,5"/>
    </edge>
    <edge id="n_in" from="N" to="C" priority="1">
        <lane id="n_in_0" index="0" speed="13.89" length="200.00" shape="-2,200 -2,5"/>
    </edge>
    <edge id="n_out" from="C" to="N" priority="1">
        <lane id="n_out_0" index="0" speed="13.89" length="150.00" shape="2,5 2,155"/>
    </edge>
    <edge id="s_in" from="S" to="C" priority="1">
        <lane id="s_in_0" index="0" speed="13.89" length="200.00" shape="2,-200 2,-5"/>
    </edge>
    <edge id="s_out" from="C" to="S" priority="1">
        <lane id="s_out_0" index="0" speed="13.89" length="150.00" shape="-2,-5 -2,-155"/>
    </edge>
    <edge id="e_in" from="E" to="C" priority="1">
        <lane id="e_in_0" index="0" speed="13.89" length="60.00" shape="65,2 5,2"/>
    </edge>
    <edge id="e_out" from="C" to="E" priority="1">
        <lane id="e_out_0" index="0" speed="13.89" length="150.00" shape="5,-2 155,-2"/>
    </edge>
    <edge id="w_in" from="W" to="C" priority="1">
        <lane id="w_in_0" index="0" speed="13.89" length="200.00" shape="-200,-2 -5,-2"/>
        <lane id="w_in_1" index="1" speed="13.89" length="200.00" shape="-200,1 -5,1"/>
    </edge>
    <edge id="w_out" from="C" to="W" priority="1">
        <lane id="w_out_0" index="0" speed="13.89" length="150.00" shape="-5,2 -155,2"/>
    </edge>
    <tlLogic id="C" type="static" programID="0" offset="0">
        <phase duration="30" state="GGrrrG"/>
        <phase duration="3"  state="yyrrrr"/>
        <phase duration="2"  state="rrrrrr"/>
        <phase duration="25" state="rrGGgr"/>
        <phase duration="3"  state="rryyyr"/>
    </tlLogic>
    <junction id="C" type="traffic_light" x="0" y="0" incLanes="n_in_0 s_in_0 e_in_0 w_in_0 w_in_1" intLanes=""/>
    <junction id="N" type="dead_end" x="0" y="200" incLanes="n_out_0" intLanes=""/>
    <junction id="S" type="dead_end" x="0" y="-200" incLanes="s_out_0" intLanes=""/>
    <junction id="E" type="dead_end" x="65" y="0" incLanes="e_out_0" intLanes=""/>
    <junction id="W" type="dead_end" x="-200" y="0" incLanes="w_out_0" intLanes=""/>
    <connection from="n_in" to="s_out" fromLane="0" toLane="0" tl="C" linkIndex="0" dir="s" state="o"/>
    <connection from="s_in" to="n_out" fromLane="0" toLane="0" tl="C" linkIndex="1" dir="s" state="o"/>
    <connection from="e_in" to="w_out" fromLane="0" toLane="0" tl="C" linkIndex="2" dir="s" state="o"/>
    <connection from="w_in" to="e_out" fromLane="0" toLane="0" tl="C" linkIndex="3" dir="s" state="o"/>
    <connection from="w_in" to="n_out" fromLane="1" toLane="0" tl="C" linkIndex="4" dir="l" state="o"/>
    <connection from=":C_w0" to=":C_c0" fromLane="0" toLane="0" tl="C" linkIndex="5" dir="s" state="o"/>
</net>
"#;

fn read(text: &str) -> (tempfile::TempDir, Net) {
    let tmp = tempfile::tempdir().unwrap();
    let path = tmp.path().join("cross.net.xml");
    std::fs::write(&path, text).unwrap();
    let net = read_net(&path).unwrap_or_else(|e| panic!("{e}"));
    (tmp, net)
}

fn lanes(net: &Net, ids: &[&str]) -> Vec<usize> {
    ids.iter().map(|id| net.lane(id).unwrap()).collect()
}

#[test]
fn green_phases_their_movements_and_inter_phases() {
    let (_tmp, net) = read(CROSS);
    let p = ProgramPhases::new(&net, 0);
    assert_eq!(p.greens.iter().map(|g| g.phase).collect::<Vec<_>>(), [0, 3]);
    let links =
        |k: usize| -> Vec<u32> { p.greens[k].movements.iter().map(|m| m.link_index).collect() };
    // The crossing (link 5) is green in NS but carries no vehicles.
    assert_eq!(links(0), [0, 1]);
    assert_eq!(links(1), [2, 3, 4]);
    assert_eq!(p.greens[0].in_lanes, lanes(&net, &["n_in_0", "s_in_0"]));
    assert_eq!(p.greens[0].out_lanes, lanes(&net, &["s_out_0", "n_out_0"]));
    assert_eq!(
        p.greens[1].in_lanes,
        lanes(&net, &["e_in_0", "w_in_0", "w_in_1"])
    );
    assert_eq!(
        p.greens[1].out_lanes,
        lanes(&net, &["w_out_0", "e_out_0", "n_out_0"])
    );
    // NS → EW plays NS's yellow and the all-red; EW → NS wraps round the cycle.
    assert_eq!(p.inter_phases(0, 1), [1, 2]);
    assert_eq!(p.inter_phases(1, 0), [4]);
    assert!(p.inter_phases(1, 1).is_empty());
    let phases = &net.tl_logics[0].phases;
    assert_eq!(p.inter_phase_time(phases, 0, 1), 5.0);
    assert_eq!(p.inter_phase_time(phases, 1, 0), 3.0);
    assert_eq!(p.green_of_phase(3), Some(1));
    assert_eq!(p.green_of_phase(1), None);
    assert!(p.abrupt_links(0, 1).is_empty());
    assert!(p.abrupt_links(1, 0).is_empty());
}

/// Three greens, a 2 s green that belongs to the inter-phases, and a
/// yellow that keeps link 1 green because the next green keeps it too.
#[test]
fn short_greens_are_inter_phases_and_skipping_a_green_can_be_abrupt() {
    let program = r#"<tlLogic id="C" type="static" programID="0" offset="0">
        <phase duration="30" state="GGrrrr"/>
        <phase duration="3"  state="yGrrrr"/>
        <phase duration="20" state="rGGrrr"/>
        <phase duration="2"  state="rGrrrr"/>
        <phase duration="3"  state="ryrrrr"/>
        <phase duration="25" state="rrrGGr"/>
        <phase duration="3"  state="rrryyr"/>
    </tlLogic>"#;
    let start = CROSS.find("<tlLogic").unwrap();
    let end = CROSS.find("</tlLogic>").unwrap() + "</tlLogic>".len();
    let text = format!("{}{program}{}", &CROSS[..start], &CROSS[end..]);
    let (_tmp, net) = read(&text);
    let p = ProgramPhases::new(&net, 0);
    assert_eq!(
        p.greens.iter().map(|g| g.phase).collect::<Vec<_>>(),
        [0, 2, 5]
    );
    assert_eq!(p.inter_phases(0, 1), [1]);
    assert_eq!(p.inter_phases(0, 2), [1]);
    assert_eq!(p.inter_phases(1, 2), [3, 4]);
    assert_eq!(p.inter_phases(2, 0), [6]);
    // The program's yellow after green 0 keeps link 1 green for green 1;
    // jumping to green 2 instead stops link 1 without a yellow.
    assert!(p.abrupt_links(0, 1).is_empty());
    assert_eq!(p.abrupt_links(0, 2), [1]);
    assert!(p.abrupt_links(1, 0).is_empty());
    // The backends then yellow link 1 in that yellow phase themselves; a
    // switch to the next green shows the program's own states.
    assert_eq!(p.switch_states(0, 2), ["yyrrrr"]);
    assert_eq!(p.switch_states(0, 1), ["yGrrrr"]);
    // From green 1 to green 0: link 1 stays green through the short green
    // phase 3 (before the chain's yellow), turns yellow in phase 4; link 2,
    // which the program itself takes from green to red in phase 3, yellows
    // there.
    assert_eq!(p.switch_states(1, 0), ["rGyrrr", "ryrrrr"]);
    assert_eq!(p.switch_states(1, 2), ["rGyrrr", "ryrrrr"]);
    // A link red in the yellow phase and green after it goes to red.
    assert_eq!(
        yellowed(b"Grr", &[b"yrr", b"rGr"], b"rrG"),
        [b"yrr".to_vec(), b"rrr".to_vec()]
    );
    // Without a yellow phase the first inter-phase yellows.
    assert_eq!(
        yellowed(b"Grr", &[b"Grr", b"rrr"], b"rrG"),
        [b"yrr".to_vec(), b"rrr".to_vec()]
    );
    // A link the program's own yellow phase takes from green to red (as
    // published programs do) yellows there.
    assert_eq!(
        yellowed(b"GGr", &[b"yrr", b"rrr"], b"rrG"),
        [b"yyr".to_vec(), b"rrr".to_vec()]
    );
}

#[test]
fn timing_defaults_guards_and_validation() {
    let t = PhaseTiming::default();
    assert_eq!(
        (t.decision_interval, t.min_green, t.max_green),
        (10.0, 5.0, 60.0)
    );
    t.validate(0.75).unwrap();
    assert_eq!(t.decision_steps(0.75), 13);
    assert_eq!(t.decision_steps(1.0), 10);
    // Before min green only the current green; from max green any other.
    assert_eq!(t.allowed(1, 4.0, 3), [false, true, false]);
    assert_eq!(t.allowed(1, 5.0, 3), [true, true, true]);
    assert_eq!(t.allowed(1, 60.0, 3), [true, false, true]);
    // A program with one green keeps it whatever max green says.
    assert_eq!(t.allowed(0, 90.0, 1), [true]);
    assert_eq!(t.guard(1, 4.0, 2, 3), 1);
    assert_eq!(t.guard(1, 20.0, 2, 3), 2);
    assert_eq!(t.guard(1, 61.0, 1, 3), 2);
    assert_eq!(t.guard(2, 61.0, 2, 3), 0);
    assert_eq!(t.guard(2, 61.0, 1, 3), 1);

    let bad = |t: PhaseTiming| t.validate(1.0).unwrap_err();
    let e = bad(PhaseTiming {
        decision_interval: 0.5,
        ..t
    });
    assert_eq!(e.setting, "decision_interval");
    assert!(e.to_string().contains("0.5 s"), "{e}");
    assert!(
        e.to_string().contains("at least one simulation step"),
        "{e}"
    );
    let e = bad(PhaseTiming {
        min_green: -1.0,
        ..t
    });
    assert_eq!(e.setting, "min_green");
    let e = bad(PhaseTiming {
        min_green: 30.0,
        max_green: 20.0,
        ..t
    });
    assert_eq!(e.setting, "max_green");
    assert!(e.to_string().contains("at least min_green (30 s)"), "{e}");
    let e = bad(PhaseTiming {
        max_green: 8.0,
        min_green: 0.0,
        ..t
    });
    assert!(e.to_string().contains("decision interval"), "{e}");
    let e = bad(PhaseTiming {
        decision_interval: f64::NAN,
        ..t
    });
    assert_eq!(e.setting, "decision_interval");
    // Max red: 60 s by default; 0 is no bound, else at least one decision
    // interval.
    assert_eq!(t.max_red, 60.0);
    PhaseTiming { max_red: 0.0, ..t }.validate(1.0).unwrap();
    PhaseTiming { max_red: 10.0, ..t }.validate(1.0).unwrap();
    let e = bad(PhaseTiming { max_red: 9.0, ..t });
    assert_eq!(e.setting, "max_red");
    assert!(
        e.to_string()
            .contains("0 (no bound) or at least one decision interval (10 s)"),
        "{e}"
    );
    assert_eq!(bad(PhaseTiming { max_red: -5.0, ..t }).setting, "max_red");
    assert_eq!(
        bad(PhaseTiming {
            max_red: f64::INFINITY,
            ..t
        })
        .setting,
        "max_red"
    );
}

/// The starvation bound: a link is overdue once it has had no green for
/// max red with a vehicle on its lane's detector; only the greens serving
/// the longest-waiting one stay allowed, and a choice outside them falls
/// to the first of them after the current green.
#[test]
fn max_red_serves_the_longest_waiting_link_with_a_vehicle() {
    let (_tmp, net) = read(CROSS);
    let p = ProgramPhases::new(&net, 0);
    let mut clock = RedClock::new(&p, 0.0);
    // NS (green 0) shown until 20 s; EW's links have had no green since 0.
    clock.shown(&p, 0, 20.0);
    let nobody = readings(&net, &[], &[]);
    let west = readings(&net, &[("w_in_1", 0, 1)], &[]);
    assert_eq!(clock.overdue(&p, &west, 59.0, 60.0), None);
    assert_eq!(clock.overdue(&p, &nobody, 60.0, 60.0), None);
    // Link 4 (w_in_1 → north) is the one with a vehicle.
    assert_eq!(clock.overdue(&p, &west, 60.0, 60.0), Some((4, 0.0)));
    let mut allowed = vec![true, true];
    assert_eq!(clock.restrict(&p, &west, 60.0, 60.0, &mut allowed), Some(4));
    assert_eq!(allowed, [false, true]);
    assert_eq!(pick_allowed(&allowed, 0, 0), 1);
    // Min green holds NS: nothing to narrow to, the guards stand.
    let mut held = vec![true, false];
    assert_eq!(clock.restrict(&p, &west, 60.0, 60.0, &mut held), None);
    assert_eq!(held, [true, false]);
    assert_eq!(pick_allowed(&held, 0, 1), 0);
    // EW shown at 70 s: served; now NS (last at 20 s) waits longest.
    clock.shown(&p, 1, 70.0);
    let both = readings(&net, &[("n_in_0", 2, 0), ("e_in_0", 1, 0)], &[]);
    assert_eq!(clock.overdue(&p, &both, 80.0, 60.0), Some((0, 20.0)));
    assert_eq!(clock.overdue(&p, &both, 80.0, 61.0), None);
    // pick_allowed is the guards' rule: the wanted green if allowed, else
    // the first allowed from the current one on.
    assert_eq!(pick_allowed(&[true, false, true], 1, 1), 2);
    assert_eq!(pick_allowed(&[true, false, false], 2, 1), 0);
    assert_eq!(pick_allowed(&[false, false], 1, 0), 1);
}

/// Readings keyed by lane id: (halting, approaching).
fn readings(
    net: &Net,
    incoming: &[(&str, u32, u32)],
    outgoing: &[(&str, u32, u32)],
) -> JunctionReadings {
    let map = |v: &[(&str, u32, u32)]| -> HashMap<usize, LaneReading> {
        v.iter()
            .map(|&(id, halting, approaching)| {
                (
                    net.lane(id).unwrap(),
                    LaneReading {
                        halting,
                        approaching,
                    },
                )
            })
            .collect()
    };
    JunctionReadings {
        incoming: map(incoming),
        outgoing: map(outgoing),
    }
}

#[test]
fn max_pressure_weighs_queues_in_against_queues_out() {
    let (_tmp, net) = read(CROSS);
    let p = ProgramPhases::new(&net, 0);
    let all = [true, true];
    let inn = [
        ("n_in_0", 5, 0),
        ("s_in_0", 3, 1),
        ("e_in_0", 2, 9),
        ("w_in_0", 1, 0),
        ("w_in_1", 1, 0),
    ];
    let r = readings(&net, &inn, &[]);
    assert_eq!(pressures(&p, &r), [8, 4]);
    assert_eq!(max_pressure(&p, &r, &all), Some(0));
    // A queue on the south exit holds NS back: 8 − 7 < 4.
    let r = readings(&net, &inn, &[("s_out_0", 7, 0)]);
    assert_eq!(pressures(&p, &r), [1, 4]);
    assert_eq!(max_pressure(&p, &r, &all), Some(1));
    // The north exit is downstream of both greens (NS straight, EW left):
    // it counts once in each of their streams that lead there.
    let r = readings(&net, &inn, &[("n_out_0", 3, 0)]);
    assert_eq!(pressures(&p, &r), [5, 1]);
    // Only allowed greens are chosen; none allowed, no choice.
    assert_eq!(max_pressure(&p, &r, &[false, true]), Some(1));
    assert_eq!(max_pressure(&p, &r, &[false, false]), None);
    assert_eq!(max_pressure(&p, &r, &[true]), Some(0));
}

#[test]
fn ties_go_to_the_lowest_green_and_missing_detectors_read_empty() {
    let (_tmp, net) = read(CROSS);
    let p = ProgramPhases::new(&net, 0);
    // w_in_1 and every exit have no detector: they count as empty.
    let r = readings(
        &net,
        &[("n_in_0", 2, 0), ("e_in_0", 1, 0), ("w_in_0", 1, 0)],
        &[],
    );
    assert_eq!(pressures(&p, &r), [2, 2]);
    assert_eq!(max_pressure(&p, &r, &[true, true]), Some(0));
    assert_eq!(best_allowed(&[3, 7, 7], &[true, true, true]), Some(1));
    assert_eq!(best_allowed(&[-3, -7], &[true, true]), Some(0));
    assert_eq!(best_allowed(&[], &[]), None);
    let empty = JunctionReadings::default();
    assert_eq!(pressures(&p, &empty), [0, 0]);
    assert_eq!(greedy(&p, &empty, &[true, true]), Some(0));
}

#[test]
fn greedy_counts_queued_and_approaching_vehicles() {
    let (_tmp, net) = read(CROSS);
    let p = ProgramPhases::new(&net, 0);
    let r = readings(
        &net,
        &[
            ("n_in_0", 5, 0),
            ("s_in_0", 3, 1),
            ("e_in_0", 2, 9),
            ("w_in_0", 1, 0),
            ("w_in_1", 1, 0),
        ],
        // Greedy does not look downstream.
        &[("w_out_0", 50, 0)],
    );
    assert_eq!(waves(&p, &r), [9, 13]);
    assert_eq!(greedy(&p, &r, &[true, true]), Some(1));
    // Max-pressure, on halting vehicles only, disagrees.
    assert_eq!(max_pressure(&p, &r, &[true, true]), Some(0));
}

#[test]
fn readings_come_from_the_detectors_on_each_side() {
    let (_tmp, net) = read(CROSS);
    let p = ProgramPhases::new(&net, 0);
    let dets = generate_lane_area_detectors(&net, &[0], 100.0);
    let ids: Vec<&str> = dets.iter().map(|d| d.id.as_str()).collect();
    assert_eq!(
        ids,
        [
            "e2_in_n_in_0",
            "e2_in_s_in_0",
            "e2_in_e_in_0",
            "e2_in_w_in_0",
            "e2_in_w_in_1",
            "e2_out_s_out_0",
            "e2_out_n_out_0",
            "e2_out_w_out_0",
            "e2_out_e_out_0",
        ]
    );
    let halting: HashMap<&str, u32> = [
        ("e2_in_e_in_0", 4),
        ("e2_out_s_out_0", 2),
        ("e2_in_n_in_0", 1),
    ]
    .into_iter()
    .collect();
    let steps: Vec<LaneAreaStep> = dets
        .iter()
        .map(|d| {
            let h = halting.get(d.id.as_str()).copied().unwrap_or(0);
            LaneAreaStep {
                vehicle_number: h + 1,
                halting_number: h,
                ..LaneAreaStep::default()
            }
        })
        .collect();
    let r = JunctionReadings::from_steps(0, &dets, &steps);
    assert_eq!(r.incoming.len(), 5);
    assert_eq!(r.outgoing.len(), 4);
    let e_in = net.lane("e_in_0").unwrap();
    assert_eq!(
        r.incoming[&e_in],
        LaneReading {
            halting: 4,
            approaching: 1
        }
    );
    assert_eq!(pressures(&p, &r), [1 - 2, 4]);
    assert_eq!(max_pressure(&p, &r, &[true, true]), Some(1));
    // Another traffic light sees none of them.
    assert!(JunctionReadings::from_steps(1, &dets, &steps)
        .incoming
        .is_empty());

    // A second detector far up n_in_0 (say, from a file) does not add to
    // the lane: the one at the stop line stands for it.
    let mut upstream = dets[0].clone();
    upstream.id = "far".into();
    (upstream.start, upstream.end) = (0.0, 50.0);
    let mut more = dets.clone();
    more.insert(0, upstream);
    let mut more_steps = steps.clone();
    more_steps.insert(
        0,
        LaneAreaStep {
            vehicle_number: 9,
            halting_number: 9,
            ..LaneAreaStep::default()
        },
    );
    assert_eq!(JunctionReadings::from_steps(0, &more, &more_steps), r);
}

/// A lane from one controlled junction to the next carries an outgoing
/// detector at its start and an incoming one at its end; each junction
/// reads its own end.
#[test]
fn a_lane_between_two_junctions_gives_each_its_own_end() {
    let (_tmp, net) = read(CROSS);
    let lane = net.lane("n_in_0").unwrap();
    let roles = vec![
        DetectorRole {
            tl: 0,
            side: LaneSide::Incoming,
        },
        DetectorRole {
            tl: 7,
            side: LaneSide::Outgoing,
        },
    ];
    let det = |id: &str, start: f64, end: f64| LaneAreaDetector {
        id: id.into(),
        lane: "n_in_0".into(),
        lane_index: lane,
        start,
        end,
        period: None,
        speed_threshold: 0.1,
        time_threshold: 1.0,
        jam_threshold: 10.0,
        roles: roles.clone(),
        extends: None,
    };
    let dets = [
        det("e2_out_n_in_0", 0.0, 100.0),
        det("e2_in_n_in_0", 100.0, 200.0),
    ];
    let step = |h: u32| LaneAreaStep {
        vehicle_number: h,
        halting_number: h,
        ..LaneAreaStep::default()
    };
    let steps = [step(2), step(6)];
    let at = |tl: usize| JunctionReadings::from_steps(tl, &dets, &steps);
    assert_eq!(at(0).incoming[&lane].halting, 6);
    assert!(at(0).outgoing.is_empty());
    assert_eq!(at(7).outgoing[&lane].halting, 2);
    assert!(at(7).incoming.is_empty());
}

#[test]
fn a_shared_lane_counts_once_per_movement_a_phase_serves() {
    // The west approach's lane 0 carries both the straight link 3 and the
    // left turn 4; a protected-left phase comes first.
    let text = CROSS
        .replace(
            r#"fromLane="1" toLane="0" tl="C" linkIndex="4""#,
            r#"fromLane="0" toLane="0" tl="C" linkIndex="4""#,
        )
        .replace(
            r#"<phase duration="30" state="GGrrrG"/>"#,
            r#"<phase duration="10" state="rrrrGr"/>
        <phase duration="3"  state="rrrryr"/>
        <phase duration="30" state="GGrrrG"/>"#,
        );
    let (_tmp, net) = read(&text);
    let p = ProgramPhases::new(&net, 0);
    assert_eq!(
        p.greens.iter().map(|g| g.phase).collect::<Vec<_>>(),
        [0, 2, 5]
    );
    let w = net.lane("w_in_0").unwrap();
    // Both phases give green to lane w_in_0 only, but EW serves two of its
    // movements: it is in two of EW's streams.
    assert_eq!(p.greens[0].in_lanes, [w]);
    assert_eq!(p.greens[2].streams.len(), 3);
    let serving_w = p.greens[2]
        .streams
        .iter()
        .filter(|s| s.in_lanes == [w])
        .count();
    assert_eq!(serving_w, 2);
    let r = readings(&net, &[("w_in_0", 4, 1)], &[("n_out_0", 1, 0)]);
    assert_eq!(waves(&p, &r), [5, 0, 10]);
    assert_eq!(pressures(&p, &r), [3, -1, 7]);
    // Counted once per phase, the left-only phase would tie and win.
    assert_eq!(greedy(&p, &r, &[true, true, true]), Some(2));
    assert_eq!(max_pressure(&p, &r, &[true, true, true]), Some(2));
}
