//! The replay buffer R of Algorithm 1: a bounded ring of transitions in one
//! contiguous f32 array, sampled uniformly.

use rand::Rng;
use serde::{Deserialize, Serialize};

/// One transition (s, a, r, s', done) as workers report it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Transition {
    /// Speed score per detector at the start of the episode step.
    pub state: Vec<f32>,
    /// The actor's output after noise and phase adjustment (duration ratios).
    pub action: Vec<f32>,
    /// Reward per detector (disaggregated rewards).
    pub reward: Vec<f32>,
    /// Speed score per detector at the end of the episode step.
    pub next_state: Vec<f32>,
    /// Last step of an episode: the target does not bootstrap past it.
    pub done: bool,
}

/// Why a transition was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TransitionError {
    #[error("transition field '{field}' has {got} values, expected {expected}")]
    Dimension {
        field: &'static str,
        got: usize,
        expected: usize,
    },
    #[error("transition field '{field}' value {index} is {value}, expected a finite number")]
    NotFinite {
        field: &'static str,
        index: usize,
        value: f32,
    },
    #[error("transition bytes: {0}")]
    Bytes(String),
}

/// The widths of a run's transitions. The paper's (`splits`) runs have
/// one state value and one reward per detector; a `phases` run's
/// transition is one junction's block of green rows with one reward.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Dims {
    pub state: usize,
    pub action: usize,
    pub reward: usize,
}

impl Dims {
    /// The paper's widths: state and reward per detector.
    pub fn per_detector(n_det: usize, n_act: usize) -> Dims {
        Dims {
            state: n_det,
            action: n_act,
            reward: n_det,
        }
    }

    fn row_len(&self) -> usize {
        2 * self.state + self.action + self.reward
    }
}

impl Transition {
    /// Checks dimensions and finiteness against a scenario's sizes.
    pub fn validate(&self, n_det: usize, n_act: usize) -> Result<(), TransitionError> {
        self.validate_dims(&Dims::per_detector(n_det, n_act))
    }

    /// Checks dimensions and finiteness against a run's widths.
    pub fn validate_dims(&self, dims: &Dims) -> Result<(), TransitionError> {
        for (field, v, expected) in [
            ("state", &self.state, dims.state),
            ("action", &self.action, dims.action),
            ("reward", &self.reward, dims.reward),
            ("next_state", &self.next_state, dims.state),
        ] {
            if v.len() != expected {
                return Err(TransitionError::Dimension {
                    field,
                    got: v.len(),
                    expected,
                });
            }
            if let Some((index, &value)) = v.iter().enumerate().find(|(_, x)| !x.is_finite()) {
                return Err(TransitionError::NotFinite {
                    field,
                    index,
                    value,
                });
            }
        }
        Ok(())
    }

    /// Compact little-endian encoding for the store: the state and action
    /// widths as u32, a flag byte (bit 0: done; bit 1: the reward width
    /// follows as u32, when it differs from the state's), then state,
    /// action, reward, next_state.
    pub fn to_bytes(&self) -> Vec<u8> {
        let n_state = self.state.len();
        let n_act = self.action.len();
        let n_rew = self.reward.len();
        let own_reward = n_rew != n_state;
        let mut out = Vec::with_capacity(13 + 4 * (2 * n_state + n_act + n_rew));
        out.extend_from_slice(&(n_state as u32).to_le_bytes());
        out.extend_from_slice(&(n_act as u32).to_le_bytes());
        out.push(u8::from(self.done) | (u8::from(own_reward) << 1));
        if own_reward {
            out.extend_from_slice(&(n_rew as u32).to_le_bytes());
        }
        for v in [&self.state, &self.action, &self.reward, &self.next_state] {
            for x in v {
                out.extend_from_slice(&x.to_le_bytes());
            }
        }
        out
    }

