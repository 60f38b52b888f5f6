//! The flight metrics of the paper scenario for every controller over five
//! seeds, as a table (for the docs' comparison with the paper's figures).
//!
//! `cargo run --release -p loft-tools --bin flight-report`

use loft::flock::{fly, Scenario};

fn main() {
    let scenario = Scenario::paper();
    let optimizers = loft_tools::paper_controllers();
    let seeds: Vec<u64> = (1..=5).collect();
    let names = [
        "region_iv_entry_time",
        "all_passed_time",
        "speed_convergence_time",
        "yaw_convergence_time",
        "altitude_convergence_time",
        "altitude_rate_convergence_time",
        "mean_speed",
        "final_progress_min",
        "min_obstacle_clearance",
        "min_inter_uav_distance",
        "cost3_violations",
        "cost4_violations",
        "formation_error_mean",
        "cost1_integral",
        "cost2_integral",
        "recreations_per_decision",
        "infeasible_decisions",
    ];
    for (optimizer, budget) in &optimizers {
        let runs: Vec<_> = seeds
            .iter()
            .map(|&seed| {
                let start = std::time::Instant::now();
                let flight = fly(&scenario, optimizer.as_ref(), *budget, seed).unwrap();
                (flight.metrics(&scenario), start.elapsed().as_secs_f64())
            })
            .collect();
        println!(
            "== {} (seeds {seeds:?}; wall s per flight: {:?})",
            optimizer.name(),
            runs.iter()
                .map(|(_, t)| (t * 100.0).round() / 100.0)
                .collect::<Vec<_>>()
        );
        for name in names {
            let values: Vec<String> = runs
                .iter()
                .map(|(m, _)| {
                    let v = m.fields().into_iter().find(|(n, _)| *n == name).unwrap().1;
                    v.map_or("never".to_string(), |v| format!("{v:.2}"))
                })
                .collect();
            println!("  {name:32} {}", values.join("  "));
        }
    }
}
