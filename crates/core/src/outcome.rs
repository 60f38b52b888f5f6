//! What an optimizer returns.

use serde::{Deserialize, Serialize};

use crate::evaluator::EvaluationCounts;

/// Parts that do not make a [`Population`].
#[derive(thiserror::Error, Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum PopulationError {
    /// A row-major part whose length is not `candidates × width`.
    #[error("{part}: {len} values do not make {candidates} rows of {width}")]
    RaggedParts {
        /// Which part (`decisions` or `objective values`).
        part: &'static str,
        /// Its length.
        len: usize,
        /// The number of candidates (the length of the violations).
        candidates: usize,
        /// The row width it should have.
        width: usize,
    },
}

/// A population stored row-major: `len()` candidates, each with `dimension`
/// decision variables, `objectives` objective values and one total violation
/// (0 = feasible).
///
/// ```
/// use loft_core::Population;
/// let mut p = Population::with_capacity(2, 2, 1);
/// p.push(&[0.1, 0.2], &[1.0, 2.0], 0.0);
/// p.push(&[0.3, 0.4], &[2.0, 1.0], 0.5);
/// assert_eq!(p.len(), 2);
/// assert_eq!(p.objectives(1), &[2.0, 1.0]);
/// assert_eq!(p.objective_matrix(), &[1.0, 2.0, 2.0, 1.0]);
/// assert!(!p.is_feasible(1));
/// ```
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Population {
    dimension: usize,
    objectives: usize,
    decisions: Vec<f64>,
    objective_values: Vec<f64>,
    violations: Vec<f64>,
}

impl Population {
    /// An empty population for the given shape.
    pub fn new(dimension: usize, objectives: usize) -> Self {
        Self::with_capacity(dimension, objectives, 0)
    }

    /// An empty population with room for `capacity` candidates.
    pub fn with_capacity(dimension: usize, objectives: usize, capacity: usize) -> Self {
        Self {
            dimension,
            objectives,
            decisions: Vec::with_capacity(capacity * dimension),
            objective_values: Vec::with_capacity(capacity * objectives),
            violations: Vec::with_capacity(capacity),
        }
    }

    /// A population from row-major parts: `violations.len()` candidates,
    /// `dimension` decision values and `objectives` objective values each.
    ///
    /// # Errors
    /// [`PopulationError`] if the lengths of the parts do not fit together.
    ///
    /// ```
    /// use loft_core::Population;
    /// let p = Population::from_parts(1, 2, vec![0.5, 0.7], vec![1.0, 2.0, 3.0, 4.0], vec![0.0, 0.0])?;
    /// assert_eq!(p.objectives(1), &[3.0, 4.0]);
    /// assert!(Population::from_parts(1, 2, vec![0.5], vec![1.0, 2.0, 3.0], vec![0.0]).is_err());
    /// # Ok::<(), loft_core::PopulationError>(())
    /// ```
    pub fn from_parts(
        dimension: usize,
        objectives: usize,
        decisions: Vec<f64>,
        objective_values: Vec<f64>,
        violations: Vec<f64>,
    ) -> Result<Self, PopulationError> {
        let candidates = violations.len();
        for (part, len, width) in [
            ("decisions", decisions.len(), dimension),
            ("objective values", objective_values.len(), objectives),
        ] {
            if Some(len) != candidates.checked_mul(width) {
                return Err(PopulationError::RaggedParts {
                    part,
                    len,
                    candidates,
                    width,
                });
            }
        }
        Ok(Self {
            dimension,
            objectives,
            decisions,
            objective_values,
            violations,
        })
    }

    /// Appends a candidate.
    ///
    /// # Panics
    /// If `x` or `f` does not have the population's dimension or number of
    /// objectives (a caller's bug: rows of the wrong length would misalign
    /// every later candidate).
    pub fn push(&mut self, x: &[f64], f: &[f64], violation: f64) {
        assert_eq!(x.len(), self.dimension, "decision vector length");
        assert_eq!(f.len(), self.objectives, "objective vector length");
        self.decisions.extend_from_slice(x);
        self.objective_values.extend_from_slice(f);
        self.violations.push(violation);
    }

    /// Number of candidates.
    pub fn len(&self) -> usize {
        self.violations.len()
    }

    /// Whether there are no candidates.
    pub fn is_empty(&self) -> bool {
        self.violations.is_empty()
    }

    /// Number of decision variables.
    pub fn dimension(&self) -> usize {
        self.dimension
    }

    /// Number of objectives.
    pub fn objective_count(&self) -> usize {
        self.objectives
    }

    /// Decision vector of candidate `i`.
    pub fn decision(&self, i: usize) -> &[f64] {
        &self.decisions[i * self.dimension..(i + 1) * self.dimension]
    }

    /// Objective vector of candidate `i`.
    pub fn objectives(&self, i: usize) -> &[f64] {
        &self.objective_values[i * self.objectives..(i + 1) * self.objectives]
    }

    /// Total violation of candidate `i`.
    pub fn violation(&self, i: usize) -> f64 {
        self.violations[i]
    }

    /// Whether candidate `i` is feasible.
    pub fn is_feasible(&self, i: usize) -> bool {
        self.violations[i] == 0.0
    }

    /// All decision vectors, row-major (`len() x dimension()`).
    pub fn decision_matrix(&self) -> &[f64] {
        &self.decisions
    }

    /// All objective vectors, row-major (`len() x objective_count()`).
    pub fn objective_matrix(&self) -> &[f64] {
        &self.objective_values
    }

    /// All violations.
    pub fn violations(&self) -> &[f64] {
        &self.violations
    }

    /// The sub-population of the given indices, in that order.
    pub fn select(&self, indices: &[usize]) -> Population {
        let mut p = Population::with_capacity(self.dimension, self.objectives, indices.len());
        for &i in indices {
            p.push(self.decision(i), self.objectives(i), self.violation(i));
        }
        p
    }
}

/// The result of one optimizer run.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Outcome {
    /// The final population.
    pub population: Population,
    /// Indices (into `population`) of its first non-dominated front under
    /// constrained domination (the paper's `S1`), ascending.
    pub first_front: Vec<usize>,
    /// Evaluations performed (base and re-creations), as counted by the
    /// [`Evaluator`](crate::Evaluator).
    pub evaluations: EvaluationCounts,
    /// Iterations completed (generations, pigeon rounds).
    pub iterations: u64,
}

impl Outcome {
    /// The first front as its own population.
    pub fn front(&self) -> Population {
        self.population.select(&self.first_front)
    }
}
