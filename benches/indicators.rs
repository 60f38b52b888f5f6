//! Hypervolume benchmarks (criterion): fronts of N points on the positive unit
//! sphere (all mutually non-dominated, the hard case for every algorithm) and
//! on the unit simplex, seeded; reference point 1.1 in every objective.
//!
//! `cargo bench --bench indicators -- --warm-up-time 1 --measurement-time 3`
//!
//! Groups: `hv2d`, `hv3d` (N = 1,000 / 10,000 / 100,000), `hv4d`, `hv5d`
//! (N = 100 / 1,000), and `baseline`: the plain WFG recursion (2-D base) on the
//! same inputs, and WFG over the 4-D sweep without bounding (the previous
//! 5-D default) on the 5-D fronts, for same-run ratios.

mod common;

use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion};
use loft_core::seeding::rng_from_seed;
use loft_indicators::{hypervolume, hypervolume_with, HypervolumeAlgorithm};
use rand::Rng;

/// `n` points on the positive part of the unit sphere in `m` dimensions.
fn sphere(n: usize, m: usize, seed: u64) -> Vec<f64> {
    let mut rng = rng_from_seed(seed);
    let mut out = Vec::with_capacity(n * m);
    for _ in 0..n {
        // |N(0,1)| components give a uniform direction; Box–Muller keeps the
        // bench free of extra dependencies.
        let v: Vec<f64> = (0..m)
            .map(|_| {
                let (u1, u2): (f64, f64) = (rng.random::<f64>().max(1e-300), rng.random());
                ((-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()).abs()
            })
            .collect();
        let norm = v.iter().map(|x| x * x).sum::<f64>().sqrt().max(1e-300);
        out.extend(v.iter().map(|x| x / norm));
    }
    out
}

/// `n` points on the unit simplex `Σ f = 1` (uniform: normalised exponentials).
fn simplex(n: usize, m: usize, seed: u64) -> Vec<f64> {
    let mut rng = rng_from_seed(seed);
    let mut out = Vec::with_capacity(n * m);
    for _ in 0..n {
        let v: Vec<f64> = (0..m)
            .map(|_| -(rng.random::<f64>().max(1e-300)).ln())
            .collect();
        let sum: f64 = v.iter().sum();
        out.extend(v.iter().map(|x| x / sum));
    }
    out
}

fn bench_group(c: &mut Criterion, name: &str, m: usize, sizes: &[usize]) {
    let mut group = c.benchmark_group(name);
    group.sample_size(10);
    let reference = vec![1.1; m];
    for &n in sizes {
        for (shape, points) in [("sphere", sphere(n, m, 42)), ("simplex", simplex(n, m, 43))] {
            group.bench_with_input(BenchmarkId::new(shape, n), &points, |b, p| {
                b.iter(|| hypervolume(black_box(p), m, &reference).unwrap())
            });
        }
    }
    group.finish();
}

fn hv2d(c: &mut Criterion) {
    bench_group(c, "hv2d", 2, &[1_000, 10_000, 100_000]);
}

fn hv3d(c: &mut Criterion) {
    bench_group(c, "hv3d", 3, &[1_000, 10_000, 100_000]);
}

fn hv4d(c: &mut Criterion) {
    bench_group(c, "hv4d", 4, &[100, 1_000]);
}

fn hv5d(c: &mut Criterion) {
    bench_group(c, "hv5d", 5, &[100, 1_000]);
}

/// The plain general algorithm (WFG down to the 2-D sweep) on inputs the
/// specialised sweeps also ran on, for same-run ratios.
fn baseline(c: &mut Criterion) {
    let mut group = c.benchmark_group("baseline");
    group.sample_size(10);
    for (m, n) in [(3usize, 1_000usize), (4, 100), (4, 1_000), (5, 100)] {
        let points = sphere(n, m, 42);
        let reference = vec![1.1; m];
        group.bench_with_input(
            BenchmarkId::new(format!("wfg{m}d_sphere"), n),
            &points,
            |b, p| {
                b.iter(|| {
                    hypervolume_with(black_box(p), m, &reference, HypervolumeAlgorithm::Wfg)
                        .unwrap()
                })
            },
        );
    }
    for n in [100usize, 1_000] {
        let points = sphere(n, 5, 42);
        let reference = vec![1.1; 5];
        group.bench_with_input(
            BenchmarkId::new("wfg_sweep_base5d_sphere", n),
            &points,
            |b, p| {
                b.iter(|| {
                    hypervolume_with(
                        black_box(p),
                        5,
                        &reference,
                        HypervolumeAlgorithm::WfgSweepBase,
                    )
                    .unwrap()
                })
            },
        );
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = common::short_measurement();
    targets = hv2d, hv3d, hv4d, hv5d, baseline
}
criterion_main!(benches);
