//! Per-episode result rows and the per-algorithm summary.
//!
//! The summary follows the paper's reporting: for each algorithm, the best
//! trial's average reward, where a trial's average reward is the mean
//! `avg_reward` of its evaluation episodes (no noise, fixed seeds) in the last
//! part of training; and the delay change over those same episodes as mean ±
//! standard deviation over the trials.

use serde::Serialize;

use super::{ReportOptions, Run};

/// How the summary's measures are defined, stated once for every output.
pub const MEASURES: &str = "\
Trial average reward: the mean of the episode average reward (mean over detectors and episode steps) \
of the trial's evaluation episodes (no exploration noise, fixed seeds) in the last part of training \
(the window: episodes with id >= window start). Best trial: the highest trial average reward over the \
repeats. Delay change: (agent - baseline) / baseline mean delay in percent, averaged over the same \
evaluation episodes of each trial, then mean and sample standard deviation over the repeats (0 with one \
repeat). Reward std: the standard deviation of the episode average reward over all episodes \
(exploring and evaluation) in the window, averaged over the repeats: the instability of training late on. \
When a trial has no evaluation episode in its window, its last evaluation episode is used, and without \
any evaluation episode its window's exploring episodes (basis column).";

/// One episode of one trial, flattened for CSV and JSON.
#[derive(Debug, Clone, Serialize)]
pub struct ResultRow {
    pub algo: String,
    pub repeat: usize,
    /// The trial's `--seed` when known.
    pub seed: Option<u64>,
    pub episode: u64,
    pub explore: bool,
    pub avg_reward: f64,
    pub gamma: f64,
    pub actor_grad_norm: f64,
    pub agent_travel_time_s: f64,
    pub agent_delay_s: f64,
    pub agent_arrived: u64,
    pub agent_unfinished: u64,
    pub baseline_travel_time_s: f64,
    pub baseline_delay_s: f64,
    pub baseline_arrived: u64,
    pub baseline_unfinished: u64,
    pub delay_change_pct: f64,
}

/// One algorithm's line in the summary.
#[derive(Debug, Clone, Serialize)]
pub struct AlgoSummary {
    pub algo: String,
    pub repeats: usize,
    /// Episodes per trial (the largest history among the repeats).
    pub episodes: u64,
    /// First episode id of the window the measures average over (of the longest trial).
    pub window_start: u64,
    /// `evaluation`, `last evaluation` or `exploring`: which episodes the
    /// trial measures came from (the weakest basis over the repeats).
    pub basis: String,
    /// Episodes behind the trial measures, summed over repeats.
    pub measured_episodes: usize,
    /// Trial average reward of each repeat, in repeat order.
    pub trial_avg_rewards: Vec<f64>,
    pub best_trial_avg_reward: f64,
    /// Which repeat gave the best trial.
    pub best_repeat: usize,
    pub mean_trial_avg_reward: f64,
    pub delay_change_mean_pct: f64,
    pub delay_change_std_pct: f64,
    pub reward_std_last: f64,
    pub agent_delay_s: f64,
    pub baseline_delay_s: f64,
    pub agent_travel_time_s: f64,
    pub baseline_travel_time_s: f64,
}

pub fn result_rows(runs: &[Run]) -> Vec<ResultRow> {
    runs.iter()
        .flat_map(|run| {
            run.episodes.iter().map(move |e| ResultRow {
                algo: run.algo.clone(),
                repeat: run.repeat,
                seed: run.seed,
                episode: e.episode_id,
                explore: e.explore,
                avg_reward: e.avg_reward,
                gamma: e.gamma,
                actor_grad_norm: e.actor_grad_norm,
                agent_travel_time_s: e.agent.mean_travel_time_s,
                agent_delay_s: e.agent.mean_delay_s,
                agent_arrived: e.agent.vehicles_arrived,
                agent_unfinished: e.agent.vehicles_unfinished,
                baseline_travel_time_s: e.baseline.mean_travel_time_s,
                baseline_delay_s: e.baseline.mean_delay_s,
                baseline_arrived: e.baseline.vehicles_arrived,
                baseline_unfinished: e.baseline.vehicles_unfinished,
                delay_change_pct: e.delay_change_pct,
            })
        })
        .collect()
}

