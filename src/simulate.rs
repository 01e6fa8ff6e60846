//! `greenwave simulate`: one whole scenario on one backend.

use anyhow::Result;

#[derive(clap::Args)]
pub struct Args {
    /// Built-in name, cached name (resco/cologne8) or folder.
    #[arg(long)]
    pub scenario: String,
}

pub fn run(_args: Args) -> Result<()> {
    anyhow::bail!("not yet")
}
