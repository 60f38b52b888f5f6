//! The one run loop, seen from outside with small solvers of known
//! behaviour: exact budgets, iteration counting, observers that stop a run,
//! time limits, schedule checks, and the outcome's constrained first front
//! against brute force.

use std::time::Duration;

use loft_core::stopping::{Stagnation, Target};
use loft_core::{
    Bounds, Budget, Context, Control, EvaluationError, Executor, FnProblem,
    FnProblemWithConstraints, IterationView, NoopObserver, Observer, OptimizeError, Optimizer,
    Population, PopulationRef, Problem, RecordingObserver, Schedule, Solver, Step, Termination,
};
use proptest::prelude::*;

/// Random search in batches of `batch`, propagating the budget's refusal.
struct Batches {
    batch: usize,
}

impl Solver for Batches {
    type State = Population;
    fn name(&self) -> &str {
        "batches"
    }
    fn initial_evaluations(&self, _: &dyn Problem) -> u64 {
        self.batch as u64
    }
    fn init(&self, ctx: &mut Context<'_>) -> Result<Population, OptimizeError> {
        let p = ctx.problem();
        let mut population =
            Population::new(p.dimension(), p.objective_count(), p.constraint_count());
        self.step(&mut population, ctx)?;
        Ok(population)
    }
    fn step(
        &self,
        population: &mut Population,
        ctx: &mut Context<'_>,
    ) -> Result<Step, OptimizeError> {
        let p = ctx.problem();
        let mut x = vec![0.0; p.dimension()];
        let (mut f, mut g) = (
            vec![0.0; p.objective_count()],
            vec![0.0; p.constraint_count()],
        );
        for _ in 0..self.batch {
            p.bounds().sample_into(&mut ctx.rng, &mut x);
            let cv = ctx.evaluator.evaluate(&x, &mut f, &mut g)?;
            population.push(&x, &f, &g, cv);
        }
        Ok(Step::Continue)
    }
    fn population<'s>(&self, population: &'s Population) -> PopulationRef<'s> {
        PopulationRef::of(population)
    }
}

/// A fixed schedule of `rounds` iterations of one evaluation each.
struct Fixed {
    rounds: u64,
}

impl Solver for Fixed {
    type State = Population;
    fn name(&self) -> &str {
        "fixed"
    }
    fn schedule(&self, _: &dyn Problem) -> Option<Schedule> {
        Some(Schedule {
            evaluations: self.rounds + 1,
            iterations: self.rounds,
            resize_hint: "change `rounds`".into(),
        })
    }
    fn init(&self, ctx: &mut Context<'_>) -> Result<Population, OptimizeError> {
        Batches { batch: 1 }.init(ctx)
    }
    fn step(&self, state: &mut Population, ctx: &mut Context<'_>) -> Result<Step, OptimizeError> {
        Batches { batch: 1 }.step(state, ctx)
    }
    fn population<'s>(&self, state: &'s Population) -> PopulationRef<'s> {
        PopulationRef::of(state)
    }
}

fn line() -> impl Problem {
    FnProblem::new("line", Bounds::unit(2).unwrap(), 2, |x, f| {
        f[0] = x[0];
        f[1] = 1.0 - x[0] + x[1];
    })
    .unwrap()
}