/// Mean of the finite values; NaN when there is none.
pub fn mean(xs: &[f64]) -> f64 {
    let f: Vec<f64> = xs.iter().copied().filter(|x| x.is_finite()).collect();
    if f.is_empty() {
        f64::NAN
    } else {
        f.iter().sum::<f64>() / f.len() as f64
    }
}

/// Sample standard deviation of the finite values; 0 for a single value.
pub fn std_dev(xs: &[f64]) -> f64 {
    let f: Vec<f64> = xs.iter().copied().filter(|x| x.is_finite()).collect();
    match f.len() {
        0 => f64::NAN,
        1 => 0.0,
        n => {
            let m = f.iter().sum::<f64>() / n as f64;
            (f.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / (n - 1) as f64).sqrt()
        }
    }
}

/// Which episodes of one trial its measures come from.
struct TrialWindow<'a> {
    start: u64,
    basis: Basis,
    measured: Vec<&'a learner::server::store::EpisodeRecord>,
    window_all: Vec<&'a learner::server::store::EpisodeRecord>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Basis {
    Evaluation,
    LastEvaluation,
    Exploring,
}

impl Basis {
    fn name(self) -> &'static str {
        match self {
            Basis::Evaluation => "evaluation",
            Basis::LastEvaluation => "last evaluation",
            Basis::Exploring => "exploring",
        }
    }
}

fn trial_window(run: &Run, last_fraction: f64) -> TrialWindow<'_> {
    let n = run
        .episodes
        .iter()
        .map(|e| e.episode_id + 1)
        .max()
        .unwrap_or(0);
    let width = ((n as f64) * last_fraction).ceil().max(1.0) as u64;
    let start = n.saturating_sub(width);
    let window_all: Vec<_> = run
        .episodes
        .iter()
        .filter(|e| e.episode_id >= start)
        .collect();
    let evals: Vec<_> = window_all.iter().copied().filter(|e| !e.explore).collect();
    let (basis, measured) = if !evals.is_empty() {
        (Basis::Evaluation, evals)
    } else if let Some(last) = run.episodes.iter().rev().find(|e| !e.explore) {
        (Basis::LastEvaluation, vec![last])
    } else {
        (Basis::Exploring, window_all.clone())
    };
    TrialWindow {
        start,
        basis,
        measured,
        window_all,
    }
}

