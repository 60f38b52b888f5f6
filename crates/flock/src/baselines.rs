//! Two optimizers that need no optimizer crate: the paper's constant initial weights
//! (the no-optimization baseline every comparison shows) and uniform random search.

use loft_core::{
    rng_from_seed, Budget, Evaluator, IterationView, Observer, OptimizeError, Optimizer, Outcome,
    Population, Problem,
};

/// The no-optimization baseline: evaluates the single candidate `w = value` in every
/// component (clamped to the bounds) and returns it. With the default `value = 1` this
/// is the paper's initial weight vector `w_i = [1, …, 1]`. Name `"constant"`.
///
/// ```
/// use loft_core::{Budget, NoopObserver, Optimizer};
/// use loft_flock::{ConstantWeights, DecisionProblem, Scenario};
/// let scenario = Scenario::paper();
/// let problem = DecisionProblem::new(&scenario, &scenario.uavs, 2, 0.0)?;
/// let out = ConstantWeights::new().run(&problem, Budget::evaluations(780), 0, &mut NoopObserver)?;
/// assert_eq!(out.population.decision(0), &[1.0; 5]);
/// assert_eq!(out.evaluations.base, 1);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConstantWeights {
    value: f64,
}

impl Default for ConstantWeights {
    fn default() -> Self {
        Self::new()
    }
}

impl ConstantWeights {
    /// `w = 1` everywhere (the paper's initial weights).
    pub fn new() -> Self {
        Self { value: 1.0 }
    }

    /// `w = value` everywhere (clamped to the problem's bounds when run).
    pub fn with_value(value: f64) -> Self {
        Self { value }
    }

    /// The constant.
    pub fn value(&self) -> f64 {
        self.value
    }
}

impl Optimizer for ConstantWeights {
    fn name(&self) -> &str {
        "constant"
    }

    fn run(
        &self,
        problem: &dyn Problem,
        budget: Budget,
        _seed: u64,
        observer: &mut dyn Observer,
    ) -> Result<Outcome, OptimizeError> {
        if budget.max_evaluations == Some(0) || budget.max_iterations == Some(0) {
            return Err(OptimizeError::BudgetTooSmall {
                optimizer: self.name().to_string(),
                needed: 1,
                given: 0,
            });
        }
        let mut evaluator = Evaluator::new(problem)?;
        let (d, m) = (problem.dimension(), problem.objectives());
        let bounds = problem.bounds();
        let x: Vec<f64> = (0..d).map(|j| bounds.clamp(j, self.value)).collect();
        let mut f = vec![0.0; m];
        let cv = evaluator.evaluate_to(&x, &mut f)?;
        let mut population = Population::with_capacity(d, m, 1);
        population.push(&x, &f, cv);
        observer.observe(&IterationView::of_population(
            1,
            evaluator.counts(),
            &population,
        ));
        Ok(Outcome {
            population,
            first_front: vec![0],
            evaluations: evaluator.counts(),
            iterations: 1,
        })
    }
}

/// Uniform random search: `samples` uniform candidates (fewer if the budget caps the
/// evaluations), returned with their first front under constrained domination.
/// Name `"random"`. Default 780 samples (the paper's per-decision budget).
///
/// ```
/// use loft_core::{Budget, NoopObserver, Optimizer};
/// use loft_flock::{DecisionProblem, RandomSearch, Scenario};
/// let scenario = Scenario::paper();
/// let problem = DecisionProblem::new(&scenario, &scenario.uavs, 2, 0.0)?;
/// let out = RandomSearch::new(100).run(&problem, Budget::evaluations(60), 7, &mut NoopObserver)?;
/// assert_eq!(out.population.len(), 60);
/// assert!(!out.first_front.is_empty());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RandomSearch {
    samples: u64,
}

impl Default for RandomSearch {
    fn default() -> Self {
        Self::new(780)
    }
}

impl RandomSearch {
    /// Random search drawing at most `samples` candidates.
    pub fn new(samples: u64) -> Self {
        Self { samples }
    }

    /// The number of samples drawn with an unlimited budget.
    pub fn samples(&self) -> u64 {
        self.samples
    }
}

impl Optimizer for RandomSearch {
    fn name(&self) -> &str {
        "random"
    }

    fn run(
        &self,
        problem: &dyn Problem,
        budget: Budget,
        seed: u64,
        observer: &mut dyn Observer,
    ) -> Result<Outcome, OptimizeError> {
        let n = budget
            .max_evaluations
            .map_or(self.samples, |cap| cap.min(self.samples));
        if n == 0 || budget.max_iterations == Some(0) {
            return Err(OptimizeError::BudgetTooSmall {
                optimizer: self.name().to_string(),
                needed: 1,
                given: 0,
            });
        }
        let mut evaluator = Evaluator::new(problem)?;
        let mut rng = rng_from_seed(seed);
        let (d, m) = (problem.dimension(), problem.objectives());
        let mut population = Population::with_capacity(d, m, n as usize);
        let (mut x, mut f) = (vec![0.0; d], vec![0.0; m]);
        for _ in 0..n {
            problem.bounds().sample_into(&mut rng, &mut x);
            let cv = evaluator.evaluate_to(&x, &mut f)?;
            population.push(&x, &f, cv);
        }
        observer.observe(&IterationView::of_population(
            1,
            evaluator.counts(),
            &population,
        ));
        Ok(Outcome {
            first_front: constrained_first_front(&population),
            population,
            evaluations: evaluator.counts(),
            iterations: 1,
        })
    }
}

