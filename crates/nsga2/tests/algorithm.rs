//! The NSGA-II run: budgets, counting, determinism, observer, survival,
//! constraints, errors.

mod common;

use common::{brute_force_ranks, dtlz2, half_plane, zdt1};
use loft_core::{
    Bounds, Budget, CountingProblem, EvaluationError, FnProblem, NonFinitePolicy, NoopObserver,
    OptimizeError, Optimizer, Outcome, Problem, ProblemError, RecordingObserver,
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
            .flavor(Nsga2Flavor::Seshadri)
            .mating_pool(Some(pool)),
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
        assert_eq!(observer.snapshots.len() as u64, out.iterations);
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
    assert_eq!(observer.snapshots.len(), 20);
    // Children per generation: between Spool (all mutations) and 2 Spool (all crossovers).
    let children = out.evaluations.base - 20;
    assert!((20 * 25..=20 * 50).contains(&children), "{children}");
    assert_eq!(problem.count(), out.evaluations.base);
    // Expected 1.9 Spool = 47.5 per generation; 20 generations: 950 ± a few dozen.
    assert!((850..=1000).contains(&children), "{children}");
    // The evaluation budget still caps it.
    let out = run(&nsga2, &problem, Budget::evaluations(300), 3);
    assert_eq!(out.evaluations.base, 300);
    assert!(out.iterations < 20);
}

#[test]
fn generation_budget_and_own_cap_take_the_smaller() {
    let problem = zdt1(4);
    let out = run(&deb(10), &problem, Budget::iterations(7), 2);
    assert_eq!((out.iterations, out.evaluations.base), (7, 80));
    let capped = Nsga2::new(Nsga2Params::new().population(10).max_generations(Some(3))).unwrap();
    assert_eq!(
        run(&capped, &problem, Budget::iterations(7), 2).iterations,
        3
    );
    assert_eq!(run(&capped, &problem, Budget::unlimited(), 2).iterations, 3);
    let out = run(&capped, &problem, Budget::evaluations(25), 2);
    assert_eq!((out.iterations, out.evaluations.base), (2, 25));
    // Zero generations: the initial population only, no observer call.
    let mut observer = RecordingObserver::default();
    let out = deb(10)
        .run(&problem, Budget::iterations(0), 2, &mut observer)
        .unwrap();
    assert_eq!((out.iterations, out.evaluations.base), (0, 10));
    assert!(observer.snapshots.is_empty());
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
        let s = &observer.snapshots;
        assert_eq!(s.len() as u64, out.iterations);
        for (k, snapshot) in s.iter().enumerate() {
            assert_eq!(snapshot.iteration, k as u64 + 1);
            assert_eq!(snapshot.violations.len(), 10);
            assert_eq!(snapshot.objective_values.len(), 20);
            if k > 0 {
                assert!(snapshot.evaluations.base > s[k - 1].evaluations.base);
            }
        }
        let last = s.last().unwrap();
        assert_eq!(last.evaluations, out.evaluations);
        assert_eq!(last.objective_values, out.population.objective_matrix());
        assert_eq!(last.decisions, out.population.decision_matrix());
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
        for s in &observer.snapshots {
            for x in s.decisions.chunks(3) {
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
        half in 1usize..12, extra in 0u64..300, seed in any::<u64>(), seshadri_flavour in any::<bool>(),
    ) {
        let n = 2 * half;
        let problem = CountingProblem::new(zdt1(3));
        let nsga2 = if seshadri_flavour { seshadri(n, half.max(2)) } else { deb(n) };
        let budget = n as u64 + extra;
        let out = run(&nsga2, &problem, Budget::evaluations(budget), seed);
        prop_assert_eq!(out.evaluations.base, budget);
        prop_assert_eq!(problem.count(), budget);
        prop_assert_eq!(out.population.len(), n);
    }
}

#[test]
fn reused_buffers_change_no_result() {
    // One optimizer, problems of different shapes in turn, then concurrently:
    // every outcome equals the one of a fresh optimizer on a fresh thread
    // (whose buffers no run has used before).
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
    // Changing the flavour or the sorter also starts from clean buffers.
    let oracle = shared.clone().with_sort_algorithm(SortAlgorithm::DebFast);
    assert_eq!(
        run(&oracle, problems[0], Budget::evaluations(300), 21),
        fresh[0]
    );
}

#[test]
fn a_run_nested_inside_a_problem_gets_its_own_buffers() {
    // The inner run needs buffers while the outer run holds the thread's.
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
