//! The central evaluation counter ([`Evaluator`]) and the non-finite policy.
//!
//! Budgets are stated in evaluations (the paper's Eq. 27), so the count must
//! not depend on each algorithm's own bookkeeping: every optimizer of loft
//! evaluates through an [`Evaluator`], and the [`Outcome`](crate::Outcome)
//! reports the evaluator's counts.

use std::sync::atomic::{AtomicU64, Ordering};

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
    /// Keep the candidate as the worst possible infeasible point: every
    /// non-finite objective becomes `f64::MAX` and the violation becomes
    /// `f64::MAX`, so constrained domination ranks it last.
    MarkInfeasible,
}

/// Evaluations performed, split as the paper's comparison needs it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct EvaluationCounts {
    /// Evaluations of the algorithm's schedule (the budget of Eq. 27).
    pub base: u64,
    /// Extra evaluations spent re-creating infeasible candidates (modified MPIO, \[A13\]).
    pub recreations: u64,
}

impl EvaluationCounts {
    /// `base + recreations`.
    pub fn total(&self) -> u64 {
        self.base + self.recreations
    }
}

/// Which counter an evaluation is charged to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Charge {
    Base,
    Recreation,
}

/// Evaluates a problem on behalf of an optimizer: checks the decision vector's
/// dimension, applies the [`NonFinitePolicy`], and counts every evaluation.
///
/// The problem's shape (dimension, objective and constraint counts, bounds)
/// is read once, at construction: a [`Problem`]'s shape is fixed (the trait
/// promises `bounds().len() == dimension()`, and every buffer of an optimizer
/// is sized from it). So one evaluation costs the problem's `evaluate` call
/// plus a length comparison, one finiteness pass over the values written and
/// the copy of the objective values; the violation sum is skipped for a
/// problem without constraints.
///
/// ```
/// use loft_core::{Bounds, Evaluator, FnProblem};
/// let p = FnProblem::new("p", Bounds::unit(1)?, 2, |x, f| { f[0] = x[0]; f[1] = 1.0 / x[0]; })?;
/// let mut ev = Evaluator::new(&p)?;
/// let mut f = [0.0; 2];
/// assert_eq!(ev.evaluate_to(&[0.5], &mut f)?, 0.0); // returns the violation
/// assert_eq!(f, [0.5, 2.0]);
/// // 1/0 is infinite: the default policy names the evaluation.
/// let err = ev.evaluate_to(&[0.0], &mut f).unwrap_err();
/// assert!(err.to_string().contains("evaluation 2"));
/// assert_eq!(ev.counts().base, 2);
/// // The shape is read once, at construction.
/// assert_eq!((ev.dimension(), ev.objective_count(), ev.constraint_count()), (1, 2, 0));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub struct Evaluator<'p> {
    problem: &'p dyn Problem,
    bounds: &'p Bounds,
    dimension: usize,
    objective_count: usize,
    constraint_count: usize,
    /// `total_violation(&[])`, the violation of every point of a problem
    /// without constraints (the empty `f64` sum, -0.0 in current Rust: kept
    /// as the sum gives it, so that skipping the sum changes no bit).
    unconstrained_violation: f64,
    policy: NonFinitePolicy,
    counts: EvaluationCounts,
    scratch: Evaluation,
}

impl<'p> Evaluator<'p> {
    /// An evaluator for `problem` with the default policy ([`NonFinitePolicy::Error`]).
    ///
    /// # Errors
    /// [`ProblemError::NoObjectives`] or [`ProblemError::BoundsDimensionMismatch`]
    /// if the problem is malformed.
    pub fn new(problem: &'p dyn Problem) -> Result<Self, ProblemError> {
        validate_problem(problem)?;
        let (objective_count, constraint_count) = (problem.objectives(), problem.constraints());
        Ok(Self {
            problem,
            bounds: problem.bounds(),
            dimension: problem.dimension(),
            objective_count,
            constraint_count,
            unconstrained_violation: total_violation(&[]),
            policy: NonFinitePolicy::Error,
            counts: EvaluationCounts::default(),
            scratch: Evaluation::new(objective_count, constraint_count),
        })
    }

