//! The actor and critic as candle tensor expressions with autograd.
//!
//! This is the reference the hand-written passes in `nets.rs` are checked
//! against (every gradient, in the tests), and the candle baseline that
//! `examples/bench_ddpg.rs` times. The phase adjustment is written as the
//! paper's fixed layer: a group sum through a P×J indicator matmul.

use candle_core::{DType, Device, Result, Tensor, Var};
use common::splits::actor::{FACTOR_MAX, FACTOR_MIN};
use common::splits::adjustment::MIN_SHARE;

use crate::algo::nets::{ActorNet, CriticNet, Param};

fn var(p: &Param, device: &Device) -> Result<Var> {
    Var::from_vec(p.data.clone(), p.shape.clone(), device)
}

/// The actor's parameters as candle variables.
pub struct CandleActor {
    pub vars: Vec<Var>,
    pub running_mean: Tensor,
    pub running_var: Tensor,
    n_leaky: usize,
    slope: f64,
    eps: f64,
    /// `[P, J]`: 1 where action p belongs to junction group j.
    indicator: Tensor,
    /// `[P]`: 0.8·C_g/d_p.
    gain: Tensor,
}

impl CandleActor {
    pub fn from_net(net: &ActorNet, device: &Device) -> Result<CandleActor> {
        let adj = &net.adjustment;
        let mut ind = vec![0.0f32; net.n_act * adj.n_groups];
        for (p, &g) in adj.groups.iter().enumerate() {
            ind[p * adj.n_groups + g] = 1.0;
        }
        Ok(CandleActor {
            vars: net
                .params
                .iter()
                .map(|p| var(p, device))
                .collect::<Result<_>>()?,
            running_mean: Tensor::from_slice(&net.running_mean, net.n_act, device)?,
            running_var: Tensor::from_slice(&net.running_var, net.n_act, device)?,
            n_leaky: net.n_leaky,
            slope: f64::from(net.leaky_slope),
            eps: f64::from(net.bn_eps),
            indicator: Tensor::from_vec(ind, (net.n_act, adj.n_groups), device)?,
            gain: Tensor::from_slice(&adj.gain, net.n_act, device)?,
        })
    }

    /// Ratios for a `[batch, n_det]` state tensor; `train` normalises with
    /// the batch's statistics.
    pub fn forward(&self, s: &Tensor, train: bool) -> Result<Tensor> {
        let mut x = s.clone();
        for i in 0..self.n_leaky {
            let h = x
                .matmul(self.vars[2 * i].as_tensor())?
                .broadcast_add(self.vars[2 * i + 1].as_tensor())?;
            x = candle_nn::ops::leaky_relu(&h, self.slope)?;
        }
        let (mean, var) = if train {
            let mean = x.mean_keepdim(0)?;
            let var = x.broadcast_sub(&mean)?.sqr()?.mean_keepdim(0)?;
            (mean, var)
        } else {
            (
                self.running_mean.unsqueeze(0)?,
                self.running_var.unsqueeze(0)?,
            )
        };
        let bn = 2 * self.n_leaky;
        let xhat = x
            .broadcast_sub(&mean)?
            .broadcast_div(&(var + self.eps)?.sqrt()?)?;
        let y = xhat
            .broadcast_mul(self.vars[bn].as_tensor())?
            .broadcast_add(self.vars[bn + 1].as_tensor())?;
        let z = y
            .matmul(self.vars[bn + 2].as_tensor())?
            .broadcast_add(self.vars[bn + 3].as_tensor())?;
        let a = z.relu()?.clamp(FACTOR_MIN, FACTOR_MAX)?;
        self.phase_adjust(&a)
    }

    /// ratio = 0.2 + gain ⊙ a / ((a·M)·Mᵀ), M the group indicator.
    pub fn phase_adjust(&self, a: &Tensor) -> Result<Tensor> {
        let sums = a
            .matmul(&self.indicator)?
            .matmul(&self.indicator.t()?.contiguous()?)?;
        (a.broadcast_mul(&self.gain)? / sums)? + MIN_SHARE
    }
}

/// The critic's parameters as candle variables.
pub struct CandleCritic {
    pub vars: Vec<Var>,
    slope: f64,
}

impl CandleCritic {
    pub fn from_net(net: &CriticNet, device: &Device) -> Result<CandleCritic> {
        Ok(CandleCritic {
            vars: net
                .params
                .iter()
                .map(|p| var(p, device))
                .collect::<Result<_>>()?,
            slope: f64::from(net.leaky_slope),
        })
    }

    pub fn forward(&self, s: &Tensor, a: &Tensor) -> Result<Tensor> {
        let mut x = Tensor::cat(&[s, a], 1)?;
        let n = self.vars.len() / 2;
        for i in 0..n {
            let h = x
                .matmul(self.vars[2 * i].as_tensor())?
                .broadcast_add(self.vars[2 * i + 1].as_tensor())?;
            x = if i + 1 < n {
                candle_nn::ops::leaky_relu(&h, self.slope)?
            } else {
                h
            };
        }
        Ok(x)
    }
}

