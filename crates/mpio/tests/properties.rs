//! Invariants of the MPIO schedule, checked from outside on random
//! problems, bounds and parameters.

mod common;

use common::{bnh, half_feasible, parse_evaluation_log, survivors, Logged};
use loft_core::{
    Bounds, Budget, FnProblem, FnProblemWithConstraints, NoopObserver, Optimizer, Problem,
    RecordingObserver,
};
use loft_mpio::{recreate_while_infeasible, BasicMpio, GlobalBestDraw, MpioParams, RandomDraws};
use loft_pareto::constrained_dominates;
use proptest::prelude::*;

fn params_strategy() -> impl Strategy<Value = MpioParams> {
    (
        2usize..14,
        1usize..7,
        0usize..3,
        any::<bool>(),
        any::<bool>(),
    )
        .prop_filter_map(
            "schedule must keep a pigeon",
            |(n, it, nd, per_dim, per_pigeon)| {
                let p = MpioParams {
                    population: n,
                    max_iterations: it,
                    reduction: nd,
                    random_draws: if per_dim {
                        RandomDraws::PerDimension
                    } else {
                        RandomDraws::PerPigeon
                    },
                    global_best_draw: if per_pigeon {
                        GlobalBestDraw::PerPigeon
                    } else {
                        GlobalBestDraw::PerIteration
                    },
                    ..MpioParams::paper()
                };
                p.check().is_ok().then_some(p)
            },
        )
}

