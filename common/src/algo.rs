//! The algorithms greenwave trains and compares, as one type. Learner,
//! worker and command line all name them through `Algo`, so adding one is a
//! compile error everywhere it has to be handled rather than a string
//! someone forgot to match.
//!
//! On the wire, in the state directory and on the command line an algorithm
//! stays its name (`Algo::name`): serde reads and writes that string.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// One of the algorithms a run can use (`--algo`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Algo {
    Ddpg,
    QLearning,
    /// Uniformly random phase factors: the floor any learner must beat.
    Random,
    /// The scenario's own timings, unchanged.
    Fixed,
    /// Webster's split from the detectors' counts.
    Webster,
    /// Double DQN choosing each junction's next green (`phases` mode), one
    /// network shared by every junction.
    Dqn,
    /// `phases` mode, training-free: the allowed green with the largest
    /// pressure (`crate::phases::pressure::max_pressure`).
    MaxPressure,
    /// `phases` mode, training-free: the allowed green with the most
    /// vehicles queued or approaching (`crate::phases::pressure::greedy`).
    Greedy,
}

/// How a run controls its junctions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ControlMode {
    /// The paper's: every cycle, new durations for the program's phases.
    Splits,
    /// Acyclic: every decision interval, each junction picks its next green.
    Phases,
}

impl ControlMode {
    pub const fn name(self) -> &'static str {
        match self {
            ControlMode::Splits => "splits",
            ControlMode::Phases => "phases",
        }
    }
}

impl fmt::Display for ControlMode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.pad(self.name())
    }
}

impl FromStr for ControlMode {
    type Err = String;

    fn from_str(s: &str) -> Result<ControlMode, String> {
        match s {
            "splits" => Ok(ControlMode::Splits),
            "phases" => Ok(ControlMode::Phases),
            other => Err(format!(
                "control mode '{other}': expected 'splits' or 'phases'"
            )),
        }
    }
}

impl Algo {
    /// Every algorithm, in the order lists and experiments show them.
    pub const ALL: [Algo; 8] = [
        Algo::Ddpg,
        Algo::QLearning,
        Algo::Random,
        Algo::Fixed,
        Algo::Webster,
        Algo::Dqn,
        Algo::MaxPressure,
        Algo::Greedy,
    ];

    /// The paper's comparison: every algorithm of the `splits` mode.
    pub const SPLITS: [Algo; 5] = [
        Algo::Ddpg,
        Algo::QLearning,
        Algo::Random,
        Algo::Fixed,
        Algo::Webster,
    ];

    /// The name on the command line, in the state directory and on the wire.
    pub const fn name(self) -> &'static str {
        match self {
            Algo::Ddpg => "ddpg",
            Algo::QLearning => "qlearning",
            Algo::Random => "random",
            Algo::Fixed => "fixed",
            Algo::Webster => "webster",
            Algo::Dqn => "dqn",
            Algo::MaxPressure => "max-pressure",
            Algo::Greedy => "greedy",
        }
    }

    /// The control mode this algorithm's policies act in.
    pub const fn mode(self) -> ControlMode {
        match self {
            Algo::Dqn | Algo::MaxPressure | Algo::Greedy => ControlMode::Phases,
            _ => ControlMode::Splits,
        }
    }

    /// Whether this is one of the non-learning controllers of the comparison.
    pub const fn is_baseline(self) -> bool {
        matches!(
            self,
            Algo::Random | Algo::Fixed | Algo::Webster | Algo::MaxPressure | Algo::Greedy
        )
    }

    /// Every name, comma-separated, for messages.
    pub fn names() -> String {
        Algo::ALL.map(Algo::name).join(", ")
    }
}

impl fmt::Display for Algo {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // `pad`, so that widths and alignment in tables apply.
        f.pad(self.name())
    }
}

/// A name that is none of `Algo::ALL`. Its message starts with the name, so
/// a caller puts the flag in front: `--algo sarsa: unknown algorithm, …`.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{0}: unknown algorithm, expected one of {names}", names = Algo::names())]
pub struct UnknownAlgo(pub String);

impl FromStr for Algo {
    type Err = UnknownAlgo;

    fn from_str(s: &str) -> Result<Algo, UnknownAlgo> {
        Algo::ALL
            .into_iter()
            .find(|a| a.name() == s)
            .ok_or_else(|| UnknownAlgo(s.to_string()))
    }
}

impl Serialize for Algo {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

impl<'de> Deserialize<'de> for Algo {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Algo, D::Error> {
        let name = String::deserialize(d)?;
        name.parse().map_err(serde::de::Error::custom)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_unknown_ones_list_the_known() {
        for a in Algo::ALL {
            assert_eq!(a.name().parse::<Algo>(), Ok(a));
            assert_eq!(a.to_string(), a.name());
            let json = serde_json::to_string(&a).unwrap();
            assert_eq!(json, format!("\"{}\"", a.name()));
            assert_eq!(serde_json::from_str::<Algo>(&json).unwrap(), a);
        }
        assert_eq!(
            "sarsa".parse::<Algo>().unwrap_err().to_string(),
            "sarsa: unknown algorithm, expected one of ddpg, qlearning, random, fixed, webster, dqn, max-pressure, greedy"
        );
        assert!(serde_json::from_str::<Algo>("\"DDPG\"").is_err());
        assert_eq!(format!("{:<6}|", Algo::Fixed), "fixed |");
        let baselines: Vec<Algo> = Algo::ALL.into_iter().filter(|a| a.is_baseline()).collect();
        assert_eq!(
            baselines,
            [
                Algo::Random,
                Algo::Fixed,
                Algo::Webster,
                Algo::MaxPressure,
                Algo::Greedy
            ]
        );
        let phases: Vec<Algo> = Algo::ALL
            .into_iter()
            .filter(|a| a.mode() == ControlMode::Phases)
            .collect();
        assert_eq!(phases, [Algo::Dqn, Algo::MaxPressure, Algo::Greedy]);
        assert!(Algo::SPLITS.iter().all(|a| a.mode() == ControlMode::Splits));
        for m in [ControlMode::Splits, ControlMode::Phases] {
            assert_eq!(m.name().parse::<ControlMode>(), Ok(m));
        }
        assert!("acyclic"
            .parse::<ControlMode>()
            .unwrap_err()
            .contains("'splits' or 'phases'"));
    }
}
