//! Training benchmarks: learning on network-a (a run on the defaults and a
//! long run on examples/long-run.toml, read against references measured
//! here: the best constant split, the best linear feedback a search finds,
//! a clairvoyant look-ahead), episodes per second with 1 and 2 workers, and
//! transitions ingested per second over gRPC from several concurrent
//! streams. Prints figures; asserts nothing about time.
//!
//!   cargo build --release && cargo run --release --example bench_training [-- EPISODES | ingest]
//!
//! EPISODES sets the length of the run on the defaults (300); `ingest` runs
//! only the ingest figures.
//!
//! Uses the `greenwave` binary next to this program (target/release).
//! `GW_INGEST_CONFIG=FILE` passes a learner TOML to the ingest runs (e.g.
//! `max_updates_per_transition = 0.0` to measure ingest without training).

use std::path::Path;
use std::process::Command;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

use proto::learner_client::LearnerClient;
use proto::{JoinRequest, Transition, TransitionBatch};
use tokio_stream::StreamExt;

#[path = "support/mod.rs"]
mod support;

use support::{greenwave, start_learner};

fn train(
    scenario: &str,
    workers: usize,
    episodes: u64,
    config: Option<&Path>,
    dir: &Path,
) -> (f64, serde_json::Value) {
    let start = Instant::now();
    let mut cmd = Command::new(greenwave());
    cmd.arg("train");
    if let Some(c) = config {
        cmd.arg("--config").arg(c);
    }
    let out = cmd
        .args(["--scenario", scenario, "--algo", "ddpg"])
        .args(["--workers", &workers.to_string()])
        .args(["--episodes", &episodes.to_string(), "--json", "--state-dir"])
        .arg(dir)
        .output()
        .expect("run greenwave train");
    assert!(
        out.status.success(),
        "train failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    (
        start.elapsed().as_secs_f64(),
        serde_json::from_slice(&out.stdout).expect("status JSON"),
    )
}

/// A learning run: where its state directory is, the evaluation seeds it
/// used and the mean delay change of its last 10 evaluation episodes.
struct Run {
    label: String,
    dir: std::path::PathBuf,
    eval_seeds: Vec<u64>,
    last_change: f64,
}

/// DDPG on network-a with 2 workers, on the defaults or `config`; prints
/// when the evaluations first improved and where they ended.
fn learning(label: &str, episodes: u64, config: Option<&Path>, dir: &Path) -> Run {
    let (wall, status) = train("network-a", 2, episodes, config, dir);
    let history = learner::server::store::read_history(dir).expect("history");
    let evals: Vec<_> = history.iter().filter(|r| !r.explore).collect();
    println!(
        "learning ({label}): DDPG on network-a, {episodes} episodes, 2 workers: {wall:.1} s wall"
    );
    let first_good = evals
        .iter()
        .find(|r| r.avg_reward > 0.0 && r.delay_change_pct < 0.0);
    match first_good {
        Some(r) => println!(
            "  first evaluation with positive reward and lower delay: episode {} after {:.1} s (reward {:+.5}, delay {:+.1} %)",
            r.episode_id, r.completed_at_s, r.avg_reward, r.delay_change_pct
        ),
        None => println!("  no evaluation reached a positive reward with a lower delay"),
    }
    // A fresh actor drives the scenario's own timings (≈0 %), so the time to
    // a real gain is what shows learning.
    for target in [10.0, 15.0] {
        match evals.iter().find(|r| r.avg_reward > 0.0 && r.delay_change_pct <= -target) {
            Some(r) => println!(
                "  first evaluation at ≥ {target} % lower delay: episode {} after {:.1} s (delay {:+.1} %)",
                r.episode_id, r.completed_at_s, r.delay_change_pct
            ),
            None => println!("  no evaluation reached {target} % lower delay"),
        }
    }
    // Single evaluations reach a figure early by luck (three seeds, one
    // episode each); the mean of 10 in a row says the policy holds it.
    for target in [15.0, 20.0] {
        match evals
            .windows(10)
            .find(|w| w.iter().map(|r| r.delay_change_pct).sum::<f64>() / 10.0 <= -target)
        {
            Some(w) => println!(
                "  first 10 evaluations in a row averaging ≥ {target} % lower delay: up to episode {} after {:.1} s",
                w[9].episode_id, w[9].completed_at_s
            ),
            None => println!("  no 10 evaluations in a row averaged {target} % lower delay"),
        }
    }
    let last: Vec<_> = evals.iter().rev().take(10).collect();
    let n = last.len().max(1) as f64;
    let mean_d = last.iter().map(|r| r.delay_change_pct).sum::<f64>() / n;
    let sd_d = (last
        .iter()
        .map(|r| (r.delay_change_pct - mean_d).powi(2))
        .sum::<f64>()
        / n)
        .sqrt();
    let mean_r = last.iter().map(|r| r.avg_reward).sum::<f64>() / n;
    let agent = last.iter().map(|r| r.agent.mean_delay_s).sum::<f64>() / n;
    let base = last.iter().map(|r| r.baseline.mean_delay_s).sum::<f64>() / n;
    println!(
        "  last {} evaluations: reward {mean_r:+.5}, mean delay {agent:.1} s vs baseline {base:.1} s, change {mean_d:+.1} % (sd {sd_d:.1})",
        last.len()
    );
    println!(
        "  learner updates {}, policy versions {}",
        status["learner_steps"], status["policy_version"]
    );
    Run {
        label: label.to_string(),
        dir: dir.to_path_buf(),
        eval_seeds: eval_seeds(&evals),
        last_change: mean_d,
    }
}

