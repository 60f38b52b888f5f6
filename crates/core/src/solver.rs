//! The [`Solver`] trait: an optimizer as an initial step and a per-iteration
//! step over its own state, driven by the [`Executor`](crate::Executor).

use crate::budget::Budget;
use crate::error::{EvaluationError, OptimizeError};
use crate::evaluator::{Evaluator, NonFinitePolicy};
use crate::problem::Problem;
use crate::seeding::LoftRng;

/// What a solver's step says about its own schedule.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Step {
    /// More iterations may follow.
    Continue,
    /// The solver's own schedule is complete (e.g. an MPIO's `Nc_max`): the
    /// run ends with [`Termination::ScheduleComplete`](crate::Termination::ScheduleComplete).
    Finished,
}

/// A fixed schedule of an optimizer: how much it evaluates when nothing
/// stops it earlier. The [`Executor`](crate::Executor) uses it to refuse a
/// budget the schedule would end before.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Schedule {
    /// Base evaluations of the whole schedule.
    pub evaluations: u64,
    /// Iterations after the initial population.
    pub iterations: u64,
    /// How to size the schedule for another budget, for the error message
    /// (e.g. ``"size it with `MpioParams::for_budget(evaluations, final_population)`"``).
    pub resize_hint: String,
}

/// What a solver works with during a run: the [`Evaluator`] (which counts
/// evaluations and refuses those beyond the budget) and the run's random
/// generator, seeded by the run's seed. The fields are public so that a
/// solver can borrow both at once (e.g. a re-creation closure that samples
/// with `rng` and evaluates with `evaluator`).
pub struct Context<'p> {
    /// The problem's evaluator, limited to the budget's base evaluations.
    pub evaluator: Evaluator<'p>,
    /// The run's generator ([`rng_from_seed`](crate::rng_from_seed) of its seed).
    pub rng: LoftRng,
    budget: Budget,
}

impl<'p> Context<'p> {
    /// The context of one run.
    pub(crate) fn new(evaluator: Evaluator<'p>, rng: LoftRng, budget: Budget) -> Self {
        Self {
            evaluator,
            rng,
            budget,
        }
    }

    /// The problem.
    pub fn problem(&self) -> &'p dyn Problem {
        self.evaluator.problem()
    }

    /// The run's budget (enforced by the executor and the evaluator; a
    /// solver reads it only to size its work, e.g. a batch).
    pub fn budget(&self) -> &Budget {
        &self.budget
    }
}

