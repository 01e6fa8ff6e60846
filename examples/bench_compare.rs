//! The paper's comparison as a benchmark program: `greenwave experiment` on
//! network-a and network-b with every algorithm, then the figures the paper
//! argues from and plain answers to its two claims.
//!
//! ```text
//! cargo run --release --example bench_compare
//! cargo run --release --example bench_compare -- --episodes-a 100 --episodes-b 60 --repeats 5
//! ```
//!
//! Defaults are sized to finish in about ten minutes on two cores. Every
//! trial's state directory, the tables and report.html stay under `--out`.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use anyhow::{bail, Context, Result};
use clap::Parser;
use common::algo::Algo;
use serde_json::Value;

#[derive(Parser)]
#[command(about = "Compare DDPG with Q-learning, random, fixed and Webster timings")]
struct Args {
    /// Episodes per trial on network-a.
    #[arg(long, default_value_t = 300)]
    episodes_a: u64,
    /// Episodes per trial on network-b.
    #[arg(long, default_value_t = 120)]
    episodes_b: u64,
    /// Trials per algorithm and scenario.
    #[arg(long, default_value_t = 3)]
    repeats: u64,
    /// Worker processes per trial.
    #[arg(long, default_value_t = 2)]
    workers: usize,
    /// Every n-th episode is an evaluation.
    #[arg(long, default_value_t = 5)]
    eval_every: u64,
    /// Algorithms (default: every algorithm this build has).
    #[arg(long, value_delimiter = ',')]
    algos: Vec<String>,
    /// Output folder (default target/bench-compare-<unix time>).
    #[arg(long)]
    out: Option<PathBuf>,
}

/// One algorithm's summary line, as `greenwave experiment` wrote it.
struct Line {
    algo: String,
    best: f64,
    delay_mean: f64,
    delay_std: f64,
    reward_std: f64,
    agent_delay: f64,
    baseline_delay: f64,
}

/// The greenwave binary of the same profile as this example, built first
/// when cargo runs us so that the comparison never uses a stale binary.
fn greenwave_binary() -> Result<PathBuf> {
    if let Some(p) = std::env::var_os("GREENWAVE_BIN") {
        return Ok(PathBuf::from(p));
    }
    let me = std::env::current_exe()?;
    // target/<profile>/examples/bench_compare → target/<profile>/greenwave
    let profile_dir = me
        .parent()
        .and_then(Path::parent)
        .context("locating the target folder from this example's path")?;
    if let Some(cargo) = std::env::var_os("CARGO") {
        let release = profile_dir.file_name().is_some_and(|n| n == "release");
        let mut cmd = Command::new(cargo);
        cmd.args(["build", "--bin", "greenwave"]);
        if release {
            cmd.arg("--release");
        }
        let status = cmd.status().context("building the greenwave binary")?;
        if !status.success() {
            bail!("cargo build --bin greenwave failed ({status})");
        }
    }
    let bin = profile_dir.join("greenwave");
    if !bin.is_file() {
        bail!(
            "{}: no greenwave binary; build it (cargo build --release) or set GREENWAVE_BIN",
            bin.display()
        );
    }
    Ok(bin)
}

fn run_scenario(
    bin: &Path,
    args: &Args,
    algos: &[String],
    scenario: &str,
    episodes: u64,
    out: &Path,
) -> Result<Vec<Line>> {
    let dir = out.join(scenario);
    let started = Instant::now();
    let status = Command::new(bin)
        .args(["experiment", "--scenario", scenario])
        .args(["--algos", &algos.join(",")])
        .args(["--episodes", &episodes.to_string()])
        .args(["--repeats", &args.repeats.to_string()])
        .args(["--workers", &args.workers.to_string()])
        .args(["--eval-every", &args.eval_every.to_string()])
        .arg("--out")
        .arg(&dir)
        .stdout(std::process::Stdio::null())
        .status()
        .context("starting greenwave experiment")?;
    if !status.success() {
        bail!("greenwave experiment on {scenario} failed ({status})");
    }
    let wall = started.elapsed().as_secs_f64();
    let path = dir.join("summary.json");
    let summary: Value = serde_json::from_str(
        &std::fs::read_to_string(&path).with_context(|| format!("reading {}", path.display()))?,
    )
    .with_context(|| format!("parsing {}", path.display()))?;
    let f = |v: &Value| v.as_f64().unwrap_or(f64::NAN);
    let lines: Vec<Line> = summary
        .as_array()
        .with_context(|| format!("{}: expected a list of algorithms", path.display()))?
        .iter()
        .map(|s| Line {
            algo: s["algo"].as_str().unwrap_or("?").to_string(),
            best: f(&s["best_trial_avg_reward"]),
            delay_mean: f(&s["delay_change_mean_pct"]),
            delay_std: f(&s["delay_change_std_pct"]),
            reward_std: f(&s["reward_std_last"]),
            agent_delay: f(&s["agent_delay_s"]),
            baseline_delay: f(&s["baseline_delay_s"]),
        })
        .collect();
    let trials = algos.len() as u64 * args.repeats;
    println!(
        "\n{scenario}: {} algorithms × {} repeats × {episodes} episodes in {wall:.0} s ({:.2} s per episode incl. start-up); report {}",
        algos.len(),
        args.repeats,
        wall / (trials * episodes) as f64,
        dir.join("report.html").display()
    );
    println!(
        "  {:<10} {:>14} {:>22} {:>14} {:>23}",
        "algorithm", "best trial", "delay change %", "reward std", "delay s agent/base"
    );
    for l in &lines {
        println!(
            "  {:<10} {:>+14.5} {:>+11.2} ± {:<8.2} {:>14.5} {:>12.1} / {:<8.1}",
            l.algo,
            l.best,
            l.delay_mean,
            l.delay_std,
            l.reward_std,
            l.agent_delay,
            l.baseline_delay
        );
    }
    Ok(lines)
}

