//! The NSGA-II run: budgets, counting, determinism, observer, survival,
//! constraints, errors.

mod common;

use std::time::Duration;

use common::{brute_force_ranks, dtlz2, half_plane, zdt1};
use loft_core::{
    total_violation, Bounds, Budget, Control, CountingProblem, Evaluation, EvaluationError,
    FnProblem, FnProblemWithConstraints, IterationView, NonFinitePolicy, NoopObserver,
    OptimizeError, Optimizer, Outcome, Problem, ProblemError, RecordingObserver, Termination,
};
use loft_nsga2::{survivors, Nsga2, Nsga2Error, Nsga2Flavor, Nsga2Params};
use loft_pareto::{crowding_distance, CrowdingVariant, ObjectiveMatrix, SortAlgorithm};
use proptest::prelude::*;

fn deb(population: usize) -> Nsga2 {
    Nsga2::new(Nsga2Params::new().population(population)).unwrap()
}

fn seshadri(population: usize, pool: usize) -> Nsga2 {
    Nsga2::new(
        Nsga2Params::new()
            .population(population)
            .flavor(Nsga2Flavor::Seshadri {
                mating_pool: Some(pool),
                tournament_size: 2,
            }),
    )
    .unwrap()
}

fn run(nsga2: &Nsga2, problem: &dyn Problem, budget: Budget, seed: u64) -> Outcome {
    nsga2.run(problem, budget, seed, &mut NoopObserver).unwrap()
}

#[test]
fn name_is_nsga2_and_it_is_object_safe() {
    let optimizers: Vec<Box<dyn Optimizer>> = vec![Box::new(deb(4))];
    assert_eq!(optimizers[0].name(), "nsga2");
}

#[test]
fn the_paper_budget_is_20_plus_38_generations_of_20() {
    let problem = CountingProblem::new(zdt1(5));
    let nsga2 = Nsga2::new(Nsga2Params::paper_equal_budget()).unwrap();
    let out = run(&nsga2, &problem, Budget::evaluations(780), 1);
    assert_eq!(out.evaluations.base, 780);
    assert_eq!(out.evaluations.recreations, 0);
    assert_eq!(problem.count(), 780);
    assert_eq!(out.iterations, 38);
    assert_eq!(out.population.len(), 20);
    assert_eq!(out.termination, Termination::EvaluationBudget);
}

#[test]
fn evaluation_count_equals_budget_for_partial_last_generations() {
    let problem = CountingProblem::new(zdt1(3));
    let nsga2 = deb(20);
    let mut before = 0;
    for budget in [20u64, 21, 39, 40, 41, 777, 1000] {
        let mut observer = RecordingObserver::default();
        let out = nsga2
            .run(&problem, Budget::evaluations(budget), 9, &mut observer)
            .unwrap();
        assert_eq!(out.evaluations.base, budget);
        assert_eq!(problem.count() - before, budget);
        before = problem.count();
        assert_eq!(out.iterations, (budget - 20).div_ceil(20));
        assert_eq!(out.termination, Termination::EvaluationBudget);
        // The initial population is iteration 0, and the observer sees it.
        assert_eq!(observer.records.len() as u64, out.iterations + 1);
        assert_eq!(out.population.len(), 20);
    }
}

#[test]
fn seshadri_budget_truncates_the_last_generation() {
    let problem = CountingProblem::new(zdt1(3));
    let nsga2 = Nsga2::new(Nsga2Params::paper_table().max_generations(None)).unwrap();
    let mut before = 0;
    for budget in [20u64, 21, 67, 500, 780] {
        let out = run(&nsga2, &problem, Budget::evaluations(budget), 4);
        assert_eq!(out.evaluations.base, budget);
        assert_eq!(problem.count() - before, budget);
        before = problem.count();
        assert_eq!(out.population.len(), 20);
    }
}

