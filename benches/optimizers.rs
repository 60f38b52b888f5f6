//! The three optimizers side by side: the paper-size call (Table 2 on a
//! 5-variable, 2-objective problem: what the UAV simulator runs 500 times per
//! flight) for the modified MPIO (`hmpio`), basic MPIO (`mpio`) and NSGA-II
//! (`paper_equal_budget`, stopped at the same 780 base evaluations), and a
//! whole 25,000-evaluation ZDT1 run (30 variables) with the schedules fitted
//! to that budget. Heap allocations per call are counted with a counting
//! global allocator and printed before the timings.
//!
//! `cargo bench --bench optimizers -- --warm-up-time 1 --measurement-time 3`
//! (a filter such as `optimizers/paper-size` restricts the run). Figures are
//! in `docs/performance.md`.

mod common;

use common::{allocations_per_call, bench_runs, zdt1, CountingAllocator};

use criterion::{criterion_group, criterion_main, Criterion};
use loft_core::{Budget, Optimizer, Problem};
use loft_hmpio::{ModifiedMpio, ModifiedMpioParams};
use loft_mpio::{BasicMpio, MpioParams};
use loft_nsga2::{Nsga2, Nsga2Params};

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

/// (name, optimizer, budget) at the paper's size.
fn paper_size() -> Vec<(&'static str, Box<dyn Optimizer>, Budget)> {
    vec![
        (
            "hmpio",
            Box::new(ModifiedMpio::new(ModifiedMpioParams::paper()).expect("Table 2")),
            Budget::unlimited(),
        ),
        (
            "mpio",
            Box::new(BasicMpio::new(MpioParams::paper()).expect("Table 2")),
            Budget::unlimited(),
        ),
        (
            "nsga2",
            Box::new(Nsga2::new(Nsga2Params::paper_equal_budget()).expect("preset")),
            Budget::evaluations(780),
        ),
    ]
}

/// (name, optimizer, budget) for 25,000 evaluations, final population 100.
fn generic_size() -> Vec<(&'static str, Box<dyn Optimizer>, Budget)> {
    let budget = Budget::evaluations(25_000);
    vec![
        (
            "hmpio",
            Box::new(
                ModifiedMpio::new(ModifiedMpioParams::for_budget(25_000, 100).expect("fits"))
                    .expect("valid"),
            ),
            budget,
        ),
        (
            "mpio",
            Box::new(
                BasicMpio::new(MpioParams::for_budget(25_000, 100).expect("fits")).expect("valid"),
            ),
            budget,
        ),
        (
            "nsga2",
            Box::new(Nsga2::new(Nsga2Params::new()).expect("defaults")),
            budget,
        ),
    ]
}

fn bench_group(
    c: &mut Criterion,
    group_name: &str,
    problem: &dyn Problem,
    variants: Vec<(&'static str, Box<dyn Optimizer>, Budget)>,
    sample_size: usize,
) {
    for (name, optimizer, budget) in &variants {
        let (allocations, evaluations) = allocations_per_call(optimizer.as_ref(), problem, *budget);
        println!(
            "{group_name}/{name}: {allocations} heap allocations per call ({evaluations} base evaluations)"
        );
    }
    let mut group = c.benchmark_group(group_name);
    group.sample_size(sample_size);
    for (name, optimizer, budget) in &variants {
        bench_runs(&mut group, name, optimizer.as_ref(), problem, *budget);
    }
    group.finish();
}

fn paper_size_calls(c: &mut Criterion) {
    let problem = zdt1(5);
    bench_group(
        c,
        "optimizers/paper-size-zdt1-5var",
        &problem,
        paper_size(),
        100,
    );
}

fn generic_runs(c: &mut Criterion) {
    let problem = zdt1(30);
    bench_group(
        c,
        "optimizers/zdt1-30var-25000evals",
        &problem,
        generic_size(),
        10,
    );
}

criterion_group!(benches, paper_size_calls, generic_runs);
criterion_main!(benches);
