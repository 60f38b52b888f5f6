//! The NSGA-II generation loop (Deb et al. 2002, spec §5.1) as a
//! [`Solver`]: the initial population is iteration 0, every generation one
//! step.

use loft_core::{
    refused_as_none, row, row_mut, Bounds, Context, EvaluationError, Evaluator, LoftRng,
    NonFinitePolicy, OptimizeError, PopulationRef, Problem, ProblemError, Schedule, Solver, Step,
};
use loft_pareto::{ObjectiveMatrix, ParetoError, SortAlgorithm};
use rand::Rng;

use crate::error::Nsga2Error;
use crate::operators::{
    polynomial_mutation_bounded_indexed, polynomial_mutation_unscaled, sbx_bounded_indexed,
    sbx_unbounded, DistributionIndex,
};
use crate::params::{Nsga2Flavor, Nsga2Params, ValidNsga2Params};
use crate::selection::{
    deb_contests, deb_tournament, seshadri_tournament_selection, two_permutations, RankedPopulation,
};
use crate::survival::Survival;

/// How many times Seshadri's crossover re-draws the second parent while it is
/// identical to the first (the MATLAB loop is unbounded; spec §5.5 asks for a cap).
pub const SESHADRI_PARENT_REDRAWS: usize = 20;

/// NSGA-II, a [`Solver`] (name `"nsga2"`) and therefore an
/// [`Optimizer`](loft_core::Optimizer).
///
/// Iteration 0 evaluates `Num` uniform random individuals and ranks them;
/// every generation then makes children (Deb or Seshadri flavour, see
/// [`Nsga2Flavor`]), evaluates them, and keeps the best `Num` of parents ∪
/// children by constrained fronts and crowding distance. Every evaluation,
/// the initial population's included (\[A36\]), counts against the
/// [`Budget`](loft_core::Budget), which is exact: when the evaluator refuses
/// a child, the generation ends there and the children evaluated so far take
/// part in survival. NSGA-II runs until the budget stops it, or for
/// `max_generations` generations if its parameters set them.
///
/// ```
/// use loft_core::{Bounds, Budget, FnProblem, NoopObserver, Optimizer, Termination};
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
/// assert_eq!(outcome.termination, Termination::EvaluationBudget);
/// for &i in &outcome.first_front {
///     let x = outcome.population.decision(i)[0];
///     assert!((-0.05..=2.05).contains(&x));
/// }
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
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

impl Solver for Nsga2 {
    type State = Nsga2State;

    fn name(&self) -> &str {
        "nsga2"
    }

    fn non_finite_policy(&self) -> NonFinitePolicy {
        self.params.non_finite()
    }

    /// The initial population, `Num`.
    fn initial_evaluations(&self, _problem: &dyn Problem) -> u64 {
        self.params.population() as u64
    }

    /// `None` (the budget decides) unless the parameters set
    /// `max_generations`. The Seshadri flavour makes between `Spool` and
    /// `2·Spool` children a generation, so its schedule's evaluations are
    /// the fewest it can make (`Spool` per generation): a budget up to that
    /// is reached, whatever the draws.
    fn schedule(&self, _problem: &dyn Problem) -> Option<Schedule> {
        let generations = self.params.max_generations()?;
        let children = generations.saturating_mul(self.params.min_offspring() as u64);
        Some(Schedule {
            evaluations: children.saturating_add(self.params.population() as u64),
            iterations: generations,
            resize_hint: "raise `Nsga2Params::max_generations`, or set it to `None` so that \
                          the budget alone ends the run"
                .to_string(),
        })
    }

    fn check_problem(&self, problem: &dyn Problem) -> Result<(), OptimizeError> {
        let (algorithm, objectives) = (self.sort_algorithm, problem.objective_count());
        if algorithm.supports(objectives) {
            return Ok(());
        }
        Err(OptimizeError::Problem(ProblemError::Unsupported {
            optimizer: "nsga2".to_string(),
            problem: problem.name().to_string(),
            reason: format!(
                "the sorting algorithm {algorithm:?} cannot sort {objectives} objectives"
            ),
        }))
    }

