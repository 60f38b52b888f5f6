//! What a run returns: the final [`Population`] and the [`Outcome`] around it.

use std::io::{self, Write};

use loft_pareto::{constrained_non_dominated_sort, ObjectiveMatrix, SortAlgorithm};
use serde::{Deserialize, Serialize};

use crate::error::{OptimizeError, PopulationError};
use crate::evaluator::EvaluationCounts;
use crate::format::shortest_decimal;
use crate::rows::row;

/// A population stored row-major: `len()` candidates, each with `dimension`
/// decision variables, `objective_count` objective values, `constraint_count`
/// constraint values `g_k(x)` and one total violation (0 = feasible).
///
/// ```
/// use loft_core::Population;
/// let mut p = Population::with_capacity(2, 2, 1, 2);
/// p.push(&[0.1, 0.2], &[1.0, 2.0], &[-0.5], 0.0);
/// p.push(&[0.3, 0.4], &[2.0, 1.0], &[0.5], 0.5);
/// assert_eq!(p.len(), 2);
/// assert_eq!(p.objectives(1), &[2.0, 1.0]);
/// assert_eq!(p.constraints(1), &[0.5]);
/// assert_eq!(p.objective_matrix(), &[1.0, 2.0, 2.0, 1.0]);
/// assert!(!p.is_feasible(1));
/// ```
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(try_from = "UncheckedPopulation")]
pub struct Population {
    dimension: usize,
    objective_count: usize,
    constraint_count: usize,
    decisions: Vec<f64>,
    objective_values: Vec<f64>,
    constraint_values: Vec<f64>,
    violations: Vec<f64>,
}

/// The serialized form of [`Population`], checked by
/// [`Population::from_parts`] on the way in.
#[derive(Deserialize)]
struct UncheckedPopulation {
    dimension: usize,
    objective_count: usize,
    constraint_count: usize,
    decisions: Vec<f64>,
    objective_values: Vec<f64>,
    constraint_values: Vec<f64>,
    violations: Vec<f64>,
}

impl TryFrom<UncheckedPopulation> for Population {
    type Error = PopulationError;
    fn try_from(raw: UncheckedPopulation) -> Result<Self, PopulationError> {
        Population::from_parts(
            raw.dimension,
            raw.objective_count,
            raw.constraint_count,
            raw.decisions,
            raw.objective_values,
            raw.constraint_values,
            raw.violations,
        )
    }
}

impl Population {
    /// An empty population for the given shape.
    pub fn new(dimension: usize, objective_count: usize, constraint_count: usize) -> Self {
        Self::with_capacity(dimension, objective_count, constraint_count, 0)
    }

    /// An empty population with room for `capacity` candidates.
    pub fn with_capacity(
        dimension: usize,
        objective_count: usize,
        constraint_count: usize,
        capacity: usize,
    ) -> Self {
        Self {
            dimension,
            objective_count,
            constraint_count,
            decisions: Vec::with_capacity(capacity * dimension),
            objective_values: Vec::with_capacity(capacity * objective_count),
            constraint_values: Vec::with_capacity(capacity * constraint_count),
            violations: Vec::with_capacity(capacity),
        }
    }