/// One summary line per algorithm, in the order algorithms first appear in `runs`.
pub fn summarize(runs: &[Run], last_fraction: f64) -> Vec<AlgoSummary> {
    let mut algos: Vec<&str> = Vec::new();
    for r in runs {
        if !algos.contains(&r.algo.as_str()) {
            algos.push(&r.algo);
        }
    }
    algos
        .into_iter()
        .map(|algo| {
            let trials: Vec<&Run> = runs.iter().filter(|r| r.algo == algo).collect();
            let windows: Vec<TrialWindow> = trials
                .iter()
                .map(|r| trial_window(r, last_fraction))
                .collect();
            let of =
                |w: &TrialWindow, f: &dyn Fn(&learner::server::store::EpisodeRecord) -> f64| {
                    mean(&w.measured.iter().map(|e| f(e)).collect::<Vec<_>>())
                };
            let rewards: Vec<f64> = windows.iter().map(|w| of(w, &|e| e.avg_reward)).collect();
            let (best_repeat, best) = rewards
                .iter()
                .enumerate()
                .filter(|(_, r)| r.is_finite())
                .fold((0, f64::NAN), |(bi, b), (i, &r)| {
                    if b.is_nan() || r > b {
                        (i, r)
                    } else {
                        (bi, b)
                    }
                });
            let delays: Vec<f64> = windows
                .iter()
                .map(|w| of(w, &|e| e.delay_change_pct))
                .collect();
            let reward_stds: Vec<f64> = windows
                .iter()
                .map(|w| {
                    std_dev(
                        &w.window_all
                            .iter()
                            .map(|e| e.avg_reward)
                            .collect::<Vec<_>>(),
                    )
                })
                .collect();
            let per_trial = |f: &dyn Fn(&learner::server::store::EpisodeRecord) -> f64| {
                mean(&windows.iter().map(|w| of(w, f)).collect::<Vec<_>>())
            };
            let longest = windows.iter().map(|w| w.start).max().unwrap_or(0);
            AlgoSummary {
                algo: algo.to_string(),
                repeats: trials.len(),
                episodes: trials
                    .iter()
                    .flat_map(|r| r.episodes.iter().map(|e| e.episode_id + 1))
                    .max()
                    .unwrap_or(0),
                window_start: longest,
                basis: windows
                    .iter()
                    .map(|w| w.basis)
                    .max()
                    .unwrap_or(Basis::Exploring)
                    .name()
                    .to_string(),
                measured_episodes: windows.iter().map(|w| w.measured.len()).sum(),
                best_trial_avg_reward: best,
                best_repeat: trials.get(best_repeat).map(|r| r.repeat).unwrap_or(0),
                mean_trial_avg_reward: mean(&rewards),
                trial_avg_rewards: rewards,
                delay_change_mean_pct: mean(&delays),
                delay_change_std_pct: std_dev(&delays),
                reward_std_last: mean(&reward_stds),
                agent_delay_s: per_trial(&|e| e.agent.mean_delay_s),
                baseline_delay_s: per_trial(&|e| e.baseline.mean_delay_s),
                agent_travel_time_s: per_trial(&|e| e.agent.mean_travel_time_s),
                baseline_travel_time_s: per_trial(&|e| e.baseline.mean_travel_time_s),
            }
        })
        .collect()
}

/// A CSV field, quoted when it holds a separator, quote or line break.
fn field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// Floats in full precision so that the CSV and JSON agree.
fn num(x: f64) -> String {
    if x.is_finite() {
        format!("{x}")
    } else {
        String::new()
    }
}

pub fn results_csv(rows: &[ResultRow]) -> String {
    let mut out = String::from(
        "algo,repeat,seed,episode,explore,avg_reward,gamma,actor_grad_norm,\
         agent_travel_time_s,agent_delay_s,agent_arrived,agent_unfinished,\
         baseline_travel_time_s,baseline_delay_s,baseline_arrived,baseline_unfinished,delay_change_pct\n",
    );
    for r in rows {
        let cells = [
            field(&r.algo),
            r.repeat.to_string(),
            r.seed.map(|s| s.to_string()).unwrap_or_default(),
            r.episode.to_string(),
            r.explore.to_string(),
            num(r.avg_reward),
            num(r.gamma),
            num(r.actor_grad_norm),
            num(r.agent_travel_time_s),
            num(r.agent_delay_s),
            r.agent_arrived.to_string(),
            r.agent_unfinished.to_string(),
            num(r.baseline_travel_time_s),
            num(r.baseline_delay_s),
            r.baseline_arrived.to_string(),
            r.baseline_unfinished.to_string(),
            num(r.delay_change_pct),
        ];
        out.push_str(&cells.join(","));
        out.push('\n');
    }
    out
}

