//! Box bounds of a problem's decision space.

use crate::error::ProblemError;
use serde::{Deserialize, Serialize};

/// Per-variable bounds `[lower_j, upper_j]`, checked at construction (also
/// when deserialized): at least one variable, finite values,
/// `lower_j <= upper_j`, and a finite width `upper_j - lower_j`.
///
/// ```
/// use loft_core::Bounds;
/// let b = Bounds::new(vec![0.0, -5.0], vec![1.0, 5.0])?;
/// assert_eq!(b.len(), 2);
/// assert_eq!(b.clamp(1, 7.0), 5.0);
/// assert!(Bounds::new(vec![1.0], vec![0.0]).is_err());
/// assert!(Bounds::new(vec![-f64::MAX], vec![f64::MAX]).is_err()); // width overflows
/// # Ok::<(), loft_core::ProblemError>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "UncheckedBounds")]
pub struct Bounds {
    lower: Vec<f64>,
    upper: Vec<f64>,
}

/// The serialized form of [`Bounds`], checked by [`Bounds::new`] on the way in.
#[derive(Deserialize)]
struct UncheckedBounds {
    lower: Vec<f64>,
    upper: Vec<f64>,
}

impl TryFrom<UncheckedBounds> for Bounds {
    type Error = ProblemError;
    fn try_from(raw: UncheckedBounds) -> Result<Self, ProblemError> {
        Bounds::new(raw.lower, raw.upper)
    }
}

impl Bounds {
    /// Bounds from lower and upper vectors.
    ///
    /// # Errors
    /// [`ProblemError::EmptyBounds`], [`ProblemError::BoundsLengthMismatch`],
    /// [`ProblemError::NonFiniteBound`], [`ProblemError::LowerAboveUpper`] or
    /// [`ProblemError::BoundsTooWide`].
    pub fn new(lower: Vec<f64>, upper: Vec<f64>) -> Result<Self, ProblemError> {
        if lower.len() != upper.len() {
            return Err(ProblemError::BoundsLengthMismatch {
                lower: lower.len(),
                upper: upper.len(),
            });
        }
        if lower.is_empty() {
            return Err(ProblemError::EmptyBounds);
        }
        for (index, (&lo, &hi)) in lower.iter().zip(&upper).enumerate() {
            if !lo.is_finite() || !hi.is_finite() {
                return Err(ProblemError::NonFiniteBound {
                    index,
                    lower: lo,
                    upper: hi,
                });
            }
            if lo > hi {
                return Err(ProblemError::LowerAboveUpper {
                    index,
                    lower: lo,
                    upper: hi,
                });
            }
            if !(hi - lo).is_finite() {
                return Err(ProblemError::BoundsTooWide {
                    index,
                    lower: lo,
                    upper: hi,
                });
            }
        }
        Ok(Self { lower, upper })
    }

    /// `dimension` variables, all in `[lower, upper]`.
    ///
    /// # Errors
    /// As [`Bounds::new`].
    pub fn uniform(dimension: usize, lower: f64, upper: f64) -> Result<Self, ProblemError> {
        Self::new(vec![lower; dimension], vec![upper; dimension])
    }

    /// The unit box `[0, 1]^dimension` (the UAV decision space).
    ///
    /// # Errors
    /// [`ProblemError::EmptyBounds`] if `dimension == 0`.
    pub fn unit(dimension: usize) -> Result<Self, ProblemError> {
        Self::uniform(dimension, 0.0, 1.0)
    }

    /// Number of variables.
    pub fn len(&self) -> usize {
        self.lower.len()
    }

    /// Always false: bounds are never empty (checked at construction).
    pub fn is_empty(&self) -> bool {
        self.lower.is_empty()
    }

    /// Lower bounds.
    pub fn lower(&self) -> &[f64] {
        &self.lower
    }

    /// Upper bounds.
    pub fn upper(&self) -> &[f64] {
        &self.upper
    }

    /// Width `upper_j - lower_j` of variable `j`.
    pub fn width(&self, j: usize) -> f64 {
        self.upper[j] - self.lower[j]
    }

    /// `value` clamped to the bounds of variable `j`.
    // Inline across crates: the optimizers call it once per updated variable.
    #[inline]
    pub fn clamp(&self, j: usize, value: f64) -> f64 {
        value.clamp(self.lower[j], self.upper[j])
    }

