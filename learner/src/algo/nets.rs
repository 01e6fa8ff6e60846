//! The actor and critic networks with hand-written forward and backward passes
//! on row-major f32 buffers.
//!
//! Why not candle's autograd: on a single core, candle's backward through a
//! paper-sized critic (131→408→204→29) ran at under a quarter of PyTorch's
//! speed, mostly in transposed, non-contiguous matmuls and per-op
//! allocation. These networks are a handful of dense layers, so their
//! gradients are short to write and cheap to check: `autograd.rs` builds the
//! same networks as candle tensor expressions and the tests compare every
//! gradient. The matmuls go through `gemm` (candle's own CPU kernel) with
//! strides, so transposes cost nothing.
//!
//! Layouts: activations are `[batch, width]`, weights `[in, out]`.

use common::splits::actor::{self, FACTOR_MAX, FACTOR_MIN};
use common::splits::adjustment::PhaseAdjustment;
use common::splits::adjustment::MIN_SHARE;
use rand::Rng;
use rand_distr::{Distribution, Normal};

/// One named parameter tensor.
#[derive(Debug, Clone, PartialEq)]
pub struct Param {
    /// Name in checkpoints and in the actor's safetensors (see `common::splits::actor`).
    pub name: String,
    pub shape: Vec<usize>,
    pub data: Vec<f32>,
}

impl Param {
    fn zeros(name: String, shape: Vec<usize>) -> Param {
        let n = shape.iter().product();
        Param {
            name,
            shape,
            data: vec![0.0; n],
        }
    }

    fn filled(name: String, shape: Vec<usize>, v: f32) -> Param {
        let mut p = Param::zeros(name, shape);
        p.data.iter_mut().for_each(|x| *x = v);
        p
    }

    /// He initialisation for a `[fan_in, out]` weight: N(0, 2/fan_in), which
    /// keeps activation variance steady through (leaky) ReLU layers.
    fn he<R: Rng>(name: String, fan_in: usize, fan_out: usize, rng: &mut R) -> Param {
        let normal = Normal::new(0.0f32, (2.0 / fan_in as f32).sqrt()).expect("positive std");
        Param {
            name,
            shape: vec![fan_in, fan_out],
            data: (0..fan_in * fan_out).map(|_| normal.sample(rng)).collect(),
        }
    }
}

/// c (+)= op(a)·op(b) with c `[m, n]`, op(a) `[m, k]`, op(b) `[k, n]`, all
/// row-major; `ta` reads `a` as stored `[k, m]`, `tb` reads `b` as `[n, k]`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn matmul(
    c: &mut [f32],
    a: &[f32],
    ta: bool,
    b: &[f32],
    tb: bool,
    m: usize,
    k: usize,
    n: usize,
    accumulate: bool,
) {
    assert!(c.len() >= m * n && a.len() >= m * k && b.len() >= k * n);
    if m == 0 || n == 0 {
        return;
    }
    let (a_rs, a_cs) = if ta { (1, m as isize) } else { (k as isize, 1) };
    let (b_rs, b_cs) = if tb { (1, k as isize) } else { (n as isize, 1) };
    // SAFETY: the assert above keeps every index gemm computes from these
    // shapes and strides inside the three slices; `c` does not alias `a`/`b`.
    unsafe {
        gemm::gemm(
            m,
            n,
            k,
            c.as_mut_ptr(),
            1,
            n as isize,
            accumulate,
            a.as_ptr(),
            a_cs,
            a_rs,
            b.as_ptr(),
            b_cs,
            b_rs,
            1.0f32,
            1.0f32,
            false,
            false,
            false,
            gemm::Parallelism::None,
        );
    }
}

/// y = x·w + b for `batch` rows.
fn dense_forward(x: &[f32], w: &Param, b: &Param, batch: usize) -> Vec<f32> {
    let (n_in, n_out) = (w.shape[0], w.shape[1]);
    let mut y = Vec::with_capacity(batch * n_out);
    for _ in 0..batch {
        y.extend_from_slice(&b.data);
    }
    matmul(&mut y, x, false, &w.data, false, batch, n_in, n_out, true);
    y
}