/// What DDPG's figure is to be read against, each measured here on the
/// run's evaluation seeds and on fresh ones: the best constant split, the
/// best linear feedback on the state that a search finds, the run's final
/// policy, and a clairvoyant look-ahead.
fn references(scenario: &str, runs: &[Run]) {
    let (sc, layout) = builtin(scenario);
    let eval = &runs[0].eval_seeds;
    assert!(
        runs.iter().all(|r| &r.eval_seeds == eval),
        "the runs evaluated on different seeds"
    );
    let fresh: Vec<u64> = (0..FRESH_SEEDS).map(|k| 5_000 + k).collect();
    println!("references on the evaluation seeds {eval:?} and on {FRESH_SEEDS} fresh seeds:");
    let (split, best) = best_constant_split(&sc, &layout, eval);
    let constant_fresh = delay_change(
        &sc,
        &layout,
        &mut Feedback::constant(&layout, split),
        &fresh,
    );
    println!(
        "  the best constant split on the evaluation seeds ({:.0} % of the controlled cycle to phase 1, every step): {best:+.1} % ({constant_fresh:+.1} % on the fresh seeds)",
        split * 100.0,
    );
    let search = Instant::now();
    let (bias, weights) = linear_feedback(&sc, &layout, split);
    let mut feedback = Feedback {
        layout: &layout,
        bias,
        weights: &weights,
    };
    println!(
        "  the best linear feedback on the speed scores found by a cross-entropy search ({} episodes on other seeds, {:.0} s): {:+.1} % on the evaluation seeds, {:+.1} % on the fresh seeds",
        CEM_ITERS * CEM_POP * CEM_SEEDS,
        search.elapsed().as_secs_f64(),
        delay_change(&sc, &layout, &mut feedback, eval),
        delay_change(&sc, &layout, &mut feedback, &fresh),
    );
    for run in runs {
        let mut last = final_policy(&run.dir, &sc, &layout);
        println!(
            "  DDPG's final policy ({}; the target actor the workers held at the end, without noise): {:+.1} % on the evaluation seeds, {:+.1} % on the fresh seeds (its last 10 evaluations: {:+.1} %, {:.0} % of the constant split's reduction)",
            run.label,
            delay_change(&sc, &layout, &mut last, eval),
            delay_change(&sc, &layout, &mut last, &fresh),
            run.last_change,
            100.0 * run.last_change / best
        );
        if let Some((mut kept, info)) = best_policy(&run.dir, &layout) {
            println!(
                "  DDPG's best policy ({}; the one the learner kept when 10 evaluations in a row averaged {:+.1} %, by episode {}): {:+.1} % on the evaluation seeds, {:+.1} % on the fresh seeds",
                run.label,
                info.delay_change_pct,
                info.at_episode,
                delay_change(&sc, &layout, &mut kept, eval),
                delay_change(&sc, &layout, &mut kept, &fresh),
            );
        }
    }
    let candidates = lookahead_shares(split);
    let bound = lookahead_bound(&sc, &layout, eval, split, &candidates);
    println!(
        "  upper bound: a clairvoyant controller (every episode step it forks the simulation, tries phase-1 shares from {:.0} to {:.0} % for that step followed by the constant split, and keeps the best): {bound:+.1} % on the evaluation seeds; it sees the future randomness, so a controller that only reads the detectors can expect less",
        candidates[0] * 100.0,
        candidates[candidates.len() - 1] * 100.0
    );
}

