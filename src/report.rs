//! `greenwave report`: tables, figures and one self-contained HTML page from
//! the episode histories of finished runs.
//!
//! The input is one or more learner state directories (or an experiment's
//! output folder, whose `runs/` holds them). Each directory is one trial of
//! one algorithm; several directories of the same algorithm are repeats and
//! are drawn as their mean with a min–max band. sled lets one process open a
//! directory at a time, so a report reads only runs whose learner has stopped.

mod figures;
mod html;
mod summary;

use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use learner::server::store::EpisodeRecord;

pub use summary::summarize;

/// Share of an episode history counted as "the last part of training" by default.
pub const DEFAULT_LAST_FRACTION: f64 = 0.5;

#[derive(clap::Args)]
pub struct Args {
    /// Learner state directories (one per trial), or experiment output folders holding runs/.
    #[arg(long = "state-dir", required = true, num_args = 1..)]
    pub state_dirs: Vec<PathBuf>,
    /// Folder for figures, tables and report.html (created when missing).
    #[arg(long)]
    pub out: PathBuf,
    /// Title of the report page.
    #[arg(long, default_value = "greenwave training report")]
    pub title: String,
    /// Share of each run's episodes, at its end, that the summary measures average over.
    #[arg(long, default_value_t = DEFAULT_LAST_FRACTION)]
    pub last_fraction: f64,
}

/// One trial: the whole episode history of one learner state directory.
#[derive(Debug, Clone)]
pub struct Run {
    /// Algorithm that produced the history (from its records).
    pub algo: String,
    /// Index of this trial among the runs of the same algorithm, from 0.
    pub repeat: usize,
    /// The run's `--seed`; recovered from an exploring episode (whose seed is
    /// run seed + episode id) when the caller does not know it.
    pub seed: Option<u64>,
    /// Where the history was read, so that every figure can be traced back.
    pub dir: PathBuf,
    /// Episode records sorted by episode id.
    pub episodes: Vec<EpisodeRecord>,
}

/// What a report wrote, for callers that print or check it.
#[derive(Debug, Clone)]
pub struct ReportFiles {
    pub html: PathBuf,
    pub results_csv: PathBuf,
    pub results_json: PathBuf,
    pub summary_csv: PathBuf,
    pub summary_md: PathBuf,
    pub summary_json: PathBuf,
    /// PNG and SVG of every figure.
    pub figures: Vec<PathBuf>,
}

impl ReportFiles {
    /// Every file written, page first.
    pub fn all(&self) -> Vec<&Path> {
        let mut v: Vec<&Path> = vec![
            &self.html,
            &self.results_csv,
            &self.results_json,
            &self.summary_csv,
            &self.summary_md,
            &self.summary_json,
        ];
        v.extend(self.figures.iter().map(PathBuf::as_path));
        v
    }
}

/// Options every report honours.
#[derive(Debug, Clone)]
pub struct ReportOptions {
    pub title: String,
    /// Share of each run, at its end, that the summary averages over; in (0, 1].
    pub last_fraction: f64,
}

pub fn run(args: Args) -> Result<()> {
    let dirs = expand_dirs(&args.state_dirs)?;
    let runs = load_runs(&dirs)?;
    let opts = ReportOptions {
        title: args.title,
        last_fraction: args.last_fraction,
    };
    let files = write(&runs, &args.out, &opts)?;
    for f in files.all() {
        println!("wrote {}", f.display());
    }
    Ok(())
}

