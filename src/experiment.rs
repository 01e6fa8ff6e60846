//! `greenwave experiment`: the paper's comparison — every algorithm trained
//! `repeats` times on one scenario with different seeds, then one report.
//!
//! Each trial is a real `greenwave train` (this binary, learner and worker
//! processes) on its own state directory `OUT/runs/<algo>-<repeat>`, so a
//! trial here is exactly what a person would run by hand. Trials run one
//! after another: each already uses every worker it is given, and the
//! machine's cores are better spent on workers than on parallel learners.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use anyhow::{bail, Context, Result};
use common::algo::Algo;

use crate::report::{self, ReportOptions};

#[derive(clap::Args)]
pub struct Args {
    /// Built-in name, cached name (resco/cologne8) or folder.
    #[arg(long)]
    pub scenario: String,
    /// Algorithms to compare, comma-separated.
    // The default is every `splits` algorithm (`Algo::SPLITS`, checked by a test).
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "ddpg,qlearning,random,fixed,webster"
    )]
    pub algos: Vec<String>,
    /// Episodes per trial.
    #[arg(long, default_value_t = 30)]
    pub episodes: u64,
    /// Trials per algorithm; repeat r trains with seed r + 1.
    #[arg(long, default_value_t = 3)]
    pub repeats: u64,
    /// Worker processes per trial.
    #[arg(long, default_value_t = 2)]
    pub workers: usize,
    /// Every n-th episode is an evaluation (no noise, fixed seeds); the learner's default otherwise.
    #[arg(long)]
    pub eval_every: Option<u64>,
    /// Simulation backend: micro or sumo.
    #[arg(long)]
    pub backend: Option<String>,
    /// TOML file with learner and DDPG settings, passed to every trial.
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Share of each trial's episodes, at its end, that the summary averages over.
    #[arg(long, default_value_t = report::DEFAULT_LAST_FRACTION)]
    pub last_fraction: f64,
    /// Output folder: runs/, results, summary, figures and report.html.
    #[arg(long)]
    pub out: PathBuf,
}

/// One trial to run: which algorithm, which repeat, where.
struct Trial {
    algo: Algo,
    repeat: u64,
    seed: u64,
    dir: PathBuf,
}

/// The algorithms to compare, once the arguments are known to make sense.
fn check(args: &Args) -> Result<Vec<Algo>> {
    if args.algos.is_empty() {
        bail!("--algos: name at least one algorithm");
    }
    let algos = args
        .algos
        .iter()
        .map(|a| {
            a.parse::<Algo>()
                .map_err(|e| anyhow::anyhow!("--algos {e}"))
        })
        .collect::<Result<Vec<Algo>>>()?;
    let mut seen = Vec::new();
    for a in &algos {
        if seen.contains(&a) {
            bail!("--algos names {a} twice; use --repeats for more trials");
        }
        seen.push(a);
    }
    if args.episodes == 0 {
        bail!("--episodes 0: an experiment trains at least one episode per trial");
    }
    if args.repeats == 0 {
        bail!("--repeats 0: an experiment runs at least one trial per algorithm");
    }
    if args.workers == 0 {
        bail!("--workers 0: training needs at least one worker");
    }
    if !(args.last_fraction > 0.0 && args.last_fraction <= 1.0) {
        bail!(
            "--last-fraction {}: expected a share in (0, 1]",
            args.last_fraction
        );
    }
    Ok(algos)
}

/// Episodes a trial directory already holds, or None when it holds no run yet.
fn recorded(dir: &Path) -> Result<Option<usize>> {
    if !dir.join("greenwave.sled").exists() {
        return Ok(None);
    }
    Ok(Some(learner::server::store::read_history(dir)?.len()))
}

