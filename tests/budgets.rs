//! One meaning of a budget for every built-in optimizer: exact evaluation
//! counts, iterations counted from the initial population, a run an
//! observer stops, a time limit, and the budgets a fixed schedule cannot
//! honour refused before anything is evaluated.

use std::time::Duration;

use loft::core::{
    Bounds, Budget, Control, CountingProblem, FnProblem, FnProblemWithConstraints, IterationView,
    NoopObserver, Observer, OptimizeError, Optimizer, Problem, RecordingObserver, Termination,
};
use loft::flock::{ConstantWeights, RandomSearch};
use loft::hmpio::{ModifiedMpio, ModifiedMpioParams};
use loft::mpio::{BasicMpio, MpioParams};
use loft::nsga2::{Nsga2, Nsga2Flavor, Nsga2Params};

/// A constrained two-objective problem in five variables, feasible on most of the box.
fn problem() -> impl Problem {
    FnProblemWithConstraints::new("disc", Bounds::unit(5).unwrap(), 2, 1, |x, f, g| {
        f[0] = x[0];
        f[1] = 1.0 - x[0] + x[1..].iter().sum::<f64>();
        g[0] = x[1] - 0.9;
    })
    .unwrap()
}

/// Every multi-objective optimizer of the workspace, with the base
/// evaluations of its initial population and of its fixed schedule, if any.
fn optimizers() -> Vec<(Box<dyn Optimizer>, u64, Option<u64>)> {
    vec![
        (
            Box::new(ModifiedMpio::new(ModifiedMpioParams::paper()).unwrap()),
            58,
            Some(780),
        ),
        (
            Box::new(BasicMpio::new(MpioParams::paper()).unwrap()),
            58,
            Some(780),
        ),
        (
            Box::new(Nsga2::new(Nsga2Params::new().population(20)).unwrap()),
            20,
            None,
        ),
        (
            Box::new(
                Nsga2::new(
                    Nsga2Params::new()
                        .population(20)
                        .flavor(Nsga2Flavor::seshadri()),
                )
                .unwrap(),
            ),
            20,
            None,
        ),
        (Box::new(RandomSearch::new(500)), 1, Some(500)),
        (Box::new(ConstantWeights::new()), 1, Some(1)),
    ]
}

#[test]
fn evaluation_budgets_are_exact_for_every_optimizer() {
    for (optimizer, initial, schedule) in optimizers() {
        let largest = schedule.unwrap_or(3_000);
        for n in [initial, initial + 1, (initial + largest) / 2, largest].map(|n| n.min(largest)) {
            let counted = CountingProblem::new(problem());
            let out = optimizer
                .run(&counted, Budget::evaluations(n), 5, &mut NoopObserver)
                .unwrap_or_else(|e| panic!("{} with {n}: {e}", optimizer.name()));
            assert_eq!(out.evaluations.base, n, "{} with {n}", optimizer.name());
            assert_eq!(
                counted.count(),
                out.evaluations.total(),
                "{}",
                optimizer.name()
            );
            assert_eq!(
                out.termination,
                Termination::EvaluationBudget,
                "{}",
                optimizer.name()
            );
        }
    }
}

#[test]
fn budgets_an_optimizer_cannot_honour_are_refused_before_any_evaluation() {
    for (optimizer, initial, schedule) in optimizers() {
        let counted = CountingProblem::new(problem());
        if initial > 1 {
            let e = optimizer
                .run(
                    &counted,
                    Budget::evaluations(initial - 1),
                    5,
                    &mut NoopObserver,
                )
                .unwrap_err();
            assert!(
                matches!(e, OptimizeError::BudgetTooSmall { .. }),
                "{}: {e}",
                optimizer.name()
            );
        }
        match schedule {
            Some(total) => {
                let e = optimizer
                    .run(
                        &counted,
                        Budget::evaluations(total + 1),
                        5,
                        &mut NoopObserver,
                    )
                    .unwrap_err();
                assert!(
                    matches!(e, OptimizeError::ScheduleTooShort { schedule_evaluations, .. } if schedule_evaluations == total),
                    "{}: {e}",
                    optimizer.name()
                );
            }
            None => {
                let e = optimizer
                    .run(&counted, Budget::unlimited(), 5, &mut NoopObserver)
                    .unwrap_err();
                assert!(
                    matches!(e, OptimizeError::UnboundedBudget { .. }),
                    "{}: {e}",
                    optimizer.name()
                );
            }
        }
        assert_eq!(
            counted.count(),
            0,
            "{} evaluated something",
            optimizer.name()
        );
    }
}

