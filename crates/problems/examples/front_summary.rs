//! Prints every registered problem with its reference point, ideal and nadir
//! points and the hypervolume of its true front.
//!
//! `cargo run --release -p loft-problems --example front_summary`

use loft_problems::{by_name, catalogue};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    for info in catalogue() {
        let p = by_name(info.name)?;
        println!(
            "{:<8} n={:<3} m={} ideal={:?} nadir={:?} r={:?} hv={:?} front(100)={} rows",
            p.name(),
            p.dimension(),
            p.objective_count(),
            p.ideal_point(),
            p.nadir_point(),
            p.reference_point(),
            p.true_hypervolume(),
            p.true_front(100).len() / p.objective_count()
        );
    }
    Ok(())
}
