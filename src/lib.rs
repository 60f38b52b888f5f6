//! # loft
//!
//! Multi-objective optimizers and the UAV flocking problem of Qiu & Duan,
//! "A multi-objective pigeon-inspired optimization approach to UAV distributed
//! flocking among obstacles". This facade re-exports the workspace's crates
//! under one name, and adds a one-call entry point, [`minimize`], and a
//! [`prelude`].
//!
//! ```
//! use loft::prelude::*;
//!
//! // Schaffer's problem N.1: minimise x² and (x − 2)² on [−10, 10].
//! let problem = FnProblem::new("schaffer", Bounds::uniform(1, -10.0, 10.0)?, 2, |x, f| {
//!     f[0] = x[0] * x[0];
//!     f[1] = (x[0] - 2.0) * (x[0] - 2.0);
//! })?;
//! let nsga2 = Nsga2::new(Nsga2Params::new().population(20))?;
//! let outcome = loft::minimize(&problem, &nsga2, Budget::evaluations(2_000), 42)?;
//! assert_eq!(outcome.evaluations.base, 2_000);
//! // The Pareto set of Schaffer N.1 is [0, 2].
//! let front = outcome.feasible_front();
//! assert!(front.decision_matrix().iter().all(|x| (-0.05..=2.05).contains(x)));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! ## Features
//!
//! The default feature `cli` builds the `loft` command line and the
//! experiment harness ([`harness`]: comparisons, statistics, reports, plots).
//! A library that only optimizes depends on
//! `loft = { version = "0.1", default-features = false }`: the optimizers,
//! the Pareto tools, the indicators, the benchmark problems and the UAV
//! simulator, without the command-line and plotting dependencies.
//!
//! ## Random numbers
//!
//! [`rand`] is the version of the `rand` crate loft uses (its traits appear
//! in the optimizers' operator APIs): use `loft::rand` rather than adding a
//! `rand` dependency of another major version.
#![warn(missing_docs)]
#![forbid(unsafe_code)]

pub use loft_core as core;
pub use loft_core::rand;
pub use loft_flock as flock;
#[cfg(feature = "cli")]
pub use loft_harness as harness;
pub use loft_hmpio as hmpio;
pub use loft_indicators as indicators;
pub use loft_mpio as mpio;
pub use loft_nsga2 as nsga2;
pub use loft_pareto as pareto;
pub use loft_problems as problems;

use loft_core::{Budget, NoopObserver, OptimizeError, Optimizer, Outcome, Problem};

/// Minimises `problem` with `optimizer` within `budget`, from `seed`: the
/// one-call form of [`Optimizer::run`] without an observer.
///
/// # Errors
/// As [`Optimizer::run`]: a malformed or unsupported problem, a budget the
/// optimizer cannot honour exactly, a failed evaluation.
pub fn minimize(
    problem: &dyn Problem,
    optimizer: &dyn Optimizer,
    budget: Budget,
    seed: u64,
) -> Result<Outcome, OptimizeError> {
    optimizer.run(problem, budget, seed, &mut NoopObserver)
}

/// The names most programs need: `use loft::prelude::*;`.
pub mod prelude {
    pub use crate::minimize;
    pub use loft_core::stopping::{Stagnation, Target};
    pub use loft_core::{
        Bounds, Budget, Control, Evaluation, EvaluationError, FnProblem, FnProblemWithConstraints,
        IterationView, NoopObserver, Observer, OptimizeError, Optimizer, Outcome, Population,
        Problem, RecordingObserver, Solver, Termination,
    };
    pub use loft_hmpio::{ModifiedMpio, ModifiedMpioParams};
    pub use loft_indicators::{hypervolume, igd, igd_plus};
    pub use loft_mpio::{BasicMpio, MpioParams};
    pub use loft_nsga2::{Nsga2, Nsga2Params};
}

/// The README's Rust snippets, compiled and run as doc tests against the
/// facade paths a user of `loft` depends on.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
