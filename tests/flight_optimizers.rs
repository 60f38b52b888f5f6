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