    /// Sets the non-finite policy.
    pub fn with_policy(mut self, policy: NonFinitePolicy) -> Self {
        self.policy = policy;
        self
    }

    /// The problem evaluated.
    pub fn problem(&self) -> &'p dyn Problem {
        self.problem
    }

    /// The problem's bounds.
    pub fn bounds(&self) -> &'p Bounds {
        self.bounds
    }

    /// The problem's number of decision variables (read at construction): the
    /// length every decision vector must have.
    pub fn dimension(&self) -> usize {
        self.dimension
    }

    /// The problem's number of objectives (read at construction): the length
    /// of the `objectives` slice of [`evaluate_to`](Self::evaluate_to).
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

    /// Evaluates `x` into `out` (sized for the problem), charged to the base
    /// budget, and returns its total violation: `out.violation()`, or
    /// `f64::MAX` for a point that [`NonFinitePolicy::MarkInfeasible`] marked
    /// (an unconstrained problem has no constraint slot to carry it).
    ///
    /// # Errors
    /// [`ProblemError::DimensionMismatch`] (wrapped), the problem's own error,
    /// [`EvaluationError::Panicked`] if the problem panicked, or
    /// [`EvaluationError::NonFinite`] under the default policy.
    #[inline]
    pub fn evaluate(&mut self, x: &[f64], out: &mut Evaluation) -> Result<f64, EvaluationError> {
        self.evaluate_charged(x, out, Charge::Base)
    }

    fn evaluate_charged(
        &mut self,
        x: &[f64],
        out: &mut Evaluation,
        charge: Charge,
    ) -> Result<f64, EvaluationError> {
        let marked = self.checked(charge).evaluate(x, out)?;
        Ok(if marked { f64::MAX } else { out.violation() })
    }

    /// As [`evaluate`](Self::evaluate), charged to the re-creation counter.
    ///
    /// # Errors
    /// As [`evaluate`](Self::evaluate).
    #[inline]
    pub fn evaluate_recreation(
        &mut self,
        x: &[f64],
        out: &mut Evaluation,
    ) -> Result<f64, EvaluationError> {
        self.evaluate_charged(x, out, Charge::Recreation)
    }

    /// Evaluates `x`, copies its objective values into `objectives` (length
    /// `problem.objectives()`) and returns its total violation. Base budget.
    ///
    /// # Errors
    /// As [`evaluate`](Self::evaluate), and
    /// [`ProblemError::ShapeChanged`] (wrapped) if `objectives.len()` is not
    /// the number of objectives the problem had when the evaluator was built
    /// (a problem whose `objectives()` changed).
    #[inline]
    pub fn evaluate_to(
        &mut self,
        x: &[f64],
        objectives: &mut [f64],
    ) -> Result<f64, EvaluationError> {
        self.evaluate_to_charged(x, objectives, Charge::Base)
    }

    /// As [`evaluate_to`](Self::evaluate_to), charged to the re-creation counter.
    ///
    /// # Errors
    /// As [`evaluate_to`](Self::evaluate_to).
    #[inline]
    pub fn evaluate_recreation_to(
        &mut self,
        x: &[f64],
        objectives: &mut [f64],
    ) -> Result<f64, EvaluationError> {
        self.evaluate_to_charged(x, objectives, Charge::Recreation)
    }

    // Always inlined: it is the body of the optimizers' inner loops, and a
    // call would add a frame and a `Result` written through memory to the
    // few instructions it adds to the problem's own `evaluate`.
    #[inline(always)]
    fn evaluate_to_charged(
        &mut self,
        x: &[f64],
        objectives: &mut [f64],
        charge: Charge,
    ) -> Result<f64, EvaluationError> {
        // The scratch and the other fields are borrowed separately (no
        // swapping the scratch out and back on every call: this runs once per
        // evaluation in the optimizers' inner loops).
        let (mut checked, scratch) = self.checked_with_scratch(charge);
        let marked = checked.evaluate(x, scratch)?;
        if objectives.len() != scratch.objectives().len() {
            return Err(shape_changed(
                checked.problem.name(),
                scratch.objectives().len(),
                objectives.len(),
            ));
        }
        copy_values(objectives, scratch.objectives());
        Ok(if marked {
            f64::MAX
        } else if checked.constraint_count == 0 {
            checked.unconstrained_violation
        } else {
            scratch.violation()
        })
    }

    /// The fields one evaluation needs, borrowed apart from the scratch.
    #[inline]
    fn checked(&mut self, charge: Charge) -> Checked<'_, 'p> {
        self.checked_with_scratch(charge).0
    }

    #[inline(always)]
    fn checked_with_scratch(&mut self, charge: Charge) -> (Checked<'_, 'p>, &mut Evaluation) {
        let Self {
            problem,
            dimension,
            constraint_count,
            unconstrained_violation,
            policy,
            counts,
            scratch,
            ..
        } = self;
        (
            Checked {
                problem: *problem,
                dimension: *dimension,
                constraint_count: *constraint_count,
                unconstrained_violation: *unconstrained_violation,
                policy: *policy,
                counts,
                charge,
            },
            scratch,
        )
    }
}

