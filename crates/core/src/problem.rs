//! The [`Problem`] trait and the [`Evaluation`] buffer it writes into.

use crate::bounds::Bounds;
use crate::error::EvaluationError;

/// A multi-objective **minimisation** problem over a box of real variables.
///
/// * All objectives are minimised.
/// * Constraints follow the `g_k(x) <= 0` convention (as pymoo and pagmo): a
///   candidate is feasible iff every `g_k(x) <= 0`; its total violation is
///   `sum_k max(0, g_k(x))` (see [`total_violation`]), and 0 means feasible.
/// * `evaluate` writes into a caller-owned [`Evaluation`], so optimizers evaluate
///   without allocating.
///
/// Implementations are `Sync` so that independent runs can share a problem
/// across threads. Evaluate through an [`Evaluator`](crate::Evaluator), which
/// checks dimensions and non-finite values and counts every evaluation.
///
/// ```
/// use loft_core::{Bounds, Evaluation, EvaluationError, Problem};
///
/// /// Binh and Korn's problem without its constraints.
/// struct Bnh { bounds: Bounds }
///
/// impl Problem for Bnh {
///     fn name(&self) -> &str { "bnh-unconstrained" }
///     fn dimension(&self) -> usize { 2 }
///     fn objective_count(&self) -> usize { 2 }
///     fn bounds(&self) -> &Bounds { &self.bounds }
///     fn evaluate(&self, x: &[f64], out: &mut Evaluation) -> Result<(), EvaluationError> {
///         let f = out.objectives_mut();
///         f[0] = 4.0 * x[0] * x[0] + 4.0 * x[1] * x[1];
///         f[1] = (x[0] - 5.0).powi(2) + (x[1] - 5.0).powi(2);
///         Ok(())
///     }
/// }
///
/// let p = Bnh { bounds: Bounds::new(vec![0.0, 0.0], vec![5.0, 3.0])? };
/// let mut e = Evaluation::for_problem(&p);
/// p.evaluate(&[0.0, 0.0], &mut e)?;
/// assert_eq!(e.objectives(), &[0.0, 50.0]);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub trait Problem: Sync {
    /// A short name, used in reports and error messages.
    fn name(&self) -> &str;
    /// Number of decision variables.
    fn dimension(&self) -> usize;
    /// Number of objectives (at least 1).
    fn objective_count(&self) -> usize;
    /// Per-variable bounds; `bounds().len() == dimension()`.
    fn bounds(&self) -> &Bounds;
    /// Number of inequality constraints `g_k(x) <= 0` (default 0).
    fn constraint_count(&self) -> usize {
        0
    }
    /// Writes the objective values (and the constraint values `g_k(x)`) of `x`
    /// into `out`, which is sized for this problem.
    ///
    /// # Errors
    /// A problem may fail with [`EvaluationError::Failed`]; the evaluator adds
    /// the dimension and non-finite checks.
    fn evaluate(&self, x: &[f64], out: &mut Evaluation) -> Result<(), EvaluationError>;
}

impl<P: Problem + ?Sized> Problem for &P {
    fn name(&self) -> &str {
        (**self).name()
    }
    fn dimension(&self) -> usize {
        (**self).dimension()
    }
    fn objective_count(&self) -> usize {
        (**self).objective_count()
    }
    fn bounds(&self) -> &Bounds {
        (**self).bounds()
    }
    fn constraint_count(&self) -> usize {
        (**self).constraint_count()
    }
    fn evaluate(&self, x: &[f64], out: &mut Evaluation) -> Result<(), EvaluationError> {
        (**self).evaluate(x, out)
    }
}

/// The objective and constraint values of one candidate: a reusable buffer.
///
/// ```
/// use loft_core::Evaluation;
/// let mut e = Evaluation::new(2, 1);
/// e.objectives_mut().copy_from_slice(&[1.0, 2.0]);
/// e.constraints_mut()[0] = 0.5; // g(x) = 0.5 > 0: infeasible by 0.5
/// assert_eq!(e.violation(), 0.5);
/// assert!(!e.is_feasible());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    objectives: Vec<f64>,
    constraints: Vec<f64>,
}

impl Evaluation {
    /// A zeroed buffer for `objectives` objectives and `constraints` constraints.
    pub fn new(objectives: usize, constraints: usize) -> Self {
        Self {
            objectives: vec![0.0; objectives],
            constraints: vec![0.0; constraints],
        }
    }

    /// A zeroed buffer sized for `problem`.
    pub fn for_problem<P: Problem + ?Sized>(problem: &P) -> Self {
        Self::new(problem.objective_count(), problem.constraint_count())
    }

    /// The objective values.
    pub fn objectives(&self) -> &[f64] {
        &self.objectives
    }

    /// The objective values, to be written by [`Problem::evaluate`].
    pub fn objectives_mut(&mut self) -> &mut [f64] {
        &mut self.objectives
    }

    /// The constraint values `g_k(x)` (feasible iff all `<= 0`).
    pub fn constraints(&self) -> &[f64] {
        &self.constraints
    }

    /// The constraint values, to be written by [`Problem::evaluate`].
    pub fn constraints_mut(&mut self) -> &mut [f64] {
        &mut self.constraints
    }

    /// The objective and constraint buffers at once, both writable.
    pub fn split_mut(&mut self) -> (&mut [f64], &mut [f64]) {
        (&mut self.objectives, &mut self.constraints)
    }

    /// Total violation `sum_k max(0, g_k)`; 0 means feasible.
    pub fn violation(&self) -> f64 {
        total_violation(&self.constraints)
    }

    /// Whether the total violation is 0.
    pub fn is_feasible(&self) -> bool {
        self.violation() == 0.0
    }
}

/// Total constraint violation `sum_k max(0, g_k)` of constraint values `g`.
///
/// ```
/// assert_eq!(loft_core::total_violation(&[-1.0, 0.25, 0.5]), 0.75);
/// assert_eq!(loft_core::total_violation(&[]), 0.0);
/// ```
pub fn total_violation(g: &[f64]) -> f64 {
    g.iter().map(|&v| v.max(0.0)).sum()
}
