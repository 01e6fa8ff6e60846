//! The policies of the algorithms greenwave compares with DDPG, as the
//! learner publishes them and the workers run them: multi-agent tabular
//! Q-learning tables, and the settings of the non-learning controllers
//! (`random`, `fixed`, `webster`). Both sides read and write these types, so
//! this module is the contract for their policy bytes (DDPG's contract is
//! the safetensors layout in `actor`).

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

/// The duration ratios a Q-learning agent chooses from (the paper's action set).
pub const Q_RATIOS: [f32; 5] = [0.2, 0.5, 1.0, 2.0, 3.5];
/// Index of ratio 1.0 in `Q_RATIOS`: an agent that knows nothing better
/// leaves its phase as it is.
pub const Q_IDENTITY_ACTION: usize = 2;
/// Upper bounds of the first three state bins of a detector's value
/// (speed score − baseline speed score): [−1, −0.2], (−0.2, −0.001],
/// (−0.001, 0.02], (0.02, 1].
pub const Q_BIN_UPPER: [f32; 3] = [-0.2, -0.001, 0.02];
/// Number of bins per detector.
pub const Q_BINS: u64 = 4;
/// Most detectors one agent may read: its state key is a base-4 number in a u64.
pub const Q_MAX_DETECTORS: usize = 31;

/// The bin (0..4) of one value (speed score minus baseline speed score).
/// NaN reads as "no difference" (bin 2), so one bad reading cannot index
/// outside the table.
pub fn q_bin(value: f32) -> u64 {
    if value.is_nan() {
        return 2;
    }
    Q_BIN_UPPER
        .iter()
        .position(|upper| value <= *upper)
        .unwrap_or(Q_BIN_UPPER.len()) as u64
}

/// One agent's state: the bins of its detectors' values as the digits of a
/// base-4 number, first detector most significant.
pub fn q_state_key(diff: &[f32], detectors: &[u32]) -> u64 {
    detectors.iter().fold(0u64, |key, &d| {
        let v = diff.get(d as usize).copied().unwrap_or(0.0);
        key * Q_BINS + q_bin(v)
    })
}

/// The action with the highest value; ties go to ratio 1.0, then to the
/// lowest index, so an unvisited state leaves the phase unchanged.
pub fn q_greedy(values: &[f32; 5]) -> usize {
    let best = values.iter().copied().fold(f32::NEG_INFINITY, f32::max);
    if values[Q_IDENTITY_ACTION] >= best {
        return Q_IDENTITY_ACTION;
    }
    values
        .iter()
        .position(|v| *v >= best)
        .unwrap_or(Q_IDENTITY_ACTION)
}

/// One Q-learning agent: it controls one phase (its position in the action
/// vector) and reads a few detectors.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct QAgent {
    /// Indices into `Scenario::detectors` of the detectors its state reads.
    pub detectors: Vec<u32>,
    /// Action values of the visited states only: a dense table would hold
    /// 4^n states for n detectors, nearly all of them never seen.
    pub q: BTreeMap<u64, [f32; 5]>,
}

impl QAgent {
    /// The values of a state (zeros when never visited).
    pub fn values(&self, key: u64) -> [f32; 5] {
        self.q.get(&key).copied().unwrap_or([0.0; 5])
    }
}

/// The Q-tables of every agent, in action order, with the exploration rate
/// the workers use on explore episodes.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct QTables {
    /// Probability of a uniformly random action on explore episodes.
    pub epsilon: f32,
    pub agents: Vec<QAgent>,
}

const Q_MAGIC: &[u8; 4] = b"GWQ1";

