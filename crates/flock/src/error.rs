//! Typed errors of loft-flock.

use std::fmt;
use std::io;
use std::path::PathBuf;

use loft_core::{OptimizeError, ProblemError};
use thiserror::Error;

/// A scenario that cannot be flown, naming the offending field and value.
///
/// Field names are the TOML paths (`simulation.ts`, `uavs[2].x`, with 0-based list
/// indices).
#[derive(Error, Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum ScenarioError {
    /// The file could not be read.
    #[error("cannot read scenario file `{path}`: {message}")]
    Io {
        /// The path given.
        path: PathBuf,
        /// The operating system's message.
        message: String,
    },
    /// Not valid TOML, a value of the wrong type, or an unknown field, at a
    /// place in the text.
    #[error("line {line}, column {column}: {message}")]
    Syntax {
        /// 1-based line of the offending text.
        line: usize,
        /// 1-based column (in characters).
        column: usize,
        /// The TOML parser's message, on one line, control characters escaped.
        message: String,
    },
    /// TOML that cannot be read or written, without a place in the text.
    #[error("invalid scenario: {message}")]
    Parse {
        /// The TOML library's message.
        message: String,
    },
    /// A NaN or infinite value.
    #[error("{field} = {} is not a finite number", num(.value))]
    NotFinite {
        /// The field.
        field: String,
        /// Its value.
        value: f64,
    },
    /// A value that must be strictly positive.
    #[error("{field} = {} must be positive", num(.value))]
    NotPositive {
        /// The field.
        field: String,
        /// Its value.
        value: f64,
    },
    /// A value that must not be negative.
    #[error("{field} = {} must not be negative", num(.value))]
    Negative {
        /// The field.
        field: String,
        /// Its value.
        value: f64,
    },
    /// A value outside its allowed interval.
    #[error("{field} = {} is outside the allowed range [{}, {}]", num(.value), num(.min), num(.max))]
    OutOfRange {
        /// The field.
        field: String,
        /// Its value.
        value: f64,
        /// Smallest allowed value.
        min: f64,
        /// Largest allowed value.
        max: f64,
    },
    /// A lower bound above its upper bound.
    #[error("{lower_field} = {} is greater than {upper_field} = {}", num(.lower), num(.upper))]
    InvertedRange {
        /// The lower bound's field.
        lower_field: String,
        /// Its value.
        lower: f64,
        /// The upper bound's field.
        upper_field: String,
        /// Its value.
        upper: f64,
    },
    /// The integration sub-step does not divide the sampling period.
    #[error("simulation.sub_step = {} does not divide simulation.ts = {} into a whole number of sub-steps", num(.sub_step), num(.ts))]
    SubStepDoesNotDivide {
        /// `simulation.ts`.
        ts: f64,
        /// `simulation.sub_step`.
        sub_step: f64,
    },
    /// A count beyond what the simulator accepts.
    #[error("{field} = {} is too large (at most {})", num(.value), num(.max))]
    TooLarge {
        /// The field (or derived quantity).
        field: String,
        /// Its value.
        value: f64,
        /// The limit.
        max: f64,
    },
    /// The UAV list is empty.
    #[error("uavs is empty: a scenario needs at least one UAV")]
    NoUavs,
    /// Two UAVs start at the same horizontal position.
    #[error("uavs[{first}] and uavs[{second}] start at the same horizontal position ({}, {})", num(.x), num(.y))]
    CoincidentUavs {
        /// The first UAV (0-based).
        first: usize,
        /// The second UAV (0-based).
        second: usize,
        /// Their x.
        x: f64,
        /// Their y.
        y: f64,
    },
    /// A UAV starts inside (or on) an obstacle's envelope `‖P - c‖ <= R_o + R2_lim`.
    #[error("uavs[{uav}] starts {} m from the centre of obstacles[{obstacle}], inside its envelope of radius {} m (R_o + avoidance.r2_lim)", num(.distance), num(.envelope))]
    UavInsideEnvelope {
        /// The UAV (0-based).
        uav: usize,
        /// The obstacle (0-based).
        obstacle: usize,
        /// Horizontal distance from the UAV to the obstacle's centre.
        distance: f64,
        /// The envelope radius `R_o + R2_lim`.
        envelope: f64,
    },
    /// Two UAVs start closer (horizontally) than `flocking.r1_lim`, the distance at
    /// which a pair counts as a collision (`Cost4 = 1`, flocking.md §4.4 and §6): the
    /// flight would start in a collision.
    #[error("uavs[{first}] and uavs[{second}] start {} m apart horizontally, within flocking.r1_lim = {} m: the flight would start in a collision", num(.distance), num(.r1_lim))]
    UavsTooClose {
        /// The first UAV (0-based).
        first: usize,
        /// The second UAV (0-based).
        second: usize,
        /// Their horizontal distance (m), `0 < distance <= r1_lim`.
        distance: f64,
        /// `flocking.r1_lim` (m).
        r1_lim: f64,
    },
    /// A value that must be 0 or lie within an interval (a margin that may be switched
    /// off but, when on, divides the graded violation).
    #[error("{field} = {} must be 0 or within [{}, {}]", num(.value), num(.min), num(.max))]
    NotZeroOrWithin {
        /// The field.
        field: String,
        /// Its value.
        value: f64,
        /// Smallest allowed non-zero value.
        min: f64,
        /// Largest allowed value.
        max: f64,
    },
    /// The expected velocity has no horizontal component.
    #[error(
        "flocking.ve = {ve:?} has no horizontal component: the expected direction ψ_m is undefined"
    )]
    ZeroExpectedVelocity {
        /// `flocking.ve`.
        ve: [f64; 3],
    },
    /// `metrics.region_iv` contains 0 (obstacle numbers are 1-based).
    #[error("metrics.region_iv contains {value}, but obstacle numbers are 1-based (the scenario has {obstacles} obstacles)")]
    UnknownRegionObstacle {
        /// The number given.
        value: usize,
        /// Obstacles in the scenario.
        obstacles: usize,
    },
}

