//! `greenwave compare --corpus N --seed S`: the built-in engine against
//! SUMO on networks nobody chose. Generates N scenario folders with SUMO's
//! own tools, every parameter drawn from a generator seeded with S
//! ([`generate`]), compares each with SUMO exactly as `compare --scenario`
//! does, and reports the distribution of the differences ([`report`]).
//! A case SUMO itself gridlocks is reported apart; a case that cannot be
//! generated, loaded or run, or that uses what the engine does not model,
//! is an error counted by kind.

pub mod generate;
pub mod params;
pub mod report;
pub mod tools;

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{bail, Context, Result};
use serde_json::Value;

use params::CaseParams;
use report::{Case, Figures, Outcome};
use tools::Tools;

#[derive(clap::Args)]
pub struct CorpusArgs {
    /// Instead of --scenario: generate this many scenarios with SUMO's
    /// netgenerate and randomTrips.py and compare each.
    #[arg(long, value_name = "N", requires = "seed")]
    pub corpus: Option<u32>,
    /// The corpus's seed: every generation parameter is drawn from it.
    #[arg(long, requires = "corpus")]
    pub seed: Option<u64>,
    /// Keep the generated scenario folders under DIR (one `case-NN` each)
    /// instead of a temporary folder, and the JSON report as DIR/report.json.
    #[arg(long, value_name = "DIR", requires = "corpus")]
    pub keep: Option<PathBuf>,
    /// Demand and simulation horizon of each generated case, in s.
    #[arg(long, default_value_t = 3600.0, requires = "corpus")]
    pub horizon: f64,
}

/// Share of SUMO's vehicles (inserted or due) that have not arrived at the
/// end above which SUMO itself counts as gridlocked.
pub const GRIDLOCK_UNFINISHED: f64 = 0.2;

pub fn run(
    args: &CorpusArgs,
    cases: u32,
    seeds: &[u64],
    control: &crate::compare::Control,
    json: bool,
) -> Result<()> {
    let Some(seed) = args.seed else {
        bail!("--corpus {cases} needs --seed S: the corpus is drawn from that seed");
    };
    if cases == 0 {
        bail!("--corpus 0: expected at least one case");
    }
    if !(args.horizon.is_finite() && args.horizon >= 60.0) {
        bail!(
            "--horizon {}: expected at least 60 s of simulated time",
            args.horizon
        );
    }
    let tools = Tools::find()?;
    let temp;
    let root = match &args.keep {
        Some(dir) => {
            std::fs::create_dir_all(dir)
                .with_context(|| format!("creating the --keep folder {}", dir.display()))?;
            dir.clone()
        }
        None => {
            temp = tempfile::Builder::new()
                .prefix("greenwave-corpus-")
                .tempdir()
                .context("creating a temporary folder for the corpus")?;
            temp.path().to_path_buf()
        }
    };
    eprintln!(
        "corpus: {cases} cases from seed {seed}, seeds 1..={} on each backend, {} s each, in {}",
        seeds.len(),
        args.horizon,
        root.display()
    );

    let mut done = Vec::new();
    for case in 0..cases {
        let params = CaseParams::draw(seed, case, args.horizon);
        let dir = root.join(format!("case-{case:02}"));
        if dir.exists() && std::fs::read_dir(&dir).is_ok_and(|mut d| d.next().is_some()) {
            bail!(
                "{} already exists and is not empty; give --keep a new or empty folder",
                dir.display()
            );
        }
        let started = Instant::now();
        let outcome = run_case(&tools, &params, &dir, seeds, control);
        eprintln!(
            "corpus case {case} ({}/{cases}, {}): {} [{:.1} s]",
            case + 1,
            params.label(),
            outcome.one_line(),
            started.elapsed().as_secs_f64()
        );
        done.push(Case {
            params,
            folder: args.keep.as_ref().map(|_| dir),
            outcome,
        });
    }

    let header = report::Header {
        seed,
        seeds: seeds.to_vec(),
        horizon_s: args.horizon,
        sumo: tools.version.clone(),
        kept: args.keep.clone(),
    };
    let object = report::to_json(&header, &done);
    if let Some(dir) = &args.keep {
        let path = dir.join("report.json");
        std::fs::write(&path, serde_json::to_string_pretty(&object)?)
            .with_context(|| format!("writing {}", path.display()))?;
    }
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    if json {
        writeln!(out, "{}", serde_json::to_string(&object)?)?;
    } else {
        report::print_readable(&mut out, &header, &done)?;
    }
    Ok(())
}

