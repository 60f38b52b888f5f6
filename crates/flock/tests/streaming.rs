//! Streamed flights and the compact step log (issue 18, item 10): `fly_with_sink`
//! hands each step to a sink instead of keeping it, the metrics accumulated on the
//! way equal the stored flight's bit for bit, and in the compact layout neither a
//! record nor a CSV row grows with the swarm.

use std::io;

use loft_core::{Budget, Optimizer};
use loft_flock::*;

/// Flies `scenario` both ways; checks the streamed flight is the stored one: records
/// handed over, CSV bytes, final states, evaluations, metrics (bit for bit).
fn check_streamed_equals_stored(scenario: &Scenario, optimizer: &dyn Optimizer, budget: Budget) {
    let stored = fly(scenario, optimizer, budget, 11).unwrap();
    let mut handed = Vec::new();
    let mut sink = |records: &[StepRecord]| {
        handed.extend_from_slice(records);
        Ok(())
    };
    let summary = fly_with_sink(scenario, optimizer, budget, 11, &mut sink, &mut |_| {}).unwrap();
    assert_eq!(handed, stored.records);
    assert_eq!(summary.final_states, stored.final_states);
    assert_eq!(summary.evaluations, stored.total_evaluations());
    assert_eq!(
        (
            summary.steps,
            summary.uavs,
            summary.ts,
            summary.weight_layout
        ),
        (stored.steps, stored.uavs, stored.ts, stored.weight_layout)
    );
    let expected = stored.metrics(scenario);
    for ((name, a), (_, b)) in summary.metrics.fields().iter().zip(expected.fields()) {
        assert_eq!(
            a.map(f64::to_bits),
            b.map(f64::to_bits),
            "{name}: {a:?} vs {b:?}"
        );
    }
    assert_eq!(summary.metrics, expected);
    assert_eq!(summary.uav_metrics, stored.uav_metrics(scenario));
    // The CSV written while flying is the stored flight's CSV, byte for byte.
    let mut log = CsvStepLog::for_scenario(Vec::new(), scenario).unwrap();
    fly_with_sink(scenario, optimizer, budget, 11, &mut log, &mut |_| {}).unwrap();
    let mut csv = Vec::new();
    stored.write_csv(&mut csv).unwrap();
    assert_eq!(log.into_inner(), csv);
    // And the summary with the records is the stored flight.
    assert_eq!(summary.into_flight(handed), stored);
}

#[test]
fn streamed_paper_flights_equal_stored_ones_exactly() {
    let scenario = Scenario::paper();
    check_streamed_equals_stored(&scenario, &ConstantWeights::new(), Budget::unlimited());
    check_streamed_equals_stored(&scenario, &RandomSearch::new(60), Budget::evaluations(60));
}

#[test]
fn streamed_flights_equal_stored_ones_in_every_layout_and_order() {
    let mut scenario = Scenario::paper();
    scenario.simulation.t_max = 20.0;
    scenario.simulation.weight_layout = WeightLayout::Compact;
    check_streamed_equals_stored(&scenario, &RandomSearch::new(30), Budget::evaluations(30));
    scenario.simulation.update_order = UpdateOrder::Sequential;
    check_streamed_equals_stored(&scenario, &RandomSearch::new(30), Budget::evaluations(30));
}

/// `n × n` UAVs on a square grid `spacing` m apart, far from any obstacle.
fn grid(n: usize, spacing: f64) -> Scenario {
    let mut s = Scenario::paper();
    s.name = format!("grid{}", n * n);
    s.obstacles.clear();
    s.simulation.t_max = 1.0;
    s.simulation.weight_layout = WeightLayout::Compact;
    s.uavs = (0..n * n)
        .map(|k| {
            let (i, j) = ((k / n) as f64, (k % n) as f64);
            UavState::new(i * spacing, j * spacing, 50.0, 10.0, 0.0, 0.0)
        })
        .collect();
    s
}

