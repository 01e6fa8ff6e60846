//! DDPG update throughput: one update = target y, critic step, actor step,
//! soft target updates, on a batch of 64, single-threaded.
//!
//! Times greenwave's update at network-a's size (8 detectors, 2 phases in one
//! junction) and at the paper's Network C size (29 detectors, 102 phases in
//! 30 junctions), and, for comparison, the gradient computation alone written
//! with candle's autograd. When `scripts/bench/run-torch-reference` has run,
//! prints the ratio against PyTorch on the same architecture.
//!
//!     cargo run --release -p greenwave-learner --example bench_ddpg [seconds] [--no-candle]
//!
//! `--no-candle` skips the candle comparison (for profiling greenwave's update).

use std::time::{Duration, Instant};

use candle_core::{Device, Tensor};
use common::splits::adjustment::{PhaseLayout, TlPhases};
use learner::algo::autograd::{grads_of, CandleActor, CandleCritic};
use learner::algo::config::DdpgConfig;
use learner::algo::ddpg::Ddpg;
use learner::algo::replay::{ReplayBuffer, Transition};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// One junction per group of green durations, each green followed by a 3 s
/// yellow that is not controlled.
fn layout(groups: &[Vec<f64>]) -> PhaseLayout {
    PhaseLayout {
        tls: groups
            .iter()
            .enumerate()
            .map(|(i, g)| TlPhases {
                tl_id: format!("j{i}"),
                tl_index: i,
                durations: g.iter().flat_map(|d| [*d, 3.0]).collect(),
                controlled: g.iter().flat_map(|_| [true, false]).collect(),
            })
            .collect(),
    }
}

fn sizes() -> Vec<(&'static str, usize, PhaseLayout)> {
    let mut c = vec![vec![20.0, 30.0, 25.0, 15.0]; 12];
    c.extend(vec![vec![30.0, 20.0, 40.0]; 18]);
    vec![
        ("network-a", 8, layout(&[vec![15.0, 70.0]])),
        ("network-c", 29, layout(&c)),
    ]
}

fn buffer(n_det: usize, n_act: usize, rng: &mut ChaCha8Rng) -> ReplayBuffer {
    let mut r = ReplayBuffer::new(n_det, n_act, 4096);
    for k in 0..4096 {
        let mut v = |n: usize, lo: f32| (0..n).map(|_| lo + rng.gen::<f32>()).collect::<Vec<_>>();
        r.push(&Transition {
            state: v(n_det, 0.0),
            action: v(n_act, 0.5),
            reward: v(n_det, -0.5),
            next_state: v(n_det, 0.0),
            done: k % 30 == 29,
        })
        .expect("dimensions match");
    }
    r
}

fn rate(seconds: f64, mut step: impl FnMut()) -> f64 {
    for _ in 0..20 {
        step();
    }
    let (start, mut n) = (Instant::now(), 0u64);
    while start.elapsed() < Duration::from_secs_f64(seconds) {
        step();
        n += 1;
    }
    n as f64 / start.elapsed().as_secs_f64()
}

/// Gradients only (critic loss and actor loss, both backward passes), no
/// optimiser: a lower bound on what a candle-autograd update would cost.
fn candle_grads_rate(ddpg: &Ddpg, buf: &ReplayBuffer, seconds: f64) -> candle_core::Result<f64> {
    let dev = Device::Cpu;
    let actor = CandleActor::from_net(ddpg.actor(), &dev)?;
    let critic = CandleCritic::from_net(ddpg.critic(), &dev)?;
    let (nd, na) = (ddpg.n_det(), ddpg.n_act());
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let mut failed = None;
    let r = rate(seconds, || {
        let b = buf.sample(64, &mut rng);
        let run = || -> candle_core::Result<()> {
            let s = Tensor::from_slice(&b.states, (64, nd), &dev)?;
            let a = Tensor::from_slice(&b.actions, (64, na), &dev)?;
            let r = Tensor::from_slice(&b.rewards, (64, nd), &dev)?;
            let s2 = Tensor::from_slice(&b.next_states, (64, nd), &dev)?;
            let y = (r + (critic.forward(&s2, &actor.forward(&s2, false)?)? * 0.9)?)?.detach();
            let q_loss = (critic.forward(&s, &a)? - y)?.sqr()?.mean_all()?;
            grads_of(&q_loss, &critic.vars)?;
            let a_loss = critic
                .forward(&s, &actor.forward(&s, true)?)?
                .mean_all()?
                .neg()?;
            grads_of(&a_loss, &actor.vars)?;
            Ok(())
        };
        if let Err(e) = run() {
            failed = Some(e);
        }
    });
    failed.map_or(Ok(r), Err)
}

fn torch_reference() -> Option<serde_json::Value> {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../.cache/bench/torch_ddpg.json"
    );
    serde_json::from_str(&std::fs::read_to_string(path).ok()?).ok()
}

fn main() -> anyhow::Result<()> {
    // candle's CPU kernels size their thread pool from this variable; the
    // comparison is one core against one core.
    std::env::set_var("RAYON_NUM_THREADS", "1");
    let seconds: f64 = std::env::args()
        .nth(1)
        .map(|s| s.parse())
        .transpose()?
        .unwrap_or(3.0);
    let no_candle = std::env::args().any(|a| a == "--no-candle");
    let torch = torch_reference();
    if torch.is_none() {
        println!("(no PyTorch reference: run scripts/bench/run-torch-reference for ratios)");
    }
    let cfg = DdpgConfig::default();
    for (name, n_det, layout) in sizes() {
        let mut ddpg = Ddpg::new(n_det, &layout, &cfg)?;
        let n_act = ddpg.n_act();
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let buf = buffer(n_det, n_act, &mut rng);
        let mut failed = None;
        let ours = rate(seconds, || {
            let batch = buf.sample(64, &mut rng);
            if let Err(e) = ddpg.update(&batch, 0.9) {
                failed = Some(e);
            }
        });
        if let Some(e) = failed {
            return Err(e.into());
        }
        let candle = if no_candle {
            None
        } else {
            Some(candle_grads_rate(&ddpg, &buf, seconds)?)
        };
        let widths = (
            cfg.actor_widths(n_det, n_act),
            cfg.critic_widths(n_det, n_act),
        );
        println!(
            "{name} ({n_det} detectors, {n_act} phases; actor hidden {:?}, critic hidden {:?}):",
            widths.0, widths.1
        );
        println!("  greenwave update           {ours:9.1} updates/s");
        if let Some(candle) = candle {
            println!(
                "  candle autograd, grads only {candle:8.1} /s  (greenwave ×{:.2})",
                ours / candle
            );
        }
        if let Some(t) = torch
            .as_ref()
            .and_then(|t| t[name]["updates_per_s"].as_f64())
        {
            println!(
                "  pytorch update             {t:9.1} updates/s  (greenwave ×{:.2})",
                ours / t
            );
        }
    }
    Ok(())
}