    /// Inverse of `to_bytes`.
    pub fn from_bytes(bytes: &[u8]) -> Result<Transition, TransitionError> {
        let bad = |m: String| TransitionError::Bytes(m);
        if bytes.len() < 9 {
            return Err(bad(format!(
                "{} bytes, expected a 9-byte header",
                bytes.len()
            )));
        }
        let u32_at =
            |at: usize| u32::from_le_bytes(bytes[at..at + 4].try_into().expect("4 bytes")) as usize;
        let n_state = u32_at(0);
        let n_act = u32_at(4);
        let flags = bytes[8];
        if flags > 3 {
            return Err(bad(format!("flag byte {flags}, expected 0 to 3")));
        }
        let done = flags & 1 == 1;
        let (n_rew, header) = if flags & 2 == 2 {
            if bytes.len() < 13 {
                return Err(bad(format!(
                    "{} bytes, expected a 13-byte header",
                    bytes.len()
                )));
            }
            (u32_at(9), 13)
        } else {
            (n_state, 9)
        };
        let expected = (2 * n_state + n_act + n_rew)
            .checked_mul(4)
            .and_then(|n| n.checked_add(header))
            .ok_or_else(|| {
                bad(format!(
                    "sizes {n_state} state values, {n_act} actions, {n_rew} rewards overflow"
                ))
            })?;
        if bytes.len() != expected {
            return Err(bad(format!(
                "{} bytes for {n_state} state values, {n_act} actions and {n_rew} rewards, expected {expected}",
                bytes.len()
            )));
        }
        let mut floats = bytes[header..]
            .chunks_exact(4)
            .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]));
        let mut take = |n: usize| floats.by_ref().take(n).collect::<Vec<f32>>();
        Ok(Transition {
            state: take(n_state),
            action: take(n_act),
            reward: take(n_rew),
            next_state: take(n_state),
            done,
        })
    }
}

/// A sampled minibatch, row-major `[batch, dim]` arrays.
#[derive(Debug, Clone, PartialEq)]
pub struct Batch {
    pub len: usize,
    /// State width (one value per detector in `splits` runs).
    pub n_det: usize,
    pub n_act: usize,
    pub n_reward: usize,
    pub states: Vec<f32>,
    pub actions: Vec<f32>,
    pub rewards: Vec<f32>,
    pub next_states: Vec<f32>,
    /// 1.0 where the transition ended its episode, else 0.0.
    pub dones: Vec<f32>,
}

impl Batch {
    /// A batch of the given transitions, in order (tests, checks).
    pub fn from_transitions(ts: &[Transition]) -> Batch {
        let n_det = ts.first().map_or(0, |t| t.state.len());
        let n_act = ts.first().map_or(0, |t| t.action.len());
        let n_reward = ts.first().map_or(0, |t| t.reward.len());
        Batch {
            len: ts.len(),
            n_det,
            n_act,
            n_reward,
            states: ts.iter().flat_map(|t| t.state.iter().copied()).collect(),
            actions: ts.iter().flat_map(|t| t.action.iter().copied()).collect(),
            rewards: ts.iter().flat_map(|t| t.reward.iter().copied()).collect(),
            next_states: ts
                .iter()
                .flat_map(|t| t.next_state.iter().copied())
                .collect(),
            dones: ts.iter().map(|t| f32::from(u8::from(t.done))).collect(),
        }
    }
}

/// Bounded ring buffer. Row i of `data` holds state, action, reward,
/// next_state back to back, so a sample copies contiguous slices.
#[derive(Debug, Clone)]
pub struct ReplayBuffer {
    dims: Dims,
    capacity: usize,
    /// `capacity` rows of `row_len()` floats, allocated as rows fill.
    data: Vec<f32>,
    dones: Vec<bool>,
    /// Row the next push writes.
    next: usize,
    len: usize,
    /// Transitions ever pushed, including overwritten ones.
    pushed: u64,
}

impl ReplayBuffer {
    pub fn new(n_det: usize, n_act: usize, capacity: usize) -> ReplayBuffer {
        Self::with_dims(Dims::per_detector(n_det, n_act), capacity)
    }

