//! The NSGA-II generation loop (Deb et al. 2002, spec §5.1) behind
//! [`loft_core::Optimizer`].

use loft_core::{
    copy_row, rng_from_seed, Bounds, Budget, EvaluationError, Evaluator, IterationView, Observer,
    OptimizeError, Outcome, Population, Problem, ProblemError,
};
use loft_pareto::{ObjectiveMatrix, ParetoError, SortAlgorithm};
use rand::Rng;

use crate::errors::Nsga2Error;
use crate::operators::{
    polynomial_mutation_bounded_indexed, polynomial_mutation_unscaled, sbx_bounded_indexed,
    sbx_unbounded, DistributionIndex,
};
use crate::params::{Nsga2Flavor, Nsga2Params, ValidNsga2Params};
use crate::selection::{
    deb_tournament, for_each_deb_pair, seshadri_tournament_selection, two_permutations,
};
use crate::workspace::{with_workspace, Workspace};

/// How many times Seshadri's crossover re-draws the second parent while it is
/// identical to the first (the MATLAB loop is unbounded; spec §5.5 asks for a cap).
pub const SESHADRI_PARENT_REDRAWS: usize = 20;

/// NSGA-II, usable on any [`Problem`] through the [`Optimizer`](loft_core::Optimizer) trait
/// (name `"nsga2"`).
///
/// One run: `Num` uniform random individuals are evaluated and ranked; then
/// every generation makes children (Deb or Seshadri flavour, see
/// [`Nsga2Flavor`]), evaluates them, and keeps the best `Num` of parents ∪
/// children by constrained fronts and crowding distance. Every evaluation,
/// the initial population's included (\[A36\]), goes through one
/// [`Evaluator`], and the run stops when the [`Budget`] or the parameters'
/// `max_generations` is reached. If the evaluation budget runs out inside a
/// generation, only the children that fit are evaluated (the first ones in
/// generation order); the others are discarded before survival, so the
/// evaluation count equals the budget exactly.
///
/// The observer is called after every generation (not after the initial
/// population), and the result is the final population with its constrained
/// first front. A run is a deterministic function of `(problem, budget, seed)`.
///
/// ```
/// use loft_core::{Bounds, Budget, FnProblem, NoopObserver, Optimizer};
/// use loft_nsga2::{Nsga2, Nsga2Params};
///
/// // Schaffer N.1: minimise x² and (x − 2)²; the Pareto set is [0, 2].
/// let problem = FnProblem::new("schaffer", Bounds::uniform(1, -10.0, 10.0)?, 2, |x, f| {
///     f[0] = x[0] * x[0];
///     f[1] = (x[0] - 2.0) * (x[0] - 2.0);
/// })?;
/// let nsga2 = Nsga2::new(Nsga2Params::new().population(20))?;
/// let outcome = nsga2.run(&problem, Budget::evaluations(1_000), 42, &mut NoopObserver)?;
/// assert_eq!(outcome.evaluations.base, 1_000);
/// assert_eq!(outcome.iterations, 49); // (1000 − 20) / 20 generations
/// for &i in &outcome.first_front {
///     let x = outcome.population.decision(i)[0];
///     assert!((-0.05..=2.05).contains(&x));
/// }
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
///
/// Successive runs on one thread reuse their buffers (one workspace per
/// thread; a run nested inside a problem or an observer gets a fresh one), so
/// a repeated small run allocates only its result; reuse never changes a result.
#[derive(Debug, Clone, PartialEq)]
pub struct Nsga2 {
    params: ValidNsga2Params,
    sort_algorithm: SortAlgorithm,
}

impl Nsga2 {
    /// NSGA-II with checked parameters.
    ///
    /// # Errors
    /// As [`Nsga2Params::check`].
    pub fn new(params: Nsga2Params) -> Result<Self, Nsga2Error> {
        Ok(Self::from_valid(params.check()?))
    }

    /// NSGA-II with parameters already checked.
    pub fn from_valid(params: ValidNsga2Params) -> Self {
        Self {
            params,
            sort_algorithm: SortAlgorithm::Auto,
        }
    }

