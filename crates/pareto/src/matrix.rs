//! A checked, borrowed view of a row-major objective matrix.

use crate::error::ParetoError;

/// `n` points of `m` objectives stored row-major in a borrowed slice; every
/// value checked finite at construction, so a population's objectives are
/// sorted without copying.
///
/// ```
/// use loft_pareto::ObjectiveMatrix;
/// let data = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
/// let v = ObjectiveMatrix::new(&data, 3)?;
/// assert_eq!((v.len(), v.objectives()), (2, 3));
/// assert_eq!(v.row(1), &[4.0, 5.0, 6.0]);
/// assert!(ObjectiveMatrix::new(&data, 4).is_err());
/// assert!(ObjectiveMatrix::new(&[0.0, f64::NAN], 2).is_err());
/// # Ok::<(), loft_pareto::ParetoError>(())
/// ```
#[derive(Debug, Clone, Copy)]
pub struct ObjectiveMatrix<'a> {
    data: &'a [f64],
    objectives: usize,
}

impl<'a> ObjectiveMatrix<'a> {
    /// A view of `data` as rows of `objectives` values.
    ///
    /// # Errors
    /// [`ParetoError::NoObjectives`], [`ParetoError::RaggedMatrix`] or
    /// [`ParetoError::NonFinite`] (the first offending row and column).
    pub fn new(data: &'a [f64], objectives: usize) -> Result<Self, ParetoError> {
        if objectives == 0 {
            return Err(ParetoError::NoObjectives);
        }
        if !data.len().is_multiple_of(objectives) {
            return Err(ParetoError::RaggedMatrix {
                len: data.len(),
                objectives,
            });
        }
        // One pass over all values first; the position only on failure.
        if !all_finite(data) {
            if let Some(pos) = data.iter().position(|v| !v.is_finite()) {
                return Err(ParetoError::NonFinite {
                    row: pos / objectives,
                    column: pos % objectives,
                    value: data[pos],
                });
            }
        }
        Ok(Self { data, objectives })
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.data.len() / self.objectives
    }

    /// Whether there are no points.
    pub fn is_empty(&self) -> bool {
        self.data.is_empty()
    }

    /// Objectives per point.
    pub fn objectives(&self) -> usize {
        self.objectives
    }

    /// Point `i`.
    ///
    /// # Panics
    /// If `i >= self.len()`, like slice indexing; [`Self::try_row`] returns
    /// an error instead.
    #[inline]
    pub fn row(&self, i: usize) -> &'a [f64] {
        &self.data[i * self.objectives..(i + 1) * self.objectives]
    }

    /// Point `i`, checked.
    ///
    /// ```
    /// use loft_pareto::{ObjectiveMatrix, ParetoError};
    /// let v = ObjectiveMatrix::new(&[1.0, 2.0, 3.0, 4.0], 2)?;
    /// assert_eq!(v.try_row(1)?, &[3.0, 4.0]);
    /// assert_eq!(v.try_row(2), Err(ParetoError::IndexOutOfRange { what: "point", index: 2, len: 2 }));
    /// # Ok::<(), ParetoError>(())
    /// ```
    ///
    /// # Errors
    /// [`ParetoError::IndexOutOfRange`] (`"point"`) if `i >= self.len()`.
    pub fn try_row(&self, i: usize) -> Result<&'a [f64], ParetoError> {
        if i < self.len() {
            Ok(self.row(i))
        } else {
            Err(ParetoError::IndexOutOfRange {
                what: "point",
                index: i,
                len: self.len(),
            })
        }
    }

    /// Objective `k` of point `i`.
    ///
    /// # Panics
    /// If `i >= self.len()` or `k >= self.objectives()`; [`Self::try_get`]
    /// returns an error instead. (Only the position `i * objectives + k` is
    /// checked, by slice indexing.)
    #[inline]
    pub fn get(&self, i: usize, k: usize) -> f64 {
        assert!(
            k < self.objectives,
            "objective index {k} out of range for {} objectives",
            self.objectives
        );
        self.data[i * self.objectives + k]
    }

    /// Objective `k` of point `i`, checked.
    ///
    /// # Errors
    /// [`ParetoError::IndexOutOfRange`]: `"point"` if `i >= self.len()`,
    /// `"objective"` if `k >= self.objectives()`.
    pub fn try_get(&self, i: usize, k: usize) -> Result<f64, ParetoError> {
        if k >= self.objectives {
            return Err(ParetoError::IndexOutOfRange {
                what: "objective",
                index: k,
                len: self.objectives,
            });
        }
        Ok(self.try_row(i)?[k])
    }

    /// The underlying slice.
    pub fn as_slice(&self) -> &'a [f64] {
        self.data
    }
}

/// Whether every value of `data` is finite, in one pass of integer
/// arithmetic without branches (every matrix an optimizer sorts goes
/// through it): without its sign, a value is finite if and only if its bits
/// are below those of `+inf`, so adding `2^52` (the lowest exponent bit) to
/// them sets the top bit exactly for the infinities and NaNs.
#[inline]
fn all_finite(data: &[f64]) -> bool {
    const MAGNITUDE: u64 = !(1 << 63);
    const LOWEST_EXPONENT_BIT: u64 = 1 << 52;
    let tops = data.iter().fold(0u64, |tops, v| {
        tops | ((v.to_bits() & MAGNITUDE) + LOWEST_EXPONENT_BIT)
    });
    tops >> 63 == 0
}

/// Checks a violation vector against `points` points.
pub(crate) fn check_violations(violations: &[f64], points: usize) -> Result<(), ParetoError> {
    if violations.len() != points {
        return Err(ParetoError::ViolationCount {
            violations: violations.len(),
            points,
        });
    }
    if let Some(index) = violations
        .iter()
        .position(|v| !(v.is_finite() && *v >= 0.0))
    {
        return Err(ParetoError::BadViolation {
            index,
            value: violations[index],
        });
    }
    Ok(())
}

/// Removes the rows `removed` (ascending, distinct, below `len`) from the
/// `len` rows of `width` values each in the row-major `rows`, keeping the
/// order of the others: one `copy_within` per run of kept rows.
pub(crate) fn remove_rows<T: Copy>(rows: &mut Vec<T>, width: usize, len: usize, removed: &[usize]) {
    let Some(&first) = removed.first() else {
        return;
    };
    let mut kept = first;
    for (k, &gap) in removed.iter().enumerate() {
        let run_end = removed.get(k + 1).copied().unwrap_or(len);
        rows.copy_within((gap + 1) * width..run_end * width, kept * width);
        kept += run_end - gap - 1;
    }
    rows.truncate(kept * width);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn all_finite_rejects_exactly_the_infinities_and_nans() {
        let finite = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            f64::MAX,
            f64::MIN,
            f64::MIN_POSITIVE,
            -f64::MIN_POSITIVE,
            f64::from_bits(1),
            f64::from_bits((1 << 63) | 1),
        ];
        assert!(all_finite(&finite));
        assert!(all_finite(&[]));
        let not_finite = [
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            -f64::NAN,
            f64::from_bits(0x7ff0_0000_0000_0001),
            f64::from_bits(u64::MAX),
        ];
        for bad in not_finite {
            for at in 0..finite.len() {
                let mut data = finite.to_vec();
                data.insert(at, bad);
                assert!(!all_finite(&data), "{bad:?} at {at}");
            }
        }
        for v in finite.iter().chain(&not_finite) {
            assert_eq!(all_finite(&[*v]), v.is_finite(), "{v:?}");
        }
    }
}