/// A flight or a decision that could not be completed.
///
/// A variant that wraps a lower error keeps it as its
/// [`source`](std::error::Error::source) and does not repeat it in its own
/// message: print the whole chain (each error's message, then its source's)
/// to see the cause.
///
/// ```
/// use loft_core::Budget;
/// use loft_flock::{fly, FlockError, RandomSearch, Scenario};
/// let err = fly(&Scenario::paper(), &RandomSearch::new(10), Budget::evaluations(20), 0).unwrap_err();
/// assert!(matches!(err, FlockError::Optimizer { step: 0, uav: 0, .. }));
/// let mut chain = vec![err.to_string()];
/// let mut source = std::error::Error::source(&err);
/// while let Some(e) = source {
///     chain.push(e.to_string());
///     source = e.source();
/// }
/// assert_eq!(chain[0], "optimizer `random` failed at step 0 for UAV 0");
/// assert!(chain[1].starts_with("`random` runs a fixed schedule of 10 base evaluations"));
/// assert_eq!(chain.len(), 2); // the cause is printed once
/// ```
#[derive(Error, Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum FlockError {
    /// The scenario is invalid.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// The optimizer failed on a decision problem.
    #[error("optimizer `{optimizer}` failed at step {step} for UAV {uav}")]
    Optimizer {
        /// The optimizer's name.
        optimizer: String,
        /// Control step (0-based).
        step: usize,
        /// UAV (0-based).
        uav: usize,
        /// The optimizer's error (boxed: it is larger than every other variant).
        #[source]
        source: Box<OptimizeError>,
    },
    /// The optimizer returned an outcome that cannot be flown: one Eq. 24 cannot
    /// choose from, or whose chosen weights are not a point of the decision space.
    #[error("optimizer `{optimizer}` returned an unusable outcome at step {step} for UAV {uav}")]
    UnusableOutcome {
        /// The optimizer's name.
        optimizer: String,
        /// Control step (0-based).
        step: usize,
        /// UAV (0-based).
        uav: usize,
        /// What is wrong with it.
        #[source]
        reason: OutcomeDefect,
    },
    /// The in-memory step log of [`fly`](crate::fly) would exceed
    /// [`MAX_STORED_LOG_BYTES`](crate::limits::MAX_STORED_LOG_BYTES); stream it with
    /// [`fly_with_sink`](crate::fly_with_sink) instead.
    #[error("the step log of {steps} steps x {uavs} UAVs would take at least {} MB in memory (at most {} MB are stored): stream it to a sink with fly_with_sink instead", .estimated_bytes / 1_000_000, .max_bytes / 1_000_000)]
    LogTooLarge {
        /// Control steps.
        steps: usize,
        /// UAVs.
        uavs: usize,
        /// Lower estimate of the log's size (bytes).
        estimated_bytes: u64,
        /// The limit (bytes).
        max_bytes: u64,
    },
    /// UAV `uav`'s decision problem cannot be built from the swarm state (its
    /// decision bounds, for one).
    #[error("the decision problem of UAV {uav} cannot be built")]
    Problem {
        /// The UAV (0-based).
        uav: usize,
        /// Why.
        #[source]
        source: ProblemError,
    },
    /// A UAV index beyond the swarm.
    #[error("UAV {uav} does not exist: the swarm has {uavs} UAVs")]
    UavOutOfRange {
        /// The index given (0-based).
        uav: usize,
        /// The swarm size.
        uavs: usize,
    },
    /// A step index beyond the flight.
    #[error("step {step} does not exist: the flight has steps 0..={steps}")]
    StepOutOfRange {
        /// The step given.
        step: usize,
        /// The last valid step (the final state).
        steps: usize,
    },
    /// A weight vector of the wrong length.
    #[error("weight vector has {got} components but the decision problem has {expected}")]
    DimensionMismatch {
        /// The problem's dimension.
        expected: usize,
        /// The length given.
        got: usize,
    },
    /// A swarm state that cannot be used (e.g. a non-finite component).
    #[error("state of UAV {uav} is not finite: {state}")]
    NonFiniteState {
        /// The UAV (0-based).
        uav: usize,
        /// The offending state, formatted.
        state: String,
    },
    /// A swarm state component beyond what any flight of a valid scenario reaches
    /// ([`crate::limits`]), where the model's arithmetic would overflow.
    #[error("state of UAV {uav}: {component} = {} is outside [-{}, {}]", num(.value), num(.limit), num(.limit))]
    StateOutOfRange {
        /// The UAV (0-based).
        uav: usize,
        /// The component (`x`, `y`, `h`, `v`, `psi` or `lambda`).
        component: &'static str,
        /// Its value.
        value: f64,
        /// The bound on its magnitude.
        limit: f64,
    },
}

