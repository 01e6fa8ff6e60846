//! `greenwave train`: the main job on one machine — a learner and N worker
//! processes on loopback (real processes, real gRPC), a progress bar, a clean
//! stop after the episodes, and a summary.

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use anyhow::{bail, Context, Result};
use proto::StatusRequest;

use crate::serve::{connect, status_json, RunFlags};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub run: RunFlags,
    /// Worker processes to start.
    #[arg(long, default_value_t = 2)]
    pub workers: usize,
    /// State directory (default greenwave-runs/<scenario>-<algo>); an existing one is resumed.
    #[arg(long)]
    pub state_dir: Option<PathBuf>,
    /// Print the final status as one JSON object instead of the summary.
    #[arg(long)]
    pub json: bool,
}

/// Default episode budget of `train`: a few minutes on a laptop even on
/// resco/cologne8 with dqn, and long enough for DDPG on network-a to settle
/// near the best constant split (−19.4 % delay over eight seeds at 300
/// episodes, about −15 % at 100).
pub const DEFAULT_EPISODES: u64 = 300;

/// Default algorithm of `train` (without --algo or --config).
pub const DEFAULT_ALGO: common::algo::Algo = common::algo::Algo::Dqn;

/// A child process that is killed when dropped, so that an error or a
/// Ctrl-C in `train` never leaves a learner or worker behind.
struct Owned {
    name: String,
    child: Child,
}

impl Owned {
    fn terminate(&mut self) {
        // SIGTERM first: the learner writes a last checkpoint.
        unsafe {
            libc::kill(self.child.id() as i32, libc::SIGTERM);
        }
    }

