//! Hypervolume timings in *CPU time* of the calling thread (from
//! `/proc/thread-self/schedstat`, Linux only), a check that does not depend on
//! how loaded a shared machine is. The criterion bench `benches/indicators.rs`
//! is the reference measurement; this is its quick companion.
//!
//! `cargo run --release -p loft-tools --bin hv-cputime`
//!
//! With an argument `M` it is instead a profiling driver (for `perf record` or
//! `valgrind --tool=callgrind target/release/examples/hv_cputime M`): a fixed
//! number of hypervolumes (400 for M <= 4, 20 otherwise) of the same 1,000
//! points in M objectives, without timing; it prints their mean.

use loft::core::seeding::rng_from_seed;
use loft::indicators::{hypervolume, hypervolume_with, HypervolumeAlgorithm};
use rand::Rng;

fn sphere(n: usize, m: usize, seed: u64) -> Vec<f64> {
    let mut rng = rng_from_seed(seed);
    let mut out = Vec::with_capacity(n * m);
    for _ in 0..n {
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

/// The profiling driver: `reps` calls of the default algorithm on 1,000 points.
fn profile(m: usize) {
    let points = sphere(1_000, m, 42);
    let reference = vec![1.1; m];
    let reps = if m <= 4 { 400 } else { 20 };
    let mut total = 0.0;
    for _ in 0..reps {
        total += hypervolume(&points, m, &reference).unwrap_or(0.0);
    }
    println!("{}", total / reps as f64);
}

fn main() {
    if let Some(m) = std::env::args().nth(1) {
        match m.parse() {
            Ok(m) => profile(m),
            Err(_) => eprintln!("usage: hv_cputime [M]"),
        }
        return;
    }
    let cases = [
        (2usize, 100_000usize, HypervolumeAlgorithm::Auto),
        (3, 100_000, HypervolumeAlgorithm::Auto),
        (4, 1_000, HypervolumeAlgorithm::Auto),
        (5, 1_000, HypervolumeAlgorithm::Auto),
        (3, 1_000, HypervolumeAlgorithm::Wfg),
        (4, 1_000, HypervolumeAlgorithm::Wfg),
        (5, 1_000, HypervolumeAlgorithm::WfgSweepBase),
    ];
    let Some(_) = loft_tools::thread_cpu_ns() else {
        eprintln!("no /proc/thread-self/schedstat on this system");
        return;
    };
    for (m, n, algorithm) in cases {
        let points = sphere(n, m, 42);
        let reference = vec![1.1; m];
        // schedstat is only brought up to date at scheduling events, so time
        // enough repetitions to make its granularity irrelevant.
        let mut value = 0.0;
        let mut reps = 0u64;
        let t0 = loft_tools::thread_cpu_ns().unwrap_or(0);
        let mut elapsed = 0;
        while elapsed < 400_000_000 || reps < 3 {
            value = if algorithm == HypervolumeAlgorithm::Auto {
                hypervolume(&points, m, &reference).unwrap_or(f64::NAN)
            } else {
                hypervolume_with(&points, m, &reference, algorithm).unwrap_or(f64::NAN)
            };
            reps += 1;
            elapsed = loft_tools::thread_cpu_ns().unwrap_or(0) - t0;
        }
        println!(
            "{m}-D N = {n:>7} {algorithm:?}: {:>9.3} ms CPU per call ({reps} calls), hv = {value:.6}",
            elapsed as f64 / reps as f64 / 1e6
        );
    }
}
