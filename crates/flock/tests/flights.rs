//! Whole flights of the paper scenario (§4.6) with the optimizers of this crate.
//! Closed-loop flights are chaotic (a last-bit change can flip a gap choice), so these
//! tests assert robust properties: the early trajectory, convergence, safety counts,
//! determinism. Exact late values appear only in the pinned value-stability test.

use loft_core::{Budget, NoopObserver, Observer, OptimizeError, Optimizer, Outcome, Problem};
use loft_flock::*;

fn paper_flight(optimizer: &dyn Optimizer, budget: Budget, seed: u64) -> Flight {
    fly(&Scenario::paper(), optimizer, budget, seed).unwrap()
}

/// `scenario` flown by random search with `samples` evaluations per decision.
fn random_flight(scenario: &Scenario, samples: u64, seed: u64) -> Flight {
    fly(
        scenario,
        &RandomSearch::new(samples),
        Budget::evaluations(samples),
        seed,
    )
    .unwrap()
}

fn in_pool<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(f)
}

#[test]
fn constant_weights_fly_the_paper_scenario_and_settle_the_altitude() {
    let scenario = Scenario::paper();
    let flight = paper_flight(&ConstantWeights::new(), Budget::unlimited(), 0);
    assert_eq!((flight.steps, flight.uavs), (100, 5));
    assert_eq!(flight.records.len(), 500);
    assert_eq!(flight.record(99, 4).unwrap().t, 49.5);
    assert_eq!(flight.time(flight.steps), 50.0);
    assert!(flight
        .records
        .iter()
        .all(|r| r.evaluations == 1 && r.weights == vec![1.0; 5]));

    // Early trajectory (first 5 s): every UAV moves forward at a plausible speed,
    // within the band of the start and towards obstacle 1's lower marginal point.
    for k in 0..10 {
        for uav in 0..5 {
            let (a, b) = (
                flight.state(k, uav).unwrap(),
                flight.state(k + 1, uav).unwrap(),
            );
            let dx = b.x - a.x;
            assert!(dx > 3.0 && dx <= 7.5, "step {k}, uav {uav}: dx = {dx}");
            assert!(b.y > 95.0 && b.y < 125.0);
            assert!(b.v >= 5.0 && b.v <= 15.0);
        }
    }
    // Paper Fig. 4(d), 4(g): from about 10 s on every altitude is within 1 m of h_e
    // and every altitude rate within 0.25 m/s of 0.
    for k in 20..=flight.steps {
        for uav in 0..5 {
            let s = flight.state(k, uav).unwrap();
            assert!(
                (s.h - 50.0).abs() <= 1.0,
                "t = {}: h = {}",
                flight.time(k),
                s.h
            );
            assert!(
                s.lambda.abs() <= 0.25,
                "t = {}: λ = {}",
                flight.time(k),
                s.lambda
            );
        }
    }
    // The highest UAV (96 m) cannot be there much earlier: λ_max = 5 m/s.
    assert!((flight.state(16, 3).unwrap().h - 50.0).abs() > 1.0);

    let m = flight.metrics(&scenario);
    assert!(m.altitude_convergence_time.unwrap() <= 10.0);
    assert!(m.altitude_rate_convergence_time.unwrap() <= 10.0);
    assert_eq!(m.first_detection_time, Some(0.0));
    assert_eq!(m.cost4_violations, 0);
    assert!(m.min_inter_uav_distance.unwrap() > 2.0);
    // No UAV touches an obstacle (the envelope may be grazed: constant weights do
    // not optimize anything).
    assert!(m.min_obstacle_clearance.unwrap() > 0.0);
    // The swarm gets through: region IV is entered, every obstacle is passed.
    let entry = m.region_iv_entry_time.unwrap();
    assert!((10.0..=20.0).contains(&entry), "region IV at {entry}");
    assert!(m.all_passed_time.is_some());
    assert!(m.final_progress_min > 375.0);
    assert_eq!(m.decisions, 500);
    assert_eq!(m.evaluations_per_decision, 1.0);
    assert_eq!(
        m.infeasible_decisions as usize,
        flight.records.iter().filter(|r| r.fallback).count()
    );
}

