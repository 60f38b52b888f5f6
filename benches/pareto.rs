//! loft-pareto benches: non-dominated sorting (every algorithm, uniform random
//! and all-non-dominated inputs), crowding distance of large fronts, the
//! reusable sorter at NSGA-II population sizes, the Pareto sorting order of
//! small two-objective populations, and archive insertion (including an
//! unbounded two-objective archive fed a stream converging to a front).
//!
//! `cargo bench --bench pareto -- --warm-up-time 1 --measurement-time 3`
//! (a filter such as `sort/uniform/m2` restricts the run). Figures are in
//! `docs/performance.md`.

mod common;

use std::time::Duration;

use criterion::measurement::WallTime;
use criterion::{
    black_box, criterion_group, criterion_main, BenchmarkGroup, BenchmarkId, Criterion,
};
use loft_core::rng_from_seed;
use loft_pareto::{
    crowding_distance, pareto_order, try_non_dominated_sort, Archive, CrowdingVariant, Fronts,
    ObjectiveMatrix, ParetoOrder, ParetoSorter, SortAlgorithm,
};
use rand::Rng;

/// `n` points uniform in `[0, 1]^m`, row-major.
fn uniform(n: usize, m: usize, seed: u64) -> Vec<f64> {
    let mut rng = rng_from_seed(seed);
    (0..n * m).map(|_| rng.random::<f64>()).collect()
}

/// `n` points uniform on the simplex `sum = 1` (normalised exponentials): all
/// mutually non-dominated up to rounding. For `m = 2`, exactly `(t, 1 - t)`.
fn simplex(n: usize, m: usize, seed: u64) -> Vec<f64> {
    let mut rng = rng_from_seed(seed);
    let mut data = Vec::with_capacity(n * m);
    for _ in 0..n {
        if m == 2 {
            let t: f64 = rng.random();
            data.extend([t, 1.0 - t]);
            continue;
        }
        let row: Vec<f64> = (0..m).map(|_| -(1.0 - rng.random::<f64>()).ln()).collect();
        let s: f64 = row.iter().sum();
        data.extend(row.iter().map(|v| v / s));
    }
    data
}

fn algorithm_name(algorithm: SortAlgorithm) -> &'static str {
    match algorithm {
        SortAlgorithm::Auto => "Auto",
        SortAlgorithm::DebFast => "DebFast",
        SortAlgorithm::Sweep2d => "Sweep2d",
        SortAlgorithm::Sweep3d => "Sweep3d",
        SortAlgorithm::EnsBs => "EnsBs",
        SortAlgorithm::EnsNdt => "EnsNdt",
        _ => "other",
    }
}

/// Whether `algorithm` runs on `n` points of `m` objectives in this bench
/// ("in reasonable time", well under a second per sort): DebFast up to
/// 10,000 points; ENS-BS is quadratic on all-non-dominated inputs and takes
/// seconds for 100,000 uniform points of 5 objectives, so only up to 10,000
/// there; ENS-NDT up to 10,000 on the 5-objective simplex.
fn runs(algorithm: SortAlgorithm, m: usize, n: usize, all_non_dominated: bool) -> bool {
    algorithm.supports(m)
        && match algorithm {
            SortAlgorithm::DebFast => n <= 10_000,
            SortAlgorithm::EnsBs => !(n > 10_000 && (all_non_dominated || m >= 5)),
            SortAlgorithm::EnsNdt => !(all_non_dominated && m >= 5 && n > 10_000),
            _ => true,
        }
}

/// The algorithms the sorting benches compare.
const ALGORITHMS: [SortAlgorithm; 6] = [
    SortAlgorithm::Auto,
    SortAlgorithm::Sweep2d,
    SortAlgorithm::Sweep3d,
    SortAlgorithm::EnsBs,
    SortAlgorithm::EnsNdt,
    SortAlgorithm::DebFast,
];

