//! The [`Optimizer`] trait.

use crate::budget::Budget;
use crate::error::OptimizeError;
use crate::observer::Observer;
use crate::outcome::Outcome;
use crate::problem::Problem;

/// A population-based multi-objective optimizer.
///
/// Object safe, so the harness can hold a `Vec<Box<dyn Optimizer>>` and the
/// UAV simulator can fly with any `&dyn Optimizer`. A run is a pure function
/// of `(problem, budget, seed)`: the same inputs give the same [`Outcome`],
/// bit for bit, on any machine and for any thread count. Parameters are
/// checked when the optimizer is built, so `run` only fails on the problem,
/// its evaluations, or a budget the optimizer cannot work with.
///
/// ```
/// use loft_core::*;
/// use rand::Rng;
///
/// /// Random search: the simplest honest optimizer.
/// struct RandomSearch { samples: u64 }
///
/// impl Optimizer for RandomSearch {
///     fn name(&self) -> &str { "random-search" }
///     fn run(&self, problem: &dyn Problem, budget: Budget, seed: u64,
///            observer: &mut dyn Observer) -> Result<Outcome, OptimizeError> {
///         let mut evaluator = Evaluator::new(problem)?;
///         let mut rng = rng_from_seed(seed);
///         let n = budget.max_evaluations.unwrap_or(self.samples).min(self.samples);
///         let (d, m) = (problem.dimension(), problem.objectives());
///         let mut population = Population::with_capacity(d, m, n as usize);
///         let (mut x, mut f) = (vec![0.0; d], vec![0.0; m]);
///         for _ in 0..n {
///             problem.bounds().sample_into(&mut rng, &mut x);
///             let cv = evaluator.evaluate_to(&x, &mut f)?;
///             population.push(&x, &f, cv);
///         }
///         observer.observe(&IterationView::of_population(1, evaluator.counts(), &population));
///         Ok(Outcome { first_front: (0..population.len()).collect(), population,
///                      evaluations: evaluator.counts(), iterations: 1 })
///     }
/// }
///
/// let p = FnProblem::new("p", Bounds::unit(1)?, 1, |x, f| f[0] = x[0])?;
/// let out = RandomSearch { samples: 10 }.run(&p, Budget::evaluations(5), 7, &mut NoopObserver)?;
/// assert_eq!(out.evaluations.base, 5);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub trait Optimizer: Send + Sync {
    /// A short name, used in reports (`hmpio`, `mpio`, `nsga2`, ...).
    fn name(&self) -> &str;

    /// Minimises `problem` within `budget`, deterministically from `seed`.
    ///
    /// # Errors
    /// [`OptimizeError`] if the problem is malformed or unsuitable, an
    /// evaluation fails, or the budget is unusable.
    fn run(
        &self,
        problem: &dyn Problem,
        budget: Budget,
        seed: u64,
        observer: &mut dyn Observer,
    ) -> Result<Outcome, OptimizeError>;
}

impl<O: Optimizer + ?Sized> Optimizer for Box<O> {
    fn name(&self) -> &str {
        (**self).name()
    }
    fn run(
        &self,
        problem: &dyn Problem,
        budget: Budget,
        seed: u64,
        observer: &mut dyn Observer,
    ) -> Result<Outcome, OptimizeError> {
        (**self).run(problem, budget, seed, observer)
    }
}
