//! `greenwave`: train traffic-light controllers with DDPG, as a distributed
//! actor–learner service. One binary, one subcommand per job.

use common::catalog;
mod compare;
mod corpus;
mod engine_support;
mod experiment;
mod explain;
mod export;
mod published;
mod report;
mod scenario_cmd;
mod serve;
mod simulate;
mod sumo_options;
mod timing_flags;
mod train;
mod trained;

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
    /// Train on one machine: a learner plus N worker processes on loopback
    /// (300 episodes unless --episodes or --config says otherwise).
    Train(train::Args),
    /// Run a learner: replay buffer, networks, gamma schedule, gRPC server.
    Learner(serve::LearnerArgs),
    /// Run a worker against a learner (on this or another machine).
    Worker(serve::WorkerArgs),
    /// Ask a learner for its training status.
    Status(serve::StatusArgs),
    /// Run one whole scenario and print its traffic measures.
    Simulate(simulate::Args),
    /// Built-in engine against Eclipse SUMO: same scenario and seeds, measures side by side.
    Compare(compare::Args),
    /// Compare algorithms: repeated trainings, results, summary and report.
    Experiment(experiment::Args),
    /// Figures, tables and report.html from finished runs' state directories.
    Report(report::Args),
    /// Write a trained DDPG actor or DQN network as safetensors plus a JSON sidecar (inputs, outputs).
    Export(export::Args),
    /// List, show and fetch scenarios.
    #[command(subcommand)]
    Scenario(scenario_cmd::Command),
}

fn main() {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Train(args) => train::run(args),
        Command::Learner(args) => serve::learner(args),
        Command::Worker(args) => serve::worker(args),
        Command::Status(args) => serve::status(args),
        Command::Simulate(args) => simulate::run(args),
        Command::Scenario(cmd) => scenario_cmd::run(cmd),
        Command::Export(args) => export::run(args),
        Command::Experiment(args) => experiment::run(args),
        Command::Report(args) => report::run(args),
        Command::Compare(args) => compare::run(args),
    };
    if let Err(e) = result {
        eprintln!("error: {e:#}");
        std::process::exit(1);
    }
}