/// One benchmark: `algorithm` sorting `view` (`n` points) with a reused sorter.
fn bench_sort(
    group: &mut BenchmarkGroup<'_, WallTime>,
    algorithm: SortAlgorithm,
    view: ObjectiveMatrix<'_>,
    n: usize,
) {
    let mut sorter = ParetoSorter::with_algorithm(algorithm);
    let mut fronts = Fronts::default();
    group.bench_function(BenchmarkId::new(algorithm_name(algorithm), n), |b| {
        b.iter(|| {
            sorter
                .sort_into(black_box(view), None, &mut fronts)
                .expect("supported");
            black_box(fronts.len())
        })
    });
}

fn sorting(c: &mut Criterion) {
    for (case, all_non_dominated) in [("uniform", false), ("simplex", true)] {
        for m in [2usize, 3, 5] {
            let mut group = c.benchmark_group(format!("sort/{case}/m{m}"));
            for n in [1_000usize, 10_000, 100_000] {
                let data = if all_non_dominated {
                    simplex(n, m, 7 + m as u64)
                } else {
                    uniform(n, m, 1 + m as u64)
                };
                let view = ObjectiveMatrix::new(&data, m).expect("finite");
                // Large inputs: few samples, so the whole bench stays short.
                group.sample_size(if n >= 10_000 { 10 } else { 20 });
                for algorithm in ALGORITHMS {
                    if runs(algorithm, m, n, all_non_dominated) {
                        bench_sort(&mut group, algorithm, view, n);
                    }
                }
            }
            group.finish();
        }
    }
}

/// Optimizer population sizes: which algorithm is fastest for small N (the
/// `Auto` rule below 1,000 points).
fn small(c: &mut Criterion) {
    for m in [2usize, 3, 5] {
        let mut group = c.benchmark_group(format!("sort/small/m{m}"));
        group
            .warm_up_time(Duration::from_millis(500))
            .measurement_time(Duration::from_secs(1));
        for n in [40usize, 100, 500] {
            let data = uniform(n, m, 11 + m as u64);
            let view = ObjectiveMatrix::new(&data, m).expect("finite");
            for algorithm in ALGORITHMS {
                if algorithm.supports(m) {
                    bench_sort(&mut group, algorithm, view, n);
                }
            }
        }
        group.finish();
    }
}

fn crowding(c: &mut Criterion) {
    for m in [2usize, 3] {
        let mut group = c.benchmark_group(format!("crowding/m{m}"));
        group.sample_size(20);
        for n in [10_000usize, 100_000] {
            // One front of n points in random order (the simplex).
            let data = simplex(n, m, 99 + m as u64);
            let view = ObjectiveMatrix::new(&data, m).expect("finite");
            let front: Vec<usize> = (0..n).collect();
            let mut sorter = ParetoSorter::new();
            let mut out = Vec::new();
            group.bench_function(BenchmarkId::new("reused", n), |b| {
                b.iter(|| {
                    sorter
                        .front_crowding_into(view, &front, CrowdingVariant::Paper, &mut out)
                        .unwrap();
                    black_box(out[0])
                })
            });
            group.bench_function(BenchmarkId::new("crowding_distance", n), |b| {
                b.iter(|| {
                    black_box(crowding_distance(view, &front, CrowdingVariant::Paper).unwrap())
                })
            });
        }
        group.finish();
    }
}

