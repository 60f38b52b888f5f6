//! Value stability of whole NSGA-II runs: FNV-1a checksums of the bit
//! patterns of their outcomes, pinned, with the checksum functions of the
//! workspace's `tests/value_stability.rs` (the run's `termination` is not
//! hashed). A change that claims "identical results" must leave these
//! values alone; one that moves results re-pins them once, saying why here.

use loft_core::{
    Bounds, Budget, FnProblem, FnProblemWithConstraints, NoopObserver, Optimizer, Outcome, Problem,
};
use loft_nsga2::{Nsga2, Nsga2Flavor, Nsga2Params};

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

/// Two objectives, two constraints, a box that is not the unit box: the
/// constrained paths of selection and survival.
fn constrained() -> impl Problem {
    let bounds = Bounds::uniform(3, -1.0, 2.0).unwrap();
    FnProblemWithConstraints::new("constrained", bounds, 2, 2, |x, f, g| {
        f[0] = x[0] * x[0] + x[2];
        f[1] = (x[0] - 1.0).powi(2) + x[1] * x[1];
        g[0] = 0.5 - x[0] - x[1];
        g[1] = x[2] * x[2] - 0.25 + 0.1 * x[1];
    })
    .unwrap()
}

fn runs_checksum(params: Nsga2Params, variables: usize, budget: Budget, seeds: u64) -> String {
    checksum(params, &zdt1(variables), budget, seeds)
}

fn checksum(params: Nsga2Params, problem: &dyn Problem, budget: Budget, seeds: u64) -> String {
    let nsga2 = Nsga2::new(params).unwrap();
    let mut hash = FNV_OFFSET;
    for seed in 0..seeds {
        let outcome = nsga2.run(problem, budget, seed, &mut NoopObserver).unwrap();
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

/// Beyond the workspace's checksums: the Seshadri flavour (its own schedule,
/// and truncated by a budget), populations of the form 4q + 2, distribution
/// indices other than 20, constraints.
#[test]
fn other_flavours_parameters_and_constraints() {
    let seshadri = |pool, size| Nsga2Flavor::Seshadri {
        mating_pool: pool,
        tournament_size: size,
    };
    let etas = |p: Nsga2Params| p.crossover_eta(7.5).mutation_eta(3.0);
    let cases = [
        (
            checksum(
                Nsga2Params::paper_table(),
                &zdt1(5),
                Budget::unlimited(),
                1000,
            ),
            PINNED_OTHERS[0],
        ),
        (
            checksum(
                Nsga2Params::paper_table()
                    .max_generations(None)
                    .flavor(seshadri(Some(7), 3)),
                &zdt1(5),
                Budget::evaluations(777),
                500,
            ),
            PINNED_OTHERS[1],
        ),
        (
            checksum(
                Nsga2Params::new().population(22),
                &constrained(),
                Budget::evaluations(1001),
                300,
            ),
            PINNED_OTHERS[2],
        ),
        (
            checksum(
                etas(Nsga2Params::new().population(15).flavor(seshadri(None, 2))),
                &constrained(),
                Budget::evaluations(1234),
                300,
            ),
            PINNED_OTHERS[3],
        ),
        (
            checksum(
                etas(Nsga2Params::new().population(12)).mutation_probability(Some(0.5)),
                &zdt1(4),
                Budget::evaluations(601),
                300,
            ),
            PINNED_OTHERS[4],
        ),
    ];
    for (k, (got, pinned)) in cases.iter().enumerate() {
        assert_eq!(got, pinned, "case {k}");
    }
}

const PINNED_EQUAL_BUDGET: &str = "2e0233da8bd4b14d";
const PINNED_ZDT1_30: &str = "92f494063b2908a6";
const PINNED_OTHERS: [&str; 5] = [
    "1b0ae826f001d09d",
    "75605000e6bfd41f",
    "d056d9d9fc4c5b4c",
    "9259b095f88c0f6c",
    "1202018c0e58a909",
];
