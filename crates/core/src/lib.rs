//! # loft-core
//!
//! The shared vocabulary of loft. Every optimizer in the workspace solves a
//! [`Problem`] and is a [`Solver`], driven by the one [`Executor`]; the
//! harness and the UAV flocking simulator meet the algorithms only through
//! the object-safe [`Optimizer`] trait, which every solver implements.
//!
//! * [`Problem`]: a multi-objective **minimisation** problem over a box of real
//!   variables ([`Bounds`]), with optional inequality constraints `g_k(x) <= 0`.
//! * [`FnProblem`], [`FnProblemWithConstraints`]: closure adapters, to plug in
//!   objectives without writing a struct.
//! * [`Evaluator`]: the one place where evaluations are performed, checked
//!   (dimensions, non-finite values, panics) and counted, and where the
//!   budget's evaluations are enforced.
//! * [`Solver`] and [`Executor`]: an optimizer is an initial step and a
//!   per-iteration step over its own state; the executor owns the run loop,
//!   the [`Budget`] (evaluations, iterations, time), the [`Observer`]s (which
//!   may stop a run, see [`stopping`]), the [`Termination`] reason and the
//!   [`Outcome`] with its constrained first front.
//! * [`seeding`]: the named portable generator [`LoftRng`] and stream derivation
//!   from `(seed, index, ...)` so that parallel work is identical for any thread count.
//!
//! ## A problem of your own, solved
//!
//! ```
//! use loft_core::{Bounds, Evaluator, FnProblem};
//!
//! // Schaffer's problem N.1: minimise x^2 and (x - 2)^2 on [-10, 10].
//! let problem = FnProblem::new("schaffer", Bounds::uniform(1, -10.0, 10.0)?, 2, |x, f| {
//!     f[0] = x[0] * x[0];
//!     f[1] = (x[0] - 2.0) * (x[0] - 2.0);
//! })?;
//!
//! let mut evaluator = Evaluator::new(&problem)?;
//! let mut f = [0.0; 2];
//! let violation = evaluator.evaluate(&[1.0], &mut f, &mut [])?;
//! assert_eq!((f, violation), ([1.0, 1.0], 0.0));
//! assert_eq!(evaluator.counts().base, 1);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! Any optimizer of the workspace (`loft_nsga2::Nsga2`, `loft_mpio::BasicMpio`,
//! `loft_hmpio::ModifiedMpio`) solves it with
//! `optimizer.run(&problem, Budget::evaluations(n), seed, &mut NoopObserver)`.
//!
//! ## NaN policy
//!
//! Non-finite objective or constraint values are an error by default
//! ([`EvaluationError::NonFinite`], naming the evaluation, the value and where it
//! occurred); they are never silently sorted. [`NonFinitePolicy::MarkInfeasible`]
//! is the one alternative: the candidate is kept as an infeasible point.
#![warn(missing_docs)]
#![forbid(unsafe_code)]

mod bounds;
mod budget;
mod counting;
mod error;
mod evaluator;
mod executor;
mod fn_problem;
mod format;
mod observer;
mod outcome;
mod problem;
mod rows;
pub mod seeding;
mod solver;
pub mod stopping;

/// The `rand` crate loft is built on (its traits appear in the seeding and
/// operator APIs), re-exported so that a user's code names the same version.
pub use rand;

pub use bounds::Bounds;
pub use budget::Budget;
pub use counting::CountingProblem;
pub use error::{EvaluationError, OptimizeError, PopulationError, ProblemError};
pub use evaluator::{EvaluationCounts, Evaluator, NonFinitePolicy};
pub use executor::{Executor, Optimizer};
pub use fn_problem::{FnProblem, FnProblemWithConstraints};
pub use format::shortest_decimal;
pub use observer::{
    Control, IterationRecord, IterationView, NoopObserver, Observer, RecordingObserver,
};
pub use outcome::{Outcome, Population, PopulationRef, Termination};
pub use problem::{total_violation, Evaluation, Problem};
pub use rows::{delete_rows, row, row_mut};
pub use seeding::{derive_seed, rng_from_seed, stream, LoftRng};
pub use solver::{refused_as_none, Context, Schedule, Solver, Step};
