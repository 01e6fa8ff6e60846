//! The `phases` control mode over SUMO (interval mode): chosen greens after
//! the program's own inter-phases, phase times, and lane-area detector
//! readings. Skipped with a message when SUMO is not installed, failing when
//! `CI=true`.

use common::measures::LaneAreaStep;
use common::model::Scenario;
use worker::backend::Simulation;
use worker::micro::MicroSim;
use worker::sumo::{SumoOptions, SumoSim};

mod support;
use support::{network_a, sumo_or_skip};

fn tl_index(sc: &Scenario, id: &str) -> usize {
    sc.net
        .tl_logics
        .iter()
        .position(|l| l.id == id)
        .expect("traffic light in the network")
}

/// Decision interval of the tests, in s.
const DECISION: f64 = 10.0;

#[test]
fn never_selecting_changes_nothing() {
    let Some(_) = sumo_or_skip("never_selecting_changes_nothing") else {
        return;
    };
    let sc = network_a();
    let tl = tl_index(&sc, "C");
    let run = |read: bool| {
        let mut sim = SumoSim::new(&sc, 5, SumoOptions::default()).unwrap();
        let mut t = sc.config.begin;
        while !sim.finished() {
            if read {
                sim.current_phase(tl).unwrap();
                sim.lane_area_steps().unwrap();
            }
            t += DECISION;
            sim.advance_to(t).unwrap();
        }
        sim.summary().unwrap()
    };
    let plain = run(false);
    assert!(plain.vehicles_arrived > 0, "{plain:?}");
    assert_eq!(
        plain,
        run(true),
        "reading phases and lane areas changed the run"
    );
}

#[test]
fn selected_green_follows_the_programs_inter_phases_and_is_held() {
    let Some(_) = sumo_or_skip("selected_green_follows_the_programs_inter_phases_and_is_held")
    else {
        return;
    };
    let sc = network_a();
    let tl = tl_index(&sc, "C");
    let dt = sc.config.step_length;
    let durations: Vec<f64> = sc.net.tl_logics[tl]
        .phases
        .iter()
        .map(|p| p.duration)
        .collect();
    // network-a's C: greens 0 and 3, each followed by yellow (3 s) and red (2 s).
    assert_eq!(durations.len(), 6);
    let mut sim = SumoSim::new(&sc, 5, SumoOptions::default()).unwrap();
    assert_eq!(sim.current_phase(tl).unwrap(), (0, 0.0));

    // A decision interval (many steps in one simulationStep).
    sim.advance_to(7.5).unwrap();
    assert_eq!(sim.current_phase(tl).unwrap().0, 0);
    sim.select_green(tl, 3).unwrap();
    sim.advance_to(7.5 + DECISION).unwrap();
    let (p, shown) = sim.current_phase(tl).unwrap();
    assert_eq!(p, 3, "green 3 after 5 s of inter-phases");
    // Shown since the step that holds the inter-phases' end (SUMO runs a
    // change at the start of the step whose interval holds it); SUMO's
    // clock stops on the step at or after 17.5 s.
    let inter = durations[1] + durations[2];
    assert!(
        (shown - (sim.time() - 7.5 - inter)).abs() <= dt + 1e-6,
        "green 3 shown {shown} s at {}",
        sim.time()
    );

    // Step by step: back to green 0 through yellow 4 and red 5.
    sim.select_green(tl, 0).unwrap();
    let mut seen: Vec<usize> = Vec::new();
    let mut t = sim.time();
    let switch = t;
    while t < switch + 10.0 {
        t += dt;
        sim.advance_to(t).unwrap();
        let (p, shown) = sim.current_phase(tl).unwrap();
        if p == 4 && seen.last() != Some(&4) {
            assert!(shown <= dt + 1e-6, "yellow starts at the switch: {shown}");
        }
        seen.push(p);
    }
    let count = |q: usize| seen.iter().filter(|p| **p == q).count() as f64 * dt;
    assert!(seen.iter().all(|p| [4, 5, 0].contains(p)), "{seen:?}");
    assert!(
        (count(4) - durations[4]).abs() <= dt + 1e-6,
        "yellow {seen:?}"
    );
    assert!((count(5) - durations[5]).abs() <= dt + 1e-6, "red {seen:?}");
    let first_green = seen.iter().position(|p| *p == 0).expect("green 0 reached");
    assert!(seen[first_green..].iter().all(|p| *p == 0), "{seen:?}");

    // Held well past its own 15 s.
    let held_until = t + 3.0 * durations[0];
    while t < held_until {
        t += DECISION;
        sim.select_green(tl, 0).unwrap();
        sim.advance_to(t).unwrap();
        assert_eq!(sim.current_phase(tl).unwrap().0, 0, "green 0 held at t={t}");
    }
    let (_, shown) = sim.current_phase(tl).unwrap();
    assert!(shown > 2.0 * durations[0], "green 0 shown {shown} s");
}