/// What is wrong with an optimizer's [`Outcome`](loft_core::Outcome) (checked before
/// anything of it is flown).
#[derive(Error, Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum OutcomeDefect {
    /// The final population is empty.
    #[error("the final population is empty")]
    EmptyPopulation,
    /// The population's decision vectors do not have the problem's dimension.
    #[error("population dimension {got} differs from the problem's {expected}")]
    Dimension {
        /// The problem's dimension.
        expected: usize,
        /// The population's.
        got: usize,
    },
    /// The population does not have the problem's two objectives (Cost1, Cost2).
    #[error("the population has {got} objectives; the problem (and Eq. 24) has {expected}")]
    ObjectiveCount {
        /// The problem's objective count (2).
        expected: usize,
        /// The population's.
        got: usize,
    },
    /// The population does not have the problem's one constraint (`g = CV`).
    #[error("the population has {got} constraints; the problem has {expected}")]
    ConstraintCount {
        /// The problem's constraint count (1).
        expected: usize,
        /// The population's.
        got: usize,
    },
    /// A row-major part of the population does not make one row per candidate
    /// (e.g. a population deserialized from ragged vectors, which
    /// `Population::from_parts` would refuse).
    #[error(
        "inconsistent population: {part}: {len} values do not make {candidates} rows of {width}"
    )]
    Inconsistent {
        /// Which part (`decisions`, `objective values` or `constraint values`).
        part: &'static str,
        /// Its length.
        len: usize,
        /// Candidates (the number of violations).
        candidates: usize,
        /// The row width it should have (the population's dimension, objective
        /// or constraint count).
        width: usize,
    },
    /// A first-front index beyond the population.
    #[error("first-front index {index} is outside the population of {len}")]
    FrontIndex {
        /// The index.
        index: usize,
        /// The population's size.
        len: usize,
    },
    /// A component of the chosen weight vector is NaN or infinite.
    #[error(
        "the chosen candidate {candidate} has a non-finite weight: component {component} = {value}"
    )]
    NonFiniteWeight {
        /// The chosen candidate (index into the population).
        candidate: usize,
        /// The component (0-based, in the decision layout).
        component: usize,
        /// Its value.
        value: f64,
    },
    /// A component of the chosen weight vector is outside the decision bounds.
    #[error("the chosen candidate {candidate} has weight component {component} = {} outside the decision bounds [{}, {}]", num(.value), num(.lower), num(.upper))]
    WeightOutOfBounds {
        /// The chosen candidate (index into the population).
        candidate: usize,
        /// The component (0-based, in the decision layout).
        component: usize,
        /// Its value.
        value: f64,
        /// The lower bound.
        lower: f64,
        /// The upper bound.
        upper: f64,
    },
}