    fn wait_timeout(&mut self, t: Duration) -> Option<std::process::ExitStatus> {
        let until = Instant::now() + t;
        while Instant::now() < until {
            if let Ok(Some(s)) = self.child.try_wait() {
                return Some(s);
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        None
    }
}

impl Drop for Owned {
    fn drop(&mut self) {
        if let Ok(None) = self.child.try_wait() {
            self.terminate();
            if self.wait_timeout(Duration::from_secs(10)).is_none() {
                let _ = self.child.kill();
                let _ = self.child.wait();
            }
        }
    }
}

/// Whether the learner TOML file at `path` sets `algo` itself.
fn config_names_algo(path: Option<&Path>) -> Result<bool> {
    let Some(p) = path else { return Ok(false) };
    let text = std::fs::read_to_string(p).with_context(|| format!("reading {}", p.display()))?;
    let table: toml::Table =
        toml::from_str(&text).map_err(|e| anyhow::anyhow!("{}: {e}", p.display()))?;
    Ok(table.contains_key("algo"))
}

fn log_file(dir: &Path, name: &str) -> Result<std::fs::File> {
    std::fs::create_dir_all(dir)?;
    let p = dir.join(format!("{name}.log"));
    std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(&p)
        .with_context(|| format!("opening {}", p.display()))
}

pub fn run(mut args: Args) -> Result<()> {
    if args.workers == 0 {
        bail!("--workers 0: training needs at least one worker");
    }
    if args.run.episodes.is_none() && args.run.config.is_none() {
        args.run.episodes = Some(DEFAULT_EPISODES);
    }
    // The main job's default is the controller that cuts delay on real
    // cities (acyclic phase selection); the paper's DDPG is `--algo ddpg`.
    if args.run.algo.is_none() && !config_names_algo(args.run.config.as_deref())? {
        args.run.algo = Some(DEFAULT_ALGO.name().to_string());
    }
    let cfg = args.run.config()?;
    let state_dir = args.state_dir.clone().unwrap_or_else(|| {
        learner::server::config::default_state_dir(&args.run.scenario, cfg.algo)
    });
    let logs = state_dir.join("logs");
    let exe = std::env::current_exe().context("locating the greenwave binary")?;

    // The local processes share a fresh token: nothing else on this machine
    // can feed the run.
    let token = fresh_token();
    let mut cmd = Command::new(&exe);
    cmd.env("GREENWAVE_TOKEN", &token);
    cmd.arg("learner")
        .arg("--scenario")
        .arg(&args.run.scenario)
        .arg("--listen")
        .arg("127.0.0.1:0")
        .arg("--state-dir")
        .arg(&state_dir)
        .arg("--algo")
        .arg(cfg.algo.name())
        .arg("--backend")
        .arg(&cfg.backend)
        .arg("--episodes")
        .arg(cfg.episodes.to_string())
        .arg("--seed")
        .arg(cfg.seed.to_string())
        .arg("--eval-every")
        .arg(cfg.eval_every.to_string())
        .arg("--eval-backend")
        .arg(cfg.eval_backend());
    // Evaluation episodes on another backend run on one more worker.
    let eval_worker = cfg.eval_backend() != cfg.backend;
    if eval_worker && cfg.eval_backend() == "sumo" {
        worker::sumo::find_sumo().map_err(|e| {
            anyhow::anyhow!("--eval-backend sumo: {e}; install SUMO with scripts/setup-sumo")
        })?;
    }
    if cfg.eval_backend() == "micro" {
        let sumo = if worker::sumo::find_sumo().is_ok() {
            "`--eval-backend sumo` judges it in SUMO instead"
        } else {
            "SUMO is not installed (scripts/setup-sumo), so nothing else can judge it"
        };
        eprintln!(
            "note: the policy this run keeps as its best is judged by the built-in engine alone; {sumo}"
        );
    }
    if let Some(c) = &args.run.config {
        cmd.arg("--config").arg(c);
    }
    for (flag, value) in [
        ("--decision-interval", cfg.phases.decision_interval),
        ("--min-green", cfg.phases.min_green),
        ("--max-green", cfg.phases.max_green),
        ("--max-red", cfg.phases.max_red),
    ] {
        if let Some(v) = value {
            cmd.arg(flag).arg(v.to_string());
        }
    }
    let mut learner = Owned {
        name: "learner".into(),
        child: cmd
            .stdout(Stdio::piped())
            .stderr(log_file(&logs, "learner")?)
            .spawn()
            .context("starting the learner process")?,
    };
    let stdout = learner.child.stdout.take().expect("piped");
    let mut line = String::new();
    let mut reader = BufReader::new(stdout);
    let addr = loop {
        line.clear();
        if reader.read_line(&mut line)? == 0 {
            let status = learner.child.wait()?;
            bail!(
                "the learner exited ({status}) before listening; its log: {}\n{}",
                logs.join("learner.log").display(),
                tail(&logs.join("learner.log"))
            );
        }
        if let Some(a) = line.trim().strip_prefix("greenwave learner listening on ") {
            break a.to_string();
        }
    };
    // Keep draining the learner's stdout so it never blocks on a full pipe.
    std::thread::spawn(move || for _ in reader.lines() {});
    let url = format!("http://{addr}");

    let mut workers: Vec<Owned> = (0..args.workers + usize::from(eval_worker))
        .map(|i| -> Result<Owned> {
            let evaluates = i == args.workers;
            let (name, log) = if evaluates {
                ("local-eval".to_string(), "worker-eval".to_string())
            } else {
                (format!("local-{}", i + 1), format!("worker-{}", i + 1))
            };
            let mut c = Command::new(&exe);
            c.env("GREENWAVE_TOKEN", &token)
                .args(["worker", "--learner", &url, "--name", &name]);
            if evaluates {
                c.args(["--backend", cfg.eval_backend()]);
            }
            Ok(Owned {
                name: log.clone(),
                child: c
                    .stdout(Stdio::null())
                    .stderr(log_file(&logs, &log)?)
                    .spawn()
                    .with_context(|| format!("starting {log}"))?,
            })
        })
        .collect::<Result<_>>()?;

    let rt = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(1)
        .enable_all()
        .build()?;
    let (final_status, stopped) = rt.block_on(follow(
        &url,
        &token,
        cfg.episodes,
        args.json,
        &mut learner,
        &mut workers,
    ))?;

    if stopped {
        // Stopped by a signal: the workers go first, then the learner
        // writes its last checkpoint (the run resumes from it).
        for w in &mut workers {
            w.terminate();
        }
    } else {
        // Workers leave by themselves once the learner says stop.
        for w in &mut workers {
            if w.wait_timeout(Duration::from_secs(30)).is_none() {
                eprintln!("{} did not stop; terminating it", w.name);
            }
        }
    }
    drop(workers);
    learner.terminate();
    if learner.wait_timeout(Duration::from_secs(60)).is_none() {
        eprintln!("the learner did not stop in 60 s; killing it");
    }
    drop(learner);

    if args.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&status_json(&final_status))?
        );
    } else {
        print_summary(&final_status, &state_dir)?;
    }
    Ok(())
}