/// A state directory as given, or the trials under an experiment folder's
/// `runs/` in (algorithm, repeat) order.
pub fn expand_dirs(given: &[PathBuf]) -> Result<Vec<(PathBuf, Option<u64>)>> {
    let mut out = Vec::new();
    for d in given {
        if d.join("greenwave.sled").exists() {
            out.push((d.clone(), None));
            continue;
        }
        let runs = d.join("runs");
        if !runs.is_dir() {
            bail!(
                "{}: not a learner state directory (no greenwave.sled) nor an experiment folder (no runs/)",
                d.display()
            );
        }
        let mut found: Vec<(String, u64, PathBuf)> = Vec::new();
        for entry in
            std::fs::read_dir(&runs).with_context(|| format!("listing {}", runs.display()))?
        {
            let p = entry?.path();
            if !p.join("greenwave.sled").exists() {
                continue;
            }
            let name = p
                .file_name()
                .unwrap_or_default()
                .to_string_lossy()
                .into_owned();
            // Experiment trials are named <algo>-<repeat>; order repeats numerically.
            let (algo, r) = match name.rsplit_once('-').map(|(a, r)| (a, r.parse::<u64>())) {
                Some((a, Ok(r))) => (a.to_string(), r),
                _ => (name.clone(), 0),
            };
            found.push((algo, r, p));
        }
        if found.is_empty() {
            bail!("{}: holds no learner state directories", runs.display());
        }
        found.sort();
        out.extend(found.into_iter().map(|(_, _, p)| (p, None)));
    }
    Ok(out)
}

/// Reads every directory's history; repeats are numbered per algorithm in the given order.
pub fn load_runs(dirs: &[(PathBuf, Option<u64>)]) -> Result<Vec<Run>> {
    let mut runs: Vec<Run> = Vec::new();
    for (dir, seed) in dirs {
        let mut episodes = learner::server::store::read_history(dir).with_context(|| {
            format!(
                "reading the episode history of {} (is its learner still running?)",
                dir.display()
            )
        })?;
        if episodes.is_empty() {
            bail!("{}: the run recorded no episode", dir.display());
        }
        episodes.sort_by_key(|r| r.episode_id);
        let algo = episodes[0].algo.clone();
        if let Some(other) = episodes.iter().find(|r| r.algo != algo) {
            bail!(
                "{}: episode {} was trained by {}, episode {} by {}; one directory holds one algorithm",
                dir.display(),
                episodes[0].episode_id,
                algo,
                other.episode_id,
                other.algo
            );
        }
        let seed = seed.or_else(|| {
            episodes
                .iter()
                .find(|r| r.explore)
                .and_then(|r| r.seed.checked_sub(r.episode_id))
        });
        let repeat = runs.iter().filter(|r| r.algo == algo).count();
        runs.push(Run {
            algo,
            repeat,
            seed,
            dir: dir.clone(),
            episodes,
        });
    }
    Ok(runs)
}

/// Writes the tables, the figures and report.html under `out`.
pub fn write(runs: &[Run], out: &Path, opts: &ReportOptions) -> Result<ReportFiles> {
    if runs.is_empty() {
        bail!("a report needs at least one run");
    }
    if !(opts.last_fraction > 0.0 && opts.last_fraction <= 1.0) {
        bail!(
            "--last-fraction {}: expected a share in (0, 1]",
            opts.last_fraction
        );
    }
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let rows = summary::result_rows(runs);
    let summaries = summarize(runs, opts.last_fraction);

    let results_csv = out.join("results.csv");
    write_file(&results_csv, summary::results_csv(&rows))?;
    let results_json = out.join("results.json");
    write_file(&results_json, serde_json::to_string_pretty(&rows)?)?;
    let summary_csv = out.join("summary.csv");
    write_file(&summary_csv, summary::summary_csv(&summaries))?;
    let summary_md = out.join("summary.md");
    write_file(&summary_md, summary::summary_md(&summaries, opts))?;
    let summary_json = out.join("summary.json");
    write_file(&summary_json, serde_json::to_string_pretty(&summaries)?)?;

    let drawn = figures::draw_all(runs, out)?;
    let html_path = out.join("report.html");
    write_file(&html_path, html::page(runs, &summaries, &drawn, opts)?)?;

    Ok(ReportFiles {
        html: html_path,
        results_csv,
        results_json,
        summary_csv,
        summary_md,
        summary_json,
        figures: drawn
            .iter()
            .flat_map(|f| [f.png.clone(), f.svg.clone()])
            .collect(),
    })
}

fn write_file(path: &Path, text: String) -> Result<()> {
    std::fs::write(path, text).with_context(|| format!("writing {}", path.display()))
}
