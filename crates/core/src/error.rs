//! Typed errors shared by every crate of the workspace.

use thiserror::Error;

/// A problem definition that cannot be used: its bounds, its shape, or a
/// decision vector that does not fit it.
#[derive(Error, Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum ProblemError {
    /// The bounds have no variables.
    #[error("bounds must have at least one variable")]
    EmptyBounds,
    /// The lower and upper bound vectors have different lengths.
    #[error("lower bounds have {lower} entries but upper bounds have {upper}")]
    BoundsLengthMismatch {
        /// Length of the lower-bound vector.
        lower: usize,
        /// Length of the upper-bound vector.
        upper: usize,
    },
    /// A bound is NaN or infinite.
    #[error("bound of variable {index} is not finite (lower {lower}, upper {upper})")]
    NonFiniteBound {
        /// Variable index (0-based).
        index: usize,
        /// Its lower bound.
        lower: f64,
        /// Its upper bound.
        upper: f64,
    },
    /// A lower bound is greater than its upper bound.
    #[error("variable {index}: lower bound {lower} is greater than upper bound {upper}")]
    LowerAboveUpper {
        /// Variable index (0-based).
        index: usize,
        /// Its lower bound.
        lower: f64,
        /// Its upper bound.
        upper: f64,
    },
    /// The problem declares zero objectives.
    #[error("problem `{problem}` declares zero objectives; at least one is required")]
    NoObjectives {
        /// The problem's name.
        problem: String,
    },
    /// `dimension()` disagrees with the number of bounds.
    #[error("problem `{problem}` has dimension {dimension} but {bounds} bounds")]
    BoundsDimensionMismatch {
        /// The problem's name.
        problem: String,
        /// `Problem::dimension()`.
        dimension: usize,
        /// `Problem::bounds().len()`.
        bounds: usize,
    },
    /// A bound interval whose width `upper - lower` is not a finite number
    /// (e.g. `[-f64::MAX, f64::MAX]`): every operator that moves a point by a
    /// fraction of the width would produce infinities.
    #[error(
        "variable {index}: the width of [{lower}, {upper}] overflows (more than f64::MAX); rescale the variable"
    )]
    BoundsTooWide {
        /// Variable index (0-based).
        index: usize,
        /// Its lower bound.
        lower: f64,
        /// Its upper bound.
        upper: f64,
    },
    /// A problem whose shape changed after the optimizer read it (its
    /// `objectives()`, `constraints()` or `dimension()` must be constant).
    #[error("problem `{problem}` changed its {what} from {expected} to {got} during the run; a problem's shape must be constant")]
    ShapeChanged {
        /// The problem's name.
        problem: String,
        /// `"objective count"`, `"constraint count"` or `"dimension"`.
        what: &'static str,
        /// The value read when the run started.
        expected: usize,
        /// The value seen later.
        got: usize,
    },
    /// A decision vector of the wrong length.
    #[error("decision vector has {got} components but the problem has dimension {expected}")]
    DimensionMismatch {
        /// The problem's dimension.
        expected: usize,
        /// The length given.
        got: usize,
    },
    /// An optimizer needs more (or fewer) objectives than the problem has.
    /// (Also: an optimizer that cannot handle constraints, or a problem size
    /// it does not support.)
    #[error("optimizer `{optimizer}` cannot solve problem `{problem}`: {reason}")]
    Unsupported {
        /// The optimizer's name.
        optimizer: String,
        /// The problem's name.
        problem: String,
        /// Why.
        reason: String,
    },
}

