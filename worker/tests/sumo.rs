//! The SUMO backend against real SUMO (skipped with a message when SUMO is
//! not installed, failing when `CI=true`), and against fake TraCI servers for
//! the failure paths.

use std::io::{Read, Write};
use std::net::TcpListener;
use std::path::Path;
use std::time::Duration;

use common::measures::{detector_reward, speed_score, DetectorInterval, TripSummary};
use common::model::Scenario;
use common::splits::adjustment::PhaseLayout;
use common::sumo::tripinfo::read_tripinfo;
use worker::backend::{BackendError, Simulation};
use worker::sumo::process::tripinfo_args;
use worker::sumo::{StepMode, SumoBinary, SumoOptions, SumoSim};

mod support;
use support::{network_a, scenario_dir, sumo_or_skip};

/// Runs a whole episode, taking detector intervals every episode step and
/// calling `act` before each step; returns the intervals.
fn run_episode(
    sim: &mut SumoSim,
    scenario: &Scenario,
    mut act: impl FnMut(&mut SumoSim),
) -> Vec<Vec<DetectorInterval>> {
    let mut out = Vec::new();
    let mut t = scenario.config.begin;
    while !sim.finished() {
        act(sim);
        t += scenario.config.episode_step;
        sim.advance_to(t).expect("advance");
        out.push(sim.take_detector_intervals().expect("intervals"));
    }
    out
}

fn options(mode: StepMode) -> SumoOptions {
    SumoOptions {
        mode,
        ..SumoOptions::default()
    }
}

#[test]
fn interval_mode_is_the_default() {
    assert_eq!(SumoOptions::default().mode, StepMode::Interval);
}

#[test]
fn per_step_run_matches_standalone_sumo() {
    let Some(sumo) = sumo_or_skip("per_step_run_matches_standalone_sumo") else {
        return;
    };
    let steps = (3600.0 / 0.75) as u64;
    // Two set-up round trips, one per simulation step, one to close.
    matches_standalone_sumo(&sumo, StepMode::PerStep, 2 + steps + 1);
}

#[test]
fn interval_run_matches_standalone_sumo() {
    let Some(sumo) = sumo_or_skip("interval_run_matches_standalone_sumo") else {
        return;
    };
    // Handshake, first reads, programs; per episode step one simulationStep
    // to its end and one message of reads; close.
    matches_standalone_sumo(&sumo, StepMode::Interval, 3 + 2 * 30 + 1);
}