    /// A population from row-major parts: `violations.len()` candidates,
    /// with `dimension` decision values, `objective_count` objective values
    /// and `constraint_count` constraint values each.
    ///
    /// # Errors
    /// [`PopulationError`] if the lengths of the parts do not fit together.
    ///
    /// ```
    /// use loft_core::Population;
    /// let p = Population::from_parts(1, 2, 0, vec![0.5, 0.7], vec![1.0, 2.0, 3.0, 4.0], vec![], vec![0.0, 0.0])?;
    /// assert_eq!(p.objectives(1), &[3.0, 4.0]);
    /// assert!(Population::from_parts(1, 2, 0, vec![0.5], vec![1.0, 2.0, 3.0], vec![], vec![0.0]).is_err());
    /// # Ok::<(), loft_core::PopulationError>(())
    /// ```
    pub fn from_parts(
        dimension: usize,
        objective_count: usize,
        constraint_count: usize,
        decisions: Vec<f64>,
        objective_values: Vec<f64>,
        constraint_values: Vec<f64>,
        violations: Vec<f64>,
    ) -> Result<Self, PopulationError> {
        let candidates = violations.len();
        for (part, len, width) in [
            ("decisions", decisions.len(), dimension),
            ("objective values", objective_values.len(), objective_count),
            (
                "constraint values",
                constraint_values.len(),
                constraint_count,
            ),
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
            objective_count,
            constraint_count,
            decisions,
            objective_values,
            constraint_values,
            violations,
        })
    }

    /// Appends a candidate.
    ///
    /// # Panics
    /// If a row does not have the population's width (a caller's bug: rows
    /// of the wrong length would misalign every later candidate).
    pub fn push(&mut self, x: &[f64], f: &[f64], g: &[f64], violation: f64) {
        assert_eq!(x.len(), self.dimension, "decision vector length");
        assert_eq!(f.len(), self.objective_count, "objective vector length");
        assert_eq!(g.len(), self.constraint_count, "constraint vector length");
        self.decisions.extend_from_slice(x);
        self.objective_values.extend_from_slice(f);
        self.constraint_values.extend_from_slice(g);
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
        self.objective_count
    }

    /// Number of constraints.
    pub fn constraint_count(&self) -> usize {
        self.constraint_count
    }

    /// Decision vector of candidate `i`.
    pub fn decision(&self, i: usize) -> &[f64] {
        row(&self.decisions, i, self.dimension)
    }

    /// Objective vector of candidate `i`.
    pub fn objectives(&self, i: usize) -> &[f64] {
        row(&self.objective_values, i, self.objective_count)
    }

    /// Constraint values `g_k` of candidate `i` (feasible iff all `<= 0`).
    pub fn constraints(&self, i: usize) -> &[f64] {
        row(&self.constraint_values, i, self.constraint_count)
    }

    /// Total violation of candidate `i`.
    pub fn violation(&self, i: usize) -> f64 {
        self.violations[i]
    }

    /// Whether candidate `i` is feasible.
    pub fn is_feasible(&self, i: usize) -> bool {
        self.violations[i] == 0.0
    }

    /// All decision vectors, row-major (`len() × dimension()`).
    pub fn decision_matrix(&self) -> &[f64] {
        &self.decisions
    }

    /// All objective vectors, row-major (`len() × objective_count()`).
    pub fn objective_matrix(&self) -> &[f64] {
        &self.objective_values
    }

    /// All constraint values, row-major (`len() × constraint_count()`).
    pub fn constraint_matrix(&self) -> &[f64] {
        &self.constraint_values
    }

    /// All violations.
    pub fn violations(&self) -> &[f64] {
        &self.violations
    }

    /// The sub-population of the given indices, in that order.
    pub fn select(&self, indices: &[usize]) -> Population {
        let mut p = Population::with_capacity(
            self.dimension,
            self.objective_count,
            self.constraint_count,
            indices.len(),
        );
        for &i in indices {
            p.push(
                self.decision(i),
                self.objectives(i),
                self.constraints(i),
                self.violation(i),
            );
        }
        p
    }

    /// Writes the population as CSV: a header `x0..,f0..,g0..,violation`
    /// and one row per candidate, every number in its shortest decimal form
    /// that reads back exactly.
    ///
    /// # Errors
    /// The writer's error.
    ///
    /// ```
    /// use loft_core::Population;
    /// let mut p = Population::new(1, 2, 0);
    /// p.push(&[0.5], &[0.5, 0.25], &[], 0.0);
    /// let mut csv = Vec::new();
    /// p.write_csv(&mut csv)?;
    /// assert_eq!(String::from_utf8(csv).unwrap(), "x0,f0,f1,violation\n0.5,0.5,0.25,0\n");
    /// # Ok::<(), std::io::Error>(())
    /// ```
    pub fn write_csv<W: Write>(&self, mut out: W) -> io::Result<()> {
        let mut header: Vec<String> = (0..self.dimension).map(|j| format!("x{j}")).collect();
        header.extend((0..self.objective_count).map(|k| format!("f{k}")));
        header.extend((0..self.constraint_count).map(|k| format!("g{k}")));
        header.push("violation".into());
        writeln!(out, "{}", header.join(","))?;
        for i in 0..self.len() {
            let cells: Vec<String> = self
                .decision(i)
                .iter()
                .chain(self.objectives(i))
                .chain(self.constraints(i))
                .chain(std::iter::once(&self.violations[i]))
                .map(|&v| shortest_decimal(v))
                .collect();
            writeln!(out, "{}", cells.join(","))?;
        }
        Ok(())
    }
}