impl QTables {
    /// Compact little-endian encoding: magic, ε, agent count, then per agent
    /// its detector count and indices, its entry count and entries
    /// (state key u64, five f32 values).
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut out = Vec::new();
        out.extend_from_slice(Q_MAGIC);
        out.extend_from_slice(&self.epsilon.to_le_bytes());
        out.extend_from_slice(&(self.agents.len() as u32).to_le_bytes());
        for a in &self.agents {
            out.extend_from_slice(&(a.detectors.len() as u32).to_le_bytes());
            for d in &a.detectors {
                out.extend_from_slice(&d.to_le_bytes());
            }
            out.extend_from_slice(&(a.q.len() as u32).to_le_bytes());
            for (k, v) in &a.q {
                out.extend_from_slice(&k.to_le_bytes());
                for x in v {
                    out.extend_from_slice(&x.to_le_bytes());
                }
            }
        }
        out
    }

    /// Inverse of `to_bytes`; checks every count against the bytes there are.
    pub fn from_bytes(bytes: &[u8]) -> Result<QTables, String> {
        let mut r = Reader { bytes, at: 0 };
        if r.take(4)? != Q_MAGIC {
            return Err("Q-tables: bytes do not start with 'GWQ1'".into());
        }
        let epsilon = f32::from_le_bytes(r.array()?);
        if !(0.0..=1.0).contains(&epsilon) {
            return Err(format!(
                "Q-tables: epsilon {epsilon}, expected a probability in [0, 1]"
            ));
        }
        let n_agents = r.u32()? as usize;
        let mut agents = Vec::with_capacity(n_agents.min(1 << 16));
        for i in 0..n_agents {
            let n_det = r.u32()? as usize;
            if n_det > Q_MAX_DETECTORS {
                return Err(format!(
                    "Q-tables: agent {i} reads {n_det} detectors, at most {Q_MAX_DETECTORS} fit a state key"
                ));
            }
            let detectors = (0..n_det).map(|_| r.u32()).collect::<Result<Vec<_>, _>>()?;
            let n_entries = r.u32()? as usize;
            let mut q = BTreeMap::new();
            for _ in 0..n_entries {
                let k = u64::from_le_bytes(r.array()?);
                let mut v = [0.0f32; 5];
                for x in &mut v {
                    *x = f32::from_le_bytes(r.array()?);
                    if !x.is_finite() {
                        return Err(format!(
                            "Q-tables: agent {i} state {k} has value {x}, expected a finite number"
                        ));
                    }
                }
                q.insert(k, v);
            }
            agents.push(QAgent { detectors, q });
        }
        if r.at != bytes.len() {
            return Err(format!(
                "Q-tables: {} bytes left over after {n_agents} agents",
                bytes.len() - r.at
            ));
        }
        Ok(QTables { epsilon, agents })
    }
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self.at.checked_add(n).filter(|e| *e <= self.bytes.len());
        let Some(end) = end else {
            return Err(format!(
                "Q-tables: truncated at byte {} of {} (needed {n} more)",
                self.at,
                self.bytes.len()
            ));
        };
        let s = &self.bytes[self.at..end];
        self.at = end;
        Ok(s)
    }
    fn array<const N: usize>(&mut self) -> Result<[u8; N], String> {
        Ok(self.take(N)?.try_into().expect("N bytes"))
    }
    fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.array()?))
    }
}

/// Policy bytes of the non-learning controllers (JSON): what a worker needs
/// to run them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "algo", rename_all = "lowercase", deny_unknown_fields)]
pub enum BaselinePolicy {
    /// Random factors in [0, 1] per controlled phase every episode step.
    Random,
    /// The scenario's own timings.
    Fixed,
    /// Green splits proportional to each phase's measured flow ratio.
    Webster(WebsterPlan),
}

/// What the Webster controller measures: for every controlled phase (action
/// order) the lanes that are green in it, each with the detectors on it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WebsterPlan {
    /// Saturation flow of one lane, in vehicles per hour of green.
    pub saturation_flow_veh_h: f64,
    /// Length of one episode step in s (the counting interval).
    pub interval_s: f64,
    /// Per controlled phase, the incoming lanes green in it.
    pub phases: Vec<Vec<WebsterLane>>,
}