/// An uncontrolled episode in `mode` gives standalone SUMO's trip measures
/// and SUMO's own E1 counts and occupancies, in `round_trips` round trips.
fn matches_standalone_sumo(sumo: &SumoBinary, mode: StepMode, round_trips: u64) {
    // Interval mode's detector figures are compared with per-step mode's
    // in `interval_detectors_are_close_to_per_step`.
    let exact_e1 = mode == StepMode::PerStep;
    let scenario = network_a();
    let seed = 7;
    let mut sim = SumoSim::new(&scenario, seed, options(mode)).expect("start SUMO");
    let intervals = run_episode(&mut sim, &scenario, |_| {});
    assert_eq!(intervals.len(), 30, "one hour is 30 episode steps");
    let steps = (3600.0 / 0.75) as u64;
    assert_eq!(sim.round_trips(), round_trips, "{mode:?}");
    let ours = sim.summary().expect("summary");

    let dir = tempfile::tempdir().unwrap();
    let tripinfo = dir.path().join("standalone.tripinfo.xml");
    let status = sumo
        .command()
        .arg("-c")
        .arg(scenario_dir("network-a").join("network-a.sumocfg"))
        .args(["--seed", &seed.to_string()])
        .args(tripinfo_args(&tripinfo))
        .args(["--no-step-log", "true"])
        .status()
        .expect("run standalone SUMO");
    assert!(status.success(), "standalone SUMO failed: {status}");
    let theirs = read_tripinfo(&tripinfo).expect("standalone tripinfo");

    assert!(
        theirs.arrived > 1000,
        "network A carries ~1200 vehicles an hour"
    );
    assert_eq!(ours.vehicles_arrived, theirs.arrived);
    assert_eq!(ours.vehicles_inserted, theirs.departed);
    assert_eq!(ours.vehicles_unfinished, theirs.unfinished);
    assert_eq!(ours.mean_travel_time_s, theirs.mean_travel_time());
    assert_eq!(ours.mean_delay_s, theirs.mean_delay());
    assert_eq!(ours.sim_seconds, 3600.0);
    assert!(ours.vehicle_steps > steps, "vehicles were simulated");

    // The detectors count what SUMO's own E1 output counts: vehicles whose
    // front entered the loop during the interval.
    let e1 = e1_intervals(sumo, &scenario, seed, dir.path());
    for (step, ours) in intervals.iter().enumerate().filter(|_| exact_e1) {
        for (det, got) in ours.iter().enumerate() {
            let id = &scenario.detectors[det].id;
            let (entered, occupancy_pct, speed) = e1[&(id.clone(), step)];
            if std::env::var_os("GREENWAVE_SHOW_E1").is_some() {
                eprintln!(
                    "{step} {id} count {} speed {:.3} vs {speed:.3} occ {:.4} vs {occupancy_pct}",
                    got.count,
                    got.mean_speed,
                    got.occupancy * 100.0
                );
            }
            assert_eq!(got.count, entered, "{mode:?} step {step} detector {id}");
            assert!(
                (got.occupancy * 100.0 - occupancy_pct).abs() < 0.01,
                "{mode:?} step {step} detector {id}: occupancy {} vs SUMO's {occupancy_pct} %",
                got.occupancy
            );
        }
    }
    let counted: u32 = intervals.iter().flatten().map(|i| i.count).sum();
    assert!(
        counted > theirs.arrived as u32,
        "{counted} passages counted"
    );
}

/// Runs SUMO standalone with the scenario's loops writing SUMO's own E1
/// output every episode step: (detector, step) → (nVehEntered, occupancy %, speed).
fn e1_intervals(
    sumo: &SumoBinary,
    scenario: &Scenario,
    seed: u64,
    dir: &Path,
) -> std::collections::HashMap<(String, usize), (u32, f64, f64)> {
    let out = dir.join("e1.xml");
    let mut add = String::from("<additional>\n");
    for d in &scenario.detectors {
        add += &format!(
            "<inductionLoop id=\"{}\" lane=\"{}\" pos=\"{}\" period=\"{}\" file=\"{}\"/>\n",
            d.id,
            d.lane,
            d.pos,
            scenario.config.episode_step,
            out.display()
        );
    }
    add += "</additional>\n";
    let add_file = dir.join("e1.add.xml");
    std::fs::write(&add_file, add).unwrap();
    let status = sumo
        .command()
        .arg("-c")
        .arg(scenario_dir("network-a").join("network-a.sumocfg"))
        .arg("-a")
        .arg(&add_file)
        .args(["--seed", &seed.to_string(), "--no-step-log", "true"])
        .status()
        .unwrap();
    assert!(status.success());
    let text = std::fs::read_to_string(&out).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap();
    doc.descendants()
        .filter(|n| n.has_tag_name("interval"))
        .map(|n| {
            let num = |a: &str| n.attribute(a).unwrap().parse::<f64>().unwrap();
            let step = (num("begin") / scenario.config.episode_step).round() as usize;
            (
                (n.attribute("id").unwrap().to_string(), step),
                (num("nVehEntered") as u32, num("occupancy"), num("speed")),
            )
        })
        .collect()
}

