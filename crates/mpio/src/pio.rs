//! The original single-objective PIO (Duan & Qiao 2014; seed §2, Eqs. 1–2;
//! spec §1), the tested reference of the pigeon operators.

use loft_core::{
    row, row_mut, Bounds, Budget, Context, EvaluationCounts, Executor, FnProblem, NoopObserver,
    OptimizeError, PopulationRef, Problem, ProblemError, Schedule, Solver, Step,
};
use rand::Rng;

use crate::error::PioError;
use crate::operators::{halve_ceiling, landmark_move, update_velocity, weighted_center, Pull};
use crate::pio_params::{PioParams, ValidPioParams};

/// The result of [`Pio::minimize`].
#[derive(Debug, Clone, PartialEq)]
pub struct PioOutcome {
    /// The best position found, `X_g`.
    pub best_position: Vec<f64>,
    /// Its fitness.
    pub best_value: f64,
    /// The best-so-far fitness after the initial evaluation and after every
    /// iteration (`1 + Nc2_max` entries; non-increasing).
    pub history: Vec<f64>,
    /// Evaluations performed.
    pub evaluations: EvaluationCounts,
}

/// Pigeon-inspired optimization for one objective (minimised):
///
/// ```text
/// X ~ U[X_L, X_U], V ~ U[v_lo, v_hi]; evaluate; X_g = best       (iteration 0)
/// Nc = 1..=Nc1_max (map and compass, Eq. 1):
///     V_i = exp(-R Nc) V_i + rand (X_g - X_i);  X_i = clamp(X_i + V_i)
///     evaluate all; X_g = best so far
/// Nc = Nc1_max+1..=Nc2_max (landmark, Eq. 2, reconstructed [A1][A2]):
///     sort by fitness; N_p = ceil(N_p / 2); keep the best N_p
///     X_c = Σ W_i X_i / Σ W_i, W = 1 / (fitness + ε)
///     X_i = clamp(X_i + rand (X_c - X_i)); evaluate; X_g = best so far
/// ```
///
/// Positions are clamped to the bounds (\[A5\]); velocities are not limited
/// (PIO has no `V_L`, `V_U`). As a [`Solver`] every iteration `Nc` above is
/// one step; the population is the `N_p` pigeons still flying, so the
/// outcome's first front is the best of them, and [`Pio::minimize`] also
/// reports the elitist best `X_g`.
///
/// ```
/// use loft_core::Bounds;
/// use loft_mpio::{Pio, PioParams};
/// let pio = Pio::new(PioParams::default())?;
/// let sphere = |x: &[f64]| x.iter().map(|v| v * v).sum::<f64>();
/// let out = pio.minimize(sphere, Bounds::uniform(2, -5.0, 5.0)?, 1)?;
/// assert!(out.best_value < 1e-3);
/// assert!(out.history.windows(2).all(|w| w[1] <= w[0]));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Pio {
    params: ValidPioParams,
}

/// The state of a PIO run: the pigeons still flying and the elitist best.
#[derive(Debug, Clone)]
pub struct PioState {
    dimension: usize,
    /// Iterations done.
    iteration: usize,
    positions: Vec<f64>,
    velocities: Vec<f64>,
    fitness: Vec<f64>,
    /// Every pigeon is feasible (PIO is unconstrained): zeros for the view.
    violations: Vec<f64>,
    /// The elitist global best `X_g` and its fitness.
    best_position: Vec<f64>,
    best_value: f64,
    /// The best fitness after every iteration, the initial one first.
    history: Vec<f64>,
}

impl PioState {
    /// Replaces the best by a strictly better pigeon (the first of equals),
    /// then records the best value.
    fn record_best(&mut self) {
        let d = self.dimension;
        for (i, &f) in self.fitness.iter().enumerate() {
            if f < self.best_value {
                self.best_value = f;
                self.best_position
                    .copy_from_slice(row(&self.positions, i, d));
            }
        }
        self.history.push(self.best_value);
    }

