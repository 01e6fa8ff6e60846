//! The `phases` mode's timing flags, shared by the commands that take them
//! (`simulate`, `train`, `learner`).

use common::phases::program::TimingOverride;

#[derive(clap::Args, Debug, Clone, Copy, Default)]
pub struct TimingFlags {
    /// `phases` mode: seconds between decisions (else a trained run's or the
    /// learner configuration's [phases], else scenario.toml's, else 10).
    #[arg(long)]
    pub decision_interval: Option<f64>,
    /// `phases` mode: shortest green in s (else the run's or [phases],
    /// else scenario.toml's, else 5).
    #[arg(long)]
    pub min_green: Option<f64>,
    /// `phases` mode: longest green in s (else the run's or [phases],
    /// else scenario.toml's, else 60).
    #[arg(long)]
    pub max_green: Option<f64>,
    /// `phases` mode: a link with a vehicle waiting that has had no green
    /// this long, in s, is served at the next decision min green allows
    /// (else the run's or [phases], else scenario.toml's, else 60; 0: no
    /// bound).
    #[arg(long)]
    pub max_red: Option<f64>,
}

impl TimingFlags {
    /// The flags as an override of the scenario's timing.
    pub fn overrides(&self) -> TimingOverride {
        TimingOverride {
            decision_interval: self.decision_interval,
            min_green: self.min_green,
            max_green: self.max_green,
            max_red: self.max_red,
        }
    }
}
