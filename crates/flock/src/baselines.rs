//! Two optimizers that need no optimizer crate: the paper's constant initial weights
//! (the no-optimization baseline every comparison shows) and uniform random search.
//!
//! Both are [`Solver`]s, so the [`Executor`](loft_core::Executor) runs them and
//! builds their outcome, first front included, as for every optimizer of loft.
//! Both have a fixed schedule ([`Solver::schedule`]): a budget they cannot honour
//! exactly is refused before anything is evaluated.

use loft_core::{
    Context, OptimizeError, Population, PopulationRef, Problem, Schedule, Solver, Step,
};

/// The no-optimization baseline: evaluates the single candidate `w = value` in every
/// component (clamped to the bounds) and returns it. With the default `value = 1` this
/// is the paper's initial weight vector `w_i = [1, …, 1]`. Name `"constant"`.
///
/// **Budgets.** Its schedule is one evaluation, the initial population
/// (iteration 0), and no iteration after it. `Budget::unlimited()` and
/// `Budget::evaluations(1)` run it; `Budget::iterations(0)` too (the initial
/// population only). A budget of more evaluations or iterations is refused with
/// [`OptimizeError::ScheduleTooShort`] (it would silently do less than asked), and
/// `Budget::evaluations(0)` with [`OptimizeError::BudgetTooSmall`].
///
/// ```
/// use loft_core::{Budget, NoopObserver, OptimizeError, Optimizer};
/// use loft_flock::{ConstantWeights, DecisionProblem, Scenario};
/// let scenario = Scenario::paper();
/// let problem = DecisionProblem::new(&scenario, &scenario.uavs, 2, 0.0)?;
/// let out = ConstantWeights::new().run(&problem, Budget::unlimited(), 0, &mut NoopObserver)?;
/// assert_eq!(out.population.decision(0), &[1.0; 5]);
/// assert_eq!(out.evaluations.base, 1);
/// assert_eq!(out.first_front, [0]);
/// // 780 evaluations cannot be honoured by a one-evaluation schedule.
/// let refused = ConstantWeights::new().run(&problem, Budget::evaluations(780), 0, &mut NoopObserver);
/// assert!(matches!(refused, Err(OptimizeError::ScheduleTooShort { schedule_evaluations: 1, .. })));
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

impl Solver for ConstantWeights {
    type State = Population;

    fn name(&self) -> &str {
        "constant"
    }

    fn initial_evaluations(&self, _problem: &dyn Problem) -> u64 {
        1
    }

    fn schedule(&self, _problem: &dyn Problem) -> Option<Schedule> {
        Some(Schedule {
            evaluations: 1,
            iterations: 0,
            resize_hint: "it evaluates its one candidate: fly it with `Budget::unlimited()` \
                          (or `Budget::evaluations(1)`)"
                .to_string(),
        })
    }

    /// Evaluates the candidate: the whole schedule.
    fn init(&self, ctx: &mut Context<'_>) -> Result<Population, OptimizeError> {
        let problem = ctx.problem();
        let (d, m, c) = (
            problem.dimension(),
            problem.objective_count(),
            problem.constraint_count(),
        );
        let bounds = problem.bounds();
        let x: Vec<f64> = (0..d).map(|j| bounds.clamp(j, self.value)).collect();
        let (mut f, mut g) = (vec![0.0; m], vec![0.0; c]);
        let violation = ctx.evaluator.evaluate(&x, &mut f, &mut g)?;
        let mut population = Population::with_capacity(d, m, c, 1);
        population.push(&x, &f, &g, violation);
        Ok(population)
    }

    /// Nothing is left to do after the initial population.
    fn step(
        &self,
        _population: &mut Population,
        _ctx: &mut Context<'_>,
    ) -> Result<Step, OptimizeError> {
        Ok(Step::Finished)
    }

    fn population<'s>(&self, population: &'s Population) -> PopulationRef<'s> {
        PopulationRef::of(population)
    }
}

