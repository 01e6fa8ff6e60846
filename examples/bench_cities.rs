//! Real-city control: for each RESCO city, trains the `phases` learner
//! (dqn) on the built-in engine with 2 workers (at most 15 minutes), then
//! evaluates the policy it kept **in SUMO** on 5 seeds no training episode
//! used, beside fixed (the city's own program), webster, greedy and
//! max-pressure on the same seeds. Prints mean delay (RESCO's: time loss
//! plus departure delay per vehicle, unfinished and never-inserted ones
//! included) and the ratio to fixed, with RESCO's published ratios beside
//! them, and the learner clock at its first evaluation at −40 % or better.
//! Asserts nothing about time.
//!
//!   cargo build --release && cargo run --release --example bench_cities [-- CITY ...]
//!
//! Cities: cologne1 cologne3 cologne8 ingolstadt1 grid4x4 (the default: all
//! five; `greenwave scenario fetch resco` first). `GW_EPISODES` sets the
//! training budget (1,000 episodes), `GW_TRAIN_MINUTES` the wall-clock cap
//! (15), `GW_SEEDS` the SUMO seeds (5), `GW_OUT` where the runs go
//! (target/bench-cities).

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

#[path = "support/mod.rs"]
mod support;

use support::greenwave;

/// RESCO's figures (Ault & Sharon 2021, SUMO 1.9): fixed delay in s, best
/// learner's ratio to fixed, greedy/max-pressure's (the better of the two).
/// grid4x4 has no fixed run there: its absolute delays stand instead.
const RESCO: &[(&str, Option<f64>, f64, f64)] = &[
    ("cologne1", Some(56.6), 26.1, 27.8),
    ("cologne3", Some(46.4), 24.0, 90.7),
    ("cologne8", Some(63.8), 21.6, 21.9),
    ("ingolstadt1", Some(39.4), 20.9, 23.6),
    ("grid4x4", None, 33.0, 34.3),
];

/// Seeds no training episode uses (explore episodes run 1 + e, evaluations
/// 1,000,000 + k).
const SEED_BASE: u64 = 900_001;

