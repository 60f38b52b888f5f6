//! Scaffolding shared by the root benches: the short measurement settings
//! they all use; and, for the optimizer benches, a counting global allocator
//! (each of those bench binaries installs it with `#[global_allocator]`), the
//! ZDT1 closure problem they measure on, the allocations-per-call probe and
//! the seeded-runs bench.

// Each bench binary compiles this module and uses only part of it.
#![allow(dead_code)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Duration;

use criterion::measurement::WallTime;
use criterion::{black_box, BenchmarkGroup, Criterion};
use loft_core::{Bounds, Budget, FnProblem, NoopObserver, Optimizer, Problem};

/// Criterion with a 1 s warm-up and 3 s of measurement: the machine is
/// shared, so the defaults (3 s + 5 s per bench) would make a whole bench
/// binary too long. Command-line flags still override both.
pub fn short_measurement() -> Criterion {
    Criterion::default()
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3))
}

/// Counts every allocation (and reallocation) made through the global allocator.
pub struct CountingAllocator;

pub static ALLOCATIONS: AtomicU64 = AtomicU64::new(0);

// SAFETY: every method forwards to `System` with the caller's arguments
// unchanged; the counter is a relaxed atomic with no effect on memory.
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        // SAFETY: forwarded unchanged (see above).
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        // SAFETY: forwarded unchanged.
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        // SAFETY: forwarded unchanged.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: forwarded unchanged.
        unsafe { System.dealloc(ptr, layout) }
    }
}

/// ZDT1 with `n` variables (Zitzler, Deb & Thiele 2000), as a closure problem,
/// so the benches measure the optimizers and not a particular problem crate.
pub fn zdt1(n: usize) -> impl Problem {
    FnProblem::new("zdt1", Bounds::unit(n).expect("n >= 1"), 2, move |x, f| {
        let g = 1.0 + 9.0 * x[1..].iter().sum::<f64>() / (n - 1) as f64;
        f[0] = x[0];
        f[1] = g * (1.0 - (x[0] / g).sqrt());
    })
    .expect("two objectives")
}

/// Heap allocations of one call of `optimizer` (after a warm-up call), and
/// the base evaluations that call made.
pub fn allocations_per_call(
    optimizer: &dyn Optimizer,
    problem: &dyn Problem,
    budget: Budget,
) -> (u64, u64) {
    let _ = optimizer.run(problem, budget, 0, &mut NoopObserver);
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    let out = optimizer.run(problem, budget, 1, &mut NoopObserver);
    let after = ALLOCATIONS.load(Ordering::Relaxed);
    let evaluations = out.as_ref().map(|o| o.evaluations.base).unwrap_or(0);
    drop(black_box(out));
    (after - before, evaluations)
}

/// Benches whole runs of `optimizer` on `problem` within `budget` as `name`
/// in `group`, with a new seed per iteration (so no two iterations replay the
/// same run).
pub fn bench_runs<O: Optimizer + ?Sized>(
    group: &mut BenchmarkGroup<'_, WallTime>,
    name: &str,
    optimizer: &O,
    problem: &dyn Problem,
    budget: Budget,
) {
    let mut seed = 0u64;
    group.bench_function(name, |b| {
        b.iter(|| {
            seed += 1;
            optimizer
                .run(problem, budget, seed, &mut NoopObserver)
                .expect("run")
        })
    });
}