#[test]
fn selecting_a_non_green_phase_names_the_light_and_the_phase() {
    let Some(_) = sumo_or_skip("selecting_a_non_green_phase_names_the_light_and_the_phase") else {
        return;
    };
    let sc = network_a();
    let tl = tl_index(&sc, "C");
    let mut sim = SumoSim::new(&sc, 5, SumoOptions::default()).unwrap();
    let e = sim.select_green(tl, 1).unwrap_err().to_string();
    assert!(
        e.contains("traffic light C") && e.contains("phase 1"),
        "{e}"
    );
    let e = sim.select_green(tl, 99).unwrap_err().to_string();
    assert!(e.contains("C") && e.contains("99"), "{e}");
}

/// Runs the scenario for `seconds`, reading lane areas every decision.
fn lane_area_series(sim: &mut dyn Simulation, begin: f64, seconds: f64) -> Vec<Vec<LaneAreaStep>> {
    let mut out = Vec::new();
    let mut t = begin;
    while t < begin + seconds && !sim.finished() {
        t += DECISION;
        sim.advance_to(t).unwrap();
        if sim.finished() {
            // SUMO closes the connection at the end: nothing more to read.
            break;
        }
        out.push(sim.lane_area_steps().unwrap());
    }
    out
}

#[test]
fn sumo_lane_area_readings_are_plausible() {
    let Some(_) = sumo_or_skip("sumo_lane_area_readings_are_plausible") else {
        return;
    };
    let sc = network_a();
    assert!(!sc.lane_area_detectors.is_empty());
    let mut sim = SumoSim::new(&sc, 5, SumoOptions::default()).unwrap();
    let series = lane_area_series(&mut sim, sc.config.begin, 1800.0);
    let mut halting_total = 0u64;
    for step in &series {
        assert_eq!(step.len(), sc.lane_area_detectors.len());
        for (d, v) in sc.lane_area_detectors.iter().zip(step) {
            // Cars 5 m long with at least 2.5 m gaps when halting (some part on).
            let most = ((d.end - d.start) / 7.5).ceil() as u32 + 2;
            // SUMO's vehicle number counts at the query, its halting number
            // at the step's detector update: they may differ by a vehicle.
            assert!(v.halting_number <= most, "{} {v:?}", d.id);
            assert!(
                v.vehicle_number <= most,
                "{} ({} m): {v:?}",
                d.id,
                d.end - d.start
            );
            assert!(
                (0.0..=100.0 + 1e-9).contains(&v.occupancy_pct),
                "{} {v:?}",
                d.id
            );
            // The mean speed weighs the step's time on the detector: a
            // vehicle that left during the step gives one with none on it,
            // one that just entered none.
            assert!(
                v.mean_speed.is_none_or(|m| (0.0..60.0).contains(&m)),
                "{} {v:?}",
                d.id
            );
            assert!(v.jam_length_vehicles <= most, "{} {v:?}", d.id);
            halting_total += v.halting_number as u64;
        }
    }
    assert!(halting_total > 0, "queues form at red lights");
}

/// Mean over the readings of each detector's halting number.
fn mean_halting(series: &[Vec<LaneAreaStep>]) -> Vec<f64> {
    let n = series.first().map_or(0, Vec::len);
    (0..n)
        .map(|i| {
            series
                .iter()
                .map(|s| s[i].halting_number as f64)
                .sum::<f64>()
                / series.len() as f64
        })
        .collect()
}