pub fn summary_csv(s: &[AlgoSummary]) -> String {
    let mut out = String::from(
        "algo,repeats,episodes,window_start,basis,measured_episodes,best_trial_avg_reward,best_repeat,\
         mean_trial_avg_reward,delay_change_mean_pct,delay_change_std_pct,reward_std_last,\
         agent_delay_s,baseline_delay_s,agent_travel_time_s,baseline_travel_time_s\n",
    );
    for a in s {
        let cells = [
            field(&a.algo),
            a.repeats.to_string(),
            a.episodes.to_string(),
            a.window_start.to_string(),
            field(&a.basis),
            a.measured_episodes.to_string(),
            num(a.best_trial_avg_reward),
            a.best_repeat.to_string(),
            num(a.mean_trial_avg_reward),
            num(a.delay_change_mean_pct),
            num(a.delay_change_std_pct),
            num(a.reward_std_last),
            num(a.agent_delay_s),
            num(a.baseline_delay_s),
            num(a.agent_travel_time_s),
            num(a.baseline_travel_time_s),
        ];
        out.push_str(&cells.join(","));
        out.push('\n');
    }
    out
}

/// A float for people: fixed decimals, `n/a` when undefined.
pub fn show(x: f64, decimals: usize) -> String {
    if x.is_finite() {
        format!("{x:.decimals$}")
    } else {
        "n/a".into()
    }
}

/// The table's rows as cells, shared by the Markdown and HTML outputs.
pub fn table_cells(s: &[AlgoSummary]) -> (Vec<&'static str>, Vec<Vec<String>>) {
    let head = vec![
        "algorithm",
        "repeats",
        "episodes",
        "window",
        "basis",
        "best trial avg reward",
        "mean trial avg reward",
        "delay change % (mean ± std)",
        "reward std (window)",
        "agent / baseline delay s",
    ];
    let rows = s
        .iter()
        .map(|a| {
            vec![
                a.algo.clone(),
                a.repeats.to_string(),
                a.episodes.to_string(),
                format!("{}–{}", a.window_start, a.episodes.saturating_sub(1)),
                a.basis.clone(),
                format!(
                    "{} (repeat {})",
                    show(a.best_trial_avg_reward, 5),
                    a.best_repeat
                ),
                show(a.mean_trial_avg_reward, 5),
                format!(
                    "{} ± {}",
                    show(a.delay_change_mean_pct, 2),
                    show(a.delay_change_std_pct, 2)
                ),
                show(a.reward_std_last, 5),
                format!(
                    "{} / {}",
                    show(a.agent_delay_s, 1),
                    show(a.baseline_delay_s, 1)
                ),
            ]
        })
        .collect();
    (head, rows)
}