/// An evaluation that failed.
#[derive(Error, Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum EvaluationError {
    /// An objective or constraint value is NaN or infinite.
    #[error("evaluation {evaluation} of `{problem}` returned non-finite {what} {index}: {value}")]
    NonFinite {
        /// The problem's name.
        problem: String,
        /// 1-based number of the evaluation (in the order the evaluator performed them).
        evaluation: u64,
        /// `"objective"` or `"constraint"`.
        what: &'static str,
        /// Index (0-based) of the offending objective or constraint.
        index: usize,
        /// The value itself.
        value: f64,
    },
    /// The decision vector does not fit the problem.
    #[error(transparent)]
    Problem(#[from] ProblemError),
    /// The budget's base evaluations are used up: the evaluator refuses
    /// the evaluation (it is not performed and not counted). A solver ends
    /// its iteration when it sees this; the [`Executor`](crate::Executor)
    /// then ends the run with
    /// [`Termination::EvaluationBudget`](crate::Termination::EvaluationBudget).
    #[error("the budget of {limit} base evaluations is used up")]
    BudgetExhausted {
        /// The budget's base evaluations.
        limit: u64,
    },
    /// The problem's `evaluate` panicked; the panic was caught at the
    /// evaluator so that the run ends with this error instead of unwinding
    /// through the optimizer (and the worker thread running it).
    #[error("evaluation {evaluation} of `{problem}` panicked: {message}")]
    Panicked {
        /// The problem's name.
        problem: String,
        /// 1-based number of the evaluation.
        evaluation: u64,
        /// The panic's message (its payload, if it was a string).
        message: String,
    },
    /// The problem's own failure, in its words.
    #[error("problem `{problem}` failed to evaluate: {message}")]
    Failed {
        /// The problem's name.
        problem: String,
        /// What went wrong.
        message: String,
    },
}

/// An optimizer run that could not be completed.
#[derive(Error, Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum OptimizeError {
    /// The problem is malformed or does not suit the optimizer.
    #[error(transparent)]
    Problem(#[from] ProblemError),
    /// An evaluation failed (e.g. a non-finite objective value).
    #[error(transparent)]
    Evaluation(#[from] EvaluationError),
    /// An optimizer built an inconsistent population.
    #[error(transparent)]
    Population(#[from] PopulationError),
    /// The budget cannot accommodate even the optimizer's initialisation.
    #[error(
        "budget of {given} evaluations is too small for `{optimizer}`: it needs at least {needed}"
    )]
    BudgetTooSmall {
        /// The optimizer's name.
        optimizer: String,
        /// The minimum number of evaluations.
        needed: u64,
        /// The budget given.
        given: u64,
    },
    /// The optimizer's own fixed schedule ends before the budget is reached,
    /// so the run could not perform what the budget asks for.
    #[error(
        "`{optimizer}` runs a fixed schedule of {schedule_evaluations} base evaluations in {schedule_iterations} iterations, \
         which ends before the budget ({requested}); {hint}"
    )]
    ScheduleTooShort {
        /// The optimizer's name.
        optimizer: String,
        /// Base evaluations of its schedule.
        schedule_evaluations: u64,
        /// Iterations of its schedule (after the initial population).
        schedule_iterations: u64,
        /// The budget, in words (e.g. `20000 evaluations`).
        requested: String,
        /// How to size the schedule for the budget (e.g. `MpioParams::for_budget`).
        hint: String,
    },
    /// The final population of a run cannot make an outcome (an optimizer's
    /// bug: a non-finite objective value or a bad violation).
    #[error("the run's final population is invalid: {reason}")]
    InvalidOutcome {
        /// What is wrong.
        reason: String,
    },
    /// The budget sets no limit but the optimizer needs one to stop.
    #[error("optimizer `{optimizer}` needs a budget with an evaluation or iteration limit")]
    UnboundedBudget {
        /// The optimizer's name.
        optimizer: String,
    },
}

/// Parts that do not make a [`Population`](crate::Population).
#[derive(thiserror::Error, Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum PopulationError {
    /// A row-major part whose length is not `candidates × width`.
    #[error("{part}: {len} values do not make {candidates} rows of {width}")]
    RaggedParts {
        /// Which part (`decisions`, `objective values` or `constraint values`).
        part: &'static str,
        /// Its length.
        len: usize,
        /// The number of candidates (the length of the violations).
        candidates: usize,
        /// The row width it should have.
        width: usize,
    },
}
