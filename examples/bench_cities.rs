//! Real-city control: for each RESCO city, trains the `phases` learner
//! (dqn) on the built-in engine with 2 workers, `GW_RUNS` times (3; at most
//! 15 minutes each), then evaluates each run's kept policy **in SUMO** on 5
//! seeds no training episode used, beside fixed (the city's own program),
//! webster, greedy and max-pressure on the same seeds. Prints mean delay
//! (RESCO's: time loss plus departure delay per vehicle, unfinished and
//! never-inserted ones included) and the ratio to fixed (dqn: the mean of
//! the runs' ratios and the worst run's), with RESCO's published ratios
//! beside them; the built-in engine's delay under max-pressure against
//! SUMO's on the same seeds; the learner clock at the first run's first
//! evaluation at −40 % or better; and each run's best and last windows of
//! 10 evaluations in the built-in engine (a last window far above the best
//! is a training that collapsed). Then, when cologne8 was trained, its
//! first run's policy zero-shot on every other city, in SUMO. Asserts
//! nothing about time.
//!
//!   cargo build --release && cargo run --release --example bench_cities [-- CITY ...]
//!
//! Cities: every RESCO city (the default; `greenwave scenario fetch resco`
//! first): cologne1 cologne3 cologne8 ingolstadt1 ingolstadt7 ingolstadt21
//! grid4x4 arterial4x4. `GW_EPISODES` sets the training budget (1,000
//! episodes), `GW_TRAIN_MINUTES` the wall-clock cap (15), `GW_RUNS` the
//! trainings per city (3), `GW_SEEDS` the SUMO seeds (5), `GW_OUT` where
//! the runs go (target/bench-cities).

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

#[path = "support/mod.rs"]
mod support;

use support::greenwave;

/// RESCO's figures (Ault & Sharon 2021, SUMO 1.9): the best learner's and
/// greedy/max-pressure's (the better of the two) mean delay, as ratios to
/// fixed or, where RESCO ran no fixed program, in s.
enum Resco {
    Ratios(f64, f64),
    Delays(f64, f64),
    Unpublished,
}

const RESCO: &[(&str, Resco)] = &[
    ("cologne1", Resco::Ratios(26.1 / 56.6, 27.8 / 56.6)),
    ("cologne3", Resco::Ratios(24.0 / 46.4, 90.7 / 46.4)),
    ("cologne8", Resco::Ratios(21.6 / 63.8, 21.9 / 63.8)),
    ("ingolstadt1", Resco::Ratios(20.9 / 39.4, 23.6 / 39.4)),
    ("ingolstadt7", Resco::Ratios(0.34, 0.51)),
    ("ingolstadt21", Resco::Ratios(0.45, 0.57)),
    ("grid4x4", Resco::Delays(33.0, 34.3)),
    ("arterial4x4", Resco::Unpublished),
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
    let took = started.elapsed().as_secs_f64();
    // The learner process `train` started may still be writing its last
    // checkpoint after `train` itself is gone: wait until its store opens.
    let waiting = Instant::now();
    while learner::server::store::Store::open(dir).is_err() {
        assert!(
            waiting.elapsed() < Duration::from_secs(120),
            "{}: the learner's store stays locked",
            dir.display()
        );
        std::thread::sleep(Duration::from_millis(500));
    }
    took
}

/// `simulate --json` in SUMO: (agent, baseline) mean delay.
fn simulate(city: &str, controller: &str, phases: bool, seed: u64) -> (f64, f64) {
    simulate_on("sumo", city, controller, phases, seed)
}