#[test]
fn interval_summary_mid_episode_counts_running_vehicles() {
    if sumo_or_skip("interval_summary_mid_episode_counts_running_vehicles").is_none() {
        return;
    }
    let scenario = network_a();
    let mut per_step = SumoSim::new(&scenario, 5, options(StepMode::PerStep)).unwrap();
    let mut interval = SumoSim::new(&scenario, 5, options(StepMode::Interval)).unwrap();
    per_step.advance_to(1200.0).unwrap();
    interval.advance_to(1200.0).unwrap();
    let (p, i) = (per_step.summary().unwrap(), interval.summary().unwrap());
    // Interval mode has no per-step counters: SUMO's vehicle count gives the
    // running ones, its tripinfo (as far as flushed) the arrived ones.
    assert!(p.vehicles_unfinished > 0, "{p:?}");
    assert_eq!(i.vehicles_unfinished, p.vehicles_unfinished);
    assert_eq!(i.vehicles_waiting, p.vehicles_waiting);
    assert!(i.vehicles_inserted <= p.vehicles_inserted && i.vehicles_arrived <= p.vehicles_arrived);
    assert_eq!(i.sim_seconds, 1200.0);
}

#[test]
fn interval_detectors_are_close_to_per_step() {
    if sumo_or_skip("interval_detectors_are_close_to_per_step").is_none() {
        return;
    }
    let scenario = network_a();
    let seed = 7;
    let mut per_step = SumoSim::new(&scenario, seed, options(StepMode::PerStep)).unwrap();
    let mut interval = SumoSim::new(&scenario, seed, options(StepMode::Interval)).unwrap();
    let reference = run_episode(&mut per_step, &scenario, |_| {});
    let got = run_episode(&mut interval, &scenario, |_| {});
    assert_eq!(reference.len(), got.len());
    // SUMO's interval count leaves out vehicles that leave the loop by a
    // lane change (per-step mode sees them enter), and a vehicle on the loop
    // at a boundary can land in the neighbouring interval: per (interval,
    // detector), interval mode counts at most 1 more and 2 fewer, most
    // counts are equal, and no detector loses more than 5 % over the hour.
    let mut equal = 0;
    let n_detectors = scenario.detectors.len();
    let mut totals = vec![(0u32, 0u32); n_detectors];
    for (step, (r, g)) in reference.iter().zip(&got).enumerate() {
        for (det, (r, g)) in r.iter().zip(g).enumerate() {
            let id = &scenario.detectors[det].id;
            let at = format!("step {step} detector {id}: per-step {r:?}, interval {g:?}");
            assert!(g.count <= r.count + 1 && r.count <= g.count + 2, "{at}");
            equal += usize::from(r.count == g.count);
            totals[det].0 += r.count;
            totals[det].1 += g.count;
            // Occupancy within one percentage point: both add the time of
            // the vehicles still on the loop to the completed passages.
            assert!((r.occupancy - g.occupancy).abs() < 0.01, "{at}");
            let max = scenario.net.lanes[scenario.detectors[det].lane_index].speed;
            assert!(
                (0.0..=max * 1.2).contains(&g.mean_speed),
                "{at}: SUMO's interval speed"
            );
            assert_eq!(g.count == 0, g.mean_speed == 0.0, "{at}");
        }
    }
    let pairs = reference.len() * n_detectors;
    assert!(equal * 100 >= pairs * 85, "{equal} of {pairs} counts equal");
    for (det, (r, g)) in totals.iter().enumerate() {
        assert!(
            *g <= *r + 1 && (*r - (*g).min(*r)) * 20 <= *r,
            "detector {}: {r} vehicles per step, {g} per interval",
            scenario.detectors[det].id
        );
    }
}

