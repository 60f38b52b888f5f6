//! `ParetoSorter::order_into` (or `sort_into`) on 1,000
//! different small two-objective populations, for instruction counts
//! (`valgrind --tool=callgrind`, then `callgrind_annotate --inclusive=yes`
//! and the `order_into` / `sort_into` line divided by the
//! number of calls) and wall-clock time per call (printed; inputs change from
//! call to call, so unlike a criterion loop over a few inputs the branch
//! predictor cannot learn them: with `populations` = 16, as in the criterion
//! group `pareto/order-small-2d` of `benches/pareto.rs`, it largely does).
//!
//! `cargo run --release -p loft-tools --bin order-calls -- <order|sort> <uniform|convex> <points> [repetitions] [populations]`
//!
//! *uniform*: points uniform in `[0, 1]^2`; *convex*: points near the convex
//! front `f2 = 1 - sqrt(f1)` (each objective shifted by up to 0.05), a
//! converging population with few, large fronts. Population `i` uses seed `i`.

use loft::pareto::{Fronts, ObjectiveMatrix, ParetoOrder, ParetoSorter};
use rand::Rng;

fn population(kind: &str, n: usize, seed: u64) -> Vec<f64> {
    let mut rng = loft::core::rng_from_seed(seed);
    match kind {
        "uniform" => (0..2 * n).map(|_| rng.random::<f64>()).collect(),
        "convex" => (0..n)
            .flat_map(|_| {
                let t: f64 = rng.random();
                let (e1, e2): (f64, f64) = (rng.random(), rng.random());
                [t + 0.05 * e1, 1.0 - t.sqrt() + 0.05 * e2]
            })
            .collect(),
        other => panic!("unknown population kind {other}: uniform or convex"),
    }
}

fn main() {
    let mut args = std::env::args().skip(1);
    let mode = args.next().unwrap_or_else(|| "order".into());
    assert!(
        ["order", "sort"].contains(&mode.as_str()),
        "unknown mode {mode}: order or sort"
    );
    let kind = args.next().unwrap_or_else(|| "uniform".into());
    let n: usize = args
        .next()
        .map_or(40, |s| s.parse().expect("a point count"));
    let repetitions: u32 = args.next().map_or(1, |s| s.parse().expect("a count"));
    let count: u64 = args.next().map_or(1000, |s| s.parse().expect("a count"));
    let populations: Vec<Vec<f64>> = (0..count).map(|s| population(&kind, n, s)).collect();
    let mut sorter = ParetoSorter::new();
    let mut order = ParetoOrder::default();
    let mut fronts = Fronts::default();
    // A checksum of the results, so that nothing is optimised away and two
    // builds can be compared.
    let mut checksum = 0usize;
    let start = std::time::Instant::now();
    for _ in 0..repetitions {
        for data in &populations {
            let view = ObjectiveMatrix::new(data, 2).expect("finite");
            if mode == "sort" {
                sorter.sort_into(view, None, &mut fronts).expect("valid");
                checksum = checksum.wrapping_mul(31).wrapping_add(fronts.len());
            } else {
                sorter.order_into(view, None, &mut order).expect("valid");
                checksum = checksum.wrapping_mul(31).wrapping_add(order.order[0]);
            }
        }
    }
    let calls = f64::from(repetitions) * count as f64;
    println!(
        "{mode} {kind} {n}: {:.0} ns per call, checksum {checksum:x}",
        start.elapsed().as_nanos() as f64 / calls
    );
}