/// One charged evaluation: the evaluator's cached shape and policy, its
/// counter, and the counter to charge.
struct Checked<'a, 'p> {
    problem: &'p dyn Problem,
    dimension: usize,
    constraint_count: usize,
    unconstrained_violation: f64,
    policy: NonFinitePolicy,
    counts: &'a mut EvaluationCounts,
    charge: Charge,
}

impl Checked<'_, '_> {
    /// Dimension check (a wrong length is an error and is not counted), the
    /// count, the problem (a panic in it becomes [`EvaluationError::Panicked`]),
    /// the non-finite policy. Returns whether the policy marked the point
    /// infeasible.
    #[inline(always)]
    fn evaluate(&mut self, x: &[f64], out: &mut Evaluation) -> Result<bool, EvaluationError> {
        if x.len() != self.dimension {
            return Err(dimension_mismatch(self.dimension, x.len()));
        }
        match self.charge {
            Charge::Base => self.counts.base += 1,
            Charge::Recreation => self.counts.recreations += 1,
        }
        // Catching costs nothing on the path that does not panic. The
        // evaluation buffer may be half written after a panic; the run ends
        // with the error, so nothing reads it.
        let problem = self.problem;
        std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| problem.evaluate(x, out)))
            .map_err(|payload| panicked(problem.name(), self.counts.total(), payload))??;
        // The common case first: everything finite.
        if all_finite(out.objectives()) && all_finite(out.constraints()) {
            return Ok(false);
        }
        check_finite(self.problem.name(), self.counts.total(), self.policy, out)
    }
}

/// `destination.copy_from_slice(source)` with the common short lengths
/// written out: a `memcpy` call costs more than the copy of one to four
/// values (and LLVM turns an element loop back into that call). Two
/// objectives, the common case, are tested first, before the jump table of
/// the others.
///
/// # Panics
/// If the lengths differ.
#[inline(always)]
fn copy_values(destination: &mut [f64], source: &[f64]) {
    assert_eq!(destination.len(), source.len(), "objective slice length");
    if let ([d0, d1], [s0, s1]) = (&mut *destination, source) {
        (*d0, *d1) = (*s0, *s1);
        return;
    }
    match (destination, source) {
        ([d0], [s0]) => *d0 = *s0,
        ([d0, d1, d2], [s0, s1, s2]) => (*d0, *d1, *d2) = (*s0, *s1, *s2),
        ([d0, d1, d2, d3], [s0, s1, s2, s3]) => {
            (*d0, *d1, *d2, *d3) = (*s0, *s1, *s2, *s3);
        }
        (destination, source) => destination.copy_from_slice(source),
    }
}

/// Whether every value is finite: two values (two objectives, the common
/// case) written out, otherwise one pass without early exit (the common
/// answer is yes; no constraints is a zero-trip loop).
#[inline(always)]
fn all_finite(values: &[f64]) -> bool {
    if let [a, b] = values {
        return a.is_finite() & b.is_finite();
    }
    values.iter().fold(true, |finite, v| finite & v.is_finite())
}