/// Gradients of a dense layer: dW = xᵀ·dy, db = Σ_rows dy, and dx = dy·wᵀ
/// when the layer below needs it.
fn dense_backward(
    x: &[f32],
    w: &Param,
    dy: &[f32],
    batch: usize,
    grads: Option<(&mut [f32], &mut [f32])>,
    want_dx: bool,
) -> Option<Vec<f32>> {
    let (n_in, n_out) = (w.shape[0], w.shape[1]);
    if let Some((dw, db)) = grads {
        matmul(dw, x, true, dy, false, n_in, batch, n_out, false);
        db.iter_mut().for_each(|v| *v = 0.0);
        for row in dy.chunks_exact(n_out) {
            for (d, g) in db.iter_mut().zip(row) {
                *d += g;
            }
        }
    }
    want_dx.then(|| {
        let mut dx = vec![0.0; batch * n_in];
        matmul(&mut dx, dy, false, &w.data, true, batch, n_out, n_in, false);
        dx
    })
}

fn leaky(h: &[f32], slope: f32) -> Vec<f32> {
    h.iter()
        .map(|&v| if v > 0.0 { v } else { v * slope })
        .collect()
}

fn leaky_backward(h: &[f32], dy: &mut [f32], slope: f32) {
    // A select rather than a branch: the signs are random, so a branch
    // mispredicts half the time, and the select vectorises.
    for (d, &v) in dy.iter_mut().zip(h) {
        *d *= if v > 0.0 { 1.0 } else { slope };
    }
}

/// Whether batch normalisation uses the batch's statistics (and updates its
/// running ones) or the running statistics.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    Train,
    Eval,
}

/// The gradient at a factor's pre-activation `z` (ReLU then clip to
/// [0.2, 3.0]) given the loss gradient `da` at the factor. Inside the range
/// it passes unchanged. At a bound, the clip's own derivative is 0, and a
/// factor pushed there for every state would never move again: the actor
/// collapses to a constant split (seen on network-a after a few hundred
/// episodes, every factor at 0.2). So at a bound the gradient passes when a
/// descent step moves the factor back inside, and is 0 when it would push
/// it further out (the bounded-action rule of Hausknecht & Stone's
/// "inverting gradients", in its simplest form).
#[inline]
fn clipped_factor_grad(z: f32, da: f32) -> f32 {
    let inside = z > FACTOR_MIN && z < FACTOR_MAX;
    // A descent step changes z by −lr·da.
    let back_inside = (z <= FACTOR_MIN && da < 0.0) || (z >= FACTOR_MAX && da > 0.0);
    if inside || back_inside {
        da
    } else {
        0.0
    }
}

/// The actor π: Leaky-ReLU dense layers → batch normalisation → dense + ReLU
/// → clip [0.2, 3.0] → phase adjustment. Exploration noise is not part of
/// the training graph (the critic learns from the stored, noisy actions).
#[derive(Debug, Clone, PartialEq)]
pub struct ActorNet {
    /// `hidden.{i}.w/b` for each Leaky-ReLU layer (the last has n_act units),
    /// then `bn.gamma`, `bn.beta`, `out.w`, `out.b`.
    pub params: Vec<Param>,
    /// Batch normalisation running mean; not trained, but soft-updated into
    /// the target actor and shipped to the workers.
    pub running_mean: Vec<f32>,
    /// Batch normalisation running (unbiased) variance.
    pub running_var: Vec<f32>,
    pub n_det: usize,
    pub n_act: usize,
    /// Number of Leaky-ReLU layers.
    pub n_leaky: usize,
    pub leaky_slope: f32,
    pub bn_eps: f32,
    pub bn_momentum: f32,
    pub adjustment: PhaseAdjustment,
}

/// What the actor's backward pass needs from its forward pass.
#[derive(Debug, Clone)]
pub struct ActorTape {
    pub batch: usize,
    /// Input of each Leaky-ReLU layer (xs[0] is the state batch) and, last,
    /// the input of batch normalisation.
    xs: Vec<Vec<f32>>,
    /// Pre-activation of each Leaky-ReLU layer.
    hs: Vec<Vec<f32>>,
    xhat: Vec<f32>,
    /// 1/√(var+eps) per feature (batch statistics in training mode).
    inv_std: Vec<f32>,
    bn_out: Vec<f32>,
    /// Pre-activation of the dense layer after batch normalisation.
    z: Vec<f32>,
    /// Clipped factors in [0.2, 3.0].
    pub factors: Vec<f32>,
    /// Σ of factors per junction group, `[batch, n_groups]`.
    sums: Vec<f32>,
    /// The actor's output: duration ratios.
    pub ratios: Vec<f32>,
}

