//! loft-nsga2 benches: a whole ZDT1 run (30 variables, population 100,
//! 25,000 evaluations) and the paper-size call (population 20, 780
//! evaluations, 5 variables, 2 objectives: what the UAV simulator runs 500
//! times per flight), each against a baseline measured in the same run
//! (Deb's O(MN²) sort instead of loft-pareto's fast sort; the Seshadri
//! flavour; and, for the paper-size call, its floor: the same variation and
//! evaluations without selection and survival). Heap allocations per paper-size call are counted with a counting
//! global allocator and printed before the timings.
//!
//! `cargo bench --bench nsga2 -- --warm-up-time 1 --measurement-time 3`.
//! Figures are in `docs/performance.md`.

mod common;

use common::{allocations_per_call, bench_runs, zdt1, CountingAllocator};

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use loft_core::{rng_from_seed, Budget, Evaluator, Problem};
use loft_nsga2::{polynomial_mutation_bounded, sbx_bounded, Nsga2, Nsga2Flavor, Nsga2Params};
use loft_pareto::SortAlgorithm;
use rand::Rng;

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

fn nsga2(params: Nsga2Params) -> Nsga2 {
    Nsga2::new(params).expect("valid parameters")
}

fn paper_size_variants() -> Vec<(&'static str, Nsga2, Budget)> {
    let budget = Budget::evaluations(780);
    vec![
        ("deb", nsga2(Nsga2Params::paper_equal_budget()), budget),
        (
            "deb-debfast-sort",
            nsga2(Nsga2Params::paper_equal_budget()).with_sort_algorithm(SortAlgorithm::DebFast),
            budget,
        ),
        (
            "seshadri-780",
            nsga2(
                Nsga2Params::paper_table()
                    .max_generations(None)
                    .flavor(Nsga2Flavor::seshadri()),
            ),
            budget,
        ),
        (
            "paper-table",
            nsga2(Nsga2Params::paper_table()),
            Budget::unlimited(),
        ),
    ]
}

fn paper_size(c: &mut Criterion) {
    let problem = zdt1(5);
    let variants = paper_size_variants();
    for (name, optimizer, budget) in &variants {
        let (allocations, evaluations) = allocations_per_call(optimizer, &problem, *budget);
        println!(
            "nsga2/paper-size/{name}: {allocations} heap allocations per call ({evaluations} evaluations)"
        );
    }
    let mut group = c.benchmark_group("nsga2/paper-size");
    let mut seed = 0u64;
    group.bench_function("floor-variation-and-evaluation-only", |b| {
        b.iter(|| {
            seed += 1;
            variation_and_evaluation_only(&problem, seed)
        })
    });
    for (name, optimizer, budget) in &variants {
        bench_runs(&mut group, name, optimizer, &problem, *budget);
    }
    group.finish();
}

/// The part of a paper-size Deb call that no sorting can remove: the same
/// random draws, SBX pairs, mutations and 780 evaluations (initial 20, then
/// 38 generations of 20 children), with parents picked by the permutations
/// alone (no tournaments, no survival: the children replace the parents).
/// What a full call costs beyond this is selection and survival.
fn variation_and_evaluation_only(problem: &dyn Problem, seed: u64) -> f64 {
    let (n, d) = (20, problem.dimension());
    let bounds = problem.bounds();
    let mut rng = rng_from_seed(seed);
    let mut evaluator = Evaluator::new(problem).expect("valid problem");
    let mut parents = vec![0.0; n * d];
    let mut children = vec![0.0; n * d];
    let mut objectives = [0.0; 2];
    let mut checksum = 0.0;
    for x in parents.chunks_exact_mut(d) {
        bounds.sample_into(&mut rng, x);
        checksum += evaluator
            .evaluate(x, &mut objectives, &mut [])
            .expect("finite");
    }
    let mut permutation: Vec<usize> = (0..n).collect();
    for _ in 0..38 {
        for _ in 0..2 {
            for i in 0..n {
                let r = rng.random_range(i..n);
                permutation.swap(i, r);
            }
        }
        for (pair, c) in children.chunks_exact_mut(2 * d).enumerate() {
            let (c1, c2) = c.split_at_mut(d);
            let (p1, p2) = (permutation[2 * pair], permutation[2 * pair + 1]);
            sbx_bounded(
                &parents[p1 * d..(p1 + 1) * d],
                &parents[p2 * d..(p2 + 1) * d],
                bounds,
                20.0,
                0.9,
                c1,
                c2,
                &mut rng,
            );
        }
        for x in children.chunks_exact_mut(d) {
            polynomial_mutation_bounded(x, bounds, 20.0, 1.0 / d as f64, &mut rng);
            checksum += evaluator
                .evaluate(x, &mut objectives, &mut [])
                .expect("finite");
            checksum += objectives[1];
        }
        std::mem::swap(&mut parents, &mut children);
    }
    black_box(checksum)
}

fn zdt1_run(c: &mut Criterion) {
    let problem = zdt1(30);
    let budget = Budget::evaluations(25_000);
    let mut group = c.benchmark_group("nsga2/zdt1-30var-pop100-25000evals");
    group.sample_size(20);
    let variants = [
        ("deb", nsga2(Nsga2Params::new())),
        (
            "deb-debfast-sort",
            nsga2(Nsga2Params::new()).with_sort_algorithm(SortAlgorithm::DebFast),
        ),
    ];
    for (name, optimizer) in &variants {
        let (allocations, _) = allocations_per_call(optimizer, &problem, budget);
        println!("nsga2/zdt1/{name}: {allocations} heap allocations per run");
        bench_runs(&mut group, name, optimizer, &problem, budget);
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = common::short_measurement();
    targets = paper_size, zdt1_run
}
criterion_main!(benches);