/// One incoming lane as one phase sees it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WebsterLane {
    /// Indices of the detectors on the lane.
    pub detectors: Vec<u32>,
    /// Share of the lane's flow that this phase serves. A lane green in
    /// several phases (a through lane whose left turns get their own
    /// phase) is served by all of them; its count is split in proportion to
    /// their own durations, so a short phase is not credited with the
    /// whole lane's flow.
    pub share: f64,
}

impl WebsterPlan {
    /// Flow ratio y_p of every controlled phase from one interval's counts:
    /// the largest of its lanes' flow (times the phase's share of it) over
    /// saturation flow; a lane with several detectors reads the largest
    /// count. `None` for a phase none of whose lanes has a detector.
    pub fn flow_ratios(&self, counts: &[u32]) -> Vec<Option<f64>> {
        let per_hour = 3600.0 / self.interval_s.max(1e-9);
        self.phases
            .iter()
            .map(|lanes| {
                lanes
                    .iter()
                    .filter(|lane| !lane.detectors.is_empty())
                    .map(|lane| {
                        let count = lane
                            .detectors
                            .iter()
                            .map(|d| counts.get(*d as usize).copied().unwrap_or(0))
                            .max()
                            .unwrap_or(0);
                        f64::from(count) * lane.share * per_hour / self.saturation_flow_veh_h
                    })
                    .reduce(f64::max)
            })
            .collect()
    }
}