impl ActorNet {
    #[allow(clippy::too_many_arguments)]
    pub fn new<R: Rng>(
        n_det: usize,
        hidden: &[usize],
        adjustment: PhaseAdjustment,
        leaky_slope: f32,
        bn_eps: f32,
        bn_momentum: f32,
        rng: &mut R,
    ) -> ActorNet {
        let n_act = adjustment.n_actions();
        let mut params = Vec::new();
        let mut fan_in = n_det;
        let widths: Vec<usize> = hidden.iter().copied().chain([n_act]).collect();
        for (i, &w) in widths.iter().enumerate() {
            params.push(Param::he(actor::hidden_weight_name(i), fan_in, w, rng));
            params.push(Param::zeros(actor::hidden_bias_name(i), vec![w]));
            fan_in = w;
        }
        params.push(Param::filled(actor::BN_GAMMA.into(), vec![n_act], 1.0));
        params.push(Param::zeros(actor::BN_BETA.into(), vec![n_act]));
        // The last layer starts small (as in DDPG's own set-up) and its bias at
        // the factors that keep every phase at its own duration
        // (a_p ∝ d_p, averaging 1 per junction, inside the clip range): a fresh
        // actor drives the scenario's own timings, and learning moves away
        // from them only where the critic finds something better. Starting at
        // equal factors instead would mean equal splits, which wrecks
        // carefully timed programs before anything is learned.
        let mut out = Param::he(actor::OUT_WEIGHT.into(), n_act, n_act, rng);
        out.data.iter_mut().for_each(|w| *w *= 0.1);
        params.push(out);
        let mut per_group = vec![0usize; adjustment.n_groups];
        for &g in &adjustment.groups {
            per_group[g] += 1;
        }
        let mut bias = Param::zeros(actor::OUT_BIAS.into(), vec![n_act]);
        for (b, (&g, &gain)) in bias
            .data
            .iter_mut()
            .zip(adjustment.groups.iter().zip(&adjustment.gain))
        {
            // gain_p = 0.8·C_g/d_p, so d_p·n_g/C_g = 0.8·n_g/gain_p.
            *b = (0.8 * per_group[g] as f32 / gain).clamp(0.25, 2.9);
        }
        params.push(bias);
        ActorNet {
            params,
            running_mean: vec![0.0; n_act],
            running_var: vec![1.0; n_act],
            n_det,
            n_act,
            n_leaky: widths.len(),
            leaky_slope,
            bn_eps,
            bn_momentum,
            adjustment,
        }
    }

    fn bn_index(&self) -> usize {
        2 * self.n_leaky
    }

    /// Forward pass over `batch` states. Training mode normalises with the
    /// batch's statistics and moves the running statistics toward them.
    pub fn forward(&mut self, states: &[f32], batch: usize, mode: Mode) -> ActorTape {
        let tape = self.forward_with(states, batch, mode);
        if mode == Mode::Train {
            let (mean, var) = batch_stats(&tape.xs[self.n_leaky], batch, self.n_act);
            let m = self.bn_momentum;
            let unbias = batch as f32 / (batch as f32 - 1.0).max(1.0);
            for j in 0..self.n_act {
                self.running_mean[j] = (1.0 - m) * self.running_mean[j] + m * mean[j];
                self.running_var[j] = (1.0 - m) * self.running_var[j] + m * var[j] * unbias;
            }
        }
        tape
    }

