//! The [`BenchmarkProblem`] trait: a [`Problem`] with known Pareto front.

use loft_core::{EvaluationError, Problem, ProblemError};

/// A benchmark problem whose Pareto front is known: what the indicators of a
/// comparison need besides the problem itself.
///
/// Object safe; `Send` as well as `Sync` (from [`Problem`]) so that boxed
/// problems from the [registry](crate::by_name) move freely between threads.
/// With Rust >= 1.86 a `&dyn BenchmarkProblem` coerces to `&dyn Problem`.
///
/// ```
/// use loft_problems::{BenchmarkProblem, Zdt1};
/// use loft_core::Problem;
/// let zdt1 = Zdt1::new();
/// assert_eq!((zdt1.dimension(), zdt1.objective_count()), (30, 2));
/// let front = zdt1.true_front(101);                  // row-major, 2 columns
/// assert_eq!(front.len(), 202);
/// assert_eq!(zdt1.reference_point(), vec![1.1, 1.1]);
/// assert!((zdt1.true_hypervolume().unwrap() - 0.876667).abs() < 1e-6);
/// ```
pub trait BenchmarkProblem: Problem + Send {
    /// A sample of the true Pareto front, row-major with `objective_count()`
    /// columns: mutually non-dominated points spread ~uniformly along the
    /// front (each problem documents how). At most `points` rows; exactly
    /// `points` except where a lattice comes in fixed sizes (DTLZ with
    /// M >= 3: the largest Das–Dennis lattice / grid that fits). Samples of
    /// two-objective fronts are sorted by the first objective ascending.
    fn true_front(&self, points: usize) -> Vec<f64>;

    /// The recommended hypervolume reference point (spec §8): 1.1 × the nadir
    /// point of the true front where the ideal point is 0 (ZDT, DTLZ1–4),
    /// `(1.1, …, 1.1, 2.2 M)` for DTLZ7, and nadir + 10 % of the front's range
    /// for the constrained problems, rounded outwards.
    fn reference_point(&self) -> Vec<f64>;

    /// Hypervolume of the true front for `reference`, where it is known
    /// (closed form or converged numeric integration, see each problem);
    /// `None` where it is not (e.g. a reference point that cuts the front in a
    /// way the closed form does not cover) or `reference` has the wrong length.
    fn true_hypervolume_at(&self, reference: &[f64]) -> Option<f64>;

    /// [`true_hypervolume_at`](Self::true_hypervolume_at) the recommended
    /// [`reference_point`](Self::reference_point) (the table of spec §8).
    fn true_hypervolume(&self) -> Option<f64> {
        self.true_hypervolume_at(&self.reference_point())
    }

    /// The ideal point of the true front (componentwise minimum).
    fn ideal_point(&self) -> Vec<f64>;

    /// The nadir point of the true front (componentwise maximum over the front).
    fn nadir_point(&self) -> Vec<f64>;

    /// A one-line description (for `loft list`).
    fn description(&self) -> String;
}

/// Implements [`Problem`] and [`BenchmarkProblem`] for a public newtype
/// `$name(Inner)` by forwarding every method to the inner value, which
/// implements both (the ZDT and DTLZ families share one body per family).
macro_rules! forward_benchmark_problem {
    ($name:ident) => {
        impl loft_core::Problem for $name {
            fn name(&self) -> &str {
                self.0.name()
            }
            fn dimension(&self) -> usize {
                self.0.dimension()
            }
            fn objective_count(&self) -> usize {
                self.0.objective_count()
            }
            fn bounds(&self) -> &loft_core::Bounds {
                self.0.bounds()
            }
            fn constraint_count(&self) -> usize {
                self.0.constraint_count()
            }
            fn evaluate(
                &self,
                x: &[f64],
                out: &mut loft_core::Evaluation,
            ) -> Result<(), loft_core::EvaluationError> {
                self.0.evaluate(x, out)
            }
        }

        impl $crate::BenchmarkProblem for $name {
            fn true_front(&self, points: usize) -> Vec<f64> {
                self.0.true_front(points)
            }
            fn reference_point(&self) -> Vec<f64> {
                self.0.reference_point()
            }
            fn true_hypervolume_at(&self, reference: &[f64]) -> Option<f64> {
                self.0.true_hypervolume_at(reference)
            }
            fn true_hypervolume(&self) -> Option<f64> {
                self.0.true_hypervolume()
            }
            fn ideal_point(&self) -> Vec<f64> {
                self.0.ideal_point()
            }
            fn nadir_point(&self) -> Vec<f64> {
                self.0.nadir_point()
            }
            fn description(&self) -> String {
                self.0.description()
            }
        }
    };
}
pub(crate) use forward_benchmark_problem;

/// The dimension check every built-in problem performs before evaluating.
#[inline]
pub(crate) fn check_dimension(x: &[f64], expected: usize) -> Result<(), EvaluationError> {
    if x.len() == expected {
        Ok(())
    } else {
        Err(EvaluationError::Problem(ProblemError::DimensionMismatch {
            expected,
            got: x.len(),
        }))
    }
}

/// `n` evenly spaced values from `a` to `b` inclusive (`a` alone if `n == 1`).
pub(crate) fn linspace(a: f64, b: f64, n: usize) -> impl Iterator<Item = f64> {
    let step = if n > 1 { (b - a) / (n - 1) as f64 } else { 0.0 };
    (0..n).map(move |i| {
        if i + 1 == n && n > 1 {
            b
        } else {
            a + step * i as f64
        }
    })
}
