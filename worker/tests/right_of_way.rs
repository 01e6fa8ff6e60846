//! Right of way at an unsignalised junction against SUMO, on a hand-built
//! priority crossing (tests/data/priority-crossing: a one-lane main road
//! W-E with 300 vehicles an hour each way, a side road N-S with 150 an hour
//! each way that gives way, straight across and turning). How long the side
//! road's vehicles stand is SUMO's gap acceptance at work: slowing to see
//! the junction, giving way to every vehicle approaching a foe link,
//! impatience and unsafe merges, right of way as a chain and SUMO's leave
//! time (steps 13-17 of docs/fidelity.md). On a second hand-built case
//! (tests/data/full-exit) the junction's exit is a short piece of road
//! before a signal: vehicles wait at the line while the queue there leaves
//! no room, and the side road crosses meanwhile (step 26).

use std::path::Path;

use common::model::Scenario;
use common::sumo::meandata::MeanData;
use worker::sumo::lane_data::sumo_lane_data;

// Only SUMO's detection is needed here, not the shipped scenarios.
#[allow(dead_code)]
mod support;
use support::{micro_edge_data, sumo_or_skip};

const SEEDS: [u64; 3] = [1, 2, 3];

fn crossing() -> Scenario {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/priority-crossing");
    common::scenario::load(&dir).expect("priority-crossing loads")
}

/// Standing seconds per vehicle on the side road's two approaches, and on
/// the main road's.
fn standing_per_vehicle(d: &MeanData) -> (f64, f64) {
    let per = |edges: &[&str]| {
        let (mut waiting, mut vehicles) = (0.0, 0.0);
        for e in edges {
            if let Some(t) = d.edges.get(*e) {
                waiting += t.waiting_s;
                vehicles += t.entered + t.departed;
            }
        }
        waiting / vehicles.max(1.0)
    };
    (per(&["NC", "SC"]), per(&["WC", "EC"]))
}

fn mean_over_seeds(f: impl Fn(u64) -> (f64, f64)) -> (f64, f64) {
    let all: Vec<(f64, f64)> = SEEDS.iter().map(|&s| f(s)).collect();
    let n = all.len() as f64;
    (
        all.iter().map(|a| a.0).sum::<f64>() / n,
        all.iter().map(|a| a.1).sum::<f64>() / n,
    )
}

#[test]
fn the_side_road_gives_way_as_long_as_in_sumo() {
    let scenario = crossing();
    let (side, main) = mean_over_seeds(|s| standing_per_vehicle(&micro_edge_data(&scenario, s)));
    // The main road has priority: its vehicles hardly stand.
    assert!(
        main < 0.2 * side,
        "standing per vehicle: side road {side:.1} s, main road {main:.1} s"
    );
    let Some(_) = sumo_or_skip("the_side_road_gives_way_as_long_as_in_sumo") else {
        return;
    };
    let (sumo_side, sumo_main) =
        mean_over_seeds(|s| standing_per_vehicle(&sumo_lane_data(&scenario, s).unwrap()));
    // The engine before SUMO's gap acceptance (steps 13-17): 5.2 s against
    // SUMO's 25.8 s.
    assert!(
        (side - sumo_side).abs() < 0.3 * sumo_side,
        "side road standing per vehicle: micro {side:.1} s, SUMO {sumo_side:.1} s"
    );
    assert!(
        sumo_main < 0.2 * sumo_side,
        "SUMO's main road stands {sumo_main:.1} s per vehicle"
    );
}

fn full_exit() -> Scenario {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/full-exit");
    common::scenario::load(&dir).expect("full-exit loads")
}

/// Standing seconds per vehicle on the side road NC, and the vehicle-seconds
/// standing inside the junction C.
fn side_and_inside(d: &MeanData) -> (f64, f64) {
    let side = d
        .edges
        .get("NC")
        .map(|t| t.waiting_s / (t.entered + t.departed).max(1.0))
        .unwrap_or(0.0);
    let inside = d
        .lanes
        .iter()
        .filter(|(id, _)| id.starts_with(":C_"))
        .map(|(_, t)| t.waiting_s)
        .sum();
    (side, inside)
}

/// A vehicle does not enter a junction while the lane beyond holds a
/// standing queue with no room behind it, even while vehicles still move
/// up to that queue, and a vehicle held at its line so has no claim on its
/// foes: the side road crosses as in SUMO. With the engine's earlier rule
/// (enter while the exit lane's last vehicle moves; every vehicle at the
/// line a foe) main-road vehicles stood 790 vehicle-seconds inside the
/// junction (SUMO none), the side road 438.7 s per vehicle against SUMO's
/// 2.7 s, and the mean delay was 186.0 s against 72.5 s (seeds 1-2); with
/// the room rule alone, held vehicles still foes, the side road stood
/// 227.6 s per vehicle.
#[test]
fn a_junction_is_entered_only_with_room_beyond() {
    let scenario = full_exit();
    let (side, inside) = mean_over_seeds(|s| side_and_inside(&micro_edge_data(&scenario, s)));
    assert!(
        inside < 30.0,
        "vehicle-seconds standing inside the junction: {inside:.0}"
    );
    // The main road's queue reaches back past C (it waits for room on CL).
    let main = mean_over_seeds(|s| {
        let d = micro_edge_data(&scenario, s);
        (d.edges["WC"].waiting_s, 0.0)
    })
    .0;
    assert!(
        main > 5000.0,
        "main road WC stands {main:.0} vehicle-seconds"
    );
    let Some(_) = sumo_or_skip("a_junction_is_entered_only_with_room_beyond") else {
        return;
    };
    let (sumo_side, sumo_inside) =
        mean_over_seeds(|s| side_and_inside(&sumo_lane_data(&scenario, s).unwrap()));
    assert!(
        sumo_inside < 30.0,
        "SUMO stands {sumo_inside:.0} vehicle-seconds inside the junction"
    );
    assert!(
        (side - sumo_side).abs() < 2.0 + 0.5 * sumo_side,
        "side road standing per vehicle: micro {side:.1} s, SUMO {sumo_side:.1} s"
    );
}