/// Fresh seeds the references and the final policy are also measured on:
/// three evaluation seeds leave a point or so of luck in every figure.
const FRESH_SEEDS: u64 = 20;

/// The cross-entropy search: iterations, candidates per iteration, seeds
/// per candidate (new seeds every iteration, shared by its candidates).
const CEM_ITERS: usize = 20;
const CEM_POP: usize = 20;
const CEM_SEEDS: usize = 8;
/// Candidates whose mean and spread the next iteration samples from.
const CEM_ELITE: usize = 5;

/// A search for the best linear feedback on the state (see `Feedback`) by
/// the cross-entropy method, started at the constant split `split`. Its
/// seeds (from 100 on) are neither the evaluation seeds nor the fresh ones.
/// Returns (bias, weights).
fn linear_feedback(
    sc: &common::model::Scenario,
    layout: &common::splits::adjustment::PhaseLayout,
    split: f64,
) -> (f64, Vec<f64>) {
    use rand::{Rng, SeedableRng};

    let n = 1 + sc.detectors.len();
    let mut mean = vec![0.0; n];
    mean[0] = split;
    let mut spread = vec![0.15; n];
    spread[0] = 0.03;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    for it in 0..CEM_ITERS {
        let first = 100 + (it * CEM_SEEDS) as u64;
        let seeds: Vec<u64> = (first..first + CEM_SEEDS as u64).collect();
        let candidates: Vec<Vec<f64>> = (0..CEM_POP)
            .map(|_| {
                mean.iter()
                    .zip(&spread)
                    .map(|(m, s)| {
                        // Box–Muller: one standard normal draw.
                        let (u, v): (f64, f64) = (rng.gen::<f64>().max(1e-12), rng.gen());
                        m + s * (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
                    })
                    .collect()
            })
            .collect();
        let seeds = &seeds;
        let mut scored: Vec<(f64, &Vec<f64>)> = std::thread::scope(|s| {
            let handles: Vec<_> = candidates
                .chunks(CEM_POP.div_ceil(threads))
                .map(|chunk| {
                    s.spawn(move || {
                        chunk
                            .iter()
                            .map(|c| {
                                let mut f = Feedback {
                                    layout,
                                    bias: c[0],
                                    weights: &c[1..],
                                };
                                (delay_change(sc, layout, &mut f, seeds), c)
                            })
                            .collect::<Vec<_>>()
                    })
                })
                .collect();
            handles
                .into_iter()
                .flat_map(|h| h.join().expect("search thread"))
                .collect()
        });
        scored.sort_by(|a, b| a.0.total_cmp(&b.0));
        let elite = &scored[..CEM_ELITE];
        for j in 0..n {
            let m = elite.iter().map(|e| e.1[j]).sum::<f64>() / CEM_ELITE as f64;
            let var = elite.iter().map(|e| (e.1[j] - m).powi(2)).sum::<f64>() / CEM_ELITE as f64;
            mean[j] = m;
            spread[j] = var.sqrt().max(0.005);
        }
    }
    (mean[0], mean[1..].to_vec())
}

/// A controller of a two-phase scenario: every episode step phase 1 gets
/// the share `bias + Σ_i weights_i · (score_i − 0.5)` of the controlled
/// cycle, within the shares the actor's factor range [0.2, 3.0] can give.
/// No weights: a constant split.
struct Feedback<'a> {
    layout: &'a common::splits::adjustment::PhaseLayout,
    bias: f64,
    weights: &'a [f64],
}