/// A borrowed view of a population: the rows of a [`Population`], or of a
/// solver's own buffers (see [`Solver::population`](crate::Solver::population)).
#[derive(Debug, Clone, Copy)]
pub struct PopulationRef<'a> {
    /// Number of decision variables.
    pub dimension: usize,
    /// Number of objectives.
    pub objective_count: usize,
    /// Number of constraints.
    pub constraint_count: usize,
    /// Decision vectors, row-major.
    pub decisions: &'a [f64],
    /// Objective vectors, row-major.
    pub objective_values: &'a [f64],
    /// Constraint values `g_k(x)`, row-major (empty without constraints).
    pub constraint_values: &'a [f64],
    /// Total violation per candidate (0 = feasible).
    pub violations: &'a [f64],
}

impl<'a> PopulationRef<'a> {
    /// The view of a whole [`Population`].
    ///
    /// ```
    /// use loft_core::{Population, PopulationRef};
    /// let mut population = Population::new(2, 1, 0);
    /// population.push(&[0.1, 0.2], &[3.0], &[], 0.0);
    /// let view = PopulationRef::of(&population);
    /// assert_eq!((view.len(), view.dimension, view.objective_count), (1, 2, 1));
    /// assert_eq!(view.objectives(0), &[3.0]);
    /// assert_eq!(view.to_population(), population);
    /// ```
    pub fn of(population: &'a Population) -> Self {
        Self {
            dimension: population.dimension,
            objective_count: population.objective_count,
            constraint_count: population.constraint_count,
            decisions: &population.decisions,
            objective_values: &population.objective_values,
            constraint_values: &population.constraint_values,
            violations: &population.violations,
        }
    }

    /// Number of candidates.
    pub fn len(&self) -> usize {
        self.violations.len()
    }

    /// Whether there are no candidates.
    pub fn is_empty(&self) -> bool {
        self.violations.is_empty()
    }

    /// Decision vector of candidate `i`.
    pub fn decision(&self, i: usize) -> &'a [f64] {
        row(self.decisions, i, self.dimension)
    }

    /// Objective vector of candidate `i`.
    pub fn objectives(&self, i: usize) -> &'a [f64] {
        row(self.objective_values, i, self.objective_count)
    }

    /// Constraint values of candidate `i`.
    pub fn constraints(&self, i: usize) -> &'a [f64] {
        row(self.constraint_values, i, self.constraint_count)
    }

    /// A copy as a [`Population`].
    ///
    /// # Errors
    /// Never for a view whose slices fit its counts.
    pub fn try_to_population(&self) -> Result<Population, PopulationError> {
        Population::from_parts(
            self.dimension,
            self.objective_count,
            self.constraint_count,
            self.decisions.to_vec(),
            self.objective_values.to_vec(),
            self.constraint_values.to_vec(),
            self.violations.to_vec(),
        )
    }

    /// A copy as a [`Population`].
    ///
    /// # Panics
    /// If the slices do not fit the counts (a solver's bug; the executor
    /// uses [`try_to_population`](Self::try_to_population)).
    pub fn to_population(&self) -> Population {
        self.try_to_population()
            .expect("a population view's slices fit its counts")
    }
}