#[test]
fn micro_and_sumo_lane_area_halting_agree() {
    let Some(_) = sumo_or_skip("micro_and_sumo_lane_area_halting_agree") else {
        return;
    };
    let sc = network_a();
    let mut sumo = SumoSim::new(&sc, 5, SumoOptions::default()).unwrap();
    let mut micro = MicroSim::new(&sc, 5).unwrap();
    let s = mean_halting(&lane_area_series(&mut sumo, sc.config.begin, 3600.0));
    let m = mean_halting(&lane_area_series(&mut micro, sc.config.begin, 3600.0));
    assert_eq!(s.len(), m.len());
    for ((d, s), m) in sc.lane_area_detectors.iter().zip(&s).zip(&m) {
        // Time-averaged halting within ±25 % or ±1 vehicle.
        let ok = (s - m).abs() <= 1.0 || (s - m).abs() <= 0.25 * s.max(*m);
        assert!(ok, "{}: SUMO {s:.2} vs micro {m:.2} halting vehicles", d.id);
    }
}

/// Both backends show the same signal state in every step, under the own
/// program and after a selection: SUMO's own record of its light
/// (`SaveTLSStates`, the state each step runs with) against the engine's.
/// SUMO changes a phase at the start of the step whose interval holds the
/// scheduled change; with network-a's 0.75 s steps, 2 s reds end inside a
/// step.
#[test]
fn both_backends_change_phases_in_the_same_steps() {
    let Some(_) = sumo_or_skip("both_backends_change_phases_in_the_same_steps") else {
        return;
    };
    let mut sc = network_a();
    let tl = tl_index(&sc, "C");
    let dt = sc.config.step_length;
    let tmp = tempfile::tempdir().unwrap();
    let record = tmp.path().join("tls.xml");
    let add = tmp.path().join("tls.add.xml");
    std::fs::write(
        &add,
        format!(
            "<additional>\n    <timedEvent type=\"SaveTLSStates\" source=\"C\" dest=\"{}\"/>\n</additional>\n",
            record.display()
        ),
    )
    .unwrap();
    if sc.config.additional_files.is_empty() {
        let mut own: Vec<String> = std::fs::read_dir(&sc.dir)
            .unwrap()
            .filter_map(|e| e.ok()?.file_name().into_string().ok())
            .filter(|n| n.ends_with(".add.xml"))
            .collect();
        own.sort();
        sc.config.additional_files = own;
    }
    sc.config.additional_files.push(add.display().to_string());
    let select_at = sc.config.begin + 37.5;
    let end = sc.config.begin + 150.0;
    let mut sumo = SumoSim::new(&sc, 5, SumoOptions::default()).unwrap();
    let mut micro = MicroSim::new(&sc, 5).unwrap();
    // The engine's state for the step starting at t, read at its end.
    let mut engine: Vec<(f64, String)> = Vec::new();
    let mut t = sc.config.begin;
    while t < end - 1e-9 {
        if (t - select_at).abs() < 1e-9 {
            micro.select_green(tl, 3).unwrap();
            sumo.select_green(tl, 3).unwrap();
        }
        micro.step();
        engine.push((t, micro.signal_state(tl)));
        t += dt;
        sumo.advance_to(t).unwrap();
    }
    drop(sumo);
    let text = std::fs::read_to_string(&record).unwrap();
    let attr = |line: &str, name: &str| -> Option<String> {
        let at = line.find(&format!(" {name}=\""))? + name.len() + 3;
        Some(line[at..].split('"').next()?.to_string())
    };
    let recorded: Vec<(f64, String)> = text
        .lines()
        .filter(|l| l.contains("<tlsState"))
        .filter_map(|l| Some((attr(l, "time")?.parse().ok()?, attr(l, "state")?)))
        .collect();
    let mut compared = 0;
    for (time, state) in &engine {
        let Some((_, s)) = recorded.iter().find(|(r, _)| (r - time).abs() < 1e-6) else {
            continue;
        };
        assert_eq!(state, s, "step at {time}: engine {state}, SUMO {s}");
        compared += 1;
    }
    assert!(
        compared + 2 >= engine.len(),
        "{compared} of {} steps compared",
        engine.len()
    );
}