fn env_or<T: std::str::FromStr>(key: &str, default: T) -> T {
    std::env::var(key)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// Runs `greenwave train` to its end or the cap (then SIGTERM: the learner
/// checkpoints and keeps its best); returns the wall seconds.
fn train(city: &str, algo: &str, workers: usize, episodes: u64, cap: Duration, dir: &Path) -> f64 {
    let started = Instant::now();
    let mut child = Command::new(greenwave())
        .args([
            "train",
            "--scenario",
            &format!("resco/{city}"),
            "--algo",
            algo,
        ])
        .args([
            "--workers",
            &workers.to_string(),
            "--episodes",
            &episodes.to_string(),
        ])
        .arg("--json")
        .arg("--state-dir")
        .arg(dir)
        .stdout(std::process::Stdio::null())
        .spawn()
        .expect("start greenwave train");
    loop {
        if let Some(status) = child.try_wait().expect("wait for train") {
            assert!(status.success(), "train {algo} on {city} failed: {status}");
            break;
        }
        if started.elapsed() > cap {
            eprintln!("  {city}: {algo} training hit the {cap:?} cap; stopping it");
            unsafe {
                libc::kill(child.id() as i32, libc::SIGTERM);
            }
            let _ = child.wait();
            break;
        }
        std::thread::sleep(Duration::from_millis(200));
    }
    started.elapsed().as_secs_f64()
}

/// `simulate --json` in SUMO: (agent, baseline) mean delay.
fn simulate(city: &str, controller: &str, phases: bool, seed: u64) -> (f64, f64) {
    let mut cmd = Command::new(greenwave());
    cmd.args([
        "simulate",
        "--scenario",
        &format!("resco/{city}"),
        "--backend",
        "sumo",
    ])
    .args([
        "--controller",
        controller,
        "--seed",
        &seed.to_string(),
        "--json",
    ]);
    if phases {
        cmd.args(["--mode", "phases"]);
    }
    let out = cmd.output().expect("run greenwave simulate");
    assert!(
        out.status.success(),
        "simulate {controller} on {city} seed {seed}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let r: serde_json::Value = serde_json::from_slice(&out.stdout).expect("simulate JSON");
    let delay = |k: &str| r[k]["mean_delay_s"].as_f64().expect("a mean delay");
    (delay("agent"), delay("baseline"))
}

/// The learner clock (s) at the first evaluation episode at `pct` % delay
/// change or better, and the episode.
fn first_at(dir: &Path, pct: f64) -> Option<(f64, u64)> {
    let store = learner::server::store::Store::open(dir).ok()?;
    let mut evals: Vec<_> = store
        .episodes()
        .ok()?
        .into_iter()
        .filter(|r| !r.explore)
        .collect();
    evals.sort_by(|a, b| a.completed_at_s.total_cmp(&b.completed_at_s));
    evals
        .iter()
        .find(|r| r.delay_change_pct <= pct)
        .map(|r| (r.completed_at_s, r.episode_id))
}

struct Row {
    city: String,
    fixed: f64,
    /// (name, mean delay) per controller.
    delays: Vec<(&'static str, f64)>,
    train_s: f64,
    at_40: Option<(f64, u64)>,
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let cities: Vec<String> = if args.is_empty() {
        RESCO.iter().map(|r| r.0.to_string()).collect()
    } else {
        args
    };
    let episodes: u64 = env_or("GW_EPISODES", 1000);
    let cap = Duration::from_secs_f64(60.0 * env_or("GW_TRAIN_MINUTES", 15.0));
    let n_seeds: u64 = env_or("GW_SEEDS", 5);
    let out: PathBuf = env_or("GW_OUT", PathBuf::from("target/bench-cities"));
    let mut rows = Vec::new();
    for city in &cities {
        eprintln!("== {city}: training dqn on micro, 2 workers, {episodes} episodes (cap {cap:?})");
        let dqn_dir = out.join(format!("{city}-dqn"));
        let web_dir = out.join(format!("{city}-webster"));
        let _ = std::fs::remove_dir_all(&dqn_dir);
        let _ = std::fs::remove_dir_all(&web_dir);
        let train_s = train(city, "dqn", 2, episodes, cap, &dqn_dir);
        train(city, "webster", 1, 1, cap, &web_dir);
        let at_40 = first_at(&dqn_dir, -40.0);
        let controllers: [(&'static str, String, bool); 4] = [
            ("webster", format!("policy:{}", web_dir.display()), false),
            ("greedy", "greedy".into(), true),
            ("max-pressure", "max-pressure".into(), true),
            ("dqn", format!("policy-best:{}", dqn_dir.display()), true),
        ];
        let mut sums = vec![0.0; controllers.len()];
        let mut fixed = 0.0;
        for k in 0..n_seeds {
            let seed = SEED_BASE + k;
            eprintln!("  {city}: SUMO seed {seed}");
            for (i, (_, c, phases)) in controllers.iter().enumerate() {
                let (agent, baseline) = simulate(city, c, *phases, seed);
                sums[i] += agent;
                if i == 0 {
                    fixed += baseline;
                }
            }
        }
        let n = n_seeds as f64;
        rows.push(Row {
            city: city.clone(),
            fixed: fixed / n,
            delays: controllers
                .iter()
                .zip(&sums)
                .map(|((name, _, _), s)| (*name, s / n))
                .collect(),
            train_s,
            at_40,
        });
        print_table(&rows, n_seeds);
    }
}

fn print_table(rows: &[Row], n_seeds: u64) {
    println!();
    println!("mean delay in SUMO over {n_seeds} held-out seeds, s (ratio to fixed); dqn trained on micro, 2 workers");
    println!(
        "| city | fixed | webster | greedy | max-pressure | dqn (kept best) | RESCO best learner | RESCO greedy/max-pressure | dqn training | first eval at −40 % |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|");
    for r in rows {
        let cell = |d: f64| format!("{d:.1} ({:.2})", d / r.fixed);
        let resco = RESCO.iter().find(|x| x.0 == r.city);
        let resco_cell = |v: f64| match resco.and_then(|x| x.1) {
            Some(f) => format!("{v:.1} ({:.2})", v / f),
            None => format!("{v:.1}"),
        };
        let (best, gmp) = resco.map_or(("–".into(), "–".into()), |x| {
            (resco_cell(x.2), resco_cell(x.3))
        });
        let at = r
            .at_40
            .map_or("never".into(), |(s, e)| format!("{s:.0} s (episode {e})"));
        println!(
            "| {} | {:.1} | {} | {} | {} | {} | {} | {} | {:.0} s | {} |",
            r.city,
            r.fixed,
            cell(r.delays[0].1),
            cell(r.delays[1].1),
            cell(r.delays[2].1),
            cell(r.delays[3].1),
            best,
            gmp,
            r.train_s,
            at
        );
    }
}