    /// Clamps every component of `x` in place (`x.len()` must equal `len()`).
    pub fn clamp_all(&self, x: &mut [f64]) {
        debug_assert_eq!(x.len(), self.len());
        for ((v, &lo), &hi) in x.iter_mut().zip(&self.lower).zip(&self.upper) {
            *v = v.clamp(lo, hi);
        }
    }

    /// Whether every component of `x` lies inside the bounds (NaN never does).
    pub fn contains(&self, x: &[f64]) -> bool {
        x.len() == self.len()
            && x.iter()
                .zip(&self.lower)
                .zip(&self.upper)
                .all(|((&v, &lo), &hi)| v >= lo && v <= hi)
    }

    /// Checks that `x` has the right number of components.
    ///
    /// # Errors
    /// [`ProblemError::DimensionMismatch`].
    pub fn check_dimension(&self, x: &[f64]) -> Result<(), ProblemError> {
        if x.len() == self.len() {
            Ok(())
        } else {
            Err(ProblemError::DimensionMismatch {
                expected: self.len(),
                got: x.len(),
            })
        }
    }

    /// Writes a uniform random point of the box into `x`.
    pub fn sample_into<R: rand::Rng + ?Sized>(&self, rng: &mut R, x: &mut [f64]) {
        for (j, v) in x.iter_mut().enumerate() {
            let u: f64 = rng.random();
            *v = self.lower[j] + u * self.width(j);
        }
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn widths_that_overflow_are_refused_and_deserialization_checks_too() {
        for (lo, hi) in [(-f64::MAX, f64::MAX), (-1e308, 1e308), (-9e307, 9e307)] {
            match Bounds::new(vec![0.0, lo], vec![1.0, hi]) {
                Err(ProblemError::BoundsTooWide { index: 1, .. }) => {}
                other => panic!("[{lo}, {hi}]: {other:?}"),
            }
        }
        // The widest accepted interval is exactly representable.
        assert!(Bounds::new(vec![-f64::MAX / 2.0], vec![f64::MAX / 2.0]).is_ok());
        let ok: Bounds = serde_json::from_str(r#"{"lower":[0.0],"upper":[1.0]}"#).unwrap();
        assert_eq!(ok, Bounds::new(vec![0.0], vec![1.0]).unwrap());
        for bad in [
            r#"{"lower":[1.0],"upper":[0.0]}"#,
            r#"{"lower":[],"upper":[]}"#,
            r#"{"lower":[0.0],"upper":[1.0, 2.0]}"#,
            r#"{"lower":[-1.7e308],"upper":[1.7e308]}"#,
        ] {
            assert!(serde_json::from_str::<Bounds>(bad).is_err(), "{bad}");
        }
    }

    use super::*;

    #[test]
    fn rejects_bad_bounds_with_the_offending_index() {
        assert_eq!(
            Bounds::new(vec![0.0, 2.0], vec![1.0, 1.0]),
            Err(ProblemError::LowerAboveUpper {
                index: 1,
                lower: 2.0,
                upper: 1.0
            })
        );
        assert!(matches!(
            Bounds::new(vec![0.0, f64::NAN], vec![1.0, 1.0]),
            Err(ProblemError::NonFiniteBound { index: 1, .. })
        ));
        assert!(matches!(
            Bounds::new(vec![0.0], vec![f64::INFINITY]),
            Err(ProblemError::NonFiniteBound { index: 0, .. })
        ));
        assert_eq!(Bounds::new(vec![], vec![]), Err(ProblemError::EmptyBounds));
        assert_eq!(
            Bounds::new(vec![0.0], vec![1.0, 2.0]),
            Err(ProblemError::BoundsLengthMismatch { lower: 1, upper: 2 })
        );
    }

    #[test]
    fn degenerate_interval_is_allowed() {
        let b = Bounds::new(vec![3.0], vec![3.0]).unwrap();
        assert_eq!(b.clamp(0, -1.0), 3.0);
        assert!(b.contains(&[3.0]));
    }

    #[test]
    fn contains_rejects_nan_and_wrong_length() {
        let b = Bounds::unit(2).unwrap();
        assert!(b.contains(&[0.0, 1.0]));
        assert!(!b.contains(&[0.0, f64::NAN]));
        assert!(!b.contains(&[0.5]));
        assert!(!b.contains(&[0.5, 1.0 + 1e-12]));
    }
}