/// The first front under Deb's constrained domination (feasible beats infeasible,
/// smaller violation beats larger, Pareto dominance among the feasible), ascending.
///
/// The feasible points are visited in lexicographic objective order, in which no point
/// can dominate an earlier one, and each is checked against the front found so far
/// only: O(N (log N + |front| m)).
pub(crate) fn constrained_first_front(population: &Population) -> Vec<usize> {
    let n = population.len();
    let mut feasible: Vec<usize> = (0..n).filter(|&i| population.is_feasible(i)).collect();
    if feasible.is_empty() {
        // Among infeasible points only the violation counts: the least-violation ties.
        let least = (0..n)
            .map(|i| population.violation(i))
            .min_by(f64::total_cmp);
        return match least {
            Some(v) => (0..n).filter(|&i| population.violation(i) == v).collect(),
            None => Vec::new(),
        };
    }
    let lexicographic = |a: &usize, b: &usize| {
        let (fa, fb) = (population.objectives(*a), population.objectives(*b));
        fa.iter()
            .zip(fb)
            .map(|(x, y)| x.total_cmp(y))
            .find(|o| o.is_ne())
            .unwrap_or(std::cmp::Ordering::Equal)
            .then(a.cmp(b))
    };
    feasible.sort_by(lexicographic);
    let dominates = |a: usize, b: usize| {
        let (fa, fb) = (population.objectives(a), population.objectives(b));
        fa.iter().zip(fb).all(|(x, y)| x <= y) && fa.iter().zip(fb).any(|(x, y)| x < y)
    };
    let mut front: Vec<usize> = Vec::new();
    for &i in &feasible {
        if !front.iter().any(|&f| dominates(f, i)) {
            front.push(i);
        }
    }
    front.sort_unstable();
    front
}

#[cfg(test)]
mod tests {
    use super::*;
    use loft_core::{Bounds, FnProblemWithConstraints, NoopObserver, RecordingObserver};

    type Constraint = fn(&[f64], &mut [f64], &mut [f64]);

    fn problem() -> FnProblemWithConstraints<Constraint> {
        // Minimise (x, 1 - x) subject to x >= 0.25 (g = 0.25 - x <= 0).
        let line: Constraint = |x, f, g| {
            f[0] = x[0];
            f[1] = 1.0 - x[0];
            g[0] = 0.25 - x[0];
        };
        FnProblemWithConstraints::new("line", Bounds::unit(1).unwrap(), 2, 1, line).unwrap()
    }

    #[test]
    fn constant_weights_evaluate_exactly_one_candidate() {
        let p = problem();
        let mut rec = RecordingObserver::default();
        let out = ConstantWeights::with_value(7.0)
            .run(&p, Budget::unlimited(), 3, &mut rec)
            .unwrap();
        assert_eq!(out.population.decision(0), &[1.0]); // clamped to the bounds
        assert_eq!(out.population.objectives(0), &[1.0, 0.0]);
        assert_eq!(out.evaluations.total(), 1);
        assert_eq!(rec.snapshots.len(), 1);
        assert!(matches!(
            ConstantWeights::new().run(&p, Budget::evaluations(0), 0, &mut NoopObserver),
            Err(OptimizeError::BudgetTooSmall { .. })
        ));
    }

    #[test]
    fn random_search_respects_the_budget_and_is_reproducible() {
        let p = problem();
        let rs = RandomSearch::new(50);
        let a = rs
            .run(&p, Budget::evaluations(30), 11, &mut NoopObserver)
            .unwrap();
        let b = rs
            .run(&p, Budget::evaluations(30), 11, &mut NoopObserver)
            .unwrap();
        let c = rs
            .run(&p, Budget::unlimited(), 11, &mut NoopObserver)
            .unwrap();
        assert_eq!(a, b);
        assert_eq!(a.evaluations.base, 30);
        assert_eq!(c.evaluations.base, 50);
        // Every feasible point of the line problem is non-dominated.
        let feasible: Vec<usize> = (0..30).filter(|&i| a.population.is_feasible(i)).collect();
        assert!(!feasible.is_empty());
        assert_eq!(a.first_front, feasible);
    }

    proptest::proptest! {
        #[test]
        fn fast_front_equals_the_quadratic_definition(
            rows in proptest::collection::vec((0u8..6, 0u8..6, 0u8..3), 1..40)
        ) {
            // Small integer values: many ties and duplicates on purpose.
            let mut pop = Population::new(1, 2);
            for (a, b, c) in &rows {
                let cv = f64::from(*c);
                pop.push(&[0.0], &[f64::from(*a), f64::from(*b)], cv);
            }
            let dominates = |a: usize, b: usize| -> bool {
                let (va, vb) = (pop.violation(a), pop.violation(b));
                if va > 0.0 || vb > 0.0 {
                    return va < vb;
                }
                let (fa, fb) = (pop.objectives(a), pop.objectives(b));
                fa.iter().zip(fb).all(|(x, y)| x <= y) && fa.iter().zip(fb).any(|(x, y)| x < y)
            };
            let brute: Vec<usize> = (0..pop.len())
                .filter(|&i| !(0..pop.len()).any(|j| j != i && dominates(j, i)))
                .collect();
            proptest::prop_assert_eq!(constrained_first_front(&pop), brute);
        }
    }

    #[test]
    fn constrained_front_prefers_least_violation_when_nothing_is_feasible() {
        let mut pop = Population::new(1, 2);
        pop.push(&[0.0], &[0.0, 0.0], 2.0);
        pop.push(&[0.1], &[5.0, 5.0], 1.0);
        pop.push(&[0.2], &[4.0, 4.0], 1.0);
        assert_eq!(constrained_first_front(&pop), vec![1, 2]);
        pop.push(&[0.3], &[9.0, 9.0], 0.0);
        assert_eq!(constrained_first_front(&pop), vec![3]);
    }
}
