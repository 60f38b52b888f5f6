//! The schedule of spec §3.8 seen from outside: evaluation counts, population
//! sizes, budget stops, determinism, and basic MPIO = modified MPIO at p1 = 1
//! is checked in loft-hmpio.

mod common;

use common::{bnh, survivors, zdt1};
use loft_core::{
    Budget, CountingProblem, NoopObserver, OptimizeError, Optimizer, RecordingObserver, Termination,
};
use loft_mpio::{BasicMpio, GlobalBestDraw, MpioParams, RandomDraws};

#[test]
fn table_2_runs_780_base_evaluations_and_ends_with_20_pigeons() {
    let problem = CountingProblem::new(zdt1(5));
    let mpio = BasicMpio::new(MpioParams::paper()).unwrap();
    let mut views = RecordingObserver::default();
    let out = mpio
        .run(&problem, Budget::unlimited(), 11, &mut views)
        .unwrap();
    assert_eq!(out.evaluations.base, 780);
    assert_eq!(out.evaluations.recreations, 0);
    assert_eq!(problem.count(), 780, "counted from outside");
    assert_eq!(out.population.len(), 20);
    // The initial population is iteration 0 (the paper's Nc = 1), then 19 rounds.
    assert_eq!(out.iterations, 19);
    assert_eq!(out.termination, Termination::ScheduleComplete);
    // The observer sees Nc = 1..=20 with N = 58, 56, ..., 20 pigeons.
    assert_eq!(views.records.len(), 20);
    let mut evaluations = 0;
    for (k, v) in views.records.iter().enumerate() {
        let n = 58 - 2 * k;
        assert_eq!(v.iteration, k as u64);
        assert_eq!(v.population.len(), n);
        assert_eq!(v.population.decision_matrix().len(), 5 * n);
        // Round k evaluates the N - N_d pigeons that are not deleted.
        evaluations += if k == 0 { 58 } else { n as u64 };
        assert_eq!(v.evaluations.base, evaluations);
        assert_eq!(v.evaluations.recreations, 0);
        assert_eq!(v.population.objective_count(), 2);
    }
    // The first front is non-empty, ascending, and mutually non-dominated.
    let front = &out.first_front;
    assert!(!front.is_empty());
    assert!(front.windows(2).all(|w| w[0] < w[1]));
    for &a in front {
        for &b in front {
            assert!(!loft_pareto::dominates(
                out.population.objectives(a),
                out.population.objectives(b)
            ));
        }
    }
}

#[test]
fn same_seed_same_outcome_other_seed_other_outcome() {
    let problem = zdt1(5);
    for params in [
        MpioParams::paper(),
        MpioParams {
            random_draws: RandomDraws::PerDimension,
            global_best_draw: GlobalBestDraw::PerPigeon,
            ..MpioParams::paper()
        },
    ] {
        let mpio = BasicMpio::new(params).unwrap();
        let a = mpio
            .run(&problem, Budget::unlimited(), 5, &mut NoopObserver)
            .unwrap();
        let b = mpio
            .run(&problem, Budget::unlimited(), 5, &mut NoopObserver)
            .unwrap();
        let c = mpio
            .run(&problem, Budget::unlimited(), 6, &mut NoopObserver)
            .unwrap();
        assert_eq!(a, b);
        assert_ne!(a.population, c.population);
    }
    // The options change the search.
    let default = BasicMpio::new(MpioParams::paper()).unwrap();
    let per_dimension = BasicMpio::new(MpioParams {
        random_draws: RandomDraws::PerDimension,
        ..MpioParams::paper()
    })
    .unwrap();
    assert_ne!(
        default
            .run(&problem, Budget::unlimited(), 5, &mut NoopObserver)
            .unwrap()
            .population,
        per_dimension
            .run(&problem, Budget::unlimited(), 5, &mut NoopObserver)
            .unwrap()
            .population
    );
}

#[test]
fn an_evaluation_cap_stops_mid_round_exactly_at_the_cap() {
    let problem = CountingProblem::new(zdt1(5));
    let mpio = BasicMpio::new(MpioParams::paper()).unwrap();
    // 58 + 56 = 114 after round 1; the cap of 150 falls in round 2.
    let mut views = RecordingObserver::default();
    let out = mpio
        .run(&problem, Budget::evaluations(150), 1, &mut views)
        .unwrap();
    assert_eq!(out.evaluations.base, 150);
    assert_eq!(problem.count(), 150);
    assert_eq!(out.iterations, 2);
    assert_eq!(out.termination, Termination::EvaluationBudget);
    // The round in which the budget ran out still deletes its N_d worst.
    assert_eq!(out.population.len(), 54);
    assert_eq!(views.records.len(), 3);
    // Only the first 150 - 114 = 36 survivors (in index order) were updated;
    // the other 18 keep their state of round 1. The survivors are round 1's
    // pigeons without the two worst of its Pareto sorting scheme.
    let before = &views.records[1].population;
    let survivors = survivors(before, 2, false);
    assert_eq!(survivors.len(), 54);
    let after = &out.population;
    for (k, &i) in survivors.iter().enumerate().skip(36) {
        assert_eq!(after.decision(k), before.decision(i), "row {k}");
        assert_eq!(after.objectives(k), before.objectives(i));
    }
    // The updated ones moved (greedy retention keeps an old state rarely).
    let moved = survivors[..36]
        .iter()
        .enumerate()
        .filter(|&(k, &i)| after.decision(k) != before.decision(i))
        .count();
    assert!(moved >= 30, "{moved} of 36 updated pigeons moved");
}