#[cold]
#[inline(never)]
fn dimension_mismatch(expected: usize, got: usize) -> EvaluationError {
    EvaluationError::Problem(ProblemError::DimensionMismatch { expected, got })
}

#[cold]
#[inline(never)]
fn shape_changed(problem: &str, expected: usize, got: usize) -> EvaluationError {
    EvaluationError::Problem(ProblemError::ShapeChanged {
        problem: problem.to_string(),
        what: "objective count",
        expected,
        got,
    })
}

#[cold]
#[inline(never)]
fn panicked(
    problem: &str,
    evaluation: u64,
    payload: Box<dyn std::any::Any + Send>,
) -> EvaluationError {
    let message = payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "(a panic without a message)".into());
    EvaluationError::Panicked {
        problem: problem.to_string(),
        evaluation,
        message,
    }
}

/// Applies the policy to an evaluation with a non-finite value; returns
/// whether the point was marked infeasible (its violation is then
/// `f64::MAX`, with or without constraints).
#[cold]
#[inline(never)]
fn check_finite(
    problem: &str,
    evaluation: u64,
    policy: NonFinitePolicy,
    out: &mut Evaluation,
) -> Result<bool, EvaluationError> {
    let bad_objective = out.objectives().iter().position(|v| !v.is_finite());
    let bad_constraint = out.constraints().iter().position(|v| !v.is_finite());
    if bad_objective.is_none() && bad_constraint.is_none() {
        return Ok(false);
    }
    match policy {
        NonFinitePolicy::Error => {
            let (what, index, value) = match bad_objective {
                Some(k) => ("objective", k, out.objectives()[k]),
                None => {
                    let k = bad_constraint.unwrap_or(0);
                    ("constraint", k, out.constraints()[k])
                }
            };
            Err(EvaluationError::NonFinite {
                problem: problem.to_string(),
                evaluation,
                what,
                index,
                value,
            })
        }
        NonFinitePolicy::MarkInfeasible => {
            let (f, g) = out.split_mut();
            for v in f.iter_mut().filter(|v| !v.is_finite()) {
                *v = f64::MAX;
            }
            if !g.is_empty() {
                g.fill(0.0);
                g[0] = f64::MAX;
            }
            // Without constraints there is no slot to carry the violation in
            // `out`; the evaluator's `evaluate_to` returns f64::MAX for it.
            Ok(true)
        }
    }
}