impl<'a> Feedback<'a> {
    fn constant(layout: &'a common::splits::adjustment::PhaseLayout, split: f64) -> Feedback<'a> {
        Feedback {
            layout,
            bias: split,
            weights: &[],
        }
    }
}

impl worker::splits::episode::Controller for Feedback<'_> {
    fn begin_episode(&mut self, _seed: u64, _explore: bool) {}
    fn act(
        &mut self,
        input: &worker::splits::episode::StepInput<'_>,
    ) -> worker::splits::episode::Action {
        use common::splits::actor::{FACTOR_MAX, FACTOR_MIN};
        let lowest = f64::from(FACTOR_MIN / (FACTOR_MIN + FACTOR_MAX));
        let share = self
            .weights
            .iter()
            .zip(input.state)
            .map(|(w, s)| w * (f64::from(*s) - 0.5))
            .sum::<f64>();
        let share = (self.bias + share).clamp(lowest, 1.0 - lowest);
        let factors = [share, 1.0 - share];
        worker::splits::episode::Action {
            values: factors.iter().map(|f| *f as f32).collect(),
            durations: Some(self.layout.adjust(&factors)),
            policy_version: 0,
        }
    }
}

/// The run's final policy (the target actor at its last checkpoint) in the
/// worker's own controller, without noise as in an evaluation episode. The
/// networks are rebuilt from the settings the learner recorded.
fn final_policy(
    dir: &Path,
    sc: &common::model::Scenario,
    layout: &common::splits::adjustment::PhaseLayout,
) -> worker::splits::policy::PolicyController {
    let store = learner::server::store::Store::open(dir).expect("the run's state directory");
    let settings: learner::server::config::LearnerConfig = store
        .learner_config()
        .expect("the run's settings")
        .unwrap_or_default();
    let mut algo = learner::algo::make(
        settings.algo,
        sc,
        layout,
        &settings.ddpg,
        &settings.qlearning,
        &settings.dqn,
    )
    .expect("the algorithm");
    let ck = store
        .load_checkpoint()
        .expect("checkpoint")
        .expect("a checkpoint");
    algo.load_state(&ck.algo_state).expect("the run's networks");
    let bytes = algo.policy_bytes().expect("policy bytes");
    let policy = worker::splits::policy::decode(
        settings.algo.name(),
        ck.counters.policy_version,
        &bytes,
        layout,
    )
    .expect("the final policy");
    worker::splits::policy::PolicyController::fixed_policy(layout.clone(), policy)
}

/// The policy the learner kept for the run's best 10 evaluations in a row,
/// in the worker's own controller without noise.
fn best_policy(
    dir: &Path,
    layout: &common::splits::adjustment::PhaseLayout,
) -> Option<(
    worker::splits::policy::PolicyController,
    learner::server::store::BestInfo,
)> {
    let store = learner::server::store::Store::open(dir).expect("the run's state directory");
    let best = store.load_best_policy().expect("the best policy record")?;
    let algo = store.identity().expect("identity").expect("a run").algo;
    let policy =
        worker::splits::policy::decode(algo.name(), best.info.policy_version, &best.bytes, layout)
            .expect("the best policy");
    Some((
        worker::splits::policy::PolicyController::fixed_policy(layout.clone(), policy),
        best.info,
    ))
}

/// Delay change in % of the agent simulation driven by `controller` against
/// the baseline over `seeds` (ratio of the summed mean delays).
fn delay_change(
    sc: &common::model::Scenario,
    layout: &common::splits::adjustment::PhaseLayout,
    controller: &mut dyn worker::splits::episode::Controller,
    seeds: &[u64],
) -> f64 {
    let (mut agent, mut base) = (0.0, 0.0);
    for &seed in seeds {
        let mut a = worker::micro::MicroSim::new(sc, seed).expect("engine");
        let mut b = worker::micro::MicroSim::new(sc, seed).expect("engine");
        let o = worker::splits::episode::run_paired(
            sc,
            layout,
            &mut a,
            &mut b,
            controller,
            seed,
            false,
            &mut |_| {},
        )
        .expect("episode");
        agent += o.agent.mean_delay_s;
        base += o.baseline.mean_delay_s;
    }
    100.0 * (agent / base - 1.0)
}

