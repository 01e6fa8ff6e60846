//! The report's figures, drawn with plotters into PNG and SVG alike: one
//! line per algorithm (mean over its repeats), a min–max band when it has
//! several, and dots on evaluation episodes.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::{anyhow, Context, Result};
use common::algo::Algo;
use plotters::coord::Shift;
use plotters::prelude::*;

use super::Run;
use learner::server::store::EpisodeRecord;

const SIZE: (u32, u32) = (960, 540);
/// Room right of the plot for the legend, so that it never hides a line.
const LEGEND_WIDTH: u32 = 190;

/// One figure as written: both files and what the page says about it.
#[derive(Debug, Clone)]
pub struct Drawn {
    /// File stem and element id in the page.
    pub id: &'static str,
    pub title: String,
    pub caption: String,
    pub png: PathBuf,
    pub svg: PathBuf,
}

/// One algorithm's curve.
struct Series {
    label: String,
    color: RGBColor,
    /// (episode, mean over repeats).
    mean: Vec<(f64, f64)>,
    /// (episode, min, max) over repeats; empty with a single repeat.
    band: Vec<(f64, f64, f64)>,
    /// Evaluation episodes' means, marked with dots.
    evals: Vec<(f64, f64)>,
}

struct Figure {
    id: &'static str,
    title: String,
    y_label: &'static str,
    caption: String,
    series: Vec<Series>,
    /// Said inside the plot when no algorithm has data for it.
    empty_note: Option<&'static str>,
    /// Fixed y range (gamma lives in [0, 1]).
    y_range: Option<(f64, f64)>,
}

/// The same colour for an algorithm on every figure; runs of other names
/// (a report reads whatever histories it is given) take the others in turn.
fn color_of(algo: &str, index: usize) -> RGBColor {
    match algo.parse::<Algo>() {
        Ok(Algo::Ddpg) => RGBColor(31, 119, 180),
        Ok(Algo::QLearning) => RGBColor(255, 127, 14),
        Ok(Algo::Random) => RGBColor(127, 127, 127),
        Ok(Algo::Fixed) => RGBColor(20, 20, 20),
        Ok(Algo::Webster) => RGBColor(44, 160, 44),
        Ok(Algo::Dqn) => RGBColor(214, 39, 40),
        Ok(Algo::MaxPressure) => RGBColor(148, 103, 189),
        Ok(Algo::Greedy) => RGBColor(23, 190, 207),
        Err(_) => {
            const OTHERS: [RGBColor; 5] = [
                RGBColor(214, 39, 40),
                RGBColor(148, 103, 189),
                RGBColor(140, 86, 75),
                RGBColor(227, 119, 194),
                RGBColor(23, 190, 207),
            ];
            OTHERS[index % OTHERS.len()]
        }
    }
}

fn algos(runs: &[Run]) -> Vec<&str> {
    let mut out: Vec<&str> = Vec::new();
    for r in runs {
        if !out.contains(&r.algo.as_str()) {
            out.push(&r.algo);
        }
    }
    out
}

/// Mean, band and evaluation dots of one measure for one algorithm.
fn series(runs: &[&Run], label: String, color: RGBColor, f: fn(&EpisodeRecord) -> f64) -> Series {
    let mut by_episode: BTreeMap<u64, (Vec<f64>, bool)> = BTreeMap::new();
    for run in runs {
        for e in &run.episodes {
            let v = f(e);
            if v.is_finite() {
                let slot = by_episode.entry(e.episode_id).or_default();
                slot.0.push(v);
                slot.1 |= !e.explore;
            }
        }
    }
    let mut s = Series {
        label,
        color,
        mean: Vec::new(),
        band: Vec::new(),
        evals: Vec::new(),
    };
    for (ep, (vals, eval)) in by_episode {
        let x = ep as f64;
        let m = vals.iter().sum::<f64>() / vals.len() as f64;
        s.mean.push((x, m));
        if runs.len() > 1 {
            let lo = vals.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = vals.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            s.band.push((x, lo, hi));
        }
        if eval {
            s.evals.push((x, m));
        }
    }
    s
}