/// Checks the shape of a problem: at least one objective, as many bounds as variables.
///
/// # Errors
/// [`ProblemError::NoObjectives`] or [`ProblemError::BoundsDimensionMismatch`].
pub(crate) fn validate_problem(problem: &dyn Problem) -> Result<(), ProblemError> {
    if problem.objectives() == 0 {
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
    fn objectives(&self) -> usize {
        self.inner.objectives()
    }
    fn bounds(&self) -> &Bounds {
        self.inner.bounds()
    }
    fn constraints(&self) -> usize {
        self.inner.constraints()
    }
    fn evaluate(&self, x: &[f64], out: &mut Evaluation) -> Result<(), EvaluationError> {
        self.count.fetch_add(1, Ordering::Relaxed);
        self.inner.evaluate(x, out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fn_problem::{FnProblem, FnProblemWithConstraints};

    #[test]
    fn dimension_mismatch_is_typed_and_not_counted() {
        let p = FnProblem::new("p", Bounds::unit(2).unwrap(), 1, |x, f| f[0] = x[0]).unwrap();
        let mut ev = Evaluator::new(&p).unwrap();
        let mut f = [0.0];
        let err = ev.evaluate_to(&[0.1], &mut f).unwrap_err();
        assert_eq!(
            err,
            EvaluationError::Problem(ProblemError::DimensionMismatch {
                expected: 2,
                got: 1
            })
        );
        assert_eq!(ev.counts().total(), 0);
    }

    #[test]
    fn nan_objective_names_evaluation_and_index() {
        let p = FnProblem::new("nanny", Bounds::unit(1).unwrap(), 2, |x, f| {
            f[0] = x[0];
            f[1] = if x[0] > 0.5 { f64::NAN } else { 0.0 };
        })
        .unwrap();
        let mut ev = Evaluator::new(&p).unwrap();
        let mut f = [0.0; 2];
        ev.evaluate_to(&[0.1], &mut f).unwrap();
        match ev.evaluate_to(&[0.9], &mut f) {
            Err(EvaluationError::NonFinite {
                evaluation,
                what,
                index,
                problem,
                ..
            }) => {
                assert_eq!((evaluation, what, index), (2, "objective", 1));
                assert_eq!(problem, "nanny");
            }
            other => panic!("expected NonFinite, got {other:?}"),
        }
    }

    #[test]
    fn non_finite_constraint_is_reported_as_constraint() {
        let p = FnProblemWithConstraints::new("c", Bounds::unit(1).unwrap(), 1, 2, |_, f, g| {
            f[0] = 0.0;
            g[0] = -1.0;
            g[1] = f64::INFINITY;
        })
        .unwrap();
        let mut ev = Evaluator::new(&p).unwrap();
        let mut f = [0.0];
        assert!(matches!(
            ev.evaluate_to(&[0.0], &mut f),
            Err(EvaluationError::NonFinite {
                what: "constraint",
                index: 1,
                ..
            })
        ));
    }

    #[test]
    fn mark_infeasible_policy_makes_worst_point() {
        let p = FnProblemWithConstraints::new("c", Bounds::unit(1).unwrap(), 2, 1, |_, f, g| {
            f[0] = f64::NAN;
            f[1] = 1.0;
            g[0] = -1.0;
        })
        .unwrap();
        let mut ev = Evaluator::new(&p)
            .unwrap()
            .with_policy(NonFinitePolicy::MarkInfeasible);
        let mut f = [0.0; 2];
        let cv = ev.evaluate_to(&[0.0], &mut f).unwrap();
        assert_eq!(f, [f64::MAX, 1.0]);
        assert_eq!(cv, f64::MAX);
    }

    #[test]
    fn counts_are_split_by_charge() {
        let p = FnProblem::new("p", Bounds::unit(1).unwrap(), 1, |x, f| f[0] = x[0]).unwrap();
        let mut ev = Evaluator::new(&p).unwrap();
        let mut f = [0.0];
        ev.evaluate_to(&[0.1], &mut f).unwrap();
        ev.evaluate_recreation_to(&[0.2], &mut f).unwrap();
        ev.evaluate_recreation_to(&[0.3], &mut f).unwrap();
        assert_eq!(
            ev.counts(),
            EvaluationCounts {
                base: 1,
                recreations: 2
            }
        );
        assert_eq!(ev.counts().total(), 3);
    }

    #[test]
    fn cached_dimension_check_rejects_every_entry_point_and_counts_nothing() {
        let p = FnProblemWithConstraints::new("c", Bounds::unit(3).unwrap(), 2, 1, |x, f, g| {
            f[0] = x[0];
            f[1] = x[1];
            g[0] = x[2] - 0.5;
        })
        .unwrap();
        let mut ev = Evaluator::new(&p).unwrap();
        assert_eq!(
            (ev.dimension(), ev.objective_count(), ev.constraint_count()),
            (3, 2, 1)
        );
        let expected = EvaluationError::Problem(ProblemError::DimensionMismatch {
            expected: 3,
            got: 4,
        });
        let (mut f, mut e) = ([0.0; 2], Evaluation::for_problem(&p));
        let x = [0.1; 4];
        assert_eq!(ev.evaluate_to(&x, &mut f), Err(expected.clone()));
        assert_eq!(ev.evaluate_recreation_to(&x, &mut f), Err(expected.clone()));
        assert_eq!(ev.evaluate(&x, &mut e), Err(expected.clone()));
        assert_eq!(ev.evaluate_recreation(&x, &mut e), Err(expected));
        assert!(matches!(
            ev.evaluate_to(&[], &mut f),
            Err(EvaluationError::Problem(ProblemError::DimensionMismatch {
                expected: 3,
                got: 0
            }))
        ));
        assert_eq!(ev.counts(), EvaluationCounts::default());
        // The right length still works afterwards, and is counted once.
        assert_eq!(ev.evaluate_to(&[0.1, 0.2, 0.75], &mut f), Ok(0.25));
        assert_eq!(f, [0.1, 0.2]);
        assert_eq!(ev.counts().base, 1);
        assert!(std::ptr::eq(ev.bounds(), p.bounds()));
    }

    #[test]
    fn counts_are_exact_over_mixed_calls_and_failures() {
        // Fails (its own error) for x > 0.9; NaN for 0.5 < x <= 0.9.
        struct Picky(Bounds);
        impl Problem for Picky {
            fn name(&self) -> &str {
                "picky"
            }
            fn dimension(&self) -> usize {
                1
            }
            fn objectives(&self) -> usize {
                1
            }
            fn bounds(&self) -> &Bounds {
                &self.0
            }
            fn evaluate(&self, x: &[f64], out: &mut Evaluation) -> Result<(), EvaluationError> {
                if x[0] > 0.9 {
                    return Err(EvaluationError::Failed {
                        problem: "picky".into(),
                        message: "too big".into(),
                    });
                }
                out.objectives_mut()[0] = if x[0] > 0.5 { f64::NAN } else { x[0] };
                Ok(())
            }
        }
        let p = Picky(Bounds::unit(1).unwrap());
        let mut ev = Evaluator::new(&p).unwrap();
        let (mut f, mut e) = ([0.0], Evaluation::for_problem(&p));
        ev.evaluate_to(&[0.1], &mut f).unwrap(); // base 1
        ev.evaluate(&[0.2], &mut e).unwrap(); // base 2
        ev.evaluate_recreation_to(&[0.3], &mut f).unwrap(); // recreation 1
        ev.evaluate_recreation(&[0.4], &mut e).unwrap(); // recreation 2
        ev.evaluate_to(&[0.1, 0.1], &mut f).unwrap_err(); // wrong length: not counted

        // The problem's own failure and a non-finite value are evaluations.
        assert!(matches!(
            ev.evaluate_to(&[0.95], &mut f),
            Err(EvaluationError::Failed { .. })
        )); // base 3
        match ev.evaluate_recreation_to(&[0.7], &mut f) {
            // The 6th evaluation overall: the number counts both charges.
            Err(EvaluationError::NonFinite {
                evaluation,
                what,
                index,
                problem,
                value,
            }) => {
                assert_eq!((evaluation, what, index), (6, "objective", 0));
                assert_eq!(problem, "picky");
                assert!(value.is_nan());
            }
            other => panic!("expected NonFinite, got {other:?}"),
        } // recreation 3
        assert_eq!(
            ev.counts(),
            EvaluationCounts {
                base: 3,
                recreations: 3
            }
        );
    }

    #[test]
    fn unconstrained_violation_is_the_empty_sum_bit_for_bit() {
        let p = FnProblem::new("p", Bounds::unit(1).unwrap(), 2, |x, f| {
            f[0] = x[0];
            f[1] = -x[0];
        })
        .unwrap();
        let mut ev = Evaluator::new(&p).unwrap();
        let mut f = [0.0; 2];
        let cv = ev.evaluate_to(&[0.3], &mut f).unwrap();
        assert_eq!(cv.to_bits(), total_violation(&[]).to_bits());
        let mut e = Evaluation::for_problem(&p);
        ev.evaluate(&[0.3], &mut e).unwrap();
        assert_eq!(cv.to_bits(), e.violation().to_bits());
    }

    #[test]
    fn mark_infeasible_through_every_entry_point() {
        // Unconstrained: the non-finite objective becomes f64::MAX, the finite
        // ones are kept, and the violation is f64::MAX (as documented), so
        // constrained dominance puts the point behind every feasible one.
        let p = FnProblem::new("p", Bounds::unit(1).unwrap(), 3, |_, f| {
            f[0] = 1.0;
            f[1] = f64::INFINITY;
            f[2] = 2.0;
        })
        .unwrap();
        let mut ev = Evaluator::new(&p)
            .unwrap()
            .with_policy(NonFinitePolicy::MarkInfeasible);
        let mut f = [0.0; 3];
        let cv = ev.evaluate_recreation_to(&[0.0], &mut f).unwrap();
        assert_eq!(f, [1.0, f64::MAX, 2.0]);
        assert_eq!(cv, f64::MAX);
        let mut e = Evaluation::for_problem(&p);
        assert_eq!(ev.evaluate(&[0.0], &mut e), Ok(f64::MAX));
        assert_eq!(e.objectives(), &[1.0, f64::MAX, 2.0]);
        // Constrained, through `evaluate`: the bad constraint carries the
        // violation, the others are zeroed, finite objectives are kept.
        let q = FnProblemWithConstraints::new("q", Bounds::unit(1).unwrap(), 2, 3, |_, f, g| {
            f[0] = 1.0;
            f[1] = 2.0;
            g[0] = 0.5;
            g[1] = f64::NAN;
            g[2] = 0.25;
        })
        .unwrap();
        let mut ev = Evaluator::new(&q)
            .unwrap()
            .with_policy(NonFinitePolicy::MarkInfeasible);
        let mut e = Evaluation::for_problem(&q);
        assert_eq!(ev.evaluate(&[0.0], &mut e), Ok(f64::MAX));
        assert_eq!(e.objectives(), &[1.0, 2.0]);
        assert_eq!(e.constraints(), &[f64::MAX, 0.0, 0.0]);
        assert_eq!(e.violation(), f64::MAX);
        let mut f = [0.0; 2];
        assert_eq!(ev.evaluate_to(&[0.0], &mut f), Ok(f64::MAX));
        assert_eq!(f, [1.0, 2.0]);
        assert_eq!(ev.counts().base, 2);
    }

    #[test]
    fn a_problem_whose_shape_changes_is_a_typed_error() {
        use std::sync::atomic::{AtomicUsize, Ordering};
        /// Two objectives while the evaluator reads the shape (twice), three afterwards.
        struct Shifty {
            bounds: Bounds,
            calls: AtomicUsize,
        }
        impl Problem for Shifty {
            fn name(&self) -> &str {
                "shifty"
            }
            fn dimension(&self) -> usize {
                1
            }
            fn objectives(&self) -> usize {
                if self.calls.fetch_add(1, Ordering::Relaxed) < 2 {
                    2
                } else {
                    3
                }
            }
            fn bounds(&self) -> &Bounds {
                &self.bounds
            }
            fn evaluate(&self, x: &[f64], out: &mut Evaluation) -> Result<(), EvaluationError> {
                out.objectives_mut().fill(x[0]);
                Ok(())
            }
        }
        let p = Shifty {
            bounds: Bounds::unit(1).unwrap(),
            calls: AtomicUsize::new(0),
        };
        let mut ev = Evaluator::new(&p).unwrap();
        // An optimizer that sizes its buffer from a second `objectives()` call.
        let mut f = vec![0.0; p.objectives()];
        match ev.evaluate_to(&[0.5], &mut f) {
            Err(EvaluationError::Problem(ProblemError::ShapeChanged {
                what: "objective count",
                expected: 2,
                got: 3,
                ..
            })) => {}
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn a_panicking_problem_is_a_typed_error_naming_the_evaluation() {
        let p = FnProblem::new("fragile", Bounds::unit(1).unwrap(), 1, |x, f| {
            assert!(x[0] < 0.5, "x = {} is out of my model's range", x[0]);
            f[0] = x[0];
        })
        .unwrap();
        let mut ev = Evaluator::new(&p).unwrap();
        let mut f = [0.0];
        ev.evaluate_to(&[0.1], &mut f).unwrap();
        let e = ev.evaluate_to(&[0.9], &mut f).unwrap_err();
        assert_eq!(
            e,
            EvaluationError::Panicked {
                problem: "fragile".into(),
                evaluation: 2,
                message: "x = 0.9 is out of my model's range".into(),
            }
        );
        // The evaluator stays usable (the run decides whether to go on).
        assert_eq!(ev.evaluate_to(&[0.2], &mut f), Ok(total_violation(&[])));
        assert_eq!(ev.counts().base, 3);
    }

    proptest::proptest! {
        /// Every objective and constraint count (the written-out short
        /// lengths and the general path): values copied exactly, the
        /// violation summed as `total_violation` sums it, the first
        /// non-finite value named (objectives before constraints), and the
        /// count exact.
        #[test]
        fn evaluate_to_matches_the_reference_for_every_shape(
            m in 1usize..7,
            c in 0usize..5,
            values in proptest::collection::vec(-2.0f64..2.0, 11),
            poison in proptest::option::of((0usize..11, proptest::sample::select(vec![f64::NAN, f64::INFINITY, f64::NEG_INFINITY]))),
        ) {
            let mut values = values;
            if let Some((k, bad)) = poison {
                values[k] = bad;
            }
            let (f_ref, g_ref) = (values[..m].to_vec(), values[m..m + c].to_vec());
            let (f_src, g_src) = (f_ref.clone(), g_ref.clone());
            let p = FnProblemWithConstraints::new("s", Bounds::unit(1).unwrap(), m, c, move |_, f, g| {
                f.copy_from_slice(&f_src);
                g.copy_from_slice(&g_src);
            })
            .unwrap();
            let mut ev = Evaluator::new(&p).unwrap();
            let mut f = vec![0.0; m];
            let result = ev.evaluate_to(&[0.5], &mut f);
            let bad_f = f_ref.iter().position(|v| !v.is_finite());
            let bad_g = g_ref.iter().position(|v| !v.is_finite());
            match (bad_f, bad_g) {
                (None, None) => {
                    let cv = result.unwrap();
                    proptest::prop_assert_eq!(cv.to_bits(), total_violation(&g_ref).to_bits());
                    proptest::prop_assert_eq!(&f, &f_ref);
                }
                (bad_f, bad_g) => {
                    let (expected_what, k) = match (bad_f, bad_g) {
                        (Some(k), _) => ("objective", k),
                        (None, k) => ("constraint", k.unwrap_or(0)),
                    };
                    let named = matches!(
                        &result,
                        Err(EvaluationError::NonFinite { what, index, evaluation: 1, .. })
                            if *what == expected_what && *index == k
                    );
                    proptest::prop_assert!(named, "{:?}", result);
                }
            }
            proptest::prop_assert_eq!(ev.counts(), EvaluationCounts { base: 1, recreations: 0 });
        }
    }

    struct Broken {
        bounds: Bounds,
        objectives: usize,
        dimension: usize,
    }
    impl Problem for Broken {
        fn name(&self) -> &str {
            "broken"
        }
        fn dimension(&self) -> usize {
            self.dimension
        }
        fn objectives(&self) -> usize {
            self.objectives
        }
        fn bounds(&self) -> &Bounds {
            &self.bounds
        }
        fn evaluate(&self, _: &[f64], _: &mut Evaluation) -> Result<(), EvaluationError> {
            Ok(())
        }
    }

    #[test]
    fn malformed_problems_are_rejected() {
        let zero = Broken {
            bounds: Bounds::unit(1).unwrap(),
            objectives: 0,
            dimension: 1,
        };
        assert!(matches!(
            Evaluator::new(&zero),
            Err(ProblemError::NoObjectives { .. })
        ));
        let mismatch = Broken {
            bounds: Bounds::unit(2).unwrap(),
            objectives: 1,
            dimension: 3,
        };
        assert!(matches!(
            Evaluator::new(&mismatch),
            Err(ProblemError::BoundsDimensionMismatch {
                dimension: 3,
                bounds: 2,
                ..
            })
        ));
        assert!(matches!(
            FnProblem::new("z", Bounds::unit(1).unwrap(), 0, |_, _| {}),
            Err(ProblemError::NoObjectives { .. })
        ));
    }
}