    /// `Num` uniform random individuals, evaluated and ranked.
    fn init(&self, ctx: &mut Context<'_>) -> Result<Nsga2State, OptimizeError> {
        let problem = ctx.problem();
        let mut state = Nsga2State::new(&self.params, problem, self.sort_algorithm);
        let (n, d) = (state.population, state.dimension);
        for i in 0..n {
            let x = row_mut(&mut state.members.decisions, i, d);
            problem.bounds().sample_into(&mut ctx.rng, x);
            // The executor checked that the budget covers the initial population.
            state.evaluate(i, &mut ctx.evaluator)?;
        }
        state.survive(n)?;
        Ok(state)
    }

    /// One generation: children, their evaluation (until the budget refuses
    /// one), survival. All the children are made first, as in the reference
    /// codes; those the budget refuses are never evaluated and take no part
    /// in survival, and the draws spent on them come after the run's last
    /// evaluation, so they change nothing (\[LN5\]).
    fn step(&self, state: &mut Nsga2State, ctx: &mut Context<'_>) -> Result<Step, OptimizeError> {
        let bounds = ctx.problem().bounds();
        let made = match self.params.flavor() {
            Nsga2Flavor::Deb => self.deb_children(state, bounds, &mut ctx.rng),
            Nsga2Flavor::Seshadri { .. } => self.seshadri_children(state, bounds, &mut ctx.rng),
        };
        let n = state.population;
        let mut evaluated = 0;
        while evaluated < made {
            let result = state.evaluate(n + evaluated, &mut ctx.evaluator);
            if refused_as_none(result)?.is_none() {
                break;
            }
            evaluated += 1;
        }
        state.survive(n + evaluated)?;
        state.generations += 1;
        let finished = self
            .params
            .max_generations()
            .is_some_and(|cap| state.generations >= cap);
        Ok(if finished {
            Step::Finished
        } else {
            Step::Continue
        })
    }

    fn population<'s>(&self, state: &'s Nsga2State) -> PopulationRef<'s> {
        let (n, m) = (state.population, &state.members);
        PopulationRef {
            dimension: state.dimension,
            objective_count: state.objective_count,
            constraint_count: state.constraint_count,
            decisions: &m.decisions[..n * state.dimension],
            objective_values: &m.objective_values[..n * state.objective_count],
            constraint_values: &m.constraint_values[..n * state.constraint_count],
            violations: &m.violations[..n],
        }
    }
}

/// Breeding: the two flavours' mating selection and variation.
impl Nsga2 {
    /// Deb's `selection` + `mutation_pop` (spec §5.4, \[LN3\]): per parent
    /// pair two tournaments, then bounded SBX into the pair's two children;
    /// then the bounded mutation of every child. Returns `Num`.
    fn deb_children(&self, state: &mut Nsga2State, bounds: &Bounds, rng: &mut LoftRng) -> usize {
        let (n, d) = (state.population, state.dimension);
        let eta_c = DistributionIndex::new(self.params.crossover_eta());
        let eta_m = DistributionIndex::new(self.params.mutation_eta());
        let p_c = self.params.crossover_probability();
        let p_m = self.params.mutation_probability_for(d);
        let Breeding {
            ranked,
            parents,
            children,
            scratch: [a1, a2],
        } = state.breeding();
        two_permutations(a1, a2, rng);
        let children = &mut children[..n * d];
        for (pair, [(a, b), (c, e)]) in deb_contests(a1, a2).enumerate() {
            let p1 = deb_tournament(ranked, a, b, rng);
            let p2 = deb_tournament(ranked, c, e, rng);
            let (c1, c2) = children[2 * pair * d..(2 * pair + 2) * d].split_at_mut(d);
            let (p1, p2) = (row(parents, p1, d), row(parents, p2, d));
            sbx_bounded_indexed(p1, p2, bounds, &eta_c, p_c, c1, c2, rng);
        }
        for child in children.chunks_exact_mut(d) {
            polynomial_mutation_bounded_indexed(child, bounds, &eta_m, p_m, rng);
        }
        n
    }

