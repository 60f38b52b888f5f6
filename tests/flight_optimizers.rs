//! The paper scenario flown with each real optimizer (modified MPIO, basic MPIO,
//! NSGA-II) through loft-flock's `fly`. Closed-loop flights are chaotic, so only
//! robust properties are asserted: the flight completes, the per-decision budget is
//! respected, no UAV touches an obstacle or another UAV, the vertical channel settles
//! as in the paper's Fig. 4(d)/(g), and the flight is identical for 1 and 2 threads.

use loft_core::{Budget, Optimizer};
use loft_flock::{fly, ConstantWeights, Flight, Scenario};
use loft_hmpio::{ModifiedMpio, ModifiedMpioParams};
use loft_mpio::{BasicMpio, MpioParams};
use loft_nsga2::{Nsga2, Nsga2Params};

fn in_pool<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("thread pool")
        .install(f)
}

fn check_paper_flight(optimizer: &dyn Optimizer, budget: Budget, seed: u64) -> Flight {
    let scenario = Scenario::paper();
    let two = in_pool(2, || fly(&scenario, optimizer, budget, seed)).unwrap();
    let one = in_pool(1, || fly(&scenario, optimizer, budget, seed)).unwrap();
    assert!(
        one == two,
        "{}: flight differs between 1 and 2 threads",
        optimizer.name()
    );
    assert_eq!((two.steps, two.records.len()), (100, 500));
    assert_eq!(two.optimizer, optimizer.name());
    // Every decision spends exactly the paper's 780 base evaluations (Eq. 27).
    assert!(
        two.records
            .iter()
            .all(|r| r.evaluations == 780 && r.front_size >= 1),
        "{}: evaluations per decision {:?}",
        optimizer.name(),
        two.records
            .iter()
            .map(|r| r.evaluations)
            .collect::<std::collections::BTreeSet<_>>()
    );
    let m = two.metrics(&scenario);
    assert_eq!(m.evaluations_per_decision, 780.0);
    // No collision: no UAV inside an obstacle, no two UAVs closer than half of R1_lim.
    // (Grazing an obstacle's envelope or R1_lim does happen: the one-step decision
    // cannot plan round obstacle 1, and NSGA-II's slow flock crowds on some seeds.)
    assert!(
        m.min_obstacle_clearance.unwrap() > 0.0,
        "{}: {m:?}",
        optimizer.name()
    );
    assert!(
        m.min_inter_uav_distance.unwrap() > 1.0,
        "{}: {m:?}",
        optimizer.name()
    );
    // The vertical channel is the same for every optimizer and settles at ≈ 10 s.
    assert!(m.altitude_convergence_time.unwrap() <= 10.0);
    assert!(m.altitude_rate_convergence_time.unwrap() <= 10.0);
    let constant = fly(&scenario, &ConstantWeights::new(), Budget::unlimited(), 0).unwrap();
    for k in 0..=two.steps {
        for uav in 0..5 {
            let (a, b) = (two.state(k, uav).unwrap(), constant.state(k, uav).unwrap());
            assert_eq!((a.h, a.lambda), (b.h, b.lambda));
        }
    }
    // Early trajectory: everybody flies forward towards obstacle 1.
    for uav in 0..5 {
        let (a, b) = (two.state(0, uav).unwrap(), two.state(10, uav).unwrap());
        assert!(
            b.x - a.x > 25.0 && b.x - a.x <= 75.0,
            "{}: uav {uav}",
            optimizer.name()
        );
    }
    two
}

#[test]
fn modified_mpio_flies_the_paper_scenario() {
    let hmpio = ModifiedMpio::new(ModifiedMpioParams::paper()).unwrap();
    check_paper_flight(&hmpio, Budget::unlimited(), 1);
}

#[test]
fn basic_mpio_flies_the_paper_scenario() {
    let mpio = BasicMpio::new(MpioParams::paper()).unwrap();
    check_paper_flight(&mpio, Budget::unlimited(), 1);
}

#[test]
fn nsga2_flies_the_paper_scenario_with_the_equal_budget() {
    let nsga2 = Nsga2::new(Nsga2Params::paper_equal_budget()).unwrap();
    check_paper_flight(&nsga2, Budget::evaluations(780), 1);
}