/// The compact log: `w_self` and `weights` = `j:w` pairs of the neighbours; the row
/// length does not depend on the swarm's size, the paper layout keeps `w0..`.
#[test]
fn compact_rows_do_not_grow_with_the_swarm() {
    for n in [3, 9] {
        let scenario = grid(n, 12.0);
        let flight = fly(&scenario, &RandomSearch::new(8), Budget::evaluations(8), 1).unwrap();
        // 12 m grid, R1_comm = 20 m: the 4 edge neighbours and the 4 diagonal ones.
        assert!(flight
            .records
            .iter()
            .all(|r| r.weights.len() == 1 + r.neighbours
                && r.neighbour_ids.len() == r.neighbours
                && r.neighbours <= 8));
        let mut bytes = Vec::new();
        flight.write_csv(&mut bytes).unwrap();
        let text = String::from_utf8(bytes).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        let header: Vec<&str> = lines[0].split(',').collect();
        assert_eq!(header.len(), 26, "n = {n}");
        assert_eq!(&header[23..], &["fallback", "w_self", "weights"]);
        assert_eq!(lines.len(), 1 + n * n * (flight.steps + 1));
        for (line, record) in lines[1..].iter().zip(&flight.records) {
            let cells: Vec<&str> = line.split(',').collect();
            assert_eq!(cells.len(), 26, "{line}");
            assert_eq!(cells[24].parse::<f64>().unwrap(), record.weights[0]);
            let pairs: Vec<(usize, f64)> = if cells[25].is_empty() {
                Vec::new()
            } else {
                cells[25]
                    .split(';')
                    .map(|pair| {
                        let (j, w) = pair.split_once(':').unwrap();
                        (j.parse().unwrap(), w.parse().unwrap())
                    })
                    .collect()
            };
            let expected: Vec<(usize, f64)> = record
                .neighbour_ids
                .iter()
                .copied()
                .zip(record.weights[1..].iter().copied())
                .collect();
            assert_eq!(pairs, expected);
            assert_eq!(cells[14].parse::<usize>().unwrap(), pairs.len());
        }
        let last: Vec<&str> = lines.last().unwrap().split(',').collect();
        assert_eq!(last.len(), 26);
        assert!(last[9..].iter().all(|c| c.is_empty()));
    }
    // Corner UAV 0 of the 3 × 3 grid: neighbours 1 (north), 3 (east) and 4 (diagonal).
    let flight = fly(
        &grid(3, 12.0),
        &ConstantWeights::with_value(0.25),
        Budget::unlimited(),
        0,
    )
    .unwrap();
    let mut bytes = Vec::new();
    flight.write_csv(&mut bytes).unwrap();
    let text = String::from_utf8(bytes).unwrap();
    let first = text.lines().nth(1).unwrap();
    assert!(first.ends_with(",0.25,1:0.25;3:0.25;4:0.25"), "{first}");
}

/// In the compact layout a record holds the decision vector flown: the snapshot's
/// decision problem reproduces the next state from it.
#[test]
fn compact_records_replay_their_decision() {
    let mut scenario = Scenario::paper();
    scenario.simulation.t_max = 6.0;
    scenario.simulation.weight_layout = WeightLayout::Compact;
    let flight = fly(
        &scenario,
        &RandomSearch::new(20),
        Budget::evaluations(20),
        4,
    )
    .unwrap();
    let snapshot = flight.snapshot(7).unwrap();
    for (uav, problem) in snapshot
        .decision_problems(&scenario)
        .unwrap()
        .iter()
        .enumerate()
    {
        let record = flight.record(7, uav).unwrap();
        assert_eq!(record.neighbour_ids, problem.neighbours());
        let p = problem.predict(&record.weights).unwrap();
        assert_eq!(Some(p.state), flight.state(8, uav));
        assert_eq!(
            record.paper_weights(5),
            problem.paper_weights(&record.weights).unwrap()
        );
        assert_eq!(record.self_weight(), Some(record.weights[0]));
    }
}