#[test]
fn random_search_flight_is_identical_for_one_and_two_threads() {
    let search = RandomSearch::new(780);
    let budget = Budget::evaluations(780);
    let one = in_pool(1, || paper_flight(&search, budget, 11));
    let two = in_pool(2, || paper_flight(&search, budget, 11));
    assert_eq!(one, two);
    assert_eq!(one.steps, 100);
    assert!(one
        .records
        .iter()
        .all(|r| r.evaluations == 780 && r.recreations == 0));
    let m = one.metrics(&Scenario::paper());
    assert_eq!(m.evaluations_per_decision, 780.0);
    assert!(m.min_obstacle_clearance.unwrap() > 0.0);
    assert_eq!(m.cost4_violations, 0);

    // Another seed gives another flight (other weights).
    let other = paper_flight(&search, budget, 12);
    assert_ne!(other.records[0].weights, one.records[0].weights);

    // The vertical channel does not depend on the weights (the paper: "the curves of
    // altitudes and altitude rates for three optimization algorithms are identical").
    let constant = paper_flight(&ConstantWeights::new(), Budget::unlimited(), 0);
    for k in 0..=one.steps {
        for uav in 0..5 {
            let (a, b) = (one.state(k, uav).unwrap(), constant.state(k, uav).unwrap());
            assert_eq!(
                (a.h, a.lambda),
                (b.h, b.lambda),
                "t = {}, uav {uav}",
                one.time(k)
            );
        }
    }
}

#[test]
fn sequential_order_flies_and_differs_from_synchronous() {
    let mut scenario = Scenario::paper();
    scenario.simulation.t_max = 9.5;
    let sync = fly(&scenario, &ConstantWeights::new(), Budget::unlimited(), 0).unwrap();
    scenario.simulation.update_order = UpdateOrder::Sequential;
    let seq = fly(&scenario, &ConstantWeights::new(), Budget::unlimited(), 0).unwrap();
    assert_eq!(seq.steps, 20);
    // UAV 0 decides first from the same states in both orders; UAV 4 sees moved
    // neighbours in sequential order.
    assert_eq!(seq.state(1, 0), sync.state(1, 0));
    assert_ne!(seq.state(1, 4), sync.state(1, 4));
    let m = seq.metrics(&scenario);
    assert_eq!(m.cost4_violations, 0);
}

#[test]
fn holding_the_commands_makes_the_altitude_loop_limit_cycle() {
    // [A38]: with the commands held over 0.5 s the vertical loop (K_a_he = 30,
    // K_ve = 10) cannot settle; the re-evaluated law settles at about 10 s.
    let mut scenario = Scenario::paper();
    scenario.simulation.control_hold = ControlHold::Commands;
    let flight = fly(&scenario, &ConstantWeights::new(), Budget::unlimited(), 0).unwrap();
    let m = flight.metrics(&scenario);
    assert!(
        m.altitude_rate_convergence_time.is_none_or(|t| t > 40.0),
        "{m:?}"
    );
    let late_max_rate = (60..=flight.steps)
        .flat_map(|k| (0..5).map(move |i| (k, i)))
        .map(|(k, i)| flight.state(k, i).unwrap().lambda.abs())
        .fold(0.0, f64::max);
    assert!(late_max_rate > 1.0, "largest late |λ| = {late_max_rate}");
}

#[test]
fn euler_and_other_options_fly() {
    let mut scenario = Scenario::paper();
    scenario.simulation.t_max = 14.5;
    scenario.simulation.integrator = Integrator::Euler;
    scenario.simulation.sub_step = 0.5;
    let euler = fly(&scenario, &ConstantWeights::new(), Budget::unlimited(), 0).unwrap();
    assert_eq!(euler.steps, 30);
    assert!(euler
        .final_states
        .iter()
        .all(|s| s.is_finite() && s.x > 100.0));
    let mut scenario = Scenario::paper();
    scenario.simulation.t_max = 14.5;
    scenario.simulation.weight_layout = WeightLayout::Compact;
    scenario.simulation.neighbour_prediction = NeighbourPrediction::Frozen;
    scenario.avoidance.gap_metric = GapMetric::Euclidean;
    scenario.avoidance.sector_axis = SectorAxis::Yaw;
    let flight = random_flight(&scenario, 50, 3);
    assert!(flight.records.iter().all(|r| r.weights.len() == 5));
    assert!(flight.final_states.iter().all(|s| s.x > 100.0));
}

