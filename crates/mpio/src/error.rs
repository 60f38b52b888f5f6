//! Typed errors of loft-mpio.

use loft_core::{OptimizeError, ProblemError};
use thiserror::Error;

/// Parameters of (basic) MPIO that cannot be used. Each variant names the
/// parameter and the value that was given.
#[derive(Error, Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum MpioError {
    /// `population` (the paper's `N`) is 0.
    #[error("population N must be at least 1, got 0")]
    EmptyPopulation,
    /// `max_iterations` (the paper's `Nc_max`) is 0.
    #[error("max_iterations Nc_max must be at least 1, got 0")]
    NoIterations,
    /// The reduction schedule would empty the population:
    /// `N - N_d (Nc_max - 1) < 1` (second line of Eq. 27).
    #[error(
        "the schedule empties the population: N - N_d (Nc_max - 1) = {population} - {reduction} * ({max_iterations} - 1) < 1"
    )]
    PopulationExhausted {
        /// `N`.
        population: usize,
        /// `N_d`.
        reduction: usize,
        /// `Nc_max`.
        max_iterations: usize,
    },
    /// The velocity limits are not finite or `V_L > V_U` (Eq. 20).
    #[error(
        "velocity limits must be finite with V_L <= V_U (Eq. 20), got V_L = {lower}, V_U = {upper}"
    )]
    VelocityLimits {
        /// `V_L`.
        lower: f64,
        /// `V_U`.
        upper: f64,
    },
    /// The map-and-compass factor `R` is negative or not finite (Eqs. 1, 19).
    #[error("map_compass_factor R must be finite and >= 0, got {value}")]
    MapCompassFactor {
        /// The value given.
        value: f64,
    },
    /// The transition factor `f_t` is negative or not finite (Eq. 19).
    #[error("transition_factor f_t must be finite and >= 0, got {value}")]
    TransitionFactor {
        /// The value given.
        value: f64,
    },
    /// A budget too small to fit any schedule with the requested final population.
    #[error("a budget of {evaluations} evaluations cannot evaluate even the {final_population} pigeons of the final population")]
    BudgetTooSmall {
        /// The evaluation budget.
        evaluations: u64,
        /// The final population asked for.
        final_population: usize,
    },
}

/// A single-objective PIO run that cannot be performed.
#[derive(Error, Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum PioError {
    /// `population` is 0.
    #[error("population N must be at least 1, got 0")]
    EmptyPopulation,
    /// The iteration counts are inconsistent: with the cumulative schedule
    /// `Nc2_max` must not be below `Nc1_max` (\[A37\]).
    #[error("landmark iterations end at Nc2_max = {landmark_end}, before the map-and-compass phase ends at Nc1_max = {map_compass}")]
    Iterations {
        /// `Nc1_max`.
        map_compass: usize,
        /// `Nc2_max` (cumulative).
        landmark_end: usize,
    },
    /// The map-and-compass factor `R` is negative or not finite (Eq. 1).
    #[error("map_compass_factor R must be finite and >= 0, got {value}")]
    MapCompassFactor {
        /// The value given.
        value: f64,
    },
    /// The weight constant `ε` of `W = 1 / (fitness + ε)` is not finite and > 0 (Eq. 2).
    #[error("weight_epsilon must be finite and > 0, got {value}")]
    WeightEpsilon {
        /// The value given.
        value: f64,
    },
    /// The initial velocity range is not finite or reversed.
    #[error("initial velocity range must be finite with lower <= upper, got [{lower}, {upper}]")]
    InitialVelocity {
        /// Lower end.
        lower: f64,
        /// Upper end.
        upper: f64,
    },
    /// The bounds given to [`Pio::minimize`](crate::Pio::minimize) cannot make a problem.
    #[error(transparent)]
    Problem(#[from] ProblemError),
    /// The run failed: a non-finite fitness value, a problem PIO cannot
    /// solve (not single-objective, constrained, or a fitness `<= -ε` that
    /// Eq. 2's landmark weights cannot take).
    #[error(transparent)]
    Run(#[from] OptimizeError),
}