fn figure_series(
    runs: &[Run],
    f: fn(&EpisodeRecord) -> f64,
    keep: impl Fn(&Series) -> bool,
) -> Vec<Series> {
    algos(runs)
        .into_iter()
        .enumerate()
        .map(|(i, algo)| {
            let mine: Vec<&Run> = runs.iter().filter(|r| r.algo == algo).collect();
            let label = if mine.len() > 1 {
                format!("{algo} (mean of {})", mine.len())
            } else {
                algo.to_string()
            };
            series(&mine, label, color_of(algo, i), f)
        })
        .filter(|s| !s.mean.is_empty() && keep(s))
        .collect()
}

fn figures(runs: &[Run]) -> Vec<Figure> {
    let band_note = if runs
        .iter()
        .any(|r| runs.iter().filter(|o| o.algo == r.algo).count() > 1)
    {
        " Shaded: minimum to maximum over the repeats."
    } else {
        ""
    };
    vec![
        Figure {
            id: "reward",
            title: "Average reward per episode".into(),
            y_label: "average reward (per detector and step)",
            caption: format!(
                "The paper's measure: the episode's reward averaged over detectors and episode steps, \
                 per algorithm (mean over repeats). Dots: evaluation episodes (no noise, fixed seeds).{band_note}"
            ),
            series: figure_series(runs, |e| e.avg_reward, |_| true),
            empty_note: None,
            y_range: None,
        },
        Figure {
            id: "delay_change",
            title: "Delay change against the fixed timings".into(),
            y_label: "delay change (%)",
            caption: format!(
                "(agent − baseline) / baseline mean delay per episode; below zero the controller \
                 beats the scenario's own timings. Dots: evaluation episodes.{band_note}"
            ),
            series: figure_series(runs, |e| e.delay_change_pct, |_| true),
            empty_note: None,
            y_range: None,
        },
        Figure {
            id: "gamma",
            title: "Discount factor schedule".into(),
            y_label: "gamma",
            caption: "The discount factor in force when each episode completed: the oscillating \
                      rise that keeps the critic out of the divergent regime."
                .into(),
            series: figure_series(runs, |e| e.gamma, |_| true),
            empty_note: None,
            y_range: Some((0.0, 1.0)),
        },
        Figure {
            id: "actor_grad_norm",
            title: "Actor gradient norm (DDPG)".into(),
            y_label: "actor gradient norm",
            caption: format!(
                "Norm of the actor's gradient at the last update before each episode completed: \
                 the paper's convergence signal. Only algorithms with an actor appear.{band_note}"
            ),
            series: figure_series(
                runs,
                |e| e.actor_grad_norm,
                |s| s.mean.iter().any(|&(_, y)| y != 0.0),
            ),
            empty_note: Some("no algorithm in this report trains an actor"),
            y_range: None,
        },
    ]
}

/// Axis ranges that hold every point, padded, and never empty.
fn ranges(fig: &Figure) -> ((f64, f64), (f64, f64)) {
    let xs = fig.series.iter().flat_map(|s| s.mean.iter().map(|p| p.0));
    let (mut x0, mut x1) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
        (a.min(x), b.max(x))
    });
    if !x0.is_finite() {
        (x0, x1) = (0.0, 1.0);
    }
    if x1 <= x0 {
        x1 = x0 + 1.0;
    }
    if let Some(y) = fig.y_range {
        return ((x0, x1), y);
    }
    let ys = fig.series.iter().flat_map(|s| {
        s.mean
            .iter()
            .map(|p| p.1)
            .chain(s.band.iter().flat_map(|b| [b.1, b.2]))
    });
    let (y0, y1) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| {
        (a.min(y), b.max(y))
    });
    if !y0.is_finite() {
        return ((x0, x1), (0.0, 1.0));
    }
    let pad = ((y1 - y0) * 0.08)
        .max(y0.abs().max(y1.abs()) * 0.05)
        .max(1e-6);
    ((x0, x1), (y0 - pad, y1 + pad))
}

fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, fig: &Figure) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| anyhow!("drawing {}: {e:?}", fig.id);
    root.fill(&WHITE).map_err(err)?;
    let (plot_area, legend_area) = root.split_horizontally(SIZE.0 - LEGEND_WIDTH);
    let ((x0, x1), (y0, y1)) = ranges(fig);
    let mut chart = ChartBuilder::on(&plot_area)
        .caption(&fig.title, ("sans-serif", 24))
        .margin(12)
        .x_label_area_size(44)
        .y_label_area_size(80)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("episode")
        .y_desc(fig.y_label)
        .axis_desc_style(("sans-serif", 16))
        .label_style(("sans-serif", 13))
        // Episodes are whole numbers: ask for no more labels than there are episodes.
        .x_labels(((x1 - x0) as usize + 1).clamp(2, 12))
        .x_label_formatter(&|x| {
            if x.fract().abs() < 1e-9 {
                format!("{x:.0}")
            } else {
                format!("{x:.1}")
            }
        })
        .y_labels(8)
        .y_label_formatter(&|y| {
            let span = y1 - y0;
            if span < 0.01 {
                format!("{y:.5}")
            } else if span < 1.0 {
                format!("{y:.3}")
            } else {
                format!("{y:.1}")
            }
        })
        .light_line_style(WHITE)
        .bold_line_style(RGBColor(225, 225, 225))
        .draw()
        .map_err(err)?;

    for s in &fig.series {
        if !s.band.is_empty() {
            let mut pts: Vec<(f64, f64)> = s.band.iter().map(|b| (b.0, b.2)).collect();
            pts.extend(s.band.iter().rev().map(|b| (b.0, b.1)));
            chart
                .draw_series(std::iter::once(Polygon::new(
                    pts,
                    s.color.mix(0.18).filled(),
                )))
                .map_err(err)?;
        }
    }
    for s in &fig.series {
        chart
            .draw_series(LineSeries::new(
                s.mean.iter().copied(),
                s.color.stroke_width(2),
            ))
            .map_err(err)?;
        chart
            .draw_series(s.evals.iter().map(|&p| Circle::new(p, 4, s.color.filled())))
            .map_err(err)?;
    }
    if fig.series.is_empty() {
        if let Some(note) = fig.empty_note {
            plot_area
                .draw(&Text::new(
                    note,
                    (90, (SIZE.1 / 2) as i32),
                    ("sans-serif", 18)
                        .into_font()
                        .color(&RGBColor(110, 110, 110)),
                ))
                .map_err(err)?;
        }
    }

    // The legend, drawn beside the plot.
    let mut y = 70;
    legend_area
        .draw(&Text::new(
            "algorithm",
            (12, y - 26),
            ("sans-serif", 15).into_font().color(&BLACK),
        ))
        .map_err(err)?;
    for s in &fig.series {
        legend_area
            .draw(&PathElement::new(
                vec![(12, y), (42, y)],
                s.color.stroke_width(3),
            ))
            .map_err(err)?;
        legend_area
            .draw(&Text::new(
                s.label.as_str(),
                (50, y - 8),
                ("sans-serif", 14).into_font().color(&BLACK),
            ))
            .map_err(err)?;
        y += 26;
    }
    root.present().map_err(err)?;
    Ok(())
}

/// Draws every figure as `<id>.png` and `<id>.svg` under `out`.
pub fn draw_all(runs: &[Run], out: &Path) -> Result<Vec<Drawn>> {
    let mut drawn = Vec::new();
    for fig in figures(runs) {
        let png = out.join(format!("{}.png", fig.id));
        let svg = out.join(format!("{}.svg", fig.id));
        {
            let root = BitMapBackend::new(&png, SIZE).into_drawing_area();
            draw(&root, &fig).with_context(|| format!("writing {}", png.display()))?;
        }
        {
            let root = SVGBackend::new(&svg, SIZE).into_drawing_area();
            draw(&root, &fig).with_context(|| format!("writing {}", svg.display()))?;
        }
        drawn.push(Drawn {
            id: fig.id,
            title: fig.title,
            caption: fig.caption,
            png,
            svg,
        });
    }
    Ok(drawn)
}
