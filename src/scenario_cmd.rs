//! `greenwave scenario list|show|fetch`.

use anyhow::Result;
use clap::Subcommand;

#[derive(Subcommand)]
pub enum Command {
    /// List built-in and cached scenarios.
    List,
}

pub fn run(cmd: Command) -> Result<()> {
    match cmd {
        Command::List => anyhow::bail!("not yet"),
    }
}
