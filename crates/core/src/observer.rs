//! Observing a run iteration by iteration.

use crate::evaluator::EvaluationCounts;
use crate::outcome::Population;

/// A read-only view of an optimizer's population after one iteration.
#[derive(Debug, Clone, Copy)]
pub struct IterationView<'a> {
    /// Iterations completed so far (1 after the first).
    pub iteration: u64,
    /// Evaluations used so far.
    pub evaluations: EvaluationCounts,
    /// Number of decision variables.
    pub dimension: usize,
    /// Number of objectives.
    pub objectives: usize,
    /// Decision vectors, row-major.
    pub decisions: &'a [f64],
    /// Objective vectors, row-major.
    pub objective_values: &'a [f64],
    /// Total violation per candidate.
    pub violations: &'a [f64],
}

impl<'a> IterationView<'a> {
    /// The view of a whole [`Population`] after iteration `iteration`, with
    /// the evaluations used so far (what an optimizer that keeps its
    /// candidates in a `Population` reports to its observer).
    ///
    /// ```
    /// use loft_core::{EvaluationCounts, IterationView, Population};
    /// let mut population = Population::with_capacity(2, 1, 2);
    /// population.push(&[0.1, 0.2], &[3.0], 0.0);
    /// let counts = EvaluationCounts { base: 1, recreations: 0 };
    /// let view = IterationView::of_population(1, counts, &population);
    /// assert_eq!((view.len(), view.dimension, view.objectives), (1, 2, 1));
    /// assert_eq!(view.objectives_of(0), &[3.0]);
    /// ```
    pub fn of_population(
        iteration: u64,
        evaluations: EvaluationCounts,
        population: &'a Population,
    ) -> Self {
        Self {
            iteration,
            evaluations,
            dimension: population.dimension(),
            objectives: population.objective_count(),
            decisions: population.decision_matrix(),
            objective_values: population.objective_matrix(),
            violations: population.violations(),
        }
    }

    /// Number of candidates in view.
    pub fn len(&self) -> usize {
        self.violations.len()
    }

    /// Whether the view is empty.
    pub fn is_empty(&self) -> bool {
        self.violations.is_empty()
    }

    /// Objective vector of candidate `i`.
    pub fn objectives_of(&self, i: usize) -> &[f64] {
        &self.objective_values[i * self.objectives..(i + 1) * self.objectives]
    }
}

/// Called by an optimizer after every iteration. The default does nothing, so
/// an observer overrides only what it needs; the harness uses one to record
/// indicator-versus-evaluations curves.
///
/// ```
/// use loft_core::{IterationView, Observer};
/// struct Count(u64);
/// impl Observer for Count {
///     fn observe(&mut self, _view: &IterationView<'_>) { self.0 += 1; }
/// }
/// ```
pub trait Observer {
    /// Receives the population after an iteration.
    fn observe(&mut self, view: &IterationView<'_>) {
        let _ = view;
    }
}

/// An observer that ignores everything.
#[derive(Debug, Clone, Copy, Default)]
pub struct NoopObserver;

impl Observer for NoopObserver {}

/// An observer that keeps, after every iteration, the evaluation count and
/// a copy of the objective matrix and violations (for curves and tests).
#[derive(Debug, Clone, Default)]
pub struct RecordingObserver {
    /// One entry per iteration: (iteration, evaluations, objectives row-major, violations).
    pub snapshots: Vec<Snapshot>,
}

/// One recorded iteration of [`RecordingObserver`].
#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot {
    /// Iterations completed.
    pub iteration: u64,
    /// Evaluations used.
    pub evaluations: EvaluationCounts,
    /// Number of objectives.
    pub objectives: usize,
    /// Objective vectors, row-major.
    pub objective_values: Vec<f64>,
    /// Decision vectors, row-major.
    pub decisions: Vec<f64>,
    /// Total violation per candidate.
    pub violations: Vec<f64>,
}

impl Observer for RecordingObserver {
    fn observe(&mut self, view: &IterationView<'_>) {
        self.snapshots.push(Snapshot {
            iteration: view.iteration,
            evaluations: view.evaluations,
            objectives: view.objectives,
            objective_values: view.objective_values.to_vec(),
            decisions: view.decisions.to_vec(),
            violations: view.violations.to_vec(),
        });
    }
}