pub fn run(args: Args) -> Result<()> {
    let algos = check(&args)?;
    let exe = std::env::current_exe().context("locating the greenwave binary")?;
    let runs_dir = args.out.join("runs");
    std::fs::create_dir_all(&runs_dir)
        .with_context(|| format!("creating {}", runs_dir.display()))?;

    let trials: Vec<Trial> = algos
        .iter()
        .flat_map(|&a| {
            let runs_dir = &runs_dir;
            (0..args.repeats).map(move |r| Trial {
                algo: a,
                repeat: r,
                seed: r + 1,
                dir: runs_dir.join(format!("{a}-{r}")),
            })
        })
        .collect();

    let bar = indicatif::ProgressBar::new(trials.len() as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{elapsed_precise} [{bar:30}] {pos}/{len} trials  {msg}",
        )
        .expect("valid template")
        .progress_chars("=> "),
    );
    for t in &trials {
        bar.set_message(format!(
            "{} repeat {} (seed {}), {} episodes",
            t.algo, t.repeat, t.seed, args.episodes
        ));
        let started = Instant::now();
        match recorded(&t.dir)? {
            Some(n) if n as u64 == args.episodes => {
                bar.suspend(|| {
                    eprintln!(
                        "{} repeat {}: reusing {} ({n} episodes already recorded)",
                        t.algo,
                        t.repeat,
                        t.dir.display()
                    )
                });
                bar.inc(1);
                continue;
            }
            Some(n) if n as u64 > args.episodes => bail!(
                "{}: holds {n} episodes, more than --episodes {}; use another --out",
                t.dir.display(),
                args.episodes
            ),
            _ => {}
        }
        let status = train(&exe, &args, t)?;
        bar.suspend(|| eprintln!(
            "{} repeat {} (seed {}): {} episodes in {:.1} s; last evaluations: reward {:+.5}, delay change {:+.1} %",
            t.algo,
            t.repeat,
            t.seed,
            status["episodes_completed"],
            started.elapsed().as_secs_f64(),
            status["recent_avg_reward"].as_f64().unwrap_or(f64::NAN),
            status["recent_delay_change_pct"].as_f64().unwrap_or(f64::NAN),
        ));
        bar.inc(1);
    }
    bar.finish_and_clear();

    let dirs: Vec<(PathBuf, Option<u64>)> = trials
        .iter()
        .map(|t| (t.dir.clone(), Some(t.seed)))
        .collect();
    let runs = report::load_runs(&dirs)?;
    let opts = ReportOptions {
        title: format!(
            "greenwave experiment: {} on {}, {} episodes × {} repeats",
            args.algos.join(", "),
            args.scenario,
            args.episodes,
            args.repeats
        ),
        last_fraction: args.last_fraction,
    };
    let files = report::write(&runs, &args.out, &opts)?;
    print!(
        "{}",
        std::fs::read_to_string(&files.summary_md)
            .with_context(|| format!("reading {}", files.summary_md.display()))?
    );
    println!(
        "\n{} trials under {}; wrote {} files, the report is {}",
        trials.len(),
        runs_dir.display(),
        files.all().len(),
        files.html.display()
    );
    Ok(())
}

/// Runs one trial with `greenwave train` and returns its final status.
fn train(exe: &Path, args: &Args, t: &Trial) -> Result<serde_json::Value> {
    let mut cmd = Command::new(exe);
    cmd.arg("train")
        .args(["--scenario", &args.scenario])
        .args(["--algo", t.algo.name()])
        .args(["--episodes", &args.episodes.to_string()])
        .args(["--workers", &args.workers.to_string()])
        .args(["--seed", &t.seed.to_string()])
        .arg("--state-dir")
        .arg(&t.dir)
        .arg("--json");
    if let Some(e) = args.eval_every {
        cmd.args(["--eval-every", &e.to_string()]);
    }
    if let Some(b) = &args.backend {
        cmd.args(["--backend", b]);
    }
    if let Some(c) = &args.config {
        cmd.arg("--config").arg(c);
    }
    let out = cmd
        .output()
        .with_context(|| format!("starting {} train", exe.display()))?;
    if !out.status.success() {
        bail!(
            "training {} repeat {} (seed {}) in {} failed ({}):\n{}",
            t.algo,
            t.repeat,
            t.seed,
            t.dir.display(),
            out.status,
            String::from_utf8_lossy(&out.stderr).trim_end()
        );
    }
    let text = String::from_utf8_lossy(&out.stdout);
    // `train --json` prints one JSON object last; anything before it is not ours to parse.
    let start = text.find('{').unwrap_or(0);
    serde_json::from_str(&text[start..]).with_context(|| {
        format!(
            "training {} repeat {}: expected the final status as JSON on stdout, got:\n{}",
            t.algo, t.repeat, text
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(algos: &[&str]) -> Args {
        Args {
            scenario: "network-a".into(),
            algos: algos.iter().map(|s| s.to_string()).collect(),
            episodes: 6,
            repeats: 2,
            workers: 1,
            eval_every: None,
            backend: None,
            config: None,
            last_fraction: 0.5,
            out: PathBuf::from("unused"),
        }
    }

    #[test]
    fn rejects_what_would_fail_or_mislead_late() {
        assert!(check(&args(&["ddpg"])).is_ok());
        let e = check(&args(&["ddpg", "sarsa"])).unwrap_err().to_string();
        assert!(e.contains("sarsa") && e.contains("ddpg"), "{e}");
        let e = check(&args(&["ddpg", "ddpg"])).unwrap_err().to_string();
        assert!(e.contains("twice"), "{e}");
        assert!(check(&args(&[])).is_err());
        for bad in [
            Args {
                episodes: 0,
                ..args(&["ddpg"])
            },
            Args {
                repeats: 0,
                ..args(&["ddpg"])
            },
            Args {
                workers: 0,
                ..args(&["ddpg"])
            },
            Args {
                last_fraction: 0.0,
                ..args(&["ddpg"])
            },
            Args {
                last_fraction: 1.5,
                ..args(&["ddpg"])
            },
        ] {
            assert!(check(&bad).is_err());
        }
    }

    /// `--algos`' default is written out for the help text; it must stay
    /// every algorithm of the paper's (`splits`) comparison.
    #[test]
    fn the_default_compares_every_algorithm() {
        #[derive(clap::Parser)]
        struct Cli {
            #[command(flatten)]
            args: Args,
        }
        let cli =
            <Cli as clap::Parser>::try_parse_from(["greenwave", "--scenario", "a", "--out", "o"])
                .unwrap();
        assert_eq!(check(&cli.args).unwrap(), Algo::SPLITS);
    }
}
