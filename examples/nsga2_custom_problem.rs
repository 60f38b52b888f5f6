//! Optimizing a custom problem with NSGA-II.
//!
//! The problem is written as a closure and wrapped in `loft::core::FnProblem`:
//! here Fonseca & Fleming's two-objective problem on `[-4, 4]^3`,
//!
//! f1(x) = 1 - exp(-Σ (x_i - 1/√3)²),   f2(x) = 1 - exp(-Σ (x_i + 1/√3)²),
//!
//! whose Pareto set is the segment `x1 = x2 = x3 ∈ [-1/√3, 1/√3]`. An observer
//! reports progress; the result's first front is measured against that segment.
//!
//! `cargo run --release --example nsga2_custom_problem`

use loft::prelude::*;

/// Prints the hypervolume of the population every `every` generations.
struct Progress {
    every: u64,
}

impl Observer for Progress {
    fn observe(&mut self, view: &IterationView<'_>) -> Control {
        if view.iteration.is_multiple_of(self.every) {
            let p = &view.population;
            let hv = hypervolume(p.objective_values, p.objective_count, &[1.0, 1.0]).unwrap_or(0.0);
            println!(
                "generation {:>3}: {:>6} evaluations, population hypervolume {hv:.4}",
                view.iteration, view.evaluations.base
            );
        }
        Control::Continue
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let shift = 1.0 / 3f64.sqrt();
    let problem = FnProblem::new(
        "fonseca-fleming",
        Bounds::uniform(3, -4.0, 4.0)?,
        2,
        move |x, f| {
            let near: f64 = x.iter().map(|v| (v - shift).powi(2)).sum();
            let far: f64 = x.iter().map(|v| (v + shift).powi(2)).sum();
            f[0] = 1.0 - (-near).exp();
            f[1] = 1.0 - (-far).exp();
        },
    )?;

    // Population 60, otherwise Deb's defaults (SBX η_c = 20, p_c = 0.9,
    // polynomial mutation η_m = 20, p_m = 1/n), for 20,000 evaluations.
    let nsga2 = Nsga2::new(Nsga2Params::new().population(60))?;
    let outcome = nsga2.run(
        &problem,
        Budget::evaluations(20_000),
        2024,
        &mut Progress { every: 50 },
    )?;

    println!(
        "{} evaluations in {} generations; first front of {} members:",
        outcome.evaluations.base,
        outcome.iterations,
        outcome.first_front.len()
    );
    for &i in outcome.first_front.iter().take(8) {
        let (x, f) = (
            outcome.population.decision(i),
            outcome.population.objectives(i),
        );
        println!(
            "  x = ({:+.3}, {:+.3}, {:+.3})  f = ({:.4}, {:.4})",
            x[0], x[1], x[2], f[0], f[1]
        );
    }
    // Distance of each member to the Pareto set's line x1 = x2 = x3. A step δ
    // off the line worsens both objectives only by O(δ²), less than the gap
    // between neighbouring front members, so small offsets (~0.1) survive.
    let distance = |x: &[f64]| {
        let mean = x.iter().sum::<f64>() / 3.0;
        x.iter().map(|v| (v - mean).powi(2)).sum::<f64>().sqrt()
    };
    let mean_distance = outcome
        .first_front
        .iter()
        .map(|&i| distance(outcome.population.decision(i)))
        .sum::<f64>()
        / outcome.first_front.len() as f64;
    println!("mean distance of the front's decisions to the Pareto set: {mean_distance:.4}");
    let front = outcome.front();
    let hv = hypervolume(front.objective_matrix(), 2, &[1.0, 1.0])?;
    println!("first-front hypervolume (reference (1, 1)): {hv:.4}");
    Ok(())
}