fn bounds_strategy() -> impl Strategy<Value = Bounds> {
    prop::collection::vec((-10.0f64..10.0, prop_oneof![Just(0.0), 0.0f64..5.0]), 1..5).prop_map(
        |b| {
            let lower: Vec<f64> = b.iter().map(|&(lo, _)| lo).collect();
            let upper: Vec<f64> = b.iter().map(|&(lo, w)| lo + w).collect();
            Bounds::new(lower, upper).unwrap()
        },
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// Positions never leave the bounds; a basic-MPIO pigeon moves at most
    /// max(|V_L|, |V_U|) · width per coordinate and round (Eq. 20); greedy
    /// retention never replaces a pigeon by one its old self dominates.
    #[test]
    fn bounds_velocity_limit_and_retention(params in params_strategy(), bounds in bounds_strategy(), seed in any::<u64>()) {
        let d = bounds.len();
        let targets: Vec<f64> = bounds.lower().iter().zip(bounds.upper()).map(|(l, u)| 0.3 * l + 0.7 * u).collect();
        let problem = FnProblem::new("pair", bounds.clone(), 2, move |x, f| {
            f[0] = x.iter().map(|v| v * v).sum();
            f[1] = x.iter().zip(&targets).map(|(v, t)| (v - t) * (v - t)).sum();
        }).unwrap();
        let mut views = RecordingObserver::default();
        let out = BasicMpio::new(params.clone()).unwrap()
            .run(&problem, Budget::unlimited(), seed, &mut views).unwrap();
        prop_assert_eq!(out.evaluations.base, params.base_evaluations());
        for v in &views.records {
            for x in v.population.decision_matrix().chunks(d) {
                prop_assert!(bounds.contains(x), "{:?} outside {:?}", x, bounds);
            }
        }
        prop_assert!(out.population.decision_matrix().chunks(d).all(|x| bounds.contains(x)));
        let step = params.velocity_lower.abs().max(params.velocity_upper.abs());
        for pair in views.records.windows(2) {
            let (old, new) = (&pair[0].population, &pair[1].population);
            let map = survivors(old, params.reduction, false);
            prop_assert_eq!(map.len(), new.len());
            for (k, &i) in map.iter().enumerate() {
                for j in 0..d {
                    let moved = (new.decision(k)[j] - old.decision(i)[j]).abs();
                    prop_assert!(moved <= step * bounds.width(j) + 1e-12, "moved {}", moved);
                }
                prop_assert!(!constrained_dominates(
                    old.objectives(i), old.violation(i),
                    new.objectives(k), new.violation(k),
                ));
            }
        }
    }

    /// Re-creation happens only to an infeasible pigeon, stops at the first
    /// feasible sample, and never exceeds the limit.
    #[test]
    fn recreation_only_while_infeasible(first in prop_oneof![Just(0.0), 0.0f64..2.0],
                                        pattern in prop::collection::vec(prop_oneof![Just(0.0), 0.01f64..3.0], 0..30),
                                        limit in 0usize..25) {
        let mut x = [0.5];
        let mut resamples = 0;
        let mut evaluated = 0;
        let (cv, made) = recreate_while_infeasible(
            &mut x, first, limit,
            |_| resamples += 1,
            |_| { let v = pattern.get(evaluated).copied().unwrap_or(1.0); evaluated += 1; Ok::<f64, ()>(v) },
        ).unwrap();
        prop_assert!(made <= limit);
        prop_assert_eq!(made, resamples);
        prop_assert_eq!(made, evaluated);
        if first == 0.0 {
            prop_assert_eq!(made, 0);
            prop_assert_eq!(cv, 0.0);
        }
        // Every sample but the last was infeasible, and so was the start.
        let seen: Vec<f64> = std::iter::once(first).chain((0..made).map(|k| pattern.get(k).copied().unwrap_or(1.0))).collect();
        prop_assert!(seen[..seen.len() - 1].iter().all(|&v| v > 0.0));
        prop_assert_eq!(cv, *seen.last().unwrap());
        prop_assert!(cv == 0.0 || made == limit);
    }
}

/// Whole runs on constrained problems: the evaluation log parses as "one
/// base evaluation, then re-creations while infeasible, at most K" and its
/// counts are the outcome's; retention holds under constrained dominance.
#[test]
fn recreation_and_retention_in_whole_runs() {
    for limit in [0usize, 1, 3, 20] {
        for seed in 0..4u64 {
            let params = MpioParams {
                population: 16,
                max_iterations: 6,
                reduction: 2,
                recreation_limit: limit,
                ..MpioParams::paper()
            };
            for (problem, m) in [
                (
                    Box::new(Logged::new(half_feasible(0.8))) as Box<dyn LoggedProblem>,
                    2,
                ),
                (Box::new(Logged::new(bnh())), 2),
            ] {
                let mut views = RecordingObserver::default();
                let out = BasicMpio::new(params.clone())
                    .unwrap()
                    .run(problem.as_problem(), Budget::unlimited(), seed, &mut views)
                    .unwrap();
                let log = problem.log();
                assert_eq!(log.len() as u64, out.evaluations.total());
                let (base, recreations) = parse_evaluation_log(&log, 16, limit);
                assert_eq!(base, out.evaluations.base);
                assert_eq!(recreations, out.evaluations.recreations);
                if limit == 0 {
                    assert_eq!(out.evaluations.recreations, 0);
                }
                for pair in views.records.windows(2) {
                    let (old, new) = (&pair[0].population, &pair[1].population);
                    assert_eq!(old.objective_count(), m);
                    for (k, &i) in survivors(old, 2, true).iter().enumerate() {
                        assert!(!constrained_dominates(
                            old.objectives(i),
                            old.violation(i),
                            new.objectives(k),
                            new.violation(k),
                        ));
                        // The constraint values kept are those of the point kept.
                        assert_eq!(
                            loft_core::total_violation(new.constraints(k)),
                            new.violation(k)
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn an_infeasible_problem_recreates_exactly_k_times_per_update() {
    let never =
        FnProblemWithConstraints::new("never", Bounds::unit(2).unwrap(), 2, 1, |x, f, g| {
            f[0] = x[0];
            f[1] = x[1];
            g[0] = 1.0 + x[0];
        })
        .unwrap();
    for limit in [0usize, 2, 20] {
        let params = MpioParams {
            recreation_limit: limit,
            ..MpioParams::paper()
        };
        let out = BasicMpio::new(params)
            .unwrap()
            .run(&never, Budget::unlimited(), 3, &mut NoopObserver)
            .unwrap();
        assert_eq!(out.evaluations.base, 780);
        // The initial 58 are not re-created; each of the 722 updates is, K times.
        assert_eq!(out.evaluations.recreations, limit as u64 * (780 - 58));
        // No feasible member: the first front is the least-violating pigeons.
        let least = out
            .population
            .violations()
            .iter()
            .cloned()
            .fold(f64::INFINITY, f64::min);
        for &i in &out.first_front {
            assert_eq!(out.population.violation(i), least);
        }
    }
    let always =
        FnProblemWithConstraints::new("always", Bounds::unit(2).unwrap(), 2, 1, |x, f, g| {
            f[0] = x[0];
            f[1] = 1.0 - x[0];
            g[0] = -1.0;
        })
        .unwrap();
    let out = BasicMpio::new(MpioParams::paper())
        .unwrap()
        .run(&always, Budget::unlimited(), 3, &mut NoopObserver)
        .unwrap();
    assert_eq!(out.evaluations.recreations, 0);
}

/// Object-safe access to a logged problem of any inner type.
trait LoggedProblem {
    fn as_problem(&self) -> &dyn Problem;
    fn log(&self) -> Vec<f64>;
}

impl<P: Problem> LoggedProblem for Logged<P> {
    fn as_problem(&self) -> &dyn Problem {
        self
    }
    fn log(&self) -> Vec<f64> {
        self.violations.lock().unwrap().clone()
    }
}

proptest! {
    /// The closed form of Eq. 27's first line is the sum over the rounds,
    /// also for schedules that exhaust the population (terms clamped at 0).
    #[test]
    fn base_evaluations_is_the_sum_over_the_rounds(
        population in 0usize..500,
        reduction in 0usize..40,
        max_iterations in 0usize..200,
    ) {
        let p = MpioParams { population, reduction, max_iterations, ..MpioParams::paper() };
        let summed: u64 = (0..max_iterations)
            .map(|k| population.saturating_sub(reduction * k) as u64)
            .sum();
        prop_assert_eq!(p.base_evaluations(), summed);
    }
}

/// A budget near `u64::MAX` is sized at once (the schedule of Eq. 27 in
/// closed form), never by a loop over its billions of rounds.
#[test]
fn the_largest_budget_is_sized_without_iterating_over_rounds() {
    let p = MpioParams::for_budget(u64::MAX, 100).unwrap();
    assert_eq!(p.final_population(), Some(100));
    // One more round would not fit in the budget (the sizing is tight):
    // (K + 2) F + N_d (K + 1)(K + 2) / 2 > E, in exact integers.
    let (f, d, k) = (100u128, p.reduction as u128, p.max_iterations as u128 - 1);
    assert!((k + 2) * f + d * (k + 1) * (k + 2) / 2 > u64::MAX as u128);
    assert!((k + 1) * f + d * k * (k + 1) / 2 <= u64::MAX as u128);
    assert_eq!(
        p.base_evaluations() as u128,
        (k + 1) * f + d * k * (k + 1) / 2
    );
}