/// Calls `call` with the view of each two-objective population in turn,
/// made in the loop (an optimizer makes its view, with its finiteness check,
/// every round).
fn each_view(populations: &[Vec<f64>], mut call: impl FnMut(ObjectiveMatrix<'_>)) {
    for data in populations {
        call(ObjectiveMatrix::new(data, 2).expect("finite"));
    }
}

/// An NSGA-II run at the paper's size: ~40 sorts (fronts + crowding + order)
/// of 40 points, two objectives.
fn inner_loop(c: &mut Criterion) {
    let populations: Vec<Vec<f64>> = (0..40).map(|g| uniform(40, 2, 1000 + g)).collect();
    let violations: Vec<f64> = (0..40)
        .map(|i| if i % 5 == 0 { 0.1 * i as f64 } else { 0.0 })
        .collect();
    let mut group = c.benchmark_group("inner_loop/40x40_m2");
    let mut sorter = ParetoSorter::new();
    let mut order = ParetoOrder::default();
    group.bench_function("sorter_order_into", |b| {
        b.iter(|| {
            each_view(&populations, |view| {
                sorter
                    .order_into(view, Some(&violations), &mut order)
                    .expect("valid");
                black_box(order.order[0]);
            })
        })
    });
    let mut fronts = Fronts::default();
    group.bench_function("sorter_sort_into", |b| {
        b.iter(|| {
            each_view(&populations, |view| {
                sorter.sort_into(view, None, &mut fronts).expect("valid");
                black_box(fronts.len());
            })
        })
    });
    group.bench_function("pareto_order_fresh", |b| {
        b.iter(|| {
            each_view(&populations, |view| {
                black_box(pareto_order(view, Some(&violations)).expect("valid").order[0]);
            })
        })
    });
    group.bench_function("deb_fast_sort", |b| {
        b.iter(|| {
            each_view(&populations, |view| {
                black_box(
                    try_non_dominated_sort(view, SortAlgorithm::DebFast)
                        .expect("valid")
                        .len(),
                );
            })
        })
    });
    group.finish();
}

/// `n` points near the convex front `f2 = 1 - sqrt(f1)` (a converging
/// population: most points in few fronts), each objective shifted by up to
/// 0.05, row-major.
fn near_convex_front(n: usize, seed: u64) -> Vec<f64> {
    let mut rng = rng_from_seed(seed);
    (0..n)
        .flat_map(|_| {
            let t: f64 = rng.random();
            let (e1, e2): (f64, f64) = (rng.random(), rng.random());
            [t + 0.05 * e1, 1.0 - t.sqrt() + 0.05 * e2]
        })
        .collect()
}

/// The optimizers' inner loop: `order_into` of small two-objective
/// populations (the modified MPIO orders 58 down to 20 points, NSGA-II the
/// 40 of parents and children), each case a batch of 16 populations sorted
/// one after the other. `small` is `Auto` (the small-population sweep on
/// the `f64` values), `general` the same call through `Sweep2d` (key
/// preparation and the general lexicographic sort): the baseline measured
/// in the same run. Sixteen populations repeated are few enough for the
/// branch predictor to learn their branches, unlike an optimizer's (see
/// `order_small_2d_varied`).
fn order_small_2d(c: &mut Criterion) {
    let mut group = c.benchmark_group("pareto/order-small-2d");
    let cases: [(&str, usize); 4] = [
        ("uniform", 20),
        ("uniform", 40),
        ("uniform", 58),
        ("convex", 40),
    ];
    for (case, n) in cases {
        let populations: Vec<Vec<f64>> = (0..16)
            .map(|s| match case {
                "uniform" => uniform(n, 2, 300 + s),
                _ => near_convex_front(n, 400 + s),
            })
            .collect();
        order_variants(&mut group, case, n, &populations);
    }
    group.finish();
}

/// [`order_small_2d`]'s uniform case of 40 points over 1,000 different
/// populations per iteration: too many for the branch predictor to learn,
/// as in an optimizer whose population changes every round (fewer samples,
/// each iteration takes about a millisecond).
fn order_small_2d_varied(c: &mut Criterion) {
    let mut group = c.benchmark_group("pareto/order-small-2d-varied");
    group.sample_size(20);
    let n = 40;
    let populations: Vec<Vec<f64>> = (0..1000).map(|s| uniform(n, 2, 10_000 + s)).collect();
    order_variants(&mut group, "uniform", n, &populations);
    group.finish();
}

/// The `small` and `general` benchmarks of [`order_small_2d`]
/// over `populations` (of `n` points each), named `{case}/{variant}/{n}`.
fn order_variants(
    group: &mut BenchmarkGroup<'_, WallTime>,
    case: &str,
    n: usize,
    populations: &[Vec<f64>],
) {
    for (name, algorithm) in [
        ("small", SortAlgorithm::Auto),
        ("general", SortAlgorithm::Sweep2d),
    ] {
        let mut sorter = ParetoSorter::with_algorithm(algorithm);
        let mut order = ParetoOrder::default();
        group.bench_function(BenchmarkId::new(format!("{case}/{name}"), n), |b| {
            b.iter(|| {
                each_view(populations, |view| {
                    sorter.order_into(view, None, &mut order).expect("valid");
                    black_box(order.order[0]);
                })
            })
        });
    }
}

/// Archive insertion: 780 candidates (the modified MPIO's budget) of two and
/// three objectives, unbounded and bounded to 100.
fn archive(c: &mut Criterion) {
    let mut group = c.benchmark_group("archive/780");
    for m in [2usize, 3] {
        // Candidates drifting towards the front, as an optimizer's would.
        let mut rng = rng_from_seed(5);
        let candidates: Vec<f64> = (0..780)
            .flat_map(|i| {
                let scale = 1.0 + 10.0 / (1.0 + i as f64 / 40.0);
                let row: Vec<f64> = (0..m).map(|_| rng.random::<f64>()).collect();
                let s: f64 = row.iter().sum::<f64>() / scale;
                row.into_iter().map(move |v| v / s)
            })
            .collect();
        for (name, capacity) in [("unbounded", None), ("bounded100", Some(100))] {
            group.bench_function(BenchmarkId::new(name, format!("m{m}")), |b| {
                b.iter(|| {
                    let archive = match capacity {
                        Some(cap) => Archive::bounded(1, m, cap),
                        None => Archive::new(1, m),
                    };
                    black_box(offer_all(archive, &candidates))
                })
            });
        }
    }
    group.finish();
}

/// Inserts the rows of `candidates` (feasible; decision `[i]` for row `i`)
/// into `archive`, in order; returns the archive's final size.
fn offer_all(mut archive: Archive, candidates: &[f64]) -> usize {
    for (i, f) in candidates
        .chunks_exact(archive.objective_count())
        .enumerate()
    {
        archive.insert(&[i as f64], f, 0.0);
    }
    archive.len()
}

/// `n` two-objective candidates converging to the ZDT1 front
/// `f2 = g - sqrt(f1 g)`, `g = 1`, the way an optimizer's first fronts do:
/// `f1` uniform, `g - 1` uniform below a bound that shrinks from 2 to ~0.005
/// along the stream.
fn converging_2d(n: usize, seed: u64) -> Vec<f64> {
    let mut rng = rng_from_seed(seed);
    let mut data = Vec::with_capacity(2 * n);
    for i in 0..n {
        let f1: f64 = rng.random();
        let bound = 2.0 * (-6.0 * i as f64 / n as f64).exp();
        let g = 1.0 + bound * rng.random::<f64>();
        data.extend([f1, g - (f1 * g).sqrt()]);
    }
    data
}

/// An unbounded two-objective archive fed 2,000 candidates converging to a
/// front (the modified MPIO's archive case: feasible, M = 2, no capacity).
fn archive_converging(c: &mut Criterion) {
    let mut group = c.benchmark_group("archive/converging-2d");
    let n = 2_000;
    let candidates = converging_2d(n, 11);
    group.bench_function(BenchmarkId::new("unbounded", n), |b| {
        b.iter(|| black_box(offer_all(Archive::new(1, 2), &candidates)))
    });
    group.finish();
}

criterion_group! {
    name = benches;
    config = common::short_measurement();
    targets = sorting, small, crowding, inner_loop, order_small_2d, order_small_2d_varied, archive, archive_converging
}
criterion_main!(benches);