#[test]
fn a_failing_sink_stops_the_flight_with_its_error() {
    let mut scenario = Scenario::paper();
    scenario.simulation.t_max = 4.5;
    let mut calls = 0;
    let mut sink = |_: &[StepRecord]| {
        calls += 1;
        if calls == 3 {
            Err(io::Error::new(io::ErrorKind::StorageFull, "disk full"))
        } else {
            Ok(())
        }
    };
    let e = fly_with_sink(
        &scenario,
        &ConstantWeights::new(),
        Budget::unlimited(),
        0,
        &mut sink,
        &mut |_| {},
    )
    .unwrap_err();
    assert!(
        matches!(e, StreamError::Sink { step: 2, steps: 10, ref source } if source.kind() == io::ErrorKind::StorageFull),
        "{e:?}"
    );
    // The sink's error is the source, not repeated in the message.
    assert_eq!(e.to_string(), "the step sink failed at step 2 of 10");
    let source = std::error::Error::source(&e).map(ToString::to_string);
    assert_eq!(source.as_deref(), Some("disk full"));
    assert_eq!(calls, 3, "nothing is flown after the failure");

    /// Accepts the steps, refuses the final states.
    struct NoFinal;
    impl StepSink for NoFinal {
        fn step(&mut self, _: &[StepRecord]) -> io::Result<()> {
            Ok(())
        }
        fn finish(&mut self, _: usize, _: f64, _: &[UavState]) -> io::Result<()> {
            Err(io::Error::other("closed"))
        }
    }
    let e = fly_with_sink(
        &scenario,
        &ConstantWeights::new(),
        Budget::unlimited(),
        0,
        &mut NoFinal,
        &mut |_| {},
    )
    .unwrap_err();
    assert!(matches!(
        e,
        StreamError::Sink {
            step: 10,
            steps: 10,
            ..
        }
    ));
    // The flight's own errors come through unchanged.
    let mut bad = scenario.clone();
    bad.uavs.clear();
    assert!(matches!(
        fly_with_sink(
            &bad,
            &ConstantWeights::new(),
            Budget::unlimited(),
            0,
            &mut NoFinal,
            &mut |_| {}
        ),
        Err(StreamError::Flight(FlockError::Scenario(
            ScenarioError::NoUavs
        )))
    ));
}

/// A log too large to keep is refused up front by `fly` (no allocation, no hour of
/// flying before running out of memory); `fly_with_sink` flies it.
#[test]
fn fly_refuses_a_log_too_large_to_keep() {
    let mut scenario = Scenario::paper();
    scenario.simulation.t_max = 4.0e6; // 8 million steps x 5 UAVs
    match fly(&scenario, &ConstantWeights::new(), Budget::unlimited(), 0) {
        Err(FlockError::LogTooLarge {
            steps,
            uavs,
            estimated_bytes,
            max_bytes,
        }) => {
            assert_eq!((steps, uavs), (8_000_001, 5));
            assert!(estimated_bytes > max_bytes && max_bytes == limits::MAX_STORED_LOG_BYTES);
        }
        other => panic!("unexpected {other:?}"),
    }
    // The streamed flight starts (the sink stops it at once).
    let mut stop = |_: &[StepRecord]| Err(io::Error::other("enough"));
    assert!(matches!(
        fly_with_sink(
            &scenario,
            &ConstantWeights::new(),
            Budget::unlimited(),
            0,
            &mut stop,
            &mut |_| {}
        ),
        Err(StreamError::Sink { step: 0, .. })
    ));
    // The paper layout's records hold n weights: a large swarm reaches the limit in
    // fewer steps than a compact one.
    let mut wide = grid(60, 12.0);
    wide.simulation.t_max = 2000.0;
    wide.simulation.weight_layout = WeightLayout::Paper;
    assert!(matches!(
        fly(&wide, &ConstantWeights::new(), Budget::unlimited(), 0),
        Err(FlockError::LogTooLarge { uavs: 3600, .. })
    ));
}

/// Records serialised before `neighbour_ids` and `weight_layout` existed still read
/// (as the paper layout).
#[test]
fn old_records_deserialise_with_the_paper_layout() {
    let mut scenario = Scenario::paper();
    scenario.simulation.t_max = 0.0;
    let flight = fly(&scenario, &ConstantWeights::new(), Budget::unlimited(), 0).unwrap();
    let mut json: serde_json::Value = serde_json::to_value(&flight).unwrap();
    json.as_object_mut().unwrap().remove("weight_layout");
    for r in json["records"].as_array_mut().unwrap() {
        let r = r.as_object_mut().unwrap();
        r.remove("weight_layout");
        r.remove("neighbour_ids");
    }
    let old: Flight = serde_json::from_value(json).unwrap();
    assert_eq!(old.weight_layout, WeightLayout::Paper);
    assert!(old
        .records
        .iter()
        .all(|r| r.weight_layout == WeightLayout::Paper && r.neighbour_ids.is_empty()));
    let mut a = Vec::new();
    let mut b = Vec::new();
    old.write_csv(&mut a).unwrap();
    flight.write_csv(&mut b).unwrap();
    assert_eq!(a, b);
}