async fn follow(
    url: &str,
    token: &str,
    episodes: u64,
    quiet: bool,
    learner: &mut Owned,
    workers: &mut [Owned],
) -> Result<(proto::Status, bool)> {
    use tokio::signal::unix::{signal, SignalKind};
    // SIGTERM or SIGINT to `train` itself stops the run: its processes are
    // stopped in order, not left behind.
    let mut term = signal(SignalKind::terminate()).context("listening for SIGTERM")?;
    let mut int = signal(SignalKind::interrupt()).context("listening for SIGINT")?;
    let mut last: Option<proto::Status> = None;
    let mut client = connect(url, Some(token), None).await?;
    let bar = if quiet || episodes == 0 {
        indicatif::ProgressBar::hidden()
    } else {
        let b = indicatif::ProgressBar::new(episodes);
        b.set_style(
            indicatif::ProgressStyle::with_template(
                "{elapsed_precise} [{bar:30}] {pos}/{len} episodes  {msg}",
            )
            .expect("valid template")
            .progress_chars("=> "),
        );
        b
    };
    loop {
        if let Ok(Some(s)) = learner.child.try_wait() {
            bail!("the learner exited unexpectedly ({s}); see its log under the state directory's logs/");
        }
        // Workers leave as soon as the learner says stop, which can be before
        // this loop has seen `finished`: look at them before asking for the
        // status, so a status taken after they left decides.
        let workers_gone = workers
            .iter_mut()
            .all(|w| matches!(w.child.try_wait(), Ok(Some(_))));
        match client.get_status(StatusRequest::default()).await {
            Ok(r) => {
                let s = r.into_inner();
                bar.set_position(s.episodes_completed);
                bar.set_message(format!(
                    "reward {:+.4}  delay {:+.1}%  gamma {:.2}  updates {}  v{}",
                    s.recent_avg_reward,
                    s.recent_delay_change_pct,
                    s.gamma,
                    s.learner_steps,
                    s.policy_version
                ));
                if s.finished {
                    bar.finish();
                    return Ok((s, false));
                }
                last = Some(s);
            }
            Err(e) => tracing::warn!("status: {}", e.message()),
        }
        if workers_gone {
            bail!("every worker exited before training finished; see the logs under the state directory's logs/");
        }
        let name = tokio::select! {
            _ = tokio::time::sleep(Duration::from_millis(250)) => continue,
            _ = term.recv() => "SIGTERM",
            _ = int.recv() => "SIGINT",
        };
        bar.abandon();
        eprintln!(
            "greenwave train: {name}: stopping the workers and the learner (it writes a last checkpoint; \
             `greenwave train` with the same state directory resumes)"
        );
        return match last {
            Some(s) => Ok((s, true)),
            None => bail!("stopped by {name} before the learner reported its status"),
        };
    }
}

fn tail(p: &Path) -> String {
    let text = std::fs::read_to_string(p).unwrap_or_default();
    let lines: Vec<&str> = text.lines().collect();
    lines[lines.len().saturating_sub(15)..].join("\n")
}

fn print_summary(s: &proto::Status, state_dir: &Path) -> Result<()> {
    println!(
        "trained {} on {}: {} episodes, {} learner updates, policy v{}",
        s.algo, s.scenario, s.episodes_completed, s.learner_steps, s.policy_version
    );
    println!(
        "last evaluations (no noise, fixed seeds): average reward {:+.4}, mean delay change {:+.1} % vs the fixed timings",
        s.recent_avg_reward, s.recent_delay_change_pct
    );
    if s.best_policy_version > 0 {
        println!(
            "best stretch of evaluations: mean delay change {:+.1} % by episode {}; its policy v{} is kept (--controller policy-best:{})",
            s.best_delay_change_pct,
            s.best_at_episode,
            s.best_policy_version,
            state_dir.display()
        );
    } else if s.best_at_episode > 0 {
        println!(
            "best stretch of evaluations: mean delay change {:+.1} % by episode {}: no stretch beat the own timings, \
             so none of the run's policies is kept and policy-best:{} runs the own timings",
            s.best_delay_change_pct,
            s.best_at_episode,
            state_dir.display()
        );
    }
    println!(
        "evaluations on {}: the kept best is judged by {}",
        if s.eval_backend.is_empty() {
            "micro"
        } else {
            &s.eval_backend
        },
        if s.eval_backend == "sumo" {
            "Eclipse SUMO"
        } else {
            "the built-in engine alone"
        }
    );
    println!(
        "transitions {} received, {} rejected; gamma now {:.3}",
        s.transitions_received, s.transitions_rejected, s.gamma
    );
    println!(
        "state directory: {} (run `greenwave train` again with it to continue)",
        state_dir.display()
    );
    Ok(())
}

fn fresh_token() -> String {
    use rand::RngCore;
    let mut bytes = [0u8; 24];
    rand::rngs::OsRng.fill_bytes(&mut bytes);
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}