#[test]
fn an_iteration_cap_stops_after_that_many_rounds() {
    let problem = zdt1(5);
    let mpio = BasicMpio::new(MpioParams::paper()).unwrap();
    let out = mpio
        .run(&problem, Budget::iterations(5), 1, &mut NoopObserver)
        .unwrap();
    assert_eq!(out.iterations, 5);
    assert_eq!(out.termination, Termination::IterationBudget);
    assert_eq!(out.evaluations.base, 58 + 56 + 54 + 52 + 50 + 48);
    assert_eq!(out.population.len(), 48);
}

#[test]
fn a_budget_beyond_the_fixed_schedule_is_refused_naming_for_budget() {
    let mpio = BasicMpio::new(MpioParams::paper()).unwrap();
    for budget in [
        Budget::evaluations(20_000),
        Budget::iterations(50),
        Budget::evaluations(781).and_iterations(20),
    ] {
        let err = mpio
            .run(&zdt1(5), budget, 1, &mut NoopObserver)
            .unwrap_err();
        match &err {
            OptimizeError::ScheduleTooShort {
                schedule_evaluations: 780,
                schedule_iterations: 19,
                hint,
                ..
            } => assert!(hint.contains("MpioParams::for_budget"), "{hint}"),
            other => panic!("{budget:?}: {other:?}"),
        }
        assert!(err.to_string().contains("780 base evaluations"), "{err}");
    }
    // A budget the schedule reaches is exact; its own budget is the schedule.
    let exact = mpio
        .run(&zdt1(5), Budget::evaluations(780), 1, &mut NoopObserver)
        .unwrap();
    let own = mpio
        .run(&zdt1(5), Budget::unlimited(), 1, &mut NoopObserver)
        .unwrap();
    assert_eq!(exact.population, own.population);
    assert_eq!(exact.termination, Termination::EvaluationBudget);
    assert_eq!(own.termination, Termination::ScheduleComplete);
    // Either limit of a budget may be the one the schedule reaches.
    let either = mpio
        .run(
            &zdt1(5),
            Budget::evaluations(20_000).and_iterations(19),
            1,
            &mut NoopObserver,
        )
        .unwrap();
    assert_eq!(either.population, own.population);
}

#[test]
fn a_budget_below_the_initial_population_is_a_typed_error() {
    let mpio = BasicMpio::new(MpioParams::paper()).unwrap();
    let err = mpio
        .run(&zdt1(5), Budget::evaluations(57), 1, &mut NoopObserver)
        .unwrap_err();
    assert!(matches!(
        err,
        OptimizeError::BudgetTooSmall {
            needed: 58,
            given: 57,
            ..
        }
    ));
}

#[test]
fn a_schedule_fitted_to_a_budget_spends_it_exactly() {
    let params = MpioParams::for_budget(2_000, 30).unwrap();
    let problem = CountingProblem::new(bnh());
    let mpio = BasicMpio::new(params.clone()).unwrap();
    let out = mpio
        .run(
            &problem,
            Budget::evaluations(params.base_evaluations()),
            2,
            &mut NoopObserver,
        )
        .unwrap();
    assert_eq!(out.evaluations.base, params.base_evaluations());
    assert!(out.evaluations.base <= 2_000);
    assert_eq!(out.population.len(), 30);
    assert_eq!(problem.count(), out.evaluations.total());
    // The requested 2,000 itself is more than the fitted schedule performs.
    if params.base_evaluations() < 2_000 {
        assert!(matches!(
            mpio.run(&problem, Budget::evaluations(2_000), 2, &mut NoopObserver),
            Err(OptimizeError::ScheduleTooShort { .. })
        ));
    }
}

/// Six pigeons, three rounds, one deleted per round: 6 + 5 + 4 evaluations.
fn tiny_params() -> MpioParams {
    MpioParams {
        population: 6,
        max_iterations: 3,
        reduction: 1,
        ..MpioParams::paper()
    }
}

#[test]
fn value_stability_of_a_tiny_run() {
    // Pinned outputs: a change here means the algorithm or its use of the
    // random stream changed. Update deliberately, saying why.
    let params = tiny_params();
    let out = BasicMpio::new(params)
        .unwrap()
        .run(&zdt1(3), Budget::unlimited(), 2024, &mut NoopObserver)
        .unwrap();
    assert_eq!(out.evaluations.base, 6 + 5 + 4);
    assert_eq!(out.population.len(), 4);
    // Bit for bit (the constants are the shortest round-trip decimals).
    assert_eq!(out.population.objective_matrix(), &PINNED[..]);
}

const PINNED: [f64; 8] = [
    0.2166485968937097,
    4.835013666662621,
    0.5612445234818522,
    3.15806178283092,
    0.5704649608569148,
    3.192802060010474,
    0.312321942888543,
    5.374719968010186,
];

#[test]
fn a_problem_may_itself_run_mpio() {
    use loft_core::{Bounds, FnProblem};
    let inner = BasicMpio::new(MpioParams {
        population: 4,
        max_iterations: 2,
        reduction: 1,
        ..MpioParams::paper()
    })
    .unwrap();
    let expected = inner
        .run(&zdt1(2), Budget::unlimited(), 1, &mut NoopObserver)
        .unwrap();
    let nested = FnProblem::new("nested", Bounds::unit(1).unwrap(), 2, move |x, f| {
        let out = inner
            .run(&zdt1(2), Budget::unlimited(), 1, &mut NoopObserver)
            .unwrap();
        assert_eq!(out, expected);
        f[0] = x[0] + out.population.objectives(0)[0];
        f[1] = 1.0 - x[0];
    })
    .unwrap();
    let params = tiny_params();
    let out = BasicMpio::new(params)
        .unwrap()
        .run(&nested, Budget::unlimited(), 2, &mut NoopObserver)
        .unwrap();
    assert_eq!(out.evaluations.base, 6 + 5 + 4);
}
