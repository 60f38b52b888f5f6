//! Benchmarks of loft-flock: one evaluation of the per-UAV decision problem, one
//! decision with the modified MPIO paper preset (perception, problem set-up, 780
//! evaluations, Eq. 24, the real step), and whole paper flights (100 steps × 5 UAVs)
//! with each optimizer, UAVs decided in parallel on the machine's cores.
//!
//! `cargo bench --bench flock` (add `-- evaluation` etc. to filter).

mod common;

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use loft_core::{Budget, Evaluation, NoopObserver, Optimizer, Problem};
use loft_flock::{
    fly, select_decision, ConstantWeights, DecisionProblem, Integrator, RandomSearch, Scenario,
    UavState,
};
use loft_hmpio::{ModifiedMpio, ModifiedMpioParams};
use loft_mpio::{BasicMpio, MpioParams};
use loft_nsga2::{Nsga2, Nsga2Params};

/// The swarm at t = 12 s of the constant-weights paper flight: every UAV has
/// neighbours and detects two or three obstacles (a gap-aiming decision).
fn mid_flight(scenario: &Scenario) -> Vec<UavState> {
    let flight = fly(scenario, &ConstantWeights::new(), Budget::unlimited(), 0).expect("flight");
    flight.states_at(24).expect("step 24")
}

fn evaluation(c: &mut Criterion) {
    let paper = Scenario::paper();
    let states = mid_flight(&paper);
    let mut euler = paper.clone();
    euler.simulation.integrator = Integrator::Euler;
    let mut group = c.benchmark_group("flock/evaluation");
    for (name, scenario) in [("rk4-10-substeps", &paper), ("euler-10-substeps", &euler)] {
        let problem = DecisionProblem::new(scenario, &states, 0, 12.0).expect("problem");
        let mut out = Evaluation::for_problem(&problem);
        let w = [0.9, 0.3, 0.7, 0.5, 0.2];
        group.bench_function(name, |b| {
            b.iter(|| {
                problem.evaluate(black_box(&w), &mut out).expect("evaluate");
                black_box(out.objectives()[1])
            })
        });
    }
    group.bench_function("problem-setup", |b| {
        b.iter(|| DecisionProblem::new(&paper, black_box(&states), 0, 12.0).expect("problem"))
    });
    group.finish();
}

fn decision(c: &mut Criterion) {
    let scenario = Scenario::paper();
    let states = mid_flight(&scenario);
    let hmpio = ModifiedMpio::new(ModifiedMpioParams::paper()).expect("hmpio");
    let mut group = c.benchmark_group("flock/decision");
    group.bench_function("hmpio-paper", |b| {
        let mut seed = 0;
        b.iter(|| {
            seed += 1;
            let problem = DecisionProblem::new(&scenario, &states, 0, 12.0).expect("problem");
            let outcome = hmpio
                .run(&problem, Budget::unlimited(), seed, &mut NoopObserver)
                .expect("run");
            let s = select_decision(&outcome.population, &outcome.first_front).expect("eq. 24");
            black_box(
                problem
                    .predict(outcome.population.decision(s.index))
                    .expect("step"),
            )
        })
    });
    group.finish();
}

fn flights(c: &mut Criterion) {
    let scenario = Scenario::paper();
    let optimizers: Vec<(Box<dyn Optimizer>, Budget)> = vec![
        (Box::new(ConstantWeights::new()), Budget::unlimited()),
        (
            Box::new(ModifiedMpio::new(ModifiedMpioParams::paper()).expect("hmpio")),
            Budget::unlimited(),
        ),
        (
            Box::new(BasicMpio::new(MpioParams::paper()).expect("mpio")),
            Budget::unlimited(),
        ),
        (
            Box::new(Nsga2::new(Nsga2Params::paper_equal_budget()).expect("nsga2")),
            Budget::evaluations(780),
        ),
        (Box::new(RandomSearch::new(780)), Budget::evaluations(780)),
    ];
    let mut group = c.benchmark_group("flock/paper-flight");
    group.sample_size(10);
    for (optimizer, budget) in &optimizers {
        group.bench_with_input(
            BenchmarkId::from_parameter(optimizer.name()),
            budget,
            |b, budget| b.iter(|| fly(&scenario, optimizer.as_ref(), *budget, 1).expect("flight")),
        );
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = common::short_measurement();
    targets = evaluation, decision, flights
}
criterion_main!(benches);