    pub fn with_dims(dims: Dims, capacity: usize) -> ReplayBuffer {
        let capacity = capacity.max(1);
        ReplayBuffer {
            dims,
            capacity,
            data: Vec::new(),
            dones: Vec::new(),
            next: 0,
            len: 0,
            pushed: 0,
        }
    }

    fn row_len(&self) -> usize {
        self.dims.row_len()
    }

    /// Offsets of state, action, reward, next_state in a row.
    fn offsets(&self) -> [usize; 4] {
        let d = &self.dims;
        [
            0,
            d.state,
            d.state + d.action,
            d.state + d.action + d.reward,
        ]
    }

    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    pub fn capacity(&self) -> usize {
        self.capacity
    }

    /// Transitions ever pushed (grows past capacity).
    pub fn total_pushed(&self) -> u64 {
        self.pushed
    }

    /// Stores a transition, overwriting the oldest when full.
    pub fn push(&mut self, t: &Transition) -> Result<(), TransitionError> {
        t.validate_dims(&self.dims)?;
        let row = self.row_len();
        let start = self.next * row;
        if self.len < self.capacity {
            self.data.resize(start + row, 0.0);
            self.dones.push(false);
        }
        let dst = &mut self.data[start..start + row];
        let (s, rest) = dst.split_at_mut(self.dims.state);
        let (a, rest) = rest.split_at_mut(self.dims.action);
        let (r, s2) = rest.split_at_mut(self.dims.reward);
        s.copy_from_slice(&t.state);
        a.copy_from_slice(&t.action);
        r.copy_from_slice(&t.reward);
        s2.copy_from_slice(&t.next_state);
        self.dones[self.next] = t.done;
        self.next = (self.next + 1) % self.capacity;
        self.len = (self.len + 1).min(self.capacity);
        self.pushed += 1;
        Ok(())
    }

    fn row(&self, i: usize) -> Transition {
        let row = self.row_len();
        let r = &self.data[i * row..(i + 1) * row];
        let [_, a, w, s2] = self.offsets();
        Transition {
            state: r[..a].to_vec(),
            action: r[a..w].to_vec(),
            reward: r[w..s2].to_vec(),
            next_state: r[s2..].to_vec(),
            done: self.dones[i],
        }
    }

