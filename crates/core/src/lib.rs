//! # loft-core
//!
//! The shared vocabulary of loft. Every optimizer in the workspace solves a
//! [`Problem`] and is itself an [`Optimizer`]; the harness and the UAV flocking
//! simulator meet the algorithms only through these two traits.
//!
//! * [`Problem`]: a multi-objective **minimisation** problem over a box of real
//!   variables ([`Bounds`]), with optional inequality constraints `g_k(x) <= 0`.
//! * [`FnProblem`]: a closure adapter, to plug in objectives without writing a struct.
//! * [`Evaluator`]: the one place where evaluations are performed, checked
//!   (dimensions, non-finite values) and counted. Budgets are in evaluations
//!   (the paper's Eq. 27), so every optimizer evaluates through it.
//! * [`Optimizer`], [`Budget`], [`Outcome`], [`Population`], [`Observer`].
//! * [`seeding`]: the named portable generator [`LoftRng`] and stream derivation
//!   from `(seed, index, ...)` so that parallel work is identical for any thread count.
//!
//! ## Plugging in a custom two-objective problem
//!
//! ```
//! use loft_core::{Bounds, FnProblem, Evaluator, Evaluation, Problem};
//!
//! // Schaffer's problem N.1: minimise x^2 and (x - 2)^2 on [-10, 10].
//! let problem = FnProblem::new("schaffer", Bounds::uniform(1, -10.0, 10.0)?, 2, |x, f| {
//!     f[0] = x[0] * x[0];
//!     f[1] = (x[0] - 2.0) * (x[0] - 2.0);
//! })?;
//!
//! let mut evaluator = Evaluator::new(&problem)?;
//! let mut out = Evaluation::for_problem(&problem);
//! evaluator.evaluate(&[1.0], &mut out)?;
//! assert_eq!(out.objectives(), &[1.0, 1.0]);
//! assert_eq!(evaluator.counts().base, 1);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! ## NaN policy
//!
//! Non-finite objective or constraint values are an error by default
//! ([`EvaluationError::NonFinite`], naming the evaluation, the value and where it
//! occurred); they are never silently sorted. [`NonFinitePolicy::MarkInfeasible`]
//! is the one alternative: the candidate is kept but made the worst infeasible point.
#![warn(missing_docs)]
#![forbid(unsafe_code)]

mod bounds;
mod budget;
mod error;
mod evaluator;
mod fn_problem;
mod observer;
mod optimizer;
mod outcome;
mod problem;
mod rows;
pub mod seeding;

pub use bounds::Bounds;
pub use budget::Budget;
pub use error::{EvaluationError, OptimizeError, ProblemError};
pub use evaluator::{CountingProblem, EvaluationCounts, Evaluator, NonFinitePolicy};
pub use fn_problem::{FnProblem, FnProblemWithConstraints};
pub use observer::{IterationView, NoopObserver, Observer, RecordingObserver, Snapshot};
pub use optimizer::Optimizer;
pub use outcome::{Outcome, Population, PopulationError};
pub use problem::{total_violation, Evaluation, Problem};
pub use rows::copy_row;
pub use seeding::{derive_seed, rng_from_seed, stream, LoftRng};
