//! Typed errors of loft-hmpio.

use loft_mpio::MpioError;
use thiserror::Error;

/// Parameters of the modified MPIO that cannot be used.
#[derive(Error, Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum HmpioError {
    /// A parameter shared with basic MPIO (schedule, velocities, factors).
    #[error(transparent)]
    Shared(#[from] MpioError),
    /// The percentage of general leaders `p1` is outside `(0, 1]`.
    #[error("leader_fraction p1 must be in (0, 1], got {value}")]
    LeaderFraction {
        /// The value given.
        value: f64,
    },
    /// The learning error `e` of Eq. 21 is negative or not finite.
    #[error("learning_error e must be finite and >= 0 (Eq. 21), got {value}")]
    LearningError {
        /// The value given.
        value: f64,
    },
}