    /// Forward pass that leaves the running statistics alone.
    pub fn forward_with(&self, states: &[f32], batch: usize, mode: Mode) -> ActorTape {
        let n_act = self.n_act;
        let mut xs = vec![states.to_vec()];
        let mut hs = Vec::with_capacity(self.n_leaky);
        for i in 0..self.n_leaky {
            let h = dense_forward(
                xs.last().expect("input"),
                &self.params[2 * i],
                &self.params[2 * i + 1],
                batch,
            );
            xs.push(leaky(&h, self.leaky_slope));
            hs.push(h);
        }
        let x = xs.last().expect("bn input");
        let (mean, var) = match mode {
            Mode::Train => batch_stats(x, batch, n_act),
            Mode::Eval => (self.running_mean.clone(), self.running_var.clone()),
        };
        let inv_std: Vec<f32> = var.iter().map(|v| 1.0 / (v + self.bn_eps).sqrt()).collect();
        let gamma = &self.params[self.bn_index()].data;
        let beta = &self.params[self.bn_index() + 1].data;
        let mut xhat = vec![0.0; batch * n_act];
        let mut bn_out = vec![0.0; batch * n_act];
        for ((xh, y), x) in xhat
            .chunks_exact_mut(n_act)
            .zip(bn_out.chunks_exact_mut(n_act))
            .zip(x.chunks_exact(n_act))
        {
            for j in 0..n_act {
                xh[j] = (x[j] - mean[j]) * inv_std[j];
                y[j] = xh[j] * gamma[j] + beta[j];
            }
        }
        let z = dense_forward(
            &bn_out,
            &self.params[self.bn_index() + 2],
            &self.params[self.bn_index() + 3],
            batch,
        );
        let factors: Vec<f32> = z
            .iter()
            .map(|v| v.max(0.0).clamp(FACTOR_MIN, FACTOR_MAX))
            .collect();
        let (sums, ratios) = self.adjust(&factors, batch);
        ActorTape {
            batch,
            xs,
            hs,
            xhat,
            inv_std,
            bn_out,
            z,
            factors,
            sums,
            ratios,
        }
    }

    /// The phase adjustment layer: ratio_p = 0.2 + gain_p·a_p / Σ_{q∈g(p)} a_q.
    pub fn adjust(&self, factors: &[f32], batch: usize) -> (Vec<f32>, Vec<f32>) {
        let adj = &self.adjustment;
        let mut sums = vec![0.0f32; batch * adj.n_groups];
        let mut ratios = vec![0.0f32; batch * self.n_act];
        for row in 0..batch {
            let a = &factors[row * self.n_act..(row + 1) * self.n_act];
            let s = &mut sums[row * adj.n_groups..(row + 1) * adj.n_groups];
            for (v, &g) in a.iter().zip(&adj.groups) {
                s[g] += v;
            }
            for (p, r) in ratios[row * self.n_act..(row + 1) * self.n_act]
                .iter_mut()
                .enumerate()
            {
                *r = MIN_SHARE as f32 + adj.gain[p] * a[p] / s[adj.groups[p]];
            }
        }
        (sums, ratios)
    }

    /// Moves this (target) actor toward `online` by `tau`: every parameter
    /// and the running statistics too, so that the target normalises like
    /// the actor it trails.
    pub fn soft_update(&mut self, online: &ActorNet, tau: f32) {
        soft_update_params(&mut self.params, &online.params, tau);
        soft_update(&mut self.running_mean, &online.running_mean, tau);
        soft_update(&mut self.running_var, &online.running_var, tau);
    }