/// The four controllers of the paper comparison with their per-decision budgets
/// (the equal budget of Eq. 27), for the report and measurement runs below.
fn paper_controllers() -> Vec<(Box<dyn Optimizer>, Budget)> {
    vec![
        (
            Box::new(ModifiedMpio::new(ModifiedMpioParams::paper()).unwrap()),
            Budget::unlimited(),
        ),
        (
            Box::new(BasicMpio::new(MpioParams::paper()).unwrap()),
            Budget::unlimited(),
        ),
        (
            Box::new(Nsga2::new(Nsga2Params::paper_equal_budget()).unwrap()),
            Budget::evaluations(780),
        ),
        (Box::new(ConstantWeights::new()), Budget::unlimited()),
    ]
}

/// The paper's published figures next to ours (not a check: prints a table).
/// `cargo test --release --test flight_optimizers -- --ignored --nocapture`
#[test]
#[ignore = "report for docs; run by hand"]
fn report_paper_flights() {
    let scenario = Scenario::paper();
    let optimizers = paper_controllers();
    let seeds: Vec<u64> = (1..=5).collect();
    let names = [
        "region_iv_entry_time",
        "all_passed_time",
        "speed_convergence_time",
        "yaw_convergence_time",
        "altitude_convergence_time",
        "altitude_rate_convergence_time",
        "mean_speed",
        "final_progress_min",
        "min_obstacle_clearance",
        "min_inter_uav_distance",
        "cost3_violations",
        "cost4_violations",
        "formation_error_mean",
        "cost1_integral",
        "cost2_integral",
        "recreations_per_decision",
        "infeasible_decisions",
    ];
    for (optimizer, budget) in &optimizers {
        let runs: Vec<_> = seeds
            .iter()
            .map(|&seed| {
                let start = std::time::Instant::now();
                let flight = fly(&scenario, optimizer.as_ref(), *budget, seed).unwrap();
                (flight.metrics(&scenario), start.elapsed().as_secs_f64())
            })
            .collect();
        println!(
            "== {} (seeds {seeds:?}; wall s per flight: {:?})",
            optimizer.name(),
            runs.iter()
                .map(|(_, t)| (t * 100.0).round() / 100.0)
                .collect::<Vec<_>>()
        );
        for name in names {
            let values: Vec<String> = runs
                .iter()
                .map(|(m, _)| {
                    let v = m.fields().into_iter().find(|(n, _)| *n == name).unwrap().1;
                    v.map_or("never".to_string(), |v| format!("{v:.2}"))
                })
                .collect();
            println!("  {name:32} {}", values.join("  "));
        }
    }
}

/// Process CPU time (user + system, all threads) in seconds, from `/proc/self/stat`.
fn process_cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // Fields after the parenthesised command name; utime and stime are fields 14 and 15.
    let rest = stat.rsplit_once(')')?.1;
    let fields: Vec<&str> = rest.split_whitespace().collect();
    let ticks: f64 = fields.get(11)?.parse::<f64>().ok()? + fields.get(12)?.parse::<f64>().ok()?;
    Some(ticks / 100.0) // USER_HZ = 100 on Linux
}

/// CPU and wall time of whole paper flights (the machine is shared, so criterion's wall
/// times include other processes' share of the cores; CPU time does not).
/// `cargo test --release --test flight_optimizers -- --ignored --nocapture cpu_time`
#[test]
#[ignore = "measurement for docs/performance.md; run by hand"]
fn cpu_time_of_paper_flights() {
    let scenario = Scenario::paper();
    let optimizers = paper_controllers();
    let flights = 4;
    for (optimizer, budget) in &optimizers {
        let (cpu0, wall0) = (process_cpu_seconds(), std::time::Instant::now());
        let mut evaluations = 0;
        for seed in 0..flights {
            let flight = fly(&scenario, optimizer.as_ref(), *budget, seed).unwrap();
            evaluations += flight.total_evaluations().total();
        }
        let wall = wall0.elapsed().as_secs_f64() / flights as f64;
        let cpu = process_cpu_seconds()
            .zip(cpu0)
            .map(|(b, a)| (b - a) / flights as f64);
        println!(
            "{:8} per flight: CPU {:?} s, wall {wall:.3} s, {} evaluations (base + re-creations)",
            optimizer.name(),
            cpu.map(|c| (c * 1000.0).round() / 1000.0),
            evaluations / flights
        );
    }
}