#[test]
fn paper_table_runs_its_own_20_generations() {
    let problem = CountingProblem::new(zdt1(5));
    let nsga2 = Nsga2::new(Nsga2Params::paper_table()).unwrap();
    let mut observer = RecordingObserver::default();
    let out = nsga2
        .run(&problem, Budget::unlimited(), 3, &mut observer)
        .unwrap();
    assert_eq!(out.iterations, 20);
    assert_eq!(out.termination, Termination::ScheduleComplete);
    assert_eq!(observer.records.len(), 21);
    // Children per generation: between Spool (all mutations) and 2 Spool (all crossovers).
    let children = out.evaluations.base - 20;
    assert!((20 * 25..=20 * 50).contains(&children), "{children}");
    assert_eq!(problem.count(), out.evaluations.base);
    // Expected 1.9 Spool = 47.5 per generation; 20 generations: 950 ± a few dozen.
    assert!((850..=1000).contains(&children), "{children}");
    // An evaluation budget the schedule surely reaches caps it: at least
    // Spool = 25 children a generation, 20 + 20·25 = 520 evaluations.
    for budget in [300, 520] {
        let out = run(&nsga2, &problem, Budget::evaluations(budget), 3);
        assert_eq!(out.evaluations.base, budget);
        assert!(out.iterations <= 20);
        assert_eq!(out.termination, Termination::EvaluationBudget);
    }
    // One the schedule may end before is refused, naming what to change.
    match nsga2.run(&problem, Budget::evaluations(521), 3, &mut NoopObserver) {
        Err(OptimizeError::ScheduleTooShort {
            schedule_evaluations: 520,
            schedule_iterations: 20,
            hint,
            ..
        }) => assert!(hint.contains("Nsga2Params::max_generations"), "{hint}"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn own_generation_cap_is_a_schedule_that_a_budget_must_fit() {
    let problem = zdt1(4);
    let out = run(&deb(10), &problem, Budget::iterations(7), 2);
    assert_eq!((out.iterations, out.evaluations.base), (7, 80));
    assert_eq!(out.termination, Termination::IterationBudget);
    let capped = Nsga2::new(Nsga2Params::new().population(10).max_generations(Some(3))).unwrap();
    let out = run(&capped, &problem, Budget::unlimited(), 2);
    assert_eq!((out.iterations, out.evaluations.base), (3, 40));
    assert_eq!(out.termination, Termination::ScheduleComplete);
    let out = run(&capped, &problem, Budget::iterations(2), 2);
    assert_eq!(
        (out.iterations, out.termination),
        (2, Termination::IterationBudget)
    );
    let out = run(&capped, &problem, Budget::evaluations(25), 2);
    assert_eq!((out.iterations, out.evaluations.base), (2, 25));
    // A budget the schedule ends before is refused, not silently shortened.
    for budget in [Budget::iterations(7), Budget::evaluations(41)] {
        assert!(matches!(
            capped.run(&problem, budget, 2, &mut NoopObserver),
            Err(OptimizeError::ScheduleTooShort {
                schedule_evaluations: 40,
                schedule_iterations: 3,
                ..
            })
        ));
    }
    // Zero generations: the initial population only, which the observer sees.
    let mut observer = RecordingObserver::default();
    let out = deb(10)
        .run(&problem, Budget::iterations(0), 2, &mut observer)
        .unwrap();
    assert_eq!((out.iterations, out.evaluations.base), (0, 10));
    assert_eq!(observer.records.len(), 1);
    assert_eq!(observer.records[0].population, out.population);
    assert!(!out.first_front.is_empty());
}

#[test]
fn budget_errors_are_typed() {
    let problem = zdt1(3);
    assert!(matches!(
        deb(10).run(&problem, Budget::unlimited(), 0, &mut NoopObserver),
        Err(OptimizeError::UnboundedBudget { .. })
    ));
    assert_eq!(
        deb(10).run(&problem, Budget::evaluations(9), 0, &mut NoopObserver),
        Err(OptimizeError::BudgetTooSmall {
            optimizer: "nsga2".into(),
            needed: 10,
            given: 9
        })
    );
    assert!(matches!(
        deb(10).with_sort_algorithm(SortAlgorithm::Sweep2d).run(
            &dtlz2(2),
            Budget::iterations(1),
            0,
            &mut NoopObserver
        ),
        Err(OptimizeError::Problem(ProblemError::Unsupported { .. }))
    ));
}

#[test]
fn parameter_errors_are_typed() {
    assert_eq!(
        Nsga2::new(Nsga2Params::new().population(1)),
        Err(Nsga2Error::Population { population: 1 })
    );
    assert_eq!(
        Nsga2::new(Nsga2Params::new().population(7)),
        Err(Nsga2Error::OddPopulation { population: 7 })
    );
    assert!(matches!(
        Nsga2::new(Nsga2Params::new().mutation_eta(-0.5)),
        Err(Nsga2Error::DistributionIndex { field: "mutation_eta", value }) if value == -0.5
    ));
    assert!(matches!(
        Nsga2::new(Nsga2Params::new().crossover_probability(-0.0001)),
        Err(Nsga2Error::Probability {
            field: "crossover_probability",
            ..
        })
    ));
    assert_eq!(
        Nsga2::new(Nsga2Params::new().max_generations(Some(0))),
        Err(Nsga2Error::MaxGenerations { generations: 0 })
    );
}

#[test]
fn runs_are_deterministic_bit_for_bit() {
    for nsga2 in [deb(12), seshadri(12, 9)] {
        for problem in [&zdt1(6) as &dyn Problem, &half_plane(), &dtlz2(3)] {
            let a = run(&nsga2, problem, Budget::evaluations(400), 77);
            let b = run(&nsga2, problem, Budget::evaluations(400), 77);
            assert_eq!(a, b);
            let bits = |o: &Outcome| -> Vec<u64> {
                o.population
                    .decision_matrix()
                    .iter()
                    .map(|v| v.to_bits())
                    .collect()
            };
            assert_eq!(bits(&a), bits(&b));
            let c = run(&nsga2, problem, Budget::evaluations(400), 78);
            assert_ne!(a.population, c.population);
        }
    }
}

#[test]
fn value_stability_of_a_tiny_run() {
    // Pinned output (style item 6): a change of draws, operator order or
    // survival shows up here. Update deliberately, with a note why.
    let problem = zdt1(2);
    let out = run(&deb(6), &problem, Budget::evaluations(66), 2024);
    let pinned: Vec<u64> = out
        .population
        .decision_matrix()
        .iter()
        .map(|v| v.to_bits())
        .collect();
    assert_eq!(
        pinned,
        PINNED_TINY_RUN,
        "{:?}",
        out.population.decision_matrix()
    );
}

// Re-pinned when survival began listing the survivors in the Pareto order
// ([LN14]) and the root for η = 20 stopped using libm ([LN15]).
const PINNED_TINY_RUN: &[u64] = &[
    4555657696126766592,
    4602429814828658683,
    4555657696126766592,
    4602429814828658683,
    4595223786559332340,
    4599452035611072696,
    4571307204806128844,
    4599634894095629969,
    4589398077980168553,
    4599452035611072696,
    4568425153386633088,
    4602006980519512221,
];

#[test]
fn sorting_algorithm_does_not_change_the_result() {
    for (problem, m) in [
        (&zdt1(5) as &dyn Problem, 2),
        (&dtlz2(4), 3),
        (&half_plane(), 2),
    ] {
        let _ = m;
        let fast = run(&deb(16), problem, Budget::evaluations(600), 5);
        let oracle = run(
            &deb(16).with_sort_algorithm(SortAlgorithm::DebFast),
            problem,
            Budget::evaluations(600),
            5,
        );
        assert_eq!(fast, oracle);
    }
}

#[test]
fn observer_sees_every_generation() {
    let problem = zdt1(4);
    for nsga2 in [deb(10), seshadri(10, 6)] {
        let mut observer = RecordingObserver::default();
        let out = nsga2
            .run(&problem, Budget::evaluations(235), 8, &mut observer)
            .unwrap();
        let s = &observer.records;
        assert_eq!(s.len() as u64, out.iterations + 1);
        assert_eq!(s[0].evaluations.base, 10);
        for (k, record) in s.iter().enumerate() {
            assert_eq!(record.iteration, k as u64);
            assert_eq!(record.population.len(), 10);
            assert_eq!(record.population.objective_count(), 2);
            if k > 0 {
                assert!(record.evaluations.base > s[k - 1].evaluations.base);
            }
        }
        let last = s.last().unwrap();
        assert_eq!(last.evaluations, out.evaluations);
        assert_eq!(last.population, out.population);
    }
}

#[test]
fn first_front_is_the_constrained_first_front_of_the_final_population() {
    for nsga2 in [deb(20), seshadri(20, 10), deb(22)] {
        for seed in 0..5 {
            for budget in [22u64, 60, 300] {
                let out = run(&nsga2, &half_plane(), Budget::evaluations(budget), seed);
                let p = &out.population;
                let ranks = brute_force_ranks(p.objective_matrix(), 2, p.violations());
                let expected: Vec<usize> = (0..p.len()).filter(|&i| ranks[i] == 0).collect();
                assert_eq!(out.first_front, expected, "seed {seed} budget {budget}");
            }
        }
    }
}

#[test]
fn constrained_problem_converges_to_the_feasible_front() {
    // The feasible front is the segment x + y = 1. A point slightly above it
    // stays non-dominated as long as no other member lies in the small
    // triangle below it, so the check is on the mean distance and the spread,
    // with a loose bound on the worst member.
    let out = run(&deb(40), &half_plane(), Budget::evaluations(8000), 13);
    assert!(out.first_front.len() >= 30);
    let mut worst: f64 = 0.0;
    let mut total = 0.0;
    for &i in &out.first_front {
        assert!(out.population.is_feasible(i));
        let x = out.population.decision(i);
        worst = worst.max(x[0] + x[1] - 1.0);
        total += x[0] + x[1] - 1.0;
    }
    let mean = total / out.first_front.len() as f64;
    assert!(worst < 0.06 && mean < 0.01, "worst {worst}, mean {mean}");
    let xs = out
        .first_front
        .iter()
        .map(|&i| out.population.decision(i)[0]);
    let (lo, hi) = xs.fold((1.0f64, 0.0f64), |(lo, hi), x| (lo.min(x), hi.max(x)));
    assert!(lo < 0.01 && hi > 0.99, "spread {lo}..{hi}");
}

#[test]
fn population_sizes_of_the_form_4q_plus_2_work() {
    let problem = CountingProblem::new(zdt1(3));
    for n in [2usize, 6, 10, 22] {
        let out = run(&deb(n), &problem, Budget::evaluations(n as u64 * 5 + 1), 1);
        assert_eq!(out.evaluations.base, n as u64 * 5 + 1);
        assert_eq!(out.population.len(), n);
    }
}

#[test]
fn final_population_stays_in_bounds_including_degenerate_variables() {
    let bounds = Bounds::new(vec![-2.0, 3.0, 0.0], vec![5.0, 3.0, 1e-3]).unwrap();
    let problem = FnProblem::new("box", bounds.clone(), 2, |x, f| {
        f[0] = x[0] * x[0] + x[2];
        f[1] = (x[0] - 1.0).powi(2) + x[1] - x[2];
    })
    .unwrap();
    for nsga2 in [deb(12), seshadri(12, 8)] {
        let mut observer = RecordingObserver::default();
        nsga2
            .run(&problem, Budget::evaluations(600), 3, &mut observer)
            .unwrap();
        for r in &observer.records {
            for x in r.population.decision_matrix().chunks(3) {
                assert!(bounds.contains(x), "{x:?}");
                assert_eq!(x[1], 3.0);
            }
        }
    }
}

#[test]
fn non_finite_values_follow_the_policy() {
    let problem = FnProblem::new("nan-corner", Bounds::unit(2).unwrap(), 2, |x, f| {
        f[0] = x[0];
        f[1] = if x[0] < 0.2 {
            f64::NAN
        } else {
            1.0 - x[0] + x[1]
        };
    })
    .unwrap();
    assert!(matches!(
        deb(10).run(&problem, Budget::evaluations(200), 1, &mut NoopObserver),
        Err(OptimizeError::Evaluation(EvaluationError::NonFinite { .. }))
    ));
    let tolerant = Nsga2::new(
        Nsga2Params::new()
            .population(10)
            .non_finite(NonFinitePolicy::MarkInfeasible),
    )
    .unwrap();
    let out = run(&tolerant, &problem, Budget::evaluations(200), 1);
    assert_eq!(out.evaluations.base, 200);
    for &i in &out.first_front {
        assert!(out.population.objectives(i)[0] >= 0.2);
    }
}

/// Under `MarkInfeasible`, a member whose objectives are always NaN is
/// infeasible (violation `f64::MAX`) even on an unconstrained problem, so it
/// is never reported as a feasible point of the front.
#[test]
fn mark_infeasible_never_leaves_a_nan_member_feasible() {
    let always_nan = FnProblem::new("always-nan", Bounds::unit(2).unwrap(), 2, |_, f| {
        f[0] = f64::NAN;
        f[1] = f64::NAN;
    })
    .unwrap();
    let tolerant = Nsga2::new(
        Nsga2Params::new()
            .population(20)
            .non_finite(NonFinitePolicy::MarkInfeasible),
    )
    .unwrap();
    let out = run(&tolerant, &always_nan, Budget::evaluations(200), 3);
    assert_eq!(out.population.len(), 20);
    assert!(out.population.violations().iter().all(|&v| v == f64::MAX));
    for &i in &out.first_front {
        assert!(
            out.population.violations()[i] > 0.0,
            "member {i} reported feasible"
        );
    }
}

prop_compose! {
    /// Points on a small integer grid (many ties and duplicates), some infeasible.
    fn point_set()(n in 1usize..40, m in 1usize..4)(
        values in prop::collection::vec(0u8..5, n * m),
        violations in prop::collection::vec(prop_oneof![3 => Just(0.0), 1 => (1u8..4).prop_map(f64::from)], n),
        m in Just(m),
        keep in 0usize..45,
    ) -> (Vec<f64>, usize, Vec<f64>, usize) {
        (values.into_iter().map(f64::from).collect(), m, violations, keep)
    }
}

proptest! {
    #[test]
    fn survival_keeps_exactly_num_and_whole_better_fronts((f, m, cv, keep) in point_set()) {
        let n = cv.len();
        let kept = survivors(&f, m, &cv, keep).unwrap();
        prop_assert_eq!(kept.len(), keep.min(n));
        let mut sorted = kept.clone();
        sorted.sort_unstable();
        sorted.dedup();
        prop_assert_eq!(sorted.len(), kept.len());
        let ranks = brute_force_ranks(&f, m, &cv);
        let worst_kept = kept.iter().map(|&i| ranks[i]).max().unwrap_or(0);
        for i in (0..n).filter(|i| !kept.contains(i)) {
            // Nothing dropped is better than something kept.
            prop_assert!(ranks[i] >= worst_kept);
        }
        // Listed best first ([LN14]): fronts ascending, then crowding distance
        // (paper version, within the whole front) descending, then index.
        let matrix = ObjectiveMatrix::new(&f, m).unwrap();
        let mut crowding = vec![0.0; n];
        for r in 0..=ranks.iter().copied().max().unwrap_or(0) {
            let front: Vec<usize> = (0..n).filter(|&i| ranks[i] == r).collect();
            let d = crowding_distance(matrix, &front, CrowdingVariant::Paper).unwrap();
            for (&i, &c) in front.iter().zip(&d) {
                crowding[i] = c;
            }
        }
        for w in kept.windows(2) {
            let (a, b) = (w[0], w[1]);
            prop_assert!(ranks[a] <= ranks[b], "{:?}", kept);
            if ranks[a] == ranks[b] {
                let (ca, cb) = (crowding[a], crowding[b]);
                prop_assert!(ca > cb || (ca == cb && a < b), "{:?} {:?}", kept, crowding);
            }
        }
        let first: Vec<usize> = (0..n).filter(|&i| ranks[i] == 0).collect();
        if first.len() <= keep {
            for i in first {
                prop_assert!(kept.contains(&i), "lost non-dominated point {}", i);
            }
        }
    }

    #[test]
    fn evaluation_count_equals_any_budget(
        half in 1usize..12, extra in 0u64..300, seed in any::<u64>(),
        seshadri_pool in prop_oneof![Just(None), (2usize..30).prop_map(Some)],
    ) {
        let n = 2 * half;
        let problem = CountingProblem::new(zdt1(3));
        let nsga2 = match seshadri_pool { Some(pool) => seshadri(n, pool), None => deb(n) };
        let budget = n as u64 + extra;
        let out = run(&nsga2, &problem, Budget::evaluations(budget), seed);
        prop_assert_eq!(out.evaluations.base, budget);
        prop_assert_eq!(out.evaluations.recreations, 0);
        prop_assert_eq!(problem.count(), budget);
        prop_assert_eq!(out.population.len(), n);
        prop_assert_eq!(out.termination, Termination::EvaluationBudget);
    }

    #[test]
    fn an_iteration_budget_is_that_many_generations_after_the_initial_population(
        half in 1usize..10, k in 0u64..12, seed in any::<u64>(),
    ) {
        let n = 2 * half;
        let problem = CountingProblem::new(zdt1(3));
        let mut observer = RecordingObserver::default();
        let out = deb(n).run(&problem, Budget::iterations(k), seed, &mut observer).unwrap();
        prop_assert_eq!(out.iterations, k);
        prop_assert_eq!(out.evaluations.base, n as u64 * (k + 1));
        prop_assert_eq!(problem.count(), n as u64 * (k + 1));
        prop_assert_eq!(out.termination, Termination::IterationBudget);
        let seen: Vec<u64> = observer.records.iter().map(|r| r.iteration).collect();
        prop_assert_eq!(seen, (0..=k).collect::<Vec<_>>());
        for (r, expected) in observer.records.iter().zip((1..).map(|g| g * n as u64)) {
            prop_assert_eq!(r.evaluations.base, expected);
        }
        // Seshadri's generations make Spool..=2·Spool children each.
        let out = run(&seshadri(n + 1, 4), &problem, Budget::iterations(k), seed);
        prop_assert_eq!(out.iterations, k);
        let children = out.evaluations.base - (n as u64 + 1);
        prop_assert!((4 * k..=8 * k).contains(&children), "{}", children);
    }

    #[test]
    fn an_observer_stops_the_run_at_the_iteration_it_says(
        j in 0u64..10, seed in any::<u64>(), seshadri_flavour in any::<bool>(),
    ) {
        let nsga2 = if seshadri_flavour { seshadri(8, 5) } else { deb(8) };
        let mut observer = StopAt { at: j, seen: Vec::new(), last: None };
        let out = nsga2.run(&zdt1(3), Budget::evaluations(10_000), seed, &mut observer).unwrap();
        prop_assert_eq!(out.termination, Termination::Observer);
        prop_assert_eq!(out.iterations, j);
        prop_assert_eq!(&observer.seen, &(0..=j).collect::<Vec<_>>());
        // The outcome is the population the observer saw last.
        let (evaluations, decisions) = observer.last.unwrap();
        prop_assert_eq!(evaluations, out.evaluations.base);
        prop_assert_eq!(&decisions, out.population.decision_matrix());
        if !seshadri_flavour {
            prop_assert_eq!(out.evaluations.base, 8 * (j + 1));
        }
    }
}

/// Stops the run at iteration `at`, recording what it saw.
struct StopAt {
    at: u64,
    seen: Vec<u64>,
    last: Option<(u64, Vec<f64>)>,
}

impl loft_core::Observer for StopAt {
    fn observe(&mut self, view: &IterationView<'_>) -> Control {
        self.seen.push(view.iteration);
        self.last = Some((view.evaluations.base, view.population.decisions.to_vec()));
        if view.iteration == self.at {
            Control::Stop
        } else {
            Control::Continue
        }
    }
}

#[test]
fn a_time_limit_of_zero_ends_after_the_initial_population() {
    for nsga2 in [deb(10), seshadri(10, 4)] {
        for budget in [
            Budget::time(Duration::ZERO),
            Budget::evaluations(1_000).and_time(Duration::ZERO),
        ] {
            let out = run(&nsga2, &zdt1(3), budget, 5);
            assert_eq!(out.termination, Termination::TimeLimit);
            assert_eq!((out.iterations, out.evaluations.base), (0, 10));
            assert_eq!(out.population.len(), 10);
        }
    }
}

/// Two objectives and three constraints, two of them often violated.
fn three_constraints() -> impl Problem {
    let bounds = Bounds::new(vec![-1.0, 0.0, -2.0], vec![2.0, 1.0, 2.0]).unwrap();
    FnProblemWithConstraints::new("three-constraints", bounds, 2, 3, |x, f, g| {
        f[0] = x[0] * x[0] + x[2].abs();
        f[1] = (x[0] - 1.0).powi(2) + x[1];
        g[0] = 0.5 - x[0] - x[1];
        g[1] = x[2] * x[2] - 0.5;
        g[2] = -1.0 - x[1];
    })
    .unwrap()
}

#[test]
fn every_member_keeps_its_own_constraint_values() {
    // The outcome's g_k, objectives and violations are the problem's own for
    // every member, recomputed here, at every stage of the run: the rows
    // move together through survival.
    let problem = three_constraints();
    for (nsga2, n) in [(deb(12), 12), (seshadri(12, 7), 12), (deb(22), 22)] {
        for (budget, seed) in [(n, 1), (n + 1, 2), (200, 3), (1001, 4)] {
            let mut observer = RecordingObserver::default();
            let out = nsga2
                .run(&problem, Budget::evaluations(budget), seed, &mut observer)
                .unwrap();
            let populations = observer.records.iter().map(|r| &r.population);
            for p in populations.chain([&out.population]) {
                assert_eq!(p.constraint_count(), 3);
                assert_eq!(p.constraint_matrix().len(), 3 * p.len());
                let mut e = Evaluation::for_problem(&problem);
                for i in 0..p.len() {
                    problem.evaluate(p.decision(i), &mut e).unwrap();
                    assert_eq!(p.constraints(i), e.constraints(), "member {i}");
                    assert_eq!(p.objectives(i), e.objectives(), "member {i}");
                    assert_eq!(p.violation(i), total_violation(e.constraints()));
                }
            }
            // The initial population has infeasible members to check.
            let initial = &observer.records[0].population;
            assert!(initial.violations().iter().any(|&v| v > 0.0));
        }
    }
}

#[test]
fn a_shared_optimizer_gives_the_results_of_a_fresh_one() {
    // One optimizer, problems of different shapes in turn, then concurrently:
    // every outcome equals the one of a fresh optimizer on a fresh thread.
    let shared = deb(14);
    let problems: [&dyn Problem; 3] = [&zdt1(7), &dtlz2(2), &half_plane()];
    let fresh: Vec<Outcome> = problems
        .iter()
        .map(|p| {
            std::thread::scope(|scope| {
                scope
                    .spawn(|| run(&deb(14), *p, Budget::evaluations(300), 21))
                    .join()
                    .unwrap()
            })
        })
        .collect();
    for _ in 0..2 {
        for (p, expected) in problems.iter().zip(&fresh) {
            assert_eq!(&run(&shared, *p, Budget::evaluations(300), 21), expected);
        }
    }
    std::thread::scope(|scope| {
        let handles: Vec<_> = (0..4)
            .map(|k| {
                let (shared, problem, expected) = (&shared, problems[k % 3], &fresh[k % 3]);
                scope.spawn(move || {
                    assert_eq!(
                        &run(shared, problem, Budget::evaluations(300), 21),
                        expected
                    )
                })
            })
            .collect();
        for h in handles {
            h.join().unwrap();
        }
    });
    // Changing the sorter changes no result either.
    let oracle = shared.clone().with_sort_algorithm(SortAlgorithm::DebFast);
    assert_eq!(
        run(&oracle, problems[0], Budget::evaluations(300), 21),
        fresh[0]
    );
}

#[test]
fn a_run_nested_inside_a_problem_is_independent_of_the_outer_run() {
    let inner = deb(4);
    let expected = run(&inner, &zdt1(2), Budget::evaluations(12), 1);
    let nested = FnProblem::new("nested", Bounds::unit(1).unwrap(), 2, move |x, f| {
        let out = run(&inner, &zdt1(2), Budget::evaluations(12), 1);
        assert_eq!(out, expected);
        f[0] = x[0] + out.population.objectives(0)[0];
        f[1] = 1.0 - x[0];
    })
    .unwrap();
    let out = run(&deb(6), &nested, Budget::evaluations(18), 2);
    assert_eq!(out.evaluations.base, 18);
    assert_eq!(out.population.len(), 6);
}

#[test]
fn errors_leave_the_optimizer_usable() {
    let nsga2 = deb(10);
    let nan = FnProblem::new("nan", Bounds::unit(2).unwrap(), 2, |_, f| {
        f[0] = f64::NAN;
        f[1] = 0.0;
    })
    .unwrap();
    assert!(nsga2
        .run(&nan, Budget::evaluations(100), 1, &mut NoopObserver)
        .is_err());
    let problem = zdt1(3);
    assert_eq!(
        run(&nsga2, &problem, Budget::evaluations(100), 1),
        run(&deb(10), &problem, Budget::evaluations(100), 1)
    );
}
