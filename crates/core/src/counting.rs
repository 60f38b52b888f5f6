//! [`CountingProblem`]: checking an optimizer's evaluation counts from outside.

use std::sync::atomic::{AtomicU64, Ordering};

use crate::bounds::Bounds;
use crate::error::EvaluationError;
use crate::problem::{Evaluation, Problem};

/// A problem wrapper that counts calls to `evaluate` (thread-safe), for
/// checking from the outside that an optimizer reports its evaluations honestly.
///
/// ```
/// use loft_core::{Bounds, CountingProblem, Evaluation, FnProblem, Problem};
/// let p = FnProblem::new("p", Bounds::unit(1)?, 1, |x, f| f[0] = x[0])?;
/// let counted = CountingProblem::new(&p);
/// let mut e = Evaluation::for_problem(&counted);
/// counted.evaluate(&[0.1], &mut e)?;
/// counted.evaluate(&[0.2], &mut e)?;
/// assert_eq!(counted.count(), 2);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub struct CountingProblem<P> {
    inner: P,
    count: AtomicU64,
}

impl<P: Problem> CountingProblem<P> {
    /// Wraps `inner` with a zero count.
    pub fn new(inner: P) -> Self {
        Self {
            inner,
            count: AtomicU64::new(0),
        }
    }

    /// Calls to `evaluate` so far.
    pub fn count(&self) -> u64 {
        self.count.load(Ordering::Relaxed)
    }

    /// The wrapped problem.
    pub fn inner(&self) -> &P {
        &self.inner
    }
}

impl<P: Problem> Problem for CountingProblem<P> {
    fn name(&self) -> &str {
        self.inner.name()
    }
    fn dimension(&self) -> usize {
        self.inner.dimension()
    }
    fn objective_count(&self) -> usize {
        self.inner.objective_count()
    }
    fn bounds(&self) -> &Bounds {
        self.inner.bounds()
    }
    fn constraint_count(&self) -> usize {
        self.inner.constraint_count()
    }
    fn evaluate(&self, x: &[f64], out: &mut Evaluation) -> Result<(), EvaluationError> {
        self.count.fetch_add(1, Ordering::Relaxed);
        self.inner.evaluate(x, out)
    }
}
