//! Errors of loft-indicators.

use thiserror::Error;

/// Bad input to an indicator, or an indicator that is undefined for its input.
///
/// `which` fields name the argument at fault: `"points"`, `"approximation"`,
/// `"reference front"` or `"reference point"`.
#[derive(Error, Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum IndicatorError {
    /// Zero objectives per row.
    #[error("the number of objectives must be at least 1")]
    NoObjectives,
    /// The data length is not a multiple of the number of objectives.
    #[error("{which}: {len} values cannot be split into rows of {objectives} objectives")]
    RaggedInput {
        /// The argument at fault.
        which: &'static str,
        /// Number of values given.
        len: usize,
        /// Objectives per row.
        objectives: usize,
    },
    /// A NaN or infinite objective value.
    #[error("{which}: value at row {row}, column {column} is not finite: {value}")]
    NonFinite {
        /// The argument at fault.
        which: &'static str,
        /// Row (point) index, 0-based.
        row: usize,
        /// Column (objective) index, 0-based.
        column: usize,
        /// The value.
        value: f64,
    },
    /// The reference point has the wrong number of coordinates.
    #[error("reference point has {got} coordinates but the points have {expected} objectives")]
    ReferenceLength {
        /// Objectives per point.
        expected: usize,
        /// Coordinates of the reference point.
        got: usize,
    },
    /// A reference-point coordinate is NaN or infinite.
    #[error("reference point coordinate {index} is not finite: {value}")]
    NonFiniteReference {
        /// Coordinate index, 0-based.
        index: usize,
        /// The value.
        value: f64,
    },
    /// An indicator that is undefined for an empty set (e.g. IGD of an empty
    /// approximation: a minimum over nothing).
    #[error("{indicator} is undefined when the {which} is empty")]
    EmptySet {
        /// The indicator.
        indicator: &'static str,
        /// The empty argument.
        which: &'static str,
    },
    /// Too few points for the indicator (spacing needs at least 2).
    #[error("{indicator} needs at least {needed} points, got {got}")]
    TooFewPoints {
        /// The indicator.
        indicator: &'static str,
        /// The minimum number of points.
        needed: usize,
        /// The number given.
        got: usize,
    },
    /// The indicator or algorithm does not support this number of objectives.
    #[error("{what} supports {supported} objectives, got {objectives}")]
    UnsupportedObjectives {
        /// The indicator or algorithm.
        what: &'static str,
        /// The supported numbers of objectives, in words.
        supported: &'static str,
        /// The number given.
        objectives: usize,
    },
    /// The power `p` of GD_p / IGD_p is not a finite positive number.
    #[error("power p must be finite and > 0, got {power}")]
    InvalidPower {
        /// The value given.
        power: f64,
    },
    /// The indicator's value is finite mathematically but beyond the range
    /// of `f64`: its magnitude exceeds `f64::MAX` (about 1.8e308). Returned
    /// instead of `inf`.
    #[error("{indicator}: the value exceeds f64::MAX (about 1.8e308) and cannot be represented")]
    NotRepresentable {
        /// The indicator.
        indicator: &'static str,
    },
    /// More points than the indicator's algorithms index.
    #[error("{indicator} handles at most {max} points, got {points}")]
    TooManyPoints {
        /// The indicator.
        indicator: &'static str,
        /// The points given.
        points: usize,
        /// The most it handles.
        max: usize,
    },
    /// The estimated work of an exact hypervolume exceeds the limit given to
    /// [`hypervolume_limited`](crate::hypervolume_limited) (exact
    /// hypervolume is exponential in the number of objectives; see
    /// [`hypervolume_work`](crate::hypervolume_work)).
    #[error(
        "exact hypervolume of {points} points in {objectives} objectives: estimated work \
         {work:.2e} exceeds the limit {limit:.2e}; use a Monte-Carlo estimate \
         (hypervolume_monte_carlo), fewer points or fewer objectives"
    )]
    TooCostly {
        /// Objectives (M).
        objectives: usize,
        /// Points that enter the computation (N: those strictly better than
        /// the reference point in every objective).
        points: usize,
        /// The estimated work ([`hypervolume_work`](crate::hypervolume_work)).
        work: f64,
        /// The limit.
        limit: f64,
    },
    /// A work limit that is NaN or not positive.
    #[error("the work limit must be > 0 (+inf for none), got {limit}")]
    InvalidWorkLimit {
        /// The value given.
        limit: f64,
    },
    /// A Monte-Carlo sample count of 0 or above the maximum.
    #[error("the Monte-Carlo sample count must be between 1 and {max}, got {samples}")]
    InvalidSamples {
        /// The value given.
        samples: u64,
        /// The largest accepted.
        max: u64,
    },
}

/// `Result` with [`IndicatorError`].
pub type Result<T, E = IndicatorError> = std::result::Result<T, E>;