#[test]
fn a_snapshot_rebuilds_the_recorded_decision_exactly() {
    let mut scenario = Scenario::paper();
    scenario.simulation.t_max = 12.0;
    let flight = random_flight(&scenario, 60, 5);
    let snapshot = flight.snapshot(18).unwrap();
    assert_eq!(snapshot.t, 9.0);
    for (uav, problem) in snapshot
        .decision_problems(&scenario)
        .unwrap()
        .iter()
        .enumerate()
    {
        let record = flight.record(18, uav).unwrap();
        let p = problem.predict(&record.weights).unwrap();
        assert_eq!(Some(p.state), flight.state(19, uav));
        assert_eq!(
            (p.costs.cost1, p.costs.cost2, p.costs.cv),
            (record.cost1, record.cost2, record.cv)
        );
        assert_eq!(problem.perception().detected, record.detected_obstacles);
        assert_eq!(problem.neighbours().len(), record.neighbours);
    }
    let last = flight.snapshot(flight.steps).unwrap();
    assert_eq!(last.states, flight.final_states);
    assert!(matches!(
        flight.snapshot(flight.steps + 1),
        Err(FlockError::StepOutOfRange { .. })
    ));
    assert!(matches!(
        snapshot.decision_problem(&scenario, 9),
        Err(FlockError::UavOutOfRange { uav: 9, .. })
    ));
}

#[test]
fn csv_log_has_the_documented_layout() {
    let mut scenario = Scenario::paper();
    scenario.simulation.t_max = 2.0;
    let flight = fly(&scenario, &ConstantWeights::new(), Budget::unlimited(), 0).unwrap();
    let mut bytes = Vec::new();
    flight.write_csv(&mut bytes).unwrap();
    let text = String::from_utf8(bytes).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let header: Vec<&str> = lines[0].split(',').collect();
    assert_eq!(header.len(), 24 + 5);
    assert_eq!(
        &header[..9],
        &["step", "t", "uav", "x", "y", "h", "v", "psi", "lambda"]
    );
    assert_eq!(header[10], "detected");
    assert_eq!(header[28], "w4");
    assert_eq!(lines.len(), 1 + 5 * (flight.steps + 1));
    for line in &lines[1..] {
        assert_eq!(line.split(',').count(), header.len(), "{line}");
    }
    let first: Vec<&str> = lines[1].split(',').collect();
    assert_eq!(first[0], "0");
    assert_eq!(first[3].parse::<f64>().unwrap(), 14.6929);
    assert_eq!(first[10], "0"); // obstacle 1 (index 0) detected
    assert_eq!(first[13], "marginal-point");
    let last: Vec<&str> = lines.last().unwrap().split(',').collect();
    assert_eq!(last[0], flight.steps.to_string());
    assert_eq!(last[1].parse::<f64>().unwrap(), flight.time(flight.steps));
    assert_eq!(last[3].parse::<f64>().unwrap(), flight.final_states[4].x);
    assert!(last[9..].iter().all(|c| c.is_empty()));
}

#[test]
fn flight_and_metrics_round_trip_through_json() {
    let mut scenario = Scenario::paper();
    scenario.simulation.t_max = 3.0;
    let flight = random_flight(&scenario, 20, 1);
    // serde_json's default float parser may differ in the last bit: compare with a
    // relative tolerance (the integers and flags exactly).
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-14 * a.abs().max(1.0);
    let json = serde_json::to_string(&flight).unwrap();
    let back: Flight = serde_json::from_str(&json).unwrap();
    assert_eq!(
        (back.steps, back.uavs, back.seed, back.budget),
        (flight.steps, flight.uavs, flight.seed, flight.budget)
    );
    assert_eq!(back.records.len(), flight.records.len());
    for (a, b) in back.records.iter().zip(&flight.records) {
        assert_eq!(
            (a.step, a.uav, &a.detected_obstacles, a.aim, a.fallback),
            (b.step, b.uav, &b.detected_obstacles, b.aim, b.fallback)
        );
        assert!(
            close(a.state.x, b.state.x) && close(a.cost2, b.cost2) && close(a.theta_m, b.theta_m)
        );
        assert!(a.weights.iter().zip(&b.weights).all(|(x, y)| close(*x, *y)));
    }
    let m = flight.metrics(&scenario);
    let back: FlightMetrics = serde_json::from_str(&serde_json::to_string(&m).unwrap()).unwrap();
    for ((name, a), (_, b)) in back.fields().iter().zip(m.fields()) {
        assert_eq!(a.is_some(), b.is_some(), "{name}");
        if let (Some(a), Some(b)) = (a, b) {
            assert!(close(*a, b), "{name}: {a} vs {b}");
        }
    }
    let names: Vec<&str> = m.fields().iter().map(|(n, _)| *n).collect();
    assert!(names.contains(&"all_passed_time") && names.contains(&"infeasible_decisions"));
    let unique: std::collections::BTreeSet<&&str> = names.iter().collect();
    assert_eq!(unique.len(), names.len());
}