/// Generates, loads, checks and compares one case.
fn run_case(
    tools: &Tools,
    params: &CaseParams,
    dir: &Path,
    seeds: &[u64],
    control: &crate::compare::Control,
) -> Outcome {
    if let Err(e) = generate::generate(tools, params, dir) {
        return Outcome::Error {
            kind: format!("generation: {} failed", e.step),
            message: format!("{:#}", e.error),
        };
    }
    let scenario = match common::scenario::load(dir) {
        Ok(s) => s,
        Err(e) => {
            return Outcome::Error {
                kind: format!("loading: {}", general(&e.message)),
                message: e.to_string(),
            }
        }
    };
    let unsupported = crate::engine_support::check(&scenario);
    if !unsupported.is_empty() {
        return Outcome::Unsupported(unsupported);
    }
    let compared = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        crate::compare::compare_scenario(&scenario, seeds, control, false)
    }));
    match compared {
        Ok(Ok(result)) => Outcome::Compared(Figures::from_compare(&result)),
        Ok(Err(e)) => {
            let backend = e
                .downcast_ref::<crate::compare::RunFailed>()
                .map_or("compare", |r| r.backend);
            Outcome::Error {
                kind: format!("{backend}: {}", general(&e.root_cause().to_string())),
                message: format!("{e:#}"),
            }
        }
        Err(panic) => {
            let text = panic
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default();
            Outcome::Error {
                kind: format!("panic: {}", general(&text)),
                message: text,
            }
        }
    }
}

/// An error message without what differs between cases (paths, quoted
/// ids, numbers), so that equal errors count as one kind.
pub fn general(message: &str) -> String {
    let mut out = String::new();
    for (i, word) in message.split(' ').enumerate() {
        if i > 0 {
            out.push(' ');
        }
        if word.contains('/') {
            out.push('…');
            continue;
        }
        let mut quote: Option<char> = None;
        let mut last_digit = false;
        for c in word.chars() {
            match quote {
                Some(q) if c == q => {
                    out.push(c);
                    quote = None;
                }
                Some(_) => {}
                None if c == '\'' || c == '"' => {
                    out.push(c);
                    out.push('…');
                    quote = Some(c);
                }
                None if c.is_ascii_digit() => {
                    if !last_digit {
                        out.push('N');
                    }
                }
                None if c == '.' && last_digit => {}
                None => out.push(c),
            }
            last_digit = quote.is_none() && (c.is_ascii_digit() || (c == '.' && last_digit));
        }
    }
    let mut out: String = out.chars().take(140).collect();
    if out.ends_with(':') {
        out.pop();
    }
    out
}

impl Outcome {
    fn one_line(&self) -> String {
        match self {
            Outcome::Compared(f) => {
                let pct =
                    |d: Option<f64>| d.map_or("n/a".into(), |d| format!("{:+.1} %", d * 100.0));
                format!(
                    "{}travel time {}, delay {}, arrived {}, micro {:.1}x faster",
                    if f.sumo_gridlocked() {
                        "SUMO gridlocked, "
                    } else {
                        ""
                    },
                    pct(f.travel_time),
                    pct(f.delay),
                    pct(f.arrived),
                    f.speed_ratio
                )
            }
            Outcome::Unsupported(u) => format!(
                "not compared: the engine does not model {}",
                u.iter()
                    .map(|u| u.to_string())
                    .collect::<Vec<_>>()
                    .join("; ")
            ),
            Outcome::Error { kind, .. } => format!("error: {kind}"),
        }
    }
}

impl Figures {
    /// The corpus's figures from a `compare` report.
    fn from_compare(r: &Value) -> Figures {
        let num = |v: &Value| v.as_f64().unwrap_or(f64::NAN);
        let per_hour =
            |b: &str| num(&r[b]["wall_seconds"]) / (num(&r[b]["sim_seconds"]) / 3600.0).max(1e-9);
        let s = &r["sumo"];
        let due = num(&s["vehicles_inserted"]) + num(&s["vehicles_waiting"]);
        let not_arrived = due - num(&s["vehicles_arrived"]);
        let (micro_wall, sumo_wall) = (per_hour("micro"), per_hour("sumo"));
        Figures {
            travel_time: r["rel_diff"]["mean_travel_time"].as_f64(),
            delay: r["rel_diff"]["mean_delay"].as_f64(),
            arrived: r["rel_diff"]["vehicles_arrived"].as_f64(),
            micro_wall_per_hour: micro_wall,
            sumo_wall_per_hour: sumo_wall,
            speed_ratio: sumo_wall / micro_wall.max(1e-9),
            sumo_unfinished_share: if due > 0.0 { not_arrived / due } else { 0.0 },
            compare: r.clone(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn error_kinds_leave_out_what_differs() {
        assert_eq!(
            general("/tmp/x/case.net.xml:12: route of 't12': no connection from edge \"A0A1\" to edge 'B1'"),
            "… route of '…': no connection from edge \"…\" to edge '…'"
        );
        assert_eq!(
            general("connection passes through more than 4 internal lanes"),
            "connection passes through more than N internal lanes"
        );
        assert_eq!(general("took 12.5 s"), "took N s");
        assert_eq!(general("version 1.28.0:"), "version N");
    }
}
