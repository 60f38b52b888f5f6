//! A user's own optimizer flying the paper's swarm.
//!
//! `loft_flock::fly` accepts any `loft_core::Optimizer`. This example writes a
//! small one, a Gaussian local search around the paper's initial weights
//! `w = 1` that keeps a non-dominated archive (`loft_pareto::Archive`), and
//! flies the embedded paper scenario with it beside the constant-weights
//! baseline, under the paper's budget of 780 evaluations per decision.
//!
//! `cargo run --release --example custom_optimizer_flight`

use loft_core::{
    rng_from_seed, Budget, Evaluator, IterationView, Observer, OptimizeError, Optimizer, Outcome,
    Population, Problem,
};
use loft_flock::{fly, ConstantWeights, Scenario};
use loft_pareto::Archive;
use rand_distr::{Distribution, Normal};

/// Local search: mutate a random archive member with N(0, sigma²) noise per
/// component, clamp to the bounds, offer the child to the archive.
struct GaussianLocalSearch {
    sigma: f64,
}

impl Optimizer for GaussianLocalSearch {
    fn name(&self) -> &str {
        "gaussian-local-search"
    }

    fn run(
        &self,
        problem: &dyn Problem,
        budget: Budget,
        seed: u64,
        observer: &mut dyn Observer,
    ) -> Result<Outcome, OptimizeError> {
        let evaluations = budget
            .max_evaluations
            .ok_or(OptimizeError::UnboundedBudget {
                optimizer: self.name().to_string(),
            })?;
        let mut evaluator = Evaluator::new(problem)?;
        let mut rng = rng_from_seed(seed);
        let (d, m) = (problem.dimension(), problem.objectives());
        let noise = Normal::new(0.0, self.sigma).expect("sigma is positive");
        let mut archive = Archive::new(d, m);
        let mut x = problem.bounds().upper().to_vec(); // w = 1: the paper's initial weights
        let mut f = vec![0.0; m];
        for k in 0..evaluations {
            if k > 0 {
                let parent = rand::Rng::random_range(&mut rng, 0..archive.len());
                x.copy_from_slice(archive.decision(parent));
                for (j, v) in x.iter_mut().enumerate() {
                    *v = problem.bounds().clamp(j, *v + noise.sample(&mut rng));
                }
            }
            let cv = evaluator.evaluate_to(&x, &mut f)?;
            archive.insert(&x, &f, cv);
        }
        let population = Population::from_parts(
            d,
            m,
            archive.decision_matrix().to_vec(),
            archive.objective_matrix().to_vec(),
            archive.violations().to_vec(),
        )?;
        observer.observe(&IterationView::of_population(
            1,
            evaluator.counts(),
            &population,
        ));
        Ok(Outcome {
            // The archive is mutually non-dominated: it is its own first front.
            first_front: (0..population.len()).collect(),
            population,
            evaluations: evaluator.counts(),
            iterations: 1,
        })
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let scenario = Scenario::paper();
    let budget = Budget::evaluations(780);
    let controllers: [&dyn Optimizer; 2] =
        [&GaussianLocalSearch { sigma: 0.1 }, &ConstantWeights::new()];
    for optimizer in controllers {
        let flight = fly(&scenario, optimizer, budget, 2024)?;
        let metrics = flight.metrics(&scenario);
        let time = |t: Option<f64>| t.map_or("never".to_string(), |t| format!("{t:.1} s"));
        println!(
            "{:<22} all obstacles passed: {:>7}   min clearance: {:>7}   mean speed {:.2} m/s   \
             evaluations/decision {:.0}",
            optimizer.name(),
            time(metrics.all_passed_time),
            metrics
                .min_obstacle_clearance
                .map_or("-".into(), |c| format!("{c:.2} m")),
            metrics.mean_speed,
            metrics.evaluations_per_decision,
        );
    }
    Ok(())
}
