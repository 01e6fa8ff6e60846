//! Adam (Kingma & Ba) without weight decay, with its state in the open.
//!
//! candle-nn's AdamW keeps its moments private and decays weights by 0.01 by
//! default; a learner that resumes exactly needs m, v and the step count in
//! its checkpoint, and the paper's DDPG has no weight decay.

/// Adam's hyperparameters and per-parameter moments.
#[derive(Debug, Clone, PartialEq)]
pub struct Adam {
    pub lr: f64,
    pub beta1: f64,
    pub beta2: f64,
    pub eps: f64,
    /// Steps taken; the bias corrections depend on it.
    pub step: u64,
    /// First moments, one buffer per parameter tensor.
    pub m: Vec<Vec<f32>>,
    /// Second moments, one buffer per parameter tensor.
    pub v: Vec<Vec<f32>>,
}

impl Adam {
    /// Adam for parameter tensors of the given sizes, with the usual
    /// β1 = 0.9, β2 = 0.999, ε = 1e-8.
    pub fn new(lr: f64, sizes: &[usize]) -> Adam {
        Adam {
            lr,
            beta1: 0.9,
            beta2: 0.999,
            eps: 1e-8,
            step: 0,
            m: sizes.iter().map(|&n| vec![0.0; n]).collect(),
            v: sizes.iter().map(|&n| vec![0.0; n]).collect(),
        }
    }

    /// One step: θ ← θ − lr·m̂/(√v̂ + ε), with each gradient first multiplied
    /// by `grad_scale` (the gradient-clipping factor).
    pub fn step<'a>(
        &mut self,
        params: impl IntoIterator<Item = &'a mut [f32]>,
        grads: &[Vec<f32>],
        grad_scale: f32,
    ) {
        self.step += 1;
        let t = self.step as i32;
        let (b1, b2) = (self.beta1 as f32, self.beta2 as f32);
        let c1 = 1.0 - self.beta1.powi(t);
        let c2 = 1.0 - self.beta2.powi(t);
        // lr·√c2/c1 folds both bias corrections into one factor, with ε
        // scaled to match (m̂/(√v̂+ε) = (m/c1)/(√v/√c2 + ε)).
        let step_size = (self.lr * c2.sqrt() / c1) as f32;
        let eps = (self.eps * c2.sqrt()) as f32;
        for (((p, g), m), v) in params
            .into_iter()
            .zip(grads)
            .zip(&mut self.m)
            .zip(&mut self.v)
        {
            let k = Kernel {
                b1,
                b2,
                step_size,
                eps,
                grad_scale,
            };
            k.run(p, g, m, v);
        }
    }
}

/// One Adam step over one parameter tensor.
struct Kernel {
    b1: f32,
    b2: f32,
    step_size: f32,
    eps: f32,
    grad_scale: f32,
}

impl Kernel {
    #[inline(always)]
    fn apply(&self, p: &mut [f32], g: &[f32], m: &mut [f32], v: &mut [f32]) {
        let Kernel {
            b1,
            b2,
            step_size,
            eps,
            grad_scale,
        } = *self;
        for (((p, &g), m), v) in p.iter_mut().zip(g).zip(m.iter_mut()).zip(v.iter_mut()) {
            let g = g * grad_scale;
            *m = b1 * *m + (1.0 - b1) * g;
            *v = b2 * *v + (1.0 - b2) * g * g;
            *p -= step_size * *m / (v.sqrt() + eps);
        }
    }

    /// The same arithmetic compiled for AVX2: the square root and division
    /// per weight dominate the update's non-matmul time, and the portable
    /// build only uses 4-wide SSE. Rust does not fuse or reorder float
    /// operations, so both paths give identical bits.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn apply_avx2(&self, p: &mut [f32], g: &[f32], m: &mut [f32], v: &mut [f32]) {
        self.apply(p, g, m, v)
    }

    fn run(&self, p: &mut [f32], g: &[f32], m: &mut [f32], v: &mut [f32]) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2, checked just above.
            return unsafe { self.apply_avx2(p, g, m, v) };
        }
        self.apply(p, g, m, v)
    }
}

/// Global L2 norm over every gradient of one network.
pub fn global_norm(grads: &[Vec<f32>]) -> f64 {
    // Eight independent accumulators let the compiler vectorise the sum.
    let mut acc = [0.0f64; 8];
    for g in grads {
        let chunks = g.chunks_exact(8);
        for (a, &x) in acc.iter_mut().zip(chunks.remainder()) {
            *a += f64::from(x) * f64::from(x);
        }
        for c in chunks {
            for (a, &x) in acc.iter_mut().zip(c) {
                *a += f64::from(x) * f64::from(x);
            }
        }
    }
    acc.iter().sum::<f64>().sqrt()
}

/// The factor that brings a gradient of norm `norm` down to `max_norm`
/// (1 when it is already below), as PyTorch's `clip_grad_norm_` computes it.
pub fn clip_factor(norm: f64, max_norm: f64) -> f32 {
    let f = max_norm / (norm + 1e-6);
    if f < 1.0 {
        f as f32
    } else {
        1.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_steps_match_hand_computation() {
        let mut adam = Adam::new(0.1, &[2]);
        let mut p = vec![1.0f32, -1.0];
        adam.step([&mut p[..]], &[vec![0.5, -2.0]], 1.0);
        // Step 1: m̂ = g, v̂ = g², so the step is lr·sign(g) (ε negligible).
        assert!(
            (p[0] - 0.9).abs() < 1e-6 && (p[1] + 0.9).abs() < 1e-6,
            "{p:?}"
        );
        adam.step([&mut p[..]], &[vec![1.0, 0.0]], 1.0);
        // Step 2, first entry: m = 0.9·0.05 + 0.1·1 = 0.145, v = 0.999·0.00025
        // + 0.001·1 = 0.00124975; m̂ = 0.145/0.19, v̂ = 0.00124975/0.001999.
        let m_hat = 0.145f64 / 0.19;
        let v_hat = 0.001_249_75f64 / 0.001_999;
        let want = 0.9 - 0.1 * m_hat / (v_hat.sqrt() + 1e-8);
        assert!((f64::from(p[0]) - want).abs() < 1e-5, "{} vs {want}", p[0]);
        assert_eq!(adam.step, 2);
    }

    #[test]
    fn clipping_bounds_the_norm_and_leaves_small_gradients() {
        let g = vec![vec![3.0f32, 4.0], vec![12.0]];
        let n = global_norm(&g);
        assert!((n - 13.0).abs() < 1e-9);
        let f = clip_factor(n, 0.5);
        let clipped: Vec<Vec<f32>> = g
            .iter()
            .map(|v| v.iter().map(|x| x * f).collect())
            .collect();
        assert!(global_norm(&clipped) <= 0.5 + 1e-6);
        assert_eq!(clip_factor(0.3, 0.5), 1.0);
    }
}