/// Why a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[non_exhaustive]
pub enum Termination {
    /// The optimizer's own schedule is complete (an MPIO's `Nc_max`,
    /// NSGA-II's `max_generations`).
    #[default]
    ScheduleComplete,
    /// The budget's evaluations are used up (exactly).
    EvaluationBudget,
    /// The budget's iterations are done.
    IterationBudget,
    /// The budget's wall-clock limit passed.
    TimeLimit,
    /// An observer stopped the run.
    Observer,
}

/// The result of one optimizer run.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Outcome {
    /// The final population.
    pub population: Population,
    /// Indices (into `population`) of its first non-dominated front under
    /// Deb's constrained domination (the paper's `S1`), ascending: the
    /// feasible non-dominated members if there is a feasible member, else
    /// the members of least violation.
    pub first_front: Vec<usize>,
    /// Evaluations performed (base and re-creations), as counted by the
    /// [`Evaluator`](crate::Evaluator).
    pub evaluations: EvaluationCounts,
    /// Iterations completed after the initial population (generations,
    /// pigeon rounds).
    pub iterations: u64,
    /// Why the run ended.
    pub termination: Termination,
}

impl Outcome {
    /// The outcome of a run that ended with `population`: its constrained
    /// first front is computed here, the one place where loft computes it.
    ///
    /// # Errors
    /// [`OptimizeError::InvalidOutcome`] if the population holds a non-finite
    /// objective value or a violation that is negative or not finite (an
    /// optimizer's bug: values that came out of an
    /// [`Evaluator`](crate::Evaluator) are finite).
    ///
    /// ```
    /// use loft_core::{EvaluationCounts, Outcome, Population, Termination};
    /// let mut p = Population::new(1, 2, 0);
    /// p.push(&[0.0], &[0.0, 1.0], &[], 0.0);
    /// p.push(&[0.5], &[1.0, 1.0], &[], 0.0); // dominated
    /// p.push(&[1.0], &[1.0, 0.0], &[], 0.0);
    /// let out = Outcome::from_population(p, EvaluationCounts::default(), 0, Termination::ScheduleComplete)?;
    /// assert_eq!(out.first_front, vec![0, 2]);
    /// # Ok::<(), loft_core::OptimizeError>(())
    /// ```
    pub fn from_population(
        population: Population,
        evaluations: EvaluationCounts,
        iterations: u64,
        termination: Termination,
    ) -> Result<Self, OptimizeError> {
        let first_front = constrained_first_front(&population)?;
        Ok(Self {
            population,
            first_front,
            evaluations,
            iterations,
            termination,
        })
    }

    /// The first front as its own population (feasible or not).
    pub fn front(&self) -> Population {
        self.population.select(&self.first_front)
    }

    /// The feasible members of the first front as a population: the
    /// non-dominated feasible solutions found (empty if no member is feasible).
    pub fn feasible_front(&self) -> Population {
        let feasible: Vec<usize> = self
            .first_front
            .iter()
            .copied()
            .filter(|&i| self.population.is_feasible(i))
            .collect();
        self.population.select(&feasible)
    }
}

/// The constrained first front of `population`, ascending.
fn constrained_first_front(population: &Population) -> Result<Vec<usize>, OptimizeError> {
    if population.is_empty() {
        return Ok(Vec::new());
    }
    let invalid = |reason: String| OptimizeError::InvalidOutcome { reason };
    let matrix = ObjectiveMatrix::new(population.objective_matrix(), population.objective_count())
        .map_err(|e| invalid(e.to_string()))?;
    let fronts =
        constrained_non_dominated_sort(matrix, population.violations(), SortAlgorithm::Auto)
            .map_err(|e| invalid(e.to_string()))?;
    Ok(fronts.first().to_vec())
}
