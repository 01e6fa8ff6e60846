//! The corpus report: per case the relative differences and the speed
//! ratio, then their distribution over the cases SUMO did not gridlock,
//! the worst cases with their generation parameters, the gridlocked ones
//! apart and the errors by kind. Readable and as one JSON object.

use std::collections::BTreeMap;
use std::path::PathBuf;

use serde_json::{json, Value};

use super::params::CaseParams;
use super::GRIDLOCK_UNFINISHED;
use crate::compare::TARGETS;
use crate::engine_support::Unsupported;

/// How many of the worst cases the report lists.
pub const WORST: usize = 5;

/// What the whole corpus was run with.
pub struct Header {
    pub seed: u64,
    pub seeds: Vec<u64>,
    pub horizon_s: f64,
    /// SUMO's `--version` line.
    pub sumo: String,
    pub kept: Option<PathBuf>,
}

pub struct Case {
    pub params: CaseParams,
    /// The scenario folder, when kept.
    pub folder: Option<PathBuf>,
    pub outcome: Outcome,
}

pub enum Outcome {
    /// Both backends ran every seed.
    Compared(Figures),
    /// The engine does not model part of the network; not run.
    Unsupported(Vec<Unsupported>),
    /// Generating, loading or running the case failed.
    Error { kind: String, message: String },
}

/// One compared case, means over seeds.
#[derive(Debug, Clone)]
pub struct Figures {
    /// (micro − sumo) / sumo; none where SUMO's value is 0 and micro's not.
    pub travel_time: Option<f64>,
    pub delay: Option<f64>,
    pub arrived: Option<f64>,
    /// Wall seconds per simulated hour, backend start to summary (SUMO's
    /// process start and exit included).
    pub micro_wall_per_hour: f64,
    pub sumo_wall_per_hour: f64,
    /// SUMO's wall time over the engine's: how many times faster it is.
    pub speed_ratio: f64,
    /// SUMO's vehicles not arrived at the end, over those inserted or due.
    pub sumo_unfinished_share: f64,
    /// The whole `compare` report.
    pub compare: Value,
}

impl Figures {
    pub fn sumo_gridlocked(&self) -> bool {
        self.sumo_unfinished_share > GRIDLOCK_UNFINISHED
    }

    fn within(&self, which: usize) -> bool {
        let d = [self.travel_time, self.delay, self.arrived][which];
        d.is_some_and(|d| d.abs() <= TARGETS[which].tolerance)
    }
}

/// The distribution over the compared cases that SUMO did not gridlock.
#[derive(Debug, Clone, PartialEq)]
pub struct Distribution {
    pub cases: usize,
    /// Shares of cases within each target, in [`TARGETS`]' order, and
    /// within all three.
    pub within: [f64; 3],
    pub within_all: f64,
    /// Median of |delay difference|; a case without a finite difference
    /// counts as infinitely far.
    pub median_abs_delay: f64,
    pub median_speed_ratio: f64,
    pub min_speed_ratio: f64,
    /// Indices (into the slice given) of the worst cases by |delay
    /// difference|, worst first.
    pub worst: Vec<usize>,
}

/// The distribution of `cases` (the gridlocked ones already left out);
/// none for no case.
pub fn distribution(cases: &[&Figures]) -> Option<Distribution> {
    if cases.is_empty() {
        return None;
    }
    let n = cases.len() as f64;
    let share = |f: &dyn Fn(&Figures) -> bool| cases.iter().filter(|c| f(c)).count() as f64 / n;
    let within = [0, 1, 2].map(|k| share(&|c| c.within(k)));
    let within_all = share(&|c| (0..3).all(|k| c.within(k)));
    let abs_delay = |c: &Figures| c.delay.map_or(f64::INFINITY, f64::abs);
    let mut order: Vec<usize> = (0..cases.len()).collect();
    order.sort_by(|&a, &b| abs_delay(cases[b]).total_cmp(&abs_delay(cases[a])));
    let delays: Vec<f64> = cases.iter().map(|c| abs_delay(c)).collect();
    let speeds: Vec<f64> = cases.iter().map(|c| c.speed_ratio).collect();
    Some(Distribution {
        cases: cases.len(),
        within,
        within_all,
        median_abs_delay: median(&delays),
        median_speed_ratio: median(&speeds),
        min_speed_ratio: speeds.iter().copied().fold(f64::INFINITY, f64::min),
        worst: order.into_iter().take(WORST).collect(),
    })
}

