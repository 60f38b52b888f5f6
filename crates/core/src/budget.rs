//! Stopping budgets.

use std::time::Duration;

use serde::{Deserialize, Serialize};

use crate::evaluator::EvaluationCounts;

/// How long a run may go on: a cap on **base** evaluations, on iterations, on
/// wall-clock time, or any combination (whichever is reached first stops the
/// run). The [`Executor`](crate::Executor) enforces it, in the same way for
/// every optimizer:
///
/// * **Evaluations** are exact. A run with `Budget::evaluations(n)` performs
///   exactly `n` base evaluations: the evaluator refuses the `n + 1`-th and
///   the iteration in progress ends there. An optimizer whose own fixed
///   schedule would end before the budget is reached (a Table 2 MPIO asked
///   for 20,000 evaluations) fails at once with
///   [`OptimizeError::ScheduleTooShort`](crate::OptimizeError::ScheduleTooShort)
///   instead of silently using fewer; one whose initial population does not
///   fit fails with [`OptimizeError::BudgetTooSmall`](crate::OptimizeError::BudgetTooSmall).
///   Re-creation evaluations (modified MPIO) are counted apart and not
///   charged, as the paper's Eq. 27 compares base evaluations.
/// * **Iterations** are counted from the initial population, which is
///   iteration 0: `Budget::iterations(k)` runs the initial population and `k`
///   iterations after it (generations of NSGA-II, rounds of the MPIOs).
/// * **Time** is checked after every iteration: the iteration under way when
///   the limit passes is completed.
///
/// `Budget::unlimited()` lets the optimizer's own schedule decide (an MPIO's
/// `Nc_max`); an optimizer without one fails with
/// [`OptimizeError::UnboundedBudget`](crate::OptimizeError::UnboundedBudget).
///
/// ```
/// use loft_core::{Budget, EvaluationCounts};
/// use std::time::Duration;
/// let b = Budget::evaluations(780);
/// assert_eq!(b.remaining_evaluations(EvaluationCounts { base: 700, recreations: 5 }), Some(80));
/// let b = Budget::evaluations(1000).and_iterations(20).and_time(Duration::from_secs(60));
/// assert!(b.iterations_reached(20));
/// assert!(!b.is_unlimited());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Budget {
    /// Maximum number of base evaluations, if any.
    pub max_evaluations: Option<u64>,
    /// Maximum number of iterations after the initial population, if any.
    pub max_iterations: Option<u64>,
    /// Maximum wall-clock time, if any.
    #[serde(default)]
    pub max_time: Option<Duration>,
}

impl Budget {
    /// Exactly `n` base evaluations.
    pub fn evaluations(n: u64) -> Self {
        Self {
            max_evaluations: Some(n),
            ..Self::default()
        }
    }

    /// At most `n` iterations after the initial population.
    pub fn iterations(n: u64) -> Self {
        Self {
            max_iterations: Some(n),
            ..Self::default()
        }
    }

    /// At most `limit` of wall-clock time (checked after every iteration).
    pub fn time(limit: Duration) -> Self {
        Self {
            max_time: Some(limit),
            ..Self::default()
        }
    }

    /// No limit: the optimizer's own schedule (e.g. MPIO's `Nc_max`) decides.
    pub fn unlimited() -> Self {
        Self::default()
    }

    /// Adds an iteration cap.
    pub fn and_iterations(mut self, n: u64) -> Self {
        self.max_iterations = Some(n);
        self
    }

    /// Adds an evaluation cap.
    pub fn and_evaluations(mut self, n: u64) -> Self {
        self.max_evaluations = Some(n);
        self
    }

    /// Adds a wall-clock limit.
    pub fn and_time(mut self, limit: Duration) -> Self {
        self.max_time = Some(limit);
        self
    }

    /// Whether the budget sets no limit at all.
    pub fn is_unlimited(&self) -> bool {
        self.max_evaluations.is_none() && self.max_iterations.is_none() && self.max_time.is_none()
    }

    /// Base evaluations still allowed (`None` = unlimited).
    pub fn remaining_evaluations(&self, used: EvaluationCounts) -> Option<u64> {
        self.max_evaluations.map(|m| m.saturating_sub(used.base))
    }

    /// Whether `iterations` completed iterations (after the initial
    /// population) reach the iteration cap.
    pub fn iterations_reached(&self, iterations: u64) -> bool {
        self.max_iterations.is_some_and(|m| iterations >= m)
    }
}