/// Flattened gradient of each variable (zeros where the graph does not reach).
pub fn grads_of(loss: &Tensor, vars: &[Var]) -> Result<Vec<Vec<f32>>> {
    let store = loss.backward()?;
    vars.iter()
        .map(|v| match store.get(v.as_tensor()) {
            Some(g) => g.to_dtype(DType::F32)?.flatten_all()?.to_vec1(),
            None => Ok(vec![0.0; v.elem_count()]),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algo::nets::Mode;
    use common::splits::actor::{PolicyActor, FACTOR_MIN};
    use common::splits::adjustment::PhaseAdjustment;
    use common::splits::adjustment::{PhaseLayout, TlPhases};
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    pub(crate) fn layout() -> PhaseLayout {
        PhaseLayout {
            tls: vec![
                TlPhases {
                    tl_id: "j1".into(),
                    tl_index: 0,
                    durations: vec![15.0, 5.0, 70.0, 5.0],
                    controlled: vec![true, false, true, false],
                },
                TlPhases {
                    tl_id: "j2".into(),
                    tl_index: 1,
                    durations: vec![30.0, 3.0, 20.0, 3.0, 25.0, 3.0],
                    controlled: vec![true, false, true, false, true, false],
                },
            ],
        }
    }

    fn nets(rng: &mut ChaCha8Rng) -> (ActorNet, CriticNet) {
        let adj = PhaseAdjustment::from_layout(&layout()).unwrap();
        let actor = ActorNet::new(6, &[12, 9], adj, 0.01, 1e-5, 0.1, rng);
        let critic = CriticNet::new(6, 5, &[14, 8], 0.01, rng);
        (actor, critic)
    }

    fn random(rng: &mut ChaCha8Rng, n: usize) -> Vec<f32> {
        (0..n).map(|_| rng.gen_range(-1.0..1.0)).collect()
    }

    fn assert_close(got: &[Vec<f32>], want: &[Vec<f32>], what: &str) {
        for (i, (g, w)) in got.iter().zip(want).enumerate() {
            let scale = w.iter().fold(1e-3f32, |m, v| m.max(v.abs()));
            for (k, (a, b)) in g.iter().zip(w).enumerate() {
                assert!(
                    (a - b).abs() <= 1e-3 * scale,
                    "{what}: parameter {i} entry {k}: {a} vs {b}"
                );
            }
        }
    }

    #[test]
    fn critic_gradients_match_candle() {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let (_, critic) = nets(&mut rng);
        let b = 7;
        let (s, a, y) = (
            random(&mut rng, b * 6),
            random(&mut rng, b * 5),
            random(&mut rng, b * 6),
        );
        let tape = critic.forward(&s, &a, b);
        let dq: Vec<f32> = tape
            .q
            .iter()
            .zip(&y)
            .map(|(q, y)| 2.0 * (q - y) / (b * 6) as f32)
            .collect();
        // Through buffers left over from another step, as the learner
        // reuses them: every entry must be overwritten.
        let mut grads = crate::algo::nets::zero_grads(&critic.params);
        grads.iter_mut().flatten().for_each(|g| *g = 7.0);
        critic.backward(&tape, &dq, Some(&mut grads), false);

        let dev = Device::Cpu;
        let c = CandleCritic::from_net(&critic, &dev).unwrap();
        let st = Tensor::from_slice(&s, (b, 6), &dev).unwrap();
        let at = Tensor::from_slice(&a, (b, 5), &dev).unwrap();
        let yt = Tensor::from_slice(&y, (b, 6), &dev).unwrap();
        let q = c.forward(&st, &at).unwrap();
        let qv: Vec<f32> = q.flatten_all().unwrap().to_vec1().unwrap();
        for (x, z) in qv.iter().zip(&tape.q) {
            assert!((x - z).abs() < 1e-5);
        }
        let loss = (q - yt).unwrap().sqr().unwrap().mean_all().unwrap();
        let want = grads_of(&loss, &c.vars).unwrap();
        assert_close(&grads, &want, "critic");
    }

    #[test]
    fn actor_gradients_through_critic_match_candle() {
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        let (mut actor, critic) = nets(&mut rng);
        let b = 9;
        let s = random(&mut rng, b * 6);
        let dev = Device::Cpu;
        let ca = CandleActor::from_net(&actor, &dev).unwrap();
        let cc = CandleCritic::from_net(&critic, &dev).unwrap();

        let pi = actor.forward(&s, b, Mode::Train);
        let q = critic.forward(&s, &pi.ratios, b);
        let n_q = (b * 6) as f32;
        let da = critic.backward(&q, &vec![-1.0 / n_q; b * 6], None, true);
        let mut grads = crate::algo::nets::zero_grads(&actor.params);
        grads.iter_mut().flatten().for_each(|g| *g = -3.0);
        actor.backward(&pi, &da.unwrap(), &mut grads);

        let st = Tensor::from_slice(&s, (b, 6), &dev).unwrap();
        let ratios = ca.forward(&st, true).unwrap();
        let rv: Vec<f32> = ratios.flatten_all().unwrap().to_vec1().unwrap();
        for (x, z) in rv.iter().zip(&pi.ratios) {
            assert!((x - z).abs() < 1e-5, "forward {x} vs {z}");
        }
        let loss = cc
            .forward(&st, &ratios)
            .unwrap()
            .mean_all()
            .unwrap()
            .neg()
            .unwrap();
        let want = grads_of(&loss, &ca.vars).unwrap();
        assert_close(&grads, &want, "actor");
        // The gradient reaches the first layer through the phase adjustment.
        assert!(
            grads[0].iter().any(|g| g.abs() > 1e-7),
            "no gradient reached layer 0"
        );
    }

    #[test]
    fn factors_clipped_at_a_bound_get_a_gradient_back_inside() {
        // Every factor below 0.2 (the output bias far negative): the clip's
        // own derivative is 0 there, which would freeze the actor for good.
        // A loss that wants phase 0 of junction j1 longer must still move
        // its factor up; nothing may push phase 1's factor further down.
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        let (mut actor, _) = nets(&mut rng);
        let out_bias = actor.params.len() - 1;
        actor.params[out_bias]
            .data
            .iter_mut()
            .for_each(|b| *b = -5.0);
        let b = 7;
        let s = random(&mut rng, b * 6);
        let pi = actor.forward(&s, b, Mode::Train);
        assert!(
            pi.factors.iter().all(|&f| f == FACTOR_MIN),
            "{:?}",
            pi.factors
        );
        // Loss −Σ ratio_0: its gradient is −1 at ratio 0 of every row.
        let n_act = 5;
        let mut d_ratios = vec![0.0f32; b * n_act];
        for row in 0..b {
            d_ratios[row * n_act] = -1.0;
        }
        let mut grads = crate::algo::nets::zero_grads(&actor.params);
        actor.backward(&pi, &d_ratios, &mut grads);
        let db = &grads[out_bias];
        assert!(db[0] < 0.0, "a descent step raises factor 0: {db:?}");
        assert_eq!(
            db[1], 0.0,
            "factor 1 would only be pushed further below 0.2"
        );
        assert!(
            db[2..].iter().all(|&g| g == 0.0),
            "other junction untouched: {db:?}"
        );
        // Inside the range nothing changes: the candle comparison above.
    }

    #[test]
    fn eval_actor_matches_policy_actor() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let (mut actor, _) = nets(&mut rng);
        // Move the running statistics away from (0, 1) so that they matter.
        for _ in 0..5 {
            let s = random(&mut rng, 16 * 6);
            actor.forward(&s, 16, Mode::Train);
        }
        let dev = Device::Cpu;
        let ca = CandleActor::from_net(&actor, &dev).unwrap();
        let cfg = crate::algo::config::DdpgConfig::default();
        let mut ddpg = crate::algo::ddpg::Ddpg::new(6, &layout(), &cfg).unwrap();
        ddpg.set_actor_for_tests(actor.clone());
        let worker =
            PolicyActor::from_safetensors(&ddpg.actor_weights_safetensors(false), &layout())
                .unwrap();
        for _ in 0..20 {
            let s = random(&mut rng, 6);
            let want: Vec<f32> = ca
                .forward(&Tensor::from_slice(&s, (1, 6), &dev).unwrap(), false)
                .unwrap()
                .flatten_all()
                .unwrap()
                .to_vec1()
                .unwrap();
            let got = worker.act(&s, None);
            let own = ddpg.act(&s, None).unwrap();
            for ((g, w), o) in got.iter().zip(&want).zip(&own) {
                assert!(
                    (g - w).abs() < 1e-5 && (o - w).abs() < 1e-5,
                    "{got:?} vs {want:?}"
                );
            }
        }
    }

    #[test]
    fn phase_adjustment_keeps_every_cycle() {
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        let (actor, _) = nets(&mut rng);
        let l = layout();
        let durations = l.controlled_durations();
        let groups = l.action_groups();
        let b = 4;
        let factors: Vec<f32> = (0..b * 5).map(|_| rng.gen_range(0.2..3.0)).collect();
        let (_, ratios) = actor.adjust(&factors, b);
        for row in ratios.chunks_exact(5) {
            let mut cycle = [0.0f64; 2];
            let mut own = [0.0f64; 2];
            for p in 0..5 {
                cycle[groups[p]] += f64::from(row[p]) * durations[p];
                own[groups[p]] += durations[p];
                assert!(f64::from(row[p]) >= 0.2 - 1e-6, "phase below 20 %");
            }
            for g in 0..2 {
                assert!((cycle[g] - own[g]).abs() < 1e-3, "{cycle:?} vs {own:?}");
            }
        }
        // Candle's indicator-matmul layer computes the same ratios.
        let dev = Device::Cpu;
        let ca = CandleActor::from_net(&actor, &dev).unwrap();
        let got: Vec<f32> = ca
            .phase_adjust(&Tensor::from_slice(&factors, (b, 5), &dev).unwrap())
            .unwrap()
            .flatten_all()
            .unwrap()
            .to_vec1()
            .unwrap();
        for (g, w) in got.iter().zip(&ratios) {
            assert!((g - w).abs() < 1e-5);
        }
    }
}