/// The median; the mean of the two middle values for an even count.
pub fn median(values: &[f64]) -> f64 {
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    match v.len() {
        0 => f64::NAN,
        n if n % 2 == 1 => v[n / 2],
        n => (v[n / 2 - 1] + v[n / 2]) / 2.0,
    }
}

/// Cases per error kind; a case the engine cannot model counts once under
/// each feature it lacks.
fn errors_by_kind(cases: &[Case]) -> BTreeMap<String, usize> {
    let mut by = BTreeMap::new();
    for c in cases {
        match &c.outcome {
            Outcome::Unsupported(us) => {
                for u in us {
                    *by.entry(format!("not modelled: {}", u.kind)).or_insert(0) += 1;
                }
            }
            Outcome::Error { kind, .. } => *by.entry(kind.clone()).or_insert(0) += 1,
            Outcome::Compared(_) => {}
        }
    }
    by
}

/// Compared cases with their figures.
type Compared<'a> = Vec<(&'a Case, &'a Figures)>;

/// The compared cases SUMO did not gridlock and those it did.
fn split(cases: &[Case]) -> (Compared<'_>, Compared<'_>) {
    let compared = cases.iter().filter_map(|c| match &c.outcome {
        Outcome::Compared(f) => Some((c, f)),
        _ => None,
    });
    compared.partition(|(_, f)| !f.sumo_gridlocked())
}

fn pct(d: Option<f64>) -> Value {
    d.map_or(Value::Null, Value::from)
}

fn case_json(c: &Case) -> Value {
    let mut v = json!({
        "case": c.params.case,
        "label": c.params.label(),
        "params": c.params,
        "folder": c.folder,
    });
    match &c.outcome {
        Outcome::Compared(f) => {
            let measures = |b: &str| {
                let m = &f.compare[b];
                json!({
                    "vehicles_inserted": m["vehicles_inserted"],
                    "vehicles_arrived": m["vehicles_arrived"],
                    "vehicles_unfinished": m["vehicles_unfinished"],
                    "vehicles_waiting": m["vehicles_waiting"],
                    "mean_travel_time_s": m["mean_travel_time_s"],
                    "mean_delay_s": m["mean_delay_s"],
                    "sim_seconds": m["sim_seconds"],
                    "wall_seconds": m["wall_seconds"],
                })
            };
            v["status"] = if f.sumo_gridlocked() {
                "sumo_gridlock"
            } else {
                "compared"
            }
            .into();
            v["rel_diff"] = json!({
                "mean_travel_time": pct(f.travel_time),
                "mean_delay": pct(f.delay),
                "vehicles_arrived": pct(f.arrived),
            });
            v["within_target"] = f.compare["within_target"].clone();
            v["speed_ratio"] = f.speed_ratio.into();
            v["wall_seconds_per_sim_hour"] =
                json!({"micro": f.micro_wall_per_hour, "sumo": f.sumo_wall_per_hour});
            v["sumo_unfinished_share"] = f.sumo_unfinished_share.into();
            v["micro"] = measures("micro");
            v["sumo"] = measures("sumo");
            v["sumo_options"] = f.compare["sumo_options"].clone();
        }
        Outcome::Unsupported(us) => {
            v["status"] = "error".into();
            v["error"] = json!({
                "kinds": us.iter().map(|u| format!("not modelled: {}", u.kind)).collect::<Vec<_>>(),
                "message": us.iter().map(|u| u.to_string()).collect::<Vec<_>>().join("; "),
            });
        }
        Outcome::Error { kind, message } => {
            v["status"] = "error".into();
            v["error"] = json!({"kinds": [kind], "message": message});
        }
    }
    v
}