#[test]
fn identity_action_gives_zero_rewards() {
    if sumo_or_skip("identity_action_gives_zero_rewards").is_none() {
        return;
    }
    let per_step = identity_gives_zero_rewards(StepMode::PerStep);
    let interval = identity_gives_zero_rewards(StepMode::Interval);
    // Both modes change durations at the boundaries; per-step mode does so
    // by setting each phase's remaining time as SUMO starts it, interval
    // mode by giving SUMO the new program, so the trips under the same
    // skewed split agree closely but not exactly.
    assert_eq!(per_step.vehicles_inserted, interval.vehicles_inserted);
    let close = |a: f64, b: f64| (a - b).abs() <= 0.03 * a.abs().max(b.abs());
    assert!(
        close(per_step.mean_travel_time_s, interval.mean_travel_time_s)
            && close(per_step.mean_delay_s, interval.mean_delay_s)
            && per_step
                .vehicles_arrived
                .abs_diff(interval.vehicles_arrived)
                <= 12,
        "per-step {per_step:?}\ninterval {interval:?}"
    );
}

fn identity_gives_zero_rewards(mode: StepMode) -> TripSummary {
    let scenario = network_a();
    let layout = PhaseLayout::from_scenario(&scenario);
    let identity = layout.adjust(&layout.identity_factors());
    let seed = 11;
    let mut baseline = SumoSim::new(&scenario, seed, options(mode)).unwrap();
    let mut agent = SumoSim::new(&scenario, seed, options(mode)).unwrap();
    let base = run_episode(&mut baseline, &scenario, |_| {});
    let ours = run_episode(&mut agent, &scenario, |sim| {
        for (tl, d) in layout.tls.iter().zip(&identity) {
            sim.set_phase_durations(tl.tl_index, d).unwrap();
        }
    });
    assert_eq!(base.len(), ours.len());
    for (step, (b, a)) in base.iter().zip(&ours).enumerate() {
        assert_eq!(b, a, "episode step {step}: detector intervals differ");
        for (det, (bi, ai)) in b.iter().zip(a).enumerate() {
            let lane = scenario.detectors[det].lane_index;
            let max = scenario.net.lanes[lane].speed;
            let r = detector_reward(ai.count, speed_score(ai, max), speed_score(bi, max));
            assert_eq!(r, 0.0, "step {step} detector {det}");
        }
    }
    assert_eq!(baseline.summary().unwrap(), agent.summary().unwrap());

    // The same pair with a real action differs, so the test above can fail.
    let skewed: Vec<f64> = layout
        .tls
        .iter()
        .flat_map(|t| (0..t.n_controlled()).map(|k| if k == 0 { 3.0 } else { 0.2 }))
        .collect();
    let durations = layout.adjust(&skewed);
    let mut changed = SumoSim::new(&scenario, seed, options(mode)).unwrap();
    let other = run_episode(&mut changed, &scenario, |sim| {
        for (tl, d) in layout.tls.iter().zip(&durations) {
            sim.set_phase_durations(tl.tl_index, d).unwrap();
        }
    });
    assert_ne!(
        base, other,
        "{mode:?}: a skewed split must change the traffic"
    );
    if mode == StepMode::Interval {
        // The identity sends no program; a real action one message of
        // programs per boundary at most.
        assert_eq!(agent.round_trips(), baseline.round_trips());
        assert_eq!(baseline.round_trips(), 3 + 2 * 30 + 1);
        assert!(changed.round_trips() <= 3 + 3 * 30 + 1);
    }
    changed.summary().unwrap()
}