    /// Transitions from oldest to newest, for persistence.
    pub fn iter(&self) -> impl Iterator<Item = Transition> + '_ {
        let oldest = if self.len < self.capacity {
            0
        } else {
            self.next
        };
        (0..self.len).map(move |k| self.row((oldest + k) % self.capacity))
    }

    /// `batch` transitions drawn uniformly with replacement from the filled
    /// part. An empty buffer gives an empty batch.
    pub fn sample<R: Rng + ?Sized>(&self, batch: usize, rng: &mut R) -> Batch {
        let Dims {
            state: nd,
            action: na,
            reward: nr,
        } = self.dims;
        let n = if self.len == 0 { 0 } else { batch };
        let mut b = Batch {
            len: n,
            n_det: nd,
            n_act: na,
            n_reward: nr,
            states: Vec::with_capacity(n * nd),
            actions: Vec::with_capacity(n * na),
            rewards: Vec::with_capacity(n * nr),
            next_states: Vec::with_capacity(n * nd),
            dones: Vec::with_capacity(n),
        };
        let row = self.row_len();
        let [_, a, w, s2] = self.offsets();
        for _ in 0..n {
            let i = rng.gen_range(0..self.len);
            let r = &self.data[i * row..(i + 1) * row];
            b.states.extend_from_slice(&r[..a]);
            b.actions.extend_from_slice(&r[a..w]);
            b.rewards.extend_from_slice(&r[w..s2]);
            b.next_states.extend_from_slice(&r[s2..]);
            b.dones.push(f32::from(u8::from(self.dones[i])));
        }
        b
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    fn t(k: f32) -> Transition {
        Transition {
            state: vec![k, k],
            action: vec![k + 0.5],
            reward: vec![-k, -k],
            next_state: vec![k + 1.0, k + 1.0],
            done: k as u32 % 2 == 1,
        }
    }

    #[test]
    fn capacity_respected_and_oldest_overwritten() {
        let mut r = ReplayBuffer::new(2, 1, 3);
        for k in 0..5 {
            r.push(&t(k as f32)).unwrap();
        }
        assert_eq!(r.len(), 3);
        assert_eq!(r.total_pushed(), 5);
        let kept: Vec<f32> = r.iter().map(|t| t.state[0]).collect();
        assert_eq!(kept, vec![2.0, 3.0, 4.0]);
        assert_eq!(r.iter().nth(1).unwrap(), t(3.0));
    }

    #[test]
    fn samples_only_the_filled_part() {
        let mut r = ReplayBuffer::new(2, 1, 100);
        for k in 0..4 {
            r.push(&t(k as f32)).unwrap();
        }
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let b = r.sample(64, &mut rng);
        assert_eq!(b.len, 64);
        assert_eq!(b.states.len(), 128);
        for i in 0..64 {
            let k = b.states[2 * i];
            assert!((0.0..4.0).contains(&k), "sampled unfilled row {k}");
            assert_eq!(b.actions[i], k + 0.5, "row fields out of step");
            assert_eq!(b.next_states[2 * i + 1], k + 1.0);
            assert_eq!(b.dones[i], f32::from(u8::from(k as u32 % 2 == 1)));
        }
        let mut rng2 = ChaCha8Rng::seed_from_u64(3);
        assert_eq!(r.sample(64, &mut rng2), b, "sampling must follow the seed");
    }

    #[test]
    fn rejects_wrong_dimensions_and_nan() {
        let mut r = ReplayBuffer::new(2, 1, 10);
        let mut bad = t(1.0);
        bad.reward.push(0.0);
        assert!(matches!(
            r.push(&bad),
            Err(TransitionError::Dimension {
                field: "reward",
                got: 3,
                expected: 2
            })
        ));
        let mut nan = t(1.0);
        nan.next_state[1] = f32::NAN;
        assert!(r.push(&nan).is_err());
        assert!(r.is_empty());
    }

    #[test]
    fn bytes_round_trip() {
        let x = t(3.0);
        assert_eq!(Transition::from_bytes(&x.to_bytes()).unwrap(), x);
        let mut b = x.to_bytes();
        b.pop();
        assert!(Transition::from_bytes(&b).is_err());
        // A reward narrower than the state (a `phases` run's) keeps its width.
        let mut y = t(2.0);
        y.reward = vec![-7.5];
        let bytes = y.to_bytes();
        assert_eq!(bytes[8], 2, "not done, own reward width");
        assert_eq!(Transition::from_bytes(&bytes).unwrap(), y);
    }

    #[test]
    fn own_widths_sample_in_step() {
        let dims = Dims {
            state: 2,
            action: 1,
            reward: 1,
        };
        let mut r = ReplayBuffer::with_dims(dims, 10);
        for k in 0..3 {
            let mut x = t(k as f32);
            x.reward = vec![10.0 * k as f32];
            r.push(&x).unwrap();
        }
        assert!(matches!(
            r.push(&t(1.0)),
            Err(TransitionError::Dimension {
                field: "reward",
                got: 2,
                expected: 1
            })
        ));
        let b = r.sample(16, &mut ChaCha8Rng::seed_from_u64(1));
        assert_eq!((b.n_det, b.n_act, b.n_reward), (2, 1, 1));
        for i in 0..16 {
            let k = b.states[2 * i];
            assert_eq!(b.rewards[i], 10.0 * k);
            assert_eq!(b.next_states[2 * i], k + 1.0);
        }
        assert_eq!(r.iter().nth(2).unwrap().reward, vec![20.0]);
    }
}