    /// Gradients of every parameter, in `params` order, from the gradient of
    /// the loss with respect to the ratios, written into `grads`: one buffer
    /// per parameter, sized like it (see `zero_grads`), whose contents are
    /// overwritten, so a learner reuses them across updates instead of
    /// allocating and zeroing half a megabyte per step at Network C size.
    pub fn backward(&self, tape: &ActorTape, d_ratios: &[f32], grads: &mut [Vec<f32>]) {
        let (batch, n_act) = (tape.batch, self.n_act);
        let adj = &self.adjustment;
        // Only batch normalisation's gradients accumulate; the dense layers'
        // are written whole.
        let bn = self.bn_index();
        grads[bn].iter_mut().for_each(|v| *v = 0.0);
        grads[bn + 1].iter_mut().for_each(|v| *v = 0.0);

        // Phase adjustment: ∂r_q/∂a_p = gain_q·(δ_pq/S − a_q/S²) within a group.
        let mut dz = vec![0.0f32; batch * n_act];
        let mut t = vec![0.0f32; adj.n_groups];
        for row in 0..batch {
            let off = row * n_act;
            let s = &tape.sums[row * adj.n_groups..(row + 1) * adj.n_groups];
            t.iter_mut().for_each(|v| *v = 0.0);
            for p in 0..n_act {
                t[adj.groups[p]] += d_ratios[off + p] * adj.gain[p] * tape.factors[off + p];
            }
            for p in 0..n_act {
                let g = adj.groups[p];
                let da = d_ratios[off + p] * adj.gain[p] / s[g] - t[g] / (s[g] * s[g]);
                dz[off + p] = clipped_factor_grad(tape.z[off + p], da);
            }
        }

        let (head, tail) = grads.split_at_mut(bn + 2);
        let (dw, db) = tail.split_at_mut(1);
        let d_bn_out = dense_backward(
            &tape.bn_out,
            &self.params[bn + 2],
            &dz,
            batch,
            Some((&mut dw[0], &mut db[0])),
            true,
        )
        .expect("dx requested");

        // Batch normalisation (training mode: statistics depend on the batch).
        let gamma = &self.params[bn].data;
        let (hidden_grads, dgamma_beta) = head.split_at_mut(bn);
        let mut sum_dxhat = vec![0.0f32; n_act];
        let mut sum_dxhat_xhat = vec![0.0f32; n_act];
        for (d, xh) in d_bn_out
            .chunks_exact(n_act)
            .zip(tape.xhat.chunks_exact(n_act))
        {
            for j in 0..n_act {
                dgamma_beta[0][j] += d[j] * xh[j];
                dgamma_beta[1][j] += d[j];
                let dxh = d[j] * gamma[j];
                sum_dxhat[j] += dxh;
                sum_dxhat_xhat[j] += dxh * xh[j];
            }
        }
        let bf = batch as f32;
        let mut dx = vec![0.0f32; batch * n_act];
        for ((out, d), xh) in dx
            .chunks_exact_mut(n_act)
            .zip(d_bn_out.chunks_exact(n_act))
            .zip(tape.xhat.chunks_exact(n_act))
        {
            for j in 0..n_act {
                out[j] = tape.inv_std[j] / bf
                    * (bf * d[j] * gamma[j] - sum_dxhat[j] - xh[j] * sum_dxhat_xhat[j]);
            }
        }

        for i in (0..self.n_leaky).rev() {
            leaky_backward(&tape.hs[i], &mut dx, self.leaky_slope);
            let (w, b) = hidden_grads[2 * i..2 * i + 2].split_at_mut(1);
            let next = dense_backward(
                &tape.xs[i],
                &self.params[2 * i],
                &dx,
                batch,
                Some((&mut w[0], &mut b[0])),
                i > 0,
            );
            if let Some(n) = next {
                dx = n;
            }
        }
    }
}

/// One zeroed gradient buffer per parameter, in `params` order.
pub fn zero_grads(params: &[Param]) -> Vec<Vec<f32>> {
    params.iter().map(|p| vec![0.0; p.data.len()]).collect()
}

/// θ' ← τθ + (1−τ)θ' over one buffer.
fn soft_update(target: &mut [f32], online: &[f32], tau: f32) {
    for (t, o) in target.iter_mut().zip(online) {
        *t = tau * o + (1.0 - tau) * *t;
    }
}

/// θ' ← τθ + (1−τ)θ' over every parameter, in `params` order.
fn soft_update_params(target: &mut [Param], online: &[Param], tau: f32) {
    for (t, o) in target.iter_mut().zip(online) {
        soft_update(&mut t.data, &o.data, tau);
    }
}

/// Per-feature mean and biased variance of a `[batch, n]` array.
fn batch_stats(x: &[f32], batch: usize, n: usize) -> (Vec<f32>, Vec<f32>) {
    let mut mean = vec![0.0f32; n];
    for row in x.chunks_exact(n) {
        for (m, v) in mean.iter_mut().zip(row) {
            *m += v;
        }
    }
    mean.iter_mut().for_each(|m| *m /= batch as f32);
    let mut var = vec![0.0f32; n];
    for row in x.chunks_exact(n) {
        for ((s, v), m) in var.iter_mut().zip(row).zip(&mean) {
            *s += (v - m) * (v - m);
        }
    }
    var.iter_mut().for_each(|s| *s /= batch as f32);
    (mean, var)
}

/// The critic Q: state ⊕ action → Leaky-ReLU dense layers → linear layer with
/// one output per detector (vector Q, one per disaggregated reward).
#[derive(Debug, Clone, PartialEq)]
pub struct CriticNet {
    /// `layer.{i}.w/b`; the last layer is linear.
    pub params: Vec<Param>,
    pub n_det: usize,
    pub n_act: usize,
    pub leaky_slope: f32,
}

/// What the critic's backward pass needs from its forward pass.
#[derive(Debug, Clone)]
pub struct CriticTape {
    pub batch: usize,
    xs: Vec<Vec<f32>>,
    hs: Vec<Vec<f32>>,
    /// Q values, `[batch, n_det]`.
    pub q: Vec<f32>,
}

