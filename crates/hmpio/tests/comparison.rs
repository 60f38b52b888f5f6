//! Both MPIO variants at the 25,000-evaluation generic budget on constrained
//! benchmarks: the schedule fitted to it (24,940 base evaluations) runs whole, the returned front is
//! feasible and covers a real share of the true front's hypervolume. (The
//! side-by-side table with NSGA-II is the `compare_25k` example; its numbers
//! are in docs/dev/performance-history.md. No threshold against NSGA-II here.)

use loft_core::{Budget, NoopObserver, Optimizer};
use loft_hmpio::{ModifiedMpio, ModifiedMpioParams};
use loft_indicators::hypervolume;
use loft_mpio::{BasicMpio, MpioParams};
use loft_problems::{BenchmarkProblem, Bnh, Tnk};

fn check(optimizer: &dyn Optimizer, problem: &dyn BenchmarkProblem, share: f64) {
    for seed in 0..2 {
        let out = optimizer
            .run(problem, Budget::unlimited(), seed, &mut NoopObserver)
            .unwrap();
        assert_eq!(out.evaluations.base, 24_940);
        assert_eq!(out.population.len(), 100);
        let front = out.front();
        assert!(
            (0..front.len()).all(|i| front.is_feasible(i)),
            "infeasible member in the front"
        );
        let hv = hypervolume(
            front.objective_matrix(),
            problem.objective_count(),
            &problem.reference_point(),
        )
        .unwrap();
        let true_hv = problem.true_hypervolume().unwrap();
        assert!(
            hv >= share * true_hv,
            "{} on {}: HV {hv} < {share} x {true_hv}",
            optimizer.name(),
            problem.name()
        );
    }
}

#[test]
fn both_variants_reach_feasible_fronts_on_constrained_problems() {
    let hmpio = ModifiedMpio::new(ModifiedMpioParams::for_budget(25_000, 100).unwrap()).unwrap();
    let mpio = BasicMpio::new(MpioParams::for_budget(25_000, 100).unwrap()).unwrap();
    // Observed medians over 11 seeds: BNH 0.67 (both), TNK 0.87 (both) of the true HV.
    for optimizer in [&hmpio as &dyn Optimizer, &mpio] {
        check(optimizer, &Bnh::new(), 0.55);
        check(optimizer, &Tnk::new(), 0.75);
    }
}