    /// Chooses loft-pareto's non-dominated sorting algorithm (default
    /// [`SortAlgorithm::Auto`]). Every algorithm gives the same fronts, so the
    /// run's result does not change, only its speed (for benchmarks).
    ///
    /// ```
    /// use loft_core::{Bounds, Budget, FnProblem, NoopObserver, Optimizer};
    /// use loft_nsga2::{Nsga2, Nsga2Params};
    /// use loft_pareto::SortAlgorithm;
    /// let p = FnProblem::new("p", Bounds::unit(2)?, 2, |x, f| { f[0] = x[0]; f[1] = 1.0 - x[0] + x[1]; })?;
    /// let fast = Nsga2::new(Nsga2Params::new().population(8))?;
    /// let oracle = fast.clone().with_sort_algorithm(SortAlgorithm::DebFast);
    /// let budget = Budget::evaluations(200);
    /// assert_eq!(fast.run(&p, budget, 3, &mut NoopObserver)?, oracle.run(&p, budget, 3, &mut NoopObserver)?);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn with_sort_algorithm(mut self, algorithm: SortAlgorithm) -> Self {
        self.sort_algorithm = algorithm;
        self
    }

    /// The parameters.
    pub fn params(&self) -> &ValidNsga2Params {
        &self.params
    }

    /// The non-dominated sorting algorithm used.
    pub fn sort_algorithm(&self) -> SortAlgorithm {
        self.sort_algorithm
    }
}

impl loft_core::Optimizer for Nsga2 {
    fn name(&self) -> &str {
        "nsga2"
    }

    fn run(
        &self,
        problem: &dyn Problem,
        budget: Budget,
        seed: u64,
        observer: &mut dyn Observer,
    ) -> Result<Outcome, OptimizeError> {
        with_workspace(|workspace| {
            Run::new(self, problem, budget, workspace).and_then(|run| run.execute(seed, observer))
        })
    }
}

/// Everything one run needs: the problem's evaluator and shape, the budget,
/// and this thread's workspace.
struct Run<'a> {
    params: &'a ValidNsga2Params,
    evaluator: Evaluator<'a>,
    bounds: &'a Bounds,
    budget: Budget,
    generation_cap: Option<u64>,
    population: usize,
    dimension: usize,
    objectives: usize,
    max_offspring: usize,
    /// The powers of `η_c` and `η_m` the Deb operators need, once per run.
    crossover_index: DistributionIndex,
    mutation_index: DistributionIndex,
    workspace: &'a mut Workspace,
}

