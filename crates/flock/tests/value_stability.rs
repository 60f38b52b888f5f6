//! Value stability of whole flights: FNV-1a checksums of the bit patterns of
//! every record and of the final states (the checksum of the root
//! `tests/value_stability.rs`), pinned for the two optimizers of this crate on
//! the paper scenario. A change that claims "identical flights" is checked
//! here; a change that moves them must re-pin these values once and say why.
//!
//! The flights depend on the platform's `sin`/`cos`/`atan2`/`sqrt`: they are
//! pinned for x86-64 Linux with glibc, the platform of CI.

use loft_core::{Budget, Optimizer};
use loft_flock::{fly, ConstantWeights, Flight, RandomSearch, Scenario};

const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;

fn mix(hash: &mut u64, word: u64) {
    *hash = (*hash ^ word).wrapping_mul(0x100_0000_01b3);
}

/// The root crate's `flight_checksum`, unchanged: the records and the final
/// states, nothing of the flight's header.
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

fn checksums(
    optimizer: &dyn Optimizer,
    budget: Budget,
    seeds: std::ops::Range<u64>,
) -> Vec<String> {
    let scenario = Scenario::paper();
    seeds
        .map(|seed| {
            let flight = fly(&scenario, optimizer, budget, seed).unwrap();
            format!("seed {seed}: {:016x}", flight_checksum(&flight))
        })
        .collect()
}

#[test]
fn constant_weights_paper_flights() {
    let got = checksums(&ConstantWeights::new(), Budget::unlimited(), 0..2);
    assert_eq!(got, PINNED_CONSTANT);
}

#[test]
fn random_search_paper_flights() {
    let got = checksums(&RandomSearch::new(50), Budget::evaluations(50), 0..3);
    assert_eq!(got, PINNED_RANDOM);
}

/// Pinned on the code before the driver port (commit 5fdca59); seed 0 is also
/// the root's `constant` flight. The baseline draws nothing, so the seed does
/// not matter.
const PINNED_CONSTANT: [&str; 2] = ["seed 0: 0f2c60eb91517941", "seed 1: 0f2c60eb91517941"];

/// Pinned on the code before the driver port (commit 5fdca59).
const PINNED_RANDOM: [&str; 3] = [
    "seed 0: 7e9efe4735476e20",
    "seed 1: ebe116dd7613afaf",
    "seed 2: cb21e60e78ece5b3",
];
