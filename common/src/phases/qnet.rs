//! The `dqn` policy as workers run it: one small network, shared by every
//! junction, that scores each green of a junction from that green's row of
//! `common::phases::features` and the junction's mean row (its context):
//! `Q(s, k) = MLP([row_k, mean of the valid rows])`, ReLU between layers,
//! one output. The learner trains the same network with candle's autograd
//! and publishes it in this form ([`QPolicy::to_bytes`]); a test there
//! checks that both forward passes agree.

use rand::Rng;
use serde::{Deserialize, Serialize};

use crate::phases::features::{ALLOWED, GREEN_FEATURES, VALID};

/// One dense layer: `y[o] = bias[o] + Σ_i weight[o·inputs + i]·x[i]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Dense {
    pub inputs: usize,
    pub outputs: usize,
    pub weight: Vec<f32>,
    pub bias: Vec<f32>,
}

impl Dense {
    fn forward(&self, x: &[f32], relu: bool) -> Vec<f32> {
        (0..self.outputs)
            .map(|o| {
                let w = &self.weight[o * self.inputs..(o + 1) * self.inputs];
                let y = self.bias[o] + w.iter().zip(x).map(|(a, b)| a * b).sum::<f32>();
                if relu {
                    y.max(0.0)
                } else {
                    y
                }
            })
            .collect()
    }
}

/// A published `dqn` policy: the network and the exploration rate of
/// explore episodes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct QPolicy {
    pub epsilon: f32,
    pub layers: Vec<Dense>,
}

impl QPolicy {
    /// The network's input width: a row and the context row.
    pub const INPUTS: usize = 2 * GREEN_FEATURES;

    pub fn to_bytes(&self) -> Vec<u8> {
        serde_json::to_vec(self).expect("a policy serialises")
    }

    /// Decodes and checks the layer shapes; the message says what is wrong.
    pub fn from_bytes(bytes: &[u8]) -> Result<QPolicy, String> {
        let p: QPolicy =
            serde_json::from_slice(bytes).map_err(|e| format!("dqn policy bytes: {e}"))?;
        let mut width = Self::INPUTS;
        for (i, l) in p.layers.iter().enumerate() {
            if l.inputs != width
                || l.weight.len() != l.inputs * l.outputs
                || l.bias.len() != l.outputs
            {
                return Err(format!(
                    "dqn policy layer {i}: {} inputs, {} outputs, {} weights, {} biases; expected {width} inputs and weights = inputs × outputs",
                    l.inputs,
                    l.outputs,
                    l.weight.len(),
                    l.bias.len()
                ));
            }
            width = l.outputs;
        }
        if p.layers.is_empty() || width != 1 {
            return Err(format!(
                "dqn policy: {} layers ending in {width} outputs, expected at least one layer ending in 1",
                p.layers.len()
            ));
        }
        if !(0.0..=1.0).contains(&p.epsilon) {
            return Err(format!(
                "dqn policy: epsilon {}, expected a value in [0, 1]",
                p.epsilon
            ));
        }
        Ok(p)
    }

