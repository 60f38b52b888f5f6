//! Value stability: checksums of the bit patterns of whole optimizer runs and
//! whole flights, pinned. Every change that claims "identical results" is
//! checked here by CI; a change that moves results must re-pin these values
//! once, and say why in CHANGELOG.md (with the distributions before and after
//! in docs/results.md).
//!
//! The checksum is FNV-1a over the 64-bit patterns of every value. The flights
//! depend on the platform's `sin`/`cos`/`atan2`/`sqrt`: they are pinned for
//! x86-64 Linux with glibc, the platform of CI.

use loft::core::{Bounds, Budget, FnProblem, NoopObserver, Optimizer, Outcome, Problem};
use loft::flock::{fly, Flight, Scenario};
use loft::harness::flocking::flight_controller;
use loft::harness::{Algorithm, EqualBudget};
use loft::hmpio::{ModifiedMpio, ModifiedMpioParams};
use loft::mpio::{BasicMpio, MpioParams};
use loft::nsga2::{Nsga2, Nsga2Params};

const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;

fn mix(hash: &mut u64, word: u64) {
    *hash = (*hash ^ word).wrapping_mul(0x100_0000_01b3);
}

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

fn flight_checksum(flight: &Flight) -> u64 {
    let mut hash = FNV_OFFSET;
    for r in &flight.records {
        let s = &r.state;
        for v in [
            s.x, s.y, s.h, s.v, s.psi, s.lambda, r.theta_m, r.cost1, r.cost2, r.cost3, r.cost4,
            r.cv,
        ]
        .into_iter()
        .chain(r.weights.iter().copied())
        {
            mix(&mut hash, v.to_bits());
        }
        for w in [
            r.evaluations,
            r.recreations,
            r.front_size as u64,
            r.fallback as u64,
        ] {
            mix(&mut hash, w);
        }
        for &o in &r.detected_obstacles {
            mix(&mut hash, o as u64);
        }
    }
    for s in &flight.final_states {
        for v in [s.x, s.y, s.h, s.v, s.psi, s.lambda] {
            mix(&mut hash, v.to_bits());
        }
    }
    hash
}

/// ZDT1 with 5 variables as a closure: the paper-size decision problem's shape.
fn zdt1(n: usize) -> impl Problem {
    FnProblem::new("zdt1", Bounds::unit(n).unwrap(), 2, move |x, f| {
        let g = 1.0 + 9.0 * x[1..].iter().sum::<f64>() / (n - 1) as f64;
        f[0] = x[0];
        f[1] = g * (1.0 - (x[0] / g).sqrt());
    })
    .unwrap()
}

fn runs_checksum(optimizer: &dyn Optimizer, budget: Budget, seeds: u64) -> String {
    let problem = zdt1(5);
    let mut hash = FNV_OFFSET;
    for seed in 0..seeds {
        let outcome = optimizer
            .run(&problem, budget, seed, &mut NoopObserver)
            .unwrap();
        outcome_checksum(&mut hash, &outcome);
    }
    format!("{hash:016x}")
}

#[test]
fn modified_mpio_table_2_on_zdt1_over_3000_seeds() {
    let o = ModifiedMpio::new(ModifiedMpioParams::paper()).unwrap();
    // Re-pinned when iterations began counting from the initial population
    // (19 rounds after it, was Nc_max = 20); every population, front and
    // evaluation count is unchanged, bit for bit (74e35c644af94e79 before).
    assert_eq!(
        runs_checksum(&o, Budget::unlimited(), 3000),
        "1762e804c4e28a47"
    );
}

#[test]
fn basic_mpio_table_2_on_zdt1_over_3000_seeds() {
    let o = BasicMpio::new(MpioParams::paper()).unwrap();
    // Re-pinned for the iteration count as above (e2518078b01dd567 before).
    assert_eq!(
        runs_checksum(&o, Budget::unlimited(), 3000),
        "8dbcc438fbfb4ed3"
    );
}

#[test]
fn nsga2_equal_budget_on_zdt1_over_3000_seeds() {
    let o = Nsga2::new(Nsga2Params::paper_equal_budget()).unwrap();
    assert_eq!(
        runs_checksum(&o, Budget::evaluations(780), 3000),
        "2e0233da8bd4b14d"
    );
}

#[test]
fn nsga2_on_30_variable_zdt1_at_25000_evaluations() {
    let o = Nsga2::new(Nsga2Params::new().population(100)).unwrap();
    let problem = zdt1(30);
    let mut hash = FNV_OFFSET;
    for seed in 0..3 {
        let outcome = o
            .run(
                &problem,
                Budget::evaluations(25_000),
                seed,
                &mut NoopObserver,
            )
            .unwrap();
        outcome_checksum(&mut hash, &outcome);
    }
    assert_eq!(format!("{hash:016x}"), PINNED_NSGA2_ZDT1_30);
}

const PINNED_NSGA2_ZDT1_30: &str = "92f494063b2908a6";

/// The paper flight of every controller at seed 0, built as `loft paper`
/// builds them (the equal budget of Table 2).
#[test]
fn paper_flights_of_every_controller() {
    let scenario = Scenario::paper();
    let budget = EqualBudget::paper();
    let mut got = Vec::new();
    for algorithm in Algorithm::ALL {
        let (optimizer, decision_budget) = flight_controller(algorithm, &budget).unwrap();
        let flight = fly(&scenario, optimizer.as_ref(), decision_budget, 0).unwrap();
        got.push(format!("{algorithm}: {:016x}", flight_checksum(&flight)));
    }
    assert_eq!(got, PINNED_FLIGHTS);
}

const PINNED_FLIGHTS: [&str; 4] = [
    "hmpio: 97e161ba819534b4",
    "mpio: c8f6c7377faee666",
    "nsga2: fec0d6b951612902",
    "constant: 0f2c60eb91517941",
];