#[test]
fn iterations_count_from_the_initial_population_for_every_optimizer() {
    for (optimizer, _, schedule) in optimizers() {
        if schedule == Some(1) {
            continue; // the constant weights have no iteration after the initial population
        }
        let mut views = RecordingObserver::default();
        let out = optimizer
            .run(&problem(), Budget::iterations(3), 5, &mut views)
            .unwrap();
        assert_eq!(out.iterations, 3, "{}", optimizer.name());
        assert_eq!(
            out.termination,
            Termination::IterationBudget,
            "{}",
            optimizer.name()
        );
        let seen: Vec<u64> = views.records.iter().map(|r| r.iteration).collect();
        assert_eq!(seen, [0, 1, 2, 3], "{}", optimizer.name());
        assert_eq!(
            views.records[3].population,
            out.population,
            "{}",
            optimizer.name()
        );
    }
}

/// Stops at iteration `.0`.
struct StopAt(u64);

impl Observer for StopAt {
    fn observe(&mut self, view: &IterationView<'_>) -> Control {
        if view.iteration >= self.0 {
            Control::Stop
        } else {
            Control::Continue
        }
    }
}

#[test]
fn an_observer_stops_every_optimizer_and_a_time_limit_too() {
    for (optimizer, initial, schedule) in optimizers() {
        let budget = match schedule {
            Some(_) => Budget::unlimited(),
            None => Budget::evaluations(3_000),
        };
        if schedule != Some(1) {
            let out = optimizer
                .run(&problem(), budget, 5, &mut StopAt(2))
                .unwrap();
            assert_eq!(
                (out.iterations, out.termination),
                (2, Termination::Observer),
                "{}",
                optimizer.name()
            );
        }
        let out = optimizer
            .run(
                &problem(),
                budget.and_time(Duration::ZERO),
                5,
                &mut NoopObserver,
            )
            .unwrap();
        assert_eq!(out.iterations, 0, "{}", optimizer.name());
        assert_eq!(out.evaluations.base, initial, "{}", optimizer.name());
        let expected = if schedule == Some(1) {
            Termination::ScheduleComplete
        } else {
            Termination::TimeLimit
        };
        assert_eq!(out.termination, expected, "{}", optimizer.name());
    }
}

#[test]
fn the_single_objective_pio_runs_its_schedule_through_the_same_executor() {
    use loft::mpio::{Pio, PioParams};
    let pio = Pio::new(PioParams {
        map_compass_iterations: 5,
        landmark_iterations: 8,
        ..PioParams::default()
    })
    .unwrap();
    let sphere = FnProblem::new(
        "sphere",
        Bounds::uniform(2, -1.0, 1.0).unwrap(),
        1,
        |x, f| {
            f[0] = x.iter().map(|v| v * v).sum();
        },
    )
    .unwrap();
    let out = pio
        .run(&sphere, Budget::unlimited(), 3, &mut NoopObserver)
        .unwrap();
    assert_eq!(out.iterations, 8);
    assert_eq!(out.termination, Termination::ScheduleComplete);
    // 30 pigeons, 5 map-and-compass iterations, then 3 landmark halvings: 15, 8, 4.
    assert_eq!(out.evaluations.base, 30 * 6 + 15 + 8 + 4);
    let cut = pio
        .run(&sphere, Budget::evaluations(100), 3, &mut NoopObserver)
        .unwrap();
    assert_eq!(cut.evaluations.base, 100);
}