/// A streamed flight ([`fly_with_sink`](crate::fly_with_sink)) that could not be
/// completed: the flight failed, or the sink did.
#[derive(Error, Debug)]
#[non_exhaustive]
pub enum StreamError {
    /// The flight failed.
    #[error(transparent)]
    Flight(#[from] FlockError),
    /// The sink failed to take a step's records (`step < steps`) or the final states
    /// (`step = steps`).
    #[error("the step sink failed at step {step} of {steps}")]
    Sink {
        /// The step whose records were refused (`steps` for the final states).
        step: usize,
        /// Control steps of the flight.
        steps: usize,
        /// The sink's error.
        #[source]
        source: io::Error,
    },
}

/// A number in an error message: Rust's shortest round-trip form, in scientific
/// notation when that would print more than a few digits of zeros (`2e200`, not
/// 201 digits).
pub(crate) fn num(value: &f64) -> Number {
    Number(*value)
}

/// See [`num`].
pub(crate) struct Number(f64);

impl fmt::Display for Number {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let v = self.0;
        if v.is_finite() && v != 0.0 && !(1e-5..1e16).contains(&v.abs()) {
            write!(f, "{v:e}")
        } else {
            write!(f, "{v}")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_in_messages_stay_short() {
        let shown = |v: f64| num(&v).to_string();
        assert_eq!(shown(2e200), "2e200");
        assert_eq!(shown(-3e-300), "-3e-300");
        assert_eq!(shown(10_000_000.0), "10000000");
        assert_eq!(shown(-0.5), "-0.5");
        assert_eq!(shown(0.0), "0");
        assert_eq!(shown(f64::NAN), "NaN");
        assert_eq!(shown(f64::NEG_INFINITY), "-inf");
        // Every shown number parses back to itself.
        for v in [
            2e200,
            1e-6,
            123.456,
            1e16,
            9.999e15,
            f64::MAX,
            f64::MIN_POSITIVE,
        ] {
            assert_eq!(shown(v).parse::<f64>().unwrap(), v);
        }
    }
}