proptest! {
    /// Any budget of at least the initial batch is spent exactly, whatever
    /// the batch size; the iterations are the completed batches after the
    /// initial one (a batch cut by the budget counts as an iteration).
    #[test]
    fn evaluation_budgets_are_exact(batch in 1usize..13, extra in 0u64..80) {
        let n = batch as u64 + extra;
        let out = Batches { batch }.run(&line(), Budget::evaluations(n), 3, &mut NoopObserver).unwrap();
        prop_assert_eq!(out.evaluations.base, n);
        prop_assert_eq!(out.population.len() as u64, n);
        prop_assert_eq!(out.iterations, extra.div_ceil(batch as u64));
        prop_assert_eq!(out.termination, Termination::EvaluationBudget);
    }

    /// The outcome's first front is the constrained non-dominated set,
    /// checked against an O(N²) brute force on a constrained problem.
    #[test]
    fn the_first_front_is_the_constrained_non_dominated_set(seed in any::<u64>(), n in 1u64..60) {
        let problem = FnProblemWithConstraints::new("disc", Bounds::unit(2).unwrap(), 2, 1, |x, f, g| {
            f[0] = x[0];
            f[1] = x[1];
            g[0] = 0.25 - (x[0] - 0.5).powi(2) - (x[1] - 0.5).powi(2) - 0.1;
        }).unwrap();
        let out = Batches { batch: 1 }.run(&problem, Budget::evaluations(n), seed, &mut NoopObserver).unwrap();
        let p = &out.population;
        let any_feasible = (0..p.len()).any(|i| p.is_feasible(i));
        let least = p.violations().iter().copied().fold(f64::INFINITY, f64::min);
        let expected: Vec<usize> = (0..p.len())
            .filter(|&i| {
                if any_feasible {
                    p.is_feasible(i) && !(0..p.len()).any(|j| {
                        p.is_feasible(j) && loft_pareto::dominates(p.objectives(j), p.objectives(i))
                    })
                } else {
                    p.violation(i) == least
                }
            })
            .collect();
        prop_assert_eq!(&out.first_front, &expected);
        // The constraint values are kept beside the violation.
        for i in 0..p.len() {
            prop_assert_eq!(loft_core::total_violation(p.constraints(i)), p.violation(i));
        }
        let feasible = out.feasible_front();
        prop_assert_eq!(feasible.len(), if any_feasible { expected.len() } else { 0 });
    }
}

#[test]
fn iterations_count_from_the_initial_population_and_observers_see_all() {
    let mut views = RecordingObserver::default();
    let out = Batches { batch: 4 }
        .run(&line(), Budget::iterations(3), 1, &mut views)
        .unwrap();
    assert_eq!(out.iterations, 3);
    assert_eq!(out.evaluations.base, 16);
    assert_eq!(out.termination, Termination::IterationBudget);
    let iterations: Vec<u64> = views.records.iter().map(|r| r.iteration).collect();
    assert_eq!(iterations, [0, 1, 2, 3]);
    let sizes: Vec<usize> = views.records.iter().map(|r| r.population.len()).collect();
    assert_eq!(sizes, [4, 8, 12, 16]);
    assert_eq!(views.records.last().unwrap().population, out.population);
}

/// Stops at iteration `at`.
struct StopAt(u64);

impl Observer for StopAt {
    fn observe(&mut self, view: &IterationView<'_>) -> Control {
        if view.iteration == self.0 {
            Control::Stop
        } else {
            Control::Continue
        }
    }
}

#[test]
fn an_observer_stops_the_run_with_the_population_it_saw() {
    for at in [0, 1, 5] {
        let out = Batches { batch: 3 }
            .run(&line(), Budget::evaluations(1_000), 1, &mut StopAt(at))
            .unwrap();
        assert_eq!(out.iterations, at);
        assert_eq!(out.evaluations.base, 3 * (at + 1));
        assert_eq!(out.termination, Termination::Observer);
    }
    // A pair of observers: either may stop the run; both see every iteration.
    let mut pair = (RecordingObserver::default(), StopAt(2));
    Batches { batch: 3 }
        .run(&line(), Budget::evaluations(1_000), 1, &mut pair)
        .unwrap();
    assert_eq!(pair.0.records.len(), 3);
}

#[test]
fn stagnation_and_target_observers_stop_on_an_indicator() {
    // The best first objective of the population: random search improves it
    // quickly at first, then rarely.
    let best_f0 = |view: &IterationView<'_>| {
        (0..view.population.len())
            .map(|i| view.population.objectives(i)[0])
            .fold(f64::INFINITY, f64::min)
    };
    let mut stalled = Stagnation::new(1e-3, 5, best_f0);
    let out = Batches { batch: 2 }
        .run(&line(), Budget::evaluations(100_000), 7, &mut stalled)
        .unwrap();
    assert_eq!(out.termination, Termination::Observer);
    assert!(out.evaluations.base < 100_000);
    assert!(stalled.best().unwrap() < 0.1, "{:?}", stalled.best());
    let mut target = Target::new(0.01, best_f0);
    let out = Batches { batch: 2 }
        .run(&line(), Budget::evaluations(100_000), 7, &mut target)
        .unwrap();
    assert_eq!(out.termination, Termination::Observer);
    assert!(target.last.unwrap() <= 0.01);
}