/// Uniform random search: `samples` uniform candidates, one per iteration (the
/// first is the initial population, iteration 0), all kept; the outcome's first
/// front is theirs under constrained domination. Name `"random"`. Default 780
/// samples (the paper's per-decision budget).
///
/// **Budgets.** Its schedule is `samples` evaluations in `samples - 1` iterations.
/// `Budget::evaluations(n)` draws exactly `n` samples, for any `1 <= n <= samples`;
/// `Budget::iterations(k)` draws `k + 1`; `Budget::unlimited()` draws `samples`.
/// A budget beyond the schedule is refused with
/// [`OptimizeError::ScheduleTooShort`] (size it with `RandomSearch::new(n)`), a
/// budget of 0 evaluations with [`OptimizeError::BudgetTooSmall`], and
/// `RandomSearch::new(0)` (no sample at all) with `ScheduleTooShort` whatever the
/// budget. The samples are the first `n` of the seed's sequence, so a smaller
/// budget draws a prefix of a larger one's samples.
///
/// ```
/// use loft_core::{Budget, NoopObserver, Optimizer};
/// use loft_flock::{DecisionProblem, RandomSearch, Scenario};
/// let scenario = Scenario::paper();
/// let problem = DecisionProblem::new(&scenario, &scenario.uavs, 2, 0.0)?;
/// let out = RandomSearch::new(100).run(&problem, Budget::evaluations(60), 7, &mut NoopObserver)?;
/// assert_eq!((out.population.len(), out.evaluations.base), (60, 60));
/// assert!(!out.first_front.is_empty());
/// assert!(RandomSearch::new(100).run(&problem, Budget::evaluations(101), 7, &mut NoopObserver).is_err());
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
    /// Random search drawing `samples` candidates (its whole schedule).
    pub fn new(samples: u64) -> Self {
        Self { samples }
    }

    /// The number of samples of the schedule (drawn with an unlimited budget).
    pub fn samples(&self) -> u64 {
        self.samples
    }

    /// Draws and evaluates one sample, appending it to the population.
    fn sample(
        &self,
        state: &mut RandomSearchState,
        ctx: &mut Context<'_>,
    ) -> Result<(), OptimizeError> {
        ctx.problem()
            .bounds()
            .sample_into(&mut ctx.rng, &mut state.x);
        let violation = ctx
            .evaluator
            .evaluate(&state.x, &mut state.f, &mut state.g)?;
        state
            .population
            .push(&state.x, &state.f, &state.g, violation);
        Ok(())
    }

    /// Whether every sample of the schedule is drawn.
    fn complete(&self, state: &RandomSearchState) -> bool {
        state.population.len() as u64 >= self.samples
    }
}

/// The state of a [`RandomSearch`] run: the samples drawn so far and the rows
/// the next one is drawn and evaluated into.
#[derive(Debug, Clone)]
pub struct RandomSearchState {
    population: Population,
    x: Vec<f64>,
    f: Vec<f64>,
    g: Vec<f64>,
}

impl Solver for RandomSearch {
    type State = RandomSearchState;

    fn name(&self) -> &str {
        "random"
    }

    fn initial_evaluations(&self, _problem: &dyn Problem) -> u64 {
        1
    }

    fn schedule(&self, _problem: &dyn Problem) -> Option<Schedule> {
        Some(Schedule {
            evaluations: self.samples,
            iterations: self.samples.saturating_sub(1),
            resize_hint: "draw as many samples as the budget's evaluations: \
                          `RandomSearch::new(evaluations)`"
                .to_string(),
        })
    }

    /// The first sample.
    fn init(&self, ctx: &mut Context<'_>) -> Result<RandomSearchState, OptimizeError> {
        if self.samples == 0 {
            // The executor's budget checks pass an empty schedule with an
            // unlimited budget; there is nothing to return.
            return Err(OptimizeError::ScheduleTooShort {
                optimizer: Solver::name(self).to_string(),
                schedule_evaluations: 0,
                schedule_iterations: 0,
                requested: "at least the initial sample".to_string(),
                hint: "`RandomSearch::new(0)` draws no sample; give it at least 1".to_string(),
            });
        }
        let problem = ctx.problem();
        let (d, m, c) = (
            problem.dimension(),
            problem.objective_count(),
            problem.constraint_count(),
        );
        // Room for the samples this run draws (a huge schedule grows as it goes).
        let expected = ctx
            .evaluator
            .remaining()
            .map_or(self.samples, |left| left.min(self.samples));
        let capacity = usize::try_from(expected.min(1 << 16)).unwrap_or(0);
        let mut state = RandomSearchState {
            population: Population::with_capacity(d, m, c, capacity),
            x: vec![0.0; d],
            f: vec![0.0; m],
            g: vec![0.0; c],
        };
        self.sample(&mut state, ctx)?;
        Ok(state)
    }

    /// One more sample; the schedule ends with the `samples`-th.
    fn step(
        &self,
        state: &mut RandomSearchState,
        ctx: &mut Context<'_>,
    ) -> Result<Step, OptimizeError> {
        // Complete before a step only for a single sample without a budget
        // limit: the executor takes one step after the initial population.
        if !self.complete(state) {
            // A refusal by the budget ends the run with the samples so far.
            self.sample(state, ctx)?;
        }
        Ok(if self.complete(state) {
            Step::Finished
        } else {
            Step::Continue
        })
    }

