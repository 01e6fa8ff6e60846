//! DDPG's networks as safetensors: the target actor the workers run, in the
//! layout `common::splits::actor::PolicyActor` reads, and the learner's checkpoint
//! (all four networks, both Adam states, the update counter), which resumes
//! training exactly.

use std::collections::HashMap;

use common::splits::actor;
use safetensors::tensor::{Dtype, TensorView};

use super::{Ddpg, DdpgError};
use crate::algo::nets::ActorNet;

impl Ddpg {
    /// The actor's (or target actor's) weights as safetensors bytes, in the
    /// layout `common::splits::actor::PolicyActor` reads.
    pub fn actor_weights_safetensors(&self, target: bool) -> Vec<u8> {
        let net = if target {
            &self.actor_target
        } else {
            &self.actor
        };
        let mut tensors = actor_tensors(net, "");
        tensors.push((
            actor::BN_MEAN.to_string(),
            vec![net.n_act],
            &net.running_mean,
        ));
        tensors.push((actor::BN_VAR.to_string(), vec![net.n_act], &net.running_var));
        let meta = HashMap::from([
            (
                actor::META_LEAKY_SLOPE.to_string(),
                net.leaky_slope.to_string(),
            ),
            (actor::META_BN_EPS.to_string(), net.bn_eps.to_string()),
        ]);
        serialize(tensors, meta)
    }

    /// Everything needed to resume exactly: the four networks, both Adam
    /// states and the update counter, as safetensors bytes.
    pub fn save_state(&self) -> Vec<u8> {
        let mut t = Vec::new();
        for (prefix, net) in [
            ("actor.", &self.actor),
            ("actor_target.", &self.actor_target),
        ] {
            t.extend(actor_tensors(net, prefix));
            t.push((
                format!("{prefix}{}", actor::BN_MEAN),
                vec![net.n_act],
                &net.running_mean,
            ));
            t.push((
                format!("{prefix}{}", actor::BN_VAR),
                vec![net.n_act],
                &net.running_var,
            ));
        }
        for (prefix, net) in [
            ("critic.", &self.critic),
            ("critic_target.", &self.critic_target),
        ] {
            t.extend(
                net.params
                    .iter()
                    .map(|p| (format!("{prefix}{}", p.name), p.shape.clone(), &p.data)),
            );
        }
        for (prefix, adam, params) in [
            ("adam_actor", &self.adam_actor, &self.actor.params),
            ("adam_critic", &self.adam_critic, &self.critic.params),
        ] {
            for ((p, m), v) in params.iter().zip(&adam.m).zip(&adam.v) {
                t.push((format!("{prefix}.m.{}", p.name), p.shape.clone(), m));
                t.push((format!("{prefix}.v.{}", p.name), p.shape.clone(), v));
            }
        }
        let meta = HashMap::from([
            ("updates".to_string(), self.updates.to_string()),
            (
                "adam_actor.step".to_string(),
                self.adam_actor.step.to_string(),
            ),
            (
                "adam_critic.step".to_string(),
                self.adam_critic.step.to_string(),
            ),
        ]);
        serialize(t, meta)
    }