#[test]
fn a_time_limit_ends_the_run_after_the_iteration_in_progress() {
    let out = Batches { batch: 5 }
        .run(&line(), Budget::time(Duration::ZERO), 1, &mut NoopObserver)
        .unwrap();
    assert_eq!((out.iterations, out.evaluations.base), (0, 5));
    assert_eq!(out.termination, Termination::TimeLimit);
    let out = Batches { batch: 5 }
        .run(
            &line(),
            Budget::time(Duration::from_millis(20)),
            1,
            &mut NoopObserver,
        )
        .unwrap();
    assert_eq!(out.termination, Termination::TimeLimit);
    assert!(out.iterations > 0);
}

#[test]
fn budgets_a_solver_cannot_honour_are_refused_before_anything_is_evaluated() {
    let counted = loft_core::CountingProblem::new(line());
    let e = Batches { batch: 10 }
        .run(&counted, Budget::evaluations(9), 1, &mut NoopObserver)
        .unwrap_err();
    assert!(
        matches!(
            e,
            OptimizeError::BudgetTooSmall {
                needed: 10,
                given: 9,
                ..
            }
        ),
        "{e:?}"
    );
    let e = Batches { batch: 10 }
        .run(&counted, Budget::unlimited(), 1, &mut NoopObserver)
        .unwrap_err();
    assert!(matches!(e, OptimizeError::UnboundedBudget { .. }), "{e:?}");
    for budget in [Budget::evaluations(100), Budget::iterations(11)] {
        let e = Fixed { rounds: 10 }
            .run(&counted, budget, 1, &mut NoopObserver)
            .unwrap_err();
        assert!(
            matches!(
                e,
                OptimizeError::ScheduleTooShort {
                    schedule_evaluations: 11,
                    schedule_iterations: 10,
                    ..
                }
            ),
            "{e:?}"
        );
        assert!(e.to_string().contains("change `rounds`"), "{e}");
    }
    assert_eq!(counted.count(), 0, "nothing was evaluated");
    // The schedule alone, or a budget it reaches.
    let own = Fixed { rounds: 10 }
        .run(&counted, Budget::unlimited(), 1, &mut NoopObserver)
        .unwrap();
    assert_eq!((own.iterations, own.evaluations.base), (10, 11));
    assert_eq!(own.termination, Termination::ScheduleComplete);
    let cut = Fixed { rounds: 10 }
        .run(&counted, Budget::evaluations(4), 1, &mut NoopObserver)
        .unwrap();
    assert_eq!((cut.iterations, cut.evaluations.base), (3, 4));
}

#[test]
fn errors_of_the_problem_end_the_run_with_their_type() {
    let nan = FnProblem::new("nan", Bounds::unit(1).unwrap(), 1, |x, f| {
        f[0] = if x[0] > 0.9 { f64::NAN } else { x[0] };
    })
    .unwrap();
    let e = Batches { batch: 50 }
        .run(&nan, Budget::evaluations(500), 1, &mut NoopObserver)
        .unwrap_err();
    assert!(
        matches!(
            e,
            OptimizeError::Evaluation(EvaluationError::NonFinite { .. })
        ),
        "{e:?}"
    );
    // `run_to_state` gives the solver's final state as well.
    let (out, state) = Executor::new(&Batches { batch: 2 }, &line(), Budget::evaluations(6), 1)
        .run_to_state(&mut NoopObserver)
        .unwrap();
    assert_eq!(out.population, state);
}

#[test]
fn a_run_is_a_function_of_its_seed() {
    let run = |seed| {
        Batches { batch: 7 }
            .run(&line(), Budget::evaluations(50), seed, &mut NoopObserver)
            .unwrap()
    };
    assert_eq!(run(3), run(3));
    assert_ne!(run(3).population, run(4).population);
}

#[test]
fn a_deserialized_population_is_checked_like_one_built_from_parts() {
    let mut p = Population::new(1, 2, 0);
    p.push(&[0.5], &[1.0, 2.0], &[], 0.0);
    let json = serde_json::to_string(&p).unwrap();
    assert_eq!(serde_json::from_str::<Population>(&json).unwrap(), p);
    let ragged = json.replace(
        "\"objective_values\":[1.0,2.0]",
        "\"objective_values\":[1.0]",
    );
    assert_ne!(ragged, json);
    assert!(serde_json::from_str::<Population>(&ragged).is_err());
}
