//! Errors of loft-pareto.

use thiserror::Error;

use crate::algorithm::SortAlgorithm;

/// Bad input to a Pareto routine.
#[derive(Error, Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum ParetoError {
    /// Zero objectives per row.
    #[error("the number of objectives must be at least 1")]
    NoObjectives,
    /// The data length is not a multiple of the number of objectives.
    #[error("{len} values cannot be split into rows of {objectives} objectives")]
    RaggedMatrix {
        /// Number of values given.
        len: usize,
        /// Objectives per row.
        objectives: usize,
    },
    /// A NaN or infinite objective value.
    #[error("objective value at row {row}, column {column} is not finite: {value}")]
    NonFinite {
        /// Row (point) index, 0-based.
        row: usize,
        /// Column (objective) index, 0-based.
        column: usize,
        /// The value.
        value: f64,
    },
    /// Violations given for a different number of points.
    #[error("{violations} violations given for {points} points")]
    ViolationCount {
        /// Number of violations.
        violations: usize,
        /// Number of points.
        points: usize,
    },
    /// A violation that is negative or not finite.
    #[error("violation of point {index} must be finite and >= 0, got {value}")]
    BadViolation {
        /// Point index.
        index: usize,
        /// The value.
        value: f64,
    },
    /// The requested sorting algorithm does not support this many objectives
    /// (e.g. [`SortAlgorithm::Sweep2d`](crate::SortAlgorithm::Sweep2d) with 3).
    #[error("{algorithm:?} sorts at most {max} objectives, got {objectives}")]
    UnsupportedObjectives {
        /// The algorithm requested.
        algorithm: SortAlgorithm,
        /// Objectives of the input.
        objectives: usize,
        /// The most the algorithm handles.
        max: usize,
    },
    /// An index beyond the end of what it indexes (e.g. a front listing a
    /// point the objective matrix does not have).
    #[error("{what} index {index} is out of range: the length is {len}")]
    IndexOutOfRange {
        /// What the index points into (e.g. `"point"`, `"front"`, `"member"`).
        what: &'static str,
        /// The index given.
        index: usize,
        /// The length indexed (valid indices are `0..len`).
        len: usize,
    },
    /// A vector of the wrong length (e.g. a candidate offered to an [`Archive`](crate::Archive)).
    #[error("{what} has {got} values, expected {expected}")]
    LengthMismatch {
        /// Which vector.
        what: &'static str,
        /// Its length.
        got: usize,
        /// The expected length.
        expected: usize,
    },
}