pub fn summary_md(s: &[AlgoSummary], opts: &ReportOptions) -> String {
    let (head, rows) = table_cells(s);
    let mut out = format!("# {}\n\n", opts.title);
    out.push_str(&format!("| {} |\n", head.join(" | ")));
    out.push_str(&format!("|{}\n", "---|".repeat(head.len())));
    for r in rows {
        let cells: Vec<String> = r.iter().map(|c| c.replace('|', "\\|")).collect();
        out.push_str(&format!("| {} |\n", cells.join(" | ")));
    }
    out.push_str(&format!(
        "\nWindow: the last {:.0} % of each trial's episodes.\n\n{}\n",
        opts.last_fraction * 100.0,
        MEASURES
    ));
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use learner::server::store::{EpisodeRecord, SimRecord};
    use std::path::PathBuf;

    fn ep(id: u64, explore: bool, reward: f64, delay: f64) -> EpisodeRecord {
        EpisodeRecord {
            episode_id: id,
            algo: "ddpg".into(),
            seed: 1 + id,
            explore,
            worker_id: 1,
            policy_version: 1,
            avg_reward: reward,
            gamma: 0.5,
            actor_grad_norm: 0.1,
            critic_loss: 0.0,
            learner_steps: 0,
            agent: SimRecord {
                mean_delay_s: 10.0 + delay / 10.0,
                ..Default::default()
            },
            baseline: SimRecord {
                mean_delay_s: 10.0,
                ..Default::default()
            },
            delay_change_pct: delay,
            wall_seconds: 0.0,
            completed_at_s: 0.0,
        }
    }

    fn run(repeat: usize, eps: Vec<EpisodeRecord>) -> Run {
        Run {
            algo: "ddpg".into(),
            repeat,
            seed: Some(repeat as u64 + 1),
            dir: PathBuf::from(format!("runs/ddpg-{repeat}")),
            episodes: eps,
        }
    }

    #[test]
    fn best_trial_is_the_best_mean_of_late_evaluations() {
        // Evaluation episodes are 4 and 9 (every 5th); the window is episodes 5..=9.
        let a: Vec<_> = (0..10)
            .map(|i| {
                let eval = (i + 1) % 5 == 0;
                ep(i, !eval, if eval { 0.01 * i as f64 } else { 9.0 }, -10.0)
            })
            .collect();
        let b: Vec<_> = (0..10)
            .map(|i| {
                let eval = (i + 1) % 5 == 0;
                ep(i, !eval, if eval { 0.02 } else { -9.0 }, -20.0)
            })
            .collect();
        let s = summarize(&[run(0, a), run(1, b)], 0.5);
        assert_eq!(s.len(), 1);
        let s = &s[0];
        assert_eq!(s.window_start, 5);
        assert_eq!(s.basis, "evaluation");
        // Only episode 9 is a late evaluation: trial rewards 0.09 and 0.02;
        // the exploring episodes' huge rewards must not count.
        assert!((s.trial_avg_rewards[0] - 0.09).abs() < 1e-12);
        assert!((s.trial_avg_rewards[1] - 0.02).abs() < 1e-12);
        assert!((s.best_trial_avg_reward - 0.09).abs() < 1e-12);
        assert_eq!(s.best_repeat, 0);
        assert!((s.delay_change_mean_pct + 15.0).abs() < 1e-12);
        // Sample std of {-10, -20}.
        assert!((s.delay_change_std_pct - 50f64.sqrt()).abs() < 1e-12);
        assert_eq!(s.measured_episodes, 2);
    }

    #[test]
    fn a_run_without_late_evaluation_falls_back_and_says_so() {
        let only_explore: Vec<_> = (0..4).map(|i| ep(i, true, i as f64, 0.0)).collect();
        let s = &summarize(&[run(0, only_explore)], 0.5)[0];
        assert_eq!(s.basis, "exploring");
        assert!((s.best_trial_avg_reward - 2.5).abs() < 1e-12);
        assert_eq!(s.delay_change_std_pct, 0.0);

        let early_eval = vec![
            ep(0, false, 0.5, -3.0),
            ep(1, true, 1.0, 0.0),
            ep(2, true, 1.0, 0.0),
            ep(3, true, 1.0, 0.0),
        ];
        let s = &summarize(&[run(0, early_eval)], 0.5)[0];
        assert_eq!(s.basis, "last evaluation");
        assert!((s.best_trial_avg_reward - 0.5).abs() < 1e-12);
        assert!((s.delay_change_mean_pct + 3.0).abs() < 1e-12);
    }

    #[test]
    fn non_finite_values_never_win_or_poison_means() {
        let a = vec![ep(0, false, f64::NAN, f64::NAN)];
        let b = vec![ep(0, false, -1.0, 5.0)];
        let s = &summarize(&[run(0, a), run(1, b)], 1.0)[0];
        assert_eq!(s.best_trial_avg_reward, -1.0);
        assert_eq!(s.best_repeat, 1);
        assert_eq!(s.delay_change_mean_pct, 5.0);
    }

    #[test]
    fn csv_quotes_fields_and_leaves_undefined_numbers_empty() {
        let mut r = run(0, vec![ep(0, true, f64::NAN, 1.5)]);
        r.algo = "a,b".into();
        let csv = results_csv(&result_rows(&[r]));
        let line = csv.lines().nth(1).unwrap();
        assert!(line.starts_with("\"a,b\",0,1,0,true,,0.5,"), "{line}");
        assert_eq!(
            csv.lines().next().unwrap().split(',').count(),
            line.split(',').count() - 1
        );
    }
}
