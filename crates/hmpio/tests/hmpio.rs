//! The modified MPIO seen from outside: the schedule, its relation to basic
//! MPIO, and the hierarchy (followers learn only from upper ranks).

#[path = "../../mpio/tests/common/mod.rs"]
mod common;

use common::{bnh, half_feasible, parse_evaluation_log, zdt1, Logged};
use loft_core::{
    Bounds, Budget, CountingProblem, FnProblem, NoopObserver, Optimizer, Population, Problem,
    RecordingObserver, Termination,
};
use loft_hmpio::{leader_count, LearningNoise, ModifiedMpio, ModifiedMpioParams};
use loft_mpio::{BasicMpio, MpioParams};
use loft_pareto::{constrained_dominates, pareto_order, ObjectiveMatrix, ParetoOrder};
use proptest::prelude::*;

fn order_of(view: &Population, constrained: bool) -> ParetoOrder {
    pareto_order(
        ObjectiveMatrix::new(view.objective_matrix(), view.objective_count()).unwrap(),
        constrained.then_some(view.violations()),
    )
    .unwrap()
}

#[test]
fn table_2_runs_780_base_evaluations_and_ends_with_20_pigeons() {
    let problem = CountingProblem::new(zdt1(5));
    let hmpio = ModifiedMpio::new(ModifiedMpioParams::paper()).unwrap();
    assert_eq!(hmpio.name(), "hmpio");
    let mut views = RecordingObserver::default();
    let out = hmpio
        .run(&problem, Budget::unlimited(), 4, &mut views)
        .unwrap();
    assert_eq!(out.evaluations.base, 780);
    assert_eq!(problem.count(), 780);
    assert_eq!(out.population.len(), 20);
    assert_eq!(out.iterations, 19);
    assert_eq!(out.termination, Termination::ScheduleComplete);
    assert_eq!(views.records.len(), 20);
    assert_eq!(
        views
            .records
            .iter()
            .map(|v| v.population.len())
            .collect::<Vec<_>>(),
        (0..20).map(|k| 58 - 2 * k).collect::<Vec<_>>()
    );
    let again = hmpio
        .run(&problem, Budget::unlimited(), 4, &mut NoopObserver)
        .unwrap();
    assert_eq!(out, again);
}

#[test]
fn basic_mpio_is_the_modified_mpio_with_p1_equal_to_one() {
    // [A30]: with p1 = 1 there are no followers, so the two optimizers make
    // the same draws and give the same outcome, bit for bit.
    let all_leaders = ModifiedMpioParams {
        leader_fraction: 1.0,
        learning_strength: 5,
        learning_noise: LearningNoise::Symmetric,
        ..ModifiedMpioParams::paper()
    };
    let problems: [Box<dyn Problem>; 2] = [Box::new(zdt1(5)), Box::new(bnh())];
    for problem in &problems {
        for seed in 0..3 {
            let run = |optimizer: &dyn Optimizer| {
                optimizer
                    .run(
                        problem.as_ref(),
                        Budget::unlimited(),
                        seed,
                        &mut NoopObserver,
                    )
                    .unwrap()
            };
            let h = run(&ModifiedMpio::new(all_leaders.clone()).unwrap());
            let b = run(&BasicMpio::new(MpioParams::paper()).unwrap());
            assert_eq!(h, b);
            let followers = run(&ModifiedMpio::new(ModifiedMpioParams::paper()).unwrap());
            assert_ne!(followers.population, b.population);
        }
    }
}

#[test]
fn recreations_are_counted_separately_and_only_after_infeasible_evaluations() {
    for limit in [0usize, 2, 20] {
        let mut params = ModifiedMpioParams::paper();
        params.shared.recreation_limit = limit;
        let logged = Logged::new(half_feasible(0.7));
        let out = ModifiedMpio::new(params)
            .unwrap()
            .run(&logged, Budget::unlimited(), 8, &mut NoopObserver)
            .unwrap();
        let log = logged.violations.lock().unwrap().clone();
        assert_eq!(log.len() as u64, out.evaluations.total());
        assert_eq!(
            parse_evaluation_log(&log, 58, limit),
            (out.evaluations.base, out.evaluations.recreations)
        );
        assert_eq!(out.evaluations.base, 780);
        if limit > 0 {
            assert!(out.evaluations.recreations > 0);
        }
    }
}

#[test]
fn value_stability_of_a_tiny_run() {
    // Pinned output (bit patterns): a change here means the algorithm or its
    // use of the random stream changed. Update deliberately, saying why.
    let mut params = ModifiedMpioParams::paper();
    params.shared.population = 8;
    params.shared.max_iterations = 4;
    params.shared.reduction = 1;
    params.leader_fraction = 0.5;
    let out = ModifiedMpio::new(params)
        .unwrap()
        .run(&bnh(), Budget::unlimited(), 2024, &mut NoopObserver)
        .unwrap();
    assert_eq!(out.evaluations.base, 8 + 7 + 6 + 5);
    let bits: Vec<u64> = out
        .population
        .decision_matrix()
        .iter()
        .chain(out.population.objective_matrix())
        .map(|v| v.to_bits())
        .collect();
    assert_eq!(bits, PINNED_TINY_RUN, "{bits:#x?}");
    assert_eq!(out.first_front, PINNED_FIRST_FRONT);
    assert_eq!(out.evaluations.recreations, PINNED_RECREATIONS);
}

