//! The one run loop of loft: [`Executor`] drives any [`Solver`], and the
//! [`Optimizer`] trait object-safely wraps it.

use std::time::Instant;

use crate::budget::Budget;
use crate::error::{EvaluationError, OptimizeError};
use crate::evaluator::Evaluator;
use crate::observer::{Control, IterationView, Observer};
use crate::outcome::{Outcome, Termination};
use crate::problem::Problem;
use crate::seeding::rng_from_seed;
use crate::solver::{Context, Solver, Step};

/// Runs a [`Solver`] on a problem under a [`Budget`], from a seed:
///
/// ```text
/// check the problem and the budget (initial population, fixed schedule)
/// state = init()                      iteration 0; observers see it
/// loop:
///     stop if: evaluations used up, iterations done, time passed, an observer said stop
///     step(state)                     iteration += 1; observers see it
///     stop if the solver's schedule is complete
/// outcome = the population of `state`, its constrained first front, the counts, why it ended
/// ```
///
/// A run is a pure function of `(solver, problem, budget without its time
/// limit, seed)`: the solver's only source of randomness is the context's
/// generator, seeded with [`rng_from_seed`].
///
/// ```
/// use loft_core::{Bounds, Budget, Executor, FnProblem, NoopObserver, Solver, Termination};
/// # use loft_core::{Context, OptimizeError, Population, PopulationRef, Step};
/// # struct Grid;
/// # impl Solver for Grid {
/// #     type State = Population;
/// #     fn name(&self) -> &str { "grid" }
/// #     fn init(&self, ctx: &mut Context<'_>) -> Result<Population, OptimizeError> {
/// #         let mut p = Population::new(1, 2, 0);
/// #         let mut f = [0.0; 2];
/// #         let cv = ctx.evaluator.evaluate(&[0.0], &mut f, &mut [])?;
/// #         p.push(&[0.0], &f, &[], cv);
/// #         Ok(p)
/// #     }
/// #     fn step(&self, p: &mut Population, ctx: &mut Context<'_>) -> Result<Step, OptimizeError> {
/// #         let x = [p.len() as f64 / 10.0];
/// #         let mut f = [0.0; 2];
/// #         let cv = ctx.evaluator.evaluate(&x, &mut f, &mut [])?;
/// #         p.push(&x, &f, &[], cv);
/// #         Ok(Step::Continue)
/// #     }
/// #     fn population<'s>(&self, p: &'s Population) -> PopulationRef<'s> { PopulationRef::of(p) }
/// # }
/// let p = FnProblem::new("p", Bounds::unit(1)?, 2, |x, f| { f[0] = x[0]; f[1] = 1.0 - x[0]; })?;
/// let out = Executor::new(&Grid, &p, Budget::iterations(4), 1).run(&mut NoopObserver)?;
/// assert_eq!((out.iterations, out.evaluations.base), (4, 5));
/// assert_eq!(out.termination, Termination::IterationBudget);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub struct Executor<'a, S: ?Sized> {
    solver: &'a S,
    problem: &'a dyn Problem,
    budget: Budget,
    seed: u64,
}

impl<'a, S: Solver + ?Sized> Executor<'a, S> {
    /// A run of `solver` on `problem` within `budget` from `seed`.
    pub fn new(solver: &'a S, problem: &'a dyn Problem, budget: Budget, seed: u64) -> Self {
        Self {
            solver,
            problem,
            budget,
            seed,
        }
    }

    /// Runs to the end, reporting to `observer` (which may stop the run).
    ///
    /// # Errors
    /// [`OptimizeError::Problem`] for a malformed or unsupported problem;
    /// [`OptimizeError::BudgetTooSmall`], [`OptimizeError::ScheduleTooShort`]
    /// and [`OptimizeError::UnboundedBudget`] for a budget the solver cannot
    /// honour exactly (checked before anything is evaluated);
    /// [`OptimizeError::Evaluation`] for a failed evaluation; the solver's
    /// own errors.
    pub fn run(self, observer: &mut dyn Observer) -> Result<Outcome, OptimizeError> {
        self.run_to_state(observer).map(|(outcome, _)| outcome)
    }