impl<'a> Run<'a> {
    fn new(
        nsga2: &'a Nsga2,
        problem: &'a dyn Problem,
        budget: Budget,
        workspace: &'a mut Workspace,
    ) -> Result<Self, OptimizeError> {
        let params = &nsga2.params;
        let evaluator = Evaluator::new(problem)?.with_policy(params.non_finite());
        let population = params.population();
        let generation_cap = match (budget.max_iterations, params.max_generations()) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        };
        if budget.max_evaluations.is_none() && generation_cap.is_none() {
            return Err(OptimizeError::UnboundedBudget {
                optimizer: "nsga2".to_string(),
            });
        }
        if let Some(given) = budget.max_evaluations {
            if given < population as u64 {
                return Err(OptimizeError::BudgetTooSmall {
                    optimizer: "nsga2".to_string(),
                    needed: population as u64,
                    given,
                });
            }
        }
        let (dimension, objectives) = (problem.dimension(), problem.objectives());
        let sort_algorithm = nsga2.sort_algorithm;
        if !sort_algorithm.supports(objectives) {
            return Err(OptimizeError::Problem(ProblemError::Unsupported {
                optimizer: "nsga2".to_string(),
                problem: problem.name().to_string(),
                reason: format!(
                    "the sorting algorithm {sort_algorithm:?} cannot sort {objectives} objectives"
                ),
            }));
        }
        workspace.prepare(params, dimension, objectives, sort_algorithm);
        Ok(Self {
            params,
            evaluator,
            bounds: problem.bounds(),
            budget,
            generation_cap,
            population,
            dimension,
            objectives,
            max_offspring: params.max_offspring(),
            crossover_index: DistributionIndex::new(params.crossover_eta()),
            mutation_index: DistributionIndex::new(params.mutation_eta()),
            workspace,
        })
    }

    fn execute(mut self, seed: u64, observer: &mut dyn Observer) -> Result<Outcome, OptimizeError> {
        let mut rng = rng_from_seed(seed);
        let (n, d) = (self.population, self.dimension);
        for i in 0..n {
            self.bounds.sample_into(
                &mut rng,
                &mut self.workspace.current.decisions[i * d..(i + 1) * d],
            );
            self.evaluate_row(i)?;
        }
        self.survive(n)?;
        let mut generations: u64 = 0;
        loop {
            if self.generation_cap.is_some_and(|cap| generations >= cap) {
                break;
            }
            let limit = match self.budget.remaining_evaluations(self.evaluator.counts()) {
                Some(0) => break,
                Some(remaining) => remaining.min(self.max_offspring as u64) as usize,
                None => self.max_offspring,
            };
            let made = match self.params.flavor() {
                Nsga2Flavor::Deb => self.deb_offspring(limit, &mut rng),
                Nsga2Flavor::Seshadri => self.seshadri_offspring(limit, &mut rng),
            };
            let children = made.min(limit);
            for c in 0..children {
                self.evaluate_row(n + c)?;
            }
            self.survive(n + children)?;
            generations += 1;
            observer.observe(&IterationView {
                iteration: generations,
                evaluations: self.evaluator.counts(),
                dimension: d,
                objectives: self.objectives,
                decisions: &self.workspace.current.decisions[..n * d],
                objective_values: &self.workspace.current.objective_values[..n * self.objectives],
                violations: &self.workspace.current.violations[..n],
            });
        }
        Ok(self.into_outcome(generations))
    }

    /// Evaluates row `row` of the current generation, straight into its
    /// objective row.
    fn evaluate_row(&mut self, row: usize) -> Result<(), OptimizeError> {
        let (d, m) = (self.dimension, self.objectives);
        let g = &mut self.workspace.current;
        let violation = self.evaluator.evaluate_to(
            &g.decisions[row * d..(row + 1) * d],
            &mut g.objective_values[row * m..(row + 1) * m],
        )?;
        // A sum of finite constraint values can overflow to +∞; it is the worst
        // violation either way, and the sort needs finite values.
        g.violations[row] = violation.min(f64::MAX);
        Ok(())
    }

    /// Keeps the best `Num` of the first `count` rows, moving them (best
    /// first, [LN14]) into rows `0..Num` with their ranks and crowding distances.
    fn survive(&mut self, count: usize) -> Result<(), OptimizeError> {
        let (n, d, m) = (self.population, self.dimension, self.objectives);
        let problem = self.evaluator.problem().name();
        let matrix = ObjectiveMatrix::new(&self.workspace.current.objective_values[..count * m], m)
            .map_err(|e| internal_error(problem, e))?;
        self.workspace
            .survival
            .select(matrix, &self.workspace.current.violations[..count], n)
            .map_err(|e| internal_error(problem, e))?;
        let ws = &mut *self.workspace;
        let (from, to, survival) = (&ws.current, &mut ws.next, &ws.survival);
        for (i, &s) in survival.selected().iter().enumerate() {
            copy_row(
                &mut to.decisions[i * d..(i + 1) * d],
                &from.decisions[s * d..(s + 1) * d],
            );
            copy_row(
                &mut to.objective_values[i * m..(i + 1) * m],
                &from.objective_values[s * m..(s + 1) * m],
            );
            to.violations[i] = from.violations[s];
            to.rank[i] = survival.rank(s);
            to.crowding[i] = survival.crowding(s);
        }
        std::mem::swap(&mut ws.current, &mut ws.next);
        Ok(())
    }

    /// Deb's `selection` + `mutation_pop` (spec §5.4): `Num` children in rows
    /// `Num..2·Num`; only the first `limit` are mutated (the rest will be
    /// discarded unevaluated). Returns `Num`.
    fn deb_offspring<R: Rng + ?Sized>(&mut self, limit: usize, rng: &mut R) -> usize {
        let (n, d, m) = (self.population, self.dimension, self.objectives);
        let (eta_c, p_c) = (&self.crossover_index, self.params.crossover_probability());
        let bounds = self.bounds;
        two_permutations(
            &mut self.workspace.scratch_a,
            &mut self.workspace.scratch_b,
            rng,
        );
        let (ranked, parents, children) = self.workspace.current.breeding_view(n, d, m);
        let mut state = (rng, children);
        for_each_deb_pair(
            &self.workspace.scratch_a,
            &self.workspace.scratch_b,
            &mut state,
            |(rng, _), a, b| deb_tournament(ranked, a, b, *rng),
            |(rng, children), pair, p1, p2| {
                let (c1, c2) = children[2 * pair * d..(2 * pair + 2) * d].split_at_mut(d);
                sbx_bounded_indexed(
                    &parents[p1 * d..(p1 + 1) * d],
                    &parents[p2 * d..(p2 + 1) * d],
                    bounds,
                    eta_c,
                    p_c,
                    c1,
                    c2,
                    *rng,
                );
            },
        );
        let (rng, children) = state;
        let (eta_m, p_m) = (
            &self.mutation_index,
            self.params.mutation_probability_for(d),
        );
        for child in children.chunks_exact_mut(d).take(limit) {
            polynomial_mutation_bounded_indexed(child, bounds, eta_m, p_m, rng);
        }
        n
    }

    /// Seshadri's `tournament_selection` + `genetic_operator` (spec §5.5):
    /// children in rows `Num..`, made slot by slot until the pool is used up or
    /// `limit` children exist. Returns the number made (at most `limit + 1`).
    fn seshadri_offspring<R: Rng + ?Sized>(&mut self, limit: usize, rng: &mut R) -> usize {
        let (n, d, m) = (self.population, self.dimension, self.objectives);
        let (eta_c, eta_m) = (self.params.crossover_eta(), self.params.mutation_eta());
        let p_c = self.params.crossover_probability();
        let bounds = self.bounds;
        let (ranked, parents, children) = self.workspace.current.breeding_view(n, d, m);
        let pool = &mut self.workspace.scratch_a;
        seshadri_tournament_selection(ranked, pool, &mut self.workspace.scratch_b, rng);
        let row = |i: usize| i * d..(i + 1) * d;
        let mut made = 0;
        for _ in 0..pool.len() {
            if made >= limit {
                break;
            }
            if rng.random::<f64>() < p_c {
                let first = pool[rng.random_range(0..pool.len())];
                let mut second = pool[rng.random_range(0..pool.len())];
                let mut redraws = 0;
                while redraws < SESHADRI_PARENT_REDRAWS
                    && parents[row(first)] == parents[row(second)]
                {
                    second = pool[rng.random_range(0..pool.len())];
                    redraws += 1;
                }
                let (c1, c2) = children[made * d..(made + 2) * d].split_at_mut(d);
                sbx_unbounded(
                    &parents[row(first)],
                    &parents[row(second)],
                    bounds,
                    eta_c,
                    c1,
                    c2,
                    rng,
                );
                made += 2;
            } else {
                let parent = pool[rng.random_range(0..pool.len())];
                let child = &mut children[row(made)];
                child.copy_from_slice(&parents[row(parent)]);
                polynomial_mutation_unscaled(child, bounds, eta_m, rng);
                made += 1;
            }
        }
        made
    }

    /// The result: a copy of the final parents (the buffers stay in the workspace).
    fn into_outcome(self, generations: u64) -> Outcome {
        let (n, d, m) = (self.population, self.dimension, self.objectives);
        let g = &self.workspace.current;
        let first_front_len = g.rank.iter().take_while(|&&r| r == 0).count();
        Outcome {
            population: Population::from_parts(
                d,
                m,
                g.decisions[..n * d].to_vec(),
                g.objective_values[..n * m].to_vec(),
                g.violations[..n].to_vec(),
            )
            .expect("the generation buffers are sized for the population"),
            first_front: (0..first_front_len).collect(),
            evaluations: self.evaluator.counts(),
            iterations: generations,
        }
    }
}

/// A sorting failure after the evaluator's checks: cannot happen for
/// evaluator-checked values; reported (never a panic) if it does.
fn internal_error(problem: &str, error: ParetoError) -> OptimizeError {
    OptimizeError::Evaluation(EvaluationError::Failed {
        problem: problem.to_string(),
        message: format!("nsga2 could not sort the evaluated population: {error}"),
    })
}