/// The phase-1 shares the look-ahead tries: `split` ± 15 points in steps of 5.
fn lookahead_shares(split: f64) -> Vec<f64> {
    (-3..=3).map(|k| split + 0.05 * f64::from(k)).collect()
}

/// A clairvoyant reference for adapting within the hour: one-step
/// look-ahead over the constant split `split`, with perfect knowledge of the
/// future (each candidate is tried on a fork of the same run, random state
/// included). Returns the delay change in % over `seeds` (ratio of sums, as
/// for the constant split).
fn lookahead_bound(
    sc: &common::model::Scenario,
    layout: &common::splits::adjustment::PhaseLayout,
    seeds: &[u64],
    split: f64,
    candidates: &[f64],
) -> f64 {
    use worker::backend::Simulation;
    use worker::micro::MicroSim;

    let set = |sim: &mut MicroSim, share: f64| {
        for (tl, d) in layout.tls.iter().zip(layout.adjust(&[share, 1.0 - share])) {
            sim.set_phase_durations(tl.tl_index, &d).expect("durations");
        }
    };
    let (end, step) = (sc.config.end, sc.config.episode_step);
    let (mut agent, mut base) = (0.0, 0.0);
    for &seed in seeds {
        let mut b = MicroSim::new(sc, seed).expect("engine");
        b.advance_to(end).expect("baseline run");
        base += b.summary().expect("summary").mean_delay_s;
        let mut sim = MicroSim::new(sc, seed).expect("engine");
        let mut t = sc.config.begin;
        while t < end - 1e-9 {
            let next = (t + step).min(end);
            let mut best = (f64::INFINITY, split);
            for &share in candidates {
                let mut fork = sim.clone();
                set(&mut fork, share);
                fork.advance_to(next).expect("fork step");
                set(&mut fork, split);
                fork.advance_to(end).expect("fork run");
                let d = fork.summary().expect("summary").mean_delay_s;
                if d < best.0 {
                    best = (d, share);
                }
            }
            set(&mut sim, best.1);
            sim.advance_to(next).expect("step");
            t = next;
        }
        agent += sim.summary().expect("summary").mean_delay_s;
    }
    100.0 * (agent / base - 1.0)
}

/// A built-in scenario and its phase layout.
fn builtin(
    scenario: &str,
) -> (
    common::model::Scenario,
    common::splits::adjustment::PhaseLayout,
) {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("scenarios")
        .join(scenario);
    let sc = common::scenario::load(&dir).expect("built-in scenario");
    let layout = common::splits::adjustment::PhaseLayout::from_scenario(&sc);
    (sc, layout)
}

/// The evaluation seeds that occur in a run's history.
fn eval_seeds(evals: &[&learner::server::store::EpisodeRecord]) -> Vec<u64> {
    let mut seeds: Vec<u64> = evals.iter().map(|r| r.seed).collect();
    seeds.sort_unstable();
    seeds.dedup();
    seeds
}

/// Ceiling of non-adaptive control under the cycle-keeping phase
/// adjustment: the same factors every episode step, searched over a grid of
/// splits on a two-phase scenario. Returns (split, delay change in %).
fn best_constant_split(
    sc: &common::model::Scenario,
    layout: &common::splits::adjustment::PhaseLayout,
    seeds: &[u64],
) -> (f64, f64) {
    assert_eq!(
        layout.n_actions(),
        2,
        "{}: a two-phase scenario",
        sc.dir.display()
    );
    (0..=40)
        .map(|i| {
            let split = 0.3 + 0.01 * f64::from(i);
            let change = delay_change(sc, layout, &mut Feedback::constant(layout, split), seeds);
            (split, change)
        })
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .expect("splits")
}