    /// The network as safetensors, for use outside greenwave: layer i's
    /// `layers.i.weight` (`[outputs, inputs]`) and `layers.i.bias`.
    pub fn to_safetensors(&self) -> Vec<u8> {
        let bytes: Vec<(String, Vec<usize>, Vec<u8>)> = self
            .layers
            .iter()
            .enumerate()
            .flat_map(|(i, l)| {
                let le = |v: &[f32]| v.iter().flat_map(|x| x.to_le_bytes()).collect::<Vec<u8>>();
                [
                    (
                        format!("layers.{i}.weight"),
                        vec![l.outputs, l.inputs],
                        le(&l.weight),
                    ),
                    (format!("layers.{i}.bias"), vec![l.outputs], le(&l.bias)),
                ]
            })
            .collect();
        let views: Vec<(String, safetensors::tensor::TensorView<'_>)> = bytes
            .iter()
            .map(|(n, s, d)| {
                (
                    n.clone(),
                    safetensors::tensor::TensorView::new(safetensors::Dtype::F32, s.clone(), d)
                        .expect("shape matches data length"),
                )
            })
            .collect();
        let meta = std::collections::HashMap::from([(
            "row_features".to_string(),
            GREEN_FEATURES.to_string(),
        )]);
        safetensors::serialize(views, Some(meta)).expect("in-memory serialisation of f32 tensors")
    }

    /// Each row's value (0 for padding rows) of one junction's block of
    /// `GREEN_FEATURES`-long rows.
    pub fn values(&self, rows: &[f32]) -> Vec<f32> {
        let n = rows.len() / GREEN_FEATURES;
        let valid: Vec<&[f32]> = rows
            .chunks_exact(GREEN_FEATURES)
            .filter(|r| r[VALID] > 0.5)
            .collect();
        let mut context = vec![0.0f32; GREEN_FEATURES];
        for r in &valid {
            for (c, v) in context.iter_mut().zip(r.iter()) {
                *c += v;
            }
        }
        let count = valid.len().max(1) as f32;
        context.iter_mut().for_each(|c| *c /= count);
        (0..n)
            .map(|k| {
                let row = &rows[k * GREEN_FEATURES..(k + 1) * GREEN_FEATURES];
                if row[VALID] <= 0.5 {
                    return 0.0;
                }
                let mut x: Vec<f32> = row.iter().chain(&context).copied().collect();
                let last = self.layers.len() - 1;
                for (i, l) in self.layers.iter().enumerate() {
                    x = l.forward(&x, i < last);
                }
                x[0]
            })
            .collect()
    }

    /// The allowed green with the highest value (the lowest index on a
    /// tie), or with probability `epsilon` (when `explore`) a uniformly
    /// random allowed one; `None` when no row is allowed.
    pub fn choose<R: Rng + ?Sized>(
        &self,
        rows: &[f32],
        explore: bool,
        rng: &mut R,
    ) -> Option<usize> {
        let allowed: Vec<usize> = rows
            .chunks_exact(GREEN_FEATURES)
            .enumerate()
            .filter(|(_, r)| r[VALID] > 0.5 && r[ALLOWED] > 0.5)
            .map(|(k, _)| k)
            .collect();
        if allowed.is_empty() {
            return None;
        }
        if explore && rng.gen::<f32>() < self.epsilon {
            return Some(allowed[rng.gen_range(0..allowed.len())]);
        }
        let q = self.values(rows);
        allowed
            .into_iter()
            .fold(None, |best: Option<usize>, k| match best {
                Some(b) if q[b] >= q[k] => Some(b),
                _ => Some(k),
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    /// A one-layer network whose value is the row's pressure column.
    fn pressure_policy() -> QPolicy {
        let mut weight = vec![0.0; QPolicy::INPUTS];
        weight[5] = 1.0;
        QPolicy {
            epsilon: 0.0,
            layers: vec![Dense {
                inputs: QPolicy::INPUTS,
                outputs: 1,
                weight,
                bias: vec![0.5],
            }],
        }
    }

    fn row(allowed: bool, pressure: f32) -> Vec<f32> {
        let mut r = vec![0.0; GREEN_FEATURES];
        r[VALID] = 1.0;
        r[ALLOWED] = if allowed { 1.0 } else { 0.0 };
        r[5] = pressure;
        r
    }

    #[test]
    fn chooses_the_best_allowed_row_and_ignores_padding() {
        let p = pressure_policy();
        let mut rows = [row(true, 0.2), row(false, 0.9), row(true, 0.4)].concat();
        rows.extend([0.0; GREEN_FEATURES]);
        assert_eq!(p.values(&rows), vec![0.7, 1.4, 0.9, 0.0]);
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
        assert_eq!(p.choose(&rows, false, &mut rng), Some(2));
        let none = [row(false, 1.0)].concat();
        assert_eq!(p.choose(&none, true, &mut rng), None);
        let round = QPolicy::from_bytes(&p.to_bytes()).unwrap();
        assert_eq!(round, p);
        let st_bytes = p.to_safetensors();
        let st = safetensors::SafeTensors::deserialize(&st_bytes).unwrap();
        let w = st.tensor("layers.0.weight").unwrap();
        assert_eq!(w.shape(), [1, QPolicy::INPUTS]);
        assert_eq!(&w.data()[20..24], &1.0f32.to_le_bytes());
        assert_eq!(
            st.tensor("layers.0.bias").unwrap().data(),
            &0.5f32.to_le_bytes()
        );
    }

    #[test]
    fn bad_shapes_are_named() {
        let mut p = pressure_policy();
        p.layers[0].weight.pop();
        let e = QPolicy::from_bytes(&p.to_bytes()).unwrap_err();
        assert!(e.contains("layer 0") && e.contains("23 weights"), "{e}");
        let mut p = pressure_policy();
        p.epsilon = 2.0;
        assert!(QPolicy::from_bytes(&p.to_bytes())
            .unwrap_err()
            .contains("epsilon 2"));
    }
}
