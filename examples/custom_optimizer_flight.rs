//! A user's own optimizer flying the paper's swarm.
//!
//! `loft::flock::fly` accepts any `loft::core::Optimizer`, and every
//! `loft::core::Solver` is one. This example writes a small solver, a
//! Gaussian local search around the paper's initial weights `w = 1` that
//! mutates members of a non-dominated archive (`loft::pareto::Archive`), and
//! flies the embedded paper scenario with it beside the constant-weights
//! baseline, under the paper's budget of 780 evaluations per decision.
//!
//! `cargo run --release --example custom_optimizer_flight`

use loft::core::{
    Budget, Context, OptimizeError, Optimizer, Population, PopulationRef, Solver, Step,
};
use loft::flock::{fly, ConstantWeights, Scenario};
use loft::pareto::Archive;
use loft::rand::Rng;

/// Local search: each iteration mutates a random archive member with
/// N(0, sigma²) noise per component (Box–Muller), clamps it to the bounds and
/// offers the child to the archive.
struct GaussianLocalSearch {
    sigma: f64,
}

/// Everything evaluated (the outcome's first front is computed from it by
/// the executor) and the archive the parents come from.
struct SearchState {
    evaluated: Population,
    archive: Archive,
}

impl GaussianLocalSearch {
    /// Evaluates `x` and records it.
    fn evaluate(
        &self,
        x: &[f64],
        state: &mut SearchState,
        ctx: &mut Context<'_>,
    ) -> Result<(), OptimizeError> {
        let p = ctx.problem();
        let (mut f, mut g) = (
            vec![0.0; p.objective_count()],
            vec![0.0; p.constraint_count()],
        );
        let cv = ctx.evaluator.evaluate(x, &mut f, &mut g)?;
        state.evaluated.push(x, &f, &g, cv);
        state.archive.insert(x, &f, cv);
        Ok(())
    }
}

impl Solver for GaussianLocalSearch {
    type State = SearchState;

    fn name(&self) -> &str {
        "gaussian-local-search"
    }

    fn init(&self, ctx: &mut Context<'_>) -> Result<SearchState, OptimizeError> {
        let p = ctx.problem();
        let (d, m, c) = (p.dimension(), p.objective_count(), p.constraint_count());
        let mut state = SearchState {
            evaluated: Population::new(d, m, c),
            archive: Archive::new(d, m),
        };
        let start = p.bounds().upper().to_vec(); // w = 1: the paper's initial weights
        self.evaluate(&start, &mut state, ctx)?;
        Ok(state)
    }

    fn step(&self, state: &mut SearchState, ctx: &mut Context<'_>) -> Result<Step, OptimizeError> {
        let bounds = ctx.problem().bounds();
        let parent = ctx.rng.random_range(0..state.archive.len());
        let mut x = state.archive.decision(parent).to_vec();
        for (j, v) in x.iter_mut().enumerate() {
            let (u1, u2): (f64, f64) = (ctx.rng.random(), ctx.rng.random());
            let normal = (-2.0 * (1.0 - u1).ln()).sqrt() * (std::f64::consts::TAU * u2).cos();
            *v = bounds.clamp(j, *v + self.sigma * normal);
        }
        self.evaluate(&x, state, ctx)?;
        Ok(Step::Continue)
    }

    fn population<'s>(&self, state: &'s SearchState) -> PopulationRef<'s> {
        PopulationRef::of(&state.evaluated)
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let scenario = Scenario::paper();
    let controllers: [(&dyn Optimizer, Budget); 2] = [
        (
            &GaussianLocalSearch { sigma: 0.1 },
            Budget::evaluations(780),
        ),
        // The baseline evaluates its one candidate: its own schedule.
        (&ConstantWeights::new(), Budget::unlimited()),
    ];
    for (optimizer, budget) in controllers {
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