#[test]
fn progress_is_reported_after_every_step() {
    let mut scenario = Scenario::paper();
    scenario.simulation.t_max = 4.5;
    let mut seen = Vec::new();
    fly_with_progress(
        &scenario,
        &ConstantWeights::new(),
        Budget::unlimited(),
        0,
        &mut |p| seen.push((p.completed, p.steps, p.t)),
    )
    .unwrap();
    assert_eq!(seen.len(), 10);
    assert_eq!(seen[0], (1, 10, 0.5));
    assert_eq!(seen[9], (10, 10, 5.0));
}

/// Fails on UAV 2's decision (at step 0, whatever the order the UAVs are decided in).
struct Failing;
impl Optimizer for Failing {
    fn name(&self) -> &str {
        "failing"
    }
    fn run(
        &self,
        problem: &dyn Problem,
        _: Budget,
        _: u64,
        _: &mut dyn Observer,
    ) -> Result<Outcome, OptimizeError> {
        if problem.name() == "uav2-decision" {
            Err(OptimizeError::UnboundedBudget {
                optimizer: "failing".into(),
            })
        } else {
            ConstantWeights::new().run(problem, Budget::unlimited(), 0, &mut NoopObserver)
        }
    }
}

/// The messages of an error and of its sources, outermost first.
fn chain(e: &dyn std::error::Error) -> Vec<String> {
    let mut messages = vec![e.to_string()];
    let mut source = e.source();
    while let Some(inner) = source {
        messages.push(inner.to_string());
        source = inner.source();
    }
    messages
}

/// Returns an empty outcome.
struct Empty;
impl Optimizer for Empty {
    fn name(&self) -> &str {
        "empty"
    }
    fn run(
        &self,
        problem: &dyn Problem,
        _: Budget,
        _: u64,
        _: &mut dyn Observer,
    ) -> Result<Outcome, OptimizeError> {
        Ok(Outcome {
            population: loft_core::Population::new(problem.dimension(), 2, 1),
            ..Outcome::default()
        })
    }
}

#[test]
fn optimizer_failures_are_typed_errors_naming_step_and_uav() {
    let scenario = Scenario::paper();
    match fly(&scenario, &Failing, Budget::unlimited(), 0) {
        Err(
            e @ FlockError::Optimizer {
                step: 0, uav: 2, ..
            },
        ) => {
            // The cause is the error's source, printed once in the chain.
            assert_eq!(
                chain(&e),
                [
                    "optimizer `failing` failed at step 0 for UAV 2",
                    "optimizer `failing` needs a budget with an evaluation or iteration limit",
                ]
            );
            let FlockError::Optimizer {
                optimizer, source, ..
            } = e
            else {
                unreachable!()
            };
            assert_eq!(optimizer, "failing");
            assert!(matches!(*source, OptimizeError::UnboundedBudget { .. }));
        }
        other => panic!("unexpected {other:?}"),
    }
    assert!(matches!(
        fly(&scenario, &Empty, Budget::unlimited(), 0),
        Err(FlockError::UnusableOutcome {
            step: 0,
            uav: 0,
            ..
        })
    ));
    let mut bad = scenario.clone();
    bad.uavs.clear();
    assert!(matches!(
        fly(&bad, &Empty, Budget::unlimited(), 0),
        Err(FlockError::Scenario(ScenarioError::NoUavs))
    ));
}

/// Value stability (style.md §6): the constant-weights paper flight pinned at a few
/// exact values. A change here changes every recorded result of loft: update the
/// values deliberately, with a note in docs/paper-map.md saying why. (The values
/// depend on the platform's `sin`/`cos`/`atan2`; they are pinned for x86-64 Linux
/// glibc.)
#[test]
fn value_stability_of_the_constant_weights_paper_flight() {
    let flight = paper_flight(&ConstantWeights::new(), Budget::unlimited(), 0);
    let s = flight.state(20, 1).unwrap();
    let end = flight.final_states[0];
    let pinned = [s.x, s.y, end.x, end.y];
    let expected = PINNED;
    // Exact, bit for bit: a pinned test with a tolerance would hide the last-bit
    // changes that, in the closed loop, can flip a gap choice later in the flight.
    for (k, (a, b)) in pinned.iter().zip(expected).enumerate() {
        assert_eq!(a.to_bits(), b.to_bits(), "value {k}: {a:?} vs pinned {b:?}");
    }
}

const PINNED: [f64; 4] = [
    115.99494484167874,
    109.38372879348502,
    503.33864210133214,
    72.57126960785402,
];