/// The whole report as one object.
pub fn to_json(h: &Header, cases: &[Case]) -> Value {
    let (ok, gridlocked) = split(cases);
    let figures: Vec<&Figures> = ok.iter().map(|(_, f)| *f).collect();
    let dist = distribution(&figures).map(|d| {
        json!({
            "cases": d.cases,
            "within": {
                TARGETS[0].name: d.within[0],
                TARGETS[1].name: d.within[1],
                TARGETS[2].name: d.within[2],
                "all": d.within_all,
            },
            "median_abs_delay_diff": d.median_abs_delay,
            "speed_ratio": {"median": d.median_speed_ratio, "min": d.min_speed_ratio},
            "worst_by_delay": d.worst.iter().map(|&i| ok[i].0.params.case).collect::<Vec<_>>(),
        })
    });
    let errors = errors_by_kind(cases);
    json!({
        "corpus": {
            "seed": h.seed,
            "cases": cases.len(),
            "seeds": h.seeds,
            "horizon_s": h.horizon_s,
            "sumo": h.sumo,
            "kept": h.kept,
            "gridlock_unfinished_share": GRIDLOCK_UNFINISHED,
        },
        "tolerance": TARGETS.iter().map(|t| (t.name.to_string(), Value::from(t.tolerance))).collect::<serde_json::Map<_, _>>(),
        "cases": cases.iter().map(case_json).collect::<Vec<_>>(),
        "distribution": dist,
        "sumo_gridlock": gridlocked.iter().map(|(c, _)| c.params.case).collect::<Vec<_>>(),
        "errors": {
            "cases": cases.iter().filter(|c| !matches!(c.outcome, Outcome::Compared(_))).count(),
            "by_kind": errors,
        },
    })
}

fn fmt_pct(d: Option<f64>) -> String {
    d.map_or("n/a".into(), |d| format!("{:+.1} %", d * 100.0))
}

fn share_line(share: f64, n: usize) -> String {
    format!(
        "{:>3}/{n} ({:.0} %)",
        (share * n as f64).round() as usize,
        share * 100.0
    )
}