impl CriticNet {
    pub fn new<R: Rng>(
        n_det: usize,
        n_act: usize,
        hidden: &[usize],
        leaky_slope: f32,
        rng: &mut R,
    ) -> CriticNet {
        let mut params = Vec::new();
        let mut fan_in = n_det + n_act;
        for (i, &w) in hidden.iter().chain([&n_det]).enumerate() {
            params.push(Param::he(format!("layer.{i}.w"), fan_in, w, rng));
            params.push(Param::zeros(format!("layer.{i}.b"), vec![w]));
            fan_in = w;
        }
        CriticNet {
            params,
            n_det,
            n_act,
            leaky_slope,
        }
    }

    fn n_layers(&self) -> usize {
        self.params.len() / 2
    }

    /// Moves this (target) critic toward `online` by `tau`.
    pub fn soft_update(&mut self, online: &CriticNet, tau: f32) {
        soft_update_params(&mut self.params, &online.params, tau);
    }

    pub fn forward(&self, states: &[f32], actions: &[f32], batch: usize) -> CriticTape {
        let mut x = Vec::with_capacity(batch * (self.n_det + self.n_act));
        for (s, a) in states
            .chunks_exact(self.n_det)
            .zip(actions.chunks_exact(self.n_act))
        {
            x.extend_from_slice(s);
            x.extend_from_slice(a);
        }
        let mut xs = vec![x];
        let mut hs = Vec::new();
        let last = self.n_layers() - 1;
        for i in 0..=last {
            let h = dense_forward(
                xs.last().expect("input"),
                &self.params[2 * i],
                &self.params[2 * i + 1],
                batch,
            );
            if i < last {
                xs.push(leaky(&h, self.leaky_slope));
            }
            hs.push(h);
        }
        let q = hs.pop().expect("output layer");
        CriticTape { batch, xs, hs, q }
    }

    /// Backward from dL/dQ: the parameter gradients into `grads` when given
    /// (buffers as for the actor, overwritten whole), and dL/d(action),
    /// `[batch, n_act]`, which the actor update follows, when asked.
    pub fn backward(
        &self,
        tape: &CriticTape,
        dq: &[f32],
        mut grads: Option<&mut [Vec<f32>]>,
        want_d_action: bool,
    ) -> Option<Vec<f32>> {
        let mut d = dq.to_vec();
        let last = self.n_layers() - 1;
        let mut d_input = None;
        for i in (0..=last).rev() {
            if i < last {
                leaky_backward(&tape.hs[i], &mut d, self.leaky_slope);
            }
            let g = grads.as_mut().map(|g| {
                let (w, b) = g[2 * i..2 * i + 2].split_at_mut(1);
                (&mut w[0][..], &mut b[0][..])
            });
            let want_dx = i > 0 || want_d_action;
            let dx = dense_backward(&tape.xs[i], &self.params[2 * i], &d, tape.batch, g, want_dx);
            match dx {
                Some(dx) if i > 0 => d = dx,
                other => d_input = other,
            }
        }
        let width = self.n_det + self.n_act;
        d_input.map(|d| {
            d.chunks_exact(width)
                .flat_map(|row| row[self.n_det..].iter().copied())
                .collect()
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matmul_transposes() {
        // a = [[1,2],[3,4]], b = [[5,6],[7,8]]
        let a = [1.0, 2.0, 3.0, 4.0];
        let b = [5.0, 6.0, 7.0, 8.0];
        let mut c = [0.0; 4];
        matmul(&mut c, &a, false, &b, false, 2, 2, 2, false);
        assert_eq!(c, [19.0, 22.0, 43.0, 50.0]);
        matmul(&mut c, &a, true, &b, false, 2, 2, 2, false);
        assert_eq!(c, [26.0, 30.0, 38.0, 44.0]);
        matmul(&mut c, &a, false, &b, true, 2, 2, 2, false);
        assert_eq!(c, [17.0, 23.0, 39.0, 53.0]);
        matmul(&mut c, &a, false, &b, true, 2, 2, 2, true);
        assert_eq!(c, [34.0, 46.0, 78.0, 106.0]);
        // Non-square: [1×3]·[3×2]
        let mut c2 = [0.0; 2];
        matmul(
            &mut c2,
            &[1.0, 2.0, 3.0],
            false,
            &[1.0, 0.0, 0.0, 1.0, 1.0, 1.0],
            false,
            1,
            3,
            2,
            false,
        );
        assert_eq!(c2, [4.0, 5.0]);
    }
}