/// Webster's green split as weights for the phase adjustment: within each
/// junction (`groups[p]` = the junction of action p) a measured phase weighs
/// its flow ratio; an unmeasured phase weighs what keeps its own share
/// against the measured ones (y per second of own green of the measured
/// phases, times its own duration). A junction with no flow measured gets
/// weights proportional to the own durations, which the adjustment turns
/// into the own timings.
pub fn webster_weights(ratios: &[Option<f64>], own: &[f64], groups: &[usize]) -> Vec<f64> {
    let n_groups = groups.iter().copied().max().map_or(0, |g| g + 1);
    let mut y_sum = vec![0.0f64; n_groups];
    let mut d_sum = vec![0.0f64; n_groups];
    for ((y, d), &g) in ratios.iter().zip(own).zip(groups) {
        if let Some(y) = y {
            y_sum[g] += y;
            d_sum[g] += d;
        }
    }
    ratios
        .iter()
        .zip(own)
        .zip(groups)
        .map(|((y, d), &g)| {
            if y_sum[g] <= 0.0 {
                *d
            } else {
                match y {
                    Some(y) => *y,
                    None => d * y_sum[g] / d_sum[g],
                }
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bins_follow_the_paper_ranges() {
        assert_eq!(q_bin(-1.0), 0);
        assert_eq!(q_bin(-0.2), 0);
        assert_eq!(q_bin(-0.19), 1);
        assert_eq!(q_bin(-0.001), 1);
        assert_eq!(q_bin(-0.0009), 2);
        assert_eq!(q_bin(0.0), 2);
        assert_eq!(q_bin(0.02), 2);
        assert_eq!(q_bin(0.021), 3);
        assert_eq!(q_bin(1.0), 3);
        assert_eq!(q_bin(f32::NAN), 2);
        // Detectors 2 and 0: bins 3 and 0 → key 3·4 + 0.
        assert_eq!(q_state_key(&[-0.5, 0.0, 0.3], &[2, 0]), 12);
        assert_eq!(q_state_key(&[-0.5, 0.0, 0.3], &[0, 1, 2]), 2 * 4 + 3);
    }

    #[test]
    fn greedy_prefers_identity_on_ties() {
        assert_eq!(q_greedy(&[0.0; 5]), Q_IDENTITY_ACTION);
        assert_eq!(q_greedy(&[0.0, 0.3, 0.1, 0.3, 0.0]), 1);
        assert_eq!(q_greedy(&[0.0, 0.3, 0.3, 0.3, 0.0]), Q_IDENTITY_ACTION);
        assert_eq!(q_greedy(&[-1.0, -1.0, -1.0, -1.0, -0.5]), 4);
    }

    #[test]
    fn q_tables_round_trip_and_reject_damage() {
        let mut a = QAgent {
            detectors: vec![0, 3, 7],
            q: BTreeMap::new(),
        };
        a.q.insert(5, [0.1, -0.2, 0.3, 0.0, 1.5]);
        a.q.insert(63, [1.0; 5]);
        let t = QTables {
            epsilon: 0.25,
            agents: vec![a, QAgent::default()],
        };
        let bytes = t.to_bytes();
        assert_eq!(QTables::from_bytes(&bytes).unwrap(), t);
        let e = QTables::from_bytes(&bytes[..bytes.len() - 3]).unwrap_err();
        assert!(e.contains("truncated"), "{e}");
        let mut extra = bytes.clone();
        extra.push(0);
        assert!(QTables::from_bytes(&extra)
            .unwrap_err()
            .contains("left over"));
        assert!(QTables::from_bytes(b"nope").unwrap_err().contains("GWQ1"));
    }

    #[test]
    fn webster_hand_computed_split() {
        // One junction, two phases of 30 s and 60 s; 120 s counting interval.
        // Phase 0: lanes with 12 and 18 vehicles → y = 18·30/1800 = 0.3.
        // Phase 1: one lane with 6 vehicles → y = 6·30/1800 = 0.1.
        // Phase 1's lane 3 is also green in another phase and serves half its flow:
        // 12 vehicles → y = 6·30/1800.
        let lane = |detectors: Vec<u32>, share| WebsterLane { detectors, share };
        let plan = WebsterPlan {
            saturation_flow_veh_h: 1800.0,
            interval_s: 120.0,
            phases: vec![
                vec![lane(vec![0], 1.0), lane(vec![1, 2], 1.0)],
                vec![lane(vec![3], 0.5), lane(vec![], 1.0)],
            ],
        };
        let y = plan.flow_ratios(&[12, 18, 4, 12]);
        assert!((y[0].unwrap() - 0.3).abs() < 1e-12 && (y[1].unwrap() - 0.1).abs() < 1e-12);
        let w = webster_weights(&y, &[30.0, 60.0], &[0, 0]);
        let d = crate::splits::adjustment::adjust_group(&[30.0, 60.0], &w);
        // d'_0 = 0.2·30 + 0.8·90·0.3/0.4 = 60, d'_1 = 0.2·60 + 0.8·90·0.1/0.4 = 30.
        assert!(
            (d[0] - 60.0).abs() < 1e-9 && (d[1] - 30.0).abs() < 1e-9,
            "{d:?}"
        );
    }

    #[test]
    fn webster_unmeasured_phases_keep_their_share() {
        // Nothing counted: own timings.
        let w = webster_weights(&[Some(0.0), Some(0.0)], &[30.0, 60.0], &[0, 0]);
        let d = crate::splits::adjustment::adjust_group(&[30.0, 60.0], &w);
        assert!((d[0] - 30.0).abs() < 1e-9 && (d[1] - 60.0).abs() < 1e-9);
        // Phase 1 unmeasured: it weighs 60 · 0.3/30 = 0.6 against 0.3.
        let w = webster_weights(&[Some(0.3), None], &[30.0, 60.0], &[0, 0]);
        assert!((w[1] - 0.6).abs() < 1e-12, "{w:?}");
    }

    #[test]
    fn baseline_policy_json() {
        let p = BaselinePolicy::Webster(WebsterPlan {
            saturation_flow_veh_h: 1800.0,
            interval_s: 120.0,
            phases: vec![vec![WebsterLane {
                detectors: vec![1],
                share: 1.0,
            }]],
        });
        let s = serde_json::to_string(&p).unwrap();
        assert!(s.contains("\"algo\":\"webster\""), "{s}");
        assert_eq!(serde_json::from_str::<BaselinePolicy>(&s).unwrap(), p);
        assert_eq!(
            serde_json::from_str::<BaselinePolicy>(r#"{"algo":"random"}"#).unwrap(),
            BaselinePolicy::Random
        );
    }
}