#[test]
fn killed_sumo_is_a_clear_error_and_a_fresh_start_retries() {
    if sumo_or_skip("killed_sumo_is_a_clear_error_and_a_fresh_start_retries").is_none() {
        return;
    }
    let scenario = network_a();
    let mut sim = SumoSim::new(&scenario, 3, SumoOptions::default()).unwrap();
    sim.advance_to(240.0).unwrap();
    let pid = sim.pid().expect("SUMO runs") as i32;
    // SAFETY: plain kill(2) of the child this test started.
    assert_eq!(unsafe { libc::kill(pid, libc::SIGKILL) }, 0);
    let err = sim.advance_to(480.0).expect_err("SUMO is gone");
    let BackendError::Sumo(message) = &err else {
        panic!("expected a SUMO error, got {err:?}");
    };
    assert!(
        message.contains("SUMO went away") || message.contains("SUMO exited"),
        "{message}"
    );
    assert!(
        message.contains("network-a"),
        "names the scenario: {message}"
    );
    // Later calls keep failing with the same message instead of hanging.
    assert!(sim.take_detector_intervals().is_err());
    assert!(sim.advance_to(600.0).is_err());
    drop(sim);

    // The caller's retry: a new simulation of the same scenario and seed.
    let mut again = SumoSim::new(&scenario, 3, SumoOptions::default()).unwrap();
    again.advance_to(480.0).unwrap();
    assert_eq!(again.time(), 480.0);
}

/// A fake SUMO that answers the first message with `reply` and then holds
/// the connection open without answering.
fn fake_sumo(reply: Vec<u8>) -> std::net::SocketAddr {
    let listener = TcpListener::bind("127.0.0.1:0").unwrap();
    let addr = listener.local_addr().unwrap();
    std::thread::spawn(move || {
        if let Ok((mut s, _)) = listener.accept() {
            let mut len = [0u8; 4];
            if s.read_exact(&mut len).is_ok() {
                let mut rest = vec![0u8; (u32::from_be_bytes(len) as usize).saturating_sub(4)];
                let _ = s.read_exact(&mut rest);
                let _ = s.write_all(&reply);
            }
            std::thread::sleep(Duration::from_secs(5));
        }
    });
    addr
}

fn remote(addr: std::net::SocketAddr) -> SumoOptions {
    SumoOptions {
        remote: Some(addr),
        start_timeout: Duration::from_secs(2),
        io_timeout: Duration::from_millis(300),
        ..SumoOptions::default()
    }
}

fn version_answer(api: i32, name: &str) -> Vec<u8> {
    use worker::sumo::codec::{encode_command, encode_message, put_i32, put_string};
    let mut body = Vec::new();
    let mut status = vec![0u8];
    put_string(&mut status, "");
    encode_command(&mut body, 0x00, &status);
    let mut v = Vec::new();
    put_i32(&mut v, api);
    put_string(&mut v, name);
    encode_command(&mut body, 0x00, &v);
    encode_message(&body)
}

#[test]
fn unsupported_api_version_is_rejected_by_name() {
    let addr = fake_sumo(version_answer(9, "SUMO 0.32.0"));
    let err = SumoSim::new(&network_a(), 1, remote(addr)).expect_err("old SUMO");
    let text = err.to_string();
    assert!(
        text.contains("SUMO 0.32.0") && text.contains("version 9"),
        "{text}"
    );
}

#[test]
fn a_hanging_sumo_times_out() {
    // Answers the handshake, then never the subscriptions.
    let addr = fake_sumo(version_answer(22, "SUMO 1.28.0"));
    let err = SumoSim::new(&network_a(), 1, remote(addr)).expect_err("hangs");
    let text = err.to_string();
    assert!(text.contains("no answer from SUMO within 0.3 s"), "{text}");
}

#[test]
fn a_garbled_answer_is_a_framing_error() {
    let mut reply = version_answer(22, "SUMO 1.28.0");
    // Claim a string longer than the message.
    reply[10] = 0x7f;
    let addr = fake_sumo(reply);
    let err = SumoSim::new(&network_a(), 1, remote(addr)).expect_err("garbled");
    let text = err.to_string();
    assert!(text.contains("framing error"), "{text}");
}

#[test]
fn nobody_listening_is_a_start_error() {
    let port = TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap();
    let err = SumoSim::new(&network_a(), 1, remote(port)).expect_err("nobody there");
    assert!(
        err.to_string()
            .contains("nothing accepted a TraCI connection"),
        "{err}"
    );
}
