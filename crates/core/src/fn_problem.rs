//! Closure adapters: plug in objectives without writing a struct.

use crate::bounds::Bounds;
use crate::error::{EvaluationError, ProblemError};
use crate::problem::{Evaluation, Problem};

/// An unconstrained problem made from a closure `f(x, objectives_out)`.
///
/// ```
/// use loft_core::{Bounds, FnProblem, Problem, Evaluation};
/// let p = FnProblem::new("sphere-pair", Bounds::uniform(3, -1.0, 1.0)?, 2, |x, f| {
///     f[0] = x.iter().map(|v| v * v).sum();
///     f[1] = x.iter().map(|v| (v - 1.0) * (v - 1.0)).sum();
/// })?;
/// assert_eq!(p.dimension(), 3);
/// let mut e = Evaluation::for_problem(&p);
/// p.evaluate(&[0.0, 0.0, 0.0], &mut e)?;
/// assert_eq!(e.objectives(), &[0.0, 3.0]);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub struct FnProblem<F> {
    name: String,
    bounds: Bounds,
    objectives: usize,
    function: F,
}

impl<F> FnProblem<F>
where
    F: Fn(&[f64], &mut [f64]) + Sync,
{
    /// A problem named `name` over `bounds` with `objectives` objectives.
    ///
    /// # Errors
    /// [`ProblemError::NoObjectives`] if `objectives == 0`.
    pub fn new(
        name: impl Into<String>,
        bounds: Bounds,
        objectives: usize,
        function: F,
    ) -> Result<Self, ProblemError> {
        let name = name.into();
        if objectives == 0 {
            return Err(ProblemError::NoObjectives { problem: name });
        }
        Ok(Self {
            name,
            bounds,
            objectives,
            function,
        })
    }
}

impl<F> Problem for FnProblem<F>
where
    F: Fn(&[f64], &mut [f64]) + Sync,
{
    fn name(&self) -> &str {
        &self.name
    }
    fn dimension(&self) -> usize {
        self.bounds.len()
    }
    fn objective_count(&self) -> usize {
        self.objectives
    }
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }
    fn evaluate(&self, x: &[f64], out: &mut Evaluation) -> Result<(), EvaluationError> {
        (self.function)(x, out.objectives_mut());
        Ok(())
    }
}

/// A constrained problem made from a closure `f(x, objectives_out, constraints_out)`,
/// constraints in the `g_k(x) <= 0` convention.
///
/// ```
/// use loft_core::{Bounds, FnProblemWithConstraints, Problem, Evaluation};
/// // minimise (x, 1 - x) subject to x >= 0.25, i.e. g(x) = 0.25 - x <= 0
/// let p = FnProblemWithConstraints::new("cut", Bounds::unit(1)?, 2, 1, |x, f, g| {
///     f[0] = x[0];
///     f[1] = 1.0 - x[0];
///     g[0] = 0.25 - x[0];
/// })?;
/// let mut e = Evaluation::for_problem(&p);
/// p.evaluate(&[0.0], &mut e)?;
/// assert_eq!(e.violation(), 0.25);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub struct FnProblemWithConstraints<F> {
    name: String,
    bounds: Bounds,
    objectives: usize,
    constraints: usize,
    function: F,
}

impl<F> FnProblemWithConstraints<F>
where
    F: Fn(&[f64], &mut [f64], &mut [f64]) + Sync,
{
    /// A problem with `objectives` objectives and `constraints` constraints.
    ///
    /// # Errors
    /// [`ProblemError::NoObjectives`] if `objectives == 0`.
    pub fn new(
        name: impl Into<String>,
        bounds: Bounds,
        objectives: usize,
        constraints: usize,
        function: F,
    ) -> Result<Self, ProblemError> {
        let name = name.into();
        if objectives == 0 {
            return Err(ProblemError::NoObjectives { problem: name });
        }
        Ok(Self {
            name,
            bounds,
            objectives,
            constraints,
            function,
        })
    }
}

impl<F> Problem for FnProblemWithConstraints<F>
where
    F: Fn(&[f64], &mut [f64], &mut [f64]) + Sync,
{
    fn name(&self) -> &str {
        &self.name
    }
    fn dimension(&self) -> usize {
        self.bounds.len()
    }
    fn objective_count(&self) -> usize {
        self.objectives
    }
    fn constraint_count(&self) -> usize {
        self.constraints
    }
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }
    fn evaluate(&self, x: &[f64], out: &mut Evaluation) -> Result<(), EvaluationError> {
        let (f, g) = out.split_mut();
        (self.function)(x, f, g);
        Ok(())
    }
}
