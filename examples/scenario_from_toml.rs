//! A scenario of one's own, from TOML.
//!
//! Every field of a scenario file defaults to the paper's value, so a file
//! states only what it changes. Here: three obstacles forming a narrow
//! corridor, a longer flight, and the modified MPIO flying it. A bad file is a
//! typed error that names the field and the value.
//!
//! `cargo run --release --example scenario_from_toml`

use loft::core::Budget;
use loft::flock::{fly, Scenario};
use loft::hmpio::{ModifiedMpio, ModifiedMpioParams};

const CORRIDOR: &str = r#"
name = "corridor"

[simulation]
t_max = 59.5

[[obstacles]]
x = 150.0
y = 85.0
radius = 5.0

[[obstacles]]
x = 150.0
y = 135.0
radius = 5.0

[[obstacles]]
x = 300.0
y = 110.0
radius = 8.0
"#;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let scenario = Scenario::from_toml_str(CORRIDOR)?;
    println!(
        "scenario `{}`: {} UAVs (the paper's), {} obstacles, {} control steps",
        scenario.name,
        scenario.uavs.len(),
        scenario.obstacles.len(),
        scenario.steps()
    );

    let params = ModifiedMpioParams::paper();
    let budget = Budget::evaluations(params.base_evaluations());
    let optimizer = ModifiedMpio::new(params)?;
    let flight = fly(&scenario, &optimizer, budget, 7)?;
    for (name, value) in flight.metrics(&scenario).fields().into_iter().take(12) {
        match value {
            Some(v) => println!("  {name:<32} {v:.3}"),
            None => println!("  {name:<32} never"),
        }
    }

    // A bad file: the error names the field and the value.
    let bad = "[simulation]\nts = -0.5\n";
    match Scenario::from_toml_str(bad) {
        Ok(_) => println!("unexpectedly accepted"),
        Err(e) => println!("rejected as expected: {e}"),
    }
    Ok(())
}