    /// Seshadri's `tournament_selection` + `genetic_operator` (spec §5.5,
    /// \[LN8\]): the mating pool, then per pool slot either two children by
    /// unbounded SBX of two pool members or one by unscaled mutation of one.
    /// Returns the number of children made (`Spool..=2·Spool`).
    fn seshadri_children(
        &self,
        state: &mut Nsga2State,
        bounds: &Bounds,
        rng: &mut LoftRng,
    ) -> usize {
        let d = state.dimension;
        let (eta_c, eta_m) = (self.params.crossover_eta(), self.params.mutation_eta());
        let p_c = self.params.crossover_probability();
        let Breeding {
            ranked,
            parents,
            children,
            scratch: [pool, candidates],
        } = state.breeding();
        seshadri_tournament_selection(ranked, pool, candidates, rng);
        let mut made = 0;
        for _ in 0..pool.len() {
            if rng.random::<f64>() < p_c {
                let first = pool[rng.random_range(0..pool.len())];
                let mut second = pool[rng.random_range(0..pool.len())];
                let mut redraws = 0;
                while redraws < SESHADRI_PARENT_REDRAWS
                    && row(parents, first, d) == row(parents, second, d)
                {
                    second = pool[rng.random_range(0..pool.len())];
                    redraws += 1;
                }
                let (c1, c2) = children[made * d..(made + 2) * d].split_at_mut(d);
                let (p1, p2) = (row(parents, first, d), row(parents, second, d));
                sbx_unbounded(p1, p2, bounds, eta_c, c1, c2, rng);
                made += 2;
            } else {
                let parent = pool[rng.random_range(0..pool.len())];
                let child = row_mut(children, made, d);
                child.copy_from_slice(row(parents, parent, d));
                polynomial_mutation_unscaled(child, bounds, eta_m, rng);
                made += 1;
            }
        }
        made
    }
}

/// Members stored row-major: decisions, objective values, constraint values
/// `g_k` and total violations.
#[derive(Debug, Clone)]
struct Members {
    decisions: Vec<f64>,
    objective_values: Vec<f64>,
    constraint_values: Vec<f64>,
    violations: Vec<f64>,
}

impl Members {
    /// `rows` zeroed rows (every row is written before it is read).
    fn new(rows: usize, dimension: usize, objectives: usize, constraints: usize) -> Self {
        Self {
            decisions: vec![0.0; rows * dimension],
            objective_values: vec![0.0; rows * objectives],
            constraint_values: vec![0.0; rows * constraints],
            violations: vec![0.0; rows],
        }
    }
}

/// The state of an NSGA-II run between generations (see [`Solver::State`]):
/// the generation's buffers, allocated once per run. It is seen through
/// [`Solver::population`]: the `Num` parents, best first, each with its
/// decisions, objective values, constraint values `g_k` and total violation.
///
/// ```
/// use loft_core::{Bounds, Budget, FnProblemWithConstraints, Optimizer, RecordingObserver};
/// use loft_nsga2::{Nsga2, Nsga2Params};
///
/// // Minimise (x, y) subject to x + y >= 1, that is g = 1 - x - y <= 0.
/// let problem = FnProblemWithConstraints::new("half-plane", Bounds::unit(2)?, 2, 1, |x, f, g| {
///     f.copy_from_slice(x);
///     g[0] = 1.0 - x[0] - x[1];
/// })?;
/// let mut observer = RecordingObserver::default();
/// let nsga2 = Nsga2::new(Nsga2Params::new().population(10))?;
/// nsga2.run(&problem, Budget::iterations(3), 7, &mut observer)?;
/// // Iterations 0 (the initial population) to 3, each member with its g_k.
/// assert_eq!(observer.records.len(), 4);
/// let initial = &observer.records[0].population;
/// for i in 0..initial.len() {
///     let x = initial.decision(i);
///     assert_eq!(initial.constraints(i), &[1.0 - x[0] - x[1]]);
/// }
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone)]
pub struct Nsga2State {
    population: usize,
    dimension: usize,
    objective_count: usize,
    constraint_count: usize,
    /// The parents in rows `0..Num`, best first (\[LN14\]); the children of
    /// the generation being made in the rows after them.
    members: Members,
    /// Where survival writes the next parents (then swapped with `members`,
    /// so it has as many rows).
    next: Members,
    /// Front rank (0 = first) and crowding distance of each parent, as
    /// survival computed them on parents ∪ children (\[LN6\]).
    rank: Vec<usize>,
    crowding: Vec<f64>,
    survival: Survival,
    /// Deb: the two permutations of `tourselect.c`; Seshadri: the mating
    /// pool and one tournament's candidates.
    scratch: [Vec<usize>; 2],
    /// Generations completed.
    generations: u64,
}