    /// [`run`](Self::run), also returning the solver's final state (e.g. an
    /// MPIO's archive, PIO's elitist best).
    ///
    /// # Errors
    /// As [`run`](Self::run).
    pub fn run_to_state(
        self,
        observer: &mut dyn Observer,
    ) -> Result<(Outcome, S::State), OptimizeError> {
        let started = Instant::now();
        let (solver, problem, budget) = (self.solver, self.problem, self.budget);
        let evaluator = Evaluator::new(problem)?
            .with_policy(solver.non_finite_policy())
            .with_budget(budget.max_evaluations);
        solver.check_problem(problem)?;
        let schedule = solver.schedule(problem);
        check_budget(solver, problem, &budget, schedule.as_ref())?;
        let mut ctx = Context::new(evaluator, rng_from_seed(self.seed), budget);
        // The budget covers the initial population (checked above), so a
        // refusal here is an error of the solver's `initial_evaluations`.
        let mut state = solver.init(&mut ctx)?;
        let mut iteration = 0u64;
        let mut stop = observe(observer, solver, &state, 0, &ctx);
        let termination = loop {
            if stop {
                break Termination::Observer;
            }
            if ctx.evaluator.is_exhausted() {
                break Termination::EvaluationBudget;
            }
            if budget.iterations_reached(iteration) {
                break Termination::IterationBudget;
            }
            if schedule.as_ref().is_some_and(|s| iteration >= s.iterations) {
                break Termination::ScheduleComplete;
            }
            if budget
                .max_time
                .is_some_and(|limit| started.elapsed() >= limit)
            {
                break Termination::TimeLimit;
            }
            let step = match solver.step(&mut state, &mut ctx) {
                Ok(step) => step,
                // The solver let the refusal through: the iteration ends with
                // the population as it stands.
                Err(OptimizeError::Evaluation(EvaluationError::BudgetExhausted { .. })) => {
                    Step::Continue
                }
                Err(e) => return Err(e),
            };
            iteration += 1;
            stop = observe(observer, solver, &state, iteration, &ctx);
            if step == Step::Finished {
                break if stop {
                    Termination::Observer
                } else if ctx.evaluator.is_exhausted() {
                    Termination::EvaluationBudget
                } else if budget.iterations_reached(iteration) {
                    Termination::IterationBudget
                } else {
                    Termination::ScheduleComplete
                };
            }
        };
        let population = solver
            .population(&state)
            .try_to_population()
            .map_err(OptimizeError::Population)?;
        let outcome =
            Outcome::from_population(population, ctx.evaluator.counts(), iteration, termination)?;
        Ok((outcome, state))
    }
}

/// Shows the state to the observer; whether it asks to stop.
fn observe<S: Solver + ?Sized>(
    observer: &mut dyn Observer,
    solver: &S,
    state: &S::State,
    iteration: u64,
    ctx: &Context<'_>,
) -> bool {
    let view = IterationView {
        iteration,
        evaluations: ctx.evaluator.counts(),
        population: solver.population(state),
    };
    observer.observe(&view) == Control::Stop
}

/// The budget checks of a run, before anything is evaluated.
fn check_budget<S: Solver + ?Sized>(
    solver: &S,
    problem: &dyn Problem,
    budget: &Budget,
    schedule: Option<&crate::solver::Schedule>,
) -> Result<(), OptimizeError> {
    let needed = solver.initial_evaluations(problem);
    if let Some(given) = budget.max_evaluations {
        if given < needed {
            return Err(OptimizeError::BudgetTooSmall {
                optimizer: solver.name().to_string(),
                needed,
                given,
            });
        }
    }
    let Some(schedule) = schedule else {
        return if budget.max_evaluations.is_none() && budget.max_iterations.is_none() {
            // A time limit alone is fine for an open-ended solver; nothing at all is not.
            match budget.max_time {
                Some(_) => Ok(()),
                None => Err(OptimizeError::UnboundedBudget {
                    optimizer: solver.name().to_string(),
                }),
            }
        } else {
            Ok(())
        };
    };
    // A fixed schedule must reach one of the budget's count limits, or the
    // run would silently do less than the budget says.
    let reaches = budget
        .max_evaluations
        .is_some_and(|n| schedule.evaluations >= n)
        || budget
            .max_iterations
            .is_some_and(|k| schedule.iterations >= k);
    let has_count_limit = budget.max_evaluations.is_some() || budget.max_iterations.is_some();
    if has_count_limit && !reaches {
        let requested = match (budget.max_evaluations, budget.max_iterations) {
            (Some(n), Some(k)) => format!("{n} evaluations or {k} iterations"),
            (Some(n), None) => format!("{n} evaluations"),
            (None, Some(k)) => format!("{k} iterations"),
            (None, None) => unreachable!("has_count_limit"),
        };
        return Err(OptimizeError::ScheduleTooShort {
            optimizer: solver.name().to_string(),
            schedule_evaluations: schedule.evaluations,
            schedule_iterations: schedule.iterations,
            requested,
            hint: schedule.resize_hint.clone(),
        });
    }
    Ok(())
}

/// A population-based multi-objective optimizer, as the harness and the UAV
/// simulator use it: object safe, so they can hold a `Box<dyn Optimizer>`
/// and fly with any `&dyn Optimizer`. Every [`Solver`] is one (a blanket
/// implementation runs it through the [`Executor`]); implement `Solver`, not
/// this trait, for a new optimizer.
///
/// A run is a pure function of `(problem, budget, seed)`: the same inputs
/// give the same [`Outcome`], bit for bit, on any machine and for any
/// thread count.
pub trait Optimizer: Send + Sync {
    /// A short name, used in reports (`hmpio`, `mpio`, `nsga2`, ...).
    fn name(&self) -> &str;

    /// Minimises `problem` within `budget`, deterministically from `seed`,
    /// reporting to `observer`.
    ///
    /// # Errors
    /// As [`Executor::run`].
    fn run(
        &self,
        problem: &dyn Problem,
        budget: Budget,
        seed: u64,
        observer: &mut dyn Observer,
    ) -> Result<Outcome, OptimizeError>;
}

impl<S: Solver> Optimizer for S {
    fn name(&self) -> &str {
        Solver::name(self)
    }

    fn run(
        &self,
        problem: &dyn Problem,
        budget: Budget,
        seed: u64,
        observer: &mut dyn Observer,
    ) -> Result<Outcome, OptimizeError> {
        Executor::new(self, problem, budget, seed).run(observer)
    }
}