/// `simulate --json` on `backend`: (agent, baseline) mean delay.
fn simulate_on(backend: &str, city: &str, controller: &str, phases: bool, seed: u64) -> (f64, f64) {
    let mut cmd = Command::new(greenwave());
    cmd.args([
        "simulate",
        "--scenario",
        &format!("resco/{city}"),
        "--backend",
        backend,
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

/// The run's evaluation episodes in completion order; `None` when its
/// store cannot be read.
fn evaluations(dir: &Path) -> Option<Vec<learner::server::store::EpisodeRecord>> {
    let store = learner::server::store::Store::open(dir).ok()?;
    let mut evals: Vec<_> = store
        .episodes()
        .ok()?
        .into_iter()
        .filter(|r| !r.explore)
        .collect();
    evals.sort_by(|a, b| a.completed_at_s.total_cmp(&b.completed_at_s));
    Some(evals)
}

/// The learner clock (s) at the first evaluation episode at `pct` % delay
/// change or better, and the episode.
fn first_at(dir: &Path, pct: f64) -> Option<(f64, u64)> {
    evaluations(dir)?
        .iter()
        .find(|r| r.delay_change_pct <= pct)
        .map(|r| (r.completed_at_s, r.episode_id))
}

/// The run's best and last windows of `RECENT_EVALS` consecutive
/// evaluation episodes (in completion order): their mean delay change, %.
/// The learner keeps the best window's policy; the last window is where the
/// training ended. `None` with fewer evaluations than one window.
fn windows(dir: &Path) -> Option<(f64, f64)> {
    use learner::server::state::RECENT_EVALS;
    let means: Vec<f64> = evaluations(dir)?
        .windows(RECENT_EVALS)
        .map(|w| w.iter().map(|r| r.delay_change_pct).sum::<f64>() / w.len() as f64)
        .collect();
    let best = means.iter().copied().fold(f64::INFINITY, f64::min);
    Some((best, *means.last()?))
}

struct Row {
    city: String,
    fixed: f64,
    /// (name, mean delay) per training-free controller.
    delays: Vec<(&'static str, f64)>,
    /// Each dqn run's kept policy: mean delay.
    dqn: Vec<f64>,
    /// The built-in engine's mean delay under max-pressure, same seeds.
    micro_max_pressure: f64,
    /// Each dqn run's training wall seconds.
    train_s: Vec<f64>,
    /// Each dqn run's (best, last) evaluation window ([`windows`]).
    windows: Vec<Option<(f64, f64)>>,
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
    let n_runs: usize = env_or("GW_RUNS", 3).max(1);
    let n_seeds: u64 = env_or("GW_SEEDS", 5);
    let out: PathBuf = env_or("GW_OUT", PathBuf::from("target/bench-cities"));
    let mut rows = Vec::new();
    for city in &cities {
        let web_dir = out.join(format!("{city}-webster"));
        let _ = std::fs::remove_dir_all(&web_dir);
        train(city, "webster", 1, 1, cap, &web_dir);
        let mut train_s = Vec::new();
        let mut dqn_dirs = Vec::new();
        for run in 0..n_runs {
            eprintln!(
                "== {city}: training dqn on micro, run {}/{n_runs}, 2 workers, {episodes} episodes (cap {cap:?})",
                run + 1
            );
            let dir = out.join(format!("{city}-dqn-{}", run + 1));
            let _ = std::fs::remove_dir_all(&dir);
            train_s.push(train(city, "dqn", 2, episodes, cap, &dir));
            dqn_dirs.push(dir);
        }
        let at_40 = first_at(&dqn_dirs[0], -40.0);
        let run_windows: Vec<Option<(f64, f64)>> = dqn_dirs.iter().map(|d| windows(d)).collect();
        let mut controllers: Vec<(&'static str, String, bool)> = vec![
            ("webster", format!("policy:{}", web_dir.display()), false),
            ("greedy", "greedy".into(), true),
            ("max-pressure", "max-pressure".into(), true),
        ];
        let n_fixed = controllers.len();
        for (run, (dir, w)) in dqn_dirs.iter().zip(&run_windows).enumerate() {
            // A run keeps a policy once a full window of evaluations is
            // done; one stopped by the cap before that has none to judge.
            if w.is_none() {
                eprintln!(
                    "  {city}: dqn run {} kept no policy within the cap (fewer evaluations than one window); it is left out of the dqn columns",
                    run + 1
                );
                continue;
            }
            controllers.push(("dqn", format!("policy-best:{}", dir.display()), true));
        }
        let mut sums = vec![0.0; controllers.len()];
        let mut fixed = 0.0;
        let mut micro_mp = 0.0;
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
            micro_mp += simulate_on("micro", city, "max-pressure", true, seed).0;
        }
        let n = n_seeds as f64;
        rows.push(Row {
            city: city.clone(),
            fixed: fixed / n,
            delays: controllers[..n_fixed]
                .iter()
                .zip(&sums)
                .map(|((name, _, _), s)| (*name, s / n))
                .collect(),
            dqn: sums[n_fixed..].iter().map(|s| s / n).collect(),
            micro_max_pressure: micro_mp / n,
            train_s,
            windows: run_windows,
            at_40,
        });
        print_table(&rows, n_seeds, n_runs);
    }
    // The cologne8-trained policy, zero-shot, on every other city.
    // (Only when its first run kept a policy.)
    if rows
        .iter()
        .any(|r| r.city == "cologne8" && matches!(r.windows.first(), Some(Some(_))))
    {
        let policy = format!("policy-best:{}", out.join("cologne8-dqn-1").display());
        println!();
        println!(
            "cologne8's first dqn run, zero-shot, in SUMO over {n_seeds} held-out seeds: mean delay, s (ratio to fixed)"
        );
        println!("| city | fixed | cologne8's dqn | the city's own dqn (mean of runs) |");
        println!("|---|---|---|---|");
        for r in rows.iter().filter(|r| r.city != "cologne8") {
            let mut sum = 0.0;
            for k in 0..n_seeds {
                sum += simulate(&r.city, &policy, true, SEED_BASE + k).0;
            }
            let d = sum / n_seeds as f64;
            let own = r.dqn.iter().sum::<f64>() / r.dqn.len() as f64;
            println!(
                "| {} | {:.1} | {d:.1} ({:.2}) | {own:.1} ({:.2}) |",
                r.city,
                r.fixed,
                d / r.fixed,
                own / r.fixed
            );
        }
    }
}

fn print_table(rows: &[Row], n_seeds: u64, n_runs: usize) {
    println!();
    println!(
        "mean delay in SUMO over {n_seeds} held-out seeds, s (ratio to fixed); dqn trained on micro, 2 workers, {n_runs} runs"
    );
    println!(
        "| city | fixed | webster | greedy | max-pressure | dqn, mean of runs | dqn, worst run | RESCO best learner | RESCO greedy/max-pressure | micro vs SUMO, max-pressure delay | dqn training | first eval at −40 % | dqn evaluations (micro): best window, last window, per run |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for r in rows {
        let cell = |d: f64| format!("{d:.1} ({:.2})", d / r.fixed);
        let resco = RESCO.iter().find(|x| x.0 == r.city).map(|x| &x.1);
        let (best, gmp) = match resco {
            Some(Resco::Ratios(b, g)) => (format!("{b:.2}"), format!("{g:.2}")),
            Some(Resco::Delays(b, g)) => (format!("{b:.1} s"), format!("{g:.1} s")),
            Some(Resco::Unpublished) | None => ("–".into(), "–".into()),
        };
        let at = r
            .at_40
            .map_or("never".into(), |(s, e)| format!("{s:.0} s (episode {e})"));
        let kept = |d: f64| {
            if r.dqn.is_empty() {
                "no policy kept".to_string()
            } else if r.dqn.len() < r.windows.len() {
                format!("{} ({} of {} runs)", cell(d), r.dqn.len(), r.windows.len())
            } else {
                cell(d)
            }
        };
        let dqn_mean = r.dqn.iter().sum::<f64>() / r.dqn.len() as f64;
        let dqn_worst = r.dqn.iter().copied().fold(f64::MIN, f64::max);
        let mp = r.delays[2].1;
        let train: Vec<String> = r.train_s.iter().map(|s| format!("{s:.0}")).collect();
        let windows: Vec<String> = r
            .windows
            .iter()
            .map(|w| w.map_or("–".into(), |(b, l)| format!("{b:+.1}/{l:+.1} %")))
            .collect();
        println!(
            "| {} | {:.1} | {} | {} | {} | {} | {} | {} | {} | {:+.1} % | {} s | {} | {} |",
            r.city,
            r.fixed,
            cell(r.delays[0].1),
            cell(r.delays[1].1),
            cell(mp),
            kept(dqn_mean),
            kept(dqn_worst),
            best,
            gmp,
            100.0 * (r.micro_max_pressure - mp) / mp,
            train.join(", "),
            at,
            windows.join(", ")
        );
    }
}
