//! `greenwave`: train traffic-light controllers with DDPG, as a distributed
//! actor–learner service. One binary, one subcommand per job.

mod catalog;
mod scenario_cmd;
mod simulate;

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(
    name = "greenwave",
    version,
    about = "Train traffic-light controllers with deep reinforcement learning"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run one whole scenario and print its traffic measures.
    Simulate(simulate::Args),
    /// List, show and fetch scenarios.
    #[command(subcommand)]
    Scenario(scenario_cmd::Command),
}

fn main() {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Simulate(args) => simulate::run(args),
        Command::Scenario(cmd) => scenario_cmd::run(cmd),
    };
    if let Err(e) = result {
        eprintln!("error: {e:#}");
        std::process::exit(1);
    }
}
