//! The central evaluation counter ([`Evaluator`]) and the non-finite policy.
//!
//! Budgets are stated in evaluations (the paper's Eq. 27), so the count must
//! not depend on each algorithm's own bookkeeping: every optimizer of loft
//! evaluates through one [`Evaluator`], which the
//! [`Executor`](crate::Executor) creates, and the [`Outcome`](crate::Outcome)
//! reports its counts. One evaluation is: check the budget and the decision
//! vector, count, call the problem (a panic in it becomes an error), check
//! that every value is finite (or apply the policy), copy the values out.

use std::panic::{catch_unwind, AssertUnwindSafe};

use serde::{Deserialize, Serialize};

use crate::bounds::Bounds;
use crate::error::{EvaluationError, ProblemError};
use crate::problem::{total_violation, Evaluation, Problem};

/// What to do with a NaN or infinite objective or constraint value.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[non_exhaustive]
pub enum NonFinitePolicy {
    /// Fail the run with [`EvaluationError::NonFinite`] naming the evaluation (default).
    #[default]
    Error,
    /// Keep the candidate as an infeasible point: every non-finite objective
    /// or constraint value becomes `f64::MAX` and the total violation is
    /// `f64::MAX`, with or without constraints, so constrained domination
    /// ranks it behind every point with a smaller violation.
    MarkInfeasible,
}

/// Evaluations performed, split as the paper's comparison needs it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct EvaluationCounts {
    /// Evaluations of the algorithm's schedule (the budget of Eq. 27).
    pub base: u64,
    /// Extra evaluations spent re-creating infeasible candidates (modified
    /// MPIO, \[A13\] in `docs/paper-reading.md`); never charged to the budget.
    pub recreations: u64,
}

impl EvaluationCounts {
    /// `base + recreations`.
    pub fn total(&self) -> u64 {
        self.base + self.recreations
    }
}

/// Evaluates a problem on behalf of an optimizer and counts every evaluation.
///
/// The problem's shape (dimension, objective and constraint counts, bounds)
/// is read once, at construction; values are copied into the caller's rows,
/// which must have that shape.
///
/// ```
/// use loft_core::{Bounds, EvaluationError, Evaluator, FnProblem};
/// let p = FnProblem::new("p", Bounds::unit(1)?, 2, |x, f| { f[0] = x[0]; f[1] = 1.0 / x[0]; })?;
/// let mut ev = Evaluator::new(&p)?.with_budget(Some(2));
/// let mut f = [0.0; 2];
/// assert_eq!(ev.evaluate(&[0.5], &mut f, &mut [])?, 0.0); // returns the violation
/// assert_eq!(f, [0.5, 2.0]);
/// // 1/0 is infinite: the default policy names the evaluation.
/// let err = ev.evaluate(&[0.0], &mut f, &mut []).unwrap_err();
/// assert!(err.to_string().contains("evaluation 2"));
/// // The budget of 2 base evaluations is used up: the third is refused.
/// assert_eq!(ev.evaluate(&[0.5], &mut f, &mut []), Err(EvaluationError::BudgetExhausted { limit: 2 }));
/// assert_eq!(ev.counts().base, 2);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub struct Evaluator<'p> {
    problem: &'p dyn Problem,
    dimension: usize,
    objective_count: usize,
    constraint_count: usize,
    policy: NonFinitePolicy,
    budget: Option<u64>,
    counts: EvaluationCounts,
    scratch: Evaluation,
}

impl<'p> Evaluator<'p> {
    /// An evaluator for `problem` with the default policy
    /// ([`NonFinitePolicy::Error`]) and no budget.
    ///
    /// # Errors
    /// [`ProblemError::NoObjectives`] or [`ProblemError::BoundsDimensionMismatch`]
    /// if the problem is malformed.
    pub fn new(problem: &'p dyn Problem) -> Result<Self, ProblemError> {
        validate_problem(problem)?;
        let (objective_count, constraint_count) =
            (problem.objective_count(), problem.constraint_count());
        Ok(Self {
            problem,
            dimension: problem.dimension(),
            objective_count,
            constraint_count,
            policy: NonFinitePolicy::Error,
            budget: None,
            counts: EvaluationCounts::default(),
            scratch: Evaluation::new(objective_count, constraint_count),
        })
    }

    /// Sets the non-finite policy.
    pub fn with_policy(mut self, policy: NonFinitePolicy) -> Self {
        self.policy = policy;
        self
    }

    /// Limits the base evaluations (`None` = no limit): once `limit` are
    /// done, [`evaluate`](Self::evaluate) refuses with
    /// [`EvaluationError::BudgetExhausted`]. Re-creations are not limited.
    pub fn with_budget(mut self, limit: Option<u64>) -> Self {
        self.budget = limit;
        self
    }

