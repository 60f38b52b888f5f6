//! CPU and wall time of whole paper flights per controller (on a shared
//! machine wall time includes other processes' share of the cores; CPU time
//! does not).
//!
//! `cargo run --release -p loft-tools --bin flight-timing [FLIGHTS]`

use loft::flock::{fly, Scenario};
use loft_tools::process_cpu_seconds;

fn main() {
    let scenario = Scenario::paper();
    let optimizers = loft_tools::paper_controllers();
    let flights: u64 = std::env::args()
        .nth(1)
        .map_or(4, |s| s.parse().expect("a count"));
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