fn episode_rate(episodes: u64) {
    for workers in [1, 2] {
        let tmp = tempfile::tempdir().unwrap();
        let (wall, _) = train(
            "network-a",
            workers,
            episodes,
            None,
            &tmp.path().join("rate"),
        );
        println!(
            "episodes/s on network-a with {workers} worker(s): {:.1} ({episodes} episodes in {wall:.1} s, learner start-up included)",
            episodes as f64 / wall
        );
    }
}

fn ingest(streams: usize, seconds: f64) {
    let tmp = tempfile::tempdir().unwrap();
    let config: Vec<String> = std::env::var("GW_INGEST_CONFIG")
        .map(|c| vec!["--config".to_string(), c])
        .unwrap_or_default();
    let (mut learner, url) = start_learner(&tmp.path().join("ingest"), "127.0.0.1:0", &config);
    let acked = Arc::new(AtomicU64::new(0));
    let rt = tokio::runtime::Runtime::new().unwrap();
    let batch_size = 256;
    let start = Instant::now();
    rt.block_on(async {
        let mut tasks = Vec::new();
        for k in 0..streams {
            let url = url.clone();
            let acked = acked.clone();
            tasks.push(tokio::spawn(async move {
                let mut c = LearnerClient::connect(url).await.unwrap();
                let id = c
                    .join(JoinRequest {
                        name: format!("load-{k}"),
                        previous_id: 0,
                        ..Default::default()
                    })
                    .await
                    .unwrap()
                    .into_inner()
                    .worker_id;
                let t = Transition {
                    state: vec![0.5; 8],
                    action: vec![1.0; 2],
                    reward: vec![0.01; 8],
                    next_state: vec![0.5; 8],
                    done: false,
                    step: 0,
                    baseline_state: vec![0.5; 8],
                    baseline_next_state: vec![0.5; 8],
                };
                let deadline = Instant::now() + Duration::from_secs_f64(seconds);
                let batches = async_stream_batches(id, t, batch_size, deadline);
                let mut acks = c.push_transitions(batches).await.unwrap().into_inner();
                while let Some(a) = acks.next().await {
                    acked.fetch_add(u64::from(a.unwrap().stored), Ordering::Relaxed);
                }
            }));
        }
        for t in tasks {
            t.await.unwrap();
        }
    });
    let wall = start.elapsed().as_secs_f64();
    let n = acked.load(Ordering::Relaxed);
    println!(
        "ingest: {streams} concurrent streams, batches of {batch_size}: {n} transitions acknowledged (stored and flushed) in {wall:.1} s = {:.0}/s",
        n as f64 / wall
    );
    let _ = learner.kill();
    let _ = learner.wait();
}

/// Batches until the deadline; HTTP/2 flow control bounds what is in flight.
fn async_stream_batches(
    worker_id: u64,
    t: Transition,
    n: usize,
    deadline: Instant,
) -> impl tokio_stream::Stream<Item = TransitionBatch> {
    let mut seq = 0u64;
    tokio_stream::iter(std::iter::from_fn(move || {
        if Instant::now() >= deadline {
            return None;
        }
        seq += 1;
        Some(TransitionBatch {
            worker_id,
            episode_id: 0,
            policy_version: 0,
            batch_seq: seq,
            transitions: vec![t.clone(); n],
        })
    }))
}

/// Learner settings for long runs, shipped beside this program, and the
/// episodes of the long run.
const LONG_RUN_CONFIG: &str = "examples/long-run.toml";
const LONG_RUN_EPISODES: u64 = 2000;

fn main() {
    let arg = std::env::args().nth(1).unwrap_or_default();
    if arg != "ingest" {
        let tmp = tempfile::tempdir().unwrap();
        let long = Path::new(env!("CARGO_MANIFEST_DIR")).join(LONG_RUN_CONFIG);
        let runs = [
            learning(
                "defaults",
                arg.parse().unwrap_or(300),
                None,
                &tmp.path().join("defaults"),
            ),
            learning(
                LONG_RUN_CONFIG,
                LONG_RUN_EPISODES,
                Some(&long),
                &tmp.path().join("long"),
            ),
        ];
        references("network-a", &runs);
        episode_rate(100);
    }
    for streams in [1, 4, 8] {
        ingest(streams, 5.0);
    }
}
