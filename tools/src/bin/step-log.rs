//! Flies a scenario file with the constant weights and writes its CSV step log,
//! streamed while flying (`fly_with_sink`) or, with `--stored`, from the flight kept in
//! memory (`fly` then `Flight::write_csv`): the two write the same bytes; compare their
//! peak memory with `/usr/bin/time -v`.
//!
//! `cargo run --release -p loft-tools --bin step-log -- SCENARIO.toml OUT.csv [--stored]`
use std::fs::File;
use std::io::{BufWriter, Write};

use loft::core::Budget;
use loft::flock::{fly, fly_with_sink, ConstantWeights, CsvStepLog, Scenario};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [scenario, out, rest @ ..] = args.as_slice() else {
        return Err("usage: step_log SCENARIO.toml OUT.csv [--stored]".into());
    };
    let stored = rest.iter().any(|a| a == "--stored");
    let scenario = Scenario::from_path(scenario.as_ref())?;
    let mut file = BufWriter::new(File::create(out)?);
    let optimizer = ConstantWeights::new();
    let metrics = if stored {
        let flight = fly(&scenario, &optimizer, Budget::unlimited(), 0)?;
        flight.write_csv(&mut file)?;
        flight.metrics(&scenario)
    } else {
        let mut log = CsvStepLog::for_scenario(&mut file, &scenario)?;
        let progress = &mut |_| {};
        fly_with_sink(
            &scenario,
            &optimizer,
            Budget::unlimited(),
            0,
            &mut log,
            progress,
        )?
        .metrics
    };
    file.flush()?;
    println!(
        "{} UAVs, {} steps ({}): {} decisions, min inter-UAV distance {:?} m",
        scenario.uavs.len(),
        scenario.steps(),
        if stored { "stored" } else { "streamed" },
        metrics.decisions,
        metrics.min_inter_uav_distance
    );
    Ok(())
}