    /// Restores what `save_state` wrote. The networks must have the same
    /// shapes (same scenario, same widths); nothing changes on error.
    pub fn load_state(&mut self, bytes: &[u8]) -> Result<(), DdpgError> {
        let err = |m: String| DdpgError::Checkpoint(m);
        let st = safetensors::SafeTensors::deserialize(bytes).map_err(|e| err(e.to_string()))?;
        let (_, header) =
            safetensors::SafeTensors::read_metadata(bytes).map_err(|e| err(e.to_string()))?;
        let meta = header.metadata().clone().unwrap_or_default();
        let counter = |key: &str| -> Result<u64, DdpgError> {
            let v = meta
                .get(key)
                .ok_or_else(|| err(format!("metadata '{key}' missing")))?;
            v.parse()
                .map_err(|_| err(format!("metadata '{key}' = '{v}', expected an integer")))
        };
        let read = |name: &str, shape: &[usize]| -> Result<Vec<f32>, DdpgError> {
            let t = st
                .tensor(name)
                .map_err(|e| err(format!("tensor '{name}': {e}")))?;
            if t.dtype() != Dtype::F32 || t.shape() != shape {
                return Err(err(format!(
                    "tensor '{name}' is {:?} {:?}, expected F32 {shape:?}",
                    t.dtype(),
                    t.shape()
                )));
            }
            Ok(t.data()
                .chunks_exact(4)
                .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
                .collect())
        };
        let mut next = self.clone();
        for (prefix, net) in [
            ("actor.", &mut next.actor),
            ("actor_target.", &mut next.actor_target),
        ] {
            for p in &mut net.params {
                p.data = read(&format!("{prefix}{}", p.name), &p.shape)?;
            }
            net.running_mean = read(&format!("{prefix}{}", actor::BN_MEAN), &[net.n_act])?;
            net.running_var = read(&format!("{prefix}{}", actor::BN_VAR), &[net.n_act])?;
        }
        for (prefix, net) in [
            ("critic.", &mut next.critic),
            ("critic_target.", &mut next.critic_target),
        ] {
            for p in &mut net.params {
                p.data = read(&format!("{prefix}{}", p.name), &p.shape)?;
            }
        }
        for (prefix, adam, params) in [
            ("adam_actor", &mut next.adam_actor, &next.actor.params),
            ("adam_critic", &mut next.adam_critic, &next.critic.params),
        ] {
            for (i, p) in params.iter().enumerate() {
                adam.m[i] = read(&format!("{prefix}.m.{}", p.name), &p.shape)?;
                adam.v[i] = read(&format!("{prefix}.v.{}", p.name), &p.shape)?;
            }
            adam.step = counter(&format!("{prefix}.step"))?;
        }
        next.updates = counter("updates")?;
        *self = next;
        Ok(())
    }
}

type NamedTensor<'a> = (String, Vec<usize>, &'a Vec<f32>);

fn actor_tensors<'a>(net: &'a ActorNet, prefix: &str) -> Vec<NamedTensor<'a>> {
    net.params
        .iter()
        .map(|p| (format!("{prefix}{}", p.name), p.shape.clone(), &p.data))
        .collect()
}

fn serialize(tensors: Vec<NamedTensor<'_>>, meta: HashMap<String, String>) -> Vec<u8> {
    let bytes: Vec<(String, Vec<usize>, Vec<u8>)> = tensors
        .into_iter()
        .map(|(n, s, d)| (n, s, d.iter().flat_map(|x| x.to_le_bytes()).collect()))
        .collect();
    let views: Vec<(String, TensorView<'_>)> = bytes
        .iter()
        .map(|(n, s, d)| {
            (
                n.clone(),
                TensorView::new(Dtype::F32, s.clone(), d).expect("shape matches data length"),
            )
        })
        .collect();
    safetensors::serialize(views, Some(meta)).expect("in-memory serialisation of f32 tensors")
}

#[cfg(test)]
mod tests {
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    use super::super::tests::{filled_buffer, layout};
    use crate::algo::config::DdpgConfig;
    use crate::algo::ddpg::Ddpg;

    #[test]
    fn checkpoint_resumes_exactly() {
        let cfg = DdpgConfig::default();
        let mut a = Ddpg::new(4, &layout(), &cfg).unwrap();
        let buf = filled_buffer(4, 2, 7);
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        for _ in 0..5 {
            a.update(&buf.sample(32, &mut rng), 0.5).unwrap();
        }
        let saved = a.save_state();
        let mut b = Ddpg::new(4, &layout(), &DdpgConfig { seed: 99, ..cfg }).unwrap();
        b.load_state(&saved).unwrap();
        assert_eq!(b.updates(), 5);
        let batch = buf.sample(32, &mut rng);
        let sa = a.update(&batch, 0.5).unwrap();
        let sb = b.update(&batch, 0.5).unwrap();
        assert_eq!(sa, sb);
        assert_eq!((&a.actor, &a.actor_target), (&b.actor, &b.actor_target));
        assert_eq!((&a.critic, &a.critic_target), (&b.critic, &b.critic_target));
        assert_eq!(
            (&a.adam_actor, &a.adam_critic),
            (&b.adam_actor, &b.adam_critic)
        );

        let mut wrong = Ddpg::new(5, &layout(), &DdpgConfig::default()).unwrap();
        let e = wrong.load_state(&saved).unwrap_err().to_string();
        assert!(e.contains("expected F32"), "{e}");
    }
}