    /// The problem evaluated.
    pub fn problem(&self) -> &'p dyn Problem {
        self.problem
    }

    /// The problem's bounds.
    pub fn bounds(&self) -> &'p Bounds {
        self.problem.bounds()
    }

    /// The problem's number of decision variables (read at construction).
    pub fn dimension(&self) -> usize {
        self.dimension
    }

    /// The problem's number of objectives (read at construction).
    pub fn objective_count(&self) -> usize {
        self.objective_count
    }

    /// The problem's number of constraints (read at construction).
    pub fn constraint_count(&self) -> usize {
        self.constraint_count
    }

    /// Evaluations so far.
    pub fn counts(&self) -> EvaluationCounts {
        self.counts
    }

    /// Base evaluations the budget still allows (`None` = unlimited).
    pub fn remaining(&self) -> Option<u64> {
        self.budget
            .map(|limit| limit.saturating_sub(self.counts.base))
    }

    /// Whether the budget's base evaluations are used up.
    pub fn is_exhausted(&self) -> bool {
        self.remaining() == Some(0)
    }

    /// Evaluates `x`, charged to the base budget: writes its objective values
    /// into `objectives` and its constraint values into `constraints` (the
    /// problem's counts; `&mut []` without constraints) and returns its total
    /// violation (0 = feasible; `f64::MAX` for a point the
    /// [`NonFinitePolicy::MarkInfeasible`] policy marked).
    ///
    /// # Errors
    /// [`EvaluationError::BudgetExhausted`] once the budget is used up (the
    /// point is not evaluated); [`ProblemError::DimensionMismatch`] for a
    /// wrong-length `x` and [`ProblemError::ShapeChanged`] for rows that do
    /// not have the problem's shape (wrapped; neither is counted); the
    /// problem's own error; [`EvaluationError::Panicked`] if it panicked;
    /// [`EvaluationError::NonFinite`] under the default policy.
    pub fn evaluate(
        &mut self,
        x: &[f64],
        objectives: &mut [f64],
        constraints: &mut [f64],
    ) -> Result<f64, EvaluationError> {
        if let Some(limit) = self.budget {
            if self.counts.base >= limit {
                return Err(EvaluationError::BudgetExhausted { limit });
            }
        }
        self.check_shape(x, objectives, constraints)?;
        self.counts.base += 1;
        self.call(x, objectives, constraints)
    }

    /// As [`evaluate`](Self::evaluate), charged to the re-creation counter
    /// (never refused by the budget).
    ///
    /// # Errors
    /// As [`evaluate`](Self::evaluate), but never `BudgetExhausted`.
    pub fn evaluate_recreation(
        &mut self,
        x: &[f64],
        objectives: &mut [f64],
        constraints: &mut [f64],
    ) -> Result<f64, EvaluationError> {
        self.check_shape(x, objectives, constraints)?;
        self.counts.recreations += 1;
        self.call(x, objectives, constraints)
    }

    fn check_shape(&self, x: &[f64], f: &[f64], g: &[f64]) -> Result<(), ProblemError> {
        if x.len() != self.dimension {
            return Err(ProblemError::DimensionMismatch {
                expected: self.dimension,
                got: x.len(),
            });
        }
        for (what, expected, got) in [
            ("objective count", self.objective_count, f.len()),
            ("constraint count", self.constraint_count, g.len()),
        ] {
            if got != expected {
                return Err(ProblemError::ShapeChanged {
                    problem: self.problem.name().to_string(),
                    what,
                    expected,
                    got,
                });
            }
        }
        Ok(())
    }

    /// The counted part of an evaluation: the call, the finiteness check, the copy.
    fn call(&mut self, x: &[f64], f: &mut [f64], g: &mut [f64]) -> Result<f64, EvaluationError> {
        let (problem, scratch) = (self.problem, &mut self.scratch);
        // Catching costs nothing on the path that does not panic; after a
        // panic the scratch may be half written, and the run ends with the error.
        catch_unwind(AssertUnwindSafe(|| problem.evaluate(x, scratch))).map_err(|payload| {
            EvaluationError::Panicked {
                problem: problem.name().to_string(),
                evaluation: self.counts.total(),
                message: panic_message(payload.as_ref()),
            }
        })??;
        let finite = |v: &[f64]| v.iter().all(|v| v.is_finite());
        let marked = if finite(self.scratch.objectives()) && finite(self.scratch.constraints()) {
            false
        } else {
            self.apply_policy()?;
            true
        };
        f.copy_from_slice(self.scratch.objectives());
        if !g.is_empty() {
            g.copy_from_slice(self.scratch.constraints());
        }
        Ok(if marked { f64::MAX } else { total_violation(g) })
    }

    /// The [`NonFinitePolicy`] for a scratch holding a non-finite value.
    fn apply_policy(&mut self) -> Result<(), EvaluationError> {
        let (f, g) = self.scratch.split_mut();
        match self.policy {
            NonFinitePolicy::Error => {
                let (what, values) = match f.iter().any(|v| !v.is_finite()) {
                    true => ("objective", &*f),
                    false => ("constraint", &*g),
                };
                let index = values.iter().position(|v| !v.is_finite()).unwrap_or(0);
                Err(EvaluationError::NonFinite {
                    problem: self.problem.name().to_string(),
                    evaluation: self.counts.total(),
                    what,
                    index,
                    value: values[index],
                })
            }
            NonFinitePolicy::MarkInfeasible => {
                for v in f.iter_mut().chain(g.iter_mut()) {
                    if !v.is_finite() {
                        *v = f64::MAX;
                    }
                }
                Ok(())
            }
        }
    }
}

/// The message of a panic payload (a `&str` or a `String`, as `panic!` makes them).
fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "(a panic without a message)".into())
}

/// Checks the shape of a problem: at least one objective, as many bounds as variables.
///
/// # Errors
/// [`ProblemError::NoObjectives`] or [`ProblemError::BoundsDimensionMismatch`].
pub(crate) fn validate_problem(problem: &dyn Problem) -> Result<(), ProblemError> {
    if problem.objective_count() == 0 {
        return Err(ProblemError::NoObjectives {
            problem: problem.name().to_string(),
        });
    }
    if problem.bounds().len() != problem.dimension() {
        return Err(ProblemError::BoundsDimensionMismatch {
            problem: problem.name().to_string(),
            dimension: problem.dimension(),
            bounds: problem.bounds().len(),
        });
    }
    Ok(())
}