impl Nsga2State {
    fn new(params: &ValidNsga2Params, problem: &dyn Problem, algorithm: SortAlgorithm) -> Self {
        let n = params.population();
        let (d, m, k) = (
            problem.dimension(),
            problem.objective_count(),
            problem.constraint_count(),
        );
        let scratch = match params.flavor() {
            Nsga2Flavor::Deb => [vec![0; n], vec![0; n]],
            Nsga2Flavor::Seshadri { .. } => [
                vec![0; params.mating_pool()],
                vec![0; params.tournament_size()],
            ],
        };
        Self {
            population: n,
            dimension: d,
            objective_count: m,
            constraint_count: k,
            members: Members::new(n + params.max_offspring(), d, m, k),
            next: Members::new(n + params.max_offspring(), d, m, k),
            rank: vec![0; n],
            crowding: vec![0.0; n],
            survival: Survival::new(algorithm),
            scratch,
            generations: 0,
        }
    }

    /// What breeding reads and writes, borrowed at once.
    fn breeding(&mut self) -> Breeding<'_> {
        let (n, d, m) = (self.population, self.dimension, self.objective_count);
        let (parents, children) = self.members.decisions.split_at_mut(n * d);
        Breeding {
            ranked: RankedPopulation {
                objectives: m,
                objective_values: &self.members.objective_values[..n * m],
                violations: &self.members.violations[..n],
                rank: &self.rank,
                crowding: &self.crowding,
            },
            parents,
            children,
            scratch: &mut self.scratch,
        }
    }

    /// Evaluates member `i` into its rows; returns its violation.
    fn evaluate(
        &mut self,
        i: usize,
        evaluator: &mut Evaluator<'_>,
    ) -> Result<f64, EvaluationError> {
        let m = &mut self.members;
        let violation = evaluator.evaluate(
            row(&m.decisions, i, self.dimension),
            row_mut(&mut m.objective_values, i, self.objective_count),
            row_mut(&mut m.constraint_values, i, self.constraint_count),
        )?;
        // A sum of finite constraint values can overflow to +∞; it is the
        // worst violation either way, and the sort needs finite values.
        m.violations[i] = violation.min(f64::MAX);
        Ok(m.violations[i])
    }

    /// Keeps the best `Num` of the first `count` members, moving them (best
    /// first, \[LN14\]) into rows `0..Num` with their ranks and crowding
    /// distances.
    fn survive(&mut self, count: usize) -> Result<(), OptimizeError> {
        let (d, m, k) = (self.dimension, self.objective_count, self.constraint_count);
        let (from, to) = (&self.members, &mut self.next);
        let matrix =
            ObjectiveMatrix::new(&from.objective_values[..count * m], m).map_err(sort_failure)?;
        let survival = &mut self.survival;
        survival
            .select(matrix, &from.violations[..count], self.population)
            .map_err(sort_failure)?;
        for (i, &s) in survival.selected().iter().enumerate() {
            for (to, from, width) in [
                (&mut to.decisions, &from.decisions, d),
                (&mut to.objective_values, &from.objective_values, m),
                (&mut to.constraint_values, &from.constraint_values, k),
            ] {
                row_mut(to, i, width).copy_from_slice(row(from, s, width));
            }
            to.violations[i] = from.violations[s];
            self.rank[i] = survival.rank(s);
            self.crowding[i] = survival.crowding(s);
        }
        std::mem::swap(&mut self.members, &mut self.next);
        Ok(())
    }
}

/// The parts of an [`Nsga2State`] that breeding uses.
struct Breeding<'a> {
    /// The parents as mating selection reads them.
    ranked: RankedPopulation<'a>,
    /// The parents' decisions (rows `0..Num`).
    parents: &'a [f64],
    /// The decision rows after the parents, where the children are made.
    children: &'a mut [f64],
    /// As [`Nsga2State::scratch`].
    scratch: &'a mut [Vec<usize>; 2],
}

/// A sorting failure: impossible for values that came out of the evaluator
/// (finite objectives, finite violations `>= 0`), so an optimizer's bug, and
/// reported as such rather than as a panic.
fn sort_failure(error: ParetoError) -> OptimizeError {
    OptimizeError::InvalidOutcome {
        reason: format!("nsga2 could not sort its evaluated members: {error}"),
    }
}