/// A population-based optimizer written as a state machine: [`init`]
/// creates and evaluates the initial population (iteration 0), [`step`]
/// performs one iteration. The [`Executor`](crate::Executor) owns everything
/// else — budget enforcement, iteration counting, observers, the time limit,
/// the termination reason and the [`Outcome`](crate::Outcome) with its
/// constrained first front — so that every optimizer means the same by a
/// budget. Every `Solver` is an [`Optimizer`](crate::Optimizer).
///
/// **Budgets inside a step.** When the budget's evaluations are used up, the
/// evaluator refuses with [`EvaluationError::BudgetExhausted`]. A solver
/// either ends its iteration there, leaving a consistent population (what
/// NSGA-II and the MPIOs do: the candidates evaluated so far take part in
/// survival), and returns `Ok`; or propagates the error with `?`, and the
/// run ends with the population [`population`] shows at that moment.
///
/// [`init`]: Solver::init
/// [`step`]: Solver::step
/// [`population`]: Solver::population
///
/// ```
/// use loft_core::*;
///
/// /// Random search in batches of ten: the simplest honest solver.
/// struct RandomSearch;
///
/// impl Solver for RandomSearch {
///     type State = Population;
///     fn name(&self) -> &str { "random-search" }
///     fn init(&self, ctx: &mut Context<'_>) -> Result<Population, OptimizeError> {
///         let p = ctx.problem();
///         let mut population = Population::new(p.dimension(), p.objective_count(), p.constraint_count());
///         self.step(&mut population, ctx)?;
///         Ok(population)
///     }
///     fn step(&self, population: &mut Population, ctx: &mut Context<'_>) -> Result<Step, OptimizeError> {
///         let p = ctx.problem();
///         let (mut x, mut f, mut g) = (vec![0.0; p.dimension()], vec![0.0; p.objective_count()], vec![0.0; p.constraint_count()]);
///         for _ in 0..10 {
///             p.bounds().sample_into(&mut ctx.rng, &mut x);
///             let cv = ctx.evaluator.evaluate(&x, &mut f, &mut g)?; // BudgetExhausted ends the run
///             population.push(&x, &f, &g, cv);
///         }
///         Ok(Step::Continue)
///     }
///     fn population<'s>(&self, population: &'s Population) -> PopulationRef<'s> {
///         PopulationRef::of(population)
///     }
/// }
///
/// let p = FnProblem::new("p", Bounds::unit(1)?, 2, |x, f| { f[0] = x[0]; f[1] = 1.0 - x[0]; })?;
/// let out = RandomSearch.run(&p, Budget::evaluations(25), 7, &mut NoopObserver)?;
/// assert_eq!(out.evaluations.base, 25);
/// assert_eq!(out.population.len(), 25);
/// assert_eq!(out.first_front.len(), 25); // f0 + f1 = 1: nobody dominates
/// assert_eq!(out.termination, Termination::EvaluationBudget);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub trait Solver: Send + Sync {
    /// The solver's state between iterations: its population and every
    /// buffer it reuses from one iteration to the next.
    type State;

    /// A short name, used in reports and errors (`hmpio`, `mpio`, `nsga2`, ...).
    fn name(&self) -> &str;

    /// The evaluator's policy for non-finite values (default: an error).
    fn non_finite_policy(&self) -> NonFinitePolicy {
        NonFinitePolicy::Error
    }

    /// Base evaluations of the initial population on `problem`: a budget
    /// below it is [`OptimizeError::BudgetTooSmall`] (default 1).
    fn initial_evaluations(&self, problem: &dyn Problem) -> u64 {
        let _ = problem;
        1
    }

    /// The solver's fixed schedule on `problem`, if it has one (default
    /// `None`: it runs until the budget stops it).
    fn schedule(&self, problem: &dyn Problem) -> Option<Schedule> {
        let _ = problem;
        None
    }

    /// Checks that the solver can solve `problem` (e.g. its number of
    /// objectives), before anything is evaluated (default: yes).
    ///
    /// # Errors
    /// [`OptimizeError::Problem`] with
    /// [`ProblemError::Unsupported`](crate::ProblemError::Unsupported).
    fn check_problem(&self, problem: &dyn Problem) -> Result<(), OptimizeError> {
        let _ = problem;
        Ok(())
    }

    /// Creates and evaluates the initial population (iteration 0).
    ///
    /// # Errors
    /// Evaluation errors; [`OptimizeError`] for anything else that stops the run.
    fn init(&self, ctx: &mut Context<'_>) -> Result<Self::State, OptimizeError>;

    /// One iteration (a generation, a pigeon round).
    ///
    /// # Errors
    /// As [`init`](Self::init).
    fn step(&self, state: &mut Self::State, ctx: &mut Context<'_>) -> Result<Step, OptimizeError>;

    /// The current population of `state`: what the observers see and what the
    /// outcome holds when the run ends.
    fn population<'s>(&self, state: &'s Self::State) -> crate::PopulationRef<'s>;
}

/// Whether an evaluation result is the budget's refusal, for a solver that
/// ends its iteration there: `Ok(None)` for a refusal, `Ok(Some(v))` for a
/// violation `v`, other errors unchanged.
///
/// ```
/// use loft_core::{refused_as_none, EvaluationError};
/// assert_eq!(refused_as_none(Ok(0.5)), Ok(Some(0.5)));
/// assert_eq!(refused_as_none(Err(EvaluationError::BudgetExhausted { limit: 9 })), Ok(None));
/// ```
///
/// # Errors
/// Every error but [`EvaluationError::BudgetExhausted`].
pub fn refused_as_none(
    result: Result<f64, EvaluationError>,
) -> Result<Option<f64>, EvaluationError> {
    match result {
        Ok(v) => Ok(Some(v)),
        Err(EvaluationError::BudgetExhausted { .. }) => Ok(None),
        Err(e) => Err(e),
    }
}