fn find(lines: &[Line], algo: Algo) -> Option<&Line> {
    lines.iter().find(|l| l.algo == algo.name())
}

fn yes(b: bool) -> &'static str {
    if b {
        "yes"
    } else {
        "no"
    }
}

fn main() -> Result<()> {
    let args = Args::parse();
    let algos: Vec<String> = if args.algos.is_empty() {
        Algo::ALL.map(|a| a.name().to_string()).to_vec()
    } else {
        args.algos.clone()
    };
    let out = args.out.clone().unwrap_or_else(|| {
        let t = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map(|d| d.as_secs())
            .unwrap_or(0);
        PathBuf::from(format!("target/bench-compare-{t}"))
    });
    let bin = greenwave_binary()?;
    println!(
        "bench_compare: {} on network-a ({} episodes) and network-b ({} episodes), {} repeats, {} workers; output {}",
        algos.join(", "),
        args.episodes_a,
        args.episodes_b,
        args.repeats,
        args.workers,
        out.display()
    );
    println!(
        "best trial: the best repeat's mean evaluation reward over the last half of training; \
         delay change: mean ± std over repeats of those evaluations; reward std: spread of the \
         episode reward over the last half, mean over repeats"
    );
    let a = run_scenario(&bin, &args, &algos, "network-a", args.episodes_a, &out)?;
    let b = run_scenario(&bin, &args, &algos, "network-b", args.episodes_b, &out)?;

    println!();
    match (find(&a, Algo::Ddpg), find(&a, Algo::QLearning)) {
        (Some(d), Some(q)) => {
            let matches = d.best >= q.best;
            let steadier = d.reward_std < q.reward_std;
            println!(
                "network-a: DDPG best trial {:+.5} vs Q-learning {:+.5}: DDPG at least matches Q-learning: {}",
                d.best, q.best, yes(matches)
            );
            println!(
                "network-a: reward std over the last half {:.5} (DDPG) vs {:.5} (Q-learning), ratio {:.2}: DDPG less unstable: {}",
                d.reward_std,
                q.reward_std,
                d.reward_std / q.reward_std,
                yes(steadier)
            );
            println!(
                "network-a: DDPG matches Q-learning with less instability: {}",
                yes(matches && steadier)
            );
        }
        _ => println!(
            "network-a: DDPG vs Q-learning not compared: both must be among the algorithms"
        ),
    }
    match (find(&b, Algo::Ddpg), find(&b, Algo::QLearning), find(&b, Algo::Random)) {
        (Some(d), Some(q), Some(r)) => {
            println!(
                "network-b: DDPG best trial {:+.5} vs Q-learning {:+.5} vs random {:+.5}: DDPG improves on both: {}",
                d.best,
                q.best,
                r.best,
                yes(d.best > q.best && d.best > r.best)
            );
            println!(
                "network-b: delay change DDPG {:+.2} % vs Q-learning {:+.2} % vs random {:+.2} %",
                d.delay_mean, q.delay_mean, r.delay_mean
            );
        }
        _ => println!(
            "network-b: DDPG vs Q-learning and random not compared: all three must be among the algorithms"
        ),
    }
    for (name, lines) in [("network-a", &a), ("network-b", &b)] {
        if let (Some(d), Some(w)) = (find(lines, Algo::Ddpg), find(lines, Algo::Webster)) {
            println!(
                "{name}: delay change DDPG {:+.2} % vs Webster {:+.2} % (the expert reference)",
                d.delay_mean, w.delay_mean
            );
        }
    }
    Ok(())
}