    fn population<'s>(&self, state: &'s RandomSearchState) -> PopulationRef<'s> {
        PopulationRef::of(&state.population)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use loft_core::{
        Bounds, Budget, FnProblemWithConstraints, NoopObserver, Optimizer, RecordingObserver,
        Termination,
    };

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
        assert_eq!(out.population.constraints(0), &[-0.75]);
        assert_eq!(out.evaluations.total(), 1);
        assert_eq!(out.first_front, [0]);
        assert_eq!(out.termination, Termination::ScheduleComplete);
        // The initial population is the whole schedule: no iteration after it.
        assert_eq!(out.iterations, 0);
        assert_eq!(rec.records.len(), 1);
        assert_eq!(rec.records[0].population, out.population);
        // Budgets its one-evaluation schedule honours give the same outcome.
        for budget in [Budget::evaluations(1), Budget::iterations(0)] {
            let o = ConstantWeights::with_value(7.0)
                .run(&p, budget, 3, &mut NoopObserver)
                .unwrap();
            assert_eq!((&o.population, o.iterations), (&out.population, 0));
        }
    }

    #[test]
    fn constant_weights_refuse_budgets_they_cannot_honour() {
        let p = problem();
        let run = |budget| ConstantWeights::new().run(&p, budget, 0, &mut NoopObserver);
        assert!(matches!(
            run(Budget::evaluations(0)),
            Err(OptimizeError::BudgetTooSmall {
                needed: 1,
                given: 0,
                ..
            })
        ));
        for budget in [Budget::evaluations(2), Budget::iterations(1)] {
            match run(budget) {
                Err(e @ OptimizeError::ScheduleTooShort { .. }) => {
                    assert!(e.to_string().contains("Budget::unlimited()"), "{e}");
                }
                other => panic!("{budget:?}: {other:?}"),
            }
        }
    }

    #[test]
    fn random_search_is_exact_and_reproducible() {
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
        assert_eq!((a.evaluations.base, a.population.len()), (30, 30));
        assert_eq!(
            (a.iterations, a.termination),
            (29, Termination::EvaluationBudget)
        );
        assert_eq!((c.evaluations.base, c.iterations), (50, 49));
        assert_eq!(c.termination, Termination::ScheduleComplete);
        // A smaller budget draws a prefix of the same samples.
        assert_eq!(
            a.population.decision_matrix(),
            &c.population.decision_matrix()[..30]
        );
        // Every feasible point of the line problem is non-dominated.
        let feasible: Vec<usize> = (0..30).filter(|&i| a.population.is_feasible(i)).collect();
        assert!(!feasible.is_empty());
        assert_eq!(a.first_front, feasible);
        // Iterations count after the first sample.
        let d = rs
            .run(&p, Budget::iterations(4), 11, &mut NoopObserver)
            .unwrap();
        assert_eq!((d.evaluations.base, d.iterations), (5, 4));
    }

    #[test]
    fn random_search_refuses_budgets_beyond_its_schedule() {
        let p = problem();
        for (rs, budget) in [
            (RandomSearch::new(50), Budget::evaluations(51)),
            (RandomSearch::new(50), Budget::iterations(50)),
            (RandomSearch::new(0), Budget::unlimited()),
            (RandomSearch::new(0), Budget::evaluations(1)),
        ] {
            assert!(
                matches!(
                    rs.run(&p, budget, 0, &mut NoopObserver),
                    Err(OptimizeError::ScheduleTooShort { .. })
                ),
                "{rs:?} {budget:?}"
            );
        }
        assert!(matches!(
            RandomSearch::new(50).run(&p, Budget::evaluations(0), 0, &mut NoopObserver),
            Err(OptimizeError::BudgetTooSmall { .. })
        ));
        // One sample is the whole schedule.
        let one = RandomSearch::new(1)
            .run(&p, Budget::unlimited(), 0, &mut NoopObserver)
            .unwrap();
        assert_eq!(one.evaluations.base, 1);
    }

    proptest::proptest! {
        /// `Budget::evaluations(n)` is exact for every `n`: `n` samples when the
        /// schedule covers them (with or without an iteration cap it does not
        /// reach), a typed refusal before anything is evaluated otherwise; the
        /// observers see one sample more per iteration.
        #[test]
        fn random_search_evaluations_are_exact_for_every_budget(
            samples in 0u64..120,
            n in 0u64..130,
            seed in proptest::prelude::any::<u64>(),
            with_iterations in proptest::prelude::any::<bool>(),
        ) {
            let mut budget = Budget::evaluations(n);
            if with_iterations {
                budget = budget.and_iterations(samples);
            }
            let mut rec = RecordingObserver::default();
            let result = RandomSearch::new(samples).run(&problem(), budget, seed, &mut rec);
            // Refused before anything is evaluated: no sample drawn, nothing observed.
            let expected_refusal = if n == 0 {
                Some(matches!(result, Err(OptimizeError::BudgetTooSmall { .. })))
            } else if n > samples {
                Some(matches!(result, Err(OptimizeError::ScheduleTooShort { .. })))
            } else {
                None
            };
            if let Some(refused) = expected_refusal {
                proptest::prop_assert!(refused, "n = {}, samples = {}: {:?}", n, samples, result);
                proptest::prop_assert!(rec.records.is_empty());
                return Ok(());
            }
            let out = result.unwrap();
            proptest::prop_assert_eq!(out.evaluations.base, n);
            proptest::prop_assert_eq!(out.evaluations.recreations, 0);
            proptest::prop_assert_eq!(out.population.len() as u64, n);
            proptest::prop_assert_eq!(out.iterations, n - 1);
            proptest::prop_assert_eq!(rec.records.len() as u64, n);
            for (k, record) in rec.records.iter().enumerate() {
                proptest::prop_assert_eq!(record.iteration, k as u64);
                proptest::prop_assert_eq!(record.population.len(), k + 1);
                proptest::prop_assert_eq!(record.evaluations.base, k as u64 + 1);
            }
        }
    }
}
