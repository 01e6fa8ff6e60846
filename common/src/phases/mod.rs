//! The `phases` control mode, acyclic phase selection (RESCO's and
//! sumo-rl's): every decision interval (10 s by default) each controlled
//! junction picks its next green among its program's green phases, from
//! its lane-area detectors' counts; the program's own inter-phases play on
//! a change and min/max-green guards bound each green. `greenwave train`
//! trains `dqn` in this mode by default.
//!
//! - [`program`]: a program's green phases, what plays between them, and
//!   the timing guards;
//! - [`pressure`]: max-pressure's and greedy's scores of a green;
//! - [`features`]: what a learner sees of a junction, one row per green;
//! - [`qnet`]: the `dqn` network as workers run it;
//! - [`starvation`]: the `--max-red` bound on a movement's red.

pub mod features;
pub mod pressure;
pub mod program;
pub mod qnet;
pub mod starvation;
