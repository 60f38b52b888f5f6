//! Value stability of whole NSGA-II runs: FNV-1a checksums of the bit
//! patterns of their outcomes, pinned, with the checksum functions of the
//! workspace's `tests/value_stability.rs` (the run's `termination` is not
//! hashed). A change that claims "identical results" must leave these
//! values alone; one that moves results re-pins them once, saying why here.

use loft_core::{Bounds, Budget, FnProblem, NoopObserver, Optimizer, Outcome, Problem};
use loft_nsga2::{Nsga2, Nsga2Params};

const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;

fn mix(hash: &mut u64, word: u64) {
    *hash = (*hash ^ word).wrapping_mul(0x100_0000_01b3);
}

/// Decisions, objectives, violations, first-front indices, base and
/// re-creation evaluations, iterations, in that order.
fn outcome_checksum(hash: &mut u64, outcome: &Outcome) {
    let p = &outcome.population;
    let words = p
        .decision_matrix()
        .iter()
        .chain(p.objective_matrix())
        .chain(p.violations())
        .map(|v| v.to_bits())
        .chain(outcome.first_front.iter().map(|&i| i as u64))
        .chain([
            outcome.evaluations.base,
            outcome.evaluations.recreations,
            outcome.iterations,
        ]);
    for w in words {
        mix(hash, w);
    }
}

/// ZDT1 with `n` variables as a closure (as in the workspace's checksum tests).
fn zdt1(n: usize) -> impl Problem {
    FnProblem::new("zdt1", Bounds::unit(n).unwrap(), 2, move |x, f| {
        let g = 1.0 + 9.0 * x[1..].iter().sum::<f64>() / (n - 1) as f64;
        f[0] = x[0];
        f[1] = g * (1.0 - (x[0] / g).sqrt());
    })
    .unwrap()
}

fn runs_checksum(params: Nsga2Params, variables: usize, budget: Budget, seeds: u64) -> String {
    let nsga2 = Nsga2::new(params).unwrap();
    let problem = zdt1(variables);
    let mut hash = FNV_OFFSET;
    for seed in 0..seeds {
        let outcome = nsga2
            .run(&problem, budget, seed, &mut NoopObserver)
            .unwrap();
        outcome_checksum(&mut hash, &outcome);
    }
    format!("{hash:016x}")
}

#[test]
fn equal_budget_preset_on_5_variable_zdt1_over_3000_seeds() {
    assert_eq!(
        runs_checksum(
            Nsga2Params::paper_equal_budget(),
            5,
            Budget::evaluations(780),
            3000
        ),
        PINNED_EQUAL_BUDGET
    );
}

#[test]
fn population_100_on_30_variable_zdt1_at_25000_evaluations() {
    assert_eq!(
        runs_checksum(
            Nsga2Params::new().population(100),
            30,
            Budget::evaluations(25_000),
            3
        ),
        PINNED_ZDT1_30
    );
}

const PINNED_EQUAL_BUDGET: &str = "2e0233da8bd4b14d";
const PINNED_ZDT1_30: &str = "92f494063b2908a6";