pub fn print_readable(
    out: &mut impl std::io::Write,
    h: &Header,
    cases: &[Case],
) -> std::io::Result<()> {
    writeln!(
        out,
        "fidelity corpus: {} generated cases from seed {}, built-in engine (micro) vs {}, own signal programs, seeds 1..={}, {} s each",
        cases.len(),
        h.seed,
        if h.sumo.is_empty() { "Eclipse SUMO" } else { &h.sumo },
        h.seeds.len(),
        h.horizon_s
    )?;
    if let Some(Outcome::Compared(f)) = cases
        .iter()
        .map(|c| &c.outcome)
        .find(|o| matches!(o, Outcome::Compared(_)))
    {
        writeln!(
            out,
            "  {}",
            crate::sumo_options::summary_line(&f.compare["sumo_options"])
        )?;
    }
    writeln!(
        out,
        "  differences (micro − sumo) / sumo of means over seeds; micro s, sumo s: wall seconds per simulated hour; speed: their ratio"
    )?;
    if let Some(k) = &h.kept {
        writeln!(out, "  scenario folders: {}/case-NN", k.display())?;
    }
    writeln!(
        out,
        "  {:>4}  {:<64} {:>9} {:>9} {:>9} {:>8} {:>8} {:>7}  status",
        "case", "network and demand", "trav.time", "delay", "arrived", "micro s", "sumo s", "speed"
    )?;
    for c in cases {
        let label = c.params.label();
        match &c.outcome {
            Outcome::Compared(f) => writeln!(
                out,
                "  {:>4}  {:<64} {:>9} {:>9} {:>9} {:>8.2} {:>8.2} {:>6.1}x  {}",
                c.params.case,
                label,
                fmt_pct(f.travel_time),
                fmt_pct(f.delay),
                fmt_pct(f.arrived),
                f.micro_wall_per_hour,
                f.sumo_wall_per_hour,
                f.speed_ratio,
                if f.sumo_gridlocked() {
                    format!(
                        "SUMO gridlocked ({:.0} % unfinished)",
                        f.sumo_unfinished_share * 100.0
                    )
                } else if (0..3).all(|k| f.within(k)) {
                    "within".into()
                } else {
                    "OUTSIDE".into()
                }
            )?,
            Outcome::Unsupported(us) => writeln!(
                out,
                "  {:>4}  {label:<64} error: not modelled: {}",
                c.params.case,
                us.iter()
                    .map(|u| u.to_string())
                    .collect::<Vec<_>>()
                    .join("; ")
            )?,
            Outcome::Error { message, .. } => writeln!(
                out,
                "  {:>4}  {label:<64} error: {}",
                c.params.case,
                message.lines().next().unwrap_or("")
            )?,
        }
    }

    let (ok, gridlocked) = split(cases);
    let figures: Vec<&Figures> = ok.iter().map(|(_, f)| *f).collect();
    writeln!(out)?;
    match distribution(&figures) {
        None => writeln!(out, "no case was compared without SUMO gridlocking")?,
        Some(d) => {
            writeln!(
                out,
                "distribution over {} compared cases ({} SUMO-gridlocked and {} errors apart):",
                d.cases,
                gridlocked.len(),
                cases.len() - ok.len() - gridlocked.len()
            )?;
            for (k, t) in TARGETS.iter().enumerate() {
                writeln!(
                    out,
                    "  within ±{:.0} % {:<18} {}",
                    t.tolerance * 100.0,
                    t.name,
                    share_line(d.within[k], d.cases)
                )?;
            }
            writeln!(
                out,
                "  within all three           {}",
                share_line(d.within_all, d.cases)
            )?;
            writeln!(
                out,
                "  median |delay difference|  {:.1} %",
                d.median_abs_delay * 100.0
            )?;
            writeln!(
                out,
                "  speed ratio (SUMO wall s per simulated hour / micro's): median {:.1}x, min {:.1}x",
                d.median_speed_ratio, d.min_speed_ratio
            )?;
            writeln!(out, "worst cases by |delay difference|:")?;
            for &i in &d.worst {
                let (c, f) = ok[i];
                writeln!(
                    out,
                    "  case {}: delay {}, travel time {}, arrived {}; {}",
                    c.params.case,
                    fmt_pct(f.delay),
                    fmt_pct(f.travel_time),
                    fmt_pct(f.arrived),
                    c.params.label()
                )?;
                writeln!(
                    out,
                    "    {}",
                    serde_json::to_string(&c.params).unwrap_or_default()
                )?;
            }
        }
    }
    if !gridlocked.is_empty() {
        writeln!(
            out,
            "SUMO gridlocked (more than {:.0} % of its vehicles unfinished), not in the distribution:",
            GRIDLOCK_UNFINISHED * 100.0
        )?;
        for (c, f) in &gridlocked {
            writeln!(
                out,
                "  case {}: {:.0} % unfinished in SUMO; delay {}, travel time {}, arrived {}; {}",
                c.params.case,
                f.sumo_unfinished_share * 100.0,
                fmt_pct(f.delay),
                fmt_pct(f.travel_time),
                fmt_pct(f.arrived),
                c.params.label()
            )?;
        }
    }
    let errors = errors_by_kind(cases);
    if !errors.is_empty() {
        writeln!(out, "errors by kind (cases):")?;
        for (kind, n) in errors {
            writeln!(out, "  {n:>3}  {kind}")?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fig(tt: f64, delay: Option<f64>, arrived: f64, speed: f64) -> Figures {
        Figures {
            travel_time: Some(tt),
            delay,
            arrived: Some(arrived),
            micro_wall_per_hour: 1.0,
            sumo_wall_per_hour: speed,
            speed_ratio: speed,
            sumo_unfinished_share: 0.05,
            compare: Value::Null,
        }
    }

    #[test]
    fn distribution_of_hand_made_cases() {
        let cases = [
            fig(0.10, Some(0.05), 0.01, 20.0),   // within all three
            fig(0.20, Some(-0.10), 0.00, 10.0),  // travel time outside
            fig(0.05, Some(0.30), 0.02, 40.0),   // delay outside
            fig(-0.15, Some(-0.15), -0.06, 5.0), // arrivals outside; ±15 % is within
            fig(0.01, None, 0.0, 30.0),          // no finite delay difference
        ];
        let refs: Vec<&Figures> = cases.iter().collect();
        let d = distribution(&refs).unwrap();
        assert_eq!(d.cases, 5);
        assert_eq!(d.within, [0.8, 0.6, 0.8]);
        assert_eq!(d.within_all, 0.2);
        // |delay|: 0.05, 0.10, 0.15, 0.30, inf -> median 0.15.
        assert_eq!(d.median_abs_delay, 0.15);
        assert_eq!(d.median_speed_ratio, 20.0);
        assert_eq!(d.min_speed_ratio, 5.0);
        assert_eq!(d.worst, vec![4, 2, 3, 1, 0]);
        assert!(distribution(&[]).is_none());
    }

    #[test]
    fn median_of_even_and_odd_counts() {
        assert_eq!(median(&[3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&[4.0, 1.0, 3.0, 2.0]), 2.5);
        assert!(median(&[]).is_nan());
    }

    #[test]
    fn gridlock_is_more_than_a_fifth_unfinished() {
        let mut f = fig(0.0, Some(0.0), 0.0, 1.0);
        f.sumo_unfinished_share = 0.2;
        assert!(!f.sumo_gridlocked());
        f.sumo_unfinished_share = 0.21;
        assert!(f.sumo_gridlocked());
    }
}