const PINNED_TINY_RUN: &[u64] = &[
    0x3fe18199e8a4bed9,
    0x3fed119093186999,
    0x3fe9752db3207b42,
    0x3fed30f5ac22e66e,
    0x3fe94d83413d677e,
    0x3fecfe73f997fbb5,
    0x400b5a67f3bc39ea,
    0x4004824ddab51bc6,
    0x3ff0a161828c081c,
    0x3ff0e2bc9cd06400,
    0x4011fdd00cde5910,
    0x404248efdd116477,
    0x401770e65759d1d1,
    0x40413191abd8474b,
    0x401723858f9e6f56,
    0x40413d3d8b4b9bfa,
    0x40524341600590b2,
    0x4020debc3befcb2c,
    0x40218d928a35e3c8,
    0x403f3f1f7dacf8e8,
];
const PINNED_FIRST_FRONT: &[usize] = &[0, 1, 2, 3, 4];
const PINNED_RECREATIONS: u64 = 1;

fn hmpio_params() -> impl Strategy<Value = ModifiedMpioParams> {
    (
        3usize..16,
        2usize..6,
        0usize..3,
        0.05f64..1.0,
        0usize..4,
        any::<bool>(),
    )
        .prop_filter_map("schedule must keep a pigeon", |(n, it, nd, p1, sl, sym)| {
            let mut p = ModifiedMpioParams {
                leader_fraction: p1,
                learning_error: 0.0,
                learning_strength: sl,
                learning_noise: if sym {
                    LearningNoise::Symmetric
                } else {
                    LearningNoise::Positive
                },
                ..ModifiedMpioParams::paper()
            };
            p.shared.population = n;
            p.shared.max_iterations = it;
            p.shared.reduction = nd;
            p.check().is_ok().then_some(p)
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// With e = 0, every coordinate of a follower after a round is its own
    /// old value or the same coordinate of a pigeon of a better rank (on the
    /// ranks of X^{Nc-1}); positions stay in the bounds; greedy retention
    /// never replaces a pigeon by one its old self dominates.
    #[test]
    fn followers_learn_only_from_upper_ranks(params in hmpio_params(), seed in any::<u64>(), d in 1usize..5) {
        let bounds = Bounds::uniform(d, -1.0, 2.0).unwrap();
        let problem = FnProblem::new("pair", bounds.clone(), 2, |x, f| {
            f[0] = x.iter().map(|v| v * v).sum();
            f[1] = x.iter().map(|v| (v - 1.0) * (v - 1.0)).sum();
        }).unwrap();
        let mut views = RecordingObserver::default();
        let out = ModifiedMpio::new(params.clone()).unwrap()
            .run(&problem, Budget::unlimited(), seed, &mut views).unwrap();
        prop_assert_eq!(out.evaluations.base, params.base_evaluations());
        let nd = params.shared.reduction;
        for pair in views.records.windows(2) {
            let (old, new) = (&pair[0].population, &pair[1].population);
            let n = old.len();
            let order = order_of(old, false);
            let leaders = leader_count(params.leader_fraction, n);
            let survivors: Vec<usize> = (0..n).filter(|&i| order.rank[i] <= n - nd).collect();
            prop_assert_eq!(survivors.len(), new.len());
            for (k, &i) in survivors.iter().enumerate() {
                let x = new.decision(k);
                prop_assert!(bounds.contains(x));
                prop_assert!(!constrained_dominates(
                    old.objectives(i), old.violation(i),
                    new.objectives(k), new.violation(k)));
                let rank = order.rank[i];
                if rank <= leaders {
                    continue;
                }
                for (j, &value) in x.iter().enumerate() {
                    let own = old.decision(i)[j] == value;
                    let learned = (0..n).any(|t| order.rank[t] < rank && old.decision(t)[j] == value);
                    prop_assert!(own || learned, "follower of rank {} took {} in dimension {}", rank, value, j);
                }
            }
        }
    }

    /// The leader count is ceil(p1 N) within rounding, in 1..=N.
    #[test]
    fn leader_count_is_the_ceiling(p1 in 0.0001f64..=1.0, n in 1usize..500) {
        let l = leader_count(p1, n);
        prop_assert!((1..=n).contains(&l));
        let exact = p1 * n as f64;
        prop_assert!(l as f64 >= exact - 1e-6);
        prop_assert!((l as f64) < exact + 1.0 || l == 1);
    }
}

#[test]
fn the_fitted_schedule_serves_a_25000_evaluation_comparison() {
    let params = ModifiedMpioParams::for_budget(25_000, 100).unwrap();
    assert_eq!(params.final_population(), Some(100));
    assert_eq!(params.base_evaluations(), 24_940);
    let problem = CountingProblem::new(zdt1(30));
    // A 2,000-evaluation cap stops the long schedule early, exactly at the cap.
    let out = ModifiedMpio::new(params)
        .unwrap()
        .run(&problem, Budget::evaluations(2_000), 1, &mut NoopObserver)
        .unwrap();
    assert_eq!(out.evaluations.base, 2_000);
    assert_eq!(problem.count(), 2_000);
}
