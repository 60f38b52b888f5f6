//! The accumulated flight metrics against the whole-flight reference computation
//! (`common/reference_metrics.rs`, the implementation before streaming), bit for bit.

mod common {
    pub mod reference_metrics;
}

use common::reference_metrics;
use loft_core::Budget;
use loft_flock::*;

fn assert_same(flight: &Flight, scenario: &Scenario) {
    let got = flight.metrics(scenario);
    let expected = reference_metrics::metrics(flight, scenario);
    for ((name, a), (_, b)) in got.fields().iter().zip(expected.fields()) {
        assert_eq!(
            a.map(f64::to_bits),
            b.map(f64::to_bits),
            "{name}: {a:?} vs {b:?}"
        );
    }
    let (got, expected) = (
        flight.uav_metrics(scenario),
        reference_metrics::uav_metrics(flight, scenario),
    );
    assert_eq!(got.len(), expected.len());
    for (a, b) in got.iter().zip(&expected) {
        assert_eq!(format!("{a:?}"), format!("{b:?}"));
    }
}

#[test]
fn accumulated_metrics_equal_the_reference_on_varied_flights() {
    let paper = Scenario::paper();
    let constant = fly(&paper, &ConstantWeights::new(), Budget::unlimited(), 0).unwrap();
    assert_same(&constant, &paper);
    let random = fly(&paper, &RandomSearch::new(40), Budget::evaluations(40), 3).unwrap();
    assert_same(&random, &paper);
    // Metrics under another scenario than the one flown (other tolerances, region).
    let mut other = paper.clone();
    other.metrics.speed_tolerance = 0.01;
    other.metrics.region_iv = vec![1];
    other.avoidance.r2_lim = 0.0;
    assert_same(&random, &other);

    let mut short = paper.clone();
    short.simulation.t_max = 7.0;
    short.simulation.weight_layout = WeightLayout::Compact;
    short.simulation.update_order = UpdateOrder::Sequential;
    let flight = fly(&short, &RandomSearch::new(20), Budget::evaluations(20), 9).unwrap();
    assert_same(&flight, &short);

    let mut single = paper.clone();
    single.uavs.truncate(1);
    single.simulation.t_max = 3.0;
    let flight = fly(&single, &ConstantWeights::new(), Budget::unlimited(), 0).unwrap();
    assert_same(&flight, &single);
}

/// Hand-made malformed flights (public fields): the same values as the reference,
/// and no panic.
#[test]
fn truncated_flights_match_the_reference() {
    let mut scenario = Scenario::paper();
    scenario.simulation.t_max = 5.0;
    let flight = fly(
        &scenario,
        &RandomSearch::new(10),
        Budget::evaluations(10),
        1,
    )
    .unwrap();
    for keep in [0, 3, 17, 25, flight.records.len() - 1] {
        let mut cut = flight.clone();
        cut.records.truncate(keep);
        assert_same(&cut, &scenario);
    }
    let mut no_final = flight.clone();
    no_final.final_states.pop();
    assert_same(&no_final, &scenario);
    let mut empty = flight;
    empty.records.clear();
    empty.final_states.clear();
    assert_same(&empty, &scenario);
}