    /// Evaluates every pigeon.
    fn evaluate_all(&mut self, ctx: &mut Context<'_>) -> Result<(), OptimizeError> {
        let d = self.dimension;
        for (i, f) in self.fitness.iter_mut().enumerate() {
            let mut value = [0.0];
            ctx.evaluator
                .evaluate(row(&self.positions, i, d), &mut value, &mut [])?;
            *f = value[0];
        }
        Ok(())
    }
}

impl Pio {
    /// PIO with checked parameters.
    ///
    /// # Errors
    /// As [`PioParams::check`].
    pub fn new(params: PioParams) -> Result<Self, PioError> {
        Ok(Self {
            params: params.check()?,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &ValidPioParams {
        &self.params
    }

    /// Minimises `fitness` over `bounds`, deterministically from `seed`,
    /// running the whole schedule.
    ///
    /// # Errors
    /// [`PioError::Problem`] for unusable bounds, [`PioError::Run`] for a
    /// failed run (a non-finite fitness value; a fitness `<= -ε` in the
    /// landmark phase, which Eq. 2's weights cannot take).
    pub fn minimize<F>(&self, fitness: F, bounds: Bounds, seed: u64) -> Result<PioOutcome, PioError>
    where
        F: Fn(&[f64]) -> f64 + Sync,
    {
        let problem = FnProblem::new("pio-objective", bounds, 1, move |x, f| f[0] = fitness(x))?;
        self.minimize_problem(&problem, seed)
    }

    /// Minimises a single-objective, unconstrained [`Problem`] (the whole schedule).
    ///
    /// # Errors
    /// As [`minimize`](Self::minimize); a problem with other than one
    /// objective, or with constraints, is [`PioError::Run`] with
    /// [`ProblemError::Unsupported`].
    pub fn minimize_problem(
        &self,
        problem: &dyn Problem,
        seed: u64,
    ) -> Result<PioOutcome, PioError> {
        let (outcome, state) = Executor::new(self, problem, Budget::unlimited(), seed)
            .run_to_state(&mut NoopObserver)?;
        Ok(PioOutcome {
            best_position: state.best_position,
            best_value: state.best_value,
            history: state.history,
            evaluations: outcome.evaluations,
        })
    }
}

impl Solver for Pio {
    type State = PioState;

    fn name(&self) -> &str {
        "pio"
    }

    fn initial_evaluations(&self, _: &dyn Problem) -> u64 {
        self.params.params().population as u64
    }

    fn schedule(&self, _: &dyn Problem) -> Option<Schedule> {
        let p = self.params.params();
        let mut evaluations = (p.population * (1 + p.map_compass_iterations)) as u64;
        let mut kept = p.population;
        for _ in p.map_compass_iterations..self.params.total_iterations() {
            kept = halve_ceiling(kept);
            evaluations += kept as u64;
        }
        Some(Schedule {
            evaluations,
            iterations: self.params.total_iterations() as u64,
            resize_hint: "set `PioParams::map_compass_iterations` and `landmark_iterations`".into(),
        })
    }

    fn check_problem(&self, problem: &dyn Problem) -> Result<(), OptimizeError> {
        let unsupported = |reason: String| {
            OptimizeError::Problem(ProblemError::Unsupported {
                optimizer: "pio".into(),
                problem: problem.name().into(),
                reason,
            })
        };
        if problem.objective_count() != 1 {
            return Err(unsupported(format!(
                "PIO minimises one objective; the problem has {}",
                problem.objective_count()
            )));
        }
        if problem.constraint_count() > 0 {
            return Err(unsupported("PIO is unconstrained".into()));
        }
        Ok(())
    }

    fn init(&self, ctx: &mut Context<'_>) -> Result<PioState, OptimizeError> {
        let p = self.params.params();
        let problem = ctx.problem();
        let (d, n) = (problem.dimension(), p.population);
        let mut state = PioState {
            dimension: d,
            iteration: 0,
            positions: vec![0.0; n * d],
            velocities: vec![0.0; n * d],
            fitness: vec![0.0; n],
            violations: vec![0.0; n],
            best_position: vec![0.0; d],
            best_value: f64::INFINITY,
            history: Vec::new(),
        };
        let (v_lo, v_hi) = (p.initial_velocity_lower, p.initial_velocity_upper);
        for i in 0..n {
            problem
                .bounds()
                .sample_into(&mut ctx.rng, row_mut(&mut state.positions, i, d));
            for v in row_mut(&mut state.velocities, i, d) {
                *v = v_lo + ctx.rng.random::<f64>() * (v_hi - v_lo);
            }
        }
        state.evaluate_all(ctx)?;
        state.record_best();
        Ok(state)
    }

    fn step(&self, state: &mut PioState, ctx: &mut Context<'_>) -> Result<Step, OptimizeError> {
        let p = self.params.params();
        let bounds = ctx.problem().bounds();
        let d = state.dimension;
        state.iteration += 1;
        let nc = state.iteration;
        if nc <= p.map_compass_iterations {
            // Map-and-compass operator, Eq. 1.
            let decay = (-p.map_compass_factor * nc as f64).exp();
            let pulls = [Pull {
                target: &state.best_position,
                weight: 1.0,
            }];
            for (x, v) in state
                .positions
                .chunks_exact_mut(d)
                .zip(state.velocities.chunks_exact_mut(d))
            {
                update_velocity(v, x, decay, &pulls, p.random_draws, &mut ctx.rng);
                for (j, (x, &v)) in x.iter_mut().zip(v.iter()).enumerate() {
                    *x = bounds.clamp(j, *x + v);
                }
            }
        } else {
            // Landmark operator, Eq. 2: the better half keeps flying, towards
            // its fitness-weighted centre.
            let n = state.fitness.len();
            let mut order: Vec<usize> = (0..n).collect();
            order.sort_by(|&a, &b| {
                state.fitness[a]
                    .total_cmp(&state.fitness[b])
                    .then(a.cmp(&b))
            });
            let kept = halve_ceiling(n);
            let mut positions = Vec::with_capacity(kept * d);
            let mut weights = Vec::with_capacity(kept);
            for &i in &order[..kept] {
                positions.extend_from_slice(row(&state.positions, i, d));
                let w = 1.0 / (state.fitness[i] + p.weight_epsilon);
                if !(w.is_finite() && w > 0.0) {
                    return Err(OptimizeError::Problem(ProblemError::Unsupported {
                        optimizer: "pio".into(),
                        problem: ctx.problem().name().into(),
                        reason: format!(
                            "the landmark weight W = 1 / (fitness + epsilon) is not positive for \
                             fitness {} (Eq. 2 needs fitness > -epsilon)",
                            state.fitness[i]
                        ),
                    }));
                }
                weights.push(w);
            }
            let mut center = vec![0.0; d];
            weighted_center(&positions, d, &weights, p.legacy_np_factor, &mut center);
            for x in positions.chunks_exact_mut(d) {
                landmark_move(x, &center, bounds, p.random_draws, &mut ctx.rng);
            }
            state.positions = positions;
            state.fitness.truncate(kept);
            state.violations.truncate(kept);
            state.velocities.truncate(kept * d);
        }
        state.evaluate_all(ctx)?;
        state.record_best();
        Ok(if nc >= self.params.total_iterations() {
            Step::Finished
        } else {
            Step::Continue
        })
    }

    fn population<'s>(&self, state: &'s PioState) -> PopulationRef<'s> {
        PopulationRef {
            dimension: state.dimension,
            objective_count: 1,
            constraint_count: 0,
            decisions: &state.positions,
            objective_values: &state.fitness,
            constraint_values: &[],
            violations: &state.violations,
        }
    }
}
